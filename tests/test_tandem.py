"""The direct two-row solution (rowcouple.coupling.tandem): its kernel, its limits, its invariances.

Case: s/c = 1, stagger 30 deg, M = 0.5. At lambda = 1 the r = 0 mode of row A
is cut on for -24.9 < beta < 44.0 deg (beta = 20 deg: one mode cut on); at
lambda = 2 pi for -156.3 < beta < 276.3 deg (beta = 90 deg). For row B at
s/c = 1/2 the windows halve, and beta_B = 10 deg (45 deg) is again its only
cut-on mode; the odd component (beta_B + 180 deg) is cut off.
"""

import math

import numpy as np
import pytest

from rowcouple.coupling import tandem
from rowcouple.isolated.cascade import CascadeResponse, FlatPlateCascade
from rowcouple.coupling.system import couple
from rowcouple.flow.modes import resonant_ibpa_rad

S, XI, M = 1.0, 30.0, 0.5
CASES = [(1.0, 20.0), (2 * np.pi, 90.0)]


def test_case_has_exactly_one_cut_on_mode_per_row():
    for lam, beta in CASES:
        # row A: the modes beta + 360 r; row B (s_A/2): both components beta/2 + 180 j + 360 r
        for s, phases in ((1.0, [beta]), (0.5, [beta / 2, beta / 2 + 180.0])):
            lo, hi = np.degrees(resonant_ibpa_rad(s, math.radians(XI), M, lam))
            on = [b + 360 * r for r in range(-3, 4) for b in phases if lo < b + 360 * r < hi]
            assert on == [phases[0]]


@pytest.mark.parametrize("lam,beta", CASES + [(1.0, 120.0)])
@pytest.mark.parametrize("xi", [30.0, -20.0])
def test_mode_sum_kernel_on_the_chord_line_is_the_cascade_kernel(lam, beta, xi):
    # Section 2 of the module docstring, summed mode by mode (no closed-form tail),
    # against the isolated cascade's kernel (asymptotic tail + exact wake sum).
    cas = FlatPlateCascade(S, xi, M, lam, beta, n_points=8)
    x = math.radians(xi)
    m = math.radians(beta) / S
    p = np.arange(-400, 401)
    md = tandem._modal(m + 2 * np.pi * p / S, lam, M, x)
    for d in (0.3, 0.7, -0.3, -0.8):
        side = "down" if d > 0 else "up"
        dx, dy = d * math.cos(x), d * math.sin(x)
        val = np.sum(md[side]["A"] * np.exp(1j * (md[side]["k"] * dx + md["m"] * dy))) / S
        if d > 0:
            val += tandem.vortical_sum(dy - dx * math.tan(x), S, m * S, lam, xi) \
                * np.exp(-1j * lam * dx / math.cos(x))
        ref = cas.kernel(np.array([d]))[0]
        assert abs(val - ref) < 1e-12 * (1 + abs(ref))


@pytest.mark.parametrize("eta", [0.0, 0.3, -1.7, 2.5])
@pytest.mark.parametrize("lam,beta", CASES)
def test_convected_sum_closed_form_and_its_tail_bound(eta, lam, beta):
    phase = math.radians(beta)
    exact = tandem.vortical_sum(eta, S, phase, lam, XI)
    errors = []
    for P in (50, 200, 800):
        err = abs(tandem.vortical_mode_sum(eta, S, phase, lam, XI, P) - exact)
        assert err <= tandem.vortical_tail_bound(S, phase, lam, XI, P)
        errors.append(err)
    assert errors[2] < errors[0]
    if eta == 0.0:  # the cascade's nu: (lam/2) sinh a / (cosh a - cos b)
        a = lam * S * math.cos(math.radians(XI))
        b = lam * S * math.sin(math.radians(XI)) + phase
        assert exact == pytest.approx(0.5 * lam * math.sinh(a) / (math.cosh(a) - math.cos(b)), rel=1e-13)


def test_loading_transform_is_the_cascade_transform():
    cas = FlatPlateCascade(S, XI, M, 1.0, 20.0, n_points=16)
    c = np.random.default_rng(1).normal(size=16) + 0.3j
    K = np.array([1.3, -2.0 + 0.5j, 3.0 + 20.0j, -4.0 - 8.0j])
    T, log_scale = tandem.loading_transform(K, 16)
    ours = (T @ c) * np.exp(log_scale)
    ref = CascadeResponse(cas, "basis", c).loading_transform(K)
    np.testing.assert_allclose(ours, ref, rtol=1e-12)


