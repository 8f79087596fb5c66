"""Benchmark: `evtorque log import` of the 32 measured BMW i3 trips and `evtorque calibrate` on them
(issue 25). Targets: the import under 10 s, a calibration under 2 minutes on 2 cores.

Imports ../shared/measured/bmw_i3/ (TUM, Steinstraeter et al., IEEE DataPort 2020,
doi:10.21227/6jr9-5235, CC BY 4.0), then calibrates bmw_i3_60ah on the odd-numbered trips with
the even-numbered ones held out, and prints every trip's replay figures (the README's table);
writes bench/results/calibrate.json.

    .venv/bin/python bench/calibrate.py [MEASURED_DIR]
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

# bench/ holds vehicle.py and coverage.py, named like the packages: keep it off the import path
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

from evtorque.pipeline.calibration.calibrate import calibrate  # noqa: E402
from evtorque.pipeline.logs.importer import import_logs  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MEASURED = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parent / "shared" / "measured" / "bmw_i3"


def main() -> None:
    files = sorted(MEASURED.glob("TripA*.csv.gz"))
    if not files:
        sys.exit(f"bench/calibrate.py: no TripA*.csv.gz in {MEASURED}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        started = time.perf_counter()
        summary = import_logs(files, "bmw_i3_60ah", tmp / "logs")
        import_s = time.perf_counter() - started
        names = [r["name"] for r in summary["logs"]]
        fitted = [tmp / "logs" / n for n in names if int(n[-2:]) % 2 == 1]
        held = [tmp / "logs" / n for n in names if int(n[-2:]) % 2 == 0]
        started = time.perf_counter()
        doc = calibrate(fitted, "bmw_i3_60ah", tmp / "cal", holdout=held)
        calibrate_s = time.perf_counter() - started
    rows = []
    print(f"log import of {len(files)} trips ({summary['rows']} rows): {import_s:.1f} s (target < 10 s)")
    print(f"calibration on {len(fitted)} trips, {len(held)} held out: {calibrate_s:.1f} s (target < 120 s)")
    rl = doc["road_load"]
    print(f"road load: mass {rl['mass_kg']:.0f} +- {rl['mass_se_kg']:.0f} kg, C_rr {rl['rolling_resist_coef']:.4f} "
          f"+- {rl['rolling_resist_se']:.4f}, C_d A {rl['cda_m2']:.3f} +- {rl['cda_se_m2']:.3f} m2")
    f, sp = doc["vcu"]["filters"], doc["vcu"].get("slow_part") or {}
    print(f"VCU filters: pedal delay {f['delay_s']} s, speed lag {f['speed_s']} s, slow parts "
          f"{f.get('slow_parts_s') or 'one'} (smoothing {sp.get('smoothing')}); lift-off level "
          f"{doc['vcu'].get('liftoff_level_nm')} Nm")
    print("| trip | role | kept (moving) | torque fit | r | max abs err | battery power fit | r |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    kept = {r["name"]: r["kept_moving_share_pct"] for r in summary["logs"]}
    for name, m in doc["replay"]["logs"].items():
        p = m.get("battery_power") or {}
        rows.append({"trip": name, "role": m["role"], "kept_moving_share_pct": kept[name], **{
            k: m[k] for k in ("fit_pct", "pearson_r", "max_abs_err_nm", "rmse_nm")},
            "battery_fit_pct": p.get("fit_pct"), "battery_pearson_r": p.get("pearson_r")})
        print(f"| {name} | {m['role']} | {kept[name]:.1f} % | {m['fit_pct']:.2f} % | {m['pearson_r']:.4f} | "
              f"{m['max_abs_err_nm']:.1f} Nm | {p.get('fit_pct', float('nan')):.1f} % | "
              f"{p.get('pearson_r', float('nan')):.3f} |")
    for role, m in doc["replay"]["pooled"].items():
        print(f"pooled {role}: {m['logs']} trips, median fit {m['median_fit_pct']:.2f} % (min {m['min_fit_pct']:.2f}), "
              f"median r {m['median_pearson_r']:.4f} (min {m['min_pearson_r']:.4f}); all rows together fit "
              f"{m['fit_pct']:.2f} %, r {m['pearson_r']:.4f}")
    out = {"import_s": import_s, "calibrate_s": calibrate_s, "trips": len(files), "rows": summary["rows"],
           "road_load": rl, "vcu": doc["vcu"]["filters"], "pooled": doc["replay"]["pooled"], "per_trip": rows,
           "targets": doc["targets"]}
    results = ROOT / "bench" / "results"
    results.mkdir(exist_ok=True)
    (results / "calibrate.json").write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
