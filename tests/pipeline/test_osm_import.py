"""`import_osm`: an OSM extract + waypoints -> a scenario folder that `generate` drives.

The fixture (data/osm/town.osm, written by data/osm/make_town.py) is a 3 x 3 town with one
signalised crossing, a dual-carriageway motorway with four motorway_link ramps and a rural road
over a 45 m hill; every node carries ele = make_town.elevation_m(lat, lon), so the heightmap tests
can build their grids from the same terrain and know the interpolation error they allow.
"""

import gzip
import importlib.util
import json
import math
import struct
import tempfile
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.scenario.osm.geo import Heightmap, NetProjection, load_heightmap_csv
from evtorque.pipeline.scenario.osm.importer import import_osm, parse_waypoint
from evtorque.pipeline.scenario.osm.source import fill_elevation, road_class, scan_osm

DATA = Path(__file__).parent / "data" / "osm"
TOWN = DATA / "town.osm"
_spec = importlib.util.spec_from_file_location("make_town", DATA / "make_town.py")
town = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(town)

# the lap: Hauptstrasse east (through the signal), on-ramp, motorway north, rural road over the hill
WAYPOINTS = [town.to_latlon(100.0, 192.0), town.to_latlon(1518.0, 1300.0), town.to_latlon(345.0, 1780.0)]
# second derivative bound of the fixture's terrain: the Gaussian hill's A / sigma^2 (1/m)
CURVATURE_PER_M = town.HILL_HEIGHT_M / town.HILL_SIGMA_M ** 2
ELE_ROUNDING_M = 0.05  # the fixture's ele tags have one decimal


def _osm_nodes(path=TOWN) -> dict[str, tuple[float, float, float | None]]:
    return scan_osm(path).nodes


def _net(folder: Path) -> ET.Element:
    return ET.parse(folder / "net.net.xml").getroot()


def _junction_z(root: ET.Element) -> dict[str, float]:
    return {j.get("id"): float(j.get("z", 0.0)) for j in root.iter("junction") if j.get("type") != "internal"}


def _write(path: Path, nodes, ways, *, ele=True) -> Path:
    path.write_text(town.osm_text(nodes, ways, ele=ele))
    return path


@pytest.fixture(scope="module")
def imported(tmp_path_factory) -> tuple[Path, dict]:
    out = tmp_path_factory.mktemp("osm") / "town_lap"
    return out, import_osm(TOWN, WAYPOINTS, out)


@pytest.fixture(scope="module")
def generated(imported, tmp_path_factory) -> dict:
    """`evtorque scenario build DIR` and `evtorque generate --scenario DIR` on the import."""
    from evtorque.pipeline.cli import main

    assert main(["scenario", "build", str(imported[0])]) == 0
    out = tmp_path_factory.mktemp("gen") / "town"
    assert main(["generate", "--scenario", str(imported[0]), "--seed", "1", "--out", str(out)]) == 0
    return json.loads((out / "summary.json").read_text())


@pytest.fixture(scope="module")
def no_ele_osm(tmp_path_factory) -> Path:
    return _write(tmp_path_factory.mktemp("noele") / "town_no_ele.osm", *town.build(), ele=False)


