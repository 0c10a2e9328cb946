r"""The coupled-mode model (couple(modes=...)), checked without trusting the wave model.

Energy flux (uniform flow, a = rho = 1)
---------------------------------------
The linearised Euler equations about a uniform stream U,
:math:`D p + \nabla\cdot\mathbf u = 0`, :math:`D\mathbf u + \nabla p = 0`,
:math:`D = \partial_t + \mathbf U\cdot\nabla`, give, multiplying by p and u and
adding, :math:`\partial_t e + \nabla\cdot\mathbf F = 0` with

.. math:: e = \tfrac12(p^2 + |\mathbf u|^2),\qquad \mathbf F = \mathbf U e + p\,\mathbf u ,

exact for *every* linear disturbance, acoustic or vortical. A rigid row at rest
in its own frame does no work there (the blade force is normal to the blade,
the fluid's normal velocity at the blade is zero), so in the row's frame the flux
that the incident acoustic wave brings is what leaves as acoustic waves, plus
what the shed vorticity carries away (:math:`U_x|G|^2/4 \ge 0` per wave), plus
what the edge singularities absorb. For one acoustic wave
:math:`p = P e^{i(\omega t + kx + my)}` the momentum equation gives
:math:`\mathbf u = -(k, m)p/\Omega`, :math:`\Omega = \omega + U_x k + U_y m`; for a
cut-on wave :math:`\Omega^2 = k^2 + m^2` and the time average is

.. math:: \langle F_x\rangle = \tfrac12|P|^2\,(U_x - k/\Omega).

Cross terms between waves of different (real) k oscillate in x and drop out of
an x-independent balance. What is checked: for a rigid row illuminated by one
cut-on acoustic wave, the acoustic flux leaving (every cut-on mode r of the
row's class, both directions) does not exceed the incident flux; the deficit is
what went into vorticity (and the edges), which is not counted. (The
Blokhintsev-Cantrell form :math:`\tfrac12|P|^2(\omega/\Omega)(U_x - k/\Omega)`,
conserved only in irrotational flow, does *not* obey this: the 60 deg rotor of
configuration I at lambda = 1, IBPA 45 deg, illuminated from downstream, sends
out 1.20 times what it receives in that measure.) In the absolute frame a
moving row's blades do work, so the balance is evaluated in the row's frame.
"""

import dataclasses
import pathlib
import sys

import numpy as np
import pytest

from rowcouple.isolated import interface as isolated
from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair
from rowcouple.coupling.system import couple
from rowcouple.flow.lattice import build_lattice
from rowcouple.flow.rows import BladeRow, RowSystem

DATA = pathlib.Path(__file__).with_name("data")


# --- one mode: today's numbers ---------------------------------------------------------

def test_one_mode_reproduces_the_stored_single_mode_numbers():
    sys.path.insert(0, str(DATA))
    try:
        import make_one_mode_reference as ref_cases
    finally:
        sys.path.pop(0)
    ref = np.load(DATA / "one_mode_reference.npz")
    seen = 0
    for key, system, kw in ref_cases.cases():
        j = kw.pop("j")
        lam = kw.pop("reduced_frequency")
        one, zero = (couple(system, j, lam, modes=modes, **kw) for modes in (None, 0))
        assert one.n_waves == zero.n_waves == 1
        for name in ("C", "CG", "incoming", "leaving_upstream", "leaving_downstream"):
            got = np.asarray(getattr(one, name))
            # modes=0 is the one-mode path itself: the same bits
            np.testing.assert_array_equal(np.asarray(getattr(zero, name)), got, err_msg=f"{key} {name}")
            # the stored numbers: they agree bit for bit on the machine that wrote them, but
            # another CPU's BLAS kernel rounds differently, and the solve amplifies that
            # rounding near a resonance (measured on an AMD EPYC with OpenBLAS' Haswell
            # kernel: 3e-15 typical, 4.9e-11 relative at the forced case of solidity 1.45)
            want = ref[f"{key}|{name}"]
            scale = max(float(np.max(np.abs(want), initial=0.0)), 1e-300)
            assert np.max(np.abs(got - want), initial=0.0) <= 1e-9 * scale, (key, name)
        seen += 1
    assert seen == len(ref.files) // 5 == 49


