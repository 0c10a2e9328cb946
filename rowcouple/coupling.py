r"""Coupled blade rows: the n-row wave system, Eqs. (16)–(22).

Each row scatters the waves that reach it into outgoing waves and adds what its
own motion (or an imposed gust) generates; outgoing waves of one row are
incoming to its neighbour. Solving that linear system gives the influence
coefficients :math:`C_{kj}` (moment on row k per unit torsion of row j) and
:math:`(CG)_{kj}` (moment on row k per unit gust upwash on row j).

Global wave amplitudes (one definition for every row)
------------------------------------------------------
One tangential wavenumber m travels through the system at one absolute
frequency :math:`\omega_a` (:mod:`rowcouple.kinematics`). With a = ρ = 1 and
one global origin (x = 0, y = 0, t = 0 in the absolute frame) each wave is

* :math:`A^\pm`: acoustic pressure :math:`A^\pm e^{i(\omega_a t + k^\pm x + m y)}`
  over :math:`\rho a^2`, :math:`k^+` downstream-running, :math:`k^-` upstream-running;
* :math:`G`: vorticity wave whose velocity is
  :math:`G\,\hat e_\perp e^{i(\omega_a t + k_v x + m y)}` over a, with
  :math:`\hat e_\perp = (-m, k_v)/\sqrt{k_v^2 + m^2}` (perpendicular to its wavevector).

Because the amplitudes carry one global phase origin, a wave needs no transfer
factor across a gap: the gap lengths enter only through the phase of each row's
own reference point.

From a row's own (LINSUB) normalisation
---------------------------------------
Row l's coefficients (:mod:`rowcouple.cascade`) are in its own frame, per its own
:math:`\rho V_l^2` and :math:`V_l = M_l`, referred to its reference blade's
leading edge at :math:`(x_l, y_l)` (``y_l`` the tangential clocking). With
:math:`\varphi = k x_l + m y_l` for the wave's own k:

* incident acoustic wave: local amplitude :math:`= A\,e^{i\varphi}/M_l^2`;
  outgoing: :math:`A = M_l^2\,e^{-i\varphi}\times` local;
* incident gust: its local upwash (normal to row l's chord, over :math:`V_l`) is
  :math:`G\,(\hat e_\perp\cdot\mathbf n_l)\,e^{i\varphi_v}/M_l`,
  :math:`\mathbf n_l = (-\sin\xi_l, \cos\xi_l)`;
* shed wake: the sheets of strength :math:`W V_l e^{-i\lambda_l z}` of all blades
  (phase nβ) form the vorticity wave :math:`\omega_z = i\kappa G e^{i(k_v x+my)}`,
  :math:`\kappa = |(k_v, m)|`, so :math:`G = W M_l e^{-i\varphi_v}/(i\kappa s_l\cos\xi_l)`.

Referring a row's waves to another point (variants)
----------------------------------------------------
The local amplitude of a wave :math:`e^{i(kx + my)}` at a point
:math:`(x_r, y_r)` is its global amplitude times :math:`e^{i(kx_r + my_r)}`, so
the local amplitudes of one wave at two points differ by
:math:`e^{i(k\Delta x + m\Delta y)}`. Taking a row's coefficient for a slot as
referred to the reference blade's trailing edge,
:math:`(x_l + c_l\cos\xi_l,\; y_l + c_l\sin\xi_l)`, instead of its leading
edge therefore multiplies the conversion above by

.. math:: e^{\pm i(k\,c_l\cos\xi_l + m\,c_l\sin\xi_l)}

(``+`` for an incident wave, ``-`` for an outgoing one, with that wave's own k):
:math:`\varphi` is evaluated at the trailing edge. Only these per-row phase
factors change; the isolated coefficients (cached) are the same.
``variant`` (:mod:`rowcouple.variants`) chooses the point for each of the six
slots. The default ``"faithful"`` refers every slot to the leading edge, where
the cascade solver computes them; any other choice is *inconsistent* with the
solver and is offered only to reconstruct what a program with that slip
would print (``"paper"``: both A+ slots at the trailing edge). On the 60°
staggered rotor the tangential offset :math:`c\sin\xi = 0.87c` carries most of
that phase: :math:`m\,c\sin\xi = \beta\,\sigma\sin\xi`, 109° at
:math:`\beta = 90°` (configuration I, σ = 1.4), against :math:`k^+ c\cos\xi =
-8°` there.

A row whose frame frequency is negative (possible through Eq. (10)) is solved
at :math:`(-\lambda, -\beta)` and conjugated: the flow equations are real.

The paper's model keeps one m and neglects decaying acoustic waves (then the
acoustic coupling vanishes below resonance, and AC = NC); ``include_decaying``
keeps the cut-off acoustic waves of the same m as well. The vorticity wave is
never cut off.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import scipy.linalg

from . import _checks
from .cascade import FlatPlateCascade
from .kinematics import check_wave, reduce_ibpa_deg, wave_kinematics
from .rows import RowSystem
from .variants import resolve_variant

__all__ = ["isolated_row_coefficients", "CoupledSystem", "couple"]

# Local coefficient table: rows (moment about EA, up wave, down wave, wake),
# columns (torsion about EA, gust, incident downstream-running wave,
# incident upstream-running wave).
_EXC = ("pitch", "gust", "acoustic_down", "acoustic_up")


@lru_cache(maxsize=4096)
def isolated_row_coefficients(space_chord, stagger_deg, mach, reduced_frequency, m_times_s,
                              elastic_axis, n_points=None):
    """Isolated-row coefficients for the mode with phase ``m s`` [rad] between blades.

    Returns a (4, 4) complex array: rows (moment about the elastic axis per
    ρV²c², scattered upstream wave, scattered downstream wave, shed wake),
    columns (unit torsion about the elastic axis, unit gust, unit incident
    downstream-running wave, unit incident upstream-running wave) in the
    cascade's own normalisation (:mod:`rowcouple.cascade`). The acoustic
    quantities are those of the mode whose tangential wavenumber is
    ``m_times_s / s`` (any mode index, cut on or off).

    Cached: the result does not depend on the row's axial position, so gap
    sweeps reuse it.
    """
    if reduced_frequency < 0:
        return np.conj(isolated_row_coefficients(space_chord, stagger_deg, mach, -reduced_frequency,
                                                 -m_times_s, elastic_axis, n_points))
    beta_hat, r = reduce_ibpa_deg(np.degrees(m_times_s))
    r = int(r)
    cas = FlatPlateCascade(space_chord, stagger_deg, mach, reduced_frequency, float(beta_hat),
                           n_points=n_points)
    w = np.column_stack([cas.upwash(e, axis=elastic_axis, r=r) for e in _EXC])
    coeffs = cas.solve_upwash(w)
    out = np.empty((4, 4), complex)
    out[0] = cas.loads(coeffs, elastic_axis)[1]
    out[3], out[1], out[2] = cas.waves(coeffs, r)
    out.setflags(write=False)
    return out


@dataclass(frozen=True)
class RowScattering:
    """One row's behaviour in global wave amplitudes (order A+, A-, G).

    ``scatter[o, i]``: outgoing wave o per unit incoming wave i, the incident
    wave itself included in the transmitted entries (so T and G_G are
    ``1 + scattered``); ``motion``/``gust``: outgoing waves per unit torsion /
    unit local gust upwash (scattered only); ``moment_in``: moment on the row
    per unit incoming wave; ``moment_motion``/``moment_gust``: the isolated
    row's own moment coefficients.
    """

    scatter: np.ndarray
    motion: np.ndarray
    gust: np.ndarray
    moment_in: np.ndarray
    moment_motion: complex
    moment_gust: complex


def _reference_phase(row, k, m, y0, point):
    """exp(i(k x_r + m y_r)) at the reference blade's leading ("LE") or trailing ("TE") edge."""
    if point == "LE":
        return np.exp(1j * (k * row.le_x + m * y0))
    return np.exp(1j * (k * (row.le_x + row.chord * np.cos(row.stagger))
                        + m * (y0 + row.chord * np.sin(row.stagger))))


