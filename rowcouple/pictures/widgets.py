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

How the sliders change the rows (:func:`explorer_system`)
---------------------------------------------------------
The model needs one uniform absolute stream (:mod:`rowcouple.flow.rows`): the same
axial Mach number :math:`M_x` in every row and no absolute swirl, and every row a
flat plate at zero incidence in its own frame (the relative flow runs along the
chord). Keep the rotors' stagger :math:`\xi = 60^\circ` and the stators'
:math:`0^\circ` and let ``mach`` be the rotor's relative Mach number :math:`M`:

* rotor: axial Mach :math:`M\cos\xi`, relative tangential Mach :math:`+M\sin\xi`;
  zero absolute swirl, :math:`M\sin\xi + U/a = 0`, fixes the blade Mach number
  :math:`U/a = -M\sin\xi` (-0.693 for M = 0.8, Table 1);
* stator (:math:`U = 0`, :math:`\xi = 0`): its relative flow is the absolute flow,
  purely axial, so its Mach number is the axial one, :math:`M_s = M\cos\xi`
  (0.4 for M = 0.8; rounded to 12 digits so that M = 0.8 gives Table 1's 0.4
  exactly and reuses the coefficients cached for :mod:`rowcouple.paper.data`).

So ``mach`` changes every row: the axial Mach number :math:`M/2`, the rotor speed
and both Mach numbers; the studied row keeps :math:`\mathrm{Re}(\bar\omega_j) = 1`
(the paper's choice), so its dimensional frequency :math:`\omega_j = M_j a/c`
changes with it. ``rotor_solidity`` :math:`\sigma_r = c/s_r` changes the rotor
spacing and therefore, for a given rotor IBPA :math:`\beta`, the tangential
wavenumber :math:`m = \beta/s_r` (Eq. (15)) that every row sees: the stators'
phase :math:`m s_s = \beta\sigma_s/\sigma_r` and, through Eq. (10), their frame
frequency shift :math:`d_l = m(U_l - U_j)/\omega_j`. In configuration II the
solidity is that of both rotors. Both change the cut-on window of the studied row
(Eq. (14); see :func:`rowcouple.flow.modes.resonant_ibpa_rad`).

``gap`` is the paper's geometry parameter: in configuration I the Fig. 6
:math:`\delta` (rotor leading edge minus stator-1 trailing edge, stators fixed,
downstream gap :math:`1 - \delta`, since the rotor is :math:`c\cos 60^\circ = 0.5`
long axially whatever the sliders say); in configuration II the upstream gap of
Fig. 10 (stator leading edge minus rotor-1 trailing edge, rotors fixed, downstream
gap :math:`1 - \text{gap}`). Both lie in [0, 1]; outside it the rows overlap.

Cost of an update
-----------------
The isolated cascade solves are cached inside
:func:`rowcouple.coupling.system.isolated_row_coefficients` and do not depend on the
rows' axial positions, so a ``gap`` change solves only the small wave system and
the DC eigenproblem. A ``mach`` or ``rotor_solidity`` change needs new cascade
solves; to keep it fast the root locus uses 15-degree steps in :math:`\beta`.
The roots come from :mod:`rowcouple.response.stability` (one coupled system per IBPA, shared
by NC, AC and DC); below resonance the paper's model drops the decaying waves, so
AC equals NC exactly there. Figs. 4 and 8 show the DC roots at the cut-on IBPAs
only, and so does :func:`plot_root_locus`.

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

Examples
--------
>>> data = root_locus_data("I", coupling="AC")
>>> len(data.nc["re"]), len(data.ac["re"]), bool((data.nc["re"] < 0).all())
(25, 25, True)
"""

from __future__ import annotations

import dataclasses
import math
import textwrap
from dataclasses import dataclass

import numpy as np

from rowcouple.response import forced as _forced
from . import plotting
from rowcouple.flow.configurations import I_ROTOR, II_ROTOR_1, II_ROTOR_3, II_STATOR, configuration_I, configuration_II
from rowcouple.base.errors import ResonanceError
from rowcouple.flow.kinematics import cut_on_window_deg
from rowcouple.flow.rows import RowSystem
from rowcouple.response.stability import DC_COLUMNS, ROOT_COLUMNS, ac_roots, coupled_sweep, dc_roots, nc_roots
from rowcouple.coupling.sweep import CoupledSweep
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

CONFIGURATIONS = ("I", "II")
COUPLINGS = ("NC", "AC", "DC")
FORCED_COUPLINGS = ("AC", "DC", "AC+DC")
#: Real reduced frequency of the studied row, as in Figs. 3-8, [-].
ROOT_LOCUS_REDUCED_FREQUENCY = 1.0
#: Index of the studied (middle) row per configuration: the rotor (I), the stator (II).
STUDIED_ROW = {"I": I_ROTOR, "II": II_STATOR}
#: The paper's values of the sliders, per configuration (Tables 1 and 2).
PAPER_VALUES = {
    "I": {"gap": 0.1, "rotor_solidity": 1.4, "mach": 0.8},
    "II": {"gap": 0.5, "rotor_solidity": 1.5, "mach": 0.8},
}
#: ``gid`` of the text artist that replaces a plot the model could not compute.
MESSAGE_GID = "rowcouple-message"
#: Natural-frequency ratios of the forced-response sweep (Fig. 9), [-].
FORCED_RATIOS = np.linspace(0.95, 1.05, 401)

_GAP_NAME = {"I": r"$\delta$", "II": "upstream gap"}
#: What a bad parameter combination raises inside the package.
_MODEL_ERRORS = (ValueError, ArithmeticError, RuntimeError, np.linalg.LinAlgError)


# ------------------------------------------------------------------------ inputs
def _choice(name, value, options):
    if value not in options:
        raise ValueError(f"{name} must be one of {options}, got {value!r}")
    return value


def _slider(value, digits=10):
    """Round a slider value (1.2 + 4 * 0.05 = 1.4000000000000001) so caches hit."""
    return round(float(value), digits)


def explorer_system(configuration="I", gap=0.1, rotor_solidity=1.4, mach=0.8) -> RowSystem:
    r"""The row system drawn by the explorers: Table 1 or 2 with three rows changed.

    Parameters
    ----------
    configuration : {"I", "II"}
        Configuration I (stator, rotor, stator) or II (rotor, stator, rotor).
    gap : float
        Configuration I: :math:`\delta`, rotor leading edge minus stator-1 trailing
        edge (Fig. 6); configuration II: stator leading edge minus rotor-1 trailing
        edge (Fig. 10), [chord]. Valid 0..1; outside that the rows overlap.
    rotor_solidity : float
        :math:`c/s` of the rotor (I) or of both rotors (II), [-], > 0.
    mach : float
        Relative Mach number :math:`M` of the rotor(s), [-], 0 < M < 1. The rotor
        blade Mach number becomes :math:`-M\sin 60^\circ` and the stators' Mach
        number :math:`M\cos 60^\circ` (module docstring).

    Returns
    -------
    RowSystem
        Equal to :func:`~rowcouple.flow.configurations.configuration_I` ``(gap)`` or
        :func:`~rowcouple.flow.configurations.configuration_II` ``(gap, rotor_solidity)``
        at the paper's Mach number 0.8.

    Raises
    ------
    ValueError
        If the rows overlap or a value is out of range (the message says which).

    Examples
    --------
    >>> explorer_system("I") == configuration_I(0.1)
    True
    >>> s = explorer_system("I", mach=0.7)
    >>> round(s[0].mach, 3), round(s[1].blade_mach, 4), s.flow_nonuniformity < 1e-12
    (0.35, -0.6062, True)
    """
    configuration = _choice("configuration", configuration, CONFIGURATIONS)
    gap, sigma, mach = _slider(gap), _slider(rotor_solidity), _slider(mach)
    base = configuration_I() if configuration == "I" else configuration_II()
    rotors = (I_ROTOR,) if configuration == "I" else (II_ROTOR_1, II_ROTOR_3)
    xi = base[rotors[0]].stagger
    rows = []
    for k, row in enumerate(base):
        if k in rotors:
            rows.append(dataclasses.replace(row, solidity=sigma, mach=mach,
                                            blade_mach=-mach * math.sin(xi)))
        else:
            rows.append(dataclasses.replace(row, mach=round(mach * math.cos(xi), 12)))
    # the middle row moves; the outer rows stay where the paper puts them
    j = STUDIED_ROW[configuration]
    rows[j] = dataclasses.replace(rows[j], le_x=rows[j - 1].te_x + gap)
    return RowSystem(tuple(rows))


def _beta_grid(beta_step):
    step = float(beta_step)
    if not (math.isfinite(step) and 0.0 < step <= 360.0):
        raise ValueError(f"beta_step must be a step in degrees, 0 < beta_step <= 360, got {beta_step!r}")
    n = int(math.floor(360.0 / step + 1e-9))
    return -180.0 + step * np.arange(n + 1)


# ------------------------------------------------------------------ root locus
@dataclass(frozen=True)
class LocusData:
    r"""The roots behind :func:`plot_root_locus`.

    Tables are dicts of equal-length arrays in the columns of :mod:`rowcouple.paper.data`
    (``re``, ``im``: parts of :math:`i\omega_j/\omega_{uj}`, Eq. (13), of the
    middle row j; ``re > 0`` is flutter).

    Attributes
    ----------
    configuration, coupling : str
    system : RowSystem
    row : int
        Index j of the studied row (:data:`STUDIED_ROW`).
    reduced_frequency : float
        :math:`\mathrm{Re}(\bar\omega_j)`, [-].
    window_deg : tuple of float
        Cut-on window of the r = 0 mode of row j, Eq. (14), [deg].
    beta_deg : ndarray
        IBPAs of row j that were solved, [deg].
    cut_on : ndarray of bool
        Per entry of ``beta_deg``.
    nc : dict
        NC roots (Eq. (24)) at every solved beta: ``beta_deg, solution, re, im``.
    ac : dict or None
        AC roots (Eq. (23)) at every solved beta (equal to NC below resonance).
    dc : dict or None
        All DC roots (Eq. (9)) at the solved cut-on betas: ``beta_deg, root, re, im,
        row`` (``row`` dominates the mode shape).
    skipped : tuple of (float, str)
        IBPAs left out, with the reason (acoustic resonance, DC not solved).
    """

    configuration: str
    coupling: str
    system: RowSystem
    row: int
    reduced_frequency: float
    window_deg: tuple
    beta_deg: np.ndarray
    cut_on: np.ndarray
    nc: dict
    ac: dict | None
    dc: dict | None
    skipped: tuple

    def table(self):
        """The table of the chosen coupling (NC, AC or DC)."""
        return {"NC": self.nc, "AC": self.ac, "DC": self.dc}[self.coupling]

    def least_stable(self):
        """``(root, beta_deg)`` of the chosen coupling's root with the largest real part.

        For DC, only the roots dominated by the studied row count (as in Fig. 6's
        "DC (rotor roots)"); ``(nan, nan)`` if there are none.
        """
        t = self.table()
        mask = np.ones(len(t["re"]), bool)
        if self.coupling == "DC":
            mask = np.asarray(t["row"]) == self.row
        if not mask.any():
            return complex(np.nan, np.nan), float("nan")
        k = np.flatnonzero(mask)[int(np.argmax(np.asarray(t["re"])[mask]))]
        return complex(t["re"][k], t["im"][k]), float(t["beta_deg"][k])


def _empty_table(columns):
    """A table with no roots, in the columns of the stability results."""
    return {c: np.array([], dtype=object if c == "solution" else int if c in ("root", "row") else float)
            for c in columns}


def _short(exc):
    """A short form of an exception message (one clause; resonances from the error's attributes)."""
    if isinstance(exc, ResonanceError):
        return f"acoustic resonance of mode r = {exc.r}, where the linear theory is singular"
    text = str(exc).strip() or type(exc).__name__
    return text.split("; ")[0]


def root_locus_data(configuration="I", gap=0.1, rotor_solidity=1.4, mach=0.8, coupling="AC",
                    beta_step=15.0, **couple_options) -> LocusData:
    r"""NC, AC or DC roots of the middle row over :math:`\beta` (what :func:`plot_root_locus` draws).

    The studied row j (index 1) has :math:`\mathrm{Re}(\bar\omega_j) = 1`; its IBPA
    runs from -180 deg in steps of ``beta_step``. The rows are coupled with
    :func:`rowcouple.response.stability.coupled_sweep`, all IBPAs at once (if an IBPA
    cannot be solved, one at a time: that IBPA is skipped, not fatal) and the roots come from
    :func:`~rowcouple.response.stability.nc_roots` (Eq. (24)), :func:`~rowcouple.response.stability.ac_roots`
    (Eq. (23); equal to NC below resonance, decaying waves neglected) and, at the
    cut-on IBPAs only, :func:`~rowcouple.response.stability.dc_roots` (below resonance the DC
    roots, not drawn by the paper, are the rows' own isolated roots).

    Parameters
    ----------
    configuration, gap, rotor_solidity, mach
        As in :func:`explorer_system`.
    coupling : {"NC", "AC", "DC"}
    beta_step : float
        Step of :math:`\beta_j`, [deg].
    **couple_options
        Passed to :func:`rowcouple.coupling.system.couple` (``include_decaying``, ``n_points``, ...).

    Returns
    -------
    LocusData

    Raises
    ------
    ValueError
        For a bad choice or step, or a system that cannot be built (overlapping
        rows, Mach number out of range). An IBPA on an acoustic resonance is
        skipped and recorded in ``skipped`` instead.
    """
    coupling = _choice("coupling", coupling, COUPLINGS)
    system = explorer_system(configuration, gap, rotor_solidity, mach)
    betas = _beta_grid(beta_step)
    j, lam = STUDIED_ROW[configuration], ROOT_LOCUS_REDUCED_FREQUENCY
    window = cut_on_window_deg(system[j], lam)

    skipped = []
    try:
        # every IBPA in one batched solve; only if one cannot be solved, one at a time
        cs = coupled_sweep(system, j, lam, betas, **couple_options)
        cs_b = np.array(betas, float)
    except _MODEL_ERRORS:
        cs, cs_b = [], []
        for b in betas:
            try:
                cs.extend(coupled_sweep(system, j, lam, [b], **couple_options))
            except _MODEL_ERRORS as exc:
                skipped.append((float(b), _short(exc)))
                continue
            cs_b.append(float(b))
        cs_b = np.array(cs_b, float)
        cs = CoupledSweep.from_couplings(system, j, lam, cs_b, cs)
    cut = np.array(cs.excitation_cut_on[:, j], bool)
    if len(cs):
        nc = nc_roots(system, j, lam, cs_b, couplings=cs).table()
        ac = ac_roots(system, j, lam, cs_b, couplings=cs).table() if coupling != "NC" else None
    else:
        nc = _empty_table(ROOT_COLUMNS)
        ac = _empty_table(ROOT_COLUMNS) if coupling != "NC" else None
    dc = None
    if coupling == "DC":
        on = np.flatnonzero(cut)
        dc = _empty_table(DC_COLUMNS)
        if on.size:
            res = dc_roots(system, j, lam, cs_b[on], couplings=cs.take(on))
            skipped += [(float(b), res.reason[k]) for k, b in enumerate(cs_b[on]) if not res.solved[k]]
            dc = res.table()
    return LocusData(configuration, coupling, system, j, lam, window, cs_b, cut, nc, ac, dc,
                     tuple(sorted(skipped)))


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
@dataclass(frozen=True)
class ForcedData:
    r"""The numbers behind :func:`plot_forced_response`.

    Attributes
    ----------
    system : RowSystem
        Configuration II with the chosen gap and rotor solidity.
    table : dict
        ``frequency_ratio, solution, response_ratio`` (Fig. 9 columns) for the
        chosen solutions.
    peak : dict
        Peak stator response over the peak isolated response, ``{"AC": .., "DC": ..}``
        (:func:`rowcouple.response.forced.peak_ratio`; Fig. 10's quantity).
    excitation : rowcouple.response.forced.WakeExcitation
    """

    system: RowSystem
    table: dict
    peak: dict
    excitation: object


def forced_response_data(upstream_gap=0.5, rotor_solidity=1.5, coupling="AC", frequency_ratio=None,
                         reference_points=None, variant=None):
    r"""Configuration-II stator response ratio over :math:`\omega_2/\omega_{u2}` (Fig. 9).

    Parameters
    ----------
    upstream_gap : float
        Rotor-1 trailing edge to stator leading edge, [chord], 0..1 (rotors fixed).
    rotor_solidity : float
        Solidity of both rotors, [-] (sets the wake harmonic and the coupling wave).
    coupling : {"AC", "DC", "AC+DC"}
    frequency_ratio : array_like, optional
        :math:`\omega_2/\omega_{u2}` (default 0.95..1.05, 401 values, as Fig. 9).
    reference_points : str or rowcouple.coupling.reference_points.ReferencePoints
        Coupling bookkeeping passed to :func:`rowcouple.coupling.system.couple`.
    variant : str or ReferencePoints
        The old name of ``reference_points`` (deprecated).

    Returns
    -------
    ForcedData
    """
    coupling = _choice("coupling", coupling, FORCED_COUPLINGS)
    x = FORCED_RATIOS if frequency_ratio is None else np.asarray(frequency_ratio, float)
    refs = reference_points_keyword(reference_points, variant, "forced_response_data")
    system = configuration_II(_slider(upstream_gap), _slider(rotor_solidity))
    fr = _forced.forced_response(system, x, reference_points=refs)
    names = ("AC", "DC") if coupling == "AC+DC" else (coupling,)
    series = {"AC": fr.ratio_ac, "DC": fr.ratio_dc}
    table = {"frequency_ratio": np.concatenate([x] * len(names)),
             "solution": np.array([n for n in names for _ in x], dtype=object),
             "response_ratio": np.concatenate([series[n] for n in names])}
    pk = _forced.peak_ratio(system, excitation=fr.excitation, dc="DC" in names, reference_points=refs)
    peak = {n: float(pk[n]) for n in names}
    return ForcedData(system, table, peak, fr.excitation)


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
