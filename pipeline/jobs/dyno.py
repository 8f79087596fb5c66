"""`evtorque dyno`: the car's VCU and motor on a simulated speed-controlled dynamometer.

A lap's pedal drives the vehicle model while its speed is imposed and decoupled from the torque:
the lap's own speed trace, rolled in time by `shift_s` (by default a third of the trace), so that
the speed keeps its distribution and the pedal its histories, but the acceleration no longer
follows from the torque. The torque and the battery power come from the kernel's replay
(:func:`vehicle.simulate.replay_vcu`, the stage functions of a simulated lap).

Why: on a road the acceleration is the torque's image through the car's road load, so a torque
model trained on simulated laps can read the torque off the speed's history. Measured speed is
not that image (friction brakes, grades, wind, a signal's own filters), and such a model fails on
a real car (`bench/sim_to_real.py`: 13.5 % on the i3's trips). Mixed with the laps, dynamometer
data leave the pedal and the speed as the only way to the torque, as on a test bench where the
speed is the dynamometer's. Each output is a dataset (``source`` ``dyno/<the lap's source>``,
``dyno`` in its metadata); its rows are no road drive (no distance, grade or brake).
"""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path

import numpy as np
import pandas as pd

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.realism.grid import stretches

_log = logging.getLogger(__name__)

DEFAULT_SHIFT_SHARE = 1.0 / 3.0  # of the trace: far longer than any of the torque path's lags
MIN_SHIFT_S = 60.0  # a shift shorter than this leaves the speed tied to the pedal's last minute
SEGMENT_COLUMN = "1, the source's stretch (its segment)"


def dyno_frame(t_s: np.ndarray, pedal_pct: np.ndarray, speed_mps: np.ndarray, vehicle, shift: int,
               soc_pct: np.ndarray | None = None, speed_scale: float = 1.0) -> pd.DataFrame:
    """One trace on the dynamometer: the speed rolled by `shift` samples and multiplied by
    `speed_scale`, the VCU's torque for it (the battery's limits at the trace's own state of
    charge, `soc_pct`, where given)."""
    from evtorque.vehicle import replay_vcu

    t = np.asarray(t_s, dtype=float) - float(t_s[0])
    speed = np.roll(np.maximum(np.asarray(speed_mps, dtype=float), 0.0), shift) * float(speed_scale)
    omega = speed * vehicle.gear_ratio / vehicle.wheel_radius_m
    pedal = np.clip(np.asarray(pedal_pct, dtype=float), 0.0, 100.0)
    res = replay_vcu(t, pedal, speed, vehicle=vehicle, omega_radps=omega, soc_pct=soc_pct)
    return pd.DataFrame({"t_s": np.asarray(t_s, dtype=float), "vx_mps": speed, "pedal_pct": pedal,
                         "omega_radps": omega, "torque_nm": res["torque_nm"],
                         "torque_demand_nm": res["torque_demand_nm"], "battery_power_w": res["battery_power_w"]})


def _shift_samples(n: int, dt: float, shift_s: float | None, path: Path) -> int:
    shift = int(round((DEFAULT_SHIFT_SHARE * n * dt if shift_s is None else shift_s) / dt))
    if shift * dt < MIN_SHIFT_S - 1e-9 or shift >= n:
        raise InputError(f"{path}: a speed shift of {shift * dt:.1f} s on a trace of {n * dt:.1f} s; expected a "
                         f"shift of at least {MIN_SHIFT_S:g} s and shorter than the trace (--shift-s, or a longer "
                         "dataset)")
    return shift


