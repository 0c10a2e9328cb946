"""Tests of the ``rowcouple`` command line interface."""

import subprocess
import sys

import pytest

import rowcouple
from rowcouple import cli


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
    def bad_figures(out_dir):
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
