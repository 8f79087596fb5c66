"""Measured logs for calibration and replay: the datasets of `log import`, or logger exports.

An argument may name datasets written by ``evtorque log import`` (files, their folders, the
import's folder, globs) or logger exports themselves (read and checked on the fly by
:func:`pipeline.logs.importer.read_log` with the calibrating car, nothing written). A dataset
that is not measured (a simulated lap) is refused: a calibration fits a car to its own driving.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from evtorque.pipeline.dataset.io import SEGMENT_COLUMN, dataset_paths, read_dataset
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.logs.importer import import_info, is_log_name, log_name, log_paths, read_log
from evtorque.vehicle.calibration import LogSegment

_NEEDED = ["t_s", "vx_mps", "pedal_pct", "torque_nm"]
_OPTIONAL = ["omega_radps", "grade_pct", "battery_power_w", "hvac_power_w", "brake_pct", "soc_pct", "battery_voltage_v",
             SEGMENT_COLUMN]


@dataclass
class MeasuredLog:
    """One measured log: its name, where it came from, its segments and what its import said."""

    name: str
    path: Path
    segments: list[LogSegment]
    omega_derived: bool
    report: dict


def _frame_segments(name: str, frame: pd.DataFrame, omega_derived: bool) -> list[LogSegment]:
    seg = frame[SEGMENT_COLUMN].to_numpy() if SEGMENT_COLUMN in frame else np.zeros(len(frame), int)
    out = []
    cuts = np.flatnonzero(np.diff(seg) != 0) + 1
    for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(seg)]):
        part = frame.iloc[a:b]
        if len(part) < 3:
            continue

        def col(c):
            return part[c].to_numpy(dtype=float) if c in part else None

        out.append(LogSegment(name, col("t_s"), col("pedal_pct"), col("vx_mps"), col("torque_nm"),
                              omega_radps=None if omega_derived else col("omega_radps"), grade_pct=col("grade_pct"),
                              battery_power_w=col("battery_power_w"), extra_power_w=col("hvac_power_w"),
                              brake_pct=col("brake_pct"), soc_pct=col("soc_pct"),
                              battery_voltage_v=col("battery_voltage_v")))
    return out


def _from_dataset(path: Path) -> MeasuredLog:
    ds = read_dataset(path, _NEEDED, optional=_OPTIONAL, numeric=_NEEDED)
    if ds.meta.get("measured") != "true" and not str(ds.meta.get("source", "")).startswith("measured/"):
        raise InputError(f"{path}: source {ds.meta.get('source')!r} is not a measured log; expected the datasets of "
                         "evtorque log import (or the logger exports themselves)")
    info = import_info(ds.meta)
    derived = info.get("derived", {})
    name = str(ds.meta.get("source", path.parent.name)).removeprefix("measured/")
    frame = ds.frame
    bad = [c for c in _NEEDED if not np.isfinite(frame[c].to_numpy(dtype=float)).all()]
    if bad:
        raise InputError(f"{path}: column {bad[0]!r} has values that are not finite; expected the checked rows of a "
                         "log import")
    omega_derived = "omega_radps" in derived
    return MeasuredLog(name, path, _frame_segments(name, frame, omega_derived), omega_derived,
                       {"source": "dataset", "derived": derived,
                        "cut_seconds_by_signal": info.get("cut_seconds_by_signal", {})})


def _from_export(path: Path, vehicle, columns, units) -> MeasuredLog:
    frame, report = read_log(path, vehicle, columns=columns, units=units)
    name = log_name(path)
    omega_derived = "omega_radps" in report["derived"]
    return MeasuredLog(name, path, _frame_segments(name, frame, omega_derived), omega_derived,
                       {"source": "export", "cut_seconds_by_signal": report["cut_seconds_by_signal"],
                        "kept_moving_share_pct": report["kept_moving_share_pct"], "cuts": report["cuts"]})


def _is_export(path: Path) -> bool:
    return path.is_file() and is_log_name(path.name) and not path.name.endswith(".parquet")


def read_measured_logs(items, vehicle, *, what: str = "logs", columns=None, units=None) -> list[MeasuredLog]:
    """Every measured log the items name (datasets of log import, or logger exports), each once."""
    logs: list[MeasuredLog] = []
    for item in items or []:
        text = str(item)
        if not text.strip():
            raise InputError(f"{what} '': empty; expected datasets of evtorque log import, logger exports, folders "
                             "or globs")
        path = Path(text)
        exports = []
        if path.is_dir() and not (path / "dataset.parquet").exists() and not any(path.rglob("*.parquet")):
            exports = log_paths([path])
        elif _is_export(path):
            exports = [path]
        elif not path.exists() and any(c in text for c in "*?["):
            import glob

            matches = [Path(p) for p in sorted(glob.glob(text, recursive=True))]
            exports = [p for p in matches if _is_export(p)]
            if exports and len(exports) != len(matches):
                raise InputError(f"{text}: matches both logger exports and other files; expected one kind")
        if exports:
            logs += [_from_export(p, vehicle, columns, units) for p in exports]
        else:
            logs += [_from_dataset(p) for p in dataset_paths([item], what=f"{what} (measured datasets)")]
    names = [log.name for log in logs]
    dup = next((n for n in names if names.count(n) > 1), None)
    if dup is not None:
        raise InputError(f"{what}: the log {dup!r} is named twice; expected each log once")
    if not logs:
        raise InputError(f"{what}: none given; expected measured logs")
    return logs
