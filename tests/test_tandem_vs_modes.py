"""The coupled-mode model against the direct two-row solution (issue's acceptance test).

Two stationary rows (s_A/c = 1, stagger 30 deg, M = 0.5, row A in torsion at
lambda = 1, beta_A = 20 deg, one mode cut on). :func:`rowcouple.coupling.tandem.delta_moment`
solves both rows' loadings in one linear system with the periodic kernel (no wave
model); ``couple(..., modes=K, include_decaying=True)`` is the coupled-mode wave model.
With only the kept convected waves (``vortical="modes"``) it needs K >= 18 for 1e-3
(``benchmarks/tandem_vs_modes.py 32``: 24 cases, 3 excitations, s_B = s_A and s_A/2, gaps
0.25 to 2), and against the direct solution truncated to the same modes the two agree
to 8e-13 at every K. With the convected remainder in closed form (the default
``vortical="all"``, :mod:`rowcouple.coupling.convected`) only the acoustic waves are
truncated, and the model equals the direct solve with the same acoustic truncation to
rounding. The error after order K is then set by the decay across the gap of the first
acoustic order left out, D_K = exp(-|Im k| g): K = 4 is within 1e-3 on the
cases below, but not where that decay is slow (pitch 1.3, M = 0.7 at a quarter chord), and
the smallest K with D_K <= 1e-4 is within 1e-3 on every case of the benchmark
(``benchmarks/coupled_modes_convergence.py``, notebook 12 section 2.2).
"""

import numpy as np

import pytest

from rowcouple.coupling import tandem
from rowcouple.coupling.system import couple
from rowcouple.coupling.truncation import first_dropped_decay, modes_for

CASE = dict(space_chord=1.0, stagger_deg=30.0, mach=0.5)
LAM, BETA, K = 1.0, 20.0, 18


def _delta(cs):
    return cs.C[0, 0] - cs.C_isolated[0]


@pytest.mark.parametrize("blades, gap", [((1, 1), 0.25), ((1, 1), 1.0), ((1, 2), 0.5)])
def test_coupled_modes_reach_the_direct_solution(blades, gap):
    direct = tandem.delta_moment(CASE["space_chord"], CASE["stagger_deg"], CASE["mach"], LAM, BETA, gap,
                                 blades=blades)
    system = tandem.tandem_system(CASE["space_chord"], CASE["stagger_deg"], CASE["mach"], gap, blades=blades)
    one_mode = _delta(couple(system, 0, LAM, ibpa_deg=BETA, include_decaying=True))
    coupled = _delta(couple(system, 0, LAM, ibpa_deg=BETA, modes=K, include_decaying=True))
    assert abs(coupled - direct) < 1e-3 * abs(direct)
    assert abs(one_mode - direct) > 10 * abs(coupled - direct)   # what one mode misses


def test_same_modes_same_answer():
    """Restricted to the kept modes, the direct solution is the wave model to rounding."""
    gap = 0.5
    system = tandem.tandem_system(CASE["space_chord"], CASE["stagger_deg"], CASE["mach"], gap)
    for k in (0, 3):
        wave = _delta(couple(system, 0, LAM, ibpa_deg=BETA, modes=k, include_decaying=True, vortical="modes"))
        direct = tandem.delta_moment(CASE["space_chord"], CASE["stagger_deg"], CASE["mach"], LAM, BETA, gap,
                                     modes=k)
        assert abs(wave - direct) < 1e-10 * abs(direct)


# ------------------------------------------------- the convected remainder in closed form (vortical="all")
UNTUNED = [  # (s_A/c, stagger [deg], M, lambda, beta_A [deg], blades, tangential offset of B): not tuned on
    (0.7, 45.0, 0.3, 0.5, 60.0, (1, 1), 0.1),
    (1.3, 0.0, 0.6, 2 * np.pi, 90.0, (1, 2), 0.25),
    (0.8, 50.0, 0.45, 1.5, 150.0, (1, 2), -0.3),
]


def test_the_remainder_is_the_direct_solve_with_the_same_acoustic_modes():
    """Equal pitches: the kept lattice is |p| <= K, so the two truncate the same acoustic modes."""
    for s, xi, mach, lam, beta, offset in ((1.0, 30.0, 0.5, 1.0, 20.0, 0.0), (0.7, 45.0, 0.3, 0.5, 60.0, 0.1),
                                           (1.3, -20.0, 0.7, 2.0, -100.0, 0.0)):
        for gap, k in ((0.25, 4), (0.5, 0), (1.0, 2)):
            system = tandem.tandem_system(s, xi, mach, gap)
            wave = _delta(couple(system, 0, lam, ibpa_deg=beta, modes=k, include_decaying=True,
                                 tangential_offsets=[0.0, offset]))
            direct = tandem.solve(s, xi, mach, lam, beta, gap, tangential_offset=offset, modes=k,
                                  vortical="all").delta
            assert abs(wave - direct) < 1e-10 * abs(direct), (s, gap, k)


