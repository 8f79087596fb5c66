"""numba kernels of the BEV longitudinal model, the vehicle control unit (VCU) and the driver.

Every jitted function the simulation calls lives in this one module on purpose: numba's on-disk
cache (``cache=True``) is invalidated only when the file holding the cached function changes, so
a helper imported from another module could silently leave a stale compiled kernel behind.

Conventions: speeds m/s, torques Nm at the motor shaft, forces N at the tyre contact, powers W,
state of charge as a fraction inside the kernel. The parameters arrive as the named tuples
``KVehicle`` and ``KDriver`` (plain floats; built by ``vehicle.physics.kernel_vehicle``).

One step of length h runs: driver -> VCU (pedal map, limiter, rate limits, anti-jerk) -> motor
(first-order response, envelope and battery limits, traction control) -> forces -> integration
-> tyre slip and motor speed -> powers and battery. A sample row holds the state at the start of
a step together with the pedals, torques and powers applied during that step, so that
``torque_nm <= envelope(omega_radps)`` holds row by row.
"""

import math
from typing import NamedTuple

import numpy as np
from numba import njit

GRAVITY_MPS2 = 9.80665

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
N_CHANNELS = 13

# Energy ledger entries of ``run`` (J). By construction
#   chemical = battery_loss + terminal;  terminal = aux + motor_loss + mechanical;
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
N_LEDGER = 14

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
    tyre_friction_coef: float
    tyre_b: float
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


# ---- small physics ---------------------------------------------------------------------------


@njit(cache=True)
def clip(x, lo, hi):
    return lo if x < lo else (hi if x > hi else x)


@njit(cache=True)
def flush(x):
    """Exact zero for the tail of a decaying filter state (no denormals, no 1e-300 torques)."""
    return 0.0 if abs(x) < 1e-9 else x


@njit(cache=True)
def envelope_nm(omega, kv):
    """Motor torque envelope min(T_peak, P_max/|omega|), zero above the maximum speed."""
    w = abs(omega)
    if w > kv.omega_max_radps:
        return 0.0
    if w * kv.torque_peak_nm <= kv.power_max_w:
        return kv.torque_peak_nm
    return kv.power_max_w / w


@njit(cache=True)
def motor_loss_w(torque, omega, kv):
    """Motor + inverter loss: copper (T^2), iron (|w|), eddy/windage (w^2), standby."""
    w = abs(omega)
    return kv.loss_t2 * torque * torque + kv.loss_w1 * w + kv.loss_w2 * w * w + kv.loss_0


@njit(cache=True)
def battery_torque_limits(omega, kv):
    """Motor torque range (t_min <= 0 <= t_max) keeping the battery within its power limits.

    Terminal power P = T w + loss(T, w) + aux is quadratic in T; the roots are taken in the
    cancellation-free form 2c / (-b -+ sqrt(b^2 - 4ac)).
    """
    w = max(omega, 0.0)
    a = kv.loss_t2
    base = kv.loss_w1 * w + kv.loss_w2 * w * w + kv.loss_0 + kv.aux_power_w
    c_dis = base - kv.discharge_power_max_w  # a T^2 + w T + c_dis <= 0
    disc = w * w - 4.0 * a * c_dis
    den = w + math.sqrt(max(disc, 0.0))
    t_max = -2.0 * c_dis / den if den > 0.0 else np.inf
    t_max = max(t_max, 0.0)
    c_chg = base + kv.charge_power_max_w  # a T^2 + w T + c_chg >= 0, T <= 0
    disc = w * w - 4.0 * a * c_chg
    if disc < 0.0:
        t_min = -np.inf
    else:
        den = w + math.sqrt(disc)
        t_min = -2.0 * c_chg / den if den > 0.0 else -np.inf
    return t_min, t_max


@njit(cache=True)
def battery_current_a(power_w, ocv_v, resistance_ohm):
    """Current for a terminal power: ocv I - R I^2 = P (capped at the maximum-power point)."""
    disc = ocv_v * ocv_v - 4.0 * resistance_ohm * power_w
    return 2.0 * power_w / (ocv_v + math.sqrt(max(disc, 0.0)))


