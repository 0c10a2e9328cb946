"""Write the otter-grader master notebooks of the assignments, and build their autograders.

The masters (``NN_*/NN_*.ipynb``) are generated, not edited by hand: change the
cells below and run ``python3 assignments/make_masters.py``. Each master follows
otter-grader's notebook format: a raw ``# ASSIGNMENT CONFIG`` cell, then per
question raw ``# BEGIN/END QUESTION``, ``SOLUTION`` and ``TESTS`` cells.
``otter assign`` turns a master into the student notebook (solutions replaced by
``...``, hidden tests removed) and the autograder zip (all tests).

Points are never earned in the student's process. The public tests (what
``grader.check`` runs for the student) are feedback: format, sign conventions,
limits, with messages from :func:`rowcouple.teaching.feedback.check`. Every point is
given by the assignment's sealed grader (``assignments/sealed/aN_grade.py``): the
answers leave the kernel as plain values and the grader, in a fresh process,
compares each with the reference computed from the parameters drawn for the
notebook's ``STUDENT_ID`` (:mod:`rowcouple.teaching.sealed`). Each question's one
hidden test in the notebook fails on purpose: an autograder without the sealed
grader gives no points.

``python3 assignments/make_masters.py --build DIST`` runs ``otter assign`` on every
master and completes each autograder zip for a clean machine: the package as a
wheel, pinned requirements, Python 3.11, the sealed grader and its SHA-256 in
``otter_config.json`` (docs/teaching.md, "Grading").
"""

import argparse
import hashlib
import json
import os
import pathlib
import subprocess
import sys
import textwrap
import zipfile

import nbformat

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent


def raw(text):
    return nbformat.v4.new_raw_cell(textwrap.dedent(text).strip())


def md(text):
    return nbformat.v4.new_markdown_cell(textwrap.dedent(text).strip())


def code(text):
    return nbformat.v4.new_code_cell(textwrap.dedent(text).strip())


def config(name):
    return raw(f"""
        # ASSIGNMENT CONFIG
        name: {name}
        init_cell: true
        check_all_cell: false
        export_cell: false
        run_tests: false
        solutions_pdf: false
        tests:
            files: true
            ok_format: false
        """)


# A test file does not see the notebook's imports, only the names passed as arguments.
TEST_IMPORTS = ("import numpy as np",
                "from rowcouple.response import noise, noise_waves, stability",
                "from rowcouple.teaching.draws import draw_parameters",
                "from rowcouple.teaching.feedback import check")


def _with_imports(test):
    """Put the imports a test needs at the top of its function body."""
    lines = textwrap.dedent(test).strip().splitlines()
    at = next(i for i, line in enumerate(lines) if line.startswith("def "))
    return "\n".join(lines[:at + 1] + ["    " + imp for imp in TEST_IMPORTS] + lines[at + 1:])


def _sealed_test(name):
    return f"""
    # HIDDEN
    def test_{name}_sealed():
        raise AssertionError("{name} is graded outside the notebook, by the sealed grader")
    test_{name}_sealed()
    """


def question(name, points, prompt, solution, tests, manual=False):
    """Cells of one question: prompt, solution block, public tests and the sealed marker."""
    cells = [raw(f"""
        # BEGIN QUESTION
        name: {name}
        points: {points}
        {'manual: true' if manual else ''}
        """), md(prompt)]
    cells.append(raw("# BEGIN SOLUTION"))
    cells.append(md(solution) if manual else code(solution))
    cells.append(raw("# END SOLUTION"))
    if tests:
        cells.append(raw("# BEGIN TESTS"))
        cells += [code(_with_imports(t)) for t in tests]
        cells.append(code(textwrap.dedent(_sealed_test(name)).strip()))
        cells.append(raw("# END TESTS"))
    cells.append(raw("# END QUESTION"))
    return cells


SETUP = """
    import numpy as np
    from rowcouple.teaching.draws import draw_parameters
    from rowcouple.teaching.feedback import check

    STUDENT_ID = "example-student"   # <- type your student number here, then run all cells
    SALT = {salt!r}                     # this term's (given by your instructor; leave as is)
    params = draw_parameters(STUDENT_ID, {n}, salt=SALT)
    params
    """
# The term's salt (docs/teaching.md, "A new term"): empty in the committed masters.
TERM_SALT = os.environ.get("ROWCOUPLE_SALT", "")


def write(folder, name, cells, base=HERE):
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    nb.cells = cells
    for i, cell in enumerate(nb.cells):      # stable ids: regenerating changes nothing
        cell.id = f"{name}-{i:03d}"
    path = pathlib.Path(base) / folder / f"{name}.ipynb"
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)
    return path


