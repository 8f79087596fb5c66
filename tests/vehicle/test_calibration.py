"""Calibration numerics against cars whose parameters are known: data simulated by the model
itself, so the fit must give back the mass, rolling resistance, drag, losses and VCU it was made
with."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from evtorque.vehicle import RouteProfile, load_vehicle_params, replay_vcu, simulate_drive
from evtorque.vehicle.calibration import LogSegment
from evtorque.vehicle.calibration.losses import fit_losses
from evtorque.vehicle.calibration.pedal_map import VcuFilters, fit_pedal_map, liftoff_level_nm
from evtorque.vehicle.calibration.road_load import fit_road_load
from evtorque.vehicle.constants import GRAVITY_MPS2

PEDAL = (0.0, 10.0, 25.0, 35.0, 50.0, 70.0, 100.0)
SPEED = (0.0, 5.0, 15.0, 30.0, 42.0)


def _table():
    rows = []
    for p in PEDAL:
        rows.append(tuple(round(-80.0 * min(v / 5.0, 1.0) * max(0.0, 1.0 - p / 25.0)
                                + 250.0 * max(0.0, (p - 25.0) / 75.0) ** 1.3 / (1.0 + v / 25.0), 3) for v in SPEED))
    return tuple(rows)


@pytest.fixture(scope="module")
def car():
    base = load_vehicle_params("bmw_i3_60ah")
    return dataclasses.replace(base, vcu_map_pedal_pct=PEDAL, vcu_map_speed_mps=SPEED, vcu_map_torque_nm=_table(),
                               vcu_delay_s=0.1, vcu_slow_share=0.3, vcu_slow_time_constant_s=0.7,
                               vcu_antijerk_time_constant_s=0.05, vcu_tip_in_rate_nm_per_s=20000.0,
                               vcu_tip_out_rate_nm_per_s=20000.0, vcu_lash_torque_nm=0.0, mass_kg=1400.0,
                               rolling_resist_coef=0.012, drag_coef=0.25)


def _speed_trace(seed: int, duration_s: float = 900.0):
    """Stops, launches and cruises between 0 and 36 m/s (a made-up but varied drive)."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration_s, 0.1)
    knots_t = np.arange(0.0, duration_s + 30.0, 30.0)
    knots_v = np.clip(rng.uniform(-8.0, 36.0, knots_t.size), 0.0, None)
    knots_v[0] = 0.0
    return t, np.interp(t, knots_t, knots_v)


def _logs(car, n=4):
    out = []
    for seed in range(n):
        t, v = _speed_trace(seed)
        s = np.arange(0.0, 40000.0, 10.0)
        grade = 2.5 * np.sin(2 * np.pi * s / (1200.0 + 300 * seed))
        elev = 400.0 + np.concatenate([[0.0], np.cumsum(grade[:-1] / 100.0 * 10.0)])
        sim = simulate_drive(t, v, RouteProfile(s, grade, elev), vehicle=car)
        # the motor speed as measured (with the tyres' slip: without it the slip's loss, which grows
        # with the torque squared, would read as copper loss)
        out.append(LogSegment(f"log{seed}", sim["t_s"], sim["pedal_pct"], sim["vx_mps"], sim["torque_nm"],
                              omega_radps=sim["omega_radps"], grade_pct=sim["grade_pct"],
                              battery_power_w=sim["battery_power_w"]))
    return out


@pytest.fixture(scope="module")
def logs(car):
    return _logs(car)


