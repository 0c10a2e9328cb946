r"""Write every figure of the paper, its data and the claims table: :func:`write_all`.

``python -m rowcouple figures --out DIR`` calls :func:`write_all`. It writes

* ``fig2.png`` .. ``fig10.png`` (Fig. 2 only if :mod:`rowcouple.noise` provides
  ``fig2_data``), drawn by :mod:`rowcouple.plotting` on the Agg canvas (no
  display, no global backend change);
* ``fig2.csv`` .. ``fig10.csv``, the data of :mod:`rowcouple.paper` with a header
  row of exactly its columns (:data:`rowcouple.paper.COLUMNS`);
* ``claims.csv`` (figure, claim, paper, reproduced) from
  :func:`rowcouple.paper.claims`, also printed as an aligned table, followed by
  the wall time.

The two configurations share no isolated-row coefficients, so their figures are
computed in separate processes (``jobs=2``), Fig. 2 in a third task.
"""

from __future__ import annotations

import csv
import hashlib
import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from . import paper, plotting
from ._threads import single_threaded_blas

__all__ = ["write_all", "write_csv", "format_table", "file_sha256", "DATA_TAG", "FIG2_OPTIONS", "TITLES"]

#: Options passed to :func:`rowcouple.noise.fig2_data` by :func:`write_all`: a Mach
#: step of 0.05 (instead of that function's default 0.01) keeps the run short.
FIG2_OPTIONS = {"machs": np.round(np.arange(0.05, 0.951, 0.05), 2)}

TITLES = {
    "fig2": "Fig. 2 Rotor-stator interaction noise: downstream-running acoustic wave",
    "fig3": "Fig. 3 Configuration I rotor stability: AC vs NC",
    "fig4": "Fig. 4 Configuration I stability: DC solution",
    "fig5": "Fig. 5 Configuration I stability: AC vs DC",
    "fig6": "Fig. 6 Effect of axial gap on least stable solution, configuration I",
    "fig7": "Fig. 7 Configuration II stator stability: AC vs NC",
    "fig8": "Fig. 8 Configuration II stability: DC solution",
    "fig9": "Fig. 9 Forced response of configuration II stator vs frequency",
    "fig10": "Fig. 10 Peak stator forced response vs gap and rotor solidity",
}
_ROW_NAMES = {"fig4": ("stator 1", "rotor", "stator 2"), "fig8": ("rotor 1", "stator", "rotor 3")}


#: Prefix of the PNG text chunk that records the SHA-256 of the figure's CSV data.
DATA_TAG = "rowcouple data sha256"


def file_sha256(path):
    """SHA-256 hex digest of a file's bytes."""
    with open(path, "rb") as fh:
        return hashlib.sha256(fh.read()).hexdigest()


def _fmt(value):
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.10g}"
    return str(value)


def write_csv(path, columns, table):
    """Write ``table`` (dict of equal-length arrays) with a header row of ``columns``."""
    n = len(table[columns[0]]) if columns else 0
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(columns)
        for i in range(n):
            w.writerow([_fmt(table[c][i]) for c in columns])
    return path


def format_table(table, columns):
    """The claims (or any) table as aligned text columns."""
    cols = [[str(c)] + [str(v) for v in table[c]] for c in columns]
    widths = [max(len(s) for s in col) for col in cols]
    lines = []
    for i in range(len(cols[0])):
        lines.append("  ".join(col[i].ljust(w) for col, w in zip(cols, widths)).rstrip())
        if i == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


def _fig2_task(options):
    t = time.perf_counter()
    data = paper.fig2(**options)
    return ({} if data is None else {"fig2": data}), ({} if data is None else {"fig2": time.perf_counter() - t})


def _single_threaded(fn, *args):
    """Run ``fn(*args)`` with one BLAS thread (in a worker process or in the parent)."""
    with single_threaded_blas():
        return fn(*args)


def _compute(jobs, fig2_options):
    tasks = [(paper.config_II_data, ()), (paper.config_I_data, ()), (_fig2_task, (fig2_options,))]
    data, timings = {}, {}
    if jobs > 1:
        try:
            ctx = multiprocessing.get_context("fork") if "fork" in multiprocessing.get_all_start_methods() \
                else None
            with ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
                futures = [pool.submit(_single_threaded, fn, *args) for fn, args in tasks]
                for fut in futures:
                    d, t = fut.result()
                    data.update(d)
                    timings.update(t)
            return data, timings
        except (OSError, PermissionError, NotImplementedError) as exc:  # no processes available
            print(f"note: running serially ({exc})")
    for fn, args in tasks:
        d, t = _single_threaded(fn, *args)
        data.update(d)
        timings.update(t)
    return data, timings


def _draw(name, table):
    fig = Figure(figsize=(10, 4.2) if name == "fig2" else (6.6, 5.4), constrained_layout=True)
    FigureCanvasAgg(fig)
    title = TITLES[name]
    if name == "fig2":
        axs = [fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)]
        plotting.noise_amplitude(table, axs)
        fig.suptitle(title, fontsize=10)
    else:
        ax = fig.add_subplot(1, 1, 1)
        if name in ("fig3", "fig5", "fig7"):
            plotting.root_locus(table, ax, title=title)
        elif name in ("fig4", "fig8"):
            plotting.dc_root_locus(table, ax, row_names=_ROW_NAMES[name], title=title)
        elif name == "fig6":
            plotting.least_stable_vs_gap(table, ax, title=title)
        elif name == "fig9":
            plotting.response_ratio(table, ax, title=title)
        elif name == "fig10":
            plotting.peak_ratio_vs_gap(table, ax, title=title)
    return fig


def write_all(out_dir, *, jobs: int = 2, fig2_options=None, verbose: bool = True):
    """Compute every figure, write PNG and CSV files and the claims table.

    Parameters
    ----------
    out_dir : str or path
        Output directory (created if needed).
    jobs : int, optional
        Worker processes (1 = serial).
    fig2_options : dict, optional
        Passed to :func:`rowcouple.noise.fig2_data` (default :data:`FIG2_OPTIONS`).
    verbose : bool, optional
        Print the claims table and the wall time.

    Returns
    -------
    list of str
        The files written.
    """
    t0 = time.perf_counter()
    os.makedirs(out_dir, exist_ok=True)
    data, timings = _compute(int(jobs), FIG2_OPTIONS if fig2_options is None else fig2_options)
    t_data = time.perf_counter() - t0
    written = []
    for name in sorted((k for k in data if k in paper.COLUMNS), key=lambda s: int(s[3:])):
        csv_path = write_csv(os.path.join(out_dir, f"{name}.csv"), paper.COLUMNS[name], data[name])
        written.append(csv_path)
        fig = _draw(name, data[name])
        path = os.path.join(out_dir, f"{name}.png")
        # the PNG names the data it was drawn from, so a stale image can be detected
        fig.savefig(path, dpi=130, metadata={"Description": f"{DATA_TAG} {file_sha256(csv_path)}"})
        written.append(path)
    table = paper.claims(data, timings)
    written.append(write_csv(os.path.join(out_dir, "claims.csv"), paper.CLAIM_COLUMNS, table))
    wall = time.perf_counter() - t0
    if verbose:
        print(format_table(table, paper.CLAIM_COLUMNS))
        per = ", ".join(f"{k} {v:.1f} s" for k, v in sorted(timings.items(), key=lambda kv: int(kv[0][3:])))
        print(f"\ndata {t_data:.1f} s ({per}); total wall time {wall:.1f} s with jobs={jobs}")
    return written
