"""Drive cycles: Artemis-style generator, PCHIP resampling and CSV import."""

import json
from functools import lru_cache

import numpy as np
import pytest

from evtorque.pipeline.cycles.csv_file import _pchip
from evtorque.pipeline.cycles import CYCLE_NAMES, CycleTrace, artemis_cycle, load_cycle_csv, resolve_cycle
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.realism.grid import acceleration_mps2, resample_1hz
from evtorque.pipeline.realism.human import count_stops, human_figures
from evtorque.pipeline.realism.rde import bin_dynamics

# Published CADC figures (André 2004, Sci. Total Environ. 334-335): duration s, distance m,
# top speed km/h.
FIGURES = {
    "artemis-urban": (993.0, 4870.0, 57.7),
    "artemis-rural": (1082.0, 17270.0, 111.5),
    "artemis-motorway130": (1068.0, 28740.0, 131.8),
    "artemis-motorway150": (1068.0, 29550.0, 150.4),
}
SEEDS = (0, 1, 7, 123)


@lru_cache(maxsize=None)
def cycle(name, seed=0):
    return artemis_cycle(name, seed=seed)


# ------------------------------------------------------------------ Artemis-style generator


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("name", CYCLE_NAMES)
def test_artemis_cycle_meets_published_figures(name, seed):
    """Duration, distance and top speed within 3 % of the CADC figures, for every seed."""
    duration_s, distance_m, vmax_kmh = FIGURES[name]
    trace = cycle(name, seed)
    assert trace.duration_s == pytest.approx(duration_s, rel=0.03)
    assert trace.distance_m == pytest.approx(distance_m, rel=0.03)
    assert trace.max_speed_mps * 3.6 == pytest.approx(vmax_kmh, rel=0.03)
    # the calibration is deterministic, not lucky: it hits the figures far inside 3 %
    assert trace.duration_s == pytest.approx(duration_s, abs=0.1)
    assert trace.distance_m == pytest.approx(distance_m, rel=1e-4)
    assert trace.max_speed_mps * 3.6 == pytest.approx(vmax_kmh, rel=1e-6)


@pytest.mark.parametrize("name", CYCLE_NAMES)
def test_artemis_cycle_grid_rest_and_no_grade(name):
    """0.1 s grid from 0 s; at rest at the start and at the end; speeds >= 0; flat road."""
    trace = cycle(name)
    assert trace.t_s[0] == 0.0
    np.testing.assert_allclose(np.diff(trace.t_s), 0.1, rtol=1e-9)
    assert trace.speed_mps[:10].max() == 0.0 and trace.speed_mps[-10:].max() == 0.0
    assert trace.speed_mps.min() >= 0.0
    assert trace.grade_pct is None


@pytest.mark.parametrize("seed", (0, 1))
@pytest.mark.parametrize("name", CYCLE_NAMES)
def test_artemis_cycle_is_followable(name, seed):
    """Drivable by a compact BEV, with a human jerk.

    Accelerations within a Leaf-class limit (about 2.8 m/s2 at low speed, falling to about
    0.6 m/s2 at 130 km/h); braking up to 5 m/s2 on the 0.1 s grid, well inside the brake's
    ~8 m/s2 (the official tables brake at up to -3.8 m/s2 at 1 Hz); jerk mostly a few m/s3.
    """
    trace = cycle(name, seed)
    v = trace.speed_mps
    accel = np.diff(v) / 0.1
    jerk = np.diff(accel) / 0.1
    v_mid = 0.5 * (v[1:] + v[:-1])
    assert accel.max() <= 3.0
    assert accel.min() >= -5.0
    assert np.abs(jerk).max() <= 10.0
    assert np.percentile(np.abs(jerk), 99) <= 5.0
    assert accel[v_mid > 100 / 3.6].max(initial=0.0) <= 0.8  # weak acceleration at speed
    assert accel[v_mid > 130 / 3.6].max(initial=0.0) <= 0.7


def test_artemis_cycles_have_their_character():
    """Urban: many stops, long standstill; motorway: mostly above 90 km/h, stops only at ends."""
    urban = cycle("artemis-urban").speed_mps
    starts = np.flatnonzero((urban[1:] > 0.0) & (urban[:-1] == 0.0))
    assert len(starts) >= 8
    assert 0.15 <= np.mean(urban == 0.0) <= 0.35
    motorway = cycle("artemis-motorway130").speed_mps
    assert np.mean(motorway > 90 / 3.6) > 0.6
    assert np.mean(motorway == 0.0) < 0.03


