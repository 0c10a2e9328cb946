r"""The cascade's kernel on one side, sampled once on adaptive Chebyshev panels.

The reference rule (:mod:`rowcouple.isolated.reference`, ``kernel="reference"``) needs the
kernel minus its Cauchy part, :math:`F_\pm(|\Delta|) = \mathcal K(\pm|\Delta|) - P/(\pm|\Delta|)`,
at every graded Gauss node of every collocation point: N × 2Q distinct distances
(53,248 at N = 208), each a sum over 2R + 1 exact modes (171 there) and the closed-form
tail. Evaluated there directly, that sum was most of a reference build's time (0.9 of
1.4 s at N = 208) and its largest array (N × 2Q × (2R + 1) complex numbers, 146 MB).

:math:`F_\pm` is a function of one variable, analytic on (0, 1] (its nearest
singularities are the logarithm at Δ = 0 and the neighbouring blades' images off the
real axis), so it is sampled instead on panels of :math:`|\Delta|`, interpolated
on each by a Chebyshev polynomial of degree :data:`PANEL_ORDER` − 1, and the
interpolants are evaluated at the nodes (Clenshaw's recurrence):

* the panels start dyadic, :math:`[2^{-j-1}, 2^{-j}]\,|\Delta|_{\max}` for j < :data:`DYADIC_LEVELS`
  (fewer where the smallest distance asked for is reached sooner): the logarithm at 0
  then sits at the same relative distance −3 from each panel's centre (Bernstein
  ellipse ρ = 3 + √8, so 24 points reach ρ^{-24} ≈ 4e-19);
* a panel is halved until its last two Chebyshev coefficients are below :data:`PANEL_TOL`
  of the largest sample of its side, or below :data:`NOISE_FACTOR` roundings of the
  terms its values sum: the values' own rounding noise, which halving would not lower,
  is the floor (at high λM/(1 − M²) the tail's cancelling terms put it at 1e-13 to 1e-10
  of the largest value, for the direct evaluation alike). The oscillation, up to
  λ/(1 − M) per chord, and the decaying modes near Δ = 0 are resolved that way;
* distances below the first panel, and on any panel still unresolved after
  :data:`MAX_PANELS` panels, are evaluated directly.

The interpolants reproduce a function known in closed form to 2e-14 of its largest value,
and the cascades built on them equal those built with the kernel at every node to 1e-13
where the kernel's terms do not cancel, and within its rounding noise where they do
(``tests/test_kernel_panels.py``); the quadrature, and so the rule's own error, is
unchanged.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

#: Chebyshev points per panel.
PANEL_ORDER = 24
#: Most dyadic panels towards Delta = 0 before the direct evaluation takes over.
DYADIC_LEVELS = 40
#: A panel is accepted when its last two Chebyshev coefficients are below this fraction
#: of the largest sample of its side.
PANEL_TOL = 2e-16
#: A panel is also accepted when its last two coefficients are within NOISE_FACTOR
#: roundings of the terms its values sum (the values' own noise: halving the panel would
#: not lower it).
NOISE_FACTOR = 8.0
_EPS = float(np.finfo(float).eps)
#: Most panels per side (a bound on the bisection; beyond it the nodes are evaluated directly).
MAX_PANELS = 4096

__all__ = ["sample_sides", "PANEL_ORDER", "DYADIC_LEVELS", "PANEL_TOL", "NOISE_FACTOR", "MAX_PANELS"]


@lru_cache(maxsize=None)
def _reference_panel(n):
    """First-kind Chebyshev points of [-1, 1] and the values-to-coefficients matrix."""
    ang = (2 * np.arange(n) + 1) * np.pi / (2 * n)
    x = np.cos(ang)
    v2c = (2.0 / n) * np.cos(np.outer(np.arange(n), ang))
    v2c[0] *= 0.5
    for a in (x, v2c):
        a.setflags(write=False)
    return x, v2c


def _samples(lo, hi, x):
    """Sample distances of each panel [lo, hi] at the reference points x: (n_panels, n)."""
    return 0.5 * (hi + lo)[:, None] + 0.5 * (hi - lo)[:, None] * x[None, :]


def _fit(evaluate, sides, xmax, xmin=0.0):
    """Panels (lo, hi) and their Chebyshev coefficients for each of ``sides``.

    ``evaluate`` maps {side: distances > 0} to ({side: F values}, {side: sizes of the
    terms each value sums}); all sides are fitted together (one call per round of
    bisection).
    """
    n = PANEL_ORDER
    x, v2c = _reference_panel(n)
    levels = DYADIC_LEVELS if xmin <= 0 else int(min(DYADIC_LEVELS, max(1, np.ceil(np.log2(xmax / xmin)))))
    edges = xmax * 2.0 ** -np.arange(levels + 1, dtype=float)
    lo0, hi0 = edges[1:][::-1].copy(), edges[:-1][::-1].copy()
    todo = {side: (lo0, hi0) for side in sides}
    done = {side: ([], [], []) for side in sides}
    scale = {}
    while todo:
        vals, sizes = evaluate({side: _samples(lo, hi, x).ravel() for side, (lo, hi) in todo.items()})
        nxt = {}
        for side, (lo, hi) in todo.items():
            v = vals[side].reshape(lo.size, n)
            if side not in scale:
                scale[side] = max(float(np.abs(v).max()), 1e-300)
            coef = v @ v2c.T
            noise = NOISE_FACTOR * _EPS * sizes[side].reshape(lo.size, n).max(axis=1)
            ok = np.abs(coef[:, -2:]).max(axis=1) <= PANEL_TOL * scale[side] + noise
            n_done = sum(a.size for a in done[side][0])
            if n_done + lo.size > MAX_PANELS:
                coef[~ok] = np.nan  # give up refining: the nodes there are evaluated directly below
                ok[:] = True
            done[side][0].append(lo[ok])
            done[side][1].append(hi[ok])
            done[side][2].append(coef[ok])
            if not ok.all():
                mid = 0.5 * (lo[~ok] + hi[~ok])
                nxt[side] = (np.concatenate([lo[~ok], mid]), np.concatenate([mid, hi[~ok]]))
        todo = nxt
    out = {}
    for side, (los, his, coefs) in done.items():
        lo, hi, coef = np.concatenate(los), np.concatenate(his), np.concatenate(coefs)
        order = np.argsort(lo)
        out[side] = (lo[order], hi[order], coef[order])
    return out


def _evaluate_interpolant(lo, hi, coef, d):
    """The panel interpolants at distances d (inside the panels); NaN where a panel gave up."""
    j = np.clip(np.searchsorted(lo, d, side="right") - 1, 0, lo.size - 1)
    y = (2.0 * d - lo[j] - hi[j]) / (hi[j] - lo[j])
    c = np.ascontiguousarray(coef.T)               # (n, n_panels): coefficient k of every panel
    # Clenshaw's recurrence for sum_k c_k T_k(y), coefficient k gathered for each distance as needed
    b1 = np.zeros(d.size, complex)
    b2 = np.zeros(d.size, complex)
    for k in range(coef.shape[1] - 1, 0, -1):
        b1, b2 = 2.0 * y * b1 - b2 + c[k][j], b1
    return y * b1 - b2 + c[0][j]


def sample_sides(function, parts):
    r"""The values of ``function`` at the distances of ``parts``, through panel interpolants.

    Parameters
    ----------
    function : callable
        Maps {side: array of distances :math:`|\Delta| > 0`} to ({side: complex values}, {side: sizes}),
        each of the shape of its distances; the sizes are those of the terms each value
        sums (its rounding error is about 1e-16 of that). Vectorised, and smooth in :math:`|\Delta|` on
        (0, 1] up to a logarithm at 0 (the reference rule's :math:`F_\pm`).
    parts : dict
        {side: array of distances :math:`|\Delta| > 0`} where the values are wanted.

    Returns
    -------
    dict
        {side: values}, each the interpolant of its side (module docstring) or, below the
        panels and wherever the bisection gave up, ``function`` itself.
    """
    parts = {side: np.asarray(d, dtype=float) for side, d in parts.items() if np.size(d)}
    if not parts:
        return {}
    xmax = max(float(d.max()) for d in parts.values())
    xmin = min(float(d.min()) for d in parts.values())
    panels = _fit(function, tuple(parts), xmax, xmin)
    out, direct = {}, {}
    for side, d in parts.items():
        lo, hi, coef = panels[side]
        v = np.full(d.shape, np.nan, complex)
        inside = d >= lo[0]
        v[inside] = _evaluate_interpolant(lo, hi, coef, d[inside])
        out[side] = v
        miss = ~np.isfinite(v)
        if miss.any():
            direct[side] = (miss, d[miss])
    if direct:
        vals = function({side: dd for side, (_, dd) in direct.items()})[0]
        for side, (miss, _) in direct.items():
            out[side][miss] = vals[side]
    return out
