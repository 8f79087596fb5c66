"""Benchmark: what the content-hash check costs a reader of a 1,000,000-row dataset (issue 27).

Writes a dataset of 1,000,000 rows with every contract column (`pipeline.dataset.io.write_dataset`,
random values: floats that hardly compress, road_class text, tcs_active bool) and times
`read_dataset` with the check and without it (`EVTORQUE_SKIP_HASH_CHECK=1`), best of five:
all columns, the columns coverage reads and those the default model's training reads; and an
older file that has only the whole-table content_hash (its check reads every column). Prints the
figures and writes bench/results/integrity.json.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time
from pathlib import Path

# bench/vehicle.py is named like the `vehicle` package; keep bench/ off the import path
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402

from evtorque.pipeline.dataset.io import read_dataset, write_dataset  # noqa: E402
from evtorque.pipeline.dataset.schema import DATASET_COLUMNS  # noqa: E402
from evtorque.pipeline.integrity import COLUMN_HASHES_KEY, SKIP_HASH_ENV  # noqa: E402
from evtorque.vehicle import load_vehicle_params  # noqa: E402

N_ROWS = 1_000_000
COVERAGE = ["pedal_pct", "omega_radps", "torque_nm", "vx_mps", "grade_pct", "speed_limit_mps"]
TRAINING = ["pedal_pct", "omega_radps", "vx_mps", "torque_nm", "t_s"]


def frame(n: int, seed: int = 0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    cols = {name: rng.random(n) * 100.0 for name in DATASET_COLUMNS}
    cols["t_s"] = np.arange(n) * 0.1
    cols["road_class"] = np.array(["urban", "suburban", "highway"], dtype=object)[rng.integers(0, 3, n)]
    cols["tcs_active"] = rng.random(n) < 0.01
    return pd.DataFrame(cols)


def best_s(func, repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        func()
        times.append(time.perf_counter() - t0)
    return min(times)


def timed(path: Path, columns, optional=()) -> dict:
    read = lambda: read_dataset(path, columns, optional=optional)  # noqa: E731
    os.environ.pop(SKIP_HASH_ENV, None)
    checked = best_s(read)
    os.environ[SKIP_HASH_ENV] = "1"
    plain = best_s(read)
    os.environ.pop(SKIP_HASH_ENV, None)
    return {"read_s": round(plain, 4), "read_checked_s": round(checked, 4), "check_s": round(checked - plain, 4),
            "check_share_pct": round(100.0 * (checked - plain) / plain, 1)}


def main() -> dict:
    df = frame(N_ROWS)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "dataset.parquet"
        t0 = time.perf_counter()
        write_dataset(df, path, {"source": "bench", "seed": "0", "sample_time_s": "0.1"}, load_vehicle_params())
        write_s = time.perf_counter() - t0
        old = Path(tmp) / "old.parquet"  # as written before the column hashes
        table = pq.read_table(path)
        meta = {k: v for k, v in table.schema.metadata.items() if k != COLUMN_HASHES_KEY.encode()}
        pq.write_table(table.replace_schema_metadata(meta), old, compression="snappy")
        result = {
            "rows": N_ROWS, "columns": len(DATASET_COLUMNS), "file_mb": round(path.stat().st_size / 1e6, 1),
            "write_s": round(write_s, 3),
            "all_columns": timed(path, None),
            "coverage_columns": timed(path, COVERAGE, optional=["road_friction", "tcs_active"]),
            "training_columns": timed(path, TRAINING),
            "older_file_coverage_columns": timed(old, COVERAGE, optional=["road_friction", "tcs_active"]),
        }
    for key, value in result.items():
        print(f"{key}: {value}")
    out = Path(__file__).resolve().parent / "results" / "integrity.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    return result


if __name__ == "__main__":
    main()