# Driving character measured by us from the official CADC speed tables at 1 Hz: steady share
# of the moving time in %, accel std while moving m/s2, RPA m/s2, min accel m/s2, stops.
OFFICIAL_CHARACTER = {
    "artemis-urban": (4.0, 0.86, 0.30, -2.8, 23),
    "artemis-rural": (12.0, 0.59, 0.16, -3.8, 4),
    "artemis-motorway130": (16.0, 0.51, 0.11, -2.9, 2),
    "artemis-motorway150": (16.0, 0.51, 0.11, -2.9, 2),
}


def character(trace):
    """(steady share %, accel std m/s2, RPA m/s2, min accel m/s2, stops), from the realism stage.

    Its 1 Hz grid and central-difference acceleration (RDE Appendix 7a); RPA over the whole
    cycle (one bin holding every point); stops as :func:`pipeline.realism.human.count_stops`.
    """
    _, v = resample_1hz(trace.t_s, trace.speed_mps)
    a = acceleration_mps2(v)
    human = human_figures(v, a)
    return (human["steady_share_pct"], human["accel_std_mps2"], bin_dynamics(v, a)["rpa_mps2"],
            human["accel_min_mps2"], count_stops(v))


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("name", CYCLE_NAMES)
def test_artemis_cycle_drives_like_the_official_tables(name, seed):
    """Not a cruise control: steady share within 5 points of the official, accel std, RPA,
    hardest braking and number of stops within 25 %."""
    steady, std, rpa, a_min, stops = character(cycle(name, seed))
    o_steady, o_std, o_rpa, o_min, o_stops = OFFICIAL_CHARACTER[name]
    assert steady == pytest.approx(o_steady, abs=5.0)
    assert std == pytest.approx(o_std, rel=0.25)
    assert rpa == pytest.approx(o_rpa, rel=0.25)
    assert a_min == pytest.approx(o_min, rel=0.25)
    assert stops == pytest.approx(o_stops, rel=0.25)


@pytest.mark.parametrize("name", CYCLE_NAMES)
def test_artemis_cycle_deterministic_by_seed(name):
    """Same seed -> identical arrays; another seed -> another shape."""
    a = artemis_cycle(name, seed=5)
    b = artemis_cycle(name, seed=5)
    c = artemis_cycle(name, seed=6)
    assert np.array_equal(a.speed_mps, b.speed_mps) and np.array_equal(a.t_s, b.t_s)
    assert a.metadata == b.metadata
    assert np.abs(a.speed_mps - c.speed_mps).max() > 2.0


def test_artemis_metadata_says_not_official():
    meta = cycle("artemis-motorway130").metadata
    assert meta["kind"] == "artemis-style"
    assert meta["official"] is False
    assert "not the official speed table" in meta["note"]
    assert meta["seed"] == 0
    assert meta["target_distance_m"] == 28740.0
    assert "André" in meta["source_of_targets"]
    json.dumps(meta)  # goes into Parquet metadata as JSON


def test_artemis_other_sample_time_keeps_figures():
    trace = artemis_cycle("artemis-rural", seed=3, sample_time_s=0.5)
    assert trace.sample_time_s == pytest.approx(0.5)
    assert trace.duration_s == pytest.approx(1082.0)
    assert trace.distance_m == pytest.approx(17270.0, rel=1e-4)


@pytest.mark.parametrize("kwargs, field", [
    ({"name": "artemis-highway"}, "artemis-urban"),
    ({"name": "artemis-urban", "seed": -1}, "seed"),
    ({"name": "artemis-urban", "seed": 1.5}, "seed"),
    ({"name": "artemis-urban", "sample_time_s": 0.0}, "sample_time_s"),
])
def test_artemis_bad_arguments(kwargs, field):
    with pytest.raises(InputError, match=field):
        artemis_cycle(**kwargs)


def test_cycle_trace_is_read_only_and_checks_shapes():
    trace = cycle("artemis-urban")
    with pytest.raises(ValueError):
        trace.speed_mps[0] = 1.0
    with pytest.raises(ValueError, match="speed_mps"):
        CycleTrace("x", np.arange(3.0), np.zeros(4), None, {})
    with pytest.raises(ValueError, match="grade_pct"):
        CycleTrace("x", np.arange(3.0), np.zeros(3), np.zeros(2), {})


