r"""Interactive explorers of the paper's two configurations (root locus, forced response).

Each explorer is a plain plotting function, usable on its own and tested with the
paper's values, and an ``ipywidgets`` front end that calls the same function from
its sliders (ipywidgets is imported inside the explorers only, so ``import
rowcouple`` does not need it):

* :func:`plot_root_locus` / :func:`root_locus_explorer` -- the flutter roots
  :math:`i\omega/\omega_u` (Eq. (13)) of the middle row of configuration I (the
  rotor) or II (the stator), NC (Eq. (24)), AC (Eq. (23)) or DC (Eq. (9)), with
  the isolated (NC) locus drawn in grey for reference; :func:`root_locus_data`
  returns the numbers behind the picture.
* :func:`plot_forced_response` / :func:`forced_response_explorer` -- the
  configuration-II stator's forced response over its isolated response against
  :math:`\omega_2/\omega_{u2}` (Fig. 9 style, :mod:`rowcouple.response.forced`);
  :func:`forced_response_data` returns the numbers.

The numbers behind the pictures, and how the sliders change the rows, are
:mod:`rowcouple.pictures.explorer_data` (their names are also answered here).

Errors
------
A parameter combination the model cannot solve -- rows that overlap, a Mach
number out of range, an IBPA on an acoustic resonance (the linear theory is
singular there), a DC iteration that does not converge -- never raises from the
plotting functions: the whole plot is replaced by a short message, or the one
IBPA is skipped and listed under the plot. The explorers add a last guard around
the plotting function, so a widget never shows a traceback. Names that are not
one of the choices (``coupling="XC"``) still raise ``ValueError``: they cannot
come from the widgets.
"""

from __future__ import annotations

import math
import textwrap

import numpy as np

from . import plotting
from .explorer_data import (CONFIGURATIONS, COUPLINGS, FORCED_COUPLINGS, FORCED_RATIOS, PAPER_VALUES,
                            ROOT_LOCUS_REDUCED_FREQUENCY, STUDIED_ROW, ForcedData, LocusData, _MODEL_ERRORS,
                            _beta_grid, _choice, _short, explorer_system, forced_response_data,
                            root_locus_data)
from rowcouple.coupling.reference_points import reference_points_keyword
from rowcouple.base.threads import single_threaded_blas

__all__ = [
    "CONFIGURATIONS",
    "COUPLINGS",
    "FORCED_COUPLINGS",
    "PAPER_VALUES",
    "ROOT_LOCUS_REDUCED_FREQUENCY",
    "MESSAGE_GID",
    "LocusData",
    "ForcedData",
    "explorer_system",
    "root_locus_data",
    "plot_root_locus",
    "root_locus_explorer",
    "forced_response_data",
    "plot_forced_response",
    "forced_response_explorer",
]

#: ``gid`` of the text artist that replaces a plot the model could not compute.
MESSAGE_GID = "rowcouple-message"
_GAP_NAME = {"I": r"$\delta$", "II": "upstream gap"}


# ------------------------------------------------------------------ root locus
def _axes(ax):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(6.4, 5.2))
    return ax


def _message(ax, text, title=None):
    """Replace the plot by a short message (never a traceback)."""
    ax.text(0.5, 0.5, textwrap.fill(text, 58), transform=ax.transAxes, ha="center", va="center",
            fontsize=9, color="tab:red", gid=MESSAGE_GID,
            bbox=dict(boxstyle="round", fc="white", ec="tab:red"))
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=9)
    return ax


def _case_title(configuration, coupling, gap, rotor_solidity, mach):
    return (f"Configuration {configuration}, {coupling}: {_GAP_NAME[configuration]} = {gap:.2f} c, "
            f"rotor c/s = {rotor_solidity:.2f}, M = {mach:.2f}")


