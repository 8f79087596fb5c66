"""Each signal of a log checked before it is used; bad stretches cut out and reported.

A cut is a stretch of rows with the signal at fault and the reason; the rows that are left form
segments (runs of kept rows on one even time grid). What a check looks for, and why its
threshold is where it is:

- time: a hole or a step back (:mod:`pipeline.timegrid`) ends a segment; nothing is bridged.
- values that are no numbers, and values out of their range: a speed below -0.5 km/h (the model
  has no reverse gear) or above 1.15 x the car's top speed, a pedal outside -0.5..100.5 %, a
  motor torque beyond 1.05 x the car's peak (plus 2 Nm of resolution).
- frozen values: a logger that loses a CAN frame repeats the last value. A moving car's speed at
  0.01 km/h resolution never repeats for ``FROZEN_SPEED_S``; a person's foot does not hold a
  pressed pedal to 0.01 % for ``FROZEN_PEDAL_S``; a torque that stays put for ``FROZEN_TORQUE_S``
  while the pedal travels ``FROZEN_TORQUE_PEDAL_PCT`` is not the car's (the regeneration and
  drive limits, where a real torque does stay put, are left alone).
- torque that does not follow the pedal: cruise control or an adaptive cruise drives the car with
  the foot off the pedal. Off the pedal a car regenerates or coasts; a drive torque above
  ``CRUISE_TORQUE_NM`` for ``CRUISE_MIN_S`` while the pedal rests at zero and the car moves
  faster than ``CRUISE_SPEED_MPS`` (creep ends below it) marks the whole rest of the pedal as
  the controller's, with ``CRUISE_MARGIN_S`` on either side. With the foot resting on the pedal
  the controller holds the torque while the pedal wanders: a torque that stays within
  ``HELD_TORQUE_NM`` for ``HELD_MIN_S`` while the pedal travels ``HELD_PEDAL_PCT`` (a pedal
  map is never that flat at a drive torque above ``HELD_DRIVE_NM``: it is flat only at the
  motor's envelope, in the regeneration of the first pedal travel and in the coasting band
  around zero torque, which are left alone) is cut the same way.
- the elevation channel: flat (no usable elevation, the grade is then absent), held (long steps
  are smoothed over), interpolated in time (changing while the car stands, or exactly linear in
  time over ``LINEAR_MIN_S``: not measured, given no weight in the grade).
Segments shorter than ``SEGMENT_MIN_S`` are dropped (reported as cut).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from evtorque.pipeline.timegrid import median_step_s, time_breaks

SPEED_MIN_MPS = -0.5 / 3.6
SPEED_TOP_FACTOR = 1.15
PEDAL_RANGE_PCT = (-0.5, 100.5)
TORQUE_PEAK_FACTOR = 1.05
TORQUE_RESOLUTION_NM = 2.0
MOVING_MPS = 1.0
FROZEN_SPEED_S = 2.0
FROZEN_PEDAL_S = 10.0
FROZEN_TORQUE_S = 3.0
FROZEN_TORQUE_PEDAL_PCT = 10.0
CRUISE_TORQUE_NM = 5.0
CRUISE_MIN_S = 1.0
CRUISE_SPEED_MPS = 3.0
CRUISE_MARGIN_S = 1.0
PEDAL_ZERO_PCT = 0.5
HELD_TORQUE_NM = 3.0
HELD_MIN_S = 5.0
HELD_PEDAL_PCT = 5.0
HELD_DRIVE_NM = 15.0
AT_PEAK_SHARE = 0.95  # a torque this close to the motor's peak is held there by the envelope, not frozen
NEAR_PEAK_SHARE = 0.9  # a held torque this close to the peak may be the envelope's, not a controller's
SEGMENT_MIN_S = 10.0
ELEVATION_FLAT_M = 0.5  # a log whose elevation spans less than this over its whole drive is flat
LINEAR_MIN_S = 30.0
INTERPOLATED_MAX_SHARE = 0.9  # elevation interpolated in time on more of the driving: no grade at all


@dataclass(frozen=True)
class Cut:
    """Rows [start, stop) cut out for `signal`, with the reason (JSON-ready by `as_dict`)."""

    start: int
    stop: int
    signal: str
    reason: str
    kind: str = "invalid"  # invalid, range, frozen, follow (torque not following the pedal), time

    def as_dict(self, t_s: np.ndarray) -> dict:
        t0 = float(t_s[self.start]) if np.isfinite(t_s[self.start]) else None
        t1 = float(t_s[self.stop - 1]) if np.isfinite(t_s[self.stop - 1]) else None
        return {"start_s": t0, "end_s": t1, "rows": self.stop - self.start, "first_row": self.start,
                "signal": self.signal, "kind": self.kind, "reason": self.reason}


@dataclass
class CheckResult:
    """What the checks found in one log."""

    dt_s: float
    keep: np.ndarray  # bool per row
    segment: np.ndarray  # int per row, -1 where cut
    cuts: list[Cut]
    breaks: list[dict]
    elevation: dict = field(default_factory=dict)  # status of the elevation channel
    elevation_weight: np.ndarray | None = None  # per row: 1 measured, 0 not (held in time, NaN)


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, stop) of every run of True in `mask`."""
    m = np.concatenate([[False], np.asarray(mask, bool), [False]]).astype(np.int8)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1).tolist(), np.flatnonzero(d == -1).tolist()))


