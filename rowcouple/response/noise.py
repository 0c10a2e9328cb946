r"""Rotor-stator interaction noise of two rigid flat-plate rows (Fig. 2 of Buffum 1995).

Kaji & Okazaki's test case: two rigid rows of flat plates, chord 1, solidity 1
(:func:`rowcouple.flow.configurations.kaji_okazaki_pair`). The upstream "rotor" is
staggered at +30 deg and moves at :math:`U_1 = -M`; the downstream "stator" is
staggered at -30 deg and stands still. Both see the relative Mach number M and the
absolute flow is uniform, axial component :math:`M\cos 30^\circ`, swirl
:math:`-M/2`. A wake harmonic of the rotor hits the stator; the stator radiates
sound, partly reflected and converted by the rotor and sent back to it. This module
computes the downstream-running sound that leaves the pair.

Conventions are those of :mod:`rowcouple.isolated.cascade` (disturbances
:math:`\exp i(\omega t + kx + my)`, chord-based reduced frequency) and
:mod:`rowcouple.flow.kinematics` (Eq. (10): :math:`\omega_l = \omega_j + m(U_l - U_j)`).
The waves of the case (the wake harmonic, its reduced frequency :math:`2\pi` at the
stator, the m = 0 mode that carries the interaction, the resonant Mach numbers and the
gap periods of the waves that bounce between the rows) are derived in
:mod:`rowcouple.response.noise_waves`. The single-m model keeps the m = 0 wave only,
and, since no combination of the round trips' phase steps vanishes, the mean of the
coupled complex amplitude over a long gap sweep is exactly the isolated amplitude: coupling
makes the sound oscillate about the isolated-stator value.

*Normalisation.* :func:`downstream_amplitude` reports the downstream-running m = 0
pressure per unit gust upwash :math:`w/V_2` on the stator (LINSUB's gust), over the
**stator's** :math:`\rho V_2^2` and referred to the stator's leading edge, so the
isolated value is the stator's LINSUB "down wave" due to "wake" at
:math:`\beta = 0`, :math:`\lambda = 2\pi`. The coupled value is
:func:`rowcouple.coupling.system.couple` (j = 1, :math:`\lambda = 2\pi`, m = 0), source
column n + 1 (gust on the stator), ``leaving_downstream[0, n + 1]`` converted back
with the conventions of :mod:`rowcouple.coupling.system`: local = global
:math:`\times\, e^{ik^+x_2}/M^2`.

*The gap of the Mach sweep*, :data:`DEFAULT_GAP` = 0.5 chord: the half-chord gap of
the paper's configuration II and the middle of the plotted gap range. The single-m
model is a fair approximation there: the least-attenuated neglected (decaying) stator
modes m = +-2 pi decay over it by
:func:`~rowcouple.response.noise_waves.evanescent_attenuation` = 0.040 and 0.056
at M = 0.3 and 0.035 and 0.145 at M = 0.5 (one way), and the round trips that the
coupling consists of square these. Nearer to M = 0.577 the m = -2 pi mode decays
slowly (factor -> 1) and the model is least trustworthy; above it that mode
propagates and is missing.

Results (:func:`downstream_amplitude`, magnitudes)

=====  ========  =========  =========  =========
M      isolated  g = 0.25   g = 0.5    g = 1.0
=====  ========  =========  =========  =========
0.3    0.11738   0.13047    0.13456    0.10666
0.5    0.13681   0.10724    0.16716    0.09586
0.7    0.14879   0.14843    0.14660    0.14948
0.9    0.13148   0.13166    0.13144    0.13006
=====  ========  =========  =========  =========

Below M = 0.577 the rotor sends back a strong wave: over gaps 0 to 40 the coupled
sound differs from the isolated stator's by up to 18 % (M = 0.3) and 33 % (M = 0.5),
and its mean over the gap is the isolated value to 0.15 % (complex mean) or 1-2 %
(mean magnitude). At M = 0.7 and 0.9 the difference is about 1 %. The
rotor's global reflection coefficient of the m = 0 wave (A- -> A+) is 0.10, 0.14,
0.007, 0.009 at M = 0.3, 0.5, 0.7, 0.9 and its conversion into vorticity
(A- -> G) 0.28, 0.35, 0.13, 0.06; above M = 0.577 the rotor's own m = +2 pi mode
propagates too, and this model drops what it carries.

References
----------
S. Kaji and T. Okazaki, Generation of sound by rotor-stator interaction,
J. Sound Vib. 13 (1970). D. H. Buffum, Blade row interaction effects on flutter and
forced response, J. Propulsion and Power (1995), Fig. 2.

Examples
--------
>>> round(abs(downstream_amplitude(0.5, 0.5, coupled=False)), 5)
0.13681
"""

