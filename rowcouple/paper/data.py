r"""The data of every figure of Buffum (1995), and the paper's claims against them.

One function per figure returns a ``dict`` of equal-length 1-d arrays whose keys
are the columns of that figure's CSV file (:mod:`rowcouple.paper.figures` writes them):

========  ======================================================  ==============
function  what                                                    columns
========  ======================================================  ==============
fig2      rotor-stator noise (from :mod:`rowcouple.response.noise`)         relative_mach, gap_over_c, solution, amplitude
fig3      config. I rotor, NC and AC, beta every 15 deg           beta_deg, solution, re, im
fig4      config. I, all DC roots, cut-on beta of fig3            beta_deg, root, re, im, row
fig5      config. I, AC and the rotor-dominated DC roots          beta_deg, solution, re, im
fig6      least-stable root over beta vs delta/c                  delta_over_c, solution, re, im, beta_deg
fig7      config. II stator, NC and AC, beta every 5 deg          beta_deg, solution, re, im
fig8      config. II, all DC roots, cut-on beta of fig7           beta_deg, root, re, im, row
fig9      stator forced response over its isolated response      frequency_ratio, solution, response_ratio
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

:func:`claims` lists every claim of the paper's Results section with the value
this reproduction gives and a verdict. The claims themselves -- figure, claim,
the paper's value, tolerance, what is measured, how it is judged, the verdict
recorded per variant -- are data, in ``rowcouple/paper/paper_claims.csv``
(:func:`claim_table`); the tests read the same table.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources

import numpy as np

from rowcouple.response import forced as _forced
from rowcouple.pictures import plotting
from rowcouple.pictures import schematic
from rowcouple.pictures import wavefield
from rowcouple.flow.configurations import I_ROTOR, II_STATOR, configuration_I, configuration_II
from rowcouple.flow.kinematics import cut_on_window_deg
from rowcouple.response.stability import (ac_roots, concat_tables, coupled_sweeps, dc_roots_many, nc_roots,
                        stability_sweep)

__all__ = [
    "COLUMNS", "PAPER_FIGURES", "draw_figure", "PICTURES", "CLAIM_COLUMNS", "LAMBDA", "FIG2_OPTIONS", "FIG3_BETAS", "FIG6_BETAS", "FIG6_DELTAS",
    "FIG7_BETAS", "FIG9_RATIOS", "FIG10_GAPS", "FIG10_SOLIDITIES", "VARIANTS", "DEFAULT_VARIANT", "MAX_FIGURE_MODES", "modes_variant",
    "FigureSpec", "FIGURES", "Claim", "claim_table", "judge",
    "fig2", "fig3", "fig4", "fig4_modes", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10",
    "claims",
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
    data = noise.fig2_data(**options, **noise_options)
    return _table(COLUMNS["fig2"], [tuple(row[c] for c in COLUMNS["fig2"]) for row in data])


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
CLAIM_COLUMNS = ("figure", "claim", "paper", "reproduced", "variant")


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


# ------------------------------------------------------------------ claims table
#: Verdicts a claim can get.
VERDICTS = ("agrees", "partly", "differs", "not compared", "not computed")


@dataclass(frozen=True)
class Claim:
    """One row of the claims table (``rowcouple/paper/paper_claims.csv``).

    ``paper_value`` and ``tolerance`` are tuples of floats (``;``-separated in the
    file); ``test`` says how the measured value is judged against them
    (:func:`judge`); ``otherwise`` is the verdict when the test fails; ``card``
    names the gallery figure whose one-line reproduction card this claim is;
    ``verdicts`` holds the verdict recorded for each variant (held by the tests).
    """

    id: str
    figure: str
    claim: str
    paper: str
    quantity: str
    paper_value: tuple
    tolerance: tuple
    test: str
    otherwise: str
    card: str
    verdicts: dict


def _floats(text):
    return tuple(float(x) for x in text.split(";")) if text.strip() else ()


@lru_cache(maxsize=None)
def _claim_rows():
    with resources.files(__package__).joinpath("paper_claims.csv").open("r", newline="") as fh:
        rows = list(csv.DictReader(fh))
    out = []
    for r in rows:
        verdicts = {k[len("verdict_"):]: v for k, v in r.items() if k.startswith("verdict_")}
        out.append(Claim(r["id"], r["figure"], r["claim"], r["paper"], r["quantity"],
                         _floats(r["paper_value"]), _floats(r["tolerance"]), r["test"],
                         r["otherwise"] or "differs", r["card"], verdicts))
    return tuple(out)


def claim_table():
    """Every claim of the paper's Results section, as data: a dict id -> :class:`Claim`."""
    return {c.id: c for c in _claim_rows()}


