"""Realism against measured logs: each figure of a trace beside the logs' spread, and distances
between speed-acceleration distributions with the logs' own noise floor.

The logs are judged trip by trip: each log's figures (:func:`pipeline.realism.realism_figures`)
make the spread (median, inter-quartile range, range over the logs); a figure of a lap is
*within the range* if it lies between the logs' smallest and largest value, and, for the
figures that also carry a median target, *within the IQR* if it lies between their quartiles.
A dynamics figure of a speed bin counts for a log only when the bin has the 150 points with
a > 0.1 m/s² that the RDE rules ask of it (Regulation (EU) 2017/1151, Annex IIIA, Appendix 7a),
so a trip with a minute on the motorway does not set the motorway spread.

The speed-acceleration frequency distribution (SAFD) counts the moving 1 Hz seconds
(v > 2 m/s) in cells of 5 km/h by 0.25 m/s² (values beyond the outer cells counted in them).
Two distributions are compared by the Hellinger distance ``sqrt(1 - sum(sqrt(p q)))``, 0 for
the same distribution, 1 for disjoint ones: over all moving seconds, and per RDE speed bin on
the distribution within the bin. Part of any distance is sampling noise, so the logs' own
*noise floor* stands beside it: the distance between two halves of the logs (alternate logs in
name order) and each log's distance to all other logs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evtorque.pipeline.realism.grid import (
    BINS,
    KMH_PER_MPS,
    acceleration_mps2,
    json_number,
    resample_1hz,
    speed_bin_masks,
    stretches,
)
from evtorque.pipeline.realism.human import MOVING_MIN_MPS
from evtorque.pipeline.realism.rde import N_POS_MIN

# (block, key, label, unit, median target): the figures judged against the logs; the median
# target (the lap within the logs' inter-quartile range) is asked where issue 26 asks it
JUDGED = (
    ("dynamics.urban", "rpa_mps2", "urban RPA", "m/s²", True),
    ("dynamics.urban", "va_pos95_m2ps3", "urban v·a_pos[95]", "m²/s³", True),
    ("dynamics.rural", "rpa_mps2", "rural RPA", "m/s²", False),
    ("dynamics.rural", "va_pos95_m2ps3", "rural v·a_pos[95]", "m²/s³", False),
    ("dynamics.motorway", "rpa_mps2", "motorway RPA", "m/s²", False),
    ("dynamics.motorway", "va_pos95_m2ps3", "motorway v·a_pos[95]", "m²/s³", False),
    ("human", "steady_share_pct", "steady share", "%", True),
    ("human", "accel_std_mps2", "acceleration std", "m/s²", False),
    ("human", "stops_per_km", "stops per km", "1/km", False),
    ("human", "stop_median_s", "median stop", "s", False),
    ("pedal", "reversals_per_min", "pedal reversals", "1/min", True),
    ("pedal", "rate_median_pct_per_s", "pedal rate median", "%/s", False),
    ("pedal", "rate_p90_pct_per_s", "pedal rate p90", "%/s", False),
    ("pedal", "held_share_pct", "pedal held >= 0.5 s", "% moving", False),
    ("pedal", "zero_pedal_share_pct", "zero pedal", "% moving", False),
    ("pedal", "liftoffs_per_km", "lift-offs", "1/km", False),
    ("pedal", "torque_rate_p95_nm_per_s", "torque rate p95", "Nm/s", False),
    ("pedal", "torque_rate_urban_p95_nm_per_s", "torque rate p95, urban", "Nm/s", False),
    ("pedal", "torque_rate_held_p95_nm_per_s", "torque rate p95, pedal held", "Nm/s", False),
    ("pedal", "slow_share_pct", "below 15 km/h", "% moving", False),
    ("pedal", "torque_p01_nm", "torque p1", "Nm", False),
)
SAFD_SPEED_BIN_KMH = 5.0
SAFD_ACCEL_BIN_MPS2 = 0.25
SAFD_SPEED_EDGES_KMH = np.arange(0.0, 200.0 + SAFD_SPEED_BIN_KMH / 2, SAFD_SPEED_BIN_KMH)
SAFD_ACCEL_EDGES_MPS2 = np.arange(-5.0, 5.0 + SAFD_ACCEL_BIN_MPS2 / 2, SAFD_ACCEL_BIN_MPS2)


def figure_name(block: str, key: str) -> str:
    """The dotted name of a judged figure, e.g. ``pedal.reversals_per_min``."""
    return f"{block}.{key}"


def figure_value(figures: dict, block: str, key: str):
    """A figure out of a realism block (None where absent or, for a bin, with too few points)."""
    node = figures
    for part in block.split("."):
        node = node.get(part) if isinstance(node, dict) else None
    if not isinstance(node, dict):
        return None
    if block.startswith("dynamics.") and (node.get("n_pos") or 0) < N_POS_MIN:
        return None
    return node.get(key)


def log_spread(figures_by_log: dict[str, dict]) -> dict:
    """Median, quartiles and range of each judged figure over the logs.

    Returns
    -------
    dict
        figure name -> ``{"label", "unit", "median_target", "n", "median", "q25", "q75", "min",
        "max"}`` (numbers None where no log has the figure).
    """
    out = {}
    for block, key, label, unit, median_target in JUDGED:
        values = np.array([v for v in (figure_value(f, block, key) for f in figures_by_log.values())
                           if v is not None], dtype=float)
        stats = dict.fromkeys(("median", "q25", "q75", "min", "max"))
        if values.size:
            q25, med, q75 = np.percentile(values, [25, 50, 75])
            stats = {"median": med, "q25": q25, "q75": q75, "min": values.min(), "max": values.max()}
        out[figure_name(block, key)] = {"label": label, "unit": unit, "median_target": median_target,
                                        "n": int(values.size),
                                        **{k: json_number(v, 4) for k, v in stats.items()}}
    return out


def judge(figures: dict, spread: dict) -> dict:
    """Each judged figure of one trace beside the logs' spread.

    Returns
    -------
    dict
        figure name -> ``{"value", "within_range", "within_iqr"}`` (``within_iqr`` only for the
        figures with a median target; None where the trace or the logs lack the figure).
    """
    out = {}
    for block, key, _, _, median_target in JUDGED:
        name = figure_name(block, key)
        s = spread[name]
        value = figure_value(figures, block, key)
        known = value is not None and s["min"] is not None
        entry = {"value": value,
                 "within_range": bool(s["min"] <= value <= s["max"]) if known else None}
        if median_target:
            entry["within_iqr"] = bool(s["q25"] <= value <= s["q75"]) if known else None
        out[name] = entry
    return out


def summarise_judgement(judgement: dict) -> dict:
    """Counts of a :func:`judge` result: figures judged, within the range, within the IQR, and
    the names of those outside."""
    judged = {k: v for k, v in judgement.items() if v["within_range"] is not None}
    outside = sorted(k for k, v in judged.items() if not v["within_range"])
    iqr = {k: v for k, v in judged.items() if v.get("within_iqr") is not None}
    return {"judged": len(judged), "within_range": len(judged) - len(outside), "outside_range": outside,
            "median_targets": len(iqr), "within_iqr": sum(v["within_iqr"] for v in iqr.values()),
            "outside_iqr": sorted(k for k, v in iqr.items() if not v["within_iqr"])}


# ---- speed-acceleration distributions ------------------------------------------------------------
@dataclass(frozen=True)
class MovingSeconds:
    """The moving 1 Hz seconds of one or more traces: speed (km/h) and acceleration (m/s²)."""

    speed_kmh: np.ndarray
    accel_mps2: np.ndarray

    @classmethod
    def of_trace(cls, t_s, speed_mps, segment=None) -> "MovingSeconds":
        """Resampled and differentiated stretch by stretch (nothing across a cut)."""
        t = np.asarray(t_s, dtype=float)
        v = np.asarray(speed_mps, dtype=float)
        vs, accs = [], []
        for piece in stretches(segment, t.size, min_samples=3):
            if t[piece.stop - 1] - t[piece.start] < 2.0:  # fewer than three 1 Hz points
                continue
            v1 = resample_1hz(t[piece], v[piece])[1]
            vs.append(v1)
            accs.append(acceleration_mps2(v1))
        v1 = np.concatenate(vs) if vs else np.zeros(0)
        a1 = np.concatenate(accs) if accs else np.zeros(0)
        moving = v1 > MOVING_MIN_MPS
        return cls(v1[moving] * KMH_PER_MPS, a1[moving])

    @classmethod
    def pooled(cls, parts) -> "MovingSeconds":
        parts = list(parts)
        return cls(np.concatenate([p.speed_kmh for p in parts]) if parts else np.zeros(0),
                   np.concatenate([p.accel_mps2 for p in parts]) if parts else np.zeros(0))

    def histogram(self, mask=None) -> np.ndarray:
        """Counts per (speed, acceleration) cell, outer cells taking what lies beyond them."""
        v, a = self.speed_kmh, self.accel_mps2
        if mask is not None:
            v, a = v[mask], a[mask]
        eps = 1e-9
        v = np.clip(v, SAFD_SPEED_EDGES_KMH[0], SAFD_SPEED_EDGES_KMH[-1] - eps)
        a = np.clip(a, SAFD_ACCEL_EDGES_MPS2[0], SAFD_ACCEL_EDGES_MPS2[-1] - eps)
        return np.histogram2d(v, a, bins=[SAFD_SPEED_EDGES_KMH, SAFD_ACCEL_EDGES_MPS2])[0]

    def bin_masks(self) -> dict[str, np.ndarray]:
        return speed_bin_masks(self.speed_kmh / KMH_PER_MPS)


def hellinger(counts_p: np.ndarray, counts_q: np.ndarray) -> float | None:
    """Hellinger distance between two histograms of the same cells (None if either is empty)."""
    sp, sq = float(np.sum(counts_p)), float(np.sum(counts_q))
    if sp <= 0 or sq <= 0:
        return None
    bc = float(np.sum(np.sqrt(counts_p / sp * counts_q / sq)))
    return float(np.sqrt(max(0.0, 1.0 - bc)))


def safd_distance(p: MovingSeconds, q: MovingSeconds) -> dict:
    """Hellinger distances of two SAFDs: ``all`` (every moving second) and per RDE speed bin."""
    out = {"all": json_number(hellinger(p.histogram(), q.histogram()), 4)}
    mp, mq = p.bin_masks(), q.bin_masks()
    for b in BINS:
        out[b] = json_number(hellinger(p.histogram(mp[b]), q.histogram(mq[b])), 4)
    out["seconds"] = [int(p.speed_kmh.size), int(q.speed_kmh.size)]
    return out


def noise_floor(log_seconds: dict[str, MovingSeconds]) -> dict:
    """The logs' own distances: two halves (alternate logs in name order), each log to the rest.

    Returns
    -------
    dict
        ``halves`` (a :func:`safd_distance` result, with the logs of each half) and
        ``log_to_rest`` (per bin and ``all``: median and max over the logs).
    """
    names = sorted(log_seconds)
    first, second = names[0::2], names[1::2]
    halves = safd_distance(MovingSeconds.pooled(log_seconds[n] for n in first),
                           MovingSeconds.pooled(log_seconds[n] for n in second))
    halves["logs"] = [first, second]
    per_log = {n: safd_distance(log_seconds[n], MovingSeconds.pooled(log_seconds[m] for m in names if m != n))
               for n in names} if len(names) > 1 else {}
    to_rest = {}
    for key in ("all",) + BINS:
        values = np.array([d[key] for d in per_log.values() if d[key] is not None], dtype=float)
        to_rest[key] = ({"median": json_number(np.median(values), 4), "max": json_number(values.max(), 4)}
                        if values.size else {"median": None, "max": None})
    return {"halves": halves, "log_to_rest": to_rest}
