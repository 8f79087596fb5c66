"""Public physics functions of the BEV: envelope, pedal map, road load and its terms, wheel force,
losses, the battery's limits, top speed.

They are thin vectorised wrappers around the scalar numba functions of ``vehicle/_kernel.py``,
so the simulation and these functions share one implementation.
"""

from __future__ import annotations

import functools

import numpy as np

import evtorque.vehicle._kernel as _kernel
from evtorque.vehicle._kernel import KDriver, KMap, KVehicle
from evtorque.vehicle.constants import GRAVITY_MPS2
from evtorque.vehicle.driver import DriverParams
from evtorque.vehicle.errors import TraceError
from evtorque.vehicle.parameters import VehicleParams


@functools.lru_cache(maxsize=32)
def kernel_vehicle(params: VehicleParams) -> KVehicle:
    """The kernel's view of ``params``: SI values, fractions and derived constants."""
    if not isinstance(params, VehicleParams):
        raise TypeError(f"vehicle: got {type(params).__name__}; expected VehicleParams (see load_vehicle_params)")
    front = params.driven_axle == "front"
    tyre_c = params.tyre_shape_coef
    return KVehicle(
        mass_kg=params.mass_kg,
        mass_equivalent_kg=params.mass_equivalent_kg,
        gravity_mps2=GRAVITY_MPS2,
        aero_n_per_mps2=0.5 * params.air_density_kg_per_m3 * params.drag_coef * params.frontal_area_m2,
        rolling_resist_coef=params.rolling_resist_coef,
        wheel_radius_m=params.wheel_radius_m,
        gear_ratio=params.gear_ratio,
        gear_efficiency=params.gear_efficiency,
        driven_inertia_kg_m2=params.driven_inertia_kg_m2,
        driven_static_share=params.front_axle_share if front else 1.0 - params.front_axle_share,
        # accelerating and climbing move load to the rear axle
        transfer_sign=-1.0 if front else 1.0,
        cg_height_m=params.cg_height_m,
        wheelbase_m=params.wheelbase_m,
        driven_front=front,
        # the static front share is b / L (b: centre of gravity to the rear axle)
        cg_to_front_m=params.wheelbase_m * (1.0 - params.front_axle_share),
        cg_to_rear_m=params.wheelbase_m * params.front_axle_share,
        tyre_friction_coef=params.tyre_friction_coef,
        # slip stiffness = B C D per unit load (D = mu; the kernel takes B = K / (C mu) of the road)
        tyre_slip_stiffness=params.tyre_slip_stiffness_coef,
        tyre_c=tyre_c,
        brake_driven_share=params.brake_front_share if front else 1.0 - params.brake_front_share,
        torque_peak_nm=params.motor_torque_peak_nm,
        power_max_w=params.motor_power_max_w,
        omega_max_radps=params.motor_speed_max_radps,
        motor_time_constant_s=params.motor_time_constant_s,
        loss_t2=params.motor_loss_torque2_w_per_nm2,
        loss_w1=params.motor_loss_speed_w_per_radps,
        loss_w2=params.motor_loss_speed2_w_per_radps2,
        loss_0=params.motor_loss_const_w,
        battery_resistance_ohm=params.battery_resistance_ohm,
        battery_capacity_as=params.battery_capacity_ah * 3600.0,
        battery_cells_series=float(params.battery_cells_series),
        battery_voltage_min_v=params.battery_voltage_min_v,
        battery_voltage_max_v=params.battery_voltage_max_v,
        battery_ocv_nominal_v=params.battery_nominal_voltage_v,
        discharge_power_max_w=params.battery_discharge_power_max_w,
        charge_power_max_w=params.battery_charge_power_max_w,
        aux_power_w=params.aux_power_w,
        brake_decel_max_mps2=params.brake_decel_max_mps2,
        pedal_deadband=params.vcu_pedal_deadband_pct / 100.0,
        pedal_exp_low=params.vcu_pedal_exponent_low,
        pedal_exp_high=params.vcu_pedal_exponent_high,
        pedal_exp_speed_mps=params.vcu_pedal_exponent_speed_mps,
        creep_torque_nm=params.vcu_creep_torque_nm,
        creep_fade_speed_mps=params.vcu_creep_fade_speed_mps,
        tip_in_rate_nm_per_s=params.vcu_tip_in_rate_nm_per_s,
        tip_out_rate_nm_per_s=params.vcu_tip_out_rate_nm_per_s,
        lash_torque_nm=params.vcu_lash_torque_nm,
        lash_rate_nm_per_s=params.vcu_lash_rate_nm_per_s,
        antijerk_time_constant_s=params.vcu_antijerk_time_constant_s,
        limiter_speed_mps=params.vcu_speed_limiter_mps,
        limiter_gain_nm_per_mps=params.vcu_limiter_gain_nm_per_mps,
        liftoff_regen_torque_nm=params.vcu_liftoff_regen_torque_nm,
        regen_fade_speed_mps=params.vcu_regen_fade_speed_mps,
        regen_coast_pedal=params.vcu_regen_coast_pedal_pct / 100.0,
        brake_regen_share=params.vcu_brake_regen_share,
        tcs_friction_use=params.vcu_tcs_friction_use,
        vcu_delay_s=params.vcu_delay_s,
        slow_share=params.vcu_slow_share,
        slow_share_regen=params.vcu_slow_share_regen,
        slow_time_constant_s=params.vcu_slow_time_constant_s,
        speed_time_constant_s=params.vcu_speed_time_constant_s,
    )


