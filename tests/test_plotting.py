"""Readability of the paper's figures (rowcouple.pictures.plotting), measured at the saved size.

Rendered on the Agg canvas at the gallery's size (6.6 x 5.4 in, 130 dpi): no two
beta labels overlap, every other beta is written, legend/tick/axis fonts are at
least 9 pt, the neutral-stability text lies inside the axes, the unstable
half-plane is shaded, and the paper's stated values are drawn where the issue
asks (Fig. 3 band, Fig. 6 thresholds, Figs. 9 and 10 levels).
"""

from __future__ import annotations

import itertools

import matplotlib
import matplotlib.text
import numpy as np
import pytest

matplotlib.use("Agg")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from rowcouple.paper import data as paper
from rowcouple.pictures import plotting, published  # noqa: E402


@pytest.fixture(scope="module")
def tables():
    return {"fig3": paper.fig3(), "fig4": paper.fig4(), "fig5": paper.fig5(), "fig7": paper.fig7(),
            "fig8": paper.fig8()}


def drawn(name, table):
    fig = Figure(figsize=(6.6, 5.4), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    paper.draw_figure(name, table, ax, title=f"{name} title")
    fig.canvas.draw()
    return fig, ax


def beta_labels(ax):
    return [t for t in ax.texts if t.get_gid() == "beta-label"]


@pytest.mark.parametrize("name", ["fig3", "fig4", "fig5", "fig7", "fig8"])
def test_root_locus_labels_do_not_overlap_and_fonts_are_readable(name, tables):
    fig, ax = drawn(name, tables[name])
    r = fig.canvas.get_renderer()
    labels = beta_labels(ax)
    assert len(labels) >= 5
    # the text itself (an Annotation's own extent also covers its leader line)
    boxes = [matplotlib.text.Text.get_window_extent(t, r) for t in labels]
    axbox = ax.get_window_extent(r)
    for a, b in itertools.combinations(boxes, 2):
        assert not a.overlaps(b), (name, a, b)
    for bx in boxes:
        assert axbox.x0 - 1 <= bx.x0 and bx.x1 <= axbox.x1 + 1 and axbox.y0 - 1 <= bx.y0 and bx.y1 <= axbox.y1 + 1
    assert all(t.get_fontsize() >= 9 for t in ax.get_legend().get_texts())
    assert all(t.get_fontsize() >= 9 for t in ax.get_xticklabels() + ax.get_yticklabels())
    assert ax.xaxis.label.get_fontsize() >= 9 and ax.yaxis.label.get_fontsize() >= 9
    neutral = next(t for t in ax.texts if t.get_gid() == "neutral-text")
    nb = neutral.get_window_extent(r)
    assert axbox.x0 <= nb.x0 and nb.x1 <= axbox.x1 and axbox.y0 <= nb.y0 and nb.y1 <= axbox.y1
    shade = [p for p in ax.patches if p.get_gid() == "unstable-half-plane"]
    assert len(shade) == 1 and ax.get_xlim()[1] > 0
    # a beta colour bar beside the axes
    assert len(fig.axes) == 2 and "beta" in fig.axes[1].get_ylabel()


def test_every_other_beta_is_labelled(tables):
    fig, ax = drawn("fig3", tables["fig3"])
    texts = {t.get_text() for t in beta_labels(ax)}
    # the 15-degree grid: multiples of 30 are named, the odd multiples of 15 are not
    assert {"0", "30", "60", "90", "120", "150"} <= texts | {"\u00b1180"}
    assert not texts & {"15", "45", "75", "105", "135", "165", "-15", "-45"}


def test_fig3_rings_the_paper_flutter_band(tables):
    _, ax = drawn("fig3", tables["fig3"])
    ring = [ln for ln in ax.lines if ln.get_label().startswith("paper:")]
    assert len(ring) == 1
    lo, hi = plotting.PAPER_FIG3_FLUTTER_BETA_DEG
    t = tables["fig3"]
    sel = (t["solution"] == "AC") & (t["beta_deg"] >= lo) & (t["beta_deg"] <= hi)
    betas = published.values("fig3.ac_flutter_betas")
    assert (lo, hi) == (min(betas), max(betas)) and sel.sum() == len(betas)
    np.testing.assert_array_equal(np.sort(ring[0].get_xdata()), np.sort(t["re"][sel]))


def line_values(ax, axis):
    """The paper's lines, named on ``ax``, drawn on it or in its inset (:func:`paper_lines`)."""
    out = {}
    for k, ln in enumerate(paper_lines(ax)):
        data = ln.get_xdata() if axis == "x" else ln.get_ydata()
        if len(data):
            out[f"{ln.get_label()} {k}"] = float(data[0])
    return out


def paper_lines(ax):
    """Lines in the paper's colour on ``ax`` or in its inset of the paper's values."""
    from matplotlib.colors import same_color

    from rowcouple.pictures import palette

    return [ln for a in [ax, *ax.child_axes] for ln in a.lines
            if same_color(ln.get_color(), palette.PAPER_COLOUR) and len(ln.get_xdata())]


def test_paper_values_on_figs_6_9_10():
    fig6 = {"delta_over_c": np.array([0.0, 1.0, 0.0, 1.0]), "solution": np.array(["NC", "NC", "AC", "AC"]),
            "re": np.array([-0.01, -0.01, 0.01, -0.02]), "im": np.ones(4), "beta_deg": np.zeros(4)}
    _, ax = drawn("fig6", fig6)
    assert sorted(line_values(ax, "x").values()) == [0.31, 0.8]
    fig9 = {"frequency_ratio": np.array([0.95, 1.05]), "solution": np.array(["AC", "AC"]),
            "response_ratio": np.array([1.0, 1.1])}
    _, ax = drawn("fig9", fig9)
    assert sorted(line_values(ax, "y").values()) == [published.value("fig9.off_resonance_ratio"),
                                                     published.value("fig9.peak_ratio")]
    fig10 = {"rotor_solidity": np.array([1.45, 1.45, 1.55, 1.55]), "gap_over_c": np.array([0.0, 1.0] * 2),
             "solution": np.array(["AC"] * 4), "peak_response_ratio": np.array([1.0, 1.1, 0.9, 1.2])}
    _, ax = drawn("fig10", fig10)
    values = sorted(line_values(ax, "y").values())
    assert np.allclose(sorted(set(np.round(values, 6))), sorted(published.values("fig10.high_min")
                                                                 + published.values("fig10.low_level")
                                                                 + published.values("fig10.high_max")))


def test_fig2_axis_states_the_normalisation():
    data = {"relative_mach": np.array([0.3, 0.4, 0.5, 0.5]), "gap_over_c": np.array([0.5, 0.5, 0.5, 1.0]),
            "solution": np.array(["coupled"] * 4), "amplitude": np.array([0.1, 0.12, 0.13, 0.11])}
    fig = Figure(figsize=(10, 4.2))
    FigureCanvasAgg(fig)
    axs = [fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)]
    paper.draw_figure("fig2", data, axs)
    for ax in axs:
        assert "rho V_2^2" in ax.get_ylabel() and "w/V_2" in ax.get_ylabel()
    # no resonance inside 0.3..0.5; the first one (r' = -1 cuts on at 1/sqrt 3) is marked once in range
    assert not [ln for ln in axs[0].lines if ln.get_gid() == "resonant-mach"]
    data["relative_mach"] = np.array([0.3, 0.6, 0.7, 0.5])
    fig = Figure(figsize=(10, 4.2))
    FigureCanvasAgg(fig)
    axs = [fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)]
    paper.draw_figure("fig2", data, axs)
    marks = [ln.get_xdata()[0] for ln in axs[0].lines if ln.get_gid() == "resonant-mach"]
    assert marks == pytest.approx([3 ** -0.5])


