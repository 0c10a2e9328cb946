"""Kaji-Okazaki rotor-stator interaction noise (rowcouple.response.noise, Fig. 2 of the paper)."""

import math

import numpy as np
import pytest

from rowcouple.coupling import system as coupling
from rowcouple.isolated import interface as isolated
from rowcouple.response import noise, noise_waves
from rowcouple.flow.configurations import PAIR_ROTOR, PAIR_STATOR, kaji_okazaki_pair
from rowcouple.coupling.system import couple
from rowcouple.flow.kinematics import wave_kinematics
from rowcouple.isolated.linsub import linsub_table
from rowcouple.flow.modes import axial_wavenumbers
from rowcouple.flow.rows import RowSystem

TWO_PI = 2 * math.pi
SQRT3 = math.sqrt(3.0)


def spectral_peaks(x, values, count, pad=16):
    """Wavenumbers q of the ``count`` largest peaks of values(x) ~ sum c e^{-i q x}."""
    d = np.asarray(values) - np.mean(values)
    N = len(x)
    F = np.abs(np.fft.fft(d * np.hanning(N), pad * N))
    q = -TWO_PI * np.fft.fftfreq(pad * N, x[1] - x[0])
    peaks = [i for i in range(1, pad * N - 1) if F[i] > F[i - 1] and F[i] >= F[i + 1]]
    peaks.sort(key=lambda i: -F[i])
    return [float(q[i]) for i in peaks[:count]]


# --- kinematics of the wake harmonic ---------------------------------------------------

@pytest.mark.parametrize("mach", [0.2, 0.5, 0.8])
def test_reduced_frequency_is_2pi_chord_pi_semichord(mach):
    pair = kaji_okazaki_pair(mach, 0.5)
    rotor, stator = pair
    m_g = TWO_PI / rotor.spacing
    kin = wave_kinematics(pair, PAIR_ROTOR, 0.0, m=m_g)  # wakes: steady in the rotor frame
    omega = float(kin.omega[PAIR_STATOR])
    assert omega == pytest.approx(m_g * abs(rotor.blade_mach - stator.blade_mach), rel=1e-12)
    assert omega == pytest.approx(TWO_PI * mach, rel=1e-12)
    lam = float(kin.reduced_frequency[PAIR_STATOR])
    assert lam == pytest.approx(TWO_PI, rel=1e-12)                          # omega c / V
    assert omega * (stator.chord / 2) / stator.mach == pytest.approx(math.pi, rel=1e-12)  # the paper's pi
    assert float(kin.ibpa_deg[PAIR_STATOR]) == pytest.approx(360.0)
    assert float(kin.ibpa_reduced_deg[PAIR_STATOR]) == pytest.approx(0.0, abs=1e-9)
    assert int(kin.mode_index[PAIR_STATOR]) == 1
    assert not bool(kin.cut_on[PAIR_STATOR])  # the gust's own acoustic mode is cut off

    h = noise_waves.wake_harmonic(mach)
    assert (h.stator_frequency, h.reduced_frequency) == pytest.approx((omega, lam))
    assert h.semichord_reduced_frequency == pytest.approx(noise_waves.SEMICHORD_REDUCED_FREQUENCY)
    assert h.reduced_frequency == pytest.approx(noise_waves.REDUCED_FREQUENCY)
    assert h.rotor_frequency == 0.0 and h.stator_mode_index == 1 and not h.cut_on
    assert h.coupling_wavenumber == pytest.approx(0.0, abs=1e-12)


def test_the_interaction_mode_is_a_plane_wave_seen_alike_by_both_rows():
    pair = kaji_okazaki_pair(0.5, 0.5)
    kin = wave_kinematics(pair, PAIR_STATOR, noise_waves.REDUCED_FREQUENCY, m=noise_waves.COUPLING_WAVENUMBER)
    np.testing.assert_allclose(kin.ibpa_reduced_deg, 0.0)
    np.testing.assert_array_equal(kin.mode_index, 0)
    np.testing.assert_allclose(kin.reduced_frequency, TWO_PI, rtol=1e-12)
    assert bool(np.all(kin.cut_on))


