r"""Sealed grading: answers leave the submission's process as plain values.

The otter assignments are graded in three steps, so that nothing the submission's
code does can change its grade beyond the honest score of the answers it gives:

1. **Before the submission runs** (otter's process, :mod:`rowcouple.teaching.otter_plugin`):
   the assignment's grader (``sealed/aN_grade.py`` in the autograder zip) is read into
   memory, checked against the SHA-256 stored in ``otter_config.json`` and deleted from
   disk; the files of the packages that grading imports (rowcouple, numpy, scipy) and the
   ``.pth`` files of site-packages are fingerprinted.
2. **In the submission's kernel**: one cell appended after the student's last cell
   writes the answers the grader names (:data:`QUESTIONS` of the grader) to a JSON
   file as plain values (numbers, arrays, strings, booleans); a function the student
   writes is called at the grader's inputs, under a profiler that notes any call of
   the package's own implementation of that step (:func:`export_source`).
3. **After the kernel has gone**: the fingerprint is taken again (a changed package
   grades nothing), and a fresh interpreter (``python -I -S``) receives the pristine
   grader and the answers on its standard input, draws the student's parameters from
   the exported ID, computes every reference and compares (:func:`grade_answers`).
   The kernel's own test results are never read.

The reference answers live in the graders, which ship in the autograder zip only
(``assignments/sealed/``), never in the installed package.

Example
-------
>>> encode(1 + 2j), encode(True)
({'t': 'complex', 're': 1.0, 'im': 2.0}, {'t': 'bool', 'v': True})
>>> decode(encode((1, 2.0)))
(1, 2.0)
"""

from __future__ import annotations

import hashlib
import json
import math
import pathlib
import subprocess
import sys

import numpy as np

__all__ = ["encode", "decode", "export_source", "grade_answers", "run_fresh", "fingerprint",
           "answers_digest", "MISSING"]


class _Missing:
    def __repr__(self):
        return "MISSING"


MISSING = _Missing()


# ------------------------------------------------------------------ plain values
def encode(v):
    """A JSON-able, plain copy of ``v`` (numbers, arrays, strings, booleans, tuples)."""
    if v is None or v is Ellipsis:
        return {"t": "missing"}
    if isinstance(v, (bool, np.bool_)):
        return {"t": "bool", "v": bool(v)}
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return float(v)
    if isinstance(v, (complex, np.complexfloating)):
        return {"t": "complex", "re": float(v.real), "im": float(v.imag)}
    if isinstance(v, str):
        return v
    if isinstance(v, np.ndarray):
        a = np.asarray(v)
        kind = "bool" if a.dtype == bool else ("int" if a.dtype.kind in "iu" else
                                               ("complex" if a.dtype.kind == "c" else "float"))
        if kind not in ("bool", "int") and a.dtype.kind not in "fc":
            return {"t": "other", "type": f"array of {a.dtype}"}
        flat = a.ravel()
        out = {"t": "array", "kind": kind, "shape": list(a.shape)}
        if kind == "complex":
            out["re"], out["im"] = flat.real.tolist(), flat.imag.tolist()
        else:
            out["v"] = flat.tolist()
        return out
    if isinstance(v, (tuple, list)):
        return {"t": "tuple" if isinstance(v, tuple) else "list", "v": [encode(x) for x in v]}
    if isinstance(v, dict):
        return {"t": "dict", "v": {str(k): encode(x) for k, x in v.items()}}
    return {"t": "other", "type": type(v).__name__}


def decode(v):
    """The inverse of :func:`encode`: numbers, arrays, tuples; :data:`MISSING` for no answer."""
    if not isinstance(v, dict):
        return v
    t = v.get("t")
    if t == "missing":
        return MISSING
    if t == "bool":
        return bool(v["v"])
    if t == "complex":
        return complex(v["re"], v["im"])
    if t == "array":
        if v["kind"] == "complex":
            a = np.asarray(v["re"], float) + 1j * np.asarray(v["im"], float)
        else:
            a = np.asarray(v["v"], {"bool": bool, "int": int, "float": float}[v["kind"]])
        return a.reshape(v["shape"])
    if t == "tuple":
        return tuple(decode(x) for x in v["v"])
    if t == "list":
        return [decode(x) for x in v["v"]]
    if t == "dict":
        return {k: decode(x) for k, x in v["v"].items()}
    if t == "probe":
        return {"values": [decode(x) for x in v["values"]], "used": v.get("used", []),
                "error": v.get("error")}
    return MISSING


