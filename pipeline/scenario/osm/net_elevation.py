"""The cleaned elevation on the finished network: every lane follows its own road's profile.

netconvert gives the end of every lane at a junction the junction's own z (NBEdge::startShapeAt
in SUMO's netbuild: "make real intersections flat"), and a junction it joins from nodes a short
road apart (``--junctions.join``) the mean of their z (NBNodeCont::analyzeCluster averages the
positions, z included); the step to the road's own profile is smoothed within the lane only. On a
steep street the rise between two junctions then lies on the part of the lane between their
shapes: on tests/pipeline/data/osm/coast.osm a 24 % street with side streets 23 m apart got a
10.3 m lane at 88 %, and one with side streets 8 m apart (joined into one junction) 35 % lanes.

`apply_way_elevation` sets the z of every point of the lanes of normal edges (and of the edges'
own shapes) from the cleaned profile of the OSM way(s) they were built from (the lane's
``origId``, written by ``--output.original-names``) at the nearest point of the way in plan, and
the z of internal lanes (a junction's connections) linear along their length between the lanes
they join, so a junction slopes with its streets as real ones do. Lengths stay netconvert's.
"""

from __future__ import annotations

import re

import numpy as np

from evtorque.pipeline.scenario.grades import grade_limit_pct
from evtorque.pipeline.scenario.osm.source import OsmScan

SEGMENT_MIN_M = 0.5  # shorter lane segments are left out of the grades (as the lap's check does)
EXAMPLES_MAX = 20
_WAY_OF_EDGE = re.compile(r"^-?([0-9]+)")


def way_profiles(scan: OsmScan, ele: dict[str, float], projection, *, way_refs=None, new_nodes=None,
                 moved=None) -> dict[str, tuple[np.ndarray, np.ndarray, list[str]]]:
    """Each road's polyline in network x, y (array of shape (n, 2), m), cleaned z (shape (n,), m)
    and node ids.

    way_refs, new_nodes: the cleaning's refs with added points and their positions; moved: nodes
    moved for netconvert (`pipeline.scenario.osm.levels`), at their moved position.
    """
    way_refs, new_nodes, moved = way_refs or {}, new_nodes or {}, moved or {}
    out = {}
    for wid, refs in scan.roads:
        refs = [r for r in way_refs.get(wid, refs) if r in ele and (r in scan.nodes or r in new_nodes)]
        if len(refs) < 2:
            continue
        pos = np.array([moved.get(r) or new_nodes.get(r) or scan.nodes[r][:2] for r in refs], dtype=float)
        x, y = projection.to_xy(pos[:, 0], pos[:, 1])
        out[wid] = (np.column_stack([x, y]), np.array([ele[r] for r in refs], dtype=float), refs)
    return out


def _points(shape: str) -> np.ndarray:
    """Points of a shape "x,y,z x,y,z ..." as an array of shape (n, 3) (z 0 where missing)."""
    flat = np.array(shape.replace(",", " ").split(), dtype=float)
    if len(flat) == 3 * len(shape.split()):
        return flat.reshape(-1, 3)
    pts = [[float(v) for v in p.split(",")] for p in shape.split()]
    return np.array([p + [0.0] * (3 - len(p)) for p in pts], dtype=float)


def _shape_text(pts: np.ndarray) -> str:
    return ("%.2f,%.2f,%.2f " * len(pts) % tuple(pts.ravel())).rstrip()


def _on_ways(xy: np.ndarray, segments) -> np.ndarray:
    """z of the nearest point of the ways' segments (a, b, za, zb) to each point of xy."""
    a, b, za, zb = segments
    ab = b - a
    t = np.einsum("mkj,kj->mk", xy[:, None, :] - a[None], ab) / np.maximum(np.einsum("kj,kj->k", ab, ab), 1e-12)
    t = np.clip(t, 0.0, 1.0)
    near = a[None] + t[..., None] * ab[None]
    k = np.argmin(np.einsum("mkj,mkj->mk", xy[:, None, :] - near, xy[:, None, :] - near), axis=1)
    rows = np.arange(len(xy))
    return za[k] + t[rows, k] * (zb[k] - za[k])


def _max_grade(pts: np.ndarray) -> tuple[float, int]:
    """Largest |grade| (%) over segments of at least SEGMENT_MIN_M, and its segment."""
    d = np.hypot(*np.diff(pts[:, :2], axis=0).T)
    ok = d >= SEGMENT_MIN_M
    if not ok.any():
        return 0.0, 0
    g = np.where(ok, 100.0 * np.abs(np.diff(pts[:, 2])) / np.where(ok, d, 1.0), 0.0)
    k = int(np.argmax(g))
    return float(g[k]), k


