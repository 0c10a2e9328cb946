r"""Isolated infinite cascade of flat plates in subsonic compressible flow.

This is the unsteady aerodynamics behind Whitehead's LINSUB, written from the
theory: linearised potential (acoustic plus convected vorticity) disturbances of
a uniform subsonic stream through an infinite cascade of flat plates at zero
incidence.

Conventions (stated once, here; every other module refers to this list)
------------------------------------------------------------------------
* Time factor :math:`e^{i\omega t}`; reduced frequency is **chord based**,
  :math:`\lambda = \omega c / V`, V the relative inlet speed.
* Axes in the frame of the row: x axial and downstream, y tangential. The
  relative stream has Mach number M at stagger ξ: axial component
  :math:`M\cos\xi`, tangential component :math:`+M\sin\xi` along +y. The chord of
  every blade lies along the stream.
* Blade n has its leading edge at :math:`(0, n s)` and carries phase
  :math:`n\beta` (IBPA β). Disturbances are :math:`\exp i(\omega t + kx + my)`;
  the mode r has :math:`\beta_r = \hat\beta + 2\pi r`, :math:`m_r = \beta_r/s`,
  where :math:`\hat\beta` is β reduced to (−180°, 180°].
* Chordwise coordinate :math:`z = X/c` from the leading edge (0) to the trailing
  edge (1); the blade normal **n** points to +Y, with
  :math:`X = x\cos\xi + y\sin\xi`, :math:`Y = -x\sin\xi + y\cos\xi`.
* Normalisation: lengths by c, velocities by V, pressures and forces by
  :math:`\rho V^2` (force per unit span by :math:`\rho V^2 c`, moment by
  :math:`\rho V^2 c^2`). The blade loading :math:`f(z)` is the normal force per
  unit chord on the blade, positive along +n (i.e. the pressure below minus the
  pressure above). Lift :math:`\int_0^1 f\,dz`, moment
  :math:`\int_0^1 (z - z_a) f\,dz` about the axis :math:`z_a`, positive in the
  sense that turns +X towards +n.
* Motions: plunge (bending) is per unit blade velocity along +n over V (normal
  velocity 1 along the chord); pitch is per unit angle about :math:`z_a`, the
  blade displaced by :math:`\alpha (z - z_a)` along +n, so the fluid at the blade
  must move with normal velocity :math:`1 + i\lambda(z - z_a)`.
* Incident vortical gust: its own velocity normal to the chord is
  :math:`e^{-i\lambda z}` (over V) on the reference blade, phase nβ on blade n.
* Incident acoustic wave of mode r: pressure :math:`e^{i(kx + m_r y)}` over
  :math:`\rho V^2`, phase zero at the reference blade's leading edge, k the
  upstream-running (``"up"``) or downstream-running (``"down"``) root.
* Outgoing acoustic waves: pressure amplitude over :math:`\rho V^2` of
  :math:`e^{i(kx + m_r y)}` referred to the reference leading edge, scattered
  part only. Outgoing vorticity ("wake"): the strength over V of the shed vortex
  sheet referred to the leading-edge phase, :math:`i\lambda\int_0^1 f e^{i\lambda z}dz`.

Method
------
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
:math:`|r| > R` are replaced by their large-|m| expansion to
:math:`O(m^{-6})` (computed as a power series), summed in closed form with
:math:`\sum z^n = z/(1-z)`, :math:`-\log(1-z)` and the polylogarithms
:math:`\mathrm{Li}_p(z)`, :math:`p \le 6`, so the truncation error falls like
:math:`R^{-7}` and the Cauchy and logarithmic singularities are carried exactly.
The tail :math:`\sum_{n>R} z^n n^{-p}` is summed directly where :math:`|z| < 1/2`
(and skipped where it is below rounding), and as the polylogarithm minus its
first R terms only near the singularity: subtracting large closed forms
everywhere loses digits at high Mach number.

The loading is :math:`f = \cot(\theta/2)\sum_{n<N} c_n\cos n\theta`,
:math:`z = (1-\cos\theta)/2` (square-root edge singularity, Kutta condition at
the trailing edge built in). Equations are collocated at the Chebyshev points
:math:`\theta_i = (2i-1)\pi/2N`. With :math:`z_0 = (1-\cos t)/2`,
:math:`f\,dz_0 = b_n(t)\,dt`, :math:`b_n = \cos nt\,(1+\cos t)/2`, and
:math:`\Delta_i(t) = z_i - z_0 = (\cos t - \cos\theta_i)/2`, the influence matrix is
:math:`\int_0^\pi \mathcal K(\Delta_i(t))\,b_n(t)\,dt`; :math:`t < \theta_i` is the
downstream side (Δ > 0). Outgoing waves follow from the Fourier transform of the
loading, exact in Bessel functions. This is a spectral method of equal or better
accuracy than LINSUB's discrete vortices; see ``tests/test_cascade_convergence.py``
for the digits gained as N doubles.

Product integration (the default kernel)
----------------------------------------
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

*The rule.* :math:`R_\pm` and :math:`g_\pm` are sampled at Q first-kind Chebyshev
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

*The size Q* is predicted from the Bernstein ellipse through the nearest blade image
and from the oscillation (wavenumbers up to about λ/(1 − M)), then checked: the last
Chebyshev coefficients of every :math:`R_\pm, g_\pm` must be below 1e-14 of the
largest, else Q grows.

*Conditioning.* The log coefficient of the truncated tail series grows along the
chord when :math:`\lambda M/(1-M^2)` is large (its u-series coefficients grow like
that power), and :math:`R_\pm` then cancels :math:`g_\pm\log|\Delta|`: the split
costs the ratio :math:`\max|g\log|\Delta|| / \max|\mathcal K - P/\Delta|` in digits
(3e2 for the configuration-II stator at λ = 16.32, which keeps 1e-12; 1e20 at
M = 0.95, λ = 2π). Above 1e4 the cascade uses the reference kernel instead
(``kernel_used`` says which).

*IBPA batches.* The tail sums depend on μ (κ0 from the λ, M, ξ series) and on R,
not on β; the Chebyshev points are shared by all collocation points and all IBPAs,
so :meth:`FlatPlateCascade.batch` evaluates them once for a batch, and per IBPA only
the 2R + 1 exact modes, the :math:`C_{pq}` and the prefactors.

*The reference kernel* (``kernel="reference"``): the Cauchy part is subtracted and
integrated exactly as above; the rest, which holds the logarithmic singularity and
the jump at Δ = 0, with Gauss-Legendre rules graded towards the collocation point
on each side (:math:`\max(40, N/2 + 24)` nodes per side, at N × 2Q distinct points).
Its quadrature error is 1e-7 to 1e-9 of the largest table entry at the default N;
with 200 nodes per side it agrees with the product kernel to 2e-12 or better
(``tests/test_cascade_product.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from collections import OrderedDict
from functools import lru_cache

import numpy as np
import scipy.linalg
import scipy.special

from rowcouple.base import checks as _checks
from rowcouple.base import domain
from rowcouple.base.errors import ResonanceError
from rowcouple.flow.kinematics import RESONANCE_TOL_DEG as _RESONANCE_TOL_DEG
from rowcouple.flow.kinematics import reduce_ibpa, reduce_ibpa_deg, resonance
from rowcouple.base.threads import one_blas_thread
from rowcouple.flow.modes import branch_root

__all__ = [
    "FlatPlateCascade",
    "CascadeResponse",
    "OutgoingWave",
    "default_points",
    "reduce_ibpa",
]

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


def _tail_sums(mu, R, P, log_weight=0.0):
    """T_p = sum_{n > R} exp(n mu) n^-p for p = 0..P, vectorised; Re(mu) < 0.

    Zero where the tail, times the weight exp(log_weight) it is multiplied by, is
    below rounding (z = exp(mu)); a direct sum where |z| < 1/2; otherwise the
    polylogarithms minus their first R terms.
    """
    mu = np.asarray(mu, dtype=complex)
    out = np.zeros((P + 1,) + mu.shape, complex)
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
    near = live & ~far
    if np.any(near):
        zn = z[near]
        li = _polylogs_exp(mu[near], P)
        part = (_inverse_powers(1, R, P) @ _powers(zn, R)) * zn if R > 0 else 0.0  # sum_{n=1}^R z^n n^-p
        out[:, near] = li - part
    return out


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


def default_points(mach: float, reduced_frequency: float) -> int:
    r"""Collocation points that give at least six significant digits.

    The loading oscillates along the chord with the wavenumbers of the
    convected wake (λ) and of the upstream-running acoustic wave (about
    λM/(1-M)); the count grows linearly with their sum λ/(1-M). Measured (see
    ``tests/test_cascade_convergence.py``): with this choice every table entry
    agrees with N = 160 to better than 1e-6 of the largest entry.
    """
    scale = reduced_frequency / (1.0 - mach)
    return int(min(320, max(16, 8 * int(np.ceil((16 + 1.1 * scale) / 8)))))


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


def _mode_dict(m, d):
    """The public dict of :meth:`FlatPlateCascade.mode` from one-element mode arrays."""
    return {
        "m": float(m),
        "rs": complex(d["rs"][0]),
        "cut_on": bool(d["cut_on"][0]),
        "down": {k: complex(v[0]) for k, v in d["down"].items()},
        "up": {k: complex(v[0]) for k, v in d["up"].items()},
    }


@dataclass(frozen=True)
class OutgoingWave:
    """One outgoing wave of a cascade response.

    Attributes
    ----------
    kind : str
        ``"up"`` (upstream-running acoustic), ``"down"`` (downstream-running
        acoustic) or ``"vorticity"``.
    r : int
        Mode index (``m_r = (beta_hat + 2 pi r)/s``).
    m : float
        Tangential wavenumber, [1/c].
    k : complex
        Axial wavenumber, [1/c].
    cut_on : bool
        Whether the wave propagates without decay.
    amplitude : complex
        Pressure over rho V^2 (acoustic) or sheet strength over V
        (vorticity, r = 0 only), referred to the reference leading edge.
    """

    kind: str
    r: int
    m: float
    k: complex
    cut_on: bool
    amplitude: complex


@dataclass(frozen=True)
class CascadeResponse:
    """Response of the cascade to one excitation (see module conventions).

    ``coefficients`` are the :math:`c_n` of the loading
    :math:`f = \\cot(\\theta/2)\\sum c_n \\cos n\\theta`.
    """

    cascade: "FlatPlateCascade"
    excitation: str
    coefficients: np.ndarray = field(repr=False)

    @property
    def lift(self) -> complex:
        """Normal force on the blade over rho V^2 c, positive along +n."""
        return complex(self.cascade.loads(self.coefficients)[0])

    def moment(self, axis: float = 0.0) -> complex:
        """Moment over rho V^2 c^2 about ``axis`` (fraction of chord from the LE)."""
        return complex(self.cascade.loads(self.coefficients, axis)[1])

    def pressure_jump(self, z) -> np.ndarray:
        """Loading f(z) over rho V^2 (pressure below minus above) at chord fractions z."""
        z = _checks.finite_array("z", z)
        if np.any((z <= 0) | (z > 1)):
            raise ValueError("z must lie in (0, 1]: the loading is singular at the leading edge")
        theta = np.arccos(1.0 - 2.0 * z)
        n = np.arange(len(self.coefficients))
        h = np.cos(np.multiply.outer(theta, n)) @ self.coefficients
        return h * np.sqrt((1.0 - z) / z)

    def loading_transform(self, K) -> np.ndarray:
        """:math:`\\tilde f(K) = \\int_0^1 f(z) e^{-iKz} dz` (exact for the expansion)."""
        return self.cascade._transform(np.asarray(K, dtype=complex)) @ self.coefficients

    @property
    def wake(self) -> complex:
        """Shed vortex-sheet strength over V, leading-edge phase (LINSUB's wake row)."""
        return complex(self.cascade.waves(self.coefficients)[0])

    def acoustic(self, direction: str, r: int = 0) -> complex:
        """Scattered acoustic pressure amplitude of mode r, ``direction`` 'up' or 'down'."""
        wake, up, down = self.cascade.waves(self.coefficients, r)
        return complex(up if _side(direction) == "up" else down)

    def outgoing_waves(self, r_range=range(-2, 3)) -> list[OutgoingWave]:
        """Every outgoing wave for the modes in ``r_range`` plus the wake (r = 0)."""
        out = []
        cas = self.cascade
        for r in r_range:
            mode = cas.mode(r)
            for d in ("up", "down"):
                out.append(
                    OutgoingWave(d, int(r), mode["m"], complex(mode[d]["k"]), bool(mode["cut_on"]),
                                 self.acoustic(d, r))
                )
        m0 = cas.mode(0)["m"]
        lam, xi = cas.reduced_frequency, cas.stagger
        k_v = -(lam + m0 * np.sin(xi)) / np.cos(xi)
        out.append(OutgoingWave("vorticity", 0, m0, complex(k_v), True, self.wake))
        return out


def _whole(name, value, lowest):
    """An integer parameter >= ``lowest`` (NaN, inf and fractions rejected)."""
    x = _checks.finite(name, value)
    if x != int(x) or x < lowest:
        raise ValueError(f"{name} must be an integer >= {lowest}, got {value!r}")
    return int(x)


def _side(direction: str) -> str:
    if direction not in ("up", "down"):
        raise ValueError(f"direction must be 'up' or 'down', got {direction!r}")
    return direction


class FlatPlateCascade:
    """Linearised unsteady flow through an infinite cascade of flat plates.

    Parameters
    ----------
    space_chord : float
        Blade spacing over chord s/c, > 0, [-].
    stagger_deg : float
        Stagger angle ξ, in (-90, 90), [deg]; the stream has tangential
        component +M sin ξ.
    mach : float
        Relative inlet Mach number, 0 <= M < 1, [-].
    reduced_frequency : float
        Chord-based reduced frequency λ = ωc/V >= 0, [-]. λ = 0 is the limit
        λ → 0+ of the unsteady theory (the steady flow reached from rest): at
        β = 0 with stagger and M > 0 it keeps the uniform disturbance carried
        upstream by the m = 0 acoustic wave, so it differs from a steady
        cascade computed with the inlet flow held fixed.
    ibpa_deg : float
        Interblade phase angle β, [deg]; blade n carries phase nβ.
    n_points : int, optional
        Number of collocation points N (default from :func:`default_points`).
    n_modes : int, optional
        Modes |r| <= R summed exactly before the asymptotic tail (default
        grows with λ M s).
    kernel : {"product", "reference"}, optional
        How the influence matrix is integrated: product integration with cached
        per-N tensors (default), or the graded Gauss-Legendre quadrature kept as
        the reference (module docstring). Where the product split is
        ill-conditioned the default uses the reference; ``kernel_used`` records it.
    allow_large : bool, optional
        Lift the work limits of :mod:`rowcouple.base.domain` (λ, N, R and the kernel
        budget); by default a computation beyond them is refused with a
        :class:`~rowcouple.base.errors.DomainError` before anything is allocated.

    Raises
    ------
    ValueError
        For input outside the supported domain (:mod:`rowcouple.base.domain`).
    ResonanceError
        For β on a cut-on boundary (within 1e-7 deg), where the theory is singular.

    Notes
    -----
    The influence matrix is built and LU-factorised once; every excitation is
    one back-substitution. See the module docstring for every convention.
    :meth:`batch` builds one cascade per IBPA in one pass.

    Examples
    --------
    >>> cas = FlatPlateCascade(1.0, 0.0, 0.0, 0.0, 0.0)
    >>> round(cas.response("plunge").lift.real, 4)  # Weinig: -0.9568
    -0.9568
    """

    @one_blas_thread
    def __init__(self, space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg,
                 n_points=None, n_modes=None, kernel="product", *, allow_large=False,
                 _defer_build=False):
        self.space_chord = _checks.positive("space_chord", space_chord)
        self.stagger_deg = _checks.in_open_interval("stagger_deg", stagger_deg, -90.0, 90.0)
        self.mach = _checks.mach("mach", mach)
        self.reduced_frequency = _checks.nonnegative("reduced_frequency", reduced_frequency)
        self.ibpa_deg = _checks.finite("ibpa_deg", ibpa_deg)
        self.stagger = np.radians(self.stagger_deg)
        self.beta = float(np.radians(reduce_ibpa_deg(self.ibpa_deg)[0]))
        if n_points is None:
            n_points = default_points(self.mach, self.reduced_frequency)
        self.n_points = _whole("n_points", n_points, 4)
        if n_modes is None:
            s, lam, M = self.space_chord, self.reduced_frequency, self.mach
            n_modes = 8 + int(np.ceil(4.0 * lam * s * (1 + M) / (2 * np.pi * (1 - M * M))))
        self.n_modes = _whole("n_modes", n_modes, 0)
        self.kernel_method = _kernel_method(kernel)
        domain.check_cascade(self.space_chord, self.mach, self.reduced_frequency, self.n_points,
                             self.n_modes, allow_large=_checks.flag("allow_large", allow_large))
        self._check_resonance()
        self._setup_modes()
        if not _defer_build:
            _build_many([self])

    @classmethod
    @one_blas_thread
    def batch(cls, space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg,
              n_points=None, n_modes=None, kernel="product", *, allow_large=False):
        """One cascade per IBPA of ``ibpa_deg`` (array, [deg]), built in one batched pass.

        Same geometry, Mach number, reduced frequency and resolution for all; with the
        product kernel the tail sums (which do not depend on the IBPA) are evaluated
        once and the influence matrices are formed and factorised together. Returns a
        list, one :class:`FlatPlateCascade` per IBPA, equal to building them one by one.
        """
        ibpas = np.atleast_1d(_checks.numeric_array("ibpa_deg", ibpa_deg))
        if ibpas.ndim != 1:
            raise ValueError(f"ibpa_deg must be a scalar or a 1-D array, got shape {ibpas.shape}")
        out = [cls(space_chord, stagger_deg, mach, reduced_frequency, float(b), n_points=n_points,
                   n_modes=n_modes, kernel=kernel, allow_large=allow_large, _defer_build=True)
               for b in ibpas]
        _build_many(out)
        return out

    # ------------------------------------------------------------------
    def _check_resonance(self):
        hit = resonance(self.space_chord, self.stagger, self.mach, self.reduced_frequency, self.beta)
        if hit is not None and hit[2] < _RESONANCE_TOL_DEG:
            r, edge, dist = hit
            raise ResonanceError(
                f"ibpa_deg = {self.ibpa_deg!r} lies on the acoustic resonance of mode r = {r} "
                f"(cut-on boundary at beta = {np.degrees(edge):.9g} deg, "
                f"{dist:.2g} deg away); the linear theory is singular there: move ibpa_deg by "
                f"more than {_RESONANCE_TOL_DEG:g} deg",
                ibpa_deg=self.ibpa_deg, r=r, boundary_deg=float(np.degrees(edge)), distance_deg=dist)

    def _mode_arrays(self, m):
        """Exact per-mode quantities for tangential wavenumbers m [1/c]."""
        m = np.asarray(m, dtype=float)
        lam, M, xi = self.reduced_frequency, self.mach, self.stagger
        cs, sn = np.cos(xi), np.sin(xi)
        mx, my = M * cs, M * sn
        rs, cut_on = branch_root(lam * M, m, mx, my)
        w = lam * M + my * m
        den = 1.0 - mx * mx
        out = {"m": m, "rs": rs, "cut_on": cut_on}
        zero = m == 0.0
        for side, sgn in (("down", -1.0), ("up", 1.0)):
            k = (mx * w + sgn * rs) / den
            K = cs * k + sn * m
            L = -sn * k + cs * m
            om = lam + K
            with np.errstate(divide="ignore", invalid="ignore"):
                A = L * L / (2.0 * rs * om)
            if np.any(zero):
                # m = 0: exact limit, valid for every lambda >= 0 and M >= 0.
                k0 = (lam * M / (1.0 + mx)) * (-1.0) if side == "down" else lam * M / (1.0 - mx)
                A0 = sn * sn * M / (2.0 * (1.0 + mx)) if side == "down" else sn * sn * M / (2.0 * (1.0 - mx))
                k = np.where(zero, k0, k)
                K = np.where(zero, cs * k0, K)
                L = np.where(zero, -sn * k0, L)
                A = np.where(zero, A0, A)
            out[side] = {"k": k, "K": K, "L": L, "A": A}
        return out

    def mode(self, r: int) -> dict:
        """Wavenumbers and branch of mode r (see module conventions)."""
        m = (self.beta + 2 * np.pi * r) / self.space_chord
        cache = self.__dict__.setdefault("_mode_cache", {})
        d = cache.get(m)
        if d is None:
            d = cache[m] = self._mode_arrays(np.array([m]))
        return _mode_dict(m, d)

    def _asymptotic(self, side, sigma):
        """Series in u = 1/m of A(u) and kappa(u) = K/m for m -> sigma*inf."""
        return _asymptotic_series(self.reduced_frequency, self.mach, self.stagger, side, sigma)

    def _setup_modes(self):
        s, beta = self.space_chord, self.beta
        R = self.n_modes
        r = np.arange(-R, R + 1)
        self._modes = self._mode_arrays((beta + 2 * np.pi * r) / s)
        md = self._modes  # mode(0) served from the same arrays (index R)
        self._mode_cache = {beta / s: {
            "m": md["m"][R:R + 1], "rs": md["rs"][R:R + 1], "cut_on": md["cut_on"][R:R + 1],
            "down": {k: v[R:R + 1] for k, v in md["down"].items()},
            "up": {k: v[R:R + 1] for k, v in md["up"].items()}}}
        lam, xi = self.reduced_frequency, self.stagger
        a = lam * s * np.cos(xi)
        b = lam * s * np.sin(xi) + beta
        # nu = (lam/2) sinh a / (cosh a - cos b), written without overflow
        e = np.exp(-a)
        den = np.expm1(-a) ** 2 + 4.0 * e * np.sin(0.5 * b) ** 2
        if den == 0.0:
            self._nu = np.cos(xi) / s  # steady, beta = 0: limit lambda -> 0
        else:
            self._nu = -0.5 * lam * np.expm1(-2.0 * a) / den
        self._tails = {}
        for side in ("down", "up"):
            for sigma in (1.0, -1.0):
                self._tails[side, sigma] = self._asymptotic(side, sigma)
        # Cauchy coefficient P from the leading terms (both sides agree)
        P = {}
        for side in ("down", "up"):
            Ap, kp = self._tails[side, 1.0]
            Am, km = self._tails[side, -1.0]
            P[side] = (Am[0] / km[0] - Ap[0] / kp[0]) / (2j * np.pi)
        self._P = P["down"]
        self._P_up = P["up"]

    def kernel(self, delta) -> np.ndarray:
        """Induced normal velocity at distance ``delta`` (chords, downstream > 0)
        from a unit force sheet element on the fluid, all blades included."""
        delta = np.asarray(delta, dtype=float)
        out = np.empty(delta.shape, complex)
        pos = delta > 0
        out[pos] = self._kernel_side(delta[pos], "down")
        out[~pos] = self._kernel_side(delta[~pos], "up")
        return out

    def _side_tables(self, side):
        """Exact modes |r| <= R of one side, and the tail series for r > R and r < -R.

        The kernel on one side is ``sum_r A_r exp(i K_r d)`` over |r| <= R plus, for
        each sign of m, ``exp(i(kappa0 beta/s + kappa1) d) sum_p C_p(d) T_p(z)``
        with ``T_p(z) = sum_{n>R} z^n n^-p`` (see :func:`_tail_sums`).
        """
        cache = self.__dict__.setdefault("_tables", {})
        if side in cache:
            return cache[side]
        md = self._modes[side]
        closed = [(sigma,) + self._tail_series(side, sigma) for sigma in (1.0, -1.0)]
        tab = (md["K"], md["A"], closed)
        cache[side] = tab
        return tab

    def _tail_series(self, side, sigma):
        """Coefficients C[p, q] of the term ~ exp(i(kappa0 m + kappa1) d) sum C[p,q] d^q n^-p."""
        P = _TAIL_ORDER
        AE, kap = _tail_products(self.reduced_frequency, self.mach, self.stagger, side, sigma)
        h = sigma * self.space_chord / (2 * np.pi)
        b = sigma * self.beta / (2 * np.pi)
        C = np.zeros((P + 1, P + 1), complex)
        C[0] = AE[0]
        # C[p] = sum_{k=1..p} AE[k] h^k (-b)^(p-k) binom(p-1, p-k)
        C[1:] = _tail_mix(P, h, b) @ AE
        return C, kap

    def _kernel_side(self, d, side):
        return self._kernel_sides({side: np.asarray(d, dtype=float)})[side]

    def _kernel_sides(self, parts):
        """Kernel on each side; ``parts`` maps 'down'/'up' to arrays of d.

        The tail sums of all sides and both signs of m are evaluated in one
        vectorised call.
        """
        s, beta = self.space_chord, self.beta
        vals, mus, pres, logs = {}, [], [], []
        for side, d in parts.items():
            K, A, closed = self._side_tables(side)
            vals[side] = np.exp(1j * np.multiply.outer(d, K)) @ A
            dq = d[None, :] ** np.arange(_TAIL_ORDER + 1)[:, None]
            for sigma, C, kap in closed:
                mus.append(sigma * 2j * np.pi * kap[0] * d / s)
                pre, w = np.exp(1j * (kap[0] * beta / s + kap[1]) * d), C @ dq
                pres.append((side, pre, w))
                logs.append(np.log(np.abs(pre) * np.abs(w).sum(axis=0) + 1e-300))
        T = _tail_sums(np.concatenate(mus), self.n_modes, _TAIL_ORDER, np.concatenate(logs))
        start = 0
        for side, pre, w in pres:
            n = pre.size
            vals[side] = vals[side] + pre * np.sum(w * T[:, start:start + n], axis=0)
            start += n
        for side, d in parts.items():
            vals[side] = vals[side] / s
            if side == "down":
                vals[side] = vals[side] + self._nu * np.exp(-1j * self.reduced_frequency * d)
        return vals

    # ------------------------------------------------------------------
    def _build(self):
        """Reference kernel: the graded Gauss-Legendre quadrature (module docstring)."""
        N = self.n_points
        theta, t, wq, side_down = _quadrature(N, getattr(self, "_reference_nodes", None))
        z_i = 0.5 * (1 - np.cos(theta))
        # z_i - z0 = (cos t - cos theta)/2, formed without cancellation
        delta = np.sin(0.5 * (theta[:, None] + t)) * np.sin(0.5 * (theta[:, None] - t))
        kr = np.empty(delta.shape, complex)
        up = ~side_down
        k = self._kernel_sides({"down": delta[side_down], "up": delta[up]})
        kr[side_down] = k["down"] - self._P / delta[side_down]
        kr[up] = k["up"] - self._P / delta[up]
        n = np.arange(N)
        basis = np.cos(t[:, :, None] * n) * (0.5 * (1 + np.cos(t)))[:, :, None]
        mat = np.einsum("iq,iqn->in", wq * kr, basis)
        # exact Cauchy part: P * int (1+cos t) cos(nt) / (cos t - cos theta) dt
        th = theta[:, None]
        cau = np.sin(n * th) + 0.5 * np.sin((n + 1) * th) + 0.5 * np.sin(np.abs(n - 1) * th)
        mat = mat + self._P * np.pi * cau / np.sin(th)
        self._z = z_i
        self._lu = scipy.linalg.lu_factor(mat)

    def _transform(self, K):
        """Matrix T with (T c)(K) = int_0^1 f e^{-iKz} dz for each K."""
        K = np.atleast_1d(K)
        N = self.n_points
        zarg = 0.5 * K
        p = np.arange(N + 1)
        J = scipy.special.jv(p[None, :], zarg[:, None]) * (1j ** p)[None, :]
        n = np.arange(N)
        T = J[:, n] + 0.5 * J[:, n + 1] + 0.5 * J[:, np.abs(n - 1)]
        T = 0.5 * np.pi * np.exp(-0.5j * K)[:, None] * T
        return T[0] if T.shape[0] == 1 and np.ndim(K) == 1 and len(K) == 1 else T

    # ------------------------------------------------------------------
    def solve_upwash(self, upwash) -> np.ndarray:
        """Loading coefficients for a required induced normal velocity w(z).

        ``upwash`` is a callable of z (chord fraction) or an array of its values at
        the collocation points (as :meth:`upwash` returns), possibly with trailing columns.
        """
        w = upwash(self._z) if callable(upwash) else np.asarray(upwash, dtype=complex)
        return scipy.linalg.lu_solve(self._lu, -np.asarray(w, dtype=complex))

    @property
    def collocation_points(self) -> np.ndarray:
        """The collocation points z_i on the chord, [c] from the leading edge (a copy)."""
        return self._z.copy()

    def upwash(self, excitation: str, axis: float = 0.0, r: int = 0) -> np.ndarray:
        """Required induced normal velocity at the collocation points (see conventions)."""
        z = self._z
        lam = self.reduced_frequency
        if excitation == "plunge":
            return np.ones_like(z, dtype=complex)
        if excitation == "pitch":
            axis = _checks.finite("axis", axis)
            return 1.0 + 1j * lam * (z - axis)
        if excitation == "gust":
            return -np.exp(-1j * lam * z)
        if excitation in ("acoustic_up", "acoustic_down"):
            side = excitation.split("_")[1]
            mode = self.mode(int(r))[side]
            om = lam + mode["K"]
            if om == 0:
                return np.zeros_like(z, dtype=complex)
            return mode["L"] * np.exp(1j * mode["K"] * z) / om
        raise ValueError(
            "excitation must be one of 'plunge', 'pitch', 'gust', 'acoustic_up', 'acoustic_down', "
            f"got {excitation!r}"
        )

    def loads(self, coefficients, axis: float = 0.0):
        """Lift (per rho V^2 c) and moment about ``axis`` (per rho V^2 c^2) of loading
        coefficients; ``coefficients`` may carry one column per excitation."""
        axis = _checks.finite("axis", axis)
        c = np.asarray(coefficients)
        lift = 0.5 * np.pi * (c[0] + 0.5 * c[1])
        return lift, np.pi / 8 * c[0] - np.pi / 16 * c[2] - axis * lift

    def waves(self, coefficients, r: int = 0):
        """Outgoing waves of loading coefficients: the shed wake (sheet strength over
        V) and the scattered upstream and downstream pressures of mode r (over
        rho V^2), all referred to the reference leading edge (see conventions)."""
        c = np.asarray(coefficients)
        mode = self.mode(r)
        lam = self.reduced_frequency
        T = self._transform(np.array([-lam, mode["up"]["K"], mode["down"]["K"]]))
        # rs = 0 only for the degenerate m = 0 mode (steady or incompressible): no wave
        scale = 0.0 if mode["rs"] == 0 else 1.0 / (2.0 * mode["rs"] * self.space_chord)
        return (1j * lam * (T[0] @ c), mode["up"]["L"] * scale * (T[1] @ c),
                mode["down"]["L"] * scale * (T[2] @ c))

    @one_blas_thread
    def response(self, excitation: str, axis: float = 0.0, r: int = 0) -> CascadeResponse:
        """Solve for one excitation: 'plunge', 'pitch' (about ``axis``), 'gust',
        'acoustic_up' or 'acoustic_down' (incident mode ``r``)."""
        coeffs = self.solve_upwash(self.upwash(excitation, axis=axis, r=r))
        return CascadeResponse(self, excitation, coeffs)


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
# Product-integration kernel (the default; see the module docstring)
# --------------------------------------------------------------------------

_KERNELS = ("product", "reference")
_FACTORIALS = np.array([float(math.factorial(k)) for k in range(_TAIL_ORDER + 1)])
#: Chebyshev sizes tried per side, smallest first, until the coefficients have decayed.
_CHEB_SIZES = (32, 48, 64, 80, 96, 128, 160, 192, 256, 384)
_CHEB_TOL = 1e-14  # last coefficients of R and g, relative to their largest value
#: Largest ratio max|g log|Delta|| / max|K - P/Delta| accepted by the product kernel.
_SPLIT_COND_MAX = 1e4
#: Size limit of the per-(N, Q) tensor cache (least recently used entries go first).
TENSOR_CACHE_BYTES = 128 * 2**20
_TENSORS: "OrderedDict[tuple[int, int], np.ndarray]" = OrderedDict()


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


def _product_values(cascades, Q):
    """[R_down, g_down, R_up, g_up] at the Chebyshev nodes for each cascade, (nb, 4Q), and
    whether their Chebyshev coefficients have decayed to :data:`_CHEB_TOL`.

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
    # conditioning of the split: how much larger the log part is than the kernel itself
    glog = max(np.abs(g[0] * logd).max(), np.abs(g[1] * logd).max())
    size = max(np.abs(R_down + g[0] * logd).max(), np.abs(R_up + g[1] * logd).max(), 1e-300)
    return V, decay, float(glog / size)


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


def _build_product(cascades):
    """Product-integration build; falls back to the reference kernel where the split
    K = P/Delta + g log|Delta| + R is ill-conditioned (see the module docstring)."""
    N = cascades[0].n_points
    need = _predicted_size(cascades[0])
    Q = next((q for q in _CHEB_SIZES if q >= 1.05 * need), _CHEB_SIZES[-1])
    V, decay, cond = _product_values(cascades, Q)
    if cond > _SPLIT_COND_MAX:
        for c in cascades:
            c.kernel_used = "reference"
            c._build()
        return
    if decay > _CHEB_TOL:
        # geometric decay of the coefficients: predict the size that reaches the tolerance
        need = Q * np.log(_CHEB_TOL) / np.log(min(decay, 0.5)) if decay > 0 else Q
        for Q in (q for q in _CHEB_SIZES if q > Q and q >= 0.9 * need):
            V, decay, cond = _product_values(cascades, Q)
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
