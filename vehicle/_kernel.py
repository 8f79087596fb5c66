"""numba kernels of the BEV longitudinal model, the vehicle control unit (VCU) and the driver.

Every jitted function the simulation calls lives in this one module on purpose: numba's on-disk
cache (``cache=True``) is invalidated only when the file holding the cached function changes, so
a helper imported from another module could silently leave a stale compiled kernel behind. The
cache is on where a cache folder can be written (`vehicle.numba_cache`: beside the sources, the
user's cache folder, else a private folder in the temporary folder) and off where none can be.

Conventions: speeds m/s, torques Nm at the motor shaft, forces N at the tyre contact, powers W,
state of charge as a fraction inside the kernel. The parameters arrive as the named tuples
``KVehicle`` and ``KDriver`` (plain floats; built by ``vehicle.physics.kernel_vehicle`` and
``kernel_driver``), a measured pedal map as ``KMap`` (``kernel_map``), a run's settings and inputs
as ``KRun``, ``KTrace``, ``KRoute`` and
``KCellTable``. Physical constants come in through ``KVehicle`` too (``gravity_mps2``), never as
module globals of another file, for the reason above.

One step of length h runs: driver -> VCU (pedal map, limiter, rate limits, anti-jerk) -> motor
(first-order response, envelope and battery limits, traction control) -> forces -> integration
-> tyre slip and motor speed -> powers and battery. A sample row holds the state at the start of
a step together with the pedals, torques and powers applied during that step, so that
``torque_nm <= envelope(omega_radps)`` holds row by row.
"""

import math
from typing import NamedTuple

import numpy as np

from evtorque.vehicle.numba_cache import cache_enabled
from evtorque.vehicle.parameters import MAX_SLOW_PARTS  # the VCU's state holds one slow path per part

_CACHE = cache_enabled(__file__)  # before numba reads its environment (vehicle.numba_cache)

from numba import njit  # noqa: E402

# Output channels of ``run`` (columns of ``out``).
CH_T = 0
CH_VX = 1
CH_PEDAL = 2
CH_BRAKE = 3
CH_OMEGA = 4
CH_TORQUE = 5
CH_TORQUE_DEMAND = 6
CH_V_TARGET = 7
CH_GRADE = 8
CH_ELEVATION = 9
CH_DISTANCE = 10
CH_SOC = 11
CH_BATTERY_POWER = 12
CH_FRICTION = 13  # peak tyre-road friction under the driven axle (the road's, times the tyre's own)
CH_SLIP = 14  # driven-axle longitudinal slip, %
CH_TCS = 15  # 1.0 while traction control limits the motor moment, else 0.0
N_CHANNELS = 16

# Energy ledger entries of ``run`` (J). By construction
#   chemical = battery_loss + terminal;  terminal + unsupplied = aux + motor_loss + mechanical;
#   mechanical = gear_loss + slip_loss + wheel;
#   wheel = aero + rolling + potential + kinetic + brake.
E_CHEMICAL = 0
E_BATTERY_LOSS = 1
E_TERMINAL = 2
E_AUX = 3
E_MOTOR_LOSS = 4
E_MECHANICAL = 5
E_GEAR_LOSS = 6
E_SLIP_LOSS = 7
E_WHEEL = 8
E_AERO = 9
E_ROLLING = 10
E_POTENTIAL = 11
E_KINETIC = 12
E_BRAKE = 13
E_UNSUPPLIED = 14  # the demand beyond what the battery gave at its limits (less what a full one refused)
N_LEDGER = 15

# Driver modes.
MODE_ACCEL = 0  # foot on the accelerator (or coasting)
MODE_BRAKE = 1  # foot on the brake
MODE_HOLD = 2  # standstill, held on the brake

# Below this speed the tyre slip is referred to this speed instead (slip is undefined at 0).
SLIP_SPEED_EPS_MPS = 0.5


class KVehicle(NamedTuple):
    """Vehicle parameters in the form the kernel uses (SI, fractions, derived values)."""

    mass_kg: float
    mass_equivalent_kg: float
    gravity_mps2: float  # from vehicle.constants, passed in: a cached kernel cannot keep a stale copy
    aero_n_per_mps2: float
    rolling_resist_coef: float
    wheel_radius_m: float
    gear_ratio: float
    gear_efficiency: float
    driven_inertia_kg_m2: float
    driven_static_share: float
    transfer_sign: float
    cg_height_m: float
    wheelbase_m: float
    driven_front: bool  # the driven axle is the front one
    cg_to_front_m: float  # the axles' distances from the centre of gravity (the car's position s)
    cg_to_rear_m: float
    tyre_friction_coef: float  # the tyre's peak friction on a road of friction 1 (dry asphalt)
    tyre_slip_stiffness: float  # dFx/dslip at zero slip per unit load, whatever the road (Pacejka: BCD)
    tyre_c: float
    brake_driven_share: float
    torque_peak_nm: float
    power_max_w: float
    omega_max_radps: float
    motor_time_constant_s: float
    loss_t2: float
    loss_w1: float
    loss_w2: float
    loss_0: float
    battery_resistance_ohm: float
    battery_capacity_as: float
    battery_cells_series: float
    battery_voltage_min_v: float  # pack voltage under load at the cells' discharge cut-off
    battery_voltage_max_v: float  # pack voltage the battery management lets a charge (regen) reach
    battery_ocv_nominal_v: float  # pack open-circuit voltage at 50 % SOC (runs without a SOC: replay, top speed)
    discharge_power_max_w: float
    charge_power_max_w: float
    aux_power_w: float
    brake_decel_max_mps2: float
    pedal_deadband: float
    pedal_exp_low: float
    pedal_exp_high: float
    pedal_exp_speed_mps: float
    creep_torque_nm: float
    creep_fade_speed_mps: float
    tip_in_rate_nm_per_s: float
    tip_out_rate_nm_per_s: float
    lash_torque_nm: float
    lash_rate_nm_per_s: float
    antijerk_time_constant_s: float
    limiter_speed_mps: float
    limiter_gain_nm_per_mps: float
    liftoff_regen_torque_nm: float
    regen_fade_speed_mps: float
    regen_coast_pedal: float
    brake_regen_share: float
    tcs_friction_use: float
    vcu_delay_s: float  # pedal to VCU transport delay (CAN, processing)
    slow_share: float  # share of the drive torque demand (> 0) that follows the slow path
    slow_share_regen: float  # and of the regenerative demand (< 0)
    slow_time_constant_s: float
    speed_time_constant_s: float  # the lag of the speed signal the pedal map reads (0: the motor speed itself)


class KMap(NamedTuple):
    """A measured pedal map (``vcu_map_*``); empty arrays: the exponent law of ``KVehicle``.

    Apart from ``KVehicle`` on purpose: a record of plain floats passes to a jitted function for
    free, one holding arrays costs reference counting at every call (the per-step loop calls
    dozens of functions with the vehicle), so only the functions that read the map take it.
    """

    pedal: np.ndarray  # knots, fraction 0..1, shape (n_p,)
    speed_mps: np.ndarray  # knots, shape (n_v,)
    torque_nm: np.ndarray  # shape (n_p, n_v)
    # the parts of the map's torque that take a slow path each (``vcu_map_slow_torque_nm``): shape
    # (n_parts, n_p, n_v), or (0, 0, 0) for a map without one; at most MAX_SLOW_PARTS
    slow_nm: np.ndarray
    slow_s: np.ndarray  # the time constant of each part's slow path, s, shape (n_parts,)


class KDriver(NamedTuple):
    """Driver parameters for the kernel (same names and units as ``DriverParams``)."""

    speed_gain_per_s: float
    gap_gain_per_s: float
    gap_max_m: float
    catch_up_speed_max_mps: float
    preview_s: float
    preview_window_s: float
    reaction_delay_s: float
    accel_max_mps2: float
    decel_max_mps2: float
    pedal_rate_up_pct_per_s: float
    pedal_rate_down_pct_per_s: float
    brake_rate_up_pct_per_s: float
    brake_rate_down_pct_per_s: float
    brake_threshold_mps2: float
    accel_threshold_mps2: float
    hold_brake_pct: float
    stop_speed_mps: float
    start_speed_mps: float
    pedal_hold_band_pct: float
    pedal_creep_time_s: float
    pedal_liftoff_regen_nm: float
    pedal_liftoff_min_s: float


# ---- small physics ---------------------------------------------------------------------------


@njit(cache=_CACHE)
def clip(x, lo, hi):
    return lo if x < lo else (hi if x > hi else x)


@njit(cache=_CACHE)
def flush(x):
    """Exact zero for the tail of a decaying filter state (no denormals, no 1e-300 torques)."""
    return 0.0 if abs(x) < 1e-9 else x


@njit(cache=_CACHE)
def envelope_nm(omega, kv):
    """Motor torque envelope min(T_peak, P_max/|omega|), zero above the maximum speed."""
    w = abs(omega)
    if w > kv.omega_max_radps:
        return 0.0
    if w * kv.torque_peak_nm <= kv.power_max_w:
        return kv.torque_peak_nm
    return kv.power_max_w / w


@njit(cache=_CACHE)
def motor_loss_w(torque, omega, kv):
    """Motor + inverter loss: copper (T^2), iron (|w|), eddy/windage (w^2), standby."""
    w = abs(omega)
    return kv.loss_t2 * torque * torque + kv.loss_w1 * w + kv.loss_w2 * w * w + kv.loss_0


