"""`evtorque calibrate`: the BEV model fitted to measured logs of one car -> a vehicle file.

What is fitted, from the fitted logs only (held-out logs are replayed and reported, never fitted):

1. the road load (:mod:`vehicle.calibration.road_load`): mass, rolling resistance and C_d A with
   their jackknife uncertainty; the drag coefficient keeps the file's frontal area;
2. the motor and inverter losses and the auxiliary load from the battery power, where the logs
   have one (:mod:`vehicle.calibration.losses`);
3. the battery, where the logs have its voltage, power and state of charge
   (:mod:`vehicle.calibration.battery`): the cells' open-circuit voltage and resistance, and the
   ceiling of the voltage while charging that holds back the regeneration of a full pack (kept
   where the fitted logs replay ``CEILING_MIN_GAIN_PCT`` better with it), and the charge power its
   management allows over the state of charge (read from the settled lift-offs it holds; kept
   likewise);
4. the VCU (:mod:`vehicle.calibration.pedal_map`): the pedal map over pedal and speed with its
   one-pedal lift-off regeneration, the pedal delay and the torque path's filters (fitted to the
   samples where the battery's charge limit does not hold the torque); rate limits are set above
   anything the logs show, the gear-lash band is removed (the logs show none).

Before anything is written every fitted log is checked to be of this car: its torque within the
car's peak, its road load's mass within ``MASS_TOLERANCE`` of the pooled mass, its replay with
the pooled pedal map within ``FIT_GAP_PCT`` of the median log's fit. A log of another car (another
motor, another mass, another pedal map) is refused by name.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from pathlib import Path

import numpy as np

from evtorque.pipeline.calibration.logs import MeasuredLog, read_measured_logs
from evtorque.pipeline.calibration.replay import metrics_csv, replay_logs
from evtorque.pipeline.errors import InputError
from evtorque.vehicle import (VehicleParams, battery_state, load_vehicle_params, top_speed_mps, torque_envelope_nm,
                              vehicle_params_dict, vehicle_params_from_dict)
from evtorque.vehicle.calibration.battery import CEILING_QUANTILE, fit_battery, fit_charge_limit
from evtorque.vehicle.calibration.losses import fit_losses
from evtorque.vehicle.calibration.pedal_map import fit_pedal_map, liftoff_level_nm
from evtorque.vehicle.calibration.road_load import fit_road_load
from evtorque.vehicle.constants import GRAVITY_MPS2
from evtorque.vehicle.parameters import vehicle_params_toml

_log = logging.getLogger(__name__)

MASS_TOLERANCE = 0.25  # a log's own mass this far from the pooled one is another car (or a load)
FIT_GAP_PCT = 25.0  # a log this far below the median replay fit is driven by another pedal map
RATE_MARGIN = 3.0  # rate limits this many times above the logs' 99.9th percentile of |dT/dt|
CEILING_MIN_GAIN_PCT = 0.05  # the charge ceiling is kept where the fitted logs replay this much better with it
LIMIT_MARGIN_NM = 5.0  # a regenerative torque this near the battery's charge limit is the limit's
TARGET_FIT_PCT = 90.0  # issue 25: held-out replay targets (the paper's vehicle model: r 0.994)
TARGET_R = 0.99


def _segments(logs: list[MeasuredLog]):
    return [s for log in logs for s in log.segments]


def _check_other_car(logs: list[MeasuredLog], car: VehicleParams) -> None:
    limit = 1.05 * car.motor_torque_peak_nm + 2.0
    for log in logs:
        peak = max(float(np.max(np.abs(s.torque_nm))) for s in log.segments)
        cut = log.report.get("cut_seconds_by_signal", {}).get("torque:range", 0.0)
        if peak > limit or cut > 0.5:
            what = f"reaches {peak:.0f} Nm" if peak > limit else f"lies beyond {limit:.0f} Nm for {cut:.1f} s"
            raise InputError(f"{log.path}: its motor torque {what}; {car.name}'s motor has "
                             f"{car.motor_torque_peak_nm:g} Nm: a log of another car? expected logs of {car.name}")


def _road_load_fields(car: VehicleParams, fit) -> dict:
    """The vehicle file's road-load fields from the fit (the drag coefficient on the file's area)."""
    return {"mass_kg": round(fit.mass_kg, 1), "rolling_resist_coef": round(fit.rolling_resist_coef, 5),
            "drag_coef": round(fit.cda_m2 / car.frontal_area_m2, 4)}


def _full_pedal_nm(car: VehicleParams, speed_mps: np.ndarray) -> np.ndarray:
    """What the car can give at full pedal: its envelope, under the top-speed limiter's cap."""
    omega = np.asarray(speed_mps, float) * car.gear_ratio / car.wheel_radius_m
    cap = np.maximum(car.vcu_limiter_gain_nm_per_mps * (car.vcu_speed_limiter_mps - np.asarray(speed_mps)), 0.0)
    return np.minimum(torque_envelope_nm(omega, car), cap)


