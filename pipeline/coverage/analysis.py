"""Coverage of the pedal-speed-moment space by datasets, its gaps and what driving closes them.

`coverage(paths, out_dir)` bins every dataset on one (S_D %, omega rad/s, M_e Nm) grid, compares
the visited bins with the region the vehicle can reach (pedal map and motor envelope, see
`pipeline.coverage.grid` for how creep, zero and negative torque are treated), finds the gaps
(connected unvisited reachable regions, 6-connectivity), says for each what manoeuvre would reach
it, and writes ``coverage.json``, ``coverage.md`` and PNG figures (paper Figures 4b and 7, one gap
map per 2-D projection).

Conventions: a bin is *visited* by a dataset when it holds at least `min_dwell_samples` samples;
the union of several datasets is the union of their visited bins; coverage counts only visited
bins inside the reachable region (coverage_pct = visited reachable / reachable, in %). A 2-D
projection bin is reachable when any bin of its column is, and visited when its column holds at
least `min_dwell_samples` samples of the dataset.

Per road surface (``by_surface``, from the datasets' ``road_friction``; files written before it
existed count as dry): the samples on each peak friction, the bins they visit, their coverage of
the (dry-asphalt) reachable region and the time traction control limited the moment: on snow and
ice the tyres, not the motor, bound the moment, so their share of the space is smaller.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from dataclasses import dataclass, field

import numpy as np

from evtorque.pipeline.coverage.grid import (AXES, PROJECTIONS, CoverageGrid, bin_counts, bin_means, check_bin_width,
                                    label_components, make_grid, nearest_source, pedal_map_range,
                                    reachable_region)
from evtorque.pipeline.coverage.reach import KINDS, DriverReach, driver_reach, reach_summary, road_envelope
from evtorque.pipeline.dataset.io import dataset_paths as expand_dataset_paths
from evtorque.pipeline.dataset.io import read_dataset
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.outputs import check_output_dir, relative_path, staged_output, write_json
from evtorque.vehicle.constants import GRAVITY_MPS2, KMH_PER_MPS
from evtorque.vehicle.parameters import DEFAULT_VEHICLE

_COLUMNS = ["pedal_pct", "omega_radps", "torque_nm", "vx_mps"]
# a measured log has no posted limit and, where its elevation channel is flat, no grade: NaN
_ROAD_COLUMNS = ["grade_pct", "speed_limit_mps"]
MAX_GAPS_LISTED = 100  # coverage.json lists the largest gaps; `gaps_total` counts them all


@dataclass
class CoverageData:
    """One dataset's samples: ``values`` shape (n_samples, 3) = pedal %, omega rad/s, torque Nm."""

    name: str
    path: str
    values: np.ndarray
    vx_mps: np.ndarray
    grade_pct: np.ndarray
    speed_limit_mps: np.ndarray | None = None
    samples_dropped: int = 0  # rows with a NaN pedal, motor speed or moment (said on stderr, in coverage.json)
    first_dropped_row: int | None = None
    road_friction: np.ndarray | None = None  # None: a dataset from before road friction (dry)
    tcs_active: np.ndarray | None = None


@dataclass
class CoverageResult:
    """Arrays behind coverage.json (for the figures): masks of shape ``grid.shape``."""

    grid: CoverageGrid
    reachable: np.ndarray
    visited: list[np.ndarray]
    counts: list[np.ndarray]
    union: np.ndarray
    gap_labels: np.ndarray
    driver: DriverReach | None = None
    summary: dict = field(default_factory=dict)


