"""Elevation cleaning of `scenario import` on a hand-written hilly OSM file (data/osm/hills.osm,
written by data/osm/make_hills.py): a tunnel under a hill whose inner nodes carry the ele of the
ground above, a bridge over a valley whose inner nodes carry the valley floor, and a street with
sparse, noisy ele tags and one wrong tag. The terrain is a known function, so the tests know what
the roads' elevation should be."""

import importlib.util
import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from evtorque.pipeline.scenario.grades import GRADE_LIMITS_PCT
from evtorque.pipeline.scenario.osm.geo import NetProjection
from evtorque.pipeline.scenario.osm.importer import import_osm

DATA = Path(__file__).parent / "data" / "osm"
HILLS = DATA / "hills.osm"
_spec = importlib.util.spec_from_file_location("make_hills", DATA / "make_hills.py")
hills = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(hills)
# on the right-hand lanes: south street east, east road north, north road west, west street south
WAYPOINTS = [hills.to_latlon(500, -4), hills.to_latlon(2004, 300), hills.to_latlon(1500, 1604),
             hills.to_latlon(-4, 800)]
WAY = {tags["name"]: str(2000 + k) for k, (_, tags) in enumerate(hills.build()[1]) if "name" in tags}


def _profiles(folder: Path) -> dict[str, np.ndarray]:
    """Rightmost lane of every normal edge: rows (distance along it, z, terrain z there, local x, y)."""
    root = ET.parse(folder / "net.net.xml").getroot()
    projection = NetProjection.from_net(folder / "net.net.xml")
    out = {}
    for edge in root.iter("edge"):
        if edge.get("function"):
            continue
        pts = np.array([[float(v) for v in p.split(",")] for p in edge.find("lane").get("shape").split()])
        lat, lon = projection.to_latlon(pts[:, 0], pts[:, 1])
        local = np.array([hills.to_xy(a, b) for a, b in zip(lat, lon)])
        terrain = np.array([hills.elevation_m(x, y) for x, y in local])
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts[:, :2], axis=0).T))])
        out[edge.get("id")] = np.column_stack([s, pts[:, 2], terrain, local])
    return out


# where each named way lies (local metres; netconvert may join a way's edges with its neighbours',
# so the tests pick lane points by place): x range, y range
REGION = {
    "Hafenstrasse": ((0.0, 2000.0), (-15.0, 15.0)),
    "Bergweg": ((1985.0, 2015.0), (0.0, 1600.0)),
    "Bergtunnel": ((1985.0, 2015.0), (hills.TUNNEL_Y_M[0] + 5.0, hills.TUNNEL_Y_M[1] - 5.0)),
    "Talstrasse": ((0.0, 2000.0), (1585.0, 1615.0)),
    "Talbruecke": ((hills.BRIDGE_X_M[1] + 5.0, hills.BRIDGE_X_M[0] - 5.0), (1585.0, 1615.0)),
    "Gartenweg": ((-15.0, 15.0), (0.0, 1600.0)),
}


CORNERS = np.array([(0.0, 0.0), (2000.0, 0.0), (2000.0, 1600.0), (0.0, 1600.0)])


