"""How the foot moves: figures of the accelerator pedal and the motor torque, on their own grid.

The RDE figures judge the speed; these judge the pedal, which a torque model sees directly. They
are taken on the data's own time step (0.1 s in evtorque's datasets and in the i3 logs), never
resampled, stretch by stretch (the ``segment`` column of a measured log: nothing across a cut),
and pooled over the stretches.

Definitions (not from a regulation; chosen so that a measured log and a simulated lap are judged
alike):

- *moving*: v > 2 m/s (as :mod:`pipeline.realism.human`); a step is moving if both its ends are;
- *reversal*: a turning point of the pedal with a hysteresis of 0.5 %: after a rise the pedal must
  fall by more than 0.5 % below its highest point to count a reversal, and the other way round.
  The hysteresis keeps sensor noise and quantisation from counting as movements, and a slow
  movement (a few %/s) counts as much as a fast one;
- *rate*: |p(t + 0.5 s) - p(t)| / 0.5 s over the moving samples, %/s; its distribution is given
  by the median and the 90th percentile. The half second keeps a logger's repeated samples
  (the i3 logs repeat a value in about 1 of 10 steps mid-ramp, a sample-and-hold of the CAN
  message, not of the foot) from splitting a ramp into a held step and a double one;
- *held*: the share of moving time in holds, runs of steps with |delta pedal| <= 0.05 % that
  last at least 0.5 s (shorter runs are mostly those repeated samples);
- *zero pedal*: pedal <= 0.5 %; a *lift-off* is a moving step from above to zero pedal;
- *torque rate*: 95th percentile of |delta torque| / delta t over moving steps, Nm/s; the same
  over the moving steps below 60 km/h (*urban*: the route's mix apart) and over those where the
  pedal is held (|delta pedal| <= 0.05 %: what the torque does that the foot does not, e.g. the
  map's change with the speed at a held pedal);
- *slow share*: the share of the moving samples below 15 km/h (where a one-pedal car's map
  changes most with the speed).
"""

from __future__ import annotations

import numpy as np

from evtorque.pipeline.realism.grid import URBAN_MAX_KMH, json_number, stretches
from evtorque.pipeline.realism.human import MOVING_MIN_MPS

REVERSAL_HYSTERESIS_PCT = 0.5
ZERO_PEDAL_MAX_PCT = 0.5
HELD_STEP_MAX_PCT = 0.05
RATE_WINDOW_S = 0.5
HOLD_MIN_S = 0.5
URBAN_MAX_MPS = URBAN_MAX_KMH / 3.6  # the RDE's urban speed bin
SLOW_MAX_MPS = 15.0 / 3.6


def count_reversals(pedal_pct: np.ndarray, hysteresis_pct: float = REVERSAL_HYSTERESIS_PCT) -> int:
    """Turning points of a pedal trace with a hysteresis, see the module's definitions.

    The first movement beyond the hysteresis sets the direction and is no reversal; each later
    change of direction by more than ``hysteresis_pct`` from the extreme since the last one is.

    Examples: ``[0, 10, 0]`` has 1 reversal, ``[0, 10, 9.8, 10, 0]`` 1 (the dip of 0.2 % is
    within the hysteresis), ``[0, 10, 9, 10]`` 2.
    """
    p = np.asarray(pedal_pct, dtype=float)
    if p.size < 2:
        return 0
    direction, extreme, reversals = 0, p[0], 0
    for x in p[1:]:
        if direction == 0:
            if abs(x - extreme) > hysteresis_pct:
                direction, extreme = (1 if x > extreme else -1), x
        elif direction == 1:
            if x > extreme:
                extreme = x
            elif extreme - x > hysteresis_pct:
                direction, extreme, reversals = -1, x, reversals + 1
        else:
            if x < extreme:
                extreme = x
            elif x - extreme > hysteresis_pct:
                direction, extreme, reversals = 1, x, reversals + 1
    return reversals


