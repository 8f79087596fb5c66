"""Benchmark: a lap on a slippery surface against the dry lap of the same scenario and seed.

    .venv/bin/python bench/surfaces.py [DRY_DIR SURFACE_DIR]

Without folders it generates rwd_loop seed 0 dry and on snow (about two minutes). Prints and writes
bench/results/surfaces.json: lap times, the lap time the lower speeds explain (every moving row of
the dry lap at its speed times the surface's speed ratio on that road: the speed factor, or the
cap over the limit the dry ego drove at, `pipeline.scenario.surface.adaptation`; stops as on the
dry lap), traction-control episodes at launches and on climbs, wheel slip, teleports, collisions
and the physics check (issue 18's snow-lap target).
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

BENCH = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != BENCH]

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from evtorque.pipeline.scenario.surface import adaptation  # noqa: E402
from evtorque.vehicle import load_vehicle_params, top_speed_mps  # noqa: E402


def explained_lap_s(dry_trace: pd.DataFrame, friction: float, top_mps: float) -> dict:
    """The dry lap's rows driven at the surface's speeds: a moving row at min(its dry speed, the
    surface's speed of its road: the limit (or the car's top speed) times the speed factor, at most
    the cap) takes dt x v_dry / v_surface; where the dry ego was slower anyway (traffic, junctions)
    nothing changes; stops take what they took. Gentler starts are not in it."""
    factor, cap_kmh, _, _ = adaptation(friction)
    v = dry_trace["speed_mps"].to_numpy()
    limit = np.minimum(dry_trace["speed_limit_mps"].to_numpy(), top_mps)
    v_road = np.minimum(factor * limit, cap_kmh / 3.6)
    dt = float(dry_trace["t_s"].iloc[1] - dry_trace["t_s"].iloc[0])
    moving = v > 0.1
    stretch = v[moving] / np.minimum(v[moving], v_road[moving])
    return {"moving_s": round(float(moving.sum() * dt), 1),
            "moving_on_surface_s": round(float((dt * stretch).sum()), 1),
            "stopped_s": round(float((~moving).sum() * dt), 1),
            "explained_lap_s": round(float((dt * stretch).sum() + (~moving).sum() * dt), 1)}


def main(dry_dir: Path, road_dir: Path) -> dict:
    dry, road = (json.loads((d / "summary.json").read_text()) for d in (dry_dir, road_dir))
    trace = pd.read_parquet(dry_dir / "trace.parquet")
    df = pd.read_parquet(road_dir / "dataset.parquet")
    mu = road["surface"]["lap_friction"]
    top = float(top_speed_mps(load_vehicle_params(road["vehicle"])))
    expl = explained_lap_s(trace, mu, top)
    on_climb = df["grade_pct"] >= 3.0
    figures = {
        "scenario": road["scenario"], "seed": road["seed"], "surface": road["surface"]["lap"], "friction": mu,
        "dry_lap_s": dry["duration_s"], "surface_lap_s": road["duration_s"],
        "longer_pct": round(100.0 * (road["duration_s"] / dry["duration_s"] - 1.0), 1), **expl,
        "explained_longer_pct": round(100.0 * (expl["explained_lap_s"] / dry["duration_s"] - 1.0), 1),
        "teleports": road["teleports"], "collisions": road["collisions"], "physics_ok": road["physics"]["ok"],
        "tracking_rmse_mps": road["tracking_rmse_mps"], "behind_max_mps": road["physics"]["behind_max_mps"],
        "tyre_use_max": road["physics"]["tyre_use_max"],
        "tcs_active_s": road["surface"]["tcs_active_s"], "tcs_episodes": road["surface"]["tcs_episodes"],
        "tcs_episodes_launch": road["surface"]["tcs_episodes_launch"],
        "tcs_episodes_climb": road["surface"]["tcs_episodes_climb"],
        "tcs_active_on_climbs_s": round(float((df["tcs_active"] & on_climb).sum()) * 0.1, 1),
        "wheel_slip_abs_max_pct": road["surface"]["wheel_slip_abs_max_pct"],
        "torque_max_nm": road["torque_max_nm"], "dry_torque_max_nm": dry["torque_max_nm"],
        "pedal_max_pct": road["pedal_max_pct"],
    }
    out = BENCH / "results"
    out.mkdir(exist_ok=True)
    (out / "surfaces.json").write_text(json.dumps(figures, indent=2))
    for key, value in figures.items():
        print(f"{key}: {value}")
    return figures


if __name__ == "__main__":
    if len(sys.argv) == 3:
        main(Path(sys.argv[1]), Path(sys.argv[2]))
    else:
        from evtorque.pipeline.jobs.generate import generate

        with tempfile.TemporaryDirectory() as tmp:
            generate("rwd_loop", 0, Path(tmp) / "dry")
            generate("rwd_loop", 0, Path(tmp) / "snow", surface="snow")
            main(Path(tmp) / "dry", Path(tmp) / "snow")
