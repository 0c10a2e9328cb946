"""Variants of the coupling bookkeeping (rowcouple.coupling.reference_points) and their use by the drivers."""

import dataclasses

import numpy as np
import pytest

from rowcouple.response import forced
from rowcouple.response import stability
from rowcouple.flow.configurations import I_ROTOR, configuration_I, configuration_II
from rowcouple.isolated import interface as isolated
from rowcouple.coupling.system import couple, isolated_row_coefficients
from rowcouple.coupling.reference_points import SLOTS, VARIANTS, Variant, all_assignments, resolve_variant

_FIELDS = ("C", "CG", "C_isolated", "CG_isolated", "incoming", "leaving_upstream", "leaving_downstream")


def _same(a, b):
    return all(np.array_equal(getattr(a, f), getattr(b, f)) for f in _FIELDS)


# ------------------------------------------------------------------ the Variant object
def test_fields_are_the_six_slots_in_order():
    assert tuple(f.name for f in dataclasses.fields(Variant))[:6] == SLOTS


def test_registered_variants():
    assert VARIANTS["faithful"].is_faithful
    assert VARIANTS["faithful"].assignment == ("LE",) * 6
    assert VARIANTS["paper"].trailing_edge_slots == ("in_down", "out_down")
    assert VARIANTS["paper"].label == "TE: in A+, out A+"


def test_resolve_variant():
    assert resolve_variant(None) is VARIANTS["faithful"]
    assert resolve_variant("paper") is VARIANTS["paper"]
    v = Variant(out_up="TE")
    assert resolve_variant(v) is v
    for bad in ("Paper", "", 3, ("LE",) * 6):
        with pytest.raises(ValueError, match=r"variant must be .*'faithful', 'paper'"):
            resolve_variant(bad)


def test_variant_rejects_other_points():
    with pytest.raises(ValueError, match=r"Variant.in_gust must be one of \('LE', 'TE'\)"):
        Variant(in_gust="mid")
    with pytest.raises(ValueError, match="slots must be among"):
        Variant.from_trailing_edge(["in_A+"])


def test_all_assignments():
    a = all_assignments()
    assert len(a) == 64 == len(set(a))
    assert a[0].is_faithful
    assert VARIANTS["paper"] in a
    assert Variant(in_down="TE", out_down="TE", name="x") == VARIANTS["paper"]   # the name is a label


# --------------------------------------------------------- the default is today's result
@pytest.mark.parametrize("system, betas", [(configuration_I(), (0.0, 45.0, 90.0, 120.0, -150.0)),
                                           (configuration_II(), (0.0, 10.0, 15.0, -60.0))])
def test_faithful_is_the_default_exactly(system, betas):
    for b in betas:
        ref = couple(system, 1, 1.0, ibpa_deg=b)
        assert _same(couple(system, 1, 1.0, ibpa_deg=b, variant="faithful"), ref)
        assert _same(couple(system, 1, 1.0, ibpa_deg=b, variant=Variant()), ref)
        assert _same(couple(system, 1, 1.0, ibpa_deg=b, variant=None), ref)


def test_faithful_default_in_forced_excitation():
    ref = forced.wake_excitation(configuration_II()).coupled
    assert _same(forced.wake_excitation(configuration_II(), variant="faithful").coupled, ref)


