"""Batch jobs: a DAG of generate / cycle / coverage / train / evaluate jobs on a local process
pool or a Dask cluster, resumable, with failures isolated and nothing half-written.

The jobs are small: 60 s of the 20 km test loop, a built-in cycle, a short CSV cycle, and a
NARX model with two hidden units trained for a few iterations.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.dataset as pads
import pytest

from evtorque.pipeline.batch.run import run_batch
from evtorque.pipeline.batch.spec import load_batch
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.generate import cycle, generate
from evtorque.pipeline.outputs import read_metadata

TINY_NARX = ('{units = 2, one_step_iters = 20, horizons = [20], free_run_iters = 3, check_every = 5, '
             'figures = false}')


def _batch(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def _dag_batch(scenario: Path) -> str:
    """Four dataset jobs (three laps, one cycle) and coverage, training, evaluation on them."""
    return f"""
[[job]]
kind = "generate"
name = "lap"
scenarios = [{json.dumps(str(scenario))}]
seeds = [0, 1, 2]
duration_s = 60

[[job]]
kind = "cycle"
name = "cyc"
cycles = ["artemis-urban"]

[[job]]
kind = "coverage"
name = "cov"
data = ["lap", "cyc"]
options = {{figures = false}}

[[job]]
kind = "train"
name = "model"
data = ["lap/*/seed=0", "lap/*/seed=1"]
val = ["cyc"]
options = {TINY_NARX}