# ============================================================== assignment 1
A1 = [config("a1_isolated_row"), md(r"""
    # Assignment 1 — Equations of motion and roots of the isolated row

    *Notebooks 01 and 03. About 2 hours. 8 points autograded + 4 points written.*

    A row of identical blades twisting about their elastic axes, in a flat-plate cascade,
    each blade obeying Eq. (1) with the aerodynamic moment of Eq. (3). You derive the
    nondimensional structural term, solve the isolated-row equation (Eq. (24)) in closed
    form, and decide which interblade phase angles flutter. Your cascade (solidity, stagger,
    Mach number) and your blade (mass ratio, radius of gyration, damping) are drawn from your
    student number: type it below and run the notebook from the top.

    Conventions: motion $\alpha\,e^{i\omega t}$; $\gamma = \omega_u^2/\omega^2$; the root is
    $i\omega/\omega_u = i/\sqrt{\gamma}$ (principal square root) and the row flutters when its
    real part is positive. Symbols: `docs/nomenclature.md` in the repository.
    """), code(SETUP.format(n=1, salt=TERM_SALT)), md(r"""
    The isolated-row moment coefficients $\hat C(\beta)$ of your cascade, per
    $\rho V^2 c^2$ and unit torsion about the elastic axis, are given (they come from
    notebook 03's flat-plate cascade). Interblade phase angles within 2° of an acoustic
    resonance are left out: the linear theory is singular there.
    """), code("""
    from rowcouple.coupling.system import isolated_row_coefficients
    from rowcouple.isolated.linsub import resonant_ibpa_deg

    s_c = 1.0 / params["solidity"]
    edges = resonant_ibpa_deg(s_c, params["stagger_deg"], params["mach"], params["reduced_frequency"])
    betas = np.array([b for b in np.arange(-165.0, 181.0, 15.0)
                      if min(abs(b - e) for e in edges) > 2.0])
    C_hat = np.array([isolated_row_coefficients(s_c, params["stagger_deg"], params["mach"],
                                                params["reduced_frequency"], np.radians(b),
                                                params["elastic_axis"])[0, 0] for b in betas])
    lam, r, mu, g = (params[k] for k in ("reduced_frequency", "radius_of_gyration", "mass_ratio", "damping"))
    """)]

A1 += question("q1", 2, r"""
    **Question 1 (the inertia parameter).** Divide Eq. (2) by $\rho V^2 c^2$. With
    $I = m r^2 (c/2)^2$, $m = \mu\pi\rho(c/2)^2$ and $\lambda = \omega c/V$, Eq. (2) becomes
    $-P[1 - (1+2ig)\gamma]\,\alpha = M/(\rho V^2c^2)$ with a single factor $P$. Write
    `inertia(lam, r, mu)` returning $P$ (the nondimensional blade inertia $I\omega^2/(\rho V^2c^2)$).
    It must work for numpy arrays as well as floats.
    """, """
    def inertia(lam, r, mu):
        # BEGIN SOLUTION
        return np.pi / 16.0 * np.asarray(lam) ** 2 * np.asarray(r) ** 2 * np.asarray(mu)
        # END SOLUTION
    P = inertia(lam, r, mu)
    P
    """, ["""
    def test_q1_public(inertia, lam, r, mu):
        P = inertia(lam, r, mu)
        assert P is not Ellipsis and P is not None, "inertia returns nothing yet"
        assert np.isfinite(float(P)) and float(P) > 0, "P must be a positive number: inertia is positive"
    test_q1_public(inertia, lam, r, mu)
    """])

A1 += question("q2", 2, r"""
    **Question 2 (closed-form root).** For one row, Eq. (24) reads $S + \hat C = 0$ with
    $S = P[1 - (1+2ig)\gamma]$. Write `gamma_from(C, P, g)` that returns $\gamma$. Think
    first: what must $\gamma$ be when there is no aerodynamic moment and no damping?
    """, """
    def gamma_from(C, P, g):
        # BEGIN SOLUTION
        return (1.0 + np.asarray(C) / P) / (1.0 + 2j * g)
        # END SOLUTION
    gamma = gamma_from(C_hat, P, g)
    """, ["""
    def test_q2_public(gamma_from):
        gam = gamma_from(0.0, 3.0, 0.0)
        assert gam is not Ellipsis and gam is not None, "gamma_from returns nothing yet"
        assert abs(complex(gam) - 1) < 1e-12, ("with no aerodynamic moment and no damping the blade "
                                              "vibrates at its natural frequency: what is gamma then?")
    test_q2_public(gamma_from)
    """])

A1 += question("q3", 2, r"""
    **Question 3 (stability).** Compute `roots`, the array $i\omega/\omega_u$ for every
    interblade phase angle in `betas` (Eq. (13)), and `unstable`, a boolean array that is
    `True` where the row flutters (some of your angles do, some do not). Which branch of the square root makes the imaginary part
    of the root the (positive) frequency ratio?
    """, """
    # BEGIN SOLUTION
    roots = 1j / np.sqrt(gamma)
    unstable = roots.real > 0
    # END SOLUTION
    """, ["""
    def test_q3_public(roots, unstable, betas):
        assert roots is not Ellipsis and unstable is not Ellipsis, "roots and unstable are not computed yet"
        assert np.shape(roots) == np.shape(betas), "one root per interblade phase angle is expected"
        assert np.all(np.imag(roots) > 0), ("the imaginary part of i omega/omega_u is the frequency ratio, "
                                            "it must be positive: use the principal square root")
    test_q3_public(roots, unstable, betas)
    """])

