"""Convergence in K of the coupled-mode model with its convected remainder in closed form.

Run ``PYTHONPATH=. python3 benchmarks/coupled_modes_convergence.py [OUT.csv]`` from the
repository root. For two stationary rows (:func:`rowcouple.coupling.tandem.tandem_system`)
it prints, for every case and gap 0.25, 0.5, 1.0, the relative error
|Delta C_model - Delta C_direct| / |Delta C_direct| (Delta C = C_AA - C_A isolated) of

* ``1 mode``: the paper's one-wave model with its decaying waves,
  ``couple(..., include_decaying=True)``;
* ``K = 0 .. 8``: ``couple(..., modes=K, include_decaying=True)`` (the default
  ``vortical="all"``: every convected wave in closed form, the acoustic ones truncated),

against the direct two-row solve :func:`rowcouple.coupling.tandem.solve` (``modes=None``:
nothing truncated). The first case is the one the model was developed on (that of
``tests/test_tandem_vs_modes.py``); the next five change stagger, pitch, Mach number,
reduced frequency, IBPA, the pitch ratio (1:1 and 1:2) and the tangential offset, and
were not looked at before the model was written.

The decay of the first acoustic order left out
-----------------------------------------------
With the convected waves complete, what ``modes=K`` leaves out are the acoustic waves
of the orders beyond K, all cut off. One of them crosses the gap g with the factor
:math:`D_K = e^{-|\\mathrm{Im}\\,k|g}`, :math:`|\\mathrm{Im}\\,k^\\pm| = |R_s|/(1 - M_x^2)`
(:mod:`rowcouple.flow.modes`), and the slowest of them, the first order left out,
should set the error: ``decay K=k`` is :math:`D_k` (:func:`first_dropped_decay`, the
smallest rate over the waves that ``modes=K + 1`` adds), ``K(1e-3)`` the smallest K
with :math:`D_K \\le 10^{-4}`, i.e. :math:`|\\mathrm{Im}\\,k|\\,g \\ge \\ln 10^4 = 9.2`
(:func:`order_for`: the tolerance over ten; on the first six cases a factor of five or
less would pick K = 2 at gap 0.5 of the fourth, 1.2e-3), and ``error at K(1e-3)`` the
error there.
The last five cases were chosen after that, to test the prediction: a large pitch and
a high Mach number (slow decay), a small pitch at a high frequency, a 60 deg stagger,
a 2:1 pitch-to-chord (the slowest), a 1:2 pair at M 0.75. ``direct dN`` is the
relative change of the direct solve's Delta C when its collocation points are
multiplied by four: how accurate the reference itself is.

With ``OUT.csv`` the table is also written as CSV.
"""

from __future__ import annotations

import csv
import sys
import time

import numpy as np

from rowcouple.coupling import tandem
from rowcouple.coupling.system import couple
from rowcouple.coupling.truncation import first_dropped_decay, modes_for
from rowcouple.isolated.cascade import default_points

GAPS = (0.25, 0.5, 1.0)
ORDERS = tuple(range(9))
#: The tolerance of the ``K(1e-3)`` column and the factor below it that the decay must reach.
TOL, MARGIN = 1e-3, 10.0
#: (label, s_A/c, stagger [deg], M, lambda, beta_A [deg], blades, tangential offset of B [c])
CASES = [
    ("tuned: s 1, 30 deg, M 0.5, lam 1, beta 20", 1.0, 30.0, 0.5, 1.0, 20.0, (1, 1), 0.0),
    ("tuned, 1:2 pitch", 1.0, 30.0, 0.5, 1.0, 20.0, (1, 2), 0.0),
    ("s 0.7, 45 deg, M 0.3, lam 0.5, beta 60", 0.7, 45.0, 0.3, 0.5, 60.0, (1, 1), 0.1),
    ("s 1.3, -20 deg, M 0.7, lam 2, beta -100", 1.3, -20.0, 0.7, 2.0, -100.0, (1, 1), 0.0),
    ("s 1.3, 0 deg, M 0.6, lam 2pi, beta 90, 1:2", 1.3, 0.0, 0.6, 6.283185307179586, 90.0, (1, 2), 0.25),
    ("s 0.8, 50 deg, M 0.45, lam 1.5, beta 150, 1:2", 0.8, 50.0, 0.45, 1.5, 150.0, (1, 2), -0.3),
]
#: Chosen after the decay prediction, to test it (module docstring).
ADDED_CASES = [
    ("added: s 1.5, 15 deg, M 0.8, lam 1, beta 30", 1.5, 15.0, 0.8, 1.0, 30.0, (1, 1), 0.0),
    ("added: s 0.6, -40 deg, M 0.5, lam 3, beta -45, 1:2", 0.6, -40.0, 0.5, 3.0, -45.0, (1, 2), 0.05),
    ("added: s 1, 60 deg, M 0.6, lam 0.8, beta 120", 1.0, 60.0, 0.6, 0.8, 120.0, (1, 1), 0.2),
    ("added: s 2, 10 deg, M 0.4, lam 1.2, beta -150", 2.0, 10.0, 0.4, 1.2, -150.0, (1, 1), -0.4),
    ("added: s 1.2, -50 deg, M 0.75, lam 4, beta 170, 1:2", 1.2, -50.0, 0.75, 4.0, 170.0, (1, 2), 0.0),
]


