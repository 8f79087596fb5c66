"""`evtorque replay`: a vehicle model fed each log's own pedal and speed, against the log.

Per log (every segment replayed from its own start, never joined) and pooled over the logs: the
motor torque's ``fit_pct`` (NRMSE, as the NARX's), ``pearson_r``, ``max_abs_err_nm``,
``rmse_nm``, and where the log has a battery power the same for it (``battery_power``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from evtorque.ident.metrics import fit_pct, pearson_r
from evtorque.pipeline.calibration.logs import MeasuredLog, read_measured_logs
from evtorque.vehicle import VehicleParams, replay_vcu


def replay_log(log: MeasuredLog, vehicle: VehicleParams) -> dict[str, np.ndarray]:
    """The replay of every segment of `log`, concatenated: measured and modelled torque and power."""
    out = {k: [] for k in ("t_s", "torque_nm", "torque_model_nm", "battery_power_w", "battery_model_w", "segment")}
    for k, seg in enumerate(log.segments):
        res = replay_vcu(seg.t_s, np.clip(seg.pedal_pct, 0.0, 100.0), np.maximum(seg.speed_mps, 0.0), vehicle=vehicle,
                         omega_radps=seg.omega_radps, extra_power_w=seg.extra_power_w, soc_pct=seg.soc_pct,
                         initial_torque_nm=float(seg.torque_nm[0]),
                         brake_pct=None if seg.brake_pct is None else np.clip(np.nan_to_num(seg.brake_pct), 0, 100))
        out["t_s"].append(seg.t_s)
        out["torque_nm"].append(seg.torque_nm)
        out["torque_model_nm"].append(res["torque_nm"])
        out["battery_power_w"].append(seg.battery_power_w if seg.battery_power_w is not None
                                      else np.full(len(seg.t_s), np.nan))
        out["battery_model_w"].append(res["battery_power_w"])
        out["segment"].append(np.full(len(seg.t_s), k))
    return {k: np.concatenate(v) for k, v in out.items()}


def _figures(y, y_hat, unit: str) -> dict:
    ok = np.isfinite(y) & np.isfinite(y_hat)
    y, y_hat = y[ok], y_hat[ok]
    if y.size < 2 or np.std(y) == 0.0:
        return {"fit_pct": None, "pearson_r": None, f"max_abs_err_{unit}": None, f"rmse_{unit}": None,
                "samples": int(y.size)}
    err = y - y_hat
    return {"fit_pct": round(fit_pct(y, y_hat), 3), "pearson_r": round(pearson_r(y, y_hat), 5),
            f"max_abs_err_{unit}": round(float(np.max(np.abs(err))), 2),
            f"rmse_{unit}": round(float(np.sqrt(np.mean(err ** 2))), 3), "samples": int(y.size)}


def replay_metrics(run: dict[str, np.ndarray]) -> dict:
    """The torque figures (top level) and the battery power's (``battery_power``, or None)."""
    out = _figures(run["torque_nm"], run["torque_model_nm"], "nm")
    power = run["battery_power_w"]
    out["battery_power"] = _figures(power, run["battery_model_w"], "w") if np.isfinite(power).any() else None
    return out


def replay_logs(logs: list[MeasuredLog], vehicle: VehicleParams, roles: dict[str, str] | None = None) -> dict:
    """Replay every log; per-log figures (with the log's role) and pooled ones per role."""
    runs = {log.name: replay_log(log, vehicle) for log in logs}
    roles = roles or {}
    per_log = {}
    for log in logs:
        per_log[log.name] = {"role": roles.get(log.name, "replayed"), **replay_metrics(runs[log.name])}
    pooled = {}
    for role in sorted(set(p["role"] for p in per_log.values())):
        names = [n for n, p in per_log.items() if p["role"] == role]
        joined = {k: np.concatenate([runs[n][k] for n in names]) for k in runs[names[0]]}
        fits = [per_log[n]["fit_pct"] for n in names if per_log[n]["fit_pct"] is not None]
        rs = [per_log[n]["pearson_r"] for n in names if per_log[n]["pearson_r"] is not None]
        pooled[role] = {**replay_metrics(joined), "logs": len(names),
                        "median_fit_pct": round(float(np.median(fits)), 3) if fits else None,
                        "min_fit_pct": round(float(np.min(fits)), 3) if fits else None,
                        "median_pearson_r": round(float(np.median(rs)), 5) if rs else None,
                        "min_pearson_r": round(float(np.min(rs)), 5) if rs else None}
    return {"logs": per_log, "pooled": pooled, "runs": runs}


_CSV_KEYS = ("fit_pct", "pearson_r", "max_abs_err_nm", "rmse_nm", "samples")
_CSV_POWER = ("fit_pct", "pearson_r", "max_abs_err_w", "rmse_w")


def metrics_csv(result: dict) -> str:
    """One row per log and one per pooled role."""
    head = ["log", "role", *_CSV_KEYS, *(f"battery_{k}" for k in _CSV_POWER)]
    rows = [",".join(head)]

    def row(name, role, m):
        power = m.get("battery_power") or {}
        cells = [name, role, *(m.get(k) for k in _CSV_KEYS), *(power.get(k) for k in _CSV_POWER)]
        rows.append(",".join("" if c is None else str(c) for c in cells))

    for name, m in result["logs"].items():
        row(name, m["role"], m)
    for role, m in result["pooled"].items():
        row(f"pooled:{role}", role, m)
    return "\n".join(rows) + "\n"


def replay(vehicle, data, out_dir, *, overwrite: bool = False, plots: bool = True) -> dict:
    """`evtorque replay --vehicle FILE --data LOGS... --out DIR` -> metrics.json, metrics.csv."""
    from evtorque.pipeline.outputs import check_output_dir, relative_path, staged_output, write_json
    from evtorque.vehicle import load_vehicle_params

    car = vehicle if isinstance(vehicle, VehicleParams) else load_vehicle_params(str(vehicle))
    logs = read_measured_logs(data, car, what="--data")
    check_output_dir(out_dir, "replay", overwrite=overwrite, inputs=[log.path for log in logs])
    result = replay_logs(logs, car)
    runs = result.pop("runs")
    doc = {"replay": True, "vehicle": car.name, "vehicle_file": str(vehicle) if Path(str(vehicle)).suffix else None,
           **result, "figures": []}
    with staged_output(out_dir, "replay", overwrite=overwrite, inputs=[log.path for log in logs]) as stage:
        for name in doc["logs"]:
            doc["logs"][name]["path"] = relative_path(next(lg.path for lg in logs if lg.name == name), out_dir)
        if doc["vehicle_file"]:
            doc["vehicle_file"] = relative_path(doc["vehicle_file"], out_dir)
        if plots:
            from evtorque.pipeline.calibration.figures import replay_figure

            worst = min(doc["logs"], key=lambda n: doc["logs"][n]["fit_pct"] if doc["logs"][n]["fit_pct"]
                        is not None else 1e9)
            doc["figures"].append(replay_figure(worst, runs[worst], stage / "replay_worst.png").name)
        write_json(stage / "metrics.json", doc)
        (stage / "metrics.csv").write_text(metrics_csv(doc))
    return doc
