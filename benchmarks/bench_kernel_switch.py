"""Where the product kernel is more accurate than the reference, and what it saves.

Run from the repository root (a script, not a test)::

    PYTHONPATH=. python benchmarks/bench_kernel_switch.py                    # the whole grid
    PYTHONPATH=. python benchmarks/bench_kernel_switch.py --csv out.csv      # and a CSV
    PYTHONPATH=. python benchmarks/bench_kernel_switch.py --no-timing        # errors only
    PYTHONPATH=. python benchmarks/bench_kernel_switch.py --no-accuracy      # times only
    PYTHONPATH=. python benchmarks/bench_kernel_switch.py --machs 0.9 0.95 0.99 --lambdas 0.5 1 2
    PYTHONPATH=. python benchmarks/bench_kernel_switch.py --batches          # mixed batches only

The product kernel (``rowcouple.isolated.batched``) splits the cascade's kernel as
``K = P/Delta + g log|Delta| + R`` and loses about log10(cond) digits, cond being the
split's conditioning ratio ``max|g log|Delta|| / max|K - P/Delta|``; above
``batched._SPLIT_COND_MAX`` a cascade is built with the graded-quadrature reference
instead. For every cascade of a grid (geometries and IBPAs x Mach x reduced frequency,
each at its default N and R; those outside the supported domain are skipped) the
script prints:

* ``cond``, the split's ratio at the first Chebyshev size Q, and the kernel the
  default build uses (``P`` product, ``R`` reference);
* ``e_prod``: the product rule forced on (``_SPLIT_COND_MAX`` = inf) against the
  reference refined to 200 nodes per side;
* ``e_Q``: the product rule forced on with 1.5 times the predicted Chebyshev size,
  against the refined reference (Q is adequate where this is not below e_prod);
* ``e_ref``: the reference at its default nodes against the refined one;
* ``e_fine``: the refined reference, 150 against 200 nodes per side, an upper estimate
  of the 200-node rule's own error, on every case with 1e3 < cond < 1e7 (where the
  switch is decided; on all with ``--fine-check``). Where it is not well below e_prod
  the refined reference cannot tell the product rule's error (the rotor at M = 0.99).
  More nodes are not possible in general: beyond about 240 per side (N >= 88) the
  graded rule's first node (tau = v^3 < 1e-14) falls on the collocation point in
  floating point;
* build times [ms], each the minimum over repeats after one warm-up call (tensors
  cached): the product rule on one cascade, the product rule per cascade of a
  24-IBPA batch (``FlatPlateCascade.batch``), the reference on one cascade, and the
  default build per cascade of the same batch (not timed where the cascade itself falls
  back to the reference and 24 reference builds would take over 5 s).

``--batches`` times instead the 24-IBPA batches of ``BATCHES`` (the IBPAs of ``IBPAS``),
whose split ratio crosses the switch with the IBPA, per cascade (minimum of 3 after a
warm-up), and prints which kernel each cascade got; it uses only the public build and
``kernel_used``, so it runs on older checkouts too (``PYTHONPATH=OTHER_CHECKOUT``).

Error measure: the LINSUB table (its finite entries) and the up- and downstream
waves of modes r = -1 and 1 scattered by plunge, pitch and the gust, each block
relative to its own largest entry, the larger of the two.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import os
import platform
import sys
import time

import numpy as np

import rowcouple
from rowcouple import FlatPlateCascade
from rowcouple.base.errors import DomainError, ResonanceError
from rowcouple.isolated import batched
from rowcouple.isolated.linsub import table_from_cascade

#: name -> (s/c, stagger [deg], IBPAs [deg]); the configuration-II stator and
#: configuration-I rotor spacings and staggers, and the Kaji-Okazaki stator.
GEOMETRIES = {
    "stator": (2.0 / 3.0, 0.0, (55.4, -100.0)),
    "rotor": (1.0 / 1.4, 60.0, (90.0, -140.0)),
    "kaji-okazaki": (1.0, -30.0, (0.0,)),
}
MACHS = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.99)
LAMBDAS = (0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 24.0, 32.0, 48.0, 64.0)
BATCH = 24  # IBPAs of the timed batch
#: (s/c, stagger [deg], M, lambda) of the batches timed by ``--batches``, and their IBPAs.
BATCHES = {
    "stator M 0.85, lambda 1": (2.0 / 3.0, 0.0, 0.85, 1.0),
    "stator M 0.9, lambda 0.5": (2.0 / 3.0, 0.0, 0.9, 0.5),
    "stator M 0.95, lambda 0.5": (2.0 / 3.0, 0.0, 0.95, 0.5),
    "stator M 0.8, lambda 4": (2.0 / 3.0, 0.0, 0.8, 4.0),
    "rotor M 0.95, lambda 2": (1.0 / 1.4, 60.0, 0.95, 2.0),
    "rotor M 0.99, lambda 0.5": (1.0 / 1.4, 60.0, 0.99, 0.5),
}
IBPAS = np.linspace(-180.0, 180.0, BATCH, endpoint=False) + 3.7  # none on a resonance here
#: The refined reference is checked against 150 nodes where 1e3 < cond < 1e7.
FINE_BAND = (1e3, 1e7)
FIELDS = ("geometry", "space_chord", "stagger_deg", "ibpa_deg", "mach", "lam", "N", "R", "Q", "cond",
          "default_kernel", "e_prod", "e_Q", "e_ref", "e_fine", "t_prod_ms", "t_prod_batch_ms",
          "t_ref_ms", "t_default_batch_ms")


@contextlib.contextmanager
def product_forced():
    """The product rule whatever the split's conditioning."""
    old = batched._SPLIT_COND_MAX
    batched._SPLIT_COND_MAX = np.inf
    try:
        yield
    finally:
        batched._SPLIT_COND_MAX = old


