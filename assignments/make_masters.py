"""Write the otter-grader master notebooks of the assignments from this one script.

The masters (``NN_*/NN_*.ipynb``) are generated, not edited by hand: change the
cells below and run ``python3 assignments/make_masters.py``. Each master follows
otter-grader's notebook format: a raw ``# ASSIGNMENT CONFIG`` cell, then per
question raw ``# BEGIN/END QUESTION``, ``SOLUTION`` and ``TESTS`` cells.
``otter assign`` turns a master into the student notebook (solutions replaced by
``...``, hidden tests removed) and the autograder zip (all tests).

Every test is exception based: a function whose arguments otter looks up in the
student's notebook. Hidden tests (first line ``# HIDDEN``) recompute the reference
with the package from the student's own drawn parameters, and check physics
(residuals of the governing equation, limits, invariances), not only values.
Messages come from :func:`rowcouple.teaching.feedback.check` and never show the answer.
"""

import pathlib
import textwrap

import nbformat

HERE = pathlib.Path(__file__).resolve().parent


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


def question(name, points, prompt, solution, tests, manual=False):
    """Cells of one question: prompt, solution block, tests block."""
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
        cells.append(raw("# END TESTS"))
    cells.append(raw("# END QUESTION"))
    return cells


SETUP = """
    import numpy as np
    from rowcouple.teaching.draws import draw_parameters
    from rowcouple.teaching.feedback import check

    STUDENT_ID = "example-student"   # <- type your student number here, then run all cells
    params = draw_parameters(STUDENT_ID, {n})
    params
    """


