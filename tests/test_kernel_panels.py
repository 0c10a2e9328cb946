"""The reference rule's kernel on Chebyshev panels (rowcouple.isolated.panels, .reference).

Three checks, each independent of the others:

* the panels reproduce a function known in closed form, with the logarithm at 0, an
  oscillation of 60 per chord and a pole 0.02 off the real axis, to rounding;
* the influence matrix by angle addition equals the one from ``cos(n t)`` at every node;
* a cascade built with the panels equals the one built with the kernel at every node:
  to rounding where the kernel's own terms do not cancel, and within the values' own
  rounding noise where they do (high λM/(1 − M²): both builds carry that noise).
"""

import numpy as np
import pytest

from rowcouple.isolated import panels, reference
from rowcouple.isolated.cascade import FlatPlateCascade
from rowcouple.isolated.kernel import _quadrature


def _known(parts):
    """A function of |Delta| with the features of the kernel, its sizes = |values|."""
    out = {}
    for side, d in parts.items():
        sgn = 1.0 if side == "down" else -1.0
        out[side] = (0.3 * np.log(d) * np.exp(1j * 60.0 * sgn * d) + 1.0 / (d - (0.6 + 0.02j))
                     + sgn * np.cos(7.0 * d))
    return out, {side: np.abs(v) + 1.0 for side, v in out.items()}


def test_panels_reproduce_a_function_known_in_closed_form():
    rng = np.random.default_rng(3)
    d = np.concatenate([rng.uniform(0, 1, 4000), 10.0 ** rng.uniform(-14, 0, 2000)])
    parts = {"down": d, "up": d[::-1].copy()}
    got = panels.sample_sides(lambda p: _known(p), parts)
    want = _known(parts)[0]
    for side in parts:
        scale = np.abs(want[side]).max()
        assert np.abs(got[side] - want[side]).max() <= 2e-14 * scale


def test_panels_sample_far_fewer_points_than_the_nodes():
    calls = []

    def f(p):
        calls.append(sum(v.size for v in p.values()))
        return _known(p)

    d = np.random.default_rng(0).uniform(1e-9, 1.0, 50000)
    panels.sample_sides(f, {"down": d, "up": d})
    assert sum(calls) < 0.2 * 2 * d.size


def test_influence_matrix_by_angle_addition_equals_the_cosines_at_every_node():
    N = 70  # three blocks of 32, the last one partial
    theta, t, w, _ = _quadrature(N)
    rng = np.random.default_rng(1)
    weights = rng.normal(size=t.shape) + 1j * rng.normal(size=t.shape)
    want = np.einsum("iq,iqn->in", weights, np.cos(t[:, :, None] * np.arange(N)))
    got = reference.influence_matrix(theta, t, weights)
    assert np.abs(got - want).max() <= 1e-13 * np.abs(want).max()


def _answers(cas):
    cols = np.column_stack([cas.upwash("plunge"), cas.upwash("pitch"), cas.upwash("gust"),
                            cas.upwash("acoustic_up", r=1), cas.upwash("acoustic_down", r=-1)])
    c = cas.solve_upwash(cols)
    return np.concatenate([np.ravel(cas.loads(c)), np.ravel(cas.waves(c, 0)), np.ravel(cas.waves(c, 1))])


def _both(args):
    out = []
    for use in (True, False):
        cas = FlatPlateCascade(*args, kernel="reference", _defer_build=True)
        cas._build(panels=use)
        out.append(_answers(cas))
    return out


@pytest.mark.parametrize("args", [
    (1.0, 0.0, 0.3, 1.0, 45.0),         # stator, low Mach
    (1.3, -20.0, 0.7, 2.0, 100.0),      # wide pitch
    (0.5, -30.0, 0.95, 6.28, -90.0),    # high Mach
])
def test_a_cascade_on_panels_equals_the_kernel_at_every_node(args):
    a, b = _both(args)
    assert np.abs(a - b).max() <= 1e-13 * np.abs(b).max()


@pytest.mark.parametrize("args, bound", [
    ((0.71, 60.0, 0.5, 60.0, 10.0), 1e-10),   # rotor geometry, lambda 60
    ((0.71, 60.0, 0.8, 34.0, 37.0), 1e-8),    # a coupled-mode rotor class (split cond 2e16)
    ((0.71, 60.0, 0.99, 2.0, 37.0), 1e-7),    # rotor at the Mach limit
])
def test_where_the_kernels_terms_cancel_panels_and_nodes_agree_within_its_noise(args, bound):
    """Both builds carry the rounding of the tail's cancelling terms (1e-13 to 1e-10 of the
    largest kernel value, measured); the answers then agree to 2e-11 (λ = 60), 1.8e-9 and
    1.6e-8 (measured), far below the rule's own quadrature error there (kernel module)."""
    a, b = _both(args)
    assert np.abs(a - b).max() <= bound * np.abs(b).max()


def test_a_node_that_rounds_onto_its_collocation_point_is_left_out():
    """From about 300 nodes per side the innermost graded node rounds onto the collocation
    point (|Delta| = 0; two such nodes here), where the kernel's Cauchy part is infinite and
    the node's weight below rounding: the build leaves it out instead of failing, and agrees
    with 200 nodes per side (measured 2.1e-12)."""
    args = (2.0 / 3.0, 0.0, 0.6, 30.0, 20.0)
    theta, t, _, _ = _quadrature(FlatPlateCascade(*args).n_points, 300)
    delta = np.sin(0.5 * (theta[:, None] + t)) * np.sin(0.5 * (theta[:, None] - t))
    assert (delta == 0).sum() > 0
    out = []
    for nodes in (200, 300):
        cas = FlatPlateCascade(*args, kernel="reference", _defer_build=True)
        cas._reference_nodes = nodes
        cas._build()
        out.append(_answers(cas))
    assert np.abs(out[1] - out[0]).max() <= 1e-10 * np.abs(out[0]).max()


def test_where_the_panels_run_out_the_function_itself_is_evaluated(monkeypatch):
    """With the bisection bounded below what the oscillation needs, the unresolved panels'
    distances are evaluated directly: the answer stays the function's."""
    monkeypatch.setattr(panels, "MAX_PANELS", 22)  # 20 dyadic panels reach 1e-6; 30 are needed
    d = np.random.default_rng(5).uniform(1e-6, 1.0, 3000)
    coef = panels._fit(_known, ("down",), d.max(), d.min())["down"][2]
    assert np.isnan(coef).any()
    got = panels.sample_sides(lambda p: _known(p), {"down": d})["down"]
    want = _known({"down": d})[0]["down"]
    assert np.abs(got - want).max() <= 2e-14 * np.abs(want).max()
