r"""The notebooks' exercises: a hint each, and a check that never shows the answer.

Each exercise of the notebooks has a checker here (:func:`check_exercise`). The
checker computes the reference itself with the package, so the student notebook
holds neither the solution nor the reference computation. A hint gives the idea,
not the call; a failed check says what kind of error it is (units, sign, magnitude,
shape, :mod:`rowcouple.teaching.feedback`) and never prints the reference.
"""

from __future__ import annotations

import numpy as np

from rowcouple.flow.configurations import (II_ROTOR_1, II_ROTOR_3, II_STATOR, I_ROTOR, I_STATOR_1,
    I_STATOR_2, PAIR_STATOR, configuration_I, configuration_II, kaji_okazaki_pair)
from rowcouple.flow.kinematics import wave_kinematics
from rowcouple.coupling.system import couple
from rowcouple.isolated.linsub import linsub_table, resonant_ibpa_deg
from rowcouple.response.forced import forced_response, peak_ratio, single_row_peak, wake_excitation
from rowcouple.response.stability import dc_roots, stability_sweep
from rowcouple.flow.modes import acoustic_discriminant

from rowcouple.response import forced, noise, noise_waves

from .feedback import diagnose

__all__ = ["check_exercise", "exercise_keys", "exercise_hint", "check_scan_row", "check_trailing_edge_phases"]

# No public function returns an answer: the references are private (_reference), for
# the package's own tests; the worked solutions are in docs/solutions/. Every exercise
# asks about a case that no cell of its notebook computes (tests/test_notebook_exercises.py).

class _Exercise:
    def __init__(self, hint, reference, names, rtol=1e-6, atol=1e-12, kind="number", done=""):
        self.hint, self.reference, self.names = hint, reference, names
        self.rtol, self.atol, self.kind, self.done = rtol, atol, kind, done


_EXERCISES: dict = {}


def _exercise(key, hint, names, rtol=1e-6, atol=1e-12, kind="number", done=""):
    def deco(fn):
        _EXERCISES[key] = _Exercise(hint, fn, names, rtol, atol, kind, done)
        return fn
    return deco


def exercise_keys():
    """Keys ``"NN.k"`` (notebook, exercise) of every checked exercise."""
    return sorted(_EXERCISES)


def exercise_hint(key):
    return _EXERCISES[key].hint


def _reference(key):
    """The reference answer(s), as a tuple (private: for the package's tests only)."""
    ex = _EXERCISES[key]
    ref = ex.reference()
    return ref if len(ex.names) > 1 else (ref,)


def _compare(ex, name, value, ref):
    if ex.kind == "set":
        try:
            got = set(value) if not isinstance(value, (int, float, complex)) else None
        except TypeError:
            got = None
        if got is None:
            return f"{name}: a set (or list) is expected"
        got = {tuple(v) if isinstance(v, (list, tuple)) else v for v in got}
        want = set(ref)
        if got == want:
            return None
        if len(got) != len(want):
            return f"{name}: {len(got)} entries given, {'more' if len(want) > len(got) else 'fewer'} expected"
        return f"{name}: right number of entries, but {len(got - want)} of them are wrong"
    if ex.kind == "angle":
        try:
            d = float(np.angle(np.exp(1j * (float(value) - float(ref)))))
        except (TypeError, ValueError):
            return f"{name}: an angle in radians is expected"
        if abs(d) <= ex.atol:
            return None
        if abs(float(np.angle(np.exp(1j * (float(value) + float(ref)))))) <= ex.atol:
            return f"{name}: the sign is wrong"
        if abs(float(value) - np.degrees(float(ref))) < 1e-3 * abs(np.degrees(float(ref))) + 1e-9:
            return f"{name}: degrees were given, radians are expected"
        return f"{name}: wrong: check which factor exp(+-i m y) carries the shift"
    if ex.kind == "list":
        try:
            got = sorted(int(v) for v in value)
        except (TypeError, ValueError):
            return f"{name}: a list of integers is expected"
        want = sorted(ref)
        if got == want:
            return None
        missing, extra = len(set(want) - set(got)), len(set(got) - set(want))
        return (f"{name}: {missing} value(s) missing and {extra} wrong: check the sign convention "
                f"of the mode index and the cut-on test")
    msg = diagnose(value, ref, rtol=ex.rtol, atol=ex.atol)
    return None if msg == "correct" else f"{name}: {msg}"


