"""Benchmark: do simulated laps of the calibrated i3 drive like the i3's drivers? (issue 26, item 2)

Laps of rwd_loop and rde_loop (seeds as given, default 0-3) with bmw_i3_60ah_calibrated and
regeneration on, driven by the drivers of those logs (`--driver i3_drivers`, vehicle/drivers),
judged by `evtorque realism --against` the 32 summer trips of
../shared/measured/bmw_i3/ (TUM, Steinstraeter et al., IEEE DataPort 2020, doi:10.21227/6jr9-5235,
CC BY 4.0): each figure of each lap beside the trips' range, and for urban RPA, urban
v·a_pos[95], the steady share and the pedal reversals the median of the laps against the trips'
inter-quartile range; and each lap's own checks (RDE dynamics validity per speed bin, the physics
checks, EIDM crawls the run ended). Prints the table (the README's) and writes
bench/results/realism_logs.json.

Which trips did what: the driver (the default foot's pedal_hold_band_pct and pedal_creep_time_s,
and the i3_drivers file) was chosen on rwd_loop seed 0 against all 32 trips, and the calibrated
car was fitted to all 32: a check of the settings, not a test on trips they never saw.

    .venv/bin/python bench/realism_logs.py [--seeds 0,1,2,3] [--driver NAME|FILE] [--measured DIR] [--work DIR]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from commands import evtorque as run  # bench/commands.py

ROOT = Path(__file__).resolve().parents[1]
MEDIAN_TARGETS = ("dynamics.urban.rpa_mps2", "dynamics.urban.va_pos95_m2ps3", "human.steady_share_pct",
                  "pedal.reversals_per_min")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0,1,2,3")
    ap.add_argument("--measured", type=Path, default=ROOT.parent / "shared" / "measured" / "bmw_i3")
    ap.add_argument("--work", type=Path, default=None, help="keep the outputs here (default: a temporary folder)")
    ap.add_argument("--driver", default="i3_drivers",
                    help="the laps' driver (default i3_drivers; 'default': DriverParams())")
    args = ap.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    files = sorted(args.measured.glob("TripA*.csv.gz"))
    if not files:
        sys.exit(f"bench/realism_logs.py: no TripA*.csv.gz in {args.measured}")
    tmp = tempfile.TemporaryDirectory() if args.work is None else None
    work = Path(tmp.name) if tmp else args.work
    run("log", "import", *files, "--vehicle", "bmw_i3_60ah", "--out", work / "logs", "--overwrite")
    laps, started = [], time.perf_counter()
    for loop in ("rwd_loop", "rde_loop"):
        for seed in seeds:
            out = work / "laps" / f"{loop}_s{seed}"
            run("generate", "--scenario", loop, "--seed", seed, "--vehicle", "bmw_i3_60ah_calibrated", "--regen",
                "--driver", args.driver, "--out", out, "--overwrite")
            laps.append(out / "dataset.parquet")
    generate_s = time.perf_counter() - started
    runs = {}  # each lap's own checks: RDE dynamics validity per speed bin, EIDM crawls ended (summary.json)
    for lap in laps:
        summary = json.loads((lap.parent / "summary.json").read_text())
        runs[f"{summary['scenario']}/seed={summary['seed']}"] = {
            "dynamics_valid": {b: v.get("valid") for b, v in summary["realism"]["dynamics"].items()},
            "ego_crawl_nudges": summary["ego_crawl_nudges"], "physics_ok": summary["physics"]["ok"]}
    run("realism", *laps, "--against", work / "logs", "--out", work / "realism", "--overwrite")
    doc = json.loads((work / "realism" / "realism.json").read_text())
    against = doc["against"]
    names = list(against["judged"])
    rows, failures = [], []
    print(f"{len(names)} laps (rwd_loop, rde_loop seeds {seeds}, bmw_i3_60ah_calibrated, regen, driver "
          f"{args.driver}) against "
          f"{len(against['logs'])} trips; generate {generate_s:.0f} s")
    print("| figure | trips: min - max (IQR; median) | laps: min - max (median) | laps outside the range | "
          "median in the IQR |")
    print("| --- | --- | --- | --- | --- |")
    for figure, s in against["spread"].items():
        values = [against["judged"][n][figure]["value"] for n in names]
        known = [v for v in values if v is not None]
        outside = [n for n in names if against["judged"][n][figure]["within_range"] is False]
        median = statistics.median(known) if known else None
        in_iqr = None
        if figure in MEDIAN_TARGETS and median is not None and s["q25"] is not None:
            in_iqr = s["q25"] <= median <= s["q75"]
        failures += [f"{figure}: {n}" for n in outside] + ([f"{figure}: the laps' median"] if in_iqr is False else [])
        rows.append({"figure": figure, "label": s["label"], "unit": s["unit"], "trips": s, "laps": dict(zip(names, values)),
                     "outside_range": outside, "median": median, "median_in_iqr": in_iqr})
        if s["min"] is None:
            continue
        lap_text = f"{min(known):.3g} - {max(known):.3g} ({median:.3g})" if known else "n/a"
        print(f"| {s['label']} ({s['unit']}) | {s['min']:.3g} - {s['max']:.3g} ({s['q25']:.3g}-{s['q75']:.3g}; "
              f"{s['median']:.3g}) | {lap_text} | {len(outside)} of {len(names)} | "
              f"{'' if in_iqr is None else 'yes' if in_iqr else 'no'} |")
    distances = {n: against["safd_distance"][n]["all"] for n in names}
    floor = against["noise_floor"]
    print(f"SAFD distance to the pooled trips: {min(distances.values()):.3f} - {max(distances.values()):.3f}; the trips' "
          f"noise floor: halves {floor['halves']['all']:.3f}, one trip to the rest median "
          f"{floor['log_to_rest']['all']['median']:.3f} (max {floor['log_to_rest']['all']['max']:.3f})")
    invalid = [f"{n} {b}" for n, r in runs.items() for b, ok in r["dynamics_valid"].items() if ok is False]
    print(f"RDE dynamics (v·a_pos[95], RPA) invalid: {', '.join(invalid) or 'none'}; physics checks failed: "
          f"{[n for n, r in runs.items() if not r['physics_ok']] or 'none'}; EIDM crawls ended: "
          f"{sum(r['ego_crawl_nudges'] for r in runs.values())}")
    failures += [f"RDE dynamics invalid: {x}" for x in invalid]
    print("targets not met: " + ("none" if not failures else "; ".join(failures)))
    results = ROOT / "bench" / "results"
    results.mkdir(exist_ok=True)
    (results / "realism_logs.json").write_text(json.dumps(
        {"seeds": seeds, "driver": args.driver, "generate_s": generate_s, "figures": rows, "safd_distance": distances,
         "noise_floor": floor, "laps": runs,
         "targets_not_met": failures}, indent=2) + "\n")
    if tmp:
        tmp.cleanup()


if __name__ == "__main__":
    main()
