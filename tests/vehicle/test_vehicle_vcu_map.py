"""The VCU of a measured car: a pedal map over pedal and speed, a pedal delay, a slow path, and
the replay of logged pedals and speeds through the same stage functions as a simulation."""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pytest

from evtorque.vehicle import (TraceError, VehicleParamsError, battery_state, load_vehicle_params,
                              pedal_torque_request_nm, replay_vcu, simulate_pedal, vehicle_params_dict,
                              vehicle_params_from_dict)

PEDAL = (0.0, 20.0, 100.0)
SPEED = (0.0, 10.0, 40.0)
TABLE = ((-80.0, -60.0, -30.0), (0.0, 0.0, 0.0), (250.0, 200.0, 100.0))


@pytest.fixture(scope="module")
def car():
    base = load_vehicle_params("bmw_i3_60ah")
    return dataclasses.replace(base, vcu_map_pedal_pct=PEDAL, vcu_map_speed_mps=SPEED, vcu_map_torque_nm=TABLE,
                               vcu_tip_in_rate_nm_per_s=1e6, vcu_tip_out_rate_nm_per_s=1e6, vcu_lash_torque_nm=0.0,
                               vcu_antijerk_time_constant_s=0.0, motor_time_constant_s=0.001)


def _omega(car, v):
    return np.atleast_1d(v) * car.gear_ratio / car.wheel_radius_m


def test_the_map_interpolates_bilinearly_between_its_knots(car):
    """60 % pedal at 25 m/s: halfway between 20 and 100 % and halfway between 10 and 40 m/s,
    (0 + 0 + 200 + 100) / 4 = 75 Nm; 10 % at 10 m/s: halfway from -60 to 0 = -30 Nm."""
    got = pedal_torque_request_nm(np.array([60.0, 10.0]), _omega(car, np.array([25.0, 10.0])), car)
    assert got == pytest.approx([75.0, -30.0], abs=1e-9)


def test_the_map_holds_beyond_its_last_knot_and_stays_within_the_envelope(car):
    """At 60 m/s the last column holds; full pedal at 35 m/s gives 116.7 Nm from the table, under
    the envelope P/omega (125 kW at 998 rad/s = 125.3 Nm)."""
    v = np.array([60.0, 35.0])
    got = pedal_torque_request_nm(np.array([0.0, 100.0]), _omega(car, v), car)
    env = min(car.motor_torque_peak_nm, car.motor_power_max_w / _omega(car, 35.0)[0])
    assert got[0] == pytest.approx(-30.0)
    assert got[1] == pytest.approx(min(200.0 + (100.0 - 200.0) * 25.0 / 30.0, env))


def test_lift_off_regenerates_without_the_regen_option(car):
    """The map's zero-pedal row is the car's one-pedal regeneration: the open-loop car coasting
    from 20 m/s at zero pedal sees -60 + (20 - 10) / 30 * 30 = -50 Nm at the start."""
    t = np.arange(0.0, 2.0, 0.1)
    out = simulate_pedal(t, np.zeros(t.size), vehicle=car, initial_speed_mps=20.0)
    assert out["torque_nm"][0] == pytest.approx(-50.0, abs=0.5)
    assert np.all(np.diff(out["vx_mps"]) < 0)


def test_the_pedal_delay_shifts_the_response(car):
    """A pedal step at t = 1 s: with vcu_delay_s = 0.3 the torque rises 0.3 s later, else the same."""
    t = np.arange(0.0, 4.0, 0.1)
    pedal = np.where(t >= 1.0, 60.0, 20.0)
    speed = np.full(t.size, 10.0)
    fast = replay_vcu(t, pedal, speed, vehicle=car)["torque_nm"]
    slow = replay_vcu(t, pedal, speed, vehicle=dataclasses.replace(car, vcu_delay_s=0.3))["torque_nm"]
    assert np.allclose(slow[3:], fast[:-3], atol=1e-6)
    assert fast[10] > 50.0 and slow[12] == pytest.approx(0.0, abs=1e-6)


