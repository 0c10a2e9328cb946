"""Convergence of the cascade solver in collocation points N and exactly summed modes R.

Error measure: max over the finite entries of the 5 x 5 LINSUB table of
|T - T_ref|, relative to max |T_ref|. References: N = 160 (its own error is at most 3e-11,
from N = 320) at the default R, and R = 128 at the default N
(its own error is below 1e-13, from R = 256).
Run with ``-s`` to print the tables.

Measured with the product-integration kernel (the default; errors; "digits" = log10 of
the ratio to the row's previous column):

    n_points            N=8      16       32       64       128    | default N  err
    config-I rotor     4.2e-4   2.8e-7   2.1e-13  4.5e-14  2.9e-15 |   24     2.6e-10
      (1/1.4, 60, 0.8, lam 1, beta 90)   digits   3.2     6.1      0.7      1.2
    config-II stator   6.2e-3   3.4e-12  3.8e-12  3.7e-12  1.1e-12 |   48     3.0e-12
      (1/1.3, 0, 0.4, lam 16.32, beta 55.4)       9.3    -0.1      0.0      0.5
    s/c 2, -45 deg     3.3e-4   6.7e-12  1.8e-13  1.1e-13  4.9e-14 |   40     4.0e-13
      (2, -45, 0.5, lam 10, beta 100)             7.7     1.6      0.2      0.4
    steady rotor       6.1e-4   4.2e-7   2.0e-13  6.3e-15  6.3e-16 |   16     4.2e-7
      (1/1.4, 60, 0.8, lam 0, beta 90)            3.2     6.3      1.5      1.0

    n_modes   R=0     2        4        8        16       32       64   | default R  err
    config-I  2.3e-4  2.6e-8   5.0e-10  6.3e-12  6.2e-14  8e-16    7e-16  |   11   7.7e-13
    config-II 1.4e+0  1.7e-2   4.0e-4   5.7e-6   5.8e-8   5.2e-10  4.5e-12 |  22   6.7e-9
    s/c 2     9.8e-1  1.2e-1   1.5e-3   4.5e-5   5.3e-7   4.8e-9   4.0e-11 |  34   3.2e-9
    steady    < 6e-16 for every R (the steady modal terms are exactly their large-|m| form)

The influence matrix is now integrated to rounding (see ``tests/test_cascade_product.py``),
so the error falls spectrally with N until it reaches the table's rounding floor. That
floor is set by the split of the kernel into P/Delta + g log|Delta| + R: where the log
part is much larger than the kernel (the stator: max|g log| / max|K - P/Delta| = 3e2)
the subtraction costs that factor, and the stator's floor is 1e-12..4e-12. The
graded-quadrature reference kernel (``kernel="reference"``) gave a plateau of 3e-8 and
8e-9 from N = 16 to 32 instead (its fixed 40-node rule). In R the error falls like
R^-7 (ratio ~120 per doubling at large R): the closed-form tail carries the terms up
to O(m^-6). The steady rotor's default N = 16 (4.2e-7) is collocation error.
"""

from functools import lru_cache

import numpy as np
import pytest

from rowcouple import FlatPlateCascade
from rowcouple.isolated.linsub import table_from_cascade

CASES = {
    "config-I rotor": (1 / 1.4, 60.0, 0.8, 1.0, 90.0),
    "config-II stator": (1 / 1.3, 0.0, 0.4, 16.32, 55.4),
    "s/c 2, -45 deg": (2.0, -45.0, 0.5, 10.0, 100.0),
    "steady rotor": (1 / 1.4, 60.0, 0.8, 0.0, 90.0),
}
N_LIST = (8, 16, 32, 64, 128)
N_REF = 160
R_LIST = (0, 1, 2, 4, 8, 16, 32, 64)
R_REF = 128
FLOOR = 1e-11  # rounding floor of the table, relative (the stator's is 4e-12, see above)


def _table(args, **kw):
    return table_from_cascade(FlatPlateCascade(*args, **kw))