A1 += question("q4", 2, r"""
    **Question 4 (a first-order estimate).** Your blade is heavy: $|\hat C/P| \le 0.03$ at
    every angle of `betas`, and $g \ll 1$ (your draw makes sure of both). Expand $i/\sqrt{\gamma}$ to first order in $\hat C/P$ and $g$ and write
    `damping_estimate(C, P, g)` returning the estimate of $\mathrm{Re}(i\omega/\omega_u)$.
    Store `estimate`, your estimate at every angle of `betas`. For your case it lies within
    5 % of the largest $|\mathrm{Re}(i\omega/\omega_u)|$ of the exact roots of Question 3.
    From it: which sign of $\mathrm{Im}\,\hat C$ destabilises the row?
    """, """
    def damping_estimate(C, P, g):
        # BEGIN SOLUTION
        return np.imag(C) / (2.0 * P) - g
        # END SOLUTION
    estimate = damping_estimate(C_hat, P, g)
    """, ["""
    def test_q4_public(damping_estimate):
        e = damping_estimate(0.0, 5.0, 0.0)
        assert e is not Ellipsis and e is not None, "damping_estimate returns nothing yet"
        assert abs(float(np.real(e))) < 1e-14, "with no aerodynamics and no damping the root is neutral"
        assert float(np.real(damping_estimate(0.0, 5.0, 0.01))) < 0, "structural damping must stabilise"
    test_q4_public(damping_estimate)
    """])

A1 += question("q5", 4, r"""
    **Question 5 (written).** In a few sentences: (a) which sign of $\mathrm{Im}\,\hat C$ feeds
    energy into the blade, and why, using $M = \rho V^2 c^2 \hat C \alpha$ and the work done over a
    cycle; (b) why the frequency ratio stays within a fraction of a percent of 1 here, while the
    stability margin can change sign; (c) at which of your interblade phase angles the row is
    least stable, and whether that lies inside the acoustic cut-on window (Eq. (14)).
    """, r"""
    **Rubric (4 points).** (a) 1 pt: the work per cycle is $\pi\rho V^2c^2|\alpha|^2\,\mathrm{Im}\hat C$
    with the $e^{i\omega t}$ convention, so $\mathrm{Im}\,\hat C > 0$ (moment leading the motion)
    feeds energy in; consistent with $\mathrm{Re}\,\text{root} \approx \mathrm{Im}\hat C/(2P) - g$.
    (b) 1 pt: the frequency shift is $-\mathrm{Re}\hat C/(2P)$, of order $1/\mu$, small, but the
    margin is the difference of two small terms, $\mathrm{Im}\hat C/(2P)$ and $g$, so its sign can go either way.
    (c) 2 pt: names the least stable $\beta$ from `roots`, states the window from the
    resonant IBPAs and says whether the least stable angle lies inside it, with the numbers.
    """, [], manual=True)

# ============================================================== assignment 2
A2 = [config("a2_frames_cut_on"), md(r"""
    # Assignment 2 — Frames, cut-on and resonant interblade phase angles

    *Notebook 02. About 2 hours. 8 points autograded + 4 points written.*

    A rotor (your solidity, stagger and relative Mach number) sits in a uniform axial absolute
    flow, so its blade Mach number is $U/a = -M\sin\xi$ and a stator at zero stagger downstream
    sees the axial Mach number $M\cos\xi$. Lengths are in rotor chords, speeds in units of the
    speed of sound, disturbances $\propto \exp(i(\omega t + kx + my))$, blade $n$ at $y = ns$
    carrying phase $n\beta$, $\beta = ms$.
    """), code(SETUP.format(n=2, salt=TERM_SALT)), code("""
    M, xi = params["mach"], np.radians(params["stagger_deg"])
    s_r = 1.0 / params["solidity"]           # rotor spacing, [chord]
    s_s = 1.0 / params["stator_solidity"]    # stator spacing, [chord]
    lam = params["reduced_frequency"]        # rotor reduced frequency omega c / V, [-]
    U_r, U_s = -M * np.sin(xi), 0.0          # frame speeds along +y, [a]
    M_s = M * np.cos(xi)                     # stator relative (= axial) Mach number, [-]
    """)]

A2 += question("q1", 2, r"""
    **Question 1 (the cut-on window, Eq. (14)).** In the rotor's frame the mean flow has
    components $M_x = M\cos\xi$, $M_y = M\sin\xi$. Write the convected wave equation's
    dispersion relation for $\exp(i(\omega t + kx + my))$, find when the axial wavenumber $k$ is real,
    and compute `beta_window = (beta_1, beta_2)`, the two interblade phase angles in **degrees**
    (lower first) between which the $r = 0$ acoustic mode of your rotor propagates at reduced
    frequency `lam`.
    """, """
    # BEGIN SOLUTION
    root = np.sqrt(1.0 - M**2 * np.cos(xi) ** 2)
    beta_window = tuple(np.degrees((M * np.sin(xi) + sgn * root) * M * lam * s_r / (1.0 - M**2))
                        for sgn in (-1.0, 1.0))
    # END SOLUTION
    beta_window
    """, ["""
    def test_q1_public(beta_window):
        assert beta_window is not Ellipsis, "beta_window is not computed yet"
        assert len(beta_window) == 2, "two angles are expected, lower first"
        b1, b2 = map(float, beta_window)
        assert b1 < b2, "give the lower bound first"
        assert b2 - b1 > 5.0, "the window is far too narrow: are the angles in degrees?"
    test_q1_public(beta_window)
    """])

