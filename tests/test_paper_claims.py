"""The claims of Buffum (1995), Results section, against this reproduction.

The paper's values and tolerances are data: ``rowcouple/paper/paper_claims.csv``
(:func:`rowcouple.paper.data.claim_table`), read here and by :func:`rowcouple.paper.data.claims`.
Each claim's verdict is held per variant (the faithful model and the labelled
reconstruction of the published figures) against the verdict recorded in that
table. Where the faithful model disagrees, a test also pins what the model gives
(so a change in the model shows up) and its docstring states the paper's value,
ours and what we found when looking for the cause.
"""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

from rowcouple.paper import figures
from rowcouple.paper import data as paper
from rowcouple.paper import verdicts
from rowcouple.flow.configurations import configuration_I, configuration_II

CLAIMS = verdicts.claim_table()
VARIANTS = tuple(paper.VARIANTS)


def faithful(name):
    return pytest.fixture(scope="module", name=name)(lambda figure_run: figure_run("faithful").data[name])


# Every figure of the faithful model, from the one run of the session (tests/conftest.py).
fig3, fig4, fig5, fig6, fig7, fig8, fig9, fig10 = (faithful(f"fig{n}") for n in range(3, 11))


def pick(table, **where):
    m = np.ones(len(next(iter(table.values()))), bool)
    for k, v in where.items():
        m &= (table[k] == v) if table[k].dtype == object else np.isclose(table[k], v)
    return m


def roots(table, **where):
    m = pick(table, **where)
    return table["re"][m] + 1j * table["im"][m]


# ---------------------------------------------------------------- data format
def test_every_figure_has_exactly_its_columns(fig3, fig4, fig5, fig7, fig8, fig9, fig10):
    for name, table in (("fig3", fig3), ("fig4", fig4), ("fig5", fig5), ("fig7", fig7), ("fig8", fig8),
                        ("fig9", fig9), ("fig10", fig10)):
        assert tuple(table) == paper.COLUMNS[name]
        assert len({len(v) for v in table.values()}) == 1
    assert len(fig3["re"]) == 2 * 25 and set(fig3["beta_deg"]) == set(np.arange(-180.0, 181.0, 15.0))


# ------------------------------------------------------------ Fig. 3 (config I)
def test_cut_on_windows():
    """Both windows quoted by the paper: -20.3 < beta < 146.4 (rotor), +-19.2 (stator)."""
    for claim, row in (("fig3_rotor_window", configuration_I()[1]), ("fig7_stator_window", configuration_II()[1])):
        c = CLAIMS[claim]
        assert paper._window_deg(row) == pytest.approx(c.paper_value, abs=max(c.tolerance))


def test_fig3_isolated_rotor_stable_at_every_beta(fig3):
    nc = roots(fig3, solution="NC")
    assert np.all(nc.real < 0)
    assert nc.real.max() == pytest.approx(-0.0159, abs=0.002)       # least stable at 90 deg


def test_fig3_ac_equals_nc_outside_the_window(fig3):
    """Decaying waves are neglected, so below resonance AC = NC exactly."""
    b = fig3["beta_deg"][pick(fig3, solution="NC")]
    out = (b <= -20.3) | (b >= 146.4)
    assert out.sum() == 14
    np.testing.assert_array_equal(roots(fig3, solution="AC")[out], roots(fig3, solution="NC")[out])


