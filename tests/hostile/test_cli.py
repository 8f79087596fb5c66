"""The command line itself, through real subprocesses (a handful: each costs an interpreter):
argparse's complaints are one line and exit 2, not a usage block."""

import subprocess
import sys

import pytest


@pytest.mark.parametrize("argv, pattern", [
    ([], "the following arguments are required: COMMAND"),
    (["cycle", "artemis-urban"], "the following arguments are required: --out"),
    (["generate", "--scenario", "rwd_loop", "--seed", "zero", "--out", "x"], "argument --seed: invalid int value: 'zero'"),
    (["coverage", "a.parquet", "--out", "x", "--bogus"], "unrecognized arguments: --bogus"),
    (["cycle", "artemis-urban", "--out", "x", "--unit", "furlong/fortnight"], "argument --unit: invalid choice"),
])
def test_argparse_errors_are_one_line(argv, pattern, tmp_path):
    proc = subprocess.run([sys.executable, "-m", "pipeline.cli", *argv], capture_output=True, text=True,
                          cwd=tmp_path, timeout=120)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("evtorque: error: ") and pattern in lines[0] and "--help" in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_bad_input_through_a_subprocess_is_one_line_and_exit_2(tmp_path):
    """The whole path, as a user meets it: a plain file as --out."""
    (tmp_path / "out").write_text("mine")
    proc = subprocess.run([sys.executable, "-m", "pipeline.cli", "cycle", "artemis-urban", "--out", "out"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert proc.returncode == 2 and proc.stderr.strip() == (
        "evtorque: error: out: exists and is not a folder; expected an output folder")
    assert (tmp_path / "out").read_text() == "mine"