@contextlib.contextmanager
def chebyshev_scaled(factor):
    """The product rule with ``factor`` times the predicted Chebyshev size."""
    old = batched._predicted_size
    batched._predicted_size = lambda cas: factor * old(cas)
    try:
        yield
    finally:
        batched._predicted_size = old


def refined(args, nodes):
    """The reference rule with ``nodes`` Gauss points per side."""
    cas = FlatPlateCascade(*args, kernel="reference", _defer_build=True)
    cas._reference_nodes = nodes
    cas._build()
    return cas


def entries(cas):
    """[LINSUB table entries, waves of modes -1 and 1 of plunge, pitch and gust]."""
    table = table_from_cascade(cas)
    coeffs = cas.solve_upwash(np.stack([cas.upwash(e) for e in ("plunge", "pitch", "gust")], axis=1))
    waves = np.concatenate([np.ravel(w) for r in (-1, 1) for w in cas.waves(coeffs, r)[1:]])
    return [table[np.isfinite(table)], waves]


def error(blocks, ref):
    """Largest difference over the largest reference entry, of the worse block."""
    return max(float(np.max(np.abs(a - b)) / np.max(np.abs(b))) for a, b in zip(blocks, ref))


def best_time(func):
    """Minimum wall time [s] of func() after one warm-up call (3 repeats, 1 if it is slow)."""
    t0 = time.perf_counter()
    func()
    warm = time.perf_counter() - t0
    best = np.inf
    for _ in range(3 if warm < 0.5 else 1):
        t0 = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - t0)
    return best


def batch_ibpas(s, xi, mach, lam):
    """BATCH IBPAs spread over the circle, each moved off a resonance if it sits on one."""
    out = []
    for b in np.linspace(-180.0, 180.0, BATCH, endpoint=False) + 3.7:
        for shift in (0.0, 0.9, -0.9, 2.3):
            try:
                FlatPlateCascade(s, xi, mach, lam, b + shift, _defer_build=True)
            except ResonanceError:
                continue
            out.append(b + shift)
            break
    return np.array(out)