@pytest.mark.parametrize("blades", [(1, 1), (1, 2)])
@pytest.mark.parametrize("lam,beta", CASES)
def test_large_gap_with_the_one_mode_wake_tends_to_the_one_mode_model(blades, lam, beta):
    # vortical="mode0" keeps only the p = 0 convected wave between the rows, as the
    # one-mode model does; every other acoustic mode decays, so the difference
    # falls like exp(-|Im k| g) of the least damped one.
    errs = []
    for g in (1.0, 2.0, 4.0):
        sys_ = tandem.tandem_system(S, XI, M, g, blades=blades)
        cs = couple(sys_, 0, lam, ibpa_deg=beta, tangential_offsets=[0.0, 0.2])
        r = tandem.solve(S, XI, M, lam, beta, g, blades=blades, tangential_offset=0.2,
                         vortical="mode0", n_points=16)
        d_wave = cs.C[0, 0] - cs.C_isolated[0]
        assert r.isolated == pytest.approx(cs.C_isolated[0], rel=1e-12)
        errs.append(abs(r.delta - d_wave) / abs(d_wave))
        if g == 4.0:
            assert errs[-1] < 1e-7
            assert abs(r.moment_B - cs.C[1, 0]) < 1e-7 * abs(cs.C[1, 0])
            assert abs(M**2 * r.upstream_wave - cs.leaving_upstream[0]) < 1e-7
            assert abs(M**2 * r.downstream_wave - cs.leaving_downstream[0, 0]) < 1e-7
    assert errs[0] > errs[1] > errs[2]


@pytest.mark.parametrize("blades", [(1, 1), (1, 2)])
def test_the_other_convected_modes_do_not_decay_with_the_gap(blades):
    # The wake sheets of row A carry every mode m + 2 pi p / s_A; none decays, so the
    # full answer keeps a difference from the one-mode wake that does not fall with
    # the gap (it is periodic in g, with period s / tan(xi) in the leading-edge
    # station, where B's blades meet A's wake sheets again). Measured at
    # g = 4, 8, 16: 1.4 %, 12 %, 1.8 % in Delta C for s_B = s_A; 0.8 %, 1.0 %, 1.0 %
    # for s_B = s_A/2 (and 9 - 34 % in row B's moment). An acoustic decaying wave
    # would be below 1e-9 at g = 4.
    lam, beta = CASES[0]
    for g in (4.0, 8.0, 16.0):
        full = tandem.solve(S, XI, M, lam, beta, g, blades=blades, n_points=16)
        one = tandem.solve(S, XI, M, lam, beta, g, blades=blades, n_points=16, vortical="mode0")
        assert abs(full.delta - one.delta) > 5e-3 * abs(one.delta)
        assert abs(full.moment_B - one.moment_B) > 1e-2 * abs(one.moment_B)


@pytest.mark.parametrize("lam,beta", CASES)
def test_convergence_in_points_and_modes(lam, beta):
    g = 0.25
    ref = tandem.solve(S, XI, M, lam, beta, g, blades=(1, 2), n_points=32)
    low = tandem.solve(S, XI, M, lam, beta, g, blades=(1, 2), n_points=16)
    assert abs(low.delta - ref.delta) < 1e-8 * abs(ref.moment_A)
    coarse = tandem.solve(S, XI, M, lam, beta, g, blades=(1, 2), n_points=32, tol=1e-8)
    fine = tandem.solve(S, XI, M, lam, beta, g, blades=(1, 2), n_points=32, tol=1e-16)
    assert abs(fine.delta - ref.delta) < 1e-13
    assert 1e-12 < abs(coarse.delta - ref.delta) < 1e-7
    assert all(fine.n_modes[k] > coarse.n_modes[k] for k in fine.n_modes)


def test_a_longer_common_period_describes_the_same_rows():
    # (2, 2) and (2, 4) split each row into two Bloch components more than needed;
    # the components the excitation does not reach stay unloaded.
    for base, double in (((1, 1), (2, 2)), ((1, 2), (2, 4))):
        a = tandem.solve(S, XI, M, 1.0, 20.0, 0.5, blades=base, tangential_offset=0.13, n_points=16)
        b = tandem.solve(S, XI, M, 1.0, 20.0, 0.5, blades=double, tangential_offset=0.13, n_points=16)
        assert b.delta == pytest.approx(a.delta, rel=1e-10)
        assert b.moment_B == pytest.approx(a.moment_B, rel=1e-10)


def test_mirror_symmetry():
    # y -> -y maps stagger, IBPA and offset to their negatives; the pitch angle and
    # the moment both change sign, so every moment coefficient is unchanged.
    a = tandem.solve(S, XI, M, 1.0, 20.0, 0.5, blades=(1, 2), tangential_offset=0.13, n_points=16)
    b = tandem.solve(S, -XI, M, 1.0, -20.0, 0.5, blades=(1, 2), tangential_offset=-0.13, n_points=16)
    assert b.delta == pytest.approx(a.delta, rel=1e-12)
    assert b.moment_B == pytest.approx(a.moment_B, rel=1e-12)


