r"""Feedback on an answer that says what kind of error it is, never the reference.

:func:`diagnose` compares an answer with a reference that the caller computes with
the package, and returns a short message that says *what kind* of error it is (not
a number, the wrong sign, the complex conjugate, off by a factor such as 2, 4, pi or
180/pi, a few percent off, an order of magnitude off) without revealing the
reference. :func:`check` raises ``AssertionError`` with that message, which is what
the notebooks' checker cells and the otter tests call.

Example
-------
>>> diagnose(2.0, 2.0)
'correct'
>>> diagnose(-2.0, 2.0)
'the sign is wrong'
"""

from __future__ import annotations

import math
from numbers import Number

import numpy as np

__all__ = ["diagnose", "check"]

_FACTORS = [(2.0, "2"), (4.0, "4"), (math.pi, "pi"), (2 * math.pi, "2 pi"), (180 / math.pi, "180/pi"),
            (16.0, "16"), (8.0, "8")]


def _one(value, ref, rtol, atol):
    value = complex(value)
    ref = complex(ref)
    if not (math.isfinite(value.real) and math.isfinite(value.imag)):
        return "not a finite number"
    err = abs(value - ref)
    if err <= atol + rtol * abs(ref):
        return "correct"
    if abs(ref) <= atol:
        return "should be (close to) zero"
    if abs(value + ref) <= atol + rtol * abs(ref):
        return "the sign is wrong"
    if ref.imag != 0 and abs(value - ref.conjugate()) <= atol + rtol * abs(ref):
        return "it is the complex conjugate of the answer (check the time convention exp(+i omega t))"
    if ref.imag != 0 and abs(value.imag) <= 1e-12 * abs(value) + 1e-300 and abs(value.real - ref.real) <= atol + rtol * abs(ref):
        return "the imaginary part is missing"
    if value != 0:
        ratio = abs(value) / abs(ref)
        for f, name in _FACTORS:
            for r, word in ((f, "too large"), (1 / f, "too small")):
                if abs(ratio - r) <= 10 * rtol * r + 1e-6:
                    return f"off by a factor {name} ({word}): check units (degrees or radians) and normalisation (chord or half chord)"
        if ratio > 8 or ratio < 1 / 8:
            return f"the magnitude is far off ({'too large' if ratio > 1 else 'too small'} by more than a factor 8)"
        if abs(ratio - 1) < 0.1:
            return "close, but not within the tolerance (a few percent off): check the formula term by term"
    return "wrong: check the formula and its inputs"


def diagnose(value, reference, rtol=1e-6, atol=1e-12) -> str:
    """Classify the difference between ``value`` and ``reference`` without revealing it.

    Arrays are compared element by element; the message names the first wrong
    element's index and kind of error. Returns ``"correct"`` when every element
    agrees within ``atol + rtol * |reference|``.
    """
    if value is Ellipsis or value is None:
        return "no answer yet (replace the ... with your code)"
    if isinstance(value, (bool, np.bool_)) and not isinstance(reference, (bool, np.bool_)):
        return "a number is expected, not True/False"
    try:
        v = np.asarray(value, dtype=complex)
    except (TypeError, ValueError):
        return f"a number or an array of numbers is expected, got {type(value).__name__}"
    r = np.asarray(reference, dtype=complex)
    if v.shape != r.shape:
        return f"the shape is {v.shape}, but {r.shape} is expected"
    if r.ndim == 0:
        return _one(v, r, rtol, atol)
    for idx in np.ndindex(r.shape):
        msg = _one(v[idx], r[idx], rtol, atol)
        if msg != "correct":
            return f"element {idx[0] if len(idx) == 1 else idx}: {msg}"
    return "correct"


def check(name, value, reference, rtol=1e-6, atol=1e-12):
    """Raise ``AssertionError("<name>: <diagnosis>")`` unless ``value`` matches.

    The message never contains ``reference``. Returns ``True`` when it matches so that
    a notebook cell can end with it.
    """
    if isinstance(reference, (bool, np.bool_)) or (
            isinstance(reference, np.ndarray) and reference.dtype == bool):
        v = np.asarray(value)
        if value is Ellipsis or v.dtype != bool or v.shape != np.shape(reference):
            raise AssertionError(f"{name}: True/False (an array of them, shape {np.shape(reference)}) is expected")
        wrong = np.flatnonzero(np.ravel(v) != np.ravel(reference))
        if wrong.size:
            raise AssertionError(f"{name}: {wrong.size} of {v.size} entries are wrong (first at index {wrong[0]})")
        return True
    if not isinstance(reference, (Number, np.ndarray, np.number, list, tuple)):
        raise TypeError("reference must be a number or an array")
    msg = diagnose(value, reference, rtol=rtol, atol=atol)
    if msg != "correct":
        raise AssertionError(f"{name}: {msg}")
    return True