def _held_runs(x: np.ndarray, cond: np.ndarray, min_rows: int) -> list[tuple[int, int]]:
    """Runs of at least `min_rows` rows where `x` repeats its previous value and `cond` holds
    (the run includes the first row of the held value)."""
    same = np.concatenate([[False], x[1:] == x[:-1]]) & cond
    out = []
    for a, b in runs(same):
        a = max(a - 1, 0)
        if b - a >= min_rows:
            out.append((a, b))
    return out


def check_log(t_s: np.ndarray, speed_mps: np.ndarray, pedal_pct: np.ndarray, torque_nm: np.ndarray, *,
              top_speed_mps: float, torque_peak_nm: float, elevation_m: np.ndarray | None = None) -> CheckResult:
    """Check the signals of one log (arrays of shape (n_rows,)); see the module docstring."""
    n = len(t_s)
    t = np.asarray(t_s, float)
    dt = median_step_s(t)
    cuts: list[Cut] = []

    def cut_rows(mask, signal, reason, kind="invalid"):
        for a, b in runs(mask):
            cuts.append(Cut(a, b, signal, reason, kind))

    finite_t = np.isfinite(t)
    cut_rows(~finite_t, "time", "time is not a number")
    for name, x in (("speed", speed_mps), ("pedal", pedal_pct), ("torque", torque_nm)):
        cut_rows(~np.isfinite(x), name, "empty or not a number")
    v = np.nan_to_num(speed_mps, nan=0.0)
    cut_rows(speed_mps < SPEED_MIN_MPS, "speed", "negative speed (reversing: the model has no reverse gear)", "range")
    cut_rows(speed_mps > SPEED_TOP_FACTOR * top_speed_mps, "speed",
             f"above {SPEED_TOP_FACTOR:g} x the car's top speed {3.6 * top_speed_mps:.0f} km/h", "range")
    lo, hi = PEDAL_RANGE_PCT
    cut_rows((pedal_pct < lo) | (pedal_pct > hi), "pedal", f"outside {lo:g}..{hi:g} %", "range")
    limit = TORQUE_PEAK_FACTOR * torque_peak_nm + TORQUE_RESOLUTION_NM
    cut_rows(np.abs(torque_nm) > limit, "torque", f"beyond {limit:.0f} Nm ({TORQUE_PEAK_FACTOR:g} x the car's "
             f"peak {torque_peak_nm:g} Nm)", "range")
    rows = lambda seconds: max(int(round(seconds / dt)), 2)  # noqa: E731
    moving = v > MOVING_MPS
    for a, b in _held_runs(speed_mps, moving, rows(FROZEN_SPEED_S)):
        cuts.append(Cut(a, b, "speed", f"frozen at {speed_mps[a] * 3.6:g} km/h for {(b - a) * dt:.1f} s while moving",
                        "frozen"))
    pressed = pedal_pct > PEDAL_ZERO_PCT
    for a, b in _held_runs(pedal_pct, moving & pressed, rows(FROZEN_PEDAL_S)):
        cuts.append(Cut(a, b, "pedal", f"frozen at {pedal_pct[a]:g} % for {(b - a) * dt:.1f} s while moving",
                        "frozen"))
    tq_lo = np.nanmin(torque_nm) if np.isfinite(torque_nm).any() else 0.0
    for a, b in _held_runs(torque_nm, moving, rows(FROZEN_TORQUE_S)):
        span = np.nanmax(pedal_pct[a:b]) - np.nanmin(pedal_pct[a:b])
        value = torque_nm[a]
        at_limit = abs(value) >= AT_PEAK_SHARE * torque_peak_nm or value <= tq_lo + TORQUE_RESOLUTION_NM
        if span > FROZEN_TORQUE_PEDAL_PCT and not at_limit:
            cuts.append(Cut(a, b, "torque", f"frozen at {value:g} Nm for {(b - a) * dt:.1f} s while the pedal "
                            f"moved {span:.0f} %", "frozen"))
    cuts += _cruise_cuts(v, pedal_pct, torque_nm, dt)
    cuts += _held_torque_cuts(v, pedal_pct, torque_nm, dt, torque_peak_nm)

    keep = np.ones(n, bool)
    for c in cuts:
        keep[c.start:c.stop] = False
    breaks = time_breaks(np.where(finite_t, t, np.nan)) if finite_t.all() else _breaks_finite(t)
    boundary = np.zeros(n, bool)
    for b in breaks:
        boundary[b.row] = True
    segment = np.full(n, -1, np.int64)
    k = 0
    for a, b in runs(keep):
        starts = [a] + [i for i in np.flatnonzero(boundary[a + 1:b]) + a + 1]
        for s0, s1 in zip(starts, starts[1:] + [b]):
            if (s1 - s0) * dt < SEGMENT_MIN_S:
                cuts.append(Cut(s0, s1, "time", f"a piece of {(s1 - s0) * dt:.1f} s between cuts or holes "
                                f"(shorter than {SEGMENT_MIN_S:g} s)", "time"))
                keep[s0:s1] = False
                continue
            segment[s0:s1] = k
            k += 1
    result = CheckResult(dt, keep, segment, sorted(cuts, key=lambda c: (c.start, c.signal)),
                         [{"row": b.row, "t_s": float(t[b.row]), "step_s": b.step_s, "kind": b.kind,
                           "what": b.describe(dt)} for b in breaks])
    if elevation_m is not None:
        result.elevation, result.elevation_weight = _elevation_status(t, v, elevation_m, dt)
    return result


