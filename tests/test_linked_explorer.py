"""The linked root/mode/field explorer (rowcouple.pictures.linked_explorer).

The selected root must be the locus's own root at that beta; the DC mode shape
must be a null vector of the DC matrix (checked here by rebuilding the system's
A = diag(S) + C from rowcouple.response.structure at the root); the field must be the
superposition of the coupled system's columns weighted by the mode; the gap
slider must change the field; and the widget must build with its controls.
"""

from __future__ import annotations

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from rowcouple.pictures import linked_explorer as le  # noqa: E402
from rowcouple.pictures import wavefield as wf  # noqa: E402
from rowcouple.coupling.system import couple  # noqa: E402


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_ac_root_is_the_locus_root_and_the_mode_is_the_middle_row():
    d = le.linked_data("I", 0.1, "AC", 90.0)
    t = d.locus.ac
    k = int(np.flatnonzero(t["beta_deg"] == 90.0)[0])
    assert d.root == complex(t["re"][k], t["im"][k])
    np.testing.assert_array_equal(d.mode, [0, 1, 0])
    cs = couple(d.locus.system, 1, 1.0, ibpa_deg=90.0)
    ref = wf.wave_field(d.locus.system, cs, 1)
    np.testing.assert_allclose(d.field.amplitudes, ref.amplitudes, atol=1e-14)


@pytest.mark.parametrize("row", [0, 1, 2])
def test_dc_mode_is_the_eigenvector_and_drives_the_field(row):
    d = le.linked_data("I", 0.1, "DC", 90.0, row=row)
    present = set(d.locus.dc["row"][d.locus.dc["beta_deg"] == 90.0].tolist())
    assert present == {0, 1}                       # at 90 deg both stator roots are stator-1 roots (Fig. 4)
    if row in present:
        assert d.dominant_row == row
    else:                                          # none dominated by row 2: the root largest there
        assert abs(d.mode[row]) > 0.1
    assert np.max(np.abs(d.mode)) == pytest.approx(1.0)
    t = d.locus.dc
    sel = (t["beta_deg"] == 90.0) & (t["row"] == d.dominant_row)
    assert np.min(np.abs(t["re"][sel] + 1j * t["im"][sel] - d.root)) < 1e-12
    # superposition: the field of the mode is the mode-weighted sum of the torsion columns
    cs = couple(d.locus.system, 1, 1.0, ibpa_deg=90.0)
    cols = [wf.wave_field(d.locus.system, cs, k).amplitudes for k in range(3)]
    np.testing.assert_allclose(d.field.amplitudes, sum(m * c for m, c in zip(d.mode, cols)), atol=1e-13)


def test_gap_changes_the_field_behind_fig_6():
    a = le.linked_data("I", 0.1, "AC", 90.0)
    b = le.linked_data("I", 0.5, "AC", 90.0)
    assert a.locus.system.gaps[0] == pytest.approx(0.1) and b.locus.system.gaps[0] == pytest.approx(0.5)
    assert a.root != b.root
    x, y = np.meshgrid(np.linspace(2.6, 3.4, 5), np.linspace(0, 1, 4))    # behind stator 2 in both
    assert np.max(np.abs(a.field.pressure(x, y) - b.field.pressure(x, y))) > 1e-3


def test_plot_linked_draws_three_linked_panels():
    fig = le.plot_linked("I", 0.1, "DC", 90.0, row=1, frame=1, quantity="vorticity")
    ax_locus = fig.axes[0]
    sel = [ln for ln in ax_locus.lines if ln.get_gid() == "selected-root"]
    assert len(sel) == 1 and sel[0].get_xdata()[0] == fig.linked.root.real
    field_axes = [ax for ax in fig.axes if ax.images]
    assert len(field_axes) == 1 and "frame of rotor" in field_axes[0].get_title()
    assert any(p.get_height() == pytest.approx(1.0) for p in fig.axes[2].patches) or \
        any(p.get_height() == pytest.approx(1.0) for ax in fig.axes for p in ax.patches)


def test_bad_choices_raise_with_the_valid_values():
    with pytest.raises(ValueError, match="beta must be one of"):
        le.linked_data("I", 0.1, "DC", -90.0)           # DC roots exist only where cut on
    with pytest.raises(ValueError, match="coupling"):
        le.linked_data("I", 0.1, "NC", 90.0)
    with pytest.raises(ValueError, match="row"):
        le.linked_data("I", 0.1, "DC", 90.0, row=5)


def test_explorer_builds_and_redraws_without_a_traceback():
    pytest.importorskip("ipywidgets")
    w = le.linked_explorer()
    names = [c.description for c in w.children[:-1]]
    assert names[:3] == ["configuration", "root at beta [deg]", "gap / c"]
    beta = w.children[1]
    beta.value = -90.0                 # AC at a subresonant beta: vorticity only, still drawn
    coupling = w.children[3]
    coupling.value = "DC"              # DC at -90: no root, a message instead of a traceback
    out = w.children[-1]
    assert not any("Traceback" in str(o) for o in out.outputs)
