"""Benchmark: the default lap end to end (SUMO + driver + BEV + Parquet) against bare SUMO.

Prints and writes bench/results/generate.json: wall time, peak memory (this process and the
SUMO worker), and the ratio to the bare `sumo` binary on the same lap, measured in the same run.
Targets (issue 4): at most 1.5 x the bare SUMO time, peak memory under 1 GiB.
"""

from __future__ import annotations

import importlib.util
import json
import resource
import sys
import tempfile
import time
from pathlib import Path

# bench/ holds scripts named like the packages (vehicle.py, coverage.py): keep it off the path
BENCH = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != BENCH]
_spec = importlib.util.spec_from_file_location("bench_sumo_trace", BENCH / "sumo_trace.py")
_sumo_trace = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_sumo_trace)
bare_replay_command, timed = _sumo_trace.bare_replay_command, _sumo_trace.timed  # the bare SUMO floor

from evtorque.pipeline.jobs.generate import generate  # noqa: E402
from evtorque.pipeline.scenario.model import DEFAULT_SCENARIO, build_scenario, resolve_scenario  # noqa: E402
from evtorque.pipeline.sumo.trace import make_request  # noqa: E402
from evtorque.vehicle import DEFAULT_VEHICLE, load_vehicle_params, top_speed_mps  # noqa: E402


def main(seed: int = 0, repeats: int = 3) -> dict:
    """generate and the bare replay of the same lap in turn, `repeats` times; best of each."""
    built = build_scenario(resolve_scenario(DEFAULT_SCENARIO))
    params = load_vehicle_params(DEFAULT_VEHICLE)
    # the very request generate makes (the ego's top speed is the car's), recording the traffic
    req = make_request(built, seed, record_replay=True, ego_max_speed_mps=round(float(top_speed_mps(params)), 3))
    walls, bares = [], []
    with tempfile.TemporaryDirectory() as tmp:
        cmd = bare_replay_command(req, tmp)
        # warm-up: numba compile cache, imports (a user's second run is what this measures)
        generate(DEFAULT_SCENARIO, seed, Path(tmp) / "warm", duration_s=20.0)
        for i in range(repeats):
            bares.append(timed(cmd))
            t0 = time.perf_counter()
            summary = generate(DEFAULT_SCENARIO, seed, Path(tmp) / f"lap{i}")
            walls.append(time.perf_counter() - t0)
    wall, bare = min(walls), min(bares)
    self_peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    child_peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
    figures = {
        "scenario": DEFAULT_SCENARIO, "seed": seed, "samples": summary["samples"],
        "wall_s": round(wall, 3), "wall_s_all": [round(w, 3) for w in walls], "sumo_wall_s": summary["sumo_wall_s"],
        "bare_sumo_wall_s": round(bare, 3), "bare_sumo_wall_s_all": [round(b, 3) for b in bares],
        "ratio_to_bare_sumo": round(wall / bare, 3),
        "peak_rss_mib_main": round(self_peak, 1), "peak_rss_mib_sumo_worker": round(child_peak, 1),
        "tracking_rmse_mps": summary["tracking_rmse_mps"], "pedal_max_pct": summary["pedal_max_pct"],
        "torque_max_nm": summary["torque_max_nm"], "omega_max_radps": summary["omega_max_radps"],
        "targets": {"ratio_to_bare_sumo": 1.5, "peak_rss_mib": 1024},
    }
    out = Path(__file__).resolve().parent / "results"
    out.mkdir(exist_ok=True)
    (out / "generate.json").write_text(json.dumps(figures, indent=2) + "\n")
    print("--- generate")
    for key, value in figures.items():
        print(f"{key}: {value}")
    return figures


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 0)
