r"""Write every figure of the paper, its data and the claims table: :func:`write_all`.

``python -m rowcouple figures --out DIR [--variant paper]`` calls :func:`write_all`.
For every figure of the registry :data:`rowcouple.paper.data.FIGURES` it writes

* ``fig2.csv`` .. ``fig10.csv``, the data of :mod:`rowcouple.paper.data` with a header
  row of exactly its columns (:data:`rowcouple.paper.data.COLUMNS`);
* ``fig2.png`` .. ``fig10.png``, drawn by :mod:`rowcouple.pictures.plotting` on the Agg
  canvas (no display, no global backend change); each PNG records the SHA-256 of
  the CSV it was drawn from (:data:`DATA_TAG`);

and then

* ``claims.csv`` (figure, claim, paper, reproduced, variant) from
  :func:`rowcouple.paper.data.claims`: the same bytes on every run;
* ``timings.csv`` (figure, compute_s, draw_s): the seconds, which change every run;
* last, ``manifest.json`` (:mod:`rowcouple.base.atomic`): every file's name, size and
  SHA-256, the command and the version; :func:`check` (``rowcouple figures --check
  DIR``) tells a complete folder from a partial one.

The output directory and every output name in it are checked (:func:`check_out_dir`)
before any work: a name that is a directory, a symbolic link or not a regular file is
refused, so nothing is written outside ``DIR``. Every file is written to a hidden
temporary name and moved into place when complete (:func:`rowcouple.base.atomic.atomic_write`):
a run killed at any point leaves no partial file under a final name, and no manifest.
The figures of one registry group share cached sweeps and are computed, written and
drawn in one worker process (``jobs`` processes, longest group first; the workers die
with the parent, :mod:`rowcouple.base.workers`); a line per figure reports progress on
stderr as it finishes. A coupled-mode run's Fig. 2, whose Mach numbers share no work,
is computed in parts by whichever worker is free and joined in the parent
(:func:`_fig2_parts`): the same file, sooner.
"""

from __future__ import annotations

import contextlib
import csv
import importlib
import io
import os
import sys
import tempfile
import time
from dataclasses import dataclass, field

import numpy as np

from . import data as paper
from . import verdicts

from rowcouple.pictures import plotting
from rowcouple.base import atomic, budget, progress
from rowcouple.base.threads import single_threaded_blas
from rowcouple.base.workers import NoWorkers, map_in_workers

__all__ = ["write_all", "generate", "Run", "check_out_dir", "planned_files", "write_csv", "format_table",
           "summary", "file_sha256", "check", "DATA_TAG", "FIG2_OPTIONS", "TITLES", "TIMING_COLUMNS",
           "MAX_JOBS"]

#: Options passed to :func:`rowcouple.response.noise.fig2_data` (:data:`rowcouple.paper.data.FIG2_OPTIONS`).
FIG2_OPTIONS = paper.FIG2_OPTIONS
#: Title of each figure (from the registry).
TITLES = {name: spec.title for name, spec in paper.FIGURES.items() if spec.columns}
#: Columns of ``timings.csv``.
TIMING_COLUMNS = ("figure", "compute_s", "draw_s")

#: Prefix of the PNG text chunk that records the SHA-256 of the figure's CSV data.
DATA_TAG = "rowcouple data sha256"


#: Most worker processes of a run (the figures come in fewer groups than this).
MAX_JOBS = 64


def file_sha256(path):
    """SHA-256 hex digest of a file's bytes."""
    return atomic.sha256_of(path)


def _fmt(value):
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.10g}"
    return str(value)


def write_csv(path, columns, table):
    """Write ``table`` (dict of equal-length arrays) with a header row of ``columns``.

    Written atomically (:func:`rowcouple.base.atomic.atomic_write`): complete or not at all."""
    n = len(table[columns[0]]) if columns else 0

    def write(fh):
        w = csv.writer(fh)
        w.writerow(columns)
        for i in range(n):
            w.writerow([_fmt(table[c][i]) for c in columns])
    folder, name = os.path.split(os.fspath(path))
    atomic.atomic_write(folder or ".", name, write, text=True)
    return path


