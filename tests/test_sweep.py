"""The batched one-wave sweep (rowcouple.coupling.sweep) against the one-IBPA path (couple())."""

import numpy as np
import pytest

from rowcouple.isolated import interface as isolated
from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair
from rowcouple.coupling.system import couple
from rowcouple.base.errors import ResonanceError
from rowcouple.flow.kinematics import cut_on_window_deg
from rowcouple.response.stability import (ac_roots, coupled_sweep, coupled_sweeps, dc_roots, dc_roots_many,
                                 nc_roots)
from rowcouple.coupling.sweep import CoupledSweep, couple_sweep, couple_sweeps

FIELDS = ("C", "CG", "C_isolated", "CG_isolated", "incoming", "leaving_upstream", "leaving_downstream",
          "incoming_modes", "leaving_upstream_modes", "leaving_downstream_modes")
BETAS = np.arange(-177.0, 180.0, 7.0)   # clear of the resonances of both configurations at lambda = 1


def _rel(a, b):
    scale = max(float(np.max(np.abs(b))), 1e-300)
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b)))) / scale


CASES = [
    ("I, rotor", configuration_I(), 1, 1.0, {}),
    ("I, paper reference points", configuration_I(0.3), 1, 1.0, {"reference_points": "paper"}),
    ("I, decaying waves", configuration_I(), 1, 1.0, {"include_decaying": True}),
    ("I, upstream stator as reference", configuration_I(), 0, 1.0, {}),
    ("II, stator", configuration_II(), 1, 1.0, {}),
    ("II, clocked rows", configuration_II(0.3, 1.45), 1, 1.0, {"tangential_offsets": [0.1, 0.0, 0.37]}),
]


@pytest.mark.parametrize("name, system, j, lam, opts", CASES, ids=[c[0] for c in CASES])
def test_batched_sweep_equals_couple_at_every_ibpa(name, system, j, lam, opts):
    # the same formulas in the same order; only vectorised complex products round differently
    sw = couple_sweep(system, j, lam, BETAS, **opts)
    tol = 1e-12 if opts.get("include_decaying") else 1e-14
    for k, b in enumerate(BETAS):
        one = couple(system, j, lam, ibpa_deg=float(b), **opts)
        got = sw[k]
        for f in FIELDS:
            assert getattr(got, f).shape == getattr(one, f).shape, f
            assert _rel(getattr(got, f), getattr(one, f)) <= tol, (f, b)
        for l in range(len(system)):
            assert _rel(got.rows[l].scatter, one.rows[l].scatter) <= tol
        np.testing.assert_array_equal(got.frame_frequency, one.frame_frequency)
        np.testing.assert_array_equal(got.excitation_cut_on, one.excitation_cut_on)
        assert got.n_waves == 1
    np.testing.assert_array_equal(sw.C, np.array([sw[k].C for k in range(len(sw))]))


def test_kaji_okazaki_pair_with_a_negative_frame_frequency():
    # the rotor of the pair sees the stator's wave at its own frequency; 0.1 is well below
    # the blade-passing frequency, so some IBPAs put it at negative frequency (conjugated answer)
    pair = kaji_okazaki_pair(0.5, 0.2)
    betas = np.array([-150.0, -90.0, -20.0, 35.0, 120.0])
    sw = couple_sweep(pair, 1, 0.4, betas)
    assert (sw.frame_frequency[:, 0] < 0).any() and (sw.frame_frequency[:, 0] > 0).any()
    for k, b in enumerate(betas):
        assert _rel(sw.C[k], couple(pair, 1, 0.4, ibpa_deg=float(b)).C) <= 1e-14


