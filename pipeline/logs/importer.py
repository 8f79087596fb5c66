"""`evtorque log import`: logger exports of a real car as evtorque datasets, and logs.json.

Every log is read, its signals found and checked (:mod:`pipeline.logs.checks`) before anything
is written; a log that cannot be read ends the import with one line naming the file and the
column. What is written, per log ``<out>/<log>/dataset.parquet``:

- the columns the logger recorded, under the dataset contract's names (``t_s``, ``vx_mps``,
  ``pedal_pct``, ``torque_nm``; ``brake_pct``, ``soc_pct`` where recorded) and measured extras
  (``accel_mps2``, ``battery_voltage_v``, ``hvac_power_w``);
- columns derived from them, named in the metadata's ``derived``: ``omega_radps`` from the speed
  through the car's reduction and rolling radius (where the log has no motor speed),
  ``distance_m`` (the integrated speed), ``elevation_m`` and ``grade_pct`` (the elevation channel
  cleaned along the distance, :mod:`pipeline.logs.profile`; absent where the channel is flat or
  not measured), ``battery_power_w`` (voltage x current, positive when discharging);
- ``segment``: the runs of rows left after the cuts, each on an even time grid; rows that were
  cut are not in the file. Columns the log lacks are absent, never invented.
The input files are only read (their SHA-256 is recorded).
"""

from __future__ import annotations

import glob
import json
import logging
import os
import time
from pathlib import Path

import numpy as np
import pandas as pd

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.logs.checks import CheckResult, check_log
from evtorque.pipeline.logs.profile import grade_from_elevation
from evtorque.pipeline.logs.signals import SignalSet, choose_signals
from evtorque.pipeline.logs.table import read_log_table
from evtorque.pipeline.timegrid import GRID_TOLERANCE

_log = logging.getLogger(__name__)

LOG_SUFFIXES = (".csv", ".txt", ".tsv", ".dat", ".log")
COMPRESSED = (".gz", ".bz2", ".xz")


def import_info(meta: dict) -> dict:
    """What the import recorded in a dataset's metadata (``log``: the file, its columns, the
    ``derived`` ones and how, the cuts); {} for a dataset that no log import wrote."""
    try:
        info = json.loads(meta.get("log") or "{}")
    except (TypeError, ValueError):
        return {}
    return info if isinstance(info, dict) else {}


def log_paths(items) -> list[Path]:
    """The log files named by command-line items (files, folders of logs, globs), each once."""
    found: list[Path] = []
    for item in items or []:
        text = os.fspath(item)
        if not text.strip():
            raise InputError("log file '': empty; expected the path of a logger export, a folder or a glob")
        path = Path(text)
        if path.is_dir():
            files = sorted(p for p in path.iterdir() if p.is_file() and is_log_name(p.name))
            if not files:
                raise InputError(f"{path}: no log file in this folder; expected files named *.csv, *.csv.gz, "
                                 "*.txt or *.tsv (compressed or not)")
            found += files
        elif path.exists():
            found.append(path)
        elif any(c in text for c in "*?["):
            matches = sorted(Path(p) for p in glob.glob(text, recursive=True))
            if not matches:
                raise InputError(f"{text}: the pattern matches no file; expected logger exports")
            found += matches
        else:
            raise InputError(f"{text}: no such file or folder; expected a logger export (CSV, optionally "
                             "compressed), a folder of them or a glob")
    if not found:
        raise InputError("logs: none given; expected one or more logger exports")
    return list(dict.fromkeys(found))


def is_log_name(name: str) -> bool:
    """A file name a log export has (``.csv``, ``.txt``, ... or one of them compressed)."""
    low = name.lower()
    for c in COMPRESSED:
        if low.endswith(c):
            low = low[: -len(c)]
    return low.endswith(LOG_SUFFIXES)


def log_name(path: Path) -> str:
    """``TripA01.csv.gz`` -> ``TripA01``."""
    name = path.name
    low = name.lower()
    for c in COMPRESSED:
        if low.endswith(c):
            name, low = name[: -len(c)], low[: -len(c)]
    for s in LOG_SUFFIXES:
        if low.endswith(s):
            name = name[: -len(s)]
    return name or path.stem