@njit(cache=True)
def tyre_slip(fx, fz, kv):
    """Longitudinal slip for a tyre force: inverse of Fx = mu Fz sin(C atan(B slip))."""
    if fz <= 1.0:
        return 0.0
    ratio = clip(fx / (kv.tyre_friction_coef * fz), -0.999, 0.999)
    return math.tan(math.asin(ratio) / kv.tyre_c) / kv.tyre_b


@njit(cache=True)
def wheel_force_n(torque, kv):
    """Drive force at the tyres for a motor torque (gear losses against the power flow)."""
    if torque >= 0.0:
        return torque * kv.gear_ratio * kv.gear_efficiency / kv.wheel_radius_m
    return torque * kv.gear_ratio / (kv.gear_efficiency * kv.wheel_radius_m)


@njit(cache=True)
def motor_torque_for_force(force, kv):
    """Inverse of ``wheel_force_n``."""
    if force >= 0.0:
        return force * kv.wheel_radius_m / (kv.gear_ratio * kv.gear_efficiency)
    return force * kv.wheel_radius_m * kv.gear_efficiency / kv.gear_ratio


@njit(cache=True)
def road_load_n(v, sin_t, cos_t, kv):
    """Aerodynamic drag + rolling resistance + grade force on a car moving forward at v."""
    return kv.aero_n_per_mps2 * v * v + kv.mass_kg * GRAVITY_MPS2 * (kv.rolling_resist_coef * cos_t + sin_t)


@njit(cache=True)
def driven_axle_load_n(a, sin_t, cos_t, kv):
    """Normal load on the driven axle with load transfer from acceleration and grade."""
    m = kv.mass_kg
    static = m * GRAVITY_MPS2 * cos_t * kv.driven_static_share
    transfer = kv.transfer_sign * m * (a + GRAVITY_MPS2 * sin_t) * kv.cg_height_m / kv.wheelbase_m
    return max(static + transfer, 0.1 * m * GRAVITY_MPS2)


@njit(cache=True)
def motor_speed_radps(v, slip, kv):
    """Motor speed from vehicle speed and driven-tyre slip (zero at standstill)."""
    if v <= 0.0:
        return 0.0
    wheel = v + slip * math.sqrt(v * v + SLIP_SPEED_EPS_MPS * SLIP_SPEED_EPS_MPS)
    return kv.gear_ratio * max(wheel, 0.0) / kv.wheel_radius_m


# ---- VCU ---------------------------------------------------------------------------------------


@njit(cache=True)
def pedal_request_nm(pedal_pct, omega, kv, regen):
    """Steady-state VCU pedal map: torque request for pedal (%) and motor speed (rad/s).

    The share of the available envelope is pedal^gamma with gamma moving with the speed (as
    estimated from omega); creep torque at low speed; with regen, lift-off regen below the coast
    pedal position. Monotonic non-decreasing in the pedal.
    """
    u = clip(pedal_pct * 0.01, 0.0, 1.0)
    v = max(omega, 0.0) * kv.wheel_radius_m / kv.gear_ratio
    env = envelope_nm(omega, kv)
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


@njit(cache=True)
def pedal_for_torque(torque, omega, kv, regen):
    """Smallest pedal (%) whose steady-state request reaches ``torque`` (bisection)."""
    if torque <= pedal_request_nm(0.0, omega, kv, regen):
        return 0.0
    if torque >= pedal_request_nm(100.0, omega, kv, regen):
        return 100.0
    lo = 0.0
    hi = 100.0
    for _ in range(18):
        mid = 0.5 * (lo + hi)
        if pedal_request_nm(mid, omega, kv, regen) < torque:
            lo = mid
        else:
            hi = mid
    return hi


@njit(cache=True)
def rate_limit(target, current, h, kv):
    """Torque gradient limits: tip-in when |T| rises, tip-out when it falls, slow in the lash band."""
    d = target - current
    rising = d > 0.0 if current >= 0.0 else d < 0.0
    rate = kv.tip_in_rate_nm_per_s if rising else kv.tip_out_rate_nm_per_s
    if abs(current) < kv.lash_torque_nm:
        rate = min(rate, kv.lash_rate_nm_per_s)
    return current + clip(d, -rate * h, rate * h)


@njit(cache=True)
def limiter_cap_nm(v, kv):
    """Top-speed limiter: torque cap falling linearly to zero at the limiter speed."""
    return max(kv.limiter_gain_nm_per_mps * (kv.limiter_speed_mps - v), 0.0)


