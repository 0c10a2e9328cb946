"""The cascade kernel checked against two independent constructions.

1. Each mode's residues (acoustic roots with their causal branch, and the
   convected-vorticity pole) against a direct numerical Fourier integral along
   the real axis with a slightly damped frequency, omega -> omega (1 - i delta).
2. The closed-form tail sums (polylogarithms) against a brute-force sum of the
   exact modal terms over many thousands of modes.
"""

import numpy as np
import pytest
from scipy.integrate import quad

from rowcouple.isolated.cascade import FlatPlateCascade

CASE = (1.0, 30.0, 0.6, 3.0, 40.0)  # s/c, stagger, M, lambda, IBPA: r = 0 cut on


def _fourier_integrand(k, m, lam_c, mach, xi):
    c, sn = np.cos(xi), np.sin(xi)
    K = k * c + m * sn
    L = -k * sn + m * c
    om = lam_c + K
    D = (mach * om) ** 2 - K**2 - L**2
    return ((mach * om) ** 2 - K**2) / (1j * om * D)


def _mode_term(cas, r, d):
    """Residue formula of one mode (what the solver sums), per unit force, times s."""
    mode = cas.mode(r)
    side = "down" if d > 0 else "up"
    a = mode[side]
    val = a["L"] ** 2 / (2 * mode["rs"] * (cas.reduced_frequency + a["K"])) * np.exp(1j * a["K"] * d)
    if d > 0:
        xi, lam, m = cas.stagger, cas.reduced_frequency, mode["m"]
        Lv = (lam * np.sin(xi) + m) / np.cos(xi)
        val += lam**2 / (np.cos(xi) * (lam**2 + Lv**2)) * np.exp(-1j * lam * d)
    return val


@pytest.mark.parametrize("r", [-1, 0, 1])
@pytest.mark.parametrize("d", [0.3, -0.3])
def test_mode_residues_match_a_direct_fourier_integral(r, d):
    s, xi_deg, mach, lam, beta = CASE
    cas = FlatPlateCascade(*CASE, n_points=16)
    xi = np.radians(xi_deg)
    m = cas.mode(r)["m"]
    w = np.cos(xi) * d
    kmax = 1600.0

    def part(f):
        return quad(f, -kmax, kmax, limit=8000, points=np.linspace(-20, 20, 161))[0]

    def integral(delta):
        lam_c = lam * (1 - 1j * delta)  # causal damping: omega -> omega - i eps
        g = lambda k: _fourier_integrand(k, m, lam_c, mach, xi) * np.exp(1j * k * w)
        return (part(lambda k: g(k).real) + 1j * part(lambda k: g(k).imag)) / (2 * np.pi)

    num = integral(1e-3) * np.exp(1j * m * np.sin(xi) * d)
    # The damping and the truncated, slowly decaying 1/k tail limit this check to
    # ~1e-3 (measured); a wrong branch or sign would be off by O(0.1-1).
    term = _mode_term(cas, r, d)
    assert abs(num - term) < 3e-3 * max(1.0, abs(term))


@pytest.mark.parametrize("d", [0.4, 0.05, -0.05, -0.4])
def test_tail_sums_match_a_brute_force_mode_sum(d):
    cas = FlatPlateCascade(*CASE, n_points=16)
    R = 4000 if abs(d) < 0.1 else 400
    r = np.arange(-R, R + 1)
    m = (cas.beta + 2 * np.pi * r) / cas.space_chord
    modes = cas._mode_arrays(m)
    side = "down" if d > 0 else "up"
    total = np.sum(modes[side]["A"] * np.exp(1j * modes[side]["K"] * d)) / cas.space_chord
    if d > 0:
        total += cas._nu * np.exp(-1j * cas.reduced_frequency * d)
    # the brute-force sum itself is converged to ~exp(-2 pi R |d| ...) here
    assert abs(cas.kernel(np.array([d]))[0] - total) < 1e-9 * max(1.0, abs(total))


@pytest.mark.parametrize("case", [CASE, (1 / 1.4, 60.0, 0.8, 1.0, 90.0), (0.5, -45.0, 0.9, 17.0, -100.0),
                                  (2.0, 0.0, 0.0, 0.0, 0.0)])
def test_cauchy_coefficient_is_the_same_from_both_sides(case):
    # A principal value needs the 1/Delta coefficients of the downstream and upstream
    # expansions to agree; both equal the single-aerofoil value sqrt(1 - M^2)/(2 pi).
    cas = FlatPlateCascade(*case, n_points=8)
    assert cas._P == pytest.approx(cas._P_up, rel=1e-12)
    assert cas._P == pytest.approx(np.sqrt(1 - case[2] ** 2) / (2 * np.pi), rel=1e-12)
