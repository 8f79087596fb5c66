"""Closing coverage gaps: turn the unvisited drivable bins of a coverage.json into ego manoeuvres.

The coverage analysis says for every unvisited bin a driver can reach how it is held on the
roads the data drove (`pipeline.coverage.reach`: steady, accelerating or decelerating, with the
acceleration and the road grade). Bins are grouped into manoeuvres, each a speed programme of
the SUMO ego (`pipeline.scenario.manoeuvres`):

- ``accelerate``: slowed (or stopped) below a speed band, then through it at the acceleration
  that puts the moment into the bins (kick-downs where it exceeds what the car gives, which
  means full pedal; part-pedal accelerations in every speed band: leaving a town, overtaking on
  a rural road, merging). On a flat stretch when the flat road holds the bins, else on a climb of
  the grade the analysis found;
- ``decelerate``: from above a speed band down through it at a gentle rate, the driver holding a
  part pedal below the road load (lift-off and tip-in at speed, climbs that slow the car);
- ``hold``: a steady speed for a while on a stretch of the grade the bins need (cruise at mid
  and high speed, climbs and descents where the scenario has them);
- ``crawl``: stop-and-go below 15 km/h on a town road, as in a queue (creep, gear lash);
- ``limiter``: full pedal against the top-speed limiter where the posted limit allows it.

Groups are formed per speed band and acceleration level (per speed and grade for holds), the
largest first, at most `MAX_EVENTS` a lap; `place_events` then finds each a stretch of the route.
`scenario new --fill-gaps` bakes the same plan into a scenario's [gap_filling].
"""

from __future__ import annotations

import math
import random
from collections import defaultdict
from pathlib import Path


from evtorque.pipeline.errors import InputError, read_json_file
from evtorque.pipeline.limits import COVERAGE_BINS_MAX
from evtorque.pipeline.scenario.manoeuvres import Manoeuvre, ManoeuvrePlan
from evtorque.vehicle.constants import GRAVITY_MPS2

MAX_EVENTS = 60
CRAWL_MAX_MPS = 15.0 / 3.6        # stop-and-go in queues: below 15 km/h
BAND_RADPS = 100.0                # speed bands of the accelerate / decelerate groups
HOLD_BAND_RADPS = 50.0
ACCEL_LEVEL_MPS2 = 0.4            # acceleration levels of a group
FULL_PEDAL_PCT = 95.0
KICK_DOWN_MPS2 = 6.0              # asked of a full-pedal manoeuvre: more than any car here gives
HOLD_S = 6.0
_REQUIRED = ("bin_width", "grid", "vehicle", "gaps", "unvisited_drivable", "driver_reach")


def load_coverage_doc(path: str | Path, *, vehicle_name: str | None = None, rounds: bool = False) -> dict:
    """A coverage.json of `evtorque coverage`, checked as a whole: every field the planner reads
    (`rounds`: and those the rounds read) is there with values of its type and range, and of the
    same vehicle when ``vehicle_name`` is given (bins of another car are other bins). A hand-edited
    file (a bin width of 0, NaN or text in a row, ``gaps = "none"``) is one line naming the field."""
    doc = read_json_file(path, _EXPECTED)
    path = Path(path)
    if not isinstance(doc, dict):
        raise InputError(f"{path}: not a coverage.json (a {type(doc).__name__}); expected the JSON of evtorque coverage")
    for key in _REQUIRED + (_ROUNDS_REQUIRED if rounds else ()):
        if key not in doc:
            raise InputError(f"{path}: field '{key}' missing; expected a coverage.json of this evtorque version "
                             "(run evtorque coverage again)")
    _check_fields(path, doc, rounds)
    if vehicle_name is not None and doc["vehicle"] != vehicle_name:
        raise InputError(f"{path}: coverage of vehicle {doc['vehicle']!r}; expected one of {vehicle_name!r} "
                         "(the car this lap drives)")
    return doc


_EXPECTED = "a coverage.json from evtorque coverage"
_ROUNDS_REQUIRED = ("min_dwell_samples", "datasets", "coverage_pct", "coverage_2d")
_COLUMNS = ["pedal_pct", "omega_radps", "torque_nm", "kind", "accel_mps2", "grade_pct"]
_ROW_KINDS = ("steady", "accelerate", "decelerate")  # how a drivable bin is held (pipeline.coverage.reach)


