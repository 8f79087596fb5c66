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