def judge(claim, measured):
    """Verdict on ``measured`` against ``claim``'s paper value and tolerance.

    Tests (``claim.test``), every comparison element-wise over the ``;``-separated values:

    * ``within``: ``|measured - paper_value| <= tolerance`` (NaN fails);
    * ``below`` / ``above``: ``measured < paper_value`` / ``> paper_value``;
    * ``between``: ``paper_value[0] < measured < paper_value[1]`` for every element;
    * ``set``: the set of measured values equals the paper's;
    * ``overlap``: as ``set``; ``"partly"`` if the sets share a value;
    * ``crossing``: ``measured = (x, flag)``; agrees if ``flag`` holds for every
      x above ``paper_value + tolerance`` and for none below ``paper_value - tolerance``;
    * ``none``: ``"not compared"``.

    A failed test gives ``claim.otherwise`` (``"differs"`` unless stated).
    """
    t, p, tol = claim.test, np.asarray(claim.paper_value, float), np.asarray(claim.tolerance, float)
    if t == "none":
        return "not compared"
    if t in ("set", "overlap"):
        got, want = {float(v) for v in np.ravel(measured)}, set(p.tolist())
        if got == want:
            return "agrees"
        return "partly" if t == "overlap" and got & want else claim.otherwise
    if t == "crossing":
        x, flag = (np.asarray(v) for v in measured)
        lo, hi = round(float(p[0] - tol[0]), 12), round(float(p[0] + tol[0]), 12)
        ok = bool(np.all(flag[x > hi]) and not np.any(flag[x < lo]))
    else:
        m = np.asarray(measured, float).ravel()
        if t == "within":
            ok = m.size == p.size and bool(np.all(np.abs(m - p) <= tol))
        elif t == "below":
            ok = bool(np.all(m < p))
        elif t == "above":
            ok = bool(np.all(m > p))
        elif t == "between":
            ok = bool(np.all((m > p[0]) & (m < p[1])))
        else:
            raise ValueError(f"claim {claim.id}: unknown test {t!r}")
    return "agrees" if ok else claim.otherwise


# ------------------------------------------------------- measuring each claim
def _sel(table, **where):
    mask = np.ones(len(next(iter(table.values()))), bool)
    for key, value in where.items():
        col = table[key]
        mask &= (col == value) if col.dtype == object else np.isclose(col, value)
    return mask


def _fmt_betas(b):
    b = sorted(float(x) for x in b)
    return ", ".join(f"{x:g}" for x in b) if b else "none"


def _ranges(x, mask):
    """Contiguous runs of True in ``mask`` as 'a..b' strings over x."""
    out, start = [], None
    for i, m in enumerate(mask):
        if m and start is None:
            start = i
        if (not m or i == len(mask) - 1) and start is not None:
            end = i if m else i - 1
            out.append(f"{x[start]:g}" if start == end else f"{x[start]:g}..{x[end]:g}")
            start = None
    return ", ".join(out) if out else "none"


#: claim id -> function(data, timings) returning (text, measured), or None to leave
#: the claim out; registered below.
_MEASURES = {}
_NOT_COMPUTED = object()


def _measures(claim_id):
    def register(fn):
        _MEASURES[claim_id] = fn
        return fn
    return register


@_measures("fig2_noise")
def _(d, t):
    f2 = d.get("fig2")
    if f2 is None:
        return "Fig. 2 data not given", _NOT_COMPUTED
    sols = sorted(set(f2["solution"].tolist()))
    amp = np.asarray(f2["amplitude"], float)
    return (f"{len(amp)} points, solutions {', '.join(map(str, sols))}, amplitude "
            f"{amp.min():.3g}..{amp.max():.3g}; no Kaji & Okazaki data here to compare with"), None