def test_fig3_ac_flutter_range_disagrees(fig3):
    """Paper: AC roots at 75 <= beta <= 120 deg have moved right of the neutral line
    (flutter). Ours: no AC flutter at any beta; at 45..135 deg the coupling moves the
    roots *left*, by 0.015..0.019, about as far as the paper's must have moved right
    (NC there is -0.016..-0.020). Pinned: AC Re at 75..120 in -0.040..-0.031.

    Looked for, not found: a bookkeeping error in the stability drivers (NC uses
    C_isolated[j], AC uses C[j, j], Eq. (23)/(24) closed forms; checked against the
    DC solver in test_stability); a wrong propagation phase in the coupling (the
    phase of C_jj - C_hat_j falls with the gap at about (k+ - k-), as a delay must,
    and C is invariant under an axial or tangential shift of the whole system).
    Indicative only: replacing C_jj - C_hat_j by its conjugate (or its negative)
    leaves 75, 90, 105 and 120 deg as exactly the four roots nearest the neutral line
    (Re -0.0005..-0.0013) -- the paper's pattern, not quite over the line. So the
    paper's coupling correction has the opposite sign of Im(dC) to ours; which of the
    two is right cannot be settled from the paper. Other variants tried in the same
    way, none of which gives the paper's combination (flutter at 75..120 deg for
    delta/c = 0.1, unstable below 0.31, stabilising above 0.8): dropping the
    vorticity path or turning its phase by 180 or +-90 deg (the stabilisation comes
    from the acoustic reflection at stator 2: stator 1 alone shifts Re by +0.007,
    stator 2 alone by -0.02..-0.03), and reversing the sign of every propagation
    phase (that flutters only for delta/c >= 0.8, at 105..120 deg).
    """
    nc = roots(fig3, solution="NC")
    ac = roots(fig3, solution="AC")
    b = fig3["beta_deg"][pick(fig3, solution="NC")]
    assert np.all(ac.real < 0)
    win = (b >= 75) & (b <= 120)
    assert np.all((ac.real[win] > -0.040) & (ac.real[win] < -0.031))
    shift = (ac.real - nc.real)[(b >= 45) & (b <= 135)]
    assert np.all((shift > -0.020) & (shift < -0.005))
    assert ac.real.max() == pytest.approx(-0.0327, abs=0.002)


# ---------------------------------------------------------------- Figs. 4, 5
def test_fig4_three_roots_per_super_resonant_beta(fig4):
    betas = np.unique(fig4["beta_deg"])
    np.testing.assert_array_equal(betas, np.arange(-15.0, 136.0, 15.0))
    for b in betas:
        assert pick(fig4, beta_deg=b).sum() == 3
        assert sorted(fig4["root"][pick(fig4, beta_deg=b)].tolist()) == [0, 1, 2]


def test_fig4_two_groups(fig4):
    """One root per beta dominated by the rotor, with Im ~ 1 (the horizontal group);
    two stator roots 'just to the stable side' (Re in -0.02..0) stretched vertically."""
    rot = fig4["row"] == 1
    assert rot.sum() == 11
    assert np.all(np.abs(fig4["im"][rot] - 1.0) < 0.03)
    st = ~rot
    assert np.all((fig4["re"][st] < 0) & (fig4["re"][st] > -0.02))
    assert fig4["im"][st].min() < 0.3 and fig4["im"][st].max() > 1.4


def test_fig5_rotor_dc_roots_equal_ac(fig5):
    """'Effectively identical': within 1e-3 (under a marker size in Fig. 5)."""
    for b in np.unique(fig5["beta_deg"]):
        ac = roots(fig5, solution="AC", beta_deg=b)
        dc = roots(fig5, solution="DC", beta_deg=b)
        assert len(ac) == len(dc) == 1
        assert abs(ac[0] - dc[0]) < 1e-3


def test_fig4_rows_decoupled(figure_run):
    m = figure_run("faithful").data["modes4"]
    assert m["stator_in_rotor"] < 0.2 and m["rotor_in_stator"] < 0.03


# --------------------------------------------------------------------- Fig. 6
def _curve(fig6, sol):
    m = pick(fig6, solution=sol)
    order = np.argsort(fig6["delta_over_c"][m])
    return fig6["delta_over_c"][m][order], fig6["re"][m][order]


