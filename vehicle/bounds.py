"""Physical bounds of the vehicle parameters, with the reasons.

A vehicle file describes a real road vehicle, from a light quadricycle to a heavy truck or a
bus. A value beyond what such vehicles have is a typo or a unit slip, not a bolder car, and the
model takes it literally: 0.001 Ah cells drove the state of charge to -32,019 % on a lap, a
10 MNm motor or a tyre friction of 50 made a car no physics check could trust. Every numeric
field has a range here (the comment above it gives the figures it comes from, the reason goes
into the error message); `check_cross_fields` holds the bounds that depend on other fields
(the centre of gravity against the axles, the losses against the power, the pack's voltage and
energy). Each check raises VehicleParamsError with one line naming the file and the field.
"""

from __future__ import annotations

import math
import unicodedata
from typing import Any, NamedTuple

from evtorque.vehicle.constants import RADPS_PER_RPM
from evtorque.vehicle.errors import VehicleParamsError


class Bound(NamedTuple):
    lo: float
    hi: float
    reason: str
    open_lo: bool = False  # lo itself is outside
    open_hi: bool = False

    def holds(self, x: float) -> bool:
        above = x > self.lo if self.open_lo else x >= self.lo
        below = x < self.hi if self.open_hi else x <= self.hi
        return above and below

    def expected(self, what: str = "a number") -> str:
        if math.isinf(self.hi):
            return f"{what} {'>' if self.open_lo else '>='} {_num(self.lo)} ({self.reason})"
        left, right = "(" if self.open_lo else "[", ")" if self.open_hi else "]"
        return f"{what} in {left}{_num(self.lo)}, {_num(self.hi)}{right} ({self.reason})"


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e15 else f"{x:g}"


def field_error(source: str, field: str, value: Any, expected: str) -> VehicleParamsError:
    """The one-line error of a field: ``<source>: field 'x' = value; expected ...``."""
    return VehicleParamsError(f"{source}: field {field!r} = {value!r}; expected {expected}")


SPEED_MAX_MPS = 120.0  # the fastest road cars reach about 420 km/h (117 m/s)
SPEED_REASON = "no road vehicle is faster than about 420 km/h = 117 m/s"
_TIP_RATE = Bound(10.0, 1e6, "VCUs ramp the torque at 300-3000 Nm/s; 1e6 Nm/s is no limit at all")

