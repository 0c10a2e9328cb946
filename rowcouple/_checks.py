"""Input validation shared by every public function.

Each check raises :class:`ValueError` naming the parameter and its valid range,
so that bad input never fails silently deep inside a linear solve.
"""

from __future__ import annotations

import math

import numpy as np


def finite(name: str, value) -> float:
    """Return ``value`` as a float, rejecting NaN, inf and non-numbers."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return x


def positive(name: str, value) -> float:
    x = finite(name, value)
    if x <= 0.0:
        raise ValueError(f"{name} must be > 0, got {x!r}")
    return x


def nonnegative(name: str, value) -> float:
    x = finite(name, value)
    if x < 0.0:
        raise ValueError(f"{name} must be >= 0, got {x!r}")
    return x


def in_open_interval(name: str, value, lo: float, hi: float) -> float:
    x = finite(name, value)
    if not (lo < x < hi):
        raise ValueError(f"{name} must lie in ({lo:g}, {hi:g}), got {x!r}")
    return x


def mach(name: str, value) -> float:
    """Subsonic Mach number, 0 <= M < 1."""
    x = finite(name, value)
    if not (0.0 <= x < 1.0):
        raise ValueError(f"{name} must satisfy 0 <= {name} < 1 (subsonic flow), got {x!r}")
    return x


def finite_array(name: str, value) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite everywhere (no NaN or inf)")
    return a