def answers_digest(answers):
    """SHA-256 of a submission's exported answers without its ID (two copies share it)."""
    body = {k: x for k, x in answers.items() if k not in ("STUDENT_ID", "params")}
    return hashlib.sha256(json.dumps(body, sort_keys=True).encode()).hexdigest()


# ------------------------------------------------------------------ the kernel's side
_EXPORT = r'''
def _rowcouple_sealed_export(_path, _names, _probes):
    import json as _json, sys as _sys
    from rowcouple.teaching.sealed import encode as _encode
    _g = globals()
    _out = {}
    for _n in _names:
        _out[_n] = _encode(_g.get(_n, None))
    for _fname, (_inputs, _forbidden) in _probes.items():
        _fn = _g.get(_fname, None)
        if not callable(_fn):
            _out[_fname] = {"t": "missing"}
            continue
        _used, _values, _err = set(), [], None
        def _prof(frame, event, arg, _used=_used, _forbidden=set(_forbidden)):
            if event == "call" and frame.f_code.co_name in _forbidden \
                    and "rowcouple" in frame.f_code.co_filename:
                _used.add(frame.f_code.co_name)
        for _args in _inputs:
            _old = _sys.getprofile()
            _sys.setprofile(_prof)
            try:
                _values.append(_encode(_fn(*_args)))
            except BaseException as _e:
                _values.append({"t": "missing"})
                _err = f"{type(_e).__name__}: {_e}"[:300]
            finally:
                _sys.setprofile(_old)
        _out[_fname] = {"t": "probe", "values": _values, "used": sorted(_used), "error": _err}
    with open(_path, "w") as _f:
        _json.dump(_out, _f)
'''


def export_source(path, names, probes):
    """Source of the cell that the grader appends to a submission.

    ``names``: variables to export; ``probes``: ``{function: (inputs, forbidden)}``,
    the student's function called at each tuple of ``inputs`` (numbers, arrays), and
    the names of the package functions that implement the step it asks for.
    """
    probes = {k: ([tuple(_literal(a) for a in args) for args in inputs], list(forbidden))
              for k, (inputs, forbidden) in probes.items()}
    return (_EXPORT + f"\nimport numpy as _np_sealed\n"
            f"_rowcouple_sealed_export({str(path)!r}, {list(names)!r}, {_probes_src(probes)})\n"
            "del _rowcouple_sealed_export, _np_sealed\n")


def _literal(a):
    return np.asarray(a) if isinstance(a, (list, np.ndarray)) else a


def _probes_src(probes):
    def lit(a):
        if isinstance(a, np.ndarray):
            return f"_np_sealed.array({a.tolist()!r})"
        return repr(a)
    items = []
    for k, (inputs, forbidden) in probes.items():
        rows = ", ".join("(" + "".join(lit(a) + ", " for a in args) + ")" for args in inputs)
        items.append(f"{k!r}: ([{rows}], {forbidden!r})")
    return "{" + ", ".join(items) + "}"


