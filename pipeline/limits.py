"""Bounds on the sizes a user types (seeds, durations, spans, bins, job counts), with the reasons.

A value beyond them is not a bigger job but a typo or a unit slip, and taking it literally ends in
a memory error or a hang (a CSV whose time column spans 1e13 s asked for 728 TiB; a torque bin of
1e-6 Nm for 229 GiB). Each check raises InputError with one line naming the field.
"""

from __future__ import annotations

import math

from pipeline.errors import InputError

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
