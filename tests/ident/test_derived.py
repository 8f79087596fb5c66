"""The derived full-pedal moment (ident.derived): hand calculations, a model that computes it,
its file, and train's choice of inputs."""

import json

import numpy as np
import pytest

from ident import ArxModel, IdentData, NarxModel
from ident.derived import FULL_PEDAL, FullPedalMoment, derived_spec
from ident.errors import IdentError
from ident.persist import load_model, save_model
from pipeline.errors import InputError
from pipeline.jobs.identify import train
from vehicle import load_vehicle_params

# leaf_2011: 280 Nm, 80 kW, 10,390 rpm, limiter 41.667 m/s with 120 Nm per m/s
LEAF = FullPedalMoment.from_vehicle(load_vehicle_params("leaf_2011"))


def test_the_full_pedal_moment_by_hand():
    assert LEAF.omega_max_radps == pytest.approx(10390 * np.pi / 30)
    omega = np.array([0.0, 100.0, 80000 / 280, 500.0, 1000.0, 1000.0, 1000.0, 1100.0, -500.0])
    vx = np.array([0.0, 4.0, 11.0, 19.0, 38.0, 41.0, 41.5, 42.0, 5.0])
    expected = [280.0, 280.0, 280.0, 160.0, 80.0,
                min(80.0, 120 * (41.667 - 41.0)),  # the limiter's cap: 80.04 Nm, the power limit still lower
                120 * (41.667 - 41.5),             # 20.04 Nm: the cap
                0.0,                               # above the motor's top speed (and the limiter)
                160.0]                             # backwards: the envelope of |omega|
    np.testing.assert_allclose(LEAF.values(omega, vx), expected, rtol=0, atol=1e-9)


def test_bad_derived_specifications_are_refused():
    with pytest.raises(IdentError, match="unknown derived input 'boost'"):
        derived_spec({"boost": {}})
    with pytest.raises(IdentError, match="power_max_w=-1.0; expected a number > 0"):
        derived_spec({FULL_PEDAL: {**LEAF.as_dict(), "power_max_w": -1.0}})
    with pytest.raises(IdentError, match="expected the keys"):
        derived_spec({FULL_PEDAL: {"torque_peak_nm": 280.0}})
    with pytest.raises(IdentError, match="no motor_torque_peak_nm"):
        FullPedalMoment.from_vehicle({"motor_power_max_w": 1.0})


def _torque_data(seed, n=4000):
    """Torque linear in the pedal and the full-pedal moment, through a lag, at speeds that cross
    the bend of peak moment and power (11 m/s) and the limiter's cut (above 40 m/s): a linear
    model with the derived input is exact, one without it is not."""
    rng = np.random.default_rng(seed)
    pedal = np.clip(50 + np.cumsum(rng.normal(0, 3, n)), 0, 100)
    vx = 3 + 39 * (0.5 - 0.5 * np.cos(np.linspace(0, 6 * np.pi, n) + seed))
    omega = vx * 25.9
    target = 0.5 * pedal + 0.4 * LEAF.values(omega, vx)
    y = np.zeros(n)
    for t in range(1, n):
        y[t] = 0.7 * y[t - 1] + 0.3 * target[t]
    return IdentData(np.column_stack([pedal, omega, vx]), y, f"d{seed}", sample_time_s=0.1)


