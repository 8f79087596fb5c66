"""Bounds on the sizes a user types (seeds, durations, spans, bins, job counts, the posted speeds of
a network's roads), with the reasons.

A value beyond them is not a bigger job but a typo or a unit slip, and taking it literally ends in
a memory error or a hang (a CSV whose time column spans 1e13 s asked for 728 TiB; a torque bin of
1e-6 Nm for 229 GiB). Each check raises InputError with one line naming the field.
"""

from __future__ import annotations

import math

from evtorque.pipeline.errors import InputError

SEED_MAX = 2**31 - 1  # SUMO's --seed is a C int (a larger one: "Could not parse commandline options")
DURATION_MIN_S = 1.0  # ten samples at 0.1 s: the least the driver + BEV and the summary work on
DURATION_MAX_S = 86_400.0  # one day of driving: 15 times the paper's 5,600 s lap
CYCLE_SAMPLES_MAX = 2_000_000  # a day at 0.1 s is 864,000 samples; a cycle's grid stays below this
COVERAGE_BINS_MAX = 2_000_000  # the default grid has 24,640 bins; 2e6 bools per mask stay small
BATCH_JOBS_MAX = 10_000  # 10,000 default laps are two months of one core: more is a slip


def check_seed(value, name: str = "seed") -> int:
    """An integer seed in 0..SEED_MAX."""
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= SEED_MAX:
        raise InputError(f"{name}: {value!r}; expected an integer in 0..{SEED_MAX}")
    return int(value)


def check_duration(value, name: str = "duration_s") -> float | None:
    """None (the whole run) or simulated seconds in DURATION_MIN_S..DURATION_MAX_S."""
    if value is None:
        return None
    ok = not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)
    if not ok or not DURATION_MIN_S <= value <= DURATION_MAX_S:
        raise InputError(f"{name}: {value!r}; expected simulated seconds in "
                         f"{DURATION_MIN_S:g}..{DURATION_MAX_S:g}")
    return float(value)


def check_percent(value, name: str, what: str) -> float | None:
    """None (the job's default) or a share in (0, 100] %: `what` names it in the error line."""
    if value is None:
        return None
    try:
        share = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: got {value!r}; expected {what} in (0, 100] %") from None
    if not 0.0 < share <= 100.0:
        raise InputError(f"{name}: got {value!r}; expected {what} in (0, 100] %")
    return share


# Posted speeds the roads of each class have, km/h (the ego asks for up to 1.12 times the limit,
# pipeline.scenario.model.EgoStyle). No road is posted below walking pace (living streets,
# "Schrittgeschwindigkeit", 4-7 km/h; the OSM import's living_street 10 km/h). Urban streets are
# posted at most 60-70 km/h (StVO §45 allows 70 km/h on city arterials; RASt 06 designs them for
# up to 70 km/h; an edge without a road_class is urban up to 55 km/h); rural roads at most
# 100-120 km/h (StVO §3: 100; US rural highways up to 75 mph, 121 km/h; scenario new's rural limits
# go to 130); motorways at most 140 km/h where a limit is posted (Poland, Bulgaria), and an
# unrestricted section is written as a limit above the car's top speed (rwd_loop 200 km/h, the OSM
# import 150 km/h for maxspeed=none). Beyond these a value is a typo or a unit slip: km/h typed
# into SUMO's m/s makes 50 km/h read 180 and 130 km/h read 468; urban streets at 1,000 km/h built
# and drove before (issue 27).
POSTED_SPEED_KMH = {"urban": (4.0, 80.0), "suburban": (4.0, 130.0), "highway": (4.0, 300.0)}
ROAD_CLASSES = tuple(POSTED_SPEED_KMH)


def check_posted_speed(speed_kmh: float, road_class: str, where: str) -> None:
    """InputError naming `where` (a file and an edge) if a road of `road_class` is posted at
    `speed_kmh` outside `POSTED_SPEED_KMH`."""
    lo, hi = POSTED_SPEED_KMH[road_class]
    if not (math.isfinite(speed_kmh) and lo <= speed_kmh <= hi):
        raise InputError(f"{where}: posted at {speed_kmh:.4g} km/h; expected {lo:g}..{hi:g} km/h on {road_class} "
                         "roads (pipeline.limits; SUMO's speed is in m/s)")