def write(folder, name, cells):
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    nb.cells = cells
    path = HERE / folder / f"{name}.ipynb"
    path.parent.mkdir(exist_ok=True)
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
    """), code(SETUP.format(n=1)), md(r"""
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
    """, """
    # HIDDEN
    def test_q1_scaling(inertia):
        from rowcouple.response.structure import inertia_parameter
        lam = np.array([0.5, 1.0, 2.0]); r = np.array([0.3, 0.4, 0.5]); mu = np.array([100.0, 200.0, 50.0])
        check("P for three blades", inertia(lam, r, mu), inertia_parameter(lam, r, mu), rtol=1e-9)
        p = inertia(1.0, 0.4, 200.0)
        assert abs(inertia(2.0, 0.4, 200.0) / p - 4) < 1e-9, "P must grow as the square of the reduced frequency"
        assert abs(inertia(1.0, 0.8, 200.0) / p - 4) < 1e-9, "P must grow as the square of the radius of gyration"
        assert abs(inertia(1.0, 0.4, 400.0) / p - 2) < 1e-9, "P must be proportional to the mass ratio"
    test_q1_scaling(inertia)
    """, """
    # HIDDEN
    def test_q1_student_case(P, params, STUDENT_ID):
        from rowcouple.response.structure import inertia_parameter
        assert params == draw_parameters(STUDENT_ID, 1), "params must be the ones drawn for your STUDENT_ID"
        check("P", P, inertia_parameter(params["reduced_frequency"], params["radius_of_gyration"],
                                       params["mass_ratio"]), rtol=1e-9)
    test_q1_student_case(P, params, STUDENT_ID)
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
    """, """
    # HIDDEN
    def test_q2_residual(gamma_from):
        from rowcouple.response.structure import structural_coefficient
        rng = np.random.default_rng(3)
        C = rng.normal(size=5) + 1j * rng.normal(size=5)
        for P_, g_ in ((2.0, 0.0), (7.5, 0.01)):
            gam = np.asarray(gamma_from(C, P_, g_))
            # S(gamma) + C = 0 is the equation solved; S through the package, written as P [1 - (1 + 2ig) gamma]
            S = structural_coefficient(gam, 1.0, 1.0, 16 * P_ / np.pi, g_)
            assert np.max(np.abs(S + C)) < 1e-10, "gamma_from does not make S + C vanish (Eq. (24))"
    test_q2_residual(gamma_from)
    """, """
    # HIDDEN
    def test_q2_student_case(gamma, C_hat, params):
        from rowcouple.response.eigenproblem import single_row_gamma
        ref = single_row_gamma(C_hat, params["reduced_frequency"], params["radius_of_gyration"],
                               params["mass_ratio"], params["damping"])
        check("gamma", gamma, ref, rtol=1e-9)
    test_q2_student_case(gamma, C_hat, params)
    """])

A1 += question("q3", 2, r"""
    **Question 3 (stability).** Compute `roots`, the array $i\omega/\omega_u$ for every
    interblade phase angle in `betas` (Eq. (13)), and `unstable`, a boolean array that is
    `True` where the row flutters. Which branch of the square root makes the imaginary part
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
    """, """
    # HIDDEN
    def test_q3_physics(roots, unstable, gamma, C_hat, params):
        from rowcouple.response.eigenproblem import isolated_roots
        ref = isolated_roots(C_hat, params["reduced_frequency"], params["radius_of_gyration"],
                             params["mass_ratio"], params["damping"])
        check("roots", roots, ref.root, rtol=1e-9)
        # the root squared is -1/gamma: (i omega/omega_u)^2 = -omega^2/omega_u^2
        assert np.allclose(np.asarray(roots) ** 2 * gamma, -1.0), "roots**2 * gamma must equal -1"
        check("unstable", np.asarray(unstable, dtype=bool), ~ref.stable)
    test_q3_physics(roots, unstable, gamma, C_hat, params)
    """])

A1 += question("q4", 2, r"""
    **Question 4 (a first-order estimate).** The mass ratio is large, so $|\hat C/P| \ll 1$
    and $g \ll 1$. Expand $i/\sqrt{\gamma}$ to first order in $\hat C/P$ and $g$ and write
    `damping_estimate(C, P, g)` returning the estimate of $\mathrm{Re}(i\omega/\omega_u)$.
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
    """, """
    # HIDDEN
    def test_q4_first_order(damping_estimate):
        from rowcouple.response.eigenproblem import isolated_roots
        rng = np.random.default_rng(11)
        C = 0.3 * (rng.normal(size=6) + 1j * rng.normal(size=6))
        for P_ in (50.0, 500.0):
            lam_, r_ = 1.0, 0.4
            mu_ = P_ * 16 / (np.pi * lam_**2 * r_**2)
            exact = isolated_roots(C, lam_, r_, mu_, 0.004).root.real
            est = np.real(np.asarray(damping_estimate(C, P_, 0.004)))
            small = np.abs(C) / P_ + 0.004
            assert np.all(np.abs(est - exact) < 2 * small**2), ("the estimate must agree with the exact root "
                                                                "to second order in C/P and g")
    test_q4_first_order(damping_estimate)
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
    """), code(SETUP.format(n=2)), code("""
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
    """, """
    # HIDDEN
    def test_q1_edges_are_resonances(beta_window, params, STUDENT_ID):
        assert params == draw_parameters(STUDENT_ID, 2), "params must be the ones drawn for your STUDENT_ID"
        from rowcouple.flow.modes import acoustic_discriminant
        from rowcouple.isolated.linsub import resonant_ibpa_deg
        M, xi = params["mach"], np.radians(params["stagger_deg"])
        s = 1.0 / params["solidity"]; omega = params["reduced_frequency"] * M
        for b in map(float, beta_window):
            m = np.radians(b) / s
            d = acoustic_discriminant(omega, m, M * np.cos(xi), M * np.sin(xi))
            assert abs(d) < 1e-9 * (omega**2 + m**2), "at each bound the axial wavenumber must be a double root"
        check("beta_window", np.array(beta_window, float),
              np.array(resonant_ibpa_deg(s, params["stagger_deg"], M, params["reduced_frequency"])), rtol=1e-9)
    test_q1_edges_are_resonances(beta_window, params, STUDENT_ID)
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
    """, """
    # HIDDEN
    def test_q2_against_dispersion(cut_on, params):
        from rowcouple.flow.modes import acoustic_discriminant
        M, xi = params["mach"], np.radians(params["stagger_deg"])
        s = 1.0 / params["solidity"]; omega = params["reduced_frequency"] * M
        b = np.linspace(-179.0, 180.0, 181)
        d = acoustic_discriminant(omega, np.radians(b) / s, M * np.cos(xi), M * np.sin(xi))
        keep = np.abs(d) > 1e-6
        check("cut_on over a sweep of beta", np.asarray(cut_on(b[keep]), bool), d[keep] > 0)
    test_q2_against_dispersion(cut_on, params)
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
    """, """
    # HIDDEN
    def test_q3_frames(omega_stator, lam_stator, beta_stator_deg, r_stator, params, beta_window):
        from rowcouple.flow.kinematics import row_frequency, reduce_ibpa_deg
        M, xi = params["mach"], np.radians(params["stagger_deg"])
        s_r, s_s = 1 / params["solidity"], 1 / params["stator_solidity"]
        m = np.radians(0.5 * (beta_window[0] + beta_window[1])) / s_r
        U_r = -M * np.sin(xi)
        ref = float(row_frequency(params["reduced_frequency"] * M, m, U_r, 0.0))
        check("omega_stator", omega_stator, ref, rtol=1e-9)
        # back to the rotor frame must give the rotor's own frequency (Eq. (10) both ways)
        back = float(row_frequency(omega_stator, m, 0.0, U_r))
        assert abs(back - params["reduced_frequency"] * M) < 1e-9, "Eq. (10) applied back must return the rotor frequency"
        check("lam_stator", lam_stator, ref / (M * np.cos(xi)), rtol=1e-9)
        # the blade-to-blade phase: exp(i beta) is what the blades see
        assert abs(np.exp(1j * np.radians(beta_stator_deg)) - np.exp(1j * m * s_s)) < 1e-9, \\
            "exp(i beta_stator) must equal exp(i m s_stator)"
        b, r = reduce_ibpa_deg(np.degrees(m * s_s))
        assert int(r_stator) == int(r), "m s = beta + 2 pi r (Eq. (15)): the mode index is wrong"
    test_q3_frames(omega_stator, lam_stator, beta_stator_deg, r_stator, params, beta_window)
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
    """, """
    # HIDDEN
    def test_q4_physics(omega_wake, m_response, response_cut_on, params):
        from rowcouple.flow.modes import acoustic_discriminant
        M, xi = params["mach"], np.radians(params["stagger_deg"])
        s_r, s_s = 1 / params["solidity"], 1 / params["stator_solidity"]
        m_g = 2 * np.pi / s_r
        check("omega_wake", omega_wake, m_g * M * np.sin(xi), rtol=1e-9)
        # same blade-to-blade phase in the stator: (m_g - m_response) s_s is a multiple of 2 pi
        n = (m_g - m_response) * s_s / (2 * np.pi)
        assert abs(n - round(n)) < 1e-9, "m_response must give the stator the same blade phase as m_g"
        assert abs(m_response * s_s) <= np.pi + 1e-9, "the r = 0 mode has |m s| <= pi"
        d = acoustic_discriminant(omega_wake, m_response, M * np.cos(xi), 0.0)
        assert bool(response_cut_on) == bool(d > 0), "cut on or not: compare the frequency with the cut-off frequency"
    test_q4_physics(omega_wake, m_response, response_cut_on, params)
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
    """), code(SETUP.format(n=3)), code("""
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
    """, """
    # HIDDEN
    def test_q1_dispersion(k_down, k_up, k_vort, omega, M_x, M_y, params, STUDENT_ID):
        assert params == draw_parameters(STUDENT_ID, 3), "params must be the ones drawn for your STUDENT_ID"
        for name, k in (("k_down", k_down), ("k_up", k_up)):
            res = (omega + M_x * k) ** 2 - k**2
            assert abs(res) < 1e-9 * omega**2, f"{name} does not satisfy the convected wave equation"
        assert abs(omega + M_x * k_vort) < 1e-9 * omega, "the vorticity wave must be frozen in the flow"
        ref = noise_waves.interaction_wavenumbers(params["mach"])
        check("(k_down, k_up, k_vort)", np.array([k_down, k_up, k_vort], float), np.array(ref), rtol=1e-9)
    test_q1_dispersion(k_down, k_up, k_vort, omega, M_x, M_y, params, STUDENT_ID)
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
    """, """
    # HIDDEN
    def test_q2_round_trip(period, params):
        kd, ku, _ = noise_waves.interaction_wavenumbers(params["mach"])
        # round-trip phase (ku - kd) * period must be one full turn
        assert abs(abs((ku - kd) * period) - 2 * np.pi) < 1e-9, "the round-trip phase over one period must be 2 pi"
        check("period", period, noise_waves.gap_period(params["mach"])["acoustic"], rtol=1e-9)
    test_q2_round_trip(period, params)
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
    """, """
    # HIDDEN
    def test_q3_reference(ratio, params):
        M, gap = params["mach"], params["gap"]
        iso = noise.downstream_amplitude(M, gap, coupled=False)
        assert abs(noise.downstream_amplitude(M, gap + 0.37, coupled=False) - iso) < 1e-9 * abs(iso), \\
            "internal check: the isolated stator must not depend on the gap"
        check("ratio", ratio, abs(noise.downstream_amplitude(M, gap, coupled=True)) / abs(iso), rtol=1e-6)
    test_q3_reference(ratio, params)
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
    """, """
    # HIDDEN
    def test_q4_exponential(attenuation, params, stator):
        g = np.array([0.1, 0.4, 0.9])
        a = np.array([float(attenuation(x)) for x in g])
        # exponential decay: a(g1 + g2) = a(g1) a(g2)
        assert abs(float(attenuation(0.5)) - a[0] * float(attenuation(0.4))) < 1e-9, "the decay must be exponential"
        ref = [noise_waves.evanescent_attenuation(params["mach"], x, 2 * np.pi / stator.spacing) for x in g]
        check("attenuation", a, np.array(ref), rtol=1e-9)
    test_q4_exponential(attenuation, params, stator)
    """])

A3 += question("q5", 4, r"""
    **Question 5 (written).** (a) Explain why the coupled amplitude oscillates with the gap and
    what sets its period. (b) Why do the decaying modes barely matter once the gap exceeds a
    fraction of a chord (use your `attenuation`)? (c) Where would the single-mode model of this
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
    short report. The package does the wave system; the physics and the interpretation are yours.
    """), code(SETUP.format(n=4)), code("""
    from rowcouple.response import stability
    from rowcouple.flow.configurations import I_ROTOR, configuration_I

    system = configuration_I(delta=params["delta"])
    ROTOR = I_ROTOR   # the rotor's row index in configuration I (stator 1, rotor, stator 2)
    lam = 1.0
    betas = np.arange(-60.0, 181.0, 30.0)   # IBPAs of the rotor, [deg]
    """)]

A4 += question("q1", 2, r"""
    **Question 1.** Compute the NC and AC roots of the rotor over `betas` at reduced frequency
    `lam` (functions of `rowcouple.response.stability`), and store the root arrays $i\omega/\omega_u$ as
    `nc_root` and `ac_root`.
    """, """
    # BEGIN SOLUTION
    couplings = stability.coupled_sweep(system, ROTOR, lam, betas)
    nc = stability.nc_roots(system, ROTOR, lam, betas, couplings=couplings)
    ac = stability.ac_roots(system, ROTOR, lam, betas, couplings=couplings)
    nc_root, ac_root = np.asarray(nc.root), np.asarray(ac.root)
    # END SOLUTION
    """, ["""
    def test_q1_public(nc_root, ac_root, betas):
        assert nc_root is not Ellipsis and ac_root is not Ellipsis, "nc_root and ac_root are not computed yet"
        assert np.shape(nc_root) == np.shape(betas) == np.shape(ac_root), "one root per interblade phase angle"
        assert np.iscomplexobj(nc_root), "the roots i omega / omega_u are complex"
    test_q1_public(nc_root, ac_root, betas)
    """, """
    # HIDDEN
    def test_q1_physics(nc_root, ac_root, system, betas, params, STUDENT_ID):
        from rowcouple.flow.configurations import configuration_I
        assert params == draw_parameters(STUDENT_ID, 4), "params must be the ones drawn for your STUDENT_ID"
        assert system == configuration_I(delta=params["delta"]), "system must be configuration I at your delta"
        from rowcouple.flow.kinematics import wave_kinematics
        cut = np.array([bool(np.ravel(wave_kinematics(system, 1, 1.0, b).cut_on[1])[0]) for b in betas])
        # outside the cut-on window no wave reaches the neighbours: AC must equal NC
        assert (~cut).any() and np.allclose(np.asarray(ac_root)[~cut], np.asarray(nc_root)[~cut], rtol=1e-9, atol=1e-12), \\
            "where the acoustic mode is cut off, AC and NC must coincide"
        assert np.all(np.real(nc_root) < 0), "the isolated rotor is stable at every beta here"
        cs = stability.coupled_sweep(system, 1, 1.0, betas)
        check("nc_root", nc_root, stability.nc_roots(system, 1, 1.0, betas, couplings=cs).root, rtol=1e-8)
        check("ac_root", ac_root, stability.ac_roots(system, 1, 1.0, betas, couplings=cs).root, rtol=1e-8)
    test_q1_physics(nc_root, ac_root, system, betas, params, STUDENT_ID)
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
    test_q2_public(least_stable_beta, ac_minus_nc, betas)
    """, """
    # HIDDEN
    def test_q2_consistent(least_stable_beta, ac_minus_nc, ac_root, nc_root, betas):
        check("ac_minus_nc", np.asarray(ac_minus_nc, float), np.real(ac_root) - np.real(nc_root), rtol=1e-9, atol=1e-14)
        assert float(least_stable_beta) == float(betas[np.argmax(np.real(ac_root))]), \\
            "least_stable_beta is not where Re(root) of AC is largest"
    test_q2_consistent(least_stable_beta, ac_minus_nc, ac_root, nc_root, betas)
    """])

A4 += question("q3", 2, r"""
    **Question 3.** Plot $\mathrm{Re}$ and $\mathrm{Im}$ of both root sets against $\beta$ and
    shade the cut-on window. Store `window` = the tuple of the rotor's resonant IBPAs (degrees).
    """, """
    import matplotlib.pyplot as plt
    from rowcouple.isolated.linsub import resonant_ibpa_deg
    rotor = system[ROTOR]
    # BEGIN SOLUTION
    window = resonant_ibpa_deg(rotor.spacing / rotor.chord, rotor.stagger_deg, rotor.mach, lam)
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
    """, """
    # HIDDEN
    def test_q3_window(window, system):
        from rowcouple.flow.modes import acoustic_discriminant
        rotor = system[1]
        for b in map(float, window):
            m = np.radians(b) / rotor.spacing
            d = acoustic_discriminant(rotor.mach * 1.0 / rotor.chord, m, rotor.mach_axial, rotor.mach_tangential_relative)
            assert abs(d) < 1e-9 * (1 + m * m), "each end of the window is where the axial wavenumber is a double root"
    test_q3_window(window, system)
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

if __name__ == "__main__":
    for folder, name, cells in ASSIGNMENTS:
        print(write(folder, name, cells))
