"""The LINSUB-style 5 x 5 table (:mod:`rowcouple.isolated.linsub`): symmetry, continuity,
resonances, and consistency with the per-excitation responses.

Rows: force, moment (LE), wake, up wave, down wave. Columns: bending, torsion (LE),
wake (gust), wave up, wave down. References are computed here; measured numbers in
comments are from the package at commit 6ec70fe.
"""

import math

import numpy as np
import pytest

from rowcouple import FlatPlateCascade, linsub_table, resonant_ibpa_deg
from rowcouple.isolated.linsub import COLUMNS, ROWS, table_from_cascade


def hand_window_deg(s, xi_deg, M, lam):
    """r = 0 cut-on window from R_s^2 = (lam M + M_y m)^2 - (1 - M_x^2) m^2 = 0, m = beta/s."""
    xi = math.radians(xi_deg)
    mx, my = M * math.cos(xi), M * math.sin(xi)
    # quadratic in m: (my^2 - 1 + mx^2) m^2 + 2 lam M my m + (lam M)^2 = 0, i.e.
    # (M^2 - 1) m^2 + 2 lam M my m + (lam M)^2 = 0
    roots = np.sort(np.roots([M * M - 1, 2 * lam * M * my, (lam * M) ** 2]).real)
    return tuple(math.degrees(r * s) for r in roots)


def rel_max(a, b):
    """max |a - b| over finite entries, relative to max |b|."""
    assert np.array_equal(np.isfinite(a), np.isfinite(b))
    return np.nanmax(np.abs(a - b)) / np.nanmax(np.abs(b))


# ---------------------------------------------------------------------------
# 5. Mirror symmetry
# ---------------------------------------------------------------------------
# Reflect y -> -y. Stagger xi -> -xi; blade n goes to blade -n, so the IBPA becomes
# -beta; the chordwise coordinate X is unchanged and the normal flips, n -> -n.
# Quantities attached to the normal (plunge velocity, torsion, lift, moment, the
# gust's normal velocity, and the vortex-sheet strength, a pseudo-scalar) all flip,
# so every entry coupling two of them is unchanged. Pressure is a true scalar: the
# incident and scattered acoustic waves keep their amplitude, so the entries that
# couple a wave to a normal quantity (rows 1-3 x cols 4-5 and rows 4-5 x cols 1-3)
# change sign, while rows 4-5 x cols 4-5 are unchanged:
#     T(s, -xi, M, lam, -beta) = D T(s, xi, M, lam, beta) D,  D = diag(1, 1, 1, -1, -1).
# (The literal "entrywise equal" holds for the 13 entries of the diagonal blocks
# only; measured |T' - T| in the off-diagonal blocks is up to 1.4 max |T|, and
# |T' - D T D| is 5e-17 .. 5e-14 of max |T|.)
# At beta = 180 the exactly summed modes, m = (pi + 2 pi r)/s for |r| <= R, are not
# a mirror-symmetric set (their mirror images are the modes -R-1 .. R-1), so the
# symmetry holds only to the mode-truncation error: 4.4e-10 at the default R,
# 4.0e-12 at twice the default R, which that case uses.

MIRROR_CASES = [
    (1 / 1.4, 60.0, 0.8, 1.0, 90.0),      # configuration-I rotor, cut on
    (1 / 1.3, 20.0, 0.4, 1.0, 10.0),      # cut on
    (2.0, -45.0, 0.5, 10.0, 100.0),       # several cut-on modes
    (1 / 1.3, 0.0, 0.4, 16.32, 55.4),     # configuration-II stator, forced response
    (1.0, 30.0, 0.5, 2.0, 150.0),         # cut off
    (1.0, 30.0, 0.3, 0.5, -170.0),        # cut off
    (0.8, 25.0, 0.6, 3.0, 180.0),         # beta = 180 maps onto itself after reduction
    (1.0, 30.0, 0.5, 0.0, 40.0),          # steady
]

D = np.array([1.0, 1.0, 1.0, -1.0, -1.0])
D_SIGNS = np.outer(D, D)  # D T D, entrywise (a matrix product would spread the NaNs)


@pytest.mark.parametrize("args", MIRROR_CASES)
def test_mirror_symmetry(args):
    s, xi, M, lam, beta = args
    if beta == 180.0:
        n_modes = 2 * FlatPlateCascade(s, xi, M, lam, beta, n_points=4).n_modes
        T = table_from_cascade(FlatPlateCascade(s, xi, M, lam, beta, n_modes=n_modes))
        Tm = table_from_cascade(FlatPlateCascade(s, -xi, M, lam, -beta, n_modes=n_modes))
    else:
        T = linsub_table(s, xi, M, lam, beta)
        Tm = linsub_table(s, -xi, M, lam, -beta)
    assert rel_max(Tm, D_SIGNS * T) < 1e-9
    # the 3 x 3 block of motions and gust, and the wave-to-wave block, entrywise
    assert rel_max(Tm[:3, :3], T[:3, :3]) < 1e-9
    if np.isfinite(T[3, 3]):
        assert np.nanmax(np.abs(Tm[3:, 3:] - T[3:, 3:])) < 1e-9 * np.nanmax(np.abs(T))