# ------------------------------------------------------------- the phase factor by hand
def test_trailing_edge_phase_factor_by_hand():
    """Moving A+ to the trailing edge multiplies each row's A+ conversions by exp(+-i(k dx + m dy))."""
    system = configuration_I()
    f = couple(system, 1, 1.0, ibpa_deg=90.0)
    p = couple(system, 1, 1.0, ibpa_deg=90.0, variant="paper")
    kin = f.kinematics
    k = complex(np.ravel(kin.k_down)[0])
    m = float(np.ravel(kin.m)[0])
    for l, row in enumerate(system):
        # local amplitude of exp(i(kx + my)) at the trailing edge over that at the leading edge
        x_le, y_le = row.le_x, 0.0
        x_te, y_te = x_le + row.chord * np.cos(row.stagger), y_le + row.chord * np.sin(row.stagger)
        d = np.exp(1j * (k * x_te + m * y_te)) / np.exp(1j * (k * x_le + m * y_le))
        rf, rp = f.rows[l], p.rows[l]
        np.testing.assert_allclose(rp.moment_in, rf.moment_in * [d, 1, 1], rtol=1e-13)
        np.testing.assert_allclose(rp.motion, rf.motion * [1 / d, 1, 1], rtol=1e-13)
        np.testing.assert_allclose(rp.gust, rf.gust * [1 / d, 1, 1], rtol=1e-13)
        # scatter[o, i] gains 1/d on the outgoing A+ row and d on the incident A+ column
        expect = (rf.scatter - np.diag([1, 1, 1])) * np.outer([1 / d, 1, 1], [d, 1, 1]) + np.diag([1, 1, 1])
        np.testing.assert_allclose(rp.scatter, expect, rtol=1e-12, atol=1e-15)
        np.testing.assert_equal(rp.moment_motion, rf.moment_motion)
    # the isolated coefficients are the same for both variants
    np.testing.assert_array_equal(p.C_isolated, f.C_isolated)


def test_isolated_coefficients_are_shared_between_variants():
    system = configuration_I(0.37)
    couple(system, 1, 1.0, ibpa_deg=75.0)
    before = isolated.cache_info()  # the isolated-row interface's cache (couple() goes through it)
    for v in all_assignments()[:8] + (VARIANTS["paper"],):
        couple(system, 1, 1.0, ibpa_deg=75.0, variant=v)
    after = isolated.cache_info()
    assert after.misses == before.misses
    assert after.hits > before.hits


def test_sub_resonant_beta_is_unaffected():
    """Below resonance only the vorticity wave couples; the A+ slots then do nothing."""
    system = configuration_I()
    assert _same(couple(system, 1, 1.0, ibpa_deg=-60.0, variant="paper"),
                 couple(system, 1, 1.0, ibpa_deg=-60.0))


# ----------------------------------------------------------- variant= through the drivers
def test_variant_passes_through_stability_drivers():
    system, betas = configuration_I(), np.array([0.0, 90.0, 105.0])
    direct = [couple(system, 1, 1.0, ibpa_deg=b, variant="paper") for b in betas]
    sw = stability.coupled_sweep(system, 1, 1.0, betas, variant="paper")
    # the batched sweep equals couple() up to the rounding of vectorised products
    for a, b in zip(sw, direct):
        for f in _FIELDS:
            np.testing.assert_allclose(getattr(a, f), getattr(b, f), rtol=1e-13, atol=1e-15)
    ac = stability.ac_roots(system, 1, 1.0, betas, variant="paper")
    ac_f = stability.ac_roots(system, 1, 1.0, betas)
    np.testing.assert_allclose(ac.coefficient, [cs.C[1, 1] for cs in direct], rtol=1e-14)
    assert np.all(np.abs(ac.coefficient[1:] - ac_f.coefficient[1:]) > 1e-4)
    nc = stability.nc_roots(system, 1, 1.0, betas, variant="paper")
    np.testing.assert_array_equal(nc.root, stability.nc_roots(system, 1, 1.0, betas).root)
    dc = stability.dc_roots(system, 1, 1.0, betas, variant="paper")
    dc_ref = stability.dc_roots(system, 1, 1.0, betas, couplings=direct)
    np.testing.assert_allclose(dc.root, dc_ref.root, rtol=1e-12)
    np.testing.assert_array_equal(dc.root, stability.dc_roots(system, 1, 1.0, betas, couplings=sw).root)
    full = stability.stability_sweep(system, 1, 1.0, betas, variant="paper")
    np.testing.assert_array_equal(full["AC"].root, ac.root)
    np.testing.assert_array_equal(full["DC"].root, dc.root)


