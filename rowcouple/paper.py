r"""The data of every figure of Buffum (1995), and the paper's claims against them.

One function per figure returns a ``dict`` of equal-length 1-d arrays whose keys
are the columns of that figure's CSV file (:mod:`rowcouple.figures` writes them):

========  ======================================================  ==============
function  what                                                    columns
========  ======================================================  ==============
fig2      rotor-stator noise (from :mod:`rowcouple.noise`)         relative_mach, gap_over_c, solution, amplitude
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
  (:mod:`rowcouple.stability`).
* Fig. 6: delta/c from 0 to 1 in steps of 0.01; beta every 5 deg over the full
  circle (-180 to 175 deg, 72 values). ``DC`` is the least stable of the roots
  dominated by the rotor (the paper's Fig. 6 is about rotor stability); ``DC_all``
  is the least stable of all DC roots (the stator roots included).
* Fig. 9: :math:`\omega_2/\omega_{u2}` from 0.95 to 1.05 (401 values).
* Fig. 10: gap 0 to 1 in steps of 0.01; peak ratio as defined in
  :mod:`rowcouple.forced` (maximum over the sweep, coupled over isolated).

:func:`claims` lists every claim of the paper's Results section with the value
this reproduction gives.
"""

from __future__ import annotations

import time
from functools import lru_cache

import numpy as np

from . import forced as _forced
from .configurations import configuration_I, configuration_II
from .modes import resonant_ibpa_rad
from .stability import coupled_sweep, dc_roots, nc_roots, ac_roots, stability_sweep

__all__ = [
    "COLUMNS", "LAMBDA", "FIG3_BETAS", "FIG6_BETAS", "FIG6_DELTAS", "FIG7_BETAS",
    "FIG9_RATIOS", "FIG10_GAPS", "FIG10_SOLIDITIES",
    "fig2", "fig3", "fig4", "fig4_modes", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10",
    "claims", "config_I_data", "config_II_data", "all_data",
]

#: CSV columns of each figure.
COLUMNS = {
    "fig2": ("relative_mach", "gap_over_c", "solution", "amplitude"),
    "fig3": ("beta_deg", "solution", "re", "im"),
    "fig4": ("beta_deg", "root", "re", "im", "row"),
    "fig5": ("beta_deg", "solution", "re", "im"),
    "fig6": ("delta_over_c", "solution", "re", "im", "beta_deg"),
    "fig7": ("beta_deg", "solution", "re", "im"),
    "fig8": ("beta_deg", "root", "re", "im", "row"),
    "fig9": ("frequency_ratio", "solution", "response_ratio"),
    "fig10": ("rotor_solidity", "gap_over_c", "solution", "peak_response_ratio"),
}
CLAIM_COLUMNS = ("figure", "claim", "paper", "reproduced")

#: Real reduced frequency of the row studied in Figs. 3-8, [-].
LAMBDA = 1.0
#: Middle row (rotor in configuration I, stator in configuration II).
MIDDLE = 1
FIG3_BETAS = np.arange(-180.0, 180.1, 15.0)
FIG6_BETAS = np.arange(-180.0, 179.9, 5.0)
FIG6_DELTAS = np.round(np.arange(101) * 0.01, 2)
FIG7_BETAS = np.arange(-180.0, 180.1, 5.0)
FIG9_RATIOS = np.linspace(0.95, 1.05, 401)
FIG10_GAPS = np.round(np.arange(101) * 0.01, 2)
FIG10_SOLIDITIES = (1.45, 1.5, 1.55)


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
    b1, b2 = resonant_ibpa_rad(row.spacing / row.chord, row.stagger, row.mach, lam)
    return float(np.degrees(b1)), float(np.degrees(b2))


# ------------------------------------------------------------------ sweeps (cached)
@lru_cache(maxsize=None)
def _sweep_I():
    return stability_sweep(configuration_I(), MIDDLE, LAMBDA, FIG3_BETAS)


@lru_cache(maxsize=None)
def _sweep_II():
    return stability_sweep(configuration_II(), MIDDLE, LAMBDA, FIG7_BETAS)


def _root_rows(betas, roots, solution):
    return [(float(b), solution, float(r.real), float(r.imag)) for b, r in zip(betas, roots)]