# ------------------------------------------------------------------ the fresh process
class Verdict:
    """The parts of one question: each a pass or a message; all must pass for the points."""

    def __init__(self):
        self.parts = []

    def check(self, name, value, reference, rtol=1e-6, atol=1e-12):
        from .feedback import check as _check
        if value is MISSING:
            self.parts.append((False, f"{name}: no answer"))
            return False
        try:
            _check(name, value, reference, rtol=rtol, atol=atol)
        except AssertionError as e:
            self.parts.append((False, str(e)))
            return False
        except Exception as e:       # a value of a kind the comparison cannot take
            self.parts.append((False, f"{name}: cannot be compared ({type(e).__name__})"))
            return False
        self.parts.append((True, f"{name}: correct"))
        return True

    def equal(self, name, value, reference, what="value"):
        ok = value is not MISSING and _same(value, reference)
        self.parts.append((ok, f"{name}: {'correct' if ok else 'wrong ' + what}"))
        return ok

    def probe(self, name, probe, references, rtol=1e-6, atol=1e-12, kind="number"):
        """The student's function at the hidden inputs against the references there."""
        if probe is MISSING or not isinstance(probe, dict):
            self.parts.append((False, f"{name}: the function is not defined"))
            return False
        if probe["used"]:
            self.parts.append((False, f"{name}: no points, because it calls the package's own "
                                      f"implementation of this step ({', '.join(probe['used'])}); "
                                      "the question asks you to write that step yourself"))
            return False
        if probe["error"]:
            self.parts.append((False, f"{name}: raised {probe['error']} at the grader's inputs"))
            return False
        for i, (v, r) in enumerate(zip(probe["values"], references)):
            label = f"{name} at the grader's input {i + 1}"
            ok = self.equal(label, v, r) if kind == "exact" else self.check(label, v, r, rtol, atol)
            if not ok:
                return False
            self.parts.pop()
        self.parts.append((True, f"{name}: correct at every input of the grader"))
        return True

    def fail(self, message):
        self.parts.append((False, message))

    @property
    def fraction(self):
        return 1.0 if self.parts and all(ok for ok, _ in self.parts) else 0.0


def _same(a, b):
    if isinstance(b, (bool, np.bool_)):
        return isinstance(a, (bool, np.bool_)) and bool(a) == bool(b)
    if isinstance(b, (int, np.integer)) and not isinstance(b, bool):
        return isinstance(a, (int, np.integer, float)) and not isinstance(a, bool) and float(a) == int(b)
    if isinstance(b, np.ndarray) and b.dtype == bool:
        a = np.asarray(a) if not isinstance(a, _Missing) else None
        return a is not None and a.dtype == bool and a.shape == b.shape and bool(np.all(a == b))
    if isinstance(b, tuple):
        return isinstance(a, (tuple, list)) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return a == b


def grade_answers(spec_source, answers, metadata=None):
    """Grade exported ``answers`` (as written by the kernel) with a grader's source.

    Returns ``{"questions": {name: {"points", "score", "messages"}}, "student_id", "digest",
    "notes"}``. Runs in the fresh process (:func:`run_fresh`); callable directly in tests.
    """
    ns = {"__name__": "rowcouple_sealed_grader"}
    exec(compile(spec_source, "sealed_grader.py", "exec"), ns)
    questions = ns["QUESTIONS"]
    decoded = {k: decode(v) for k, v in answers.items()}
    sid = decoded.get("STUDENT_ID", MISSING)
    notes = []
    verdicts = {q: Verdict() for q in questions}
    from .draws import draw_parameters
    drawn = None
    if not isinstance(sid, str) or not sid.strip():
        notes.append("no STUDENT_ID: nothing can be graded")
    else:
        drawn = draw_parameters(sid, ns["ASSIGNMENT"], salt=ns.get("SALT", ""))
        params = decoded.get("params", MISSING)
        if not isinstance(params, dict) or set(params) != set(drawn) or any(
                not isinstance(params[k], float) or params[k] != drawn[k] for k in drawn):
            notes.append("params are not the ones drawn for STUDENT_ID: nothing is graded")
            drawn = None
    if drawn is not None:
        try:
            ns["grade"](decoded, drawn, verdicts)
        except Exception as e:       # a malformed answer the grader did not foresee
            notes.append(f"grading stopped: {type(e).__name__}: {e}")
            for v in verdicts.values():
                if not v.parts:
                    v.fail("not graded")
    for v in verdicts.values():
        if drawn is None:
            v.parts = [(False, notes[-1])]
    meta_id = _metadata_id(metadata)
    if meta_id is not None and isinstance(sid, str) and meta_id.strip().lower() != sid.strip().lower():
        notes.append(f"the notebook's STUDENT_ID ({sid}) is not the submitter's ID ({meta_id})")
    return {
        "questions": {q: {"points": questions[q]["points"], "score": questions[q]["points"] * v.fraction,
                          "messages": [m for _, m in v.parts]} for q, v in verdicts.items()},
        "student_id": sid if isinstance(sid, str) else None,
        "digest": answers_digest(answers),
        "notes": notes,
    }