# ---- public entry point ---------------------------------------------------------------------
def check_coverage_options(*, pedal_bin_pct=5.0, omega_bin_radps=25.0, torque_bin_nm=10.0, min_dwell_samples=3,
                           figures=True, vehicle=None) -> tuple[float, float, float]:
    """coverage's options checked before there is data (a batch file's coverage job's too); returns
    the bin widths. With `vehicle`, its grid must stay within the bound on bins too. InputError
    naming the first option that is not what coverage takes."""
    widths = (check_bin_width("pedal_bin_pct", pedal_bin_pct), check_bin_width("omega_bin_radps", omega_bin_radps),
              check_bin_width("torque_bin_nm", torque_bin_nm))
    if isinstance(min_dwell_samples, bool) or not isinstance(min_dwell_samples, (int, np.integer)) \
            or min_dwell_samples < 1:
        raise InputError(f"min_dwell_samples: got {min_dwell_samples!r}; expected an integer >= 1")
    if not isinstance(figures, bool):
        raise InputError(f"figures: got {figures!r}; expected true or false")
    if vehicle is not None:
        make_grid(widths, _grid_tops(_vehicle_params(vehicle)))
    return widths


def _grid_tops(vehicle) -> tuple[float, float, float]:
    """The physical top of each axis: full pedal, the motor's top speed, its peak moment."""
    return 100.0, vehicle.motor_speed_max_radps, vehicle.motor_torque_peak_nm


def coverage(dataset_paths, out_dir, *, vehicle=DEFAULT_VEHICLE, pedal_bin_pct: float = 5.0,
             omega_bin_radps: float = 25.0, torque_bin_nm: float = 10.0, min_dwell_samples: int = 3,
             figures: bool = True, overwrite: bool = False) -> dict:
    """Coverage analysis of one or several datasets; writes coverage.json, coverage.md, figures.

    Parameters
    ----------
    dataset_paths : path or sequence of paths
        Dataset Parquet files, folders of them (a batch's ``datasets/``) or globs
        (`pipeline.dataset.io.dataset_paths`; spec columns: pedal_pct, omega_radps, torque_nm,
        vx_mps and grade_pct are used).
    out_dir : path
        Output folder; written through a staging folder, so nothing half-written is left. New,
        empty or an earlier coverage output (replaced as a whole); any other folder only with
        `overwrite`.
    vehicle : str, Path or vehicle.VehicleParams
        Vehicle whose pedal map and envelope define the reachable region.
    pedal_bin_pct, omega_bin_radps, torque_bin_nm : float > 0
        Bin widths, %, rad/s, Nm.
    min_dwell_samples : int >= 1
        Samples a bin must hold to count as visited.
    figures : bool
        Write the PNG figures (off for benchmarks).

    Returns
    -------
    dict
        The content of coverage.json.

    Raises
    ------
    InputError
        A file is not a dataset (not Parquet, a column missing, empty), a bin width is <= 0, or
        the vehicle cannot be loaded; one-line message.
    """
    t0 = time.perf_counter()
    widths = check_coverage_options(pedal_bin_pct=pedal_bin_pct, omega_bin_radps=omega_bin_radps,
                                    torque_bin_nm=torque_bin_nm, min_dwell_samples=min_dwell_samples,
                                    figures=figures)
    paths = expand_dataset_paths(dataset_paths) if dataset_paths else []
    if not paths:
        raise InputError("dataset_paths: got no dataset; expected at least one dataset.parquet")
    inputs = paths + ([vehicle] if isinstance(vehicle, (str, Path)) and Path(vehicle).exists() else [])
    check_output_dir(out_dir, "coverage", overwrite=overwrite, inputs=inputs)
    params = _vehicle_params(vehicle)
    data = _unique_names([load_coverage_data(p) for p in paths])
    for d in data:
        check_physical_range(d, params)
    for d in data:  # coverage.json says where each came from, relative to its own folder
        d.path = relative_path(d.path, out_dir)
    result = analyse_coverage(data, params, widths, min_dwell_samples=int(min_dwell_samples))
    summary = result.summary
    summary["vehicle"] = params.name
    with staged_output(out_dir, "coverage", overwrite=overwrite, inputs=inputs) as stage:
        names = []
        if figures:
            from evtorque.pipeline.coverage.plots import coverage_figures

            names = coverage_figures(result, data, params, stage)
        summary["figures"] = names
        summary["wall_s"] = round(time.perf_counter() - t0, 3)
        from evtorque.pipeline.coverage.plots import coverage_markdown

        (stage / "coverage.md").write_text(coverage_markdown(summary))
        write_json(stage / "coverage.json", summary)
    return summary


