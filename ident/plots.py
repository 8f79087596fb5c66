"""PNG figures of an identification result (the paper's Figures 9-12).

Uses matplotlib's object API with the Agg canvas: no pyplot, no global backend change.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import TwoSlopeNorm
from matplotlib.figure import Figure

from evtorque.ident.metrics import fit_pct, pearson_r
from evtorque.ident.files import ordinary_mode


def _save(fig: Figure, path) -> Path:
    """Write the PNG with the axes' titles in its ``Title`` text chunk (what the figure states)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(fig)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.tmp-", suffix=".png", dir=path.parent)
    os.close(fd)
    try:
        title = " | ".join(ax.get_title() for ax in fig.axes if ax.get_title())
        fig.savefig(tmp, dpi=120, metadata={"Title": title, "Software": "evtorque"})
        ordinary_mode(tmp)  # mkstemp makes 0600
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def plot_fit(t_s, y, y_sim, path, *, title: str = "", ylabel: str = "torque M_e (Nm)",
             zoom_s: float = 120.0) -> Path:
    """Measured vs simulated output over time, fit in the title (Figures 9 and 10).

    Three panels on one large figure: the whole record, the error (simulated minus measured)
    over it, and a `zoom_s` window around the largest error, where a long lap's two curves can be
    told apart.

    Parameters
    ----------
    t_s : array of shape (n_samples,), s
    y, y_sim : arrays of shape (n_samples,)
        Measured and free-run simulated output.
    path : path-like
        PNG file to write.
    """
    t_s, y, y_sim = (np.asarray(a, dtype=np.float64) for a in (t_s, y, y_sim))
    unit = ylabel[ylabel.rfind("(") + 1:ylabel.rfind(")")] if ylabel.endswith(")") else ""
    fig = Figure(figsize=(12, 8.5), layout="constrained")
    whole, err_ax, zoom = fig.subplots(3, 1, gridspec_kw={"height_ratios": (3, 1.4, 2.6)})
    for ax in (whole, zoom):
        ax.plot(t_s, y, lw=0.9, color="0.15", label="measured")
        ax.plot(t_s, y_sim, lw=0.9, color="tab:red", alpha=0.8, label="simulated (free run)")
        ax.set_ylabel(ylabel, fontsize=11)
    err = y_sim - y
    err_ax.plot(t_s, err, lw=0.7, color="tab:purple")
    err_ax.axhline(0.0, color="0.4", lw=0.6)
    err_ax.set_ylabel(f"error ({unit})" if unit else "error", fontsize=11)
    worst = int(np.nanargmax(np.abs(err))) if np.isfinite(err).any() else 0
    lo = max(float(t_s[0]), float(t_s[worst]) - zoom_s / 2)
    hi = min(float(t_s[-1]), lo + zoom_s)
    zoom.set_xlim(lo, hi)
    inside = (t_s >= lo) & (t_s <= hi)
    if inside.any():
        both = np.concatenate([y[inside], y_sim[inside]])
        pad = 0.05 * float(np.ptp(both)) + 1e-9
        zoom.set_ylim(float(both.min()) - pad, float(both.max()) + pad)
    zoom.text(0.01, 0.95, f"zoom: {hi - lo:.0f} s around the largest error ({err[worst]:+.1f} {unit} at "
              f"t = {t_s[worst]:.1f} s)", transform=zoom.transAxes, va="top", fontsize=10)
    whole.axvspan(lo, hi, color="tab:orange", alpha=0.15, lw=0)
    for ax in (whole, err_ax):
        ax.set_xlim(float(t_s[0]), float(t_s[-1]))
    for ax in (whole, err_ax, zoom):
        ax.set_xlabel("time (s)", fontsize=11)
        ax.tick_params(labelsize=10)
        ax.grid(alpha=0.3)
    whole.set_title(f"{title}  fit = {fit_pct(y, y_sim):.2f} %".strip(), fontsize=13)
    whole.legend(loc="upper right", fontsize=10)
    return _save(fig, path)


def error_map_grid(pedal_pct, omega_radps, err, *, bins: int = 25):
    """The cells of Figure 11: (pedal edges, ω edges, grid of shape (bins, bins) [ω, pedal]).

    Each cell holds the signed error of largest magnitude among its samples, NaN where none.
    """
    pedal_pct, omega_radps, err = (np.asarray(a, dtype=np.float64)
                                   for a in (pedal_pct, omega_radps, err))
    p_edges = np.linspace(min(0.0, pedal_pct.min()), max(100.0, pedal_pct.max()), bins + 1)
    w_edges = np.linspace(omega_radps.min(), omega_radps.max() + 1e-9, bins + 1)
    ip = np.clip(np.digitize(pedal_pct, p_edges) - 1, 0, bins - 1)
    iw = np.clip(np.digitize(omega_radps, w_edges) - 1, 0, bins - 1)
    grid = np.full((bins, bins), np.nan)
    order = np.argsort(np.abs(err))  # later (larger) errors overwrite smaller ones
    grid[iw[order], ip[order]] = err[order]
    return p_edges, w_edges, grid


def plot_error_map(pedal_pct, omega_radps, err, path, *, title: str = "", bins: int = 25) -> Path:
    """Simulation error over the operating points (S_D, ω) (Figure 11).

    Each cell of a (pedal, ω) grid shows the signed error of largest magnitude among the
    samples in it; empty cells stay white (operating points the data never visited).

    Parameters
    ----------
    pedal_pct : array of shape (n_samples,), %
    omega_radps : array of shape (n_samples,), rad/s
    err : array of shape (n_samples,), Nm
        Simulated minus measured output.
    """
    err = np.asarray(err, dtype=np.float64)
    p_edges, w_edges, grid = error_map_grid(pedal_pct, omega_radps, err, bins=bins)
    lim = max(float(np.nanmax(np.abs(grid))), 1e-9)
    fig = Figure(figsize=(7, 5), layout="constrained")
    ax = fig.add_subplot()
    mesh = ax.pcolormesh(p_edges, w_edges, grid, cmap="coolwarm",
                         norm=TwoSlopeNorm(0.0, -lim, lim))
    fig.colorbar(mesh, ax=ax, label="largest error in cell (Nm)")
    ax.set_xlabel("pedal S_D (%)")
    ax.set_ylabel("motor speed ω (rad/s)")
    ax.set_title(f"{title}  max |error| = {np.max(np.abs(err)):.2f} Nm".strip())
    return _save(fig, path)


def plot_scatter(y, y_sim, path, *, title: str = "", unit: str = "Nm") -> Path:
    """Estimated vs measured output with Pearson r (Figure 12)."""
    y, y_sim = np.asarray(y, dtype=np.float64), np.asarray(y_sim, dtype=np.float64)
    fig = Figure(figsize=(5.5, 5.5), layout="constrained")
    ax = fig.add_subplot()
    step = max(1, y.size // 20000)  # enough points to see the cloud, a small file
    ax.scatter(y[::step], y_sim[::step], s=2, alpha=0.4, color="tab:blue", rasterized=True)
    lo, hi = float(min(y.min(), y_sim.min())), float(max(y.max(), y_sim.max()))
    ax.plot([lo, hi], [lo, hi], color="0.3", lw=0.8)
    ax.set_xlabel(f"measured ({unit})")
    ax.set_ylabel(f"estimated, free run ({unit})")
    ax.set_title(f"{title}  r = {pearson_r(y, y_sim):.4f}".strip())
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    return _save(fig, path)