# --------------------------------------------------------------------------------------------
def test_import_writes_a_scenario_folder_with_a_closed_lap_through_the_waypoints(imported):
    out, summary = imported
    assert sorted(p.name for p in out.iterdir()) == ["build", "ego.rou.xml", "import.json", "net.net.xml",
                                                     "scenario.toml", "vtypes.add.xml"]
    assert json.loads((out / "import.json").read_text()) == summary
    config = tomllib.loads((out / "scenario.toml").read_text())
    assert config["network"]["net"] == "net.net.xml" and config["route"]["file"] == "ego.rou.xml"
    assert config["import"]["elevation_source"] == "osm-ele" == summary["elevation_source"]
    edges = ET.parse(out / "ego.rou.xml").getroot().find("route").get("edges").split()
    assert edges[0] == edges[-1], "closed lap: first edge == last edge"
    # the waypoints are visited in order on the right-hand lanes: Hauptstrasse eastbound (1000#0),
    # the northbound carriageway (1007#...), the rural road southwards (1013)
    snapped = [w["edge"] for w in summary["waypoints"]]
    assert snapped[0] == "1000#0" and snapped[1].startswith("1007#") and snapped[2] == "1013"
    order = [edges.index(e) for e in snapped]
    assert order == sorted(order)
    assert all(w["snap_distance_m"] < 10.0 for w in summary["waypoints"])
    assert config["route"]["depart_pos_m"] == pytest.approx(summary["waypoints"][0]["position_m"])
    # the four dead-end motorway stubs beyond the interchanges are cut away
    assert summary["edges_cut"] == 4
    assert summary["traffic_lights"] == 1 and summary["signals_on_route"] == 1
    # lap: 300 m town + 900 m east road + ramps + 1.6 km motorway + 2.7 km rural road + 200 m
    assert 6000.0 < summary["route_length_m"] < 7500.0
    assert not list(out.parent.glob(".*")), "no staging folder left beside the scenario"


def test_speed_limits_road_classes_and_ramps_come_from_osm(imported):
    root = _net(imported[0])
    speed, cls, types = {}, {}, {}
    for e in root.iter("edge"):
        if e.get("function"):
            continue
        speed[e.get("id")] = round(float(e.find("lane").get("speed")) * 3.6)
        cls[e.get("id")] = next(p.get("value") for p in e.findall("param") if p.get("key") == "road_class")
        types[e.get("id")] = e.get("type")
    assert speed["1000#0"] == 50 and cls["1000#0"] == "urban"  # maxspeed=50, secondary
    assert speed["1002#0"] == 30  # maxspeed=30 residential
    assert speed["1003#0"] == 50  # residential without maxspeed: default 50 km/h
    assert speed["1006"] == 70 and cls["1006"] == "suburban"  # primary, maxspeed=70
    assert speed["1013"] == 100 and cls["1013"] == "suburban"  # rural secondary, maxspeed=100
    assert speed["1007#1"] == 130 and cls["1007#1"] == "highway"
    assert speed["1008#1"] == 150  # maxspeed=none: 41.67 m/s
    links = [e for e, t in types.items() if t == "highway.motorway_link"]
    assert len(links) == 4 and all(cls[e] == "highway" for e in links)
    # ramps joined to the carriageways (netconvert's ramp guessing adds the acceleration lanes)
    assert any(e.endswith("-AddedOnRampEdge") for e in types) and any(e.endswith("-AddedOffRampEdge") for e in types)
    signal = next(j for j in root.iter("junction") if j.get("type") == "traffic_light")
    assert signal.get("id") == "5", "the node tagged highway=traffic_signals"


def test_network_z_and_position_are_the_osm_nodes(imported):
    root = _net(imported[0])
    nodes = _osm_nodes()
    projection = NetProjection.from_net(imported[0] / "net.net.xml")
    checked = 0
    for j in root.iter("junction"):
        if j.get("id") in nodes:
            lat, lon, ele = nodes[j.get("id")]
            # the elevation cleaning moves the tags of this smooth terrain by a few cm at most
            # (within their 0.05 m rounding; the smoother keeps steady grades as they are)
            assert float(j.get("z")) == pytest.approx(ele, abs=ELE_ROUNDING_M)
            x, y = projection.to_xy(lat, lon)
            assert math.hypot(x - float(j.get("x")), y - float(j.get("y"))) < 0.01  # UTM as netconvert's PROJ
            back = projection.to_latlon(x, y)
            assert back[0] == pytest.approx(lat, abs=1e-7) and back[1] == pytest.approx(lon, abs=1e-7)
            checked += 1
    assert checked >= 15


