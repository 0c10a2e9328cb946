"""The built site works from disk with the network off, in headless Chromium.

The site is the session's build (``tests/site_build.py``: the README's sphinx
command), opened through ``file://``. Every request that leaves the site's folder is
blocked and recorded. On every page checked: no console error and no uncaught
exception, no blocked request, every formula typeset by the local MathJax (no
MathJax error), every image decoded, and every link into the site names an existing
page or file (and an existing id, for a link with a fragment). The search box is used
once and must find the notebooks.
"""

from __future__ import annotations

import re
import urllib.parse
from pathlib import Path

import pytest

from site_build import REPO_ROOT, build_site

pytestmark = pytest.mark.browser

NOTEBOOK_PAGES = [f"notebooks/{p.stem}.html" for p in sorted((REPO_ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))]
PAGES = [
    "index.html", "gallery.html", "teaching.html", "nomenclature.html", "paper-notes.html",
    "architecture.html", "solutions/index.html", "solutions/01_solutions.html",
    "api/index.html", "api/names.html", "api/rowcouple.response.html",
    "api/generated/rowcouple.couple.html", "api/generated/rowcouple.FlatPlateCascade.html",
    *NOTEBOOK_PAGES,
]

_WAIT_FOR_MATHJAX = """async () => {
    const maths = document.querySelectorAll('.math');
    if (maths.length === 0) return {count: 0, untypeset: [], errors: 0};
    const start = Date.now();
    while (!(window.MathJax && MathJax.startup && MathJax.startup.promise)) {
        if (Date.now() - start > 20000) return {count: maths.length, untypeset: ['MathJax never loaded'], errors: 0};
        await new Promise(r => setTimeout(r, 50));
    }
    await MathJax.startup.promise;
    const untypeset = [...maths].filter(m => !m.querySelector('mjx-container')).map(m => m.textContent.slice(0, 80));
    return {count: maths.length, untypeset, errors: document.querySelectorAll('mjx-merror, [data-mjx-error]').length};
}"""

_DECODE_IMAGES = """async () => {
    const bad = [];
    const images = [...document.images];
    for (const img of images) { img.loading = 'eager'; }
    for (const img of images) {
        try { await img.decode(); } catch (e) { bad.push(img.getAttribute('src')); continue; }
        if (!(img.naturalWidth > 0)) bad.push(img.getAttribute('src'));
    }
    return {count: images.length, bad};
}"""


@pytest.fixture(scope="module")
def site():
    built = build_site()
    if built.returncode != 0:
        pytest.fail(f"the site did not build:\n{built.output[-4000:]}", pytrace=False)
    return built.html


@pytest.fixture(scope="module")
def offline(browser_context, site):
    """The browser with every request outside the site's folder blocked (and recorded)."""
    root = site.resolve().as_uri() + "/"
    blocked: list[str] = []

    def guard(route):
        url = route.request.url
        if url.startswith(root) or url.startswith(("data:", "blob:", "about:")):
            route.continue_()
        else:
            blocked.append(url)
            route.abort()

    browser_context.route("**/*", guard)
    try:
        yield browser_context, root, blocked
    finally:
        browser_context.unroute("**/*", guard)


_ids: dict[Path, set[str]] = {}


def _ids_of(path: Path) -> set[str]:
    if path not in _ids:
        _ids[path] = set(re.findall(r'\bid="([^"]+)"', path.read_text(encoding="utf-8")))
    return _ids[path]


def _broken_links(hrefs: list[str], root: str, site: Path) -> list[str]:
    broken = []
    for href in hrefs:
        if not href.startswith("file:"):
            continue  # an external link is not followed (and nothing is loaded from it)
        url, _, fragment = href.partition("#")
        url = url.split("?")[0]
        if not url.startswith(root):
            broken.append(f"{href} (outside the site)")
            continue
        path = Path(urllib.parse.unquote(urllib.parse.urlparse(url).path))
        if path.is_dir():
            path = path / "index.html"
        if not path.is_file():
            broken.append(href)
        elif fragment and path.suffix == ".html" and urllib.parse.unquote(fragment) not in _ids_of(path):
            broken.append(f"{href} (no such id)")
    return broken


def _new_page(context):
    """A page of the offline context, and the list its console errors and uncaught
    exceptions are collected into."""
    page = context.new_page()
    page.set_default_timeout(30_000)
    errors: list[str] = []
    page.on("console", lambda msg: errors.append(msg.text) if msg.type == "error" else None)
    page.on("pageerror", lambda exc: errors.append(f"uncaught: {exc}"))
    return page, errors


@pytest.mark.parametrize("name", PAGES)
def test_page_works_offline(offline, site, artifacts_dir, name):
    context, root, blocked = offline
    assert (site / name).is_file(), f"{name} is not in the site"
    page, errors = _new_page(context)
    blocked.clear()
    try:
        page.goto(root + name, wait_until="load")
        maths = page.evaluate(_WAIT_FOR_MATHJAX)
        images = page.evaluate(_DECODE_IMAGES)
        hrefs = page.evaluate("() => [...document.querySelectorAll('a[href]')].map(a => a.href)")
        page.wait_for_timeout(200)  # late console messages (fonts) arrive
        if name in ("index.html", NOTEBOOK_PAGES[1]):
            page.screenshot(path=str(artifacts_dir / f"site-{Path(name).stem}.png"))
    finally:
        page.close()
    assert not blocked, f"requests outside the site: {blocked}"
    assert not errors, f"console errors: {errors}"
    assert not maths["untypeset"], f"{len(maths['untypeset'])} of {maths['count']} formulas not typeset: {maths['untypeset'][:5]}"
    assert maths["errors"] == 0, f"{maths['errors']} MathJax errors"
    assert not images["bad"], f"images not decoded: {images['bad']}"
    broken = _broken_links(hrefs, root, site)
    assert not broken, f"links that do not resolve: {broken[:20]}"
    if name.startswith("notebooks/") and name != NOTEBOOK_PAGES[0]:
        assert maths["count"] > 0 or images["count"] > 0


def test_the_search_box_finds_the_notebooks(offline, site):
    context, root, blocked = offline
    page, errors = _new_page(context)
    blocked.clear()
    try:
        page.goto(root + "index.html", wait_until="load")
        page.locator("button.search-button-field").first.click()  # the sidebar's box opens the search field
        box = page.locator("input[name='q']:visible").first
        box.fill("flutter")
        box.press("Enter")
        page.wait_for_url("**/search.html?q=flutter*")
        results = page.locator("#search-results ul.search li")
        results.first.wait_for(state="attached", timeout=30_000)
        found = page.evaluate("() => [...document.querySelectorAll('#search-results ul.search li a')].map(a => a.href)")
    finally:
        page.close()
    assert not blocked, blocked
    assert not errors, errors
    assert any("/notebooks/" in href for href in found), found
