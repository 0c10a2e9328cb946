"""Command line interface: ``rowcouple demo`` and ``rowcouple figures``.

``python -m rowcouple`` runs the same :func:`main`.

* ``rowcouple demo`` prints the LINSUB-style 5 x 5 coefficient table of the
  isolated rotor of Buffum's configuration I (s/c = 1/1.4, stagger 60 deg,
  M = 0.8, reduced frequency 1, inter-blade phase angle 90 deg) and the
  inter-blade phase angles at which an acoustic mode is resonant.
* ``rowcouple figures --out DIR [--variant paper | --modes K] [--jobs N]`` writes
  the paper's figures into ``DIR`` (:mod:`rowcouple.paper.figures`); ``--modes K`` with
  the coupled-mode model of order K (:func:`rowcouple.paper.data.modes_variant`).
  Every file is written atomically and ``DIR/manifest.json`` last;
  ``rowcouple figures --check DIR`` verifies a folder against its manifest.
* ``rowcouple --version``.

Every bad argument is reported as one ``rowcouple: error:`` line with exit code 2
(never a traceback); a command that cannot run exits with 1; Ctrl-C (or SIGTERM,
SIGHUP) stops the command with one line, its worker processes with it, and exit
code 130 (128 + the signal number for the others).

The figure machinery (:mod:`rowcouple.paper.data`, :mod:`rowcouple.paper.figures`, matplotlib)
is imported inside the commands, so ``rowcouple --help`` starts quickly.
"""

from __future__ import annotations

import argparse
import importlib
import os
import re
import signal
import sys
import textwrap
from collections.abc import Sequence

PROG = "rowcouple"

# Configuration I, isolated rotor (Buffum 1995).
CONFIG_I_ROTOR = {
    "space_chord": 1.0 / 1.4,
    "stagger_deg": 60.0,
    "mach": 0.8,
    "reduced_frequency": 1.0,
    "ibpa_deg": 90.0,
}

# Rows of the table are the responses, columns the excitations.
# The table's labels are linsub's (the package import has loaded linsub already).
from .isolated.linsub import COLUMNS as COLUMN_LABELS  # noqa: E402
from .isolated.linsub import ROWS as ROW_LABELS  # noqa: E402


class CommandError(Exception):
    """A failure to report as one line, with a given exit code."""

    def __init__(self, message: str, code: int = 1):
        super().__init__(message)
        self.code = code


#: Shown instead of ``nan``: a coefficient of a wave that does not propagate.
NOT_AVAILABLE = "n/a"


def _format_number(z) -> str:
    """Format a real or complex number with 5 significant digits (NaN as ``n/a``)."""
    z = complex(z)
    if z != z:  # NaN: the coefficient of a cut-off (sub-resonant) acoustic wave
        return NOT_AVAILABLE
    if z.imag == 0.0:
        return f"{z.real:.5g}"
    return f"{z.real:.5g}{z.imag:+.5g}j"


def format_table(table) -> str:
    """Lay out a 5 x 5 coefficient table with the LINSUB row and column labels.

    Parameters
    ----------
    table : array_like, shape (5, 5)
        Coefficients; rows are responses (force, moment, wake, up wave, down
        wave), columns are excitations (bending, torsion, wake, wave up, wave
        down). Real or complex.

    Returns
    -------
    str
        The table, one line per row, every entry with 5 significant digits.
    """
    rows = [list(row) for row in table]
    if len(rows) != len(ROW_LABELS) or any(len(r) != len(COLUMN_LABELS) for r in rows):
        raise ValueError(
            f"expected a {len(ROW_LABELS)}x{len(COLUMN_LABELS)} table, "
            f"got {len(rows)} rows of lengths {[len(r) for r in rows]}"
        )
    cells = [[_format_number(z) for z in row] for row in rows]
    width = max(len(c) for c in (*COLUMN_LABELS, *(c for row in cells for c in row)))
    label_width = max(len(label) for label in ROW_LABELS)
    lines = [" " * label_width + "".join(f"  {c:>{width}}" for c in COLUMN_LABELS)]
    for label, row in zip(ROW_LABELS, cells):
        lines.append(f"{label:<{label_width}}" + "".join(f"  {c:>{width}}" for c in row))
    return "\n".join(lines)


