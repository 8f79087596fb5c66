"""Road grades that real roads of each class have, and the check of a lap's profile against them.

`scenario build` (any network: plain XML, prebuilt, imported), the OSM import's elevation
cleaning and the physics check of every dataset use the same limits.

Limit per road class (the grade no road of that class has; above it the elevation is an artefact
of the data, not a road). The design maxima of national guidelines are far lower; real roads that
exceed them are short and rare, so each limit sits well above the guideline with room for the
steepest real examples and for SUMO's lane offset (a designed 8.0 % reads 8.4 % on a curvy lane,
SUMO_NOTES):
- highway (motorways, their ramps, roads above 105 km/h): 10 %. Guidelines: German RAA 2008
  (FGSV, Richtlinien für die Anlage von Autobahnen) at most 4.0 % (EKA 1) to 6.0 % (EKA 3); AASHTO
  "A Policy on Geometric Design of Highways and Streets" (Green Book, 7th ed. 2018) freeways 3-6 %
  by terrain and design speed, 1 % more in urban areas and on short or one-way downgrades; one of
  the steepest Interstate sections, I-70 west of the Eisenhower Tunnel (Colorado), is signed 7 %.
- suburban (rural and through roads at 60-100 km/h): 20 %. Guideline: German RAL 2012
  (Richtlinien für die Anlage von Landstraßen) at most 4.5 / 5.5 / 6.5 / 8.0 % for EKL 1-4;
  mountain pass roads reach 12-15 %. Single-track passes such as Hardknott Pass (Cumbria, 33 %,
  1 in 3) exceed it: `[network] max_grade_pct` in scenario.toml (`--max-grade-pct` of the
  import) raises every class's limit for such a network.
- urban (streets up to 55 km/h): 35 %. Guideline: German RASt 06 (Richtlinien für die Anlage von
  Stadtstraßen) 8 % on main streets, up to 12 % on access streets; the steepest public streets are
  Baldwin Street, Dunedin (34.8 %, Guinness World Records 2020) and Canton Avenue, Pittsburgh
  (37 % over a short stretch).
The share of the lap above the guideline maxima (`DESIGN_GRADE_PCT`) is reported, not refused.
"""

from __future__ import annotations

import math
from typing import Callable, Sequence

import numpy as np

from evtorque.pipeline.errors import InputError

GRADE_LIMITS_PCT = {"urban": 35.0, "suburban": 20.0, "highway": 10.0}
DESIGN_GRADE_PCT = {"urban": 12.0, "suburban": 8.0, "highway": 6.0}  # RASt 06, RAL 2012, AASHTO / RAA
OVERRIDE_MAX_PCT = 100.0  # a `max_grade_pct` above 45 degrees is no road


def grade_limit_pct(road_class: str, override_pct: float | None = None) -> float:
    """The limit of a road class (a drive cycle, class "cycle", gets the loosest); the
    scenario's `max_grade_pct` instead where it is given."""
    if override_pct is not None:
        return float(override_pct)
    return GRADE_LIMITS_PCT.get(road_class, max(GRADE_LIMITS_PCT.values()))


def check_override(value, where: str) -> float | None:
    """`max_grade_pct` of a scenario: None or a number in (0, 100]."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or not 0.0 < value <= OVERRIDE_MAX_PCT:
        raise InputError(f"{where}: field max_grade_pct = {value!r}; expected a grade in % in "
                         f"(0, {OVERRIDE_MAX_PCT:g}]")
    return float(value)


def profile_grades(distance_m: np.ndarray, elevation_m: np.ndarray, classes: Sequence[str], *,
                   override_pct: float | None = None) -> dict:
    """Grade figures of a profile: per segment grade, its class, worst excess over the limit.

    Parameters
    ----------
    distance_m, elevation_m : arrays of shape (n_points,), m; distance increasing
    classes : sequence of n_points - 1 road classes, one per segment

    Returns
    -------
    dict with ``grade_pct`` (array of shape (n_points - 1,)), ``max_abs_grade_pct`` per class,
    ``share_above_design`` per class (fraction of that class's length), ``worst`` (index of the
    segment with the largest ratio |grade| / limit) and ``worst_ratio``.
    """
    d = np.asarray(distance_m, dtype=float)
    z = np.asarray(elevation_m, dtype=float)
    cls = np.asarray(list(classes), dtype=object)
    if len(d) < 2:
        return {"grade_pct": np.zeros(0), "max_abs_grade_pct": {}, "share_above_design": {},
                "worst": None, "worst_ratio": 0.0}
    ds = np.diff(d)
    grade = 100.0 * np.diff(z) / np.where(ds > 0, ds, np.inf)
    limits = np.array([grade_limit_pct(c, override_pct) for c in cls])
    ratio = np.abs(grade) / limits
    worst = int(np.argmax(ratio))
    by_class, above = {}, {}
    for c in sorted(set(cls)):
        m = cls == c
        by_class[c] = round(float(np.abs(grade[m]).max()), 3)
        design = DESIGN_GRADE_PCT.get(c, max(DESIGN_GRADE_PCT.values()))
        length = float(ds[m].sum())
        above[c] = round(float(ds[m][np.abs(grade[m]) > design].sum()) / length, 5) if length > 0 else 0.0
    return {"grade_pct": grade, "max_abs_grade_pct": by_class, "share_above_design": above,
            "worst": worst, "worst_ratio": float(ratio[worst])}


def check_lap_grades(distance_m, elevation_m, classes, *, where, override_pct: float | None = None,
                     place: Callable[[int], str] | None = None) -> dict:
    """`profile_grades`, and InputError naming the place (``place(segment index)``) when a
    segment is steeper than its class's limit. Returns the figures for route.json (no arrays)."""
    fig = profile_grades(distance_m, elevation_m, classes, override_pct=override_pct)
    k = fig["worst"]
    if k is not None and fig["worst_ratio"] > 1.0:
        cls = list(classes)[k]
        limit = grade_limit_pct(cls, override_pct)
        what = "max_grade_pct" if override_pct is not None else f"the {cls} limit"
        raise InputError(f"{where}: grade {fig['grade_pct'][k]:.1f} % at "
                         f"{place(k) if place else f'segment {k}'} is steeper than {what} "
                         f"({limit:g} %, pipeline.scenario.grades); expected elevation that real roads have "
                         "(clean the elevation data, or set [network] max_grade_pct for a network of "
                         "steeper real roads)")
    return {"max_abs_grade_pct_by_class": fig["max_abs_grade_pct"],
            "share_above_design_grade": fig["share_above_design"],
            "grade_limits_pct": {c: grade_limit_pct(c, override_pct) for c in fig["max_abs_grade_pct"]}}
