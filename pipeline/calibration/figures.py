"""Figures of a calibration: the pedal map against the logs, a replay, the road-load fit."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _figure(**kw):
    """A figure with its own Agg canvas: no pyplot, no global backend."""
    from evtorque.pipeline.figures import agg_figure

    return agg_figure(**kw)


def pedal_map_figure(segments, vehicle, path: Path, speeds_kmh=(10, 30, 50, 80, 110)) -> Path:
    """Measured torque against the pedal in speed bands (medians of steady rows: pedal held
    within 1 % for a second) beside the calibrated map at the band's centre."""
    from evtorque.vehicle import pedal_torque_request_nm

    import matplotlib

    fig = _figure(figsize=(8, 5.5))
    ax = fig.subplots()
    pedal = np.concatenate([s.pedal_pct for s in segments])
    speed = np.concatenate([s.speed_mps for s in segments]) * 3.6
    torque = np.concatenate([s.torque_nm for s in segments])
    steady = np.concatenate([_steady(s.pedal_pct, s.sample_time_s) for s in segments])
    grid = np.linspace(0.0, 100.0, 201)
    colours = matplotlib.colormaps["viridis"](np.linspace(0, 0.9, len(speeds_kmh)))
    for v_kmh, colour in zip(speeds_kmh, colours):
        band = steady & (np.abs(speed - v_kmh) < max(3.0, 0.1 * v_kmh))
        edges = np.arange(0, 102.5, 2.5)
        idx = np.digitize(pedal[band], edges) - 1
        med = [np.median(torque[band][idx == i]) if np.sum(idx == i) >= 20 else np.nan for i in range(len(edges) - 1)]
        ax.plot(edges[:-1] + 1.25, med, "o", ms=4, color=colour, alpha=0.8)
        omega = np.full(grid.size, v_kmh / 3.6 * vehicle.gear_ratio / vehicle.wheel_radius_m)
        ax.plot(grid, pedal_torque_request_nm(grid, omega, vehicle), "-", color=colour, label=f"{v_kmh} km/h")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("accelerator pedal S_D (%)")
    ax.set_ylabel("motor torque (Nm)")
    ax.set_title("Pedal map: calibrated (lines) and the fitted logs' steady rows (dots, medians)")
    ax.legend(title="speed", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def _steady(pedal: np.ndarray, dt: float) -> np.ndarray:
    n = max(int(round(1.0 / dt)), 1)
    out = np.zeros(len(pedal), bool)
    if len(pedal) > n:
        lo = np.minimum.reduce([pedal[i:len(pedal) - n + i + 1] for i in range(n)])
        hi = np.maximum.reduce([pedal[i:len(pedal) - n + i + 1] for i in range(n)])
        out[n - 1:] = (hi - lo) < 1.0
    return out


def with_time_breaks(t, dt: float, *ys) -> tuple[np.ndarray, ...]:
    """`t` and `ys` with a NaN row after every gap in time (more than 1.5 steps `dt`: a stretch cut
    out of the log, between its segments), so a line plot breaks there instead of drawing a
    straight line across what is not data."""
    t = np.asarray(t, dtype=np.float64)
    at = np.flatnonzero(np.diff(t) > 1.5 * dt) + 1
    return tuple(np.insert(np.asarray(x, dtype=np.float64), at, np.nan) for x in (t, *ys))


def worst_window(t: np.ndarray, err2: np.ndarray, window_s: float) -> slice:
    """The rows of the `window_s` of time (from a row's time, not a count of rows: a log's cut
    stretches take no room) whose squared errors `err2` sum highest (NaN counts 0)."""
    if len(t) == 0:
        return slice(0, 0)
    cum = np.r_[0.0, np.cumsum(np.nan_to_num(err2))]
    end = np.searchsorted(t, t + window_s - 1e-9)
    start = int(np.argmax(cum[end] - cum[:len(t)]))
    return slice(start, int(end[start]))


def replay_figure(name: str, run: dict, path: Path, window_s: float = 120.0) -> Path:
    """The whole replay of a log and a zoom on its worst `window_s` of time (measured vs model);
    the lines break where the log was cut."""
    t = np.asarray(run["t_s"], float)
    y, y_hat = np.asarray(run["torque_nm"], float), np.asarray(run["torque_model_nm"], float)
    fig = _figure(figsize=(11, 6.5))
    axes = fig.subplots(2, 1)
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.1
    tb, yb, ymb = with_time_breaks(t, dt, y, y_hat)
    axes[0].plot(tb, yb, lw=0.6, label="measured")
    axes[0].plot(tb, ymb, lw=0.6, label="replay (calibrated VCU)")
    gaps = len(tb) - len(t)  # one NaN row per cut
    cut = f"; {gaps} cut stretch{'es' if gaps != 1 else ''} left blank" if gaps else ""
    axes[0].set_title(f"{name}: motor torque, the log's pedal and speed fed to the vehicle model{cut}")
    sl = worst_window(t, (y - y_hat) ** 2, window_s)
    tw, yw, ymw = with_time_breaks(t[sl], dt, y[sl], y_hat[sl])
    axes[1].plot(tw, yw, lw=1.0, label="measured")
    axes[1].plot(tw, ymw, lw=1.0, label="replay")
    axes[1].set_title(f"the worst {window_s / 60:g} minutes")
    for ax in axes:
        ax.set_xlabel("t (s)")
        ax.set_ylabel("torque (Nm)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return path


def road_load_figure(fit, path: Path) -> Path:
    """The drive force the torque gives against the fitted model's, over speed."""
    s = fit.sample
    v = np.asarray(s["speed_mps"]) * 3.6
    fig = _figure(figsize=(11, 4.5))
    axes = fig.subplots(1, 2)
    axes[0].scatter(s["model_n"], s["force_n"], s=2, alpha=0.3)
    lim = [min(min(s["model_n"]), min(s["force_n"])), max(max(s["model_n"]), max(s["force_n"]))]
    axes[0].plot(lim, lim, "k", lw=0.8)
    axes[0].set_xlabel("model m (a + g sin) + m C_rr g + C_d A rho v^2 / 2 (N)")
    axes[0].set_ylabel("from the measured torque (N)")
    axes[0].set_title(f"road load: m {fit.mass_kg:.0f} ± {fit.mass_se_kg:.0f} kg")
    resistance = np.asarray(s["model_n"]) - np.asarray(s["accel_term_n"])
    order = np.argsort(v)
    axes[1].plot(v[order], resistance[order], "r", lw=1.2,
                 label=f"C_rr {fit.rolling_resist_coef:.4f}, C_d A {fit.cda_m2:.3f} m²")
    axes[1].scatter(v, np.asarray(s["force_n"]) - np.asarray(s["accel_term_n"]), s=2, alpha=0.2)
    axes[1].set_xlabel("speed (km/h)")
    axes[1].set_ylabel("force less m (a + g sin) (N)")
    axes[1].set_ylim(-400, 1200)
    axes[1].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return path