def _max_grades(shapes: list[np.ndarray]) -> np.ndarray:
    """`_max_grade` of many shapes at once: array of shape (len(shapes),), %."""
    if not shapes:
        return np.zeros(0)
    pts = np.concatenate(shapes)
    n = np.array([len(p) for p in shapes])
    starts = np.cumsum(n) - n
    d = np.hypot(*np.diff(pts[:, :2], axis=0).T)
    ok = d >= SEGMENT_MIN_M
    ok[(starts + n - 1)[:-1]] = False  # no segment from one shape to the next
    g = np.append(np.where(ok, 100.0 * np.abs(np.diff(pts[:, 2])) / np.where(ok, d, 1.0), 0.0), 0.0)
    return np.maximum.reduceat(g, starts)


def lane_place(projection, pts: np.ndarray) -> dict:
    """lat, lon of the steepest segment of a lane shape."""
    return _place(projection, pts, _max_grade(pts)[1])


def apply_way_elevation(root, profiles: dict, classes: dict[str, str], projection) -> tuple[dict, dict]:
    """Set the z of the lanes of a parsed .net.xml from the roads' profiles.

    Parameters
    ----------
    root : the network's root element (changed in place)
    profiles : `way_profiles`
    classes : edge id -> road class (for the grade limits of the report)
    projection : `pipeline.scenario.osm.geo.NetProjection` of the network

    Returns
    -------
    (report, steepest): the report (JSON), and per edge id its steepest lane after (grade_pct,
    ways, shape: for `lane_place`).
    """
    shapes: dict[str, np.ndarray] = {}
    old, new, owner = [], [], []  # lane shapes before and after, (edge, lane, ways) of each
    for edge in root.iter("edge"):
        if edge.get("function"):
            continue
        ways = _ways_of(edge, profiles)
        if not ways:
            continue
        segments = _segments(edge, ways, profiles)
        lanes = edge.findall("lane")
        parts = [_points(lane.get("shape")) for lane in lanes]
        if edge.get("shape"):
            parts.append(_points(edge.get("shape")))
        z = np.split(_on_ways(np.concatenate([p[:, :2] for p in parts]), segments),
                     np.cumsum([len(p) for p in parts])[:-1])
        for k, (pts, z_new) in enumerate(zip(parts, z)):
            if k < len(lanes):
                old.append(pts.copy())
                owner.append((edge, lanes[k], ways))
            pts[:, 2] = z_new
            if k < len(lanes):
                new.append(pts)
                lanes[k].set("shape", _shape_text(pts))
                shapes[lanes[k].get("id")] = pts
            else:
                edge.set("shape", _shape_text(pts))
    before, after = _max_grades(old), _max_grades(new)
    limit = np.array([grade_limit_pct(classes.get(e.get("id"), "urban")) for e, _, _ in owner])
    change = np.array([float(np.abs(b[:, 2] - a[:, 2]).max()) for a, b in zip(old, new)])
    steepest: dict[str, dict] = {}
    for k, (edge, _, ways) in enumerate(owner):
        if after[k] >= steepest.get(edge.get("id"), {}).get("grade_pct", -1.0):
            steepest[edge.get("id")] = {"grade_pct": float(after[k]), "ways": ways, "shape": new[k]}

    def lane(k: int, key: str, grade: float, pts: np.ndarray) -> dict:
        edge, _, ways = owner[k]
        return {key: round(float(grade), 2), "edge": edge.get("id"), "ways": ways,
                "road_class": classes.get(edge.get("id"), "urban"), **lane_place(projection, pts)}

    repairs = [{**lane(k, "grade_pct_before", before[k], old[k]), "lane": owner[k][1].get("id"),
                "grade_pct_after": round(float(after[k]), 2), "lane_length_m": float(owner[k][1].get("length", 0.0)),
                "cause": _cause(owner[k][0])} for k in np.flatnonzero(before > limit)[:EXAMPLES_MAX]]
    internal = _internal_lanes(root, shapes)
    return ({
        "rule": ("lanes take the z of their OSM way's cleaned profile at the nearest point (netconvert "
                 "ends them at their junction's z, a joined junction's the mean of its nodes); a junction's "
                 "connections are straight between the lanes they join"),
        "lanes": len(owner), "lanes_changed_over_0_1m": int((change > 0.1).sum()),
        "max_change_m": round(float(change.max(initial=0.0)), 2),
        "lanes_over_limit_before": int((before > limit).sum()), "lanes_over_limit": int((after > limit).sum()),
        "steepest_lane_before": lane(int(np.argmax(before)), "grade_pct", before.max(), old[int(np.argmax(before))])
        if len(owner) else None,
        "steepest_lane": lane(int(np.argmax(after)), "grade_pct", after.max(), new[int(np.argmax(after))])
        if len(owner) else None,
        "internal_lanes": internal["lanes"],
        "steepest_internal_lane_before_pct": round(internal["before"], 2),
        "steepest_internal_lane_pct": round(internal["after"], 2),
        "repairs": repairs,
    }, steepest)


