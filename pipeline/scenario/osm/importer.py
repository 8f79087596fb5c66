"""`evtorque scenario import`: a scenario folder from an OpenStreetMap extract and waypoints.

`import_osm` builds a SUMO network for passenger traffic with netconvert (speed limits and
traffic lights from OSM, defaults by road type from `pipeline.scenario.osm.source.ROAD_TYPES`, ramps
guessed, close junctions joined), gives it elevation that real roads have (OSM ``ele`` tags, a
GeoTIFF or a CSV grid, cleaned along the roads with tunnels and bridges straight between their
ends: `pipeline.scenario.osm.elevation`; netconvert reads the result as ``ele`` tags of every road
node, with nodes at one position on different levels kept apart: `pipeline.scenario.osm.levels`),
stitches the ego's closed lap through the waypoints (`pipeline.scenario.osm.route`), cuts the
network down to the part the lap lies in (every road reachable from every other, so background
traffic can drive anywhere on it), tags each edge with its road class, puts every lane back on its
road's cleaned profile (netconvert makes junctions flat: `pipeline.scenario.osm.net_elevation`),
and writes an ordinary scenario folder:

    scenario.toml   [network] net = "net.net.xml" (prebuilt), [route] file = "ego.rou.xml",
                    [traffic] the bubble's densities x `density`, [import] what made it
    net.net.xml, vtypes.add.xml, ego.rou.xml, import.json (the summary), build/ (built)

Background traffic is the run-time bubble of `pipeline.sumo.worker` (vehicles inserted along the
ego's route and on the roads feeding it, per road class in vehicles per km and lane): `density`
scales its three densities. Everything is staged and renamed into place at the end; on any
error nothing is left behind.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import os
import random
import re
import shutil
import subprocess
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Sequence

from evtorque.pipeline.errors import InputError, check_input_file
from evtorque.pipeline.scenario.grades import check_override, grade_limit_pct
from evtorque.pipeline.scenario.osm.elevation import clean_elevation
from evtorque.pipeline.scenario.osm.geo import NetProjection, load_heightmap_csv, load_heightmap_geotiff, network_z_range
from evtorque.pipeline.scenario.osm.levels import separate_levels
from evtorque.pipeline.scenario.osm.net_elevation import apply_way_elevation, lane_place, way_profiles
from evtorque.pipeline.scenario.osm.route import plan_lap, waypoint_label
from evtorque.pipeline.scenario.osm.source import (SPEED_LIMIT_NONE_MPS, fill_elevation, road_class, scan_osm,
                                          type_file_text, write_with_elevation)
from evtorque.pipeline.limits import check_seed
from evtorque.pipeline.outputs import check_output_dir, evtorque_version, file_sha256, staged_output, write_json
from evtorque.pipeline.scenario.model import EgoStyle, TrafficParams, build_scenario, load_scenario
from evtorque.pipeline.scenario.procedural import VTYPES_XML, ego_table
from evtorque.vehicle.tomlfile import toml_document
from evtorque.pipeline.sumo.env import sumo_binary, sumo_env

_log = logging.getLogger(__name__)

OSM_NETCONVERT_OPTIONS = (
    "--proj.utm", "true",
    "--geometry.remove", "true",  # join edges at geometry-only OSM nodes
    "--ramps.guess", "true",
    "--junctions.join", "true",  # OSM draws one crossing as several close nodes
    "--tls.guess-signals", "true",  # signals tagged on the approaches of a crossing
    "--tls.discard-simple", "true",
    "--tls.join", "true",
    "--tls.default-type", "static",
    "--no-turnarounds.except-deadend", "true",
    "--roundabouts.guess", "true",
    "--junctions.corner-detail", "5",
    "--keep-edges.by-vclass", "passenger",
    "--remove-edges.isolated", "true",
    "--output.street-names", "true",
    "--osm.speedlimit-none", f"{SPEED_LIMIT_NONE_MPS}",
    "--output.original-names", "true",  # each lane's OSM way (origId), for the lanes' elevation
)
PATH_METRICS = ("fastest", "shortest")
DENSITY_MAX = 5.0  # SUMO_NOTES: at 2x the paper-like demand a lap already costs 4x the time
NETCONVERT_TIMEOUT_S = 1800.0  # per netconvert call: a city extract takes seconds to minutes


def parse_waypoint(text: str, index: int = 0) -> tuple[float, float]:
    """(lat, lon) in degrees from "LAT,LON"; InputError naming the waypoint (index from 0)."""
    try:
        lat, lon = (float(v) for v in str(text).split(","))
    except ValueError:
        raise InputError(f"waypoint {index + 1}: {text!r}; expected LAT,LON in degrees, "
                         "e.g. 48.137,11.575") from None
    return _check_latlon(lat, lon, index)


def _check_latlon(lat, lon, index: int) -> tuple[float, float]:
    try:
        ok = not isinstance(lat, bool) and not isinstance(lon, bool) and all(
            math.isfinite(float(v)) for v in (lat, lon))
    except (TypeError, ValueError):
        ok = False
    if not ok or not (-90.0 <= float(lat) <= 90.0 and -180.0 <= float(lon) <= 180.0):
        raise InputError(f"waypoint {index + 1}: ({lat!r}, {lon!r}); expected lat in -90..90 and lon in "
                         "-180..180 degrees")
    return float(lat), float(lon)


def _netconvert(args: list[str], source: Path, what: str, output: Path) -> float:
    """Run netconvert writing `output`; returns its wall time (s). InputError naming `source`."""
    env = sumo_env()
    env.setdefault("PROJ_LIB", env["PROJ_DATA"])  # the PyPI netconvert's PROJ looks here for proj.db
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([str(sumo_binary("netconvert")), *args, "--no-warnings", "true"],
                              capture_output=True, text=True, env=env, timeout=NETCONVERT_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise InputError(f"{source}: netconvert did not finish {what} within {NETCONVERT_TIMEOUT_S:.0f} s; "
                         "expected a smaller OSM extract") from None
    if proc.returncode != 0:
        errors = [line for line in proc.stderr.splitlines() if line.startswith("Error")]
        first = errors[0] if errors else (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise InputError(f"{source}: netconvert failed {what}: {first}")
    if not output.is_file():
        raise InputError(f"{source}: netconvert wrote no network {what}; expected roads for cars")
    return time.perf_counter() - t0




def _report_repairs(report: dict, levels: dict, network: dict) -> None:
    """Add what `separate_levels` and `apply_way_elevation` repaired to the cleaning's report."""
    report["levels"], report["network"] = levels, network
    before, after = network["steepest_lane_before"], network["steepest_lane"]
    report["summary"] += (
        f"; nodes at {levels['kept_apart']} positions on different levels kept apart; lanes on their "
        f"roads' profiles ({network['lanes_over_limit_before']} over their limits as netconvert built them): "
        f"steepest lane {before['grade_pct'] if before else 0:.1f} % -> {after['grade_pct'] if after else 0:.1f} %")


