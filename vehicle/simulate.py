"""Simulation entry points: driver + VCU + BEV over a target speed trace, or open-loop pedals.

Both return the dataset columns of the spec (float64 arrays, one value per input sample, and
``tcs_active`` as bool): ``t_s, vx_mps, pedal_pct, brake_pct, omega_radps, torque_nm,
torque_demand_nm, v_target_mps, grade_pct, elevation_m, distance_m, soc_pct, battery_power_w,
road_friction, wheel_slip_pct, tcs_active``.
"""

from __future__ import annotations

import math

import numpy as np

import evtorque.vehicle._kernel as _kernel
from evtorque.vehicle.driver import DriverParams
from evtorque.vehicle.errors import TraceError
from evtorque.vehicle.parameters import VehicleParams
from evtorque.vehicle.physics import kernel_cell_table, kernel_driver, kernel_map, kernel_vehicle
from evtorque.vehicle.route import RouteProfile, as_profile_array, check_friction

COLUMNS = (
    "t_s", "vx_mps", "pedal_pct", "brake_pct", "omega_radps", "torque_nm", "torque_demand_nm",
    "v_target_mps", "grade_pct", "elevation_m", "distance_m", "soc_pct", "battery_power_w",
    "road_friction", "wheel_slip_pct", "tcs_active",
)
_CHANNEL_OF = {
    "vx_mps": _kernel.CH_VX, "pedal_pct": _kernel.CH_PEDAL, "brake_pct": _kernel.CH_BRAKE,
    "omega_radps": _kernel.CH_OMEGA, "torque_nm": _kernel.CH_TORQUE,
    "torque_demand_nm": _kernel.CH_TORQUE_DEMAND, "v_target_mps": _kernel.CH_V_TARGET,
    "grade_pct": _kernel.CH_GRADE, "elevation_m": _kernel.CH_ELEVATION, "distance_m": _kernel.CH_DISTANCE,
    "soc_pct": _kernel.CH_SOC, "battery_power_w": _kernel.CH_BATTERY_POWER,
    "road_friction": _kernel.CH_FRICTION, "wheel_slip_pct": _kernel.CH_SLIP, "tcs_active": _kernel.CH_TCS,
}


def _columns_of(out: np.ndarray, n: int) -> dict[str, np.ndarray]:
    """The named columns of the first n rows of the kernel's output (tcs_active as bool)."""
    columns = {name: np.ascontiguousarray(out[:n, _CHANNEL_OF[name]]) for name in COLUMNS[1:]}
    columns["tcs_active"] = columns["tcs_active"] > 0.5
    return columns
ENERGY_TERMS = (
    "chemical_j", "battery_loss_j", "terminal_j", "aux_j", "motor_loss_j", "mechanical_j", "gear_loss_j",
    "slip_loss_j", "wheel_j", "aero_j", "rolling_j", "potential_j", "kinetic_j", "brake_j", "unsupplied_j",
)
_DEFAULT_DRIVER = DriverParams()


# ---- input checks ------------------------------------------------------------------------------


def _check_time(t_s: object) -> tuple[np.ndarray, float]:
    """Time grid: 1-D, finite, strictly increasing, evenly spaced; returns (t, step)."""
    try:
        t = np.array(t_s, dtype=np.float64)
    except (TypeError, ValueError):
        raise TraceError(f"t_s: cannot be read as numbers ({type(t_s).__name__}); expected an array of times") from None
    if t.ndim != 1 or t.size < 2:
        raise TraceError(f"t_s: array of shape {t.shape}; expected shape (n_samples,) with n_samples >= 2")
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        raise TraceError(f"t_s: {bad.size} values are not finite (first at index {bad[0]}); expected finite times")
    dt = np.diff(t)
    bad = np.flatnonzero(dt <= 0.0)
    if bad.size:
        i = int(bad[0]) + 1
        raise TraceError(
            f"t_s: not increasing at index {i} (t_s={t[i]:g} after {t[i - 1]:g}); expected strictly increasing times"
        )
    # the mean step to 12 significant digits: 0.1 s stays 0.1 whatever the length of the trace
    # (the float mean of a long grid is off by an ulp or two, and every internal step with it)
    step = float(f"{(t[-1] - t[0]) / (t.size - 1):.12g}")
    bad = np.flatnonzero(np.abs(dt - step) > 1e-6 * step + 1e-9)
    if bad.size:
        i = int(bad[0]) + 1
        raise TraceError(
            f"t_s: uneven spacing at index {i} (t_s={t[i]:g}, step {dt[i - 1]:g} s); "
            f"expected evenly spaced times (step {step:g} s)"
        )
    return t, step