def check_exercise(key, *answers):
    """Check a notebook exercise; print a hint, what is wrong, or that it is right.

    Returns True when every answer matches. Never prints the reference while the
    answer is wrong, and never raises for a wrong answer (the notebook runs on).
    """
    ex = _EXERCISES[key]
    if len(answers) != len(ex.names):
        raise TypeError(f"exercise {key} takes {len(ex.names)} answer(s): {', '.join(ex.names)}")
    if any(a is None or a is Ellipsis for a in answers):
        print(f"Not answered yet. Hint: {ex.hint}")
        return False
    refs = _reference(key)
    for name, value, ref in zip(ex.names, answers, refs):
        if ex.kind in ("number", "pair") and isinstance(ref, tuple):
            msg = diagnose(np.asarray(value, dtype=complex) if np.ndim(value) else value, np.asarray(ref),
                           rtol=ex.rtol, atol=ex.atol) if np.shape(value) == np.shape(ref) else \
                f"two values are expected, in the order given in the exercise"
            msg = None if msg == "correct" else f"{name}: {msg}"
        else:
            msg = _compare(ex, name, value, ref)
        if msg:
            print(f"Not yet. {msg}.")
            return False
    print("Correct." + (f" {ex.done}" if ex.done else ""))
    return True


def _ae():
    from rowcouple.response import structure
    return structure


def _eig():
    from rowcouple.response import eigenproblem
    return eigenproblem


@_exercise("01.1", "the root is neutral when the growth rate Im(C)/(2P) is exactly balanced by the "
           "structural damping; Section 10 gives the exact balance, including Re(C).", ["g_neutral"], rtol=1e-4,
           done="The row sits on the neutral line: aerodynamic work per cycle equals the structural loss.")
def _ex_01_1():
    C, P = -1.1 + 0.05j, float(_ae().inertia_parameter(1.0, 0.4, 200.0))
    return C.imag / (2 * (P + C.real))


@_exercise("01.2", "P grows in proportion to the mass ratio, and to first order the growth rate is "
           "Im(C)/(2P) - g.", ["mass_ratio_factor"], rtol=1e-2,
           done="The aerodynamic damping scales with 1/mu: heavy blades feel the air less.")
def _ex_01_2():
    re = [complex(_eig().aerodynamic_coupling_roots(0.05j, 1.0, 0.4, m, 0.0).root).real for m in (200.0, 400.0)]
    return re[1] / re[0]


@_exercise("01.3", "insert omega_uj^2/omega_uj^2 and omega_j^2/omega_j^2 into gamma_l = omega_ul^2/omega_l^2; "
           "all three factors are squared ratios.", ["gamma_l"], rtol=1e-9)
def _ex_01_3():
    return complex(_ae().row_gammas(0.98 + 0.01j, [0.5 - 0.01j], [1.2])[0])


# the synthetic three-row case of notebook 01, Section 11
_SYN_D = np.array([1.90, 0.0, 1.90])
_SYN_LAM = 1.0 * (0.8 / np.array([0.4, 0.8, 0.4])) * (1 + _SYN_D)
_SYN_C = np.array([-1.5 - 0.5j, -1.1 + 0.08j, -0.8 - 0.9j])
_SYN_OFF = np.array([[0.0, 0.04 + 0.02j, 0.01 - 0.01j],
                     [0.03 - 0.02j, 0.0, 0.02 + 0.03j],
                     [0.01 + 0.01j, 0.05 - 0.01j, 0.0]])


@_exercise("01.4", "the determinant changes through products of off-diagonal entries; compare the shift "
           "of the rotor's root for the two values of the factor on a log scale.", ["coupling_exponent"],
           rtol=0.0, atol=0.1, done="The shift is of second order in the coupling.")
