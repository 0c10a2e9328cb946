r"""Draw the paper's figures from the data of :mod:`rowcouple.paper`.

Every function takes one figure's data (a dict of column arrays) and an optional
matplotlib ``Axes``, draws on it and returns it; with ``ax=None`` a new figure is
made with :func:`matplotlib.pyplot.subplots`. Nothing here calls ``show`` or
chooses a backend.

* :func:`root_locus` -- Figs. 3, 5, 7: roots :math:`i\omega/\omega_u` (Eq. (13)) in
  the complex plane, one marker per solution, each point's beta written beside
  it (once where two solutions coincide, e.g. AC = NC below resonance), and the
  neutral-stability line Re = 0 (flutter to its right).
* :func:`dc_root_locus` -- Figs. 4, 8: every DC root coloured by the row that
  dominates its mode shape; where two roots of one beta nearly coincide the label
  reads "beta (2)", as in the paper.
* :func:`least_stable_vs_gap` -- Fig. 6: real part of the least stable root
  against delta/c, the isolated (NC) value drawn as the reference.
* :func:`response_ratio` -- Fig. 9, :func:`peak_ratio_vs_gap` -- Fig. 10.
* :func:`noise_amplitude` -- Fig. 2 (Mach sweep and gap sweep).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "root_locus",
    "dc_root_locus",
    "least_stable_vs_gap",
    "response_ratio",
    "peak_ratio_vs_gap",
    "noise_amplitude",
    "ROOT_XLABEL",
    "ROOT_YLABEL",
]

ROOT_XLABEL = r"Re$(i\omega/\omega_u)$"
ROOT_YLABEL = r"Im$(i\omega/\omega_u)$"
_STYLE = {
    "NC": dict(marker="o", mfc="none", color="0.25"),
    "AC": dict(marker="s", mfc="none", color="tab:blue"),
    "DC": dict(marker="^", mfc="none", color="tab:red"),
    "DC_all": dict(marker="v", mfc="none", color="tab:orange"),
}
_ROW_COLOURS = ("tab:green", "tab:red", "tab:purple", "tab:brown", "tab:olive")



def _finish(ax, title, legend_size=8):
    """Legend and optional title, shared by every figure; returns ``ax``."""
    ax.legend(loc="best", fontsize=legend_size)
    if title:
        ax.set_title(title, fontsize=10)
    return ax

def _axes(ax, **subplot_kw):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(6.4, 5.2), **subplot_kw)
    return ax


def _neutral_line(ax):
    ax.axvline(0.0, color="k", lw=0.9, zorder=0)
    ax.text(0.0, 1.0, " neutral stability", transform=ax.get_xaxis_transform(), ha="left",
            va="top", fontsize=7, color="k")


def _label(ax, x, y, text, dx, dy, colour):
    ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=6.5,
                color=colour, ha="left" if dx >= 0 else "right", va="center")


def _beta_text(betas):
    """'20', '+-20' for a pair of opposite angles, else 'a/b'."""
    b = sorted(set(float(x) for x in betas))
    if len(b) == 2 and b[0] == -b[1] != 0.0:
        return f"\u00b1{b[1]:g}"
    return "/".join(f"{x:g}" for x in b)


def root_locus(data, ax=None, solutions=None, label=True, title=None):
    """Roots of Eq. (13) per solution, with beta beside each point (Figs. 3, 5, 7).

    Parameters
    ----------
    data : dict
        Columns ``beta_deg, solution, re, im``.
    ax : matplotlib.axes.Axes, optional
    solutions : sequence of str, optional
        Solutions to draw (default: all, in order of appearance).
    label : bool, optional
        Write each point's beta [deg] beside it.
    title : str, optional

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    sol = np.asarray(data["solution"])
    names = list(dict.fromkeys(sol.tolist())) if solutions is None else list(solutions)
    offsets = [(5, 4), (-5, -4), (5, -4), (-5, 4)]
    re, im, beta = (np.asarray(data[k], float) for k in ("re", "im", "beta_deg"))
    shown = np.isin(sol, names)
    span = max(np.ptp(re[shown]) if shown.any() else 0.0, np.ptp(im[shown]) if shown.any() else 0.0, 1e-12)
    labels = []                                # [x, y, betas, dx, dy, colour], one per place
    for i, name in enumerate(names):
        m = sol == name
        style = _STYLE.get(name, dict(marker="o", mfc="none"))
        line, = ax.plot(re[m], im[m], ls="none", ms=5, label=name, **style)
        if label:
            dx, dy = offsets[i % len(offsets)]
            for b, x, y in zip(beta[m], re[m], im[m]):
                # points that coincide (AC = NC below resonance; +-beta of a symmetric
                # row) share one label
                for lab in labels:
                    if np.hypot(x - lab[0], y - lab[1]) < 0.005 * span:
                        if b not in lab[2]:
                            lab[2].append(b)
                        break
                else:
                    labels.append([x, y, [b], dx, dy, line.get_color()])
    for x, y, betas, dx, dy, colour in labels:
        _label(ax, x, y, _beta_text(betas), dx, dy, colour)
    _neutral_line(ax)
    ax.set_xlabel(ROOT_XLABEL)
    ax.set_ylabel(ROOT_YLABEL)
    return _finish(ax, title, legend_size=8)


