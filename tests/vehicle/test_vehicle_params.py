"""Vehicle parameter files: published figures, derived values, round trips, clear errors."""

import dataclasses
import json
import math
import re
from pathlib import Path

import pytest

from evtorque import vehicle
from evtorque.vehicle import VehicleParamsError, load_vehicle_params, vehicle_params_dict, vehicle_params_from_dict

PARAMS_DIR = Path(vehicle.__file__).parent / "params"


def test_default_is_the_2011_leaf_with_its_published_figures():
    p = load_vehicle_params()
    assert vehicle.DEFAULT_VEHICLE == "leaf_2011" == p.name
    assert (p.motor_power_max_w, p.motor_torque_peak_nm) == (80000.0, 280.0)
    assert (p.gear_ratio, p.motor_speed_max_rpm) == (7.9377, 10390.0)
    assert (p.tyre_width_mm, p.tyre_aspect_pct, p.rim_diameter_in) == (205.0, 55.0, 16.0)
    assert 1500.0 <= p.mass_kg <= 1540.0
    assert p.battery_cells_series * p.battery_cells_parallel == 192
    assert p.driven_axle == "front"


def test_derived_values_of_the_leaf_by_hand(leaf):
    # 205/55 R16: 16 in rim / 2 + 205 mm x 55 % = 0.2032 + 0.11275 m
    assert leaf.tyre_unloaded_radius_m == pytest.approx(0.31595, abs=1e-6)
    assert leaf.wheel_radius_m == pytest.approx(0.31595 * leaf.rolling_radius_factor, rel=1e-9)
    assert leaf.motor_speed_max_radps == pytest.approx(10390 * 2 * math.pi / 60)
    assert leaf.base_speed_radps == pytest.approx(80000 / 280)
    # 24 kWh pack, about 360 V nominal (published)
    assert 23.0 <= leaf.battery_energy_kwh <= 25.0
    assert 350.0 <= leaf.battery_nominal_voltage_v <= 370.0
    assert leaf.battery_resistance_ohm == pytest.approx(leaf.battery_cell_resistance_ohm * 96 / 2)
    # rotating masses add a few percent of equivalent mass
    assert 1.02 < leaf.mass_equivalent_kg / leaf.mass_kg < 1.08


def test_second_car_is_the_150kw_compact(compact):
    assert (compact.motor_power_max_w, compact.motor_torque_peak_nm) == (150000.0, 360.0)
    assert compact.driven_axle == "rear"
    assert vehicle.available_vehicles() == ["bmw_i3_60ah", "bmw_i3_60ah_calibrated", "compact_150kw", "leaf_2011"]


def test_path_and_name_give_the_same_parameters(leaf):
    assert load_vehicle_params(PARAMS_DIR / "leaf_2011.toml") == leaf
    assert load_vehicle_params(str(PARAMS_DIR / "leaf_2011.toml")) == leaf


def test_dict_is_json_and_round_trips(leaf, compact):
    for p in (leaf, compact):
        d = vehicle_params_dict(p)
        again = vehicle_params_from_dict(json.loads(json.dumps(d)))
        assert again == p
        assert set(d) == {f.name for f in dataclasses.fields(p)}


@pytest.mark.parametrize("name", ["leaf_2011", "compact_150kw"])
def test_every_number_in_the_shipped_files_has_a_source_comment(name):
    for line in (PARAMS_DIR / f"{name}.toml").read_text().splitlines():
        if re.match(r"^\w+ = [-0-9.]+", line) and not line.startswith("battery_ocv"):
            field = line.split()[0]
            assert "#" in line, f"{name}: {field} has no source comment"


def _write_modified(tmp_path, pattern, replacement, name="bad.toml"):
    text = (PARAMS_DIR / "leaf_2011.toml").read_text()
    new, count = re.subn(pattern, replacement, text, count=1, flags=re.MULTILINE)
    assert count == 1, pattern
    path = tmp_path / name
    path.write_text(new)
    return path


