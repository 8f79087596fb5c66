"""The Artemis-style cycle generator: micro-trips calibrated to the published CADC figures.

Not the official speed tables (see :mod:`pipeline.cycles.base`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pipeline.cycles.base import CYCLE_NAMES, CycleTrace, check_sample_time
from vehicle.constants import MPS_PER_KMH
from pipeline.errors import InputError

ARTEMIS_SOURCE = (
    'André M. (2004), "The ARTEMIS European driving cycles for measuring car pollutant '
    'emissions", Sci. Total Environ. 334-335, 73-84'
)
ARTEMIS_NOTE = (
    "generated from micro-trips to match the published CADC figures; "
    "not the official speed table"
)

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
    # Shape parameters below are our own choices, not CADC figures. They give accelerations
    # of 1.5-3 m/s2 from standstill falling to about 0.3-0.5 m/s2 at 130 km/h, decelerations
    # of 1-1.6 m/s2 in town and a few tenths of m/s2 at motorway speed, as in measured driving;
    # the smoothing takes a few tenths off the peaks.
    stop_share: float  # fraction of the duration spent at standstill
    accel_mps2: float = 2.4  # acceleration capability at standstill
    accel_ref_mps: float = 9.0  # a(v) = accel_mps2 / (1 + v / accel_ref_mps)
    decel_mps2: float = 1.6  # deceleration at standstill
    decel_ref_mps: float = 20.0  # d(v) = decel_mps2 / (1 + v / decel_ref_mps)
    fluct_mps: float = 0.4  # amplitude of the speed fluctuation while cruising
    smooth_s: float = 3.0  # width of the jerk-limiting smoothing window


_SPECS = {
    # durations 993 / 1082 / 1068 / 1068 s, distances 4.87 / 17.27 / 28.74 / 29.55 km, top
    # speeds 57.7 / 111.5 / 131.8 / 150.4 km/h: André (2004), Sci. Total Environ. 334-335.
    "artemis-urban": _CycleSpec(
        duration_s=993.0, distance_m=4870.0, max_speed_kmh=57.7,
        sections=(_Section((10, 14), (1, 3), (0.22, 0.65), (8.0, 40.0), has_top=True),),
        stop_share=0.26, accel_mps2=3.0, fluct_mps=0.3, smooth_s=2.5,
    ),
    "artemis-rural": _CycleSpec(
        duration_s=1082.0, distance_m=17270.0, max_speed_kmh=111.5,
        sections=(
            _Section((1, 2), (1, 3), (0.20, 0.40), (10.0, 40.0)),
            _Section((2, 3), (3, 6), (0.40, 0.75), (30.0, 100.0), has_top=True),
        ),
        stop_share=0.04, fluct_mps=0.5, smooth_s=3.5,
    ),
    "artemis-motorway130": _CycleSpec(
        duration_s=1068.0, distance_m=28740.0, max_speed_kmh=131.8,
        sections=(
            _Section((1, 1), (1, 2), (0.15, 0.40), (8.0, 25.0)),
            _Section((1, 1), (6, 9), (0.60, 0.93), (55.0, 170.0), has_top=True),
        ),
        stop_share=0.02, fluct_mps=0.7, smooth_s=4.0,
    ),
    "artemis-motorway150": _CycleSpec(
        duration_s=1068.0, distance_m=29550.0, max_speed_kmh=150.4,
        sections=(
            _Section((1, 1), (1, 2), (0.13, 0.35), (8.0, 25.0)),
            _Section((1, 1), (6, 9), (0.52, 0.85), (55.0, 170.0), has_top=True),
        ),
        stop_share=0.02, fluct_mps=0.7, smooth_s=4.0,
    ),
}

_TOP = -1.0  # level marker of the cruise at the top speed
_LEVEL_CAP = 0.93  # other cruise levels stay below this fraction of the top speed
_CRUISE_FACTOR_MIN = 0.25  # cruises may shrink to a quarter of their drawn length, no more


@dataclass
class _Plan:
    """Everything a seed decides; speeds and cruise lengths are scaled during calibration."""

    stops_s: np.ndarray  # (n_trips + 1,) standstill before each trip and at the end
    trips: list[list[float]]  # per trip: level fractions (or _TOP)
    cruise_s: list[np.ndarray]  # per trip: nominal cruise durations, s
    accel_gain: list[np.ndarray]  # per trip: rate multiplier of each of its n_levels + 1 ramps
    fluct: list[np.ndarray]  # per trip: (n_levels, 3, 3) periods s, phases rad, weights


def artemis_cycle(name: str, seed: int = 0, sample_time_s: float = 0.1) -> CycleTrace:
    """Generate an Artemis-style drive cycle.

    The trace is built from seeded micro-trips, then calibrated deterministically: the top
    speed is met exactly, the duration exactly (to the grid), and the distance by a bisection
    on the scale of the cruise speeds, with the cruise durations adjusted to keep the duration.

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


