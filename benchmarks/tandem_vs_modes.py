"""The wave models of rowcouple.coupling.system against the direct two-row solution.

Run ``python3 benchmarks/tandem_vs_modes.py [K_max]`` from the repository root
(``PYTHONPATH=.``). For two stationary rows (s_A/c = 1, stagger 30 deg, M = 0.5;
row B at s_B = s_A and s_B = s_A/2, gap g) it prints Delta C = C_AA - C_A_isolated
of :func:`rowcouple.coupling.tandem.solve` (the reference) beside

* the one-mode model, ``couple(...)``, and the one mode with its decaying
  acoustic waves, ``couple(..., include_decaying=True)``;
* the direct solution with only the p = 0 convected wave between the rows
  (``vortical="mode0"``, what the one-mode model keeps of row A's wake);
* the direct solution with its cross-kernels truncated to the modes
  m + 2 pi p / s_A, |p| <= K (``modes=K``): what a coupled-mode model that
  carries exactly those modes, with their decaying waves, must reproduce to
  rounding (for K = 0 it is ``couple(..., include_decaying=True)``, tested);
* the same truncation of the acoustic modes only, the convected ones complete
  in closed form (``vortical="all"``): exponential convergence in K;
* when ``couple`` accepts ``modes=``: the coupled-mode model for K = 0..K_max
  (with decaying waves, and only the kept convected waves: ``vortical="modes"``;
  ``benchmarks/coupled_modes_convergence.py`` shows the default ``vortical="all"``),
  its relative error against the reference ("ref") and
  against the direct solution truncated to the same kept tangential wavenumbers
  ("trunc", read from ``wave_kinematics.m`` of the coupled solution when it has
  one, else |p| <= K): the two must agree to rounding.

Relative errors are |Delta C_model - Delta C_direct| / |Delta C_direct|.
"""

from __future__ import annotations

import inspect
import sys

import numpy as np

from rowcouple.coupling import tandem
from rowcouple.coupling.system import couple

SPACE_CHORD, STAGGER, MACH = 1.0, 30.0, 0.5
#: (reduced frequency, IBPA of row A [deg], what is cut on)
CASES = [
    (1.0, 20.0, "r = 0 cut on"),
    (1.0, 120.0, "all cut off"),
    (2 * np.pi, 90.0, "r = 0 cut on"),
]
GAPS = (0.25, 0.5, 1.0, 2.0)
TRUNCATIONS = (0, 1, 2, 4, 8, 16, 32)
OFFSET = 0.0  # tangential position of row B's reference leading edge [c]


def _delta(cs):
    return cs.C[0, 0] - cs.C_isolated[0]


def _kept_wavenumbers(cs, k):
    """The tangential wavenumbers the coupled-mode solution kept, if it says; else K."""
    m = getattr(getattr(cs, "wave_kinematics", None), "m", None)
    return k if m is None else np.unique(np.ravel(m))


def main(k_max=8):
    has_modes = "modes" in inspect.signature(couple).parameters
    for blades in ((1, 1), (1, 2)):
        label = "s_B = s_A" if blades == (1, 1) else "s_B = s_A/2"
        for lam, beta, what in CASES:
            print(f"\n{label}, lambda = {lam:.4g}, beta_A = {beta:g} deg ({what})")
            head = (f"{'gap':>5} {'direct Delta C':>26} {'err 1 mode':>11} {'err +decay':>11}"
                    f" {'err mode0 wake':>15}")
            print(head)
            for g in GAPS:
                ref = tandem.solve(SPACE_CHORD, STAGGER, MACH, lam, beta, g, blades=blades,
                                   tangential_offset=OFFSET)
                one = tandem.solve(SPACE_CHORD, STAGGER, MACH, lam, beta, g, blades=blades,
                                   tangential_offset=OFFSET, vortical="mode0")
                system = tandem.tandem_system(SPACE_CHORD, STAGGER, MACH, g, blades=blades)
                kw = dict(ibpa_deg=beta, tangential_offsets=[0.0, OFFSET])
                d1 = _delta(couple(system, 0, lam, **kw))
                dd = _delta(couple(system, 0, lam, include_decaying=True, **kw))
                scale = abs(ref.delta)
                row = (f"{g:5.2f} {ref.delta.real:12.5e}{ref.delta.imag:+12.5e}j"
                       f" {abs(d1 - ref.delta) / scale:11.2e} {abs(dd - ref.delta) / scale:11.2e}"
                       f" {abs(one.delta - ref.delta) / scale:15.2e}")
                print(row)
            print(f"{'':5} relative error of the direct solution truncated to |p| <= K:")
            print(f"{'gap':>5}" + "".join(f" {'K=' + str(k):>8}" for k in TRUNCATIONS))
            for g in GAPS:
                ref = tandem.solve(SPACE_CHORD, STAGGER, MACH, lam, beta, g, blades=blades,
                                   tangential_offset=OFFSET)
                errs = [abs(tandem.solve(SPACE_CHORD, STAGGER, MACH, lam, beta, g, blades=blades,
                                         tangential_offset=OFFSET, modes=k).delta - ref.delta)
                        / abs(ref.delta) for k in TRUNCATIONS]
                print(f"{g:5.2f}" + "".join(f" {e:8.1e}" for e in errs))
            print(f"{'':5} the same with the convected modes complete (vortical='all'):")
            for g in GAPS:
                ref = tandem.solve(SPACE_CHORD, STAGGER, MACH, lam, beta, g, blades=blades,
                                   tangential_offset=OFFSET)
                errs = [abs(tandem.solve(SPACE_CHORD, STAGGER, MACH, lam, beta, g, blades=blades,
                                         tangential_offset=OFFSET, modes=k, vortical="all").delta
                            - ref.delta) / abs(ref.delta) for k in TRUNCATIONS]
                print(f"{g:5.2f}" + "".join(f" {e:8.1e}" for e in errs))
            if has_modes:
                print(f"{'':5} coupled-mode model couple(modes=K, include_decaying=True, vortical='modes'): ref / trunc")
                for g in GAPS:
                    ref = tandem.solve(SPACE_CHORD, STAGGER, MACH, lam, beta, g, blades=blades,
                                       tangential_offset=OFFSET)
                    system = tandem.tandem_system(SPACE_CHORD, STAGGER, MACH, g, blades=blades)
                    row = f"{g:5.2f}"
                    for k in range(k_max + 1):
                        kept = _kept_wavenumbers(cs_k := couple(system, 0, lam, ibpa_deg=beta, modes=k,
                                                                include_decaying=True, vortical="modes",
                                                                tangential_offsets=[0.0, OFFSET]), k)
                        dk = _delta(cs_k)
                        tr = tandem.solve(SPACE_CHORD, STAGGER, MACH, lam, beta, g, blades=blades,
                                          tangential_offset=OFFSET, modes=kept).delta
                        row += f" K={k}: {abs(dk - ref.delta) / abs(ref.delta):.1e}/{abs(dk - tr) / abs(tr):.1e}"
                    print(row)
    if not has_modes:
        print("\ncouple() has no 'modes' argument on this branch: coupled-mode columns skipped.")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 8)
