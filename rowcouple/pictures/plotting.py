r"""Draw the paper's figures from the data of :mod:`rowcouple.paper.data`.

Every function takes one figure's data (a dict of column arrays) and an optional
matplotlib ``Axes``, draws on it and returns it; with ``ax=None`` a new figure is
made with :func:`matplotlib.pyplot.subplots`. Nothing here calls ``show`` or
chooses a backend.

* :func:`root_locus` -- Figs. 3, 5, 7: roots :math:`i\omega/\omega_u` (Eq. (13)) in
  the complex plane, one marker per solution, filled by beta, every other beta
  written beside its point (once where two solutions coincide, e.g. AC = NC
  below resonance), and the neutral-stability line Re = 0 (flutter to its right).
* :func:`dc_root_locus` -- Figs. 4, 8: every DC root coloured by the row that
  dominates its mode shape; where two roots of one beta nearly coincide the label
  reads "beta (2)", as in the paper.
* :func:`least_stable_vs_gap` -- Fig. 6: real part of the least stable root
  against delta/c, the isolated (NC) value drawn as the reference.
* :func:`response_ratio` -- Fig. 9, :func:`peak_ratio_vs_gap` -- Fig. 10,
  :func:`noise_amplitude` -- Fig. 2: the response panels, in
  :mod:`rowcouple.pictures.response_panels` (also named here).
* the paper's stated values (the ``PAPER_*`` constants: Fig. 3's flutter band,
  Fig. 6's thresholds, the levels of Figs. 9 and 10) are options of these
  functions; :func:`rowcouple.paper.data.draw_figure` draws any of Figs. 2-10 by name
  with them, as the gallery does.

Readability (at the gallery's saved size, 6.6 x 5.4 in): legends, ticks and
axis labels are at least :data:`FONT_SIZE` (9 pt); every root locus fills its
markers by beta on a cyclic colour map with a colour bar and writes every other
beta, placed so that no two labels overlap (a label that does not fit is left
out; the colour still tells its beta); the neutral line is named inside the
axes and the unstable half-plane is shaded. Only the drawing changes: the data
(and so the gallery's CSV files) do not depend on this module.
"""

from __future__ import annotations

import numpy as np

from . import palette
from . import published
from .figure_style import FONT_SIZE, PAPER_LINE as _PAPER, finish as _finish, new_axes as _axes
# the response panels (Figs. 2, 9, 10) and their published values, still named here
from .response_panels import (FIG2_AMPLITUDE_LABEL, PAPER_FIG9_OFF_RESONANCE_RATIO, PAPER_FIG9_PEAK_RATIO,
                              PAPER_FIG10_HIGH_RANGE, PAPER_FIG10_HIGH_SOLIDITY, PAPER_FIG10_LOW_LEVEL,
                              PAPER_FIG10_LOW_SOLIDITY, noise_amplitude, peak_ratio_vs_gap, response_ratio)

__all__ = [
    "PAPER_FIG3_FLUTTER_BETA_DEG",
    "PAPER_FIG6_UNSTABLE_BELOW",
    "PAPER_FIG6_STABILISING_ABOVE",
    "PAPER_FIG9_PEAK_RATIO",
    "PAPER_FIG9_OFF_RESONANCE_RATIO",
    "PAPER_FIG10_HIGH_SOLIDITY",
    "PAPER_FIG10_HIGH_RANGE",
    "PAPER_FIG10_LOW_SOLIDITY",
    "PAPER_FIG10_LOW_LEVEL",
    "FIG2_AMPLITUDE_LABEL",
    "root_locus",
    "dc_root_locus",
    "least_stable_vs_gap",
    "response_ratio",
    "peak_ratio_vs_gap",
    "noise_amplitude",
    "ROOT_XLABEL",
    "ROOT_YLABEL",
]

ROOT_XLABEL = r"Re$(i\omega/\omega_u)$ [-]"
ROOT_YLABEL = r"Im$(i\omega/\omega_u)$ [-]"
_STYLE = {
    "NC": dict(marker="o", mfc="none", color="0.25", ms=8.5, mew=1.2),
    "AC": dict(marker="s", mfc="none", color="tab:blue", ms=5.5, mew=1.2),
    "DC": dict(marker="^", mfc="none", color="tab:red", ms=6.5, mew=1.2),
    "DC_all": dict(marker="v", mfc="none", color="tab:orange", ms=6.5, mew=1.2),
}