def _draw_plan(spec: _CycleSpec, rng: np.random.Generator) -> _Plan:
    trips, cruise, gains, fluct = [], [], [], []
    top_slots = []
    for section in spec.sections:
        for _ in range(rng.integers(section.trips[0], section.trips[1] + 1)):
            n_levels = int(rng.integers(section.levels[0], section.levels[1] + 1))
            if section.has_top:
                top_slots.extend((len(trips), i) for i in range(n_levels))
            trips.append(list(rng.uniform(*section.level_frac, n_levels)))
            cruise.append(rng.uniform(*section.cruise_s, n_levels))
            gains.append(rng.uniform(0.65, 1.0, n_levels + 1))
            periods = rng.uniform(10.0, 40.0, (n_levels, 1, 3))
            phases = rng.uniform(0.0, 2.0 * np.pi, (n_levels, 1, 3))
            weights = rng.uniform(0.2, 1.0, (n_levels, 1, 3))
            weights /= weights.sum(axis=2, keepdims=True)
            fluct.append(np.concatenate([periods, phases, weights], axis=1))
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
    return _Plan(stops, trips, cruise, gains, fluct)


def _levels_mps(spec: _CycleSpec, plan: _Plan, speed_factor: float) -> list[np.ndarray]:
    vmax = spec.max_speed_kmh * MPS_PER_KMH
    out = []
    for fracs in plan.trips:
        fracs = np.asarray(fracs)
        level = np.clip(speed_factor * fracs * vmax, 1.0, _LEVEL_CAP * vmax)
        out.append(np.where(fracs == _TOP, vmax, level))
    return out


def _ramp_time_s(spec: _CycleSpec, v0: float, v1: float, gain: float) -> float:
    # dv/dt = a0 / (1 + v / v_ref)  =>  (v + v_ref)^2 = (v0 + v_ref)^2 + 2 v_ref a0 t
    if v1 >= v0:
        ref, rate = spec.accel_ref_mps, spec.accel_mps2 * gain
    else:
        ref, rate = spec.decel_ref_mps, spec.decel_mps2 * gain
    return abs((v1 + ref) ** 2 - (v0 + ref) ** 2) / (2.0 * ref * rate)


def _ramp_speed(spec: _CycleSpec, v0: float, v1: float, gain: float, tau: np.ndarray):
    if v1 >= v0:
        ref, rate = spec.accel_ref_mps, spec.accel_mps2 * gain
    else:
        ref, rate = spec.decel_ref_mps, -spec.decel_mps2 * gain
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
            gain = plan.accel_gain[trip][i]
            phases.append(("ramp", _ramp_time_s(spec, v, level, gain), (v, level, gain)))
            duration = cruise_factor * plan.cruise_s[trip][i]
            is_top = plan.trips[trip][i] == _TOP
            phases.append(("cruise", duration, (level, plan.fluct[trip][i], is_top)))
            v = level
        gain = plan.accel_gain[trip][-1]
        phases.append(("ramp", _ramp_time_s(spec, v, 0.0, gain), (v, 0.0, gain)))
    phases.append(("stop", plan.stops_s[-1], None))
    return phases


def _cruise_factor(spec: _CycleSpec, plan: _Plan, speed_factor: float) -> float:
    """Cruise scale that makes the phases add up to the target duration."""
    fixed = [d for kind, d, _ in _phases(spec, plan, speed_factor, 0.0) if kind != "cruise"]
    nominal = sum(float(np.sum(c)) for c in plan.cruise_s)
    return (spec.duration_s - sum(fixed)) / nominal


def _render(spec, plan, speed_factor, cruise_factor, dt) -> np.ndarray:
    n = int(math.floor(spec.duration_s / dt + 1e-9)) + 1
    t = np.arange(n) * dt
    v = np.zeros(n)
    start = 0.0
    for kind, duration, payload in _phases(spec, plan, speed_factor, cruise_factor):
        i0, i1 = np.searchsorted(t, [start - 1e-9, start + duration - 1e-9])
        tau = t[i0:i1] - start
        if kind == "ramp":
            v[i0:i1] = _ramp_speed(spec, *payload, tau)
        elif kind == "cruise":
            level, (periods, phase, weights), is_top = payload
            wave = np.sum(weights[:, None] * np.sin(
                2.0 * np.pi * tau[None, :] / periods[:, None] + phase[:, None]), axis=0)
            taper = np.sin(np.pi * tau / duration) ** 2
            # the top cruise only dips below the top speed, so that the top speed is its level
            wave = -0.5 * (1.0 + wave) if is_top else wave
            v[i0:i1] = level + spec.fluct_mps * taper * wave
        start += duration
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
