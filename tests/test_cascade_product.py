"""The product-integration kernel (the default) against the graded-quadrature reference.

The reference (``kernel="reference"``) integrates the same kernel function with graded
Gauss-Legendre rules; with its default 40..104 nodes per side it carries a quadrature
error of up to 1e-7 (``tests/test_cascade_convergence.py``), so the comparison is made
with the reference refined to 200 nodes per side, which agrees with 300 nodes to 3e-14.
Error measure: max |T - T_ref| over the finite table entries over max |T_ref|.

Measured (max table error / max entry): config-I rotor 5.1e-14, config-II stator at
lambda = 16.32 2.0e-12, s/c = 2 4.3e-13, Kaji-Okazaki stator 5.0e-13. At M = 0.95
(N = 160) the split is ill-conditioned and the default falls back to the reference
(whose default rule is then 3.9e-8 from the refined one).
"""

import numpy as np
import pytest

from rowcouple import FlatPlateCascade, linsub_table
from rowcouple.isolated import kernel as kernel_module
from rowcouple.isolated.linsub import table_from_cascade, tables_from_cascades

from cascade_tables import refined_reference as _refined_reference, relative_error as _err

CASES = {
    "config-I rotor": (1 / 1.4, 60.0, 0.8, 1.0, 90.0),
    "config-II stator": (1 / 1.3, 0.0, 0.4, 16.32, 55.4),
    "s/c 2, -45 deg": (2.0, -45.0, 0.5, 10.0, 100.0),
    "Kaji-Okazaki stator": (1.0, -30.0, 0.5, 2 * np.pi, 0.0),
    "M = 0.95": (1.0, -30.0, 0.95, 2 * np.pi, 0.0),
}


@pytest.mark.parametrize("name", [n for n in CASES if n != "M = 0.95"])
def test_default_kernel_agrees_with_refined_reference(name):
    args = CASES[name]
    cas = FlatPlateCascade(*args)
    assert cas.kernel_used == "product"
    assert _err(table_from_cascade(cas), _refined_reference(args)) <= 1e-9


def test_ill_conditioned_split_falls_back_to_the_reference():
    # M = 0.95, lambda = 2 pi: the log coefficient of the truncated tail series grows
    # like exp(lambda M |Delta| / (1 - M^2)) and R would cancel it (1e20 against 1):
    # the default then is the reference kernel itself
    args = CASES["M = 0.95"]
    cas = FlatPlateCascade(*args)
    assert cas.kernel_used == "reference"
    assert _err(table_from_cascade(cas), linsub_table(*args, kernel="reference")) == 0.0


@pytest.mark.parametrize("name", ["config-I rotor", "Kaji-Okazaki stator"])
def test_default_kernel_agrees_with_default_reference_within_its_quadrature_error(name):
    # the reference's own rule: its quadrature error (measured 7.2e-8 and 9.9e-9) is
    # the whole difference, for it shrinks to the level above when the rule is refined
    args = CASES[name]
    product = linsub_table(*args)
    assert _err(product, linsub_table(*args, kernel="reference")) < 1e-7
    assert _err(product, _refined_reference(args)) < 1e-11


def test_kernel_argument_is_checked():
    with pytest.raises(ValueError, match="kernel"):
        FlatPlateCascade(1.0, 0.0, 0.5, 1.0, 10.0, kernel="graded")


def test_log_product_weights_are_exact_for_polynomials():
    v, w, wlog = kernel_module._log_gauss(12)
    for k in range(12):
        assert np.sum(wlog * v**k) == pytest.approx(-1.0 / (k + 1) ** 2, rel=1e-12, abs=1e-14)
    assert np.sum(w * v**5) == pytest.approx(1.0 / 6.0, rel=1e-14)


@pytest.mark.parametrize("name, tol", [("config-I rotor", 1e-13), ("config-II stator", 1e-11)])
def test_tensor_nodes_are_converged(name, tol, monkeypatch):
    # the tables change by less than their rounding floor with 1.5 times the nodes (the
    # stator's floor is 4e-12: tests/test_cascade_convergence.py)
    table = linsub_table(*CASES[name])
    old = kernel_module._tensor_nodes
    monkeypatch.setattr(kernel_module, "_tensor_nodes", lambda n, q: int(1.5 * old(n, q)))
    monkeypatch.setattr(kernel_module, "_TENSORS", type(kernel_module._TENSORS)())
    assert _err(table, linsub_table(*CASES[name])) < tol


def test_tensor_cache_respects_its_size_limit(monkeypatch):
    monkeypatch.setattr(kernel_module, "TENSOR_CACHE_BYTES", 1)
    monkeypatch.setattr(kernel_module, "_TENSORS", type(kernel_module._TENSORS)())
    kernel_module._product_tensor(8, 32)
    kernel_module._product_tensor(12, 32)
    assert list(kernel_module._TENSORS) == [(12, 32)]  # only the newest one is kept


GEOM = (1 / 1.4, 60.0, 0.8, 1.0)


def test_ibpa_batch_equals_one_by_one():
    betas = np.linspace(-180.0, 180.0, 25)
    batch = linsub_table(*GEOM, betas)
    single = np.stack([linsub_table(*GEOM, b) for b in betas])
    assert batch.shape == (25, 5, 5)
    assert np.array_equal(np.isnan(batch), np.isnan(single))
    assert _err(batch, single) < 1e-13


def test_ibpa_batch_reference_kernel_and_shapes():
    betas = [-100.0, 10.0, 150.0]
    ref = linsub_table(*GEOM, betas, kernel="reference")
    assert _err(ref, np.stack([linsub_table(*GEOM, b, kernel="reference") for b in betas])) == 0.0
    assert linsub_table(*GEOM, np.array([]),).shape == (0, 5, 5)
    assert linsub_table(*GEOM, 10.0).shape == (5, 5)
    with pytest.raises(ValueError, match="ibpa_deg"):
        linsub_table(*GEOM, np.zeros((2, 2)))


def test_cascade_batch_gives_working_cascades():
    cascades = FlatPlateCascade.batch(*GEOM, [30.0, 90.0])
    assert [c.ibpa_deg for c in cascades] == [30.0, 90.0]
    one = FlatPlateCascade(*GEOM, 90.0)
    assert cascades[1].response("pitch").lift == pytest.approx(one.response("pitch").lift, rel=1e-13)
    assert _err(tables_from_cascades(cascades)[1], table_from_cascade(one)) < 1e-13


def test_the_old_flat_path_finds_the_kernel_and_the_batched_build():
    # rowcouple.cascade was one module: its old names now live in three (cascade, kernel, batched)
    from rowcouple import _moved
    from rowcouple.isolated import batched, cascade

    homes = _moved.MOVED["cascade"]
    assert _moved._lookup("cascade", homes, "FlatPlateCascade") is cascade.FlatPlateCascade
    assert _moved._lookup("cascade", homes, "TENSOR_CACHE_BYTES") == kernel_module.TENSOR_CACHE_BYTES
    assert _moved._lookup("cascade", homes, "_product_tensor") is kernel_module._product_tensor
    assert _moved._lookup("cascade", homes, "_build_product") is batched._build_product
