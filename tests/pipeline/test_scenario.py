"""The default scenario and the generator: sources, build, route closure, elevation, bad input."""

import json
import shutil
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from evtorque.pipeline.cli import main
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.scenario.model import SCENARIO_ROOT, build_scenario, load_scenario, resolve_scenario
from evtorque.pipeline.scenario.procedural import SMALL_LOOP as SMALL
from evtorque.pipeline.scenario.procedural import LoopParams, profile_params, write_loop_scenario
from tests.stderr import error_lines


def _node_z(directory: Path) -> np.ndarray:
    root = ET.parse(directory / "nodes.nod.xml").getroot()
    return np.array([float(n.get("z")) for n in root.iter("node")])


@pytest.mark.parametrize("name", ["rwd_loop", "rde_loop", "winter_loop"])
def test_builtin_loop_is_what_the_generator_writes_for_its_recorded_parameters(name, tmp_path):
    from evtorque.pipeline.scenario.surface import plan_from_table

    source = SCENARIO_ROOT / name
    config = tomllib.loads((source / "scenario.toml").read_text())
    params = LoopParams(**config["generator"])
    again = write_loop_scenario(tmp_path / "again", params, name=name, description=config["description"],
                                surface=plan_from_table(config["surface"], name))
    for file in ("nodes.nod.xml", "edges.edg.xml", "vtypes.add.xml", "scenario.toml"):
        assert (again / file).read_bytes() == (source / file).read_bytes(), file


def test_rde_loop_is_the_rde_profile_and_has_no_unrestricted_motorway(tmp_path):
    """rde_loop = `scenario new --profile rde --seed 11`; posted limits at most 130 km/h (RDE:
    nothing above 145 km/h), rural stretches mostly in the rural bin, a hilly lap."""
    config = tomllib.loads((SCENARIO_ROOT / "rde_loop" / "scenario.toml").read_text())
    assert LoopParams(**config["generator"]) == profile_params("rde", seed=11)
    copy = tmp_path / "rde_loop"
    shutil.copytree(SCENARIO_ROOT / "rde_loop", copy, ignore=shutil.ignore_patterns("build", ".*"))
    info = build_scenario(load_scenario(copy)).route_info()
    assert info["edges"][0]["id"] == info["edges"][-1]["id"]
    assert 80_000 <= info["length_m"] <= 100_000
    speeds_kmh = {round(e["speed_mps"] * 3.6) for e in info["edges"]}
    assert max(speeds_kmh) == 130 and {30, 50, 70, 80, 100, 120}.issubset(speeds_kmh)
    z = np.array(info["profile_elevation_m"])
    assert z.max() - z.min() > 200.0 and 5.0 <= info["max_abs_grade_pct"] <= 8.5
    assert info["signals_on_route"] >= 30


def test_scenario_new_profiles_and_their_overrides(tmp_path):
    assert profile_params("paper") == LoopParams()
    assert profile_params("rde", signals=12).signals == 12
    assert profile_params("rde").unrestricted_km == 0.0
    with pytest.raises(InputError, match="unknown profile"):
        profile_params("autobahn")
    with pytest.raises(InputError, match="rural_limits_kmh"):
        LoopParams(rural_limits_kmh=(100, 250)).validate()
    options = [f"--{k.replace('_', '-')}={v}" for k, v in SMALL.items()]
    out = tmp_path / "small_rde"
    assert main(["scenario", "new", str(out), "--profile", "rde", "--seed", "3", *options,
                 "--rural-limits-kmh", "70", "80"]) == 0
    config = tomllib.loads((out / "scenario.toml").read_text())
    assert config["generator"]["rural_limits_kmh"] == [70, 80]
    assert config["generator"]["unrestricted_km"] == SMALL["unrestricted_km"]  # option beats profile
    assert config["generator"]["signals"] == SMALL["signals"]
    assert "RDE" in config["description"]
    edges = ET.parse(out / "edges.edg.xml").getroot()
    rural = {round(float(e.get("speed")) * 3.6) for e in edges.iter("edge") if e.get("id").startswith("rural")}
    assert rural <= {50, 70, 80}  # the village at 50, the rest drawn from the given limits


def test_rwd_loop_builds_into_a_closed_paper_like_lap(rwd_copy):
    built = build_scenario(load_scenario(rwd_copy))
    info = built.route_info()
    edges = info["edges"]
    assert edges[0]["id"] == edges[-1]["id"], "the lap must end on the edge where it starts"
    assert 80_000 <= info["length_m"] <= 130_000
    assert info["signals_on_route"] >= 12
    # elevation: what the sources say, from ~115 m to more than 400 m
    z_nodes = _node_z(rwd_copy)
    z_route = np.array(info["profile_elevation_m"])
    assert z_route.min() == pytest.approx(115.0, abs=3.0)
    assert z_route.max() > 400.0
    assert z_route.min() >= z_nodes.min() - 0.01 and z_route.max() <= z_nodes.max() + 5.01
    # real hills, up to about 8 %
    assert 6.0 <= info["max_abs_grade_pct"] <= 8.5
    speeds_kmh = {round(e["speed_mps"] * 3.6) for e in edges}
    assert {30, 50, 70, 80, 100, 120, 130}.issubset(speeds_kmh)
    assert max(speeds_kmh) >= 160, "an unrestricted motorway section"
    classes = {e["road_class"] for e in edges}
    assert classes == {"urban", "suburban", "highway"}
    assert any("ramp_on" in e["id"] for e in edges) and any("ramp_off" in e["id"] for e in edges)
    # reuse: an unchanged scenario is not rebuilt
    assert build_scenario(load_scenario(rwd_copy)).net_path.stat().st_mtime == built.net_path.stat().st_mtime


