"""Timing of the isolated-cascade solver (a script, not a test).

Run from the repository root::

    python3 benchmarks/bench_cascade.py            # 7 repeats
    python3 benchmarks/bench_cascade.py --repeats 15
    OPENBLAS_NUM_THREADS=1 python3 benchmarks/bench_cascade.py   # single-threaded BLAS

The matrices are small (N <= a few hundred), so multithreaded BLAS mostly adds
overhead, and much more so on a busy machine; compare both settings.

Each case builds and solves a complete LINSUB table (:func:`rowcouple.linsub_table`)
at the default resolution, which is converged to better than 1e-6 of the largest
entry for these cases (see ``tests/test_cascade_convergence.py``). Reported: the
median over the repeats of ``time.perf_counter`` wall time, in ms per table, after
one warm-up call (the quadrature rule and the series tables are cached per process).
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import numpy as np

import rowcouple
from rowcouple import FlatPlateCascade, linsub_table

ROTOR = (1 / 1.4, 60.0, 0.8, 1.0)       # configuration-I rotor: s/c, stagger, M, lambda
STATOR_HF = (1 / 1.3, 0.0, 0.4, 16.32)  # configuration-II stator at the forced-response frequency
SWEEP = np.linspace(-180.0, 180.0, 25)  # the paper's 15 deg steps; no resonance on this grid


def median_time(func, repeats):
    func()  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7, help="timed repeats per case (default 7)")
    args = parser.parse_args(argv)
    n = args.repeats

    load = f", load average {os.getloadavg()[0]:.2f}" if hasattr(os, "getloadavg") else ""
    threads = os.environ.get("OPENBLAS_NUM_THREADS", "unset")
    print(f"rowcouple {rowcouple.__version__}, numpy {np.__version__}, Python {platform.python_version()}, "
          f"{os.cpu_count()} CPUs{load}, OPENBLAS_NUM_THREADS={threads}")
    print(f"median of {n} repeats (time.perf_counter), after one warm-up call\n")
    print(f"{'case':62s} {'N':>4s} {'R':>4s} {'ms/table':>10s} {'min ms':>8s}")

    def row(label, geom, beta, func, per):
        cas = FlatPlateCascade(*geom, beta, n_points=None)
        med, best = median_time(func, n)
        print(f"{label:62s} {cas.n_points:4d} {cas.n_modes:4d} {1e3 * med / per:10.1f} {1e3 * best / per:8.1f}")

    row("config-I rotor, beta = 90 deg (one table)", ROTOR, 90.0,
        lambda: linsub_table(*ROTOR, 90.0), 1)
    row(f"config-I rotor, {len(SWEEP)}-point beta sweep -180..180 (per table)", ROTOR, 90.0,
        lambda: [linsub_table(*ROTOR, b) for b in SWEEP], len(SWEEP))
    row("config-II stator, lambda = 16.32, beta = 55.4 deg (one table)", STATOR_HF, 55.4,
        lambda: linsub_table(*STATOR_HF, 55.4), 1)


if __name__ == "__main__":
    main()
