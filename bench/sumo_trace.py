"""Benchmark: the full default lap in libsumo (our worker) against the bare `sumo` binary.

Prints and writes bench/results/sumo_trace.json: wall time, simulated seconds per wall second,
the worker's peak memory, and the ratio to the bare `sumo` binary running the same network,
vehicle types, ego route and the very background vehicles the traffic bubble inserted (replayed
from a routes file), measured in the same run. Targets (issue 2): full lap < 30 s on one core,
at most 1.3 x the bare SUMO time.

Two more floors of the same replay, in libsumo, say where the ratio comes from: libsumo stepping
alone (a Python process, the shared library), and libsumo stepping plus reading the ego's eight
values every step (what any per-step trace through libsumo costs at least).
"""

from __future__ import annotations

import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from evtorque.pipeline.scenario.model import DEFAULT_SCENARIO, build_scenario, resolve_scenario
from evtorque.pipeline.sumo.env import sumo_binary, sumo_env, sumo_version
from evtorque.pipeline.sumo.replay import background_routes_xml
from evtorque.pipeline.sumo.run import run_trace, sumo_command_args
from evtorque.pipeline.sumo.trace import make_request


_LIBSUMO_REPLAY = """
import sys
from evtorque.pipeline.sumo.worker import ego_reader, load_libsumo
sim = load_libsumo()
args, record = sys.argv[1:-1], sys.argv[-1] == "record"
end = float(args[args.index("--end") + 1])
sim.simulation.start(["sumo"] + args)
step, read_ego, rows, departed = sim.simulation.step, ego_reader(sim.vehicle), [], False
while sim.simulation.getTime() < end - 1.0:
    step()
    if record and not departed:
        departed = "ego" in sim.simulation.getDepartedIDList()
    elif record:
        try:  # the row the worker reads a step
            rows.append(read_ego())
        except sim.TraCIException:
            break
        if len(rows) == 300:
            rows.clear()
sim.simulation.close()
"""


def bare_replay_command(req, tmp: str) -> list[str]:
    """The bare `sumo` command that moves the traffic of the lap of `req` (one recording run first).

    `req` must have record_replay=True: the background vehicles the bubble inserted are written
    to a routes file as a generated lap's sumo/ folder has them (`pipeline.sumo.replay`), with the
    ego of the scenario's build/<name>.rou.xml as an ordinary SUMO vehicle (no fcd-replay: the
    floor is SUMO moving the same vehicles).
    """
    result = run_trace(req)
    lap_s = len(result["columns"]["speed_mps"]) * req.step_length_s
    background = Path(tmp) / "background.rou.xml"
    background.write_text(background_routes_xml(result["stats"]["replay"]))
    build = Path(req.net_path).parent
    ego = json.loads((build / "build.json").read_text())["sumo_files"]["routes"]
    return [str(sumo_binary("sumo"))] + sumo_command_args(req) + ["-r", f"{build / ego},{background}",
                                                                  "--end", f"{lap_s + 1:.1f}"]


def timed(cmd: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, env=sumo_env(), stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main(seed: int = 0, repeats: int = 5) -> dict:
    """Alternate our run and the bare replay `repeats` times; best of each (the machine is shared)."""
    built = build_scenario(resolve_scenario(DEFAULT_SCENARIO))
    req = make_request(built, seed, record_replay=True)
    walls, bares, steps, records = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        cmd = bare_replay_command(req, tmp)
        for _ in range(repeats):
            t0 = time.perf_counter()
            result = run_trace(req)
            walls.append(time.perf_counter() - t0)
            stats = result["stats"]
            lap_s = len(result["columns"]["speed_mps"]) * req.step_length_s
            bares.append(timed(cmd))
            steps.append(timed([sys.executable, "-c", _LIBSUMO_REPLAY] + cmd[1:] + ["step"]))
            records.append(timed([sys.executable, "-c", _LIBSUMO_REPLAY] + cmd[1:] + ["record"]))
    peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    wall, bare = min(walls), min(bares)
    figures = {
        "scenario": DEFAULT_SCENARIO, "seed": seed, "sumo_version": sumo_version(),
        "lap_simulated_s": lap_s, "samples": len(result["columns"]["speed_mps"]),
        "repeats": repeats, "wall_s": round(wall, 3), "wall_s_all": [round(w, 3) for w in walls],
        "bare_sumo_wall_s_all": [round(b, 3) for b in bares],
        "worker_sumo_wall_s": round(stats["sumo_wall_s"], 3),
        "sim_s_per_wall_s": round(lap_s / wall, 1),
        "peak_rss_mib_largest_child": round(peak_kib / 1024.0, 1),
        "bare_sumo_wall_s": round(bare, 3),
        "ratio_to_bare_sumo": round(wall / bare, 3),
        "libsumo_replay_wall_s": round(min(steps), 3),
        "libsumo_replay_recording_ego_wall_s": round(min(records), 3),
        "libsumo_replay_ratio_to_bare_sumo": round(min(steps) / bare, 3),
        "libsumo_replay_recording_ego_ratio_to_bare_sumo": round(min(records) / bare, 3),
        "ratio_to_libsumo_recording_floor": round(wall / min(records), 3),
        "background_inserted": stats["background_inserted"], "max_vehicles": stats["max_vehicles"],
        "targets": {"wall_s": 30.0, "ratio_to_bare_sumo": 1.3},
    }
    out = Path(__file__).resolve().parent / "results"
    out.mkdir(exist_ok=True)
    (out / "sumo_trace.json").write_text(json.dumps(figures, indent=2) + "\n")
    for key, value in figures.items():
        print(f"{key}: {value}")
    return figures


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 0)
