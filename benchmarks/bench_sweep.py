"""The batched one-wave sweep against one couple() per IBPA, as ratios measured in one run.

Run ``python3 benchmarks/bench_sweep.py [--repeats R] [--gaps G]``. The isolated-row
coefficients are cached before timing (both paths read the same cache), so this times
what a sweep does besides the cascade solves. The compared calls alternate, A B A B ...,
and each figure is the minimum over the repeats.

1. one IBPA sweep of configuration I's rotor over Fig. 6's 72 IBPAs:
   ``[couple(...) for beta]`` (the path before ``rowcouple.coupling.sweep``) against
   ``couple_sweep`` (kinematics once, one batched solve);
2. the Fig. 6 gap study on G gaps (default 21: every 0.05 chord) with NC, AC and DC
   roots: per gap, one couple() per IBPA then ``dc_roots``, against ``coupled_sweeps``
   over all gaps then ``dc_roots_many``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from rowcouple.paper import data as paper
from rowcouple.flow.configurations import configuration_I
from rowcouple.coupling.system import couple
from rowcouple.response.stability import ac_roots, coupled_sweeps, dc_roots, dc_roots_many, nc_roots
from rowcouple.coupling.sweep import couple_sweep

J, LAM, BETAS = paper.MIDDLE, paper.LAMBDA, paper.FIG6_BETAS


def one_by_one(system):
    return [couple(system, J, LAM, ibpa_deg=float(b)) for b in BETAS]


def batched(system):
    return couple_sweep(system, J, LAM, BETAS)


def gap_study_one_by_one(systems):
    out = []
    for s in systems:
        cs = one_by_one(s)
        out.append((nc_roots(s, J, LAM, BETAS, couplings=cs).least_stable(),
                    ac_roots(s, J, LAM, BETAS, couplings=cs).least_stable(),
                    dc_roots(s, J, LAM, BETAS, couplings=cs).least_stable(J)))
    return out


def gap_study_batched(systems):
    sweeps = coupled_sweeps(systems, J, LAM, BETAS)
    dcs = dc_roots_many(systems, J, LAM, BETAS, couplings=sweeps)
    return [(nc_roots(s, J, LAM, BETAS, couplings=cs).least_stable(),
             ac_roots(s, J, LAM, BETAS, couplings=cs).least_stable(), dc.least_stable(J))
            for s, cs, dc in zip(systems, sweeps, dcs)]


def paired(a, b, repeats):
    """Minimum times of a() and b(), called alternately ``repeats`` times each."""
    ta = tb = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        a()
        ta = min(ta, time.perf_counter() - t0)
        t0 = time.perf_counter()
        b()
        tb = min(tb, time.perf_counter() - t0)
    return ta, tb


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--gaps", type=int, default=21)
    args = parser.parse_args(argv)
    system = configuration_I()
    systems = [configuration_I(float(d)) for d in np.linspace(0.0, 1.0, args.gaps)]
    # warm the isolated-row cache for both paths, and check they agree
    ref, new = one_by_one(system), batched(system)
    worst = max(float(np.max(np.abs(a.C - b.C)) / np.max(np.abs(a.C))) for a, b in zip(ref, new))
    rows_a, rows_b = gap_study_one_by_one(systems), gap_study_batched(systems)
    diff = max(abs(x[0] - y[0]) for ra, rb in zip(rows_a, rows_b) for x, y in zip(ra, rb))
    print(f"agreement: C to {worst:.1e} relative; least-stable roots of the gap study to {diff:.1e}")

    t1, t2 = paired(lambda: one_by_one(system), lambda: batched(system), args.repeats)
    print(f"{len(BETAS)}-IBPA sweep, warm cache:   one couple() per IBPA {t1 * 1e3:8.1f} ms, "
          f"batched {t2 * 1e3:7.1f} ms, ratio {t1 / t2:6.1f}")
    t3, t4 = paired(lambda: gap_study_one_by_one(systems), lambda: gap_study_batched(systems),
                    max(2, args.repeats // 2))
    print(f"Fig. 6 study, {args.gaps} gaps x {len(BETAS)} IBPAs, NC/AC/DC: one by one {t3:6.2f} s, "
          f"batched {t4:6.2f} s, ratio {t3 / t4:6.1f}")


if __name__ == "__main__":
    main()
