r"""Blade rows and systems of blade rows: geometry, mean flow and structure.

Conventions (used by the whole package)
---------------------------------------
* **Global frame.** x is axial, positive downstream; y is tangential. Lengths are
  in units of a reference chord :math:`c_\mathrm{ref}` (the paper's tables use
  chord 1), speeds in units of the speed of sound :math:`a`, so :math:`a = 1` and
  a speed *is* a Mach number; frequencies are then in :math:`a/c_\mathrm{ref}`.
* **Uniform absolute flow.** All rows share one uniform absolute stream: the same
  static density, the same speed of sound, the same axial velocity and the same
  absolute tangential velocity. Every row is a flat-plate cascade at zero
  incidence in its own frame, so no row turns the flow (Buffum 1995, Tables 1-2).
* **Row frames.** Row l's frame moves with speed :math:`U_l` along +y
  (``blade_mach`` :math:`= U_l/a`; negative for the rotors of the paper). In its
  own frame the row sees the relative Mach number :math:`M_l` at stagger
  :math:`\xi_l`: axial component :math:`M_l\cos\xi_l`, tangential component
  :math:`+M_l\sin\xi_l` along +y. The absolute tangential Mach number is
  therefore :math:`M_l\sin\xi_l + U_l`.
* **Blades.** Blade n of row l sits at :math:`y = n s_l` (spacing
  :math:`s_l = c_l/\sigma_l`); its leading edge is at axial station ``le_x`` and
  its trailing edge at ``le_x`` :math:`+ c_l\cos\xi_l`.

A :class:`RowSystem` enforces the uniform-flow assumption: every row must see the
same axial Mach number and the same absolute tangential Mach number to within
:data:`FLOW_TOLERANCE` (absolute), because the paper's tables round
:math:`U/a` to three digits. The named constructors in
:mod:`rowcouple.flow.configurations` use exact blade Mach numbers.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from rowcouple.base import checks as _checks

#: Absolute tolerance on the axial and absolute tangential Mach numbers of the
#: rows of one system, [-].
FLOW_TOLERANCE = 1e-3

#: Rows may touch axially; an overlap below this length is treated as touching,
#: [c_ref].
TOUCH_TOLERANCE = 1e-12


def _checked(name, value, check, valid):
    """Return ``check(name, value)``; a NaN, inf or non-number names the valid range."""
    try:
        x = _checks.finite(name, value)
    except ValueError:
        raise ValueError(f"{name} must be a finite real number ({valid}), got {value!r}") from None
    return check(name, x)


def _any_finite(name, x):
    return x


#: Earlier field names still accepted by :meth:`RowSystem.replace_row`.
_RENAMED = {"radius_gyration": "radius_of_gyration", "frequency_ratio": "natural_frequency_ratio"}

# field name -> (check, description of the valid range)
_FIELD_CHECKS = {
    "chord": (_checks.positive, "chord > 0"),
    "solidity": (_checks.positive, "solidity > 0"),
    "stagger_deg": (
        lambda n, x: _checks.in_open_interval(n, x, -90.0, 90.0),
        "-90 < stagger_deg < 90",
    ),
    "mach": (_checks.mach, "0 <= mach < 1"),
    "blade_mach": (_any_finite, "any finite value"),
    "le_x": (_any_finite, "any finite value"),
    "elastic_axis": (_any_finite, "any finite value"),
    "radius_of_gyration": (_checks.positive, "radius_of_gyration > 0"),
    "mass_ratio": (_checks.positive, "mass_ratio > 0"),
    "natural_frequency_ratio": (_checks.positive, "natural_frequency_ratio > 0"),
    "damping": (_checks.nonnegative, "damping >= 0"),
}


@dataclass(frozen=True)
class BladeRow:
    r"""One blade row: a flat-plate cascade in its own moving frame.

    Parameters
    ----------
    chord : float
        Blade chord :math:`c`, [c_ref], > 0.
    solidity : float
        Chord over blade spacing :math:`\sigma = c/s`, [-], > 0.
    stagger_deg : float
        Stagger angle :math:`\xi` of the chord from the axial direction, [deg],
        in (-90, 90); positive turns the chord towards +y.
    mach : float
        Relative inlet Mach number :math:`M` in the row's frame, [-], 0 <= M < 1
        (> 0 inside a :class:`RowSystem`: the axial flow must be nonzero).
    blade_mach : float
        Blade Mach number :math:`U/a`, the speed of the row's frame along +y, [-].
    le_x : float
        Axial station of the leading edge, [c_ref].
    elastic_axis : float, optional
        Elastic-axis position as a fraction of chord from the leading edge, [-].
    radius_of_gyration : float, optional
        Nondimensional radius of gyration :math:`r = \sqrt{I/(m (c/2)^2)}`, [-], > 0
        (the name of the same parameter in :mod:`rowcouple.response.structure`).
    mass_ratio : float, optional
        Mass ratio :math:`\mu = m / (\pi\rho (c/2)^2)`, [-], > 0.
    natural_frequency_ratio : float, optional
        Undamped natural frequency over that of the reference row,
        :math:`\omega_u/\omega_{u,\mathrm{ref}}`, [-], > 0. (Not the swept
        :math:`\omega/\omega_u` of a forced response, nor the imaginary part of a root,
        both called ``frequency_ratio`` where they appear.)
    damping : float, optional
        Structural damping coefficient :math:`g`, [-], >= 0 (0.005 is 0.5 %).
    name : str, optional
        Label used in messages and plots.

    Raises
    ------
    ValueError
        If a parameter is NaN, infinite or outside its range; the message names it.

    Notes
    -----
    ``radius_gyration`` and ``frequency_ratio`` are the earlier names of
    ``radius_of_gyration`` and ``natural_frequency_ratio``: they still read the
    fields (properties) and :meth:`RowSystem.replace_row` still accepts them.

    Examples
    --------
    >>> rotor = BladeRow(chord=1.0, solidity=1.4, stagger_deg=60.0, mach=0.8,
    ...                  blade_mach=-0.8 * math.sin(math.radians(60.0)), le_x=0.1)
    >>> round(rotor.axial_extent, 12), round(rotor.mach_tangential_absolute, 12)
    (0.5, 0.0)
    """

    chord: float
    solidity: float
    stagger_deg: float
    mach: float
    blade_mach: float
    le_x: float
    elastic_axis: float = 0.5
    radius_of_gyration: float = 0.4
    mass_ratio: float = 200.0
    natural_frequency_ratio: float = 1.0
    damping: float = 0.005
    name: str = ""

    @property
    def radius_gyration(self) -> float:
        """Earlier name of :attr:`radius_of_gyration`."""
        return self.radius_of_gyration

    @property
    def frequency_ratio(self) -> float:
        """Earlier name of :attr:`natural_frequency_ratio`."""
        return self.natural_frequency_ratio

    def __post_init__(self):
        if not isinstance(self.name, str):
            raise ValueError(f"name must be a str, got {self.name!r}")
        for field, (check, valid) in _FIELD_CHECKS.items():
            object.__setattr__(self, field, _checked(field, getattr(self, field), check, valid))

    @property
    def spacing(self) -> float:
        """Blade spacing :math:`s = c/\\sigma`, [c_ref]."""
        return self.chord / self.solidity

    @property
    def stagger(self) -> float:
        """Stagger angle :math:`\\xi`, [rad]."""
        return math.radians(self.stagger_deg)

    @property
    def axial_extent(self) -> float:
        """Axial length of the row :math:`c\\cos\\xi`, [c_ref]."""
        return self.chord * math.cos(self.stagger)

    @property
    def te_x(self) -> float:
        """Axial station of the trailing edge, [c_ref]."""
        return self.le_x + self.axial_extent

    @property
    def relative_speed(self) -> float:
        """Relative inlet speed :math:`V = M a`, [a] (equal to ``mach`` since a = 1)."""
        return self.mach

    @property
    def mach_axial(self) -> float:
        """Axial Mach number :math:`M\\cos\\xi` (the same in every frame), [-]."""
        return self.mach * math.cos(self.stagger)

    @property
    def mach_tangential_relative(self) -> float:
        """Tangential Mach number in the row's frame, :math:`+M\\sin\\xi` along +y, [-]."""
        return self.mach * math.sin(self.stagger)

    @property
    def mach_tangential_absolute(self) -> float:
        """Absolute tangential Mach number :math:`M\\sin\\xi + U/a`, [-]."""
        return self.mach_tangential_relative + self.blade_mach

    def label(self, index: int) -> str:
        """``"row 1 ('rotor')"``: how messages refer to this row at ``index``."""
        return f"row {index} ({self.name!r})" if self.name else f"row {index}"