[[job]]
kind = "evaluate"
name = "eval"
model = "model"
data = ["lap/*/seed=2"]
figures = false
"""


def _hashes(manifest: dict) -> dict:
    return {name: (rec["key"], {k: v.get("hash") for k, v in rec["outputs"].items()})
            for name, rec in manifest["jobs"].items()}


def _statuses(manifest: dict) -> dict:
    return {name: rec["status"] for name, rec in manifest["jobs"].items()}


def _errors(manifest: dict) -> dict:
    return {name: rec["error"] for name, rec in manifest["jobs"].items() if rec.get("error")}


def _assert_folder_matches_manifest(out: Path, manifest: dict) -> None:
    """datasets/ and jobs/ hold exactly the outputs of done jobs; nothing staged is left."""
    assert json.loads((out / "manifest.json").read_text()) == manifest
    kept = {item["path"] for rec in manifest["jobs"].values() if rec["status"] in ("done", "skipped-up-to-date")
            for item in rec["outputs"].values()}
    files = {str(p.relative_to(out)) for p in (out / "datasets").rglob("*.parquet")}
    assert files == {p for p in kept if p.startswith("datasets/")}
    if (out / "jobs").is_dir():
        folders = {p for p in kept if re.fullmatch(r"jobs/[^/]+", p)}
        assert {f"jobs/{p.name}" for p in (out / "jobs").iterdir()} == folders
    leftovers = [p for p in out.rglob("*") if ".staging" in p.name or ".tmp" in p.name]
    assert not (out / ".tmp").exists() and not leftovers


@pytest.fixture(scope="module")
def local_run(small_scenario, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("batch_local")
    events = []
    manifest = run_batch(_batch(tmp, "dag.toml", _dag_batch(small_scenario)), workers=2, out_dir=tmp / "out",
                         progress=events.append)
    return manifest, tmp / "out", events


def _assert_same_rows_with_provenance(published: Path, single: Path, rec: dict) -> None:
    pub, one = read_metadata(published), read_metadata(single)
    assert pub["content_hash"] == rec["outputs"]["dataset"]["hash"] != one["content_hash"]
    pub_cols, one_cols = json.loads(pub["column_hashes"]), json.loads(one["column_hashes"])
    assert {k: pub_cols[k] for k in one_cols} == one_cols
    assert pads.dataset(published).schema.names == [*pads.dataset(single).schema.names, "source", "seed",
                                                    "vehicle", "regen", "job"]


def test_dataset_jobs_on_two_workers_match_single_runs(local_run, small_scenario, tmp_path):
    manifest, out, events = local_run
    assert manifest["status"] == "done", _errors(manifest)
    assert set(_statuses(manifest).values()) == {"done"} and len(manifest["jobs"]) == 7
    for seed in (0, 1, 2):
        single = generate(small_scenario, seed, tmp_path / f"lap{seed}", duration_s=60)
        rec = manifest["jobs"][f"lap/small_loop/seed={seed}"]
        assert rec["outputs"]["trace"]["hash"] == single["trace_hash"]
        path = out / rec["outputs"]["dataset"]["path"]
        assert path.relative_to(out / "datasets").parts[:-1] == (
            "source-small_loop", f"seed-{seed}", "vehicle-leaf_2011", "regen-false", "job-lap")
        # the single run's rows, column by column, and what made them as columns of their own
        _assert_same_rows_with_provenance(path, tmp_path / f"lap{seed}" / "dataset.parquet", rec)
    single = cycle("artemis-urban", tmp_path / "cyc")
    rec = manifest["jobs"]["cyc/artemis-urban/seed=0"]
    _assert_same_rows_with_provenance(out / rec["outputs"]["dataset"]["path"], tmp_path / "cyc" / "dataset.parquet",
                                      rec)
    # the DAG: training waited for its datasets, evaluation for the model; the inputs carry hashes
    train_inputs = manifest["jobs"]["model"]["inputs"]
    assert [i["name"] for i in train_inputs] == ["lap/small_loop/seed=0", "lap/small_loop/seed=1",
                                                "cyc/artemis-urban/seed=0"]
    assert train_inputs[0]["hash"] == manifest["jobs"]["lap/small_loop/seed=0"]["outputs"]["dataset"]["hash"]
    assert manifest["jobs"]["eval"]["inputs"][0]["hash"] == manifest["jobs"]["model"]["outputs"]["model"]["hash"]
    finals = [e for e in events if e.status == "done"]
    assert [e.done for e in finals] == list(range(1, 8)) and all(e.total == 7 for e in events)
    assert {e.job for e in finals} == set(manifest["jobs"])
    laps = [e for e in events if e.sim_time_s is not None]  # per-job progress of the laps
    assert laps and all(e.job.startswith("lap/") and 0 <= e.distance_m < e.route_length_m for e in laps)
    assert all(rec["worker"]["pid"] != os.getpid() for rec in manifest["jobs"].values())
    _assert_folder_matches_manifest(out, manifest)


def test_batch_folder_reads_as_one_dataset(local_run):
    manifest, out, _ = local_run
    samples = {}  # (source, seed) -> rows, from the manifest
    for rec in manifest["jobs"].values():
        if "dataset" in rec["outputs"]:
            path = rec["outputs"]["dataset"]["path"]
            source, seed = re.match(r"datasets/source-([^/]+)/seed-(\d+)/vehicle-leaf_2011/regen-false/job-",
                                    path).groups()
            samples[(source, int(seed))] = rec["summary"]["samples"]
    assert sorted(samples) == [("artemis-urban", 0), ("small_loop", 0), ("small_loop", 1), ("small_loop", 2)]
    frame = pd.read_parquet(out / "datasets")
    counts = frame.groupby(["source", "seed"], observed=True).size()
    assert {(str(s), int(n)): int(c) for (s, n), c in counts.items()} == samples
    table = pads.dataset(out / "datasets", format="parquet").to_table()
    assert table.num_rows == sum(samples.values()) and {"source", "seed", "torque_nm"} <= set(table.column_names)
    # the columns say what made each row: the vehicle, regen and the batch entry too
    assert set(frame["vehicle"]) == {"leaf_2011"} and not frame["regen"].any()
    assert dict(frame.groupby("job", observed=True).size()) == {"cyc": samples[("artemis-urban", 0)],
                                                                "lap": sum(n for (s, _), n in samples.items()
                                                                           if s == "small_loop")}
    assert read_metadata(next((out / "datasets").rglob("*.parquet")))["kind"] == "dataset"
    import dask.dataframe as dd

    lazy = dd.read_parquet(out / "datasets")
    got = lazy.groupby(["source", "seed"], observed=True)["torque_nm"].max().compute()
    expected = frame.groupby(["source", "seed"], observed=True)["torque_nm"].max()
    np.testing.assert_array_equal(got.sort_index().to_numpy(), expected.sort_index().to_numpy())
    # road_class is a plain string column: the lazy frame's schema is its result's (no categories
    # to learn first), and grouping by it gives what pandas gives
    assert pd.api.types.is_string_dtype(lazy.dtypes["road_class"])
    by_class = lazy.groupby("road_class")["torque_nm"].count().compute().sort_index()
    assert by_class.to_dict() == frame.groupby("road_class")["torque_nm"].count().sort_index().to_dict()
    assert "cycle" in by_class.index and set(by_class.index) <= {"urban", "suburban", "highway", "cycle"}
    # polars and DuckDB read the same layout: tests/pipeline/test_dataset_readers.py


def test_coverage_train_and_evaluate_take_the_batch_folder_and_globs(local_run, tmp_path):
    from evtorque.pipeline.coverage.analysis import coverage
    from evtorque.pipeline.jobs.identify import evaluate, train

    manifest, out, _ = local_run
    folder = coverage([out / "datasets"], tmp_path / "cov", figures=False)
    whole = coverage([out], tmp_path / "cov_all", figures=False)  # the batch folder: its datasets, no traces
    files = sorted(rec["outputs"]["dataset"]["path"] for rec in manifest["jobs"].values() if "dataset" in rec["outputs"])
    assert sorted((tmp_path / "cov" / d["path"]).resolve() for d in folder["datasets"]) == sorted(
        (out / f).resolve() for f in files)  # relative to coverage.json's folder
    assert [d["name"] for d in whole["datasets"]] == [d["name"] for d in folder["datasets"]]
    assert sorted(d["name"] for d in folder["datasets"]) == ["artemis-urban/seed=0", "small_loop/seed=0",
                                                            "small_loop/seed=1", "small_loop/seed=2"]
    laps = str(out / "datasets" / "source-small_loop" / "seed-[01]")
    model = train([laps], [out / "datasets" / "source-artemis-urban"], tmp_path / "m", figures=False,
                  **{"units": 2, "one_step_iters": 20, "horizons": [20], "free_run_iters": 3, "check_every": 5})
    assert set(model["narx"]) == {"train", "train:small_loop/seed=0", "train:small_loop/seed=1",
                                  "artemis-urban/seed=0"}
    doc = json.loads((tmp_path / "m" / "metrics.json").read_text())
    assert all(not Path(d["path"]).is_absolute() for d in doc["datasets"])
    assert (tmp_path / "m" / Path(doc["datasets"][0]["path"])).resolve() == next(
        (out / "datasets" / "source-small_loop" / "seed-0").rglob("*.parquet")).resolve()
    ev = evaluate(tmp_path / "m", [str(out / "datasets" / "**" / "seed-2" / "**" / "*.parquet")], tmp_path / "e",
                  figures=False)
    assert set(ev["narx"]) == {"small_loop/seed=2"} and "train_wall_s" not in ev
    rows = (tmp_path / "e" / "metrics.csv").read_text().splitlines()
    assert rows[0].split(",")[:5] == ["model", "dataset", "role", "source", "seed"]
    assert [r.split(",")[:5] for r in rows[1:]] == [["linear", "small_loop/seed=2", "evaluation", "small_loop", "2"],
                                                    ["narx", "small_loop/seed=2", "evaluation", "small_loop", "2"]]
    fit = float(rows[2].split(",")[5])
    assert fit == ev["narx"]["small_loop/seed=2"]["fit_sim_pct"]
    train_rows = (tmp_path / "m" / "metrics.csv").read_text().splitlines()[1:]
    assert len(train_rows) == 2 * 4 and {r.split(",")[2] for r in train_rows} == {"train", "validation"}
    with pytest.raises(InputError, match=r"nothing\*\.parquet: the pattern matches no file"):
        coverage([str(tmp_path / "nothing*.parquet")], tmp_path / "c2")
    with pytest.raises(InputError, match=r"no evtorque dataset in this folder"):
        coverage([tmp_path / "e"], tmp_path / "c3")


def test_same_batch_on_a_dask_local_cluster_gives_the_same_hashes(local_run, small_scenario, tmp_path):
    from distributed import LocalCluster

    manifest, _, _ = local_run
    batch = _batch(tmp_path, "dag.toml", _dag_batch(small_scenario))
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        remote = run_batch(batch, scheduler=cluster.scheduler_address, out_dir=tmp_path / "out")
    assert remote["status"] == "done", _errors(remote)
    assert remote["executor"].startswith("dask scheduler tcp://127.0.0.1:")
    assert _hashes(remote) == _hashes(manifest)
    _assert_folder_matches_manifest(tmp_path / "out", remote)


def _csv_cycle(path: Path, peak_kmh: float) -> Path:
    t_s = np.arange(0, 121)
    speed = peak_kmh * np.sin(np.pi * t_s / 120.0)
    path.write_text("t_s,speed_kmh\n" + "\n".join(f"{t},{v:.3f}" for t, v in zip(t_s, speed)) + "\n")
    return path


def test_broken_job_fails_alone_and_a_rerun_runs_only_what_is_missing(small_scenario, tmp_path):
    broken = tmp_path / "broken_loop"
    shutil.copytree(small_scenario, broken, ignore=shutil.ignore_patterns("build", ".*"))
    toml = broken / "scenario.toml"
    toml.write_text(re.sub(r'(?m)^name = ".*"$', 'name = "broken_loop"', toml.read_text()))
    good_edges = (broken / "edges.edg.xml").read_text()
    (broken / "edges.edg.xml").write_text(good_edges[: len(good_edges) // 2])  # truncated XML
    _csv_cycle(tmp_path / "hill.csv", 60.0)
    batch = _batch(tmp_path, "faults.toml", f"""
