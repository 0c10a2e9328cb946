r"""The numbers behind the interactive explorers: the row systems the sliders
make and the roots and responses the explorers draw (:mod:`rowcouple.pictures.widgets`).

* :func:`explorer_system` -- Table 1 or 2 with the sliders' gap, rotor solidity
  and rotor Mach number;
* :func:`root_locus_data` -- NC (Eq. (24)), AC (Eq. (23)) and DC (Eq. (9)) roots
  :math:`i\omega/\omega_u` (Eq. (13)) of the middle row over :math:`\beta`;
* :func:`forced_response_data` -- the configuration-II stator's forced response
  over its isolated response (Fig. 9) and its peak ratio (Fig. 10).

No matplotlib and no ipywidgets here: these functions are what the explorers'
tests and the linked explorer (:mod:`rowcouple.pictures.linked_explorer`) call.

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
only, and so does :func:`~rowcouple.pictures.widgets.plot_root_locus`.

Examples
--------
>>> data = root_locus_data("I", coupling="AC")
>>> len(data.nc["re"]), len(data.ac["re"]), bool((data.nc["re"] < 0).all())
(25, 25, True)
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from rowcouple.response import forced as _forced
from rowcouple.flow.configurations import I_ROTOR, II_ROTOR_1, II_ROTOR_3, II_STATOR, configuration_I, configuration_II
from rowcouple.base.errors import ResonanceError
from rowcouple.flow.kinematics import cut_on_window_deg
from rowcouple.flow.rows import RowSystem
from rowcouple.response.roots import DC_COLUMNS, ROOT_COLUMNS
from rowcouple.response.stability import ac_roots, coupled_sweep, dc_roots, nc_roots
from rowcouple.coupling.sweep import CoupledSweep
from rowcouple.coupling.reference_points import reference_points_keyword

__all__ = [
    "CONFIGURATIONS",
    "COUPLINGS",
    "FORCED_COUPLINGS",
    "PAPER_VALUES",
    "ROOT_LOCUS_REDUCED_FREQUENCY",
    "STUDIED_ROW",
    "FORCED_RATIOS",
    "LocusData",
    "ForcedData",
    "explorer_system",
    "root_locus_data",
    "forced_response_data",
]

CONFIGURATIONS = ("I", "II")
COUPLINGS = ("NC", "AC", "DC")
FORCED_COUPLINGS = ("AC", "DC", "AC+DC")
#: Real reduced frequency of the studied row, as in Figs. 3-8, [-].
ROOT_LOCUS_REDUCED_FREQUENCY = 1.0
#: Index of the studied (middle) row per configuration: the rotor (I), the stator (II).
STUDIED_ROW = {"I": I_ROTOR, "II": II_STATOR}


def _paper_values(system, configuration):
    """The sliders' values of Table 1 or 2, read from the configuration's rows."""
    j = STUDIED_ROW[configuration]
    rotor = system[I_ROTOR] if configuration == "I" else system[II_ROTOR_1]
    return {"gap": round(system[j].le_x - system[j - 1].te_x, 12), "rotor_solidity": rotor.solidity,
            "mach": rotor.mach}


#: The paper's values of the sliders, per configuration (Tables 1 and 2, read from
#: :func:`~rowcouple.flow.configurations.configuration_I` and ``configuration_II``).
PAPER_VALUES = {"I": _paper_values(configuration_I(), "I"), "II": _paper_values(configuration_II(), "II")}
#: Natural-frequency ratios of the forced-response sweep (Fig. 9), [-].
FORCED_RATIOS = np.linspace(0.95, 1.05, 401)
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
    r"""The roots behind :func:`~rowcouple.pictures.widgets.plot_root_locus`.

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
    r"""NC, AC or DC roots of the middle row over :math:`\beta` (what :func:`~rowcouple.pictures.widgets.plot_root_locus` draws).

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


# -------------------------------------------------------------- forced response
@dataclass(frozen=True)
class ForcedData:
    r"""The numbers behind :func:`~rowcouple.pictures.widgets.plot_forced_response`.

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