def test_generate_on_the_import_drives_the_lap_over_the_tagged_hills(generated):
    s = generated
    assert s["lap_completed"] and s["teleports"] == 0
    tags = {k: v[2] for k, v in _osm_nodes().items()}
    # lowest point of the lap: the town's middle row and the east road (y = 200 m); highest: the
    # rural road's node nearest the hill top (x, y = 300, 1640 m, the 26th node)
    assert s["elevation_min_m"] == pytest.approx(min(tags[str(k)] for k in (4, 5, 6, 10, 11, 12)), abs=0.2)
    assert s["elevation_max_m"] == pytest.approx(max(tags.values()), abs=0.2)
    assert s["elevation_max_m"] - s["elevation_min_m"] > 50.0
    assert s["road_class_share"]["highway"] > 0.15 and s["road_class_share"]["urban"] > 0.1
    assert s["vx_max_mps"] > 30.0, "the ego reaches motorway speed"


def test_csv_heightmap_gives_the_tag_elevations_within_the_interpolation_error(
        imported, generated, no_ele_osm, tmp_path):
    lats = np.linspace(47.985, 48.035, 111)  # about 50 m x 50 m cells
    lons = np.linspace(10.99, 11.03, 61)
    grid = tmp_path / "terrain.csv"
    grid.write_text("lat,lon,elevation_m\n" + "".join(
        f"{a:.7f},{b:.7f},{town.elevation_m(a, b):.4f}\n" for a in lats for b in lons))
    out = tmp_path / "csv_lap"
    summary = import_osm(no_ele_osm, WAYPOINTS, out, heightmap=grid)
    assert summary["elevation_source"] == "heightmap-csv"
    cell_m = max((lats[1] - lats[0]) * town.M_PER_DEG_LAT, (lons[1] - lons[0]) * town.M_PER_DEG_LON)
    bilinear_m = cell_m ** 2 / 8.0 * CURVATURE_PER_M * 2.0  # two directions
    z_tags, z_csv = _junction_z(_net(imported[0])), _junction_z(_net(out))
    common = sorted(set(z_tags) & set(z_csv))
    assert len(common) >= 15
    diff = np.array([abs(z_tags[k] - z_csv[k]) for k in common])
    assert diff.max() <= bilinear_m + ELE_ROUNDING_M + 0.01
    # between nodes the tag import is linear while the heightmap follows the terrain: the lap's
    # elevation range agrees within the chord error of the longest rural-road segment (~165 m)
    chord_m = 165.0 ** 2 / 8.0 * CURVATURE_PER_M
    from evtorque.pipeline.jobs.generate import generate

    s = generate(out, 1, tmp_path / "gen")
    assert s["elevation_min_m"] == pytest.approx(generated["elevation_min_m"], abs=bilinear_m + 0.06)
    assert s["elevation_max_m"] == pytest.approx(generated["elevation_max_m"], abs=chord_m + bilinear_m + 0.06)


def _write_geotiff(path: Path, lats: np.ndarray, lons: np.ndarray, z: np.ndarray) -> None:
    """A minimal GeoTIFF: float32, one strip, WGS84 lat/lon, pixel-is-point grid on lats x lons."""
    data = np.asarray(z, dtype="<f4")[::-1].tobytes()  # rows from north to south
    height, width = z.shape
    scale = struct.pack("<3d", (lons[-1] - lons[0]) / (width - 1), (lats[-1] - lats[0]) / (height - 1), 0.0)
    tie = struct.pack("<6d", 0.0, 0.0, 0.0, lons[0], lats[-1], 0.0)
    keys = [1, 1, 0, 4, 1024, 0, 1, 2, 1025, 0, 1, 2, 2048, 0, 1, 4326, 2054, 0, 1, 9102]
    geokeys = struct.pack(f"<{len(keys)}H", *keys)
    off_scale = 8 + len(data)
    off_tie, off_keys = off_scale + len(scale), off_scale + len(scale) + len(tie)
    off_ifd = off_keys + len(geokeys)
    tags = [(256, 4, 1, width), (257, 4, 1, height), (258, 3, 1, 32), (259, 3, 1, 1), (262, 3, 1, 1),
            (273, 4, 1, 8), (277, 3, 1, 1), (278, 4, 1, height), (279, 4, 1, len(data)), (284, 3, 1, 1),
            (339, 3, 1, 3), (33550, 12, 3, off_scale), (33922, 12, 6, off_tie), (34735, 3, len(keys), off_keys)]
    ifd = struct.pack("<H", len(tags)) + b"".join(
        struct.pack("<HHIHH", t, k, n, v, 0) if k == 3 and n == 1 else struct.pack("<HHII", t, k, n, v)
        for t, k, n, v in tags) + struct.pack("<I", 0)
    path.write_bytes(b"II*\x00" + struct.pack("<I", off_ifd) + data + scale + tie + geokeys + ifd)


