"""Progress of long computations, reported to whoever asked for it.

A long loop of the package (the coupled-mode sweeps: one excitation wave after the
other, each with its isolated cascades) calls :func:`step` as it goes. Nothing is
printed unless a caller above has opened a :func:`reporting` block: the figure
runner (``rowcouple figures``) opens one per figure and writes a line to stderr at
least every :data:`DEFAULT_INTERVAL_S` seconds of a long computation. Library use
stays silent.

Examples
--------
>>> lines = []
>>> with reporting(lines.append, interval=0.0):
...     for k in range(3):
...         step("waves", k + 1, 3)
>>> lines
['waves 1/3', 'waves 2/3', 'waves 3/3']
>>> step("waves", 1, 3)  # outside a block: nothing happens
"""

from __future__ import annotations

import contextlib
import contextvars
import time

__all__ = ["DEFAULT_INTERVAL_S", "reporting", "step"]

#: Least time between two reported lines of one block, [s].
DEFAULT_INTERVAL_S = 10.0

_CURRENT = contextvars.ContextVar("rowcouple_progress", default=None)


class _Reporter:
    def __init__(self, write, interval):
        self.write = write
        self.interval = float(interval)
        self.last = time.monotonic()

    def __call__(self, what, done, total):
        now = time.monotonic()
        if now - self.last >= self.interval or self.interval <= 0.0:
            self.last = now
            self.write(f"{what} {done}/{total}")


@contextlib.contextmanager
def reporting(write, interval=DEFAULT_INTERVAL_S):
    """Within the block, :func:`step` hands ``write`` a line (``"what done/total"``) when at
    least ``interval`` seconds have passed since the block opened or since the last line."""
    token = _CURRENT.set(_Reporter(write, interval))
    try:
        yield
    finally:
        _CURRENT.reset(token)


def step(what: str, done: int, total: int) -> None:
    """Report that ``done`` of ``total`` items of ``what`` are finished (see :func:`reporting`)."""
    reporter = _CURRENT.get()
    if reporter is not None:
        reporter(what, done, total)
