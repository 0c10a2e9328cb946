"""Tests for rowcouple.response.forced: the configuration-II stator forced by rotor-1 wakes (Eq. 7)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from rowcouple.response import structure as ae
from rowcouple.response import forced
from rowcouple.flow.configurations import II_STATOR, configuration_II
from rowcouple.flow.kinematics import wave_kinematics

STATOR = II_STATOR


@pytest.fixture(scope="module")
def case():
    system = configuration_II()
    return system, forced.wake_excitation(system)


def test_bookkeeping_numbers(case):
    """lam = 2 pi sigma_r |U| / M_s = 16.32; beta_s = 2 pi (sigma_r/sigma_s - 1) = 55.4 deg."""
    system, exc = case
    u = abs(system[0].blade_mach)
    assert exc.harmonic_wavenumber == pytest.approx(2 * math.pi * 1.5)
    assert exc.frequency == pytest.approx(2 * math.pi * 1.5 * u)
    assert exc.reduced_frequency == pytest.approx(16.32, abs=0.005)
    assert exc.coupling_wavenumber == pytest.approx(2 * math.pi * (1.5 - 1.3))
    assert exc.stator_ibpa_deg == pytest.approx(55.4, abs=0.05)
    assert not exc.harmonic_cut_on and exc.coupling_cut_on
    # the wake harmonic itself is frozen in rotor 3's frame: no unsteady force there
    assert exc.harmonic_frequency_rotor3 == pytest.approx(0.0, abs=1e-12)
    kin = exc.coupled.kinematics
    omega = kin.omega.ravel()
    # the rotors see the coupling wave at the stator-passing frequency 2 pi sigma_s |U|
    np.testing.assert_allclose(omega[[0, 2]], 2 * math.pi * 1.3 * u, rtol=1e-12)
    np.testing.assert_allclose(kin.ibpa_reduced_deg.ravel(), [48.0, 55.0 + 5.0 / 13.0, 48.0], atol=1e-9)
    assert np.all(kin.mode_index.ravel() == 0)


def test_next_stator_mode_is_also_cut_on_but_left_out(case):
    """m' - 2 pi/s_s (IBPA 55.4 - 360 deg) propagates too; the one-wavenumber model drops it."""
    system, exc = case
    m2 = exc.coupling_wavenumber - 2 * math.pi / system[STATOR].spacing
    kin = wave_kinematics(system, STATOR, exc.reduced_frequency, m=m2)
    assert bool(kin.cut_on.ravel()[STATOR])
    m3 = m2 - 2 * math.pi / system[STATOR].spacing
    assert not bool(wave_kinematics(system, STATOR, exc.reduced_frequency, m=m3).cut_on.ravel()[STATOR])


def test_isolated_response_peaks_near_natural_frequency(case):
    system, exc = case
    x = np.linspace(0.98, 1.02, 8001)
    fr = forced.forced_response(system, x, excitation=exc)
    k = int(np.argmax(np.abs(fr.isolated)))
    assert abs(x[k] - 1.0) < 2e-3
    cs, row = exc.coupled, system[STATOR]
    peak, xp = forced.single_row_peak(cs.C_isolated[STATOR], cs.CG_isolated[STATOR], exc.reduced_frequency,
                                      row.radius_gyration, row.mass_ratio, row.damping)
    assert xp == pytest.approx(x[k], abs=1e-5)
    assert peak == pytest.approx(np.abs(fr.isolated).max(), rel=1e-6)
    assert peak >= np.abs(fr.isolated).max()


