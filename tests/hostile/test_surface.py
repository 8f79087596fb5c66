"""Road surfaces (issue 18): a friction <= 0 or > 1.5, an unknown surface name, a stretch that is not
on the route, a surface file that does not parse, a climb the car cannot make on its surface: one
line naming the file (or option) and the fault, exit status 2, nothing written."""

from pathlib import Path

import pytest

from tests.hostile.conftest import edit_toml

SHORT = ("--duration-s", "20")
EXPECTED = r"expected one of dry, wet, snow, ice or a peak friction in \(0, 1\.5\]"


def _gen(scenario, out, *extra):
    return ("generate", "--scenario", scenario, "--seed", "0", "--out", out, *SHORT, *extra)


def _file(tmp_path, body: str, name="surface.toml") -> Path:
    path = tmp_path / name
    path.write_text(body)
    return path


@pytest.mark.parametrize("value, pattern", [
    ("0", r"--surface: surface = 0\.0; " + EXPECTED),
    ("1.6", r"--surface: surface = 1\.6; " + EXPECTED),
    ("-0.2", r"--surface: surface = -0\.2; " + EXPECTED),
    ("nan", r"--surface: surface = nan; " + EXPECTED),
    ("slush", r"--surface: surface = 'slush' is not a known surface; " + EXPECTED),
])
def test_generate_with_a_friction_out_of_range_or_an_unknown_surface(cli, small_scenario, tmp_path, value, pattern):
    cli.refused(pattern, *_gen(small_scenario, tmp_path / "out", f"--surface={value}"), watch=[tmp_path])


@pytest.mark.parametrize("body, pattern", [
    ('lap = "snow"\nstretches = [{edges = ["nowhere"], surface = "ice"}]',
     r"surface\.toml \[surface\]: stretches\[0\]\.edges: edge 'nowhere' is not on the lap's route; expected edges "
     r"of the route"),
    ('stretches = [{from_km = 500.0, to_km = 501.0, surface = "wet"}]',
     r"surface\.toml \[surface\]: stretches\[0\]: from_km = 500 is not on the lap \(0 to 20\.\d+ km\)"),
    ('stretches = [{from_km = 2.0, to_km = 1.0, surface = "wet"}]',
     r"stretches\[0\]: to_km = 1 is not beyond from_km = 2; expected from_km < to_km"),
    ('stretches = [{from_km = 1.0, to_km = 2.0, surface = 2.5}]',
     r"surface\.toml \[surface\]: stretches\[0\]\.surface = 2\.5; " + EXPECTED),
    ('stretches = [{from_km = 1.0, to_km = 2.0}]', r"stretches\[0\]\.surface missing"),
    ('stretches = [{from_km = 1.0, to_km = 2.0, surface = "wet", lane = 1}]',
     r"stretches\[0\]\.lane is unknown; expected edges, from_km, to_km, surface"),
    ('lap = "wet"\n[peak_friction]\nwet = 0.0', r"\[surface\.peak_friction\]: wet = 0\.0; " + EXPECTED),
    ('lap = "wet"\n[peak_friction]\nslush = 0.3', r"\[surface\.peak_friction\]: unknown surface 'slush'"),
    ('lap = "dry"\nweather = "rain"', r"surface\.toml \[surface\]: unknown field 'weather'"),
    ('lap = "snow\nstretches = []', r"surface\.toml: not valid TOML \(.*\); expected a surface file"),
])
def test_generate_with_a_bad_surface_file(cli, small_scenario, tmp_path, body, pattern):
    path = _file(tmp_path, body)
    cli.refused(pattern, *_gen(small_scenario, tmp_path / "out", "--surface", path), watch=[tmp_path])


def test_generate_with_a_surface_file_that_is_not_there(cli, small_scenario, tmp_path):
    cli.refused(r"none\.toml: no such file \(not found\); expected a surface file", *_gen(
        small_scenario, tmp_path / "out", "--surface", tmp_path / "none.toml"), watch=[tmp_path])


def test_generate_on_ice_up_a_climb_the_car_cannot_make(cli, small_scenario, tmp_path):
    """The small loop climbs more than 8 %; on ice a front-driven Leaf climbs at most 4.6 %."""
    cli.refused(r"small_loop with surface 'ice' \(--surface\): the lap climbs \d\.\d % at \d+\.\d\d km \(edge '[^']+'\) "
                r"on ice \(peak friction 0\.1\); leaf_2011 \(front-wheel drive\) climbs at most 4\.6 % there; expected a "
                r"surface with friction >= 0\.\d\d there or a flatter route",
                *_gen(small_scenario, tmp_path / "out", "--surface", "ice"), watch=[tmp_path])


