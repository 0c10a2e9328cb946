r"""The otter-grader plugin of the sealed grading (:mod:`rowcouple.teaching.sealed`).

Named in the autograder zip's ``otter_config.json``::

    {"plugins": [{"rowcouple.teaching.otter_plugin.SealedGrader":
                  {"grader": "sealed/a1_grade.py", "sha256": "..."}}]}

otter loads it before the submission runs (so its code and the grader's source are
in memory before any student code), calls :meth:`SealedGrader.before_execution`
(which appends the export cell) and :meth:`SealedGrader.after_grading` (which
replaces every score with the fresh process's). The kernel's pickled results are
never unpickled: otter's ``pickle.load`` of them is replaced by one that refuses.
"""

from __future__ import annotations

import hashlib
import json
import os
import pathlib
import shutil
import tempfile

import warnings

with warnings.catch_warnings():
    # otter's own imports warn (ipylab on traitlets); not this project's to fix
    warnings.simplefilter("ignore", DeprecationWarning)
    warnings.simplefilter("ignore", PendingDeprecationWarning)
    import otter.execute as _otter_execute
    from otter.plugins import AbstractOtterPlugin
    from otter.test_files.abstract_test import TestCase, TestCaseResult, TestFile

from . import sealed

__all__ = ["SealedGrader"]


class _NoKernelPickle:
    """Stands in for ``pickle`` in otter's execute module: the kernel's results are not read
    (unpickling them would run code of the submission's choosing in the grader)."""

    @staticmethod
    def load(f):
        raise RuntimeError("the kernel's results are not read: the sealed grader grades")


class SealedResult(TestFile):
    """One question's result, as the fresh process graded it."""

    def __init__(self, name, points, score, messages):
        tc = TestCase(name=f"{name} (graded outside the notebook)", body="", hidden=True,
                      points=points, success_message=None, failure_message=None)
        super().__init__(name, "", [tc], all_or_nothing=False)
        self.test_case_results = [TestCaseResult(tc, "\n".join(messages), score >= points)]
        self._score = score

    @classmethod
    def from_file(cls, path):     # pragma: no cover - never read from a file
        raise NotImplementedError

    @classmethod
    def from_metadata(cls, s, path):     # pragma: no cover
        raise NotImplementedError

    def run(self, global_environment):     # pragma: no cover
        raise NotImplementedError

    def summary(self, public_only=False):
        if public_only:       # what Gradescope shows before grades are published: no verdict
            return f"{self.name}: graded outside the notebook (results when grades are published)"
        return f"{self.name}: {self._score:g} / {self.possible:g}\n" + self.test_case_results[0].message


class SealedGrader(AbstractOtterPlugin):
    """Grades from the submission's exported answers, in a fresh process."""

    def __init__(self, submission_path, submission_metadata, plugin_config):
        super().__init__(submission_path, submission_metadata, plugin_config)
        self.error = None
        self.spec = None
        source = pathlib.Path(submission_path).resolve().parent.parent / "source"
        path = source / plugin_config["grader"]
        try:
            raw = path.read_bytes()
        except OSError:
            raw = b""
        if hashlib.sha256(raw).hexdigest() != plugin_config["sha256"]:
            self.error = "the grader's file does not match its hash: nothing is graded"
        else:
            self.spec = raw.decode()
            ns = {"__name__": "rowcouple_sealed_grader"}
            exec(compile(self.spec, "sealed_grader.py", "exec"), ns)
            self.questions = ns["QUESTIONS"]
            self.template = set(ns.get("TEMPLATE_CELLS", ()))
        # out of the submission's reach from here on
        shutil.rmtree(path.parent, ignore_errors=True)
        self.fingerprint = sealed.fingerprint()
        self.out_dir = tempfile.mkdtemp(prefix="sealed-")
        self.answers_path = os.path.join(self.out_dir, "answers.json")
        self.cells = []
        _otter_execute.pickle = _NoKernelPickle

    def before_execution(self, submission):
        import nbformat
        self.cells = [c.source for c in submission.cells if c.cell_type == "code"]
        if self.spec is None:
            return submission
        names = ["STUDENT_ID", "params"]
        probes = {}
        for q in self.questions.values():
            names += [n for n in q.get("values", ()) if n not in names]
            for fname, inputs in q.get("probes", {}).items():
                probes[fname] = (inputs, q.get("forbidden", ()))
        submission.cells.append(nbformat.v4.new_code_cell(
            sealed.export_source(self.answers_path, names, probes)))
        return submission

    def _static_uses(self):
        """Per question, the forbidden package calls that the student's own cells name."""
        own = [c for c in self.cells if c.strip() not in self.template]
        text = "\n".join(line.split("#")[0] for c in own for line in c.splitlines())
        return {q: sorted(n for n in spec.get("forbidden", ()) if n in text)
                for q, spec in self.questions.items()}

    def after_grading(self, results):
        notes, graded = [], None
        if self.error is None and sealed.fingerprint() != self.fingerprint:
            self.error = "the grading environment (packages or standard library) was altered: nothing is graded"
        if self.error is None:
            try:
                with open(self.answers_path) as f:
                    answers = json.load(f)
            except (OSError, ValueError):
                answers = None
                self.error = "the notebook did not run to its end: no answers were exported"
        if self.error is None:
            graded = sealed.run_fresh(self.spec, answers, self.submission_metadata)
            notes = graded["notes"]
            for q, uses in self._static_uses().items():
                if uses and q in graded["questions"]:
                    g = graded["questions"][q]
                    g["score"] = 0.0
                    g["messages"].append(
                        f"no points: your cells call the package's own implementation of this step "
                        f"({', '.join(uses)}); the question asks you to write it yourself")
        results.clear_results()
        results._catastrophic_error = None
        if graded is None:
            for q, spec in getattr(self, "questions", {"sealed": {"points": 0}}).items():
                results.results[q] = SealedResult(q, spec["points"], 0.0, [self.error])
            record = {"student_id": None, "digest": None, "notes": [self.error]}
        else:
            for q, g in graded["questions"].items():
                results.results[q] = SealedResult(q, g["points"], g["score"], g["messages"])
            record = {"student_id": graded["student_id"], "digest": graded["digest"], "notes": notes}
        results.set_output("rowcouple-sealed " + json.dumps(record, sort_keys=True))
        results.set_plugin_data("rowcouple.teaching.otter_plugin.SealedGrader", record)
        shutil.rmtree(self.out_dir, ignore_errors=True)
