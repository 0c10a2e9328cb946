r"""The wave field of a solved row system: pressure and vorticity between the rows.

A :class:`~rowcouple.coupling.system.CoupledSystem` holds every wave of one tangential
wavenumber m as a global amplitude; this module turns those amplitudes back into
the field they describe, on any (x, y) grid and at any time, seen from the
absolute frame or from any row's frame, and draws it (static figure and an
animation over one period embedded as HTML/JavaScript).

Derivation from the global amplitudes of :mod:`rowcouple.coupling.system`
--------------------------------------------------------------------------
With a = ρ = 1 and the global origin x = y = t = 0 of the absolute frame, the
three waves of one m are

.. math::
    \frac{p}{\rho a^2} = A^\pm e^{i(\omega_a t + k^\pm x + m y)}, \qquad
    \frac{\mathbf u}{a} = G\,\hat e_\perp e^{i(\omega_a t + k_v x + m y)},\quad
    \hat e_\perp = \frac{(-m, k_v)}{\kappa},\ \kappa = |(k_v, m)| .

The vorticity wave carries no pressure; its vorticity is
:math:`\omega_z = \partial_x u_y - \partial_y u_x = i\kappa G e^{i(\ldots)}` (in
:math:`a/c_\mathrm{ref}`). So in every region between rows the pressure is the
sum of the two acoustic waves present there and the vorticity that of the one
vorticity wave. Which amplitudes are present follows from what the coupled
system calls incoming (``cs.incoming[l, w, source]``, w = 0, 1, 2 for
:math:`A^+, A^-, G`):

* **upstream of row 0**: only the upstream-running :math:`A^-` that leaves the
  system, ``cs.leaving_upstream[source]`` (nothing enters from outside);
* **gap after row l** (between rows l and l + 1): :math:`A^+` and G are what
  row l + 1 receives from upstream, ``incoming[l + 1, 0]`` and
  ``incoming[l + 1, 2]``; :math:`A^-` is what row l receives from downstream,
  ``incoming[l, 1]``;
* **downstream of the last row**: :math:`A^+` and G of
  ``cs.leaving_downstream[:, source]``;
* **inside a row's axial extent** :math:`[x_l, x_l + c_l\cos\xi_l]` the field is
  not a sum of these plane waves (the blades' own near field and the wake
  sheets are there); it is left blank (NaN).

A ``source`` is a combination of the system's excitations: the columns are the
torsion of rows 0..n-1 (unit amplitude about the elastic axis, in each row's own
frame, phase nβ_l on blade n) and then unit gust upwash on rows 0..n-1 (only what
the rows scatter: the imposed gust itself has another wavenumber in the paper's
uses and is not part of the field, :class:`~rowcouple.coupling.system.CoupledSystem`).
A DC mode shape (one entry per row) weights the torsion columns.

Because the amplitudes carry one phase origin, no gap needs a transfer factor:
the field in a gap is the same formula at any x. A cut-off wave (kept with
``couple(..., include_decaying=True)``) has a complex axial wavenumber and the
same formula makes it decay away from the row that sent it.

The frame of a row (Eq. (10) made visible)
------------------------------------------
Row f's frame moves at :math:`U_f` along +y: a point fixed in it has
:math:`y = y' + U_f t`. The same wave reads

.. math:: e^{i(\omega_a t + k x + m y)} = e^{i(\omega_f t + k x + m y')},\qquad
          \omega_f = \omega_a + m U_f ,

so one wave has a different frequency in each frame, and between two rows
:math:`\omega_l - \omega_j = m(U_l - U_j)`, Eq. (10)
(:func:`rowcouple.flow.kinematics.row_frequency`). :meth:`WaveField.pressure` takes
``frame``: ``"absolute"`` or a row index; the grid's y is then that frame's
:math:`y'` and blades of row l move at :math:`U_l - U_f`. An animation spans one
period :math:`2\pi/|\omega_f|` of the chosen frame. In the absolute frame of
configuration I (stators at rest) the stators' frame is the absolute one.

Checks (``tests/test_wavefield.py``)
-------------------------------------
The field satisfies the convected wave equation
:math:`(\partial_t + \mathbf M\cdot\nabla)^2 p = \nabla^2 p` and the vorticity
the convection equation :math:`(\partial_t + \mathbf M\cdot\nabla)\omega_z = 0`
at points of every gap (finite differences, absolute and row frames with their
own mean flow); the :math:`A^+` a row sends downstream (its scattering applied
to what it receives) is the :math:`A^+` the field holds in the gap behind it;
the frequency read from the field in a row's frame is Eq. (10); and the field's
pressure and upwash at each row's reference point, in that row's own
normalisation, times its isolated coefficients give back the coupled moment.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import schematic
from rowcouple.coupling.system import CoupledSystem, couple
from rowcouple.flow.rows import RowSystem

__all__ = [
    "WaveField",
    "wave_field",
    "field_grid",
    "draw_field",
    "plot_field",
    "animate_field",
    "field_animation_html",
    "QUANTITIES",
    "FIELD_COLUMNS",
    "field_table",
    "field_from_table",
    "gallery_data",
    "gallery_draw",
]

#: What :func:`draw_field` can draw: acoustic pressure :math:`p/\rho a^2` (both
#: acoustic waves), either acoustic wave alone, or the vorticity wave's
#: :math:`\omega_z c_\mathrm{ref}/a`.
QUANTITIES = ("pressure", "A+", "A-", "vorticity")
_WAVES = {"pressure": (0, 1), "A+": (0,), "A-": (1,)}


def _scalar(x):
    return complex(np.ravel(x)[0])


@dataclass(frozen=True)
class WaveField:
    r"""The waves of one solved system and one source combination.

    Attributes
    ----------
    system : RowSystem
    coupled : CoupledSystem or None
        None for a field rebuilt from its table (:func:`field_from_table`).
    weights : (2n,) complex or None
        Source combination (torsion of rows 0..n-1, gusts on rows 0..n-1).
    m : float
        Tangential wavenumber, [1/c_ref].
    k : (3,) complex
        Axial wavenumbers of :math:`A^+, A^-, G`, [1/c_ref].
    omega_abs : float
        Absolute frequency :math:`\omega_a`, [a/c_ref].
    edges : (2n,) float
        Leading and trailing edges ``x_0, x_0', x_1, x_1', ...`` of the rows.
    amplitudes : (n + 1, 3) complex
        :math:`(A^+, A^-, G)` of the regions upstream of row 0, in the gaps, and
        downstream of the last row (zero where a wave is absent).
    cut_on : bool
        Whether the acoustic waves propagate (otherwise they decay, if kept).
    """

    system: RowSystem
    coupled: CoupledSystem | None
    weights: np.ndarray | None
    m: float
    k: np.ndarray
    omega_abs: float
    edges: np.ndarray
    amplitudes: np.ndarray
    cut_on: bool

    # ------------------------------------------------------------------ frames
    def frame_speed(self, frame="absolute") -> float:
        """:math:`U_f` of the frame, [a] (0 for the absolute frame)."""
        return schematic.frame_speed(self.system, frame)

    def frequency(self, frame="absolute") -> float:
        r"""Frequency of the field in ``frame``, :math:`\omega_a + m U_f`, [a/c_ref]."""
        return float(self.omega_abs + self.m * self.frame_speed(frame))

    def period(self, frame="absolute") -> float:
        r"""One period :math:`2\pi/|\omega_f|` in ``frame``, [c_ref/a] (inf if steady there)."""
        w = abs(self.frequency(frame))
        return math.inf if w < 1e-14 else 2.0 * math.pi / w

    def mean_flow(self, frame="absolute"):
        """(M_x, M_y) of the uniform stream seen in ``frame``, [-]."""
        return self.system.mach_axial, self.system.mach_tangential_absolute - self.frame_speed(frame)

    # ------------------------------------------------------------------ regions
    def region(self, x):
        """Region index of each x: 0 upstream, l + 1 behind row l; -1 inside a row."""
        x = np.asarray(x, float)
        idx = np.searchsorted(self.edges, x, side="right")    # edges at or left of x, 0 .. 2n
        # a point exactly on a leading edge belongs to the gap in front (its plane waves reach it)
        inside = (idx % 2 == 1) & ~np.isin(x, self.edges[0::2])
        return np.where(inside, -1, idx // 2)

    def _amps(self, x):
        reg = self.region(x)
        amps = self.amplitudes[np.clip(reg, 0, None)]
        return np.where((reg >= 0)[..., None], amps, np.nan)

    def _phase(self, x, y, t, frame, w):
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        y_abs = y + self.frame_speed(frame) * np.asarray(t, float)
        return np.exp(1j * (self.omega_abs * np.asarray(t, float) + self.k[w] * x + self.m * y_abs))

    # ------------------------------------------------------------------ fields
    def complex_pressure(self, x, y, t=0.0, frame="absolute", waves=(0, 1)):
        r"""Complex :math:`p/\rho a^2` at (x, y) of ``frame`` and time t (NaN inside rows).

        ``waves`` picks the acoustic waves: (0,) for :math:`A^+`, (1,) for
        :math:`A^-`, (0, 1) both. The physical pressure is the real part.
        """
        amps = self._amps(x)
        out = 0j
        for w in waves:
            if w not in (0, 1):
                raise ValueError(f"waves must contain 0 (A+) and/or 1 (A-), got {waves!r}")
            out = out + amps[..., w] * self._phase(x, y, t, frame, w)
        return np.broadcast_to(out, np.broadcast(np.asarray(x), np.asarray(y)).shape) * 1

    def complex_vorticity(self, x, y, t=0.0, frame="absolute"):
        r"""Complex :math:`\omega_z c_\mathrm{ref}/a` of the vorticity wave, :math:`i\kappa G e^{i\ldots}`."""
        kappa = math.hypot(self.k[2].real, self.m)
        return 1j * kappa * self._amps(x)[..., 2] * self._phase(x, y, t, frame, 2)

    def complex_velocity(self, x, y, t=0.0, frame="absolute"):
        r"""Complex :math:`(u_x, u_y)/a` of the vorticity wave, :math:`G\hat e_\perp e^{i\ldots}`."""
        kappa = math.hypot(self.k[2].real, self.m)
        g = self._amps(x)[..., 2] * self._phase(x, y, t, frame, 2)
        return np.stack([-self.m / kappa * g, self.k[2] / kappa * g])

    def value(self, quantity, x, y, t=0.0, frame="absolute"):
        """Real field of one of :data:`QUANTITIES` (what is drawn)."""
        if quantity == "vorticity":
            return np.real(self.complex_vorticity(x, y, t, frame))
        if quantity not in _WAVES:
            raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")
        return np.real(self.complex_pressure(x, y, t, frame, _WAVES[quantity]))

    def pressure(self, x, y, t=0.0, frame="absolute"):
        r"""Real :math:`p/\rho a^2` of both acoustic waves."""
        return self.value("pressure", x, y, t, frame)

    def row_outgoing(self, l):
        r"""Waves :math:`(A^+, A^-, G)` that row l sends out, from its own scattering.

        Row l's scattering matrix applied to what it receives plus what its own
        motion or gust sends (:class:`~rowcouple.coupling.system.RowScattering`): an
        independent route to the amplitudes the field uses in the neighbouring
        regions.
        """
        cs, n = self.coupled, len(self.system)
        rs = cs.rows[l]
        return (rs.scatter @ (cs.incoming[l] @ self.weights) + rs.motion * self.weights[l]
                + rs.gust * self.weights[n + l])


def _weights(source, n):
    if isinstance(source, (int, np.integer)):
        if not 0 <= source < 2 * n:
            raise ValueError(f"source must be a column 0..{2 * n - 1} (torsion of rows 0..{n - 1}, then gusts), "
                             f"got {source}")
        w = np.zeros(2 * n, complex)
        w[source] = 1.0
        return w
    w = np.asarray(source, complex).ravel()
    if w.size == n:
        return np.concatenate([w, np.zeros(n, complex)])
    if w.size == 2 * n:
        return w
    raise ValueError(f"source must be a column index, {n} torsion amplitudes (a mode shape) or {2 * n} "
                     f"weights, got {w.size} values")


def wave_field(system, coupled=None, source=None, **couple_args) -> WaveField:
    r"""The wave field of a coupled system for one source combination.

    Parameters
    ----------
    system : RowSystem
        The rows the coupled system was solved for.
    coupled : CoupledSystem, optional
        ``couple(system, ...)``; if None it is solved here from ``couple_args``
        (``j``, ``reduced_frequency``, ``ibpa_deg`` or ``m``, ``include_decaying``).
    source : int or array, optional
        Column index (torsion of row k < n, gust on row k - n), a mode shape of n
        torsion amplitudes (e.g. a DC eigenvector) or 2n weights. Default: torsion
        of the reference row ``coupled.kinematics.reference_row``.

    Returns
    -------
    WaveField

    Examples
    --------
    >>> from rowcouple.flow.configurations import configuration_I
    >>> f = wave_field(configuration_I(), j=1, reduced_frequency=1.0, ibpa_deg=90.0)
    >>> f.region([-2.0, -0.5, 0.05, 1.0, 3.0]).tolist()
    [0, -1, 1, 2, 3]
    """
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    if coupled is None:
        coupled = couple(system, **couple_args)
    elif couple_args:
        raise ValueError("give either a solved coupled system or the arguments of couple(), not both")
    n = len(system)
    if getattr(coupled, "n_waves", 1) != 1:
        raise ValueError(f"the field is drawn for one kept wave (couple with modes=None); this coupled "
                         f"system keeps {coupled.n_waves} waves")
    if coupled.incoming.shape[0] != n:
        raise ValueError(f"the coupled system has {coupled.incoming.shape[0]} rows, the system {n}")
    kin = coupled.kinematics
    w = _weights(kin.reference_row if source is None else source, n)
    inc = coupled.incoming @ w                                   # (n, 3)
    amps = np.zeros((n + 1, 3), complex)
    amps[0, 1] = coupled.leaving_upstream @ w
    for l in range(n - 1):
        amps[l + 1] = (inc[l + 1, 0], inc[l, 1], inc[l + 1, 2])
    down = coupled.leaving_downstream @ w
    amps[n] = (down[0], 0.0, down[1])
    edges = np.ravel([(r.le_x, r.te_x) for r in system])
    k = np.array([_scalar(kin.k_down), _scalar(kin.k_up), _scalar(kin.k_vort)])
    return WaveField(system, coupled, w, float(np.ravel(kin.m)[0]), k, float(np.real(_scalar(kin.omega_abs))),
                     edges, amps, bool(np.all(kin.cut_on)))


def field_grid(field, x_range=None, y_range=None, nx=240, ny=None, n_pitches=3.0):
    """A regular (x, y) grid over the rows: a chord up- and downstream, ``n_pitches`` pitches.

    Returns ``(x, y)`` 1-D arrays [c_ref]; y spans ``n_pitches`` of the largest row
    pitch unless ``y_range`` is given.
    """
    sys_ = field.system
    if x_range is None:
        x_range = (sys_[0].le_x - 1.0, sys_[-1].te_x + 1.0)
    if y_range is None:
        y_range = (0.0, n_pitches * max(r.spacing for r in sys_))
    x0, x1 = (float(v) for v in x_range)
    y0, y1 = (float(v) for v in y_range)
    if ny is None:
        ny = max(20, int(round(nx * (y1 - y0) / (x1 - x0))))
    return np.linspace(x0, x1, int(nx)), np.linspace(y0, y1, int(ny))


def _scale(field, quantity, x, y):
    X, Y = np.meshgrid(x, y)
    if quantity == "vorticity":
        v = field.complex_vorticity(X, Y)
    else:
        v = field.complex_pressure(X, Y, waves=_WAVES.get(quantity, (0, 1)))
    a = np.abs(v)
    top = np.nanmax(a) if np.any(np.isfinite(a)) else 0.0
    return float(top) if top > 0 else 1.0


_LABELS = {"pressure": r"$p/\rho a^2$ ($A^+ + A^-$)", "A+": r"$p/\rho a^2$ of $A^+$",
           "A-": r"$p/\rho a^2$ of $A^-$", "vorticity": r"vorticity $\omega_z c/a$ ($G$)"}


def _frame_name(field, frame):
    if frame == "absolute":
        return "absolute frame"
    row = field.system[int(frame)]
    return f"frame of {row.name or f'row {frame}'}"


def draw_field(field, quantity="pressure", ax=None, t=0.0, frame="absolute", grid=None, vmax=None,
               colorbar=True, blades=True, title=None, fontsize=9, row_labels=True):
    r"""Draw one quantity of the field at time t in ``frame`` (rows blank, blades on top).

    Parameters
    ----------
    field : WaveField
    quantity : {"pressure", "A+", "A-", "vorticity"}
    ax : matplotlib.axes.Axes, optional
    t : float
        Time, [c_ref/a].
    frame : "absolute" or int
    grid : (x, y), optional
        From :func:`field_grid` (default grid if None).
    vmax : float, optional
        Colour limit (default: the largest amplitude on the grid, so frames of an
        animation share it).
    colorbar, blades : bool
    title : str, optional
    row_labels : bool
        Name each row at the top of the axes (:func:`rowcouple.pictures.schematic.label_rows`).

    Returns
    -------
    matplotlib.axes.Axes
        The image is ``ax.images[0]`` (NaN inside the rows).
    """
    if quantity not in QUANTITIES:
        raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(8.0, 3.6))
    x, y = field_grid(field) if grid is None else grid
    X, Y = np.meshgrid(x, y)
    v = field.value(quantity, X, Y, t, frame)
    vmax = _scale(field, quantity, x, y) if vmax is None else float(vmax)
    import matplotlib

    cmap = matplotlib.colormaps["RdBu_r"].with_extremes(bad="white")
    im = ax.imshow(np.ma.masked_invalid(v), origin="lower", extent=(x[0], x[-1], y[0], y[-1]),
                   cmap=cmap, vmin=-vmax, vmax=vmax, interpolation="bilinear", aspect="equal")
    if blades:
        schematic.draw_blades(ax, field.system, (y[0] - 3.0, y[-1]), t, frame, lw=1.8)
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(y[0], y[-1])
    if row_labels:
        schematic.label_rows(ax, field.system, fontsize)
    ax.set_xlabel("axial x / c", fontsize=fontsize)
    ax.set_ylabel("y / c" if frame == "absolute" else "y' / c", fontsize=fontsize)
    ax.tick_params(labelsize=fontsize)
    if colorbar:
        cb = ax.figure.colorbar(im, ax=ax, shrink=0.9, pad=0.02)
        cb.set_label(_LABELS[quantity], fontsize=fontsize)
        cb.ax.tick_params(labelsize=fontsize - 1)
    if title is None:
        title = f"{_LABELS[quantity]}, {_frame_name(field, frame)}, t = {t:.3f} c/a"
    ax.set_title(title, fontsize=fontsize)
    return ax


def _case(field):
    if field.coupled is None:
        return f"m = {field.m:.3f}/c, $\\omega_a$ = {field.omega_abs:.3f} a/c"
    kin = field.coupled.kinematics
    j = kin.reference_row
    beta = float(np.ravel(kin.ibpa_deg[j])[0])
    waves = "cut on" if field.cut_on else (
        "cut off, decaying" if np.any(field.amplitudes[:, :2]) else "cut off, dropped")
    name = field.system[j].name or f"row {j}"
    return (f"m = {field.m:.3f}/c ($\\beta$ = {beta:.1f} deg on the {name}), "
            f"$\\omega_a$ = {field.omega_abs:.3f} a/c; acoustic waves {waves}")


def plot_field(field, t=0.0, frame="absolute", quantities=("pressure", "vorticity"), grid=None, fig=None,
               fontsize=9):
    """Static figure: one panel per quantity (default pressure and vorticity), stacked.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if fig is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(8.5, 3.1 * len(quantities) + 0.4), constrained_layout=True)
    axs = fig.subplots(len(quantities), 1, squeeze=False)[:, 0]
    grid = field_grid(field) if grid is None else grid
    for ax, q in zip(axs, quantities):
        draw_field(field, q, ax, t, frame, grid, fontsize=fontsize,
                   title=f"{_LABELS[q]}, {_frame_name(field, frame)}, "
                         f"$\\omega$ = {field.frequency(frame):+.3f} a/c, t = {t:.2f} c/a")
    fig.suptitle(_case(field), fontsize=fontsize + 1)
    return fig


