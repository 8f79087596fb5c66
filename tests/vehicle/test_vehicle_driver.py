"""The driver model: tracking, saturation and catch-up, hills at the car's own position, pedal
logic (one foot, hysteresis, rate limits, brake hold), parameters, determinism."""

import dataclasses

import numpy as np
import pytest

from evtorque.vehicle import DriverParams, DriverParamsError, RouteProfile, simulate_drive
from evtorque.vehicle.synthetic import synthetic_route, synthetic_speed_trace

KMH = 1 / 3.6


def _rmse(out, v_target):
    return float(np.sqrt(np.mean((out["vx_mps"] - v_target) ** 2)))


@pytest.mark.parametrize("hilly", [False, True])
def test_driver_tracks_a_feasible_trace(leaf, hilly):
    t, v_target = synthetic_speed_trace(900.0, seed=2)
    route = synthetic_route(40000.0, seed=2, relief_m=60.0) if hilly else None
    out = simulate_drive(t, v_target, route, vehicle=leaf)
    assert out["pedal_pct"].max() < 100.0  # feasible: never at the stop
    assert _rmse(out, v_target) < 0.3
    assert np.abs(out["vx_mps"] - v_target).max() < 1.5


def _infeasible_trace():
    t = np.arange(0.0, 80.0, 0.1)
    v_target = np.minimum(t * 6.0, 130.0 * KMH)  # 0-130 km/h at 6 m/s^2, beyond a Leaf
    return t, v_target


def test_driver_saturates_at_full_pedal_and_catches_up_later(leaf):
    t, v_target = _infeasible_trace()
    out = simulate_drive(t, v_target, vehicle=leaf)
    pedal, v = out["pedal_pct"], out["vx_mps"]
    assert np.all(pedal[(t > 2.0) & (t < 15.0)] == 100.0)
    assert np.all(v[(t > 0.5) & (t < 15.0)] < v_target[(t > 0.5) & (t < 15.0)])
    # it overshoots the target speed to recover the distance lost, then settles on it
    assert v.max() > 130.0 * KMH + 0.5
    assert np.abs(v[t > 70.0] - 130.0 * KMH).max() < 0.3
    # the distance it recovers is its catch-up allowance (the rest it writes off)
    deficit = np.cumsum(v_target) * 0.1 - v_target[0] * 0.1 - out["distance_m"]
    assert deficit.max() > DriverParams().gap_max_m
    assert deficit[-1] == pytest.approx(deficit.max() - DriverParams().gap_max_m, abs=5.0)


def test_catching_up_respects_the_posted_limit(leaf):
    t, v_target = _infeasible_trace()
    out = simulate_drive(t, v_target, vehicle=leaf, speed_limit_mps=130.0 * KMH)
    assert out["vx_mps"].max() <= 130.0 * KMH + 0.05
    # NaN means no limit: the same as no argument
    free = simulate_drive(t, v_target, vehicle=leaf, speed_limit_mps=np.full(t.size, np.nan))
    np.testing.assert_array_equal(free["vx_mps"], simulate_drive(t, v_target, vehicle=leaf)["vx_mps"])


def test_grade_is_looked_up_at_the_cars_own_distance(leaf):
    # an 8 % hill from 600 m to 1400 m; the car falls behind its (too quick) target
    s = np.array([0.0, 600.0, 620.0, 1380.0, 1400.0, 5000.0])
    grade = np.array([0.0, 0.0, 8.0, 8.0, 0.0, 0.0])
    elevation = np.concatenate([[0.0], np.cumsum(np.diff(s) * 0.5 * (grade[1:] + grade[:-1]) / 100.0)])
    route = RouteProfile(s, grade, elevation)
    t, v_target = _infeasible_trace()
    out = simulate_drive(t, v_target, route, vehicle=leaf)
    np.testing.assert_allclose(out["grade_pct"], route.grade_at(out["distance_m"]), atol=1e-9)
    np.testing.assert_allclose(out["elevation_m"], route.elevation_at(out["distance_m"]), atol=1e-9)
    on_hill = out["grade_pct"] == 8.0
    assert on_hill.any()
    # the target has passed 600 m long before the car; the hill comes at the car's distance
    first = int(np.argmax(on_hill))
    assert np.cumsum(v_target)[first] * 0.1 > out["distance_m"][first] + 50.0


