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

from ident.errors import IdentError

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
        for name, value in asdict(self).items():
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (np.isfinite(value) and value > 0):
                raise IdentError(f"derived input {FULL_PEDAL}: {name}={value!r}; expected a number > 0")

    @classmethod
    def from_vehicle(cls, params) -> "FullPedalMoment":
        """From a `vehicle.VehicleParams` (or the dict of its fields, as dataset metadata hold it)."""
        from vehicle.constants import RADPS_PER_RPM

        get = params.get if isinstance(params, dict) else (lambda k: getattr(params, k, None))
        fields = {"torque_peak_nm": "motor_torque_peak_nm", "power_max_w": "motor_power_max_w",
                  "omega_max_radps": "motor_speed_max_rpm", "limiter_speed_mps": "vcu_speed_limiter_mps",
                  "limiter_gain_nm_per_mps": "vcu_limiter_gain_nm_per_mps"}
        values = {}
        for ours, theirs in fields.items():
            value = get(theirs)
            if value is None:
                raise IdentError(f"derived input {FULL_PEDAL}: the vehicle parameters have no {theirs}")
            values[ours] = float(value)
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
FRICTION = "road_friction"  # the measured input it is computed from


@dataclass(frozen=True)
class TyreLimit:
    """The motor moment at which traction control holds the driven tyres, per unit of road
    friction: ``u c m g s r / ((1 - k_j) i eta)`` with the VCU's friction use u, the tyre's peak
    friction c, the static load m g s on the driven axle, the driven parts' inertia share k_j,
    wheel radius r, gear ratio i and efficiency eta (`vehicle` parameters; load transfer left
    out: at the launches and climbs of the laps it changes the load by 1-2 %). The model's output
    is held within +- this times road_friction inside its recursion: the traction control's cut,
    which training data on one slippery surface show at a few launches only and no sigmoid layer
    extrapolates to another friction. About 338 Nm per unit on leaf_2011: 84 Nm on snow, 34 Nm on
    ice (the laps' traction control holds 81 and 33 Nm)."""

    nm_per_friction: float

    def __post_init__(self) -> None:
        v = self.nm_per_friction
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (np.isfinite(v) and v > 0):
            raise IdentError(f"output limit {TYRE_LIMIT}: nm_per_friction={v!r}; expected a number > 0")

    @classmethod
    def from_vehicle(cls, params) -> "TyreLimit":
        """From a `vehicle.VehicleParams` (or the dict of its fields, as dataset metadata hold it)."""
        from vehicle import vehicle_params_from_dict
        from vehicle.constants import GRAVITY_MPS2

        p = vehicle_params_from_dict(dict(params), "dataset metadata vehicle") if isinstance(params, dict) else params
        k_j = p.driven_inertia_kg_m2 / p.wheel_radius_m ** 2 / p.mass_equivalent_kg
        share = p.front_axle_share if p.driven_axle == "front" else 1.0 - p.front_axle_share
        force = p.vcu_tcs_friction_use * p.tyre_friction_coef * p.mass_kg * GRAVITY_MPS2 * share / (1.0 - k_j)
        return cls(float(force * p.wheel_radius_m / (p.gear_ratio * p.gear_efficiency)))

    def values(self, friction: np.ndarray) -> np.ndarray:
        return self.nm_per_friction * np.asarray(friction, dtype=np.float64)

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
    if not isinstance(consts, dict) or set(consts) != {"nm_per_friction"}:
        raise IdentError(f"output limit {TYRE_LIMIT}: got {consts!r}; expected the key nm_per_friction")
    return TyreLimit(**consts)
