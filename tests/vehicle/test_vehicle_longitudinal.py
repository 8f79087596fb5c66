"""The longitudinal model against hand calculations: steady grade, coast-down, top speed,
full-pedal acceleration, envelope bounds, tyre slip."""

import dataclasses
import math

import numpy as np
import pytest
from tests.vehicle.vehicle_hand_calc import (
    G,
    envelope_nm,
    equivalent_mass_kg,
    motor_torque_for_road_load,
    road_load_n,
    wheel_radius_m,
)

from evtorque import vehicle
from evtorque.vehicle import RouteProfile, simulate_drive, simulate_pedal, top_speed_mps

KMH = 1 / 3.6
PUBLISHED_LEAF_0_100_S = 11.9  # Nissan Europe, 2011 Leaf, 0-100 km/h (measured with a 75 kg driver)


def _constant_grade(grade_pct, length_m=50000.0):
    return RouteProfile(np.array([0.0, length_m]), np.full(2, grade_pct), np.array([0.0, length_m * grade_pct / 100]))


def _crossing_time(t, v, level):
    i = int(np.argmax(v >= level))
    assert v[i] >= level > v[i - 1]
    return t[i - 1] + (level - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1])


@pytest.mark.parametrize(("speed_kmh", "grade_pct"), [(60.0, 4.0), (100.0, 2.0), (30.0, 8.0), (120.0, 0.0)])
def test_steady_speed_on_a_grade_needs_the_road_load_torque(leaf, speed_kmh, grade_pct):
    t = np.arange(0.0, 60.0, 0.1)
    v = speed_kmh * KMH
    out = simulate_drive(t, np.full(t.size, v), _constant_grade(grade_pct), vehicle=leaf)
    last = slice(-100, None)
    assert np.all(np.abs(out["vx_mps"][last] - v) < 0.02)
    torque = out["torque_nm"][last].mean()
    assert torque == pytest.approx(motor_torque_for_road_load(leaf, v, grade_pct), rel=0.01)
    np.testing.assert_allclose(out["grade_pct"], grade_pct)


def test_coast_down_deceleration_is_the_road_load_over_equivalent_mass(leaf):
    t = np.arange(0.0, 150.0, 0.1)
    out = simulate_pedal(t, np.zeros(t.size), vehicle=leaf, initial_speed_mps=100 * KMH)
    assert np.all(out["torque_nm"] == 0.0)
    v = out["vx_mps"]
    a = np.gradient(v, t)
    moving = (v > 3.0) & (np.arange(t.size) > 0) & (np.arange(t.size) < t.size - 1)
    a_hand = -road_load_n(leaf, v, 0.0) / equivalent_mass_kg(leaf)
    np.testing.assert_allclose(a[moving], a_hand[moving], rtol=0.005)


def test_coast_down_time_matches_the_closed_form(leaf):
    # m dv/dt = -(k v^2 + F0)  =>  t(v) = m / sqrt(k F0) (atan(v0 c) - atan(v c)), c = sqrt(k / F0)
    k = 0.5 * leaf.air_density_kg_per_m3 * leaf.drag_coef * leaf.frontal_area_m2
    f0 = leaf.mass_kg * G * leaf.rolling_resist_coef
    m = equivalent_mass_kg(leaf)
    c = math.sqrt(k / f0)
    v0, v1 = 100 * KMH, 50 * KMH
    t_hand = m / math.sqrt(k * f0) * (math.atan(v0 * c) - math.atan(v1 * c))
    t = np.arange(0.0, 120.0, 0.1)
    out = simulate_pedal(t, np.zeros(t.size), vehicle=leaf, initial_speed_mps=v0)
    v = out["vx_mps"]
    i = int(np.argmax(v <= v1))
    t_sim = t[i - 1] + (v[i - 1] - v1) / (v[i - 1] - v[i]) * 0.1
    assert t_sim == pytest.approx(t_hand, rel=0.005)