def _dc_rows(dc):
    rows = []
    for k in np.nonzero(dc.cut_on & dc.solved)[0]:
        for i in range(dc.n_rows):
            r = dc.root[k, i]
            rows.append((float(dc.beta_deg[k]), i, float(r.real), float(r.imag), int(dc.dominant_row[k, i])))
    return rows


# ------------------------------------------------------------------------ figures
def fig2(**options):
    """Fig. 2 data from :func:`rowcouple.noise.fig2_data` (columns relative_mach,
    gap_over_c, solution, amplitude); None, with a printed note, if that module is
    not available. ``options`` are passed to ``fig2_data`` (e.g. ``machs``)."""
    try:
        from . import noise
        fn = noise.fig2_data
    except (ImportError, AttributeError) as exc:
        print(f"note: Fig. 2 skipped: rowcouple.noise.fig2_data is not available ({exc})")
        return None
    data = fn(**options)
    if isinstance(data, dict):
        return {c: np.asarray(data[c]) for c in COLUMNS["fig2"]}
    return _table(COLUMNS["fig2"], [tuple(row[c] for c in COLUMNS["fig2"]) for row in data])


def fig3():
    """Configuration I rotor: NC and AC roots at every 15 deg of beta, -180..180."""
    sw = _sweep_I()
    rows = _root_rows(FIG3_BETAS, sw["NC"].root, "NC") + _root_rows(FIG3_BETAS, sw["AC"].root, "AC")
    return _table(COLUMNS["fig3"], rows)


def fig4():
    """Configuration I: all three DC roots at the cut-on betas of Fig. 3."""
    return _table(COLUMNS["fig4"], _dc_rows(_sweep_I()["DC"]))


def fig4_modes():
    """Mode-shape shares of the Fig. 4 DC roots (cut-on betas), for the decoupling claim.

    Returns
    -------
    dict
        ``stator_in_rotor``: largest stator component of a rotor-dominated root;
        ``rotor_in_stator``: largest rotor component of a stator-dominated root
        (mode shapes scaled so the dominant component is 1), [-].
    """
    sw = _sweep_I()["DC"]
    cut = sw.cut_on & sw.solved
    ev = np.abs(sw.eigenvector[cut])
    rotor_roots = sw.dominant_row[cut] == MIDDLE
    others = np.arange(sw.n_rows) != MIDDLE
    return {"stator_in_rotor": float(np.max(np.where(rotor_roots[..., None] & others, ev, 0.0))),
            "rotor_in_stator": float(np.max(np.where(~rotor_roots, ev[..., MIDDLE], 0.0)))}


def fig5():
    """Configuration I: AC roots and the rotor-dominated DC roots at the cut-on betas."""
    sw = _sweep_I()
    dc = sw["DC"]
    cut = np.nonzero(dc.cut_on)[0]
    rows = _root_rows(FIG3_BETAS[cut], sw["AC"].root[cut], "AC")
    for k in cut:
        for i in np.nonzero(dc.dominant_row[k] == MIDDLE)[0]:
            r = dc.root[k, i]
            rows.append((float(dc.beta_deg[k]), "DC", float(r.real), float(r.imag)))
    return _table(COLUMNS["fig5"], rows)


def fig6(deltas=None, betas=None):
    """Least-stable root over beta against delta/c (NC, AC, DC rotor group, DC_all).

    Parameters
    ----------
    deltas : array_like, optional
        delta/c values (default :data:`FIG6_DELTAS`, 0..1 step 0.01).
    betas : array_like, optional
        beta grid [deg] (default :data:`FIG6_BETAS`, every 5 deg, full circle).
    """
    deltas = FIG6_DELTAS if deltas is None else np.asarray(deltas, float)
    betas = FIG6_BETAS if betas is None else np.asarray(betas, float)
    rows = []
    for d in deltas:
        system = configuration_I(float(d))
        cs = coupled_sweep(system, MIDDLE, LAMBDA, betas)
        for name, res in (("NC", nc_roots(system, MIDDLE, LAMBDA, betas, couplings=cs)),
                          ("AC", ac_roots(system, MIDDLE, LAMBDA, betas, couplings=cs))):
            root, beta = res.least_stable()
            rows.append((float(d), name, root.real, root.imag, beta))
        dc = dc_roots(system, MIDDLE, LAMBDA, betas, couplings=cs)
        for name, which in (("DC", MIDDLE), ("DC_all", None)):
            root, _ = dc.least_stable(which)
            k = int(np.nanargmax(np.where(np.isfinite(root.real), root.real, -np.inf)))
            rows.append((float(d), name, float(root[k].real), float(root[k].imag), float(betas[k])))
    return _table(COLUMNS["fig6"], rows)


