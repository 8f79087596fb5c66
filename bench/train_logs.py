"""Benchmark: training on a car's logs (issue 26: 400k rows and more under 5 minutes on 2 cores).

Imports the 32 measured BMW i3 trips of ../shared/measured/bmw_i3/ (TUM, Steinstraeter et al.,
IEEE DataPort 2020, doi:10.21227/6jr9-5235, CC BY 4.0), about 460,000 rows, and trains the NARX
with the default options on all of them (no validation data: the training data choose); prints the
rows and the training's wall time and writes bench/results/train_logs.json. A timing, not a test
of the model (bench/sim_to_real.py holds trips out).

    .venv/bin/python bench/train_logs.py [MEASURED_DIR]
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

from commands import evtorque  # bench/commands.py

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    measured = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parent / "shared" / "measured" / "bmw_i3"
    files = sorted(measured.glob("TripA*.csv.gz"))
    if not files:
        sys.exit(f"bench/train_logs.py: no TripA*.csv.gz in {measured}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        evtorque("--quiet", "log", "import", *files, "--vehicle", "bmw_i3_60ah", "--out", tmp / "logs")
        import pyarrow.parquet as pq

        rows = sum(pq.read_metadata(p).num_rows for p in (tmp / "logs").glob("*/dataset.parquet"))
        wall_s = evtorque("--quiet", "train", "--data", tmp / "logs", "--no-figures", "--out", tmp / "model")
        metrics = json.loads((tmp / "model" / "metrics.json").read_text())
    fit = metrics["narx"].get("train", {}).get("fit_sim_pct")
    print(f"training on {len(files)} trips, {rows:,} rows: {wall_s:.0f} s (target < 300 s); NARX free-run fit on "
          f"them {fit:.2f} %" if fit is not None else f"training: {wall_s:.0f} s")
    results = ROOT / "bench" / "results"
    results.mkdir(exist_ok=True)
    (results / "train_logs.json").write_text(json.dumps({"trips": len(files), "rows": rows, "train_s": wall_s,
                                                         "fit_pct": fit}, indent=2) + "\n")


if __name__ == "__main__":
    main()