[batch]
out = "out"

[[job]]
kind = "generate"
name = "lap"
scenarios = [{json.dumps(str(small_scenario))}, "broken_loop"]
duration_s = 60

[[job]]
kind = "cycle"
name = "cyc"
cycles = ["hill.csv"]

[[job]]
kind = "coverage"
name = "cov"
data = ["lap", "cyc"]
options = {{figures = false}}

[[job]]
kind = "coverage"
name = "cov_cycle"
datasets = ["cyc"]
options = {{figures = false}}
""")
    out = tmp_path / "out"
    first = run_batch(batch, workers=2)
    assert first["status"] == "failed" and first["failed_jobs"] == ["lap/broken_loop/seed=0"], _errors(first)
    rec = first["jobs"]["lap/broken_loop/seed=0"]
    assert "edges.edg.xml" in rec["error"] and "malformed XML" in rec["error"] and rec["outputs"] == {}
    assert "lap/broken_loop/seed=0" in first["jobs"]["cov"]["error"]
    assert _statuses(first) == {"lap/small_loop/seed=0": "done", "lap/broken_loop/seed=0": "failed",
                                "cyc/hill/seed=0": "done", "cov": "skipped", "cov_cycle": "done"}
    assert not list((out / "datasets").glob("source=broken_loop*"))
    _assert_folder_matches_manifest(out, first)

    (broken / "edges.edg.xml").write_text(good_edges)  # the fix
    second = run_batch(batch, workers=2)
    assert second["status"] == "done", _errors(second)
    assert _statuses(second) == {"lap/small_loop/seed=0": "skipped-up-to-date", "lap/broken_loop/seed=0": "done",
                                 "cyc/hill/seed=0": "skipped-up-to-date", "cov": "done",
                                 "cov_cycle": "skipped-up-to-date"}
    _assert_folder_matches_manifest(out, second)

    _csv_cycle(tmp_path / "hill.csv", 80.0)  # a changed input: that job and what needs it rerun
    third = run_batch(batch, workers=2)
    assert _statuses(third) == {"lap/small_loop/seed=0": "skipped-up-to-date",
                                "lap/broken_loop/seed=0": "skipped-up-to-date",
                                "cyc/hill/seed=0": "done", "cov": "done", "cov_cycle": "done"}
    assert third["jobs"]["cyc/hill/seed=0"]["key"] != second["jobs"]["cyc/hill/seed=0"]["key"]
    cov_inputs = {i["name"]: i["hash"] for i in third["jobs"]["cov"]["inputs"]}
    assert cov_inputs["cyc/hill/seed=0"] == third["jobs"]["cyc/hill/seed=0"]["outputs"]["dataset"]["hash"]

    (out / third["jobs"]["cov_cycle"]["outputs"]["coverage"]["path"]).unlink()  # an output gone
    fourth = run_batch(batch, workers=1)
    assert [n for n, s in _statuses(fourth).items() if s == "done"] == ["cov_cycle"]

    batch.write_text(batch.read_text().split("[[job]]\nkind = \"coverage\"\nname = \"cov_cycle\"")[0])
    fifth = run_batch(batch, workers=1)  # a job taken out of the batch: its outputs go too
    assert "cov_cycle" not in fifth["jobs"] and not (out / "jobs" / "cov_cycle").exists()
    _assert_folder_matches_manifest(out, fifth)


def test_a_killed_worker_fails_its_job_and_the_others_finish(small_scenario, tmp_path):
    batch = _batch(tmp_path, "kill.toml", f"""
