"""The battery from the logs: open-circuit voltage over the state of charge, resistance, and the
voltage its management holds a charge (regeneration) to.

Where a log records the terminal voltage V, the terminal power P (so the current I = P / V,
positive discharging) and the state of charge s, the pack behaves as

    V = OCV(s) - R I

with the OCV linear between the state-of-charge knots of the car's file: linear in the knots'
values and R, a least-squares fit of the levels (the resistance the battery management's own
voltage prediction holds over a regeneration; the voltage's changes over 0.1-100 s say 0.070-0.080
Ohm for the i3's pack where this fit says 0.092, and the replay of the charge ceiling is better
with this one: held-out median 88.37 against 88.25 %). The fit is of the deviation from the
file's curve, kept smooth by a penalty on its differences between neighbouring knots: knots
beyond the charge the logs reach keep the file's shape, moved with the nearest knot the logs do
reach. The curve is then made non-decreasing. The uncertainty of R is the jackknife over the logs.

The charge ceiling: the battery management lets regeneration raise the terminal voltage no
higher than a ceiling (the constant-voltage end of a charge; a full pack takes little
regeneration), which the logs show as their highest voltage while charging. It is taken as the
``CEILING_QUANTILE`` of the voltage while charging harder than ``CHARGE_CURRENT_A`` (robust to a
spike); whether the car has one that binds is for the caller to tell from the replay.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evtorque.vehicle.calibration.segments import LogSegment, jackknife_se

CHARGE_CURRENT_A = 10.0  # charging samples: current below minus this
CEILING_QUANTILE = 99.9  # % of the charging samples' voltage
CEILING_MIN_SAMPLES = 100  # charging samples a ceiling is taken from (fewer: none)
SMOOTHING = 1e-3  # the difference penalty relative to the data's weight per knot (mean diagonal)
MIN_ROWS = 2000  # samples with voltage, power and state of charge a fit needs


@dataclass(frozen=True)
class BatteryFit:
    """The fitted pack: cell OCV at the file's knots, cell resistance, charge ceiling per cell."""

    ocv_soc_pct: tuple[float, ...]
    ocv_cell_v: tuple[float, ...]
    cell_resistance_ohm: float
    cell_resistance_se_ohm: float
    cell_voltage_max_v: float
    soc_range_pct: tuple[float, float]
    rows: int
    logs: int
    rms_residual_v: float


def _rows(seg: LogSegment):
    """(soc, voltage, current) of the samples that have all three, or None."""
    if seg.battery_voltage_v is None or seg.battery_power_w is None or seg.soc_pct is None:
        return None
    v, p, s = seg.battery_voltage_v, seg.battery_power_w, seg.soc_pct
    ok = np.isfinite(v) & np.isfinite(p) & np.isfinite(s) & (v > 0.0)
    return s[ok], v[ok], p[ok] / v[ok]


def _hat(x: np.ndarray, knots: np.ndarray) -> np.ndarray:
    """Linear-interpolation weights of x on the knots, shape (len(x), len(knots))."""
    out = np.zeros((len(x), len(knots)))
    i = np.clip(np.searchsorted(knots, x, side="right") - 1, 0, len(knots) - 2)
    f = np.clip((x - knots[i]) / (knots[i + 1] - knots[i]), 0.0, 1.0)
    rows = np.arange(len(x))
    out[rows, i] = 1.0 - f
    out[rows, i + 1] = f
    return out


def _normal(soc, volt, amp, knots, base_pack_v):
    """The normal equations of the knot deviations from the file's pack OCV and of R."""
    a = np.hstack([_hat(soc, knots), -amp[:, None]])
    y = volt - np.interp(soc, knots, base_pack_v)
    return a.T @ a, a.T @ y


def _solve(ata, aty, n):
    """Knot deviations (n) and R by penalised least squares."""
    d = np.diff(np.eye(n), axis=0)
    pen = np.zeros_like(ata)
    pen[:n, :n] = d.T @ d
    scale = SMOOTHING * float(np.trace(ata[:n, :n])) / n
    coef = np.linalg.solve(ata + scale * pen + 1e-9 * np.eye(n + 1), aty)
    return coef[:n], float(coef[n])


def fit_battery(segments: list[LogSegment], *, cells_series: int, cells_parallel: int,
                ocv_soc_pct, ocv_cell_v) -> BatteryFit | None:
    """Fit the pack to the logs' voltage, power and state of charge (None where they lack them).

    Parameters
    ----------
    segments : list of LogSegment
        The fitted logs (their ``battery_voltage_v``, ``battery_power_w`` and ``soc_pct``).
    cells_series, cells_parallel : int
        The pack's layout (the fit is of the pack; the file holds a cell).
    ocv_soc_pct, ocv_cell_v : sequences
        The file's cell OCV curve: its knots are kept, its shape where the logs are silent.
    """
    parts = {}
    for seg in segments:
        r = _rows(seg)
        if r is not None and len(r[0]):
            parts.setdefault(seg.log, []).append(r)
    joined = {log: tuple(np.concatenate(c) for c in zip(*rs)) for log, rs in parts.items()}
    if not joined or sum(len(r[0]) for r in joined.values()) < MIN_ROWS:
        return None
    soc, volt, amp = (np.concatenate(c) for c in zip(*joined.values()))
    knots = np.asarray(ocv_soc_pct, float)
    base = np.asarray(ocv_cell_v, float) * cells_series
    n = len(knots)
    normal = {log: _normal(*r, knots, base) for log, r in joined.items()}
    ata, aty = sum(e[0] for e in normal.values()), sum(e[1] for e in normal.values())
    dev, r_pack = _solve(ata, aty, n)
    resid = volt - np.interp(soc, knots, base + dev) + r_pack * amp
    pack_ocv = np.maximum.accumulate(base + dev)
    per_cell = cells_parallel / cells_series
    # the jackknife over the logs
    r_logs = [_solve(ata - e[0], aty - e[1], n)[1] for e in normal.values()] if len(normal) > 2 else []
    se = float(jackknife_se(r_logs, 1)[0])
    charging = amp < -CHARGE_CURRENT_A
    ceiling = float(np.percentile(volt[charging], CEILING_QUANTILE)) if charging.sum() >= CEILING_MIN_SAMPLES else float("nan")
    return BatteryFit(tuple(float(k) for k in knots), tuple(round(float(v) / cells_series, 4) for v in pack_ocv),
                      r_pack * per_cell, se * per_cell, ceiling / cells_series,
                      (float(soc.min()), float(soc.max())), int(len(soc)), len(joined),
                      float(np.sqrt(np.mean(resid ** 2))))
