"""OpenStreetMap input: which roads are drivable, what they default to, and their `ele` tags.

`scan_osm` reads an .osm or .osm.gz file as a stream and checks it is OSM with drivable roads;
`ROAD_TYPES` is the table of drivable highway types netconvert is given (as a type file), with
the default speed limit, lanes and priority of each and the road class the ego's trace reports;
`fill_elevation` completes the `ele` tags of road nodes (linear along the roads between tagged
nodes) and writes the copy of the OSM file netconvert reads with ``--osm.elevation``.
"""

from __future__ import annotations

import gzip
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from evtorque.pipeline.errors import InputError
from evtorque.vehicle.constants import KMH_PER_MPS


@dataclass(frozen=True)
class RoadType:
    speed_kmh: float  # default where the way has no maxspeed tag
    lanes: int  # default lanes per direction where the way has no lanes tag
    priority: int
    oneway: bool = False


# Drivable OSM highway types. Defaults where a way has no maxspeed tag: SUMO's own OSM type map
# (sumo/data/typemap/osmNetconvert.typ.xml, SUMO 1.28), which follows the German general limits
# (StVO §3(3): 50 km/h in built-up areas, 100 km/h outside), except the motorway: 130 km/h, the
# German recommended speed (Autobahn-Richtgeschwindigkeits-Verordnung 1978), not SUMO's 142 km/h.
# Lanes and priorities are SUMO's, except primary 1 lane per direction (SUMO: 2), as most primary
# roads without a lanes tag are two-lane roads. service, track and the rest are left out: the ego
# and the background traffic drive through streets, not parking aisles or farm tracks.
ROAD_TYPES: dict[str, RoadType] = {
    "motorway": RoadType(130.0, 2, 14, oneway=True),
    "trunk": RoadType(100.0, 2, 13),
    "primary": RoadType(100.0, 1, 12),
    "secondary": RoadType(100.0, 1, 11),
    "tertiary": RoadType(80.0, 1, 10),
    "motorway_link": RoadType(80.0, 1, 9, oneway=True),
    "trunk_link": RoadType(80.0, 1, 8),
    "primary_link": RoadType(80.0, 1, 7),
    "secondary_link": RoadType(80.0, 1, 6),
    "tertiary_link": RoadType(80.0, 1, 5),
    "unclassified": RoadType(50.0, 1, 4),
    "residential": RoadType(50.0, 1, 3),
    "living_street": RoadType(10.0, 1, 2),
}
# netconvert's speed for maxspeed=none: above a compact BEV's top speed (Nissan Leaf 2011:
# 144 km/h), so the ego reaches its top speed where the motorway is unrestricted
SPEED_LIMIT_NONE_MPS = 41.67
_WAY_KEYS = ("highway", "maxspeed", "tunnel", "bridge", "layer")  # what the elevation cleaning reads
_DISALLOW = ("pedestrian bicycle rail rail_urban rail_electric rail_fast tram drone aircraft scooter "
             "container wheelchair subway cable_car ship")


def road_class(edge_type: str, speed_mps: float) -> str:
    """urban / suburban / highway of an imported edge from its OSM type and speed limit.

    Motorways and their ramps are highway; trunk roads are highway at 90 km/h or more; any other
    road is urban up to 55 km/h, highway above 105 km/h and suburban between (the thresholds of
    `pipeline.sumo.net`'s fallback).
    """
    osm = next((part.split(".", 1)[1] for part in edge_type.split("|") if part.startswith("highway.")), "")
    speed_kmh = speed_mps * KMH_PER_MPS
    if osm in ("motorway", "motorway_link") or (osm in ("trunk", "trunk_link") and speed_kmh >= 89.5):
        return "highway"
    return "urban" if speed_kmh <= 55.0 else "suburban" if speed_kmh <= 105.0 else "highway"


def type_file_text() -> str:
    """netconvert type file (-t) of `ROAD_TYPES`: highway types not listed are not imported."""
    lines = ["<types>"]
    for name, t in ROAD_TYPES.items():
        lines.append(f'    <type id="highway.{name}" numLanes="{t.lanes}" speed="{t.speed_kmh / KMH_PER_MPS:.2f}" '
                     f'priority="{t.priority}" oneway="{str(t.oneway).lower()}" disallow="{_DISALLOW}"/>')
    lines.append("</types>")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------------------------
