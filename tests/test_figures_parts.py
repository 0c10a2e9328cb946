"""A coupled-mode run computes Fig. 2 in parts, side by side (rowcouple.paper.figures):
the joined parts are Fig. 2 itself, bit for bit, and the run writes the same file."""

import numpy as np
import pytest

from rowcouple.paper import data as paper
from rowcouple.paper import figures
from rowcouple.response.noise_waves import resonant_machs

#: A small Fig. 2 of the coupled-mode model with K = 1: seven Mach numbers (one on the
#: first acoustic resonance, which Fig. 2 skips), three gaps.
RESONANT = float(resonant_machs()[0])
OPTIONS = {"machs": [0.3, 0.45, 0.5, RESONANT, 0.6, 0.65, 0.7], "gaps": [0.05, 0.3, 0.6]}
#: The coupled-mode variant of order 1, by name: ``paper.modes_variant(1)`` at import would add
#: it to the registry while the other test modules are collected.
VARIANT = "modes1"


def test_the_one_wave_model_and_a_single_job_compute_fig2_whole():
    assert figures._fig2_parts("faithful", 2, {}) is None
    assert figures._fig2_parts(VARIANT, 1, OPTIONS) is None


def test_the_parts_cover_the_mach_sweep_in_order_then_the_gap_sweep():
    parts = figures._fig2_parts(VARIANT, 2, OPTIONS)
    # 4 parts per job would be 8: seven Mach numbers give seven parts, then the gap sweep
    assert len(parts) == 7 + 1
    machs = np.concatenate([p["machs"] for p in parts[:-1]])
    assert machs.tolist() == OPTIONS["machs"]
    assert all(list(p["gaps"]) == [] for p in parts[:-1])
    assert list(parts[-1]["machs"]) == [] and parts[-1]["gaps"] == OPTIONS["gaps"]


def test_the_joined_parts_are_fig2_bit_for_bit():
    whole = paper.fig2(VARIANT, **OPTIONS)
    parts = figures._fig2_parts(VARIANT, 2, OPTIONS)
    joined = figures.join_fig2([figures._part_task("fig2", VARIANT, o, False, "fig2")[0] for o in parts])
    assert set(joined) == set(whole)
    for c in whole:
        assert joined[c].dtype == whole[c].dtype
        assert np.array_equal(joined[c], whole[c]), c
    assert "coupled" in set(whole["solution"]) and RESONANT not in set(whole["relative_mach"])


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_run_writes_the_same_fig2_split_or_whole(tmp_path, monkeypatch, jobs):
    """The runner with Fig. 2 alone in its registry: two jobs (split, the parts in workers)
    and one job (whole, in the process) write the same bytes."""
    monkeypatch.setattr(paper, "FIGURES", {"fig2": paper.FIGURES["fig2"]})
    monkeypatch.setattr(paper, "COLUMNS", {"fig2": paper.COLUMNS["fig2"]})
    out = tmp_path / str(jobs)
    out.mkdir()
    data, timings, written = figures._compute(jobs, VARIANT, str(out), {"fig2": OPTIONS}, False, {})
    assert [p.rsplit("/", 1)[1] for p in written] == ["fig2.csv", "fig2.png"]
    assert set(timings) == {"fig2"} and timings["fig2"][0] > 0
    reference = tmp_path / "reference.csv"
    figures.write_csv(str(reference), paper.COLUMNS["fig2"], paper.fig2(VARIANT, **OPTIONS))
    assert (out / "fig2.csv").read_bytes() == reference.read_bytes()
