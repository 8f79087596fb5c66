"""Benchmark: does a torque model trained on simulation hold on the real car? (issue 26, item 3)

On the 32 measured BMW i3 trips of ../shared/measured/bmw_i3/ (TUM, Steinstraeter et al., IEEE
DataPort 2020, doi:10.21227/6jr9-5235, CC BY 4.0):

1. `evtorque log import` of all trips;
2. `evtorque calibrate` of bmw_i3_60ah on the odd-numbered trips, the even ones held out: the
   simulated car has never seen the test trips;
3. `evtorque generate` laps of that calibrated car (regeneration on) on rwd_loop and rde_loop,
   seeds as given, and the Artemis-style cycles (`evtorque cycle`), all starting at the state of
   charge the odd trips start at (their median: a full i3 takes little regeneration, which the
   torque models do not see; `--soc`) and driven by the i3's drivers (`--driver i3_drivers`); gap
   filling in rounds on
   rwd_loop: planned from the coverage of the laps (for the simulation) and from the coverage of
   the odd trips (what the test drives missed, for logs + simulation), their manoeuvre stretches;
4. `evtorque dyno` of the laps and their filled stretches (the car on a simulated dynamometer:
   their pedal at their speed shifted in time) and of the odd trips (the car model on their
   pedal: no measured torque), and `evtorque train` of seven NARX models (the default inputs; the
   rows with simulated laps or stretches with `--omega-from-speed`, the laps alone with the
   speeds' present values only, SIMULATION_OPTIONS below):
   - *simulation*: the laps and their filled stretches (validation: the simulated Artemis cycles
     and the dynamometer runs of the odd trips' pedal, simulated torque only: the choice among
     restarts and checkpoints sees a person's pedal; with the cycles alone, training seed 1 chose
     weights whose free run left the envelope by 300 Nm on 6 of the 16 held-out trips);
   - *simulation + dyno*: the same and their dynamometer runs (simulation only, no log; the
     same validation);
   - *dyno of the fitted trips' pedal*: the odd trips' dynamometer runs (no measured torque: how
     much of the gap to the trips is the laps' pedal and how much the car model);
   - *simulation + dyno + dyno of the fitted trips' pedal*: both;
   - *logs*: the odd trips only;
   - *logs + simulation*: the odd trips and the stretches filled for their gaps (validation: the
     simulated Artemis cycles);
   - *logs + simulation + dyno*: the same and the filled stretches' dynamometer runs;
5. `evtorque evaluate` of each on the even trips (held out from the calibration and from every
   training) and on the simulated Artemis cycles.

Prints the table (the README's) and writes bench/results/sim_to_real.json. Which trips did what:
the odd trips calibrated the car and trained the *logs* models; the even trips were only looked
at in issue 25 while the VCU's structure was chosen (so they are validation in that sense, not a
clean test; the clean test is the held-back trips of other seasons, which this script takes as
MEASURED_DIR).

    .venv/bin/python bench/sim_to_real.py [--seeds 0,1,2,3] [--rounds 2] [--measured DIR] [--work DIR]
    .venv/bin/python bench/sim_to_real.py --work DIR --resume --train-seed 1 [--only ROW ...]
        (the same data, the models of another weight initialisation: what one training seed moves)
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from commands import evtorque  # bench/commands.py

ROOT = Path(__file__).resolve().parents[1]
CYCLES = ("artemis-urban", "artemis-rural", "artemis-motorway130")
ROWS = ("simulation", "simulation + dyno", "dyno of the fitted trips' pedal",
        "simulation + dyno + dyno of the fitted trips' pedal", "logs", "logs + simulation", "logs + simulation + dyno")


RESUME = False  # --resume: a step whose output folder holds its summary is not run again
# Closed-loop simulation hands a network the moment in two inputs a car's logs do not carry: the
# tyres' slip (motor against vehicle speed; the i3's logs derive the one from the other) and the
# acceleration (in closed loop the torque makes it; on the road the grade and the wind share it).
# The rows with laps or filled stretches take the motor speed as the vehicle speed through the
# reduction (`train --omega-from-speed`); the laps alone see the speeds' present values only
# (--nb 12 1 1 1: 1.2 s of pedal, the map's slowest part is 1 s; simulation alone went from 29.8
# to 86.7-88.6 % over three training seeds). Beside dynamometer runs or logs the speeds' history
# stays: the dynamometer's acceleration is not the torque's, the logs' is the road's (--nb 12 1 1 1
# cost simulation + dyno 2.7 points, the logs 1.1 and let a free run run away).
# These options were chosen on the even trips' free runs (issue 26: the orders 8, 12 and 16, the
# option on and off, each evaluated on them): for the options the even trips are validation, not a
# test; the held-back trips of other seasons are. With logs among the training data train reads the
# motor speed so by default (the logs derive it); the option is given here all the same.
SLIP_OPTIONS = ("--omega-from-speed",)
SIMULATION_OPTIONS = (*SLIP_OPTIONS, "--nb", "12", "1", "1", "1")


def run(*args) -> float:
    """Run one evtorque command; its wall time, s. A failing command stops the bench with its output."""
    if RESUME and "--out" in args:
        out = Path(args[list(args).index("--out") + 1])
        if any((out / name).is_file() for name in ("summary.json", "metrics.json", "coverage.json", "logs.json",
                                                   "calibration.json", "rounds.json", "dyno.json")):
            return float("nan")
    return evtorque(*args)


def _start_soc(path) -> float:
    """A log's state of charge at its first sample, %."""
    import pyarrow.parquet as pq

    return float(pq.read_table(path, columns=["soc_pct"]).column(0)[0].as_py())


