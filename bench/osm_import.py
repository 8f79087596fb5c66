"""Benchmark: `import_osm` and `generate` on the test fixture and on a larger synthetic OSM file.

The larger file is a street grid written here (default 25 x 25 crossings, 150 m blocks, two shape
nodes per block side: about 3,000 nodes), every fifth street a 50 km/h main road with a signal at
each main crossing, a dual-carriageway motorway along the east side with two half interchanges,
and hills in the ele tags. Both laps are driven in full. Prints and writes
bench/results/osm_import.json.

    .venv/bin/python bench/osm_import.py [--n 25] [--seed 0]
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import tempfile
import time
from pathlib import Path

# bench/vehicle.py is named like the `vehicle` package: keep bench/ off the import path
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

from evtorque.pipeline.jobs.generate import generate  # noqa: E402
from evtorque.pipeline.scenario.osm.importer import import_osm  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TOWN = ROOT / "tests" / "pipeline" / "data" / "osm" / "town.osm"
LAT0, LON0 = 50.0, 8.0
M_LAT = 111_195.0
M_LON = M_LAT * math.cos(math.radians(LAT0))


def _latlon(x_m: float, y_m: float) -> tuple[float, float]:
    return LAT0 + y_m / M_LAT, LON0 + x_m / M_LON


def _ele(x_m: float, y_m: float) -> float:
    return 300.0 + 40.0 * math.sin(x_m / 1500.0) * math.cos(y_m / 1100.0) + 0.01 * x_m


def synthetic_grid_osm(path: Path, n: int = 25, block_m: float = 150.0) -> dict:
    """Write the synthetic grid; returns its size and three waypoints (lat, lon) for a lap."""
    nodes: dict[int, tuple[float, float, dict]] = {}
    ways: list[tuple[list[int], dict]] = []
    ids = iter(range(1, 10 ** 7))

    def node(x, y, **tags):
        nid = next(ids)
        nodes[nid] = (x, y, tags)
        return nid

    main = {k for k in range(n) if k % 5 == 2}
    cross = {(i, j): node(i * block_m, j * block_m,
                          **({"highway": "traffic_signals"} if i in main and j in main else {}))
             for j in range(n) for i in range(n)}

    def street(a, b, k):
        (xa, ya, _), (xb, yb, _) = nodes[a], nodes[b]
        inner = [node(xa + (xb - xa) * t / 3, ya + (yb - ya) * t / 3) for t in (1, 2)]
        tags = {"highway": "secondary", "maxspeed": "50"} if k in main else \
            {"highway": "residential", **({"maxspeed": "30"} if k % 2 else {})}
        ways.append(([a, *inner, b], tags))

    for j in range(n):
        for i in range(n - 1):
            street(cross[i, j], cross[i + 1, j], j)
            street(cross[j, i], cross[j, i + 1], j)
    east = (n - 1) * block_m
    x_nb, x_sb = east + 410.0, east + 390.0
    y_s, y_n = sorted(main)[0] * block_m, sorted(main)[-1] * block_m
    xs = [-1000.0 + 400.0 * k for k in range(int((n * block_m + 2000.0) // 400.0) + 1)]
    j_s, j_n = node(east + 200.0, y_s), node(east + 200.0, y_n)
    ways.append(([cross[n - 1, sorted(main)[0]], j_s], {"highway": "primary", "maxspeed": "70"}))
    ways.append(([cross[n - 1, sorted(main)[-1]], j_n], {"highway": "primary", "maxspeed": "70"}))
    nb_pts = sorted(set(xs) | {y_s + 300.0, y_n - 500.0})
    sb_pts = sorted(set(xs) | {y_s + 500.0, y_n - 300.0}, reverse=True)
    nb = {y: node(x_nb, y) for y in nb_pts}
    sb = {y: node(x_sb, y) for y in sb_pts}
    mw = {"highway": "motorway", "oneway": "yes", "lanes": "2"}
    ways.append((list(nb.values()), {**mw, "maxspeed": "130"}))
    ways.append((list(sb.values()), {**mw, "maxspeed": "none"}))
    link = {"highway": "motorway_link", "oneway": "yes", "maxspeed": "80"}
    xj = east + 200.0
    ways.append(([j_s, node(xj + 100, y_s + 30), node(xj + 170, y_s + 130), nb[y_s + 300.0]], link))
    ways.append(([sb[y_s + 500.0], node(xj + 150, y_s + 280), node(xj + 80, y_s + 100), j_s], link))
    ways.append(([nb[y_n - 500.0], node(xj + 170, y_n - 270), node(xj + 100, y_n - 80), j_n], link))
    ways.append(([j_n, node(xj + 120, y_n), node(xj + 180, y_n - 120), sb[y_n - 300.0]], link))

    lines = ["<?xml version='1.0' encoding='UTF-8'?>", '<osm version="0.6" generator="evtorque bench">']
    for nid, (x, y, tags) in nodes.items():
        lat, lon = _latlon(x, y)
        body = "".join(f'<tag k="{k}" v="{v}"/>' for k, v in {**tags, "ele": f"{_ele(x, y):.1f}"}.items())
        lines.append(f'  <node id="{nid}" lat="{lat:.7f}" lon="{lon:.7f}">{body}</node>')
    for k, (refs, tags) in enumerate(ways):
        lines.append(f'  <way id="{100000 + k}">' + "".join(f'<nd ref="{r}"/>' for r in refs)
                     + "".join(f'<tag k="{a}" v="{b}"/>' for a, b in tags.items()) + "</way>")
    lines.append("</osm>")
    path.write_text("\n".join(lines) + "\n")
    row = sorted(main)[0] * block_m
    waypoints = [_latlon(block_m * 0.5, row - 8.0), _latlon(x_nb + 6.0, 0.5 * (y_s + y_n)),
                 _latlon(block_m * 1.5, (n - 1) * block_m - 8.0)]
    return {"nodes": len(nodes), "ways": len(ways), "signals": len(main) ** 2, "waypoints": waypoints}


def _case(name: str, osm: Path, waypoints, tmp: Path, seed: int) -> dict:
    t0 = time.perf_counter()
    imp = import_osm(osm, waypoints, tmp / f"{name}_scenario", seed=seed)
    import_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    gen = generate(tmp / f"{name}_scenario", seed, tmp / f"{name}_run")
    generate_s = time.perf_counter() - t0
    return {
        "osm_bytes": osm.stat().st_size, "import_wall_s": round(import_s, 3),
        "import_netconvert_s": imp["netconvert_wall_s"], "network_edges": imp["network_edges"],
        "edges_cut": imp["edges_cut"], "traffic_lights": imp["traffic_lights"],
        "route_length_m": imp["route_length_m"], "signals_on_route": imp["signals_on_route"],
        "elevation_range_m": [imp["elevation_min_m"], imp["elevation_max_m"]],
        "generate_wall_s": round(generate_s, 3), "sumo_wall_s": gen["sumo_wall_s"],
        "samples": gen["samples"], "lap_completed": gen["lap_completed"],
        "traffic_light_stops": gen["traffic_light_stops"], "road_class_share": gen["road_class_share"],
    }


def main(n: int = 25, seed: int = 0) -> dict:
    town_waypoints = [(48.0 + y / 111_195.0, 11.0 + x / (111_195.0 * math.cos(math.radians(48.0))))
                      for x, y in ((100.0, 192.0), (1518.0, 1300.0), (345.0, 1780.0))]
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        import_osm(TOWN, town_waypoints, tmp / "warm")  # warm-up: imports, sumolib, page cache
        generate(tmp / "warm", seed, tmp / "warm_run", duration_s=20.0)
        results = {"town": {"nodes": TOWN.read_text().count("<node"), **_case("town", TOWN, town_waypoints, tmp, seed)}}
        grid = synthetic_grid_osm(tmp / "grid.osm", n=n)
        results[f"grid{n}"] = {"nodes": grid["nodes"], "ways": grid["ways"],
                               **_case("grid", tmp / "grid.osm", grid["waypoints"], tmp, seed)}
    figures = {"seed": seed, "machine": platform.machine(), "python": platform.python_version(), **results}
    out = ROOT / "bench" / "results" / "osm_import.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(figures, indent=2) + "\n")
    for name, r in results.items():
        print(f"{name:8s} {r['nodes']:6d} nodes  import {r['import_wall_s']:6.2f} s (netconvert "
              f"{r['import_netconvert_s']:.2f} s, {r['network_edges']} edges, {r['edges_cut']} cut)  "
              f"lap {r['route_length_m'] / 1000:.1f} km  generate {r['generate_wall_s']:6.2f} s "
              f"(SUMO {r['sumo_wall_s']:.2f} s, {r['samples']} samples)")
    print(f"wrote {out}")
    return figures


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=25, help="crossings per side of the grid")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    main(args.n, args.seed)