def test_pedals_one_foot_hysteresis_rate_limits_and_brake_hold(leaf):
    driver = DriverParams()
    t, v_target = synthetic_speed_trace(600.0, seed=7)
    out = simulate_drive(t, v_target, vehicle=leaf, driver=driver)
    pedal, brake, v = out["pedal_pct"], out["brake_pct"], out["vx_mps"]
    assert not np.any((pedal > 0.0) & (brake > 0.0))
    assert np.diff(pedal).max() <= driver.pedal_rate_up_pct_per_s * 0.1 + 1e-9
    assert np.diff(pedal).min() >= -driver.pedal_rate_down_pct_per_s * 0.1 - 1e-9
    assert np.abs(np.diff(brake)).max() <= max(driver.brake_rate_up_pct_per_s, driver.brake_rate_down_pct_per_s) * 0.1
    # standing still with a zero target: held on the brake, no creeping away
    stopped_1s = np.convolve(v == 0.0, np.ones(10), mode="full")[: v.size] == 10
    held = (v_target == 0.0) & (np.roll(v_target, -30) == 0.0) & stopped_1s
    assert held.sum() > 50
    np.testing.assert_allclose(brake[held], driver.hold_brake_pct)
    assert np.all(pedal[held] == 0.0)


def test_hysteresis_coasts_before_braking_and_never_chatters(leaf):
    # -0.25 m/s^2 is a little more than the car's own coasting deceleration (0.1-0.2 m/s^2 here)
    t = np.arange(0.0, 120.0, 0.1)
    v_target = np.clip(80.0 * KMH - 0.25 * (t - 30.0), 40.0 * KMH, 80.0 * KMH)
    out = simulate_drive(t, v_target, vehicle=leaf)
    pedal, brake = out["pedal_pct"], out["brake_pct"]
    foot = np.where(pedal > 0.0, 1, np.where(brake > 0.0, -1, 0))  # accelerator, coast, brake
    changes = np.flatnonzero(np.diff(foot))
    assert list(foot[changes + 1]) == [0, -1, 0, 1]  # accelerator -> coast -> brake -> coast -> accelerator
    assert (changes[1] - changes[0]) * 0.1 >= 2.0  # coasts for a while before the brake
    assert _rmse(out, v_target) < 0.3


def test_a_more_aggressive_driver_uses_more_pedal(leaf):
    t, v_target = synthetic_speed_trace(300.0, seed=1)
    calm = simulate_drive(t, v_target, vehicle=leaf)
    quick = simulate_drive(t, v_target, vehicle=leaf,
                           driver=dataclasses.replace(DriverParams(), speed_gain_per_s=3.0,
                                                      pedal_rate_up_pct_per_s=400.0))
    assert np.abs(np.diff(quick["pedal_pct"])).sum() > np.abs(np.diff(calm["pedal_pct"])).sum()
    assert _rmse(quick, v_target) < 0.3


def test_same_inputs_give_identical_arrays(leaf):
    t, v_target = synthetic_speed_trace(300.0, seed=5)
    route = synthetic_route(12000.0, seed=5)
    a = simulate_drive(t, v_target, route, vehicle=leaf, regen=True)
    b = simulate_drive(t, v_target, route, vehicle=leaf, regen=True)
    for name in a:
        np.testing.assert_array_equal(a[name], b[name])


@pytest.mark.parametrize(
    ("field", "value", "expected"),
    [("speed_gain_per_s", 0.0, "> 0"), ("reaction_delay_s", -0.1, ">= 0"), ("hold_brake_pct", 150.0, "at most 100"),
     ("preview_s", float("nan"), "finite"), ("start_speed_mps", 0.01, "at least stop_speed_mps")],
)
def test_bad_driver_parameters(field, value, expected):
    with pytest.raises(DriverParamsError, match=f"DriverParams: field '{field}'.*{expected}"):
        DriverParams(**{field: value})


