r"""A root, its mode and its waves: the root locus linked to the wave field.

:func:`plot_linked` draws, for the middle row of configuration I or II
(:func:`rowcouple.pictures.explorer_data.root_locus_data`), three linked panels:

1. the root locus (NC and AC, or all DC roots) with the selected root ringed;
2. that root's mode: the torsion amplitude and phase of every row. For AC (and
   NC) the studied row vibrates alone, its neighbours rigid, so the mode is
   (0, 1, 0); for DC it is the eigenvector of Eq. (9) at that root
   (:func:`rowcouple.response.stability.dc_roots`, largest component 1);
3. the wave field that mode sends through the rows
   (:func:`rowcouple.pictures.wavefield.wave_field` with the mode shape as the source):
   the acoustic pressure or the vorticity, in the absolute frame or a row's frame.

Moving ``gap`` moves the middle row between its neighbours, as Fig. 6 (I) or
Fig. 10 (II) does: the same root's waves, reflected with new phases, are the
change of the least stable root behind those figures.

:func:`linked_explorer` puts the same function behind ipywidgets (root by its IBPA
and, for DC, by the row that dominates its mode; gap; coupling; frame;
quantity). It only calls the public functions of :mod:`rowcouple.pictures.widgets`,
:mod:`rowcouple.coupling.system`, :mod:`rowcouple.response.stability`, :mod:`rowcouple.pictures.plotting`
and :mod:`rowcouple.pictures.wavefield`. An update reuses the cached isolated-row
coefficients, so a change of beta, root, gap or frame costs the small wave
systems, the DC eigenproblems and the drawing.

Examples
--------
>>> d = linked_data("I", beta=90.0)
>>> d.mode.round(12).tolist(), round(d.root.real, 4)
([0j, (1+0j), 0j], -0.0327)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import palette
from . import plotting

from . import schematic

from . import wavefield
from rowcouple.coupling.system import couple
from rowcouple.response.stability import dc_roots
from .explorer_data import ROOT_LOCUS_REDUCED_FREQUENCY, _choice, root_locus_data

__all__ = ["LinkedData", "linked_data", "plot_linked", "linked_explorer", "LINKED_COUPLINGS", "FRAMES"]

#: Couplings of the linked explorer (NC has no waves to show).
LINKED_COUPLINGS = ("AC", "DC")
#: Frames offered by the explorer: the absolute frame and each row's.
FRAMES = ("absolute", 0, 1, 2)


@dataclass(frozen=True)
class LinkedData:
    r"""The numbers behind :func:`plot_linked`.

    Attributes
    ----------
    locus : rowcouple.pictures.explorer_data.LocusData
    beta_deg : float
        IBPA of the studied row, [deg].
    root : complex
        :math:`i\omega_j/\omega_{uj}` of the selected root (Eq. (13)).
    root_index : int or None
        For DC, which of the roots at this beta (least stable first).
    dominant_row : int
        Row with the largest mode-shape component.
    mode : (n,) complex
        Torsion amplitudes of the rows (largest 1).
    field : rowcouple.pictures.wavefield.WaveField
    """

    locus: object
    beta_deg: float
    root: complex
    root_index: int | None
    dominant_row: int
    mode: np.ndarray
    field: object


def linked_data(configuration="I", gap=None, coupling="AC", beta=90.0, row=None, rotor_solidity=None,
                mach=0.8) -> LinkedData:
    r"""Root, mode shape and wave field of one root of the middle row.

    Parameters
    ----------
    configuration : {"I", "II"}
    gap : float, optional
        :math:`\delta` (I) or the upstream gap (II), [chord], 0..1 (default: the
        paper's 0.1 or 0.5).
    coupling : {"AC", "DC"}
    beta : float
        IBPA of the middle row, on the 15-degree grid of the locus, [deg]. For DC
        it must be a cut-on IBPA (the DC roots are solved there only).
    row : int, optional
        DC: pick the root whose mode is dominated by this row (default: the
        middle row; if no root is, the root with the largest component in
        that row); ignored for AC.
    rotor_solidity, mach : float, optional
        As in :func:`rowcouple.pictures.explorer_data.explorer_system` (default: the paper's).

    Returns
    -------
    LinkedData

    Raises
    ------
    ValueError
        For a choice that is not offered, or a beta that is not on the locus.
    """
    configuration = _choice("configuration", configuration, ("I", "II"))
    coupling = _choice("coupling", coupling, LINKED_COUPLINGS)
    gap = (0.1 if configuration == "I" else 0.5) if gap is None else float(gap)
    sigma = (1.4 if configuration == "I" else 1.5) if rotor_solidity is None else float(rotor_solidity)
    locus = root_locus_data(configuration, gap, sigma, mach, coupling, 15.0)
    table = locus.ac if coupling == "AC" else locus.dc
    betas = np.asarray(table["beta_deg"], float)
    beta = float(beta)
    if not np.any(betas == beta):
        valid = ", ".join(f"{b:g}" for b in np.unique(betas))
        raise ValueError(f"beta must be one of the solved IBPAs of this locus ({valid}) [deg], got {beta:g}")
    system, j = locus.system, locus.row
    cs = couple(system, j, ROOT_LOCUS_REDUCED_FREQUENCY, ibpa_deg=beta)
    n = len(system)
    if coupling == "AC":
        k = int(np.flatnonzero(betas == beta)[0])
        root = complex(table["re"][k], table["im"][k])
        mode = np.zeros(n, complex)
        mode[j] = 1.0
        index, dominant = None, j
    else:
        res = dc_roots(system, j, ROOT_LOCUS_REDUCED_FREQUENCY, [beta], couplings=[cs])
        want = j if row is None else int(row)
        if not 0 <= want < n:
            raise ValueError(f"row must be a row index 0..{n - 1}, got {row!r}")
        dom = np.asarray(res.dominant_row[0])
        cand = np.flatnonzero(dom == want)
        index = int(cand[0]) if cand.size else int(np.argmax(np.abs(res.eigenvector[0][:, want])))
        root = complex(res.root[0, index])
        mode = np.asarray(res.eigenvector[0, index], complex)
        dominant = int(dom[index])
    field = wavefield.wave_field(system, cs, mode)
    return LinkedData(locus, beta, root, index, dominant, mode, field)


def _draw_mode(ax, data, names):
    n = len(data.mode)
    amp, ph = np.abs(data.mode), np.degrees(np.angle(data.mode))
    colours = palette.row_colours(data.locus.system)
    ax.bar(range(n), amp, color=colours, alpha=0.8)
    for k in range(n):
        text = f"{amp[k]:.3g}, {ph[k]:+.0f}\u00b0" if amp[k] > 1e-9 else "rigid"
        ax.text(k, amp[k] + 0.03, text, ha="center", va="bottom", fontsize=plotting.FONT_SIZE)
    ax.set_xticks(range(n))
    ax.set_xticklabels(names, fontsize=plotting.FONT_SIZE)
    ax.set_ylim(0, 1.25)
    ax.set_ylabel("torsion amplitude [-] (phase above each bar)", fontsize=plotting.FONT_SIZE)
    ax.tick_params(labelsize=plotting.FONT_SIZE)


def plot_linked(configuration="I", gap=None, coupling="AC", beta=90.0, row=None, frame="absolute",
                quantity="pressure", fig=None):
    """Root locus, the selected root's mode, and its wave field (three linked panels).

    Parameters
    ----------
    configuration, gap, coupling, beta, row
        As in :func:`linked_data`.
    frame : "absolute" or int
        Frame of the wave field (:mod:`rowcouple.pictures.wavefield`).
    quantity : {"pressure", "A+", "A-", "vorticity"}
    fig : matplotlib.figure.Figure, optional
        Drawn on a new pyplot figure if None.

    Returns
    -------
    matplotlib.figure.Figure
        Its ``linked`` attribute holds the :class:`LinkedData`.
    """
    data = linked_data(configuration, gap, coupling, beta, row)
    names = [r.name or f"row {k}" for k, r in enumerate(data.locus.system)]
    if fig is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(11.0, 8.0))
    # fixed margins, no layout engine: a redraw costs one draw, not three
    grid = fig.add_gridspec(2, 2, width_ratios=(1.7, 1.0), height_ratios=(1.15, 1.0), left=0.07, right=0.97,
                            bottom=0.07, top=0.95, wspace=0.25, hspace=0.3)
    ax_locus, ax_mode, ax_field = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1]), \
        fig.add_subplot(grid[1, :])
    ax_locus.plot([data.root.real], [data.root.imag], ls="none", marker="o", ms=17, mfc="none",
                  mec="k", mew=2.0, zorder=5, label=f"selected: $\\beta$ = {data.beta_deg:g}", gid="selected-root")
    if coupling == "AC":
        loc = data.locus
        both = {k: np.concatenate([loc.nc[k], loc.ac[k]]) for k in loc.nc}
        plotting.root_locus(both, ax_locus, solutions=["NC", "AC"])
    else:
        plotting.dc_root_locus(data.locus.dc, ax_locus, row_names=names)
    what = names[data.dominant_row]
    ax_locus.set_title(f"Configuration {configuration}, {coupling}: root at $\\beta$ = {data.beta_deg:g} deg, "
                       f"{data.root.real:+.4f} {data.root.imag:+.4f}i ({what} mode)", fontsize=plotting.FONT_SIZE)
    _draw_mode(ax_mode, data, names)
    ax_mode.set_title("mode shape" + (" (neighbours rigid)" if coupling == "AC" else " (DC eigenvector)"),
                      fontsize=plotting.FONT_SIZE)
    gap_value = data.locus.system.gaps[0]
    wavefield.draw_field(data.field, quantity, ax_field, 0.0, frame, wavefield.field_grid(data.field, nx=200),
                         fontsize=plotting.FONT_SIZE,
                         title=f"{wavefield._LABELS[quantity]} of this mode, {wavefield._frame_name(data.field, frame)}"
                               f", t = 0; first gap {gap_value:.2f} c; acoustic waves "
                               f"{'cut on' if data.field.cut_on else 'cut off (dropped)'}")
    fig.linked = data
    return fig


def linked_explorer():
    """Controls over :func:`plot_linked` (an ``ipywidgets.interactive``).

    beta (15-degree steps, -180..180), gap 0..1 (0.05), coupling AC/DC, the row
    whose DC mode to show, the frame and the quantity. A beta where the
    chosen coupling has no root (DC below resonance) shows a short message
    instead of a figure.

    Returns
    -------
    ipywidgets.interactive
    """
    import ipywidgets as widgets

    style = {"description_width": "initial"}
    configuration = widgets.Dropdown(options=[("I: stator, rotor, stator", "I"), ("II: rotor, stator, rotor", "II")],
                                     value="I", description="configuration", style=style)
    beta = widgets.SelectionSlider(options=[(f"{b:g}", float(b)) for b in np.arange(-180.0, 181.0, 15.0)],
                                   value=90.0, description="root at beta [deg]", continuous_update=False,
                                   style=style)
    gap = widgets.SelectionSlider(options=[(f"{g:.2f}", round(float(g), 2)) for g in np.linspace(0, 1, 21)],
                                  value=0.1, description="gap / c", continuous_update=False, style=style)
    coupling = widgets.Dropdown(options=list(LINKED_COUPLINGS), value="AC", description="coupling", style=style)
    row = widgets.Dropdown(options=[("middle row", 1), ("first row", 0), ("last row", 2)], value=1,
                           description="DC mode dominated by", style=style)
    frame = widgets.Dropdown(options=[("absolute", "absolute"), ("row 0", 0), ("row 1", 1), ("row 2", 2)],
                             value="absolute", description="frame", style=style)
    quantity = widgets.Dropdown(options=list(wavefield.QUANTITIES), value="pressure", description="field",
                                style=style)

    def callback(configuration, beta, gap, coupling, row, frame, quantity):
        import matplotlib.pyplot as plt

        try:
            plot_linked(configuration, gap, coupling, beta, row, frame, quantity)
            plt.show()
        except Exception as exc:  # noqa: BLE001 - a widget never shows a traceback
            plt.close("all")
            fig, ax = plt.subplots(figsize=(11.0, 2.0))
            ax.axis("off")
            ax.text(0.5, 0.5, f"No root to show here: {exc}", ha="center", va="center", wrap=True,
                    fontsize=plotting.FONT_SIZE, color="tab:red")
            plt.show()

    return widgets.interactive(callback, configuration=configuration, beta=beta, gap=gap, coupling=coupling,
                               row=row, frame=frame, quantity=quantity)


def _timing(repeat=3):  # pragma: no cover - a measurement, run by hand or the benchmark
    """Best warm time of one plot_linked call per kind of change, [s]."""
    import time

    import matplotlib.pyplot as plt

    plot_linked("I", 0.1, "AC", 90.0)
    plt.close("all")
    out = {}
    for what, kw in {"beta": dict(beta=105.0), "gap": dict(gap=0.15), "DC": dict(coupling="DC"),
                     "frame": dict(frame=1)}.items():
        best = math.inf
        for _ in range(repeat):
            t0 = time.perf_counter()
            fig = plot_linked(**{"configuration": "I", "gap": 0.1, "coupling": "AC", "beta": 90.0, **kw})
            fig.canvas.draw()
            best = min(best, time.perf_counter() - t0)
            plt.close(fig)
        out[what] = best
    return out