A2 += question("q2", 2, r"""
    **Question 2 (cut on or cut off).** Write `cut_on(beta_deg)` that returns `True` where the
    $r = 0$ acoustic mode at interblade phase angle `beta_deg` (degrees, a float or an array in
    $(-180°, 180°]$) propagates in the rotor's frame, and `False` where it decays.
    """, """
    def cut_on(beta_deg):
        # BEGIN SOLUTION
        b = np.asarray(beta_deg, dtype=float)
        return (b > beta_window[0]) & (b < beta_window[1])
        # END SOLUTION
    cut_on(np.array([-90.0, 0.0, 90.0]))
    """, ["""
    def test_q2_public(cut_on):
        out = cut_on(np.array([0.0, 1.0]))
        assert out is not Ellipsis and out is not None, "cut_on returns nothing yet"
        assert np.asarray(out).dtype == bool, "cut_on must return True/False values"
    test_q2_public(cut_on)
    """])

A2 += question("q3", 2, r"""
    **Question 3 (changing frames, Eqs. (10), (11), (15)).** The rotor vibrates at reduced
    frequency `lam` with the interblade phase angle in the middle of its cut-on window. Its wave
    has tangential wavenumber $m = \beta/s_r$. Compute, for the stator: `omega_stator` (frequency
    in units of $a/c$), `lam_stator` (reduced frequency on the stator's relative speed $M_s$),
    `beta_stator_deg` (the blade-to-blade phase reduced to $(-180°, 180°]$) and `r_stator`
    (the integer mode index of Eq. (15)).
    """, """
    beta_mid = 0.5 * (beta_window[0] + beta_window[1])
    m = np.radians(beta_mid) / s_r
    # BEGIN SOLUTION
    omega_rotor = lam * M
    omega_stator = omega_rotor + m * (U_s - U_r)
    lam_stator = omega_stator / M_s
    raw_phase = np.degrees(m * s_s)
    r_stator = int(np.round(raw_phase / 360.0))
    beta_stator_deg = raw_phase - 360.0 * r_stator
    if beta_stator_deg <= -180.0:
        beta_stator_deg += 360.0
        r_stator -= 1
    # END SOLUTION
    omega_stator, lam_stator, beta_stator_deg, r_stator
    """, ["""
    def test_q3_public(omega_stator, lam_stator, beta_stator_deg, r_stator):
        for name, v in (("omega_stator", omega_stator), ("lam_stator", lam_stator),
                        ("beta_stator_deg", beta_stator_deg), ("r_stator", r_stator)):
            assert v is not Ellipsis, f"{name} is not computed yet"
        assert -180.0 < float(beta_stator_deg) <= 180.0, "reduce the stator's phase into (-180, 180] degrees"
        assert float(r_stator) == int(r_stator), "the mode index is an integer"
    test_q3_public(omega_stator, lam_stator, beta_stator_deg, r_stator)
    """])

A2 += question("q4", 2, r"""
    **Question 4 (the wake's mode in the stator).** The rotor's wakes are steady in the rotor's
    frame and have tangential wavenumber $m_g = 2\pi/s_r$. Compute `omega_wake` (their frequency in
    the stator's frame), `m_response` (the tangential wavenumber of the stator's $r = 0$ mode at
    the same blade-to-blade phase) and `response_cut_on` (whether that mode propagates in the
    stator's frame, where the flow is axial with Mach number $M_s$).
    """, """
    m_g = 2 * np.pi / s_r
    # BEGIN SOLUTION
    omega_wake = 0.0 + m_g * (U_s - U_r)
    phase = m_g * s_s
    r_w = np.round(phase / (2 * np.pi))
    m_response = m_g - 2 * np.pi * r_w / s_s
    response_cut_on = bool(omega_wake**2 - (1 - M_s**2) * m_response**2 > 0)
    # END SOLUTION
    omega_wake, m_response, response_cut_on
    """, ["""
    def test_q4_public(omega_wake, m_response, response_cut_on):
        for name, v in (("omega_wake", omega_wake), ("m_response", m_response), ("response_cut_on", response_cut_on)):
            assert v is not Ellipsis, f"{name} is not computed yet"
        assert float(omega_wake) > 0, ("the wakes pass the stator at a positive frequency "
                                       "(check the sign of U_s - U_r in Eq. (10))")
        assert isinstance(response_cut_on, (bool, np.bool_)), "response_cut_on is True or False"
    test_q4_public(omega_wake, m_response, response_cut_on)
    """])

