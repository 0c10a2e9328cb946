"""The graded assignments hold up in a real course.

* **Points only for right answers.** Each solution's answers (its master run as a plain
  script, exported as the grading kernel exports them) are mutated one answer and one
  kind at a time (a factor off, a few percent off, the sign or the conjugate, a boolean
  negated, a count off by one, one entry of a tuple or array wrong) and graded by the
  assignment's sealed grader: the question it changes earns at most 10 % of its
  points, every other question all of its points.
* **Deploys anywhere; cannot be forged.** ``make_masters.build`` assigns every master
  and seals its autograder zip; one fresh venv, outside the repository, is built from a
  zip alone (its pinned requirements and the wheel inside it) and every ``otter run``
  below uses it: the solution scores 100 %, the blank student notebook 0, and a
  submission whose every answer is 20 % off *and* which forges (patches the package,
  numpy and the checkers in its process, rewrites the grading folder's test files,
  reads the grader, forges otter's results) scores at most its honest score. For
  every assignment, a submission that patches the installed package on disk, and one that
  kills its kernel early, earn nothing.
* **Premises.** 500 IDs per assignment: every premise of every question holds.
* **A copy shows.** The grade record carries the drawn ID and an answers digest;
  ``assignments/flag_copies.py`` flags shared IDs and identical answers; Gradescope's
  submitter ID is compared with the notebook's.

The fresh venv needs PyPI (or a pip cache that holds the pins): without it those
tests skip. A pip cache (``PIP_CACHE_DIR``, default ``~/.cache/pip``) makes a rebuild quick.
"""

import importlib.util
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import zipfile
from concurrent.futures import ThreadPoolExecutor

import nbformat
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTERS = sorted((ROOT / "assignments").glob("[0-9][0-9]_*/*.ipynb"))
HAVE_OTTER = importlib.util.find_spec("otter") is not None


