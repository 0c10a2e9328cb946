"""Validation of the isolated flat-plate cascade (:mod:`rowcouple.isolated.cascade`).

Every reference value is computed here, from the analytic theory, never from the
code under test: Theodorsen and Sears for the isolated aerofoil, the steady
Prandtl-Glauert lift slope, Weinig's exact steady cascade, the Prandtl-Glauert
transformation of a cascade, the causal dispersion relation of acoustic waves,
Kelvin's theorem for the wake and the convected wave equation for the scattered
sound. Conventions are those of the module docstring of ``rowcouple.isolated.cascade``
(time factor exp(i omega t), chord-based lambda, loading positive along +n,
moment positive turning +X towards +n, pitch displacing the blade by
alpha (z - z_a) along +n).

Numbers quoted in comments were measured with the package at commit 6ec70fe; each
tolerance is set from the size of the physical or numerical effect it has to
absorb, not from what happens to pass.
"""

import math
from functools import lru_cache

import numpy as np
import pytest
import scipy.special as sp
from scipy.optimize import brentq

from rowcouple import FlatPlateCascade, linsub_table, resonant_ibpa_deg
from rowcouple.isolated.cascade import CascadeResponse
from rowcouple.isolated.linsub import table_from_cascade
from rowcouple.flow.modes import axial_wavenumbers


# ---------------------------------------------------------------------------
# Independent references
# ---------------------------------------------------------------------------

def theodorsen(k):
    """C(k) = H1(2)(k) / (H1(2)(k) + i H0(2)(k)) for the time factor exp(i omega t)."""
    h1, h0 = sp.hankel2(1, k), sp.hankel2(0, k)
    return h1 / (h1 + 1j * h0)


def sears(k):
    """Sears function referred to mid chord, S(k) = (J0 - i J1) C + i J1."""
    return (sp.j0(k) - 1j * sp.j1(k)) * theodorsen(k) + 1j * sp.j1(k)


def isolated_aerofoil(lam):
    r"""Isolated flat plate, M = 0, in rowcouple's conventions (chord c = 1, V = 1).

    Returns a dict of lift (per rho V^2 c) and LE moment (per rho V^2 c^2) for
    plunge, pitch about the LE and the gust, with k = lam / 2.

    Lift, for a required normal velocity w(z) linear in z::

        L = -pi C(k) w(3/4) - (i pi lam / 4) w(1/2)

    plunge: w = 1; pitch about the LE: w = 1 + i lam z.

    Moment about the LE (positive turning +X towards +n, i.e. trailing edge
    towards +n). Derivation from Theodorsen's classical result (semi-chord b,
    elastic axis at x = a b from mid chord, plunge h positive *down*, pitch
    alpha_T positive *nose up*, moment M_T about the axis positive nose up)::

        L   = pi rho b^2 (h'' + V alpha_T' - b a alpha_T'')
              + 2 pi rho V b C (h' + V alpha_T + b (1/2 - a) alpha_T')
        M_T = pi rho b^2 (b a h'' - V b (1/2 - a) alpha_T' - b^2 (1/8 + a^2) alpha_T'')
              + 2 pi rho V b^2 (a + 1/2) C (h' + V alpha_T + b (1/2 - a) alpha_T')

    Map to rowcouple (b = 1/2, rho = V = 1, d/dt = i lam, a = -1 for the LE):

    * rowcouple's torsion displaces the blade by +alpha z along +n, so the
      trailing edge moves towards +n: that is nose *down*, alpha_T = -alpha.
      Its moment turns +X towards +n, which is also nose down: M = -M_T.
      Lift is along +n (up) in both.
    * plunge: unit blade velocity along +n, while Theodorsen's h is down, so
      h' = -1, h'' = -i lam.

    Plunge (alpha_T = 0)::

        L = -pi C - i pi lam / 4
        M = -M_T = -(pi / 4) C - i pi lam / 8

    i.e. circulatory lift at the quarter chord, non-circulatory lift at mid chord.

    Pitch about the LE (alpha_T = -1, alpha_T' = -i lam, alpha_T'' = lam^2)::

        L = -pi C (1 + 3 i lam / 4) - i pi lam / 4 + pi lam^2 / 8
        M = -(pi / 4) C (1 + 3 i lam / 4) - 3 i pi lam / 16 + 9 pi lam^2 / 128

    The circulatory part is again the circulatory lift times 1/4 (quarter chord);
    the non-circulatory moment -3 i pi lam/16 + 9 pi lam^2/128 is
    -[pi b^2 (-V b (3/2) alpha_T' - b^2 (9/8) alpha_T'')] with the values above.
    The lift from this mapping equals the w(3/4), w(1/2) formula, which checks the
    sign mapping.

    Gust (own normal velocity e^{-i lam z} at the LE phase; Sears' function is
    referred to mid chord): L = pi S(k) e^{-i lam / 2}.
    """
    k = lam / 2.0
    C = theodorsen(k)
    w_pitch_34, w_pitch_12 = 1 + 0.75j * lam, 1 + 0.5j * lam
    return {
        ("plunge", "lift"): -np.pi * C - 1j * np.pi * lam / 4,
        ("plunge", "moment"): -np.pi * C / 4 - 1j * np.pi * lam / 8,
        ("pitch", "lift"): -np.pi * C * w_pitch_34 - 1j * np.pi * lam / 4 * w_pitch_12,
        ("pitch", "moment"): -np.pi * C / 4 * w_pitch_34 - 3j * np.pi * lam / 16 + 9 * np.pi * lam**2 / 128,
        ("gust", "lift"): np.pi * sears(k) * np.exp(-0.5j * lam),
    }


