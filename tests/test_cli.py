"""Tests of the ``rowcouple`` command line interface."""

import os
import re
import subprocess
import sys

import numpy as np
import pytest

import rowcouple
from rowcouple import cli
from rowcouple.paper import figures
from rowcouple.paper import data as paper


def test_module_help_exits_zero():
    result = subprocess.run(
        [sys.executable, "-m", "rowcouple", "--help"],
        capture_output=True, text=True, timeout=60, check=False,
    )
    assert result.returncode == 0, result.stderr
    assert "demo" in result.stdout and "figures" in result.stdout


def test_missing_command_is_a_usage_error():
    with pytest.raises(SystemExit) as excinfo:
        cli.main([])
    assert excinfo.value.code == 2


def test_format_table_has_labels_and_five_significant_digits():
    table = [[complex(1.23456789, -2.0) if i == j else 0.0 for j in range(5)]
             for i in range(5)]
    text = cli.format_table(table)
    lines = text.splitlines()
    assert len(lines) == 6
    for label in cli.COLUMN_LABELS:
        assert label in lines[0]
    for line, label in zip(lines[1:], cli.ROW_LABELS):
        assert line.startswith(label)
    assert "1.2346-2j" in lines[1]


def test_format_table_rejects_wrong_shape():
    with pytest.raises(ValueError, match="5x5"):
        cli.format_table([[1.0, 2.0]])


def test_value_error_is_one_line_with_exit_code_2(monkeypatch, capsys):
    def bad_figures(out_dir, *args):
        raise ValueError(f"cannot write to\n{out_dir}")

    monkeypatch.setattr(cli, "run_figures", bad_figures)
    assert cli.main(["figures", "--out", "somewhere"]) == 2
    err = capsys.readouterr().err
    assert err == "rowcouple: error: cannot write to somewhere\n"


def _require(name):
    """Skip the test when ``rowcouple.<name>`` is not written yet."""
    if not hasattr(rowcouple, name):
        pytest.skip(f"rowcouple.{name} is not available yet")


def test_demo_prints_table_of_configuration_one_rotor(capsys):
    _require("linsub_table")
    _require("resonant_ibpa_deg")
    assert cli.main(["demo"]) == 0
    out = capsys.readouterr().out
    for label in (*cli.ROW_LABELS, *cli.COLUMN_LABELS):
        assert label in out
    assert "Resonant IBPAs" in out


# ------------------------------------------------------------ rowcouple figures
@pytest.fixture
def no_compute(monkeypatch):
    """Fail if the figures are computed: the output directory must be refused first."""
    def compute(*args, **kwargs):
        raise AssertionError("computed before the output directory was checked")
    monkeypatch.setattr(figures, "_compute", compute)


def _one_error_line(capsys, *words):
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("rowcouple: error: "), err
    for w in words:
        assert w in err
    return err


def test_out_is_a_file(tmp_path, capsys, no_compute):
    path = tmp_path / "fig.txt"
    path.write_text("x")
    assert cli.main(["figures", "--out", str(path)]) == 2
    _one_error_line(capsys, "is a file", str(path))


def test_out_is_empty(capsys, no_compute):
    assert cli.main(["figures", "--out", ""]) == 2
    _one_error_line(capsys, "empty")


def test_out_under_a_file(tmp_path, capsys, no_compute):
    (tmp_path / "file").write_text("x")
    assert cli.main(["figures", "--out", str(tmp_path / "file" / "sub")]) == 2
    _one_error_line(capsys, "cannot create", "is a file")
    assert not (tmp_path / "file" / "sub").exists()


def test_out_not_writable(tmp_path, capsys, monkeypatch, no_compute):
    """A real write probe, not the permission bits (root may write anyway): a directory
    whose probe write fails is refused before any work."""
    def refuse(*args, **kwargs):
        raise PermissionError(13, "Permission denied")
    monkeypatch.setattr(figures.tempfile, "NamedTemporaryFile", refuse)
    assert cli.main(["figures", "--out", str(tmp_path)]) == 2
    _one_error_line(capsys, "cannot write into", "Permission denied")


@pytest.mark.skipif(hasattr(os, "geteuid") and os.geteuid() == 0, reason="root writes into read-only directories")
def test_out_read_only_directory(tmp_path, capsys, no_compute):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        assert cli.main(["figures", "--out", str(ro)]) == 2
        _one_error_line(capsys, "cannot write into")
    finally:
        ro.chmod(0o700)


def test_version(capsys):
    with pytest.raises(SystemExit) as excinfo:
        cli.main(["--version"])
    assert excinfo.value.code == 0
    assert capsys.readouterr().out.strip() == f"rowcouple {rowcouple.__version__}"


