"""Steady-state physics functions against hand calculations: envelope, pedal map, road load,
losses, top speed."""

import dataclasses
import math

import numpy as np
import pytest
from tests.vehicle.vehicle_hand_calc import G, aero_n, envelope_nm, road_load_n, wheel_radius_m

from evtorque import vehicle
from evtorque.vehicle import pedal_torque_request_nm, top_speed_mps, torque_envelope_nm


def test_envelope_is_min_of_peak_torque_and_power_over_speed(leaf):
    base = 80000.0 / 280.0
    w_max = 10390 * math.pi / 30
    omega = np.array([0.0, 100.0, base, 2 * base, 1000.0, w_max, w_max + 1.0, -2 * base])
    expected = [280.0, 280.0, 280.0, 140.0, 80.0, 80000.0 / w_max, 0.0, 140.0]
    np.testing.assert_allclose(torque_envelope_nm(omega, leaf), expected, rtol=1e-12)
    grid = np.linspace(0.0, 1200.0, 240).reshape(3, -1)
    out = torque_envelope_nm(grid, leaf)
    assert out.shape == grid.shape
    np.testing.assert_allclose(out, envelope_nm(leaf, grid), rtol=1e-12)


def test_pedal_map_is_monotonic_in_the_pedal_at_every_speed(leaf, compact):
    pedal = np.linspace(0.0, 100.0, 201)[:, None]
    omega = np.linspace(0.0, 1100.0, 56)[None, :]
    for p in (leaf, compact):
        for regen in (False, True):
            torque = pedal_torque_request_nm(pedal, omega, p, regen=regen)
            assert torque.shape == (201, 56)
            assert np.all(np.diff(torque, axis=0) >= -1e-12)
            # full pedal asks for the whole envelope
            np.testing.assert_allclose(torque[-1], torque_envelope_nm(omega[0], p), rtol=1e-12)


def test_pedal_map_hand_values(leaf):
    r, i = wheel_radius_m(leaf), leaf.gear_ratio
    # standstill: creep torque when the pedal is released, pedal^1.7 share beyond the dead band
    assert pedal_torque_request_nm(0.0, 0.0, leaf) == pytest.approx(22.0)
    share = ((50.0 - 3.0) / 97.0) ** 1.7
    assert pedal_torque_request_nm(50.0, 0.0, leaf) == pytest.approx(share * 280.0)
    # at 25 m/s and above the exponent is 1.15 and the envelope is P/omega
    omega = 30.0 * i / r
    share = ((50.0 - 3.0) / 97.0) ** 1.15
    assert pedal_torque_request_nm(50.0, omega, leaf) == pytest.approx(share * 80000.0 / omega)
    # released pedal at speed: no torque without regen, lift-off regen with it
    assert pedal_torque_request_nm(0.0, omega, leaf) == 0.0
    assert pedal_torque_request_nm(0.0, omega, leaf, regen=True) == pytest.approx(-25.0)
    # creep fades linearly to zero at 2.2 m/s
    omega_1 = 1.1 * i / r
    assert pedal_torque_request_nm(0.0, omega_1, leaf) == pytest.approx(11.0)


def test_pedal_map_share_of_available_torque_depends_on_speed(leaf):
    r, i = wheel_radius_m(leaf), leaf.gear_ratio
    omega = np.array([0.0, 20.0 * i / r])
    share = pedal_torque_request_nm(40.0, omega, leaf) / torque_envelope_nm(omega, leaf)
    assert share[0] < share[1] - 0.05  # more progressive when starting than at speed


def test_pedal_map_rejects_nan(leaf):
    with pytest.raises(vehicle.TraceError, match="pedal_pct: 1 values are NaN"):
        pedal_torque_request_nm([10.0, np.nan], 100.0, leaf)


def test_road_load_hand_calculation(leaf):
    v, grade = 20.0, 5.0
    theta = math.atan(0.05)
    hand = 0.5 * 1.2 * 0.29 * 2.29 * 400.0 + 1520.0 * G * (0.0086 * math.cos(theta) + math.sin(theta))
    assert vehicle.road_load_force_n(v, grade, leaf) == pytest.approx(hand, rel=1e-12)
    assert road_load_n(leaf, v, grade) == pytest.approx(hand, rel=1e-12)


def test_motor_loss_and_efficiency_range(leaf):
    loss = vehicle.motor_loss_w(280.0, 285.7, leaf)
    assert loss == pytest.approx(0.09 * 280.0**2 + 0.8 * 285.7 + 0.001 * 285.7**2)
    # motor + inverter efficiency at peak torque and base speed within the measured range
    eta = 80000.0 / (80000.0 + loss)
    assert 0.88 < eta < 0.96


