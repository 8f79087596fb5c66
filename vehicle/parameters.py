"""Vehicle parameters: one frozen dataclass, loaded from TOML files in ``vehicle/params/``.

The TOML file groups the fields in tables (``[body]``, ``[motor]``, ...) for readability; the
tables are flattened, so every key is a field name of :class:`VehicleParams`, spelled the same in
TOML, in the dataclass and in the Parquet metadata. Derived values (wheel radius from the tyre
size, base speed from power and torque, pack capacity from the cells) are properties, never typed
twice.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from evtorque.vehicle.bounds import (INT_BOUNDS, SPEED_MAX_MPS, SPEED_REASON, Bound, check_bound, check_cross_fields,
                                     check_text)
from evtorque.vehicle.bounds import field_error as _fail
from evtorque.vehicle.constants import RADPS_PER_RPM
from evtorque.vehicle.errors import VehicleParamsError
from evtorque.vehicle.tomlfile import read_toml

DEFAULT_VEHICLE = "leaf_2011"

_NUMBER = (int, float)


@dataclass(frozen=True)
class VehicleParams:
    """Parameters of the BEV: body, tyres, driveline, motor, battery, brakes and VCU.

    Units are in the field names; dimensionless fields are plain. See
    ``vehicle/params/leaf_2011.toml`` for the meaning and the source of every figure.
    """

    name: str
    description: str
    # body and road load
    mass_kg: float
    drag_coef: float
    frontal_area_m2: float
    rolling_resist_coef: float
    air_density_kg_per_m3: float
    wheelbase_m: float
    cg_height_m: float
    front_axle_share: float
    driven_axle: str
    # tyres and wheels
    tyre_width_mm: float
    tyre_aspect_pct: float
    rim_diameter_in: float
    rolling_radius_factor: float
    wheel_inertia_kg_m2: float
    tyre_friction_coef: float
    tyre_slip_stiffness_coef: float
    tyre_shape_coef: float
    # driveline
    gear_ratio: float
    gear_efficiency: float
    motor_rotor_inertia_kg_m2: float
    # motor and inverter
    motor_power_max_w: float
    motor_torque_peak_nm: float
    motor_speed_max_rpm: float
    motor_time_constant_s: float
    motor_loss_torque2_w_per_nm2: float
    motor_loss_speed_w_per_radps: float
    motor_loss_speed2_w_per_radps2: float
    motor_loss_const_w: float
    # battery
    battery_cells_series: int
    battery_cells_parallel: int
    battery_cell_capacity_ah: float
    battery_cell_resistance_ohm: float
    battery_ocv_soc_pct: tuple[float, ...]
    battery_ocv_cell_v: tuple[float, ...]
    battery_discharge_power_max_w: float
    battery_charge_power_max_w: float
    aux_power_w: float
    # friction brakes
    brake_decel_max_mps2: float
    brake_front_share: float
    # vehicle control unit
    vcu_pedal_deadband_pct: float
    vcu_pedal_exponent_low: float
    vcu_pedal_exponent_high: float
    vcu_pedal_exponent_speed_mps: float
    vcu_creep_torque_nm: float
    vcu_creep_fade_speed_mps: float
    vcu_tip_in_rate_nm_per_s: float
    vcu_tip_out_rate_nm_per_s: float
    vcu_lash_torque_nm: float
    vcu_lash_rate_nm_per_s: float
    vcu_antijerk_time_constant_s: float
    vcu_speed_limiter_mps: float
    vcu_limiter_gain_nm_per_mps: float
    vcu_liftoff_regen_torque_nm: float
    vcu_regen_fade_speed_mps: float
    vcu_regen_coast_pedal_pct: float
    vcu_brake_regen_share: float
    vcu_tcs_friction_use: float
    # the cells' discharge cut-off under load (optional: 2.5 V, the cut-off of NMC, NCA and LMO
    # cells in their data sheets, e.g. Panasonic NCR18650B; LFP cells 2.0-2.5 V, LTO 1.5 V)
    battery_cell_voltage_min_v: float = 2.5
    # the cell voltage under charge the battery management holds regeneration to (optional; 0:
    # the cell's open-circuit voltage at 100 % SOC, the end voltage of a constant-voltage charge)
    battery_cell_voltage_max_v: float = 0.0
    # the battery management's charge power limit over the state of charge (optional; empty: only
    # battery_charge_power_max_w and the voltage ceiling): knots of SOC, %, strictly increasing, and
    # the most charge power it takes there, W (linear between knots, the end values beyond them).
    # A full pack takes little regeneration long before its cells reach their end-of-charge
    # voltage (the i3: 50 kW below 75 % SOC, about 15 kW at 85 %, measured by evtorque calibrate)
    battery_charge_soc_pct: tuple[float, ...] = ()
    battery_charge_power_soc_w: tuple[float, ...] = ()
    # measured VCU structure (optional; the defaults leave a car as it was): a pedal delay, a slow
    # path beside the anti-jerk filter, and a measured pedal map over pedal and speed that replaces
    # the exponent law, the dead band, creep and the lift-off regen fields
    vcu_delay_s: float = 0.0
    vcu_slow_share: float = 0.0
    vcu_slow_share_regen: float = 0.0  # of the regenerative demand; a file without it: vcu_slow_share
    vcu_slow_time_constant_s: float = 1.0
    # the lag of the speed signal the pedal map reads (a VCU's filtered wheel speed; 0: none)
    vcu_speed_time_constant_s: float = 0.0
    vcu_map_pedal_pct: tuple[float, ...] = ()
    vcu_map_speed_mps: tuple[float, ...] = ()
    vcu_map_torque_nm: tuple[tuple[float, ...], ...] = ()
    # the part of the map's torque that reaches the motor through the slow path
    # (vcu_slow_time_constant_s), a table on the map's knots (optional; empty: none, the slow
    # shares say it): in steady state the request is the map's; moving, how quickly it gets there
    # changes over pedal and speed. With vcu_map_slow_time_constants_s, one such part per time
    # constant, each through a slow path of its own: the tables one after the other (n_pedal rows
    # each), at most MAX_SLOW_PARTS
    vcu_map_slow_torque_nm: tuple[tuple[float, ...], ...] = ()
    vcu_map_slow_time_constants_s: tuple[float, ...] = ()

    # ---- derived values -------------------------------------------------------------------
    @property
    def tyre_unloaded_radius_m(self) -> float:
        """Unloaded tyre radius from the ISO size (width, aspect ratio, rim), m."""
        return 0.5 * self.rim_diameter_in * 0.0254 + self.tyre_width_mm * 1e-3 * self.tyre_aspect_pct / 100.0

    @property
    def wheel_radius_m(self) -> float:
        """Dynamic rolling radius (unloaded radius times the rolling-radius factor), m."""
        return self.tyre_unloaded_radius_m * self.rolling_radius_factor

    @property
    def motor_speed_max_radps(self) -> float:
        """Maximum motor speed, rad/s."""
        return self.motor_speed_max_rpm * RADPS_PER_RPM

    @property
    def base_speed_radps(self) -> float:
        """Motor speed where the constant-torque and constant-power parts meet, rad/s."""
        return self.motor_power_max_w / self.motor_torque_peak_nm

    @property
    def driven_inertia_kg_m2(self) -> float:
        """Inertia on the driven axle: rotor through the gear plus the two driven wheels, kg m^2."""
        return self.motor_rotor_inertia_kg_m2 * self.gear_ratio**2 + 2.0 * self.wheel_inertia_kg_m2

    @property
    def rotating_inertia_kg_m2(self) -> float:
        """All rotating inertia seen at the wheels (rotor via gear, four wheels), kg m^2."""
        return self.driven_inertia_kg_m2 + 2.0 * self.wheel_inertia_kg_m2

    @property
    def mass_equivalent_kg(self) -> float:
        """Translational mass plus rotating inertia over the wheel radius squared, kg."""
        return self.mass_kg + self.rotating_inertia_kg_m2 / self.wheel_radius_m**2

    @property
    def battery_capacity_ah(self) -> float:
        """Pack capacity (cell capacity times cells in parallel), Ah."""
        return self.battery_cell_capacity_ah * self.battery_cells_parallel

    @property
    def battery_resistance_ohm(self) -> float:
        """Pack internal resistance (series over parallel), ohm."""
        return self.battery_cell_resistance_ohm * self.battery_cells_series / self.battery_cells_parallel

    @property
    def battery_voltage_min_v(self) -> float:
        """Pack voltage under load at the cells' discharge cut-off, V."""
        return self.battery_cell_voltage_min_v * self.battery_cells_series

    @property
    def battery_voltage_max_v(self) -> float:
        """Pack voltage under charge that regeneration may reach, V (``battery_cell_voltage_max_v``,
        or the open-circuit voltage at 100 % SOC where it is 0)."""
        cell = self.battery_cell_voltage_max_v or self.battery_ocv_cell_v[-1]
        return cell * self.battery_cells_series

    @property
    def battery_full_soc_pct(self) -> float:
        """The state of charge a charge ends at, %: where the open-circuit voltage reaches the charge
        ceiling (``battery_cell_voltage_max_v``; a charger stops there), 100 without one."""
        cell = self.battery_cell_voltage_max_v
        ocv = self.battery_ocv_cell_v
        if cell == 0.0 or cell >= ocv[-1]:
            return 100.0
        return _interp_inverse(cell, self.battery_ocv_soc_pct, ocv)

    @property
    def battery_nominal_voltage_v(self) -> float:
        """Pack open-circuit voltage at 50 % SOC, V."""
        return _interp(50.0, self.battery_ocv_soc_pct, self.battery_ocv_cell_v) * self.battery_cells_series

    @property
    def battery_energy_kwh(self) -> float:
        """Pack energy: the integral of the open-circuit voltage over the charge, kWh."""
        soc, ocv = self.battery_ocv_soc_pct, self.battery_ocv_cell_v
        area_v = sum(0.5 * (ocv[i] + ocv[i + 1]) * (soc[i + 1] - soc[i]) / 100.0 for i in range(len(soc) - 1))
        return area_v * self.battery_cells_series * self.battery_capacity_ah / 1000.0