def _window_measure(row):
    """A row's cut-on window as a claim's (text, value)."""
    w1, w2 = _window_deg(row)
    return f"{w1:.1f} < beta < {w2:.1f} deg", (w1, w2)


@_measures("fig3_rotor_window")
def _(d, t):
    return _window_measure(configuration_I()[I_ROTOR])


def _fig3(d):
    f3 = d["fig3"]
    nc, ac = _sel(f3, solution="NC"), _sel(f3, solution="AC")
    b3 = f3["beta_deg"][nc]
    w1, w2 = _window_deg(configuration_I()[I_ROTOR])
    return (b3, f3["re"][nc], f3["re"][ac], f3["re"][nc] + 1j * f3["im"][nc],
            f3["re"][ac] + 1j * f3["im"][ac], (b3 > w1) & (b3 < w2))


@_measures("fig3_nc_stable")
def _(d, t):
    b3, nc_re, *_ = _fig3(d)
    k = int(np.argmax(nc_re))
    return f"max Re = {nc_re[k]:.4f} at beta = {b3[k]:g}", nc_re.max()


@_measures("fig3_ac_equals_nc")
def _(d, t):
    _, _, _, nc_root, ac_root, inside = _fig3(d)
    dev_out = float(np.max(np.abs(ac_root[~inside] - nc_root[~inside])))
    return f"max |AC - NC| = {dev_out:.1e} over {int((~inside).sum())} subresonant beta", dev_out


#: An AC root counts as more stable than the NC root when its real part is lower by more
#: than this: where AC and NC agree (beta = 0, the coupling's correction vanishes) their
#: difference is rounding, and its sign changes with the machine's BLAS kernel.
SHIFT_RESOLUTION = 1e-9


@_measures("fig3_ac_flutter")
def _(d, t):
    b3, nc_re, ac_re, _, _, inside = _fig3(d)
    unstable = b3[ac_re > 0]
    shift = ac_re[inside] - nc_re[inside]
    return (f"beta {_fmt_betas(unstable)}; max AC Re = {ac_re.max():.4f}; AC more stable than NC at "
            f"beta {_ranges(b3[inside], shift < -SHIFT_RESOLUTION)} "
            f"(shift {shift.min():+.4f}..{shift.max():+.4f})"), unstable


@_measures("fig4_root_count")
def _(d, t):
    f4 = d["fig4"]
    betas4 = np.unique(f4["beta_deg"])
    counts = [int(_sel(f4, beta_deg=b).sum()) for b in betas4]
    return f"{min(counts)}..{max(counts)} roots at each of {len(betas4)} cut-on beta", counts


@_measures("fig45_rotor_group")
def _(d, t):
    f4, f5 = d["fig4"], d["fig5"]
    rot = f4["row"] == I_ROTOR
    ac5, dc5 = _sel(f5, solution="AC"), _sel(f5, solution="DC")
    dev = []
    for b in np.unique(f5["beta_deg"][dc5]):
        a = f5["re"][ac5 & _sel(f5, beta_deg=b)] + 1j * f5["im"][ac5 & _sel(f5, beta_deg=b)]
        c = f5["re"][dc5 & _sel(f5, beta_deg=b)] + 1j * f5["im"][dc5 & _sel(f5, beta_deg=b)]
        dev.append(np.min(np.abs(c[:, None] - a[None, :])))
    dev = float(np.max(dev)) if dev else np.nan
    return (f"{int(rot.sum())} rotor-dominated roots, Im {f4['im'][rot].min():.3f}..{f4['im'][rot].max():.3f}; "
            f"max |DC - AC| = {dev:.1e}"), dev


@_measures("fig4_stator_group")
def _(d, t):
    f4 = d["fig4"]
    st = f4["row"] != I_ROTOR
    return (f"{int(st.sum())} stator-dominated roots, Re {f4['re'][st].min():.4f}..{f4['re'][st].max():.4f}, "
            f"Im {f4['im'][st].min():.2f}..{f4['im'][st].max():.2f}"), f4["re"][st]


