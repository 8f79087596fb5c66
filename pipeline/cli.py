"""The `evtorque` command line: parses arguments and calls library functions.

Only this module prints, exits and configures logging (`pipeline.console`): results on stdout,
progress and messages on stderr, --quiet (warnings and errors) and --verbose (debug) before the
command. Bad input (InputError and the packages'
own ValueError subclasses, and argparse's own complaints) ends with one line on stderr and exit
status 2; a simulation that ran but failed (SimulationError, a failed physics check) with one
line and exit status 1. Ctrl-C and SIGTERM unwind the command (its staged outputs removed, an
earlier output put back) and exit 130 and 143.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import os
import signal
import sys
import threading
from pathlib import Path

from evtorque.pipeline.errors import InputError, SimulationError, Terminated


_log = logging.getLogger(__name__)


def _note(text: str) -> None:
    """A note on stderr (`evtorque: note: ...`); --quiet leaves it out."""
    _log.info("note: %s", text)


class _OneLineParser(argparse.ArgumentParser):
    """argparse's errors as one line (no usage block): what was wrong and where --help is.

    Every option and argument that takes text refuses an empty one: as a path '' is the current
    folder (`evaluate --data ''` read the 41 datasets below it for 68 s), as a name it stood for the
    default (`--vehicle ''` drove leaf_2011), and `--out ''` of batch or realism was no option at all.
    """

    def error(self, message: str):
        self.exit(2, f"evtorque: error: {message} (see: {self.prog} --help)\n")

    def add_argument(self, *args, **kwargs):
        if kwargs.get("type") is None and kwargs.get("action") in (None, "store", "append") \
                and "choices" not in kwargs:
            kwargs["type"] = _text
        return super().add_argument(*args, **kwargs)


def _text(value: str) -> str:
    """An argument's text, not empty (argparse names the option in its message)."""
    if not value.strip():
        raise argparse.ArgumentTypeError(f"{value!r} is empty; expected a name or a path ('.' is the current "
                                         "folder)")
    return value


# ---- commands -------------------------------------------------------------------------------
def cmd_scenario(args) -> int:
    from evtorque.pipeline.scenario import model as sc

    if args.action == "list":
        for name in sc.list_scenarios():
            print(f"{name}\t{sc.load_scenario(sc.SCENARIO_ROOT / name).config.get('description', '')}")
        return 0
    if args.action == "build":
        built = sc.build_scenario(sc.resolve_scenario(args.target), force=args.force)
        info = built.route_info()
        print(f"built {built.net_path}")
        print(f"lap {info['length_m'] / 1000:.1f} km, {len(info['edges'])} route edges, "
              f"{info['signals_on_route']} signals on the route, max grade {info['max_abs_grade_pct']:.1f} %")
        return 0
    if args.action == "new":
        from evtorque.pipeline.scenario.procedural import (PROFILE_DESCRIPTIONS, LoopParams, profile_params,
                                                  write_loop_scenario)

        fields = {k: v for k, v in vars(args).items() if k in LoopParams.__dataclass_fields__ and v is not None}
        params = profile_params(args.profile, **fields)
        plan = None
        if args.fill_gaps:
            from evtorque.pipeline.coverage.gapfill import load_coverage_doc, plan_manoeuvres, scenario_adjustments
            from evtorque.vehicle.parameters import load_vehicle_params

            doc = load_coverage_doc(args.fill_gaps)
            car = load_vehicle_params(doc["vehicle"])
            plan = plan_manoeuvres(doc, car, seed=params.seed)
            params = profile_params(args.profile, **{**scenario_adjustments(doc, params, car), **fields})
        description = PROFILE_DESCRIPTIONS[args.profile].format(seed=params.seed)
        surface = _surface_plan(args.surface)
        inputs = [p for p in (args.fill_gaps, surface.source if args.surface and Path(surface.source).is_file()
                              else None) if p]
        out = write_loop_scenario(Path(args.target), params, gap_plan=plan, description=description,
                                  overwrite=args.overwrite, inputs=inputs, surface=surface)
        built = sc.build_scenario(sc.load_scenario(out))
        info = built.route_info()
        print(f"wrote scenario {out} (seed {params.seed}): lap {info['length_m'] / 1000:.1f} km, "
              f"{info['signals_on_route']} signals on the route")
        return 0
    if args.action == "import":
        from evtorque.pipeline.scenario.osm.importer import import_osm

        result = import_osm(args.osm, args.via, args.target, heightmap=args.heightmap, flat=args.flat,
                            density=args.density, path=args.path, snap_max_m=args.snap_max_m,
                            seed=args.seed, overwrite=args.overwrite, max_grade_pct=args.max_grade_pct,
                            surface=_surface_plan(args.surface))
        print(f"wrote scenario {args.target}: lap {result['route_length_m'] / 1000:.1f} km through "
              f"{len(result['waypoints'])} waypoints, {result['signals_on_route']} signals on the route, "
              f"elevation {result['elevation_min_m']:.0f}-{result['elevation_max_m']:.0f} m "
              f"({result['elevation_source']})")
        cleaning = result.get("elevation_cleaning")
        if cleaning:
            print(f"  elevation cleaned: {cleaning['summary']}")
        return 0
    raise InputError(f"scenario: unknown action {args.action!r}")


def _surface_plan(text):
    from evtorque.pipeline.scenario.surface import DRY_PLAN, surface_option

    return DRY_PLAN if text is None else surface_option(text)


