"""Wave kinematics across moving rows: Eqs. (10), (11), (14), (15) and the paper's numbers."""

import math

import numpy as np
import pytest

from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair
from rowcouple.flow.kinematics import (
    reduce_ibpa_deg,
    row_frequency,
    row_reduced_frequency,
    wave_kinematics,
)
from rowcouple.flow.rows import BladeRow, RowSystem

U_ROTOR = 0.8 * math.sin(math.radians(60.0))  # |U|/a of the paper's rotors


def hand_window_deg(space_chord, stagger_deg, mach, lam):
    """r = 0 cut-on window from R_s^2 = 0 (docs/paper-notes.md, note 6), written out independently."""
    xi = math.radians(stagger_deg)
    root = math.sqrt(1.0 - (mach * math.cos(xi)) ** 2)
    scale = mach * lam * space_chord / (1.0 - mach**2)
    return (math.degrees((mach * math.sin(xi) - root) * scale),
            math.degrees((mach * math.sin(xi) + root) * scale))


# --- plain Eq. (10), (11), (15) functions ----------------------------------------

def test_row_frequency_eq10():
    assert float(row_frequency(2.0, 3.0, -0.5, 0.25)) == pytest.approx(2.0 + 3.0 * 0.75)
    # imaginary part (growth rate) carries over unchanged
    assert complex(row_frequency(2.0 - 0.1j, 3.0, -0.5, 0.25)).imag == pytest.approx(-0.1)
    np.testing.assert_allclose(row_frequency(1.0, np.array([0.0, 1.0, -2.0]), 0.0, -0.5), [1.0, 0.5, 2.0])


def test_row_reduced_frequency_eq11_matches_direct_route():
    lam_j, m, Vj, cj, Uj, Vl, cl, Ul = 1.3, 2.7, 0.8, 1.0, -0.69, 0.4, 1.2, 0.0
    omega_l = lam_j * Vj / cj + m * (Ul - Uj)  # Eq. (10)
    assert float(row_reduced_frequency(lam_j, m, Vj, cj, Uj, Vl, cl, Ul)) == pytest.approx(omega_l * cl / Vl)


def test_reduce_ibpa_eq15():
    red, r = reduce_ibpa_deg([415.4, 55.4, 180.0, -180.0, 181.0, -540.0, 360.0])
    np.testing.assert_allclose(red, [55.4, 55.4, 180.0, 180.0, -179.0, 180.0, 0.0])
    assert r.tolist() == [1, 0, 0, -1, 1, -2, 1]


# --- the paper's resonant IBPAs ----------------------------------------------------

def test_hand_window_reproduces_paper():
    lo, hi = hand_window_deg(1 / 1.4, 60.0, 0.8, 1.0)
    assert (round(lo, 1), round(hi, 1)) == (-20.3, 146.4)
    lo, hi = hand_window_deg(1 / 1.3, 0.0, 0.4, 1.0)
    assert (round(lo, 1), round(hi, 1)) == (-19.2, 19.2)


@pytest.mark.parametrize(
    "system, j, lo, hi",
    [(configuration_I(), 1, -20.3, 146.4), (configuration_II(), 1, -19.2, 19.2)],
    ids=["config-I rotor", "config-II stator"],
)
def test_cut_on_window_edges(system, j, lo, hi):
    """Cut on 0.1 deg inside the paper's rounded bounds, cut off 0.1 deg outside."""
    ibpa = np.array([lo - 0.1, lo + 0.1, 0.5 * (lo + hi), hi - 0.1, hi + 0.1])
    kin = wave_kinematics(system, j, 1.0, ibpa_deg_j=ibpa)
    expected = [False, True, True, True, False]
    assert kin.cut_on[j].tolist() == expected
    # Cut-on is frame invariant: every row agrees.
    assert all(kin.cut_on[l].tolist() == expected for l in range(len(system)))
    np.testing.assert_allclose(kin.ibpa_reduced_deg[j], ibpa)
    assert np.all(kin.mode_index[j] == 0)