BOUNDS: dict[str, Bound] = {
    # ---- body and road load
    # Citroen Ami 485 kg, Renault Twizy 474 kg; EU trucks 40-44 t, Nordic combinations up to 74 t
    "mass_kg": Bound(200.0, 80_000.0, "from a light quadricycle to a 74 t truck combination"),
    # Mercedes EQS 0.20, VW XL1 0.19 (the calibrated i3's C_d A over its area 0.19); buses 0.6-0.8
    "drag_coef": Bound(0.1, 1.5, "streamlined cars have 0.19-0.25, box trucks about 1.0"),
    # Twizy about 1.4 m^2; the widest, tallest legal truck or bus 2.55 m x 4 m = 10.2 m^2
    "frontal_area_m2": Bound(0.5, 12.0, "from a quadricycle (1.4 m^2) to a 2.55 m x 4 m truck"),
    # truck tyres 0.004-0.006, car tyres 0.007-0.015 on asphalt, 0.02-0.05 on gravel or snow
    "rolling_resist_coef": Bound(0.002, 0.05, "from low-resistance truck tyres to car tyres on gravel or snow"),
    # ISA: 0.74 at 5000 m (the highest road passes reach 5600 m), 1.51 at -40 degC at sea level
    "air_density_kg_per_m3": Bound(0.6, 1.6, "air from the highest road passes to -40 degC at sea level"),
    # Twizy 1.69 m, Ami 1.73 m; a 15 m three-axle coach about 7 m
    "wheelbase_m": Bound(1.0, 8.0, "from a quadricycle (1.7 m) to a three-axle coach (about 7 m)"),
    # sports cars 0.40-0.45 m, cars 0.5-0.6 m, buses 1.0-1.4 m, a loaded truck up to about 2.3 m:
    # with the widest legal track (about 2.1 m of 2.55 m) a higher one rolls over below 0.4 g
    # (static stability factor track / 2h); against the axles see check_cross_fields
    "cg_height_m": Bound(0.2, 2.5, "from a sports car to a loaded truck; higher rolls over on the widest legal track"),
    # cars 0.4-0.6 (a rear-engined Porsche 0.39), a rear-engined bus about 0.3, an empty tractor 0.7
    "front_axle_share": Bound(0.2, 0.8, "from a rear-engined bus (0.3) to an empty truck tractor (0.7)"),
    # ---- tyres and wheels
    # 125 mm city-car and spare tyres; 445-495 mm truck super-singles
    "tyre_width_mm": Bound(100.0, 500.0, "from 125 mm city-car tyres to 495 mm truck super-singles"),
    # 25 % ultra-low-profile sports tyres; 80-100 % truck, van and quadricycle tyres
    "tyre_aspect_pct": Bound(20.0, 100.0, "from 25 % ultra-low-profile tyres to 100 % truck tyres"),
    # 10 in microcar rims; 22.5-24.5 in truck rims (the largest car rims are 23-24 in)
    "rim_diameter_in": Bound(10.0, 24.5, "from 10 in microcar rims to 24.5 in truck rims"),
    # a loaded tyre rolls 2-5 % below its unloaded radius; 0.9 is a flat tyre
    "rolling_radius_factor": Bound(0.9, 1.0, "a loaded tyre rolls 2-5 % below its unloaded radius"),
    # each wheel with tyre and brake: microcar 0.2, car 0.7-1.5, truck twin wheels up to about 30
    "wheel_inertia_kg_m2": Bound(0.05, 50.0, "per wheel, from a microcar's 0.2 to a truck's twin wheels (30)"),
    # peak longitudinal friction on dry asphalt (the road's own friction multiplies it): truck
    # tyres about 0.8, eco car tyres 0.9-1.0, performance tyres 1.1-1.2, road-legal track tyres 1.5
    "tyre_friction_coef": Bound(0.5, 1.6, "peak friction on dry asphalt: truck tyres 0.8 to track tyres 1.5"),
    # dFx/dslip over the load: truck tyres about 10, car tyres 15-25, racing tyres up to about 40
    "tyre_slip_stiffness_coef": Bound(5.0, 50.0, "per unit load: truck tyres about 10, car tyres 15-25"),
    # Pacejka's longitudinal C is 1.5-1.8; the inverse of the tyre curve needs 1 < C < 2
    "tyre_shape_coef": Bound(1.0, 2.0, "the tyre curve needs a force peak at finite slip", open_lo=True, open_hi=True),
    # ---- driveline
    # in-wheel motors without a gear 1:1; cars 7-12; a truck's motor gear times its axle 20-40
    "gear_ratio": Bound(1.0, 50.0, "from direct drive (1:1) to a truck's motor gear times its axle ratio"),
    # a single-stage reduction loses 2-3 %, a truck's gearbox with hypoid axle up to about 10 %
    "gear_efficiency": Bound(0.8, 1.0, "a reduction gear loses 2-3 %, a truck's gearbox and axle up to 10 %"),
    # car rotors 0.02-0.1 kg m^2, a direct-drive bus motor up to about 2
    "motor_rotor_inertia_kg_m2": Bound(0.001, 5.0, "from a small car motor's rotor to a direct-drive bus motor's"),
    # ---- motor and inverter
    # Ami 6 kW, Twizy 13 kW; Rimac Nevera 1.4 MW, a Tesla Semi's three motors about 0.8 MW
    "motor_power_max_w": Bound(1e3, 2e6, "from a quadricycle's 6 kW to a hypercar's 1.4 MW"),
    # Twizy 57 Nm; car motors 200-600 Nm; direct-drive bus motors 2000-4000 Nm
    "motor_torque_peak_nm": Bound(10.0, 10_000.0, "from a quadricycle's 57 Nm to a direct-drive bus motor's 4000 Nm"),
    # direct-drive bus motors about 3000 rpm; the fastest car motors 20,000-25,000 rpm
    "motor_speed_max_rpm": Bound(1000.0, 30_000.0, "from a direct-drive bus motor to the fastest car motors (25,000)"),
    # an inverter's current loop answers in 5-30 ms
    "motor_time_constant_s": Bound(0.001, 0.5, "an inverter's current loop answers in 5-30 ms"),
    # losses >= 0; against the power see check_cross_fields
    "motor_loss_torque2_w_per_nm2": Bound(0.0, math.inf, "a loss"),
    "motor_loss_speed_w_per_radps": Bound(0.0, math.inf, "a loss"),
    "motor_loss_speed2_w_per_radps2": Bound(0.0, math.inf, "a loss"),
    "motor_loss_const_w": Bound(0.0, math.inf, "a loss"),
    # ---- battery
    # an 18650 cell about 3 Ah, a 21700 5 Ah; large prismatic cells 60-320 Ah (CATL LFP 280-320 Ah)
    "battery_cell_capacity_ah": Bound(1.0, 500.0, "from an 18650 cell (3 Ah) to the largest prismatic cells (320 Ah)"),
    # a 300 Ah prismatic cell about 0.2 mOhm, an 18650 20-50 mOhm, an aged small cell in the cold 0.1 Ohm
    "battery_cell_resistance_ohm": Bound(5e-5, 0.2, "from a 300 Ah cell's 0.2 mOhm to a cold, aged small cell's "
                                                    "0.1 Ohm"),
    # discharge cut-off of lithium cells: LTO 1.5 V, LFP 2.0-2.5 V, NMC/NCA/LMO 2.5-3.0 V
    "battery_cell_voltage_min_v": Bound(1.0, 3.5, "the discharge cut-off of lithium cells: 1.5 V (LTO) to 3.0 V (NMC)"),
    "battery_cell_voltage_max_v": Bound(0.0, 4.5, "0 (the OCV at 100 % SOC) or the end-of-charge voltage of lithium "
                                        "cells: 2.8 V (LTO), 3.65 V (LFP) to 4.4 V (NMC)"),
    # quadricycle packs give 10-20 kW; a hypercar's or a heavy truck's 1-2 MW
    "battery_discharge_power_max_w": Bound(1e3, 3e6, "from a quadricycle's 15 kW to a hypercar's or a truck's 2 MW"),
    # regeneration of a quadricycle a few kW; megawatt truck charging
    "battery_charge_power_max_w": Bound(1e3, 3e6, "from a quadricycle's few kW to megawatt truck charging"),
    # 12 V loads 150-500 W, a car's HVAC 1-6 kW, a city bus's HVAC up to about 35 kW
    "aux_power_w": Bound(0.0, 50_000.0, "from 12 V loads (200 W) to a city bus's air conditioning (35 kW)"),
    # ---- friction brakes
    # EU minimum (Reg. 13-H / 13): cars 6.43 m/s^2, trucks 5.0; cars reach about 10 (1 g)
    "brake_decel_max_mps2": Bound(3.0, 15.0, "trucks brake at 5-7 m/s^2, cars at about 10; 1.5 g is beyond road tyres"),
    # proportioning puts 55-80 % of a car's brake force on the front axle, 35-50 % of a truck's
    "brake_front_share": Bound(0.2, 0.9, "cars put 55-80 % of the brake force on the front axle, trucks 35-50 %"),
    # ---- vehicle control unit
    "vcu_pedal_deadband_pct": Bound(0.0, 20.0, "pedal maps have 0-10 % travel without torque"),
    # pedal progressions between degressive (0.5) and strongly progressive (3)
    "vcu_pedal_exponent_low": Bound(0.3, 4.0, "pedal progressions lie between 0.5 (degressive) and 3 (progressive)"),
    "vcu_pedal_exponent_high": Bound(0.3, 4.0, "pedal progressions lie between 0.5 (degressive) and 3 (progressive)"),
    "vcu_pedal_exponent_speed_mps": Bound(1.0, SPEED_MAX_MPS, SPEED_REASON),
    # creep torque >= 0; at most the peak torque (check_cross_fields)
    "vcu_creep_torque_nm": Bound(0.0, math.inf, "a torque magnitude"),
    # creep fades out at walking to cycling pace
    "vcu_creep_fade_speed_mps": Bound(0.1, 5.0, "creep fades out at walking to cycling pace (1-3 m/s)"),
    "vcu_tip_in_rate_nm_per_s": _TIP_RATE,
    "vcu_tip_out_rate_nm_per_s": _TIP_RATE,
    "vcu_lash_torque_nm": Bound(0.0, math.inf, "a torque magnitude"),
    "vcu_lash_rate_nm_per_s": _TIP_RATE,
    # anti-jerk filters act within 20-200 ms
    "vcu_antijerk_time_constant_s": Bound(0.0, 1.0, "anti-jerk filters act within 20-200 ms"),
    # L6e quadricycles are limited to 45 km/h (12.5 m/s), trucks to 90 km/h
    "vcu_speed_limiter_mps": Bound(5.0, SPEED_MAX_MPS, "from a quadricycle's 45 km/h to the fastest road car's "
                                                       "420 km/h"),
    # Nm per m/s; against the peak torque and the limiter speed see check_cross_fields
    "vcu_limiter_gain_nm_per_mps": Bound(1.0, 1e5, "the limiter's torque cap falls over a few m/s"),
    "vcu_liftoff_regen_torque_nm": Bound(0.0, math.inf, "a torque magnitude"),
    # one-pedal regeneration fades in over 1-5 m/s (beyond the creep fade speed, check_cross_fields)
    "vcu_regen_fade_speed_mps": Bound(0.2, 10.0, "one-pedal regeneration fades in over 1-5 m/s"),
    # the coast point of one-pedal maps sits at 10-30 % pedal
    "vcu_regen_coast_pedal_pct": Bound(0.0, 50.0, "the coast point of one-pedal maps sits at 10-30 % pedal",
                                       open_lo=True, open_hi=True),
    "vcu_brake_regen_share": Bound(0.0, 1.0, "a share"),
    # slip controllers hold 85-100 % of the peak friction
    "vcu_tcs_friction_use": Bound(0.5, 1.0, "slip controllers hold 85-100 % of the peak friction"),
    # CAN and VCU take 10-200 ms from the pedal to the torque request
    "vcu_delay_s": Bound(0.0, 1.0, "CAN and VCU take 10-200 ms from the pedal to the request"),
    "vcu_slow_share": Bound(0.0, 1.0, "a share of the torque request (the rest follows the anti-jerk filter)",
                            open_hi=True),
    "vcu_slow_share_regen": Bound(0.0, 1.0, "a share of the regenerative torque request", open_hi=True),
    # a slow torque path of 0.3-2 s (the calibrated i3: 0.4 s)
    "vcu_slow_time_constant_s": Bound(0.01, 10.0, "a slow torque path of 0.3-2 s"),
    "vcu_speed_time_constant_s": Bound(0.0, 5.0, "a VCU filters its wheel-speed signal over 0-1 s"),
}