@njit(cache=_CACHE)
def battery_power_limits_w(ocv_v, i_discharge_max_a, i_charge_max_a, kv):
    """(discharge, charge) limits of the terminal power, W (both >= 0), at pack open-circuit voltage ocv_v.

    Discharging at current I the terminals give P = ocv I - R I^2: it rises up to the
    maximum-power point I = ocv / 2R (P = ocv^2 / 4R, half the OCV at the terminals). The current
    stops short of it where the terminal voltage ocv - R I reaches the cells' cut-off
    (``battery_voltage_min_v``) or at i_discharge_max_a (the charge left, see `soc_current_limits_a`);
    the pack's rating caps the power. Charging at I the terminals take ocv I + R I^2, up to
    i_charge_max_a (the room left below 100 %), the current at which the terminal voltage
    ocv + R I reaches the charge limit (``battery_voltage_max_v``: a full pack takes little
    regeneration, the battery management's constant-voltage end of charge) and the rating.
    """
    r = kv.battery_resistance_ohm
    i_dis = min(i_discharge_max_a, 0.5 * ocv_v / r, max(ocv_v - kv.battery_voltage_min_v, 0.0) / r)
    p_dis = min(kv.discharge_power_max_w, i_dis * (ocv_v - r * i_dis))
    i_chg = min(i_charge_max_a, max(kv.battery_voltage_max_v - ocv_v, 0.0) / r)
    p_chg = min(kv.charge_power_max_w, i_chg * (ocv_v + r * i_chg))
    return p_dis, p_chg


@njit(cache=_CACHE)
def soc_charge_limit_w(soc, charge_soc, charge_w):
    """The battery management's charge power limit at the state of charge soc (fraction), W: its
    table (``battery_charge_soc_pct``, ``battery_charge_power_soc_w``; the end values beyond the
    knots), none (inf) without one."""
    if charge_soc.shape[0] == 0:
        return np.inf
    return np.interp(soc, charge_soc, charge_w)


@njit(cache=_CACHE)
def soc_current_limits_a(soc, h, kv):
    """(discharge, charge) currents that take the state of charge (fraction) to 0 and to 1 in a step h, A."""
    return max(soc, 0.0) * kv.battery_capacity_as / h, max(1.0 - soc, 0.0) * kv.battery_capacity_as / h


@njit(cache=_CACHE)
def nominal_power_limits_w(kv):
    """The power limits at the nominal OCV and no state of charge (a replay, the top speed), W."""
    return battery_power_limits_w(kv.battery_ocv_nominal_v, np.inf, np.inf, kv)


@njit(cache=_CACHE)
def battery_torque_limits(omega, p_dis, p_chg, kv):
    """Motor torque range (t_min <= 0 <= t_max) keeping the terminal power within -p_chg..p_dis (W).

    Terminal power P = T w + loss(T, w) + aux is quadratic in T; the roots are taken in the
    cancellation-free form 2c / (-b -+ sqrt(b^2 - 4ac)).
    """
    w = max(omega, 0.0)
    a = kv.loss_t2
    base = kv.loss_w1 * w + kv.loss_w2 * w * w + kv.loss_0 + kv.aux_power_w
    c_dis = base - p_dis  # a T^2 + w T + c_dis <= 0
    if c_dis >= 0.0:  # the battery cannot even cover the speed losses and the auxiliaries: no drive
        t_max = 0.0
    else:
        disc = w * w - 4.0 * a * c_dis
        den = w + math.sqrt(max(disc, 0.0))
        t_max = -2.0 * c_dis / den if den > 0.0 else np.inf
        t_max = max(t_max, 0.0)
    c_chg = base + p_chg  # a T^2 + w T + c_chg >= 0, T <= 0
    disc = w * w - 4.0 * a * c_chg
    if disc < 0.0:
        t_min = -np.inf
    else:
        den = w + math.sqrt(disc)
        t_min = -2.0 * c_chg / den if den > 0.0 else -np.inf
    return t_min, t_max


@njit(cache=_CACHE)
def battery_current_a(power_w, ocv_v, resistance_ohm):
    """Current for a terminal power: ocv I - R I^2 = P (capped at the maximum-power point)."""
    disc = ocv_v * ocv_v - 4.0 * resistance_ohm * power_w
    return 2.0 * power_w / (ocv_v + math.sqrt(max(disc, 0.0)))


@njit(cache=_CACHE)
def pack_ocv_v(soc, ocv_soc, ocv_cell_v, kv):
    """Pack open-circuit voltage at the state of charge soc (fraction), V."""
    return kv.battery_cells_series * np.interp(soc, ocv_soc, ocv_cell_v)


@njit(cache=_CACHE)
def tyre_slip(fx, fz, mu, kv):
    """Longitudinal slip for a tyre force: inverse of Fx = mu Fz sin(C atan(B slip)).

    mu is the peak friction of this tyre on this road (D = mu Fz); the slip stiffness B C D stays
    that of the tyre (Pacejka's friction scaling acts on D), so B = K / (C mu): on a slippery road
    the same small force needs the same small slip, and the peak comes at a smaller slip.
    """
    if fz <= 1.0:
        return 0.0
    ratio = clip(fx / (mu * fz), -0.999, 0.999)
    return math.tan(math.asin(ratio) / kv.tyre_c) / (kv.tyre_slip_stiffness / (kv.tyre_c * mu))


@njit(cache=_CACHE)
def wheel_force_n(torque, kv):
    """Drive force at the tyres for a motor torque (gear losses against the power flow)."""
    if torque >= 0.0:
        return torque * kv.gear_ratio * kv.gear_efficiency / kv.wheel_radius_m
    return torque * kv.gear_ratio / (kv.gear_efficiency * kv.wheel_radius_m)


@njit(cache=_CACHE)
def motor_torque_for_force(force, kv):
    """Inverse of ``wheel_force_n``."""
    if force >= 0.0:
        return force * kv.wheel_radius_m / (kv.gear_ratio * kv.gear_efficiency)
    return force * kv.wheel_radius_m * kv.gear_efficiency / kv.gear_ratio


@njit(cache=_CACHE)
def aero_drag_n(v, kv):
    """Aerodynamic drag 1/2 rho c_d A v^2 on a car moving forward at v."""
    return kv.aero_n_per_mps2 * v * v


@njit(cache=_CACHE)
def rolling_resistance_n(cos_t, kv):
    """Rolling resistance m g C_rr cos(theta) (independent of speed in this model)."""
    return kv.mass_kg * kv.gravity_mps2 * kv.rolling_resist_coef * cos_t


@njit(cache=_CACHE)
def grade_force_n(sin_t, kv):
    """Downhill component of the weight, m g sin(theta) (positive uphill)."""
    return kv.mass_kg * kv.gravity_mps2 * sin_t


@njit(cache=_CACHE)
def road_load_n(v, sin_t, cos_t, kv):
    """Aerodynamic drag + rolling resistance + grade force on a car moving forward at v."""
    return kv.aero_n_per_mps2 * v * v + kv.mass_kg * kv.gravity_mps2 * (kv.rolling_resist_coef * cos_t + sin_t)


@njit(cache=_CACHE)
def driven_axle_load_n(a, sin_t, cos_t, kv):
    """Normal load on the driven axle with load transfer from acceleration and grade."""
    m = kv.mass_kg
    static = m * kv.gravity_mps2 * cos_t * kv.driven_static_share
    transfer = kv.transfer_sign * m * (a + kv.gravity_mps2 * sin_t) * kv.cg_height_m / kv.wheelbase_m
    return max(static + transfer, 0.1 * m * kv.gravity_mps2)


@njit(cache=_CACHE)
def axle_loads_n(a, sin_t, cos_t, kv):
    """(front, rear) axle normal loads with the load transfer of the driven axle's model, N."""
    driven = driven_axle_load_n(a, sin_t, cos_t, kv)
    other = kv.mass_kg * kv.gravity_mps2 * cos_t - driven
    return (driven, other) if kv.driven_front else (other, driven)


@njit(cache=_CACHE)
def motor_speed_radps(v, slip, kv):
    """Motor speed from vehicle speed and driven-tyre slip (zero at standstill)."""
    if v <= 0.0:
        return 0.0
    wheel = v + slip * math.sqrt(v * v + SLIP_SPEED_EPS_MPS * SLIP_SPEED_EPS_MPS)
    return kv.gear_ratio * max(wheel, 0.0) / kv.wheel_radius_m


# ---- VCU ---------------------------------------------------------------------------------------


@njit(cache=_CACHE)
def knot_index(knots, x):
    """(i, f): knots[i] <= x <= knots[i + 1] with x = knots[i] + f (knots[i + 1] - knots[i]), x clipped."""
    n = knots.shape[0]
    if x <= knots[0]:
        return 0, 0.0
    if x >= knots[n - 1]:
        return n - 2, 1.0
    i = 0
    while knots[i + 1] < x:
        i += 1
    return i, (x - knots[i]) / (knots[i + 1] - knots[i])


@njit(cache=_CACHE)
def map_table_nm(km, t, u, v):
    """A table `t` on the measured pedal map's knots: bilinear in pedal (fraction) and speed (m/s),
    held beyond its edges."""
    i, fi = knot_index(km.pedal, u)
    k, fk = knot_index(km.speed_mps, v)
    return ((1.0 - fi) * ((1.0 - fk) * t[i, k] + fk * t[i, k + 1])
            + fi * ((1.0 - fk) * t[i + 1, k] + fk * t[i + 1, k + 1]))


@njit(cache=_CACHE)
def map_torque_nm(km, u, v):
    """The measured pedal map's torque at pedal `u` (fraction) and speed `v` (m/s)."""
    return map_table_nm(km, km.torque_nm, u, v)


@njit(cache=_CACHE, inline="always")
def map_slow_nm(km, part, pedal_pct, omega, kv):
    """Slow part `part` of the map's torque at pedal (%) and motor speed (rad/s); 0 for a part the
    map does not have."""
    if part >= km.slow_nm.shape[0]:
        return 0.0
    return map_table_nm(km, km.slow_nm[part], clip(pedal_pct * 0.01, 0.0, 1.0),
                        max(omega, 0.0) * kv.wheel_radius_m / kv.gear_ratio)