def rows_of(paths) -> int:
    import pyarrow.parquet as pq

    return sum(pq.read_metadata(p).num_rows for p in paths)


def evaluation(model_dir: Path, data, out: Path) -> dict:
    run("evaluate", "--model", model_dir / "narx", "--data", *data, "--out", out, "--overwrite")
    doc = json.loads((out / "metrics.json").read_text())
    return doc


def per_dataset(doc: dict) -> dict:
    """name -> free-run fit, r, max error, envelope exceeded, samples beyond the training data's
    range, from an evaluate metrics.json (None where the free run diverged)."""
    return {name: {"fit_pct": m.get("fit_sim_pct"), "pearson_r": m.get("pearson_r"),
                   "max_abs_err_nm": m.get("max_abs_err_nm"), "envelope_exceeded": m.get("envelope_exceeded"),
                   "samples_beyond_training": m.get("samples_beyond_training")}
            for name, m in doc["narx"].items()}


def summary(rows: dict) -> dict:
    fits = [r["fit_pct"] for r in rows.values() if r["fit_pct"] is not None]
    rs = [r["pearson_r"] for r in rows.values() if r["pearson_r"] is not None]
    diverged = [n for n, r in rows.items() if r["fit_pct"] is None]
    return {"n": len(rows), "median_fit_pct": statistics.median(fits) if fits else None,
            "min_fit_pct": min(fits) if fits else None, "median_pearson_r": statistics.median(rs) if rs else None,
            "min_pearson_r": min(rs) if rs else None, "diverged": diverged,
            "envelope_exceeded": sorted(n for n, r in rows.items() if r["envelope_exceeded"]),
            "beyond_training": sorted(n for n, r in rows.items() if r.get("samples_beyond_training"))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0,1,2,3")
    ap.add_argument("--rounds", type=int, default=2, help="gap-filling rounds (0: none)")
    ap.add_argument("--measured", type=Path, default=ROOT.parent / "shared" / "measured" / "bmw_i3")
    ap.add_argument("--work", type=Path, default=None, help="keep the outputs here (default: a temporary folder)")
    ap.add_argument("--resume", action="store_true", help="keep the steps already done in --work")
    ap.add_argument("--driver", default="i3_drivers", help="the laps' and cycles' driver (default i3_drivers)")
    ap.add_argument("--train-option", action="append", default=[], metavar="OPTION",
                    help="an option for every evtorque train, e.g. --train-option=--nb=8,1,1,1 (repeatable)")
    ap.add_argument("--train-seed", type=int, default=0,
                    help="the trainings' weight initialisation seed (default 0; another seed trains into "
                         "train_seed<N>/ and writes sim_to_real_seed<N>.json, so --resume keeps the data)")
    ap.add_argument("--only", action="append", default=[], metavar="ROW",
                    help="train only this row of the table, e.g. --only logs (repeatable; default: all)")
    args = ap.parse_args()
    unknown = sorted(set(args.only) - set(ROWS))
    if unknown:
        sys.exit(f"bench/sim_to_real.py: --only {unknown[0]!r}: expected one of {', '.join(map(repr, ROWS))}")
    global RESUME
    RESUME = args.resume and args.work is not None
    seeds = [int(s) for s in args.seeds.split(",")]
    files = sorted(args.measured.glob("TripA*.csv.gz")) or sorted(args.measured.glob("*.csv*"))
    if not files:
        sys.exit(f"bench/sim_to_real.py: no logger exports in {args.measured}")
    tmp = tempfile.TemporaryDirectory() if args.work is None else None
    work = Path(tmp.name) if tmp else args.work
    work.mkdir(parents=True, exist_ok=True)
    times = {}
    times["import_s"] = run("log", "import", *files, "--vehicle", "bmw_i3_60ah", "--out", work / "logs", "--overwrite")
    names = sorted(p.name for p in (work / "logs").iterdir() if (p / "dataset.parquet").is_file())
    fitted = [work / "logs" / n for n in names if int(n[-2:]) % 2 == 1]
    held = [work / "logs" / n for n in names if int(n[-2:]) % 2 == 0]
    times["calibrate_s"] = run("calibrate", *fitted, "--vehicle", "bmw_i3_60ah", "--holdout", *held,
                               "--out", work / "cal", "--overwrite")
    car = work / "cal" / "bmw_i3_60ah_calibrated.toml"
    soc = round(statistics.median(_start_soc(p / "dataset.parquet") for p in fitted), 1)
    laps, started = [], time.perf_counter()
    for loop in ("rwd_loop", "rde_loop"):
        for seed in seeds:
            out = work / "laps" / f"{loop}_s{seed}"
            run("generate", "--scenario", loop, "--seed", seed, "--vehicle", car, "--regen", "--soc", soc,
                "--driver", args.driver, "--out", out, "--overwrite")
            laps.append(out / "dataset.parquet")
    times["generate_s"] = time.perf_counter() - started
    filled = {}
    for label, data in (("laps", laps), ("logs", [p / "dataset.parquet" for p in fitted])):
        if not args.rounds:
            filled[label] = []
            continue
        run("coverage", *data, "--vehicle", car, "--out", work / f"coverage_{label}", "--overwrite")
        out = work / f"fill_{label}"
        run("generate", "--scenario", "rwd_loop", "--seed", 100, "--vehicle", car, "--regen", "--soc", soc,
            "--driver", args.driver, "--fill-gaps", work / f"coverage_{label}" / "coverage.json",
            "--rounds", args.rounds, "--out", out, "--overwrite")
        filled[label] = [out / "manoeuvres.parquet"] if (out / "manoeuvres.parquet").is_file() else []
    times["fill_s"] = time.perf_counter() - started - times["generate_s"]
    # the car on a simulated dynamometer: the laps' pedal at their speed shifted in time
    times["dyno_s"] = run("dyno", *laps, *filled["laps"], "--vehicle", car, "--out", work / "dyno", "--overwrite")
    dyno_sets = sorted((work / "dyno").glob("*/dataset.parquet"))
    dyno_fill = []
    if filled["logs"]:
        run("dyno", *filled["logs"], "--vehicle", car, "--out", work / "dyno_fill_logs", "--overwrite")
        dyno_fill = sorted((work / "dyno_fill_logs").glob("*/dataset.parquet"))
    # the car model on the fitted trips' own pedal, at their speed shifted in time: simulation that
    # has seen the trips' feet, never their torque (how much of the gap is the laps' pedal)
    run("dyno", *[p / "dataset.parquet" for p in fitted], "--vehicle", car, "--out", work / "dyno_logs", "--overwrite")
    dyno_logs = sorted((work / "dyno_logs").glob("*/dataset.parquet"))
    cycles = []
    for cycle in CYCLES:
        run("cycle", cycle, "--vehicle", car, "--regen", "--soc", soc, "--driver", args.driver,
            "--out", work / "cycles" / cycle, "--overwrite")
        cycles.append(work / "cycles" / cycle / "dataset.parquet")
    trainings = {
        # the simulation's models choose among their restarts and checkpoints on the cycles and
        # the car model's replay of the fitted trips (simulated torque on a person's pedal: a
        # start whose free run leaves the car there is not chosen; no measured torque)
        "simulation": {"data": laps + filled["laps"], "val": cycles + dyno_logs, "options": SIMULATION_OPTIONS},
        "simulation + dyno": {"data": laps + filled["laps"] + dyno_sets, "val": cycles + dyno_logs,
                              "options": SLIP_OPTIONS},
        "dyno of the fitted trips' pedal": {"data": dyno_logs, "val": cycles},
        "simulation + dyno + dyno of the fitted trips' pedal": {"data": laps + filled["laps"] + dyno_sets + dyno_logs,
                                                               "val": cycles, "options": SLIP_OPTIONS},
        "logs": {"data": [p / "dataset.parquet" for p in fitted], "val": []},
        "logs + simulation": {"data": [p / "dataset.parquet" for p in fitted] + filled["logs"], "val": cycles,
                              "options": SLIP_OPTIONS},
        "logs + simulation + dyno": {"data": [p / "dataset.parquet" for p in fitted] + filled["logs"] + dyno_fill,
                                     "val": cycles, "options": SLIP_OPTIONS},
    }
    assert tuple(trainings) == ROWS
    suffix = f"_seed{args.train_seed}" if args.train_seed else ""
    table = {}
    for label, spec in trainings.items():
        if args.only and label not in args.only:
            continue
        out = work / f"train{suffix}" / label.replace(" + ", "_").replace(" ", "_")
        val = ["--val", *spec["val"]] if spec["val"] else []
        options = [*spec.get("options", ()),
                   *(part for opt in args.train_option for part in opt.replace("=", " ").replace(",", " ").split())]
        wall = run("train", "--data", *spec["data"], *val, *options, "--seed", args.train_seed, "--out", out,
                   "--overwrite")
        trips = per_dataset(evaluation(out, [p / "dataset.parquet" for p in held],
                                       work / f"eval{suffix}" / f"{out.name}_trips"))
        arts = per_dataset(evaluation(out, cycles, work / f"eval{suffix}" / f"{out.name}_cycles"))
        table[label] = {"train_rows": rows_of(spec["data"]), "train_s": wall, "held_out_trips": summary(trips),
                        "cycles": summary(arts), "per_trip": trips, "per_cycle": arts}
    print(f"car: bmw_i3_60ah calibrated on {len(fitted)} odd trips; driver {args.driver}; from {soc} % SOC "
          f"laps of rwd_loop and rde_loop seeds {seeds}, "
          f"{args.rounds} gap-filling rounds (for the laps' gaps, for the odd trips' gaps); held out: the "
          f"{len(held)} even trips; training seed {args.train_seed}")
    print("| trained on | rows | training | held-out trips: median fit (min) | r median (min) | diverged | "
          "left the envelope | Artemis cycles: median fit (min) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for label, t in table.items():
        h, c = t["held_out_trips"], t["cycles"]
        print(f"| {label} | {t['train_rows']:,} | {t['train_s']:.0f} s | {h['median_fit_pct']:.2f} % "
              f"({h['min_fit_pct']:.2f}) | {h['median_pearson_r']:.4f} ({h['min_pearson_r']:.4f}) | "
              f"{len(h['diverged'])} | {len(h['envelope_exceeded'])} | {c['median_fit_pct']:.2f} % "
              f"({c['min_fit_pct']:.2f}) |")
    print("times: " + ", ".join(f"{k} {v:.0f} s" for k, v in times.items()))
    results = ROOT / "bench" / "results"
    results.mkdir(exist_ok=True)
    (results / f"sim_to_real{suffix}.json").write_text(json.dumps(
        {"seeds": seeds, "train_seed": args.train_seed, "rounds": args.rounds, "initial_soc_pct": soc,
         "driver": args.driver,
         "fitted_trips": [p.name for p in fitted], "held_out_trips": [p.name for p in held], "times": times,
         "table": table}, indent=2) + "\n")
    if tmp:
        tmp.cleanup()


if __name__ == "__main__":
    main()
