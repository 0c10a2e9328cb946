r"""The convected waves beyond the kept orders, summed in closed form (coupled-mode model).

The coupled-mode model (``couple(..., modes=K)``) carries the waves of a
truncated lattice. Its acoustic waves beyond the kept orders are cut off and
die out across a gap like :math:`e^{-|\mathrm{Im}\,k|g}`, but its convected
(vorticity) waves do not decay at all, and their coefficients fall only like
:math:`1/p^2`: truncated, the mode sum converges algebraically (K = 18 for 1e-3
on the direct two-row solve). This module adds what a row's wake sends to the
next row through every convected wave *not* kept, in closed form, as the direct
solve does (:func:`rowcouple.coupling.tandem.solve` with ``vortical="all"``;
sections 2–3 of :mod:`rowcouple.coupling.tandem_kernels`), so that only the
acoustic waves are truncated and the model converges exponentially in K.

Derivation
----------
Let row A shed, in one of its classes (reduced IBPA, frame frequency
:math:`\omega`), the local wake :math:`W` (LINSUB normalisation). In global
amplitudes (:mod:`rowcouple.coupling.system`) its vorticity wave of mode
:math:`m_p` is :math:`G_p = W M_A e^{-i\varphi^A_p}/(i\kappa_p s_A\cos\xi)`, and
row B, downstream in the same frame, sees it as the local gust upwash
:math:`G_p(\hat e_\perp\cdot\mathbf n)e^{i\varphi^B_p}/M_B`. Per unit W, mode p
therefore brings B the gust

.. math:: f_p = \frac{M_A}{M_B}\,\frac{\hat e_{\perp,p}\cdot\mathbf n}{i\kappa_p s_A\cos\xi}\,
          e^{i(k_{v,p}\Delta x + m_p\Delta y)},

:math:`(\Delta x, \Delta y)` from A's wake reference point to B's gust reference
point. Both rows convect the wave with the same relative stream :math:`V(\cos\xi,
\sin\xi)` (same frame, same flow), so with :math:`\nu = \omega/V = \lambda/c`:
:math:`k_{v,p} = -(\nu + m_p\sin\xi)/\cos\xi`, hence
:math:`\kappa_p(\hat e_\perp\cdot\mathbf n) = m_p\sin\xi + k_{v,p}\cos\xi = -\nu` and
:math:`\kappa_p^2\cos^2\xi = (m_p + \nu\sin\xi)^2 + \nu^2\cos^2\xi`. With
:math:`\eta = \Delta y - \Delta x\tan\xi` this is

.. math:: f_p = C_0\,V_p\,e^{im_p\eta},\qquad C_0 = \frac{M_A}{M_B}\frac{i}{\nu s_A}e^{-i\nu\Delta x/\cos\xi},
          \qquad V_p = \frac{\nu^2\cos\xi}{(m_p + \nu\sin\xi)^2 + \nu^2\cos^2\xi},

the convected residue of the direct solve. B turns mode p into its own class of
p; the modes of A's class that fall in one class of B lie on one lattice
:math:`m_q = \mu + 2\pi q/S'` (:math:`S' = S/\mathrm{lcm}(n_A, n_B)` for pitches
:math:`s_A = S/n_A`, :math:`s_B = S/n_B`), over which the Lorentzian sums in
closed form (:func:`~rowcouple.coupling.tandem_kernels.vortical_sum`, two
geometric series over the wake sheets):

.. math:: \sum_q f_q = C_0\,S'\,\frac{1}{S'}\sum_q V_q e^{im_q\eta}
          = C_0\,\frac{|\nu| S'}{2}\sum_n e^{in\mu S'}e^{-|\nu|\cos\xi\,|\eta - nS'|
            - i\nu\sin\xi\,(\eta - nS')}.

The remainder is that sum minus the kept modes' :math:`f_p` (which the wave
system already carries): :math:`R_{BA}`, the local gust on B in each of its
classes per unit wake of A in each of its classes. A gust drives a row through
its IBPA class only (the gust column of its isolated response), so B answers
the remainder exactly as it answers the kept gusts of that class.

In the wave system A's scattered wake is linear in its incoming waves and
sources, :math:`W_A = E_A x_A + e_A` (the scattered part of its outgoing G slot
over :math:`M_A/(i\kappa s_A\cos\xi)`), so the remainder adds to row B's
outgoing waves :math:`\Gamma_B R_{BA}(E_A x_A + e_A)` (:math:`\Gamma_B` B's gust
columns per class) and to its moment :math:`\hat C_{G,B}[R_{BA}(E_A x_A +
e_A)]_0`: new entries of the system of Eq. (22), from A's unknowns to the rows B
feeds (:func:`~rowcouple.coupling.mode_kernel.solve_mode_systems`, ``extra``).

Scope: the remainder is summed between *adjacent* rows of one frame with the
same stream (same frame speed, stagger and relative Mach number) and
commensurate pitches (ratio a fraction of denominator at most
:data:`MAX_PITCH_DENOMINATOR`): the direct two-row solve's set-up. Between rows of
different frames a convected wave arrives at its own frame frequency in each
row, the remainder modes would each need their own isolated response, and the
mode sum is left truncated.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from .tandem_kernels import vortical_sum

__all__ = ["VORTICAL", "MAX_PITCH_DENOMINATOR", "summed_pairs", "remainder_couplings", "remainder_terms"]

#: The choices of ``couple(..., vortical=)``: every convected wave in closed form, or the kept ones only.
VORTICAL = ("all", "modes")
#: Largest denominator of a pitch ratio treated as commensurate, [-].
MAX_PITCH_DENOMINATOR = 64
#: Relative tolerance on the stream (frame speed, stagger, Mach) and the pitch ratio, [-].
SAME_STREAM = 1e-12


def _commensurate(s_a, s_b):
    """(n_A, n_B) with s_A/s_B = n_B/n_A, or None."""
    ratio = Fraction(s_a / s_b).limit_denominator(MAX_PITCH_DENOMINATOR)
    if abs(float(ratio) - s_a / s_b) > 1e-9 * (s_a / s_b):
        return None
    return ratio.denominator, ratio.numerator


def _same_stream(a, b):
    return (abs(a.blade_mach - b.blade_mach) <= SAME_STREAM and abs(a.stagger - b.stagger) <= SAME_STREAM
            and abs(a.mach - b.mach) <= SAME_STREAM * a.mach)


def _reference_point(row, y0, point):
    if point == "LE":
        return row.le_x, y0
    return row.le_x + row.chord * math.cos(row.stagger), y0 + row.chord * math.sin(row.stagger)


def summed_pairs(system) -> list:
    """The adjacent pairs (a, a + 1) between which the remainder is summed (module docstring)."""
    return [(a, a + 1) for a in range(len(system) - 1) if _same_stream(system[a], system[a + 1])
            and _commensurate(system[a].spacing, system[a + 1].spacing) is not None]


def lorentzian_sum(eta, space, mu, nu, stagger):
    r""":math:`\sum_q V_q e^{im_q\eta}`, :math:`m_q = \mu + 2\pi q/S'`, in closed form (either sign of ν)."""
    if nu < 0:   # V(-nu, m) = V(nu, -m): the mirrored lattice at -eta
        return lorentzian_sum(-eta, space, -mu, -nu, stagger)
    return space * complex(vortical_sum(eta, space, mu * space, nu, math.degrees(stagger)))


def remainder_couplings(system, lattice, rows, refs, y0, lam):
    r"""The remainder :math:`R_{BA}` of every adjacent same-stream pair (module docstring).

    Parameters
    ----------
    system : RowSystem
    lattice : Lattice
    rows : sequence of RowScattering
        From :func:`~rowcouple.coupling.mode_kernel.row_scattering` (with ``classes``,
        ``to_local`` and ``out``).
    refs : ReferencePoints
    y0 : (n,) array
        Tangential offsets.
    lam : (n, W) array
        Each row's reduced frequency of each kept wave.

    Returns
    -------
    list of (a, b, R)
        Row a upstream of row b = a + 1; R of shape (classes of b, classes of a).
    """
    out = []
    m = np.asarray(lattice.m, float)
    for a, b in summed_pairs(system):
        A, B = system[a], system[b]
        n_a, n_b = _commensurate(A.spacing, B.spacing)
        sub = n_a * A.spacing / (n_a * n_b // math.gcd(n_a, n_b))
        xa, ya = _reference_point(A, y0[a], refs.out_wake)
        xb, yb = _reference_point(B, y0[b], refs.in_gust)
        dx, dy = xb - xa, yb - ya
        xi = A.stagger
        eta = dy - dx * math.tan(xi)
        R = np.zeros((len(rows[b].classes), len(rows[a].classes)), complex)
        for ia, c_a in enumerate(rows[a].classes):
            nu = float(lam[a, c_a[0]]) / A.chord
            if nu == 0.0:
                continue
            c0 = (A.mach / B.mach) * 1j / (nu * A.spacing) * np.exp(-1j * nu * dx / math.cos(xi))
            for ib, c_b in enumerate(rows[b].classes):
                shared = sorted(set(c_a) & set(c_b))
                if not shared:
                    continue
                full = c0 * lorentzian_sum(eta, sub, float(m[shared[0]]), nu, xi)
                kept = sum(rows[b].to_local[2, p] * rows[a].out[2, p] for p in shared)
                R[ib, ia] = full - kept
        out.append((a, b, R))
    return out


def remainder_terms(rows, couplings):
    r"""The ``extra`` entries of :func:`~rowcouple.coupling.mode_kernel.solve_mode_systems` (batch of one).

    For each (a, b, R): ``P`` (3W, 3W) and ``p_src`` (3W, 2n), the change of row b's
    outgoing slots per unit incoming slot of row a and per source, and ``m_row``
    (3W,), ``m_src`` (2n,), the change of row b's moment likewise.
    """
    n = len(rows)
    terms = []
    for a, b, R in couplings:
        ra, rb = rows[a], rows[b]
        N = ra.scatter.shape[0]
        W = N // 3
        reps = np.array([c[0] for c in ra.classes])
        g_out = 2 * W + reps
        scale = ra.out[2, reps][:, None]
        E = ra.scatter[g_out] / scale
        E[np.arange(len(reps)), g_out] -= 1.0 / scale[:, 0]       # the vorticity passing through
        e = np.zeros((len(reps), 2 * n), complex)
        e[:, a] = ra.motion[g_out] / scale[:, 0]
        e[:, n + a] = ra.gust[g_out] / scale[:, 0]
        Q = rb.class_gust.T @ R                                       # (3W, classes of a)
        RE, Re = R @ E, R @ e
        terms.append((a, b, (Q @ E)[None], (Q @ e)[None], (rb.moment_gust * RE[0])[None],
                      (rb.moment_gust * Re[0])[None]))
    return terms
