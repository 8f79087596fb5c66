"""The simulation contract: output columns, bad traces and routes give clear errors."""

import numpy as np
import pytest

from evtorque import vehicle
from evtorque.vehicle import COLUMNS, RouteProfile, TraceError, simulate_drive, simulate_pedal


def _trace(n=50, dt=0.1, v=10.0):
    return np.arange(n) * dt, np.full(n, v)


def test_output_columns_are_the_contract(leaf):
    t, v = _trace()
    out = simulate_drive(t, v, vehicle=leaf)
    assert tuple(out) == COLUMNS
    assert set(COLUMNS) == {
        "t_s", "vx_mps", "pedal_pct", "brake_pct", "omega_radps", "torque_nm", "torque_demand_nm", "v_target_mps",
        "grade_pct", "elevation_m", "distance_m", "soc_pct", "battery_power_w",
        "road_friction", "wheel_slip_pct", "tcs_active",
    }
    for name, arr in out.items():
        assert arr.dtype == (bool if name == "tcs_active" else np.float64) and arr.shape == t.shape, name
        assert np.all(np.isfinite(arr)), name
    # no route: a dry road (the tyre's own peak friction), traction control idle at 10 m/s
    assert np.all(out["road_friction"] == leaf.tyre_friction_coef) and not out["tcs_active"].any()
    np.testing.assert_array_equal(out["t_s"], t)
    np.testing.assert_array_equal(out["v_target_mps"], v)
    # no route: a flat road at elevation 0
    assert np.all(out["grade_pct"] == 0.0) and np.all(out["elevation_m"] == 0.0)
    assert out["distance_m"][-1] == pytest.approx(10.0 * 4.9, rel=1e-3)
    pedal = simulate_pedal(t, np.full(t.size, 20.0), vehicle=leaf)
    assert tuple(pedal) == COLUMNS and np.all(np.isnan(pedal["v_target_mps"]))


def test_time_may_start_anywhere_and_other_sample_times_work(leaf):
    t = 1000.0 + np.arange(100) * 0.05
    out = simulate_drive(t, np.full(t.size, 5.0), vehicle=leaf)
    np.testing.assert_array_equal(out["t_s"], t)
    assert out["distance_m"][-1] == pytest.approx(5.0 * 99 * 0.05, rel=1e-3)


@pytest.mark.parametrize(
    ("t_s", "v", "match"),
    [
        (np.arange(5) * 0.1, [1.0, 2.0, np.nan, 3.0, np.nan], r"v_target_mps: 2 values are NaN \(first at index 2, t_s=0\.2\)"),
        (np.arange(5) * 0.1, [1.0, 2.0, 3.0, -0.5, 1.0], r"v_target_mps: 1 values out of range \(first at index 3, t_s=0\.3: -0\.5\); expected values >= 0"),
        (np.arange(5) * 0.1, [1.0, 2.0, np.inf, 3.0, 1.0], r"v_target_mps: 1 values are infinite"),
        (np.array([0.0, 0.1, 0.2, 0.2, 0.4]), np.ones(5), r"t_s: not increasing at index 3 \(t_s=0\.2 after 0\.2\)"),
        (np.array([0.0, 0.1, 0.3, 0.2, 0.4]), np.ones(5), r"t_s: not increasing at index 3"),
        (np.array([0.0, 0.1, 0.2, 0.35, 0.4]), np.ones(5), r"t_s: uneven spacing at index 3"),
        (np.array([0.0, 0.1, np.nan, 0.3]), np.ones(4), r"t_s: 1 values are not finite \(first at index 2\)"),
        (np.array([0.0]), np.ones(1), r"t_s: array of shape \(1,\)"),
        (np.arange(5) * 0.1, np.ones(4), r"v_target_mps: 4 values; expected 5, one per t_s"),
        (np.arange(5) * 0.1, np.ones((5, 1)), r"v_target_mps: array of shape \(5, 1\)"),
        (np.arange(5) * 0.1, ["a"] * 5, r"v_target_mps: cannot be read as numbers"),
    ],
)
def test_bad_traces_raise_trace_errors(leaf, t_s, v, match):
    with pytest.raises(TraceError, match=match) as info:
        simulate_drive(t_s, v, vehicle=leaf)
    assert isinstance(info.value, ValueError) and "\n" not in str(info.value)