@pytest.mark.parametrize(
    ("pattern", "replacement", "field", "expected"),
    [
        (r"^mass_kg = .*$", "mass_kg = -5.0", "mass_kg", "in [200, 80000]"),
        (r"^gear_efficiency = .*$", "gear_efficiency = 1.5", "gear_efficiency", "in [0.8, 1]"),
        (r"^wheel_inertia_kg_m2 = .*$", "wheel_inertia_kg_m2 = -0.1", "wheel_inertia_kg_m2", "in [0.05, 50]"),
        (r"^gear_ratio = .*$", "gear_ratio = 0", "gear_ratio", "in [1, 50]"),
        (r"^motor_torque_peak_nm = .*$", 'motor_torque_peak_nm = "280"', "motor_torque_peak_nm", "finite number"),
        (r"^driven_axle = .*$", 'driven_axle = "middle"', "driven_axle", "'front' or 'rear'"),
        (r"^battery_cells_series = .*$", "battery_cells_series = 0", "battery_cells_series", "integer in [10, 400]"),
        (r"^battery_ocv_cell_v = .*$", "battery_ocv_cell_v = [3.0, 3.1]", "battery_ocv_cell_v", "as many"),
        (r"^battery_ocv_soc_pct = .*$", "battery_ocv_soc_pct = [0.0, 5.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, "
         "70.0, 80.0, 95.0, 90.0]", "battery_ocv_soc_pct", "strictly increasing"),
        (r"^tyre_shape_coef = .*$", "tyre_shape_coef = 2.5", "tyre_shape_coef", "(1, 2)"),
        (r"^vcu_creep_torque_nm = .*$", "vcu_creep_torque_nm = 400.0", "vcu_creep_torque_nm", "at most"),
    ],
)
def test_bad_values_name_file_and_field(tmp_path, pattern, replacement, field, expected):
    path = _write_modified(tmp_path, pattern, replacement)
    with pytest.raises(VehicleParamsError) as info:
        load_vehicle_params(path)
    message = str(info.value)
    assert str(path) in message and repr(field) in message and expected in message
    assert "\n" not in message
    assert isinstance(info.value, ValueError)


def test_missing_unknown_and_duplicate_fields(tmp_path):
    missing = _write_modified(tmp_path, r"^drag_coef = .*$", "", "missing.toml")
    with pytest.raises(VehicleParamsError, match=r"missing\.toml: field 'drag_coef' is missing"):
        load_vehicle_params(missing)
    unknown = _write_modified(tmp_path, r"^drag_coef = (.*)$", r"drag_coef = \1\ncd = 0.3", "unknown.toml")
    with pytest.raises(VehicleParamsError, match=r"unknown\.toml: unknown field 'cd'"):
        load_vehicle_params(unknown)
    twice = _write_modified(tmp_path, r"^\[vcu\]$", "[vcu]\nmass_kg = 1000.0", "twice.toml")
    with pytest.raises(VehicleParamsError, match=r"twice\.toml: field 'mass_kg' appears twice"):
        load_vehicle_params(twice)


def test_unreadable_files_and_unknown_names(tmp_path):
    broken = tmp_path / "broken.toml"
    broken.write_text("mass_kg = = 3\n")
    with pytest.raises(VehicleParamsError, match=r"broken\.toml: not valid TOML"):
        load_vehicle_params(broken)
    with pytest.raises(VehicleParamsError, match=r"nowhere\.toml: file not found"):
        load_vehicle_params(tmp_path / "nowhere.toml")
    with pytest.raises(VehicleParamsError, match=r"vehicle 'tesla': no file tesla\.toml.*leaf_2011"):
        load_vehicle_params("tesla")


def test_from_dict_checks_like_the_file_loader(leaf):
    d = vehicle_params_dict(leaf)
    d["rolling_resist_coef"] = float("nan")
    with pytest.raises(VehicleParamsError, match=r"<dict>: field 'rolling_resist_coef' = nan; expected a finite"):
        vehicle_params_from_dict(d)


def test_every_field_has_a_validation_rule():
    from evtorque.vehicle import bounds, parameters

    checked = (set(bounds.BOUNDS) | parameters._STR_FIELDS | parameters._INT_FIELDS | parameters._TUPLE_FIELDS
               | parameters._MAP_AXES | parameters._MAP_TABLES | {parameters._SLOW_TAUS} | set(parameters._CHARGE_TABLE))
    assert checked == {f.name for f in dataclasses.fields(vehicle.VehicleParams)}
    # every number has a bound with a reason, and every bound is a finite range or a sign
    for name, bound in {**bounds.BOUNDS, **bounds.INT_BOUNDS}.items():
        assert bound.reason and bound.lo < bound.hi and math.isfinite(bound.lo), name


