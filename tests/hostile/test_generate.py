"""`evtorque generate`: bad options, bad scenario files and bad output folders are one line and
exit 2 with nothing written; a run that fails its physics check is one line and exit 1 (with
--accept-infeasible it is written and marked); an earlier output is replaced as a whole."""

import json
import re
from pathlib import Path

import pytest

from tests.hostile.conftest import BAD_VEHICLES, bad_vehicle, edit_toml, snapshot

SHORT = ("--duration-s", "20")


def _gen(scenario, out, *extra, seed="0"):
    return ("generate", "--scenario", scenario, "--seed", seed, "--out", out, *extra)


@pytest.mark.parametrize("seed, pattern", [
    ("2147483648", r"seed: 2147483648; expected an integer in 0\.\.2147483647"),  # SUMO's C int
    ("-1", r"seed: -1; expected an integer in 0\.\.2147483647"),
])
def test_seed_out_of_range(cli, small_scenario, tmp_path, seed, pattern):
    cli.refused(pattern, *_gen(small_scenario, tmp_path / "out", *SHORT, seed=seed), watch=[tmp_path])


@pytest.mark.parametrize("duration", ["nan", "0", "inf", "-5", "1e9"])
def test_duration_not_a_sane_span(cli, small_scenario, tmp_path, duration):
    cli.refused(r"duration_s: .*; expected simulated seconds in 1\.\.86400",
                *_gen(small_scenario, tmp_path / "out", "--duration-s", duration), watch=[tmp_path])


def test_out_is_a_plain_file(cli, small_scenario, tmp_path):
    (tmp_path / "out").write_text("mine")
    cli.refused(r"out: exists and is not a folder", *_gen(small_scenario, tmp_path / "out", *SHORT), watch=[tmp_path])


def test_out_under_a_file(cli, small_scenario, tmp_path):
    (tmp_path / "file").write_text("mine")
    cli.refused(r"file is not a folder", *_gen(small_scenario, tmp_path / "file" / "out", *SHORT), watch=[tmp_path])


@pytest.mark.parametrize("out", ["/proc/evtorque-out", "/proc/self/evtorque-out", "/sys/evtorque-out"])
def test_out_where_nothing_can_be_written(cli, small_scenario, out):
    cli.refused(r"cannot write in .*; expected a writable folder", *_gen(small_scenario, out, *SHORT))
    assert not Path(out).exists()


