"""Adapter to built SUMO networks (sumolib): stitch the ego's closed route, describe it.

Only the build step imports sumolib; the simulation worker reads the JSON this module writes.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections import deque
from pathlib import Path

import numpy as np

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.limits import ROAD_CLASSES, check_posted_speed
from evtorque.pipeline.scenario.grades import check_lap_grades
from evtorque.vehicle.constants import KMH_PER_MPS

PASSENGER = "passenger"


def _read_net(net_path: Path):
    import sumolib

    return sumolib.net.readNet(str(net_path), withInternal=False, withPedestrianConnections=False)


def _route_from_file(path: Path) -> list[str]:
    root = ET.parse(path).getroot()
    node = root.find(".//route")
    if node is None or not node.get("edges"):
        raise InputError(f"{path}: no <route edges=...> element; expected the ego's route")
    return node.get("edges").split()


def read_net(net_path: Path):
    """The built network as a sumolib object (read once per build)."""
    return _read_net(net_path)


def stitch_route(scenario, net) -> list[str]:
    """The ego's closed route on the built network: first edge == last edge, all connected."""
    where = scenario.directory / "scenario.toml"
    if "route" in scenario.sources:
        edges = _route_from_file(scenario.sources["route"])
        for eid in edges:
            if not net.hasEdge(eid):
                raise InputError(f"{scenario.sources['route']}: edge {eid!r} not in the network")
        via, where = edges, scenario.sources["route"]
    else:
        via = [str(v) for v in scenario.config["route"]["via"]]
    if via[0] != via[-1]:
        raise InputError(f"{where}: route does not close: it starts on {via[0]!r} and ends on "
                         f"{via[-1]!r}; expected the same first and last edge")
    present = []
    for eid in via:
        if net.hasEdge(eid):
            present.append(eid)
        elif not any(e.getID().startswith(eid + "-") or e.getID().startswith(eid + ".")
                     for e in net.getEdges()):
            raise InputError(f"{where}: route edge {eid!r} is not in the built network")
    route = [present[0]]
    for a, b in zip(present, present[1:]):
        if a == b and len(route) > 1:
            continue
        path, _ = net.getShortestPath(net.getEdge(a), net.getEdge(b), vClass=PASSENGER)
        if path is None:
            raise InputError(f"{where}: no drivable path from route edge {a!r} to {b!r}")
        route += [e.getID() for e in path[1:]]
    if route[0] != route[-1] or len(route) < 2:
        raise InputError(f"{where}: route does not close; expected the same first and last edge")
    _check_reachable(net, route[0], where)
    return route


def _check_reachable(net, start: str, where) -> None:
    seen = {start}
    queue = deque([net.getEdge(start)])
    while queue:
        edge = queue.popleft()
        for nxt in edge.getOutgoing():
            if nxt.getID() not in seen and nxt.allows(PASSENGER):
                seen.add(nxt.getID())
                queue.append(nxt)
    missing = [e.getID() for e in net.getEdges() if e.allows(PASSENGER) and e.getID() not in seen]
    if missing:
        raise InputError(f"{where}: {len(missing)} edges cannot be reached from the route start "
                         f"(first: {missing[0]!r}); expected a connected network")


def _road_class(edge, where) -> str:
    """The edge's road_class param (one of `pipeline.limits.ROAD_CLASSES`, else InputError naming
    `where` and the edge), or the class of its posted speed where it has none."""
    cls = edge.getParam("road_class")
    if cls in ROAD_CLASSES:
        return cls
    if cls is not None:
        raise InputError(f"{where}: edge {edge.getID()!r} has road_class {cls!r}; expected one of "
                         f"{', '.join(ROAD_CLASSES)}")
    speed_kmh = edge.getSpeed() * KMH_PER_MPS
    return "urban" if speed_kmh <= 55 else "suburban" if speed_kmh <= 105 else "highway"


def _network_source(scenario) -> Path:
    """The file the network's edges come from (for messages)."""
    return scenario.sources.get("edges") or scenario.sources.get("net") or scenario.directory / "scenario.toml"


def check_roads(scenario, net) -> None:
    """Every edge cars drive has a known road class and a posted speed its class has
    (`pipeline.limits.POSTED_SPEED_KMH`); else InputError naming the source file and the edge."""
    where = _network_source(scenario)
    for edge in net.getEdges():
        if edge.allows(PASSENGER):
            check_posted_speed(edge.getSpeed() * KMH_PER_MPS, _road_class(edge, where),
                               f"{where}: edge {edge.getID()!r}")