def cmd_generate(args) -> int:
    from evtorque.pipeline.jobs.generate import check_generate_args, generate

    if args.rounds is not None or args.target_pct is not None:
        summary = generate(args.scenario, args.seed, args.out, vehicle=args.vehicle, duration_s=args.duration_s,
                           regen=args.regen, plots=args.plots, fill_gaps=args.fill_gaps, rounds=args.rounds,
                           target_pct=args.target_pct, soc_pct=args.soc, driver=args.driver,
                           accept_infeasible=args.accept_infeasible, overwrite=args.overwrite, surface=args.surface)
        print(f"wrote {Path(args.out) / 'summary.json'}")
        for e in summary["rounds"]:
            done = "" if e["round"] == 0 else (f"; manoeuvres {e['events_done']} done, {e['events_failed']} failed, "
                                               f"{e['events_skipped']} skipped")
            print(f"  round {e['round']}: drivable bins {e['coverage_drivable_pct']:.1f} %, 3-D {e['coverage_pct']:.1f} %, "
                  f"S_D-omega {e['coverage_2d_pct']:.1f} %{done}")
        return 0
    check_generate_args(args.scenario, args.seed, args.out, duration_s=args.duration_s, fill_gaps=args.fill_gaps,
                        vehicle=args.vehicle, overwrite=args.overwrite, surface=args.surface,
                        soc_pct=args.soc, driver=args.driver)  # before the build
    summary = generate(args.scenario, args.seed, args.out, vehicle=args.vehicle, duration_s=args.duration_s,
                       regen=args.regen, plots=args.plots, fill_gaps=args.fill_gaps, soc_pct=args.soc,
                       driver=args.driver,
                       accept_infeasible=args.accept_infeasible, overwrite=args.overwrite, surface=args.surface)
    _print_physics(summary["physics"])
    road = summary["surface"]
    print(f"  surface: {road['lap']} ({road['source']}), traction control {road['tcs_active_s']:.0f} s "
          f"({road['tcs_active_share_pct']:.2f} % of the lap, {road['tcs_episodes']} episodes), "
          f"wheel slip |max| {road['wheel_slip_abs_max_pct']:.2f} %")
    _print_summary(Path(args.out), summary, ("samples", "duration_s", "distance_m", "elevation_min_m",
                                             "elevation_max_m", "pedal_max_pct", "torque_max_nm",
                                             "omega_max_radps", "tracking_rmse_mps",
                                             "traffic_light_stops", "wall_s"))
    return 0


def cmd_cycle(args) -> int:
    from evtorque.pipeline.jobs.generate import cycle

    csv = {k: v for k, v in (("time_column", args.time_column), ("speed_column", args.speed_column),
                             ("unit", args.unit), ("grade_column", args.grade_column)) if v is not None}
    summary = cycle(args.cycle, args.out, vehicle=args.vehicle, seed=args.seed, regen=args.regen,
                    plots=args.plots, accept_infeasible=args.accept_infeasible, overwrite=args.overwrite,
                    soc_pct=args.soc, driver=args.driver, **csv)
    for note in (summary.get("cycle_metadata") or {}).get("notes", []):
        _note(note)
    _print_physics(summary["physics"])
    _print_summary(Path(args.out), summary, ("samples", "duration_s", "distance_m", "vx_max_mps",
                                             "pedal_max_pct", "torque_max_nm", "tracking_rmse_mps",
                                             "wall_s"))
    return 0


def cmd_coverage(args) -> int:
    from evtorque.pipeline.coverage.analysis import coverage

    result = coverage(args.data, args.out, vehicle=args.vehicle, pedal_bin_pct=args.pedal_bin_pct,
                      omega_bin_radps=args.omega_bin_radps, torque_bin_nm=args.torque_bin_nm,
                      min_dwell_samples=args.min_dwell_samples, overwrite=args.overwrite)
    out = Path(args.out)
    for d in result.get("datasets", []):
        if d.get("samples_dropped"):
            _note(f"{d['name']}: {d['samples_dropped']} rows with a NaN pedal_pct, omega_radps or "
                  f"torque_nm left out (first: row {d['first_dropped_row']})")
    print(f"wrote {out / 'coverage.json'}, {out / 'coverage.md'} and figures")
    print(f"  3-D coverage: {result['coverage_pct']:.1f} % of {result['reachable_bins']} reachable bins "
          f"({result['visited_bins']} visited); {result['gaps_total']} gaps")
    for gap in result["gaps"][:3]:
        print(f"  gap {gap['rank']}: {gap['size_bins']} bins; {gap['suggestion']}")
    for c in result.get("comparison") or []:
        print(f"  {c['a']} vs {c['b']}: only in first {c['only_a_bins']}, only in second "
              f"{c['only_b_bins']}, both {c['both_bins']} bins")
    return 0


def cmd_train(args) -> int:
    from evtorque.pipeline.jobs.identify import train

    options = {"inputs": args.inputs} if args.inputs else {}
    options.update(_given_hyperparameters(args))
    metrics = train(args.data, args.val or [], args.out, test_paths=args.test or [], seed=args.seed,
                    overwrite=args.overwrite, **options)
    for key in ("inputs_note", "torque_envelope_note"):
        if metrics.get(key):
            _note(metrics[key])
    _print_metrics(Path(args.out), metrics)
    return 0


# train's options besides --inputs and --seed: the keys of a batch file's train job (TRAIN_OPTIONS,
# pipeline.jobs.identify), spelled with - for _; name: (kind, help with the unit). kind "int+" takes
# one value or one per input channel / free-run stage; "int?" an integer or "none" (no limit).
TRAIN_HYPERPARAMETERS = {
    "output": ("str", "the modelled column (default torque_nm)"),
    "na": ("int", "past outputs in the regressors, samples (default 2)"),
    "nb": ("int+", "past inputs per input channel, samples: one value for all or one per channel "
                   "(default 8 3 3 3 for the default inputs)"),
    "nk": ("int+", "input delay per channel, samples: one value for all or one per channel (default 0)"),
    "units": ("int", "hidden sigmoid units of the network, count (default 15; the paper: 10)"),
    "restarts": ("int", "initialisations that get the one-step stage, count (default 5)"),
    "screen_iters": ("int", "one-step iterations every start gets before the best goes on, iterations "
                            "(default 25; 0: every start gets them all)"),
    "one_step_iters": ("int", "Levenberg-Marquardt iterations of the one-step stage, iterations (default 200)"),
    "batches": ("int", "interleaved row subsets of the one-step iterations, count (default 2)"),
    "batch_rows": ("int?", "most rows in one batch of the one-step stage, rows (default 20000; none: no limit)"),
    "horizons": ("int+", "window lengths of the free-run stages, samples (default 20 100; at 0.1 s: 2 s and 10 s)"),
    "free_run_iters": ("int+", "iterations of each free-run stage: one value for all or one per horizon, "
                               "iterations (default 60 120)"),
    "window_samples": ("int?", "most samples in the windows of one free-run stage, samples (default 40000; "
                               "none: every window)"),
    "check_every": ("int", "iterations between two checks of the validation free-run fit, iterations "
                           "(default 20)"),
    "patience": ("int", "checks without improvement before training stops, checks (default 5)"),
    "weight_decay": ("float", "L2 penalty on the hidden and output weights, 1 (normalised units; default 0)"),
    "init_draws": ("int", "random hidden layers tried for the initial weights, count (default 30)"),
    "n_threads": ("int", "torch threads while fitting, threads (default 2)"),
    "one_step_feedback": ("bool", "the one-step stage with past outputs as regressors (default off)"),
    "select_with_train": ("bool", "choose among restarts and checks by the validation and the training "
                                  "experiments' free-run fit (default on; off: validation alone)"),
    "figures": ("bool", "write the fit figures (default on)"),
    "tyre_limit": ("bool", "hold a road_friction model's output at the tyres' limit (default on)"),
    "hold_envelope": ("bool", "hold the output within the data's car's torque envelope, the network's own "
                              "output still checked against it (default on)"),
    "omega_from_speed": ("bool", "the models read the motor-speed input as the vehicle speed through the data's "
                                 "car's reduction, as a log without a motor-speed channel has it (simulated motor "
                                 "speed carries the tyre slip, and with it the moment), in training, evaluate and "
                                 "every export (default: on where a training log's motor speed is derived from "
                                 "its speed, else off)"),
}