@pytest.mark.parametrize("case", [(1.0, 30.0, 0.5, 1.0, 20.0, (1, 1), 0.0), (1.0, 30.0, 0.5, 1.0, 20.0, (1, 2), 0.0)]
                         + UNTUNED, ids=["tuned", "tuned 1:2", "45 deg", "1:2 lam 2pi", "1:2 50 deg"])
def test_four_modes_are_within_1e_3_of_the_direct_solve(case):
    s, xi, mach, lam, beta, blades, offset = case
    for gap in (0.25, 0.5, 1.0):
        direct = tandem.solve(s, xi, mach, lam, beta, gap, blades=blades, tangential_offset=offset).delta
        system = tandem.tandem_system(s, xi, mach, gap, blades=blades)
        kw = dict(ibpa_deg=beta, include_decaying=True, tangential_offsets=[0.0, offset])
        four = _delta(couple(system, 0, lam, modes=4, **kw))
        truncated = _delta(couple(system, 0, lam, modes=4, vortical="modes", **kw))
        assert abs(four - direct) < 1e-3 * abs(direct), gap
        assert abs(four - direct) < abs(truncated - direct)          # the remainder is what helps


def test_the_remainder_is_the_mode_sum_of_the_kept_waves_continued():
    """Each kept wave's gust on row B per unit wake of row A is C0 V_p exp(i m_p eta) (convected.py)."""
    import math

    s, xi, mach, lam, gap, y_b = 0.9, 35.0, 0.55, 1.3, 0.4, 0.2
    system = tandem.tandem_system(s, xi, mach, gap)
    cs = couple(system, 0, lam, ibpa_deg=40.0, modes=3, tangential_offsets=[0.0, y_b])
    a, b = cs.rows
    x = math.radians(xi)
    dx, dy = system[1].le_x - system[0].le_x, y_b
    eta = dy - dx * math.tan(x)
    c0 = 1j / (lam * s) * np.exp(-1j * lam * dx / math.cos(x))
    m = np.asarray(cs.lattice.m)
    V = lam ** 2 * math.cos(x) / ((m + lam * math.sin(x)) ** 2 + (lam * math.cos(x)) ** 2)
    np.testing.assert_allclose(b.to_local[2] * a.out[2], c0 * V * np.exp(1j * m * eta), rtol=1e-12)


def test_vortical_is_checked_and_the_one_wave_model_is_untouched():
    system = tandem.tandem_system(1.0, 30.0, 0.5, 0.5)
    with pytest.raises(ValueError, match=r"vortical must be one of \('all', 'modes'\)"):
        couple(system, 0, LAM, ibpa_deg=BETA, modes=1, vortical="some")
    one = couple(system, 0, LAM, ibpa_deg=BETA, include_decaying=True)
    assert np.array_equal(one.C, couple(system, 0, LAM, ibpa_deg=BETA, include_decaying=True, vortical="modes").C)


SLOW = (1.3, -20.0, 0.7, 2.0, -100.0)          # the case where K = 4 is not enough at a quarter chord


def test_the_error_after_order_K_is_the_decay_of_the_first_acoustic_order_left_out():
    s, xi, mach, lam, beta = SLOW
    gap = 0.25
    direct = tandem.solve(s, xi, mach, lam, beta, gap).delta
    system = tandem.tandem_system(s, xi, mach, gap)
    for k in range(2, 9):
        err = abs(_delta(couple(system, 0, lam, ibpa_deg=beta, modes=k, include_decaying=True)) - direct) / abs(direct)
        rate, decay = first_dropped_decay(system, 0, lam, beta, k)
        assert decay < err < 30 * decay, k                   # measured 2.5 to 11 times D_K
    assert first_dropped_decay(system, 0, lam, beta, 4)[0] == pytest.approx(29.44, abs=0.01)  # p = +5


@pytest.mark.parametrize("case, gap, expected", [(SLOW + ((1, 1), 0.0), 0.25, 6),
                                                  ((2.0, 10.0, 0.4, 1.2, -150.0, (1, 1), -0.4), 0.25, 11),
                                                  ((0.8, 50.0, 0.45, 1.5, 150.0, (1, 2), -0.3), 0.25, 2)],
                         ids=["slow", "pitch 2", "1:2"])
def test_the_order_the_package_recommends_is_within_1e_3(case, gap, expected):
    s, xi, mach, lam, beta, blades, offset = case
    system = tandem.tandem_system(s, xi, mach, gap, blades=blades)
    k = modes_for(system, 0, lam, beta)
    assert k == expected
    direct = tandem.solve(s, xi, mach, lam, beta, gap, blades=blades, tangential_offset=offset).delta
    kw = dict(ibpa_deg=beta, include_decaying=True, tangential_offsets=[0.0, offset])
    assert abs(_delta(couple(system, 0, lam, modes=k, **kw)) - direct) < 1e-3 * abs(direct)
