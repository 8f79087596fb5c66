"""Parameters of the driver model (gains and driving style).

The driver turns a target speed trace into accelerator and brake pedal (the control law itself
runs in the numba kernel, ``vehicle/_kernel.py``):

- desired acceleration = feedforward (slope of the target speed at ``t + preview_s``, averaged
  over ``preview_window_s``) + ``speed_gain_per_s`` x speed error; the error compares the target
  and the car's speed as perceived ``reaction_delay_s`` ago;
- catch-up: the distance the car has fallen behind the target (clipped to ``gap_max_m``) raises
  the reference speed by ``gap_gain_per_s`` x gap, at most ``catch_up_speed_max_mps`` and never
  above the posted limit;
- an inverse road-load model (aero, rolling, grade at the car's position, inertia with rotating
  masses) turns the desired acceleration into a wheel force, and the inverse of the VCU pedal map
  into a pedal position (saturating at 100 % when the car cannot follow);
- hysteresis between accelerator and brake (coasting band), one foot (never both pedals),
  pedal rate limits, a foot that holds the accelerator while its aim stays within a band, a
  foot that lifts off altogether for a moment where it wants regeneration (as one-pedal drivers
  slow down), and a brake hold at standstill.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from evtorque.vehicle.errors import DriverParamsError
from evtorque.vehicle.tomlfile import read_toml

DEFAULT_DRIVER = "default"  # the name of DriverParams() (no file)


@dataclass(frozen=True)
class DriverParams:
    """Gains and style of the driver model; the defaults give a calm but attentive driver."""

    speed_gain_per_s: float = 1.0
    """Desired acceleration per unit speed error, (m/s^2)/(m/s); from about 2.25 up the foot
    starts to oscillate (rwd_loop with the calibrated i3)."""
    gap_gain_per_s: float = 0.05
    """Extra reference speed per metre behind the target, (m/s)/m."""
    gap_max_m: float = 40.0
    """Distance deficit the driver still tries to recover, m."""
    catch_up_speed_max_mps: float = 2.5
    """Largest speed the driver adds to catch up, m/s."""
    preview_s: float = 0.6
    """Look-ahead on the target speed for the feedforward acceleration, s."""
    preview_window_s: float = 1.0
    """Window of the central difference giving the target's slope, s."""
    reaction_delay_s: float = 0.25
    """Delay of the perceived speed, s."""
    accel_max_mps2: float = 4.5
    """Largest acceleration the driver asks for, m/s^2 (beyond the car's ability: full pedal)."""
    decel_max_mps2: float = 8.0
    """Largest deceleration the driver asks for, m/s^2."""
    pedal_rate_up_pct_per_s: float = 150.0
    pedal_rate_down_pct_per_s: float = 250.0
    brake_rate_up_pct_per_s: float = 200.0
    brake_rate_down_pct_per_s: float = 200.0
    brake_threshold_mps2: float = 0.25
    """Deceleration beyond coasting before the foot goes to the brake, m/s^2."""
    accel_threshold_mps2: float = 0.05
    """Acceleration beyond coasting before the foot goes back to the accelerator, m/s^2."""
    hold_brake_pct: float = 30.0
    """Brake pedal held at standstill, %."""
    stop_speed_mps: float = 0.05
    """Below this speed (car and target) the driver holds the car on the brake, m/s."""
    start_speed_mps: float = 0.1
    """Target speed (with preview) at which the driver releases the hold, m/s."""
    pedal_hold_band_pct: float = 1.2
    """A foot that holds: while the pedal the driver aims at lies within this band of where the
    accelerator is, the foot only creeps (below); beyond it, it moves at its rates until the aim
    is within the band again (a play, as in a backlash). Coasting is an aim of zero like any
    other (the foot comes off once it rests on less than half the band); going for the brake
    and flooring the pedal are never held, %.
    0: re-aimed every step (the driver before issue 26: 52 reversals a minute against the i3
    drivers' 24-46). 1.2 with the creep below puts the reversals, the pedal-rate distribution
    and the holds of rwd_loop seed 0 with the calibrated i3 inside the spread of the 32 i3
    trips (``evtorque realism --against``; fitted to all 32, a setting, so not a test of them);
    the drivers of those trips (``i3_drivers``, ``load_driver_params``) hold a wider band."""
    pedal_creep_time_s: float = 0.4
    """Within the hold band a foot on the pedal is not quite still: it creeps towards its aim as
    a first-order lag of this time constant, s (a foot off the pedal stays off). 0: held exactly."""
    pedal_liftoff_regen_nm: float = 25.0
    """A wish for more regeneration than this (the motor torque the driver's force asks for, below
    -this) takes the foot off the accelerator altogether, Nm: one-pedal drivers slow down by
    lifting off briefly, not by easing to the pedal the force needs; only where lifting off gives
    at least this much regeneration (a one-pedal car; elsewhere the foot eases to its aim)."""
    pedal_liftoff_min_s: float = 0.0
    """A lifted foot stays off at least this long, and while the wish lasts, then goes back to its
    aim, s. 0 (the default): no lift-offs. The 32 i3 trips lift off and come back while moving
    1.17 times a km, from a pedal of 30 % (median; 20-42 % inter-quartile), off for 0.9 s
    (0.5-1.9 s): see the ``i3_drivers`` file."""

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise DriverParamsError(f"DriverParams: field {field.name!r} = {value!r}; expected a finite number")
            allow_zero = field.name in ("gap_gain_per_s", "gap_max_m", "catch_up_speed_max_mps", "preview_s",
                                        "reaction_delay_s", "accel_threshold_mps2", "pedal_hold_band_pct",
                                                "pedal_creep_time_s", "pedal_liftoff_regen_nm",
                                                "pedal_liftoff_min_s")
            if value < 0.0 or (value == 0.0 and not allow_zero):
                expected = "a number >= 0" if allow_zero else "a number > 0"
                raise DriverParamsError(f"DriverParams: field {field.name!r} = {value!r}; expected {expected}")
        if self.pedal_hold_band_pct > 20.0:
            raise DriverParamsError(
                f"DriverParams: field 'pedal_hold_band_pct' = {self.pedal_hold_band_pct!r}; expected at most 20 %"
            )
        if self.hold_brake_pct > 100.0:
            raise DriverParamsError(f"DriverParams: field 'hold_brake_pct' = {self.hold_brake_pct!r}; expected at most 100")
        if self.start_speed_mps < self.stop_speed_mps:
            raise DriverParamsError(
                f"DriverParams: field 'start_speed_mps' = {self.start_speed_mps!r}; "
                f"expected at least stop_speed_mps = {self.stop_speed_mps!r}"
            )
        if self.reaction_delay_s > 5.0:
            raise DriverParamsError(
                f"DriverParams: field 'reaction_delay_s' = {self.reaction_delay_s!r}; expected at most 5 s"
            )


