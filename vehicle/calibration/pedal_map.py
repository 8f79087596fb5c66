"""The VCU of a real car from its logs: pedal map, pedal delay and the torque path's filters.

The model is the kernel's VCU (:mod:`vehicle._kernel`): the pedal, delayed by ``vcu_delay_s``,
reads a map over pedal and speed (``vcu_map_*``: bilinear between knots; its row at zero pedal
is the one-pedal lift-off regeneration; the speed it reads lags the car's by
``vcu_speed_time_constant_s``, a VCU's filtered wheel speed), the request passes the two
anti-jerk stages, a share ``vcu_slow_share`` of it (``vcu_slow_share_regen`` of a regenerative
one) a further first-order lag (``vcu_slow_time_constant_s``), then the motor's own lag. Rate
limits are set where the logs never reach them.

For given filters the torque is linear in the map's values (a linear filter of bilinear
weights), so the map is a regularised least-squares fit (a penalty on the differences between
neighbouring knots fills cells without data smoothly; the full-pedal row is drawn towards the
motor's envelope, what a BEV's VCU gives at full pedal, where the logs have no data), made
non-decreasing in the pedal
afterwards (pool-adjacent-violators along each speed column: the driver model inverts the map).
The filters are chosen by coordinate search on a grid, each candidate scored by the residual of
its least-squares map.

Then the map's slow part (``vcu_map_slow_torque_nm``): one map with one slow share cannot say that
the torque comes quicker at one pedal and speed than at another. So the map is fitted once more
beside a table on its knots, still linear: the part of its torque that takes the slow path
(replacing the slow shares), both with the same smoothing, chosen by a two-fold cross-validation
over the logs (half the logs fit, the other half score, and back), and the pedal delay, the speed
signal's lag and the slow path's time constant chosen again for it the same way. One part through
one slow path still says how much of the torque comes slowly, not how quickly: the cross-validation
also chooses between that and several parts, one per lag of a fixed basis of time constants
(``SLOW_PARTS_BASES``, ``vcu_map_slow_time_constants_s``), each with its table. The figures a
calibration reports come from the kernel's own replay (:func:`vehicle.simulate.replay_vcu`), not
from this linearisation.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from evtorque.vehicle.calibration.segments import LogSegment
from evtorque.vehicle.parameters import SLOW_PART_MAX_PEAKS
from evtorque.vehicle.numba_cache import cache_enabled

_CACHE = cache_enabled(__file__)  # before numba reads its environment (vehicle.numba_cache)

from numba import njit  # noqa: E402

PEDAL_KNOTS_PCT = (0.0, 2.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0, 55.0, 60.0, 65.0, 70.0,
                   80.0, 90.0, 100.0)
SPEED_KNOTS_KMH = (0.0, 1.0, 3.0, 6.0, 10.0, 15.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 100.0, 120.0, 150.0)
SMOOTHING = 1e-2  # the difference penalty relative to the data's weight per knot (mean diagonal)
# the pull of the full-pedal row towards the envelope, and of the zero-pedal row towards the
# lift-off torque, in units of SMOOTHING
FULL_PEDAL_PRIOR = 10.0
# the zero-pedal row is drawn towards the car's settled lift-off torque from this speed up (the
# one-pedal regeneration's request is level above its fade; at speed the battery's limits cut it,
# and the rows they hold are not fitted, so the logs say little there)
LIFTOFF_PRIOR_KMH = 10.0
# the grid the filters are searched on (s; share), one coordinate after the other; the slow
# path's share and time constant trade off against each other, so they are one coordinate (every
# pair). The starting point is the first of each.
_SLOW_SHARES = (0.3, 0.0, 0.15, 0.45)
_SLOW_S = (0.7, 0.4, 0.55, 1.0)
SEARCH = {
    ("speed_s",): [(v,) for v in (0.0, 0.3, 0.5, 0.8)],
    ("slow_share_regen",): [(v,) for v in _SLOW_SHARES],
    ("slow_share", "slow_s"): [(a, b) for a in _SLOW_SHARES for b in _SLOW_S],
    ("delay_s",): [(v,) for v in (0.1, 0.0, 0.05, 0.15, 0.2, 0.25)],
    ("antijerk_s",): [(v,) for v in (0.05, 0.03, 0.08, 0.12)],
}
SEARCH_ROWS = 120_000  # rows the filters are searched on at most (every k-th segment of the fitted logs)
REFINE = 2  # refits of the map with the slow path split where the map before said (after the search)
SEARCH_MOVES = 6  # at most this many moves of the search (each after trying every value of every filter)
SEARCH_STRIDE = 3  # rows used while searching the filters (every third; the map is then refitted on all)
# the smoothing of the map with its slow part (relative, as SMOOTHING), chosen by two-fold
# cross-validation over the logs among these: two tables on the same data may want less than one
SLOW_PART_SMOOTHING = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4)
# the time constants of the map's slow parts (s) the cross-validation chooses among: () one part
# through the slow path (slow_s); or one part per lag of a geometric basis from about the anti-jerk
# filter's time to the slowest slow path the search tries, which lets how quickly the torque comes
# change over pedal and speed, not only how much of it comes slowly (a sum of first-order lags with
# fixed time constants and fitted gains: still linear in the tables)
SLOW_PARTS_BASES = ((), (0.1, 0.25, 0.6), (0.05, 0.15, 0.4, 1.0))


@dataclass(frozen=True)
class VcuFilters:
    """The torque path between the pedal and the motor's moment."""

    delay_s: float
    antijerk_s: float
    slow_share: float  # of the drive demand
    slow_s: float
    motor_s: float
    slow_share_regen: float = 0.0  # of the regenerative demand
    speed_s: float = 0.0  # the lag of the speed signal the map reads
    slow_parts_s: tuple[float, ...] = ()  # the map's slow parts' time constants; (): one, at slow_s

    @property
    def slow_taus_s(self) -> tuple[float, ...]:
        """The time constant of each of the map's slow parts."""
        return self.slow_parts_s or (self.slow_s,)


