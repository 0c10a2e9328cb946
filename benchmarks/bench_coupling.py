"""Timing of the coupled wave system against one isolated cascade solve.

Run ``python3 benchmarks/bench_coupling.py``. Cases (configuration I, rotor
reduced frequency 1, rotor IBPA 90 deg):

* one cascade solve: the isolated-row coefficients of the rotor, uncached
  (``isolated_row_coefficients.__wrapped__``: build, factorise, four excitations);
* ``couple`` cold: the 3-row system with an empty cache (two distinct cascades: the
  rotor and the two identical stators);
* ``couple`` warm: the same with the row coefficients cached (a 9 x 9 solve plus
  the frame and normalisation changes);
* a 200-point gap sweep: stator 2 moved through 200 gaps, warm cache;
* for Fig. 2: a 200-point gap sweep of the Kaji-Okazaki pair at M = 0.5.

Measured on the development machine (2 CPUs, load average about 5 from other jobs
running at the same time, so these are upper bounds; best of 5, two runs):

=====================================  ================
case                                   time
=====================================  ================
one cascade solve (rotor, N = 24)      88 - 121 ms
couple, 3 rows, cold cache             176 - 269 ms
couple, 3 rows, warm cache             0.37 - 0.54 ms
200-point gap sweep, 3 rows            90 - 127 ms
200-point gap sweep, Kaji-Okazaki      106 - 123 ms
=====================================  ================

Once the two distinct cascades are solved (cold call, about two cascade solves), one
coupled system costs about 0.4 ms, some 200 times less than one cascade solve, and a
whole 200-point gap sweep costs about one cascade solve: Fig. 6 and Fig. 10 style
sweeps are dominated by the first point. (The Mach sweep of Fig. 2 is not: every
Mach number needs two new cascades, up to about 1.3 s each at M = 0.95, where
N = 224 collocation points.)
"""

from __future__ import annotations

import time

import numpy as np

from rowcouple.configurations import configuration_I, kaji_okazaki_pair
from rowcouple.coupling import couple, isolated_row_coefficients


def best_of(fn, repeats=5, number=1):
    """Best wall time [s] of ``number`` calls of fn, over ``repeats`` trials, per call."""
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def main():
    system = configuration_I()
    rotor = system[1]
    lam, ibpa = 1.0, 90.0
    m_s = np.radians(ibpa)

    def cascade_solve():
        isolated_row_coefficients.cache_clear()  # also the isolated-row interface's cache behind it
        isolated_row_coefficients.__wrapped__(rotor.spacing / rotor.chord, rotor.stagger_deg, rotor.mach,
                                              lam, m_s, rotor.elastic_axis)

    def cold():
        isolated_row_coefficients.cache_clear()
        couple(system, 1, lam, ibpa_deg=ibpa)

    def warm():
        couple(system, 1, lam, ibpa_deg=ibpa)

    gaps = np.linspace(0.0, 2.0, 200)

    def sweep():
        for g in gaps:
            couple(system.replace_row(2, le_x=rotor.te_x + g), 1, lam, ibpa_deg=ibpa)

    def ko_sweep():
        for g in gaps:
            couple(kaji_okazaki_pair(0.5, g), 1, 2 * np.pi, m=0.0)

    results = [("one cascade solve (rotor)", best_of(cascade_solve)),
               ("couple, 3 rows, cold cache", best_of(cold))]
    warm()
    results.append(("couple, 3 rows, warm cache", best_of(warm, number=50)))
    results.append(("200-point gap sweep, 3 rows", best_of(sweep)))
    ko_sweep()
    results.append(("200-point gap sweep, Kaji-Okazaki", best_of(ko_sweep)))
    width = max(len(name) for name, _ in results)
    for name, t in results:
        print(f"{name:{width}s}  {t * 1e3:9.3f} ms")
    print(f"cache: {isolated_row_coefficients.cache_info()}")


if __name__ == "__main__":
    main()
