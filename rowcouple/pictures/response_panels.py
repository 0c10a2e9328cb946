r"""The response panels: Fig. 2 (rotor-stator noise), Fig. 9 (forced response
against frequency) and Fig. 10 (peak forced response against the gap).

Each takes one figure's data (a dict of column arrays, :mod:`rowcouple.paper.data`)
and an optional ``Axes``, as the panels of :mod:`rowcouple.pictures.plotting` do
(which still names them). The axes of Figs. 9 and 10 fit their curves; the
paper's values (:mod:`rowcouple.pictures.published`) are drawn on the axes when
they lie near the curves and otherwise in an inset on one scale with them
(:func:`_paper_where_readable`), so a curve within 2 % of 1 is not squashed by
the paper's 1.45.
"""

from __future__ import annotations

import numpy as np

from . import palette
from . import published
from .figure_style import FONT_SIZE, PAPER_LINE as _PAPER, finish as _finish, new_axes as _axes

__all__ = ["PAPER_FIG9_PEAK_RATIO", "PAPER_FIG9_OFF_RESONANCE_RATIO", "PAPER_FIG10_HIGH_SOLIDITY",
           "PAPER_FIG10_HIGH_RANGE", "PAPER_FIG10_LOW_SOLIDITY", "PAPER_FIG10_LOW_LEVEL", "FIG2_AMPLITUDE_LABEL",
           "response_ratio", "peak_ratio_vs_gap", "noise_amplitude"]

#: Fig. 9: AC response over the isolated response at resonance ("nearly 45 % greater"), [-].
PAPER_FIG9_PEAK_RATIO = published.value("fig9.peak_ratio")
#: Fig. 9: the same away from resonance ("about 20 % greater"), [-].
PAPER_FIG9_OFF_RESONANCE_RATIO = published.value("fig9.off_resonance_ratio")
#: Fig. 10: rotor solidity whose peak ratio spans PAPER_FIG10_HIGH_RANGE, [-].
PAPER_FIG10_HIGH_SOLIDITY = published.value("fig10.high_solidity")
#: Fig. 10: "nearly 60 % above to 15 % below the isolated stator", [-].
PAPER_FIG10_HIGH_RANGE = (published.value("fig10.high_min"), published.value("fig10.high_max"))
#: Fig. 10: rotor solidity whose peak ratio stays near PAPER_FIG10_LOW_LEVEL, [-].
PAPER_FIG10_LOW_SOLIDITY = published.value("fig10.low_solidity")
#: Fig. 10: "about 13 % greater than the isolated stator", [-].
PAPER_FIG10_LOW_LEVEL = published.value("fig10.low_level")
#: Fig. 2: what the amplitude axis shows (:func:`rowcouple.response.noise.downstream_amplitude`).
FIG2_AMPLITUDE_LABEL = (r"$|p^+|/\rho V_2^2$ per unit stator gust $w/V_2$ [-]" "\n"
                        "(downstream-running wave, at the stator leading edge)")
#: Rotor solidities of Fig. 10, light to dark grey (an order; no red, no role colour, not the paper's purple).
_SOLIDITY_COLOURS = ("0.68", "0.38", "0.0")


def _fitted_limits(ys, include=(1.0,)):
    """y limits that fit the curves ``ys`` (and the isolated level 1), with a margin."""
    y = np.concatenate([np.ravel(np.asarray(v, float)) for v in ys] + [np.asarray(include, float)])
    y = y[np.isfinite(y)]
    lo, hi = float(y.min()), float(y.max())
    span = max(hi - lo, 1e-3 * max(abs(hi), 1.0))
    return lo - 0.08 * span, hi + 0.08 * span


def _paper_where_readable(ax, curves, levels, draw_paper, loc="upper right"):
    """Draw the paper's values on ``ax`` when they sit near the curves, else in an inset.

    The main axis always fits the curves (:func:`_fitted_limits`), so a curve that
    stays within a few per cent of 1 is not squashed by a published level far
    above it. If a published level lies more than half the curves' span outside
    that range, the axis gets headroom and an inset (``gid`` ``"paper-inset"``)
    shows the same curves on one scale with the published values; otherwise they
    are drawn on ``ax``.

    Parameters
    ----------
    curves : list of (x, y, style)
        The curves drawn on ``ax`` (redrawn small in the inset).
    levels : sequence of float
        Every published value the figure marks.
    draw_paper : callable
        ``draw_paper(target_ax)`` draws the published values on ``target_ax``.

    Returns
    -------
    matplotlib.axes.Axes or None
        The inset, if one was needed.
    """
    lo, hi = _fitted_limits([c[1] for c in curves])
    span = hi - lo
    if all(lo - 0.5 * span <= v <= hi + 0.5 * span for v in levels):
        draw_paper(ax)
        ax.set_ylim(min(lo, *levels) - 0.05 * span, max(hi, *levels) + 0.05 * span)
        return None
    ax.set_ylim(lo, hi + 1.6 * span)                      # the upper part holds the inset and the legend
    inset = ax.inset_axes([0.085, 0.54, 0.37, 0.38])
    inset.set_gid("paper-inset")
    for x, y, style in curves:
        inset.plot(x, y, **dict(style, label=None, lw=1.2))
    inset.axhline(1.0, color="0.5", lw=0.7)
    draw_paper(inset)
    everything = np.concatenate([np.ravel(c[1]) for c in curves] + [np.asarray(levels, float), [1.0]])
    a, b = float(np.nanmin(everything)), float(np.nanmax(everything))
    inset.set_ylim(a - 0.08 * (b - a), b + 0.08 * (b - a))
    inset.tick_params(labelsize=FONT_SIZE - 1)
    inset.set_title("with the paper's values", fontsize=FONT_SIZE, pad=3)
    inset.set_facecolor("white")
    return inset