def cascade_values(cas):
    out = {}
    for exc in ("plunge", "pitch", "gust"):
        r = cas.response(exc)
        out[exc, "lift"] = r.lift
        out[exc, "moment"] = r.moment()
    return out


def weinig_lift(s):
    """Weinig: steady incompressible unstaggered cascade, inlet flow fixed, unit upwash."""
    k = (2 * s / np.pi) * np.tanh(np.pi / (2 * s))
    return -np.pi * k / (1 + np.pi * k / (2 * s))


def causal_acoustic_roots(s, xi_deg, M, lam, m):
    """Axial wavenumbers (k_down, k_up) of the acoustic pair of tangential wavenumber m.

    Written independently of rowcouple.flow.modes: roots of
    (lam M + M_x k + M_y m)^2 = k^2 + m^2 (time factor exp(i omega t)), sorted by
    causality: with omega -> omega - i eps (a disturbance switched on slowly from
    t = -inf), the downstream-running root moves into Im k > 0 (decays as x -> +inf).
    """
    xi = math.radians(xi_deg)
    mx, my = M * math.cos(xi), M * math.sin(xi)

    def roots(lam_c):
        W = lam_c * M + my * m
        return np.roots([1 - mx * mx, -2 * mx * W, m * m - W * W])

    exact = roots(lam)
    eps = 1e-7 * (1 + lam)
    shifted = roots(lam - 1j * eps)
    down_shifted = shifted[np.argmax(shifted.imag)]
    i_down = int(np.argmin(np.abs(exact - down_shifted)))
    return complex(exact[i_down]), complex(exact[1 - i_down])


def chordwise(k, m, xi_deg):
    """Components (K, L) of the wavevector (k, m) along and normal to the chord."""
    xi = math.radians(xi_deg)
    return k * math.cos(xi) + m * math.sin(xi), -k * math.sin(xi) + m * math.cos(xi)


@lru_cache(maxsize=None)
def chord_rule(n=160):
    """Nodes z and weights for int_0^1 f(z) dz with f ~ z^-1/2 at the leading edge.

    z = (1 - cos t)/2 turns f dz = h(t) cot(t/2) sin(t)/2 dt = h(t) cos^2(t/2) dt
    into a smooth integrand, so Gauss-Legendre in t is spectrally accurate: 80 to
    160 nodes reproduce the exact (Bessel-function) transform to 2e-13 .. 5e-13 on
    the loadings below; many more nodes lose digits, as 1 - z cancels near t = pi.
    """
    x, w = np.polynomial.legendre.leggauss(n)
    t = 0.5 * np.pi * (x + 1)
    z = 0.5 * (1 - np.cos(t))
    dz = 0.5 * np.pi * w * 0.5 * np.sin(t)
    for a in (z, dz):
        a.setflags(write=False)
    return z, dz


def loading_transform_by_quadrature(resp, K):
    """int_0^1 f(z) e^{-iKz} dz from the loading f itself (not from the code's Bessel sums)."""
    z, dz = chord_rule()
    return np.sum(dz * resp.pressure_jump(z) * np.exp(-1j * np.multiply.outer(np.atleast_1d(K), z)), axis=-1)


def cheap(s, xi, M, lam, beta):
    """A cascade built only to look at its modes (wavenumbers do not depend on N)."""
    return FlatPlateCascade(s, xi, M, lam, beta, n_points=4, n_modes=0)


# ---------------------------------------------------------------------------
# 1. Isolated-aerofoil limit: Theodorsen and Sears
# ---------------------------------------------------------------------------