def _int_or_none(text: str):
    if text.strip().lower() == "none":
        return None
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid value {text!r}: expected an integer or none") from None


def _train_hyperparameter_options(p) -> None:
    group = p.add_argument_group("hyperparameters (the keys of a batch file's train options; default: "
                                 "DEFAULT_OPTIONS of pipeline.jobs.identify)")
    for name, (kind, text) in TRAIN_HYPERPARAMETERS.items():
        flag = "--" + name.replace("_", "-")
        if kind == "bool":
            group.add_argument(flag, dest=name, action=argparse.BooleanOptionalAction, default=None, help=text)
        elif kind == "int+":
            group.add_argument(flag, dest=name, type=int, nargs="+", metavar="N", default=None, help=text)
        else:
            group.add_argument(flag, dest=name, default=None, help=text, metavar="N" if kind != "str" else "COLUMN",
                               type={"int": int, "int?": _int_or_none, "float": float, "str": str}[kind])


def _given_hyperparameters(args) -> dict:
    """The hyperparameters given on the command line, as train's keywords (a batch file's keys)."""
    out = {}
    for name, (kind, _) in TRAIN_HYPERPARAMETERS.items():
        value = getattr(args, name)
        if value is None:
            continue
        if kind == "int+" and name != "horizons" and len(value) == 1:
            value = value[0]  # one value for all channels / stages
        out[name] = value
    return out


def cmd_evaluate(args) -> int:
    from evtorque.pipeline.jobs.identify import evaluate

    metrics = evaluate(args.model, args.data, args.out, overwrite=args.overwrite)
    _print_metrics(Path(args.out), metrics)
    return 0


def cmd_export(args) -> int:
    from evtorque.pipeline.jobs.identify import export

    result = export(args.model, args.format, args.out, source_only=args.source_only, overwrite=args.overwrite,
                    **({} if args.prefix is None else {"prefix": args.prefix}))
    print(f"exported {args.format} -> {', '.join(result['files'])}")
    for key, value in result.items():
        if key != "files":
            print(f"  {key}: {json.dumps(value)}")
    if result.get("source_only"):
        print("  source-only FMU: no binaries; build sources/ into binaries/<platform>/"
              f"{result['model_identifier']}.so (or .dylib, .dll) with a C99 compiler (see README, FMU)")
    return 0


def cmd_run(args) -> int:
    from evtorque.pipeline.jobs.main import run_main_job
    from evtorque.pipeline.outputs import check_output_dir

    out = check_output_dir(args.out, "run", overwrite=args.overwrite)  # before the long work
    summary = run_main_job(out, **({} if args.fill_rounds is None else {"fill_rounds": args.fill_rounds}),
                           vehicle=args.vehicle, regen=args.regen, logs=args.logs or (), holdout_logs=args.holdout,
                           dyno=args.dyno, driver=args.driver, soc_pct=args.soc,
                           train_options=_given_hyperparameters(args) or None, overwrite=args.overwrite)
    lap = summary["lap"]
    print(f"main job -> {out} ({summary['wall_s']:.0f} s)")
    print(f"  lap dataset: {out / 'lap' / 'dataset.parquet'} ({lap['samples']} samples, "
          f"{lap['distance_m'] / 1000:.1f} km, pedal max {lap['pedal_max_pct']:.0f} %, "
          f"torque max {lap['torque_max_nm']:.0f} Nm, tracking RMSE {lap['tracking_rmse_mps']:.2f} m/s)")
    print(f"  cycles: {', '.join(str(out / 'cycles' / n) for n in summary['cycles'])}")
    print(f"  coverage: {out / 'coverage'} ({summary['coverage_pct']:.1f} % of the reachable bins)")
    tc = summary.get("training_coverage")
    if tc:
        print(f"  training data (lap + {len(tc['rounds'])} gap-filled laps): {tc['coverage_drivable_pct']:.1f} % of the "
              f"drivable bins, {tc['coverage_2d_pct']:.1f} % of the (S_D, omega) cells (lap alone "
              f"{tc['lap_only']['coverage_drivable_pct']:.1f} / {tc['lap_only']['coverage_2d_pct']:.1f} %)")
    logs = summary.get("logs")
    if logs:
        fit, r = logs["held_out_median_fit_pct"], logs["held_out_median_pearson_r"]
        print(f"  logs: trained on {len(logs['trained_on'])}, {len(logs['held_out'])} held out: NARX free-run fit median "
              f"{'n/a' if fit is None else f'{fit:.2f} %'}, r {'n/a' if r is None else f'{r:.4f}'}, "
              f"{len(logs['held_out_envelope_exceeded'])} left the car's torque envelope")
    print(f"  model: {out / 'model'}")
    fmu = summary["fmu"]
    print(f"  FMU: {fmu['path']} (FMI {fmu['fmi_version']} co-simulation, GUID {fmu['guid']}, "
          + (f"binaries {', '.join(fmu['platforms'])})" if fmu["platforms"] else "sources only: no C compiler)"))
    print(f"  report: {summary['report']}")
    _print_metrics(out / "model", summary["metrics"])
    print(f"  summary: {out / 'run.json'}")
    return 0