def _edges_of(profiles, name: str, margin_m: float = 30.0):
    """Lane points of a named way, edge by edge: in its region and, for the roads, more than 30 m
    from the loop's corners and from the structures they lead to."""
    (x0, x1), (y0, y1) = REGION[name]
    out = []
    for p in profiles.values():
        x, y = p[:, 3], p[:, 4]
        inside = (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
        if name not in ("Bergtunnel", "Talbruecke"):
            corner_m = np.hypot(x[:, None] - CORNERS[:, 0], y[:, None] - CORNERS[:, 1]).min(axis=1)
            inside &= corner_m > margin_m
            if name == "Bergweg":
                inside &= (y < hills.TUNNEL_Y_M[0] - 5.0) | (y > hills.TUNNEL_Y_M[1] + 5.0)
            if name == "Talstrasse":
                inside &= (x > hills.BRIDGE_X_M[0] + 5.0) | (x < hills.BRIDGE_X_M[1] - 5.0)
        if inside.sum() >= 2:
            out.append(p[inside])
    return out


def _off_straight_m(profile: np.ndarray) -> float:
    s, z = profile[:, 0] - profile[0, 0], profile[:, 1]
    line = z[0] + (z[-1] - z[0]) * s / s[-1]
    return float(np.abs(z - line).max())


@pytest.fixture(scope="module")
def tagged(tmp_path_factory):
    out = tmp_path_factory.mktemp("hills") / "hills"
    return out, import_osm(HILLS, WAYPOINTS, out)


@pytest.fixture(scope="module")
def from_heightmap(tmp_path_factory):
    """The same roads without ele tags, elevation from a CSV grid of the terrain (25 m cells)."""
    tmp = tmp_path_factory.mktemp("hills-csv")
    nodes, ways, _ = hills.build()
    bare = tmp / "bare.osm"
    bare.write_text(hills.osm_text({k: (x, y, None) for k, (x, y, _) in nodes.items()}, ways))
    xs, ys = np.arange(-200.0, 2201.0, 25.0), np.arange(-200.0, 1801.0, 25.0)
    grid = tmp / "terrain.csv"
    rows = []
    for y in ys:
        for x in xs:
            lat, lon = hills.to_latlon(x, y)
            rows.append(f"{lat:.8f},{lon:.8f},{hills.elevation_m(x, y):.3f}\n")
    grid.write_text("lat,lon,elevation_m\n" + "".join(rows))
    out = tmp / "hills_csv"
    return out, import_osm(bare, WAYPOINTS, out, heightmap=grid)


def test_the_fixture_is_what_its_generator_writes():
    nodes, ways, outlier = hills.build()
    assert hills.osm_text(nodes, ways) == HILLS.read_text()
    assert nodes[outlier][2] == pytest.approx(hills.elevation_m(*nodes[outlier][:2]) + hills.OUTLIER_M, abs=0.06)


def test_tunnel_goes_straight_under_the_hill(tagged):
    profiles = _profiles(tagged[0])
    tunnel = _edges_of(profiles, "Bergtunnel")
    assert len(tunnel) == 1  # the lap's direction (the loop has no crossing to turn at: the other is cut)
    for p in tunnel:
        assert _off_straight_m(p) < 0.05
        # the ground above (what the inner tags said) is up to 63 m above the tunnel
        assert (p[:, 2] - p[:, 1]).max() > 55.0
    # the portals are where the road meets the terrain
    roads = _edges_of(profiles, "Bergweg")
    assert roads
    for p in roads:
        assert np.abs(p[:, 1] - p[:, 2]).max() < 0.5


def test_bridge_goes_straight_over_the_valley(tagged):
    profiles = _profiles(tagged[0])
    bridge = _edges_of(profiles, "Talbruecke")
    assert len(bridge) == 1
    for p in bridge:
        assert _off_straight_m(p) < 0.05
        assert (p[:, 1] - p[:, 2]).max() > 35.0  # the valley floor is 38 m below the deck
    roads = _edges_of(profiles, "Talstrasse")
    assert roads
    for p in roads:
        assert np.abs(p[:, 1] - p[:, 2]).max() < 0.6  # the approaches keep the terrain


def test_sparse_noisy_tags_are_smoothed_and_the_wrong_one_is_dropped(tagged):
    profiles = _profiles(tagged[0])
    street = _edges_of(profiles, "Gartenweg")
    assert street
    for p in street:
        # tags off by up to 3 m on every third node and one by 30 m: the cleaned street is within
        # 2.5 m of the terrain and its grade within 5 % (the terrain's own is under 1 %)
        assert np.abs(p[:, 1] - p[:, 2]).max() < 2.5
        grade = 100.0 * np.diff(p[:, 1]) / np.maximum(np.diff(p[:, 0]), 1e-9)
        assert np.abs(grade[np.diff(p[:, 0]) > 2.0]).max() < 5.0
    report = tagged[1]["elevation_cleaning"]
    _, _, outlier = hills.build()
    worst = report["outlier_examples"][0]
    assert worst["node"] == str(outlier) and worst["observed_m"] - worst["cleaned_m"] > 25.0


def test_import_summary_says_what_was_changed(tagged):
    out, summary = tagged
    report = summary["elevation_cleaning"]
    assert json.loads((out / "import.json").read_text())["elevation_cleaning"] == report
    assert report["structures"] == {"tunnels": 1, "bridges": 1, "layers": 0}
    assert report["structure_length_m"]["tunnels"] == pytest.approx(500.0, abs=1.0)
    assert report["structure_max_change_m"] > 55.0  # the tags above the tunnel
    assert report["outliers"] >= 1 and report["max_change_m"] > 25.0
    raw, clean = report["max_abs_grade_raw_pct"], report["max_abs_grade_pct"]
    assert abs(raw["grade_pct"]) > GRADE_LIMITS_PCT["urban"] and raw["way"] in (WAY["Gartenweg"], WAY["Bergtunnel"],
                                                                                 WAY["Talbruecke"])
    assert abs(clean["grade_pct"]) < 8.0 and report["segments_over_limit_raw"] > 0 and report["segments_over_limit"] == 0
    assert "lambda" in report["filter"] and "straight" in report["filter"]
    # the lap itself: within the class limits, reported per class
    assert summary["max_abs_grade_pct_by_class"]["suburban"] < 8.0
    assert summary["max_abs_grade_pct_by_class"]["urban"] < 5.0
    assert summary["grade_limits_pct"] == {"suburban": 20.0, "urban": 35.0}


def test_heightmap_roads_follow_the_terrain_but_not_into_the_tunnel(from_heightmap):
    out, summary = from_heightmap
    report = summary["elevation_cleaning"]
    assert summary["elevation_source"] == "heightmap-csv" and report["added_nodes"] > 500  # every 10 m
    profiles = _profiles(out)
    for name in ("Bergtunnel", "Talbruecke"):
        assert _edges_of(profiles, name)
        for p in _edges_of(profiles, name):
            assert _off_straight_m(p) < 0.05
    # elsewhere the bilinear terrain, smoothed: within 0.6 m (the valley's flanks curve most)
    for name in ("Hafenstrasse", "Bergweg", "Talstrasse", "Gartenweg"):
        assert _edges_of(profiles, name), name
        for p in _edges_of(profiles, name):
            assert np.abs(p[:, 1] - p[:, 2]).max() < 0.6, name


def test_geotiff_deflate_read_with_pillow(tmp_path):
    """A compressed GeoTIFF (Deflate, as DEMs are shipped) of the terrain: sampled like the CSV."""
    from PIL import Image

    from evtorque.pipeline.scenario.osm.geo import load_heightmap_geotiff

    xs, ys = np.arange(-200.0, 2201.0, 25.0), np.arange(1800.0, -201.0, -25.0)  # rows north to south
    lat_n, lon_w = hills.to_latlon(xs[0], ys[0])
    lat_s, lon_e = hills.to_latlon(xs[-1], ys[-1])
    z = np.array([[hills.elevation_m(x, y) for x in xs] for y in ys], dtype=np.float32)
    path = tmp_path / "dem.tif"
    geokeys = (1, 1, 0, 3, 1024, 0, 1, 2, 1025, 0, 1, 2, 2048, 0, 1, 4326)  # geographic, pixel is point, WGS84
    Image.fromarray(z).save(path, compression="tiff_deflate", tiffinfo={
        33550: ((lon_e - lon_w) / (len(xs) - 1), (lat_n - lat_s) / (len(ys) - 1), 0.0),
        33922: (0.0, 0.0, 0.0, lon_w, lat_n, 0.0), 34735: geokeys})
    dem = load_heightmap_geotiff(path)
    for x, y in ((1000.0, 1600.0), (2000.0, 800.0), (313.0, 777.0)):
        lat, lon = hills.to_latlon(x, y)
        assert float(dem(np.array([lat]), np.array([lon]))[0]) == pytest.approx(hills.elevation_m(x, y), abs=1.5)


def test_generate_on_the_cleaned_lap_is_a_sane_dataset(tagged, tmp_path):
    """Issue 15's target for a real hilly city: grades within the class limits, tracking RMSE
    under 0.5 m/s and the BEV's distance within 2 % of SUMO's."""
    from evtorque.pipeline.jobs.generate import generate

    summary = generate(tagged[0], 0, tmp_path / "lap")
    physics = summary["physics"]
    assert physics["ok"] and summary["lap_completed"]
    assert physics["tracking_rmse_mps"] < 0.5
    assert abs(physics["distance_ratio"] - 1.0) < 0.02
    assert all(physics["max_abs_grade_pct_by_class"][c] <= GRADE_LIMITS_PCT[c]
               for c in physics["max_abs_grade_pct_by_class"])
    assert math.isclose(summary["distance_m"], physics["distance_m"], rel_tol=1e-6)