def _beyond_repair(message: str, steepest: dict, classes: dict, root: ET.Element, projection,
                   max_grade_pct: float | None) -> str:
    """Why the build's refusal of a steep lap edge (`message`, pipeline.sumo.net) cannot be repaired:
    the edge's road rises that steeply on its own cleaned profile (its lanes no longer depend on
    netconvert's junctions), or "" (the grade lies across a junction)."""
    match = re.search(r"grade -?[0-9.]+ % at edge '([^']+)'", message)
    worst = steepest.get(match.group(1)) if match else None
    if worst is None or worst["grade_pct"] <= grade_limit_pct(classes.get(match.group(1), "urban"), max_grade_pct):
        return ""
    name = next((f" ({e.get('name')})" for e in root.iter("edge") if e.get("id") == match.group(1) and e.get("name")), "")
    at = lane_place(projection, worst["shape"])
    return (f"; beyond repair: OSM way {', '.join(worst['ways'])}{name} itself rises {worst['grade_pct']:.1f} % "
            f"there (lat {at['lat']:.6f}, lon {at['lon']:.6f}) on its cleaned profile, which the lanes follow: "
            "the elevation data give the road this grade")


def _tag_road_classes(root: ET.Element) -> dict[str, str]:
    classes = {}
    for edge in root.iter("edge"):
        if edge.get("function"):
            continue
        speeds = [float(lane.get("speed")) for lane in edge.findall("lane")]
        cls = road_class(edge.get("type", ""), max(speeds) if speeds else 0.0)
        for old in [p for p in edge.findall("param") if p.get("key") == "road_class"]:
            edge.remove(old)
        ET.SubElement(edge, "param", key="road_class", value=cls)
        classes[edge.get("id")] = cls
    return classes


