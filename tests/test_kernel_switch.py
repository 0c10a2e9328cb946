"""The switch between the product kernel and the reference kernel, held to its measurement.

The product rule splits the kernel as ``P/Delta + g log|Delta| + R`` and loses about
log10(cond) digits, cond being the split's ratio ``max|g log|Delta|| / max|K - P/Delta|``
(``FlatPlateCascade._split_cond``); a cascade whose ratio exceeds
``batched._SPLIT_COND_MAX`` = 1e4 is built with the reference kernel instead
(``rowcouple.isolated.batched``, "Conditioning"). ``benchmarks/bench_kernel_switch.py``
measured it on 369 cascades (M = 0.3 to 0.99, lambda = 0.5 to 64): below cond = 8.6e4 the
product rule was within 1e-8 of the refined reference, and no farther from it than the
reference at its default nodes, on every case the refined reference resolves; the switch
stays at 1e4 so that Fig. 2's cascades between the two keep their values of record. The
numbers quoted below were measured on the cases themselves.

Error measure as in ``tests/test_cascade_product.py``: max |T - T_ref| over the finite
LINSUB table entries over max |T_ref|, T_ref the reference refined to 200 nodes per side
(converged to 5e-11 or better on these cases: against 150 nodes).
"""

import numpy as np
import pytest

from rowcouple import FlatPlateCascade, linsub_table
from rowcouple.isolated import batched
from rowcouple.isolated.linsub import table_from_cascade, tables_from_cascades

from cascade_tables import refined_reference as _refined_reference, relative_error as _err


def _fig2_stator(mach, stagger=30.0):
    """A stator of Fig. 2's Mach sweep (the Kaji-Okazaki pair: s/c 1, lambda 2 pi, beta 0)."""
    return (1.0, stagger, mach, 2 * np.pi, 0.0)


@pytest.fixture
def product_forced(monkeypatch):
    """The product rule whatever the split's ratio."""
    monkeypatch.setattr(batched, "_SPLIT_COND_MAX", np.inf)


# just below the switch: cond, then the errors of the product and the default reference
BELOW = {
    "Fig. 2 stator, M = 0.7539": (_fig2_stator(0.7539), 8.9e3),       # 3.4e-11, 1.5e-9
    "stator s/c 2/3, M = 0.8, lambda 4": ((2 / 3, 0.0, 0.8, 4.0, -100.0), 9.6e3),   # 3.1e-11, 3.9e-9
    "rotor s/c 1/1.4, M = 0.3, lambda 32": ((1 / 1.4, 60.0, 0.3, 32.0, -140.0), 8.8e3),  # 1.6e-9, 1.4e-8
}


@pytest.mark.parametrize("name", list(BELOW))
def test_just_below_the_switch_the_product_rule_is_used_and_is_the_closer(name):
    args, cond = BELOW[name]
    cas = FlatPlateCascade(*args)
    assert cas._split_cond == pytest.approx(cond, rel=0.01)
    assert cas._split_cond <= batched._SPLIT_COND_MAX
    assert cas.kernel_used == "product"
    refined = _refined_reference(args)
    err = _err(table_from_cascade(cas), refined)
    assert err <= 1e-8
    assert err <= _err(linsub_table(*args, kernel="reference"), refined) / 5   # measured 9 to 125 times


def test_just_above_the_switch_the_cascade_is_the_reference_itself():
    # the next Mach number of Fig. 2's sweep: cond 1.24e4
    args = _fig2_stator(0.7579)
    cas = FlatPlateCascade(*args)
    assert batched._SPLIT_COND_MAX < cas._split_cond < 1.3e4
    assert cas.kernel_used == "reference"
    assert np.array_equal(table_from_cascade(cas), linsub_table(*args, kernel="reference"), equal_nan=True)


# between the switch and the measured bound 8.6e4, the product rule forced on:
# cond, then the errors of the product and the default reference (measured)
BAND = {
    "Fig. 2 stator, M = 0.78": (_fig2_stator(0.78), 6.5e4),                      # 1.1e-10, 1.7e-9
    "stator s/c 2/3, M = 0.85, lambda 4": ((2 / 3, 0.0, 0.85, 4.0, 55.4), 2.0e4),  # 1.4e-10, 6.3e-9
    "rotor s/c 1/1.4, M = 0.95, lambda 2": ((1 / 1.4, 60.0, 0.95, 2.0, -140.0), 2.0e4),  # 3.6e-11, 9.4e-7
}


@pytest.mark.parametrize("name", list(BAND))
def test_up_to_the_measured_bound_the_product_rule_is_within_1e_8_and_the_closer(name, product_forced):
    args, cond = BAND[name]
    cas = FlatPlateCascade(*args)
    assert cas.kernel_used == "product"
    assert cas._split_cond == pytest.approx(cond, rel=0.02)
    refined = _refined_reference(args)
    err = _err(table_from_cascade(cas), refined)
    assert err <= 1e-8
    assert err <= _err(linsub_table(*args, kernel="reference"), refined) / 5   # measured 15 to 26000 times


def test_far_above_the_bound_the_product_rule_loses_to_the_reference(product_forced):
    # cond 2.1e6: the product rule 4.0e-8 from the refined reference, the default
    # reference 1.5e-9. If a better split ever removes this loss, the switch can go.
    args = (2 / 3, 0.0, 0.7, 16.0, 55.4)
    cas = FlatPlateCascade(*args)
    assert cas._split_cond > 1e6
    refined = _refined_reference(args)
    err = _err(table_from_cascade(cas), refined)
    assert err > 1e-8
    assert err > 10 * _err(linsub_table(*args, kernel="reference"), refined)


# 24 IBPAs at high Mach number: (geometry, M, lambda) and which of them exceed the switch
HIGH_MACH = {
    "stator, M = 0.9": ((2 / 3, 0.0, 0.9, 0.5), "rrrppppppppppppppppppprr"),
    "stator, M = 0.95": ((2 / 3, 0.0, 0.95, 0.5), "rrrrrrrppppppppppprrrrrr"),
    "rotor, M = 0.99": ((1 / 1.4, 60.0, 0.99, 0.5), "p" * 24),
}
IBPAS = np.linspace(-180.0, 180.0, 24, endpoint=False) + 3.7


@pytest.mark.parametrize("name", list(HIGH_MACH))
def test_a_high_mach_batch_builds_each_cascade_as_it_is_built_alone(name):
    # the split's ratio is judged per cascade: the IBPAs near +-180 deg fall back, the
    # others are still built together, and every table equals its single build bit for bit
    geometry, kinds = HIGH_MACH[name]
    batch = FlatPlateCascade.batch(*geometry, IBPAS)
    single = [FlatPlateCascade(*geometry, b) for b in IBPAS]
    assert "".join(c.kernel_used[0] for c in batch) == kinds
    assert [c.kernel_used for c in batch] == [c.kernel_used for c in single]
    assert [c._split_cond for c in batch] == pytest.approx([c._split_cond for c in single], rel=1e-12)
    assert np.array_equal(tables_from_cascades(batch), np.stack([table_from_cascade(c) for c in single]),
                          equal_nan=True)
    assert np.array_equal(linsub_table(*geometry, IBPAS), tables_from_cascades(batch), equal_nan=True)
