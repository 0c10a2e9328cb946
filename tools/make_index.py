#!/usr/bin/env python3
"""Regenerate the notebook index and the prev/next links of every notebook.

Reads every ``notebooks/NN_*.ipynb`` (NN two digits; ``00`` is the index) and

* takes each notebook's title (its first markdown heading) and the entry
  ``rowcouple`` of its notebook metadata, ``{"equations": "1–9", "figures": "—"}``
  (optionally ``"path"``: core/optional and ``"time"``, else from ``STUDY_PLAN``);
* rewrites ``notebooks/00_Index.ipynb`` from them (what the package teaches, the
  reading order and the core path, the table of notebooks with core/optional, the
  time on task and the paper's equations and figures, the nomenclature table of
  ``docs/nomenclature.md``,
  how to run a notebook as a test, a link to the README);
* rewrites in every notebook a final markdown cell tagged ``navigation`` with the
  previous / index / next links (creating it if missing, moving it to the end);
* sets every notebook's kernelspec to ``python3`` ("Python 3 (ipykernel)").

Nothing is executed and outputs are left as they are. The files are read and
written with the standard ``json`` module in exactly the layout nbformat (and so
``jupyter nbconvert`` and JupyterLab) writes, so a notebook that is already up to
date is left byte for byte unchanged.

Usage::

    python3 tools/make_index.py            # rewrite what is out of date
    python3 tools/make_index.py --check    # exit 1 if anything would change

Exit status: 0 up to date (or rewritten), 1 with ``--check`` when something would
change, 2 when a notebook cannot be indexed (no title, no ``rowcouple`` metadata,
two notebooks with one number).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
INDEX_NAME = "00_Index.ipynb"
NAME_RE = re.compile(r"^(\d{2})_[A-Za-z0-9][A-Za-z0-9_]*\.ipynb$")
HEADING_RE = re.compile(r"^\s{0,3}#{1,6}\s+(.+?)\s*#*\s*$")
NAV_TAG = "navigation"
METADATA_KEY = "rowcouple"
METADATA_FIELDS = ("equations", "figures")
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
INDEX_METADATA = {"equations": "—", "figures": "—"}
NOMENCLATURE = ROOT / "docs" / "nomenclature.md"
TABLE_START, TABLE_END = "<!-- nomenclature-table", "<!-- end-nomenclature-table -->"

#: The core path and the time a student needs for each notebook (reading, running,
#: the exercises), by notebook number. A notebook may override its entry with the
#: optional metadata fields ``"path"`` (``"core"`` or ``"optional"``) and ``"time"``.
#: Estimates: about 40 words of derivation a minute, plus the cells and exercises.
STUDY_PLAN = {
    "01": ("core", "2 h"),
    "02": ("core", "2 h"),
    "03": ("core", "2.5 h"),
    "04": ("core", "2.5 h"),
    "05": ("optional", "1.5 h"),
    "06": ("core", "2 h"),
    "07": ("core", "2 h (the hysteresis section is optional)"),
    "08": ("core", "2 h"),
    "09": ("optional", "3 h"),
    "10": ("optional", "45 min"),
    "11": ("optional", "2 h"),
    "12": ("optional", "1.5 h"),
    "13": ("optional", "1.5 h"),
}
DEFAULT_PLAN = ("optional", "—")


class NotebookError(Exception):
    """A notebook that cannot be indexed (the message says which and why)."""


# ----------------------------------------------------------------------- file layout
def dumps(nb: dict) -> str:
    """The notebook as nbformat writes it: sorted keys, indent 1, final newline."""
    return json.dumps(nb, indent=1, sort_keys=True, separators=(",", ": "),
                      ensure_ascii=False) + "\n"


def source_lines(text: str) -> list[str]:
    """A cell source as nbformat stores it: a list of lines keeping their newlines."""
    return text.splitlines(keepends=True)


def cell_text(cell: dict) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def markdown_cell(text: str, cell_id: str, nb_minor: int, tags=()) -> dict:
    cell = {"cell_type": "markdown", "metadata": {}, "source": source_lines(text)}
    if tags:
        cell["metadata"]["tags"] = list(tags)
    if nb_minor >= 5:                       # cell ids exist from nbformat 4.5 on
        cell["id"] = cell_id
    return cell


# ------------------------------------------------------------------------- reading
def notebook_paths(folder: Path = NOTEBOOKS) -> list[Path]:
    """``NN_*.ipynb`` in ``folder`` (not in subfolders such as checkpoints), by number."""
    found = sorted(p for p in folder.glob("*.ipynb") if NAME_RE.match(p.name))
    numbers: dict[str, Path] = {}
    for p in found:
        nn = p.name[:2]
        if nn in numbers:
            raise NotebookError(f"two notebooks share the number {nn}: {numbers[nn].name} and {p.name}")
        numbers[nn] = p
    return found


def title_of(nb: dict, name: str) -> str:
    """Text of the first markdown heading of the notebook."""
    for cell in nb.get("cells", []):
        if cell.get("cell_type") != "markdown":
            continue
        for line in cell_text(cell).splitlines():
            m = HEADING_RE.match(line)
            if m:
                return m.group(1)
    raise NotebookError(f"{name}: no markdown heading to use as the title")


def paper_metadata(nb: dict, name: str) -> dict:
    """The notebook's ``rowcouple`` metadata: the paper's equations and figures it covers."""
    meta = nb.get("metadata", {}).get(METADATA_KEY)
    missing = [f for f in METADATA_FIELDS
               if not isinstance(meta, dict) or not isinstance(meta.get(f), str) or not meta[f].strip()]
    if missing:
        raise NotebookError(
            f"{name}: notebook metadata needs {METADATA_KEY!r} with string entries "
            f"{', '.join(repr(f) for f in METADATA_FIELDS)} (missing: {', '.join(missing)}); "
            f'e.g. "{METADATA_KEY}": {{"equations": "10, 11, 14, 15", "figures": "—"}}')
    out = {f: meta[f].strip() for f in METADATA_FIELDS}
    path, time = STUDY_PLAN.get(name[:2], DEFAULT_PLAN)
    path, time = meta.get("path", path), meta.get("time", time)
    if path not in ("core", "optional"):
        raise NotebookError(f"{name}: metadata 'path' must be 'core' or 'optional', got {path!r}")
    out.update(study=path, time=time)
    return out


def nomenclature_table(path: Path = NOMENCLATURE) -> str:
    """The symbol table of ``docs/nomenclature.md`` (the rows between its markers)."""
    if not path.exists():
        return "*(docs/nomenclature.md is missing)*"
    text = path.read_text(encoding="utf-8")
    if TABLE_START not in text or TABLE_END not in text:
        raise NotebookError(f"{path.name}: no nomenclature table between its markers")
    body = text.split(TABLE_START, 1)[1].split("-->", 1)[1].split(TABLE_END, 1)[0]
    return body.strip()


# -------------------------------------------------------------------------- writing
def navigation_text(entries: list[dict], k: int) -> str:
    """Markdown of the navigation cell of notebook ``entries[k]``."""
    parts = []
    if k > 0:
        prev = entries[k - 1]
        label = "Index" if prev["name"] == INDEX_NAME else f"{prev['number']} {prev['title']}"
        parts.append(f"[← {label}]({prev['name']})")
    if k > 1:
        parts.append(f"[Index]({INDEX_NAME})")
    if k + 1 < len(entries):
        nxt = entries[k + 1]
        parts.append(f"[{nxt['number']} {nxt['title']} →]({nxt['name']})")
    return "---\n\n" + " · ".join(parts)


def with_navigation(nb: dict, text: str) -> dict:
    """Drop every cell tagged ``navigation`` and append the new one at the end."""
    cells = nb.get("cells", [])
    is_nav = [NAV_TAG in c.get("metadata", {}).get("tags", []) for c in cells]
    old = [c for c, nav in zip(cells, is_nav) if nav]
    keep = [c for c, nav in zip(cells, is_nav) if not nav]
    cell_id = old[-1].get("id", NAV_TAG) if old else NAV_TAG
    if not old and any(c.get("id") == cell_id for c in keep):
        cell_id = NAV_TAG + "-links"
    nb["cells"] = keep + [markdown_cell(text, cell_id, nb.get("nbformat_minor", 0), (NAV_TAG,))]
    return nb


def with_kernelspec(nb: dict) -> dict:
    nb.setdefault("metadata", {})["kernelspec"] = dict(KERNELSPEC)
    return nb


def _table_cell(text: str) -> str:
    return text.replace("|", r"\|")


def index_notebook(entries: list[dict]) -> dict:
    """The whole index notebook (markdown cells only), built from the other notebooks."""
    lessons = [e for e in entries if e["name"] != INDEX_NAME]
    order = "\n".join(f"{k}. [{e['title']}]({e['name']})" for k, e in enumerate(lessons, 1))
    rows = "\n".join(
        f"| {e['number']} | [{_table_cell(e['title'])}]({e['name']}) "
        f"| {'**core**' if e['study'] == 'core' else 'optional'} | {_table_cell(e['time'])} "
        f"| {_table_cell(e['equations'])} | {_table_cell(e['figures'])} |"
        for e in lessons)
    core = [e for e in lessons if e["study"] == "core"]
    core_path = " → ".join(f"[{e['number']}]({e['name']})" for e in core)
    first = lessons[0]["name"] if lessons else "NN_Title.ipynb"
    cells = [
        ("index-title",
         "# rowcouple notebooks: blade row interaction in flutter and forced response\n\n"
         "*This page is generated by `tools/make_index.py`; edit the notebooks (their first "
         "heading and their `rowcouple` metadata) and run the script, not this page.*"),
        ("index-teaches",
         "## What the package teaches\n\n"
         "`rowcouple` rebuilds D. H. Buffum's 1995 model of how neighbouring blade rows change "
         "the flutter stability and the forced response of a row in a turbomachine:\n\n"
         "- each row is a row of identical blades twisting in one torsional degree of freedom, "
         "and its equation of motion is written with nondimensional aerodynamic influence "
         "coefficients;\n"
         "- the unsteady aerodynamics of every row alone comes from a linearised flat-plate "
         "cascade (Whitehead's LINSUB method);\n"
         "- the rows talk to each other through the acoustic and vorticity waves that cross the "
         "gaps, each seen at its own frequency in each row's moving frame;\n"
         "- put together, these give the isolated (NC), aerodynamically coupled (AC) and "
         "dynamically coupled (DC) flutter roots and the coupled forced response of the paper's "
         "two three-row configurations.\n\n"
         "The physics lives once in the package `rowcouple/` and is tested in `tests/`; every "
         "notebook derives a piece of it, calls the package, checks the result with `assert`, "
         "and plots it."),
        ("index-order",
         "## Reading order\n\n"
         "Read the notebooks in their numbered order; each one says in *What you'll need* which "
         "earlier notebooks it builds on.\n\n" + order + "\n\n"
         "**The core path** reads straight through the model: " + core_path + ". The optional "
         "notebooks, and the sections headed *Optional* inside the core ones, are detours: "
         "the validation against Kaji & Okazaki, the model's assumptions relaxed, the evidence "
         "for why the published figures differ (notebooks 06 and 08 say where and why on the "
         "core path), what one mode misses, and the cascade solver verified in depth. Nothing "
         "on the core path depends on them. A course plan, learning outcomes and the graded assignments are in "
         "[docs/teaching.md](../docs/teaching.md)."),
        ("index-table",
         "## Notebooks, equations and figures\n\n"
         "Equation and figure numbers are those of the paper (Buffum 1995); \"—\" means none. "
         "*Time* is an estimate of a student's time on task: reading, running and the exercises.\n\n"
         "| # | Notebook | Path | Time | Equations | Figures |\n"
         "|---|---|---|---|---|---|\n" + rows),
        ("index-nomenclature",
         "## Nomenclature\n\n"
         "One symbol, one meaning, in every notebook (from "
         "[docs/nomenclature.md](../docs/nomenclature.md), which also states the conventions). "
         "Errata of the printed paper that the notebooks rely on are collected in "
         "[docs/paper-notes.md](../docs/paper-notes.md).\n\n" + nomenclature_table()),
        ("index-testing",
         "## Running a notebook as a test\n\n"
         "Every notebook is also a test: its numerical claims are `assert` statements, and "
         "[nbval](https://github.com/computationalmodelling/nbval) runs it from a fresh "
         "kernel against the installed package:\n\n"
         "```bash\n"
         f"python3 -m pytest --nbval-lax --nbval-current-env notebooks/{first}\n"
         "```\n\n"
         "`python3 -m pytest` from the repository root runs the unit tests and every notebook "
         "(the options above are the defaults in `pyproject.toml`).\n\n"
         "`--nbval-lax` fails on any error but compares stored outputs only in cells tagged "
         "`nbval-check-output`; cells whose output differs between machines are tagged "
         "`nbval-ignore-output`. After adding or renaming a notebook, regenerate this page and "
         "the navigation links, and check that nothing drifted:\n\n"
         "```bash\n"
         "python3 tools/make_index.py\n"
         "python3 tools/make_index.py --check   # non-zero exit if anything would change\n"
         "```"),
        ("index-readme",
         "## More\n\n"
         "Installation, the command line interface, the conventions and how to cite the paper "
         "are in the [README](../README.md)."),
    ]
    return {
        "cells": [markdown_cell(text, cid, 5) for cid, text in cells],
        "metadata": {
            "kernelspec": dict(KERNELSPEC),
            "language_info": {"name": "python"},
            METADATA_KEY: dict(INDEX_METADATA),
        },
        "nbformat": 4,
        "nbformat_minor": 5,
    }


# ----------------------------------------------------------------------------- main
def build(folder: Path = NOTEBOOKS) -> dict[Path, str]:
    """Map every notebook path (the index included) to the text it should have."""
    paths = [p for p in notebook_paths(folder) if p.name != INDEX_NAME]
    entries = [{"path": folder / INDEX_NAME, "name": INDEX_NAME, "number": "00",
                "title": None, "nb": None, **INDEX_METADATA}]
    for p in paths:
        try:
            nb = json.loads(p.read_text(encoding="utf-8"))
        except json.JSONDecodeError as exc:
            raise NotebookError(f"{p.name}: not valid notebook JSON ({exc})") from None
        entries.append({"path": p, "name": p.name, "number": p.name[:2],
                        "title": title_of(nb, p.name), "nb": nb, **paper_metadata(nb, p.name)})
    index = index_notebook(entries)
    entries[0]["nb"] = index
    entries[0]["title"] = title_of(index, INDEX_NAME)
    out = {}
    for k, e in enumerate(entries):
        nb = with_kernelspec(with_navigation(e["nb"], navigation_text(entries, k)))
        out[e["path"]] = dumps(nb)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="change nothing; exit 1 if any notebook would change")
    parser.add_argument("--notebooks", type=Path, default=NOTEBOOKS,
                        help="folder of the NN_*.ipynb notebooks (default: %(default)s)")
    args = parser.parse_args(argv)
    try:
        wanted = build(args.notebooks)
    except NotebookError as exc:
        print(f"make_index: {exc}", file=sys.stderr)
        return 2
    stale = [p for p, text in wanted.items()
             if not p.exists() or p.read_text(encoding="utf-8") != text]
    for p in stale:
        rel = p.relative_to(args.notebooks.parent)
        if args.check:
            print(f"would change: {rel}")
        else:
            p.write_text(wanted[p], encoding="utf-8")
            print(f"rewrote: {rel}")
    if args.check and stale:
        print("make_index: out of date; run `python3 tools/make_index.py`", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