def test_variant_passes_through_forced_drivers():
    system = configuration_II()
    exc = forced.wake_excitation(system, variant="paper")
    direct = couple(system, 1, exc.reduced_frequency, m=exc.coupling_wavenumber, variant="paper")
    assert _same(exc.coupled, direct)
    assert not np.allclose(exc.coupled.C, forced.wake_excitation(system).coupled.C)
    fr = forced.forced_response(system, [0.99, 1.0, 1.01], variant="paper")
    fr_ref = forced.forced_response(system, [0.99, 1.0, 1.01], excitation=exc)
    np.testing.assert_array_equal(fr.ratio_ac, fr_ref.ratio_ac)
    pk = forced.peak_ratio(system, variant="paper")
    assert pk["AC"] == forced.peak_ratio(system, excitation=exc)["AC"]
    # the gap study couples its gaps in one batched solve (last-place rounding of C), and the
    # DC peak amplifies a change of C: 1e-15 relative moves it by up to 9e-12 (measured over
    # random perturbations at Fig. 10's gaps), so the two agree to that, not bit for bit
    vs = forced.peak_ratio_vs_gap([0.5], 1.5, variant="paper")
    assert vs["AC"][0] == pytest.approx(pk["AC"], rel=1e-13)
    assert vs["DC"][0] == pytest.approx(pk["DC"], rel=1e-10)


# ----------------------------------------------------------------- Fig. 10 normalisation
def test_fig10_own_normalisation_is_the_default():
    gaps = [0.2, 0.6]
    ref = forced.peak_ratio_vs_gap(gaps, 1.45)
    own = forced.peak_ratio_vs_gap(gaps, 1.45, normalisation="own")
    for key in ("gap", "AC", "DC"):
        np.testing.assert_array_equal(own[key], ref[key])


def test_fig10_baseline_normalisation():
    gaps = [0.2, 0.6]
    base_peak = forced.peak_ratio(configuration_II(0.5, 1.5))["NC_peak"][0]
    for sol in (1.45, 1.5):
        res = forced.peak_ratio_vs_gap(gaps, sol, normalisation="baseline")
        for k, gap in enumerate(gaps):
            pk = forced.peak_ratio(configuration_II(gap, sol))
            # batched couplings against one couple(): see test_variant_passes_through_forced_drivers
            assert res["AC"][k] == pytest.approx(pk["AC_peak"][0] / base_peak, rel=1e-13)
            assert res["DC"][k] == pytest.approx(pk["DC_peak"][0] / base_peak, rel=1e-10)
    # at the baseline solidity the two readings agree
    np.testing.assert_allclose(forced.peak_ratio_vs_gap(gaps, 1.5, normalisation="baseline")["AC"],
                               forced.peak_ratio_vs_gap(gaps, 1.5)["AC"], rtol=1e-13)
    with pytest.raises(ValueError, match=r"normalisation must be one of \('own', 'baseline'\)"):
        forced.peak_ratio_vs_gap(gaps, 1.5, normalisation="isolated")


# ------------------------------------------------------------------------------ widgets
def test_widgets_accept_the_variant():
    from rowcouple.pictures import widgets

    f = widgets.root_locus_data("I", coupling="AC")
    p = widgets.root_locus_data("I", coupling="AC", variant="paper")
    np.testing.assert_array_equal(p.nc["re"], f.nc["re"])
    assert p.least_stable()[0].real > 0 > f.least_stable()[0].real
    with pytest.raises(ValueError, match="variant must be"):
        widgets.plot_root_locus("I", variant="LINSUB")
    fd = widgets.forced_response_data(coupling="AC", frequency_ratio=[1.0], variant="paper")
    assert fd.peak["AC"] == forced.peak_ratio(configuration_II(), variant="paper")["AC"]