def test_the_slow_path_keeps_the_steady_torque_and_lags_a_share_of_a_step(car):
    """Slow share 0.4 with 1 s: a step from 0 to 125 Nm reaches 125 (1 - 0.4 exp(-t / 1 s)),
    i.e. 106.6 Nm after 1 s, and 125 Nm in the end."""
    slow = dataclasses.replace(car, vcu_slow_share=0.4, vcu_slow_time_constant_s=1.0)
    t = np.arange(0.0, 12.0, 0.1)
    pedal = np.where(t >= 1.0, 60.0, 20.0)
    speed = np.full(t.size, 10.0)
    torque = replay_vcu(t, pedal, speed, vehicle=slow)["torque_nm"]
    step = 0.5 * (200.0 + 0.0)  # 60 % at 10 m/s: halfway between 0 and 200
    assert torque[20] == pytest.approx(step * (1.0 - 0.4 * math.exp(-1.0)), rel=0.01)
    assert torque[-1] == pytest.approx(step, rel=1e-3)


def test_the_slow_path_of_a_regenerative_demand_has_a_share_of_its_own(car):
    """Slow share 0.4 (1 s) for a drive demand, 0 for a regenerative one: 20 -> 0 % pedal at
    10 m/s asks -60 Nm and gets it at once; 20 -> 60 % asks 100 Nm and gets
    100 (1 - 0.4 exp(-1)) = 85.3 Nm after 1 s. With the regenerative share 0.4 too the lift-off
    lags the same way: -60 (1 - 0.4 exp(-1)) = -51.2 Nm after 1 s."""
    split = dataclasses.replace(car, vcu_slow_share=0.4, vcu_slow_share_regen=0.0, vcu_slow_time_constant_s=1.0)
    same = dataclasses.replace(split, vcu_slow_share_regen=0.4)
    t = np.arange(0.0, 12.0, 0.1)
    speed = np.full(t.size, 10.0)
    lift = np.where(t >= 1.0, 0.0, 20.0)
    press = np.where(t >= 1.0, 60.0, 20.0)
    assert replay_vcu(t, lift, speed, vehicle=split)["torque_nm"][20] == pytest.approx(-60.0, abs=0.01)
    assert replay_vcu(t, press, speed, vehicle=split)["torque_nm"][20] == pytest.approx(
        100.0 * (1.0 - 0.4 * math.exp(-1.0)), rel=0.01)
    assert replay_vcu(t, lift, speed, vehicle=same)["torque_nm"][20] == pytest.approx(
        -60.0 * (1.0 - 0.4 * math.exp(-1.0)), rel=0.01)


def test_a_file_without_the_regenerative_share_keeps_one_slow_path(car):
    """Vehicle files written before the split: the regenerative share is the slow share."""
    data = vehicle_params_dict(dataclasses.replace(car, vcu_slow_share=0.3, vcu_slow_share_regen=0.1))
    assert vehicle_params_from_dict(data).vcu_slow_share_regen == pytest.approx(0.1)
    del data["vcu_slow_share_regen"]
    assert vehicle_params_from_dict(data).vcu_slow_share_regen == pytest.approx(0.3)