def cmd_batch(args) -> int:
    from evtorque.pipeline.batch.run import run_batch
    from evtorque.pipeline.batch.spec import load_batch

    batch = load_batch(args.batch)
    for note in batch.notes:
        _note(note)
    out = Path(args.out).resolve() if args.out else batch.out_dir
    manifest = run_batch(args.batch, workers=args.workers, scheduler=args.scheduler, out_dir=args.out,
                         progress=_BatchProgress())
    jobs = manifest["jobs"]
    counts: dict[str, int] = {}
    for record in jobs.values():
        counts[record["status"]] = counts.get(record["status"], 0) + 1
    print(f"batch {manifest['status']}: " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items())))
    print(f"  manifest: {out / 'manifest.json'}")
    if manifest["status"] != "done":
        for name in manifest.get("failed_jobs", []):
            print(f"evtorque: job {name} failed: {jobs[name].get('error')}", file=sys.stderr)
        return 1
    return 0


class _BatchProgress:
    """A batch's events as log records: a line per job that ends or starts again, and progress
    (jobs done, running, failed, the laps of running jobs) for the bar or the pipe's lines."""

    def __init__(self):
        self.laps: dict[str, float] = {}
        self.running: set[str] = set()
        self.failed = 0

    def __call__(self, event) -> None:
        if event.status == "worker-lost":  # on Dask: which worker, and what it was running
            _log.info("worker lost %s%s", event.worker, f": {event.job} runs again" if event.job else "")
        elif event.status == "running":
            self.running.add(event.job)
            if event.attempt and event.attempt > 1:
                _log.info("running again %s (start %s, on %s)", event.job, event.attempt, event.worker)
        elif event.status != "submitted":
            self.running.discard(event.job)
            self.laps.pop(event.job, None)
            self.failed += event.status == "failed"
            _log.info("%-20s %s%s", event.status, event.job, f": {event.error}" if event.error else "")
        if event.route_length_m and event.distance_m is not None:
            self.laps[event.job] = event.distance_m / event.route_length_m
        lap_text = ", ".join(f"{job} {100 * share:.0f} %" for job, share in sorted(self.laps.items()) if share < 1.0)
        _log.info("batch: %d/%d jobs done, %d running, %d failed%s", event.done, event.total, len(self.running),
                  self.failed, f"; {lap_text}"[:80] if lap_text else "",
                  extra={"progress": {"task": "batch", "done": event.done, "total": event.total, "unit": "job"}})


def cmd_realism(args) -> int:
    from evtorque.pipeline.realism.files import realism_job

    result = realism_job(args.files, args.out, against=args.against, overwrite=args.overwrite)
    if args.out:
        print(f"wrote {Path(args.out) / 'realism.json'} and {', '.join(result['figures'])}")
    against = result.get("against")
    for name, block in result["realism"].items():
        dyn = block["dynamics"]
        bins = ", ".join(f"{b} {'valid' if dyn[b]['valid'] else 'invalid'}" for b in ("urban", "rural", "motorway"))
        print(f"  {name}: RDE trip {'valid' if block['trip']['valid'] else 'invalid'}; dynamics {bins}; "
              f"steady {block['human']['steady_share_pct']} % of the moving time")
        if against:
            s, d = against["summary"][name], against["safd_distance"][name]
            outside = ", ".join(s["outside_range"]) or "none"
            print(f"    against {len(against['logs'])} logs: {s['within_range']} of {s['judged']} figures within their "
                  f"range (outside: {outside}), {s['within_iqr']} of {s['median_targets']} medians within the IQR; "
                  f"SAFD distance {d['all']} (logs' halves {against['noise_floor']['halves']['all']})")
    return 0


def _roles(args) -> tuple[dict, dict]:
    from evtorque.pipeline.logs.signals import parse_assignments

    return parse_assignments(args.column, "--column"), parse_assignments(args.unit, "--unit")


def cmd_log(args) -> int:
    from evtorque.pipeline.logs.importer import import_logs

    columns, units = _roles(args)
    summary = import_logs(args.files, args.vehicle, args.out, columns=columns, units=units, overwrite=args.overwrite)
    out = Path(args.out)
    print(f"wrote {out / 'logs.json'} and {summary['logs_imported']} datasets ({summary['kept_rows']} of "
          f"{summary['rows']} rows kept, {summary['wall_s']:.1f} s)")
    for log in summary["logs"]:
        for note in log["notes"]:
            _note(f"{log['name']}: {note}")
    return 0


def cmd_calibrate(args) -> int:
    from evtorque.pipeline.calibration.calibrate import calibrate

    columns, units = _roles(args)
    doc = calibrate(args.logs, args.vehicle, args.out, holdout=args.holdout or (), overwrite=args.overwrite,
                    columns=columns, units=units)
    out = Path(args.out)
    rl = doc["road_load"]
    print(f"wrote {out / doc['vehicle_file']}, {out / 'calibration.json'}, metrics.csv and "
          f"{', '.join(doc['figures'])} ({doc['wall_s']:.0f} s)")
    print(f"  road load: mass {rl['mass_kg']:.0f} +- {rl['mass_se_kg']:.0f} kg, C_rr {rl['rolling_resist_coef']:.4f} "
          f"+- {rl['rolling_resist_se']:.4f}, C_d A {rl['cda_m2']:.3f} +- {rl['cda_se_m2']:.3f} m2")
    f = doc["vcu"]["filters"]
    print(f"  VCU: pedal delay {f['delay_s']:g} s, anti-jerk {f['antijerk_s']:g} s, slow share {f['slow_share']:g} "
          f"(regenerating {f.get('slow_share_regen', f['slow_share']):g}; {f['slow_s']:g} s), "
          f"speed signal lag {f.get('speed_s', 0.0):g} s")
    _print_replay(doc["replay"])
    return 0


def cmd_replay(args) -> int:
    from evtorque.pipeline.calibration.replay import replay

    doc = replay(args.vehicle, args.data, args.out, overwrite=args.overwrite)
    print(f"wrote {Path(args.out) / 'metrics.json'} and {Path(args.out) / 'metrics.csv'}")
    _print_replay(doc)
    return 0


def _print_replay(result: dict) -> None:
    for name, m in result["logs"].items():
        p = m.get("battery_power") or {}
        power = "" if not p else f"; battery power fit {p['fit_pct']:.1f} %, r {p['pearson_r']:.3f}"
        print(f"  {m['role']:9s} {name:16s} torque fit {m['fit_pct']:6.2f} %  r {m['pearson_r']:.4f}  "
              f"max|err| {m['max_abs_err_nm']:6.1f} Nm{power}")
    for role, m in result["pooled"].items():
        print(f"  pooled {role}: {m['logs']} logs, median fit {m['median_fit_pct']:.2f} % (min {m['min_fit_pct']:.2f}), "
              f"median r {m['median_pearson_r']:.4f} (min {m['min_pearson_r']:.4f})")