def test_a_model_computes_its_derived_input_and_keeps_it_in_its_file(tmp_path):
    train_data, other = _torque_data(0), _torque_data(1)
    derived = {FULL_PEDAL: LEAF.as_dict()}
    plain = ArxModel(na=1, nb=2, nk=0).fit(train_data)
    with_it = ArxModel(na=1, nb=[2, 2, 2, 2], nk=0, derived=derived).fit(train_data)
    assert with_it.feature_names_ == ("pedal_pct", "omega_radps", "vx_mps", FULL_PEDAL)
    assert with_it.input_names_ == ("pedal_pct", "omega_radps", "vx_mps")  # what the data hold
    assert with_it.structure()["derived_inputs"] == derived
    err = lambda m: np.abs(m.simulate(other) - other.y).max()  # noqa: E731
    assert err(with_it) < 1e-6 < 1.0 < err(plain)
    save_model(with_it, tmp_path / "m", {})
    back = load_model(tmp_path / "m")
    assert back.derived == derived
    np.testing.assert_array_equal(back.simulate(other), with_it.simulate(other))
    narx = NarxModel(na=1, nb=[2, 2, 2, 2], nk=0, units=2, one_step_iters=5, horizons=(), derived=derived)
    assert narx.fit(train_data).get_params()["derived"] == derived
    no_speed = IdentData(train_data.u[:, :2], train_data.y, "two", input_names=("pedal_pct", "omega_radps"))
    with pytest.raises(IdentError, match=r"need the channels \['omega_radps', 'vx_mps'\]"):
        ArxModel(na=1, nb=1, nk=0, derived=derived).fit(no_speed)


QUICK = dict(na=1, nk=0, units=3, one_step_iters=20, horizons=(20,), free_run_iters=3, restarts=1, figures=False)


def test_train_takes_the_car_from_the_data_or_says_why_not(tmp_path):
    from tests.ident.test_identify_files import write_dataset

    a, b = _torque_data(2), _torque_data(3)
    meta = {"vehicle": json.dumps({"motor_torque_peak_nm": 280.0, "motor_power_max_w": 80000.0,
                                   "motor_speed_max_rpm": 10390.0, "vcu_speed_limiter_mps": 41.667,
                                   "vcu_limiter_gain_nm_per_mps": 120.0})}
    car = write_dataset(tmp_path / "car.parquet", a, "lap", metadata=meta)
    logger = write_dataset(tmp_path / "logger.parquet", b, "logger")
    doc = train([car], [], tmp_path / "m1", **QUICK)
    assert doc["structure"]["narx"]["derived_inputs"] == {FULL_PEDAL: LEAF.as_dict()}
    assert doc["structure"]["narx"]["nb"] == [8, 3, 3, 3] and doc["inputs_note"] is None
    # data of no known car: the paper's three inputs, and the summary says why
    doc = train([logger], [], tmp_path / "m2", **QUICK)
    assert doc["structure"]["narx"]["inputs"] == ["pedal_pct", "omega_radps", "vx_mps"]
    assert doc["structure"]["narx"]["derived_inputs"] is None
    assert doc["inputs_note"].startswith(f"{FULL_PEDAL} left out: {logger}: metadata vehicle: missing")
    # asked for by name: refused, naming the file and the field; nothing written
    with pytest.raises(InputError, match=r"logger.parquet: metadata vehicle: missing"):
        train([car, logger], [], tmp_path / "m3", inputs=["pedal_pct", "omega_radps", "vx_mps", FULL_PEDAL], **QUICK)
    with pytest.raises(InputError, match="option tyre_limit: got 'yes'; expected true or false"):
        train([car], [], tmp_path / "m3", tyre_limit="yes", **QUICK)
    with pytest.raises(InputError, match="after the measured columns"):
        train([car], [], tmp_path / "m3", inputs=[FULL_PEDAL, "pedal_pct", "omega_radps", "vx_mps"], **QUICK)
    with pytest.raises(InputError, match="computed from omega_radps and vx_mps"):
        train([car], [], tmp_path / "m3", inputs=["pedal_pct", "vx_mps", FULL_PEDAL], **QUICK)
    assert not (tmp_path / "m3").exists()
    # a slow lap (never above 11 m/s): the full-pedal moment stays at the peak moment, left out
    slow = _torque_data(4)
    slow = IdentData(np.column_stack([slow.u[:, 0], slow.u[:, 1] / 4, slow.u[:, 2] / 4]), slow.y, "slow")
    doc = train([write_dataset(tmp_path / "slow.parquet", slow, "slow", metadata=meta)], [], tmp_path / "m4", **QUICK)
    assert doc["inputs_note"] == (f"{FULL_PEDAL} left out: {FULL_PEDAL}: constant (280 Nm) over the training data "
                                  "(they never reach the motor's power limit or the top-speed limiter); expected a "
                                  "channel that varies")


