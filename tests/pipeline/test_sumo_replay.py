"""SUMO's own files: plain `sumo` (no libsumo, no TraCI, no evtorque) runs a built scenario and
replays a generated lap from the files alone."""

import os
import stat
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from evtorque.pipeline.jobs.generate import generate
from evtorque.pipeline.scenario.model import build_scenario, load_scenario
from evtorque.pipeline.sumo.env import sumo_binary, sumo_env

# measured on the small loop, seed 0 (SUMO 1.28): the ego's replayed x, y and speed differ from the
# trace by the rounding of ego.fcd.xml (1 mm, 1e-4 m/s); the background is the same vehicle for
# vehicle until the bubble removes one on a junction (the replay ends it at the next edge),
# here after 790 s
XY_TOL_M, SPEED_TOL_MPS, LEADER_TOL_M = 1e-3, 1e-4, 0.01


def _sumo_fcd(cfg: Path, out: Path, *extra: str) -> pd.DataFrame:
    """Run plain `sumo -c cfg` and read the ego's rows of its floating car data."""
    fcd = out / "replay.fcd.xml"
    subprocess.run([str(sumo_binary("sumo")), "-c", str(cfg), "--fcd-output", str(fcd), "--device.fcd.explicit", "ego",
                    "--fcd-output.max-leader-distance", "250", "--precision", "6", "--no-step-log", "true",
                    "--no-warnings", "true", *extra], check=True, env=sumo_env(), capture_output=True, timeout=300)
    rows = []
    for _, el in ET.iterparse(fcd):
        if el.tag == "timestep":
            for v in el.iter("vehicle"):
                leader = v.get("leaderID") or None
                rows.append((float(el.get("time")), float(v.get("x")), float(v.get("y")), float(v.get("speed")),
                             v.get("lane"), float(v.get("leaderGap")) if leader else np.nan,
                             float(v.get("leaderSpeed")) if leader else np.nan))
            el.clear()
    return pd.DataFrame(rows, columns=["t_s", "x_m", "y_m", "speed_mps", "lane", "leader_gap_m", "leader_speed_mps"])


def _ego_min_gap_m(vtypes: Path) -> float:
    ego = next(t for t in ET.parse(vtypes).getroot().iter("vType") if t.get("id") == "ego")
    return float(ego.get("minGap"))


def test_a_built_scenario_opens_in_plain_sumo(small_scenario, tmp_path):
    built = build_scenario(load_scenario(small_scenario))
    cfg = built.net_path.parent / "small_loop.sumocfg"
    assert cfg.is_file() and (built.net_path.parent / "small_loop.rou.xml").is_file()
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(built.net_path.parent.stat().st_mode) == 0o777 & ~mask  # not tempfile's 0700
    ego = _sumo_fcd(cfg, tmp_path, "--end", "120")
    edges = [e["id"] for e in built.route_info()["edges"]]
    assert ego["lane"].iloc[0].rsplit("_", 1)[0] == edges[0]  # it departs on the lap's first edge
    on_route = {lane.rsplit("_", 1)[0] for lane in ego["lane"] if not lane.startswith(":")}
    assert len(on_route) >= 3 and on_route <= set(edges)  # and drives along the lap
    assert ego["speed_mps"].max() > 5.0


@pytest.fixture(scope="module")
def lap(small_scenario, tmp_path_factory):
    out = tmp_path_factory.mktemp("replay") / "lap"
    summary = generate(small_scenario, 0, out, duration_s=600)
    return out, summary


def test_plain_sumo_replays_the_lap_generate_drove(lap):
    out, summary = lap
    folder = out / "sumo"
    assert sorted(p.name for p in folder.iterdir()) == ["background.rou.xml", "ego.fcd.xml.gz", "lap.sumocfg",
                                                        "net.net.xml.gz", "vtypes.add.xml"]
    routes = ET.parse(folder / "background.rou.xml").getroot()
    assert len(routes.findall("vehicle")) == summary["sumo_files"]["background_vehicles"] > 50
    trace = pd.read_parquet(out / "trace.parquet")
    replay = _sumo_fcd(folder / "lap.sumocfg", out)
    assert len(replay) == len(trace) and np.allclose(replay["t_s"], trace["t_s"])
    # the ego where generate drove it, at every step, its departure at rest too (pipeline.sumo.replay)
    assert np.abs(replay["x_m"] - trace["x_m"]).max() <= XY_TOL_M
    assert np.abs(replay["y_m"] - trace["y_m"]).max() <= XY_TOL_M
    assert np.abs(replay["speed_mps"] - trace["speed_mps"]).max() <= SPEED_TOL_MPS
    # SUMO simulated the very background traffic around it: the same leader at the same gap
    # (fcd's leaderGap counts the ego's minGap, getLeader's does not)
    gap = replay["leader_gap_m"] - _ego_min_gap_m(folder / "vtypes.add.xml")
    same = (np.isnan(gap) == trace["leader_gap_m"].isna()) & (
        trace["leader_gap_m"].isna() | (np.abs(gap - trace["leader_gap_m"]) <= LEADER_TOL_M))
    assert same.all(), f"first difference at t = {trace['t_s'][~same].iloc[0]} s"
    assert np.nanmax(np.abs(replay["leader_speed_mps"] - trace["leader_speed_mps"])) <= LEADER_TOL_M
    assert trace["leader_gap_m"].notna().mean() > 0.3  # there was traffic to replay


def test_lap_files_are_the_same_bytes_for_the_same_seed(lap, small_scenario, tmp_path):
    out, _ = lap
    again = tmp_path / "again"
    generate(small_scenario, 0, again, duration_s=600)
    for path in sorted((out / "sumo").iterdir()):
        assert path.read_bytes() == (again / "sumo" / path.name).read_bytes(), path.name
    inputs = [node.get("value") for node in ET.parse(out / "sumo" / "lap.sumocfg").getroot().find("input")]
    assert inputs and all("/" not in value for value in inputs)  # files beside it: the folder moves as one


def test_the_replay_warns_of_nothing_the_lap_did_not_have(lap):
    """Plain sumo with its warnings on: no emergency braking (the ego departed at the lane's limit
    and braked at 139 m/s2 in its first step before the replay set its departure speed), no
    collision, no teleport, as in the lap (summary: 0 collisions, 0 teleports)."""
    out, summary = lap
    assert summary["collisions"] == 0 and summary["teleports"] == 0
    proc = subprocess.run([str(sumo_binary("sumo")), "-c", str(out / "sumo" / "lap.sumocfg"), "--no-step-log", "true"],
                          env=sumo_env(), capture_output=True, text=True, timeout=300, check=True)
    warnings = [line for line in (proc.stdout + proc.stderr).splitlines() if line.startswith("Warning")]
    assert warnings == []
