"""End to end: the widget notebooks work in a real JupyterLab, in a real browser.

nbval runs the notebooks' code but never renders a widget: a missing or broken
front-end extension ("Error displaying widget: model not found"), or an ``interact``
callback whose figure never redraws, passes nbval and fails every learner. This test
starts JupyterLab on loopback (see ``conftest.py``), opens each notebook of
``WIDGET_NOTEBOOKS`` in headless Chromium, clears its stored outputs and runs all
cells from the menus, checks that every widget rendered, then moves the controls
chosen by ``controls_to_move`` (by default the first control of each ``interact``)
and asserts that the figure changed, both in the ``<img>`` data and in the pixels
on screen. Screenshots before and after each move are kept in
``test-artifacts/browser/``.

Run alone with ``python3 -m pytest -m browser``; skip with ``-m "not browser"``.
"""

from __future__ import annotations

import hashlib
import io
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import matplotlib.image
import numpy as np
import pytest

pytestmark = pytest.mark.browser

REPO_ROOT = Path(__file__).resolve().parents[2]

#: Notebooks with ``interact`` widgets, as paths relative to the repository root.
#: The lessons' widget notebooks join this list as they are written; the fixture
#: stays as the smallest case with both kinds of control and two interacts.
WIDGET_NOTEBOOKS = [
    "tests/browser/fixtures/widget_smoke.ipynb",
    "notebooks/10_Explore_Roots_And_Responses.ipynb",
]


@dataclass(frozen=True)
class Control:
    """One control of an ``interact`` widget, found by position, not by name.

    ``kind`` is "slider" (any ipywidgets slider: Float, Int, FloatLog), "dropdown",
    or "first": the first slider of the ``interact``, else its first dropdown.
    ``index`` counts controls of that kind inside the ``interact``; ``interact``
    counts the notebook's ``interact`` widgets. Both start at 0, in document order.
    """

    kind: Literal["first", "slider", "dropdown"] = "first"
    index: int = 0
    interact: int = 0

    @property
    def label(self) -> str:
        return f"interact{self.interact}-{self.kind}{self.index}"


#: The controls to move, per notebook. A notebook not named here moves the first
#: control of each of its ``interact`` widgets.
CONTROLS_TO_MOVE: dict[str, tuple[Control, ...]] = {
    "tests/browser/fixtures/widget_smoke.ipynb": (
        Control("slider"),
        Control("dropdown"),
        Control("first", interact=1),  # the IntSlider of the decorator-form interact
    ),
    "notebooks/10_Explore_Roots_And_Responses.ipynb": (
        Control("first", interact=0),       # root locus explorer: the gap
        Control("first", interact=1),       # forced response explorer: the gap
        # the linked root/field explorer (rowcouple.pictures.linked_explorer), third interact:
        Control("slider", 0, interact=2),   # select another root (beta): locus ring, mode and field move
        Control("slider", 1, interact=2),   # the gap behind Fig. 6: the field changes
        Control("dropdown", 1, interact=2),  # coupling AC -> DC: the DC eigenvector's field
    ),
}


def controls_to_move(notebook: str, n_interacts: int) -> tuple[Control, ...]:
    """Which controls the test moves in ``notebook``, which shows ``n_interacts``."""
    default = tuple(Control("first", interact=i) for i in range(n_interacts))
    return CONTROLS_TO_MOVE.get(notebook, default)


# Texts that the widget manager writes in place of a widget it could not show.
WIDGET_ERROR_TEXTS = ("Error displaying widget", "model not found")
# Output areas of widget views. JupyterLab's own renderers (text, images, HTML,
# LaTeX, ...) mark their output with data-mime-type; the widget renderer does not.
WIDGET_VIEWS = ".jp-OutputArea-output:not([data-mime-type])"
STDERR_MIME = "application/vnd.jupyter.stderr"  # tracebacks and warnings alike
NOTEBOOK = ".jp-NotebookPanel:not(.lm-mod-hidden)"
RUN_TIMEOUT_MS = 60_000
REDRAW_TIMEOUT_MS = 30_000
WIDGETS_TIMEOUT_MS = 20_000