#: Legend title of a root locus: what the marker and its fill say.
LOCUS_LEGEND_TITLE = "marker: solution; fill: \u03b2 (colour bar)"
#: Legend title of a DC root locus: what the edge and the fill of a marker say.
DC_LEGEND_TITLE = ("edge: row dominating the mode\n(two of a kind: dark upstream, light downstream)\n"
                   "fill: \u03b2 (colour bar)")
#: Size of the beta labels beside root-locus points, [pt].
LABEL_SIZE = 7.5
#: Cyclic colour map of beta in (-180, 180] deg (the fill colour of every root).
BETA_CMAP = "twilight_shifted"
#: Fill of the unstable half-plane Re(i omega/omega_u) > 0 (:data:`rowcouple.pictures.palette.UNSTABLE_COLOUR`).
UNSTABLE_COLOUR = palette.UNSTABLE_COLOUR

# The paper's stated values, drawn on the figures so the reader compares without
# reading the text: names kept from before the registry; every number is read from
# :mod:`rowcouple.pictures.published`, their one home.
#: Fig. 3: the AC roots with 75 <= beta_2 <= 120 deg flutter (Re > 0), [deg].
PAPER_FIG3_FLUTTER_BETA_DEG = (min(published.values("fig3.ac_flutter_betas")),
                               max(published.values("fig3.ac_flutter_betas")))
#: Fig. 6: the rotor is unstable for delta/c below this, [-].
PAPER_FIG6_UNSTABLE_BELOW = published.value("fig6.unstable_below")
#: Fig. 6: the coupling is stabilising for delta/c above this, [-].
PAPER_FIG6_STABILISING_ABOVE = published.value("fig6.stabilising_above")


def _neutral_line(ax):
    """The neutral line Re = 0, its name inside the axes, the unstable side shaded."""
    ax.autoscale_view()
    lo, hi = ax.get_xlim()
    span = max(hi - lo, 1e-12)
    hi = max(hi, 0.0) + 0.12 * span
    lo = min(lo, -0.05 * span)
    ax.axvspan(0.0, hi, color=UNSTABLE_COLOUR, zorder=-2, lw=0, gid="unstable-half-plane")
    ax.axvline(0.0, color="k", lw=0.9, zorder=0)
    ax.set_xlim(lo, hi)
    y0, y1 = ax.get_ylim()
    ax.set_ylim(y0, y1 + 0.2 * (y1 - y0))      # headroom for the legend and the texts
    ax.text(-0.004 * (hi - lo), 0.015, "neutral stability", transform=ax.get_xaxis_transform(), ha="right",
            va="bottom", rotation=90, fontsize=FONT_SIZE, color="k", gid="neutral-text")
    ax.text(0.5 * hi, 0.985, "unstable\n(flutter)", transform=ax.get_xaxis_transform(), ha="center",
            va="top", fontsize=FONT_SIZE - 1, color="tab:red", gid="unstable-text")


def _label(ax, x, y, text, dx, dy, colour, leader=False):
    arrow = dict(arrowstyle="-", lw=0.5, color=colour, shrinkA=0, shrinkB=2) if leader else None
    return ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=LABEL_SIZE,
                       color=colour, ha="left" if dx > 0 else "right" if dx < 0 else "center",
                       va="center", arrowprops=arrow, gid="beta-label")


def _beta_text(betas):
    """'20'; '+-20' for opposite angles; '+-170...180' or 'a...b' for a run of close roots."""
    b = sorted(set(float(x) for x in betas))
    mags = sorted(set(abs(x) for x in b))
    if len(b) > 1 and all(-x in b for x in b if x != 180.0) and (180.0 not in b or -180.0 in b):
        lo, hi = mags[0], mags[-1]
        return f"\u00b1{hi:g}" if lo == hi else f"\u00b1{lo:g}\u2026{hi:g}"
    if len(b) <= 2:
        return "/".join(f"{x:g}" for x in b)
    return f"{b[0]:g}\u2026{b[-1]:g}"


def _labelled_betas(betas):
    """Every other beta of the sorted distinct values (more apart when there are many).

    The labelled set always contains the beta closest to 0, so round angles are named.
    """
    u = np.unique(np.asarray(betas, float))
    if u.size == 0:
        return u
    every = max(2, int(np.ceil(u.size / 13)))
    k0 = int(np.argmin(np.abs(u)))
    return u[(np.arange(u.size) - k0) % every == 0]


