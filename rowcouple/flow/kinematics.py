r"""Wave kinematics across moving blade rows: Eqs. (10), (11), (14) and (15).

Conventions
-----------
Frames, units and the mean flow are those of :mod:`rowcouple.flow.rows` (a = 1, lengths
in c_ref, row l's frame moving at :math:`U_l` along +y). A disturbance seen in row
l's frame is

.. math:: \exp i(\omega_l t + k x + m y_l), \qquad y_l = y - U_l t ,

so the tangential wavenumber m and the axial wavenumber k are the same in every
frame, while the frequency is not: the absolute frequency is
:math:`\omega_\mathrm{abs} = \omega_l - m U_l` and, between rows, Eq. (10)

.. math:: \omega_l = \omega_j + m (U_l - U_j) .

Blade n of row l sits at :math:`y = n s_l` and carries the phase :math:`n\beta_l`
with :math:`\beta_l = m s_l`. Eq. (15) splits it into a reduced interblade phase
angle in (-180, 180] deg and a mode index r:
:math:`m s_l = \beta_{l,\mathrm{red}} + 2\pi r`.

The reduced frequency is chord based, :math:`\lambda_l = \omega_l c_l / V_l` with
:math:`V_l = M_l` the relative inlet speed; its real part obeys Eq. (11). A mode is
cut on (Eq. (14)) when the acoustic discriminant of :mod:`rowcouple.flow.modes`,
evaluated in row l's frame with :math:`M_x = M_l\cos\xi_l`,
:math:`M_y = M_l\sin\xi_l`, is positive. Because the flow is uniform this test,
like the axial wavenumbers, gives the same answer from every row's frame.
With these signs the configuration-I rotor at :math:`\lambda = 1` is cut on for
-20.3 deg < beta < 146.4 deg; under :math:`\exp i(\omega t - m y)` the window
would be mirrored.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rowcouple.base import checks as _checks
from rowcouple.base.domain import MAX_REDUCED_FREQUENCY, OVERRIDE_HINT
from rowcouple.base.errors import DomainError, ResonanceError
from .modes import acoustic_discriminant, axial_wavenumbers, resonant_ibpa_rad
from .rows import BladeRow, RowSystem

#: Spread of the flow between rows below which the system counts as exactly
#: uniform, so that the axial wavenumbers from every frame must agree, [-].
EXACT_FLOW = 1e-12


def row_frequency(omega_j, m, U_j, U_l):
    r"""Frequency of a wave in row l's frame from that in row j's frame, Eq. (10).

    .. math:: \omega_l = \omega_j + m (U_l - U_j)

    Parameters
    ----------
    omega_j : float, complex or array
        Frequency in row j's frame, [a/c_ref].
    m : float or array
        Tangential wavenumber, [1/c_ref].
    U_j, U_l : float
        Frame speeds (blade Mach numbers) of rows j and l along +y, [a].

    Returns
    -------
    omega_l : array
        Frequency in row l's frame, [a/c_ref]; the imaginary part is unchanged.

    Examples
    --------
    >>> float(row_frequency(0.0, 3.0, -0.5, 0.0))
    1.5
    """
    return np.asarray(omega_j) + np.asarray(m) * (U_l - U_j)


def row_reduced_frequency(reduced_frequency_j, m, speed_j, chord_j, U_j, speed_l, chord_l, U_l):
    r"""Real reduced frequency of row l from that of row j, Eq. (11).

    .. math:: \mathrm{Re}(\lambda_l) = \mathrm{Re}(\lambda_j)\frac{V_j}{V_l}
              \frac{c_l}{c_j} + m c_l \frac{U_l - U_j}{V_l}

    Parameters
    ----------
    reduced_frequency_j : float or array
        Real part of :math:`\lambda_j = \omega_j c_j / V_j`, [-].
    m : float or array
        Tangential wavenumber, [1/c_ref].
    speed_j, speed_l : float
        Relative inlet speeds :math:`V_j, V_l` (= relative Mach numbers), [a].
    chord_j, chord_l : float
        Chords, [c_ref].
    U_j, U_l : float
        Frame speeds along +y, [a].

    Returns
    -------
    reduced_frequency_l : array
        Real part of :math:`\lambda_l`, [-].

    Examples
    --------
    >>> float(row_reduced_frequency(0.0, 3.0, 0.8, 1.0, -0.5, 0.4, 1.0, 0.0))
    3.75
    """
    lam_j = np.real(reduced_frequency_j)
    return lam_j * (speed_j / speed_l) * (chord_l / chord_j) + np.asarray(m) * chord_l * (U_l - U_j) / speed_l


#: Distance in IBPA from a cut-on boundary below which a mode counts as exactly
#: resonant (the linear theory is singular there), [deg].
RESONANCE_TOL_DEG = 1e-7


def _reduce_phase(x, half_period):
    r"""The one reducer: ``x = reduced + 2 half_period r`` with reduced in (-half, half].

    Values already in the interval come back unchanged (bit for bit); a tiny
    allowance keeps ``half_period`` itself (after a rad/deg round trip) in r = 0.
    """
    r = np.ceil((x - half_period) / (2.0 * half_period) - 1e-12).astype(int)
    return np.where(r == 0, x, x - 2.0 * half_period * r), r


def reduce_ibpa_deg(beta_deg):
    r"""Split :math:`\beta = m s` into the reduced IBPA and the mode index, Eq. (15).

    This is the package's only IBPA reducer: every public function that takes an
    interblade phase angle reduces it here first, so β and β + 360° give the same
    answer everywhere.

    Parameters
    ----------
    beta_deg : float or array
        Raw blade-to-blade phase :math:`m s`, [deg]; finite.

    Returns
    -------
    reduced_deg : array
        :math:`\beta_\mathrm{red}` in (-180, 180], [deg] (unchanged when already there).
    r : int array
        Mode index with :math:`m s = \beta_\mathrm{red} + 360 r` (in degrees).

    Raises
    ------
    ValueError
        For NaN, inf or a non-number.

    Examples
    --------
    >>> red, r = reduce_ibpa_deg([415.0, 180.0, -180.0])
    >>> red.tolist(), r.tolist()
    ([55.0, 180.0, 180.0], [1, 0, -1])
    """
    return _reduce_phase(_checks.phase_array("ibpa_deg", beta_deg), 180.0)


def reduce_ibpa(beta_rad):
    """:func:`reduce_ibpa_deg` in radians: the reduced IBPA in (-pi, pi], [rad].

    A float for a scalar, else an array.

    >>> reduce_ibpa(3 * np.pi) == np.pi
    True
    """
    red, _ = _reduce_phase(_checks.phase_array("ibpa", beta_rad, np.pi), np.pi)
    return float(red) if red.ndim == 0 else red


def cut_on_window_deg(row: BladeRow, reduced_frequency):
    r"""The IBPAs [deg] bounding the r = 0 cut-on window of a row at reduced frequency λ.

    The mode of reduced IBPA β is cut on (Eq. (14)) for β strictly between the two
    values; they are the zeros of the acoustic discriminant,
    :func:`rowcouple.flow.modes.resonant_ibpa_rad` for the row's s/c, stagger and Mach number.

    Examples
    --------
    >>> from rowcouple.flow.configurations import configuration_I
    >>> [round(b, 1) for b in cut_on_window_deg(configuration_I()[1], 1.0)]
    [-20.3, 146.4]
    """
    lam = _checks.finite("reduced_frequency", reduced_frequency)
    b1, b2 = resonant_ibpa_rad(row.spacing / row.chord, row.stagger, row.mach, lam)
    return float(np.degrees(b1)), float(np.degrees(b2))


def resonance(space_chord, stagger_rad, mach, reduced_frequency, beta_rad):
    r"""``(r, boundary_rad, distance_deg)`` of the nearest cut-on boundary to β.

    ``r`` is the mode index whose boundary :math:`\beta + 2\pi r` is nearest,
    ``boundary_rad`` that boundary expressed in β's own range. No boundary
    exists (``None``) when λ = 0 or M = 0 (the window is empty).
    """
    if reduced_frequency == 0.0 or mach == 0.0:
        return None
    best = None
    for edge in resonant_ibpa_rad(space_chord, stagger_rad, mach, reduced_frequency):
        r = int(np.round((edge - beta_rad) / (2 * np.pi)))
        dist = float(np.degrees(abs(beta_rad + 2 * np.pi * r - edge)))
        if best is None or dist < best[2]:
            best = (r, float(edge - 2 * np.pi * r), dist)
    return best


def row_cut_on(row: BladeRow, omega_row, m):
    r"""Eq. (14): is the acoustic mode at (omega, m) cut on, judged in row's frame?

    Parameters
    ----------
    row : BladeRow
        The row whose frame is used (:math:`M_x = M\cos\xi`, :math:`M_y = M\sin\xi`).
    omega_row : float or array
        Real frequency in that row's frame, [a/c_ref] (= :math:`\omega/a`).
    m : float or array
        Tangential wavenumber, [1/c_ref].

    Returns
    -------
    bool array
        True where the acoustic discriminant is positive (propagating waves).
    """
    disc = acoustic_discriminant(np.real(omega_row), m, row.mach_axial, row.mach_tangential_relative)
    return np.asarray(disc) > 0.0


@dataclass(frozen=True)
class WaveKinematics:
    r"""One tangential wavenumber (or an array of them) seen from every row.

    Arrays indexed by row have shape ``(n_rows,) + m.shape``; system-wide arrays
    have ``m.shape``.

    Attributes
    ----------
    reference_row : int
        Index j of the row whose reduced frequency was given.
    m : ndarray
        Tangential wavenumber, [1/c_ref].
    omega : ndarray, (n_rows, ...)
        Frequency in each row's frame, Eq. (10), [a/c_ref].
    reduced_frequency : ndarray, (n_rows, ...)
        Chord-based reduced frequency :math:`\omega_l c_l/V_l`, Eq. (11), [-].
    ibpa_deg : ndarray, (n_rows, ...)
        Raw phase :math:`\beta_l = m s_l` between neighbouring blades of row l, [deg].
    ibpa_reduced_deg : ndarray, (n_rows, ...)
        :math:`\beta_l` reduced to (-180, 180], Eq. (15), [deg].
    mode_index : ndarray of int, (n_rows, ...)
        r in :math:`m s_l = \beta_{l,\mathrm{red}} + 2\pi r`; r = 0 is the row's own
        mode at that IBPA.
    cut_on : ndarray of bool, (n_rows, ...)
        Eq. (14) in each row's frame (the same for every row of a uniform flow).
    omega_abs : ndarray
        Absolute-frame frequency :math:`\omega_l - m U_l`, [a/c_ref].
    k_down, k_up, k_vort : ndarray (complex)
        Axial wavenumbers of the downstream-running and upstream-running acoustic
        waves and of the convected vorticity wave, [1/c_ref], from
        :func:`rowcouple.flow.modes.axial_wavenumbers` in the reference row's frame.
    frame_mismatch : ndarray
        Largest :math:`|k|` difference between any row's frame and the reference
        frame, over the three waves, [1/c_ref]: rounding level for an exactly
        uniform flow, of order ``FLOW_TOLERANCE`` times ``|m|`` for a system whose
        rows agree only to that tolerance.
    """

    reference_row: int
    m: np.ndarray
    omega: np.ndarray
    reduced_frequency: np.ndarray
    ibpa_deg: np.ndarray
    ibpa_reduced_deg: np.ndarray
    mode_index: np.ndarray
    cut_on: np.ndarray
    omega_abs: np.ndarray
    k_down: np.ndarray
    k_up: np.ndarray
    k_vort: np.ndarray
    frame_mismatch: np.ndarray


def row_index(system, j, name="j"):
    """Validate a row index of ``system`` (an integer, 0 <= j < n), named ``name`` in errors.

    >>> from rowcouple.flow.configurations import configuration_I
    >>> row_index(configuration_I(), 5, "stator")
    Traceback (most recent call last):
    ...
    ValueError: stator must satisfy 0 <= stator <= 2 (a row of this 3-row system), got 5
    """
    return _checks.index(name, j, len(system))




def wave_kinematics(system: RowSystem, j: int, reduced_frequency_j, ibpa_deg_j=None, m=None):
    r"""Frequencies, IBPAs, cut-on and axial wavenumbers of a wave in every row.

    Row j vibrates (or is forced) at the real reduced frequency
    :math:`\lambda_j` with a tangential wavenumber m. Every other row sees the
    same m at its own frequency (Eq. (10)), reduced frequency (Eq. (11)) and
    blade-to-blade phase (Eq. (15)); Eq. (14) decides whether the acoustic
    waves propagate.

    Parameters
    ----------
    system : RowSystem
        The blade rows.
    j : int
        Index of the reference row (0 = most upstream).
    reduced_frequency_j : float or array
        Real reduced frequency :math:`\lambda_j = \omega_j c_j / V_j` of row j, [-];
        broadcast against m.
    ibpa_deg_j : float or array, optional
        Interblade phase angle of row j, [deg]; sets :math:`m = \beta_j / s_j`
        after reduction to (-180, 180] (:func:`reduce_ibpa_deg`), so the wave is
        always the r = 0 mode of row j and β_j + 360° is the same wave.
    m : float or array, optional
        Tangential wavenumber, [1/c_ref]. Give exactly one of ``ibpa_deg_j`` and ``m``.

    Returns
    -------
    WaveKinematics

    Raises
    ------
    ValueError
        For a bad row index, non-finite input, or not exactly one of
        ``ibpa_deg_j`` and ``m``.
    RuntimeError
        If, for an exactly uniform flow, the axial wavenumbers from two frames
        disagree (that would be a bookkeeping error, not a user error).

    Examples
    --------
    >>> from rowcouple.flow.configurations import configuration_I
    >>> kin = wave_kinematics(configuration_I(), 1, 1.0, ibpa_deg_j=[-25.0, 0.0, 150.0])
    >>> kin.cut_on[1].tolist()
    [False, True, False]
    """
    j = row_index(system, j)
    if (ibpa_deg_j is None) == (m is None):
        raise ValueError("give exactly one of ibpa_deg_j and m")
    ref = system[j]
    if m is None:
        # the one reducer (Eq. (15)): beta and beta + 360 deg are the same wave
        beta_j, _ = _reduce_phase(_checks.phase_array("ibpa_deg_j", ibpa_deg_j), 180.0)
        m = np.radians(beta_j) / ref.spacing
    else:
        m = _checks.finite_array("m", m)
        # each row's phase m s must stay reducible (rowcouple.base.checks.phase_array)
        limit = _checks.MAX_PHASE_TURNS * 2.0 * np.pi / max(row.spacing for row in system)
        if m.size and float(np.max(np.abs(m))) > limit:
            worst = float(np.max(np.abs(m)))
            raise DomainError(f"m = {worst:.6g} exceeds the supported magnitude {limit:.6g} [1/chord]: "
                              f"its phase across a blade pitch would exceed {_checks.MAX_PHASE_TURNS:g} turns",
                              parameter="m", value=worst, limit=limit)
    lam_j = _checks.finite_array("reduced_frequency_j", reduced_frequency_j)
    m, lam_j = np.broadcast_arrays(m, lam_j)
    m = m.copy()

    omega_j = lam_j * ref.relative_speed / ref.chord
    omega = np.stack([row_frequency(omega_j, m, ref.blade_mach, row.blade_mach) for row in system])
    lam = np.stack([
        row_reduced_frequency(lam_j, m, ref.relative_speed, ref.chord, ref.blade_mach,
                              row.relative_speed, row.chord, row.blade_mach)
        for row in system
    ])
    beta = np.degrees(np.stack([m * row.spacing for row in system]))
    beta_red, r = reduce_ibpa_deg(beta)
    cut_on = np.stack([row_cut_on(row, omega[l], m) for l, row in enumerate(system)])

    # Axial wavenumbers from every row's own frame; they must coincide.
    waves = np.stack([
        np.stack(axial_wavenumbers(omega[l], m, row.mach_axial, row.mach_tangential_relative)[:3])
        for l, row in enumerate(system)
    ])  # (n_rows, 3, ...)
    k_down, k_up, k_vort = waves[j]
    mismatch = np.max(np.abs(waves - waves[j]), axis=(0, 1))
    if system.flow_nonuniformity <= EXACT_FLOW:
        one_minus = 1.0 - system.mach_axial**2
        # sqrt(rounding) allowance: at an exact resonance R_s^2 ~ 1e-16 either side.
        tol = 1e-6 * (1.0 + np.abs(omega_j) + np.abs(m)) / one_minus
        if np.any(mismatch > tol):
            raise RuntimeError("axial wavenumbers differ between row frames; Eq. (10) bookkeeping is broken")

    return WaveKinematics(
        reference_row=j,
        m=m,
        omega=omega,
        reduced_frequency=lam,
        ibpa_deg=beta,
        ibpa_reduced_deg=beta_red,
        mode_index=r,
        cut_on=cut_on,
        omega_abs=omega_j - m * ref.blade_mach,
        k_down=k_down,
        k_up=k_up,
        k_vort=k_vort,
        frame_mismatch=mismatch,
    )


def _row_label(system, l):
    name = system[l].name
    return f"row {l} ({name!r})" if name else f"row {l}"


def check_wave(system: RowSystem, kin: WaveKinematics, ibpa_deg_j=None, *, allow_large=False):
    r"""Refuse a wave that no row's isolated cascade can take, naming the row.

    Called by :func:`rowcouple.coupling.system.couple` (one wave, scalar m) and by
    :func:`rowcouple.coupling.sweep.couple_sweep` (an array of waves, checked in order; the
    first wave that fails raises) before any cascade is built:

    * a row whose own reduced frequency (Eq. (11), which grows with ``|m|``) exceeds
      :data:`rowcouple.base.domain.MAX_REDUCED_FREQUENCY` raises
      :class:`~rowcouple.base.errors.DomainError`, unless ``allow_large`` (a work
      limit, lifted as in :mod:`rowcouple.base.domain`);
    * a row whose mode lies within :data:`RESONANCE_TOL_DEG` of its cut-on
      boundary raises :class:`~rowcouple.base.errors.ResonanceError` with the row,
      the mode r and the boundary. The reference row is checked first, so the
      error is stated in the IBPA the caller gave (``ibpa_deg_j``, a float or
      one per wave).

    Examples
    --------
    >>> from rowcouple.flow.configurations import configuration_I
    >>> system = configuration_I()
    >>> b1, _ = cut_on_window_deg(system[1], 1.0)
    >>> kin = wave_kinematics(system, 1, 1.0, ibpa_deg_j=b1)
    >>> try:
    ...     check_wave(system, kin, b1)
    ... except ResonanceError as exc:
    ...     print(exc.row, exc.r, round(exc.boundary_deg, 2))
    rotor 0 -20.34
    """
    n = len(system)
    lam = np.real(np.asarray(kin.reduced_frequency).reshape(n, -1))
    ms = np.ravel(kin.m)
    red = np.asarray(kin.ibpa_reduced_deg).reshape(n, -1)
    given = None if ibpa_deg_j is None else np.broadcast_to(np.asarray(ibpa_deg_j, float), ms.shape)
    order = [kin.reference_row] + [l for l in range(n) if l != kin.reference_row]
    bad = np.abs(lam) > MAX_REDUCED_FREQUENCY
    if allow_large:
        bad = np.zeros_like(bad)
    for k in range(ms.size):
        _check_one(system, order, lam[:, k], float(ms[k]), red[:, k],
                   None if given is None else float(given[k]), bool(bad[:, k].any()))


def _check_one(system, order, lam, m, beta_red_deg, ibpa_deg_j, beyond):
    """:func:`check_wave` for one wave: ``lam``, ``beta_red_deg`` per row, ``order`` of the rows."""
    j = order[0]
    if beyond:
        for l in order:
            if abs(lam[l]) > MAX_REDUCED_FREQUENCY:
                raise DomainError(
                    f"{_row_label(system, l)} would see reduced_frequency = {lam[l]:.6g} (Eq. (11) with "
                    f"m = {m:.6g}), beyond the supported maximum {MAX_REDUCED_FREQUENCY:g}: the cascade "
                    f"work grows with it; lower the reduced frequency or |m| (the IBPA){OVERRIDE_HINT}",
                    parameter="m" if ibpa_deg_j is None else "ibpa_deg", value=float(lam[l]),
                    limit=MAX_REDUCED_FREQUENCY)
    for l in order:
        row = system[l]
        beta_l = math.radians(float(beta_red_deg[l]))
        hit = resonance(row.spacing / row.chord, row.stagger, row.mach, float(lam[l]), beta_l)
        if hit is None or hit[2] >= RESONANCE_TOL_DEG:
            continue
        r, edge, dist = hit
        given = (f"ibpa_deg = {float(ibpa_deg_j)!r} of row {j}" if ibpa_deg_j is not None
                 else f"m = {m!r}")
        raise ResonanceError(
            f"{given} puts {_row_label(system, l)} (its IBPA {math.degrees(beta_l):.9g} deg) on the "
            f"acoustic resonance of mode r = {r} (cut-on boundary at {math.degrees(edge):.9g} deg, "
            f"{dist:.2g} deg away); the linear theory is singular there: move the IBPA by more "
            f"than {RESONANCE_TOL_DEG:g} deg",
            row=row.name or l, ibpa_deg=float(ibpa_deg_j) if ibpa_deg_j is not None else None, r=r,
            boundary_deg=math.degrees(edge), distance_deg=dist)