def _metadata_id(metadata):
    """The submitter's student ID in Gradescope's submission metadata, if any."""
    try:
        users = (metadata or {}).get("users") or []
        sid = users[0].get("sid") if users else None
        return str(sid) if sid not in (None, "") else None
    except (AttributeError, IndexError, TypeError):
        return None


_BOOT = ("import sys, json\n"
         "p = json.loads(sys.stdin.read())\n"
         "sys.path[:] = p['path']\n"
         "from rowcouple.teaching.sealed import grade_answers\n"
         "r = grade_answers(p['spec'], p['answers'], p.get('metadata'))\n"
         "sys.stdout.write('\\n@@SEALED@@' + json.dumps(r))\n")


def run_fresh(spec_source, answers, metadata=None, path=None, timeout=900):
    """:func:`grade_answers` in a fresh interpreter (``-I -S``: no site hooks, no .pth files)."""
    payload = {"spec": spec_source, "answers": answers, "metadata": metadata,
               "path": list(path if path is not None else _clean_path())}
    import tempfile
    with tempfile.TemporaryDirectory(prefix="sealed-pyc-") as pyc:
        # a fresh bytecode cache: a .pyc planted beside a package's sources is never read
        out = subprocess.run([sys.executable, "-I", "-S", "-X", f"pycache_prefix={pyc}", "-c", _BOOT],
                             input=json.dumps(payload), capture_output=True, text=True, timeout=timeout)
    if out.returncode != 0 or "@@SEALED@@" not in out.stdout:
        raise RuntimeError(f"the sealed grader failed:\n{out.stderr[-3000:]}")
    return json.loads(out.stdout.rsplit("@@SEALED@@", 1)[1])


def _clean_path():
    """The interpreter's own library folders (under its prefixes) and where rowcouple and
    numpy were found: never the working folder, where a submission could leave a package."""
    import os
    roots = {str(pathlib.Path(x).resolve()) for x in (sys.prefix, sys.base_prefix)}
    # the folder holding the rowcouple package (this file is rowcouple/teaching/sealed.py), numpy's
    extra = [str(pathlib.Path(__file__).resolve().parents[2]), str(pathlib.Path(np.__file__).resolve().parents[1])]
    cwd = str(pathlib.Path(os.getcwd()).resolve())
    out = []
    for p in sys.path:
        r = str(pathlib.Path(p).resolve()) if p else cwd
        if r != cwd and (any(r == x or r.startswith(x + os.sep) for x in roots) or r in extra) and r not in out:
            out.append(r)
    return out + [x for x in extra if x not in out]


# ------------------------------------------------------------------ fingerprint
def fingerprint(modules=("rowcouple", "numpy", "scipy")):
    """SHA-256 over the files of ``modules``, the standard library's sources and the
    top-level files (``.pth``, ``sitecustomize``) of each site-packages."""
    import importlib.util
    import site
    h = hashlib.sha256()
    roots = []
    for m in modules:
        spec = importlib.util.find_spec(m)
        if spec is not None and spec.submodule_search_locations:
            roots += [pathlib.Path(p) for p in spec.submodule_search_locations]
    for root in roots:
        for f in sorted(root.rglob("*")):
            if f.is_file() and "__pycache__" not in f.parts:
                h.update(str(f).encode())
                h.update(f.read_bytes())
    import sysconfig
    stdlib = pathlib.Path(sysconfig.get_paths()["stdlib"])
    skip = {"test", "site-packages", "dist-packages", "idlelib", "tkinter", "ensurepip", "lib2to3",
            "__pycache__"}
    for f in sorted(stdlib.rglob("*.py")):
        if not skip.intersection(f.relative_to(stdlib).parts):
            h.update(str(f).encode())
            h.update(f.read_bytes())
    tops = set(site.getsitepackages() + [site.getusersitepackages()])
    for d in sorted(tops):
        p = pathlib.Path(d)
        if p.is_dir():
            for f in sorted(p.iterdir()):
                if f.is_file():
                    h.update(str(f).encode())
                    h.update(f.read_bytes())
    return h.hexdigest()


def finite(x):
    try:
        return math.isfinite(float(x))
    except (TypeError, ValueError):
        return False
