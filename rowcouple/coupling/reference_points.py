r"""Where each row's waves are referred: the reference points of the coupling bookkeeping.

An isolated-row code (LINSUB, :mod:`rowcouple.isolated.cascade`) gives its scattering
coefficients for waves whose phase is measured at one point of its reference
blade: the leading edge. To couple rows, :func:`rowcouple.coupling.system.couple`
converts every coefficient to one global phase origin, and for that it must
know the point each coefficient is referred to. A program that takes a
coefficient as referred to the trailing edge while the cascade solver referred
it to the leading edge makes a consistent-looking, silent slip: the coupling
correction keeps its size and changes its phase.

A :class:`ReferencePoints` states, for each of the six wave slots of a row,

============  ==================================================
slot          wave
============  ==================================================
in_down       incident downstream-running acoustic wave A+
in_up         incident upstream-running acoustic wave A-
in_gust       incident vorticity wave (gust) G
out_down      outgoing (scattered) downstream-running wave A+
out_up        outgoing upstream-running wave A-
out_wake      outgoing vorticity wave (shed wake) G
============  ==================================================

whether the row's coefficients are taken as referred to the reference blade's
leading edge ``"LE"`` at :math:`(x_\mathrm{LE}, y_\mathrm{LE})` or its trailing
edge ``"TE"`` at

.. math:: x_\mathrm{TE} = x_\mathrm{LE} + c\cos\xi,\qquad
          y_\mathrm{TE} = y_\mathrm{LE} + c\sin\xi .

The same choice applies to every row of the system. The conversion it implies
is derived in :mod:`rowcouple.coupling.system`.

Registered choices (:data:`REFERENCE_POINTS`):

* ``"faithful"`` (the default everywhere): every slot at the leading edge, as
  the cascade solver computes them. This is the physically consistent model.
* ``"paper"``: incident and outgoing A+ at the trailing edge, everything else at
  the leading edge. This is a *hypothesis* about the program behind the paper's
  published figures (it reproduces the paper's Figs. 3 and 6 where the faithful
  model does not); it is not a correction of the physics.

Examples
--------
>>> resolve_reference_points("paper").trailing_edge_slots
('in_down', 'out_down')
>>> resolve_reference_points(None) is REFERENCE_POINTS["faithful"]
True

Names before 0.2
----------------
This choice used to be called a *variant* (``Variant``, ``VARIANTS``,
``resolve_variant`` and the keyword ``variant=`` of
:func:`~rowcouple.coupling.system.couple` and the sweeps); the word now means
only the paper's reconstruction (``rowcouple figures --variant paper``,
:data:`rowcouple.paper.data.VARIANTS`). The old names still work, with a
:class:`DeprecationWarning` naming the new one.
"""

from __future__ import annotations

import itertools
import warnings
from dataclasses import dataclass

__all__ = ["SLOTS", "SLOT_LABELS", "ReferencePoints", "REFERENCE_POINTS", "resolve_reference_points",
           "reference_points_keyword", "all_assignments"]

#: The six wave slots, in the order of :class:`ReferencePoints`' fields.
SLOTS = ("in_down", "in_up", "in_gust", "out_down", "out_up", "out_wake")
#: Short labels of the slots (for tables).
SLOT_LABELS = {"in_down": "in A+", "in_up": "in A-", "in_gust": "in G",
               "out_down": "out A+", "out_up": "out A-", "out_wake": "out G"}
_POINTS = ("LE", "TE")


