"""The DC forced-response peak in closed form (rowcouple.response.forced._dc_peak) against the
former grid-and-minimiser search, over the Fig. 10 gaps.

Measured: peak amplitudes agree to 4.3e-13 (relative) at gaps 0, 0.1, ..., 1; the peak
locations to 8e-9, the minimiser's own resolution on so flat a maximum (an error e
in the location changes the amplitude by ~e^2).
"""

import numpy as np
import pytest

from rowcouple.response import amplitudes, forced
from rowcouple.flow.configurations import II_STATOR, configuration_II


@pytest.mark.parametrize("gap", [0.0, 0.3, 0.55, 1.0])
def test_closed_form_dc_peak_matches_the_search(gap):
    system = configuration_II(gap)
    exc = forced.wake_excitation(system)
    j = II_STATOR
    cs, row = exc.coupled, system[j]
    ac = forced.single_row_peak(cs.C[j, j], cs.CG[j, j], exc.reduced_frequency, row.radius_gyration,
                                row.mass_ratio, row.damping)
    amp, x = forced._dc_peak(system, exc, II_STATOR, ac[1])
    amp_s, x_s = forced._dc_peak_search(system, exc, II_STATOR, ac[1])
    assert amp == pytest.approx(amp_s, rel=1e-11)
    assert x == pytest.approx(x_s, rel=1e-7)
    # it is a maximum: the response is lower on both sides of it
    xs = x * (1 + np.array([-1e-5, 0.0, 1e-5]))
    c, b, lam, d, r, mu, g, nu = forced._dc_problem(system, exc, 1.0, II_STATOR)
    a = np.abs(amplitudes.dynamic_coupling_response(xs, c, b, lam, r, mu, g, reference_row=II_STATOR,
                                                    frequency_shift=d, natural_frequency=nu)[:, II_STATOR])
    assert a[1] == pytest.approx(amp, rel=1e-12) and a[1] > a[0] and a[1] > a[2]


@pytest.mark.parametrize("gap, solidity", [(0.2, 1.45), (0.6, 1.45)])
def test_the_dc_peak_amplifies_last_place_changes_of_the_coefficients(gap, solidity):
    """How precisely the DC peak is defined by its coefficients: a relative change of
    1e-15 in C (the last-place rounding of a batched solve) moves it by up to 9e-12
    (measured over 20 random changes at these Fig. 10 gaps), the AC peak by 1e-15. Paths
    that solve the couplings differently agree to that, not bit for bit."""
    import dataclasses

    system = configuration_II(gap, solidity)
    exc = forced.wake_excitation(system)
    base = forced.peak_ratio(system, excitation=exc)
    rng = np.random.default_rng(7)
    moved = []
    for _ in range(8):
        c = exc.coupled.C * (1.0 + 1e-15 * (rng.normal(size=(3, 3)) + 1j * rng.normal(size=(3, 3))))
        e = dataclasses.replace(exc, coupled=dataclasses.replace(exc.coupled, C=c))
        moved.append(forced.peak_ratio(system, excitation=e))
    dc = max(abs(p["DC"] / base["DC"] - 1.0) for p in moved)
    ac = max(abs(p["AC"] / base["AC"] - 1.0) for p in moved)
    assert dc < 1e-10 and ac < 1e-13
    assert dc > 1e3 * max(ac, 1e-16)       # measured: 4e-12 and 3e-12 against <= 2e-16
