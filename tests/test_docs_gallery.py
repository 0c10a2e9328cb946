"""The figure gallery in docs/figures (shown on the README) is not stale.

Two checks: (1) every PNG records, in a PNG text chunk written by
``rowcouple figures``, the SHA-256 of the CSV it was drawn from, and that CSV is
the committed one; (2) the committed CSV data equal what the current code
computes (regenerated here with ``write_all``; compared numerically, because
the last printed digit may differ between BLAS builds).
"""

import csv
import os
import pathlib

import numpy as np
import pytest
from PIL import Image

from rowcouple import figures, paper

GALLERY = pathlib.Path(__file__).resolve().parents[1] / "docs" / "figures"
NAMES = [f"fig{n}" for n in range(2, 11)]


def _read(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], rows[1:]


@pytest.mark.parametrize("name", NAMES)
def test_png_records_the_committed_data(name):
    png, data = GALLERY / f"{name}.png", GALLERY / f"{name}.csv"
    assert png.exists() and data.exists(), f"run: rowcouple figures --out docs/figures ({name} missing)"
    text = Image.open(png).text.get("Description", "")
    assert text == f"{figures.DATA_TAG} {figures.file_sha256(data)}", (
        f"{png.name} was not drawn from the committed {data.name}: regenerate the gallery")


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out = tmp_path_factory.mktemp("figures")
    figures.write_all(out, verbose=False)
    return out


@pytest.mark.parametrize("name", NAMES)
def test_gallery_data_match_the_current_code(name, regenerated):
    head_old, rows_old = _read(GALLERY / f"{name}.csv")
    head_new, rows_new = _read(regenerated / f"{name}.csv")
    assert head_old == head_new == list(paper.COLUMNS[name])
    assert len(rows_old) == len(rows_new), f"{name}: number of rows changed; regenerate the gallery"
    for a, b in zip(rows_old, rows_new):
        for x, y in zip(a, b):
            try:
                fx, fy = float(x), float(y)
            except ValueError:
                assert x == y
                continue
            assert np.isclose(fx, fy, rtol=1e-6, atol=1e-9), (name, a, b)