def _ex_01_4():
    eig = _eig()
    kw = dict(radius_of_gyration=0.4, mass_ratio=200.0, damping=0.005, reference_row=1, frequency_shift=_SYN_D)
    base = next(rt.root for rt in eig.dynamic_coupling_roots(np.diag(_SYN_C), _SYN_LAM, **kw) if rt.dominant_row == 1)

    def shift(eps):
        roots = eig.dynamic_coupling_roots(np.diag(_SYN_C) + eps * _SYN_OFF, _SYN_LAM, **kw)
        return abs(next(rt.root for rt in roots if rt.dominant_row == 1) - base)
    return float(np.log(shift(0.5) / shift(0.25)) / np.log(2.0))


@_exercise("02.1", "replacing m by -m in the dispersion relation reflects the window about beta = 0: "
           "what happens to the lower and the upper end? The window at reduced frequency 0.7 follows from "
           "Eq. (14) as in Section 5.", ["mirrored_window"], rtol=0.0, atol=0.051,
           kind="pair", done="A sign convention becomes a physical statement once numbers are compared.")
def _ex_02_1():
    b1, b2 = resonant_ibpa_deg(1 / 1.4, 60.0, 0.8, 0.7)
    return (round(-b2, 1), round(-b1, 1))


@_exercise("02.2", "both ends of the window are proportional to the reduced frequency: scale the window "
           "you know at reduced frequency 1.", ["lam_onset"], rtol=5e-3,
           done="Far below the forcing frequency 16.32: at forced response the coupling mode propagates.")
def _ex_02_2():
    return 55.4 / resonant_ibpa_deg(1 / 1.3, 0.0, 0.4, 1.0)[1]


@_exercise("02.3", "the rotor's frequency is its reduced frequency times V/c; the wave keeps m = beta/s_rotor "
           "and Eq. (10) shifts the frequency by m times the difference of frame speeds; the stator's blade "
           "phase is m s_stator.", ["omega_stator_1", "ibpa_stator_1"], rtol=1e-3)
def _ex_02_3():
    k = wave_kinematics(configuration_I(), I_ROTOR, 1.2, ibpa_deg_j=45.0)
    return (float(np.ravel(k.omega[I_STATOR_1])[0]), float(np.ravel(k.ibpa_deg[I_STATOR_1])[0]))


@_exercise("02.4", "the frequency doubles and so does the width of the cut-on window; list the blade phases "
           "of the modes 2 m_g - 2 pi r'/s_stator and keep those inside the window.", ["cut_on_r_prime"],
           kind="list", done="Several propagating modes, where the paper's model keeps one.")
def _ex_02_4():
    sysII = configuration_II()
    rotor, stator = sysII[II_ROTOR_1], sysII[II_STATOR]
    m_g = 2 * np.pi / rotor.spacing
    lam_s = m_g * abs(rotor.blade_mach - stator.blade_mach) * stator.chord / stator.relative_speed
    rp = np.arange(-3, 9)
    kin = wave_kinematics(sysII, II_STATOR, 2 * lam_s, m=2 * m_g - 2 * np.pi * rp / stator.spacing)
    return [int(v) for v in rp[np.ravel(kin.cut_on[II_STATOR])]]


@_exercise("03.1", "R_s^2 = 0 is a quadratic in m; solve it, then multiply by s to get beta, and convert to "
           "degrees.", ["my_window"], rtol=1e-5, kind="pair",
           done="Just inside the window the r = 0 mode propagates, just outside it decays.")
def _ex_03_1():
    return tuple(resonant_ibpa_deg(1 / 1.2, 45.0, 0.7, 1.0))


@_exercise("03.2", "at zero frequency the pitch upwash equals the plunge upwash and the shed wake vanishes; "
           "the table is continuous, so the difference is of the order of the reduced frequency.",
           ["steady_gap"], rtol=0.1,
           done="The table is continuous at zero frequency; torsion equals bending and the wake vanishes there.")
def _ex_03_2():
    g = (1 / 1.4, 60.0, 0.8)
    T0, T1 = linsub_table(*g, 0.0, 90.0), linsub_table(*g, 1e-3, 90.0)
    return float(np.max(np.abs(T1[:3, :3] - T0[:3, :3])) / np.max(np.abs(T0[:3, :3])))


@_exercise("03.3", "in the dense limit the flow leaves along the plates, so the row turns it fully: "
           "what does momentum say about the force per unit tangential length, and so per blade?",
           ["dense_lift"], rtol=1e-5, done="A full turning: the lift per blade tends to -s/c.")