def cmd_dyno(args) -> int:
    from evtorque.pipeline.jobs.dyno import dyno

    doc = dyno(args.data, args.vehicle, args.out, shift_s=args.shift_s, speed_scales=args.speed_scale,
               overwrite=args.overwrite)
    print(f"wrote {Path(args.out) / 'dyno.json'} and {doc['dyno_runs']} datasets ({doc['wall_s']:.1f} s)")
    return 0


def cmd_report(args) -> int:
    from evtorque.pipeline.report.html import build_report

    print(f"wrote {build_report(args.run_dir)}")
    return 0


def _print_metrics(out: Path, metrics: dict) -> None:
    print(f"wrote {out / 'metrics.json'} and {out / 'metrics.csv'}")
    for model in ("linear", "narx"):
        for name, m in (metrics.get(model) or {}).items():
            if isinstance(m, dict) and "fit_sim_pct" in m:
                f = {k: ("   n/a" if m.get(k) is None else f"{m[k]:6.2f}") for k in
                     ("fit_sim_pct", "fit_1step_pct", "max_abs_err_nm")}
                r = "n/a" if m.get("pearson_r") is None else f"{m['pearson_r']:.4f}"
                print(f"  {model:6s} {name:24s} fit_sim {f['fit_sim_pct']} %  fit_1step {f['fit_1step_pct']} %  "
                      f"max|err| {f['max_abs_err_nm']} Nm  r {r}{_envelope_mark(m)}{_beyond_mark(m)}")


def _envelope_mark(block: dict) -> str:
    """What a metrics line adds for a free run outside the car's torque envelope."""
    if not block.get("envelope_exceeded"):
        return ""
    excess = block.get("envelope_excess_max_nm")
    by = "diverged" if excess is None else f"up to {excess:.1f} Nm beyond it"
    return f"  OUTSIDE the car's torque envelope ({by}, {block.get('samples_outside_envelope')} samples)"


def _beyond_mark(block: dict) -> str:
    """What a metrics line adds where the inputs leave the training data's range."""
    channels = block.get("beyond_training")
    if not channels:
        return ""
    from evtorque.ident.metrics import beyond_text  # the CLI imports the model code where it reports on it

    what = ", ".join(beyond_text(name, c) for name, c in channels.items())
    return f"  BEYOND the training data ({what}; {block.get('samples_beyond_training')} samples)"


def _print_physics(check: dict) -> None:
    ratio = check["distance_ratio"]
    print(f"  physics check: {'passed' if check['ok'] else 'FAILED, accepted (--accept-infeasible)'}: "
          f"tracking RMSE {check['tracking_rmse_mps']:.2f} m/s, longest {check['limits']['behind_speed_mps']:g} m/s "
          f"behind {check['behind_longest_s']:.1f} s, distance {'n/a' if ratio is None else f'{100 * ratio:.2f} %'} "
          "of the target's")
    for line in check["failures"]:
        _log.warning("physics check: %s", line)


def _print_summary(out: Path, summary: dict, keys) -> None:
    for child in sorted(out.iterdir()):
        if not child.name.startswith("."):
            print(f"  wrote {child}")
    for key in keys:
        print(f"  {key}: {json.dumps(summary[key])}")


# ---- parser ---------------------------------------------------------------------------------
# older option spellings: read as today's, with a note (one spelling scheme: the library's and the
# batch file's keys with their units, "-" for "_")
DEPRECATED_OPTIONS = {"--duration": "--duration-s", "--pedal-bin": "--pedal-bin-pct",
                      "--omega-bin": "--omega-bin-radps", "--torque-bin": "--torque-bin-nm",
                      "--min-dwell": "--min-dwell-samples"}
_DATASETS_HELP = ("dataset.parquet files, folders of them (a generate or cycle output, a batch folder or "
                  "its datasets/, a partition) or quoted globs")


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("evtorque")
    except PackageNotFoundError:
        return "0+unknown"


