"""`evtorque generate` and `evtorque cycle`: target speed -> driver + BEV -> dataset files.

generate: a scenario lap in SUMO -> trace.parquet, dataset.parquet, summary.json, and sumo/ (the lap
as SUMO's own files: `pipeline.sumo.replay`).
cycle: a drive cycle (built-in Artemis-style or CSV) -> dataset.parquet, summary.json.
"""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path

from pipeline.dataset.drive import TraceDrive, dataset_from_cycle, dataset_summary
from pipeline.dataset.io import write_dataset
from pipeline.outputs import relative_path, staged_output, write_json, write_table
from pipeline.scenario.model import build_scenario, resolve_scenario
from pipeline.sumo.replay import LAP_FOLDER, write_lap_files
from pipeline.sumo.trace import TRACE_COLUMNS, run_scenario_trace, trace_summary
from vehicle.parameters import DEFAULT_VEHICLE


def _vehicle(name_or_path):
    from vehicle import load_vehicle_params

    return load_vehicle_params(name_or_path or DEFAULT_VEHICLE)


def _vehicle_keys(vehicle, params, out_dir) -> dict:
    """summary.json's vehicle: its name, and the parameter file relative to the output folder if
    one was given."""
    keys = {"vehicle": params.name}
    if vehicle is not None and Path(vehicle).suffix == ".toml":
        keys["vehicle_file"] = relative_path(vehicle, out_dir)
    return keys


def _realism(df) -> dict | None:
    """The RDE and human-likeness figures of the BEV's own speed (None below the minimum of data)."""
    from pipeline.realism import realism_figures
    from pipeline.realism.files import MIN_DURATION_S

    t = df["t_s"].to_numpy(dtype=float)
    if len(t) < 2 or t[-1] - t[0] < MIN_DURATION_S:
        return None
    return realism_figures(t, df["vx_mps"].to_numpy(dtype=float),
                           elevation_m=df["elevation_m"].to_numpy(dtype=float),
                           speed_limit_mps=df["speed_limit_mps"].to_numpy(dtype=float))


def _warm_vehicle(params) -> None:
    """Load the compiled BEV kernel (numba cache) on a short trace."""
    import numpy as np

    from vehicle import DriveStream

    stream = DriveStream(0.1, vehicle=params)
    stream.extend(np.linspace(0.0, 2.0, 20), np.linspace(0.0, 2.0, 20), np.zeros(20), np.zeros(20))
    stream.finish()


