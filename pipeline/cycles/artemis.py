"""The Artemis-style cycle generator: micro-trips calibrated to the published CADC figures.

Not the official speed tables (see :mod:`pipeline.cycles.base`).

Two sets of targets, from two kinds of source:

- the published figures of each CADC cycle, duration, distance and top speed (André 2004,
  Sci. Total Environ. 334-335, 73-84): met by the calibration, exactly or to 1e-4;
- the driving *character*, measured by us from the official speed tables at 1 Hz with the
  acceleration by central difference, a_i = (v_{i+1} - v_{i-1}) / 2 s, "moving" = v > 2 m/s:

  ============  ============  ===========  =========  =========  =====
  cycle         steady share  accel std    RPA        min accel  stops
  ============  ============  ===========  =========  =========  =====
  urban         4 %           0.86 m/s2    0.30 m/s2  -2.8 m/s2  23
  rural         12 %          0.59 m/s2    0.16 m/s2  -3.8 m/s2  4
  motorway      16 %          0.51 m/s2    0.11 m/s2  -2.9 m/s2  2
  ============  ============  ===========  =========  =========  =====

  (steady share: moving time with abs(a) < 0.05 m/s2; accel std while moving; RPA, relative
  positive acceleration: sum of v a dt over a > 0.1 m/s2 divided by the distance; a stop: a run
  below 1 km/h after the vehicle has moved, so the standstill at the start does not count and
  the one at the end does.) The shape parameters below are our own choices, tuned so that the
  generated cycles land near these values for every seed.

Real drivers never hold a speed flat: the speed wanders by a few km/h around the intended one
with time scales of seconds to tens of seconds, and accelerations vary within a manoeuvre. A
cruise control, as the generator used to make, gives steady shares of about 60 % and half the
acceleration spread of the official tables. Here a band-limited random speed fluctuation
(Gaussian-filtered white noise, two time scales, its amplitude slowly modulated so that calm and
busy stretches alternate) is laid over a skeleton of micro-trips with closed-form ramps. Braking
to a stop is harder than a change of cruise speed, as in the tables (peaks of -2.5 to -3.8 m/s2).
A power limit of a compact BEV keeps every acceleration drivable, a short Hann window keeps the
jerk human (a few m/s3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from evtorque.pipeline.cycles.base import CYCLE_NAMES, CycleTrace, check_sample_time
from evtorque.vehicle.constants import MPS_PER_KMH
from evtorque.pipeline.errors import InputError

ARTEMIS_SOURCE = (
    'André M. (2004), "The ARTEMIS European driving cycles for measuring car pollutant '
    'emissions", Sci. Total Environ. 334-335, 73-84'
)
ARTEMIS_NOTE = (
    "generated from micro-trips to match the published CADC figures; "
    "not the official speed table"
)

# --------------------------------------------------------------------------------------------
# Drivability
# --------------------------------------------------------------------------------------------

# A compact BEV (Nissan Leaf: 80 kW, 280 Nm, 1520 kg) reaches about 2.8 m/s2 at low speed and
# about 0.6 m/s2 net of road load at 130 km/h. Between the two a constant-power hyperbola:
# a_max(v) = min(2.8, P/m / v), with the specific power derived from the 130 km/h figure.
_ACCEL_LOW_SPEED_MPS2 = 2.8
_ACCEL_POWER_W_PER_KG = 0.6 * 130.0 * MPS_PER_KMH  # 0.6 m/s2 at 130 km/h -> 21.7 W/kg at the wheels


def _accel_limit_mps2(speed_mps):
    return np.minimum(_ACCEL_LOW_SPEED_MPS2, _ACCEL_POWER_W_PER_KG / np.maximum(speed_mps, 1e-3))


# --------------------------------------------------------------------------------------------
# Artemis-style generator
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Section:
    """A run of micro-trips with a common speed regime (urban part, rural road, motorway)."""

    trips: tuple[int, int]  # number of micro-trips, inclusive range
    levels: tuple[int, int]  # cruise speed levels per trip, inclusive range
    level_frac: tuple[float, float]  # cruise speed as a fraction of the top speed
    cruise_s: tuple[float, float]  # nominal cruise duration per level, s
    has_top: bool = False  # the cruise at the top speed lies in this section


@dataclass(frozen=True)
class _CycleSpec:
    # Targets: published CADC figures (André 2004, characteristics of the Artemis cycles).
    duration_s: float
    distance_m: float
    max_speed_kmh: float
    sections: tuple[_Section, ...]
    # Shape parameters below are our own choices, not CADC figures (see the module docstring
    # for the character values they are tuned to).
    stop_share: float  # fraction of the duration spent at standstill
    # ramps: a(v) = accel_mps2 * gain / (1 + v / accel_ref_mps), d(v) likewise with decel_*;
    # a gain is drawn per ramp from the range of its kind
    accel_mps2: float = 3.0  # acceleration at standstill (capped by the BEV limit)
    accel_ref_mps: float = 9.0
    accel_gain: tuple[float, float] = (0.6, 1.0)
    decel_mps2: float = 4.0  # deceleration near standstill, braking to a stop
    decel_ref_mps: float = 12.0
    stop_gain: tuple[float, float] = (0.6, 1.0)  # braking to a stop
    slow_gain: tuple[float, float] = (0.2, 0.5)  # a lower cruise speed
    # speed fluctuation: std in km/h and Gaussian kernel width in s of a fast and a slow part
    fast_kmh: float = 2.0
    fast_s: float = 1.2
    slow_kmh: float = 2.5
    slow_s: float = 12.0
    busy_spread: float = 0.3  # log-std of the slow amplitude modulation (calm / busy)
    busy_s: float = 25.0  # its kernel width, s
    smooth_s: float = 1.5  # width of the jerk-limiting Hann window


_SPECS = {
    # durations 993 / 1082 / 1068 / 1068 s, distances 4.87 / 17.27 / 28.74 / 29.55 km, top
    # speeds 57.7 / 111.5 / 131.8 / 150.4 km/h: André (2004), Sci. Total Environ. 334-335.
    # Urban: 23 stops in the official table, so 21-25 short micro-trips of several speed
    # changes with short cruises, and a faster, larger fluctuation (accel std 0.86 m/s2).
    "artemis-urban": _CycleSpec(
        duration_s=993.0, distance_m=4870.0, max_speed_kmh=57.7,
        sections=(_Section((21, 25), (2, 4), (0.30, 0.75), (2.0, 12.0), has_top=True),),
        stop_share=0.26, stop_gain=(0.45, 0.8), fast_kmh=3.0, fast_s=1.0, slow_s=8.0,
    ),
    "artemis-rural": _CycleSpec(
        duration_s=1082.0, distance_m=17270.0, max_speed_kmh=111.5,
        sections=(
            _Section((1, 2), (1, 3), (0.20, 0.40), (10.0, 40.0)),
            _Section((2, 3), (4, 8), (0.40, 0.75), (20.0, 70.0), has_top=True),
        ),
        # the hardest braking of the official tables (-3.8 m/s2) is in the rural cycle
        stop_share=0.04, decel_mps2=5.0, stop_gain=(0.75, 1.0), fast_kmh=3.0,
    ),
    "artemis-motorway130": _CycleSpec(
        duration_s=1068.0, distance_m=28740.0, max_speed_kmh=131.8,
        sections=(
            _Section((1, 1), (1, 2), (0.15, 0.40), (8.0, 25.0)),
            _Section((1, 1), (6, 9), (0.60, 0.93), (55.0, 170.0), has_top=True),
        ),
        # a smaller fast fluctuation: at motorway speed it weighs heavily in the RPA (0.11)
        stop_share=0.02, stop_gain=(0.8, 1.0), fast_kmh=2.2,
    ),
    "artemis-motorway150": _CycleSpec(
        duration_s=1068.0, distance_m=29550.0, max_speed_kmh=150.4,
        sections=(
            _Section((1, 1), (1, 2), (0.13, 0.35), (8.0, 25.0)),
            _Section((1, 1), (6, 9), (0.52, 0.85), (55.0, 170.0), has_top=True),
        ),
        stop_share=0.02, stop_gain=(0.8, 1.0), fast_kmh=2.2,
    ),
}

_TOP = -1.0  # level marker of the cruise at the top speed
_LEVEL_CAP = 0.93  # other cruise levels stay below this fraction of the top speed
_CRUISE_FACTOR_MIN = 0.25  # cruises may shrink to a quarter of their drawn length, no more
# The fluctuation fades in between these skeleton speeds, so that stops stay exact stops.
_FLUCT_FROM_MPS, _FLUCT_FULL_MPS = 1.5, 6.0
_FLUCT_BOUND = 0.5  # the fluctuation stays within this fraction of the skeleton speed


@dataclass
class _Plan:
    """Everything a seed decides; speeds and cruise lengths are scaled during calibration."""

    stops_s: np.ndarray  # (n_trips + 1,) standstill before each trip and at the end
    trips: list[list[float]]  # per trip: level fractions (or _TOP)
    cruise_s: list[np.ndarray]  # per trip: nominal cruise durations, s
    ramp_u: list[np.ndarray]  # per trip: position of each of its n_levels + 1 ramp gains, 0..1
    fluct_mps: np.ndarray  # (n_knots,) speed fluctuation on a 1 s grid from 0 s, m/s


def artemis_cycle(name: str, seed: int = 0, sample_time_s: float = 0.1) -> CycleTrace:
    """Generate an Artemis-style drive cycle.

    The trace is built from seeded micro-trips with a seeded speed fluctuation, then calibrated
    deterministically: the top speed is met exactly, the duration exactly (to the grid), and
    the distance by a bisection on the scale of the cruise speeds, with the cruise durations
    adjusted to keep the duration.

    Parameters
    ----------
    name : str
        One of :data:`CYCLE_NAMES`.
    seed : int
        Non-negative seed; another seed gives another shape with the same figures.
    sample_time_s : float
        Grid step in s, in (0, 1].

    Returns
    -------
    CycleTrace
        ``grade_pct`` is None (flat road); ``metadata`` names the targets and says that this
        is not the official speed table.
    """
    if name not in _SPECS:
        raise InputError(f"cycle {name!r}: unknown; expected one of {', '.join(CYCLE_NAMES)}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise InputError(f"seed: {seed!r}; expected a non-negative integer")
    check_sample_time(sample_time_s)
    spec = _SPECS[name]
    rng = np.random.default_rng([int(seed), CYCLE_NAMES.index(name)])
    plan = _draw_plan(spec, rng)
    speed_factor, cruise_factor = _calibrate(spec, plan, sample_time_s)
    speed = _render(spec, plan, speed_factor, cruise_factor, sample_time_s)
    t_s = np.arange(speed.size) * sample_time_s
    metadata = {
        "kind": "artemis-style",
        "official": False,
        "note": ARTEMIS_NOTE,
        "seed": int(seed),
        "source_of_targets": ARTEMIS_SOURCE,
        "target_duration_s": spec.duration_s,
        "target_distance_m": spec.distance_m,
        "target_max_speed_kmh": spec.max_speed_kmh,
        "sample_time_s": float(sample_time_s),
        "micro_trips": len(plan.trips),
        "speed_factor": float(speed_factor),
        "cruise_factor": float(cruise_factor),
    }
    return CycleTrace(name, t_s, speed, None, metadata)


def _filtered_noise(rng: np.random.Generator, n: int, width_s: float) -> np.ndarray:
    """(n,) white noise on a 1 s grid through a Gaussian kernel of std width_s; unit variance."""
    half = int(math.ceil(4.0 * width_s))
    k = np.arange(-half, half + 1, dtype=float)
    kernel = np.exp(-0.5 * (k / width_s) ** 2)
    kernel /= math.sqrt(np.sum(kernel**2))
    return np.convolve(rng.standard_normal(n + 2 * half), kernel, mode="valid")


def _draw_plan(spec: _CycleSpec, rng: np.random.Generator) -> _Plan:
    trips, cruise, ramp_u = [], [], []
    top_slots = []
    for section in spec.sections:
        for _ in range(rng.integers(section.trips[0], section.trips[1] + 1)):
            n_levels = int(rng.integers(section.levels[0], section.levels[1] + 1))
            if section.has_top:
                top_slots.extend((len(trips), i) for i in range(n_levels))
            trips.append(list(rng.uniform(*section.level_frac, n_levels)))
            cruise.append(rng.uniform(*section.cruise_s, n_levels))
            ramp_u.append(rng.uniform(0.0, 1.0, n_levels + 1))
    trip_index, level_index = top_slots[rng.integers(len(top_slots))]
    trips[trip_index][level_index] = _TOP
    # Each stop is at least as long as the smoothing window plus 1 s, so that the trace is
    # exactly at rest at the start, at the end and in every stop.
    stop_min_s = spec.smooth_s + 1.0
    weights = rng.uniform(0.3, 1.0, len(trips) + 1)
    spare_s = spec.stop_share * spec.duration_s - stop_min_s * weights.size
    if spare_s < 0.0:  # pragma: no cover - guarded by the spec table
        raise RuntimeError("stop_share too small for the number of micro-trips")
    stops = stop_min_s + spare_s * weights / weights.sum()
    # The fluctuation is a function of time over the whole cycle, drawn once: the calibration
    # moves the phases, not the fluctuation, so the distance stays continuous in its scales.
    n_knots = int(math.ceil(spec.duration_s)) + 2
    fast = spec.fast_kmh * MPS_PER_KMH * _filtered_noise(rng, n_knots, spec.fast_s)
    slow = spec.slow_kmh * MPS_PER_KMH * _filtered_noise(rng, n_knots, spec.slow_s)
    busy = np.exp(spec.busy_spread * _filtered_noise(rng, n_knots, spec.busy_s)
                  - 0.5 * spec.busy_spread**2)  # mean 1
    return _Plan(stops, trips, cruise, ramp_u, busy * (fast + slow))


def _levels_mps(spec: _CycleSpec, plan: _Plan, speed_factor: float) -> list[np.ndarray]:
    vmax = spec.max_speed_kmh * MPS_PER_KMH
    out = []
    for fracs in plan.trips:
        fracs = np.asarray(fracs)
        level = np.clip(speed_factor * fracs * vmax, 1.0, _LEVEL_CAP * vmax)
        out.append(np.where(fracs == _TOP, vmax, level))
    return out


def _ramp_rate(spec: _CycleSpec, v0: float, v1: float, u: float) -> tuple[float, float]:
    """(v_ref, signed rate at standstill) of a ramp from v0 to v1 with gain position u."""
    if v1 >= v0:
        lo, hi = spec.accel_gain
        return spec.accel_ref_mps, spec.accel_mps2 * (lo + (hi - lo) * u)
    lo, hi = spec.stop_gain if v1 == 0.0 else spec.slow_gain
    return spec.decel_ref_mps, -spec.decel_mps2 * (lo + (hi - lo) * u)


def _ramp_time_s(spec: _CycleSpec, v0: float, v1: float, u: float) -> float:
    # dv/dt = r0 / (1 + v / v_ref)  =>  (v + v_ref)^2 = (v0 + v_ref)^2 + 2 v_ref r0 t
    ref, rate = _ramp_rate(spec, v0, v1, u)
    return abs((v1 + ref) ** 2 - (v0 + ref) ** 2) / (2.0 * ref * abs(rate))


def _ramp_speed(spec: _CycleSpec, v0: float, v1: float, u: float, tau: np.ndarray):
    ref, rate = _ramp_rate(spec, v0, v1, u)
    square = np.maximum((v0 + ref) ** 2 + 2.0 * ref * rate * tau, 0.0)
    lo, hi = min(v0, v1), max(v0, v1)
    return np.clip(np.sqrt(square) - ref, lo, hi)


def _phases(spec, plan, speed_factor, cruise_factor):
    """Phases as (kind, duration_s, payload), kinds 'stop', 'ramp' and 'cruise'."""
    phases = []
    for trip, levels in enumerate(_levels_mps(spec, plan, speed_factor)):
        phases.append(("stop", plan.stops_s[trip], None))
        v = 0.0
        for i, level in enumerate(levels):
            u = plan.ramp_u[trip][i]
            phases.append(("ramp", _ramp_time_s(spec, v, level, u), (v, level, u)))
            phases.append(("cruise", cruise_factor * plan.cruise_s[trip][i], level))
            v = level
        u = plan.ramp_u[trip][-1]
        phases.append(("ramp", _ramp_time_s(spec, v, 0.0, u), (v, 0.0, u)))
    phases.append(("stop", plan.stops_s[-1], None))
    return phases


def _cruise_factor(spec: _CycleSpec, plan: _Plan, speed_factor: float) -> float:
    """Cruise scale that makes the phases add up to the target duration."""
    fixed = [d for kind, d, _ in _phases(spec, plan, speed_factor, 0.0) if kind != "cruise"]
    nominal = sum(float(np.sum(c)) for c in plan.cruise_s)
    return (spec.duration_s - sum(fixed)) / nominal


def _limit_accel(v: np.ndarray, dt: float) -> np.ndarray:
    """The target speed, followed no faster than the BEV can accelerate (see _accel_limit_mps2)."""
    out = v.tolist()
    low, power = _ACCEL_LOW_SPEED_MPS2 * dt, _ACCEL_POWER_W_PER_KG * dt
    prev = out[0]
    for i in range(1, len(out)):
        cap = prev + (min(low, power / prev) if prev > 1e-3 else low)
        prev = out[i] = min(out[i], cap)
    return np.asarray(out)


def _render(spec, plan, speed_factor, cruise_factor, dt) -> np.ndarray:
    n = int(math.floor(spec.duration_s / dt + 1e-9)) + 1
    t = np.arange(n) * dt
    v = np.zeros(n)
    start = 0.0
    for kind, duration, payload in _phases(spec, plan, speed_factor, cruise_factor):
        i0, i1 = np.searchsorted(t, [start - 1e-9, start + duration - 1e-9])
        if kind == "ramp":
            v[i0:i1] = _ramp_speed(spec, *payload, t[i0:i1] - start)
        elif kind == "cruise":
            v[i0:i1] = payload
        start += duration
    # the fluctuation, faded in above walking pace; a smoothstep keeps the fade free of kinks
    x = np.clip((v - _FLUCT_FROM_MPS) / (_FLUCT_FULL_MPS - _FLUCT_FROM_MPS), 0.0, 1.0)
    fluct = np.interp(t, np.arange(plan.fluct_mps.size, dtype=float), plan.fluct_mps)
    # soft bound at half the skeleton speed: a slow cruise is not driven through a stop
    bound = np.maximum(_FLUCT_BOUND * v, 1e-9)
    v = np.maximum(v + x * x * (3.0 - 2.0 * x) * bound * np.tanh(fluct / bound), 0.0)
    v = _limit_accel(v, dt)
    # A normalised Hann window limits the jerk (about 2 * a / width) and, as the trace is at
    # rest at both ends for longer than the window, keeps the distance and the rest phases.
    width = max(int(round(spec.smooth_s / dt)) | 1, 3)
    kernel = np.hanning(width + 2)[1:-1]
    v = np.convolve(v, kernel / kernel.sum(), mode="same")
    v = np.maximum(v, 0.0)
    return v * (spec.max_speed_kmh * MPS_PER_KMH / v.max())


def _trace_distance_m(speed: np.ndarray, dt: float) -> float:
    return float(dt * (np.sum(speed) - 0.5 * (speed[0] + speed[-1])))


def _calibrate(spec: _CycleSpec, plan: _Plan, dt: float) -> tuple[float, float]:
    """Speed scale (bisection on the distance) and cruise scale (from the duration)."""
    lo, hi = 0.3, 3.0
    if _cruise_factor(spec, plan, hi) < _CRUISE_FACTOR_MIN:
        a, b = lo, hi  # largest speed scale whose cruises keep a quarter of their length
        for _ in range(60):
            mid = 0.5 * (a + b)
            a, b = (mid, b) if _cruise_factor(spec, plan, mid) >= _CRUISE_FACTOR_MIN else (a, mid)
        hi = a

    def excess_m(k: float) -> float:
        c = _cruise_factor(spec, plan, k)
        return _trace_distance_m(_render(spec, plan, k, c, dt), dt) - spec.distance_m

    e_lo, e_hi = excess_m(lo), excess_m(hi)
    if not e_lo <= 0.0 <= e_hi:  # pragma: no cover - the spec table is made to bracket it
        raise RuntimeError(f"cannot calibrate the distance: {e_lo:+.0f} m .. {e_hi:+.0f} m")
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if excess_m(mid) <= 0.0:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-10:
            break
    k = 0.5 * (lo + hi)
    return k, _cruise_factor(spec, plan, k)