# Large spacing, IBPA 180 deg (the neighbours alternate in sign, so their
# interference is smallest), M = 0. The residual is neighbour interference,
# O((c/s)^2) (it falls by 4 when s doubles, see the Richardson test below), plus,
# at low lambda, the neighbours' wakes, whose wavelength 2 pi / lambda is
# comparable with s; hence s/c = 200 below lambda = 1. Measured maximum relative
# error over the five quantities:
#   s/c = 200: lambda 0.1 -> 1.9e-4, 0.3 -> 5.4e-5
#   s/c = 50:  lambda 1 -> 2.0e-4, 3 -> 9.4e-5, 10 -> 8.4e-5
# (s/c = 50 would not do at lambda = 0.1: 4.0e-3; at lambda = 0.3 it gives 8.8e-4.)
ISOLATED_CASES = [(200.0, 0.1), (200.0, 0.3), (50.0, 1.0), (50.0, 3.0), (50.0, 10.0)]


@pytest.mark.parametrize("s, lam", ISOLATED_CASES)
def test_isolated_limit_theodorsen_sears(s, lam):
    cas = FlatPlateCascade(s, 0.0, 0.0, lam, 180.0, n_modes=1000)
    got, ref = cascade_values(cas), isolated_aerofoil(lam)
    for key, value in ref.items():
        assert abs(got[key] - value) / abs(value) < 1e-3, (key, got[key], value)


def test_isolated_limit_large_lambda_s():
    # the exactly summed wake residues tend to lambda/2 as lambda s cos xi -> inf;
    # nothing physical limits lambda s
    cas = FlatPlateCascade(100.0, 0.0, 0.0, 10.0, 180.0, n_modes=1000)
    got, ref = cascade_values(cas), isolated_aerofoil(10.0)
    for key, value in ref.items():
        assert abs(got[key] - value) / abs(value) < 1e-3, key


@pytest.mark.parametrize("lam", [1.0, 3.0])
def test_isolated_limit_richardson(lam):
    """Removing the O((c/s)^2) interference by Richardson extrapolation from s/c = 25
    and 50 leaves 2e-6 (lambda = 1) and 8e-8 (lambda = 3) against Theodorsen/Sears,
    pitch moment included: the hand-derived moment is right, not just within 1e-3.
    Tolerance 2e-5: ten times the measured residual of the next term, O((c/s)^3).
    400 modes (default would be 104 at s = 50, lambda = 3) give the same digits as
    1000 (8.9e-8 against 8.8e-8)."""
    v1 = cascade_values(FlatPlateCascade(25.0, 0.0, 0.0, lam, 180.0, n_modes=400))
    v2 = cascade_values(FlatPlateCascade(50.0, 0.0, 0.0, lam, 180.0, n_modes=400))
    for key, value in isolated_aerofoil(lam).items():
        extrapolated = v2[key] + (v2[key] - v1[key]) / 3.0
        assert abs(extrapolated - value) / abs(value) < 2e-5, key


# ---------------------------------------------------------------------------
# 2. Steady lift slope, -pi / sqrt(1 - M^2)
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("M", [0.0, 0.5, 0.8])
def test_steady_lift_slope_prandtl_glauert(M):
    # Measured at s/c = 200: 1.0e-5, 1.4e-5, 2.9e-5 (interference ~ (c/s)^2 / (1 - M^2)).
    ref = -np.pi / np.sqrt(1 - M * M)
    lift = FlatPlateCascade(200.0, 0.0, M, 0.0, 180.0).response("plunge").lift
    assert abs(lift - ref) / abs(ref) < 1e-3
    # The residual is interference, O((c/s)^2): halving s multiplies it by 4 (measured
    # 3.9999) and the Richardson value from s = 100, 200 is exact to 3e-9 (measured,
    # worst at M = 0.8). Tolerance 1e-7 allows the O((c/s)^4) term thirty times over.
    lift_100 = FlatPlateCascade(100.0, 0.0, M, 0.0, 180.0).response("plunge").lift
    ratio = abs(lift_100 - ref) / abs(lift - ref)
    assert ratio == pytest.approx(4.0, abs=0.01)
    assert abs(lift + (lift - lift_100) / 3 - ref) / abs(ref) < 1e-7


# ---------------------------------------------------------------------------
# 3. Weinig's exact steady cascade
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("s", [0.5, 1.0, 2.0])
def test_weinig_steady_unstaggered_cascade(s):
    # Measured 1.1e-14 (s = 0.5), 5.7e-15, 2.9e-15 at the default 16 points.
    lift = FlatPlateCascade(s, 0.0, 0.0, 0.0, 0.0).response("plunge").lift
    assert abs(lift - weinig_lift(s)) / abs(weinig_lift(s)) < 1e-8


