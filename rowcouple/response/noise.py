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

Derivation, with the numbers of this case
------------------------------------------
*The wake harmonic.* The rotor's wakes are steady in the rotor frame and repeat
every rotor pitch, so the first harmonic has :math:`\omega_1 = 0` and
:math:`m_g = 2\pi/s_1 = 2\pi` (per chord). Every rotor blade sheds the same wake:
rotor IBPA :math:`m_g s_1 = 360^\circ`.

*Its frequency at the stator*, Eq. (10): :math:`\omega_2 = 0 + m_g (U_2 - U_1) =
m_g|U_1 - U_2| = 2\pi M` (in :math:`a/c`, a = 1).

*The stator's reduced frequency* is chord based, :math:`\lambda_2 = \omega_2 c/V_2 =
2\pi M/M = 2\pi` for every M. The paper's "reduced frequency :math:`\pi`" is
therefore the semichord value :math:`\omega_2 (c/2)/V_2 = \pi`
(:data:`SEMICHORD_REDUCED_FREQUENCY`); the chord-based 2 pi is what enters the cascade
solver (:data:`REDUCED_FREQUENCY`).

*The stator's IBPA*, Eq. (15): :math:`m_g s_2 = 2\pi = 0^\circ + 360^\circ\cdot 1`,
i.e. :math:`\hat\beta_2 = 0`, mode index r = 1. The gust itself (m = 2 pi) is
cut off as an acoustic wave (:math:`R_s^2 = 4\pi^2(M^2 - 1) < 0`), but it only
needs to be convected.

*The mode that carries the interaction.* All stator blades are hit in phase
(:math:`\hat\beta_2 = 0`), so they respond in phase and radiate the tangential
wavenumbers :math:`m = 2\pi r'/s_2`, r' any integer. In the stator frame
(:math:`\omega/a = 2\pi M`, :math:`M_x = M\cos 30^\circ`, :math:`M_y = -M/2`)
:math:`W = \omega/a + M_y m = \pi M (2 - r')` and

.. math::
    R_s^2 = W^2 - (1 - M_x^2)m^2 = \pi^2\left[M^2\big((2 - r')^2 + 3r'^2\big) - 4r'^2\right].

r' = 0 (m = 0, a plane wave, the stator's r = 0 mode with :math:`\hat\beta = 0`)
gives :math:`R_s^2 = 4\pi^2 M^2 > 0`: always cut on. This is
:data:`COUPLING_WAVENUMBER`, the one m of the single-m model; at m = 0 the rotor sees
the same frequency (:math:`\omega_1 = \omega_2`), IBPA 0 and
:math:`\lambda_1 = 2\pi`, the mirror image of the stator. r' = +1 is never cut on
(:math:`R_s^2 = 4\pi^2(M^2-1)`). r' = -1, :math:`m = -2\pi/s_2`, has
:math:`R_s^2 = 4\pi^2(3M^2 - 1)`: it **cuts on at** :math:`M = 1/\sqrt3 = 0.5774`
(:func:`next_mode_cut_on_mach`, found from :func:`rowcouple.flow.modes.acoustic_discriminant`).
Mode r' < 0 is resonant at :math:`M_{r'}^2 = r'^2/(r'^2 + |r'| + 1)`: 0.5774, 0.7559,
0.8321, 0.8729, 0.8980, ... (:func:`resonant_machs`; the rotor's are the same, with
r' -> -r'). **The model (one m, decaying waves neglected) ignores the r' = -1 mode
and every other mode**: above M = 0.577 the pair also exchanges and radiates sound
at m = -2 pi (and m = +2 pi in the rotor) that is not computed here, and below
resonance the decaying waves are dropped.