def test_road_load_gives_back_mass_rolling_resistance_and_drag(car, logs):
    fit = fit_road_load(logs, gear_ratio=car.gear_ratio, gear_efficiency=car.gear_efficiency,
                        wheel_radius_m=car.wheel_radius_m, rotating_inertia_kg_m2=car.rotating_inertia_kg_m2,
                        air_density_kg_per_m3=car.air_density_kg_per_m3, gravity_mps2=GRAVITY_MPS2)
    assert fit.mass_kg == pytest.approx(1400.0, rel=0.03)
    assert fit.rolling_resist_coef == pytest.approx(0.012, rel=0.15)
    assert fit.cda_m2 == pytest.approx(0.25 * car.frontal_area_m2, rel=0.1)
    assert 0 < fit.mass_se_kg < 50 and fit.logs == 4
    assert all(abs(m / 1400.0 - 1) < 0.06 for m in fit.per_log_mass_kg.values())


def test_road_load_sees_a_heavier_car(car):
    heavy = _logs(dataclasses.replace(car, mass_kg=1800.0), n=3)
    fit = fit_road_load(heavy, gear_ratio=car.gear_ratio, gear_efficiency=car.gear_efficiency,
                        wheel_radius_m=car.wheel_radius_m, rotating_inertia_kg_m2=car.rotating_inertia_kg_m2,
                        air_density_kg_per_m3=car.air_density_kg_per_m3, gravity_mps2=GRAVITY_MPS2)
    assert fit.mass_kg == pytest.approx(1800.0, rel=0.03)


def test_losses_give_back_the_loss_model(car, logs):
    fit = fit_losses(logs, gear_ratio=car.gear_ratio, wheel_radius_m=car.wheel_radius_m)
    assert fit.values["motor_loss_torque2_w_per_nm2"] == pytest.approx(car.motor_loss_torque2_w_per_nm2, rel=0.05)
    assert fit.values["aux_power_w"] == pytest.approx(car.aux_power_w, abs=30.0)
    assert fit.rms_residual_w < 0.02 * np.std(np.concatenate([s.battery_power_w for s in logs]))


def _replay_segments(car, seeds, speed_knot_s=20.0, top_mps=38.0):
    """Pedal and speed a person might make, replayed through the VCU (speed given)."""
    out = []
    for seed in seeds:
        rng = np.random.default_rng(100 + seed)
        t = np.arange(0.0, 600.0, 0.1)
        k = np.arange(0.0, 610.0, 2.0)
        pedal = np.clip(np.interp(t, k, rng.uniform(-20.0, 90.0, k.size)), 0.0, 100.0)
        kv = np.arange(0.0, 600.0 + speed_knot_s, speed_knot_s)
        speed = np.clip(np.interp(t, kv, rng.uniform(0.0, top_mps, kv.size)), 0.0, None)
        out.append(LogSegment(f"r{seed}", t, pedal, speed, replay_vcu(t, pedal, speed, vehicle=car)["torque_nm"]))
    return out


def test_the_pedal_map_and_its_filters_come_back(car):
    segs = _replay_segments(car, range(4))
    fit = fit_pedal_map(segs, torque_peak_nm=car.motor_torque_peak_nm, motor_time_constant_s=car.motor_time_constant_s,
                        top_speed_mps=41.7, slow_part=False)
    assert fit.filters.delay_s == pytest.approx(0.1)
    assert fit.filters.antijerk_s == pytest.approx(0.05)
    assert fit.filters.slow_share == pytest.approx(0.3)
    assert fit.filters.slow_share_regen == pytest.approx(0.0)  # the car's regenerative demand: no slow path
    fitted = dataclasses.replace(car, vcu_map_pedal_pct=fit.pedal_knots_pct, vcu_map_speed_mps=fit.speed_knots_mps,
                                 vcu_map_torque_nm=tuple(tuple(r) for r in fit.torque_nm),
                                 vcu_delay_s=fit.filters.delay_s, vcu_slow_share=fit.filters.slow_share,
                                 vcu_slow_time_constant_s=fit.filters.slow_s)
    test = _replay_segments(car, [9])[0]
    got = replay_vcu(test.t_s, test.pedal_pct, test.speed_mps, vehicle=fitted)["torque_nm"]
    err = got - test.torque_nm
    assert np.sqrt(np.mean(err ** 2)) < 0.03 * np.std(test.torque_nm)