def test_sign_convention_not_mirrored():
    """exp(i(wt + kx + my)), swirl +M sin(xi): window (-20.3, 146.4), not (-146.4, 20.3)."""
    kin = wave_kinematics(configuration_I(), 1, 1.0, ibpa_deg_j=[100.0, -100.0, 140.0, -140.0, 25.0, -25.0])
    assert kin.cut_on[1].tolist() == [True, False, True, False, True, False]


# --- forced response bookkeeping (configuration II) -------------------------------

def test_rotor_wake_seen_by_stator():
    system = configuration_II()
    m_g = 2 * math.pi * 1.5  # = 2 pi / s_rotor
    kin = wave_kinematics(system, 0, 0.0, m=m_g)  # the wake is steady in rotor 1's frame
    assert float(kin.omega[1]) == pytest.approx(6.53, abs=0.005)
    assert float(kin.omega[1]) == pytest.approx(m_g * U_ROTOR, rel=1e-12)
    assert float(kin.reduced_frequency[1]) == pytest.approx(16.32, abs=0.005)
    assert float(kin.ibpa_deg[1]) == pytest.approx(415.4, abs=0.05)
    assert float(kin.ibpa_reduced_deg[1]) == pytest.approx(55.4, abs=0.05)
    assert int(kin.mode_index[1]) == 1
    assert float(kin.ibpa_deg[0]) == pytest.approx(360.0)  # one wake per rotor blade
    assert not kin.cut_on.any()  # the rotor wake harmonic itself is cut off
    assert float(kin.omega_abs) == pytest.approx(m_g * U_ROTOR)


def test_scattered_mode_couples_rows_at_stator_passing_frequency():
    system = configuration_II()
    s_rotor, s_stator = 1 / 1.5, 1 / 1.3
    m_g = 2 * math.pi / s_rotor
    m_scat = m_g - 2 * math.pi / s_stator
    lam_stator = m_g * U_ROTOR * 1.0 / 0.4
    kin = wave_kinematics(system, 1, lam_stator, m=np.array([m_g, m_scat]))
    np.testing.assert_allclose(kin.omega[1], [6.5297, 6.5297], atol=1e-4)  # stator frame
    assert kin.ibpa_deg[1].tolist() == pytest.approx([415.4, 55.4], abs=0.05)
    assert kin.ibpa_reduced_deg[1].tolist() == pytest.approx([55.4, 55.4], abs=0.05)
    assert kin.mode_index[1].tolist() == [1, 0]
    assert kin.cut_on[1].tolist() == [False, True]
    stator_passing = 2 * math.pi * U_ROTOR / s_stator
    assert stator_passing == pytest.approx(5.659, abs=5e-4)
    assert kin.omega[0][1] == pytest.approx(stator_passing, rel=1e-12)
    assert kin.omega[2][1] == pytest.approx(stator_passing, rel=1e-12)
    assert kin.omega[0][0] == pytest.approx(0.0, abs=1e-12)  # the wake: steady in the rotor frame
    # the scattered mode is cut on seen from the rotors too
    assert kin.cut_on[:, 1].all()


# --- Eq. (10)/(11) consistency and frame invariance -------------------------------

SYSTEMS = [configuration_I(), configuration_I(delta=0.7), configuration_II(), kaji_okazaki_pair(0.5, 0.2)]