def test_general_branch_agrees_with_the_scalar_one_mode_branch():
    """The excitation wave's own block of the many-wave scattering equals the one-wave scattering."""
    for system, beta in ((configuration_I(), 60.0), (configuration_II(), 100.0)):
        one = couple(system, 1, 1.0, ibpa_deg=beta, include_decaying=True)
        many = couple(system, 1, 1.0, ibpa_deg=beta, modes=1, include_decaying=True)
        W = many.n_waves
        ls_in, ls_out = many.log_scale  # the many-wave rows act on scaled amplitudes
        for l in range(len(system)):
            s1, sK = one.rows[l], many.rows[l]
            d_in, d_out = np.exp(ls_in[l][:, 0]), np.exp(ls_out[l][:, 0])
            block = sK.scatter.reshape(3, W, 3, W)[:, 0, :, 0] / d_out[:, None] * d_in[None, :]
            big = np.max(np.abs(s1.scatter))  # the decaying waves' global entries reach 1e4
            np.testing.assert_allclose(block, s1.scatter, rtol=0, atol=1e-15 * big)
            np.testing.assert_allclose(sK.moment_in.reshape(3, W)[:, 0] * d_in, s1.moment_in, rtol=0, atol=1e-13)
            np.testing.assert_allclose(sK.motion.reshape(3, W)[:, 0] / d_out, s1.motion, rtol=0, atol=1e-13)
            assert sK.moment_motion == s1.moment_motion


# --- the lattice -----------------------------------------------------------------------

def test_lattice_frequency_shift_and_frame_frequency():
    """Row l keeps its own frame frequency: omega' - omega = -2 pi q U_l / s_l."""
    system = configuration_II()
    lat = build_lattice(system, 0.7, 3.0, modes=2)
    assert len(lat) == 25 and lat.generators == ((0, 2), (1,))
    rotor, stator = system[0], system[1]
    for w in lat.waves:
        q_r, q_s = w.orders
        assert w.m == pytest.approx(0.7 + 2 * np.pi * (q_r / rotor.spacing + q_s / stator.spacing))
        assert w.omega == pytest.approx(3.0 - 2 * np.pi * q_r * rotor.blade_mach / rotor.spacing)
    for row in system:
        for cls in lat.row_classes(row):
            om = lat.frame_frequency(row)[list(cls)]
            np.testing.assert_allclose(om, om[0], rtol=0, atol=1e-9)
            q = (lat.m[list(cls)] - lat.m[cls[0]]) * row.spacing / (2 * np.pi)
            np.testing.assert_allclose(q, np.round(q), atol=1e-9)
    # the stator keeps the absolute frequency: its classes are the rotor orders (5 of 5 waves)
    assert sorted(len(c) for c in lat.row_classes(stator)) == [5] * 5


def test_commensurate_pitches_merge_into_one_wave():
    a = BladeRow(chord=1.0, solidity=1.0, stagger_deg=20.0, mach=0.5, blade_mach=0.0, le_x=0.0)
    b = dataclasses.replace(a, solidity=2.0, le_x=a.te_x + 0.5)   # s_B = s_A / 2
    lat = build_lattice(RowSystem.of(a, b), 0.3, 1.0, modes=2)
    # q_A + 2 q_B covers -6..6 once each
    np.testing.assert_allclose(np.sort(lat.m), 0.3 + 2 * np.pi * np.arange(-6, 7) / a.spacing)


def test_modes_array_keeps_exactly_those_wavenumbers():
    system = configuration_II()
    kin_m0 = couple(system, 1, 1.0, ibpa_deg=60.0).kinematics.m.item()
    s_s = system[1].spacing
    want = [kin_m0, kin_m0 + 2 * np.pi / s_s, kin_m0 - 2 * np.pi / system[0].spacing]
    cs = couple(system, 1, 1.0, ibpa_deg=60.0, modes=np.array(want), include_decaying=True)
    np.testing.assert_allclose(cs.lattice.m, want, rtol=1e-12)
    with pytest.raises(ValueError, match="excitation wavenumber"):
        couple(system, 1, 1.0, ibpa_deg=60.0, modes=np.array(want[1:]))
    with pytest.raises(ValueError, match="no row scatters"):
        couple(system, 1, 1.0, ibpa_deg=60.0, modes=np.array([kin_m0, kin_m0 + 0.123]))
    with pytest.raises(ValueError, match="modes must be"):
        couple(system, 1, 1.0, ibpa_deg=60.0, modes=-1)


# --- invariances -----------------------------------------------------------------------

def _shift(system, dx):
    return RowSystem(tuple(dataclasses.replace(r, le_x=r.le_x + dx) for r in system))