# --------------------------------------------------------------- the reconstruction (coarse)
from rowcouple.paper import reconstruction as rc  # noqa: E402


def test_faithful_claims_on_the_coarse_grid():
    out = rc.evaluate_claims("faithful", rc.COARSE)
    assert out["fig3_unstable_15"] == "none" and out["fig3_max_re"] < -0.03
    assert out["fig6_unstable"] == "none"
    assert not (out["pass_fig3_near"] or out["pass_fig6_unstable"] or out["pass_fig6_destabilising"])
    assert out["pass_fig7"]
    assert out["fig8_unstable"] == "15"


def test_paper_variant_reconstructs_figs_3_and_6_on_the_coarse_grid():
    out = rc.evaluate_claims("paper", rc.COARSE)
    assert out["fig3_unstable_15"] == "90, 105, 120"
    assert -0.002 < out["fig3_re_75"] < 0.0 and out["pass_fig3_near"] and not out["pass_fig3"]
    assert out["fig6_unstable"] == "0..0.3" and out["fig6_stabilising"] == "0.8..1"
    assert out["pass_fig6_unstable"] and out["pass_fig6_stabilising"] and out["pass_fig6_destabilising"]
    assert out["pass_fig3_and_fig6"] and out["pass_fig7"]
    assert out["fig8_unstable"] == "15"


def test_scan_table_shape_and_the_single_winner():
    table = rc.scan_reference_points(grid=rc.COARSE, dc=False)
    assert len(table["variant"]) == 64 + len(rc.DELTA_TRANSFORMS)
    assert table["variant"][0] == "all LE"
    winners = [v for v, ok in zip(table["variant"], table["pass_fig3_and_fig6"]) if ok]
    assert winners == ["TE: in A+, out A+"]
    # the transformations of the faithful correction do not give Fig. 6
    assert not any(table["pass_fig6_unstable"][64:])
    text = rc.format_scan(table, only=table["pass_fig3_and_fig6"])
    assert "TE: in A+, out A+" in text and len(text.splitlines()) == 2


def test_delta_transform_is_checked():
    with pytest.raises(ValueError, match="delta_transform must be None or one of"):
        rc.fig3_roots("faithful", delta_transform="mirror")


def test_sub_resonant_shortcut_matches_couple():
    """Below resonance the scan takes the isolated coefficient; couple() gives exactly that for C_jj."""
    system = configuration_I(0.4)
    betas = np.array([-90.0, -30.0, 160.0])
    nc, ac, cut = rc._nc_ac(system, I_ROTOR, betas, "paper")
    assert not cut.any()
    for b, r in zip(betas, ac):
        cs = couple(system, 1, 1.0, ibpa_deg=b, variant="paper")
        assert cs.C[1, 1] == cs.C_isolated[1]
        assert r == stability.ac_roots(system, 1, 1.0, [b], variant="paper").root[0]


# ------------------------------------------------------------------ exercise checkers
def test_exercise_checkers_say_what_is_wrong_without_the_answer():
    from rowcouple.teaching.exercises import check_scan_row, check_trailing_edge_phases

    v = Variant(out_up="TE")
    assert check_scan_row(None, None, None).startswith("Not answered yet")
    assert "exactly the slots" in check_scan_row(Variant(in_up="TE"), [], 0.1, slots=["out_up"])
    wrong = check_scan_row(v, [120.0], 0.1, slots=["out_up"])
    assert wrong.startswith("Not yet") and "135" not in wrong and "0.4" not in wrong
    assert check_scan_row(v, [120.0, 135.0], 0.4, slots=["out_up"]).startswith("Correct")
    assert check_trailing_edge_phases(None, None).startswith("Not answered yet")
    bad = check_trailing_edge_phases(1.9, -7.7)
    assert bad.startswith("Not yet") and "109" not in bad
    assert check_trailing_edge_phases(109.12, -7.73).startswith("Correct")
