"""The derived full-pedal moment (ident.derived): hand calculations, a model that computes it,
its file, and train's choice of inputs."""

import copy
import dataclasses
import json

import numpy as np
import pytest

from evtorque.ident import ArxModel, IdentData, NarxModel
from evtorque.ident.derived import FULL_PEDAL, FullPedalMoment, derived_spec
from evtorque.ident.errors import IdentError
from evtorque.ident.persist import load_model, save_model
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.identify import train
from evtorque.vehicle import load_vehicle_params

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
def _synthetic_tyres():
    """Tyres whose limit reads 120 mu / (1 + 0.3 mu) + 20 a driving, -120 mu / (1 - 0.3 mu) + 20 a
    regenerating (unit wheel and gear, no resistances, the spin-up mass the rotating mass)."""
    from evtorque.ident.derived import TyreLimit

    return TyreLimit(friction_use=1.0, static_load_n=120.0, transfer_ratio=0.3, driven_inertia_kg=20.0,
                     rotating_mass_kg=20.0, rolling_force_n=0.0, aero_n_per_mps2=0.0, wheel_radius_m=1.0,
                     gear_ratio=1.0, gear_efficiency=1.0)


def _slippery_bounds(data):
    mu, vx = data.u[:, 3], data.u[:, 2]
    return (120.0 * np.array([-1, 1])[:, None] * mu / (1 - np.array([1, -1])[:, None] * 0.3 * mu)
            + 20.0 * np.r_[0.0, np.diff(vx) / 0.1])