@dataclass
class OsmScan:
    path: Path
    nodes: dict[str, tuple[float, float, float | None]] = field(default_factory=dict)  # lat, lon, ele
    roads: list[tuple[str, list[str]]] = field(default_factory=list)  # (way id, node refs)
    way_tags: dict[str, dict[str, str]] = field(default_factory=dict)  # road way id -> the tags below
    ways_total: int = 0

    @property
    def road_nodes(self) -> set[str]:
        return {ref for _, refs in self.roads for ref in refs if ref in self.nodes}

    def tagged_road_nodes(self) -> int:
        return sum(1 for ref in self.road_nodes if self.nodes[ref][2] is not None)


def _parse_ele(text: str | None) -> float | None:
    if text is None:
        return None
    text = text.strip().lower().removesuffix("m").strip()
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) and -500.0 <= value <= 9000.0 else None


def open_osm(path: Path):
    with open(path, "rb") as fh:
        magic = fh.read(2)
    return gzip.open(path, "rb") if magic == b"\x1f\x8b" else open(path, "rb")


def scan_osm(path: str | Path) -> OsmScan:
    """Nodes (position, ele) and drivable ways of an OSM file; InputError if it is not OSM or
    holds no drivable road."""
    path = Path(path)
    scan = OsmScan(path)
    root_tag = None
    try:
        with open_osm(path) as fh:
            for event, elem in ET.iterparse(fh, events=("start", "end")):
                if event == "start":
                    if root_tag is None:
                        root_tag = elem.tag
                        if root_tag != "osm":
                            raise InputError(f"{path}: root element <{root_tag}>; expected an OpenStreetMap "
                                             "file (<osm>)")
                    continue
                if elem.tag == "node":
                    try:
                        lat, lon = float(elem.get("lat")), float(elem.get("lon"))
                    except (TypeError, ValueError):
                        raise InputError(f"{path}: node {elem.get('id')} has lat={elem.get('lat')!r}, "
                                         f"lon={elem.get('lon')!r}; expected numbers") from None
                    ele = next((_parse_ele(t.get("v")) for t in elem.iter("tag") if t.get("k") == "ele"), None)
                    scan.nodes[elem.get("id")] = (lat, lon, ele)
                    elem.clear()
                elif elem.tag == "way":
                    scan.ways_total += 1
                    tags = {t.get("k"): t.get("v") for t in elem.iter("tag")}
                    if tags.get("highway") in ROAD_TYPES and tags.get("area") != "yes":
                        scan.roads.append((elem.get("id"), [nd.get("ref") for nd in elem.iter("nd")]))
                        scan.way_tags[elem.get("id")] = {k: v for k, v in tags.items() if k in _WAY_KEYS}
                    elem.clear()
                elif elem.tag == "relation":
                    elem.clear()
    except ET.ParseError as exc:
        raise InputError(f"{path}: not an OpenStreetMap XML file ({exc}); expected .osm or .osm.gz") from None
    except (OSError, EOFError) as exc:
        raise InputError(f"{path}: cannot read ({exc}); expected an .osm or .osm.gz file") from None
    if not scan.roads or not scan.road_nodes:
        raise InputError(f"{path}: no drivable roads ({scan.ways_total} ways, none with highway="
                         f"{'|'.join(list(ROAD_TYPES)[:4])}|...); expected roads for cars")
    return scan


# --------------------------------------------------------------------------------------------
def _distances_m(scan: OsmScan, refs: list[str]) -> list[float]:
    out, total = [0.0], 0.0
    for a, b in zip(refs, refs[1:]):
        (lat0, lon0, _), (lat1, lon1, _) = scan.nodes[a], scan.nodes[b]
        dy = (lat1 - lat0) * 111_195.0  # mean metres per degree of latitude
        dx = (lon1 - lon0) * 111_195.0 * math.cos(math.radians(0.5 * (lat0 + lat1)))
        total += math.hypot(dx, dy)
        out.append(total)
    return out


