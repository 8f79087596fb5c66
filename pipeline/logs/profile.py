"""The road grade of a log from its elevation channel, cleaned as imported roads are.

The elevation is a function of where the car is, not of time: the samples are put on a grid of
``GRID_STEP_M`` along the distance driven, each weighted by the distance it covers (a standing
car adds nothing, so an elevation that drifts while the car waits at a light has no weight), and
the profile is the robust Whittaker-Henderson smoother of the OSM import
(:mod:`pipeline.scenario.osm.elevation`: the same penalty on the change of grade, the same
wavelength it halves, the same Tukey reweighting and robust scale floor) in one dimension. The
grade is the slope of that profile at each sample. Stretches without a measured elevation (held
in time, interpolated) get the smoother's straight line between their neighbours, as tunnels do.
"""

from __future__ import annotations

import numpy as np

from evtorque.pipeline.scenario.osm.elevation import LAMBDA_M4, ROBUST_ROUNDS, ROBUST_SCALE_MIN_M, TENSION_M2, TUKEY_C

GRID_STEP_M = 10.0


def _solve_banded_spd(diag0: np.ndarray, diag1: np.ndarray, diag2: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Solve A x = b for a symmetric positive definite pentadiagonal A (Cholesky, band 2).

    diag0 (n,), diag1 (n-1,), diag2 (n-2,) are the main and the first two upper diagonals.
    """
    n = len(diag0)
    l0 = np.zeros(n)
    l1 = np.zeros(n)  # l1[i] = L[i, i-1]
    l2 = np.zeros(n)  # l2[i] = L[i, i-2]
    for i in range(n):
        if i >= 2:
            l2[i] = diag2[i - 2] / l0[i - 2]
        if i >= 1:
            l1[i] = (diag1[i - 1] - (l2[i] * l1[i - 1] if i >= 2 else 0.0)) / l0[i - 1]
        l0[i] = np.sqrt(max(diag0[i] - l1[i] ** 2 - l2[i] ** 2, 1e-300))
    y = np.zeros(n)
    for i in range(n):
        y[i] = (b[i] - (l1[i] * y[i - 1] if i >= 1 else 0.0) - (l2[i] * y[i - 2] if i >= 2 else 0.0)) / l0[i]
    x = np.zeros(n)
    for i in range(n - 1, -1, -1):
        x[i] = (y[i] - (l1[i + 1] * x[i + 1] if i + 1 < n else 0.0) - (l2[i + 2] * x[i + 2] if i + 2 < n else 0.0)) / l0[i]
    return x


def _smooth(y: np.ndarray, w: np.ndarray, h: float) -> np.ndarray:
    """argmin sum w (z - y)^2 + LAMBDA h sum (second difference / h^2)^2 + TENSION h sum (first diff / h)^2."""
    n = len(y)
    if n < 3:
        return np.full(n, np.sum(w * y) / max(np.sum(w), 1e-12))
    lam = LAMBDA_M4 / h ** 3  # LAMBDA * h * (1/h^2)^2
    ten = TENSION_M2 / h  # TENSION * h * (1/h)^2
    d0 = w.astype(float).copy()
    d1 = np.zeros(n - 1)
    d2 = np.zeros(n - 2)
    # second differences (1, -2, 1) on rows i, i+1, i+2
    for (a, b), c in (((0, 0), 1.0), ((1, 1), 4.0), ((2, 2), 1.0)):
        d0[a:n - 2 + a] += lam * c
    d1[0:n - 2] += lam * -2.0
    d1[1:n - 1] += lam * -2.0
    d2 += lam * 1.0
    # first differences (-1, 1)
    d0[:-1] += ten
    d0[1:] += ten
    d1 += -ten
    return _solve_banded_spd(d0, d1, d2, w * y)


def grade_from_elevation(distance_m: np.ndarray, elevation_m: np.ndarray, weight: np.ndarray) -> dict:
    """The cleaned elevation and grade at every sample, with what the cleaning changed.

    Parameters
    ----------
    distance_m : array of shape (n,), m, non-decreasing
        Distance driven at each sample.
    elevation_m : array of shape (n,), m
        Measured elevation (NaN where none).
    weight : array of shape (n,)
        1 where the elevation is measured, 0 where not (standing, interpolated in time).

    Returns
    -------
    dict
        ``elevation_m``, ``grade_pct`` (arrays of shape (n,)), and ``report`` (JSON-ready:
        observations, outliers down-weighted, largest change, raw and cleaned grade figures).
    """
    s = np.asarray(distance_m, float)
    z = np.asarray(elevation_m, float)
    cover = np.gradient(s) if len(s) > 1 else np.zeros_like(s)
    w_row = np.where(np.isfinite(z), np.asarray(weight, float) * np.maximum(cover, 0.0), 0.0)
    total = s[-1] - s[0]
    n_grid = max(int(np.ceil(total / GRID_STEP_M)) + 1, 3)
    h = max(total / (n_grid - 1), 1e-6)
    idx = np.clip(np.rint((s - s[0]) / h).astype(int), 0, n_grid - 1)
    wsum = np.bincount(idx, weights=w_row, minlength=n_grid)
    ysum = np.bincount(idx, weights=w_row * np.nan_to_num(z), minlength=n_grid)
    observed = wsum > 0
    y = np.where(observed, ysum / np.where(observed, wsum, 1.0), 0.0)
    if not observed.any():
        raise ValueError("elevation_m: no measured sample while moving")
    # unobserved cells start from the nearest observed value (the smoother then draws a line)
    grid = np.arange(n_grid)
    y = np.where(observed, y, np.interp(grid, grid[observed], y[observed]))
    base = wsum / max(np.median(wsum[observed]), 1e-12)
    robust = np.ones(n_grid)
    for _ in range(ROBUST_ROUNDS + 1):
        zs = _smooth(y, base * robust, h)
        resid = (y - zs)[observed]
        scale = max(1.4826 * float(np.median(np.abs(resid - np.median(resid)))), ROBUST_SCALE_MIN_M)
        u = (y - zs) / (TUKEY_C * scale)
        robust = np.where(np.abs(u) < 1.0, (1.0 - u * u) ** 2, 0.0)
    grade_grid = np.gradient(zs, h) * 100.0
    pos = s - s[0]
    x = grid * h
    elev = np.interp(pos, x, zs)
    grade = np.interp(pos, x, grade_grid)
    raw_grade = np.gradient(y, h)[observed] * 100.0 if observed.sum() > 2 else np.zeros(1)
    report = {
        "grid_step_m": h, "observed_share": float(observed.mean()),
        "outliers": int(np.sum((robust < 0.5) & observed)),
        "largest_change_m": float(np.max(np.abs(zs - y)[observed])),
        "raw_grade_abs_max_pct": float(np.max(np.abs(raw_grade))),
        "grade_abs_max_pct": float(np.max(np.abs(grade_grid))),
        "grade_abs_p99_pct": float(np.percentile(np.abs(grade), 99)),
    }
    return {"elevation_m": elev, "grade_pct": grade, "report": report}
