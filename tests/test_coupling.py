r"""The n-row wave system of rowcouple.coupling.system (Eqs. (16)-(22)), checked from outside.

Where possible a check does not go through the code under test: the isolated
outputs come from the LINSUB table (:func:`rowcouple.isolated.linsub.linsub_table`), the
wave system is re-solved here with the *outgoing* waves as unknowns (coupling.py
uses the incoming ones), and gap periods come from the axial wavenumbers alone.

Energy flux used in the diagnostic at the end (uniform flow, a = rho = 1)
------------------------------------------------------------------------
For one acoustic wave :math:`p = P e^{i(\omega t + kx + my)}` in a uniform stream
:math:`\mathbf U` (absolute frame, absolute frequency ω), the linearised momentum
equation :math:`\rho(\partial_t + \mathbf U\cdot\nabla)\mathbf u = -\nabla p` gives
:math:`\mathbf u = -\mathbf k p/(\rho\Omega)` with :math:`\Omega = \omega + \mathbf U\cdot
\mathbf k` the convected frequency (:math:`\Omega^2 = a^2|\mathbf k|^2`). The
Blokhintsev-Cantrell-Hart-Myers intensity of irrotational uniform flow,
:math:`\mathbf I = (p/\rho + \mathbf U\cdot\mathbf u)(\rho\mathbf u + p\mathbf U/a^2)`,
has :math:`p/\rho + \mathbf U\cdot\mathbf u = (p/\rho)\,\omega/\Omega` and
:math:`\rho\mathbf u + p\mathbf U/a^2 = p(\mathbf U/a^2 - \mathbf k/\Omega)`; its time
average is

.. math:: I_x = \tfrac12 |P|^2/\rho\;\mathrm{Re}\big[\overline{(\omega/\Omega)}\,
          (U_x/a^2 - k_x/\Omega)\big].

Cross terms between waves of different real k oscillate in x and must vanish for
any x-independent (conserved) flux, so fluxes of the separate waves add. Every wave
of the single-m model has the same ω, so the ratio outgoing/incoming is the same in
every row's frame. A rigid row does no work in its own frame, but this form is
*not* conserved across a row: the shed vortex sheets (the Kutta condition) take
energy out of the acoustic field (or, in principle, feed it), and the wake and the
acoustic modes at the other tangential wavenumbers :math:`m + 2\pi r/s` are not
part of the single-m model. So no inequality is derived, none is asserted; the
numbers are printed (run with ``-s``) as a diagnostic. Also printed: the
"disturbance energy" flux :math:`U_x e + p u_x`, :math:`e = p^2/(2\rho a^2) +
\rho u^2/2`, which is exactly conserved by the linear equations in the fluid and
counts the convected vorticity wave (:math:`U_x\rho|G|^2/4`), but not the other
harmonics of the wake nor the leading-edge suction.
"""

import dataclasses
import math

import numpy as np
import pytest
import scipy.optimize

from rowcouple.flow.configurations import ROTOR_BLADE_MACH, configuration_I, configuration_II, kaji_okazaki_pair
from rowcouple.coupling.system import couple
from rowcouple.flow.kinematics import wave_kinematics
from rowcouple.isolated.linsub import linsub_table, resonant_ibpa_deg
from rowcouple.flow.rows import BladeRow, RowSystem

LAM = 1.0  # configuration I: rotor reduced frequency


# --- helpers ------------------------------------------------------------------------

def scalar(x):
    return complex(np.ravel(x)[0])


def wavenumbers(cs):
    """(k_down, k_up, k_vort, m) of a CoupledSystem, as Python numbers."""
    kin = cs.kinematics
    return scalar(kin.k_down), scalar(kin.k_up), scalar(kin.k_vort), float(np.ravel(kin.m)[0])


