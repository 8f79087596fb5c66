"""Nodes of an OSM extract that netconvert would merge across levels, kept apart.

netconvert's OSM reader merges nodes at the very same lat/lon into one before it builds a road
(SUMO's NIImporter_OpenStreetMap: its NodesHandler keeps the first node of a position and maps
every later one onto it, comparing lat and lon only, `CompareNodes`), whatever their ways, layers
or elevations; the ``ele`` tag read last gives the merged node its elevation. Where a bridge and
the street under it, or a tunnel and the street over it, each have a node at one position (the
mapper drew one way over the other without a shared node), the merge makes a junction between
the two levels and gives one of the roads a spike of the height between them (measured on
tests/pipeline/data/osm/coast.osm: the street under the viaduct took the deck's 24.9 m instead
of its 13.7 m, 58 % on its edge). Nodes merged on one level only get one elevation.

`separate_levels` finds every position held by several road nodes, or by a road node and other
nodes, after the cleaning: road nodes on different levels (their ways' levels, from ``layer`` or
``bridge``/``tunnel``, are disjoint, or the cleaned elevations differ by more than
`LEVEL_GAP_M`) are moved `NUDGE_M` along their own way in the copy netconvert reads, so they stay
apart (netconvert joins no junctions that no road connects: measured, two crossing roads with
junctions 0.4 m apart in plan stay two junctions); on one level the merged node gets their mean.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from evtorque.pipeline.scenario.osm.source import OsmScan

LEVEL_GAP_M = 2.5  # nodes at one position this far apart in height are on different levels
NUDGE_M = 0.25  # netconvert's positions are equal within POSITION_EPS = 0.1 m: move well beyond it
M_PER_DEG = 111_195.0  # mean metres per degree of latitude


def way_level(tags: dict) -> int:
    """The OSM level of a way: its ``layer``, else 1 for a bridge, -1 for a tunnel, else 0."""
    try:
        return int(round(float(tags["layer"])))
    except (KeyError, ValueError):
        pass
    if tags.get("bridge") not in (None, "no"):
        return 1
    if tags.get("tunnel") not in (None, "no"):
        return -1
    return 0


@dataclass
class LevelRepair:
    moved: dict[str, tuple[float, float]] = field(default_factory=dict)  # node id -> (lat, lon) for netconvert
    ele: dict[str, float] = field(default_factory=dict)  # node id -> elevation (m) for netconvert
    report: dict = field(default_factory=dict)


def separate_levels(scan: OsmScan, ele: dict[str, float]) -> LevelRepair:
    """Keep nodes at one position on different levels apart; one elevation for those on one level.

    Parameters
    ----------
    scan : the OSM extract
    ele : cleaned elevation (m) of every road node (`clean_elevation`)
    """
    levels: dict[str, set[int]] = {}
    next_on_way: dict[str, str] = {}  # a road node -> a neighbour along one of its ways
    for wid, refs in scan.roads:
        refs = [r for r in refs if r in scan.nodes]
        level = way_level(scan.way_tags.get(wid, {}))
        for k, r in enumerate(refs):
            levels.setdefault(r, set()).add(level)
            if len(refs) > 1:
                next_on_way.setdefault(r, refs[k + 1] if k + 1 < len(refs) else refs[k - 1])
    at: dict[tuple[float, float], list[str]] = {}
    for nid in levels:
        at.setdefault(scan.nodes[nid][:2], []).append(nid)
    shared = {pos for pos, ids in at.items() if len(ids) > 1}
    others: dict[tuple[float, float], list[str]] = {}
    for nid, (lat, lon, _) in scan.nodes.items():
        if nid not in levels and (lat, lon) in at:
            others.setdefault((lat, lon), []).append(nid)
    repair = LevelRepair()
    apart, merged = [], []
    order = {nid: k for k, nid in enumerate(scan.nodes)}  # file order: netconvert keeps the first
    for pos in sorted(shared | set(others), key=lambda p: min(order[i] for i in at[p])):
        groups: list[list[str]] = []
        for nid in sorted(at[pos], key=order.get):
            home = next((g for g in groups if all(_same_level(nid, m, levels, ele) for m in g)), None)
            if home is None:
                groups.append([nid])
            else:
                home.append(nid)
        for g in groups:
            z = sum(ele[m] for m in g) / len(g)
            for m in g:
                if abs(ele[m] - z) > 0.005:
                    repair.ele[m] = round(z, 2)
            if len(g) > 1:
                merged.append({"nodes": g, "lat": round(pos[0], 7), "lon": round(pos[1], 7),
                               "elevation_m": round(z, 2), "max_change_m": round(max(abs(ele[m] - z) for m in g), 2)})
        for nid in others.get(pos, []):  # non-road nodes merge with the first level: its elevation
            repair.ele[nid] = round(sum(ele[m] for m in groups[0]) / len(groups[0]), 2)
        for k, g in enumerate(groups[1:], start=1):
            for m in g:
                repair.moved[m] = _nudged(scan, m, next_on_way.get(m), k * NUDGE_M)
        if len(groups) > 1:
            apart.append({
                "nodes": [g[0] for g in groups], "ways": [_ways_of(scan, g[0]) for g in groups],
                "lat": round(pos[0], 7), "lon": round(pos[1], 7),
                "elevation_m": [round(ele[g[0]], 2) for g in groups],
                "levels": [sorted(levels[g[0]]) for g in groups], "moved_m": NUDGE_M,
            })
    repair.report = {
        "kept_apart": len(apart), "kept_apart_examples": apart[:20],
        "merged_one_level": len(merged), "merged_one_level_examples": merged[:5],
        "rule": (f"road nodes at one lat/lon on different levels (layer, bridge/tunnel, or more than "
                 f"{LEVEL_GAP_M:g} m apart in height) moved {NUDGE_M:g} m along their way for netconvert, "
                 "which merges nodes at one position (the last ele read wins); on one level: their mean"),
    }
    return repair


def _same_level(a: str, b: str, levels: dict[str, set[int]], ele: dict[str, float]) -> bool:
    return bool(levels[a] & levels[b]) and abs(ele[a] - ele[b]) <= LEVEL_GAP_M


def _ways_of(scan: OsmScan, nid: str) -> list[str]:
    return [wid for wid, refs in scan.roads if nid in refs]


def _nudged(scan: OsmScan, nid: str, toward: str | None, dist_m: float) -> tuple[float, float]:
    """(lat, lon) of `nid` moved `dist_m` towards its neighbour along its way (north without one)."""
    lat, lon = scan.nodes[nid][:2]
    kx = M_PER_DEG * math.cos(math.radians(lat))
    dx, dy = 0.0, 1.0
    if toward is not None:
        lat1, lon1 = scan.nodes[toward][:2]
        ex, ey = (lon1 - lon) * kx, (lat1 - lat) * M_PER_DEG
        norm = math.hypot(ex, ey)
        if norm > 0.0:
            dx, dy = ex / norm, ey / norm
        dist_m = min(dist_m, 0.5 * norm) if norm > 0.0 else dist_m
    return lat + dy * dist_m / M_PER_DEG, lon + dx * dist_m / kx