@functools.lru_cache(maxsize=32)
def kernel_map(params: VehicleParams) -> KMap:
    """The kernel's view of the measured pedal map of ``params`` (empty arrays: none)."""
    shape = (len(params.vcu_map_pedal_pct), len(params.vcu_map_speed_mps))

    slow = params.vcu_map_slow_torque_nm
    # one part at vcu_slow_time_constant_s, or one per entry of vcu_map_slow_time_constants_s
    taus = (params.vcu_map_slow_time_constants_s or (params.vcu_slow_time_constant_s,)) if slow else ()
    return KMap(np.asarray(params.vcu_map_pedal_pct, dtype=np.float64) / 100.0,
                np.asarray(params.vcu_map_speed_mps, dtype=np.float64),
                np.asarray(params.vcu_map_torque_nm, dtype=np.float64).reshape(shape),
                np.asarray(slow, dtype=np.float64).reshape((len(taus), *shape) if slow else (0, 0, 0)),
                np.asarray(taus, dtype=np.float64))


def kernel_cell_table(vehicle: VehicleParams) -> _kernel.KCellTable:
    """The cell's open-circuit voltage table for the kernel (SOC as a fraction)."""
    return _kernel.KCellTable(np.asarray(vehicle.battery_ocv_soc_pct, dtype=np.float64) / 100.0,
                              np.asarray(vehicle.battery_ocv_cell_v, dtype=np.float64),
                              np.asarray(vehicle.battery_charge_soc_pct, dtype=np.float64) / 100.0,
                              np.asarray(vehicle.battery_charge_power_soc_w, dtype=np.float64))


def kernel_driver(driver: DriverParams) -> KDriver:
    """The kernel's view of the driver parameters (same names, plain floats)."""
    if not isinstance(driver, DriverParams):
        raise TypeError(f"driver: got {type(driver).__name__}; expected DriverParams")
    return KDriver(**{name: float(getattr(driver, name)) for name in KDriver._fields})


def _float_array(name: str, values: object) -> np.ndarray:
    arr = np.asarray(values, dtype=np.float64)
    bad = np.flatnonzero(np.isnan(arr.ravel()))
    if bad.size:
        raise TraceError(f"{name}: {bad.size} values are NaN (first at flat index {bad[0]}); expected numbers")
    return arr


def torque_envelope_nm(omega_radps: object, vehicle: VehicleParams) -> np.ndarray:
    """Motor torque envelope: min(T_peak, P_max / |omega|), zero above the maximum motor speed.

    Parameters
    ----------
    omega_radps : array_like of any shape, rad/s
        Motor speed.
    vehicle : VehicleParams

    Returns
    -------
    ndarray of the shape of ``omega_radps``, Nm
    """
    omega = _float_array("omega_radps", omega_radps)
    flat = np.ascontiguousarray(omega.ravel())
    return _kernel.envelope_array(flat, kernel_vehicle(vehicle)).reshape(omega.shape)