[[job]]
kind = "generate"
name = "lap"
scenarios = [{json.dumps(str(small_scenario))}]
seeds = [0, 1]
duration_s = 60

[[job]]
kind = "cycle"
name = "cyc"
cycles = ["artemis-urban"]
""")
    victim = "lap/small_loop/seed=1"

    def kill_victim(event):
        if event.job == victim and event.worker_pid is not None:
            os.kill(event.worker_pid, signal.SIGKILL)

    manifest = run_batch(batch, workers=2, out_dir=tmp_path / "out", progress=kill_victim)
    assert manifest["status"] == "failed" and manifest["failed_jobs"] == [victim], _errors(manifest)
    assert "worker process died" in manifest["jobs"][victim]["error"]
    assert manifest["jobs"]["lap/small_loop/seed=0"]["status"] == "done"
    assert manifest["jobs"]["cyc/artemis-urban/seed=0"]["status"] == "done"
    _assert_folder_matches_manifest(tmp_path / "out", manifest)


def test_ctrl_c_leaves_no_half_written_file_and_the_run_resumes(small_scenario, tmp_path):
    batch = _batch(tmp_path, "intr.toml", _short_and_long(small_scenario, "[0, 1]", "full", 5))

    def interrupt(event):  # Ctrl-C while the full lap is on its way
        if event.job == "full/small_loop/seed=5" and (event.sim_time_s or 0.0) >= 100.0 and event.done == 2:
            raise KeyboardInterrupt

    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        run_batch(batch, workers=2, out_dir=out, progress=interrupt)
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "interrupted"
    assert _statuses(manifest) == {"short/small_loop/seed=0": "done", "short/small_loop/seed=1": "done",
                                   "full/small_loop/seed=5": "cancelled"}
    _assert_folder_matches_manifest(out, manifest)
    for path in (out / "datasets").rglob("*.parquet"):
        assert len(pd.read_parquet(path)) == 600
    again = run_batch(batch, workers=2, out_dir=out)
    assert _statuses(again) == {"short/small_loop/seed=0": "skipped-up-to-date",
                                "short/small_loop/seed=1": "skipped-up-to-date", "full/small_loop/seed=5": "done"}


@pytest.mark.parametrize("jobs, message", [
    ('[[job]]\nkind = "coverage"\nname = "cov"\ndata = ["nothing*"]\n', "data reference 'nothing*' matches no"),
    ('[[job]]\nkind = "generate"\nname = "lap"\nscenarios = ["rwd_loop"]\nfill_gaps = "cov"\n'
     '[[job]]\nkind = "coverage"\nname = "cov"\ndata = ["lap"]\n', "depends on itself"),
    ('[[job]]\nkind = "cycle"\nname = "cyc"\ncycles = ["artemis-urban"]\nseed = 1\n', "key 'seed' unknown"),
    ('[[job]]\nkind = "cycle"\nname = "a"\ncycles = ["artemis-urban"]\n'
     '[[job]]\nkind = "cycle"\nname = "a"\ncycles = ["artemis-rural"]\n', "already used"),
    ('[[job]]\nkind = "cycle"\nname = "a"\ncycles = ["artemis-urban"]\n'
     '[[job]]\nkind = "evaluate"\nname = "e"\nmodel = "a"\ndata = ["a"]\n', "expected jobs of kind train"),
    ('[[job]]\nkind = "train"\nname = "m"\ndata = ["x.parquet"]\n', "data file 'x.parquet' not found"),
    ('[[job]]\nkind = "coverage"\nname = "c"\ndata = ["x.parquet"]\noptions = {bins = 3}\n',
     "options.bins unknown"),
    ('[[job]]\nkind = "train"\nname = "m"\ndata = ["x.parquet"]\ntrain = ["y.parquet"]\n', "both 'train' and 'data'"),
    ('[[job]]\nkind = "sweep"\nname = "s"\n', "kind = 'sweep'"),
    ('[[job]]\nkind = "generate"\nname = "f"\nscenarios = ["rwd_loop"]\nrounds = 2\n', "rounds without fill_gaps"),
    ('[[job]]\nkind = "generate"\nname = "f"\nscenarios = ["rwd_loop"]\nfill_gaps = "c.json"\nrounds = 0\n',
     "rounds = 0; expected a whole number of rounds, 1..10"),
    ('[[job]]\nkind = "generate"\nname = "f"\nscenarios = ["rwd_loop"]\nfill_gaps = "c.json"\nrounds = 2\n'
     'target_pct = 0\n', "target_pct = 0; expected a coverage in (0, 100] %"),
    ('[[job]]\nkind = "generate"\nname = "f"\nscenarios = ["rwd_loop"]\nfill_gaps = "c.json"\n'
     'target_pct = 101\n', "target_pct = 101; expected a coverage in (0, 100] %"),
    ('[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["a.csv"]\ncsv = {delimiter = ";"}\n',
     "csv.delimiter unknown"),
])
def test_bad_batch_files_are_input_errors_naming_file_and_job(tmp_path, jobs, message):
    path = _batch(tmp_path, "bad.toml", jobs)
    with pytest.raises(InputError, match=re.escape(message)) as info:
        run_batch(path, out_dir=tmp_path / "out")
    assert str(path) in str(info.value) and "\n" not in str(info.value)
    assert not (tmp_path / "out").exists()


def test_expansion_names_and_seed_ranges(tmp_path):
    batch = load_batch(_batch(tmp_path, "x.toml", """