def test_next_mode_cuts_on_at_one_over_root_3():
    M_star = noise_waves.next_mode_cut_on_mach()
    assert M_star == pytest.approx(1 / SQRT3, rel=1e-12)

    def cut_on(mach, m):  # straight from rowcouple.flow.modes, in the stator frame
        return bool(axial_wavenumbers(TWO_PI * mach, m, mach * math.cos(math.radians(30)), -mach / 2)[3])

    assert not cut_on(M_star - 1e-6, -TWO_PI) and cut_on(M_star + 1e-6, -TWO_PI)
    assert not cut_on(0.999, TWO_PI)  # m = +2 pi never propagates
    assert cut_on(0.01, 0.0)          # m = 0 always does
    # the resonances of the modes r' = -1, -2, ...: M^2 = r^2 / (r^2 + |r| + 1)
    r = np.arange(1, len(noise_waves.resonant_machs()) + 1)
    np.testing.assert_allclose(noise_waves.resonant_machs(), r / np.sqrt(r * r + r + 1), rtol=1e-12)
    assert noise_waves.resonant_machs()[0] == pytest.approx(M_star)
    assert noise_waves.is_resonant(1 / SQRT3) and noise_waves.is_resonant(2 / math.sqrt(7))
    assert not noise_waves.is_resonant(0.57)


def test_resonant_mach_is_skipped():
    rows = noise.fig2_data(machs=[1 / SQRT3, 0.3], gaps=[0.5])
    assert sorted({r["relative_mach"] for r in rows}) == [0.3, 0.5]
    with pytest.raises(ValueError, match="resonance"):
        noise.fig2_data(machs=[], gaps=[0.5], mach_for_gap_sweep=1 / SQRT3)


def test_gap_periods():
    for M in (0.3, 0.5, 0.7):
        P = noise_waves.gap_period(M)
        assert P["acoustic"] == pytest.approx(TWO_PI / (4 * math.pi * M / (1 - 0.75 * M * M)), rel=1e-12)
        assert P["vortical"] == pytest.approx(
            TWO_PI / (TWO_PI * M / (1 - SQRT3 / 2 * M) + 4 * math.pi / SQRT3), rel=1e-12)
        kin = wave_kinematics(kaji_okazaki_pair(M, 0.0), 1, TWO_PI, m=0.0)
        ku, kd, kv = (float(np.real(k)) for k in (kin.k_up, kin.k_down, kin.k_vort))
        assert P["acoustic"] == pytest.approx(TWO_PI / abs(ku - kd), rel=1e-12)
        assert P["vortical"] == pytest.approx(TWO_PI / abs(ku - kv), rel=1e-12)
    assert noise_waves.gap_period(0.5)["acoustic"] == pytest.approx(13 / 16, rel=1e-12)


def test_evanescent_attenuation_quoted_in_the_docstring():
    got = [noise_waves.evanescent_attenuation(M, 0.5, m) for M in (0.3, 0.5) for m in (TWO_PI, -TWO_PI)]
    np.testing.assert_allclose(got, [0.040, 0.056, 0.035, 0.145], atol=6e-4)
    assert noise_waves.evanescent_attenuation(0.7, 0.5, -TWO_PI) == 1.0  # propagates above 0.577


# --- the isolated stator -----------------------------------------------------------------