@dataclass(frozen=True)
class PedalMapFit:
    """A fitted VCU: knots, the torque table (n_pedal, n_speed), the filters, and how well."""

    pedal_knots_pct: tuple[float, ...]
    speed_knots_mps: tuple[float, ...]
    torque_nm: np.ndarray
    filters: VcuFilters
    samples: int
    rms_residual_nm: float
    search: list[dict]
    weight: np.ndarray  # data weight of each knot (diagonal of the normal matrix), (n_pedal, n_speed)
    # the map's slow parts (one table of (n_pedal, n_speed) after the other, a part per entry of
    # filters.slow_taus_s); None: the slow shares
    slow_torque_nm: np.ndarray | None = None
    slow_part: dict | None = None  # how its smoothing and the filters were chosen (cross-validation)


@njit(cache=_CACHE)
def _hat_rows(x, knots, idx, frac):
    n = knots.shape[0]
    for r in range(x.shape[0]):
        v = x[r]
        if v <= knots[0]:
            idx[r] = 0
            frac[r] = 0.0
        elif v >= knots[n - 1]:
            idx[r] = n - 2
            frac[r] = 1.0
        else:
            i = 0
            while knots[i + 1] < v:
                i += 1
            idx[r] = i
            frac[r] = (v - knots[i]) / (knots[i + 1] - knots[i])


