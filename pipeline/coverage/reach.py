"""Reachable by a driver: how each reachable (S_D, omega, M_e) bin can be reached and held.

The reachable region (`pipeline.coverage.grid.reachable_region`) is what the steady-state pedal
map can ask for. Whether a driver can *hold* a bin long enough to visit it depends on what the
moment does to the car on the road it drives:

    a = (F(M_e) - F_road(v, grade)) / m_eq,     v = omega r / i,

with F the tyre force of the moment (`vehicle.physics.wheel_force_n`) and F_road aero drag,
rolling resistance and gravity (`road_load_force_n`). One passage through a bin holds it for the
dwell (`min_dwell_samples` samples of `sample_time_s`) when the motor speed crosses the bin's
width no faster than that:

    |a| <= a_hold = (omega bin width) r / i / (dwell * dt)

(3.2 m/s² on the default grid and car). The VCU's gradient limits, anti-jerk and the motor lag
delay the moment by well under a second; they decide when a pedal step must start, not which bin
can be held, so the planner starts its manoeuvres early enough instead.

Each reachable bin gets one kind, tried in this order on the roads the data drove (the grades
that occur, each up to the speed its roads allow):

- ``steady``: a = 0 on one of those roads (cruise, climb or descent at a constant speed);
- ``accelerate`` / ``decelerate``: held in passing, with the smallest |a| those roads give
  (kick-downs and part-pedal accelerations; part pedal below the road load: lift-off at speed,
  a climb that slows the car);
- ``needs_road``: no road of the data holds it; the grade that would (the smallest in magnitude,
  within +-30 %) and the speed that needs a higher limit are reported. Such bins are counted
  apart from the gaps a manoeuvre can close.

Roads come from the datasets: each sample's grade with its posted limit times the human ego's
highest speed factor (1.12, `pipeline.scenario.model.EgoStyle.speed_factor_max`), or, where no
limit is known (drive cycles), the fastest speed the dataset drove. Data that drove nowhere (a
table of operating points at standstill) are judged against generic roads: grades within
+-`GENERIC_GRADE_MAX_PCT` at any speed the car reaches.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evtorque.pipeline.coverage.grid import CoverageGrid
from evtorque.pipeline.scenario.model import EgoStyle

KINDS = ("steady", "accelerate", "decelerate", "needs_road")
KIND_CODE = {k: i for i, k in enumerate(KINDS)}
UNREACHABLE = -1
GRADE_STEP_PCT = 0.5            # road grades are classed in steps of 0.5 %
SEARCH_GRADE_MAX_PCT = 30.0     # the grade a needs_road bin asks for is searched within +-30 %
GENERIC_GRADE_MAX_PCT = 8.0     # roads assumed for data that drove nowhere: the design grades of
#                                 rural roads and motorways in hilly terrain (RAA 2008 / RAL 2012,
#                                 FGSV: 8 % on rural roads of the lowest class, 4-6 % on motorways)
SPEED_FACTOR_MAX = EgoStyle.speed_factor_max  # the ego's highest desired speed over the posted limit
MOVING_MIN_MPS = 1.0


@dataclass(frozen=True)
class RoadEnvelope:
    """Road grades that exist and the highest speed at which each can be driven."""

    grade_pct: np.ndarray       # shape (n_grades,), class centres, %
    max_speed_mps: np.ndarray   # shape (n_grades,), m/s
    generic: bool = False       # True: the data drove nowhere; generic roads assumed

    def as_dict(self) -> dict:
        return {"grade_min_pct": float(self.grade_pct.min()), "grade_max_pct": float(self.grade_pct.max()),
                "speed_max_kmh": round(float(self.max_speed_mps.max()) * 3.6, 1), "generic": self.generic}


def road_envelope(grade_pct: list[np.ndarray], vx_mps: list[np.ndarray], speed_limit_mps: list[np.ndarray],
                  *, top_speed_mps: float) -> RoadEnvelope:
    """The roads the datasets drove (one array per dataset in each list), see the module text."""
    grades, caps = [], []
    for g, v, lim in zip(grade_pct, vx_mps, speed_limit_mps):
        g, v, lim = (np.asarray(x, dtype=float) for x in (g, v, lim))
        ok = np.isfinite(g) & np.isfinite(v)
        if not (ok & (v > MOVING_MIN_MPS)).any():
            continue
        v_max = float(np.max(v[ok]))
        cap = np.where(np.isfinite(lim) & (lim > 0), lim * SPEED_FACTOR_MAX, v_max)
        grades.append(g[ok])
        caps.append(np.maximum(cap[ok], v[ok]))
    if not grades:
        g = np.arange(-GENERIC_GRADE_MAX_PCT, GENERIC_GRADE_MAX_PCT + 1e-9, GRADE_STEP_PCT)
        return RoadEnvelope(g, np.full(g.shape, float(top_speed_mps)), generic=True)
    g = np.concatenate(grades)
    c = np.minimum(np.concatenate(caps), top_speed_mps)
    cls = np.round(g / GRADE_STEP_PCT).astype(np.int64)
    keys, inverse = np.unique(cls, return_inverse=True)
    best = np.full(len(keys), -np.inf)
    np.maximum.at(best, inverse, c)
    return RoadEnvelope(keys * GRADE_STEP_PCT, best)


@dataclass
class DriverReach:
    """Per-bin arrays of shape grid.shape.

    kind : int8, index into KINDS, UNREACHABLE (-1) outside the reachable region
    grade_pct : the grade of the road that holds the bin (the grade needed for needs_road; NaN
        when no grade within +-30 % would)
    accel_mps2 : the acceleration of the car there (0 for steady; NaN for needs_road)
    speed_needed_kmh : for needs_road bins that only lack speed: the limit they need; else NaN
    """

    kind: np.ndarray
    grade_pct: np.ndarray
    accel_mps2: np.ndarray
    speed_needed_kmh: np.ndarray
    a_hold_mps2: float
    roads: RoadEnvelope

    @property
    def drivable(self) -> np.ndarray:
        return (self.kind >= 0) & (self.kind != KIND_CODE["needs_road"])

    @property
    def needs_road(self) -> np.ndarray:
        return self.kind == KIND_CODE["needs_road"]


def hold_acceleration_mps2(grid: CoverageGrid, vehicle, *, min_dwell_samples: int, sample_time_s: float) -> float:
    """a_hold: the largest |a| at which one passage holds an omega bin for the dwell."""
    width = float(grid.edges[1][1] - grid.edges[1][0])
    return width * vehicle.wheel_radius_m / vehicle.gear_ratio / (min_dwell_samples * sample_time_s)


def driver_reach(grid: CoverageGrid, reach: np.ndarray, t_min: np.ndarray, t_max: np.ndarray, vehicle,
                 roads: RoadEnvelope, *, top_speed_mps: float, min_dwell_samples: int,
                 sample_time_s: float = 0.1) -> DriverReach:
    """Classify every reachable bin (see the module text).

    Parameters
    ----------
    grid, reach : the grid and its reachable region (bool, grid.shape)
    t_min, t_max : the map's moment range per (pedal, omega) bin (`pedal_map_range`), Nm
    vehicle : VehicleParams
    roads : RoadEnvelope
    top_speed_mps : the car's top speed (its limiter): bins above it need a descent
    min_dwell_samples, sample_time_s : the dwell that makes a bin visited
    """
    from evtorque.vehicle.physics import road_load_force_n, wheel_force_n

    a_hold = hold_acceleration_mps2(grid, vehicle, min_dwell_samples=min_dwell_samples, sample_time_s=sample_time_s)
    r_over_i = vehicle.wheel_radius_m / vehicle.gear_ratio
    we = np.clip(grid.edges[1], 0.0, vehicle.motor_speed_max_radps)
    v_lo, v_hi = we[:-1] * r_over_i, we[1:] * r_over_i                     # (n_w,)
    te = grid.edges[2]
    # the moment range of each bin that the map can ask for: (n_p, n_w, n_t)
    m_lo = np.maximum(te[:-1][None, None, :], t_min[:, :, None])
    m_hi = np.minimum(te[1:][None, None, :], t_max[:, :, None])
    m_lo = np.where(te[:-1][None, None, :] < 0.0, te[:-1][None, None, :], m_lo)  # regen bins: as binned
    m_hi = np.where(te[:-1][None, None, :] < 0.0, te[1:][None, None, :], m_hi)
    f_lo, f_hi = wheel_force_n(m_lo, vehicle), wheel_force_n(m_hi, vehicle)
    m_eq = vehicle.mass_equivalent_kg
    shape = reach.shape
    kind = np.full(shape, UNREACHABLE, dtype=np.int8)
    grade_out = np.full(shape, np.nan)
    accel_out = np.full(shape, np.nan)
    speed_needed = np.full(shape, np.nan)

    def classify(grades, caps, undecided, *, least_grade=False):
        """Per bin over the given roads: held?, the road's grade, the acceleration there. The road
        with the smallest |a| (steady if any), or with ``least_grade`` the gentlest that holds."""
        load_lo = road_load_force_n(v_lo[:, None], grades[None, :], vehicle)   # (n_w, n_g)
        load_hi = road_load_force_n(v_hi[:, None], grades[None, :], vehicle)
        a_min = (f_lo[..., None] - load_hi[None, :, None, :]) / m_eq           # (n_p, n_w, n_t, n_g)
        a_max = (f_hi[..., None] - load_lo[None, :, None, :]) / m_eq
        avail = (caps[None, :] >= v_lo[:, None] - 1e-9)[None, :, None, :]
        a_best = np.clip(0.0, a_min, a_max)                                      # smallest |a| per road
        held = avail & (np.abs(a_best) <= a_hold) & undecided[..., None]
        g_abs = np.abs(grades)[None, None, None, :]
        cost = np.where(held, g_abs + np.abs(a_best) * 1e-3 if least_grade else np.abs(a_best) * 100.0 + g_abs * 1e-3,
                        np.inf)
        g_idx = np.argmin(cost, axis=-1)
        ok = np.isfinite(np.take_along_axis(cost, g_idx[..., None], axis=-1)[..., 0])
        a_sel = np.take_along_axis(a_best, g_idx[..., None], axis=-1)[..., 0]
        return ok, grades[g_idx], a_sel

    ok, g_sel, a_sel = classify(roads.grade_pct, roads.max_speed_mps, reach)
    steady = ok & (np.abs(a_sel) < 1e-9)
    kind[ok & steady] = KIND_CODE["steady"]
    kind[ok & ~steady & (a_sel > 0)] = KIND_CODE["accelerate"]
    kind[ok & ~steady & (a_sel < 0)] = KIND_CODE["decelerate"]
    grade_out[ok], accel_out[ok] = g_sel[ok], a_sel[ok]
    rest = reach & ~ok
    kind[rest] = KIND_CODE["needs_road"]
    if rest.any():
        # what road would: any grade within +-30 % at any speed the car reaches
        wide = np.arange(-SEARCH_GRADE_MAX_PCT, SEARCH_GRADE_MAX_PCT + 1e-9, GRADE_STEP_PCT)
        top = float(top_speed_mps)
        ok2, g2, _ = classify(wide, np.full(wide.shape, top), rest, least_grade=True)
        grade_out[rest & ok2] = g2[rest & ok2]
        # bins that a grade the data drove would hold, only faster than its roads allow
        ok3, _, _ = classify(roads.grade_pct, np.full(roads.grade_pct.shape, top), rest)
        faster = rest & ok3
        speed_needed[faster] = np.broadcast_to((v_lo / SPEED_FACTOR_MAX * 3.6)[None, :, None], shape)[faster]
    return DriverReach(kind, grade_out, accel_out, speed_needed, float(a_hold), roads)


def reach_summary(dr: DriverReach, union: np.ndarray) -> dict:
    """Counts per kind and the coverage of the bins a driver can reach on the data's roads."""
    out = {"a_hold_mps2": round(dr.a_hold_mps2, 3), "roads": dr.roads.as_dict()}
    for name, code in KIND_CODE.items():
        out[f"{name}_bins"] = int((dr.kind == code).sum())
    drivable = dr.drivable
    out["drivable_bins"] = int(drivable.sum())
    out["visited_drivable_bins"] = int((drivable & union).sum())
    out["coverage_drivable_pct"] = round(100.0 * out["visited_drivable_bins"] / out["drivable_bins"], 3) \
        if out["drivable_bins"] else 0.0
    return out