def read_log(path, vehicle, *, columns=None, units=None) -> tuple[pd.DataFrame, dict]:
    """One log as a dataset table and its report (see the module docstring).

    Raises
    ------
    InputError
        The file cannot be read, a required signal is missing, a unit is unknown, or nothing
        is left after the checks.
    """
    table = read_log_table(path)
    sig = choose_signals(table, columns=columns, units=units)
    t = sig["time"]
    v = sig["speed"]
    from evtorque.vehicle import top_speed_mps

    top = min(top_speed_mps(vehicle), vehicle.vcu_speed_limiter_mps)
    checks = check_log(t, v, sig["pedal"], sig["torque"], top_speed_mps=top,
                       torque_peak_nm=vehicle.motor_torque_peak_nm,
                       elevation_m=sig["elevation"] if "elevation" in sig else None)
    if not checks.keep.any():
        longest = max(checks.cuts, key=lambda c: c.stop - c.start) if checks.cuts else None
        why = (f" (the longest cut: {longest.signal} for {(longest.stop - longest.start) * checks.dt_s:.1f} s: "
               f"{longest.reason})" if longest else "")
        raise InputError(f"{table.path}: nothing left after the checks{why}; expected at least one stretch of "
                         "valid time, speed, pedal and torque")
    frame, derived, extra = _dataset_frame(sig, checks, vehicle)
    kept = checks.keep
    moving = np.nan_to_num(v) > 1.0
    report = {
        "name": log_name(Path(path)),
        "dialect": table.dialect,
        "rows": int(len(t)),
        "sample_time_s": checks.dt_s,
        "duration_s": float(np.nanmax(t) - np.nanmin(t)),
        "kept_rows": int(kept.sum()),
        "kept_share_pct": 100.0 * float(kept.mean()),
        "kept_moving_share_pct": 100.0 * float((kept & moving).sum() / max(moving.sum(), 1)),
        "segments": int(checks.segment.max() + 1),
        "columns": sig.mapping(),
        "derived": derived,
        "notes": sig.notes + [f"{sig.signals[k].bad_cells} cells of {sig.signals[k].column!r} are not numbers "
                              f"(first at line {table.line(sig.signals[k].first_bad_row)})"
                              for k in sig.signals if sig.signals[k].bad_cells],
        "cuts": [c.as_dict(t) for c in checks.cuts],
        "cut_seconds_by_signal": _cut_seconds(checks),
        "time_breaks": checks.breaks,
        **extra,
    }
    return frame, report


def _cut_seconds(checks: CheckResult) -> dict[str, float]:
    """Seconds cut per ``signal:kind`` (``torque:range``, ``torque:follow``, ``speed:frozen``, ...)."""
    out: dict[str, float] = {}
    for c in checks.cuts:
        key = f"{c.signal}:{c.kind}"
        out[key] = out.get(key, 0.0) + (c.stop - c.start) * checks.dt_s
    return {k: round(v, 1) for k, v in sorted(out.items())}