# ------------------------------------------------------------------ PCHIP


def test_pchip_interpolates_nodes_and_lines():
    x = np.array([0.0, 1.0, 2.5, 3.0, 5.0])
    y = 2.0 * x - 1.0
    x_new = np.linspace(0.0, 5.0, 51)
    np.testing.assert_allclose(_pchip(x, y, x), y)
    np.testing.assert_allclose(_pchip(x, y, x_new), 2.0 * x_new - 1.0, atol=1e-12)
    np.testing.assert_allclose(_pchip(x[:2], y[:2], x_new[:11]), 2.0 * x_new[:11] - 1.0)


def test_pchip_is_smooth():
    """Continuous slope at the nodes (a driver model gets no acceleration steps), unlike linear."""
    x = np.arange(13.0)
    y = 10.0 + 5.0 * np.sin(x / 2.0)
    x_new = np.linspace(0.0, 12.0, 1201)
    slope = np.diff(_pchip(x, y, x_new)) / 0.01
    assert np.abs(np.diff(slope)).max() < 0.1  # linear interpolation: 1.2 at the nodes
    assert np.abs(_pchip(x, y, x_new) - (10.0 + 5.0 * np.sin(x_new / 2.0))).max() < 0.15


def test_pchip_preserves_shape():
    """A stop after a fast deceleration: no dip below 0, no overshoot above the data."""
    x = np.arange(8.0)
    y = np.array([20.0, 19.0, 10.0, 0.0, 0.0, 0.0, 15.0, 15.0])
    out = _pchip(x, y, np.linspace(0.0, 7.0, 701))
    assert out.min() >= 0.0
    assert out.max() <= 20.0
    assert np.all(np.diff(out[:300]) <= 1e-12)  # monotone where the data are
    assert np.all(out[300:500] == 0.0)  # the stop stays a stop
    assert np.all(out[600:] <= 15.0 + 1e-12)


# ------------------------------------------------------------------ CSV import


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def cycle_csv(tmp_path, name, trace, step, header, sep=",", scale=3.6, decimal="."):
    lines = [header]
    for t, v in zip(trace.t_s[::step], trace.speed_mps[::step] * scale):
        line = f"{t:.1f}{sep}{v:.6f}"
        lines.append(line.replace(".", decimal))
    return write(tmp_path, name, "\n".join(lines) + "\n")


def test_csv_comma_and_semicolon_give_the_same_trace(tmp_path):
    trace = cycle("artemis-urban")
    comma = load_cycle_csv(cycle_csv(tmp_path, "a.csv", trace, 10, "t_s,speed_kmh"))
    semi = load_cycle_csv(cycle_csv(tmp_path, "b.csv", trace, 10, "t [s];v [km/h]", sep=";",
                                    decimal=","))
    assert comma.metadata["separator"] == "," and semi.metadata["separator"] == ";"
    np.testing.assert_array_equal(comma.speed_mps, semi.speed_mps)
    assert comma.distance_m == pytest.approx(trace.distance_m, rel=0.005)


def test_csv_kmh_and_mph_give_the_same_distance(tmp_path):
    trace = cycle("artemis-motorway130")
    kmh = load_cycle_csv(cycle_csv(tmp_path, "kmh.csv", trace, 10, "time,speed_kmh"))
    mph = load_cycle_csv(cycle_csv(tmp_path, "mph.csv", trace, 10, "time,speed (mph)",
                                   scale=1.0 / 0.44704))
    assert mph.metadata["speed_unit"] == "mph"
    assert mph.distance_m == pytest.approx(kmh.distance_m, rel=1e-6)
    assert kmh.max_speed_mps * 3.6 == pytest.approx(131.8, rel=1e-3)


@pytest.mark.parametrize("name", ("artemis-urban", "artemis-motorway150"))
def test_csv_1hz_and_10hz_give_the_same_distance(tmp_path, name):
    trace = cycle(name)
    fast = load_cycle_csv(cycle_csv(tmp_path, "10hz.csv", trace, 1, "t,v [km/h]"))
    slow = load_cycle_csv(cycle_csv(tmp_path, "1hz.csv", trace, 10, "t,v [km/h]"))
    assert slow.metadata["source_sample_time_s"] == pytest.approx(1.0)
    assert fast.metadata["source_sample_time_s"] == pytest.approx(0.1)
    assert slow.t_s.shape == fast.t_s.shape == trace.t_s.shape
    assert slow.distance_m == pytest.approx(fast.distance_m, rel=0.005)
    assert fast.distance_m == pytest.approx(trace.distance_m, rel=1e-5)
    assert slow.speed_mps.min() >= 0.0