def _full_pedal(p, duration_s=120.0, **kwargs):
    t = np.arange(0.0, duration_s, 0.1)
    return t, simulate_pedal(t, np.full(t.size, 100.0), vehicle=p, **kwargs)


def test_top_speed_on_a_flat_road_is_the_power_balance_solution(leaf):
    # the Leaf's limiter binds; a 20 kW version is limited by its power
    weak = dataclasses.replace(leaf, motor_power_max_w=20000.0)
    k = 0.5 * weak.air_density_kg_per_m3 * weak.drag_coef * weak.frontal_area_m2
    roots = np.roots([k, 0.0, weak.mass_kg * G * weak.rolling_resist_coef, -20000.0 * weak.gear_efficiency])
    v_hand = max(r.real for r in roots if abs(r.imag) < 1e-9)
    _, out = _full_pedal(weak, 400.0)
    assert out["vx_mps"][-1] == pytest.approx(v_hand, rel=0.01)
    assert out["vx_mps"][-1] == pytest.approx(top_speed_mps(weak), rel=0.01)
    _, out = _full_pedal(leaf, 120.0)
    assert out["vx_mps"][-1] == pytest.approx(top_speed_mps(leaf), rel=0.01)
    assert out["vx_mps"].max() <= leaf.vcu_speed_limiter_mps


def _integrated_0_100_s(p, dt=1e-3):
    """Integrate m_eq dv/dt = envelope force - road load from standstill (no slip, no filters)."""
    r, i, eta, m = wheel_radius_m(p), p.gear_ratio, p.gear_efficiency, equivalent_mass_kg(p)
    v = t = 0.0
    while v < 100 * KMH:
        force = envelope_nm(p, i * v / r) * i * eta / r - road_load_n(p, v, 0.0)
        v += float(force) / m * dt
        t += dt
    return t


def test_full_pedal_0_100_matches_the_envelope_integration_and_the_published_figure(leaf):
    t, out = _full_pedal(leaf, 20.0)
    t_sim = _crossing_time(t, out["vx_mps"], 100 * KMH)
    # slip (about 2 % of the power in the constant-power range) and the launch make it slower
    assert _integrated_0_100_s(leaf) <= t_sim <= 1.04 * _integrated_0_100_s(leaf)
    # published figure: a driver on board, pedal pressed from a standstill held on the brake
    loaded = dataclasses.replace(leaf, mass_kg=leaf.mass_kg + 75.0)
    t = np.arange(0.0, 20.0, 0.1)
    pedal = np.where(t >= 1.0, 100.0, 0.0)
    out = simulate_pedal(t, pedal, np.where(t < 1.0, 30.0, 0.0), vehicle=loaded)
    t_0_100 = _crossing_time(t, out["vx_mps"], 100 * KMH) - 1.0
    assert t_0_100 == pytest.approx(PUBLISHED_LEAF_0_100_S, rel=0.15)


def test_stronger_car_accelerates_faster(leaf, compact):
    times = []
    for p in (leaf, compact):
        t, out = _full_pedal(p, 20.0)
        times.append(_crossing_time(t, out["vx_mps"], 100 * KMH))
    assert times[1] < 0.8 * times[0]


def _hilly_drive(p):
    from evtorque.vehicle.synthetic import synthetic_route, synthetic_speed_trace

    t, v_target = synthetic_speed_trace(900.0, seed=4, accel_scale=1.5)
    return simulate_drive(t, v_target, synthetic_route(40000.0, seed=4), vehicle=p)