#: The ``demo`` option of each parameter of :func:`rowcouple.isolated.linsub.linsub_table`.
DEMO_OPTIONS = {
    "space_chord": "--space-chord",
    "stagger_deg": "--stagger",
    "mach": "--mach",
    "reduced_frequency": "--reduced-frequency",
    "ibpa_deg": "--ibpa",
}


def _with_option(exc: ValueError) -> str:
    """The message of a library error, led by the demo option of the parameter it names."""
    from .base.domain import OVERRIDE_HINT

    # the library's hint names the Python keyword; here it is the option
    message = str(exc).replace(OVERRIDE_HINT, " (pass --allow-large to compute it anyway)")
    message = message.replace("allow_large=True", "--allow-large")
    parameter = getattr(exc, "parameter", None)
    # the demo's collocation points and modes follow from its reduced frequency
    parameter = {"n_points": "reduced_frequency", "n_modes": "reduced_frequency"}.get(parameter, parameter)
    if parameter not in DEMO_OPTIONS:
        found = re.search(r"\b(" + "|".join(DEMO_OPTIONS) + r")\b", message)
        parameter = found.group(1) if found else None
    return f"{DEMO_OPTIONS[parameter]}: {message}" if parameter else message


def run_demo(
    space_chord: float,
    stagger_deg: float,
    mach: float,
    reduced_frequency: float,
    ibpa_deg: float,
    allow_large: bool = False,
) -> int:
    """Print the isolated-cascade table and the resonant inter-blade phase angles."""
    from .isolated.linsub import linsub_table, resonant_ibpa_deg

    try:
        table = linsub_table(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg,
                             allow_large=allow_large)
        resonant = resonant_ibpa_deg(space_chord, stagger_deg, mach, reduced_frequency)
    except ValueError as exc:
        raise CommandError(_with_option(exc), code=2) from None

    print(
        "Isolated flat-plate cascade (LINSUB): "
        f"s/c = {space_chord:.5g}, stagger = {stagger_deg:.5g} deg, "
        f"M = {mach:.5g}, lambda = {reduced_frequency:.5g}, "
        f"IBPA = {ibpa_deg:.5g} deg"
    )
    print(format_table(table))
    window = _as_list(resonant)
    # + 0.0 turns a negative zero into 0 (no "-0" in the output)
    angles = ", ".join(f"{a + 0.0:.5g}" for a in window)
    print(f"Resonant IBPAs [deg]: {angles if angles else 'none'}")
    if any(complex(z) != complex(z) for row in table for z in row):
        inside = ("outside the cut-on window " + " < beta < ".join(f"{a + 0.0:.5g}" for a in window)
                  if len(window) == 2 else "outside the cut-on window")
        print(textwrap.fill(
            f"{NOT_AVAILABLE}: at IBPA = {ibpa_deg:.5g} deg ({inside} deg) the acoustic waves are "
            "sub-resonant: they decay instead of travelling up or down, so there is no wave up or "
            "down to excite the cascade or to be scattered by it. LINSUB leaves these coefficients "
            "undefined, and the coupled model (like the paper's) drops decaying waves.", width=88))
    return 0


def _as_list(values) -> list:
    try:
        return [float(v) for v in values]
    except TypeError:  # a single number
        return [float(values)]