@pytest.mark.parametrize("y0", [0.0, 0.13])
def test_clocking_by_a_pitch_of_row_b(y0):
    # Moving row B by its own pitch s_B = s_A/2 gives the same rows: Delta C is
    # unchanged and the new reference blade is the old blade 1, whose loading is
    # e^{i m s_B} (even - odd component). The odd component is what carries it.
    s_b = S / 2
    m = math.radians(20.0) / S
    a = tandem.solve(S, XI, M, 1.0, 20.0, 0.5, blades=(1, 2), tangential_offset=y0, n_points=16)
    b = tandem.solve(S, XI, M, 1.0, 20.0, 0.5, blades=(1, 2), tangential_offset=y0 + s_b, n_points=16)
    c = tandem.solve(S, XI, M, 1.0, 20.0, 0.5, blades=(1, 2), tangential_offset=y0 + S, n_points=16)
    assert b.delta == pytest.approx(a.delta, rel=1e-11)
    even, odd = a.component_moments[1], a.component_moments[2]
    assert abs(odd) > 0.05 * abs(even)
    assert b.moment_B == pytest.approx(np.exp(1j * m * s_b) * (even - odd), rel=1e-11)
    assert c.delta == pytest.approx(a.delta, rel=1e-11)
    assert c.moment_B == pytest.approx(np.exp(1j * m * S) * a.moment_B, rel=1e-11)


def test_delta_depends_on_clocking_between_whole_pitches():
    a = tandem.delta_moment(S, XI, M, 1.0, 20.0, 0.5, blades=(1, 2), n_points=16)
    b = tandem.delta_moment(S, XI, M, 1.0, 20.0, 0.5, blades=(1, 2), tangential_offset=0.13, n_points=16)
    assert abs(a - b) > 0.02 * abs(a)


def test_sparse_row_b_isolated_limit():
    # s_B = n s_A: A's loading in the excitation's Bloch phase sees row B through
    # the modes m + 2 pi q / s_A with the factor 1/s_B, so Delta C = O(sigma_B).
    # (The lattice m + 2 pi p / s_B refines as s_B grows and n Delta C fluctuates
    # about its limit by some tens of percent: measured 0.0057, 0.0067, 0.0054 for n = 2, 4, 8.)
    d = {n: tandem.delta_moment(S, XI, M, 1.0, 20.0, 0.5, blades=(n, 1), n_points=16) for n in (2, 4, 8)}
    assert abs(d[8]) < abs(d[4]) < abs(d[2])
    scaled = [n * abs(d[n]) for n in (2, 4, 8)]
    assert max(scaled) / min(scaled) < 1.5
    assert abs(d[8]) < 0.3 * abs(d[2])


def test_plunge_excitation_runs_and_differs_from_pitch():
    p = tandem.solve(S, XI, M, 1.0, 20.0, 0.5, excitation="plunge", n_points=16)
    t = tandem.solve(S, XI, M, 1.0, 20.0, 0.5, excitation="pitch", n_points=16)
    iso = FlatPlateCascade(S, XI, M, 1.0, 20.0, n_points=16).response("plunge").moment(0.5)
    assert p.isolated == pytest.approx(iso, rel=1e-12)
    assert abs(p.delta - t.delta) > 1e-3 * abs(t.delta)


@pytest.mark.parametrize("kw,match", [
    (dict(gap=0.0), "gap"), (dict(gap=-1.0), "gap"), (dict(mach=1.0), "mach"),
    (dict(reduced_frequency=0.0), "reduced_frequency"), (dict(blades=(1, 0)), "blades"),
    (dict(blades=(1, 1.5)), "blades"), (dict(excitation="gust"), "excitation"),
    (dict(vortical="none"), "vortical"), (dict(stagger_deg=90.0), "stagger_deg"),
    (dict(moving="C"), "moving"),
])
def test_bad_input_names_the_parameter(kw, match):
    args = dict(space_chord=S, stagger_deg=XI, mach=M, reduced_frequency=1.0, ibpa_deg=20.0, gap=0.5)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        tandem.solve(**args)


