r"""The isolated-row interface: what the coupling needs from a model of one blade row.

The coupled system (:mod:`rowcouple.coupling.system`) treats every row as a black box
that, at one frequency in its own frame and one reduced interblade phase angle,
turns the waves that reach it into the waves it sends out, and reports the
moment they put on its reference blade. This module states that contract
(:class:`IsolatedRowModel`), the normalisation of its numbers
(:class:`RowResponse`), and its first implementation, the flat-plate cascade
(:class:`FlatPlateRowModel`, :mod:`rowcouple.isolated.cascade`). A second isolated-row
model (another cascade code, a table read from elsewhere) plugs in by
implementing :meth:`IsolatedRowModel.respond`; the coupling code does not change.

The contract
------------
A row of pitch s, at a reduced frequency :math:`\lambda = \omega_l c/V` in its
own frame and with blade n carrying the phase :math:`n\hat\beta`, is excited by

* its own torsion about the elastic axis (unit angle),
* a vorticity wave (gust) of unit upwash :math:`w/V` normal to the chord,
  :math:`e^{-i\lambda z}` along the reference chord: on the blades a gust of
  tangential wavenumber :math:`m_r = (\hat\beta + 2\pi r)/s` looks the same for
  every r, so one column serves every mode,
* an incident acoustic wave, downstream-running (``"down"``) or upstream-running
  (``"up"``), of unit pressure over :math:`\rho V^2`, of any mode r, cut on or
  cut off, phase zero at the reference blade's leading edge.

It answers, per excitation, with

* the moment about the elastic axis on the reference blade over
  :math:`\rho V^2 c^2`,
* the shed wake: the strength over V of each blade's vortex sheet, referred to
  the leading-edge phase (the sheets of all blades together form one vorticity
  wave in *every* mode r, each of the same sheet strength; the conversion to a
  wave amplitude per mode is in :mod:`rowcouple.coupling.system`),
* the scattered upstream-running and downstream-running acoustic pressures over
  :math:`\rho V^2` of every requested mode r′ (cut on or cut off), referred to the
  reference blade's leading edge (scattered part only: the incident wave itself
  is not included).

All of it is in the row's own frame and its own :math:`\rho V^2`, V, c: the
cascade's (LINSUB's) normalisation, listed in :mod:`rowcouple.isolated.cascade`. The
modes are given by their raw blade-to-blade phases :math:`m_r s` [rad]; they
must all reduce to the same :math:`\hat\beta` (one row, one IBPA).

A negative frame frequency is allowed: the flow equations are real, so the
answer at :math:`(\lambda, \{m_r s\})` is the complex conjugate of that at
:math:`(-\lambda, \{-m_r s\})`; :func:`respond` does this for every model.

Examples
--------
>>> from rowcouple.flow.configurations import configuration_I
>>> rotor = configuration_I()[1]
>>> res = respond(FLAT_PLATE, rotor, 1.0, (np.radians(90.0),), (np.radians(90.0),))
>>> res.columns
('pitch', 'gust', 'down 0', 'up 0')
>>> res.up.shape, res.down.shape, res.moment.shape
((1, 4), (1, 4), (4,))
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Protocol, runtime_checkable

import numpy as np

from rowcouple.base import checks as _checks
from .cascade import FlatPlateCascade
from rowcouple.flow.kinematics import reduce_ibpa_deg

__all__ = ["RowResponse", "IsolatedRowModel", "FlatPlateRowModel", "FLAT_PLATE", "respond",
           "column_labels", "respond_raw", "cache_info", "cache_clear"]


def column_labels(n_incident: int) -> tuple:
    """Excitation column labels: pitch, gust, then (down, up) for each incident mode in order."""
    out = ["pitch", "gust"]
    for q in range(n_incident):
        out += [f"down {q}", f"up {q}"]
    return tuple(out)


@dataclass(frozen=True)
class RowResponse:
    r"""One row's answer to its excitations, in its own (LINSUB) normalisation.

    Columns (the excitations, :func:`column_labels`): 0 unit torsion about the
    elastic axis, 1 unit gust upwash, then for incident mode q (in the order the
    incident phases were given) 2 + 2q the downstream-running and 3 + 2q the
    upstream-running incident acoustic wave.

    Attributes
    ----------
    moment : (n_col,) complex
        Moment about the elastic axis over :math:`\rho V^2 c^2`.
    wake : (n_col,) complex
        Shed-vortex-sheet strength over V, referred to the leading-edge phase.
    up, down : (n_out, n_col) complex
        Scattered upstream- and downstream-running pressure over :math:`\rho V^2`
        of each requested outgoing mode (rows, in the order given).
    incident, outgoing : tuple of float
        The raw blade-to-blade phases :math:`m_r s` [rad] of the incident and
        outgoing modes.
    """

    moment: np.ndarray
    wake: np.ndarray
    up: np.ndarray
    down: np.ndarray
    incident: tuple
    outgoing: tuple

    @property
    def columns(self) -> tuple:
        return column_labels(len(self.incident))

    def conjugate(self, incident, outgoing) -> "RowResponse":
        """The response with every number conjugated, relabelled with the given phases."""
        return RowResponse(*(_frozen(np.conj(a)) for a in (self.moment, self.wake, self.up, self.down)),
                           tuple(incident), tuple(outgoing))


@runtime_checkable
class IsolatedRowModel(Protocol):
    """What :mod:`rowcouple.coupling.system` needs from a model of one isolated row.

    Implementations need only handle ``reduced_frequency >= 0``; :func:`respond`
    reduces a negative frame frequency to a positive one by conjugation.

    The keyword ``allow_large`` (lift the work limits of :mod:`rowcouple.base.domain`)
    is optional: :func:`respond` passes ``allow_large=True`` to a model only when
    a caller asked for it, and otherwise calls ``respond`` without it, so a model
    that knows nothing of the keyword works for every computation inside the
    supported domain. A model that has work limits of its own should accept it.
    """

    def respond(self, space_chord: float, stagger_deg: float, mach: float, reduced_frequency: float,
                elastic_axis: float, incident: tuple, outgoing: tuple, n_points=None) -> RowResponse:
        """The :class:`RowResponse` of the row (s/c, stagger [deg], relative Mach, λ >= 0,
        elastic axis [chord fraction]) for incident and outgoing modes given by their raw
        phases ``m_r s`` [rad], all with the same reduced IBPA (optionally also the
        keyword ``allow_large``, see the class docstring)."""
        ...


def _frozen(a):
    a = np.asarray(a)
    a.setflags(write=False)
    return a


def _mode_indices(phases):
    """Reduced IBPA [deg] and mode index r of every phase; one reduced IBPA required."""
    red, r = reduce_ibpa_deg(np.degrees(np.asarray(phases, float)))
    red = np.atleast_1d(red)
    if red.size and np.ptp(red) > 1e-9 * (1.0 + np.max(np.abs(red))):
        raise ValueError(f"the modes of one row must share one reduced IBPA, got {red.tolist()!r} deg")
    return float(red[0]), [int(x) for x in np.atleast_1d(r)]


class FlatPlateRowModel:
    """The flat-plate cascade (:class:`rowcouple.isolated.cascade.FlatPlateCascade`) as an isolated row.

    One cascade is built (and LU-factorised) per call; the excitations are one
    multi-column back-substitution. Results are cached by :func:`respond`.
    ``allow_large`` goes to the cascade (:mod:`rowcouple.base.domain`).
    """

    def respond(self, space_chord, stagger_deg, mach, reduced_frequency, elastic_axis, incident,
                outgoing, n_points=None, *, allow_large=False) -> RowResponse:
        beta_hat, r_in = _mode_indices(tuple(incident) + tuple(outgoing))
        r_out = r_in[len(incident):]
        r_in = r_in[:len(incident)]
        cas = FlatPlateCascade(space_chord, stagger_deg, mach, reduced_frequency, beta_hat, n_points=n_points,
                               allow_large=allow_large)
        cols = [cas.upwash("pitch", axis=elastic_axis), cas.upwash("gust", axis=elastic_axis)]
        for r in r_in:
            cols += [cas.upwash("acoustic_down", axis=elastic_axis, r=r),
                     cas.upwash("acoustic_up", axis=elastic_axis, r=r)]
        coeffs = cas.solve_upwash(np.column_stack(cols))
        moment = cas.loads(coeffs, elastic_axis)[1]
        ups, downs, wake = [], [], None
        for r in r_out:
            wake, up, down = cas.waves(coeffs, r)
            ups.append(up)
            downs.append(down)
        if wake is None:
            wake = cas.waves(coeffs, 0)[0]
        return RowResponse(_frozen(moment), _frozen(wake), _frozen(np.array(ups).reshape(len(r_out), -1)),
                           _frozen(np.array(downs).reshape(len(r_out), -1)), tuple(incident), tuple(outgoing))

    def __repr__(self):
        return "FlatPlateRowModel()"


#: The default isolated-row model.
FLAT_PLATE = FlatPlateRowModel()


@lru_cache(maxsize=4096)
def _cached(model, space_chord, stagger_deg, mach, reduced_frequency, elastic_axis, incident, outgoing,
            n_points, allow_large):
    # allow_large is part of the key: a default call must be refused (DomainError) even
    # after the same computation was allowed; a model is given the keyword only when True
    args = (space_chord, stagger_deg, mach, reduced_frequency, elastic_axis, incident, outgoing, n_points)
    if allow_large:
        return model.respond(*args, allow_large=True)
    return model.respond(*args)


def respond(model, row, reduced_frequency, incident, outgoing, n_points=None, *,
            allow_large=False) -> RowResponse:
    r"""The isolated response of ``row`` (a :class:`~rowcouple.flow.rows.BladeRow`), cached.

    Parameters
    ----------
    model : IsolatedRowModel
        E.g. :data:`FLAT_PLATE`; must be hashable (the cache key includes it).
    row : BladeRow
        Supplies s/c, stagger, relative Mach number and elastic axis.
    reduced_frequency : float
        :math:`\lambda` in the row's frame, [-]; a negative value is answered by
        conjugating the answer at :math:`-\lambda` and the negated phases.
    incident, outgoing : sequence of float
        Raw phases :math:`m_r s` [rad] of the incident and outgoing modes.
    n_points : int, optional
        Collocation points (flat-plate model).
    allow_large : bool, optional
        Lift the work limits of :mod:`rowcouple.base.domain`; passed to the model
        only when True (:class:`IsolatedRowModel`). Part of the cache key.

    Notes
    -----
    The result does not depend on the row's axial or tangential position, so a
    sweep over gaps or clocking reuses it (:func:`cache_info`).
    """
    return respond_raw(model, row.spacing / row.chord, row.stagger_deg, row.mach, reduced_frequency,
                       row.elastic_axis, incident, outgoing, n_points, allow_large=allow_large)


def respond_raw(model, space_chord, stagger_deg, mach, reduced_frequency, elastic_axis, incident, outgoing,
                n_points=None, *, allow_large=False) -> RowResponse:
    """:func:`respond` with the row given by its s/c, stagger [deg], Mach number and elastic axis."""
    allow_large = _checks.flag("allow_large", allow_large)
    incident = tuple(float(x) for x in incident)
    outgoing = tuple(float(x) for x in outgoing)
    args = (float(space_chord), float(stagger_deg), float(mach))
    lam = float(reduced_frequency)
    if lam < 0:
        res = _cached(model, *args, -lam, float(elastic_axis), tuple(-x for x in incident),
                      tuple(-x for x in outgoing), n_points, allow_large)
        return res.conjugate(incident, outgoing)
    return _cached(model, *args, lam, float(elastic_axis), incident, outgoing, n_points, allow_large)


cache_info = _cached.cache_info
cache_clear = _cached.cache_clear