@njit(cache=_CACHE, inline="always")
def slow_part_step(km, part, now_nm, state_nm, alpha_map_slow):
    """One step of slow part `part`'s path towards its value now (gain per step
    `alpha_map_slow[part]`, KStep): (new state, new state - now: what the path still lacks); the
    state unchanged for a part the map does not have."""
    if part >= km.slow_nm.shape[0]:
        return state_nm, 0.0
    new = flush(state_nm + alpha_map_slow[part] * (now_nm - state_nm))
    return new, new - now_nm


@njit(cache=_CACHE, inline="always")
def pedal_request_nm(pedal_pct, omega, kv, km, regen):
    """Steady-state VCU pedal map: torque request for pedal (%) and motor speed (rad/s).

    A car with a measured map (``vcu_map_*``) requests the map's torque (its lift-off regeneration
    included, whatever ``regen``), capped by the envelope. Otherwise the share of the available
    envelope is pedal^gamma with gamma moving with the speed (as estimated from omega); creep
    torque at low speed; with regen, lift-off regen below the coast pedal position. Monotonic
    non-decreasing in the pedal.
    """
    u = clip(pedal_pct * 0.01, 0.0, 1.0)
    v = max(omega, 0.0) * kv.wheel_radius_m / kv.gear_ratio
    env = envelope_nm(omega, kv)
    if km.pedal.shape[0] > 0:
        return min(map_torque_nm(km, u, v), env)
    x = min(v / kv.pedal_exp_speed_mps, 1.0)
    gamma = kv.pedal_exp_low + (kv.pedal_exp_high - kv.pedal_exp_low) * x
    creep = min(kv.creep_torque_nm * max(0.0, 1.0 - v / kv.creep_fade_speed_mps), env)
    if regen:
        u0 = kv.regen_coast_pedal
        if u < u0:
            fade = clip((v - kv.creep_fade_speed_mps) / (kv.regen_fade_speed_mps - kv.creep_fade_speed_mps), 0.0, 1.0)
            request = -min(kv.liftoff_regen_torque_nm, env) * fade * (1.0 - u / u0)
        else:
            request = ((u - u0) / (1.0 - u0)) ** gamma * env
    else:
        u0 = kv.pedal_deadband
        share = (u - u0) / (1.0 - u0) if u > u0 else 0.0
        request = share**gamma * env
    # creep only ever raises the request (below the creep fade speed, where regen has faded out)
    return max(request, creep) if creep > 0.0 else request


@njit(cache=_CACHE)
def pedal_for_torque(torque, omega, kv, km, regen):
    """Smallest pedal (%) whose steady-state request reaches ``torque`` (bisection)."""
    if torque <= pedal_request_nm(0.0, omega, kv, km, regen):
        return 0.0
    if torque >= pedal_request_nm(100.0, omega, kv, km, regen):
        return 100.0
    lo = 0.0
    hi = 100.0
    for _ in range(18):
        mid = 0.5 * (lo + hi)
        if pedal_request_nm(mid, omega, kv, km, regen) < torque:
            lo = mid
        else:
            hi = mid
    return hi


@njit(cache=_CACHE)
def rate_limit(target, current, h, kv):
    """Torque gradient limits: tip-in when |T| rises, tip-out when it falls, slow in the lash band."""
    d = target - current
    rising = d > 0.0 if current >= 0.0 else d < 0.0
    rate = kv.tip_in_rate_nm_per_s if rising else kv.tip_out_rate_nm_per_s
    if abs(current) < kv.lash_torque_nm:
        rate = min(rate, kv.lash_rate_nm_per_s)
    return current + clip(d, -rate * h, rate * h)


@njit(cache=_CACHE)
def limiter_cap_nm(v, kv):
    """Top-speed limiter: torque cap falling linearly to zero at the limiter speed."""
    return max(kv.limiter_gain_nm_per_mps * (kv.limiter_speed_mps - v), 0.0)


@njit(cache=_CACHE)
def regen_fade(v, kv):
    return clip((v - kv.creep_fade_speed_mps) / (kv.regen_fade_speed_mps - kv.creep_fade_speed_mps), 0.0, 1.0)


# ---- lookups -------------------------------------------------------------------------------------


@njit(cache=_CACHE)
def sample_uniform(arr, t, dt):
    """Linear interpolation of an evenly sampled signal at time t (from its first sample)."""
    x = t / dt
    n = arr.shape[0]
    if x <= 0.0:
        return arr[0]
    if x >= n - 1:
        return arr[n - 1]
    i = int(x)
    f = x - i
    return arr[i] + f * (arr[i + 1] - arr[i])


@njit(cache=_CACHE)
def route_index(route_s, s, i):
    """Advance the segment index i so that route_s[i] <= s < route_s[i + 1] (s only grows)."""
    n = route_s.shape[0]
    while i < n - 2 and route_s[i + 1] <= s:
        i += 1
    return i


@njit(cache=_CACHE)
def route_value(route_s, values, s, i):
    if s <= route_s[0]:
        return values[0]
    if s >= route_s[route_s.shape[0] - 1]:
        return values[values.shape[0] - 1]
    f = (s - route_s[i]) / (route_s[i + 1] - route_s[i])
    return values[i] + f * (values[i + 1] - values[i])


# ---- steady state ------------------------------------------------------------------------------


@njit(cache=_CACHE)
def steady_full_pedal_force_n(v, kv, km):
    """Drive force at full pedal in steady state on a flat road at speed v (regen off)."""
    fz = kv.mass_kg * kv.gravity_mps2 * kv.driven_static_share
    omega = kv.gear_ratio * v / kv.wheel_radius_m
    p_dis, p_chg = nominal_power_limits_w(kv)
    force = 0.0
    for _ in range(5):  # fixed point over the slip (converges in 2-3 passes)
        torque = min(pedal_request_nm(100.0, omega, kv, km, False), limiter_cap_nm(v, kv))
        t_min, t_max = battery_torque_limits(omega, p_dis, p_chg, kv)
        torque = min(torque, envelope_nm(omega, kv), t_max)
        force = wheel_force_n(torque, kv)
        omega = motor_speed_radps(v, tyre_slip(force, fz, kv.tyre_friction_coef, kv), kv)
    return force


@njit(cache=_CACHE)
def top_speed(kv, km):
    """Highest steady speed on a flat road at full pedal (power balance, limiter, max speed)."""
    step = 0.25
    v = step
    f_lo = steady_full_pedal_force_n(v, kv, km) - road_load_n(v, 0.0, 1.0, kv)
    if f_lo <= 0.0:
        return 0.0
    while v < 250.0:
        f_hi = steady_full_pedal_force_n(v + step, kv, km) - road_load_n(v + step, 0.0, 1.0, kv)
        if f_hi <= 0.0:
            lo = v
            hi = v + step
            for _ in range(50):
                mid = 0.5 * (lo + hi)
                if steady_full_pedal_force_n(mid, kv, km) - road_load_n(mid, 0.0, 1.0, kv) > 0.0:
                    lo = mid
                else:
                    hi = mid
            return 0.5 * (lo + hi)
        v += step
    return v


# ---- vectorised helpers for the public API -----------------------------------------------------


@njit(cache=_CACHE)
def envelope_array(omega, kv):
    out = np.empty(omega.shape[0])
    for i in range(omega.shape[0]):
        out[i] = envelope_nm(omega[i], kv)
    return out


@njit(cache=_CACHE)
def pedal_request_array(pedal, omega, kv, km, regen):
    out = np.empty(pedal.shape[0])
    for i in range(pedal.shape[0]):
        out[i] = pedal_request_nm(pedal[i], omega[i], kv, km, regen)
    return out


@njit(cache=_CACHE)
def motor_loss_array(torque, omega, kv):
    out = np.empty(torque.shape[0])
    for i in range(torque.shape[0]):
        out[i] = motor_loss_w(torque[i], omega[i], kv)
    return out

@njit(cache=_CACHE)
def grade_sin_cos(grade_pct):
    theta = math.atan(grade_pct * 0.01)
    return math.sin(theta), math.cos(theta)


@njit(cache=_CACHE)
def road_load_array(v, grade, kv):
    out = np.empty(v.shape[0])
    for i in range(v.shape[0]):
        sin_t, cos_t = grade_sin_cos(grade[i])
        out[i] = road_load_n(v[i], sin_t, cos_t, kv)
    return out


@njit(cache=_CACHE)
def aero_drag_array(v, kv):
    out = np.empty(v.shape[0])
    for i in range(v.shape[0]):
        out[i] = aero_drag_n(v[i], kv)
    return out


@njit(cache=_CACHE)
def rolling_resistance_array(grade, kv):
    out = np.empty(grade.shape[0])
    for i in range(grade.shape[0]):
        out[i] = rolling_resistance_n(grade_sin_cos(grade[i])[1], kv)
    return out


@njit(cache=_CACHE)
def grade_force_array(grade, kv):
    out = np.empty(grade.shape[0])
    for i in range(grade.shape[0]):
        out[i] = grade_force_n(grade_sin_cos(grade[i])[0], kv)
    return out


@njit(cache=_CACHE)
def wheel_force_array(torque, kv):
    out = np.empty(torque.shape[0])
    for i in range(torque.shape[0]):
        out[i] = wheel_force_n(torque[i], kv)
    return out


@njit(cache=_CACHE)
def battery_state_limits_w(soc, ocv_v, charge_soc, charge_w, kv):
    """The power limits at a state of charge (fraction) over no particular step: none out of an
    empty battery, none into a full one, the charge within the management's limit at that charge, W."""
    p_dis, p_chg = battery_power_limits_w(ocv_v, np.inf if soc > 0.0 else 0.0, np.inf if soc < 1.0 else 0.0, kv)
    return p_dis, min(p_chg, soc_charge_limit_w(soc, charge_soc, charge_w))