def generate(scenario: str | Path, seed: int, out_dir: str | Path, *, vehicle: str | Path | None = None,
             duration_s: float | None = None, regen: bool = False, progress=None,
             plots: bool = False, fill_gaps: str | Path | None = None, overlap: bool = True) -> dict:
    """Run the scenario with `seed`, drive the BEV after the ego, write the outputs.

    The SUMO ego's maximum speed is the car's top speed, so SUMO never asks for more than the car
    can do flat out. Same scenario sources, seed and parameters give the same bytes.
    fill_gaps: a coverage.json whose gaps become ego manoeuvres (pipeline.coverage.gapfill).
    overlap: drive the BEV on the trace's chunks while SUMO drives on (a second core does the
    BEV); False drives it once SUMO is done (one core a job: what a batch on every core wants).
    The dataset is the same either way, bit for bit.
    """
    from vehicle import top_speed_mps

    wall0 = time.perf_counter()
    params = _vehicle(vehicle)
    plan = None
    if fill_gaps is not None:
        from pipeline.coverage.gapfill import load_gaps, plan_manoeuvres

        plan = plan_manoeuvres(load_gaps(fill_gaps), seed=seed)
    built = build_scenario(resolve_scenario(scenario))
    # the BEV kernel loads in a thread while SUMO starts, then drives each chunk of the trace as
    # it arrives (SUMO runs on in its own process): the lap's BEV run is done when SUMO is
    warm = threading.Thread(target=_warm_vehicle, args=(params,), daemon=True)
    warm.start()
    drive = TraceDrive(params, sample_time_s=built.scenario.step_length_s, regen=regen,
                       ready=lambda: overlap and not warm.is_alive())
    trace, stats, built = run_scenario_trace(built, seed, duration_s=duration_s, progress=progress,
                                             on_rows=drive, gap_plan=plan, record_replay=True,
                                             ego_max_speed_mps=round(float(top_speed_mps(params)), 3))
    warm.join()
    sc = built.scenario
    df = drive.finish(trace)
    summary = dataset_summary(df)
    summary["realism"] = _realism(df)
    tsum = trace_summary(trace, stats)
    for key in ("traffic_light_stops", "teleports", "collisions"):
        summary[key] = tsum[key]
    summary["road_class_share"] = tsum["road_class_share"]
    if stats["gap_events_planned"]:
        summary["gap_filling"] = {"events_planned": stats["gap_events_planned"],
                                  "events_done": stats["gap_events_done"],
                                  "events_skipped": stats["gap_events_skipped"],
                                  "from": relative_path(fill_gaps, out_dir) if fill_gaps
                                  else "scenario [gap_filling]"}
    summary.update(scenario=sc.name, seed=int(seed), **_vehicle_keys(vehicle, params, out_dir),
                   regen=bool(regen), lap_completed=tsum["lap_completed"], sumo_wall_s=tsum["sumo_wall_s"])
    common = {"source": sc.name, "seed": str(int(seed)), "sample_time_s": str(sc.step_length_s),
              "gap_plan": json.dumps(plan.as_dict() if plan else None, sort_keys=True),
              "scenario": json.dumps(sc.config, sort_keys=True, default=str),
              "scenario_sources_hash": built.sources_hash}
    with staged_output(out_dir) as stage:
        summary["trace_hash"] = write_table(trace, stage / "trace.parquet", {
            **common, "kind": "sumo-ego-trace", "columns": TRACE_COLUMNS})
        summary["dataset_hash"] = write_dataset(df, stage / "dataset.parquet",
                                                {**common, "regen": str(bool(regen))}, params)
        summary["sumo_files"] = write_lap_files(stage / LAP_FOLDER, built, seed, trace, stats)
        if plots:
            from pipeline.report.figures import dataset_figures

            summary["figures"] = dataset_figures(df, stage, title=f"{sc.name}, seed {seed}")
        summary["wall_s"] = round(time.perf_counter() - wall0, 3)
        write_json(stage / "summary.json", summary)
    return summary


def cycle(name_or_path: str, out_dir: str | Path, *, vehicle: str | Path | None = None, seed: int = 0,
          regen: bool = False, plots: bool = False, **csv_options) -> dict:
    """Drive a drive cycle with the driver + BEV and write dataset.parquet and summary.json."""
    from pipeline.cycles import resolve_cycle

    wall0 = time.perf_counter()
    trace = resolve_cycle(name_or_path, seed=seed, **csv_options)
    params = _vehicle(vehicle)
    df = dataset_from_cycle(trace, params, regen=regen)
    summary = dataset_summary(df)
    summary["realism"] = _realism(df)
    summary.update(traffic_light_stops=0, teleports=0, collisions=0, cycle=trace.name, seed=int(seed),
                   **_vehicle_keys(vehicle, params, out_dir), regen=bool(regen),
                   cycle_metadata=trace.metadata)
    with staged_output(out_dir) as stage:
        summary["dataset_hash"] = write_dataset(df, stage / "dataset.parquet", {
            "source": trace.name, "seed": str(int(seed)), "sample_time_s": str(trace.sample_time_s),
            "cycle": json.dumps(trace.metadata, sort_keys=True, default=str), "scenario": "null",
            "regen": str(bool(regen))}, params)
        if plots:
            from pipeline.report.figures import dataset_figures

            summary["figures"] = dataset_figures(df, stage, title=trace.name)
        summary["wall_s"] = round(time.perf_counter() - wall0, 3)
        write_json(stage / "summary.json", summary)
    return summary