def _segments(edge, ways: list[str], profiles: dict) -> tuple[np.ndarray, ...]:
    """(a, b, za, zb) of the road segments an edge was built from: of one way, the part between
    the edge's end nodes (a segment more each side), so a way that comes back near itself (a
    hairpin's other leg, a loop over itself) is not taken for it; else the whole ways."""
    ends = {n for j in (edge.get("from"), edge.get("to"))
            for n in (j.split("_")[1:] if j and j.startswith("cluster_") else [j])}
    parts = []
    for w in ways:
        xy, z, refs = profiles[w]
        at = [k for k, r in enumerate(refs) if r in ends]
        lo, hi = 0, len(refs) - 1
        if len(ways) == 1 and len(at) >= 2 and len(set(refs)) == len(refs):
            lo, hi = max(min(at) - 1, 0), min(max(at) + 1, len(refs) - 1)
        parts.append((xy[lo:hi], xy[lo + 1:hi + 1], z[lo:hi], z[lo + 1:hi + 1]))
    return tuple(np.concatenate(p) for p in zip(*parts))


def _ways_of(edge, profiles: dict) -> list[str]:
    lane = edge.find("lane")
    orig = lane.find("param[@key='origId']") if lane is not None else None
    ways = [w for w in (orig.get("value", "").split() if orig is not None else []) if w in profiles]
    if not ways:
        match = _WAY_OF_EDGE.match(edge.get("id", ""))
        ways = [match.group(1)] if match and match.group(1) in profiles else []
    return ways


def _place(projection, pts: np.ndarray, k: int) -> dict:
    k = min(k, len(pts) - 2) if len(pts) > 1 else 0
    x, y = pts[k:k + 2, :2].mean(axis=0)
    lat, lon = projection.to_latlon(x, y)
    return {"lat": round(float(lat), 6), "lon": round(float(lon), 6)}


def _cause(edge) -> str:
    """Why netconvert's lane was steep: the junction z it was given at its ends."""
    joined = [j for j in (edge.get("from"), edge.get("to")) if j and j.startswith("cluster_")]
    if joined:
        return (f"junction {joined[0]} joined by netconvert from nodes "
                f"{', '.join(joined[0].split('_')[1:])} at their mean z")
    return "netconvert made the junctions at its ends flat at their nodes' z"


def _internal_lanes(root, shapes: dict[str, np.ndarray]) -> dict:
    """z of internal lanes: linear in distance between the lane a connection leaves and the one it
    enters (through both parts of a connection split at an internal junction)."""
    internal = {lane.get("id"): lane for edge in root.iter("edge") if edge.get("function") == "internal"
                for lane in edge.findall("lane")}
    onward, chains = {}, []
    for con in root.iter("connection"):
        if con.get("from", "").startswith(":"):
            onward[f"{con.get('from')}_{con.get('fromLane')}"] = con.get("via")
        elif con.get("via"):
            chains.append((f"{con.get('from')}_{con.get('fromLane')}", [con.get("via")],
                           f"{con.get('to')}_{con.get('toLane')}"))
    parts, z0, z1, chain_of = [], [], [], []
    for src, chain, dst in chains:
        while onward.get(chain[-1]) in internal and len(chain) < 8:
            chain.append(onward[chain[-1]])
        if src in shapes and dst in shapes and all(c in internal for c in chain):
            chain_of += [len(z0)] * len(chain)
            parts += [(c, _points(internal[c].get("shape"))) for c in chain]
            z0.append(shapes[src][-1, 2])
            z1.append(shapes[dst][0, 2])
    if not parts:
        return {"lanes": 0, "before": 0.0, "after": 0.0}
    before = float(_max_grades([p for _, p in parts]).max())
    pts = np.concatenate([p for _, p in parts])
    n = np.array([len(p) for _, p in parts])
    c = np.repeat(np.asarray(chain_of), n)  # chain of each point
    step = np.concatenate([[0.0], np.hypot(*np.diff(pts[:, :2], axis=0).T)])
    step[np.concatenate([[True], c[1:] != c[:-1]])] = 0.0  # each chain from 0
    s = np.cumsum(step)
    first = np.flatnonzero(np.concatenate([[True], c[1:] != c[:-1]]))
    s -= np.repeat(s[first], np.diff(np.append(first, len(s))))
    total = np.zeros(len(z0))
    np.maximum.at(total, c, s)
    z0, z1 = np.asarray(z0), np.asarray(z1)
    pts[:, 2] = z0[c] + (z1[c] - z0[c]) * np.where(total[c] > 0, s / np.where(total[c] > 0, total[c], 1.0), 0.0)
    out = np.split(pts, np.cumsum(n)[:-1])
    for (lane_id, _), p in zip(parts, out):
        internal[lane_id].set("shape", _shape_text(p))
    return {"lanes": len(parts), "before": before, "after": float(_max_grades(out).max())}