def run_figures(out_dir: str, jobs: int = 2, variant: str = "faithful") -> int:
    """Write the paper's figures, their data and the claims table into ``out_dir``.

    The directory and every output name in it are checked before any work (a
    ValueError, exit code 2, if it is empty, a file, under a file or not writable,
    or an output name is a directory or a symbolic link)."""
    figures = importlib.import_module("rowcouple.paper.figures")
    command = [PROG, *sys.argv[1:]] if _ARGV is None else [PROG, *_ARGV]
    run = figures.generate(out_dir, jobs=jobs, variant=variant, command=command)
    print(f"wrote {len(run.written)} files and {os.path.basename(run.manifest)} to {out_dir}")
    return 0


def run_check(out_dir: str) -> int:
    """Verify ``out_dir`` against its manifest: 0 and one line if complete, else 1."""
    figures = importlib.import_module("rowcouple.paper.figures")
    if not os.path.isdir(out_dir):
        raise ValueError(f"--check: {out_dir!r} is not a directory")
    try:
        problems = figures.check(out_dir)
    except ValueError as exc:  # no readable manifest: not a complete run
        raise CommandError(str(exc), code=1) from None
    if problems:
        shown = "; ".join(problems[:5]) + (f"; and {len(problems) - 5} more" if len(problems) > 5 else "")
        raise CommandError(f"{out_dir} is not a complete run ({len(problems)} problems): {shown}", code=1)
    record = importlib.import_module("rowcouple.base.atomic").read_manifest(out_dir)
    print(f"{out_dir}: complete ({len(record['files'])} files as in its manifest; rowcouple "
          f"{record.get('version')}, {record.get('variant', '?')} model)")
    return 0


#: Most ``--jobs`` (:data:`rowcouple.paper.figures.MAX_JOBS`, held equal by a test).
MAX_JOBS = 64