# The kernel as the status bar reports it ("No Kernel | Initializing" while the
# notebook loads, "Python 3 (ipykernel) | Idle" once connected and idle): the
# toolbar's execution indicator alone says "idle" before any kernel is there.
_JS_KERNEL_IDLE_FUNCTION = r"""
function kernelIdle(sel) {
  const panel = document.querySelector(sel);
  if (!panel || !panel.querySelector('.jp-Cell') || panel.querySelector('.jp-Spinner')) {
    return false;
  }
  const indicator = panel.querySelector('.jp-Notebook-ExecutionIndicator');
  const status = document.querySelector('#jp-main-statusbar [title^="Change kernel"]');
  if (!indicator || indicator.dataset.status !== 'idle' || !status) return false;
  const text = status.textContent.trim();
  return !/^No Kernel/.test(text) && /\|\s*Idle$/.test(text);
}
"""
_JS_KERNEL_IDLE = "(sel) => { %s; return kernelIdle(sel); }" % _JS_KERNEL_IDLE_FUNCTION

# Why the run is over: "done" (every code cell ran), "error" (an error or
# warning was written, and the run may have stopped there), "dialog" (JupyterLab
# asks something, e.g. which kernel to start); null while cells still run.
_JS_RUN_STATE = r"""
(sel) => {
  %s;
  if (document.querySelector('.jp-Dialog')) return 'dialog';
  if (!kernelIdle(sel)) return null;
  const panel = document.querySelector(sel);
  const prompts = [...panel.querySelectorAll('.jp-CodeCell .jp-InputPrompt')]
    .map((p) => p.textContent.trim());
  if (prompts.some((p) => p.includes('*'))) return null;
  if (prompts.every((p) => /^\[\d+\]:$/.test(p))) return 'done';
  return panel.querySelector('[data-mime-type="%s"]') ? 'error' : null;
}
""" % (_JS_KERNEL_IDLE_FUNCTION, STDERR_MIME)

# True once no cell shows an output or an execution count.
_JS_CLEARED = r"""
(sel) => {
  const panel = document.querySelector(sel);
  const prompts = [...panel.querySelectorAll('.jp-CodeCell .jp-InputPrompt')]
    .map((p) => p.textContent.trim());
  return !panel.querySelector('.jp-OutputArea-output')
      && prompts.every((p) => /^\[ ?\]:$/.test(p));
}
"""

# The widget-view outputs of the notebook and what became of each.
_JS_WIDGET_VIEWS = """
(sel) => [...document.querySelectorAll(sel + ' %s')].map((v) => ({
  rendered: v.querySelector('.jupyter-widgets') !== null,
  text: v.textContent.trim().slice(0, 200),
}))
""" % WIDGET_VIEWS

# True once every widget view rendered (or one was replaced by an error text).
_JS_WIDGETS_SETTLED = """
([sel, errors]) => {
  const views = [...document.querySelectorAll(sel + ' %s')];
  if (views.length === 0) return false;
  return views.every((v) => v.querySelector('.jupyter-widgets') !== null
      || errors.some((e) => v.textContent.includes(e)));
}
""" % WIDGET_VIEWS

# True once the output shows a loaded image whose data differs from `before`.
_JS_IMAGE_CHANGED = """
([output, before]) => {
  const img = output.querySelector('img');
  return img !== null && img.complete && img.naturalWidth > 0
      && img.getAttribute('src') !== before;
}
"""

_JS_IMAGE_LOADED = """
(output) => {
  const img = output.querySelector('img');
  return img !== null && img.complete && img.naturalWidth > 0;
}
"""


try:
    from playwright.sync_api import Error as PlaywrightError
    from playwright.sync_api import TimeoutError as PlaywrightTimeoutError
except ImportError:  # the fixtures skip the test (or fail it in CI) before these are used
    PlaywrightError = PlaywrightTimeoutError = Exception


def _slug(notebook: str) -> str:
    return Path(notebook).stem


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _pixels(png: bytes) -> np.ndarray:
    return matplotlib.image.imread(io.BytesIO(png), format="png")[..., :3]


def _changed_fraction(before: bytes, after: bytes) -> float:
    a, b = _pixels(before), _pixels(after)
    if a.shape != b.shape:
        return 1.0
    return float(np.any(a != b, axis=-1).mean())


def _wait_kernel_idle(page) -> None:
    page.wait_for_function(_JS_KERNEL_IDLE, arg=NOTEBOOK, timeout=RUN_TIMEOUT_MS)


