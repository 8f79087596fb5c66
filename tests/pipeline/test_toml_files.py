"""Every TOML file evtorque writes is tomli-w's (vehicle.tomlfile): names outside the Basic
Multilingual Plane, quotes and backslashes read back as they were written, the comments stay,
and a name the scenario cannot have is refused cleanly (exit status 2, nothing left behind)."""

import dataclasses
import tomllib
from pathlib import Path

import pytest

from evtorque.pipeline.cli import main
from evtorque.vehicle import load_vehicle_params
from evtorque.vehicle.parameters import vehicle_params_toml
from evtorque.vehicle.tomlfile import toml_document

ROOT = Path(__file__).resolve().parents[2]


def test_toml_document_reads_back_with_its_comments_and_notes():
    doc = {"name": "emoji_😀loop", "text": 'a "quote", a \\ and a tab\t', "n": 3, "x": 1e-9,
           "run": {"lanes": [1, 2], "names": ["a, b", "c]", "[d"], "rows": [[0.5, 1.0], [2.0, 3.5]], "events": [{"kind": "launch", "at_km": 1.5}], "sub": {"on": True}}}
    text = toml_document(doc, comments={"": ["top 😀"], "run": ["the run"], "run.sub": ["a sub-table"]},
                         notes={("", "n"): "three", ("run.sub", "on"): "switched on"})
    assert tomllib.loads(text) == doc
    lines = text.splitlines()
    assert lines[0] == "# top 😀" and "# the run" in lines and "# a sub-table" in lines
    assert "n = 3  # three" in lines and "on = true  # switched on" in lines
    assert "lanes = [1, 2]" in lines and "    [0.5, 1.0]," in lines  # short arrays on one line, a table by rows


def test_scenario_new_with_a_name_outside_the_bmp(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["scenario", "new", "emoji_😀loop", "--seed", "1"]) == 0
    doc = tomllib.loads((tmp_path / "emoji_😀loop" / "scenario.toml").read_text(encoding="utf-8"))
    assert doc["name"] == "emoji_😀loop" and doc["generator"]["seed"] == 1
    assert doc["surface"]["peak_friction"]["ice"] == 0.1 and doc["ego"]["vtype"] == "ego"
    text = (tmp_path / "emoji_😀loop" / "scenario.toml").read_text(encoding="utf-8")
    assert text.startswith("# Written by `evtorque scenario new`")
    assert "ice = 0.1  # Wong: ice 0.1;" in text  # each value's source beside it


@pytest.mark.parametrize("name", ['quote"and\\back', "tab\tloop"])
def test_scenario_new_writes_or_refuses_a_name_and_leaves_nothing_half_written(name, tmp_path, monkeypatch,
                                                                               capsys):
    monkeypatch.chdir(tmp_path)
    code = main(["scenario", "new", name, "--seed", "1"])
    err = capsys.readouterr().err.strip().splitlines()
    if code == 0:
        assert tomllib.loads((tmp_path / name / "scenario.toml").read_text())["name"] == name
    else:  # refused: one line, exit 2, no folder left
        assert code == 2 and len(err) == 1 and "name" in err[0] and list(tmp_path.iterdir()) == []


def test_vehicle_file_with_text_outside_the_bmp_reads_back_equal(tmp_path):
    car = dataclasses.replace(load_vehicle_params("leaf_2011"), name="leaf_😀", description='a "Leaf" \\ 😀')
    text = vehicle_params_toml(car, header="calibrated 😀\nsecond line", notes={"mass_kg": "fitted 😀"})
    path = tmp_path / "car.toml"
    path.write_text(text, encoding="utf-8")
    assert load_vehicle_params(path) == car
    assert text.startswith("# calibrated 😀\n# second line\n")
    assert any(line.startswith("mass_kg = ") and line.endswith("# fitted 😀") for line in text.splitlines())


def test_scenario_import_toml_reads_back():
    from evtorque.pipeline.scenario.osm.importer import _scenario_toml

    text = _scenario_toml("town_😀", 'OSM "extract" 😀', {"osm_file": "town.osm", "osm_sha256": "ab"}, 12.5, 0.5,
                          3600.0, True, 9.0)
    doc = tomllib.loads(text)
    assert doc["name"] == "town_😀" and doc["network"] == {"net": "net.net.xml", "vtypes": "vtypes.add.xml",
                                                          "flat": True, "max_grade_pct": 9.0}
    assert doc["route"]["depart_pos_m"] == 12.5 and doc["run"]["max_duration_s"] == 3600.0


def test_no_hand_made_toml_writer_is_left():
    for path in [*ROOT.glob("pipeline/**/*.py"), *ROOT.glob("vehicle/**/*.py"), *ROOT.glob("ident/**/*.py")]:
        text = path.read_text(encoding="utf-8")
        assert "def toml_value" not in text and "def _toml_literal" not in text, path
