"""A command stopped from outside: SIGTERM unwinds it as Ctrl-C does (exit 143, one line, the earlier
output put back, nothing staged left), and what a run killed outright (SIGKILL) left is repaired by
the next run of a command on that folder."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from evtorque.pipeline.outputs import check_output_dir, replacing_output, staged_output
from tests.hostile.conftest import snapshot
from tests.stderr import error_lines


class _Unhandled(Exception):
    """SIGTERM reached the test itself: the command had no handler of its own."""


@pytest.fixture(autouse=True)
def sigterm_guard():
    """A SIGTERM the command does not handle fails the test instead of ending the test run."""
    def unhandled(signum, frame):
        raise _Unhandled("SIGTERM was not handled by the command")

    old = signal.signal(signal.SIGTERM, unhandled)
    yield
    signal.signal(signal.SIGTERM, old)


def _terminate_self(*args, **kwargs):
    """Stand-in for a step of the work: SIGTERM arrives while it runs."""
    os.kill(os.getpid(), signal.SIGTERM)
    time.sleep(30)  # the handler raises long before


def _terminated(cli, *argv) -> None:
    status, _, err = cli(*argv)
    assert status == 143, f"exit {status}: {err}"
    assert err.strip().splitlines() == ["evtorque: terminated (SIGTERM)"], err


def _earlier_run(folder: Path) -> Path:
    folder.mkdir(parents=True)
    (folder / "run.json").write_text(json.dumps({"report": "report.html"}))
    (folder / "report.html").write_text("<p>the earlier run</p>")
    (folder / "lap").mkdir()
    (folder / "lap" / "summary.json").write_text(json.dumps({"samples": 1}))
    return folder


def test_sigterm_during_run_puts_the_earlier_run_back(tmp_path):
    """The whole path, a real process: SIGTERM once the earlier run is set aside."""
    out = _earlier_run(tmp_path / "F")
    before = snapshot(tmp_path)
    proc = subprocess.Popen([sys.executable, "-m", "evtorque.pipeline.cli", "run", "--out", str(out)], cwd=tmp_path,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 120
        while not any(p.name.startswith(".previous-") for p in out.iterdir()):
            assert proc.poll() is None and time.monotonic() < deadline, "the run never set the earlier one aside"
            time.sleep(0.02)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 143 and error_lines(err) == ["evtorque: terminated (SIGTERM)"], err
    assert err.strip().splitlines()[-1] == "evtorque: terminated (SIGTERM)"  # progress before it, nothing after
    assert snapshot(tmp_path) == before


def test_sigterm_with_a_half_written_lap_puts_the_earlier_run_back(cli, tmp_path, monkeypatch):
    out = _earlier_run(tmp_path / "F")
    before = snapshot(tmp_path)

    def stages(out, **kwargs):  # the lap half-written, then SIGTERM
        (out / "lap").mkdir()
        (out / "lap" / "dataset.parquet").write_bytes(b"PAR1 half")
        _terminate_self()

    monkeypatch.setattr("evtorque.pipeline.jobs.main._run_stages", stages)
    _terminated(cli, "run", "--out", out)
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("earlier", [False, True])
def test_sigterm_while_coverage_stages_leaves_nothing(cli, urban_dataset, tmp_path, monkeypatch, earlier):
    out = tmp_path / "cov"
    if earlier:
        out.mkdir()
        (out / "coverage.json").write_text(json.dumps({"reachable_bins": 1}))
    before = snapshot(tmp_path)
    monkeypatch.setattr("evtorque.pipeline.coverage.analysis.write_json", _terminate_self)
    _terminated(cli, "coverage", urban_dataset, "--out", out)
    assert snapshot(tmp_path) == before  # no .staging-*, no new --out folder


def test_sigterm_while_the_staged_files_move_in_waits_for_the_renames(cli, urban_dataset, tmp_path, monkeypatch):
    """SIGTERM between two renames of the swap: held until the renames are done, then the earlier
    output is put back whole (not half old, half new)."""
    out = tmp_path / "cov"
    out.mkdir()
    (out / "coverage.json").write_text(json.dumps({"reachable_bins": 1}))
    (out / "old.png").write_bytes(b"old")
    before = snapshot(tmp_path)
    real = os.replace

    def replace(src, dst):
        if ".staging-" in str(src):
            os.kill(os.getpid(), signal.SIGTERM)
        real(src, dst)

    monkeypatch.setattr(os, "replace", replace)
    _terminated(cli, "coverage", urban_dataset, "--out", out)
    monkeypatch.setattr(os, "replace", real)
    assert snapshot(tmp_path) == before


# ---- SIGKILL: the next run repairs ---------------------------------------------------------
def _earlier_coverage(folder: Path) -> None:
    folder.mkdir()
    (folder / "coverage.json").write_text(json.dumps({"reachable_bins": 1}))
    (folder / "old.png").write_bytes(b"old")
    (folder / "old").mkdir()
    (folder / "old" / "table.csv").write_text("a,b\n")


def _write_new(target: Path) -> None:
    (target / "coverage.json").write_text(json.dumps({"reachable_bins": 2}))
    (target / "new.png").write_bytes(b"new")


_STEPS = ((os, "replace"), (os, "rmdir"), (shutil, "rmtree"))


def _steps_of(context, out: Path) -> tuple[int, int]:
    """(file-system steps a run of `context` takes, the step that makes the new output the one)."""
    calls, real = [], {name: getattr(mod, name) for mod, name in _STEPS}

    def recording(name):
        def step(*args, **kwargs):
            calls.append((name, *map(str, args[:2])))
            return real[name](*args, **kwargs)
        return step

    for mod, name in _STEPS:
        setattr(mod, name, recording(name))
    try:
        with context(out, "coverage") as target:
            _write_new(target)
    finally:
        for mod, name in _STEPS:
            setattr(mod, name, real[name])
    commit = next(k for k, c in enumerate(calls, 1) if c[0] == "replace" and "/.previous-" in c[1]
                  and "/.discard-" in c[2])
    return len(calls), commit


def _killed_at(context, out: Path, k: int) -> None:
    """Run `context` into `out` in a child process that dies at its k-th file-system step (as under
    SIGKILL: no cleanup runs)."""
    pid = os.fork()
    if pid == 0:  # the child: never returns into pytest
        try:
            count = [0]
            real = {name: getattr(mod, name) for mod, name in _STEPS}

            def dying(name):
                def step(*args, **kwargs):
                    count[0] += 1
                    if count[0] == k:
                        os._exit(9)
                    return real[name](*args, **kwargs)
                return step

            for mod, name in _STEPS:
                setattr(mod, name, dying(name))
            with context(out, "coverage") as target:
                _write_new(target)
        finally:
            os._exit(0)
    os.waitpid(pid, 0)


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_a_run_killed_at_any_step_is_repaired_by_the_next_check(tmp_path, context):
    """Killed before the new output is complete: the earlier output back as it was; after: the new
    one alone. Either way no working folder is left."""
    probe = tmp_path / "probe"
    _earlier_coverage(probe)
    steps, commit = _steps_of(context, probe)
    new = snapshot(probe)
    for k in range(1, steps + 1):
        out = tmp_path / f"killed_at_{k}"
        _earlier_coverage(out)
        earlier = snapshot(out)
        _killed_at(context, out, k)
        check_output_dir(out, "coverage")  # what the next coverage run does first
        after = {p.replace(str(out), str(probe)): v for p, v in snapshot(out).items()}
        if k <= commit:
            assert snapshot(out) == earlier, f"killed at step {k} of {steps}"
        else:
            assert after == new, f"killed at step {k} of {steps}"


def test_a_live_runs_folders_are_not_taken_for_leftovers(tmp_path):
    out = tmp_path / "cov"
    _earlier_coverage(out)
    with staged_output(out, "coverage") as stage:
        _write_new(stage)
        check_output_dir(out, "coverage")  # another run checks the folder meanwhile
        assert (stage / "coverage.json").is_file()
    assert json.loads((out / "coverage.json").read_text()) == {"reachable_bins": 2}
