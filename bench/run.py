"""Benchmark: `evtorque run` (the main job on the built-in defaults), end to end.

Prints and writes bench/results/run.json: wall time of the whole job and of its stages' own
measures, and the headline numbers. Target (issue 7): under 5 minutes on these 2-core machines.
"""

from __future__ import annotations

import json
import logging
import sys
import tempfile
import time
from pathlib import Path

# bench/ holds scripts named like the packages (vehicle.py, coverage.py): keep it off the path
BENCH = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != BENCH]

from evtorque.pipeline.jobs.main import run_main_job  # noqa: E402


class _StageMarks(logging.Handler):
    """(stage, time) of every stage the main job logs."""

    def __init__(self, stages: list):
        super().__init__(logging.INFO)
        self.stages = stages

    def emit(self, record: logging.LogRecord) -> None:
        self.stages.append((record.getMessage(), time.perf_counter()))


def main(argv=None) -> dict:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="keep the run in this folder (default: a temporary one)")
    args = parser.parse_args(argv)
    stages: list[tuple[str, float]] = []
    # the main job logs each stage as it starts (INFO, pipeline.jobs.main's logger)
    marker = _StageMarks(stages)
    stage_log = logging.getLogger("evtorque.pipeline.jobs.main")
    stage_log.addHandler(marker)
    stage_log.setLevel(logging.INFO)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            summary = run_main_job(Path(args.out) if args.out else Path(tmp) / "run", overwrite=bool(args.out))
            wall = time.perf_counter() - t0
    finally:
        stage_log.removeHandler(marker)
    marks = [t for _, t in stages] + [t0 + wall]
    figures = {
        "wall_s": round(wall, 1),
        "stages_s": {name: round(marks[i + 1] - t, 1) for i, (name, t) in enumerate(stages)},
        "train_wall_s": summary["train_wall_s"],
        "lap": summary["lap"],
        "coverage_pct": summary["coverage_pct"],
        "training_coverage": summary["training_coverage"],
        "narx": {k: {m: v.get(m) for m in ("fit_sim_pct", "max_abs_err_nm", "pearson_r")}
                 for k, v in (summary["metrics"]["narx"] or {}).items() if isinstance(v, dict)},
        "linear_train_fit_sim_pct": (summary["metrics"]["linear"] or {}).get("train", {}).get("fit_sim_pct"),
        "target_wall_s": 300.0,
    }
    out = Path(__file__).resolve().parent / "results"
    out.mkdir(exist_ok=True)
    (out / "run.json").write_text(json.dumps(figures, indent=2) + "\n")
    print(json.dumps(figures, indent=2))
    return figures


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