def _ex_03_3():
    from rowcouple.isolated.cascade import FlatPlateCascade
    return complex(FlatPlateCascade(0.05, 0.0, 0.0, 0.0, 0.0).response("plunge").lift)


def _rotor_stator_120():
    import dataclasses as _dc
    from rowcouple.flow.rows import RowSystem
    sysI = configuration_I()
    rotor, stator_2 = sysI[I_ROTOR], sysI[I_STATOR_2]
    pair = RowSystem.of(rotor, _dc.replace(stator_2, le_x=rotor.te_x + 0.9))
    k = wave_kinematics(pair, 0, 1.0, ibpa_deg_j=120.0)
    return tuple(float(np.real(np.ravel(v)[0])) for v in (k.k_down, k.k_up, k.k_vort))


@_exercise("04.1", "a round trip to the other row and back multiplies by exp(i (k_out - k_back) g): the "
           "period is one full turn of that phase.", ["gap_periods"], rtol=1e-3, kind="pair",
           done="The Fourier analysis of Section 6.2 finds both periods.")
def _ex_04_1():
    kd, ku, kv = _rotor_stator_120()
    return (2 * np.pi / abs(ku - kd), 2 * np.pi / abs(ku - kv))


@_exercise("04.2", "below resonance only the vorticity wave is kept, and it is carried downstream: row k "
           "feels row j's motion only if a wave can get from j to k.", ["zero_entries"], kind="set",
           done="C_31 is not zero: stator 1's wake passes through the rotor and reaches stator 2.")
def _ex_04_2():
    C = couple(configuration_I(), I_ROTOR, 1.0, ibpa_deg=-60.0).C
    return {(k + 1, j + 1) for k in range(3) for j in range(3) if C[k, j] == 0}


@_exercise("04.3", "a tangential shift y of a row multiplies what it receives and what it sends by "
           "exp(+-i m y), with m = beta_2 / s_rotor.", ["clock_factors"], rtol=1e-6, kind="pair",
           done="The two factors are inverse to each other; a row's own coefficient is unchanged.")
def _ex_04_3():
    base = couple(configuration_I(), I_ROTOR, 1.0, ibpa_deg=90.0)
    moved = couple(configuration_I(), I_ROTOR, 1.0, ibpa_deg=90.0, tangential_offsets=[0.0, 0.0, 0.25])
    r, s2 = I_ROTOR, I_STATOR_2
    return (complex(moved.C[s2, r] / base.C[s2, r]), complex(moved.C[r, s2] / base.C[r, s2]))


@_exercise("05.1", "the stator's frequency doubles with the harmonic; generalise the discriminant of "
           "Section 3 to the new frequency and keep the modes where it is positive.", ["cut_on_second"],
           kind="list", done="At the second harmonic the pair already exchanges more than one propagating mode.")
def _ex_05_1():
    st = kaji_okazaki_pair(0.5, 0.5)[PAIR_STATOR]
    rp = np.arange(-6, 7)
    R2 = acoustic_discriminant(2 * 2 * np.pi * 0.5, 2 * np.pi * rp, st.mach_axial, st.mach_tangential_relative)
    return [int(v) for v in rp[R2 > 0]]


@_exercise("05.2", "the period is 2 pi over the difference of the two acoustic axial wavenumbers of the "
           "plane wave; Section 4 gives both in closed form.", ["L_a_045"], rtol=1e-3,
           done="The frequency grows with M while the upstream wave slows, so the wavelengths shrink.")
def _ex_05_2():
    return noise_waves.gap_period(0.45)["acoustic"]


@_exercise("05.3", "set the discriminant of the mode, at twice the frequency, to zero and solve for the "
           "Mach number (one unknown, one equation).", ["M_r3_second"], rtol=1e-4,
           done="Every harmonic has its own ladder of resonances.")
def _ex_05_3():
    import scipy.optimize

    def R2(M):
        st = kaji_okazaki_pair(M, 0.5)[PAIR_STATOR]
        return float(acoustic_discriminant(4 * np.pi * M, -6 * np.pi, st.mach_axial, st.mach_tangential_relative))
    return float(scipy.optimize.brentq(R2, 0.6, 0.75, xtol=1e-12))