@pytest.mark.parametrize("header, unit", [
    ("t,speed_kmh", None),
    ("time [s];v [km/h]", None),
    ("t_s,speed (mph)", None),
    ("Time (s),Vehicle Speed [m/s]", None),
    ("time_ms,v_kmh", None),
    ("t,v", "km/h"),
    ("t,speed", "m/s"),
    ("zeit;geschwindigkeit", "mph"),
])
def test_csv_units_from_header_or_argument(tmp_path, header, unit):
    """36 km/h (10 m/s) held for 10 s is 100 m, whatever the spelling of the unit."""
    to_file = {"km/h": 36.0, "kmh": 36.0, "mph": 10.0 / 0.44704, "m/s": 10.0}
    spelled = unit or next(u for u in ("km/h", "kmh", "mph", "m/s") if u in header.lower())
    t_scale = 1000.0 if "ms" in header.split(",")[0] else 1.0
    sep = ";" if ";" in header else ","
    rows = [f"{t * t_scale:g}{sep}{to_file[spelled]:.9f}" for t in range(11)]
    trace = load_cycle_csv(write(tmp_path, "c.csv", "\n".join([header, *rows])), unit=unit)
    assert trace.t_s.shape == (101,)
    assert trace.duration_s == pytest.approx(10.0)
    assert trace.distance_m == pytest.approx(100.0, rel=1e-6)
    np.testing.assert_allclose(trace.speed_mps, 10.0, rtol=1e-6)


def test_csv_uneven_sampling_is_resampled_without_overshoot(tmp_path):
    """Logger rows at uneven times: a ramp and a hold come out on the 0.1 s grid, exactly."""
    t = [0.0, 0.7, 1.9, 3.0, 4.4, 5.0, 6.3, 8.0]
    v = [0.0, 0.7, 1.9, 3.0, 3.0, 3.0, 3.0, 3.0]  # 1 m/s2 up to 3 m/s, then hold
    text = "t,v [m/s]\n" + "".join(f"{a},{b}\n" for a, b in zip(t, v))
    trace = load_cycle_csv(write(tmp_path, "log.csv", text))
    assert trace.t_s.shape == (81,)
    assert trace.metadata["source_evenly_spaced"] is False
    np.testing.assert_allclose(trace.speed_mps[30:], 3.0, atol=1e-12)
    assert np.all(np.diff(trace.speed_mps) >= -1e-12) and trace.speed_mps.max() <= 3.0 + 1e-12


def test_csv_several_cycles_chosen_by_name(tmp_path):
    text = "t,urban_kmh,rural_kmh\n0,0,0\n1,10,50\n2,20,60\n3,0,0\n"
    path = write(tmp_path, "cadc.csv", text)
    with pytest.raises(InputError, match="speed_column") as info:
        load_cycle_csv(path)
    assert "urban_kmh" in str(info.value) and "rural_kmh" in str(info.value)
    rural = load_cycle_csv(path, speed_column="rural_kmh")
    assert rural.name == "cadc:rural_kmh"
    assert rural.speed_mps[10] == pytest.approx(50 / 3.6)
    urban = load_cycle_csv(path, speed_column="urban")  # name without its unit also matches
    assert urban.speed_mps[20] == pytest.approx(20 / 3.6)


def test_csv_grade_offset_comments_and_metadata(tmp_path):
    text = ("# exported from the bench\n\nt [s];v [km/h];grade [%];gear\n"
            "100;0;1,5;1\n101;3,6;2;1\n# pause\n102;7,2;-1;2\n\n")
    trace = load_cycle_csv(write(tmp_path, "g.csv", text))
    assert trace.t_s[0] == 0.0 and trace.duration_s == pytest.approx(2.0)
    assert trace.speed_mps[10] == pytest.approx(1.0)
    assert trace.grade_pct[0] == pytest.approx(1.5) and trace.grade_pct[-1] == pytest.approx(-1.0)
    meta = trace.metadata
    assert meta["source_time_offset_s"] == 100.0 and meta["grade_column"] == "grade [%]"
    assert meta["kind"] == "csv" and meta["source_rows"] == 3 and meta["file"].endswith("g.csv")
    json.dumps(meta)
    flat = load_cycle_csv(write(tmp_path, "f.csv", "t,v [m/s]\n0,1\n1,2\n"))
    assert flat.grade_pct is None


