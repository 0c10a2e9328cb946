r"""The reference rule: the graded Gauss-Legendre quadrature of one cascade's influence matrix.

:class:`~rowcouple.isolated.cascade.FlatPlateCascade` with ``kernel="reference"`` (and
every cascade whose product split is ill-conditioned, :mod:`rowcouple.isolated.batched`)
is built here. With :math:`z_0 = (1-\cos t)/2`, :math:`b_n(t) = \cos nt\,(1+\cos t)/2` and
:math:`\Delta_i(t) = (\cos t - \cos\theta_i)/2` (:mod:`rowcouple.isolated.kernel`), the
influence matrix is

.. math::
    A_{in} = P\,\mathrm{PV}\!\!\int_0^\pi\frac{b_n\,dt}{\Delta_i(t)}
      + \sum_q w_{iq}\,F_\pm(\Delta_i(t_{iq}))\,b_n(t_{iq}),
    \qquad F_\pm(\Delta) = \mathcal K(\Delta) - P/\Delta,

the Cauchy part exact (Glauert's integral) and the rest on Gauss-Legendre nodes
:math:`t_{iq}` graded towards each collocation point on both sides
(:func:`~rowcouple.isolated.kernel._quadrature`).

Two things make it fast without changing the rule:

* :math:`F_\pm` is sampled on adaptive Chebyshev panels of :math:`|\Delta|` and
  interpolated at the N × 2Q nodes (:mod:`rowcouple.isolated.panels`), instead of summing
  the 2R + 1 modes at each node: at N = 208, R = 85 about 2,900 samples instead of 53,248;
* :math:`\cos n t` at the nodes comes from blocks of :data:`BASIS_BLOCK` orders by the
  angle-addition formula, :math:`\cos(n_0+j)t = \cos n_0t\cos jt - \sin n_0t\sin jt`,
  with :math:`e^{ijt}` (j < 16) and :math:`e^{in_0t}` (:math:`n_0` = 0, 16, 32, ...) as
  products of :math:`e^{it}` and :math:`e^{i16t}` (at most 31 products: within 3e-14 of
  the library's cos at N = 320, as close as one cos per node and order), and the sum over
  nodes as a batched matrix product, all blocks of :data:`ROWS_PER_PRODUCT` collocation
  points at a time (measured at N = 208: 16 ms; 37 ms with one small product per block,
  and about 220 ms for one cos per node and order summed by einsum, the build's way
  before the blocks).

Below :data:`PANEL_MIN_NODES` nodes (N < 32) the panels gain nothing and :math:`F_\pm` is
evaluated at every node; ``build(cas, panels=False)`` does so at any N: the check of the
panels (``tests/test_kernel_panels.py``).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from .kernel import _quadrature
from .panels import sample_sides

__all__ = ["build", "kernel_minus_cauchy", "influence_matrix", "BASIS_BLOCK", "ROWS_PER_PRODUCT", "PANEL_MIN_NODES"]

#: Orders of cos(n t) formed from one exact cos(n0 t), sin(n0 t) by angle addition.
BASIS_BLOCK = 16
#: Collocation points whose influence-matrix rows are formed in one batched product
#: (a working set of about 2 MB at N = 208, which stays in cache: measured at N = 208, 16 ms
#: against 37 ms for one small product per block and 30 ms with 64 points at a time).
ROWS_PER_PRODUCT = 8
#: Nodes N x 2Q from which the kernel is sampled on panels: below, at every node is as
#: fast (measured, reference builds: N = 24, 1,920 nodes, 5.7 ms at the nodes against 11.0
#: on panels; N = 32, 2,560 nodes, 11.5 both; N = 64, 36.8 against 12.7).
PANEL_MIN_NODES = 2560


def kernel_minus_cauchy(cas, parts, noise=False):
    r"""F on each side at distances :math:`|\Delta| > 0`: the kernel of ``cas`` at :math:`+|\Delta|` ('down')
    or :math:`-|\Delta|` ('up') minus its Cauchy part P/Delta; with ``noise=True`` also the size
    of the terms of each value (the Cauchy part included; its rounding error is about
    1e-16 of that)."""
    k = cas._kernel_sides({side: (d if side == "down" else -d) for side, d in parts.items()}, noise=noise)
    k, size = k if noise else (k, None)
    P = cas._P
    vals = {side: k[side] - (P / d if side == "down" else -P / d) for side, d in parts.items()}
    if not noise:
        return vals
    return vals, {side: size[side] + abs(P) / d for side, d in parts.items()}


def influence_matrix(theta, t, weights):
    r"""``A[i, n] = sum_q weights[i, q] cos(n t[i, q])`` for n < N = len(theta), (N, N) complex.

    ``weights`` (N, 2Q) complex; the angle-addition blocks of the module docstring. For
    each collocation point i the blocks are one real matrix product: the rows
    :math:`(\mathrm{Re}\,w\cos n_0t,\ -\mathrm{Re}\,w\sin n_0t)` and their imaginary
    counterparts of every block :math:`n_0` (2 N/16 rows of 4Q) times
    :math:`(\cos jt;\ \sin jt)` (4Q × 16), so a few large products replace one small one
    per block; at most :data:`ROWS_PER_PRODUCT` collocation points at a time.
    """
    N = theta.size
    B = min(BASIS_BLOCK, N)
    n_blocks = -(-N // B)
    Q2 = t.shape[1]
    out = np.empty((N, n_blocks * B), complex)
    for i0 in range(0, N, ROWS_PER_PRODUCT):
        rows = slice(i0, min(N, i0 + ROWS_PER_PRODUCT))
        n = rows.stop - rows.start
        e1 = np.exp(1j * t[rows])
        E = np.empty((n, B, Q2), complex)                 # e^{i j t}, j < B
        E[:, 0] = 1.0
        for j in range(1, B):
            np.multiply(E[:, j - 1], e1, out=E[:, j])
        basis = np.concatenate([E.real, E.imag], axis=2)  # (n, B, 4Q): cos jt, then sin jt
        step = E[:, B - 1] * e1                           # e^{i B t}
        Z = np.empty((n, n_blocks, Q2), complex)          # e^{i n0 t}, n0 = 0, B, 2B, ...
        Z[:, 0] = 1.0
        for b in range(1, n_blocks):
            np.multiply(Z[:, b - 1], step, out=Z[:, b])
        # sum_q w (cos n0t cos jt - sin n0t sin jt), for the real and the imaginary part of w
        lhs = np.empty((n, n_blocks, 2, 2 * Q2))
        for k, part in enumerate((weights.real[rows][:, None], weights.imag[rows][:, None])):
            np.multiply(part, Z.real, out=lhs[:, :, k, :Q2])
            np.multiply(-part, Z.imag, out=lhs[:, :, k, Q2:])
        m = np.matmul(lhs.reshape(n, 2 * n_blocks, 2 * Q2), basis.transpose(0, 2, 1))
        m = m.reshape(n, n_blocks, 2, B)
        out[rows] = (m[:, :, 0] + 1j * m[:, :, 1]).reshape(n, n_blocks * B)
    return out[:, :N]


def build(cas, panels=None):
    """The influence matrix of ``cas`` by the reference rule, LU-factorised into ``cas._lu``
    (collocation points into ``cas._z``). ``panels``: F sampled on panels (True) or
    evaluated at every node (False); default, on panels from :data:`PANEL_MIN_NODES` nodes."""
    N = cas.n_points
    theta, t, wq, side_down = _quadrature(N, getattr(cas, "_reference_nodes", None))
    if panels is None:
        panels = t.size >= PANEL_MIN_NODES
    # z_i - z0 = (cos t - cos theta)/2, formed without cancellation
    delta = np.sin(0.5 * (theta[:, None] + t)) * np.sin(0.5 * (theta[:, None] - t))
    # a node that rounds onto its collocation point (|Delta| = 0, possible from about 300
    # nodes per side) carries a weight below rounding: it is left out
    live = delta != 0
    down, up = side_down & live, ~side_down & live
    at = {"down": delta[down], "up": -delta[up]}
    if panels:
        k = sample_sides(lambda p: kernel_minus_cauchy(cas, p, noise=True), at)
    else:
        k = kernel_minus_cauchy(cas, at)
    kr = np.zeros(delta.shape, complex)
    kr[down] = k["down"]
    kr[up] = k["up"]
    mat = influence_matrix(theta, t, wq * kr * (0.5 * (1 + np.cos(t))))
    # exact Cauchy part: P * int (1+cos t) cos(nt) / (cos t - cos theta) dt
    n = np.arange(N)
    th = theta[:, None]
    cau = np.sin(n * th) + 0.5 * np.sin((n + 1) * th) + 0.5 * np.sin(np.abs(n - 1) * th)
    mat = mat + cas._P * np.pi * cau / np.sin(th)
    cas._z = 0.5 * (1 - np.cos(theta))
    cas._lu = scipy.linalg.lu_factor(mat)
