r"""The data of every figure of Buffum (1995), and the paper's claims against them.

One function per figure returns a ``dict`` of equal-length 1-d arrays whose keys
are the columns of that figure's CSV file (:mod:`rowcouple.paper.figures` writes them):

========  ======================================================  ==============
function  what                                                    columns
========  ======================================================  ==============
fig2      rotor-stator noise, :mod:`~rowcouple.response.noise`    relative_mach, gap_over_c, solution, amplitude
fig3      config. I rotor, NC and AC, beta every 15 deg           beta_deg, solution, re, im
fig4      config. I, all DC roots, cut-on beta of fig3            beta_deg, root, re, im, row
fig5      config. I, AC and the rotor-dominated DC roots          beta_deg, solution, re, im
fig6      least-stable root over beta vs delta/c                  delta_over_c, solution, re, im, beta_deg
fig7      config. II stator, NC and AC, beta every 5 deg          beta_deg, solution, re, im
fig8      config. II, all DC roots, cut-on beta of fig7           beta_deg, root, re, im, row
fig9      stator forced response over its isolated response       frequency_ratio, solution, response_ratio
fig10     peak stator response ratio vs gap, three solidities     rotor_solidity, gap_over_c, solution, peak_response_ratio
========  ======================================================  ==============

``re`` and ``im`` are the parts of the root :math:`i\omega/\omega_u` of Eq. (13)
of the row studied (the rotor, index 1, in configuration I; the stator, index 1,
in configuration II); ``re > 0`` is flutter. ``row`` is the 0-based index of the
row that dominates a DC root's mode shape (0 upstream row, 1 middle row, 2
downstream row); ``root`` numbers the DC roots of one beta, least stable first.

Choices made here (the paper does not state them):

* Real reduced frequency :math:`\lambda = 1` of the row studied (Figs. 3-8).
* Figs. 4, 5 and 8 show the super-resonant (cut-on) IBPAs only, as the paper's
  text describes them ("three solutions at each super-resonant interblade phase
  angle"); below resonance the DC roots are the rows' own NC roots
  (:mod:`rowcouple.response.stability`).
* Fig. 6: delta/c from 0 to 1 in steps of 0.01; beta every 5 deg over the full
  circle (-180 to 175 deg, 72 values). ``DC`` is the least stable of the roots
  dominated by the rotor (the paper's Fig. 6 is about rotor stability); ``DC_all``
  is the least stable of all DC roots (the stator roots included).
* Fig. 9: :math:`\omega_2/\omega_{u2}` from 0.95 to 1.05 (401 values).
* Fig. 10: gap 0 to 1 in steps of 0.01; peak ratio as defined in
  :mod:`rowcouple.response.forced` (maximum over the sweep, coupled over isolated).

Every figure is registered once, in :data:`FIGURES` (name, title, CSV columns,
data function, the :mod:`rowcouple.pictures.plotting` function that draws it, and the
group of figures that share a cached sweep); :data:`COLUMNS` and
:mod:`rowcouple.paper.figures` read it. Every figure function takes ``variant=``, a key
of :data:`VARIANTS`: ``"faithful"`` (default) or ``"paper"``, the labelled
reconstruction of the published figures (:mod:`rowcouple.coupling.reference_points`); Fig. 10 also
takes ``normalisation=``.

The claims of the paper's Results section, measured on these data and judged,
are :mod:`rowcouple.paper.verdicts` (:func:`~rowcouple.paper.verdicts.claims`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from rowcouple.response import forced as _forced
from rowcouple.pictures import plotting
from rowcouple.pictures import schematic
from rowcouple.pictures import wavefield
from rowcouple.flow.configurations import I_ROTOR, II_STATOR, configuration_I, configuration_II
from rowcouple.flow.kinematics import cut_on_window_deg
from rowcouple.response.roots import concat_tables
from rowcouple.response.stability import ac_roots, coupled_sweeps, dc_roots_many, nc_roots, stability_sweep

__all__ = [
    "COLUMNS", "PAPER_FIGURES", "draw_figure", "PICTURES", "LAMBDA", "FIG2_OPTIONS", "FIG3_BETAS", "FIG6_BETAS", "FIG6_DELTAS",
    "FIG7_BETAS", "FIG9_RATIOS", "FIG10_GAPS", "FIG10_SOLIDITIES", "VARIANTS", "DEFAULT_VARIANT", "MAX_FIGURE_MODES", "modes_variant",
    "FigureSpec", "FIGURES",
    "check_variant", "fig2", "fig2_note", "fig3", "fig4", "fig4_modes", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10",
]

#: Real reduced frequency of the row studied in Figs. 3-8, [-].
LAMBDA = 1.0
FIG3_BETAS = np.arange(-180.0, 180.1, 15.0)
FIG6_BETAS = np.arange(-180.0, 179.9, 5.0)
FIG6_DELTAS = np.round(np.arange(101) * 0.01, 2)
FIG7_BETAS = np.arange(-180.0, 180.1, 5.0)
FIG9_RATIOS = np.linspace(0.95, 1.05, 401)
FIG10_GAPS = np.round(np.arange(101) * 0.01, 2)
FIG10_SOLIDITIES = (1.45, 1.5, 1.55)
#: Options of :func:`rowcouple.response.noise.fig2_data` used for the figure files: none, so
#: the Mach sweep is that function's default grid (:func:`rowcouple.response.noise.fig2_machs`:
#: steps of 0.01, refined to 0.002 at the narrow resonance peaks), fine enough that
#: the coupled curve is smooth (a step of 0.05 left it visibly jagged).
FIG2_OPTIONS = {}

# ---------------------------------------------------------------------- variants
#: The two readings of the paper's figures. ``couple`` holds the options passed to
#: :func:`rowcouple.coupling.system.couple` (:mod:`rowcouple.coupling.reference_points`); ``normalisation``
#: is Fig. 10's (:func:`rowcouple.response.forced.peak_ratio_vs_gap`).
#:
#: * ``"faithful"`` (default): the method as the paper states it, every wave
#:   referred to the leading edge of the reference blade; each Fig. 10 curve over
#:   its own isolated stator.
#: * ``"paper"``: the labelled *reconstruction* of the program behind the
#:   published figures (both downstream-running acoustic slots referred to the
#:   trailing edge; Fig. 10 over the baseline isolated stator). A hypothesis about
#:   that program, not a correction of the physics.
VARIANTS = {
    "faithful": {"couple": {}, "normalisation": "own"},
    "paper": {"couple": {"reference_points": "paper"}, "normalisation": "baseline"},
}
DEFAULT_VARIANT = "faithful"
#: Largest scattering order of :func:`modes_variant` offered for the figures.
MAX_FIGURE_MODES = 8


def modes_variant(order) -> str:
    """Name of the coupled-mode model of order K for the figures (``"modesK"``).

    Beyond the paper's single mode: every lattice wave up to scattering order K in
    each row (:func:`rowcouple.flow.lattice.build_lattice`), with their decaying waves,
    is kept (``couple(..., modes=K, include_decaying=True)``; Fig. 2 likewise). The
    faithful reference point and Fig. 10's own normalisation are kept, so
    ``modes_variant(K)`` differs from ``"faithful"`` only by the waves it keeps.
    Registered in :data:`VARIANTS` on first use.
    """
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or not 0 <= order <= MAX_FIGURE_MODES:
        raise ValueError(f"modes must be an integer 0..{MAX_FIGURE_MODES} (the scattering order K), "
                         f"got {order!r}")
    name = f"modes{int(order)}"
    if name not in VARIANTS:
        opts = {"modes": int(order), "include_decaying": True}
        VARIANTS[name] = {"couple": opts, "normalisation": "own", "noise": opts}
    return name


def _variant(variant):
    if variant is None:
        return DEFAULT_VARIANT
    if isinstance(variant, str) and variant.startswith("modes") and variant[5:].isdigit():
        return modes_variant(int(variant[5:]))
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {tuple(VARIANTS)} or 'modesK' "
                         f"(K = 0..{MAX_FIGURE_MODES}), got {variant!r}")
    return variant


def _couple_options(variant):
    """Options for :func:`rowcouple.coupling.system.couple` (empty for the default, so the
    default path calls exactly what it always called)."""
    return dict(VARIANTS[_variant(variant)]["couple"])


def _reference_point_options(variant):
    """Only the reference-point part of a variant's couple options: the wave-field
    picture draws the paper's single wave in every variant (a coupled-mode variant
    keeps more waves than the picture shows)."""
    return {k: v for k, v in _couple_options(variant).items() if k == "reference_points"}


def _table(columns, rows):
    """Dict of arrays from a list of row tuples (in column order)."""
    if not rows:
        return {c: np.array([]) for c in columns}
    cols = list(zip(*rows))
    out = {}
    for name, values in zip(columns, cols):
        if isinstance(values[0], str):
            out[name] = np.array(values, dtype=object)
        elif isinstance(values[0], (int, np.integer)):
            out[name] = np.array(values, dtype=int)
        else:
            out[name] = np.array(values, dtype=float)
    return out


def _window_deg(row, lam=LAMBDA):
    """Cut-on window of the r = 0 mode of ``row`` at reduced frequency ``lam``, [deg]."""
    return cut_on_window_deg(row, lam)


# ------------------------------------------------------------------ sweeps (cached)
@lru_cache(maxsize=None)
def _sweep_I(variant=DEFAULT_VARIANT):
    return stability_sweep(configuration_I(), I_ROTOR, LAMBDA, FIG3_BETAS, **_couple_options(variant))


@lru_cache(maxsize=None)
def _sweep_II(variant=DEFAULT_VARIANT):
    return stability_sweep(configuration_II(), II_STATOR, LAMBDA, FIG7_BETAS, **_couple_options(variant))


# ------------------------------------------------------------------------ figures
def fig2(variant=DEFAULT_VARIANT, **options):
    """Fig. 2 data from :func:`rowcouple.response.noise.fig2_data` (columns relative_mach,
    gap_over_c, solution, amplitude). ``options`` are passed to ``fig2_data`` (e.g.
    ``machs``). The noise problem has no reference-point variant; a coupled-mode
    variant (:func:`modes_variant`) keeps its waves here too."""
    from rowcouple.response import noise

    noise_options = dict(VARIANTS[_variant(variant)].get("noise", {}))
    if noise_options.get("modes") is not None:
        # the coupled-mode curve stops where its cascades leave the supported domain (fig2_note)
        noise_options.update(skip_beyond_domain=True)
    data = noise.fig2_data(**options, **noise_options)
    return _table(COLUMNS["fig2"], [tuple(row[c] for c in COLUMNS["fig2"]) for row in data])


def check_variant(variant=DEFAULT_VARIANT):
    """Refuse, before any work, a variant whose figures would reach a limit of the supported domain.

    The one-wave variants stay inside it. A coupled-mode variant (:func:`modes_variant`)
    has every excitation of Figs. 3-10 set up and every row's classes checked
    (:func:`rowcouple.coupling.mode_batch.check_classes`, no cascade built; Fig. 2 leaves
    out what is beyond instead, :func:`fig2_note`): a few seconds, against minutes of work
    that would otherwise stop at the first wave beyond.

    Raises
    ------
    DomainError
        Naming the figure's configuration, the row and the limit.
    """
    from rowcouple.coupling.mode_batch import check_classes
    from rowcouple.coupling.system import kept_waves

    opts = _couple_options(variant)
    K = opts.get("modes")
    if K is None:
        return
    for system, j, betas in ((configuration_I(), I_ROTOR, np.union1d(FIG3_BETAS, FIG6_BETAS)),
                             (configuration_II(), II_STATOR, FIG7_BETAS)):
        for b in betas:
            waves = kept_waves(system, j, LAMBDA, float(b), None, K, False)
            check_classes(system, waves[1], waves[3], None, None, False)
    for sol in (1.5,) + tuple(FIG10_SOLIDITIES):
        system = configuration_II(0.5, sol)
        w = _forced.coupling_wave(system)
        waves = kept_waves(system, w["stator"], w["lam"], None, w["m_c"], K, False)
        check_classes(system, waves[1], waves[3], None, None, False)


def fig2_note(variant=DEFAULT_VARIANT, **options):
    """What Fig. 2 of ``variant`` leaves out, in one line, or None (the one-wave variants
    leave out nothing): with coupled modes, the Mach numbers of the sweep at which the
    scattered waves' cascades exceed the supported domain (:func:`rowcouple.response.noise.beyond_domain`)."""
    from rowcouple.response import noise

    noise_options = dict(VARIANTS[_variant(variant)].get("noise", {}))
    if noise_options.get("modes") is None:
        return None
    machs = options.get("machs")
    machs = noise.fig2_machs() if machs is None else machs
    outside = noise.beyond_domain(machs, options.get("gap_for_mach_sweep", noise.DEFAULT_GAP), **noise_options)
    if not outside:
        return None
    count = f"{len(outside)} Mach number" + ("s" if len(outside) != 1 else "")
    return (f"the coupled-mode curve leaves out M >= {min(outside):.4g} ({count}): there "
            "the scattered waves' cascades leave the supported domain (rowcouple.base.domain)")


