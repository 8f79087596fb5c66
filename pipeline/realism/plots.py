"""Speed-acceleration frequency distribution (SAFD): share of driving time per speed and
acceleration bin, on the 1 Hz grid and central-difference acceleration of the RDE rules
(Regulation (EU) 2017/1151, Annex IIIA, Appendix 7a, as amended by (EU) 2018/1832).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pipeline.realism.grid import (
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
    from pipeline.figures import agg_figure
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
