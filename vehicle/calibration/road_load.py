"""Mass, rolling resistance and drag of a real car from its logs' own driving.

Newton's law along the road, with the motor's torque as the only drive force:

    F_wheel(T) - (J / r^2) a = m (a + g sin(theta)) + m C_rr g cos(theta) + (1/2 rho C_d A) v^2

(F_wheel: the torque through the reduction and its efficiency, as the kernel's
``wheel_force_n``; J / r^2: the rotating parts seen at the wheels, from the car's file; a: the
measured speed's derivative; theta: the road grade, zero where the log has none). It is linear in
(m, m C_rr, C_d A). Only rows where the foot is on the accelerator (so no friction brake acts),
the car moves faster than ``SPEED_MIN_MPS`` (rolling resistance and drag both matter, creep and
stops do not) and the acceleration is moderate are used. The fit is robust (Huber weights:
gusts, bumps and the odd friction brake under a lifted foot weigh less) and its uncertainty is the
jackknife over the logs (each log left out once), which respects that neighbouring samples are
not independent.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evtorque.vehicle.calibration.segments import LogSegment, jackknife_se

SPEED_MIN_MPS = 4.0
ACCEL_MAX_MPS2 = 2.5
PEDAL_MIN_PCT = 1.0
SMOOTH_S = 1.0  # central-difference acceleration over this span (the speed's resolution is 0.01 km/h)
HUBER_K = 1.345  # Huber's tuning constant (95 % efficiency under normal errors)


@dataclass(frozen=True)
class RoadLoadFit:
    """Fitted road load with jackknife standard errors, and what was fitted."""

    mass_kg: float
    mass_se_kg: float
    rolling_resist_coef: float
    rolling_resist_se: float
    cda_m2: float
    cda_se_m2: float
    rows: int
    logs: int
    rms_residual_n: float
    per_log_mass_kg: dict[str, float]
    grade_known_share: float
    sample: dict  # a thinned sample of (speed, measured force, modelled force) for the figure


def _acceleration(seg: LogSegment) -> np.ndarray:
    dt = seg.sample_time_s
    n = max(int(round(SMOOTH_S / dt / 2.0)), 1)
    v = seg.speed_mps
    a = np.full(len(v), np.nan)
    if len(v) > 2 * n:
        a[n:-n] = (v[2 * n:] - v[:-2 * n]) / (2 * n * dt)
    return a


def _rows(seg: LogSegment, *, gear_ratio, gear_efficiency, wheel_radius_m, rot_kg, gravity):
    a = _acceleration(seg)
    v = seg.speed_mps
    tq = seg.torque_nm
    force = np.where(tq >= 0.0, tq * gear_ratio * gear_efficiency, tq * gear_ratio / gear_efficiency) / wheel_radius_m
    grade = np.zeros(len(v)) if seg.grade_pct is None else np.nan_to_num(seg.grade_pct)
    theta = np.arctan(grade / 100.0)
    use = ((seg.pedal_pct > PEDAL_MIN_PCT) & (v > SPEED_MIN_MPS) & np.isfinite(a) & (np.abs(a) < ACCEL_MAX_MPS2)
           & np.isfinite(tq))
    y = (force - rot_kg * a)[use]
    x = np.column_stack([(a + gravity * np.sin(theta))[use], (gravity * np.cos(theta))[use], (0.5 * v * v)[use]])
    return x, y, v[use], force[use], seg.grade_pct is not None


def _huber(x: np.ndarray, y: np.ndarray, rho_air: float) -> np.ndarray:
    """(m, m C_rr, C_d A) by iteratively reweighted least squares with Huber weights."""
    xx = x.copy()
    xx[:, 2] *= rho_air
    w = np.ones(len(y))
    beta = np.linalg.lstsq(xx, y, rcond=None)[0]
    for _ in range(20):
        r = y - xx @ beta
        scale = 1.4826 * float(np.median(np.abs(r - np.median(r)))) + 1e-9
        u = np.abs(r) / (HUBER_K * scale)
        w = np.where(u <= 1.0, 1.0, 1.0 / u)
        sw = np.sqrt(w)
        new = np.linalg.lstsq(xx * sw[:, None], y * sw, rcond=None)[0]
        if np.allclose(new, beta, rtol=1e-7, atol=1e-9):
            beta = new
            break
        beta = new
    return beta


def fit_road_load(segments: list[LogSegment], *, gear_ratio: float, gear_efficiency: float, wheel_radius_m: float,
                  rotating_inertia_kg_m2: float, air_density_kg_per_m3: float, gravity_mps2: float) -> RoadLoadFit:
    """Fit mass, rolling resistance coefficient and C_d A to measured segments (see the module).

    Raises
    ------
    ValueError
        Fewer than 200 usable rows, or a fit without a positive mass (no acceleration in the data).
    """
    rot_kg = rotating_inertia_kg_m2 / wheel_radius_m ** 2
    by_log: dict[str, list] = {}
    grade_rows = 0
    total = 0
    for seg in segments:
        x, y, v, f, known = _rows(seg, gear_ratio=gear_ratio, gear_efficiency=gear_efficiency,
                                  wheel_radius_m=wheel_radius_m, rot_kg=rot_kg, gravity=gravity_mps2)
        by_log.setdefault(seg.log, []).append((x, y, v, f))
        total += len(y)
        grade_rows += len(y) if known else 0
    if total < 200:
        raise ValueError(f"segments: {total} rows with the foot on the accelerator above {SPEED_MIN_MPS:g} m/s; "
                         "expected at least 200 for a road-load fit")
    stacked = {k: tuple(np.concatenate([p[i] for p in parts]) for i in range(4)) for k, parts in by_log.items()}
    x = np.concatenate([s[0] for s in stacked.values()])
    y = np.concatenate([s[1] for s in stacked.values()])
    beta = _huber(x, y, air_density_kg_per_m3)
    m, c_r, cda = beta
    if not m > 0:
        raise ValueError(f"segments: the fitted mass is {m:.0f} kg; expected a positive mass (the logs hold too "
                         "little acceleration)")
    per_log = {}
    for k, (xk, yk, _, _) in stacked.items():
        per_log[k] = float(_huber(xk, yk, air_density_kg_per_m3)[0]) if len(yk) >= 200 else float("nan")
    jack = []
    if len(stacked) >= 3:
        for k in stacked:
            xs = np.concatenate([s[0] for j, s in stacked.items() if j != k])
            ys = np.concatenate([s[1] for j, s in stacked.items() if j != k])
            b = _huber(xs, ys, air_density_kg_per_m3)
            jack.append([b[0], b[1] / b[0], b[2]])
    se = jackknife_se(jack, 3)
    xx = x.copy()
    xx[:, 2] *= air_density_kg_per_m3
    resid = y - xx @ beta
    v_all = np.concatenate([s[2] for s in stacked.values()])
    f_all = np.concatenate([s[1] for s in stacked.values()])
    step = max(len(y) // 4000, 1)
    return RoadLoadFit(float(m), float(se[0]), float(c_r / m), float(se[1]), float(cda), float(se[2]), int(len(y)),
                       len(stacked), float(np.sqrt(np.mean(resid ** 2))), per_log, grade_rows / max(total, 1),
                       {"speed_mps": v_all[::step].tolist(), "force_n": f_all[::step].tolist(),
                        "model_n": (xx @ beta)[::step].tolist(), "accel_term_n": (m * x[:, 0])[::step].tolist()})