@pytest.mark.parametrize("system", SYSTEMS)
@pytest.mark.parametrize("j", [0, 1])
def test_frame_invariance(system, j):
    ibpa = np.linspace(-180.0, 180.0, 73)
    kin = wave_kinematics(system, j, 1.7, ibpa_deg_j=ibpa)
    m = kin.m
    n = len(system)
    assert kin.omega.shape == kin.cut_on.shape == kin.reduced_frequency.shape == (n, ibpa.size)
    assert kin.k_down.shape == kin.omega_abs.shape == (ibpa.size,)
    for l, row in enumerate(system):
        np.testing.assert_allclose(kin.omega[l] - m * row.blade_mach, kin.omega_abs, atol=1e-12)
        np.testing.assert_allclose(kin.reduced_frequency[l], kin.omega[l] * row.chord / row.mach)
        np.testing.assert_allclose(np.radians(kin.ibpa_deg[l]), m * row.spacing)
        # wavenumbers solved by hand in row l's frame: W = omega_l + M_y,l m
        mx, my = row.mach * math.cos(row.stagger), row.mach * math.sin(row.stagger)
        w = kin.omega[l] + my * m
        disc = w**2 - (1 - mx**2) * m**2
        on = disc > 0
        np.testing.assert_array_equal(kin.cut_on[l], on)
        np.testing.assert_allclose(kin.k_vort, -w / mx, atol=1e-12)
        rs = np.where(on, np.sign(w) * np.sqrt(np.abs(disc)), -1j * np.sqrt(np.abs(disc)))
        np.testing.assert_allclose(kin.k_down, (mx * w - rs) / (1 - mx**2), atol=1e-9)
        np.testing.assert_allclose(kin.k_up, (mx * w + rs) / (1 - mx**2), atol=1e-9)
    assert np.all(kin.frame_mismatch < 1e-9)
    # the given IBPA is reduced first (-180 is the same wave as 180): m = beta_red / s_j
    np.testing.assert_allclose(kin.ibpa_deg[j], reduce_ibpa_deg(ibpa)[0], atol=1e-9)
    assert kin.ibpa_deg[j][0] == pytest.approx(180.0)


def test_wavenumbers_independent_of_reference_row():
    system = configuration_I()
    kin_rotor = wave_kinematics(system, 1, 1.0, ibpa_deg_j=60.0)
    lam_stator = float(kin_rotor.reduced_frequency[0])
    kin_stator = wave_kinematics(system, 0, lam_stator, m=kin_rotor.m)
    for name in ("omega", "reduced_frequency", "ibpa_deg", "cut_on", "omega_abs", "k_down", "k_up", "k_vort"):
        np.testing.assert_allclose(getattr(kin_stator, name), getattr(kin_rotor, name), atol=1e-12)


def test_cut_off_wave_decays_away_from_source():
    # outside the window: downstream wave decays for x -> +inf, upstream one for x -> -inf
    kin = wave_kinematics(configuration_I(), 1, 1.0, ibpa_deg_j=-60.0)
    assert not kin.cut_on.any()
    assert kin.k_down.imag > 0 and kin.k_up.imag < 0


def test_broadcast_over_reduced_frequency():
    kin = wave_kinematics(configuration_II(), 1, np.array([0.5, 1.0, 2.0]), ibpa_deg_j=19.0)
    assert kin.cut_on[1].tolist() == [False, True, True]


def test_approximately_uniform_system_reports_mismatch():
    # rounded Table-1 blade Mach: accepted (1e-3 tolerance), wavenumbers agree to ~1e-3
    stator = BladeRow(1.0, 1.5, 0.0, 0.4, 0.0, le_x=-1.0, name="stator")
    rotor = BladeRow(1.0, 1.4, 60.0, 0.8, -0.693, le_x=0.1, name="rotor")
    kin = wave_kinematics(RowSystem.of(stator, rotor), 1, 1.0, ibpa_deg_j=[60.0])
    assert 0.0 < kin.frame_mismatch[0] < 1e-2


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(j=3, reduced_frequency_j=1.0, ibpa_deg_j=0.0), "^j must"),
        (dict(j=1.0, reduced_frequency_j=1.0, ibpa_deg_j=0.0), "^j must"),
        (dict(j=1, reduced_frequency_j=1.0), "exactly one"),
        (dict(j=1, reduced_frequency_j=1.0, ibpa_deg_j=0.0, m=0.0), "exactly one"),
        (dict(j=1, reduced_frequency_j=float("nan"), ibpa_deg_j=0.0), "reduced_frequency_j"),
        (dict(j=1, reduced_frequency_j=1.0, ibpa_deg_j=[0.0, float("inf")]), "ibpa_deg_j"),
        (dict(j=1, reduced_frequency_j=1.0, m=float("nan")), "^m must"),
    ],
)
def test_kinematics_input_errors(kwargs, name):
    with pytest.raises(ValueError, match=name):
        wave_kinematics(configuration_I(), **kwargs)