@_exercise("10.1", "step the solidity slider through its values and watch the rightmost AC root and the "
           "dashed lines of the cut-on window.", ["flutter_solidity", "flutter_beta"], rtol=1e-9,
           done="That IBPA sits just inside the window's upper end: a root next to a resonance.")
def _ex_10_1():
    from rowcouple.pictures.widgets import root_locus_data
    worst = max((root_locus_data("I", 0.1, s, 0.8, "AC").least_stable()[::-1] + (s,)
                 for s in np.round(np.arange(1.2, 1.6001, 0.05), 2)), key=lambda t: t[1].real)
    return (float(worst[2]), float(worst[0]))


@_exercise("10.2", "read the AC peak response ratio off the forced-response explorer at each end of the "
           "gap range and subtract.", ["ratio_change"], rtol=0.0, atol=2e-4,
           done="Compare the size of the change with the spread of the paper's Fig. 10.")
def _ex_10_2():
    r = [float(peak_ratio(configuration_II(upstream_gap=g))["AC"]) for g in (0.0, 1.0)]
    return r[1] - r[0]


# notebooks 06-09 ------------------------------------------------------------------
@_exercise("06.1", "only C changes between NC and AC, and to first order the real part of the root is "
           "Im(C)/(2P) - g: the shift follows from the change of Im(C) alone.", ["my_shift_60"], rtol=0.05,
           done="The first-order formula drops the change of Re(C), which shifts the frequency and, at "
                "second order, the damping.")
def _ex_06_1():
    cs = couple(configuration_I(), I_ROTOR, 1.0, ibpa_deg=60.0)
    rotor = configuration_I()[I_ROTOR]
    P2 = float(_ae().inertia_parameter(1.0, rotor.radius_of_gyration, rotor.mass_ratio))
    return float((cs.C[I_ROTOR, I_ROTOR] - cs.C_isolated[I_ROTOR]).imag / (2 * P2))


@_exercise("06.2", "a stator vibrating at its own natural frequency is seen by the rotor shifted by Eq. (10); "
           "the ratio is one over one plus the relative frequency shift d_l.", ["my_stator_ratio_45"],
           rtol=0.0, atol=2e-3, done="A faster rotor raises d_l, so the stator group moves down.")
def _ex_06_2():
    rotor = configuration_I()[I_ROTOR]
    m45 = np.radians(45.0) / rotor.spacing
    return float(1.0 / (1.0 + m45 * (0.0 - rotor.blade_mach) / (1.0 * rotor.relative_speed)))


@_exercise("06.3", "solve the AC problem of the faster rotor over the 15 deg grid and take the root with "
           "the largest real part.", ["my_flutter_re"], rtol=1e-3,
           done="The cut-on window has widened: the coupling that stabilises at M = 0.8 "
                "destabilises here.")
def _ex_06_3():
    from rowcouple.pictures.widgets import root_locus_data
    return float(root_locus_data("I", 0.1, 1.4, 0.85, "AC").least_stable()[0].real)


@_exercise("07.1", "the rotors' frame frequency is the stator's plus m times the difference of frame speeds "
           "(Eq. (10)); set it to zero and convert m to the stator's blade phase.", ["beta_frozen"], rtol=1e-3,
           done="Both the frozen-pattern IBPA and the window grow in proportion to the frequency.")
def _ex_07_1():
    system = configuration_II()
    rotor, stator = system[II_ROTOR_1], system[II_STATOR]
    omega_s = 2.0 * stator.relative_speed / stator.chord
    m = -omega_s / (rotor.blade_mach - stator.blade_mach)
    return float(np.degrees(m * stator.spacing))


@_exercise("07.2", "the aerodynamic coefficients do not change with the rotors' natural frequency, only "
           "their structural terms do; solve the DC problem at 15 deg and pick the stator-dominated root.",
           ["stator_re_detuned"], rtol=0.0, atol=2e-4, done="Detuning helps the stator, not the rotors.")
def _ex_07_2():
    detuned = (configuration_II().replace_row(II_ROTOR_1, natural_frequency_ratio=1.5)
               .replace_row(II_ROTOR_3, natural_frequency_ratio=1.5))
    res = dc_roots(detuned, II_STATOR, 1.0, [15.0])
    st = np.asarray(res.root[0])[np.asarray(res.dominant_row[0]) == II_STATOR]
    return float(st[0].real)


