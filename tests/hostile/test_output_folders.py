"""The one output-folder rule every command follows (`pipeline.outputs`): replaced as a whole,
refused without overwrite, put back on failure, nothing left over; never a path no folder can be
made at, nor a built-in scenario's folder."""

import json
import shutil
from pathlib import Path

import pytest

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.outputs import replacing_output, staged_output
from tests.hostile.conftest import snapshot


def _earlier_coverage(folder):
    folder.mkdir(parents=True)
    (folder / "coverage.json").write_text(json.dumps({"reachable_bins": 1}))
    (folder / "old_figure.png").write_bytes(b"old")
    return folder


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_earlier_output_replaced_as_a_whole(tmp_path, context):
    out = _earlier_coverage(tmp_path / "cov")
    with context(out, "coverage") as target:
        (target / "coverage.json").write_text(json.dumps({"reachable_bins": 2}))
    assert sorted(p.name for p in out.iterdir()) == ["coverage.json"]
    assert json.loads((out / "coverage.json").read_text()) == {"reachable_bins": 2}


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_failure_puts_the_earlier_output_back(tmp_path, context):
    out = _earlier_coverage(tmp_path / "cov")
    before = snapshot(tmp_path)
    with pytest.raises(RuntimeError):
        with context(out, "coverage") as target:
            (target / "coverage.json").write_text("half")
            (target / "new.png").write_bytes(b"half")
            raise RuntimeError("the job failed")
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_failure_in_a_new_deep_path_removes_the_folders_it_made(tmp_path, context):
    with pytest.raises(RuntimeError):
        with context(tmp_path / "a" / "b" / "c", "coverage") as target:
            (target / "coverage.json").write_text("half")
            raise RuntimeError("the job failed")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_other_files_refused_unless_overwrite(tmp_path, context):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "thesis.tex").write_text("mine")
    with pytest.raises(InputError, match=r"holds other files \(first: thesis\.tex\)"):
        with context(out, "coverage"):
            pass
    assert (out / "thesis.tex").read_text() == "mine"
    with context(out, "coverage", overwrite=True) as target:
        (target / "coverage.json").write_text("{}")
    assert sorted(p.name for p in out.iterdir()) == ["coverage.json"]


def test_an_earlier_output_of_another_command_is_not_ours(tmp_path):
    out = tmp_path / "lap"
    out.mkdir()
    (out / "summary.json").write_text(json.dumps({"samples": 10}))
    with pytest.raises(InputError, match=r"expected a new or empty folder or an earlier coverage output"):
        with staged_output(out, "coverage"):
            pass
    with staged_output(out, "dataset") as stage:  # the same kind: replaced
        (stage / "summary.json").write_text(json.dumps({"samples": 20}))
    assert json.loads((out / "summary.json").read_text()) == {"samples": 20}


# ---- paths that cannot be an output folder, for every command --------------------------------
def test_out_through_a_symlink_loop_or_a_dangling_link(cli, tmp_path):
    (tmp_path / "loop").symlink_to("loop")
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere")
    cli.refused(r"loop: a symbolic link to loop, which loops back on itself; expected an output folder or a new path",
                "cycle", "artemis-urban", "--out", tmp_path / "loop", watch=[tmp_path])
    cli.refused(r"dangling: a symbolic link to .*nowhere, which does not exist; expected an output folder",
                "cycle", "artemis-urban", "--out", tmp_path / "dangling", watch=[tmp_path])
    cli.refused(r"dangling/run: the path holds .*dangling, a symbolic link to .*nowhere, which does not exist",
                "run", "--out", tmp_path / "dangling" / "run", watch=[tmp_path])
    cli.refused(r"loop/x: the path holds .*loop, a symbolic link to loop, which loops back on itself",
                "scenario", "new", tmp_path / "loop" / "x", "--seed", "1", watch=[tmp_path])


def test_a_deleted_current_folder(cli, tmp_path, monkeypatch):
    gone = tmp_path / "gone"
    gone.mkdir()
    monkeypatch.chdir(gone)
    gone.rmdir()
    cli.refused(r"the current folder: it no longer exists \(deleted\); expected to run evtorque in an existing folder",
                "cycle", "artemis-urban", "--out", tmp_path / "out", watch=[tmp_path])