def test_the_settled_lift_off_is_read_off_the_logs():
    """Off the pedal from 10 to 40 s at 10 m/s: -20 Nm while it settles (1.5 s), then -80 Nm; a
    log with too few such rows gives none."""
    t = np.arange(0.0, 60.0, 0.1)
    pedal = np.where((t > 10.0) & (t < 40.0), 0.0, 20.0)
    torque = np.where(pedal == 0.0, -80.0, 5.0)
    torque[(t > 10.0) & (t < 11.5)] = -20.0
    seg = LogSegment("a", t, pedal, np.full(t.size, 10.0), torque)
    assert liftoff_level_nm([seg]) == pytest.approx(-80.0)
    short = LogSegment("b", t[:150], pedal[:150], np.full(150, 10.0), torque[:150])
    assert liftoff_level_nm([short]) is None


def test_the_zero_pedal_row_is_drawn_to_the_lift_off_where_the_logs_are_silent(car):
    """The test car regenerates -80 Nm off the pedal above 5 m/s. With the rows off the pedal
    above 20 m/s left out of the fit (as the battery's limits leave them), the zero-pedal row above
    25 m/s is drawn towards the lift-off torque read off the logs (a soft pull, as the full-pedal
    row's to the envelope); without it the row follows the rows above it."""
    segs = _replay_segments(car, range(4))
    keep = [~((sg.pedal_pct < 8.0) & (sg.speed_mps > 20.0)) for sg in segs]
    level = liftoff_level_nm(segs, keep)
    assert level == pytest.approx(-80.0, abs=2.0)
    given = VcuFilters(0.1, 0.05, 0.3, 0.7, car.motor_time_constant_s, 0.0, 0.0)
    kw = dict(torque_peak_nm=250.0, motor_time_constant_s=car.motor_time_constant_s, top_speed_mps=41.7,
              filters=given, keep=keep, slow_part=False)
    drawn, free = fit_pedal_map(segs, liftoff_nm=level, **kw), fit_pedal_map(segs, **kw)
    fast = np.asarray(drawn.speed_knots_mps) > 25.0
    err_drawn = np.abs(drawn.torque_nm[0, fast] + 80.0)
    err_free = np.abs(free.torque_nm[0, fast] + 80.0)
    assert err_drawn.max() < 15.0 and err_drawn.mean() < 0.5 * err_free.mean()  # 5-12 Nm against 9-30


def _slow_part(share):
    """A slow part on the test map's knots: a share of the drive torque that falls with the speed,
    and of the lift-off regeneration half that."""
    table = np.array(_table())
    fall = 1.0 - 0.7 * np.minimum(np.array(SPEED) / 30.0, 1.0)
    slow = share * fall * np.maximum(table, 0.0) + 0.5 * share * np.minimum(table, 0.0)
    return tuple(tuple(round(float(v), 3) for v in r) for r in slow)


