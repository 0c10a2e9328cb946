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
:math:`A = L^2/(2R_s\Omega)` (:math:`R_s` from :mod:`rowcouple.modes`), and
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
:math:`\theta_i = (2i-1)\pi/2N`. The Cauchy part :math:`P/\Delta` is integrated
exactly (Glauert's integral); the rest, which holds the logarithmic singularity
and the jump at :math:`\Delta = 0`, with Gauss-Legendre rules graded towards
the collocation point on each side. Outgoing waves follow from the Fourier
transform of the loading, exact in Bessel functions. This is a spectral method
of equal or better accuracy than LINSUB's discrete vortices; see
``tests/test_cascade_convergence.py`` for the digits gained as N doubles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import scipy.linalg
import scipy.special

from . import _checks
from . import domain
from .errors import ResonanceError
from .kinematics import RESONANCE_TOL_DEG as _RESONANCE_TOL_DEG
from .kinematics import reduce_ibpa, reduce_ibpa_deg, resonance
from .modes import branch_root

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
        acc = np.repeat(c[:, kmax:kmax + 1], m.size, axis=1).astype(complex)
        for k in range(kmax - 1, -1, -1):  # Horner in mu
            acc = acc * m + c[:, k:k + 1]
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
        acc = np.zeros((P + 1, zf.size), complex)
        # Horner: sum_j z^j (R+1+j)^-p over j < J with max|z|^J < 1e-17 (J <= 57)
        J = int(np.ceil(-39.2 / np.log(np.abs(zf).max()))) + 1
        for j in range(J - 1, -1, -1):
            acc = acc * zf + float(R + 1 + j) ** -orders
        out[:, far] = acc * np.exp((R + 1) * mu[far])
    near = live & ~far
    if np.any(near):
        zn = z[near]
        li = _polylogs_exp(mu[near], P)
        part = np.zeros((P + 1, zn.size), complex)
        for n in range(R, 0, -1):  # Horner: sum_{n=1}^R z^n n^-p
            part = (part + float(n) ** -orders) * zn
        out[:, near] = li - part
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
    allow_large : bool, optional
        Lift the work limits of :mod:`rowcouple.domain` (λ, N, R and the kernel
        budget); by default a computation beyond them is refused with a
        :class:`~rowcouple.errors.DomainError` before anything is allocated.

    Raises
    ------
    ValueError
        For input outside the supported domain (:mod:`rowcouple.domain`).
    ResonanceError
        For β on a cut-on boundary (within 1e-7 deg), where the theory is singular.

    Notes
    -----
    The influence matrix is built and LU-factorised once; every excitation is
    one back-substitution. See the module docstring for every convention.

    Examples
    --------
    >>> cas = FlatPlateCascade(1.0, 0.0, 0.0, 0.0, 0.0)
    >>> round(cas.response("plunge").lift.real, 4)  # Weinig: -0.9568
    -0.9568
    """

    def __init__(self, space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg,
                 n_points=None, n_modes=None, *, allow_large=False):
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
        domain.check_cascade(self.space_chord, self.mach, self.reduced_frequency, self.n_points,
                             self.n_modes, allow_large=_checks.flag("allow_large", allow_large))
        self._check_resonance()
        self._setup_modes()
        self._build()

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
        d = self._mode_arrays(np.array([m]))
        return {
            "m": float(m),
            "rs": complex(d["rs"][0]),
            "cut_on": bool(d["cut_on"][0]),
            "down": {k: complex(v[0]) for k, v in d["down"].items()},
            "up": {k: complex(v[0]) for k, v in d["up"].items()},
        }

    def _asymptotic(self, side, sigma):
        """Series in u = 1/m of A(u) and kappa(u) = K/m for m -> sigma*inf."""
        lam, M, xi = self.reduced_frequency, self.mach, self.stagger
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
        return A, kappa

    def _setup_modes(self):
        s, beta = self.space_chord, self.beta
        R = self.n_modes
        r = np.arange(-R, R + 1)
        self._modes = self._mode_arrays((beta + 2 * np.pi * r) / s)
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
        A, kap = self._asymptotic(side, sigma)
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
        h = sigma * self.space_chord / (2 * np.pi)
        b = sigma * self.beta / (2 * np.pi)
        C = np.zeros((P + 1, P + 1), complex)
        C[0] = AE[0]
        for p in range(1, P + 1):
            for k in range(1, p + 1):
                j = p - k
                C[p] += AE[k] * h**k * (-1) ** j * math.comb(k + j - 1, j) * b**j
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
        N = self.n_points
        theta, t, wq, side_down = _quadrature(N)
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

    def response(self, excitation: str, axis: float = 0.0, r: int = 0) -> CascadeResponse:
        """Solve for one excitation: 'plunge', 'pitch' (about ``axis``), 'gust',
        'acoustic_up' or 'acoustic_down' (incident mode ``r``)."""
        coeffs = self.solve_upwash(self.upwash(excitation, axis=axis, r=r))
        return CascadeResponse(self, excitation, coeffs)


@lru_cache(maxsize=32)
def _quadrature(N):
    """Collocation angles and graded Gauss-Legendre nodes on both sides of each."""
    theta = (2 * np.arange(1, N + 1) - 1) * np.pi / (2 * N)
    Q = max(40, N // 2 + 24)  # measured: < 1e-8 change against Q = 120 (tests)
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
