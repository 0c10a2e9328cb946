"""Convergence in K of the coupled-mode model with its convected remainder in closed form.

Run ``PYTHONPATH=. python3 benchmarks/coupled_modes_convergence.py [OUT.csv]`` from the
repository root. For two stationary rows (:func:`rowcouple.coupling.tandem.tandem_system`)
it prints, for every case and gap 0.25, 0.5, 1.0, the relative error
|Delta C_model - Delta C_direct| / |Delta C_direct| (Delta C = C_AA - C_A isolated) of

* ``1 mode``: the paper's one-wave model with its decaying waves,
  ``couple(..., include_decaying=True)``;
* ``K = 0 .. 6``: ``couple(..., modes=K, include_decaying=True)`` (the default
  ``vortical="all"``: every convected wave in closed form, the acoustic ones truncated),

against the direct two-row solve :func:`rowcouple.coupling.tandem.solve` (``modes=None``:
nothing truncated). The first case is the one the model was developed on (that of
``tests/test_tandem_vs_modes.py``); the others change stagger, pitch, Mach number,
reduced frequency, IBPA, the pitch ratio (1:1 and 1:2) and the tangential offset, and
were not looked at before the model was written. With ``OUT.csv`` the table is also
written as CSV.
"""

from __future__ import annotations

import csv
import sys
import time

from rowcouple.coupling import tandem
from rowcouple.coupling.system import couple

GAPS = (0.25, 0.5, 1.0)
ORDERS = tuple(range(7))
#: (label, s_A/c, stagger [deg], M, lambda, beta_A [deg], blades, tangential offset of B [c])
CASES = [
    ("tuned: s 1, 30 deg, M 0.5, lam 1, beta 20", 1.0, 30.0, 0.5, 1.0, 20.0, (1, 1), 0.0),
    ("tuned, 1:2 pitch", 1.0, 30.0, 0.5, 1.0, 20.0, (1, 2), 0.0),
    ("s 0.7, 45 deg, M 0.3, lam 0.5, beta 60", 0.7, 45.0, 0.3, 0.5, 60.0, (1, 1), 0.1),
    ("s 1.3, -20 deg, M 0.7, lam 2, beta -100", 1.3, -20.0, 0.7, 2.0, -100.0, (1, 1), 0.0),
    ("s 1.3, 0 deg, M 0.6, lam 2pi, beta 90, 1:2", 1.3, 0.0, 0.6, 6.283185307179586, 90.0, (1, 2), 0.25),
    ("s 0.8, 50 deg, M 0.45, lam 1.5, beta 150, 1:2", 0.8, 50.0, 0.45, 1.5, 150.0, (1, 2), -0.3),
]


def _delta(cs):
    return cs.C[0, 0] - cs.C_isolated[0]


def table():
    rows = []
    for label, s, xi, mach, lam, beta, blades, offset in CASES:
        for gap in GAPS:
            ref = tandem.solve(s, xi, mach, lam, beta, gap, blades=blades, tangential_offset=offset).delta
            system = tandem.tandem_system(s, xi, mach, gap, blades=blades)
            kw = dict(ibpa_deg=beta, include_decaying=True, tangential_offsets=[0.0, offset])
            errs = {"1 mode": abs(_delta(couple(system, 0, lam, **kw)) - ref) / abs(ref)}
            for k in ORDERS:
                errs[f"K={k}"] = abs(_delta(couple(system, 0, lam, modes=k, **kw)) - ref) / abs(ref)
            rows.append({"case": label, "gap": gap, "direct_re": ref.real, "direct_im": ref.imag, **errs})
    return rows


def main(out=None):
    t0 = time.perf_counter()
    rows = table()
    keys = ["1 mode"] + [f"K={k}" for k in ORDERS]
    print(f"{'case':48s} {'gap':>5s} " + " ".join(f"{k:>8s}" for k in keys))
    for r in rows:
        print(f"{r['case']:48s} {r['gap']:5.2f} " + " ".join(f"{r[k]:8.1e}" for k in keys))
    worst4 = max(r["K=4"] for r in rows)
    print(f"\nworst K = 4 error over all cases and gaps >= 0.25: {worst4:.1e}; "
          f"{time.perf_counter() - t0:.0f} s")
    if out:
        with open(out, "w", newline="") as f:
            w = csv.DictWriter(f, ["case", "gap", "direct_re", "direct_im"] + keys)
            w.writeheader()
            for r in rows:
                w.writerow({k: (f"{v:.3e}" if isinstance(v, float) and k not in ("gap",) else v)
                            for k, v in r.items()})


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None)
