"""Closing coverage gaps: turn the gaps of a coverage.json into manoeuvres of the SUMO ego.

What reaches a gap, by its kind (coverage's `manoeuvre` and `flat_accel_mps2`, the moment of the
gap's centre expressed as an acceleration on a flat road):
- moment above what steady driving needs (climbs, kick-downs, standing starts): the ego is slowed
  to the gap's lower speed on a free road and then re-accelerates with a maximum acceleration
  drawn from what the gap's moments stand for (up to more than the car can give: full pedal);
- light pedal at speed (cruise, descent): the ego eases off slowly from above the gap's speed
  range to its lower end, so the driver holds a partial pedal below the road load;
- standing starts also raise the share of sporty launches.
Each event fires at a distance along the route where the posted limit is high enough, spread
over the lap; `scenario new --fill-gaps` bakes the same plan into a scenario's [gap_filling].
"""

from __future__ import annotations

import json
import random
from pathlib import Path


from pipeline.errors import InputError, check_input_file
from pipeline.scenario.manoeuvres import Manoeuvre, ManoeuvrePlan
from vehicle.constants import MPS_PER_KMH

MAX_EVENTS = 40


def load_gaps(path: str | Path) -> list[dict]:
    path = check_input_file(path, "a coverage.json from evtorque coverage")
    try:
        doc = json.loads(path.read_text())
    except UnicodeDecodeError:
        raise InputError(f"{path}: not text; expected a coverage.json from evtorque coverage") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: not valid JSON ({exc.msg} at line {exc.lineno})") from None
    gaps = doc.get("gaps") if isinstance(doc, dict) else None
    if not isinstance(gaps, list):
        raise InputError(f"{path}: field 'gaps' missing; expected a coverage.json from evtorque coverage")
    for i, gap in enumerate(gaps):
        if not isinstance(gap, dict):
            raise InputError(f"{path}: gaps[{i}] is {type(gap).__name__}; expected an object from evtorque coverage")
        for key in ("size_bins", "speed_kmh", "flat_accel_mps2", "manoeuvre"):
            if key not in gap:
                raise InputError(f"{path}: gaps[{i}].{key} missing; expected the keys of evtorque coverage")
    return gaps


def plan_manoeuvres(gaps: list[dict], *, seed: int, max_events: int = MAX_EVENTS) -> ManoeuvrePlan:
    """Manoeuvre kinds and speeds for the gaps (largest first); no route positions yet."""
    rng = random.Random(seed * 104729 + 17)
    total = sum(max(int(g["size_bins"]), 1) for g in gaps) or 1
    events: list[Manoeuvre] = []
    standing = 0
    for gap in gaps:
        share = max(int(g_size := gap["size_bins"]), 1) / total
        n = max(1, int(round(share * max_events))) if g_size >= 2 else 0
        v_lo, v_hi = (float(v) * MPS_PER_KMH for v in gap["speed_kmh"])
        if gap["manoeuvre"] == "standing_start" or v_hi < 4.0:
            standing += n
            continue
        for _ in range(n):
            if len(events) >= max_events:
                break
            v_from = max(rng.uniform(v_lo, v_hi - 0.3 * (v_hi - v_lo)), 3.0)
            if gap["flat_accel_mps2"] > 0.2:
                accel = min(4.8, max(0.6, rng.uniform(0.8, 2.2) * float(gap["flat_accel_mps2"])))
                lo = max(v_from + 6.0, min(v_hi, v_from + 14.0))
                events.append(Manoeuvre("reaccelerate", from_mps=round(v_from, 2), accel_mps2=round(accel, 2),
                                        min_limit_mps=round(lo, 2), max_limit_mps=round(v_from + 25.0, 2)))
            else:
                lo = max(v_from + 4.0, min(v_hi, v_from + 10.0))
                events.append(Manoeuvre("ease", from_mps=round(v_from, 2), rate_mps2=0.25,
                                        min_limit_mps=round(lo, 2), max_limit_mps=round(v_from + 20.0, 2)))
    sporty_share = min(0.8, 0.3 + 0.02 * standing)
    return ManoeuvrePlan(tuple(events), round(sporty_share, 3), len(gaps))


def scenario_adjustments(gaps: list[dict], params) -> dict:
    """Generator parameters that help with gaps no manoeuvre reaches on the given roads.

    Moderate pedal at motorway speed on a climb: steeper motorway grades (up to 6 %).
    """
    fast_climbs = sum(g["size_bins"] for g in gaps if g["manoeuvre"] == "climb" and g["speed_kmh"][1] > 90.0)
    if fast_climbs >= 10:
        return {"highway_max_grade_pct": min(6.0, params.highway_max_grade_pct + 1.5)}
    return {}