@_exercise("07.3", "only rows at negative frame frequency can change, and the damping does not change the "
           "aerodynamic coefficients; match every root of one solution to the nearest root of the other, "
           "IBPA by IBPA, and take the largest distance.", ["formal_shift_g01"],
           rtol=0.05, done="The shift is about 2g: the sign flips the structural damping term.")
def _ex_07_3():
    from rowcouple.paper import data as paper
    system = configuration_II()
    for row in range(len(system)):
        system = system.replace_row(row, damping=0.01)
    sweep = stability_sweep(system, II_STATOR, paper.LAMBDA, paper.FIG7_BETAS)
    beta, dc = sweep["NC"].beta_deg, sweep["DC"]
    formal = dc_roots(system, II_STATOR, paper.LAMBDA, beta, couplings=sweep["couplings"], hysteresis="formal")
    return float(max(np.min(np.abs(np.asarray(formal.root[k])[:, None] - np.asarray(dc.root[k])[None, :]),
                            axis=1).max() for k in range(len(beta))))


def _stator_II():
    system = configuration_II()
    exc = wake_excitation(system)
    return system, exc


@_exercise("08.1", "away from resonance the structure dominates the response, so the ratio is set by the "
           "gust coefficients alone (Section 6).", ["far_ratio_140"], rtol=0.0, atol=1e-3,
           done="The gust coefficient alone sets the ratio far from resonance.")
def _ex_08_1():
    return float(forced_response(configuration_II(0.5, 1.40), [0.3]).ratio_ac[0])


@_exercise("08.2", "the peak of a single-row response depends on Im(C) through the aerodynamic damping; "
           "find the shift of Im(C_22) that makes the peak ratio 1.45 (one unknown, one equation).",
           ["delta_im_c"], rtol=0.01,
           done="The reflections would have to make the stator aerodynamically unstable.")
def _ex_08_2():
    import scipy.optimize
    system, exc = _stator_II()
    j = II_STATOR
    cs, st = exc.coupled, system[j]
    args = (exc.reduced_frequency, st.radius_of_gyration, st.mass_ratio, st.damping)
    nc_peak = single_row_peak(cs.C_isolated[j], cs.CG_isolated[j], *args)[0]
    f = lambda d: single_row_peak(cs.C[j, j] + 1j * d, cs.CG[j, j], *args)[0] / nc_peak - 1.45
    grid = np.linspace(0.0, 20.0, 401)
    vals = np.array([f(d) for d in grid])
    k = int(np.flatnonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0])
    return float(scipy.optimize.brentq(f, grid[k], grid[k + 1], xtol=1e-10))


@_exercise("08.3", "less structural damping makes the aerodynamic damping count for more; here the rigid "
           "rotors add aerodynamic damping.", ["peak_ratio_low_g"], rtol=0.0, atol=1e-3,
           done="Further from the paper's 1.45 than with g = 0.005.")
def _ex_08_3():
    return float(peak_ratio(configuration_II().replace_row(II_STATOR, damping=0.001))["AC"])


def _k_down_rotor_I(beta):
    return complex(np.ravel(wave_kinematics(configuration_I(), I_ROTOR, 1.0, ibpa_deg_j=beta).k_down)[0])


@_exercise("09.1", "a cut-off wave decays as exp(-|Im k| g); set that to 0.1 and solve for g.",
           ["gap_10_percent"], rtol=1e-3, done="About twice the downstream gap of configuration I.")
def _ex_09_1():
    return float(np.log(10.0) / abs(_k_down_rotor_I(170.0).imag))


@_exercise("09.2", "the surviving fraction exp(-0.9 |Im k(beta)|) falls from 1 at the resonance as beta "
           "grows: find where it equals one half (one equation in one unknown).", ["beta_half"],
           rtol=0.0, atol=0.05, done="Close to a resonance the decaying pair reaches the neighbours almost "
                                     "undiminished.")