def solve_outgoing(rows, source_row=None, source=None, external=(0j, 0j, 0j)):
    """Wave system re-solved with the OUTGOING waves (A+, A-, G) of every row unknown.

    ``external`` = (A+ entering row 0 from upstream, A- entering row n-1 from
    downstream, G entering row 0). Returns (outgoing, incoming), each (n, 3).
    """
    n = len(rows)
    A = np.eye(3 * n, dtype=complex)
    b = np.zeros(3 * n, complex)

    def feeds(l):  # (unknown index or None, external value) of row l's incoming A+, A-, G
        return ((3 * (l - 1), 0j) if l > 0 else (None, external[0]),
                (3 * (l + 1) + 1, 0j) if l < n - 1 else (None, external[1]),
                (3 * (l - 1) + 2, 0j) if l > 0 else (None, external[2]))

    for l, rs in enumerate(rows):
        for o in range(3):
            for i, (idx, val) in enumerate(feeds(l)):
                if idx is None:
                    b[3 * l + o] += rs.scatter[o, i] * val
                else:
                    A[3 * l + o, idx] -= rs.scatter[o, i]
            if source_row == l:
                b[3 * l + o] += source[o]
    out = np.linalg.solve(A, b)
    inc = np.array([[out[idx] if idx is not None else val for idx, val in feeds(l)] for l in range(n)])
    return out.reshape(n, 3), inc


def independent_C(rows):
    """Influence coefficients C_kj from :func:`solve_outgoing`."""
    n = len(rows)
    C = np.zeros((n, n), complex)
    for j in range(n):
        _, inc = solve_outgoing(rows, j, rows[j].motion)
        for k in range(n):
            C[k, j] = rows[k].moment_in @ inc[k] + (rows[k].moment_motion if k == j else 0.0)
    return C


def spectral_peaks(x, values, count, pad=16):
    """Wavenumbers q > 0 of the ``count`` largest peaks of values(x) ~ sum c e^{-i q x}."""
    x = np.asarray(x)
    d = np.asarray(values) - np.mean(values)
    N = len(x)
    F = np.abs(np.fft.fft(d * np.hanning(N), pad * N))
    q = -2 * np.pi * np.fft.fftfreq(pad * N, x[1] - x[0])
    peaks = [i for i in range(1, pad * N - 1) if F[i] > F[i - 1] and F[i] >= F[i + 1]]
    peaks.sort(key=lambda i: -F[i])
    return [float(q[i]) for i in peaks[:count]]


def gap_deltas(cs):
    """Round-trip wavenumbers |k_up - k_down| and |k_up - k_vort|."""
    kd, ku, kv, _ = wavenumbers(cs)
    return abs((ku - kd).real), abs((ku - kv).real)


def move_stator(system, which, gap):
    """Configuration I with stator 2 (``"down"``) or stator 1 (``"up"``) moved to ``gap``."""
    rotor = system[1]
    if which == "down":
        return system.replace_row(2, le_x=rotor.te_x + gap)
    return system.replace_row(0, le_x=rotor.le_x - system[0].axial_extent - gap)


# --- n = 1 --------------------------------------------------------------------------

@pytest.mark.parametrize("index, ibpa", [(1, 90.0), (0, 10.0)])
def test_single_row_is_the_isolated_row(index, ibpa):
    row = configuration_I()[index]  # the rotor (le_x = 0.1) or stator 1 (le_x = -1)
    y0 = 0.3
    cs = couple(RowSystem.of(row), 0, LAM, ibpa_deg=ibpa, tangential_offsets=[y0])
    assert cs.C[0, 0] == cs.C_isolated[0] and cs.CG[0, 0] == cs.CG_isolated[0]

    # isolated outputs from the LINSUB table (moments about the LE, torsion about the LE)
    s, xi, M, za = row.spacing, row.stagger, row.mach, row.elastic_axis
    t = linsub_table(s, row.stagger_deg, M, LAM, ibpa)
    torsion = t[:, 1] - 1j * LAM * za * t[:, 0]  # pitch about z_a = pitch about LE - i lam z_a plunge
    gust = t[:, 2]
    np.testing.assert_allclose(cs.C_isolated[0], torsion[1] - za * torsion[0], rtol=1e-12)
    np.testing.assert_allclose(cs.CG_isolated[0], gust[1] - za * gust[0], rtol=1e-12)

    # local -> global: A = M^2 e^{-i(kx + m y0)} local; G = W M e^{-i(k_v x + m y0)}/(i kappa s cos xi)
    kd, ku, kv, m = wavenumbers(cs)
    x = row.le_x
    kappa = math.hypot(kv.real, m)
    for col, local in ((0, torsion), (1, gust)):
        np.testing.assert_allclose(cs.leaving_upstream[col], M**2 * np.exp(-1j * (ku * x + m * y0)) * local[3],
                                   rtol=1e-11)
        np.testing.assert_allclose(cs.leaving_downstream[0, col],
                                   M**2 * np.exp(-1j * (kd * x + m * y0)) * local[4], rtol=1e-11)
        np.testing.assert_allclose(cs.leaving_downstream[1, col],
                                   local[2] * M * np.exp(-1j * (kv * x + m * y0)) / (1j * kappa * s * math.cos(xi)),
                                   rtol=1e-11)
    assert np.all(cs.incoming == 0)


