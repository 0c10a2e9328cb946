r"""Every student's own case: parameters drawn from a seed made of the student's ID.

The draw is deterministic: the same ``(student_id, assignment)`` always gives the
same parameters, on any machine, so two students' answers differ and cannot be
copied.

Example
-------
>>> p = draw_parameters("student-7", 1)
>>> p == draw_parameters("student-7", 1)
True
"""

from __future__ import annotations

import hashlib

import numpy as np

__all__ = ["draw_parameters", "parameter_ranges", "premises"]

# Ranges per assignment: name -> (low, high, decimals). Values are drawn uniformly
# and rounded, so a student can type them into a hand calculation. Assignment 1's
# mass ratio and damping are not drawn uniformly but chosen from the drawn cascade so
# that the questions' premises hold (see _draw_1); their ranges are bounds.
_RANGES = {
    1: {
        "solidity": (1.0, 1.6, 2),
        "stagger_deg": (0.0, 60.0, 0),
        "mach": (0.3, 0.8, 2),
        "reduced_frequency": (0.2, 1.6, 2),
        "mass_ratio": (100.0, 200000.0, 0),
        "radius_of_gyration": (0.3, 0.5, 2),
        "damping": (1e-5, 0.05, 5),
        "elastic_axis": (0.0, 0.5, 2),
    },
    2: {
        "solidity": (1.2, 1.6, 2),
        "stagger_deg": (10.0, 60.0, 0),
        "mach": (0.4, 0.85, 2),
        "reduced_frequency": (0.6, 1.6, 2),
        "stator_solidity": (1.3, 1.7, 2),
    },
    3: {
        "mach": (0.3, 0.7, 3),
        "gap": (0.1, 1.0, 2),
    },
    4: {
        "delta": (0.0, 0.9, 3),
    },
}

# Assignment 1's cascades (solidity, stagger [deg], Mach, reduced frequency, elastic axis):
# drawn once from the ranges of the flat-plate cascade where some IBPAs have Im C > 0
# (a torsional flutter is possible) and at least three do not, so that question 3 has
# flutter and stability to tell apart. Each student gets one, with a blade of their own.
_A1_CASCADES = (
    (1.32, 26.0, 0.63, 0.22, 0.22),
    (1.41, 35.0, 0.51, 0.2, 0.4),
    (1.37, 10.0, 0.77, 0.23, 0.15),
    (1.55, 11.0, 0.77, 1.3, 0.32),
    (1.04, 36.0, 0.73, 1.08, 0.16),
    (1.08, 47.0, 0.51, 0.46, 0.38),
    (1.43, 43.0, 0.73, 1.57, 0.14),
    (1.17, 16.0, 0.76, 1.02, 0.09),
    (1.19, 34.0, 0.79, 0.97, 0.44),
    (1.47, 57.0, 0.8, 0.88, 0.07),
    (1.44, 21.0, 0.77, 1.57, 0.28),
    (1.03, 56.0, 0.8, 1.23, 0.22),
    (1.32, 32.0, 0.4, 0.43, 0.39),
    (1.09, 54.0, 0.48, 0.53, 0.33),
    (1.18, 15.0, 0.77, 1.04, 0.08),
    (1.02, 46.0, 0.58, 0.32, 0.29),
    (1.42, 28.0, 0.71, 0.89, 0.15),
    (1.08, 25.0, 0.64, 0.21, 0.2),
    (1.43, 55.0, 0.76, 1.02, 0.18),
    (1.35, 51.0, 0.68, 0.33, 0.38),
    (1.27, 36.0, 0.79, 0.49, 0.08),
    (1.55, 43.0, 0.65, 0.45, 0.17),
    (1.49, 56.0, 0.55, 0.84, 0.45),
    (1.01, 15.0, 0.76, 1.53, 0.14),
    (1.52, 39.0, 0.77, 1.59, 0.38),
    (1.31, 38.0, 0.61, 0.2, 0.07),
    (1.42, 10.0, 0.73, 0.52, 0.04),
    (1.48, 49.0, 0.79, 0.23, 0.25),
    (1.19, 50.0, 0.8, 0.59, 0.0),
    (1.08, 47.0, 0.37, 0.32, 0.28),
    (1.47, 37.0, 0.6, 0.33, 0.29),
    (1.22, 29.0, 0.76, 1.47, 0.3),
    (1.39, 58.0, 0.64, 0.22, 0.02),
    (1.05, 45.0, 0.78, 0.53, 0.11),
    (1.45, 27.0, 0.32, 0.27, 0.49),
    (1.2, 47.0, 0.71, 0.23, 0.28),
    (1.21, 58.0, 0.46, 0.62, 0.33),
    (1.54, 39.0, 0.58, 0.37, 0.13),
    (1.48, 8.0, 0.77, 1.53, 0.32),
    (1.03, 21.0, 0.75, 1.02, 0.16),
)

