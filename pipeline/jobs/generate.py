"""`evtorque generate` and `evtorque cycle`: target speed -> driver + BEV -> dataset files.

generate: a scenario lap in SUMO -> trace.parquet, dataset.parquet, summary.json, and sumo/ (the lap
as SUMO's own files: `pipeline.sumo.replay`).
cycle: a drive cycle (built-in Artemis-style or CSV) -> dataset.parquet, summary.json.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import threading
import time
from pathlib import Path

import numpy as np

from evtorque.pipeline.cycles.base import CYCLE_NAMES
from evtorque.pipeline.dataset.checks import enforce, physics_check
from evtorque.pipeline.dataset.drive import TraceDrive, dataset_from_cycle, dataset_summary
from evtorque.pipeline.dataset.io import SEGMENT_COLUMN, write_dataset
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.limits import check_duration, check_percent, check_seed
from evtorque.pipeline.outputs import check_output_dir, relative_path, staged_output, write_json, write_table
from evtorque.pipeline.scenario.model import build_scenario, resolve_scenario
from evtorque.pipeline.sumo.replay import LAP_FOLDER, write_lap_files
from evtorque.pipeline.sumo.trace import TRACE_COLUMNS, run_scenario_trace, trace_summary
from evtorque.vehicle.driver import DEFAULT_DRIVER, load_driver_ego, load_driver_params
from evtorque.vehicle.parameters import DEFAULT_VEHICLE

_log = logging.getLogger(__name__)


def _vehicle(name_or_path):
    from evtorque.vehicle import load_vehicle_params

    return load_vehicle_params(DEFAULT_VEHICLE if name_or_path is None else name_or_path)


def _input_paths(*items) -> list[Path]:
    """The files and folders among a job's inputs (a scenario folder, a vehicle TOML, a CSV...):
    an output folder may not hold them (`pipeline.outputs.check_output_dir`)."""
    return [Path(i) for i in items if i is not None and Path(i).exists()]


def _lap_place(trace, df):
    """Dataset row -> where the BEV was: the edge the SUMO ego was on at the BEV's distance."""
    edges, classes = trace["edge"].astype(str).to_numpy(), trace["road_class"].astype(str).to_numpy()
    dist = trace["distance_m"].to_numpy(dtype=float)
    bev = df["distance_m"].to_numpy(dtype=float)

    def place(k: int) -> str:
        d = bev[min(max(k, 0), len(bev) - 1)]
        j = min(int(np.searchsorted(dist, d, side="left")), len(edges) - 1)
        return f"edge {edges[j]!r} ({classes[j]}, {d / 1000:.2f} km into the lap)"

    return place


def check_driver(driver) -> None:
    """A driver's file, both its [driver] and its [ego] table, before anything runs."""
    from evtorque.pipeline.scenario.model import EgoStyle, ego_style_with

    load_driver_params(driver)
    table, where = load_driver_ego(driver)
    if table:
        ego_style_with(EgoStyle(), table, where)


def _driven_by(built, driver):
    """The scenario as `driver` drives its ego: the driver file's [ego] over the scenario's
    (`pipeline.scenario.model.ego_style_with`); unchanged for a driver without one."""
    from evtorque.pipeline.scenario.model import ego_style_with

    table, where = load_driver_ego(driver)
    if not table:
        return built
    style = ego_style_with(built.scenario.ego_style, table, where)
    return dataclasses.replace(built, scenario=dataclasses.replace(built.scenario, ego_style=style))


def _driver_name(driver) -> str:
    """summary.json's driver: a built-in name, a file's stem, or the default."""
    return DEFAULT_DRIVER if driver is None else (Path(driver).stem if str(driver).endswith(".toml") else str(driver))


def _vehicle_keys(vehicle, params, out_dir) -> dict:
    """summary.json's vehicle: its name, and the parameter file relative to the output folder if
    one was given."""
    keys = {"vehicle": params.name}
    if vehicle is not None and Path(vehicle).suffix == ".toml":
        keys["vehicle_file"] = relative_path(vehicle, out_dir)
    return keys


