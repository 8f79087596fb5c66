"""`evtorque dyno`: a drive's pedal on a simulated dynamometer, its speed imposed and shifted in time."""

from __future__ import annotations

import json

import numpy as np
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.cli import main
from evtorque.pipeline.dataset.io import read_dataset
from evtorque.pipeline.jobs.dyno import dyno
from evtorque.pipeline.jobs.generate import cycle
from evtorque.vehicle import load_vehicle_params, replay_vcu
from tests.stderr import error_lines

CAR = "bmw_i3_60ah_calibrated"


@pytest.fixture(scope="module")
def drive(tmp_path_factory):
    out = tmp_path_factory.mktemp("cycle") / "urban"
    cycle("artemis-urban", out, vehicle=CAR, regen=True)
    return out / "dataset.parquet"


def test_the_pedal_is_the_drives_the_speed_is_shifted_and_the_torque_is_the_cars(drive, tmp_path):
    """Shift 120 s: the speed row k is the drive's row k - 1200 (circular), the pedal is the
    drive's, the motor speed follows the speed through the reduction and the tyre, and the torque
    is the car's VCU replayed on that pedal and speed, its battery at the drive's own state of
    charge (the kernel's replay, to the bit)."""
    doc = dyno([drive], CAR, tmp_path / "dyno", shift_s=120.0)
    assert doc["dyno_runs"] == 1 and doc["runs"][0]["shift_s"] == pytest.approx(120.0)
    src = read_dataset(drive, ["t_s", "pedal_pct", "vx_mps", "torque_nm", "soc_pct"]).frame
    out = read_dataset(tmp_path / "dyno" / doc["runs"][0]["dataset"],
                       ["t_s", "pedal_pct", "vx_mps", "omega_radps", "torque_nm"]).frame
    car = load_vehicle_params(CAR)
    assert np.array_equal(out["pedal_pct"], np.clip(src["pedal_pct"], 0, 100))
    assert np.array_equal(out["vx_mps"], np.roll(np.maximum(src["vx_mps"], 0), 1200))
    assert np.allclose(out["omega_radps"], out["vx_mps"] * car.gear_ratio / car.wheel_radius_m, rtol=1e-12)
    again = replay_vcu(out["t_s"] - out["t_s"][0], out["pedal_pct"], out["vx_mps"], vehicle=car,
                       omega_radps=out["omega_radps"].to_numpy(), soc_pct=src["soc_pct"].to_numpy())["torque_nm"]
    assert np.array_equal(out["torque_nm"], again)
    meta = json.loads(pq.read_schema(tmp_path / "dyno" / doc["runs"][0]["dataset"]).metadata[b"dyno"])
    assert meta["shift_s"] == pytest.approx(120.0) and meta["from"] == str(drive)


def test_the_dynamometer_unties_the_acceleration_from_the_torque(drive, tmp_path):
    """On the road the acceleration follows the torque (r > 0.8 on the urban cycle); on the
    dynamometer (default shift: a third of the cycle) it does not (|r| < 0.3), while the torque
    still follows the pedal as much as on the road."""
    doc = dyno([drive], CAR, tmp_path / "dyno")
    src = read_dataset(drive, ["t_s", "pedal_pct", "vx_mps", "torque_nm", "soc_pct"]).frame
    out = read_dataset(tmp_path / "dyno" / doc["runs"][0]["dataset"], ["t_s", "pedal_pct", "vx_mps", "torque_nm"]).frame

    def r(a, b):
        return float(np.corrcoef(a, b)[0, 1])

    road = r(np.gradient(src["vx_mps"], src["t_s"]), src["torque_nm"])
    bench = r(np.gradient(out["vx_mps"], out["t_s"]), out["torque_nm"])
    assert road > 0.8 and abs(bench) < 0.3
    assert r(out["pedal_pct"], out["torque_nm"]) > 0.5 * r(src["pedal_pct"], src["torque_nm"])
    assert doc["runs"][0]["shift_s"] == pytest.approx(len(src) * 0.1 / 3.0, abs=0.1)


