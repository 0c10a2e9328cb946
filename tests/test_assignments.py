"""The graded assignments work end to end under otter-grader.

For every master notebook in ``assignments/``:

* ``otter assign`` builds the student notebook and the autograder zip;
* the solution notebook (the autograder's copy) scores full marks under ``otter run``;
* the blank student notebook scores zero, hidden tests included (the tests can fail);
* the student notebook and its public tests hold no solution line, no rubric and no
  hidden test.

``otter run`` grades locally, in this interpreter, without docker. Its kernels import
``rowcouple`` from this checkout. Deprecation warnings stay errors for every
``rowcouple`` module inside those kernels; they are ignored for third-party modules,
because otter's own imports (ipylab on traitlets) emit one that this project cannot fix.

The four assignments run two at a time: about a minute on an idle 2-core machine.
"""

import importlib.util
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import nbformat
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTERS = sorted((ROOT / "assignments").glob("[0-9][0-9]_*/*.ipynb"))

pytestmark = [
    pytest.mark.skipif(importlib.util.find_spec("otter") is None or shutil.which("otter") is None,
                       reason="otter-grader is not installed (pip install -e '.[test]')"),
    pytest.mark.notebooks,   # otter executes every notebook in a Jupyter kernel
]


def _env():
    modules = ["rowcouple"] + sorted(f"rowcouple.{p.stem}" for p in (ROOT / "rowcouple").glob("*.py")
                                     if p.stem != "__init__")
    warnings = ["ignore::DeprecationWarning", "ignore::PendingDeprecationWarning"]
    warnings += [f"error::DeprecationWarning:{m}" for m in modules]
    warnings += [f"error::PendingDeprecationWarning:{m}" for m in modules]
    env = dict(os.environ)
    env["PYTHONWARNINGS"] = ",".join(warnings)      # later entries take precedence
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep)
                                                       if p])
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    return env