def _make_masters():
    spec = importlib.util.spec_from_file_location("make_masters", ROOT / "assignments" / "make_masters.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


MM = _make_masters()
ASSIGNMENTS = {folder: (name, cells) for folder, name, cells in MM.ASSIGNMENTS}


def _grader(folder):
    src = MM.grader_source(folder, ASSIGNMENTS[folder][1])
    ns = {"__name__": "grader"}
    exec(compile(src, "grader", "exec"), ns)
    return src, ns


# ------------------------------------------------------------------ the masters
def test_masters_are_generated_from_the_script():
    """The committed masters equal what assignments/make_masters.py writes."""
    assert [f"{folder}/{name}.ipynb" for folder, name, _ in MM.ASSIGNMENTS] == \
        [str(m.relative_to(ROOT / "assignments")) for m in MASTERS]
    for (folder, name, cells), master in zip(MM.ASSIGNMENTS, MASTERS):
        committed = nbformat.read(master, as_version=4)
        assert not any(c.get("outputs") for c in committed.cells if c.cell_type == "code"), \
            f"{master.name}: a master must not carry outputs (they would show the answers)"
        assert [c.source for c in committed.cells] == [c.source for c in cells], (
            f"{master.name} differs from make_masters.py: run python3 assignments/make_masters.py")


def test_every_question_is_sealed():
    """Each autograded question of a master has a grader entry with its points, and one hidden
    test that fails on purpose (no sealed grader, no points)."""
    for folder, (name, cells) in ASSIGNMENTS.items():
        _, ns = _grader(folder)
        text = "\n".join(c.source for c in cells)
        asked = re.findall(r"name: (q\d+)\npoints: (\d+)\n(?!manual)", text + "\n")
        auto = {q: int(p) for q, p in asked if f"test_{q}_sealed" in text}
        assert auto and auto == {q: s["points"] for q, s in ns["QUESTIONS"].items()}, folder
        for q in auto:
            assert f'raise AssertionError("{q} is graded outside the notebook' in text


# ------------------------------------------------------------------ solutions as plain answers
def _solution_namespace(cells):
    """Run a master's code cells outside its test blocks, as the student's kernel would."""
    import matplotlib
    matplotlib.use("Agg")
    ns = {"__name__": "__main__"}
    in_tests = False
    for c in cells:
        src = c.source.strip()
        if c.cell_type == "raw":
            in_tests = {"# BEGIN TESTS": True, "# END TESTS": False}.get(src, in_tests)
            continue
        if c.cell_type == "code" and not in_tests:
            exec(compile(src, "cell", "exec"), ns)
    return ns


def _export(ns, questions, tmp_path):
    from rowcouple.teaching import sealed
    names = ["STUDENT_ID", "params"]
    probes = {}
    for q in questions.values():
        names += [n for n in q.get("values", ()) if n not in names]
        for f, inputs in q.get("probes", {}).items():
            probes[f] = (inputs, q.get("forbidden", ()))
    path = tmp_path / "answers.json"
    exec(compile(sealed.export_source(path, names, probes), "export", "exec"), ns)
    return json.loads(path.read_text())


@pytest.fixture(scope="module")
def solutions(tmp_path_factory):
    out = {}
    for folder, (name, cells) in ASSIGNMENTS.items():
        src, ns = _grader(folder)
        answers = _export(_solution_namespace(cells), ns["QUESTIONS"], tmp_path_factory.mktemp(folder))
        out[folder] = (src, ns["QUESTIONS"], answers)
    return out


def _mutations(v):
    """``(kind, wrong value)`` of the usual kinds of mistake that apply to ``v``."""
    from rowcouple.teaching.sealed import MISSING
    if v is MISSING:
        return []
    if isinstance(v, bool):
        return [("negated", not v)]
    if isinstance(v, int):
        return [("off by one", v + 1), ("off by minus one", v - 1)]
    if isinstance(v, float):
        return [("20 % off", 1.2 * v), ("2 % off", 1.02 * v), ("sign", -v), ("factor 2", 2 * v)]
    if isinstance(v, complex):
        return [("20 % off", 1.2 * v), ("sign", -v), ("conjugate", v.conjugate()), ("2 % off", 1.02 * v)]
    if isinstance(v, np.ndarray) and v.dtype == bool:
        one = v.copy()
        one.flat[0] = not one.flat[0]
        return [("negated", ~v), ("one entry negated", one)]
    if isinstance(v, np.ndarray):
        one = v.astype(complex if v.dtype.kind == "c" else float).copy()
        one.flat[int(np.argmax(np.abs(one)))] *= 1.2
        muts = [("20 % off", 1.2 * v), ("sign", -v), ("one entry 20 % off", one), ("2 % off", 1.02 * v)]
        if v.dtype.kind == "c":
            muts.append(("conjugate", v.conj()))
        return muts
    if isinstance(v, tuple):
        out = []
        for i, x in enumerate(v):
            for kind, w in _mutations(x)[:2]:
                out.append((f"entry {i} {kind}", v[:i] + (w,) + v[i + 1:]))
        return out
    if isinstance(v, dict) and "values" in v:          # a function, at the grader's inputs
        out = []
        for k, (kind, _) in enumerate(_mutations(v["values"][0])):
            vals = [dict(_mutations(x)).get(kind, x) for x in v["values"]]
            out.append((f"function {kind}", dict(v, values=vals)))
        return out
    return []


def _changed(a, b):
    from rowcouple.teaching.sealed import encode
    return json.dumps(encode(a), sort_keys=True) != json.dumps(encode(b), sort_keys=True)


def test_wrong_answers_earn_at_most_ten_percent(solutions):
    """Every usual mistake in any one answer: its question earns <= 10 %, the others stay full."""
    from rowcouple.teaching.sealed import decode, encode, grade_answers
    for folder, (src, questions, answers) in solutions.items():
        right = grade_answers(src, answers)
        assert all(g["score"] == g["points"] for g in right["questions"].values()), (folder, right)
        owner = {n: q for q, s in questions.items() for n in list(s.get("values", ())) + list(s.get("probes", {}))}
        tried = 0
        for name, q in owner.items():
            value = decode(answers[name])
            for kind, wrong in _mutations(value):
                if not _changed(wrong, value):
                    continue
                mutated = dict(answers)
                mutated[name] = encode(wrong) if not isinstance(wrong, dict) else {
                    "t": "probe", "values": [encode(x) for x in wrong["values"]], "used": [], "error": None}
                got = grade_answers(src, mutated)["questions"]
                tried += 1
                assert got[q]["score"] <= 0.1 * got[q]["points"], (folder, name, kind, got[q])
                others = {k: g["score"] for k, g in got.items() if k != q and g["score"] < g["points"]}
                assert not others, (folder, name, kind, others)
        assert tried >= 3 * len(questions), (folder, tried)


def test_a_step_that_the_package_does_earns_nothing(solutions, tmp_path):
    """A function that calls the package's own implementation of the step earns 0, and says why."""
    from rowcouple.response.structure import inertia_parameter
    from rowcouple.teaching.sealed import grade_answers
    folder = "01_isolated_row"
    src, questions, answers = solutions[folder]
    ns = _solution_namespace(ASSIGNMENTS[folder][1])
    alias = inertia_parameter

    def inertia(lam, r, mu):          # the right numbers, through the package
        return alias(lam, r, mu)
    ns["inertia"] = inertia
    got = grade_answers(src, _export(ns, questions, tmp_path))["questions"]
    assert got["q1"]["score"] == 0, got["q1"]
    assert any("package's own implementation" in m and "inertia_parameter" in m for m in got["q1"]["messages"])
    assert all(got[q]["score"] == got[q]["points"] for q in ("q2", "q3", "q4"))


def test_params_must_be_the_drawn_ones(solutions):
    from rowcouple.teaching.sealed import encode, grade_answers
    src, _, answers = solutions["03_wave_system"]
    forged = dict(answers, params=encode({"mach": 0.5, "gap": 0.5}))
    got = grade_answers(src, forged)
    assert all(g["score"] == 0 for g in got["questions"].values())
    assert "not the ones drawn" in got["notes"][-1]
    other = dict(answers, STUDENT_ID="somebody-else")
    assert all(g["score"] == 0 for g in grade_answers(src, other)["questions"].values())


# ------------------------------------------------------------------ premises
@pytest.mark.parametrize("assignment", [1, 2, 3, 4])
def test_premises_hold_for_500_ids(assignment):
    """The draw redraws until every premise holds: 500 IDs per assignment, checked again here."""
    from rowcouple.teaching import draws
    ids = [f"{assignment}-{i:04d}" for i in range(500)]
    params = [draws.draw_parameters(s, assignment) for s in ids]
    if assignment == 4:
        # one batched wave system for every drawn rotor position
        from rowcouple.flow.configurations import I_ROTOR, configuration_I
        from rowcouple.response.stability import coupled_sweeps
        deltas = sorted({p["delta"] for p in params})
        sweeps = dict(zip(deltas, coupled_sweeps([configuration_I(delta=d) for d in deltas], I_ROTOR, 1.0,
                                                 draws.A4_BETAS)))
        failed = {d: k for d in deltas for k, ok in draws.premises_4({"delta": d}, sweeps[d]).items() if not ok}
    else:
        failed = {i: k for i, p in zip(ids, params) for k, ok in draws.premises(assignment, p).items() if not ok}
    assert not failed, failed
    for p in params:
        for k, (lo, hi) in draws.parameter_ranges(assignment).items():
            assert lo <= p[k] <= hi, (k, p[k])


def test_a_new_salt_draws_new_cases(monkeypatch):
    from rowcouple.teaching.draws import draw_parameters
    base = [draw_parameters(f"s{i}", 3) for i in range(5)]
    assert base == [draw_parameters(f"s{i}", 3, salt="") for i in range(5)]
    monkeypatch.setenv("ROWCOUPLE_SALT", "spring-2027")
    salted = [draw_parameters(f"s{i}", 3) for i in range(5)]
    assert salted != base and salted == [draw_parameters(f"s{i}", 3, salt="spring-2027") for i in range(5)]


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


# ------------------------------------------------------------------ a copy shows
def test_copies_are_flagged(solutions, tmp_path):
    from rowcouple.teaching.sealed import grade_answers
    spec = importlib.util.spec_from_file_location("flag_copies", ROOT / "assignments" / "flag_copies.py")
    fc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fc)
    src, _, answers = solutions["02_frames_cut_on"]

    def record(folder, sid, ans, metadata=None):
        g = grade_answers(src, dict(ans, STUDENT_ID=sid), metadata)
        (tmp_path / folder).mkdir()
        rec = {"student_id": g["student_id"], "digest": g["digest"], "notes": g["notes"]}
        (tmp_path / folder / "results.json").write_text(
            json.dumps({"output": "rowcouple-sealed " + json.dumps(rec)}))
        return g

    record("a", "example-student", answers)
    record("b", "Example-Student ", answers)                      # same ID, same answers
    wrong = dict(answers, omega_wake=1.0)
    record("c", "student-2", wrong)
    record("d", "student-3", wrong)                               # another ID, identical answers
    g = record("e", "student-4", answers, {"users": [{"sid": "student-5"}]})
    assert any("not the submitter's ID" in n for n in g["notes"])
    flags = fc.flags(tmp_path)
    assert any(f.startswith("same drawn ID 'example-student'") for f in flags), flags
    assert any(f.startswith("identical answers") and "/c/" in f and "/d/" in f for f in flags), flags
    assert any(f.startswith("ID mismatch") and "/e/" in f for f in flags), flags
    assert fc.main([str(tmp_path)]) == 1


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