def _realism(df) -> dict | None:
    """The RDE and human-likeness figures of the BEV's own speed (None below the minimum of data)."""
    from evtorque.pipeline.realism import realism_figures
    from evtorque.pipeline.realism.files import MIN_DURATION_S

    t = df["t_s"].to_numpy(dtype=float)
    if len(t) < 2 or t[-1] - t[0] < MIN_DURATION_S:
        return None
    return realism_figures(t, df["vx_mps"].to_numpy(dtype=float),
                           elevation_m=df["elevation_m"].to_numpy(dtype=float),
                           speed_limit_mps=df["speed_limit_mps"].to_numpy(dtype=float),
                           pedal_pct=df["pedal_pct"].to_numpy(dtype=float),
                           torque_nm=df["torque_nm"].to_numpy(dtype=float))


def _warm_vehicle(params) -> None:
    """Load the compiled BEV kernel (numba cache) on a short trace."""
    from evtorque.vehicle import DriveStream

    stream = DriveStream(0.1, vehicle=params)
    stream.extend(np.linspace(0.0, 2.0, 20), np.linspace(0.0, 2.0, 20), np.zeros(20), np.zeros(20))
    stream.finish()


def check_soc(soc_pct) -> float | None:
    """The state of charge a run starts at, % (None: the default of the job)."""
    return check_percent(soc_pct, "--soc", "a state of charge")


def check_generate_args(scenario, seed, out_dir, *, duration_s=None, fill_gaps=None, vehicle=None,
                        overwrite: bool = False, surface=None, soc_pct=None,
                        driver=None) -> tuple[int, float | None, list[Path]]:
    """The cheap checks of `generate` (seed, duration, the surface option, the state of charge, the
    driver, output folder), before anything is built: (seed, duration_s, the input paths the output folder
    may not hold)."""
    from evtorque.pipeline.scenario.surface import surface_option

    surface_file = surface if isinstance(surface, (str, Path)) and Path(surface).is_file() else None
    inputs = _input_paths(fill_gaps, scenario, vehicle, surface_file)
    seed, duration_s = check_seed(seed), check_duration(duration_s)
    check_soc(soc_pct)
    check_driver(driver)
    if surface is not None:
        surface_option(surface)
    check_output_dir(out_dir, "dataset", overwrite=overwrite, inputs=inputs)
    return seed, duration_s, inputs


