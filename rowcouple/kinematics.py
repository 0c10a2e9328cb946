r"""Wave kinematics across moving blade rows: Eqs. (10), (11), (14) and (15).

Conventions
-----------
Frames, units and the mean flow are those of :mod:`rowcouple.rows` (a = 1, lengths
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
cut on (Eq. (14)) when the acoustic discriminant of :mod:`rowcouple.modes`,
evaluated in row l's frame with :math:`M_x = M_l\cos\xi_l`,
:math:`M_y = M_l\sin\xi_l`, is positive. Because the flow is uniform this test,
like the axial wavenumbers, gives the same answer from every row's frame.
With these signs the configuration-I rotor at :math:`\lambda = 1` is cut on for
-20.3 deg < beta < 146.4 deg; under :math:`\exp i(\omega t - m y)` the window
would be mirrored.
"""

from __future__ import annotations

import operator
from dataclasses import dataclass

import numpy as np

from . import _checks
from .modes import acoustic_discriminant, axial_wavenumbers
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


def reduce_ibpa_deg(beta_deg):
    r"""Split :math:`\beta = m s` into the reduced IBPA and the mode index, Eq. (15).

    Parameters
    ----------
    beta_deg : float or array
        Raw blade-to-blade phase :math:`m s`, [deg].

    Returns
    -------
    reduced_deg : array
        :math:`\beta_\mathrm{red}` in (-180, 180], [deg].
    r : int array
        Mode index with :math:`m s = \beta_\mathrm{red} + 360 r` (in degrees).

    Examples
    --------
    >>> red, r = reduce_ibpa_deg([415.0, 180.0, -180.0])
    >>> red.tolist(), r.tolist()
    ([55.0, 180.0, 180.0], [1, 0, -1])
    """
    beta = np.asarray(beta_deg, dtype=float)
    # A tiny allowance keeps 180 deg (after a rad/deg round trip) in the r = 0 mode.
    r = np.ceil((beta - 180.0) / 360.0 - 1e-12).astype(int)
    return beta - 360.0 * r, r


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
        :func:`rowcouple.modes.axial_wavenumbers` in the reference row's frame.
    frame_mismatch : ndarray
        Largest :math:`|k|` difference between any row's frame and the reference
        frame, over the three waves, [1/c_ref]: rounding level for an exactly
        uniform flow, of order ``FLOW_TOLERANCE`` times |m| for a system whose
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


def _row_index(system, j):
    try:
        j = operator.index(j)
    except TypeError:
        raise ValueError(f"j must be an integer row index, got {j!r}") from None
    if not 0 <= j < len(system):
        raise ValueError(f"j must satisfy 0 <= j <= {len(system) - 1}, got {j}")
    return j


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
        (the r = 0 mode of row j when :math:`\beta_j` is in (-180, 180]).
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
    >>> from rowcouple.configurations import configuration_I
    >>> kin = wave_kinematics(configuration_I(), 1, 1.0, ibpa_deg_j=[-25.0, 0.0, 150.0])
    >>> kin.cut_on[1].tolist()
    [False, True, False]
    """
    j = _row_index(system, j)
    if (ibpa_deg_j is None) == (m is None):
        raise ValueError("give exactly one of ibpa_deg_j and m")
    ref = system[j]
    if m is None:
        m = np.radians(_checks.finite_array("ibpa_deg_j", ibpa_deg_j)) / ref.spacing
    else:
        m = _checks.finite_array("m", m)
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
