"""generate and cycle end to end: SUMO / cycle -> driver + BEV -> dataset.parquet, summary.json."""

import json

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.cli import main
from evtorque.pipeline.dataset.io import read_dataset
from evtorque.pipeline.dataset.schema import DATASET_COLUMNS
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.generate import cycle, generate

SPEC_SUMMARY_KEYS = ("samples", "duration_s", "distance_m", "elevation_min_m", "elevation_max_m",
                     "max_abs_grade_pct", "pedal_max_pct", "torque_max_nm", "omega_max_radps",
                     "vx_max_mps", "tracking_rmse_mps", "traffic_light_stops", "teleports",
                     "collisions", "road_class_share", "wall_s", "realism")


@pytest.fixture(scope="module")
def small_runs(tmp_path_factory, small_scenario_module):
    root = tmp_path_factory.mktemp("gen")
    return {tag: (root / tag, generate(small_scenario_module, seed, root / tag))
            for tag, seed in (("a", 4), ("b", 4), ("c", 5))}


@pytest.fixture(scope="module")
def small_scenario_module(tmp_path_factory):
    from evtorque.pipeline.scenario.procedural import SMALL_LOOP, LoopParams, write_loop_scenario

    return write_loop_scenario(tmp_path_factory.mktemp("sc") / "small", LoopParams(seed=3, **SMALL_LOOP))


def test_generate_writes_every_spec_column_and_key(small_runs):
    path, summary = small_runs["a"]
    ds = read_dataset(path / "dataset.parquet")
    df, meta = ds.frame, ds.meta
    assert list(df.columns) == list(DATASET_COLUMNS)
    assert set(SPEC_SUMMARY_KEYS) <= set(json.loads((path / "summary.json").read_text()))
    assert (path / "trace.parquet").is_file()
    for key in ("evtorque_version", "source", "seed", "sample_time_s", "vehicle", "scenario", "content_hash"):
        assert key in meta
    assert json.loads(meta["vehicle"])  # parameters as JSON
    assert np.allclose(np.diff(df["t_s"]), 0.1)
    assert df["pedal_pct"].between(0, 100).all() and df["brake_pct"].between(0, 100).all()
    assert (df["omega_radps"] >= -1e-6).all() and df["omega_radps"].max() < 1100.0
    assert df["torque_nm"].max() <= 281.0
    assert summary["tracking_rmse_mps"] < 1.0
    assert set(df["road_class"].unique()) == {"urban", "suburban", "highway"}
    # the BEV climbs the same hills: elevation at its own position spans the lap's range
    assert df["elevation_m"].max() > 180.0


def test_same_seed_same_dataset_bytes_other_seed_differs(small_runs):
    a, b, c = (small_runs[k][0] / "dataset.parquet" for k in "abc")
    assert a.read_bytes() == b.read_bytes()
    assert pq.read_schema(a).metadata[b"content_hash"] != pq.read_schema(c).metadata[b"content_hash"]


def test_motorway_cycle_covers_less_of_the_pedal_moment_plane_than_the_lap(tmp_path, small_runs):
    lap = small_runs["a"][1]
    mw = cycle("artemis-motorway130", tmp_path / "mw")
    assert mw["samples"] == pytest.approx(10680, abs=20)
    assert mw["tracking_rmse_mps"] < 1.0
    ds = read_dataset(tmp_path / "mw" / "dataset.parquet")
    df, meta = ds.frame, ds.meta
    assert meta["source"] == "artemis-motorway130"
    assert "not the official" in meta["cycle"]
    assert df["speed_limit_mps"].isna().all() and (df["road_class"] == "cycle").all()
    assert (df["grade_pct"] == 0).all()
    assert mw["pedal_max_pct"] < lap["pedal_max_pct"]  # (the moment: on the whole lap, test_default_lap)


def test_cycle_from_csv_with_grade(tmp_path):
    t = np.arange(0, 121.0)
    v = np.clip(np.minimum(t, 120 - t) * 2.0, 0, 50)  # km/h, 1 Hz
    csv = tmp_path / "hill.csv"
    pd.DataFrame({"time_s": t, "speed_kmh": v, "grade_pct": np.where(t > 30, 5.0, 0.0)}).to_csv(csv, index=False)
    summary = cycle(str(csv), tmp_path / "b")
    df = read_dataset(tmp_path / "b" / "dataset.parquet").frame
    assert summary["samples"] == len(df) == 1201
    assert df["grade_pct"].max() == pytest.approx(5.0)
    assert df["elevation_m"].iloc[-1] > 0.0


def test_cycle_cli_bad_file(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,speed_kmh\n0,0\n1,abc\n")
    assert main(["cycle", str(bad), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "bad.csv" in err[0]
    assert not (tmp_path / "out").exists()


def test_read_dataset_errors(tmp_path):
    junk = tmp_path / "junk.parquet"
    junk.write_text("not parquet")
    with pytest.raises(InputError, match="junk.parquet: not a readable Parquet file"):
        read_dataset(junk)
    pd.DataFrame({"t_s": [0.0]}).to_parquet(tmp_path / "few.parquet")
    with pytest.raises(InputError, match="few.parquet: no column 'vx_mps'"):
        read_dataset(tmp_path / "few.parquet")
    with pytest.raises(InputError, match="is a directory; expected a dataset.parquet file"):
        read_dataset(tmp_path)
    pd.DataFrame({"t_s": [], "vx_mps": []}).to_parquet(tmp_path / "empty.parquet")
    with pytest.raises(InputError, match="empty.parquet: dataset is empty"):
        read_dataset(tmp_path / "empty.parquet", ["t_s", "vx_mps"])


def test_the_bev_driven_while_sumo_runs_is_the_bev_driven_afterwards(small_runs):
    """generate drives the BEV on each chunk of the trace as SUMO sends it: same bits as one go."""
    from evtorque.pipeline.dataset.drive import dataset_from_trace
    from evtorque.pipeline.outputs import content_hash
    from evtorque.vehicle import load_vehicle_params

    path, summary = small_runs["a"]
    trace = pd.read_parquet(path / "trace.parquet")
    assert content_hash(dataset_from_trace(trace, load_vehicle_params("leaf_2011"))) == summary["dataset_hash"]
