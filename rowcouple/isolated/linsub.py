r"""A LINSUB-compatible view of the isolated cascade.

:func:`linsub_table` returns the 5 x 5 complex table in the order and
conventions of Whitehead's LINSUB printout (the conventions are those of
:mod:`rowcouple.isolated.cascade`):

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

from rowcouple.base import budget as _budget
from rowcouple.base import checks as _checks
from rowcouple.base.threads import one_blas_thread
from .cascade import FlatPlateCascade
from rowcouple.flow.modes import resonant_ibpa_rad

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


@one_blas_thread
def linsub_table(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points=None,
                 kernel="product", *, allow_large=False):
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
    ibpa_deg : float or 1-D array
        Interblade phase angle, [deg] (reduced to (-180, 180]). An array gives one
        table per IBPA from one batched pass (:meth:`FlatPlateCascade.batch`).
    n_points : int, optional
        Collocation points (default chosen from λ and M for six digits).
    kernel : {"product", "reference"}, optional
        Influence-matrix quadrature (see :mod:`rowcouple.isolated.cascade`).
    allow_large : bool, optional
        Compute beyond the work limits of :mod:`rowcouple.base.domain` (see
        :class:`~rowcouple.isolated.cascade.FlatPlateCascade`).

    Returns
    -------
    numpy.ndarray
        Shape (5, 5) for a scalar IBPA, (n, 5, 5) for n IBPAs; complex; see the
        module docstring for the order.
        Force per ρV²c, moment per ρV²c² about the leading edge, wake per V,
        acoustic pressures per ρV², each referred to the reference blade's
        leading edge.

    Examples
    --------
    >>> t = linsub_table(1 / 1.4, 60.0, 0.8, 1.0, 90.0)
    >>> t.shape, bool(np.isfinite(t).all())
    ((5, 5), True)
    >>> linsub_table(1 / 1.4, 60.0, 0.8, 1.0, [0.0, 90.0, 180.0]).shape
    (3, 5, 5)
    """
    if np.ndim(ibpa_deg) == 0:
        cas = FlatPlateCascade(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg,
                               n_points=n_points, kernel=kernel, allow_large=allow_large)
        return table_from_cascade(cas)
    # the work budget (rowcouple.base.budget) from the first cascade's N and R, before any
    # build; then chunks of at most CHUNK_BYTES of cascades, so memory stays bounded
    ibpas = np.atleast_1d(_checks.numeric_array("ibpa_deg", ibpa_deg))
    if ibpas.ndim != 1 or ibpas.size == 0:  # (the batch names a wrong shape; no IBPA, no table)
        return tables_from_cascades(FlatPlateCascade.batch(space_chord, stagger_deg, mach, reduced_frequency,
                                                           ibpas, n_points=n_points, kernel=kernel,
                                                           allow_large=allow_large))
    first = FlatPlateCascade(space_chord, stagger_deg, mach, reduced_frequency, ibpas[0], n_points=n_points,
                             kernel=kernel, allow_large=allow_large, _defer_build=True)
    seconds, nbytes = _budget.table_cost(ibpas.size, first.n_points, first.n_modes)
    _budget.check_budget("ibpa_deg", ibpas.size, seconds=seconds, nbytes=nbytes, allow_large=allow_large,
                         what=f"LINSUB tables for {ibpas.size} IBPAs (N = {first.n_points})")
    parts = [tables_from_cascades(FlatPlateCascade.batch(space_chord, stagger_deg, mach, reduced_frequency,
                                                         ibpas[part], n_points=n_points, kernel=kernel,
                                                         allow_large=allow_large))
             for part in _budget.chunks(ibpas.size, _budget.ibpa_cost(first.n_points, first.n_modes)[1])]
    return parts[0] if len(parts) == 1 else np.concatenate(parts)


def table_from_cascade(cas: FlatPlateCascade) -> np.ndarray:
    """The LINSUB table of an already-built :class:`FlatPlateCascade`."""
    return tables_from_cascades([cas])[0]


@one_blas_thread
def tables_from_cascades(cascades) -> np.ndarray:
    """LINSUB tables, shape (n, 5, 5), of built cascades that share geometry, M, λ and N
    (e.g. from :meth:`FlatPlateCascade.batch`); the upwash, the outgoing-wave transforms
    and the loads are formed for all of them at once."""
    nb = len(cascades)
    tables = np.full((nb, 5, 5), np.nan + 0j)
    if nb == 0:
        return tables
    for c in cascades[1:]:
        if (c.space_chord, c.stagger_deg, c.mach, c.reduced_frequency, c.n_points) != \
                (cascades[0].space_chord, cascades[0].stagger_deg, cascades[0].mach,
                 cascades[0].reduced_frequency, cascades[0].n_points):
            return np.stack([tables_from_cascades([c])[0] for c in cascades])
    c0 = cascades[0]
    lam, s, z = c0.reduced_frequency, c0.space_chord, c0.collocation_points
    modes = [c.mode(0) for c in cascades]
    cut = np.array([m["cut_on"] for m in modes])
    w = np.empty((nb, len(z), 5), complex)
    w[:, :, 0] = 1.0
    w[:, :, 1] = 1.0 + 1j * lam * z
    w[:, :, 2] = -np.exp(-1j * lam * z)
    for j, side in ((3, "up"), (4, "down")):
        K = np.array([m[side]["K"] for m in modes])
        L = np.array([m[side]["L"] for m in modes])
        om = lam + K
        with np.errstate(divide="ignore", invalid="ignore"):
            amp = np.where(om == 0, 0.0, L / np.where(om == 0, 1.0, om))
        w[:, :, j] = amp[:, None] * np.exp(1j * K[:, None] * z[None, :])
    coeffs = np.stack([c.solve_upwash(w[b]) for b, c in enumerate(cascades)])   # (nb, N, 5)
    lift, moment = c0.loads(np.moveaxis(coeffs, 1, 0))
    Ks = np.array([[-lam, m["up"]["K"], m["down"]["K"]] for m in modes])          # (nb, 3)
    T = c0._transform(Ks.ravel()).reshape(nb, 3, -1)                              # (nb, 3, N)
    TC = np.einsum("bkn,bne->bke", T, coeffs)                                     # (nb, 3, 5)
    rs = np.array([m["rs"] for m in modes])
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(rs == 0, 0.0, 1.0 / (2.0 * np.where(rs == 0, 1.0, rs) * s))
    up = np.array([m["up"]["L"] for m in modes])[:, None] * scale[:, None] * TC[:, 1]
    down = np.array([m["down"]["L"] for m in modes])[:, None] * scale[:, None] * TC[:, 2]
    tables[:, 0], tables[:, 1], tables[:, 2] = lift, moment, 1j * lam * TC[:, 0]
    tables[:, 3], tables[:, 4] = up, down
    # modes that are cut off: rows and columns 4-5 do not exist (NaN)
    tables[~cut, 3:, :] = np.nan
    tables[~cut, :, 3:] = np.nan
    return tables