@njit(cache=_CACHE)
def battery_state_array(soc, omega, power, ocv_soc, ocv_cell_v, charge_soc, charge_w, kv):
    """Per sample (soc a fraction, omega rad/s, terminal power W): the discharge and charge power
    limits (W), the torque range they leave (Nm), the pack's OCV and its terminal voltage (V);
    shape (6, n)."""
    out = np.empty((6, soc.shape[0]))
    for i in range(soc.shape[0]):
        ocv = pack_ocv_v(soc[i], ocv_soc, ocv_cell_v, kv)
        p_dis, p_chg = battery_state_limits_w(soc[i], ocv, charge_soc, charge_w, kv)
        t_min, t_max = battery_torque_limits(omega[i], p_dis, p_chg, kv)
        v_term = ocv - kv.battery_resistance_ohm * battery_current_a(power[i], ocv, kv.battery_resistance_ohm)
        out[0, i], out[1, i], out[2, i], out[3, i], out[4, i], out[5, i] = p_dis, p_chg, t_min, t_max, ocv, v_term
    return out


# ---- the simulation: records -------------------------------------------------------------------
# A run is described by records, never by long lists of numbers: the parameters (KVehicle,
# KDriver), how the run is driven (KRun), its input signals (KTrace), the road (KRoute) and the
# cell table (KCellTable). Each internal step passes small state records (CarState, DriverState,
# VcuState) through one function per stage; numba compiles the stages into the loop of
# ``run_steps``, keeping each expression as written, so the results do not depend on the split.


class KRun(NamedTuple):
    """How a run is driven."""

    regen: bool  # regenerative braking (lift-off and brake-pedal regen with blending)
    closed_loop: bool  # True: the driver tracks the target; False: the pedal traces drive the car
    sample_time_s: float  # spacing of the input and output samples, s
    n_sub: int  # internal steps per sample
    initial_speed_mps: float
    initial_soc: float  # fraction


class KTrace(NamedTuple):
    """Input signals at the sample times, float arrays of shape (n_samples,)."""

    v_target_mps: np.ndarray  # closed loop
    pedal_pct: np.ndarray  # open loop
    brake_pct: np.ndarray  # open loop
    speed_limit_mps: np.ndarray  # closed loop; NaN: no posted limit


class KRoute(NamedTuple):
    """Route profile over travelled distance, float arrays of shape (n_points,).

    grade and elevation are interpolated between the points; the road friction is a step: each
    value holds from its point to the next (a surface changes at a point, it does not blend).
    """

    distance_m: np.ndarray
    grade_pct: np.ndarray
    elevation_m: np.ndarray
    friction: np.ndarray


class KCellTable(NamedTuple):
    """Cell open-circuit voltage over state of charge, float arrays of shape (n_ocv,), and the
    battery management's charge power limit over state of charge (shape (n_charge,), maybe 0)."""

    soc: np.ndarray  # fraction
    cell_v: np.ndarray
    charge_soc: np.ndarray  # fraction
    charge_w: np.ndarray


class KStep(NamedTuple):
    """Constants of the internal step, derived once per call."""

    h: float  # internal step, s
    k_inertia: float  # driven rotating inertia over r^2, kg
    alpha_motor: float  # first-order gain of the motor response per step
    alpha_aj: float  # gain of each anti-jerk filter stage per step
    alpha_slow: float  # gain of the slow path per step
    alpha_speed: float  # gain of the map's speed signal per step (1: none)
    alpha_map_slow: np.ndarray  # gain per step of each of the map's slow parts' paths (KMap.slow_s)


class Road(NamedTuple):
    """The road at the car's position (grade at the centre of gravity, friction under each axle)."""

    grade_pct: float
    sin_t: float
    cos_t: float
    mu_front: float  # peak tyre-road friction under the front axle (road friction x the tyre's)
    mu_rear: float
    mu_driven: float


class CarState(NamedTuple):
    """Vehicle state at the start of a step."""

    v_mps: float
    s_m: float
    soc: float  # fraction
    a_prev_mps2: float  # acceleration of the last step
    omega_radps: float
    torque_nm: float  # motor torque of the last step
    slip: float  # driven-axle slip behind omega_radps, fraction


class DriverState(NamedTuple):
    mode: int  # MODE_*
    pedal_pct: float
    brake_pct: float
    gap_m: float  # distance behind the target
    off_s: float  # how long the foot has been off the accelerator by choice, s (< 0: LIFT_ARMED or LIFT_SPENT)


class VcuState(NamedTuple):
    t_rl_nm: float  # rate-limited torque request
    aj1_nm: float  # anti-jerk filter states
    aj2_nm: float
    slow_nm: float  # the slow path's state: the drive part of the demand (>= 0)
    slow_regen_nm: float  # and the regenerative part (<= 0)
    omega_map_radps: float  # the motor speed the pedal map reads (lagged by speed_time_constant_s)
    slow_map_nm: float  # the slow paths of the map's slow parts (KMap.slow_nm), Nm, one per part
    slow_map2_nm: float
    slow_map3_nm: float
    slow_map4_nm: float


class TargetView(NamedTuple):
    """What the driver reads off the target trace at time t."""

    now_mps: float
    seen_mps: float  # reaction_delay_s ago
    preview_mps: float  # preview_s ahead
    accel_ff_mps2: float  # slope over the preview window
    limit_mps: float  # posted limit, NaN: none


class Resistance(NamedTuple):
    """Forces against the motion in one step, N."""

    aero_n: float
    grade_n: float
    roll_n: float
    fric_n: float  # friction brakes
    fric_driven_n: float  # their part on the driven axle
    total_n: float


class Powers(NamedTuple):
    mech_w: float
    loss_w: float
    terminal_w: float  # what the battery gave at its terminals (negative: took)
    ocv_v: float
    current_a: float
    unsupplied_w: float  # the demand beyond terminal_w (only where the battery's limits bind)
    soc_after: float  # state of charge at the end of the step, fraction


# The state between calls is a float vector, so that a trace can be driven as it grows
# (DriveStream keeps it); ``load_state``/``store_state`` turn it into the records and back.
ST_V = 0  # speed, m/s
ST_S = 1  # travelled distance, m
ST_SOC = 2  # state of charge, fraction
ST_A_PREV = 3  # acceleration of the last step, m/s2
ST_RI = 4  # route segment index
ST_OMEGA = 5  # motor speed, rad/s
ST_MODE = 6  # MODE_*
ST_PEDAL = 7  # %
ST_BRAKE = 8  # %
ST_T_RL = 9  # rate-limited torque request, Nm
ST_AJ1 = 10  # anti-jerk filter states, Nm
ST_AJ2 = 11
ST_TORQUE = 12  # motor torque, Nm
ST_GAP = 13  # distance behind the target, m
ST_J = 14  # the next internal step
ST_RI_FRONT = 15  # route segment index of the front axle (friction lookup)
ST_RI_REAR = 16  # and of the rear axle
ST_SLIP = 17  # driven-axle slip, fraction
ST_SLOW = 18  # the VCU's slow path, Nm
ST_OMEGA_MAP = 19  # the motor speed the VCU's pedal map reads, rad/s
ST_SLOW_REGEN = 20  # the VCU's slow path, regenerative part, Nm
ST_OFF = 21  # the driver's lift-off: DriverState.off_s
ST_SLOW_MAP = 22  # the slow paths of the map's slow parts, Nm (MAX_SLOW_PARTS entries)
ST_DELAY = ST_SLOW_MAP + MAX_SLOW_PARTS  # the driver's perception delay line starts here, then the VCU's pedal delay line
N_STATE_FIXED = ST_DELAY


@njit(cache=_CACHE)
def delay_steps(kd, cfg):
    """Length of the driver's perception delay line, internal steps."""
    return int(round(kd.reaction_delay_s / (cfg.sample_time_s / cfg.n_sub))) + 1


@njit(cache=_CACHE)
def vcu_delay_steps(kv, cfg):
    """Length of the VCU's pedal delay line, internal steps."""
    return int(round(kv.vcu_delay_s / (cfg.sample_time_s / cfg.n_sub))) + 1


@njit(cache=_CACHE)
def state_size(kv, kd, cfg):
    """Entries of a run's state vector: the fixed ones, then the two delay lines."""
    return N_STATE_FIXED + delay_steps(kd, cfg) + vcu_delay_steps(kv, cfg)


@njit(cache=_CACHE, inline="always")
def load_state(state):
    """(car, driver, vcu, route segment indexes (centre, front axle, rear axle), next step)."""
    car = CarState(state[ST_V], state[ST_S], state[ST_SOC], state[ST_A_PREV], state[ST_OMEGA], state[ST_TORQUE],
                   state[ST_SLIP])
    drv = DriverState(int(state[ST_MODE]), state[ST_PEDAL], state[ST_BRAKE], state[ST_GAP], state[ST_OFF])
    vcu = VcuState(state[ST_T_RL], state[ST_AJ1], state[ST_AJ2], state[ST_SLOW], state[ST_SLOW_REGEN],
                   state[ST_OMEGA_MAP], state[ST_SLOW_MAP], state[ST_SLOW_MAP + 1], state[ST_SLOW_MAP + 2],
                   state[ST_SLOW_MAP + 3])
    return car, drv, vcu, (int(state[ST_RI]), int(state[ST_RI_FRONT]), int(state[ST_RI_REAR])), int(state[ST_J])