# ---------------------------------------------------------------------------
# 4. Prandtl-Glauert transformation of a staggered cascade (steady, IBPA != 0)
# ---------------------------------------------------------------------------
# Stretching the coordinate normal to the chord by sqrt(1 - M^2) turns the steady
# compressible problem into an incompressible one with blade offsets
# (s sin xi along the chord, s cos xi sqrt(1 - M^2) normal to it), the same
# upwash, and loads multiplied by sqrt(1 - M^2).
# This does NOT hold at IBPA = 0 with stagger: the steady table is the limit
# lambda -> 0, and there the m = 0 acoustic waves of the staggered cascade carry a
# uniform disturbance upstream which has no counterpart in the stretched
# incompressible problem (measured: 13 % difference at s = 1, xi = 30, M = 0.5).

PG_CASES = [
    (1.0, 30.0, 0.5, 60.0),
    (1 / 1.4, 60.0, 0.8, 90.0),
    (2.0, -45.0, 0.5, -120.0),
    (0.8, 10.0, 0.7, 180.0),
    (1.0, 30.0, 0.5, 5.0),
]


@pytest.mark.parametrize("s, xi, M, beta", PG_CASES)
def test_prandtl_glauert_cascade(s, xi, M, beta):
    B = np.sqrt(1 - M * M)
    x = np.radians(xi)
    s_inc = np.hypot(s * np.sin(x), s * np.cos(x) * B)
    xi_inc = np.degrees(np.arctan2(s * np.sin(x), s * np.cos(x) * B))
    comp = FlatPlateCascade(s, xi, M, 0.0, beta)
    inc = FlatPlateCascade(s_inc, xi_inc, 0.0, 0.0, beta)
    # Steady pitch has the same upwash as plunge; add a cambered shape so that the
    # moment is checked on a different loading. Measured agreement: 8e-16 .. 4e-15.
    shapes = [lambda z: np.ones_like(z), lambda z: 1 + 2 * z - 3 * z**2]
    for w in shapes:
        rc = CascadeResponse(comp, "shape", comp.solve_upwash(w))
        ri = CascadeResponse(inc, "shape", inc.solve_upwash(w))
        assert abs(rc.lift - ri.lift / B) < 1e-8 * abs(rc.lift)
        assert abs(rc.moment() - ri.moment() / B) < 1e-8 * abs(rc.moment())
        assert abs(rc.moment(0.4) - ri.moment(0.4) / B) < 1e-8 * abs(rc.moment())


# ---------------------------------------------------------------------------
# 8. The numerical traps of docs/paper-notes.md (note 10): terms that vanish exactly
# ---------------------------------------------------------------------------

def assert_converged_at_defaults(args, tol=1e-6):
    """Defaults against double the points and four times the modes."""
    cas = FlatPlateCascade(*args)
    big = FlatPlateCascade(*args, n_points=2 * cas.n_points, n_modes=4 * cas.n_modes)
    T, Tb = table_from_cascade(cas), table_from_cascade(big)
    assert np.array_equal(np.isfinite(T), np.isfinite(Tb))
    err = np.nanmax(np.abs(T - Tb)) / np.nanmax(np.abs(Tb))
    assert err < tol, err
    return T


def assert_smooth_in_beta(args, T, h_deg=1e-4, tol=1e-8):
    """A series stopped early at the special beta would make the table jump there
    (by tens of percent, docs/paper-notes.md note 10). The second difference of a smooth
    table is h^2 T'' and scales as h^2 (checked from h = 1e-2 to 1e-5 deg); at
    h = 1e-4 deg it is 3e-12 .. 2e-10 of max |T| (largest for the configuration-I
    case 4.6 deg from a resonance, where T'' is large), so 1e-8 leaves a margin of
    50 and still catches any jump above 1e-8."""
    s, xi, M, lam, beta = args
    Tp = linsub_table(s, xi, M, lam, beta + h_deg)
    Tm = linsub_table(s, xi, M, lam, beta - h_deg)
    assert np.nanmax(np.abs(Tp + Tm - 2 * T)) / np.nanmax(np.abs(T)) < tol


# (a) IBPA 0 at zero stagger: the r = 0 term of the mode sum is zero (L = m = 0).
# Measured default vs refined: 1.0e-10, 7.8e-11, 2.4e-10, 8.0e-9.
SIGMA0_CASES = [
    (1.0, 0.0, 0.5, 1.0, 0.0),
    (1 / 1.3, 0.0, 0.4, 1.0, 0.0),  # configuration-II stator geometry
    (1.0, 0.0, 0.0, 2.0, 0.0),
    (0.8, 0.0, 0.7, 5.0, 0.0),
]


