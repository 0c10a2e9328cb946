r"""How many coupled modes to keep: the order K the package recommends for a tolerance.

With the convected waves beyond the kept orders summed in closed form
(:mod:`rowcouple.coupling.convected`, ``couple(..., modes=K)``'s default between rows of
one frame) only the acoustic waves are truncated. Every acoustic wave the lattice adds at
order K + 1 is cut off, and what it would carry from one row to the next falls across the
gap like :math:`e^{-|\mathrm{Im}\,k|\,g}`; so the error of order K is that decay of the
first order left out,

.. math:: D_K = \exp\big(-\min_{\text{waves of order } K+1} |\mathrm{Im}\,k|\; g_{\min}\big),

times a factor of the scattering coefficients. Against the direct two-row solve
(``benchmarks/coupled_modes_convergence.py``: 11 cases, 3 gaps, K = 0 .. 8) the measured
error lies between 5e-3 and 26 times :math:`D_K` (median 0.47), so :func:`modes_for`
asks :math:`D_K \le` tol / ``margin`` with a margin of 10: it keeps all 33 cases within
1e-3 (worst 2.6e-4), with K from 1 to 11 (K = 6 for pitch 1.3, Mach 0.7 at a quarter-chord
gap, where K = 4 misses by 6.7e-3; K = 11 for pitch 2).

The recommendation is the criterion, not a fixed K: the decay rate of order K + 1 is about
:math:`2\pi(K+1)\sqrt{1-M^2}/s` over :math:`1 - M_x^2`, so large pitch, high Mach number and
small gaps need more orders. Between rows of *different* frames (a rotor and a stator) the
convected waves are truncated too, and converge only like :math:`1/K^2`; there the
criterion is a lower bound (check by raising K: configuration I's rotor moves by 1.1e-3 of
its coupling from K = 4 to 5).

Examples
--------
>>> from rowcouple.coupling.tandem import tandem_system
>>> modes_for(tandem_system(1.0, 30.0, 0.5, 0.5), 0, 1.0, ibpa_deg=20.0)
2
"""

from __future__ import annotations

import math

import numpy as np

from rowcouple.base import checks as _checks
from rowcouple.flow.kinematics import wave_kinematics
from rowcouple.flow.lattice import SAME_WAVE, build_lattice
from rowcouple.flow.rows import RowSystem

__all__ = ["MARGIN", "first_dropped_decay", "modes_for"]

#: How far below the tolerance the decay of the first order left out is asked to be, [-].
MARGIN = 10.0


def first_dropped_decay(system, j, reduced_frequency, ibpa_deg=None, K=0, *, m=None):
    r"""``(rate, D)``: the smallest :math:`|\mathrm{Im}\,k|` of the waves ``modes=K + 1`` adds to
    ``modes=K`` [1/c_ref], and :math:`D_K = e^{-\mathrm{rate}\,g_{\min}}` over the narrowest gap
    (``(0, 1)`` if one of them is cut on: it does not decay at all)."""
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    kin = wave_kinematics(system, j, reduced_frequency, ibpa_deg_j=ibpa_deg, m=m)
    m0, om0 = float(np.ravel(kin.m)[0]), float(np.ravel(kin.omega_abs)[0])
    kept = build_lattice(system, m0, om0, K)
    more = build_lattice(system, m0, om0, K + 1)
    new = [w for w in more.waves if not any(abs(w.m - v.m) <= SAME_WAVE * (1 + abs(w.m))
                                            and abs(w.omega - v.omega) <= SAME_WAVE * (1 + abs(w.omega))
                                            for v in kept.waves)]
    ref = system[kin.reference_row]
    mm = np.array([w.m for w in new])
    lam = (np.array([w.omega for w in new]) + mm * ref.blade_mach) * ref.chord / ref.relative_speed
    k = wave_kinematics(system, kin.reference_row, lam, m=mm)
    if np.any(k.cut_on):
        return 0.0, 1.0
    rate = float(np.min(np.minimum(np.abs(np.imag(k.k_down)), np.abs(np.imag(k.k_up)))))
    g_min = float(np.min(system.gaps)) if len(system) > 1 else math.inf
    return rate, math.exp(-rate * g_min)


def modes_for(system, j, reduced_frequency, ibpa_deg=None, *, m=None, tol=1e-3, margin=MARGIN, k_max=32):
    r"""The smallest K with :math:`D_K \le` ``tol`` / ``margin`` (module docstring): the order
    the package recommends for a relative error ``tol`` of the coupling.

    Raises
    ------
    ValueError
        If no K up to ``k_max`` reaches it (rows that touch, or a wave of the next order
        cut on: raise ``k_max`` or accept the truncation).
    """
    tol = _checks.positive("tol", tol)
    margin = _checks.positive("margin", margin)
    for K in range(int(k_max) + 1):
        if first_dropped_decay(system, j, reduced_frequency, ibpa_deg, K, m=m)[1] <= tol / margin:
            return K
    raise ValueError(f"no order K <= k_max = {k_max} brings the first wave left out below tol / margin = "
                     f"{tol / margin:.3g} across the narrowest gap (rows that touch, or a wave of the next "
                     "order cut on)")
