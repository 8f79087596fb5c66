"""SUMO's own files for a scenario and for a generated lap: what sumo, sumo-gui and netedit open.

`write_scenario_files` puts ``<name>.sumocfg`` and ``<name>.rou.xml`` (the ego vehicle on its
closed route) into a scenario's ``build/`` beside ``net.net.xml``; the vehicle types are the
scenario's own file, referenced relative to ``build/``. ``sumo-gui -c build/<name>.sumocfg``
drives the ego around the lap as an ordinary SUMO vehicle of its type: without the background
traffic (the bubble inserts it at run time around the ego) and without the human-ego settings
the run sets through TraCI.

`write_lap_files` writes a generated lap's ``sumo/`` folder from the run's replay record
(`pipeline.sumo.worker._ReplayLog`), self-contained (the paths in it are relative):

- ``lap.sumocfg``: the run's SUMO options (step, seed, teleport and collision settings);
- ``net.net.xml.gz`` and ``vtypes.add.xml``: the scenario's network and vehicle types;
- ``background.rou.xml``: every background vehicle the bubble inserted, as SUMO inserted it
  (depart time, lane, position and speed, the type drawn from the distribution, its speed
  factor: the replay draws none of them); the vehicles the bubble removed behind the ego end
  their trips where it removed them (``arrivalEdge``, ``arrivalPos``);
- ``surface.add.xml`` on a lap with a road surface: the background's vehicle types adapted to
  it and the lane speeds of its slippery stretches (the network then carries the lanes' friction);
- ``ego.fcd.xml.gz``: the ego's trajectory (x, y, speed, lane every step), which SUMO's
  fcd-replay device plays back. The ego's driver is steered through TraCI every second (speed
  factor per road, an acceleration cap per episode, gap-filling manoeuvres): no SUMO input file
  can express that, so the replay moves the ego where it was and SUMO simulates the traffic
  around it.

``sumo -c sumo/lap.sumocfg`` then runs the very lap. Measured (tests/pipeline/test_sumo_replay.py
checks the first 600 s of the test loop): the ego's x and y within 1 mm and its speed within
1e-4 m/s of trace.parquet at every step (its departure at rest: ``default.departspeed`` 0, else
the fcd-replay device inserts it at the lane's limit and its first step is an emergency braking
of up to 139 m/s²); the background is the same, vehicle for vehicle, until the first vehicle
the bubble removed on a junction (a route file can end a trip only at an edge: that vehicle
lives a few steps longer), and diverges from there: after 790 s on the test loop (seed 0), after
552 s on the default lap (seed 0), whose ego then has the same leader at the same gap for 23 %
of the lap (within 1 m for 54 %). Where the background has diverged, the replayed ego, which
the device moves along its recorded path whatever is in front of it (speed mode 0), runs into
background vehicles that are no longer where they were in the lap: SUMO warns of collisions
and of emergency braking around it that the lap never had (the default lap, seed 0: 17
collisions, 15 of them with the ego, and 12 emergency brakings of background vehicles, the first
at 1,456 s). The lap itself had none
(its ``collisions``: 0); only recording every background vehicle's trajectory too would
avoid them, at some 50 times the folder's size.
"""

from __future__ import annotations

import gzip
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

EGO_ID = "ego"
LAP_FOLDER = "sumo"
LAP_CONFIG = "lap.sumocfg"
_NET = "net.net.xml.gz"
_VTYPES = "vtypes.add.xml"
_BACKGROUND = "background.rou.xml"
_EGO_FCD = "ego.fcd.xml.gz"
# fcd-replay reads its file in chunks of --route-steps seconds, and SUMO 1.28 crashed at the first
# chunk boundary (200 s) when the ego's route grew there: one chunk for the whole lap
_ROUTE_STEPS_S = 100000