def _dataset_frame(sig: SignalSet, checks: CheckResult, vehicle) -> tuple[pd.DataFrame, dict, dict]:
    """The dataset rows (kept rows on even grids per segment), what was derived, and the figures."""
    dt = checks.dt_s
    t = sig["time"].copy()
    v_all = np.clip(np.nan_to_num(sig["speed"]), 0.0, None)
    # distance along the whole log (cut rows too: the car drove them), then the profile along it
    ds = np.concatenate([[0.0], 0.5 * (v_all[1:] + v_all[:-1]) * np.clip(np.nan_to_num(np.diff(t)), 0.0, None)])
    distance = np.cumsum(ds)
    derived: dict[str, str] = {"distance_m": "integral of vx_mps over the log's time (trapezoid)"}
    extra: dict = {"distance_m": float(distance[-1])}
    cols: dict[str, np.ndarray] = {}
    cols["vx_mps"] = sig["speed"]
    cols["pedal_pct"] = np.clip(sig["pedal"], 0.0, 100.0)
    cols["torque_nm"] = sig["torque"]
    if "motor_speed" in sig:
        cols["omega_radps"] = sig["motor_speed"]
    else:
        cols["omega_radps"] = v_all * vehicle.gear_ratio / vehicle.wheel_radius_m
        derived["omega_radps"] = (f"vx_mps x gear_ratio {vehicle.gear_ratio:g} / wheel_radius_m "
                                  f"{vehicle.wheel_radius_m:.4f} of {vehicle.name} (no tyre slip)")
    cols["distance_m"] = distance
    if "elevation" in sig:
        status = checks.elevation
        extra["elevation"] = status
        if status.get("usable"):
            prof = grade_from_elevation(distance, sig["elevation"], checks.elevation_weight)
            cols["elevation_m"], cols["grade_pct"] = prof["elevation_m"], prof["grade_pct"]
            derived["elevation_m"] = "the elevation channel cleaned along distance_m (robust Whittaker smoother)"
            derived["grade_pct"] = "slope of the cleaned elevation along distance_m"
            extra["elevation"] = {**status, "cleaning": prof["report"]}
            if "accel" in sig:
                extra["grade_check"] = _grade_check(t, v_all, sig["accel"], prof["grade_pct"], checks.keep)
    for role, name in (("brake", "brake_pct"), ("soc", "soc_pct"), ("accel", "accel_mps2"),
                       ("voltage", "battery_voltage_v")):
        if role in sig:
            cols[name] = sig[role]
    power, how = _battery_power(sig)
    if power is not None:
        cols["battery_power_w"] = power
        derived["battery_power_w"] = how
    hvac = [sig[k] for k in ("heating_power", "aircon_power") if k in sig]
    if hvac:
        cols["hvac_power_w"] = np.sum([np.nan_to_num(x) for x in hvac], axis=0)
    seg = checks.segment
    frames = []
    offset = 0.0
    last_end = -np.inf
    for k in range(int(seg.max()) + 1):
        rows = np.flatnonzero(seg == k)
        tk = t[rows]
        start = tk[0] + offset
        if start <= last_end:  # the time stepped back: place this segment after the earlier ones
            offset += last_end + dt - start
        grid_t, piece = _on_grid({c: x[rows] for c, x in cols.items()}, tk + offset, dt)
        piece["t_s"] = grid_t
        piece["segment"] = np.full(len(grid_t), k, np.int32)
        frames.append(piece)
        last_end = grid_t[-1]
    out = pd.concat([pd.DataFrame(f) for f in frames], ignore_index=True)
    order = ["t_s", "vx_mps", "pedal_pct", "brake_pct", "omega_radps", "torque_nm", "grade_pct", "elevation_m",
             "distance_m", "soc_pct", "battery_power_w", "battery_voltage_v", "accel_mps2", "hvac_power_w", "segment"]
    out = out[[c for c in order if c in out.columns]]
    return out, derived, extra


def _on_grid(cols: dict[str, np.ndarray], t: np.ndarray, dt: float) -> tuple[np.ndarray, dict]:
    """The segment on an even grid: as it is where every step is within the grid tolerance, else
    interpolated between neighbours (the checks left no step beyond the gap factor)."""
    steps = np.diff(t)
    if steps.size == 0 or np.all(np.abs(steps - dt) <= GRID_TOLERANCE * dt):
        return t, {c: np.asarray(x, float) for c, x in cols.items()}
    n = int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    grid = t[0] + dt * np.arange(n)
    return grid, {c: np.interp(grid, t, np.asarray(x, float)) for c, x in cols.items()}


def _battery_power(sig: SignalSet):
    """Battery power (W, positive discharging) from the log's power or voltage x current, with
    the sign the log's own driving says: power rises with the drive torque."""
    if "battery_power" in sig:
        p = sig["battery_power"].copy()
        how = f"the log's {sig.signals['battery_power'].column!r}"
    elif "voltage" in sig and "current" in sig:
        p = sig["voltage"] * sig["current"]
        how = (f"{sig.signals['voltage'].column!r} x {sig.signals['current'].column!r}")
    else:
        return None, None
    drive = np.nan_to_num(sig["torque"]) * np.nan_to_num(sig["speed"])
    ok = np.isfinite(p) & (np.abs(drive) > 0)
    if ok.sum() > 10 and np.std(p[ok]) > 0 and np.std(drive[ok]) > 0 and np.corrcoef(p[ok], drive[ok])[0, 1] < 0:
        p = -p
        how += " with its sign turned (the log counts discharge negative)"
    return p, how


def _grade_check(t, v, accel, grade_pct, keep) -> dict:
    """The elevation's grade against the accelerometer's (a_x - dv/dt = g sin(theta)), 5 s means."""
    from evtorque.vehicle.constants import GRAVITY_MPS2

    dt = float(np.median(np.diff(t)))
    n = max(int(round(5.0 / dt)), 1)
    kernel = np.ones(n) / n
    dvdt = np.gradient(v, dt)
    g_acc = 100.0 * np.tan(np.arcsin(np.clip(np.convolve(np.nan_to_num(accel) - dvdt, kernel, "same")
                                              / GRAVITY_MPS2, -0.99, 0.99)))
    g_el = np.convolve(grade_pct, kernel, "same")
    m = keep & (v > 3.0) & np.isfinite(accel)
    if m.sum() < 100:
        return {"samples": int(m.sum())}
    diff = g_acc[m] - g_el[m]
    both_vary = np.std(g_acc[m]) > 0 and np.std(g_el[m]) > 0
    return {"samples": int(m.sum()), "accelerometer_grade_mean_pct": float(np.mean(g_acc[m])),
            "elevation_grade_mean_pct": float(np.mean(g_el[m])), "rms_difference_pct": float(np.sqrt(np.mean(diff ** 2))),
            "correlation": float(np.corrcoef(g_acc[m], g_el[m])[0, 1]) if both_vary else None}