def _battery_fields(fit) -> dict:
    """The vehicle file's battery fields from the fit (the charge ceiling where it is known)."""
    out = {"battery_ocv_cell_v": fit.ocv_cell_v, "battery_cell_resistance_ohm": round(fit.cell_resistance_ohm, 7)}
    if np.isfinite(fit.cell_voltage_max_v):
        out["battery_cell_voltage_max_v"] = round(fit.cell_voltage_max_v, 4)
    return out


def _map_rows(segs, car: VehicleParams) -> list:
    """Per segment, the samples the pedal map is fitted to: not those where the battery's charge
    limit (at the log's state of charge) is within ``LIMIT_MARGIN_NM`` of the measured torque,
    where the battery, not the map, says what the motor gives."""
    out = []
    for seg in segs:
        if seg.soc_pct is None:
            out.append(None)
            continue
        soc = np.nan_to_num(np.clip(seg.soc_pct, 0.0, 100.0), nan=50.0)
        t_min = battery_state(soc, seg.omega(car.gear_ratio, car.wheel_radius_m), 0.0, car)["torque_min_nm"]
        at_limit = (seg.torque_nm < 0.0) & (seg.torque_nm <= t_min + LIMIT_MARGIN_NM) & np.isfinite(seg.soc_pct)
        out.append(~at_limit)
    return out


def _table(rows) -> tuple:
    """A table of the vehicle file (rounded to the mNm its file keeps); None: none."""
    return () if rows is None else tuple(tuple(round(float(v), 3) for v in row) for row in rows)


def _rate_limit(logs: list[MeasuredLog], base: float) -> float:
    rates = np.concatenate([np.abs(np.diff(s.torque_nm)) / s.sample_time_s for s in _segments(logs)])
    return float(max(base, RATE_MARGIN * np.percentile(rates, 99.9)))