def _otter(*args, cwd):
    out = subprocess.run([sys.executable, "-m", "otter", *args], cwd=cwd, env=_env(),
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, f"otter {args[0]} failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out


def _grade(dist, which, name):
    outdir = dist / f"out_{which}"
    outdir.mkdir()
    _otter("run", "-a", str(next((dist / "autograder").glob("*.zip"))), "-o", str(outdir),
           str(dist / which / f"{name}.ipynb"), "--no-logo", cwd=dist)
    results = json.loads((outdir / "results.json").read_text())
    scored = [t for t in results["tests"] if "max_score" in t and t.get("max_score")]
    return scored


def _solution_lines(master):
    """Code lines inside the master's solution blocks, and its markdown solutions."""
    nb = nbformat.read(master, as_version=4)
    lines, in_block = [], False
    for cell in nb.cells:
        src = cell.source.strip()
        if cell.cell_type == "raw" and src == "# BEGIN SOLUTION":
            in_block = True
            continue
        if cell.cell_type == "raw" and src == "# END SOLUTION":
            in_block = False
            continue
        if cell.cell_type == "code" and "# BEGIN SOLUTION" in src:
            # only the marked lines are the solution; the rest is the prompt the student keeps
            for part in src.split("# BEGIN SOLUTION")[1:]:
                lines += [ln.strip() for ln in part.split("# END SOLUTION")[0].splitlines()]
        elif in_block:
            lines += [ln.strip() for ln in src.splitlines()]
    return [ln for ln in lines if len(ln) > 12 and not ln.startswith("#")]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Assign every master and grade its solution and its blank student notebook."""
    assert len(MASTERS) >= 3, "three or four assignments are expected under assignments/"
    base = tmp_path_factory.mktemp("otter")

    def one(master):
        dist = base / master.parent.name
        _otter("assign", str(master), str(dist), cwd=master.parent)
        return master, dist, _grade(dist, "autograder", master.stem), _grade(dist, "student", master.stem)

    with ThreadPoolExecutor(max_workers=2) as pool:
        return list(pool.map(one, MASTERS))


def test_masters_are_generated_from_the_script():
    """The committed masters equal what assignments/make_masters.py writes."""
    spec = importlib.util.spec_from_file_location("make_masters", ROOT / "assignments" / "make_masters.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert [f"{folder}/{name}.ipynb" for folder, name, _ in mod.ASSIGNMENTS] == \
        [str(m.relative_to(ROOT / "assignments")) for m in MASTERS]
    for (folder, name, cells), master in zip(mod.ASSIGNMENTS, MASTERS):
        committed = nbformat.read(master, as_version=4)
        assert not any(c.get("outputs") for c in committed.cells if c.cell_type == "code"), \
            f"{master.name}: a master must not carry outputs (they would show the answers)"
        assert [c.source for c in committed.cells] == [c.source for c in cells], (
            f"{master.name} differs from make_masters.py: run python3 assignments/make_masters.py")


def test_solutions_score_full_marks(built):
    for master, _, solution, _ in built:
        assert solution, f"{master.name}: no autograded question"
        lost = {t["name"]: t.get("output", "")[-800:] for t in solution if t["score"] < t["max_score"]}
        assert not lost, f"{master.name}: the solution loses points:\n{lost}"


def test_blank_student_notebooks_score_zero(built):
    for master, _, _, blank in built:
        scored = {t["name"]: t["score"] for t in blank}
        assert scored and all(v == 0 for v in scored.values()), f"{master.name}: blank notebook scores {scored}"


def test_student_notebooks_hold_no_solution(built):
    for master, dist, _, _ in built:
        student = (dist / "student" / f"{master.stem}.ipynb").read_text()
        public = "\n".join(p.read_text() for p in (dist / "student" / "tests").glob("*.py"))
        lines = _solution_lines(master)
        assert lines, f"{master.name}: no solution block found"
        leaked = [ln for ln in lines if ln in student or ln in public]
        assert not leaked, f"{master.name}: solution lines in the student files: {leaked}"
        assert "Rubric" not in student, f"{master.name}: the rubric reached the student notebook"
        assert "hidden=True" not in public, f"{master.name}: a hidden test reached the student's tests/"
        assert "# BEGIN SOLUTION" not in student and "# END SOLUTION" not in student
        nb = nbformat.reads(student, as_version=4)
        assert not any(c.get("outputs") for c in nb.cells if c.cell_type == "code"), \
            f"{master.name}: the student notebook carries outputs (answer values)"
        hidden = "\n".join(p.read_text() for p in (dist / "autograder" / "tests").glob("*.py"))
        assert "hidden=True" in hidden, f"{master.name}: no hidden test in the autograder"


def test_every_student_draws_own_parameters():
    from rowcouple.teaching.draws import draw_parameters, parameter_ranges
    for n in (1, 2, 3, 4):
        draws = [draw_parameters(f"s{i}", n) for i in range(20)]
        assert len({tuple(sorted(d.items())) for d in draws}) == 20, f"assignment {n}: repeated draws"
        for d in draws:
            for k, (lo, hi) in parameter_ranges(n).items():
                assert lo <= d[k] <= hi, f"assignment {n}: {k} out of range"
    with pytest.raises(ValueError, match="student_id"):
        draw_parameters("  ", 1)
    with pytest.raises(ValueError, match="assignment"):
        draw_parameters("x", 9)


def test_checker_messages_never_show_the_reference():
    from rowcouple.teaching.feedback import check, diagnose
    ref = 0.123456789
    for wrong in (-ref, 2 * ref, ref * 180 / 3.141592653589793, 1.05 * ref, 50 * ref, float("nan")):
        msg = diagnose(wrong, ref)
        assert msg != "correct" and not re.search(r"0\.12|1234", msg), msg
    assert diagnose(-ref, ref) == "the sign is wrong"
    assert "factor 2 " in diagnose(2 * ref, ref)
    assert "180/pi" in diagnose(ref * 180 / 3.141592653589793, ref)
    assert "conjugate" in diagnose(1 - 2j, 1 + 2j)
    with pytest.raises(AssertionError, match="P: the sign is wrong"):
        check("P", -ref, ref)
    assert check("P", ref, ref)


# ------------------------------------------------------------ notebook exercises
NOTEBOOK_EXERCISES = ["01.1", "01.2", "01.3", "01.4", "02.1", "02.2", "02.3", "02.4", "03.1", "03.2",
                      "03.3", "04.1", "04.2", "04.3", "05.1", "05.2", "05.3", "06.1", "06.2", "06.3",
                      "07.1", "07.2", "07.3", "08.1", "08.2", "08.3", "09.1", "09.2", "09.3", "09.4",
                      "10.1", "10.2"]
# the three references that solve many root loci or a 73-IBPA DC sweep (a few seconds together); the
# checkers are exercised here on everything else, and tests/test_notebook_exercises.py computes all.
SLOW = {"06.3", "07.3", "10.1"}


def _wrong(r):
    import numpy as np
    if isinstance(r, bool):
        return not r
    if isinstance(r, set):
        return set(list(r)[1:]) | {(9, 9)}
    if isinstance(r, list):
        return r + [99]
    if isinstance(r, tuple):
        return tuple(-np.asarray(r))
    return -r


@pytest.mark.parametrize("key", [k for k in NOTEBOOK_EXERCISES if k not in SLOW])
def test_notebook_exercise_checkers(key, capsys):
    """Each checker accepts its reference, rejects a wrong answer without showing the reference,
    and gives a hint (an idea, not a call) when unanswered."""
    from rowcouple.teaching.exercises import _reference, check_exercise, exercise_hint, exercise_keys
    assert set(NOTEBOOK_EXERCISES) == set(exercise_keys())
    refs = _reference(key)
    assert check_exercise(key, *refs)
    capsys.readouterr()
    assert not check_exercise(key, *[_wrong(r) for r in refs])
    out = capsys.readouterr().out
    assert out.startswith("Not yet."), out
    for r in refs:
        for x in (r if isinstance(r, (tuple, list, set)) else [r]):
            for part in (x if isinstance(x, tuple) else [x]):
                if isinstance(part, (float, complex)) and part != 0:
                    digits = f"{abs(complex(part).real or complex(part).imag):.4g}".replace("e", "")[:5]
                    assert digits not in out, f"{key}: the message shows the reference ({digits}): {out}"
    assert not check_exercise(key, *[None] * len(refs))
    hint = capsys.readouterr().out
    assert hint.startswith("Not answered yet. Hint:")
    calls = r"`|\b(rowcouple|ae|np|noise|couple|wave_kinematics|resonant_ibpa_deg|linsub_table|" \
            r"FlatPlateCascade|root_locus_data|peak_ratio|acoustic_discriminant)\b"
    assert not re.search(calls, exercise_hint(key)), f"{key}: the hint names a call"


def test_notebooks_hold_no_exercise_solution():
    """No notebook defines a checker of its own (with its reference computation) any more,
    and no checker message says 'expected'."""
    for nb_path in sorted((ROOT / "notebooks").glob("0[1-9]_*.ipynb")) + sorted((ROOT / "notebooks").glob("10_*.ipynb")):
        nb = nbformat.read(nb_path, as_version=4)
        code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
        assert not re.search(r"^def check_exercise", code, re.M), f"{nb_path.name}: a checker with its solution"
        assert "expected {" not in code and "expected about" not in code, nb_path.name
        assert "check_exercise(" in code, f"{nb_path.name}: its exercises have no checker"