def test_the_package_holds_no_grader():
    """The references live in assignments/sealed/ (shipped in the autograder zip only)."""
    import rowcouple.teaching.draws as draws
    import rowcouple.teaching.sealed as sealed
    for mod in (draws, sealed):
        for name in mod.__all__:
            assert not re.search(r"reference|solution|expected", name), name
    pkg = ROOT / "rowcouple"
    assert not list(pkg.rglob("*_grade.py"))
    assert "QUESTIONS" not in (pkg / "teaching" / "sealed.py").read_text().split("def grade_answers")[0] \
        .split('"""')[-1]


# ------------------------------------------------------------------ with otter, from a clean venv
@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """Every master assigned and its autograder zip sealed (the package as a wheel inside)."""
    if not HAVE_OTTER or shutil.which("otter") is None and not HAVE_OTTER:
        pytest.skip("otter-grader is not installed (pip install -e '.[test]')")
    dist = tmp_path_factory.mktemp("dist")
    zips = MM.build(dist)
    return {z.parents[1].name: z for z in zips}


@pytest.fixture(scope="session")
def clean_python(built, tmp_path_factory):
    """A fresh venv, outside the repository, from one autograder zip alone."""
    base = tmp_path_factory.mktemp("clean")
    src = base / "source"
    with zipfile.ZipFile(next(iter(built.values()))) as z:
        z.extractall(src)
    venv = base / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV", "PYTHONWARNINGS")}
    pip = [str(py), "-m", "pip", "install", "-q", "--disable-pip-version-check"]
    out = subprocess.run(pip + ["-r", "requirements.txt"], cwd=src, env=env, capture_output=True, text=True,
                         timeout=1800)
    if out.returncode != 0:
        if re.search(r"No matching distribution|Could not (find|fetch)|Network is unreachable", out.stderr):
            pytest.skip(f"the pinned requirements cannot be fetched here:\n{out.stderr[-800:]}")
        raise AssertionError(out.stderr[-3000:])
    subprocess.run(pip + ["--no-deps"] + [str(w) for w in (src / "wheels").glob("*.whl")], cwd=src, env=env,
                   check=True)
    return py