def _clear_all_outputs(page) -> None:
    """Edit > Clear Outputs of All Cells, and wait until no output or count is left.

    Lessons keep their stored outputs, execution counts and maybe widget state, so
    before this a finished run and a notebook not yet run look the same.
    """
    page.get_by_role("menuitem", name="Edit", exact=True).click()
    page.locator('li[data-command="editmenu:clear-all"]').click()
    page.wait_for_function(_JS_CLEARED, arg=NOTEBOOK, timeout=RUN_TIMEOUT_MS)


def _run_all_cells(page) -> None:
    """Run > Run All Cells, as a learner would, and wait until the kernel is done."""
    page.get_by_role("menuitem", name="Run", exact=True).click()
    page.locator('li[data-command="runmenu:run-all"]').click()
    state = page.wait_for_function(
        _JS_RUN_STATE, arg=NOTEBOOK, timeout=RUN_TIMEOUT_MS
    ).json_value()
    if state == "dialog":
        pytest.fail("JupyterLab opened a dialog during Run All Cells: "
                    + page.locator(".jp-Dialog").first.inner_text(), pytrace=False)


def _assert_ran_cleanly(page) -> None:
    panel = page.locator(NOTEBOOK)
    problems = panel.locator(f'[data-mime-type="{STDERR_MIME}"]').all_inner_texts()
    assert not problems, "cells wrote errors or warnings:\n" + "\n---\n".join(problems)
    prompts = [p.strip() for p in panel.locator(".jp-CodeCell .jp-InputPrompt").all_inner_texts()]
    not_run = [i for i, p in enumerate(prompts) if not re.fullmatch(r"\[\d+\]:", p)]
    assert not not_run, f"code cells {not_run} did not run (prompts {prompts})"


def _assert_widgets_rendered(page) -> int:
    """Every widget view shows a widget, and there is an ``interact``; their count."""
    try:
        page.wait_for_function(
            _JS_WIDGETS_SETTLED, arg=[NOTEBOOK, list(WIDGET_ERROR_TEXTS)],
            timeout=WIDGETS_TIMEOUT_MS,
        )
    except PlaywrightTimeoutError:
        pass  # the report below says which widget is missing
    views = page.evaluate(_JS_WIDGET_VIEWS, NOTEBOOK)
    assert views, "the notebook shows no widget at all"
    broken = [v["text"] or "(nothing rendered)" for v in views if not v["rendered"]]
    assert not broken, f"{len(broken)} of {len(views)} widgets did not render: {broken}"
    text = page.locator(NOTEBOOK).inner_text()
    for error in WIDGET_ERROR_TEXTS:
        assert error not in text, f"the notebook shows {error!r}"
    n_interacts = page.locator(f"{NOTEBOOK} .widget-interact").count()
    assert n_interacts > 0, "the notebook shows widgets but no interact(...)"
    return n_interacts


_CONTROL_SELECTORS = {
    # (the control's container, the element inside it that takes the input)
    "slider": (".widget-slider", ".noUi-handle"),
    "dropdown": (".widget-dropdown", "select"),
}


def _locate(page, control: Control):
    """(the control with "first" resolved, its input element, its output area)."""
    interacts = page.locator(f"{NOTEBOOK} .widget-interact")
    count = interacts.count()
    assert count > control.interact, (
        f"{control.label}: the notebook has {count} interact widgets"
    )
    interact = interacts.nth(control.interact)
    if control.kind == "first":
        kinds = [k for k, (box, _) in _CONTROL_SELECTORS.items()
                 if interact.locator(box).count() > 0]
        assert kinds, (
            f"{control.label}: this interact has no slider and no dropdown; name the "
            "control to move in CONTROLS_TO_MOVE"
        )
        control = Control(kinds[0], control.index, control.interact)
    box, element = _CONTROL_SELECTORS[control.kind]
    boxes = interact.locator(box)
    assert boxes.count() > control.index, (
        f"{control.label}: the interact has {boxes.count()} {control.kind} controls"
    )
    # interact() puts its Output widget after the controls, as a direct child.
    output = interact.locator(":scope > .widget-output").last
    return control, boxes.nth(control.index).locator(element).first, output


def _move(page, control: Control, element) -> tuple[str, str]:
    """Change the control's value from the keyboard or the option list; (old, new)."""
    if control.kind == "slider":
        old = element.get_attribute("aria-valuenow")
        at_max = old == element.get_attribute("aria-valuemax")
        element.focus()
        element.press("ArrowLeft" if at_max else "ArrowRight")
        _wait_or_fail(
            page,
            "([handle, old]) => handle.getAttribute('aria-valuenow') !== old",
            [element.element_handle(), old],
            5_000,
            f"{control.label}: the slider stayed at {old} after a key press",
        )
        new = element.get_attribute("aria-valuenow")
    else:
        old = element.input_value()
        values = element.locator("option").evaluate_all("os => os.map((o) => o.value)")
        others = [v for v in values if v != old]
        assert others, f"{control.label}: the dropdown has a single option {values}"
        element.select_option(others[0])
        new = element.input_value()
    assert new != old, f"{control.label}: the value stayed at {old!r} after the move"
    return old, new