def test_a_foot_that_holds_ignores_wobbles_within_its_band(leaf):
    """A target speed of 54 km/h wobbling by 0.01 m/s once a second (the aimed pedal by about 2 %):
    the pedal that re-aims every step (band 0) follows each wobble, two turning points a second;
    the default foot (1.2 % band, 0.4 s creep) rides through them, a foot without creep is still,
    and the car keeps the speed."""
    from evtorque.pipeline.realism.pedal import count_reversals

    t = np.arange(0.0, 120.0, 0.1)
    v_target = 15.0 + 0.01 * np.sin(2 * np.pi * t / 1.0)
    late = t > 20.0
    old = simulate_drive(t, v_target, vehicle=leaf, driver=DriverParams(pedal_hold_band_pct=0.0))
    new = simulate_drive(t, v_target, vehicle=leaf)
    still = simulate_drive(t, v_target, vehicle=leaf, driver=DriverParams(pedal_creep_time_s=0.0))
    wobbles = 2 * 100 / 1.0  # two turning points a period over the last 100 s
    assert np.ptp(old["pedal_pct"][late]) > 2 * DriverParams().pedal_hold_band_pct * 0.8
    assert count_reversals(old["pedal_pct"][late]) >= 0.9 * wobbles
    assert count_reversals(new["pedal_pct"][late]) <= 0.05 * wobbles
    assert np.ptp(still["pedal_pct"][late]) < 0.05
    assert _rmse(new, v_target) < 0.3


def test_the_held_foot_still_floors_it_and_lifts_for_the_brake(leaf):
    """The band holds only between the pedal's stops: full pedal is reached exactly, and before
    the brake the accelerator is fully released (one foot)."""
    t = np.arange(0.0, 60.0, 0.1)
    v_target = np.clip(np.where(t < 30.0, 4.0 * t, 120.0 - 4.0 * (t - 30.0)), 0.0, 30.0)
    out = simulate_drive(t, v_target, vehicle=leaf)
    assert out["pedal_pct"].max() == 100.0
    assert not np.any((out["pedal_pct"] > 0.0) & (out["brake_pct"] > 0.0))
    assert out["brake_pct"].max() > 10.0


@pytest.mark.parametrize("field, value", [("pedal_hold_band_pct", -0.1), ("pedal_hold_band_pct", 25.0),
                                          ("pedal_creep_time_s", float("nan"))])
def test_bad_foot_parameters_are_refused(field, value):
    with pytest.raises(DriverParamsError, match=field):
        DriverParams(**{field: value})


def _slowing(t):
    """80 km/h, then down to 50 km/h at 1.0 m/s^2 (about 45 Nm of regeneration: within the i3's
    lift-off, which alone gives about 1.5 m/s^2), then holding 50."""
    return np.clip(80.0 * KMH - 1.0 * (t - 20.0), 50.0 * KMH, 80.0 * KMH)


def test_a_one_pedal_driver_lifts_off_for_a_moment_and_then_eases():
    """pedal_liftoff_min_s 0.9 s, pedal_liftoff_regen_nm 25 Nm: once the force the driver wants asks
    for more than 25 Nm of regeneration the foot leaves the accelerator for exactly 0.9 s (nine
    samples at zero) and comes back to its aim; it lifts off again only once that wish has ended
    (the full lift-off overdoes the slowing) and come back: a pulse every 2 s or so while it slows,
    none once it holds 50 km/h. The default driver eases to its aim and never rests at zero."""
    from evtorque.vehicle import load_vehicle_params

    car = load_vehicle_params("bmw_i3_60ah_calibrated")
    t = np.arange(0.0, 90.0, 0.1)
    v_target = _slowing(t)
    lifter = dataclasses.replace(DriverParams(), pedal_liftoff_regen_nm=25.0, pedal_liftoff_min_s=0.9)
    lifted = simulate_drive(t, v_target, vehicle=car, regen=True, driver=lifter, initial_soc_pct=60.0)
    eased = simulate_drive(t, v_target, vehicle=car, regen=True, initial_soc_pct=60.0)
    zero = (lifted["pedal_pct"] == 0.0).astype(int)
    starts = np.flatnonzero(np.diff(zero) == 1) + 1
    ends = np.flatnonzero(np.diff(zero) == -1) + 1
    assert 3 <= len(starts) <= 15 and len(ends) == len(starts)
    assert np.all((ends - starts >= 8) & (ends - starts <= 10))  # 0.9 s off each time
    assert 19.0 < t[starts[0]] < 21.0 and t[starts[-1]] < 52.0  # while slowing, not at 50 km/h
    assert np.all(starts[1:] - ends[:-1] >= 5)  # back on the pedal in between
    assert not (eased["pedal_pct"][(t > 19.0) & (t < 60.0)] == 0.0).any()
    assert _rmse(lifted, v_target) < 0.5


