"""Systems with known answers for the identification tests."""

import numpy as np
import pytest

from evtorque.ident.data import IdentData


def steps_input(n_samples, seed, amplitudes):
    """Piecewise-constant random inputs, shape (n_samples, n_inputs): they excite every lag."""
    rng = np.random.default_rng(seed)
    u = np.zeros((n_samples, len(amplitudes)))
    for j, amp in enumerate(amplitudes):
        t = 0
        while t < n_samples:
            hold = int(rng.integers(3, 40))
            u[t : t + hold, j] = rng.uniform(-amp, amp)
            t += hold
    return u


def narx_system(u):
    """A known NARX system: y(t) = linear part + two sigmoid units of y(t-1), u(t-1), u(t-2).

    Lag structure na=2, nb=2, nk=1 for both inputs.
    """
    sig = lambda z: 1.0 / (1.0 + np.exp(-z))  # noqa: E731
    y = np.zeros(u.shape[0])
    for t in range(2, u.shape[0]):
        z1 = 1.5 * u[t - 1, 0] - 2.0 * u[t - 1, 1] + 0.3 * y[t - 1]
        z2 = -1.0 * u[t - 2, 0] + 1.0 * u[t - 1, 1] - 0.5
        y[t] = (0.5 * y[t - 1] - 0.2 * y[t - 2] + 0.4 * u[t - 1, 0] + 0.3 * u[t - 2, 1] + 1.0
                + 2.0 * sig(z1) - 1.5 * sig(z2))
    return y


def arx_system(u):
    """y(t) = 1.2 y(t-1) - 0.5 y(t-2) + 0.8 u1(t-1) + 0.3 u1(t-2) - 0.4 u2(t-2) + 2.0"""
    y = np.zeros(u.shape[0])
    for t in range(2, u.shape[0]):
        y[t] = (1.2 * y[t - 1] - 0.5 * y[t - 2] + 0.8 * u[t - 1, 0] + 0.3 * u[t - 2, 0]
                - 0.4 * u[t - 2, 1] + 2.0)
    return y


def make_narx_data(n_samples, seed, name):
    u = steps_input(n_samples, seed, (3.0, 1.0))
    return IdentData(u, narx_system(u), name, input_names=("u1", "u2"), output_name="y")


@pytest.fixture(scope="session")
def narx_data():
    """(training, validation) data of the known NARX system."""
    return make_narx_data(3000, 1, "narx-train"), make_narx_data(1500, 2, "narx-val")


@pytest.fixture(scope="session")
def arx_data():
    u = steps_input(800, 3, (2.0, 1.0))
    return IdentData(u, arx_system(u), "arx", input_names=("u1", "u2"), output_name="y")


@pytest.fixture(scope="session")
def torque_like_data():
    """Three inputs named like the dataset columns, an output in Nm, with a nonlinearity."""
    def make(seed, name, n):
        rng = np.random.default_rng(seed)
        u = steps_input(n, seed, (1.0, 1.0, 1.0))
        pedal = 50.0 + 50.0 * u[:, 0]
        omega = 400.0 + 350.0 * u[:, 1]
        vx = omega / 9.7 * 0.3 + 0.5 * rng.standard_normal(n)
        demand = pedal / 100.0 * np.minimum(280.0, 80000.0 / np.maximum(omega, 1.0))
        y = np.zeros(n)
        for t in range(1, n):
            y[t] = 0.6 * y[t - 1] + 0.4 * demand[t]
        return IdentData(np.stack([pedal, omega, vx], axis=1), y, name)
    return make(11, "lap", 2500), make(12, "artemis-motorway130", 1200)


@pytest.fixture(scope="session")
def small_narx(narx_data):
    """A quickly trained small NARX model of the known system (per-input orders)."""
    from evtorque.ident.models import NarxModel

    train, val = narx_data
    model = NarxModel(na=2, nb=(2, 1), nk=(1, 0), units=3, one_step_iters=60, horizons=(20,),
                      free_run_iters=10)
    return model.fit(train, val)
