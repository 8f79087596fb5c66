"""A steep coastal town on several levels (data/osm/coast.osm, written by data/osm/make_coast.py):
what netconvert makes of roads on several levels and of steep streets with close junctions, and
what `scenario import` repairs (issue 27, item 18).

The extract has ele on every node, smooth along each way; the cleaning changes little. Taken as
netconvert builds it, the network still has grades no road has: a viaduct and a tunnel each merged
with the street across them (a node of each at one lat/lon), the rise of a 24 % street between
two junctions 23 m apart on a 10 m lane, joined junctions at the mean height of their nodes."""

import importlib.util
import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.scenario.grades import GRADE_LIMITS_PCT, grade_limit_pct
from evtorque.pipeline.scenario.osm.elevation import clean_elevation
from evtorque.pipeline.scenario.osm.importer import OSM_NETCONVERT_OPTIONS, _netconvert, import_osm
from evtorque.pipeline.scenario.osm.levels import LEVEL_GAP_M, separate_levels
from evtorque.pipeline.scenario.osm.source import OsmScan, fill_elevation, scan_osm, type_file_text, write_with_elevation

DATA = Path(__file__).parent / "data" / "osm"
COAST = DATA / "coast.osm"
_spec = importlib.util.spec_from_file_location("make_coast", DATA / "make_coast.py")
coast = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(coast)
NODES, WAYS, FEATURES = coast.build()
WAY = {}
for _k, (_refs, _tags) in enumerate(WAYS):
    WAY.setdefault(_tags["name"], []).append(str(5000 + _k))
# on the right-hand lanes: the coast road east (through the tunnel), the hairpins up, the upper
# contour street west, Via Verdi up, the Salita down (both staggered junctions, under the
# viaduct), the lower contour street east, the east ramp, the viaduct west, the west ramp
WAYPOINTS = [coast.to_latlon(450, 6), coast.to_latlon(1100, 6), coast.to_latlon(800, 304),
             coast.to_latlon(604, 380), coast.to_latlon(296, 420), coast.to_latlon(650, 146),
             coast.to_latlon(450, 84)]


def _lanes(root) -> dict[str, np.ndarray]:
    return {lane.get("id"): np.array([[float(v) for v in p.split(",")] for p in lane.get("shape").split()])
            for edge in root.iter("edge") for lane in edge.findall("lane")}


def _ways(root) -> dict[str, list[str]]:
    """OSM way(s) of every normal edge (the lanes' origId)."""
    return {e.get("id"): e.find("lane/param[@key='origId']").get("value").split()
            for e in root.iter("edge") if not e.get("function")}


def _grade(pts: np.ndarray) -> float:
    d = np.hypot(*np.diff(pts[:, :2], axis=0).T)
    ok = d >= 0.5
    return float(np.max(np.abs(np.diff(pts[:, 2])[ok]) / d[ok]) * 100.0) if ok.any() else 0.0


def _classes(root) -> dict[str, str]:
    return {e.get("id"): next(p.get("value") for p in e.findall("param") if p.get("key") == "road_class")
            for e in root.iter("edge") if not e.get("function")}


def _ground(nid) -> float:
    return NODES[nid][2]


@pytest.fixture(scope="module")
def bare_netconvert(tmp_path_factory):
    """The network netconvert builds from the cleaned elevation as it is (the import's way before)."""
    tmp = tmp_path_factory.mktemp("coast-netconvert")
    scan = scan_osm(COAST)
    cleaning = clean_elevation(scan, raw_ele=fill_elevation(scan))
    write_with_elevation(scan, cleaning.ele, tmp / "with_ele.osm")
    (tmp / "osm.typ.xml").write_text(type_file_text())
    net = tmp / "net.net.xml"
    _netconvert(["--osm-files", str(tmp / "with_ele.osm"), "-t", str(tmp / "osm.typ.xml"), *OSM_NETCONVERT_OPTIONS,
                 "--osm.elevation", "true", "-o", str(net)], COAST, "on the coast", net)
    return ET.parse(net).getroot(), cleaning


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    out = tmp_path_factory.mktemp("coast") / "coast"
    return out, import_osm(COAST, WAYPOINTS, out)


