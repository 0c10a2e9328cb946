"""The notebook index never drifts, kernels are portable, and the paper's equations are covered.

* ``tools/make_index.py --check`` must find nothing to change: the index notebook,
  the navigation cells and the kernelspecs are regenerated from the notebooks, so a
  new or renamed notebook without a rerun of the script fails here.
* Every notebook runs on the kernel named ``python3`` (a custom kernel name breaks a
  headless run with NoSuchKernel).
* The paper's equations are cited in the notebooks' markdown as "Eq. (N)" or
  "Eqs. (N", so a reader holding the paper can search for them.
"""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
SCRIPT = ROOT / "tools" / "make_index.py"
NAME_RE = re.compile(r"^\d{2}_[A-Za-z0-9][A-Za-z0-9_]*\.ipynb$")
# "Eq. (12)", "Eqs. (4)–(8)"; not "Eq. (3.8)", which numbers equations of another source.
CITATION_RE = re.compile(r"Eqs?\.\s*\((\d+)(?![\d.])")
LIST_ITEM_RE = re.compile(r"^(\d+)(?:\s*[–-]\s*(\d+))?$")

#: Equations derived in notebooks 01 (1-9, 12, 13, 23, 24), 02 (10, 11, 14, 15)
#: and 04 (16-22): every equation of the paper.
EQUATIONS_COVERED = list(range(1, 25))
EQUATIONS_TODO: list[int] = []
ALL_EQUATIONS = list(range(1, 25))


def notebook_paths():
    return sorted(p for p in NOTEBOOKS.glob("*.ipynb") if NAME_RE.match(p.name))


def load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def markdown_of(nb):
    return "\n".join("".join(c["source"]) if isinstance(c["source"], list) else c["source"]
                     for c in nb["cells"] if c["cell_type"] == "markdown")


def cited_equations():
    """Equation numbers cited as "Eq. (N)" or "Eqs. (N" in any notebook's markdown."""
    found = set()
    for path in notebook_paths():
        found.update(int(n) for n in CITATION_RE.findall(markdown_of(load(path))))
    return found


def parse_equation_list(text):
    """'1–9, 12, 23' -> {1, ..., 9, 12, 23}; '—' -> empty set.

    Only plain numbers and ranges count; an item of free text (such as
    "— (input to Eqs. 16–22)") claims no equation.
    """
    numbers = set()
    for part in re.split(r"\s*,\s*", text.strip()):
        m = LIST_ITEM_RE.match(part)
        if m:
            lo = int(m.group(1))
            numbers.update(range(lo, int(m.group(2) or lo) + 1))
    return numbers


def test_notebooks_exist():
    names = [p.name for p in notebook_paths()]
    assert "00_Index.ipynb" in names and len(names) > 1, names


def test_index_and_navigation_are_up_to_date():
    result = subprocess.run([sys.executable, str(SCRIPT), "--check"], cwd=ROOT,
                            capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == 0, (
        f"tools/make_index.py --check exited {result.returncode}; run "
        f"`python3 tools/make_index.py` and commit the result.\n{result.stdout}{result.stderr}")


@pytest.mark.parametrize("path", notebook_paths(), ids=lambda p: p.name)
def test_kernelspec_is_python3(path):
    spec = load(path)["metadata"].get("kernelspec", {})
    assert spec.get("name") == "python3", spec
    assert spec.get("language") == "python", spec


@pytest.mark.parametrize("path", notebook_paths(), ids=lambda p: p.name)
def test_listed_equations_are_cited_in_the_notebook(path):
    """What the index claims a notebook covers (its metadata) is cited in its text."""
    nb = load(path)
    listed = parse_equation_list(nb["metadata"].get("rowcouple", {}).get("equations", "—"))
    cited = {int(n) for n in CITATION_RE.findall(markdown_of(nb))}
    assert listed <= cited, f"listed in metadata but never cited: {sorted(listed - cited)}"


def test_covered_equations_are_cited():
    missing = sorted(set(EQUATIONS_COVERED + EQUATIONS_TODO) - cited_equations())
    assert not missing, f'equations never cited as "Eq. (N)" in the notebooks: {missing}'


def test_every_equation_of_the_paper_is_cited():
    missing = sorted(set(ALL_EQUATIONS) - cited_equations())
    assert not missing, f"not yet cited: {missing}"


def test_parse_equation_list():
    assert parse_equation_list("1–9, 12, 13, 23, 24") == set(range(1, 10)) | {12, 13, 23, 24}
    assert parse_equation_list("—") == set()
    assert parse_equation_list("16-22") == set(range(16, 23))
    assert parse_equation_list("— (isolated-row input to Eqs. 16–22)") == set()
    assert CITATION_RE.findall("Eqs. (4)–(8), Eq. (12) and Whitehead's Eq. (3.8)") == ["4", "12"]
