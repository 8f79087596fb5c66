"""Figures 9-12: each states what it shows (fit, max error, r) and shows the data it was given."""

import numpy as np
import pytest
from PIL import Image

import evtorque.ident.plots as plots
from evtorque.ident.metrics import fit_pct, pearson_r


def _title(path) -> str:
    with Image.open(path) as img:
        assert img.format == "PNG" and img.size[0] > 300
        return img.text["Title"]


@pytest.fixture
def signals():
    rng = np.random.default_rng(0)
    n = 500
    t_s = np.arange(n) * 0.1
    y = 100 * np.sin(t_s)
    y_sim = y + rng.normal(0, 2, n)
    y_sim[123] = y[123] + 17.5  # one large error at a known operating point
    pedal = rng.uniform(0, 100, n)
    omega = rng.uniform(0, 900, n)
    return t_s, y, y_sim, pedal, omega


def test_fit_and_scatter_state_the_metrics_of_their_data(tmp_path, signals):
    t_s, y, y_sim, _, _ = signals
    fit = plots.plot_fit(t_s, y, y_sim, tmp_path / "fit.png", title="lap:")
    assert _title(fit) == f"lap:  fit = {fit_pct(y, y_sim):.2f} %"
    sc = plots.plot_scatter(y, y_sim, tmp_path / "sc.png")
    assert _title(sc) == f"r = {pearson_r(y, y_sim):.4f}"
    assert sorted(q.name for q in tmp_path.iterdir()) == ["fit.png", "sc.png"]  # no temporary left


def test_error_map_puts_the_largest_error_in_its_cell(tmp_path, signals):
    _, y, y_sim, pedal, omega = signals
    err = y_sim - y
    p_edges, w_edges, grid = plots.error_map_grid(pedal, omega, err, bins=10)
    assert p_edges[0] == 0.0 and p_edges[-1] == 100.0 and grid.shape == (10, 10)
    i = np.searchsorted(w_edges, omega[123], side="right") - 1
    j = np.searchsorted(p_edges, pedal[123], side="right") - 1
    assert grid[i, j] == pytest.approx(17.5)
    assert np.nanmax(np.abs(grid)) == pytest.approx(17.5)
    # every visited cell, and only those, holds a value
    visited = np.zeros_like(grid, dtype=bool)
    visited[np.clip(np.digitize(omega, w_edges) - 1, 0, 9), np.clip(np.digitize(pedal, p_edges) - 1, 0, 9)] = True
    assert np.array_equal(np.isfinite(grid), visited)
    path = plots.plot_error_map(pedal, omega, err, tmp_path / "err.png", title="urban:")
    assert _title(path).startswith("urban:  max |error| = 17.50 Nm")