def test_the_map_reads_a_lagged_speed_signal(car):
    """vcu_speed_time_constant_s = 0.5 s: at 60 % pedal the map gives 100 - 50 (v - 10) / 30 Nm
    between 10 and 40 m/s; a speed step from 10 to 40 m/s at t = 1 s reaches the map through
    v_map = 40 - 30 exp(-(t - 1) / 0.5), i.e. 29.0 m/s (68.3 Nm) 0.5 s after the step and
    38.0 m/s (53.4 Nm) after 1.5 s; without the lag the torque is 50 Nm at once."""
    lagged = dataclasses.replace(car, vcu_speed_time_constant_s=0.5)
    t = np.arange(0.0, 6.0, 0.1)
    pedal = np.full(t.size, 60.0)
    speed = np.where(t >= 1.0, 40.0, 10.0)
    speed[10] = 10.0  # the step between 1.0 and 1.1 s, as the replay interpolates inside a sample
    omega = _omega(car, speed)
    now = replay_vcu(t, pedal, speed, vehicle=car, omega_radps=omega)["torque_nm"]
    late = replay_vcu(t, pedal, speed, vehicle=lagged, omega_radps=omega)["torque_nm"]
    assert now[5] == pytest.approx(100.0, abs=0.01) and late[5] == pytest.approx(100.0, abs=0.01)
    assert now[12] == pytest.approx(50.0, abs=0.01)
    for k in (16, 26):  # 0.5 and 1.5 s after the step's end at 1.1 s (the ramp inside it: +-0.05 s)
        v_map = 40.0 - 30.0 * math.exp(-(t[k] - 1.05) / 0.5)
        assert late[k] == pytest.approx(100.0 - 50.0 * (v_map - 10.0) / 30.0, abs=0.5)
    assert late[-1] == pytest.approx(50.0, abs=0.1)


def test_a_replay_can_start_from_a_logs_own_torque(car):
    """A segment that starts mid-manoeuvre: with initial_torque_nm = 150 at 20 % pedal (0 Nm in
    the map) the torque decays from 150 Nm through the torque path (the anti-jerk filter, 0.1 s,
    and the motor, 1 ms: about 150 exp(-1) = 55 Nm after 0.1 s); without it, 0 Nm from the start."""
    path = dataclasses.replace(car, vcu_antijerk_time_constant_s=0.05)
    t = np.arange(0.0, 3.0, 0.1)
    pedal = np.full(t.size, 20.0)
    speed = np.full(t.size, 10.0)
    cold = replay_vcu(t, pedal, speed, vehicle=path)["torque_nm"]
    warm = replay_vcu(t, pedal, speed, vehicle=path, initial_torque_nm=150.0)["torque_nm"]
    assert np.allclose(cold, 0.0, atol=1e-9)
    assert 140.0 < warm[0] <= 150.0  # one internal step (10 ms) after the start
    assert 40.0 < warm[1] < 80.0 and abs(warm[-1]) < 0.1
    with pytest.raises(ValueError, match="initial_torque_nm"):
        replay_vcu(t, pedal, speed, vehicle=path, initial_torque_nm=float("nan"))


def test_replay_gives_the_simulations_torque_for_its_own_pedal_and_speed(car):
    """The replay runs the same stage functions: fed a simulated run's pedal and speed it gives
    that run's torque (within the interpolation of the speed inside a sample) and battery power."""
    real = dataclasses.replace(car, vcu_antijerk_time_constant_s=0.05, motor_time_constant_s=0.02, vcu_delay_s=0.1,
                               vcu_slow_share=0.3, vcu_slow_time_constant_s=0.7, vcu_speed_time_constant_s=0.5)
    t = np.arange(0.0, 40.0, 0.1)
    pedal = np.clip(40.0 + 30.0 * np.sin(t / 3.0), 0.0, 100.0)
    sim = simulate_pedal(t, pedal, vehicle=real, initial_speed_mps=5.0)
    rep = replay_vcu(t, sim["pedal_pct"], sim["vx_mps"], vehicle=real, omega_radps=sim["omega_radps"])
    assert np.max(np.abs(rep["torque_nm"] - sim["torque_nm"])) < 0.1  # Nm, of 30-130 Nm
    assert np.max(np.abs(rep["battery_power_w"] - sim["battery_power_w"])) < 0.01 * np.max(np.abs(sim["battery_power_w"]))


SLOW_PART = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (100.0, 80.0, 40.0))  # 40 % of the full-pedal row


