"""Reference points of the coupling bookkeeping (rowcouple.coupling.reference_points) and their use by the drivers."""

import dataclasses

import numpy as np
import pytest

from rowcouple.response import forced
from rowcouple.response import stability
from rowcouple.flow.configurations import I_ROTOR, configuration_I, configuration_II
from rowcouple.isolated import interface as isolated
from rowcouple.coupling.system import couple, isolated_row_coefficients
from rowcouple.coupling.reference_points import (REFERENCE_POINTS, SLOTS, ReferencePoints, all_assignments,
                                                 resolve_reference_points)

_FIELDS = ("C", "CG", "C_isolated", "CG_isolated", "incoming", "leaving_upstream", "leaving_downstream")


def _same(a, b):
    return all(np.array_equal(getattr(a, f), getattr(b, f)) for f in _FIELDS)


# ---------------------------------------------------------- the ReferencePoints object
def test_fields_are_the_six_slots_in_order():
    assert tuple(f.name for f in dataclasses.fields(ReferencePoints))[:6] == SLOTS


def test_registered_choices():
    assert REFERENCE_POINTS["faithful"].is_faithful
    assert REFERENCE_POINTS["faithful"].assignment == ("LE",) * 6
    assert REFERENCE_POINTS["paper"].trailing_edge_slots == ("in_down", "out_down")
    assert REFERENCE_POINTS["paper"].label == "TE: in A+, out A+"


def test_resolve_reference_points():
    assert resolve_reference_points(None) is REFERENCE_POINTS["faithful"]
    assert resolve_reference_points("paper") is REFERENCE_POINTS["paper"]
    v = ReferencePoints(out_up="TE")
    assert resolve_reference_points(v) is v
    for bad in ("Paper", "", 3, ("LE",) * 6):
        with pytest.raises(ValueError, match=r"reference_points must be .*'faithful', 'paper'"):
            resolve_reference_points(bad)


def test_reference_points_reject_other_points():
    with pytest.raises(ValueError, match=r"ReferencePoints.in_gust must be one of \('LE', 'TE'\)"):
        ReferencePoints(in_gust="mid")
    with pytest.raises(ValueError, match="slots must be among"):
        ReferencePoints.from_trailing_edge(["in_A+"])


def test_all_assignments():
    a = all_assignments()
    assert len(a) == 64 == len(set(a))
    assert a[0].is_faithful
    assert REFERENCE_POINTS["paper"] in a
    assert ReferencePoints(in_down="TE", out_down="TE", name="x") == REFERENCE_POINTS["paper"]   # the name is a label


# --------------------------------------------------------- the default is today's result
@pytest.mark.parametrize("system, betas", [(configuration_I(), (0.0, 45.0, 90.0, 120.0, -150.0)),
                                           (configuration_II(), (0.0, 10.0, 15.0, -60.0))])
def test_faithful_is_the_default_exactly(system, betas):
    for b in betas:
        ref = couple(system, 1, 1.0, ibpa_deg=b)
        assert _same(couple(system, 1, 1.0, ibpa_deg=b, reference_points="faithful"), ref)
        assert _same(couple(system, 1, 1.0, ibpa_deg=b, reference_points=ReferencePoints()), ref)
        assert _same(couple(system, 1, 1.0, ibpa_deg=b, reference_points=None), ref)


def test_faithful_default_in_forced_excitation():
    ref = forced.wake_excitation(configuration_II()).coupled
    assert _same(forced.wake_excitation(configuration_II(), reference_points="faithful").coupled, ref)


# ------------------------------------------------------------- the phase factor by hand
def test_trailing_edge_phase_factor_by_hand():
    """Moving A+ to the trailing edge multiplies each row's A+ conversions by exp(+-i(k dx + m dy))."""
    system = configuration_I()
    f = couple(system, 1, 1.0, ibpa_deg=90.0)
    p = couple(system, 1, 1.0, ibpa_deg=90.0, reference_points="paper")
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
    # the isolated coefficients are the same for both choices
    np.testing.assert_array_equal(p.C_isolated, f.C_isolated)


def test_isolated_coefficients_are_shared_between_choices():
    system = configuration_I(0.37)
    couple(system, 1, 1.0, ibpa_deg=75.0)
    before = isolated.cache_info()  # the isolated-row interface's cache (couple() goes through it)
    for v in all_assignments()[:8] + (REFERENCE_POINTS["paper"],):
        couple(system, 1, 1.0, ibpa_deg=75.0, reference_points=v)
    after = isolated.cache_info()
    assert after.misses == before.misses
    assert after.hits > before.hits


