"""Linear ARX: least squares recovers a known linear system exactly."""

import numpy as np
import pytest

from evtorque.ident.errors import NotFittedError
from evtorque.ident.models import ArxModel


def test_arx_recovers_exact_coefficients(arx_data):
    """arx_data: y(t) = 1.2 y(t-1) - 0.5 y(t-2) + 0.8 u1(t-1) + 0.3 u1(t-2) - 0.4 u2(t-2) + 2,
    i.e. A = [1, -1.2, 0.5], B1 = [0.8, 0.3], B2 = [0, -0.4] with nk = 1, offset 2."""
    model = ArxModel(na=2, nb=2, nk=1).fit(arx_data)
    np.testing.assert_allclose(model.a_, [1.0, -1.2, 0.5], atol=1e-9)
    np.testing.assert_allclose(model.b_[0], [0.8, 0.3], atol=1e-9)
    np.testing.assert_allclose(model.b_[1], [0.0, -0.4], atol=1e-9)
    assert model.offset_ == pytest.approx(2.0, abs=1e-8)


def test_arx_free_run_is_the_recursion(arx_data):
    """simulate() of the exact model reproduces the noise-free system from its initial state."""
    model = ArxModel(na=2, nb=2, nk=1).fit(arx_data)
    sim = model.simulate(arx_data)
    np.testing.assert_allclose(sim, arx_data.y, atol=1e-7)
    np.testing.assert_allclose(model.predict(arx_data, k=5), arx_data.y, atol=1e-7)


def test_arx_one_step_prediction_by_hand(arx_data):
    """A deliberately wrong model (orders 1): its one-step prediction is its recursion on
    measured outputs, computed here from the physical polynomials."""
    model = ArxModel(na=1, nb=1, nk=1).fit(arx_data)
    y, u = arx_data.y, arx_data.u
    by_hand = (-model.a_[1] * y[:-1] + model.b_[0][0] * u[:-1, 0] + model.b_[1][0] * u[:-1, 1]
               + model.offset_)
    np.testing.assert_allclose(model.predict(arx_data)[1:], by_hand, atol=1e-9)
    sim = model.simulate(arx_data)
    manual = [y[0]]
    for t in range(1, len(y)):
        manual.append(-model.a_[1] * manual[-1] + model.b_[0][0] * u[t - 1, 0]
                      + model.b_[1][0] * u[t - 1, 1] + model.offset_)
    np.testing.assert_allclose(sim, manual, atol=1e-9)


def test_unfitted_model_raises_one_clear_error(arx_data):
    with pytest.raises(NotFittedError, match=r"ArxModel is not fitted; call fit"):
        ArxModel().simulate(arx_data)
    with pytest.raises(NotFittedError, match=r"before predict"):
        ArxModel().predict(arx_data)


def test_other_channels_at_simulation(arx_data):
    from evtorque.ident.data import IdentData
    from evtorque.ident.errors import IdentError

    model = ArxModel(na=1, nb=1, nk=1).fit(arx_data)
    other = IdentData(arx_data.u, arx_data.y, "o", input_names=("a", "b"), output_name="y")
    with pytest.raises(IdentError, match=r"channels \['a', 'b'\] -> y; expected \['u1', 'u2'\]"):
        model.simulate(other)
    with pytest.raises(IdentError, match=r"k: got 0"):
        model.predict(arx_data, k=0)