# ---------------------------------------------------------------------------
# 6. Continuity in beta and in lambda -> 0
# ---------------------------------------------------------------------------

SMOOTH_CASES = [
    (1 / 1.4, 60.0, 0.8, 1.0, 90.0),
    (1 / 1.3, 0.0, 0.4, 1.0, 10.0),
    (1 / 1.3, 0.0, 0.4, 1.0, 100.0),
    (2.0, -45.0, 0.5, 10.0, 100.0),
    (1.0, 30.0, 0.5, 0.0, 40.0),
]


@pytest.mark.parametrize("args", SMOOTH_CASES)
def test_continuity_in_beta(args):
    """Away from resonances the table is an analytic function of beta.

    h = 1e-4 deg = 1.75e-6 rad. First difference: |T(b +- h) - T(b)| / max|T| is
    h |T'| / max|T|; measured |T'| / max|T| <= 3.4 per radian, so it must stay below
    10 h (i.e. O(1e-5) for 1e-4 deg). Second difference: h^2 T'' plus roundoff,
    measured 2e-13 .. 5e-11; bound 1e-9. A jump or a kink would show up as a
    second difference of the size of the first.
    """
    s, xi, M, lam, beta = args
    h = 1e-4
    T = linsub_table(*args)
    Tp = linsub_table(s, xi, M, lam, beta + h)
    Tm = linsub_table(s, xi, M, lam, beta - h)
    scale = np.nanmax(np.abs(T))
    for Tn in (Tp, Tm):
        assert np.array_equal(np.isfinite(Tn), np.isfinite(T))
        assert np.nanmax(np.abs(Tn - T)) / scale < 10 * math.radians(h)
    assert np.nanmax(np.abs(Tp + Tm - 2 * T)) / scale < 1e-9


@pytest.mark.parametrize("geom", [(1 / 1.4, 60.0, 0.8, 1.0), (1 / 1.3, 0.0, 0.4, 16.32),
                                  (2.0, -45.0, 0.5, 10.0), (1.0, 30.0, 0.5, 0.0), (1.0, 0.0, 0.0, 1.0)])
def test_continuity_across_ibpa_wrap(geom):
    """beta = 180 and 180 + h (reduced to -180 + h) are the same physical problem; the
    modes are relabelled r -> r + 1, so the motion/gust block must be continuous.
    (Rows/cols 4-5 are the r = 0 wave, which is a different wave on each side.)
    First differences are slope x h, measured 3e-13 .. 6e-7. The set of modes summed
    exactly shifts by one across the wrap, so the table may jump by the
    mode-truncation error: the second difference (a pure jump indicator) is
    6e-13 .. 2e-11, except 2.5e-8 for s/c = 2, lambda = 10 (2.1e-10 at twice the
    default R: truncation). Both are bounded by the 1e-6 accuracy target; a wrong
    relabelling would be O(1)."""
    h = 1e-4
    T = linsub_table(*geom, 180.0)[:3, :3]
    Tp = linsub_table(*geom, 180.0 + h)[:3, :3]
    Tm = linsub_table(*geom, 180.0 - h)[:3, :3]
    scale = np.abs(T).max()
    assert np.abs(Tp - T).max() / scale < 1e-6
    assert np.abs(Tm - T).max() / scale < 1e-6
    assert np.abs(Tp + Tm - 2 * T).max() / scale < 1e-6


@pytest.mark.parametrize("xi", [0.0, 30.0])
@pytest.mark.parametrize("beta", [0.0, 60.0])
@pytest.mark.parametrize("M", [0.0, 0.5, 0.8])
def test_steady_limit_of_unsteady_table(xi, beta, M):
    """lambda = 1e-7 against lambda = 0 (force and moment for bending, torsion, gust).
    The difference is O(lambda log lambda) (Theodorsen's C(k) = 1 + O(k log k));
    measured 1.4e-7 .. 3.6e-7, bound 1e-5. At IBPA 0 with M > 0 the r = 0 mode is cut
    on for every lambda > 0 (the window shrinks onto 0), but the loads still tend to
    the steady table: the steady solver takes the same limit."""
    a = linsub_table(1.0, xi, M, 1e-7, beta)
    z = linsub_table(1.0, xi, M, 0.0, beta)
    assert np.max(np.abs(a[:2, :3] - z[:2, :3])) / np.max(np.abs(z[:2, :3])) < 1e-5