INT_BOUNDS: dict[str, Bound] = {
    # a 48 V quadricycle pack has 13-16 cells in series, 800 V cars 192-216, truck packs about 270
    "battery_cells_series": Bound(10, 400, "from a 48 V quadricycle pack (14 cells) to a 1000 V truck pack (270)"),
    # large-format cells 1-4 in parallel, packs of 18650 cells up to about 100 (Model S: 74-86)
    "battery_cells_parallel": Bound(1, 200, "from large-format cells (1-4) to packs of 18650 cells (86)"),
}

# open-circuit voltage of lithium cells: LTO 1.5-2.8 V, LFP 2.5-3.65 V, NMC/NCA/LMO 2.8-4.2 V,
# high-voltage cathodes up to 4.4 V
CELL_OCV = Bound(1.5, 4.5, "lithium cells: LTO 1.5-2.8 V, LFP 2.5-3.65 V, NMC/NCA/LMO 2.8-4.4 V")
# the low-voltage directive ends at 1500 V DC; traction packs are 48-1000 V
PACK_VOLTAGE_MAX_V = 1500.0
# a light quadricycle carries 5-6 kWh, a heavy truck up to about 1 MWh
PACK_ENERGY = Bound(1.0, 2000.0, "from a quadricycle's 5 kWh to a heavy truck's 1 MWh")
# drives are 85-97 % efficient at their corner points; a loss term above half the power is a slip
LOSS_SHARE_MAX = 0.5
NAME_LENGTH_MAX = 100  # a name becomes file names (calibrate) and partition folders (batch)

