"""One BLAS thread for the package's many small linear solves.

The package solves thousands of tiny systems (N x N with N of a few dozen);
multithreaded BLAS only adds synchronisation there and, on a small machine
where several processes share the cores, makes every solve several times
slower. The entry points that run long sweeps (``rowcouple figures``, the
widget callbacks) wrap their work in :func:`single_threaded_blas`, which uses
threadpoolctl and leaves the caller's setting untouched outside the block.
"""

from __future__ import annotations

from contextlib import contextmanager


@contextmanager
def single_threaded_blas():
    """Limit BLAS to one thread inside the ``with`` block (no-op without threadpoolctl)."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - threadpoolctl is a dependency
        yield
        return
    with threadpool_limits(limits=1, user_api="blas"):
        yield
