"""docs/nomenclature.md names only things that exist in the package, and the index shows it."""

import dataclasses
import importlib
import inspect
import json
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "nomenclature.md"


def table_rows():
    text = DOC.read_text()
    body = text.split("<!-- nomenclature-table")[1].split("<!-- end-nomenclature-table -->")[0]
    rows = [ln for ln in body.splitlines() if ln.startswith("|") and not ln.startswith("|---")]
    header, *rows = rows
    assert [c.strip() for c in header.strip("|").split("|")] == [
        "paper", "notebooks", "code", "meaning", "units, normalisation"]
    return [[c.strip() for c in re.split(r"(?<!\\)\|", ln.strip().strip("|"))] for ln in rows]


def code_names():
    names = []
    for row in table_rows():
        names += re.findall(r"`([^`]+)`", row[2])
    return names


def resolve(name):
    """Import the longest module prefix, then walk attributes, dataclass fields or parameters."""
    m = re.fullmatch(r"([\w.]+)(?:\((\w+)\))?", name)
    assert m, f"malformed code name {name!r}"
    dotted, param = m.groups()
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
            break
        except ModuleNotFoundError:
            continue
    else:
        raise AssertionError(f"{name}: no importable module")
    for attr in parts[cut:]:
        if hasattr(obj, attr):
            obj = getattr(obj, attr)
        elif dataclasses.is_dataclass(obj) and attr in {f.name for f in dataclasses.fields(obj)}:
            return True
        elif inspect.isclass(obj) and attr in inspect.signature(obj.__init__).parameters:
            return True  # constructor argument stored under the same name
        else:
            raise AssertionError(f"{name}: {attr!r} not found")
    if param is not None:
        assert param in inspect.signature(obj).parameters, f"{name}: no parameter {param!r}"
    return True


def test_table_has_every_overloaded_symbol_resolved():
    notebook_symbols = " ".join(row[1] for row in table_rows())
    for sym in (r"$S_j$", r"$\Sigma_k$", r"$\gamma_j$", r"$W$", r"$\mathcal W$", r"$R_s^2$", r"$\mu$",
                r"$\chi_k^\pm$", r"$P$", r"$L_a$", r"$m_b$", r"$\bar k$", r"$\varepsilon_l$"):
        assert sym in notebook_symbols, f"{sym} missing from the notebook column"


@pytest.mark.parametrize("name", code_names())
def test_code_name_exists(name):
    assert resolve(name)


def test_index_renders_the_table():
    nb = json.loads((ROOT / "notebooks" / "00_Index.ipynb").read_text())
    text = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    assert "## Nomenclature" in text
    for row in table_rows():
        assert row[3] in text, f"index lacks the nomenclature row {row[3]!r}"