def _shift_signals(root: ET.Element, seed: int) -> int:
    """Seeded offsets for every signal program (netconvert gives all of them offset 0: a green
    wave everywhere, SUMO_NOTES); returns the number of programs."""
    rng = random.Random(seed)
    programs = sorted(root.iter("tlLogic"), key=lambda t: t.get("id"))
    for tl in programs:
        cycle_s = sum(float(p.get("duration")) for p in tl.findall("phase"))
        tl.set("offset", str(rng.randrange(max(1, int(cycle_s)))))
    return len(programs)


def _scenario_toml(name: str, description: str, provenance: dict, depart_pos_m: float, density: float,
                   max_duration_s: float, flat: bool, max_grade_pct: float | None = None, surface=None) -> str:
    from evtorque.pipeline.scenario.surface import DRY_PLAN, surface_table

    base = TrafficParams()
    traffic = {f.name: float(getattr(base, f.name)) for f in dataclasses.fields(TrafficParams)}
    for cls in ("urban", "suburban", "highway"):
        traffic[f"density_{cls}_veh_per_km_lane"] = round(base.density(cls) * density, 4)
    surface_doc, surface_comments, surface_notes = surface_table(surface or DRY_PLAN)
    network = {"net": "net.net.xml", "vtypes": "vtypes.add.xml", **({"flat": True} if flat else {}),
               **({"max_grade_pct": max_grade_pct} if max_grade_pct is not None else {})}
    doc = {"name": name, "description": description, "import": dict(provenance), "network": network,
           "route": {"file": "ego.rou.xml", "depart_pos_m": depart_pos_m}, "traffic": traffic,
           "ego": ego_table(EgoStyle()), "surface": surface_doc,
           "run": {"step_length_s": 0.1, "max_duration_s": max_duration_s}}
    comments = {
        "": ["Written by `evtorque scenario import` from an OpenStreetMap extract: the network",
             "(net.net.xml) and the ego's lap (ego.rou.xml) are prebuilt; run the import again to change",
             "them. Edit [traffic], [ego] and [run] freely."],
        "network": [*(["flat: no elevation data, imported flat on request (--flat)"] if flat else []),
                    *(["max_grade_pct: the grade limit of every road class (--max-grade-pct), instead of "
                       "pipeline.scenario.grades"] if max_grade_pct is not None else [])],
        "route": ["closed lap through the waypoints, stitched on the finished network"],
        "traffic": ["background traffic kept around the ego, vehicles per km and lane by road class: the",
                    f"defaults of pipeline.scenario.model.TrafficParams x density {density:g}"],
        **surface_comments,
    }
    return toml_document(doc, comments=comments, notes=surface_notes)


