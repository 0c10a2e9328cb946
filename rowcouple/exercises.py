"""Checkers for notebook exercises: they say what is wrong, never what the answer is.

Each checker takes the student's answer (None if not answered yet) and returns a
short message: ``"Not answered yet ..."``, ``"Correct ..."`` or what to look at
again. The expected values are computed from the package, so they follow it.
"""

from __future__ import annotations

import numpy as np

from . import reconstruction as _rc
from .configurations import configuration_I
from .kinematics import wave_kinematics
from .variants import resolve_variant

__all__ = ["check_scan_row", "check_trailing_edge_phases"]


def check_scan_row(variant, fig3_unstable, fig6_unstable_to, grid=_rc.COARSE, slots=None):
    """Exercise 1 of notebook 11: one row of the reference-point scan, repeated by hand.

    Parameters
    ----------
    variant : Variant
        The assignment the student built.
    fig3_unstable : sequence of float or None
        The unstable AC IBPAs of the configuration-I rotor on the 15° grid, [deg]
        (an empty list if there are none).
    fig6_unstable_to : float or None
        The largest delta/c of the run of unstable gaps starting at 0 on the coarse
        grid (delta every 0.1, beta every 5°), or ``float("nan")`` if the rotor is stable at
        delta = 0, [chord].
    grid : rowcouple.reconstruction.ScanGrid
    slots : sequence of str, optional
        The trailing-edge slots the exercise asks for (any assignment if None).

    Returns
    -------
    str
    """
    if variant is None or fig3_unstable is None or fig6_unstable_to is None:
        return ("Not answered yet. Build the Variant, pass it as variant= to the AC roots over the "
                "15° grid, then take the least stable root over beta at each delta.")
    try:
        v = resolve_variant(variant)
    except ValueError as exc:
        return f"The variant is not valid: {exc}"
    if v.is_faithful:
        return "That is the faithful assignment (all leading edge); choose one with a trailing-edge slot."
    if slots is not None and set(v.trailing_edge_slots) != set(slots):
        return (f"That variant puts {v.label}; the exercise asks for exactly the slots {tuple(slots)} at the "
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
    """Exercise 2 of notebook 11: the two parts of the trailing-edge phase of the rotor's A+.

    Parameters
    ----------
    tangential_deg : float or None
        :math:`m\\,c\\sin\\xi` for the configuration-I rotor at ``beta_deg``, [deg].
    axial_deg : float or None
        :math:`k^+ c\\cos\\xi` at the same IBPA, [deg].

    Returns
    -------
    str
    """
    if tangential_deg is None or axial_deg is None:
        return ("Not answered yet. The trailing edge sits c cos(xi) downstream and c sin(xi) along y of the "
                "leading edge; m = beta/s and k+ come from the wave kinematics.")
    system = configuration_I()
    rotor = system[1]
    kin = wave_kinematics(system, 1, 1.0, ibpa_deg_j=beta_deg)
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

