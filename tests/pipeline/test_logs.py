"""Measured logs as datasets: logger exports read as they are, every signal checked, bad stretches
cut into reported segments, and the datasets taken by coverage, train and realism unchanged."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from evtorque.pipeline.dataset.io import read_dataset
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.logs.importer import import_logs, read_log
from tests.pipeline.measured_logs import drive_log, synthetic_car, write_german, write_other, write_tum

MEASURED = Path(__file__).resolve().parents[3] / "shared" / "measured" / "bmw_i3"
needs_measured = pytest.mark.skipif(not MEASURED.is_dir(), reason="the measured logs of ../shared are not here")


@pytest.fixture(scope="module")
def car():
    return synthetic_car()


@pytest.fixture(scope="module")
def log(car):
    return drive_log(car, duration_s=400.0)


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_the_three_dialects_give_the_same_signals(tmp_path, car, log):
    """TUM (';', Latin-1, gzip, CR-LF), a BOM'd comma file with ms and m/s, a German tab file
    with decimal commas and a unit row: the same speed, pedal and torque, the same cuts (none)."""
    frames = {}
    for name, writer in (("tum.csv.gz", write_tum), ("other.csv", write_other), ("de.txt", write_german)):
        path = writer(tmp_path / name, log)
        frames[name], report = read_log(path, car)
        assert report["cuts"] == [], (name, report["cuts"])
    ref = frames["tum.csv.gz"]
    for name, f in frames.items():
        assert len(f) == len(ref)
        assert np.allclose(f["vx_mps"], ref["vx_mps"], atol=0.01 / 3.6 + 1e-4), name
        assert np.allclose(f["pedal_pct"], ref["pedal_pct"], atol=0.006), name
        assert np.allclose(f["torque_nm"], ref["torque_nm"], atol=0.006), name
        assert np.allclose(f["t_s"], ref["t_s"], atol=1e-6), name


def test_motor_speed_derived_through_the_reduction_and_marked(tmp_path, car, log):
    frame, report = read_log(write_tum(tmp_path / "a.csv.gz", log), car)
    omega = frame["vx_mps"] * car.gear_ratio / car.wheel_radius_m
    assert np.allclose(frame["omega_radps"], omega)
    assert "omega_radps" in report["derived"] and "9.665" in report["derived"]["omega_radps"]


def test_grade_from_the_elevation_follows_the_road(tmp_path, car, log):
    """The cleaned grade of a logged sine road (3 % amplitude, 1.5 km wavelength) is the road's
    within 0.5 % (the 200 m smoother passes a 1.5 km wave with 99 %)."""
    frame, _ = read_log(write_tum(tmp_path / "a.csv.gz", log), car)
    moving = frame["vx_mps"].to_numpy() > 3
    err = frame["grade_pct"].to_numpy()[moving] - log["grade_true"][moving]
    assert np.percentile(np.abs(err), 95) < 0.5


def _with(log, **changes):
    out = {k: v.copy() for k, v in log.items()}
    for k, f in changes.items():
        out[k] = f(out[k])
    return out


def _cut(report, signal, kind):
    return [c for c in report["cuts"] if c["signal"] == signal and c["kind"] == kind]


def test_a_frozen_speed_is_cut_and_splits_the_log(tmp_path, car, log):
    def freeze(v):
        v[1500:1560] = v[1500]
        return v
    moving = log["v_kmh"][1500] > 10
    assert moving
    frame, report = read_log(write_tum(tmp_path / "a.csv.gz", _with(log, v_kmh=freeze)), car)
    cuts = _cut(report, "speed", "frozen")
    assert len(cuts) == 1 and cuts[0]["start_s"] == pytest.approx(150.0, abs=0.15)
    assert "frozen" in cuts[0]["reason"]
    assert frame["segment"].nunique() == 2
    assert not ((frame["t_s"] > 150.05) & (frame["t_s"] < 155.9)).any()


def test_cruise_control_with_the_foot_off_is_cut(tmp_path, car, log):
    """Pedal at zero while a drive torque moves the car: the torque does not follow the pedal."""
    drive = (log["v_kmh"] > 20) & (log["torque"] > 10)
    a = int(np.flatnonzero(np.convolve(drive, np.ones(20), "valid") == 20)[0])
    frame, report = read_log(write_tum(tmp_path / "a.csv.gz", _with(log, pedal=lambda p: np.where(
        (np.arange(len(p)) >= a) & (np.arange(len(p)) < a + 50), 0.0, p))), car)
    cuts = _cut(report, "torque", "follow")
    assert cuts and "cruise control" in cuts[0]["reason"]
    assert cuts[0]["start_s"] <= log["t"][a] <= cuts[0]["end_s"]


def test_time_holes_and_steps_back_make_segments_never_interpolated(tmp_path, car, log):
    t = log["t"].copy()
    t[2000:] += 600.0  # a 600 s hole
    frame, report = read_log(write_tum(tmp_path / "a.csv.gz", _with(log, t=lambda _: t)), car)
    assert report["time_breaks"][0]["kind"] == "gap" and report["time_breaks"][0]["step_s"] == pytest.approx(600.1)
    assert frame["segment"].nunique() == 2
    steps = np.diff(frame["t_s"].to_numpy())
    assert np.sum(steps > 0.2) == 1  # the hole stays a hole: no rows invented in it
    assert len(frame) == len(t)


def test_out_of_range_and_not_a_number_cells_are_cut_with_their_reason(tmp_path, car, log):
    def bad_pedal(p):
        p[800:805] = 150.0
        return p
    path = write_tum(tmp_path / "a.csv.gz", _with(log, pedal=bad_pedal))
    text = __import__("gzip").decompress(path.read_bytes()).decode("latin-1").split("\r\n")
    for line, cell in ((1200, "n/a"), (1300, "12,,4")):  # an NA marker; a cell no reader takes for a number
        cells = text[line].split(";")
        cells[4] = cell
        text[line] = ";".join(cells)
    path.write_bytes(__import__("gzip").compress("\r\n".join(text).encode("latin-1")))
    frame, report = read_log(path, car)
    assert _cut(report, "pedal", "range")[0]["rows"] == 5
    assert _cut(report, "torque", "invalid")[0]["first_row"] == 1199
    assert _cut(report, "torque", "invalid")[1]["first_row"] == 1299
    assert any("'Motor Torque [Nm]' are not numbers (first at line 1301)" in note for note in report["notes"])
    assert frame["pedal_pct"].max() <= 100.0


def test_a_flat_elevation_channel_gives_no_grade(tmp_path, car, log):
    frame, report = read_log(write_tum(tmp_path / "a.csv.gz", _with(log, elevation=lambda z: np.full_like(z, 571.0))),
                             car)
    assert "grade_pct" not in frame and "elevation_m" not in frame
    assert report["elevation"]["usable"] is False and "flat" in report["elevation"]["reason"]


def test_import_writes_datasets_the_other_stages_read(tmp_path, car, log):
    src = tmp_path / "logs"
    src.mkdir()
    a = write_tum(src / "TripX1.csv.gz", log)
    b = write_other(src / "TripX2.csv", drive_log(car, cycle="artemis-rural", duration_s=300.0))
    before = {p: _sha(p) for p in (a, b)}
    summary = import_logs([src], car, tmp_path / "out")
    assert {p: _sha(p) for p in (a, b)} == before  # the inputs are only read
    assert summary["logs_imported"] == 2
    doc = json.loads((tmp_path / "out" / "logs.json").read_text())
    assert [r["name"] for r in doc["logs"]] == ["TripX1", "TripX2"]
    ds = read_dataset(tmp_path / "out" / "TripX1" / "dataset.parquet", ["t_s", "vx_mps", "pedal_pct", "torque_nm"])
    assert ds.meta["source"] == "measured/TripX1" and ds.meta["measured"] == "true"
    assert "omega_radps" in json.loads(ds.meta["log"])["derived"]
    from evtorque.pipeline.coverage.analysis import coverage
    from evtorque.pipeline.realism.files import realism_job

    cov = coverage([tmp_path / "out"], tmp_path / "cov", vehicle=car)
    assert cov["visited_bins"] > 0
    real = realism_job([tmp_path / "out" / "TripX1" / "dataset.parquet"])
    assert real["realism"]["measured/TripX1"]["trip"]["valid"] in (True, False)


def test_a_log_that_cannot_be_read_names_the_file_and_the_column(tmp_path, car, log):
    path = write_tum(tmp_path / "a.csv", log, compress=False)
    text = path.read_text(encoding="latin-1").replace("Motor Torque [Nm]", "Motor Torque [kW]")
    path.write_text(text, encoding="latin-1")
    with pytest.raises(InputError, match=r"a\.csv: column 'Motor Torque \[kW\]' is named like the torque but its "
                       r"unit 'kw' is not a torque's; expected one of 'nm'"):
        read_log(path, car)
    path.write_text(text.replace("Motor Torque [kW]", "Something"), encoding="latin-1")
    with pytest.raises(InputError, match=r"a\.csv: no torque column"):
        read_log(path, car)


@needs_measured
def test_the_published_trips_import_as_they_are(tmp_path):
    """The 32 TUM trips: TripA12's two cruise-control stretches are cut with their reason, TripA04's
    flat elevation gives no grade, TripA11's stray cell past the header is noted, the files unchanged."""
    files = [MEASURED / f"TripA{k:02d}.csv.gz" for k in (4, 11, 12)]
    before = [_sha(p) for p in files]
    summary = import_logs(files, "bmw_i3_60ah", tmp_path / "out")
    assert [_sha(p) for p in files] == before
    logs = {r["name"]: r for r in summary["logs"]}
    cruise = [c for c in logs["TripA12"]["cuts"] if c["kind"] == "follow"]
    assert [round(c["start_s"]) for c in cruise] == [643, 861]
    assert logs["TripA04"]["elevation"]["usable"] is False
    ds = pd.read_parquet(tmp_path / "out" / "TripA04" / "dataset.parquet")
    assert "grade_pct" not in ds.columns
    assert logs["TripA11"]["dialect"]["trailing_separator"] is True