def test_independent_solve_matches_coupling():
    for ibpa in (45.0, 90.0):
        cs = couple(configuration_I(), 1, LAM, ibpa_deg=ibpa)
        np.testing.assert_allclose(independent_C(cs.rows), cs.C, rtol=0, atol=1e-13)
        for j in range(3):  # gust sources
            out, inc = solve_outgoing(cs.rows, j, cs.rows[j].gust)
            np.testing.assert_allclose(inc.T, cs.incoming[:, :, 3 + j].T, atol=1e-13)
            np.testing.assert_allclose(out[-1, [0, 2]], cs.leaving_downstream[:, 3 + j], atol=1e-13)
            np.testing.assert_allclose(out[0, 1], cs.leaving_upstream[3 + j], atol=1e-13)


# --- a neighbour of vanishing solidity ------------------------------------------------

def sparse_pair(solidity):
    ref = BladeRow(1.0, 1.0, 30.0, 0.5, 0.0, le_x=0.0, name="reference")
    sparse = BladeRow(1.0, solidity, 30.0, 0.5, 0.0, le_x=ref.te_x + 0.3, name="sparse")
    return RowSystem.of(ref, sparse)


def test_vanishing_solidity_neighbour_decouples_linearly():
    # Each blade of a sparse row scatters like an isolated aerofoil; the mode-m wave it
    # sends back is that aerofoil's field spread over one pitch s, so every reflection,
    # and thus C_00 - C_iso and C_01, is O(1/s) = O(solidity). The moment on the sparse
    # row (C_10) tends to the isolated aerofoil's response to the incident wave: O(1).
    # Low reduced frequency (0.5) keeps the 1000-chord pitch cheap.
    res = {sig: couple(sparse_pair(sig), 0, 0.5, m=0.0) for sig in (1e-2, 1e-3)}
    d = {sig: abs(cs.C[0, 0] - cs.C_isolated[0]) for sig, cs in res.items()}
    c01 = {sig: abs(cs.C[0, 1]) for sig, cs in res.items()}
    assert d[1e-3] < 1e-3 * abs(res[1e-3].C_isolated[0])
    assert d[1e-2] / d[1e-3] == pytest.approx(10.0, rel=0.05)
    assert c01[1e-2] / c01[1e-3] == pytest.approx(10.0, rel=0.05)
    assert abs(res[1e-3].C[1, 0]) > 0.1
    assert abs(res[1e-2].C[1, 0] - res[1e-3].C[1, 0]) < 0.02 * abs(res[1e-3].C[1, 0])


# --- invariances --------------------------------------------------------------------

def test_common_axial_shift_leaves_coefficients_unchanged():
    base = configuration_I()
    shifted = RowSystem(tuple(dataclasses.replace(r, le_x=r.le_x + 0.37) for r in base))
    for ibpa in (30.0, 90.0):
        a, b = couple(base, 1, LAM, ibpa_deg=ibpa), couple(shifted, 1, LAM, ibpa_deg=ibpa)
        np.testing.assert_allclose(b.C, a.C, rtol=0, atol=1e-12)
        np.testing.assert_allclose(b.CG, a.CG, rtol=0, atol=1e-12)


