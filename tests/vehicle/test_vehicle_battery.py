"""The battery's own limits against hand calculations: what its internal resistance allows (the
maximum-power point OCV^2 / 4R, the cells' cut-off voltage under load), the state of charge
held within 0..100 % (nothing out of an empty battery, nothing into a full one)."""

import dataclasses

import numpy as np
import pytest

from evtorque.vehicle import battery_state, simulate_drive, simulate_pedal
from evtorque.vehicle.simulate import simulate_drive_energy

# the Leaf's pack at 50 % SOC: 96 cells of 3.80 V in series, 2 in parallel of 2 mOhm each
OCV_50 = 96 * 3.80  # 364.8 V
R_PACK = 0.002 * 96 / 2  # 0.096 Ohm


def _motorway(n_s=1000.0):
    t = np.arange(0.0, n_s, 0.1)
    return t, np.clip(t / 10.0, 0.0, 33.0)  # up to 120 km/h, then hold it


def test_the_rating_binds_for_the_leaf(leaf):
    s = battery_state(50.0, 0.0, 0.0, leaf)
    assert s["ocv_v"] == pytest.approx(OCV_50)
    assert s["discharge_limit_w"] == 90000.0 and s["charge_limit_w"] == 30000.0


def test_the_cut_off_voltage_binds_before_the_maximum_power_point(leaf):
    """2.5 V per cell = 240 V, above OCV / 2 = 182.4 V: the current stops at (364.8 - 240) / 0.096
    = 1300 A, where the terminals give 240 V x 1300 A = 312 kW."""
    car = dataclasses.replace(leaf, battery_discharge_power_max_w=2e6)
    s = battery_state(50.0, 0.0, 312000.0, car)
    assert s["discharge_limit_w"] == pytest.approx(312000.0, rel=1e-12)
    assert s["terminal_voltage_v"] == pytest.approx(240.0, rel=1e-9)


def test_the_maximum_power_point_of_the_internal_resistance(leaf):
    """With a cut-off below OCV / 2 the pack gives at most OCV^2 / 4R = 364.8^2 / 0.384 = 346,560 W,
    at half its OCV."""
    car = dataclasses.replace(leaf, battery_discharge_power_max_w=2e6, battery_cell_voltage_min_v=1.0)
    s = battery_state(50.0, 0.0, 346560.0, car)
    assert s["discharge_limit_w"] == pytest.approx(346560.0, rel=1e-12)
    assert s["terminal_voltage_v"] == pytest.approx(OCV_50 / 2, rel=1e-6)


def test_empty_gives_nothing_and_full_takes_nothing(leaf):
    s = battery_state(np.array([0.0, 100.0]), 0.0, 0.0, leaf)
    assert s["discharge_limit_w"][0] == 0.0 and s["charge_limit_w"][0] == 30000.0
    assert s["discharge_limit_w"][1] == 90000.0 and s["charge_limit_w"][1] == 0.0
    # an empty battery leaves the motor no drive torque, standing (the auxiliaries alone are
    # more than it gives) or moving
    empty = battery_state(0.0, np.array([0.0, 300.0]), 0.0, leaf)
    assert np.all(empty["torque_max_nm"] == 0.0)


def test_a_resistive_pack_delivers_only_what_its_resistance_allows(leaf):
    """0.05 Ohm cells: a 2.4 Ohm pack. At the cut-off (240 V) it gives 240 (OCV - 240) / 2.4 W:
    15 kW at 90 % SOC (OCV 389.76 V), whatever the pedal; the terminal voltage never drops below
    240 V."""
    car = dataclasses.replace(leaf, battery_cell_resistance_ohm=0.05)
    t = np.arange(0.0, 60.0, 0.1)
    run = simulate_pedal(t, np.full(t.size, 100.0), vehicle=car)
    ocv = 96 * np.interp(run["soc_pct"], car.battery_ocv_soc_pct, car.battery_ocv_cell_v)
    limit = 240.0 * (ocv - 240.0) / 2.4
    assert limit[0] == pytest.approx(240.0 * (389.76 - 240.0) / 2.4)
    power = run["battery_power_w"]
    assert np.all(power <= limit * (1 + 1e-9))
    assert power[100:].max() > 0.95 * limit[100:].min()  # and it does give that, at full pedal
    volts = battery_state(run["soc_pct"], run["omega_radps"], power, car)["terminal_voltage_v"]
    assert volts.min() == pytest.approx(240.0, abs=1e-6)