def format_table(table, columns):
    """The claims (or any) table as aligned text columns."""
    cols = [[str(c)] + [str(v) for v in table[c]] for c in columns]
    widths = [max(len(s) for s in col) for col in cols]
    lines = []
    for i in range(len(cols[0])):
        lines.append("  ".join(col[i].ljust(w) for col, w in zip(cols, widths)).rstrip())
        if i == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


# ------------------------------------------------------------ output directory
def planned_files(out_dir):
    """Every file :func:`write_all` writes into ``out_dir``, in the order it lists them."""
    names = []
    for name in paper.COLUMNS:
        names += [f"{name}.csv", f"{name}.png"]
    return [os.path.join(out_dir, n) for n in names + ["claims.csv", "timings.csv"]]


def check_out_dir(out_dir):
    """Make sure ``out_dir`` is (or can be made) a writable directory, before any work.

    Creates it (and its parents) if missing, then writes and removes a probe file,
    so a read-only directory is found here and not after the computation (a test of
    the permission bits alone would pass for root); then checks that every output
    name (:func:`planned_files` and the manifest) is free or a regular file it may
    replace. Returns the path.

    Raises
    ------
    ValueError
        ``out_dir`` is empty, is a file, lies under a file, or cannot be created
        or written, or an output name in it is a directory, a symbolic link or not
        a regular file; the message names the path and the reason.
    """
    path = os.fspath(out_dir) if out_dir is not None else ""
    if not str(path).strip():
        raise ValueError("the output directory (--out) is empty: give a directory to write the figures into")
    if os.path.exists(path) and not os.path.isdir(path):
        raise ValueError(f"the output directory {path!r} is a file, not a directory")
    parent = os.path.abspath(path)
    while not os.path.exists(parent):
        parent = os.path.dirname(parent)
    if not os.path.isdir(parent):
        raise ValueError(f"cannot create the output directory {path!r}: {parent!r} is a file")
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"cannot create the output directory {path!r}: {exc.strerror or exc}") from None
    try:
        with tempfile.NamedTemporaryFile(dir=path, prefix=".rowcouple-write-test-"):
            pass
    except OSError as exc:
        raise ValueError(f"cannot write into the output directory {path!r}: {exc.strerror or exc}") from None
    for name in [os.path.basename(p) for p in planned_files(path)] + [atomic.MANIFEST]:
        atomic.check_target(path, name)
    return path


# ------------------------------------------------------------------ one group
def _draw(spec, table):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=spec.size, constrained_layout=True)
    FigureCanvasAgg(fig)
    if "." in spec.draw:  # a module's own whole-figure drawing, e.g. "schematic.gallery_draw"
        module, name = spec.draw.split(".")
        getattr(importlib.import_module(f"rowcouple.pictures.{module}"), name)(table, fig, **spec.draw_options)
        fig.suptitle(spec.title, fontsize=10)
        return fig
    draw = getattr(plotting, spec.draw)
    if spec.panels > 1:
        draw(table, [fig.add_subplot(1, spec.panels, k + 1) for k in range(spec.panels)], **spec.draw_options)
        fig.suptitle(spec.title, fontsize=10)
    else:
        draw(table, fig.add_subplot(1, 1, 1), title=spec.title, **spec.draw_options)
    return fig


def _write_figure(spec, table, out_dir):
    """CSV, then the PNG that names the CSV's SHA-256; returns the two paths."""
    csv_path = write_csv(os.path.join(out_dir, f"{spec.name}.csv"), spec.columns, table)
    # the PNG names the data it was drawn from, so a stale image can be detected
    image = io.BytesIO()
    _draw(spec, table).savefig(image, format="png", dpi=130,
                               metadata={"Description": f"{DATA_TAG} {file_sha256(csv_path)}"})
    png_path = atomic.atomic_write(out_dir, f"{spec.name}.png", lambda fh: fh.write(image.getvalue()))
    return [csv_path, png_path]