# --------------------------------------------------------------------------------------------
def test_the_fixture_is_what_its_generator_writes_and_has_its_features():
    assert coast.osm_text(NODES, WAYS) == COAST.read_text()
    scan = scan_osm(COAST)
    assert scan.tagged_road_nodes() == len(scan.road_nodes) == len(NODES)  # ele on every node
    for refs, tags in WAYS:  # smooth along each way: grades of a steep town, no steps
        g = [100.0 * (NODES[b][2] - NODES[a][2]) / math.dist(NODES[a][:2], NODES[b][:2]) for a, b in zip(refs, refs[1:])]
        assert max(map(abs, g)) < 28.0, tags["name"]
        assert all(abs(p - q) <= 10.5 for p, q in zip(g, g[1:])), tags["name"]
    steep = {t["name"] for refs, t in WAYS if any(
        abs(NODES[b][2] - NODES[a][2]) > 0.2 * math.dist(NODES[a][:2], NODES[b][:2]) for a, b in zip(refs, refs[1:]))}
    assert {"Salita del Castello", "Via Verdi", "Via del Capo"} <= steep
    # two nodes at one lat/lon, one level apart (no shared node), and two 0.4 m apart
    for upper, lower in (("viaduct_node_over_salita", "salita"), ("capo_node_over_tunnel", "tunnel_node_under_capo")):
        a = FEATURES[upper]
        b = next(n for n in np.atleast_1d(FEATURES[lower]) if NODES[n][:2] == NODES[a][:2])
        assert scan.nodes[str(a)][:2] == scan.nodes[str(b)][:2] and abs(NODES[a][2] - NODES[b][2]) > 10.0
    gap = math.dist(NODES[FEATURES["viaduct_node_over_verdi"]][:2], NODES[FEATURES["verdi_node_under_viaduct"]][:2])
    assert gap == pytest.approx(coast.VERDI_OFFSET_M)
    tags = [t for _, t in WAYS]
    assert sum(t.get("bridge") == "yes" and t.get("layer") == "1" for t in tags) == 1
    assert sum(t.get("tunnel") == "yes" and t.get("layer") == "-1" for t in tags) == 1
    ramps = [t for t in tags if t["name"].startswith("Rampa")]
    assert len(ramps) == 2 and not any({"bridge", "layer", "tunnel"} & set(t) for t in ramps)  # untagged


def test_netconvert_merges_levels_and_flattens_junctions(bare_netconvert):
    """The mechanisms, on netconvert's own network: nodes at one lat/lon merged across levels
    (the ele read last wins), junctions flat at their node's z (a 10 m lane carries the rise
    between junctions 23 m apart), joined junctions at their nodes' mean z."""
    root, cleaning = bare_netconvert
    z = {j.get("id"): float(j.get("z")) for j in root.iter("junction") if j.get("type") != "internal"}
    ways, lanes = _ways(root), _lanes(root)
    salita, viaduct = FEATURES["salita"], FEATURES["viaduct_node_over_salita"]
    under = next(n for n in salita if NODES[n][:2] == NODES[viaduct][:2])
    assert str(viaduct) not in z  # merged into the Salita's node ...
    meets = {w for e in root.iter("edge") if not e.get("function") and str(under) in (e.get("from"), e.get("to"))
             for w in ways[e.get("id")]}
    assert set(WAY["Salita del Castello"]) <= meets and set(WAY["Ponte Sopraelevata"]) <= meets  # ... a junction
    assert z[str(under)] == pytest.approx(cleaning.ele[str(viaduct)], abs=0.02)  # at the deck's height
    assert z[str(under)] - cleaning.ele[str(under)] > 10.0
    tunnel_edges = [e for e in ways if ways[e] == WAY["Galleria del Capo"][:1]]
    assert max(_grade(lanes[f"{e}_0"]) for e in tunnel_edges) > 40.0  # the tunnel climbs to the street above
    # the Salita between the side streets 23 m apart
    a, b = FEATURES["stagger_upper"]
    edge = next(e for e in root.iter("edge") if (e.get("from"), e.get("to")) == (str(a), str(b)))
    lane = lanes[edge.find("lane").get("id")]
    assert lane[0, 2] == pytest.approx(z[str(a)], abs=0.02) and lane[-1, 2] == pytest.approx(z[str(b)], abs=0.02)
    own = 100.0 * (cleaning.ele[str(b)] - cleaning.ele[str(a)]) / coast.STAGGER_M["upper"]
    assert own < 26.0 and _grade(lane) > 80.0
    # the side streets 8 m apart: one junction at the mean height
    a, b = FEATURES["stagger_lower"]
    joined = next(j for j in z if j.startswith("cluster_") and {str(a), str(b)} <= set(j.split("_")[1:]))
    assert z[joined] == pytest.approx((cleaning.ele[str(a)] + cleaning.ele[str(b)]) / 2.0, abs=0.02)
    # junctions 0.4 m apart in plan that no road connects are not joined
    assert str(FEATURES["verdi_node_under_viaduct"]) in z