def test_figures_help_says_how_long_and_that_it_overwrites(capsys):
    with pytest.raises(SystemExit):
        cli.main(["figures", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "overwritten" in out and "s with 2 jobs" in out and "1-2 minutes" in out
    assert "--jobs" in out and "--variant" in out


@pytest.mark.parametrize("bad", ["0", "-1", "two"])
def test_jobs_must_be_a_positive_whole_number(bad, capsys):
    with pytest.raises(SystemExit) as excinfo:
        cli.main(["figures", "--jobs", bad])
    assert excinfo.value.code == 2
    assert "--jobs" in capsys.readouterr().err


def test_jobs_and_variant_reach_the_run(monkeypatch, tmp_path, capsys):
    seen = {}

    def generate(out_dir, **kwargs):
        seen.update(kwargs, out_dir=out_dir)
        return figures.Run([], {}, {}, {}, kwargs["variant"], [], 0.0)
    monkeypatch.setattr(figures, "generate", generate)
    argv = ["figures", "--out", str(tmp_path), "--jobs", "1", "--variant", "paper"]
    assert cli.main(argv) == 0
    assert seen.pop("command") == ["rowcouple", *argv]  # recorded in the manifest
    assert seen == {"out_dir": str(tmp_path), "jobs": 1, "variant": "paper"}


def test_os_error_while_writing_is_one_line_with_exit_code_1(monkeypatch, tmp_path, capsys):
    def generate(out_dir, **kwargs):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(figures, "generate", generate)
    assert cli.main(["figures", "--out", str(tmp_path)]) == 1
    _one_error_line(capsys, "No space left")


def test_progress_line_per_figure(monkeypatch, tmp_path, capfd):
    """Each figure reports on stderr when it is written, so a long run is not silent."""
    spec = paper.FIGURES["fig9"]
    table = {"frequency_ratio": np.array([0.9, 1.0]), "solution": np.array(["AC", "AC"], dtype=object),
             "response_ratio": np.array([1.0, 1.1])}
    fake = paper.FigureSpec(spec.name, spec.title, spec.columns, lambda variant: table, "tiny", spec.draw)
    monkeypatch.setattr(paper, "FIGURES", {"fig9": fake})
    data, timings, written = figures._compute(1, "faithful", str(tmp_path), {}, True, {})
    err = capfd.readouterr().err
    assert len(err.splitlines()) == 1 and "fig9" in err and "done" in err
    assert [os.path.basename(p) for p in written] == ["fig9.csv", "fig9.png"]


def test_run_says_what_it_overwrites_and_prints_a_short_summary(figure_run, monkeypatch, tmp_path, capsys):
    """A second run into the same directory says it overwrites; the claims are a
    summary of a few short lines plus the path of claims.csv; no wall time in claims.csv."""
    run = figure_run("faithful")
    for name in paper.COLUMNS:
        (tmp_path / f"{name}.csv").write_text("old")
    monkeypatch.setattr(figures, "_compute", lambda *a: (run.data, run.timings, []))
    figures.generate(tmp_path, verbose=True)
    out, err = capsys.readouterr()
    assert f"overwriting {len(paper.COLUMNS)} existing files in {tmp_path}" in err
    lines = out.splitlines()
    assert lines[0].startswith("claims of the paper (faithful model): ") and "(of 23)" in lines[0]
    assert all(len(line) <= 100 for line in lines if str(tmp_path) not in line)
    assert any(str(tmp_path / "claims.csv") in line for line in lines)
    assert len(lines) < 16


# ----------------------------------------------------------------- rowcouple demo
def test_demo_explains_the_nan_columns(capsys):
    """Below resonance the acoustic coefficients do not exist: say why, not 'nan'."""
    assert cli.main(["demo", "--ibpa", "-150"]) == 0
    out = capsys.readouterr().out
    assert not re.search(r"\bnan\b", out)
    assert cli.NOT_AVAILABLE in out and "sub-resonant" in " ".join(out.split())
    assert "-20.344 < beta < 146.36" in out


def test_demo_has_no_explanation_when_every_wave_propagates(capsys):
    assert cli.main(["demo"]) == 0
    assert "sub-resonant" not in capsys.readouterr().out


def test_demo_prints_no_negative_zero(capsys):
    """With M = 0 the resonant IBPAs are +-0 (no cut-on window): print 0, not -0."""
    assert cli.main(["demo", "--mach", "0"]) == 0
    line = [l for l in capsys.readouterr().out.splitlines() if l.startswith("Resonant IBPAs")][0]
    assert line == "Resonant IBPAs [deg]: 0, 0"


def test_modes_option_names_the_coupled_mode_variant(tmp_path, monkeypatch):
    """``--modes K`` runs the figures with the coupled-mode variant ``modesK``; bad K is
    one error line and exit 2; it excludes ``--variant``."""
    seen = {}
    monkeypatch.setattr(cli, "run_figures", lambda out, jobs, variant: seen.update(variant=variant) or 0)
    assert cli.main(["figures", "--out", str(tmp_path), "--modes", "2"]) == 0
    assert seen["variant"] == "modes2"
    for bad in (["--modes", "-1"], ["--modes", "9"], ["--modes", "x"], ["--modes", "1", "--variant", "paper"]):
        with pytest.raises(SystemExit) as exc:
            cli.main(["figures", "--out", str(tmp_path), *bad])
        assert exc.value.code == 2
    assert cli.MAX_MODES == paper.MAX_FIGURE_MODES


def test_modes_beyond_the_supported_domain_fail_before_any_work(tmp_path, capsys):
    """``--modes 8``: the eighth-order waves reach configuration I's stator at a reduced
    frequency above the supported 100. The run says so in one line and exits 2 within
    seconds, before a cascade is built or a file written (the old folder is left whole)."""
    import time

    from rowcouple.isolated import interface

    (tmp_path / "keep.txt").write_text("x")
    interface.cache_clear()
    t0 = time.perf_counter()
    assert cli.main(["figures", "--out", str(tmp_path), "--modes", "8"]) == 2
    assert time.perf_counter() - t0 < 30.0
    err = capsys.readouterr().err
    assert "rowcouple: error:" in err and "reduced_frequency" in err and "Traceback" not in err
    assert interface.cache_info().currsize == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.txt"]