def _vehicle_params(vehicle):
    from evtorque.vehicle.parameters import VehicleParams, load_vehicle_params

    if isinstance(vehicle, VehicleParams):
        return vehicle
    try:
        return load_vehicle_params(DEFAULT_VEHICLE if vehicle is None else vehicle)
    except ValueError as exc:
        raise InputError(str(exc)) from None


def load_coverage_data(path) -> CoverageData:
    """Read the coverage columns of one dataset; rows with a non-finite value are dropped."""
    ds = read_dataset(path, columns=_COLUMNS, numeric=_COLUMNS,
                      optional=[*_ROAD_COLUMNS, "road_friction", "tcs_active"])
    cols = {c: ds.frame[c].to_numpy(dtype=np.float64) if c in ds.frame else np.full(len(ds.frame), np.nan)
            for c in _COLUMNS + _ROAD_COLUMNS}
    values = np.column_stack([cols["pedal_pct"], cols["omega_radps"], cols["torque_nm"]])
    ok = np.isfinite(values).all(axis=1)
    if not ok.any():
        raise InputError(f"{path}: no row with finite pedal_pct, omega_radps and torque_nm; expected numbers")
    first_dropped = int(np.argmax(~ok)) if not ok.all() else None
    vx = np.where(np.isfinite(cols["vx_mps"]), cols["vx_mps"], np.nan)[ok]
    mu = ds.frame["road_friction"].to_numpy(dtype=np.float64)[ok] if "road_friction" in ds.frame else None
    tcs = ds.frame["tcs_active"].to_numpy(dtype=bool)[ok] if "tcs_active" in ds.frame else None
    return CoverageData(name=ds.name, path=str(path), values=values[ok], vx_mps=vx,
                        grade_pct=cols["grade_pct"][ok], speed_limit_mps=cols["speed_limit_mps"][ok],
                        samples_dropped=int((~ok).sum()), first_dropped_row=first_dropped, road_friction=mu,
                        tcs_active=tcs)


OUTLIER_FACTOR = 1.5  # beyond 1.5 x the vehicle's own maxima a sample is no drive of it


def check_physical_range(d: CoverageData, vehicle) -> None:
    """InputError naming the first sample outside what the vehicle can do (pedal 0..100 %, motor
    speed and moment within 1.5 x its maxima): one outlier would stretch the grid to it."""
    limits = (("pedal_pct", -0.5, 100.5, "%"),
              ("omega_radps", -OUTLIER_FACTOR * vehicle.motor_speed_max_radps,
               OUTLIER_FACTOR * vehicle.motor_speed_max_radps, "rad/s"),
              ("torque_nm", -OUTLIER_FACTOR * vehicle.motor_torque_peak_nm,
               OUTLIER_FACTOR * vehicle.motor_torque_peak_nm, "Nm"))
    for axis, (name, lo, hi, unit) in enumerate(limits):
        bad = (d.values[:, axis] < lo) | (d.values[:, axis] > hi)
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise InputError(f"{d.path}: column {name}, sample {row} = {d.values[row, axis]:g} {unit}; expected "
                             f"{lo:g}..{hi:g} {unit} (the vehicle {vehicle.name}'s range)")


def _unique_names(data: list[CoverageData]) -> list[CoverageData]:
    seen: dict[str, int] = {}
    for d in data:
        if d.name in seen:
            seen[d.name] += 1
            d.name = f"{d.name} ({seen[d.name]})"
        else:
            seen[d.name] = 1
    return data