def pedal_torque_request_nm(pedal_pct: object, omega_radps: object, vehicle: VehicleParams, *,
                            regen: bool = False) -> np.ndarray:
    """Steady-state VCU pedal map: torque request for pedal position and motor speed.

    This is the map before the comfort functions (gradient limits, anti-jerk), the top-speed
    limiter (which acts on vehicle speed) and the motor's own dynamics; it includes the creep
    torque and, with ``regen``, lift-off regeneration. Non-decreasing in the pedal.

    Parameters
    ----------
    pedal_pct : array_like, %
        Accelerator pedal, 0..100 (values outside are clipped).
    omega_radps : array_like broadcastable with ``pedal_pct``, rad/s
        Motor speed.
    vehicle : VehicleParams
    regen : bool
        Lift-off regen below the coast pedal position (off by default, as in the paper).

    Returns
    -------
    ndarray of the broadcast shape, Nm
    """
    pedal, omega = np.broadcast_arrays(_float_array("pedal_pct", pedal_pct), _float_array("omega_radps", omega_radps))
    shape = pedal.shape
    flat_pedal = np.ascontiguousarray(pedal.ravel())
    flat_omega = np.ascontiguousarray(omega.ravel())
    out = _kernel.pedal_request_array(flat_pedal, flat_omega, kernel_vehicle(vehicle), kernel_map(vehicle), bool(regen))
    return out.reshape(shape)


def motor_loss_w(torque_nm: object, omega_radps: object, vehicle: VehicleParams) -> np.ndarray:
    """Motor + inverter loss for torque and speed (broadcastable arrays), W."""
    torque, omega = np.broadcast_arrays(_float_array("torque_nm", torque_nm), _float_array("omega_radps", omega_radps))
    shape = torque.shape
    out = _kernel.motor_loss_array(np.ascontiguousarray(torque.ravel()), np.ascontiguousarray(omega.ravel()),
                                   kernel_vehicle(vehicle))
    return out.reshape(shape)


def _broadcast_flat(**arrays: object) -> tuple[tuple[int, ...], list[np.ndarray]]:
    """Broadcast the named arrays; returns the shape and each as a contiguous 1-D float64 array."""
    values = np.broadcast_arrays(*(_float_array(name, a) for name, a in arrays.items()))
    return values[0].shape, [np.ascontiguousarray(a.ravel()) for a in values]


def road_load_force_n(speed_mps: object, grade_pct: object, vehicle: VehicleParams) -> np.ndarray:
    """Road load on a car moving forward: aero drag + rolling m g Crr cos(theta) + m g sin(theta).

    The kernel's own function (the driver's inverse model uses it), element by element.

    Parameters
    ----------
    speed_mps : array_like, m/s
    grade_pct : array_like broadcastable with ``speed_mps``, %
    vehicle : VehicleParams

    Returns
    -------
    ndarray of the broadcast shape, N
    """
    shape, (v, grade) = _broadcast_flat(speed_mps=speed_mps, grade_pct=grade_pct)
    return _kernel.road_load_array(v, grade, kernel_vehicle(vehicle)).reshape(shape)


def aero_drag_force_n(speed_mps: object, vehicle: VehicleParams) -> np.ndarray:
    """Aerodynamic drag 1/2 rho c_d A v^2 on a car moving forward.

    Parameters
    ----------
    speed_mps : array_like, m/s
    vehicle : VehicleParams

    Returns
    -------
    ndarray of the shape of ``speed_mps``, N
    """
    shape, (v,) = _broadcast_flat(speed_mps=speed_mps)
    return _kernel.aero_drag_array(v, kernel_vehicle(vehicle)).reshape(shape)