BAD_FILES = [
    # (file text, options, substrings the message must hold besides the file name)
    ("t,v [km/h]\n0,1\n1,2\n", {"speed_column": "speed"}, ["'speed'", "no such column"]),
    ("t,v [km/h]\n0,1\n1,2\n", {"grade_column": "grade"}, ["'grade'", "no such column"]),
    ("x,v [km/h]\n0,1\n1,2\n", {}, ["no time column", "time_column"]),
    ("t,v [km/h]\n0,1\n1,fast\n2,3\n", {}, ["line 3", "'v [km/h]'", "'fast' is not a number"]),
    ("t,v [km/h]\n0,1\n1,2\n2,nan\n", {}, ["line 4", "'v [km/h]'", "NaN"]),
    ("t,v [km/h]\n0,1\n1,\n2,3\n", {}, ["line 3", "'v [km/h]'", "empty cell"]),
    ("t,v [km/h]\n0,1\n1\n2,3\n", {}, ["line 3", "field"]),
    ("t,v [km/h]\n0,1\n1,2\n1,3\n", {}, ["line 4", "'t'", "increasing"]),
    ("t,v [km/h]\n0,1\n2,2\n1,3\n", {}, ["line 4", "'t'", "increasing"]),
    ("t,v [km/h]\n0,1\n1,-2\n2,3\n", {}, ["line 3", "'v [km/h]'", "negative"]),
    ("t,v [mph]\n0,1\n1,190\n2,3\n", {}, ["line 3", "'v [mph]'", "300 km/h"]),
    ("t,v [km/h],grade [%]\n0,1,2\n1,2,80\n", {}, ["line 3", "'grade [%]'", "grade"]),
    ("t,v [km/h]\n0,1\n", {}, ["1 data row", "at least two"]),
    ("t,v [km/h]\n", {}, ["0 data row", "at least two"]),
    ("", {}, ["empty"]),
    ("\n  \n", {}, ["empty"]),
    ("time speed\n0 1\n1 2\n", {}, ["line 1", "',' or ';'"]),
    ("t,v\n0,1\n1,2\n", {}, ["'v'", "no speed unit"]),
    ("t,v [km/h]\n0,1\n1,2\n", {"unit": "mph"}, ["'v [km/h]'", "km/h", "mph"]),
    ("t,v [ft/s]\n0,1\n1,2\n", {}, ["'v [ft/s]'", "km/h, m/s or mph"]),
    ("t [h],v [km/h]\n0,1\n1,2\n", {}, ["'t [h]'", "s, ms or min"]),
    ("t,v [km/h]\n0,1\n0.01,2\n", {}, ["'t'", "spans"]),
]


@pytest.mark.parametrize("text, options, expected", BAD_FILES)
def test_csv_bad_files_name_file_and_place(tmp_path, text, options, expected):
    path = write(tmp_path, "bad_cycle.csv", text)
    with pytest.raises(InputError) as info:
        load_cycle_csv(path, **options)
    message = str(info.value)
    assert "\n" not in message
    assert str(path) in message
    for part in expected:
        assert part in message


def test_csv_missing_file_and_bad_options(tmp_path):
    missing = tmp_path / "nope.csv"
    with pytest.raises(InputError, match="no such file") as info:
        load_cycle_csv(missing)
    assert str(missing) in str(info.value)
    with pytest.raises(InputError, match="is a directory"):
        load_cycle_csv(tmp_path)
    path = write(tmp_path, "ok.csv", "t,v\n0,1\n1,2\n")
    with pytest.raises(InputError, match="unit: 'kmh'"):
        load_cycle_csv(path, unit="kmh")
    with pytest.raises(InputError, match="sample_time_s"):
        load_cycle_csv(path, unit="km/h", sample_time_s=-0.1)


# ------------------------------------------------------------------ resolve_cycle


def test_resolve_cycle_name_or_file(tmp_path):
    built_in = resolve_cycle("artemis-urban", seed=4)
    assert built_in.name == "artemis-urban" and built_in.metadata["seed"] == 4
    path = write(tmp_path, "mine.csv", "t;v\n0;0\n1;3,6\n2;0\n")
    mine = resolve_cycle(path, unit="km/h")
    assert mine.name == "mine" and mine.speed_mps[10] == pytest.approx(1.0)