def calibrated_vehicle(base: VehicleParams, logs: list[MeasuredLog]):
    """Fit `base` to `logs`; returns the calibrated parameters, what was fitted (JSON-ready) and
    the road-load fit (for its figure). Each stage is logged as it starts (INFO)."""
    say = _log.info
    segs = _segments(logs)
    say(f"road load from {len(logs)} logs")
    road = fit_road_load(segs, gear_ratio=base.gear_ratio, gear_efficiency=base.gear_efficiency,
                         wheel_radius_m=base.wheel_radius_m, rotating_inertia_kg_m2=base.rotating_inertia_kg_m2,
                         air_density_kg_per_m3=base.air_density_kg_per_m3, gravity_mps2=GRAVITY_MPS2)
    for name, m in road.per_log_mass_kg.items():
        if np.isfinite(m) and abs(m / road.mass_kg - 1.0) > MASS_TOLERANCE:
            log = next(lg for lg in logs if lg.name == name)
            raise InputError(f"{log.path}: its road load gives a mass of {m:.0f} kg against {road.mass_kg:.0f} kg of "
                             f"all the logs (more than {100 * MASS_TOLERANCE:.0f} % apart): a log of another car? "
                             f"expected logs of {base.name}")
    say("losses from the battery power")
    losses = fit_losses(segs, gear_ratio=base.gear_ratio, wheel_radius_m=base.wheel_radius_m)
    say("battery from its voltage, power and state of charge")
    battery = fit_battery(segs, cells_series=base.battery_cells_series, cells_parallel=base.battery_cells_parallel,
                          ocv_soc_pct=base.battery_ocv_soc_pct, ocv_cell_v=base.battery_ocv_cell_v)
    pack = {} if battery is None else _battery_fields(battery)
    if losses is not None:
        pack.update({k: round(v, 6) for k, v in losses.values.items()})
    top = min(top_speed_mps(base), base.vcu_speed_limiter_mps)
    keep = _map_rows(segs, dataclasses.replace(base, **pack)) if battery is not None else None
    liftoff = liftoff_level_nm(segs, keep)  # what the zero-pedal row is drawn to where the logs say little
    # the charge the management allows over the state of charge, read where the lift-off is held
    # below its level (the map is fitted as without it; whether the car keeps it, the replay says)
    charge = (fit_charge_limit(segs, liftoff_nm=liftoff, rating_w=base.battery_charge_power_max_w)
              if battery is not None and liftoff is not None else None)
    say("pedal map and filters")
    vcu = fit_pedal_map(segs, torque_peak_nm=base.motor_torque_peak_nm,
                        motor_time_constant_s=base.motor_time_constant_s, top_speed_mps=top,
                        full_pedal_nm=lambda v: _full_pedal_nm(base, v), keep=keep, liftoff_nm=liftoff)
    rate = _rate_limit(logs, max(base.vcu_tip_in_rate_nm_per_s, base.vcu_tip_out_rate_nm_per_s))
    table = _table(vcu.torque_nm)
    changes = {**_road_load_fields(base, road),
               "vcu_map_pedal_pct": tuple(float(p) for p in vcu.pedal_knots_pct),
               "vcu_map_speed_mps": tuple(round(float(v), 4) for v in vcu.speed_knots_mps),
               "vcu_map_torque_nm": table,
               "vcu_map_slow_torque_nm": _table(vcu.slow_torque_nm),
               "vcu_map_slow_time_constants_s": tuple(vcu.filters.slow_parts_s),
               "vcu_delay_s": vcu.filters.delay_s, "vcu_antijerk_time_constant_s": vcu.filters.antijerk_s,
               "vcu_slow_share": vcu.filters.slow_share, "vcu_slow_share_regen": vcu.filters.slow_share_regen,
               "vcu_slow_time_constant_s": vcu.filters.slow_s,
               "vcu_speed_time_constant_s": vcu.filters.speed_s,
               "vcu_tip_in_rate_nm_per_s": round(rate), "vcu_tip_out_rate_nm_per_s": round(rate),
               "vcu_lash_torque_nm": 0.0}
    changes.update(pack)
    name = base.name if base.name.endswith("_calibrated") else f"{base.name}_calibrated"
    car = dataclasses.replace(base, name=name, description=f"{base.description}; calibrated to {len(logs)} logs "
                              "by evtorque calibrate", **changes)
    ceiling = None
    if battery is not None and np.isfinite(battery.cell_voltage_max_v):
        say("the charge ceiling: replay with and without it")
        without = dataclasses.replace(car, battery_cell_voltage_max_v=0.0)
        fit_with = replay_logs(logs, car)["pooled"]["replayed"]["fit_pct"]
        fit_without = replay_logs(logs, without)["pooled"]["replayed"]["fit_pct"]
        ceiling = {"cell_voltage_max_v": battery.cell_voltage_max_v, "fit_pct_with": fit_with,
                   "fit_pct_without": fit_without, "kept": bool(fit_with >= fit_without + CEILING_MIN_GAIN_PCT)}
        if not ceiling["kept"]:  # the logs never charge the pack against a ceiling
            car = without
    charge_limit = None
    if charge is not None:  # on top of the ceiling's choice
        say("the charge limit over the state of charge: replay with and without it")
        held = dataclasses.replace(car, battery_charge_soc_pct=charge.soc_pct, battery_charge_power_soc_w=charge.power_w)
        fit_with = replay_logs(logs, held)["pooled"]["replayed"]["fit_pct"]
        fit_without = ((ceiling["fit_pct_with"] if ceiling["kept"] else ceiling["fit_pct_without"]) if ceiling
                       else replay_logs(logs, car)["pooled"]["replayed"]["fit_pct"])  # the car as it stands
        charge_limit = {"soc_pct": list(charge.soc_pct), "power_w": list(charge.power_w),
                        "lift_off_samples": list(charge.samples), "held_samples": list(charge.held),
                        "fit_pct_with": fit_with, "fit_pct_without": fit_without,
                        "kept": bool(fit_with >= fit_without + CEILING_MIN_GAIN_PCT)}
        if charge_limit["kept"]:
            car = held
    # a fitted value beyond the physical bounds (vehicle.bounds) says the logs are not of this car
    vehicle_params_from_dict(vehicle_params_dict(car), source=f"{name} as fitted to {len(logs)} logs")
    fitted = {
        "road_load": {"mass_kg": road.mass_kg, "mass_se_kg": road.mass_se_kg,
                      "rolling_resist_coef": road.rolling_resist_coef, "rolling_resist_se": road.rolling_resist_se,
                      "cda_m2": road.cda_m2, "cda_se_m2": road.cda_se_m2,
                      "drag_coef": road.cda_m2 / base.frontal_area_m2,
                      "drag_coef_se": road.cda_se_m2 / base.frontal_area_m2, "rows": road.rows, "logs": road.logs,
                      "rms_residual_n": road.rms_residual_n, "grade_known_share": road.grade_known_share,
                      "per_log_mass_kg": road.per_log_mass_kg},
        "losses": None if losses is None else {"values": losses.values, "se": losses.se, "rows": losses.rows,
                                               "logs": losses.logs, "rms_residual_w": losses.rms_residual_w},
        "battery": None if battery is None else {
            "ocv_soc_pct": list(battery.ocv_soc_pct), "ocv_cell_v": list(battery.ocv_cell_v),
            "cell_resistance_ohm": battery.cell_resistance_ohm,
            "cell_resistance_se_ohm": battery.cell_resistance_se_ohm,
            "soc_range_pct": list(battery.soc_range_pct), "rows": battery.rows, "logs": battery.logs,
            "rms_residual_v": battery.rms_residual_v, "charge_ceiling": ceiling, "charge_limit": charge_limit,
            "map_rows_at_the_limit": int(sum(int(np.sum(~k)) for k in keep if k is not None)) if keep else 0},
        "vcu": {"filters": dataclasses.asdict(vcu.filters), "pedal_knots_pct": list(vcu.pedal_knots_pct),
                "speed_knots_mps": [round(v, 4) for v in vcu.speed_knots_mps], "samples": vcu.samples,
                "rms_residual_nm": vcu.rms_residual_nm, "search": vcu.search,
                "knots_without_data": int(np.sum(vcu.weight < 1e-6)), "rate_limit_nm_per_s": rate,
                "slow_part": vcu.slow_part, "liftoff_level_nm": liftoff},
    }
    return car, fitted, road


