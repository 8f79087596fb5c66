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

from pipeline.cycles import CYCLE_NAMES
from pipeline.errors import InputError
from pipeline.jobs.generate import cycle, generate
from pipeline.outputs import replacing_output, write_json
from pipeline.scenario.model import DEFAULT_SCENARIO

_log = logging.getLogger(__name__)

HELD_OUT_CYCLES = ("artemis-motorway150",)  # evaluated, not used for validation
# Gap-filling rounds of the main job: three take the lap's 46.7 % of the drivable bins to 77.9 %
# (rwd_loop seed 0); the training data (lap + manoeuvre stretches) double, and the training's
# cost caps (batch_rows, window_samples in pipeline.jobs.identify.DEFAULT_OPTIONS) keep it near
# the lap's own.
FILL_ROUNDS = 3


def run_main_job(out_dir: str | Path, *, scenario: str | Path = DEFAULT_SCENARIO, seed: int = 0,
                 cycles=CYCLE_NAMES, duration_s: float | None = None, train_options: dict | None = None,
                 fill_rounds: int = FILL_ROUNDS, overwrite: bool = False) -> dict:
    """Run every stage into `out_dir`; returns the run summary (also written to run.json).

    ``fill_rounds``: rounds of gap filling whose manoeuvre stretches join the training data (0:
    train on the lap alone). Each stage is logged as it starts (INFO, this module's logger).
    `out_dir` is new, empty or an earlier run (replaced as a whole; on failure it is put back);
    any other folder only with `overwrite` (`pipeline.outputs.replacing_output`).
    """
    from pipeline.jobs.generate import MAX_ROUNDS

    if isinstance(fill_rounds, bool) or not isinstance(fill_rounds, int) or not 0 <= fill_rounds <= MAX_ROUNDS:
        raise InputError(f"fill_rounds: got {fill_rounds!r}; expected a whole number of rounds, 0..{MAX_ROUNDS}")
    with replacing_output(out_dir, "run", overwrite=overwrite) as out:
        return _run_stages(out, scenario=scenario, seed=seed, cycles=cycles, duration_s=duration_s,
                           train_options=train_options, fill_rounds=fill_rounds)


def _run_stages(out: Path, *, scenario, seed, cycles, duration_s, train_options, fill_rounds) -> dict:
    wall0 = time.perf_counter()
    say = _log.info
    say("SUMO lap -> driver + BEV dataset")
    lap = generate(scenario, seed, out / "lap", duration_s=duration_s, plots=True)
    cycle_summaries = {}
    for name in cycles:
        say(f"cycle {name}")
        cycle_summaries[name] = cycle(name, out / "cycles" / name, plots=name == "artemis-motorway130")
    say("coverage: lap against the motorway cycle")
    from pipeline.coverage.analysis import coverage

    compare = [out / "lap" / "dataset.parquet"] + [out / "cycles" / n / "dataset.parquet" for n in cycles
                                                   if n == "artemis-motorway130"]
    cov = coverage(compare, out / "coverage")
    train_paths = [out / "lap" / "dataset.parquet"]
    fill = None
    if fill_rounds:
        say(f"gap filling: coverage of the lap, then up to {fill_rounds} rounds of manoeuvres")
        from pipeline.jobs.generate import generate_rounds

        coverage(train_paths, out / "coverage_lap")
        fill = generate_rounds(scenario, seed, out / "gapfill", out / "coverage_lap" / "coverage.json",
                               rounds=fill_rounds, duration_s=duration_s)
        # the filled laps' stretches around their manoeuvres (the rest is the lap again)
        train_paths += [out / "gapfill" / fill["segments"]] if fill["segments"] else []
        train_cov = coverage([out / "lap" / "dataset.parquet"]
                             + [out / "gapfill" / e["dataset"] for e in fill["rounds"][1:]], out / "coverage_train")
    say("identification: linear ARX and NARX")
    from pipeline.jobs.identify import train

    # motorway150 runs into the top-speed limiter, which the lap reaches only briefly: it tests
    # extrapolation and is reported, but does not choose the weights (it picked worse ones)
    val = [out / "cycles" / name / "dataset.parquet" for name in cycles if name not in HELD_OUT_CYCLES]
    test = [out / "cycles" / name / "dataset.parquet" for name in cycles if name in HELD_OUT_CYCLES]
    metrics = train(train_paths, val or test, out / "model", test_paths=test if val else (),
                    **(train_options or {}))
    say("FMU: the NARX as an FMI 2.0 co-simulation unit")
    from ident.fmu import find_compiler
    from pipeline.jobs.identify import FMU_FILE, export

    # without a C compiler the unit still carries its sources (and run.json says so)
    fmu = export(out / "model", "fmu", out / "model" / FMU_FILE, source_only=find_compiler() is None)
    say("report")
    from pipeline.report.html import build_report

    report = build_report(out)
    summary = {
        "out_dir": str(out),
        "report": str(report),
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
        "fmu": {k: fmu[k] for k in ("guid", "fmi_version", "platforms", "source_only")} | {"path": fmu["files"][0]},
        "wall_s": round(time.perf_counter() - wall0, 3),
    }
    write_json(out / "run.json", summary)
    return summary
