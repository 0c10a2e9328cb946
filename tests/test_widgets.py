"""The explorers of rowcouple.pictures.widgets: plot functions, data, error handling, widgets.

The plot functions are run with the paper's values and must draw exactly the
points of the paper's figures (the same numbers as rowcouple.paper.data); parameter
combinations the model cannot solve must give a message, not an exception; the
ipywidgets front ends must build, with the controls the notebooks describe. How
long an update takes is measured and reported, not tested.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from rowcouple.paper import data as paper
from rowcouple.pictures import widgets  # noqa: E402
from rowcouple.flow.configurations import configuration_I, configuration_II  # noqa: E402


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def lines_by_label(ax):
    """{label: number of points} of the labelled data lines (not the neutral line)."""
    return {ln.get_label(): len(ln.get_xdata()) for ln in ax.lines if not ln.get_label().startswith("_")}


def message_of(ax):
    texts = [t.get_text() for t in ax.texts if t.get_gid() == widgets.MESSAGE_GID]
    return texts[0].replace("\n", " ") if texts else None


def roots(table, solution):
    m = table["solution"] == solution
    return table["re"][m] + 1j * table["im"][m]


# ------------------------------------------------------------------ the systems
def test_explorer_system_is_the_paper_at_the_paper_values():
    assert widgets.explorer_system("I") == configuration_I(0.1)
    assert widgets.explorer_system("I", gap=0.55) == configuration_I(0.55)
    assert widgets.explorer_system("II", 0.5, 1.5) == configuration_II(0.5, 1.5)
    assert widgets.explorer_system("II", 0.2, 1.45) == configuration_II(0.2, 1.45)
    for conf, values in widgets.PAPER_VALUES.items():
        assert widgets.explorer_system(conf, **values) == (configuration_I(0.1) if conf == "I"
                                                           else configuration_II(0.5, 1.5))


@pytest.mark.parametrize("conf", ["I", "II"])
@pytest.mark.parametrize("mach", [0.6, 0.7, 0.85])
def test_mach_slider_keeps_one_uniform_axial_flow(conf, mach):
    """Rotor U/a = -M sin 60 (no absolute swirl), stators at the axial Mach number M cos 60."""
    s = widgets.explorer_system(conf, widgets.PAPER_VALUES[conf]["gap"], 1.35, mach)
    rotors = [1] if conf == "I" else [0, 2]
    for k, row in enumerate(s):
        assert row.mach_axial == pytest.approx(mach / 2, abs=1e-12)
        assert row.mach_tangential_absolute == pytest.approx(0.0, abs=1e-12)
        if k in rotors:
            assert (row.mach, row.solidity, row.stagger_deg) == (mach, 1.35, 60.0)
            assert row.blade_mach == pytest.approx(-mach * math.sin(math.radians(60)), abs=1e-15)
        else:
            assert row.stagger_deg == 0.0 and row.blade_mach == 0.0
            assert row.mach == pytest.approx(mach / 2, abs=1e-12)
    assert s.flow_nonuniformity < 1e-12


def test_gap_moves_the_middle_row_only():
    s = widgets.explorer_system("I", gap=0.35)
    np.testing.assert_allclose(s.gaps, [0.35, 0.65], atol=1e-12)    # downstream: 1 - delta
    assert [s[0].le_x, s[2].le_x] == [-1.0, 1.5]
    s = widgets.explorer_system("II", gap=0.2)
    np.testing.assert_allclose(s.gaps, [0.2, 0.8], atol=1e-12)
    assert [s[0].le_x, s[2].le_x] == [-1.0, 1.5]


def test_overlapping_rows_raise_in_the_system_builder():
    with pytest.raises(ValueError, match="overlap"):
        widgets.explorer_system("I", gap=1.2)
    with pytest.raises(ValueError, match="overlap"):
        widgets.explorer_system("II", gap=-0.1)


# ------------------------------------------------------------------ root locus data
def test_root_locus_data_reproduces_fig3_and_fig4_exactly():
    f3, f4 = paper.fig3(), paper.fig4()
    d = widgets.root_locus_data("I", coupling="DC")
    np.testing.assert_array_equal(d.beta_deg, paper.FIG3_BETAS)
    np.testing.assert_array_equal(d.nc["re"] + 1j * d.nc["im"], roots(f3, "NC"))
    np.testing.assert_array_equal(d.ac["re"] + 1j * d.ac["im"], roots(f3, "AC"))
    for col in ("beta_deg", "root", "re", "im", "row"):
        np.testing.assert_array_equal(d.dc[col], f4[col])
    assert d.skipped == ()
    assert d.window_deg == pytest.approx((-20.3, 146.4), abs=0.05)
    assert int(d.cut_on.sum()) == 11


def test_root_locus_data_configuration_II_matches_fig7_at_15_degrees():
    f7 = paper.fig7()
    d = widgets.root_locus_data("II", 0.5, 1.5, coupling="AC")
    on15 = np.isin(f7["beta_deg"][f7["solution"] == "NC"], paper.FIG3_BETAS)
    np.testing.assert_allclose(d.nc["re"] + 1j * d.nc["im"], roots(f7, "NC")[on15], rtol=0, atol=1e-14)
    np.testing.assert_allclose(d.ac["re"] + 1j * d.ac["im"], roots(f7, "AC")[on15], rtol=0, atol=1e-14)
    assert d.window_deg == pytest.approx((-19.2, 19.2), abs=0.05)


def test_least_stable_follows_the_chosen_solution():
    d = widgets.root_locus_data("I", coupling="AC")
    root, beta = d.least_stable()
    assert beta == 90.0 and root.real == pytest.approx(-0.0329, abs=0.001)
    d = widgets.root_locus_data("II", 0.5, 1.5, coupling="DC")
    root, beta = d.least_stable()                 # the stator root at 15 deg (Fig. 8)
    assert beta == 15.0 and root.real > 0


# ------------------------------------------------------------------ root locus plots
def test_plot_root_locus_paper_values_is_fig3():
    ax = widgets.plot_root_locus()
    assert lines_by_label(ax) == {"NC": 25, "AC": 25}
    assert message_of(ax) is None
    title = ax.get_title()
    assert "-20.3" in title and "146.4" in title and "stable" in title
    assert ax.get_xlabel() == widgets.plotting.ROOT_XLABEL
    labels = [t.get_text() for t in ax.texts if t.get_gid() == "beta-label"]
    # every other beta (multiples of 30) beside its point, AC and NC apart inside the window;
    # AC = NC below resonance share one label, so do -180 and 180 (rowcouple.pictures.plotting)
    assert labels.count("90") == 2 and labels.count("\u00b1180") == 1
    assert "165" not in labels and "75" not in labels
    assert 12 <= len(labels) <= 7 + 2 * 5          # 7 shared below resonance, 5 cut-on pairs


@pytest.mark.parametrize("coupling, expected", [
    ("NC", {"NC": 25}),
    ("DC", {"NC (isolated)": 25, "stator 1 (upstream)": 12, "rotor": 11,
            "stator 2 (downstream)": 10}),
])
def test_plot_root_locus_nc_and_dc_points(coupling, expected):
    ax = widgets.plot_root_locus(coupling=coupling)
    assert lines_by_label(ax) == expected


@pytest.mark.parametrize("coupling, n_points", [("NC", 25), ("AC", 50), ("DC", 25 + 9)])
def test_plot_root_locus_configuration_II(coupling, n_points):
    ax = widgets.plot_root_locus("II", **widgets.PAPER_VALUES["II"], coupling=coupling)
    assert sum(lines_by_label(ax).values()) == n_points
    assert "-19.2" in ax.get_title()


def test_plot_root_locus_draws_on_given_axes():
    fig, axs = plt.subplots(1, 2)
    out = widgets.plot_root_locus(gap=0.9, ax=axs[1])
    assert out is axs[1] and out.figure is fig and not axs[0].lines


def test_slider_changes_redraw_different_roots():
    a = widgets.root_locus_data("I", gap=0.5)
    b = widgets.root_locus_data("I", gap=0.5, rotor_solidity=1.5, mach=0.75)
    assert len(b.nc["re"]) == 25
    assert not np.allclose(a.ac["re"], b.ac["re"])
    assert b.window_deg != a.window_deg


# ------------------------------------------------------------------ errors
@pytest.mark.parametrize("kwargs", [
    dict(gap=1.2),                                  # rotor runs into stator 2
    dict(gap=-0.05),                                # rotor runs into stator 1
    dict(configuration="II", gap=1.5),
    dict(mach=1.1),                                 # supersonic: out of the model
])
def test_unsolvable_case_shows_a_message(kwargs):
    ax = widgets.plot_root_locus(**kwargs)
    text = message_of(ax)
    assert text is not None and text.startswith("Cannot compute this case")
    assert not lines_by_label(ax)


def test_overlap_message_names_the_rows():
    text = message_of(widgets.plot_root_locus(gap=1.2))
    assert "overlap" in text and "stator 2" in text


def _resonant_solidity(beta_deg=150.0, mach=0.8):
    """Rotor solidity that puts the upper cut-on boundary of configuration I at beta_deg."""
    xi = math.radians(60.0)
    k = (mach * math.sin(xi) + math.sqrt(1 - (mach * math.cos(xi)) ** 2)) * mach / (1 - mach**2)
    return k / math.radians(beta_deg)


def test_resonant_beta_is_skipped_and_listed():
    sigma = _resonant_solidity(150.0)
    d = widgets.root_locus_data("I", rotor_solidity=sigma, coupling="DC")
    assert [b for b, _ in d.skipped] == [150.0]
    assert "acoustic resonance" in d.skipped[0][1]
    assert len(d.nc["re"]) == len(d.ac["re"]) == 24 and 150.0 not in d.beta_deg
    ax = widgets.plot_root_locus(rotor_solidity=sigma)
    assert lines_by_label(ax) == {"NC": 24, "AC": 24}
    notes = [t.get_text() for t in ax.texts if t.get_text().startswith("skipped")]
    assert notes and "150" in notes[0] and "resonance" in notes[0]


@pytest.mark.parametrize("kwargs", [dict(coupling="XC"), dict(configuration="III"), dict(beta_step=0.0)])
def test_bad_choices_raise(kwargs):
    with pytest.raises(ValueError):
        widgets.plot_root_locus(**kwargs)


# ------------------------------------------------------------------ forced response
def test_plot_forced_response_paper_values_is_fig9():
    f9 = paper.fig9()
    d = widgets.forced_response_data()
    np.testing.assert_array_equal(d.table["response_ratio"], f9["response_ratio"][f9["solution"] == "AC"])
    ax = widgets.plot_forced_response()
    assert lines_by_label(ax) == {"AC": 401}
    assert "16.32" in ax.get_title() and "55.4" in ax.get_title()
    assert d.peak["AC"] == pytest.approx(paper.fig10(gaps=[0.5], solidities=(1.5,))["peak_response_ratio"][0],
                                         abs=1e-12)


def test_plot_forced_response_both_solutions():
    ax = widgets.plot_forced_response(coupling="AC+DC")
    assert lines_by_label(ax) == {"AC": 401, "DC": 401}
    assert "DC" in ax.get_title()


@pytest.mark.parametrize("gap", [1.5, -0.2])
def test_forced_response_unsolvable_gap_shows_a_message(gap):
    ax = widgets.plot_forced_response(upstream_gap=gap)
    assert message_of(ax).startswith("Cannot compute this case")
    assert not lines_by_label(ax)


# ------------------------------------------------------------------ explorers
def controls(interactive):
    return {c.description: c for c in interactive.children if hasattr(c, "description") and c.description}


def test_root_locus_explorer_builds_with_its_controls():
    ipywidgets = pytest.importorskip("ipywidgets")
    w = widgets.root_locus_explorer()
    assert isinstance(w, ipywidgets.interactive)
    c = controls(w)

    def values(name):
        return [v for _, v in c[name].options]

    assert values("gap / c") == [round(0.05 * k, 2) for k in range(21)] and c["gap / c"].value == 0.1
    assert values("rotor c/s") == [1.2, 1.25, 1.3, 1.35, 1.4, 1.45, 1.5, 1.55, 1.6]
    assert values("rotor Mach") == [0.6, 0.65, 0.7, 0.75, 0.8, 0.85]
    assert (c["rotor c/s"].value, c["rotor Mach"].value) == (1.4, 0.8)
    assert c["gap / c"].label == "0.10"
    assert list(c["coupling"].options) == ["NC", "AC", "DC"] and c["coupling"].value == "AC"
    assert [v for _, v in c["configuration"].options] == ["I", "II"]
    assert all(isinstance(c[n], ipywidgets.SelectionSlider) and not c[n].continuous_update
               for n in ("gap / c", "rotor c/s", "rotor Mach"))
    assert w.result is None                         # nothing for interactive to display


def test_root_locus_explorer_redraws_once_per_change_and_resets_per_configuration():
    pytest.importorskip("ipywidgets")
    w = widgets.root_locus_explorer()
    c = controls(w)
    n0 = len(plt.get_fignums())
    c["gap / c"].value = 0.3
    assert len(plt.get_fignums()) == n0 + 1
    c["configuration"].value = "II"                 # the paper's configuration-II values, one redraw
    assert (c["gap / c"].value, c["rotor c/s"].value) == (0.5, 1.5)
    assert len(plt.get_fignums()) == n0 + 2
    ax = plt.figure(plt.get_fignums()[-1]).axes[0]
    assert "Configuration II" in ax.get_title() and lines_by_label(ax) == {"NC": 25, "AC": 25}
    c["configuration"].value = "I"
    assert (c["gap / c"].value, c["rotor c/s"].value) == (0.1, 1.4)


def test_explorer_callback_never_raises(monkeypatch):
    """Even an unexpected error inside the plot function becomes a message figure."""
    pytest.importorskip("ipywidgets")

    def broken(**kwargs):
        raise KeyError("simulated failure")

    monkeypatch.setattr(widgets, "plot_root_locus", broken)
    w = widgets.root_locus_explorer()             # draws once on construction
    ax = plt.figure(plt.get_fignums()[-1]).axes[0]
    assert "simulated failure" in message_of(ax)
    controls(w)["rotor Mach"].value = 0.7          # and again on a change, without raising


def test_forced_response_explorer_builds():
    ipywidgets = pytest.importorskip("ipywidgets")
    w = widgets.forced_response_explorer()
    assert isinstance(w, ipywidgets.interactive)
    c = controls(w)
    assert [v for _, v in c["upstream gap / c"].options][::10] == [0.0, 0.5, 1.0] and c["upstream gap / c"].value == 0.5
    assert [v for _, v in c["rotor c/s"].options][::5] == [1.4, 1.45, 1.5, 1.55, 1.6] and c["rotor c/s"].value == 1.5
    assert list(c["coupling"].options) == ["AC", "DC", "AC+DC"]
    ax = plt.figure(plt.get_fignums()[-1]).axes[0]
    assert lines_by_label(ax) == {"AC": 401}


def test_import_rowcouple_does_not_import_ipywidgets():
    import subprocess
    import sys

    code = "import sys, rowcouple, rowcouple.pictures.widgets; print('ipywidgets' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
