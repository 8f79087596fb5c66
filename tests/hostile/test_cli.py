"""The command line itself, through real subprocesses (a handful: each costs an interpreter):
argparse's complaints are one line and exit 2, not a usage block; so is a standard output that
cannot be written; and a user who can write neither the checkout nor HOME still runs everything."""

import json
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
    proc = subprocess.run([sys.executable, "-m", "evtorque.pipeline.cli", *argv], capture_output=True, text=True,
                          cwd=tmp_path, timeout=120)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("evtorque: error: ") and pattern in lines[0] and "--help" in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_bad_input_through_a_subprocess_is_one_line_and_exit_2(tmp_path):
    """The whole path, as a user meets it: a plain file as --out."""
    (tmp_path / "out").write_text("mine")
    proc = subprocess.run([sys.executable, "-m", "evtorque.pipeline.cli", "cycle", "artemis-urban", "--out", "out"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert proc.returncode == 2 and proc.stderr.strip() == (
        "evtorque: error: out: exists and is not a folder; expected an output folder")
    assert (tmp_path / "out").read_text() == "mine"


# ---- issue 27, item 11: an empty argument is the current folder as a path and the default as a name
@pytest.mark.parametrize("argv, option", [
    (["evaluate", "--model", "m", "--data", "", "--out", "e"], "--data"),  # read 41 datasets below . for 68 s
    (["coverage", "", "--out", "c"], "DATASET"),
    (["cycle", "artemis-urban", "--vehicle", "", "--out", "c"], "--vehicle"),  # drove the default car
    (["generate", "--scenario", "", "--seed", "0", "--out", "g"], "--scenario"),  # the current folder as scenario
    (["scenario", "new", "s", "--seed", "1", "--fill-gaps", ""], "--fill-gaps"),  # no gap filling, silently
    (["batch", "b.toml", "--out", ""], "--out"),  # the batch file's [batch] out instead
    (["realism", "a.parquet", "--out", ""], "--out"),  # printed only
    (["batch", "b.toml", "--scheduler", ""], "--scheduler"),  # the local pool instead
    (["report", ""], "DIR"),
    (["train", "--data", "d", "--inputs", "pedal_pct", " ", "--out", "t"], "--inputs"),
])
def test_empty_arguments_are_refused(cli, tmp_path, monkeypatch, argv, option):
    monkeypatch.chdir(tmp_path)
    cli.refused(rf"argument {option}: '\s*' is empty; expected a name or a path \('\.' is the current folder\)",
                *argv, watch=[tmp_path])


def test_empty_paths_in_the_library(tmp_path, monkeypatch):
    """The same for library callers (batch files refuse empty strings in their own check)."""
    from evtorque.pipeline.coverage.analysis import coverage
    from evtorque.pipeline.errors import InputError
    from evtorque.pipeline.scenario.model import resolve_scenario
    from evtorque.vehicle import load_vehicle_params
    from evtorque.vehicle.errors import VehicleParamsError

    monkeypatch.chdir(tmp_path)
    with pytest.raises(InputError, match=r"'': an empty dataset argument; expected datasets"):
        coverage([""], tmp_path / "c")
    with pytest.raises(InputError, match=r"scenario '': empty; expected a scenario folder or one of: .*rwd_loop"):
        resolve_scenario("")
    with pytest.raises(VehicleParamsError, match=r"vehicle '': empty; expected a name in vehicle/params"):
        load_vehicle_params("")
    assert list(tmp_path.iterdir()) == []


def test_standard_output_full_or_closed(tmp_path):
    """`scenario list > /dev/full` and a reader that closed the pipe (`| head`): one line, exit 2."""
    import os

    with open("/dev/full", "w") as full:
        proc = subprocess.run([sys.executable, "-m", "evtorque.pipeline.cli", "scenario", "list"], stdout=full,
                              stderr=subprocess.PIPE, text=True, cwd=tmp_path, timeout=120)
    assert proc.returncode == 2 and proc.stderr == "evtorque: error: standard output: No space left on device\n"
    read, write = os.pipe()
    os.close(read)  # the reader is gone before the first line
    try:
        proc = subprocess.run([sys.executable, "-m", "evtorque.pipeline.cli", "scenario", "list"], stdout=write,
                              stderr=subprocess.PIPE, text=True, cwd=tmp_path, timeout=120)
    finally:
        os.close(write)
    assert proc.returncode == 2 and proc.stderr == "evtorque: error: standard output: Broken pipe\n"


_NO_CACHE_PROBE = """
import json, os, sys
import evtorque.ident.network, evtorque.vehicle._kernel as kernel
from evtorque.pipeline.cli import main
try:
    main(["--version"])
except SystemExit as done:
    status = done.code
print(json.dumps({"status": status, "cache": kernel._CACHE, "cache_dir": os.environ.get("NUMBA_CACHE_DIR"),
                  "kernel_cache": kernel.run.stats.cache_path, "kernel": kernel.__file__,
                  "compiled": sum(len(f.signatures) for f in vars(kernel).values() if hasattr(f, "signatures"))}))
"""


def test_no_writable_checkout_nor_home(tmp_path):
    """numba's places (__pycache__ beside the kernels, ~/.cache) cannot be written: the cache goes to a
    private folder in the temporary folder, and --version compiles nothing. (The checkout is copied
    with its __pycache__ a plain file: root writes into read-only folders.)"""
    import os
    import shutil
    from pathlib import Path

    from evtorque import vehicle

    root = Path(vehicle.__file__).resolve().parents[1]
    src = tmp_path / "src"  # a source tree of its own (evtorque/ finds its subpackages beside itself)
    for package in ("evtorque", "vehicle", "ident", "pipeline", "sumo_scenarios"):
        shutil.copytree(root / package, src / package, ignore=shutil.ignore_patterns("__pycache__", "build"))
        (src / package / "__pycache__").write_text("not a folder")
    shutil.copy(root / "pyproject.toml", src / "pyproject.toml")
    (tmp_path / "home").write_text("not a folder either")
    (tmp_path / "tmp").mkdir()
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_") and k != "XDG_CACHE_HOME"}
    env.update(HOME=str(tmp_path / "home" / "user"), TMPDIR=str(tmp_path / "tmp"), PYTHONDONTWRITEBYTECODE="1",
               PYTHONPATH=str(src))
    proc = subprocess.run([sys.executable, "-c", _NO_CACHE_PROBE], capture_output=True, text=True, cwd=tmp_path,
                          env=env, timeout=300)
    assert proc.returncode == 0, proc.stderr
    got = json.loads(proc.stdout.strip().splitlines()[-1])
    private = tmp_path / "tmp" / f"evtorque-numba-{os.getuid()}"
    assert got["status"] == 0 and got["kernel"] == str(src / "vehicle" / "_kernel.py")
    assert got["cache"] is True and got["cache_dir"] == str(private) and got["kernel_cache"].startswith(str(private))
    assert got["compiled"] == 0
    assert (private.stat().st_mode & 0o777) == 0o700


def test_no_cache_folder_anywhere(tmp_path):
    """Nothing writable (the temporary folder neither): compile without a cache."""
    from evtorque.vehicle.numba_cache import choose_cache_dir

    (tmp_path / "file").write_text("a file: no folder can be made below it")
    blocked = tmp_path / "file"
    source = blocked / "vehicle" / "_kernel.py"
    assert choose_cache_dir(str(source), {"HOME": str(blocked)}, str(blocked)) is None
    assert choose_cache_dir(str(source), {"HOME": str(blocked)}, str(tmp_path)) == str(
        tmp_path / f"evtorque-numba-{__import__('os').getuid()}")
    assert choose_cache_dir(str(source), {"HOME": str(tmp_path)}, str(blocked)) == ""  # ~/.cache/numba
