"""evtorque from Python: a drive cycle through the driver and the BEV, its coverage and its realism.

    .venv/bin/python examples/api_example.py [OUT_DIR]

Each function is a command's stage: it writes the command's outputs and returns its summary.
"""

import sys
from pathlib import Path

import evtorque

out = Path(sys.argv[1] if len(sys.argv) > 1 else "runs/api_example")
urban = evtorque.cycle("artemis-urban", out / "urban", overwrite=True)
print(f"cycle: {urban['samples']} samples, torque max {urban['torque_max_nm']:.0f} Nm")
cov = evtorque.coverage([out / "urban"], out / "coverage", figures=False, overwrite=True)
print(f"coverage: {cov['coverage_pct']:.1f} % of the reachable bins, {cov['gaps_total']} gaps")
real = evtorque.realism([out / "urban" / "dataset.parquet"])
pedal = real["realism"]["artemis-urban/seed=0"]["pedal"]
print(f"realism: {pedal['reversals_per_min']} pedal reversals a minute, median pedal rate "
      f"{pedal['rate_median_pct_per_s']} %/s")
data = evtorque.read_dataset(out / "urban" / "dataset.parquet")  # its table, metadata and name
print(f"dataset: {data.name}, {len(data.frame)} rows, columns {', '.join(data.frame.columns[:5])}, ...")