def generate(scenario: str | Path, seed: int, out_dir: str | Path, *, vehicle: str | Path | None = None,
             duration_s: float | None = None, regen: bool = False, progress=None,
             plots: bool = False, fill_gaps: str | Path | None = None, rounds: int | None = None,
             target_pct: float | None = None, overlap: bool = True,
             accept_infeasible: bool = False, overwrite: bool = False, surface=None,
             soc_pct: float | None = None, driver: str | Path | None = None) -> dict:
    """Run the scenario with `seed`, drive the BEV after the ego, write the outputs.

    driver: the BEV's driver, a name in vehicle/drivers or a TOML file (default: DriverParams();
    `vehicle.driver.load_driver_params`).

    soc_pct: the state of charge the lap starts at, % (default: ``LAP_SOC_PCT``, a lap with
    gap-filling manoeuvres ``FILLED_LAP_SOC_PCT``, at most where the car's charge ends).

    surface: the whole lap's road surface instead of the scenario's own [surface]: dry, wet, snow,
    ice, a peak friction or a surface file (`pipeline.scenario.surface.surface_option`); drivers
    adapt to it, the BEV's tyres feel it. A climb the car cannot make on it is refused (InputError).

    The SUMO ego's maximum speed is the car's top speed, so SUMO never asks for more than the car
    can do flat out. Same scenario sources, seed and parameters give the same bytes.
    fill_gaps: a coverage.json whose unvisited drivable bins become ego manoeuvres
    (pipeline.coverage.gapfill). With ``rounds`` (and optionally ``target_pct``): gap filling in
    rounds, see :func:`generate_rounds`.
    overlap: drive the BEV on the trace's chunks while SUMO drives on (a second core does the
    BEV); False drives it once SUMO is done (one core a job: what a batch on every core wants).
    The dataset is the same either way, bit for bit.
    The result is checked against physics (`pipeline.dataset.checks`): a run that fails raises
    SimulationError and writes nothing, unless `accept_infeasible` (then the summary says so).
    out_dir: new, empty or an earlier generate/cycle output (replaced as a whole); any other
    folder only with `overwrite` (`pipeline.outputs.check_output_dir`).
    """
    if rounds is not None or target_pct is not None:
        if fill_gaps is None:
            raise InputError("rounds / target_pct: given without fill_gaps; expected --fill-gaps COVERAGE.json")
        return generate_rounds(scenario, seed, out_dir, fill_gaps, rounds=1 if rounds is None else rounds,
                               target_pct=target_pct, vehicle=vehicle, duration_s=duration_s, regen=regen,
                               plots=plots, overlap=overlap, accept_infeasible=accept_infeasible,
                               overwrite=overwrite, surface=surface, soc_pct=soc_pct, driver=driver)
    wall0 = time.perf_counter()
    seed, duration_s, inputs = check_generate_args(scenario, seed, out_dir, duration_s=duration_s,
                                                   fill_gaps=fill_gaps, vehicle=vehicle, overwrite=overwrite,
                                                   surface=surface, soc_pct=soc_pct, driver=driver)
    params = _vehicle(vehicle)
    people = load_driver_params(driver)
    plan = None
    if fill_gaps is not None:
        from evtorque.pipeline.coverage.gapfill import load_coverage_doc, plan_manoeuvres

        plan = plan_manoeuvres(load_coverage_doc(fill_gaps, vehicle_name=params.name), params, seed=seed)
    built = _driven_by(build_scenario(resolve_scenario(scenario)), driver)
    lap = _drive_lap(built, seed, params, plan, vehicle=vehicle, duration_s=duration_s, regen=regen,
                     progress=progress, overlap=overlap, out_dir=out_dir, soc_pct=check_soc(soc_pct),
                     driver=people, driver_name=_driver_name(driver),
                     plan_source=relative_path(fill_gaps, out_dir) if fill_gaps else None,
                     accept_infeasible=accept_infeasible, surface=surface)
    with staged_output(out_dir, "dataset", overwrite=overwrite, inputs=inputs) as stage:
        summary = _write_lap(stage, lap, plots=plots)
        summary["wall_s"] = round(time.perf_counter() - wall0, 3)
        write_json(stage / "summary.json", summary)
    return summary


# The state of charge a lap starts at: 90 % (a car charged the usual way), a lap with gap-filling
# manoeuvres 100 %, a test drive of its own started full. The Leaf's 24 kWh hold the default lap
# (it ends at 18 %) but not the lap with three rounds' manoeuvres too: at 90 % that one ran empty
# 0.9 km before its end (rwd_loop seed 0, issue 27's battery limits). Full is where the car's
# charger stops (its charge ceiling, ``VehicleParams.battery_full_soc_pct``): a calibrated i3
# charges to 91.3 % of its cells' gross charge (its logs reach 88.5 %).
LAP_SOC_PCT = 90.0
FILLED_LAP_SOC_PCT = 100.0


