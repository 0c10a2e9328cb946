"""Run the reference-point scan on the fine grid and the Fig. 9 / Fig. 10 checks; print a report.

Usage (minutes; one BLAS thread)::

    PYTHONPATH=. nice python3 benchmarks/scan_reference_points_fine.py OUT_DIR

Writes ``OUT_DIR/scan_fine.txt`` (the whole table), ``OUT_DIR/report.txt`` (the
numbers of every claim for the faithful and the "paper" variants) and prints the
report. Nothing here is part of the default figure output.
"""

import sys
import time
from pathlib import Path

import numpy as np

from rowcouple.response import forced
from rowcouple.base.threads import single_threaded_blas
from rowcouple.flow.configurations import configuration_II
from rowcouple.paper.reconstruction import FINE, fig6_least_stable, format_scan, scan_reference_points

COLUMNS = ("variant", "fig3_unstable_15", "fig3_shortfall", "fig3_separation", "fig3_band_5",
           "fig6_unstable", "fig6_unstable_to", "fig6_stabilising", "fig6_stabilising_from",
           "fig6_destabilising", "fig7_less_stable", "fig8_unstable", "fig8_re",
           "pass_fig3", "pass_fig3_near", "pass_fig6_unstable", "pass_fig6_stabilising",
           "pass_fig6_destabilising", "pass_fig7", "pass_fig8", "pass_fig3_and_fig6")


def main(out):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    lines = []

    def say(text=""):
        print(text, flush=True)
        lines.append(text)

    t0 = time.perf_counter()
    table = scan_reference_points(grid=FINE)
    t_scan = time.perf_counter() - t0
    (out / "scan_fine.txt").write_text(format_scan(table, COLUMNS) + "\n")
    say(f"scan: {len(table['variant'])} cases in {t_scan:.1f} s")
    for key in ("pass_fig3", "pass_fig3_near", "pass_fig6_unstable", "pass_fig6_stabilising",
                "pass_fig6_destabilising", "pass_fig7", "pass_fig8", "pass_fig3_and_fig6"):
        ok = [str(v) for v, p in zip(table["variant"], table[key]) if p]
        say(f"{key}: {len(ok)}: " + "; ".join(ok))
    say()
    say(format_scan(table, COLUMNS, only=np.isin(table["variant"], ["all LE", "TE: in A+, out A+",
                                                                    "TE: in A+, in G, out A+"])))

    for v in ("faithful", "paper"):
        t = time.perf_counter()
        f6 = fig6_least_stable(v, FINE.fig6_deltas, FINE.fig6_betas, dc=True)
        say(f"\nFig. 6 with DC, {v}: {time.perf_counter() - t:.1f} s")
        d = np.asarray(FINE.fig6_deltas)
        for sol in ("NC", "AC", "DC", "DC_all"):
            m = f6["solution"] == sol
            re = f6["re"][m]
            unst = d[re > 0]
            say(f"  {sol}: max Re {re.max():+.4f}; unstable delta {unst.min() if unst.size else 'none'}.."
                f"{unst.max() if unst.size else ''}; re at 0, 0.3, 0.325, 0.35, 0.375, 0.8, 1: "
                + ", ".join(f"{re[np.isclose(d, x)][0]:+.4f}" for x in (0, 0.3, 0.325, 0.35, 0.375, 0.8, 1.0)))

    # Fig. 9 and Fig. 10
    for v in ("faithful", "paper"):
        fr = forced.forced_response(configuration_II(), [0.95, 1.05], reference_points=v)
        pk = forced.peak_ratio(configuration_II(), reference_points=v)
        say(f"\nFig. 9 {v}: peak ratio AC {pk['AC']:.4f} DC {pk['DC']:.4f}; off-resonance AC "
            f"{fr.ratio_ac[0]:.4f} (0.95) {fr.ratio_ac[1]:.4f} (1.05)")
        cs = fr.excitation.coupled
        say(f"  |CG22/CG2_iso| = {abs(cs.CG[1, 1] / cs.CG_isolated[1]):.4f}, "
            f"|C22/C2_iso| = {abs(cs.C[1, 1] / cs.C_isolated[1]):.4f}")
    gaps = np.round(np.arange(41) * 0.025, 3)
    for v in ("faithful", "paper"):
        for norm in ("own", "baseline"):
            t = time.perf_counter()
            for sol in (1.45, 1.5, 1.55):
                r = forced.peak_ratio_vs_gap(gaps, sol, normalisation=norm, reference_points=v)
                say(f"Fig. 10 {v} {norm} c/s={sol}: AC {100 * (r['AC'].min() - 1):+.1f}%..{100 * (r['AC'].max() - 1):+.1f}%"
                    f" (mean {100 * (r['AC'].mean() - 1):+.1f}%), DC {100 * (r['DC'].min() - 1):+.1f}%.."
                    f"{100 * (r['DC'].max() - 1):+.1f}%")
            say(f"  ({time.perf_counter() - t:.1f} s)")
    for sol in (1.45, 1.5, 1.55):
        exc = forced.wake_excitation(configuration_II(0.5, sol))
        nc = forced.peak_ratio(configuration_II(0.5, sol))["NC_peak"]
        say(f"isolated stator, c/s={sol}: lambda {exc.reduced_frequency:.2f}, IBPA {exc.stator_ibpa_deg:.1f}, "
            f"peak {nc[0]:.4f} at omega/omega_u {nc[1]:.5f}")
    say(f"\ntotal {time.perf_counter() - t0:.1f} s")
    (out / "report.txt").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    with single_threaded_blas():
        main(sys.argv[1] if len(sys.argv) > 1 else "/tmp/rowcouple_scan")