def _row_scattering(row, lam, m, k_down, k_up, k_vort, y0, acoustic, n_points, variant=None):
    loc = isolated_row_coefficients(row.spacing / row.chord, row.stagger_deg, row.mach, float(lam),
                                    float(m * row.spacing), row.elastic_axis, n_points)
    M = row.mach
    xi = row.stagger
    kappa = np.hypot(k_vort.real, m)
    e_n = (m * np.sin(xi) + k_vort * np.cos(xi)) / kappa
    v = resolve_variant(variant)
    ph_d, ph_u, ph_v = (_reference_phase(row, k, m, y0, p)
                        for k, p in ((k_down, v.in_down), (k_up, v.in_up), (k_vort, v.in_gust)))
    ph_d_out, ph_u_out, ph_v_out = (_reference_phase(row, k, m, y0, p)
                                    for k, p in ((k_down, v.out_down), (k_up, v.out_up), (k_vort, v.out_wake)))
    a = 1.0 if acoustic else 0.0
    # global incoming (A+, A-, G) -> local excitation amplitudes (cols 2, 3, 1 of loc)
    to_local = np.array([a * ph_d / M**2, a * ph_u / M**2, e_n * ph_v / M])
    # local outgoing (up, down, wake) -> global (A+, A-, G)
    out_down = a * M**2 / ph_d_out
    out_up = a * M**2 / ph_u_out
    out_wake = M / (1j * kappa * row.spacing * np.cos(xi) * ph_v_out)

    def to_global(col):
        return np.array([out_down * col[2], out_up * col[1], out_wake * col[3]])

    scatter = np.column_stack([to_global(loc[:, 2]) * to_local[0],
                               to_global(loc[:, 3]) * to_local[1],
                               to_global(loc[:, 1]) * to_local[2]])
    scatter = scatter + np.diag([a, a, 1.0])
    moment_in = np.array([loc[0, 2] * to_local[0], loc[0, 3] * to_local[1], loc[0, 1] * to_local[2]])
    return RowScattering(scatter, to_global(loc[:, 0]), to_global(loc[:, 1]), moment_in,
                         complex(loc[0, 0]), complex(loc[0, 1]))