def test_a_step_back_in_time_starts_a_segment_placed_after_the_earlier_rows(tmp_path, car, log):
    """A logger restart: the clock goes back 150 s. The rows after it are kept as a new segment
    whose t_s continues after the earlier ones (the dataset's time stays increasing)."""
    t = log["t"].copy()
    t[2000:] -= 150.0
    frame, report = read_log(write_tum(tmp_path / "a.csv.gz", _with(log, t=lambda _: t)), car)
    assert report["time_breaks"][0]["kind"] == "back"
    assert frame["segment"].nunique() == 2 and np.all(np.diff(frame["t_s"].to_numpy()) > 0)


def test_a_pedal_held_to_the_hundredth_while_moving_is_frozen(tmp_path, car, log):
    moving = np.flatnonzero(np.convolve((log["v_kmh"] > 10) & (log["pedal"] > 1), np.ones(150), "valid") == 150)
    a = int(moving[0])

    def hold(p):
        p[a:a + 120] = p[a]
        return p
    _, report = read_log(write_tum(tmp_path / "a.csv.gz", _with(log, pedal=hold)), car)
    cuts = _cut(report, "pedal", "frozen")
    assert len(cuts) == 1 and cuts[0]["rows"] == 120 and "12.0 s" in cuts[0]["reason"]


def test_a_torque_held_while_the_foot_moves_the_pedal_is_cruise_control(tmp_path, car, log):
    """The controller holds 40 Nm at 60 km/h while the resting foot wanders over 8 % of pedal."""
    n = len(log["t"])
    a = n // 2
    k = np.arange(n)
    inside = (k >= a) & (k < a + 80)
    held = _with(log, torque=lambda tq: np.where(inside, 40.0, tq),
                 pedal=lambda p: np.where(inside, 30.0 + 8.0 * np.sin(k / 10.0), p),
                 v_kmh=lambda v: np.where(inside, 60.0 + 0.01 * (k - a), v))
    _, report = read_log(write_tum(tmp_path / "a.csv.gz", held), car)
    cuts = [c for c in _cut(report, "torque", "follow") if "held at 40 Nm" in c["reason"]]
    assert cuts and cuts[0]["start_s"] <= log["t"][a] + 0.5
