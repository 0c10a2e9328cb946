r"""Draw a row system to scale: blades at their true axial stations and stagger.

:func:`draw_system` draws any :class:`~rowcouple.flow.rows.RowSystem` in the (x, y)
plane of :mod:`rowcouple.flow.rows` (x axial and downstream, y tangential, lengths in
:math:`c_\mathrm{ref}`), with equal scales on both axes so a stagger angle looks
like itself:

* a few blades of every row: blade n of row l is the segment from its leading
  edge :math:`(x_l, y_l + n s_l + U_l t)` to its trailing edge
  :math:`(x_l + c_l\cos\xi_l,\ y_l + n s_l + U_l t + c_l\sin\xi_l)` (the clocking
  :math:`y_l` and the frame motion are optional; seen from row f's frame the
  speed is :math:`U_l - U_f`);
* each row's frame velocity :math:`U_l` as an arrow along y (none for a row at
  rest), and the absolute mean flow as an arrow upstream;
* every axial gap dimensioned between the trailing edge of one row and the
  leading edge of the next, with its value (``system.gaps``).

:func:`blade_segments` returns the segments alone; :mod:`rowcouple.pictures.wavefield`
draws them over the wave field.

Every artist carries a ``gid`` (``"blade-l-n"``, ``"frame-velocity-l"``,
``"gap-k"``, ``"gap-label-k"``, ``"mean-flow"``) so a test or a reader can find it.
"""

from __future__ import annotations

import math

import numpy as np

from rowcouple.flow.rows import RowSystem
from .palette import row_colours

__all__ = ["blade_segments", "draw_blades", "label_rows", "draw_system", "frame_speed", "ROW_COLOURS", "GEOMETRY_COLUMNS",
           "geometry_table", "system_from_table", "gallery_data", "gallery_draw"]

#: Colours by list position, kept for code written before 0.2; the pictures colour a
#: row by its role (:func:`rowcouple.pictures.palette.row_colours`).
ROW_COLOURS = ("tab:green", "tab:red", "tab:purple", "tab:brown", "tab:olive")


def _system(system):
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    return system


def frame_speed(system, frame="absolute") -> float:
    """Speed :math:`U_f` of the observer's frame along +y, [a]: 0 or row f's ``blade_mach``.

    Parameters
    ----------
    system : RowSystem
    frame : "absolute" or int
        The absolute frame, or the frame of row ``frame``.
    """
    if isinstance(frame, str):
        if frame != "absolute":
            raise ValueError(f"frame must be 'absolute' or a row index 0..{len(system) - 1}, got {frame!r}")
        return 0.0
    try:
        f = int(frame)
    except (TypeError, ValueError):
        raise ValueError(f"frame must be 'absolute' or a row index 0..{len(system) - 1}, got {frame!r}") from None
    if f != frame or not 0 <= f < len(system):
        raise ValueError(f"frame must be 'absolute' or a row index 0..{len(system) - 1}, got {frame!r}")
    return float(system[f].blade_mach)


def blade_segments(system, y_range, t=0.0, frame="absolute", tangential_offsets=None):
    r"""Leading- and trailing-edge points of every blade that starts inside ``y_range``.

    Parameters
    ----------
    system : RowSystem
    y_range : (float, float)
        Tangential window, [c_ref]; blade n of row l is kept when its leading edge
        lies in it.
    t : float
        Time, [c_ref/a]; blades move at :math:`U_l - U_f`.
    frame : "absolute" or int
        Observer's frame (:func:`frame_speed`).
    tangential_offsets : sequence of float, optional
        :math:`y_l` of each row's reference blade at t = 0, [c_ref] (default 0).

    Returns
    -------
    list of (l, n, (x0, y0), (x1, y1))
    """
    system = _system(system)
    lo, hi = sorted(float(v) for v in y_range)
    uf = frame_speed(system, frame)
    y0s = np.zeros(len(system)) if tangential_offsets is None else np.asarray(tangential_offsets, float)
    out = []
    for l, row in enumerate(system):
        s = row.spacing
        base = y0s[l] + (row.blade_mach - uf) * float(t)
        for n in range(int(math.floor((lo - base) / s)), int(math.ceil((hi - base) / s)) + 1):
            y = base + n * s
            if lo - 1e-12 <= y <= hi + 1e-12:
                out.append((l, n, (row.le_x, y),
                            (row.te_x, y + row.chord * math.sin(row.stagger))))
    return out


def draw_blades(ax, system, y_range, t=0.0, frame="absolute", tangential_offsets=None, lw=2.2,
                colours=None):
    """Draw the blades of :func:`blade_segments` on ``ax``; returns the line artists.

    ``colours``: one per row (default: by role, :func:`rowcouple.pictures.palette.row_colours`).
    """
    colours = row_colours(_system(system)) if colours is None else colours
    lines = []
    for l, n, (x0, y0), (x1, y1) in blade_segments(system, y_range, t, frame, tangential_offsets):
        line, = ax.plot([x0, x1], [y0, y1], color=colours[l % len(colours)], lw=lw,
                        solid_capstyle="round", gid=f"blade-{l}-{n}")
        lines.append(line)
    return lines


