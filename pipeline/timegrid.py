"""The one rule for time, for every reader of time (log import, cycle CSV, realism, datasets).

A time column is seconds (a number with a known unit, or timestamps converted by name) that
increase. Samples are expected on an even grid of step ``dt`` (the median step). A step is
within the grid when it lies within ``GRID_TOLERANCE`` of ``dt``; a step larger than
``GAP_FACTOR * dt`` is a gap and a step of zero or less a step back. Neither is ever bridged
by interpolation: a reader refuses them, or (where the user asks for it, as the log import
does) cuts the time line there into segments, each on its own grid. Steps between the
tolerance and the gap factor (a jittery logger) stay within a segment and are put on the even
grid by interpolation between their two neighbours only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from evtorque.pipeline.errors import InputError

GRID_TOLERANCE = 0.01  # a step within 1 % of the median is on the grid (loggers print 3-4 digits)
GAP_FACTOR = 1.5  # a step longer than 1.5 median steps is a hole in the data, not jitter
SAMPLED_SHARE = 0.8  # a time column with this share of its steps on the grid is sampled data
TIME_UNITS_S = {"s": 1.0, "sec": 1.0, "secs": 1.0, "second": 1.0, "seconds": 1.0, "ms": 1e-3,
                "msec": 1e-3, "us": 1e-6, "µs": 1e-6, "min": 60.0, "h": 3600.0, "hr": 3600.0}


@dataclass(frozen=True)
class TimeBreak:
    """Where the time line breaks: row `row` (0-based) comes `step_s` after row `row - 1`."""

    row: int
    step_s: float
    kind: str  # "gap" (longer than GAP_FACTOR steps) or "back" (zero or negative step)

    def describe(self, dt_s: float) -> str:
        if self.kind == "back":
            return f"time steps back by {-self.step_s:g} s" if self.step_s < 0 else "time repeats"
        return f"a {self.step_s:g} s hole ({self.step_s / dt_s:.0f} sample steps of {dt_s:g} s)"


def median_step_s(t_s: np.ndarray) -> float:
    """The median of the positive steps of `t_s` (the grid step of a log with holes)."""
    steps = np.diff(np.asarray(t_s, dtype=float))
    steps = steps[np.isfinite(steps) & (steps > 0)]
    if steps.size == 0:
        return float("nan")
    return float(np.median(steps))


def time_breaks(t_s: np.ndarray, dt_s: float | None = None) -> list[TimeBreak]:
    """Every gap and step back of `t_s` (finite values) against the grid step `dt_s` (median)."""
    t = np.asarray(t_s, dtype=float)
    dt = median_step_s(t) if dt_s is None else float(dt_s)
    steps = np.diff(t)
    bad = (steps <= 0) | (steps > GAP_FACTOR * dt)
    return [TimeBreak(int(i) + 1, float(steps[i]), "back" if steps[i] <= 0 else "gap")
            for i in np.flatnonzero(bad)]


def check_time_line(t_s: np.ndarray, where: str, *, dt_s: float | None = None) -> float:
    """The grid step of `t_s`, or InputError naming `where` for a gap or a step back.

    The readers that cannot make segments (a drive cycle, a dataset's time column) call this:
    a hole in the data is never bridged.
    """
    t = np.asarray(t_s, dtype=float)
    if t.size >= 1 and not np.all(np.isfinite(t)):
        i = int(np.argmax(~np.isfinite(t)))
        raise InputError(f"{where}: time at row {i + 1} is {t[i]!r}; expected finite times in s")
    dt = median_step_s(t) if dt_s is None else float(dt_s)
    if t.size < 2:
        return dt
    breaks = time_breaks(t, dt)
    if breaks:
        b = breaks[0]
        raise InputError(f"{where}: at row {b.row + 1} (t = {t[b.row]:g} s) {b.describe(dt)}; expected "
                         f"time increasing by about {dt:g} s (steps up to {GAP_FACTOR:g} x that); a hole is "
                         "never interpolated: cut the file there or import it as a log (segments)")
    return dt


def check_cycle_time(t_s: np.ndarray, where: str) -> str:
    """The rule for a drive cycle's time column; returns "sampled" or "breakpoints".

    Sampled data (at least SAMPLED_SHARE of the steps on one grid: a logger's or a published
    1 Hz table's rows) follow :func:`check_time_line`: a step beyond GAP_FACTOR grid steps is a
    hole and refused. A table of breakpoints (steps of every length, as cycles are also
    published: the speed at each corner of a piecewise profile) describes the speed between its
    rows by construction, so its steps stand as they are.
    """
    t = np.asarray(t_s, dtype=float)
    steps = np.diff(t)
    dt = median_step_s(t)
    if steps.size and np.mean(np.abs(steps - dt) <= GRID_TOLERANCE * dt) >= SAMPLED_SHARE:
        check_time_line(t, where, dt_s=dt)
        return "sampled"
    return "breakpoints"


def seconds_from_cells(values, unit: str | None, where: str) -> tuple[np.ndarray, str]:
    """Seconds from a time column: numbers in a known unit, or timestamps (ISO 8601 and the like).

    Returns ``(seconds, how)`` where `how` says what was converted ("s", "ms", "timestamps");
    timestamps become seconds after their first value. A unit that is not a time unit, and
    cells that are neither numbers nor timestamps, raise InputError naming `where`.
    """
    series = pd.Series(values)
    if unit is not None and unit.lower() not in TIME_UNITS_S:
        raise InputError(f"{where}: unit {unit!r}; expected a time unit ({', '.join(sorted(TIME_UNITS_S))}) "
                         "or timestamps")
    numeric = pd.to_numeric(series, errors="coerce")
    if numeric.notna().all() or (series.dtype != object and not pd.api.types.is_string_dtype(series.dtype)):
        scale = TIME_UNITS_S[unit.lower()] if unit else 1.0
        return numeric.to_numpy(dtype=float) * scale, unit.lower() if unit else "s"
    text = series.astype(str).str.strip()
    stamps = pd.to_datetime(text, errors="coerce", format="ISO8601") if len(text) else text
    if stamps.isna().any():
        bad = int(np.flatnonzero(stamps.isna().to_numpy())[0])
        raise InputError(f"{where}: row {bad + 1}: {text.iloc[bad][:40]!r} is neither a number nor a timestamp; "
                         "expected seconds or ISO 8601 timestamps (2019-06-25 13:21:14.1)")
    if getattr(stamps.dt, "tz", None) is not None:
        stamps = stamps.dt.tz_convert("UTC").dt.tz_localize(None)
    ns = stamps.astype("datetime64[ns]").astype("int64").to_numpy()  # pandas may keep s or ms resolution
    return (ns - ns[0]).astype(float) * 1e-9, "timestamps"