@_measures("fig4_decoupled")
def _(d, t):
    modes = d["modes4"]
    a, b = modes["stator_in_rotor"], modes["rotor_in_stator"]
    return (f"mode shapes: stator share of rotor roots <= {a:.2f}, rotor share of stator "
            f"roots <= {b:.2f} (the two stators mix with each other: equal roots)"), max(a, b)


@_measures("fig4_time")
def _(d, t):
    if not t or "fig4" not in t:
        return None
    # the seconds themselves go to timings.csv: claims.csv stays the same from run to run
    minutes = "under" if t["fig4"] < 300 else "over"
    return f"{minutes} 5 min here (the seconds are in timings.csv)", t["fig4"]


def _fig6(d):
    f6 = d["fig6"]
    dl = np.unique(f6["delta_over_c"])

    def curve(sol):
        m = _sel(f6, solution=sol)
        order = np.argsort(f6["delta_over_c"][m])
        return f6["re"][m][order]
    return dl, curve("NC"), curve("AC"), curve("DC"), curve("DC_all")


@_measures("fig6_unstable_below")
def _(d, t):
    dl, nc6, ac6, dc6, _ = _fig6(d)
    unst = dl[ac6 > 0]
    text = (f"AC unstable for delta/c in {_ranges(dl, ac6 > 0)}; DC (rotor) in {_ranges(dl, dc6 > 0)}; "
            f"max AC Re = {ac6.max():.4f}")
    return text, (unst.min(), unst.max()) if unst.size else (np.nan, np.nan)


@_measures("fig6_stabilising_above")
def _(d, t):
    dl, nc6, ac6, _, _ = _fig6(d)
    stab = ac6 < nc6
    return (f"AC below NC (stabilising) for delta/c in {_ranges(dl, stab)}; above NC for "
            f"{_ranges(dl, ~stab)}"), (dl, stab)


@_measures("fig6_mostly_destabilising")
def _(d, t):
    dl, nc6, ac6, _, dca6 = _fig6(d)
    stab = ac6 < nc6
    return (f"AC less stable than NC at {int((~stab).sum())} of {len(dl)} delta/c; DC_all max Re "
            f"{dca6.max():.4f}"), (~stab).mean()


@_measures("fig7_stator_window")
def _(d, t):
    return _window_measure(configuration_II()[II_STATOR])


def _fig7(d):
    f7 = d["fig7"]
    nc7, ac7 = _sel(f7, solution="NC"), _sel(f7, solution="AC")
    return f7, ac7, f7["beta_deg"][nc7], f7["re"][nc7], f7["re"][ac7]


@_measures("fig7_stable")
def _(d, t):
    _, _, _, re_nc7, re_ac7 = _fig7(d)
    return f"max Re NC = {re_nc7.max():.4f}, AC = {re_ac7.max():.4f}", (re_nc7.max(), re_ac7.max())


@_measures("fig7_ac_less_stable")
def _(d, t):
    _, _, b7, re_nc7, re_ac7 = _fig7(d)
    less = b7[re_ac7 > re_nc7 + 1e-12]
    return f"beta {_fmt_betas(less)}", less.size


@_measures("fig8_unstable")
def _(d, t):
    f8 = d["fig8"]
    b8 = np.unique(f8["beta_deg"])
    least = np.array([f8["re"][_sel(f8, beta_deg=b)].max() for b in b8])
    detail = ", ".join(f"{b:g}: {r:+.4f}" for b, r in zip(b8, least) if b in (10.0, 15.0))
    return f"{_fmt_betas(b8[least > 0])} (least-stable Re {detail})", b8[least > 0]


@_measures("fig8_far")
def _(d, t):
    f7, ac7, *_ = _fig7(d)
    f8 = d["fig8"]
    far = 0
    for b in np.unique(f8["beta_deg"]):
        a = f7["re"][ac7 & _sel(f7, beta_deg=b)] + 1j * f7["im"][ac7 & _sel(f7, beta_deg=b)]
        m = _sel(f8, beta_deg=b)
        far += int(np.sum(np.abs(f8["re"][m] + 1j * f8["im"][m] - a[0]) > 0.05))
    return f"{far} of {len(f8['re'])} DC roots farther than 0.05 from the AC root", far