def test_no_lift_off_where_lifting_off_gives_no_regeneration(leaf):
    """The Leaf without regeneration only coasts at lift-off: the lift-off parameters change nothing."""
    t, v_target = synthetic_speed_trace(300.0, seed=4)
    lifter = dataclasses.replace(DriverParams(), pedal_liftoff_regen_nm=5.0, pedal_liftoff_min_s=0.9)
    a = simulate_drive(t, v_target, vehicle=leaf, driver=lifter)
    b = simulate_drive(t, v_target, vehicle=leaf)
    for name in a:
        np.testing.assert_array_equal(a[name], b[name])


def test_driver_files_name_the_file_and_the_field(tmp_path):
    from evtorque.vehicle.driver import available_drivers, load_driver_params

    assert "i3_drivers" in available_drivers() and load_driver_params("default") == DriverParams()
    i3 = load_driver_params("i3_drivers")
    assert i3.pedal_liftoff_min_s > 0.0 and i3.speed_gain_per_s > DriverParams().speed_gain_per_s
    good = tmp_path / "me.toml"
    good.write_text('name = "me"\n[driver]\nreaction_delay_s = 0.5\n')
    assert load_driver_params(good) == dataclasses.replace(DriverParams(), reaction_delay_s=0.5)
    cases = {"[driver]\nspeed_gain = 2\n": "field 'speed_gain' is not a driver parameter",
             "[driver]\nspeed_gain_per_s = -1\n": "field 'speed_gain_per_s' = -1; expected a number > 0",
             "speed_gain_per_s = 2\n": "no \\[driver\\] table",
             "[driver\n": "not valid TOML"}
    for text, message in cases.items():
        bad = tmp_path / "bad.toml"
        bad.write_text(text)
        with pytest.raises(DriverParamsError, match=f"bad.toml: .*{message}"):
            load_driver_params(bad)
    with pytest.raises(DriverParamsError, match="driver 'nobody': no file nobody.toml in vehicle/drivers"):
        load_driver_params("nobody")


def test_a_driver_file_says_how_its_driver_drives_the_sumo_ego(tmp_path):
    """A driver file's [ego] table (EgoStyle fields over the scenario's [ego]) comes back as it is
    written with the file it came from; the default driver and a file without one have none; a
    key a driver file does not hold, or an [ego] that is not a table, is named."""
    from evtorque.vehicle.driver import load_driver_ego, load_driver_params

    assert load_driver_ego(None) == ({}, "") and load_driver_ego("default") == ({}, "")
    assert load_driver_ego("i3_drivers")[0] == {"power_motorway_factor": 1.4}
    me = tmp_path / "me.toml"
    me.write_text('name = "me"\n[driver]\nreaction_delay_s = 0.5\n[ego]\ndriving_error_factor = 1.5\n')
    assert load_driver_ego(me) == ({"driving_error_factor": 1.5}, f"{me} [ego]")
    assert load_driver_params(me).reaction_delay_s == 0.5
    for text, message in {"[driver]\n[egoo]\na = 1\n": "unknown key 'egoo'; expected name, description, driver, ego",
                          "ego = 3\n[driver]\n": "ego = 3; expected a table"}.items():
        bad = tmp_path / "bad.toml"
        bad.write_text(text)
        with pytest.raises(DriverParamsError, match=f"bad.toml: {message}"):
            load_driver_params(bad) if "egoo" in text else load_driver_ego(bad)
