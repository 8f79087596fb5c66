"""The ego trace: run a scenario's lap and turn the worker's arrays into a table and a summary."""

from __future__ import annotations

import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from evtorque.pipeline.scenario.manoeuvres import ManoeuvrePlan, place_events, scenario_plan
from evtorque.pipeline.scenario.model import BuiltScenario, build_scenario, resolve_scenario
from evtorque.pipeline.sumo.run import RunRequest, run_trace

TRACE_COLUMNS = {  # name: unit / meaning (trace.parquet)
    "t_s": "s, time from run start",
    "speed_mps": "m/s, SUMO ego speed",
    "accel_mps2": "m/s2, SUMO ego acceleration",
    "x_m": "m, network x", "y_m": "m, network y", "z_m": "m, elevation",
    "distance_m": "m, distance along the route",
    "grade_pct": "%, road grade at the ego (from getSlope's degrees)",
    "speed_limit_mps": "m/s, posted limit of the current edge",
    "edge": "current route edge", "route_index": "index in the ego route",
    "lane_index": "lane index (0 = rightmost)",
    "road_class": "urban / suburban / highway",
    "red_light_stop": "stopped (< 0.1 m/s) within 60 m of a red or yellow signal",
    "leader_gap_m": "m, gap to the leader within 250 m (NaN: none)",
    "leader_speed_mps": "m/s, the leader's speed (NaN: none)",
    "road_friction": "1, the road's peak friction at the ego (1 = dry asphalt; pipeline.scenario.surface)",
}


NET_FILE, DRIVER_FILE = "net.net.xml", "driver.add.xml"  # a lap's own SUMO files (run_scenario_trace)


def make_request(built: BuiltScenario, seed: int, *, duration_s: float | None = None,
                 ego_max_speed_mps: float | None = None, ego_accel_mps2: float | None = None,
                 record_replay: bool = False, events=()) -> RunRequest:
    sc = built.scenario
    return RunRequest(
        net_path=str(built.net_path), vtypes_path=str(sc.sources["vtypes"]),
        route_info=built.route_info(), traffic=dataclasses.asdict(sc.traffic), seed=int(seed),
        step_length_s=sc.step_length_s, max_duration_s=sc.max_duration_s, duration_s=duration_s,
        depart_pos_m=sc.depart_pos_m, ego_vtype=sc.ego_vtype, ego_max_speed_mps=ego_max_speed_mps,
        ego_accel_mps2=ego_accel_mps2, ego_style=dataclasses.asdict(sc.ego_style),
        events=tuple(events), record_replay=record_replay)


