"""Coverage numerics: the (S_D, omega, M_e) bin grid, the reachable region, visits and gaps.

Axes, in this order everywhere: 0 = pedal S_D (%), 1 = motor speed omega (rad/s), 2 = motor
moment M_e (Nm). Bins are half-open ``[lo, hi)`` except the last bin of an axis, which also holds
its upper edge (as in ``numpy.histogram``), so a pedal of exactly 100 % or a moment of exactly
T_peak lands in the top bin.

Reachable region (from the vehicle parameters, never from the data)
    A bin is reachable when some pedal in its pedal range, at some speed in its omega range,
    makes the VCU's steady-state pedal map ask for a moment inside its torque range (an overlap of
    positive length: a map that only touches a bin's lower edge does not reach it). The map is
    already limited by the motor envelope min(T_peak, P_max/omega) (zero above the maximum motor
    speed) and it is continuous in pedal and omega inside the physical domain (pedal 0..100 %,
    omega 0..omega_max), so over one bin its values fill the interval [min, max] of the map on that
    bin; min and max are taken on a fine sub-grid (`n_sub` points per bin and axis, both edges
    included).
Torques near zero and creep
    The map includes the creep torque at low speed (any pedal, even 0 %, asks for creep there) and
    zero torque inside the pedal dead band above the creep fade speed, so the bins holding 0 Nm and
    the creep moment are reachable exactly where the map puts them.
Negative torque
    With regen off (the default, as in the paper) the motor moment is >= 0, so bins below 0 Nm are
    not reachable. The grid reaches below 0 Nm only when data go there; such bins count as
    reachable where the data visit them (the data show regen was on), so coverage stays <= 100 %.
Transients
    Gradient limits, anti-jerk and the motor's lag put samples off the steady-state map (full pedal
    with the moment still rising). Such visited positive-torque bins outside the region are counted
    (`visited_outside_bins`) but do not count as coverage: coverage is of the reachable region.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.limits import COVERAGE_BINS_MAX

AXES = ("pedal_pct", "omega_radps", "torque_nm")
AXIS_LABELS = {"pedal_pct": "S_D (%)", "omega_radps": "ω (rad/s)", "torque_nm": "M_e (Nm)"}
PROJECTIONS = (("pedal_pct", "omega_radps"), ("omega_radps", "torque_nm"), ("pedal_pct", "torque_nm"))


@dataclass(frozen=True)
class CoverageGrid:
    """Bin edges per axis; ``edges[a]`` has shape (n_bins_a + 1,) in the axis' unit."""

    edges: tuple[np.ndarray, np.ndarray, np.ndarray]

    @property
    def shape(self) -> tuple[int, int, int]:
        return tuple(len(e) - 1 for e in self.edges)

    def centres(self, axis: int) -> np.ndarray:
        e = self.edges[axis]
        return 0.5 * (e[:-1] + e[1:])

    def as_dict(self) -> dict:
        return {name: [round(float(x), 9) for x in e] for name, e in zip(AXES, self.edges)}


def check_bin_width(name: str, value: float) -> float:
    try:
        width = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: got {value!r}; expected a bin width > 0") from None
    if not math.isfinite(width) or width <= 0.0:
        raise InputError(f"{name}: got {value!r}; expected a bin width > 0")
    return width


def _axis_span(width: float, lo_data: float, hi_data: float, hi_default: float) -> tuple[float, int]:
    """(lowest edge, bins) of an axis anchored at 0: from 0 (or below, if data go negative) to past
    the default top."""
    lo = min(0.0, math.floor(lo_data / width) * width) if math.isfinite(lo_data) else 0.0
    hi = max(hi_default, hi_data) if math.isfinite(hi_data) else hi_default
    return lo, max(1, math.ceil(round((hi - lo) / width, 9)))


