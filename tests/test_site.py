"""The published home: the site builds with no warning and holds every page; the
licence travels in the wheel; CITATION.cff is valid CFF 1.2.0.

The site is built once per session by ``site_build.build_site`` (the README's
command); ``tests/browser/test_site_offline.py`` opens the same build in Chromium.
"""

from __future__ import annotations

import html as html_lib
import json
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import rowcouple
from site_build import REPO_ROOT, build_site

NOTEBOOKS = sorted((REPO_ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
#: every page the issue names, by its file in the built site
PAGES = ["index", "gallery", "teaching", "nomenclature", "paper-notes", "architecture",
         "api/index", "api/names", "solutions/index", "search", "genindex"]
_EXTERNAL_RESOURCE = re.compile(
    r"<(?:script|link|img|iframe|source|video|audio)\b[^>]*\b(?:src|href)=\"((?:https?:)?//[^\"]*)\"",
    re.IGNORECASE)


@pytest.fixture(scope="module")
def site():
    built = build_site()
    assert built.returncode == 0, f"sphinx failed ({built.returncode}):\n{built.output[-6000:]}"
    return built


def _page(site, name: str) -> str:
    path = site.html / f"{name}.html"
    assert path.is_file(), f"{name}.html missing from the site"
    return path.read_text(encoding="utf-8")


def _pages(site) -> list[Path]:
    """The site's pages (not the theme's templates that _static holds)."""
    return sorted(p for p in site.html.rglob("*.html")
                  if p.relative_to(site.html).parts[0] not in {"_static", "_sources", "_downloads"})


def test_site_builds_with_no_warning(site):
    problems = [line for line in site.output.splitlines() if re.search(r"WARNING|ERROR|CRITICAL", line)]
    assert not problems, "\n".join(problems)
    print(f"site built in {site.seconds:.0f} s")


@pytest.mark.parametrize("name", PAGES)
def test_the_named_pages_are_there(site, name):
    assert "<title>" in _page(site, name)


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.stem[:2])
def test_every_notebook_is_a_page_with_its_figures(site, notebook):
    page = _page(site, f"notebooks/{notebook.stem}")
    nb = json.loads(notebook.read_text(encoding="utf-8"))
    assert "<h1>" in page  # the notebook's title heads its page
    pngs = sum("image/png" in out.get("data", {}) for cell in nb["cells"] for out in cell.get("outputs", []))
    images = len(re.findall(r"<img\b", page))
    assert images >= pngs, f"{notebook.name}: {pngs} stored figures, {images} images in its page"
    assert "widget-view+json" not in page  # interact outputs: their static views instead


def test_widget_notebooks_show_static_views(site):
    for notebook in NOTEBOOKS:
        nb = json.loads(notebook.read_text(encoding="utf-8"))
        views = sum("application/vnd.jupyter.widget-view+json" in out.get("data", {})
                    for cell in nb["cells"] for out in cell.get("outputs", []))
        if views:
            page = _page(site, f"notebooks/{notebook.stem}")
            assert page.count("Static view of an interactive explorer") == views, notebook.name
            # each view shows the figure its explorer's output area stored
            pngs = sum("image/png" in out.get("data", {}) for cell in nb["cells"] for out in cell.get("outputs", []))
            assert len(re.findall(r"<img\b", page)) >= pngs + views, notebook.name


def test_every_name_of_all_has_its_own_api_entry(site):
    missing = []
    for name in rowcouple.__all__:
        path = site.html / "api" / "generated" / f"rowcouple.{name}.html"
        if not path.is_file() or f'id="rowcouple.{name}"' not in path.read_text(encoding="utf-8"):
            missing.append(name)
    assert not missing, f"no API entry of its own for {missing}"
    names = _page(site, "api/names")
    assert all(f"rowcouple.{name}.html" in names for name in rowcouple.__all__)


def test_every_layer_and_module_is_in_the_api(site):
    import pkgutil
    modules = [m.name for m in pkgutil.walk_packages(rowcouple.__path__, "rowcouple.")
               if not any(part.startswith("_") for part in m.name.split("."))]
    pages = "".join(p.read_text(encoding="utf-8") for p in (site.html / "api").glob("rowcouple.*.html"))
    missing = [m for m in modules if f'id="module-{m}"' not in pages]
    assert not missing, f"modules without an API section: {missing}"


def test_the_gallery_shows_figs_2_to_10_with_their_data(site):
    page = _page(site, "gallery")
    for n in range(2, 11):
        assert re.search(rf'<img [^>]*src="_images/fig{n}\.png"', page), f"Fig. {n} image"
        assert re.search(rf'href="_downloads/[0-9a-f]+/fig{n}\.csv"', page), f"Fig. {n} CSV"
    claims = (REPO_ROOT / "docs" / "figures" / "claims.csv").read_text(encoding="utf-8").splitlines()
    assert page.count("<tr") >= len(claims)  # the claims table, row by row


def test_the_site_loads_nothing_from_outside(site):
    found = {}
    for path in _pages(site):
        for url in _EXTERNAL_RESOURCE.findall(path.read_text(encoding="utf-8")):
            found.setdefault(url, path.relative_to(site.html).as_posix())
    assert not found, f"resources from outside the site: {found}"
    assert (site.html / "_static" / "mathjax" / "tex-chtml.js").is_file()


def test_internal_links_of_every_page_resolve(site):
    """Every relative href and src of every page names a file of the site (and an id there)."""
    broken = []
    ids: dict[Path, set[str]] = {}
    for path in _pages(site):
        text = path.read_text(encoding="utf-8")
        for target in re.findall(r"<(?:a|img|link|script)\b[^>]*?\b(?:href|src)=\"([^\"]+)\"", text):
            if re.match(r"^(?:[a-z][a-z0-9+.-]*:|//)", target, re.IGNORECASE):
                continue
            url, _, fragment = html_lib.unescape(target).partition("#")
            url = url.split("?")[0]
            dest = (path.parent / url).resolve() if url else path
            if dest.is_dir():
                dest = dest / "index.html"
            if not dest.is_file():
                broken.append(f"{path.relative_to(site.html)} -> {target}")
                continue
            if fragment and dest.suffix == ".html":
                if dest not in ids:
                    ids[dest] = set(re.findall(r'\bid="([^"]+)"', dest.read_text(encoding="utf-8")))
                if fragment not in ids[dest]:
                    broken.append(f"{path.relative_to(site.html)} -> {target} (no such id)")
    assert not broken, "\n".join(broken[:50])


# --- the licence and the citation ------------------------------------------------

def test_the_wheel_carries_the_licence(tmp_path):
    """setuptools >= 77 (PEP 639) puts LICENSE in the wheel's .dist-info/licenses/."""
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "--wheel-dir", str(tmp_path), str(REPO_ROOT)],
        capture_output=True, text=True, timeout=600,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    (wheel,) = tmp_path.glob("rowcouple-*.whl")
    with zipfile.ZipFile(wheel) as archive:
        names = archive.namelist()
        licence = [n for n in names if re.fullmatch(r"rowcouple-[^/]+\.dist-info/licenses/LICENSE", n)]
        assert licence, names
        assert "BSD 3-Clause" in archive.read(licence[0]).decode()
        metadata = archive.read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
    assert "License-Expression: BSD-3-Clause" in metadata
    assert "License-File: LICENSE" in metadata