@dataclass(frozen=True)
class RowSystem:
    r"""Blade rows in axial order, upstream first, in one uniform absolute flow.

    Parameters
    ----------
    rows : sequence of BladeRow
        At least one row, ordered upstream first. Rows must not overlap axially
        (trailing edge of row k <= leading edge of row k+1, to
        :data:`TOUCH_TOLERANCE`; touching is allowed). Every row must have
        ``mach > 0`` and all rows must share the axial Mach number and the
        absolute tangential Mach number to within :data:`FLOW_TOLERANCE`.

    Raises
    ------
    ValueError
        Naming the rows involved and the offending numbers.

    Examples
    --------
    >>> s = BladeRow(1.0, 1.5, 0.0, 0.4, 0.0, le_x=-1.0, name="stator")
    >>> system = RowSystem.of(s, dataclasses.replace(s, le_x=0.5))
    >>> system.gaps
    array([0.5])
    """

    rows: tuple[BladeRow, ...]

    def __post_init__(self):
        rows = tuple(self.rows)
        object.__setattr__(self, "rows", rows)
        if not rows:
            raise ValueError("rows must contain at least one BladeRow")
        for k, row in enumerate(rows):
            if not isinstance(row, BladeRow):
                raise ValueError(f"rows[{k}] must be a BladeRow, got {type(row).__name__}")
            if row.mach <= 0.0:
                raise ValueError(
                    f"{row.label(k)}: mach must be > 0 in a RowSystem (the axial flow "
                    f"must be nonzero), got {row.mach!r}"
                )
        for k in range(len(rows) - 1):
            up, down = rows[k], rows[k + 1]
            if up.te_x > down.le_x + TOUCH_TOLERANCE:
                raise ValueError(
                    f"rows must be ordered upstream first without axial overlap: "
                    f"{up.label(k)} ends at te_x = {up.te_x!r} but {down.label(k + 1)} "
                    f"starts at le_x = {down.le_x!r}"
                )
        self._check_uniform("axial Mach number M cos(xi)", [r.mach_axial for r in rows])
        self._check_uniform(
            "absolute tangential Mach number M sin(xi) + U/a",
            [r.mach_tangential_absolute for r in rows],
        )

    def _check_uniform(self, what, values):
        lo, hi = int(np.argmin(values)), int(np.argmax(values))
        if values[hi] - values[lo] > FLOW_TOLERANCE:
            raise ValueError(
                f"the model assumes one uniform absolute flow (uniform axial velocity, "
                f"no turning): the {what} must agree between rows to within "
                f"{FLOW_TOLERANCE:g}, but {self.rows[lo].label(lo)} has {values[lo]!r} "
                f"and {self.rows[hi].label(hi)} has {values[hi]!r}"
            )

    @classmethod
    def of(cls, *rows: BladeRow) -> "RowSystem":
        """Build a system from rows given upstream first: ``RowSystem.of(r1, r2, r3)``."""
        return cls(rows)

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, index) -> BladeRow:
        return self.rows[index]

    def __iter__(self):
        return iter(self.rows)

    @property
    def gaps(self) -> np.ndarray:
        """Axial gaps between consecutive rows, le_x[k+1] - te_x[k], [c_ref], length n-1.

        Touching rows give 0 to rounding (cos 60 deg is not exactly 0.5 in floating
        point).
        """
        return np.array([b.le_x - a.te_x for a, b in zip(self.rows[:-1], self.rows[1:])])

    @property
    def mach_axial(self) -> float:
        """Axial Mach number of the uniform flow (mean over rows), [-]."""
        return float(np.mean([r.mach_axial for r in self.rows]))

    @property
    def mach_tangential_absolute(self) -> float:
        """Absolute tangential Mach number of the uniform flow (mean over rows), [-]."""
        return float(np.mean([r.mach_tangential_absolute for r in self.rows]))

    @property
    def flow_nonuniformity(self) -> float:
        """Largest spread between rows of the axial or absolute tangential Mach number, [-].

        At most :data:`FLOW_TOLERANCE`; rounding level for the exact configurations.
        """
        ax = [r.mach_axial for r in self.rows]
        tg = [r.mach_tangential_absolute for r in self.rows]
        return float(max(np.ptp(ax), np.ptp(tg)))

    def index(self, name: str) -> int:
        """Index of the row called ``name`` (:attr:`BladeRow.name`).

        Raises
        ------
        ValueError
            If no row, or more than one, has that name; the message lists the names.

        Examples
        --------
        >>> s = BladeRow(1.0, 1.5, 0.0, 0.4, 0.0, le_x=0.0, name="stator 1")
        >>> system = RowSystem.of(s, dataclasses.replace(s, le_x=2.0, name="stator 2"))
        >>> system.index("stator 2")
        1
        >>> system.index("rotor")
        Traceback (most recent call last):
        ...
        ValueError: name must be the name of one row of this system: 'stator 1' (row 0), 'stator 2' (row 1); got 'rotor'
        """
        hits = [k for k, row in enumerate(self.rows) if row.name == name]
        if len(hits) == 1:
            return hits[0]
        names = ", ".join(f"{row.name!r} (row {k})" for k, row in enumerate(self.rows))
        why = f"{len(hits)} rows are called {name!r}" if hits else f"got {name!r}"
        raise ValueError(f"name must be the name of one row of this system: {names}; {why}")

    def replace_row(self, index: int, **changes) -> "RowSystem":
        """Return a new, re-validated system with ``rows[index]`` changed.

        Examples
        --------
        >>> s = BladeRow(1.0, 1.5, 0.0, 0.4, 0.0, le_x=0.0)
        >>> RowSystem.of(s, dataclasses.replace(s, le_x=2.0)).replace_row(1, le_x=1.5).gaps
        array([0.5])
        """
        rows = list(self.rows)
        changes = {_RENAMED.get(k, k): v for k, v in changes.items()}
        rows[index] = dataclasses.replace(rows[index], **changes)
        return RowSystem(tuple(rows))