#: Least seconds between two progress lines of one figure on stderr (a long figure
#: reports at least this often; :mod:`rowcouple.base.progress`).
PROGRESS_INTERVAL_S = 10.0


def _progress_line(name, t0):
    def write(line):
        print(f"  {name:5s} ...   {time.perf_counter() - t0:5.0f} s: {line}", file=sys.stderr, flush=True)
    return write


def _print_fig2_note(variant, options):
    """Say on stderr what Fig. 2 of ``variant`` leaves out (:func:`rowcouple.paper.data.fig2_note`), if anything."""
    note = paper.fig2_note(variant, **options.get("fig2", {}))
    if note:
        print(f"  fig2  note: {note}", file=sys.stderr, flush=True)


def _print_done(name, compute_s, draw_s, what="data"):
    print(f"  {name:5s} done: {compute_s:5.1f} s {what}, {draw_s:4.1f} s drawing -> {name}.csv, {name}.png",
          file=sys.stderr, flush=True)


def _group_task(groups, variant, out_dir, options, verbose, reuse):
    """Compute, write and draw every figure of the registry groups ``groups`` (a tuple), one
    after the other in one worker: they share the isolated rows' cache."""
    data, timings, written = {}, {}, []
    specs = [spec for g in groups for spec in paper.FIGURES.values() if spec.group == g]
    # the figures' work is fixed and announced (minutes for --modes): no work budget
    with single_threaded_blas(), budget.lifted():
        for spec in specs:
            t0 = time.perf_counter()
            if spec.name in reuse:
                table = reuse[spec.name]
            else:
                if verbose and spec.name == "fig2":
                    _print_fig2_note(variant, options)
                with (progress.reporting(_progress_line(spec.name, t0), PROGRESS_INTERVAL_S) if verbose
                      else contextlib.nullcontext()):
                    table = spec.data(variant=variant, **options.get(spec.name, {}))
            data[spec.name] = table
            t1 = time.perf_counter()
            if not spec.columns:
                continue
            written += _write_figure(spec, table, out_dir)
            t2 = time.perf_counter()
            timings[spec.name] = (t1 - t0, t2 - t1)
            if verbose:
                _print_done(spec.name, t1 - t0, t2 - t1)
    return data, timings, written


#: In a coupled-mode run with several jobs, Fig. 2's Mach sweep is cut into this many
#: contiguous parts per job, and its gap sweep is one more (:func:`_fig2_parts`).
FIG2_PARTS_PER_JOB = 4
#: The tasks of a split run handed out first, longest first (measured, ``--modes 4``:
#: Figs. 3-5 then Fig. 6 in one worker about 56 s, Figs. 7-10 45 s); Fig. 2's parts follow, then
#: the other groups, the gap sweep last. Figs. 3-5 and Fig. 6 share one worker: Fig. 6's
#: cascades include all of Fig. 4's (its IBPAs are among Fig. 6's and no cascade depends on
#: the gap), and Fig. 4, first, is still timed cold for its claim.
_SPLIT_ORDER = (("I", "I-gap"), ("II",))


def _fig2_parts(variant, jobs, fig2_options):
    """The option sets of Fig. 2's parts, or None when it is computed whole.

    A coupled-mode Fig. 2 (minutes of work: every Mach number has its own scattered
    waves' cascades, shared with no other) is split when several jobs run: its Mach sweep
    into :data:`FIG2_PARTS_PER_JOB` contiguous parts per job, the highest Mach numbers
    (the largest cascades) first, and its gap sweep (one Mach number) as a last part,
    each computed in whichever worker is free. Each part's rows are those of its Mach
    numbers in the whole computation, so the parts joined in Mach order are Fig. 2 itself
    (``tests/test_figures_parts.py``). The one-wave model's Fig. 2 takes seconds and is
    not split.
    """
    if jobs < 2 or paper._couple_options(variant).get("modes") is None:
        return None
    from rowcouple.response import noise

    machs = fig2_options.get("machs")
    machs = np.ravel(noise.fig2_machs() if machs is None else np.asarray(machs, float))
    n = max(1, min(FIG2_PARTS_PER_JOB * jobs, machs.size))
    parts = [dict(fig2_options, machs=chunk, gaps=[]) for chunk in np.array_split(machs, n)]
    return parts + [dict(fig2_options, machs=[])]


