"""The drive-cycle record: a speed target (and optional grade) on an evenly spaced time grid.

A drive cycle is a speed target over time, ``t_s`` of shape (n_samples,) on an evenly spaced
grid starting at 0 s, with the speed in m/s and an optional road grade in %.

The built-in cycles are *not* the official Common Artemis Driving Cycles (CADC) speed tables.
They are made by a seeded generator of our own from micro-trips (stop, acceleration, cruise
with small fluctuations, speed changes, deceleration) and calibrated so that each matches the
published duration, distance and top speed of its CADC counterpart. Users who hold the
official tables import them with :func:`load_cycle_csv`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from evtorque.pipeline.errors import InputError

CYCLE_NAMES = ("artemis-urban", "artemis-rural", "artemis-motorway130", "artemis-motorway150")

SPEED_MAX_KMH = 300.0  # beyond any road car: a file above it has wrong units or wrong data
GRADE_MAX_PCT = 50.0  # steeper than the steepest public roads (about 35-40 %)

@dataclass(frozen=True)
class CycleTrace:
    """A drive cycle on an evenly spaced time grid.

    Attributes
    ----------
    name : str
        Built-in cycle name, or the CSV file stem (``stem:column`` when the file holds several).
    t_s : ndarray of shape (n_samples,), s
        Time from the cycle start, evenly spaced, starting at 0.
    speed_mps : ndarray of shape (n_samples,), m/s
        Target speed, finite and >= 0.
    grade_pct : ndarray of shape (n_samples,), %, or None
        Road grade over time; None means a flat road.
    metadata : dict
        JSON-serialisable description of what the trace is and how it was made.
    """

    name: str
    t_s: np.ndarray
    speed_mps: np.ndarray
    grade_pct: np.ndarray | None
    metadata: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        t_s = np.array(self.t_s, dtype=float)
        speed = np.array(self.speed_mps, dtype=float)
        if t_s.ndim != 1 or t_s.size < 2:
            raise ValueError(f"t_s: shape {t_s.shape}; expected (n_samples,) with n_samples >= 2")
        if speed.shape != t_s.shape:
            raise ValueError(f"speed_mps: shape {speed.shape}; expected {t_s.shape} like t_s")
        arrays = {"t_s": t_s, "speed_mps": speed}
        if self.grade_pct is not None:
            grade = np.array(self.grade_pct, dtype=float)
            if grade.shape != t_s.shape:
                raise ValueError(f"grade_pct: shape {grade.shape}; expected {t_s.shape} like t_s")
            arrays["grade_pct"] = grade
        for key, value in arrays.items():
            value.setflags(write=False)
            object.__setattr__(self, key, value)

    @property
    def sample_time_s(self) -> float:
        """Grid step in s."""
        return float(self.t_s[1] - self.t_s[0])

    @property
    def duration_s(self) -> float:
        """Time from the first to the last sample in s."""
        return float(self.t_s[-1] - self.t_s[0])

    @property
    def distance_m(self) -> float:
        """Distance covered by the speed trace (trapezoidal rule) in m."""
        return float(np.sum(0.5 * (self.speed_mps[1:] + self.speed_mps[:-1]) * np.diff(self.t_s)))

    @property
    def max_speed_mps(self) -> float:
        """Highest speed in m/s."""
        return float(np.max(self.speed_mps))



def check_sample_time(sample_time_s: float) -> None:
    if not (isinstance(sample_time_s, (int, float)) and 0.0 < sample_time_s <= 1.0):
        raise InputError(f"sample_time_s: {sample_time_s!r}; expected a step in s in (0, 1]")