[batch]
vehicle = "leaf_2011"

[[job]]
kind = "generate"
name = "laps"
scenarios = ["rwd_loop"]
seeds = {first = 3, count = 2}
vehicles = ["leaf_2011", "compact_150kw"]

[[job]]
kind = "coverage"
name = "all"
data = ["*"]

[[job]]
kind = "coverage"
name = "cov"
datasets = ["laps/*/compact_150kw"]
"""))
    laps = ["laps/rwd_loop/seed=3/leaf_2011", "laps/rwd_loop/seed=3/compact_150kw",
            "laps/rwd_loop/seed=4/leaf_2011", "laps/rwd_loop/seed=4/compact_150kw"]
    assert list(batch.jobs) == laps + ["all", "cov"]
    assert batch.jobs["all"].deps == tuple(laps)  # a glob takes the jobs of the kinds that fit
    assert batch.jobs["cov"].deps == (laps[1], laps[3])
    assert batch.order[:4] == tuple(laps) and batch.out_dir == (tmp_path / "x_out").resolve()
    # the older spelling is read, with a note naming the file, the job and the key to write
    assert batch.notes == (f"{tmp_path / 'x.toml'}: job[2] 'cov': key 'datasets' is deprecated; write 'data'",)


def test_cli_batch_exit_status_names_the_failed_job(tmp_path, capsys):
    from evtorque.pipeline.cli import main

    broken = tmp_path / "broken_loop"
    broken.mkdir()
    (broken / "scenario.toml").write_text('name = "broken_loop"\n[network]\nnodes = "broken.nod.xml"\n'
                                          'edges = "broken.edg.xml"\nvtypes = "broken.add.xml"\n'
                                          '[route]\nvia = ["a", "a"]\n')
    for name in ("broken.nod.xml", "broken.edg.xml", "broken.add.xml"):  # malformed: found when the job
        (broken / name).write_text("<nodes><node")  # builds it (a missing file: when the batch is loaded)
    batch = tmp_path / "b.toml"
    batch.write_text(f'[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["artemis-urban"]\n\n'
                     f'[[job]]\nkind = "generate"\nname = "bad"\nscenarios = ["{broken}"]\nseeds = [0]\n')
    assert main(["batch", str(batch), "--workers", "1", "--out", str(tmp_path / "out")]) == 1
    captured = capsys.readouterr()
    assert "broken.nod.xml" in captured.err and "bad" in captured.err
    assert "1 done" in captured.out and "1 failed" in captured.out
    # the workers' messages reach the batch's stderr, named by job; the job lines too
    assert re.search(r"^\[jobs\.generate\] c\S*: cycle artemis-urban: \d+ samples", captured.err, re.M), captured.err
    assert re.search(r"^evtorque: failed +bad\S*: InputError", captured.err, re.M), captured.err


def _short_and_long(scenario: Path, short_seeds: str, long_name: str, long_seed: int, long_duration: str = "") -> str:
    """Short generate jobs (60 s of the lap) and one long one (`long_duration`, else the whole lap)."""
    return f"""
