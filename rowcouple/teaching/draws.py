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

__all__ = ["draw_parameters", "parameter_ranges"]

# Ranges per assignment: name -> (low, high, decimals). Values are drawn uniformly
# and rounded, so a student can type them into a hand calculation.
_RANGES = {
    1: {
        "solidity": (1.2, 1.6, 2),
        "stagger_deg": (0.0, 60.0, 0),
        "mach": (0.3, 0.8, 2),
        "reduced_frequency": (0.6, 1.4, 2),
        "mass_ratio": (120.0, 300.0, 0),
        "radius_of_gyration": (0.3, 0.5, 2),
        "damping": (0.002, 0.01, 3),
        "elastic_axis": (0.3, 0.5, 2),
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


def parameter_ranges(assignment: int) -> dict:
    """The ``{name: (low, high)}`` ranges that :func:`draw_parameters` draws from."""
    if assignment not in _RANGES:
        raise ValueError(f"assignment must be one of {sorted(_RANGES)}, got {assignment!r}")
    return {k: (lo, hi) for k, (lo, hi, _) in _RANGES[assignment].items()}


def _seed(student_id, assignment):
    text = f"rowcouple-assignment-{assignment}:{str(student_id).strip().lower()}"
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "little")


def _kaji_okazaki_resonant(mach, margin_deg=3.0):
    """True when ``mach`` lies within ``margin_deg`` of an acoustic resonance of Fig. 2's case."""
    from rowcouple.response.noise_waves import is_resonant
    return bool(is_resonant(mach, tol_deg=margin_deg))


def draw_parameters(student_id, assignment: int) -> dict:
    """Parameters of one student's case, drawn from a seed made of the id.

    Parameters
    ----------
    student_id : str or int
        Anything that identifies the student (case and surrounding blanks ignored).
    assignment : int
        1 to 4, see ``assignments/README.md``.

    Returns
    -------
    dict
        Floats keyed by parameter name; ranges in :func:`parameter_ranges`.
        For assignment 3 the Mach number is redrawn until it is at least 3 deg of
        interblade phase away from an acoustic resonance of the stator (where the
        linear theory is singular).
    """
    if str(student_id).strip() == "":
        raise ValueError("student_id must be a non-empty string (your student number)")
    ranges = _RANGES.get(assignment)
    if ranges is None:
        raise ValueError(f"assignment must be one of {sorted(_RANGES)}, got {assignment!r}")
    rng = np.random.default_rng(_seed(student_id, assignment))
    for _ in range(100):
        out = {}
        for name, (lo, hi, dec) in ranges.items():
            out[name] = float(round(rng.uniform(lo, hi), dec))
        if assignment != 3 or not _kaji_okazaki_resonant(out["mach"]):
            return out
    raise RuntimeError("could not draw a non-resonant case")  # pragma: no cover