def make_grid(widths: tuple[float, float, float], tops: tuple[float, float, float],
              data_min: np.ndarray | None = None, data_max: np.ndarray | None = None) -> CoverageGrid:
    """Grid for bin widths (pedal %, omega rad/s, torque Nm) covering [0, top] and the data.

    Parameters
    ----------
    widths : 3 floats, (%, rad/s, Nm)
    tops : 3 floats, (%, rad/s, Nm)
        Physical top of each axis: 100 %, the maximum motor speed, the peak moment.
    data_min, data_max : arrays of shape (3,), optional
        Extent of the data, so that every sample falls in a bin.
    """
    lo = np.full(3, np.nan) if data_min is None else np.asarray(data_min, float)
    hi = np.full(3, np.nan) if data_max is None else np.asarray(data_max, float)
    spans = [_axis_span(w, lo[a], hi[a], t) for a, (w, t) in enumerate(zip(widths, tops))]
    total = math.prod(n for _, n in spans)
    if total > COVERAGE_BINS_MAX:
        raise InputError(f"bin widths {widths[0]:g} %, {widths[1]:g} rad/s, {widths[2]:g} Nm: a grid of "
                         f"{' x '.join(str(n) for _, n in spans)} = {total:.3g} bins; expected at most "
                         f"{COVERAGE_BINS_MAX:,} (wider bins; the defaults 5 %, 25 rad/s, 10 Nm give about 25,000)")
    return CoverageGrid(tuple(first + w * np.arange(n + 1, dtype=float) for (first, n), w in zip(spans, widths)))


def _flat_bin_index(values: np.ndarray, grid: CoverageGrid) -> np.ndarray:
    """Row-major flat bin index of each sample (values of shape (n_samples, n_axes)), clipped
    to the grid."""
    shape = grid.shape
    flat = np.zeros(len(values), dtype=np.int64)
    for a, e in enumerate(grid.edges):
        idx = np.floor((values[:, a] - e[0]) * (1.0 / (e[1] - e[0]))).astype(np.int64)
        np.clip(idx, 0, shape[a] - 1, out=idx)
        flat = flat * shape[a] + idx
    return flat


def bin_counts(values: np.ndarray, grid: CoverageGrid) -> np.ndarray:
    """Samples per bin.

    Parameters
    ----------
    values : array of shape (n_samples, 3)
        Columns pedal %, omega rad/s, torque Nm; all finite and inside the grid.

    Returns
    -------
    int64 array of shape ``grid.shape``
    """
    shape = grid.shape
    flat = _flat_bin_index(values, grid)
    return np.bincount(flat, minlength=int(np.prod(shape))).reshape(shape)


def bin_means(values: np.ndarray, weights: np.ndarray, grid: CoverageGrid) -> np.ndarray:
    """Mean of ``weights`` (shape (n_samples,)) per bin, NaN where no sample; shape grid.shape."""
    shape = grid.shape
    flat = _flat_bin_index(values, grid)
    n = np.bincount(flat, minlength=int(np.prod(shape)))
    s = np.bincount(flat, weights=weights, minlength=int(np.prod(shape)))
    with np.errstate(invalid="ignore", divide="ignore"):
        return (s / n).reshape(shape)


def _sub_points(edges: np.ndarray, lo: float, hi: float, n_sub: int) -> tuple[np.ndarray, np.ndarray]:
    """Sample points per bin (shape (n_bins, n_sub + 1)), clipped to the domain, and a validity mask."""
    t = np.linspace(0.0, 1.0, n_sub + 1)
    a = np.maximum(edges[:-1], lo)
    b = np.minimum(edges[1:], hi)
    valid = b >= a
    pts = a[:, None] + (b - a)[:, None] * t[None, :]
    return np.where(valid[:, None], pts, lo), valid


def pedal_map_range(grid: CoverageGrid, vehicle, *, n_sub: int = 8):
    """Lowest and highest steady-state map moment over each (pedal, omega) bin.

    Returns
    -------
    t_min, t_max : arrays of shape (n_pedal_bins, n_omega_bins), Nm
    inside : bool array of that shape, the bin overlaps the physical domain
    """
    from evtorque.vehicle.physics import pedal_torque_request_nm

    p_pts, p_ok = _sub_points(grid.edges[0], 0.0, 100.0, n_sub)
    w_pts, w_ok = _sub_points(grid.edges[1], 0.0, vehicle.motor_speed_max_radps, n_sub)
    # request on every (pedal point, omega point): shape (n_p, n_sub+1, n_w, n_sub+1)
    req = pedal_torque_request_nm(p_pts[:, :, None, None], w_pts[None, None, :, :], vehicle)
    return req.min(axis=(1, 3)), req.max(axis=(1, 3)), p_ok[:, None] & w_ok[None, :]


