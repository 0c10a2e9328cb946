"""One BLAS thread inside every public numerical entry point of the package.

The package solves thousands of tiny systems (N x N with N of a few dozen, 3 x 3 wave
systems, n x n flutter matrices); multithreaded BLAS only adds synchronisation there
and, on a small machine where several processes share the cores, makes every solve
several times slower (one configuration-I table: 103 ms with two BLAS threads against
28 ms with one, with one other busy process on two cores). So the policy is chosen
inside the package, not left to the caller's environment: the public entry points
(cascade construction and its IBPA batch, :func:`rowcouple.linsub_table`, :func:`rowcouple.coupling.system.couple`, the root
solvers of :mod:`rowcouple.response.stability`, the forced response) are wrapped in
:func:`one_blas_thread`.

* Re-entrant: only the outermost wrapped call changes the limit; nested calls (a sweep
  building cascades) pass straight through, so the cost is paid once per user call.
* Cheap: one :class:`threadpoolctl.ThreadpoolController` is made on first use and
  reused; setting and restoring the limit costs some tens of microseconds.
* The caller's setting is restored when the call returns (or raises).
* Per thread: the nesting depth is thread-local.
"""

from __future__ import annotations

import functools
import threading
from contextlib import contextmanager

__all__ = ["single_threaded_blas", "one_blas_thread", "blas_limit_active"]

_local = threading.local()
_controller = None


def _get_controller():
    global _controller
    if _controller is None:
        try:
            from threadpoolctl import ThreadpoolController
            _controller = ThreadpoolController()
        except Exception:  # pragma: no cover - threadpoolctl is a dependency
            _controller = False
    return _controller


def blas_limit_active() -> bool:
    """Whether the calling thread is inside a :func:`single_threaded_blas` block."""
    return getattr(_local, "depth", 0) > 0


@contextmanager
def single_threaded_blas():
    """Limit BLAS to one thread inside the ``with`` block (re-entrant; no-op without
    threadpoolctl)."""
    depth = getattr(_local, "depth", 0)
    _local.depth = depth + 1
    try:
        if depth:
            yield
            return
        ctl = _get_controller()
        if not ctl:  # pragma: no cover
            yield
            return
        with ctl.limit(limits=1, user_api="blas"):
            yield
    finally:
        _local.depth = depth


def one_blas_thread(func):
    """Decorator: run ``func`` with one BLAS thread (see the module docstring)."""
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        if getattr(_local, "depth", 0):
            return func(*args, **kwargs)
        with single_threaded_blas():
            return func(*args, **kwargs)
    return wrapper
