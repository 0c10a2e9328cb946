"""Tests for rowcouple.response.stability: NC (Eq. 24), AC (Eq. 23) and DC (Eq. 9) sweeps."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from rowcouple.response import eigenproblem as eig, structure as ae
from rowcouple.response import roots, stability as st
from rowcouple.flow.configurations import I_ROTOR, II_STATOR, configuration_I, configuration_II

LAM = 1.0
ROTOR, STATOR = I_ROTOR, II_STATOR  # the rows studied: configuration I's rotor, II's stator


@pytest.fixture(scope="module")
def config_I_sweep():
    """Configuration I at the cut-on betas of Fig. 3 (15 deg steps)."""
    system = configuration_I()
    betas = np.arange(-15.0, 136.0, 15.0)
    cs = st.coupled_sweep(system, ROTOR, LAM, betas)
    return system, betas, cs, st.dc_roots(system, ROTOR, LAM, betas, couplings=cs)


@pytest.fixture(scope="module")
def config_II_cases():
    """Configuration II stator: cut on (10), subresonant with the rotors at positive (-60)
    and at negative (60) frame frequency."""
    system = configuration_II()
    betas = np.array([10.0, -60.0, 60.0])
    return system, betas, st.coupled_sweep(system, STATOR, LAM, betas)


def _with(cs, **changes):
    return dataclasses.replace(cs, **changes)


def _own_roots(cs, system, hysteresis="signed"):
    """Each row's isolated root at its own frame frequency, in row j's frequency."""
    kin = cs.kinematics
    n = len(system)
    omega = np.ravel(kin.omega).reshape(n)
    lam = np.ravel(kin.reduced_frequency).reshape(n)
    j = kin.reference_row
    out = []
    for l, row in enumerate(system):
        c = cs.C_isolated[l]
        if lam[l] < 0 and hysteresis == "signed":
            # the conjugate problem is at positive frequency with damping +g
            gam = np.conj(eig.single_row_gamma(np.conj(c), -lam[l], row.radius_gyration,
                                               row.mass_ratio, row.damping))
        elif lam[l] < 0:
            gam = (1.0 + c / ae.inertia_parameter(lam[l], row.radius_gyration, row.mass_ratio)) \
                / (1.0 + 2j * row.damping)
        else:
            gam = eig.single_row_gamma(c, lam[l], row.radius_gyration, row.mass_ratio, row.damping)
        out.append(complex(st.reference_frame_root(gam, omega[l] / omega[j] - 1.0)))
    return np.array(out)


def _match(a, b):
    """Largest distance between two sets of roots, paired greedily."""
    a, b = list(np.ravel(a)), list(np.ravel(b))
    worst = 0.0
    for x in a:
        k = int(np.argmin([abs(x - y) for y in b]))
        worst = max(worst, abs(x - b.pop(k)))
    return worst


# ------------------------------------------------------------------- NC and AC
def test_nc_and_ac_use_isolated_and_self_coefficients(config_I_sweep):
    system, betas, cs, _ = config_I_sweep
    nc = st.nc_roots(system, ROTOR, LAM, betas, couplings=cs)
    ac = st.ac_roots(system, ROTOR, LAM, betas, couplings=cs)
    np.testing.assert_array_equal(nc.coefficient, [c.C_isolated[ROTOR] for c in cs])
    np.testing.assert_array_equal(ac.coefficient, [c.C[ROTOR, ROTOR] for c in cs])
    assert nc.cut_on.all() and ac.solution == "AC"
    row = system[ROTOR]
    ref = eig.isolated_roots(nc.coefficient, LAM, row.radius_gyration, row.mass_ratio, row.damping)
    np.testing.assert_allclose(nc.root, ref.root, rtol=0, atol=1e-15)


def test_nc_and_ac_equal_dc_with_off_diagonal_coupling_zeroed(config_I_sweep):
    """With C off the diagonal set to zero, the DC root of row j is the AC closed form
    (Eq. 23); with the diagonal replaced by the isolated coefficients, the NC one (Eq. 24)."""
    system, betas, cs, _ = config_I_sweep
    ac = st.ac_roots(system, ROTOR, LAM, betas, couplings=cs)
    nc = st.nc_roots(system, ROTOR, LAM, betas, couplings=cs)
    diag = [_with(c, C=np.diag(np.diag(c.C))) for c in cs]
    iso = [_with(c, C=np.diag(c.C_isolated)) for c in cs]
    for couplings, ref in ((diag, ac), (iso, nc)):
        dc = st.dc_roots(system, ROTOR, LAM, betas, couplings=couplings)
        root, _ = dc.least_stable_per_ibpa(ROTOR)
        np.testing.assert_allclose(root, ref.root, rtol=0, atol=1e-12)
        # and the rotor's mode shape is exactly the rotor alone
        k = np.arange(len(betas))
        i = np.argmax(dc.dominant_row == ROTOR, axis=1)
        vec = np.abs(dc.eigenvector[k, i])
        np.testing.assert_allclose(vec[:, [0, 2]], 0.0, atol=1e-12)


# ------------------------------------------------------------------------- DC
def test_dc_with_all_coupling_off_returns_each_rows_own_roots(config_II_cases):
    """C = diag(C_isolated): the DC roots are the three rows' NC roots at their own frame
    frequencies (Eqs. 10-12), including rotors at negative frame frequency (beta = 60)."""
    system, betas, cs = config_II_cases
    off = [_with(c, C=np.diag(c.C_isolated)) for c in cs]
    dc = st.dc_roots(system, STATOR, LAM, betas, couplings=off)
    assert dc.solved.all()
    assert dc.row_reduced_frequency[2, 0] < 0 < dc.row_reduced_frequency[1, 0]
    for k, c in enumerate(off):
        assert _match(dc.root[k], _own_roots(c, system)) < 1e-9


def test_subresonant_dc_roots_are_the_rows_isolated_roots(config_II_cases):
    """Below resonance only vorticity couples, downstream only: A is lower triangular and
    the DC roots are the rows' own NC roots, with the full (not zeroed) coefficients."""
    system, betas, cs = config_II_cases
    dc = st.dc_roots(system, STATOR, LAM, betas, couplings=cs)
    for k in (1, 2):
        c = cs[k]
        assert not dc.cut_on[k] and dc.coupling[k].startswith("vorticity")
        assert np.abs(np.triu(c.C, 1)).max() == 0.0            # nothing runs upstream
        assert np.abs(np.tril(c.C, -1)).max() > 1e-3            # the wakes do reach downstream
        np.testing.assert_allclose(np.diag(c.C), c.C_isolated, rtol=0, atol=1e-15)
        assert _match(dc.root[k], _own_roots(c, system)) < 1e-9
    assert dc.cut_on[0] and dc.coupling[0] == "acoustic+vorticity"


