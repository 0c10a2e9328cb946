"""Timing ratios of the isolated-cascade solver, measured side by side in one run.

Run from the repository root (a script, not a test)::

    python3 benchmarks/bench_cascade.py              # 15 repeats, minimum of each
    python3 benchmarks/bench_cascade.py --repeats 31

Printed, each as the minimum over the repeats of ``time.perf_counter`` wall time after
one warm-up call (caches filled: the product kernel's per-N tensors, the series), and
as ratios of numbers measured in this same run (the machine is shared and its speed
drifts, so absolute times are not comparable between runs):

1. one LINSUB table, product kernel (the default) against the graded-quadrature
   reference kernel (``kernel="reference"``, the kernel used before), for the
   configuration-I rotor, the configuration-II stator at lambda = 16.32 and the
   Kaji-Okazaki stator (Fig. 2, M = 0.5);
2. a 25-IBPA batch (``linsub_table(..., ibpa_array)``) against 25 single calls of the
   reference kernel, and against 25 single calls of the product kernel;
3. the package's thread policy against an explicit one-thread block and against the
   BLAS default thread count (the policy switched off), one rotor table each.

The repeats of the compared calls alternate (A B A B ...), so a load change hits both.
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np
from threadpoolctl import threadpool_info, threadpool_limits

import rowcouple
from rowcouple import linsub_table
from rowcouple.base import threads as _threads

CASES = {
    "config-I rotor (1/1.4, 60 deg, M 0.8, lam 1, beta 90)": (1 / 1.4, 60.0, 0.8, 1.0, 90.0),
    "config-II stator (1/1.3, 0, M 0.4, lam 16.32, beta 55.4)": (1 / 1.3, 0.0, 0.4, 16.32, 55.4),
    "Kaji-Okazaki stator (1, -30 deg, M 0.5, lam 2 pi, beta 0)": (1.0, -30.0, 0.5, 2 * np.pi, 0.0),
}
SWEEP = np.linspace(-180.0, 180.0, 25)  # the paper's 15 deg steps; no resonance on this grid


def paired_minimum(funcs, repeats):
    """Minimum wall time of each function, the calls alternating, after one warm-up each."""
    for f in funcs:
        f()
    best = [np.inf] * len(funcs)
    for _ in range(repeats):
        for k, f in enumerate(funcs):
            t0 = time.perf_counter()
            f()
            best[k] = min(best[k], time.perf_counter() - t0)
    return best


def _unwrapped(func):
    """``func`` without the package's thread policy (BLAS at its default thread count)."""
    return getattr(func, "__wrapped__", func)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15, help="timed repeats per case (default 15)")
    args = parser.parse_args(argv)
    n = args.repeats
    load = f", load average {os.getloadavg()[0]:.2f}" if hasattr(os, "getloadavg") else ""
    blas = [(lib["internal_api"], lib["num_threads"]) for lib in threadpool_info() if lib["user_api"] == "blas"]
    print(f"rowcouple {rowcouple.__version__}, numpy {np.__version__}, Python {platform.python_version()}, "
          f"{os.cpu_count()} CPUs{load}, BLAS {blas}")
    print(f"minimum of {n} alternating repeats (time.perf_counter), after one warm-up call\n")

    print("1. one table: product kernel (default) vs graded-quadrature reference")
    print(f"   {'case':58s} {'product ms':>10s} {'reference ms':>12s} {'ratio':>7s}")
    for label, a in CASES.items():
        tp, tr = paired_minimum([lambda: linsub_table(*a), lambda: linsub_table(*a, kernel="reference")], n)
        print(f"   {label:58s} {1e3 * tp:10.2f} {1e3 * tr:12.2f} {tr / tp:7.1f}")

    print(f"\n2. {len(SWEEP)} IBPAs of the rotor, -180..180 deg: one batched call vs single calls")
    geom = CASES["config-I rotor (1/1.4, 60 deg, M 0.8, lam 1, beta 90)"][:4]
    tb, ts, tr = paired_minimum([lambda: linsub_table(*geom, SWEEP),
                                 lambda: [linsub_table(*geom, b) for b in SWEEP],
                                 lambda: [linsub_table(*geom, b, kernel="reference") for b in SWEEP]],
                                max(3, n // 3))
    print(f"   batch {1e3 * tb:.1f} ms; 25 single product calls {1e3 * ts:.1f} ms; "
          f"25 single reference calls {1e3 * tr:.1f} ms")
    print(f"   batch / 25 reference calls = 1/{tr / tb:.1f}; batch / 25 product calls = 1/{ts / tb:.1f}")

    print("\n3. thread policy, one rotor table (product kernel)")
    a = CASES["config-I rotor (1/1.4, 60 deg, M 0.8, lam 1, beta 90)"]
    raw = _unwrapped(linsub_table)

    def no_policy():
        # the table without any of the package's limits: the cascade's own wrapper is
        # bypassed by building it inside a block that pretends a limit is already set
        _threads._local.depth = 1
        try:
            return raw(*a)
        finally:
            _threads._local.depth = 0

    # the single-thread call: linsub_table inside a one-thread block entered before the
    # clock starts (entering threadpool_limits itself costs milliseconds)
    best = {"default": np.inf, "one": np.inf, "free": np.inf}
    for f in (lambda: linsub_table(*a), no_policy):
        f()
    for _ in range(n):
        t0 = time.perf_counter()
        linsub_table(*a)
        best["default"] = min(best["default"], time.perf_counter() - t0)
        with threadpool_limits(limits=1, user_api="blas"):
            t0 = time.perf_counter()
            linsub_table(*a)
            best["one"] = min(best["one"], time.perf_counter() - t0)
        t0 = time.perf_counter()
        no_policy()
        best["free"] = min(best["free"], time.perf_counter() - t0)
    t_def, t_one, t_free = best["default"], best["one"], best["free"]
    print(f"   default (policy) {1e3 * t_def:.2f} ms; inside a one-thread block {1e3 * t_one:.2f} ms; "
          f"BLAS default threads (policy off) {1e3 * t_free:.2f} ms")
    print(f"   default / one thread = {t_def / t_one:.2f}; policy off / default = {t_free / t_def:.2f}")


if __name__ == "__main__":
    main()