@njit(cache=_CACHE)
def _filtered_design(ip, fp, iv, fv, drive, n_v, a_aj, tau_aj, a_slow, tau_slow, share, share_regen, a_m, tau_m, dt,
                     out):
    """Bilinear weights of (pedal, speed) on the knots, through the filter chain, per column.

    Each stage is a first-order lag with its input linear between samples (exact for that
    input): y1 = a y0 + x1 - a x0 - tau (x1 - x0) / dt (1 - a). Columns start in steady state.
    The slow path takes the demand apart where ``drive`` (per row, 1 or 0) says it is a drive or
    a regenerative demand: the kernel splits it at zero, which is not linear in the map, so the
    caller gives the sign (the measured torque's, then the model's own).
    """
    n = ip.shape[0]
    K = out.shape[1]
    c_aj = tau_aj / dt * (1.0 - a_aj)
    c_slow = tau_slow / dt * (1.0 - a_slow)
    c_m = tau_m / dt * (1.0 - a_m)
    x_prev = np.zeros(K)
    s1 = np.zeros(K)
    s2 = np.zeros(K)
    sl = np.zeros(K)
    sr = np.zeros(K)
    m = np.zeros(K)
    x = np.zeros(K)
    for r in range(n):
        for c in range(K):
            x[c] = 0.0
        i, k = ip[r], iv[r]
        f, g = fp[r], fv[r]
        x[i * n_v + k] += (1.0 - f) * (1.0 - g)
        x[i * n_v + k + 1] += (1.0 - f) * g
        x[(i + 1) * n_v + k] += f * (1.0 - g)
        x[(i + 1) * n_v + k + 1] += f * g
        if r == 0:
            for c in range(K):
                x_prev[c] = s1[c] = s2[c] = m[c] = x[c]
                sl[c] = drive[0] * x[c]
                sr[c] = x[c] - sl[c]
                out[r, c] = m[c]
            continue
        p0, p1 = drive[r - 1], drive[r]
        for c in range(K):
            x0 = x_prev[c]
            y0 = s1[c]
            s1[c] = a_aj * y0 + x[c] - a_aj * x0 - c_aj * (x[c] - x0)
            z0 = s2[c]
            s2[c] = a_aj * z0 + s1[c] - a_aj * y0 - c_aj * (s1[c] - y0)
            d0, d1 = p0 * z0, p1 * s2[c]  # the drive part, before and now
            g0, g1 = z0 - d0, s2[c] - d1  # the regenerative part
            q0 = sl[c]
            sl[c] = a_slow * q0 + d1 - a_slow * d0 - c_slow * (d1 - d0)
            u0 = sr[c]
            sr[c] = a_slow * u0 + g1 - a_slow * g0 - c_slow * (g1 - g0)
            mix0 = z0 + share * (q0 - d0) + share_regen * (u0 - g0)
            mix1 = s2[c] + share * (sl[c] - d1) + share_regen * (sr[c] - g1)
            w0 = m[c]
            m[c] = a_m * w0 + mix1 - a_m * mix0 - c_m * (mix1 - mix0)
            x_prev[c] = x[c]
            out[r, c] = m[c]


@njit(cache=_CACHE)
def _lag(x, g, c, out):
    """First-order lag, its input linear between samples (as the kernel's internal steps see it)."""
    out[0] = x[0]
    for i in range(1, x.shape[0]):
        out[i] = g * out[i - 1] + x[i] - g * x[i - 1] - c * (x[i] - x[i - 1])


def _lagged(x: np.ndarray, tau_s: float, dt: float) -> np.ndarray:
    """`x` through a first-order lag of `tau_s` (sampled every `dt`; starting at x[0]); 0: `x` itself."""
    if tau_s <= 0.0:
        return x
    out = np.empty(len(x))
    g = _gain(tau_s, dt)
    _lag(np.asarray(x, float), g, tau_s / dt * (1.0 - g), out)
    return out


def _gain(tau: float, dt: float) -> float:
    return math.exp(-dt / tau) if tau > 0.0 else 0.0