def animate_field(field, frame="absolute", quantities=("pressure", "vorticity"), n_frames=24, grid=None,
                  figsize=None, dpi=72, fontsize=7):
    r"""An animation over one period of ``frame`` (:class:`matplotlib.animation.FuncAnimation`).

    The colour scale is fixed over the period; the blades of other rows move at
    :math:`U_l - U_f`. The figure is made without pyplot (it never shows on its
    own); embed it with :func:`field_animation_html`.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Its figure is ``anim._fig``; ``anim.times`` holds the frame times.
    """
    from matplotlib.animation import FuncAnimation
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    n_frames = int(n_frames)
    if not 2 <= n_frames <= 200:
        raise ValueError(f"n_frames must satisfy 2 <= n_frames <= 200, got {n_frames}")
    period = field.period(frame)
    if not math.isfinite(period):
        raise ValueError(f"the field is steady in the {_frame_name(field, frame)}: nothing to animate")
    grid = field_grid(field, nx=140) if grid is None else grid
    fig = Figure(figsize=figsize or (6.4, 2.3 * len(quantities) + 0.3), dpi=dpi, constrained_layout=True)
    FigureCanvasAgg(fig)
    axs = fig.subplots(len(quantities), 1, squeeze=False)[:, 0]
    scales = {q: _scale(field, q, *grid) for q in quantities}
    times = np.arange(n_frames) * period / n_frames

    def draw(i):
        for ax, q in zip(axs, quantities):
            for artist in list(ax.images) + list(ax.lines):
                artist.remove()
            draw_field(field, q, ax, times[i], frame, grid, vmax=scales[q], colorbar=not drawn,
                       fontsize=fontsize,
                       title=f"{_LABELS[q]}, {_frame_name(field, frame)}: t = {i}/{n_frames} of "
                             f"2$\\pi$/|$\\omega$| = {period:.2f} c/a")
        drawn.append(i)
        return []

    drawn = []
    fig.suptitle(_case(field), fontsize=fontsize)
    draw(0)
    # lay the figure out once, on the first frame, and keep it: the frames differ only in
    # their images and titles, and re-solving the layout for each would cost half its time
    fig.canvas.draw()
    fig.set_layout_engine("none")
    anim = FuncAnimation(fig, draw, frames=n_frames, interval=80, blit=False)
    anim.times = times
    return anim