# ---- analysis (pure) ------------------------------------------------------------------------
def analyse_coverage(data: list[CoverageData], vehicle, widths: tuple[float, float, float], *,
                     min_dwell_samples: int = 3) -> CoverageResult:
    """Bin, compare with the reachable region, find gaps; returns arrays and the JSON summary."""
    lo = np.min([d.values.min(axis=0) for d in data], axis=0)
    hi = np.max([d.values.max(axis=0) for d in data], axis=0)
    grid = make_grid(widths, _grid_tops(vehicle), lo, hi)
    reach = reachable_region(grid, vehicle)
    counts = [bin_counts(d.values, grid) for d in data]
    visited = [c >= min_dwell_samples for c in counts]
    union = np.logical_or.reduce(visited)
    # negative-torque bins are reachable only where data visit them (regen was on)
    negative = (grid.edges[2][:-1] < 0.0)[None, None, :]
    reach = reach | (union & negative)
    # how a driver reaches each bin on the roads the data drove; the gaps are of the bins a
    # manoeuvre can reach, the others are listed apart (needs_another_road)
    from evtorque.vehicle import top_speed_mps

    roads = road_envelope([d.grade_pct for d in data], [d.vx_mps for d in data],
                          [d.speed_limit_mps if d.speed_limit_mps is not None else np.full(len(d.values), np.nan)
                           for d in data], top_speed_mps=float(top_speed_mps(vehicle)))
    t_min, t_max, _ = pedal_map_range(grid, vehicle)
    driver = driver_reach(grid, reach, t_min, t_max, vehicle, roads, top_speed_mps=float(top_speed_mps(vehicle)),
                          min_dwell_samples=min_dwell_samples)
    gap_mask = driver.drivable & ~union
    labels, n_gaps = label_components(gap_mask)
    result = CoverageResult(grid=grid, reachable=reach, visited=visited, counts=counts, union=union,
                            gap_labels=labels, driver=driver)
    all_values = np.concatenate([d.values for d in data])
    op = {"vx_mps": bin_means(all_values, np.concatenate([d.vx_mps for d in data]), grid),
          "grade_pct": bin_means(all_values, np.concatenate([d.grade_pct for d in data]), grid)}
    gaps = _describe_gaps(labels, n_gaps, grid, union, op, vehicle, driver)
    per_ds = []
    for d, c, v in zip(data, counts, visited):
        own_labels, n_own = label_components(driver.drivable & ~v)
        own_sizes = np.bincount(own_labels[own_labels > 0]) if n_own else np.zeros(1, int)
        per_ds.append({
            "name": d.name, "path": d.path, "samples": int(len(d.values)), "samples_dropped": d.samples_dropped,
            "first_dropped_row": d.first_dropped_row,
            "pedal_max_pct": float(d.values[:, 0].max()), "torque_max_nm": float(d.values[:, 2].max()),
            "omega_max_radps": float(d.values[:, 1].max()),
            **_coverage_counts(reach, v, c, min_dwell_samples),
            "gaps_total": int(n_own), "largest_gap_bins": int(own_sizes.max()) if n_own else 0,
        })
    union_counts = np.sum(counts, axis=0)
    head = _coverage_counts(reach, union, union_counts if len(data) == 1 else None, min_dwell_samples,
                            visited_2d=None if len(data) == 1 else [_project_visited(c, min_dwell_samples)
                                                                    for c in counts])
    summary = {
        "bin_width": dict(zip(AXES, widths)),
        "min_dwell_samples": min_dwell_samples,
        "grid": grid.as_dict(),
        "grid_shape": list(grid.shape),
        "reachable_bins": int(reach.sum()),
        **head,
        "pedal_max_pct": max(d["pedal_max_pct"] for d in per_ds),
        "torque_max_nm": max(d["torque_max_nm"] for d in per_ds),
        "driver_reach": reach_summary(driver, union),
        "gaps_total": int(n_gaps),
        "gaps": gaps[:MAX_GAPS_LISTED],
        "needs_another_road": _needs_road_regions(driver, union, grid),
        "unvisited_drivable": _unvisited_drivable(driver, union, grid),
        "datasets": per_ds,
    }
    summary["by_surface"] = coverage_by_surface(data, grid, reach, min_dwell_samples)
    if len(data) > 1:
        summary["union"] = {"names": [d.name for d in data], **head}
        summary["comparison"] = compare_visited(data, visited, reach)
    result.summary = summary
    return result