# ---------------------------------------------------------------------------
# 7. Resonant IBPAs and the cut-on window
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("geom, window", [
    ((1 / 1.4, 60.0, 0.8, 1.0), (-20.3, 146.4)),   # configuration-I rotor (paper)
    ((1 / 1.3, 0.0, 0.4, 1.0), (-19.2, 19.2)),     # configuration-II stator (paper)
])
def test_resonant_ibpa_paper_values(geom, window):
    lo, hi = resonant_ibpa_deg(*geom)
    assert abs(lo - window[0]) < 0.05 and abs(hi - window[1]) < 0.05
    # and against the window solved here from R_s^2 = 0 (measured 4e-15 deg)
    hlo, hhi = hand_window_deg(*geom)
    assert lo == pytest.approx(hlo, abs=1e-9) and hi == pytest.approx(hhi, abs=1e-9)


@pytest.mark.parametrize("geom", [(1 / 1.4, 60.0, 0.8, 1.0), (1 / 1.3, 0.0, 0.4, 1.0), (2.0, -45.0, 0.5, 0.3)])
def test_table_nan_pattern_follows_window(geom):
    lo, hi = resonant_ibpa_deg(*geom)
    eps = 1e-3  # deg; the response grows near the edges but stays finite
    betas = [lo + eps, hi - eps, 0.5 * (lo + hi), lo - eps, hi + eps, lo - 30.0, hi + 30.0,
             lo + 360 + eps, hi - 360 - eps]
    for beta in betas:
        T = linsub_table(*geom, beta)
        b_hat = (beta + 180.0) % 360.0 - 180.0
        inside = lo < b_hat < hi
        assert np.isfinite(T[:3, :3]).all()
        if inside:
            assert np.isfinite(T).all(), beta
        else:
            assert np.isnan(T[3:, :]).all() and np.isnan(T[:, 3:]).all(), beta


@pytest.mark.parametrize("geom, beta, r", [
    ((1 / 1.4, 60.0, 0.8, 1.0), "lo", 0),
    ((1 / 1.4, 60.0, 0.8, 1.0), "hi", 0),
    ((1 / 1.3, 0.0, 0.4, 1.0), "lo", 0),
    ((1 / 1.4, 60.0, 0.8, 1.0), "lo+360", 0),
    ((1 / 1.3, 0.0, 0.4, 16.32), "hi-360", 1),  # window +-313.9 deg: the r = 1 edge at -46.1
])
def test_ibpa_on_resonance_raises(geom, beta, r):
    lo, hi = resonant_ibpa_deg(*geom)
    value = {"lo": lo, "hi": hi, "lo+360": lo + 360.0, "hi-360": hi - 360.0}[beta]
    with pytest.raises(ValueError, match=rf"ibpa_deg.*resonance of mode r = {r}\b"):
        linsub_table(*geom, value)
    with pytest.raises(ValueError, match=rf"mode r = {r}\b"):
        FlatPlateCascade(*geom, value)
    # a small step off the resonance is accepted
    assert np.isfinite(linsub_table(*geom, value + 1e-3)[:3, :3]).all()


def test_no_resonance_check_when_window_is_empty():
    # M = 0 or lambda = 0: the window collapses onto beta = 0, which is a regular point
    for geom in [(1.0, 30.0, 0.0, 1.0), (1.0, 30.0, 0.5, 0.0)]:
        assert np.allclose(resonant_ibpa_deg(*geom), 0.0, atol=0)
        T = linsub_table(*geom, 0.0)
        assert np.isfinite(T[:3, :3]).all() and np.isnan(T[3:, :]).all()


# ---------------------------------------------------------------------------
# Table against the per-excitation responses (two code paths)
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("args", [(1 / 1.4, 60.0, 0.8, 1.0, 90.0), (1 / 1.3, 0.0, 0.4, 16.32, 55.4),
                                  (1.0, 30.0, 0.5, 2.0, 150.0)])
def test_table_matches_responses(args):
    assert ROWS == ("force", "moment", "wake", "up wave", "down wave")
    assert COLUMNS == ("bending", "torsion", "wake", "wave up", "wave down")
    T = linsub_table(*args)
    cas = FlatPlateCascade(*args)
    excitations = ("plunge", "pitch", "gust", "acoustic_up", "acoustic_down")
    ncol = 5 if cas.mode(0)["cut_on"] else 3
    scale = np.nanmax(np.abs(T))
    for j, exc in enumerate(excitations[:ncol]):
        resp = cas.response(exc)
        col = [resp.lift, resp.moment(), resp.wake]
        if ncol == 5:
            col += [resp.acoustic("up", 0), resp.acoustic("down", 0)]
        assert np.max(np.abs(T[:len(col), j] - np.array(col))) < 1e-12 * scale, exc