# --------------------------------------------------------------------------------------------
def import_osm(osm_path: str | os.PathLike, waypoints: Sequence, out_dir: str | os.PathLike, *,
               heightmap: str | os.PathLike | None = None, flat: bool = False, density: float = 1.0,
               path: str = "fastest", snap_max_m: float = 200.0, seed: int = 0, name: str | None = None,
               overwrite: bool = False, max_grade_pct: float | None = None, surface=None) -> dict:
    """Import an OSM extract as a scenario folder with a closed ego lap through `waypoints`.

    Parameters
    ----------
    osm_path : .osm or .osm.gz file
    waypoints : sequence of (lat, lon) pairs in degrees, or "LAT,LON" strings; at least 2. The lap
        runs from the first through every other in order and back to the first.
    out_dir : the scenario folder to write: new, empty or an earlier import (replaced as a whole);
        any other folder only with `overwrite`.
    heightmap : elevation instead of the OSM ``ele`` tags: a GeoTIFF (.tif/.tiff, WGS84 lat/lon)
        or a CSV grid (.csv, columns lat, lon, elevation_m); bilinear, sampled every 10 m along
        the roads.
    flat : import without elevation (z = 0). Without it, an OSM file whose roads have no ``ele``
        tag and no heightmap is refused.
    density : factor on the background traffic densities of `pipeline.scenario.model.TrafficParams`
        (0..5; 0: no background traffic).
    path : "fastest" (travel time at the speed limits) or "shortest" (length) between waypoints.
    snap_max_m : m, farthest a waypoint may be from a passenger lane.
    seed : seeds the signal offsets.
    name : scenario name (default: the folder name).
    max_grade_pct : grade limit of every road class (default: `pipeline.scenario.grades`), for a
        network of steeper real roads; written to scenario.toml.
    surface : the scenario's [surface] (`pipeline.scenario.surface.surface_option`: a name, a peak
        friction, a surface file or a SurfacePlan; default dry); its stretches are checked on the lap.

    Returns
    -------
    dict, also written to out_dir/import.json: scenario, directory, osm_file, osm_sha256,
    elevation_source, waypoints (lat, lon, edge, position_m, snap_distance_m each),
    network_edges, network_junctions, traffic_lights, edges_cut, route_edges, route_length_m,
    signals_on_route, road_class_share (of the lap's length), elevation_min_m, elevation_max_m,
    max_abs_grade_pct, max_abs_grade_pct_by_class, elevation_cleaning (what the cleaning changed,
    `pipeline.scenario.osm.elevation`), density, netconvert_wall_s, wall_s.

    Each stage is logged as it starts (INFO). Raises InputError (one line naming the file, waypoint
    or option) on bad input.
    """
    wall0 = time.perf_counter()
    say = _log.info
    osm_path, out_dir = Path(osm_path), Path(out_dir)
    check_input_file(osm_path, "an .osm or .osm.gz file")
    points = [parse_waypoint(w, k) if isinstance(w, str) else _check_latlon(*_pair(w, k), k)
              for k, w in enumerate(waypoints)]
    if len(points) < 2:
        raise InputError(f"waypoints: {len(points)} given; expected at least 2 (the lap runs through all "
                         "and back to the first)")
    if isinstance(density, bool) or not isinstance(density, (int, float)) or not 0.0 <= density <= DENSITY_MAX:
        raise InputError(f"density: {density!r}; expected a factor in 0..{DENSITY_MAX:g}")
    if path not in PATH_METRICS:
        raise InputError(f"path: {path!r}; expected one of {', '.join(PATH_METRICS)}")
    if isinstance(snap_max_m, bool) or not isinstance(snap_max_m, (int, float)) or not 0.0 < snap_max_m <= 5000.0:
        raise InputError(f"snap_max_m: {snap_max_m!r}; expected a distance in (0, 5000] m")
    hm_kind = None
    if heightmap is not None:
        heightmap = Path(heightmap)
        if flat:
            raise InputError(f"{heightmap}: a heightmap and flat were both given; expected one of them")
        check_input_file(heightmap, "a heightmap (GeoTIFF or CSV grid)")
        hm_kind = {".csv": "csv", ".tif": "geotiff", ".tiff": "geotiff"}.get(heightmap.suffix.lower())
        if hm_kind is None:
            raise InputError(f"{heightmap}: heightmap suffix {heightmap.suffix!r}; expected .tif/.tiff "
                             "(GeoTIFF) or .csv (lat, lon, elevation_m)")
        with open(heightmap, "rb") as fh:
            magic = fh.read(4)
        if hm_kind == "geotiff" and magic not in (b"II*\x00", b"MM\x00*"):
            raise InputError(f"{heightmap}: not a TIFF file; expected a GeoTIFF in WGS84 lat/lon")
    max_grade_pct = check_override(max_grade_pct, "max_grade_pct")
    seed = check_seed(seed)
    from evtorque.pipeline.scenario.surface import DRY_PLAN, surface_option

    surface = DRY_PLAN if surface is None else surface_option(surface)
    inputs = [osm_path] + ([heightmap] if heightmap is not None else []) \
        + ([Path(surface.source)] if Path(surface.source).is_file() else [])
    check_output_dir(out_dir, "import", overwrite=overwrite, inputs=inputs)

    say("reading the OSM file")
    scan = scan_osm(osm_path)
    grid = {"csv": load_heightmap_csv, "geotiff": load_heightmap_geotiff}[hm_kind](heightmap) if hm_kind else None
    tagged = scan.tagged_road_nodes()
    if flat:
        source = "flat"
    elif hm_kind:
        source = f"heightmap-{hm_kind}"
    elif tagged:
        source = "osm-ele"
    else:
        raise InputError(f"{osm_path}: no elevation data: none of the {len(scan.road_nodes)} road nodes has "
                         "an ele tag; expected ele tags, a heightmap (GeoTIFF or CSV grid) or a flat import")
    labels = [waypoint_label(k, lat, lon) for k, (lat, lon) in enumerate(points)]
    cleaning = None
    if not flat:
        say(f"cleaning the elevation along the roads ({source}: "
            + (f"{tagged} of {len(scan.road_nodes)} road nodes tagged)" if source == "osm-ele" else "sampled every 10 m)"))
        cleaning = clean_elevation(scan, heightmap=grid,
                                   raw_ele=fill_elevation(scan) if source == "osm-ele" else None)
        levels = separate_levels(scan, cleaning.ele)
        netconvert_ele = {**cleaning.ele, **levels.ele}
    with tempfile.TemporaryDirectory(prefix="evtorque-osm-") as work_dir, \
            staged_output(out_dir, "import", overwrite=overwrite, inputs=inputs) as stage:
        work = Path(work_dir)
        (work / "osm.typ.xml").write_text(type_file_text())
        netconvert_osm = osm_path
        options = list(OSM_NETCONVERT_OPTIONS)
        if cleaning is not None:
            netconvert_osm = work / "with_ele.osm"
            write_with_elevation(scan, netconvert_ele, netconvert_osm, new_nodes=cleaning.new_nodes,
                                 way_refs=cleaning.way_refs, moved=levels.moved)
            options += ["--osm.elevation", "true"]
        say("netconvert: building the network")
        full = work / "full.net.xml"
        nc_s = _netconvert(["--osm-files", str(netconvert_osm), "-t", str(work / "osm.typ.xml"), *options,
                            "-o", str(full)], osm_path, "on the OSM file", full)
        import sumolib

        net = sumolib.net.readNet(str(full), withInternal=False, withPedestrianConnections=False)
        if not any(e.allows("passenger") for e in net.getEdges()):
            raise InputError(f"{osm_path}: no drivable roads left after netconvert; expected roads for cars")
        projection = NetProjection.from_net(full)
        say("snapping waypoints and stitching the lap")
        xy = [tuple(float(v) for v in projection.to_xy(lat, lon)) for lat, lon in points]
        plan = plan_lap(net, xy, labels, fastest=path == "fastest", snap_max_m=float(snap_max_m))
        net_path = stage / "net.net.xml"
        if plan.dropped_edges:
            say(f"netconvert: cutting {len(plan.dropped_edges)} edges outside the lap's connected part")
            keep = work / "keep.txt"
            keep.write_text("\n".join(sorted(plan.keep_edges)) + "\n")
            nc_s += _netconvert(["-s", str(full), "--keep-edges.input-file", str(keep),
                                 "--offset.disable-normalization", "true", "-o", str(net_path)],
                                osm_path, "cutting the network to the lap's connected part", net_path)
        else:
            shutil.copyfile(full, net_path)
        root = ET.parse(net_path).getroot()
        classes = _tag_road_classes(root)
        steepest = {}
        if cleaning is not None:
            say("the lanes on their roads' cleaned profiles")
            profiles = way_profiles(scan, netconvert_ele, projection, way_refs=cleaning.way_refs,
                                    new_nodes=cleaning.new_nodes, moved=levels.moved)
            network, steepest = apply_way_elevation(root, profiles, classes, projection)
            _report_repairs(cleaning.report, levels.report, network)
        z_lo, z_hi = network_z_range(root)
        signals = _shift_signals(root, seed)
        net_path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<!-- netconvert from '
                            f'{osm_path.name.replace("--", "- -")} (options: scenario.toml [import]), cut to the lap\'s connected '
                            'part; road_class params and signal offsets by evtorque scenario import -->\n'
                            + ET.tostring(root, encoding="unicode") + "\n", encoding="utf-8")

        first = net.getEdge(plan.edges[0]).getLength()
        depart = round(min(max(plan.snaps[0].pos_m, 1.0), max(first - 1.0, 0.5 * first)), 2)
        (stage / "ego.rou.xml").write_text(
            '<?xml version="1.0" encoding="UTF-8"?>\n<!-- the ego\'s closed lap (evtorque scenario import) -->\n'
            f'<routes>\n    <route id="ego_lap" edges="{" ".join(plan.edges)}"/>\n</routes>\n')
        (stage / "vtypes.add.xml").write_text(VTYPES_XML)
        provenance = {
            "osm_file": str(osm_path.resolve()), "osm_sha256": file_sha256(osm_path),
            "waypoints": [list(p) for p in points], "elevation_source": source,
            **({"heightmap": str(heightmap.resolve()), "heightmap_sha256": file_sha256(heightmap)} if heightmap else {}),
            "path": path, "snap_max_m": float(snap_max_m), "density": float(density), "seed": int(seed),
            "netconvert_options": options, "evtorque_version": evtorque_version(),
            **({"elevation_cleaning": cleaning.report["summary"]} if cleaning is not None else {}),
        }
        name = name or out_dir.resolve().name
        description = (f"imported from {osm_path.name}: closed lap through {len(points)} waypoints, "
                       f"{plan.length_m / 1000:.1f} km")
        max_duration = float(max(9000.0, round(plan.length_m / 3.0, -2)))  # lap at 3 m/s on average
        (stage / "scenario.toml").write_text(_scenario_toml(name, description, provenance, depart, density,
                                                            max_duration, flat, max_grade_pct, surface))
        say("checking the scenario (build)")
        try:
            scenario = load_scenario(stage)
            info = build_scenario(scenario).route_info()
        except InputError as exc:  # name the folder the user asked for, not the staging folder
            message = str(exc).replace(str(stage.resolve()), str(out_dir)).replace(str(stage), str(out_dir))
            raise InputError(message + _beyond_repair(message, steepest, classes, root, projection, max_grade_pct)) from None
        lap_m = sum(net.getEdge(e).getLength() for e in plan.edges[:-1])
        share = {c: 0.0 for c in ("urban", "suburban", "highway")}
        for e in plan.edges[:-1]:
            share[classes[e]] += net.getEdge(e).getLength() / lap_m
        summary = {
            "scenario": name, "directory": str(out_dir.resolve()), "osm_file": str(osm_path),
            "osm_sha256": provenance["osm_sha256"], "elevation_source": source,
            "waypoints": [{"lat": lat, "lon": lon, "edge": s.edge, "position_m": round(s.pos_m, 2),
                           "snap_distance_m": round(s.distance_m, 2)} for (lat, lon), s in zip(points, plan.snaps)],
            "network_edges": len(classes),
            "network_junctions": sum(1 for j in root.iter("junction") if j.get("type") != "internal"),
            "traffic_lights": signals, "edges_cut": len(plan.dropped_edges),
            "route_edges": len(plan.edges), "route_length_m": round(lap_m, 1),
            "signals_on_route": info["signals_on_route"] if info else None,
            "road_class_share": {c: round(v, 4) for c, v in share.items()},
            "elevation_min_m": min(info["profile_elevation_m"]) if info else 0.0,
            "elevation_max_m": max(info["profile_elevation_m"]) if info else 0.0,
            "network_elevation_min_m": z_lo, "network_elevation_max_m": z_hi,
            "max_abs_grade_pct": round(info["max_abs_grade_pct"], 3) if info else 0.0,
            "max_abs_grade_pct_by_class": info.get("max_abs_grade_pct_by_class"),
            "share_above_design_grade": info.get("share_above_design_grade"),
            "grade_limits_pct": info.get("grade_limits_pct"),
            "elevation_cleaning": cleaning.report if cleaning is not None else None,
            "density": float(density), "path": path,
            "netconvert_wall_s": round(nc_s, 3), "wall_s": round(time.perf_counter() - wall0, 3),
        }
        write_json(stage / "import.json", summary)
    return summary


def _pair(value, index: int) -> tuple:
    try:
        lat, lon = value
    except (TypeError, ValueError):
        raise InputError(f"waypoint {index + 1}: {value!r}; expected a (lat, lon) pair or 'LAT,LON'") from None
    return lat, lon