def coverage_by_surface(data: list[CoverageData], grid: CoverageGrid, reach: np.ndarray, min_dwell: int) -> list[dict]:
    """Per peak friction of the data (all datasets together): samples, visited reachable bins,
    coverage %, the torque reached and the share of the samples with traction control acting."""
    from evtorque.pipeline.scenario.surface import PEAK_FRICTION

    names = {v: k for k, v in PEAK_FRICTION.items()}
    mus = [d.road_friction if d.road_friction is not None else np.ones(len(d.values)) for d in data]
    total = sum(len(d.values) for d in data)
    out = []
    for mu in sorted(set(np.unique(np.concatenate(mus)).tolist()), reverse=True):
        parts = [d.values[m == mu] for d, m in zip(data, mus)]
        values = np.concatenate(parts)
        tcs = np.concatenate([d.tcs_active[m == mu] if d.tcs_active is not None else np.zeros(int((m == mu).sum()), bool)
                              for d, m in zip(data, mus)])
        visited = np.logical_or.reduce([bin_counts(p, grid) >= min_dwell for p in parts if len(p)]) & reach
        out.append({"surface": names.get(mu, f"{mu:g}"), "road_friction": mu, "samples": int(len(values)),
                    "sample_share": round(len(values) / total, 4) if total else 0.0,
                    "visited_bins": int(visited.sum()), "coverage_pct": _pct(visited.sum(), reach.sum()),
                    "torque_max_nm": round(float(values[:, 2].max()), 3),
                    "tcs_active_share_pct": round(100.0 * float(tcs.mean()), 3) if len(tcs) else 0.0})
    return out


def _project_visited(counts: np.ndarray, min_dwell: int) -> dict:
    out = {}
    for a, b in PROJECTIONS:
        drop = ({0, 1, 2} - {AXES.index(a), AXES.index(b)}).pop()
        out[f"{a}-{b}"] = counts.sum(axis=drop) >= min_dwell
    return out


def _coverage_counts(reach, visited, counts, min_dwell, visited_2d=None) -> dict:
    """visited / outside / coverage in 3-D and per projection (2-D from the column counts)."""
    n_reach = int(reach.sum())
    inside = int((visited & reach).sum())
    proj = {}
    v2d = visited_2d
    if v2d is None:
        v2d = _project_visited(counts, min_dwell)
    else:  # union: a projection bin is visited when one dataset visits it
        v2d = {k: np.logical_or.reduce([v[k] for v in v2d]) for k in v2d[0]}
    for a, b in PROJECTIONS:
        key = f"{a}-{b}"
        drop = ({0, 1, 2} - {AXES.index(a), AXES.index(b)}).pop()
        r2 = reach.any(axis=drop)
        proj[key] = {"reachable_bins": int(r2.sum()), "visited_bins": int((v2d[key] & r2).sum()),
                     "coverage_pct": _pct((v2d[key] & r2).sum(), r2.sum())}
    return {"visited_bins": inside, "visited_outside_bins": int((visited & ~reach).sum()),
            "coverage_pct": _pct(inside, n_reach), "coverage_2d": proj}


def _pct(num, den) -> float:
    return round(100.0 * float(num) / float(den), 3) if den else 0.0


MAX_PAIRWISE = 4  # up to this many datasets every pair is compared; beyond, each with all the others


