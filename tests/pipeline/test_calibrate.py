"""Calibration of the BEV model to logs of one car, and the replay of logs: the logs of a known car
give its values back, held-out logs are reported and never fitted, a log of another car is refused,
and the calibrated car drives a lap that regenerates at lift-off as the logs do."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from evtorque.pipeline.cli import main
from tests.hostile.conftest import snapshot
from tests.pipeline.report_checks import check_page
from tests.pipeline.measured_logs import drive_log, synthetic_car, write_tum
from evtorque.vehicle import load_vehicle_params
from evtorque.vehicle.calibration.pedal_map import SLOW_PART_SMOOTHING
from tests.stderr import error_lines


@pytest.fixture(scope="module")
def logs(tmp_path_factory):
    """Four logs of the synthetic i3: urban, rural, motorway (fitted) and another urban (held out)."""
    car = synthetic_car()
    root = tmp_path_factory.mktemp("logs")
    files = []
    for k, (cycle, seed) in enumerate((("artemis-urban", 0), ("artemis-rural", 1), ("artemis-motorway130", 3),
                                       ("artemis-urban", 2))):
        files.append(write_tum(root / f"Trip{k + 1}.csv.gz", drive_log(car, cycle=cycle, seed=seed, duration_s=700.0)))
    return car, files


@pytest.fixture(scope="module")
def calibrated(logs, tmp_path_factory):
    car, files = logs
    out = tmp_path_factory.mktemp("cal") / "cal"
    assert main(["calibrate", *map(str, files[:3]), "--holdout", str(files[3]), "--vehicle", "bmw_i3_60ah",
                 "--out", str(out)]) == 0
    return out, json.loads((out / "calibration.json").read_text())


def test_the_known_car_comes_back(calibrated):
    out, doc = calibrated
    assert doc["logs_fitted"] == ["Trip1", "Trip2", "Trip3"] and doc["logs_held_out"] == ["Trip4"]
    assert doc["road_load"]["mass_kg"] == pytest.approx(1400.0, rel=0.05)
    # the driver model's smooth pedal hardly shows the 0.1 s delay (the fitted filters trade it)
    assert 0.0 <= doc["vcu"]["filters"]["delay_s"] <= 0.15
    # the battery from the logged voltage, current and SOC: the cells' resistance and the charge
    # ceiling that holds back regeneration (4.1 V), kept because the logs replay better with it
    bat = doc["battery"]
    assert bat["cell_resistance_ohm"] == pytest.approx(0.001, rel=0.03)  # the file's 1 mOhm a cell
    ceiling = bat["charge_ceiling"]
    assert ceiling["kept"] and ceiling["cell_voltage_max_v"] == pytest.approx(4.1, abs=0.003)
    assert bat["charge_ceiling"]["fit_pct_with"] > bat["charge_ceiling"]["fit_pct_without"] + 1.0
    assert bat["map_rows_at_the_limit"] > 100
    # the car has no charge limit over the state of charge beyond its ceiling: none is kept
    assert bat["charge_limit"] is None or not bat["charge_limit"]["kept"]
    held = doc["replay"]["logs"]["Trip4"]
    assert held["role"] == "held-out" and held["fit_pct"] > 93.0 and held["pearson_r"] > 0.995
    assert held["battery_power"]["pearson_r"] > 0.99
    car = load_vehicle_params(out / doc["vehicle_file"])  # a vehicle file generate and cycle take
    assert car.battery_charge_soc_pct == car.battery_charge_power_soc_w == ()
    assert car.name == "bmw_i3_60ah_calibrated" and car.vcu_map_torque_nm
    # the map's slow part instead of the slow shares, its smoothing chosen by the two folds of logs
    part = doc["vcu"]["slow_part"]
    assert car.vcu_map_slow_torque_nm and car.vcu_slow_share == 0.0 and car.vcu_slow_share_regen == 0.0
    assert part["smoothing"] in SLOW_PART_SMOOTHING and len(part["cv_rms_nm"]) == len(SLOW_PART_SMOOTHING)
    assert sorted(sum(part["folds"], [])) == ["Trip1", "Trip2", "Trip3"] and part["search"]
    csv = pd.read_csv(out / "metrics.csv")
    assert set(csv["role"]) == {"fitted", "held-out"}
    assert {"pedal_map.png", "road_load.png", "replay_worst.png"} <= set(doc["figures"])
    page = (out / "report.html").read_text()
    assert "Calibration: bmw_i3_60ah_calibrated" in page and "<td>Trip4</td><td>held-out</td>" in page
    taus = doc["vcu"]["filters"]["slow_parts_s"]  # the basis the cross-validation chose (or one part)
    assert tuple(taus) == car.vcu_map_slow_time_constants_s
    assert len(car.vcu_map_slow_torque_nm) == max(len(taus), 1) * len(car.vcu_map_pedal_pct)
    what = ("the map's slow part (a table on its knots" if not taus else
            f"the map's {len(taus)} slow parts (a table on its knots for each of the slow paths of "
            + ", ".join(f"{t:g}" for t in taus) + " s")
    assert f"{what}, smoothing {part['smoothing']:g}" in page
    assert ".staging" not in page
    check_page(out)  # contents, a link to every file, offline
    (out / "report.html").unlink()
    assert main(["report", str(out)]) == 0 and (out / "report.html").read_text() == page


def test_replay_reports_each_log_and_the_pool(calibrated, logs, tmp_path):
    out, doc = calibrated
    _, files = logs
    assert main(["replay", "--vehicle", str(out / doc["vehicle_file"]), "--data", str(files[3]),
                 "--out", str(tmp_path / "rp")]) == 0
    m = json.loads((tmp_path / "rp" / "metrics.json").read_text())
    assert m["logs"]["Trip4"]["fit_pct"] == pytest.approx(doc["replay"]["logs"]["Trip4"]["fit_pct"], abs=1e-6)
    assert set(m["logs"]["Trip4"]) >= {"fit_pct", "pearson_r", "max_abs_err_nm", "rmse_nm", "battery_power"}
    assert m["pooled"]["replayed"]["logs"] == 1


def test_the_calibrated_car_regenerates_at_lift_off(calibrated, tmp_path):
    out, doc = calibrated
    from evtorque.pipeline.jobs.generate import cycle

    summary = cycle("artemis-urban", tmp_path / "cyc", vehicle=str(out / doc["vehicle_file"]))
    assert summary["physics"]["ok"]
    d = pd.read_parquet(tmp_path / "cyc" / "dataset.parquet")
    # the driver slows this car by easing the pedal (one-pedal driving, as the logs' drivers do):
    # the torque regenerates down to the map's -80 Nm, and only with the pedal below its coasting point
    assert np.percentile(d["torque_nm"], 1) < -40.0
    regen = d["torque_nm"] < -20.0
    assert regen.sum() > 100 and d["pedal_pct"][regen].max() < 25.0


def test_a_log_of_another_car_is_refused(logs, tmp_path, capsys):
    car, files = logs
    heavy = write_tum(tmp_path / "Other.csv.gz", drive_log(synthetic_car(mass_kg=2100.0), seed=5, duration_s=700.0))
    before = snapshot(tmp_path)
    code = main(["calibrate", *map(str, files[:3]), str(heavy), "--vehicle", "bmw_i3_60ah", "--out",
                 str(tmp_path / "cal")])
    err = error_lines(capsys.readouterr().err)
    assert code == 2 and len(err) == 1 and "Other.csv.gz" in err[0] and "another car" in err[0]
    assert snapshot(tmp_path) == before


def test_a_held_out_log_may_not_be_fitted(logs, tmp_path, capsys):
    _, files = logs
    code = main(["calibrate", str(files[0]), str(files[1]), "--holdout", str(files[1]), "--vehicle", "bmw_i3_60ah",
                 "--out", str(tmp_path / "cal")])
    err = capsys.readouterr().err
    assert code == 2 and "also a fitted log" in err and not (tmp_path / "cal").exists()


def test_a_pack_the_logs_never_charge_against_a_ceiling_keeps_none(tmp_path):
    """The synthetic i3 without a ceiling of its own (its pack charges to the OCV at 100 %): the
    logs' highest charging voltage would hold back regeneration they show, so the replay is no
    better with it and the file keeps none (0)."""
    car = synthetic_car(battery_cell_voltage_max_v=0.0)
    files = [write_tum(tmp_path / f"Free{k}.csv.gz", drive_log(car, cycle=c, seed=k, duration_s=500.0))
             for k, c in enumerate(("artemis-urban", "artemis-rural"))]
    assert main(["calibrate", *map(str, files), "--vehicle", "bmw_i3_60ah", "--out", str(tmp_path / "cal")]) == 0
    doc = json.loads((tmp_path / "cal" / "calibration.json").read_text())
    ceiling = doc["battery"]["charge_ceiling"]
    assert not ceiling["kept"] and ceiling["fit_pct_with"] < ceiling["fit_pct_without"] + 0.05
    assert load_vehicle_params(tmp_path / "cal" / doc["vehicle_file"]).battery_cell_voltage_max_v == 0.0


def test_the_replay_figure_breaks_at_cuts_and_zooms_on_time():
    """A log cut from 100 to 500 s: its replay's lines break there (a NaN row after the gap), and
    the worst two minutes are two minutes of time with the largest error (rows 50-80 s and 500-540 s
    hold errors of 1 and 2 Nm: the window starts at 500 s, not at a count of rows across the cut)."""
    from evtorque.pipeline.calibration.figures import with_time_breaks, worst_window

    t = np.r_[np.arange(0.0, 100.0, 0.1), np.arange(500.0, 700.0, 0.1)]
    err = np.zeros(len(t))
    err[(t >= 50.0) & (t < 80.0)] = 1.0
    err[(t >= 500.0) & (t < 540.0)] = 2.0
    tb, eb = with_time_breaks(t, 0.1, err)
    assert len(tb) == len(t) + 1 and np.isnan(tb[1000]) and np.isnan(eb[1000]) and tb[1001] == 500.0
    sl = worst_window(t, err ** 2, 120.0)
    assert t[sl][0] == 500.0 and t[sl][-1] - t[sl][0] <= 120.0
    assert np.sum(err[sl] ** 2) == pytest.approx(400 * 4.0)
    # counted in rows, 1,200 rows from 50 s reach across the cut to 570 s and sum more (1,900)