def test_generator_checks_its_parameters():
    with pytest.raises(InputError, match="lap_length_km"):
        LoopParams(lap_length_km=2.0).validate()
    with pytest.raises(InputError, match="grade"):
        write_loop_scenario(Path("/nonexistent/never"), LoopParams(**{
            **SMALL, "elevation_max_m": 2000.0, "max_grade_pct": 3.0}))


@pytest.mark.parametrize("seed", [11, 12, 13])
def test_scenario_new_builds_a_closed_loop_for_each_seed(tmp_path, seed):
    out = tmp_path / f"loop{seed}"
    options = [f"--{k.replace('_', '-')}={v}" for k, v in SMALL.items()]
    assert main(["scenario", "new", str(out), "--seed", str(seed), *options]) == 0
    info = json.loads((out / "build" / "route.json").read_text())
    assert info["edges"][0]["id"] == info["edges"][-1]["id"]
    assert 15_000 < info["length_m"] < 26_000
    z = np.array(info["profile_elevation_m"])
    assert z.max() > 180.0


def test_seeds_change_the_layout(tmp_path):
    a = write_loop_scenario(tmp_path / "a", LoopParams(seed=1, **SMALL))
    b = write_loop_scenario(tmp_path / "b", LoopParams(seed=2, **SMALL))
    assert (a / "nodes.nod.xml").read_bytes() != (b / "nodes.nod.xml").read_bytes()


# ---- bad input: one clear line, exit 2, nothing left in the output folder -------------------
def _cli_error(capsys, argv) -> str:
    assert main(argv) == 2
    err = error_lines(capsys.readouterr().err)
    assert len(err) == 1, err
    return err[0]


def test_unknown_scenario_name(capsys, tmp_path):
    line = _cli_error(capsys, ["generate", "--scenario", "no_such_loop", "--seed", "0",
                               "--out", str(tmp_path / "out")])
    assert "no_such_loop" in line and "rwd_loop" in line
    assert not (tmp_path / "out").exists()


def test_missing_network_file(capsys, rwd_copy, tmp_path):
    (rwd_copy / "edges.edg.xml").unlink()
    line = _cli_error(capsys, ["generate", "--scenario", str(rwd_copy), "--seed", "0",
                               "--out", str(tmp_path / "out")])
    assert "edges.edg.xml" in line and "not found" in line
    assert not (tmp_path / "out").exists()


def _edit_toml(path, edit) -> None:
    import tomli_w

    doc = tomllib.loads(path.read_text())
    edit(doc)
    path.write_text(tomli_w.dumps(doc))


def test_missing_route(capsys, rwd_copy):
    _edit_toml(rwd_copy / "scenario.toml", lambda doc: doc["route"].pop("via"))
    line = _cli_error(capsys, ["scenario", "build", str(rwd_copy)])
    assert "route.via" in line


def test_missing_route_file(capsys, rwd_copy):
    text = (rwd_copy / "scenario.toml").read_text().replace("[route]\n", '[route]\nfile = "ego.rou.xml"\n')
    (rwd_copy / "scenario.toml").write_text(text)
    line = _cli_error(capsys, ["scenario", "build", str(rwd_copy)])
    assert "ego.rou.xml" in line and "not found" in line


def test_route_that_does_not_close(capsys, rwd_copy):
    _edit_toml(rwd_copy / "scenario.toml", lambda doc: doc["route"].update(via=doc["route"]["via"][:-1]))
    line = _cli_error(capsys, ["scenario", "build", str(rwd_copy)])
    assert "does not close" in line


def test_malformed_xml(capsys, rwd_copy, tmp_path):
    path = rwd_copy / "nodes.nod.xml"
    path.write_text(path.read_text().replace("</nodes>", "<node id='x'"))
    line = _cli_error(capsys, ["generate", "--scenario", str(rwd_copy), "--seed", "0",
                               "--out", str(tmp_path / "out")])
    assert "nodes.nod.xml" in line and "malformed XML at line" in line
    assert not (tmp_path / "out").exists()
    assert not list(rwd_copy.glob(".build-*")), "no half-built folder left behind"


def test_existing_output_folder_keeps_only_its_old_content_on_failure(capsys, rwd_copy, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("x")
    (rwd_copy / "vtypes.add.xml").write_text("<additional><vType id='ego'")
    _cli_error(capsys, ["generate", "--scenario", str(rwd_copy), "--seed", "0", "--out", str(out)])
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]


def test_resolve_by_name_and_by_folder(rwd_copy):
    assert resolve_scenario("rwd_loop").name == "rwd_loop"
    assert resolve_scenario(rwd_copy).directory == rwd_copy.resolve()