def measure(name, s, xi, beta, mach, lam, timing=True, accuracy=True, fine=False):
    """One row of the table (a dict of FIELDS), or None outside the supported domain."""
    args = (s, xi, mach, lam, beta)
    try:
        default = FlatPlateCascade(*args)
    except DomainError:
        return None
    row = dict(geometry=name, space_chord=s, stagger_deg=xi, ibpa_deg=beta, mach=mach, lam=lam,
               N=default.n_points, R=default.n_modes, Q=batched._first_size(default),
               cond=default._split_cond, default_kernel=default.kernel_used[0].upper())
    row.update(e_prod=np.nan, e_Q=np.nan, e_ref=np.nan, e_fine=np.nan)
    if accuracy:
        ref = entries(refined(args, 200))
        with product_forced():
            row["e_prod"] = error(entries(FlatPlateCascade(*args)), ref)
            with chebyshev_scaled(1.5):
                row["e_Q"] = error(entries(FlatPlateCascade(*args)), ref)
        row["e_ref"] = error(entries(FlatPlateCascade(*args, kernel="reference")), ref)
        if fine or FINE_BAND[0] < row["cond"] < FINE_BAND[1]:
            row["e_fine"] = error(entries(refined(args, 150)), ref)
    if timing:
        betas = batch_ibpas(s, xi, mach, lam)
        n = len(betas)
        def batch():
            return FlatPlateCascade.batch(s, xi, mach, lam, betas)

        with product_forced():
            row["t_prod_ms"] = 1e3 * best_time(lambda: FlatPlateCascade(*args))
            row["t_prod_batch_ms"] = 1e3 * best_time(batch) / n
        row["t_ref_ms"] = 1e3 * best_time(lambda: FlatPlateCascade(*args, kernel="reference"))
        if row["default_kernel"] == "P" or row["t_ref_ms"] * n < 5e3:
            row["t_default_batch_ms"] = 1e3 * best_time(batch) / n
        else:  # n reference builds, one by one (the batch shares nothing then): not timed
            row["t_default_batch_ms"] = np.nan
    else:
        row.update(t_prod_ms=np.nan, t_prod_batch_ms=np.nan, t_ref_ms=np.nan, t_default_batch_ms=np.nan)
    return row


HEADER = (f"{'geometry':12s} {'beta':>6s} {'M':>5s} {'lam':>6s} {'N':>4s} {'Q':>4s} {'cond':>8s} {'k':1s} "
          f"{'e_prod':>8s} {'e_Q':>8s} {'e_ref':>8s} {'e_fine':>8s} {'prod ms':>8s} {'batch ms':>8s} "
          f"{'ref ms':>8s} {'dflt ms':>8s}")


def line(r):
    f = lambda x: "       -" if not np.isfinite(x) else f"{x:8.1e}"
    t = lambda x: "       -" if not np.isfinite(x) else f"{x:8.2f}"
    return (f"{r['geometry']:12s} {r['ibpa_deg']:6.1f} {r['mach']:5.2f} {r['lam']:6.2f} {r['N']:4d} "
            f"{r['Q']:4d} {r['cond']:8.1e} {r['default_kernel']} {f(r['e_prod'])} {f(r['e_Q'])} {f(r['e_ref'])} "
            f"{f(r['e_fine'])} {t(r['t_prod_ms'])} {t(r['t_prod_batch_ms'])} {t(r['t_ref_ms'])} "
            f"{t(r['t_default_batch_ms'])}")