[[job]]
kind = "generate"
name = "short"
scenarios = [{json.dumps(str(scenario))}]
seeds = {short_seeds}
duration_s = 60

[[job]]
kind = "generate"
name = "{long_name}"
scenarios = [{json.dumps(str(scenario))}]
seeds = [{long_seed}]
{long_duration}
"""


def test_a_dask_worker_killed_mid_batch_costs_one_rerun_of_its_job_and_nothing_else(small_scenario, tmp_path):
    """A LocalCluster of two nanny-watched workers; the worker running the long lap is killed
    (SIGKILL) once its job has started: that job runs again elsewhere and is counted, the finished
    ones are neither rerun nor rewritten, the lost worker is named, and the bytes are the local pool's."""
    from distributed import LocalCluster

    batch = _batch(tmp_path, "kill.toml", _short_and_long(small_scenario, "{first = 0, count = 4}", "long", 9,
                                                          "duration_s = 900"))
    victim, killed, events = "long/small_loop/seed=9", {}, []
    written: dict[str, tuple] = {}  # path -> (inode, mtime) of every finished dataset when the victim is killed

    def progress(event):
        events.append(event)
        if event.job == victim and event.status == "running" and not killed and event.worker_pid:
            for path in (tmp_path / "out" / "datasets").rglob("*.parquet"):
                stat = path.stat()
                written[str(path)] = (stat.st_ino, stat.st_mtime_ns)
            killed.update(pid=event.worker_pid, worker=event.worker)
            os.kill(event.worker_pid, signal.SIGKILL)

    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        manifest = run_batch(batch, scheduler=cluster.scheduler_address, out_dir=tmp_path / "out", progress=progress)
    assert killed, "the long lap never reported running"
    assert manifest["status"] == "done", _errors(manifest)
    rec = manifest["jobs"][victim]
    assert rec["attempts"] == 2 and [w["pid"] for w in rec["workers"]][0] == killed["pid"]
    assert rec["workers"][1]["pid"] != killed["pid"] and rec["workers"][0]["address"] == killed["worker"]
    assert all(r["attempts"] == 1 and len(r["workers"]) == 1 for n, r in manifest["jobs"].items() if n != victim)
    lost = [e for e in events if e.status == "worker-lost"]
    assert lost and lost[0].worker.startswith(killed["worker"]) and lost[0].job == victim
    again = [e for e in events if e.job == victim and e.status == "running" and e.attempt == 2]
    assert again and again[0].worker_pid != killed["pid"]
    # the finished jobs were not run again: their files are the very files written before the kill
    assert written and all(
        (Path(p).stat().st_ino, Path(p).stat().st_mtime_ns) == stamp for p, stamp in written.items())
    _assert_folder_matches_manifest(tmp_path / "out", manifest)
    local = run_batch(batch, workers=2, out_dir=tmp_path / "local")
    assert _hashes(local) == _hashes(manifest)
    assert not (tmp_path / "out" / ".batch.lock").exists() and not (tmp_path / "out" / ".tmp").exists()