# The premises that the questions state, as numbers (the questions quote them).
A1_COUPLING_MAX = 0.03        # |C/P| <= this at every IBPA ("the mass ratio is large")
A1_ESTIMATE_CLOSE = 0.05      # |first-order - exact| <= this * max |Re root|
A3_ATTENUATION_MAX = 0.2      # the next stator mode decays to at most this over the gap
SALT_VARIABLE = "ROWCOUPLE_SALT"


def parameter_ranges(assignment: int) -> dict:
    """The ``{name: (low, high)}`` ranges that :func:`draw_parameters` draws from."""
    if assignment not in _RANGES:
        raise ValueError(f"assignment must be one of {sorted(_RANGES)}, got {assignment!r}")
    return {k: (lo, hi) for k, (lo, hi, _) in _RANGES[assignment].items()}


def _salt():
    """The term's salt: a new one gives every student new parameters (docs/teaching.md)."""
    import os
    return os.environ.get(SALT_VARIABLE, "")


def _seed(student_id, assignment, salt=None):
    salt = _salt() if salt is None else salt
    text = f"rowcouple-assignment-{assignment}:{str(student_id).strip().lower()}"
    if salt:
        text = f"{salt}:{text}"
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "little")


def _uniform(rng, ranges, names):
    return {k: float(round(rng.uniform(ranges[k][0], ranges[k][1]), ranges[k][2])) for k in names}


# ------------------------------------------------------------------ assignment 1
def _a1_case(p):
    """The IBPAs and the isolated-row coefficients the notebook gives the student."""
    from rowcouple.coupling.system import isolated_row_coefficients
    from rowcouple.isolated.linsub import resonant_ibpa_deg
    s_c = 1.0 / p["solidity"]
    edges = resonant_ibpa_deg(s_c, p["stagger_deg"], p["mach"], p["reduced_frequency"])
    betas = np.array([b for b in np.arange(-165.0, 181.0, 15.0) if min(abs(b - e) for e in edges) > 2.0])
    C = np.array([isolated_row_coefficients(s_c, p["stagger_deg"], p["mach"], p["reduced_frequency"],
                                            np.radians(b), p["elastic_axis"])[0, 0] for b in betas])
    return betas, C


def premises_1(p, case=None) -> dict:
    """Assignment 1's premises: ``{premise: holds}``."""
    from rowcouple.response.eigenproblem import isolated_roots
    from rowcouple.response.structure import inertia_parameter
    betas, C = case if case is not None else _a1_case(p)
    P = inertia_parameter(p["reduced_frequency"], p["radius_of_gyration"], p["mass_ratio"])
    re = isolated_roots(C, p["reduced_frequency"], p["radius_of_gyration"], p["mass_ratio"], p["damping"]).root.real
    est = C.imag / (2 * P) - p["damping"]
    scale = np.max(np.abs(re))
    return {
        "some IBPAs flutter and some do not (question 3)": bool((re > 0).any() and (re < 0).any()),
        "no root on the stability boundary": bool(np.min(np.abs(re)) > 1e-3 * scale),
        f"|C/P| <= {A1_COUPLING_MAX} at every IBPA (question 4)": bool(np.max(np.abs(C)) / P <= A1_COUPLING_MAX),
        f"first-order estimate within {A1_ESTIMATE_CLOSE:.0%} of max |Re root| (question 4)":
            bool(np.max(np.abs(est - re)) <= A1_ESTIMATE_CLOSE * scale),
        "damping small (g << 1)": bool(p["damping"] <= 0.05),
    }