def join_fig2(tables):
    """Fig. 2's table from its parts' tables, in the order of :func:`_fig2_parts`."""
    tables = [t for t in tables if len(t["solution"])]
    return {c: np.concatenate([np.asarray(t[c], dtype=object if c == "solution" else float) for t in tables])
            for c in paper.COLUMNS["fig2"]}


def _part_task(name, variant, options, verbose, label):
    """Compute one part of figure ``name`` (in a worker): (table, seconds)."""
    with single_threaded_blas(), budget.lifted():
        t0 = time.perf_counter()
        with (progress.reporting(_progress_line(label, t0), PROGRESS_INTERVAL_S) if verbose
              else contextlib.nullcontext()):
            table = paper.FIGURES[name].data(variant=variant, **options)
        return table, time.perf_counter() - t0


def _task(kind, *args):
    """One task of a run: a registry group (:func:`_group_task`) or a part of a figure (:func:`_part_task`)."""
    return (_group_task if kind == "group" else _part_task)(*args)


def _compute(jobs, variant, out_dir, options, verbose, reuse):
    groups = list(dict.fromkeys(spec.group for spec in paper.FIGURES.values()))
    parts = None if "fig2" in reuse else _fig2_parts(variant, jobs, options.get("fig2", {}))

    def group_task(members):
        return ("group", members, variant, out_dir, options, verbose,
                {k: v for k, v in reuse.items() if paper.FIGURES[k].group in members})

    labels = [] if parts is None else [f"fig2 {k + 1}/{len(parts)}" for k in range(len(parts))]
    if parts is None:
        tasks = [group_task((g,)) for g in groups]
    else:
        first = [t for t in (tuple(g for g in task if g in groups) for task in _SPLIT_ORDER) if t]
        taken = set().union(*first, {paper.FIGURES["fig2"].group})
        part_tasks = [("part", "fig2", variant, o, verbose, lab) for o, lab in zip(parts, labels)]
        # the Mach sweep's parts highest Mach first, the gap sweep last
        tasks = ([group_task(t) for t in first] + part_tasks[-2::-1]
                 + [group_task((g,)) for g in groups if g not in taken] + part_tasks[-1:])
        if verbose:
            _print_fig2_note(variant, options)
            print(f"  fig2  in {len(parts)} parts: the Mach sweep in {len(parts) - 1}, the gap sweep",
                  file=sys.stderr, flush=True)
    results = []
    if jobs > 1:
        try:
            results = map_in_workers(min(jobs, len(tasks)), _task, tasks)
        except NoWorkers as exc:  # no processes available (not an error of a figure)
            print(f"note: running serially ({exc})", file=sys.stderr)
            results = []
    if not results:
        results = [_task(*t) for t in tasks]
    data, timings, written = {}, {}, []
    pieces = {}                                     # Fig. 2's parts by label
    for t, res in zip(tasks, results):
        if t[0] == "part":
            pieces[t[5]] = res
            continue
        d, tm, w = res
        data.update(d)
        timings.update(tm)
        written += w
    if pieces:
        # the parts back in Mach order, the gap sweep last
        table = join_fig2([pieces[lab][0] for lab in labels])
        seconds = sum(res[1] for res in pieces.values())
        t1 = time.perf_counter()
        data["fig2"] = table
        written += _write_figure(paper.FIGURES["fig2"], table, out_dir)
        timings["fig2"] = (seconds, time.perf_counter() - t1)
        if verbose:
            _print_done("fig2", seconds, timings["fig2"][1], f"data (its {len(parts)} parts)")
    order = {p: k for k, p in enumerate(planned_files(out_dir))}
    return data, timings, sorted(written, key=order.get)