@pytest.mark.parametrize("args", SIGMA0_CASES)
def test_trap_sigma_zero_unstaggered(args):
    T = assert_converged_at_defaults(args)
    if args[2] > 0:
        # The r = 0 acoustic pair is a plane wave along x, i.e. along the chord: the
        # plates are transparent to it and do not radiate into it (dipole sheet).
        scale = np.max(np.abs(T[:3, :3]))
        assert np.max(np.abs(T[:, 3:])) < 1e-12 * scale
        assert np.max(np.abs(T[3:, :])) < 1e-12 * scale
        assert_smooth_in_beta(args, T)
    # At M = 0 the table is not smooth in beta at 0: the r = 0 potential mode decays
    # like exp(-|beta| |x| / s), so the response has a |beta| kink there (a property
    # of the incompressible cascade, not a numerical artefact).


def parallel_wave_ibpa(s, xi_deg, M, lam, side):
    """IBPA [deg] at which the r = 0 acoustic wave of ``side`` runs along the chord.

    With (k, m) = kappa (cos xi, sin xi), M_x k + M_y m = M kappa, and the
    dispersion relation (lam M + M kappa)^2 = kappa^2 gives kappa = lam M / (1 - M)
    (upstream-running, phase moving towards -X) or -lam M / (1 + M) (downstream).
    Then beta = m s = kappa s sin xi.
    """
    kappa = lam * M / (1 - M) if side == "up" else -lam * M / (1 + M)
    return math.degrees(kappa * s * math.sin(math.radians(xi_deg))), kappa


# (b) a cut-on r = 0 wave parallel to the chord: its term in the series is zero.
# Measured default vs refined: 3.1e-10, 3.9e-10, 7.4e-10, 3.4e-8, 4.8e-8.
PARALLEL_CASES = [
    ((1.0, 30.0, 0.5, 2.0), "up"),
    ((1.0, 30.0, 0.5, 2.0), "down"),
    ((2.0, -45.0, 0.5, 3.0), "down"),
    ((1 / 1.4, 60.0, 0.8, 1.0), "up"),  # configuration-I rotor geometry
    ((1 / 1.4, 60.0, 0.8, 1.0), "down"),
]


@pytest.mark.parametrize("geom, side", PARALLEL_CASES)
def test_trap_cut_on_wave_parallel_to_chord(geom, side):
    s, xi, M, lam = geom
    beta, kappa = parallel_wave_ibpa(s, xi, M, lam, side)
    lo, hi = resonant_ibpa_deg(s, xi, M, lam)
    assert lo < beta < hi  # cut on
    # the same IBPA found numerically: a root of L(beta) of rowcouple.flow.modes' root
    x = math.radians(xi)

    def normal_wavenumber(b_deg):
        m = math.radians(b_deg) / s
        k_down, k_up, _, _ = axial_wavenumbers(lam * M, m, M * math.cos(x), M * math.sin(x))
        k = complex(k_up if side == "up" else k_down)
        return -math.sin(x) * k.real + math.cos(x) * m

    grid = np.linspace(lo, hi, 201)[1:-1]
    vals = np.array([normal_wavenumber(b) for b in grid])
    roots = [brentq(normal_wavenumber, grid[i], grid[i + 1], xtol=1e-13)
             for i in np.flatnonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))]
    assert min(abs(r - beta) for r in roots) < 1e-9
    mode = cheap(s, xi, M, lam, beta).mode(0)
    assert mode["cut_on"]
    assert abs(mode[side]["L"]) < 1e-12  # measured 2e-16 .. 2e-15
    assert abs(mode[side]["K"] - kappa) < 1e-12
    args = (s, xi, M, lam, beta)
    T = linsub_table(*args)
    # Physics: the wave's velocity is along the chord, so it does not load the blades,
    # and a loading (a dipole sheet) radiates nothing along its own plane.
    j = 3 if side == "up" else 4
    scale = np.max(np.abs(T))
    assert np.max(np.abs(T[:, j])) < 1e-12 * scale
    assert np.max(np.abs(T[j, :])) < 1e-12 * scale
    assert_smooth_in_beta(args, T)
    assert_converged_at_defaults(args)


# ---------------------------------------------------------------------------
# 10. Conventions
# ---------------------------------------------------------------------------

