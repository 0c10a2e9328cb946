"""The figure gallery in docs/figures (shown on the README) is not stale.

Checks, for the faithful gallery (docs/figures) and the reconstruction
(docs/figures/paper, ``--variant paper``): (1) every PNG records, in a PNG text
chunk written by ``rowcouple figures``, the SHA-256 of the CSV it was drawn from,
and that CSV is the committed one; (2) the committed CSV data equal what the
current code computes (the session's figure run, tests/conftest.py; compared
numerically, because the last printed digit may differ between BLAS builds);
(3) the README gallery section, with its reproduction cards, is the one
tools/make_gallery.py writes from the committed claims.

Regenerate with::

    python3 -m rowcouple figures --out docs/figures
    python3 -m rowcouple figures --out docs/figures/paper --variant paper
    python3 tools/make_gallery.py
"""

import csv
import pathlib

import numpy as np
import pytest
from PIL import Image

from rowcouple.paper import figures
from rowcouple.paper import data as paper
from rowcouple.paper import verdicts

ROOT = pathlib.Path(__file__).resolve().parents[1]
GALLERIES = {"faithful": ROOT / "docs" / "figures", "paper": ROOT / "docs" / "figures" / "paper"}
NAMES = list(paper.COLUMNS)
CASES = [(v, n) for v in GALLERIES for n in NAMES]
REGENERATE = "regenerate: python3 -m rowcouple figures --out {dir}{flag}"


def _hint(variant):
    return REGENERATE.format(dir=GALLERIES[variant].relative_to(ROOT),
                             flag="" if variant == "faithful" else f" --variant {variant}")


def _read(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], rows[1:]


@pytest.mark.parametrize("variant, name", CASES)
def test_png_records_the_committed_data(variant, name):
    png, data = GALLERIES[variant] / f"{name}.png", GALLERIES[variant] / f"{name}.csv"
    assert png.exists() and data.exists(), f"{name} missing; {_hint(variant)}"
    text = Image.open(png).text.get("Description", "")
    assert text == f"{figures.DATA_TAG} {figures.file_sha256(data)}", (
        f"{png.name} was not drawn from the committed {data.name}; {_hint(variant)}")


@pytest.mark.parametrize("variant, name", CASES)
def test_gallery_data_match_the_current_code(variant, name, figure_run):
    regenerated = pathlib.Path(figure_run(variant).written[0]).parent
    committed = GALLERIES[variant] / f"{name}.csv"
    assert committed.exists(), f"{name} missing; {_hint(variant)}"
    head_old, rows_old = _read(committed)
    head_new, rows_new = _read(regenerated / f"{name}.csv")
    assert head_old == head_new == list(paper.COLUMNS[name])
    assert len(rows_old) == len(rows_new), f"{name}: number of rows changed; {_hint(variant)}"
    for a, b in zip(rows_old, rows_new):
        for x, y in zip(a, b):
            try:
                fx, fy = float(x), float(y)
            except ValueError:
                assert x == y
                continue
            # "nan" marks a value that does not exist (no gap after the last row)
            assert np.isclose(fx, fy, rtol=1e-6, atol=1e-9, equal_nan=True), (name, a, b)


@pytest.mark.parametrize("variant", GALLERIES)
def test_committed_claims_match_the_current_code(variant, figure_run):
    """The claims (and so the README's reproduction cards) are current."""
    committed = GALLERIES[variant] / "claims.csv"
    assert committed.exists(), _hint(variant)
    regenerated = pathlib.Path(figure_run(variant).written[0]).parent / "claims.csv"
    assert figures.read_claims(committed) == figures.read_claims(regenerated), _hint(variant)


def test_readme_gallery_is_current():
    """The README gallery section is what tools/make_gallery.py writes from the
    committed claims (so every card shows the current verdict)."""
    readme = ROOT / "README.md"
    for path in (GALLERIES["faithful"] / "claims.csv", GALLERIES["paper"] / "claims.csv"):
        assert path.exists(), f"{path.relative_to(ROOT)} missing; regenerate the gallery"
    new = figures.update_readme(readme, GALLERIES["faithful"] / "claims.csv", GALLERIES["paper"] / "claims.csv")
    assert new == readme.read_text(encoding="utf-8"), "README gallery is stale: python3 tools/make_gallery.py"


def test_gallery_markdown_has_a_card_under_every_figure():
    rows = [{"figure": c.figure, "claim": c.claim, "paper": c.paper, "reproduced": f"v |x| [agrees]",
             "variant": "faithful"} for c in verdicts.claim_table().values()]
    text = figures.gallery_markdown(rows, rows)
    for name in NAMES:
        assert f"docs/figures/{name}.png" in text
    for name in figures.SIDE_BY_SIDE:
        assert f"docs/figures/paper/{name}.png" in text
    cards = [line for line in text.splitlines() if "**agrees**" in line]
    assert len(cards) == len(paper.PAPER_FIGURES) // 3 + len(figures.SIDE_BY_SIDE)
    assert r"v \|x\|" in text and "v |x|" not in text        # pipes escaped in table cells