def compare_visited(data: list[CoverageData], visited: list[np.ndarray], reach: np.ndarray) -> list[dict]:
    """Counts of visited reachable bins: only in A, only in B, in both.

    Up to ``MAX_PAIRWISE`` datasets every pair (A, B); with more (the 32 trips of a car's logs
    would make 496 pairs) each dataset A against all the others together (B is ``"the other N"``):
    ``only_a_bins`` is then what that dataset alone reached.
    """
    reached = [v & reach for v in visited]
    if len(data) <= MAX_PAIRWISE:
        pairs = [(data[i].name, data[j].name, reached[i], reached[j])
                 for i in range(len(data)) for j in range(i + 1, len(data))]
    else:
        count = np.sum(reached, axis=0)  # how many datasets reached each bin
        pairs = [(d.name, f"the other {len(data) - 1}", r, count - r > 0) for d, r in zip(data, reached)]
    return [{"a": name_a, "b": name_b, "only_a_bins": int((a & ~b).sum()), "only_b_bins": int((b & ~a).sum()),
             "both_bins": int((a & b).sum())} for name_a, name_b, a, b in pairs]


# ---- gaps and what would reach them ---------------------------------------------------------
def _unvisited_drivable(driver: DriverReach, union, grid: CoverageGrid) -> dict:
    """Every unvisited bin a driver can reach, at its centre, with how it is held: what the
    gap-filling planner works from."""
    idx = np.nonzero(driver.drivable & ~union)
    c = [grid.centres(a)[idx[a]] for a in range(3)]
    rows = [[round(float(p), 3), round(float(w), 3), round(float(t), 3), KINDS[int(kd)], round(float(a), 3),
             round(float(g), 2)]
            for p, w, t, kd, a, g in zip(*c, driver.kind[idx], driver.accel_mps2[idx], driver.grade_pct[idx])]
    return {"columns": ["pedal_pct", "omega_radps", "torque_nm", "kind", "accel_mps2", "grade_pct"], "rows": rows}


def _needs_road_regions(driver: DriverReach, union, grid: CoverageGrid) -> list[dict]:
    """Unvisited bins no road of the data holds, as connected regions with the road they need."""
    labels, n = label_components(driver.needs_road & ~union)
    if n == 0:
        return []
    idx = np.indices(grid.shape)
    sizes = np.bincount(labels.ravel(), minlength=n + 1)[1:]
    out = []
    for k in np.lexsort((np.arange(n), -sizes))[:MAX_GAPS_LISTED]:
        members = labels == k + 1
        bounds = {name: [round(float(grid.edges[a][idx[a][members].min()]), 6),
                         round(float(grid.edges[a][idx[a][members].max() + 1]), 6)] for a, name in enumerate(AXES)}
        grades = driver.grade_pct[members]
        speeds = driver.speed_needed_kmh[members]
        need = {"size_bins": int(sizes[k]), "bounds": bounds,
                "grade_needed_pct": [round(float(np.nanmin(grades)), 1), round(float(np.nanmax(grades)), 1)]
                if np.isfinite(grades).any() else None,
                "bins_without_any_road": int((~np.isfinite(grades)).sum()),
                "speed_limit_needed_kmh": round(float(np.nanmin(speeds)), 0) if np.isfinite(speeds).any() else None}
        w = bounds["omega_radps"]
        what = (f"a grade of {need['grade_needed_pct'][0]:g} to {need['grade_needed_pct'][1]:g} %"
                if need["grade_needed_pct"] else "no road within +-30 % grade")
        if need["speed_limit_needed_kmh"]:
            what += f", or a limit of at least {need['speed_limit_needed_kmh']:g} km/h"
        if need["bins_without_any_road"]:
            what += f"; {need['bins_without_any_road']} bins beyond the top-speed limiter or any grade"
        need["suggestion"] = (f"{bounds['pedal_pct'][0]:g}-{bounds['pedal_pct'][1]:g} % pedal at "
                              f"{w[0]:g}-{w[1]:g} rad/s, {bounds['torque_nm'][0]:g}-{bounds['torque_nm'][1]:g} Nm: "
                              f"needs another road ({what})")
        out.append(need)
    return out


