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


# ---- the charge limit over the state of charge ---------------------------------------------
# A full pack takes less regeneration: the battery management lowers the charge it allows as the
# state of charge rises (the i3's 32 summer trips: the full one-pedal regeneration of -84 Nm below
# about 80 % SOC, the charge held to about 20 kW at 82.5 % and 11-15 kW at 85 %, and the terminal
# voltage then still below the ceiling). Where the foot is off and settled, the pedal map asks
# for its lift-off torque; a torque weaker than that by more than HELD_MARGIN_NM is held by the
# battery, and the charge power of those samples is the limit at their state of charge.
CHARGE_KNOT_PCT = 2.5  # the table's knots, % of state of charge apart (each knot reads +- half of it)
CHARGE_MIN_SPEED_KMH = 10.0  # lift-off samples from this speed (below it the regeneration fades)
HELD_MARGIN_NM = 5.0
HELD_MIN_SHARE = 0.25  # of a knot's settled lift-off samples held, for the knot to have a limit
HELD_MIN_SAMPLES = 30
HELD_RATING_SHARE = 0.98  # a limit this near the pack's rating is the rating's


@dataclass(frozen=True)
class ChargeLimitFit:
    """The charge power limit over the state of charge (the vehicle file's battery_charge_*), and
    per knot what it was read from: settled lift-off samples, the held ones among them."""

    soc_pct: tuple[float, ...]
    power_w: tuple[float, ...]
    samples: tuple[int, ...]
    held: tuple[int, ...]


def fit_charge_limit(segments: list[LogSegment], *, liftoff_nm: float, rating_w: float) -> ChargeLimitFit | None:
    """The battery management's charge power limit over the state of charge, from the logs'
    settled lift-offs (`LogSegment.settled_lift_off`, from CHARGE_MIN_SPEED_KMH, charging): at each
    knot (CHARGE_KNOT_PCT apart) where at least HELD_MIN_SHARE of them (and HELD_MIN_SAMPLES)
    regenerate weaker than `liftoff_nm` (the map's settled lift-off torque, Nm) by HELD_MARGIN_NM,
    the median charge power of those. The table starts with `rating_w` (the pack's rating) one knot
    below the first knot held below HELD_RATING_SHARE of it and does not rise with the charge (knots
    without a limit take the one below; inner knots of a level stretch are left out). None: the
    logs lack power or state of charge, or no knot is held below the rating."""
    soc_all, power_all, held_all = [], [], []
    for seg in segments:
        if seg.soc_pct is None or seg.battery_power_w is None:
            continue
        pick = (seg.settled_lift_off() & (seg.speed_mps * 3.6 >= CHARGE_MIN_SPEED_KMH)
                & np.isfinite(seg.soc_pct) & np.isfinite(seg.battery_power_w) & (seg.battery_power_w < 0.0))
        soc_all.append(seg.soc_pct[pick])
        power_all.append(-seg.battery_power_w[pick])
        held_all.append(seg.torque_nm[pick] > liftoff_nm + HELD_MARGIN_NM)
    if not soc_all or not sum(len(s) for s in soc_all):
        return None
    soc, power, held = (np.concatenate(c) for c in (soc_all, power_all, held_all))
    half = 0.5 * CHARGE_KNOT_PCT
    knots = np.arange(np.floor(soc.min() / CHARGE_KNOT_PCT), np.ceil(soc.max() / CHARGE_KNOT_PCT) + 1) * CHARGE_KNOT_PCT
    limits, counts, helds = [], [], []
    for k in knots:
        near = (soc > k - half) & (soc <= k + half)
        h = near & held
        counts.append(int(near.sum()))
        helds.append(int(h.sum()))
        enough = helds[-1] >= HELD_MIN_SAMPLES and helds[-1] >= HELD_MIN_SHARE * counts[-1]
        limits.append(min(float(np.median(power[h])), rating_w) if enough else np.nan)
    limits = np.asarray(limits)
    first = np.flatnonzero(np.isfinite(limits))
    if not len(first):
        return None
    table = np.minimum.accumulate(np.minimum(np.where(np.isfinite(limits), limits, np.inf), rating_w))
    below = np.flatnonzero(table < HELD_RATING_SHARE * rating_w)
    if not len(below):  # held only where the rating holds them: no limit of the management's own
        return None
    # from the last knot at the rating, without the inner knots of a level stretch (the same line)
    i0 = max(int(below[0]) - 1, 0)
    keep = [i for i in range(i0, len(knots))
            if i in (i0, len(knots) - 1) or not table[i - 1] == table[i] == table[i + 1]]
    return ChargeLimitFit(tuple(float(knots[i]) for i in keep), tuple(round(float(table[i]), 1) for i in keep),
                          tuple(counts[i] for i in keep), tuple(helds[i] for i in keep))