def dyno(data, vehicle, out_dir, *, shift_s: float | None = None, speed_scales: float | tuple = (1.0,),
         overwrite: bool = False) -> dict:
    """Dynamometer runs of `vehicle` with the pedal of each dataset in `data`.

    Parameters
    ----------
    data : sequence of str or Path
        Datasets (files, folders, globs, as `train --data`): their ``t_s``, ``pedal_pct`` and
        ``vx_mps``, stretch by stretch where they have a ``segment`` column.
    vehicle : str or Path or VehicleParams
        The car on the dynamometer (a calibrated file for a real car).
    out_dir : str or Path
        New, empty or an earlier ``dyno`` output: ``<dataset>/dataset.parquet`` each and
        ``dyno.json``.
    shift_s : float, optional
        How far the speed is rolled in time, s (default: a third of each trace; at least 60 s).
    speed_scales : sequence of float, optional
        One run of each dataset per factor in (0, 1]: its imposed speed is the rolled speed times
        the factor (default: only 1). Below 1 the pedal's histories meet lower speeds than the
        source drove at (a lap spends 12 % of its rows below 20 km/h, the i3's trips 27 %; 0.3
        maps a motorway onto 36 km/h and a town onto 10-15 km/h). The training jobs take only 1:
        the 0.3 runs added to the laps' did not hold over two training seeds (README,
        *Simulation for the real car*).

    Returns
    -------
    dict
        dyno.json: ``vehicle``, ``shift_s`` (as given), ``speed_scales``, per run its dataset,
        source, speed scale, rows, shift and content hash.
    """
    from evtorque.pipeline.dataset.io import dataset_paths, read_dataset, vehicle_metadata
    from evtorque.pipeline.dataset.schema import DATASET_COLUMNS, field_metadata
    from evtorque.pipeline.outputs import check_output_dir, slug, staged_output, write_json, write_table
    from evtorque.vehicle import VehicleParams, load_vehicle_params

    started = time.perf_counter()
    if shift_s is not None and not (isinstance(shift_s, (int, float)) and math.isfinite(shift_s) and shift_s > 0):
        raise InputError(f"--shift-s: {shift_s!r}; expected a time in seconds > 0")
    scales = [speed_scales] if isinstance(speed_scales, (int, float)) else list(speed_scales)
    for k in scales:
        if isinstance(k, bool) or not (isinstance(k, (int, float)) and math.isfinite(k) and 0 < k <= 1):
            raise InputError(f"--speed-scale: {k!r}; expected a factor in (0, 1]")
    if not scales or len(set(scales)) != len(scales):
        raise InputError(f"--speed-scale: {scales!r}; expected one or more different factors in (0, 1]")
    scales = [float(k) for k in scales]
    car = vehicle if isinstance(vehicle, VehicleParams) else load_vehicle_params(vehicle)
    paths = dataset_paths(data)
    check_output_dir(out_dir, "dyno", overwrite=overwrite, inputs=paths)
    runs = []
    for path in paths:
        ds = read_dataset(path, ["t_s", "pedal_pct", "vx_mps"], optional=["segment", "soc_pct"],
                          numeric=["t_s", "pedal_pct", "vx_mps"])
        frame = ds.frame
        t = frame["t_s"].to_numpy(dtype=float)
        dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
        if len(t) < 3 or not dt > 0:
            raise InputError(f"{path}: column 't_s': {len(t)} rows; expected an evenly spaced trace of more rows")
        shift = _shift_samples(len(t), dt, shift_s, path)
        seg = frame["segment"].to_numpy() if "segment" in frame else None
        pedal, speed = frame["pedal_pct"].to_numpy(), frame["vx_mps"].to_numpy()
        soc = np.clip(frame["soc_pct"].to_numpy(dtype=float), 0.0, 100.0) if "soc_pct" in frame else None
        for scale in scales:
            parts = []
            for rows in stretches(seg, len(t)):
                part = dyno_frame(t[rows], pedal[rows], speed[rows], car, shift % (rows.stop - rows.start),
                                  None if soc is None else soc[rows], scale)
                if seg is not None:
                    part["segment"] = seg[rows.start]
                parts.append(part)
            runs.append((path, ds, pd.concat(parts, ignore_index=True), shift * dt, dt, scale))
            _log.info("%s: %d rows, speed shifted by %.0f s, times %g", ds.name, len(t), shift * dt, scale)
    with staged_output(out_dir, "dyno", overwrite=overwrite, inputs=paths) as stage:
        done, names = [], set()
        for path, ds, frame, shifted_s, dt, scale in runs:
            tag = "" if scale == 1.0 else f"_speed_x{scale:g}"
            name = slug(ds.name) + tag
            while name in names:
                name += "_"
            names.add(name)
            (stage / name).mkdir()
            meta = {"kind": "dataset", "source": f"dyno/{ds.meta.get('source') or ds.name}{tag}",
                    "sample_time_s": dt, "vehicle": vehicle_metadata(car),
                    "dyno": {"from": str(path), "from_content_hash": ds.content_hash, "shift_s": shifted_s,
                             "speed_scale": scale,
                             "speed": "the source's speed rolled in time by shift_s, times speed_scale: imposed, "
                                      "not driven"},
                    "columns": {c: DATASET_COLUMNS.get(c, SEGMENT_COLUMN) for c in frame.columns}}
            if ds.meta.get("seed") not in (None, ""):
                meta["seed"] = ds.meta["seed"]
            content_hash = write_table(frame, stage / name / "dataset.parquet", meta,
                                       fields=field_metadata(frame.columns))
            done.append({"dataset": f"{name}/dataset.parquet", "from": str(path), "speed_scale": scale,
                         "rows": len(frame), "shift_s": shifted_s, "content_hash": content_hash})
        summary = {"dyno_runs": len(done), "vehicle": car.name, "shift_s": shift_s, "speed_scales": scales,
                   "runs": done,
                   "wall_s": time.perf_counter() - started}
        write_json(stage / "dyno.json", summary)
    return summary
