"""The package's BLAS thread policy (rowcouple.base.threads): one BLAS thread inside every
public numerical entry point, the caller's setting restored afterwards, re-entrant.

That the policy is never slower than an explicit single-thread call is a timing
comparison, measured in ``benchmarks/bench_cascade.py`` (not a timed test).
"""

import numpy as np
import pytest
from threadpoolctl import threadpool_info, threadpool_limits

import rowcouple
from rowcouple.base import threads as _threads
from rowcouple.isolated import cascade as cascade_module
from rowcouple.response import forced
from rowcouple.response import stability
from rowcouple.flow.configurations import configuration_I


def _blas_threads():
    return [lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"]


@pytest.fixture
def two_threads():
    """Run the test with two BLAS threads outside the package's calls."""
    if not _blas_threads():
        pytest.skip("no BLAS library visible to threadpoolctl")
    with threadpool_limits(limits=2, user_api="blas"):
        yield


def _recording(monkeypatch, module, name):
    seen = []
    original = getattr(module, name)

    def spy(*args, **kwargs):
        seen.append((_blas_threads(), _threads.blas_limit_active()))
        return original(*args, **kwargs)

    monkeypatch.setattr(module, name, spy)
    return seen


def test_one_thread_inside_linsub_table_and_restored_after(two_threads, monkeypatch):
    before = _blas_threads()
    seen = _recording(monkeypatch, cascade_module, "_build_many")
    rowcouple.linsub_table(1 / 1.4, 60.0, 0.8, 1.0, [0.0, 90.0])
    rowcouple.FlatPlateCascade(1.0, 0.0, 0.5, 1.0, 10.0)
    assert len(seen) == 2
    for threads, active in seen:
        assert active and set(threads) == {1}
    assert _blas_threads() == before and not _threads.blas_limit_active()


def test_one_thread_inside_root_solvers_and_forced_response(two_threads, monkeypatch):
    seen = _recording(monkeypatch, stability, "_single_row_gamma")
    stability.nc_roots(configuration_I(), 0, 1.0, [90.0])
    assert seen and all(active and set(t) == {1} for t, active in seen)
    seen_f = _recording(monkeypatch, forced, "couple")
    from rowcouple.flow.configurations import configuration_II
    forced.wake_excitation(configuration_II())
    assert seen_f and all(active and set(t) == {1} for t, active in seen_f)


def test_re_entrant_and_restored_on_error(two_threads):
    before = _blas_threads()
    with _threads.single_threaded_blas():
        with _threads.single_threaded_blas():
            assert set(_blas_threads()) == {1}
        assert _threads.blas_limit_active() and set(_blas_threads()) == {1}
    assert _blas_threads() == before

    @_threads.one_blas_thread
    def fails():
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError):
        fails()
    assert _blas_threads() == before and not _threads.blas_limit_active()


def test_wrapped_entry_points_keep_their_signature_and_docs():
    for f in (rowcouple.linsub_table, stability.dc_roots, forced.peak_ratio):
        assert f.__doc__ and f.__wrapped__
    assert np.ndim(rowcouple.linsub_table(1 / 1.4, 60.0, 0.8, 1.0, 90.0)) == 2