@pytest.mark.parametrize("name", ["leaf_2011", "compact_150kw"])
def test_torque_never_exceeds_the_envelope(name):
    p = vehicle.load_vehicle_params(name)
    _, full = _full_pedal(p, 60.0)
    for out in (full, _hilly_drive(p)):
        torque, omega = out["torque_nm"], out["omega_radps"]
        assert torque.max() <= p.motor_torque_peak_nm + 1e-9
        above_base = omega > p.motor_power_max_w / p.motor_torque_peak_nm
        assert np.all(torque[above_base] <= p.motor_power_max_w / omega[above_base] + 1e-9)
        assert np.all(torque <= vehicle.torque_envelope_nm(omega, p) + 1e-9)
    # the full-pedal run does reach both limits
    assert full["torque_nm"].max() >= 0.99 * p.motor_torque_peak_nm
    assert np.any(full["torque_nm"] * full["omega_radps"] >= 0.99 * p.motor_power_max_w)


def test_tyre_slip_separates_wheel_and_vehicle_speed_under_traction(leaf):
    r, i = wheel_radius_m(leaf), leaf.gear_ratio
    t, out = _full_pedal(leaf, 30.0)
    v, omega = out["vx_mps"], out["omega_radps"]
    moving = v > 2.0
    slip = omega[moving] * r / i / v[moving] - 1.0
    assert np.all(slip > 0.001) and np.all(slip < 0.15)
    # the slip grows with the drive force: larger at launch than near top speed
    assert slip[:20].mean() > 3 * slip[-20:].mean()
    coast = simulate_pedal(t, np.zeros(t.size), vehicle=leaf, initial_speed_mps=25.0)
    ratio = coast["omega_radps"] * r / i / coast["vx_mps"]
    np.testing.assert_allclose(ratio, 1.0, atol=1e-3)


def test_comfort_functions_limit_the_torque_gradient(leaf):
    t = np.arange(0.0, 6.0, 0.1)
    pedal = np.where((t >= 1.0) & (t < 3.0), 100.0, 0.0)
    out = simulate_pedal(t, pedal, vehicle=leaf, initial_speed_mps=10.0)
    rate = np.diff(out["torque_demand_nm"]) / 0.1
    assert rate.max() <= leaf.vcu_tip_in_rate_nm_per_s + 1e-6
    assert rate.min() >= -leaf.vcu_tip_out_rate_nm_per_s - 1e-6
    # the achieved torque lags the demand (first-order motor response)
    rise = (t > 1.0) & (t < 1.4)
    assert np.all(out["torque_nm"][rise] < out["torque_demand_nm"][rise])


def test_regen_option_brakes_with_the_motor_and_charges_the_battery(leaf):
    t = np.arange(0.0, 30.0, 0.1)
    brake = np.where(t >= 5.0, 15.0, 0.0)
    plain = simulate_pedal(t, np.zeros(t.size), brake, vehicle=leaf, initial_speed_mps=25.0)
    regen = simulate_pedal(t, np.zeros(t.size), brake, vehicle=leaf, initial_speed_mps=25.0, regen=True)
    assert plain["torque_nm"].min() >= 0.0
    assert regen["torque_nm"].min() < -50.0
    assert regen["battery_power_w"].min() < -10000.0
    assert regen["soc_pct"][150] > regen["soc_pct"][50]
    # lift-off regen slows the car before the brake pedal is pressed
    assert regen["vx_mps"][49] < plain["vx_mps"][49]
    # blending: regen (limited by the 30 kW charge limit) plus friction deliver the brake demand;
    # the deceleration is brake demand + lift-off regen + road load over the equivalent mass
    r, i, eta = wheel_radius_m(leaf), leaf.gear_ratio, leaf.gear_efficiency
    f_brake = 0.15 * leaf.mass_kg * leaf.brake_decel_max_mps2
    f_liftoff = leaf.vcu_liftoff_regen_torque_nm * i / (eta * r)
    window = (t >= 7.0) & (t <= 10.0)
    for out, extra in ((plain, 0.0), (regen, f_liftoff)):
        a = np.gradient(out["vx_mps"], t)[window]
        a_hand = -(f_brake + extra + road_load_n(leaf, out["vx_mps"][window], 0.0)) / equivalent_mass_kg(leaf)
        np.testing.assert_allclose(a, a_hand, rtol=0.03)