def run_scenario_trace(scenario: str | Path | BuiltScenario, seed: int, *, duration_s: float | None = None,
                       progress=None, on_rows=None, gap_plan: ManoeuvrePlan | None = None,
                       record_replay: bool = False, surface=None, **ego) -> tuple[pd.DataFrame, dict, BuiltScenario]:
    """Build (if needed) and run a scenario; returns (trace table, run stats, build).

    record_replay: stats["replay"] holds what `pipeline.sumo.replay.write_lap_files` needs.
    surface: the lap's `pipeline.scenario.surface.LapSurface` (None: dry); SUMO runs on its network
    and additional file (written to a temporary folder for the run), stats["surface"] is it.
    gap_plan: manoeuvres (`pipeline.coverage.gapfill.plan_manoeuvres`) for this run; a scenario's own
    [gap_filling] table (written by `scenario new --fill-gaps`) is used when none is given.
    on_rows: called with each chunk of trace columns while SUMO runs (see `run_trace`).
    """
    wall0 = time.perf_counter()
    built = scenario if isinstance(scenario, BuiltScenario) else build_scenario(resolve_scenario(scenario))
    plan = gap_plan
    if plan is None:
        plan = scenario_plan(built.scenario)
    events = place_events(plan, built.route_info(), seed=seed) if plan else ()
    req = make_request(built, seed, duration_s=duration_s, events=events, record_replay=record_replay, **ego)
    if plan and plan.sporty_share is not None:
        req = dataclasses.replace(req, ego_style={**req.ego_style, "sporty_share": plan.sporty_share})
    # a lap on a surface runs on its own network and additional file, a driver's own driving error
    # on an additional file with the ego's type (written to a temporary folder for the run)
    files, changes = {}, {}
    error_factor = built.scenario.ego_style.driving_error_factor
    if surface is not None:
        from evtorque.pipeline.sumo.surface import ADDITIONAL_FILE

        files = {NET_FILE: surface.net_text, ADDITIONAL_FILE: surface.additional_text}
        changes = {"surface": surface.worker, "ego_vtype": surface.worker["ego_vtype"]}
    elif error_factor != 1.0:
        from evtorque.pipeline.sumo.surface import driver_additional_xml

        text, vtype = driver_additional_xml(Path(req.vtypes_path), req.ego_vtype, error_factor)
        files, changes = {DRIVER_FILE: text}, {"ego_vtype": vtype}
    if not files:
        result = run_trace(req, progress=progress, on_rows=on_rows)
    else:
        with tempfile.TemporaryDirectory(prefix="evtorque-lap-") as tmp:
            for name, text in files.items():
                (Path(tmp) / name).write_text(text)
            if NET_FILE in files:
                changes["net_path"] = str(Path(tmp) / NET_FILE)
            changes["additional_paths"] = tuple(str(Path(tmp) / name) for name in files if name != NET_FILE)
            req = dataclasses.replace(req, **changes)
            result = run_trace(req, progress=progress, on_rows=on_rows)
    info = req.route_info
    cols = result["columns"]
    names = np.array([e["id"] for e in info["edges"]], dtype=object)
    classes = np.array([e["road_class"] for e in info["edges"]], dtype=object)
    k = cols["route_index"]
    # seconds counted from the ego's departure, on an exact 0.1 s grid
    n = len(k)
    t_s = np.round(np.arange(n) * req.step_length_s, 6)
    df = pd.DataFrame({
        "t_s": t_s,
        "speed_mps": cols["speed_mps"], "accel_mps2": cols["accel_mps2"],
        "x_m": cols["x_m"], "y_m": cols["y_m"], "z_m": cols["z_m"],
        "distance_m": cols["distance_m"], "grade_pct": cols["grade_pct"],
        "speed_limit_mps": cols["speed_limit_mps"],
        "edge": pd.Categorical(names[k]), "route_index": k.astype(np.int32),
        "lane_index": cols["lane_index"].astype(np.int8),
        "road_class": pd.Categorical(classes[k], categories=["urban", "suburban", "highway"]),
        "red_light_stop": cols["red_light_stop"],
        "leader_gap_m": cols["leader_gap_m"], "leader_speed_mps": cols["leader_speed_mps"],
        "road_friction": cols["road_friction"],
    })
    stats = dict(result["stats"])
    stats["surface"] = surface
    stats["wall_s"] = time.perf_counter() - wall0
    stats["route_length_m"] = info["length_m"]
    stats["gap_events_planned"] = len(events)
    return df, stats, built


def trace_summary(df: pd.DataFrame, stats: dict) -> dict:
    """The spec's trace keys of summary.json (plus a few run facts)."""
    dt = float(df["t_s"].iloc[1] - df["t_s"].iloc[0]) if len(df) > 1 else 0.1
    share = df["road_class"].value_counts(normalize=True)
    return {
        "samples": int(len(df)),
        "duration_s": float(len(df) * dt),
        "distance_m": float(df["distance_m"].iloc[-1]) if len(df) else 0.0,
        "elevation_min_m": float(df["z_m"].min()),
        "elevation_max_m": float(df["z_m"].max()),
        "max_abs_grade_pct": float(df["grade_pct"].abs().max()),
        "traffic_light_stops": int(stats["traffic_light_stops"]),
        "teleports": int(stats["teleports"]),
        "collisions": int(stats["collisions"]),
        "ego_crawl_nudges": int(stats.get("ego_crawl_nudges", 0)),
        "road_class_share": {c: round(float(share.get(c, 0.0)), 4) for c in ("urban", "suburban", "highway")},
        "lap_completed": bool(stats["arrived"]),
        "vx_max_sumo_mps": float(df["speed_mps"].max()),
        "background_vehicles_inserted": int(stats["background_inserted"]),
        "max_vehicles_at_once": int(stats["max_vehicles"]),
        "sumo_wall_s": round(float(stats["sumo_wall_s"]), 3),
        "wall_s": round(float(stats["wall_s"]), 3),
    }
