"""The installable package: a wheel with one top-level package and all its data, that runs from
any folder and never writes into itself; the small API of ``import evtorque``."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
_NOT_SOURCES = shutil.ignore_patterns(".venv", ".git", "build", "dist", "*.egg-info", "__pycache__", ".pytest_cache",
                                      "runs", ".staging-*")


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> tuple[Path, Path]:
    """(the wheel built from a copy of the sources, the folder it is installed into)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    shutil.copytree(REPO, src, ignore=_NOT_SOURCES)
    for sub in src.glob("sumo_scenarios/*/build"):  # a checkout's build caches are no package data
        shutil.rmtree(sub)
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                            "-w", str(tmp / "dist"), str(src)], capture_output=True, text=True)
    assert built.returncode == 0, built.stderr[-3000:]
    (whl,) = (tmp / "dist").glob("evtorque-*.whl")
    target = tmp / "site"
    done = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(target), str(whl)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    return whl, target


def test_the_wheel_holds_one_top_level_package_and_its_data(wheel):
    whl, _ = wheel
    names = zipfile.ZipFile(whl).namelist()
    dist_info = next(n.split("/")[0] for n in names if n.endswith(".dist-info/METADATA"))
    assert {n.split("/")[0] for n in names} == {"evtorque", dist_info}
    assert zipfile.ZipFile(whl).read(f"{dist_info}/top_level.txt").decode().split() == ["evtorque"]
    for data in ("evtorque/sumo_scenarios/rwd_loop/scenario.toml", "evtorque/sumo_scenarios/rde_loop/edges.edg.xml",
                 "evtorque/vehicle/params/leaf_2011.toml", "evtorque/vehicle/params/bmw_i3_60ah_calibrated.toml",
                 "evtorque/vehicle/params/bmw_i3_60ah.sources.md", "evtorque/ident/fmi2/fmi2_api.h", "evtorque/ident/fmi2/evtorque_fmu.c",
                 "evtorque/pipeline/cli.py", "evtorque/__main__.py"):
        assert data in names, data
    assert not [n for n in names if "/build/" in n or n.startswith("evtorque/tests")]


def _run(target: Path, cwd: Path, *args, cache: Path):
    env = {**os.environ, "PYTHONPATH": str(target), "EVTORQUE_CACHE_DIR": str(cache)}
    return subprocess.run([sys.executable, *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=900)


def test_the_installed_wheel_runs_a_lap_from_an_empty_folder_and_writes_nothing_into_itself(wheel, tmp_path):
    _, target = wheel
    before = sorted(str(p.relative_to(target)) for p in target.rglob("*") if "__pycache__" not in p.parts)
    empty = tmp_path / "empty"
    empty.mkdir()
    cache = tmp_path / "cache"
    where = _run(target, empty, "-c", "import evtorque, evtorque.pipeline.cli as cli; print(evtorque.__file__, "
                 "cli.__file__)", cache=cache)
    assert where.returncode == 0 and all(Path(p).is_relative_to(target) for p in where.stdout.split()), where
    version = _run(target, empty, "-m", "evtorque", "--version", cache=cache)
    assert version.returncode == 0 and version.stdout.startswith("evtorque "), version
    listed = _run(target, empty, "-m", "evtorque", "scenario", "list", cache=cache)
    assert listed.returncode == 0 and {"rwd_loop", "rde_loop", "winter_loop"} <= {
        line.split("\t")[0] for line in listed.stdout.splitlines()}, listed
    lap = _run(target, empty, "-m", "evtorque", "--quiet", "generate", "--scenario", "rwd_loop", "--seed", "0",
               "--duration-s", "30", "--out", "lap", cache=cache)
    assert lap.returncode == 0, lap.stderr[-3000:]
    assert (empty / "lap" / "dataset.parquet").is_file()
    assert (cache / "scenarios" / "rwd_loop" / "build" / "net.net.xml").is_file()  # built in the cache
    after = sorted(str(p.relative_to(target)) for p in target.rglob("*") if "__pycache__" not in p.parts)
    assert after == before


def test_import_evtorque_is_a_small_lazy_api():
    """The API's names load their stage on first use; importing evtorque loads none of them."""
    probe = ("import sys, evtorque; heavy = [m for m in ('torch', 'libsumo', 'numba', 'evtorque.pipeline.jobs.generate')"
             " if m in sys.modules]; print(heavy); print(sorted(evtorque.__all__)); "
             "print(evtorque.generate.__module__, evtorque.realism.__name__, evtorque.run.__name__)")
    done = subprocess.run([sys.executable, "-c", probe], cwd=REPO, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    heavy, names, resolved = done.stdout.splitlines()
    assert heavy == "[]"
    for name in ("generate", "cycle", "import_logs", "calibrate", "replay", "coverage", "train", "evaluate", "export",
                 "realism", "run", "InputError"):
        assert repr(name) in names
    assert resolved == "evtorque.pipeline.jobs.generate realism_job run_main_job"


def test_the_api_runs_a_stage_and_returns_its_summary(tmp_path):
    import evtorque

    summary = evtorque.cycle("artemis-urban", tmp_path / "urban")
    assert summary["samples"] == 9931 and (tmp_path / "urban" / "summary.json").is_file()
    realism = evtorque.realism([tmp_path / "urban" / "dataset.parquet"])
    assert realism["realism"]["artemis-urban/seed=0"]["pedal"]["reversals_per_min"] > 0
    with pytest.raises(evtorque.InputError, match="no such"):
        evtorque.coverage([tmp_path / "missing"], tmp_path / "cov")


def test_the_readme_s_api_example_runs(tmp_path):
    done = subprocess.run([sys.executable, str(REPO / "examples" / "api_example.py"), str(tmp_path / "out")],
                          cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    lines = done.stdout.splitlines()
    assert [line.split(":")[0] for line in lines] == ["cycle", "coverage", "realism", "dataset"]
    assert lines[0].startswith("cycle: 9931 samples") and "reachable bins" in lines[1]