def test_configuration_I_roots_belong_to_single_rows(config_I_sweep):
    """Fig. 4's decoupling, measured on the mode shapes (dominant component = 1).

    The stator share of a rotor root follows first-order perturbation theory,
    ``|C_l,rotor| / |S_l + C_ll|`` at the rotor root: the stators' inertia term
    ``P_l = (pi/16) lam_l^2 r^2 mu`` (about 200 at lam_l ~ 6) dwarfs the
    coefficients, which are not small compared with ``C_ll`` themselves. The share is
    below 0.03 except at beta = 0, where the stators sit at the rotor's own frequency
    (d_l = 0) and their roots lie 0.016 from it: 0.19 there. The rotor share of the
    stator roots stays below 0.03 (0.028 at beta = -15). The two stators mix with each other strongly (their
    roots nearly coincide), so a stator root may be dominated by either stator.
    """
    system, betas, cs, dc = config_I_sweep
    r, mu, g, _ = st.row_structure(system)
    for k, c in enumerate(cs):
        ev = np.abs(dc.eigenvector[k])
        dom = dc.dominant_row[k]
        assert sorted(dom.tolist()).count(ROTOR) == 1
        i = int(np.nonzero(dom == ROTOR)[0][0])
        s = ae.structural_coefficient(dc.row_gammas[k, i], dc.row_reduced_frequency[k], r, mu, g)
        for l in (0, 2):
            estimate = abs(c.C[l, ROTOR]) / abs(s[l] + c.C[l, l])
            assert ev[i, l] == pytest.approx(estimate, rel=0.05, abs=1e-4)
        limit = 0.2 if betas[k] == 0.0 else 0.03
        assert ev[i, [0, 2]].max() < limit
        for ii in np.nonzero(dom != ROTOR)[0]:
            assert ev[ii, ROTOR] < 0.03
    frac = dc.off_dominant_fraction()
    assert frac.shape == dc.root.shape and np.all(frac <= 1.0)