def fig3(variant=DEFAULT_VARIANT):
    """Configuration I rotor: NC and AC roots at every 15 deg of beta, -180..180."""
    sw = _sweep_I(_variant(variant))
    return concat_tables(sw["NC"].table(), sw["AC"].table())


def fig4(variant=DEFAULT_VARIANT):
    """Configuration I: all three DC roots at the cut-on betas of Fig. 3."""
    return _sweep_I(_variant(variant))["DC"].table()


def fig4_modes(variant=DEFAULT_VARIANT):
    """Mode-shape shares of the Fig. 4 DC roots (cut-on betas), for the decoupling claim.

    Returns
    -------
    dict
        ``stator_in_rotor``: largest stator component of a rotor-dominated root;
        ``rotor_in_stator``: largest rotor component of a stator-dominated root
        (mode shapes scaled so the dominant component is 1), [-].
    """
    sw = _sweep_I(_variant(variant))["DC"]
    cut = sw.cut_on & sw.solved
    ev = np.abs(sw.eigenvector[cut])
    rotor_roots = sw.dominant_row[cut] == I_ROTOR
    others = np.arange(sw.n_rows) != I_ROTOR
    return {"stator_in_rotor": float(np.max(np.where(rotor_roots[..., None] & others, ev, 0.0))),
            "rotor_in_stator": float(np.max(np.where(~rotor_roots, ev[..., I_ROTOR], 0.0)))}


