"""Physics checks of a dataset: did the BEV follow its target, and is the result physical?

`generate` and `cycle` run `physics_check` on every dataset before they write it. A dataset that
fails is not written (the job raises SimulationError, exit status 1, with one line naming the
time and the place); with `accept_infeasible` it is written and its summary says so. The figures
go into ``summary.json`` (``physics``) and the report either way.

Thresholds (`PhysicsLimits`), measured with the human ego and the Leaf (leaf_2011) on rwd_loop
seed 0, rde_loop seed 0 and the four Artemis-style cycles (the normal case), on rwd_loop seed 0
gap-filled (`--fill-gaps`, kick-downs beyond what the car gives: the hardest case that is still
a good dataset) and on the stalled real-city lap of issue 15 (mean speed 1.8 m/s, 7.2 of 32.9 km):
- tracking RMSE <= 1.0 m/s: normal 0.13-0.26 m/s, gap-filled 0.60 m/s, stalled 11.2 m/s;
- the longest stretch with the BEV more than 2 m/s behind the target <= 30 s: normal 0 s (it is
  never 2 m/s behind; at most 1.8 m/s), gap-filled 10.9 s (a kick-down from low speed: the target
  accelerates at 5 m/s², the car at about 3), stalled: most of the lap;
- no stall: the BEV below 0.5 m/s while the target is above 2 m/s for at most 5 s (normal 0 s;
  the driver's reaction and the brake hold take well under a second);
- distance within 2 % (or 20 m, the lag of a few standing starts on a short run) of the
  target's: normal and gap-filled within 0.04 %, stalled 78 % short;
- accelerations of the BEV and of the target within 1.1 g = 10.8 m/s² (dry asphalt's friction
  coefficient is about 1.0-1.1; SUMO's ego brakes at most at its emergencyDecel, 9 m/s²): normal
  -4.7..5.9 m/s² (target, 0.1 s steps), -3.4..4.3 m/s² (BEV);
- the grade at the BEV within its road class's limit (`pipeline.scenario.grades`): normal at most
  7.8 % (suburban, limit 20 %);
- on a slippery road the tyres give at most mu g: the acceleration they carry, a + g sin(theta)
  (the BEV's own, with the downhill force), within 1.1 mu g plus 0.5 m/s² (air drag and rolling
  resistance decelerate without them: about 0.5 m/s² at 150 km/h); traction control and the
  anti-lock brakes hold it at 0.95 mu g, so the check catches a model that lost them. rwd_loop
  seed 0 uses at most 0.44 of mu g this way dry and 0.94 on snow, winter_loop on ice 1.08 (the
  air drag and rolling resistance decelerating besides the tyres), the Artemis cycles 0.24-0.29;
- the battery (with the car's parameters): the model holds the motor within what the battery
  gives (its rating, its internal resistance, the cells' cut-off voltage, nothing at 0 % SOC,
  no charge at 100 %); the check reports the seconds it held the moment below the VCU's demand,
  the lowest SOC and the lowest terminal voltage, and fails a run whose battery ran empty (SOC
  0 %: from there the car has no drive). The Leaf on rwd_loop seed 0 and the Artemis cycles is
  never limited by its battery without regen (its 90 kW rating is above the motor's 80 kW and
  losses); with regen its 30 kW charge limit holds back some hard regenerative braking.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Callable

import numpy as np
import pandas as pd

from evtorque.pipeline.errors import SimulationError
from evtorque.pipeline.scenario.grades import grade_limit_pct

GRAVITY_MPS2 = 9.80665


@dataclass(frozen=True)
class PhysicsLimits:
    tracking_rmse_max_mps: float = 1.0
    behind_speed_mps: float = 2.0
    behind_max_s: float = 30.0
    stall_speed_mps: float = 0.5
    stall_target_mps: float = 2.0
    stall_max_s: float = 5.0
    distance_tolerance: float = 0.02
    distance_slack_m: float = 20.0
    accel_max_mps2: float = 1.1 * GRAVITY_MPS2
    tyre_use_max: float = 1.1  # of mu g, for a + g sin(theta)
    tyre_slack_mps2: float = 0.5
    soc_empty_pct: float = 0.0  # a battery at this SOC gives the car no drive


def _battery_figures(df: pd.DataFrame, vehicle, dt: float, limits: PhysicsLimits) -> tuple[dict, int | None]:
    """The battery's figures (seconds limited, lowest SOC and terminal voltage, when it ran empty)
    and the row where it ran empty (None: it did not)."""
    soc = df["soc_pct"].to_numpy(dtype=float)
    t = df["t_s"].to_numpy(dtype=float)
    empty = np.flatnonzero(soc <= limits.soc_empty_pct)
    k_empty = int(empty[0]) if empty.size else None
    figures = {"soc_min_pct": round(float(soc.min()), 3), "battery_empty_from_s": None if k_empty is None else
               round(float(t[k_empty]), 2), "battery_limited_s": None, "battery_limited_from_s": None,
               "terminal_voltage_min_v": None}
    if vehicle is None:
        return figures, k_empty
    from evtorque.vehicle import battery_state, torque_envelope_nm

    omega = df["omega_radps"].to_numpy(dtype=float)
    torque = df["torque_nm"].to_numpy(dtype=float)
    demand = df["torque_demand_nm"].to_numpy(dtype=float)
    state = battery_state(soc, omega, df["battery_power_w"].to_numpy(dtype=float), vehicle)
    envelope = torque_envelope_nm(omega, vehicle)
    t_max, t_min = state["torque_max_nm"], state["torque_min_nm"]
    tol = 1e-6 * np.maximum(1.0, np.abs(torque))
    with np.errstate(invalid="ignore"):  # an unlimited range is +-inf
        driving = (t_max < envelope - tol) & (torque >= t_max - tol) & (demand > t_max + tol)
        charging = (t_min > -envelope + tol) & (torque <= t_min + tol) & (demand < t_min - tol)
    limited = np.flatnonzero(driving | charging)
    figures.update(battery_limited_s=round(limited.size * dt, 2),
                   battery_limited_from_s=round(float(t[limited[0]]), 2) if limited.size else None,
                   terminal_voltage_min_v=round(float(state["terminal_voltage_v"].min()), 2))
    return figures, k_empty


def _longest_run(mask: np.ndarray) -> tuple[int, int]:
    """(length, start index) of the longest run of True in a bool array ((0, 0) if none)."""
    if not mask.any():
        return 0, 0
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    k = int(np.argmax(ends - starts))
    return int(ends[k] - starts[k]), int(starts[k])


def physics_check(df: pd.DataFrame, *, target_distance_m: float, place: Callable[[int], str],
                  grade_override_pct: float | None = None, limits: PhysicsLimits = PhysicsLimits(),
                  vehicle=None) -> dict:
    """The figures and the failures (one line each, naming time and place) of a dataset.

    Parameters
    ----------
    df : the dataset table (spec columns), rows on an even time grid
    target_distance_m : m, the distance of the target (SUMO's ego, or the cycle's own)
    place : row index -> where the car was ("edge 'e3' (urban, 2.41 km into the lap)")
    grade_override_pct : the scenario's `max_grade_pct`, if it sets one
    vehicle : the VehicleParams that drove it (the battery's limits and voltage; without it only
        the state of charge is checked)
    """
    t = df["t_s"].to_numpy(dtype=float)
    v = df["vx_mps"].to_numpy(dtype=float)
    vt = df["v_target_mps"].to_numpy(dtype=float)
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.1
    err = v - vt
    rmse = float(np.sqrt(np.mean(err ** 2)))
    n_behind, k_behind = _longest_run(vt - v > limits.behind_speed_mps)
    n_stall, k_stall = _longest_run((v < limits.stall_speed_mps) & (vt > limits.stall_target_mps))
    distance = float(df["distance_m"].iloc[-1])
    accel = np.gradient(v, dt) if len(v) > 1 else np.zeros(1)
    accel_target = np.diff(vt) / dt if len(vt) > 1 else np.zeros(1)
    grade = df["grade_pct"].to_numpy(dtype=float)
    mu = df["road_friction"].to_numpy(dtype=float) if "road_friction" in df else np.ones(len(df))
    tyre_accel = accel + GRAVITY_MPS2 * np.sin(np.arctan(grade / 100.0))
    tyre_limit = limits.tyre_use_max * mu * GRAVITY_MPS2 + limits.tyre_slack_mps2
    k_tyre = int(np.argmax(np.abs(tyre_accel) - tyre_limit)) if len(tyre_accel) else 0
    classes = df["road_class"].astype(str).to_numpy()
    limit = np.array([grade_limit_pct(c, grade_override_pct) for c in classes])
    grade_ratio = np.abs(grade) / limit
    k_grade = int(np.argmax(grade_ratio))
    failures = []

    def at(k: int) -> str:
        return f"t={t[k]:.1f} s, {place(k)}"

    battery, k_empty = _battery_figures(df, vehicle, dt, limits)
    if k_empty is not None:  # first: it is why the car fell behind
        held = "" if battery["battery_limited_s"] is None else \
            f"; the battery held the motor below its demand for {battery['battery_limited_s']:.1f} s in all"
        failures.append(f"the battery ran empty (SOC {limits.soc_empty_pct:g} %) at {at(k_empty)}: no drive from "
                        f"there{held}")
    if not np.isfinite(err).all() or not np.isfinite(grade).all():
        k = int(np.flatnonzero(~(np.isfinite(err) & np.isfinite(grade)))[0])
        failures.append(f"non-finite speed or grade at {at(k)}")
    if rmse > limits.tracking_rmse_max_mps:
        k = int(np.argmax(np.abs(err)))
        failures.append(f"tracking RMSE {rmse:.2f} m/s is above {limits.tracking_rmse_max_mps:g} m/s "
                        f"(worst {err[k]:+.1f} m/s at {at(k)})")
    if n_stall * dt > limits.stall_max_s:
        failures.append(f"the BEV stalled for {n_stall * dt:.1f} s (below {limits.stall_speed_mps:g} m/s with "
                        f"the target above {limits.stall_target_mps:g} m/s; at most {limits.stall_max_s:g} s) "
                        f"from {at(k_stall)}")
    if n_behind * dt > limits.behind_max_s:
        failures.append(f"the BEV was more than {limits.behind_speed_mps:g} m/s behind the target for "
                        f"{n_behind * dt:.1f} s (at most {limits.behind_max_s:g} s) from {at(k_behind)}")
    tolerance = max(limits.distance_tolerance * target_distance_m, limits.distance_slack_m)
    if abs(distance - target_distance_m) > tolerance:
        failures.append(f"the BEV drove {distance / 1000:.3f} km of the target's {target_distance_m / 1000:.3f} km "
                        f"({100 * distance / max(target_distance_m, 1e-9):.1f} %; expected within "
                        f"{100 * limits.distance_tolerance:g} %) by {at(len(t) - 1)}")
    for name, a in (("the BEV's", accel), ("the target's", accel_target)):
        k = int(np.argmax(np.abs(a)))
        if abs(a[k]) > limits.accel_max_mps2:
            failures.append(f"{name} acceleration {a[k]:+.1f} m/s² at {at(min(k, len(t) - 1))} is beyond "
                            f"{limits.accel_max_mps2:.1f} m/s² (1.1 g, what tyres give on dry asphalt)")
    if len(tyre_accel) and abs(tyre_accel[k_tyre]) > tyre_limit[k_tyre]:
        failures.append(f"the tyres carried {tyre_accel[k_tyre]:+.2f} m/s² (the BEV's acceleration with the "
                        f"downhill force) at {at(k_tyre)} on a road of friction {mu[k_tyre]:g}; at most "
                        f"{limits.tyre_use_max:g} mu g + {limits.tyre_slack_mps2:g} = {tyre_limit[k_tyre]:.2f} m/s²")
    if grade_ratio[k_grade] > 1.0:
        failures.append(f"grade {grade[k_grade]:.1f} % at {at(k_grade)} is steeper than the "
                        f"{classes[k_grade]} limit ({limit[k_grade]:g} %, pipeline.scenario.grades)")
    by_class = {c: round(float(np.abs(grade[classes == c]).max()), 3) for c in sorted(set(classes))}
    return {
        "ok": not failures,
        "tracking_rmse_mps": round(rmse, 4),
        "behind_longest_s": round(n_behind * dt, 2),
        "behind_longest_from_s": round(float(t[k_behind]), 2) if n_behind else None,
        "behind_max_mps": round(float(np.max(vt - v)), 3),
        "stall_longest_s": round(n_stall * dt, 2),
        "distance_m": round(distance, 2),
        "target_distance_m": round(float(target_distance_m), 2),
        "distance_ratio": round(distance / target_distance_m, 5) if target_distance_m > 0 else None,
        "accel_min_mps2": round(float(accel.min()), 3),
        "accel_max_mps2": round(float(accel.max()), 3),
        "target_accel_min_mps2": round(float(accel_target.min()), 3),
        "target_accel_max_mps2": round(float(accel_target.max()), 3),
        "max_abs_grade_pct_by_class": by_class,
        "tyre_use_max": round(float(np.max(np.abs(tyre_accel) / (mu * GRAVITY_MPS2)))
                              if len(tyre_accel) else 0.0, 3),
        **battery,
        "limits": {**asdict(limits), "grade_pct": {c: grade_limit_pct(c, grade_override_pct) for c in by_class}},
        "failures": failures,
        "accepted_infeasible": False,
    }


def enforce(check: dict, *, accept_infeasible: bool, what: str) -> dict:
    """Raise SimulationError (the first failure, one line) unless the check passed or the caller
    accepts an infeasible result; then the summary's block says it was accepted."""
    failures = check["failures"]
    if failures and not accept_infeasible:
        more = f" (and {len(failures) - 1} more)" if len(failures) > 1 else ""
        raise SimulationError(f"{what}: physics check failed: {failures[0]}{more}; nothing written "
                              "(--accept-infeasible writes it anyway, marked in summary.json)")
    check["accepted_infeasible"] = bool(failures)
    return check
