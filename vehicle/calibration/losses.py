"""Motor and inverter losses and the auxiliary load from the measured battery power.

The battery's terminal power is the motor's mechanical power plus the motor and inverter losses
plus the auxiliaries (the kernel's ``motor_loss_w`` and ``aux_power_w``) plus what the log says
the heater and air conditioning draw:

    P_batt - T w - P_hvac = a T^2 + b |w| + c w^2 + d

which is linear in (a, b, c, d) >= 0 (copper; iron; eddy currents and windage; the 12 V loads).
The fit is a non-negative least-squares fit (an active set on the four coefficients) with the
jackknife over the logs for the uncertainty.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from evtorque.vehicle.calibration.segments import LogSegment, jackknife_se

NAMES = ("motor_loss_torque2_w_per_nm2", "motor_loss_speed_w_per_radps", "motor_loss_speed2_w_per_radps2",
         "aux_power_w")


@dataclass(frozen=True)
class LossFit:
    """The loss coefficients (``NAMES``), their jackknife standard errors, and what was fitted."""

    values: dict[str, float]
    se: dict[str, float]
    rows: int
    logs: int
    rms_residual_w: float


def _nnls(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Least squares with every coefficient >= 0, by trying the active sets (four unknowns)."""
    best, best_sse = np.zeros(x.shape[1]), float(y @ y)
    k = x.shape[1]
    for size in range(1, k + 1):
        for cols in combinations(range(k), size):
            sub = x[:, cols]
            coef = np.linalg.lstsq(sub, y, rcond=None)[0]
            if np.any(coef < 0):
                continue
            full = np.zeros(k)
            full[list(cols)] = coef
            sse = float(np.sum((y - x @ full) ** 2))
            if sse < best_sse:
                best, best_sse = full, sse
    return best


def _rows(seg: LogSegment, gear_ratio: float, wheel_radius_m: float):
    if seg.battery_power_w is None:
        return None
    w = seg.omega(gear_ratio, wheel_radius_m)
    t = seg.torque_nm
    extra = np.zeros(len(t)) if seg.extra_power_w is None else np.nan_to_num(seg.extra_power_w)
    y = seg.battery_power_w - t * w - extra
    ok = np.isfinite(y) & np.isfinite(t)
    return np.column_stack([t * t, np.abs(w), w * w, np.ones(len(t))])[ok], y[ok]


def fit_losses(segments: list[LogSegment], *, gear_ratio: float, wheel_radius_m: float) -> LossFit | None:
    """Fit the loss coefficients; None when no segment has a battery power."""
    by_log: dict[str, list] = {}
    for seg in segments:
        rows = _rows(seg, gear_ratio, wheel_radius_m)
        if rows is not None and len(rows[1]):
            by_log.setdefault(seg.log, []).append(rows)
    if not by_log:
        return None
    stacked = {k: (np.concatenate([p[0] for p in v]), np.concatenate([p[1] for p in v])) for k, v in by_log.items()}
    x = np.concatenate([s[0] for s in stacked.values()])
    y = np.concatenate([s[1] for s in stacked.values()])
    # columns scaled to one order of magnitude for the solve
    scale = np.maximum(np.sqrt(np.mean(x * x, axis=0)), 1e-12)
    coef = _nnls(x / scale, y) / scale
    jack = []
    if len(stacked) >= 3:
        for k in stacked:
            xs = np.concatenate([s[0] for j, s in stacked.items() if j != k])
            ys = np.concatenate([s[1] for j, s in stacked.items() if j != k])
            jack.append(_nnls(xs / scale, ys) / scale)
    se = jackknife_se(jack, len(NAMES))
    resid = y - x @ coef
    return LossFit(dict(zip(NAMES, map(float, coef))), dict(zip(NAMES, map(float, se))), int(len(y)), len(stacked),
                   float(np.sqrt(np.mean(resid ** 2))))
