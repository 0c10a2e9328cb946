r"""A LINSUB-compatible view of the isolated cascade.

:func:`linsub_table` returns the 5 x 5 complex table in the order and
conventions of Whitehead's LINSUB printout (the conventions are those of
:mod:`rowcouple.cascade`):

=========  =========================================================
rows       force, moment (about the leading edge), wake (shed vortex
           sheet), up wave, down wave (scattered r = 0 acoustic waves)
columns    bending, torsion (about the leading edge), wake (incident
           gust), wave up (incident upstream-running r = 0 wave,
           arriving from downstream), wave down (incident
           downstream-running r = 0 wave, arriving from upstream)
=========  =========================================================

β is first reduced to (−180°, 180°]; the r = 0 mode is the mode of that
reduced β. Rows and columns 4–5 exist only while that mode is cut on (β
strictly inside the window of :func:`resonant_ibpa_deg`); otherwise they are
NaN.
"""

from __future__ import annotations

import numpy as np

from . import _checks
from .cascade import FlatPlateCascade
from .modes import resonant_ibpa_rad

__all__ = ["linsub_table", "resonant_ibpa_deg", "ROWS", "COLUMNS"]

ROWS = ("force", "moment", "wake", "up wave", "down wave")
COLUMNS = ("bending", "torsion", "wake", "wave up", "wave down")
_EXCITATIONS = ("plunge", "pitch", "gust", "acoustic_up", "acoustic_down")


def resonant_ibpa_deg(space_chord, stagger_deg, mach, reduced_frequency):
    r"""The two IBPAs [deg] bounding the r = 0 cut-on window.

    .. math:: \beta_{1,2} = \frac{M\sin\xi \mp \sqrt{1 - M^2\cos^2\xi}}{1 - M^2}\,
              M\lambda\frac{s}{c}

    Examples
    --------
    >>> b1, b2 = resonant_ibpa_deg(1 / 1.4, 60.0, 0.8, 1.0)
    >>> round(b1, 1), round(b2, 1)
    (-20.3, 146.4)
    """
    s = _checks.positive("space_chord", space_chord)
    xi = _checks.in_open_interval("stagger_deg", stagger_deg, -90.0, 90.0)
    M = _checks.mach("mach", mach)
    lam = _checks.nonnegative("reduced_frequency", reduced_frequency)
    b1, b2 = resonant_ibpa_rad(s, np.radians(xi), M, lam)
    return float(np.degrees(b1)), float(np.degrees(b2))


def linsub_table(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points=None, *,
                 allow_large=False):
    """LINSUB's 5 x 5 table of isolated-cascade coefficients (complex).

    Parameters
    ----------
    space_chord : float
        s/c > 0, [-].
    stagger_deg : float
        Stagger in (-90, 90), [deg].
    mach : float
        Relative inlet Mach number, 0 <= M < 1, [-].
    reduced_frequency : float
        Chord-based λ = ωc/V >= 0, [-].
    ibpa_deg : float
        Interblade phase angle, [deg] (reduced to (-180, 180]).
    n_points : int, optional
        Collocation points (default chosen from λ and M for six digits).
    allow_large : bool, optional
        Compute beyond the work limits of :mod:`rowcouple.domain` (see
        :class:`~rowcouple.cascade.FlatPlateCascade`).

    Returns
    -------
    numpy.ndarray
        Shape (5, 5), complex; see the module docstring for the order.
        Force per ρV²c, moment per ρV²c² about the leading edge, wake per V,
        acoustic pressures per ρV², each referred to the reference blade's
        leading edge.

    Examples
    --------
    >>> t = linsub_table(1 / 1.4, 60.0, 0.8, 1.0, 90.0)
    >>> t.shape, bool(np.isfinite(t).all())
    ((5, 5), True)
    """
    cas = FlatPlateCascade(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg,
                           n_points=n_points, allow_large=allow_large)
    return table_from_cascade(cas)


def table_from_cascade(cas: FlatPlateCascade) -> np.ndarray:
    """The LINSUB table of an already-built :class:`FlatPlateCascade`."""
    cut_on = cas.mode(0)["cut_on"]
    ncol = 5 if cut_on else 3
    w = np.column_stack([cas.upwash(e) for e in _EXCITATIONS[:ncol]])
    coeffs = cas.solve_upwash(w)
    table = np.full((5, 5), np.nan + 0j)
    table[0, :ncol], table[1, :ncol] = cas.loads(coeffs)
    wake, up, down = cas.waves(coeffs)
    table[2, :ncol] = wake
    if cut_on:
        table[3, :], table[4, :] = up, down
    return table
