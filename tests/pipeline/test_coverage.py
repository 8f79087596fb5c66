"""Coverage analysis: known visits give known coverage and gaps; region follows the formula."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from evtorque.pipeline.coverage.analysis import coverage
from evtorque.pipeline.coverage.grid import label_components, make_grid, nearest_source, reachable_region
from evtorque.pipeline.dataset.drive import DATASET_COLUMNS
from evtorque.pipeline.errors import InputError
from evtorque.vehicle import parameters as vehicle_parameters
from evtorque.vehicle.parameters import load_vehicle_params
from evtorque.vehicle.physics import torque_envelope_nm

WIDTHS = (5.0, 25.0, 10.0)


@pytest.fixture(scope="module")
def leaf():
    # by file path: under pytest the bare name can resolve against tests/vehicle (a namespace dir)
    return load_vehicle_params(Path(vehicle_parameters.__file__).parent / "params" / "leaf_2011.toml")


@pytest.fixture(scope="module")
def grid(leaf):
    return make_grid(WIDTHS, (100.0, leaf.motor_speed_max_radps, leaf.motor_torque_peak_nm))


@pytest.fixture(scope="module")
def reach(grid, leaf):
    return reachable_region(grid, leaf)


def write_dataset(path, values, *, drop=None, rows=None):
    """A dataset with all spec columns whose (pedal, omega, torque) rows are `values`."""
    values = np.asarray(values, dtype=float).reshape(-1, 3)
    n = len(values) if rows is None else rows
    cols = {name: np.zeros(n) for name in DATASET_COLUMNS}
    cols["road_class"] = np.full(n, "urban")
    cols["t_s"] = np.arange(n) * 0.1
    cols["pedal_pct"], cols["omega_radps"], cols["torque_nm"] = (values[:n, 0], values[:n, 1], values[:n, 2])
    df = pd.DataFrame(cols)
    if drop:
        df = df.drop(columns=[drop])
    path.parent.mkdir(parents=True, exist_ok=True)
    df.to_parquet(path)
    return path


def centre_samples(grid, bins, repeat=3):
    """`repeat` samples at the centre of each bin (index triples)."""
    idx = np.asarray(bins).reshape(-1, 3)
    pts = np.column_stack([grid.centres(a)[idx[:, a]] for a in range(3)])
    return np.repeat(pts, repeat, axis=0)


def interior_block(reach, size):
    """Lowest-index block of `size` bins that are all reachable."""
    sp, sw, st = size
    for i in range(reach.shape[0] - sp + 1):
        for j in range(reach.shape[1] - sw + 1):
            for k in range(reach.shape[2] - st + 1):
                if reach[i:i + sp, j:j + sw, k:k + st].all():
                    return i, j, k
    raise AssertionError("no block of that size in the reachable region")


def test_label_components_six_connectivity():
    mask = np.zeros((3, 3, 3), dtype=bool)
    mask[0, 0, 0] = mask[1, 1, 0] = True            # touch at an edge only: two components
    mask[2, 0, :] = True                             # a line: one component
    labels, n = label_components(mask)
    assert n == 3
    assert labels[0, 0, 0] != labels[1, 1, 0]
    assert len(set(labels[2, 0, :])) == 1 and labels[2, 0, 0] > 0
    assert (labels[~mask] == 0).all()


def test_nearest_source_manhattan():
    seeds = np.zeros((4, 4, 4), dtype=bool)
    seeds[0, 0, 0] = True
    src, dist = nearest_source(seeds)
    assert dist[3, 2, 1] == 6 and src[3, 2, 1] == 0


def test_known_visits_give_exact_coverage_and_gaps(tmp_path, grid, reach, leaf):
    """All reachable bins but three are visited; the three (two touching) are the gaps.

    Every other reachable bin is visited, so each gap is exactly its unvisited bins."""
    i, j, k = interior_block(reach, (1, 2, 1))
    far = interior_block(reach[:, j + 4:, :], (1, 1, 1))
    far = (far[0], far[1] + j + 4, far[2])
    holes = {(i, j, k), (i, j + 1, k), far}
    visit = [b for b in zip(*np.nonzero(reach)) if tuple(int(x) for x in b) not in holes]
    values = centre_samples(grid, visit)
    # two samples (below the dwell of 3) in a hole do not make it visited
    values = np.vstack([values, centre_samples(grid, [far], repeat=2)])
    path = write_dataset(tmp_path / "known" / "dataset.parquet", values)
    s = coverage(path, tmp_path / "out", figures=False, vehicle=leaf)
    n_reach = int(reach.sum())
    assert s["reachable_bins"] == n_reach
    assert s["visited_bins"] == n_reach - 3
    assert s["coverage_pct"] == pytest.approx(round(100.0 * (n_reach - 3) / n_reach, 3))
    assert s["visited_outside_bins"] == 0
    assert s["gaps_total"] == 2
    big, small = s["gaps"]
    assert big["size_bins"] == 2 and small["size_bins"] == 1
    e = grid.edges
    assert big["bounds"] == {"pedal_pct": [e[0][i], e[0][i + 1]], "omega_radps": [e[1][j], e[1][j + 2]],
                             "torque_nm": [e[2][k], e[2][k + 1]]}
    assert small["bounds"]["omega_radps"] == [e[1][far[1]], e[1][far[1] + 1]]
    assert big["nearest_visited"]["distance_bins"] == 1
    assert isinstance(big["suggestion"], str) and "rad/s" in big["suggestion"]
    on_disk = json.loads((tmp_path / "out" / "coverage.json").read_text())
    assert on_disk["gaps"][0]["bounds"] == big["bounds"]
    assert on_disk["datasets"][0]["samples"] == len(values)


def test_planted_hole_found_with_bounds(tmp_path, grid, reach, leaf):
    i, j, k = interior_block(reach, (2, 2, 2))
    hole = np.zeros_like(reach)
    hole[i:i + 2, j:j + 2, k:k + 2] = True
    values = centre_samples(grid, list(zip(*np.nonzero(reach & ~hole))))
    path = write_dataset(tmp_path / "hole" / "dataset.parquet", values)
    s = coverage(path, tmp_path / "out", figures=False, vehicle=leaf)
    assert s["gaps_total"] == 1
    gap = s["gaps"][0]
    e = grid.edges
    assert gap["size_bins"] == 8
    assert gap["bounds"]["pedal_pct"] == [e[0][i], e[0][i + 2]]
    assert gap["bounds"]["omega_radps"] == [e[1][j], e[1][j + 2]]
    assert gap["bounds"]["torque_nm"] == [e[2][k], e[2][k + 2]]
    assert s["coverage_pct"] == pytest.approx(round(100.0 * (reach.sum() - 8) / reach.sum(), 3))


def test_reachable_never_above_envelope(grid, reach, leaf):
    # the envelope does not rise with speed, so its highest value over a bin is at the low edge
    env_lo = torque_envelope_nm(grid.edges[1][:-1], leaf)
    idx = np.nonzero(reach)
    assert (grid.edges[2][idx[2]] < env_lo[idx[1]]).all()
    assert (grid.edges[1][idx[1]] < leaf.motor_speed_max_radps).all()
    assert (grid.edges[2][idx[2]] >= 0.0).all()  # regen off: nothing below 0 Nm
    # hand checks: full pedal at standstill reaches T_peak; at 500-525 rad/s P/omega < 160 Nm
    assert reach[19, 0, 27]
    assert not reach[:, 20, 16:].any() and reach[19, 20, 15]


def test_peak_torque_changes_region_as_formula(grid, reach, leaf):
    low = dataclasses.replace(leaf, motor_torque_peak_nm=200.0)
    reach_low = reachable_region(grid, low)
    top = lambda r, j: grid.edges[2][np.nonzero(r[:, j, :].any(axis=0))[0].max() + 1]  # noqa: E731
    assert top(reach, 0) == 280.0 and top(reach_low, 0) == 200.0
    assert not reach_low[:, :, 20:].any()
    # above P_max / T_peak = 400 rad/s both envelopes are P_max / omega: same map, same region
    j400 = int(np.searchsorted(grid.edges[1], 400.0))
    assert np.array_equal(reach[:, j400:, :], reach_low[:, j400:, :])
    assert not np.array_equal(reach[:, :j400, :], reach_low[:, :j400, :])


def test_two_datasets_comparison_hand_count(tmp_path, grid, reach, leaf):
    bins = [tuple(int(x) for x in b) for b in list(zip(*np.nonzero(reach)))[::97][:7]]
    a_bins, b_bins = bins[:5], bins[3:]             # both: bins 3, 4; only A: 0-2; only B: 5, 6
    pa = write_dataset(tmp_path / "route" / "dataset.parquet", centre_samples(grid, a_bins))
    pb = write_dataset(tmp_path / "artemis" / "dataset.parquet", centre_samples(grid, b_bins))
    s = coverage([pa, pb], tmp_path / "out", figures=False, vehicle=leaf)
    assert s["comparison"] == [{"a": "route", "b": "artemis", "only_a_bins": 3, "only_b_bins": 2, "both_bins": 2}]
    assert s["union"]["visited_bins"] == 7 and s["visited_bins"] == 7
    assert [d["visited_bins"] for d in s["datasets"]] == [5, 4]
    assert [d["name"] for d in s["datasets"]] == ["route", "artemis"]


def test_many_datasets_compare_each_with_the_others(tmp_path, grid, reach, leaf):
    """Five trips (more than MAX_PAIRWISE): not the 10 pairs but each trip against the other four;
    a trip's own bins are what it alone reached."""
    bins = [tuple(int(x) for x in b) for b in list(zip(*np.nonzero(reach)))[::53][:7]]
    shared, own = bins[:2], bins[2:]  # every trip visits the two shared bins and one of its own
    paths = [write_dataset(tmp_path / f"trip{k}" / "dataset.parquet", centre_samples(grid, shared + [own[k]]))
             for k in range(5)]
    s = coverage(paths, tmp_path / "out", figures=False, vehicle=leaf)
    assert s["comparison"] == [{"a": f"trip{k}", "b": "the other 4", "only_a_bins": 1, "only_b_bins": 4,
                                "both_bins": 2} for k in range(5)]


