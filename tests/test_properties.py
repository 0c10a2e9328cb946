"""Property-based tests over the supported domain of the public API (hypothesis).

Inputs are drawn from inside :mod:`rowcouple.base.domain` (kept to moderate λ and M so
each example is cheap); every output must be finite, or the call must raise the
documented :class:`~rowcouple.base.errors.ResonanceError` (an IBPA on a cut-on
boundary). The budget is fixed: ``derandomize=True`` (the same examples every
run) and a few examples per property, so the file runs in seconds in the
normal test command.
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from rowcouple.flow.configurations import configuration_I, configuration_II
from rowcouple.coupling.system import couple
from rowcouple.base.errors import ResonanceError
from rowcouple.response.forced import forced_response
from rowcouple.isolated.linsub import linsub_table
from rowcouple.response.stability import ac_roots, dc_roots, nc_roots

# no shrinking phase: a failure is reported as drawn (shrinking would cost minutes)
BUDGET = settings(max_examples=8, derandomize=True, deadline=None, database=None,
                  phases=(Phase.explicit, Phase.generate),
                  suppress_health_check=[HealthCheck.too_slow])

space_chord = st.floats(0.3, 2.0)
stagger = st.floats(-70.0, 70.0)
mach = st.floats(0.0, 0.9)
reduced_frequency = st.floats(0.0, 3.0)
ibpa = st.floats(-179.9, 180.0)
#: Mirror y -> -y: stagger and IBPA change sign; the acoustic waves' pressures
#: (rows and columns 4-5) change sign with the normal, the rest does not.
D = np.diag([1.0, 1.0, 1.0, -1.0, -1.0])
_SIGNS = np.outer(np.diag(D), np.diag(D))  # D T D entrywise (NaN entries stay put)


def _table(*args):
    try:
        return linsub_table(*args)
    except ResonanceError:
        return None


def _same(a, b, tol=1e-9):
    """Equal to ``tol`` of the largest entry, with NaNs (cut-off waves) in the same places."""
    assert np.array_equal(np.isnan(a), np.isnan(b))
    scale = np.nanmax(np.abs(a))
    np.testing.assert_allclose(np.nan_to_num(a), np.nan_to_num(b), atol=tol * scale, rtol=0)


@BUDGET
@given(space_chord, stagger, mach, reduced_frequency, ibpa)
def test_linsub_table_is_finite_periodic_and_mirror_symmetric(s, xi, M, lam, beta):
    t = _table(s, xi, M, lam, beta)
    if t is None:
        return  # documented: beta on a cut-on boundary
    assert np.isfinite(t[:3, :3]).all()
    waves = ~np.isnan(t[3:, :]).all()
    assert np.isfinite(t[3:, :]).all() if waves else np.isnan(t[3:, :]).all()
    _same(linsub_table(s, xi, M, lam, beta + 360.0), t)
    _same(linsub_table(s, -xi, M, lam, -beta), _SIGNS * t)


@BUDGET
@given(st.floats(0.0, 1.0), st.floats(0.0, 2.0), ibpa)
def test_coupled_system_and_roots_are_finite_and_periodic(delta, lam, beta):
    system = configuration_I(delta)
    lam = 0.25 + lam  # flutter needs lambda > 0
    try:
        cs = couple(system, 1, lam, ibpa_deg=beta)
    except ResonanceError:
        return
    assert np.isfinite(cs.C).all() and np.isfinite(cs.CG).all()
    np.testing.assert_allclose(couple(system, 1, lam, ibpa_deg=beta - 360.0).C, cs.C, rtol=1e-9, atol=1e-12)
    for roots in (nc_roots, ac_roots):
        res = roots(system, 1, lam, [beta], couplings=[cs])
        assert np.isfinite(res.root).all()
        np.testing.assert_allclose(roots(system, 1, lam, [beta + 360.0]).root, res.root, rtol=1e-9)
    dc = dc_roots(system, 1, lam, [beta], couplings=[cs])
    assert np.isfinite(dc.root[dc.solved]).all()


@BUDGET
@given(st.floats(0.0, 1.0), st.floats(1.4, 1.6), st.floats(0.9, 1.1))
def test_forced_response_is_finite(gap, sigma, ratio):
    fr = forced_response(configuration_II(gap, sigma), [ratio])
    for a in (fr.isolated, fr.ac, fr.dc, fr.ratio_ac, fr.ratio_dc):
        assert np.isfinite(a).all()


@settings(BUDGET, max_examples=30)  # refusals are cheap: cover every limit
@given(st.sampled_from(["lam", "mach", "small_s", "large_s", "points", "modes"]),
       st.floats(0.0, 1.0))
def test_outside_the_domain_every_cascade_is_refused_at_once(which, u):
    """No input may hang or exhaust memory: beyond a limit the refusal comes first."""
    import time

    from rowcouple.base import domain
    from rowcouple.isolated.cascade import FlatPlateCascade
    from rowcouple.base.errors import DomainError

    args = dict(space_chord=1.0, stagger_deg=30.0, mach=0.5, reduced_frequency=1.0, ibpa_deg=10.0)
    if which == "lam":
        args["reduced_frequency"] = domain.MAX_REDUCED_FREQUENCY * 10 ** (0.01 + 6 * u)
    elif which == "mach":
        args["mach"] = domain.MAX_MACH + (1 - domain.MAX_MACH) * (0.01 + 0.98 * u)
    elif which == "small_s":
        args["space_chord"] = domain.MIN_SPACE_CHORD * 10 ** (-0.01 - 10 * u)
    elif which == "large_s":
        args["space_chord"] = domain.MAX_SPACE_CHORD * 10 ** (0.01 + 10 * u)
    elif which == "points":
        args["n_points"] = int(domain.MAX_POINTS * 10 ** (0.01 + 4 * u)) + 1
    else:
        args["n_modes"] = int(domain.MAX_MODES * 10 ** (0.01 + 4 * u)) + 1
    t0 = time.perf_counter()
    try:
        FlatPlateCascade(**args)
    except DomainError as exc:
        assert exc.parameter in str(exc) or exc.parameter == "n_points"
    else:
        raise AssertionError(f"{args} was not refused")
    assert time.perf_counter() - t0 < 1.0
