"""Benchmark: driver + VCU + BEV over a 5600 s trace at a 10 ms internal step (issue 3).

The trace is a deterministic synthetic lap of the paper's length (city, suburban and highway
speeds with stops, on a hilly road to more than 400 m), or, with ``--dataset PATH``, the
``t_s``/``v_target_mps``/``distance_m``/``grade_pct``/``elevation_m`` columns of a dataset written
by ``evtorque generate``. Measures

- the cold numba compile time (a fresh interpreter with an empty ``NUMBA_CACHE_DIR``),
- the first call in this process (loading the on-disk cache, or compiling),
- the wall time of the simulation itself (best and median of ``--repeat`` runs) and steps/s.

Prints the figures and writes bench/results/vehicle.json. Target: under 2 s for the lap
(560,000 steps) on one core.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# this file is named like the `vehicle` package: keep bench/ off the import path
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

import numpy as np  # noqa: E402

from evtorque import vehicle  # noqa: E402
from evtorque.vehicle.synthetic import synthetic_route, synthetic_speed_trace  # noqa: E402

DURATION_S = 5600.0
DT_S = 0.1
INTERNAL_STEP_S = 0.01

_COLD_PROBE = """
import time, numpy as np
from evtorque import vehicle
p = vehicle.load_vehicle_params()
t = np.arange(50) * 0.1
start = time.perf_counter()
vehicle.simulate_drive(t, np.full(50, 5.0), vehicle=p)
print(time.perf_counter() - start)
"""


def cold_compile_s() -> float:
    """First-call time in a fresh interpreter whose numba cache directory is empty, s."""
    with tempfile.TemporaryDirectory() as cache_dir:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
        done = subprocess.run([sys.executable, "-c", _COLD_PROBE], env=env, cwd=cache_dir, capture_output=True,
                              text=True, check=True, timeout=600)
    return float(done.stdout.strip().splitlines()[-1])


def load_trace(dataset: str | None):
    if dataset is None:
        t, v_target = synthetic_speed_trace(DURATION_S, DT_S, seed=0)
        return t, v_target, synthetic_route(250000.0, seed=0), "synthetic lap (seed 0)"
    import pandas as pd

    frame = pd.read_parquet(dataset, columns=["t_s", "v_target_mps", "distance_m", "grade_pct", "elevation_m"])
    s, first = np.unique(frame["distance_m"].to_numpy(), return_index=True)
    route = vehicle.RouteProfile(s, frame["grade_pct"].to_numpy()[first], frame["elevation_m"].to_numpy()[first])
    return frame["t_s"].to_numpy(), frame["v_target_mps"].to_numpy(), route, str(dataset)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", help="Parquet dataset whose target trace and route to drive")
    parser.add_argument("--repeat", type=int, default=5, help="timed runs (default 5)")
    parser.add_argument("--out", default=str(_HERE / "results" / "vehicle.json"))
    args = parser.parse_args()

    params = vehicle.load_vehicle_params()
    t, v_target, route, source = load_trace(args.dataset)
    n_steps = int(round((t[-1] - t[0]) / INTERNAL_STEP_S))

    compile_s = cold_compile_s()
    start = time.perf_counter()
    out = vehicle.simulate_drive(t[:50], v_target[:50], route, vehicle=params)
    first_call_s = time.perf_counter() - start

    walls = []
    for _ in range(args.repeat):
        start = time.perf_counter()
        out = vehicle.simulate_drive(t, v_target, route, vehicle=params, internal_step_s=INTERNAL_STEP_S)
        walls.append(time.perf_counter() - start)
    wall_s = min(walls)

    # how nonlinear the pedal -> torque relation is: a static linear fit of the torque
    y = out["torque_nm"]
    x = np.column_stack([np.ones(t.size), out["pedal_pct"], out["omega_radps"], out["vx_mps"]])
    coef, *_ = np.linalg.lstsq(x, y, rcond=None)
    linear_fit_pct = 100.0 * (1.0 - np.linalg.norm(y - x @ coef) / np.linalg.norm(y - y.mean()))

    result = {
        "source": source,
        "vehicle": params.name,
        "duration_s": float(t[-1] - t[0]),
        "samples": int(t.size),
        "internal_step_s": INTERNAL_STEP_S,
        "internal_steps": n_steps,
        "numba_cold_compile_s": round(compile_s, 3),
        "first_call_s": round(first_call_s, 3),
        "wall_s": round(wall_s, 4),
        "wall_median_s": round(float(np.median(walls)), 4),
        "steps_per_s": round(n_steps / wall_s),
        "target_wall_s": 2.0,
        "meets_target": bool(wall_s < 2.0),
        "tracking_rmse_mps": round(float(np.sqrt(np.mean((out["vx_mps"] - v_target) ** 2))), 4),
        "distance_m": round(float(out["distance_m"][-1]), 1),
        "elevation_min_m": round(float(out["elevation_m"].min()), 1),
        "elevation_max_m": round(float(out["elevation_m"].max()), 1),
        "pedal_max_pct": round(float(out["pedal_pct"].max()), 2),
        "torque_max_nm": round(float(out["torque_nm"].max()), 2),
        "omega_max_radps": round(float(out["omega_radps"].max()), 1),
        "vx_max_mps": round(float(out["vx_mps"].max()), 2),
        "soc_end_pct": round(float(out["soc_pct"][-1]), 2),
        "static_linear_fit_pct": round(float(linear_fit_pct), 2),
        "cpu_count": os.cpu_count(),
    }
    path = Path(args.out)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result, indent=2) + "\n")
    print(f"driver + BEV, {result['duration_s']:.0f} s trace ({source}), {n_steps:,} steps of {INTERNAL_STEP_S} s")
    print(f"  numba cold compile   {compile_s:8.2f} s   (excluded)")
    print(f"  first call (cache)   {first_call_s:8.2f} s   (excluded)")
    print(f"  wall                 {wall_s:8.3f} s   best of {args.repeat} (median {np.median(walls):.3f} s)"
          f"   target < 2 s: {'ok' if wall_s < 2.0 else 'MISSED'}")
    print(f"  steps per second     {n_steps / wall_s:12,.0f}")
    print(f"  tracking RMSE {result['tracking_rmse_mps']} m/s, pedal max {result['pedal_max_pct']} %, "
          f"torque max {result['torque_max_nm']} Nm, static linear fit {result['static_linear_fit_pct']} %")
    print(f"  wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