def test_resolve_cycle_errors(tmp_path):
    with pytest.raises(InputError) as info:
        resolve_cycle("artemis-city")
    message = str(info.value)
    assert "'artemis-city'" in message
    assert all(name in message for name in CYCLE_NAMES)
    with pytest.raises(InputError, match="unit"):
        resolve_cycle("artemis-urban", unit="km/h")


def test_csv_auto_detection_ignores_other_units(tmp_path):
    """'engine speed [rpm]' is not a vehicle speed: the one km/h column is chosen."""
    text = "time [s],engine speed [rpm],vehicle speed [km/h],slope [%]\n0,800,0,1\n1,1500,18,1\n"
    trace = load_cycle_csv(write(tmp_path, "obd.csv", text))
    assert trace.metadata["speed_column"] == "vehicle speed [km/h]"
    assert trace.metadata["grade_column"] == "slope [%]"
    assert trace.name == "obd"
    assert trace.speed_mps[-1] == pytest.approx(5.0)


def test_a_cycle_starts_at_the_state_of_charge_asked_for(tmp_path, capsys):
    """--soc 60: the dataset's charge starts there and the summary says so; by default 90 % (at most
    where the car's charge ends: the calibrated i3's ceiling ends it at 91.3 %); 0 or 120 are
    refused in one line naming --soc, nothing written, and so is a lap's before it is built."""
    import pandas as pd

    from evtorque.pipeline.cli import main

    out = tmp_path / "c60"
    assert main(["cycle", "artemis-urban", "--soc", "60", "--vehicle", "bmw_i3_60ah_calibrated", "--regen",
                 "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    soc = pd.read_parquet(out / "dataset.parquet")["soc_pct"]
    assert summary["initial_soc_pct"] == 60.0 and soc.iloc[0] == pytest.approx(60.0, abs=0.01)
    assert soc.iloc[-1] < 60.0
    assert main(["cycle", "artemis-urban", "--vehicle", "bmw_i3_60ah_calibrated", "--out", str(tmp_path / "c")]) == 0
    assert json.loads((tmp_path / "c" / "summary.json").read_text())["initial_soc_pct"] == 90.0
    capsys.readouterr()
    assert main(["generate", "--scenario", "rwd_loop", "--seed", "0", "--soc", "-5", "--out",
                 str(tmp_path / "lap")]) == 2  # refused before the scenario is built
    assert "--soc" in capsys.readouterr().err and not (tmp_path / "lap").exists()
    for bad in ("0", "120"):
        capsys.readouterr()
        assert main(["cycle", "artemis-urban", "--soc", bad, "--out", str(tmp_path / f"bad{bad}")]) == 2
        err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
        assert len(err) == 1 and "--soc" in err[0] and "(0, 100]" in err[0]
        assert not (tmp_path / f"bad{bad}").exists()


def test_a_cycle_is_driven_by_the_driver_asked_for(tmp_path, capsys):
    """--driver i3_drivers: the i3's one-pedal drivers lift off where the default driver eases (the
    summary names the driver); a driver file with a field that is no driver parameter is refused
    in one line naming the file and the field, nothing written."""
    import pandas as pd

    from evtorque.pipeline.cli import main

    runs = {}
    for name in ("default", "i3_drivers"):
        out = tmp_path / name
        assert main(["cycle", "artemis-urban", "--vehicle", "bmw_i3_60ah_calibrated", "--regen", "--soc", "70",
                     "--driver", name, "--out", str(out)]) == 0
        assert json.loads((out / "summary.json").read_text())["driver"] == name
        runs[name] = pd.read_parquet(out / "dataset.parquet")
    zero = {k: float(((d["pedal_pct"] == 0.0) & (d["vx_mps"] > 3.0)).mean()) for k, d in runs.items()}
    assert zero["i3_drivers"] > 1.5 * zero["default"]
    bad = tmp_path / "me.toml"
    bad.write_text("[driver]\nfoot = 1\n")
    capsys.readouterr()
    assert main(["cycle", "artemis-urban", "--driver", str(bad), "--out", str(tmp_path / "x")]) == 2
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert len(err) == 1 and "me.toml" in err[0] and "'foot'" in err[0] and not (tmp_path / "x").exists()