def response_ratio(data, ax=None, title=None, paper_levels=False):
    """Stator response over isolated-stator response against omega/omega_u (Fig. 9).

    The axis fits the curves; the paper's levels are drawn on it when they are
    near the curves, else in an inset on one scale with them
    (:func:`_paper_where_readable`).

    Parameters
    ----------
    data : dict
        Columns ``frequency_ratio, solution, response_ratio``.
    paper_levels : bool, optional
        Draw the paper's levels: :data:`PAPER_FIG9_PEAK_RATIO` at resonance and
        :data:`PAPER_FIG9_OFF_RESONANCE_RATIO` away from it.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    sol = np.asarray(data["solution"])
    curves = []
    for name in dict.fromkeys(sol.tolist()):
        m = sol == name
        style = {"AC": dict(ls="-", color="tab:blue"), "DC": dict(ls="--", color="tab:red")}.get(name, {})
        x, y = np.asarray(data["frequency_ratio"])[m], np.asarray(data["response_ratio"])[m]
        ax.plot(x, y, label=name, **style)
        curves.append((x, y, style))
    ax.axhline(1.0, color="0.5", lw=0.8)
    if paper_levels:
        def draw_paper(target):
            target.axhline(PAPER_FIG9_PEAK_RATIO, label=f"paper: {PAPER_FIG9_PEAK_RATIO:g} at resonance",
                           **_PAPER)
            target.axhline(PAPER_FIG9_OFF_RESONANCE_RATIO, label=f"paper: {PAPER_FIG9_OFF_RESONANCE_RATIO:g} "
                           "away from resonance", **dict(_PAPER, ls=(0, (1, 1.5))))

        inset = _paper_where_readable(ax, curves, (PAPER_FIG9_PEAK_RATIO, PAPER_FIG9_OFF_RESONANCE_RATIO),
                                      draw_paper)
        if inset is not None:                        # the inset's paper lines named in the one legend
            ax.plot([], [], label=f"paper: {PAPER_FIG9_PEAK_RATIO:g} at resonance (inset)", **_PAPER)
            ax.plot([], [], label=f"paper: {PAPER_FIG9_OFF_RESONANCE_RATIO:g} away from resonance (inset)",
                    **dict(_PAPER, ls=(0, (1, 1.5))))
    ax.set_xlabel(r"$\omega_2/\omega_{u2}$ [-]")
    ax.set_ylabel(r"$|\alpha_2| / |\alpha_{2,\mathrm{isolated}}|$ [-]")
    return _finish(ax, title, loc="upper right" if paper_levels else "best")


def peak_ratio_vs_gap(data, ax=None, title=None, paper_levels=False):
    """Peak stator response ratio against the upstream gap, per rotor solidity (Fig. 10).

    Solidities in a sequential colour (light to dark: 1.45, 1.5, 1.55); AC solid,
    DC dashed. The paper's values are drawn in the paper's colour
    (:data:`rowcouple.pictures.palette.PAPER_COLOUR`, never the pink of
    "unstable"), on the axis when they are near the curves, else in an inset on
    one scale with them (:func:`_paper_where_readable`).

    Parameters
    ----------
    data : dict
        Columns ``rotor_solidity, gap_over_c, solution, peak_response_ratio``.
    paper_levels : bool, optional
        Draw the paper's values: the range :data:`PAPER_FIG10_HIGH_RANGE` of
        solidity 1.55 (a hatched band between its two ends) and
        :data:`PAPER_FIG10_LOW_LEVEL` of solidity 1.45 (dotted).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    sol = np.asarray(data["solution"])
    sols = np.asarray(data["rotor_solidity"], float)
    colours = dict(zip(sorted(set(sols.tolist())), _SOLIDITY_COLOURS * 2))
    curves = []
    for s in sorted(set(sols.tolist())):
        for name in dict.fromkeys(sol.tolist()):
            m = (sols == s) & (sol == name)
            order = np.argsort(data["gap_over_c"][m])
            style = dict(ls="-" if name == "AC" else "--", color=colours.get(s))
            x, y = np.asarray(data["gap_over_c"])[m][order], np.asarray(data["peak_response_ratio"])[m][order]
            ax.plot(x, y, label=f"rotor c/s = {s:g}, {name}", **style)
            curves.append((x, y, style))
    ax.axhline(1.0, color="0.5", lw=0.8)
    if paper_levels:
        lo, hi = PAPER_FIG10_HIGH_RANGE
        band = f"paper, c/s = {PAPER_FIG10_HIGH_SOLIDITY:g}: {lo:g} to {hi:g}"
        level = f"paper, c/s = {PAPER_FIG10_LOW_SOLIDITY:g}: \u2248 {PAPER_FIG10_LOW_LEVEL:g}"

        def draw_paper(target):
            target.axhspan(lo, hi, facecolor="none", edgecolor=palette.PAPER_COLOUR, hatch="///", lw=0,
                           alpha=0.35, zorder=-2, gid="paper-band")
            for v in (lo, hi):
                target.axhline(v, **dict(_PAPER, lw=0.9))
            target.axhline(PAPER_FIG10_LOW_LEVEL, **dict(_PAPER, ls=(0, (1, 1.5)), lw=1.4))

        inset = _paper_where_readable(ax, curves, (lo, hi, PAPER_FIG10_LOW_LEVEL), draw_paper)
        suffix = " (inset)" if inset is not None else ""
        ax.plot([], [], **dict(_PAPER, lw=0.9), label=band + suffix)
        ax.plot([], [], **dict(_PAPER, ls=(0, (1, 1.5)), lw=1.4), label=level + suffix)
    ax.set_xlabel("upstream axial gap / c [-]")
    ax.set_ylabel("peak response / peak isolated response [-]")
    return _finish(ax, title, loc="upper right" if paper_levels else "best")