def _notes(fitted: dict, logs: list[str]) -> dict[str, str]:
    rl = fitted["road_load"]
    src = f"calibrated ({len(logs)} logs)"
    notes = {"mass_kg": f"{src}: {rl['mass_kg']:.0f} +- {rl['mass_se_kg']:.0f} kg (jackknife over logs)",
             "rolling_resist_coef": f"{src}: {rl['rolling_resist_coef']:.4f} +- {rl['rolling_resist_se']:.4f}",
             "drag_coef": f"{src}: C_d A {rl['cda_m2']:.3f} +- {rl['cda_se_m2']:.3f} m2 over the file's frontal area"}
    if fitted["losses"]:
        for k, v in fitted["losses"]["values"].items():
            notes[k] = f"{src}: +- {fitted['losses']['se'][k]:.3g} (battery power)"
    bat = fitted.get("battery")
    if bat:
        lo, hi = bat["soc_range_pct"]
        notes["battery_ocv_cell_v"] = (f"{src}: terminal voltage, current and SOC over {lo:.0f}-{hi:.0f} % (the base "
                                       "file's shape beyond)")
        notes["battery_cell_resistance_ohm"] = (f"{src}: {1e3 * bat['cell_resistance_ohm']:.3f} +- "
                                                f"{1e3 * bat['cell_resistance_se_ohm']:.3f} mOhm per cell")
        ceiling = bat["charge_ceiling"]
        if ceiling and ceiling["kept"]:
            notes["battery_cell_voltage_max_v"] = (f"{src}: the {CEILING_QUANTILE:g}th percentile of the voltage while "
                                                   "charging (regeneration is held to it)")
        limit = bat.get("charge_limit")
        if limit and limit["kept"]:
            notes["battery_charge_soc_pct"] = (f"{src}: where settled lift-offs regenerate less than the map's level "
                                               f"(replay {limit['fit_pct_without']:.2f} -> {limit['fit_pct_with']:.2f} %)")
            notes["battery_charge_power_soc_w"] = f"{src}: the median charge power of those held lift-offs"
    part = fitted["vcu"].get("slow_part")
    if part:
        notes["vcu_map_slow_torque_nm"] = (f"{src}: pedal, speed and torque of the logs (smoothing "
                                           f"{part['smoothing']:g}, cross-validated)")
        if fitted["vcu"]["filters"]["slow_parts_s"]:
            notes["vcu_map_slow_time_constants_s"] = (f"{src}: the basis of slow paths that cross-validates best "
                                                      "(one table above per time constant, in order)")
    for k in ("vcu_map_pedal_pct", "vcu_map_speed_mps", "vcu_map_torque_nm", "vcu_delay_s",
              "vcu_antijerk_time_constant_s", "vcu_slow_share", "vcu_slow_share_regen", "vcu_slow_time_constant_s",
              "vcu_speed_time_constant_s"):
        notes[k] = f"{src}: pedal, speed and torque of the logs"
    for k in ("vcu_tip_in_rate_nm_per_s", "vcu_tip_out_rate_nm_per_s"):
        notes[k] = f"{RATE_MARGIN:g} x the logs' 99.9th percentile of |dT/dt| (never reached)"
    notes["vcu_lash_torque_nm"] = "the logs show no slow zero crossing"
    return notes


