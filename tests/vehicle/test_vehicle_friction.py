"""Road friction: the tyre under each axle feels the road's peak friction, traction control and
anti-lock brakes hold the tyre forces at their share of mu Fz (hand calculations)."""

import numpy as np
import pytest

from tests.vehicle.vehicle_hand_calc import (G, driven_axle_load_n, equivalent_mass_kg, launch_accel_limit_mps2,
                                             road_load_n, tyre_slip_for_force)
from evtorque.vehicle import DriveStream, RouteProfile, TraceError, simulate_drive, simulate_pedal


@pytest.mark.parametrize("surface, mu", [("ice", 0.1), ("snow", 0.25)])
def test_highest_launch_acceleration_is_mu_g_on_the_driven_axle_share(leaf, surface, mu):
    """Full pedal from standstill on a level road: traction control holds the launch at
    u mu g s / (1 + J_nd/(m r^2) + u mu h/L) (minus rolling): ice 0.44, snow 1.19 m/s² for the Leaf."""
    t = np.arange(0.0, 8.0, 0.1)
    out = simulate_pedal(t, np.full(t.size, 100.0), vehicle=leaf, route=RouteProfile.flat(friction=mu))
    a = np.diff(out["vx_mps"]) / 0.1
    hand = launch_accel_limit_mps2(leaf, mu)
    assert a.max() == pytest.approx(hand, rel=0.01)
    assert hand == pytest.approx({"ice": 0.442, "snow": 1.194}[surface], abs=0.002)
    # the limit is the tyres', not the motor's: traction control acts all the launch long and the
    # moment stays far below the 280 Nm the pedal asks for (ice about 34 Nm, snow about 84 Nm)
    assert out["tcs_active"][5:].all() and out["road_friction"].min() == mu
    assert out["torque_nm"][5:].max() < {"ice": 36.0, "snow": 88.0}[surface]
    # without the load transfer the launch would be faster: mu g s alone overestimates it
    static_only = leaf.vcu_tcs_friction_use * mu * G * leaf.front_axle_share
    assert a.max() < static_only


def test_a_launch_uphill_on_snow_gets_less_grip(leaf):
    """A 5 % climb takes load off the driven front axle and adds the downhill force."""
    t = np.arange(0.0, 8.0, 0.1)
    flat = simulate_pedal(t, np.full(t.size, 100.0), vehicle=leaf, route=RouteProfile.flat(friction=0.25))
    climb = RouteProfile(np.array([0.0, 1e6]), np.full(2, 5.0), np.array([0.0, 5e4]), np.full(2, 0.25))
    up = simulate_pedal(t, np.full(t.size, 100.0), vehicle=leaf, route=climb)
    a_up = np.diff(up["vx_mps"]) / 0.1
    assert a_up.max() == pytest.approx(launch_accel_limit_mps2(leaf, 0.25, 5.0), rel=0.015)
    assert a_up.max() < np.diff(flat["vx_mps"]).max() / 0.1 - 0.4


def test_slip_at_a_known_wheel_force(leaf):
    """Holding 15 m/s up a 5 % climb on snow, the driven tyres carry the road load; their slip is
    that of the Pacejka curve at that force and the axle's load (B = K / (C mu))."""
    n = 600
    t = np.arange(n) * 0.1
    v = np.full(n, 15.0)
    route = RouteProfile(np.array([0.0, 1e5]), np.full(2, 5.0), np.array([0.0, 5e3]), np.full(2, 0.25))
    out = simulate_drive(t, v, route, vehicle=leaf)
    steady = slice(400, n)
    assert np.abs(out["vx_mps"][steady] - 15.0).max() < 0.02
    fx = road_load_n(leaf, 15.0, 5.0)  # about 962 N
    fz = driven_axle_load_n(leaf, 5.0)  # about 8,480 N
    hand_pct = 100.0 * tyre_slip_for_force(leaf, fx, fz, 0.25)
    assert hand_pct == pytest.approx(0.605, abs=0.002)
    np.testing.assert_allclose(out["wheel_slip_pct"][steady], hand_pct, rtol=0.01)
    # the same force on a dry road needs a little less slip (the curve is still near linear)
    dry = simulate_drive(t, v, RouteProfile(route.distance_m, route.grade_pct, route.elevation_m), vehicle=leaf)
    dry_hand = 100.0 * tyre_slip_for_force(leaf, fx, fz, 1.0)
    np.testing.assert_allclose(dry["wheel_slip_pct"][steady], dry_hand, rtol=0.01)
    assert dry_hand < hand_pct - 0.03
    assert not out["tcs_active"].any()


