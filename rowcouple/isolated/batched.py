r"""The influence matrices of many flat-plate cascades at once, one per IBPA.

:meth:`FlatPlateCascade.batch <rowcouple.isolated.cascade.FlatPlateCascade.batch>`
(and every single cascade, as a batch of one) hands its cascades, which share the
geometry, M, λ, N and R, to :func:`_build_many`. With the product kernel
(:mod:`rowcouple.isolated.kernel`) the smooth parts :math:`R_\pm, g_\pm` of every
cascade's kernel are sampled at the same Chebyshev points (:func:`_product_values`),
contracted with the cached tensors W, and the matrices factorised; with the
reference kernel each cascade builds its own (``FlatPlateCascade._build``).

*The size Q* is predicted from the Bernstein ellipse through the nearest blade image
and from the oscillation (wavenumbers up to about λ/(1 − M)), then checked: the last
Chebyshev coefficients of every :math:`R_\pm, g_\pm` must be below 1e-14 of the
largest, else Q grows.

*Conditioning.* The log coefficient of the truncated tail series grows along the
chord when :math:`\lambda M/(1-M^2)` is large (its u-series coefficients grow like
that power), and :math:`R_\pm` then cancels :math:`g_\pm\log|\Delta|`: the split
costs the ratio :math:`\max|g\log|\Delta|| / \max|\mathcal K - P/\Delta|` (cond) in
digits (3e2 for the configuration-II stator at λ = 16.32, which keeps 1e-12; 8e18 at
M = 0.95, λ = 2π). Measured by ``benchmarks/bench_kernel_switch.py`` on 369 cascades
(``benchmarks/kernel_switch.csv``: three geometries, five IBPAs, M = 0.3 to 0.99,
λ = 0.5 to 64, default N; the LINSUB table and the mode ±1 waves against the reference
refined to 200 nodes per side): for cond from 1e2 to 1e9 the product rule's error is
2e-15 to 3.3e-13 times cond. Up to cond = 1e4 (177 cascades) it is at least 9 times
closer to the refined reference than the reference at its default nodes, and at most
1.6e-9 from it where the refined reference resolves that (on the rotor at M = 0.99 the
4.4e-9 measured is the refined reference's own error: 200 and 230 nodes differ by
4.3e-9); below 8.6e4 it is within 1e-8 (at most 3.0e-9) and no less accurate than the
reference on every case resolved. Above, it is not always: 1.3e-8 at
cond 8.6e4 (λ = 48); 1.9e-9 against the reference's 8.7e-10 at 1.2e5; 4.0e-8
against 1.5e-9 at 2.1e6. A cascade whose cond exceeds :data:`_SPLIT_COND_MAX` is
built with the reference kernel instead (``kernel_used`` says which); cond is judged
per cascade, so the other cascades of a batch are still built together, each with the
kernel it gets alone.

The switch is 1e4, inside the measured bound, for the outputs of record: between 1e4
and 8.6e4 lie 18 cascades of Fig. 2's Mach sweep (the Kaji-Okazaki stators at
M = 0.758 to 0.78, cond 1.2e4 to 6.5e4). With the switch at 8e4 they would be built
with the product rule, 17 to 103 times closer to the refined reference there, and
``fig2.csv`` would change in its tenth digit (18 rows, at most 1.9e-9 relative).

*IBPA batches.* The tail sums depend on μ (κ0 from the λ, M, ξ series) and on R,
not on β; the Chebyshev points are shared by all collocation points and all IBPAs,
so :meth:`~rowcouple.isolated.cascade.FlatPlateCascade.batch` evaluates them once for
a batch, and per IBPA only the 2R + 1 exact modes, the :math:`C_{pq}` and the
prefactors.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from .kernel import (_FACTORIALS, _TAIL_ORDER, _cauchy_matrix, _cheb, _product_tensor, _tail_mix,
                     _tail_products, _tail_sums)

#: The kernels a cascade may be built with (``FlatPlateCascade(kernel=...)``).
_KERNELS = ("product", "reference")
#: Chebyshev sizes tried per side, smallest first, until the coefficients have decayed.
_CHEB_SIZES = (32, 48, 64, 80, 96, 128, 160, 192, 256, 384)
_CHEB_TOL = 1e-14  # last coefficients of R and g, relative to their largest value
#: Largest ratio max|g log|Delta|| / max|K - P/Delta| accepted by the product kernel
#: (measured safe below 8.6e4; kept at 1e4 for Fig. 2's outputs: see "Conditioning").
_SPLIT_COND_MAX = 1e4


def _kernel_method(kernel):
    if kernel not in _KERNELS:
        raise ValueError(f"kernel must be one of {_KERNELS}, got {kernel!r}")
    return kernel


def _build_many(cascades):
    """Build the influence matrices of cascades that share geometry, M, lambda, N and R."""
    for c in cascades:
        if c.kernel_method == "reference":
            c.kernel_used = "reference"
            c._build()
    prod = [c for c in cascades if c.kernel_method == "product"]
    if prod:
        _build_product(prod)


def _product_values(cascades, Q):
    """[R_down, g_down, R_up, g_up] at the Chebyshev nodes for each cascade, (nb, 4Q), the
    largest of their last Chebyshev coefficients relative to the largest (to be held to
    :data:`_CHEB_TOL`), and each cascade's split ratio ``max|g log|Delta|| / max|K - P/Delta|``
    over both sides, (nb,).

    The kernel of one side is ``P/Delta + g(Delta) log|Delta| + R(Delta)``. The tail sums
    are evaluated once for all the cascades (they do not depend on the IBPA).
    """
    c0 = cascades[0]
    s, lam, Rm = c0.space_chord, c0.reduced_frequency, c0.n_modes
    Pt = _TAIL_ORDER
    d, _, v2c = _cheb(Q)
    nb = len(cascades)
    betas = np.array([c.beta for c in cascades])
    orders = np.arange(Pt + 1)[:, None]
    fact = _FACTORIALS[:Pt, None]
    kern, g = np.zeros((2, nb, Q), complex), np.zeros((2, nb, Q), complex)
    mus, logs, parts = [], [], []
    for si, (side, sgn) in enumerate((("down", 1.0), ("up", -1.0))):
        D = sgn * d
        K = np.array([c._modes[side]["K"] for c in cascades])
        A = np.array([c._modes[side]["A"] for c in cascades])
        kern[si] = np.matmul(np.exp(1j * D[None, :, None] * K[:, None, :]), A[:, :, None])[:, :, 0]
        Dq = D[None, :] ** orders
        for sigma in (1.0, -1.0):
            AE, kap = _tail_products(lam, c0.mach, c0.stagger, side, sigma)
            C = np.empty((nb, Pt + 1, Pt + 1), complex)                        # _tail_series, batched
            C[:, 0] = AE[0]
            C[:, 1:] = _tail_mix(Pt, sigma * s / (2 * np.pi), sigma * betas[:, None, None] / (2 * np.pi)) @ AE
            mu = sigma * 2j * np.pi * kap[0] * D / s
            pre = np.exp(1j * (kap[0] * betas[:, None] / s + kap[1]) * D[None, :])
            w = C @ Dq                                                          # (nb, P+1, Q)
            mus.append(mu)
            logs.append(np.log((np.abs(pre) * np.abs(w).sum(axis=1)).max(axis=0) + 1e-300))
            parts.append((si, pre, w))
            # log|Delta| coefficient of Li_p(e^mu), p >= 1: -mu^(p-1)/(p-1)!
            g[si] -= pre * np.sum(w[:, 1:, :] * (mu[None, :] ** orders[:-1] / fact)[None], axis=1)
    T = _tail_sums(np.concatenate(mus), Rm, Pt, np.concatenate(logs))
    for k, (si, pre, w) in enumerate(parts):
        kern[si] += pre * np.sum(w * T[None, :, k * Q:(k + 1) * Q], axis=1)
    kern /= s
    g /= s
    nu = np.array([c._nu for c in cascades])
    kern[0] += nu[:, None] * np.exp(-1j * lam * d)[None, :]
    Pc = np.array([c._P for c in cascades])[:, None]
    logd = np.log(d)
    R_down = kern[0] - Pc / d - g[0] * logd
    R_up = kern[1] + Pc / d - g[1] * logd
    V = np.concatenate([R_down, g[0], R_up, g[1]], axis=1)
    coef = np.abs(V.reshape(nb * 4, Q) @ v2c.T)
    scale = np.maximum(coef.max(axis=1).reshape(nb, 4).max(axis=1), 1e-300).repeat(4)
    decay = float((coef[:, -3:].max(axis=1) / scale).max())
    # conditioning of the split, per cascade: how much larger the log part is than the kernel
    glog = np.maximum(np.abs(g[0] * logd).max(axis=1), np.abs(g[1] * logd).max(axis=1))
    size = np.maximum(np.maximum(np.abs(R_down + g[0] * logd).max(axis=1),
                                 np.abs(R_up + g[1] * logd).max(axis=1)), 1e-300)
    return V, decay, glog / size


def _predicted_size(cas):
    r"""Chebyshev size predicted from the nearest singularities of R and the oscillation.

    R's nearest singularities are the images of the neighbouring blades, at
    :math:`\Delta^* = k s\sin\xi \pm i k s\cos\xi\sqrt{1-M^2}` (k = ±1, ±2, the
    Prandtl-Glauert stretched offsets); interpolation on a side converges like
    :math:`\rho^{-Q}` with :math:`\rho` the Bernstein ellipse through the nearest one.
    The kernel also oscillates with wavenumbers up to about :math:`\lambda/(1-M)`.
    """
    s, xi, M = cas.space_chord, cas.stagger, cas.mach
    k = np.array([1.0, 2.0, -1.0, -2.0])
    img = k * s * np.sin(xi) + 1j * np.abs(k) * s * np.cos(xi) * np.sqrt(1.0 - M * M)
    rho = np.inf
    for x in np.concatenate([2 * img - 1, -2 * img - 1]):
        r = x + np.sqrt(x * x - 1 + 0j)
        rho = min(rho, max(abs(r), 1.0 / abs(r)))
    q_image = np.log(1.0 / _CHEB_TOL) / np.log(rho) if rho > 1.0 else np.inf
    q_wave = 0.6 * cas.reduced_frequency / (1.0 - M) + 16.0
    return max(q_image, q_wave)


def _first_size(cas):
    """The Chebyshev size Q tried first: the smallest of :data:`_CHEB_SIZES` at or above
    1.05 times :func:`_predicted_size`."""
    need = _predicted_size(cas)
    return next((q for q in _CHEB_SIZES if q >= 1.05 * need), _CHEB_SIZES[-1])


def _build_product(cascades):
    """Product-integration build; a cascade whose split K = P/Delta + g log|Delta| + R is
    ill-conditioned (ratio above :data:`_SPLIT_COND_MAX`, see the module docstring) is
    built with the reference kernel instead, the others of the batch together."""
    N = cascades[0].n_points
    Q = _first_size(cascades[0])
    V, decay, cond = _product_values(cascades, Q)
    keep = cond <= _SPLIT_COND_MAX
    for c, k in zip(cascades, cond):
        c._split_cond = float(k)
    if not keep.all():
        for c in (c for c, k in zip(cascades, keep) if not k):
            c.kernel_used = "reference"
            c._build()
        cascades = [c for c, k in zip(cascades, keep) if k]
        if not cascades:
            return
        V, decay, _ = _product_values(cascades, Q)
    if decay > _CHEB_TOL:
        # geometric decay of the coefficients: predict the size that reaches the tolerance
        need = Q * np.log(_CHEB_TOL) / np.log(min(decay, 0.5)) if decay > 0 else Q
        for Q in (q for q in _CHEB_SIZES if q > Q and q >= 0.9 * need):
            V, decay, _ = _product_values(cascades, Q)
            if decay <= _CHEB_TOL or Q == _CHEB_SIZES[-1]:
                break
    W = _product_tensor(N, Q)
    nb = len(cascades)
    M = W @ np.concatenate([V.real.T, V.imag.T], axis=1)      # (N*N, 2 nb)
    mats = (M[:, :nb] + 1j * M[:, nb:]).T.reshape(nb, N, N)
    cau, z = _cauchy_matrix(N)
    for c, m in zip(cascades, mats):
        c._z = z
        c.kernel_used = "product"
        c._lu = scipy.linalg.lu_factor(m + c._P * cau)