def test_speed_scales_give_one_run_each_the_rolled_speed_times_the_factor(drive, tmp_path):
    """Scales 1 and 0.3: two runs of the drive; the second's speed is the first's times 0.3 (to
    the bit of a product), the pedal the same, its name and source tagged; its torque is the
    car's VCU at that lower speed and differs from the first's where speed matters (regeneration
    fades to zero near standstill)."""
    doc = dyno([drive], CAR, tmp_path / "d", speed_scales=(1.0, 0.3))
    assert doc["speed_scales"] == [1.0, 0.3] and [r["speed_scale"] for r in doc["runs"]] == [1.0, 0.3]
    full, low = doc["runs"]
    assert low["dataset"] == full["dataset"].replace("/", "_speed_x0.3/", 1)
    cols = ["t_s", "pedal_pct", "vx_mps", "omega_radps", "torque_nm"]
    a = read_dataset(tmp_path / "d" / full["dataset"], cols).frame
    lowset = read_dataset(tmp_path / "d" / low["dataset"], cols)
    b = lowset.frame
    assert np.array_equal(b["vx_mps"], a["vx_mps"] * 0.3) and np.array_equal(b["pedal_pct"], a["pedal_pct"])
    car = load_vehicle_params(CAR)
    assert np.allclose(b["omega_radps"], b["vx_mps"] * car.gear_ratio / car.wheel_radius_m, rtol=1e-12)
    assert (b["vx_mps"] * 3.6 < 20).mean() > (a["vx_mps"] * 3.6 < 20).mean() + 0.2
    assert np.abs(b["torque_nm"] - a["torque_nm"]).max() > 5.0
    meta = json.loads(pq.read_schema(tmp_path / "d" / low["dataset"]).metadata[b"dyno"])
    assert meta["speed_scale"] == 0.3 and lowset.meta["source"].endswith("_speed_x0.3")


def test_the_same_drive_gives_the_same_bytes(drive, tmp_path):
    a = dyno([drive], CAR, tmp_path / "a")["runs"][0]
    b = dyno([drive], CAR, tmp_path / "b")["runs"][0]
    assert a["content_hash"] == b["content_hash"]
    assert (tmp_path / "a" / a["dataset"]).read_bytes() == (tmp_path / "b" / b["dataset"]).read_bytes()


def test_train_takes_dyno_datasets(drive, tmp_path):
    """A dyno output is a dataset folder train reads (here only its file listing and columns)."""
    from evtorque.pipeline.dataset.io import dataset_paths

    dyno([drive], CAR, tmp_path / "dyno")
    files = dataset_paths([tmp_path / "dyno"])
    assert len(files) == 1 and read_dataset(files[0], ["t_s", "pedal_pct", "omega_radps", "vx_mps", "torque_nm"])


@pytest.mark.parametrize("args, expected", [
    (["--shift-s", "10"], "expected a shift of at least 60 s"),
    (["--shift-s", "100000"], "shorter than the trace"),
    (["--shift-s", "nan"], "--shift-s"),
    (["--speed-scale", "0"], "--speed-scale: 0.0; expected a factor in (0, 1]"),
    (["--speed-scale", "1", "1.5"], "--speed-scale: 1.5; expected a factor in (0, 1]"),
    (["--speed-scale", "0.3", "0.3"], "expected one or more different factors"),
])
def test_bad_shifts_get_one_line_and_exit_2(drive, tmp_path, capsys, args, expected):
    code = main(["dyno", str(drive), "--vehicle", CAR, "--out", str(tmp_path / "d"), *args])
    lines = error_lines(capsys.readouterr().err)
    assert code == 2 and len(lines) == 1 and expected in lines[0]
    assert not (tmp_path / "d").exists() or not any((tmp_path / "d").iterdir())


def test_a_missing_dataset_gets_one_line_and_exit_2(tmp_path, capsys):
    code = main(["dyno", str(tmp_path / "none.parquet"), "--vehicle", CAR, "--out", str(tmp_path / "d")])
    lines = error_lines(capsys.readouterr().err)
    assert code == 2 and len(lines) == 1 and "none.parquet" in lines[0]


def test_a_dyno_folder_has_a_report_page(drive, tmp_path):
    from evtorque.pipeline.report.html import build_report

    doc = dyno([drive], CAR, tmp_path / "dyno")
    page = build_report(tmp_path / "dyno").read_text()
    assert "Dynamometer runs" in page and doc["runs"][0]["dataset"] in page and "speed shifted by" in page
