"""`evtorque run`: the main job on the built-in defaults, end to end.

Default lap (rwd_loop, seed 0) -> dataset; the four Artemis-style cycles -> datasets; coverage of
the lap against the motorway cycle; gap filling in rounds (coverage_lap/, gapfill/round_<k>/,
coverage_train/: the lap and its filled laps); linear ARX and NARX trained on the lap plus the
filled laps' manoeuvre stretches and validated on the cycles (motorway150 held out); the NARX as an FMI 2.0 co-simulation
FMU, model/narx.fmu (sources only if the machine has no C compiler); report.html and a run.json
with the headline numbers.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path

from evtorque.pipeline.cycles import CYCLE_NAMES
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.generate import cycle, generate
from evtorque.pipeline.outputs import replacing_output, write_json
from evtorque.pipeline.scenario.model import DEFAULT_SCENARIO

_log = logging.getLogger(__name__)

HELD_OUT_CYCLES = ("artemis-motorway150",)  # evaluated, not used for validation
# Gap-filling rounds of the main job: three take the lap's 46.7 % of the drivable bins to 77.9 %
# (rwd_loop seed 0); the training data (lap + manoeuvre stretches) double, and the training's
# cost caps (batch_rows, window_samples in pipeline.jobs.identify.DEFAULT_OPTIONS) keep it near
# the lap's own.
FILL_ROUNDS = 3


HOLDOUT_EVERY = 4  # without holdout_logs, every fourth log (in name order) is held out


def run_main_job(out_dir: str | Path, *, scenario: str | Path = DEFAULT_SCENARIO, seed: int = 0,
                 cycles=CYCLE_NAMES, duration_s: float | None = None, train_options: dict | None = None,
                 fill_rounds: int = FILL_ROUNDS, vehicle: str | Path | None = None, regen: bool = False,
                 logs=(), holdout_logs=None, dyno: bool = False, driver: str | Path | None = None,
                 soc_pct: float | None = None, overwrite: bool = False) -> dict:
    """Run every stage into `out_dir`; returns the run summary (also written to run.json).

    ``fill_rounds``: rounds of gap filling whose manoeuvre stretches join the training data (0:
    train on the lap alone). ``vehicle``: NAME in vehicle/params or a TOML file (default the
    paper's car); ``regen``: regenerative braking (a one-pedal car such as the calibrated i3
    needs it). ``logs``: the car's measured logs, ``holdout_logs``: those to hold out (default
    every fourth of ``logs`` in name order); ``dyno``: the simulated training data's dynamometer
    runs (`pipeline.jobs.dyno`, in dyno/) join the training data, so that the models learn the
    torque from the pedal and not from the acceleration (what carries them over to the real
    car); ``driver``: the BEV's driver of the lap, the cycles and the rounds (a name in
    vehicle/drivers or a TOML file; default DriverParams()), ``soc_pct`` the state of charge they
    start at (default: generate's and cycle's); see the module's description. Each
    stage is logged as it starts (INFO, this module's logger).
    `out_dir` is new, empty or an earlier run (replaced as a whole; on failure it is put back);
    any other folder only with `overwrite` (`pipeline.outputs.replacing_output`).
    """
    from evtorque.pipeline.jobs.generate import MAX_ROUNDS

    if isinstance(fill_rounds, bool) or not isinstance(fill_rounds, int) or not 0 <= fill_rounds <= MAX_ROUNDS:
        raise InputError(f"fill_rounds: got {fill_rounds!r}; expected a whole number of rounds, 0..{MAX_ROUNDS}")
    if holdout_logs and not logs:
        raise InputError("holdout_logs: given without logs; expected --holdout with --logs")
    from evtorque.pipeline.jobs.identify import check_train_options

    check_train_options(dict(train_options or {}))  # before the long work, not after a lap
    with replacing_output(out_dir, "run", overwrite=overwrite) as out:
        return _run_stages(out, scenario=scenario, seed=seed, cycles=cycles, duration_s=duration_s,
                           train_options=train_options, fill_rounds=fill_rounds, vehicle=vehicle, regen=regen,
                           logs=list(logs or ()), holdout_logs=holdout_logs, dyno=bool(dyno), driver=driver,
                           soc_pct=soc_pct)


def _split_logs(out: Path, vehicle, logs, holdout_logs) -> tuple[list[Path], list[Path]]:
    """(training logs, held-out logs) as dataset files; logger exports are imported into logs/."""
    from evtorque.pipeline.dataset.io import dataset_paths
    from evtorque.pipeline.logs.importer import import_logs, is_log_name

    exports = [item for item in logs if is_log_name(Path(item).name)]
    datasets = [item for item in logs if item not in exports]
    paths = dataset_paths(datasets, what="logs (datasets of evtorque log import)") if datasets else []
    if exports:
        if vehicle is None:
            raise InputError(f"{exports[0]}: a logger export needs its car; expected --vehicle NAME|FILE with --logs")
        summary = import_logs(exports, vehicle, out / "logs")
        paths += [out / "logs" / r["name"] / "dataset.parquet" for r in summary["logs"]]
    paths = sorted(dict.fromkeys(paths), key=lambda p: str(p))
    if holdout_logs:
        held = set(p.resolve() for p in dataset_paths(holdout_logs, what="held-out logs (--holdout)"))
        unknown = held - {p.resolve() for p in paths}
        if unknown:
            raise InputError(f"{sorted(unknown)[0]}: a held-out log that is not among --logs; expected a part of them")
    else:
        held = {p.resolve() for i, p in enumerate(paths) if i % HOLDOUT_EVERY == HOLDOUT_EVERY - 1}
    train = [p for p in paths if p.resolve() not in held]
    test = [p for p in paths if p.resolve() in held]
    if not train:
        raise InputError("logs: every log is held out; expected some to train on")
    return train, test


def _logs_summary(metrics: dict, model_dir: Path, log_train, log_test) -> dict:
    """Which logs trained, which were held out, and the NARX's free run on each held-out one."""
    import statistics

    held = {str(Path(p).resolve()) for p in log_test}
    names = [d["name"] for d in metrics.get("datasets", [])
             if d.get("role") == "test" and str((model_dir / d["path"]).resolve()) in held]
    narx = metrics.get("narx") or {}
    per_log = {n: {k: narx[n].get(k) for k in ("fit_sim_pct", "pearson_r", "max_abs_err_nm", "envelope_exceeded")}
               for n in names if n in narx}
    fits = [m["fit_sim_pct"] for m in per_log.values() if m["fit_sim_pct"] is not None]
    rs = [m["pearson_r"] for m in per_log.values() if m["pearson_r"] is not None]
    return {"trained_on": [str(p) for p in log_train], "held_out": [str(p) for p in log_test],
            "held_out_narx": per_log,
            "held_out_median_fit_pct": statistics.median(fits) if fits else None,
            "held_out_median_pearson_r": statistics.median(rs) if rs else None,
            "held_out_envelope_exceeded": sorted(n for n, m in per_log.items() if m["envelope_exceeded"]),
            # how the models read the motor speed (train's omega_from_speed: on by default where the logs derive it)
            "omega_from_speed": metrics.get("omega_from_speed")}


def _run_stages(out: Path, *, scenario, seed, cycles, duration_s, train_options, fill_rounds, vehicle, regen, logs,
                holdout_logs, dyno=False, driver=None, soc_pct=None) -> dict:
    wall0 = time.perf_counter()
    say = _log.info
    car = {"vehicle": vehicle, "regen": regen, "driver": driver, "soc_pct": soc_pct}
    log_train, log_test = _split_logs(out, vehicle, logs, holdout_logs) if logs else ([], [])
    say("SUMO lap -> driver + BEV dataset")
    lap = generate(scenario, seed, out / "lap", duration_s=duration_s, plots=True, **car)
    cycle_summaries = {}
    for name in cycles:
        say(f"cycle {name}")
        cycle_summaries[name] = cycle(name, out / "cycles" / name, plots=name == "artemis-motorway130", **car)
    say("coverage: lap against the motorway cycle")
    from evtorque.pipeline.coverage.analysis import coverage

    reference = {"vehicle": vehicle}
    compare = [out / "lap" / "dataset.parquet"] + [out / "cycles" / n / "dataset.parquet" for n in cycles
                                                   if n == "artemis-motorway130"]
    cov = coverage(compare, out / "coverage", **reference)
    # with logs the models learn from them and the lap only lends its filled stretches
    train_paths = list(log_train) if log_train else [out / "lap" / "dataset.parquet"]
    fill = None
    if log_train:
        say(f"coverage of {len(log_train)} logs against the car ({len(log_test)} held out)")
        coverage(log_train, out / "coverage_logs", **reference)
    if fill_rounds:
        from evtorque.pipeline.jobs.generate import generate_rounds

        if log_train:
            say(f"gap filling: up to {fill_rounds} rounds of manoeuvres for what the logs missed")
            gaps = out / "coverage_logs" / "coverage.json"
        else:
            say(f"gap filling: coverage of the lap, then up to {fill_rounds} rounds of manoeuvres")
            coverage(train_paths, out / "coverage_lap", **reference)
            gaps = out / "coverage_lap" / "coverage.json"
        fill = generate_rounds(scenario, seed, out / "gapfill", gaps, rounds=fill_rounds, duration_s=duration_s,
                               **car)
        # the filled laps' stretches around their manoeuvres (the rest is the lap again)
        train_paths += [out / "gapfill" / fill["segments"]] if fill["segments"] else []
        train_cov = coverage(list(log_train or [out / "lap" / "dataset.parquet"])
                             + [out / "gapfill" / e["dataset"] for e in fill["rounds"][1:]], out / "coverage_train",
                             **reference)
    dyno_runs = None
    if dyno:
        from evtorque.pipeline.jobs.dyno import dyno as dyno_job
        from evtorque.vehicle.parameters import DEFAULT_VEHICLE

        simulated = [p for p in train_paths if p not in log_train]
        if simulated:
            say(f"dynamometer runs of {len(simulated)} simulated training datasets")
            dyno_runs = dyno_job(simulated, DEFAULT_VEHICLE if vehicle is None else vehicle, out / "dyno")
            train_paths += [out / "dyno" / r["dataset"] for r in dyno_runs["runs"]]
    say("identification: linear ARX and NARX")
    from evtorque.pipeline.jobs.identify import train

    # motorway150 runs into the top-speed limiter, which the lap reaches only briefly: it tests
    # extrapolation and is reported, but does not choose the weights (it picked worse ones)
    val = [out / "cycles" / name / "dataset.parquet" for name in cycles if name not in HELD_OUT_CYCLES]
    test = [out / "cycles" / name / "dataset.parquet" for name in cycles if name in HELD_OUT_CYCLES]
    if not val:
        val, test = test, []
    metrics = train(train_paths, val, out / "model", test_paths=test + list(log_test), **(train_options or {}))
    say("FMU: the NARX as an FMI 2.0 co-simulation unit")
    from evtorque.ident.fmu import find_compiler
    from evtorque.pipeline.jobs.identify import FMU_FILE, export

    # without a C compiler the unit still carries its sources (and run.json says so)
    fmu = export(out / "model", "fmu", out / "model" / FMU_FILE, source_only=find_compiler() is None)
    summary = {
        "out_dir": str(out),
        "report": str(out / "report.html"),
        "coverage_pct": cov["coverage_pct"],
        "training_coverage": None if fill is None else {
            "coverage_pct": train_cov["coverage_pct"],
            "coverage_drivable_pct": train_cov["driver_reach"]["coverage_drivable_pct"],
            "coverage_2d_pct": train_cov["coverage_2d"]["pedal_pct-omega_radps"]["coverage_pct"],
            "needs_road_bins": train_cov["driver_reach"]["needs_road_bins"],
            "lap_only": {"coverage_pct": fill["rounds"][0]["coverage_pct"],
                         "coverage_drivable_pct": fill["rounds"][0]["coverage_drivable_pct"],
                         "coverage_2d_pct": fill["rounds"][0]["coverage_2d_pct"]},
            "rounds": [{k: e.get(k) for k in ("round", "coverage_drivable_pct", "coverage_2d_pct", "events_done",
                                              "events_failed", "added_lap_time_s")} for e in fill["rounds"][1:]]},
        "lap": {k: lap[k] for k in ("samples", "duration_s", "distance_m", "pedal_max_pct", "torque_max_nm",
                                    "omega_max_radps", "tracking_rmse_mps", "traffic_light_stops")},
        "cycles": {n: {k: s[k] for k in ("samples", "pedal_max_pct", "torque_max_nm")}
                   for n, s in cycle_summaries.items()},
        "metrics": {model: metrics.get(model) for model in ("linear", "narx")},
        "train_wall_s": metrics.get("train_wall_s"),
        "vehicle": lap.get("vehicle"),
        "dyno": None if dyno_runs is None else {"runs": dyno_runs["dyno_runs"],
                                                "rows": sum(r["rows"] for r in dyno_runs["runs"])},
        "logs": None if not logs else _logs_summary(metrics, out / "model", log_train, log_test),
        "fmu": {k: fmu[k] for k in ("guid", "fmi_version", "platforms", "source_only")} | {"path": fmu["files"][0]},
        "wall_s": round(time.perf_counter() - wall0, 3),  # without the report's few seconds
    }
    write_json(out / "run.json", summary)
    say("report")
    from evtorque.pipeline.report.html import build_report

    build_report(out)  # after run.json: the page links every file of the run, this one too
    return summary