_AXLE_LIFT = "at the tyres' full grip an axle would lift: h times tyre_friction_coef must stay below"


def check_text(source: str, field: str, value: str) -> str:
    """A name or description of one line: no control characters; a name non-empty, short, no path."""
    bad = next((ch for ch in value if unicodedata.category(ch) in ("Cc", "Zl", "Zp")), None)
    if bad is not None:
        raise field_error(source, field, value, f"text without control characters (found U+{ord(bad):04X})")
    if field != "name":
        return value
    if not value.strip():
        raise field_error(source, field, value, "a non-empty name")
    if len(value) > NAME_LENGTH_MAX or any(ch in value for ch in "/\\") or value in (".", ".."):
        raise field_error(source, field, value if len(value) <= NAME_LENGTH_MAX else value[:40] + "...",
                          f"a name of at most {NAME_LENGTH_MAX} characters without / or \\ (it names files)")
    return value


def check_bound(source: str, field: str, value: float) -> float:
    bound = INT_BOUNDS.get(field) or BOUNDS[field]
    if not bound.holds(value):
        raise field_error(source, field, value, bound.expected("an integer" if field in INT_BOUNDS else "a number"))
    return value


def _fig(x: float) -> str:
    return f"{x:.0f}" if abs(x) >= 1000.0 else f"{x:.4g}"


