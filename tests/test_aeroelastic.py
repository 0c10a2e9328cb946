"""Tests for rowcouple.response.structure: Eqs. (2), (5), (9)-(13), (23), (24) and Eq. (7)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from rowcouple.response import amplitudes, eigenproblem as eig, structure as ae

# Paper-like structure (configuration tables): r = 0.4, mu = 200, g = 0.5 %.
R, MU, G = 0.4, 200.0, 0.005


def p_of(lam, r=R, mu=MU):
    return math.pi / 16.0 * lam**2 * r**2 * mu


# A three-row case: row 1 is the reference row; rows 0 and 2 are in moving frames.
LAM = np.array([1.4, 1.0, 0.7])
SHIFT = np.array([0.35, 0.0, -0.25])
WU = np.array([1.1, 1.0, 0.9])
DAMP = np.array([0.005, 0.01, 0.003])
DIAG = np.array([-0.30 - 0.20j, -0.45 + 0.35j, 0.10 - 0.15j])
J = 1


def dc(coefficients, **kw):
    opts = dict(reference_row=J, frequency_shift=SHIFT, natural_frequency=WU)
    opts.update(kw)
    return eig.dynamic_coupling_roots(coefficients, LAM, R, MU, DAMP, **opts)


def q_of(gamma):
    s = 1.0 / np.sqrt(gamma)
    return s / s.real


# ----------------------------------------------------------------- structure, S_j
def test_structural_coefficient_is_eq2_divided_by_rho_v2_c2():
    rho, v, c = 1.23, 171.0, 0.083
    r, mu, g = 0.37, 187.0, 0.012
    omega, omega_u = 2.1e3, 1.97e3
    m = mu * math.pi * rho * (c / 2) ** 2
    inertia = m * r**2 * (c / 2) ** 2
    lhs = (-inertia * omega**2 + (1 + 2j * g) * inertia * omega_u**2) / (rho * v**2 * c**2)
    lam, gamma = omega * c / v, omega_u**2 / omega**2
    s = ae.structural_coefficient(gamma, lam, r, mu, g)
    # Eq. (2): -S_j alpha_j = M_j / (rho V^2 c^2), so that Eq. (5) reads (S_j + C_jj) alpha_j = ...
    assert complex(s) == pytest.approx(-lhs, rel=1e-13)
    assert float(ae.inertia_parameter(lam, r, mu)) == pytest.approx(
        inertia * omega**2 / (rho * v**2 * c**2), rel=1e-13)


def test_structural_coefficient_broadcasts():
    gam = np.array([0.9, 1.0 + 0.1j, 1.2])
    s = ae.structural_coefficient(gam, 1.0, R, MU, G)
    assert s.shape == (3,)
    np.testing.assert_allclose(s, p_of(1.0) * (1 - (1 + 2j * G) * gam), rtol=1e-14)


# ------------------------------------------------------------- Eq. (13) branch
def test_eigen_root_branch_and_flutter_sign():
    # A growing oscillation: omega/omega_u = 1.1 - 0.02i  (exp(i omega t) grows).
    w = 1.1 - 0.02j
    root = complex(ae.eigen_root(1.0 / w**2))
    assert root == pytest.approx(1j * w, abs=1e-14)
    assert root.real == pytest.approx(-w.imag)          # Re(i/sqrt g) = -Im(omega)/omega_u > 0
    assert root.imag == pytest.approx(w.real)           # frequency ratio
    rng = np.random.default_rng(3)
    gam = rng.normal(size=50) + 1j * rng.normal(size=50)
    assert np.all(ae.eigen_root(gam).imag >= 0.0)       # principal sqrt: positive frequency


# ---------------------------------------------------------------- NC and AC
def test_single_row_closed_form_satisfies_s_plus_c_zero():
    rng = np.random.default_rng(0)
    c = rng.normal(size=7) + 1j * rng.normal(size=7)
    lam = rng.uniform(0.2, 3.0, size=7)
    for func in (eig.isolated_roots, eig.aerodynamic_coupling_roots):   # Eq. (24), Eq. (23)
        res = func(c, lam, R, MU, G)
        residual = ae.structural_coefficient(res.gamma, lam, R, MU, G) + c
        np.testing.assert_allclose(residual, 0.0, atol=1e-12)
        np.testing.assert_allclose(res.root, 1j / np.sqrt(res.gamma), rtol=1e-15)
        np.testing.assert_array_equal(res.stable, res.root.real <= 0)
        np.testing.assert_array_equal(res.frequency_ratio, res.root.imag)


def test_pure_structure_root():
    res = eig.isolated_roots(0.0, 1.0, R, MU, G)
    expected = 1j / np.sqrt(1.0 / (1.0 + 2j * G))
    assert complex(res.root) == pytest.approx(expected, rel=1e-15)
    assert complex(res.root) == pytest.approx(1j - G, abs=G**2)       # ~ i - g
    assert res.root.real < 0 and bool(res.stable)
    assert complex(eig.isolated_roots(0.0, 1.0, R, MU, 0.0).root) == 1j


def test_aerodynamic_damping_sign():
    # Im(C) > 0 feeds energy in: Re(root) ~ Im(C)/(2P) - g.
    p = p_of(1.0)
    for im_c in (-0.2, 0.0, 0.2):
        root = complex(eig.aerodynamic_coupling_roots(1j * im_c, 1.0, R, MU, G).root)
        assert root.real == pytest.approx(im_c / (2 * p) - G, abs=1e-4)
    assert not bool(eig.aerodynamic_coupling_roots(0.2j, 1.0, R, MU, G).stable)


def test_row_roots_are_frozen():
    res = eig.isolated_roots([0.1, 0.2], 1.0, R, MU, G)
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.gamma = 0
    with pytest.raises(ValueError):
        res.root[0] = 0


# ------------------------------------------------------------------- Eqs. (10), (12)
def test_frequency_ratios_and_row_gammas():
    q = 1.0 - 0.03j
    ratios = ae.frequency_ratios(q, SHIFT)
    # Eq. (10): omega_l = omega_j + real shift; imaginary parts equal.
    omega_j = 2.0 * q                                    # Re(omega_j) = 2, arbitrary unit
    omega_l = omega_j + 2.0 * SHIFT
    np.testing.assert_allclose(ratios, omega_j / omega_l, rtol=1e-15)
    np.testing.assert_allclose(omega_l.imag, omega_j.imag)
    gam = 0.97 + 0.02j
    gl = ae.row_gammas(gam, ratios, WU / WU[J])
    omega_u = 1.7 * WU                                   # any common unit
    np.testing.assert_allclose(gl, omega_u**2 / omega_l**2 * (gam * omega_j**2 / omega_u[J] ** 2),
                               rtol=1e-14)


# ---------------------------------------------------------------------- DC
def test_dc_decoupled_gives_each_rows_ac_root():
    roots = dc(np.diag(DIAG))
    assert len(roots) == 3
    assert sorted(rt.dominant_row for rt in roots) == [0, 1, 2]
    reals = [rt.root.real for rt in roots]
    assert reals == sorted(reals, reverse=True)          # least stable first
    for rt in roots:
        l = rt.dominant_row
        np.testing.assert_allclose(rt.eigenvector, np.eye(3)[l], atol=1e-12)
        ac_l = complex(eig.single_row_gamma(DIAG[l], LAM[l], R, MU, DAMP[l]))   # Eq. (23), row l
        # gamma_l back from Eq. (12) with the converged ratios satisfies row l's closed form.
        gl = ae.row_gammas(rt.gamma, rt.omega_ratios, WU / WU[J])
        np.testing.assert_allclose(gl, rt.row_gammas, rtol=1e-14)
        assert gl[l] == pytest.approx(ac_l, rel=1e-9)
        # Independent route: row l's root fixes Im/Re of omega_l; Eq. (10) gives omega_j.
        t_l = (1 / np.sqrt(ac_l)).imag / (1 / np.sqrt(ac_l)).real
        q = 1 + 1j * t_l * (1 + SHIFT[l])
        expected = ac_l * (WU[J] / WU[l]) ** 2 * ((q + SHIFT[l]) / q) ** 2
        assert rt.gamma == pytest.approx(expected, rel=1e-9)
        assert rt.stable == (rt.root.real <= 0)
        assert rt.frequency_ratio == rt.root.imag
        if l == J:
            assert rt.gamma == pytest.approx(ac_l, rel=1e-12)
        else:
            assert rt.iterations > 1


def test_dc_weak_coupling_close_to_decoupled_and_det_zero():
    rng = np.random.default_rng(42)
    off = 1e-3 * (rng.normal(size=(3, 3)) + 1j * rng.normal(size=(3, 3)))
    c = np.diag(DIAG) + off - np.diag(np.diag(off))
    decoupled = {rt.dominant_row: rt for rt in dc(np.diag(DIAG))}
    for rt in dc(c):
        ref = decoupled[rt.dominant_row]
        assert abs(rt.root - ref.root) < 1e-3
        assert abs(rt.root - ref.root) > 0                # the coupling does act
        a = ae.system_matrix(rt.gamma, c, rt.omega_ratios, LAM, R, MU, DAMP, WU / WU[J])
        scale = np.prod(np.abs(np.diag(a - c)) + np.abs(np.diag(c))) + 1.0
        assert abs(np.linalg.det(a)) / scale < 1e-12          # Eq. (9)
        np.testing.assert_allclose(a @ rt.eigenvector, 0.0, atol=1e-11)
        assert np.max(np.abs(rt.eigenvector)) == 1.0
        assert rt.eigenvector[rt.dominant_row] == 1.0
        # Converged: the ratios from this root reproduce the ones used.
        again = ae.frequency_ratios(q_of(rt.gamma), SHIFT)
        np.testing.assert_allclose(again, rt.omega_ratios, rtol=1e-9)
        assert rt.last_change < 1e-10


def test_dc_without_frame_motion_converges_in_one_step():
    rng = np.random.default_rng(7)
    c = np.diag(DIAG) + 0.05 * (rng.normal(size=(3, 3)) + 1j * rng.normal(size=(3, 3)))
    roots = dc(c, frequency_shift=np.zeros(3))
    assert [rt.iterations for rt in roots] == [1, 1, 1]
    np.testing.assert_array_equal(np.array([rt.omega_ratios for rt in roots]), 1.0)


def test_dc_plain_and_secant_iterations_agree():
    c = np.diag(DIAG) + 0.01 * np.ones((3, 3))
    fast = dc(c)
    plain = dc(c, accelerate=False)
    for a, b in zip(fast, plain):
        assert a.gamma == pytest.approx(b.gamma, rel=1e-8)
        assert a.iterations <= b.iterations
    assert sum(rt.iterations for rt in fast) < sum(rt.iterations for rt in plain)


@pytest.mark.parametrize("shift", [-0.6, -0.9])
def test_dc_secant_converges_where_plain_iteration_diverges(shift):
    # The plain update contracts by ~|d/(1 + d)| for a root of row l != j: > 1 here.
    d = np.array([shift, 0.0, 0.9 * shift])
    lam = 1.0 + d
    c = np.diag(DIAG)
    kw = dict(reference_row=J, frequency_shift=d)
    with pytest.raises(eig.ConvergenceError):
        eig.dynamic_coupling_roots(c, lam, R, MU, DAMP, accelerate=False, **kw)
    roots = eig.dynamic_coupling_roots(c, lam, R, MU, DAMP, **kw)
    # Each track stays on its own row despite large steps in Im(q).
    assert sorted(rt.dominant_row for rt in roots) == [0, 1, 2]
    for rt in roots:
        l = rt.dominant_row
        ac_l = complex(eig.single_row_gamma(DIAG[l], lam[l], R, MU, DAMP[l]))
        assert rt.row_gammas[l] == pytest.approx(ac_l, rel=1e-8)


def test_dc_non_convergence_raises_with_diagnostics():
    with pytest.raises(eig.ConvergenceError) as info:
        dc(np.diag(DIAG), max_iter=1)
    err = info.value
    assert isinstance(err, RuntimeError)
    assert err.root_index in (0, 1, 2)
    assert err.case_index is None
    assert err.last_change > 1e-10
    assert err.iterations == 1 == len(err.history) == err.max_iter
    assert "did not converge" in str(err)


def test_dc_batch_matches_single_cases():
    rng = np.random.default_rng(11)
    cases = np.array([np.diag(DIAG) + 0.02 * k * (rng.normal(size=(3, 3)) + 1j * rng.normal(size=(3, 3)))
                      for k in range(5)])
    batch = eig.dynamic_coupling_roots_batch(cases, LAM, R, MU, DAMP, reference_row=J,
                                             frequency_shift=SHIFT, natural_frequency=WU)
    assert batch.gamma.shape == (5, 3) and batch.eigenvector.shape == (5, 3, 3)
    for k in range(5):
        single = dc(cases[k])
        for a, b in zip(batch.case(k), single):
            assert a.gamma == pytest.approx(b.gamma, rel=1e-9)
            assert a.dominant_row == b.dominant_row
    with pytest.raises(eig.ConvergenceError) as info:
        eig.dynamic_coupling_roots_batch(cases, LAM, R, MU, DAMP, reference_row=J,
                                         frequency_shift=SHIFT, natural_frequency=WU, max_iter=2)
    assert info.value.case_index is not None and len(info.value.case_index) == 1


def test_stability_root_is_frozen():
    rt = dc(np.diag(DIAG))[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        rt.gamma = 0
    with pytest.raises(ValueError):
        rt.eigenvector[0] = 2.0


# --------------------------------------------------------------- forced response
X = np.linspace(0.9, 1.1, 4001)
C_HAT, CG_HAT, UPWASH = -0.05 - 0.02j, 0.8 + 0.3j, 0.01


def test_forced_response_zero_coupling_equals_isolated():
    lam = np.array([8.0, 16.32, 9.0])
    iso = amplitudes.isolated_response(X, C_HAT, CG_HAT, UPWASH, lam[J], R, MU, G)
    c = np.diag([0.3 + 0.1j, C_HAT, -0.2 - 0.4j])
    cg = np.diag([0.5, CG_HAT, 0.7])
    b = amplitudes.gust_forcing(cg, [0.0, UPWASH, 0.0])
    assert b[J] == pytest.approx(-UPWASH * CG_HAT)
    ac = amplitudes.aerodynamic_coupling_response(X, c[J, J], b[J], lam[J], R, MU, G)
    full = amplitudes.dynamic_coupling_response(X, c, b, lam, R, MU, G, reference_row=J,
                                                frequency_shift=[-0.5, 0.0, -0.45], natural_frequency=WU)
    assert full.shape == (X.size, 3)
    np.testing.assert_allclose(ac, iso, rtol=1e-13)
    np.testing.assert_allclose(full[:, J], iso, rtol=1e-12)
    np.testing.assert_array_equal(full[:, [0, 2]], 0.0)


def test_forced_response_resonance_near_natural_frequency():
    lam = 1.0
    amp = np.abs(amplitudes.isolated_response(X, C_HAT, CG_HAT, UPWASH, lam, R, MU, G))
    x_peak = X[np.argmax(amp)]
    p = p_of(lam)
    assert abs(x_peak - 1.0) < 2 * abs(C_HAT) / p            # light aerodynamic loading
    # Peak of |S + C|^{-1} over real y = 1/x^2, in closed form.
    k = p * (1 + 2j * G)
    y_star = ((p + C_HAT) * np.conj(k)).real / abs(k) ** 2
    assert x_peak == pytest.approx(1 / math.sqrt(y_star), abs=X[1] - X[0])
    assert amp.max() > 10 * max(amp[0], amp[-1])


def test_dc_response_solves_eq7():
    rng = np.random.default_rng(5)
    c = np.diag(DIAG) + 0.1 * (rng.normal(size=(3, 3)) + 1j * rng.normal(size=(3, 3)))
    b = rng.normal(size=3) + 1j * rng.normal(size=3)
    x = np.array([0.8, 1.0, 1.3])
    alpha = amplitudes.dynamic_coupling_response(x, c, b, LAM, R, MU, DAMP, reference_row=J,
                                                 frequency_shift=SHIFT, natural_frequency=WU)
    for xi, al in zip(x, alpha):
        ratios = 1 / (1 + SHIFT)                               # real frequency: q = 1
        a = ae.system_matrix(1 / xi**2, c, ratios, LAM, R, MU, DAMP, WU / WU[J])
        np.testing.assert_allclose(a @ al, b, atol=1e-12)


# ------------------------------------------------------------------ validation
GOOD = dict(reduced_frequency=1.0, radius_of_gyration=R, mass_ratio=MU, damping=G)


@pytest.mark.parametrize("name, value", [
    ("mass_ratio", 0.0), ("mass_ratio", -200.0), ("radius_of_gyration", 0.0),
    ("radius_of_gyration", -0.4), ("damping", -0.01), ("reduced_frequency", 0.0),
    ("reduced_frequency", -1.0), ("mass_ratio", float("nan")), ("damping", float("inf")),
])
def test_single_row_rejects_bad_structure(name, value):
    kw = dict(GOOD, **{name: value})
    with pytest.raises(ValueError, match=name):
        eig.isolated_roots(0.1, **kw)
    with pytest.raises(ValueError, match=name):
        amplitudes.isolated_response(1.0, 0.1, 0.5, 0.01, **kw)


def test_single_row_rejects_nan_coefficient_and_bad_shapes():
    with pytest.raises(ValueError, match="isolated_coefficient|coefficient"):
        eig.isolated_roots(complex("nan+1j"), **GOOD)
    with pytest.raises(ValueError, match="self_coefficient"):
        eig.aerodynamic_coupling_roots(np.array([1j, np.nan]), **GOOD)
    with pytest.raises(ValueError, match="reduced_frequency"):
        eig.isolated_roots([0.1, 0.2, 0.3], [1.0, 2.0], R, MU, G)
    with pytest.raises(ValueError, match="frequency_ratio"):
        amplitudes.isolated_response([0.9, 0.0], 0.1, 0.5, 0.01, **GOOD)
    with pytest.raises(ValueError, match="forcing"):
        amplitudes.aerodynamic_coupling_response([0.9, 1.0], 0.1, [1.0, 2.0, 3.0], **GOOD)
    with pytest.raises(ValueError, match="mass_ratio"):
        eig.isolated_roots(0.1, 1.0, R, 200.0 + 1j, G)               # complex where real is due
    with pytest.raises(ValueError, match="damping"):
        eig.isolated_roots(0.1, 1.0, R, MU, "small")


@pytest.mark.parametrize("change, name", [
    (dict(coefficients=np.ones((3, 2))), "coefficients"),
    (dict(coefficients=np.diag([1.0, np.nan, 1.0])), "coefficients"),
    (dict(reduced_frequency=[1.0, 1.0]), "reduced_frequency"),
    (dict(reduced_frequency=[1.4, 0.0, 0.7]), "reduced_frequency"),
    (dict(reduced_frequency=[1.4, -1.0, 0.7]), "reduced_frequency"),
    (dict(mass_ratio=[200.0, 0.0, 200.0]), "mass_ratio"),
    (dict(radius_of_gyration=[0.4, 0.4, -0.4]), "radius_of_gyration"),
    (dict(damping=[0.0, -1e-3, 0.0]), "damping"),
    (dict(frequency_shift=[0.35, 0.1, -0.25]), "frequency_shift"),
    (dict(frequency_shift=[0.35, 0.0, np.nan]), "frequency_shift"),
    (dict(natural_frequency=[1.0, 0.0, 1.0]), "natural_frequency"),
    (dict(reference_row=3), "reference_row"),
    (dict(tol=0.0), "tol"),
    (dict(max_iter=0), "max_iter"),
])
def test_dc_rejects_bad_input(change, name):
    kw = dict(coefficients=np.diag(DIAG), reduced_frequency=LAM, radius_of_gyration=R,
              mass_ratio=MU, damping=DAMP, reference_row=J, frequency_shift=SHIFT,
              natural_frequency=WU)
    kw.update(change)
    with pytest.raises(ValueError, match=name):
        eig.dynamic_coupling_roots(**kw)


def test_dc_response_rejects_bad_input():
    args = (np.diag(DIAG), [0.0, 1.0, 0.0], LAM, R, MU, DAMP)
    kw = dict(reference_row=J, frequency_shift=SHIFT)
    with pytest.raises(ValueError, match="forcing"):
        amplitudes.dynamic_coupling_response(1.0, args[0], [1.0, 0.0], *args[2:], **kw)
    with pytest.raises(ValueError, match="frequency_ratio"):
        amplitudes.dynamic_coupling_response(-1.0, *args, **kw)
    with pytest.raises(ValueError, match="frequency_ratio"):
        amplitudes.dynamic_coupling_response(np.ones(4), np.array([args[0]] * 3), *args[1:], **kw)
    with pytest.raises(ValueError, match="reduced_frequency"):
        amplitudes.dynamic_coupling_response(1.0, *args[:2], [1.4, 1.0, -0.7], *args[3:], **kw)