def test_negative_torque_bins_counted_only_where_visited(tmp_path, grid, reach, leaf):
    values = np.vstack([centre_samples(grid, [(0, 30, 0)]), np.repeat([[1.0, 760.0, -15.0]], 3, axis=0)])
    s = coverage(write_dataset(tmp_path / "regen" / "dataset.parquet", values), tmp_path / "out", figures=False, vehicle=leaf)
    assert s["grid"]["torque_nm"][0] == -20.0
    assert s["reachable_bins"] == int(reach.sum()) + 1
    assert s["visited_bins"] == 2


def test_outputs_figures_and_markdown(tmp_path, grid, reach, leaf):
    rng = np.random.default_rng(0)
    visit = list(zip(*np.nonzero(reach)))
    pick = [visit[i] for i in rng.choice(len(visit), 300, replace=False)]
    path = write_dataset(tmp_path / "lap" / "dataset.parquet", centre_samples(grid, pick))
    out = tmp_path / "out"
    s = coverage(path, out, vehicle=leaf)
    assert len(s["figures"]) == 6
    for name in s["figures"]:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"]({name})" in (out / "coverage.md").read_text()
    assert not [p for p in out.iterdir() if p.name.startswith(".staging")]
    for key in ("grid", "reachable_bins", "visited_bins", "coverage_pct", "gaps", "pedal_max_pct",
                "torque_max_nm", "coverage_2d", "datasets"):
        assert key in s