def plot_root_locus(configuration="I", gap=0.1, rotor_solidity=1.4, mach=0.8, coupling="AC",
                    beta_step=15.0, ax=None, reference_points=None, variant=None):
    r"""Root locus of the middle row, :math:`i\omega/\omega_u` (Eq. (13)), over :math:`\beta`.

    Draws the roots of the chosen solution with :math:`\beta` beside each point
    (:func:`rowcouple.pictures.plotting.root_locus`, or
    :func:`~rowcouple.pictures.plotting.dc_root_locus` for DC, coloured by the row that
    dominates each mode shape), the neutral line Re = 0 (flutter to its right) and
    the isolated (NC) locus in grey for reference. The title gives the case, the
    cut-on window and the least stable root; skipped IBPAs are listed under the
    plot. With the defaults this is Fig. 3 (AC and NC of configuration I).

    Parameters
    ----------
    configuration : {"I", "II"}
        Studied row: the rotor of configuration I or the stator of configuration II.
    gap : float
        :math:`\delta` of Fig. 6 (I) or the upstream gap of Fig. 10 (II), [chord], 0..1.
    rotor_solidity : float
        Rotor :math:`c/s`, [-] (paper: 1.4 in I, 1.5 in II).
    mach : float
        Rotor relative Mach number, [-] (paper: 0.8); the stators get
        :math:`M\cos 60^\circ` (:func:`explorer_system`).
    coupling : {"NC", "AC", "DC"}
    beta_step : float
        IBPA step, [deg] (15 as in Fig. 3).
    ax : matplotlib.axes.Axes, optional
        Drawn on a new figure if None.
    reference_points : str or rowcouple.coupling.reference_points.ReferencePoints
        Coupling bookkeeping passed to :func:`rowcouple.coupling.system.couple`
        (``"faithful"`` default; ``"paper"`` the labelled reconstruction); a
        choice other than the faithful one is named in the title.
    variant : str or ReferencePoints
        The old name of ``reference_points`` (deprecated).

    Returns
    -------
    matplotlib.axes.Axes
        Its figure is ``ax.figure``. If the case cannot be computed (overlapping
        rows, a value out of range) the axes hold only a message, a text artist
        with ``gid`` :data:`MESSAGE_GID`.

    Raises
    ------
    ValueError
        Only for a ``configuration``, ``coupling`` or ``reference_points`` that is not one of the
        choices, or a bad ``beta_step``.
    """
    _choice("configuration", configuration, CONFIGURATIONS)
    _choice("coupling", coupling, COUPLINGS)
    _beta_grid(beta_step)
    chosen = reference_points_keyword(reference_points, variant, "plot_root_locus")
    ax = _axes(ax)
    try:
        title = _case_title(configuration, coupling, float(gap), float(rotor_solidity), float(mach))
    except (TypeError, ValueError):
        title = f"Configuration {configuration}, {coupling}"
    if not chosen.is_faithful:
        title += f" [reference points {chosen.name or chosen.label}]"
    try:
        data = root_locus_data(configuration, gap, rotor_solidity, mach, coupling, beta_step,
                               reference_points=chosen)
    except _MODEL_ERRORS as exc:
        return _message(ax, f"Cannot compute this case: {_short(exc)}.", title)
    if not len(data.nc["re"]):
        return _message(ax, "No IBPA could be solved: " + "; ".join(f"{b:g}: {why}" for b, why in data.skipped),
                        title)

    if coupling == "NC":
        plotting.root_locus(data.nc, ax, solutions=["NC"])
    elif coupling == "AC":
        both = {k: np.concatenate([data.nc[k], data.ac[k]]) for k in data.nc}
        plotting.root_locus(both, ax, solutions=["NC", "AC"])
    else:
        ax.plot(data.nc["re"], data.nc["im"], ls="none", marker="o", ms=4, mfc="none", color="0.6",
                label="NC (isolated)")
        if len(data.dc["re"]):
            plotting.dc_root_locus(data.dc, ax, row_names=[r.name or f"row {k}"
                                                            for k, r in enumerate(data.system)])
        else:
            plotting._neutral_line(ax)
            ax.legend(loc="best", fontsize=8)
        ax.set_xlabel(plotting.ROOT_XLABEL)
        ax.set_ylabel(plotting.ROOT_YLABEL)
    root, beta = data.least_stable()
    w1, w2 = data.window_deg
    verdict = "flutter" if root.real > 0 else "stable"
    extra = ""
    if coupling == "DC" and len(data.dc["re"]):
        extra = f"; all DC roots: max Re = {np.max(data.dc['re']):+.4f}"
    ax.set_title(f"{title}\nr = 0 cut on for {w1:.1f} < $\\beta$ < {w2:.1f} deg; least stable "
                 f"{data.system[data.row].name} root: Re = {root.real:+.4f} at $\\beta$ = {beta:g} "
                 f"({verdict}){extra}", fontsize=8.5)
    if data.skipped:
        text = "skipped: " + "; ".join(f"$\\beta$ = {b:g} ({why})" for b, why in data.skipped)
        ax.text(0.01, 0.01, textwrap.fill(text, 100), transform=ax.transAxes, fontsize=6.5, color="tab:red",
                ha="left", va="bottom")
    return ax


