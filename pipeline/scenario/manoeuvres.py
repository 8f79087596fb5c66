"""Ego manoeuvres of a lap (the coverage stage's gap-filling plan), as typed records.

The one intended back-edge of the data flow: `pipeline.coverage.gapfill` plans a
:class:`ManoeuvrePlan` from a coverage result; the scenario stores it (``[gap_filling]`` of
scenario.toml) and the SUMO run places its events on the route (:func:`place_events`).

A manoeuvre is a speed programme that the SUMO worker commands step by step (TraCI setSpeed,
with SUMO's safety checks on: leaders, signals and junctions still stop it): phases of a target
speed reached at a rate and then held, starting from whatever speed the ego has when it fires.
It fires on a stretch of the route whose posted limit and grade suit it. One that SUMO cannot
carry out (the ego stays more than `pipeline.sumo.worker.BLOCKED_MPS` below the commanded speed for
`BLOCKED_S`: a red light, a slow leader) is aborted and reported as failed; one that does not find
its stretch within `TRIGGER_WINDOW_M` of its point is skipped. Neither counts as done.
"""

from __future__ import annotations

import math
import random
from dataclasses import asdict, dataclass

import numpy as np

from evtorque.pipeline.errors import InputError

KINDS = ("accelerate", "decelerate", "hold", "crawl", "limiter")
SPACING_M = 700.0      # at least this far between the trigger points of two manoeuvres


@dataclass(frozen=True)
class Manoeuvre:
    """One speed programme: ``phases`` = ((to_mps, rate_mps2, hold_s), ...), run in order from
    the ego's speed at the trigger; fired where the posted limit lies in [min_limit_mps,
    max_limit_mps] and the grade in [grade_min_pct, grade_max_pct] over ``length_m``."""

    kind: str
    phases: tuple[tuple[float, float, float], ...]
    min_limit_mps: float
    max_limit_mps: float = 1e9
    grade_min_pct: float = -100.0
    grade_max_pct: float = 100.0
    length_m: float = 300.0
    target_bins: int = 0

    def __post_init__(self):
        object.__setattr__(self, "phases", tuple(tuple(float(x) for x in p) for p in self.phases))

    def duration_s(self, v0_mps: float) -> float:
        """Time the programme takes from speed v0 (ramps at their rates, then the holds)."""
        t, v = 0.0, v0_mps
        for to, rate, hold in self.phases:
            t += abs(to - v) / rate + hold
            v = to
        return t

    def as_dict(self) -> dict:
        d = asdict(self)
        d["phases"] = [list(p) for p in self.phases]
        return d


@dataclass(frozen=True)
class ManoeuvrePlan:
    """Manoeuvres without route positions; ``sporty_share`` (None: the scenario's own) sets the
    share of kick-down starts."""

    events: tuple[Manoeuvre, ...]
    sporty_share: float | None
    gaps_used: int

    def as_dict(self) -> dict:
        return {"events": [e.as_dict() for e in self.events], "sporty_share": self.sporty_share,
                "gaps_used": self.gaps_used}

    @classmethod
    def from_dict(cls, doc: dict, *, where: str = "gap_filling") -> "ManoeuvrePlan":
        """The plan of a scenario's [gap_filling] table (or its JSON form)."""
        try:
            events = tuple(Manoeuvre(**e) for e in doc["events"])
            share = doc.get("sporty_share")
            plan = cls(events, None if share is None else float(share), int(doc["gaps_used"]))
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(f"{where}: not a manoeuvre plan ({type(exc).__name__}: {exc}); expected "
                             "events, gaps_used (and sporty_share) as written by evtorque") from None
        for i, e in enumerate(plan.events):
            if e.kind not in KINDS:
                raise InputError(f"{where}: events[{i}].kind is {e.kind!r}; expected one of {', '.join(KINDS)}")
            bad = [p for p in e.phases if len(p) != 3 or not (p[0] >= 0 and p[1] > 0 and p[2] >= 0)
                   or not all(math.isfinite(x) for x in p)]
            if not e.phases or bad:
                raise InputError(f"{where}: events[{i}].phases: {list(bad[0]) if bad else []}; expected "
                                 "[to_mps >= 0, rate_mps2 > 0, hold_s >= 0] per phase")
        return plan


