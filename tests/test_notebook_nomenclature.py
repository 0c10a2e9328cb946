"""The notebooks' symbols against docs/nomenclature.md: one symbol, one meaning.

What can be checked mechanically:

* the table's "notebooks" column gives every symbol one row only;
* every Greek letter in the notebooks' markdown mathematics is in the table or in the
  list of symbols of one derivation (``<!-- local-symbols -->``), and a local symbol is
  used only by the notebooks that list names for it;
* $R$ never stands alone (it is $R^\\pm$, a reflection coefficient, or $R_s$, the root of
  the discriminant);
* the stored outputs name the coupling measure and the scattering matrix as the text does.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOC = (ROOT / "docs" / "nomenclature.md").read_text(encoding="utf-8")
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))[1:]          # not the index
GREEK = ("alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa lambda mu nu xi pi "
         "varpi rho varrho sigma varsigma tau upsilon phi varphi chi psi omega Gamma Delta Theta Lambda Xi Pi "
         "Sigma Upsilon Phi Psi Omega").split()
GREEK_RE = re.compile(r"\\(" + "|".join(sorted(GREEK, key=len, reverse=True)) + r")(?![A-Za-z])")
MATH_RE = re.compile(r"\$\$(.+?)\$\$|\$(.+?)\$", re.S)


def _between(text, start, end):
    return text.split(start, 1)[1].split(end, 1)[0]


def _rows(block):
    lines = [ln for ln in block.splitlines() if ln.startswith("|") and not ln.startswith("|---")]
    return [[c.strip() for c in re.split(r"(?<!\\)\|", ln.strip().strip("|"))] for ln in lines[1:]]


MAIN = _between(DOC, "<!-- nomenclature-table", "<!-- end-nomenclature-table -->")
LOCAL = _between(DOC, "<!-- local-symbols -->", "<!-- end-local-symbols -->")


def local_symbols():
    """``{greek command: set of notebook numbers}`` of the list of local symbols."""
    out = {}
    for symbol, notebooks, _ in _rows(LOCAL):
        numbers = set(re.findall(r"\d\d", notebooks))
        for name in GREEK_RE.findall(symbol):
            out.setdefault(name, set()).update(numbers)
    return out


def markdown_math(nb):
    text = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    text = re.sub(r"`[^`]*`", "", text)                       # code spans are code, not symbols
    return [a or b for a, b in MATH_RE.findall(text)]


def test_one_symbol_one_row():
    seen = {}
    for row in _rows(MAIN):
        for chunk in re.findall(r"\$([^$]+)\$", row[1]):
            symbol = chunk.split("=")[0].strip().replace(" ", "")
            assert symbol not in seen, f"{symbol} has two meanings: {seen[symbol]!r} and {row[3]!r}"
            seen[symbol] = row[3]


def test_local_symbols_are_not_global_ones():
    main_greek = set(GREEK_RE.findall(" ".join(r[1] for r in _rows(MAIN))))
    for name in local_symbols():
        if name in ("kappa",):                 # only with subscripts: kappa_0, kappa_1, kappa_v
            continue
        assert name not in main_greek, f"\\{name} is in both tables"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name[:2])
def test_greek_letters_are_in_the_nomenclature(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    allowed = set(GREEK_RE.findall(MAIN))
    local = local_symbols()
    number = path.name[:2]
    for math in markdown_math(nb):
        for name in GREEK_RE.findall(math):
            if name in allowed and name not in local:
                continue
            assert name in allowed or number in local.get(name, set()), (
                f"{path.name}: \\{name} (in ${math.strip()[:60]}$) is in neither table of docs/nomenclature.md "
                f"for this notebook")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name[:2])
def test_r_never_stands_alone(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    for math in markdown_math(nb):
        for m in re.finditer(r"(?<![\\A-Za-z{])R(?![A-Za-z])", math):
            after = math[m.end():m.end() + 5]
            assert after.startswith("_") or re.match(r"\^(\\pm|\\mp|\+|-|\{\\pm\}|\{[+-]\})", after), (
                f"{path.name}: R alone in ${math.strip()[:60]}$ (write R_s or R^\\pm)")


def test_outputs_name_symbols_as_the_text_does():
    def outputs(nn):
        (path,) = (ROOT / "notebooks").glob(f"{nn}_*.ipynb")
        nb = json.loads(path.read_text(encoding="utf-8"))
        return "\n".join("".join(o.get("text", "")) + "".join(o.get("data", {}).get("text/plain", ""))
                         for c in nb["cells"] if c["cell_type"] == "code" for o in c.get("outputs", []))
    assert "kappa" not in outputs("07"), "notebook 07 prints kappa for the coupling measure eps_l"
    assert not re.search(r"\bS \(rows", outputs("04")), "notebook 04 prints S for the scattering matrix Sigma"
    for nn in ("02", "05", "09"):
        assert not re.search(r"(?<![\w_])R\^2", outputs(nn)), f"notebook {nn} prints R^2 for R_s^2"
