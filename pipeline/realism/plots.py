"""Speed-acceleration frequency distribution (SAFD): share of driving time per speed and
acceleration bin, on the 1 Hz grid and central-difference acceleration of the RDE rules
(Regulation (EU) 2017/1151, Annex IIIA, Appendix 7a, as amended by (EU) 2018/1832).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from evtorque.pipeline.realism.grid import (
    KMH_PER_MPS,
    acceleration_mps2,
    check_trace,
    resample_1hz,
)

SPEED_BIN_KMH = 5.0
ACCEL_BIN_MPS2 = 0.25


def _speed_accel_1hz(t_s, speed_mps) -> tuple[np.ndarray, np.ndarray]:
    t_s, speed_mps = check_trace(t_s, speed_mps)
    v = resample_1hz(t_s, speed_mps)[1]
    return v * KMH_PER_MPS, acceleration_mps2(v)


def _edges(lo: float, hi: float, step: float) -> np.ndarray:
    first = np.floor(lo / step) * step
    last = max(np.ceil(hi / step) * step, first + step)
    return np.arange(round((last - first) / step) + 1) * step + first


def safd_edges(traces) -> tuple[np.ndarray, np.ndarray]:
    """Common bin edges (5 km/h from 0, 0.25 m/s²) that cover every trace.

    Parameters
    ----------
    traces : iterable of (t_s, speed_mps) pairs

    Returns
    -------
    speed_edges_kmh, accel_edges_mps2 : ndarray
    """
    v_max, a_min, a_max = 0.0, 0.0, 0.0
    for t_s, speed_mps in traces:
        v_kmh, a = _speed_accel_1hz(t_s, speed_mps)
        v_max, a_min, a_max = max(v_max, v_kmh.max()), min(a_min, a.min()), max(a_max, a.max())
    return _edges(0.0, v_max, SPEED_BIN_KMH), _edges(a_min, a_max, ACCEL_BIN_MPS2)


def safd_histogram(t_s, speed_mps, *, speed_edges_kmh=None, accel_edges_mps2=None):
    """Share of the 1 Hz seconds in each speed-acceleration bin, %.

    Parameters
    ----------
    t_s : array of shape (n_samples,), s
    speed_mps : array of shape (n_samples,), m/s
    speed_edges_kmh, accel_edges_mps2 : array, optional
        Bin edges; by default those of :func:`safd_edges` for this trace alone. Seconds
        outside given edges are counted in no bin (the shares then sum to less than 100 %).

    Returns
    -------
    share_pct : ndarray of shape (n_speed_bins, n_accel_bins), %
    speed_edges_kmh : ndarray of shape (n_speed_bins + 1,), km/h
    accel_edges_mps2 : ndarray of shape (n_accel_bins + 1,), m/s²
    """
    if speed_edges_kmh is None or accel_edges_mps2 is None:
        auto_v, auto_a = safd_edges([(t_s, speed_mps)])
        speed_edges_kmh = auto_v if speed_edges_kmh is None else speed_edges_kmh
        accel_edges_mps2 = auto_a if accel_edges_mps2 is None else accel_edges_mps2
    v_kmh, a = _speed_accel_1hz(t_s, speed_mps)
    counts, _, _ = np.histogram2d(v_kmh, a, bins=[speed_edges_kmh, accel_edges_mps2])
    return 100.0 * counts / v_kmh.size, np.asarray(speed_edges_kmh), np.asarray(accel_edges_mps2)


def safd_figure(datasets, out_dir) -> Path:
    """Write safd.png: one panel per dataset, side by side, same axes and colour scale.

    Parameters
    ----------
    datasets : sequence of (name, t_s, speed_mps)
        One dataset, or two (or more) to compare.
    out_dir : str or Path

    Returns
    -------
    Path
        ``out_dir / "safd.png"``.
    """
    from evtorque.pipeline.figures import agg_figure
    from matplotlib.colors import LogNorm

    datasets = list(datasets)
    v_edges, a_edges = safd_edges([(t, v) for _, t, v in datasets])
    shares = [safd_histogram(t, v, speed_edges_kmh=v_edges, accel_edges_mps2=a_edges)[0]
              for _, t, v in datasets]
    positive = np.concatenate([s[s > 0] for s in shares])
    norm = LogNorm(vmin=positive.min(), vmax=positive.max())
    fig = agg_figure(figsize=(5.5 * len(datasets) + 1, 4.8))
    axes = fig.subplots(1, len(datasets), sharex=True, sharey=True, squeeze=False)
    for ax, (name, _, _), share in zip(axes[0], datasets, shares):
        mesh = ax.pcolormesh(v_edges, a_edges, np.ma.masked_equal(share, 0.0).T, norm=norm,
                             cmap="viridis")
        ax.set_xlabel("speed (km/h)")
        ax.set_title(f"{name}: speed-acceleration distribution", fontsize=10)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("acceleration (m/s²)")
    fig.colorbar(mesh, ax=axes[0].tolist(), label="share of time (%)")
    path = Path(out_dir) / "safd.png"
    fig.savefig(path, dpi=110)
    return path


def against_figure(traces, logs, against: dict, out_dir) -> Path:
    """Write against.png: each judged figure of the files beside the logs' spread, the pedal-rate
    distributions and the acceleration distributions (with their SAFD distances).

    Parameters
    ----------
    traces, logs : sequences of :class:`pipeline.realism.files.SpeedTrace`
    against : dict
        The ``against`` block of :func:`pipeline.realism.files.realism_job`.
    out_dir : str or Path

    Returns
    -------
    Path
        ``out_dir / "against.png"``.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from evtorque.pipeline.realism.against import SAFD_ACCEL_EDGES_MPS2, MovingSeconds
    from evtorque.pipeline.realism.pedal import pedal_rates

    spread, judged = against["spread"], against["judged"]
    names = [n for n, s in spread.items() if s["min"] is not None]
    colours = [f"C{i % 10}" for i in range(len(traces))]
    fig = Figure(figsize=(13.0, max(6.0, 0.42 * len(names) + 1.5)))
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(2, 2, width_ratios=[1.25, 1.0])
    ax = fig.add_subplot(grid[:, 0])
    for row, name in enumerate(names):
        s = spread[name]
        width = (s["max"] - s["min"]) or 1.0

        def x(value):
            return float(np.clip((value - s["min"]) / width, -0.45, 1.45))

        y = len(names) - 1 - row
        ax.plot([0, 1], [y, y], color="0.8", lw=6, solid_capstyle="butt")
        ax.plot([x(s["q25"]), x(s["q75"])], [y, y], color="0.5", lw=6, solid_capstyle="butt")
        ax.plot([x(s["median"])], [y], "|", color="k", ms=14, mew=2)
        for colour, tr in zip(colours, traces):
            value = judged[tr.name][name]["value"]
            if value is not None:
                ax.plot([x(value)], [y], "o", color=colour, ms=7, mec="k")
        ax.text(1.5, y, f"{s['min']:.3g} | {s['median']:.3g} | {s['max']:.3g}", va="center", fontsize=7.5)
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels([f"{spread[n]['label']} ({spread[n]['unit']})" for n in reversed(names)], fontsize=8)
    ax.set_xlim(-0.5, 2.0)
    ax.set_xticks([0, 0.5, 1])
    ax.set_xticklabels(["logs' min", "", "logs' max"], fontsize=8)
    ax.set_title(f"figures beside {len(logs)} logs: range (light), IQR (dark), median (|); "
                 "numbers: min | median | max", fontsize=9)
    ax.grid(axis="x", alpha=0.3)

    ax_rate = fig.add_subplot(grid[0, 1])
    log_rates = np.concatenate([pedal_rates(lg.t_s, lg.speed_mps, lg.pedal_pct, lg.segment)
                                for lg in logs if lg.pedal_pct is not None] or [np.zeros(0)])
    for label, rates, colour in [("logs", log_rates, "k")] + [
            (tr.name, pedal_rates(tr.t_s, tr.speed_mps, tr.pedal_pct, tr.segment), c)
            for tr, c in zip(traces, colours) if tr.pedal_pct is not None]:
        if rates.size:
            r = np.sort(np.maximum(rates, 1e-2))
            ax_rate.plot(r, np.arange(1, r.size + 1) / r.size, color=colour, label=label,
                         lw=2.5 if label == "logs" else 1.5)
    ax_rate.set_xscale("log")
    ax_rate.set_xlabel("pedal rate |p(t + 0.5 s) - p(t)| / 0.5 s (%/s), moving (0.01 = held)")
    ax_rate.set_ylabel("share of moving time")
    ax_rate.grid(alpha=0.3)
    ax_rate.legend(fontsize=7)

    ax_acc = fig.add_subplot(grid[1, 1])
    floor = against["noise_floor"]["halves"]["all"]
    centres = 0.5 * (SAFD_ACCEL_EDGES_MPS2[1:] + SAFD_ACCEL_EDGES_MPS2[:-1])
    pooled = MovingSeconds.pooled(MovingSeconds.of_trace(lg.t_s, lg.speed_mps, lg.segment) for lg in logs)
    parts = [("logs", pooled, "k", None)] + [
        (tr.name, MovingSeconds.of_trace(tr.t_s, tr.speed_mps, tr.segment), c,
         against["safd_distance"][tr.name]["all"]) for tr, c in zip(traces, colours)]
    for label, ms, colour, dist in parts:
        counts = ms.histogram().sum(axis=0)
        if counts.sum() > 0:
            text = label if dist is None else f"{label} (SAFD distance {dist:.3f})"
            ax_acc.step(centres, 100.0 * counts / counts.sum(), where="mid", color=colour, label=text,
                        lw=2.5 if dist is None else 1.5)
    ax_acc.set_xlabel("acceleration (m/s², 1 Hz, moving)")
    ax_acc.set_ylabel("share of moving time (%)")
    ax_acc.set_title(f"logs' noise floor: distance between two halves {floor}", fontsize=9)
    ax_acc.grid(alpha=0.3)
    ax_acc.legend(fontsize=7)
    fig.tight_layout()
    path = Path(out_dir) / "against.png"
    fig.savefig(path, dpi=100)
    return path