def test_citation_cff_is_valid_cff_1_2_0():
    """Against the schema of CFF 1.2.0 (tests/data, from the citation-file-format project, CC-BY-4.0)."""
    yaml = pytest.importorskip("yaml")
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads((REPO_ROOT / "tests" / "data" / "citation-file-format-1.2.0.schema.json").read_text())
    cff = yaml.safe_load((REPO_ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    jsonschema.validate(cff, schema, format_checker=jsonschema.FormatChecker())
    assert cff["cff-version"] == "1.2.0"
    assert cff["license"] == "BSD-3-Clause"
    (paper,) = [ref for ref in cff["references"] if "Buffum" in str(ref["authors"])]
    assert paper["title"] == "Blade Row Interaction Effects on Flutter and Forced Response"
    assert (paper["journal"], paper["volume"], paper["issue"], paper["year"]) == (
        "Journal of Propulsion and Power", 11, "2", 1995)
    assert cff["version"] == _project_version()


def _project_version() -> str:
    import tomllib
    return tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]["version"]


def test_licence_is_bsd_3_clause_of_the_developers():
    text = (REPO_ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("BSD 3-Clause License")
    assert "the rowcouple developers" in text
    import tomllib
    project = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"] == "BSD-3-Clause" and project["license-files"] == ["LICENSE"]