def test_a_gap_study_batch_equals_each_gap_alone_bit_for_bit():
    # batched LAPACK factorises each system as it would alone: the batch composition
    # does not change a single bit
    systems = [configuration_I(d) for d in (0.0, 0.25, 0.6, 1.0)]
    together = couple_sweeps(systems, 1, 1.0, BETAS)
    for s, t in zip(systems, together):
        alone = couple_sweep(s, 1, 1.0, BETAS)
        np.testing.assert_array_equal(t.C, alone.C)
        np.testing.assert_array_equal(t[3].incoming, alone[3].incoming)
    dcs = dc_roots_many(systems, 1, 1.0, BETAS, couplings=together)
    for s, t, d in zip(systems, together, dcs):
        ref = dc_roots(s, 1, 1.0, BETAS, couplings=t)
        np.testing.assert_array_equal(d.root, ref.root)
        np.testing.assert_array_equal(d.eigenvector, ref.eigenvector)
        assert d.reason == ref.reason


def test_a_gap_study_reuses_the_isolated_coefficients():
    isolated.cache_clear()
    couple_sweep(configuration_I(0.2), 1, 1.0, BETAS)
    one = isolated.cache_info().misses
    isolated.cache_clear()
    couple_sweeps([configuration_I(d) for d in np.linspace(0.0, 1.0, 11)], 1, 1.0, BETAS)
    assert isolated.cache_info().misses == one


def test_mixed_systems_are_grouped_and_returned_in_order():
    systems = [configuration_II(0.2, 1.45), configuration_II(0.2, 1.55), configuration_II(0.7, 1.45)]
    out = couple_sweeps(systems, 1, 1.0, BETAS[:5])
    for s, sw in zip(systems, out):
        assert sw.system is s
        np.testing.assert_array_equal(sw.C, couple_sweep(s, 1, 1.0, BETAS[:5]).C)


def test_below_resonance_nothing_travels_upstream():
    system = configuration_I()
    lo, hi = cut_on_window_deg(system[1], 1.0)
    betas = np.array([lo - 20.0, hi + 20.0])
    sw = couple_sweep(system, 1, 1.0, betas)
    assert not sw.excitation_cut_on[:, 1].any()
    # unit lower triangular system: exactly nothing upstream of a source, and the row's own
    # coefficient is exactly its isolated one
    for k in range(len(betas)):
        assert np.all(np.triu(sw.C[k], 1) == 0)
        assert sw.C[k, 1, 1] == sw.C_isolated[k, 1]


def test_a_resonant_ibpa_in_the_sweep_is_named():
    system = configuration_I()
    lo, _ = cut_on_window_deg(system[1], 1.0)
    with pytest.raises(ResonanceError, match=f"ibpa_deg = {lo!r}"):
        couple_sweep(system, 1, 1.0, [0.0, lo, 30.0])


@pytest.mark.parametrize("bad, match", [
    ({"ibpa_deg": []}, "non-empty"),
    ({"ibpa_deg": [[0.0, 1.0]]}, "1-d"),
    ({"ibpa_deg": [np.nan]}, "ibpa_deg"),
    ({"reduced_frequency": 0.0}, "reduced_frequency"),
    ({"j": 3}, "j must satisfy"),
    ({"reference_points": "nonsense"}, "reference_points"),
    ({"tangential_offsets": [0.0]}, "tangential_offsets"),
])
def test_bad_input_is_refused_naming_the_parameter(bad, match):
    args = dict(system=configuration_I(), j=1, reduced_frequency=1.0, ibpa_deg=[0.0])
    args.update(bad)
    with pytest.raises(ValueError, match=match):
        couple_sweep(**args)


def test_systems_of_different_sizes_are_refused():
    with pytest.raises(ValueError, match="same number of rows"):
        couple_sweeps([configuration_I(), kaji_okazaki_pair(0.5, 0.1)], 1, 1.0, [0.0])
    with pytest.raises(ValueError, match="at least one"):
        couple_sweeps([], 1, 1.0, [0.0])