def import_logs(items, vehicle, out_dir, *, columns=None, units=None, overwrite: bool = False) -> dict:
    """Import logger exports of one car: ``<out>/<log>/dataset.parquet`` each, and ``logs.json``.

    Parameters
    ----------
    items : sequence of str or Path
        Log files, folders of logs, globs.
    vehicle : str or Path or VehicleParams
        The car that made the logs (its reduction and tyres give the motor speed, its top speed
        and torque the ranges of the checks).
    out_dir : str or Path
        New, empty or an earlier ``log import`` output (replaced as a whole).
    columns, units : dict, optional
        role -> column name, role -> unit (``--column``, ``--unit``).

    Each log read is logged (INFO: rows kept, segments, cuts).

    Returns
    -------
    dict
        logs.json: ``vehicle``, ``logs`` (one report each: rows kept, segments, cuts with time,
        signal and reason, column mapping, derived columns, elevation status), totals.
    """
    from evtorque.pipeline.dataset.io import vehicle_metadata
    from evtorque.pipeline.dataset.schema import field_metadata
    from evtorque.pipeline.outputs import check_output_dir, file_sha256, relative_path, staged_output, write_json, write_table
    from evtorque.vehicle import VehicleParams, load_vehicle_params

    started = time.perf_counter()
    car = vehicle if isinstance(vehicle, VehicleParams) else load_vehicle_params(vehicle)
    paths = log_paths(items)
    check_output_dir(out_dir, "logs", overwrite=overwrite, inputs=paths)
    names = _unique_names([log_name(p) for p in paths])
    done = []
    for path, name in zip(paths, names):
        frame, report = read_log(path, car, columns=columns, units=units)
        report["name"] = name
        report["sha256"] = file_sha256(path)
        done.append((path, frame, report))
        _log.info("%s: %.1f %% kept, %d segments, %d cuts", name, report['kept_share_pct'], report['segments'],
                  len(report['cuts']))
    from evtorque.pipeline.outputs import slug

    with staged_output(out_dir, "logs", overwrite=overwrite, inputs=paths) as stage:
        logs = []
        for path, frame, report in done:
            folder = stage / slug(report["name"])
            folder.mkdir()
            meta = {"kind": "dataset", "source": f"measured/{report['name']}", "measured": True,
                    "sample_time_s": report["sample_time_s"], "vehicle": vehicle_metadata(car),
                    "log": {"file": path.name, "sha256": report["sha256"], "dialect": report["dialect"],
                            "columns": report["columns"], "derived": report["derived"],
                            "segments": report["segments"], "cuts": len(report["cuts"]),
                            "cut_seconds_by_signal": report["cut_seconds_by_signal"]},
                    "columns": {c: _UNITS.get(c, "") for c in frame.columns}}
            report["content_hash"] = write_table(frame, folder / "dataset.parquet", meta,
                                                 fields=field_metadata(frame.columns))
            report["dataset"] = f"{folder.name}/dataset.parquet"
            report["file"] = relative_path(path, out_dir)
            logs.append(report)
        summary = {"logs_imported": len(logs), "vehicle": car.name, "logs": logs,
                   "rows": sum(r["rows"] for r in logs), "kept_rows": sum(r["kept_rows"] for r in logs),
                   "wall_s": time.perf_counter() - started}
        write_json(stage / "logs.json", summary)
    return summary


_UNITS = {"t_s": "s", "vx_mps": "m/s", "pedal_pct": "%", "brake_pct": "%", "omega_radps": "rad/s",
          "torque_nm": "Nm", "grade_pct": "%", "elevation_m": "m", "distance_m": "m", "soc_pct": "%",
          "battery_power_w": "W", "battery_voltage_v": "V", "accel_mps2": "m/s^2", "hvac_power_w": "W",
          "segment": "1"}


def _unique_names(names: list[str]) -> list[str]:
    seen: dict[str, int] = {}
    out = []
    for name in names:
        seen[name] = seen.get(name, 0) + 1
        out.append(name if seen[name] == 1 else f"{name}#{seen[name]}")
    return out