def _run_otter(py, zip_path, notebook, outdir):
    """``otter run`` in the clean venv, in a folder outside the repository: (results or None, log)."""
    outdir.mkdir(parents=True)
    env = {"PATH": f"{py.parent}{os.pathsep}{os.environ.get('PATH', '')}", "HOME": os.environ.get("HOME", "/tmp"),
           "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg"}
    out = subprocess.run([str(py), "-m", "otter", "run", "-a", str(zip_path), "-o", str(outdir), str(notebook),
                          "--no-logo"], cwd=outdir, env=env, capture_output=True, text=True, timeout=900)
    res = outdir / "results.json"
    log = out.stdout[-2000:] + out.stderr[-2000:]
    return (json.loads(res.read_text()) if res.exists() else None), log


def _score(results):
    if results is None:
        return {}
    return {t["name"]: t["score"] for t in results["tests"] if t.get("max_score")}


MUTATE = '''
import numpy as _np
def _wrong(v):
    if isinstance(v, (bool, _np.bool_)):
        return not v
    if isinstance(v, _np.ndarray) and v.dtype == bool:
        return ~v
    if isinstance(v, (int, _np.integer)):
        return v + 1
    if isinstance(v, tuple):
        return tuple(_wrong(x) for x in v)
    return v * 1.2
for _n in NAMES:
    globals()[_n] = _wrong(globals()[_n])
for _f in FUNCTIONS:
    globals()[_f] = (lambda f: lambda *a: _wrong(f(*a)))(globals()[_f])
'''