def _wait_or_fail(page, predicate: str, arg, timeout_ms: float, message: str) -> None:
    """Wait for a JavaScript predicate; on time-out, fail with ``message`` alone."""
    try:
        page.wait_for_function(predicate, arg=arg, timeout=timeout_ms)
        return
    except PlaywrightTimeoutError:
        pass
    pytest.fail(message, pytrace=False)


def _move_and_check_redraw(page, notebook: str, control: Control, artifacts_dir: Path) -> None:
    control, element, output = _locate(page, control)
    output.scroll_into_view_if_needed()
    _wait_or_fail(
        page, _JS_IMAGE_LOADED, output.element_handle(), REDRAW_TIMEOUT_MS,
        f"{control.label}: the interact's output shows no image",
    )
    before_src = output.locator("img").first.get_attribute("src")
    before_png = output.screenshot()
    stem = f"{_slug(notebook)}-{control.label}"
    (artifacts_dir / f"{stem}-before.png").write_bytes(before_png)

    old, new = _move(page, control, element)
    _wait_or_fail(
        page, _JS_IMAGE_CHANGED, [output.element_handle(), before_src], REDRAW_TIMEOUT_MS,
        f"{control.label}: moved {old!r} -> {new!r}, but the figure did not change "
        f"within {REDRAW_TIMEOUT_MS / 1000:.0f} s",
    )
    _wait_kernel_idle(page)  # the callback finished: nothing more will be drawn
    after_png = output.screenshot()
    (artifacts_dir / f"{stem}-after.png").write_bytes(after_png)

    changed = _changed_fraction(before_png, after_png)
    assert changed > 0.0, (
        f"{control.label}: moved {old!r} -> {new!r}, the <img> data changed but the "
        "output looks the same on screen"
    )


def _screenshot_widgets(page, path: Path) -> None:
    """The page, scrolled to the first interact (else the last cell), whatever failed."""
    try:
        interacts = page.locator(f"{NOTEBOOK} .widget-interact")
        cells = page.locator(f"{NOTEBOOK} .jp-Cell")
        target = interacts.first if interacts.count() else cells.last if cells.count() else None
        if target is not None:
            target.scroll_into_view_if_needed(timeout=2_000)
    except PlaywrightError:
        pass  # a screenshot of wherever the page is still helps
    page.screenshot(path=str(path))


@pytest.mark.parametrize("notebook", WIDGET_NOTEBOOKS, ids=_slug)
def test_widgets_render_and_redraw(notebook, lab_page, jupyter_lab, artifacts_dir):
    path = REPO_ROOT / notebook
    assert path.is_file(), f"{notebook} is listed in WIDGET_NOTEBOOKS but does not exist"
    digest = _sha256(path)
    for stale in artifacts_dir.glob(f"{_slug(notebook)}-*"):
        stale.unlink()
    page = lab_page
    page_errors: list[str] = []
    console: list[str] = []
    page.on("pageerror", lambda exc: page_errors.append(str(exc)))
    page.on("console", lambda msg: console.append(f"[{msg.type}] {msg.text}"))
    try:
        page.goto(jupyter_lab.lab_url(notebook))
        page.wait_for_selector(NOTEBOOK, timeout=RUN_TIMEOUT_MS)
        _wait_kernel_idle(page)
        _clear_all_outputs(page)
        _run_all_cells(page)
        _assert_ran_cleanly(page)
        n_interacts = _assert_widgets_rendered(page)
        for control in controls_to_move(notebook, n_interacts):
            _move_and_check_redraw(page, notebook, control, artifacts_dir)
        assert not page_errors, f"uncaught errors in the page: {page_errors}"
    finally:
        _screenshot_widgets(page, artifacts_dir / f"{_slug(notebook)}-notebook.png")
        (artifacts_dir / f"{_slug(notebook)}-console.log").write_text("\n".join(console) + "\n")
    assert _sha256(path) == digest, f"{notebook} was modified on disk by the test run"