def _describe_gaps(labels, n_gaps, grid: CoverageGrid, union, op: dict, vehicle,
                   driver: DriverReach | None = None) -> list[dict]:
    if n_gaps == 0:
        return []
    flat = labels.ravel()
    sizes = np.bincount(flat, minlength=n_gaps + 1)[1:]
    source, dist = nearest_source(union)
    dist_flat = np.where(dist.ravel() >= 0, dist.ravel(), np.iinfo(np.int64).max)
    idx = np.indices(grid.shape).reshape(3, -1)
    in_gap = flat > 0
    g = flat[in_gap] - 1
    lo_idx = np.stack([np.full(n_gaps, np.iinfo(np.int64).max)] * 3)
    hi_idx = np.stack([np.full(n_gaps, -1)] * 3)
    for a in range(3):
        np.minimum.at(lo_idx[a], g, idx[a, in_gap])
        np.maximum.at(hi_idx[a], g, idx[a, in_gap])
    # the gap's cell nearest to a visited bin: lexicographic min of (distance, flat index)
    cells = np.flatnonzero(in_gap)
    order = np.lexsort((cells, dist_flat[cells], g))
    first = np.ones(len(order), dtype=bool)
    first[1:] = g[order][1:] != g[order][:-1]
    nearest_cell = np.empty(n_gaps, dtype=np.int64)
    nearest_cell[g[order][first]] = cells[order][first]
    centres = [grid.centres(a) for a in range(3)]
    gaps = []
    for k in np.lexsort((np.arange(n_gaps), -sizes)):
        bounds = {name: [round(float(grid.edges[a][lo_idx[a, k]]), 6), round(float(grid.edges[a][hi_idx[a, k] + 1]), 6)]
                  for a, name in enumerate(AXES)}
        members = flat == k + 1
        centroid = [float(np.mean(centres[a][idx[a, members]])) for a in range(3)]
        src = source.ravel()[nearest_cell[k]]
        nearest = None
        if src >= 0:
            s = np.unravel_index(src, grid.shape)
            nearest = {name: round(float(centres[a][s[a]]), 6) for a, name in enumerate(AXES)}
            nearest["distance_bins"] = int(dist.ravel()[nearest_cell[k]])
            for key, arr in op.items():
                val = float(arr[s])
                nearest[key] = round(val, 3) if math.isfinite(val) else None
        gap = {"rank": len(gaps) + 1, "size_bins": int(sizes[k]), "bounds": bounds,
               "centroid": {name: round(c, 3) for name, c in zip(AXES, centroid)}, "nearest_visited": nearest}
        gap.update(suggest_manoeuvre(bounds, centroid, vehicle))
        if driver is not None:
            gap["reach"] = _gap_reach(driver, members.reshape(grid.shape))
        gaps.append(gap)
    return gaps


def _gap_reach(driver: DriverReach, members: np.ndarray) -> dict:
    """How the gap's bins are held: bins per kind, the median acceleration and road grade."""
    kinds = driver.kind[members]
    a = driver.accel_mps2[members]
    g = driver.grade_pct[members]
    return {**{f"{name}_bins": int((kinds == code).sum()) for code, name in enumerate(KINDS) if name != "needs_road"},
            "accel_mps2": round(float(np.median(a)), 3), "grade_pct": round(float(np.median(g)), 2)}


def _pedal_words(pedal_pct: float) -> str:
    if pedal_pct >= 80.0:
        return "full pedal"
    if pedal_pct >= 40.0:
        return "moderate pedal"
    if pedal_pct >= 10.0:
        return "light pedal"
    return "pedal nearly released"