def _draw_1(rng):
    from rowcouple.response.structure import inertia_parameter
    r = _RANGES[1]
    cascade = _A1_CASCADES[int(rng.integers(len(_A1_CASCADES)))]
    p = dict(zip(("solidity", "stagger_deg", "mach", "reduced_frequency", "elastic_axis"), map(float, cascade)))
    p.update(_uniform(rng, r, ["radius_of_gyration"]))
    target, share = rng.uniform(0.008, 0.024), rng.uniform(0.3, 0.7)
    case = _a1_case(p)
    C = case[1]
    unit = inertia_parameter(p["reduced_frequency"], p["radius_of_gyration"], 1.0)
    p["mass_ratio"] = float(round(np.max(np.abs(C)) / (target * unit)))
    P = unit * p["mass_ratio"]
    p["damping"] = float(round(max(share * np.max(C.imag) / (2 * P), 0.0), 5))
    p = {k: p[k] for k in r}                     # the order of the ranges
    return p, case


# ------------------------------------------------------------------ assignment 2
def premises_2(p) -> dict:
    from rowcouple.isolated.linsub import resonant_ibpa_deg
    M, xi = p["mach"], np.radians(p["stagger_deg"])
    s_r, s_s = 1 / p["solidity"], 1 / p["stator_solidity"]
    w = resonant_ibpa_deg(s_r, p["stagger_deg"], M, p["reduced_frequency"])
    m = np.radians(0.5 * (w[0] + w[1])) / s_r
    phase = np.degrees(m * s_s)
    frac = (phase + 180.0) % 360.0
    m_g = 2 * np.pi / s_r
    omega_wake = m_g * M * np.sin(xi)
    r_w = np.round(m_g * s_s / (2 * np.pi))
    m_resp = m_g - 2 * np.pi * r_w / s_s
    d = omega_wake**2 - (1 - (M * np.cos(xi))**2) * m_resp**2
    return {
        "the cut-on window lies inside (-178, 178) deg and is wider than 5 deg (question 1)":
            bool(-178 < w[0] < w[1] < 178 and w[1] - w[0] > 5),
        "the stator's phase is not within 1 deg of +-180 (question 3)": bool(1.0 < frac < 359.0),
        "the wake's response mode is not near its cut-on boundary (question 4)":
            bool(abs(d) > 0.05 * omega_wake**2),
        "the response mode's r is unambiguous (question 4)": bool(abs(abs(m_resp * s_s) - np.pi) > 1e-2),
    }


# ------------------------------------------------------------------ assignment 3
def _kaji_okazaki_resonant(mach, margin_deg=3.0):
    """True when ``mach`` lies within ``margin_deg`` of an acoustic resonance of Fig. 2's case."""
    from rowcouple.response.noise_waves import is_resonant
    return bool(is_resonant(mach, tol_deg=margin_deg))


