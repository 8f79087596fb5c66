"""Ego manoeuvres of a lap (the coverage stage's gap-filling plan), as typed records.

The one intended back-edge of the data flow: `pipeline.coverage.gapfill` plans a
:class:`ManoeuvrePlan` from a coverage result; the scenario stores it (``[gap_filling]`` of
scenario.toml) and the SUMO run places its events on the route (:func:`place_events`).
"""

from __future__ import annotations

import random
from dataclasses import asdict, dataclass

import numpy as np

from pipeline.errors import InputError

KINDS = ("reaccelerate", "ease")


@dataclass(frozen=True)
class Manoeuvre:
    """One ego manoeuvre: slowed to `from_mps`, then re-accelerated at up to `accel_mps2`
    ("reaccelerate") or eased down at `rate_mps2` ("ease"), on an edge whose limit lies in
    [min_limit_mps, max_limit_mps]."""

    kind: str
    from_mps: float
    min_limit_mps: float
    max_limit_mps: float
    accel_mps2: float | None = None
    rate_mps2: float | None = None

    def as_dict(self) -> dict:
        return {k: v for k, v in asdict(self).items() if v is not None}


@dataclass(frozen=True)
class ManoeuvrePlan:
    """Manoeuvres without route positions, and the share of sporty standing starts."""

    events: tuple[Manoeuvre, ...]
    sporty_share: float
    gaps_used: int

    def as_dict(self) -> dict:
        return {"events": [e.as_dict() for e in self.events], "sporty_share": self.sporty_share,
                "gaps_used": self.gaps_used}

    @classmethod
    def from_dict(cls, doc: dict, *, where: str = "gap_filling") -> "ManoeuvrePlan":
        """The plan of a scenario's [gap_filling] table (or its JSON form)."""
        try:
            events = tuple(Manoeuvre(**e) for e in doc["events"])
            plan = cls(events, float(doc["sporty_share"]), int(doc["gaps_used"]))
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(f"{where}: not a manoeuvre plan ({type(exc).__name__}: {exc}); expected "
                             "events, sporty_share and gaps_used as written by evtorque") from None
        for i, e in enumerate(plan.events):
            if e.kind not in KINDS:
                raise InputError(f"{where}: events[{i}].kind is {e.kind!r}; expected one of {', '.join(KINDS)}")
        return plan


def place_events(plan: ManoeuvrePlan, route_info: dict, *, seed: int) -> list[dict]:
    """Give each planned event a trigger distance on the route where the limit allows it.

    Returns the events as the worker takes them (dicts with ``at_m``), ordered along the lap.
    """
    rng = random.Random(seed * 15485863 + 3)
    edges = route_info["edges"]
    start = np.concatenate([[0.0], np.cumsum([e["length_m"] for e in edges])])
    placed = []
    events = sorted(plan.events, key=lambda e: e.min_limit_mps)
    used: list[float] = []
    for ev in events:
        candidates = [k for k, e in enumerate(edges[:-1])
                      if ev.min_limit_mps - 0.1 <= e["speed_mps"] <= ev.max_limit_mps
                      and "ramp" not in e["id"] and e["length_m"] > 150.0]
        rng.shuffle(candidates)
        for k in candidates:
            at = float(start[k] + rng.uniform(20.0, edges[k]["length_m"] - 100.0))
            if all(abs(at - u) > 1000.0 for u in used):
                used.append(at)
                placed.append({**ev.as_dict(), "at_m": round(at, 1)})
                break
    return sorted(placed, key=lambda e: e["at_m"])