@dataclass(frozen=True)
class CoupledSystem:
    r"""Solution of the n-row wave system for one tangential wavenumber.

    Attributes
    ----------
    C : (n, n) complex
        :math:`C_{kj}`, moment on row k over :math:`\rho V_k^2 c_k^2` per unit
        torsion of row j about its elastic axis, Eq. (3).
    CG : (n, n) complex
        :math:`(CG)_{kj}`, moment on row k per unit gust upwash :math:`w_j/V_j`
        (normal to row j's chord, LINSUB normalisation) imposed on row j. The
        source is what row j scatters from the gust; the imposed gust itself is
        not passed on to the rows behind j (in the paper's uses it has another
        tangential wavenumber than the coupling wave: a rotor wake harmonic).
    C_isolated, CG_isolated : (n,) complex
        Each row's isolated coefficients (:math:`\hat C` of Eq. (24)).
    incoming : (n, 3, 2n) complex
        Incoming global waves (A+, A-, G) at each row for each source
        (columns: torsion of rows 0..n-1, then gusts on rows 0..n-1).
    leaving_upstream, leaving_downstream : (2n,) and (2, 2n) complex
        Waves leaving the system: A- upstream of row 0; A+ and G downstream.
    kinematics : WaveKinematics
    """

    C: np.ndarray
    CG: np.ndarray
    C_isolated: np.ndarray
    CG_isolated: np.ndarray
    incoming: np.ndarray
    leaving_upstream: np.ndarray
    leaving_downstream: np.ndarray
    kinematics: object
    rows: tuple