def suggest_manoeuvre(bounds: dict, centroid: list[float], vehicle) -> dict:
    """What driving reaches a gap: kind, the speed range, the steady-state grade or acceleration.

    The gap's centroid moment gives a wheel force F = M_e i eta / r; at the centroid speed
    (no slip, v = omega r / i) the grade that holds it in steady state solves
    sin(theta) + C_rr cos(theta) = (F - F_aero) / (m g); when no grade up to 30 % does, the gap
    needs acceleration a = (F - F_road,flat) / m_eq.

    Returns
    -------
    dict with ``manoeuvre`` (standing_start, kick_down, climb, cruise, descent, acceleration),
    ``speed_kmh`` [lo, hi], ``steady_grade_pct`` (None if not steady), ``flat_accel_mps2`` and
    a plain-language ``suggestion``.
    """
    from evtorque.vehicle.physics import aero_drag_force_n, road_load_force_n, wheel_force_n

    r, i = vehicle.wheel_radius_m, vehicle.gear_ratio
    w_lo, w_hi = bounds["omega_radps"]
    v_lo, v_hi = max(w_lo, 0.0) * r / i, max(w_hi, 0.0) * r / i
    pedal_c, omega_c, torque_c = centroid
    v_c = max(omega_c, 0.0) * r / i
    force = float(wheel_force_n(torque_c, vehicle))
    aero = float(aero_drag_force_n(v_c, vehicle))
    q = (force - aero) / (vehicle.mass_kg * GRAVITY_MPS2)
    crr = vehicle.rolling_resist_coef
    s = q / math.sqrt(1.0 + crr * crr)
    grade = None
    if abs(s) < 1.0:
        theta = math.asin(s) - math.atan(crr)
        grade = 100.0 * math.tan(theta)
        if abs(grade) > 30.0:
            grade = None
    accel = (force - float(road_load_force_n(v_c, 0.0, vehicle))) / vehicle.mass_equivalent_kg
    pedal = bounds["pedal_pct"]
    torque = bounds["torque_nm"]
    words = "pedal anywhere" if pedal[1] - pedal[0] >= 50.0 else _pedal_words(pedal_c)
    where = (f"{words} ({pedal[0]:g}-{pedal[1]:g} %) at {w_lo:g}-{w_hi:g} rad/s "
             f"({v_lo * KMH_PER_MPS:.0f}-{v_hi * KMH_PER_MPS:.0f} km/h), {torque[0]:g}-{torque[1]:g} Nm")
    base = vehicle.base_speed_radps
    if pedal_c >= 80.0 and omega_c < 0.5 * base:
        kind, what = "standing_start", "uphill start / kick-down from standstill"
    elif pedal_c >= 80.0:
        kind, what = "kick_down", f"kick-down at about {v_c * KMH_PER_MPS:.0f} km/h (overtaking, motorway merge)"
    elif grade is not None and grade > 2.0:
        kind, what = "climb", f"steady climb of about {grade:.0f} % at {v_c * KMH_PER_MPS:.0f} km/h"
    elif grade is not None and grade >= -2.0:
        kind, what = "cruise", f"steady cruise at about {v_c * KMH_PER_MPS:.0f} km/h on a near-flat road"
    elif grade is not None:
        kind, what = "descent", f"holding {v_c * KMH_PER_MPS:.0f} km/h downhill on about {grade:.0f} %"
    else:
        kind, what = "acceleration", f"hard acceleration through {v_c * KMH_PER_MPS:.0f} km/h ({accel:.1f} m/s² on the flat)"
    return {"manoeuvre": kind, "speed_kmh": [round(v_lo * KMH_PER_MPS, 1), round(v_hi * KMH_PER_MPS, 1)],
            "steady_grade_pct": None if grade is None else round(grade, 1),
            "flat_accel_mps2": round(accel, 2), "suggestion": f"{where}: {what}"}
