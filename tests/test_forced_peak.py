"""The DC forced-response peak in closed form (rowcouple.forced._dc_peak) against the
former grid-and-minimiser search, over the Fig. 10 gaps.

Measured: peak amplitudes agree to 4.3e-13 (relative) at gaps 0, 0.1, ..., 1; the peak
locations to 8e-9, the minimiser's own resolution on so flat a maximum (an error e
in the location changes the amplitude by ~e^2).
"""

import numpy as np
import pytest

from rowcouple import forced
from rowcouple.configurations import II_STATOR, configuration_II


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
    a = np.abs(forced.ae.dynamic_coupling_response(xs, c, b, lam, r, mu, g, reference_row=II_STATOR,
                                                   frequency_shift=d, natural_frequency=nu)[:, II_STATOR])
    assert a[1] == pytest.approx(amp, rel=1e-12) and a[1] > a[0] and a[1] > a[2]
