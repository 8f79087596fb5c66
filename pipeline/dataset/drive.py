"""Datasets: a target speed (SUMO ego trace or drive cycle) through driver + BEV -> table."""

from __future__ import annotations

import numpy as np
import pandas as pd

from evtorque.pipeline.dataset.schema import DATASET_COLUMNS, ROAD_CLASS_CATEGORIES


def _lookup_by_distance(trace: pd.DataFrame, distance_m: np.ndarray, column: str) -> np.ndarray:
    dist = trace["distance_m"].to_numpy()
    idx = np.clip(np.searchsorted(dist, distance_m, side="right") - 1, 0, len(dist) - 1)
    return trace[column].to_numpy()[idx]


def drive_to_frame(columns: dict[str, np.ndarray], *, speed_limit_mps, road_class) -> pd.DataFrame:
    """The vehicle's output columns + limit and class, in the spec's column order."""
    data = {name: columns[name] for name in DATASET_COLUMNS if name in columns}
    data["speed_limit_mps"] = np.asarray(speed_limit_mps, dtype=float)
    # a plain string column (see pipeline.dataset.io.write_dataset): one of ROAD_CLASS_CATEGORIES
    data["road_class"] = pd.array(np.asarray(road_class, dtype=object), dtype="str")
    data["tcs_active"] = np.asarray(data["tcs_active"], dtype=bool)
    return pd.DataFrame({name: data[name] for name in DATASET_COLUMNS})


class TraceDrive:
    """The BEV driven after the SUMO ego while the trace arrives, chunk by chunk.

    Target = SUMO speed; the route profile (grade, elevation and road friction over distance) is
    the trace's own where the ego moved; the BEV looks them up at its own position (the friction
    under each of its axles). Call it with each chunk
    of trace columns (`pipeline.sumo.run.run_trace`'s ``on_rows``), then `finish` with the
    whole trace. ready() says whether to drive now (False while the kernel still loads in
    another thread: the chunks wait and the caller's pipe reader never stalls).
    """

    def __init__(self, vehicle, *, sample_time_s: float, regen: bool = False, initial_soc_pct: float = 90.0,
                 driver=None, ready=None):
        from evtorque.vehicle import DriveStream, DriverParams

        self._stream = DriveStream(sample_time_s, vehicle=vehicle, driver=driver or DriverParams(), regen=regen,
                                   initial_soc_pct=initial_soc_pct)
        self._ready = ready
        self._pending: list[dict] = []
        self._last_m: float | None = None

    def __call__(self, columns: dict) -> None:
        self._pending.append(columns)
        if self._ready is None or self._ready():
            self._drive()

    def _drive(self) -> None:
        for columns in self._pending:
            dist = np.asarray(columns["distance_m"], dtype=np.float64)
            before = [self._last_m] if self._last_m is not None else []
            keep = np.diff(np.concatenate([before, dist])) > 1e-6  # points where the ego moved
            if not before and dist.size:
                keep = np.concatenate([[True], keep])
            if dist.size:
                self._last_m = float(dist[-1])
            friction = columns.get("road_friction")
            self._stream.extend(columns["speed_mps"], dist[keep], np.asarray(columns["grade_pct"])[keep],
                                np.asarray(columns["z_m"])[keep],
                                None if friction is None else np.asarray(friction, dtype=np.float64)[keep])
        self._pending.clear()

    def finish(self, trace: pd.DataFrame) -> pd.DataFrame:
        """The dataset table of the whole trace (every chunk must have been passed)."""
        self._drive()
        cols = self._stream.finish(trace["t_s"].to_numpy())
        dist = cols["distance_m"]
        return drive_to_frame(cols, speed_limit_mps=_lookup_by_distance(trace, dist, "speed_limit_mps"),
                              road_class=_lookup_by_distance(trace, dist, "road_class").astype(object))


def dataset_from_trace(trace: pd.DataFrame, vehicle, *, regen: bool = False) -> pd.DataFrame:
    """Drive the BEV after a whole SUMO ego trace (`TraceDrive` in one chunk)."""
    t = trace["t_s"].to_numpy()
    drive = TraceDrive(vehicle, sample_time_s=float(t[1] - t[0]) if len(t) > 1 else 0.1, regen=regen)
    names = ("speed_mps", "distance_m", "grade_pct", "z_m") + (("road_friction",) if "road_friction" in trace else ())
    drive({name: trace[name].to_numpy() for name in names})
    return drive.finish(trace)


def dataset_from_cycle(cycle, vehicle, *, regen: bool = False, initial_soc_pct: float = 90.0,
                       driver=None) -> pd.DataFrame:
    """Drive the BEV on a drive cycle: flat road unless the cycle carries a grade."""
    from evtorque.vehicle import DriverParams, RouteProfile, simulate_drive

    route = None
    if cycle.grade_pct is not None:
        # grade is given over time; place it over the cycle's own distance
        dist = np.concatenate([[0.0], np.cumsum(0.5 * (cycle.speed_mps[1:] + cycle.speed_mps[:-1])
                                                 * np.diff(cycle.t_s))])
        keep = np.concatenate([[True], np.diff(dist) > 1e-6])
        grade = np.asarray(cycle.grade_pct, dtype=float)[keep]
        d = dist[keep]
        elevation = np.concatenate([[0.0], np.cumsum(np.diff(d) * 0.5 * (grade[1:] + grade[:-1]) / 100.0)])
        route = RouteProfile(distance_m=d, grade_pct=grade, elevation_m=elevation)
    cols = simulate_drive(np.asarray(cycle.t_s), np.asarray(cycle.speed_mps), route, vehicle=vehicle,
                          regen=regen, initial_soc_pct=initial_soc_pct, driver=driver or DriverParams())
    n = len(cols["t_s"])
    return drive_to_frame(cols, speed_limit_mps=np.full(n, np.nan), road_class=np.full(n, "cycle", dtype=object))


def dataset_summary(df: pd.DataFrame) -> dict:
    """The dataset keys of the spec's generate / cycle summary.json."""
    dt = float(df["t_s"].iloc[1] - df["t_s"].iloc[0]) if len(df) > 1 else 0.1
    err = df["vx_mps"].to_numpy() - df["v_target_mps"].to_numpy()
    share = df["road_class"].value_counts(normalize=True)
    return {
        "samples": int(len(df)),
        "duration_s": float(len(df) * dt),
        "distance_m": float(df["distance_m"].iloc[-1]),
        "elevation_min_m": float(df["elevation_m"].min()),
        "elevation_max_m": float(df["elevation_m"].max()),
        "max_abs_grade_pct": float(df["grade_pct"].abs().max()),
        "pedal_max_pct": float(df["pedal_pct"].max()),
        "torque_max_nm": float(df["torque_nm"].max()),
        "omega_max_radps": float(df["omega_radps"].max()),
        "vx_max_mps": float(df["vx_mps"].max()),
        "tracking_rmse_mps": float(np.sqrt(np.mean(err ** 2))),
        "road_class_share": {c: round(float(share.get(c, 0.0)), 4) for c in ROAD_CLASS_CATEGORIES
                             if share.get(c, 0.0) > 0},
    }