A2 += question("q5", 4, r"""
    **Question 5 (written).** (a) Why is the wake harmonic $m_g$ itself cut off in the stator
    while the mode you found in Question 4 can propagate? (b) A wave keeps its tangential
    wavenumber but changes its frequency from frame to frame: explain with Eq. (10) why, and what
    that means for the reduced frequency at which each row's coefficients must be evaluated.
    (c) With your numbers: is the rotor's mid-window wave of Question 3 cut on in the stator?
    """, r"""
    **Rubric (4 points).** (a) 1 pt: $|m_g|$ is large (one wavelength per rotor pitch, shorter
    than the acoustic wavelength at the passing frequency), so the discriminant is negative; the
    stator's blades respond with every phase-equivalent wavenumber $m_g - 2\pi r/s_s$ and the
    $r = 0$ one is small enough to propagate. (b) 2 pt: the pattern is frozen in a frame moving
    with speed $U$: $\omega$ changes by $m\,\Delta U$, $m$ is fixed by the periodicity; each row's
    coefficients are evaluated at its own frame frequency and relative speed (Eq. (11)).
    (c) 1 pt: checks the stator's discriminant at `omega_stator` and the stator's $m$, with the numbers.
    """, [], manual=True)

# ============================================================== assignment 3
A3 = [config("a3_wave_system"), md(r"""
    # Assignment 3 — The wave system and Kaji & Okazaki's rotor–stator noise

    *Notebooks 04 and 05. About 2.5 hours. 8 points autograded + 4 points written.*

    Two rigid rows of flat plates (solidity 1, staggers $\pm 30°$, equal relative Mach number)
    in Kaji & Okazaki's arrangement, as in Fig. 2. The rotor's first wake harmonic reaches the
    stator, and the stator responds in the plane-wave mode $m = 0$. Your relative Mach number and
    axial gap are drawn from your student number.
    """), code(SETUP.format(n=3, salt=TERM_SALT)), code("""
    from rowcouple.response import noise, noise_waves
    from rowcouple.flow.configurations import kaji_okazaki_pair

    M, gap = params["mach"], params["gap"]
    stator = kaji_okazaki_pair(M, gap)[1]
    omega = noise_waves.wake_harmonic(M).stator_frequency     # [a/c], in the stator's frame
    M_x, M_y = stator.mach_axial, stator.mach_tangential_relative
    """)]

A3 += question("q1", 2, r"""
    **Question 1 (the three waves).** For $m = 0$, with disturbances $\exp(i(\omega t + kx))$ in a
    stream of Mach components $(M_x, M_y)$, find the axial wavenumbers of the downstream-running
    acoustic wave `k_down`, the upstream-running acoustic wave `k_up` and the convected vorticity
    wave `k_vort` (units $1/c$).
    """, """
    # BEGIN SOLUTION
    k_down = -omega / (1.0 + M_x)
    k_up = omega / (1.0 - M_x)
    k_vort = -omega / M_x
    # END SOLUTION
    k_down, k_up, k_vort
    """, ["""
    def test_q1_public(k_down, k_up, k_vort):
        for name, v in (("k_down", k_down), ("k_up", k_up), ("k_vort", k_vort)):
            assert v is not Ellipsis, f"{name} is not computed yet"
            assert np.isfinite(float(v)), f"{name} must be a real number: the m = 0 waves are cut on"
        assert float(k_down) < 0 < float(k_up), ("with exp(i(omega t + k x)) a wave running towards +x has "
                                                 "a negative k: check the signs")
    test_q1_public(k_down, k_up, k_vort)
    """])

A3 += question("q2", 2, r"""
    **Question 2 (the gap period).** The stator's upstream-running wave is reflected by the rotor
    and comes back as a downstream-running wave. Over what axial gap `period` (in chords) does the
    phase of that round trip repeat?
    """, """
    # BEGIN SOLUTION
    period = 2 * np.pi / abs(k_up - k_down)
    # END SOLUTION
    period
    """, ["""
    def test_q2_public(period):
        assert period is not Ellipsis, "period is not computed yet"
        assert 0 < float(period) < 10, "the period is a positive length of the order of a chord"
    test_q2_public(period)
    """])

A3 += question("q3", 2, r"""
    **Question 3 (coupled against isolated).** Use the package's coupled wave system to compute
    the downstream acoustic amplitude at your Mach number and gap with the rows coupled, and with
    the stator alone. Store `ratio`, the modulus of coupled over isolated.
    """, """
    # BEGIN SOLUTION
    ratio = abs(noise.downstream_amplitude(M, gap, coupled=True)) / abs(noise.downstream_amplitude(M, gap, coupled=False))
    # END SOLUTION
    ratio
    """, ["""
    def test_q3_public(ratio):
        assert ratio is not Ellipsis, "ratio is not computed yet"
        assert np.isreal(ratio) and float(ratio) > 0, "a ratio of moduli is a positive real number"
    test_q3_public(ratio)
    """])

A3 += question("q4", 2, r"""
    **Question 4 (a decaying mode).** The next stator mode, $m = 2\pi/s$ ($r = 1$), is cut off at
    this frequency. Write `attenuation(g)` that returns the factor by which its amplitude decays
    across an axial distance `g` (chords).
    """, """
    def attenuation(g):
        s = stator.spacing
        m = 2 * np.pi / s
        # BEGIN SOLUTION
        w = omega + M_y * m
        disc = w**2 - (1 - M_x**2) * m**2
        im_k = np.sqrt(-disc) / (1 - M_x**2)
        return np.exp(-im_k * np.asarray(g))
        # END SOLUTION
    attenuation(gap)
    """, ["""
    def test_q4_public(attenuation):
        a = attenuation(0.0)
        assert a is not Ellipsis and a is not None, "attenuation returns nothing yet"
        assert abs(float(a) - 1) < 1e-12, "over no distance there is no decay"
        assert 0 < float(attenuation(0.5)) < 1, "a cut-off mode decays: the factor lies between 0 and 1"
    test_q4_public(attenuation)
    """])

