r"""The kernel of the flat-plate cascade's integral equation, and its quadrature.

One cascade (:class:`~rowcouple.isolated.cascade.FlatPlateCascade`, whose module
docstring states the conventions) is one integral equation for its blade loading.
This module holds what that equation is made of and how it is integrated: the
large-``|m|`` tail of the modal sum in closed form (:func:`_tail_sums`,
:func:`_tail_products`), and the quadrature rules that integrate the kernel against
the loading basis (the graded reference rule :func:`_quadrature`, and the per-(N, Q)
tensors :func:`_product_tensor` of the product rule). The influence matrices of one
or many cascades are assembled from these in :mod:`rowcouple.isolated.batched`.

The kernel
----------
The blades act on the fluid with a force sheet :math:`-f(z)` along n. Fourier
analysis in y (a Bloch sum over blades, one term per mode r) and the residue
theorem in k give the normal velocity induced on the reference chord as

.. math::
    w(z) = -\int_0^1 f(z_0)\,\mathcal K(z - z_0)\,dz_0,\qquad
    \mathcal K(\Delta) =
    \begin{cases} \frac1s\sum_r A^+_r e^{iK^+_r\Delta} + \nu\, e^{-i\lambda\Delta} & \Delta>0\\
                  \frac1s\sum_r A^-_r e^{iK^-_r\Delta} & \Delta<0\end{cases}

with :math:`K, L` the wavenumber components along and normal to the chord of the
downstream (+) or upstream (−) acoustic root, :math:`\Omega = \lambda + K`,
:math:`A = L^2/(2R_s\Omega)` (:math:`R_s` from :mod:`rowcouple.flow.modes`), and
:math:`\nu = \frac{\lambda}{2}\sinh(\lambda s\cos\xi)/
[\cosh(\lambda s\cos\xi) - \cos(\lambda s\sin\xi + \beta)]` the exactly summed
vortical (wake) residues. Each mode's term is exact; the modes with
:math:`|r| > R` are replaced by their large-``|m|`` expansion to
:math:`O(m^{-6})` (computed as a power series), summed in closed form with
:math:`\sum z^n = z/(1-z)`, :math:`-\log(1-z)` and the polylogarithms
:math:`\mathrm{Li}_p(z)`, :math:`p \le 6`, so the truncation error falls like
:math:`R^{-7}` and the Cauchy and logarithmic singularities are carried exactly.
The tail :math:`\sum_{n>R} z^n n^{-p}` is summed directly where :math:`|z| < 1/2`
(and skipped where it is below rounding), and as the polylogarithm minus its
first R terms only near the singularity: subtracting large closed forms
everywhere loses digits at high Mach number.

The influence matrix
--------------------
The loading is :math:`f = \cot(\theta/2)\sum_{n<N} c_n\cos n\theta`,
:math:`z = (1-\cos\theta)/2` (square-root edge singularity, Kutta condition at
the trailing edge built in). Equations are collocated at the Chebyshev points
:math:`\theta_i = (2i-1)\pi/2N`. With :math:`z_0 = (1-\cos t)/2`,
:math:`f\,dz_0 = b_n(t)\,dt`, :math:`b_n = \cos nt\,(1+\cos t)/2`, and
:math:`\Delta_i(t) = z_i - z_0 = (\cos t - \cos\theta_i)/2`, the influence matrix is
:math:`\int_0^\pi \mathcal K(\Delta_i(t))\,b_n(t)\,dt`; :math:`t < \theta_i` is the
downstream side (Δ > 0).

Its singular parts
------------------
*The split.* Near :math:`\mu = 0` (:math:`z = e^\mu`, :math:`\mu = \sigma 2\pi i
\kappa_0\Delta/s` for the tail of sign σ) the closed forms behave as
:math:`z/(1-z) = -1/\mu + \text{regular}` and, for p ≥ 1,
:math:`\mathrm{Li}_p(e^\mu) = -\frac{\mu^{p-1}}{(p-1)!}\log(-\mu) + \text{regular}`,
the regular parts being power series that converge for :math:`|\mu| < 2\pi`; the
subtracted first R terms, the exact modes and the wake term are entire. Writing the
tail of one side as :math:`e^{i(\kappa_0\beta/s + \kappa_1)\Delta}\sum_p w_p(\Delta)
T_p`, :math:`w_p = \sum_q C_{pq}\Delta^q`, the kernel on each side is therefore

.. math::
    \mathcal K(\Delta) = \frac{P}{\Delta} + g_\pm(\Delta)\log|\Delta| + R_\pm(\Delta),
    \qquad g_\pm(\Delta) = -\frac1s\sum_{\sigma=\pm1} e^{i(\kappa_0\beta/s+\kappa_1)\Delta}
    \sum_{p=1}^{6} w_p(\Delta)\frac{\mu^{p-1}}{(p-1)!},

where the two 1/μ poles add to the Cauchy coefficient
:math:`P = \sqrt{1-M^2}/2\pi` (the same from both sides), :math:`g_\pm` is entire,
and :math:`R_\pm` (defined by the equation, computed as
:math:`\mathcal K - P/\Delta - g\log|\Delta|`) is analytic on its side up to and
including Δ = 0: its nearest singularities are the images of the neighbouring blades,
near :math:`\Delta^* = k s\sin\xi \pm i k s\cos\xi\sqrt{1-M^2}`.


The quadrature rules
--------------------
*The product rule* (the default). :math:`R_\pm` and :math:`g_\pm` are sampled at Q first-kind Chebyshev
points :math:`|\Delta|_q` of (0, 1) on each side and replaced by their interpolants
:math:`\sum_q \ell_q(|\Delta|)\,(\cdot)_q`. The matrix becomes

.. math::
    A_{in} = P\,\mathrm{PV}\!\!\int_0^\pi\frac{b_n\,dt}{\Delta_i(t)} + \sum_\pm\sum_q
    \Big[W^{R}_{\pm,inq} R_\pm(\pm|\Delta|_q) + W^{g}_{\pm,inq}\, g_\pm(\pm|\Delta|_q)\Big],
    \qquad
    W^{R,g}_{\pm,inq} = \int_{\pm\text{ side}} \ell_q(|\Delta_i(t)|)\,
    \{1, \log|\Delta_i(t)|\}\, b_n(t)\,dt .

The Cauchy part is Glauert's integral, exact; the tensors :math:`W` depend only on
N and Q, not on the flow: they are computed once and cached (least recently used
first out beyond :data:`TENSOR_CACHE_BYTES`). Each of their integrals is taken on its
side with :math:`t = \theta_i \mp L v` (L the side's length, v ∈ [0, 1]) and
:math:`\log|\Delta| = \log(Lv) + \log(|\Delta|/(Lv))`, the second term analytic: a
Gauss-Legendre rule in v whose weights for the factor log v are product weights
(the integrand expanded in shifted Legendre polynomials, each integrated against
log v exactly: −1 for k = 0, :math:`(-1)^{k+1}/(k(k+1))` for k ≥ 1). So the kernel is
evaluated at 2Q points per table instead of at N × 2Q graded nodes, and the
singular parts are integrated exactly against the basis.

*The reference rule* (``kernel="reference"``): the Cauchy part is subtracted and
integrated exactly as above; the rest, which holds the logarithmic singularity and
the jump at Δ = 0, with Gauss-Legendre rules graded towards the collocation point
on each side (:math:`\max(40, N/2 + 24)` nodes per side, at N × 2Q distinct points, where
the kernel is interpolated from Chebyshev panels: :mod:`rowcouple.isolated.reference`).
Its quadrature error at the default N, measured against 200 nodes per side
(``benchmarks/bench_kernel_switch.py``: the LINSUB table and the mode ±1 waves,
relative to their largest entries), is 1e-10 to 1.1e-7 on stators (stagger 0 and
−30°) while λ/(1 − M) < 80; beyond, the default and the 200-node rules differ by up to
7e-5 (λ/(1 − M) < 160) and 0.4 (N = 320). On the configuration-I rotor geometry (s/c
= 0.71, stagger 60°, λ ≤ 4) it grows with M: up to 8e-7 at M = 0.8, 3e-5 at 0.9, 3e-4
at 0.95 and 5e-3 at 0.99, as the kernel's nearest singularities (the neighbouring
blades' images, :math:`\Delta^* = \pm 0.62 \pm 0.36 i\sqrt{1-M^2}` there) approach the
chord. The default uses the product rule unless its split is ill-conditioned
(:mod:`rowcouple.isolated.batched`, "Conditioning"). With 200 nodes per side the
reference agrees with the product kernel to 2e-12 or better on the cases of
``tests/test_cascade_product.py``.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from functools import lru_cache

import numpy as np
import scipy.special

from rowcouple.base import domain

_TAIL_ORDER = 6  # terms up to O(m^-6) of each mode are summed in closed form


def _polylogs_exp(mu, P):
    """Li_p(exp(mu)) for p = 0..P, vectorised; Re(mu) < 0.

    Direct series where |exp(mu)| < 1/2, otherwise the expansion in powers of mu
    about mu = 0 (Im(mu) reduced to (-pi, pi]), which converges for |mu| < 2 pi.
    """
    mu = np.asarray(mu, dtype=complex)
    out = np.empty((P + 1,) + mu.shape, complex)
    one_minus_z = -np.expm1(mu)
    out[0] = np.exp(mu) / one_minus_z
    out[1] = -np.log(one_minus_z)
    if P < 2:
        return out
    z = np.exp(mu)
    far = np.abs(z) < 0.5
    orders = np.arange(2, P + 1)[:, None]
    if np.any(far):
        zf = z[far]
        acc = np.zeros((P - 1, zf.size), complex)
        for n in range(55, 0, -1):  # Horner in z; |z| < 1/2 so 2^-55 ~ 3e-17
            acc = (acc + float(n) ** -orders) * zf
        out[2:, far] = acc
    near = ~far
    if np.any(near):
        m = mu[near]
        m = m - 2j * np.pi * np.round(m.imag / (2 * np.pi))
        kmax = 44  # |mu| <= ~3.3 < 2 pi: terms fall like (|mu|/2 pi)^k
        c = _series_coefficients(P, kmax)
        acc = c @ _powers(m, kmax + 1)  # sum_k c_k mu^k
        logm = np.log(-m)
        fk = scipy.special.factorial(orders[:, 0] - 1)
        harm = np.array([_harmonic(p - 1) for p in range(2, P + 1)])[:, None]
        out[2:, near] = acc + m ** (orders - 1) / fk[:, None] * (harm - logm)
    return out


def _tail_sums(mu, R, P, log_weight=0.0, sizes=False):
    """T_p = sum_{n > R} exp(n mu) n^-p for p = 0..P, vectorised; Re(mu) < 0.

    Zero where the tail, times the weight exp(log_weight) it is multiplied by, is
    below rounding (z = exp(mu)); a direct sum where |z| < 1/2; otherwise the
    polylogarithms minus their first R terms. With ``sizes=True`` also the size of
    what each value was formed from (|Li_p| + |first R terms| where they are
    subtracted, else |T_p|): its rounding error is about 1e-16 of that.
    """
    mu = np.asarray(mu, dtype=complex)
    out = np.zeros((P + 1,) + mu.shape, complex)
    size = np.zeros(out.shape) if sizes else None
    live = (R + 1) * mu.real + log_weight > -41.0  # weight |z|^(R+1) > 1.6e-18
    z = np.exp(mu)
    orders = np.arange(P + 1)[:, None]
    far = live & (np.abs(z) < 0.5)
    if np.any(far):
        zf = z[far]
        # sum_j z^j (R+1+j)^-p over j < J with max|z|^J < 1e-17 (J <= 57)
        J = int(np.ceil(-39.2 / np.log(np.abs(zf).max()))) + 1
        acc = _inverse_powers(R + 1, J, P) @ _powers(zf, J)
        out[:, far] = acc * np.exp((R + 1) * mu[far])
        if sizes:
            size[:, far] = np.abs(out[:, far])
    near = live & ~far
    if np.any(near):
        zn = z[near]
        li = _polylogs_exp(mu[near], P)
        part = (_inverse_powers(1, R, P) @ _powers(zn, R)) * zn if R > 0 else 0.0  # sum_{n=1}^R z^n n^-p
        out[:, near] = li - part
        if sizes:
            size[:, near] = np.abs(li) + np.abs(part)
    return (out, size) if sizes else out


def _powers(x, n):
    """x^0 .. x^(n-1) as rows, shape (n,) + x.shape."""
    out = np.empty((n,) + x.shape, complex)
    out[0] = 1.0
    if n > 1:
        out[1:] = np.cumprod(np.broadcast_to(x, (n - 1,) + x.shape), axis=0)
    return out


@lru_cache(maxsize=256)
def _inverse_powers(start, n, P):
    """(start + j)^-p for p = 0..P (rows), j = 0..n-1 (columns)."""
    out = (start + np.arange(n, dtype=float))[None, :] ** -np.arange(P + 1, dtype=float)[:, None]
    out.setflags(write=False)
    return out


@lru_cache(maxsize=None)
def _series_coefficients(P, kmax):
    """zeta(p - k)/k! for p = 2..P (rows), k = 0..kmax (columns)."""
    fk = scipy.special.factorial(np.arange(kmax + 1))
    return np.array([_zeta_table(p, kmax) / fk for p in range(2, P + 1)])


@lru_cache(maxsize=None)
def _zeta_table(p, kmax):
    """zeta(p - k) for k = 0..kmax, with the k = p - 1 entry set to 0."""
    B = scipy.special.bernoulli(kmax + 2)
    z = np.zeros(kmax + 1)
    for k in range(kmax + 1):
        a = p - k
        if a == 1:
            z[k] = 0.0
        elif a >= 2:
            z[k] = scipy.special.zeta(a)
        elif a == 0:
            z[k] = -0.5
        else:
            nn = -a
            z[k] = -B[nn + 1] / (nn + 1)
    return z


def _harmonic(n):
    return float(sum(1.0 / k for k in range(1, n + 1)))

# --------------------------------------------------------------------------
# Truncated power series (coefficients of u^0, u^1, ...), used for the
# large-|m| expansion of each modal term.
# --------------------------------------------------------------------------

def _smul(a, b):
    return np.convolve(a, b)[: len(a)]


def _sinv(a):
    n = len(a)
    out = np.zeros(n, dtype=complex)
    out[0] = 1.0 / a[0]
    for k in range(1, n):
        out[k] = -sum(a[i] * out[k - i] for i in range(1, k + 1)) / a[0]
    return out


def _ssqrt(a):
    n = len(a)
    out = np.zeros(n, dtype=complex)
    out[0] = np.sqrt(a[0])
    for k in range(1, n):
        out[k] = (a[k] - sum(out[i] * out[k - i] for i in range(1, k))) / (2 * out[0])
    return out


@lru_cache(maxsize=256)
def _asymptotic_series(lam, M, xi, side, sigma):
    """Series in u = 1/m of A(u) and kappa(u) = K/m for m -> sigma*inf (read-only;
    they depend on lambda, M and the stagger only, not on the IBPA or the spacing)."""
    cs, sn = np.cos(xi), np.sin(xi)
    mx, my = M * cs, M * sn
    n = _TAIL_ORDER + 2
    u = np.zeros(n, complex)
    u[1] = 1.0
    one = np.zeros(n, complex)
    one[0] = 1.0
    # Q^2 = (1 - M^2) - 2 lam M my u - lam^2 M^2 u^2
    q2 = np.zeros(n, complex)
    q2[0], q2[1], q2[2] = 1 - M * M, -2 * lam * M * my, -(lam * M) ** 2
    Q = _ssqrt(q2)
    sgn = 1.0 if side == "down" else -1.0
    kq = (mx * (my * one + lam * M * u) + sgn * 1j * sigma * Q) / (1 - mx * mx)  # k/m
    kappa = cs * kq + sn * one
    ell = -sn * kq + cs * one
    om = lam * u + kappa
    rs = -1j * sigma * Q
    A = _smul(_smul(ell, ell), _sinv(2.0 * _smul(rs, om)))
    A.setflags(write=False)
    kappa.setflags(write=False)
    return A, kappa


def _tail_mix(P, h, b):
    """Matrix Mx (P x (P+1)) with C[1:] = Mx @ AE: Mx[p-1, k] = h^k (-b)^(p-k) binom(p-1, p-k)."""
    k, jj, binom, valid = _tail_mix_static(P)
    return np.where(valid, binom * h ** k * (-b) ** jj, 0.0)


@lru_cache(maxsize=None)
def _tail_mix_static(P):
    p = np.arange(1, P + 1)[:, None]
    k = np.arange(P + 1)[None, :]
    j = p - k
    valid = (k >= 1) & (j >= 0)
    jj = np.where(valid, j, 0)
    binom = scipy.special.comb(np.where(valid, p - 1, 0), jj)
    return k, jj, binom, valid


@lru_cache(maxsize=256)
def _tail_products(lam, M, xi, side, sigma):
    """A(u) E(u; d) as a table AE[k, q] (u^k d^q), E = exp(i d sum_{k>=1} kappa_{k+1} u^k),
    and kappa(u); independent of the IBPA and the spacing (read-only)."""
    P = _TAIL_ORDER
    A, kap = _asymptotic_series(lam, M, xi, side, sigma)
    # E(u; d) = exp(i d S(u)), S(u) = sum_{k>=1} kap[k+1] u^k; table E[k, q] (u^k d^q)
    S = np.zeros(P + 1, complex)
    S[1:] = kap[2:P + 2]
    E = np.zeros((P + 1, P + 1), complex)
    Sj = np.zeros(P + 1, complex)
    Sj[0] = 1.0
    fact = 1.0
    for q in range(P + 1):
        if q > 0:
            Sj = _smul(Sj, S)
            fact *= q
        E[:, q] = (1j**q / fact) * Sj
    AE = np.column_stack([np.convolve(A[:P + 1], E[:, q])[:P + 1] for q in range(P + 1)])
    AE.setflags(write=False)
    return AE, kap


@lru_cache(maxsize=32)
def _quadrature(N, Q=None):
    """Collocation angles and graded Gauss-Legendre nodes on both sides of each
    (``Q`` per side, default :func:`rowcouple.base.domain.quadrature_points`: the reference
    kernel's rule, measured: < 1e-8 change against Q = 120, tests)."""
    theta = (2 * np.arange(1, N + 1) - 1) * np.pi / (2 * N)
    if Q is None:
        Q = domain.quadrature_points(N)
    v, wv = np.polynomial.legendre.leggauss(Q)
    v = 0.5 * (v + 1)
    wv = 0.5 * wv
    tau = v**3
    dtau = 3 * v**2 * wv
    th = theta[:, None]
    t_lo = th * (1 - tau)          # [0, theta], nodes graded towards theta
    w_lo = th * dtau
    t_hi = th + (np.pi - th) * tau  # [theta, pi]
    w_hi = (np.pi - th) * dtau
    t = np.concatenate([t_lo, t_hi], axis=1)
    w = np.concatenate([w_lo, w_hi], axis=1)
    side_down = np.concatenate([np.ones_like(t_lo, bool), np.zeros_like(t_hi, bool)], axis=1)
    for a in (theta, t, w, side_down):
        a.setflags(write=False)
    return theta, t, w, side_down


# --------------------------------------------------------------------------
# Product integration: the Chebyshev interpolation of the smooth parts, and the
# per-(N, Q) tensors that integrate them (see the module docstring)
# --------------------------------------------------------------------------

_FACTORIALS = np.array([float(math.factorial(k)) for k in range(_TAIL_ORDER + 1)])
#: Size limit of the per-(N, Q) tensor cache (least recently used entries go first).
TENSOR_CACHE_BYTES = 128 * 2**20
_TENSORS: "OrderedDict[tuple[int, int], np.ndarray]" = OrderedDict()


@lru_cache(maxsize=None)
def _cheb(Q):
    """First-kind Chebyshev nodes of |Delta| on (0, 1), barycentric weights, values -> coefficients."""
    ang = (2 * np.arange(Q) + 1) * np.pi / (2 * Q)
    d = np.cos(0.5 * ang) ** 2          # (1 + cos ang)/2 without cancellation near 0
    bw = (-1.0) ** np.arange(Q) * np.sin(ang)
    v2c = (2.0 / Q) * np.cos(np.outer(np.arange(Q), ang))
    v2c[0] *= 0.5
    for a in (d, bw, v2c):
        a.setflags(write=False)
    return d, bw, v2c


@lru_cache(maxsize=None)
def _log_gauss(Q):
    """Gauss-Legendre nodes v, weights w on [0, 1], and product weights for the weight log v.

    ``sum(wlog * f(v))`` is ``int_0^1 f(v) log v dv`` exactly for polynomials f of
    degree < Q: f is expanded in shifted Legendre polynomials (exact by the Gauss
    rule) and each is integrated against log v in closed form,
    ``int_0^1 P_k(2v - 1) log v dv = -1`` (k = 0), ``(-1)^(k+1)/(k(k+1))`` (k >= 1).
    """
    v, w = np.polynomial.legendre.leggauss(Q)
    v, w = 0.5 * (v + 1.0), 0.5 * w
    P = np.empty((Q, Q))
    P[0] = 1.0
    if Q > 1:
        P[1] = 2 * v - 1
    for k in range(1, Q - 1):
        P[k + 1] = ((2 * k + 1) * (2 * v - 1) * P[k] - k * P[k - 1]) / (k + 1)
    k = np.arange(Q)
    mu = np.where(k == 0, -1.0, (-1.0) ** (k + 1) / np.maximum(k * (k + 1), 1))
    wlog = w * (((2 * k + 1) * mu) @ P)
    return v, w, wlog


def _tensor_nodes(N, Q):
    """Gauss nodes per side and collocation point for the tensor integrals.

    The tables change by < 1e-13 of their largest entry against 1.5 times as many
    (``tests/test_cascade_product.py``). The tensors themselves converge more slowly in
    their highest-degree Lagrange components, which the kernel's smooth part does not
    excite (its Chebyshev coefficients have decayed there).
    """
    return N + Q + 24


def _product_tensor(N, Q):
    r"""W with ``mat = W @ [R_down, g_down, R_up, g_up]`` (the kernel's smooth and log parts
    at the Chebyshev nodes of each side), shape (N*N, 4Q), real; cached per (N, Q).

    Entry (i, n; q) of each block: :math:`\int_{\rm side} \ell_q(|\Delta_i(t)|)
    [1 \text{ or } \log|\Delta_i(t)|]\, b_n(t)\,dt`, :math:`\ell_q` the Lagrange
    polynomial of Chebyshev node q, :math:`b_n = \cos nt\,(1+\cos t)/2`.
    """
    key = (N, Q)
    W = _TENSORS.get(key)
    if W is not None:
        _TENSORS.move_to_end(key)
        return W
    theta = (2 * np.arange(1, N + 1) - 1) * np.pi / (2 * N)
    th = theta[:, None]
    v, w, wlog = _log_gauss(_tensor_nodes(N, Q))
    d, bw, _ = _cheb(Q)
    n = np.arange(N)
    blocks = []
    for down in (True, False):
        L = th if down else np.pi - th                   # side length in t, (N, 1)
        t = th - L * v if down else th + L * v           # v = 0 at the collocation point
        a = np.abs(np.sin(0.5 * (th + t)) * np.sin(0.5 * (th - t)))   # |Delta|
        # log|Delta| = log(L v) + log(|Delta| / (L v)); the second is smooth in v
        w_plain = L * w
        w_log = L * (w * (np.log(L) + np.log(a / (L * v))) + wlog)
        diff = a[..., None] - d
        with np.errstate(divide="ignore", invalid="ignore"):
            r = bw / diff
            lag = r / r.sum(axis=-1, keepdims=True)
        hit = diff == 0.0
        if np.any(hit):  # a node of the rule on a Chebyshev node: the Lagrange row is one-hot
            rows = hit.any(axis=-1)
            lag[rows] = hit[rows].astype(float)
        basis = np.cos(t[..., None] * n) * (0.5 * (1.0 + np.cos(t)))[..., None]   # (N, Qt, N)
        both = np.concatenate([lag * w_plain[..., None], lag * w_log[..., None]], axis=-1)
        blocks.append(np.matmul(basis.transpose(0, 2, 1), both))                  # (N, N, 2Q)
    W = np.ascontiguousarray(np.concatenate(blocks, axis=-1).reshape(N * N, 4 * Q))
    W.setflags(write=False)
    _TENSORS[key] = W
    while sum(x.nbytes for x in _TENSORS.values()) > TENSOR_CACHE_BYTES and len(_TENSORS) > 1:
        _TENSORS.popitem(last=False)
    return W


@lru_cache(maxsize=64)
def _cauchy_matrix(N):
    """pi (sin n th + (sin (n+1) th + sin |n-1| th)/2) / sin th: the exact principal value
    of int (1 + cos t) cos nt / (cos t - cos th) dt, and the collocation points z_i."""
    theta = (2 * np.arange(1, N + 1) - 1) * np.pi / (2 * N)
    th = theta[:, None]
    n = np.arange(N)
    cau = np.sin(n * th) + 0.5 * np.sin((n + 1) * th) + 0.5 * np.sin(np.abs(n - 1) * th)
    out = np.pi * cau / np.sin(th)
    z = 0.5 * (1 - np.cos(theta))
    out.setflags(write=False)
    z.setflags(write=False)
    return out, z