def _interp(x: float, xp: tuple[float, ...], fp: tuple[float, ...]) -> float:
    for i in range(len(xp) - 1):
        if x <= xp[i + 1]:
            return fp[i] + (fp[i + 1] - fp[i]) * (x - xp[i]) / (xp[i + 1] - xp[i])
    return fp[-1]


def _interp_inverse(y: float, xp: tuple[float, ...], fp: tuple[float, ...]) -> float:
    """The first x at which the non-decreasing piecewise-linear fp(xp) reaches y (xp[0] below fp[0])."""
    if y <= fp[0]:
        return xp[0]
    for i in range(len(xp) - 1):
        if y <= fp[i + 1]:
            return xp[i] + (xp[i + 1] - xp[i]) * (y - fp[i]) / (fp[i + 1] - fp[i])
    return xp[-1]


# ---- validation -----------------------------------------------------------------------------
# types here, physical bounds (with their reasons) in vehicle.bounds
_STR_FIELDS = {"name", "description", "driven_axle"}
_INT_FIELDS = set(INT_BOUNDS)
_TUPLE_FIELDS = {"battery_ocv_soc_pct", "battery_ocv_cell_v"}
_MAP_AXES = {"vcu_map_pedal_pct", "vcu_map_speed_mps"}
_SLOW_TAUS = "vcu_map_slow_time_constants_s"
# the map's slow parts: the kernel's VCU state holds one slow path per part (vehicle._kernel takes
# MAX_SLOW_PARTS from here); their time constants are checked by SLOW_TAU_BOUND, not vehicle.bounds
# (that holds the scalar fields)
MAX_SLOW_PARTS = 4
SLOW_TAU_BOUND = Bound(0.01, 10.0, "slow torque paths of 0.01-10 s")
_MAP_TABLE = "vcu_map_torque_nm"
_MAP_SLOW = "vcu_map_slow_torque_nm"
# the slow part's bound, in motor peaks: the map lies within +-1 peak and so does the torque path
# without the slow part (the map less its slow part), so the slow part lies within +-2 peaks
SLOW_PART_MAX_PEAKS = 2.0
_MAP_TABLES = {_MAP_TABLE, _MAP_SLOW}
_CHARGE_TABLE = ("battery_charge_soc_pct", "battery_charge_power_soc_w")
_OPTIONAL = {"battery_cell_voltage_min_v", "battery_cell_voltage_max_v", *_CHARGE_TABLE, "vcu_delay_s", "vcu_slow_share",
             "vcu_slow_share_regen", "vcu_slow_time_constant_s", "vcu_speed_time_constant_s", *_MAP_AXES, _SLOW_TAUS,
             *_MAP_TABLES}