def _drivers_dir() -> Path:
    return Path(str(resources.files("evtorque.vehicle") / "drivers"))


def available_drivers() -> list[str]:
    """Names of the driver files shipped in ``vehicle/drivers/`` (without ``.toml``), and the default."""
    return [DEFAULT_DRIVER] + sorted(p.stem for p in _drivers_dir().glob("*.toml"))


DRIVER_FILE_KEYS = ("name", "description", "driver", "ego")  # what a driver file may hold


def _driver_file(name_or_path: str | Path) -> Path:
    text = str(name_or_path)
    if isinstance(name_or_path, Path) or text.endswith(".toml") or "/" in text or "\\" in text:
        return Path(name_or_path)
    path = _drivers_dir() / f"{text}.toml"
    if not path.is_file():
        raise DriverParamsError(f"driver {text!r}: no file {path.name} in vehicle/drivers; expected one of "
                                f"{available_drivers()} or a TOML file")
    return path


def load_driver_ego(name_or_path: str | Path | None = None) -> tuple[dict, str]:
    """A driver file's ``[ego]`` table (how that person drives the SUMO ego: fields of
    ``pipeline.scenario.model.EgoStyle`` over the scenario's [ego], checked there) and where it is
    from; ({}, "") for the default driver or a file without one."""
    if name_or_path is None or str(name_or_path) == DEFAULT_DRIVER:
        return {}, ""
    path = _driver_file(name_or_path)
    doc = read_toml(path, "a driver TOML file ([driver] with DriverParams fields)", DriverParamsError)
    table = doc.get("ego", {})
    if not isinstance(table, dict):
        raise DriverParamsError(f"{path}: ego = {table!r}; expected a table [ego] of the ego's style")
    return table, f"{path} [ego]"


def load_driver_params(name_or_path: str | Path | None = None) -> DriverParams:
    """A driver: ``default`` (or None) is ``DriverParams()``; another bare name is looked up as
    ``vehicle/drivers/NAME.toml``; anything with a directory part or a ``.toml`` suffix is read as
    is. The file's ``[driver]`` table sets fields of DriverParams (the others keep their
    defaults); ``name`` and ``description`` at the top say whose driving it is; an ``[ego]`` table
    says how the same person drives the SUMO ego (`load_driver_ego`).

    Raises DriverParamsError naming the file and the field: no such file, not TOML, a field that
    is not a driver parameter, a value out of its range.
    """
    if name_or_path is None or str(name_or_path) == DEFAULT_DRIVER:
        return DriverParams()
    path = _driver_file(name_or_path)
    doc = read_toml(path, "a driver TOML file ([driver] with DriverParams fields)", DriverParamsError)
    table = doc.get("driver")
    if not isinstance(table, dict):
        raise DriverParamsError(f"{path}: no [driver] table; expected a driver TOML file ([driver] with DriverParams "
                                "fields)")
    unknown = sorted(set(doc) - set(DRIVER_FILE_KEYS))
    if unknown:
        raise DriverParamsError(f"{path}: unknown key {unknown[0]!r}; expected {', '.join(DRIVER_FILE_KEYS)}")
    names = [f.name for f in dataclasses.fields(DriverParams)]
    for key in table:
        if key not in names:
            raise DriverParamsError(f"{path}: field {key!r} is not a driver parameter; expected one of {names}")
    try:
        return DriverParams(**table)
    except DriverParamsError as exc:
        raise DriverParamsError(f"{path}: {exc}") from None