def _at_most(source: str, field: str, value: float, limit: float, why: str) -> None:
    if value > limit:
        raise field_error(source, field, value, f"at most {_fig(limit)} ({why})")


def check_cross_fields(source: str, p: Any) -> None:
    """Bounds that depend on other fields of the VehicleParams `p`."""
    # the centre of gravity against the axles: braking at mu g lifts the rear axle once
    # h mu > l_f (the distance to the front axle), accelerating lifts the front once h mu > l_r
    lever = p.wheelbase_m * min(p.front_axle_share, 1.0 - p.front_axle_share)
    if p.cg_height_m * p.tyre_friction_coef >= lever:
        raise field_error(source, "cg_height_m", p.cg_height_m,
                          f"less than {lever / p.tyre_friction_coef:.3g} m ({_AXLE_LIFT} the centre of "
                          f"gravity's distance to the nearer axle, {lever:.3g} m)")
    omega_max = p.motor_speed_max_rpm * RADPS_PER_RPM
    peak, power = p.motor_torque_peak_nm, p.motor_power_max_w
    _at_most(source, "motor_power_max_w", power, peak * omega_max,
             "motor_torque_peak_nm times the top motor speed: the motor reaches its power below its top speed")
    half = LOSS_SHARE_MAX * power
    why = "a loss of half of motor_power_max_w at {}; drives are 85-97 % efficient"
    _at_most(source, "motor_loss_torque2_w_per_nm2", p.motor_loss_torque2_w_per_nm2, half / peak**2,
             why.format("the peak torque"))
    _at_most(source, "motor_loss_speed_w_per_radps", p.motor_loss_speed_w_per_radps, half / omega_max,
             why.format("the top motor speed"))
    _at_most(source, "motor_loss_speed2_w_per_radps2", p.motor_loss_speed2_w_per_radps2, half / omega_max**2,
             why.format("the top motor speed"))
    _at_most(source, "motor_loss_const_w", p.motor_loss_const_w, half, why.format("standstill"))
    for field in ("vcu_creep_torque_nm", "vcu_liftoff_regen_torque_nm", "vcu_lash_torque_nm"):
        _at_most(source, field, getattr(p, field), peak, "motor_torque_peak_nm: the motor gives no more")
    if p.vcu_regen_fade_speed_mps <= p.vcu_creep_fade_speed_mps:
        raise field_error(source, "vcu_regen_fade_speed_mps", p.vcu_regen_fade_speed_mps,
                          f"more than vcu_creep_fade_speed_mps = {p.vcu_creep_fade_speed_mps:g}")
    span = peak / p.vcu_limiter_gain_nm_per_mps
    if span > p.vcu_speed_limiter_mps:
        raise field_error(source, "vcu_limiter_gain_nm_per_mps", p.vcu_limiter_gain_nm_per_mps,
                          f"at least {_fig(peak / p.vcu_speed_limiter_mps)} (the cap falls from motor_torque_peak_nm "
                          "to zero over peak / gain m/s below vcu_speed_limiter_mps; a wider span cuts the "
                          "torque at standstill)")
    _check_pack(source, p)