def test_the_maps_slow_part_lags_through_the_slow_path(car):
    """A slow part of 40 % of the full-pedal row (1 s): 20 -> 60 % pedal at 10 m/s asks 100 Nm of
    which 0.5 x 80 = 40 Nm come through the slow path, 100 - 40 exp(-1) = 85.3 Nm after 1 s and
    100 Nm in the end; a lift-off (no slow part at 0-20 %) gets its -60 Nm at once. Held at
    constant pedal and speed the part adds nothing (the steady request is the map's)."""
    slow = dataclasses.replace(car, vcu_slow_time_constant_s=1.0, vcu_map_slow_torque_nm=SLOW_PART)
    t = np.arange(0.0, 12.0, 0.1)
    speed = np.full(t.size, 10.0)
    press = replay_vcu(t, np.where(t >= 1.0, 60.0, 20.0), speed, vehicle=slow)["torque_nm"]
    assert press[20] == pytest.approx(100.0 - 40.0 * math.exp(-1.0), rel=0.01)
    assert press[-1] == pytest.approx(100.0, abs=0.01)
    lift = replay_vcu(t, np.where(t >= 1.0, 0.0, 20.0), speed, vehicle=slow)["torque_nm"]
    assert lift[20] == pytest.approx(-60.0, abs=0.01)
    held = replay_vcu(t, np.full(t.size, 60.0), speed, vehicle=slow)["torque_nm"]
    assert np.allclose(held, 100.0, atol=1e-9)


def test_a_simulation_runs_the_maps_slow_part_as_the_replay(car):
    """The same stage functions in a drive and in its replay, with the map's slow part."""
    real = dataclasses.replace(car, vcu_antijerk_time_constant_s=0.05, motor_time_constant_s=0.02, vcu_delay_s=0.1,
                               vcu_slow_time_constant_s=0.7, vcu_speed_time_constant_s=0.5,
                               vcu_map_slow_torque_nm=SLOW_PART)
    t = np.arange(0.0, 40.0, 0.1)
    pedal = np.clip(40.0 + 30.0 * np.sin(t / 3.0), 0.0, 100.0)
    sim = simulate_pedal(t, pedal, vehicle=real, initial_speed_mps=5.0)
    plain = simulate_pedal(t, pedal, vehicle=dataclasses.replace(real, vcu_map_slow_torque_nm=()),
                           initial_speed_mps=5.0)
    rep = replay_vcu(t, sim["pedal_pct"], sim["vx_mps"], vehicle=real, omega_radps=sim["omega_radps"])
    assert np.max(np.abs(rep["torque_nm"] - sim["torque_nm"])) < 0.1
    assert np.max(np.abs(plain["torque_nm"] - sim["torque_nm"])) > 2.0  # the parts do act


# two parts of the full-pedal row, 30 % through 0.5 s and 20 % through 2 s
TWO_PARTS = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (75.0, 60.0, 30.0),
             (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (50.0, 40.0, 20.0))