def build_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(prog="evtorque", description="BEV driving datasets from SUMO "
                            "and NARX identification of the motor torque demand")
    parser.add_argument("--version", action="version", version=f"evtorque {_version()}",
                        help="print the version and exit")
    loud = parser.add_mutually_exclusive_group()
    loud.add_argument("-q", "--quiet", action="store_true", help="on stderr only warnings and errors (no progress, "
                      "no notes); the results on stdout as ever")
    loud.add_argument("-v", "--verbose", action="store_true", help="debug messages on stderr too")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("run", help="main job on the built-in defaults (or a car and its logs)")
    p.add_argument("--out", default="runs/default", help="output folder (default runs/default)")
    p.add_argument("--fill-rounds", type=int, metavar="N",
                   help="gap-filling rounds whose manoeuvre stretches join the training data (default 3, "
                   "pipeline.jobs.main.FILL_ROUNDS; 0: train on the lap alone)")
    p.add_argument("--vehicle", default=None, help="the car: NAME in vehicle/params or a TOML file, e.g. an "
                   "evtorque calibrate output (default leaf_2011)")
    p.add_argument("--regen", action="store_true", help="regenerative braking on (a one-pedal car needs it)")
    p.add_argument("--logs", nargs="+", metavar="LOGS", default=None,
                   help="the car's measured logs (datasets of evtorque log import, or logger exports: imported "
                   "with --vehicle); training on them plus simulated gap filling for what they missed")
    p.add_argument("--holdout", nargs="+", metavar="LOGS", default=None,
                   help="logs of --logs to hold out and report (default every fourth in name order)")
    p.add_argument("--dyno", action="store_true",
                   help="train on the simulated data's dynamometer runs too (evtorque dyno): the models learn the "
                   "torque from the pedal, not from the acceleration, and carry over to the real car")
    _driver_options(p)
    _train_hyperparameter_options(p)  # the training's, as evtorque train takes them
    _overwrite_option(p)
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("scenario", help="list, build, create or import scenarios")
    acts = p.add_subparsers(dest="action", required=True, metavar="ACTION")
    a = acts.add_parser("list", help="built-in scenarios")
    a.set_defaults(func=cmd_scenario)
    a = acts.add_parser("build", help="netconvert the sources and check the closed route -> build/ with "
                        "net.net.xml, <name>.sumocfg, <name>.rou.xml")
    a.add_argument("target", metavar="NAME|DIR", help="a built-in scenario name or a scenario folder")
    a.add_argument("--force", action="store_true", help="rebuild even if up to date")
    a.set_defaults(func=cmd_scenario)
    a = acts.add_parser("new", help="write a new procedural closed-loop scenario")
    a.add_argument("target", metavar="DIR", help="the new scenario folder")
    from evtorque.pipeline.scenario.procedural import PROFILES, LoopParams

    a.add_argument("--profile", choices=sorted(PROFILES), default="paper",
                   help="parameter set: paper (the default lap, rwd_loop) or rde (a valid EU RDE trip, "
                   "rde_loop); the options below override it")
    for name, fld in LoopParams.__dataclass_fields__.items():
        kind = type(fld.default)
        if kind is tuple:
            a.add_argument(f"--{name.replace('_', '-')}", dest=name, type=int, nargs="+", default=None,
                           help=f"default {' '.join(map(str, fld.default))}")
        else:
            a.add_argument(f"--{name.replace('_', '-')}", dest=name, type=kind, default=None,
                           help=f"default {fld.default}")
    a.add_argument("--fill-gaps", metavar="COVERAGE.json", help="add manoeuvres (and steeper motorway "
                   "climbs) that close the gaps of a coverage analysis")
    _surface_option(a, "the scenario's [surface]")
    _overwrite_option(a)
    a.set_defaults(func=cmd_scenario)
    a = acts.add_parser("import", help="a closed lap on an OpenStreetMap extract with elevation")
    a.add_argument("--osm", required=True, metavar="FILE.osm[.gz]", help="the OpenStreetMap extract")
    a.add_argument("--via", action="append", required=True, metavar="LAT,LON",
                   help="a waypoint (repeat; the lap visits them in order and returns to the first); "
                   "write negative latitudes as --via=-33.9,18.4")
    a.add_argument("--heightmap", metavar="FILE", help="elevation from a GeoTIFF or a CSV grid "
                   "(lat, lon, elevation_m) instead of the OSM ele tags")
    a.add_argument("--flat", action="store_true", help="accept a network without elevation")
    a.add_argument("--density", type=float, default=1.0, help="factor on the background traffic "
                   "densities (default 1)")
    a.add_argument("--path", choices=["fastest", "shortest"], default="fastest",
                   help="paths between waypoints (default fastest)")
    a.add_argument("--snap-max-m", type=float, default=200.0,
                   help="farthest a waypoint may be from a road, m (default 200)")
    a.add_argument("--seed", type=int, default=0, help="seed of the signal offsets (default 0)")
    a.add_argument("--max-grade-pct", type=float, default=None, help="grade limit of every road class, %% "
                   "(default: the limits by class of pipeline.scenario.grades); for a network of steeper real roads")
    _surface_option(a, "the scenario's [surface]")
    _overwrite_option(a)
    a.add_argument("target", metavar="DIR", help="the new scenario folder")
    a.set_defaults(func=cmd_scenario)

    p = sub.add_parser("generate", help="run a scenario lap -> dataset.parquet, trace.parquet, summary.json, "
                       "sumo/ (the lap as SUMO files)")
    p.add_argument("--scenario", required=True, help="built-in NAME or scenario DIR")
    p.add_argument("--seed", type=int, required=True, help="seed of the run: traffic, the ego driver's "
                   "draws, SUMO (the same seed gives the same bytes)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--duration-s", "--duration", dest="duration_s", type=float, default=None, metavar="S",
                   help="stop after this many simulated seconds (default: the whole lap; --duration is "
                   "the older spelling)")
    p.add_argument("--fill-gaps", metavar="COVERAGE.json", help="drive manoeuvres that close the gaps "
                   "of a coverage analysis (accelerations and kick-downs, lift-offs, holds, crawling, the limiter)")
    p.add_argument("--rounds", type=int, help="gap filling in rounds: coverage -> plan -> lap -> coverage, "
                   "at most this many (outputs in round_<k>/)")
    p.add_argument("--target-pct", type=float, help="stop the rounds once this share of the drivable bins "
                   "is visited, %%")
    _surface_option(p, "the whole lap's surface instead of the scenario's [surface]")
    _vehicle_options(p)
    _driver_options(p)
    _physics_option(p)
    _overwrite_option(p)
    p.set_defaults(func=cmd_generate)

    p = sub.add_parser("cycle", help="drive a drive cycle -> dataset.parquet, summary.json")
    p.add_argument("cycle", help="artemis-urban | artemis-rural | artemis-motorway130 | "
                   "artemis-motorway150 | FILE.csv")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--seed", type=int, default=None, help="seed of the Artemis-style generator (default 0); a CSV "
                   "cycle takes none")
    p.add_argument("--time-column", help="CSV: the time column (default: found by name)")
    p.add_argument("--speed-column", help="CSV: the speed column (default: found by name)")
    p.add_argument("--unit", choices=["km/h", "m/s", "mph"], help="CSV: the speed unit (default: from the "
                   "header, e.g. 'v [km/h]')")
    p.add_argument("--grade-column", help="CSV: a road grade column in %% (default: flat)")
    _vehicle_options(p)
    _driver_options(p)
    _physics_option(p)
    _overwrite_option(p)
    p.set_defaults(func=cmd_cycle)

    p = sub.add_parser("coverage", help="operating-point coverage and gaps -> coverage.json, figures")
    p.add_argument("data", nargs="+", metavar="DATASET", help=_DATASETS_HELP)
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--vehicle", default=None, help="vehicle whose reachable region is the reference (default: leaf_2011)")
    p.add_argument("--pedal-bin-pct", "--pedal-bin", dest="pedal_bin_pct", type=float, default=5.0,
                   help="pedal bin width, %% (default 5)")
    p.add_argument("--omega-bin-radps", "--omega-bin", dest="omega_bin_radps", type=float, default=25.0,
                   help="motor speed bin width, rad/s (default 25)")
    p.add_argument("--torque-bin-nm", "--torque-bin", dest="torque_bin_nm", type=float, default=10.0,
                   help="moment bin width, Nm (default 10)")
    p.add_argument("--min-dwell-samples", "--min-dwell", dest="min_dwell_samples", type=int, default=3,
                   help="samples for a bin to count as visited (default 3)")
    _overwrite_option(p)
    p.set_defaults(func=cmd_coverage)

    p = sub.add_parser("train", help="fit linear ARX and NARX -> model files, metrics.json, metrics.csv")
    p.add_argument("--data", nargs="+", required=True, metavar="DATASET", help="training datasets: "
                   + _DATASETS_HELP)
    p.add_argument("--val", nargs="*", default=[], metavar="DATASET", help="validation datasets (choose among "
                   "restarts, stop early), as --data")
    p.add_argument("--test", nargs="*", default=[], metavar="DATASET", help="held-out datasets: reported, never "
                   "used to choose weights, as --data")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--seed", type=int, default=0, help="seed of the weight initialisation (default 0)")
    p.add_argument("--inputs", nargs="+", metavar="COLUMN", default=None,
                   help="the model's inputs (default pedal_pct omega_radps vx_mps full_pedal_nm: the measured "
                   "columns, then the full-pedal moment the model derives from the speeds and the training "
                   "data's car; pedal_pct omega_radps vx_mps: the paper's model; add road_friction before "
                   "full_pedal_nm for a model of slippery roads: its output is held at the car's tyres' limit at "
                   "the friction, speed and acceleration)")
    _train_hyperparameter_options(p)
    _overwrite_option(p)
    p.set_defaults(func=cmd_train)

    p = sub.add_parser("evaluate", help="run a trained model on datasets -> metrics.json, metrics.csv, figures")
    p.add_argument("--model", required=True, help="a training output folder (linear/ and narx/) or one model folder")
    p.add_argument("--data", nargs="+", required=True, metavar="DATASET", help=_DATASETS_HELP)
    p.add_argument("--out", required=True, help="output folder (not the model's)")
    _overwrite_option(p)
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("batch", help="run a batch of jobs (local process pool or a Dask cluster)")
    p.add_argument("batch", metavar="BATCH.toml", help="the batch file (see examples/batch_small.toml)")
    p.add_argument("--workers", type=int, default=None, help="local worker processes (default: the cores); "
                   "with --scheduler the most jobs on the cluster at once")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on an existing dask.distributed cluster")
    p.add_argument("--out", default=None, help="output folder (default: [batch] out, or <stem>_out beside the file)")
    p.set_defaults(func=cmd_batch)

    p = sub.add_parser("realism", help="EU RDE trip and dynamics figures and human-likeness of traces")
    p.add_argument("files", nargs="+", metavar="FILE", help="dataset.parquet, trace.parquet or drive-cycle CSV")
    p.add_argument("--against", nargs="+", metavar="LOGS", default=None,
                   help="measured logs to judge the files against (datasets of evtorque log import: files, "
                        "folders or quoted globs): each figure beside the logs' spread, SAFD distances and the "
                        "logs' noise floor")
    p.add_argument("--out", default=None, help="folder for realism.json, safd.png and against.png (default: print only)")
    _overwrite_option(p)
    p.set_defaults(func=cmd_realism)

    p = sub.add_parser("log", help="measured logs of a real car")
    acts = p.add_subparsers(dest="action", required=True, metavar="ACTION")
    a = acts.add_parser("import", help="logger exports as datasets -> <log>/dataset.parquet, logs.json")
    a.add_argument("files", nargs="+", metavar="FILE", help="logger exports (CSV text: ';' ',' tab or '|', any usual "
                   "encoding, decimal commas, gzip/bzip2/xz), folders of them or quoted globs; only read")
    a.add_argument("--vehicle", required=True, help="the car of the logs: NAME in vehicle/params or a TOML file "
                   "(its reduction and tyres give the motor speed; its top speed and torque the checks' ranges)")
    a.add_argument("--out", required=True, help="output folder")
    _column_options(a)
    _overwrite_option(a)
    a.set_defaults(func=cmd_log)

    p = sub.add_parser("calibrate", help="fit the BEV model to logs of one car -> <car>.toml, calibration.json, "
                       "metrics.csv, figures")
    p.add_argument("logs", nargs="+", metavar="LOG", help="the fitted logs: datasets of log import (files, folders, "
                   "globs) or logger exports")
    p.add_argument("--vehicle", required=True, help="the car's file (NAME in vehicle/params or a TOML file); what is "
                   "not fitted is kept from it")
    p.add_argument("--holdout", nargs="*", default=[], metavar="LOG", help="logs replayed and reported, never fitted")
    p.add_argument("--out", required=True, help="output folder")
    _column_options(p)
    _overwrite_option(p)
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("replay", help="a vehicle model fed each log's own pedal and speed -> metrics.json, "
                       "metrics.csv")
    p.add_argument("--vehicle", required=True, help="NAME in vehicle/params or a TOML file (a calibrate output)")
    p.add_argument("--data", nargs="+", required=True, metavar="LOG", help="datasets of log import or logger exports")
    p.add_argument("--out", required=True, help="output folder")
    _overwrite_option(p)
    p.set_defaults(func=cmd_replay)

    p = sub.add_parser("dyno", help="the car on a simulated dynamometer: a dataset's pedal at its speed shifted in "
                       "time -> <dataset>/dataset.parquet, dyno.json")
    p.add_argument("data", nargs="+", metavar="DATASET", help="datasets (files, folders, quoted globs), e.g. laps")
    p.add_argument("--vehicle", required=True, help="NAME in vehicle/params or a TOML file (a calibrate output)")
    p.add_argument("--shift-s", type=float, default=None,
                   help="how far the speed is rolled in time, s (default: a third of each trace; at least 60 s)")
    p.add_argument("--speed-scale", type=float, nargs="+", default=[1.0], metavar="FACTOR",
                   help="one run of each dataset per factor in (0, 1]: the imposed speed times it (default 1; e.g. "
                        "1 0.3: the pedal at lower speeds too)")
    p.add_argument("--out", required=True, help="output folder")
    _overwrite_option(p)
    p.set_defaults(func=cmd_dyno)

    p = sub.add_parser("report", help="write report.html of any evtorque output folder (run, generate, cycle, "
                       "coverage, train, evaluate, realism, log import, calibrate, replay, batch)")
    p.add_argument("run_dir", metavar="DIR", help="the folder an evtorque command wrote")
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("export", help="export a trained model as C99 source, JSON weights or an FMU")
    p.add_argument("--model", required=True, help="a training output folder or one model folder")
    p.add_argument("--format", required=True, metavar="c|json|fmu",
                   help="c: C99 source + header; json: weights; fmu: FMI 2.0 co-simulation unit")
    p.add_argument("--out", required=True, help="the .c, .json or .fmu file (fmu: its folder must exist)")
    p.add_argument("--prefix", metavar="NAME", default=None, help="c: the C identifier that starts the names of "
                   "the functions, the state type and the macros (NAME_init, NAME_step, NAME_state, NAME_N_INPUTS; "
                   "default evt_narx), so several models link into one program")
    p.add_argument("--source-only", action="store_true", help="fmu: sources only, no binaries "
                   "(when there is no C compiler; $CC, else cc, gcc or clang builds them)")
    p.add_argument("--overwrite", action="store_true", help="replace a file at --out that an earlier export "
                   "did not write")
    p.set_defaults(func=cmd_export)
    return parser


