"""Exceptions raised by rowcouple.

Every user error is a :class:`ValueError` (or, for an argument of the wrong
type, :class:`InputTypeError`, which is both a :class:`TypeError` and a
:class:`ValueError`), so ``except ValueError`` catches every bad input. The
subclasses carry what a caller needs as attributes, so that nobody has to parse
the message text.

Examples
--------
>>> from rowcouple.isolated.linsub import linsub_table, resonant_ibpa_deg
>>> b1, b2 = resonant_ibpa_deg(1 / 1.4, 60.0, 0.8, 1.0)   # the rotor's cut-on window
>>> try:
...     linsub_table(1 / 1.4, 60.0, 0.8, 1.0, b2)
... except ResonanceError as exc:
...     print(exc.r, round(exc.boundary_deg, 2), isinstance(exc, ValueError))
0 146.36 True
"""

from __future__ import annotations

__all__ = ["ResonanceError", "InputTypeError", "DomainError", "BudgetError", "PicklableError"]


def _rebuild(cls, args, state):
    """Unpickle an exception of the package: its message, then its attributes."""
    exc = cls.__new__(cls, *args)
    exc.args = args
    exc.__dict__.update(state)
    return exc


class PicklableError(Exception):
    """Mixin: an exception whose keyword-only attributes survive pickling.

    The default pickling of an exception calls ``cls(*args)``, which fails for an
    ``__init__`` with required keywords; an error raised in a worker process would
    then reach the caller as a broken process pool instead of as itself. Every
    exception class of the package derives from this mixin.

    >>> import pickle
    >>> exc = pickle.loads(pickle.dumps(DomainError("m too big", parameter="m", value=2, limit=1)))
    >>> exc.parameter, exc.value, exc.limit, str(exc)
    ('m', 2, 1, 'm too big')
    """

    def __reduce__(self):
        return _rebuild, (type(self), self.args, dict(self.__dict__))


class InputTypeError(PicklableError, TypeError, ValueError):
    """An argument of the wrong type (a string where a number is needed, ...).

    Attributes
    ----------
    parameter : str
        Name of the offending parameter.
    """

    def __init__(self, message, *, parameter=None):
        super().__init__(message)
        self.parameter = parameter


class DomainError(PicklableError, ValueError):
    """An input outside the supported domain (:mod:`rowcouple.base.domain`).

    Attributes
    ----------
    parameter : str
        Name of the parameter at fault.
    value : float
        Its value.
    limit : float
        The limit it exceeds.
    """

    def __init__(self, message, *, parameter, value, limit):
        super().__init__(message)
        self.parameter = parameter
        self.value = value
        self.limit = limit


class ResonanceError(PicklableError, ValueError):
    """An acoustic mode exactly on its cut-on boundary, where the linear theory is singular.

    Attributes
    ----------
    row : str or None
        Name (or index) of the row whose IBPA is on the boundary; ``None`` for an
        isolated cascade.
    ibpa_deg : float
        The interblade phase angle given for that row, [deg].
    r : int
        Mode index of the resonant acoustic mode (:math:`\\beta_r = \\hat\\beta + 2\\pi r`).
    boundary_deg : float
        The cut-on boundary in the row's own reduced IBPA, [deg].
    distance_deg : float
        How far the (reduced) IBPA is from the boundary, [deg].
    """

    def __init__(self, message, *, row=None, ibpa_deg=None, r=None, boundary_deg=None,
                 distance_deg=None):
        super().__init__(message)
        self.row = row
        self.ibpa_deg = ibpa_deg
        self.r = r
        self.boundary_deg = boundary_deg
        self.distance_deg = distance_deg


class BudgetError(DomainError):
    """A computation whose estimated work or memory exceeds the budget (:mod:`rowcouple.base.budget`).

    Attributes
    ----------
    parameter : str
        The input that sets the size of the computation.
    value : int or float
        Its value (e.g. the number of IBPAs).
    limit : float
        The limit exceeded: seconds for ``resource == "time"``, bytes for ``"memory"``.
    estimate : float
        The estimated seconds or bytes.
    resource : {"time", "memory"}
        Which budget is exceeded.
    """

    def __init__(self, message, *, parameter, value, limit, estimate, resource):
        super().__init__(message, parameter=parameter, value=value, limit=limit)
        self.estimate = estimate
        self.resource = resource