def _check_value(source: str, field: str, value: Any) -> Any:
    """Type- and range-check one raw value; return it converted to the field's type."""
    if field in _STR_FIELDS:
        if not isinstance(value, str):
            raise _fail(source, field, value, "a string")
        if field == "driven_axle" and value not in ("front", "rear"):
            raise _fail(source, field, value, "'front' or 'rear'")
        return check_text(source, field, value)
    if field in _INT_FIELDS:
        if isinstance(value, bool) or not isinstance(value, int):
            raise _fail(source, field, value, INT_BOUNDS[field].expected("an integer"))
        return check_bound(source, field, value)
    if field in _MAP_AXES or field == _SLOW_TAUS or field in _CHARGE_TABLE:
        if value == []:
            return ()
        if not isinstance(value, list):
            raise _fail(source, field, value, "an array of finite numbers")
        return tuple(_numbers(source, field, value))
    if field in _MAP_TABLES:
        if value == []:
            return ()
        if not isinstance(value, list) or not all(isinstance(row, list) for row in value):
            raise _fail(source, field, "...", "an array of arrays of numbers (one row per pedal knot)")
        return tuple(tuple(_numbers(source, field, row)) for row in value)
    if field in _TUPLE_FIELDS:
        if not isinstance(value, list) or len(value) < 2:
            raise _fail(source, field, value, "an array of at least 2 numbers")
        out = []
        for item in value:
            if isinstance(item, bool) or not isinstance(item, _NUMBER) or not math.isfinite(item):
                raise _fail(source, field, value, "an array of finite numbers")
            out.append(float(item))
        return tuple(out)
    if isinstance(value, bool) or not isinstance(value, _NUMBER) or not math.isfinite(value):
        raise _fail(source, field, value, "a finite number")
    return check_bound(source, field, float(value))