def _one_line_error(fn):
    with pytest.raises(InputError) as info:
        fn()
    assert "\n" not in str(info.value)
    return str(info.value)


def test_bad_inputs(tmp_path, grid, leaf):
    good = write_dataset(tmp_path / "good" / "dataset.parquet", centre_samples(grid, [(0, 1, 0)]))
    text = tmp_path / "notparquet.parquet"
    text.write_text("t_s,pedal_pct\n0,1\n")
    assert "Parquet" in _one_line_error(lambda: coverage(text, tmp_path / "o1", figures=False, vehicle=leaf))
    missing = write_dataset(tmp_path / "m" / "dataset.parquet", centre_samples(grid, [(0, 1, 0)]), drop="torque_nm")
    assert "torque_nm" in _one_line_error(lambda: coverage(missing, tmp_path / "o2", figures=False, vehicle=leaf))
    empty = write_dataset(tmp_path / "e" / "dataset.parquet", np.zeros((0, 3)))
    assert "empty" in _one_line_error(lambda: coverage(empty, tmp_path / "o3", figures=False, vehicle=leaf))
    for name in ("pedal_bin_pct", "omega_bin_radps", "torque_bin_nm"):
        for bad in (0.0, -5.0):
            msg = _one_line_error(lambda: coverage(good, tmp_path / "o4", figures=False, vehicle=leaf, **{name: bad}))
            assert msg.startswith(name)
    _one_line_error(lambda: coverage(good, tmp_path / "o5", figures=False, vehicle=leaf, min_dwell_samples=0))
    assert not any((tmp_path / f"o{i}").exists() for i in range(1, 6))