def reachable_region(grid: CoverageGrid, vehicle, *, n_sub: int = 8) -> np.ndarray:
    """Bins the steady-state pedal map can reach (regen off); bool array of shape grid.shape.

    Parameters
    ----------
    grid : CoverageGrid
    vehicle : vehicle.VehicleParams
    n_sub : int
        Sub-grid intervals per bin and axis for the min / max of the map over a bin.
    """
    t_min, t_max, inside = pedal_map_range(grid, vehicle, n_sub=n_sub)
    te = grid.edges[2]
    t_lo = te[:-1][None, None, :]
    t_hi = te[1:][None, None, :]
    last = np.zeros(len(te) - 1, dtype=bool)
    last[-1] = True
    upper_ok = (t_min[:, :, None] < t_hi) | (last[None, None, :] & (t_min[:, :, None] <= t_hi))
    # an overlap of positive length, so a bin whose lower edge only touches the top of the map
    # (T_peak = 200 Nm and a bin [200, 210)) is not reachable; 0 Nm itself (dead band) is
    lower_ok = (t_max[:, :, None] > t_lo) | ((t_lo <= 0.0) & (t_max[:, :, None] >= t_lo))
    reach = upper_ok & lower_ok
    reach &= inside[:, :, None]
    # regen off: no bin below 0 Nm (edges pass through 0; the tolerance absorbs rounding)
    reach &= (te[:-1] >= -1e-9 * (te[1] - te[0]))[None, None, :]
    return reach


def label_components(mask: np.ndarray) -> tuple[np.ndarray, int]:
    """Connected components of a 3-D bool array, 6-connectivity (faces).

    Vectorised label propagation with pointer jumping: every cell carries the flat index of a
    cell of its component; each round takes the minimum over the face neighbours and then
    follows the labels once (``lab = lab[lab]``), until nothing changes.

    Returns
    -------
    labels : int array of mask's shape, 0 outside the mask, 1..n inside (numbered by the
        component's first cell in C order)
    n : int
    """
    shape = mask.shape
    big = mask.size
    lab = np.where(mask, np.arange(big).reshape(shape), big)
    while True:
        new = lab.copy()
        for axis in range(3):
            lo = [slice(None)] * 3
            hi = [slice(None)] * 3
            lo[axis] = slice(0, -1)
            hi[axis] = slice(1, None)
            lo, hi = tuple(lo), tuple(hi)
            both = mask[lo] & mask[hi]
            a, b = new[lo], new[hi]
            m = np.where(both, np.minimum(a, b), big)
            new[lo] = np.minimum(a, m)
            new[hi] = np.minimum(new[hi], m)
        flat = new.ravel()
        inside = flat < big
        flat[inside] = flat[flat[inside]]
        if np.array_equal(new, lab):
            break
        lab = new
    roots = np.unique(lab[mask])
    out = np.zeros(shape, dtype=np.int64)
    out[mask] = np.searchsorted(roots, lab[mask]) + 1
    return out, len(roots)


def nearest_source(seeds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For every cell, the flat index of the nearest seed cell (Manhattan distance in bins).

    Multi-source breadth-first dilation over the grid, 6 face neighbours, vectorised.

    Returns
    -------
    source : int array of seeds' shape, -1 where no seed exists
    dist : int array, bins to that seed (-1 where none)
    """
    shape = seeds.shape
    source = np.where(seeds, np.arange(seeds.size).reshape(shape), -1)
    dist = np.where(seeds, 0, -1)
    step = 0
    while (source < 0).any() and (source >= 0).any():
        step += 1
        prev = source.copy()
        for axis in range(3):
            for fwd in (True, False):
                dst = [slice(None)] * 3
                src = [slice(None)] * 3
                dst[axis] = slice(1, None) if fwd else slice(0, -1)
                src[axis] = slice(0, -1) if fwd else slice(1, None)
                dst, src = tuple(dst), tuple(src)
                take = (source[dst] < 0) & (prev[src] >= 0)
                source[dst] = np.where(take, prev[src], source[dst])
                dist[dst] = np.where(take, step, dist[dst])
    return source, dist