def test_dc_rotor_group_matches_ac(config_I_sweep):
    system, betas, cs, dc = config_I_sweep
    ac = st.ac_roots(system, ROTOR, LAM, betas, couplings=cs)
    root, idx = dc.least_stable_per_ibpa(ROTOR)
    assert np.all(idx >= 0)
    assert np.max(np.abs(root - ac.root)) < 1e-3


# ------------------------------------------------- negative and zero frequency
def test_negative_frequency_rows_get_physical_damping(config_II_cases):
    """A structure-only row at negative frame frequency: 'signed' damping decays
    (Re = -g), the literal (1 + 2ig) would grow (Re = +g)."""
    system, betas, cs = config_II_cases
    zero = [_with(c, C=np.zeros((3, 3), complex)) for c in cs[2:]]
    assert cs[2].kinematics.reduced_frequency.ravel()[0] < 0
    signed = st.dc_roots(system, STATOR, LAM, betas[2:], couplings=zero)
    formal = st.dc_roots(system, STATOR, LAM, betas[2:], couplings=zero, hysteresis="formal")
    g = system[0].damping
    rotor_signed = signed.root[0][signed.dominant_row[0] != STATOR]
    rotor_formal = formal.root[0][formal.dominant_row[0] != STATOR]
    np.testing.assert_allclose(rotor_signed.real, -g, rtol=1e-3)
    np.testing.assert_allclose(rotor_formal.real, +g, rtol=1e-3)
    # the stator (positive frequency) is the same either way
    assert signed.least_stable_per_ibpa(STATOR)[0][0] == pytest.approx(
        formal.least_stable_per_ibpa(STATOR)[0][0], abs=1e-12)


def test_signed_hysteresis_row_scaling_preserves_the_intended_equation():
    rng = np.random.default_rng(1)
    c = rng.normal(size=(3, 3)) + 1j * rng.normal(size=(3, 3))
    lam = np.array([1.2, 1.0, -0.7])
    r, mu, g = 0.4, 200.0, np.array([0.01, 0.02, 0.03])
    c2, kappa = st.signed_hysteresis(c, lam, r, mu, g)
    gam = np.array([0.9 + 0.05j, 1.1 - 0.02j, 1.3 + 0.1j])
    p = ae.inertia_parameter(lam, r, mu)
    sign = np.sign(lam)
    intended = c + np.diag(p * (1 - (1 + 2j * g * sign) * gam))
    built = c2 + np.diag(p * (1 - (1 + 2j * g) * gam))
    np.testing.assert_allclose(built, kappa[:, None] * intended, rtol=1e-13, atol=1e-13)
    np.testing.assert_array_equal(kappa[:2], 1.0)