def test_each_axle_feels_the_road_under_it(leaf):
    """Ice begins at 200 m: the front (driven) axle is on it 1.13 m (L x rear share) before the
    centre of gravity, the rear 1.57 m after; road_friction follows the driven axle."""
    n = 300
    t = np.arange(n) * 0.1
    route = RouteProfile(np.array([0.0, 200.0, 1e5]), np.zeros(3), np.zeros(3), np.array([1.0, 0.1, 0.1]))
    out = simulate_drive(t, np.full(n, 10.0), route, vehicle=leaf)
    front = leaf.wheelbase_m * (1.0 - leaf.front_axle_share)
    on_ice = out["road_friction"] == 0.1
    first = int(np.argmax(on_ice))
    assert out["distance_m"][first - 1] < 200.0 - front <= out["distance_m"][first]
    assert np.all(on_ice[first:]) and np.all(out["road_friction"][:first] == 1.0)


def test_anti_lock_brakes_hold_the_deceleration_at_mu_g(leaf):
    """Full brake from 20 m/s on ice: each axle's brake force is held at u mu of its load, so the
    car decelerates at (u mu m g + road load) / m_eq, not at the 9.5 m/s² of the brakes."""
    t = np.arange(0.0, 6.0, 0.1)
    ice = RouteProfile.flat(friction=0.1)
    out = simulate_pedal(t, np.zeros(t.size), np.full(t.size, 100.0), ice, vehicle=leaf, initial_speed_mps=20.0)
    a = -np.diff(out["vx_mps"]) / 0.1
    window = slice(10, 40)
    v = out["vx_mps"][window]
    hand = (leaf.vcu_tcs_friction_use * 0.1 * leaf.mass_kg * G + road_load_n(leaf, v, 0.0)) / equivalent_mass_kg(leaf)
    np.testing.assert_allclose(a[window], hand, rtol=0.03)
    dry = simulate_pedal(t, np.zeros(t.size), np.full(t.size, 30.0), vehicle=leaf, initial_speed_mps=20.0)
    a_dry = -np.diff(dry["vx_mps"]) / 0.1
    # 30 % pedal on dry asphalt is well within the grip: the brakes' own 0.3 x 9.5 m/s²
    hand_dry = (0.3 * leaf.mass_kg * leaf.brake_decel_max_mps2 + road_load_n(leaf, dry["vx_mps"][window], 0.0)) \
        / equivalent_mass_kg(leaf)
    np.testing.assert_allclose(a_dry[window], hand_dry, rtol=0.03)


def test_dry_friction_profile_changes_nothing(leaf):
    """A profile of ones is the dry road of before, bit for bit."""
    n = 1500
    t = np.arange(n) * 0.1
    v = np.clip(15.0 + 10.0 * np.sin(t / 20.0), 0.0, None)
    d = np.linspace(0.0, 30000.0, 50)
    g = 4.0 * np.sin(d / 900.0)
    a = simulate_drive(t, v, RouteProfile(d, g, np.zeros(50)), vehicle=leaf)
    b = simulate_drive(t, v, RouteProfile(d, g, np.zeros(50), np.ones(50)), vehicle=leaf)
    for name in a:
        assert np.array_equal(a[name], b[name], equal_nan=True), name


def test_stream_with_friction_pieces_gives_the_one_shot_bits(leaf):
    n = 2500
    t = np.round(np.arange(n) * 0.1, 6)
    v = np.clip(12.0 + 10.0 * np.sin(t / 8.0), 0.0, None)
    v[:30] = 0.0
    dist = 20.0 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * 0.1)])
    keep = np.concatenate([[True], np.diff(dist) > 1e-6])
    mu = np.where((dist > 300.0) & (dist < 900.0), 0.1, np.where(dist > 1500.0, 0.25, 1.0))
    grade = np.full(n, 2.0)
    elev = np.cumsum(np.concatenate([[0.0], np.diff(dist)]) * 0.02)
    whole = simulate_drive(t, v, RouteProfile(dist[keep], grade[keep], elev[keep], mu[keep]), vehicle=leaf)
    assert whole["tcs_active"].any() and set(np.unique(whole["road_friction"])) == {0.1, 0.25, 1.0}
    stream = DriveStream(0.1, vehicle=leaf)
    for a in range(0, n, 173):
        piece = slice(a, min(a + 173, n))
        k = keep[piece]
        stream.extend(v[piece], dist[piece][k], grade[piece][k], elev[piece][k], mu[piece][k])
    parts = stream.finish(t)
    for name, column in whole.items():
        assert np.array_equal(column, parts[name], equal_nan=True), name


def test_bad_friction_is_named(leaf):
    with pytest.raises(TraceError, match=r"route.friction: 1 values are <= 0 \(first at index 1: 0\)"):
        RouteProfile(np.array([0.0, 1.0]), np.zeros(2), np.zeros(2), np.array([1.0, 0.0]))
    with pytest.raises(TraceError, match=r"route.friction: 2 values; expected 3"):
        RouteProfile(np.array([0.0, 1.0, 2.0]), np.zeros(3), np.zeros(3), np.ones(2))