A3 += question("q5", 4, r"""
    **Question 5 (written).** (a) Explain why the coupled amplitude oscillates with the gap and
    what sets its period. (b) Why do the decaying modes barely matter once the gap exceeds a
    fraction of a chord (use your `attenuation`: over your gap it is at most 0.2)? (c) Where would the single-mode model of this
    course be expected to fail (think of resonance, and of the other harmonics that the rotor
    scatters)?
    """, r"""
    **Rubric (4 points).** (a) 2 pt: multiple reflections between the rows add with a phase
    $(k^- - k^+)\,g$ (and a second one from the vorticity the rotor sheds back), so the amplitude
    is periodic in $g$ with $2\pi/|k^- - k^+|$; uses the number from Question 2. (b) 1 pt: the
    decay factor over the gap is small (quotes the value); the cut-off waves carry no energy away.
    (c) 1 pt: near a cut-on boundary the coefficients are singular; frequency scattering into
    other harmonics (other $m$ and $\omega$) is neglected.
    """, [], manual=True)

# ============================================================== assignment 4
A4 = [config("a4_flutter_project"), md(r"""
    # Assignment 4 — Mini-project: does the neighbouring stator make the rotor flutter?

    *Notebooks 04 and 06. About 3 hours. 6 points autograded + 10 points report.*

    Configuration I (stator, rotor, stator) with your own axial position $\delta$ of the rotor
    (the abscissa of Fig. 6). You compare the isolated rotor (NC, Eq. (24)) with the rotor coupled
    aerodynamically to rigid stators (AC, Eq. (23)) over the interblade phase angles, and write a
    short report. The package does the wave system (the moment coefficients); the roots, the
    physics and the interpretation are yours.
    """), code(SETUP.format(n=4, salt=TERM_SALT)), code("""
    from rowcouple.response import stability
    from rowcouple.flow.configurations import I_ROTOR, configuration_I

    system = configuration_I(delta=params["delta"])
    ROTOR = I_ROTOR   # the rotor's row index in configuration I (stator 1, rotor, stator 2)
    rotor = system[ROTOR]
    lam = 1.0
    betas = np.arange(-60.0, 181.0, 30.0)   # IBPAs of the rotor, [deg]
    # the package's wave system: the rotor's moment coefficients over betas
    couplings = stability.coupled_sweep(system, ROTOR, lam, betas)
    C_nc = np.asarray(couplings.C_isolated[:, ROTOR])     # the rotor alone (NC), hat C
    C_ac = np.asarray(couplings.C[:, ROTOR, ROTOR])       # with the rigid stators (AC), C_jj
    """)]

A4 += question("q1", 2, r"""
    **Question 1.** The NC equation (24) and the AC equation (23) have the same form as
    assignment 1's, with $\hat C$ or $C_{jj}$. Write `row_roots(C, lam, r, mu, g)` that returns
    the roots $i\omega/\omega_u$ (principal square root) for an array of coefficients `C`, at
    reduced frequency `lam`, radius of gyration `r`, mass ratio `mu` and damping `g`; then store
    `nc_root` and `ac_root`, the rotor's roots over `betas` from `C_nc` and `C_ac` (the rotor's
    structure: `rotor.radius_of_gyration`, `rotor.mass_ratio`, `rotor.damping`).
    """, """
    def row_roots(C, lam, r, mu, g):
        # BEGIN SOLUTION
        P = np.pi / 16.0 * lam**2 * r**2 * mu
        gamma = (1.0 + np.asarray(C) / P) / (1.0 + 2j * g)
        return 1j / np.sqrt(gamma)
        # END SOLUTION
    nc_root = row_roots(C_nc, lam, rotor.radius_of_gyration, rotor.mass_ratio, rotor.damping)
    ac_root = row_roots(C_ac, lam, rotor.radius_of_gyration, rotor.mass_ratio, rotor.damping)
    """, ["""
    def test_q1_public(row_roots, nc_root, ac_root, betas):
        assert nc_root is not Ellipsis and ac_root is not Ellipsis, "nc_root and ac_root are not computed yet"
        assert np.shape(nc_root) == np.shape(betas) == np.shape(ac_root), "one root per interblade phase angle"
        assert np.iscomplexobj(nc_root), "the roots i omega / omega_u are complex"
        r0 = complex(np.ravel(row_roots(np.array([0.0 + 0.0j]), 1.0, 0.4, 200.0, 0.0))[0])
        assert abs(r0 - 1j) < 1e-12, ("with no aerodynamic moment and no damping the blade vibrates at "
                                      "its natural frequency: the root is i")
        assert np.all(np.imag(nc_root) > 0), "use the principal square root: Im(root) is the frequency ratio"
    test_q1_public(row_roots, nc_root, ac_root, betas)
    """])