def fill_elevation(scan: OsmScan) -> dict[str, float]:
    """Elevation (m) of every road node: its own ele tag, else linear along its road between the
    nearest tagged nodes (propagating across junctions), else the nearest tagged node's on the
    same road. InputError if some road is connected to no tagged node at all."""
    ele = {ref: scan.nodes[ref][2] for ref in scan.road_nodes if scan.nodes[ref][2] is not None}
    ways = [(wid, [r for r in refs if r in scan.nodes]) for wid, refs in scan.roads]
    ways = [(wid, refs, _distances_m(scan, refs)) for wid, refs in ways if refs]
    extrapolate = False
    while True:
        changed = False
        for _, refs, dist in ways:
            known = [k for k, r in enumerate(refs) if r in ele]
            if not known or len(known) == len(refs):
                continue
            for k0, k1 in zip(known, known[1:]):  # between two tagged nodes: linear in distance
                span = dist[k1] - dist[k0]
                for k in range(k0 + 1, k1):
                    if refs[k] not in ele:
                        w = (dist[k] - dist[k0]) / span if span > 0 else 0.0
                        ele[refs[k]] = (1 - w) * ele[refs[k0]] + w * ele[refs[k1]]
                        changed = True
            if extrapolate:  # beyond the last tagged node: level
                for k in list(range(known[0])) + list(range(known[-1] + 1, len(refs))):
                    ele[refs[k]] = ele[refs[known[0] if k < known[0] else known[-1]]]
                    changed = True
        if changed:
            extrapolate = False
        elif extrapolate:
            break
        else:
            extrapolate = True
    missing = [wid for wid, refs, _ in ways if any(r not in ele for r in refs)]
    if missing:
        raise InputError(f"{scan.path}: {len(missing)} roads (first: way {missing[0]}) have no ele tag on "
                         "any node of their part of the network; expected ele tags on every connected "
                         "road network, a heightmap, or a flat import")
    return ele


def write_with_elevation(scan: OsmScan, ele: dict[str, float], out_path: Path, *,
                         new_nodes: dict[str, tuple[float, float]] | None = None,
                         way_refs: dict[str, list[str]] | None = None,
                         moved: dict[str, tuple[float, float]] | None = None) -> None:
    """Copy of the OSM file in which every road node has the `ele` tag of `ele` (m).

    new_nodes: nodes to add (id -> lat, lon; placed before the first way), way_refs: the node
    refs of ways that get added nodes, moved: nodes at another position (id -> lat, lon).
    """
    moved = moved or {}
    with open_osm(scan.path) as fh:
        tree = ET.parse(fh)
    root = tree.getroot()
    for node in root.iter("node"):
        if node.get("id") in moved:
            lat, lon = moved[node.get("id")]
            node.set("lat", f"{lat:.8f}")
            node.set("lon", f"{lon:.8f}")
        value = ele.get(node.get("id"))
        if value is None:
            continue
        for tag in node.findall("tag"):
            if tag.get("k") == "ele":
                node.remove(tag)
        ET.SubElement(node, "tag", k="ele", v=f"{value:.2f}")
    if new_nodes:
        children = list(root)
        first_way = next((k for k, c in enumerate(children) if c.tag in ("way", "relation")), len(children))
        for offset, (nid, (lat, lon)) in enumerate(new_nodes.items()):
            node = ET.Element("node", id=nid, version="1", lat=f"{lat:.8f}", lon=f"{lon:.8f}")
            ET.SubElement(node, "tag", k="ele", v=f"{ele[nid]:.2f}")
            root.insert(first_way + offset, node)
    if way_refs:
        for way in root.iter("way"):
            refs = way_refs.get(way.get("id"))
            if refs is None:
                continue
            position = next(k for k, c in enumerate(way) if c.tag == "nd")
            for nd in way.findall("nd"):
                way.remove(nd)
            for k, ref in enumerate(refs):
                way.insert(position + k, ET.Element("nd", ref=ref))
    tree.write(out_path, encoding="utf-8", xml_declaration=True)