def fig5(variant=DEFAULT_VARIANT):
    """Configuration I: AC roots and the rotor-dominated DC roots at the cut-on betas."""
    sw = _sweep_I(_variant(variant))
    dc = sw["DC"]
    ac = sw["AC"].table(dc.cut_on)
    roots = dc.table()
    rotor = roots["row"] == I_ROTOR
    dc_rotor = {"beta_deg": roots["beta_deg"][rotor], "solution": np.array(["DC"] * int(rotor.sum()), dtype=object),
                "re": roots["re"][rotor], "im": roots["im"][rotor]}
    return concat_tables(ac, dc_rotor)


def fig6(deltas=None, betas=None, variant=DEFAULT_VARIANT):
    """Least-stable root over beta against delta/c (NC, AC, DC rotor group, DC_all).

    Parameters
    ----------
    deltas : array_like, optional
        delta/c values (default :data:`FIG6_DELTAS`, 0..1 step 0.01).
    betas : array_like, optional
        beta grid [deg] (default :data:`FIG6_BETAS`, every 5 deg, full circle).
    variant : str, optional
        Key of :data:`VARIANTS`.
    """
    deltas = FIG6_DELTAS if deltas is None else np.asarray(deltas, float)
    betas = FIG6_BETAS if betas is None else np.asarray(betas, float)
    opts = _couple_options(variant)
    rows = []
    systems = [configuration_I(float(d)) for d in deltas]
    # every gap at once: the rows' kinematics and isolated coefficients do not depend on it
    sweeps = coupled_sweeps(systems, I_ROTOR, LAMBDA, betas, **opts)
    dcs = dc_roots_many(systems, I_ROTOR, LAMBDA, betas, couplings=sweeps)
    for d, system, cs, dc in zip(deltas, systems, sweeps, dcs):
        for name, res in (("NC", nc_roots(system, I_ROTOR, LAMBDA, betas, couplings=cs)),
                          ("AC", ac_roots(system, I_ROTOR, LAMBDA, betas, couplings=cs))):
            root, beta = res.least_stable()
            rows.append((float(d), name, root.real, root.imag, beta))
        for name, which in (("DC", I_ROTOR), ("DC_all", None)):
            root, beta = dc.least_stable(which)
            rows.append((float(d), name, root.real, root.imag, beta))
    return _table(COLUMNS["fig6"], rows)


