"""Writes town.osm, the small OSM fixture of tests/pipeline/test_osm_import.py (run once by hand).

The map is laid out in local metres (x east, y north) around lat 48.0, lon 11.0 and converted with
the fixed factors below; every node carries `ele` = `elevation_m(lat, lon)` rounded to 0.1 m, so a
test can build a CSV heightmap from the same function. Layout:
- a 3 x 3 town grid, 200 m blocks; its centre crossing is highway=traffic_signals;
- an east road (primary, 70 km/h) to a motorway interchange;
- a dual-carriageway motorway (north 130 km/h, south maxspeed=none) with four motorway_link
  ramps, two interchanges 1.6 km apart; the carriageway ends beyond them are dead ends;
- a rural road (secondary, 100 km/h) back over a 45 m hill to the town.
"""

import math
from pathlib import Path

LAT0, LON0 = 48.0, 11.0
M_PER_DEG_LAT = 111_195.0
M_PER_DEG_LON = 111_195.0 * math.cos(math.radians(LAT0))
HILL_XY_M, HILL_HEIGHT_M, HILL_SIGMA_M = (320.0, 1650.0), 45.0, 400.0


def to_latlon(x_m, y_m):
    return LAT0 + y_m / M_PER_DEG_LAT, LON0 + x_m / M_PER_DEG_LON


def elevation_m(lat, lon):
    """400 m plus 0.8 % rise to the north plus a Gaussian hill (the fixture's terrain)."""
    x = (lon - LON0) * M_PER_DEG_LON
    y = (lat - LAT0) * M_PER_DEG_LAT
    r2 = (x - HILL_XY_M[0]) ** 2 + (y - HILL_XY_M[1]) ** 2
    return 400.0 + 0.008 * y + HILL_HEIGHT_M * math.exp(-r2 / (2.0 * HILL_SIGMA_M ** 2))


def build():
    nodes, ways = {}, []
    ids = iter(range(1, 10_000))

    def node(x, y, **tags):
        nid = next(ids)
        nodes[nid] = (x, y, tags)
        return nid

    def way(refs, **tags):
        ways.append((refs, tags))

    town = {(i, j): node(200.0 * i, 200.0 * j, **({"highway": "traffic_signals"} if (i, j) == (1, 1) else {}))
            for j in range(3) for i in range(3)}
    way([town[0, 1], town[1, 1], town[2, 1]], highway="secondary", maxspeed="50", name="Hauptstrasse")
    way([town[0, 0], town[1, 0], town[2, 0]], highway="residential", name="Suedweg")
    way([town[0, 2], town[1, 2], town[2, 2]], highway="residential", maxspeed="30", name="Nordweg")
    for i in range(3):
        way([town[i, 0], town[i, 1], town[i, 2]], highway="residential", name=f"Gasse {i}")
    junction_s = node(1300.0, 200.0)
    way([town[2, 1], node(700.0, 200.0), node(1000.0, 200.0), junction_s], highway="primary",
        maxspeed="70", name="Oststrasse")
    # motorway: northbound (x = 1510) and southbound (x = 1490) carriageways
    nb = {y: node(1510.0, y) for y in (-1000.0, -400.0, 500.0, 900.0, 1300.0, 1700.0, 2100.0, 2600.0, 3000.0)}
    sb = {y: node(1490.0, y) for y in (3000.0, 2600.0, 2300.0, 1900.0, 1500.0, 1100.0, 700.0, -400.0, -1000.0)}
    mw = dict(highway="motorway", oneway="yes", lanes="2", ref="A 99")
    way(list(nb.values()), maxspeed="130", **mw)
    way(list(sb.values()), maxspeed="none", **mw)
    link = dict(highway="motorway_link", oneway="yes", maxspeed="80")
    way([junction_s, node(1400.0, 230.0), node(1470.0, 330.0, ), nb[500.0]], bridge="yes", layer="1", **link)
    way([sb[700.0], node(1450.0, 480.0), node(1380.0, 300.0), junction_s], **link)
    junction_n = node(1300.0, 2600.0)
    way([nb[2100.0], node(1470.0, 2330.0), node(1400.0, 2520.0), junction_n], bridge="yes", layer="1", **link)
    way([junction_n, node(1420.0, 2600.0), node(1480.0, 2480.0), sb[2300.0]], **link)
    rural = [junction_n] + [node(x, y) for x, y in (
        (1150, 2550), (1000, 2480), (850, 2400), (700, 2300), (580, 2180), (480, 2050), (400, 1920),
        (340, 1780), (300, 1640), (250, 1480), (200, 1320), (150, 1160), (100, 1000), (60, 840),
        (30, 680), (10, 540))] + [town[0, 2]]
    way(rural, highway="secondary", maxspeed="100", name="Bergstrasse")
    return nodes, ways


def osm_text(nodes, ways, *, ele=True):
    lats = [to_latlon(x, y)[0] for x, y, _ in nodes.values()]
    lons = [to_latlon(x, y)[1] for x, y, _ in nodes.values()]
    out = ["<?xml version='1.0' encoding='UTF-8'?>",
           '<osm version="0.6" generator="evtorque tests/pipeline/data/osm/make_town.py">',
           f'  <bounds minlat="{min(lats) - 0.002:.7f}" minlon="{min(lons) - 0.002:.7f}" '
           f'maxlat="{max(lats) + 0.002:.7f}" maxlon="{max(lons) + 0.002:.7f}"/>']
    for nid, (x, y, tags) in nodes.items():
        lat, lon = to_latlon(x, y)
        tags = dict(tags)
        if ele:
            tags["ele"] = f"{elevation_m(lat, lon):.1f}"
        body = "".join(f'<tag k="{k}" v="{v}"/>' for k, v in tags.items())
        out.append(f'  <node id="{nid}" version="1" lat="{lat:.7f}" lon="{lon:.7f}">{body}</node>'
                   if body else f'  <node id="{nid}" version="1" lat="{lat:.7f}" lon="{lon:.7f}"/>')
    out += way_lines(ways, first_id=1000)
    out.append("</osm>")
    return "\n".join(out) + "\n"


def way_lines(ways, first_id: int) -> list[str]:
    """<way> elements of (node refs, tags) pairs, numbered from first_id (also for make_hills.py)."""
    out = []
    for k, (refs, tags) in enumerate(ways):
        out.append(f'  <way id="{first_id + k}" version="1">')
        out += [f'    <nd ref="{r}"/>' for r in refs]
        out += [f'    <tag k="{key}" v="{v}"/>' for key, v in tags.items()]
        out.append("  </way>")
    return out


if __name__ == "__main__":
    n, w = build()
    Path(__file__).with_name("town.osm").write_text(osm_text(n, w))