# ---- physical bounds (issue 27, item 7) --------------------------------------------------------
# (changes to the Leaf, the field the message names, a piece of what it expects)
_UNPHYSICAL = [
    # the cases of the issue: each was accepted and driven
    ({"battery_cell_capacity_ah": 0.001}, "battery_cell_capacity_ah", "in [1, 500] (from an 18650 cell"),
    ({"battery_cell_resistance_ohm": 100.0}, "battery_cell_resistance_ohm", "in [5e-05, 0.2]"),
    ({"motor_power_max_w": 1e12}, "motor_power_max_w", "in [1000, 2000000]"),
    ({"motor_torque_peak_nm": 1e7}, "motor_torque_peak_nm", "in [10, 10000]"),
    ({"tyre_friction_coef": 50.0}, "tyre_friction_coef", "in [0.5, 1.6] (peak friction on dry asphalt"),
    ({"cg_height_m": 2.69}, "cg_height_m", "in [0.2, 2.5]"),
    ({"name": ""}, "name", "a non-empty name"),
    ({"name": "leaf\n2011"}, "name", "without control characters (found U+000A)"),
    # the rest of the family
    ({"description": "a car\x00"}, "description", "without control characters (found U+0000)"),
    ({"name": "../../etc/car"}, "name", "without / or \\"),
    ({"mass_kg": 1.52e6}, "mass_kg", "a 74 t truck combination"),
    ({"rolling_resist_coef": 0.5}, "rolling_resist_coef", "in [0.002, 0.05]"),
    ({"air_density_kg_per_m3": 12.0}, "air_density_kg_per_m3", "in [0.6, 1.6]"),
    ({"gear_ratio": 500.0}, "gear_ratio", "in [1, 50]"),
    ({"motor_speed_max_rpm": 1e6}, "motor_speed_max_rpm", "in [1000, 30000]"),
    ({"motor_time_constant_s": 30.0}, "motor_time_constant_s", "in [0.001, 0.5]"),
    ({"aux_power_w": 1e6}, "aux_power_w", "in [0, 50000]"),
    ({"brake_decel_max_mps2": 95.0}, "brake_decel_max_mps2", "in [3, 15]"),
    ({"vcu_speed_limiter_mps": 416.67}, "vcu_speed_limiter_mps", "in [5, 120]"),
    ({"vcu_tip_in_rate_nm_per_s": 1e9}, "vcu_tip_in_rate_nm_per_s", "in [10, 1000000]"),
    ({"vcu_slow_time_constant_s": 100.0}, "vcu_slow_time_constant_s", "in [0.01, 10]"),
    ({"battery_cells_parallel": 1000}, "battery_cells_parallel", "an integer in [1, 200]"),
    ({"battery_cell_voltage_min_v": 0.0}, "battery_cell_voltage_min_v", "in [1, 3.5]"),
    ({"battery_ocv_cell_v": [30.0, 34.5, 35.5, 36.4, 37.0, 37.5, 38.0, 38.6, 39.2, 39.9, 40.6, 41.2]},
     "battery_ocv_cell_v", "cell voltages in [1.5, 4.5]"),
    # bounds against other fields
    ({"cg_height_m": 1.5}, "cg_height_m", "less than 1.13 m (at the tyres' full grip an axle would lift"),
    ({"motor_power_max_w": 400000.0}, "motor_power_max_w", "the motor reaches its power below its top speed"),
    ({"motor_loss_torque2_w_per_nm2": 9.0}, "motor_loss_torque2_w_per_nm2", "at most 0.5102 (a loss of half"),
    ({"motor_loss_speed2_w_per_radps2": 0.1}, "motor_loss_speed2_w_per_radps2", "at the top motor speed"),
    ({"vcu_lash_torque_nm": 500.0}, "vcu_lash_torque_nm", "at most 280"),
    ({"vcu_limiter_gain_nm_per_mps": 2.0}, "vcu_limiter_gain_nm_per_mps", "at least 6.72"),
    ({"battery_cells_series": 400}, "battery_cells_series", "a pack of at most 1500 V (here 1648 V when full"),
    ({"battery_cells_parallel": 1, "battery_cell_capacity_ah": 1.0}, "battery_cell_capacity_ah",
     "a pack of 1-2000 kWh (here 0.364 kWh"),
    ({"battery_cell_voltage_min_v": 3.2}, "battery_cell_voltage_min_v", "at most the cell's open-circuit voltage at "
                                                                         "0 % SOC, 3 V"),
    ({"vcu_map_pedal_pct": [0.0, 100.0], "vcu_map_speed_mps": [0.0, 200.0], "vcu_map_torque_nm": [[0.0, 0.0],
                                                                                                   [280.0, 100.0]]},
     "vcu_map_speed_mps", "speed knots up to 120 m/s"),
]


@pytest.mark.parametrize(("changes", "field", "expected"), _UNPHYSICAL, ids=[c[1] for c in _UNPHYSICAL])
def test_unphysical_values_are_refused_with_the_field_and_the_reason(leaf, changes, field, expected):
    d = {**vehicle_params_dict(leaf), **changes}
    with pytest.raises(VehicleParamsError) as info:
        vehicle_params_from_dict(d, source="car.toml")
    message = str(info.value)
    assert message.startswith(f"car.toml: field {field!r} = ") and expected in message, message
    assert "\n" not in message


def test_the_built_in_cars_are_within_the_bounds_and_their_edges_hold():
    """Every shipped file loads; the bounds' own ends are accepted (they are real vehicles)."""
    from evtorque.vehicle.bounds import BOUNDS

    cars = [load_vehicle_params(name) for name in vehicle.available_vehicles()]
    assert len(cars) == 4
    leaf = cars[-1]
    for field in ("mass_kg", "tyre_friction_coef", "drag_coef", "brake_decel_max_mps2", "aux_power_w"):
        for end in (BOUNDS[field].lo, BOUNDS[field].hi):
            assert getattr(vehicle_params_from_dict({**vehicle_params_dict(leaf), field: end}), field) == end
    assert all(car.battery_cell_voltage_min_v == 2.5 for car in cars)  # the default cut-off of lithium-ion cells
