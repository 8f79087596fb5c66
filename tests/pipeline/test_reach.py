"""Reachable by a driver: hand calculations of which bins a road holds, and the roads of the data."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from evtorque.vehicle import parameters as vehicle_parameters
from evtorque.pipeline.coverage.grid import make_grid, pedal_map_range, reachable_region
from evtorque.pipeline.coverage.reach import KIND_CODE, driver_reach, hold_acceleration_mps2, road_envelope
from evtorque.vehicle import top_speed_mps
from evtorque.vehicle.constants import GRAVITY_MPS2
from evtorque.vehicle.parameters import load_vehicle_params

WIDTHS = (5.0, 25.0, 10.0)


@pytest.fixture(scope="module")
def leaf():
    return load_vehicle_params(Path(vehicle_parameters.__file__).parent / "params" / "leaf_2011.toml")


@pytest.fixture(scope="module")
def setup(leaf):
    grid = make_grid(WIDTHS, (100.0, leaf.motor_speed_max_radps, leaf.motor_torque_peak_nm))
    reach = reachable_region(grid, leaf)
    t_min, t_max, _ = pedal_map_range(grid, leaf)
    return grid, reach, t_min, t_max


def flat_roads(speed_mps):
    return road_envelope([np.zeros(3)], [np.full(3, speed_mps)], [np.full(3, speed_mps / 1.12)], top_speed_mps=60.0)


def accel_by_hand(torque_nm, speed_mps, grade_pct, car):
    """(T i eta / r - 1/2 rho cd A v^2 - m g (Crr cos + sin)) / m_eq, written out."""
    theta = math.atan(grade_pct / 100.0)
    force = torque_nm * car.gear_ratio * car.gear_efficiency / car.wheel_radius_m
    aero = 0.5 * car.air_density_kg_per_m3 * car.drag_coef * car.frontal_area_m2 * speed_mps ** 2
    rolling = car.mass_kg * GRAVITY_MPS2 * (car.rolling_resist_coef * math.cos(theta) + math.sin(theta))
    return (force - aero - rolling) / car.mass_equivalent_kg


def test_hold_acceleration_is_one_bin_width_per_dwell(setup, leaf):
    grid = setup[0]
    a_hold = hold_acceleration_mps2(grid, leaf, min_dwell_samples=3, sample_time_s=0.1)
    assert a_hold == pytest.approx(25.0 * leaf.wheel_radius_m / leaf.gear_ratio / 0.3)
    assert 3.0 < a_hold < 3.5


def test_flat_road_holds_cruise_and_part_pedal_accelerations_not_a_launch_at_peak_moment(setup, leaf):
    grid, reach, t_min, t_max = setup
    dr = driver_reach(grid, reach, t_min, t_max, leaf, flat_roads(45.0), top_speed_mps=float(top_speed_mps(leaf)),
                      min_dwell_samples=3)
    a_hold = dr.a_hold_mps2
    te = grid.edges[2]
    r_i = leaf.wheel_radius_m / leaf.gear_ratio
    # every reachable bin is classified, no other bin
    assert ((dr.kind >= 0) == reach).all()
    # a bin whose moment range holds the flat road load at its speed: steady, on the flat road
    j = int(np.searchsorted(grid.edges[1], 500.0, side="right")) - 1
    v_lo, v_hi = grid.edges[1][j] * r_i, grid.edges[1][j + 1] * r_i
    k = next(k for k in range(len(te) - 1)
             if accel_by_hand(te[k], v_hi, 0.0, leaf) <= 0.0 <= accel_by_hand(te[k + 1], v_lo, 0.0, leaf))
    p = int(np.flatnonzero(reach[:, j, k])[0])
    assert dr.kind[p, j, k] == KIND_CODE["steady"] and dr.grade_pct[p, j, k] == 0.0
    assert dr.accel_mps2[p, j, k] == 0.0
    # 100 Nm at 500 rad/s: an acceleration, held in passing, about as the hand formula says
    k100 = int(np.searchsorted(te, 100.0, side="right")) - 1
    p_full = np.flatnonzero(reach[:, j, k100])
    assert len(p_full) and (dr.kind[p_full, j, k100] == KIND_CODE["accelerate"]).all()
    a = dr.accel_mps2[p_full[0], j, k100]
    assert accel_by_hand(100.0, v_hi, 0.0, leaf) - 1e-6 <= a <= accel_by_hand(110.0, v_lo, 0.0, leaf) + 1e-6
    # the peak moment at 100-125 rad/s accelerates the car faster than a_hold on the flat: another
    # road is needed, a climb whose grade brings the lowest acceleration of the bin down to a_hold
    jl = int(np.searchsorted(grid.edges[1], 100.0, side="right")) - 1
    kt = len(te) - 2  # 270-280 Nm
    assert accel_by_hand(270.0, grid.edges[1][jl + 1] * r_i, 0.0, leaf) > a_hold
    bins = np.flatnonzero(reach[:, jl, kt])
    assert len(bins) and (dr.kind[bins, jl, kt] == KIND_CODE["needs_road"]).all()
    g_needed = dr.grade_pct[bins[0], jl, kt]
    g_hand = next(g / 2 for g in range(0, 61) if accel_by_hand(270.0, grid.edges[1][jl + 1] * r_i, g / 2, leaf) <= a_hold)
    assert g_needed == pytest.approx(g_hand, abs=0.51)
    assert 5.0 < g_needed < 15.0
    # with such a climb among the data's roads the same bins are held
    hilly = road_envelope([np.array([0.0, g_hand + 0.5])], [np.array([45.0, 20.0])], [np.array([40.0, 18.0])],
                          top_speed_mps=60.0)
    dr2 = driver_reach(grid, reach, t_min, t_max, leaf, hilly, top_speed_mps=float(top_speed_mps(leaf)),
                       min_dwell_samples=3)
    assert (dr2.kind[bins, jl, kt] == KIND_CODE["accelerate"]).all()
    assert dr2.needs_road.sum() < dr.needs_road.sum()


def test_speeds_above_the_roads_limits_need_a_faster_road(setup, leaf):
    grid, reach, t_min, t_max = setup
    dr = driver_reach(grid, reach, t_min, t_max, leaf, flat_roads(50 / 3.6 * 1.12), top_speed_mps=float(top_speed_mps(leaf)),
                      min_dwell_samples=3)
    r_i = leaf.wheel_radius_m / leaf.gear_ratio
    fast = grid.edges[1][:-1] * r_i > 50 / 3.6 * 1.12 + 0.01
    assert not dr.drivable[:, fast, :].any()
    needed = dr.speed_needed_kmh[:, fast, :][dr.needs_road[:, fast, :]]
    assert (needed[np.isfinite(needed)] > 50.0).all()
    assert np.isfinite(needed).mean() > 0.9  # NaN: the bins that also need more than the flat road


def test_road_envelope_from_limits_grades_and_cycles():
    env = road_envelope([np.array([0.0, 0.2, 5.1, 5.0]), np.zeros(4)],
                        [np.array([10.0, 12.0, 8.0, 9.0]), np.array([0.0, 20.0, 33.0, 2.0])],
                        [np.array([13.9, 13.9, 13.9, np.nan]), np.full(4, np.nan)], top_speed_mps=41.0)
    by_grade = dict(zip(env.grade_pct.tolist(), env.max_speed_mps.tolist()))
    assert by_grade[5.0] == pytest.approx(max(13.9 * 1.12, 9.0))  # 5.1 % classed at 5.0 %
    assert by_grade[0.0] == pytest.approx(33.0)                    # the cycle drove 33 m/s on the flat
    assert not env.generic
    nowhere = road_envelope([np.zeros(3)], [np.zeros(3)], [np.zeros(3)], top_speed_mps=41.0)
    assert nowhere.generic and nowhere.grade_pct.min() == -8.0 and nowhere.max_speed_mps.min() == 41.0
