"""Worker processes that die with their parent, and interruption that ends cleanly.

:func:`map_in_workers` runs the tasks of the package's commands
(``rowcouple figures --jobs N``):

* each worker watches its parent (:func:`watch_parent`): on Linux the kernel
  kills it the moment the parent dies (``PR_SET_PDEATHSIG``), and on every
  system a daemon thread ends it within :data:`WATCH_INTERVAL_S` once its parent
  is gone, whatever signal ended the parent (SIGKILL included);
* the workers ignore SIGINT: Ctrl-C is the parent's to handle; when the parent
  is left by any exception while it waits (Ctrl-C, a failed task, SIGTERM through
  :func:`interrupt_signals`) the workers are terminated and waited for before the
  exception goes on, so no worker outlives the command.

:func:`interrupt_signals` turns SIGTERM and SIGHUP into :class:`Interrupted` (a
:class:`KeyboardInterrupt`) for the duration of a command, so that every signal
a user sends takes the same clean way out (exit code 130 on the command line).
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import threading
import time

__all__ = ["WATCH_INTERVAL_S", "Interrupted", "NoWorkers", "watch_parent", "map_in_workers",
           "interrupt_signals"]

#: How often a worker checks that its parent is alive, [s].
WATCH_INTERVAL_S = 0.25

_PR_SET_PDEATHSIG = 1


class Interrupted(KeyboardInterrupt):
    """The command was asked to stop (Ctrl-C, SIGTERM or SIGHUP); ``signal`` is its number."""

    def __init__(self, signum=signal.SIGINT):
        super().__init__(signum)
        self.signal = signum


def _kernel_death_signal() -> None:
    """Linux: have the kernel send SIGKILL to this process when its parent dies."""
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):  # pragma: no cover - no prctl: the thread below suffices
        pass


def watch_parent(parent_pid: int, interval: float = WATCH_INTERVAL_S) -> None:
    """In a child process: end it (``os._exit``) as soon as process ``parent_pid`` is gone."""
    _kernel_death_signal()

    def orphaned() -> bool:
        return os.getppid() != parent_pid

    if orphaned():  # the parent died before the watch was set up
        os._exit(1)

    def watch():
        while True:
            time.sleep(interval)
            if orphaned():
                os._exit(1)

    threading.Thread(target=watch, name="rowcouple-parent-watch", daemon=True).start()


def _init_worker(parent_pid: int) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # Ctrl-C is the parent's
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # terminate() must end a worker at once
    if hasattr(signal, "SIGHUP"):
        signal.signal(signal.SIGHUP, signal.SIG_DFL)
    watch_parent(parent_pid)


class NoWorkers(OSError):
    """No worker process could be started (the caller may run serially)."""


def map_in_workers(processes: int, func, arglists) -> list:
    """``[func(*args) for args in arglists]`` in ``processes`` workers that die with the parent.

    The workers are forked where the platform can (they share the parent's
    imports), else spawned. An exception of a task (or Ctrl-C in the parent)
    terminates every worker and waits for them before it goes on as itself.

    Raises
    ------
    NoWorkers
        No worker process could be started.
    """
    methods = multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("fork" if "fork" in methods else None)
    try:
        pool = ctx.Pool(processes, initializer=_init_worker, initargs=(os.getpid(),))
    except (OSError, NotImplementedError) as exc:
        raise NoWorkers(str(exc)) from None
    try:
        pending = [pool.apply_async(func, tuple(args)) for args in arglists]
        results = [p.get() for p in pending]
    except BaseException:
        pool.terminate()
        pool.join()
        raise
    pool.close()
    pool.join()
    return results


def _raise_interrupted(signum, frame):
    raise Interrupted(signum)


@contextlib.contextmanager
def interrupt_signals():
    """Inside the block, SIGTERM and SIGHUP raise :class:`Interrupted` like Ctrl-C does.

    A no-op outside the main thread (only it may set signal handlers); the previous
    handlers are restored on leaving.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    names = [n for n in ("SIGTERM", "SIGHUP") if hasattr(signal, n)]
    previous = {}
    for name in names:
        signum = getattr(signal, name)
        previous[signum] = signal.signal(signum, _raise_interrupted)
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