@pytest.mark.parametrize("dx", [0.7, -1.3])
def test_axial_origin_does_not_matter(dx):
    system = configuration_I()
    a = couple(system, 1, 1.0, ibpa_deg=60.0, modes=2, include_decaying=True)
    b = couple(_shift(system, dx), 1, 1.0, ibpa_deg=60.0, modes=2, include_decaying=True)
    np.testing.assert_allclose(b.C, a.C, rtol=0, atol=1e-10)
    np.testing.assert_allclose(b.CG, a.CG, rtol=0, atol=1e-10)


def test_clocking_the_whole_machine_does_not_matter():
    system = configuration_II()
    a = couple(system, 1, 1.0, ibpa_deg=100.0, modes=1, include_decaying=True)
    b = couple(system, 1, 1.0, ibpa_deg=100.0, modes=1, include_decaying=True,
               tangential_offsets=[0.37, 0.37, 0.37])
    np.testing.assert_allclose(b.C, a.C, rtol=0, atol=1e-12)


def test_clocking_one_rotor_changes_the_answer_only_with_coupled_modes():
    """Relative clocking of rotor 3 against rotor 1 matters only through waves that differ by 2 pi/s_s."""
    system = configuration_II()
    clocked = [0.0, 0.0, 0.21]
    one_a = couple(system, 1, 1.0, ibpa_deg=100.0, include_decaying=True)
    one_b = couple(system, 1, 1.0, ibpa_deg=100.0, include_decaying=True, tangential_offsets=clocked)
    np.testing.assert_allclose(np.diag(one_b.C), np.diag(one_a.C), rtol=0, atol=1e-13)
    many_a = couple(system, 1, 1.0, ibpa_deg=100.0, modes=1, include_decaying=True)
    many_b = couple(system, 1, 1.0, ibpa_deg=100.0, modes=1, include_decaying=True, tangential_offsets=clocked)
    assert abs(many_b.C[1, 1] - many_a.C[1, 1]) > 1e-6


# --- convergence in K and decay with the gap ---------------------------------------------

def test_coupled_modes_converge_in_K_at_a_small_gap():
    system = configuration_I()
    C = [couple(system, 1, 1.0, ibpa_deg=60.0, modes=K, include_decaying=True).C for K in (1, 2, 3)]
    d12, d23 = np.max(np.abs(C[1] - C[0])), np.max(np.abs(C[2] - C[1]))
    assert d23 < 0.7 * d12 and d23 < 0.02


def test_decaying_contribution_falls_like_exp_of_im_k_times_gap():
    """One mode, cut off: the rotor's decaying A+ reaches the stator attenuated by exp(-|Im k+| g).

    The stator moment it adds (C_10 with minus without decaying waves) falls at
    that rate; the correction is relative order exp(-|Im k| g) (the stator
    turns the rotor's non-decaying wake into a decaying A- that the rotor sends
    back as A+), 0.9 % at g = 4, so the slope is fitted over 4 <= g <= 8 and
    holds to 0.5 %.
    """
    rotor = configuration_I()[1]
    beta = 170.0  # outside the cut-on window at lambda = 1
    gaps = np.linspace(4.0, 8.0, 9)
    diff = []
    for g in gaps:
        pair = RowSystem.of(rotor, dataclasses.replace(configuration_I()[2], le_x=rotor.te_x + g))
        dec = couple(pair, 0, 1.0, ibpa_deg=beta, include_decaying=True)
        nodec = couple(pair, 0, 1.0, ibpa_deg=beta)
        diff.append(abs(dec.C[1, 0] - nodec.C[1, 0]))
    kin = dec.kinematics
    assert not bool(np.ravel(kin.cut_on)[0])
    rate = abs(np.imag(kin.k_down).item())
    slope = -np.polyfit(gaps, np.log(diff), 1)[0]
    assert slope == pytest.approx(rate, rel=5e-3)


# --- energy -----------------------------------------------------------------------------

def _flux(P, omega, k, m, Ux, Uy):
    Om = omega + Ux * k + Uy * m
    return 0.5 * abs(P) ** 2 * np.real(Ux - k / Om)


def _acoustic_balance(row, lam, ibpa, K, incident):
    cs = couple(RowSystem.of(row), 0, lam, ibpa_deg=ibpa, modes=K)
    lat, kin, rs = cs.lattice, cs.wave_kinematics, cs.rows[0]
    W = len(lat)
    om = lat.frame_frequency(row)
    Ux, Uy = row.mach_axial, row.mach_tangential_relative   # the row's own frame
    kd, ku, on = np.ravel(kin.k_down), np.ravel(kin.k_up), np.ravel(kin.cut_on[0])
    out = rs.scatter[:, 0 if incident == "down" else W]
    f_in = abs(_flux(1.0, om[0], kd[0] if incident == "down" else ku[0], lat.m[0], Ux, Uy))
    f_out = sum(abs(_flux(out[i], om[i], kd[i], lat.m[i], Ux, Uy)) + abs(_flux(out[W + i], om[i], ku[i], lat.m[i], Ux, Uy))
                for i in range(W) if on[i])
    return f_in, f_out, int(on.sum())