def pedal_figures(t_s, speed_mps, pedal_pct, *, torque_nm=None, segment=None) -> dict:
    """Figures of the accelerator pedal (and the torque, if given) of a trace.

    Parameters
    ----------
    t_s : array of shape (n_samples,), s, strictly increasing within each stretch
    speed_mps, pedal_pct : arrays of shape (n_samples,), m/s and %
    torque_nm : array of shape (n_samples,), Nm, optional
    segment : array of shape (n_samples,), optional
        Stretch labels; steps between two stretches are not steps.

    Returns
    -------
    dict
        ``reversals_per_min`` (per minute of moving time), ``rate_median_pct_per_s``,
        ``rate_p90_pct_per_s``, ``held_share_pct`` (of the moving time),
        ``zero_pedal_share_pct`` (of the moving samples), ``liftoffs_per_km``, and with a
        torque ``torque_rate_p95_nm_per_s``, ``torque_rate_urban_p95_nm_per_s``,
        ``torque_rate_held_p95_nm_per_s`` and ``torque_p01_nm`` / ``torque_p99_nm`` (moving
        samples); ``slow_share_pct`` (moving samples below 15 km/h). JSON-ready, None where
        undefined.
    """
    t = np.asarray(t_s, dtype=float)
    v = np.asarray(speed_mps, dtype=float)
    p = np.asarray(pedal_pct, dtype=float)
    tq = None if torque_nm is None else np.asarray(torque_nm, dtype=float)
    for name, arr in (("speed_mps", v), ("pedal_pct", p), ("torque_nm", tq)):
        if arr is not None and arr.shape != t.shape:
            raise ValueError(f"{name}: shape {arr.shape}; expected {t.shape} like t_s")
    same, step, dt = _moving_steps(t, v, segment)
    held = step & (np.abs(np.diff(p)) <= HELD_STEP_MAX_PCT)  # moving steps with the pedal held
    moving = v > MOVING_MIN_MPS
    moving_s = float(np.sum(dt[step]))
    reversals = sum(count_reversals(p[piece]) for piece in stretches(segment, t.size))
    rate = pedal_rates(t, v, p, segment)
    zero = p <= ZERO_PEDAL_MAX_PCT
    liftoffs = int(np.sum(step & zero[1:] & ~zero[:-1]))
    distance_km = float(np.sum(0.5 * (v[1:] + v[:-1])[same] * dt[same])) / 1000.0
    n_moving = int(moving.sum())

    def pct(x, q, nd=3):
        return json_number(np.percentile(x, q), nd) if x.size else None

    out = {
        "reversals_per_min": json_number(reversals / (moving_s / 60.0), 2) if moving_s > 0 else None,
        "rate_median_pct_per_s": pct(rate, 50),
        "rate_p90_pct_per_s": pct(rate, 90),
        "held_share_pct": json_number(100.0 * _held_s(held, dt) / moving_s, 2) if moving_s > 0 else None,
        "zero_pedal_share_pct": json_number(100.0 * np.mean(zero[moving]), 2) if n_moving else None,
        "liftoffs_per_km": json_number(liftoffs / distance_km, 3) if distance_km > 0 else None,
        "slow_share_pct": json_number(100.0 * np.mean(v[moving] < SLOW_MAX_MPS), 2) if n_moving else None,
    }
    if tq is not None:
        rate_all = np.abs(np.diff(tq)) / np.where(dt > 0, dt, np.inf)
        urban = step & (v[1:] < URBAN_MAX_MPS) & (v[:-1] < URBAN_MAX_MPS)
        out["torque_rate_p95_nm_per_s"] = pct(rate_all[step], 95, 1)
        out["torque_rate_urban_p95_nm_per_s"] = pct(rate_all[urban], 95, 1)
        out["torque_rate_held_p95_nm_per_s"] = pct(rate_all[held], 95, 1)
        out["torque_p01_nm"] = pct(tq[moving], 1, 1)
        out["torque_p99_nm"] = pct(tq[moving], 99, 1)
    return out


def pedal_rates(t_s, speed_mps, pedal_pct, segment=None) -> np.ndarray:
    """|p(t + 0.5 s) - p(t)| / 0.5 s over the moving samples of each stretch, %/s.

    The window is the whole number of the trace's (median) steps nearest to 0.5 s; a pair counts
    when both ends are moving and in the same stretch and lie the window apart in time (no hole).
    """
    t = np.asarray(t_s, dtype=float)
    v = np.asarray(speed_mps, dtype=float)
    p = np.asarray(pedal_pct, dtype=float)
    if t.size < 2:
        return np.zeros(0)
    step_s = float(np.median(np.diff(t)))
    n = max(1, int(round(RATE_WINDOW_S / step_s)))
    if t.size <= n:
        return np.zeros(0)
    window_s = t[n:] - t[:-n]
    ok = (v[n:] > MOVING_MIN_MPS) & (v[:-n] > MOVING_MIN_MPS) & (np.abs(window_s - n * step_s) < 0.5 * step_s)
    if segment is not None:
        seg = np.asarray(segment)
        ok &= seg[n:] == seg[:-n]
    return np.abs(p[n:] - p[:-n])[ok] / window_s[ok]


def _held_s(still, dt) -> float:
    """Moving time in holds: runs of `still` steps (moving, |delta p| <= 0.05 %) lasting >= 0.5 s."""
    edges = np.diff(np.r_[0, still.astype(np.int8), 0])  # +1 where a run starts, -1 after it ends
    elapsed = np.r_[0.0, np.cumsum(np.where(still, dt, 0.0))]
    runs_s = elapsed[np.flatnonzero(edges == -1)] - elapsed[np.flatnonzero(edges == 1)]
    return float(runs_s[runs_s >= HOLD_MIN_S - 1e-9].sum())


def _moving_steps(t, v, segment):
    """(steps within a stretch, moving steps within a stretch, step lengths in s)."""
    same = np.ones(max(t.size - 1, 0), dtype=bool)
    if segment is not None:
        seg = np.asarray(segment)
        if seg.shape != t.shape:
            raise ValueError(f"segment: shape {seg.shape}; expected {t.shape} like t_s")
        same = seg[1:] == seg[:-1]
    dt = np.diff(t)
    moving = v > MOVING_MIN_MPS
    return same, same & moving[1:] & moving[:-1] & (dt > 0), dt