@njit(cache=True)
def regen_fade(v, kv):
    return clip((v - kv.creep_fade_speed_mps) / (kv.regen_fade_speed_mps - kv.creep_fade_speed_mps), 0.0, 1.0)


# ---- lookups -------------------------------------------------------------------------------------


@njit(cache=True)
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


@njit(cache=True)
def route_index(route_s, s, i):
    """Advance the segment index i so that route_s[i] <= s < route_s[i + 1] (s only grows)."""
    n = route_s.shape[0]
    while i < n - 2 and route_s[i + 1] <= s:
        i += 1
    return i


@njit(cache=True)
def route_value(route_s, values, s, i):
    if s <= route_s[0]:
        return values[0]
    if s >= route_s[route_s.shape[0] - 1]:
        return values[values.shape[0] - 1]
    f = (s - route_s[i]) / (route_s[i + 1] - route_s[i])
    return values[i] + f * (values[i + 1] - values[i])


# ---- steady state ------------------------------------------------------------------------------


@njit(cache=True)
def steady_full_pedal_force_n(v, kv):
    """Drive force at full pedal in steady state on a flat road at speed v (regen off)."""
    fz = kv.mass_kg * GRAVITY_MPS2 * kv.driven_static_share
    omega = kv.gear_ratio * v / kv.wheel_radius_m
    force = 0.0
    for _ in range(5):  # fixed point over the slip (converges in 2-3 passes)
        torque = min(pedal_request_nm(100.0, omega, kv, False), limiter_cap_nm(v, kv))
        t_min, t_max = battery_torque_limits(omega, kv)
        torque = min(torque, envelope_nm(omega, kv), t_max)
        force = wheel_force_n(torque, kv)
        omega = motor_speed_radps(v, tyre_slip(force, fz, kv), kv)
    return force


@njit(cache=True)
def top_speed(kv):
    """Highest steady speed on a flat road at full pedal (power balance, limiter, max speed)."""
    step = 0.25
    v = step
    f_lo = steady_full_pedal_force_n(v, kv) - road_load_n(v, 0.0, 1.0, kv)
    if f_lo <= 0.0:
        return 0.0
    while v < 250.0:
        f_hi = steady_full_pedal_force_n(v + step, kv) - road_load_n(v + step, 0.0, 1.0, kv)
        if f_hi <= 0.0:
            lo = v
            hi = v + step
            for _ in range(50):
                mid = 0.5 * (lo + hi)
                if steady_full_pedal_force_n(mid, kv) - road_load_n(mid, 0.0, 1.0, kv) > 0.0:
                    lo = mid
                else:
                    hi = mid
            return 0.5 * (lo + hi)
        v += step
    return v


# ---- vectorised helpers for the public API -----------------------------------------------------


@njit(cache=True)
def envelope_array(omega, kv):
    out = np.empty(omega.shape[0])
    for i in range(omega.shape[0]):
        out[i] = envelope_nm(omega[i], kv)
    return out


@njit(cache=True)
def pedal_request_array(pedal, omega, kv, regen):
    out = np.empty(pedal.shape[0])
    for i in range(pedal.shape[0]):
        out[i] = pedal_request_nm(pedal[i], omega[i], kv, regen)
    return out


@njit(cache=True)
def motor_loss_array(torque, omega, kv):
    out = np.empty(torque.shape[0])
    for i in range(torque.shape[0]):
        out[i] = motor_loss_w(torque[i], omega[i], kv)
    return out


# ---- the simulation: a state vector carried between calls, so that a trace can be driven as it grows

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
ST_DELAY = 15  # the driver's perception delay line starts here
N_STATE_FIXED = ST_DELAY


@njit(cache=True)
def delay_steps(kd, dt_out, n_sub):
    """Length of the driver's perception delay line, internal steps."""
    return int(round(kd.reaction_delay_s / (dt_out / n_sub))) + 1


