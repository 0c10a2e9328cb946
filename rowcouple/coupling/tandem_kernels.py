r"""The kernels of the direct two-row solve (:mod:`rowcouple.coupling.tandem`): force sheets, mode sums.

Two rows of flat plates of the same chord (c = 1), stagger ξ and relative Mach
number M, both at rest, row B a gap g downstream of row A (the set-up of
:mod:`rowcouple.coupling.tandem`). This module derives and evaluates what one
row's loading induces on the other: the field of a force sheet, its mode sum
over a row (acoustic and convected parts), their convergence, and the exact
transform of the loading basis; :mod:`rowcouple.coupling.tandem` assembles
and solves the two rows with them.

Conventions are those of :mod:`rowcouple.isolated.cascade` (time factor
:math:`e^{i\omega t}`, λ = ωc/V, x axial downstream, y tangential, stream
:math:`(\cos\xi, \sin\xi)` in units of V, loading f = pressure below minus
above, lengths by c, pressures by ρV²).

1. Force sheet and its field
----------------------------
A blade acts on the fluid with the force :math:`-f\,\mathbf n` per unit area
of its chord, :math:`\mathbf n = (-\sin\xi, \cos\xi)`. The linearised Euler
equations with a body force :math:`\mathbf F\,\delta(\mathbf x - \mathbf x_0)`,

.. math:: \frac{D\mathbf u}{Dt} + \nabla p = \mathbf F\delta,\qquad
          M^2\frac{Dp}{Dt} + \nabla\cdot\mathbf u = 0,\qquad
          \frac{D}{Dt} = i\lambda + \cos\xi\,\partial_x + \sin\xi\,\partial_y,

Fourier transformed, :math:`e^{i(kx + my)}`, with :math:`\Omega = \lambda + K`,
:math:`K = k\cos\xi + m\sin\xi` and :math:`L = -k\sin\xi + m\cos\xi` the
wavenumber components along and normal to the chord, give for a unit force
along n the normal velocity

.. math:: \hat w = \frac{1}{i\Omega}\Bigl(1 - \frac{L^2}{D}\Bigr),\qquad
          D = k^2 + m^2 - M^2\Omega^2 = (1 - M_x^2)(k - k^+)(k - k^-),

:math:`M_x = M\cos\xi`, :math:`k^\pm` the downstream and upstream acoustic roots
of :mod:`rowcouple.flow.modes` (its causal branch of :math:`R_s`, so
:math:`(1 - M_x^2)(k^+ - k^-) = -2R_s`).

2. A row of them: Bloch sum and residues
-----------------------------------------
A row of pitch s whose blades carry the phase :math:`e^{i\mu n s}` (blade n at
:math:`y = ns`) is, by Poisson summation, the mode sum
:math:`\sum_n e^{i\mu ns}\delta(y - ns) = \frac1s\sum_p e^{i m_p y}`,
:math:`m_p = \mu + 2\pi p/s`. The k integral is closed by residues on the causal
side (ω → ω − iε moves :math:`k^+` and the convected pole
:math:`k_v = -(\lambda + m\sin\xi)/\cos\xi` up, :math:`k^-` down). For a
receiving point at :math:`(\Delta x, \Delta y)` from the source:

.. math::
    \mathcal K(\Delta x, \Delta y) = \frac1s\sum_p e^{i m_p\Delta y}\times
    \begin{cases}
      A^+_p e^{ik^+_p\Delta x} + V_p e^{ik_{v,p}\Delta x} & \Delta x > 0\\
      A^-_p e^{ik^-_p\Delta x} & \Delta x < 0
    \end{cases}

with the acoustic residues :math:`A = L^2/(2R_s\Omega)` (each root's own K, L,
Ω) and the convected (vortical) residue at Ω = 0, where :math:`K = -\lambda`,

.. math:: V_p = \frac{\lambda^2}{\cos\xi\,(\lambda^2 + L_{v,p}^2)}
              = \frac{\lambda^2\cos\xi}{(m_p + \lambda\sin\xi)^2 + \lambda^2\cos^2\xi}.

Downstream of a source: downstream-running acoustic waves and the convected
vorticity; upstream: upstream-running acoustic waves only. On the chord line
(Δy = Δx tan ξ) this is the isolated cascade kernel of :mod:`rowcouple.isolated.cascade`
(tested against :meth:`FlatPlateCascade.kernel`).

3. Convergence of the cross-kernel
----------------------------------
Between the rows :math:`|\Delta x| \ge g > 0`. A cut-off acoustic term falls
like :math:`e^{-|\mathrm{Im}\,k_p| g}`, :math:`|\mathrm{Im}\,k_p| \to
|m_p|\sqrt{1 - M^2}/(1 - M_x^2)`: exponential in p. The sum is truncated where
:math:`|A_p|\,e^{-|\mathrm{Im}\,k_p| g}/s` falls below ``tol`` for every
further p (the bound of each term over both chords; :func:`acoustic_modes`).

The convected terms do not decay with distance (:math:`k_v` is real) and
:math:`V_p \sim 1/p^2`: the mode sum converges only algebraically (its tail
beyond ``|p| > P`` is bounded by :math:`\lambda^2\cos\xi\,s/(2\pi^2 (P - P_0))`,
:func:`vortical_tail_bound`). It does not need truncating: along the blade,
:math:`k_v\Delta x + m_p\Delta y = -\lambda\Delta x/\cos\xi + m_p\eta`,
:math:`\eta = \Delta y - \Delta x\tan\xi` (the same for every pair of chord
points), and Poisson summation of the Lorentzian back over the blades gives

.. math:: \frac1s\sum_p V_p e^{i m_p\eta} = \frac\lambda2\sum_n e^{i\mu ns}
          e^{-\lambda\cos\xi|\eta - ns| - i\lambda\sin\xi(\eta - ns)},

two geometric series (:func:`vortical_sum`): the wake sheet of each blade, its
normal velocity decaying as :math:`e^{-\lambda\cos\xi|\eta - ns|}` away from the
sheet. At η = 0 it is the cascade's ν. The same form follows from Biot–Savart
(the convected part is pressure free): a sheet of strength
:math:`\propto e^{-i\lambda\zeta}` along the stream induces a normal velocity
:math:`\propto e^{-\lambda d_\perp}e^{-i\lambda\zeta}`, continuous across it,
and the point at tangential distance :math:`\eta - ns` from sheet n is
:math:`d_\perp = |\eta - ns|\cos\xi` from it and :math:`(\eta - ns)\sin\xi`
along it. The convected upwash on row B is therefore exactly
:math:`e^{-i\lambda z}` times a constant: rank one.

4. Loading basis and the cross matrices
---------------------------------------
Each row's loading is :math:`f = \cot(\theta/2)\sum_{n<N} c_n\cos n\theta`,
:math:`z = (1 - \cos\theta)/2`, collocated at :math:`\theta_i = (2i-1)\pi/2N`
(the cascade's basis and points). Every term of the cross-kernel is
:math:`e^{iK(z_i - z_0)}` along the two parallel chords, so the integral over
the source chord is the exact transform

.. math:: \tilde f(K) = \int_0^1 f e^{-iKz}dz = \frac\pi2 e^{-iK/2}\sum_n c_n
   \bigl[i^nJ_n + \tfrac12 i^{n+1}J_{n+1} + \tfrac12 i^{|n-1|}J_{|n-1|}\bigr](K/2)

(from :math:`\int_0^\pi\cos n\theta\,e^{ix\cos\theta}d\theta = \pi i^nJ_n(x)`),
evaluated with exponentially scaled Bessel functions so that no factor
overflows for the strongly decaying modes.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.special

from rowcouple.base import checks as _checks
from rowcouple.flow.modes import axial_wavenumbers, branch_root

__all__ = ["acoustic_modes", "vortical_sum", "vortical_mode_sum", "vortical_tail_bound", "loading_transform",
           "cross_kernel"]

#: Most modes an acoustic cross sum may take before the gap is refused as too small.
_MAX_MODES = 20000


# ---------------------------------------------------------------------------
# modal quantities
# ---------------------------------------------------------------------------

def _modal(m, lam, mach, xi):
    """Axial roots, chordwise/normal components and residues of modes m (array)."""
    m = np.asarray(m, dtype=float)
    cs, sn = math.cos(xi), math.sin(xi)
    kd, ku, kv, cut_on = axial_wavenumbers(lam * mach, m, mach * cs, mach * sn)
    rs, _ = branch_root(lam * mach, m, mach * cs, mach * sn)
    out = {"m": m, "cut_on": cut_on, "rs": rs, "k_vort": kv}
    for side, k in (("down", kd), ("up", ku)):
        K = cs * k + sn * m
        L = -sn * k + cs * m
        om = lam + K
        with np.errstate(divide="ignore", invalid="ignore"):
            A = L * L / (2.0 * rs * om)
        out[side] = {"k": k, "K": K, "L": L, "A": A}
    return out


def acoustic_modes(base_m, step, lam, mach, stagger_deg, gap, side, prefactor, tol=1e-14):
    r"""Modes :math:`m_p = m_0 + p\,\Delta m` whose acoustic term matters across ``gap``.

    Keeps every p up to the point beyond which the bound
    :math:`|A_p|e^{-|\mathrm{Im}\,k_p| g}\cdot\mathrm{prefactor}` stays below
    ``tol`` (checked on both sides of p = 0 over a run of eight further modes,
    with every cut-on mode included). Returns the modal dictionary of the kept
    modes (see :func:`_modal`), with ``"p"`` the kept indices.
    """
    xi = math.radians(stagger_deg)
    gap = _checks.positive("gap", gap)
    chunk = 64
    P = chunk
    while True:
        p = np.arange(-P, P + 1)
        d = _modal(base_m + p * step, lam, mach, xi)
        k = d[side]["k"]
        bound = np.abs(d[side]["A"]) * np.exp(-np.abs(k.imag) * gap) * prefactor
        bound = np.where(d["cut_on"], np.inf, bound)
        big = np.nonzero(bound > tol)[0]
        lo, hi = (big.min(), big.max()) if big.size else (P, P)
        if lo >= 8 and hi <= 2 * P - 8:
            keep = slice(lo, hi + 1)
            res = {"p": p[keep], "m": d["m"][keep], "cut_on": d["cut_on"][keep],
                   "rs": d["rs"][keep], "k_vort": d["k_vort"][keep],
                   "down": {a: b[keep] for a, b in d["down"].items()},
                   "up": {a: b[keep] for a, b in d["up"].items()}}
            return res
        P *= 2
        if P > _MAX_MODES:
            raise ValueError(f"gap = {gap!r} is too small for the acoustic mode sum to converge "
                             f"with {_MAX_MODES} modes; use a larger gap")


def vortical_sum(eta, space, phase, lam, stagger_deg):
    r"""Closed form of :math:`\frac1s\sum_p V_p e^{i m_p\eta}`, :math:`m_p = (\mathrm{phase} + 2\pi p)/s`.

    .. math:: \frac\lambda2\sum_n e^{in\,\mathrm{phase}}\,
              e^{-\lambda\cos\xi|\eta - ns| - i\lambda\sin\xi(\eta - ns)}

    summed as two geometric series about the nearest blade :math:`n_0 = \lfloor\eta/s\rfloor`.
    """
    xi = math.radians(stagger_deg)
    e = lam * np.exp(1j * xi)            # lam (cos xi + i sin xi)
    n0 = math.floor(eta / space)
    t = eta / space - n0                 # in [0, 1)
    q1 = np.exp(-1j * phase - space * e)
    q2 = np.exp(1j * phase - space * np.conj(e))
    first = np.exp(1j * n0 * phase - space * e * t) / (1.0 - q1)
    second = np.exp(1j * (n0 + 1) * phase - space * np.conj(e) * (1.0 - t)) / (1.0 - q2)
    return 0.5 * lam * (first + second)


def vortical_mode_sum(eta, space, phase, lam, stagger_deg, P):
    """The same sum truncated to ``|p| <= P`` (for the convergence test)."""
    xi = math.radians(stagger_deg)
    p = np.arange(-P, P + 1)
    m = (phase + 2 * np.pi * p) / space
    V = lam * lam * math.cos(xi) / ((m + lam * math.sin(xi)) ** 2 + (lam * math.cos(xi)) ** 2)
    return complex(np.sum(V * np.exp(1j * m * eta)) / space)


def vortical_tail_bound(space, phase, lam, stagger_deg, P):
    r"""Bound on the part of :func:`vortical_mode_sum` beyond ``|p| > P``.

    For :math:`|m_p + \lambda\sin\xi| \ge 2\pi(|p| - P_0)/s`, with
    :math:`P_0 = 1 + (|\mathrm{phase}| + \lambda s)/2\pi`, the terms are below
    :math:`\lambda^2\cos\xi\,s^2/(4\pi^2(|p| - P_0)^2)` and the two tails sum to
    less than :math:`\lambda^2\cos\xi\,s/(2\pi^2(P - P_0))`.
    """
    xi = math.radians(stagger_deg)
    P0 = 1.0 + (abs(phase) + lam * space) / (2 * np.pi)
    if P <= P0:
        return np.inf
    return lam * lam * math.cos(xi) * space / (2 * np.pi ** 2 * (P - P0))


def loading_transform(K, n_points):
    r""":math:`\int_0^1 f e^{-iKz}dz` per coefficient, shape (len(K), N), and the scale.

    Returns ``(T, log_scale)`` with the true transform ``T * exp(log_scale)[:, None]``:
    the exponential growth :math:`e^{|\mathrm{Im} K|/2 + \mathrm{Im} K/2}` is kept apart
    so that a decaying mode can be combined with its own decay before exponentiating.
    """
    K = np.atleast_1d(np.asarray(K, dtype=complex))
    x = 0.5 * K
    p = np.arange(n_points + 1)
    J = scipy.special.jve(p[None, :], x[:, None]) * (1j ** p)[None, :]  # jv e^{-|Im x|}
    n = np.arange(n_points)
    T = J[:, n] + 0.5 * J[:, n + 1] + 0.5 * J[:, np.abs(n - 1)]
    T = 0.5 * np.pi * np.exp(-0.5j * K.real)[:, None] * T
    log_scale = np.abs(x.imag) + 0.5 * K.imag  # |e^{-iK/2}| = e^{Im K/2}
    return T, log_scale


def cross_kernel(z, dx0, dy0, modal, side, prefactor, n_points):
    r"""Matrix X[i, n]: acoustic upwash at chord points z of the receiver per basis n of the source.

    ``(dx0, dy0)`` is the receiver's leading edge relative to the source's; the
    modes in ``modal`` (from :func:`acoustic_modes`) are those of the source row
    that the receiver's component shares; ``prefactor`` is 1/s of the source.
    Each term is :math:`A e^{i(k\,dx_0 + m\,dy_0)}e^{iKz_i}\tilde f_n(K)`.
    """
    d = modal[side]
    T, log_scale = loading_transform(d["K"], n_points)
    expo = 1j * (d["k"] * dx0 + modal["m"] * dy0)[None, :] + 1j * np.multiply.outer(z, d["K"]) \
        + log_scale[None, :]
    return prefactor * (np.exp(expo) * d["A"][None, :]) @ T
