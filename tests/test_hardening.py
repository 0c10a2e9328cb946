"""Bad and extreme input: bounded work, one IBPA convention, errors that name things.

Each test here failed before the hardening of issue 10 (the input hung, exhausted
memory, returned NaN/inf or raised an error naming the wrong thing).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import rowcouple
from rowcouple.response import amplitudes
from rowcouple.base import domain
from rowcouple.response import noise, noise_waves
from rowcouple.isolated.cascade import FlatPlateCascade
from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair
from rowcouple.coupling.system import couple
from rowcouple.base.errors import DomainError, InputTypeError, ResonanceError
from rowcouple.response.forced import forced_response
from rowcouple.flow.kinematics import cut_on_window_deg, reduce_ibpa, reduce_ibpa_deg, wave_kinematics
from rowcouple.isolated.linsub import linsub_table
from rowcouple.flow.rows import BladeRow, RowSystem
from rowcouple.response.stability import ac_roots, coupled_sweep, dc_roots, nc_roots, stability_sweep

from refusals import refused

ROTOR_S = 1 / 1.4  # configuration I rotor: s/c, stagger 60, M 0.8


# ----------------------------------------------------------------- bounded work
def _fast(call, limit_s=2.0):
    """A ValueError from ``call`` within ``limit_s`` seconds (:func:`refusals.refused`)."""
    return refused(call, limit_s)


@pytest.mark.parametrize("call, parameter", [
    # `rowcouple demo --reduced-frequency 1e3` builds this table
    (lambda: linsub_table(ROTOR_S, 60.0, 0.8, 1e3, 90.0), "reduced_frequency"),
    (lambda: linsub_table(ROTOR_S, 60.0, 0.999, 1.0, 90.0), "mach"),
    (lambda: linsub_table(1e6, 0.0, 0.5, 1.0, 10.0), "space_chord"),
    (lambda: FlatPlateCascade(1.0, 0.0, 0.5, 1.0, 10.0, n_points=10_000), "n_points"),
    (lambda: FlatPlateCascade(1.0, 0.0, 0.5, 1.0, 10.0, n_modes=100_000), "n_modes"),
    (lambda: couple(configuration_I(), 1, 1.0, m=1e6), "m"),
])
def test_unbounded_work_is_refused_at_once_naming_the_parameter(call, parameter):
    exc = _fast(call)
    assert isinstance(exc, DomainError)
    assert exc.parameter == parameter
    assert parameter in str(exc) or "reduced_frequency" in str(exc)
    assert "supported" in str(exc)


def test_the_kernel_budget_is_estimated_before_allocating():
    # inside every per-parameter limit but beyond the kernel budget together
    exc = _fast(lambda: FlatPlateCascade(1.0, 0.0, 0.9, 50.0, 10.0, n_points=640, n_modes=400))
    assert "kernel's work" in str(exc) and "6e+07" in str(exc) and "allow_large" in str(exc)
    assert domain.kernel_elements(640, 400) > domain.MAX_KERNEL_ELEMENTS


def test_allow_large_lifts_the_work_limits_but_not_the_validity_limits():
    cas = FlatPlateCascade(1.0, 0.0, 0.5, 101.0, 10.0, n_points=16, n_modes=2, allow_large=True)
    assert cas.reduced_frequency == 101.0
    with pytest.raises(DomainError, match="mach"):
        FlatPlateCascade(1.0, 0.0, 0.995, 1.0, 10.0, allow_large=True)
    with pytest.raises(DomainError, match="space_chord"):
        FlatPlateCascade(1e-6, 0.0, 0.5, 1.0, 10.0, allow_large=True)


# allow_large through the coupled rows: two dense, slow stator rows (s/c 0.2, M 0.1) at a
# reduced frequency just beyond the limit, cheap for the cascade (N = 144, R = 23, ~0.15 s)
LARGE_LAM = domain.MAX_REDUCED_FREQUENCY + 1.0


def _dense_stators():
    a = BladeRow(chord=1.0, solidity=5.0, stagger_deg=0.0, mach=0.1, blade_mach=0.0, le_x=0.0, name="stator A")
    return RowSystem.of(a, dataclasses.replace(a, le_x=1.5, name="stator B"))


def test_couple_computes_beyond_the_reduced_frequency_limit_only_when_asked():
    system = _dense_stators()
    with pytest.raises(DomainError) as info:
        couple(system, 0, LARGE_LAM, ibpa_deg=30.0)
    exc = info.value
    assert exc.parameter == "ibpa_deg" and exc.value == LARGE_LAM and "stator A" in str(exc)
    assert domain.OVERRIDE_HINT in str(exc)  # the hint it prints is true:
    cs = couple(system, 0, LARGE_LAM, ibpa_deg=30.0, allow_large=True)
    assert np.all(np.isfinite(cs.C)) and np.all(np.isfinite(cs.CG))
    assert bool(cs.excitation_cut_on.all()) and abs(cs.C[0, 1]) > 0.1   # the rows do couple
    # the isolated coefficient is the cascade's own (computed here independently)
    cas = FlatPlateCascade(0.2, 0.0, 0.1, LARGE_LAM, 30.0, allow_large=True)
    ea = system[0].elastic_axis
    moment = cas.loads(cas.solve_upwash(cas.upwash("pitch", axis=ea)), ea)[1]
    np.testing.assert_allclose(cs.C_isolated, [moment, moment], rtol=1e-12)
    # only the work limit is lifted: a resonance is refused all the same
    edge, _ = cut_on_window_deg(system[0], LARGE_LAM)
    with pytest.raises(ResonanceError):
        couple(system, 0, LARGE_LAM, ibpa_deg=edge, allow_large=True)
    with pytest.raises(InputTypeError, match="allow_large"):
        couple(system, 0, LARGE_LAM, ibpa_deg=30.0, allow_large="yes")


def test_the_sweeps_and_the_stability_drivers_pass_allow_large(monkeypatch):
    from rowcouple.coupling import sweep

    system, betas = _dense_stators(), [30.0, 60.0]
    for call in (sweep.couple_sweep, coupled_sweep, nc_roots, dc_roots):
        with pytest.raises(DomainError, match="allow_large=True"):
            call(system, 0, LARGE_LAM, betas)
    one = [couple(system, 0, LARGE_LAM, ibpa_deg=b, allow_large=True) for b in betas]
    sw = sweep.couple_sweep(system, 0, LARGE_LAM, betas, allow_large=True)
    np.testing.assert_allclose(sw.C, [cs.C for cs in one], rtol=1e-13)

    def no_fallback(*args, **kwargs):
        raise AssertionError("the sweep fell back to one couple() per IBPA")

    monkeypatch.setattr(sweep, "couple", no_fallback)  # allow_large is a batched-sweep option
    np.testing.assert_array_equal(coupled_sweep(system, 0, LARGE_LAM, betas, allow_large=True).C, sw.C)
    nc = nc_roots(system, 0, LARGE_LAM, betas, allow_large=True)
    dc = dc_roots(system, 0, LARGE_LAM, betas, allow_large=True)
    assert np.all(np.isfinite(nc.root)) and np.all(np.isfinite(dc.root))


def test_the_isolated_cache_keeps_a_default_call_refused():
    from rowcouple.isolated import interface as isolated

    row, phase = _dense_stators()[0], (math.radians(30.0),)
    res = isolated.respond(isolated.FLAT_PLATE, row, LARGE_LAM, phase, phase, allow_large=True)
    assert np.all(np.isfinite(res.moment))
    hits = isolated.cache_info().hits
    assert isolated.respond(isolated.FLAT_PLATE, row, LARGE_LAM, phase, phase, allow_large=True) is res
    assert isolated.cache_info().hits == hits + 1
    # the allowed result is not handed to a default call
    with pytest.raises(DomainError, match=r"reduced_frequency = 101 .*allow_large=True"):
        isolated.respond(isolated.FLAT_PLATE, row, LARGE_LAM, phase, phase)


def test_a_custom_model_is_given_allow_large_only_when_true():
    from rowcouple.isolated import interface as isolated

    class Recording:
        """A model that knows nothing of allow_large unless asked (it records what it gets)."""

        def __init__(self):
            self.keywords = []

        def respond(self, *args, **kwargs):
            self.keywords.append(kwargs)
            return isolated.FLAT_PLATE.respond(*args, **kwargs)

    model = Recording()
    base = couple(configuration_I(), 1, 1.0, ibpa_deg=90.0)
    assert np.array_equal(couple(configuration_I(), 1, 1.0, ibpa_deg=90.0, model=model).C, base.C)
    assert model.keywords and all(kw == {} for kw in model.keywords)
    model.keywords.clear()
    couple(configuration_I(), 1, 1.0, ibpa_deg=90.0, model=model, allow_large=True)
    assert model.keywords and all(kw == {"allow_large": True} for kw in model.keywords)


def test_forced_noise_tandem_and_the_cli_pass_allow_large(capsys):
    from rowcouple.response import forced
    from rowcouple.coupling import tandem
    from rowcouple.cli import main

    # the 7th wake harmonic puts the configuration-II stator at lambda = 114
    with pytest.raises(DomainError, match="'stator'.*allow_large=True"):
        forced.wake_excitation(configuration_II(), harmonic=7)
    # (16 points under-resolve lambda = 114: this checks where the keyword goes, not accuracy)
    exc = forced.wake_excitation(configuration_II(), harmonic=7, n_points=16, allow_large=True)
    assert exc.reduced_frequency > domain.MAX_REDUCED_FREQUENCY and np.all(np.isfinite(exc.coupled.C))
    # inside the domain the keyword changes nothing
    assert noise.downstream_amplitude(0.5, 0.5, allow_large=True) == noise.downstream_amplitude(0.5, 0.5)
    with pytest.raises(DomainError, match="allow_large=True"):
        tandem.solve(0.2, 0.0, 0.1, LARGE_LAM, 30.0, 0.5, n_points=16)
    assert np.isfinite(tandem.solve(0.2, 0.0, 0.1, LARGE_LAM, 30.0, 0.5, n_points=16, allow_large=True).delta)
    # on the command line the hint names the option
    assert main(["demo", "--reduced-frequency", "1e3"]) == 2
    err = capsys.readouterr().err
    assert "--allow-large" in err and "allow_large=True" not in err
    assert main(["demo", "--space-chord", "0.2", "--stagger", "0", "--mach", "0.1",
                 "--reduced-frequency", "101", "--ibpa", "30", "--allow-large"]) == 0
    assert "lambda = 101" in capsys.readouterr().out


def test_tiny_spacing_is_a_clear_error_not_scipys_nan_message():
    exc = _fast(lambda: linsub_table(1e-6, 0.0, 0.5, 1.0, 10.0))
    assert "space_chord" in str(exc) and "must not contain infs" not in str(exc)


def test_the_edges_of_the_domain_compute():
    # the paper's own extremes stay inside (cached solves, shared with the noise and
    # forced tests): Fig. 2's highest Mach number and the forced stator at lambda = 16.3
    assert np.isfinite(noise.downstream_amplitude(0.95, 0.5, coupled=False))
    from rowcouple.response.forced import wake_excitation

    assert np.isfinite(wake_excitation(configuration_II()).coupled.C).all()
    assert domain.kernel_elements(320, 236) < domain.MAX_KERNEL_ELEMENTS  # the measured largest case


def test_resonant_machs_refuses_max_mach_at_or_above_one():
    for bad in (1.0, 2.0):
        _fast(lambda: noise_waves.resonant_machs(max_mach=bad))
    with pytest.raises(DomainError, match="max_mach"):
        noise_waves.resonant_machs(0.999999)  # would list ~500000 modes
    assert noise_waves.resonant_machs(0.8) == pytest.approx([1 / math.sqrt(3), noise_waves.mode_cut_on_mach(-2)])


# ------------------------------------------------------------ one IBPA reducer
def test_ac_roots_at_400_deg_equal_those_at_40_deg():
    a = ac_roots(configuration_I(), 1, 1.0, [400.0])
    b = ac_roots(configuration_I(), 1, 1.0, [40.0])
    assert a.cut_on.tolist() == b.cut_on.tolist() == [True]
    np.testing.assert_array_equal(a.root, b.root)
    assert a.root[0] != nc_roots(configuration_I(), 1, 1.0, [40.0]).root[0]  # the coupled root


def test_one_reducer():
    import rowcouple.isolated.cascade as cascade
    import rowcouple.flow.kinematics as kinematics

    assert cascade.reduce_ibpa is kinematics.reduce_ibpa
    beta = np.linspace(-180.0, 180.0, 3601)[1:]
    red, r = reduce_ibpa_deg(beta)
    np.testing.assert_array_equal(red, beta)  # already reduced: unchanged, bit for bit
    assert not r.any()
    red, r = reduce_ibpa_deg(beta + 720.0)
    np.testing.assert_allclose(red, beta, atol=1e-12)
    assert (r == 2).all()
    assert reduce_ibpa(-math.pi) == math.pi


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "40"])
def test_reduce_ibpa_deg_refuses_nan_inf_and_strings(bad):
    with pytest.raises(ValueError, match="ibpa_deg"):
        reduce_ibpa_deg(bad)
    with pytest.raises(ValueError, match="ibpa_deg"):
        reduce_ibpa_deg([0.0, bad])


def _public_answers(beta):
    """Every public function that takes an IBPA, at beta; arrays to compare."""
    s1 = configuration_I()
    s2 = configuration_II()
    cas = FlatPlateCascade(ROTOR_S, 60.0, 0.8, 1.0, beta)
    kin = wave_kinematics(s1, 1, 1.0, ibpa_deg_j=beta)
    cs = couple(s2, 1, 1.0, ibpa_deg=beta)
    sweep = stability_sweep(s1, 1, 1.0, [beta])
    return {
        "FlatPlateCascade.beta": np.array([cas.beta]),
        "FlatPlateCascade.lift": np.array([cas.response("pitch", 0.4).lift]),
        "linsub_table": linsub_table(ROTOR_S, 60.0, 0.8, 1.0, beta),
        "wave_kinematics.m": kin.m, "wave_kinematics.cut_on": kin.cut_on,
        "wave_kinematics.ibpa_reduced_deg": kin.ibpa_reduced_deg,
        "couple.C": cs.C, "couple.CG": cs.CG,
        "coupled_sweep.C": coupled_sweep(s1, 1, 1.0, [beta])[0].C,
        "nc_roots": nc_roots(s1, 1, 1.0, [beta]).root,
        "ac_roots": ac_roots(s1, 1, 1.0, [beta]).root,
        "dc_roots": dc_roots(s1, 1, 1.0, [beta]).root,
        "stability_sweep.AC": sweep["AC"].root, "stability_sweep.DC": sweep["DC"].root,
    }


@pytest.mark.parametrize("beta", [40.0, -170.0, 179.0])
def test_every_public_function_is_periodic_in_beta(beta):
    base = _public_answers(beta)
    for shift in (360.0, -720.0):
        other = _public_answers(beta + shift)
        for name, value in base.items():
            np.testing.assert_allclose(other[name], value, rtol=1e-9, atol=1e-12, err_msg=name)


# ------------------------------------------------------- errors with right names
def test_resonance_through_nc_roots_names_the_row_and_its_ibpa():
    system = configuration_I()
    _, b2 = cut_on_window_deg(system[1], 1.0)
    with pytest.raises(ResonanceError) as info:
        nc_roots(system, 1, 1.0, [b2])
    exc = info.value
    assert exc.row == "rotor" and exc.r == 0
    assert exc.ibpa_deg == b2 and exc.boundary_deg == pytest.approx(b2)
    assert "rotor" in str(exc) and f"{b2!r}" in str(exc)


def test_resonance_of_another_mode_is_reported_with_its_index():
    system = configuration_I()
    b1, _ = cut_on_window_deg(system[1], 1.0)
    with pytest.raises(ResonanceError) as info:
        ac_roots(system, 1, 1.0, [b1 + 360.0])
    assert info.value.r == 0 and info.value.row == "rotor"  # 360 deg on: the same wave
    with pytest.raises(ResonanceError) as info:
        FlatPlateCascade(ROTOR_S, 60.0, 0.8, 1.0, b1 - 360.0 + 360.0)
    assert info.value.row is None and info.value.r == 0


def test_the_cascade_resonance_error_is_a_value_error_with_attributes():
    b1, b2 = rowcouple.resonant_ibpa_deg(ROTOR_S, 60.0, 0.8, 1.0)
    with pytest.raises(ValueError) as info:
        linsub_table(ROTOR_S, 60.0, 0.8, 1.0, b1)
    assert isinstance(info.value, ResonanceError)
    assert info.value.boundary_deg == pytest.approx(b1) and info.value.distance_deg < 1e-7


def test_noise_resonance_reports_the_resonant_mode_ibpa():
    M = float(noise_waves.resonant_machs(0.6)[0])
    with pytest.raises(ResonanceError) as info:
        noise.downstream_amplitude(M, 0.5)
    exc = info.value
    assert exc.r in (-1, 1) and exc.ibpa_deg == 360.0 * exc.r != 0.0
    assert "ibpa_deg = 0.0" not in str(exc) and f"IBPA {360 * exc.r} deg" in str(exc)


def test_couple_without_ibpa_or_m_names_its_own_parameters():
    with pytest.raises(ValueError, match=r"give exactly one of ibpa_deg and m$"):
        couple(configuration_I(), 1, 1.0)
    with pytest.raises(ValueError, match=r"give exactly one of ibpa_deg and m$"):
        couple(configuration_I(), 1, 1.0, ibpa_deg=10.0, m=1.0)


def test_forced_response_bad_stator_is_a_value_error():
    with pytest.raises(ValueError, match="stator"):
        forced_response(configuration_II(), [1.0], stator=5)


# ------------------------------------------------------------- no silent NaN/inf
def test_forced_response_zero_upwash_is_refused():
    with pytest.raises(ValueError, match="upwash"):
        forced_response(configuration_II(), [1.0], upwash=0)


def test_undamped_exact_resonance_is_refused_not_inf():
    # S + C = 0 at gamma = 1 when C = 0 and g = 0
    with pytest.raises(ValueError, match="unbounded"):
        amplitudes.isolated_response(1.0, 0.0, 1.0, 1.0, 1.0, 0.4, 200.0, 0.0)
    with pytest.raises(ValueError, match="unbounded"):
        amplitudes.aerodynamic_coupling_response([0.9, 1.0], 0.0, 1.0, 1.0, 0.4, 200.0, 0.0)
    with pytest.raises(ValueError, match="unbounded"):
        amplitudes.dynamic_coupling_response([1.0], np.zeros((2, 2)), [1.0, 0.0], [1.0, 1.0], 0.4, 200.0, 0.0,
                                             reference_row=0, frequency_shift=[0.0, 0.0])
    # off resonance, or damped, the answer is finite
    assert np.isfinite(amplitudes.isolated_response(1.0, 0.0, 1.0, 1.0, 1.0, 0.4, 200.0, 0.005)).all()


# ---------------------------------------------------------------------- types
@pytest.mark.parametrize("call, name", [
    (lambda: linsub_table(1.0, 0.0, "0.8", 1.0, 10.0), "mach"),
    (lambda: configuration_I("0.1"), "delta"),
    (lambda: configuration_II(0.5, "1.5"), "rotor_solidity"),
    (lambda: kaji_okazaki_pair("0.5", 0.5), "mach"),
    (lambda: BladeRow(chord=1.0, solidity=1.0, stagger_deg=0.0, mach="0.4", blade_mach=0.0, le_x=0.0), "mach"),
    (lambda: couple(configuration_I(), 1, "1.0", ibpa_deg=10.0), "reduced_frequency"),
    (lambda: nc_roots(configuration_I(), 1, 1.0, ["10"]), "betas"),
    (lambda: noise.downstream_amplitude(0.5, "0.5"), "gap"),
    (lambda: FlatPlateCascade(1.0, 0.0, 0.5, 1.0, True), "ibpa_deg"),
    (lambda: forced_response(configuration_II(), [1.0], upwash="1"), "upwash"),
])
def test_strings_and_bools_are_refused_naming_the_parameter(call, name):
    with pytest.raises((TypeError, ValueError)) as info:
        call()
    assert name in str(info.value)


def test_the_type_error_is_both_type_error_and_value_error():
    with pytest.raises(InputTypeError) as info:
        linsub_table(1.0, 0.0, "0.8", 1.0, 10.0)
    assert isinstance(info.value, TypeError) and isinstance(info.value, ValueError)
    # numpy scalars and 0-d arrays are numbers
    assert np.isfinite(linsub_table(np.float32(1.0), np.int64(0), np.array(0.5), 1.0, 10.0)[0, 0])


# ------------------------------------------------------------- the namespace
def test_the_top_level_namespace_exports_the_entry_points():
    for name in ("BladeRow", "RowSystem", "configuration_I", "configuration_II", "couple",
                 "nc_roots", "ac_roots", "dc_roots", "forced_response", "peak_ratio",
                 "linsub_table", "ResonanceError"):
        assert name in rowcouple.__all__ and getattr(rowcouple, name) is not None
    assert rowcouple.couple is couple
    with pytest.raises(AttributeError):
        rowcouple.no_such_name  # noqa: B018