@pytest.mark.parametrize("new, pattern", [
    ('lap = 2.0', r"scenario\.toml \[surface\]: lap = 2\.0; " + EXPECTED),
    ('lap = "gravel"', r"scenario\.toml \[surface\]: lap = 'gravel' is not a known surface"),
    ('lap = "dry"\nfile = "x.toml"', r"scenario\.toml \[surface\]: file and lap together"),
])
def test_build_with_a_bad_surface_table(cli, scenario_copy, new, pattern):
    edit_toml(scenario_copy, 'lap = "dry"', new)
    cli.refused(pattern, "scenario", "build", scenario_copy, watch=[scenario_copy])


def test_build_with_a_stretch_off_the_route(cli, scenario_copy):
    edit_toml(scenario_copy, "stretches = []", 'stretches = [{edges = ["row0_0", "not_an_edge"], surface = "wet"}]')
    cli.refused(r"scenario\.toml \[surface\]: stretches\[0\]\.edges: edge 'not_an_edge' is not on the lap's route",
                "scenario", "build", scenario_copy, watch=[scenario_copy])


def test_build_with_a_surface_file_that_does_not_parse(cli, scenario_copy):
    text = (scenario_copy / "scenario.toml").read_text()
    start, end = text.index("\n[surface]\n") + 1, text.index("\n[run]\n") + 1
    (scenario_copy / "scenario.toml").write_text(text[:start] + '[surface]\nfile = "surface.toml"\n\n' + text[end:])
    (scenario_copy / "surface.toml").write_text("lap = [snow\n")
    cli.refused(r"surface\.toml: not valid TOML \(.*\); expected a surface file", "scenario", "build", scenario_copy,
                watch=[scenario_copy])


def test_new_with_a_bad_surface_writes_nothing(cli, tmp_path):
    cli.refused(r"--surface: surface = 0\.0; " + EXPECTED, "scenario", "new", tmp_path / "loop", "--seed", "1",
                "--surface", "0", watch=[tmp_path])
    path = _file(tmp_path, 'stretches = [{edges = ["nowhere"], surface = "snow"}]')
    cli.refused(r"loop/scenario\.toml \[surface\]: stretches\[0\]\.edges: edge 'nowhere' is not on the lap's route",
                "scenario", "new", tmp_path / "loop", "--seed", "1", "--lap-length-km", "20", "--urban-share", "0.2",
                "--highway-share", "0.25", "--signals", "8", "--unrestricted-km", "2", "--elevation-max-m", "200",
                "--interchange-spacing-km", "3", "--surface", path, watch=[tmp_path])


def test_import_with_an_unknown_surface_writes_nothing(cli, tmp_path):
    from tests.hostile.test_scenario import OSM, VIA

    cli.refused(r"--surface: surface = 'slush' is not a known surface", "scenario", "import", "--osm",
                OSM / "hills.osm", *VIA, "--surface", "slush", tmp_path / "s", watch=[tmp_path])


def test_train_with_friction_of_a_dry_lap_only(cli, urban_dataset, tmp_path):
    """A dry dataset's road_friction is 1 throughout: no information, refused (not a model)."""
    cli.refused(r"road_friction: constant \(1\) over the training data; expected a channel that varies", "train",
                "--data", urban_dataset, "--inputs", "pedal_pct", "omega_radps", "vx_mps", "road_friction", "--out",
                tmp_path / "m", watch=[tmp_path])
    cli.refused(r"no column 'grip'", "train", "--data", urban_dataset, "--inputs", "pedal_pct", "grip", "--out",
                tmp_path / "m", watch=[tmp_path])


@pytest.mark.parametrize("value, pattern", [
    ('"lava"', r"job\[0\] 'lap': surface = 'lava' is not a known surface; " + EXPECTED),
    ("0", r"job\[0\] 'lap': surface = 0; " + EXPECTED),
    ('"none.toml"', r"job\[0\] 'lap': surface: .*none\.toml: no such file"),
])
def test_batch_with_a_bad_surface(cli, tmp_path, value, pattern):
    path = tmp_path / "batch.toml"
    path.write_text(f'[[job]]\nkind = "generate"\nname = "lap"\nscenarios = ["rwd_loop"]\nsurface = {value}\n')
    cli.refused(pattern, "batch", path, "--out", tmp_path / "out", watch=[tmp_path])