def time_batches():
    """Per-cascade time of each batch of BATCHES, and the kernel of each of its cascades."""
    title = f"batch of {BATCH} IBPAs"
    print(f"{title:28s} {'ms per cascade':>14s}  kernels (r reference, p product)")
    for name, geometry in BATCHES.items():
        cascades = FlatPlateCascade.batch(*geometry, IBPAS)
        t = best_time(lambda: FlatPlateCascade.batch(*geometry, IBPAS)) / len(IBPAS)
        print(f"{name:28s} {1e3 * t:14.2f}  {''.join(c.kernel_used[0] for c in cascades)}", flush=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--csv", help="also write the rows to this CSV file")
    parser.add_argument("--no-timing", action="store_true", help="errors only (much faster)")
    parser.add_argument("--no-accuracy", action="store_true", help="times only (no refined references)")
    parser.add_argument("--geometries", nargs="+", default=list(GEOMETRIES), choices=list(GEOMETRIES))
    parser.add_argument("--machs", nargs="+", type=float, default=MACHS)
    parser.add_argument("--lambdas", nargs="+", type=float, default=LAMBDAS)
    parser.add_argument("--batches", action="store_true", help="time the mixed batches of BATCHES only")
    parser.add_argument("--fine-check", action="store_true",
                        help="check the refined reference (200 against 150 nodes) on every case")
    args = parser.parse_args(argv)
    load = f", load average {os.getloadavg()[0]:.2f}" if hasattr(os, "getloadavg") else ""
    print(f"rowcouple {rowcouple.__version__}, numpy {np.__version__}, Python {platform.python_version()}, "
          f"{os.cpu_count()} CPUs{load}, OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, "
          f"_SPLIT_COND_MAX = {batched._SPLIT_COND_MAX:.3g}, "
          f"rowcouple from {os.path.dirname(rowcouple.__file__)}")
    if args.batches:
        time_batches()
        return []
    print(HEADER)
    rows = []
    out = open(args.csv, "w", newline="") if args.csv else None
    writer = csv.DictWriter(out, FIELDS) if out else None
    if writer:
        writer.writeheader()
    for name in args.geometries:
        s, xi, betas = GEOMETRIES[name]
        lambdas = (2 * np.pi,) if name == "kaji-okazaki" else args.lambdas
        for beta in betas:
            for mach in args.machs:
                for lam in lambdas:
                    r = measure(name, s, xi, beta, mach, lam, timing=not args.no_timing,
                                accuracy=not args.no_accuracy, fine=args.fine_check)
                    if r is None:
                        continue
                    rows.append(r)
                    print(line(r), flush=True)
                    if writer:
                        writer.writerow(r)
                        out.flush()
    if out:
        out.close()
    summary(rows)
    return rows


def summary(rows, bound=1e-8):
    """The largest ratio below which the product rule was never worse than the reference
    at its default nodes nor than ``bound``, and the cases that end it.

    A case counts where the refined reference resolves the product rule's error
    (e_fine, where measured, below a third of e_prod); the others are listed apart.
    """
    rows = [r for r in rows if np.isfinite(r["e_prod"])]
    if not rows:
        return
    resolved = [r for r in rows if not r["e_fine"] >= r["e_prod"] / 3]
    bad = sorted((r for r in resolved if r["e_prod"] > min(r["e_ref"], bound)), key=lambda r: r["cond"])
    limit = bad[0]["cond"] if bad else np.inf
    good = [r for r in resolved if r["cond"] < limit]
    worst = max(good, key=lambda r: r["e_prod"])
    print(f"\n{len(rows)} cascades; below cond = {limit:.3g} the product rule is within {bound:g} and no "
          f"less accurate than the reference on all {len(good)} where the refined reference resolves it "
          f"(worst e_prod {worst['e_prod']:.1e} at cond {worst['cond']:.2g})"
          + ("; the first cases where it is not:" if bad else ""))
    for r in bad[:5]:
        print("  " + line(r))
    unresolved = [r for r in rows if r not in resolved and r["cond"] < limit]
    if unresolved:
        print("below that cond, the refined reference's own error (e_fine) is not below e_prod / 3 on:")
        for r in unresolved:
            print("  " + line(r))


if __name__ == "__main__":
    sys.exit(0 if main() is not None else 1)