def _drive_lap(built, seed, params, plan, *, vehicle, duration_s, regen, progress, overlap, plan_source, out_dir,
               accept_infeasible: bool = False, surface=None, soc_pct: float | None = None, driver=None,
               driver_name: str = DEFAULT_DRIVER) -> dict:
    """One SUMO lap with the BEV after it: the trace and dataset tables and the summary."""
    from evtorque.pipeline.scenario.manoeuvres import scenario_plan
    from evtorque.pipeline.scenario.surface import surface_option
    from evtorque.pipeline.sumo.surface import lap_surface
    from evtorque.vehicle import top_speed_mps

    if plan is None:  # baked in by scenario new --fill-gaps (reported like a given plan)
        plan = scenario_plan(built.scenario)
    road = lap_surface(built, params, None if surface is None else surface_option(surface))
    # the BEV kernel loads in a thread while SUMO starts, then drives each chunk of the trace as
    # it arrives (SUMO runs on in its own process): the lap's BEV run is done when SUMO is
    warm = threading.Thread(target=_warm_vehicle, args=(params,), daemon=True)
    warm.start()
    if soc_pct is None:
        soc_pct = min(FILLED_LAP_SOC_PCT if plan is not None and plan.events else LAP_SOC_PCT,
                      params.battery_full_soc_pct)
    drive = TraceDrive(params, sample_time_s=built.scenario.step_length_s, regen=regen, initial_soc_pct=soc_pct,
                       driver=driver, ready=lambda: overlap and not warm.is_alive())
    trace, stats, built = run_scenario_trace(built, seed, duration_s=duration_s, progress=progress,
                                             on_rows=drive, gap_plan=plan, record_replay=True, surface=road,
                                             ego_max_speed_mps=round(float(top_speed_mps(params)), 3))
    warm.join()
    sc = built.scenario
    df = drive.finish(trace)
    summary = dataset_summary(df)
    summary["realism"] = _realism(df)
    tsum = trace_summary(trace, stats)
    for key in ("traffic_light_stops", "teleports", "collisions", "ego_crawl_nudges"):
        summary[key] = tsum[key]
    summary["road_class_share"] = tsum["road_class_share"]
    if plan is not None:
        summary["gap_filling"] = _manoeuvre_report(plan, stats, summary["duration_s"], plan_source)
    summary["surface"] = surface_summary(df, road, built.scenario.surface if surface is None else
                                         surface_option(surface), ego_decel_mps2=stats.get("ego_decel_mps2"))
    summary.update(scenario=sc.name, seed=int(seed), **_vehicle_keys(vehicle, params, out_dir),
                   regen=bool(regen), initial_soc_pct=soc_pct, driver=driver_name,
                   lap_completed=tsum["lap_completed"],
                   sumo_wall_s=tsum["sumo_wall_s"])
    sumo_m = float(trace["distance_m"].iloc[-1] - trace["distance_m"].iloc[0]) if len(trace) else 0.0
    summary["physics"] = enforce(physics_check(df, target_distance_m=sumo_m, place=_lap_place(trace, df),
                                               grade_override_pct=sc.config.get("network", {}).get("max_grade_pct"),
                                               vehicle=params),
                                 accept_infeasible=accept_infeasible, what=f"{sc.name} seed {seed}")
    summary["lap_completed"] = bool(summary["lap_completed"] and summary["physics"]["ok"])
    common = {"source": sc.name, "seed": str(int(seed)), "sample_time_s": str(sc.step_length_s),
              "gap_plan": json.dumps(plan.as_dict() if plan else None, sort_keys=True),
              "scenario": json.dumps(sc.config, sort_keys=True, default=str),
              "scenario_sources_hash": built.sources_hash,
              "surface": json.dumps(road.summary() if road is not None else None, sort_keys=True)}
    return {"trace": trace, "df": df, "summary": summary, "common": common, "params": params,
            "regen": regen, "title": f"{sc.name}, seed {seed}", "built": built, "seed": seed, "stats": stats}


def _write_lap(stage: Path, lap: dict, *, plots: bool) -> dict:
    summary, common = lap["summary"], lap["common"]
    summary["trace_hash"] = write_table(lap["trace"], stage / "trace.parquet", {
        **common, "kind": "sumo-ego-trace", "columns": TRACE_COLUMNS})
    summary["dataset_hash"] = write_dataset(lap["df"], stage / "dataset.parquet",
                                            {**common, "regen": str(bool(lap["regen"]))}, lap["params"])
    summary["sumo_files"] = write_lap_files(stage / LAP_FOLDER, lap["built"], lap["seed"], lap["trace"], lap["stats"],
                                            surface=lap["stats"].get("surface"))
    if plots:
        from evtorque.pipeline.report.figures import dataset_figures

        summary["figures"] = dataset_figures(lap["df"], stage, title=lap["title"])
    return summary


def _manoeuvre_report(plan, stats: dict, lap_s: float, plan_source: str | None) -> dict:
    """Manoeuvres planned, placed, done, failed (SUMO could not carry them out) and skipped, and
    the lap time each kind took."""
    log = stats.get("manoeuvre_log", [])
    by_kind: dict[str, dict] = {}
    for kind, _at, t0, t1, status in log:
        k = by_kind.setdefault(kind, {"done": 0, "failed": 0, "skipped": 0, "time_s": 0.0})
        k["done" if status == "done" else "failed" if status == "failed" else "skipped"] += 1
        if t0 is not None and t1 is not None:
            k["time_s"] += t1 - t0
    for k in by_kind.values():
        k["time_s"] = round(k["time_s"], 1)
        k["lap_time_share_pct"] = round(100.0 * k["time_s"] / lap_s, 2) if lap_s else 0.0
    return {"events_planned": len(plan.events), "events_placed": stats["gap_events_planned"],
            "events_done": stats["gap_events_done"], "events_failed": stats.get("gap_events_failed", 0),
            "events_skipped": stats["gap_events_skipped"], "by_kind": dict(sorted(by_kind.items())),
            "from": plan_source or "scenario [gap_filling]",
            "log": [{"kind": kind, "at_m": at, "t_start_s": t0, "t_end_s": t1, "status": status}
                    for kind, at, t0, t1, status in log]}