A4 += question("q2", 2, r"""
    **Question 2.** Store `least_stable_beta`, the interblade phase angle (degrees) of the least
    stable AC root, and `ac_minus_nc`, the change of the stability margin
    $\mathrm{Re}(i\omega/\omega_u)$ from NC to AC at every `betas` (positive means destabilising).
    """, """
    # BEGIN SOLUTION
    least_stable_beta = float(betas[np.argmax(ac_root.real)])
    ac_minus_nc = ac_root.real - nc_root.real
    # END SOLUTION
    least_stable_beta
    """, ["""
    def test_q2_public(least_stable_beta, ac_minus_nc, betas):
        assert least_stable_beta is not Ellipsis and ac_minus_nc is not Ellipsis, "not computed yet"
        assert float(least_stable_beta) in set(map(float, betas)), "least_stable_beta must be one of betas"
        assert np.shape(ac_minus_nc) == np.shape(betas), "one change per interblade phase angle"
    test_q2_public(least_stable_beta, ac_minus_nc, betas)
    """])

A4 += question("q3", 2, r"""
    **Question 3.** Plot $\mathrm{Re}$ and $\mathrm{Im}$ of both root sets against $\beta$ and
    shade the cut-on window. Store `window` = the tuple of the rotor's resonant IBPAs (degrees,
    lower first), from Eq. (14) as in assignment 2 (the rotor's relative Mach number
    `rotor.mach`, stagger `rotor.stagger_deg`, spacing `rotor.spacing` in chords `rotor.chord`).
    """, """
    import matplotlib.pyplot as plt
    # BEGIN SOLUTION
    M_r, xi_r, s_r = rotor.mach, np.radians(rotor.stagger_deg), rotor.spacing / rotor.chord
    root = np.sqrt(1.0 - M_r**2 * np.cos(xi_r) ** 2)
    window = tuple(float(np.degrees((M_r * np.sin(xi_r) + sgn * root) * M_r * lam * s_r / (1.0 - M_r**2)))
                   for sgn in (-1.0, 1.0))
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    for a, part in zip(ax, (np.real, np.imag)):
        a.plot(betas, part(nc_root), "o-", label="NC")
        a.plot(betas, part(ac_root), "s--", label="AC")
        a.axvspan(*window, alpha=0.15, label="cut on")
        a.set_xlabel("IBPA [deg]")
    ax[0].set_ylabel("Re(i omega/omega_u)"); ax[1].set_ylabel("Im(i omega/omega_u)")
    ax[0].legend();
    # END SOLUTION
    """, ["""
    def test_q3_public(window):
        assert window is not Ellipsis, "window is not computed yet"
        assert len(window) == 2 and float(window[0]) < float(window[1]), "two angles, lower first"
    test_q3_public(window)
    """])

A4 += question("q4", 10, r"""
    **Question 4 (report, about one page).** Answer in your own words, with your numbers and your
    figure: (a) where and by how much the stators change the rotor's stability, and why nothing
    changes outside the cut-on window; (b) whether your rotor position would flutter, and how you
    would expect the answer to change with $\delta$ (rerun with two other values of
    `configuration_I(delta=...)` to support it); (c) what the dynamic-coupling (DC) solution adds,
    and why for this configuration it should differ little from AC (think of the stators'
    frequencies in the rotor's frame); (d) one assumption of the model that could change your
    conclusion (single acoustic mode, flat plates at zero incidence, torsion only, two dimensions).
    """, r"""
    **Rubric (10 points).**
    - (a) 3 pt: identifies the $\beta$ range where AC and NC differ and that it coincides with the
      cut-on window; explains that cut-off waves decay and the model neglects them; quotes the
      largest `ac_minus_nc` and its $\beta$.
    - (b) 3 pt: states the sign of the least stable AC root; shows at least two more $\delta$ with
      a sentence on the trend (reflections from the stators change phase with the gap).
    - (c) 2 pt: DC adds the stators' motion; their natural frequencies are far from the frequency of
      the wave in their frame (Eq. (10)), so they respond little and DC ≈ AC.
    - (d) 1 pt: a named assumption and a reasoned effect.
    - Clarity 1 pt: figure labelled, numbers with units, no unexplained jargon.
    """, [], manual=True)


ASSIGNMENTS = [
    ("01_isolated_row", "a1_isolated_row", A1),
    ("02_frames_cut_on", "a2_frames_cut_on", A2),
    ("03_wave_system", "a3_wave_system", A3),
    ("04_flutter_project", "a4_flutter_project", A4),
]

# ============================================================== the autograders
# What the autograder installs: the package's dependencies and otter's (with its grading
# extra), every one pinned to the version this build was made and tested with: the
# dependency closure, read from the building interpreter's installed metadata.
ROOTS = ["numpy", "scipy", "matplotlib", "threadpoolctl", "otter-grader[grading]"]
PYTHON = "3.11"
PLUGIN = "rowcouple.teaching.otter_plugin.SealedGrader"