@njit(cache=True)
def init_state(kv, kd, regen, closed_loop, dt_out, n_sub, v_target, pedal_in, brake_in, route_s, route_grade,
               v0, soc0, state):
    """Steady state at the first sample (speed v0, state of charge soc0) into ``state``.

    ``state`` has N_STATE_FIXED + delay_steps(kd, dt_out, n_sub) entries; v_target (closed loop)
    or pedal_in/brake_in (open loop) need their samples up to preview_s only.
    """
    r = kv.wheel_radius_m
    for i in range(ST_DELAY, state.shape[0]):
        state[i] = v0
    v = v0
    s = 0.0
    ri = 0
    grade = route_value(route_s, route_grade, s, ri)
    theta = math.atan(grade * 0.01)
    omega = kv.gear_ratio * v / r
    mode = MODE_ACCEL
    if closed_loop:
        brake = 0.0
        pedal = 0.0
        if v > kd.stop_speed_mps:
            torque_ss = motor_torque_for_force(road_load_n(v, math.sin(theta), math.cos(theta), kv), kv)
            pedal = pedal_for_torque(torque_ss, omega, kv, regen)
        elif sample_uniform(v_target, kd.preview_s, dt_out) <= kd.stop_speed_mps:
            mode = MODE_HOLD
            brake = kd.hold_brake_pct
    else:
        pedal = pedal_in[0]
        brake = brake_in[0]
    torque0 = pedal_request_nm(pedal, omega, kv, regen)
    if torque0 > 0.0:
        torque0 = min(torque0, max(limiter_cap_nm(v, kv), 0.0))
    t_min, t_max = battery_torque_limits(omega, kv)
    env = envelope_nm(omega, kv)
    torque0 = clip(torque0, max(-env, t_min), min(env, t_max))
    fz0 = driven_axle_load_n(0.0, math.sin(theta), math.cos(theta), kv)
    omega = motor_speed_radps(v, tyre_slip(wheel_force_n(torque0, kv), fz0, kv), kv)
    state[ST_V] = v
    state[ST_S] = s
    state[ST_SOC] = soc0
    state[ST_A_PREV] = 0.0
    state[ST_RI] = ri
    state[ST_OMEGA] = omega
    state[ST_MODE] = mode
    state[ST_PEDAL] = pedal
    state[ST_BRAKE] = brake
    state[ST_T_RL] = torque0
    state[ST_AJ1] = torque0
    state[ST_AJ2] = torque0
    state[ST_TORQUE] = torque0
    state[ST_GAP] = 0.0
    state[ST_J] = 0


@njit(cache=True)
def run(kv, kd, regen, closed_loop, dt_out, n_sub, v_target, pedal_in, brake_in, speed_limit,
        route_s, route_grade, route_elev, ocv_soc, ocv_cell_v, v0, soc0, out, ledger):
    """Simulate driver + VCU + BEV at the step dt_out / n_sub; fill ``out`` and ``ledger``.

    Parameters
    ----------
    kv, kd : KVehicle, KDriver
    regen : bool
        Regenerative braking (lift-off and brake-pedal regen with blending).
    closed_loop : bool
        True: the driver tracks ``v_target``; False: ``pedal_in``/``brake_in`` drive the car.
    dt_out : float
        Sample time of the inputs and outputs, s.
    n_sub : int
        Internal steps per sample.
    v_target, pedal_in, brake_in, speed_limit : arrays of shape (n_samples,)
        Target speed (m/s), pedals (%), posted limit (m/s, NaN: none) at the sample times.
    route_s, route_grade, route_elev : arrays of shape (n_points,)
        Route profile over travelled distance (m, %, m).
    ocv_soc, ocv_cell_v : arrays of shape (n_ocv,)
        Cell open-circuit voltage table (SOC fraction, V).
    v0, soc0 : float
        Initial speed (m/s) and state of charge (fraction).
    out : array of shape (n_samples, N_CHANNELS)
        Filled with the sampled channels (time from the first sample).
    ledger : array of shape (N_LEDGER,)
        Filled with the energy totals, J.
    """
    state = np.empty(N_STATE_FIXED + delay_steps(kd, dt_out, n_sub))
    init_state(kv, kd, regen, closed_loop, dt_out, n_sub, v_target, pedal_in, brake_in, route_s, route_grade,
               v0, soc0, state)
    for i in range(N_LEDGER):
        ledger[i] = 0.0
    run_steps(kv, kd, regen, closed_loop, dt_out, n_sub, v_target, pedal_in, brake_in, speed_limit,
              route_s, route_grade, route_elev, ocv_soc, ocv_cell_v, True, state, out, ledger)