def test_the_maps_slow_part_comes_back(car):
    """A VCU whose slow share changes over pedal and speed (60 % of the drive torque at standstill,
    18 % above 30 m/s, 30 % of the regeneration): the map fitted with its slow part replays it to
    3 % of the torque's spread on a drive it never saw; the map alone with one slow share (the
    filters given) leaves at least twice that. The smoothing is chosen among SLOW_PART_SMOOTHING
    by the two folds."""
    from evtorque.vehicle.calibration.pedal_map import SLOW_PART_SMOOTHING

    real = dataclasses.replace(car, vcu_slow_share=0.0, vcu_speed_time_constant_s=0.5,
                               vcu_map_slow_torque_nm=_slow_part(0.6))
    segs = _replay_segments(real, range(4), speed_knot_s=8.0, top_mps=25.0)
    given = VcuFilters(0.1, 0.05, 0.0, 0.7, car.motor_time_constant_s, 0.0, 0.5)
    fit = fit_pedal_map(segs, torque_peak_nm=250.0, motor_time_constant_s=car.motor_time_constant_s,
                        top_speed_mps=41.7, filters=given)
    assert fit.slow_part["smoothing"] in SLOW_PART_SMOOTHING and len(fit.slow_part["folds"]) == 2
    assert fit.filters.slow_share == 0.0 and fit.slow_torque_nm.shape == fit.torque_nm.shape
    alone = fit_pedal_map(segs, torque_peak_nm=250.0, motor_time_constant_s=car.motor_time_constant_s,
                          top_speed_mps=41.7, filters=dataclasses.replace(given, slow_share=0.3), slow_part=False)
    assert alone.slow_torque_nm is None

    def replayed(f):
        return dataclasses.replace(
            real, vcu_map_pedal_pct=f.pedal_knots_pct, vcu_map_speed_mps=f.speed_knots_mps,
            vcu_map_torque_nm=tuple(tuple(r) for r in f.torque_nm), vcu_slow_share=f.filters.slow_share,
            vcu_map_slow_torque_nm=() if f.slow_torque_nm is None else tuple(tuple(r) for r in f.slow_torque_nm))

    test = _replay_segments(real, [9], speed_knot_s=8.0, top_mps=25.0)[0]
    spread = np.std(test.torque_nm)
    rms = {}
    for name, f in (("slow part", fit), ("alone", alone)):
        got = replay_vcu(test.t_s, test.pedal_pct, test.speed_mps, vehicle=replayed(f))["torque_nm"]
        rms[name] = np.sqrt(np.mean((got - test.torque_nm) ** 2))
    assert rms["slow part"] < 0.03 * spread
    assert rms["alone"] > 2.0 * rms["slow part"]


def test_slow_parts_of_their_own_speeds_come_back(car):
    """A VCU whose torque comes quickly at low speed and slowly at high speed (two parts: 60 % of
    the drive torque through 0.15 s at standstill, falling with the speed, and 60 % of what is left
    of it and half the regeneration through 1 s): the map fitted beside a basis of slow parts
    (SLOW_PARTS_BASES, 0.05, 0.15, 0.4 and 1 s) replays it to 3 % of the torque's spread on a drive
    it never saw; one slow part (0.4 s) leaves at least 3 times that."""
    from evtorque.vehicle.calibration.pedal_map import SLOW_PARTS_BASES

    table = np.array(_table())
    fall = 1.0 - np.minimum(np.array(SPEED) / 20.0, 1.0)
    quick = 0.6 * fall * np.maximum(table, 0.0)
    slow = 0.6 * (1.0 - fall) * np.maximum(table, 0.0) + 0.5 * np.minimum(table, 0.0)
    parts = tuple(tuple(round(float(v), 3) for v in r) for r in np.vstack([quick, slow]))
    real = dataclasses.replace(car, vcu_slow_share=0.0, vcu_speed_time_constant_s=0.5, vcu_map_slow_torque_nm=parts,
                               vcu_map_slow_time_constants_s=(0.15, 1.0))
    segs = _replay_segments(real, range(4), speed_knot_s=8.0, top_mps=25.0)
    basis = next(b for b in SLOW_PARTS_BASES if len(b) == 4)
    one = VcuFilters(0.1, 0.05, 0.0, 0.4, car.motor_time_constant_s, 0.0, 0.5)
    fits = {name: fit_pedal_map(segs, torque_peak_nm=250.0, motor_time_constant_s=car.motor_time_constant_s,
                                top_speed_mps=41.7, filters=f)
            for name, f in (("basis", dataclasses.replace(one, slow_parts_s=basis)), ("one", one))}
    got = fits["basis"]
    assert got.slow_torque_nm.shape == (4 * len(got.pedal_knots_pct), len(got.speed_knots_mps))
    test = _replay_segments(real, [9], speed_knot_s=8.0, top_mps=25.0)[0]
    spread = np.std(test.torque_nm)
    rms = {}
    for name, f in fits.items():
        model = dataclasses.replace(
            real, vcu_map_pedal_pct=f.pedal_knots_pct, vcu_map_speed_mps=f.speed_knots_mps,
            vcu_map_torque_nm=tuple(tuple(r) for r in f.torque_nm), vcu_slow_time_constant_s=f.filters.slow_s,
            vcu_map_slow_torque_nm=tuple(tuple(r) for r in f.slow_torque_nm),
            vcu_map_slow_time_constants_s=f.filters.slow_parts_s)
        got = replay_vcu(test.t_s, test.pedal_pct, test.speed_mps, vehicle=model)["torque_nm"]
        rms[name] = np.sqrt(np.mean((got - test.torque_nm) ** 2))
    assert rms["basis"] < 0.03 * spread
    assert rms["one"] > 3.0 * rms["basis"]