def test_fig6_rotor_never_unstable_disagrees(fig6):
    """Paper: rotor unstable for delta/c < 0.31. Ours: the least stable AC and DC rotor
    roots (beta every 5 deg) are stable for every delta/c; the most stable gap is the
    baseline 0.1 (Re = -0.033), the least stable delta/c = 1 (-0.013). This follows
    from Fig. 3's disagreement (AC stabilising in the window)."""
    d, ac = _curve(fig6, "AC")
    _, dc = _curve(fig6, "DC")
    assert np.all(ac < 0) and np.all(dc < 0)
    assert ac.max() == pytest.approx(-0.0134, abs=0.002)
    assert ac[np.isclose(d, 0.1)][0] == pytest.approx(-0.0326, abs=0.002)
    np.testing.assert_allclose(dc, ac, atol=5e-4)


def test_fig6_stabilising_range_disagrees(fig6):
    """Paper: coupling generally destabilising, stabilising for delta/c > 0.8. Ours the
    other way round: AC more stable than NC for delta/c <= 0.9, less stable from about
    0.92 (between 0.90 and 0.95 on this grid) to 1."""
    d, nc = _curve(fig6, "NC")
    _, ac = _curve(fig6, "AC")
    assert np.ptp(nc) == 0.0                      # the isolated rotor does not see the gap
    assert np.all(ac[d <= 0.9] < nc[d <= 0.9])
    assert np.all(ac[d >= 0.95] > nc[d >= 0.95])


def test_fig6_dc_all_includes_the_stator_roots(fig6):
    """The least stable of *all* DC roots is a stator root near -0.006, insensitive to delta."""
    _, dca = _curve(fig6, "DC_all")
    assert np.all((dca > -0.008) & (dca < -0.005))


# -------------------------------------------------------------- Figs. 7, 8
def test_fig7_nc_and_ac_stable_ac_less_stable_somewhere(fig7):
    nc = roots(fig7, solution="NC")
    ac = roots(fig7, solution="AC")
    b = fig7["beta_deg"][pick(fig7, solution="NC")]
    assert np.all(nc.real < 0) and np.all(ac.real < 0)
    less = b[ac.real > nc.real + 1e-9]
    np.testing.assert_array_equal(less, [0.0, 5.0, 10.0, 15.0])


def test_fig8_unstable_at_15_deg(fig8):
    """Paper: DC unstable at beta = 15 deg (and 10 deg). Ours at 15: a stator root at
    Re = +0.0023 and a rotor-3 root at +0.027: a coupling effect (rotor 3 at its
    low frame reduced frequency, 0.2, is stable on its own, Re = -0.027); the two
    identical rotors' roots split through the stator."""
    m = pick(fig8, beta_deg=15.0)
    re, row = fig8["re"][m], fig8["row"][m]
    assert re[row == 1][0] == pytest.approx(0.0023, abs=0.0015)
    assert re[row == 2].max() == pytest.approx(0.0274, abs=0.005)


def test_fig8_beta_10_marginally_stable_disagrees(fig8):
    """Paper: unstable at beta = 10 deg. Ours: least stable root (the stator's) at
    Re = -0.0008, i.e. 0.08 % of critical on the stable side: the same root as the
    paper's within what a small difference in the isolated-row damping could move,
    but on the other side of the line. Pinned."""
    re = fig8["re"][pick(fig8, beta_deg=10.0)]
    assert re.max() == pytest.approx(-0.0008, abs=0.0005)
    unstable = sorted(set(fig8["beta_deg"][fig8["re"] > 0].tolist()))
    assert unstable == [15.0]


def test_fig8_several_roots_far_from_ac(fig7, fig8):
    far = 0
    for b in np.unique(fig8["beta_deg"]):
        ac = roots(fig7, solution="AC", beta_deg=b)[0]
        far += int(np.sum(np.abs(roots(fig8, beta_deg=b) - ac) > 0.05))
    assert far >= 7