def test_the_sweep_is_a_sequence_of_coupled_systems():
    sw = coupled_sweep(configuration_I(), 1, 1.0, [0.0, 45.0, 90.0])
    assert isinstance(sw, CoupledSweep) and len(sw) == 3
    np.testing.assert_array_equal(sw[-1].C, sw[2].C)
    assert [cs.C[1, 1] for cs in sw[1:]] == [sw.C[1, 1, 1], sw.C[2, 1, 1]]
    with pytest.raises(IndexError):
        sw[3]
    part = sw.take(np.array([False, True, True]))
    np.testing.assert_array_equal(part.C, sw.C[1:])
    np.testing.assert_array_equal(part[0].C, sw[1].C)
    np.testing.assert_array_equal(sw.take([2, 0]).beta_deg, [90.0, 0.0])
    assert len(sw.take([])) == 0
    with pytest.raises(ValueError):
        sw.C[0, 0, 0] = 0.0          # read-only


def test_the_drivers_take_a_sweep_or_a_list_of_coupled_systems():
    system, betas = configuration_II(), np.array([-30.0, 10.0, 60.0])
    sw = coupled_sweep(system, 1, 1.0, betas)
    listed = [couple(system, 1, 1.0, ibpa_deg=float(b)) for b in betas]
    for fn in (nc_roots, ac_roots):
        a = fn(system, 1, 1.0, betas, couplings=sw)
        b = fn(system, 1, 1.0, betas, couplings=listed)
        np.testing.assert_allclose(a.root, b.root, rtol=1e-13)
        np.testing.assert_array_equal(a.root, fn(system, 1, 1.0, betas).root)
    np.testing.assert_allclose(dc_roots(system, 1, 1.0, betas, couplings=sw).root,
                               dc_roots(system, 1, 1.0, betas, couplings=listed).root, rtol=1e-11)


def test_coupled_modes_are_stacked_from_couple():
    system, betas = configuration_II(), np.array([10.0, 60.0])
    sw = coupled_sweep(system, 1, 1.0, betas, modes=1, include_decaying=True)
    assert isinstance(sw, CoupledSweep) and sw[0].n_waves > 1
    np.testing.assert_array_equal(sw.C[1], couple(system, 1, 1.0, ibpa_deg=60.0, modes=1,
                                                  include_decaying=True).C)
    assert len(coupled_sweeps([system, system], 1, 1.0, betas, modes=0)) == 2


def test_a_sweep_over_m_equals_couple_with_m():
    from rowcouple.response import forced

    system = configuration_II(0.3, 1.45)
    exc = forced.wake_excitation(system)
    ms = np.array([exc.coupling_wavenumber, 0.5 * exc.coupling_wavenumber])
    sw = couple_sweep(system, 1, exc.reduced_frequency, m=ms)
    np.testing.assert_allclose(sw.beta_deg, np.degrees(ms * system[1].spacing))
    for k, m in enumerate(ms):
        assert _rel(sw.C[k], couple(system, 1, exc.reduced_frequency, m=float(m)).C) <= 1e-14
    with pytest.raises(ValueError, match="exactly one"):
        couple_sweep(system, 1, 1.0, [0.0], m=[0.0])
    with pytest.raises(ValueError, match="exactly one"):
        couple_sweep(system, 1, 1.0)


def test_wake_excitations_of_a_gap_study_equal_one_by_one():
    from rowcouple.response import forced

    systems = [configuration_II(g, 1.55) for g in (0.1, 0.45, 0.9)]
    for s, exc in zip(systems, forced.wake_excitations(systems)):
        one = forced.wake_excitation(s)
        assert (exc.reduced_frequency, exc.coupling_wavenumber, exc.stator_ibpa_deg) == \
            (one.reduced_frequency, one.coupling_wavenumber, one.stator_ibpa_deg)
        assert _rel(exc.coupled.C, one.coupled.C) <= 1e-14 and _rel(exc.coupled.CG, one.coupled.CG) <= 1e-14
        assert forced.peak_ratio(s, excitation=exc)["DC"] == pytest.approx(forced.peak_ratio(s)["DC"], rel=1e-12)