@pytest.fixture
def builtin(small_scenario, tmp_path, monkeypatch) -> Path:
    """Installed scenarios of our own (a copy of the small loop, made by `scenario new`: it has a
    [generator], as rwd_loop has), so that a command that would write into one writes into the copy."""
    root = tmp_path / "sumo_scenarios"
    for name in ("rwd_loop", "winter_loop"):
        shutil.copytree(small_scenario, root / name, ignore=shutil.ignore_patterns("build", ".*"))
    (tmp_path / "pyproject.toml").write_text("# a source tree: its scenarios keep their builds beside them\n")
    monkeypatch.setattr("evtorque.pipeline.scenario.model.SCENARIO_ROOT", root)
    return root / "rwd_loop"


@pytest.mark.parametrize("argv, pattern", [
    (lambda b, d: ("scenario", "new", b, "--seed", "99"), r"rwd_loop: is the built-in scenario rwd_loop"),
    (lambda b, d: ("scenario", "new", b, "--seed", "99", "--overwrite"), r"rwd_loop: is the built-in scenario rwd_loop"),
    (lambda b, d: ("scenario", "new", b.parent, "--seed", "99", "--overwrite"),
     r"sumo_scenarios: holds the built-in scenario \w+"),
    (lambda b, d: ("cycle", "artemis-urban", "--out", b / "build" / "urban"),
     r"urban: lies inside the built-in scenario rwd_loop .*; expected a folder outside the installed scenarios"),
    (lambda b, d: ("realism", d, "--out", b / "realism"), r"realism: lies inside the built-in scenario rwd_loop"),
    (lambda b, d: ("coverage", d, "--out", b, "--overwrite"), r"rwd_loop: is the built-in scenario rwd_loop"),
])
def test_no_output_inside_a_built_in_scenario(cli, builtin, urban_dataset, argv, pattern):
    """The installed scenarios are never an output folder, with or without --overwrite."""
    cli.refused(pattern, *argv(builtin, urban_dataset), watch=[builtin.parent])


def test_export_and_batch_into_a_built_in_scenario(cli, builtin, tiny_model, tmp_path):
    winter = builtin.parent / "winter_loop"
    cli.refused(r"narx_torque\.c: lies inside the built-in scenario winter_loop", "export", "--model", tiny_model,
                "--format", "c", "--out", winter / "narx_torque.c", watch=[winter])
    batch = tmp_path / "b.toml"
    batch.write_text('[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["artemis-urban"]\n')
    cli.refused(r"jobs: lies inside the built-in scenario winter_loop", "batch", batch, "--out", winter / "jobs",
                watch=[tmp_path])


def test_an_installed_package_builds_in_the_cache_and_refuses_outputs_there(cli, builtin, tmp_path, monkeypatch):
    """Installed (no source tree around the scenarios), a built-in scenario is built in its working
    copy in the cache; the package's folder is never written, the copy is no output folder."""
    (tmp_path / "pyproject.toml").unlink()
    monkeypatch.setenv("EVTORQUE_CACHE_DIR", str(tmp_path / "cache"))
    before = sorted(p.relative_to(builtin) for p in builtin.rglob("*"))
    status, out, err = cli("scenario", "build", "rwd_loop")
    copy = tmp_path / "cache" / "scenarios" / "rwd_loop"
    assert status == 0 and f"built {copy / 'build'}" in out and (copy / "build" / "build.json").is_file(), err
    assert sorted(p.relative_to(builtin) for p in builtin.rglob("*")) == before
    assert (copy / "scenario.toml").read_bytes() == (builtin / "scenario.toml").read_bytes()
    status, out, err = cli("cycle", "artemis-urban", "--out", copy / "urban")
    assert status == 2 and "the built-in scenario rwd_loop" in err and not (copy / "urban").exists()


def test_the_build_of_a_built_in_scenario_is_still_written(cli, builtin):
    """Its build/ is the build cache `scenario build` (and every run of it) keeps, not an output."""
    status, out, err = cli("scenario", "build", "rwd_loop")
    assert status == 0 and f"built {builtin / 'build'}" in out and (builtin / "build" / "build.json").is_file(), err
