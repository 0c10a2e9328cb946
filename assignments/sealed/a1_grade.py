"""Sealed grader of assignment 1 (runs in a fresh process; ships in the autograder zip only).

QUESTIONS names what the kernel exports (values, and the student's functions with the
inputs at which they are called); grade() computes every reference from the parameters
drawn for the exported STUDENT_ID and compares, with the tolerance stated per question.
"""
import numpy as np

from rowcouple.response.eigenproblem import isolated_roots, single_row_gamma
from rowcouple.response.structure import inertia_parameter
from rowcouple.teaching.draws import _a1_case

ASSIGNMENT = 1
_C = [0.31 + 0.12j, -0.27 + 0.05j, 0.02 - 0.33j, 1.1 + 0.4j]
QUESTIONS = {
    "q1": {"points": 2, "values": ["P"], "rtol": 1e-6,
           "probes": {"inertia": [(0.5, 0.3, 100.0), (1.7, 0.45, 230.0),
                                  ([0.5, 1.0, 2.0], [0.3, 0.4, 0.5], [100.0, 200.0, 50.0])]},
           "forbidden": ["inertia_parameter", "structural_coefficient"]},
    "q2": {"points": 2, "values": ["gamma"], "rtol": 1e-6,
           "probes": {"gamma_from": [(_C, 2.0, 0.0), (_C, 7.5, 0.01), (0.4 - 0.1j, 55.0, 0.003)]},
           "forbidden": ["single_row_gamma", "isolated_roots", "structural_coefficient"]},
    "q3": {"points": 2, "values": ["roots", "unstable"], "rtol": 1e-6,
           "forbidden": ["isolated_roots", "eigen_root", "from_gamma"]},
    "q4": {"points": 2, "values": ["estimate"], "rtol": 1e-6,
           "probes": {"damping_estimate": [(_C, 50.0, 0.004), (_C, 500.0, 0.0), (0.3 + 0.2j, 80.0, 0.01)]},
           "forbidden": []},
}


def _gamma(C, P, g):
    # single_row_gamma with lam = r = 1: P = pi/16 * mu
    return single_row_gamma(np.asarray(C), 1.0, 1.0, 16.0 * P / np.pi, g)


def grade(a, p, v):
    lam, r, mu, g = (p[k] for k in ("reduced_frequency", "radius_of_gyration", "mass_ratio", "damping"))
    betas, C = _a1_case(p)
    P = inertia_parameter(lam, r, mu)
    q = QUESTIONS
    v["q1"].check("P", a["P"], P, rtol=q["q1"]["rtol"])
    v["q1"].probe("inertia", a["inertia"],
                  [inertia_parameter(*map(np.asarray, x)) for x in q["q1"]["probes"]["inertia"]])
    v["q2"].check("gamma", a["gamma"], single_row_gamma(C, lam, r, mu, g), rtol=q["q2"]["rtol"])
    v["q2"].probe("gamma_from", a["gamma_from"],
                  [_gamma(*x) for x in q["q2"]["probes"]["gamma_from"]])
    ref = isolated_roots(C, lam, r, mu, g)
    v["q3"].check("roots", a["roots"], np.asarray(ref.root), rtol=q["q3"]["rtol"])
    v["q3"].equal("unstable", a["unstable"], ~np.asarray(ref.stable), what="True/False entries")
    v["q4"].check("estimate", a["estimate"], C.imag / (2 * P) - g, rtol=q["q4"]["rtol"])
    v["q4"].probe("damping_estimate", a["damping_estimate"],
                  [np.imag(np.asarray(c)) / (2 * pp) - gg for c, pp, gg in q["q4"]["probes"]["damping_estimate"]])
