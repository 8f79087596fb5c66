"""Benchmark: eight default-lap generate jobs (rwd_loop, seeds 0-7) as a batch on 1 and 2 workers.

Prints and writes bench/results/batch.json: wall time of each batch, the speed-up of 2 workers
over 1, the wall time per job, the peak resident memory of every pool worker and of the SUMO
processes it started, the load average before each run, and whether both runs gave the same
dataset hashes. Target (issue 7): speed-up >= 1.8 on 2 cores. The machine should be quiet: other
work on the cores shows up directly in the speed-up.

    python bench/batch.py [--jobs 8] [--workers 1,2] [--rounds 2]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

# bench/ holds scripts named like the packages (vehicle.py, coverage.py): keep it off the path,
# also in the spawned pool workers, which re-import this file
BENCH = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != BENCH]

from evtorque.pipeline.batch.run import run_batch  # noqa: E402
from evtorque.pipeline.batch.executors import default_workers  # noqa: E402
from evtorque.pipeline.scenario.model import DEFAULT_SCENARIO  # noqa: E402

TARGET_SPEEDUP = 1.8


def _batch_text(jobs: int) -> str:
    return (f'[[job]]\nkind = "generate"\nname = "lap"\nscenarios = ["{DEFAULT_SCENARIO}"]\n'
            f"seeds = {{first = 0, count = {jobs}}}\n")


def _spin(n: int) -> float:
    t0 = time.perf_counter()
    total = 0
    for i in range(n):
        total += i * i
    return time.perf_counter() - t0


def _cpu_speedup(n: int = 20_000_000) -> float:
    """What two processes get from this machine now: 2 x (one busy loop) / (two at once).

    2.0 on two free cores; less when the cores are shared (other processes, or a virtual
    machine whose host is busy). The batch cannot beat it.
    """
    import multiprocessing

    one = _spin(n)
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(_spin, [n // 10, n // 10])  # start-up out of the measurement
        t0 = time.perf_counter()
        pool.map(_spin, [n, n])
        two = time.perf_counter() - t0
    return round(2.0 * one / two, 3)


def _warm_up() -> None:
    """Scenario build and numba cache in place, so both runs measure the same work."""
    from evtorque.pipeline.jobs.generate import generate

    with tempfile.TemporaryDirectory() as tmp:
        generate(DEFAULT_SCENARIO, 0, Path(tmp) / "warm", duration_s=20.0)


def _one_run(batch: Path, workers: int) -> dict:
    load = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        manifest = run_batch(batch, workers=workers, out_dir=Path(tmp) / "out")
        wall = time.perf_counter() - t0
    if manifest["status"] != "done":
        raise SystemExit(f"batch on {workers} worker(s) failed: {manifest['failed_jobs']}")
    per_worker: dict[int, dict] = {}
    for rec in manifest["jobs"].values():
        w = rec["worker"]
        entry = per_worker.setdefault(w["pid"], {"jobs": 0, "peak_rss_mib": 0.0, "sumo_peak_rss_mib": 0.0})
        entry["jobs"] += 1
        entry["peak_rss_mib"] = max(entry["peak_rss_mib"], w["peak_rss_mb"])
        entry["sumo_peak_rss_mib"] = max(entry["sumo_peak_rss_mib"], w["children_peak_rss_mb"])
    job_walls = [rec["wall_s"] for rec in manifest["jobs"].values()]
    return {
        "workers": workers, "wall_s": round(wall, 2), "load_avg_1min_before": round(load[0], 2),
        "job_wall_s_mean": round(sum(job_walls) / len(job_walls), 2), "job_wall_s_max": round(max(job_walls), 2),
        "samples_total": sum(rec["summary"]["samples"] for rec in manifest["jobs"].values()),
        "workers_used": list(per_worker.values()),
        "hashes": {name: rec["outputs"]["dataset"]["hash"] for name, rec in manifest["jobs"].items()},
    }


def main(jobs: int = 8, workers: tuple[int, ...] = (1, 2), rounds: int = 2) -> dict:
    """Run the worker counts in turn, `rounds` times; each count's fastest run counts.

    The host of these virtual machines changes speed by 10-20 % from minute to minute: runs taken
    in turn, best of each, compare the batch and not the moment.
    """
    _warm_up()
    cpu_before = _cpu_speedup()
    with tempfile.TemporaryDirectory() as tmp:
        batch = Path(tmp) / "bench_batch.toml"
        batch.write_text(_batch_text(jobs))
        all_runs = [_one_run(batch, n) for _ in range(rounds) for n in workers]
    cpu_after = _cpu_speedup()
    runs = [min((r for r in all_runs if r["workers"] == n), key=lambda r: r["wall_s"]) for n in workers]
    base = runs[0]
    figures = {
        "scenario": DEFAULT_SCENARIO, "jobs": jobs, "cores": default_workers(), "rounds": rounds,
        "cpu_speedup_2_processes": {"before": cpu_before, "after": cpu_after},
        "runs": [{k: v for k, v in r.items() if k != "hashes"} for r in runs],
        "wall_s_all_rounds": {str(n): [r["wall_s"] for r in all_runs if r["workers"] == n] for n in workers},
        "speedup": {f"{r['workers']}_over_{base['workers']}": round(base["wall_s"] / r["wall_s"], 3) for r in runs[1:]},
        "same_hashes": all(r["hashes"] == base["hashes"] for r in all_runs),
        "target_speedup_2_workers": TARGET_SPEEDUP,
    }
    out = BENCH / "results"
    out.mkdir(exist_ok=True)
    (out / "batch.json").write_text(json.dumps(figures, indent=2) + "\n")
    print("--- batch")
    for run in figures["runs"]:
        mem = ", ".join(f"{w['jobs']} jobs: {w['peak_rss_mib']:.0f} MiB (+ SUMO {w['sumo_peak_rss_mib']:.0f} MiB)"
                        for w in run["workers_used"])
        print(f"{run['workers']} worker(s): {run['wall_s']:.1f} s wall, {run['job_wall_s_mean']:.1f} s per job "
              f"(load before {run['load_avg_1min_before']}); per worker {mem}")
    for key, value in figures["speedup"].items():
        print(f"speed-up {key.replace('_', ' ')}: {value:.2f} (target {TARGET_SPEEDUP} for 2 over 1)")
    print(f"every round's wall times: {figures['wall_s_all_rounds']}")
    print(f"same dataset hashes on every run: {figures['same_hashes']}")
    print(f"two busy loops on this machine: speed-up {cpu_before:.2f} before, {cpu_after:.2f} after "
          "(2.0 = two free cores)")
    return figures


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=8)
    parser.add_argument("--workers", default="1,2", help="comma-separated worker counts, the first is the base")
    parser.add_argument("--rounds", type=int, default=2, help="each worker count this often, in turn; best counts")
    args = parser.parse_args()
    main(args.jobs, tuple(int(w) for w in args.workers.split(",")), args.rounds)