def couple(system: RowSystem, j: int, reduced_frequency, ibpa_deg=None, m=None, *,
           include_decaying=False, tangential_offsets=None, n_points=None,
           variant="faithful") -> CoupledSystem:
    r"""Influence coefficients of a row system for one wave, Eqs. (16)–(22).

    Parameters
    ----------
    system : RowSystem
        Rows, upstream first.
    j : int
        Reference row whose real reduced frequency (and IBPA) is given.
    reduced_frequency : float
        :math:`\mathrm{Re}(\bar\omega_j)`, chord based, [-].
    ibpa_deg : float, optional
        IBPA of row j [deg]; sets :math:`m = \beta_j/s_j`. Or give ``m``.
    m : float, optional
        Tangential wavenumber [1/c_ref].
    include_decaying : bool
        Keep cut-off acoustic waves of the same m (default: the paper's model,
        which drops them).
    tangential_offsets : sequence of float, optional
        Tangential position of each row's reference blade at t = 0 [c_ref].
    n_points : int, optional
        Collocation points for the isolated rows.
    variant : str or Variant, optional
        Reference point of each wave slot (:mod:`rowcouple.variants`):
        ``"faithful"`` (default, every wave at the leading edge, as the cascade
        solver refers them) or ``"paper"`` (the labelled reconstruction of the
        paper's program: A+ at the trailing edge), or any
        :class:`~rowcouple.variants.Variant`.

    Returns
    -------
    CoupledSystem
    """
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    n = len(system)
    if (ibpa_deg is None) == (m is None):
        raise ValueError("give exactly one of ibpa_deg and m")
    variant = resolve_variant(variant)
    kin = wave_kinematics(system, j, reduced_frequency, ibpa_deg_j=ibpa_deg, m=m)
    if kin.m.ndim:
        if kin.m.size != 1:
            raise ValueError("couple() takes one wave at a time; loop over ibpa_deg")
    check_wave(system, kin, ibpa_deg)  # names the row on a resonance or beyond the domain
    mm = float(kin.m.reshape(-1)[0])
    y0 = np.zeros(n) if tangential_offsets is None else _checks.finite_array(
        "tangential_offsets", tangential_offsets)
    if y0.shape != (n,):
        raise ValueError(f"tangential_offsets must have one entry per row ({n}), got shape {y0.shape}")
    cut_on = bool(np.all(kin.cut_on))
    acoustic = cut_on or include_decaying
    kd, ku, kv = (complex(np.ravel(k)[0]) for k in (kin.k_down, kin.k_up, kin.k_vort))
    rows = tuple(
        _row_scattering(row, np.ravel(kin.reduced_frequency[l])[0], mm, kd, ku, kv, y0[l], acoustic,
                        n_points, variant)
        for l, row in enumerate(system)
    )
    return _solve(rows, kin)


def _solve(rows, kin) -> CoupledSystem:
    n = len(rows)
    # unknowns: incoming (A+, A-, G) of every row; x[3l + w]
    T = np.zeros((3 * n, 3 * n), complex)
    src = np.zeros((3 * n, 2 * n), complex)
    for l, rs in enumerate(rows):
        if l + 1 < n:  # A+ and G leaving row l enter row l+1
            for w in (0, 2):
                T[3 * (l + 1) + w, 3 * l:3 * l + 3] = rs.scatter[w]
                src[3 * (l + 1) + w, l] = rs.motion[w]
                src[3 * (l + 1) + w, n + l] = rs.gust[w]
        if l > 0:  # A- leaving row l enters row l-1
            T[3 * (l - 1) + 1, 3 * l:3 * l + 3] = rs.scatter[1]
            src[3 * (l - 1) + 1, l] = rs.motion[1]
            src[3 * (l - 1) + 1, n + l] = rs.gust[1]
    if not np.any(T[1::3]):
        # no acoustic waves kept: waves only run downstream and I - T is unit lower
        # triangular; forward substitution keeps the upstream rows exactly unaffected
        x = scipy.linalg.solve_triangular(np.eye(3 * n) - T, src, lower=True, unit_diagonal=True)
    else:
        x = np.linalg.solve(np.eye(3 * n) - T, src)
    inc = x.reshape(n, 3, 2 * n)
    moments = np.array([rs.moment_in @ inc[l] for l, rs in enumerate(rows)])
    iso_C = np.array([rs.moment_motion for rs in rows])
    iso_CG = np.array([rs.moment_gust for rs in rows])
    C = moments[:, :n] + np.diag(iso_C)
    CG = moments[:, n:] + np.diag(iso_CG)
    first, last = rows[0], rows[-1]
    src_first = np.concatenate([np.eye(1, n, 0)[0] * first.motion[1], np.eye(1, n, 0)[0] * first.gust[1]])
    up = first.scatter[1] @ inc[0] + src_first
    src_last = np.zeros((2, 2 * n), complex)
    src_last[:, n - 1] = last.motion[[0, 2]]
    src_last[:, 2 * n - 1] = last.gust[[0, 2]]
    down = last.scatter[[0, 2]] @ inc[-1] + src_last
    return CoupledSystem(C, CG, iso_C, iso_CG, inc, up, down, kin, rows)