@pytest.mark.parametrize("mach", [0.3, 0.5, 0.7])
def test_isolated_amplitude_is_the_stators_linsub_down_wave_due_to_wake(mach):
    table = linsub_table(1.0, -30.0, mach, TWO_PI, 0.0)  # rows: ..., 'down wave'; cols: ..., 'wake'
    expected = table[4, 2]
    for gap in (0.0, 1.3):
        assert noise.downstream_amplitude(mach, gap, coupled=False) == pytest.approx(expected, rel=1e-12)
    # the coupled machinery with the stator alone returns it after the global round trip
    stator = kaji_okazaki_pair(mach, 0.7)[PAIR_STATOR]
    cs = couple(RowSystem.of(stator), 0, TWO_PI, m=0.0)
    k_down = complex(np.ravel(cs.kinematics.k_down)[0])
    local = cs.leaving_downstream[0, 1] * np.exp(1j * k_down * stator.le_x) / stator.mach**2
    assert local == pytest.approx(expected, rel=1e-12)


# --- the gap sweep -----------------------------------------------------------------------

MACH_GAP = 0.5


@pytest.fixture(scope="module")
def long_sweep():
    gaps = np.arange(0.0, 40.0, 0.02)
    amp = np.array([noise.downstream_amplitude(MACH_GAP, g) for g in gaps])
    return gaps, amp, noise.downstream_amplitude(MACH_GAP, 0.0, coupled=False)


def test_gap_sweep_reuses_the_cached_row_coefficients(monkeypatch):
    made = []

    class Counting(isolated.FlatPlateCascade):
        def __init__(self, *args, **kw):
            made.append(args)
            super().__init__(*args, **kw)

    monkeypatch.setattr(isolated, "FlatPlateCascade", Counting)
    noise.downstream_amplitude(MACH_GAP, 0.0)  # solves (or finds) the two cascades
    made.clear()
    misses = isolated.cache_info().misses
    rows = noise.fig2_data(machs=[], gaps=np.linspace(0.0, 2.0, 41))
    assert len(rows) == 82
    assert made == []
    assert isolated.cache_info().misses == misses


def test_coupled_amplitude_oscillates_about_the_isolated_one(long_sweep):
    gaps, amp, iso = long_sweep
    d = amp - iso
    u = np.abs(d) / abs(iso)
    assert 0.05 < u.max() < 0.5  # at M = 0.5 the rotor changes the sound by up to ~33 %
    # Complex mean: every coupled term is c exp(-i (p Da + q Dv) g) with p Da + q Dv >= Da > 0
    # (no combination vanishes), so the mean over [0, L) tends to the isolated value; what is
    # left is leakage, below ~ 2 max|d| / (Da L) for the slowest line.
    L = gaps[-1] + (gaps[1] - gaps[0])
    Da = TWO_PI / noise_waves.gap_period(MACH_GAP)["acoustic"]
    assert abs(np.mean(amp) - iso) < 2 * np.abs(d).max() / (Da * L)
    # Magnitude: |iso + d| = |iso| |1 + d/iso| = |iso| (1 + Re(d/iso) + O(|d/iso|^2)); the
    # first-order term averages out as above, so the mean magnitude is within the square
    # of the largest relative excursion (here 0.33^2 = 0.11; observed 0.02) of |iso|.
    assert abs(np.mean(np.abs(amp)) - abs(iso)) < u.max() ** 2 * abs(iso)
    assert np.min(np.abs(amp)) < abs(iso) < np.max(np.abs(amp))


def test_gap_spectrum_shows_the_predicted_periods(long_sweep):
    gaps, amp, _ = long_sweep
    P = noise_waves.gap_period(MACH_GAP)
    found = sorted(spectral_peaks(gaps, amp, 2))
    predicted = sorted([TWO_PI / P["acoustic"], TWO_PI / P["vortical"]])
    np.testing.assert_allclose(found, predicted, rtol=5e-3)
    # the next lines are the harmonics / combinations 2 Da, Da + Dv
    third = spectral_peaks(gaps, amp, 3)[2]
    assert min(abs(third - 2 * predicted[0]), abs(third - sum(predicted))) < 0.01 * third


# --- the Fig. 2 data ---------------------------------------------------------------------