def test_each_slow_part_lags_through_a_path_of_its_own(car):
    """Two parts (30 % of the full-pedal row through 0.5 s, 20 % through 2 s): 20 -> 60 % pedal at
    10 m/s asks 100 Nm, of which 0.5 x 60 = 30 Nm and 0.5 x 40 = 20 Nm come late. The pedal is
    linear between samples, so the step's middle is at 0.95 s: at 2 s, 1.05 s later,
    100 - 30 exp(-2.1) - 20 exp(-0.525) = 84.50 Nm; 100 Nm in the end; held, exactly the map. The
    first part alone, through vcu_slow_time_constant_s, is the one-part file of the same car."""
    two = dataclasses.replace(car, vcu_map_slow_torque_nm=TWO_PARTS, vcu_map_slow_time_constants_s=(0.5, 2.0))
    t = np.arange(0.0, 30.0, 0.1)
    speed = np.full(t.size, 10.0)
    press = replay_vcu(t, np.where(t >= 1.0, 60.0, 20.0), speed, vehicle=two)["torque_nm"]
    assert press[20] == pytest.approx(100.0 - 30.0 * math.exp(-2.1) - 20.0 * math.exp(-0.525), rel=0.002)
    assert press[-1] == pytest.approx(100.0, abs=0.01)
    held = replay_vcu(t, np.full(t.size, 60.0), speed, vehicle=two)["torque_nm"]
    assert np.allclose(held, 100.0, atol=1e-9)
    one = dataclasses.replace(car, vcu_map_slow_torque_nm=TWO_PARTS[:3], vcu_map_slow_time_constants_s=(0.5,))
    same = dataclasses.replace(car, vcu_map_slow_torque_nm=TWO_PARTS[:3], vcu_slow_time_constant_s=0.5)
    pedal = np.clip(40.0 + 30.0 * np.sin(t / 2.0), 0.0, 100.0)
    assert np.array_equal(replay_vcu(t, pedal, speed, vehicle=one)["torque_nm"],
                          replay_vcu(t, pedal, speed, vehicle=same)["torque_nm"])


def test_a_simulation_runs_several_slow_parts_as_the_replay(car):
    real = dataclasses.replace(car, vcu_antijerk_time_constant_s=0.05, motor_time_constant_s=0.02, vcu_delay_s=0.1,
                               vcu_speed_time_constant_s=0.5, vcu_map_slow_torque_nm=TWO_PARTS,
                               vcu_map_slow_time_constants_s=(0.5, 2.0))
    t = np.arange(0.0, 40.0, 0.1)
    pedal = np.clip(40.0 + 30.0 * np.sin(t / 3.0), 0.0, 100.0)
    sim = simulate_pedal(t, pedal, vehicle=real, initial_speed_mps=5.0)
    rep = replay_vcu(t, sim["pedal_pct"], sim["vx_mps"], vehicle=real, omega_radps=sim["omega_radps"])
    assert np.max(np.abs(rep["torque_nm"] - sim["torque_nm"])) < 0.1


@pytest.mark.parametrize("taus, table, expected", [
    ([0.5, 2.0], SLOW_PART, "2 x 3 rows of 3 values"),
    ([0.5, 2.0, 1.0, 3.0, 4.0], SLOW_PART * 5, "at most 4 time constants"),
    ([0.5, 0.001], TWO_PARTS, "time constants of 0.01-10 s"),
    ([0.5], (), "no time constants without their tables"),
])
def test_bad_slow_parts_are_refused_by_name(car, taus, table, expected):
    d = vehicle_params_dict(car)
    d["vcu_map_slow_time_constants_s"] = taus
    d["vcu_map_slow_torque_nm"] = [list(row) for row in table]
    with pytest.raises(VehicleParamsError, match=r"<dict>: field 'vcu_map_slow_(time_constants_s|torque_nm)'.*"
                       + re.escape(expected)):
        vehicle_params_from_dict(d)


def test_several_slow_parts_survive_a_vehicle_file(car, tmp_path):
    from evtorque.vehicle.parameters import vehicle_params_toml

    two = dataclasses.replace(car, vcu_map_slow_torque_nm=TWO_PARTS, vcu_map_slow_time_constants_s=(0.5, 2.0))
    path = tmp_path / "two.toml"
    path.write_text(vehicle_params_toml(two))
    assert load_vehicle_params(str(path)) == two


@pytest.mark.parametrize("field, value, expected", [
    ("vcu_map_slow_torque_nm", [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]], "3 rows of 3 values"),
    ("vcu_map_slow_torque_nm", [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [600.0, 0.0, 0.0]], "at most 2 x"),
    ("vcu_map_slow_torque_nm", [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, "x", 0.0]], "finite numbers"),
])
def test_a_bad_slow_part_is_refused_by_name(car, field, value, expected):
    d = vehicle_params_dict(dataclasses.replace(car, vcu_map_slow_torque_nm=SLOW_PART))
    d[field] = value
    with pytest.raises(VehicleParamsError, match=rf"<dict>: field '{field}'.*{re.escape(expected)}"):
        vehicle_params_from_dict(d)


