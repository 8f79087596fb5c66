"""Derived inputs: regressors a model computes from its measured inputs with known constants.

MATLAB's ``idnlarx`` calls them custom regressors. evtorque has one, ``full_pedal_nm``: the
motor moment a full pedal could ask for at the present motor speed and vehicle speed, from the
car's data sheet (peak moment, peak power, top motor speed) and its top-speed limiter::

    full_pedal_nm = min(T_peak, P_max / |omega|)   (0 above omega_max)
                    capped at g_lim * (v_lim - v)   (>= 0)

The VCU's pedal map asks for a share of this ceiling, so a model given it need not learn the
ceiling's corners from the data: the bend where the peak moment meets the power limit (about
290 rad/s on the default car) and the limiter's cut, 120 Nm per m/s below 150 km/h, which a
sigmoid layer of 15 units otherwise rounds off by 10-15 Nm (measured on rwd_loop, issue 14).
The constants are facts of the car (`vehicle.VehicleParams`), stored with the model; the model's
measured inputs stay the paper's pedal, motor speed and vehicle speed.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from evtorque.ident.errors import IdentError

FULL_PEDAL = "full_pedal_nm"
SOURCES = ("omega_radps", "vx_mps")  # the measured inputs it is computed from


@dataclass(frozen=True)
class FullPedalMoment:
    """The constants of ``full_pedal_nm`` (see the module's text)."""

    torque_peak_nm: float
    power_max_w: float
    omega_max_radps: float
    limiter_speed_mps: float
    limiter_gain_nm_per_mps: float

    def __post_init__(self) -> None:
        _check_positive(self, f"derived input {FULL_PEDAL}")

    @classmethod
    def from_vehicle(cls, params) -> "FullPedalMoment":
        """From a `vehicle.VehicleParams` (or the dict of its fields, as dataset metadata hold it)."""
        from evtorque.vehicle.constants import RADPS_PER_RPM

        values = _vehicle_values(params, {
            "torque_peak_nm": "motor_torque_peak_nm", "power_max_w": "motor_power_max_w",
            "omega_max_radps": "motor_speed_max_rpm", "limiter_speed_mps": "vcu_speed_limiter_mps",
            "limiter_gain_nm_per_mps": "vcu_limiter_gain_nm_per_mps"}, f"derived input {FULL_PEDAL}")
        values["omega_max_radps"] *= RADPS_PER_RPM
        return cls(**values)

    def values(self, omega_radps: np.ndarray, vx_mps: np.ndarray) -> np.ndarray:
        w = np.abs(np.asarray(omega_radps, dtype=np.float64))
        with np.errstate(divide="ignore"):
            envelope = np.where(w * self.torque_peak_nm <= self.power_max_w, self.torque_peak_nm,
                                self.power_max_w / np.maximum(w, 1e-300))
        envelope = np.where(w > self.omega_max_radps, 0.0, envelope)
        cap = np.maximum(self.limiter_gain_nm_per_mps * (self.limiter_speed_mps - np.asarray(vx_mps, dtype=np.float64)), 0.0)
        return np.minimum(envelope, cap)

    def c_expression(self, omega: str, vx: str) -> str:
        """The same in C99 (``omega`` and ``vx`` are C expressions of the measured inputs)."""
        return (f"evt_full_pedal_nm({omega}, {vx}, {self.torque_peak_nm!r}, {self.power_max_w!r}, "
                f"{self.omega_max_radps!r}, {self.limiter_speed_mps!r}, {self.limiter_gain_nm_per_mps!r})")

    def as_dict(self) -> dict:
        return asdict(self)


def _check_positive(constants, what: str) -> None:
    """Every field of a dataclass of constants is a number > 0, else IdentError naming `what`."""
    for name, value in asdict(constants).items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not (np.isfinite(value) and value > 0):
            raise IdentError(f"{what}: {name}={value!r}; expected a number > 0")


def _vehicle_values(params, fields: dict[str, str], what: str) -> dict[str, float]:
    """{our name: float(the vehicle parameter's value)} of a `vehicle.VehicleParams` or the dict of
    its fields (dataset metadata); IdentError naming `what` for a missing one."""
    get = params.get if isinstance(params, dict) else (lambda k: getattr(params, k, None))
    values = {}
    for ours, theirs in fields.items():
        value = get(theirs)
        if value is None:
            raise IdentError(f"{what}: the vehicle parameters have no {theirs}")
        values[ours] = float(value)
    return values


# C of the function c_expression calls (written once into an exported source)
C_FUNCTION = """static double evt_full_pedal_nm(double omega, double vx, double t_peak, double p_max,
                                double omega_max, double v_lim, double g_lim)
{
    double w = fabs(omega), env, cap;
    env = (w * t_peak <= p_max) ? t_peak : p_max / w;
    if (w > omega_max) env = 0.0;
    cap = g_lim * (v_lim - vx);
    if (cap < 0.0) cap = 0.0;
    return env < cap ? env : cap;
}
"""


def derived_spec(derived) -> dict[str, FullPedalMoment]:
    """Check a model's ``derived`` hyperparameter ({name: constants} or None) and build it."""
    if derived is None:
        return {}
    if not isinstance(derived, dict):
        raise IdentError(f"derived: got {derived!r}; expected None or {{{FULL_PEDAL!r}: constants}}")
    out = {}
    for name, consts in derived.items():
        if name != FULL_PEDAL:
            raise IdentError(f"derived: unknown derived input {name!r}; expected {FULL_PEDAL!r}")
        if isinstance(consts, FullPedalMoment):
            out[name] = consts
            continue
        if not isinstance(consts, dict) or set(consts) != set(FullPedalMoment.__dataclass_fields__):
            raise IdentError(f"derived input {name}: got {consts!r}; expected the keys "
                             f"{sorted(FullPedalMoment.__dataclass_fields__)}")
        out[name] = FullPedalMoment(**consts)
    return out


# ---- the tyres' limit: an output limit ---------------------------------------------------------
TYRE_LIMIT = "tyre_limit_nm"
FRICTION = "road_friction"  # the measured inputs it is computed from: this, and vx_mps
SPEED = "vx_mps"


@dataclass(frozen=True)
class TyreLimit:
    """The motor moment at which traction control holds the driven tyres, from the road's friction
    mu, the vehicle speed v and the acceleration a (the backward difference of v over one sample).

    At the limit the driven tyres carry u mu F_z (u the traction control's share of the tyre's
    peak friction c, ``friction_use`` = u c) and the motor force F also spins up the driven parts,
    F = +- u mu F_z + J a / r^2. The driven axle's load is the static one less the load transfer,
    the inertial and grade forces m (a + g sin theta) at the centre of gravity times h / L; the
    grade is not measured, but the car's own balance gives it: m (a + g sin theta) = F - (m_eq - m) a
    - F_roll - F_air. Together (sign + for a front-driven car, whose driven axle loses load as it
    accelerates, - for a rear-driven one; -+ driving / regenerating)::

        F_z = (m g s - (+-h/L) ((J/r^2 - (m_eq - m)) a - F_roll - F_air(v))) / (1 + (+-h/L) (+-u mu))

    and the moment F r / (i eta) (driving) or F r eta / i (regenerating). Exact for the car model
    (`vehicle/_kernel.py` traction_control) up to cos(theta) and the friction brakes: their share of
    a deceleration adds load on the front axle, so a front-driven car's real regenerating limit is at
    least this one. The grade enters through the acceleration: on ice a 3 % climb lowers the
    limit by 0.5 Nm of 33, on a wet road's hard launch the load transfer by 28 Nm of 236 (the static
    limit). leaf_2011 holds 209 Nm on a wet road, 81 on snow, 33 on ice (issue 18).

    The model's output is held within these bounds inside its recursion (its uncut output fed
    back): the traction control's cut, which training data on one slippery surface show at a few
    launches only and no sigmoid layer extrapolates to another friction.
    """

    friction_use: float             # u c
    static_load_n: float            # m g s: the driven axle's static load
    transfer_ratio: float           # h / L, + front-driven, - rear-driven
    driven_inertia_kg: float        # J / r^2 of the driven parts (wheels, half-shafts)
    rotating_mass_kg: float         # m_eq - m: every rotating part's equivalent mass
    rolling_force_n: float          # c_rr m g
    aero_n_per_mps2: float          # F_air = this x v^2
    wheel_radius_m: float
    gear_ratio: float
    gear_efficiency: float

    _POSITIVE = ("friction_use", "static_load_n", "wheel_radius_m", "gear_ratio", "gear_efficiency")

    def __post_init__(self) -> None:
        for name, value in asdict(self).items():
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
                raise IdentError(f"output limit {TYRE_LIMIT}: {name}={value!r}; expected a finite number")
            if name in self._POSITIVE and not value > 0:
                raise IdentError(f"output limit {TYRE_LIMIT}: {name}={value!r}; expected a number > 0")
            if name not in self._POSITIVE and name != "transfer_ratio" and value < 0:
                raise IdentError(f"output limit {TYRE_LIMIT}: {name}={value!r}; expected a number >= 0")
        if not abs(self.transfer_ratio) < 0.5 or self.gear_efficiency > 1:
            raise IdentError(f"output limit {TYRE_LIMIT}: transfer_ratio={self.transfer_ratio!r}, gear_efficiency="
                             f"{self.gear_efficiency!r}; expected |h/L| < 0.5 and an efficiency <= 1")

    @classmethod
    def from_vehicle(cls, params) -> "TyreLimit":
        """From a `vehicle.VehicleParams` (or the dict of its fields, as dataset metadata hold it),
        through the car model's own constants (`vehicle.physics.kernel_vehicle`)."""
        from evtorque.vehicle import vehicle_params_from_dict
        from evtorque.vehicle.physics import kernel_vehicle

        p = vehicle_params_from_dict(dict(params), "dataset metadata vehicle") if isinstance(params, dict) else params
        kv = kernel_vehicle(p)
        weight_n = kv.mass_kg * kv.gravity_mps2
        return cls(friction_use=float(kv.tcs_friction_use * kv.tyre_friction_coef),
                   static_load_n=float(weight_n * kv.driven_static_share),
                   # the kernel's transfer_sign is + where accelerating loads the driven axle (rear-driven)
                   transfer_ratio=float(-kv.transfer_sign * kv.cg_height_m / kv.wheelbase_m),
                   driven_inertia_kg=float(kv.driven_inertia_kg_m2 / kv.wheel_radius_m ** 2),
                   rotating_mass_kg=float(kv.mass_equivalent_kg - kv.mass_kg),
                   rolling_force_n=float(weight_n * kv.rolling_resist_coef),
                   aero_n_per_mps2=float(kv.aero_n_per_mps2),
                   wheel_radius_m=float(kv.wheel_radius_m), gear_ratio=float(kv.gear_ratio),
                   gear_efficiency=float(kv.gear_efficiency))

    def bounds(self, friction, vx_mps, accel_mps2) -> tuple[np.ndarray, np.ndarray]:
        """(lowest, highest) motor moment in Nm at these frictions, speeds and accelerations."""
        mu = np.asarray(friction, dtype=np.float64)
        v = np.asarray(vx_mps, dtype=np.float64)
        a = np.asarray(accel_mps2, dtype=np.float64)
        t = self.transfer_ratio
        grip = self.friction_use * mu
        load = self.static_load_n - t * ((self.driven_inertia_kg - self.rotating_mass_kg) * a
                                         - self.rolling_force_n - self.aero_n_per_mps2 * v * v)
        spin = self.driven_inertia_kg * a
        drive_n = grip * load / (1.0 + t * grip) + spin
        regen_n = -grip * load / (1.0 - t * grip) + spin
        r, i, eta = self.wheel_radius_m, self.gear_ratio, self.gear_efficiency
        return regen_n * r * eta / i, drive_n * r / (i * eta)

    def bounds_of(self, friction, vx_mps, sample_time_s: float) -> tuple[np.ndarray, np.ndarray]:
        """`bounds` of samples 1.. of a record (the acceleration: the backward difference of vx)."""
        v = np.asarray(vx_mps, dtype=np.float64)
        return self.bounds(np.asarray(friction)[1:], v[1:], (v[1:] - v[:-1]) / sample_time_s)

    def c_code(self, mu: str, vx: str, accel: str) -> str:
        """C99 statements that set ``lo`` and ``hi`` (N.m) from C expressions of mu, v and a."""
        t, r, i, eta = self.transfer_ratio, self.wheel_radius_m, self.gear_ratio, self.gear_efficiency
        return (f"double grip = {self.friction_use!r} * ({mu}), a_ = ({accel}), v_ = ({vx});\n"
                f"double load = {self.static_load_n!r} - {t!r} * (({self.driven_inertia_kg!r} - {self.rotating_mass_kg!r}) * a_\n"
                f"    - {self.rolling_force_n!r} - {self.aero_n_per_mps2!r} * v_ * v_);\n"
                f"double spin = {self.driven_inertia_kg!r} * a_;\n"
                f"double hi = (grip * load / (1.0 + {t!r} * grip) + spin) * {r!r} / ({i!r} * {eta!r});\n"
                f"double lo = (-grip * load / (1.0 - {t!r} * grip) + spin) * {r!r} * {eta!r} / {i!r};\n")

    def as_dict(self) -> dict:
        return asdict(self)


def limit_spec(limit) -> TyreLimit | None:
    """Check a model's ``output_limit`` hyperparameter ({TYRE_LIMIT: constants} or None)."""
    if limit is None:
        return None
    if not isinstance(limit, dict) or set(limit) != {TYRE_LIMIT}:
        raise IdentError(f"output_limit: got {limit!r}; expected None or {{{TYRE_LIMIT!r}: constants}}")
    consts = limit[TYRE_LIMIT]
    if isinstance(consts, TyreLimit):
        return consts
    keys = set(TyreLimit.__dataclass_fields__)
    if not isinstance(consts, dict) or set(consts) != keys:
        hint = (" (a model file of before the limit read the acceleration: train it again)"
                if isinstance(consts, dict) and "nm_per_friction" in consts else "")
        raise IdentError(f"output limit {TYRE_LIMIT}: got {consts!r}; expected the keys {sorted(keys)}{hint}")
    return TyreLimit(**consts)


# ---- the motor's torque envelope: what a model's output is checked against --------------------
OMEGA = SOURCES[0]  # the motor speed the envelope depends on
# A free run within the envelope and this much beyond it counts as inside: a model's ordinary error
# where the moment rides the envelope (the default model's largest errors are 1-5 Nm) stays within
# 2 % of the peak moment and 1 Nm (6.6 Nm on leaf_2011); what the check is for is of another order
# (a NARX's free run reached 1,235 Nm on a 250 Nm motor on a real car's log, issue 27).
ENVELOPE_TOLERANCE_SHARE = 0.02
ENVELOPE_TOLERANCE_NM = 1.0


@dataclass(frozen=True)
class TorqueEnvelope:
    """The moment the car's motor can give, min(T_peak, P_max / |omega|), driving and (negative)
    regenerating: the training data's car, stored with the model (``torque_envelope`` of
    model.json). A model's free run outside it is flagged in its metrics, not hidden in its fit."""

    torque_peak_nm: float
    power_max_w: float

    def __post_init__(self) -> None:
        _check_positive(self, "torque envelope")

    @classmethod
    def from_vehicle(cls, params) -> "TorqueEnvelope":
        """From a `vehicle.VehicleParams` (or the dict of its fields, as dataset metadata hold it)."""
        return cls(**_vehicle_values(params, {"torque_peak_nm": "motor_torque_peak_nm",
                                              "power_max_w": "motor_power_max_w"}, "torque envelope"))

    @property
    def tolerance_nm(self) -> float:
        return ENVELOPE_TOLERANCE_SHARE * self.torque_peak_nm + ENVELOPE_TOLERANCE_NM

    def limit_nm(self, omega_radps) -> np.ndarray:
        """min(T_peak, P_max / |omega|), Nm, of the shape of `omega_radps`."""
        w = np.abs(np.asarray(omega_radps, dtype=np.float64))
        with np.errstate(divide="ignore"):  # as FullPedalMoment and the car model have it
            return np.where(w * self.torque_peak_nm <= self.power_max_w, self.torque_peak_nm,
                            self.power_max_w / np.maximum(w, 1e-300))

    def check(self, torque_nm, omega_radps) -> dict:
        """The metrics' envelope figures of a modelled moment at these motor speeds (arrays of one
        shape): ``envelope_exceeded`` (a sample beyond the envelope and the tolerance, or not finite),
        ``envelope_excess_max_nm`` (the largest |moment| beyond the envelope, 0 if none; None if the
        moment is not finite) and ``samples_outside_envelope``."""
        y = np.asarray(torque_nm, dtype=np.float64)
        limit = self.limit_nm(omega_radps)
        outside = ~(np.abs(y) <= limit + self.tolerance_nm)  # NaN (a diverged free run) is outside
        finite = bool(np.isfinite(y).all())
        excess = float(max(0.0, np.max(np.abs(y) - limit))) if finite and y.size else (0.0 if finite else None)
        return {"envelope_exceeded": bool(outside.any()), "envelope_excess_max_nm": excess,
                "samples_outside_envelope": int(outside.sum())}

    def as_dict(self) -> dict:
        return {**asdict(self), "tolerance_nm": self.tolerance_nm}

    @classmethod
    def from_dict(cls, d) -> "TorqueEnvelope":
        if not isinstance(d, dict) or not {"torque_peak_nm", "power_max_w"} <= set(d):
            raise IdentError(f"torque envelope: got {d!r}; expected torque_peak_nm and power_max_w")
        return cls(d["torque_peak_nm"], d["power_max_w"])
