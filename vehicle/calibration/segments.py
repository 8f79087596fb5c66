"""The record one stretch of a measured log is given as, and the jackknife over logs."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LIFTOFF_PEDAL_MAX_PCT = 0.5  # the foot off (the realism stage's zero pedal is the same 0.5 %)
LIFTOFF_SETTLED_S = 1.5  # the foot off this long before a row counts as settled lift-off


@dataclass(frozen=True)
class LogSegment:
    """One segment of a measured log: arrays of shape (n_samples,) on an even time grid.

    Attributes
    ----------
    log : str
        The log's name (segments of one log share it; uncertainties are over logs).
    t_s : time, s (evenly spaced)
    pedal_pct, speed_mps, torque_nm : accelerator pedal %, vehicle speed m/s, motor torque Nm
    omega_radps : motor speed rad/s, or None (then the speed through the car's reduction)
    grade_pct : road grade %, or None (unknown)
    battery_power_w : battery terminal power W (positive discharging), or None
    extra_power_w : heater and air conditioning W, or None
    brake_pct : brake pedal %, or None
    soc_pct : battery state of charge %, or None
    battery_voltage_v : battery terminal voltage V, or None
    """

    log: str
    t_s: np.ndarray
    pedal_pct: np.ndarray
    speed_mps: np.ndarray
    torque_nm: np.ndarray
    omega_radps: np.ndarray | None = None
    grade_pct: np.ndarray | None = None
    battery_power_w: np.ndarray | None = None
    extra_power_w: np.ndarray | None = None
    brake_pct: np.ndarray | None = None
    soc_pct: np.ndarray | None = None
    battery_voltage_v: np.ndarray | None = None

    @property
    def sample_time_s(self) -> float:
        return float(self.t_s[1] - self.t_s[0]) if len(self.t_s) > 1 else 0.1

    def settled_lift_off(self) -> np.ndarray:
        """The samples of a settled lift-off: the pedal under LIFTOFF_PEDAL_MAX_PCT, and so for
        LIFTOFF_SETTLED_S before them (bool array)."""
        off = self.pedal_pct < LIFTOFF_PEDAL_MAX_PCT
        at = np.arange(len(off))
        run = at - np.maximum.accumulate(np.where(off, -1, at)) - 1  # samples off before this one
        return off & (run * self.sample_time_s >= LIFTOFF_SETTLED_S - 1e-9)

    def omega(self, gear_ratio: float, wheel_radius_m: float) -> np.ndarray:
        """The motor speed: measured, or the speed through the reduction (no slip)."""
        if self.omega_radps is not None:
            return self.omega_radps
        return np.maximum(self.speed_mps, 0.0) * gear_ratio / wheel_radius_m


def jackknife_se(estimates, width: int) -> np.ndarray:
    """The jackknife standard error of `width` fitted values from their leave-one-log-out
    estimates (shape (n_logs, width)): sqrt((n - 1) / n * sum((e - mean)^2)); NaN with fewer than
    three logs."""
    jack = np.asarray(estimates, dtype=float).reshape(-1, width)
    n = len(jack)
    if n < 3:
        return np.full(width, np.nan)
    return np.sqrt((n - 1) / n * np.sum((jack - jack.mean(axis=0)) ** 2, axis=0))