@njit(cache=_CACHE, inline="always")
def store_state(state, car, drv, vcu, ris, j):
    ri, ri_front, ri_rear = ris
    state[ST_RI_FRONT] = ri_front
    state[ST_RI_REAR] = ri_rear
    state[ST_SLIP] = car.slip
    state[ST_V] = car.v_mps
    state[ST_S] = car.s_m
    state[ST_SOC] = car.soc
    state[ST_A_PREV] = car.a_prev_mps2
    state[ST_RI] = ri
    state[ST_OMEGA] = car.omega_radps
    state[ST_MODE] = drv.mode
    state[ST_PEDAL] = drv.pedal_pct
    state[ST_BRAKE] = drv.brake_pct
    state[ST_T_RL] = vcu.t_rl_nm
    state[ST_AJ1] = vcu.aj1_nm
    state[ST_AJ2] = vcu.aj2_nm
    state[ST_SLOW] = vcu.slow_nm
    state[ST_SLOW_REGEN] = vcu.slow_regen_nm
    state[ST_OMEGA_MAP] = vcu.omega_map_radps
    state[ST_SLOW_MAP] = vcu.slow_map_nm
    state[ST_SLOW_MAP + 1] = vcu.slow_map2_nm
    state[ST_SLOW_MAP + 2] = vcu.slow_map3_nm
    state[ST_SLOW_MAP + 3] = vcu.slow_map4_nm
    state[ST_TORQUE] = car.torque_nm
    state[ST_GAP] = drv.gap_m
    state[ST_OFF] = drv.off_s
    state[ST_J] = j


@njit(cache=_CACHE)
def step_constants(kv, km, cfg):
    h = cfg.sample_time_s / cfg.n_sub
    r = kv.wheel_radius_m
    k_inertia = kv.driven_inertia_kg_m2 / (r * r)
    alpha_motor = 1.0 - math.exp(-h / kv.motor_time_constant_s)
    if kv.antijerk_time_constant_s > 0.0:
        alpha_aj = 1.0 - math.exp(-h / kv.antijerk_time_constant_s)
    else:
        alpha_aj = 1.0
    alpha_slow = 1.0 - math.exp(-h / kv.slow_time_constant_s)
    alpha_speed = 1.0 - math.exp(-h / kv.speed_time_constant_s) if kv.speed_time_constant_s > 0.0 else 1.0
    alpha_map_slow = np.empty(km.slow_s.shape[0])
    for i in range(km.slow_s.shape[0]):
        alpha_map_slow[i] = 1.0 - math.exp(-h / km.slow_s[i])
    return KStep(h, k_inertia, alpha_motor, alpha_aj, alpha_slow, alpha_speed, alpha_map_slow)


@njit(cache=_CACHE, inline="always")
def step_value(route_s, values, s, i):
    """The step profile's value at s in segment i (route_s[i] <= s < route_s[i + 1])."""
    n = route_s.shape[0]
    if s < route_s[0]:
        return values[0]
    if s >= route_s[n - 1]:
        return values[n - 1]
    return values[i]


@njit(cache=_CACHE, inline="always")
def road_at(kv, route_s, route_grade, route_friction, s, ris):
    """The road at distance s: grade (and its sine and cosine) at s, friction under each axle.

    ris: segment indexes of s and of the axles (see `axle_indexes`)."""
    ri, ri_front, ri_rear = ris
    grade = route_value(route_s, route_grade, s, ri)
    theta = math.atan(grade * 0.01)
    mu_front = kv.tyre_friction_coef * step_value(route_s, route_friction, s + kv.cg_to_front_m, ri_front)
    mu_rear = kv.tyre_friction_coef * step_value(route_s, route_friction, s - kv.cg_to_rear_m, ri_rear)
    return Road(grade, math.sin(theta), math.cos(theta), mu_front, mu_rear,
                mu_front if kv.driven_front else mu_rear)


@njit(cache=_CACHE, inline="always")
def axle_indexes(kv, route_s, s, ris):
    """Advance the segment indexes of s and of the axles (s - cg_to_rear .. s + cg_to_front)."""
    ri, ri_front, ri_rear = ris
    return (route_index(route_s, s, ri), route_index(route_s, s + kv.cg_to_front_m, ri_front),
            route_index(route_s, s - kv.cg_to_rear_m, ri_rear))


# ---- stage: driver -----------------------------------------------------------------------------


@njit(cache=_CACHE, inline="always")
def delayed(delay_line, j, x):
    """x from (len(delay_line) - 1) steps before step j (the driver's perceived speed, the VCU's
    pedal): x is written at step j, the oldest value read."""
    n = delay_line.shape[0]
    delay_line[j % n] = x
    return delay_line[(j + 1) % n]


@njit(cache=_CACHE, inline="always")
def target_view(kd, dt_out, v_target, speed_limit, t):
    """The target trace (m/s) and the posted limits at the sample times as the driver sees them at t."""
    half_window = 0.5 * kd.preview_window_s
    now = sample_uniform(v_target, t, dt_out)
    seen = sample_uniform(v_target, t - kd.reaction_delay_s, dt_out)
    t_prev = t + kd.preview_s
    preview = sample_uniform(v_target, t_prev, dt_out)
    a_ff = (sample_uniform(v_target, t_prev + half_window, dt_out)
            - sample_uniform(v_target, t_prev - half_window, dt_out)) / kd.preview_window_s
    k_lim = min(int(t / dt_out + 1e-9), v_target.shape[0] - 1)
    return TargetView(now, seen, preview, a_ff, speed_limit[k_lim])


@njit(cache=_CACHE, inline="always")
def reference_speed(kd, view, gap):
    """Speed the driver aims at: the perceived target, raised to catch up, within the limit."""
    v_ref = view.seen_mps
    if view.seen_mps > kd.stop_speed_mps:
        v_ref += clip(kd.gap_gain_per_s * gap, -kd.catch_up_speed_max_mps, kd.catch_up_speed_max_mps)
    limit = view.limit_mps
    if limit == limit:  # not NaN: catching up never exceeds the posted limit
        v_ref = min(v_ref, max(view.seen_mps, limit))
    return max(v_ref, 0.0)


@njit(cache=_CACHE, inline="always")
def driver_mode(kd, mode, view, v_seen, d_force, meq):
    """Hold at standstill, and the hysteresis between accelerator and brake (d_force in N)."""
    if mode == MODE_HOLD:
        if view.preview_mps > kd.start_speed_mps:
            mode = MODE_ACCEL
    elif (v_seen <= kd.stop_speed_mps and view.seen_mps <= kd.stop_speed_mps
          and view.preview_mps <= kd.stop_speed_mps):
        mode = MODE_HOLD
    if mode == MODE_ACCEL and d_force < -kd.brake_threshold_mps2 * meq:
        mode = MODE_BRAKE
    elif mode == MODE_BRAKE and d_force > kd.accel_threshold_mps2 * meq:
        mode = MODE_ACCEL
    return mode


@njit(cache=_CACHE, inline="always")
def pedal_commands(kv, km, kd, regen, mode, force_req, d_force, omega):
    """(accelerator, brake) the driver aims at, %: inverse pedal map or brake share."""
    if mode == MODE_HOLD:
        return 0.0, kd.hold_brake_pct
    if mode == MODE_BRAKE:
        return 0.0, clip(-d_force / (kv.mass_kg * kv.brake_decel_max_mps2) * 100.0, 0.0, 100.0)
    pedal_cmd = 0.0
    if d_force > 0.0:
        pedal_cmd = pedal_for_torque(motor_torque_for_force(force_req, kv), omega, kv, km, regen)
    return pedal_cmd, 0.0


LIFT_ARMED = -1.0  # DriverState.off_s: not lifted, a wish for regeneration lifts the foot
LIFT_SPENT = -2.0  # not lifted, the last lift-off's wish has not ended yet


@njit(cache=_CACHE, inline="always")
def move_feet(kd, h, drv, pedal_cmd, brake_cmd, lift_wanted):
    """(accelerator, brake, lift-off time) after one step of the pedal rates, one foot at a time
    (%, %, s; see ``DriverParams.pedal_liftoff_regen_nm``)."""
    pedal = drv.pedal_pct
    brake = drv.brake_pct
    # one foot: a pedal is only pressed once the other one is fully released
    if pedal_cmd > 0.0 and brake > 0.0:
        pedal_cmd = 0.0
    if brake_cmd > 0.0 and pedal > 0.0:
        brake_cmd = 0.0
    band = kd.pedal_hold_band_pct
    off = LIFT_ARMED
    lifting = False
    if kd.pedal_liftoff_min_s > 0.0:
        # a wish for regeneration takes the foot off the accelerator for pedal_liftoff_min_s, then
        # it goes back to its aim; the next lift-off waits for the wish to end first
        if drv.off_s >= 0.0:
            off = drv.off_s + h
            lifting = off < kd.pedal_liftoff_min_s and brake_cmd == 0.0
            if not lifting:
                off = LIFT_SPENT
        elif drv.off_s == LIFT_SPENT:
            off = LIFT_SPENT if lift_wanted else LIFT_ARMED
        elif lift_wanted and pedal > 0.0 and brake_cmd == 0.0:
            off = 0.0
            lifting = True
    if lifting:
        pedal_cmd = 0.0
    elif band > 0.0 and pedal > 0.0 and brake_cmd == 0.0 and pedal_cmd < 100.0:
        # the foot on the pedal holds while its aim is near (coasting is an aim of 0 too); the
        # brake and the full-pedal stop are no aim to hold at
        near = clip(pedal, pedal_cmd - band, pedal_cmd + band)
        if kd.pedal_creep_time_s > 0.0:
            near += (pedal_cmd - near) * min(1.0, h / kd.pedal_creep_time_s)
        pedal_cmd = 0.0 if pedal_cmd <= 0.0 and near <= 0.5 * band else near  # resting that lightly: off
    pedal += clip(pedal_cmd - pedal, -kd.pedal_rate_down_pct_per_s * h, kd.pedal_rate_up_pct_per_s * h)
    brake += clip(brake_cmd - brake, -kd.brake_rate_down_pct_per_s * h, kd.brake_rate_up_pct_per_s * h)
    return pedal, brake, off


