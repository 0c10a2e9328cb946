"""Timing of the coupled wave system against one isolated cascade solve.

Run ``python3 benchmarks/bench_coupling.py``. Cases (configuration I, rotor
reduced frequency 1, rotor IBPA 90 deg):

* one cascade solve: the isolated-row coefficients of the rotor, uncached
  (the cache emptied first: build, factorise, four excitations);
* ``couple`` cold: the 3-row system with an empty cache (two distinct cascades: the
  rotor and the two identical stators);
* ``couple`` warm: the same with the row coefficients cached (a 9 x 9 solve plus
  the frame and normalisation changes);
* a 200-point gap sweep: stator 2 moved through 200 gaps, warm cache;
* for Fig. 2: a 200-point gap sweep of the Kaji-Okazaki pair at M = 0.5.

What to read from it (one run at load average 1): one cascade
solve of the rotor takes about 3 times one warm ``couple`` (1.5 ms against 0.5 ms; the
product-integration kernel made the cascade solve 10-40 times cheaper than it was), and
a 200-point gap sweep about 230 warm couples, as it should: after the first point every
gap reuses the cached rows. The Mach sweep of Fig. 2 is different: every Mach number
needs two new cascades, up to about 1 s each near M = 0.95, where the product kernel's
split is ill-conditioned and the cascade falls back to the reference quadrature.
For whole sweeps over IBPAs and gaps see ``bench_sweep.py`` (the batched path).
"""

from __future__ import annotations

import time

import numpy as np

from rowcouple.flow.configurations import configuration_I, kaji_okazaki_pair
from rowcouple.coupling.system import couple, isolated_row_coefficients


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
        isolated_row_coefficients.cache_clear()  # the isolated-row interface's cache
        isolated_row_coefficients(rotor.spacing / rotor.chord, rotor.stagger_deg, rotor.mach,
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