def test_geotiff_heightmap_through_netconvert(imported, no_ele_osm, tmp_path):
    lats, lons = np.linspace(47.985, 48.035, 111), np.linspace(10.99, 11.03, 61)
    tif = tmp_path / "terrain.tif"
    _write_geotiff(tif, lats, lons, np.array([[town.elevation_m(a, b) for b in lons] for a in lats]))
    out = tmp_path / "tif_lap"
    summary = import_osm(no_ele_osm, WAYPOINTS, out, heightmap=tif)
    assert summary["elevation_source"] == "heightmap-geotiff"
    z_tags, z_tif = _junction_z(_net(imported[0])), _junction_z(_net(out))
    diff = [abs(z_tags[k] - z_tif[k]) for k in set(z_tags) & set(z_tif)]
    assert len(diff) >= 15 and max(diff) < 0.3
    assert summary["elevation_max_m"] - summary["elevation_min_m"] > 50.0


def test_missing_ele_tags_are_filled_along_the_roads(tmp_path):
    nodes, ways = town.build()
    rural = next(refs for refs, tags in ways if tags.get("name") == "Bergstrasse")
    stripped = set(rural[1:-1:2])  # every other inner node of the rural road loses its tag
    root = ET.fromstring(town.osm_text(nodes, ways))
    for node in root.iter("node"):
        if int(node.get("id")) in stripped:
            node.remove(node.find("tag[@k='ele']"))
    path = tmp_path / "partial.osm"
    ET.ElementTree(root).write(path)
    scan = scan_osm(path)
    assert all(scan.nodes[str(n)][2] is None for n in stripped)
    ele = fill_elevation(scan)
    for nid in stripped:
        lat, lon = town.to_latlon(*nodes[nid][:2])
        # linear between neighbours 2 x ~165 m apart: chord error of a 330 m span
        assert ele[str(nid)] == pytest.approx(town.elevation_m(lat, lon), abs=330.0 ** 2 / 8 * CURVATURE_PER_M + 0.1)
    out = tmp_path / "partial_lap"
    summary = import_osm(path, WAYPOINTS, out)
    assert summary["elevation_source"] == "osm-ele" and summary["elevation_max_m"] > 450.0


def test_flat_import_on_request(no_ele_osm, tmp_path):
    out = tmp_path / "flat"
    summary = import_osm(no_ele_osm, WAYPOINTS, out, flat=True, density=0.5)
    assert summary["elevation_source"] == "flat"
    config = tomllib.loads((out / "scenario.toml").read_text())
    assert config["network"]["flat"] is True
    assert config["traffic"]["density_urban_veh_per_km_lane"] == pytest.approx(7.0)
    assert _junction_z(_net(out)) and set(_junction_z(_net(out)).values()) == {0.0}


