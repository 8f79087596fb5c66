"""The whole default lap (rwd_loop, seed 0) end to end: what the paper's route data must show."""

import pandas as pd
import pytest

from evtorque.pipeline.jobs.generate import cycle, generate
from evtorque.vehicle import load_vehicle_params, torque_envelope_nm


@pytest.fixture(scope="module")
def lap(tmp_path_factory):
    out = tmp_path_factory.mktemp("lap") / "lap"
    summary = generate("rwd_loop", 0, out)
    return summary, pd.read_parquet(out / "dataset.parquet")


def _onsets(mask: pd.Series) -> pd.Series:
    return mask & ~mask.shift(fill_value=False)


def test_lap_length_duration_and_route(lap):
    summary, df = lap
    assert 5040 <= summary["duration_s"] <= 6160  # 5600 s +/- 10 %
    assert abs(len(df) - 56_000) <= 5_600
    assert 80_000 <= summary["distance_m"] <= 130_000
    assert summary["elevation_min_m"] == pytest.approx(115.0, abs=3.0) and summary["elevation_max_m"] > 400.0
    assert summary["teleports"] == 0 and summary["collisions"] == 0
    assert summary["traffic_light_stops"] >= 8
    assert all(summary["road_class_share"][c] > 0.15 for c in ("urban", "suburban", "highway"))


def test_pedal_moment_and_speed_cover_the_car(lap):
    summary, df = lap
    car = load_vehicle_params("leaf_2011")
    full = _onsets(df["pedal_pct"] > 99.5)
    assert (full & (df["omega_radps"] < 150)).sum() >= 2, "full pedal at low speed (launches)"
    assert (full & (df["omega_radps"] > 400)).sum() >= 2, "full pedal at high speed (merges, kick-downs)"
    share = df["torque_nm"] / torque_envelope_nm(df["omega_radps"].to_numpy(), car)
    low, high = df["omega_radps"] < 150, df["omega_radps"] > car.base_speed_radps * 1.5
    assert share[low].max() > 0.98, "moment reaches T_peak at low speed"
    assert share[high].max() > 0.98, "moment reaches the power hyperbola at high speed"
    assert df["omega_radps"].min() == pytest.approx(0.0, abs=0.01)
    assert df["omega_radps"].max() >= 0.9 * car.motor_speed_max_radps
    assert summary["tracking_rmse_mps"] < 1.0


def test_motorway_cycle_reaches_less_than_the_route(lap, tmp_path):
    summary, _ = lap
    mw = cycle("artemis-motorway130", tmp_path / "mw")
    assert mw["pedal_max_pct"] < summary["pedal_max_pct"]
    assert mw["torque_max_nm"] < summary["torque_max_nm"]
    assert mw["tracking_rmse_mps"] < 1.0


def test_the_ego_drives_as_people_do_by_the_rde_yardsticks(lap):
    """Human-like driving: RDE dynamics valid in every speed bin, speed never held flat for long."""
    summary, _ = lap
    realism = summary["realism"]
    for name in ("urban", "rural", "motorway"):
        b = realism["dynamics"][name]
        assert b["valid"], (name, b)
        assert b["va_pos95_m2ps3"] <= b["va_pos95_max_m2ps3"] and b["rpa_mps2"] >= b["rpa_min_mps2"]
    human = realism["human"]
    # the cruise-control ego of before held |a| < 0.05 m/s2 for 76 % of its moving time;
    # real-world cycles 4-16 %
    assert human["steady_share_pct"] < 25.0
    # people drive near the limit, some over it: a few percent of the time more than 10 % over
    assert 0.5 < human["above_limit_share_pct"] < 15.0
    assert summary["tracking_rmse_mps"] < 0.5


def _passes_with_margin(physics: dict) -> None:
    limits = physics["limits"]
    assert physics["ok"] and physics["failures"] == []
    assert physics["tracking_rmse_mps"] < 0.3 * limits["tracking_rmse_max_mps"]
    assert physics["behind_longest_s"] < 0.2 * limits["behind_max_s"]
    assert physics["stall_longest_s"] < 0.2 * limits["stall_max_s"]
    assert abs(physics["distance_ratio"] - 1.0) < 0.1 * limits["distance_tolerance"]
    assert max(abs(physics["accel_min_mps2"]), physics["accel_max_mps2"]) < 0.6 * limits["accel_max_mps2"]
    assert max(abs(physics["target_accel_min_mps2"]), physics["target_accel_max_mps2"]) < 0.7 * limits["accel_max_mps2"]
    assert all(g < 0.5 * limits["grade_pct"][c] for c, g in physics["max_abs_grade_pct_by_class"].items())
    # the Leaf's battery (90 kW for an 80 kW motor) never holds it back, and the lap leaves charge
    assert physics["battery_limited_s"] == 0.0 and physics["battery_empty_from_s"] is None
    assert physics["soc_min_pct"] > 15.0 and physics["terminal_voltage_min_v"] > 96 * 3.2


def test_the_lap_and_the_four_cycles_pass_the_physics_check_with_margin(lap, tmp_path):
    """The thresholds of pipeline.dataset.checks sit far above what the normal datasets show."""
    from evtorque.pipeline.cycles import CYCLE_NAMES

    _passes_with_margin(lap[0]["physics"])
    for name in CYCLE_NAMES:
        _passes_with_margin(cycle(name, tmp_path / name)["physics"])