def fig7():
    """Configuration II stator: NC and AC roots at every 5 deg of beta, -180..180."""
    sw = _sweep_II()
    rows = _root_rows(FIG7_BETAS, sw["NC"].root, "NC") + _root_rows(FIG7_BETAS, sw["AC"].root, "AC")
    return _table(COLUMNS["fig7"], rows)


def fig8():
    """Configuration II: all three DC roots at the cut-on betas of Fig. 7."""
    return _table(COLUMNS["fig8"], _dc_rows(_sweep_II()["DC"]))


def fig9(ratios=None):
    """Configuration II stator forced response over its isolated response (AC, DC)."""
    ratios = FIG9_RATIOS if ratios is None else np.asarray(ratios, float)
    fr = _forced.forced_response(configuration_II(), ratios)
    rows = [(float(x), "AC", float(r)) for x, r in zip(ratios, fr.ratio_ac)]
    rows += [(float(x), "DC", float(r)) for x, r in zip(ratios, fr.ratio_dc)]
    return _table(COLUMNS["fig9"], rows)


def fig10(gaps=None, solidities=FIG10_SOLIDITIES):
    """Peak stator response ratio (AC, DC) against the upstream gap, per rotor solidity."""
    gaps = FIG10_GAPS if gaps is None else np.asarray(gaps, float)
    rows = []
    for sol in solidities:
        res = _forced.peak_ratio_vs_gap(gaps, sol)
        for name in ("AC", "DC"):
            rows += [(float(sol), float(g), name, float(v)) for g, v in zip(gaps, res[name])]
    return _table(COLUMNS["fig10"], rows)


# --------------------------------------------------------------- grouped drivers
def config_I_data():
    """Figs. 4, 3, 5, 6 (in that order, so Fig. 4 is timed from a cold cache).

    Returns ``(data, timings)``: dicts keyed by figure name (plus ``"modes4"``, the
    :func:`fig4_modes` shares); timings in seconds.
    """
    data, timings = {}, {}
    for name, fn in (("fig4", fig4), ("fig3", fig3), ("fig5", fig5), ("fig6", fig6)):
        t = time.perf_counter()
        data[name] = fn()
        timings[name] = time.perf_counter() - t
    data["modes4"] = fig4_modes()
    return data, timings


def config_II_data():
    """Figs. 7, 8, 9, 10; returns ``(data, timings)``."""
    data, timings = {}, {}
    for name, fn in (("fig7", fig7), ("fig8", fig8), ("fig9", fig9), ("fig10", fig10)):
        t = time.perf_counter()
        data[name] = fn()
        timings[name] = time.perf_counter() - t
    return data, timings


def all_data(include_fig2=True):
    """Every figure's data, serially; returns ``(data, timings)``."""
    data, timings = {}, {}
    if include_fig2:
        t = time.perf_counter()
        f2 = fig2()
        if f2 is not None:
            data["fig2"] = f2
            timings["fig2"] = time.perf_counter() - t
    for group in (config_I_data, config_II_data):
        d, t = group()
        data.update(d)
        timings.update(t)
    return data, timings


# ------------------------------------------------------------------------ claims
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


