"""Real SUMO runs (libsumo in a worker process): trace contents, determinism, red lights."""

import json

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.cli import main
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.generate import check_driver, generate
from evtorque.pipeline.scenario.model import EgoStyle, build_scenario, load_scenario
from evtorque.pipeline.sumo.run import run_trace
from evtorque.pipeline.sumo.trace import TRACE_COLUMNS, make_request


@pytest.fixture(scope="module")
def short_runs(tmp_path_factory):
    """300 s of the default lap for seeds 0, 0 again and 1."""
    root = tmp_path_factory.mktemp("runs")
    out = {}
    for tag, seed in (("a", 0), ("b", 0), ("c", 1)):
        out[tag] = (root / tag, generate("rwd_loop", seed, root / tag, duration_s=300.0))
    return out


def test_trace_columns_units_and_summary(short_runs):
    path, summary = short_runs["a"]
    df = pd.read_parquet(path / "trace.parquet")
    assert list(df.columns) == list(TRACE_COLUMNS)
    assert len(df) == 3000 == summary["samples"]
    assert np.allclose(np.diff(df["t_s"]), 0.1)
    assert (df["speed_mps"] >= 0).all() and df["speed_mps"].max() < 20.0  # city: 30/50 km/h
    assert set(df["road_class"].unique()) <= {"urban", "suburban", "highway"}
    assert df["distance_m"].is_monotonic_increasing
    assert 110.0 < df["z_m"].min() and df["z_m"].max() < 140.0  # the city sits at ~115-125 m
    assert df["grade_pct"].abs().max() < 3.0  # the city is almost flat
    # the ego's desired speed is the limit times its speed factor (at most speed_factor_max);
    # EIDM's estimation error of the own speed (sigmaerror 0.2) lets it overshoot at times, as
    # people do in 30 zones, but rarely by more than a third
    ratio = df["speed_mps"] / df["speed_limit_mps"]
    assert ratio.median() < EgoStyle().speed_factor_max and ratio.quantile(0.99) < 1.35
    assert (ratio > 1.02).any(), "some drive a little over the limit"
    meta = pq.read_schema(path / "trace.parquet").metadata
    assert meta[b"source"] == b"rwd_loop" and meta[b"seed"] == b"0"
    assert meta[b"content_hash"].decode() == summary["trace_hash"]
    on_disk = json.loads((path / "summary.json").read_text())
    for key in ("samples", "duration_s", "distance_m", "elevation_min_m", "elevation_max_m",
                "max_abs_grade_pct", "traffic_light_stops", "teleports", "collisions",
                "road_class_share", "wall_s"):
        assert key in on_disk
    assert on_disk["teleports"] == 0 and on_disk["collisions"] == 0


def test_the_ego_stops_at_red_lights_and_queues_behind_traffic(short_runs):
    path, summary = short_runs["a"]
    df = pd.read_parquet(path / "trace.parquet")
    assert summary["traffic_light_stops"] >= 1
    stopped = df[df["red_light_stop"]]
    assert len(stopped) > 50 and (stopped["speed_mps"] < 0.1).all()
    # traffic ahead: a leader within 250 m much of the time, and sometimes a close one
    assert df["leader_gap_m"].notna().mean() > 0.3
    assert (df["leader_gap_m"] < 15.0).any()


def test_same_seed_same_bytes_other_seed_other_trace(short_runs):
    a, b, c = (short_runs[k][0] / "trace.parquet" for k in "abc")
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes() != c.read_bytes()
    assert not np.array_equal(pd.read_parquet(a)["speed_mps"], pd.read_parquet(c)["speed_mps"])


def test_small_loop_full_lap_in_a_lean_worker(small_scenario):
    built = build_scenario(load_scenario(small_scenario))
    chunks = []
    result = run_trace(make_request(built, 5), on_rows=chunks.append)
    stats, cols = result["stats"], result["columns"]
    # the trace arrives in chunks of 30 s while SUMO runs; together they are the whole trace
    assert len(chunks) > 10 and all(len(c["speed_mps"]) == 300 for c in chunks[:-1])
    for name, column in cols.items():
        assert np.array_equal(np.concatenate([c[name] for c in chunks]), column, equal_nan=True), name
    assert stats["arrived"] and stats["teleports"] == 0
    assert stats["worker_heavy_modules"] == []  # no numpy, pyarrow, traci: a lap costs little more than SUMO
    assert cols["distance_m"][-1] == pytest.approx(built.route_info()["length_m"], rel=0.02)
    assert cols["route_index"][-1] == len(built.route_info()["edges"]) - 1
    # the lap visits every road class and climbs the hills the sources put there
    assert cols["z_m"].max() > 180.0
    assert np.nanmax(cols["speed_mps"]) > 30.0  # motorway