@njit(cache=True)
def run_steps(kv, kd, regen, closed_loop, dt_out, n_sub, v_target, pedal_in, brake_in, speed_limit,
              route_s, route_grade, route_elev, ocv_soc, ocv_cell_v, final, state, out, ledger):
    """Advance the run held in ``state`` (see `run` for the arguments); returns the samples done.

    final: the inputs are complete, run to their last sample. Otherwise they are a prefix of
    longer inputs: stop before the first step that would look past their end (the driver's
    preview, the route profile at the car's position), so that driving a trace piece by piece
    gives the very bits of one call on the whole trace. ``out`` must hold every sample; the
    ledger accumulates.
    """
    n_samples = v_target.shape[0] if closed_loop else pedal_in.shape[0]
    h = dt_out / n_sub
    n_steps = (n_samples - 1) * n_sub + 1
    r = kv.wheel_radius_m
    m = kv.mass_kg
    meq = kv.mass_equivalent_kg
    mg = m * GRAVITY_MPS2
    k_inertia = kv.driven_inertia_kg_m2 / (r * r)
    alpha_motor = 1.0 - math.exp(-h / kv.motor_time_constant_s)
    if kv.antijerk_time_constant_s > 0.0:
        alpha_aj = 1.0 - math.exp(-h / kv.antijerk_time_constant_s)
    else:
        alpha_aj = 1.0
    delay_len = state.shape[0] - ST_DELAY
    v_seen_buf = state[ST_DELAY:]
    half_window = 0.5 * kd.preview_window_s
    look_ahead_s = kd.preview_s + half_window if closed_loop else 0.0
    last_sample = n_samples - 1.5  # a lookup beyond this would interpolate towards samples not there yet
    route_end = route_s[route_s.shape[0] - 1]

    v = state[ST_V]
    s = state[ST_S]
    soc = state[ST_SOC]
    a_prev = state[ST_A_PREV]
    ri = int(state[ST_RI])
    omega = state[ST_OMEGA]
    mode = int(state[ST_MODE])
    pedal = state[ST_PEDAL]
    brake = state[ST_BRAKE]
    t_rl = state[ST_T_RL]
    aj1 = state[ST_AJ1]
    aj2 = state[ST_AJ2]
    torque = state[ST_TORQUE]
    gap = state[ST_GAP]
    j = int(state[ST_J])
    while j < n_steps:
        t = j * h
        if not final and ((t + look_ahead_s) / dt_out >= last_sample or s >= route_end):
            break
        record = j % n_sub == 0
        # ---- road at the car's own position
        ri = route_index(route_s, s, ri)
        grade = route_value(route_s, route_grade, s, ri)
        theta = math.atan(grade * 0.01)
        sin_t = math.sin(theta)
        cos_t = math.cos(theta)

        # ---- driver (or open-loop pedals)
        v_target_now = np.nan
        if closed_loop:
            v_seen_buf[j % delay_len] = v
            v_seen = v_seen_buf[(j + 1) % delay_len]
            v_target_now = sample_uniform(v_target, t, dt_out)
            vt_seen = sample_uniform(v_target, t - kd.reaction_delay_s, dt_out)
            t_prev = t + kd.preview_s
            vt_prev = sample_uniform(v_target, t_prev, dt_out)
            a_ff = (sample_uniform(v_target, t_prev + half_window, dt_out)
                    - sample_uniform(v_target, t_prev - half_window, dt_out)) / kd.preview_window_s
            k_lim = min(int(t / dt_out + 1e-9), n_samples - 1)
            limit = speed_limit[k_lim]
            if v_target_now <= kd.stop_speed_mps:
                gap = 0.0
            v_ref = vt_seen
            if vt_seen > kd.stop_speed_mps:
                v_ref += clip(kd.gap_gain_per_s * gap, -kd.catch_up_speed_max_mps, kd.catch_up_speed_max_mps)
            if limit == limit:  # not NaN: catching up never exceeds the posted limit
                v_ref = min(v_ref, max(vt_seen, limit))
            v_ref = max(v_ref, 0.0)
            a_des = clip(a_ff + kd.speed_gain_per_s * (v_ref - v_seen), -kd.decel_max_mps2, kd.accel_max_mps2)
            force_req = meq * a_des + road_load_n(v_seen, sin_t, cos_t, kv)
            force_coast = wheel_force_n(pedal_request_nm(0.0, omega, kv, regen), kv)
            d_force = force_req - force_coast
            if mode == MODE_HOLD:
                if vt_prev > kd.start_speed_mps:
                    mode = MODE_ACCEL
            elif (v_seen <= kd.stop_speed_mps and vt_seen <= kd.stop_speed_mps
                  and vt_prev <= kd.stop_speed_mps):
                mode = MODE_HOLD
            if mode == MODE_ACCEL and d_force < -kd.brake_threshold_mps2 * meq:
                mode = MODE_BRAKE
            elif mode == MODE_BRAKE and d_force > kd.accel_threshold_mps2 * meq:
                mode = MODE_ACCEL
            if mode == MODE_HOLD:
                pedal_cmd = 0.0
                brake_cmd = kd.hold_brake_pct
            elif mode == MODE_BRAKE:
                pedal_cmd = 0.0
                brake_cmd = clip(-d_force / (m * kv.brake_decel_max_mps2) * 100.0, 0.0, 100.0)
            else:
                brake_cmd = 0.0
                pedal_cmd = 0.0
                if d_force > 0.0:
                    pedal_cmd = pedal_for_torque(motor_torque_for_force(force_req, kv), omega, kv, regen)
            # one foot: a pedal is only pressed once the other one is fully released
            if pedal_cmd > 0.0 and brake > 0.0:
                pedal_cmd = 0.0
            if brake_cmd > 0.0 and pedal > 0.0:
                brake_cmd = 0.0
            pedal += clip(pedal_cmd - pedal, -kd.pedal_rate_down_pct_per_s * h, kd.pedal_rate_up_pct_per_s * h)
            brake += clip(brake_cmd - brake, -kd.brake_rate_down_pct_per_s * h, kd.brake_rate_up_pct_per_s * h)
        else:
            pedal = sample_uniform(pedal_in, t, dt_out)
            brake = sample_uniform(brake_in, t, dt_out)

        # ---- VCU: pedal map, limiter, gradient limits, anti-jerk, brake blending
        request = pedal_request_nm(pedal, omega, kv, regen)
        if request > 0.0:
            request = min(request, limiter_cap_nm(v, kv))
        t_rl = rate_limit(request, t_rl, h, kv)
        aj1 = flush(aj1 + alpha_aj * (t_rl - aj1))
        aj2 = flush(aj2 + alpha_aj * (aj1 - aj2))
        torque_cmd = aj2
        brake_demand_n = brake * 0.01 * m * kv.brake_decel_max_mps2
        if regen and brake_demand_n > 0.0:
            torque_cmd -= (kv.brake_regen_share * brake_demand_n * regen_fade(v, kv)
                           * r * kv.gear_efficiency / kv.gear_ratio)

        # ---- motor: first-order response, envelope and battery limits
        t_min, t_max = battery_torque_limits(omega, kv)
        env = envelope_nm(omega, kv)
        torque = flush(torque + alpha_motor * (torque_cmd - torque))
        torque = clip(torque, max(-env, t_min), min(env, t_max))
        force_drive = wheel_force_n(torque, kv)
        force_regen_brake = 0.0
        if regen and brake_demand_n > 0.0:
            force_regen_brake = clip(wheel_force_n(aj2, kv) - force_drive, 0.0, brake_demand_n)
        force_fric = brake_demand_n - force_regen_brake

        # ---- forces; traction control caps the driven tyre's force
        force_aero = kv.aero_n_per_mps2 * v * v
        force_grade = mg * sin_t
        force_roll = mg * kv.rolling_resist_coef * cos_t
        force_resist = force_aero + force_roll + force_grade + force_fric
        fric_driven = force_fric * kv.brake_driven_share
        if force_drive > 0.0:
            fz = driven_axle_load_n(a_prev, sin_t, cos_t, kv)
            limit_x = kv.tcs_friction_use * kv.tyre_friction_coef * fz
            k_j = k_inertia / meq
            fx = force_drive * (1.0 - k_j) + k_j * force_resist - fric_driven
            if fx > limit_x:
                force_drive = max((limit_x + fric_driven - k_j * force_resist) / (1.0 - k_j), 0.0)
                torque = motor_torque_for_force(force_drive, kv)

        # ---- integration (the car never rolls backwards: hill hold)
        if v <= 0.0:
            push = force_drive - force_grade
            if push > force_fric + force_roll:
                a = (push - force_fric - force_roll) / meq
            else:
                a = 0.0
            v1 = a * h
        else:
            a = (force_drive - force_resist) / meq
            v1 = v + a * h
            if v1 < 0.0:
                v1 = 0.0
        a_eff = (v1 - v) / h
        v_mid = 0.5 * (v + v1)

        # ---- tyre slip and motor speed at the end of the step
        fx_driven = force_drive - k_inertia * a_eff - fric_driven
        fz1 = driven_axle_load_n(a_eff, sin_t, cos_t, kv)
        omega1 = motor_speed_radps(v1, tyre_slip(fx_driven, fz1, kv), kv)

        # ---- powers and battery
        omega_mid = 0.5 * (omega + omega1)
        p_mech = torque * omega_mid
        p_loss = motor_loss_w(torque, omega_mid, kv)
        p_term = p_mech + p_loss + kv.aux_power_w
        ocv = kv.battery_cells_series * np.interp(soc, ocv_soc, ocv_cell_v)
        current = battery_current_a(p_term, ocv, kv.battery_resistance_ohm)

        if record:
            k = j // n_sub
            out[k, CH_T] = t
            out[k, CH_VX] = v
            out[k, CH_PEDAL] = pedal
            out[k, CH_BRAKE] = brake
            out[k, CH_OMEGA] = omega
            out[k, CH_TORQUE] = torque
            out[k, CH_TORQUE_DEMAND] = torque_cmd
            out[k, CH_V_TARGET] = v_target_now
            out[k, CH_GRADE] = grade
            out[k, CH_ELEVATION] = route_value(route_s, route_elev, s, ri)
            out[k, CH_DISTANCE] = s
            out[k, CH_SOC] = 100.0 * soc
            out[k, CH_BATTERY_POWER] = p_term

        # ---- energy ledger (midpoint speeds make the kinetic term exact)
        p_shaft = kv.gear_efficiency * p_mech if torque >= 0.0 else p_mech / kv.gear_efficiency
        moving = v_mid > 0.0
        roll_used = force_roll if moving else 0.0
        ledger[E_CHEMICAL] += ocv * current * h
        ledger[E_BATTERY_LOSS] += current * current * kv.battery_resistance_ohm * h
        ledger[E_TERMINAL] += p_term * h
        ledger[E_AUX] += kv.aux_power_w * h
        ledger[E_MOTOR_LOSS] += p_loss * h
        ledger[E_MECHANICAL] += p_mech * h
        ledger[E_GEAR_LOSS] += (p_mech - p_shaft) * h
        ledger[E_SLIP_LOSS] += (p_shaft - force_drive * v_mid) * h
        ledger[E_WHEEL] += force_drive * v_mid * h
        ledger[E_AERO] += force_aero * v_mid * h
        ledger[E_ROLLING] += roll_used * v_mid * h
        ledger[E_POTENTIAL] += force_grade * v_mid * h
        ledger[E_KINETIC] += meq * a_eff * v_mid * h
        ledger[E_BRAKE] += (force_drive - force_aero - roll_used - force_grade - meq * a_eff) * v_mid * h

        # ---- advance the state
        soc -= current * h / kv.battery_capacity_as
        s += v_mid * h
        if closed_loop:
            gap = clip(gap + (v_target_now - v_mid) * h, -kd.gap_max_m, kd.gap_max_m)
        v = v1
        omega = omega1
        a_prev = a_eff
        j += 1

    state[ST_V] = v
    state[ST_S] = s
    state[ST_SOC] = soc
    state[ST_A_PREV] = a_prev
    state[ST_RI] = ri
    state[ST_OMEGA] = omega
    state[ST_MODE] = mode
    state[ST_PEDAL] = pedal
    state[ST_BRAKE] = brake
    state[ST_T_RL] = t_rl
    state[ST_AJ1] = aj1
    state[ST_AJ2] = aj2
    state[ST_TORQUE] = torque
    state[ST_GAP] = gap
    state[ST_J] = j
    return (j + n_sub - 1) // n_sub