def _segment_design(seg: LogSegment, filters: VcuFilters, pedal_knots, speed_knots, drive=None) -> np.ndarray:
    """The segment's design matrix (rows: samples, columns: knots); `drive` (per sample, bool):
    where the demand is a drive one (by default where the measured torque is positive)."""
    dt = seg.sample_time_s
    t = seg.t_s - seg.t_s[0]
    pedal = np.interp(t - filters.delay_s, t, seg.pedal_pct)  # the pedal the VCU reads
    n = len(t)
    ip, iv = np.empty(n, np.int64), np.empty(n, np.int64)
    fp, fv = np.empty(n), np.empty(n)
    _hat_rows(np.clip(pedal, 0.0, 100.0), pedal_knots, ip, fp)
    _hat_rows(_lagged(np.maximum(seg.speed_mps, 0.0), filters.speed_s, dt), speed_knots, iv, fv)
    out = np.empty((n, len(pedal_knots) * len(speed_knots)))
    tau_aj = max(filters.antijerk_s, 1e-9)
    drive = seg.torque_nm > 0.0 if drive is None else drive
    _filtered_design(ip, fp, iv, fv, np.asarray(drive, np.float64), len(speed_knots), _gain(filters.antijerk_s, dt),
                     tau_aj, _gain(filters.slow_s, dt), filters.slow_s, filters.slow_share, filters.slow_share_regen,
                     _gain(filters.motor_s, dt), max(filters.motor_s, 1e-9), dt, out)
    return out


def _difference_penalty(n_p: int, n_v: int) -> np.ndarray:
    rows = []
    for i in range(n_p):
        for k in range(n_v):
            if i + 1 < n_p:
                rows.append((i * n_v + k, (i + 1) * n_v + k))
            if k + 1 < n_v:
                rows.append((i * n_v + k, i * n_v + k + 1))
    d = np.zeros((len(rows), n_p * n_v))
    for r, (a, b) in enumerate(rows):
        d[r, a], d[r, b] = -1.0, 1.0
    return d.T @ d


def _drives(segments, filters, pedal_knots, speed_knots, theta, drives=None) -> list[np.ndarray]:
    """Per segment, where the torque of the map `theta` through `filters` is positive (a drive
    demand; `drives`: the split the design takes, by default the measured torque's sign)."""
    drives = drives or [None] * len(segments)
    return [_segment_design(seg, filters, pedal_knots, speed_knots, drive) @ theta > 0.0
            for seg, drive in zip(segments, drives)]


def _normal_equations(segments, filters, pedal_knots, speed_knots, stride, drives=None, keep=None):
    """A'A, A'y, y'y and the rows; the slow path splits the demand where `drives` (per segment)
    says it is a drive one (by default where the measured torque is positive); only the rows
    `keep` (per segment, bool; by default all) enter."""
    K = len(pedal_knots) * len(speed_knots)
    ata = np.zeros((K, K))
    atb = np.zeros(K)
    yy = 0.0
    n = 0
    for k, seg in enumerate(segments):
        a = _segment_design(seg, filters, pedal_knots, speed_knots, None if drives is None else drives[k])
        y = seg.torque_nm
        if keep is not None and keep[k] is not None:
            a, y = a[keep[k]], y[keep[k]]
        a = a[::stride]
        y = y[::stride]
        if stride > 1:  # the search ranks filters: single precision halves the cost of the products
            a32 = a.astype(np.float32)
            ata += (a32.T @ a32).astype(np.float64)
        else:
            ata += a.T @ a
        atb += a.T @ y
        yy += float(y @ y)
        n += len(y)
    return ata, atb, yy, n


def _solve(ata, atb, penalty, prior_idx=None, prior_nm=None, smoothing=SMOOTHING, scale_of=None):
    """The penalised least-squares map; `scale_of`: the columns whose mean diagonal sets the
    penalty's scale (default all)."""
    if scale_of is None:
        scale = smoothing * float(np.trace(ata)) / ata.shape[0]
    else:
        scale = smoothing * float(np.mean(np.diag(ata)[scale_of]))
    lhs = ata + scale * penalty + 1e-9 * np.eye(ata.shape[0])
    rhs = atb.copy()
    if prior_idx is not None:
        w = FULL_PEDAL_PRIOR * scale
        lhs[prior_idx, prior_idx] += w
        rhs[prior_idx] += w * prior_nm
    return np.linalg.solve(lhs, rhs)


