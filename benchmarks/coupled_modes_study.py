"""What one mode misses: Figs. 2, 6, 9 and 10 with the coupled-mode model beside the paper's.

A script, not a test. Run from the repository root::

    PYTHONPATH=. python3 benchmarks/coupled_modes_study.py            # K = 1, 2, 3
    PYTHONPATH=. python3 benchmarks/coupled_modes_study.py --kmax 2

For each figure it prints the paper's model (``modes=None``, decaying waves
dropped) and the coupled-mode model (``modes=K, include_decaying=True``) for
K = 1..kmax, the largest difference from the one-mode answer and the change
from K - 1 to K (convergence), and for Fig. 10 the wall time of the whole
study (3 solidities x 21 gaps, isolated-row responses reused across gaps) and
the cost per kept wave of one warm coupled solve.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from rowcouple.response import forced
from rowcouple.isolated import interface as isolated
from rowcouple.response import noise
from rowcouple.base.threads import single_threaded_blas
from rowcouple.flow.configurations import configuration_I, configuration_II
from rowcouple.response.stability import ac_roots, coupled_sweep, dc_roots


def options(K):
    return {} if K is None else {"modes": K, "include_decaying": True}


def fig2(ks):
    print("Fig. 2: |downstream m = 0 sound| per unit stator gust, gap 0.5 (Mach sweep)")
    machs = [0.3, 0.5, 0.6, 0.7, 0.8, 0.9]
    table = {K: np.array([abs(noise.downstream_amplitude(M, noise.DEFAULT_GAP, **options(K))) for M in machs])
             for K in ks}
    for i, M in enumerate(machs):
        print(f"  M = {M:4.2f}: " + "  ".join(f"K={K}: {table[K][i]:.5f}" for K in ks))
    _summary(table, ks)


def fig6(ks):
    print("Fig. 6: configuration I, least-stable AC and DC root real part over beta, vs delta/c")
    deltas = [0.05, 0.1, 0.2, 0.3, 0.5, 0.8]
    betas = np.arange(-175.0, 180.0, 5.0)
    for name in ("AC", "DC"):
        table = {}
        for K in ks:
            vals = []
            for d in deltas:
                system = configuration_I(d)
                cs = coupled_sweep(system, 1, 1.0, betas, **options(K))
                if name == "AC":
                    vals.append(ac_roots(system, 1, 1.0, betas, couplings=cs).least_stable()[0].real)
                else:
                    root, _ = dc_roots(system, 1, 1.0, betas, couplings=cs).least_stable(1)
                    vals.append(float(np.nanmax(root.real)))
            table[K] = np.array(vals)
        print(f"  {name}:")
        for i, d in enumerate(deltas):
            print(f"    delta = {d:4.2f}: " + "  ".join(f"K={K}: {table[K][i]:+.5f}" for K in ks))
        _summary(table, ks)


def fig9(ks):
    print("Fig. 9: configuration II stator, AC and DC response ratio over omega/omega_u")
    ratios = np.linspace(0.9, 1.1, 41)
    table_ac, table_dc = {}, {}
    for K in ks:
        fr = forced.forced_response(configuration_II(), ratios, **options(K))
        table_ac[K], table_dc[K] = fr.ratio_ac, fr.ratio_dc
    for name, table in (("AC", table_ac), ("DC", table_dc)):
        print(f"  {name}: peak ratio " + "  ".join(f"K={K}: {np.max(table[K]):.4f}" for K in ks))
        _summary(table, ks)


def fig10(ks):
    print("Fig. 10: peak ratio (AC, DC) vs upstream gap, rotor solidity 1.45, 1.5, 1.55 (21 gaps)")
    gaps = np.linspace(0.0, 1.0, 21)
    res = {}
    for K in ks:
        isolated.cache_clear()
        t = time.perf_counter()
        for sol in (1.45, 1.5, 1.55):
            res[K, sol] = forced.peak_ratio_vs_gap(gaps, sol, **options(K))
        wall = time.perf_counter() - t
        n_cascades = isolated.cache_info().misses
        exc = forced.wake_excitation(configuration_II(0.5, 1.5), **options(K))
        W = exc.coupled.n_waves
        t = time.perf_counter()
        for g in gaps:
            forced.wake_excitation(configuration_II(float(g), 1.5), **options(K))
        warm = (time.perf_counter() - t) / len(gaps)
        print(f"  K={K}: W = {W} waves, study {wall:.2f} s ({n_cascades} isolated-row solves), "
              f"warm couple {1e3 * warm:.1f} ms per gap = {1e3 * warm / W:.2f} ms per kept wave")
    for sol in (1.45, 1.5, 1.55):
        for name in ("AC", "DC"):
            table = {K: res[K, sol][name] for K in ks}
            print(f"  solidity {sol}, {name}: range " + "  ".join(
                f"K={K}: [{table[K].min():.4f}, {table[K].max():.4f}]" for K in ks))
            _summary(table, ks, indent="    ")


def _summary(table, ks, indent="  "):
    base = table[ks[0]]
    for a, b in zip(ks[:-1], ks[1:]):
        d = np.max(np.abs(table[b] - table[a]))
        print(f"{indent}max |K={b} - K={a}| = {d:.4g}" + (f"  (vs one mode: {np.max(np.abs(table[b] - base)):.4g})"
                                                          if a is not ks[0] else ""))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kmax", type=int, default=3)
    ap.add_argument("--figures", default="2,6,9,10")
    args = ap.parse_args()
    ks = [None] + list(range(1, args.kmax + 1))
    with single_threaded_blas():
        for f in args.figures.split(","):
            {"2": fig2, "6": fig6, "9": fig9, "10": fig10}[f.strip()](ks)


if __name__ == "__main__":
    main()