def _breaks_finite(t: np.ndarray):
    idx = np.flatnonzero(np.isfinite(t))
    out = []
    for b in time_breaks(t[idx]):
        out.append(type(b)(int(idx[b.row]), b.step_s, b.kind))
    return out


def _cruise_cuts(v, pedal_pct, torque_nm, dt) -> list[Cut]:
    rest = (np.nan_to_num(pedal_pct, nan=100.0) <= PEDAL_ZERO_PCT) & (v > MOVING_MPS)
    drive = (np.nan_to_num(torque_nm) > CRUISE_TORQUE_NM) & (v > CRUISE_SPEED_MPS)
    margin = int(round(CRUISE_MARGIN_S / dt))
    out = []
    for a, b in runs(rest):
        driven_s = np.count_nonzero(drive[a:b]) * dt
        if driven_s >= CRUISE_MIN_S:
            out.append(Cut(max(a - margin, 0), min(b + margin, len(v)), "torque",
                           f"drive torque up to {np.nanmax(torque_nm[a:b]):.0f} Nm for {driven_s:.1f} s with the "
                           "pedal at zero (cruise control: the torque does not follow the pedal)", "follow"))
    return out


def _held_torque_cuts(v, pedal_pct, torque_nm, dt, torque_peak_nm) -> list[Cut]:
    """Stretches of HELD_MIN_S or more where the torque stays within +-HELD_TORQUE_NM of its
    start while the pedal travels HELD_PEDAL_PCT or more (moving, a drive torque above
    HELD_DRIVE_NM and below the envelope)."""
    n = len(v)
    w = max(int(round(HELD_MIN_S / dt)), 2)
    tq = np.nan_to_num(torque_nm)
    ped = np.nan_to_num(pedal_pct)
    free = (v > CRUISE_SPEED_MPS) & (tq < NEAR_PEAK_SHARE * torque_peak_nm) & (tq > HELD_DRIVE_NM)
    flag = np.zeros(n, bool)
    for a in range(0, n - w + 1, max(w // 5, 1)):
        b = a + w
        if not free[a:b].all():
            continue
        if np.ptp(tq[a:b]) <= 2.0 * HELD_TORQUE_NM and np.ptp(ped[a:b]) >= HELD_PEDAL_PCT:
            flag[a:b] = True
    margin = int(round(CRUISE_MARGIN_S / dt))
    out = []
    for a, b in runs(flag):
        out.append(Cut(max(a - margin, 0), min(b + margin, n), "torque",
                       f"torque held at {np.median(tq[a:b]):.0f} Nm for {(b - a) * dt:.1f} s while the pedal moved "
                       f"{np.ptp(ped[a:b]):.0f} % (cruise control with the foot on the pedal: the torque does not "
                       "follow the pedal)", "follow"))
    return out


def _elevation_status(t, v, z, dt) -> tuple[dict, np.ndarray]:
    """Whether the elevation channel is usable, and the weight of each row's elevation."""
    finite = np.isfinite(z)
    weight = finite.astype(float)
    distance_m = float(np.sum(v) * dt)
    if finite.sum() < 2 or np.nanmax(z) - np.nanmin(z) < ELEVATION_FLAT_M:
        span = float(np.nanmax(z) - np.nanmin(z)) if finite.any() else 0.0
        return ({"usable": False, "reason": f"flat: spans {span:.2f} m over {distance_m / 1000:.1f} km of "
                 "driving (no elevation measured)", "span_m": span}, np.zeros_like(weight))
    standing = v <= 0.1
    dz = np.abs(np.diff(np.where(finite, z, 0.0), prepend=z[0] if finite[0] else 0.0))
    moved_standing = float(np.sum(dz[standing & finite]))
    interp = _linear_in_time(t, v, z, dt)
    weight[interp | standing] = 0.0
    held_s = 0.0
    for a, b in _held_runs(z, v > MOVING_MPS, 2):
        held_s += (b - a) * dt
    moving = v > MOVING_MPS
    share = float(np.sum(interp & moving) / max(np.sum(moving), 1))
    status = {"usable": share < INTERPOLATED_MAX_SHARE, "span_m": float(np.nanmax(z) - np.nanmin(z)),
              "changed_standing_m": moved_standing, "interpolated_moving_share": share,
              "held_moving_s": held_s}
    if share >= INTERPOLATED_MAX_SHARE:
        status["reason"] = f"interpolated in time on {100 * share:.0f} % of the driving (not measured)"
    return status, weight


def _linear_in_time(t, v, z, dt) -> np.ndarray:
    """Rows whose elevation is a straight line in time over LINEAR_MIN_S while the speed varies.

    A measured elevation follows the road, so it is linear in time only where the car is
    (linear in distance and) at constant speed; a logger that lost its fix draws a line in time
    instead, through stops and speed changes. Windows of LINEAR_MIN_S, half overlapping: the
    residual of a straight line in time within three steps of the channel's resolution, a slope,
    and a speed that varies by more than 1 m/s.
    """
    out = np.zeros(len(z), bool)
    finite = np.isfinite(z)
    steps = np.abs(np.diff(z[finite]))
    quantum = float(np.min(steps[steps > 0])) if np.any(steps > 0) else 0.01
    w = max(int(round(LINEAR_MIN_S / dt)), 3)
    for a in range(0, len(z) - w + 1, w // 2):
        b = a + w
        zz, tt = z[a:b], t[a:b]
        if not np.all(np.isfinite(zz)) or np.ptp(v[a:b]) < 1.0:
            continue
        coef = np.polyfit(tt - tt[0], zz, 1)
        resid = zz - np.polyval(coef, tt - tt[0])
        if abs(coef[0]) * LINEAR_MIN_S > 3 * quantum and np.max(np.abs(resid)) <= 3 * quantum:
            out[a:b] = True
    return out
