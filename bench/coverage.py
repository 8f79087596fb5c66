"""Benchmark: coverage analysis of 1,000,000 rows on the default grid (issue 5).

Builds a synthetic dataset of 1,000,000 rows at 0.1 s (about 18 laps of the paper's 5600 s
route): a smooth random speed trace, a pedal random walk with kick-downs, omega from the speed
through the gear, and the moment from the steady-state pedal map plus noise. Times
`pipeline.coverage.analysis.coverage(..., figures=False)` (reading the Parquet file, binning, reachable
region, gaps, JSON) and reports wall time and peak memory; writes bench/results/coverage.json.
Target: under 2 s on one core.
"""

from __future__ import annotations

import json
import resource
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

# this file is named like the `coverage` package numba looks for; keep bench/ off the import path
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from evtorque.pipeline.coverage.analysis import coverage  # noqa: E402
from evtorque.pipeline.dataset.drive import DATASET_COLUMNS  # noqa: E402
from evtorque.vehicle import load_vehicle_params, pedal_torque_request_nm, torque_envelope_nm  # noqa: E402

N_ROWS = 1_000_000


def synthetic_frame(n: int, seed: int = 0) -> pd.DataFrame:
    """A driving-like table with all spec columns (values plausible, not simulated)."""
    vehicle = load_vehicle_params()
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.1
    # speed: sum of slow sinusoids with random phases, 0..40 m/s
    vx = np.zeros(n)
    for period, amp in ((5600.0, 14.0), (900.0, 7.0), (120.0, 4.0), (31.0, 1.5)):
        vx += amp * np.sin(2 * np.pi * t / period + rng.uniform(0, 2 * np.pi))
    vx = np.clip(vx + 14.0, 0.0, 40.0)
    pedal = np.clip(np.cumsum(rng.normal(0.0, 1.5, n)) % 140.0 - 20.0, 0.0, 100.0)
    kick = rng.random(n) < 0.002
    pedal[(np.flatnonzero(kick)[:, None] + np.arange(30)[None, :]) % n] = 100.0
    omega = vx * vehicle.gear_ratio / vehicle.wheel_radius_m
    torque = pedal_torque_request_nm(pedal, omega, vehicle) + rng.normal(0.0, 2.0, n)
    torque = np.clip(torque, 0.0, torque_envelope_nm(omega, vehicle))
    grade = 4.0 * np.sin(2 * np.pi * t / 400.0)
    cols = {name: np.zeros(n) for name in DATASET_COLUMNS}
    cols.update(t_s=t, vx_mps=vx, pedal_pct=pedal, omega_radps=omega, torque_nm=torque, torque_demand_nm=torque,
                v_target_mps=vx, grade_pct=grade, distance_m=np.cumsum(vx) * 0.1,
                speed_limit_mps=np.full(n, 27.8), road_class=np.full(n, "urban"), soc_pct=np.full(n, 80.0))
    return pd.DataFrame(cols)


def main() -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench" / "dataset.parquet"
        path.parent.mkdir()
        synthetic_frame(N_ROWS).to_parquet(path)
        coverage(path, Path(tmp) / "warm", figures=False)  # numba kernels compiled / cached
        rss_before_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        t0 = time.perf_counter()
        summary = coverage(path, Path(tmp) / "out", figures=False)
        wall = time.perf_counter() - t0
        tracemalloc.start()
        coverage(path, Path(tmp) / "out2", figures=False)
        _, peak_traced = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        rss_after_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    figures = {
        "rows": N_ROWS, "grid_shape": summary["grid_shape"], "reachable_bins": summary["reachable_bins"],
        "visited_bins": summary["visited_bins"], "coverage_pct": summary["coverage_pct"],
        "gaps_total": summary["gaps_total"], "wall_s": round(wall, 3), "target_wall_s": 2.0,
        "peak_python_alloc_mib": round(peak_traced / 2**20, 1),
        "process_peak_rss_mib": round(max(rss_before_kib, rss_after_kib) / 1024, 1),
        "python": sys.version.split()[0],
    }
    out = Path(__file__).resolve().parent / "results" / "coverage.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(figures, indent=2) + "\n")
    return figures


if __name__ == "__main__":
    for key, value in main().items():
        print(f"{key}: {value}")