def _place_labels(ax, items, points):
    """Write each (x, y, text, colour) beside its point without overlapping another label.

    Greedy, in display coordinates at the figure's final layout: try eight
    directions near the point, then farther out with a leader line; a label that
    fits nowhere inside the axes is left out (the colour of the point still gives
    its beta). ``points`` (x, y) are the markers that labels must not cover.
    """
    if not items:
        return []
    fig = ax.figure
    if fig.get_layout_engine() is not None:
        fig.draw_without_rendering()          # run the layout engine: the final axes position
    px = fig.dpi / 72.0
    box = ax.get_window_extent()
    to_disp = ax.transData.transform
    occupied = []
    r_mark = 3.5 * px
    for x, y in to_disp(np.asarray(points, float).reshape(-1, 2)):
        occupied.append((x - r_mark, y - r_mark, x + r_mark, y + r_mark))
    # the legend and the texts of the neutral line are taken too
    try:
        renderer = fig.canvas.get_renderer()
    except AttributeError:                    # a canvas without a renderer: markers only
        renderer = None
    if renderer is not None:
        fixed = [t for t in ax.texts if t.get_gid() in ("neutral-text", "unstable-text")]
        if ax.get_legend() is not None:
            fixed.append(ax.get_legend())
        for artist in fixed:
            e = artist.get_window_extent(renderer)
            occupied.append((e.x0 - px, e.y0 - px, e.x1 + px, e.y1 + px))
    dirs = [(1, 0.6), (-1, 0.6), (1, -0.6), (-1, -0.6), (0, 1.3), (0, -1.3), (1, 0), (-1, 0)]
    placed = []
    for x, y, text, colour in items:
        X, Y = to_disp((x, y))
        w = (0.6 * LABEL_SIZE * len(text) + 3) * px
        h = (1.45 * LABEL_SIZE + 1) * px
        done = False
        for radius, leader in ((6.0, False), (14.0, True), (24.0, True)):
            for ux, uy in dirs:
                dx, dy = ux * radius, uy * radius * 0.8
                cx, cy = X + dx * px, Y + dy * px
                x0 = cx if ux > 0 else cx - w if ux < 0 else cx - w / 2
                cand = (x0, cy - h / 2, x0 + w, cy + h / 2)
                if cand[0] < box.x0 or cand[2] > box.x1 or cand[1] < box.y0 or cand[3] > box.y1:
                    continue
                if any(cand[0] < o[2] and o[0] < cand[2] and cand[1] < o[3] and o[1] < cand[3] for o in occupied):
                    continue
                placed.append(_label(ax, x, y, text, dx, dy, colour, leader))
                occupied.append(cand)
                done = True
                break
            if done:
                break
    return placed


def _beta_limits(beta):
    """Colour limits and map of the beta fill: the full circle on the cyclic map, or,
    when every beta lies within a half circle (Fig. 8's cut-on window), that range."""
    beta = np.asarray(beta, float)
    if beta.size and np.ptp(beta) <= 90.0:
        top = max(np.max(np.abs(beta)), 1.0)
        return -top, top, "coolwarm"
    return -180.0, 180.0, BETA_CMAP


def _beta_fill(ax, x, y, beta, size, limits=(-180.0, 180.0, BETA_CMAP)):
    """Fill markers by beta; returns the collection for a colour bar."""
    lo, hi, cmap = limits
    return ax.scatter(x, y, c=beta, cmap=cmap, vmin=lo, vmax=hi, s=size, linewidths=0,
                      zorder=2, label="_beta_fill")


def _finish_locus(ax, title, fill, legend_title):
    """The frame of a root locus: the axes' labels, the neutral line, the IBPA colour bar
    (when ``fill`` is the scatter coloured by IBPA) and the legend."""
    ax.set_xlabel(ROOT_XLABEL)
    ax.set_ylabel(ROOT_YLABEL)
    _neutral_line(ax)
    if fill is not None:
        _beta_colourbar(ax, fill)
    _finish(ax, title, loc="upper left", legend_title=legend_title)