def label_rows(ax, system, fontsize=9):
    """Write each row's name over its blades, at the top of ``ax``, in its role's colour.

    The name is :attr:`~rowcouple.flow.rows.BladeRow.name` (``"row l"`` if empty); the
    colour :func:`rowcouple.pictures.palette.row_colours`. Rows outside the x limits
    are skipped. Returns the text artists (``gid`` ``"row-label-l"``).
    """
    system = _system(system)
    colours, (x0, x1), out = row_colours(system), ax.get_xlim(), []
    for l, row in enumerate(system):
        xm = 0.5 * (row.le_x + row.te_x)
        if x0 <= xm <= x1:
            out.append(ax.text(xm, 0.97, row.name or f"row {l}", transform=ax.get_xaxis_transform(), ha="center",
                               va="top", fontsize=fontsize, color=colours[l], fontweight="bold",
                               gid=f"row-label-{l}", bbox=dict(boxstyle="round,pad=0.2", fc="white",
                                                              ec=colours[l], lw=0.8, alpha=0.9)))
    return out


def draw_system(system, ax=None, n_blades=3, t=0.0, frame="absolute", tangential_offsets=None,
                velocities=True, gaps=True, title=None, fontsize=9):
    r"""Draw a row system to scale (blades, frame velocities, dimensioned gaps).

    Parameters
    ----------
    system : RowSystem
        Rows, upstream first.
    ax : matplotlib.axes.Axes, optional
        Drawn on a new figure if None.
    n_blades : int
        Blades drawn per row (the tallest row pitch sets the window, so rows of
        smaller pitch show a few more), >= 1.
    t, frame, tangential_offsets
        As in :func:`blade_segments`.
    velocities : bool
        Draw the frame velocity :math:`U_l` of each moving row (an arrow along y
        from the row's mid-chord, length :math:`U_l` chords per unit Mach) and
        the absolute mean flow upstream.
    gaps : bool
        Dimension every axial gap, labelled ``"0.10 c"`` from ``system.gaps``.
    title : str, optional
    fontsize : float
        Size of the annotations, [pt].

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from rowcouple.flow.configurations import configuration_I
    >>> ax = draw_system(configuration_I())
    >>> sorted(t.get_text() for t in ax.texts if (t.get_gid() or "").startswith("gap-label"))
    ['0.10 c', '0.90 c']
    """
    system = _system(system)
    n_blades = int(n_blades)
    if n_blades < 1:
        raise ValueError(f"n_blades must be >= 1, got {n_blades}")
    if ax is None:
        import matplotlib.pyplot as plt

        x_span = system[-1].te_x - system[0].le_x
        _, ax = plt.subplots(figsize=(min(12.0, 3.0 + 1.6 * x_span), 4.6))
    pitch = max(r.spacing for r in system)
    y_hi = (n_blades - 1) * pitch + 1e-9
    draw_blades(ax, system, (0.0, y_hi), t, frame, tangential_offsets)
    y_top = y_hi + max(max(r.chord * math.sin(r.stagger), 0.0) for r in system)
    y_bot = min(min(r.chord * math.sin(r.stagger), 0.0) for r in system)
    uf = frame_speed(system, frame)
    speeds = [row.blade_mach - uf for row in system]
    up = max([u for u in speeds if u > 1e-12] + [0.0]) if velocities else 0.0
    down = min([u for u in speeds if u < -1e-12] + [0.0]) if velocities else 0.0
    y_label = y_top + 0.25 + up
    colours = row_colours(system)
    for l, row in enumerate(system):
        colour = colours[l]
        xm = 0.5 * (row.le_x + row.te_x)
        name = row.name or f"row {l}"
        ax.text(xm, y_label, name, ha="center", va="bottom", fontsize=fontsize, color=colour,
                gid=f"row-label-{l}")
        u = speeds[l]
        if velocities and abs(u) > 1e-12:
            start = y_top + 0.15 if u > 0 else y_bot - 0.15
            ax.annotate("", xy=(xm, start + u), xytext=(xm, start),
                        arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.6), gid=f"frame-velocity-{l}")
            ax.text(xm + 0.06, start + 0.5 * u, f"U = {u:+.3f} a", ha="left", va="center",
                    fontsize=fontsize, color=colour)
    x0 = system[0].le_x
    x_lo, x_hi = x0 - 0.3, system[-1].te_x + 0.3
    if velocities and abs(speeds[-1]) > 1e-12:       # room for the last row's "U = ..." text
        last = system[-1]
        x_hi = max(x_hi, 0.5 * (last.le_x + last.te_x) + 1.1)
    if velocities:
        mx, my = system.mach_axial, system.mach_tangential_absolute - uf
        xs, ys = x0 - 0.5 - max(mx, 0.0), 0.5 * y_hi
        ax.annotate("", xy=(xs + mx, ys + my), xytext=(xs, ys),
                    arrowprops=dict(arrowstyle="-|>", color="0.3", lw=1.6), gid="mean-flow")
        ax.text(xs, max(ys, ys + my) + 0.12, f"flow M =\n({mx:.2f}, {my:+.2f})", ha="left", va="bottom",
                fontsize=fontsize, color="0.3")
        x_lo = xs - 0.2
    y_dim = y_bot - 0.2 + (down - 0.25 if down < 0 else 0.0)
    if gaps:
        for k, g in enumerate(system.gaps):
            a, b = system[k].te_x, system[k + 1].le_x
            ax.annotate("", xy=(b, y_dim), xytext=(a, y_dim),
                        arrowprops=dict(arrowstyle="<|-|>", color="k", lw=0.9, shrinkA=0, shrinkB=0),
                        gid=f"gap-{k}")
            for xe in (a, b):
                ax.plot([xe, xe], [y_dim - 0.08, y_bot], color="0.5", lw=0.6, ls=":")
            ax.text(0.5 * (a + b), y_dim - 0.1, f"{abs(g):.2f} c" if abs(g) < 5e-13 else f"{g:.2f} c",
                    ha="center", va="top", fontsize=fontsize, gid=f"gap-label-{k}")
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(y_dim - 0.45, y_label + 0.35)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("axial x / c")
    ax.set_ylabel("tangential y / c")
    ax.tick_params(labelsize=fontsize)
    where = "absolute frame" if frame == "absolute" else f"frame of {system[int(frame)].name or f'row {frame}'}"
    ax.set_title(title if title is not None else f"{len(system)} rows to scale ({where})", fontsize=fontsize + 1)
    return ax