def test_fig2_data_runs_over_the_whole_mach_sweep(fig2_table):
    machs = noise.fig2_machs()
    # fine enough for a smooth curve: 0.01 apart, 0.002 within 0.012 of the first resonances
    assert np.diff(machs).max() <= 0.01 + 1e-12 and len(machs) > 130
    for M in noise_waves.resonant_machs()[:4]:
        assert np.sum(np.abs(machs - M) <= 0.012) >= 12
    gaps = np.arange(0.0, 2.0001, 0.01)
    assert not any(noise_waves.is_resonant(M) for M in machs)
    # the session's table is paper.fig2(), the rows of noise.fig2_data() as columns
    t = fig2_table
    assert tuple(t) == ("relative_mach", "gap_over_c", "solution", "amplitude")
    assert len(t["amplitude"]) == 2 * len(machs) + 2 * len(gaps)
    assert set(t["solution"]) == {"isolated", "coupled"}
    assert np.all(np.isfinite(t["amplitude"])) and np.all(t["amplitude"] > 0.0)
    assert set(t["gap_over_c"][: 2 * len(machs)]) == {noise.DEFAULT_GAP}
    gap_part = slice(2 * len(machs), None)
    iso = set(t["amplitude"][gap_part][t["solution"][gap_part] == "isolated"])
    assert len(iso) == 1  # the isolated stator does not see the gap
    rows = noise.fig2_data(machs=machs[::40], gaps=gaps[::50])
    for r in rows:
        hit = ((t["relative_mach"] == r["relative_mach"]) & (t["gap_over_c"] == r["gap_over_c"])
               & (t["solution"] == r["solution"]))
        # (the Mach sweep at the default gap and the gap sweep may share a point)
        assert hit.any() and set(t["amplitude"][hit].tolist()) == {r["amplitude"]}


def test_fig2_numbers_quoted_in_the_docstring(fig2_table):
    table = {  # M: (isolated, g = 0.25, 0.5, 1.0)
        0.3: (0.11738, 0.13047, 0.13456, 0.10666),
        0.5: (0.13681, 0.10724, 0.16716, 0.09586),
        0.7: (0.14879, 0.14843, 0.14660, 0.14948),
        0.9: (0.13148, 0.13166, 0.13144, 0.13006),
    }
    for M, (iso, *coupled) in table.items():
        assert abs(noise.downstream_amplitude(M, 0.5, coupled=False)) == pytest.approx(iso, abs=6e-6)
        got = [abs(noise.downstream_amplitude(M, g)) for g in (0.25, 0.5, 1.0)]
        np.testing.assert_allclose(got, coupled, atol=6e-6)
        t = fig2_table
        hit = (t["solution"] == "coupled") & (t["gap_over_c"] == 0.5) & (np.abs(t["relative_mach"] - M) < 1e-9)
        assert hit.any() and np.all(np.abs(t["amplitude"][hit] - coupled[1]) <= 6e-6)


def test_bad_input():
    with pytest.raises(ValueError, match="mach"):
        noise.downstream_amplitude(1.0, 0.5)
    with pytest.raises(ValueError, match="gap"):
        noise.downstream_amplitude(0.5, -0.1)
    with pytest.raises(ValueError, match="gap"):
        noise.fig2_data(machs=[0.5], gap_for_mach_sweep=-1.0, gaps=[])


def test_downstream_modes_one_mode_is_downstream_amplitude_and_coupled_modes_add_m_minus_2pi():
    one = noise.downstream_modes(0.6, 0.5)
    assert len(one) == 1 and one[0]["m"] == 0.0
    assert abs(one[0]["amplitude"] - noise.downstream_amplitude(0.6, 0.5)) < 1e-15  # same wave, same solve
    for mach, present in ((0.5, False), (0.6, True)):
        many = noise.downstream_modes(mach, 0.5, modes=1, include_decaying=True)
        same_frequency = [w for w in many if abs(w["omega"] - many[0]["omega"]) < 1e-9]
        assert any(abs(w["m"] + 2 * np.pi) < 1e-9 for w in same_frequency) is present
        assert all(w["flux"] > 0 for w in many)  # every listed wave carries energy downstream
