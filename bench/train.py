"""Benchmark: NARX identification of the torque demand (issue 6).

Training data: the lap dataset given with ``--data`` (e.g. the default SUMO lap written by
``evtorque generate``), or else a synthetic lap made here: a 5,000 s target-speed trace that
mixes stop-and-go city driving, rural roads and highway up to the car's top speed, on a hilly
road (elevations about 200-450 m, grades to about 8 %), driven by ``vehicle.simulate_drive``
with the default car (leaf_2011). Validation: ``artemis-motorway130``; the other Artemis-style
cycles are evaluated too. All cycles are made by ``pipeline.jobs.generate.cycle`` with default
settings.

Measures and prints
- training wall time of ``pipeline.jobs.identify.train`` (ARX + NARX, default options),
- the metrics of both models on training, validation and the other cycles, against the issue's
  targets (NARX free-run fit >= 99.0 % training and >= 98.5 % validation, max |error| <= 5 Nm
  on training, Pearson r >= 0.999, training and validation fits within one point; train < 120 s),
- the numpy free-run simulation speed (samples/s),
- the per-step latency of the C export (compiled with ``cc -O2``),
and writes bench/results/train.json. Usage::

    .venv/bin/python bench/train.py [--data LAP.parquet] [--val CYCLE.parquet ...] [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
# bench/vehicle.py is named like the `vehicle` package: keep bench/ off the import path
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != HERE]

import numpy as np  # noqa: E402

RESULTS = HERE / "results" / "train.json"
CYCLES = ("artemis-urban", "artemis-rural", "artemis-motorway130", "artemis-motorway150")
VALIDATION = "artemis-motorway130"
DT_S = 0.1
TARGETS = {
    "narx_fit_train_pct_min": 99.0,
    "narx_fit_val_pct_min": 98.5,
    "narx_max_abs_err_train_nm_max": 5.0,
    "narx_pearson_r_min": 0.999,
    "train_val_fit_gap_pct_max": 1.0,
    "train_wall_s_max": 120.0,
}


# ----------------------------------------------------------------------------- synthetic lap
def synthetic_target_speed(duration_s: float, seed: int, dt_s: float = DT_S) -> np.ndarray:
    """Target speed, m/s, shape (n_samples,): city stop-and-go, rural and highway phases.

    Phases of 200-700 s; within a phase, speed steps to random set points held for a random
    time, reached with a random acceleration (0.6-2.8 m/s^2) or deceleration (0.8-3 m/s^2).
    Highway set points go up to 150 km/h, above the car's top speed, so the top-speed limiter
    is in the data as on the paper's route. A slow random wobble imitates traffic.
    """
    rng = np.random.default_rng(seed)
    n = int(round(duration_s / dt_s))
    v = np.zeros(n)
    t, cur = 0, 0.0
    while t < n:
        kind = ("city", "rural", "highway")[rng.integers(3)] if rng.random() < 0.7 else "city"
        end = min(n, t + int(rng.uniform(200.0, 700.0) / dt_s))
        while t < end:
            if kind == "city":
                target = 0.0 if rng.random() < 0.35 else rng.uniform(20.0, 55.0) / 3.6
                hold_s = rng.uniform(8.0, 40.0)
            elif kind == "rural":
                target, hold_s = rng.uniform(60.0, 100.0) / 3.6, rng.uniform(20.0, 80.0)
            else:
                target, hold_s = rng.uniform(100.0, 150.0) / 3.6, rng.uniform(30.0, 120.0)
            acc, dec = rng.uniform(0.6, 2.8), rng.uniform(0.8, 3.0)
            for _ in range(int(hold_s / dt_s)):
                if t >= end:
                    break
                cur += float(np.clip(target - cur, -dec * dt_s, acc * dt_s))
                v[t] = cur
                t += 1
    wobble = np.convolve(rng.normal(0.0, 0.6, n), np.ones(50) / 50.0, mode="same")
    return np.maximum(v + np.where(v > 1.0, wobble, 0.0), 0.0)


def synthetic_elevation(seed: int, length_m: float = 400e3, step_m: float = 10.0):
    """Hilly road: sum of sine waves (0.8-8 km) around 320 m; returns (distance_m, elevation_m)."""
    rng = np.random.default_rng(seed + 100)
    s = np.arange(0.0, length_m, step_m)
    elev = np.full_like(s, 320.0)
    for _ in range(6):
        wavelength = rng.uniform(800.0, 8000.0)
        amp = rng.uniform(5.0, 60.0) * wavelength / 8000.0
        elev += amp * np.sin(2.0 * np.pi * s / wavelength + rng.uniform(0.0, 2.0 * np.pi))
    return s, elev


def make_synthetic_lap(path: Path, duration_s: float = 5000.0, seed: int = 1) -> None:
    from evtorque.pipeline.dataset.drive import drive_to_frame
    from evtorque.pipeline.outputs import write_table
    from evtorque.vehicle import RouteProfile, load_vehicle_params, simulate_drive

    v_target = synthetic_target_speed(duration_s, seed)
    t_s = np.arange(v_target.size) * DT_S
    route = RouteProfile.from_elevation(*synthetic_elevation(seed))
    cols = simulate_drive(t_s, v_target, route, vehicle=load_vehicle_params())
    n = t_s.size
    road_class = np.where(v_target > 25.0, "highway", np.where(v_target > 15.0, "suburban",
                                                                "urban")).astype(object)
    df = drive_to_frame(cols, speed_limit_mps=np.full(n, np.nan), road_class=road_class)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_table(df, path, {"source": "synthetic-lap", "seed": str(seed), "sample_time_s": str(DT_S),
                           "kind": "dataset", "scenario": "null"})


def make_cycles(root: Path) -> dict[str, Path]:
    from evtorque.pipeline.jobs.generate import cycle

    out = {}
    for name in CYCLES:
        cycle(name, root / name)
        out[name] = root / name / "dataset.parquet"
    return out


# ----------------------------------------------------------------------------- speed figures
def sim_speed(model_dir: Path, data_path: Path) -> dict:
    from evtorque.ident.persist import load_model
    from evtorque.pipeline.jobs.identify import read_ident_dataset

    model = load_model(model_dir)
    data = read_ident_dataset(data_path, model.input_names_, model.output_name_).data
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        model.simulate(data)
        times.append(time.perf_counter() - t0)
    best = min(times)
    return {"samples": data.n_samples, "best_s": best, "samples_per_s": data.n_samples / best}


C_TIMER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "model.h"
int main(void)
{
    static double u[4096][EVT_NARX_N_INPUTS];
    evt_narx_state s;
    struct timespec a, b;
    double sink = 0.0;
    long i, n = 2000000;
    int j, k = 0;
    for (i = 0; i < 4096; ++i)
        for (j = 0; j < EVT_NARX_N_INPUTS; ++j)
            u[i][j] = 50.0 + 40.0 * ((i * 7 + j * 13) % 17) / 17.0;
    evt_narx_init(&s);
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (i = 0; i < n; ++i) {
        sink += evt_narx_step(&s, u[k]);
        k = (k + 1) & 4095;
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    printf("%.6f %g\n", ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec)) / n, sink);
    return 0;
}
"""