def field_animation_html(field, frame="absolute", n_frames=24, **options) -> str:
    """The animation of :func:`animate_field` as self-contained HTML/JavaScript (``to_jshtml``).

    No ffmpeg: the frames are PNG images inside the HTML, playable in JupyterLab
    and nbviewer. Display with ``IPython.display.HTML(...)``.
    """
    import matplotlib

    anim = animate_field(field, frame=frame, n_frames=n_frames, **options)
    # JPEG frames: a third of the size of PNG for these smooth colour maps
    with matplotlib.rc_context({"animation.frame_format": "jpeg"}):
        return anim.to_jshtml(default_mode="loop")


# ------------------------------------------------------------------ gallery
#: Columns of :func:`field_table` (one row per region and wave).
FIELD_COLUMNS = ("region", "x_from", "x_to", "wave", "k_re", "k_im", "amplitude_re", "amplitude_im", "m",
                 "omega_abs")
_WAVE_NAMES = ("A+", "A-", "G")


def field_table(field) -> dict:
    """The field as a small table: every region's three amplitudes and the wavenumbers.

    Region 0 is upstream of row 0 (from -inf), region l + 1 the gap behind row l,
    region n downstream of the last row (to +inf); amplitudes are global
    (:mod:`rowcouple.coupling.system`). :func:`field_from_table` rebuilds the field.
    """
    n = len(field.system)
    lo = np.concatenate([[-np.inf], field.edges[1::2]])
    hi = np.concatenate([field.edges[0::2], [np.inf]])
    rows = [(r, lo[r], hi[r], _WAVE_NAMES[w], field.k[w].real, field.k[w].imag, field.amplitudes[r, w].real,
             field.amplitudes[r, w].imag, field.m, field.omega_abs) for r in range(n + 1) for w in range(3)]
    cols = list(zip(*rows))
    table = {c: np.array(v, dtype=object if c == "wave" else float) for c, v in zip(FIELD_COLUMNS, cols)}
    table["region"] = table["region"].astype(int)
    return table