@pytest.mark.parametrize("which", [0, 1])
def test_no_acoustic_wave_gains_energy_on_scattering(which):
    row = configuration_I()[which]  # unstaggered stator, 60 deg rotor
    several = 0
    for lam in (1.0, 5.0, 12.0):
        for ibpa in (-120.0, 0.0, 45.0, 150.0):
            for incident in ("down", "up"):
                f_in, f_out, n_on = _acoustic_balance(row, lam, ibpa, 3, incident)
                if f_in == 0.0:
                    continue
                assert f_out <= f_in * (1 + 1e-9), (lam, ibpa, incident, f_out / f_in)
                several += n_on > 1
    assert several > 0 or which == 0


def test_unstaggered_stator_at_zero_ibpa_is_lossless():
    """A plane wave along unstaggered plates: no load, nothing shed, all flux passes."""
    f_in, f_out, _ = _acoustic_balance(configuration_I()[0], 5.0, 0.0, 2, "down")
    assert f_out == pytest.approx(f_in, rel=1e-9)


# --- the interface ---------------------------------------------------------------------

def test_a_second_isolated_row_model_plugs_in_without_touching_the_coupling():
    class Halved(isolated.FlatPlateRowModel):
        """The flat plate with every response halved (a stand-in for another code)."""

        def respond(self, *args, **kw):
            r = super().respond(*args, **kw)
            return isolated.RowResponse(r.moment / 2, r.wake / 2, r.up / 2, r.down / 2, r.incident, r.outgoing)

        def __hash__(self):
            return 1

        def __eq__(self, other):
            return isinstance(other, Halved)

    assert isinstance(Halved(), isolated.IsolatedRowModel)
    a = couple(configuration_I(), 1, 1.0, ibpa_deg=60.0)
    b = couple(configuration_I(), 1, 1.0, ibpa_deg=60.0, model=Halved())
    np.testing.assert_allclose(b.C_isolated, a.C_isolated / 2, rtol=1e-14)
    with pytest.raises(ValueError, match="IsolatedRowModel"):
        couple(configuration_I(), 1, 1.0, ibpa_deg=60.0, model=object())


def test_negative_frame_frequency_is_the_conjugate():
    row = configuration_I()[1]
    ph = (np.radians(40.0), np.radians(40.0 - 360.0))
    pos = isolated.respond(isolated.FLAT_PLATE, row, 3.0, ph, ph)
    neg = isolated.respond(isolated.FLAT_PLATE, row, -3.0, tuple(-x for x in ph), tuple(-x for x in ph))
    np.testing.assert_array_equal(neg.up, np.conj(pos.up))
    np.testing.assert_array_equal(neg.moment, np.conj(pos.moment))


# --- the forced-response case the paper truncates ----------------------------------------

