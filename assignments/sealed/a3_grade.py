"""Sealed grader of assignment 3 (runs in a fresh process; ships in the autograder zip only)."""
import numpy as np

from rowcouple.flow.configurations import kaji_okazaki_pair
from rowcouple.response import noise, noise_waves

ASSIGNMENT = 3
_G = [(0.0,), (0.1,), (0.45,), (0.9,), ([0.2, 0.5, 1.3],)]
QUESTIONS = {
    "q1": {"points": 2, "values": ["k_down", "k_up", "k_vort"], "rtol": 1e-6,
           "forbidden": ["interaction_wavenumbers", "axial_wavenumbers"]},
    "q2": {"points": 2, "values": ["period"], "rtol": 1e-6,
           "forbidden": ["gap_period", "interaction_wavenumbers", "axial_wavenumbers"]},
    "q3": {"points": 2, "values": ["ratio"], "rtol": 1e-5, "forbidden": []},
    "q4": {"points": 2, "values": [], "rtol": 1e-6, "probes": {"attenuation": _G},
           "forbidden": ["evanescent_attenuation", "axial_wavenumbers"]},
}


def grade(a, p, v):
    M, gap = p["mach"], p["gap"]
    kd, ku, kv = noise_waves.interaction_wavenumbers(M)
    for name, ref in (("k_down", kd), ("k_up", ku), ("k_vort", kv)):
        v["q1"].check(name, a[name], ref, rtol=1e-6)
    v["q2"].check("period", a["period"], noise_waves.gap_period(M)["acoustic"], rtol=1e-6)
    iso = noise.downstream_amplitude(M, gap, coupled=False)
    v["q3"].check("ratio", a["ratio"], abs(noise.downstream_amplitude(M, gap, coupled=True)) / abs(iso), rtol=1e-5)
    stator = kaji_okazaki_pair(M, gap)[1]
    m = 2 * np.pi / stator.spacing
    refs = [np.array([noise_waves.evanescent_attenuation(M, x, m) for x in g]) if isinstance(g, list)
            else noise_waves.evanescent_attenuation(M, g, m) for (g,) in _G]
    v["q4"].probe("attenuation", a["attenuation"], refs, rtol=1e-6)