def _fig9(d):
    f9 = d["fig9"]
    x = np.unique(f9["frequency_ratio"])
    return (x, f9["response_ratio"][_sel(f9, solution="AC")], f9["response_ratio"][_sel(f9, solution="DC")])


@_measures("fig9_resonance")
def _(d, t):
    x, r_ac, _ = _fig9(d)
    f10 = d["fig10"]
    base = _sel(f10, rotor_solidity=1.5, gap_over_c=0.5)
    pk_ac = float(f10["peak_response_ratio"][base & _sel(f10, solution="AC")][0])
    pk_dc = float(f10["peak_response_ratio"][base & _sel(f10, solution="DC")][0])
    return (f"{pk_ac:.3f} (peak over peak; DC {pk_dc:.3f}); {r_ac[np.argmin(np.abs(x - 1.0))]:.3f} at "
            f"omega/omega_u = 1"), pk_ac


@_measures("fig9_off_resonance")
def _(d, t):
    x, r_ac, _ = _fig9(d)
    return f"{r_ac[0]:.3f} at {x[0]:g}, {r_ac[-1]:.3f} at {x[-1]:g}", (r_ac[0], r_ac[-1])


@_measures("fig9_dc_equals_ac")
def _(d, t):
    _, r_ac, r_dc = _fig9(d)
    dev = np.max(np.abs(r_dc - r_ac))
    return f"max |DC - AC| ratio = {dev:.1e}", dev


def _fig10(d, sol, name):
    f10 = d["fig10"]
    return f10["peak_response_ratio"][_sel(f10, rotor_solidity=sol, solution=name)]


@_measures("fig10_solidity_155")
def _(d, t):
    a155, d155 = _fig10(d, 1.55, "AC"), _fig10(d, 1.55, "DC")
    return (f"{100 * (a155.max() - 1):+.1f}% to {100 * (a155.min() - 1):+.1f}% (AC); DC "
            f"{100 * (d155.max() - 1):+.1f}% to {100 * (d155.min() - 1):+.1f}%"), (a155.max(), a155.min())


@_measures("fig10_solidity_145")
def _(d, t):
    a145 = _fig10(d, 1.45, "AC")
    return (f"{100 * (a145.mean() - 1):+.1f}% mean, {100 * (a145.min() - 1):+.1f}%.."
            f"{100 * (a145.max() - 1):+.1f}% (AC)"), (a145.mean(), np.ptp(a145))


def claims(data=None, timings=None, variant=DEFAULT_VARIANT):
    """Every claim of the paper's Results section (:func:`claim_table`), with this
    reproduction's value and verdict for one variant.

    Parameters
    ----------
    data : dict, optional
        Figure data keyed ``"fig2"``..``"fig10"`` and ``"modes4"``, all of one
        variant (computed if missing; Fig. 2 only if given).
    timings : dict, optional
        Seconds per figure (``"fig4"`` is judged against the paper's 5 minutes; the
        claim is left out without it).
    variant : str, optional
        Key of :data:`VARIANTS` (the data's, and of any figure computed here).

    Returns
    -------
    dict of arrays
        Columns :data:`CLAIM_COLUMNS` (figure, claim, paper, reproduced, variant),
        plus ``id`` and ``verdict``. ``reproduced`` ends in the verdict in brackets:
        ``[agrees]``, ``[partly]``, ``[differs]`` or ``[not compared]``.
    """
    variant = _variant(variant)
    data = {} if data is None else dict(data)
    for spec in FIGURES.values():
        if spec.name not in data and spec.name != "fig2":
            data[spec.name] = spec.data(variant=variant)
    rows = []
    for claim in _claim_rows():
        got = _MEASURES[claim.id](data, timings)
        if got is None:
            continue
        text, measured = got
        verdict = "not computed" if measured is _NOT_COMPUTED else judge(claim, measured)
        rows.append((claim.figure, claim.claim, claim.paper, f"{text} [{verdict}]", variant, claim.id, verdict))
    return _table(CLAIM_COLUMNS + ("id", "verdict"), rows)