def _check_trace(name: str, values: object, t: np.ndarray, low: float, high: float | None,
                 allow_nan: bool = False) -> np.ndarray:
    """A signal over the time grid: shape (n_samples,), finite (or NaN if allowed), in range."""
    try:
        arr = np.array(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise TraceError(f"{name}: cannot be read as numbers ({type(values).__name__}); expected an array") from None
    if arr.ndim == 0 and allow_nan:
        arr = np.full(t.size, float(arr))
    if arr.ndim != 1:
        raise TraceError(f"{name}: array of shape {arr.shape}; expected shape ({t.size},), one value per t_s")
    if arr.size != t.size:
        raise TraceError(f"{name}: {arr.size} values; expected {t.size}, one per t_s")
    nan = np.isnan(arr)
    for what, mask in (("NaN", None if allow_nan else nan), ("infinite", np.isinf(arr))):
        bad = np.flatnonzero(mask) if mask is not None else np.empty(0, dtype=int)
        if bad.size:
            i = int(bad[0])
            raise TraceError(
                f"{name}: {bad.size} values are {what} (first at index {i}, t_s={t[i]:g}); expected finite values"
            )
    span = f"in {low:g}..{high:g}" if high is not None else f">= {low:g}"
    out_of_range = (arr < low) | (arr > high) if high is not None else arr < low
    bad = np.flatnonzero(out_of_range & ~nan)
    if bad.size:
        i = int(bad[0])
        raise TraceError(
            f"{name}: {bad.size} values out of range (first at index {i}, t_s={t[i]:g}: {arr[i]:g}); "
            f"expected values {span}"
        )
    return arr


def _sub_steps(internal_step_s: float, dt_out: float) -> int:
    if not isinstance(internal_step_s, (int, float)) or not math.isfinite(internal_step_s) or internal_step_s <= 0:
        raise TraceError(f"internal_step_s: {internal_step_s!r}; expected a step > 0 s")
    if internal_step_s > dt_out * (1.0 + 1e-9):
        raise TraceError(
            f"internal_step_s: {internal_step_s:g} s; expected at most the sample time of t_s ({dt_out:g} s)"
        )
    return max(1, int(math.ceil(dt_out / internal_step_s - 1e-9)))


def _check_soc(initial_soc_pct: float) -> float:
    if not isinstance(initial_soc_pct, (int, float)) or not 0.0 < initial_soc_pct <= 100.0:
        raise TraceError(f"initial_soc_pct: {initial_soc_pct!r}; expected a number in (0, 100]")
    return float(initial_soc_pct) / 100.0


def _kernel_route(route: RouteProfile | None) -> _kernel.KRoute:
    if route is None:
        route = RouteProfile.flat()
    if not isinstance(route, RouteProfile):
        raise TypeError(f"route: got {type(route).__name__}; expected RouteProfile or None")
    return _kernel.KRoute(np.ascontiguousarray(route.distance_m), np.ascontiguousarray(route.grade_pct),
                          np.ascontiguousarray(route.elevation_m), np.ascontiguousarray(route.friction))


# ---- the runs ----------------------------------------------------------------------------------


def _run(t: np.ndarray, dt_out: float, n_sub: int, vehicle: VehicleParams, driver: DriverParams, regen: bool,
         closed_loop: bool, v_target: np.ndarray, pedal: np.ndarray, brake: np.ndarray, speed_limit: np.ndarray,
         route: RouteProfile | None, v0: float, soc0: float) -> tuple[dict[str, np.ndarray], dict[str, float]]:
    cfg = _kernel.KRun(regen=bool(regen), closed_loop=bool(closed_loop), sample_time_s=float(dt_out),
                       n_sub=int(n_sub), initial_speed_mps=float(v0), initial_soc=float(soc0))
    trace = _kernel.KTrace(v_target_mps=v_target, pedal_pct=pedal, brake_pct=brake, speed_limit_mps=speed_limit)
    out = np.empty((t.size, _kernel.N_CHANNELS))
    ledger = np.zeros(_kernel.N_LEDGER)
    _kernel.run(kernel_vehicle(vehicle), kernel_map(vehicle), kernel_driver(driver), cfg, trace, _kernel_route(route),
                kernel_cell_table(vehicle), out, ledger)
    columns = {"t_s": t.copy(), **_columns_of(out, t.size)}
    if closed_loop:
        columns["v_target_mps"] = v_target.copy()  # the samples themselves, free of time rounding
    energy = {name: float(ledger[i]) for i, name in enumerate(ENERGY_TERMS)}
    return columns, energy


def _drive(t_s, v_target_mps, route, vehicle, driver, regen, internal_step_s, speed_limit_mps, initial_soc_pct):
    t, dt_out = _check_time(t_s)
    v_target = _check_trace("v_target_mps", v_target_mps, t, 0.0, None)
    if speed_limit_mps is None:
        limit = np.full(t.size, np.nan)
    else:
        limit = _check_trace("speed_limit_mps", speed_limit_mps, t, 0.0, None, allow_nan=True)
    n_sub = _sub_steps(internal_step_s, dt_out)
    soc0 = _check_soc(initial_soc_pct)
    zeros = np.zeros(t.size)
    return _run(t, dt_out, n_sub, vehicle, driver, regen, True, v_target, zeros, zeros, limit, route,
                float(v_target[0]), soc0)


def simulate_drive(t_s: object, v_target_mps: object, route: RouteProfile | None = None, *,
                   vehicle: VehicleParams, driver: DriverParams = _DEFAULT_DRIVER, regen: bool = False,
                   internal_step_s: float = 0.01, speed_limit_mps: object = None,
                   initial_soc_pct: float = 90.0) -> dict[str, np.ndarray]:
    """Drive a target speed trace with the driver model, VCU and BEV.

    Parameters
    ----------
    t_s : array of shape (n_samples,), s
        Evenly spaced sample times; their spacing is the output sample time (typically 0.1 s).
    v_target_mps : array of shape (n_samples,), m/s
        Speed the driver tracks (SUMO ego speed or drive-cycle speed), >= 0. The car starts at
        ``v_target_mps[0]`` in steady state.
    route : RouteProfile or None
        Grade, elevation and road friction over travelled distance, looked up at the BEV's own
        distance (the friction under each axle); None is a flat dry road at elevation 0.
    vehicle : VehicleParams
    driver : DriverParams
    regen : bool
        Regenerative braking (lift-off and brake-pedal regen with blending); off as in the paper.
    internal_step_s : float
        Fixed integration step, s (rounded down so that it divides the sample time).
    speed_limit_mps : None, float or array of shape (n_samples,), m/s
        Posted limit (NaN: none); when catching up, the driver does not exceed it.
    initial_soc_pct : float
        Battery state of charge at the start, %.

    Returns
    -------
    dict of str to float64 array of shape (n_samples,)
        The columns ``COLUMNS``; ``vx_mps`` is the BEV's speed, not the target.

    Raises
    ------
    TraceError
        A bad trace: NaN, negative speed, non-increasing or uneven time, length mismatch; the
        message names the argument and the first offending index and time.
    """
    columns, _ = _drive(t_s, v_target_mps, route, vehicle, driver, regen, internal_step_s, speed_limit_mps,
                        initial_soc_pct)
    return columns


def simulate_drive_energy(t_s: object, v_target_mps: object, route: RouteProfile | None = None, *,
                          vehicle: VehicleParams, driver: DriverParams = _DEFAULT_DRIVER, regen: bool = False,
                          internal_step_s: float = 0.01, speed_limit_mps: object = None,
                          initial_soc_pct: float = 90.0) -> tuple[dict[str, np.ndarray], dict[str, float]]:
    """As :func:`simulate_drive`, plus the energy ledger of the run (J, keys ``ENERGY_TERMS``).

    The ledger closes by construction: chemical = battery_loss + terminal; terminal + unsupplied
    = aux + motor_loss + mechanical; mechanical = gear_loss + slip_loss + wheel; wheel = aero +
    rolling + potential + kinetic + brake (friction brakes and hill hold). ``unsupplied_j`` is
    zero unless the battery ran empty (the loads it no longer powered) or full (the charge it
    refused).
    """
    return _drive(t_s, v_target_mps, route, vehicle, driver, regen, internal_step_s, speed_limit_mps,
                  initial_soc_pct)


def simulate_pedal(t_s: object, pedal_pct: object, brake_pct: object = None, route: RouteProfile | None = None, *,
                   vehicle: VehicleParams, regen: bool = False, internal_step_s: float = 0.01,
                   initial_speed_mps: float = 0.0, initial_soc_pct: float = 90.0) -> dict[str, np.ndarray]:
    """Drive the BEV open loop with given pedal traces (no driver model).

    Parameters
    ----------
    t_s : array of shape (n_samples,), s
        Evenly spaced sample times.
    pedal_pct, brake_pct : arrays of shape (n_samples,), %
        Accelerator and brake pedal, 0..100, interpolated linearly between samples; brake None
        means released.
    route : RouteProfile or None
    vehicle : VehicleParams
    regen : bool
    internal_step_s : float
    initial_speed_mps : float
        Speed at the first sample; the torque path starts in steady state for the first pedal.
    initial_soc_pct : float

    Returns
    -------
    dict of str to float64 array of shape (n_samples,)
        The columns ``COLUMNS``; ``v_target_mps`` is NaN (there is no target).
    """
    t, dt_out = _check_time(t_s)
    pedal = _check_trace("pedal_pct", pedal_pct, t, 0.0, 100.0)
    brake = np.zeros(t.size) if brake_pct is None else _check_trace("brake_pct", brake_pct, t, 0.0, 100.0)
    if not isinstance(initial_speed_mps, (int, float)) or not math.isfinite(initial_speed_mps) or initial_speed_mps < 0:
        raise TraceError(f"initial_speed_mps: {initial_speed_mps!r}; expected a finite speed >= 0")
    n_sub = _sub_steps(internal_step_s, dt_out)
    soc0 = _check_soc(initial_soc_pct)
    columns, _ = _run(t, dt_out, n_sub, vehicle, DriverParams(), regen, False, np.zeros(t.size), pedal, brake,
                      np.full(t.size, np.nan), route, float(initial_speed_mps), soc0)
    return columns


class DriveStream:
    """Drive a target speed trace that arrives in pieces, as a simulation produces it.

    The same run as :func:`simulate_drive` on the whole trace, bit for bit: each piece is driven
    as far as the driver's preview and the route profile already reach, the rest waits for the
    next piece. A caller can so drive the BEV on the first part of a lap while SUMO still drives
    the rest.

    Parameters
    ----------
    sample_time_s : float
        Spacing of the target samples, s (the first sample is at t = 0).
    vehicle, driver, regen, internal_step_s, initial_soc_pct
        As for :func:`simulate_drive`. The speed limit is not used (NaN).

    Examples
    --------
    >>> stream = DriveStream(0.1, vehicle=params)          # doctest: +SKIP
    >>> for speed, dist, grade, elev, mu in pieces:         # doctest: +SKIP
    ...     stream.extend(speed, dist, grade, elev, mu)
    >>> columns = stream.finish(t_s)                        # doctest: +SKIP
    """

    _MIN_START_SAMPLES = 16  # the first call needs the preview of the first sample

    def __init__(self, sample_time_s: float, *, vehicle: VehicleParams, driver: DriverParams = _DEFAULT_DRIVER,
                 regen: bool = False, internal_step_s: float = 0.01, initial_soc_pct: float = 90.0):
        if not isinstance(sample_time_s, (int, float)) or not math.isfinite(sample_time_s) or sample_time_s <= 0:
            raise TraceError(f"sample_time_s: {sample_time_s!r}; expected a sample time > 0 s")
        self.dt_out = float(f"{float(sample_time_s):.12g}")
        self.n_sub = _sub_steps(internal_step_s, self.dt_out)
        self._soc0 = _check_soc(initial_soc_pct)
        self._regen = bool(regen)
        self._kv = kernel_vehicle(vehicle)
        self._km = kernel_map(vehicle)
        self._kd = kernel_driver(driver)
        self._table = kernel_cell_table(vehicle)
        self._v = np.empty(4096)
        self._route = np.empty((4, 4096))
        self._out = np.empty((4096, _kernel.N_CHANNELS))
        self._n = 0  # target samples so far
        self._m = 0  # route points so far
        self._ledger = np.zeros(_kernel.N_LEDGER)
        self._state = None
        self.samples_done = 0
        self._finished = False

    @staticmethod
    def _grow(buf: np.ndarray, need: int, axis: int) -> np.ndarray:
        size = buf.shape[axis]
        if need <= size:
            return buf
        while size < need:
            size *= 2
        shape = list(buf.shape)
        shape[axis] = size
        bigger = np.empty(shape)
        index = [slice(None)] * buf.ndim
        index[axis] = slice(0, buf.shape[axis])
        bigger[tuple(index)] = buf
        return bigger

    def extend(self, v_target_mps: object, route_distance_m: object = (), route_grade_pct: object = (),
               route_elevation_m: object = (), route_friction: object = None) -> int:
        """Append target samples and route profile points; drive as far as they allow.

        The route points continue the profile (strictly increasing distance, see
        :class:`RouteProfile`; friction None: 1, dry); they may come in pieces of their own.
        Returns the samples driven so far.
        """
        if self._finished:
            raise TraceError("DriveStream.extend: the stream is finished; expected a new DriveStream")
        n_new = np.size(v_target_mps)
        t_new = (self._n + np.arange(n_new)) * self.dt_out
        v = _check_trace("v_target_mps", v_target_mps, t_new, 0.0, None) if n_new else np.empty(0)
        dist = as_profile_array("distance_m", route_distance_m, None)
        grade = as_profile_array("grade_pct", route_grade_pct, dist.size)
        elev = as_profile_array("elevation_m", route_elevation_m, dist.size)
        if route_friction is None:
            mu = np.ones(dist.size)
        else:
            mu = check_friction("route.friction", as_profile_array("friction", route_friction, dist.size))
        if dist.size:
            joined = np.concatenate([self._route[0, self._m - 1:self._m], dist])
            bad = np.flatnonzero(np.diff(joined) <= 0.0)
            if bad.size:
                i = max(self._m - 1, 0) + int(bad[0]) + 1  # joined[0] is the last point so far
                raise TraceError(f"route.distance_m: not increasing at index {i}; expected strictly increasing distances")
        self._v = self._grow(self._v, self._n + v.size, 0)
        self._v[self._n:self._n + v.size] = v
        self._n += v.size
        self._route = self._grow(self._route, self._m + dist.size, 1)
        self._route[:, self._m:self._m + dist.size] = (dist, grade, elev, mu)
        self._m += dist.size
        if self._state is None and (self._n < self._MIN_START_SAMPLES or self._m < 2):
            return 0
        return self._advance(final=False)

    def _advance(self, final: bool) -> int:
        n, m = self._n, self._m
        v = self._v[:n]
        route = _kernel.KRoute(*(np.ascontiguousarray(self._route[i, :m]) for i in range(4)))
        self._out = self._grow(self._out, n, 0)
        zeros = np.zeros(1)
        cfg = _kernel.KRun(regen=self._regen, closed_loop=True, sample_time_s=self.dt_out, n_sub=self.n_sub,
                           initial_speed_mps=float(v[0]), initial_soc=self._soc0)
        trace = _kernel.KTrace(v_target_mps=v, pedal_pct=zeros, brake_pct=zeros, speed_limit_mps=np.full(n, np.nan))
        if self._state is None:
            self._state = np.empty(_kernel.state_size(self._kv, self._kd, cfg))
            _kernel.init_state(self._kv, self._km, self._kd, cfg, trace, route, self._table, self._state)
        self.samples_done = int(_kernel.run_steps(self._kv, self._km, self._kd, cfg, trace, route, self._table,
                                                  bool(final), self._state, self._out, self._ledger))
        return self.samples_done

    def finish(self, t_s: object = None) -> dict[str, np.ndarray]:
        """Drive the rest; returns the columns of :func:`simulate_drive` (t_s: the sample times)."""
        if self._n < 2:
            raise TraceError(f"v_target_mps: {self._n} samples; expected at least 2")
        if self._m < 2:
            raise TraceError(f"route.distance_m: {self._m} points; expected at least 2")
        self._advance(final=True)
        self._finished = True
        n = self._n
        t = np.round(np.arange(n) * self.dt_out, 9) if t_s is None else np.asarray(t_s, dtype=np.float64)
        if t.shape != (n,):
            raise TraceError(f"t_s: array of shape {t.shape}; expected shape ({n},), one value per target sample")
        columns = {"t_s": t.copy(), **_columns_of(self._out, n)}
        columns["v_target_mps"] = self._v[:n].copy()
        return columns


def replay_vcu(t_s: object, pedal_pct: object, speed_mps: object, *, vehicle: VehicleParams,
               brake_pct: object = None, omega_radps: object = None, extra_power_w: object = None,
               soc_pct: object = None, initial_torque_nm: float | None = None, regen: bool = False,
               internal_step_s: float = 0.01) -> dict[str, np.ndarray]:
    """The VCU and motor of `vehicle` fed a log's own pedal and speed (no driver, no car dynamics).

    Parameters
    ----------
    t_s : array of shape (n_samples,), s
        Evenly spaced sample times (one segment of a log).
    pedal_pct : array of shape (n_samples,), %
        Measured accelerator pedal, 0..100.
    speed_mps : array of shape (n_samples,), m/s
        Measured vehicle speed, >= 0.
    vehicle : VehicleParams
    brake_pct : array of shape (n_samples,), %, optional
        Measured brake pedal (released where None); it matters with `regen` only.
    omega_radps : array of shape (n_samples,), rad/s, optional
        Measured motor speed; by default the speed through the reduction and the rolling radius.
    extra_power_w : array of shape (n_samples,), W, optional
        Battery loads beside the drive and ``aux_power_w`` (the log's heater and air conditioning).
    soc_pct : array of shape (n_samples,), %, optional
        Measured state of charge (NaN where not recorded): the battery's power limits follow it
        (a full pack takes little regeneration, ``battery_cell_voltage_max_v``); by default, and
        where NaN, the limits at the nominal open-circuit voltage.
    initial_torque_nm : float, optional
        The motor torque at the first sample (a log's own): the torque path starts there instead of
        in steady state for the first pedal, which a log that starts mid-manoeuvre (after a cut)
        is not in.
    regen, internal_step_s
        As for :func:`simulate_drive`.

    Returns
    -------
    dict of str to float64 array of shape (n_samples,)
        ``torque_nm`` (the motor's moment), ``torque_demand_nm`` (the VCU's demand) and
        ``battery_power_w`` (terminal power, positive discharging).
    """
    t, dt_out = _check_time(t_s)
    pedal = _check_trace("pedal_pct", pedal_pct, t, 0.0, 100.0)
    speed = _check_trace("speed_mps", speed_mps, t, 0.0, None)
    brake = np.zeros(t.size) if brake_pct is None else _check_trace("brake_pct", brake_pct, t, 0.0, 100.0)
    if omega_radps is None:
        omega = speed * vehicle.gear_ratio / vehicle.wheel_radius_m
    else:
        omega = _check_trace("omega_radps", omega_radps, t, 0.0, None)
    extra = np.zeros(t.size) if extra_power_w is None else _check_trace("extra_power_w", extra_power_w, t,
                                                                        -1e9, None)
    soc = (np.full(t.size, np.nan) if soc_pct is None
           else _check_trace("soc_pct", soc_pct, t, 0.0, 100.0, allow_nan=True) / 100.0)
    n_sub = _sub_steps(internal_step_s, dt_out)
    cfg = _kernel.KRun(regen=bool(regen), closed_loop=False, sample_time_s=float(dt_out), n_sub=int(n_sub),
                       initial_speed_mps=float(speed[0]), initial_soc=0.9)
    out = np.empty((t.size, _kernel.N_REPLAY))
    torque0 = np.nan if initial_torque_nm is None else float(initial_torque_nm)
    if not (initial_torque_nm is None or np.isfinite(torque0)):
        raise ValueError(f"initial_torque_nm: {initial_torque_nm!r}; expected a finite torque in Nm or None")
    _kernel.replay_vcu(kernel_vehicle(vehicle), kernel_map(vehicle), cfg, kernel_cell_table(vehicle), pedal, brake,
                       speed, omega, extra, soc, torque0, out)
    return {"torque_nm": out[:, _kernel.RP_TORQUE].copy(),
            "torque_demand_nm": out[:, _kernel.RP_TORQUE_DEMAND].copy(),
            "battery_power_w": out[:, _kernel.RP_BATTERY_POWER].copy()}