def test_a_tiny_battery_runs_empty_and_then_gives_nothing(leaf):
    """1.46 kWh (96 cells of 4 Ah): the battery gives what it held from 90 % down to 0 %, the
    integral of its OCV over that charge, and not a joule more; SOC never goes below 0."""
    car = dataclasses.replace(leaf, battery_cells_parallel=1, battery_cell_capacity_ah=4.0)
    t, v = _motorway()
    cols, ledger = simulate_drive_energy(t, v, vehicle=car)
    soc = cols["soc_pct"]
    k = int(np.argmax(soc == 0.0))
    assert soc.min() == 0.0 and 0 < k < soc.size - 100
    assert np.all(cols["battery_power_w"][k:] <= 0.0) and np.all(cols["torque_nm"][k:] <= 0.0)
    soc_knots = np.array(car.battery_ocv_soc_pct)
    cell_v = np.interp(np.linspace(0.0, 90.0, 9001), soc_knots, car.battery_ocv_cell_v)
    held_j = np.trapezoid(cell_v, dx=0.01 / 100.0) * 96 * 4.0 * 3600.0  # over SOC as a fraction
    assert ledger["chemical_j"] == pytest.approx(held_j, rel=1e-3)
    # the loads it no longer powered (auxiliaries, the motor's idle losses) are booked, the ledger closes
    assert ledger["unsupplied_j"] > 0.5 * car.aux_power_w * (t[-1] - t[k])
    assert ledger["terminal_j"] + ledger["unsupplied_j"] == pytest.approx(
        ledger["aux_j"] + ledger["motor_loss_j"] + ledger["mechanical_j"], abs=1e-3)


def test_a_full_battery_takes_no_regeneration(leaf):
    """Braking from 30 m/s at 100 % SOC the motor regenerates only what has left the battery since
    (the auxiliaries, the losses): SOC never goes above 100 %, and the battery takes a small
    fraction of what the same braking gives it at 90 %."""
    t = np.arange(0.0, 30.0, 0.1)
    v = np.interp(t, [0.0, 15.0, 30.0], [30.0, 0.0, 0.0])
    full = simulate_drive(t, v, vehicle=leaf, regen=True, initial_soc_pct=100.0)
    part = simulate_drive(t, v, vehicle=leaf, regen=True, initial_soc_pct=90.0)
    assert full["soc_pct"][0] == 100.0 and full["soc_pct"].max() == 100.0
    charged_full = -np.sum(np.minimum(full["battery_power_w"], 0.0)) * 0.1
    charged_part = -np.sum(np.minimum(part["battery_power_w"], 0.0)) * 0.1
    assert charged_part > 2e5 and charged_full < 0.1 * charged_part


def test_the_charge_ceiling_holds_back_regeneration_near_full(leaf):
    """A ceiling of 3.85 V a cell (369.6 V for 96 in series): at 50 % SOC (OCV 364.8 V) the current
    may reach (369.6 - 364.8) / 0.096 = 50 A, where the terminals take 369.6 V x 50 A = 18,480 W
    (under the 30 kW rating) at exactly the ceiling; at 60 % (OCV 3.86 V a cell, above it) nothing
    goes in. Without a ceiling of its own (0) a pack charges up to its OCV at 100 %: the rating binds."""
    car = dataclasses.replace(leaf, battery_cell_voltage_max_v=3.85)
    s = battery_state(50.0, 0.0, -18480.0, car)
    assert s["charge_limit_w"] == pytest.approx(18480.0, rel=1e-12)
    assert s["terminal_voltage_v"] == pytest.approx(369.6, rel=1e-9)
    assert battery_state(60.0, 0.0, 0.0, car)["charge_limit_w"] == 0.0
    assert leaf.battery_cell_voltage_max_v == 0.0 and leaf.battery_voltage_max_v == pytest.approx(96 * 4.12)
    assert battery_state(50.0, 0.0, 0.0, leaf)["charge_limit_w"] == 30000.0


def test_a_ceiling_below_the_empty_cell_is_refused(leaf):
    from evtorque.vehicle import VehicleParamsError, vehicle_params_dict, vehicle_params_from_dict

    raw = vehicle_params_dict(leaf) | {"battery_cell_voltage_max_v": 2.9}
    with pytest.raises(VehicleParamsError, match="battery_cell_voltage_max_v.*3 V"):
        vehicle_params_from_dict(raw, source="car.toml")


def test_a_charge_ends_where_the_open_circuit_voltage_reaches_the_ceiling(leaf):
    """The Leaf's cells: 3.92 V at 70 %, 3.99 V at 80 %; a ceiling of 3.95 V ends a charge at
    70 + 10 x 0.03 / 0.07 = 74.29 % (a lap starts there at most); without a ceiling of its
    own at 100 %."""
    car = dataclasses.replace(leaf, battery_cell_voltage_max_v=3.95)
    assert car.battery_full_soc_pct == pytest.approx(70.0 + 10.0 * 0.03 / 0.07, rel=1e-12)
    assert leaf.battery_full_soc_pct == 100.0


