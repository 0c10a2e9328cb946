"""Input validation shared by every public function.

Each check raises :class:`ValueError` naming the parameter and its valid range,
so that bad input never fails silently deep inside a linear solve.

Type rule: a number is a real number object (``int``, ``float``, a numpy real
scalar or 0-d array), never a string, bytes, ``None`` or a bool; an array is one
of integers or floats (or an object array holding only such numbers), never of
strings, bools, complex numbers or other objects: an array is refused exactly
when its elements would be as scalars, and nothing is silently converted (a
complex array does not lose its imaginary part). The wrong type raises
:class:`~rowcouple.base.errors.InputTypeError` (both a TypeError and a ValueError)
naming the parameter: ``mach='0.8'`` is refused, not parsed. Every numeric error
names its parameter.

Examples
--------
>>> finite("mach", 0.8)
0.8
>>> finite("mach", "0.8")
Traceback (most recent call last):
...
rowcouple.base.errors.InputTypeError: mach must be a real number, got '0.8' (a str)
"""

from __future__ import annotations

import math
import numbers
import operator

import numpy as np

from .errors import DomainError, InputTypeError

#: Largest magnitude of a phase (an inter-blade phase angle) in turns: beyond it a
#: float64 holds the phase to less than the 1e-7 deg that tells a resonance apart.
MAX_PHASE_TURNS = 1e5

_KIND = {"b": "boolean", "c": "complex", "U": "string", "S": "bytes", "M": "datetime",
         "m": "timedelta", "V": "structured", "O": "object"}


def _short(value, width=60):
    text = repr(value)
    return text if len(text) <= width else text[:width - 3] + "..."


def _numeric_type(name: str, value):
    """Raise InputTypeError unless ``value`` is a real number (see the type rule)."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InputTypeError(f"{name} must be a real number, got {value!r} (a {type(value).__name__})",
                             parameter=name)


def finite(name: str, value) -> float:
    """Return ``value`` as a float, rejecting NaN, inf and non-numbers."""
    _numeric_type(name, value)
    x = float(value)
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


def numeric_array(name: str, value) -> np.ndarray:
    """``value`` as a float array; strings, bytes, None and complex values are refused."""
    try:
        raw = np.asarray(value)
    except ValueError:  # ragged nesting
        raise InputTypeError(f"{name} must be a real number or array, got {value!r}",
                             parameter=name) from None
    if raw.dtype.kind == "O":
        for x in raw.ravel().tolist():
            if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Real):
                raise InputTypeError(
                    f"{name} must be a real number or array of real numbers, got an object array "
                    f"holding {x!r} (a {type(x).__name__})", parameter=name)
    elif raw.dtype.kind not in "iuf":
        raise InputTypeError(
            f"{name} must be a real number or array of real numbers, got a "
            f"{_KIND.get(raw.dtype.kind, str(raw.dtype))} array {_short(value)} (dtype {raw.dtype}); "
            f"it is refused, not converted", parameter=name)
    try:
        return np.asarray(raw, dtype=float)
    except OverflowError:  # an object array holding an int beyond float range
        raise ValueError(f"{name} must be finite everywhere, got an integer beyond the float range") \
            from None


def finite_array(name: str, value) -> np.ndarray:
    """``value`` as a float array with no NaN or inf (see the type rule)."""
    a = numeric_array(name, value)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite everywhere (no NaN or inf)")
    return a


def phase_array(name: str, value, half_period: float = 180.0) -> np.ndarray:
    """A finite phase array (``half_period`` 180 for degrees, pi for radians) of magnitude
    at most :data:`MAX_PHASE_TURNS` turns, named ``name`` (a DomainError beyond).

    >>> phase_array("ibpa_deg", [30.0, 400.0]).tolist()
    [30.0, 400.0]
    >>> phase_array("ibpa_deg", 1e300)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    rowcouple.base.errors.DomainError: ibpa_deg = 1e+300 exceeds the supported magnitude 3.6e+07: ...
    """
    a = finite_array(name, value)
    limit = MAX_PHASE_TURNS * 2.0 * half_period
    worst = float(np.max(np.abs(a))) if a.size else 0.0
    if worst > limit:
        raise DomainError(
            f"{name} = {worst:.6g} exceeds the supported magnitude {limit:.6g}: a phase of more than "
            f"{MAX_PHASE_TURNS:g} turns cannot be reduced to (-{half_period:g}, {half_period:g}] "
            f"accurately in double precision", parameter=name, value=worst, limit=limit)
    return a


def flag(name: str, value) -> bool:
    """A True/False switch (bool or numpy bool only)."""
    if not isinstance(value, (bool, np.bool_)):
        raise InputTypeError(f"{name} must be True or False, got {value!r}", parameter=name)
    return bool(value)


def finite_complex(name: str, value) -> complex:
    """A finite complex number (no strings: see the type rule)."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Complex):
        raise InputTypeError(f"{name} must be a number, got {value!r} (a {type(value).__name__})",
                             parameter=name)
    z = complex(value)
    if not (math.isfinite(z.real) and math.isfinite(z.imag)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return z


def index(name: str, value, n: int) -> int:
    """An integer index 0 <= value < n (bools and fractions refused), named ``name``.

    >>> index("j", 2, 3)
    2
    >>> index("j", 3, 3)
    Traceback (most recent call last):
    ...
    ValueError: j must satisfy 0 <= j <= 2 (a row of this 3-row system), got 3
    """
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be an integer row index, got {value!r}")
    try:
        i = operator.index(value)
    except TypeError:
        raise ValueError(f"{name} must be an integer row index, got {value!r}") from None
    if not 0 <= i < n:
        raise ValueError(f"{name} must satisfy 0 <= {name} <= {n - 1} (a row of this {n}-row system), "
                         f"got {i}")
    return i