def test_sub_resonant_beta_is_unaffected():
    """Below resonance only the vorticity wave couples; the A+ slots then do nothing."""
    system = configuration_I()
    assert _same(couple(system, 1, 1.0, ibpa_deg=-60.0, reference_points="paper"),
                 couple(system, 1, 1.0, ibpa_deg=-60.0))


# ----------------------------------------------------------- reference_points= through the drivers
def test_reference_points_pass_through_stability_drivers():
    system, betas = configuration_I(), np.array([0.0, 90.0, 105.0])
    direct = [couple(system, 1, 1.0, ibpa_deg=b, reference_points="paper") for b in betas]
    sw = stability.coupled_sweep(system, 1, 1.0, betas, reference_points="paper")
    # the batched sweep equals couple() up to the rounding of vectorised products
    for a, b in zip(sw, direct):
        for f in _FIELDS:
            np.testing.assert_allclose(getattr(a, f), getattr(b, f), rtol=1e-13, atol=1e-15)
    ac = stability.ac_roots(system, 1, 1.0, betas, reference_points="paper")
    ac_f = stability.ac_roots(system, 1, 1.0, betas)
    np.testing.assert_allclose(ac.coefficient, [cs.C[1, 1] for cs in direct], rtol=1e-14)
    assert np.all(np.abs(ac.coefficient[1:] - ac_f.coefficient[1:]) > 1e-4)
    nc = stability.nc_roots(system, 1, 1.0, betas, reference_points="paper")
    np.testing.assert_array_equal(nc.root, stability.nc_roots(system, 1, 1.0, betas).root)
    dc = stability.dc_roots(system, 1, 1.0, betas, reference_points="paper")
    dc_ref = stability.dc_roots(system, 1, 1.0, betas, couplings=direct)
    np.testing.assert_allclose(dc.root, dc_ref.root, rtol=1e-12)
    np.testing.assert_array_equal(dc.root, stability.dc_roots(system, 1, 1.0, betas, couplings=sw).root)
    full = stability.stability_sweep(system, 1, 1.0, betas, reference_points="paper")
    np.testing.assert_array_equal(full["AC"].root, ac.root)
    np.testing.assert_array_equal(full["DC"].root, dc.root)


def test_reference_points_pass_through_forced_drivers():
    system = configuration_II()
    exc = forced.wake_excitation(system, reference_points="paper")
    direct = couple(system, 1, exc.reduced_frequency, m=exc.coupling_wavenumber, reference_points="paper")
    assert _same(exc.coupled, direct)
    assert not np.allclose(exc.coupled.C, forced.wake_excitation(system).coupled.C)
    fr = forced.forced_response(system, [0.99, 1.0, 1.01], reference_points="paper")
    fr_ref = forced.forced_response(system, [0.99, 1.0, 1.01], excitation=exc)
    np.testing.assert_array_equal(fr.ratio_ac, fr_ref.ratio_ac)
    pk = forced.peak_ratio(system, reference_points="paper")
    assert pk["AC"] == forced.peak_ratio(system, excitation=exc)["AC"]
    # the gap study couples its gaps in one batched solve (last-place rounding of C), and the
    # DC peak amplifies a change of C: 1e-15 relative moves it by up to 9e-12 (measured over
    # random perturbations at Fig. 10's gaps), so the two agree to that, not bit for bit
    vs = forced.peak_ratio_vs_gap([0.5], 1.5, reference_points="paper")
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
            # batched couplings against one couple(): see test_reference_points_pass_through_forced_drivers
            assert res["AC"][k] == pytest.approx(pk["AC_peak"][0] / base_peak, rel=1e-13)
            assert res["DC"][k] == pytest.approx(pk["DC_peak"][0] / base_peak, rel=1e-10)
    # at the baseline solidity the two readings agree
    np.testing.assert_allclose(forced.peak_ratio_vs_gap(gaps, 1.5, normalisation="baseline")["AC"],
                               forced.peak_ratio_vs_gap(gaps, 1.5)["AC"], rtol=1e-13)
    with pytest.raises(ValueError, match=r"normalisation must be one of \('own', 'baseline'\)"):
        forced.peak_ratio_vs_gap(gaps, 1.5, normalisation="isolated")