def fig7(variant=DEFAULT_VARIANT):
    """Configuration II stator: NC and AC roots at every 5 deg of beta, -180..180."""
    sw = _sweep_II(_variant(variant))
    return concat_tables(sw["NC"].table(), sw["AC"].table())


def fig8(variant=DEFAULT_VARIANT):
    """Configuration II: all three DC roots at the cut-on betas of Fig. 7."""
    return _sweep_II(_variant(variant))["DC"].table()


def fig9(ratios=None, variant=DEFAULT_VARIANT):
    """Configuration II stator forced response over its isolated response (AC, DC)."""
    ratios = FIG9_RATIOS if ratios is None else np.asarray(ratios, float)
    fr = _forced.forced_response(configuration_II(), ratios, **_couple_options(variant))
    rows = [(float(x), "AC", float(r)) for x, r in zip(ratios, fr.ratio_ac)]
    rows += [(float(x), "DC", float(r)) for x, r in zip(ratios, fr.ratio_dc)]
    return _table(COLUMNS["fig9"], rows)


def fig10(gaps=None, solidities=FIG10_SOLIDITIES, variant=DEFAULT_VARIANT, normalisation=None):
    """Peak stator response ratio (AC, DC) against the upstream gap, per rotor solidity.

    ``normalisation`` (``"own"`` or ``"baseline"``, :func:`rowcouple.response.forced.peak_ratio_vs_gap`)
    defaults to the variant's (:data:`VARIANTS`): ``"own"`` for ``"faithful"``.
    """
    gaps = FIG10_GAPS if gaps is None else np.asarray(gaps, float)
    variant = _variant(variant)
    opts = _couple_options(variant)
    norm = VARIANTS[variant]["normalisation"] if normalisation is None else normalisation
    if norm != "own":
        opts["normalisation"] = norm
    rows = []
    for sol in solidities:
        res = _forced.peak_ratio_vs_gap(gaps, sol, **opts)
        for name in ("AC", "DC"):
            rows += [(float(sol), float(g), name, float(v)) for g, v in zip(gaps, res[name])]
    return _table(COLUMNS["fig10"], rows)