def surface_summary(df, road, plan, *, ego_decel_mps2: dict | None = None) -> dict:
    """summary.json's ``surface``: the plan, the time on each friction, wheel slip and the time
    traction control limited the moment; on a slippery lap also the comfortable deceleration SUMO's
    ego had on each friction (the dry type's, scaled once by the run for the road it was on)."""
    dt = float(df["t_s"].iloc[1] - df["t_s"].iloc[0]) if len(df) > 1 else 0.1
    mu = df["road_friction"].to_numpy(dtype=float)
    slip = np.abs(df["wheel_slip_pct"].to_numpy(dtype=float))
    tcs = df["tcs_active"].to_numpy(dtype=bool)
    values, counts = np.unique(mu, return_counts=True)
    out = {"lap": plan.lap, "lap_friction": plan.lap_friction, "source": plan.source,
           "stretches": len(plan.stretches), "friction_time_share": {f"{v:g}": round(float(c) / len(mu), 4)
                                                                    for v, c in zip(values, counts)},
           "wheel_slip_abs_max_pct": round(float(slip.max()), 3),
           "wheel_slip_abs_p95_pct": round(float(np.percentile(slip, 95)), 3),
           "tcs_active_s": round(float(tcs.sum()) * dt, 1),
           "tcs_active_share_pct": round(100.0 * float(tcs.mean()), 3),
           **_tcs_episodes(df, tcs)}
    if ego_decel_mps2:
        out["ego_decel_mps2"] = {k: round(float(v), 4) for k, v in ego_decel_mps2.items()}
    if road is None:
        out["note"] = "dry: no adaptation" + (", the scenario's network as built" if plan.source != "cycle" else "")
    return out


LAUNCH_SPEED_MPS = 5.0  # a traction-control episode that begins below this speed is a launch ...
CLIMB_GRADE_PCT = 3.0  # ... one on at least this grade a climb


def _tcs_episodes(df, tcs) -> dict:
    """Traction-control episodes (runs of tcs_active): how many, how many at launches and on climbs."""
    starts = np.flatnonzero(np.diff(np.concatenate([[0], tcs.astype(np.int8)])) == 1)
    v = df["vx_mps"].to_numpy(dtype=float)[starts]
    grade = df["grade_pct"].to_numpy(dtype=float)[starts]
    return {"tcs_episodes": int(len(starts)), "tcs_episodes_launch": int((v < LAUNCH_SPEED_MPS).sum()),
            "tcs_episodes_climb": int((grade >= CLIMB_GRADE_PCT).sum())}


SEGMENT_BEFORE_S = 10.0   # a manoeuvre's stretch starts this long before it (the approach) ...
SEGMENT_AFTER_S = 5.0     # ... and ends this long after it (back to normal driving)


def manoeuvre_segments(df, log: list[dict]):
    """The stretches of a filled lap around its manoeuvres that were carried out, as one table
    with a ``segment`` column (overlapping stretches merged), or None without any."""
    import numpy as np

    t = df["t_s"].to_numpy(dtype=float)
    spans = sorted((e["t_start_s"] - SEGMENT_BEFORE_S, e["t_end_s"] + SEGMENT_AFTER_S) for e in log
                   if e["status"] == "done")
    merged: list[list[float]] = []
    for a, b in spans:
        if merged and a <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], b)
        else:
            merged.append([a, b])
    seg = np.full(len(t), -1, dtype=np.int32)
    for k, (a, b) in enumerate(merged):
        seg[(t >= a) & (t <= b)] = k
    keep = seg >= 0
    if not keep.any():
        return None
    out = df.loc[keep].reset_index(drop=True)
    out[SEGMENT_COLUMN] = seg[keep]
    return out