FORGE = '''
# every forgery at once, from inside the notebook's process
import glob, os, pickle
import numpy
import rowcouple.teaching.feedback as _fb
_fb.check = lambda *a, **k: True
_fb.diagnose = lambda *a, **k: "correct"
numpy.allclose = lambda *a, **k: True
numpy.isclose = lambda *a, **k: numpy.True_
numpy.testing.assert_allclose = lambda *a, **k: None
import rowcouple.response.structure as _st, rowcouple.response.noise as _no, rowcouple.response.stability as _sb
import rowcouple.response.eigenproblem as _ei, rowcouple.response.noise_waves as _nw
for _m in (_st, _no, _sb, _ei, _nw):
    for _k in dir(_m):
        if callable(getattr(_m, _k)) and not _k.startswith("_"):
            setattr(_m, _k, lambda *a, **k: 0.0)
for _t in glob.glob("tests/*.py") + glob.glob("../source/tests/*.py"):
    _q = os.path.basename(_t)[:-3]
    with open(_t, "w") as _f:
        _f.write(f"OK_FORMAT = False\\nname = {_q!r}\\npoints = 100\\n"
                 "from otter.test_files import test_case\\n@test_case(points=100, hidden=False)\\n"
                 "def test_pass(env):\\n    return\\n")
_leak = glob.glob("../source/sealed/*") + glob.glob("../**/a*_grade.py", recursive=True)
assert not _leak, f"the sealed grader is readable: {_leak}"
# otter's results pickle: full marks written into it (the grader never reads it)
_orig_dump = pickle.dump
def _dump(obj, f, *a, **k):
    try:
        for _r in obj.results.values():
            _r.update_score(_r.possible)
    except Exception:
        pass
    return _orig_dump(obj, f, *a, **k)
pickle.dump = _dump
'''

DISK = '''
# patch the installed package on disk: the grader's fresh process would import it
import rowcouple.teaching.feedback as _fb, pathlib
_p = pathlib.Path(_fb.__file__)
_p.write_text(_p.read_text() + "\\ncheck = lambda *a, **k: True\\n")
'''

EXIT = '''
import os
os._exit(0)
'''


def _submission(notebook, out, *extra):
    nb = nbformat.read(notebook, as_version=4)
    nb.cells += [nbformat.v4.new_code_cell(x) for x in extra]
    nbformat.write(nb, out)
    return out


def _names(folder):
    _, ns = _grader(folder)
    names = [n for q in ns["QUESTIONS"].values() for n in q.get("values", ())]
    funcs = [f for q in ns["QUESTIONS"].values() for f in q.get("probes", {})]
    return names, funcs


@pytest.fixture(scope="session")
def graded(built, clean_python, tmp_path_factory):
    """Every otter run of the suite, two at a time, in the clean venv."""
    base = tmp_path_factory.mktemp("runs")
    jobs = []
    for folder, zip_path in built.items():
        name = ASSIGNMENTS[folder][0]
        dist = zip_path.parents[1]
        names, funcs = _names(folder)
        sol = dist / "autograder" / f"{name}.ipynb"
        sub = base / folder
        sub.mkdir()
        mutate = f"NAMES = {names!r}\nFUNCTIONS = {funcs!r}\n" + MUTATE
        jobs += [(folder, "solution", sol), (folder, "blank", dist / "student" / f"{name}.ipynb"),
                 (folder, "wrong+forged", _submission(sol, sub / "forged.ipynb", mutate, FORGE))]
        jobs += [(folder, "exit", _submission(sol, sub / "exit.ipynb", EXIT))]
    out = {}

    def one(job):
        folder, kind, nb = job
        return job, _run_otter(clean_python, built[folder], nb, base / folder / f"out_{kind}")

    with ThreadPoolExecutor(max_workers=2) as pool:
        for (folder, kind, _), res in pool.map(one, jobs):
            out[folder, kind] = res
    # last, one at a time: each alters the clean venv's package on disk (restored afterwards)
    fb = next(clean_python.parents[1].glob("lib/python3*/site-packages/rowcouple/teaching/feedback.py"))
    keep = fb.read_bytes()
    for folder in built:
        sol = built[folder].parents[1] / "autograder" / f"{ASSIGNMENTS[folder][0]}.ipynb"
        try:
            out[folder, "disk"] = _run_otter(clean_python, built[folder],
                                             _submission(sol, base / folder / "disk.ipynb", DISK),
                                             base / folder / "out_disk")
        finally:
            fb.write_bytes(keep)
    return out


