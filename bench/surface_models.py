"""Benchmark (analysis): trained torque models on laps of other surfaces, and where their error is.

    .venv/bin/python bench/surface_models.py MODEL_DIR DATASET...

For each dataset: the NARX's free-run fit and max |error|, and the max |error| and the share of
the squared error while traction control acts, in the ten samples after it lets go (where the
motor leaves the tyres' limit) and elsewhere. For a model without road_friction among its inputs
also the same NARX with its output held at the tyres' limit of the data's car
(`ident.derived.TyreLimit` at the dataset's friction, speed and acceleration; its uncut output fed
back, as a model with the limit does): what the limit alone adds to a model trained without it.
Writes bench/results/surface_models.json.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != BENCH]

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from evtorque.ident import network  # noqa: E402
from evtorque.ident.derived import TyreLimit  # noqa: E402
from evtorque.ident.metrics import fit_pct  # noqa: E402
from evtorque.ident.regressors import initial_history  # noqa: E402
from evtorque.pipeline.jobs.identify import _load_models, read_ident_dataset  # noqa: E402

EXIT_SAMPLES = 10


def limited_free_run(model, data, df: pd.DataFrame, tyres: TyreLimit) -> np.ndarray:
    """The NARX's free run with its output held at the tyres' limit (uncut output fed back)."""
    xu, y_n = model._normalised(data)
    w, s = model.orders_.window, model.scaler_
    lo, hi = tyres.bounds_of(df["road_friction"].to_numpy()[w - 1:], df["vx_mps"].to_numpy()[w - 1:],
                             model.sample_time_s_)
    sim = network.free_run(model.params_, xu, initial_history(y_n, model.orders_),
                           ((lo - s.y_mean) / s.y_std, (hi - s.y_mean) / s.y_std))
    full = np.array(data.y, dtype=float)
    full[w:] = s.y_inverse(sim)
    return full


def error_split(err: np.ndarray, tcs: np.ndarray) -> dict:
    """Max |error| and share of the squared error: traction control, the samples after it, the rest."""
    after = np.zeros_like(tcs)
    ends = np.flatnonzero(tcs[:-1] & ~tcs[1:]) + 1
    for k in ends:
        after[k:k + EXIT_SAMPLES] = True
    after &= ~tcs
    sse = float(np.sum(err ** 2)) or 1.0
    out = {}
    for name, m in (("tcs", tcs), ("after_tcs", after), ("elsewhere", ~tcs & ~after)):
        out[name] = {"samples": int(m.sum()), "max_abs_err_nm": round(float(err[m].max()), 2) if m.any() else None,
                     "sse_share_pct": round(100.0 * float(np.sum(err[m] ** 2)) / sse, 1)}
    return out


def main(model_dir: str, paths: list[str]) -> dict:
    narx = _load_models(model_dir)["narx"]
    w = narx.window_
    figures = {"model": model_dir, "inputs": list(narx.input_names_), "datasets": {}}
    for path in paths:
        df = pd.read_parquet(path)
        ds = read_ident_dataset(path, narx.input_names_, narx.output_name_)
        data = ds.data
        y, sim = data.y, narx.simulate(data)
        err = np.abs(sim - y)[w:]
        tcs = df["tcs_active"].to_numpy()[w:]
        rec = {"road_friction": sorted(set(df["road_friction"].round(4))), "tcs_active_pct": round(100 * tcs.mean(), 2),
               "fit_sim_pct": round(fit_pct(y[w:], sim[w:]), 2), "max_abs_err_nm": round(float(err.max()), 2),
               "where": error_split(err, tcs)}
        if "road_friction" not in narx.input_names_:
            tyres = TyreLimit.from_vehicle(json.loads(ds.meta["vehicle"]))
            held = limited_free_run(narx, data, df, tyres)
            rec["with_tyre_limit"] = {"fit_sim_pct": round(fit_pct(y[w:], held[w:]), 2),
                                      "max_abs_err_nm": round(float(np.max(np.abs(held - y)[w:])), 2)}
        figures["datasets"][path] = rec
        print(path, json.dumps(rec), flush=True)
    out = BENCH / "results"
    out.mkdir(exist_ok=True)
    (out / "surface_models.json").write_text(json.dumps(figures, indent=2))
    return figures


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
