r"""The waves of Kaji and Okazaki's rotor-stator pair (Fig. 2 of Buffum 1995): the wake
harmonic, the modes it excites, where they cut on and resonate, and the gap periods.

The test case is :mod:`rowcouple.response.noise`'s (two rigid rows of flat plates,
chord 1, solidity 1, :func:`rowcouple.flow.configurations.kaji_okazaki_pair`); this
module holds its kinematics, which need no coupled solve: what frequency, phase and
wavenumbers the first rotor-wake harmonic brings to the stator, which stator modes
propagate at which Mach number, and over which gaps the waves bouncing between the
rows repeat. The sound that leaves the pair is computed in :mod:`rowcouple.response.noise`.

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
from rowcouple.flow.kinematics import wave_kinematics
from rowcouple.flow.modes import acoustic_discriminant, axial_wavenumbers, resonant_ibpa_rad

__all__ = [
    "REDUCED_FREQUENCY",
    "SEMICHORD_REDUCED_FREQUENCY",
    "COUPLING_WAVENUMBER",
    "RESONANCE_TOL_DEG",
    "WakeHarmonic",
    "wake_harmonic",
    "mode_cut_on_mach",
    "next_mode_cut_on_mach",
    "resonant_machs",
    "is_resonant",
    "interaction_wavenumbers",
    "evanescent_attenuation",
    "gap_period",
]

#: Chord-based reduced frequency of both rows for the first wake harmonic, [-].
REDUCED_FREQUENCY = 2.0 * math.pi
#: The same, semichord based: the paper's "reduced frequency pi", [-].
SEMICHORD_REDUCED_FREQUENCY = math.pi
#: Tangential wavenumber of the single-m model (the stator's r = 0 mode), [1/c].
COUPLING_WAVENUMBER = 0.0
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
