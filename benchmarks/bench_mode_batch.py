"""The coupled-mode batch: a gap study's positions per excitation wave, against the dense solve.

Run ``PYTHONPATH=. python benchmarks/bench_mode_batch.py [K]`` from the repository root
(default K = 4). For configuration I (rotor IBPA 90 deg, lambda = 1) and the 101 gaps of
Fig. 6 it times, with the isolated rows' cache warm (their cascades are computed once per
wave and shared by every gap):

* the batch (:func:`rowcouple.coupling.sweep.couple_sweeps` with ``modes=K``): the rows'
  class blocks at every position and the system by elimination, (n - 1) W unknowns;
* the dense solve of the same systems (:func:`rowcouple.coupling.scattering.solve_wave_systems`
  on each position's full row matrices, 3 n W unknowns), as the coupled-mode model solved
  before;

and the cold cost of the wave's cascades. Minimum of three runs each; one BLAS thread.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from rowcouple.base.threads import single_threaded_blas
from rowcouple.coupling.scattering import solve_wave_systems
from rowcouple.coupling.sweep import couple_sweeps
from rowcouple.coupling.system import couple
from rowcouple.flow.configurations import configuration_I
from rowcouple.isolated import interface

DELTAS = np.round(np.arange(101) * 0.01, 2)


def best(f, repeats=3):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(order=4):
    systems = [configuration_I(float(d)) for d in DELTAS]
    kw = dict(modes=order, include_decaying=True, allow_large=True)
    with single_threaded_blas():
        interface.cache_clear()
        t0 = time.perf_counter()
        couple(systems[50], 1, 1.0, ibpa_deg=90.0, **kw)
        cold = time.perf_counter() - t0
        batch = best(lambda: couple_sweeps(systems, 1, 1.0, [90.0], **kw))
        solved = [couple(s, 1, 1.0, ibpa_deg=90.0, **kw) for s in systems[::10]]

        def dense():
            for cs in solved:
                stack = [np.stack([getattr(r, f) for r in cs.rows])[None]
                         for f in ("scatter", "motion", "gust", "moment_in")]
                solve_wave_systems(*stack, cs.C_isolated[None], cs.CG_isolated[None])

        dense_each = best(dense) / len(solved)
    W = solved[0].n_waves
    print(f"configuration I, K = {order} ({W} waves, 3 rows): one wave's cascades, cold: {cold:.2f} s")
    print(f"  batch of {len(systems)} gaps: {batch:.2f} s, {1e3 * batch / len(systems):.1f} ms per gap "
          f"(elimination, {2 * W} unknowns)")
    print(f"  dense solve: {1e3 * dense_each:.1f} ms per gap ({9 * W} unknowns); "
          f"ratio {dense_each / (batch / len(systems)):.0f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 4)