def _slider_grid(lo, hi, step):
    """The values lo, lo + step, ..., hi, rounded to the step's digits."""
    n = int(round((hi - lo) / step))
    digits = max(0, -int(math.floor(math.log10(step))) + 1)
    return [round(lo + k * step, digits) for k in range(n + 1)]


def _slider_widget(widgets, description, lo, hi, step, value):
    """A slider over lo..hi in steps of ``step`` that redraws on release.

    A ``SelectionSlider`` over the rounded values rather than a ``FloatSlider``: the
    function receives exactly 0.1, 1.4, ... (so the coefficient caches hit), and the
    arrow keys move it. (With ipywidgets 8.1 in JupyterLab 4, the arrow keys do not
    move a ``FloatSlider`` from values such as 0.1, 0.3, 0.8 or 1.4 with steps 0.05
    or 0.01; a selection slider steps through integer indices.)
    """
    values = _slider_grid(lo, hi, step)
    digits = max(0, -int(math.floor(math.log10(step))))
    return widgets.SelectionSlider(options=[(f"{v:.{digits}f}", v) for v in values], value=value,
                                   description=description, continuous_update=False,
                                   style={"description_width": "initial"})


def _guarded(plot, **fixed):
    """A widget callback: ``plot(**kw)``, with a message figure on any error."""

    def callback(**kw):
        import matplotlib.pyplot as plt

        before = set(plt.get_fignums())
        try:
            with single_threaded_blas():
                plot(**kw, **fixed)
        except Exception as exc:  # noqa: BLE001 - a widget must never show a traceback
            for num in set(plt.get_fignums()) - before:
                plt.close(num)
            _, ax = plt.subplots(figsize=(6.4, 5.2))
            _message(ax, f"Could not draw this case: {type(exc).__name__}: {_short(exc)}")

    return callback


def root_locus_explorer():
    r"""Sliders over :func:`plot_root_locus` (an ``ipywidgets.interactive``).

    Controls: configuration I/II, gap 0..1 (step 0.05), rotor solidity 1.2..1.6
    (0.05), rotor Mach number 0.6..0.85 (0.05), coupling NC/AC/DC; the IBPA step is
    15 deg. The sliders are ``SelectionSlider`` widgets over those values (see
    :func:`_slider_widget`) and redraw on release or on an arrow key. Choosing a
    configuration resets the gap and the solidity to that configuration's paper
    values (:data:`PAPER_VALUES`), with one redraw.

    Returns
    -------
    ipywidgets.interactive
        Display it (last expression of a cell); its ``result`` is None.
    """
    import ipywidgets as widgets

    style = {"description_width": "initial"}
    configuration = widgets.Dropdown(options=[("I: stator, rotor, stator", "I"),
                                              ("II: rotor, stator, rotor", "II")],
                                     value="I", description="configuration", style=style)
    gap = _slider_widget(widgets, "gap / c", 0.0, 1.0, 0.05, PAPER_VALUES["I"]["gap"])
    solidity = _slider_widget(widgets, "rotor c/s", 1.2, 1.6, 0.05, PAPER_VALUES["I"]["rotor_solidity"])
    mach = _slider_widget(widgets, "rotor Mach", 0.6, 0.85, 0.05, PAPER_VALUES["I"]["mach"])
    coupling = widgets.Dropdown(options=list(COUPLINGS), value="AC", description="coupling", style=style)

    holding = {"on": False}
    draw = _guarded(plot_root_locus, beta_step=15.0)

    def callback(configuration, gap, rotor_solidity, mach, coupling):
        if not holding["on"]:
            draw(configuration=configuration, gap=gap, rotor_solidity=rotor_solidity, mach=mach,
                 coupling=coupling)

    def reset(change):
        # registered before interactive's own observer, so it runs first; the slider
        # moves below call the callback while `holding`, which draws nothing, and the
        # configuration change itself then draws once with every value in place
        holding["on"] = True
        try:
            gap.value = PAPER_VALUES[change["new"]]["gap"]
            solidity.value = PAPER_VALUES[change["new"]]["rotor_solidity"]
        finally:
            holding["on"] = False

    configuration.observe(reset, names="value")
    return widgets.interactive(callback, configuration=configuration, gap=gap, rotor_solidity=solidity,
                               mach=mach, coupling=coupling)