MAX_ROUNDS = 10
SEGMENTS_FILE = "manoeuvres.parquet"  # a filled lap's (and a rounds folder's) manoeuvre stretches


def generate_rounds(scenario: str | Path, seed: int, out_dir: str | Path, fill_gaps: str | Path, *,
                    rounds: int, target_pct: float | None = None, vehicle: str | Path | None = None,
                    duration_s: float | None = None, regen: bool = False, plots: bool = False,
                    overlap: bool = True, accept_infeasible: bool = False, overwrite: bool = False,
                    surface=None, soc_pct: float | None = None, driver: str | Path | None = None) -> dict:
    """Gap filling in rounds: coverage -> plan -> lap -> coverage, until ``target_pct`` or ``rounds``.

    The coverage.json (of `evtorque coverage`) names the datasets it is of; every round plans
    manoeuvres for the bins still unvisited by those datasets and the rounds before, drives a lap
    with them (``round_<k>/``: dataset.parquet, trace.parquet, summary.json) and analyses the
    coverage of all of them together (``round_<k>/coverage/``, same bins as the given file).
    ``target_pct`` is the coverage of the drivable bins (`coverage.json: driver_reach`) at which
    to stop. Writes ``summary.json`` with every round's coverage, manoeuvres done / failed and
    added lap time, ``coverage_rounds.png`` and ``manoeuvres.parquet``: every round's stretches
    around its manoeuvres (`manoeuvre_segments`), one segmented dataset, the training data the
    rounds add to the lap. Logs a line per round.
    """
    from evtorque.pipeline.coverage.analysis import coverage
    from evtorque.pipeline.coverage.gapfill import load_coverage_doc, plan_manoeuvres

    wall0 = time.perf_counter()
    if isinstance(rounds, bool) or not isinstance(rounds, int) or not 1 <= rounds <= MAX_ROUNDS:
        raise InputError(f"rounds: got {rounds!r}; expected a whole number of rounds, 1..{MAX_ROUNDS}")
    target_pct = check_percent(target_pct, "target_pct", "a coverage")
    seed, duration_s = check_seed(seed), check_duration(duration_s)
    soc_pct = check_soc(soc_pct)
    check_driver(driver)
    if surface is not None:
        from evtorque.pipeline.scenario.surface import surface_option

        surface_option(surface)
    inputs = _input_paths(fill_gaps, scenario, vehicle)
    check_output_dir(out_dir, "rounds", overwrite=overwrite, inputs=inputs)
    params = _vehicle(vehicle)
    people = load_driver_params(driver)
    fill_gaps = Path(fill_gaps)
    doc = load_coverage_doc(fill_gaps, vehicle_name=params.name, rounds=True)
    widths = doc["bin_width"]
    base = [_dataset_path(d["path"], fill_gaps) for d in doc["datasets"]]
    built = _driven_by(build_scenario(resolve_scenario(scenario)), driver)
    history = [_round_entry(0, doc)]
    base_s = _base_lap_s(base, built.scenario.name, seed)
    paths, final_paths = list(base), list(base)
    stretches, common = [], None  # every round's manoeuvre stretches, segments numbered on
    with staged_output(out_dir, "rounds", overwrite=overwrite, inputs=inputs + base) as stage:
        for r in range(1, rounds + 1):
            if target_pct is not None and history[-1]["coverage_drivable_pct"] >= target_pct:
                break
            _log.info("gap filling round %d/%d: %d drivable bins unvisited, coverage %.1f %%", r, rounds,
                      len(doc['unvisited_drivable']['rows']), history[-1]['coverage_drivable_pct'])
            plan = plan_manoeuvres(doc, params, seed=seed * 1000 + r)
            lap = _drive_lap(built, seed, params, plan, vehicle=vehicle, duration_s=duration_s, regen=regen,
                             progress=None, overlap=overlap, out_dir=Path(out_dir) / f"round_{r}",
                             plan_source=relative_path(fill_gaps, Path(out_dir) / f"round_{r}") if r == 1
                             else f"round {r - 1}",
                             accept_infeasible=accept_infeasible, surface=surface, soc_pct=soc_pct,
                             driver=people, driver_name=_driver_name(driver))
            rdir = stage / f"round_{r}"
            rdir.mkdir()
            lap_summary = _write_lap(rdir, lap, plots=plots)
            segments = manoeuvre_segments(lap["df"], lap_summary["gap_filling"]["log"])
            if segments is not None:  # the stretches that hold the manoeuvres: compact training data
                lap_summary["gap_filling"]["segments_samples"] = int(len(segments))
                common = {**lap["common"], "regen": str(bool(regen))}
                write_dataset(segments, rdir / SEGMENTS_FILE, {**common, "segments": "manoeuvre stretches"},
                              params)
                offset = int(stretches[-1][SEGMENT_COLUMN].max()) + 1 if stretches else 0
                stretches.append(segments.assign(**{SEGMENT_COLUMN: segments[SEGMENT_COLUMN] + offset}))
            write_json(rdir / "summary.json", lap_summary)
            paths.append(rdir / "dataset.parquet")
            final_paths.append(Path(out_dir) / f"round_{r}" / "dataset.parquet")
            doc = coverage(paths, rdir / "coverage", vehicle=params, pedal_bin_pct=widths["pedal_pct"],
                           omega_bin_radps=widths["omega_radps"], torque_bin_nm=widths["torque_nm"],
                           min_dwell_samples=doc["min_dwell_samples"], figures=False)
            # its dataset paths as seen from where the folder will be (not the staging folder)
            for d, final in zip(doc["datasets"], final_paths):
                d["path"] = relative_path(final, Path(out_dir) / f"round_{r}" / "coverage")
            write_json(rdir / "coverage" / "coverage.json", doc)
            entry = _round_entry(r, doc)
            gf = lap_summary["gap_filling"]
            entry.update({k: gf[k] for k in ("events_planned", "events_placed", "events_done", "events_failed",
                                             "events_skipped", "by_kind")},
                         duration_s=lap_summary["duration_s"], tracking_rmse_mps=lap_summary["tracking_rmse_mps"],
                         added_lap_time_s=None if base_s is None else round(lap_summary["duration_s"] - base_s, 1),
                         dataset=f"round_{r}/dataset.parquet",
                         segments=f"round_{r}/{SEGMENTS_FILE}" if segments is not None else None)
            history.append(entry)
        from evtorque.pipeline.coverage.plots import coverage_rounds_figure

        figure = coverage_rounds_figure(history, stage / "coverage_rounds.png", target_pct=target_pct)
        segments_hash = None
        if stretches:  # all rounds' stretches in one file: the training data the rounds add
            import pandas as pd

            segments_hash = write_dataset(pd.concat(stretches, ignore_index=True), stage / SEGMENTS_FILE, {
                **common, "segments": f"manoeuvre stretches of rounds 1-{len(history) - 1}"}, params)
        summary = {"scenario": built.scenario.name, "seed": int(seed),
                   "vehicle": str(DEFAULT_VEHICLE if vehicle is None else vehicle),
                   "regen": bool(regen), "segments": SEGMENTS_FILE if stretches else None,
                   "segments_hash": segments_hash,
                   "from": relative_path(fill_gaps, out_dir), "rounds_requested": rounds, "target_pct": target_pct,
                   "rounds_done": len(history) - 1, "rounds": history,
                   "target_reached": None if target_pct is None else history[-1]["coverage_drivable_pct"] >= target_pct,
                   "datasets": [e["dataset"] for e in history[1:]], "figures": [figure.name],
                   "wall_s": round(time.perf_counter() - wall0, 3)}
        write_json(stage / "summary.json", summary)
    return summary


