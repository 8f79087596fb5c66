"""Figures of how human the driving looks, on the same 1 Hz grid as the RDE figures.

Not part of any regulation: they show what the RDE windows do not, such as a robot driver's
long stretches of exactly constant speed. Acceleration is the central difference of
:func:`pipeline.realism.grid.acceleration_mps2` (Regulation (EU) 2017/1151, Annex IIIA,
Appendix 7a, as amended by (EU) 2018/1832).
"""

from __future__ import annotations

import numpy as np

from evtorque.pipeline.realism.grid import KMH_PER_MPS, json_number

MOVING_MIN_MPS = 2.0       # "moving" for the human figures, m/s
STEADY_MAX_MPS2 = 0.05     # |a| below this counts as holding the speed, m/s²
IDLE_MAX_KMH = 1.0         # standstill, as the RDE stop (v < 1 km/h)
OVER_LIMIT_FACTOR = 1.1    # "above the limit" = more than 10 % above it


def stop_durations_s(speed_mps: np.ndarray) -> np.ndarray:
    """Durations of the stops of a 1 Hz speed trace, s (1 s per point).

    A stop is a run of seconds with v < 1 km/h (at least one, i.e. >= 1 s) that follows moving:
    since the previous stop (or the trip start) the speed has been above 2 m/s. A standstill
    at the start, and a flicker around 1 km/h without moving in between, count no stop. A stop
    lasts as long as its run of idle seconds; a stop still under way at the end counts as long as
    it was seen.
    """
    idle = np.asarray(speed_mps) * KMH_PER_MPS < IDLE_MAX_KMH
    moving = np.asarray(speed_mps) > MOVING_MIN_MPS
    durations, has_moved, run = [], False, 0
    for i in range(idle.size):
        if moving[i]:
            has_moved = True
        if idle[i] and run:
            run += 1
        elif idle[i] and has_moved and (i == 0 or not idle[i - 1]):
            run, has_moved = 1, False
        elif run:
            durations.append(run)
            run = 0
    if run:
        durations.append(run)
    return np.asarray(durations, dtype=float)


def count_stops(speed_mps: np.ndarray) -> int:
    """Number of stops in a 1 Hz speed trace (see :func:`stop_durations_s`)."""
    return int(stop_durations_s(speed_mps).size)


def human_figures(speed_mps: np.ndarray, accel_mps2: np.ndarray,
                  speed_limit_mps: np.ndarray | None = None) -> dict:
    """Human-likeness figures of a 1 Hz trace.

    Parameters
    ----------
    speed_mps : ndarray of shape (m,), m/s
    accel_mps2 : ndarray of shape (m,), m/s²
    speed_limit_mps : ndarray of shape (m,), m/s, optional; NaN where no limit applies

    Returns
    -------
    dict
        ``steady_share_pct`` (moving time, v > 2 m/s, with |a| < 0.05 m/s²),
        ``accel_std_mps2`` (over moving time), ``accel_min_mps2``, ``accel_max_mps2``,
        ``stops_per_km``, ``stop_median_s`` (median duration of the stops), ``idle_share_pct`` (time with v < 1 km/h),
        ``above_limit_share_pct`` (moving time with a limit at which v > 1.1 * limit; None
        without a limit, as for drive cycles). None where a figure has no data.
    """
    v = np.asarray(speed_mps, dtype=float)
    a = np.asarray(accel_mps2, dtype=float)
    moving = v > MOVING_MIN_MPS
    n_moving = int(moving.sum())
    distance_km = float(np.sum(v)) / 1000.0  # 1 s per point
    stops = stop_durations_s(v)
    steady = 100.0 * float(np.mean(np.abs(a[moving]) < STEADY_MAX_MPS2)) if n_moving else None
    return {
        "steady_share_pct": json_number(steady, 2),
        "accel_std_mps2": json_number(np.std(a[moving]) if n_moving else None, 4),
        "accel_min_mps2": json_number(np.min(a), 3),
        "accel_max_mps2": json_number(np.max(a), 3),
        "stops_per_km": json_number(stops.size / distance_km if distance_km > 0 else None, 3),
        "stop_median_s": json_number(np.median(stops) if stops.size else None, 1),
        "idle_share_pct": json_number(100.0 * np.mean(v * KMH_PER_MPS < IDLE_MAX_KMH), 2),
        "above_limit_share_pct": json_number(_above_limit_pct(v, moving, speed_limit_mps), 2),
    }


def _above_limit_pct(v, moving, speed_limit_mps):
    if speed_limit_mps is None:
        return None
    limit = np.asarray(speed_limit_mps, dtype=float)
    judged = moving & np.isfinite(limit) & (limit > 0)
    if not judged.any():
        return None
    return 100.0 * float(np.mean(v[judged] > OVER_LIMIT_FACTOR * limit[judged]))