def test_the_management_charge_table_holds_regeneration_by_state_of_charge(leaf):
    """A table of 30 kW at 70 % falling to 10 kW at 90 %: at 80 % the limit is the middle, 20 kW;
    beyond the knots the end values; below the rating and the ceiling it is what binds. At 1000
    rad/s the motor then takes T with 1000 T + loss(T, w) + aux = -20,000 W: the battery_state's
    torque floor solves that quadratic."""
    car = dataclasses.replace(leaf, battery_charge_soc_pct=(70.0, 90.0), battery_charge_power_soc_w=(30000.0, 10000.0))
    s = battery_state(np.array([50.0, 80.0, 95.0]), 1000.0, 0.0, car)
    assert s["charge_limit_w"] == pytest.approx([30000.0, 20000.0, 10000.0], rel=1e-12)
    kv_a = car.motor_loss_torque2_w_per_nm2
    base = (car.motor_loss_speed_w_per_radps * 1000.0 + car.motor_loss_speed2_w_per_radps2 * 1e6
            + car.motor_loss_const_w + car.aux_power_w)
    t = s["torque_min_nm"][1]
    assert 1000.0 * t + kv_a * t * t + base == pytest.approx(-20000.0, rel=1e-9)
    assert battery_state(80.0, 1000.0, 0.0, leaf)["charge_limit_w"] == 30000.0  # no table: the rating


def test_the_charge_table_holds_a_replayed_lift_off(leaf):
    """One-pedal lift-off at 15 m/s replayed at 85 % and at 60 % SOC with a table of 30 kW at 70 %,
    10 kW at 80 % and 2 kW at 90 %: at 85 % the battery takes no more than 6 kW, and the motor
    regenerates the torque that gives (battery_state's floor); at 60 % (30 kW, the end value) the
    pedal map's own lift-off torque, as without a table."""
    from evtorque.vehicle import replay_vcu

    car = dataclasses.replace(leaf, battery_charge_soc_pct=(70.0, 80.0, 90.0),
                              battery_charge_power_soc_w=(30000.0, 10000.0, 2000.0))
    t = np.arange(0.0, 20.0, 0.1)
    speed = np.full_like(t, 15.0)
    pedal = np.zeros_like(t)
    high = replay_vcu(t, pedal, speed, vehicle=car, soc_pct=np.full_like(t, 85.0), regen=True)
    low = replay_vcu(t, pedal, speed, vehicle=car, soc_pct=np.full_like(t, 60.0), regen=True)
    free = replay_vcu(t, pedal, speed, vehicle=leaf, soc_pct=np.full_like(t, 60.0), regen=True)
    floor = battery_state(85.0, 15.0 * leaf.gear_ratio / leaf.wheel_radius_m, 0.0, car)
    assert high["battery_power_w"][-1] == pytest.approx(-6000.0, rel=1e-6)
    assert high["torque_nm"][-1] == pytest.approx(floor["torque_min_nm"], rel=1e-6)
    assert low["torque_nm"][-1] == pytest.approx(free["torque_nm"][-1], rel=1e-12)
    assert low["torque_nm"][-1] < high["torque_nm"][-1] - 5.0


@pytest.mark.parametrize("fields, match", [
    ({"battery_charge_soc_pct": [80.0, 75.0], "battery_charge_power_soc_w": [1e4, 2e4]}, "strictly increasing"),
    ({"battery_charge_soc_pct": [75.0, 85.0], "battery_charge_power_soc_w": [1e4]}, "2 powers, one per knot"),
    ({"battery_charge_soc_pct": [75.0, 85.0], "battery_charge_power_soc_w": [1e4, 9e9]}, "0 to battery_charge_power"),
    ({"battery_charge_soc_pct": [75.0, 120.0], "battery_charge_power_soc_w": [1e4, 1e4]}, "within 0-100"),
])
def test_a_bad_charge_table_is_refused(leaf, fields, match):
    from evtorque.vehicle import VehicleParamsError, vehicle_params_dict, vehicle_params_from_dict

    with pytest.raises(VehicleParamsError, match=f"car.toml: field 'battery_charge.*{match}"):
        vehicle_params_from_dict(vehicle_params_dict(leaf) | fields, source="car.toml")


def test_a_charge_table_survives_its_vehicle_file(leaf, tmp_path):
    from evtorque.vehicle import load_vehicle_params
    from evtorque.vehicle.parameters import vehicle_params_toml

    car = dataclasses.replace(leaf, battery_charge_soc_pct=(75.0, 87.5), battery_charge_power_soc_w=(30000.0, 12000.5))
    path = tmp_path / "car.toml"
    path.write_text(vehicle_params_toml(car))
    assert load_vehicle_params(path) == car