def calibrate(logs, vehicle, out_dir, *, holdout=(), overwrite: bool = False, columns=None, units=None,
              figures: bool = True) -> dict:
    """Fit `vehicle` to `logs`; write ``<car>.toml``, ``calibration.json``, ``metrics.csv`` and figures.

    Parameters
    ----------
    logs : sequence
        The fitted logs: datasets of ``evtorque log import`` (files, folders, globs) or logger
        exports.
    vehicle : str or Path
        The car's file (or a built-in name): everything not fitted is kept from it.
    out_dir : str or Path
        New, empty or an earlier calibration (replaced as a whole).
    holdout : sequence
        Logs that are replayed and reported, never fitted.

    Returns
    -------
    dict
        calibration.json: the fitted values with their uncertainty, the replay of every log
        (role ``fitted`` or ``held-out``) and pooled per role, the targets, the vehicle file.
    """
    from evtorque.pipeline.outputs import check_output_dir, relative_path, staged_output, write_json

    started = time.perf_counter()
    base = load_vehicle_params(vehicle)
    fit_logs = read_measured_logs(logs, base, what="logs", columns=columns, units=units)
    held = read_measured_logs(holdout, base, what="--holdout", columns=columns, units=units) if holdout else []
    both = {lg.name for lg in fit_logs} & {lg.name for lg in held}
    if both:
        raise InputError(f"--holdout: {sorted(both)[0]!r} is also a fitted log; expected held-out logs apart from "
                         "the fitted ones (a log that fits the model is no test of it)")
    inputs = [lg.path for lg in fit_logs + held]
    check_output_dir(out_dir, "calibrate", overwrite=overwrite, inputs=inputs)
    _check_other_car(fit_logs, base)
    car, fitted, road = calibrated_vehicle(base, fit_logs)
    roles = {lg.name: "fitted" for lg in fit_logs} | {lg.name: "held-out" for lg in held}
    _log.info("replay of %d logs", len(roles))
    result = replay_logs(fit_logs + held, car, roles)
    runs = result.pop("runs")
    fits = {n: m["fit_pct"] for n, m in result["logs"].items() if m["role"] == "fitted" and m["fit_pct"] is not None}
    median = float(np.median(list(fits.values())))
    for name, f in fits.items():
        if f < median - FIT_GAP_PCT:
            log = next(lg for lg in fit_logs if lg.name == name)
            raise InputError(f"{log.path}: the pedal map of all the logs replays its torque to {f:.0f} % against a "
                             f"median of {median:.0f} %: a log of another car (or another drive mode)? expected logs "
                             f"of {base.name}")
    pooled_held = result["pooled"].get("held-out")
    targets = {"fit_pct": TARGET_FIT_PCT, "pearson_r": TARGET_R,
               "met": None if pooled_held is None else bool(
                   pooled_held["min_fit_pct"] >= TARGET_FIT_PCT and pooled_held["min_pearson_r"] >= TARGET_R),
               "median_met": None if pooled_held is None else bool(
                   pooled_held["median_fit_pct"] >= TARGET_FIT_PCT and pooled_held["median_pearson_r"] >= TARGET_R)}
    file_name = f"{car.name}.toml"
    header = (f"{car.name}: {base.name} calibrated by evtorque calibrate to {len(fit_logs)} measured logs\n"
              f"fitted: {', '.join(lg.name for lg in fit_logs)}\n"
              f"held out (replayed, not fitted): {', '.join(lg.name for lg in held) or 'none'}\n"
              "values without a comment are the base file's; see that file for their sources")
    doc = {"calibration": True, "vehicle_file": file_name, "base_vehicle": base.name, "vehicle": car.name,
           "logs_fitted": [lg.name for lg in fit_logs], "logs_held_out": [lg.name for lg in held],
           **fitted, "replay": result, "targets": targets, "figures": [], "wall_s": None}
    with staged_output(out_dir, "calibrate", overwrite=overwrite, inputs=inputs) as stage:
        (stage / file_name).write_text(vehicle_params_toml(car, header=header,
                                                           notes=_notes(fitted, doc["logs_fitted"])))
        load_vehicle_params(stage / file_name)  # the file reads back (and passes every check)
        for lg in fit_logs + held:
            result["logs"][lg.name]["path"] = relative_path(lg.path, out_dir)
        if figures:
            from evtorque.pipeline.calibration.figures import pedal_map_figure, replay_figure, road_load_figure

            doc["figures"].append(pedal_map_figure(_segments(fit_logs), car, stage / "pedal_map.png").name)
            doc["figures"].append(road_load_figure(road, stage / "road_load.png").name)
            shown = [lg.name for lg in held] or [lg.name for lg in fit_logs]
            worst = min(shown, key=lambda n: result["logs"][n]["fit_pct"] or 1e9)
            doc["figures"].append(replay_figure(worst, runs[worst], stage / "replay_worst.png").name)
        doc["wall_s"] = round(time.perf_counter() - started, 2)
        write_json(stage / "calibration.json", doc)
        (stage / "metrics.csv").write_text(metrics_csv(result))
        if figures:
            from evtorque.pipeline.report.calibration import calibration_page

            (stage / "report.html").write_text(calibration_page(stage, Path(out_dir)), encoding="utf-8")
    return doc
