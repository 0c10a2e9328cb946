r"""The colours of every figure: one per row role, one per thing a figure marks.

A row's colour says what the row *is*, never where it sits in a list: every rotor
is drawn in :data:`ROLE_COLOURS` ``["rotor"]`` and every stator in ``["stator"]``,
in the rows to scale, the wave field, the DC root loci (Figs. 4 and 8), the mode
shapes of the linked explorer and the widgets. Where two rows share a role (the
two stators of configuration I, the two rotors of configuration II) their
position tells them apart: the upstream row is the dark shade of the role's
colour and the downstream row the light shade (:func:`row_colours`).

The other colours each mean one thing in every figure: :data:`UNSTABLE_COLOUR`
the unstable half-plane (and nothing else), :data:`PAPER_COLOUR` a value the
paper publishes (:mod:`rowcouple.pictures.published`).

A row's role is its motion: a row with a blade speed :math:`U_l \ne 0` is a rotor
(:attr:`rowcouple.flow.rows.BladeRow.blade_mach`); a row given by name only is a
rotor or a stator if its name says so.

Examples
--------
>>> from rowcouple.flow.configurations import configuration_I
>>> [row_role(r) for r in configuration_I()]
['stator', 'rotor', 'stator']
>>> c = row_colours(configuration_I())
>>> c[1] == ROLE_COLOURS["rotor"], c[0] != c[2]
(True, True)
>>> row_colours(["rotor 1", "stator", "rotor 3"])[1] == ROLE_COLOURS["stator"]
True
"""

from __future__ import annotations

__all__ = ["ROLE_COLOURS", "OTHER_ROW_COLOURS", "UNSTABLE_COLOUR", "PAPER_COLOUR", "row_role", "row_colours",
           "position_names"]

#: Colour of each row role (colour-blind safe pair, neither red nor pink: those mean "unstable").
ROLE_COLOURS = {"rotor": "#d95f02", "stator": "#1b9e77"}
#: Rows whose role is unknown (a name that says neither rotor nor stator), by position.
OTHER_ROW_COLOURS = ("0.2", "0.45", "0.65")
#: Fill of the unstable half-plane Re(i omega/omega_u) > 0: it means "unstable" only.
UNSTABLE_COLOUR = "#fbe3e3"
#: A value the paper publishes (lines, bands, rings).
PAPER_COLOUR = "tab:purple"

#: Shades of a role shared by several rows: mix with black (upstream) or white (downstream).
_DARK, _LIGHT = 0.35, 0.4


def row_role(row):
    """``"rotor"``, ``"stator"`` or None for a :class:`~rowcouple.flow.rows.BladeRow` or a row name.

    A row object is a rotor when its blade Mach number is not zero; a name is a
    rotor or a stator when it contains that word (any case).
    """
    if isinstance(row, str):
        name = row.lower()
        return "rotor" if "rotor" in name else "stator" if "stator" in name else None
    return "rotor" if abs(float(row.blade_mach)) > 1e-12 else "stator"


def _mix(colour, other, share):
    from matplotlib.colors import to_rgb

    a, b = to_rgb(colour), to_rgb(other)
    return tuple(round((1 - share) * x + share * y, 6) for x, y in zip(a, b))


def row_colours(rows) -> tuple:
    """One colour per row, upstream first: the role's colour, shaded by position.

    Parameters
    ----------
    rows : RowSystem or sequence of BladeRow or str
        The rows (or their names), upstream first.

    Returns
    -------
    tuple
        Matplotlib colours. A row alone in its role gets :data:`ROLE_COLOURS`
        exactly; of several rows of one role, the most upstream is darkened, the most
        downstream lightened, any between keep the role's colour.
    """
    roles = [row_role(r) for r in rows]
    out = []
    for k, role in enumerate(roles):
        if role is None:
            out.append(OTHER_ROW_COLOURS[k % len(OTHER_ROW_COLOURS)])
            continue
        same = [i for i, r in enumerate(roles) if r == role]
        base = ROLE_COLOURS[role]
        if len(same) == 1 or same[0] < k < same[-1]:
            out.append(base)
        elif k == same[0]:
            out.append(_mix(base, "black", _DARK))
        else:
            out.append(_mix(base, "white", _LIGHT))
    return tuple(out)


def position_names(rows) -> tuple:
    """Each row's role with its position where the role is shared: ``"stator (upstream)"``.

    Names for legends that say why two rows of one role differ in shade.
    """
    roles = [row_role(r) for r in rows]
    out = []
    for k, role in enumerate(roles):
        if role is None:
            out.append(rows[k] if isinstance(rows[k], str) else f"row {k}")
            continue
        same = [i for i, r in enumerate(roles) if r == role]
        where = "" if len(same) == 1 else (" (upstream)" if k == same[0] else
                                           " (downstream)" if k == same[-1] else " (middle)")
        out.append(role + where)
    return tuple(out)