def _numbers(source: str, field: str, value: list) -> list[float]:
    out = []
    for item in value:
        if isinstance(item, bool) or not isinstance(item, _NUMBER) or not math.isfinite(item):
            raise _fail(source, field, value if len(value) < 20 else "[...]", "an array of finite numbers")
        out.append(float(item))
    return out


def _check_map(source: str, p: VehicleParams) -> None:
    """A measured pedal map: increasing knots from 0 % to 100 % pedal and from 0 m/s, a table of
    their shape, torques within the motor's peak, non-decreasing in the pedal (the driver model
    inverts the map)."""
    pedal, speed, table = p.vcu_map_pedal_pct, p.vcu_map_speed_mps, p.vcu_map_torque_nm
    if not (pedal or speed or table):
        if p.vcu_map_slow_torque_nm:
            raise _fail(source, _MAP_SLOW, "...", "no table without a measured map (vcu_map_torque_nm)")
        return
    if len(pedal) < 2 or pedal[0] != 0.0 or pedal[-1] != 100.0 or any(b <= a for a, b in zip(pedal, pedal[1:])):
        raise _fail(source, "vcu_map_pedal_pct", list(pedal), "strictly increasing pedal knots from 0 to 100 %")
    if len(speed) < 2 or speed[0] != 0.0 or any(b <= a for a, b in zip(speed, speed[1:])):
        raise _fail(source, "vcu_map_speed_mps", list(speed), "strictly increasing speed knots from 0 m/s")
    if speed[-1] > SPEED_MAX_MPS:
        raise _fail(source, "vcu_map_speed_mps", list(speed), f"speed knots up to {SPEED_MAX_MPS:g} m/s "
                    f"({SPEED_REASON})")
    if len(table) != len(pedal) or any(len(row) != len(speed) for row in table):
        raise _fail(source, "vcu_map_torque_nm", f"{len(table)} rows",
                    f"{len(pedal)} rows (one per pedal knot) of {len(speed)} values (one per speed knot)")
    peak = p.motor_torque_peak_nm
    for i, row in enumerate(table):
        for k, value in enumerate(row):
            if abs(value) > peak:
                raise _fail(source, "vcu_map_torque_nm", value, f"|torque| at most motor_torque_peak_nm = {peak:g} "
                            f"(row {i + 1}, column {k + 1})")
            if i and value < table[i - 1][k] - 1e-9:
                raise _fail(source, "vcu_map_torque_nm", value, f"torques non-decreasing in the pedal (row {i + 1} "
                            f"below row {i} at column {k + 1})")
    part = p.vcu_map_slow_torque_nm
    taus = p.vcu_map_slow_time_constants_s
    if len(taus) > MAX_SLOW_PARTS:
        raise _fail(source, _SLOW_TAUS, list(taus), f"at most {MAX_SLOW_PARTS} time constants (one per slow part)")
    for tau in taus:
        if not SLOW_TAU_BOUND.holds(tau):
            raise _fail(source, _SLOW_TAUS, tau, f"time constants of {SLOW_TAU_BOUND.lo:g}-{SLOW_TAU_BOUND.hi:g} s "
                        f"({SLOW_TAU_BOUND.reason})")
    if taus and not part:
        raise _fail(source, _SLOW_TAUS, list(taus), f"no time constants without their tables ({_MAP_SLOW})")
    parts = max(len(taus), 1)
    if part and (len(part) != parts * len(pedal) or any(len(row) != len(speed) for row in part)):
        what = (f"{len(pedal)} rows of {len(speed)} values, the shape of vcu_map_torque_nm" if not taus else
                f"{parts} x {len(pedal)} rows of {len(speed)} values: a table of the shape of vcu_map_torque_nm "
                f"for each of the {parts} time constants of {_SLOW_TAUS}")
        raise _fail(source, _MAP_SLOW, f"{len(part)} rows", what)
    for i, row in enumerate(part):
        for k, value in enumerate(row):
            if abs(value) > SLOW_PART_MAX_PEAKS * peak:
                raise _fail(source, _MAP_SLOW, value, f"|torque| at most {SLOW_PART_MAX_PEAKS:g} x motor_torque_peak_nm "
                            f"= {SLOW_PART_MAX_PEAKS * peak:g} "
                            f"(row {i + 1}, column {k + 1}; a part of the map, either sign)")


