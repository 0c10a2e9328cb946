r"""Which reference-point slip reproduces the published figures? A scan over the choices.

The faithful model (every wave of every row referred to its reference blade's
leading edge, :mod:`rowcouple.coupling.reference_points`) disagrees with several of the paper's
published claims. This module measures the paper's flutter claims for any
:class:`~rowcouple.coupling.reference_points.ReferencePoints` of the bookkeeping, so that all 64
leading-/trailing-edge assignments of the six wave slots can be compared
(:func:`scan_reference_points`).

The claims, as measured here
----------------------------
All flutter claims use the root :math:`i\omega/\omega_u` of Eq. (13) of the row
studied at :math:`\lambda = 1`; ``Re > 0`` is flutter.

* **Fig. 3** (configuration I rotor, AC): the set of unstable :math:`\beta` on
  the 15° grid must be exactly {75, 90, 105, 120} (and NC stable everywhere).
  On the 5° grid the unstable band is reported with its ends.
* **Fig. 6** (least stable AC root over :math:`\beta`, full circle, against
  :math:`\delta/c`): "rotor unstable for :math:`\delta/c < 0.31`" is the end of
  the run of unstable :math:`\delta` that starts at 0 (it must be the only run);
  "stabilising for :math:`\delta/c > 0.8`" is the start of the run of
  :math:`\delta` reaching 1 on which AC is more stable than NC (with AC less
  stable everywhere below it); "generally destabilising" is the fraction of
  :math:`\delta` at which AC is less stable than NC.
* **Fig. 7** (configuration II stator, AC and NC at 5°): both stable, AC less
  stable than NC at some cut-on :math:`\beta` with :math:`|\beta| \le 15°`.
* **Fig. 8** (configuration II, DC, least stable of the three roots at each
  cut-on :math:`\beta` of the 5° grid): unstable exactly at 10° and 15°.

Tolerances are stated with each verdict (:func:`evaluate_claims`); nothing is
tuned per choice. Below resonance the decaying acoustic waves are dropped, so
AC equals NC exactly (nothing returns to the row) for every choice: the sweeps
couple the rows at the cut-on :math:`\beta` only and take the isolated
coefficient elsewhere.

Besides the 64 assignments, two transformations of the faithful coupling
correction :math:`\Delta C = C_{jj} - \hat C_j` are scanned for the AC claims
(``delta_transforms``): its complex conjugate and its negative, i.e. the two
other simple slips that keep :math:`|\Delta C|`.

Examples
--------
>>> out = evaluate_claims("paper", COARSE, dc=False)
>>> out["fig3_unstable_15"]
'90, 105, 120'
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from rowcouple.response import eigenproblem as eig
from rowcouple.flow.configurations import I_ROTOR, II_STATOR, configuration_I, configuration_II
from rowcouple.flow.kinematics import wave_kinematics
from rowcouple.response.roots import ROOT_COLUMNS
from rowcouple.response.stability import coupled_sweep, coupled_sweeps, dc_roots, dc_roots_many
from rowcouple.pictures import published
from rowcouple.coupling.reference_points import (SLOT_LABELS, SLOTS, all_assignments, reference_points_keyword,
                                                 resolve_reference_points)

__all__ = ["ScanGrid", "COARSE", "FINE", "PAPER_CLAIMS", "FIG3_NEAR", "fig3_roots", "fig6_least_stable", "fig7_roots",
           "fig8_unstable", "evaluate_claims", "scan_reference_points", "format_scan", "DELTA_TRANSFORMS"]

#: Real reduced frequency of the row studied, [-].
LAMBDA = 1.0
#: The two non-bookkeeping slips scanned for the AC claims.
DELTA_TRANSFORMS = ("conjugate", "negate")

#: Largest shift of the neutral line, [-], for which a Fig. 3 pattern counts as "near":
#: a root this close to Re = 0 sits on the line in a figure of the paper's scale.
FIG3_NEAR = 0.005

#: The published values the verdicts compare with (read from the registry
#: :mod:`rowcouple.pictures.published`; the name is kept from before it).
PAPER_CLAIMS = {
    "fig3_unstable_15": published.values("fig3.ac_flutter_betas"),
    "fig6_unstable_below": published.value("fig6.unstable_below"),
    "fig6_stabilising_above": published.value("fig6.stabilising_above"),
    "fig8_unstable": published.values("fig8.unstable_betas"),
}


@dataclass(frozen=True)
class ScanGrid:
    """Grids of one scan, [deg] and [chord].

    Attributes
    ----------
    fig3_betas : array
        Fig. 3 grid (15° steps, as published).
    fig3_fine_betas : array
        Finer Fig. 3 grid for the band's ends.
    fig6_deltas, fig6_betas : array
        Fig. 6: the gaps and the IBPAs over which the least stable root is taken.
    fig7_betas : array
        Figs. 7 and 8 (configuration II stator).
    """

    fig3_betas: tuple
    fig3_fine_betas: tuple
    fig6_deltas: tuple
    fig6_betas: tuple
    fig7_betas: tuple


def _grid(step, lo=-180.0, hi=180.0):
    return tuple(float(b) for b in np.arange(lo, hi + 1e-9, step))


#: Fast grid (used live in the notebook): as :data:`FINE` but delta every 0.1.
COARSE = ScanGrid(_grid(15.0), _grid(5.0), tuple(np.round(np.arange(11) * 0.1, 3)), _grid(5.0, -180.0, 175.0),
                  _grid(5.0))
#: Fine grid: beta every 5 deg (full circle), delta every 0.025.
FINE = ScanGrid(_grid(15.0), _grid(5.0), tuple(np.round(np.arange(41) * 0.025, 3)), _grid(5.0, -180.0, 175.0),
                _grid(5.0))


def _transform(dc, how):
    if how is None:
        return dc
    if how == "conjugate":
        return np.conj(dc)
    if how == "negate":
        return -dc
    raise ValueError(f"delta_transform must be None or one of {DELTA_TRANSFORMS}, got {how!r}")


def _nc_ac(system, j, betas, refs, delta_transform=None, sweep=None):
    r"""NC and AC roots of row ``j`` (arrays over ``betas``) and the cut-on mask.

    ``j``: the row studied, :data:`~rowcouple.flow.configurations.I_ROTOR` or
    :data:`~rowcouple.flow.configurations.II_STATOR`. ``sweep``: the system's
    :func:`~rowcouple.response.stability.coupled_sweep` over ``betas``
    if already solved. Below resonance nothing returns to the row and ``C_jj`` is
    its isolated coefficient exactly, so a transform of :math:`\Delta C` acts only
    where the wave is cut on.
    """
    betas = np.asarray(betas, float)
    if sweep is None:
        sweep = coupled_sweep(system, j, LAMBDA, betas, reference_points=refs)
    c_iso = np.array(sweep.C_isolated[:, j])
    c_jj = np.array(sweep.C[:, j, j])
    cut = np.array(sweep.excitation_cut_on[:, j], bool)
    c_ac = np.where(cut, c_iso + _transform(c_jj - c_iso, delta_transform), c_iso)
    row = system[j]
    args = (LAMBDA, row.radius_of_gyration, row.mass_ratio, row.damping)
    nc = eig.isolated_roots(c_iso, *args).root
    ac = eig.aerodynamic_coupling_roots(c_ac, *args).root
    return np.asarray(nc).reshape(-1), np.asarray(ac).reshape(-1), cut


def _root_table(betas, nc, ac):
    """NC then AC roots in the columns of Figs. 3 and 7 (:data:`~rowcouple.response.roots.ROOT_COLUMNS`)."""
    b = np.concatenate([betas, betas])
    r = np.concatenate([nc, ac])
    return dict(zip(ROOT_COLUMNS, (b, np.array(["NC"] * len(betas) + ["AC"] * len(betas), dtype=object),
                                   r.real.copy(), r.imag.copy())))


def fig3_roots(reference_points=None, betas=COARSE.fig3_betas, delta_transform=None, *, variant=None):
    """Configuration I rotor, NC and AC roots (columns beta_deg, solution, re, im, as Fig. 3).

    ``reference_points``: :mod:`rowcouple.coupling.reference_points` (``variant``: its old
    name, deprecated; likewise below)."""
    refs = reference_points_keyword(reference_points, variant, "fig3_roots")
    betas = np.asarray(betas, float)
    nc, ac, _ = _nc_ac(configuration_I(), I_ROTOR, betas, refs, delta_transform)
    return _root_table(betas, nc, ac)


def fig7_roots(reference_points=None, betas=COARSE.fig7_betas, delta_transform=None, *, variant=None):
    """Configuration II stator, NC and AC roots (columns as Fig. 7)."""
    refs = reference_points_keyword(reference_points, variant, "fig7_roots")
    betas = np.asarray(betas, float)
    nc, ac, _ = _nc_ac(configuration_II(), II_STATOR, betas, refs, delta_transform)
    return _root_table(betas, nc, ac)


def fig6_least_stable(reference_points=None, deltas=COARSE.fig6_deltas, betas=COARSE.fig6_betas,
                      delta_transform=None, dc=False, *, variant=None):
    """Least stable root over ``betas`` against delta/c (columns as Fig. 6).

    ``dc=True`` adds the least stable DC root dominated by the rotor ("DC") and of
    all rows ("DC_all").
    """
    refs = reference_points_keyword(reference_points, variant, "fig6_least_stable")
    betas = np.asarray(betas, float)
    rows = []
    systems = [configuration_I(float(d)) for d in deltas]
    sweeps = coupled_sweeps(systems, I_ROTOR, LAMBDA, betas, reference_points=refs)
    dcs = dc_roots_many(systems, I_ROTOR, LAMBDA, betas, couplings=sweeps) if dc else [None] * len(systems)
    for d, system, sweep, res in zip(deltas, systems, sweeps, dcs):
        nc, ac, _ = _nc_ac(system, I_ROTOR, betas, refs, delta_transform, sweep)
        for name, r in (("NC", nc), ("AC", ac)):
            k = int(np.argmax(r.real))
            rows.append((float(d), name, complex(r[k]), float(betas[k])))
        if dc:
            for name, which in (("DC", I_ROTOR), ("DC_all", None)):
                root, beta = res.least_stable(which)
                rows.append((float(d), name, root, beta))
    return {"delta_over_c": np.array([r[0] for r in rows]),
            "solution": np.array([r[1] for r in rows], dtype=object),
            "re": np.array([r[2].real for r in rows]), "im": np.array([r[2].imag for r in rows]),
            "beta_deg": np.array([r[3] for r in rows])}


def fig8_unstable(reference_points=None, betas=COARSE.fig7_betas, *, variant=None):
    """Configuration II DC: (cut-on betas, least stable Re of the three roots at each)."""
    refs = reference_points_keyword(reference_points, variant, "fig8_unstable")
    system = configuration_II()
    betas = np.asarray(betas, float)
    kin = wave_kinematics(system, II_STATOR, LAMBDA, ibpa_deg_j=betas)
    cut = np.asarray(kin.cut_on[II_STATOR], bool).reshape(-1)
    res = dc_roots(system, II_STATOR, LAMBDA, betas[cut], reference_points=refs)
    root, _ = res.least_stable_per_ibpa()
    return betas[cut], root.real


def _fmt(b):
    return ", ".join(f"{x:g}" for x in b) if len(b) else "none"


def _runs(mask):
    """(start, end) index pairs of the runs of True in ``mask``."""
    out, start = [], None
    for i, m in enumerate(mask):
        if m and start is None:
            start = i
        if start is not None and (not m or i == len(mask) - 1):
            out.append((start, i if m else i - 1))
            start = None
    return out


def evaluate_claims(reference_points=None, grid=COARSE, *, delta_transform=None, dc=True, variant=None):
    r"""The paper's Fig. 3, 6, 7 and 8 claims for one reference-point choice, measured on ``grid``.

    Parameters
    ----------
    reference_points : str or ReferencePoints
        (:mod:`rowcouple.coupling.reference_points`; ``variant``: its old name, deprecated)
    grid : ScanGrid
    delta_transform : {None, "conjugate", "negate"}
        Apply this to :math:`\Delta C` of the faithful bookkeeping instead (AC
        claims only; Fig. 8 is then not evaluated).
    dc : bool
        Evaluate Fig. 8 (DC roots of configuration II).

    Returns
    -------
    dict
        Values (``fig3_unstable_15`` ... as text and numbers) and verdicts
        (``pass_*`` booleans):

        * ``pass_fig3``: unstable set on the 15° grid is {75, 90, 105, 120} and NC
          stable; ``pass_fig3_near``: those four are the least stable, and
          shifting the neutral line by at most :data:`FIG3_NEAR` would make them
          exactly the unstable set (``fig3_shortfall``: the shift needed;
          ``fig3_separation``: how far the next root is on the stable side);
        * ``pass_fig6_unstable``: one run of unstable delta, from 0, ending within
          0.1 of 0.31; ``pass_fig6_stabilising``: AC more stable than NC exactly on
          one run reaching delta = 1 that starts within 0.1 of 0.8;
          ``pass_fig6_destabilising``: AC less stable than NC at more than half of
          the delta;
        * ``pass_fig7``: NC and AC stable, AC less stable than NC at some cut-on
          :math:`|\beta| \le 15°`;
        * ``pass_fig8``: DC unstable exactly at 10 and 15 deg (None if not evaluated).
    """
    refs = reference_points_keyword(reference_points, variant, "evaluate_claims")
    v = None if delta_transform is not None else refs
    use = v if v is not None else "faithful"
    out = {"variant": (v.name or v.label) if v is not None else f"faithful, {delta_transform} dC",
           "te_slots": ", ".join(SLOT_LABELS[s] for s in v.trailing_edge_slots) if v is not None else "-"}

    # Fig. 3
    b3 = np.asarray(grid.fig3_betas, float)
    b5 = np.asarray(grid.fig3_fine_betas, float)
    # one sweep for both grids (each IBPA's roots do not depend on the others in the batch)
    both = np.unique(np.concatenate([b3, b5]))
    nc_b, ac_b, _ = _nc_ac(configuration_I(), I_ROTOR, both, use, delta_transform)
    nc3, ac3 = nc_b[np.searchsorted(both, b3)], ac_b[np.searchsorted(both, b3)]
    unstable = b3[ac3.real > 0]
    target = set(PAPER_CLAIMS["fig3_unstable_15"])
    in_t = np.isin(b3, sorted(target))
    # the neutral-line shift that would make the unstable set exactly the target: any t
    # with shortfall <= t < separation
    shortfall = max(0.0, -float(ac3.real[in_t].min())) if in_t.any() else np.inf
    separation = -float(ac3.real[~in_t].max()) if (~in_t).any() else np.inf
    out["fig3_unstable_15"] = _fmt(unstable)
    out["fig3_max_re"] = float(ac3.real.max())
    out["fig3_re_75"] = float(ac3.real[b3 == 75.0][0]) if np.any(b3 == 75.0) else np.nan
    out["fig3_shortfall"] = shortfall
    out["fig3_separation"] = separation
    out["pass_fig3"] = bool(set(unstable.tolist()) == target and np.all(nc3.real < 0))
    out["pass_fig3_near"] = bool(shortfall < separation and shortfall <= FIG3_NEAR
                                 and np.all(nc3.real < 0))
    ac5 = ac_b[np.searchsorted(both, b5)]
    u5 = b5[ac5.real > 0]
    out["fig3_band_5"] = (" ; ".join(f"{b5[a]:g}..{b5[e]:g}" for a, e in _runs(ac5.real > 0))
                          if u5.size else "none")

    # Fig. 6
    t6 = fig6_least_stable(use, grid.fig6_deltas, grid.fig6_betas, delta_transform)
    d6 = np.asarray(grid.fig6_deltas, float)
    nc6 = t6["re"][t6["solution"] == "NC"]
    ac6 = t6["re"][t6["solution"] == "AC"]
    runs = _runs(ac6 > 0)
    out["fig6_unstable"] = " ; ".join(f"{d6[a]:g}..{d6[e]:g}" for a, e in runs) if runs else "none"
    end = d6[runs[0][1]] if runs and runs[0][0] == 0 else np.nan
    out["fig6_unstable_to"] = float(end)
    out["pass_fig6_unstable"] = bool(len(runs) == 1 and np.isfinite(end)
                                     and abs(end - PAPER_CLAIMS["fig6_unstable_below"]) <= 0.1)
    stab = ac6 < nc6
    sruns = _runs(stab)
    start = d6[sruns[-1][0]] if sruns and sruns[-1][1] == len(d6) - 1 else np.nan
    out["fig6_stabilising"] = " ; ".join(f"{d6[a]:g}..{d6[e]:g}" for a, e in sruns) if sruns else "none"
    out["fig6_stabilising_from"] = float(start)
    out["pass_fig6_stabilising"] = bool(len(sruns) == 1 and np.isfinite(start)
                                        and abs(start - PAPER_CLAIMS["fig6_stabilising_above"]) <= 0.1)
    out["fig6_destabilising_fraction"] = float(np.mean(~stab))
    out["fig6_destabilising"] = f"{int((~stab).sum())} of {len(d6)}"
    out["pass_fig6_destabilising"] = bool(np.mean(~stab) > 0.5)

    # Fig. 7
    b7 = np.asarray(grid.fig7_betas, float)
    nc7, ac7, cut7 = _nc_ac(configuration_II(), II_STATOR, b7, use, delta_transform)
    less = b7[cut7 & (ac7.real > nc7.real + 1e-12)]
    out["fig7_less_stable"] = _fmt(less)
    out["pass_fig7"] = bool(np.all(nc7.real < 0) and np.all(ac7.real < 0) and np.any(np.abs(less) <= 15.0))

    # Fig. 8
    if dc and delta_transform is None:
        b8, re8 = fig8_unstable(use, grid.fig7_betas)
        u8 = b8[re8 > 0]
        out["fig8_unstable"] = _fmt(u8)
        out["fig8_re"] = "; ".join(f"{b:g}: {r:+.4f}" for b, r in zip(b8, re8) if b in (10.0, 15.0))
        out["pass_fig8"] = bool(set(u8.tolist()) == set(PAPER_CLAIMS["fig8_unstable"]))
    else:
        out["fig8_unstable"], out["fig8_re"], out["pass_fig8"] = "-", "-", None
    out["pass_fig3_and_fig6"] = bool(out["pass_fig3_near"] and out["pass_fig6_unstable"]
                                     and out["pass_fig6_stabilising"] and out["pass_fig6_destabilising"])
    return out


def scan_reference_points(variants=None, grid=COARSE, *, delta_transforms=DELTA_TRANSFORMS, dc=True):
    """The claims of Figs. 3, 6, 7, 8 for every reference-point choice: a table (dict of columns).

    Parameters
    ----------
    variants : sequence of ReferencePoints or names, optional
        Default: all 64 assignments (:func:`rowcouple.coupling.reference_points.all_assignments`).
    grid : ScanGrid
        :data:`COARSE` (seconds) or :data:`FINE` (the published beta steps,
        delta every 0.025; minutes).
    delta_transforms : sequence of str
        Also scan these transformations of the faithful coupling correction.
    dc : bool
        Evaluate Fig. 8 (DC) for each variant.

    Returns
    -------
    dict of ndarray
        One row per variant (then per transform); the keys of
        :func:`evaluate_claims` plus ``seconds``.
    """
    variants = all_assignments() if variants is None else tuple(resolve_reference_points(v) for v in variants)
    cases = [(v, None) for v in variants] + [(None, t) for t in delta_transforms]
    rows = []
    for v, t in cases:
        t0 = time.perf_counter()
        row = evaluate_claims(v if v is not None else "faithful", grid, delta_transform=t, dc=dc)
        if v is not None:
            row["variant"] = v.name or v.label
            for s in SLOTS:
                row[s] = getattr(v, s)
        else:
            for s in SLOTS:
                row[s] = "LE"
        row["seconds"] = time.perf_counter() - t0
        rows.append(row)
    keys = list(rows[0])
    table = {}
    for k in keys:
        vals = [r[k] for r in rows]
        table[k] = np.array(vals, dtype=object if any(isinstance(x, (str, type(None))) for x in vals) else None)
    return table


def format_scan(table, columns=None, only=None):
    """The scan table as aligned text (one line per variant).

    Parameters
    ----------
    table : dict
        From :func:`scan_reference_points`.
    columns : sequence of str, optional
        Columns to show (default: the slot pattern, the values and the verdicts).
    only : array of bool, optional
        Rows to show.
    """
    if columns is None:
        columns = ("variant", "fig3_unstable_15", "fig3_shortfall", "fig6_unstable_to", "fig6_stabilising_from",
                   "fig6_destabilising", "fig7_less_stable", "fig8_unstable", "pass_fig3_and_fig6")
    n = len(table["variant"])
    idx = range(n) if only is None else np.nonzero(np.asarray(only, bool))[0]

    def cell(x):
        if isinstance(x, (float, np.floating)):
            return "nan" if not np.isfinite(x) else f"{x:.4g}"
        return str(x)

    body = [[cell(table[c][i]) for c in columns] for i in idx]
    widths = [max([len(c)] + [len(r[k]) for r in body]) for k, c in enumerate(columns)]
    lines = ["  ".join(c.ljust(w) for c, w in zip(columns, widths))]
    lines += ["  ".join(x.ljust(w) for x, w in zip(r, widths)) for r in body]
    return "\n".join(lines)