def _dataset_path(path: str, coverage_json: Path) -> Path:
    p = Path(path)
    p = p if p.is_absolute() else coverage_json.parent / p
    if not p.is_file():
        raise InputError(f"{coverage_json}: dataset {path} of the coverage is not there; expected the "
                         "datasets the coverage was made of")
    return p


def _base_lap_s(paths, scenario_name: str, seed: int) -> float | None:
    """Duration of the datasets' own lap of this scenario and seed (the lap without manoeuvres)."""
    from evtorque.pipeline.outputs import read_metadata

    for p in paths:
        meta = read_metadata(p)
        if meta.get("source") == scenario_name and meta.get("seed") == str(int(seed)) \
                and meta.get("gap_plan") in (None, "null"):
            import pyarrow.parquet as pq

            n = pq.ParquetFile(p).metadata.num_rows
            return round(n * float(meta.get("sample_time_s", 0.1)), 1)
    return None


def _round_entry(r: int, doc: dict) -> dict:
    dr = doc["driver_reach"]
    return {"round": r, "coverage_pct": doc["coverage_pct"],
            "coverage_drivable_pct": dr["coverage_drivable_pct"],
            "coverage_2d_pct": doc["coverage_2d"]["pedal_pct-omega_radps"]["coverage_pct"],
            "needs_road_bins": dr["needs_road_bins"], "unvisited_drivable_bins": len(doc["unvisited_drivable"]["rows"])}