def _err(T, ref):
    assert np.array_equal(np.isfinite(T), np.isfinite(ref))
    return float(np.nanmax(np.abs(T - ref)) / np.nanmax(np.abs(ref)))


@lru_cache(maxsize=None)
def n_points_study(name):
    args = CASES[name]
    default = FlatPlateCascade(*args)
    ref = _table(args, n_points=N_REF)
    errs = [_err(_table(args, n_points=N), ref) for N in N_LIST]
    return default.n_points, errs, _err(table_from_cascade(default), ref)


@lru_cache(maxsize=None)
def n_modes_study(name):
    args = CASES[name]
    default = FlatPlateCascade(*args)
    ref = _table(args, n_modes=R_REF)
    errs = [_err(_table(args, n_modes=R), ref) for R in R_LIST]
    return default.n_modes, errs, _err(table_from_cascade(default), ref)


@pytest.mark.parametrize("name", list(CASES))
def test_error_decreases_with_n_points(name):
    _, errs, _ = n_points_study(name)
    for e, e_next in zip(errs, errs[1:]):
        if e < FLOOR:
            break
        # never grows (5 % allows the quadrature plateau at N = 16..32, see docstring)
        assert e_next <= 1.05 * e
        # and where the collocation error dominates, one doubling gains a digit or more
        if e > 1e-6:
            assert e_next < 0.1 * e
    assert errs[-1] < 1e-9  # N = 128: measured <= 1.1e-12
    assert errs[-1] < errs[0] * 1e-5


@pytest.mark.parametrize("name", list(CASES))
def test_default_n_points_reaches_six_digits(name):
    n_default, _, err = n_points_study(name)
    assert err < 1e-6, (n_default, err)


@pytest.mark.parametrize("name", list(CASES))
def test_convergence_in_n_modes(name):
    r_default, errs, err_default = n_modes_study(name)
    assert err_default < 1e-6
    if CASES[name][3] == 0.0:
        # steady: each modal term is exactly its large-|m| expansion, so the
        # closed-form tail is exact whatever R is
        assert max(errs) < 1e-13  # measured < 6e-16
        return
    for R, e, e_next in zip(R_LIST, errs, errs[1:]):
        if R < 4 or e_next < FLOOR:
            continue
        # R^-7 asymptotically (factor 128 per doubling); measured >= 33 from R = 4
        assert e_next < e / 20, (R, e, e_next)


def test_defaults_against_fully_refined():
    """Both resolutions at once: defaults against (2 x default N, 4 x default R)."""
    for name, args in CASES.items():
        cas = FlatPlateCascade(*args)
        ref = _table(args, n_points=2 * cas.n_points, n_modes=4 * cas.n_modes)
        assert _err(table_from_cascade(cas), ref) < 1e-6, name


def _digits(errs):
    return ["%5.1f" % np.log10(a / max(b, 1e-16)) for a, b in zip(errs, errs[1:])]


def test_print_convergence_tables():
    lines = ["", "n_points convergence (max relative table error vs N = %d)" % N_REF,
             "%-18s" % "case" + "".join("%10s" % ("N=%d" % N) for N in N_LIST) + "   default N   error"]
    for name in CASES:
        n_default, errs, err = n_points_study(name)
        lines.append("%-18s" % name + "".join("%10.1e" % e for e in errs) + "   %9d   %.1e" % (n_default, err))
        lines.append("%-18s" % "  digits gained" + "     " + "".join("%10s" % d for d in _digits(errs)))
    lines += ["", "n_modes convergence at default N (vs R = %d)" % R_REF,
              "%-18s" % "case" + "".join("%9s" % ("R=%d" % R) for R in R_LIST) + "   default R   error"]
    for name in CASES:
        r_default, errs, err = n_modes_study(name)
        lines.append("%-18s" % name + "".join("%9.1e" % e for e in errs) + "   %9d   %.1e" % (r_default, err))
    print("\n".join(lines))