def test_generate_cli_writes_and_reports(tmp_path, capsys):
    assert main(["generate", "--scenario", "rwd_loop", "--seed", "2", "--out", str(tmp_path / "o"),
                 "--duration-s", "60"]) == 0
    out = capsys.readouterr().out
    assert "trace.parquet" in out and "samples: 600" in out
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["dataset.parquet", "summary.json", "sumo",
                                                                  "trace.parquet"]


def test_the_worker_loads_libsumo_without_its_heavy_package_init():
    """libsumo's SWIG module alone: no traci, sumolib or numpy, and getLeader as the package has it."""
    import subprocess
    import sys

    from evtorque.pipeline.sumo.env import sumo_env

    probe = ("import sys, json; from evtorque.pipeline.sumo.worker import load_libsumo; sim = load_libsumo(); "
             "print(json.dumps([sorted({'numpy', 'traci', 'sumolib', 'pyarrow'} & set(sys.modules)), "
             "sim.vehicle._legacyGetLeader, callable(sim.simulation.start), sim.TraCIException.__name__]))")
    done = subprocess.run([sys.executable, "-c", probe], env=sumo_env(), capture_output=True, text=True,
                          timeout=120, check=True)
    assert json.loads(done.stdout.strip().splitlines()[-1]) == [[], True, True, "TraCIException"]
    # without SUMO_HOME the plain import (the package finds its home itself): same API, heavier
    env = {k: v for k, v in sumo_env().items() if k != "SUMO_HOME"}
    done = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True, text=True,
                          timeout=120, check=True)
    heavy, legacy, start, exc = json.loads(done.stdout.strip().splitlines()[-1])
    assert "traci" in heavy and [legacy, start, exc] == [True, True, "TraCIException"]


def test_a_driver_who_errs_more_drives_the_ego_less_steadily(tmp_path, small_scenario):
    """A driver file's [ego] driving_error_factor runs the ego on its vType with EIDM's driving error
    (sigmaerror) scaled: three times the error, a less steady lap (more of its 1 Hz accelerations
    away from zero) on which EIDM's creeps below 3 m/s are ended (the lap completes), the same bytes
    for the same seed; a bad [ego] field is one line and exit 2."""
    from evtorque.pipeline.sumo.surface import driver_additional_xml

    me = tmp_path / "erring.toml"
    me.write_text('name = "erring"\n[driver]\n[ego]\ndriving_error_factor = 3.0\n')
    text, vtype = driver_additional_xml(small_scenario / "vtypes.add.xml", "ego", 3.0)
    assert vtype == "ego@error3" and 'id="ego@error3"' in text and 'sigmaerror="0.6"' in text  # 0.2 x 3
    krauss = tmp_path / "krauss.add.xml"
    krauss.write_text('<additional><vType id="ego" carFollowModel="Krauss" sigma="0.5"/></additional>')
    assert "sigmaerror" not in driver_additional_xml(krauss, "ego", 1.0)[0]
    with pytest.raises(InputError, match=r"krauss.add.xml: vType 'ego' has carFollowModel='Krauss'; expected EIDM"):
        driver_additional_xml(krauss, "ego", 2.0)
    base = generate(small_scenario, 0, tmp_path / "base")
    runs = [generate(small_scenario, 0, tmp_path / f"err{k}", driver=me) for k in (0, 1)]
    assert runs[0]["dataset_hash"] == runs[1]["dataset_hash"] and runs[0]["trace_hash"] != base["trace_hash"]
    assert runs[0]["driver"] == "erring" and runs[0]["ego_crawl_nudges"] > 0 and runs[0]["lap_completed"]

    def unsteady(path):
        v = pd.read_parquet(path / "trace.parquet")["speed_mps"].to_numpy()[::10]
        a = np.diff(v)[v[1:] > 2.0]
        return float(np.mean(np.abs(a) >= 0.05)), float(a.std())

    (share0, std0), (share1, std1) = unsteady(tmp_path / "base"), unsteady(tmp_path / "err0")
    # measured: 87.5 -> 93.2 % of the moving seconds, 0.65 -> 1.10 m/s² (26 creeps ended)
    assert share1 > share0 + 0.03 and std1 > 1.3 * std0, (share0, share1, std0, std1)
    bad = tmp_path / "bad.toml"
    bad.write_text('[driver]\n[ego]\ndriving_error_factor = -1\n')
    assert main(["generate", "--scenario", str(small_scenario), "--seed", "0", "--driver", str(bad),
                 "--out", str(tmp_path / "x")]) == 2
    assert not (tmp_path / "x").exists()
    bad.write_text('[driver]\n[ego]\nvtype = "truck"\n')
    with pytest.raises(InputError, match=r"bad.toml \[ego\]: field vtype: a driver sets how the ego drives"):
        check_driver(bad)
    bad.write_text('[driver]\n[ego]\naccel_calm_mps2 = [2.0, 1.0]\n')
    with pytest.raises(InputError, match=r"bad.toml \[ego\]: field accel_calm_mps2 = \[2.0, 1.0\]; expected \[low, high\]"):
        check_driver(bad)