def dc_root_locus(data, ax=None, row_names=None, label=True, title=None, coincide=None):
    """All DC roots, coloured by the dominant row of their mode shape (Figs. 4, 8).

    Parameters
    ----------
    data : dict
        Columns ``beta_deg, root, re, im, row``.
    ax : matplotlib.axes.Axes, optional
    row_names : sequence of str, optional
        Legend names of rows 0, 1, 2, ... (default "row 0", ...).
    label : bool, optional
        Write beta beside each point; "beta (2)" where two roots of one beta lie
        within ``coincide`` of each other (one label for the pair).
    title : str, optional
    coincide : float, optional
        Distance below which two roots count as indistinguishable (default 1.5 % of
        the plotted extent).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    rows = np.asarray(data["row"], int)
    re, im, beta = (np.asarray(data[k], float) for k in ("re", "im", "beta_deg"))
    for r in sorted(set(rows.tolist())):
        m = rows == r
        name = row_names[r] if row_names is not None and 0 <= r < len(row_names) else f"row {r}"
        ax.plot(re[m], im[m], ls="none", marker="o", mfc="none", ms=5,
                color=_ROW_COLOURS[r % len(_ROW_COLOURS)], label=f"dominated by {name}")
    if label and re.size:
        if coincide is None:
            span = max(np.ptp(re), np.ptp(im), 1e-12)
            coincide = 0.015 * span
        done = np.zeros(re.size, bool)
        for i in range(re.size):
            if done[i]:
                continue
            same = (beta == beta[i]) & ~done & (np.hypot(re - re[i], im - im[i]) < coincide)
            done |= same
            text = f"{beta[i]:g}" + (f" ({int(same.sum())})" if same.sum() > 1 else "")
            _label(ax, re[i], im[i], text, 5, 3, _ROW_COLOURS[rows[i] % len(_ROW_COLOURS)])
    _neutral_line(ax)
    ax.set_xlabel(ROOT_XLABEL)
    ax.set_ylabel(ROOT_YLABEL)
    return _finish(ax, title, legend_size=8)


def least_stable_vs_gap(data, ax=None, title=None):
    """Re of the least stable root against delta/c; NC dashed as reference (Fig. 6).

    Parameters
    ----------
    data : dict
        Columns ``delta_over_c, solution, re, im, beta_deg``.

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
    ax.set_xlabel(r"$\delta/c$")
    ax.set_ylabel(r"Re$(i\omega/\omega_u)$ of least stable root")
    return _finish(ax, title, legend_size=8)


def response_ratio(data, ax=None, title=None):
    """Stator response over isolated-stator response against omega/omega_u (Fig. 9).

    Parameters
    ----------
    data : dict
        Columns ``frequency_ratio, solution, response_ratio``.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    sol = np.asarray(data["solution"])
    for name in dict.fromkeys(sol.tolist()):
        m = sol == name
        style = {"AC": dict(ls="-", color="tab:blue"), "DC": dict(ls="--", color="tab:red")}.get(name, {})
        ax.plot(data["frequency_ratio"][m], data["response_ratio"][m], label=name, **style)
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.set_xlabel(r"$\omega_2/\omega_{u2}$")
    ax.set_ylabel(r"$|\alpha_2| / |\alpha_{2,\mathrm{isolated}}|$")
    return _finish(ax, title, legend_size=8)


def peak_ratio_vs_gap(data, ax=None, title=None):
    """Peak stator response ratio against the upstream gap, per rotor solidity (Fig. 10).

    Parameters
    ----------
    data : dict
        Columns ``rotor_solidity, gap_over_c, solution, peak_response_ratio``.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = _axes(ax)
    sol = np.asarray(data["solution"])
    sols = np.asarray(data["rotor_solidity"], float)
    colours = dict(zip(sorted(set(sols.tolist())), ("tab:green", "tab:blue", "tab:red", "tab:purple")))
    for s in sorted(set(sols.tolist())):
        for name in dict.fromkeys(sol.tolist()):
            m = (sols == s) & (sol == name)
            order = np.argsort(data["gap_over_c"][m])
            ax.plot(data["gap_over_c"][m][order], data["peak_response_ratio"][m][order],
                    ls="-" if name == "AC" else "--", color=colours.get(s),
                    label=f"(c/s) rotor = {s:g}, {name}")
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.set_xlabel("upstream axial gap / c")
    ax.set_ylabel("peak response / peak isolated response")
    return _finish(ax, title, legend_size=7)


def noise_amplitude(data, ax=None, title=None):
    """Downstream acoustic amplitude of the rotor-stator pair (Fig. 2).

    The data hold a Mach sweep at one gap and a gap sweep at one Mach number
    (:func:`rowcouple.noise.fig2_data`). With ``ax=None`` both are drawn on two new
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
    for a, (xlabel, x, sel, what) in zip(axs, panels):
        for name in dict.fromkeys(sol.tolist()):
            m = sel & (sol == name)
            order = np.argsort(x[m])
            a.plot(x[m][order], amp[m][order], label=f"{name} ({what})",
                   ls="-" if name != "isolated" else "--")
        a.set_xlabel(xlabel)
        a.set_ylabel("downstream acoustic amplitude")
        a.legend(loc="best", fontsize=8)
        if title:
            a.set_title(title, fontsize=10)
    return axs if len(axs) > 1 else axs[0]
