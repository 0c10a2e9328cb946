"""Numbers quoted in the notebooks' markdown agree with the stored outputs they describe.

A markdown cell that quotes a computed number lists it in its metadata,

    "rowcouple": {"quotes": [["neutral-imc", "0.048"], ["run-time", "5", 3]]}

and the code cell whose output it describes carries the tag ``quoted:neutral-imc``.
For each entry the quoted text must appear in the markdown, and the tagged cell's stored
output must hold a number that rounds to it at the precision it is quoted with (or, with
a third element f, a number within a factor f of it: a run time). A notebook that states
how long it takes to run must quote a measured run time that way.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
NUMBER = re.compile(r"(?<![\w.])[-+\u2212]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
RUN_TIME = re.compile(r"\bto run\b|\bof computing\b", re.I)


def _text(cell):
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _outputs(cell):
    parts = []
    for o in cell.get("outputs", []):
        if o["output_type"] == "stream":
            parts.append("".join(o["text"]))
        elif "data" in o and "text/plain" in o["data"]:
            parts.append("".join(o["data"]["text/plain"]))
    return "\n".join(parts)


def _numbers(text):
    return [t.replace("\u2212", "-") for t in NUMBER.findall(text)]


def _matches(quoted, shown, factor=None):
    q = float(quoted)
    if factor is not None:
        return any(float(x) > 0 and float(x) / factor <= q <= float(x) * factor for x in shown)
    decimals = len(quoted.split(".")[1]) if "." in quoted else 0
    return any(abs(float(x) - q) <= 0.5000001 * 10.0 ** -decimals for x in shown)


def quotes(nb):
    """``[(markdown cell index, source key, quoted text, factor)]``."""
    out = []
    for i, cell in enumerate(nb["cells"]):
        for entry in cell.get("metadata", {}).get("rowcouple", {}).get("quotes", []):
            out.append((i, entry[0], entry[1], entry[2] if len(entry) > 2 else None))
    return out


def sources(nb):
    found = {}
    for i, cell in enumerate(nb["cells"]):
        for tag in cell.get("metadata", {}).get("tags", []):
            if tag.startswith("quoted:"):
                assert tag[7:] not in found, f"two cells are tagged {tag}"
                found[tag[7:]] = i
    return found


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name[:2])
def test_quoted_numbers_match_the_stored_outputs(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    src = sources(nb)
    for i, key, quoted, factor in quotes(nb):
        assert quoted in _numbers(_text(nb["cells"][i])), f"{path.name} cell {i}: {quoted} is not in its text"
        assert key in src, f"{path.name} cell {i}: no code cell is tagged quoted:{key}"
        shown = _numbers(_outputs(nb["cells"][src[key]]))
        assert _matches(quoted, shown, factor), (
            f"{path.name} cell {i} quotes {quoted} from cell {src[key]} (quoted:{key}), whose stored output "
            f"shows {shown[:12]}: the text is stale")
    used = {key for _, key, _, _ in quotes(nb)}
    assert set(src) <= used, f"{path.name}: cells tagged quoted: that no markdown quotes: {set(src) - used}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name[:2])
def test_stated_run_times_are_measured(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    for i, cell in enumerate(nb["cells"]):
        if cell["cell_type"] == "markdown" and RUN_TIME.search(_text(cell)) and "navigation" not in \
                cell.get("metadata", {}).get("tags", []):
            timed = [q for q in quotes(nb) if q[0] == i and q[3] is not None]
            assert timed, f"{path.name} cell {i} states a run time without quoting a measured one"


def test_the_matcher():
    assert _matches("0.048", ["0.0482", "0.0779"]) and _matches("0.078", ["0.0482", "0.0779"])
    assert _matches("0.05", ["0.0482"])                              # rounds to the quoted precision
    assert not _matches("0.07", ["0.0779"])
    assert _matches("5", ["4.2"], factor=3) and not _matches("30", ["4.2"], factor=3)