# -------------------------------------------------------------- forced response
def plot_forced_response(upstream_gap=0.5, rotor_solidity=1.5, coupling="AC", ax=None, reference_points=None,
                         variant=None):
    r"""Configuration-II stator response over its isolated response, Fig. 9 style.

    Draws :math:`|\alpha_2|/|\alpha_{2,\mathrm{isolated}}|` against
    :math:`\omega_2/\omega_{u2}` (:func:`rowcouple.pictures.plotting.response_ratio`) for
    the chosen solution(s), with the isolated level 1; the title gives the
    excitation (stator reduced frequency and IBPA of the coupling wave) and the
    peak ratio (Fig. 10's quantity). The defaults are the paper's Fig. 9 case.

    Parameters
    ----------
    upstream_gap : float
        [chord], 0..1.
    rotor_solidity : float
        [-] (paper: 1.5; Fig. 10 also 1.45 and 1.55).
    coupling : {"AC", "DC", "AC+DC"}
    ax : matplotlib.axes.Axes, optional
    reference_points : str or rowcouple.coupling.reference_points.ReferencePoints
        As in :func:`forced_response_data`.
    variant : str or ReferencePoints
        The old name of ``reference_points`` (deprecated).

    Returns
    -------
    matplotlib.axes.Axes
        With a message (``gid`` :data:`MESSAGE_GID`) instead of curves if the case
        cannot be computed.
    """
    _choice("coupling", coupling, FORCED_COUPLINGS)
    refs = reference_points_keyword(reference_points, variant, "plot_forced_response")
    ax = _axes(ax)
    try:
        title = (f"Configuration II stator, {coupling}: upstream gap = {float(upstream_gap):.2f} c, "
                 f"rotor c/s = {float(rotor_solidity):.2f}")
    except (TypeError, ValueError):
        title = f"Configuration II stator, {coupling}"
    try:
        data = forced_response_data(upstream_gap, rotor_solidity, coupling, reference_points=refs)
    except _MODEL_ERRORS as exc:
        return _message(ax, f"Cannot compute this case: {_short(exc)}.", title)
    plotting.response_ratio(data.table, ax)
    exc = data.excitation
    peaks = ", ".join(f"{k} {v:.3f}" for k, v in data.peak.items())
    ax.set_title(f"{title}\nwake harmonic at stator reduced frequency {exc.reduced_frequency:.2f}, coupling "
                 f"wave IBPA {exc.stator_ibpa_deg:.1f} deg; peak ratio {peaks}", fontsize=8.5)
    return ax


def forced_response_explorer():
    r"""Sliders over :func:`plot_forced_response` (an ``ipywidgets.interactive``).

    Controls: upstream gap 0..1 (step 0.05), rotor solidity 1.40..1.60 (0.01, so
    Fig. 10's 1.45, 1.5 and 1.55 are on it), coupling AC / DC / AC+DC.

    Returns
    -------
    ipywidgets.interactive
    """
    import ipywidgets as widgets

    style = {"description_width": "initial"}
    gap = _slider_widget(widgets, "upstream gap / c", 0.0, 1.0, 0.05, 0.5)
    solidity = _slider_widget(widgets, "rotor c/s", 1.4, 1.6, 0.01, 1.5)
    coupling = widgets.Dropdown(options=list(FORCED_COUPLINGS), value="AC", description="coupling", style=style)
    return widgets.interactive(_guarded(plot_forced_response), upstream_gap=gap, rotor_solidity=solidity,
                               coupling=coupling)