# ------------------------------------------------------------------ the run
@dataclass
class Run:
    """What :func:`generate` did: ``written`` files, figure ``data`` (for reuse, e.g.
    by the tests), ``timings`` {figure: (compute_s, draw_s)}, the ``claims`` table,
    the ``variant``, the files that existed before (``overwritten``), the wall time and
    the path of the ``manifest`` (written last; not in ``written``)."""

    written: list
    data: dict
    timings: dict
    claims: dict
    variant: str
    overwritten: list
    wall: float
    manifest: str = field(default="")


def _command(out_dir, jobs, variant):
    """The command line equivalent to a :func:`generate` call (recorded in the manifest)."""
    model = [] if variant == paper.DEFAULT_VARIANT else (
        ["--modes", variant[len("modes"):]] if variant.startswith("modes") else ["--variant", variant])
    return ["rowcouple", "figures", "--out", os.fspath(out_dir), "--jobs", str(jobs), *model]


def generate(out_dir, *, jobs: int = 2, fig2_options=None, verbose: bool = True,
             variant: str = paper.DEFAULT_VARIANT, reuse=None, command=None) -> Run:
    """Compute every figure, write PNG and CSV files, the claims and the timings.

    Parameters
    ----------
    out_dir : str or path
        Output directory (created if needed; checked before any work).
    jobs : int, optional
        Worker processes, >= 1 (1 = serial).
    fig2_options : dict, optional
        Passed to :func:`rowcouple.response.noise.fig2_data` (default :data:`FIG2_OPTIONS`).
    verbose : bool, optional
        Progress lines on stderr, then the claims summary and the wall time.
    variant : str, optional
        Key of :data:`rowcouple.paper.data.VARIANTS` (``"faithful"`` or ``"paper"``).
    reuse : dict, optional
        Tables already computed for this variant (or variant-independent, such as
        Fig. 2), keyed by figure name: written and drawn, not recomputed.
    command : list of str, optional
        The command recorded in the manifest (default: the equivalent ``rowcouple
        figures`` line).

    Returns
    -------
    Run

    Notes
    -----
    Everything about ``out_dir`` that can be checked is checked before any work
    (:func:`check_out_dir`); then the old manifest is removed, the files are written
    atomically as they are done, and the new manifest is written last.
    """
    t0 = time.perf_counter()
    if isinstance(jobs, bool) or not isinstance(jobs, (int, np.integer)) or not 1 <= jobs <= MAX_JOBS:
        raise ValueError(f"jobs must be a whole number 1..{MAX_JOBS}, got {jobs!r}")
    variant = paper._variant(variant)
    out_dir = check_out_dir(out_dir)
    # a coupled-mode variant's waves checked against the supported domain before any work
    if verbose and paper._couple_options(variant).get("modes") is not None:
        print(f"checking every wave of the {variant} model against the supported domain ...", file=sys.stderr,
              flush=True)
    paper.check_variant(variant)
    overwritten = [p for p in planned_files(out_dir) if os.path.exists(p)]
    atomic.start_run(out_dir)  # from here on the folder has no manifest: it is partial
    if verbose:
        if overwritten:
            print(f"note: overwriting {len(overwritten)} existing files in {out_dir}", file=sys.stderr)
        print(f"computing the figures ({variant} model) with jobs={jobs} ...", file=sys.stderr, flush=True)
    options = {"fig2": dict(FIG2_OPTIONS if fig2_options is None else fig2_options)}
    reuse = dict(reuse or {})
    unknown = set(reuse) - set(paper.FIGURES)
    if unknown:
        raise ValueError(f"reuse: unknown figure names {sorted(unknown)}; valid: {list(paper.FIGURES)}")
    try:
        data, timings, written = _compute(int(jobs), variant, out_dir, options, verbose, reuse)
        first = {k: v[0] for k, v in timings.items()}
        with budget.lifted():
            table = verdicts.claims(data, first, variant=variant)
    except BaseException:  # Ctrl-C, a failed figure: the workers are gone, so are their .part files
        atomic.remove_parts(out_dir)
        raise
    written.append(write_csv(os.path.join(out_dir, "claims.csv"), verdicts.CLAIM_COLUMNS, table))
    wall = time.perf_counter() - t0
    rows = {"figure": [], "compute_s": [], "draw_s": []}
    for name in paper.COLUMNS:
        if name in timings:
            rows["figure"].append(name)
            rows["compute_s"].append(round(timings[name][0], 3))
            rows["draw_s"].append(round(timings[name][1], 3))
    rows["figure"].append("total")
    rows["compute_s"].append(round(wall, 3))
    rows["draw_s"].append("")
    written.append(write_csv(os.path.join(out_dir, "timings.csv"), TIMING_COLUMNS, rows))
    manifest = atomic.write_manifest(
        out_dir, [os.path.basename(p) for p in written], variant=variant,
        command=_command(out_dir, jobs, variant) if command is None else command,
        version=importlib.import_module("rowcouple").__version__)
    run = Run(written, data, timings, table, variant, overwritten, wall, manifest)
    if verbose:
        print(summary(run, os.path.join(out_dir, "claims.csv")))
        print(f"\ntotal wall time {wall:.1f} s with jobs={jobs} (seconds per figure in "
              f"{os.path.join(out_dir, 'timings.csv')})")
    return run