# ----------------------------------------------------------------- the registry
@dataclass(frozen=True)
class FigureSpec:
    """One entry of :data:`FIGURES`: everything needed to compute, write and draw a figure.

    Attributes
    ----------
    name : str
        Key and file stem (``fig3`` -> ``fig3.csv``, ``fig3.png``).
    title : str
        Title drawn on the figure.
    columns : tuple of str or None
        CSV columns (None: data used by the claims only, no files).
    data : callable
        ``data(variant=...)`` returns the table (a dict of arrays).
    group : str
        Figures of one group share cached sweeps and are computed in one process,
        in the order of :data:`FIGURES`; groups start longest first.
    draw : str or None
        Name of the :mod:`rowcouple.pictures.plotting` function that draws the table on
        axes, or ``"module.function"`` of a rowcouple module whose function draws
        the whole figure (``function(table, fig)``, e.g. the schematic).
    draw_options : dict
        Extra keyword arguments of that function (the paper's stated values on
        Figs. 3, 6, 9 and 10).
    size : tuple
        Figure size, [inch].
    panels : int
        Side-by-side axes handed to the draw function (1: one ``Axes``; more: a
        list, and the title becomes the figure's suptitle).
    caption : str
        Short caption of the README gallery.
    """

    name: str
    title: str
    columns: tuple | None
    data: object
    group: str
    draw: str | None = None
    draw_options: dict = field(default_factory=dict)
    size: tuple = (6.6, 5.4)
    panels: int = 1
    caption: str = ""

    @property
    def number(self) -> int:
        return int(self.name[3:]) if self.name[3:].isdigit() else 0


