"""LINSUB tables of this checkout against another checkout of rowcouple, runs alternating.

Run ``python3 benchmarks/bench_tables_vs_checkout.py OTHER_CHECKOUT [--runs 3]``, e.g.
with ``git worktree add --detach /tmp/old <commit>``. Each run is a fresh process
(``PYTHONPATH`` set to one checkout, one BLAS thread) that times, minimum of 15 calls
after a warm-up: one table of the configuration-I rotor, the configuration-II stator at
lambda = 16.32 and the Kaji-Okazaki stator, and 25 rotor IBPAs (one batched call in this
checkout, 25 single calls in the other, which may predate the batch). The two
checkouts run in turn, A B A B ..., and the ratios are of the minima over the runs.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]

PROBE = r"""
import json, sys, time
import numpy as np
from threadpoolctl import threadpool_limits
from rowcouple.isolated.linsub import linsub_table

cases = {"config-I rotor": (1 / 1.4, 60.0, 0.8, 1.0, 90.0),
         "config-II stator, lambda 16.32": (1 / 1.3, 0.0, 0.4, 16.32, 55.4),
         "Kaji-Okazaki stator": (1.0, -30.0, 0.5, 2 * np.pi, 0.0)}
betas = np.linspace(-180.0, 180.0, 25, endpoint=False) + 7.5
out = {}
with threadpool_limits(1):
    for name, a in cases.items():
        linsub_table(*a)
        best = np.inf
        for _ in range(15):
            t = time.perf_counter(); linsub_table(*a); best = min(best, time.perf_counter() - t)
        out[name] = best
    a = cases["config-I rotor"][:4]
    batch = sys.argv[1] == "batch"
    best = np.inf
    for _ in range(5):
        t = time.perf_counter()
        if batch:
            linsub_table(*a, betas)
        else:
            for b in betas:
                linsub_table(*a, float(b))
        best = min(best, time.perf_counter() - t)
    out["25 rotor IBPAs"] = best
print(json.dumps(out))
"""


def run(checkout, mode):
    env = dict(os.environ, PYTHONPATH=str(checkout), OPENBLAS_NUM_THREADS="1")
    res = subprocess.run([sys.executable, "-c", PROBE, mode], cwd=checkout, env=env, capture_output=True,
                         text=True, check=True)
    return json.loads(res.stdout)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("other", type=pathlib.Path, help="the other checkout (its repository root)")
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args(argv)
    new, old = {}, {}
    for _ in range(args.runs):
        for store, where, mode in ((old, args.other, "single"), (new, ROOT, "batch")):
            for k, v in run(where, mode).items():
                store[k] = min(v, store.get(k, float("inf")))
    width = max(map(len, new))
    print(f"{'':{width}s}  {'other ms':>9s}  {'this ms':>8s}  ratio")
    for k in new:
        print(f"{k:{width}s}  {old[k] * 1e3:9.2f}  {new[k] * 1e3:8.2f}  {old[k] / new[k]:5.1f}")


if __name__ == "__main__":
    main()