def _cubic_top_speed(p, power_w):
    """Flat-road power balance: (k v^2 + m g Crr) v = P eta_gear, solved for v."""
    k = 0.5 * p.air_density_kg_per_m3 * p.drag_coef * p.frontal_area_m2
    roots = np.roots([k, 0.0, p.mass_kg * G * p.rolling_resist_coef, -power_w * p.gear_efficiency])
    return float(max(root.real for root in roots if abs(root.imag) < 1e-9))


def test_top_speed_of_the_leaf_is_its_limiter(leaf):
    v = top_speed_mps(leaf)
    assert v <= leaf.vcu_speed_limiter_mps
    assert v == pytest.approx(150.0 / 3.6, rel=0.015)  # published 150 km/h
    # the limiter binds: there is power to spare at that speed
    assert _cubic_top_speed(leaf, leaf.motor_power_max_w) > v


def test_top_speed_from_the_power_balance_when_power_binds(leaf):
    weak = dataclasses.replace(leaf, motor_power_max_w=20000.0)
    hand = _cubic_top_speed(weak, 20000.0)
    assert hand < weak.vcu_speed_limiter_mps
    assert top_speed_mps(weak) == pytest.approx(hand, rel=0.01)


def test_top_speed_from_the_motor_speed_when_it_binds(leaf):
    fast = dataclasses.replace(leaf, vcu_speed_limiter_mps=80.0, gear_ratio=11.0)
    v_motor_max = fast.motor_speed_max_rpm * math.pi / 30 / 11.0 * wheel_radius_m(fast)
    assert _cubic_top_speed(fast, fast.motor_power_max_w) > v_motor_max
    assert top_speed_mps(fast) == pytest.approx(v_motor_max, rel=0.01)
    assert top_speed_mps(fast) <= v_motor_max * (1 + 1e-9)


def test_compact_is_faster_but_limited_at_160_kmh(compact, leaf):
    assert top_speed_mps(compact) == pytest.approx(160.0 / 3.6, rel=0.015)
    assert top_speed_mps(compact) > top_speed_mps(leaf)


def test_aero_helper_matches_kernel_coefficient(leaf):
    from evtorque.vehicle.physics import kernel_vehicle

    assert kernel_vehicle(leaf).aero_n_per_mps2 * 900.0 == pytest.approx(float(aero_n(leaf, 30.0)))


def test_road_load_terms_against_hand_calculation(compact):
    """Aero, rolling and grade terms each match the textbook form; together the road load."""
    v = np.array([0.0, 5.0, 20.0, 40.0])
    grade = np.array([-8.0, 0.0, 3.0, 12.0])
    theta = np.arctan(grade / 100.0)
    mg = compact.mass_kg * G
    aero = vehicle.aero_drag_force_n(v, compact)
    rolling = vehicle.rolling_resistance_force_n(v, grade, compact)
    climb = vehicle.grade_force_n(grade, compact)
    # rel 1e-12: the same formulas, rounded in another order
    assert aero == pytest.approx(aero_n(compact, v), rel=1e-12)
    assert rolling == pytest.approx(mg * compact.rolling_resist_coef * np.cos(theta), rel=1e-12)
    assert climb == pytest.approx(mg * np.sin(theta), rel=1e-12, abs=1e-9)
    assert vehicle.road_load_force_n(v, grade, compact) == pytest.approx(aero + rolling + climb, rel=1e-12)
    assert vehicle.road_load_force_n(v, grade, compact) == pytest.approx(road_load_n(compact, v, grade), rel=1e-12)


def test_wheel_force_loses_gear_efficiency_against_the_power_flow(leaf):
    """Driving: T i eta / r at the tyre; regen: T i / (eta r), so more tyre force per Nm."""
    torque = np.array([[-200.0, -10.0], [0.0, 250.0]])
    i, eta, r = leaf.gear_ratio, leaf.gear_efficiency, wheel_radius_m(leaf)
    expected = np.where(torque >= 0.0, torque * i * eta / r, torque * i / (eta * r))
    force = vehicle.wheel_force_n(torque, leaf)
    assert force.shape == torque.shape
    assert force == pytest.approx(expected, rel=1e-6)  # the hand-typed rolling radius, 1e-6
    assert abs(force[0, 0]) > abs(vehicle.wheel_force_n(200.0, leaf))  # regen gets more force per Nm


def test_physics_functions_name_the_bad_argument(leaf):
    with pytest.raises(vehicle.TraceError, match="^torque_nm: 1 values are NaN"):
        vehicle.wheel_force_n([1.0, np.nan], leaf)
    with pytest.raises(vehicle.TraceError, match="^grade_pct"):
        vehicle.rolling_resistance_force_n(1.0, [np.nan], leaf)