def _beta_colourbar(ax, mappable):
    cb = ax.figure.colorbar(mappable, ax=ax, pad=0.015, fraction=0.05, aspect=30)
    cb.set_label(r"$\beta$ [deg] (fill colour)", fontsize=FONT_SIZE)
    lo, hi = mappable.get_clim()
    if hi - lo >= 300:
        cb.set_ticks(np.arange(-180, 181, 60))
    cb.ax.tick_params(labelsize=FONT_SIZE)
    return cb


def root_locus(data, ax=None, solutions=None, label=True, title=None, paper_flutter_band=None,
               colourbar=True):
    """Roots of Eq. (13) per solution, coloured by beta, every other beta written (Figs. 3, 5, 7).

    Each solution has its own marker (NC circle, AC square, DC triangle); the fill
    colour gives beta (colour bar). Every other beta is written beside its point
    (:func:`_labelled_betas`), once where two solutions coincide (AC = NC below
    resonance; +-beta of a symmetric row), placed so that no two labels overlap.
    The neutral line Re = 0 is drawn with its name and the unstable half-plane
    shaded.

    Parameters
    ----------
    data : dict
        Columns ``beta_deg, solution, re, im``.
    ax : matplotlib.axes.Axes, optional
    solutions : sequence of str, optional
        Solutions to draw (default: all, in order of appearance).
    label : bool, optional
        Write beta [deg] beside every other point.
    title : str, optional
    paper_flutter_band : (float, float), optional
        Ring the AC roots whose beta lies in this range [deg]: the paper's
        flutter band (:data:`PAPER_FIG3_FLUTTER_BETA_DEG` for Fig. 3).
    colourbar : bool, optional
        Add the beta colour bar.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    sol = np.asarray(data["solution"])
    names = list(dict.fromkeys(sol.tolist())) if solutions is None else list(solutions)
    re, im, beta = (np.asarray(data[k], float) for k in ("re", "im", "beta_deg"))
    shown = np.isin(sol, names)
    span = max(np.ptp(re[shown]) if shown.any() else 0.0, np.ptp(im[shown]) if shown.any() else 0.0, 1e-12)
    labels = []                                # [x, y, betas, colour], one per place
    fill = None
    wanted = set(_labelled_betas(beta[shown]).tolist()) if label else set()
    for name in names:
        m = sol == name
        style = dict(_STYLE.get(name, dict(marker="o", mfc="none", ms=6)))
        ax.plot(re[m], im[m], ls="none", label=name, zorder=3, **style)
        fill = _beta_fill(ax, re[m], im[m], beta[m], (0.62 * style.get("ms", 6)) ** 2, _beta_limits(beta[shown]))
        for b, x, y in zip(beta[m], re[m], im[m]):
            # points that coincide share one label
            for lab in labels:
                if np.hypot(x - lab[0], y - lab[1]) < 0.005 * span:
                    if b not in lab[2]:
                        lab[2].append(b)
                    break
            else:
                labels.append([x, y, [b], "0.15"])
    if paper_flutter_band is not None:
        lo, hi = sorted(float(v) for v in paper_flutter_band)
        m = (sol == "AC") & (beta >= lo) & (beta <= hi)
        ax.plot(re[m], im[m], ls="none", marker="o", ms=14, mfc="none", mec=palette.PAPER_COLOUR, mew=1.4,
                zorder=1, label=f"paper: AC flutters for {lo:g}\u00b0 \u2264 \u03b2 \u2264 {hi:g}\u00b0")
    _finish_locus(ax, title, fill if colourbar else None, LOCUS_LEGEND_TITLE)
    items = [(x, y, _beta_text(b), c) for x, y, b, c in labels if wanted & set(b)]
    _place_labels(ax, items, np.column_stack([re[shown], im[shown]]))
    return ax


def dc_root_locus(data, ax=None, row_names=None, label=True, title=None, coincide=None, colourbar=True):
    """All DC roots: edge colour the row dominating the mode, fill colour beta (Figs. 4, 8).

    Parameters
    ----------
    data : dict
        Columns ``beta_deg, root, re, im, row``.
    ax : matplotlib.axes.Axes, optional
    row_names : sequence of str, optional
        Legend names of rows 0, 1, 2, ... (default "row 0", ...).
    label : bool, optional
        Write every other beta beside its points (no two labels overlapping);
        "beta (2)" where two roots of one beta lie within ``coincide`` of each
        other (one label for the pair).
    title : str, optional
    coincide : float, optional
        Distance below which two roots count as indistinguishable (default 1.5 % of
        the plotted extent).
    colourbar : bool, optional

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    rows = np.asarray(data["row"], int)
    re, im, beta = (np.asarray(data[k], float) for k in ("re", "im", "beta_deg"))
    fill = None
    n_rows = max(len(row_names) if row_names is not None else 0, int(rows.max()) + 1 if rows.size else 0)
    names = [row_names[r] if row_names is not None and r < len(row_names) else f"row {r}" for r in range(n_rows)]
    colours = palette.row_colours(names)
    where = palette.position_names(names)
    for r in sorted(set(rows.tolist())):
        m = rows == r
        shade = where[r][where[r].find(" ("):] if " (" in where[r] else ""
        ax.plot(re[m], im[m], ls="none", marker="o", mfc="none", ms=7.5, mew=1.6, zorder=3,
                color=colours[r], label=f"{names[r]}{shade}")
        fill = _beta_fill(ax, re[m], im[m], beta[m], 22.0, _beta_limits(beta))
    items = []
    if label and re.size:
        if coincide is None:
            span = max(np.ptp(re), np.ptp(im), 1e-12)
            coincide = 0.015 * span
        wanted = set(_labelled_betas(beta).tolist())
        done = np.zeros(re.size, bool)
        for i in range(re.size):
            if done[i]:
                continue
            same = (beta == beta[i]) & ~done & (np.hypot(re - re[i], im - im[i]) < coincide)
            done |= same
            if beta[i] in wanted:
                text = f"{beta[i]:g}" + (f" ({int(same.sum())})" if same.sum() > 1 else "")
                items.append((re[i], im[i], text, colours[rows[i]]))
    _finish_locus(ax, title, fill if colourbar else None, DC_LEGEND_TITLE)
    _place_labels(ax, items, np.column_stack([re, im]))
    return ax


