"""IdentData and Orders reject bad input with one clear message."""

import numpy as np
import pytest

from evtorque.ident.data import IdentData
from evtorque.ident.errors import IdentError
from evtorque.ident.models import ArxModel, NarxModel
from evtorque.ident.regressors import Orders


def test_length_mismatch_names_both_lengths():
    with pytest.raises(IdentError, match=r"u has 10 samples but y has 9"):
        IdentData(np.zeros((10, 3)), np.zeros(9), "x")


def test_nan_reports_channel_and_first_time():
    u = np.zeros((50, 3))
    u[31, 1] = np.nan
    u[40, 1] = np.nan
    with pytest.raises(IdentError, match=r"omega_radps of dataset 'lap': 2 values are NaN.*"
                                         r"first at sample 31, t_s=3.1"):
        IdentData(u, np.zeros(50), "lap")


def test_nan_in_output():
    y = np.zeros(20)
    y[5] = np.inf
    with pytest.raises(IdentError, match=r"torque_nm of dataset 'x': 1 values"):
        IdentData(np.zeros((20, 3)), y, "x")


def test_wrong_shapes_and_names():
    with pytest.raises(IdentError,
                       match=r"u of dataset 'x'.*shape \(10,\).*\(n_samples, n_inputs\)"):
        IdentData(np.zeros(10), np.zeros(10), "x")
    with pytest.raises(IdentError, match=r"input_names.*2 names.*3 input columns"):
        IdentData(np.zeros((10, 3)), np.zeros(10), "x", input_names=("a", "b"))
    with pytest.raises(IdentError, match=r"sample_time_s.*positive"):
        IdentData(np.zeros((10, 3)), np.zeros(10), "x", sample_time_s=0.0)


def test_an_input_twice_or_the_output_among_the_inputs():
    """Issue 27: a model given its own output as an input fits 100 % and its FMU names two variables alike."""
    with pytest.raises(IdentError, match=r"input_names of dataset 'x': .* hold 'a' twice"):
        IdentData(np.zeros((10, 3)), np.zeros(10), "x", input_names=("a", "b", "a"))
    with pytest.raises(IdentError, match=r"hold the output 'torque_nm'; expected each input once and the output"):
        IdentData(np.zeros((10, 3)), np.zeros(10), "x", input_names=("pedal_pct", "torque_nm", "vx_mps"))


def test_data_is_read_only_copy():
    u = np.ones((5, 3))
    d = IdentData(u, np.arange(5.0), "x")
    u[0, 0] = 7.0  # the caller's array stays writable and the container keeps its own copy
    assert d.u[0, 0] == 1.0
    with pytest.raises(ValueError):
        d.u[0, 0] = 2.0


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"na": 0, "nb": 1, "nk": 0}, r"na: got 0; expected an integer >= 1"),
        ({"na": 1, "nb": 0, "nk": 0}, r"nb: got \[0, 0\]; expected integers >= 1"),
        ({"na": 1, "nb": [1, -1], "nk": 0}, r"nb: got \[1, -1\]"),
        ({"na": 1, "nb": 1, "nk": -1}, r"nk: got \[-1, -1\]; expected integers >= 0"),
        ({"na": 1, "nb": [1, 1, 1], "nk": 0}, r"nb: got 3 orders.*one per input \(2\)"),
        ({"na": 1.5, "nb": 1, "nk": 0}, r"na: got 1.5; expected integers"),
        ({"na": [1, 2], "nb": 1, "nk": 0}, r"na: got \[1, 2\]; expected one integer"),
    ],
)
def test_bad_orders(kwargs, message):
    with pytest.raises(IdentError, match=message):
        Orders.from_spec(n_inputs=2, **kwargs)


def test_orders_window():
    o = Orders.from_spec(2, [3, 1], [2, 0], 2)
    # u1 reaches back to t-2-3+1 = t-4; y to t-2; u2 only u2(t)
    assert o.window == 4
    assert o.n_regressors == 2 + 4


def test_bad_orders_in_fit(arx_data):
    with pytest.raises(IdentError, match=r"na: got 0"):
        ArxModel(na=0, nb=1, nk=1).fit(arx_data)
    with pytest.raises(IdentError, match=r"nb: got \[0, 0\]"):
        NarxModel(na=1, nb=0, nk=1).fit(arx_data)


def test_dataset_shorter_than_window():
    d = IdentData(np.random.default_rng(0).normal(size=(4, 2)), np.arange(4.0), "short",
                  input_names=("a", "b"), output_name="y")
    with pytest.raises(IdentError, match=r"dataset 'short': 4 samples; expected more than the "
                                         r"regressor window of 4 samples"):
        ArxModel(na=2, nb=3, nk=2).fit(d)


def test_constant_channel_is_rejected():
    rng = np.random.default_rng(0)
    u = np.stack([rng.normal(size=100), np.full(100, 3.0)], axis=1)
    d = IdentData(u, rng.normal(size=100), "c", input_names=("a", "b"), output_name="y")
    with pytest.raises(IdentError, match=r"b: constant \(3\) over the training data"):
        ArxModel(na=1, nb=1, nk=1).fit(d)


def test_datasets_with_other_channels_or_sample_time(arx_data):
    other = IdentData(arx_data.u, arx_data.y, "other", input_names=("u1", "u3"), output_name="y")
    with pytest.raises(IdentError, match=r"dataset 'other' has channels \['u1', 'u3'\]"):
        ArxModel(na=1, nb=1, nk=1).fit([arx_data, other])
    slow = IdentData(arx_data.u, arx_data.y, "slow", input_names=("u1", "u2"), output_name="y",
                     sample_time_s=1.0)
    with pytest.raises(IdentError, match=r"dataset 'slow' has sample_time_s=1"):
        ArxModel(na=1, nb=1, nk=1).fit([arx_data, slow])
    with pytest.raises(IdentError, match=r"datasets: got no datasets"):
        ArxModel().fit([])