def _check_consistency(source: str, p: VehicleParams) -> None:
    """Cross-field checks: the OCV table, the physical bounds that depend on other fields, the map."""
    soc, ocv = p.battery_ocv_soc_pct, p.battery_ocv_cell_v
    if len(soc) != len(ocv):
        raise _fail(source, "battery_ocv_cell_v", list(ocv), f"{len(soc)} values, as many as battery_ocv_soc_pct")
    if soc[0] != 0.0 or soc[-1] != 100.0 or any(b <= a for a, b in zip(soc, soc[1:])):
        raise _fail(source, "battery_ocv_soc_pct", list(soc), "strictly increasing values from 0 to 100")
    if any(b < a for a, b in zip(ocv, ocv[1:])):
        raise _fail(source, "battery_ocv_cell_v", list(ocv), "non-decreasing voltages")
    check_cross_fields(source, p)
    _check_charge_table(source, p)
    _check_map(source, p)


def _check_charge_table(source: str, p: VehicleParams) -> None:
    """The charge limit over the state of charge: SOC knots strictly increasing within 0-100 %, one
    power per knot, each within 0 and battery_charge_power_max_w."""
    soc, power = p.battery_charge_soc_pct, p.battery_charge_power_soc_w
    if not (soc or power):
        return
    if any(not 0.0 <= s <= 100.0 for s in soc) or any(b <= a for a, b in zip(soc, soc[1:])):
        raise _fail(source, _CHARGE_TABLE[0], list(soc), "strictly increasing states of charge within 0-100 %")
    if len(power) != len(soc):
        raise _fail(source, _CHARGE_TABLE[1], list(power), f"{len(soc)} powers, one per knot of {_CHARGE_TABLE[0]}")
    rating = p.battery_charge_power_max_w
    for value in power:
        if not 0.0 <= value <= rating:
            raise _fail(source, _CHARGE_TABLE[1], value, f"charge powers of 0 to battery_charge_power_max_w = "
                        f"{rating:g} W")