def write_all(out_dir, *, jobs: int = 2, fig2_options=None, verbose: bool = True,
              variant: str = paper.DEFAULT_VARIANT):
    """:func:`generate`, returning the list of files written (figure order, then
    ``claims.csv`` and ``timings.csv``)."""
    return generate(out_dir, jobs=jobs, fig2_options=fig2_options, verbose=verbose, variant=variant).written


def check(out_dir):
    """Whether ``out_dir`` holds a complete run: the problems found (an empty list if complete).

    Every file the manifest lists must be there, a regular file with its size and
    SHA-256; the manifest must list every file a run writes (:func:`planned_files`).

    Raises
    ------
    ValueError
        ``out_dir`` is not a directory or has no readable manifest (a run that did
        not finish, or not an output folder).
    """
    problems = atomic.verify_manifest(out_dir)
    listed = {item.get("name") for item in atomic.read_manifest(out_dir)["files"] if isinstance(item, dict)}
    problems += [f"{os.path.basename(p)}: not in the manifest" for p in planned_files(out_dir)
                 if os.path.basename(p) not in listed]
    return problems


def summary(run, claims_path=None, width=100):
    """The claims in a few readable lines: counts per verdict, then every claim that
    is not reproduced (figure, claim, the paper's value), each cut to ``width``."""
    seen = list(run.claims["verdict"])
    counts = {v: seen.count(v) for v in verdicts.VERDICTS if v in seen}
    head = ", ".join(f"{n} {v}" for v, n in counts.items())
    lines = [f"claims of the paper ({run.variant} model): {head} (of {len(seen)})"]
    for fig, claim, pap, verdict in zip(run.claims["figure"], run.claims["claim"], run.claims["paper"],
                                        seen):
        if verdict in ("differs", "partly"):
            line = f"  {verdict:8s} Fig. {fig:5s} {claim} (paper: {pap})"
            lines.append(line if len(line) <= width else line[:width - 3] + "...")
    if claims_path:
        lines.append(f"the values of every claim: {claims_path}")
    return "\n".join(lines)


