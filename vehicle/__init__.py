"""BEV physics: longitudinal model with road grade, VCU, motor, driveline, tyre slip, battery,
and the driver model that turns a target speed trace into pedals.

Pure numerics: takes arrays and parameter objects, imports nothing from ``pipeline``.
"""

from evtorque.vehicle.driver import DriverParams
from evtorque.vehicle.errors import DriverParamsError, TraceError, VehicleParamsError
from evtorque.vehicle.parameters import (
    DEFAULT_VEHICLE,
    VehicleParams,
    available_vehicles,
    load_vehicle_params,
    vehicle_params_dict,
    vehicle_params_from_dict,
)
from evtorque.vehicle.physics import (
    aero_drag_force_n,
    battery_state,
    grade_force_n,
    motor_loss_w,
    pedal_torque_request_nm,
    road_load_force_n,
    rolling_resistance_force_n,
    top_speed_mps,
    torque_envelope_nm,
    wheel_force_n,
)
from evtorque.vehicle.route import RouteProfile
from evtorque.vehicle.simulate import (COLUMNS, ENERGY_TERMS, DriveStream, replay_vcu, simulate_drive,
                              simulate_drive_energy, simulate_pedal)

__all__ = [
    "COLUMNS", "aero_drag_force_n", "battery_state", "grade_force_n", "rolling_resistance_force_n", "wheel_force_n", "DEFAULT_VEHICLE", "ENERGY_TERMS", "DriveStream", "DriverParams", "DriverParamsError", "RouteProfile",
    "TraceError", "VehicleParams", "VehicleParamsError", "available_vehicles", "load_vehicle_params",
    "motor_loss_w", "pedal_torque_request_nm", "replay_vcu", "road_load_force_n", "simulate_drive", "simulate_drive_energy",
    "simulate_pedal", "top_speed_mps", "torque_envelope_nm", "vehicle_params_dict", "vehicle_params_from_dict",
]