def premises_3(p) -> dict:
    from rowcouple.flow.configurations import kaji_okazaki_pair
    from rowcouple.flow.modes import acoustic_discriminant
    from rowcouple.response import noise_waves as noise
    M, gap = p["mach"], p["gap"]
    stator = kaji_okazaki_pair(M, gap)[1]
    omega = noise.wake_harmonic(M).stator_frequency
    m = 2 * np.pi / stator.spacing
    d = acoustic_discriminant(omega, m, stator.mach_axial, stator.mach_tangential_relative)
    att = noise.evanescent_attenuation(M, gap, m)
    return {
        "3 deg away from an acoustic resonance": not _kaji_okazaki_resonant(M),
        "the next stator mode is cut off, clear of its boundary (question 4)": bool(d < -0.05 * omega**2),
        f"the next mode decays to <= {A3_ATTENUATION_MAX} over the gap (question 5)":
            bool(att <= A3_ATTENUATION_MAX),
    }


# ------------------------------------------------------------------ assignment 4
A4_BETAS = np.arange(-60.0, 181.0, 30.0)


def premises_4(p, sweep=None) -> dict:
    from rowcouple.flow.configurations import I_ROTOR, configuration_I
    from rowcouple.isolated.linsub import resonant_ibpa_deg
    from rowcouple.response import stability
    system = configuration_I(delta=p["delta"])
    cs = sweep if sweep is not None else stability.coupled_sweep(system, I_ROTOR, 1.0, A4_BETAS)
    nc = stability.nc_roots(system, I_ROTOR, 1.0, A4_BETAS, couplings=cs).root
    ac = stability.ac_roots(system, I_ROTOR, 1.0, A4_BETAS, couplings=cs).root
    rotor = system[I_ROTOR]
    w = resonant_ibpa_deg(rotor.spacing / rotor.chord, rotor.stagger_deg, rotor.mach, 1.0)
    top = np.sort(ac.real)[::-1]
    change = np.abs(ac.real - nc.real)
    return {
        "the isolated rotor is stable at every IBPA": bool(np.all(nc.real < 0)),
        "no IBPA within 1 deg of the window's ends": bool(np.min(np.abs(A4_BETAS[:, None] - np.array(w))) > 1.0),
        "the least stable AC root is clear of the next (question 2)": bool(top[0] - top[1] > 1e-5),
        "the stators change the margin somewhere (question 2)": bool(change.max() > 1e-5),
        "some IBPAs lie outside the cut-on window": bool(((A4_BETAS < w[0]) | (A4_BETAS > w[1])).any()),
    }


def premises(assignment: int, params: dict) -> dict:
    """``{premise: holds}`` for one drawn case: each question's premises, as checks."""
    return {1: premises_1, 2: premises_2, 3: premises_3, 4: premises_4}[assignment](params)


def draw_parameters(student_id, assignment: int, salt=None) -> dict:
    """Parameters of one student's case, drawn from a seed made of the id.

    Parameters
    ----------
    student_id : str or int
        Anything that identifies the student (case and surrounding blanks ignored).
    assignment : int
        1 to 4, see ``docs/teaching.md``.
    salt : str, optional
        The term's salt (default: the environment variable ``ROWCOUPLE_SALT``, empty
        if unset); a new salt gives every student a new case.

    Returns
    -------
    dict
        Floats keyed by parameter name; bounds in :func:`parameter_ranges`. The draw is
        repeated from the same seed until every premise of the assignment's questions
        holds (:func:`premises`).
    """
    if str(student_id).strip() == "":
        raise ValueError("student_id must be a non-empty string (your student number)")
    ranges = _RANGES.get(assignment)
    if ranges is None:
        raise ValueError(f"assignment must be one of {sorted(_RANGES)}, got {assignment!r}")
    rng = np.random.default_rng(_seed(student_id, assignment, salt))
    for _ in range(200):
        if assignment == 1:
            out, case = _draw_1(rng)
            if all(lo <= out[k] <= hi for k, (lo, hi) in parameter_ranges(1).items()) \
                    and all(premises_1(out, case).values()):
                return out
            continue
        out = _uniform(rng, ranges, list(ranges))
        if all(premises(assignment, out).values()):
            return out
    raise RuntimeError("could not draw a case whose premises hold")  # pragma: no cover