def test_zero_frame_frequency_is_skipped_with_a_reason():
    """The rotors of configuration II stand still relative to the wave at
    m = omega_j / (U_j - U_rotor), i.e. stator beta = 25.44 deg at lam = 1."""
    system = configuration_II()
    m0 = (LAM * system[STATOR].mach) / (system[STATOR].blade_mach - system[0].blade_mach)
    beta0 = float(np.degrees(m0 * system[STATOR].spacing))
    assert beta0 == pytest.approx(25.44, abs=0.01)
    res = st.stability_sweep(system, STATOR, LAM, [beta0, 30.0])
    dc = res["DC"]
    assert not dc.solved[0] and dc.solved[1]
    assert "zero frame frequency" in dc.reason[0] and "rotor 1" in dc.reason[0]
    assert dc.reason[1] == ""
    assert np.all(np.isnan(dc.root[0])) and np.all(dc.dominant_row[0] == -1)
    assert np.all(np.isfinite(res["NC"].root)) and np.all(np.isfinite(res["AC"].root))


def test_reference_frame_root_inverts_eq12():
    gam_l = np.array([0.97 + 0.02j, 1.04 - 0.01j])
    d, nu = np.array([0.7, -1.6]), np.array([1.0, 1.2])
    root = st.reference_frame_root(gam_l, d, nu)
    gam_j = 1.0 / (root / 1j) ** 2
    s = 1.0 / np.sqrt(gam_j)
    q = s / s.real
    ratio = q / (q + d)                                   # omega_j / omega_l, Eq. (10)
    np.testing.assert_allclose(nu**2 * gam_j * ratio**2, gam_l, rtol=1e-12)   # Eq. (12)


def test_bad_input_is_rejected():
    system = configuration_I()
    with pytest.raises(ValueError, match="j must"):
        st.nc_roots(system, 3, LAM, [0.0])
    with pytest.raises(ValueError, match="reduced_frequency"):
        st.ac_roots(system, 1, -1.0, [0.0])
    with pytest.raises(ValueError, match="hysteresis"):
        st.dc_roots(system, 1, LAM, [0.0], hysteresis="other")
    with pytest.raises(ValueError, match="one CoupledSystem per beta"):
        st.nc_roots(system, 1, LAM, [0.0, 15.0], couplings=st.coupled_sweep(system, 1, LAM, [0.0]))


# ------------------------------------------------- one least_stable for every result
def test_every_least_stable_returns_the_root_and_its_ibpa(config_I_sweep):
    """NC, AC and DC results (and the widget's data) answer least_stable() alike:
    ``(root, beta_deg)`` of the largest real part over the sweep."""
    from rowcouple.pictures.widgets import root_locus_data

    system, betas, cs, dc = config_I_sweep
    for res in (st.nc_roots(system, ROTOR, LAM, betas, couplings=cs),
                st.ac_roots(system, ROTOR, LAM, betas, couplings=cs), dc):
        root, beta = res.least_stable()
        assert isinstance(root, complex) and isinstance(beta, float) and beta in betas
    per, _ = dc.least_stable_per_ibpa(ROTOR)
    root, beta = dc.least_stable(ROTOR)
    k = int(np.nanargmax(per.real))
    assert root == per[k] and beta == betas[k]
    assert dc.least_stable()[0].real >= root.real
    # no root dominated by a row that does not exist in any mode shape
    none = roots.DCRoots(**{**{f: getattr(dc, f) for f in dc.__dataclass_fields__},
                            "solved": np.zeros_like(dc.solved)})
    root, beta = none.least_stable()
    assert np.isnan(root.real) and np.isnan(beta)
    data = root_locus_data("I", coupling="DC", beta_step=30.0)
    root, beta = data.least_stable()
    assert isinstance(root, complex) and beta in data.beta_deg