@njit(cache=_CACHE, inline="always")
def driver_step(kv, km, kd, regen, step, view, v_seen, omega, road, drv):
    """The driver's pedals after one step, from what it sees (new DriverState)."""
    gap = 0.0 if view.now_mps <= kd.stop_speed_mps else drv.gap_m
    meq = kv.mass_equivalent_kg
    v_ref = reference_speed(kd, view, gap)
    a_des = clip(view.accel_ff_mps2 + kd.speed_gain_per_s * (v_ref - v_seen), -kd.decel_max_mps2, kd.accel_max_mps2)
    force_req = meq * a_des + road_load_n(v_seen, road.sin_t, road.cos_t, kv)
    torque_coast = pedal_request_nm(0.0, omega, kv, km, regen)  # at lift-off: coasting or one-pedal regen
    force_coast = wheel_force_n(torque_coast, kv)
    d_force = force_req - force_coast
    mode = driver_mode(kd, drv.mode, view, v_seen, d_force, meq)
    pedal_cmd, brake_cmd = pedal_commands(kv, km, kd, regen, mode, force_req, d_force, omega)
    lift_wanted = (kd.pedal_liftoff_min_s > 0.0 and mode == MODE_ACCEL and torque_coast < -kd.pedal_liftoff_regen_nm
                   and motor_torque_for_force(force_req, kv) < -kd.pedal_liftoff_regen_nm)
    pedal, brake, off = move_feet(kd, step.h, drv, pedal_cmd, brake_cmd, lift_wanted)
    return DriverState(mode, pedal, brake, gap, off)


@njit(cache=_CACHE, inline="always")
def pedals_from_trace(dt_out, pedal_pct, brake_pct, t, drv):
    """Open loop: the pedal traces (%, at the sample times) at time t."""
    pedal = sample_uniform(pedal_pct, t, dt_out)
    brake = sample_uniform(brake_pct, t, dt_out)
    return DriverState(drv.mode, pedal, brake, drv.gap_m, drv.off_s)


# ---- stage: VCU --------------------------------------------------------------------------------


@njit(cache=_CACHE, inline="always")
def vcu_step(kv, km, regen, step, drv, v, omega, vcu):
    """Pedal map (read at the VCU's lagged speed signal), limiter, gradient limits, anti-jerk,
    brake blending.

    Returns (new VcuState, motor torque demand in Nm, brake force demand in N).
    """
    if step.alpha_speed < 1.0:
        omega_map = flush(vcu.omega_map_radps + step.alpha_speed * (omega - vcu.omega_map_radps))
    else:
        omega_map = omega  # exactly: no lag
    request = pedal_request_nm(drv.pedal_pct, omega_map, kv, km, regen)
    s1, s2, s3, s4 = vcu.slow_map_nm, vcu.slow_map2_nm, vcu.slow_map3_nm, vcu.slow_map4_nm
    if km.slow_nm.shape[0] > 0:
        # each slow part of the map reaches the request through its own slow path (in steady state
        # they add nothing: the request is the map's)
        s1, d1 = slow_part_step(km, 0, map_slow_nm(km, 0, drv.pedal_pct, omega_map, kv), s1, step.alpha_map_slow)
        s2, d2 = slow_part_step(km, 1, map_slow_nm(km, 1, drv.pedal_pct, omega_map, kv), s2, step.alpha_map_slow)
        s3, d3 = slow_part_step(km, 2, map_slow_nm(km, 2, drv.pedal_pct, omega_map, kv), s3, step.alpha_map_slow)
        s4, d4 = slow_part_step(km, 3, map_slow_nm(km, 3, drv.pedal_pct, omega_map, kv), s4, step.alpha_map_slow)
        request += d1 + d2 + d3 + d4
    if request > 0.0:
        request = min(request, limiter_cap_nm(v, kv))
    t_rl = rate_limit(request, vcu.t_rl_nm, step.h, kv)
    aj1 = flush(vcu.aj1_nm + step.alpha_aj * (t_rl - vcu.aj1_nm))
    aj2 = flush(vcu.aj2_nm + step.alpha_aj * (aj1 - vcu.aj2_nm))
    # the slow path, apart for the drive and the regenerative part of the demand (the sum of the
    # two is the demand: with equal shares, one slow path of the whole demand)
    drive = max(aj2, 0.0)
    regen_part = aj2 - drive
    slow = flush(vcu.slow_nm + step.alpha_slow * (drive - vcu.slow_nm))
    slow_regen = flush(vcu.slow_regen_nm + step.alpha_slow * (regen_part - vcu.slow_regen_nm))
    torque_cmd = aj2 + kv.slow_share * (slow - drive) + kv.slow_share_regen * (slow_regen - regen_part)
    brake_demand_n = drv.brake_pct * 0.01 * kv.mass_kg * kv.brake_decel_max_mps2
    if regen and brake_demand_n > 0.0:
        torque_cmd -= (kv.brake_regen_share * brake_demand_n * regen_fade(v, kv)
                       * kv.wheel_radius_m * kv.gear_efficiency / kv.gear_ratio)
    return VcuState(t_rl, aj1, aj2, slow, slow_regen, omega_map, s1, s2, s3, s4), torque_cmd, brake_demand_n


# ---- stage: motor, brakes, traction control ----------------------------------------------------


@njit(cache=_CACHE, inline="always")
def limit_torque_nm(torque, omega, p_dis, p_chg, kv):
    """Torque clipped to the envelope and the battery's power limits (W, `battery_power_limits_w`)
    at motor speed omega."""
    t_min, t_max = battery_torque_limits(omega, p_dis, p_chg, kv)
    env = envelope_nm(omega, kv)
    return clip(torque, max(-env, t_min), min(env, t_max))


@njit(cache=_CACHE, inline="always")
def motor_step(kv, step, torque, torque_cmd, omega, p_dis, p_chg):
    """First-order motor response towards the demand, then the limits, Nm."""
    torque = flush(torque + step.alpha_motor * (torque_cmd - torque))
    return limit_torque_nm(torque, omega, p_dis, p_chg, kv)


@njit(cache=_CACHE, inline="always")
def battery_limits_now(kv, ocv, soc, h, charge_soc, charge_w):
    """The battery's (discharge, charge) power limits over the next step h at this SOC and OCV, W
    (the charge within the management's limit at this SOC, `soc_charge_limit_w`)."""
    i_dis, i_chg = soc_current_limits_a(soc, h, kv)
    p_dis, p_chg = battery_power_limits_w(ocv, i_dis, i_chg, kv)
    return p_dis, min(p_chg, soc_charge_limit_w(soc, charge_soc, charge_w))


@njit(cache=_CACHE, inline="always")
def friction_brake_n(kv, regen, force_drive, vcu, brake_demand_n):
    """Friction brake force: the demand less the share regen already delivers, N."""
    force_regen_brake = 0.0
    if regen and brake_demand_n > 0.0:
        force_regen_brake = clip(wheel_force_n(vcu.aj2_nm, kv) - force_drive, 0.0, brake_demand_n)
    return brake_demand_n - force_regen_brake


@njit(cache=_CACHE, inline="always")
def anti_lock_brakes(kv, force_fric, a_prev, road):
    """Friction brake force after the anti-lock brakes: (total N, its part on the driven axle N).

    The demand is split by the fixed proportioning; each axle's part is held at the slip
    controller's share of mu Fz of that axle (mu under it, Fz with the load transfer), as ABS does.
    """
    share = kv.brake_driven_share
    driven = force_fric * share
    other = force_fric - driven
    front, rear = axle_loads_n(a_prev, road.sin_t, road.cos_t, kv)
    if kv.driven_front:
        cap_driven = kv.tcs_friction_use * road.mu_front * front
        cap_other = kv.tcs_friction_use * road.mu_rear * rear
    else:
        cap_driven = kv.tcs_friction_use * road.mu_rear * rear
        cap_other = kv.tcs_friction_use * road.mu_front * front
    if driven > cap_driven or other > cap_other:
        driven = min(driven, cap_driven)
        return driven + min(other, cap_other), driven
    return force_fric, driven


@njit(cache=_CACHE, inline="always")
def resistances(kv, v, road, force_fric, fric_driven):
    force_aero = aero_drag_n(v, kv)
    force_grade = grade_force_n(road.sin_t, kv)
    force_roll = rolling_resistance_n(road.cos_t, kv)
    force_resist = force_aero + force_roll + force_grade + force_fric
    return Resistance(force_aero, force_grade, force_roll, force_fric, fric_driven, force_resist)


@njit(cache=_CACHE, inline="always")
def traction_control(kv, step, force_drive, torque, res, a_prev, road):
    """Cap the driven tyre's force at its friction share, driving and regenerating:
    (drive force N, motor torque Nm, whether it limited the moment)."""
    if force_drive == 0.0:
        return force_drive, torque, False
    meq = kv.mass_equivalent_kg
    fz = driven_axle_load_n(a_prev, road.sin_t, road.cos_t, kv)
    limit_x = kv.tcs_friction_use * road.mu_driven * fz
    k_j = step.k_inertia / meq
    fx = force_drive * (1.0 - k_j) + k_j * res.total_n - res.fric_driven_n
    if force_drive > 0.0 and fx > limit_x:
        force_drive = max((limit_x + res.fric_driven_n - k_j * res.total_n) / (1.0 - k_j), 0.0)
        return force_drive, motor_torque_for_force(force_drive, kv), True
    if force_drive < 0.0 and fx < -limit_x:  # regen: the motor's drag torque control
        force_drive = min((-limit_x + res.fric_driven_n - k_j * res.total_n) / (1.0 - k_j), 0.0)
        return force_drive, motor_torque_for_force(force_drive, kv), True
    return force_drive, torque, False