def _ex_09_2():
    import scipy.optimize
    upper = resonant_ibpa_deg(1 / 1.4, 60.0, 0.8, 1.0)[1]
    f = lambda b: float(np.exp(-0.9 * abs(_k_down_rotor_I(b).imag))) - 0.5
    return float(scipy.optimize.brentq(f, upper + 1e-6, 180.0, xtol=1e-10))


@_exercise("09.3", "a wave arriving at a row is read with exp(+i m y) of that row, and a wave leaving a row "
           "is written with exp(-i m y) of that row: which of the two factors carries stator 1's shift?",
           ["clocking_phase"], kind="angle", atol=1e-6,
           done="C_22 collects the phase once on the way out and once, reversed, on the way back.")
def _ex_09_3():
    base = couple(configuration_I(), I_ROTOR, 1.0, ibpa_deg=90.0)
    shifted = couple(configuration_I(), I_ROTOR, 1.0, ibpa_deg=90.0, tangential_offsets=[0.25, 0.0, 0.0])
    return float(np.angle(shifted.C[I_STATOR_1, I_ROTOR] / base.C[I_STATOR_1, I_ROTOR]))


@_exercise("09.4", "to first order the neutral line is Im(C) = 2g(P + Re C); for the exact value solve "
           "Re(root) = 0 for Im(C) with Re(C) held.", ["im_c_neutral"], rtol=0.0, atol=2e-3)
def _ex_09_4():
    import scipy.optimize
    rotor = configuration_I()[I_ROTOR]
    c22 = couple(configuration_I(), I_ROTOR, 1.0, ibpa_deg=90.0).C[I_ROTOR, I_ROTOR]
    ae, eig = _ae(), _eig()
    root = lambda x: complex(ae.eigen_root(eig.single_row_gamma(c22.real + 1j * x, 1.0, rotor.radius_of_gyration,
                                                                rotor.mass_ratio, rotor.damping))).real
    return float(scipy.optimize.brentq(root, -1.0, 1.0, xtol=1e-12))


@_exercise("13.1", "both coefficients are those of a single aerofoil in the same stream: they depend on the "
           "Mach number and the reduced frequency only.", ["my_singularity"], rtol=1e-6, kind="pair")
def _ex_13_1():
    B = np.sqrt(1 - 0.6**2)
    return (B / (2 * np.pi), 3.0 / (2 * np.pi * B))


@_exercise("13.2", "evaluate the cascade factor first, then the lift relative to the inlet flow.",
           ["weinig_lift_08"], rtol=1e-6, done="Between the isolated aerofoil and the full turning -s.")
def _ex_13_2():
    q = (1.6 / np.pi) * np.tanh(np.pi / 1.6)
    return float(-np.pi * q / (1 + np.pi * q / 1.6))


@_exercise("12.1", "keep one scattering order and the decaying waves, and compute the peak ratio at that gap "
           "alone.", ["peak_ratio_k1_035"], rtol=1e-4, done="Compare it with the one-mode value on the curve.")
def _ex_12_1():
    return float(forced.peak_ratio_vs_gap([0.35], 1.55, modes=1, include_decaying=True)["AC"][0])


@_exercise("12.2", "sum the energy flux of every downstream wave of the coupled-mode solution and divide by the "
           "flux of the one-mode wave.", ["flux_ratio_065"], rtol=1e-4, done="About twice: half the sound is "
           "in the mode the paper drops.")
def _ex_12_2():
    one = noise.downstream_modes(0.65, noise.DEFAULT_GAP)
    many = noise.downstream_modes(0.65, noise.DEFAULT_GAP, modes=1, include_decaying=True)
    return float(sum(w["flux"] for w in many) / one[0]["flux"])


# ---------------------------------------------------------------------------
# Notebook 11 (why the published figures differ): checkers that compute the scan
# themselves and say what differs, never the expected values.
from rowcouple.paper import reconstruction as _rc  # noqa: E402  (after the light helpers above)
from rowcouple.coupling.reference_points import resolve_reference_points  # noqa: E402