def test_import_of_the_coast_keeps_the_levels_apart(imported):
    out, summary = imported
    report = summary["elevation_cleaning"]
    levels = report["levels"]
    assert levels["kept_apart"] == 2 and levels["merged_one_level"] == 1
    pairs = {frozenset(e["nodes"]) for e in levels["kept_apart_examples"]}
    under_salita = next(n for n in FEATURES["salita"] if NODES[n][:2] == NODES[FEATURES["viaduct_node_over_salita"]][:2])
    assert pairs == {frozenset({str(under_salita), str(FEATURES["viaduct_node_over_salita"])}),
                     frozenset({str(FEATURES["tunnel_node_under_capo"]), str(FEATURES["capo_node_over_tunnel"])})}
    for e in levels["kept_apart_examples"]:
        assert abs(e["elevation_m"][1] - e["elevation_m"][0]) > 10.0 and e["levels"][0] != e["levels"][1]
    merged = levels["merged_one_level_examples"][0]
    assert set(merged["nodes"]) == {str(n) for n in FEATURES["terrace_link_top"]}
    assert merged["max_change_m"] == pytest.approx(abs(coast.LINK_ELE_OFFSET_M) / 2.0, abs=0.05)
    root = ET.parse(out / "net.net.xml").getroot()
    ways = _ways(root)
    viaduct_edges = {e for e, w in ways.items() if set(w) & set(WAY["Ponte Sopraelevata"])}
    salita_edges = {e for e, w in ways.items() if set(w) & set(WAY["Salita del Castello"])}
    ends = lambda edges: {n for e in root.iter("edge") if e.get("id") in edges for n in (e.get("from"), e.get("to"))}
    assert not ends(viaduct_edges) & ends(salita_edges)  # no junction between the viaduct and the Salita
    # every lane point within 3 m in plan of the crossing is at its own road's height there
    from evtorque.pipeline.scenario.osm.geo import NetProjection

    projection = NetProjection.from_net(out / "net.net.xml")
    lanes = _lanes(root)
    for edges, node in ((viaduct_edges, FEATURES["viaduct_node_over_salita"]), (salita_edges, under_salita)):
        near = 0
        for lane_id, pts in lanes.items():
            if lane_id.rsplit("_", 1)[0] not in edges:
                continue
            lat, lon = projection.to_latlon(pts[:, 0], pts[:, 1])
            x, y = coast.to_xy(lat, lon)
            at = np.hypot(x - NODES[node][0], y - NODES[node][1]) < 3.0
            assert np.abs(pts[at, 2] - NODES[node][2]).max(initial=0.0) < 0.6, lane_id
            near += int(at.sum())
        assert near >= 2


def test_every_lane_follows_its_road_and_the_junctions_slope_with_them(imported):
    out, summary = imported
    root = ET.parse(out / "net.net.xml").getroot()
    lanes, classes = _lanes(root), _classes(root)
    for edge in root.iter("edge"):
        if edge.get("function"):
            continue
        for lane in edge.findall("lane"):
            assert _grade(lanes[lane.get("id")]) <= grade_limit_pct(classes[edge.get("id")]), lane.get("id")
    # a junction's connections: straight from the end of the lane they leave to the start of the
    # one they enter (through both parts of one split at an internal junction)
    onward = {f"{c.get('from')}_{c.get('fromLane')}": c.get("via") for c in root.iter("connection")
              if c.get("from").startswith(":")}
    checked = 0
    for con in root.iter("connection"):
        if con.get("from").startswith(":") or not con.get("via"):
            continue
        chain = [con.get("via")]
        while onward.get(chain[-1]):
            chain.append(onward[chain[-1]])
        pts = np.concatenate([lanes[c] for c in chain])
        assert pts[0, 2] == pytest.approx(lanes[f"{con.get('from')}_{con.get('fromLane')}"][-1, 2], abs=0.011)
        assert pts[-1, 2] == pytest.approx(lanes[f"{con.get('to')}_{con.get('toLane')}"][0, 2], abs=0.011)
        assert all(_grade(lanes[c]) <= GRADE_LIMITS_PCT["urban"] for c in chain)
        checked += 1
    assert checked > 100
    # the lane between the side streets 23 m apart: the street's own grade, not 88 %
    network = summary["elevation_cleaning"]["network"]
    a, b = FEATURES["stagger_upper"]
    edge = next(e for e in root.iter("edge") if (e.get("from"), e.get("to")) == (str(a), str(b)))
    own = 100.0 * (NODES[b][2] - NODES[a][2]) / coast.STAGGER_M["upper"]
    assert _grade(lanes[edge.find("lane").get("id")]) == pytest.approx(own, abs=1.5)
    repaired = {r["edge"]: r for r in network["repairs"]}
    assert repaired[edge.get("id")]["grade_pct_before"] > 80.0
    assert repaired[edge.get("id")]["grade_pct_after"] == pytest.approx(own, abs=1.5)
    assert "flat" in repaired[edge.get("id")]["cause"]
    assert any("joined by netconvert" in r["cause"] for r in network["repairs"])
    assert network["lanes_over_limit_before"] >= 3 and network["lanes_over_limit"] == 0
    assert network["steepest_lane_before"]["grade_pct"] > 80.0 and network["steepest_lane"]["grade_pct"] < 27.0