def c_latency(model_dir: Path) -> dict:
    from evtorque.pipeline.jobs.identify import export

    cc = shutil.which("cc")
    if cc is None:
        return {"error": "no C compiler"}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        export(model_dir, "c", tmp / "model.c")
        (tmp / "main.c").write_text(C_TIMER)
        subprocess.run([cc, "-std=c99", "-O2", "-o", str(tmp / "timer"), str(tmp / "main.c"),
                        str(tmp / "model.c"), "-lm"], check=True, capture_output=True)
        runs = [float(subprocess.run([str(tmp / "timer")], check=True, capture_output=True,
                                     text=True).stdout.split()[0]) for _ in range(3)]
    return {"ns_per_step": min(runs), "compiler": "cc -std=c99 -O2"}


# ----------------------------------------------------------------------------- main
def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", nargs="+", help="training datasets (default: a synthetic lap)")
    parser.add_argument("--val", nargs="+", help="validation datasets (default: "
                        "artemis-motorway130 made by pipeline.jobs.generate.cycle)")
    parser.add_argument("--out", help="output directory (default: a temporary one)")
    args = parser.parse_args(argv)

    from evtorque.pipeline.jobs.identify import evaluate, train

    keep = args.out is not None
    out = Path(args.out) if keep else Path(tempfile.mkdtemp(prefix="evtorque-bench-train-"))
    try:
        t0 = time.perf_counter()
        cycles = {} if args.val else make_cycles(out / "cycles")
        if args.data:
            train_paths = [Path(p) for p in args.data]
        else:
            train_paths = [out / "lap" / "dataset.parquet"]
            make_synthetic_lap(train_paths[0])
        val_paths = [Path(p) for p in args.val] if args.val else [cycles[VALIDATION]]
        data_wall_s = time.perf_counter() - t0
        print(f"datasets ready in {data_wall_s:.1f} s: train {[str(p) for p in train_paths]}")

        metrics = train(train_paths, val_paths, out / "model")
        others = [p for name, p in cycles.items() if name != VALIDATION]
        other_metrics = evaluate(out / "model", others, out / "eval", figures=False) if others \
            else {}
        speed = sim_speed(out / "model" / "narx", train_paths[0])
        latency = c_latency(out / "model")
    finally:
        if not keep:
            shutil.rmtree(out, ignore_errors=True)

    narx, linear = metrics["narx"], metrics["linear"]
    val_names = [k for k in narx if k != "train" and not k.startswith("train:")]
    val = narx[val_names[0]]
    checks = {
        "narx_fit_train_pct_min": narx["train"]["fit_sim_pct"] >= TARGETS["narx_fit_train_pct_min"],
        "narx_fit_val_pct_min": val["fit_sim_pct"] >= TARGETS["narx_fit_val_pct_min"],
        "narx_max_abs_err_train_nm_max":
            narx["train"]["max_abs_err_nm"] <= TARGETS["narx_max_abs_err_train_nm_max"],
        "narx_pearson_r_min": min(narx["train"]["pearson_r"], val["pearson_r"])
            >= TARGETS["narx_pearson_r_min"],
        "train_val_fit_gap_pct_max": abs(narx["train"]["fit_sim_pct"] - val["fit_sim_pct"])
            <= TARGETS["train_val_fit_gap_pct_max"],
        "train_wall_s_max": metrics["train_wall_s"] <= TARGETS["train_wall_s_max"],
        "linear_far_below_narx": linear["train"]["fit_sim_pct"] < narx["train"]["fit_sim_pct"] - 20,
    }
    result = {
        "train_datasets": [str(p) for p in train_paths] if args.data else ["synthetic-lap"],
        "validation": val_names,
        "train_wall_s": metrics["train_wall_s"],
        "structure": metrics["structure"],
        "best_check": metrics.get("best_check"),
        "metrics": {m: {**metrics[m], **{k: v for k, v in other_metrics.get(m, {}).items()}}
                    for m in ("linear", "narx")},
        "sim_speed": speed,
        "c_export": latency,
        "targets": TARGETS,
        "targets_met": checks,
        "python": sys.version.split()[0],
    }

    print(f"train wall time: {metrics['train_wall_s']:.1f} s "
          f"(NARX {metrics['structure']['narx']['n_params']} parameters)")
    for model in ("linear", "narx"):
        for name, m in result["metrics"][model].items():
            print(f"  {model:6s} {name:22s} fit_sim {m['fit_sim_pct']:7.2f} %  fit_1step "
                  f"{m['fit_1step_pct']:6.2f} %  rmse {m['rmse_nm']:6.3f} Nm  "
                  f"max|err| {m['max_abs_err_nm']:6.2f} Nm  r {m['pearson_r']:.5f}")
    print(f"numpy free run: {speed['samples_per_s']:,.0f} samples/s ({speed['samples']} samples "
          f"in {speed['best_s']:.3f} s)")
    if "ns_per_step" in latency:
        print(f"C export step: {latency['ns_per_step']:.1f} ns per sample")
    for key, ok in checks.items():
        print(f"  target {key}: {'met' if ok else 'NOT met'}")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2, default=float) + "\n")
    print(f"wrote {RESULTS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