def noise_amplitude(data, ax=None, title=None):
    """Downstream acoustic amplitude of the rotor-stator pair (Fig. 2).

    The data hold a Mach sweep at one gap and a gap sweep at one Mach number
    (:func:`rowcouple.response.noise.fig2_data`). With ``ax=None`` both are drawn on two new
    axes; with one Axes only the Mach sweep; with a pair of Axes, one each.

    Parameters
    ----------
    data : dict
        Columns ``relative_mach, gap_over_c, solution, amplitude``.

    Returns
    -------
    Axes or list of Axes
    """
    mach = np.asarray(data["relative_mach"], float)
    gap = np.asarray(data["gap_over_c"], float)
    amp = np.asarray(data["amplitude"], float)
    sol = np.asarray(data["solution"])
    if ax is None:
        import matplotlib.pyplot as plt

        _, axs = plt.subplots(1, 2, figsize=(10, 4.2))
        axs = list(axs)
    elif isinstance(ax, (list, tuple, np.ndarray)):
        axs = list(ax)
    else:
        axs = [ax]

    def mode(x):
        vals, counts = np.unique(x, return_counts=True)
        return vals[np.argmax(counts)]

    g0, m0 = mode(gap), mode(mach)
    panels = [("relative Mach number", mach, gap == g0, f"gap = {g0:g} c"),
              ("axial gap / c", gap, mach == m0, f"M = {m0:g}")]
    from rowcouple.response.noise_waves import resonant_machs

    sweep = mach[gap == g0]
    if sweep.size > 1:
        # where a neglected mode cuts on, the single-m model is singular: the peaks sit there
        res = [M for M in resonant_machs(float(sweep.max())) if M >= sweep.min()]
        for k, M in enumerate(res):
            axs[0].axvline(M, color="0.6", lw=0.7, ls=":", zorder=0, gid="resonant-mach",
                           label="acoustic resonances" if k == 0 else None)
    for a, (xlabel, x, sel, what) in zip(axs, panels):
        for name in dict.fromkeys(sol.tolist()):
            m = sel & (sol == name)
            order = np.argsort(x[m])
            a.plot(x[m][order], amp[m][order], label=f"{name} ({what})",
                   ls="-" if name != "isolated" else "--")
        a.set_xlabel(f"{xlabel} [-]", fontsize=FONT_SIZE + 1)
        a.set_ylabel(FIG2_AMPLITUDE_LABEL, fontsize=FONT_SIZE)
        a.legend(loc="best", fontsize=FONT_SIZE)
        a.tick_params(labelsize=FONT_SIZE)
        if title:
            a.set_title(title, fontsize=10)
    return axs if len(axs) > 1 else axs[0]
