"""Benchmark (analysis): trained torque models on laps of other surfaces, and where their error is.

    .venv/bin/python bench/surface_models.py MODEL_DIR DATASET...

For each dataset: the NARX's free-run fit and max |error|, the max |error| while traction control
acts and while it does not, and (for a model without road_friction among its inputs) the same
NARX with its output held at the traction-control torque limit of the road inside its recursion,
u mu Fz r / (i eta (1 - k_J)) with Fz the driven axle's load under the grade and the acceleration
(from the vehicle speed): what a model structure with the tyres' saturation would add. Writes
bench/results/surface_models.json.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != BENCH]

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from ident.metrics import fit_pct  # noqa: E402
from ident.regressors import initial_history  # noqa: E402
from pipeline.jobs.identify import _load_models, read_ident_dataset  # noqa: E402
from vehicle import load_vehicle_params  # noqa: E402
from vehicle.constants import GRAVITY_MPS2  # noqa: E402


def traction_limit_nm(df: pd.DataFrame, p) -> np.ndarray:
    """Motor moment at which the driven (front) tyres reach u mu Fz, Fz with the load transfer."""
    theta = np.arctan(df["grade_pct"].to_numpy() / 100.0)
    accel = np.gradient(df["vx_mps"].to_numpy(), df["t_s"].to_numpy())
    h_l = p.cg_height_m / p.wheelbase_m
    fz = p.mass_kg * (GRAVITY_MPS2 * (p.front_axle_share * np.cos(theta) - h_l * np.sin(theta)) - accel * h_l)
    k_j = p.driven_inertia_kg_m2 / p.wheel_radius_m ** 2 / p.mass_equivalent_kg
    force = p.vcu_tcs_friction_use * p.tyre_friction_coef * df["road_friction"].to_numpy() * fz / (1.0 - k_j)
    return force * p.wheel_radius_m / (p.gear_ratio * p.gear_efficiency)


def saturated_free_run(model, data, limit_nm: np.ndarray) -> np.ndarray:
    """The NARX's free run (as `ident.network.free_run`) with each output held at the limit."""
    xu, y_n = model._normalised(data)
    w, na = model.orders_.window, model.orders_.na
    p, s = model.params_, model.scaler_
    limit = (np.asarray(limit_nm)[w:] - s.y_mean) / s.y_std
    hist = np.array(initial_history(y_n, model.orders_), dtype=float)
    ext = p.offset + xu @ p.linear[na:]
    pre = xu @ p.hidden_weight[na:] + p.hidden_bias
    out = np.empty(len(ext))
    for t in range(len(ext)):
        z = pre[t] + hist @ p.hidden_weight[:na]
        y = min(ext[t] + hist @ p.linear[:na] + (1.0 / (1.0 + np.exp(-z))) @ p.output_weight, limit[t])
        hist[1:] = hist[:-1]
        hist[0] = y
        out[t] = y
    full = np.array(data.y, dtype=float)
    full[w:] = s.y_inverse(out)
    return full


def main(model_dir: str, paths: list[str]) -> dict:
    narx = _load_models(model_dir)["narx"]
    car = load_vehicle_params("leaf_2011")
    w = narx.window_
    figures = {"model": model_dir, "inputs": list(narx.input_names_), "datasets": {}}
    for path in paths:
        df = pd.read_parquet(path)
        data = read_ident_dataset(path, narx.input_names_, narx.output_name_).data
        y, sim = data.y, narx.simulate(data)
        err = np.abs(sim - y)[w:]
        tcs = df["tcs_active"].to_numpy()[w:]
        rec = {"road_friction": sorted(set(df["road_friction"].round(4))), "tcs_active_pct": round(100 * tcs.mean(), 2),
               "fit_sim_pct": round(fit_pct(y[w:], sim[w:]), 2), "max_abs_err_nm": round(float(err.max()), 2),
               "max_abs_err_tcs_nm": round(float(err[tcs].max()), 2) if tcs.any() else None,
               "max_abs_err_no_tcs_nm": round(float(err[~tcs].max()), 2)}
        if "road_friction" not in narx.input_names_:
            sat = saturated_free_run(narx, data, traction_limit_nm(df, car))
            rec["saturated_fit_sim_pct"] = round(fit_pct(y[w:], sat[w:]), 2)
            rec["saturated_max_abs_err_nm"] = round(float(np.max(np.abs(sat - y)[w:])), 2)
        figures["datasets"][path] = rec
        print(path, json.dumps(rec), flush=True)
    out = BENCH / "results"
    out.mkdir(exist_ok=True)
    (out / "surface_models.json").write_text(json.dumps(figures, indent=2))
    return figures


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