# ------------------------------------------------------------------------------ widgets
def test_widgets_accept_the_reference_points():
    from rowcouple.pictures import widgets

    f = widgets.root_locus_data("I", coupling="AC")
    p = widgets.root_locus_data("I", coupling="AC", reference_points="paper")
    np.testing.assert_array_equal(p.nc["re"], f.nc["re"])
    assert p.least_stable()[0].real > 0 > f.least_stable()[0].real
    with pytest.raises(ValueError, match="reference_points must be"):
        widgets.plot_root_locus("I", reference_points="LINSUB")
    fd = widgets.forced_response_data(coupling="AC", frequency_ratio=[1.0], reference_points="paper")
    assert fd.peak["AC"] == forced.peak_ratio(configuration_II(), reference_points="paper")["AC"]


# --------------------------------------------------------------- the reconstruction (coarse)
from rowcouple.paper import reconstruction as rc  # noqa: E402


def test_faithful_claims_on_the_coarse_grid():
    out = rc.evaluate_claims("faithful", rc.COARSE)
    assert out["fig3_unstable_15"] == "none" and out["fig3_max_re"] < -0.03
    assert out["fig6_unstable"] == "none"
    assert not (out["pass_fig3_near"] or out["pass_fig6_unstable"] or out["pass_fig6_destabilising"])
    assert out["pass_fig7"]
    assert out["fig8_unstable"] == "15"


def test_paper_reference_points_reconstruct_figs_3_and_6_on_the_coarse_grid():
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
        cs = couple(system, 1, 1.0, ibpa_deg=b, reference_points="paper")
        assert cs.C[1, 1] == cs.C_isolated[1]
        assert r == stability.ac_roots(system, 1, 1.0, [b], reference_points="paper").root[0]


# ------------------------------------------------------------------ exercise checkers
def test_exercise_checkers_say_what_is_wrong_without_the_answer():
    from rowcouple.teaching.exercises import check_scan_row, check_trailing_edge_phases

    v = ReferencePoints(out_up="TE")
    assert check_scan_row(None, None, None).startswith("Not answered yet")
    assert "exactly the slots" in check_scan_row(ReferencePoints(in_up="TE"), [], 0.1, slots=["out_up"])
    wrong = check_scan_row(v, [120.0], 0.1, slots=["out_up"])
    assert wrong.startswith("Not yet") and "135" not in wrong and "0.4" not in wrong
    assert check_scan_row(v, [120.0, 135.0], 0.4, slots=["out_up"]).startswith("Correct")
    assert check_trailing_edge_phases(None, None).startswith("Not answered yet")
    bad = check_trailing_edge_phases(1.9, -7.7)
    assert bad.startswith("Not yet") and "109" not in bad
    assert check_trailing_edge_phases(109.12, -7.73).startswith("Correct")


# ------------------------------------------------------------- the names before 0.2
def test_the_old_names_still_work_with_a_warning_naming_the_new_one():
    import rowcouple.coupling.reference_points as rp

    for old, new in (("Variant", "ReferencePoints"), ("VARIANTS", "REFERENCE_POINTS"),
                     ("resolve_variant", "resolve_reference_points")):
        with pytest.warns(DeprecationWarning, match=f"reference_points.{old} is now {new}"):
            assert getattr(rp, old) is getattr(rp, new)
    with pytest.raises(AttributeError):
        rp.NoSuchName  # noqa: B018


@pytest.mark.parametrize("call", [
    lambda **kw: couple(configuration_I(), 1, 1.0, ibpa_deg=90.0, **kw),
    lambda **kw: stability.coupled_sweep(configuration_I(), 1, 1.0, [75.0, 90.0], **kw)[1],
    lambda **kw: forced.wake_excitation(configuration_II(), **kw).coupled,
], ids=["couple", "coupled_sweep", "wake_excitation"])
def test_the_old_keyword_variant_is_accepted_with_a_warning(call):
    new = call(reference_points="paper")
    with pytest.warns(DeprecationWarning, match=r"\(variant=\.\.\.\) is deprecated.*reference_points="):
        old = call(variant="paper")
    assert _same(old, new)
    assert not _same(new, call())
    with pytest.warns(DeprecationWarning), pytest.raises(ValueError, match="not both"):
        call(variant="paper", reference_points="paper")


def test_the_old_keyword_reaches_the_widgets_and_the_reconstruction():
    from rowcouple.pictures import widgets

    with pytest.warns(DeprecationWarning, match="forced_response_data"):
        old = widgets.forced_response_data(coupling="AC", frequency_ratio=[1.0], variant="paper")
    assert old.peak == widgets.forced_response_data(coupling="AC", frequency_ratio=[1.0],
                                                    reference_points="paper").peak
    with pytest.warns(DeprecationWarning, match="fig3_roots"):
        old = rc.fig3_roots(variant="paper", betas=[90.0])
    np.testing.assert_array_equal(old["re"], rc.fig3_roots("paper", betas=[90.0])["re"])