def check_scan_row(reference_points, fig3_unstable, fig6_unstable_to, grid=_rc.COARSE, slots=None):
    """Exercise 1 of notebook 11: one row of the reference-point scan, repeated by hand; returns a message.

    ``reference_points`` is the student's ReferencePoints; ``fig3_unstable`` the unstable AC IBPAs of the
    configuration-I rotor on the 15° grid [deg] (empty if none); ``fig6_unstable_to`` the largest
    delta/c of the run of unstable gaps from 0 on the coarse grid (delta every 0.1, beta every
    5°), or ``float("nan")`` if the rotor is stable at delta = 0; ``slots``: the trailing-edge
    slots the exercise asks for (any if None).
    """
    if reference_points is None or fig3_unstable is None or fig6_unstable_to is None:
        return ("Not answered yet. Build the ReferencePoints, pass it as reference_points= to the AC roots over the "
                "15° grid, then take the least stable root over beta at each delta.")
    try:
        v = resolve_reference_points(reference_points)
    except ValueError as exc:
        return f"The reference points are not valid: {exc}"
    if v.is_faithful:
        return "That is the faithful assignment (all leading edge); choose one with a trailing-edge slot."
    if slots is not None and set(v.trailing_edge_slots) != set(slots):
        return (f"That choice puts {v.label}; the exercise asks for exactly the slots {tuple(slots)} at the "
                "trailing edge.")
    expected = _rc.evaluate_claims(v, grid, dc=False)
    text3 = expected["fig3_unstable_15"]
    got3 = sorted(float(b) for b in fig3_unstable)
    want3 = [] if text3 == "none" else [float(x) for x in text3.split(", ")]
    problems = []
    if got3 != want3:
        if len(got3) != len(want3):
            problems.append(f"Fig. 3: you found {len(got3)} unstable IBPAs; the scan finds a different number "
                            "(use Re > 0 of the AC root, on the 15° grid from -180 to 180)")
        else:
            problems.append("Fig. 3: the number of unstable IBPAs is right but not the set")
    want6 = expected["fig6_unstable_to"]
    got6 = float(fig6_unstable_to)
    if np.isnan(want6) != np.isnan(got6) or (np.isfinite(want6) and abs(got6 - want6) > 1e-9):
        if np.isnan(want6):
            problems.append("Fig. 6: is the rotor unstable at delta = 0 with this assignment?")
        elif np.isnan(got6):
            problems.append("Fig. 6: the rotor is unstable at delta = 0 with this assignment; look again")
        else:
            problems.append("Fig. 6: the end of the unstable run differs (take the maximum of Re over all "
                            "beta at each delta, every 0.1 chord, beta every 5°)")
    if problems:
        return "Not yet. " + "; ".join(problems) + "."
    return (f"Correct: {v.label} gives Fig. 3 unstable at {expected['fig3_unstable_15']} and Fig. 6 "
            f"unstable for delta/c in {expected['fig6_unstable']}; compare with its row of the table.")


def check_trailing_edge_phases(tangential_deg, axial_deg, beta_deg=90.0):
    """Exercise 2 of notebook 11: the two parts of the trailing-edge phase of the rotor's A+ at ``beta_deg``.

    ``tangential_deg`` is :math:`m\\,c\\sin\\xi`, ``axial_deg`` :math:`k^+ c\\cos\\xi` [deg]; returns a message.
    """
    if tangential_deg is None or axial_deg is None:
        return ("Not answered yet. The trailing edge sits c cos(xi) downstream and c sin(xi) along y of the "
                "leading edge; m = beta/s and k+ come from the wave kinematics.")
    system = configuration_I()
    rotor = system[I_ROTOR]
    kin = wave_kinematics(system, I_ROTOR, 1.0, ibpa_deg_j=beta_deg)
    m = float(np.ravel(kin.m)[0])
    k = float(np.real(np.ravel(kin.k_down)[0]))
    want_t = np.degrees(m * rotor.chord * np.sin(rotor.stagger))
    want_a = np.degrees(k * rotor.chord * np.cos(rotor.stagger))
    problems = []
    if abs(tangential_deg - want_t) > 0.5:
        problems.append("the tangential part is off (m = beta/s with s = c/1.4; is it in degrees?)")
    if abs(axial_deg - want_a) > 0.5:
        problems.append("the axial part is off (k+ is the downstream-running acoustic wavenumber; mind its sign)")
    if problems:
        return "Not yet: " + "; ".join(problems) + "."
    return ("Correct. The tangential offset carries several times the phase of the axial one; now explain "
            "in words what that does to the round trip through stator 2.")