def _monotone_in_pedal(table: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Pool adjacent violators along the pedal axis of each speed column (weighted)."""
    out = table.copy()
    for k in range(table.shape[1]):
        vals = list(table[:, k])
        wts = [max(float(w), 1e-6) for w in weight[:, k]]
        blocks = [[v, w, 1] for v, w in zip(vals, wts)]
        merged: list[list[float]] = []
        for b in blocks:
            merged.append(b)
            while len(merged) > 1 and merged[-2][0] > merged[-1][0]:
                v2, w2, c2 = merged.pop()
                v1, w1, c1 = merged.pop()
                merged.append([(v1 * w1 + v2 * w2) / (w1 + w2), w1 + w2, c1 + c2])
        col = []
        for v, _, c in merged:
            col += [v] * int(c)
        out[:, k] = col
    return out


def _slow_part_design(seg: LogSegment, filters: VcuFilters, pedal_knots, speed_knots, rows=None,
                      dtype=np.float64) -> np.ndarray:
    """Columns of the map (through the torque path without a slow share) and of each of its slow
    parts (what that part's slow path changes), side by side; only the samples `rows` (indexes;
    default all)."""
    fast = dataclasses.replace(filters, slow_share=0.0, slow_share_regen=0.0)
    pick = slice(None) if rows is None else rows
    a = _segment_design(seg, fast, pedal_knots, speed_knots)[pick]
    K = a.shape[1]
    taus = filters.slow_taus_s
    out = np.empty((a.shape[0], (1 + len(taus)) * K), dtype)
    out[:, :K] = a
    for j, tau in enumerate(taus):
        slow = dataclasses.replace(fast, slow_share=1.0, slow_share_regen=1.0, slow_s=tau)
        out[:, (1 + j) * K:(2 + j) * K] = _segment_design(seg, slow, pedal_knots, speed_knots)[pick] - a
    return out


def _fit_slow_part(segments, filters, pk, vk, keep, penalty, prior_idx, prior_nm, stride=1):
    """The map with its slow part (`_slow_part_design`), the smoothing chosen by two-fold
    cross-validation over the logs (every other log, in name order; every `stride`-th row). Returns
    (theta of the tables, A'A of all rows, mse, rows, the choice as a dict)."""
    K = len(pk) * len(vk)
    width = (1 + len(filters.slow_taus_s)) * K
    logs = sorted({seg.log for seg in segments})
    fold_of = {name: i % 2 for i, name in enumerate(logs)}
    ata = np.zeros((2, width, width))
    atb = np.zeros((2, width))
    yy = np.zeros(2)
    n = np.zeros(2, int)
    for seg, k in zip(segments, keep):
        rows = (np.arange(len(seg.t_s)) if k is None else np.flatnonzero(k))[::stride]
        # the search ranks filters: single precision halves the cost of the products
        a = _slow_part_design(seg, filters, pk, vk, rows, np.float32 if stride > 1 else np.float64)
        y = seg.torque_nm[rows]
        f = fold_of[seg.log]
        ata[f] += (a.T @ a).astype(np.float64)
        atb[f] += (a.T @ y.astype(a.dtype)).astype(np.float64)
        yy[f] += float(y @ y)
        n[f] += len(y)
    pen = np.kron(np.eye(width // K), penalty)
    scale_of = np.arange(K)  # the map's own columns set the penalty's scale

    def solve(a, b, smoothing):
        return _solve(a, b, pen, prior_idx, prior_nm, smoothing=smoothing, scale_of=scale_of)

    cv = {}
    if len(logs) >= 2:
        for smoothing in SLOW_PART_SMOOTHING:
            sse = 0.0
            for f in (0, 1):
                theta = solve(ata[f], atb[f], smoothing)
                g = 1 - f
                sse += yy[g] - 2.0 * float(theta @ atb[g]) + float(theta @ ata[g] @ theta)
            cv[smoothing] = math.sqrt(max(sse, 0.0) / max(int(n.sum()), 1))
        chosen = min(cv, key=cv.get)
    else:  # one log: nothing to cross-validate on
        chosen = SMOOTHING
    a_all, b_all = ata.sum(axis=0), atb.sum(axis=0)
    theta = solve(a_all, b_all, chosen)
    sse = float(yy.sum()) - 2.0 * float(theta @ b_all) + float(theta @ a_all @ theta)
    rows = int(n.sum())
    choice = {"smoothing": chosen, "cv_rms_nm": {f"{k:g}": round(v, 4) for k, v in cv.items()},
              "cv_rms_chosen_nm": cv.get(chosen),
              "folds": [[name for name in logs if fold_of[name] == f] for f in (0, 1)] if cv else []}
    return theta, a_all, sse / max(rows, 1), rows, choice


# what the search of the filters for the map with its slow part moves, one after the other, each to
# its neighbours on the first search's grid (the map alone chose the rest)
SLOW_PART_SEARCH = {"delay_s": sorted(v for (v,) in SEARCH[("delay_s",)]),
                    "speed_s": sorted(v for (v,) in SEARCH[("speed_s",)]), "slow_s": sorted(_SLOW_S)}


def _best_basis(filters, cv):
    """The basis of the slow parts (SLOW_PARTS_BASES) whose fit cross-validates best, from `filters`."""
    best = filters
    for basis in SLOW_PARTS_BASES:
        trial = dataclasses.replace(filters, slow_parts_s=basis)
        if cv(trial) < cv(best) - 1e-9:
            best = trial
    return best


def _refine_for_slow_part(segments, keep, filters, pk, vk, penalty, prior_idx, prior_nm):
    """The filters moved, one coordinate after the other, to the neighbour whose map with its slow
    part cross-validates best (every SEARCH_STRIDE-th row); returns them and what was tried."""
    tried, seen = [], {}

    def cv(f):
        if f not in seen:
            seen[f] = _fit_slow_part(segments, f, pk, vk, keep, penalty, prior_idx, prior_nm,
                                     SEARCH_STRIDE)[4]["cv_rms_chosen_nm"]
            tried.append({**dataclasses.asdict(f), "cv_rms_nm": None if seen[f] is None else round(seen[f], 4)})
        return seen[f]

    if cv(filters) is None:  # one log: nothing to cross-validate on
        return filters, tried
    # one pass: the basis, then each filter to its best neighbour. Further passes cross-validate
    # better still by trading the speed signal's lag and the pedal delay for slow parts that lag the
    # map's speed dependence against each other: the car's acceleration fed back (README)
    filters = _best_basis(filters, cv)
    for name, grid in SLOW_PART_SEARCH.items():
        if getattr(filters, name) not in grid:  # given off the grid: kept
            continue
        if name == "slow_s" and filters.slow_parts_s:  # the basis has its own time constants
            continue
        at = grid.index(getattr(filters, name))
        for value in grid[max(at - 1, 0):at + 2]:
            trial = dataclasses.replace(filters, **{name: value})
            if cv(trial) < cv(filters) - 1e-9:
                filters = trial
    return filters, tried


LIFTOFF_SPEEDS_KMH = (10.0, 70.0)  # where the lift-off level is read (above the fade, below the battery's limits)
LIFTOFF_MIN_ROWS = 200  # settled lift-off rows a level needs (fewer: none)


def liftoff_level_nm(segments: list[LogSegment], keep=None) -> float | None:
    """The median torque of the settled lift-offs of `segments` (`LogSegment.settled_lift_off`, at
    LIFTOFF_SPEEDS_KMH, among the rows `keep`); None with fewer than
    LIFTOFF_MIN_ROWS."""
    keep = keep or [None] * len(segments)
    rows = []
    for seg, k in zip(segments, keep):
        kmh = seg.speed_mps * 3.6
        pick = seg.settled_lift_off() & (kmh >= LIFTOFF_SPEEDS_KMH[0]) & (kmh <= LIFTOFF_SPEEDS_KMH[1])
        if k is not None:
            pick &= k
        rows.append(seg.torque_nm[pick])
    rows = np.concatenate(rows) if rows else np.empty(0)
    return float(np.median(rows)) if len(rows) >= LIFTOFF_MIN_ROWS else None


def fit_pedal_map(segments: list[LogSegment], *, torque_peak_nm: float, motor_time_constant_s: float,
                  top_speed_mps: float, full_pedal_nm=None, filters: VcuFilters | None = None,
                  keep=None, slow_part: bool = True, liftoff_nm: float | None = None) -> PedalMapFit:
    """Fit the pedal map (and, unless given, the filters) to measured segments.

    Parameters
    ----------
    segments : list of LogSegment
        Pedal, speed and torque of the logs that are fitted (never the held-out ones).
    torque_peak_nm : float
        The motor's peak; the map stays within +-peak.
    motor_time_constant_s : float
        The motor's own lag (kept from the car's file).
    top_speed_mps : float
        The speed knots end at the first knot above it.
    full_pedal_nm : callable, optional
        speed (m/s, array) -> the torque at full pedal the car can give (its envelope and top-speed
        limiter); the full-pedal row is drawn towards it where the logs are silent.
    filters : VcuFilters, optional
        Given filters (only the map is fitted); by default they are searched.
    keep : list of bool arrays (or None), one per segment, optional
        The samples the map is fitted to (the others still drive the filters' states): e.g.
        without those where the battery, not the map, limits the torque.
    slow_part : bool
        Fit the map's slow part after the filters (the slow shares then 0; searched filters are moved
        once more for it); False: the map alone with the filters' slow shares.
    liftoff_nm : float, optional
        The car's settled lift-off torque (Nm, e.g. `liftoff_level_nm`); the zero-pedal row is drawn
        towards it from LIFTOFF_PRIOR_KMH up where the logs say little.

    Returns
    -------
    PedalMapFit
    """
    if not segments:
        raise ValueError("segments: none; expected at least one measured segment")
    pk = np.asarray(PEDAL_KNOTS_PCT, float)
    vk = np.asarray(SPEED_KNOTS_KMH, float) / 3.6
    last = int(np.searchsorted(vk, top_speed_mps)) + 1
    vk = vk[:max(min(last, len(vk)), 2)]
    penalty = _difference_penalty(len(pk), len(vk))
    prior_idx = prior_nm = None
    if full_pedal_nm is not None:
        prior_idx = (len(pk) - 1) * len(vk) + np.arange(len(vk))
        prior_nm = np.asarray(full_pedal_nm(vk), float)
    if liftoff_nm is not None:
        at = np.flatnonzero(vk * 3.6 >= LIFTOFF_PRIOR_KMH - 1e-9)  # row 0: the zero-pedal knots
        level = np.full(len(at), float(liftoff_nm))
        prior_idx = at if prior_idx is None else np.r_[prior_idx, at]
        prior_nm = level if prior_nm is None else np.r_[prior_nm, level]
    search: list[dict] = []

    seen: dict[tuple, float] = {}

    keep = keep or [None] * len(segments)
    keep_of = {id(seg): k for seg, k in zip(segments, keep)}

    def score(f: VcuFilters, stride: int, drives=None, segs=segments):
        ata, atb, yy, n = _normal_equations(segs, f, pk, vk, stride, drives, [keep_of[id(sg)] for sg in segs])
        theta = _solve(ata, atb, penalty, prior_idx, prior_nm)
        sse = yy - 2.0 * float(theta @ atb) + float(theta @ ata @ theta)
        return sse / max(n, 1), theta, ata, n

    drives = None
    searched = filters is None
    if searched:
        current = {name: v for names, grid in SEARCH.items() for name, v in zip(names, grid[0])}
        start = VcuFilters(**current, motor_s=motor_time_constant_s)
        # every k-th segment, about SEARCH_ROWS rows: the search's cost does not grow with the logs
        total = sum(len(seg.t_s) for seg in segments)
        sub = segments[::max(1, math.ceil(total / SEARCH_ROWS))]
        # the search splits the slow path where a first fit's torque is positive (the measured
        # torque flickers about zero): the split the kernel makes, near enough to rank filters
        sub_drives = _drives(sub, start, pk, vk, score(start, SEARCH_STRIDE, segs=sub)[1])
        best = score(start, SEARCH_STRIDE, sub_drives, sub)[0]
        search.append({**current, "mse_nm2": best})
        for _ in range(SEARCH_MOVES):  # steepest descent: every move from here, then the best one
            here, moved = current, False
            for names, grid in SEARCH.items():
                for values in grid:
                    trial = {**here, **dict(zip(names, values))}
                    if trial["slow_share"] == 0.0 and trial["slow_share_regen"] == 0.0:
                        trial["slow_s"] = here["slow_s"]  # no slow path: its time constant is moot
                    key_t = tuple(trial.values())
                    if key_t not in seen:
                        seen[key_t] = score(VcuFilters(**trial, motor_s=motor_time_constant_s), SEARCH_STRIDE,
                                            sub_drives, sub)[0]
                        search.append({**trial, "mse_nm2": seen[key_t]})
                    if seen[key_t] < best - 1e-9:
                        best, current, moved = seen[key_t], trial, True
            if not moved:
                break
        filters = VcuFilters(**current, motor_s=motor_time_constant_s)
    if slow_part:
        filters = dataclasses.replace(filters, slow_share=0.0, slow_share_regen=0.0)  # the slow part says it
        tried = []
        if searched:  # the filters once more for the map with its slow part, scored by its cross-validation
            filters, tried = _refine_for_slow_part(sub, [keep_of[id(sg)] for sg in sub], filters, pk, vk, penalty,
                                                   prior_idx, prior_nm)
        theta, ata, mse, n, choice = _fit_slow_part(segments, filters, pk, vk, keep, penalty, prior_idx, prior_nm)
        choice["search"] = tried
        K = len(pk) * len(vk)
        weight = np.diag(ata)[:K].reshape(len(pk), len(vk))
        table = _monotone_in_pedal(np.clip(theta[:K].reshape(len(pk), len(vk)), -torque_peak_nm, torque_peak_nm),
                                   weight)
        bound = SLOW_PART_MAX_PEAKS * torque_peak_nm
        slow = np.clip(theta[K:].reshape(-1, len(vk)), -bound, bound)
        return PedalMapFit(tuple(pk), tuple(vk), table, filters, n, math.sqrt(max(mse, 0.0)), search, weight,
                           slow, choice)
    mse, theta, ata, n = score(filters, 1, drives)
    for _ in range(REFINE):  # the demand's sign from the map just fitted
        drives = _drives(segments, filters, pk, vk, theta, drives)
        mse, theta, ata, n = score(filters, 1, drives)
    weight = np.diag(ata).reshape(len(pk), len(vk))
    table = np.clip(theta.reshape(len(pk), len(vk)), -torque_peak_nm, torque_peak_nm)
    table = _monotone_in_pedal(table, weight)
    return PedalMapFit(tuple(pk), tuple(vk), table, filters, n, math.sqrt(max(mse, 0.0)), search, weight)