from __future__ import annotations

import functools

import numpy as np

from rowcouple.base import checks as _checks
from rowcouple.base import progress
from rowcouple.flow.configurations import PAIR_STATOR, kaji_okazaki_pair
from rowcouple.base.domain import kernel_elements
from rowcouple.base.errors import DomainError
from rowcouple.coupling.mode_batch import check_classes
from rowcouple.coupling.system import couple, isolated_row_coefficients, kept_waves
from rowcouple.isolated.cascade import check_size

from .noise_waves import (COUPLING_WAVENUMBER, REDUCED_FREQUENCY, _mach, _refuse_resonance, _user_mach,
                          is_resonant, resonant_machs)

__all__ = [
    "beyond_domain",
    "DEFAULT_GAP",
    "downstream_amplitude",
    "downstream_modes",
    "fig2_data",
    "fig2_machs",
]

#: Axial gap of the Mach sweep, [chord] (see the module docstring).
DEFAULT_GAP = 0.5

def _isolated(mach):
    stator = kaji_okazaki_pair(mach, 0.0)[PAIR_STATOR]
    loc = isolated_row_coefficients(stator.spacing / stator.chord, stator.stagger_deg, mach,
                                    REDUCED_FREQUENCY, COUPLING_WAVENUMBER * stator.spacing,
                                    stator.elastic_axis)
    return complex(loc[2, 1])  # scattered down wave per unit gust, LINSUB normalisation


def _couple_pair(mach, gap, couple_options):
    """The pair at ``gap`` and its coupled system forced by the gust on the stator (checked inputs)."""
    pair = kaji_okazaki_pair(mach, gap)
    return pair, couple(pair, PAIR_STATOR, REDUCED_FREQUENCY, m=COUPLING_WAVENUMBER, **couple_options)


def _point(mach, gap):
    """``(mach, gap)`` of a public function, checked once; a resonant Mach number is refused."""
    mach = _user_mach(mach)
    gap = _checks.nonnegative("gap", gap)
    _refuse_resonance(mach)
    return mach, gap


def _coupled(mach, gap, **couple_options):
    pair, cs = _couple_pair(mach, gap, couple_options)
    k_down = complex(np.ravel(cs.kinematics.k_down)[0])
    stator = pair[PAIR_STATOR]
    return complex(cs.leaving_downstream[0, len(pair) + PAIR_STATOR] * np.exp(1j * k_down * stator.le_x)
                   / stator.mach**2)


def downstream_amplitude(mach: float, gap: float, coupled: bool = True, **couple_options) -> complex:
    r"""Downstream-running m = 0 sound leaving the pair, per unit stator gust upwash.

    Parameters
    ----------
    mach : float
        Relative Mach number of both rows, 0 < mach < 1, [-].
    gap : float
        Axial gap from the rotor trailing edge to the stator leading edge, >= 0, [chord].
    coupled : bool, optional
        True: both rows interact (:func:`rowcouple.coupling.system.couple`); False: the
        isolated stator (independent of ``gap``).
    **couple_options
        Passed to :func:`rowcouple.coupling.system.couple` when ``coupled`` (e.g.
        ``modes=K, include_decaying=True`` for the coupled-mode model; the value
        is then still the m = 0 wave's share of the sound).

    Returns
    -------
    complex
        Pressure over the stator's :math:`\rho V^2` per unit :math:`w/V` of the
        stator, referred to the stator's leading edge (LINSUB's "down wave" /
        "wake" entry when ``coupled`` is False).

    Raises
    ------
    ValueError
        For a Mach number outside (0, 1), a negative gap, or a Mach number on an
        acoustic resonance.

    Examples
    --------
    >>> round(abs(downstream_amplitude(0.5, 0.5, coupled=False)), 5)
    0.13681
    """
    mach, gap = _point(mach, gap)
    return _coupled(mach, gap, **couple_options) if _checks.flag("coupled", coupled) else _isolated(mach)


