r"""The work budget: estimate a computation from its inputs, refuse it before it starts.

Every public entry point whose work grows with its inputs (the IBPAs of
:func:`~rowcouple.isolated.linsub.linsub_table`, the collocation points and modes
of :class:`~rowcouple.isolated.cascade.FlatPlateCascade`, the IBPAs, systems and
coupled-mode order of :func:`~rowcouple.response.stability.coupled_sweep`, the gaps
of :func:`~rowcouple.response.forced.peak_ratio_vs_gap`) estimates its seconds and
bytes here (the ``*_cost`` functions) and calls :func:`check_budget` before any
large array is allocated.

=================  =====================================================================
budget             default
=================  =====================================================================
time               :data:`MAX_SECONDS` = 10 s of this machine's work (the constants
                   below were measured on the development machine: 2 shared cores)
memory             :data:`MAX_BYTES` = 2 GiB
=================  =====================================================================

Beyond either, a :class:`~rowcouple.base.errors.BudgetError` (a ValueError of the
package) names the parameter that sets the size, the estimate, the limit and the
way past it: ``allow_large=True`` lifts the time budget and the 2 GiB, but still
refuses what cannot fit in this machine's memory (:func:`memory_available`).
Large but legitimate sweeps are done in chunks (:func:`chunks`) so that their
memory stays bounded whatever their length.

The estimates are deliberately simple (a few terms fitted to measurements, see each
``*_cost``): they are meant to be right within a factor of about two, so that a
computation of a few seconds is never refused and one of minutes always is.
:func:`lifted` switches the budget off for a block (the figure runner, whose work is
fixed and announced, uses it).

Examples
--------
>>> check_budget("betas", 10, seconds=0.5, nbytes=1e6)
>>> check_budget("betas", 10**6, seconds=700.0, nbytes=1e6)  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
rowcouple.base.errors.BudgetError: betas = 1e+06: the computation would take about 700 s, more than ...
"""

from __future__ import annotations

import contextlib
import operator
import os
import threading

import numpy as np

from .domain import OVERRIDE_HINT, kernel_elements, quadrature_points
from .errors import BudgetError

__all__ = ["MAX_SECONDS", "MAX_BYTES", "CHUNK_BYTES", "check_budget", "memory_available", "lifted",
           "budget_active", "chunks", "cascade_cost", "ibpa_cost", "table_cost", "modes_factor",
           "sweep_cost", "gap_cost", "check_sweep", "check_cascade_budget"]

#: Default time budget of one public call, [s].
MAX_SECONDS = 10.0
#: Default memory budget of one public call, [bytes].
MAX_BYTES = 2 * 2**30
#: Memory a chunk of a long sweep may hold at once, [bytes].
CHUNK_BYTES = 256 * 2**20

#: Interpreter, numpy and the package's caches, [bytes].
_BASE_BYTES = 80e6
#: Product-kernel tensors at N = 320 (measured 1.5 GB), growing like N^2.35.
_TENSOR_BYTES_320 = 1.45e9
_TENSOR_EXPONENT = 2.35
#: Product-kernel set-up at N = 320, [s], growing like N^3.
_TENSOR_SECONDS_320 = 2.75
#: Seconds per complex kernel entry N 2Q (2R+1) (reference kernel: 6 s at 5.5e7).
_KERNEL_SECONDS = 1.1e-7
#: Seconds per unit of N^2 4Q + N 2Q (2R+1) for each IBPA of a batch (0.7 ms at N = 24).
_IBPA_SECONDS = 5e-9
#: Bytes kept per IBPA of a batch, per N^2 (100 kB at N = 24).
_IBPA_BYTES = 200.0
#: Seconds per IBPA of a coupled sweep of the one-wave model (the rows' isolated
#: coefficients), per further system that shares them (a gap study: one more wave
#: system per IBPA), and bytes per IBPA and system.
_SWEEP_SECONDS = 6e-3
_SYSTEM_SECONDS = 5e-4
_SWEEP_BYTES = 8e3
#: The coupled-mode model of order K costs (2K + 1)^2.8 times more per IBPA (measured on
#: configuration I at K = 1..4: 0.49, 0.70, 2.4, 4.8 s per IBPA with its cascades).
_MODES_EXPONENT = 2.8
#: Seconds per further system of a coupled-mode gap study, times (2K + 1)^2.8 (measured:
#: 0.29, 0.79, 2.9, 6.1 ms per system at K = 1..4, configuration I), and the bytes of its
#: chunk of row matrices (:data:`rowcouple.coupling.mode_batch.CHUNK_BYTES` and the solve).
_MODE_SYSTEM_SECONDS = 1.4e-5
_MODE_CHUNK_BYTES = 96e6
#: Seconds per gap of a forced-response gap study (one-wave model).
_GAP_SECONDS = 1e-3