_SPECS = (
    FigureSpec("fig2", "Fig. 2 Rotor-stator interaction noise: downstream-running acoustic wave",
               ("relative_mach", "gap_over_c", "solution", "amplitude"),
               lambda variant=DEFAULT_VARIANT, **o: fig2(variant, **(FIG2_OPTIONS if not o else o)),
               "noise", "noise_amplitude", size=(10, 4.2), panels=2,
               caption="Fig. 2 Kaji–Okazaki rotor–stator noise"),
    FigureSpec("fig6", "Fig. 6 Effect of axial gap on least stable solution, configuration I",
               ("delta_over_c", "solution", "re", "im", "beta_deg"),
               lambda variant=DEFAULT_VARIANT: fig6(variant=variant), "I-gap", "least_stable_vs_gap",
               {"paper_thresholds": True}, caption="Fig. 6 least stable root vs gap"),
    FigureSpec("fig7", "Fig. 7 Configuration II stator stability: AC vs NC",
               ("beta_deg", "solution", "re", "im"), fig7, "II", "root_locus",
               caption="Fig. 7 configuration II, NC vs AC"),
    FigureSpec("fig8", "Fig. 8 Configuration II stability: DC solution",
               ("beta_deg", "root", "re", "im", "row"), fig8, "II", "dc_root_locus",
               {"row_names": ("rotor 1", "stator", "rotor 3")}, caption="Fig. 8 configuration II, DC"),
    FigureSpec("fig9", "Fig. 9 Forced response of configuration II stator vs frequency",
               ("frequency_ratio", "solution", "response_ratio"),
               lambda variant=DEFAULT_VARIANT: fig9(variant=variant), "II", "response_ratio",
               {"paper_levels": True}, caption="Fig. 9 forced response ratio"),
    FigureSpec("fig10", "Fig. 10 Peak stator forced response vs gap and rotor solidity",
               ("rotor_solidity", "gap_over_c", "solution", "peak_response_ratio"),
               lambda variant=DEFAULT_VARIANT: fig10(variant=variant), "II", "peak_ratio_vs_gap",
               {"paper_levels": True}, caption="Fig. 10 peak response vs gap"),
    # Fig. 4 first in its group (the claim on the paper's computing time times it);
    # Figs. 3 and 5 reuse its sweep.
    FigureSpec("fig4", "Fig. 4 Configuration I stability: DC solution",
               ("beta_deg", "root", "re", "im", "row"), fig4, "I", "dc_root_locus",
               {"row_names": ("stator 1", "rotor", "stator 2")}, caption="Fig. 4 configuration I, DC"),
    FigureSpec("fig3", "Fig. 3 Configuration I rotor stability: AC vs NC",
               ("beta_deg", "solution", "re", "im"), fig3, "I", "root_locus",
               {"paper_flutter_band": plotting.PAPER_FIG3_FLUTTER_BETA_DEG}, caption="Fig. 3 configuration I, NC vs AC"),
    FigureSpec("fig5", "Fig. 5 Configuration I stability: AC vs DC",
               ("beta_deg", "solution", "re", "im"), fig5, "I", "root_locus",
               caption="Fig. 5 AC vs DC rotor group"),
    FigureSpec("modes4", "mode-shape shares of the Fig. 4 roots", None, fig4_modes, "I"),
    # Pictures of the model itself (no claim of the paper; the same in every variant).
    FigureSpec("rows", "Rows to scale: configurations I and II", schematic.GEOMETRY_COLUMNS,
               lambda variant=DEFAULT_VARIANT: schematic.gallery_data(), "pictures",
               "schematic.gallery_draw", size=(12.0, 4.8), caption="Rows to scale (Fig. 1)"),
    FigureSpec("wavefield", "Wave field of configuration I (the paper's single wave): rotor torsion at β₂ = 90°, absolute frame",
               wavefield.FIELD_COLUMNS, lambda variant=DEFAULT_VARIANT: wavefield.gallery_data(**_reference_point_options(variant)),
               "pictures", "wavefield.gallery_draw", size=(8.5, 6.6),
               caption="Wave field between the rows"),
)
#: Every figure (and the claims' extra data), in the order the work starts.
FIGURES = {spec.name: spec for spec in _SPECS}

#: CSV columns of each figure (from :data:`FIGURES`), in figure order.
COLUMNS = {s.name: s.columns for s in sorted(_SPECS, key=lambda s: s.number) if s.columns}
#: The paper's figures (each with a claim of the paper and a reproduction card).
PAPER_FIGURES = tuple(n for n in COLUMNS if FIGURES[n].number)
#: Pictures of the model itself (rows to scale, wave field): no claim of the paper.
PICTURES = tuple(n for n in COLUMNS if not FIGURES[n].number)


def draw_figure(name, data, ax=None, title=None):
    """Draw one of the paper's figures by name, with the paper's stated values on it.

    The drawing function of :mod:`rowcouple.pictures.plotting` and its options come from the
    figure registry (:data:`FIGURES`), the one place that maps a figure to them.

    Parameters
    ----------
    name : {"fig2", ..., "fig10"}
    data : dict
        That figure's table (columns :data:`COLUMNS`).
    ax : Axes or pair of Axes, optional
        Fig. 2 takes a pair (Mach sweep, gap sweep); the others one Axes.
    title : str, optional

    Returns
    -------
    Axes (or list of two for Fig. 2)
    """
    if name not in PAPER_FIGURES:
        raise ValueError(f"name must be one of {', '.join(PAPER_FIGURES)}, got {name!r}")
    spec = FIGURES[name]
    return getattr(plotting, spec.draw)(data, ax, title=title, **spec.draw_options)