def sumo_options(seed: int, step_length_s: float) -> dict[str, dict[str, str]]:
    """The options of every run of ours (`pipeline.sumo.worker.sumo_command_args`) by config section."""
    return {
        "time": {"begin": "0", "step-length": repr(float(step_length_s))},
        "processing": {"time-to-teleport": "-1", "collision.action": "warn", "collision.check-junctions": "true"},
        "random_number": {"seed": str(int(seed))},
    }


def _config_text(sections: dict[str, dict[str, str]]) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<!-- written by evtorque -->", "<configuration>"]
    for section, values in sections.items():
        lines.append(f"    <{section}>")
        lines += [f"        <{key} value={quoteattr(value)}/>" for key, value in values.items()]
        lines.append(f"    </{section}>")
    return "\n".join(lines + ["</configuration>"]) + "\n"


def _write_gz(path: Path, data: bytes) -> None:
    path.write_bytes(gzip.compress(data, compresslevel=6, mtime=0))  # mtime 0: the same bytes every time


def _arrival_pos_m(scenario, route_info: dict) -> float:
    return min(scenario.depart_pos_m, max(route_info["edges"][-1]["length_m"] - 0.5, 0.1))


def write_scenario_files(build_dir: Path, scenario, route_info: dict) -> dict[str, str]:
    """``<name>.sumocfg`` and ``<name>.rou.xml`` in `build_dir` (the build's future place, whose
    ``net.net.xml`` is there); returns their names."""
    from evtorque.pipeline.outputs import slug

    name = slug(scenario.name, empty="scenario")
    edges = " ".join(e["id"] for e in route_info["edges"])
    routes = (f'<?xml version="1.0" encoding="UTF-8"?>\n<!-- the ego on its closed lap; written by evtorque -->\n'
              f'<routes>\n    <vehicle id="{EGO_ID}" type={quoteattr(scenario.ego_vtype)} depart="0" '
              f'departLane="best" departPos="{scenario.depart_pos_m:.2f}" departSpeed="0" '
              f'arrivalPos="{_arrival_pos_m(scenario, route_info):.2f}">\n'
              f'        <route edges={quoteattr(edges)}/>\n    </vehicle>\n</routes>\n')
    (build_dir / f"{name}.rou.xml").write_text(routes)
    sections = {"input": {"net-file": "net.net.xml", "route-files": f"{name}.rou.xml"}}
    if "vtypes" in scenario.sources:  # the scenario's own file: build/ lives in the scenario folder
        vtypes = scenario.sources["vtypes"].resolve().relative_to(scenario.directory.resolve())
        sections["input"]["additional-files"] = str(Path("..") / vtypes)
    options = sumo_options(0, scenario.step_length_s)
    options["time"]["end"] = f"{scenario.max_duration_s:g}"
    (build_dir / f"{name}.sumocfg").write_text(_config_text({**sections, **options}))
    return {"sumocfg": f"{name}.sumocfg", "routes": f"{name}.rou.xml"}