def route_info_from_net(scenario, net, route: list[str]) -> dict:
    """Everything the simulation worker needs about the route, as plain JSON data.

    Per route index: edge id, length, lanes, speed limit, road class, the side edges that feed
    into it (entries) and the edges that leave it other than the route (exits); plus the route's
    elevation profile over distance along the rightmost lanes.
    """
    check_roads(scenario, net)
    source = _network_source(scenario)
    edges = [net.getEdge(e) for e in route]
    info_edges = []
    for k, edge in enumerate(edges):
        prev = edges[k - 1].getID() if k > 0 else None
        nxt = edges[k + 1].getID() if k + 1 < len(edges) else None
        entries = sorted(e.getID() for e in edge.getIncoming()
                         if e.getID() != prev and e.allows(PASSENGER) and e.getID() not in route[k:k + 2])
        exits = sorted(e.getID() for e in edge.getOutgoing()
                       if e.getID() != nxt and e.allows(PASSENGER) and e.getID() not in route)
        # an on-ramp: a ramp of ours, or an OSM motorway link that leads onto a motorway
        nxt_edge = edges[k + 1] if k + 1 < len(edges) else None
        on_ramp = "ramp_on" in edge.getID() or (
            edge.getType().endswith("motorway_link") and nxt_edge is not None
            and nxt_edge.getType().endswith("motorway"))
        info_edges.append({
            "id": edge.getID(), "length_m": edge.getLength(), "lanes": edge.getLaneNumber(),
            "speed_mps": edge.getSpeed(), "road_class": _road_class(edge, source),
            "entries": entries, "exits": exits, "on_ramp": bool(on_ramp),
        })
    first = edges[0]
    if not scenario.depart_pos_m < first.getLength():
        raise InputError(f"{scenario.directory / 'scenario.toml'} [route]: depart_pos_m = {scenario.depart_pos_m:g}; "
                         f"expected a position on the first route edge {first.getID()!r} "
                         f"(0 to {first.getLength():.1f} m)")
    # distance along the edges (the route's positions), and driven: also across each junction, on
    # the straight line between the lanes (a junction that slopes with its streets, as in an OSM
    # import, rises there: pipeline.scenario.osm.net_elevation)
    dist, driven, z, xy, owner = [], [], [], [], []
    offset = across = 0.0
    for k, edge in enumerate(edges):
        shape = np.asarray(edge.getLane(0).getShape3D(), dtype=float)
        if shape.shape[1] < 3:
            shape = np.column_stack([shape, np.zeros(len(shape))])
        if xy:
            across += float(np.hypot(*(shape[0, :2] - np.asarray(xy[-1]))))
        seg = np.hypot(np.diff(shape[:, 0]), np.diff(shape[:, 1]))
        local = np.concatenate([[0.0], np.cumsum(seg)])
        scale = edge.getLength() / local[-1] if local[-1] > 0 else 1.0
        dist.extend(offset + local * scale)
        driven.extend(offset + across + local * scale)
        z.extend(shape[:, 2])
        xy.extend(shape[:, :2].tolist())
        owner.extend([k] * len(shape))
        offset += edge.getLength()
    dist_arr, driven_arr, z_arr = np.asarray(dist), np.asarray(driven), np.asarray(z)
    where = scenario.directory / "scenario.toml"
    if np.ptp(z_arr) < 0.5 and not scenario.config.get("network", {}).get("flat", False):
        raise InputError(f"{where}: the route has no elevation (z range {np.ptp(z_arr):.2f} m); "
                         "expected z on nodes and shape points")
    keep = np.concatenate([[True], np.diff(dist_arr) > 0.5])
    drive = np.concatenate([[True], np.diff(driven_arr) > 0.5])  # the grades: on the driven distance
    kept_owner = np.asarray(owner)[drive][1:]  # a segment belongs to the edge of its end point
    kept_xy = np.asarray(xy)[drive][1:]
    to_latlon = _latlon_of(net)

    def place(k: int) -> str:
        edge = info_edges[kept_owner[k]]
        x, y = kept_xy[k]
        geo = ""
        if to_latlon is not None:
            lat, lon = to_latlon(x, y)
            geo = f", lat {float(lat):.6f}, lon {float(lon):.6f}"
        return (f"edge {edge['id']!r} ({edge['road_class']}, {dist_arr[drive][k + 1] / 1000:.3f} km into "
                f"the lap, x {x:.1f}, y {y:.1f}{geo})")

    grades = check_lap_grades(driven_arr[drive], z_arr[drive], [info_edges[k]["road_class"] for k in kept_owner],
                              where=where, place=place,
                              override_pct=scenario.config.get("network", {}).get("max_grade_pct"))
    grade = _grade_pct(driven_arr[drive], z_arr[drive])
    tls_nodes = [e.getToNode().getID() for e in edges[:-1] if e.getToNode().getType().startswith("traffic_light")]
    return {
        "edges": info_edges,
        "length_m": float(sum(e["length_m"] for e in info_edges[:-1])),
        "profile_distance_m": [round(v, 2) for v in dist_arr[keep]],
        "profile_elevation_m": [round(v, 3) for v in z_arr[keep]],
        "max_abs_grade_pct": float(np.max(np.abs(grade))) if grade.size else 0.0,
        **grades,
        "signals_on_route": len(set(tls_nodes)),
    }


def _latlon_of(net):
    """(x, y) -> (lat, lon) of a network built with a UTM projection (an OSM import), else None."""
    from evtorque.pipeline.scenario.osm.geo import NetProjection

    location = getattr(net, "_location", None) or {}
    if "+proj=utm" not in str(location.get("projParameter", "")) or "netOffset" not in location:
        return None
    try:
        projection = NetProjection.from_location(location, "net")
    except (InputError, ValueError):
        return None
    return projection.to_latlon


def _grade_pct(distance_m: np.ndarray, elevation_m: np.ndarray) -> np.ndarray:
    return 100.0 * np.diff(elevation_m) / np.diff(distance_m)