# ------------------------------------------------------------------ Fig. 9
def test_fig9_response_ratio_disagrees(fig9):
    """Paper: AC response 45 % above the isolated stator's at resonance and 20 % above
    away from it. Ours: 1.4 % and 1.9 %.

    Analysis: away from resonance the ratio is |CG_22 / CG_hat_2|, a property of the
    coupled gust coefficient alone; ours is 1.018. The cut-on mode m' = 2 pi (1.5 -
    1.3) is nearly axial at the stator (m' = 1.26 against omega/a = 6.53), so the
    zero-stagger stator barely radiates into it or reflects it (|T| = 0.94, |R| = 0.06;
    its gust-generated acoustic waves are 0.01 of rho a^2) and the rotors' reflections
    bring back ~2 % of the moment. At resonance the structural damping 2 g P = 16.7
    outweighs the aerodynamic damping, Im C_hat = -2.55 (P = (pi/16) 16.32^2 r^2 mu = 1674),
    so the coupling cannot change the peak by 45 % unless it more than cancels the
    aerodynamic damping. The cascade coefficients are converged at the default collocation
    count (48 for the stator at 16.32; unchanged to 6 digits at 240). Not resolved; pinned."""
    x = np.unique(fig9["frequency_ratio"])
    ac = fig9["response_ratio"][pick(fig9, solution="AC")]
    assert ac[np.argmin(np.abs(x - 1.0))] == pytest.approx(1.014, abs=0.003)
    assert ac[0] == pytest.approx(1.019, abs=0.003) and ac[-1] == pytest.approx(1.018, abs=0.003)


def test_fig9_dc_equals_ac(fig9):
    """'The DC response was essentially identical to the AC response': within 1 %."""
    ac = fig9["response_ratio"][pick(fig9, solution="AC")]
    dc = fig9["response_ratio"][pick(fig9, solution="DC")]
    assert np.max(np.abs(dc - ac)) < 0.01


# ----------------------------------------------------------------- Fig. 10
def test_fig10_peak_ratio_ranges_disagree(fig10):
    """Paper: solidity 1.55 gives +60 % .. -15 % over the gap; 1.45 stays near +13 %.
    Ours: 1.55 gives +2.5 % .. -0.7 %, 1.45 -2.0 % .. +1.6 % (mean 0), 1.5 -2.1 % ..
    +2.2 %. Same cause as Fig. 9: the coupling through the nearly axial m' wave is weak.
    The gap does modulate the response (interference), with the three periods of
    the differences of the three axial wavenumbers (0.41, 0.23, 0.53 chord; a fit
    with these explains > 99.99 % of each curve). Pinned."""
    def pr(sol, name="AC"):
        return fig10["peak_response_ratio"][pick(fig10, rotor_solidity=sol, solution=name)]
    a155, a145, a150 = pr(1.55), pr(1.45), pr(1.5)
    assert a155.max() == pytest.approx(1.025, abs=0.005) and a155.min() == pytest.approx(0.993, abs=0.005)
    assert a145.mean() == pytest.approx(1.000, abs=0.005)
    assert a145.min() == pytest.approx(0.980, abs=0.005) and a145.max() == pytest.approx(1.016, abs=0.005)
    assert a150.min() == pytest.approx(0.979, abs=0.005) and a150.max() == pytest.approx(1.022, abs=0.005)
    for sol in (1.45, 1.5, 1.55):
        np.testing.assert_allclose(pr(sol, "DC"), pr(sol, "AC"), atol=0.002)


def test_fig10_baseline_matches_fig9(fig9, fig10):
    """The solidity-1.5, gap-0.5 peak ratio is Fig. 9's case."""
    base = fig10["peak_response_ratio"][pick(fig10, rotor_solidity=1.5, gap_over_c=0.5, solution="AC")][0]
    ac = fig9["response_ratio"][pick(fig9, solution="AC")]
    assert ac.min() <= base <= ac.max()