def test_time_factor_vorticity_wave_is_convected():
    """Shed vorticity is frozen in the stream: exp(i(omega t + k x + m y)) is constant
    along x = X0 + V t cos xi, y = Y0 + V t sin xi, so omega + k cos xi + m sin xi = 0,
    k = -(lambda + m sin xi)/cos xi. (With exp(-i omega t) the sign of lambda flips.)"""
    s, xi, M, lam, beta = 1 / 1.4, 60.0, 0.8, 1.0, 90.0
    cas = FlatPlateCascade(s, xi, M, lam, beta)
    wave = [w for w in cas.response("plunge").outgoing_waves() if w.kind == "vorticity"][0]
    m = np.radians(beta) / s
    x = np.radians(xi)
    assert wave.m == pytest.approx(m, rel=1e-14)
    assert wave.k == pytest.approx(-(lam + m * np.sin(x)) / np.cos(x), rel=1e-14)
    # and along the chord the gust / wake varies as exp(-i lambda z): K_v = -lambda
    assert (wave.k * np.cos(x) + m * np.sin(x)).real == pytest.approx(-lam, rel=1e-14)


@pytest.mark.parametrize("args", [(1 / 1.4, 60.0, 0.8, 1.0, 90.0), (1 / 1.3, 0.0, 0.4, 16.32, 55.4),
                                  (2.0, -45.0, 0.5, 10.0, 100.0)])
def test_time_factor_acoustic_dispersion_and_causal_branch(args):
    """Every acoustic wave satisfies (lam M + M_x k + M_y m)^2 = k^2 + m^2 (the sign
    of lam M is that of exp(+i omega t)), and 'down' is the causal downstream root."""
    s, xi, M, lam, beta = args
    cas = cheap(*args)
    x = np.radians(xi)
    for r in range(-3, 4):
        md = cas.mode(r)
        m = md["m"]
        k_down, k_up = causal_acoustic_roots(s, xi, M, lam, m)
        for side, ref in (("down", k_down), ("up", k_up)):
            k = md[side]["k"]
            resid = (lam * M + M * np.cos(x) * k + M * np.sin(x) * m) ** 2 - k * k - m * m
            assert abs(resid) < 1e-10 * (abs(k) ** 2 + m * m)
            assert abs(k - ref) < 1e-9 * (1 + abs(ref)), (r, side, k, ref)
        if not md["cut_on"]:
            assert md["down"]["k"].imag > 0 > md["up"]["k"].imag