def test_tables_are_the_figure_columns(config_I_sweep):
    """SingleRowRoots.table and DCRoots.table give the columns of Figs. 3/7 and 4/8."""
    system, betas, cs, dc = config_I_sweep
    ac = st.ac_roots(system, ROTOR, LAM, betas, couplings=cs)
    t = ac.table()
    assert tuple(t) == roots.ROOT_COLUMNS and set(t["solution"]) == {"AC"}
    np.testing.assert_array_equal(t["re"] + 1j * t["im"], ac.root)
    part = ac.table(ac.cut_on)
    assert len(part["re"]) == int(ac.cut_on.sum())
    d = dc.table()
    assert tuple(d) == roots.DC_COLUMNS
    keep = dc.solved & dc.cut_on
    assert len(d["re"]) == int(keep.sum()) * dc.n_rows
    k = np.flatnonzero(keep)[0]
    np.testing.assert_array_equal(d["re"][:dc.n_rows], dc.root[k].real)
    np.testing.assert_array_equal(d["row"][:dc.n_rows], dc.dominant_row[k])
    assert len(dc.table(cut_on_only=False)["re"]) == int(dc.solved.sum()) * dc.n_rows
    both = roots.concat_tables(st.nc_roots(system, ROTOR, LAM, betas, couplings=cs).table(), t)
    assert list(both["solution"]) == ["NC"] * len(betas) + ["AC"] * len(betas)


# ------------------------------------------------- inputs checked once, at the door
def test_the_row_index_is_checked_once_in_the_response_layer(config_I_sweep, monkeypatch):
    """dc_roots, nc_roots, ac_roots and stability_sweep check j once and hand it inward
    (before the split of the response layer one dc_roots call checked it four times:
    twice in stability, once in the DC solver, once more in the coupling's door)."""
    system, betas, cs, _ = config_I_sweep
    calls = []
    real = st.row_index

    def counting(*args, **kwargs):
        calls.append(args[1])
        return real(*args, **kwargs)

    monkeypatch.setattr(st, "row_index", counting)
    for run in (lambda: st.dc_roots(system, ROTOR, LAM, betas, couplings=cs),
                lambda: st.nc_roots(system, ROTOR, LAM, betas, couplings=cs),
                lambda: st.ac_roots(system, ROTOR, LAM, betas, couplings=cs),
                lambda: st.stability_sweep(system, ROTOR, LAM, betas[:2]),
                lambda: st.dc_roots_many([system, system], ROTOR, LAM, betas[:2])):
        calls.clear()
        run()
        assert calls == [ROTOR]


def test_the_checked_dc_path_equals_the_public_solver(config_I_sweep):
    """The sweep's DC roots, solved through the private checked path, are bit for bit those
    of the public dynamic_coupling_roots_batch on the same inputs (no result changed)."""
    system, betas, cs, dc = config_I_sweep
    r, mu, g, nu = st.row_structure(system)
    omega = np.asarray(cs.frame_frequency, float)
    shift = omega / omega[:, ROTOR:ROTOR + 1] - 1.0
    shift[:, ROTOR] = 0.0
    lam = np.array(cs.row_reduced_frequency, float)
    coeffs = st.signed_hysteresis(np.array(cs.C, complex), lam, r, mu, g)[0]
    ok = dc.solved
    public = eig.dynamic_coupling_roots_batch(coeffs[ok], lam[ok], r, mu, g, reference_row=ROTOR,
                                              frequency_shift=shift[ok], natural_frequency=nu, max_iter=300)
    np.testing.assert_array_equal(public.gamma, dc.gamma[ok])
    np.testing.assert_array_equal(public.eigenvector, dc.eigenvector[ok])
    np.testing.assert_array_equal(public.root, dc.root[ok])


def test_the_checked_single_row_path_equals_the_public_formula(config_I_sweep):
    system, betas, cs, _ = config_I_sweep
    row = system[ROTOR]
    for solution, coef in (("NC", cs.C_isolated[:, ROTOR]), ("AC", cs.C[:, ROTOR, ROTOR])):
        got = (st.nc_roots if solution == "NC" else st.ac_roots)(system, ROTOR, LAM, betas, couplings=cs)
        want = eig.isolated_roots(coef, LAM, row.radius_of_gyration, row.mass_ratio, row.damping)
        np.testing.assert_array_equal(got.root, want.root)
        np.testing.assert_array_equal(got.gamma, want.gamma)