# ------------------------------------------------------------------- plotting
def test_every_figure_draws(fig3, fig4, fig5, fig6, fig7, fig8, fig9, fig10):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from rowcouple.pictures import plotting

    def axes():
        fig = Figure()
        FigureCanvasAgg(fig)
        return fig.add_subplot(1, 1, 1)

    for data in (fig3, fig5, fig7):
        ax = plotting.root_locus(data, axes())
        # every other beta is written (rowcouple.pictures.plotting): at least five labels
        assert ax.get_xlabel() == plotting.ROOT_XLABEL
        assert len([t for t in ax.texts if t.get_gid() == "beta-label"]) >= 5
    for data in (fig4, fig8):
        ax = plotting.dc_root_locus(data, axes(), row_names=("a", "b", "c"))
        assert any(" (2)" in t.get_text() for t in ax.texts) or data is fig8
    assert len(plotting.least_stable_vs_gap(fig6, axes()).lines) >= 4
    assert len(plotting.response_ratio(fig9, axes()).lines) == 3        # AC, DC, reference
    assert len(plotting.peak_ratio_vs_gap(fig10, axes()).lines) == 7    # 3 solidities x 2 + 1


# ------------------------------------------------------------- the claims table
def test_claims_table_is_complete_and_well_formed():
    """One measurement per claim, a known test, a recorded verdict per variant, and
    one reproduction card per figure of the gallery."""
    assert set(CLAIMS) == set(verdicts._MEASURES)
    tests = {"within", "below", "above", "between", "set", "overlap", "crossing", "none"}
    for c in CLAIMS.values():
        assert c.test in tests, c.id
        assert set(c.verdicts) == set(VARIANTS), c.id
        assert set(c.verdicts.values()) <= set(verdicts.VERDICTS), c.id
        assert c.otherwise in verdicts.VERDICTS, c.id
        if c.test == "within":
            assert len(c.paper_value) == len(c.tolerance) > 0, c.id
        if c.test not in ("none", "crossing", "within"):
            assert c.paper_value and not c.tolerance, c.id
    cards = [c.card for c in CLAIMS.values() if c.card]
    assert sorted(cards) == sorted(paper.PAPER_FIGURES), "one card per figure of the paper in the gallery"


def _claim(test, value, tol=(), otherwise="differs"):
    return verdicts.Claim("x", "0", "c", "p", "q", tuple(value), tuple(tol), test, otherwise, "", {})


@pytest.mark.parametrize("test, value, tol, measured, verdict", [
    ("within", (1.45,), (0.1,), 1.5, "agrees"),
    ("within", (1.45,), (0.1,), 1.6, "differs"),
    ("within", (1.45,), (0.1,), float("nan"), "differs"),
    ("within", (0.0, 0.3), (0.0, 0.03), (0.0, 0.3), "agrees"),
    ("within", (0.0, 0.3), (0.0, 0.03), (0.01, 0.3), "differs"),
    ("below", (0.0,), (), -1e-9, "agrees"),
    ("below", (0.0, 0.0), (), (-1.0, 0.0), "differs"),
    ("above", (0.5,), (), 0.51, "agrees"),
    ("between", (-0.05, 0.0), (), [-0.04, -0.001], "agrees"),
    ("between", (-0.05, 0.0), (), [-0.06, -0.001], "differs"),
    ("set", (3.0,), (), [3, 3, 3], "agrees"),
    ("set", (3.0,), (), [3, 2], "differs"),
    ("overlap", (10.0, 15.0), (), [15.0], "partly"),
    ("overlap", (10.0, 15.0), (), [], "differs"),
    ("overlap", (10.0, 15.0), (), [15.0, 10.0], "agrees"),
    ("none", (), (), None, "not compared"),
])
def test_judge(test, value, tol, measured, verdict):
    assert verdicts.judge(_claim(test, value, tol), measured) == verdict