def _delta(cs):
    return cs.C[0, 0] - cs.C_isolated[0]


def order_for(system, j, reduced_frequency, ibpa_deg, tol=TOL, margin=MARGIN):
    """The package's recommended K (:func:`rowcouple.coupling.truncation.modes_for`)."""
    return modes_for(system, j, reduced_frequency, ibpa_deg, tol=tol, margin=margin)


def table(cases=None):
    rows = []
    for label, s, xi, mach, lam, beta, blades, offset in (CASES + ADDED_CASES if cases is None else cases):
        for gap in GAPS:
            ref = tandem.solve(s, xi, mach, lam, beta, gap, blades=blades, tangential_offset=offset).delta
            fine = tandem.solve(s, xi, mach, lam, beta, gap, blades=blades, tangential_offset=offset,
                                n_points=4 * default_points(mach, lam)).delta
            system = tandem.tandem_system(s, xi, mach, gap, blades=blades)
            kw = dict(ibpa_deg=beta, include_decaying=True, tangential_offsets=[0.0, offset])
            errs = {"1 mode": abs(_delta(couple(system, 0, lam, **kw)) - ref) / abs(ref)}
            decay = {}
            for k in ORDERS:
                errs[f"K={k}"] = abs(_delta(couple(system, 0, lam, modes=k, **kw)) - ref) / abs(ref)
                decay[f"decay K={k}"] = first_dropped_decay(system, 0, lam, beta, k)[1]
            k_tol = order_for(system, 0, lam, beta)
            at = errs[f"K={k_tol}"] if k_tol in ORDERS else \
                abs(_delta(couple(system, 0, lam, modes=k_tol, **kw)) - ref) / abs(ref)
            rows.append({"case": label, "gap": gap, "direct_re": ref.real, "direct_im": ref.imag,
                         "direct dN": abs(fine - ref) / abs(ref), **errs, **decay,
                         "K(1e-3)": k_tol, "error at K(1e-3)": at})
    return rows


def main(out=None):
    t0 = time.perf_counter()
    rows = table()
    keys = ["1 mode"] + [f"K={k}" for k in ORDERS]
    print(f"{'case':52s} {'gap':>5s} " + " ".join(f"{k:>8s}" for k in keys) + "  K(1e-3)  error there")
    for r in rows:
        print(f"{r['case']:52s} {r['gap']:5.2f} " + " ".join(f"{r[k]:8.1e}" for k in keys)
              + f"  {r['K(1e-3)']:>7}  {r['error at K(1e-3)']:8.1e}")
    print(f"\n{'predicted decay D_K of the first order left out':58s} "
          + " ".join(f"{k:>8s}" for k in keys[1:]))
    for r in rows:
        print(f"{r['case']:52s} {r['gap']:5.2f} " + " ".join(f"{r[f'decay K={k}']:8.1e}" for k in ORDERS))
    live = [(r[f"K={k}"], r[f"decay K={k}"]) for r in rows for k in ORDERS if r[f"K={k}"] > 1e-10]
    ratio = [e / d for e, d in live]
    print(f"\nerror / D_K over every entry above rounding (> 1e-10): {min(ratio):.1e} to {max(ratio):.1e}, "
          f"median {np.median(ratio):.2f}")
    fails = [(r["case"], r["gap"], r["K=4"]) for r in rows if r["K=4"] > 1e-3]
    print("K = 4 above 1e-3: " + "; ".join(f"{c} at gap {g}: {e:.1e}" for c, g, e in fails))
    worst = max(r["error at K(1e-3)"] for r in rows)
    print(f"worst error at the K(1e-3) of the decay criterion: {worst:.1e}; "
          f"worst K = 6: {max(r['K=6'] for r in rows):.1e}; "
          f"largest change of the direct solve with 4x the points: {max(r['direct dN'] for r in rows):.1e}; "
          f"{time.perf_counter() - t0:.0f} s")
    if out:
        with open(out, "w", newline="") as f:
            w = csv.DictWriter(f, list(rows[0]))
            w.writeheader()
            for r in rows:
                w.writerow({k: (f"{v:.3e}" if isinstance(v, float) and k != "gap" else v) for k, v in r.items()})


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