def rolling_resistance_force_n(speed_mps: object, grade_pct: object, vehicle: VehicleParams) -> np.ndarray:
    """Rolling resistance m g Crr cos(theta) on a car moving forward.

    The model's rolling resistance does not depend on the speed; ``speed_mps`` takes part in the
    broadcast only, so that the road-load terms share one signature (a standing car has no
    rolling loss, but its brakes or the hill hold take the load; see the energy ledger).

    Parameters
    ----------
    speed_mps : array_like, m/s
    grade_pct : array_like broadcastable with ``speed_mps``, %
    vehicle : VehicleParams

    Returns
    -------
    ndarray of the broadcast shape, N
    """
    shape, (_, grade) = _broadcast_flat(speed_mps=speed_mps, grade_pct=grade_pct)
    return _kernel.rolling_resistance_array(grade, kernel_vehicle(vehicle)).reshape(shape)


def grade_force_n(grade_pct: object, vehicle: VehicleParams) -> np.ndarray:
    """Downhill component of the weight m g sin(theta), positive uphill.

    Parameters
    ----------
    grade_pct : array_like, %
    vehicle : VehicleParams

    Returns
    -------
    ndarray of the shape of ``grade_pct``, N
    """
    shape, (grade,) = _broadcast_flat(grade_pct=grade_pct)
    return _kernel.grade_force_array(grade, kernel_vehicle(vehicle)).reshape(shape)


def wheel_force_n(torque_nm: object, vehicle: VehicleParams) -> np.ndarray:
    """Tyre force from motor torque through the gear: T i eta / r when driving, T i / (eta r) when
    braking (regen), the gear losses always against the power flow.

    Parameters
    ----------
    torque_nm : array_like, Nm
        Motor torque (negative: regen).
    vehicle : VehicleParams

    Returns
    -------
    ndarray of the shape of ``torque_nm``, N
    """
    shape, (torque,) = _broadcast_flat(torque_nm=torque_nm)
    return _kernel.wheel_force_array(torque, kernel_vehicle(vehicle)).reshape(shape)


BATTERY_STATE = ("discharge_limit_w", "charge_limit_w", "torque_min_nm", "torque_max_nm", "ocv_v",
                 "terminal_voltage_v")


def battery_state(soc_pct: object, omega_radps: object, battery_power_w: object,
                  vehicle: VehicleParams) -> dict[str, np.ndarray]:
    """The battery's limits and voltages at given states, the kernel's own functions element by element.

    The terminal power may not exceed the pack's discharge limit: its rating, the maximum-power
    point of its internal resistance (ocv^2 / 4R) and the power at which the terminal voltage
    falls to the cells' cut-off (``battery_cell_voltage_min_v``), and none at 0 % SOC; it may
    take no more than its charge rating, and none at 100 %. The torque range is what these
    leave the motor at its speed (losses and auxiliaries included).

    Parameters
    ----------
    soc_pct : array_like, %
        State of charge, 0..100.
    omega_radps : array_like broadcastable with ``soc_pct``, rad/s
        Motor speed.
    battery_power_w : array_like broadcastable with ``soc_pct``, W
        Terminal power (positive discharging), for the terminal voltage.
    vehicle : VehicleParams

    Returns
    -------
    dict of str to ndarray of the broadcast shape
        ``discharge_limit_w``, ``charge_limit_w`` (W, both >= 0), ``torque_min_nm``,
        ``torque_max_nm`` (Nm), ``ocv_v`` and ``terminal_voltage_v`` (V, the pack's).
    """
    shape, (soc, omega, power) = _broadcast_flat(soc_pct=soc_pct, omega_radps=omega_radps,
                                                 battery_power_w=battery_power_w)
    table = kernel_cell_table(vehicle)
    out = _kernel.battery_state_array(soc / 100.0, omega, power, table.soc, table.cell_v, table.charge_soc,
                                      table.charge_w, kernel_vehicle(vehicle))
    return {name: out[i].reshape(shape) for i, name in enumerate(BATTERY_STATE)}


def top_speed_mps(vehicle: VehicleParams) -> float:
    """Top speed on a flat road at full pedal, m/s.

    The highest speed at which the full-pedal drive force (envelope, battery power limit, tyre
    slip) still exceeds the road load, capped by the maximum motor speed and the VCU's limiter.
    """
    return float(_kernel.top_speed(kernel_vehicle(vehicle), kernel_map(vehicle)))


