"""Outputs that are complete or absent, a manifest written last, an output folder checked first.

The probes of issue 23 ("interrupted, hostile and huge") about the output folder: a
symbolic link named like an output was written through, an output name that is a
directory was found only after all the work, and nothing told a partial folder from
a complete one.
"""

from __future__ import annotations

import dataclasses
import json
import os

import numpy as np
import pytest

from rowcouple import cli
from rowcouple.base import atomic
from rowcouple.paper import data as paper
from rowcouple.paper import figures
from rowcouple.paper import verdicts


# ------------------------------------------------------------------ atomic_write
def test_atomic_write_moves_a_complete_file_into_place(tmp_path):
    path = atomic.atomic_write(tmp_path, "a.csv", lambda fh: fh.write("x,y\n1,2\n"), text=True)
    assert path == str(tmp_path / "a.csv") and (tmp_path / "a.csv").read_text() == "x,y\n1,2\n"
    assert sorted(os.listdir(tmp_path)) == ["a.csv"]          # no temporary file left
    mask = os.umask(0)
    os.umask(mask)
    assert os.stat(path).st_mode & 0o777 == 0o666 & ~mask     # an ordinary file's mode


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    (tmp_path / "a.csv").write_text("old")

    def half(fh):
        fh.write("new, half")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic.atomic_write(tmp_path, "a.csv", half, text=True)
    assert (tmp_path / "a.csv").read_text() == "old"
    assert os.listdir(tmp_path) == ["a.csv"]


def test_a_symlink_named_like_an_output_is_refused_and_its_target_untouched(tmp_path):
    outside = tmp_path / "somefile"
    outside.write_text("precious")
    out = tmp_path / "out"
    out.mkdir()
    (out / "fig5.csv").symlink_to(outside)
    with pytest.raises(ValueError, match="symbolic link"):
        atomic.atomic_write(out, "fig5.csv", lambda fh: fh.write(b"x"))
    with pytest.raises(ValueError, match="symbolic link"):
        figures.write_csv(out / "fig5.csv", ["a"], {"a": [1.0]})
    assert outside.read_text() == "precious" and (out / "fig5.csv").is_symlink()


@pytest.mark.parametrize("name", ["", ".", "..", "sub/a.csv", "../a.csv"])
def test_an_output_name_must_be_a_plain_file_name(tmp_path, name):
    with pytest.raises(ValueError, match="plain file name"):
        atomic.check_target(tmp_path, name)


def test_a_directory_or_fifo_named_like_an_output_is_refused(tmp_path):
    (tmp_path / "fig9.png").mkdir()
    with pytest.raises(ValueError, match="is a directory"):
        atomic.check_target(tmp_path, "fig9.png")
    os.mkfifo(tmp_path / "pipe")
    with pytest.raises(ValueError, match="not a regular file"):
        atomic.check_target(tmp_path, "pipe")


def test_leftover_parts_are_removed_by_the_next_run(tmp_path):
    (tmp_path / f"{atomic.PART_PREFIX}fig9.png.abc{atomic.PART_SUFFIX}").write_bytes(b"half")
    (tmp_path / atomic.MANIFEST).write_text("{}")
    (tmp_path / "notes.part").write_text("the user's")
    atomic.start_run(tmp_path)
    assert sorted(os.listdir(tmp_path)) == ["notes.part"]


# ------------------------------------------------------------------ the manifest
def _folder(tmp_path):
    for name, text in (("a.csv", "1\n"), ("b.png", "png")):
        atomic.atomic_write(tmp_path, name, lambda fh, t=text: fh.write(t), text=True)
    return atomic.write_manifest(tmp_path, ["a.csv", "b.png"], command=["rowcouple", "x"], version="9",
                                 variant="faithful")


def test_the_manifest_lists_names_sizes_hashes_command_and_version(tmp_path):
    record = json.loads(open(_folder(tmp_path)).read())
    assert record["format"] == atomic.MANIFEST_FORMAT and record["version"] == "9"
    assert record["command"] == ["rowcouple", "x"] and record["variant"] == "faithful"
    assert [(f["name"], f["size"]) for f in record["files"]] == [("a.csv", 2), ("b.png", 3)]
    assert record["files"][0]["sha256"] == atomic.sha256_of(tmp_path / "a.csv")
    assert atomic.verify_manifest(tmp_path) == []


def test_verify_finds_a_changed_a_missing_and_a_replaced_file(tmp_path):
    _folder(tmp_path)
    (tmp_path / "a.csv").write_text("2\n")                   # same size, other bytes
    os.unlink(tmp_path / "b.png")
    problems = atomic.verify_manifest(tmp_path)
    assert problems == ["a.csv: SHA-256 differs from the manifest's", "b.png: missing"]
    (tmp_path / "b.png").symlink_to(tmp_path / "a.csv")
    assert "symbolic link" in atomic.verify_manifest(tmp_path)[1]