# ---- stage: longitudinal step ------------------------------------------------------------------


@njit(cache=_CACHE, inline="always")
def speed_after_step(kv, step, v, force_drive, res):
    """Explicit Euler step of the speed, m/s; the car never rolls backwards (hill hold)."""
    meq = kv.mass_equivalent_kg
    h = step.h
    if v <= 0.0:
        push = force_drive - res.grade_n
        if push > res.fric_n + res.roll_n:
            a = (push - res.fric_n - res.roll_n) / meq
        else:
            a = 0.0
        v1 = a * h
    else:
        a = (force_drive - res.total_n) / meq
        v1 = v + a * h
        if v1 < 0.0:
            v1 = 0.0
    return v1


@njit(cache=_CACHE, inline="always")
def motor_speed_after_step(kv, step, v1, a_eff, force_drive, res, road):
    """(motor speed rad/s, driven-tyre slip) at the end of the step."""
    fx_driven = force_drive - step.k_inertia * a_eff - res.fric_driven_n
    fz1 = driven_axle_load_n(a_eff, road.sin_t, road.cos_t, kv)
    slip = tyre_slip(fx_driven, fz1, road.mu_driven, kv)
    return motor_speed_radps(v1, slip, kv), slip


# ---- stage: powers, battery, energy ledger -----------------------------------------------------


@njit(cache=_CACHE, inline="always")
def step_powers(kv, h, ocv, p_dis, torque, omega, omega1, soc):
    """Mechanical, loss and terminal power over the step (midpoint motor speed), current, SOC after.

    The battery gives at most p_dis (its limits at the start of the step, `battery_limits_now`):
    the torque limits hold the drive within it, but not the auxiliaries and the motor's idle
    losses of an empty battery, nor the motor's speed rising within the step (a launch from
    standstill at the limit: up to a few percent in the first steps, below 1 % after). The rest
    of the demand is ``unsupplied_w``. Charging, the current stops at the room left below 100 %.
    """
    omega_mid = 0.5 * (omega + omega1)
    p_mech = torque * omega_mid
    p_loss = motor_loss_w(torque, omega_mid, kv)
    p_term = p_mech + p_loss + kv.aux_power_w
    r = kv.battery_resistance_ohm
    i_dis, i_chg = soc_current_limits_a(soc, h, kv)
    if p_term > p_dis:
        current = battery_current_a(p_dis, ocv, r)
        if current >= (1.0 - 1e-9) * i_dis:  # all the charge left: empty at the end of the step
            current, soc_after = i_dis, 0.0
        else:
            soc_after = soc - current * h / kv.battery_capacity_as
        delivered = current * (ocv - r * current)
        return Powers(p_mech, p_loss, delivered, ocv, current, p_term - delivered, soc_after)
    current = battery_current_a(p_term, ocv, r)
    if current <= -i_chg:  # all the room left: full at the end of the step
        delivered = -i_chg * (ocv + r * i_chg)
        return Powers(p_mech, p_loss, delivered, ocv, -i_chg, p_term - delivered, 1.0)
    return Powers(p_mech, p_loss, p_term, ocv, current, 0.0, clip(soc - current * h / kv.battery_capacity_as, 0.0, 1.0))


@njit(cache=_CACHE, inline="always")
def add_to_ledger(ledger, kv, h, torque, force_drive, res, pw, v_mid, a_eff):
    """Energy of one step into the ledger, J (midpoint speeds make the kinetic term exact)."""
    meq = kv.mass_equivalent_kg
    p_mech = pw.mech_w
    p_shaft = kv.gear_efficiency * p_mech if torque >= 0.0 else p_mech / kv.gear_efficiency
    moving = v_mid > 0.0
    roll_used = res.roll_n if moving else 0.0
    ledger[E_CHEMICAL] += pw.ocv_v * pw.current_a * h
    ledger[E_BATTERY_LOSS] += pw.current_a * pw.current_a * kv.battery_resistance_ohm * h
    ledger[E_TERMINAL] += pw.terminal_w * h
    ledger[E_AUX] += kv.aux_power_w * h
    ledger[E_MOTOR_LOSS] += pw.loss_w * h
    ledger[E_MECHANICAL] += p_mech * h
    ledger[E_GEAR_LOSS] += (p_mech - p_shaft) * h
    ledger[E_SLIP_LOSS] += (p_shaft - force_drive * v_mid) * h
    ledger[E_WHEEL] += force_drive * v_mid * h
    ledger[E_AERO] += res.aero_n * v_mid * h
    ledger[E_ROLLING] += roll_used * v_mid * h
    ledger[E_POTENTIAL] += res.grade_n * v_mid * h
    ledger[E_KINETIC] += meq * a_eff * v_mid * h
    ledger[E_BRAKE] += (force_drive - res.aero_n - roll_used - res.grade_n - meq * a_eff) * v_mid * h
    ledger[E_UNSUPPLIED] += pw.unsupplied_w * h


@njit(cache=_CACHE, inline="always")
def record_sample(out, k, t, car, drv, road, elevation, torque, torque_demand, v_target, battery_power, tcs):
    """Row k of ``out``: the state at the start of the step with what acts during it."""
    out[k, CH_T] = t
    out[k, CH_VX] = car.v_mps
    out[k, CH_PEDAL] = drv.pedal_pct
    out[k, CH_BRAKE] = drv.brake_pct
    out[k, CH_OMEGA] = car.omega_radps
    out[k, CH_TORQUE] = torque
    out[k, CH_TORQUE_DEMAND] = torque_demand
    out[k, CH_V_TARGET] = v_target
    out[k, CH_GRADE] = road.grade_pct
    out[k, CH_ELEVATION] = elevation
    out[k, CH_DISTANCE] = car.s_m
    out[k, CH_SOC] = 100.0 * car.soc
    out[k, CH_BATTERY_POWER] = battery_power
    out[k, CH_FRICTION] = road.mu_driven
    out[k, CH_SLIP] = 100.0 * car.slip
    out[k, CH_TCS] = 1.0 if tcs else 0.0


# ---- the run -----------------------------------------------------------------------------------


@njit(cache=_CACHE)
def init_state(kv, km, kd, cfg, trace, route, table, state):
    """Steady state at the first sample (cfg.initial_speed_mps, cfg.initial_soc) into ``state``.

    ``state`` has state_size(kv, kd, cfg) entries; the target (closed loop) or the pedals (open
    loop) need their samples up to preview_s only.
    """
    regen = cfg.regen
    v = cfg.initial_speed_mps
    n_driver = delay_steps(kd, cfg)
    for i in range(ST_DELAY, ST_DELAY + n_driver):
        state[i] = v
    ris = axle_indexes(kv, route.distance_m, 0.0, (0, 0, 0))
    road = road_at(kv, route.distance_m, route.grade_pct, route.friction, 0.0, ris)
    omega = kv.gear_ratio * v / kv.wheel_radius_m
    mode = MODE_ACCEL
    if cfg.closed_loop:
        brake = 0.0
        pedal = 0.0
        if v > kd.stop_speed_mps:
            torque_ss = motor_torque_for_force(road_load_n(v, road.sin_t, road.cos_t, kv), kv)
            pedal = pedal_for_torque(torque_ss, omega, kv, km, regen)
        elif sample_uniform(trace.v_target_mps, kd.preview_s, cfg.sample_time_s) <= kd.stop_speed_mps:
            mode = MODE_HOLD
            brake = kd.hold_brake_pct
    else:
        pedal = trace.pedal_pct[0]
        brake = trace.brake_pct[0]
    torque0 = pedal_request_nm(pedal, omega, kv, km, regen)
    if torque0 > 0.0:
        torque0 = min(torque0, max(limiter_cap_nm(v, kv), 0.0))
    p_dis, p_chg = battery_limits_now(kv, pack_ocv_v(cfg.initial_soc, table.soc, table.cell_v, kv), cfg.initial_soc,
                                      cfg.sample_time_s / cfg.n_sub, table.charge_soc, table.charge_w)
    torque0 = limit_torque_nm(torque0, omega, p_dis, p_chg, kv)
    fz0 = driven_axle_load_n(0.0, road.sin_t, road.cos_t, kv)
    slip = tyre_slip(wheel_force_n(torque0, kv), fz0, road.mu_driven, kv)
    omega = motor_speed_radps(v, slip, kv)
    for i in range(ST_DELAY + n_driver, state.shape[0]):
        state[i] = pedal
    store_state(state, CarState(v, 0.0, cfg.initial_soc, 0.0, omega, torque0, slip),
                DriverState(mode, pedal, brake, 0.0, LIFT_ARMED),
                VcuState(torque0, torque0, torque0, max(torque0, 0.0), min(torque0, 0.0), omega,
                         map_slow_nm(km, 0, pedal, omega, kv), map_slow_nm(km, 1, pedal, omega, kv),
                         map_slow_nm(km, 2, pedal, omega, kv), map_slow_nm(km, 3, pedal, omega, kv)), ris, 0)


@njit(cache=_CACHE)
def run(kv, km, kd, cfg, trace, route, table, out, ledger):
    """Simulate driver + VCU + BEV at the step cfg.sample_time_s / cfg.n_sub; fill ``out`` and ``ledger``.

    Parameters
    ----------
    kv, kd : KVehicle, KDriver
    cfg : KRun
    trace : KTrace
        Arrays of shape (n_samples,): target speed (m/s), pedals (%), posted limit (m/s, NaN:
        none) at the sample times; closed loop reads the target and the limit, open loop the pedals.
    route : KRoute
    table : KCellTable
    out : array of shape (n_samples, N_CHANNELS)
        Filled with the sampled channels (time from the first sample).
    ledger : array of shape (N_LEDGER,)
        Filled with the energy totals, J.
    """
    state = np.empty(state_size(kv, kd, cfg))
    init_state(kv, km, kd, cfg, trace, route, table, state)
    for i in range(N_LEDGER):
        ledger[i] = 0.0
    run_steps(kv, km, kd, cfg, trace, route, table, True, state, out, ledger)