def _check_pack(source: str, p: Any) -> None:
    ocv = p.battery_ocv_cell_v
    for value in ocv:
        if not CELL_OCV.holds(value):
            raise field_error(source, "battery_ocv_cell_v", list(ocv), CELL_OCV.expected("cell voltages"))
    pack_v = ocv[-1] * p.battery_cells_series
    if pack_v > PACK_VOLTAGE_MAX_V:
        raise field_error(source, "battery_cells_series", p.battery_cells_series,
                          f"a pack of at most {PACK_VOLTAGE_MAX_V:g} V (here {pack_v:.0f} V when full; traction "
                          "packs are 48-1000 V, the low-voltage directive ends at 1500 V DC)")
    energy = p.battery_energy_kwh
    if not PACK_ENERGY.holds(energy):
        raise field_error(source, "battery_cell_capacity_ah", p.battery_cell_capacity_ah,
                          f"a pack of {_num(PACK_ENERGY.lo)}-{_num(PACK_ENERGY.hi)} kWh (here {energy:.3g} kWh; "
                          f"{PACK_ENERGY.reason})")
    v_max = p.battery_cell_voltage_max_v
    if v_max != 0.0 and not ocv[0] < v_max <= CELL_OCV.hi:
        raise field_error(source, "battery_cell_voltage_max_v", v_max,
                          f"0 (the open-circuit voltage at 100 % SOC) or a cell voltage above the one at 0 % SOC, "
                          f"{ocv[0]:g} V, and at most {CELL_OCV.hi:g} V (lithium cells end their charge at 3.6 V "
                          "(LFP) to 4.4 V)")
    if p.battery_cell_voltage_min_v > ocv[0]:
        raise field_error(source, "battery_cell_voltage_min_v", p.battery_cell_voltage_min_v,
                          f"at most the cell's open-circuit voltage at 0 % SOC, {ocv[0]:g} V (an empty cell "
                          "reaches its cut-off under load)")