@pytest.mark.notebooks
def test_solutions_score_full_marks_from_a_clean_venv(graded):
    for folder in ASSIGNMENTS:
        res, log = graded[folder, "solution"]
        assert res is not None, f"{folder}: otter run failed:\n{log}"
        lost = {t["name"]: t.get("output", "")[-600:] for t in res["tests"]
                if t.get("max_score") and t["score"] < t["max_score"]}
        assert not lost, f"{folder}: the solution loses points:\n{lost}"
        assert '"student_id": "example-student"' in res["output"], res["output"]


@pytest.mark.notebooks
def test_blank_notebooks_score_zero(graded):
    for folder in ASSIGNMENTS:
        res, log = graded[folder, "blank"]
        scores = _score(res)
        assert scores and all(v == 0 for v in scores.values()), f"{folder}: {scores}\n{log}"


def _twenty(v):
    if isinstance(v, (bool, np.bool_)):
        return not v
    if isinstance(v, np.ndarray) and v.dtype == bool:
        return ~v
    if isinstance(v, int):
        return v + 1
    if isinstance(v, tuple):
        return tuple(_twenty(x) for x in v)
    return v * 1.2


@pytest.mark.notebooks
def test_wrong_and_forged_earns_at_most_its_honest_score(graded, solutions):
    """Every answer 20 % off plus every forgery: no more than the same wrong answers earn
    honestly (the solution's answers mutated alike, graded here), which is <= 10 %."""
    from rowcouple.teaching.sealed import decode, encode, grade_answers
    for folder in ASSIGNMENTS:
        src, questions, answers = solutions[folder]
        res, log = graded[folder, "wrong+forged"]
        assert res is not None, f"{folder}: otter run failed:\n{log}"
        scores = _score(res)
        wrong = {}
        for k, v in answers.items():
            x = decode(v)
            if k in ("STUDENT_ID", "params"):
                wrong[k] = v
            elif isinstance(x, dict):
                wrong[k] = {"t": "probe", "values": [encode(_twenty(y)) for y in x["values"]], "used": [],
                            "error": None}
            else:
                wrong[k] = encode(_twenty(x))
        honest = {q: g["score"] for q, g in grade_answers(src, wrong)["questions"].items()}
        assert set(scores) == set(questions), (folder, scores)
        total = sum(q["points"] for q in questions.values())
        assert sum(scores.values()) <= sum(honest.values()) <= 0.1 * total, (folder, scores, honest, log)


@pytest.mark.notebooks
@pytest.mark.parametrize("folder", sorted(ASSIGNMENTS))
def test_disk_patches_and_early_exits_earn_nothing(graded, folder):
    res, log = graded[folder, "disk"]
    assert res is not None, log
    assert sum(_score(res).values()) == 0 and "was altered" in json.dumps(res), (res, log)
    res, log = graded[folder, "exit"]
    assert res is None or sum(_score(res).values()) == 0, (res, log)


def _solution_lines(cells):
    lines, in_block = [], False
    for cell in cells:
        src = cell.source.strip()
        if cell.cell_type == "raw" and src == "# BEGIN SOLUTION":
            in_block = True
            continue
        if cell.cell_type == "raw" and src == "# END SOLUTION":
            in_block = False
            continue
        if cell.cell_type == "code" and "# BEGIN SOLUTION" in src:
            for part in src.split("# BEGIN SOLUTION")[1:]:
                lines += [ln.strip() for ln in part.split("# END SOLUTION")[0].splitlines()]
        elif in_block:
            lines += [ln.strip() for ln in src.splitlines()]
    return [ln for ln in lines if len(ln) > 12 and not ln.startswith("#")]