def least_stable_vs_gap(data, ax=None, title=None, paper_thresholds=False):
    """Re of the least stable root against delta/c; NC dashed as reference (Fig. 6).

    Parameters
    ----------
    data : dict
        Columns ``delta_over_c, solution, re, im, beta_deg``.
    paper_thresholds : bool, optional
        Mark the paper's thresholds: rotor unstable for delta/c <
        :data:`PAPER_FIG6_UNSTABLE_BELOW`, coupling stabilising for delta/c >
        :data:`PAPER_FIG6_STABILISING_ABOVE`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    sol = np.asarray(data["solution"])
    for name in dict.fromkeys(sol.tolist()):
        m = sol == name
        order = np.argsort(data["delta_over_c"][m])
        style = {"NC": dict(ls="--", color="0.3", label="NC (isolated rotor)"),
                 "AC": dict(ls="-", color="tab:blue", label="AC"),
                 "DC": dict(ls=":", color="tab:red", lw=2.0, label="DC (rotor roots)"),
                 "DC_all": dict(ls="-.", color="tab:orange", lw=1.0, label="DC (all roots)")}.get(
            name, dict(label=name))
        ax.plot(data["delta_over_c"][m][order], data["re"][m][order], **style)
    ax.axhline(0.0, color="k", lw=0.9)
    lo, hi = ax.get_ylim()
    if hi > 0:
        ax.axhspan(0.0, hi, color=UNSTABLE_COLOUR, zorder=-2, lw=0)
        ax.text(0.99, hi, "unstable (flutter) ", ha="right", va="top", fontsize=FONT_SIZE - 1, color="tab:red",
                transform=ax.get_yaxis_transform())
        ax.set_ylim(lo, hi)
    if paper_thresholds:
        a, b = PAPER_FIG6_UNSTABLE_BELOW, PAPER_FIG6_STABILISING_ABOVE
        ax.axvline(a, label=f"paper: rotor unstable for $\\delta/c$ < {a:g}", **_PAPER)
        ax.axvline(b, label=f"paper: coupling stabilising for $\\delta/c$ > {b:g}",
                   **dict(_PAPER, ls=(0, (1, 1.5))))
    ax.set_xlabel(r"$\delta/c$ [-]")
    ax.set_ylabel(r"Re$(i\omega/\omega_u)$ of least stable root [-]")
    return _finish(ax, title)