def _slippery_data(seed, n=4000, mu_levels=(1.0, 0.25)):
    """The default torque data with a friction channel stepping between levels, the torque cut
    at the synthetic tyres' limit (at mu = 0.25 it binds wherever the request passes about 28 Nm
    driving, 32 Nm regenerating)."""
    base = _torque_data(seed, n)
    mu = np.repeat(np.array(mu_levels * (n // (500 * len(mu_levels)) + 1)), 500)[:n]
    data = IdentData(np.column_stack([base.u, mu]), base.y, f"s{seed}", input_names=(*base.input_names, "road_friction"),
                     sample_time_s=0.1)
    lo, hi = _slippery_bounds(data)
    return dataclasses.replace(data, y=np.clip(base.y, lo, hi))


def test_the_tyre_limit_by_hand_and_in_the_recursion(tmp_path):
    from evtorque.ident import network
    from evtorque.ident.derived import TYRE_LIMIT, TyreLimit
    from evtorque.ident.network import NetParams
    from tests.ident.test_export import _run_c

    # leaf_2011 on a wet road (mu 0.7), launching at 3.236 m/s² through 9.2 m/s (the wet lap's
    # traction control held 209.0-209.2 Nm there): the driven front axle's load with the transfer
    p = load_vehicle_params("leaf_2011")
    tyres = TyreLimit.from_vehicle(p)
    g, mu, a, v = 9.80665, 0.7, 3.236, 9.2
    u = p.vcu_tcs_friction_use * p.tyre_friction_coef
    j = p.driven_inertia_kg_m2 / p.wheel_radius_m ** 2           # 42.2 kg
    rot = p.mass_equivalent_kg - p.mass_kg                          # 61.2 kg
    resist = p.mass_kg * g * p.rolling_resist_coef + 0.5 * p.air_density_kg_per_m3 * p.drag_coef * p.frontal_area_m2 * v ** 2
    h_l = p.cg_height_m / p.wheelbase_m
    fz = (p.mass_kg * g * p.front_axle_share - h_l * ((j - rot) * a - resist)) / (1 + h_l * u * mu)  # 7,656 N
    by_hand = (u * mu * fz + j * a) * p.wheel_radius_m / (p.gear_ratio * p.gear_efficiency)
    lo, hi = tyres.bounds(np.array([mu]), np.array([v]), np.array([a]))
    assert hi[0] == pytest.approx(by_hand, rel=1e-12) and 208.9 < by_hand < 209.4
    static = u * mu * p.mass_kg * g * p.front_axle_share * p.wheel_radius_m / (p.gear_ratio * p.gear_efficiency)
    assert by_hand < 0.92 * static  # the launch's load transfer takes more than its spin-up adds (230 Nm static)
    # regenerating at -1 m/s² the load moves onto the front axle, the losses the other way
    lo, _ = tyres.bounds(np.array([mu]), np.array([v]), np.array([-1.0]))
    fz_regen = (p.mass_kg * g * p.front_axle_share - h_l * ((j - rot) * -1.0 - resist)) / (1 - h_l * u * mu)
    assert lo[0] == pytest.approx((-u * mu * fz_regen - j) * p.wheel_radius_m * p.gear_efficiency / p.gear_ratio, rel=1e-12)
    # a rear-driven car gains load on its driven axle as it launches: the limit rises with a
    rear = TyreLimit.from_vehicle(load_vehicle_params("compact_150kw"))
    assert rear.transfer_ratio < 0 < tyres.transfer_ratio
    assert np.diff(rear.bounds(np.full(2, 0.5), np.zeros(2), np.array([0.0, 2.0]))[1])[0] > 3.0
    # the acceleration is the backward difference of the speed
    lo2, hi2 = tyres.bounds_of(np.array([0.7, 0.7]), np.array([v - a * 0.1, v]), 0.1)
    assert hi2[0] == pytest.approx(by_hand, rel=1e-9)
    # the compiled free run holds every output within its bounds and feeds back the uncut one
    # (the cut acts after the network, as traction control after the VCU)
    rng = np.random.default_rng(5)
    net = NetParams(0.0, np.array([0.9, 0.0, 0.0, 1.0]), np.zeros((4, 0)), np.zeros(0), np.zeros(0))
    xu = rng.normal(size=(200, 2))
    lo, hi = np.full(200, -1.0), np.full(200, 1.5)
    sim = network.free_run(net, xu, np.array([0.0, 0.0]), (lo, hi))
    hist, ref = [0.0, 0.0], []
    for u in xu:
        y = 0.9 * hist[0] + u[1]
        ref.append(min(max(y, -1.0), 1.5))
        hist = [y, hist[0]]
    np.testing.assert_allclose(sim, ref, rtol=0, atol=1e-12)
    assert np.mean((sim == 1.5) | (sim == -1.0)) > 0.2
    # k-step prediction the same way: its last step cut, the steps before it fed on uncut
    y_meas = rng.normal(size=202)
    pred = network.k_step(net, xu, y_meas, 3, (lo, hi))
    # y(t) = 0.9 y(t-1) + xu[t-2, 1] (window 2), three times from the measured y(t-3)
    uncut = [0.9 * (0.9 * (0.9 * y_meas[t - 3] + xu[t - 4, 1]) + xu[t - 3, 1]) + xu[t - 2, 1] for t in range(4, 202)]
    np.testing.assert_allclose(pred[2:], np.clip(uncut, -1.0, 1.5), rtol=0, atol=1e-12)
    assert np.any(np.abs(np.array(uncut)) > 1.6)
    # a NARX with the limit, trained on dry + slippery stretches: held at the limit, the C the same
    limit = {TYRE_LIMIT: _synthetic_tyres().as_dict()}
    model = NarxModel(na=1, nb=[2, 2, 2, 0], nk=0, units=3, one_step_iters=30, horizons=(20,), free_run_iters=5,
                      output_limit=limit).fit(_slippery_data(0), _slippery_data(1))
    test = _slippery_data(2, mu_levels=(1.0, 0.1))  # a friction it never saw
    sim = model.simulate(test)
    w = model.window_
    lo, hi = (b[w:] for b in _slippery_bounds(test))
    assert np.all(sim[w:] <= hi + 1e-9) and np.all(sim[w:] >= lo - 1e-9)
    ice = test.u[w:, 3] == 0.1  # held at its driving bound much of the time there, which moves with a
    assert np.mean(np.isclose(sim[w:], hi)[ice]) > 0.3 and np.ptp(hi[ice]) > 2.0
    assert model.structure()["output_limit"] == limit and model.get_params()["output_limit"] == limit
    save_model(model, tmp_path / "m", {})
    np.testing.assert_array_equal(load_model(tmp_path / "m").simulate(test), sim)
    c_out = _run_c(model, test, tmp_path, "evt_tyre")
    assert np.max(np.abs(c_out - sim)) < 1e-9
    # the C feeds back the uncut output too: the same model with a strong output feedback
    strong = copy.deepcopy(model)
    strong.params_ = dataclasses.replace(model.params_, linear=np.r_[0.8, model.params_.linear[1:]])
    sim_strong = strong.simulate(test)
    assert np.max(np.abs(sim_strong - sim)) > 1.0
    assert np.max(np.abs(_run_c(strong, test, tmp_path / "strong", "evt_tyre") - sim_strong)) < 1e-9
    # a model file of before the limit read the acceleration (one constant) is refused: train it again
    with pytest.raises(IdentError, match="expected the keys .*train it again"):
        NarxModel(na=1, nb=1, nk=0, units=2, output_limit={TYRE_LIMIT: {"nm_per_friction": 120.0}}).get_params()
    with pytest.raises(IdentError, match="output limit needs the channels road_friction and vx_mps"):
        NarxModel(na=1, nb=1, nk=0, units=2, one_step_iters=2, horizons=(), output_limit=limit).fit(_torque_data(0))
    bad = dict(_synthetic_tyres().as_dict(), static_load_n=-1)
    with pytest.raises(IdentError, match="static_load_n=-1; expected a number > 0"):
        NarxModel(na=1, nb=1, nk=0, units=2, output_limit={TYRE_LIMIT: bad}).get_params()
    with pytest.raises(IdentError, match="transfer_ratio=0.9"):
        NarxModel(na=1, nb=1, nk=0, units=2,
                  output_limit={TYRE_LIMIT: dict(_synthetic_tyres().as_dict(), transfer_ratio=0.9)}).get_params()
    with pytest.raises(IdentError, match="expected the keys"):
        NarxModel(na=1, nb=1, nk=0, units=2, output_limit={TYRE_LIMIT: dict(bad, b=0.1)}).get_params()


@pytest.mark.parametrize("vehicle", ["leaf_2011", "compact_150kw"])
def test_the_tyre_limit_is_the_moment_traction_control_holds(vehicle):
    """Full pedal from standstill on level roads of each friction and up a 3 % climb on ice: the
    car's traction control holds the motor moment at the tyres' limit read from the friction,
    the speed and the acceleration of the sample before (within 0.3 %: the acceleration changes a
    little over a sample). The climb lowers it, through the acceleration alone."""
    from evtorque.ident.derived import TyreLimit
    from evtorque.vehicle import RouteProfile, simulate_pedal

    car = load_vehicle_params(vehicle)
    tyres = TyreLimit.from_vehicle(car)
    t = np.arange(0.0, 4.0, 0.1)
    held_mean = {}
    for mu, grade in ((0.1, 0.0), (0.25, 0.0), (0.5, 0.0), (0.7, 0.0), (0.1, 3.0)):
        route = RouteProfile(np.array([0.0, 1e5]), np.full(2, grade), np.array([0.0, grade * 1e3]), np.full(2, mu))
        out = simulate_pedal(t, np.full(t.size, 100.0), vehicle=car, route=route)
        _, hi = tyres.bounds_of(out["road_friction"], out["vx_mps"], 0.1)
        tcs = out["tcs_active"][1:] & out["tcs_active"][:-1]  # held over the sample before too
        assert tcs.sum() > 10, (vehicle, mu, grade)
        np.testing.assert_allclose(out["torque_nm"][1:][tcs], hi[tcs], rtol=0.003, err_msg=f"{vehicle} mu {mu} grade {grade}")
        held_mean[mu, grade] = out["torque_nm"][1:][tcs].mean()
    assert held_mean[0.1, 3.0] < held_mean[0.1, 0.0] - 0.2


def test_the_free_run_jacobian_with_an_output_limit_is_the_derivative():
    """Training's free-run Jacobian with the output held within bounds: zero rows where held, the
    uncut sensitivity carried on through the feedback (central differences of the recursion)."""
    import torch

    from evtorque.ident.training import _free_run, _Layout

    na, n_u, units, horizon, batch = 2, 3, 4, 30, 5
    lay = _Layout(na + n_u, units)
    gen = torch.Generator().manual_seed(3)
    theta = 0.6 * torch.randn(lay.n, generator=gen, dtype=torch.float64)
    theta[1] = 0.7  # a strong feedback of y(t-1)
    xu = torch.randn(batch, horizon, n_u, generator=gen, dtype=torch.float64)
    y0 = torch.randn(batch, na, generator=gen, dtype=torch.float64)
    ys_free, _ = _free_run(theta, lay, na, xu, y0, False)
    q_lo, q_hi = (float(torch.quantile(ys_free, q)) for q in (0.2, 0.7))  # held 50 % of the time
    lo, hi = (torch.full((horizon, batch), q, dtype=torch.float64) for q in (q_lo, q_hi))
    ys, jac = _free_run(theta, lay, na, xu, y0, True, bounds=(lo, hi))
    held = (ys_free < lo) | (ys_free > hi)
    assert 0.2 < held.double().mean() < 0.8
    torch.testing.assert_close(ys, ys_free.clamp(q_lo, q_hi), rtol=0, atol=1e-12)  # the uncut fed back
    assert torch.all(jac[held] == 0.0)
    eps = 1e-6
    fd = torch.empty_like(jac)
    for k in range(lay.n):
        step = torch.zeros(lay.n, dtype=torch.float64)
        step[k] = eps
        fd[..., k] = (_free_run(theta + step, lay, na, xu, y0, False, bounds=(lo, hi))[0]
                      - _free_run(theta - step, lay, na, xu, y0, False, bounds=(lo, hi))[0]) / (2 * eps)
    torch.testing.assert_close(jac, fd, rtol=1e-5, atol=1e-7)


def test_the_one_step_stage_leaves_out_rows_after_a_held_output():
    """Rows whose past outputs (na of them) include one held at the limit are left out of the
    one-step stage: the model feeds back its uncut output, which measured data do not have there."""
    from evtorque.ident.models import _after_held
    from evtorque.ident.regressors import Orders

    orders = Orders.from_spec(2, 1, 0, 1)  # na 2: window 2
    y = np.array([0.0, 0.5, 0.2, 1.0, 1.0, 0.3, 0.1, 0.2, 0.0, -0.99999, 0.4, 0.4])
    lo, hi = np.full(10, -1.0), np.full(10, 1.0)  # the bounds of samples 2..11
    rows = _after_held(y, (lo, hi), orders)  # rows of samples 2..11
    # held: samples 3, 4 (at hi) and 9 (within 0.1 % of the span of lo); rows 4, 5, 6 and 10, 11 follow
    np.testing.assert_array_equal(np.flatnonzero(rows) + 2, [4, 5, 6, 10, 11])


def test_torque_envelope_by_hand():
    """leaf_2011: 280 Nm up to 80 kW / 280 Nm = 285.7 rad/s, then 80 kW / omega (200 Nm at 400 rad/s);
    a free run counts as outside beyond the envelope and 2 % of the peak moment and 1 Nm (6.6 Nm)."""
    from evtorque.ident.derived import TorqueEnvelope

    env = TorqueEnvelope(280.0, 80_000.0)
    assert env.tolerance_nm == pytest.approx(6.6)
    np.testing.assert_allclose(env.limit_nm([0.0, 100.0, -400.0]), [280.0, 280.0, 200.0])
    inside = env.check([280.0, 205.0, -206.0], [100.0, 400.0, 400.0])  # 5 and 6 Nm beyond: within the tolerance
    assert inside == {"envelope_exceeded": False, "envelope_excess_max_nm": pytest.approx(6.0),
                      "samples_outside_envelope": 0}
    outside = env.check([1235.0, 210.0, -210.0, 100.0], [10.0, 400.0, 400.0, 400.0])  # regenerating too
    assert outside == {"envelope_exceeded": True, "envelope_excess_max_nm": pytest.approx(955.0),
                       "samples_outside_envelope": 3}
    diverged = env.check([100.0, np.nan], [10.0, 10.0])
    assert diverged == {"envelope_exceeded": True, "envelope_excess_max_nm": None, "samples_outside_envelope": 1}


def test_the_cars_own_moment_stays_within_its_envelope():
    """The car model holds torque_nm <= envelope(omega) row by row: measured data are never flagged."""
    from evtorque.ident.derived import TorqueEnvelope
    from evtorque.vehicle import load_vehicle_params, simulate_drive
    from evtorque.vehicle.synthetic import synthetic_route, synthetic_speed_trace

    car = load_vehicle_params("leaf_2011")
    t, v = synthetic_speed_trace(600.0, seed=2, accel_scale=2.0)  # brisk: the moment rides the envelope
    cols = simulate_drive(t, v, synthetic_route(20_000.0, seed=2), vehicle=car)
    env = TorqueEnvelope.from_vehicle(car)
    assert np.max(np.abs(cols["torque_nm"]) / env.limit_nm(cols["omega_radps"])) > 0.999
    figures = env.check(cols["torque_nm"], cols["omega_radps"])
    assert figures["samples_outside_envelope"] == 0 and figures["envelope_excess_max_nm"] <= 1e-9


def test_a_model_holds_its_output_within_the_envelope_and_still_reports_leaving_it(tmp_path):
    """hold_envelope: the simulated and predicted output is the network's own, cut at
    +-min(T_peak, P / |omega|) (the uncut output fed back, so the network's run does not change);
    the envelope figures are of the network's own output; the file and the C keep the hold."""
    from evtorque.ident.derived import TorqueEnvelope
    from evtorque.ident.metrics import evaluate_model
    from tests.ident.test_export import _run_c

    # an envelope well inside the data (up to 162 Nm; 100 Nm, bending at 200 rad/s to 18 Nm at
    # 1,088 rad/s), so that the hold acts often
    env = TorqueEnvelope(100.0, 20_000.0)
    test = _torque_data(1)
    models = {}
    for hold in (False, True):
        m = NarxModel(na=1, nb=2, nk=0, units=3, one_step_iters=20, horizons=(20,), free_run_iters=5,
                      hold_envelope=hold).fit(_torque_data(0))
        m.envelope_ = env
        models[hold] = m
    w = models[True].window_
    own = models[False].simulate(test)
    np.testing.assert_array_equal(models[True].simulate(test, envelope=False), own)  # the same weights, the same run
    held = models[True].simulate(test)
    limit = env.limit_nm(test.u[:, 1])
    np.testing.assert_allclose(held[w:], np.clip(own[w:], -limit[w:], limit[w:]), rtol=0, atol=1e-9)
    assert np.mean(np.abs(own[w:]) > limit[w:] + 1.0) > 0.2
    np.testing.assert_array_equal(held[:w], test.y[:w])
    pred = models[True].predict(test, k=3)
    np.testing.assert_allclose(pred[w:], np.clip(models[False].predict(test, k=3)[w:], -limit[w:], limit[w:]),
                               rtol=0, atol=1e-9)
    # the fit is of the held output, the envelope figures of the network's own
    figures, sims = evaluate_model(models[True], [test])
    np.testing.assert_array_equal(sims[0], held)
    assert figures["envelope_exceeded"] and figures["samples_outside_envelope"] > 0.2 * (test.n_samples - w)
    assert figures["fit_sim_pct"] != evaluate_model(models[False], [test])[0]["fit_sim_pct"]
    assert models[True].structure()["held_within_envelope"] == env.as_dict()
    assert models[False].structure()["held_within_envelope"] is None
    save_model(models[True], tmp_path / "m", {})
    back = load_model(tmp_path / "m")
    assert back.hold_envelope is True
    np.testing.assert_array_equal(back.simulate(test), held)
    assert np.max(np.abs(_run_c(models[True], test, tmp_path, "evt_env") - held)) < 1e-9
    no_omega = IdentData(np.column_stack([test.u[:, 0], test.u[:, 0], test.u[:, 2]]), test.y, "renamed",
                         input_names=("pedal_pct", "motor_speed", "vx_mps"), sample_time_s=0.1)
    with pytest.raises(IdentError, match="needs the channel omega_radps"):
        m = NarxModel(na=1, nb=2, nk=0, units=2, one_step_iters=2, horizons=(), hold_envelope=True).fit(no_omega)
        m.envelope_ = env
        m.simulate(no_omega)
    with pytest.raises(IdentError, match="hold_envelope: got 1; expected a bool"):
        NarxModel(hold_envelope=1).fit(test)