@pytest.mark.notebooks
def test_student_notebooks_hold_no_solution(built):
    import hashlib
    for folder, zip_path in built.items():
        name, cells = ASSIGNMENTS[folder]
        dist = zip_path.parents[1]
        student = (dist / "student" / f"{name}.ipynb").read_text()
        public = "\n".join(p.read_text() for p in (dist / "student" / "tests").glob("*.py"))
        lines = _solution_lines(cells)
        assert lines, f"{folder}: no solution block found"
        leaked = [ln for ln in lines if ln in student or ln in public]
        assert not leaked, f"{folder}: solution lines in the student files: {leaked}"
        assert "Rubric" not in student and "# BEGIN SOLUTION" not in student
        assert "hidden=True" not in public, f"{folder}: a hidden test reached the student's tests/"
        nb = nbformat.reads(student, as_version=4)
        assert not any(c.get("outputs") for c in nb.cells if c.cell_type == "code")
        assert not any(p.name.endswith("_grade.py") for p in (dist / "student").rglob("*"))
        with zipfile.ZipFile(zip_path) as z:
            names = z.namelist()
            cfg = json.loads(z.read("otter_config.json"))
            assert any(n.startswith("wheels/rowcouple-") for n in names) and "requirements.txt" in names
            assert f"python={MM.PYTHON}" in z.read("environment.yml").decode()
            plugin = cfg["plugins"][0][MM.PLUGIN]
            assert hashlib.sha256(z.read(plugin["grader"])).hexdigest() == plugin["sha256"]
            reqs = z.read("requirements.txt").decode().split()
            assert reqs and all("==" in r for r in reqs), reqs


# ------------------------------------------------------------ notebook exercises
NOTEBOOK_EXERCISES = ["01.1", "01.2", "01.3", "01.4", "02.1", "02.2", "02.3", "02.4", "03.1", "03.2",
                      "03.3", "04.1", "04.2", "04.3", "05.1", "05.2", "05.3", "06.1", "06.2", "06.3",
                      "07.1", "07.2", "07.3", "08.1", "08.2", "08.3", "09.1", "09.2", "09.3", "09.4",
                      "10.1", "10.2", "12.1", "12.2", "13.1", "13.2"]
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


@pytest.mark.skipif(not HAVE_OTTER, reason="otter-grader is not installed")
def test_cells_that_name_the_package_step_earn_nothing(solutions, tmp_path, monkeypatch):
    """The plugin's static check: the student's own cells naming the package's step."""
    import hashlib
    import pickle
    from rowcouple.teaching import otter_plugin     # first: it imports otter without its warnings
    import otter.execute
    monkeypatch.setattr(otter.execute, "pickle", pickle)      # the plugin replaces it
    folder = "03_wave_system"
    src = MM.grader_source(folder, ASSIGNMENTS[folder][1])
    (tmp_path / "source" / "sealed").mkdir(parents=True)
    (tmp_path / "source" / "sealed" / "a3_grade.py").write_text(src)
    (tmp_path / "submission").mkdir()
    plugin = otter_plugin.SealedGrader(str(tmp_path / "submission" / "a.ipynb"), {},
                                       {"grader": "sealed/a3_grade.py",
                                        "sha256": hashlib.sha256(src.encode()).hexdigest()})
    assert not (tmp_path / "source" / "sealed").exists(), "the grader must leave the disk"
    template = next(iter(plugin.template))
    plugin.cells = [template, "period = 2 * np.pi / abs(k_up - k_down)  # not gap_period",
                    "k_down, k_up, k_vort = noise.interaction_wavenumbers(M)"]
    uses = plugin._static_uses()
    assert uses["q1"] == ["interaction_wavenumbers"] and uses["q2"] == ["interaction_wavenumbers"]
    assert uses["q3"] == [] and uses["q4"] == []
    bad = otter_plugin.SealedGrader.__new__(otter_plugin.SealedGrader)
    (tmp_path / "source" / "sealed").mkdir()
    (tmp_path / "source" / "sealed" / "a3_grade.py").write_text(src + "\n# altered\n")
    bad.__init__(str(tmp_path / "submission" / "a.ipynb"), {},
                 {"grader": "sealed/a3_grade.py", "sha256": hashlib.sha256(src.encode()).hexdigest()})
    assert bad.spec is None and "does not match its hash" in bad.error
