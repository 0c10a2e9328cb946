r"""The blade-row systems of Buffum (1995), as :class:`~rowcouple.flow.rows.RowSystem`.

The rotors' blade Mach numbers are written exactly, :math:`U/a = -M\sin\xi`
(Table 1 prints the rounded -0.693), so the absolute flow is exactly axial and
uniform: :math:`M\cos\xi = 0.4` in every row and zero absolute swirl. Lengths are
in chords (all chords are 1).
"""

from __future__ import annotations

import math

from rowcouple.base import checks as _checks
from .rows import BladeRow, RowSystem

_SIN60 = math.sin(math.radians(60.0))
#: Rotor blade Mach number of configurations I and II, -0.8 sin 60 deg = -0.6928..., [-].
ROTOR_BLADE_MACH = -0.8 * _SIN60


def _unit_interval(name, value):
    x = _checks.finite(name, value)
    if not 0.0 <= x <= 1.0:
        raise ValueError(f"{name} must satisfy 0 <= {name} <= 1 (chords), got {x!r}")
    return x


def _stator(le_x, solidity, elastic_axis, name):
    return BladeRow(chord=1.0, solidity=solidity, stagger_deg=0.0, mach=0.4, blade_mach=0.0,
                    le_x=le_x, elastic_axis=elastic_axis, name=name)


def _rotor(le_x, solidity, elastic_axis, name):
    return BladeRow(chord=1.0, solidity=solidity, stagger_deg=60.0, mach=0.8,
                    blade_mach=ROTOR_BLADE_MACH, le_x=le_x, elastic_axis=elastic_axis, name=name)


#: Row indices of :func:`configuration_I` (upstream first): stator 1, the rotor
#: (the row studied in Figs. 3-6; the paper's row 2), stator 2.
I_STATOR_1, I_ROTOR, I_STATOR_2 = 0, 1, 2


def configuration_I(delta: float = 0.1) -> RowSystem:
    r"""Configuration I (Table 1): stator 1, rotor, stator 2.

    Chord 1; solidity 1.5, 1.4, 1.5; stagger 0, 60, 0 deg; relative Mach 0.4, 0.8,
    0.4; :math:`U/a` = 0, -0.8 sin 60 deg, 0; elastic axis 0.4 chord; radius of
    gyration 0.4; mass ratio 200; frequency ratio 1; damping 0.005.

    Parameters
    ----------
    delta : float, optional
        Axial gap between the stator-1 trailing edge and the rotor leading edge
        (the abscissa of Fig. 6), [chord], 0 <= delta <= 1. Stator 1 spans
        [-1, 0] and stator 2 starts at 1.5, so the downstream gap is 1 - delta
        (zero at delta = 1). The default 0.1 is the baseline: leading edges at
        -1.0, 0.1, 1.5.

    Returns
    -------
    RowSystem

    Examples
    --------
    >>> configuration_I().gaps.round(12).tolist()
    [0.1, 0.9]
    >>> configuration_I()[I_ROTOR].name
    'rotor'
    """
    delta = _unit_interval("delta", delta)
    return RowSystem.of(
        _stator(-1.0, 1.5, 0.4, "stator 1"),
        _rotor(delta, 1.4, 0.4, "rotor"),
        _stator(1.5, 1.5, 0.4, "stator 2"),
    )


#: Row indices of :func:`configuration_II` (upstream first): rotor 1 (the wake
#: source of Fig. 9), the stator (the row studied in Figs. 7-10; the paper's
#: row 2), rotor 3.
II_ROTOR_1, II_STATOR, II_ROTOR_3 = 0, 1, 2


def configuration_II(upstream_gap: float = 0.5, rotor_solidity: float = 1.5) -> RowSystem:
    r"""Configuration II (Table 2): rotor 1, stator, rotor 3.

    Chord 1; solidity ``rotor_solidity``, 1.3, ``rotor_solidity``; stagger 60, 0,
    60 deg; relative Mach 0.8, 0.4, 0.8; :math:`U/a` = -0.8 sin 60 deg, 0, same;
    elastic axis 0.5 chord; radius of gyration 0.4; mass ratio 200; frequency
    ratio 1; damping 0.005.

    Parameters
    ----------
    upstream_gap : float, optional
        Axial gap between the rotor-1 trailing edge and the stator leading edge
        (the abscissa of Fig. 10), [chord], 0 <= upstream_gap <= 1. The rotors
        stay fixed (rotor 1 spans [-1, -0.5], rotor 3 starts at 1.5, two chords
        downstream of rotor 1's trailing edge), so the downstream gap is
        1 - upstream_gap. Default 0.5: half-chord gaps on each side.
    rotor_solidity : float, optional
        Solidity of rotors 1 and 3, [-], > 0 (Fig. 10 uses 1.45, 1.5, 1.55).

    Returns
    -------
    RowSystem

    Examples
    --------
    >>> configuration_II().gaps.round(12).tolist()
    [0.5, 0.5]
    >>> configuration_II()[II_STATOR].name
    'stator'
    """
    upstream_gap = _unit_interval("upstream_gap", upstream_gap)
    rotor_solidity = _checks.positive("rotor_solidity", rotor_solidity)
    rotor_1 = _rotor(-1.0, rotor_solidity, 0.5, "rotor 1")
    return RowSystem.of(
        rotor_1,
        _stator(rotor_1.te_x + upstream_gap, 1.3, 0.5, "stator"),
        _rotor(1.5, rotor_solidity, 0.5, "rotor 3"),
    )


#: Row indices of :func:`kaji_okazaki_pair`: the upstream "rotor" (the wake
#: source), the downstream "stator" (the row that radiates the noise of Fig. 2).
PAIR_ROTOR, PAIR_STATOR = 0, 1


def kaji_okazaki_pair(mach: float, gap: float) -> RowSystem:
    r"""Two rigid flat-plate rows of Kaji & Okazaki, as used for Fig. 2.

    Upstream "rotor" at stagger +30 deg, downstream "stator" at -30 deg with
    :math:`U = 0`; solidity 1, chord 1, both at relative Mach ``mach``. The rotor
    blade Mach number :math:`U_1/a = -2M\sin 30^\circ` makes the absolute
    tangential flows agree (both :math:`-M\sin 30^\circ`). Fig. 2 uses reduced
    frequency :math:`\pi`; that is an input of the wave analysis, not of the
    geometry. Structural parameters are the defaults (the rows are rigid).

    Parameters
    ----------
    mach : float
        Relative inlet Mach number of both rows, [-], 0 < mach < 1.
    gap : float
        Axial gap between rotor trailing edge and stator leading edge, [chord], >= 0.

    Returns
    -------
    RowSystem
        Rotor leading edge at 0, stator leading edge at ``cos 30 deg + gap``.

    Examples
    --------
    >>> kaji_okazaki_pair(0.5, 0.5)[PAIR_STATOR].name
    'stator'
    """
    mach = _checks.in_open_interval("mach", mach, 0.0, 1.0)
    gap = _checks.nonnegative("gap", gap)
    sin30 = math.sin(math.radians(30.0))
    rotor = BladeRow(chord=1.0, solidity=1.0, stagger_deg=30.0, mach=mach,
                     blade_mach=-2.0 * mach * sin30, le_x=0.0, name="rotor")
    stator = BladeRow(chord=1.0, solidity=1.0, stagger_deg=-30.0, mach=mach, blade_mach=0.0,
                      le_x=rotor.te_x + gap, name="stator")
    return RowSystem.of(rotor, stator)