def test_mode_index_mapping():
    s = 1 / 1.3
    for beta, beta_hat in [(250.0, -110.0), (180.0, 180.0), (-180.0, 180.0), (540.0, 180.0),
                           (-190.0, 170.0), (55.4, 55.4), (415.4, 55.4)]:
        cas = cheap(s, 20.0, 0.4, 1.0, beta)
        for r in range(-3, 4):
            m_ref = (np.radians(beta_hat) + 2 * np.pi * r) / s
            assert cas.mode(r)["m"] == pytest.approx(m_ref, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("geom", [(1 / 1.4, 60.0, 0.8, 1.0), (1 / 1.3, 0.0, 0.4, 16.32), (2.0, -45.0, 0.5, 10.0)])
def test_cut_on_flags_match_resonant_ibpa(geom):
    """Mode r is cut on iff beta_hat + 360 r lies strictly inside the r = 0 window."""
    lo, hi = resonant_ibpa_deg(*geom)
    cas0 = FlatPlateCascade(*geom, 37.0, n_points=8, n_modes=2)
    for beta in np.arange(-177.0, 180.0, 12.0):
        cas = cheap(*geom, beta)
        for r in range(-3, 4):
            expected = lo < beta + 360 * r < hi
            assert cas.mode(r)["cut_on"] == expected, (beta, r)
    for w in cas0.response("plunge").outgoing_waves(range(-3, 4)):
        if w.kind != "vorticity":
            assert w.cut_on == (lo < 37.0 + 360 * w.r < hi)


@pytest.mark.parametrize("args", [(1 / 1.4, 60.0, 0.8, 1.0, 90.0), (1 / 1.3, 0.0, 0.4, 16.32, 55.4),
                                  (2.0, -45.0, 0.5, 10.0, 100.0)])
def test_cut_on_downstream_wave_has_positive_group_velocity(args):
    """For exp(i(omega t + k x)) a packet moves at dx/dt = -d omega/dk, so the
    downstream wave needs dk/d omega < 0 and the upstream wave dk/d omega > 0
    (equivalently, with omega -> omega - i eps, Im k_down = -eps dk/d omega > 0)."""
    s, xi, M, lam, beta = args
    d = 1e-6 * lam
    lo, hi = cheap(s, xi, M, lam - d, beta), cheap(s, xi, M, lam + d, beta)
    n_on = 0
    for r in range(-3, 4):
        if not lo.mode(r)["cut_on"] or not hi.mode(r)["cut_on"]:
            continue
        n_on += 1
        dk_down = (hi.mode(r)["down"]["k"] - lo.mode(r)["down"]["k"]).real / (2 * d)
        dk_up = (hi.mode(r)["up"]["k"] - lo.mode(r)["up"]["k"]).real / (2 * d)
        assert dk_down < 0 < dk_up, (r, dk_down, dk_up)
    assert n_on >= 1


def test_gust_response_independent_of_adding_360_deg():
    args = (1 / 1.4, 60.0, 0.8, 1.0)
    base = FlatPlateCascade(*args, 90.0).response("gust")
    T0 = linsub_table(*args, 90.0)
    for beta in (450.0, -270.0, 90.0 + 720.0):
        g = FlatPlateCascade(*args, beta).response("gust")
        # beta + 360 differs from beta by roundoff only after reduction: 1e-15 measured.
        assert abs(g.lift - base.lift) < 1e-12 * abs(base.lift)
        assert abs(g.wake - base.wake) < 1e-12 * abs(base.wake)
        np.testing.assert_allclose(linsub_table(*args, beta), T0, rtol=0, atol=1e-12 * np.abs(T0).max())


def test_pitch_axis_relation():
    """Upwash of pitch about z_a: 1 + i lam (z - a) = (1 + i lam z) - i lam a * 1, so by
    linearity response(pitch, a) = response(pitch, 0) - i lam a response(plunge), and
    the moment about a is M_LE - a L."""
    cas = FlatPlateCascade(1 / 1.4, 60.0, 0.8, 1.3, 90.0)
    lam = cas.reduced_frequency
    p0, pl = cas.response("pitch"), cas.response("plunge")
    for a in (0.4, 0.5, -0.3, 1.2):
        pa = cas.response("pitch", axis=a)
        expect = p0.coefficients - 1j * lam * a * pl.coefficients
        np.testing.assert_allclose(pa.coefficients, expect, rtol=0, atol=1e-12 * np.abs(expect).max())
        assert abs(pa.lift - (p0.lift - 1j * lam * a * pl.lift)) < 1e-12 * abs(pa.lift)
        for resp in (pa, p0, pl):
            assert abs(resp.moment(a) - (resp.moment(0.0) - a * resp.lift)) < 1e-13 * abs(resp.lift)
        m_expect = p0.moment(a) - 1j * lam * a * pl.moment(a)
        assert abs(pa.moment(a) - m_expect) < 1e-12 * abs(m_expect)


@pytest.mark.parametrize("args", [(1 / 1.4, 60.0, 0.8, 1.0, 90.0), (1 / 1.3, 0.0, 0.4, 16.32, 55.4),
                                  (2.0, -45.0, 0.5, 10.0, 100.0)])
def test_lift_moment_wake_and_sound_from_the_loading(args):
    """Each output derived here from the loading f(z) alone:

    * lift = int f dz, LE moment = int z f dz (the module's definitions);
    * wake (Kelvin): with counter-clockwise (+X towards +n) sheet strength gamma,
      f = -(i lam + d/dz) Gamma(z), Gamma = int_0^z gamma. In the wake f = 0, so the
      shed sheet is W e^{-i lam z} with W = -i lam Gamma(1) e^{i lam} = i lam int f e^{i lam z} dz;
    * sound: the force -f n on the fluid drives D^2 p / a^2 - lap p = -div F; Bloch
      sum over the blades, then residues in k: the wave of root (k, m_r) has
      p = L f~(K) / (2 R s) with R = (1 - M_x^2)(k_up - k_down)/2 (same form up- and
      downstream), f~(K) = int f e^{-iKz} dz.

    f~ is computed by quadrature of pressure_jump, not by the code's Bessel sums.
    Measured agreement: loads 5e-14, wake 8e-13, sound 1.3e-13; tolerance 1e-10 relative.
    """
    s, xi, M, lam, beta = args
    cas = FlatPlateCascade(*args)
    z, dz = chord_rule()
    for exc in ("plunge", "pitch", "gust", "acoustic_up", "acoustic_down"):
        resp = cas.response(exc)
        f = resp.pressure_jump(z)
        L_ref = np.sum(f * dz)
        assert abs(resp.lift - L_ref) < 1e-10 * abs(L_ref)
        assert abs(resp.moment() - np.sum(z * f * dz)) < 1e-10 * abs(L_ref)
        W = 1j * lam * np.sum(f * np.exp(1j * lam * z) * dz)
        assert abs(resp.wake - W) < 1e-10 * abs(L_ref)
        for r in (-1, 0, 1):
            m = (np.radians(beta) + 2 * np.pi * r) / s  # beta already in (-180, 180]
            k_down, k_up = causal_acoustic_roots(s, xi, M, lam, m)
            R = (1 - (M * np.cos(np.radians(xi))) ** 2) * (k_up - k_down) / 2
            for side, k in (("down", k_down), ("up", k_up)):
                K, L = chordwise(k, m, xi)
                p_ref = L * loading_transform_by_quadrature(resp, K)[0] / (2 * R * s)
                got = resp.acoustic(side, r)
                # cut-off waves referred to the LE can be large (e^{|Im k| x});
                # compare relative to the wave itself and to the lift
                assert abs(got - p_ref) < 1e-10 * max(abs(p_ref), abs(L_ref)), (exc, r, side)


def test_incident_acoustic_wave_upwash_from_momentum():
    """Incident pressure p = e^{i(kx + my)} (over rho V^2): the normal momentum
    equation (i lam + d/dX) v_n = -dp/dY gives v_n = -L p / (lam + K) on the chord, so
    the blade must induce w = L e^{iKz} / (lam + K). Roots from the causal helper."""
    s, xi, M, lam, beta = 1 / 1.4, 60.0, 0.8, 1.0, 90.0
    cas = FlatPlateCascade(s, xi, M, lam, beta)
    T = linsub_table(s, xi, M, lam, beta)
    m = np.radians(beta) / s
    k_down, k_up = causal_acoustic_roots(s, xi, M, lam, m)
    for col, k in ((3, k_up), (4, k_down)):
        K, L = chordwise(k, m, xi)
        resp = CascadeResponse(cas, "wave", cas.solve_upwash(lambda z: L * np.exp(1j * K * z) / (lam + K)))
        assert abs(T[0, col] - resp.lift) < 1e-12 * np.abs(T).max()
        assert abs(T[1, col] - resp.moment()) < 1e-12 * np.abs(T).max()


# ---------------------------------------------------------------------------
# 11. Input errors
# ---------------------------------------------------------------------------

GOOD = dict(space_chord=1.0, stagger_deg=30.0, mach=0.5, reduced_frequency=1.0, ibpa_deg=40.0)
BAD_VALUES = [
    ("mach", 1.0), ("mach", 1.5), ("mach", -0.1), ("mach", -1e-12),
    ("space_chord", 0.0), ("space_chord", -1.0),
    ("stagger_deg", 90.0), ("stagger_deg", -90.0), ("stagger_deg", 120.0),
    ("reduced_frequency", -1.0), ("reduced_frequency", -1e-12),
] + [(name, bad) for name in GOOD for bad in (np.nan, np.inf, -np.inf)]


@pytest.mark.parametrize("func, name, value", [
    (func, name, value)
    for func in (FlatPlateCascade, linsub_table, resonant_ibpa_deg)
    for name, value in BAD_VALUES
    if not (func is resonant_ibpa_deg and name == "ibpa_deg")  # it takes no IBPA
])
def test_input_errors_name_the_parameter(func, name, value):
    kw = dict(GOOD)
    if func is resonant_ibpa_deg:
        del kw["ibpa_deg"]
    kw[name] = value
    with pytest.raises(ValueError, match=name):
        func(**kw)


def test_input_errors_other_arguments():
    cas = FlatPlateCascade(1.0, 30.0, 0.5, 1.0, 40.0)
    resp = cas.response("plunge")
    for bad in (np.nan, np.inf):
        with pytest.raises(ValueError, match="axis"):
            cas.response("pitch", axis=bad)
        with pytest.raises(ValueError, match="axis"):
            resp.moment(bad)
        with pytest.raises(ValueError, match="z"):
            resp.pressure_jump([0.5, bad])
    with pytest.raises(ValueError, match="excitation"):
        cas.response("twist")
    with pytest.raises(ValueError, match="direction"):
        resp.acoustic("sideways")
    for bad in (3, 4.5, 0, -8):
        with pytest.raises(ValueError, match="n_points"):
            FlatPlateCascade(1.0, 30.0, 0.5, 1.0, 40.0, n_points=bad)


@pytest.mark.parametrize("kw", [dict(n_points=np.nan), dict(n_points=np.inf), dict(n_modes=np.nan),
                                dict(n_modes=np.inf), dict(n_modes=-1), dict(n_modes=2.5)])
def test_input_errors_resolution_arguments(kw):
    name = next(iter(kw))
    with pytest.raises(ValueError, match=name):
        FlatPlateCascade(2.0, -45.0, 0.5, 10.0, 100.0, **kw)


# ---------------------------------------------------------------------------
# Docstring examples of the modules under test
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("module", [
    "rowcouple.isolated.cascade",
    "rowcouple.isolated.linsub",
    "rowcouple.flow.modes",
])
def test_docstring_examples(module):
    import doctest
    import importlib

    result = doctest.testmod(importlib.import_module(module), optionflags=doctest.ELLIPSIS, verbose=False)
    assert result.failed == 0
