"""Benchmark: where does a torque model trained on simulation lose on the real car? (issue 26)

Takes the work folder of `bench/sim_to_real.py --work DIR` and splits each trained model's error
on the held-out (even) trips in two: the car model's own error (its replay of the trips' pedal and
speed against their measured torque, issue 25) and the torque model's error against the car model
it learned from (its free run against that replay). A model trained on simulation can at best
learn the car model, so the second is what its training data and structure cost. The second is
also split by speed band (its share of the squared error against its share of the rows), beside
the share of moving time the trips and the laps spend there.

Writes the car's replays as datasets (``source`` ``replay/<trip>``) into DIR/car_replay/, prints
the table and writes bench/results/narx_vs_car.json.

    .venv/bin/python bench/narx_vs_car.py --work DIR [--only ROW ...]

Which trips did what: as in bench/sim_to_real.py (the odd trips calibrated the car and trained the
logs' models; the even ones were looked at in issue 25, so they are validation trips).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

import numpy as np

from commands import evtorque  # bench/commands.py

ROOT = Path(__file__).resolve().parents[1]
SPEED_BANDS_KMH = ((0.0, 20.0), (20.0, 80.0), (80.0, 1e9))


def write_car_replays(work: Path, held: list[Path], car_file: Path) -> list[Path]:
    """The calibrated car's torque on each held-out trip's own pedal and speed, as datasets."""
    import pyarrow.parquet as pq

    from evtorque.pipeline.calibration.logs import read_measured_logs
    from evtorque.pipeline.calibration.replay import replay_log
    from evtorque.pipeline.dataset.io import read_dataset, vehicle_metadata
    from evtorque.pipeline.dataset.schema import DATASET_COLUMNS, field_metadata
    from evtorque.pipeline.jobs.dyno import SEGMENT_COLUMN
    from evtorque.pipeline.outputs import write_table
    from evtorque.vehicle import load_vehicle_params

    car = load_vehicle_params(car_file)
    out = []
    for path, log in zip(held, read_measured_logs(held, car)):
        frame = read_dataset(path, pq.read_schema(path).names).frame.copy()
        run = replay_log(log, car)
        if len(run["torque_model_nm"]) != len(frame):
            sys.exit(f"bench/narx_vs_car.py: {path}: {len(frame)} rows, its replay {len(run['torque_model_nm'])}")
        frame["torque_nm"] = run["torque_model_nm"].astype(frame["torque_nm"].dtype)
        target = work / "car_replay" / log.name / "dataset.parquet"
        target.parent.mkdir(parents=True, exist_ok=True)
        meta = {"kind": "dataset", "source": f"replay/{log.name}", "sample_time_s": log.segments[0].sample_time_s,
                "vehicle": vehicle_metadata(car),
                "replay": {"from": str(path), "torque": "the car model's on the log's pedal and speed"},
                "columns": {c: DATASET_COLUMNS.get(c, SEGMENT_COLUMN) for c in frame.columns}}
        write_table(frame, target, meta, fields=field_metadata(frame.columns))
        out.append(target)
    return out


def free_runs(model_dir: Path, data: list[Path]) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(measured or replayed torque, the model's free run, speed km/h) of every segment of `data`."""
    from evtorque.ident.persist import load_model
    from evtorque.pipeline.jobs.identify import read_ident_dataset

    model = load_model(model_dir / "narx")
    runs = []
    for path in data:
        for part in read_ident_dataset(path).parts:
            runs.append((part.y, model.simulate(part), part.u[:, list(part.input_names).index("vx_mps")] * 3.6))
    return runs


def figures(runs) -> dict:
    """The free runs' rms error over all their rows, and its split by speed band (each band's
    share of the rows and of the squared error, and its mean error)."""
    y = np.concatenate([r[0] for r in runs])
    sim = np.concatenate([r[1] for r in runs])
    v = np.concatenate([r[2] for r in runs])
    ok = np.isfinite(sim)
    err2 = (sim[ok] - y[ok]) ** 2
    bands = {}
    for lo, hi in SPEED_BANDS_KMH:
        m = (v[ok] >= lo) & (v[ok] < hi)
        bands[f"{lo:g}-{hi:g}" if hi < 1e9 else f">{lo:g}"] = {
            "row_share": round(float(m.mean()), 3), "sq_error_share": round(float(err2[m].sum() / err2.sum()), 3),
            "mean_error_nm": round(float(np.mean((sim[ok] - y[ok])[m])), 2) if m.any() else None}
    return {"rms_nm": round(float(np.sqrt(err2.mean())), 3), "bands": bands}


def median_fit(doc: dict) -> float:
    fits = [m["fit_sim_pct"] for m in doc["narx"].values() if m.get("fit_sim_pct") is not None]
    return statistics.median(fits) if fits else float("nan")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", type=Path, required=True, help="the --work folder of bench/sim_to_real.py")
    ap.add_argument("--only", action="append", default=[], metavar="ROW",
                    help="a model folder under WORK/train (e.g. simulation_dyno; repeatable; default all)")
    args = ap.parse_args()
    work = args.work
    names = sorted(p.name for p in (work / "logs").iterdir() if (p / "dataset.parquet").is_file())
    held_names = [n for n in names if int(n[-2:]) % 2 == 0]  # as bench/sim_to_real.py holds them out
    held = [work / "logs" / n / "dataset.parquet" for n in held_names]
    replays = write_car_replays(work, held, work / "cal" / "bmw_i3_60ah_calibrated.toml")
    models = [p for p in sorted((work / "train").iterdir()) if (p / "narx").is_dir()
              and (not args.only or p.name in args.only)]
    table = {}
    print("| model (WORK/train/...) | against the measured torque: median fit | against the car model's replay: "
          "median fit | rms from the car | its squared error below 20 km/h (rows) |")
    print("| --- | --- | --- | --- | --- |")
    for model in models:
        row = {}
        for label, data in (("measured", held), ("car_replay", replays)):
            out = work / "narx_vs_car" / f"{model.name}_{label}"
            evtorque("evaluate", "--model", model, "--data", *data, "--out", out, "--overwrite")
            row[label] = median_fit(json.loads((out / "metrics.json").read_text()))
        row["against_car"] = figures(free_runs(model, replays))
        table[model.name] = row
        low = row["against_car"]["bands"]["0-20"]
        print(f"| {model.name} | {row['measured']:.2f} % | {row['car_replay']:.2f} % | "
              f"{row['against_car']['rms_nm']:.2f} Nm | {100 * low['sq_error_share']:.0f} % "
              f"({100 * low['row_share']:.0f} %, mean error {low['mean_error_nm']:+.2f} Nm) |")
    results = ROOT / "bench" / "results"
    results.mkdir(exist_ok=True)
    (results / "narx_vs_car.json").write_text(json.dumps({"work": str(work), "held_out_trips": held_names,
                                                          "table": table}, indent=2) + "\n")


if __name__ == "__main__":
    main()