def test_import_summary_says_what_was_repaired(imported):
    out, summary = imported
    report = summary["elevation_cleaning"]
    assert json.loads((out / "import.json").read_text())["elevation_cleaning"] == report
    assert "nodes at 2 positions on different levels kept apart" in report["summary"]
    assert "steepest lane" in report["summary"] and report["network"]["lanes"] > 50
    assert summary["max_abs_grade_pct_by_class"]["urban"] < 27.0  # the Salita's 24 %, the lap's steepest
    assert summary["max_abs_grade_pct_by_class"]["urban"] > 20.0
    assert summary["elevation_max_m"] - summary["elevation_min_m"] > 90.0
    lap = ET.parse(out / "ego.rou.xml").getroot().find("route").get("edges").split()
    ways = _ways(ET.parse(out / "net.net.xml").getroot())
    on_lap = {w for e in lap for w in ways[e]}
    for name in ("Galleria del Capo", "Via dei Tornanti", "Via Verdi", "Salita del Castello", "Ponte Sopraelevata",
                 "Rampa Ovest", "Rampa Est"):
        assert set(WAY[name]) & on_lap, name


def test_generate_drives_the_coast(imported, tmp_path):
    from evtorque.pipeline.jobs.generate import generate

    summary = generate(imported[0], 0, tmp_path / "lap")
    physics = summary["physics"]
    assert summary["lap_completed"] and summary["teleports"] == 0 and physics["ok"]
    assert physics["tracking_rmse_mps"] < 0.5 and abs(physics["distance_ratio"] - 1.0) < 0.02
    assert 20.0 < physics["max_abs_grade_pct_by_class"]["urban"] < 27.0


def test_a_road_steeper_than_the_limit_on_its_own_profile_is_beyond_repair(tmp_path):
    out = tmp_path / "coast"
    with pytest.raises(InputError, match=r"grade -?2\d\.\d % at edge .* is steeper than max_grade_pct \(20 %.*; "
                                         r"beyond repair: OSM way \d+ \((Salita del Castello|Via Verdi)\) itself "
                                         r"rises 2\d\.\d % there") as err:
        import_osm(COAST, WAYPOINTS, out, max_grade_pct=20.0)
    assert "\n" not in str(err.value) and not out.exists()


def test_separate_levels_by_layer_height_and_other_nodes(tmp_path):
    """Nodes at one position: other layers or more than LEVEL_GAP_M apart stay apart (moved along
    their way); one level gets one elevation, and so does a non-road node there."""
    nodes = {"1": (44.0, 9.0, None), "2": (44.0, 9.001, None), "3": (44.0, 9.0005, None), "4": (44.001, 9.0005, None),
             "5": (44.0, 9.0005, None), "6": (43.999, 9.0005, None), "7": (44.0, 9.0005, None),
             "8": (44.0, 9.0005, None)}
    scan = OsmScan(tmp_path / "x.osm", nodes=nodes, roads=[("10", ["1", "3", "2"]), ("11", ["4", "5", "6"]),
                                                          ("12", ["7", "4"])],
                   way_tags={"10": {"highway": "residential"}, "11": {"highway": "residential"},
                             "12": {"highway": "residential", "bridge": "yes"}})
    # node 3 (way 10, layer 0) and 5 (way 11, layer 0) 1 m apart in height: one level; 7 (bridge) apart;
    # 8 is no road node
    ele = {"1": 10.0, "2": 10.0, "3": 10.0, "4": 11.0, "5": 11.0, "6": 11.0, "7": 16.0}
    repair = separate_levels(scan, ele)
    assert set(repair.moved) == {"7"}
    lat, lon = repair.moved["7"]
    assert math.hypot((lat - 44.0) * 111_195.0, (lon - 9.0005) * 111_195.0 * math.cos(math.radians(44.0))) \
        == pytest.approx(0.25, abs=0.01)
    assert lat > 44.0  # along its way, towards node 4
    assert repair.ele["3"] == repair.ele["5"] == pytest.approx(10.5) and repair.ele["8"] == pytest.approx(10.5)
    assert repair.report["kept_apart"] == 1 and repair.report["merged_one_level"] == 1
    # the same layer, but further apart in height than a road climbs there: an untagged overpass
    ele["5"] = 10.0 + LEVEL_GAP_M + 0.5
    assert set(separate_levels(scan, ele).moved) == {"5", "7"}