def _jobs(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number 1..{MAX_JOBS}, got {text!r}") from None
    if not 1 <= value <= MAX_JOBS:
        shown = text if len(text) <= 24 else text[:21] + "..."
        raise argparse.ArgumentTypeError(f"must be a whole number 1..{MAX_JOBS}, got {shown}")
    return value


#: Largest K of ``figures --modes K`` (:data:`rowcouple.paper.data.MAX_FIGURE_MODES`, held
#: equal by a test; spelled out so that the parser does not import the figure machinery).
MAX_MODES = 8


def _modes(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number 0..{MAX_MODES}, got {text!r}") from None
    if not 0 <= value <= MAX_MODES:
        raise argparse.ArgumentTypeError(f"must be a whole number 0..{MAX_MODES}, got {value}")
    return value


def _version() -> str:
    return importlib.import_module("rowcouple").__version__


class _Parser(argparse.ArgumentParser):
    """An argument parser whose every error is one line (and exit code 2)."""

    def error(self, message):
        message = " ".join(str(message).split())
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog=PROG,
        description=(
            "Blade row interaction effects on flutter and forced response "
            "(Buffum 1995)."
        ),
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {_version()}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    demo = sub.add_parser(
        "demo",
        help="print the isolated rotor's LINSUB table (configuration I)",
        description=(
            "Print the LINSUB-style 5x5 coefficient table of an isolated flat-plate "
            "cascade and its resonant inter-blade phase angles. The defaults are the "
            "rotor of configuration I."
        ),
    )
    c = CONFIG_I_ROTOR
    demo.add_argument("--space-chord", type=_number, default=c["space_chord"],
                      help="space/chord ratio s/c [-] (default: 1/1.4)")
    demo.add_argument("--stagger", dest="stagger_deg", type=_number,
                      default=c["stagger_deg"], help="stagger angle [deg] (default: 60)")
    demo.add_argument("--mach", type=_number, default=c["mach"],
                      help="relative inlet Mach number [-] (default: 0.8)")
    demo.add_argument("--reduced-frequency", type=_number, default=c["reduced_frequency"],
                      help="reduced frequency lambda, based on chord [-] (default: 1)")
    demo.add_argument("--ibpa", dest="ibpa_deg", type=_number, default=c["ibpa_deg"],
                      help="inter-blade phase angle [deg] (default: 90)")
    demo.add_argument("--allow-large", action="store_true",
                      help="lift the work limits (reduced frequency <= 100, collocation points, "
                           "modes); the computation may then take minutes and gigabytes")

    fig = sub.add_parser(
        "figures",
        help="write the paper's figures, their data and the claims table",
        description=(
            "Write Figs. 2-10 of the paper (PNG and CSV), claims.csv (every claim of the "
            "paper with this package's value and verdict) and timings.csv into DIR. "
            "Takes about 12 s of CPU: some 8 s with 2 jobs on an idle 2-core machine, "
            "1-2 minutes on a loaded laptop; one line per figure reports progress. "
            "Existing files of these names in DIR are overwritten (the command says so); each "
            "file is written whole or not at all, and DIR/manifest.json (names, sizes, SHA-256, "
            "command, version) last: 'rowcouple figures --check DIR' tells a complete folder "
            "from an interrupted one. Ctrl-C stops the run and its workers (exit code 130)."
        ),
    )
    fig.add_argument("--out", default="figures", metavar="DIR",
                     help="output directory, created if needed (default: figures); every file is "
                          "written atomically, manifest.json last")
    fig.add_argument("--check", default=None, metavar="DIR",
                     help="compute nothing: verify that DIR holds a complete run (every file of its "
                          "manifest, with its size and SHA-256); exit 0 if so, else 1")
    fig.add_argument("--jobs", type=_jobs, default=2, metavar="N",
                     help=f"worker processes 1..{MAX_JOBS}, 1 = serial (default: 2)")
    model = fig.add_mutually_exclusive_group()
    model.add_argument("--variant", choices=("faithful", "paper"), default="faithful",
                       help="faithful: the paper's method as stated (default); paper: the labelled "
                            "reconstruction of the published figures (rowcouple.coupling.reference_points)")
    model.add_argument("--modes", type=_modes, default=None, metavar="K",
                       help="beyond the paper's single mode: the coupled-mode model keeping every "
                            f"scattered wave up to order K (0..{MAX_MODES}) with its decaying waves; "
                            "same files and columns (slower: about 30 s at K = 2, 1.5 minutes at K = 4, with 2 jobs)")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``rowcouple`` command; return its exit code.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments without the program name; ``sys.argv[1:]`` when omitted.

    Returns
    -------
    int
        0 on success, 2 for invalid input (reported as one ``rowcouple: error:``
        line), 1 when a command cannot run.
    """
    global _ARGV
    args = build_parser().parse_args(argv)
    _ARGV = None if argv is None else list(argv)
    workers = importlib.import_module("rowcouple.base.workers")
    try:
        with workers.interrupt_signals():
            if args.command == "demo":
                return run_demo(args.space_chord, args.stagger_deg, args.mach,
                                args.reduced_frequency, args.ibpa_deg, args.allow_large)
            if args.check is not None:
                return run_check(args.check)
            variant = args.variant if args.modes is None else f"modes{args.modes}"
            return run_figures(args.out, args.jobs, variant)
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM/SIGHUP (workers.Interrupted)
        signum = getattr(exc, "signal", signal.SIGINT)
        name = "Ctrl-C" if signum == signal.SIGINT else signal.Signals(signum).name
        print(f"{PROG}: interrupted ({name}): stopped; no partial file is left under a final name",
              file=sys.stderr)
        return 128 + int(signum)
    except ValueError as exc:
        _error(exc)
        return 2
    except CommandError as exc:
        _error(exc)
        return exc.code
    except MemoryError:
        _error("out of memory: the computation asked for more memory than this machine has "
               "(choose smaller inputs)")
        return 1
    except OSError as exc:  # e.g. the disk filled up while writing
        _error(exc)
        return 1
    finally:
        _ARGV = None


#: The argument list :func:`main` was given (None: ``sys.argv``), for the manifest.
_ARGV = None


def _error(exc) -> None:
    message = " ".join(str(exc).split())  # always a single line
    print(f"{PROG}: error: {message}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
