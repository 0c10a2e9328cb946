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
The blades act on the fluid with a force sheet :math:`-f(z)` along n; the normal
velocity it induces on the reference chord is an integral of f against the
cascade's kernel, one term per mode r and the vortical wake summed exactly
(:mod:`rowcouple.isolated.kernel`). The loading is expanded as
:math:`f = \cot(\theta/2)\sum_{n<N} c_n\cos n\theta`, :math:`z = (1-\cos\theta)/2`
(square-root edge singularity, Kutta condition at the trailing edge built in), and
the equation is collocated at the Chebyshev points :math:`\theta_i = (2i-1)\pi/2N`:
one N x N influence matrix per cascade, built once and LU-factorised
(:mod:`rowcouple.isolated.batched` builds those of many IBPAs together). Outgoing
waves follow from the Fourier transform of the loading, exact in Bessel functions.
This is a spectral method of equal or better accuracy than LINSUB's discrete
vortices; see ``tests/test_cascade_convergence.py`` for the digits gained as N
doubles.

Two kernels integrate the influence matrix (``kernel=``): product integration, the
default (the kernel split into its Cauchy, logarithmic and smooth parts, each
integrated exactly against the basis), and the graded Gauss-Legendre quadrature kept
as the reference. Where the product split is ill-conditioned (high :math:`\lambda M/(1-M^2)`;
ratio above 1e4, :mod:`rowcouple.isolated.batched`) the cascade uses the reference
(``kernel_used`` says which); :mod:`rowcouple.isolated.kernel` gives both rules' errors.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.special

from rowcouple.base import checks as _checks
from rowcouple.base import budget, domain
from rowcouple.base.errors import ResonanceError
from rowcouple.flow.kinematics import RESONANCE_TOL_DEG as _RESONANCE_TOL_DEG
from rowcouple.flow.kinematics import reduce_ibpa, reduce_ibpa_deg, resonance
from rowcouple.base.threads import one_blas_thread
from rowcouple.flow.modes import branch_root

from .reference import build as _reference_build
from .batched import _build_many, _kernel_method
from .kernel import _TAIL_ORDER, _asymptotic_series, _tail_mix, _tail_products, _tail_sums

#: Distances whose exact modes are summed at a time by the kernel (the exponentials stay in cache).
_MODE_CHUNK = 256

__all__ = [
    "FlatPlateCascade",
    "CascadeResponse",
    "OutgoingWave",
    "default_points",
    "check_size",
    "reduce_ibpa",
]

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

def check_size(space_chord, mach, reduced_frequency, n_points=None, n_modes=None, *, allow_large=False):
    """``(n_points, n_modes)`` of a cascade (defaults :func:`default_points` and
    ``8 + ceil(4 λ s (1 + M) / (2π (1 − M²)))``), held to the supported domain: raises the
    DomainError or BudgetError that building it would (:mod:`rowcouple.base.domain`,
    :mod:`rowcouple.base.budget`), before anything is allocated. Arguments as
    :class:`FlatPlateCascade`."""
    if n_points is None:
        n_points = default_points(mach, reduced_frequency)
    n_points = _whole("n_points", n_points, 4)
    if n_modes is None:
        s, lam, M = space_chord, reduced_frequency, mach
        n_modes = 8 + int(np.ceil(4.0 * lam * s * (1 + M) / (2 * np.pi * (1 - M * M))))
    n_modes = _whole("n_modes", n_modes, 0)
    domain.check_cascade(space_chord, mach, reduced_frequency, n_points, n_modes, allow_large=allow_large)
    budget.check_cascade_budget(space_chord, mach, reduced_frequency, n_points, n_modes, allow_large=allow_large)
    return n_points, n_modes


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
        Modes ``|r| <= R`` summed exactly before the asymptotic tail (default
        grows with λ M s).
    kernel : {"product", "reference"}, optional
        How the influence matrix is integrated: product integration with cached
        per-N tensors (default), or the graded Gauss-Legendre quadrature kept as
        the reference (:mod:`rowcouple.isolated.kernel`). Where the product split is
        ill-conditioned (:mod:`~rowcouple.isolated.batched`) the default uses the reference.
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
        self.kernel_method = _kernel_method(kernel)
        allow_large = _checks.flag("allow_large", allow_large)
        self.n_points, self.n_modes = check_size(self.space_chord, self.mach, self.reduced_frequency, n_points,
                                                 n_modes, allow_large=allow_large)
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
        once and the influence matrices are formed and factorised together (a cascade whose
        split is ill-conditioned gets the reference, as alone). Returns a list, one
        :class:`FlatPlateCascade` per IBPA, equal to building them one by one.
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
        with ``T_p(z) = sum_{n>R} z^n n^-p`` (see :func:`~rowcouple.isolated.kernel._tail_sums`).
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

    def _kernel_sides(self, parts, noise=False):
        """Kernel on each side; ``parts`` maps 'down'/'up' to arrays of d.

        The tail sums of all sides and both signs of m are evaluated in one
        vectorised call. With ``noise=True`` also, per value, the size of the terms it
        sums (its rounding error is about 1e-16 of that; :mod:`rowcouple.isolated.panels`).
        """
        s, beta = self.space_chord, self.beta
        vals, size, mus, pres, logs = {}, {}, [], [], []
        for side, d in parts.items():
            K, A, closed = self._side_tables(side)
            vals[side] = np.empty(d.size, complex)
            if noise:
                size[side] = np.empty(d.size)
            # the 2R + 1 exact modes, a few hundred distances at a time (the exponentials stay in cache)
            for i0 in range(0, d.size, _MODE_CHUNK):
                part = slice(i0, i0 + _MODE_CHUNK)
                e = np.exp(1j * np.multiply.outer(d[part], K))
                vals[side][part] = e @ A
                if noise:
                    size[side][part] = np.abs(e) @ np.abs(A)
            dq = d[None, :] ** np.arange(_TAIL_ORDER + 1)[:, None]
            for sigma, C, kap in closed:
                mus.append(sigma * 2j * np.pi * kap[0] * d / s)
                pre, w = np.exp(1j * (kap[0] * beta / s + kap[1]) * d), C @ dq
                pres.append((side, pre, w))
                logs.append(np.log(np.abs(pre) * np.abs(w).sum(axis=0) + 1e-300))
        T = _tail_sums(np.concatenate(mus), self.n_modes, _TAIL_ORDER, np.concatenate(logs), sizes=noise)
        T, Tsize = T if noise else (T, None)
        start = 0
        for side, pre, w in pres:
            n = pre.size
            vals[side] = vals[side] + pre * np.sum(w * T[:, start:start + n], axis=0)
            if noise:
                size[side] = size[side] + np.abs(pre) * np.sum(np.abs(w) * Tsize[:, start:start + n], axis=0)
            start += n
        for side, d in parts.items():
            vals[side] = vals[side] / s
            if side == "down":
                vals[side] = vals[side] + self._nu * np.exp(-1j * self.reduced_frequency * d)
            if noise:
                size[side] = size[side] / s + (abs(self._nu) if side == "down" else 0.0)
        return (vals, size) if noise else vals

    # ------------------------------------------------------------------
    def _build(self, panels=None):
        """Reference kernel: the graded Gauss-Legendre quadrature (:mod:`rowcouple.isolated.reference`;
        ``panels`` True / False: the kernel interpolated from panels / evaluated at every
        node; default, panels from N = 32)."""
        _reference_build(self, panels=panels)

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