def test_draw_figure_rejects_unknown_names():
    with pytest.raises(ValueError, match="name"):
        paper.draw_figure("fig11", {})


def test_figs_9_and_10_fit_their_curves_and_show_the_paper_in_an_inset():
    """A curve within 2 % of 1 is not squashed by the paper's 1.45: the axis fits it,
    and the paper's values are read in an inset on one scale with the curves."""
    x = np.linspace(0.95, 1.05, 11)
    fig9 = {"frequency_ratio": np.concatenate([x, x]), "solution": np.array(["AC"] * 11 + ["DC"] * 11),
            "response_ratio": np.concatenate([1.01 + 0.01 * x, 1.012 + 0.01 * x])}
    _, ax = drawn("fig9", fig9)
    lo, hi = ax.get_ylim()
    assert hi < 1.1 and lo > 0.98
    (inset,) = ax.child_axes
    assert inset.get_gid() == "paper-inset" and inset.get_ylim()[1] > published.value("fig9.peak_ratio")
    # near the curves, the levels are drawn on the axis itself: no inset
    fig9["response_ratio"] = np.concatenate([1.0 + 0.45 * np.exp(-((x - 1) / 0.01) ** 2)] * 2)
    _, ax = drawn("fig9", fig9)
    assert not ax.child_axes and ax.get_ylim()[1] > published.value("fig9.peak_ratio")