_FIELD_NAMES = tuple(f.name for f in dataclasses.fields(VehicleParams))


def _file_order() -> tuple[str, ...]:
    """The fields in the order of a written file: the optional battery fields in the battery table."""
    battery = ["battery_cell_voltage_min_v", "battery_cell_voltage_max_v", *_CHARGE_TABLE]
    names = [name for name in _FIELD_NAMES if name not in battery]
    at = names.index("aux_power_w") + 1
    names[at:at] = battery
    return tuple(names)


_FILE_ORDER = _file_order()


def vehicle_params_from_dict(data: dict[str, Any], source: str = "<dict>") -> VehicleParams:
    """Build validated :class:`VehicleParams` from a flat dict of field values.

    Parameters
    ----------
    data : dict
        One entry per field of :class:`VehicleParams` (as written by :func:`vehicle_params_dict`).
    source : str
        Name used in error messages (a file path, or ``"<dict>"``).

    Raises
    ------
    VehicleParamsError
        A field is missing, unknown, of the wrong type or out of range.
    """
    unknown = sorted(set(data) - set(_FIELD_NAMES))
    if unknown:
        raise VehicleParamsError(f"{source}: unknown field {unknown[0]!r}; expected one of the VehicleParams fields")
    missing = [name for name in _FIELD_NAMES if name not in data and name not in _OPTIONAL]
    if missing:
        raise VehicleParamsError(f"{source}: field {missing[0]!r} is missing; expected a value for every field")
    values = {name: _check_value(source, name, data[name]) for name in _FIELD_NAMES if name in data}
    if "vcu_slow_share_regen" not in values:  # files from before the split: one slow path for all
        values["vcu_slow_share_regen"] = values.get("vcu_slow_share", 0.0)
    params = VehicleParams(**values)
    _check_consistency(source, params)
    return params


def _flatten(source: str, doc: dict[str, Any]) -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for key, value in doc.items():
        items = value.items() if isinstance(value, dict) else [(key, value)]
        for name, item in items:
            if isinstance(item, dict):
                raise VehicleParamsError(f"{source}: table {key}.{name} is nested too deep; expected tables of values")
            if name in flat:
                raise VehicleParamsError(f"{source}: field {name!r} appears twice; expected each field once")
            flat[name] = item
    return flat