*The waves that bounce between the rows* (all at m = 0; global amplitudes as in
:mod:`rowcouple.coupling.system`). The stator's upstream wave :math:`A^-` reaches the rotor,
which (i) reflects it into a downstream-running wave :math:`A^+` and (ii) converts it
into a vorticity wave G (the rotor's shed wake), which convects back to the stator.
Nothing else returns: the rotor receives nothing from upstream and the stator sends
only :math:`A^-` upstream. With the stator's leading edge a distance g further
downstream, a round trip multiplies a wave by
:math:`e^{-i(k^- - k^+)g}` (acoustic) or :math:`e^{-i(k^- - k_v)g}`
(vorticity path), so the coupled amplitude is the isolated one plus terms
:math:`e^{-i(p\Delta_a + q\Delta_v) g}`, :math:`p, q \ge 0`, p + q >= 1, with the
gap periods (:func:`gap_period`)

.. math::
    P_a = \frac{2\pi}{|k^- - k^+|},\ \Delta_a = \frac{4\pi M}{1 - \tfrac34 M^2};\qquad
    P_v = \frac{2\pi}{|k^- - k_v|},\ \Delta_v = \frac{2\pi M}{1 - \tfrac{\sqrt3}{2}M}
          + \frac{4\pi}{\sqrt3},

(:math:`k^\pm` downstream/upstream acoustic, :math:`k_v = -2\pi/\cos 30^\circ =
-7.255` independent of M). Numbers:

=====  =========  ========  ========  ======  ======
M      k^+        k^-       k_v       P_a     P_v
=====  =========  ========  ========  ======  ======
0.3    -1.4962    2.5466    -7.2552   1.5542  0.6410
0.5    -2.1923    5.5409    -7.2552   0.8125  0.4910
0.7    -2.7383    11.1692   -7.2552   0.4518  0.3410
0.9    -3.1779    25.6367   -7.2552   0.2181  0.1910
=====  =========  ========  ========  ======  ======

No combination :math:`p\Delta_a + q\Delta_v` vanishes, so the mean of the coupled
complex amplitude over a long gap sweep is exactly the isolated amplitude: coupling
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
modes m = +-2 pi decay over it by :func:`evanescent_attenuation` = 0.040 and 0.056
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
>>> round(REDUCED_FREQUENCY / 2, 12) == round(SEMICHORD_REDUCED_FREQUENCY, 12)
True
>>> round(next_mode_cut_on_mach(), 6)
0.57735
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.optimize

from rowcouple.base import checks as _checks
from rowcouple.base import domain
from rowcouple.base.errors import ResonanceError
from rowcouple.flow.configurations import PAIR_ROTOR, PAIR_STATOR, kaji_okazaki_pair
from rowcouple.coupling.system import couple, isolated_row_coefficients
from rowcouple.flow.kinematics import wave_kinematics
from rowcouple.flow.modes import acoustic_discriminant, axial_wavenumbers, resonant_ibpa_rad

__all__ = [
    "downstream_modes",
    "REDUCED_FREQUENCY",
    "SEMICHORD_REDUCED_FREQUENCY",
    "COUPLING_WAVENUMBER",
    "DEFAULT_GAP",
    "WakeHarmonic",
    "wake_harmonic",
    "mode_cut_on_mach",
    "next_mode_cut_on_mach",
    "resonant_machs",
    "is_resonant",
    "interaction_wavenumbers",
    "evanescent_attenuation",
    "gap_period",
    "downstream_amplitude",
    "fig2_data",
    "fig2_machs",
]

#: Chord-based reduced frequency of both rows for the first wake harmonic, [-].
REDUCED_FREQUENCY = 2.0 * math.pi
#: The same, semichord based: the paper's "reduced frequency pi", [-].
SEMICHORD_REDUCED_FREQUENCY = math.pi
#: Tangential wavenumber of the single-m model (the stator's r = 0 mode), [1/c].
COUPLING_WAVENUMBER = 0.0
#: Axial gap of the Mach sweep, [chord] (see the module docstring).
DEFAULT_GAP = 0.5
#: Distance in IBPA [deg] from a resonance below which a Mach number is skipped.
RESONANCE_TOL_DEG = 1e-6


def _mach(mach, name="mach"):
    return _checks.in_open_interval(name, mach, 0.0, 1.0)


def _user_mach(mach, name="mach"):
    """A Mach number given to a public function: in (0, 1) and in the supported domain."""
    return domain.check_mach(_mach(mach, name), name)


def _stator_frame(mach):
    """(omega/a, M_x, M_y) of the first wake harmonic in the stator's frame."""
    stator = kaji_okazaki_pair(mach, 0.0)[PAIR_STATOR]
    return wake_harmonic(mach).stator_frequency, stator.mach_axial, stator.mach_tangential_relative


@dataclass(frozen=True)
class WakeHarmonic:
    """The first rotor-wake harmonic seen by the stator (see the module docstring).

    Attributes
    ----------
    mach : float
        Relative Mach number of both rows, [-].
    wavenumber : float
        :math:`m_g = 2\\pi/s_\\mathrm{rotor}`, [1/c].
    rotor_frequency : float
        Frequency in the rotor frame (0: the wakes are steady there), [a/c].
    stator_frequency : float
        :math:`m_g|U_\\mathrm{rotor} - U_\\mathrm{stator}|`, Eq. (10), [a/c].
    reduced_frequency : float
        Stator chord-based :math:`\\omega c/V`, [-] (2 pi).
    semichord_reduced_frequency : float
        :math:`\\omega (c/2)/V`, [-] (pi, the paper's value).
    stator_ibpa_deg : float
        Raw blade-to-blade phase :math:`m_g s_\\mathrm{stator}`, [deg] (360).
    stator_ibpa_reduced_deg : float
        Reduced to (-180, 180], Eq. (15), [deg] (0).
    stator_mode_index : int
        r of Eq. (15) (1).
    cut_on : bool
        Whether the wake harmonic's own acoustic mode propagates (False).
    coupling_wavenumber : float
        :math:`m_g - 2\\pi r/s_\\mathrm{stator}`, the stator's r = 0 mode at the same
        blade phase, which carries the interaction, [1/c] (0).
    """

    mach: float
    wavenumber: float
    rotor_frequency: float
    stator_frequency: float
    reduced_frequency: float
    semichord_reduced_frequency: float
    stator_ibpa_deg: float
    stator_ibpa_reduced_deg: float
    stator_mode_index: int
    cut_on: bool
    coupling_wavenumber: float


def wake_harmonic(mach: float) -> WakeHarmonic:
    """Kinematics of the first rotor-wake harmonic, from :func:`rowcouple.flow.kinematics.wave_kinematics`.

    Parameters
    ----------
    mach : float
        Relative Mach number, 0 < mach < 1, [-].

    Returns
    -------
    WakeHarmonic

    Examples
    --------
    >>> h = wake_harmonic(0.5)
    >>> round(h.stator_frequency, 6), round(h.reduced_frequency, 6), h.stator_mode_index
    (3.141593, 6.283185, 1)
    """
    mach = _mach(mach)
    pair = kaji_okazaki_pair(mach, 0.0)
    m_g = 2.0 * math.pi / pair[PAIR_ROTOR].spacing
    kin = wave_kinematics(pair, PAIR_ROTOR, 0.0, m=m_g)
    r = int(kin.mode_index[PAIR_STATOR])
    return WakeHarmonic(
        mach=mach,
        wavenumber=m_g,
        rotor_frequency=float(kin.omega[PAIR_ROTOR]),
        stator_frequency=float(kin.omega[PAIR_STATOR]),
        reduced_frequency=float(kin.reduced_frequency[PAIR_STATOR]),
        semichord_reduced_frequency=0.5 * float(kin.reduced_frequency[PAIR_STATOR]),
        stator_ibpa_deg=float(kin.ibpa_deg[PAIR_STATOR]),
        stator_ibpa_reduced_deg=float(kin.ibpa_reduced_deg[PAIR_STATOR]),
        stator_mode_index=r,
        cut_on=bool(kin.cut_on[PAIR_STATOR]),
        coupling_wavenumber=m_g - 2.0 * math.pi * r / pair[PAIR_STATOR].spacing,
    )


def _discriminant(mach, m):
    omega, mx, my = _stator_frame(mach)
    return float(acoustic_discriminant(omega, m, mx, my))


def mode_cut_on_mach(r: int):
    r"""Mach number above which the stator mode :math:`m = 2\pi r/s` propagates.

    Found by bracketing the root of :func:`rowcouple.flow.modes.acoustic_discriminant` in
    the stator frame at the wake-harmonic frequency :math:`2\pi M`. Returns None if
    the mode stays cut off (or stays cut on) for all 0 < M < 1.

    Examples
    --------
    >>> round(mode_cut_on_mach(-2), 6), mode_cut_on_mach(1)
    (0.755929, None)
    """
    r = int(r)
    m = 2.0 * math.pi * r / kaji_okazaki_pair(0.5, 0.0)[PAIR_STATOR].spacing
    lo, hi = 1e-6, 1.0 - 1e-9
    f_lo, f_hi = _discriminant(lo, m), _discriminant(hi, m)
    if f_lo * f_hi > 0.0 or f_lo > 0.0:
        return None
    return float(scipy.optimize.brentq(lambda M: _discriminant(M, m), lo, hi, xtol=1e-15, rtol=1e-15))


def next_mode_cut_on_mach() -> float:
    r"""Mach number at which the stator mode :math:`m = -2\pi/s` cuts on (:math:`1/\sqrt3`)."""
    return mode_cut_on_mach(-1)


def resonant_machs(max_mach: float = 0.951) -> np.ndarray:
    r"""Mach numbers below ``max_mach`` at which a mode of either row is resonant.

    For these data the stator's modes r' = -1, -2, ... resonate at
    :math:`M^2 = r'^2/(r'^2 + |r'| + 1)` (the rotor's at the same Mach numbers, modes
    +1, +2, ...); each is found here with :func:`mode_cut_on_mach`. They crowd
    towards M = 1 (about one per ``1/(2|r'|)`` in 1 - M), so ``max_mach`` must lie in
    (0, :data:`rowcouple.base.domain.MAX_MACH`].

    Examples
    --------
    >>> resonant_machs(0.8).round(6).tolist()
    [0.57735, 0.755929]
    >>> resonant_machs(2.0)
    Traceback (most recent call last):
    ...
    ValueError: max_mach must lie in (0, 1), got 2.0
    """
    max_mach = _user_mach(max_mach, "max_mach")
    out = []
    r = -1
    while True:
        M = mode_cut_on_mach(r)
        if M is None or M >= max_mach:
            break
        out.append(M)
        r -= 1
    return np.array(out)


def _resonance(mach, tol_deg):
    """``(row index, r, edge_rad)`` of a mode within ``tol_deg`` of its cut-on boundary, or None."""
    for l, row in enumerate(kaji_okazaki_pair(mach, 0.0)):
        for edge in resonant_ibpa_rad(row.spacing / row.chord, row.stagger, mach, REDUCED_FREQUENCY):
            r = round(edge / (2.0 * math.pi))
            if abs(math.degrees(edge - 2.0 * math.pi * r)) < tol_deg:
                return l, int(r), float(edge)
    return None


def is_resonant(mach: float, tol_deg: float = RESONANCE_TOL_DEG) -> bool:
    """True when a mode of either row lies within ``tol_deg`` of an acoustic resonance.

    The rows have IBPA 0 at the coupling wavenumber; a mode r is resonant when
    :math:`2\\pi r` equals one of the cut-on boundaries of
    :func:`rowcouple.flow.modes.resonant_ibpa_rad`.

    >>> is_resonant(1 / math.sqrt(3)), is_resonant(0.5)
    (True, False)
    """
    mach = _mach(mach)
    return _resonance(mach, _checks.positive("tol_deg", tol_deg)) is not None


def _refuse_resonance(mach):
    hit = _resonance(mach, RESONANCE_TOL_DEG)
    if hit is None:
        return
    l, r, edge = hit
    name = ("rotor", "stator")[l]
    raise ResonanceError(
        f"mach = {mach!r} puts mode r = {r} of the {name} (IBPA {360 * r} deg, m s = 2 pi r; its "
        f"cut-on boundary at {math.degrees(edge):.9g} deg) on its acoustic resonance; the linear "
        f"theory is singular there: move the Mach number (see resonant_machs())",
        row=name, ibpa_deg=360.0 * r, r=r, boundary_deg=math.degrees(edge),
        distance_deg=abs(math.degrees(edge - 2.0 * math.pi * r)))


def interaction_wavenumbers(mach: float):
    """Axial wavenumbers (k_down, k_up, k_vort) of the m = 0 waves, [1/c] (real)."""
    omega, mx, my = _stator_frame(mach)
    kd, ku, kv, _ = axial_wavenumbers(omega, COUPLING_WAVENUMBER, mx, my)
    return float(np.real(kd)), float(np.real(ku)), float(np.real(kv))


def evanescent_attenuation(mach: float, gap: float, m: float) -> float:
    """Factor :math:`e^{-|\\mathrm{Im}\\,k|\\,g}` by which the stator's acoustic mode at
    tangential wavenumber ``m`` [1/c] decays over the axial distance ``gap`` [chord]
    (1 when the mode is cut on)."""
    gap = _checks.nonnegative("gap", gap)
    omega, mx, my = _stator_frame(mach)
    kd, ku, _, on = axial_wavenumbers(omega, _checks.finite("m", m), mx, my)
    return 1.0 if bool(on) else float(np.exp(-abs(np.imag(ku)) * gap))


def gap_period(mach: float) -> dict:
    r"""Axial-gap periods of the waves that bounce between the rows, [chord].

    Returns
    -------
    dict
        ``"acoustic"``: :math:`2\pi/|k^- - k^+|` (stator's upstream wave reflected by
        the rotor); ``"vortical"``: :math:`2\pi/|k^- - k_v|` (the same wave converted
        by the rotor into its wake, convected back). See the module docstring.

    Examples
    --------
    >>> p = gap_period(0.5)
    >>> round(p["acoustic"], 6), round(p["vortical"], 4)
    (0.8125, 0.491)
    """
    kd, ku, kv = interaction_wavenumbers(mach)
    return {"acoustic": 2.0 * math.pi / abs(ku - kd), "vortical": 2.0 * math.pi / abs(ku - kv)}


def _isolated(mach):
    stator = kaji_okazaki_pair(mach, 0.0)[PAIR_STATOR]
    loc = isolated_row_coefficients(stator.spacing / stator.chord, stator.stagger_deg, mach,
                                    REDUCED_FREQUENCY, COUPLING_WAVENUMBER * stator.spacing,
                                    stator.elastic_axis)
    return complex(loc[2, 1])  # scattered down wave per unit gust, LINSUB normalisation


def _coupled(mach, gap, **couple_options):
    pair = kaji_okazaki_pair(mach, gap)
    n = len(pair)
    cs = couple(pair, PAIR_STATOR, REDUCED_FREQUENCY, m=COUPLING_WAVENUMBER, **couple_options)
    k_down = complex(np.ravel(cs.kinematics.k_down)[0])
    stator = pair[PAIR_STATOR]
    return complex(cs.leaving_downstream[0, n + PAIR_STATOR] * np.exp(1j * k_down * stator.le_x) / stator.mach**2)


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
    mach = _user_mach(mach)
    gap = _checks.nonnegative("gap", gap)
    _refuse_resonance(mach)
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
    mach = _user_mach(mach)
    gap = _checks.nonnegative("gap", gap)
    _refuse_resonance(mach)
    pair = kaji_okazaki_pair(mach, gap)
    n = len(pair)
    cs = couple(pair, PAIR_STATOR, REDUCED_FREQUENCY, m=COUPLING_WAVENUMBER, **couple_options)
    stator = pair[PAIR_STATOR]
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
    of the first ``resonances`` resonant Mach numbers (:func:`resonant_machs`:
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


def fig2_data(machs=None, gap_for_mach_sweep: float = DEFAULT_GAP, gaps=None,
              mach_for_gap_sweep: float = 0.5, **couple_options) -> list[dict]:
    r"""The data of Fig. 2: downstream sound vs relative Mach number and vs gap.

    Parameters
    ----------
    machs : array, optional
        Relative Mach numbers of the Mach sweep (default :func:`fig2_machs`: steps
        of 0.01, 0.002 near the first resonances); any within :data:`RESONANCE_TOL_DEG` of an acoustic resonance
        (:func:`is_resonant`) is skipped.
    gap_for_mach_sweep : float, optional
        Axial gap of the Mach sweep, [chord] (default :data:`DEFAULT_GAP`).
    gaps : array, optional
        Gaps of the gap sweep, [chord] (default 0 to 2 in steps of 0.01).
    mach_for_gap_sweep : float, optional
        Relative Mach number of the gap sweep (default 0.5, below the r' = -1 cut-on).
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
    rows = []

    def add(M, g, solution, value):
        rows.append({"relative_mach": float(M), "gap_over_c": float(g), "solution": solution,
                     "amplitude": float(abs(value))})

    for M in np.ravel(machs):
        M = _mach(M)
        if is_resonant(M):
            continue
        add(M, g0, "isolated", _isolated(M))
        add(M, g0, "coupled", _coupled(M, g0, **couple_options))
    if is_resonant(m0):
        raise ValueError(f"mach_for_gap_sweep = {m0!r} lies on an acoustic resonance")
    iso = _isolated(m0)
    for g in np.ravel(gaps):
        g = _checks.nonnegative("gap", g)
        add(m0, g, "isolated", iso)
        add(m0, g, "coupled", _coupled(m0, g, **couple_options))
    return rows