@pytest.mark.parametrize("blades", [(1, 1), (1, 2)])
@pytest.mark.parametrize("lam,beta", CASES + [(1.0, 120.0)])
def test_one_kept_mode_is_exactly_the_one_mode_model_with_decaying_waves(blades, lam, beta):
    # Truncating both cross-kernels to the excitation's mode p = 0 (acoustic, cut on or
    # off, and convected) is the wave model of rowcouple.coupling.system with include_decaying:
    # the same isolated rows, the same single mode. Agreement to rounding at every gap,
    # also the small ones where the full answer differs by tens of percent.
    for g in (0.25, 0.5):
        sys_ = tandem.tandem_system(S, XI, M, g, blades=blades)
        cs = couple(sys_, 0, lam, ibpa_deg=beta, include_decaying=True, tangential_offsets=[0.0, 0.2],
                    n_points=16)
        for modes in (0, [math.radians(beta) / S]):
            r = tandem.solve(S, XI, M, lam, beta, g, blades=blades, tangential_offset=0.2,
                             modes=modes, n_points=16)
            d_wave = cs.C[0, 0] - cs.C_isolated[0]
            assert abs(r.delta - d_wave) < 1e-12 * abs(d_wave)
            assert abs(r.moment_B - cs.C[1, 0]) < 1e-12 * abs(cs.C[1, 0])
            assert abs(M**2 * r.upstream_wave - cs.leaving_upstream[0]) < 1e-14


@pytest.mark.parametrize("lam,beta", CASES)
def test_kept_modes_converge_to_the_full_solution(lam, beta):
    # The convected terms V_p ~ 1/p^2 make the convergence in the number of kept
    # modes algebraic: measured at g = 0.25, s_B = s_A (lambda = 1): relative error
    # 1.3, 0.17, 2.5e-2, 1.2e-3, 5e-5, 1.1e-4, 1.3e-5 for K = 0, 1, 2, 4, 8, 16, 32.
    ref = tandem.solve(S, XI, M, lam, beta, 0.25, n_points=16)
    err = {K: abs(tandem.solve(S, XI, M, lam, beta, 0.25, modes=K, n_points=16).delta - ref.delta)
           / abs(ref.delta) for K in (0, 2, 8, 32)}
    assert err[0] > err[2] > err[8] > err[32]
    assert err[32] < 1e-4
    with pytest.raises(ValueError, match="lattice"):
        tandem.solve(S, XI, M, lam, beta, 0.25, modes=[0.123], n_points=16)
    with pytest.raises(ValueError, match="modes"):
        tandem.solve(S, XI, M, lam, beta, 0.25, modes=-1, n_points=16)


@pytest.mark.parametrize("blades", [(1, 1), (1, 2)])
def test_row_b_moving_one_mode_is_the_wave_model_column_j_1(blades):
    # Row B vibrates (IBPA of row B, m = beta_B / s_B); truncated to that one mode
    # the direct solution is couple(system, 1, ...) with decaying waves.
    lam, beta_b = 1.0, 10.0
    for g in (0.25, 1.0):
        sys_ = tandem.tandem_system(S, XI, M, g, blades=blades)
        cs = couple(sys_, 1, lam, ibpa_deg=beta_b, include_decaying=True, tangential_offsets=[0.0, 0.2],
                    n_points=16)
        r = tandem.solve(S, XI, M, lam, beta_b, g, blades=blades, tangential_offset=0.2, modes=0,
                         moving="B", n_points=16)
        assert r.isolated == pytest.approx(cs.C_isolated[1], rel=1e-12)
        assert abs(r.delta - (cs.C[1, 1] - cs.C_isolated[1])) < 1e-12 * abs(r.delta)
        assert abs(r.moment_A - cs.C[0, 1]) < 1e-12 * abs(cs.C[0, 1])
        full = tandem.solve(S, XI, M, lam, beta_b, g, blades=blades, tangential_offset=0.2,
                            moving="B", n_points=16)
        assert abs(full.delta - r.delta) > 1e-3 * abs(full.delta)


@pytest.mark.parametrize("blades", [(1, 1), (1, 2)])
def test_with_the_convected_modes_complete_the_acoustic_truncation_converges_exponentially(blades):
    # vortical="all": convected terms in closed form, acoustic ones only |p| <= K. The
    # slow convergence of the plain truncation is then gone: measured (lambda = 1,
    # beta = 20 deg, s_B = s_A) at g = 0.25: 1.3, 0.17, 2.0e-2, 2.5e-3, 3.0e-4, 2.6e-6,
    # 8.9e-8 for K = 0, 1, 2, 3, 4, 6, 8; at g = 1: 1.6e-2, 3.4e-6, 9.7e-9, 1.3e-11.
    lam, beta = CASES[0]
    for g, K, bound in ((0.25, 6, 1e-5), (0.5, 4, 1e-6), (1.0, 3, 1e-9)):
        ref = tandem.solve(S, XI, M, lam, beta, g, blades=blades, n_points=16)
        errs = [abs(tandem.solve(S, XI, M, lam, beta, g, blades=blades, n_points=16, modes=k,
                                 vortical="all").delta - ref.delta) / abs(ref.delta)
                for k in range(1, K + 1)]
        assert errs[-1] < bound
        assert all(b < a for a, b in zip(errs, errs[1:]))