# ------------------------------------------------------------- README gallery
#: Markers around the generated gallery section of README.md.
GALLERY_BEGIN = "<!-- gallery: generated by tools/make_gallery.py from the claims.csv files; do not edit -->"
GALLERY_END = "<!-- gallery end -->"
#: Figures shown faithful and reconstructed side by side.
SIDE_BY_SIDE = ("fig3", "fig6")


def read_claims(path):
    """A written ``claims.csv`` as a list of dicts (one per claim)."""
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _cell(text):
    return str(text).replace("|", r"\|")


def card(claims_rows, name):
    """One-line reproduction card of figure ``name`` from a written claims table:
    the paper's claim, this package's value, and the verdict."""
    ids = {(c.figure, c.claim): c for c in verdicts.claim_table().values()}
    for row in claims_rows:
        c = ids.get((row["figure"], row["claim"]))
        if c is not None and c.card == name:
            text = row["reproduced"]
            value, verdict = text[:text.rindex(" [")], text[text.rindex("[") + 1:-1]
            return _cell(f"*{row['claim']}* — paper: {row['paper']}; here: {value} — **{verdict}**")
    return ""


def gallery_markdown(faithful_claims, paper_claims, root="docs/figures"):
    """The README gallery section (between :data:`GALLERY_BEGIN` and :data:`GALLERY_END`)
    from the rows of the faithful and the reconstructed ``claims.csv``."""
    names = list(paper.PAPER_FIGURES)
    lines = [GALLERY_BEGIN, "", "| | | |", "|---|---|---|"]
    for k in range(0, len(names), 3):
        row = names[k:k + 3]
        lines.append("| " + " | ".join(f"![Fig. {n[3:]}]({root}/{n}.png)" for n in row) + " |")
        lines.append("| " + " | ".join(paper.FIGURES[n].caption for n in row) + " |")
        lines.append("| " + " | ".join(card(faithful_claims, n) for n in row) + " |")
    pictures = list(paper.PICTURES)
    if pictures:
        lines += ["", "The model itself, drawn from the same code (no claim of the paper to compare with):",
                  "", "| " + " | ".join(" " for _ in pictures) + " |",
                  "|" + "---|" * len(pictures),
                  "| " + " | ".join(f"![{paper.FIGURES[n].caption}]({root}/{n}.png)" for n in pictures) + " |",
                  "| " + " | ".join(paper.FIGURES[n].caption for n in pictures) + " |"]
    lines += ["", "Faithful and reconstructed, side by side: the left column is the faithful model "
              "(the paper's method as it states it, every wave referred to the reference blade's "
              "leading edge; the default), the right column the labelled reconstruction of the program "
              "behind the published figures (`rowcouple figures --variant paper`: the downstream-running "
              "acoustic waves referred to the trailing edge), a hypothesis about that program, not a "
              "correction of the physics.", "",
              "| faithful (default) | reconstruction (`--variant paper`) |", "|---|---|"]
    for n in SIDE_BY_SIDE:
        cap = paper.FIGURES[n].caption
        lines.append(f"| ![{cap}, faithful]({root}/{n}.png) | ![{cap}, reconstructed]({root}/paper/{n}.png) |")
        lines.append(f"| {cap}, faithful | {cap}, reconstruction |")
        lines.append(f"| {card(faithful_claims, n)} | {card(paper_claims, n)} |")
    lines += ["", GALLERY_END]
    return "\n".join(lines)


def update_readme(readme, faithful_claims_csv, paper_claims_csv, root="docs/figures"):
    """README text with its gallery section regenerated from the two claims files."""
    with open(readme, encoding="utf-8") as fh:
        text = fh.read()
    if GALLERY_BEGIN not in text or GALLERY_END not in text:
        raise ValueError(f"{readme} has no gallery markers ({GALLERY_BEGIN!r} ... {GALLERY_END!r})")
    head, rest = text.split(GALLERY_BEGIN, 1)
    _, tail = rest.split(GALLERY_END, 1)
    section = gallery_markdown(read_claims(faithful_claims_csv), read_claims(paper_claims_csv), root)
    return head + section + tail