def test_out_empty_string_is_not_the_current_folder(cli, small_scenario, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    cli.refused(r"argument --out: '' is empty", *_gen(small_scenario, "", *SHORT), watch=[tmp_path])


def test_out_is_the_current_folder(cli, small_scenario, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "notes.txt").write_text("mine")
    cli.refused(r"is the current folder", *_gen(small_scenario, ".", *SHORT, "--overwrite"), watch=[tmp_path])


def test_out_with_other_files_is_refused_without_overwrite(cli, small_scenario, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "thesis.tex").write_text("mine")
    cli.refused(r"holds other files \(first: thesis\.tex\); expected a new or empty folder or an earlier "
                r"dataset output \(--overwrite", *_gen(small_scenario, out, *SHORT), watch=[tmp_path])


def test_fill_gaps_inside_out_is_refused(cli, small_scenario, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "coverage.json").write_text('{"gaps": []}')
    cli.refused(r"holds the input .*coverage\.json",
                *_gen(small_scenario, out, *SHORT, "--overwrite", "--fill-gaps", out / "coverage.json"),
                watch=[tmp_path])


def _file(name: str, data: bytes | None):
    def make(folder: Path) -> Path:
        if data is None:
            return folder if name == "." else folder / name
        (folder / name).write_bytes(data)
        return folder / name
    return make


@pytest.mark.parametrize("make, pattern", [
    (_file(".", None), r"is a directory; expected a coverage\.json"),
    (_file("nope.json", None), r"nope\.json: no such file"),
    (_file("bin.json", b"\xff\xfe\x00"), r"bin\.json: not text"),
    (_file("list.json", b'{"gaps": [1]}'), r"list\.json: field 'bin_width' missing"),
    (_file("cut.json", b'{"gaps": [{"size_bins"'), r"cut\.json: not valid JSON"),
])
def test_fill_gaps_file_is_not_a_coverage_result(cli, small_scenario, tmp_path, make, pattern):
    cli.refused(pattern, *_gen(small_scenario, tmp_path / "out", *SHORT, "--fill-gaps", make(tmp_path)),
                watch=[tmp_path])


@pytest.mark.parametrize("vehicle, pattern", [
    ("{tmp}", r"is a directory; expected a vehicle parameter TOML file"),
    ("{tmp}/nowhere.toml", r"nowhere\.toml: file not found"),
    ("tesla_roadster", r"vehicle 'tesla_roadster': no file tesla_roadster\.toml"),
])
def test_vehicle_is_not_a_parameter_file(cli, small_scenario, tmp_path, vehicle, pattern):
    cli.refused(pattern, *_gen(small_scenario, tmp_path / "out", *SHORT, "--vehicle", vehicle.format(tmp=tmp_path)),
                watch=[tmp_path])


@pytest.mark.parametrize("old, new, field, expected", BAD_VEHICLES, ids=[f"{c[2]}={c[1].split(' = ')[1]}"
                                                                        for c in BAD_VEHICLES])
def test_vehicle_beyond_physics(cli, small_scenario, tmp_path, old, new, field, expected):
    path = bad_vehicle(tmp_path, old, new)
    cli.refused(rf"{re.escape(str(path))}: field '{field}' = .*; expected .*{expected}",
                *_gen(small_scenario, tmp_path / "out", *SHORT, "--vehicle", path), watch=[tmp_path])


@pytest.mark.parametrize("old, new, pattern", [
    ("cycle_time_s = 80", 'cycle_time_s = "eighty"', r"\[signals\]: field cycle_time_s = 'eighty'; expected a number"),
    ("cycle_time_s = 80", "cycle_time_s = 1e6", r"field cycle_time_s = 1000000\.0; expected a number >= 10 and <= 600"),
    ("[traffic]", "traffic = 5", r"traffic = 5; expected a table \[traffic\]"),
    ("[route]", 'route = "abc"', r"route = 'abc'; expected a table \[route\]"),
    ('name = "small_loop"', "name = 5", r"name = 5; expected a string"),
    ('half_offset = ["g0_1"]', 'half_offset = "g0_1"', r"field half_offset = 'g0_1'; expected a list"),
    ("step_length_s = 0.1", "step_length_s = 7", r"field step_length_s = 7; expected a number > 0 and <= 1"),
    ("step_length_s = 0.1", "step_length_s = 0", r"field step_length_s = 0; expected a number > 0"),
    ("max_duration_s = ", "max_duration_s = 1e12 #", r"field max_duration_s = 1000000000000\.0; expected"),
    ('vtype = "ego"', "vtype = 3", r"\[ego\]: field vtype = 3; expected the id of a vType"),
    ('vtype = "ego"', 'vtype = "racer"', r"vtypes\.add\.xml: no vType 'racer' \(the \[ego\] vtype\)"),
    ('vtypes = "vtypes.add.xml"', 'vtypes = ["a"]', r"field vtypes = \['a'\]; expected a file name"),
    ("step_length_s = 0.1", "speed = 3\nstep_length_s = 0.1", r"\[run\]: unknown field speed"),
    ("name = ", "colour = 'red'\nname = ", r"unknown key 'colour'"),
    ("window_ahead_m = 1500.0", "window_ahead_m = 1e9",
     r"\[traffic\]: field window_ahead_m = 1000000000\.0; expected a number > 0 and <= 100000"),
    ("accel_sporty_mps2 = 5.0", "accel_sporty_mps2 = 50.0", r"field accel_sporty_mps2 = 50\.0; expected .*<= 10\.8"),
])
def test_scenario_toml_field_of_the_wrong_type_or_size(cli, scenario_copy, tmp_path, old, new, pattern):
    if old.startswith("[") and "=" in new:  # a table given as a plain value: drop the table
        text = (scenario_copy / "scenario.toml").read_text()
        head, rest = text.split(f"\n{old}\n", 1)
        tail = rest[rest.index("\n[") :] if "\n[" in rest else ""
        (scenario_copy / "scenario.toml").write_text(f"{new}\n{head}{tail}")
    else:
        edit_toml(scenario_copy, old, new)
    cli.refused(pattern, *_gen(scenario_copy, tmp_path / "out", *SHORT), watch=[tmp_path])


def test_scenario_toml_not_toml(cli, scenario_copy, tmp_path):
    (scenario_copy / "scenario.toml").write_bytes(b"\x89PNG\r\n\x1a\n")
    cli.refused(r"scenario\.toml: not (UTF-8 text|valid TOML)", *_gen(scenario_copy, tmp_path / "out", *SHORT),
                watch=[tmp_path])


def test_scenario_toml_is_a_folder(cli, scenario_copy, tmp_path):
    (scenario_copy / "scenario.toml").unlink()
    (scenario_copy / "scenario.toml").mkdir()
    cli.refused(r"scenario\.toml: is a directory; expected a scenario folder", *_gen(scenario_copy, tmp_path / "out"),
                watch=[tmp_path])


@pytest.mark.parametrize("attribute, pattern", [
    ('accel="2.0"', r"vType 'ego' accel='abc'; expected a positive number"),
    ('decel="3.5"', r"vType 'ego' decel='abc'; expected a positive number"),
])
def test_vtype_attribute_not_a_number(cli, scenario_copy, tmp_path, attribute, pattern):
    path = scenario_copy / "vtypes.add.xml"
    name = attribute.split("=")[0]
    path.write_text(path.read_text().replace(attribute, f'{name}="abc"', 1))
    cli.refused(pattern, *_gen(scenario_copy, tmp_path / "out", *SHORT), watch=[tmp_path])


def test_vtypes_without_background(cli, scenario_copy, tmp_path):
    path = scenario_copy / "vtypes.add.xml"
    path.write_text(path.read_text().replace('vTypeDistribution id="background"', 'vTypeDistribution id="others"'))
    cli.refused(r"no vTypeDistribution 'background'", *_gen(scenario_copy, tmp_path / "out", *SHORT), watch=[tmp_path])


def test_vtype_sumo_rejects_is_an_input_error(cli, scenario_copy, tmp_path):
    """What our checks do not know SUMO refuses at start: still exit 2, with SUMO's own reason."""
    path = scenario_copy / "vtypes.add.xml"
    path.write_text(path.read_text().replace('carFollowModel="EIDM"', 'carFollowModel="Warp9"', 1))
    cli.refused(r"SUMO refused to load them \(Error: .*Warp9", *_gen(scenario_copy, tmp_path / "out", *SHORT),
                watch=[tmp_path / "out"])  # the network itself builds (build/ is its cache)
    assert not (tmp_path / "out").exists() and not list(scenario_copy.glob(".*"))


def test_depart_pos_beyond_the_first_edge(cli, scenario_copy, tmp_path):
    edit_toml(scenario_copy, "depart_pos_m = 20.0", "depart_pos_m = 1e9")
    cli.refused(r"\[route\]: depart_pos_m = 1e\+09; expected a position on the first route edge 'row0_0'",
                *_gen(scenario_copy, tmp_path / "out", *SHORT), watch=[tmp_path])
    assert not (scenario_copy / "build").exists()


@pytest.mark.skipif(hasattr(__import__("os"), "geteuid") and __import__("os").geteuid() == 0,
                    reason="root writes into read-only folders")
def test_read_only_scenario_folder_without_build(cli, scenario_copy, tmp_path):
    scenario_copy.chmod(0o555)
    try:
        cli.refused(r"cannot write build/", *_gen(scenario_copy, tmp_path / "out", *SHORT), watch=[tmp_path])
    finally:
        scenario_copy.chmod(0o755)


# ---- the physics check and the output rule, on real (short) SUMO runs ------------------------
@pytest.fixture(scope="module")
def weak_car(tmp_path_factory) -> Path:
    """The Leaf with a 6 kW, 40 Nm motor: it cannot follow the SUMO ego's starts."""
    from evtorque.vehicle.parameters import _params_dir

    text = (_params_dir() / "leaf_2011.toml").read_text()
    text = text.replace("motor_power_max_w = 80000.0", "motor_power_max_w = 6000.0")
    text = text.replace("motor_torque_peak_nm = 280.0", "motor_torque_peak_nm = 40.0")
    path = tmp_path_factory.mktemp("weak") / "weak.toml"
    path.write_text(text)
    return path


def test_a_car_that_cannot_follow_fails_its_physics_check(cli, small_scenario, weak_car, tmp_path):
    line = cli.refused(r"physics check failed: tracking RMSE \d+\.\d+ m/s is above 1 m/s \(worst -\d+\.\d m/s at "
                       r"t=\d+\.\d s, edge '[^']+' \(urban, \d\.\d\d km into the lap\)\)",
                       *_gen(small_scenario, tmp_path / "out", "--duration-s", "120", "--vehicle", weak_car),
                       watch=[tmp_path], code=1)
    assert "--accept-infeasible" in line
    code, out, err = cli(*_gen(small_scenario, tmp_path / "out", "--duration-s", "120", "--vehicle", weak_car,
                               "--accept-infeasible"))
    assert code == 0 and "FAILED, accepted" in out and "warning: physics check" in err
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    physics = summary["physics"]
    assert physics["accepted_infeasible"] and not physics["ok"] and physics["tracking_rmse_mps"] > 1.0
    assert summary["lap_completed"] is False


def test_earlier_output_is_replaced_as_a_whole_and_the_list_is_what_was_written(cli, small_scenario, tmp_path):
    out = tmp_path / "out"
    code, _, err = cli(*_gen(small_scenario, out, *SHORT, "--plots"))
    assert code == 0, err
    assert (out / "timeseries.png").is_file()
    code, printed, err = cli(*_gen(small_scenario, out, *SHORT))
    assert code == 0, err
    assert sorted(p.name for p in out.iterdir()) == ["dataset.parquet", "summary.json", "sumo", "trace.parquet"]
    listed = sorted(Path(line.split("wrote ", 1)[1]).name for line in printed.splitlines() if "  wrote " in line)
    assert listed == ["dataset.parquet", "summary.json", "sumo", "trace.parquet"]  # no stale figure listed
    physics = json.loads((out / "summary.json").read_text())["physics"]
    assert physics["ok"] and physics["tracking_rmse_mps"] < 0.5
    # a folder of someone else's files only with --overwrite, and then as a whole
    (out / "summary.json").write_text('{"mine": 1}')
    cli.refused(r"holds other files", *_gen(small_scenario, out, *SHORT), watch=[tmp_path])
    code, _, err = cli(*_gen(small_scenario, out, *SHORT, "--overwrite"))
    assert code == 0, err
    assert "samples" in json.loads((out / "summary.json").read_text())
    assert not [p for p in tmp_path.rglob(".*")], "no staging or probe folder left"


def test_failed_run_leaves_the_earlier_output_as_it_was(cli, small_scenario, weak_car, tmp_path):
    out = tmp_path / "out"
    assert cli(*_gen(small_scenario, out, *SHORT))[0] == 0
    before = snapshot(out)
    cli.refused(r"physics check failed", *_gen(small_scenario, out, "--duration-s", "120", "--vehicle", weak_car),
                watch=[tmp_path], code=1)
    assert snapshot(out) == before


def test_out_holding_the_scenario_or_the_vehicle_is_refused(cli, small_scenario, scenario_copy, tmp_path):
    """Replacing such a folder would delete the sources the run was made from."""
    cli.refused(r"holds the input .*scenario", *_gen(scenario_copy, tmp_path, *SHORT, "--overwrite"),
                watch=[tmp_path])
    out = tmp_path / "out"
    out.mkdir()
    from evtorque.vehicle.parameters import _params_dir

    (out / "car.toml").write_text((_params_dir() / "leaf_2011.toml").read_text())
    cli.refused(r"holds the input .*car\.toml", *_gen(small_scenario, out, *SHORT, "--vehicle", out / "car.toml",
                                                        "--overwrite"), watch=[tmp_path])


def test_scenario_that_is_a_file(cli, tmp_path):
    (tmp_path / "scenario.toml").write_text('name = "x"\n')
    cli.refused(r"scenario\.toml: no such scenario folder or built-in scenario", *_gen(tmp_path / "scenario.toml",
                                                                                     tmp_path / "out", *SHORT),
                watch=[tmp_path])