def test_a_lagged_speed_signal_comes_back(car):
    """A VCU whose map reads the speed through a 0.5 s lag: the search finds it, and the map
    fitted without the lag leaves twice the residual (the speed here changes by up to 3 m/s2 in
    town, 0 to 18 m/s, so the lag is up to 1.5 m/s where the map changes by 16 Nm per m/s)."""
    lagged = dataclasses.replace(car, vcu_speed_time_constant_s=0.5)
    segs = _replay_segments(lagged, range(3), speed_knot_s=6.0, top_mps=18.0)
    fit = fit_pedal_map(segs, torque_peak_nm=lagged.motor_torque_peak_nm,
                        motor_time_constant_s=lagged.motor_time_constant_s, top_speed_mps=41.7, slow_part=False)
    assert fit.filters.speed_s == pytest.approx(0.5)
    plain = fit_pedal_map(segs, torque_peak_nm=250.0, motor_time_constant_s=lagged.motor_time_constant_s,
                          top_speed_mps=41.7, filters=dataclasses.replace(fit.filters, speed_s=0.0), slow_part=False)
    assert fit.rms_residual_nm < 0.5 * plain.rms_residual_nm


def test_given_filters_fit_only_the_map(car):
    segs = _replay_segments(car, [0, 1])
    given = VcuFilters(0.0, 0.05, 0.0, 1.0, car.motor_time_constant_s)
    fit = fit_pedal_map(segs, torque_peak_nm=250.0, motor_time_constant_s=car.motor_time_constant_s,
                        top_speed_mps=41.7, filters=given, slow_part=False)
    assert fit.filters == given and fit.search == []
    assert np.all(np.diff(fit.torque_nm, axis=0) >= -1e-9)  # non-decreasing in the pedal