def write_lap_files(folder: Path, built, seed: int, trace, stats: dict, surface=None) -> dict:
    """A generated lap's SUMO files in `folder` (created); returns what they hold.

    built: the `BuiltScenario` the lap ran on; trace: its trace table (x_m, y_m, speed_mps);
    stats: the run's stats with ``replay`` (the worker's replay record) and ``first_row_time_s``;
    surface: the lap's `pipeline.scenario.surface.LapSurface` (None: dry), whose network and
    additional file the lap ran on.
    """
    rec = stats["replay"]
    sc = built.scenario
    dt = sc.step_length_s
    folder.mkdir(parents=True, exist_ok=True)
    _write_gz(folder / _NET, built.net_path.read_bytes() if surface is None else surface.net_text.encode())
    (folder / _VTYPES).write_bytes(sc.sources["vtypes"].read_bytes())
    additional = _VTYPES
    if surface is not None:
        from evtorque.pipeline.sumo.surface import ADDITIONAL_FILE

        (folder / ADDITIONAL_FILE).write_text(surface.additional_text)
        additional = f"{_VTYPES},{ADDITIONAL_FILE}"
    background = background_routes_xml(rec)
    (folder / _BACKGROUND).write_text(background)
    t0 = float(stats["first_row_time_s"]) - dt  # SUMO's time of the trace's first row (the ego's departure step)
    ego_vtype = sc.ego_vtype if surface is None else surface.worker["ego_vtype"]
    _write_gz(folder / _EGO_FCD, _ego_fcd(trace, rec, t0, dt, ego_vtype).encode())
    end_s = t0 + len(trace) * dt
    sections = {"input": {"net-file": _NET, "route-files": _BACKGROUND, "additional-files": additional}}
    options = sumo_options(seed, dt)
    options["time"]["end"] = f"{end_s:.3f}"
    options["processing"]["route-steps"] = str(_ROUTE_STEPS_S)
    # the fcd-replay device inserts the ego with the default departure speed, which is the lane's
    # limit (13.9 m/s on the small loop) where the trace starts at rest: its first replayed step
    # was then an emergency braking of up to 139 m/s2 at t = 0.1 s; at 0 it departs as it drove
    options["processing"]["default.departspeed"] = "0"
    devices = {"device.fcd-replay.files": _EGO_FCD, "device.fcd-replay.explicit": EGO_ID}
    (folder / LAP_CONFIG).write_text(_config_text({**sections, **options, "fcd_replay_device": devices}))
    return {"config": f"{folder.name}/{LAP_CONFIG}", "background_vehicles": len(rec["vehicles"]),
            "removed_by_bubble": len(rec["removals"]), "end_s": round(end_s, 3),
            "bytes": sum(p.stat().st_size for p in folder.iterdir())}


def background_routes_xml(rec: dict) -> str:
    """The route file of the background vehicles in a replay record (``stats["replay"]``)."""
    vehicles = sorted(rec["vehicles"], key=lambda v: (v[2], int(v[0][2:])))  # depart, then insertion order
    used = sorted({v[1] for v in vehicles})
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- the background vehicles the traffic bubble inserted, as SUMO inserted them; written by "
             "evtorque -->", "<routes>"]
    lines += [f'    <route id={quoteattr(rid)} edges={quoteattr(rec["routes"][rid])}/>' for rid in used]
    for vid, rid, depart, vtype, lane, pos, speed, factor in vehicles:
        end = ""
        if vid in rec["removals"]:
            _, k, at = rec["removals"][vid]
            end = f' arrivalEdge="{k}" arrivalPos="{at!r}"'
        lines.append(f'    <vehicle id={quoteattr(vid)} type={quoteattr(vtype)} route={quoteattr(rid)} '
                     f'depart="{depart!r}" departLane="{lane}" departPos="{pos!r}" departSpeed="{speed!r}" '
                     f'speedFactor="{factor!r}"{end}/>')
    return "\n".join(lines + ["</routes>"]) + "\n"


def _ego_fcd(trace, rec: dict, t0: float, dt: float, vtype: str) -> str:
    n = len(trace)
    starts = [row for row, _ in rec["ego_lanes"]] + [n]
    lanes = np.empty(n, dtype=object)
    for (row, lane), stop in zip(rec["ego_lanes"], starts[1:]):
        lanes[row:stop] = lane
    x, y = trace["x_m"].to_numpy(), trace["y_m"].to_numpy()
    speed = trace["speed_mps"].to_numpy()
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- the ego's trajectory (trace.parquet), for SUMO's fcd-replay device; written by evtorque -->",
             "<fcd-export>"]
    first = f' type={quoteattr(vtype)} pos="{rec["ego_depart_pos_m"]:.3f}"'
    for i in range(n):
        t = round(t0 + i * dt, 6)
        lines.append(f'<timestep time="{t:g}"><vehicle id="{EGO_ID}"{first if i == 0 else ""} x="{x[i]:.3f}" '
                     f'y="{y[i]:.3f}" speed="{speed[i]:.4f}" lane="{lanes[i]}"/></timestep>')
    lines.append("</fcd-export>")
    return "\n".join(lines) + "\n"
