"""Every notebook has the parts an instructor looks for, in order, and stays small.

* a "What it means" section and exercises that a checker marks;
* numbered sections in order (``## 3`` after ``## 2``, ``### 2.1`` under ``## 2``);
* no code after the references (timings come before them);
* under 1 MB on disk, and a core-path notebook at most 4,500 words of prose.
"""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))[1:]          # not the index
MAX_BYTES = 1_000_000
MAX_CORE_WORDS = 4500


def _make_index():
    spec = importlib.util.spec_from_file_location("make_index", ROOT / "tools" / "make_index.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def _text(cell):
    return "".join(cell["source"])


def _prose(nb):
    return [_text(c) for c in nb["cells"] if c["cell_type"] == "markdown"
            and "navigation" not in c.get("metadata", {}).get("tags", [])]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name[:2])
def test_what_it_means_and_checked_exercises(path):
    nb = _load(path)
    heads = [ln for t in _prose(nb) for ln in t.splitlines() if ln.startswith("#")]
    assert "## What it means" in heads, f"{path.name}: no 'What it means'"
    assert "## Exercises" in heads, f"{path.name}: no exercises"
    assert heads.index("## What it means") < heads.index("## Exercises")
    code = "\n".join(_text(c) for c in nb["cells"] if c["cell_type"] == "code")
    assert re.search(r"check_exercise\(|check_scan_row\(", code), f"{path.name}: exercises without a checker"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name[:2])
def test_sections_in_order(path):
    nb = _load(path)
    major = 0
    for text in _prose(nb):
        for line in text.splitlines():
            m2 = re.match(r"^## (\d+)\.", line)
            m3 = re.match(r"^### (\d+)\.(\d+)", line)
            if m2:
                number = int(m2.group(1))
                assert number == major + 1, f"{path.name}: '{line}' after section {major}"
                major = number
            elif m3:
                assert int(m3.group(1)) == major, f"{path.name}: '{line}' inside section {major}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name[:2])
def test_no_code_after_the_references(path):
    cells = _load(path)["cells"]
    starts = [i for i, c in enumerate(cells) if c["cell_type"] == "markdown" and _text(c).startswith("## References")]
    if starts:
        assert not [c for c in cells[starts[0]:] if c["cell_type"] == "code"], \
            f"{path.name}: a code cell (timings?) after the references"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name[:2])
def test_size_and_length(path):
    assert path.stat().st_size < MAX_BYTES, f"{path.name}: {path.stat().st_size / 1e6:.2f} MB"
    nb = _load(path)
    make_index = _make_index()
    study = nb["metadata"].get("rowcouple", {}).get("path") or make_index.STUDY_PLAN.get(path.name[:2], ("optional",))[0]
    if study == "core":
        words = sum(len(t.split()) for t in _prose(nb))
        assert words <= MAX_CORE_WORDS, f"{path.name}: {words} words of prose on the core path"
