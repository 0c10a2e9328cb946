"""Progress of long computations, reported to whoever asked for it.

A long loop of the package (the coupled-mode sweeps: one excitation wave after the
other, each with its isolated cascades) calls :func:`step` as it goes. Nothing is
printed unless a caller above has opened a :func:`reporting` block: the figure
runner (``rowcouple figures``) opens one per figure and writes a line to stderr when
at least :data:`DEFAULT_INTERVAL_S` seconds have passed since the last and a loop
steps. A line holds the count of every loop running, outermost first.
Library use stays silent.

Examples
--------
>>> lines = []
>>> with reporting(lines.append, interval=0.0):
...     for k in range(2):
...         step("waves done", k, 2)         # as each iteration starts
...         for c in range(2):
...             step("classes done", c, 2)
>>> lines  # doctest: +NORMALIZE_WHITESPACE
['waves done 0/2', 'waves done 0/2 · classes done 0/2', 'waves done 0/2 · classes done 1/2',
 'waves done 1/2', 'waves done 1/2 · classes done 0/2', 'waves done 1/2 · classes done 1/2']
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
    """Holds the latest count of every nested loop: a step of one loop forgets the loops
    that started inside it since, so a line reads outermost first."""

    def __init__(self, write, interval):
        self.write = write
        self.interval = float(interval)
        self.last = time.monotonic()
        self.levels = {}

    def __call__(self, what, done, total):
        if what in self.levels:
            names = list(self.levels)
            for inner in names[names.index(what) + 1:]:
                del self.levels[inner]
        self.levels[what] = (done, total)
        now = time.monotonic()
        if now - self.last >= self.interval or self.interval <= 0.0:
            self.last = now
            self.write(" · ".join(f"{w} {d}/{t}" for w, (d, t) in self.levels.items()))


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
    """Report that ``done`` of ``total`` items of ``what`` are finished, as the next one starts
    (so an outer loop is announced before the loops inside it; see :func:`reporting`)."""
    reporter = _CURRENT.get()
    if reporter is not None:
        reporter(what, done, total)