# ------------------------------------------------------------------ gallery
#: Columns of :func:`geometry_table`: one row per blade row and configuration.
GEOMETRY_COLUMNS = ("configuration", "row", "name", "chord", "solidity", "stagger_deg", "mach", "blade_mach",
                    "le_x", "te_x", "gap_after")


def geometry_table(systems) -> dict:
    """The rows of ``{label: RowSystem}`` as a table (:data:`GEOMETRY_COLUMNS`).

    ``gap_after`` is ``system.gaps`` (NaN behind the last row).
    """
    rows = []
    for label, system in systems.items():
        gaps = list(system.gaps) + [float("nan")]
        for l, r in enumerate(system):
            rows.append((label, l, r.name, r.chord, r.solidity, r.stagger_deg, r.mach, r.blade_mach, r.le_x,
                         r.te_x, gaps[l]))
    cols = list(zip(*rows))
    out = {}
    for c, v in zip(GEOMETRY_COLUMNS, cols):
        out[c] = np.array(v, dtype=object if c in ("configuration", "name") else float)
    out["row"] = out["row"].astype(int)
    return out


def system_from_table(table, configuration) -> RowSystem:
    """The :class:`RowSystem` of one configuration of :func:`geometry_table`."""
    from rowcouple.flow.rows import BladeRow

    sel = np.flatnonzero(np.asarray(table["configuration"]).astype(str) == str(configuration))
    if not sel.size:
        raise ValueError(f"configuration {configuration!r} is not in the table")
    sel = sel[np.argsort(np.asarray(table["row"])[sel])]
    return RowSystem(tuple(BladeRow(chord=float(table["chord"][i]), solidity=float(table["solidity"][i]),
                                    stagger_deg=float(table["stagger_deg"][i]), mach=float(table["mach"][i]),
                                    blade_mach=float(table["blade_mach"][i]), le_x=float(table["le_x"][i]),
                                    name=str(table["name"][i])) for i in sel))


def gallery_data() -> dict:
    """Geometry table of configurations I and II (the gallery's "rows to scale")."""
    from rowcouple.flow.configurations import configuration_I, configuration_II

    return geometry_table({"I": configuration_I(), "II": configuration_II()})


def gallery_draw(table, fig=None):
    """Both configurations to scale, side by side, from :func:`gallery_data`'s table. Returns the figure."""
    if fig is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(12.0, 4.8), constrained_layout=True)
    labels = list(dict.fromkeys(np.asarray(table["configuration"]).astype(str).tolist()))
    axs = fig.subplots(1, len(labels), squeeze=False)[0]
    for ax, label in zip(axs, labels):
        draw_system(system_from_table(table, label), ax, title=f"Configuration {label} to scale")
    return fig