def test_fig10_paper_band_is_the_paper_colour_not_the_unstable_pink():
    from matplotlib.colors import same_color

    from rowcouple.pictures import palette

    fig10 = {"rotor_solidity": np.array([1.45, 1.45, 1.55, 1.55]), "gap_over_c": np.array([0.0, 1.0] * 2),
             "solution": np.array(["AC"] * 4), "peak_response_ratio": np.array([1.0, 1.02, 0.99, 1.01])}
    _, ax = drawn("fig10", fig10)
    patches = [p for a in [ax, *ax.child_axes] for p in a.patches]
    band = [p for p in patches if p.get_gid() == "paper-band"]
    assert len(band) == 1
    assert same_color(band[0].get_edgecolor()[:3], palette.PAPER_COLOUR)
    assert not any(same_color(p.get_facecolor()[:3], palette.UNSTABLE_COLOUR) for p in patches)
    assert not any(same_color(ln.get_color(), "tab:red") for ln in ax.lines)


def test_one_colour_per_row_role_in_figs_4_and_8(tables):
    """A rotor is the rotor colour in Fig. 4 (the middle row) and in Fig. 8 (the outer rows):
    the colour follows the role, not the index; the legend says what edge and fill mean."""
    from matplotlib.colors import same_color, to_rgb

    from rowcouple.pictures import palette

    def edge_colours(name):
        _, ax = drawn(name, tables[name])
        assert "edge" in ax.get_legend().get_title().get_text()
        assert "fill" in ax.get_legend().get_title().get_text()
        return {ln.get_label(): to_rgb(ln.get_color()) for ln in ax.lines if ln.get_marker() == "o"}

    fig4, fig8 = edge_colours("fig4"), edge_colours("fig8")
    assert same_color(fig4["rotor"], palette.ROLE_COLOURS["rotor"])
    assert same_color(fig8["stator"], palette.ROLE_COLOURS["stator"])
    rotors = [c for k, c in fig8.items() if k.startswith("rotor")]
    stators = [c for k, c in fig4.items() if k.startswith("stator")]
    # the two rotors of Fig. 8 are shades of the rotor colour, the two stators of Fig. 4 of the stator's
    for shades, role in ((rotors, "rotor"), (stators, "stator")):
        base = np.array(to_rgb(palette.ROLE_COLOURS[role]))
        assert len(shades) == 2 and not same_color(*shades)
        for c in shades:                  # on the line from the role's colour to black or to white
            c = np.array(c)
            to_black, to_white = c / base, (c - base) / (1.0 - base)
            assert np.allclose(to_black, to_black[0], atol=1e-4) or np.allclose(to_white, to_white[0], atol=1e-4)


def test_every_root_locus_axis_states_its_unit(tables):
    for name in ("fig3", "fig4", "fig6"):
        data = tables.get(name) or paper.fig6(deltas=[0.0, 0.5], betas=[90.0])
        _, ax = drawn(name, data)
        assert ax.get_xlabel().endswith("[-]") and ax.get_ylabel().endswith("[-]"), name