@njit(cache=_CACHE)
def run_steps(kv, km, kd, cfg, trace, route, table, final, state, out, ledger):
    """Advance the run held in ``state`` (see `run` for the arguments); returns the samples done.

    final: the inputs are complete, run to their last sample. Otherwise they are a prefix of
    longer inputs: stop before the first step that would look past their end (the driver's
    preview, the route profile at the car's position), so that driving a trace piece by piece
    gives the very bits of one call on the whole trace. ``out`` must hold every sample; the
    ledger accumulates.

    One step: driver -> VCU -> motor -> brakes and resistances -> traction control -> speed ->
    slip and motor speed -> powers and battery -> sample row and ledger.
    """
    closed_loop = cfg.closed_loop
    regen = cfg.regen
    dt_out = cfg.sample_time_s
    n_sub = cfg.n_sub
    n_samples = trace.v_target_mps.shape[0] if closed_loop else trace.pedal_pct.shape[0]
    step = step_constants(kv, km, cfg)
    h = step.h
    n_steps = (n_samples - 1) * n_sub + 1
    delay_line = state[ST_DELAY:ST_DELAY + delay_steps(kd, cfg)]
    pedal_line = state[ST_DELAY + delay_steps(kd, cfg):]
    look_ahead_s = kd.preview_s + 0.5 * kd.preview_window_s if closed_loop else 0.0
    last_sample = n_samples - 1.5  # a lookup beyond this would interpolate towards samples not there yet
    # the arrays out of their records once: a record read in the loop would count references
    v_target, pedal_in, brake_in, speed_limit = trace
    route_s, route_grade, route_elev, route_friction = route
    ocv_soc, ocv_cell_v, charge_soc, charge_w = table
    route_end = route_s[route_s.shape[0] - 1]

    car, drv, vcu, ris, j = load_state(state)
    while j < n_steps:
        t = j * h
        # the front axle is the furthest ahead the step looks on the route
        if not final and ((t + look_ahead_s) / dt_out >= last_sample or car.s_m + kv.cg_to_front_m >= route_end):
            break
        ris = axle_indexes(kv, route_s, car.s_m, ris)
        ri = ris[0]
        road = road_at(kv, route_s, route_grade, route_friction, car.s_m, ris)
        if closed_loop:
            v_seen = delayed(delay_line, j, car.v_mps)
            view = target_view(kd, dt_out, v_target, speed_limit, t)
            v_target_now = view.now_mps
            drv = driver_step(kv, km, kd, regen, step, view, v_seen, car.omega_radps, road, drv)
        else:
            drv = pedals_from_trace(dt_out, pedal_in, brake_in, t, drv)
            v_target_now = np.nan
        pedal_vcu = delayed(pedal_line, j, drv.pedal_pct)
        vcu, torque_cmd, brake_demand_n = vcu_step(kv, km, regen, step,
                                                   DriverState(drv.mode, pedal_vcu, drv.brake_pct, drv.gap_m,
                                                               drv.off_s),
                                                   car.v_mps, car.omega_radps, vcu)
        ocv = pack_ocv_v(car.soc, ocv_soc, ocv_cell_v, kv)
        p_dis, p_chg = battery_limits_now(kv, ocv, car.soc, h, charge_soc, charge_w)
        torque = motor_step(kv, step, car.torque_nm, torque_cmd, car.omega_radps, p_dis, p_chg)
        force_drive = wheel_force_n(torque, kv)
        force_fric, fric_driven = anti_lock_brakes(kv, friction_brake_n(kv, regen, force_drive, vcu, brake_demand_n),
                                                   car.a_prev_mps2, road)
        res = resistances(kv, car.v_mps, road, force_fric, fric_driven)
        force_drive, torque, tcs = traction_control(kv, step, force_drive, torque, res, car.a_prev_mps2, road)
        v1 = speed_after_step(kv, step, car.v_mps, force_drive, res)
        a_eff = (v1 - car.v_mps) / h
        v_mid = 0.5 * (car.v_mps + v1)
        omega1, slip1 = motor_speed_after_step(kv, step, v1, a_eff, force_drive, res, road)
        pw = step_powers(kv, h, ocv, p_dis, torque, car.omega_radps, omega1, car.soc)
        if j % n_sub == 0:
            record_sample(out, j // n_sub, t, car, drv, road,
                          elevation=route_value(route_s, route_elev, car.s_m, ri), torque=torque,
                          torque_demand=torque_cmd, v_target=v_target_now, battery_power=pw.terminal_w, tcs=tcs)
        add_to_ledger(ledger, kv, h, torque, force_drive, res, pw, v_mid, a_eff)
        if closed_loop:
            gap = clip(drv.gap_m + (v_target_now - v_mid) * h, -kd.gap_max_m, kd.gap_max_m)
            drv = DriverState(drv.mode, drv.pedal_pct, drv.brake_pct, gap, drv.off_s)
        car = CarState(v1, car.s_m + v_mid * h, pw.soc_after, a_eff, omega1, torque, slip1)
        j += 1
    store_state(state, car, drv, vcu, ris, j)
    return (j + n_sub - 1) // n_sub


# ---- replay: the VCU and motor fed a log's own pedal and speed -----------------------------------

RP_TORQUE = 0
RP_TORQUE_DEMAND = 1
RP_BATTERY_POWER = 2
N_REPLAY = 3


@njit(cache=_CACHE)
def replay_vcu(kv, km, cfg, table, pedal_pct, brake_pct, speed_mps, omega_radps, extra_power_w, soc, initial_torque_nm,
               out):
    """Feed measured pedals and speeds (arrays of shape (n_samples,)) to the VCU and the motor.

    The same stage functions as ``run_steps`` (pedal delay, ``vcu_step``, ``motor_step``) at the
    internal step cfg.sample_time_s / cfg.n_sub, the inputs interpolated linearly between their
    samples; the car's speed is the measured one instead of the simulated one. ``out`` (n_samples,
    N_REPLAY) gets, per sample, the motor torque, the VCU's demand and the battery terminal power
    (mechanical + motor losses + auxiliaries + ``extra_power_w``, e.g. the heater). The run starts
    in steady state for the first sample's pedal, or, where ``initial_torque_nm`` is finite, with
    the torque path's states at that torque (a log's own first torque: the state the pedal alone
    does not tell, e.g. after a cut). The battery's power limits follow the measured state of
    charge ``soc`` (fraction, per sample) through the cells' open-circuit voltage ``table``; where
    it is NaN (not recorded), those at the nominal OCV.
    """
    n = pedal_pct.shape[0]
    dt = cfg.sample_time_s
    n_sub = cfg.n_sub
    step = step_constants(kv, km, cfg)
    h = step.h
    regen = cfg.regen
    line = np.empty(vcu_delay_steps(kv, cfg))
    for i in range(line.shape[0]):
        line[i] = pedal_pct[0]
    torque0 = pedal_request_nm(pedal_pct[0], omega_radps[0], kv, km, regen)
    if torque0 > 0.0:
        torque0 = min(torque0, limiter_cap_nm(speed_mps[0], kv))
    p_dis_k = np.empty(n)
    p_chg_k = np.empty(n)
    for k in range(n):
        if np.isfinite(soc[k]):
            p_dis_k[k], p_chg_k[k] = battery_state_limits_w(soc[k], pack_ocv_v(soc[k], table.soc, table.cell_v, kv),
                                                            table.charge_soc, table.charge_w, kv)
        else:
            p_dis_k[k], p_chg_k[k] = nominal_power_limits_w(kv)
    p_dis, p_chg = p_dis_k[0], p_chg_k[0]
    torque0 = limit_torque_nm(torque0, omega_radps[0], p_dis, p_chg, kv)
    if np.isfinite(initial_torque_nm):
        torque0 = limit_torque_nm(initial_torque_nm, omega_radps[0], p_dis, p_chg, kv)
    p0, w0 = pedal_pct[0], omega_radps[0]
    vcu = VcuState(torque0, torque0, torque0, max(torque0, 0.0), min(torque0, 0.0), w0,
                   map_slow_nm(km, 0, p0, w0, kv), map_slow_nm(km, 1, p0, w0, kv), map_slow_nm(km, 2, p0, w0, kv),
                   map_slow_nm(km, 3, p0, w0, kv))
    torque = torque0
    n_steps = (n - 1) * n_sub + 1
    for j in range(n_steps):
        t = j * h
        pedal = delayed(line, j, sample_uniform(pedal_pct, t, dt))
        brake = sample_uniform(brake_pct, t, dt)
        v = sample_uniform(speed_mps, t, dt)
        omega = sample_uniform(omega_radps, t, dt)
        k_now = j // n_sub  # the limits of the sample the step starts from
        p_dis, p_chg = p_dis_k[k_now], p_chg_k[k_now]
        feet = DriverState(MODE_ACCEL, pedal, brake, 0.0, LIFT_ARMED)
        vcu, torque_cmd, _ = vcu_step(kv, km, regen, step, feet, v, omega, vcu)
        torque = motor_step(kv, step, torque, torque_cmd, omega, p_dis, p_chg)
        if j % n_sub == 0:
            k = j // n_sub
            out[k, RP_TORQUE] = torque
            out[k, RP_TORQUE_DEMAND] = torque_cmd
            out[k, RP_BATTERY_POWER] = (torque * omega + motor_loss_w(torque, omega, kv) + kv.aux_power_w
                                        + extra_power_w[k])