def test_tangential_offsets_change_only_the_relative_phase():
    # Row j's reference blade at y_j, blade n at y_j + n s_j with phase n beta = m n s_j:
    # its motion pattern is exp(i m (y - y_j)). The wave it makes carries that factor, and
    # row k's reference blade at y_k reads it at y = y_k, so
    #     C_kj(y) = C_kj(0) exp(i m (y_k - y_j))
    # (not exp(i m (y_j - y_k)): under exp(i(wt + kx + my)) the phase a row reads grows
    # with its own y and falls with the source's). C is changed by
    # the similarity D C D^-1, D = diag(exp(i m y_k)): C_jj, |C_kj|, C_kj C_jk, det C stay.
    base = configuration_I()
    y = np.array([0.13, -0.4, 0.25])
    a = couple(base, 1, LAM, ibpa_deg=90.0)
    b = couple(base, 1, LAM, ibpa_deg=90.0, tangential_offsets=y)
    m = wavenumbers(a)[3]
    phase = np.exp(1j * m * (y[:, None] - y[None, :]))
    np.testing.assert_allclose(b.C, a.C * phase, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(b.CG, a.CG * phase, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(np.diag(b.C), np.diag(a.C), rtol=1e-12)
    np.testing.assert_allclose(np.abs(b.C), np.abs(a.C), rtol=1e-12)
    np.testing.assert_allclose(b.C * b.C.T, a.C * a.C.T, rtol=1e-12)
    np.testing.assert_allclose(np.linalg.det(b.C), np.linalg.det(a.C), rtol=1e-12)
    assert np.max(np.abs(b.C - a.C)) > 0.01  # the offsets do matter off the diagonal


# --- gap periodicity ----------------------------------------------------------------
# Rotor C_11 against the position of one stator. Waves reach stator 2 from the rotor
# as A+ and G (the rotor's wake) and return as A- only; they reach stator 1 as A- and
# return as A+ and as G (stator 1 sheds vorticity when the rotor's upstream wave hits
# it, and that wake convects into the rotor). A round trip to the moved stator
# multiplies a wave by exp(-i Delta_a g) (acoustic both ways) or exp(-i Delta_v g)
# (one leg vorticity), Delta_a = |k_up - k_down|, Delta_v = |k_up - k_vort|, so on
# BOTH sides C_11(g) = F(exp(i Delta_a g), exp(i Delta_v g)): two periods upstream
# too, not only the acoustic one.

@pytest.mark.parametrize("which", ["down", "up"])
def test_gap_spectrum_shows_acoustic_and_vortical_periods(which):
    base = configuration_I()
    ibpa = 60.0  # Delta_v / Delta_a = 2.36: the two lines and their harmonics are apart
    da, dv = gap_deltas(couple(base, 1, LAM, ibpa_deg=ibpa))
    gaps = np.arange(0.0, 60.0, 0.05)
    c11 = [couple(move_stator(base, which, g), 1, LAM, ibpa_deg=ibpa).C[1, 1] for g in gaps]
    peaks = spectral_peaks(gaps, c11, 3)
    # both sides: a round trip to the moved stator multiplies by exp(-i Delta g)
    found = peaks
    assert any(abs(q - da) < 0.01 * da for q in found[:2]), (found, da, dv)
    assert any(abs(q - dv) < 0.01 * dv for q in found), (found, da, dv)


def _commensurate_ibpa():
    """Configuration-I rotor IBPA near 90 deg where Delta_v = 3 Delta_a exactly."""
    base = configuration_I()

    def f(b):
        kin = wave_kinematics(base, 1, LAM, ibpa_deg_j=b)
        ku, kd, kv = (float(np.real(np.ravel(k)[0])) for k in (kin.k_up, kin.k_down, kin.k_vort))
        return (ku - kv) - 3.0 * (ku - kd)

    return scipy.optimize.brentq(f, 75.0, 105.0, xtol=1e-13)


@pytest.mark.parametrize("which", ["down", "up"])
def test_exact_gap_periodicity_when_the_two_periods_are_commensurate(which):
    base = configuration_I()
    ibpa = _commensurate_ibpa()  # 89.58 deg
    da, dv = gap_deltas(couple(base, 1, LAM, ibpa_deg=ibpa))
    assert dv == pytest.approx(3 * da, rel=1e-12)
    period = 2 * np.pi / da  # = 3 vortical periods: the whole function repeats
    for g in (0.05, 0.4, 0.85):
        c0 = couple(move_stator(base, which, g), 1, LAM, ibpa_deg=ibpa).C[1, 1]
        c1 = couple(move_stator(base, which, g + period), 1, LAM, ibpa_deg=ibpa).C[1, 1]
        c3 = couple(move_stator(base, which, g + 3 * period), 1, LAM, ibpa_deg=ibpa).C[1, 1]
        half = couple(move_stator(base, which, g + period / 2), 1, LAM, ibpa_deg=ibpa).C[1, 1]
        assert abs(c1 - c0) < 1e-9 and abs(c3 - c0) < 1e-9
        assert abs(half - c0) > 1e-2


@pytest.mark.parametrize("which", ["down", "up"])
def test_acoustic_round_trip_alone_is_exactly_periodic(which):
    # Remove the vorticity leg at the moved stator (its G -> A- conversion downstream,
    # its A- -> G conversion upstream) in the independent solve: what is left depends on
    # the gap through exp(i Delta_a g) only and is exactly periodic. With the leg in
    # place (the real system) it is not: the upstream gap is NOT purely acoustic.
    base = configuration_I()
    ibpa = 60.0  # far from commensurate (Delta_v / Delta_a = 2.36)
    idx, (o, i) = (2, (1, 2)) if which == "down" else (0, (2, 1))
    da, _ = gap_deltas(couple(base, 1, LAM, ibpa_deg=ibpa))
    period = 2 * np.pi / da

    def c11(g, acoustic_only):
        cs = couple(move_stator(base, which, g), 1, LAM, ibpa_deg=ibpa)
        rows = list(cs.rows)
        if acoustic_only:
            scatter = rows[idx].scatter.copy()
            scatter[o, i] = 0.0
            rows[idx] = dataclasses.replace(rows[idx], scatter=scatter)
        return independent_C(rows)[1, 1], cs.C[1, 1]

    for g in (0.1, 0.6):
        a0, full0 = c11(g, True)
        a1, full1 = c11(g + period, True)
        assert abs(a1 - a0) < 1e-9
        assert abs(full1 - full0) > 0.01


# --- subresonant IBPA ---------------------------------------------------------------

@pytest.mark.parametrize("ibpa", [-60.0, 170.0])
def test_subresonant_rotor_is_isolated_but_its_wake_reaches_stator_2(ibpa):
    # Outside the rotor's cut-on window (-20.3, 146.4) deg the acoustic waves of this m
    # decay and the paper's model drops them, so nothing returns to the rotor: C_11 is
    # the isolated coefficient (AC = NC, Fig. 3). The rotor's shed wake is a vorticity
    # wave, never cut off: it convects to stator 2 and loads it (C_21 != 0), while stator 1,
    # upstream, receives nothing (C_01 = 0).
    cs = couple(configuration_I(), 1, LAM, ibpa_deg=ibpa)
    assert not np.any(cs.kinematics.cut_on)
    # Bit for bit: with only downstream-running waves the system is solved by forward
    # substitution, so the rotor's incoming waves are exactly zero.
    assert cs.C[1, 1] == cs.C_isolated[1]
    assert cs.C[0, 1] == 0
    assert abs(cs.C[2, 1]) > 0.1


# --- forced response bookkeeping (guide sec. 4) ---------------------------------------

def test_configuration_II_forced_response_mode():
    system = configuration_II()
    rotor, stator = system[0], system[1]
    m_g = 2 * np.pi / rotor.spacing  # 2 pi * 1.5
    assert m_g == pytest.approx(2 * np.pi * 1.5)
    wake = wave_kinematics(system, 0, 0.0, m=m_g)  # steady in the rotor frame
    lam_s = float(wake.reduced_frequency[1])
    assert float(wake.omega[1]) == pytest.approx(m_g * abs(ROTOR_BLADE_MACH))  # 6.53 a/c
    assert lam_s == pytest.approx(16.32, abs=5e-3)
    assert not bool(wake.cut_on[1])
    assert float(wake.ibpa_reduced_deg[1]) == pytest.approx(55.38, abs=0.01)
    assert int(wake.mode_index[1]) == 1

    m_c = m_g - 2 * np.pi / stator.spacing  # the stator's r = 0 mode at the same blade phase
    kin = wave_kinematics(system, 1, lam_s, m=m_c)
    assert float(kin.ibpa_deg[1]) == pytest.approx(55.4, abs=0.05)
    assert int(kin.mode_index[1]) == 0 and bool(np.all(kin.cut_on))
    # rotor frame: the stator-passing frequency 2 pi |U| / s_stator
    assert float(kin.omega[0]) == pytest.approx(2 * np.pi * abs(ROTOR_BLADE_MACH) / stator.spacing, rel=1e-12)

    cs = couple(system, 1, lam_s, m=m_c)
    assert np.all(np.isfinite(cs.C)) and np.all(np.isfinite(cs.CG))
    assert abs(cs.C[1, 1] - cs.C_isolated[1]) > 1e-3  # the cut-on mode does couple


# --- include_decaying, gust source, errors --------------------------------------------

def test_include_decaying():
    base = configuration_I()
    a = couple(base, 1, LAM, ibpa_deg=90.0)
    b = couple(base, 1, LAM, ibpa_deg=90.0, include_decaying=True)
    for f in ("C", "CG", "incoming", "leaving_upstream", "leaving_downstream"):
        np.testing.assert_array_equal(getattr(b, f), getattr(a, f))
    sub = couple(base, 1, LAM, ibpa_deg=-60.0, include_decaying=True)
    assert abs(sub.C[1, 1] - sub.C_isolated[1]) > 1e-3  # decaying waves couple the rows: AC != NC
    assert np.all(np.isfinite(sub.C))


def test_errors():
    rows = configuration_I().rows
    overlapping = (rows[0], dataclasses.replace(rows[1], le_x=-0.2), rows[2])
    with pytest.raises(ValueError, match="overlap"):
        couple(overlapping, 1, LAM, ibpa_deg=90.0)
    b1, b2 = resonant_ibpa_deg(rows[1].spacing, rows[1].stagger_deg, rows[1].mach, LAM)
    for edge in (b1, b2):
        with pytest.raises(ValueError, match="resonance"):
            couple(configuration_I(), 1, LAM, ibpa_deg=edge)


# --- energy: a diagnostic -----------------------------------------------------------

def _fluxes(cs, system, amplitude, kind):
    """(BCH-Myers, disturbance-energy) axial fluxes of one global wave (a = rho = 1)."""
    kd, ku, kv, m = wavenumbers(cs)
    omega = scalar(cs.kinematics.omega_abs)
    Ux, Uy = system.mach_axial, system.mach_tangential_absolute
    if kind == "G":
        e = 0.25 * Ux * abs(amplitude) ** 2
        return 0.0, e
    k = kd if kind == "+" else ku
    Om = omega + Ux * k + Uy * m
    myers = 0.5 * abs(amplitude) ** 2 * np.real(np.conj(omega / Om) * (Ux - k / Om))
    dist = 0.5 * abs(amplitude) ** 2 * np.real(Ux - k / Om)
    return float(myers), float(dist)


def energy_balance(system, j, lam, side, **kw):
    """Outgoing / incoming axial flux for a unit cut-on wave entering from ``side``."""
    cs = couple(system, j, lam, **kw)
    ext = (1.0, 0.0, 0.0) if side == "upstream" else (0.0, 1.0, 0.0)
    out, _ = solve_outgoing(cs.rows, external=ext)
    f_in = _fluxes(cs, system, 1.0, "+" if side == "upstream" else "-")
    f_up = _fluxes(cs, system, out[0, 1], "-")
    f_down = _fluxes(cs, system, out[-1, 0], "+")
    f_g = _fluxes(cs, system, out[-1, 2], "G")
    myers = (f_down[0] - f_up[0]) / abs(f_in[0])
    dist = (f_down[1] - f_up[1] + f_g[1]) / abs(f_in[1])
    return f_in[0], myers, dist


def test_energy_balance_diagnostic():
    c1 = configuration_I()
    stator, rotor = RowSystem.of(c1[0]), RowSystem.of(c1[1])

    def stator_lam(ibpa):
        return float(wave_kinematics(c1, 1, LAM, ibpa_deg_j=ibpa).reduced_frequency[0])

    cases = []
    for ibpa in (45.0, 90.0, 120.0):
        m = np.radians(ibpa) / c1[1].spacing
        cases += [
            (f"config I, rotor beta={ibpa:g}", c1, 1, LAM, "upstream", dict(ibpa_deg=ibpa)),
            (f"config I, rotor beta={ibpa:g}", c1, 1, LAM, "downstream", dict(ibpa_deg=ibpa)),
            (f"rotor alone, beta={ibpa:g}", rotor, 0, LAM, "upstream", dict(ibpa_deg=ibpa)),
            (f"stator alone, same m", stator, 0, stator_lam(ibpa), "upstream", dict(m=m)),
        ]
    for M in (0.3, 0.5):
        pair = kaji_okazaki_pair(M, 0.5)
        cases += [(f"Kaji-Okazaki M={M:g} g=0.5, m=0", pair, 1, 2 * np.pi, s, dict(m=0.0))
                  for s in ("upstream", "downstream")]
    print("\nenergy balance (outgoing / incoming axial flux)")
    print(f"{'case':36s} {'from':10s} {'I_in':>8s} {'Myers':>8s} {'dist+G':>8s}")
    for name, system, j, lam, side, kw in cases:
        f_in, myers, dist = energy_balance(system, j, lam, side, **kw)
        print(f"{name:36s} {side:10s} {f_in:8.4f} {myers:8.4f} {dist:8.4f}")
        assert np.isfinite(myers) and np.isfinite(dist) and myers > 0.0

    # Exact references. A plane wave (m = 0) runs parallel to unstaggered plates: they do
    # not load, nothing is scattered, the balance is 1. A sparse row is nearly transparent.
    _, myers, dist = energy_balance(stator, 0, 1.0, "upstream", ibpa_deg=0.0)
    assert myers == pytest.approx(1.0, abs=1e-12) and dist == pytest.approx(1.0, abs=1e-12)
    sparse = RowSystem.of(sparse_pair(1e-3)[1])
    _, myers, _ = energy_balance(sparse, 0, 0.5, "upstream", m=0.0)
    assert myers == pytest.approx(1.0, abs=1e-3)


def test_energy_ratio_is_the_same_in_the_rows_own_frame():
    # The diagnostic above works in global (absolute-frame) amplitudes. Redo the isolated
    # rotor in its own frame and normalisation, straight from the cascade (lengths in c,
    # speeds in V, so a = 1/M, mean flow (cos xi, sin xi), frequency lam): the ratio
    # must agree, since every wave is multiplied by the same omega_row/omega_abs and the
    # amplitude conversions of coupling.py are common to all acoustic waves of one row.
    from rowcouple.isolated.cascade import FlatPlateCascade

    row = configuration_I()[1]
    for ibpa in (45.0, 90.0):
        cas = FlatPlateCascade(row.spacing, row.stagger_deg, row.mach, LAM, ibpa)
        mode = cas.mode(0)
        Ux, Uy, a = math.cos(row.stagger), math.sin(row.stagger), 1.0 / row.mach

        def flux(p, k):
            Om = LAM + Ux * k + Uy * mode["m"]
            return 0.5 * abs(p) ** 2 * np.real(np.conj(LAM / Om) * (Ux / a**2 - k / Om))

        resp = cas.response("acoustic_down")
        kd, ku = mode["down"]["k"], mode["up"]["k"]
        local = (flux(1 + resp.acoustic("down"), kd) - flux(resp.acoustic("up"), ku)) / flux(1.0, kd)
        _, myers, _ = energy_balance(RowSystem.of(row), 0, LAM, "upstream", ibpa_deg=ibpa)
        assert myers == pytest.approx(local, rel=1e-10)