def _is_number(value, lo: float = -math.inf, hi: float = math.inf) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value) \
        and lo <= value <= hi


def _check_fields(path: Path, doc: dict, rounds: bool) -> None:
    """InputError naming the first field of `doc` that is not what evtorque coverage writes."""
    def bad(field, value, expected):
        shown = repr(value)
        raise InputError(f"{path}: {field} = {shown[:80] + '...' if len(shown) > 80 else shown}; expected {expected} "
                         "(as evtorque coverage writes it)")

    widths = doc["bin_width"]
    if not isinstance(widths, dict) or set(widths) != set(_COLUMNS[:3]):
        bad("bin_width", widths, f"a bin width per axis ({', '.join(_COLUMNS[:3])})")
    for axis, width in widths.items():
        if not _is_number(width) or width <= 0:
            bad(f"bin_width.{axis}", width, "a bin width > 0")
    if not isinstance(doc["vehicle"], str) or not doc["vehicle"].strip():
        bad("vehicle", doc["vehicle"], "the vehicle's name")
    if not isinstance(doc["gaps"], list):
        bad("gaps", doc["gaps"], "a list of gaps")
    reach = doc["driver_reach"]
    if not isinstance(reach, dict) or not _is_number(reach.get("a_hold_mps2"), 1e-3, GRAVITY_MPS2 * 1.1):
        bad("driver_reach.a_hold_mps2", reach.get("a_hold_mps2") if isinstance(reach, dict) else reach,
            f"an acceleration in (0, {GRAVITY_MPS2 * 1.1:.1f}] m/s²")
    table = doc["unvisited_drivable"]
    if not isinstance(table, dict) or table.get("columns") != _COLUMNS or not isinstance(table.get("rows"), list):
        bad("unvisited_drivable", table if not isinstance(table, dict) else {k: table[k] for k in list(table)[:2]},
            f"the table {{columns: {_COLUMNS}, rows: [...]}}")
    if len(table["rows"]) > COVERAGE_BINS_MAX:
        bad("unvisited_drivable.rows", f"{len(table['rows'])} rows", f"at most {COVERAGE_BINS_MAX:,} (a grid's bins)")
    for i, row in enumerate(table["rows"]):
        if not (isinstance(row, list) and len(row) == 6 and _is_number(row[0], 0.0, 100.0) and _is_number(row[1])
                and _is_number(row[2]) and row[3] in _ROW_KINDS and _is_number(row[4], -11.0, 11.0)
                and _is_number(row[5], -100.0, 100.0)):
            bad(f"unvisited_drivable.rows[{i}]", row, "[pedal_pct 0..100, omega_radps, torque_nm, kind "
                f"({'/'.join(_ROW_KINDS)}), accel_mps2 within 1.1 g, grade_pct within 100] with finite numbers")
    needs = doc.get("needs_another_road", [])
    if not isinstance(needs, list) or not all(_needs_road_ok(n) for n in needs):
        bad("needs_another_road", needs, "a list of regions with size_bins, bounds and grade_needed_pct")
    if rounds:
        if isinstance(doc["min_dwell_samples"], bool) or not isinstance(doc["min_dwell_samples"], int) \
                or doc["min_dwell_samples"] < 1:
            bad("min_dwell_samples", doc["min_dwell_samples"], "an integer >= 1")
        datasets = doc["datasets"]
        if not isinstance(datasets, list) or not datasets \
                or not all(isinstance(d, dict) and isinstance(d.get("path"), str) and d["path"] for d in datasets):
            bad("datasets", doc["datasets"], "the datasets of the coverage, each with its path")
        for field, value in (("coverage_pct", doc["coverage_pct"]),
                             ("driver_reach.coverage_drivable_pct", reach.get("coverage_drivable_pct")),
                             ("coverage_2d.pedal_pct-omega_radps.coverage_pct", _get(doc, "coverage_2d",
                                                                                       "pedal_pct-omega_radps",
                                                                                       "coverage_pct"))):
            if not _is_number(value, 0.0, 100.0):
                bad(field, value, "a coverage in 0..100 %")
        if isinstance(reach.get("needs_road_bins"), bool) or not isinstance(reach.get("needs_road_bins"), int) \
                or reach["needs_road_bins"] < 0:
            bad("driver_reach.needs_road_bins", reach.get("needs_road_bins"), "a count of bins")


