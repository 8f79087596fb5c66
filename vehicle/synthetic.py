"""Deterministic synthetic drives (target speed and hilly route) for tests and benchmarks.

Not a traffic model: smooth speed changes between city, suburban and highway cruise speeds with
stops, on a rolling road profile. The same seed gives the same trace.
"""

from __future__ import annotations

import math

import numpy as np

from evtorque.vehicle.constants import KMH_PER_MPS
from evtorque.vehicle.route import RouteProfile

# (share of the segments, cruise speeds km/h, peak acceleration m/s^2, stop probability)
_ROAD_CLASSES = (
    ("urban", 0.45, (30.0, 50.0), 1.6, 0.6),
    ("suburban", 0.30, (50.0, 80.0), 1.3, 0.3),
    ("highway", 0.25, (100.0, 145.0), 0.9, 0.0),
)


def _ramp(v_from: float, v_to: float, accel_mps2: float, dt_s: float) -> np.ndarray:
    """Cosine speed change whose peak acceleration is ``accel_mps2`` (smooth jerk)."""
    duration = abs(v_to - v_from) * math.pi / (2.0 * accel_mps2)
    n = max(int(round(duration / dt_s)), 1)
    tau = np.arange(1, n + 1) / n
    return v_from + (v_to - v_from) * 0.5 * (1.0 - np.cos(math.pi * tau))


def synthetic_speed_trace(duration_s: float, dt_s: float = 0.1, seed: int = 0,
                          accel_scale: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """A target speed trace of the given length.

    Parameters
    ----------
    duration_s : float, s
    dt_s : float, s
        Sample time.
    seed : int
    accel_scale : float
        Scales every peak acceleration and deceleration (1: feasible for a compact BEV).

    Returns
    -------
    t_s, v_target_mps : arrays of shape (n_samples,)
    """
    rng = np.random.default_rng(seed)
    n_total = int(round(duration_s / dt_s)) + 1
    pieces = [np.zeros(int(round(5.0 / dt_s)))]
    v = 0.0
    length = pieces[0].size
    names = [c[0] for c in _ROAD_CLASSES]
    shares = np.array([c[1] for c in _ROAD_CLASSES])
    while length < n_total:
        klass = _ROAD_CLASSES[names.index(rng.choice(names, p=shares / shares.sum()))]
        _, _, (v_lo, v_hi), accel, p_stop = klass
        v_cruise = rng.uniform(v_lo, v_hi) / KMH_PER_MPS  # a division, as before: * MPS_PER_KMH rounds differently
        a = accel * accel_scale * rng.uniform(0.7, 1.2)
        segment = [_ramp(v, v_cruise, a if v_cruise > v else 1.4 * a, dt_s)]
        cruise_s = rng.uniform(15.0, 90.0)
        n_cruise = int(round(cruise_s / dt_s))
        wobble = 0.03 * v_cruise * np.sin(np.linspace(0.0, rng.uniform(1.0, 4.0) * math.pi, n_cruise))
        segment.append(v_cruise + wobble)
        v = float(segment[-1][-1])
        if rng.uniform() < p_stop:
            segment.append(_ramp(v, 0.0, 1.5 * a, dt_s))
            segment.append(np.zeros(int(round(rng.uniform(5.0, 30.0) / dt_s))))
            v = 0.0
        piece = np.concatenate(segment)
        pieces.append(piece)
        length += piece.size
    v_target = np.maximum(np.concatenate(pieces)[:n_total], 0.0)
    t = np.arange(n_total) * dt_s
    return t, v_target


def synthetic_route(length_m: float, seed: int = 0, base_elevation_m: float = 250.0,
                    relief_m: float = 180.0, step_m: float = 10.0) -> RouteProfile:
    """A rolling road: a sum of smooth hills, grades up to about 7 %.

    Parameters
    ----------
    length_m : float, m
    seed : int
    base_elevation_m, relief_m : float, m
        Mean elevation and the amplitude of the largest hill.
    step_m : float, m
        Spacing of the profile points.
    """
    rng = np.random.default_rng(seed + 1000)
    s = np.arange(0.0, length_m + step_m, step_m)
    h = np.full(s.size, base_elevation_m)
    # wavelengths from 600 m to 20 km; the slope of each hill is 2 pi amplitude / wavelength
    # (5.7 %, 3.4 %, 1.5 %, 0.9 % for the default relief)
    for wavelength, amplitude in ((20000.0, relief_m), (5000.0, 0.15 * relief_m), (1500.0, 0.02 * relief_m),
                                  (600.0, 0.005 * relief_m)):
        phase = rng.uniform(0.0, 2.0 * math.pi)
        h += amplitude * np.sin(2.0 * math.pi * s / wavelength + phase)
    return RouteProfile.from_elevation(s, h)