def test_responses_solve_their_equations(case):
    """(S + C_hat) alpha = -(w/V) CG_hat; (S + C_22) alpha = -(w/V) CG_22; A x = B."""
    system, exc = case
    cs, row = exc.coupled, system[STATOR]
    x = np.array([0.99, 1.0, 1.01])
    w = 0.3 - 0.1j
    fr = forced.forced_response(system, x, upwash=w, excitation=exc)
    lam = exc.reduced_frequency
    s = ae.structural_coefficient(1 / x**2, lam, row.radius_gyration, row.mass_ratio, row.damping)
    np.testing.assert_allclose((s + cs.C_isolated[STATOR]) * fr.isolated, -w * cs.CG_isolated[STATOR], rtol=1e-12)
    np.testing.assert_allclose((s + cs.C[STATOR, STATOR]) * fr.ac, -w * cs.CG[STATOR, STATOR], rtol=1e-12)
    kin = cs.kinematics
    omega = kin.omega.ravel()
    lam_l = kin.reduced_frequency.ravel()
    for k, xk in enumerate(x):
        gam_l = (1 / xk**2) * (omega[STATOR] / omega) ** 2          # Eq. (12), equal omega_u
        a = cs.C + np.diag(ae.structural_coefficient(gam_l, lam_l, 0.4, 200.0, 0.005))
        np.testing.assert_allclose(a @ fr.dc[k], -w * cs.CG[:, STATOR], rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(fr.ratio_ac, np.abs(fr.ac) / np.abs(fr.isolated))


def test_dc_equals_ac_when_coupling_is_off(case):
    """With the off-diagonal C and CG set to zero the rotors are neither forced nor
    coupled: DC = AC exactly, and the rotors stay still."""
    system, exc = case
    cs = exc.coupled
    off = lambda a: np.diag(np.diag(a))                               # noqa: E731
    exc0 = dataclasses.replace(exc, coupled=dataclasses.replace(cs, C=off(cs.C), CG=off(cs.CG)))
    x = np.linspace(0.99, 1.01, 41)
    fr = forced.forced_response(system, x, excitation=exc0)
    np.testing.assert_allclose(fr.dc[:, STATOR], fr.ac, rtol=1e-12)
    np.testing.assert_allclose(fr.dc[:, [0, 2]], 0.0, atol=0)
    pk = forced.peak_ratio(system, excitation=exc0)
    assert pk["DC"] == pytest.approx(pk["AC"], rel=1e-9)


def test_peak_ratio_definition(case):
    """Peak ratio = max over the sweep of |alpha coupled| / max of |alpha isolated|."""
    system, exc = case
    pk = forced.peak_ratio(system, excitation=exc)
    x = np.linspace(0.995, 1.003, 16001)
    fr = forced.forced_response(system, x, excitation=exc)
    assert pk["AC"] == pytest.approx(np.abs(fr.ac).max() / np.abs(fr.isolated).max(), rel=1e-6)
    assert pk["DC"] == pytest.approx(np.abs(fr.dc[:, STATOR]).max() / np.abs(fr.isolated).max(), rel=1e-6)
    assert pk["DC_peak"][1] == pytest.approx(x[np.argmax(np.abs(fr.dc[:, STATOR]))], abs=1e-6)


def test_fig10_sweep_shape():
    res = forced.peak_ratio_vs_gap([0.0, 0.5, 1.0], 1.5)
    assert res["AC"].shape == res["DC"].shape == (3,)
    assert np.all(np.isfinite(res["AC"])) and np.all(res["AC"] > 0)


def test_bad_input():
    with pytest.raises(ValueError, match="harmonic"):
        forced.wake_excitation(configuration_II(), harmonic=0)
    with pytest.raises(ValueError):
        forced.forced_response(configuration_II(), [np.nan])


def test_the_forced_row_is_checked_once_at_the_door(monkeypatch):
    """forced_response and peak_ratio check the stator index once (before, forced_response
    checked it three times in this layer) and hand it inward; peak_ratio checks it even
    when the excitation is given."""
    import rowcouple.response.forced as forced_module

    system = configuration_II()
    exc = forced_module.wake_excitation(system)
    calls = []
    real = forced_module.row_index

    def counting(system, j, name="j"):
        calls.append(name)
        return real(system, j, name)

    monkeypatch.setattr(forced_module, "row_index", counting)
    forced_module.forced_response(system, [0.99, 1.0, 1.01], excitation=exc)
    assert calls.count("stator") == 1
    calls.clear()
    forced_module.peak_ratio(system, excitation=exc, dc=False)
    assert calls.count("stator") == 1
    with pytest.raises(ValueError, match="stator"):
        forced_module.peak_ratio(system, excitation=exc, stator=7)