def scenario_plan(scenario) -> ManoeuvrePlan | None:
    """The plan a scenario carries in its [gap_filling] table (`scenario new --fill-gaps`), if any."""
    table = scenario.config.get("gap_filling")
    return ManoeuvrePlan.from_dict(table, where=f"scenario {scenario.name}: [gap_filling]") if table else None


def _route_grades(route_info: dict) -> tuple[np.ndarray, np.ndarray]:
    """(distance m, grade %) along the route from its elevation profile."""
    d = np.asarray(route_info.get("profile_distance_m") or [0.0, route_info["length_m"]], dtype=float)
    z = np.asarray(route_info.get("profile_elevation_m") or [0.0, 0.0], dtype=float)
    g = np.zeros_like(d)
    if len(d) > 1:
        g[:-1] = 100.0 * np.diff(z) / np.maximum(np.diff(d), 1e-6)
        g[-1] = g[-2]
    return d, g


def place_events(plan: ManoeuvrePlan, route_info: dict, *, seed: int) -> list[dict]:
    """Give each planned event a trigger distance on the route where limit and grade allow it.

    A candidate point lies on an edge (no ramp) whose limit is in the event's range, with the
    next ``length_m`` of the route inside the limit range and, over its first half, inside the
    grade range; points keep `SPACING_M` apart. Events are placed in the plan's order (the most
    useful first); one without a candidate is left out (``placed_events`` < ``events`` says so).

    Returns the events as the worker takes them (dicts with ``at_m``), ordered along the lap.
    """
    rng = random.Random(seed * 15485863 + 3)
    edges = route_info["edges"]
    start = np.concatenate([[0.0], np.cumsum([e["length_m"] for e in edges])])
    limit = np.array([e["speed_mps"] for e in edges])
    ramp = np.array(["ramp" in e["id"] or bool(e.get("on_ramp")) for e in edges])
    d_prof, g_prof = _route_grades(route_info)
    step = 50.0
    pts = np.arange(20.0, max(start[-1] - 200.0, 20.0), step)
    k_pt = np.clip(np.searchsorted(start, pts, side="right") - 1, 0, len(edges) - 1)
    lim_pt = limit[k_pt]
    grade_pt = np.interp(pts, d_prof, g_prof)
    used: list[float] = []
    placed = []
    for ev in plan.events:
        n_len = max(1, int(ev.length_m // step))
        n_half = max(1, n_len // 2)
        ok = (lim_pt >= ev.min_limit_mps - 0.1) & (lim_pt <= ev.max_limit_mps) & ~ramp[k_pt]
        # the stretch ahead: every point inside the limit range, the first half inside the grades
        win_ok = np.lib.stride_tricks.sliding_window_view(np.r_[ok, np.zeros(n_len, bool)], n_len).all(axis=1)[:len(pts)]
        g_ok = (grade_pt >= ev.grade_min_pct) & (grade_pt <= ev.grade_max_pct)
        g_win = np.lib.stride_tricks.sliding_window_view(np.r_[g_ok, np.zeros(n_half, bool)], n_half).all(axis=1)[:len(pts)]
        cand = np.flatnonzero(win_ok & g_win)
        cand = [int(c) for c in cand if all(abs(pts[c] - u) > SPACING_M for u in used)]
        if not cand:
            continue
        at = float(pts[rng.choice(cand)])
        used.append(at)
        placed.append({**ev.as_dict(), "at_m": round(at, 1)})
    return sorted(placed, key=lambda e: e["at_m"])