@pytest.mark.parametrize("solidity, cut_on", [(1.45, False), (1.48, False), (1.49, True), (1.5, True), (1.55, True)])
def test_stator_second_mode_cuts_on_above_rotor_solidity_1_48(solidity, cut_on):
    """m'' = m_g - 4 pi/s_s (the stator's r = -1 mode at its IBPA 55 deg) is a kept wave of
    modes=1; it propagates once the rotor solidity exceeds about 1.48, and then the stator's
    gust response sends more acoustic energy flux into it than into the paper's mode."""
    from rowcouple.response import forced
    from rowcouple.flow.modes import axial_wavenumbers

    system = configuration_II(0.5, solidity)
    exc = forced.wake_excitation(system, modes=1, include_decaying=True)
    st = system[1]
    m2 = exc.coupling_wavenumber - 2 * np.pi / st.spacing
    lat = exc.coupled.lattice
    i = int(np.argmin(np.abs(lat.m - m2) + np.abs(lat.omega - lat.omega[0])))
    assert lat.m[i] == pytest.approx(m2) and lat.omega[i] == pytest.approx(lat.omega[0])
    assert bool(np.ravel(exc.coupled.wave_kinematics.cut_on[1])[i]) is cut_on
    if cut_on:
        phases = (exc.coupling_wavenumber * st.spacing, m2 * st.spacing)
        res = isolated.respond(isolated.FLAT_PLATE, st, exc.reduced_frequency, phases[:1], phases)
        flux = []
        for q, m in enumerate((exc.coupling_wavenumber, m2)):
            kd, ku, _, _ = axial_wavenumbers(exc.frequency, m, st.mach_axial, st.mach_tangential_relative)
            flux.append(sum(abs(_flux(P, exc.frequency, k, m, st.mach_axial, st.mach_tangential_relative))
                            for k, P in ((kd, res.down[q, 1]), (ku, res.up[q, 1]))))
        assert flux[1] > 3 * flux[0]


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("solidity_b", [1.0, 2.0])
def test_two_stationary_rows_converge_at_high_order_without_overflow(solidity_b):
    """Two stators of equal stagger, s_B = s_A or s_A/2, quarter-chord gap: every lattice wave
    up to order 64 (129 or 193 waves), no overflow, Delta C = C_AA - C_A settled to 1e-6."""
    a = BladeRow(chord=1.0, solidity=1.0, stagger_deg=30.0, mach=0.5, blade_mach=0.0, le_x=0.0, name="A")
    b = dataclasses.replace(a, solidity=solidity_b, le_x=a.te_x + 0.25, name="B")
    pair = RowSystem.of(a, b)
    d = []
    for K in (32, 64):
        cs = couple(pair, 0, 1.0, ibpa_deg=40.0, modes=K, include_decaying=True)
        assert np.all(np.isfinite(cs.C))
        d.append(cs.C[0, 0] - cs.C_isolated[0])
    assert abs(d[1] - d[0]) < 1e-6


# ------------------------------------------------- rows of unequal pitch in one frame (issue 22, item 6)
def _stator_2_at_solidity_3():
    import dataclasses

    from rowcouple.flow.configurations import configuration_I
    from rowcouple.flow.rows import RowSystem

    rows = list(configuration_I())
    rows[2] = dataclasses.replace(rows[2], solidity=3.0)       # half stator 1's pitch, same frame
    return configuration_I(), RowSystem(tuple(rows))


def test_a_row_of_unequal_pitch_in_one_frame_is_driven_in_two_classes():
    equal, unequal = _stator_2_at_solidity_3()
    for system, want in ((equal, [1, 1, 1]), (unequal, [1, 1, 2])):
        cs = couple(system, 1, 1.0, ibpa_deg=90.0, modes=1)
        assert [len(cs.lattice.motion_classes(row)) for row in system] == want
    # the second class of stator 2 is the excitation's IBPA plus 180 deg, at the same frequency
    cs = couple(unequal, 1, 1.0, ibpa_deg=90.0, modes=1)
    first, second = cs.lattice.motion_classes(unequal[2])
    s2 = unequal[2].spacing
    dq = (cs.lattice.m[second[0]] - cs.lattice.m[first[0]]) * s2 / np.pi
    assert abs(dq - round(dq)) < 1e-9 and round(dq) % 2 == 1


def test_dc_roots_with_modes_refuse_to_drop_the_classes_before_the_work():
    import time

    from rowcouple.base.errors import DomainError
    from rowcouple.response import stability

    equal, unequal = _stator_2_at_solidity_3()
    match = r"modes=1: row 2 \('stator 2'\) is driven in 2 IBPA classes .*s = 0\.6667.*s = 0\.3333"
    t0 = time.perf_counter()
    for call in (lambda: stability.dc_roots(unequal, 1, 1.0, [90.0, 120.0], modes=1),
                 lambda: stability.dc_roots_many([unequal], 1, 1.0, [90.0], modes=1, include_decaying=True),
                 lambda: stability.stability_sweep(unequal, 1, 1.0, [90.0], modes=1)):
        with pytest.raises(DomainError, match=match) as caught:
            call()
        assert isinstance(caught.value, ValueError)
        assert (caught.value.parameter, caught.value.value, caught.value.limit) == ("modes", 2, 1)
    assert time.perf_counter() - t0 < 2.0      # refused before any coupling is solved
    # precomputed couplings are checked as well
    sweep = stability.coupled_sweep(unequal, 1, 1.0, [90.0], modes=1)
    with pytest.raises(DomainError, match=r"coupled modes \(21 waves\): row 2 \('stator 2'\) is driven in 2"):
        stability.dc_roots(unequal, 1, 1.0, [90.0], couplings=sweep)
    # the one-mode model and equal pitches are untouched
    assert stability.dc_roots(unequal, 1, 1.0, [90.0]).root.shape == (1, 3)
    stability.check_motion_classes(equal, 1, 1.0, [90.0], 1)