def test_gzipped_osm_and_the_other_direction_of_a_street(tmp_path):
    gz = tmp_path / "town.osm.gz"
    gz.write_bytes(gzip.compress(TOWN.read_bytes()))
    # first waypoint 8 m north of the Hauptstrasse centreline, nearer the westbound lane: the lap
    # still starts eastbound, as going west first would add a detour
    points = [town.to_latlon(100.0, 208.0), *WAYPOINTS[1:]]
    summary = import_osm(gz, points, tmp_path / "gz", path="shortest")
    assert summary["waypoints"][0]["edge"] == "1000#0"


# --------------------------------------------------------------------------------------------
def _island_osm(tmp_path: Path) -> Path:
    nodes, ways = town.build()
    ring = []
    for k, (x, y) in enumerate([(-2000, 0), (-1600, 0), (-1600, 400), (-2000, 400)]):
        nodes[9000 + k] = (float(x), float(y), {})
        ring.append(9000 + k)
    ways.append((ring + ring[:1], {"highway": "residential"}))
    return _write(tmp_path / "island.osm", nodes, ways)


def _footpaths_osm(tmp_path: Path) -> Path:
    nodes = {1: (0.0, 0.0, {}), 2: (100.0, 0.0, {}), 3: (100.0, 50.0, {}), 4: (0.0, 50.0, {})}
    ways = [([1, 2, 3], {"highway": "footway"}), ([1, 2, 3, 4, 1], {"building": "yes"}),
            ([3, 4], {"highway": "service"})]
    return _write(tmp_path / "paths.osm", nodes, ways)


def _text(name: str, content: str):
    def make(tmp_path: Path) -> Path:
        (tmp_path / name).write_text(content)
        return tmp_path / name

    return make