def _overwrite_option(p) -> None:
    p.add_argument("--overwrite", action="store_true", help="replace an output folder that holds other "
                   "files than an earlier output of this command (that one is replaced without it)")


def _column_options(p) -> None:
    p.add_argument("--column", action="append", metavar="ROLE=NAME", help="take the column NAME for ROLE (time, speed, "
                   "pedal, torque, brake, motor_speed, elevation, grade, accel, voltage, current, soc, battery_power, "
                   "heating_power, aircon_power, distance); repeat for several")
    p.add_argument("--unit", action="append", metavar="ROLE=UNIT", help="the unit of ROLE's column where its header "
                   "gives none (e.g. speed=km/h); repeat for several")


def _surface_option(p, what: str) -> None:
    p.add_argument("--surface", metavar="dry|wet|snow|ice|MU|FILE.toml", default=None,
                   help=f"{what}: a surface name (peak friction dry 1.0, wet 0.7, snow 0.25, ice 0.1), a peak "
                   "friction in (0, 1.5] or a surface file (lap, stretches, peak_friction; see README)")


def _physics_option(p) -> None:
    p.add_argument("--accept-infeasible", action="store_true", help="write the outputs even if the physics "
                   "check fails (the summary says so); without it such a run exits 1 and writes nothing")


def _driver_options(p) -> None:
    p.add_argument("--soc", type=float, default=None, metavar="PCT", help="the state of charge the car starts at, "
                   "%% (default 90, a lap with gap-filling manoeuvres 100; at most where the car's charge ends)")
    p.add_argument("--driver", default=None, metavar="NAME|FILE", help="the BEV's driver: a name in vehicle/drivers "
                   "(e.g. i3_drivers, the drivers of the i3 logs) or a TOML file with a [driver] table of "
                   "DriverParams fields (default: DriverParams())")