def claims(data=None, timings=None):
    """Every claim of the paper's Results section, with this reproduction's value.

    Parameters
    ----------
    data : dict, optional
        Figure data keyed ``"fig2"``..``"fig10"`` (computed if missing).
    timings : dict, optional
        Seconds per figure (``"fig4"`` is reported against the paper's 5 minutes).

    Returns
    -------
    dict of arrays
        Columns figure, claim, paper, reproduced. ``reproduced`` ends in
        ``[agrees]``, ``[partly]``, ``[differs]`` or ``[not computed]``.
    """
    data = {} if data is None else dict(data)
    for name, fn in (("fig3", fig3), ("fig4", fig4), ("fig5", fig5), ("fig6", fig6), ("fig7", fig7),
                     ("fig8", fig8), ("fig9", fig9), ("fig10", fig10)):
        if name not in data:
            data[name] = fn()
    rows = []

    def add(fig, claim, paper, reproduced, verdict):
        rows.append((fig, claim, paper, f"{reproduced} [{verdict}]"))

    # Fig. 2
    f2 = data.get("fig2")
    if f2 is None:
        add("2", "rotor-stator noise vs Kaji & Okazaki", "good agreement (qualitative)",
            "rowcouple.noise.fig2_data not available", "not computed")
    else:
        sols = sorted(set(f2["solution"].tolist()))
        amp = np.asarray(f2["amplitude"], float)
        text = (f"{len(amp)} points, solutions {', '.join(map(str, sols))}, amplitude "
                f"{amp.min():.3g}..{amp.max():.3g}; no Kaji & Okazaki data here to compare with")
        add("2", "rotor-stator noise vs Kaji & Okazaki", "good agreement (qualitative)", text,
            "not compared")

    # Configuration I rotor window
    rotor = configuration_I()[MIDDLE]
    w1, w2 = _window_deg(rotor)
    add("3", "rotor cut-on window (lambda = 1)", "-20.3 < beta < 146.4 deg",
        f"{w1:.1f} < beta < {w2:.1f} deg", "agrees" if abs(w1 + 20.3) < 0.05 and abs(w2 - 146.4) < 0.05
        else "differs")

    f3 = data["fig3"]
    nc = _sel(f3, solution="NC")
    ac = _sel(f3, solution="AC")
    b3 = f3["beta_deg"][nc]
    nc_re, ac_re = f3["re"][nc], f3["re"][ac]
    nc_root = nc_re + 1j * f3["im"][nc]
    ac_root = ac_re + 1j * f3["im"][ac]
    k = int(np.argmax(nc_re))
    add("3", "NC (isolated rotor) stable at all beta", "stable at every beta (15 deg steps)",
        f"max Re = {nc_re[k]:.4f} at beta = {b3[k]:g}", "agrees" if np.all(nc_re < 0) else "differs")
    inside = (b3 > w1) & (b3 < w2)
    dev_out = float(np.max(np.abs(ac_root[~inside] - nc_root[~inside])))
    add("3", "AC = NC outside the cut-on window", "identical (decaying waves neglected)",
        f"max |AC - NC| = {dev_out:.1e} over {int((~inside).sum())} subresonant beta",
        "agrees" if dev_out < 1e-12 else "differs")
    unstable = b3[ac_re > 0]
    shift = ac_re[inside] - nc_re[inside]
    add("3", "AC flutter range", "75 <= beta <= 120 deg",
        f"beta {_fmt_betas(unstable)}; max AC Re = {ac_re.max():.4f}; AC more stable than NC at "
        f"beta {_ranges(b3[inside], shift < 0)} (shift {shift.min():+.4f}..{shift.max():+.4f})",
        "agrees" if set(unstable.tolist()) == {75.0, 90.0, 105.0, 120.0} else "differs")

    # Figs. 4 and 5
    f4 = data["fig4"]
    betas4 = np.unique(f4["beta_deg"])
    counts = [int(_sel(f4, beta_deg=b).sum()) for b in betas4]
    add("4", "DC roots per super-resonant beta", "three",
        f"{min(counts)}..{max(counts)} roots at each of {len(betas4)} cut-on beta",
        "agrees" if set(counts) == {3} else "differs")
    rot = f4["row"] == MIDDLE
    st = ~rot
    f5 = data["fig5"]
    ac5 = _sel(f5, solution="AC")
    dc5 = _sel(f5, solution="DC")
    dev = []
    for b in np.unique(f5["beta_deg"][dc5]):
        a = f5["re"][ac5 & _sel(f5, beta_deg=b)] + 1j * f5["im"][ac5 & _sel(f5, beta_deg=b)]
        d = f5["re"][dc5 & _sel(f5, beta_deg=b)] + 1j * f5["im"][dc5 & _sel(f5, beta_deg=b)]
        dev.append(np.min(np.abs(d[:, None] - a[None, :])))
    dev = float(np.max(dev)) if dev else np.nan
    add("4, 5", "rotor group (Im ~ 1) equals AC", "effectively identical",
        f"{int(rot.sum())} rotor-dominated roots, Im {f4['im'][rot].min():.3f}..{f4['im'][rot].max():.3f}; "
        f"max |DC - AC| = {dev:.1e}", "agrees" if dev < 5e-3 else "differs")
    add("4", "stator group just on the stable side", "vertical group, Re slightly < 0",
        f"{int(st.sum())} stator-dominated roots, Re {f4['re'][st].min():.4f}..{f4['re'][st].max():.4f}, "
        f"Im {f4['im'][st].min():.2f}..{f4['im'][st].max():.2f}",
        "agrees" if np.all(f4["re"][st] < 0) and np.all(f4["re"][st] > -0.05) else "differs")
    modes = data["modes4"] if "modes4" in data else fig4_modes()
    stator_in_rotor, rotor_in_stator = modes["stator_in_rotor"], modes["rotor_in_stator"]
    add("4", "rows effectively decoupled (small off-diagonal A)", "decoupled",
        f"mode shapes: stator share of rotor roots <= {stator_in_rotor:.2f}, rotor share of stator "
        f"roots <= {rotor_in_stator:.2f} (the two stators mix with each other: equal roots)",
        "agrees" if max(stator_in_rotor, rotor_in_stator) < 0.25 else "partly")
    if timings and "fig4" in timings:
        add("4", "computing time of the Fig. 4 DC solutions", "about 5 min (80486 PC)",
            f"{timings['fig4']:.1f} s here (the first figure of its process, so the isolated-row "
            f"coefficients are included)", "agrees")

    # Fig. 6
    f6 = data["fig6"]
    dl = np.unique(f6["delta_over_c"])
    def curve(sol):
        m = _sel(f6, solution=sol)
        order = np.argsort(f6["delta_over_c"][m])
        return f6["re"][m][order]
    nc6, ac6, dc6, dca6 = curve("NC"), curve("AC"), curve("DC"), curve("DC_all")
    unst_ac = dl[ac6 > 0]
    add("6", "rotor unstable for delta/c <", "0.31",
        (f"AC unstable for delta/c in {_ranges(dl, ac6 > 0)}; DC (rotor) in {_ranges(dl, dc6 > 0)}; "
         f"max AC Re = {ac6.max():.4f}"),
        "agrees" if unst_ac.size and abs(unst_ac.max() - 0.3) <= 0.03 and unst_ac.min() == 0 else "differs")
    stab = ac6 < nc6
    add("6", "coupling stabilising for delta/c >", "0.8 (destabilising below)",
        f"AC below NC (stabilising) for delta/c in {_ranges(dl, stab)}; above NC for {_ranges(dl, ~stab)}",
        "agrees" if np.all(stab[dl > 0.82]) and not np.any(stab[dl < 0.78]) else "differs")
    add("6", "coupling mostly destabilising", "generally destabilising",
        f"AC less stable than NC at {int((~stab).sum())} of {len(dl)} delta/c; DC_all max Re "
        f"{dca6.max():.4f}", "agrees" if (~stab).mean() > 0.5 else "differs")

    # Fig. 7
    f7 = data["fig7"]
    nc7, ac7 = _sel(f7, solution="NC"), _sel(f7, solution="AC")
    b7 = f7["beta_deg"][nc7]
    stator = configuration_II()[MIDDLE]
    v1, v2 = _window_deg(stator)
    add("7", "stator cut-on window (lambda = 1)", "beta = +-19.2 deg", f"{v1:.1f} < beta < {v2:.1f} deg",
        "agrees" if abs(v2 - 19.2) < 0.05 and abs(v1 + 19.2) < 0.05 else "differs")
    re_nc7, re_ac7 = f7["re"][nc7], f7["re"][ac7]
    add("7", "NC and AC stable", "both stable",
        f"max Re NC = {re_nc7.max():.4f}, AC = {re_ac7.max():.4f}",
        "agrees" if re_nc7.max() < 0 and re_ac7.max() < 0 else "differs")
    less = b7[re_ac7 > re_nc7 + 1e-12]
    add("7", "AC less stable than NC at some beta", "some beta",
        f"beta {_fmt_betas(less)}", "agrees" if less.size else "differs")

    # Fig. 8
    f8 = data["fig8"]
    b8 = np.unique(f8["beta_deg"])
    least = np.array([f8["re"][_sel(f8, beta_deg=b)].max() for b in b8])
    unstable8 = b8[least > 0]
    detail = ", ".join(f"{b:g}: {r:+.4f}" for b, r in zip(b8, least) if b in (10.0, 15.0))
    ok = set(unstable8.tolist()) == {10.0, 15.0}
    partly = 15.0 in unstable8 or 10.0 in unstable8
    add("8", "unstable DC beta (config II)", "10, 15 deg",
        f"{_fmt_betas(unstable8)} (least-stable Re {detail})",
        "agrees" if ok else ("partly" if partly else "differs"))
    far = 0
    for b in b8:
        a = f7["re"][ac7 & _sel(f7, beta_deg=b)] + 1j * f7["im"][ac7 & _sel(f7, beta_deg=b)]
        m = _sel(f8, beta_deg=b)
        far += int(np.sum(np.abs(f8["re"][m] + 1j * f8["im"][m] - a[0]) > 0.05))
    add("8", "several DC roots far from AC", "a number of roots",
        f"{far} of {len(f8['re'])} DC roots farther than 0.05 from the AC root", "agrees" if far else "differs")

    # Fig. 9
    f9 = data["fig9"]
    x = np.unique(f9["frequency_ratio"])
    r_ac = f9["response_ratio"][_sel(f9, solution="AC")]
    r_dc = f9["response_ratio"][_sel(f9, solution="DC")]
    f10 = data["fig10"]
    base = _sel(f10, rotor_solidity=1.5, gap_over_c=0.5)
    pk_ac = float(f10["peak_response_ratio"][base & _sel(f10, solution="AC")][0])
    pk_dc = float(f10["peak_response_ratio"][base & _sel(f10, solution="DC")][0])
    add("9", "AC/NC response ratio at resonance", "about 1.45",
        f"{pk_ac:.3f} (peak over peak; DC {pk_dc:.3f}); {r_ac[np.argmin(np.abs(x - 1.0))]:.3f} at "
        f"omega/omega_u = 1", "agrees" if abs(pk_ac - 1.45) < 0.1 else "differs")
    add("9", "AC/NC response ratio away from resonance", "about 1.2",
        f"{r_ac[0]:.3f} at {x[0]:g}, {r_ac[-1]:.3f} at {x[-1]:g}",
        "agrees" if abs(r_ac[0] - 1.2) < 0.05 and abs(r_ac[-1] - 1.2) < 0.05 else "differs")
    add("9", "DC response equals AC", "essentially identical",
        f"max |DC - AC| ratio = {np.max(np.abs(r_dc - r_ac)):.1e}",
        "agrees" if np.max(np.abs(r_dc - r_ac)) < 0.01 else "differs")

    # Fig. 10
    def pr(sol, name):
        return f10["peak_response_ratio"][_sel(f10, rotor_solidity=sol, solution=name)]
    a155, a145 = pr(1.55, "AC"), pr(1.45, "AC")
    add("10", "solidity 1.55: peak ratio range over gap", "+60% to -15%",
        f"{100 * (a155.max() - 1):+.1f}% to {100 * (a155.min() - 1):+.1f}% (AC); DC "
        f"{100 * (pr(1.55, 'DC').max() - 1):+.1f}% to {100 * (pr(1.55, 'DC').min() - 1):+.1f}%",
        "agrees" if abs(a155.max() - 1.6) < 0.1 and abs(a155.min() - 0.85) < 0.05 else "differs")
    add("10", "solidity 1.45: peak ratio, little variation", "about +13%",
        f"{100 * (a145.mean() - 1):+.1f}% mean, {100 * (a145.min() - 1):+.1f}%..{100 * (a145.max() - 1):+.1f}% (AC)",
        "agrees" if abs(a145.mean() - 1.13) < 0.04 and np.ptp(a145) < 0.1 else "differs")
    return _table(CLAIM_COLUMNS, rows)