def test_without_a_manifest_a_folder_is_not_complete(tmp_path):
    with pytest.raises(ValueError, match="did not finish"):
        atomic.verify_manifest(tmp_path)
    (tmp_path / atomic.MANIFEST).write_text("[1, 2]")
    with pytest.raises(ValueError, match="not a manifest"):
        atomic.verify_manifest(tmp_path)


# -------------------------------------------------------- the runner, made tiny
@pytest.fixture
def tiny_registry(monkeypatch):
    """One quick figure instead of the paper's (the runner's logic, not its physics)."""
    spec = paper.FIGURES["fig9"]
    table = {"frequency_ratio": np.array([0.9, 1.0]), "solution": np.array(["AC", "AC"], dtype=object),
             "response_ratio": np.array([1.0, 1.1])}
    fake = paper.FigureSpec(spec.name, spec.title, spec.columns, lambda variant: table, "tiny", spec.draw)
    monkeypatch.setattr(paper, "FIGURES", {"fig9": fake})
    monkeypatch.setattr(paper, "COLUMNS", {"fig9": spec.columns})
    monkeypatch.setattr(verdicts, "claims", lambda data, first, variant: {c: ["x"] for c in verdicts.CLAIM_COLUMNS})
    return fake


def test_a_run_writes_its_manifest_last_and_check_accepts_it(tiny_registry, tmp_path, capsys):
    run = figures.generate(tmp_path, jobs=1, verbose=False)
    names = ["fig9.csv", "fig9.png", "claims.csv", "timings.csv"]
    assert [os.path.basename(p) for p in run.written] == names
    assert run.manifest == str(tmp_path / atomic.MANIFEST)
    last = max(os.listdir(tmp_path), key=lambda n: os.stat(tmp_path / n).st_mtime_ns)
    assert last == atomic.MANIFEST
    assert [f["name"] for f in atomic.read_manifest(tmp_path)["files"]] == names
    assert figures.check(tmp_path) == []
    assert cli.main(["figures", "--check", str(tmp_path)]) == 0
    assert "complete (4 files" in capsys.readouterr().out
    # a stale file from another run is caught
    (tmp_path / "claims.csv").write_text("stale")
    assert cli.main(["figures", "--check", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "claims.csv" in err and "not a complete run" in err


def test_check_of_a_folder_without_manifest_or_of_no_folder(tmp_path, capsys):
    (tmp_path / "claims.csv").write_text("stale")
    assert cli.main(["figures", "--check", str(tmp_path)]) == 1
    assert "did not finish" in capsys.readouterr().err
    assert cli.main(["figures", "--check", str(tmp_path / "nothing")]) == 2
    assert "not a directory" in capsys.readouterr().err


def test_a_run_removes_the_old_manifest_before_it_writes(tiny_registry, tmp_path, monkeypatch):
    figures.generate(tmp_path, jobs=1, verbose=False)

    def fail(*args):
        assert not (tmp_path / atomic.MANIFEST).exists()   # partial from the first write on
        raise RuntimeError("a figure failed")
    monkeypatch.setattr(figures, "_compute", fail)
    with pytest.raises(RuntimeError):
        figures.generate(tmp_path, jobs=1, verbose=False)
    with pytest.raises(ValueError, match="did not finish"):
        figures.check(tmp_path)


@pytest.fixture
def no_compute(monkeypatch):
    def compute(*args, **kwargs):
        raise AssertionError("computed before the output names were checked")
    monkeypatch.setattr(figures, "_compute", compute)


@pytest.mark.parametrize("kind", ["symlink", "directory", "manifest-directory"])
def test_an_unusable_output_name_is_refused_before_any_work(tmp_path, capsys, no_compute, kind):
    outside = tmp_path / "somefile"
    outside.write_text("precious")
    out = tmp_path / "out"
    out.mkdir()
    (out / "fig2.csv").write_text("old")
    if kind == "symlink":
        (out / "fig5.csv").symlink_to(outside)
    elif kind == "directory":
        (out / "fig9.png").mkdir()
    else:
        (out / atomic.MANIFEST).mkdir()
    assert cli.main(["figures", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and ("symbolic link" in err or "is a directory" in err)
    assert outside.read_text() == "precious" and (out / "fig2.csv").read_text() == "old"


def test_an_error_of_a_figure_in_a_worker_is_itself_not_a_broken_pool(tiny_registry, tmp_path, monkeypatch):
    from rowcouple.base.errors import DomainError

    def refuse(variant):
        raise DomainError("fig9 refused", parameter="gaps", value=1e5, limit=10.0)
    monkeypatch.setitem(paper.FIGURES, "fig9", dataclasses.replace(paper.FIGURES["fig9"], data=refuse))
    with pytest.raises(DomainError) as info:
        figures._compute(2, "faithful", str(tmp_path), {}, False, {})
    assert info.value.parameter == "gaps" and info.value.limit == 10.0
    assert not [n for n in os.listdir(tmp_path) if n.endswith(atomic.PART_SUFFIX)]


def test_the_jobs_limit_is_the_runners(capsys):
    assert cli.MAX_JOBS == figures.MAX_JOBS
    with pytest.raises(ValueError, match="jobs"):
        figures.generate("unused", jobs=10**20)