def test_gap_filling_rounds_in_a_batch_publish_every_rounds_manoeuvre_stretches(small_scenario, tmp_path):
    batch = _batch(tmp_path, "fill.toml", f"""
[[job]]
kind = "generate"
name = "lap"
scenarios = ["{small_scenario}"]
seeds = [1]
duration_s = 600

[[job]]
kind = "coverage"
name = "cov"
data = ["lap"]

[[job]]
kind = "generate"
name = "fill"
scenarios = ["{small_scenario}"]
seeds = [1]
duration_s = 600
fill_gaps = "cov"
rounds = 2
target_pct = 100

[[job]]
kind = "train"
name = "model"
data = ["lap", "fill"]
options = {TINY_NARX}
""")
    out = tmp_path / "out"
    manifest = run_batch(batch, workers=1, out_dir=out)
    assert set(_statuses(manifest).values()) == {"done"}, _errors(manifest)
    _assert_folder_matches_manifest(out, manifest)
    fill = manifest["jobs"]["fill/small_loop/seed=1"]
    summary = json.loads((out / fill["outputs"]["summary"]["path"]).read_text())
    assert summary["rounds_done"] == 2 and summary["target_reached"] is False
    assert fill["summary"]["round"] == 2
    assert fill["summary"]["coverage_drivable_pct"] == summary["rounds"][-1]["coverage_drivable_pct"]
    # the job's dataset: both rounds' stretches, segments numbered on, in the hive partitions
    published = pd.read_parquet(out / fill["outputs"]["dataset"]["path"])
    rounds = [json.loads((out / fill["outputs"]["dir"]["path"] / f"round_{r}" / "summary.json").read_text())
              for r in (1, 2)]
    assert len(published) == sum(r["gap_filling"]["segments_samples"] for r in rounds)
    segs = published["segment"].to_numpy()
    assert segs[0] == 0 and (np.diff(segs) >= 0).all() and np.unique(segs).size == segs.max() + 1
    assert "/job-fill/" in fill["outputs"]["dataset"]["path"]
    model = json.loads((out / manifest["jobs"]["model"]["outputs"]["dir"]["path"] / "narx" / "model.json").read_text())
    trained = [d for d in model["provenance"]["datasets"] if d["role"] == "train"]
    assert [d.get("segments", 1) for d in trained] == [1, np.unique(segs).size]