def _get(doc, *keys):
    for key in keys:
        doc = doc.get(key) if isinstance(doc, dict) else None
    return doc


def _needs_road_ok(region) -> bool:
    """A needs_another_road region as scenario_adjustments reads it."""
    if not isinstance(region, dict) or isinstance(region.get("size_bins"), bool) \
            or not isinstance(region.get("size_bins"), int):
        return False
    grade = region.get("grade_needed_pct")
    omega = _get(region, "bounds", "omega_radps")
    return (grade is None or (isinstance(grade, list) and len(grade) >= 1 and all(_is_number(g) for g in grade))) \
        and isinstance(omega, list) and len(omega) == 2 and all(_is_number(w) for w in omega)


def _level(value: float, step: float) -> int:
    return int(math.floor(value / step + 0.5))


def plan_manoeuvres(doc: dict, vehicle, *, seed: int, max_events: int = MAX_EVENTS) -> ManoeuvrePlan:
    """Manoeuvres for the unvisited drivable bins of a coverage document (largest groups first)."""
    from evtorque.vehicle import top_speed_mps
    from evtorque.vehicle.physics import road_load_force_n, torque_envelope_nm, wheel_force_n

    rng = random.Random(seed * 104729 + 17)
    rows = doc["unvisited_drivable"]["rows"]
    a_hold = float(doc["driver_reach"]["a_hold_mps2"])
    r_i = vehicle.wheel_radius_m / vehicle.gear_ratio
    top = float(top_speed_mps(vehicle))
    groups: dict[tuple, list] = defaultdict(list)
    for pedal, omega, torque, kind, accel, grade in rows:
        v = omega * r_i
        if v < CRAWL_MAX_MPS and kind != "decelerate":
            groups[("crawl",)].append(v)
        elif v >= 0.96 * top and pedal >= 50.0:
            groups[("limiter",)].append(v)
        elif kind == "steady":
            groups[("hold", _level(omega, HOLD_BAND_RADPS), _level(grade, 1.0))].append(v)
        elif kind == "accelerate":
            a_flat = (float(wheel_force_n(torque, vehicle)) - float(road_load_force_n(v, 0.0, vehicle))) \
                / vehicle.mass_equivalent_kg
            full = pedal >= FULL_PEDAL_PCT
            # on a flat road; faster than a_hold a passage leaves fewer samples than the dwell in
            # the bin, so the manoeuvre passes twice (visits add up); bins that only a climb would
            # hold for the dwell in one passage are listed by the analysis with that climb
            passes = 1 if a_flat <= a_hold else 2
            key = ("accelerate", int(omega // BAND_RADPS), "full" if full else _level(a_flat, ACCEL_LEVEL_MPS2), passes)
            groups[key].append(v)
        elif kind == "decelerate":
            groups[("decelerate", int(omega // BAND_RADPS), _level(-accel, 0.3), _level(grade, 2.0))].append(v)
    ranked = sorted(groups.items(), key=lambda kv: (-len(kv[1]), str(kv[0])))

    def full_accel(v):  # what full pedal gives on the flat at v (the ego asks a little more)
        env = float(torque_envelope_nm(v / r_i, vehicle))
        return (float(wheel_force_n(env, vehicle)) - float(road_load_force_n(v, 0.0, vehicle))) \
            / vehicle.mass_equivalent_kg + 0.2

    events: list[Manoeuvre] = []
    for key, speeds in ranked:
        if len(events) >= max_events:
            break
        events += _manoeuvres_for(key, speeds, rng, r_i=r_i, top=top, full_accel=full_accel)
    return ManoeuvrePlan(tuple(events[:max_events]), None, len(doc["gaps"]))


def _manoeuvres_for(key: tuple, speeds: list[float], rng: random.Random, *, r_i: float, top: float,
                    full_accel) -> list[Manoeuvre]:
    kind, n = key[0], len(speeds)
    if kind == "crawl":
        out = []
        for _ in range(min(3, 1 + n // 20)):
            phases = [(0.0, 1.5, 2.0)]
            for _ in range(4):
                phases += [(rng.uniform(1.5, 4.0), rng.uniform(0.3, 1.2), rng.uniform(0.5, 2.0)),
                           (rng.uniform(0.0, 1.0), rng.uniform(0.5, 1.2), rng.uniform(0.0, 1.5))]
            out.append(Manoeuvre("crawl", _rounded(phases), min_limit_mps=30 / 3.6, max_limit_mps=50 / 3.6 + 0.1,
                                 length_m=250.0, target_bins=n))
        return out
    if kind == "limiter":
        # up to the limiter at what the car still gives there, then held: full pedal against it
        return [Manoeuvre("limiter", ((top, 0.3, 20.0),), min_limit_mps=top, length_m=top * 60.0, target_bins=n)]
    if kind == "hold":
        v = max(sum(speeds) / n, CRAWL_MAX_MPS)
        g = float(key[2])
        return [Manoeuvre("hold", _rounded([(v, 1.2, HOLD_S)]), min_limit_mps=v + 0.5, grade_min_pct=g - 0.75,
                          grade_max_pct=g + 0.75, length_m=v * (HOLD_S + 4.0) + 100.0, target_bins=n)]
    band, level = key[1], key[2]
    v_lo, v_hi = band * BAND_RADPS * r_i, (band + 1) * BAND_RADPS * r_i
    if kind == "accelerate":
        passes = key[3]
        v0 = max(0.0, v_lo - 1.5)
        v1 = min(v_hi + 1.0, top)
        a = min(KICK_DOWN_MPS2, full_accel(0.5 * (v0 + v1))) if level == "full" else max(0.3, level * ACCEL_LEVEL_MPS2)
        start = (0.0, 2.0, 1.5) if v0 < 1.0 else (v0, 1.5, 1.0)
        phases = [start, (v1, a, 0.5)] * passes
        length = passes * ((v1 ** 2 - v0 ** 2) / (2.0 * min(a, 3.0)) + 30.0 * max(v0, 5.0) / 5.0) + 100.0
        return [Manoeuvre("accelerate", _rounded(phases), min_limit_mps=v1 + 0.5, grade_min_pct=-1.5,
                          grade_max_pct=1.5, length_m=length, target_bins=n)]
    grade_level = key[3]
    g_lo, g_hi = (-1.5, 1.5) if grade_level == 0 else (2.0 * grade_level - 1.0, 2.0 * grade_level + 1.5)
    # decelerate: from above the band down through it
    rate = max(0.15, level * 0.3)
    v1, v0 = min(v_hi + 1.0, top), max(v_lo - 0.5, 0.0)
    length = v1 * 3.0 + (v1 ** 2 - v0 ** 2) / (2.0 * rate) + 100.0
    return [Manoeuvre("decelerate", _rounded([(v1, 1.2, 1.0), (v0, rate, 0.5)]), min_limit_mps=v1 + 0.5,
                      grade_min_pct=g_lo, grade_max_pct=g_hi, length_m=length, target_bins=n)]


def _rounded(phases) -> tuple:
    return tuple((round(a, 2), round(b, 3), round(c, 2)) for a, b, c in phases)


MOTORWAY_MIN_MPS = 90.0 / 3.6     # motorway speed: above the RDE rural bin (60-90 km/h)


def scenario_adjustments(doc: dict, params, vehicle) -> dict:
    """Generator parameters that help with bins no road of the scenario holds.

    Bins that need a climb at motorway speed: steeper motorway grades (up to 6 %).
    """
    r_i = vehicle.wheel_radius_m / vehicle.gear_ratio
    fast_climbs = sum(n["size_bins"] for n in doc.get("needs_another_road", [])
                      if n.get("grade_needed_pct") and n["grade_needed_pct"][0] > 0
                      and n["bounds"]["omega_radps"][0] * r_i > MOTORWAY_MIN_MPS)
    if fast_climbs >= 10:
        return {"highway_max_grade_pct": min(6.0, params.highway_max_grade_pct + 1.5)}
    return {}