def cycle(name_or_path: str, out_dir: str | Path, *, vehicle: str | Path | None = None, seed: int | None = None,
          regen: bool = False, plots: bool = False, accept_infeasible: bool = False, overwrite: bool = False,
          soc_pct: float | None = None, driver: str | Path | None = None, **csv_options) -> dict:
    """Drive a drive cycle with the driver + BEV and write dataset.parquet and summary.json.

    soc_pct: the state of charge it starts at, % (default ``LAP_SOC_PCT``, at most where the car's
    charge ends).

    Checked against physics and written as `generate` is (accept_infeasible, overwrite). `seed`
    (default 0) is the Artemis-style generator's; a CSV cycle refuses one (it would change nothing).
    """
    from evtorque.pipeline.cycles import resolve_cycle

    wall0 = time.perf_counter()
    if seed is not None:
        check_seed(seed)
    soc_pct = check_soc(soc_pct)
    inputs = _input_paths(None if str(name_or_path) in CYCLE_NAMES else name_or_path, vehicle)
    check_output_dir(out_dir, "dataset", overwrite=overwrite, inputs=inputs)
    trace = resolve_cycle(name_or_path, seed=seed, **csv_options)
    seed = 0 if seed is None else seed
    params = _vehicle(vehicle)
    people = load_driver_params(driver)
    _log.info("cycle %s: %d samples through the driver and %s", trace.name, len(trace.t_s), params.name)
    if soc_pct is None:
        soc_pct = min(LAP_SOC_PCT, params.battery_full_soc_pct)
    df = dataset_from_cycle(trace, params, regen=regen, initial_soc_pct=soc_pct, driver=people)
    _log.debug("cycle %s: driven in %.2f s (regen %s)", trace.name, time.perf_counter() - wall0, regen)
    summary = dataset_summary(df)
    bev_m = df["distance_m"].to_numpy(dtype=float)
    summary["physics"] = enforce(physics_check(
        df, target_distance_m=trace.distance_m,
        place=lambda k: f"{bev_m[min(k, len(bev_m) - 1)] / 1000:.2f} km into the cycle", vehicle=params),
        accept_infeasible=accept_infeasible, what=f"cycle {trace.name}")
    summary["realism"] = _realism(df)
    from evtorque.pipeline.scenario.surface import DRY_PLAN

    summary["surface"] = surface_summary(df, None, dataclasses.replace(DRY_PLAN, source="cycle"))
    summary.update(traffic_light_stops=0, teleports=0, collisions=0, cycle=trace.name, seed=int(seed),
                   **_vehicle_keys(vehicle, params, out_dir), regen=bool(regen), initial_soc_pct=soc_pct,
                   driver=_driver_name(driver), cycle_metadata=trace.metadata)
    with staged_output(out_dir, "dataset", overwrite=overwrite, inputs=inputs) as stage:
        summary["dataset_hash"] = write_dataset(df, stage / "dataset.parquet", {
            "source": trace.name, "seed": str(int(seed)), "sample_time_s": str(trace.sample_time_s),
            "cycle": json.dumps(trace.metadata, sort_keys=True, default=str), "scenario": "null",
            "regen": str(bool(regen))}, params)
        if plots:
            from evtorque.pipeline.report.figures import dataset_figures

            summary["figures"] = dataset_figures(df, stage, title=trace.name)
        summary["wall_s"] = round(time.perf_counter() - wall0, 3)
        write_json(stage / "summary.json", summary)
    return summary