# ---- the tyres' limit -------------------------------------------------------------------------
def _slippery_data(seed, n=4000, mu_levels=(1.0, 0.25)):
    """The default torque data with a friction channel stepping between levels, the torque cut
    at +- k mu (k = 120 Nm: the cut binds at mu = 0.25 wherever the request passes 30 Nm)."""
    base = _torque_data(seed, n)
    mu = np.repeat(np.array(mu_levels * (n // (500 * len(mu_levels)) + 1)), 500)[:n]
    y = np.clip(base.y, -120.0 * mu, 120.0 * mu)
    return IdentData(np.column_stack([base.u, mu]), y, f"s{seed}", input_names=(*base.input_names, "road_friction"),
                     sample_time_s=0.1)


def test_the_tyre_limit_by_hand_and_in_the_recursion(tmp_path):
    from ident import network
    from ident.derived import TYRE_LIMIT, TyreLimit
    from ident.network import NetParams
    from tests.ident.test_export import _run_c

    # leaf_2011: 0.95 x 1.0 x 1521 kg x g x 0.58 / (1 - k_j) x 0.3 m / (8.19 x 0.97) ~ 338 N.m per unit
    p = load_vehicle_params("leaf_2011")
    k_j = p.driven_inertia_kg_m2 / p.wheel_radius_m ** 2 / p.mass_equivalent_kg
    by_hand = (p.vcu_tcs_friction_use * p.tyre_friction_coef * p.mass_kg * 9.80665 * p.front_axle_share
               / (1 - k_j) * p.wheel_radius_m / (p.gear_ratio * p.gear_efficiency))
    assert TyreLimit.from_vehicle(p).nm_per_friction == pytest.approx(by_hand, rel=1e-12)
    assert 330.0 < by_hand < 345.0
    # the compiled free run holds every output within its bounds before feeding it back
    rng = np.random.default_rng(5)
    net = NetParams(0.0, np.array([0.9, 0.0, 0.0, 1.0]), np.zeros((4, 0)), np.zeros(0), np.zeros(0))
    xu = rng.normal(size=(200, 2))
    lo, hi = np.full(200, -1.0), np.full(200, 1.5)
    sim = network.free_run(net, xu, np.array([0.0, 0.0]), (lo, hi))
    hist, ref = [0.0, 0.0], []
    for u in xu:
        y = min(max(0.9 * hist[0] + u[1], -1.0), 1.5)
        ref.append(y)
        hist = [y, hist[0]]
    np.testing.assert_allclose(sim, ref, rtol=0, atol=1e-12)
    # a NARX with the limit, trained on dry + slippery stretches: held at +- k mu, the C the same
    limit = {TYRE_LIMIT: {"nm_per_friction": 120.0}}
    model = NarxModel(na=1, nb=[2, 2, 2, 0], nk=0, units=3, one_step_iters=30, horizons=(20,), free_run_iters=5,
                      output_limit=limit).fit(_slippery_data(0), _slippery_data(1))
    test = _slippery_data(2, mu_levels=(1.0, 0.1))  # a friction it never saw
    sim = model.simulate(test)
    w = model.window_
    assert np.all(np.abs(sim[w:]) <= 120.0 * test.u[w:, 3] + 1e-9)
    assert model.structure()["output_limit"] == limit and model.get_params()["output_limit"] == limit
    save_model(model, tmp_path / "m", {})
    np.testing.assert_array_equal(load_model(tmp_path / "m").simulate(test), sim)
    c_out = _run_c(model, test, tmp_path, "evt_tyre")
    assert np.max(np.abs(c_out - sim)) < 1e-9
    with pytest.raises(IdentError, match="output limit needs the channel road_friction"):
        NarxModel(na=1, nb=1, nk=0, units=2, one_step_iters=2, horizons=(), output_limit=limit).fit(_torque_data(0))
    with pytest.raises(IdentError, match="nm_per_friction=-1; expected a number > 0"):
        NarxModel(na=1, nb=1, nk=0, units=2, output_limit={TYRE_LIMIT: {"nm_per_friction": -1}}).get_params()