BAD = {
    "text file": (_text("notes.osm", "these are not the roads you are looking for\n"), WAYPOINTS, {},
                  r"notes\.osm: not an OpenStreetMap XML file"),
    "html": (_text("page.osm", "<html><body>map</body></html>"), WAYPOINTS, {},
             r"page\.osm: root element <html>; expected an OpenStreetMap file"),
    "empty": (_text("empty.osm", ""), WAYPOINTS, {}, r"empty\.osm: not an OpenStreetMap XML file"),
    "no roads": (_footpaths_osm, WAYPOINTS, {}, r"paths\.osm: no drivable roads"),
    "sea": (lambda t: TOWN, [WAYPOINTS[0], (47.9, 10.9), WAYPOINTS[2]], {},
            r"^waypoint 2 \(47\.900000, 10\.900000\): no drivable road within 200 m"),
    "no path": (_island_osm, [WAYPOINTS[0], WAYPOINTS[1], town.to_latlon(-1800.0, -5.0)], {},
                r"^waypoint 3 \([0-9., ]+\): no drivable path between it and waypoint 1"),
    "no elevation": (lambda t: _write(t / "bare.osm", *town.build(), ele=False), WAYPOINTS, {},
                     r"bare\.osm: no elevation data: none of the \d+ road nodes has an ele tag"),
    "one waypoint": (lambda t: TOWN, WAYPOINTS[:1], {}, r"^waypoints: 1 given; expected at least 2"),
    "bad waypoint": (lambda t: TOWN, ["48.0,11.0", "48.0;11.0"], {}, r"^waypoint 2: '48\.0;11\.0'; expected LAT,LON"),
    "density": (lambda t: TOWN, WAYPOINTS, {"density": -1.0}, r"^density: -1\.0; expected a factor"),
    "heightmap suffix": (lambda t: TOWN, WAYPOINTS, {"heightmap": TOWN}, r"town\.osm: heightmap suffix '\.osm'"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_input_is_one_clear_error_and_leaves_nothing(case, tmp_path, monkeypatch):
    make, points, options, message = BAD[case]
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    src = make(tmp_path)
    out = tmp_path / "scenario"
    with pytest.raises(InputError, match=message) as err:
        import_osm(src, points, out, **options)
    assert "\n" not in str(err.value)
    assert not out.exists(), "nothing left behind"
    assert not any((tmp_path / "tmp").iterdir()), "work folder removed"


def test_an_existing_empty_folder_stays_empty_on_error_and_a_full_one_is_refused(tmp_path):
    out = tmp_path / "scenario"
    out.mkdir()
    with pytest.raises(InputError, match="no drivable road within"):
        import_osm(TOWN, [WAYPOINTS[0], (47.9, 10.9)], out)
    assert out.is_dir() and not any(out.iterdir())
    (out / "keep.txt").write_text("mine")
    with pytest.raises(InputError, match=r"holds other files \(first: keep\.txt\)"):
        import_osm(TOWN, WAYPOINTS, out)


def test_heightmap_csv_checks(tmp_path):
    def csv(name, text):
        (tmp_path / name).write_text(text)
        return tmp_path / name

    with pytest.raises(InputError, match=r"column elevation_m missing"):
        load_heightmap_csv(csv("a.csv", "lat,lon,height\n48,11,400\n"))
    with pytest.raises(InputError, match=r"grid point lat 48\.0010000, lon 11\.0010000 is missing"):
        load_heightmap_csv(csv("b.csv", "lat,lon,elevation_m\n48,11,1\n48,11.001,2\n48.001,11,3\n"))
    with pytest.raises(InputError, match=r"column lat, data row 2 = 'north'"):
        load_heightmap_csv(csv("c.csv", "lat,lon,elevation_m\n48,11,1\nnorth,11,2\n"))
    grid = load_heightmap_csv(csv("d.csv", "lat,lon,elevation\n48,11,100\n48,11.01,110\n48.01,11,120\n48.01,11.01,130\n"))
    # bilinear on a plane is exact: z = 100 + 1000 * dlon + 2000 * dlat
    assert grid(48.005, 11.0025) == pytest.approx(100 + 2.5 + 10.0)
    with pytest.raises(InputError, match=r"d\.csv: the grid covers lat 48\.000000\.\.48\.010000"):
        grid(np.array([48.02]), np.array([11.0]))
    out = tmp_path / "small"
    with pytest.raises(InputError, match=r"d\.csv: the grid covers"):
        import_osm(TOWN, WAYPOINTS, out, heightmap=tmp_path / "d.csv")
    assert not out.exists()
    assert isinstance(grid, Heightmap)


def test_road_class_rules_and_waypoint_parsing():
    assert road_class("highway.motorway_link", 40 / 3.6) == "highway"
    assert road_class("highway.trunk", 100 / 3.6) == "highway"
    assert road_class("highway.trunk", 50 / 3.6) == "urban"
    assert road_class("highway.primary", 70 / 3.6) == "suburban"
    assert road_class("highway.primary|railway.tram", 50 / 3.6) == "urban"
    assert road_class("highway.primary", 120 / 3.6) == "highway"
    assert parse_waypoint(" 48.1, 11.5 ") == (48.1, 11.5)
    with pytest.raises(InputError, match=r"waypoint 3: \(95\.0, 11\.0\); expected lat in -90\.\.90"):
        parse_waypoint("95,11", 2)


def test_the_fixture_is_what_its_generator_writes():
    assert town.osm_text(*town.build()) == TOWN.read_text()
    tags = [v[2] for v in _osm_nodes().values()]
    assert len(tags) == 55 and all(t is not None for t in tags)


def test_cli_import_then_generate(tmp_path, capsys):
    from evtorque.pipeline.cli import main

    via = [f"--via={lat:.7f},{lon:.7f}" for lat, lon in WAYPOINTS]
    assert main(["scenario", "import", "--osm", str(TOWN), *via, str(tmp_path / "town")]) == 0
    assert "wrote scenario" in capsys.readouterr().out
    assert main(["generate", "--scenario", str(tmp_path / "town"), "--seed", "0", "--out",
                 str(tmp_path / "lap")]) == 0
    assert main(["scenario", "import", "--osm", str(TOWN), via[0], str(tmp_path / "one")]) == 2
    assert not (tmp_path / "one").exists()