class _Recorder:
    """What the crawl guard asks of SUMO's vehicle domain (setSpeed), kept."""

    def __init__(self):
        self.calls = []

    def setSpeed(self, vid, speed):  # noqa: N802 (SUMO's name)
        self.calls.append((vid, speed))


def test_an_ego_creeping_below_eidms_error_threshold_is_taken_past_it():
    """EIDM holds its errors below 3 m/s: an ego creeping there on a free road for 5 s is asked for
    3.2 m/s once and let go 2 s after it is past 3 m/s; behind a leader within 30 m, before a red
    light within 30 m, or accelerating, nothing happens."""
    from evtorque.pipeline.sumo.worker import CRAWL_S, EIDM_ESTIMATE_MIN_MPS, _Crawl

    def run(steps, leader=None, tls=(), accel=0.0):
        veh = _Recorder()
        crawl = _Crawl(veh, 0.1)
        for speed in steps:
            crawl.step(speed, accel, leader, lambda _id: list(tls))
        return veh.calls, crawl.nudges

    creep = [1.89] * int(CRAWL_S / 0.1 + 5)
    calls, nudges = run(creep + [2.5, 3.05] + [3.2] * 18)
    assert nudges == 1 and calls == [("ego", EIDM_ESTIMATE_MIN_MPS + 0.2)]  # past it for 1.9 s: still asked
    calls, nudges = run(creep + [2.5, 3.05] + [3.2] * 19)
    assert nudges == 1 and calls == [("ego", EIDM_ESTIMATE_MIN_MPS + 0.2), ("ego", -1.0)]  # 2 s: let go
    assert run(creep[:-10])[1] == 0  # 4.5 s: not yet
    assert run(creep, leader=("car1", 12.0))[1] == 0
    assert run(creep, leader=("car1", 80.0))[1] == 1
    assert run(creep, tls=[("tl0", 3, 18.0, "r")])[1] == 0
    assert run(creep, tls=[("tl0", 3, 18.0, "G")])[1] == 1
    assert run(creep, accel=0.3)[1] == 0


class _AccelRecorder:
    """What the human ego asks of SUMO's vehicle domain (setAccel, setSpeedFactor), kept."""

    def __init__(self):
        self.accel = []

    def setAccel(self, vid, accel):  # noqa: N802 (SUMO's name)
        self.accel.append(accel)

    def setSpeedFactor(self, vid, factor):  # noqa: N802
        pass


def test_the_egos_power_at_motorway_speeds_takes_its_factor():
    """An episode of 12 m²/s³ (no kick-down) caps the acceleration at P / v: 0.67 m/s² at 18 m/s
    (below 90 km/h the factor does nothing), at 95 km/h (halfway) P x 1.25 / v, from 100 km/h
    P x 1.5 / v, raised to no more than the brisk episodes' top; with the factor 1 the same power
    at every speed."""
    import dataclasses
    import random

    from evtorque.pipeline.sumo.worker import _HumanEgo, ego_power_m2ps3

    assert ego_power_m2ps3(12.0, 25.0, 1.5, 26.0) == 12.0
    assert ego_power_m2ps3(12.0, 95.0 / 3.6, 1.5, 26.0) == pytest.approx(12.0 * 1.25)
    assert ego_power_m2ps3(12.0, 40.0, 1.5, 26.0) == pytest.approx(18.0)
    assert ego_power_m2ps3(24.0, 40.0, 1.5, 26.0) == 26.0  # raised no higher than the brisk episodes' top
    assert ego_power_m2ps3(30.0, 40.0, 1.5, 26.0) == 30.0  # and never lowered
    for factor in (1.0, 1.5):
        style = dataclasses.asdict(EgoStyle(sporty_share=0.0, power_brisk_share=0.0, accel_calm_mps2=(3.0, 3.0),
                                            power_calm_m2ps3=(12.0, 12.0), power_motorway_factor=factor))
        veh = _AccelRecorder()
        ego = _HumanEgo(veh=veh, style=style, rng=random.Random(0), max_speed_mps=None)
        for speed in (18.0, 95.0 / 3.6, 36.0):
            ego.keep_accel(speed)
        expected = [12.0 / 18.0, 12.0 / (95.0 / 3.6) * (1 + (factor - 1) / 2), 12.0 * factor / 36.0]
        np.testing.assert_allclose(veh.accel, expected, rtol=1e-12)


def test_a_bad_motorway_power_factor_is_refused(tmp_path):
    from evtorque.pipeline.scenario.model import ego_style_with

    assert ego_style_with(EgoStyle(), {"power_motorway_factor": 1.4}, "d.toml [ego]").power_motorway_factor == 1.4
    with pytest.raises(InputError, match=r"d.toml \[ego\].*power_motorway_factor"):
        ego_style_with(EgoStyle(), {"power_motorway_factor": -1.0}, "d.toml [ego]")
