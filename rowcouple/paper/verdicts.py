r"""The claims of Buffum's (1995) Results section, measured here and judged.

The claims themselves are data, in ``rowcouple/paper/paper_claims.csv``
(:func:`claim_table`): figure, claim, the paper's wording, what is measured, the
value to compare with and its tolerance, how the two are judged (:func:`judge`)
and the verdict recorded per variant (held by the tests). A value the paper
states is not written in that file: the file names its entry of the registry of
published values, :mod:`rowcouple.pictures.published`, which the figures draw
from too; the file's own numbers are the thresholds of a judgement (0 for "stable",
the tolerances).

:func:`claims` measures every claim on the figure data of
:mod:`rowcouple.paper.data` (one function per claim, registered in
:data:`_MEASURES`) and gives the reproduction's value and verdict for one variant.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np

from rowcouple.flow.configurations import I_ROTOR, II_STATOR, configuration_I, configuration_II
from rowcouple.pictures import published
from .data import DEFAULT_VARIANT, FIGURES, _table, _variant, _window_deg

__all__ = ["CLAIM_COLUMNS", "VERDICTS", "SHIFT_RESOLUTION", "Claim", "claim_table", "judge", "claims"]

#: Columns of the claims table :func:`claims` returns (and ``claims.csv``).
CLAIM_COLUMNS = ("figure", "claim", "paper", "reproduced", "variant")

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
    """The ``;``-separated values of a cell: numbers, or names of published values.

    A name (``fig9.peak_ratio``) is read from the registry
    :data:`rowcouple.pictures.published.PUBLISHED` and stands for all its numbers.
    """
    out = []
    for item in (x.strip() for x in text.split(";")) if text.strip() else ():
        if item[:1].isalpha():
            out.extend(published.values(item))
        else:
            out.append(float(item))
    return tuple(out)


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