def test_the_battery_fit_gives_back_a_known_pack():
    """Logs of a pack of 96 cells (OCV 3.90 V at 60 % to 4.10 V at 90 %, 1.2 mOhm a cell: 0.1152
    Ohm), the terminal voltage OCV - R I with 0.05 V of noise, regeneration held at 394 V: the fit
    gives the resistance to 1 %, the OCV at the knots the logs cover to 5 mV, the ceiling to 0.1 %
    (its percentile sits about three noise sigmas above it); logs without a voltage give nothing."""
    from evtorque.vehicle.calibration.battery import fit_battery

    knots = (0.0, 30.0, 60.0, 75.0, 90.0, 100.0)
    ocv = (3.0, 3.6, 3.90, 4.00, 4.10, 4.20)
    rng = np.random.default_rng(3)
    segs = []
    for k in range(4):
        n = 6000
        soc = np.linspace(88.0 - 6 * k, 62.0 - 6 * k, n)
        amp = rng.normal(30.0, 60.0, n)
        pack_ocv = 96 * np.interp(soc, knots, ocv)
        amp = np.maximum(amp, -(394.0 - pack_ocv) / 0.1152)  # the ceiling holds the charge current
        volt = pack_ocv - 0.1152 * amp + rng.normal(0.0, 0.05, n)
        t = np.arange(n) * 0.1
        segs.append(LogSegment(f"log{k}", t, np.zeros(n), np.zeros(n), np.zeros(n), battery_power_w=volt * amp,
                               soc_pct=soc, battery_voltage_v=volt))
    fit = fit_battery(segs, cells_series=96, cells_parallel=1, ocv_soc_pct=knots,
                      ocv_cell_v=(3.0, 3.5, 3.8, 3.9, 4.0, 4.1))
    assert fit.cell_resistance_ohm == pytest.approx(0.0012, rel=0.01) and fit.logs == 4
    assert fit.ocv_cell_v[2:5] == pytest.approx((3.90, 4.00, 4.10), abs=0.005)
    assert fit.cell_voltage_max_v == pytest.approx(394.0 / 96, rel=1e-3)
    assert list(fit.ocv_cell_v) == sorted(fit.ocv_cell_v)
    bare = [LogSegment(s.log, s.t_s, s.pedal_pct, s.speed_mps, s.torque_nm) for s in segs]
    assert fit_battery(bare, cells_series=96, cells_parallel=1, ocv_soc_pct=knots, ocv_cell_v=ocv) is None


def _held_lift_offs(car, socs, speeds_kmh=(30.0, 45.0, 60.0), duration_s=20.0):
    """Settled lift-offs of `car` replayed at constant speeds and states of charge (its pedal map's
    -80 Nm from 5 m/s), with the battery's terminal power: the log a charge limit is read from."""
    t = np.arange(0.0, duration_s, 0.1)
    out = []
    for soc in socs:
        for kmh in speeds_kmh:
            speed = np.full(t.size, kmh / 3.6)
            pedal = np.zeros(t.size)
            soc_pct = np.full(t.size, float(soc))
            res = replay_vcu(t, pedal, speed, vehicle=car, soc_pct=soc_pct, regen=True)
            out.append(LogSegment(f"s{soc}", t, pedal, speed, res["torque_nm"], battery_power_w=res["battery_power_w"],
                                  soc_pct=soc_pct))
    return out


def test_the_charge_limit_over_the_state_of_charge_comes_back(car):
    """A management that takes 50 kW up to 75 % SOC and 10 kW at 90 %, linear between: replayed
    lift-offs (-80 Nm) at 30, 45 and 60 km/h ask for at most 35.9 kW (60 km/h), so the table holds
    them from 82.5 % (30 kW) on: there and above it comes back, at 60 km/h alone at 82.5 %, at every
    speed at 90 %, from the last knot at the rating (80 %). Without a table of its own the car's
    lift-offs say it has none."""
    from evtorque.vehicle.calibration.battery import fit_charge_limit

    held = dataclasses.replace(car, battery_charge_soc_pct=(75.0, 90.0), battery_charge_power_soc_w=(50000.0, 10000.0))
    socs = np.arange(60.0, 90.1, 2.5)
    fit = fit_charge_limit(_held_lift_offs(held, socs), liftoff_nm=-80.0, rating_w=car.battery_charge_power_max_w)
    settled = 200 - 15  # samples of a 20 s lift-off after its first 1.5 s
    assert fit.soc_pct == (80.0, 82.5, 85.0, 87.5, 90.0)
    assert fit.power_w[0] == car.battery_charge_power_max_w == 50000.0
    assert np.allclose(fit.power_w[1:], np.interp(fit.soc_pct[1:], (75.0, 90.0), (50000.0, 10000.0)), rtol=1e-5)
    assert fit.samples == (3 * settled,) * 5 and fit.held[1] == settled and fit.held[-1] == 3 * settled
    assert fit_charge_limit(_held_lift_offs(car, socs), liftoff_nm=-80.0, rating_w=car.battery_charge_power_max_w) is None