def field_from_table(system, table) -> WaveField:
    """Rebuild a :class:`WaveField` (without its coupled system) from :func:`field_table`.

    Raises ValueError if the table's regions do not match ``system``'s rows.
    """
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    n = len(system)
    region = np.asarray(table["region"], int)
    wave = np.asarray(table["wave"]).astype(str)
    if sorted(set(region.tolist())) != list(range(n + 1)) or len(region) != 3 * (n + 1):
        raise ValueError(f"table must hold 3 waves in each of the {n + 1} regions of the system")
    edges = np.ravel([(r.le_x, r.te_x) for r in system])
    if not np.allclose(np.asarray(table["x_to"], float)[region < n][::3], edges[0::2][: n]):
        raise ValueError("table regions do not end at the system's leading edges")
    amps = np.zeros((n + 1, 3), complex)
    k = np.zeros(3, complex)
    for i in range(len(region)):
        w = _WAVE_NAMES.index(wave[i])
        amps[region[i], w] = complex(table["amplitude_re"][i], table["amplitude_im"][i])
        k[w] = complex(table["k_re"][i], table["k_im"][i])
    cut_on = bool(np.all(np.abs(k[:2].imag) == 0))
    return WaveField(system, None, None, float(table["m"][0]), k, float(table["omega_abs"][0]), edges, amps,
                     cut_on)


#: The gallery's case: configuration I, rotor torsion at beta_2 = 90 deg, Re(omega_bar_2) = 1.
GALLERY_CASE = dict(j=1, reduced_frequency=1.0, ibpa_deg=90.0)


def gallery_data(**couple_options) -> dict:
    """Table (:data:`FIELD_COLUMNS`) of the gallery's wave field: :data:`GALLERY_CASE`.

    ``couple_options`` go to :func:`rowcouple.coupling.system.couple` (e.g. ``reference_points``)."""
    from rowcouple.flow.configurations import configuration_I

    return field_table(wave_field(configuration_I(), **GALLERY_CASE, **couple_options))


def gallery_draw(table, fig=None):
    """Draw the gallery's wave field from its table (pressure and vorticity, absolute frame).

    The geometry is configuration I's; the waves are read from ``table``.
    Returns the figure.
    """
    from rowcouple.flow.configurations import configuration_I

    return plot_field(field_from_table(configuration_I(), table), frame="absolute", fig=fig)