def test_judge_crossing_and_otherwise():
    """Fig. 6's 'stabilising above 0.8': flags must hold above 0.82 and nowhere below 0.78;
    0.78..0.82 is free. A failed test gives the claim's ``otherwise`` verdict."""
    x = np.round(np.arange(101) * 0.01, 2)
    c = _claim("crossing", (0.8,), (0.02,))
    assert verdicts.judge(c, (x, x >= 0.79)) == "agrees"
    assert verdicts.judge(c, (x, x >= 0.82)) == "agrees"       # 0.82 itself is in the free band
    assert verdicts.judge(c, (x, x >= 0.84)) == "differs"
    assert verdicts.judge(c, (x, x >= 0.77)) == "differs"
    assert verdicts.judge(_claim("below", (0.25,), (), "partly"), 0.3) == "partly"


@pytest.mark.parametrize("variant", VARIANTS)
def test_every_verdict_is_the_recorded_one(figure_run, variant):
    """Each claim's verdict per variant, from the whole figure set, equals the one
    recorded in the claims table (a change of model or tolerance shows up here)."""
    table = figure_run(variant).claims
    got = dict(zip(table["id"], table["verdict"]))
    assert set(got) == set(CLAIMS)                       # the timing claim included
    want = {k: c.verdicts[variant] for k, c in CLAIMS.items()}
    assert got == want
    assert set(table["variant"]) == {variant}
    for text, verdict in zip(table["reproduced"], table["verdict"]):
        assert text.endswith(f"[{verdict}]")


def test_claims_csv_has_no_wall_time(figure_run):
    """claims.csv is the same on every run: the seconds go to timings.csv."""
    run = figure_run("faithful")
    out = pathlib.Path(run.written[0]).parent
    text = (out / "claims.csv").read_text()
    assert " s here" not in text and "timings.csv" in text
    assert (out / "timings.csv").read_text().splitlines()[0] == ",".join(figures.TIMING_COLUMNS)


def test_the_reconstruction_reproduces_figs_3_and_6(figure_run):
    """The 'paper' variant (labelled reconstruction, both A+ slots at the trailing edge):
    AC flutter at 90..120 deg on the 15 deg grid (75 just stable: the paper's range
    but for its lower end), the rotor unstable at small gaps, the coupling
    destabilising below delta/c = 0.8 and stabilising above. Pinned."""
    f3, f6 = figure_run("paper").data["fig3"], figure_run("paper").data["fig6"]
    ac = roots(f3, solution="AC")
    b = f3["beta_deg"][pick(f3, solution="AC")]
    np.testing.assert_array_equal(b[ac.real > 0], [90.0, 105.0, 120.0])
    assert ac.real[b == 75.0][0] == pytest.approx(-0.001, abs=0.001)
    d, ac6 = _curve(f6, "AC")
    _, nc6 = _curve(f6, "NC")
    assert d[ac6 > 0].min() == 0.0 and d[ac6 > 0].max() == pytest.approx(0.39, abs=0.015)
    assert np.all(ac6[d >= 0.8] < nc6[d >= 0.8]) and np.all(ac6[d < 0.8] > nc6[d < 0.8])


def test_fig10_normalisation_option():
    """Fig. 10 passes ``normalisation``; 'baseline' divides by the solidity-1.5 isolated
    stator, so at solidity 1.5 both readings agree and at 1.45 they differ."""
    own = paper.fig10(gaps=[0.5], solidities=(1.45, 1.5))
    base = paper.fig10(gaps=[0.5], solidities=(1.45, 1.5), normalisation="baseline")
    r_own, r_base = own["peak_response_ratio"], base["peak_response_ratio"]
    at15 = own["rotor_solidity"] == 1.5
    np.testing.assert_allclose(r_base[at15], r_own[at15], rtol=1e-12)
    assert np.all(np.abs(r_base[~at15] - r_own[~at15]) > 0.05)


def test_unknown_variant_is_refused():
    with pytest.raises(ValueError, match="variant must be one of"):
        paper.fig3(variant="LE")
