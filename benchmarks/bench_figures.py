"""Time the Fig. 4 DC sweep and the whole figure run.

Usage::

    python3 benchmarks/bench_figures.py [--out DIR] [--jobs N] [--repeat R]

Prints, for the Fig. 4 beta sweep of configuration I (15 deg steps, lambda = 1):
the cold coupling sweep (isolated-row coefficients computed), the DC solve of all
cut-on and subresonant betas, and the warm sweep; then the wall time of
:func:`rowcouple.paper.figures.write_all`. The paper quotes about 5 minutes for the
Fig. 4 DC solutions on an 80486 PC.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np

from rowcouple.paper import figures
from rowcouple.paper import data as paper
from rowcouple.response import stability
from rowcouple.flow.configurations import configuration_I
from rowcouple.coupling.system import isolated_row_coefficients


def _clock(fn, *args, **kw):
    t, c = time.perf_counter(), time.process_time()
    out = fn(*args, **kw)
    return out, time.perf_counter() - t, time.process_time() - c


def bench_fig4(repeat=3):
    system = configuration_I()
    betas = paper.FIG3_BETAS
    isolated_row_coefficients.cache_clear()
    cs, wall_cold, cpu_cold = _clock(stability.coupled_sweep, system, 1, paper.LAMBDA, betas)
    dc_times = []
    for _ in range(repeat):
        dc, wall, _ = _clock(stability.dc_roots, system, 1, paper.LAMBDA, betas, couplings=cs)
        dc_times.append(wall)
    warm = []
    for _ in range(repeat):
        _, wall, _ = _clock(lambda: stability.dc_roots(system, 1, paper.LAMBDA, betas))
        warm.append(wall)
    n_cut = int(dc.cut_on.sum())
    print(f"Fig. 4 sweep: {len(betas)} betas ({n_cut} cut on), {dc.n_rows} roots each")
    print(f"  coupling sweep, cold cache   {wall_cold:8.3f} s wall  {cpu_cold:8.3f} s CPU")
    print(f"  DC solve (all betas, batch)  {min(dc_times):8.4f} s (best of {repeat})")
    print(f"  warm sweep + DC solve        {min(warm):8.4f} s (best of {repeat})")
    print(f"  DC iterations per root       max {int(dc.iterations.max())}, "
          f"mean {float(np.mean(dc.iterations[dc.solved])):.1f}")


def bench_write_all(out_dir, jobs):
    isolated_row_coefficients.cache_clear()
    paper._sweep_I.cache_clear()
    paper._sweep_II.cache_clear()
    written, wall, cpu = _clock(figures.write_all, out_dir, jobs=jobs, verbose=False)
    print(f"write_all(jobs={jobs}): {wall:.1f} s wall, {cpu:.1f} s CPU in the parent process, "
          f"{len(written)} files in {out_dir}")
    try:
        print(f"  load average now: {', '.join(f'{x:.1f}' for x in os.getloadavg())} "
              f"on {os.cpu_count()} CPUs")
    except OSError:
        pass


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=None, help="output directory (default: a temporary one)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    bench_fig4(args.repeat)
    if args.out is None:
        with tempfile.TemporaryDirectory() as tmp:
            bench_write_all(tmp, args.jobs)
    else:
        bench_write_all(args.out, args.jobs)


if __name__ == "__main__":
    main()