def test_bad_options_raise_clear_errors(leaf):
    t, v = _trace()
    with pytest.raises(TraceError, match="internal_step_s: 0.2 s; expected at most the sample time"):
        simulate_drive(t, v, vehicle=leaf, internal_step_s=0.2)
    with pytest.raises(TraceError, match="internal_step_s: -0.01; expected a step > 0"):
        simulate_drive(t, v, vehicle=leaf, internal_step_s=-0.01)
    with pytest.raises(TraceError, match=r"speed_limit_mps: 1 values out of range \(first at index 0"):
        simulate_drive(t, v, vehicle=leaf, speed_limit_mps=np.r_[-1.0, np.full(t.size - 1, 20.0)])
    with pytest.raises(TraceError, match="initial_soc_pct: 120"):
        simulate_drive(t, v, vehicle=leaf, initial_soc_pct=120)
    with pytest.raises(TraceError, match=r"pedal_pct: 1 values out of range .*expected values in 0\.\.100"):
        simulate_pedal(t, np.r_[101.0, np.zeros(t.size - 1)], vehicle=leaf)
    with pytest.raises(TraceError, match="brake_pct: 1 values are NaN"):
        simulate_pedal(t, np.zeros(t.size), np.r_[np.nan, np.zeros(t.size - 1)], vehicle=leaf)
    with pytest.raises(TraceError, match="initial_speed_mps: -1"):
        simulate_pedal(t, np.zeros(t.size), vehicle=leaf, initial_speed_mps=-1.0)
    with pytest.raises(TypeError, match="vehicle: got str; expected VehicleParams"):
        simulate_drive(t, v, vehicle="leaf_2011")
    with pytest.raises(TypeError, match="route: got list"):
        simulate_drive(t, v, [0.0, 1.0], vehicle=leaf)


def test_internal_step_is_rounded_to_divide_the_sample_time(leaf):
    t, v = _trace()
    a = simulate_drive(t, v, vehicle=leaf, internal_step_s=0.03)  # -> 4 steps of 0.025 s
    b = simulate_drive(t, v, vehicle=leaf, internal_step_s=0.025)
    np.testing.assert_array_equal(a["vx_mps"], b["vx_mps"])


def test_route_profile_checks_and_lookups():
    with pytest.raises(TraceError, match=r"route\.distance_m: not increasing at index 2 \(5 m after 5 m\)"):
        RouteProfile([0.0, 5.0, 5.0], [0.0, 1.0, 2.0], [0.0, 0.0, 0.0])
    with pytest.raises(TraceError, match=r"route\.grade_pct: 1 values are not finite \(first at index 1\)"):
        RouteProfile([0.0, 5.0], [0.0, np.nan], [0.0, 0.0])
    with pytest.raises(TraceError, match=r"route\.elevation_m: 3 values; expected 2"):
        RouteProfile([0.0, 5.0], [0.0, 1.0], [0.0, 0.0, 0.0])
    with pytest.raises(TraceError, match=r"route\.distance_m: 1 points; expected at least 2"):
        RouteProfile([0.0], [0.0], [0.0])
    with pytest.raises(TraceError, match="length_m"):
        RouteProfile.flat(-1.0)
    route = RouteProfile([0.0, 100.0, 200.0], [0.0, 10.0, 0.0], [0.0, 5.0, 10.0])
    np.testing.assert_allclose(route.grade_at([50.0, 150.0, 500.0]), [5.0, 5.0, 0.0])
    np.testing.assert_allclose(route.elevation_at([-10.0, 50.0]), [0.0, 2.5])
    # the profile keeps its own frozen copy
    s = np.array([0.0, 10.0])
    flat = RouteProfile(s, np.zeros(2), np.zeros(2))
    s[1] = 5.0
    assert flat.distance_m[1] == 10.0 and not flat.distance_m.flags.writeable


def test_route_from_elevation_gives_the_slope_as_grade():
    s = np.linspace(0.0, 1000.0, 101)
    h = 0.05 * s  # sin(theta) = 0.05 along the road
    route = RouteProfile.from_elevation(s, h)
    np.testing.assert_allclose(route.grade_pct, 100.0 * 0.05 / np.sqrt(1 - 0.05**2))
    with pytest.raises(TraceError, match="route.elevation_m: rise steeper than the distance"):
        RouteProfile.from_elevation([0.0, 1.0], [0.0, 2.0])


def test_public_api_names():
    for name in ("VehicleParams", "load_vehicle_params", "DEFAULT_VEHICLE", "vehicle_params_dict", "DriverParams",
                 "RouteProfile", "simulate_drive", "TraceError", "VehicleParamsError", "torque_envelope_nm",
                 "pedal_torque_request_nm", "top_speed_mps"):
        assert hasattr(vehicle, name), name
    assert issubclass(vehicle.TraceError, ValueError) and issubclass(vehicle.VehicleParamsError, ValueError)