def downstream_modes(mach: float, gap: float, **couple_options) -> list[dict]:
    r"""Every propagating downstream-running wave leaving the pair, per unit stator gust upwash.

    With the paper's model (no options) this is the m = 0 wave alone; with
    ``modes=K`` (:func:`rowcouple.coupling.system.couple`) it lists every kept wave that
    is cut on, e.g. m = -2 pi above M = 0.577, which the paper's model drops.

    Returns
    -------
    list of dict
        ``m`` [1/c], ``omega`` (absolute frequency [a/c]), ``amplitude`` (pressure
        over the stator's :math:`\rho V^2`, referred to the stator's leading edge)
        and ``flux``: the axial disturbance-energy flux
        :math:`\tfrac12|p|^2(U_x - k/\Omega)` of the wave, pressure over
        :math:`\rho a^2` (:math:`\Omega = \omega + U_x k + U_y m`, absolute frame,
        which is the stator's).
    """
    pair, cs = _couple_pair(*_point(mach, gap), couple_options)
    n, stator = len(pair), pair[PAIR_STATOR]
    kin = cs.wave_kinematics
    kd = np.asarray(kin.k_down, complex).reshape(-1)
    on = np.asarray(kin.cut_on).reshape(n, -1)[PAIR_STATOR]
    ux, uy = stator.mach_axial, stator.mach_tangential_absolute
    out = []
    for i, (m, om) in enumerate(zip(np.atleast_1d(np.asarray(kin.m, float).reshape(-1)),
                                    np.atleast_1d(np.asarray(kin.omega_abs, float).reshape(-1)))):
        if not on[i]:
            continue
        p = complex(cs.leaving_downstream_modes[0, i, n + PAIR_STATOR] * np.exp(1j * kd[i] * stator.le_x))
        big_om = om + ux * kd[i].real + uy * m
        out.append({"m": float(m), "omega": float(om), "amplitude": p / stator.mach**2,
                    "flux": float(0.5 * abs(p) ** 2 * (ux - kd[i].real / big_om))})
    return out


def fig2_machs(step: float = 0.01, refine: float = 0.002, halfwidth: float = 0.012,
               resonances: int = 4) -> np.ndarray:
    r"""Default Mach grid of the Mach sweep of Fig. 2: fine everywhere, finer at resonances.

    ``step`` from 0.05 to 0.95, plus points ``refine`` apart within ``halfwidth``
    of the first ``resonances`` resonant Mach numbers (:func:`~rowcouple.response.noise_waves.resonant_machs`:
    0.5774, 0.7559, 0.8321, 0.8729), where the coupled amplitude has its narrow
    peaks; rounded to 4 digits and sorted. A point on a resonance itself is
    skipped later by :func:`fig2_data`.

    Examples
    --------
    >>> g = fig2_machs()
    >>> float(g[0]), float(g[-1]), bool(np.all(np.diff(g) > 0))
    (0.05, 0.95, True)
    """
    grid = [np.arange(0.05, 0.95 + 1e-9, step)]
    for M in resonant_machs()[:int(resonances)]:
        grid.append(np.arange(M - halfwidth, M + halfwidth + 1e-9, refine))
    return np.unique(np.round(np.concatenate(grid), 4))


def beyond_domain(machs, gap: float = DEFAULT_GAP, max_kernel_elements=None, **couple_options) -> list:
    """The Mach numbers of ``machs`` at which the coupled pair cannot be solved within the
    supported domain (:mod:`rowcouple.base.domain`), found before any cascade is built.

    With the paper's one wave every Mach number of Fig. 2 is inside; with coupled modes
    (``modes=K``) the scattered waves reach the rows at K + 1 times the blade-passing
    frequency, and near M = 1 their cascades exceed the kernel budget. Resonant Mach
    numbers are not listed (:func:`fig2_data` skips them anyway). ``max_kernel_elements``
    lowers the kernel-work limit (:data:`~rowcouple.base.domain.MAX_KERNEL_ELEMENTS`,
    modal terms N 2Q (2R + 1) of one cascade): a caller's tighter bound on the work.
    """
    out = []
    opts = (couple_options.get("modes"), bool(couple_options.get("allow_large", False)),
            couple_options.get("model"), couple_options.get("n_points"))
    for M in np.ravel(machs):
        M = _mach(M)
        if is_resonant(M):
            continue
        largest = _largest_kernel(M, float(gap), *opts)
        if largest is None or (max_kernel_elements is not None and largest > max_kernel_elements):
            out.append(float(M))
    return out


@functools.lru_cache(maxsize=1024)
def _largest_kernel(M, gap, modes, allow_large, model, n_points):
    """Kernel work N 2Q (2R + 1) of the largest cascade the kept waves ask of the pair's rows
    at Mach number M, or None beyond the supported domain; cached (a figure run's note
    and its data ask for the same Mach numbers)."""
    pair = kaji_okazaki_pair(M, gap)
    try:
        waves = kept_waves(pair, PAIR_STATOR, REDUCED_FREQUENCY, None, COUPLING_WAVENUMBER, modes, allow_large)
        check_classes(pair, waves[1], waves[3], model, n_points, allow_large)
    except DomainError:
        return None
    lattice, lam = waves[1], waves[3]
    largest = 0
    for l, row in enumerate(pair):
        for c in lattice.row_classes(row):
            n, r = check_size(row.spacing / row.chord, row.mach, abs(float(lam[l, c[0]])), n_points,
                              allow_large=True)
            largest = max(largest, kernel_elements(n, r))
    return largest