def _vehicle_options(p) -> None:
    p.add_argument("--vehicle", default=None, help="vehicle parameters: NAME in vehicle/params or a "
                   "TOML file (default leaf_2011)")
    p.add_argument("--regen", action="store_true", help="regenerative braking on (off as in the paper)")
    p.add_argument("--plots", action="store_true", help="write timeseries.png and vx_omega.png")


def _deprecation_notes(argv: list[str]) -> list[str]:
    """Notes for the older option spellings in `argv` (before a ``--``)."""
    notes = []
    for token in argv:
        if token == "--":
            break
        old = token.split("=", 1)[0]
        if old in DEPRECATED_OPTIONS:
            notes.append(f"option {old} is deprecated; write {DEPRECATED_OPTIONS[old]}")
    return notes


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parser.parse_args(argv)
    from evtorque.ident.errors import IdentError
    from evtorque.pipeline.console import console, level_of
    from evtorque.vehicle.errors import DriverParamsError, TraceError, VehicleParamsError

    bad_input = (InputError, IdentError, VehicleParamsError, DriverParamsError, TraceError)
    with _sigterm_unwinds(), _named_stdout(), console(level_of(args.quiet, args.verbose)):
        for note in _deprecation_notes(argv):
            _note(note)
        try:
            _check_current_folder()
            status = args.func(args)
            sys.stdout.flush()  # a full disk or a closed pipe is found here, not at exit
            return status
        except bad_input as exc:
            print(f"evtorque: error: {_first_line(exc)}", file=sys.stderr)
            return 2
        except SimulationError as exc:
            print(f"evtorque: simulation failed: {_first_line(exc)}", file=sys.stderr)
            return 1
        except OSError as exc:  # a path the checks did not foresee (a full disk, a vanished file)
            if exc.filename is None:
                raise
            if exc.filename == _STDOUT:
                _silence_stdout()
            print(f"evtorque: error: {exc.filename}: {exc.strerror or type(exc).__name__}", file=sys.stderr)
            return 2
        except Terminated:
            print("evtorque: terminated (SIGTERM)", file=sys.stderr)
            return 143
        except KeyboardInterrupt:
            print("evtorque: interrupted", file=sys.stderr)
            return 130


@contextlib.contextmanager
def _sigterm_unwinds():
    """SIGTERM raises Terminated (a KeyboardInterrupt), so a command unwinds as after Ctrl-C: staged
    outputs removed, an earlier output put back. Once: another SIGTERM does not cut that short."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum, frame):
        signal.signal(signal.SIGTERM, lambda *_: None)
        raise Terminated("SIGTERM")

    old = signal.signal(signal.SIGTERM, stop)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old if old is not None else signal.SIG_DFL)


def _check_current_folder() -> None:
    try:
        os.getcwd()
    except FileNotFoundError:
        raise InputError("the current folder: it no longer exists (deleted); expected to run evtorque in an "
                         "existing folder") from None


_STDOUT = "standard output"


class _Stdout:
    """sys.stdout whose write errors (a full disk, a pipe its reader closed) name it."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, text):
        try:
            return self._stream.write(text)
        except OSError as exc:
            exc.filename = _STDOUT
            raise

    def flush(self):
        try:
            self._stream.flush()
        except OSError as exc:
            exc.filename = _STDOUT
            raise

    def __getattr__(self, name):
        return getattr(self._stream, name)


@contextlib.contextmanager
def _named_stdout():
    stream = sys.stdout
    sys.stdout = _Stdout(stream)
    try:
        yield
    finally:
        sys.stdout = stream


def _silence_stdout() -> None:
    """Point a standard output that failed at /dev/null, so the exit does not fail on it again."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # not a file (a test's capture)
        pass


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


if __name__ == "__main__":
    sys.exit(main())