def test_a_slow_part_needs_a_map():
    d = vehicle_params_dict(load_vehicle_params("leaf_2011"))
    d["vcu_map_slow_torque_nm"] = [[1.0]]
    with pytest.raises(VehicleParamsError, match="vcu_map_slow_torque_nm.*without a measured map"):
        vehicle_params_from_dict(d)


@pytest.mark.parametrize("field, value, expected", [
    ("vcu_map_torque_nm", [[-80.0, -60.0, -30.0], [0.0, 0.0, 0.0]], "3 rows"),
    ("vcu_map_torque_nm", [[-80.0, -60.0, -30.0], [0.0, -70.0, 0.0], [250.0, 200.0, 100.0]], "non-decreasing in the pedal"),
    ("vcu_map_torque_nm", [[-80.0, -60.0, -30.0], [0.0, 0.0, 0.0], [300.0, 200.0, 100.0]], "at most motor_torque_peak_nm"),
    ("vcu_map_pedal_pct", [0.0, 20.0, 90.0], "from 0 to 100"),
    ("vcu_map_speed_mps", [0.0, 10.0, 5.0], "strictly increasing speed knots"),
    ("vcu_delay_s", 2.0, "in [0, 1] (CAN and VCU take 10-200 ms"),
    ("vcu_slow_share", 1.0, "in [0, 1)"),
])
def test_bad_maps_and_filters_are_refused_by_name(car, field, value, expected):
    d = vehicle_params_dict(car)
    d[field] = value
    with pytest.raises(VehicleParamsError, match=rf"<dict>: field '{field}'.*{re.escape(expected)}"):
        vehicle_params_from_dict(d)


def test_a_file_without_the_new_fields_loads_as_before():
    """The optional fields default to the car as it was: no delay, no slow path, no map."""
    leaf = load_vehicle_params("leaf_2011")
    assert (leaf.vcu_delay_s, leaf.vcu_slow_share, leaf.vcu_map_pedal_pct) == (0.0, 0.0, ())


def test_the_replay_holds_regeneration_to_the_battery_at_the_logged_charge(car):
    """The i3 pack (96 cells, 1 mOhm each, no ceiling of its own: the OCV at 100 %, 403.2 V) at 99 %
    SOC: OCV 96 x 4.1872 = 401.97 V, so the charge current may reach (403.2 - 401.97) / 0.096 =
    12.8 A, 5,161 W at the terminals. The lift-off's -60 Nm at 10 m/s (17 kW) is held to what
    that leaves the motor; at 50 % SOC, and where the charge is not logged (NaN), it is not."""
    t = np.arange(0.0, 6.0, 0.1)
    pedal = np.where(t >= 1.0, 0.0, 20.0)
    speed = np.full(t.size, 10.0)
    omega = 10.0 * car.gear_ratio / car.wheel_radius_m
    full = battery_state(99.0, omega, 0.0, car)
    assert full["charge_limit_w"] == pytest.approx((403.2 - 96 * 4.1872) / 0.096 * 403.2, rel=1e-6)
    held = replay_vcu(t, pedal, speed, vehicle=car, soc_pct=np.full(t.size, 99.0))["torque_nm"]
    assert held[-1] == pytest.approx(float(full["torque_min_nm"]), rel=1e-9) and held[-1] > -30.0
    for soc in (np.full(t.size, 50.0), np.full(t.size, np.nan), None):
        assert replay_vcu(t, pedal, speed, vehicle=car, soc_pct=soc)["torque_nm"][-1] == pytest.approx(-60.0, abs=0.01)
    with pytest.raises(TraceError, match="soc_pct"):
        replay_vcu(t, pedal, speed, vehicle=car, soc_pct=np.full(t.size, 120.0))