def template_cells(cells):
    """Sources of the code cells the student receives as they are (outside every question)."""
    out, inside = [], False
    for c in cells:
        src = c.source.strip()
        if c.cell_type == "raw" and src.startswith("# BEGIN QUESTION"):
            inside = True
        elif c.cell_type == "raw" and src == "# END QUESTION":
            inside = False
        elif c.cell_type == "code" and not inside and "STUDENT_ID =" not in src:
            out.append(src)
    return out


def grader_source(folder, cells):
    """The sealed grader of one assignment, as shipped: its module and the template cells."""
    n = int(folder[:2])
    text = (HERE / "sealed" / f"a{n}_grade.py").read_text()
    return text + f"\n\nTEMPLATE_CELLS = {template_cells(cells)!r}\nSALT = {TERM_SALT!r}\n"


def requirements():
    """Pinned ``name==version`` lines of the closure of :data:`ROOTS` (markers evaluated here)."""
    from importlib.metadata import PackageNotFoundError, distribution
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name
    pins, todo = {}, [(Requirement(r), "") for r in ROOTS]
    while todo:
        req, extra = todo.pop()
        if req.marker is not None and not req.marker.evaluate({"extra": extra}):
            continue
        name = canonicalize_name(req.name)
        first = name not in pins
        try:
            dist = distribution(req.name)
        except PackageNotFoundError:
            continue
        pins[name] = dist.version
        for ex in req.extras | ({""} if first else set()):
            for sub in dist.requires or ():
                todo.append((Requirement(sub), ex))
    lines = [f"{n}=={v}" for n, v in sorted(pins.items())]
    return "\n".join(lines).replace("otter-grader==", "otter-grader[grading]==") + "\n"


def _env():
    """otter's and pip's own imports warn (traitlets); only this project's warnings are errors."""
    env = dict(os.environ)
    env["PYTHONWARNINGS"] = "ignore::DeprecationWarning,ignore::PendingDeprecationWarning"
    return env


def build_wheel(outdir):
    outdir = pathlib.Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q",
                    "-w", str(outdir), str(ROOT)], check=True, env=_env())
    return max(outdir.glob("rowcouple-*.whl"), key=lambda p: p.stat().st_mtime)


SETUP_TAIL = """
# rowcouple: pinned dependencies, then the package from its wheel (no index needed for it)
mamba run -n otter-env pip install -r /autograder/source/requirements.txt
mamba run -n otter-env pip install --no-deps /autograder/source/wheels/*.whl
"""


def seal_zip(zip_path, folder, cells, wheel):
    """Complete otter's autograder zip: wheel, pinned requirements, Python, the sealed grader."""
    zip_path = pathlib.Path(zip_path)
    grader = grader_source(folder, cells).encode()
    n = int(folder[:2])
    with zipfile.ZipFile(zip_path) as z:
        entries = {i.filename: z.read(i) for i in z.infolist()}
    cfg = json.loads(entries["otter_config.json"])
    cfg["plugins"] = [{PLUGIN: {"grader": f"sealed/a{n}_grade.py",
                                "sha256": hashlib.sha256(grader).hexdigest()}}]
    entries["otter_config.json"] = json.dumps(cfg, indent=2).encode()
    env = entries["environment.yml"].decode()
    import re
    entries["environment.yml"] = re.sub(r"python=3\.\d+", f"python={PYTHON}", env).encode()
    entries["setup.sh"] = entries["setup.sh"] + SETUP_TAIL.encode()
    entries["requirements.txt"] = requirements().encode()
    entries[f"wheels/{wheel.name}"] = wheel.read_bytes()
    entries[f"sealed/a{n}_grade.py"] = grader
    tmp = zip_path.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries.items():
            info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
            info.external_attr = (0o755 if name in ("run_autograder", "setup.sh") else 0o644) << 16
            z.writestr(info, data, zipfile.ZIP_DEFLATED)
    tmp.replace(zip_path)
    return zip_path


def build(dist, wheel=None, only=None):
    """``otter assign`` every master into ``dist/<folder>`` and seal its autograder zip."""
    dist = pathlib.Path(dist).resolve()
    wheel = pathlib.Path(wheel) if wheel else build_wheel(dist / "wheel")
    done = []
    for folder, name, cells in ASSIGNMENTS:
        if only and folder not in only:
            continue
        master = write(folder, name, cells, base=dist / "masters")   # never into the checkout
        out = dist / folder
        run = subprocess.run([sys.executable, "-m", "otter", "assign", str(master), str(out)],
                             cwd=master.parent, capture_output=True, text=True, env=_env())
        if run.returncode != 0:
            raise RuntimeError(f"otter assign {master.name} failed:\n{run.stdout[-2000:]}\n{run.stderr[-3000:]}")
        done.append(seal_zip(next((out / "autograder").glob("*.zip")), folder, cells, wheel))
    return done


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", metavar="DIST", help="also assign every master and seal its autograder zip")
    ap.add_argument("--wheel", help="the rowcouple wheel to ship (default: built from this checkout)")
    args = ap.parse_args()
    for folder, name, cells in ASSIGNMENTS:
        print(write(folder, name, cells))
    if args.build:
        for z in build(args.build, args.wheel):
            print(z)