def _params_dir() -> Path:
    """The built-in vehicle files: package data (evtorque.vehicle.params)."""
    return Path(str(resources.files("evtorque.vehicle.params")))


def available_vehicles() -> list[str]:
    """Names of the parameter files shipped in ``vehicle/params/`` (without ``.toml``)."""
    return sorted(p.stem for p in _params_dir().glob("*.toml"))


def load_vehicle_params(name_or_path: str | Path = DEFAULT_VEHICLE) -> VehicleParams:
    """Load and validate vehicle parameters.

    Parameters
    ----------
    name_or_path : str or Path
        A bare name such as ``"leaf_2011"`` is looked up as ``vehicle/params/NAME.toml``;
        anything with a directory part or a ``.toml`` suffix (or a ``Path``) is read as is.

    Raises
    ------
    VehicleParamsError
        The file does not exist, is not valid TOML, or a field is missing or invalid; the
        message names the file and the field.
    """
    text = str(name_or_path)
    if isinstance(name_or_path, str) and not text.strip():  # not the default car: say so by naming it
        raise VehicleParamsError(f"vehicle {text!r}: empty; expected a name in vehicle/params (one of "
                                 f"{available_vehicles()}) or a TOML file")
    is_path = isinstance(name_or_path, Path) or text.endswith(".toml") or "/" in text or "\\" in text
    if is_path:
        path = Path(name_or_path)
    else:
        path = _params_dir() / f"{text}.toml"
        if not path.is_file():
            raise VehicleParamsError(
                f"vehicle {text!r}: no file {path.name} in vehicle/params; expected one of {available_vehicles()}"
            )
    doc = read_toml(path, "a vehicle parameter TOML file", VehicleParamsError)
    return vehicle_params_from_dict(_flatten(str(path), doc), source=str(path))


def vehicle_params_dict(params: VehicleParams) -> dict[str, Any]:
    """All fields of ``params`` as a JSON-able dict (tuples become lists).

    ``vehicle_params_from_dict(vehicle_params_dict(p)) == p``.
    """
    out: dict[str, Any] = {}
    for name in _FIELD_NAMES:
        value = getattr(params, name)
        if name in _MAP_TABLES:
            out[name] = [list(row) for row in value]
        else:
            out[name] = list(value) if isinstance(value, tuple) else value
    return out


# ---- writing a vehicle file ------------------------------------------------------------------
# the TOML tables of a vehicle file and the first field of each (fields follow in dataclass order)
_TABLES = (("body", "mass_kg"), ("tyre", "tyre_width_mm"), ("driveline", "gear_ratio"),
           ("motor", "motor_power_max_w"), ("battery", "battery_cells_series"),
           ("brakes", "brake_decel_max_mps2"), ("vcu", "vcu_pedal_deadband_pct"))


def vehicle_params_toml(params: VehicleParams, *, header: str = "", notes: dict[str, str] | None = None) -> str:
    """The text of a vehicle file for `params` that :func:`load_vehicle_params` reads back equal.

    `header` becomes comment lines at the top; `notes` (field -> text) a comment after a value
    (where it came from). tomli-w writes the values (`vehicle.tomlfile`).
    """
    from evtorque.vehicle.tomlfile import toml_document

    data = vehicle_params_dict(params)
    starts = {first: table for table, first in _TABLES}
    doc: dict[str, Any] = {"name": data["name"], "description": data["description"]}
    table_name, where = "", {}
    for name in _FILE_ORDER:
        if name in ("name", "description"):
            continue
        table_name = starts.get(name, table_name)
        value = data[name]
        if name in _MAP_TABLES and value:
            value = [[round(v, 3) for v in row] for row in value]
        (doc.setdefault(table_name, {}) if table_name else doc)[name] = value
        where[name] = table_name
    return toml_document(doc, comments={"": header.splitlines()},
                         notes={(where[name], name): note for name, note in (notes or {}).items() if name in where})
