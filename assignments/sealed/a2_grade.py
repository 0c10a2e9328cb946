"""Sealed grader of assignment 2 (runs in a fresh process; ships in the autograder zip only)."""
import numpy as np

from rowcouple.flow.kinematics import reduce_ibpa_deg, row_frequency
from rowcouple.flow.modes import acoustic_discriminant
from rowcouple.isolated.linsub import resonant_ibpa_deg

ASSIGNMENT = 2
_B = np.linspace(-179.5, 179.5, 360)
QUESTIONS = {
    "q1": {"points": 2, "values": ["beta_window"], "rtol": 1e-6,
           "forbidden": ["resonant_ibpa_deg", "resonant_ibpa_rad", "acoustic_discriminant"]},
    "q2": {"points": 2, "values": [], "probes": {"cut_on": [(_B.tolist(),), (0.0,)]},
           "forbidden": ["acoustic_discriminant", "axial_wavenumbers", "wave_kinematics", "is_cut_on"]},
    "q3": {"points": 2, "values": ["omega_stator", "lam_stator", "beta_stator_deg", "r_stator"], "rtol": 1e-6,
           "forbidden": ["row_frequency", "reduce_ibpa_deg", "wave_kinematics"]},
    "q4": {"points": 2, "values": ["omega_wake", "m_response", "response_cut_on"], "rtol": 1e-6,
           "forbidden": ["row_frequency", "reduce_ibpa_deg", "acoustic_discriminant", "wave_kinematics"]},
}


def grade(a, p, v):
    M, xi = p["mach"], np.radians(p["stagger_deg"])
    s_r, s_s = 1 / p["solidity"], 1 / p["stator_solidity"]
    lam = p["reduced_frequency"]
    omega = lam * M
    window = tuple(float(x) for x in resonant_ibpa_deg(s_r, p["stagger_deg"], M, lam))
    v["q1"].check("beta_window", _tuple(a["beta_window"], 2), np.array(window), rtol=1e-6)
    # q2: the student's cut_on over a sweep of beta, against the sign of the discriminant
    d = acoustic_discriminant(omega, np.radians(_B) / s_r, M * np.cos(xi), M * np.sin(xi))
    pr = a["cut_on"]
    keep = np.abs(d) > 1e-6
    if isinstance(pr, dict) and not pr["used"] and not pr["error"] and isinstance(pr["values"][0], np.ndarray) \
            and np.shape(pr["values"][0]) == _B.shape:
        pr = dict(pr, values=[pr["values"][0][keep], pr["values"][1]])
    d0 = acoustic_discriminant(omega, 0.0, M * np.cos(xi), M * np.sin(xi))
    v["q2"].probe("cut_on", pr, [d[keep] > 0, bool(d0 > 0)], kind="exact")
    # q3: frames at the middle of the window
    m = np.radians(0.5 * (window[0] + window[1])) / s_r
    U_r = -M * np.sin(xi)
    om_s = float(row_frequency(omega, m, U_r, 0.0))
    b, r = reduce_ibpa_deg(np.degrees(m * s_s))
    for name, ref in (("omega_stator", om_s), ("lam_stator", om_s / (M * np.cos(xi))),
                      ("beta_stator_deg", float(b))):
        v["q3"].check(name, a[name], ref, rtol=1e-6)
    v["q3"].equal("r_stator", a["r_stator"], int(r), what="mode index")
    # q4: the wake's mode in the stator
    m_g = 2 * np.pi / s_r
    om_w = float(row_frequency(0.0, m_g, U_r, 0.0))
    r_w = np.round(m_g * s_s / (2 * np.pi))
    m_resp = m_g - 2 * np.pi * r_w / s_s
    v["q4"].check("omega_wake", a["omega_wake"], om_w, rtol=1e-6)
    v["q4"].check("m_response", a["m_response"], float(m_resp), rtol=1e-6, atol=1e-9)
    v["q4"].equal("response_cut_on", a["response_cut_on"],
                  bool(acoustic_discriminant(om_w, m_resp, M * np.cos(xi), 0.0) > 0), what="True/False")


def _tuple(x, n):
    """A pair given as a tuple, list or array, as an array (the comparison then names the entry)."""
    if isinstance(x, (tuple, list, np.ndarray)) and len(x) == n:
        try:
            return np.array([float(e) for e in x])
        except (TypeError, ValueError):
            return x
    return x
