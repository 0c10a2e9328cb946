"""Sealed grader of assignment 4 (runs in a fresh process; ships in the autograder zip only)."""
import numpy as np

from rowcouple.flow.configurations import I_ROTOR, configuration_I
from rowcouple.isolated.linsub import resonant_ibpa_deg
from rowcouple.response import stability
from rowcouple.response.eigenproblem import single_row_gamma

ASSIGNMENT = 4
BETAS = np.arange(-60.0, 181.0, 30.0)
_C = [0.31 + 0.12j, -0.27 + 0.05j, 0.02 - 0.33j, 1.1 + 0.4j]
QUESTIONS = {
    "q1": {"points": 2, "values": ["nc_root", "ac_root"], "rtol": 1e-6,
           "probes": {"row_roots": [(_C, 1.0, 0.4, 200.0, 0.005), (_C, 0.7, 0.3, 900.0, 0.0),
                                    (0.2 - 0.1j, 1.3, 0.5, 150.0, 0.01)]},
           "forbidden": ["nc_roots", "ac_roots", "dc_roots", "single_row_gamma", "isolated_roots",
                         "aerodynamic_coupling_roots", "eigen_root", "from_gamma"]},
    "q2": {"points": 2, "values": ["least_stable_beta", "ac_minus_nc"], "rtol": 1e-6, "forbidden": []},
    "q3": {"points": 2, "values": ["window"], "rtol": 1e-6,
           "forbidden": ["resonant_ibpa_deg", "resonant_ibpa_rad", "acoustic_discriminant"]},
}


def _roots(C, lam, r, mu, g):
    return 1j / np.sqrt(single_row_gamma(np.asarray(C), lam, r, mu, g))


def grade(a, p, v):
    system = configuration_I(delta=p["delta"])
    cs = stability.coupled_sweep(system, I_ROTOR, 1.0, BETAS)
    nc = np.asarray(stability.nc_roots(system, I_ROTOR, 1.0, BETAS, couplings=cs).root)
    ac = np.asarray(stability.ac_roots(system, I_ROTOR, 1.0, BETAS, couplings=cs).root)
    v["q1"].check("nc_root", a["nc_root"], nc, rtol=1e-6)
    v["q1"].check("ac_root", a["ac_root"], ac, rtol=1e-6)
    v["q1"].probe("row_roots", a["row_roots"], [_roots(*x) for x in QUESTIONS["q1"]["probes"]["row_roots"]])
    v["q2"].check("least_stable_beta", a["least_stable_beta"], float(BETAS[np.argmax(ac.real)]), rtol=1e-9)
    v["q2"].check("ac_minus_nc", a["ac_minus_nc"], ac.real - nc.real, rtol=1e-6, atol=1e-9)
    rotor = system[I_ROTOR]
    w = resonant_ibpa_deg(rotor.spacing / rotor.chord, rotor.stagger_deg, rotor.mach, 1.0)
    got = a["window"]
    if isinstance(got, (tuple, list)) and len(got) == 2:
        got = np.array([float(x) for x in got]) if all(isinstance(x, (int, float)) for x in got) else got
    v["q3"].check("window", got, np.array([float(x) for x in w]), rtol=1e-6)
