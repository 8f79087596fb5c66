"""Metric definitions against hand calculations."""

import math

import numpy as np
import pytest

from evtorque.ident.errors import IdentError
from evtorque.ident.metrics import fit_pct, max_abs_err, metrics_from_outputs, pearson_r, rmse


def test_fit_is_matlab_nrmse_by_hand():
    y = np.array([1.0, 2.0, 3.0, 4.0])
    y_hat = np.array([1.0, 2.0, 3.0, 5.0])
    # ||y - y_hat|| = 1; ||y - mean(y)|| = sqrt(1.5^2 + 0.5^2 + 0.5^2 + 1.5^2) = sqrt(5)
    assert fit_pct(y, y_hat) == pytest.approx(100.0 * (1.0 - 1.0 / math.sqrt(5.0)), abs=1e-12)
    assert fit_pct(y, y) == 100.0
    assert fit_pct(y, np.full(4, 2.5)) == pytest.approx(0.0, abs=1e-12)
    assert fit_pct(y, -y) < 0


def test_error_figures_by_hand():
    y = np.array([0.0, 1.0, 2.0, 3.0])
    y_hat = np.array([0.0, 2.0, 2.0, 1.0])
    assert rmse(y, y_hat) == pytest.approx(math.sqrt((1 + 4) / 4))
    assert max_abs_err(y, y_hat) == 2.0


def test_pearson_by_hand():
    y = np.array([1.0, 2.0, 3.0])
    assert pearson_r(y, 2.0 * y + 5.0) == pytest.approx(1.0)
    assert pearson_r(y, -y) == pytest.approx(-1.0)
    # dy = (-1, 0, 1), dh = (1, -2, 1) -> dot 0
    assert pearson_r(y, np.array([2.0, -1.0, 2.0])) == pytest.approx(0.0, abs=1e-15)


def test_diverged_simulation_gives_none_in_block():
    y = np.array([1.0, 2.0, 3.0])
    block = metrics_from_outputs(y, np.array([1.0, np.inf, 3.0]), y)
    assert block["fit_sim_pct"] is None and block["rmse_nm"] is None
    assert block["fit_1step_pct"] == 100.0
    assert set(block) == {"fit_sim_pct", "fit_1step_pct", "rmse_nm", "max_abs_err_nm",
                          "pearson_r", "samples"}


def test_metric_input_errors():
    with pytest.raises(IdentError, match=r"y_hat: got 2 samples; expected 3"):
        fit_pct([1, 2, 3], [1, 2])
    with pytest.raises(IdentError, match=r"y: constant"):
        fit_pct([1, 1, 1], [1, 2, 3])


def test_inputs_beyond_the_training_range_are_counted_and_named():
    """An ARX fitted on speeds 0-10 m/s and pedals 0-50 %: a dataset that reaches 12 m/s has
    its samples above 10.05 m/s (the range plus half a percent of its span) counted, after the
    initial conditions, and the speed named with its own and the training range; one at 10.04 m/s
    is within (a logger's rounding); a model without ranges says nothing."""
    from evtorque.ident import ArxModel, IdentData
    from evtorque.ident.metrics import beyond_text, evaluate_model, training_range_figures

    rng = np.random.default_rng(0)
    n = 600
    t = np.arange(n) * 0.1
    pedal = 25.0 + 25.0 * np.sin(t / 3.0)
    speed = 5.0 + 5.0 * np.sin(t / 7.0)
    u = np.column_stack([pedal, speed])
    y = 2.0 * pedal - 3.0 * speed + rng.normal(0.0, 0.1, n)
    names = ("pedal_pct", "vx_mps")
    model = ArxModel(na=1, nb=1).fit(IdentData(u, y, "train", input_names=names))
    w = model.window_
    fast = np.column_stack([pedal, np.linspace(0.0, 12.0, n)])
    data = IdentData(fast, y, "fast", input_names=names)
    lo, hi = model.data_ranges_["vx_mps"]
    expected = int(np.sum(fast[w:, 1] > hi + 0.005 * (hi - lo)))
    figures = training_range_figures(model, [data])
    assert figures["samples_beyond_training"] == expected > 50
    assert list(figures["beyond_training"]) == ["vx_mps"]
    assert figures["beyond_training"]["vx_mps"]["data"] == [fast[w:, 1].min(), 12.0]
    assert figures["beyond_training"]["vx_mps"]["trained"] == [lo, hi]
    assert beyond_text("vx_mps", figures["beyond_training"]["vx_mps"]) == f"vx_mps up to 12 (trained {lo:.4g} to {hi:.4g})"
    assert evaluate_model(model, [data])[0]["samples_beyond_training"] == expected
    rounding = np.column_stack([pedal, np.minimum(np.linspace(0.0, 12.0, n), hi + 0.004 * (hi - lo))])
    assert training_range_figures(model, [IdentData(rounding, y, "r", input_names=names)]) == {
        "samples_beyond_training": 0, "beyond_training": {}}
    model.data_ranges_ = None
    assert training_range_figures(model, [data]) == {"samples_beyond_training": None, "beyond_training": None}