_local = threading.local()


def budget_active() -> bool:
    """Whether the budget is enforced in this thread (not inside :func:`lifted`)."""
    return not getattr(_local, "lifted", 0)


@contextlib.contextmanager
def lifted():
    """Inside the block the time and 2 GiB budgets are not enforced (memory still is)."""
    _local.lifted = getattr(_local, "lifted", 0) + 1
    try:
        yield
    finally:
        _local.lifted -= 1


def memory_available() -> float:
    """Bytes this machine can still give a computation (``MemAvailable``, else its physical memory)."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    try:
        return float(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):  # pragma: no cover - unknown: do not refuse
        return float("inf")


def _size(nbytes: float) -> str:
    return f"{nbytes / 2**30:.3g} GiB" if nbytes >= 2**29 else f"{nbytes / 2**20:.3g} MiB"


def check_budget(parameter: str, value, *, seconds: float, nbytes: float, allow_large: bool = False,
                 what: str = "the computation", hint: str = OVERRIDE_HINT) -> None:
    """Refuse a computation estimated at ``seconds`` and ``nbytes`` beyond the budget.

    Parameters
    ----------
    parameter : str
        The input that sets the size (named in the error).
    value : int or float
        Its value (e.g. the number of IBPAs).
    seconds, nbytes : float
        The estimate, [s] and [bytes].
    allow_large : bool, optional
        Lift :data:`MAX_SECONDS` and :data:`MAX_BYTES`; what exceeds the memory
        available (:func:`memory_available`) is refused all the same.
    what : str, optional
        What is estimated, for the message.
    hint : str, optional
        How to lift the budget (the command line replaces it by its option).

    Raises
    ------
    BudgetError
        With ``parameter``, ``value``, ``limit``, ``estimate`` and ``resource``.
    """
    head = f"{parameter} = {value:.6g}: {what}"
    # (reading the machine's free memory only for what could come near it)
    available = memory_available() if nbytes > CHUNK_BYTES else float("inf")
    if nbytes > available:
        raise BudgetError(
            f"{head} would need about {_size(nbytes)} of memory, more than the {_size(available)} "
            f"this machine has available: it cannot be computed here, even with allow_large=True; "
            f"make {parameter} smaller", parameter=parameter, value=value, limit=available,
            estimate=nbytes, resource="memory")
    if allow_large or not budget_active():
        return
    if nbytes > MAX_BYTES:
        raise BudgetError(
            f"{head} would need about {_size(nbytes)} of memory, more than the budget of "
            f"{_size(MAX_BYTES)} (rowcouple.base.budget): make {parameter} smaller{hint}",
            parameter=parameter, value=value, limit=MAX_BYTES, estimate=nbytes, resource="memory")
    if seconds > MAX_SECONDS:
        raise BudgetError(
            f"{head} would take about {seconds:.3g} s, more than the budget of {MAX_SECONDS:g} s "
            f"(rowcouple.base.budget): make {parameter} smaller{hint}",
            parameter=parameter, value=value, limit=MAX_SECONDS, estimate=seconds, resource="time")


def chunks(n: int, bytes_each: float, limit: float = None):
    """Slices that cut ``range(n)`` into chunks of at most ``limit`` bytes (default
    :data:`CHUNK_BYTES`; at least one item each).

    >>> chunks(10, 1.0, 4.0)
    [slice(0, 4, None), slice(4, 8, None), slice(8, 10, None)]
    """
    limit = CHUNK_BYTES if limit is None else limit
    size = max(1, int(limit // max(float(bytes_each), 1.0)))
    return [slice(k, min(k + size, n)) for k in range(0, n, size)]


# --------------------------------------------------------------- the estimates
def cascade_cost(n_points: int, n_modes: int):
    """Seconds and bytes of one isolated cascade with N points and R modes.

    The product kernel's tensors (cached per N) grow like N^2.35 in memory and N^3
    in time, the reference kernel's work like N 2Q (2R+1); which one a cascade
    uses is known only once it is built, so the larger of the two is taken. (The
    reference rule's estimate is that of its direct evaluation: since it samples the
    kernel on panels, :mod:`rowcouple.isolated.panels`, it takes 8-10 times less time and
    memory at N >= 150, so the estimate errs on the safe side.)
    """
    n, work = float(n_points), float(kernel_elements(n_points, n_modes))
    seconds = max(_TENSOR_SECONDS_320 * (n / 320.0) ** 3, _KERNEL_SECONDS * work)
    nbytes = _BASE_BYTES + max(_TENSOR_BYTES_320 * (n / 320.0) ** _TENSOR_EXPONENT, 16.0 * work)
    return seconds, nbytes


def ibpa_cost(n_points: int, n_modes: int):
    """Seconds and bytes kept of each further IBPA of a batch of cascades."""
    n, q = int(n_points), quadrature_points(int(n_points))
    seconds = _IBPA_SECONDS * (n * n * 4 * q + kernel_elements(n, n_modes))
    return seconds, _IBPA_BYTES * n * n


def table_cost(n_ibpa: int, n_points: int, n_modes: int, chunked: bool = True):
    """Seconds and bytes of LINSUB tables for ``n_ibpa`` IBPAs (chunked: at most
    :data:`CHUNK_BYTES` of cascades at once, plus 400 bytes of table per IBPA)."""
    s0, b0 = cascade_cost(n_points, n_modes)
    s1, b1 = ibpa_cost(n_points, n_modes)
    held = min(n_ibpa * b1, CHUNK_BYTES + b1) if chunked else n_ibpa * b1
    return s0 + n_ibpa * s1, b0 + held + 400.0 * n_ibpa


def modes_factor(modes) -> float:
    """How much more an IBPA costs in the coupled-mode model of order ``modes`` (None: 1)."""
    if modes is None or isinstance(modes, bool):
        return 1.0
    try:
        k = operator.index(modes)
    except TypeError:  # not a whole number: the function's own check names it
        return 1.0
    return float(2 * max(k, 0) + 1) ** _MODES_EXPONENT


def sweep_cost(n_betas: int, modes=None, n_systems: int = 1):
    """Seconds and bytes of a coupled sweep over ``n_betas`` IBPAs of ``n_systems`` systems.

    Systems that differ only in their gaps share the rows' isolated coefficients (the
    dear part), so a further system costs little: one more wave system per IBPA, in the
    coupled-mode model solved by elimination in chunks of bounded memory
    (:mod:`rowcouple.coupling.mode_batch`)."""
    f, cases = modes_factor(modes), n_betas * n_systems
    if modes is None:
        seconds = n_betas * _SWEEP_SECONDS + n_betas * (n_systems - 1) * _SYSTEM_SECONDS
        return seconds, _BASE_BYTES + cases * _SWEEP_BYTES
    seconds = n_betas * f * (_SWEEP_SECONDS + (n_systems - 1) * _MODE_SYSTEM_SECONDS)
    return seconds, _BASE_BYTES + _MODE_CHUNK_BYTES + cases * _SWEEP_BYTES


def gap_cost(n_gaps: int, modes=None, n_systems: int = 1):
    """Seconds and bytes of a forced-response study over ``n_gaps`` gaps."""
    f = modes_factor(modes)
    return n_gaps * _GAP_SECONDS * f, _BASE_BYTES + n_gaps * _SWEEP_BYTES * f ** 0.7


def check_sweep(parameter: str, n: int, couple_options: dict, *, cost=sweep_cost,
                what: str = "the sweep", n_systems: int = 1) -> None:
    """:func:`check_budget` for a sweep over ``n`` values of ``parameter`` (IBPAs or gaps),
    of ``n_systems`` systems, with the couple options ``couple_options`` (their ``modes``
    and ``allow_large``); the parameter named is ``"modes"`` when the coupled-mode order
    weighs more than the number of cases, ``"systems"`` when the systems do."""
    modes = couple_options.get("modes")
    seconds, nbytes = cost(n, modes, n_systems)
    factor, n_cases = modes_factor(modes), n * n_systems
    if factor > n_cases:
        name, value = "modes", modes
    else:
        name, value = ("systems", n_systems) if n_systems > n else (parameter, n)
    allow = couple_options.get("allow_large", False)
    allow = isinstance(allow, (bool, np.bool_)) and bool(allow)  # a bad value is refused by couple
    check_budget(name, value, seconds=seconds, nbytes=nbytes, allow_large=allow,
                 what=f"{what} ({n} x {n_systems} cases, modes = {modes})")


def check_cascade_budget(space_chord, mach, reduced_frequency, n_points, n_modes, *, allow_large=False):
    """Hold one isolated cascade to the work budget (after :func:`rowcouple.base.domain.check_cascade`).

    The parameter named is ``n_modes`` when the modal kernel outweighs the collocation
    tensors, else ``n_points``.
    """
    seconds, nbytes = cascade_cost(n_points, n_modes)
    tensor_only, _ = cascade_cost(n_points, 0)
    name, value = ("n_modes", n_modes) if seconds > 2 * tensor_only else ("n_points", n_points)
    inputs = f"mach = {mach:.6g}, reduced_frequency = {reduced_frequency:.6g}, space_chord = {space_chord:.6g}"
    check_budget(name, value, seconds=seconds, nbytes=nbytes, allow_large=allow_large,
                 what=f"the cascade of {inputs} (n_points = {n_points}, n_modes = {n_modes})")