@dataclass(frozen=True)
class ReferencePoints:
    """Reference point (``"LE"`` or ``"TE"``) of each wave slot of every row.

    Attributes
    ----------
    in_down, in_up, in_gust : {"LE", "TE"}
        Incident A+, A- and vorticity wave.
    out_down, out_up, out_wake : {"LE", "TE"}
        Outgoing A+, A- and vorticity wave.
    name : str
        A label (not part of the comparison: two choices with the same
        assignments are equal).
    """

    in_down: str = "LE"
    in_up: str = "LE"
    in_gust: str = "LE"
    out_down: str = "LE"
    out_up: str = "LE"
    out_wake: str = "LE"
    name: str = ""

    def __post_init__(self):
        for slot in SLOTS:
            value = getattr(self, slot)
            if value not in _POINTS:
                raise ValueError(f"ReferencePoints.{slot} must be one of {_POINTS}, got {value!r}")

    def __eq__(self, other):
        if not isinstance(other, ReferencePoints):
            return NotImplemented
        return self.assignment == other.assignment

    def __hash__(self):
        return hash(self.assignment)

    @property
    def assignment(self) -> tuple:
        """The six reference points in :data:`SLOTS` order."""
        return tuple(getattr(self, s) for s in SLOTS)

    @property
    def trailing_edge_slots(self) -> tuple:
        """Slots referred to the trailing edge."""
        return tuple(s for s in SLOTS if getattr(self, s) == "TE")

    @property
    def is_faithful(self) -> bool:
        """True when every slot is at the leading edge (the cascade solver's reference)."""
        return not self.trailing_edge_slots

    @property
    def label(self) -> str:
        """``"all LE"`` or the trailing-edge slots, e.g. ``"TE: in A+, out A+"``."""
        te = self.trailing_edge_slots
        return "all LE" if not te else "TE: " + ", ".join(SLOT_LABELS[s] for s in te)

    @classmethod
    def from_trailing_edge(cls, slots, name="") -> "ReferencePoints":
        """The choice with ``slots`` (an iterable of :data:`SLOTS` names) at the trailing edge."""
        slots = tuple(slots)
        bad = [s for s in slots if s not in SLOTS]
        if bad:
            raise ValueError(f"slots must be among {SLOTS}, got {bad!r}")
        return cls(**{s: ("TE" if s in slots else "LE") for s in SLOTS}, name=name)


#: The registered choices.
REFERENCE_POINTS = {
    "faithful": ReferencePoints(name="faithful"),
    "paper": ReferencePoints(in_down="TE", out_down="TE", name="paper"),
}


def resolve_reference_points(reference_points) -> ReferencePoints:
    """A :class:`ReferencePoints` from a registered name, a ReferencePoints, or None (``"faithful"``).

    Raises
    ------
    ValueError
        For anything else, naming the valid names.
    """
    if reference_points is None:
        return REFERENCE_POINTS["faithful"]
    if isinstance(reference_points, ReferencePoints):
        return reference_points
    if isinstance(reference_points, str) and reference_points in REFERENCE_POINTS:
        return REFERENCE_POINTS[reference_points]
    raise ValueError(f"reference_points must be a ReferencePoints or one of {tuple(REFERENCE_POINTS)}, "
                     f"got {reference_points!r}")


def reference_points_keyword(reference_points, variant, caller) -> ReferencePoints:
    """The checked reference points of a call that takes ``reference_points=`` (and the old ``variant=``).

    ``variant`` is the keyword's name before 0.2: given (not None), it is used
    with a :class:`DeprecationWarning` naming ``reference_points=``; given with
    ``reference_points`` as well, it is refused.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     reference_points_keyword(None, "paper", "couple").name
    'paper'
    >>> print(caught[0].message)
    couple(variant=...) is deprecated: the reference-point choice is now the keyword reference_points=
    """
    if variant is not None:
        warnings.warn(f"{caller}(variant=...) is deprecated: the reference-point choice is now the keyword "
                      "reference_points=", DeprecationWarning, stacklevel=3)
        if reference_points is not None:
            raise ValueError(f"{caller}: give reference_points= only (variant= is its old name), not both")
        reference_points = variant
    return resolve_reference_points(reference_points)


def all_assignments() -> tuple:
    """All 64 LE/TE assignments of the six slots, faithful first (binary order, in_down slowest)."""
    out = []
    for bits in itertools.product((0, 1), repeat=len(SLOTS)):
        te = [s for s, b in zip(SLOTS, bits) if b]
        out.append(ReferencePoints.from_trailing_edge(te))
    return tuple(out)


#: names before 0.2 -> their names now
_OLD_NAMES = {"Variant": "ReferencePoints", "VARIANTS": "REFERENCE_POINTS",
              "resolve_variant": "resolve_reference_points"}


def __getattr__(name):
    if name in _OLD_NAMES:
        new = _OLD_NAMES[name]
        warnings.warn(f"{__name__}.{name} is now {new}", DeprecationWarning, stacklevel=2)
        return globals()[new]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