def fig2_data(machs=None, gap_for_mach_sweep: float = DEFAULT_GAP, gaps=None,
              mach_for_gap_sweep: float = 0.5, skip_beyond_domain: bool = False, max_kernel_elements=None,
              **couple_options) -> list[dict]:
    r"""The data of Fig. 2: downstream sound vs relative Mach number and vs gap.

    Parameters
    ----------
    machs : array, optional
        Relative Mach numbers of the Mach sweep (default :func:`fig2_machs`: steps
        of 0.01, 0.002 near the first resonances); any within
        :data:`~rowcouple.response.noise_waves.RESONANCE_TOL_DEG` of an acoustic resonance
        (:func:`~rowcouple.response.noise_waves.is_resonant`) is skipped.
    gap_for_mach_sweep : float, optional
        Axial gap of the Mach sweep, [chord] (default :data:`DEFAULT_GAP`).
    gaps : array, optional
        Gaps of the gap sweep, [chord] (default 0 to 2 in steps of 0.01).
    mach_for_gap_sweep : float, optional
        Relative Mach number of the gap sweep (default 0.5, below the r' = -1 cut-on).
    skip_beyond_domain : bool, optional
        Leave out the coupled rows at the Mach numbers :func:`beyond_domain` lists
        (checked before any work; the isolated rows stay). Default False: such a Mach
        number raises the :class:`~rowcouple.base.errors.DomainError`, before any work.
    max_kernel_elements : float, optional
        With ``skip_beyond_domain``, also leave out the Mach numbers whose cascades need
        more kernel work than this (:func:`beyond_domain`).
    **couple_options
        Passed to :func:`rowcouple.coupling.system.couple` for the coupled rows.

    Returns
    -------
    list of dict
        One row per point and solution, keys ``relative_mach``, ``gap_over_c``,
        ``solution`` (``"isolated"`` or ``"coupled"``) and ``amplitude``
        (:math:`|`:func:`downstream_amplitude`:math:`|`). Mach-sweep rows come first.

    Notes
    -----
    The gap sweep reuses the isolated-row coefficients, which are cached in
    :func:`rowcouple.coupling.system.isolated_row_coefficients`: only the first gap solves
    the two cascades, every other gap is a 6 x 6 linear solve.
    """
    machs = fig2_machs() if machs is None else _checks.finite_array("machs", machs)
    gaps = np.arange(0.0, 2.0001, 0.01) if gaps is None else _checks.finite_array("gaps", gaps)
    g0 = _checks.nonnegative("gap_for_mach_sweep", gap_for_mach_sweep)
    m0 = _mach(mach_for_gap_sweep)
    # one pass over the Mach numbers, before any cascade (the kernel bound only when skipping)
    outside = set(beyond_domain(np.append(np.ravel(machs), m0), g0,
                                max_kernel_elements if skip_beyond_domain else None, **couple_options)) \
        if couple_options.get("modes") is not None else set()
    if outside and not skip_beyond_domain:
        M = min(outside)
        couple(kaji_okazaki_pair(M, g0), PAIR_STATOR, REDUCED_FREQUENCY, m=COUPLING_WAVENUMBER, **couple_options)
    if m0 in outside:
        raise ValueError(f"mach_for_gap_sweep = {m0!r}: the coupled pair is beyond the supported domain there")
    rows = []

    def add(M, g, solution, value):
        rows.append({"relative_mach": float(M), "gap_over_c": float(g), "solution": solution,
                     "amplitude": float(abs(value))})

    todo = np.ravel(machs)
    for i, M in enumerate(todo):
        M = _mach(M)
        progress.step("Mach numbers done", i, len(todo))
        if is_resonant(M):
            continue
        add(M, g0, "isolated", _isolated(M))
        if M not in outside:
            add(M, g0, "coupled", _coupled(M, g0, **couple_options))
    progress.step("Mach numbers done", len(todo), len(todo))
    if is_resonant(m0):
        raise ValueError(f"mach_for_gap_sweep = {m0!r} lies on an acoustic resonance")
    iso = _isolated(m0)
    gap_list = np.ravel(gaps)
    for i, g in enumerate(gap_list):
        progress.step("gaps done", i, len(gap_list))
        g = _checks.nonnegative("gap", g)
        add(m0, g, "isolated", iso)
        add(m0, g, "coupled", _coupled(m0, g, **couple_options))
    return rows
