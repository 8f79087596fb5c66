"""Benchmark: how much of the calibrated i3's replay error is the logger's timing? (issue 25)

On the 32 measured BMW i3 trips of ../shared/measured/bmw_i3/ (TUM, Steinstraeter et al., IEEE
DataPort 2020, doi:10.21227/6jr9-5235, CC BY 4.0), imported with `evtorque log import`:

1. Channel against channel: at every torque ramp (|dT| > 10 Nm over 0.2 s, one per run of such
   samples, the car above 50 rad/s of motor speed, about 10 km/h), the whole-sample shift
   (-0.4..+0.4 s) that best aligns the logged battery power with the logged torque x motor speed
   over +-1 s (least squares with an offset). Both are of one drivetrain and physically
   simultaneous within milliseconds, so any shift is the logger's: it samples each CAN channel at
   0.1 s on its own.
2. Trip by trip: the slope of the logged drive torque on the replayed one (rows where the model
   drives with more than 20 Nm) and of the regeneration (below -20 Nm), with the fit each trip
   would get with its own two slopes: a drive mode with its own pedal map (the i3's ECO PRO)
   would show as a trip's own drive slope.

Prints both and writes bench/results/log_timing.json. The replay is of the shipped
bmw_i3_60ah_calibrated (fitted to all 32 trips): these are diagnostics of the data, not a test.

    .venv/bin/python bench/log_timing.py [--measured DIR] [--logs DIR] [--vehicle NAME|FILE]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from commands import evtorque as run  # bench/commands.py

ROOT = Path(__file__).resolve().parents[1]
RAMP_NM = 10.0          # a torque ramp: |T(t+0.1) - T(t-0.1)| above this
MOVING_RADPS = 50.0     # the motor above this (about 10 km/h on the i3)
WINDOW = 10             # samples either side of a ramp (+-1 s at 0.1 s)
SHIFTS = range(-4, 5)   # whole samples tried (+-0.4 s)
SLOPE_NM = 20.0         # rows where the model drives (regenerates) by more than this


def ramp_shifts(torque_nm: np.ndarray, omega_radps: np.ndarray, power_w: np.ndarray) -> list[int]:
    """The best shift (samples; > 0: the power lags) of each ramp of one segment."""
    mech = torque_nm * omega_radps
    flagged = np.flatnonzero(np.abs(torque_nm[2:] - torque_nm[:-2]) > RAMP_NM) + 1
    ramps = flagged[np.r_[True, np.diff(flagged) > 3]] if flagged.size else flagged
    out = []
    for i in ramps:
        lo, hi = i - WINDOW, i + WINDOW + 1
        if lo - max(SHIFTS) < 0 or hi + max(SHIFTS) > len(torque_nm) or omega_radps[i] < MOVING_RADPS:
            continue
        y = power_w[lo:hi]
        best = None
        for s in SHIFTS:
            x = mech[lo - s:hi - s]
            design = np.c_[x, np.ones_like(x)]
            coef = np.linalg.lstsq(design, y, rcond=None)[0]
            sse = float(np.sum((y - design @ coef) ** 2))
            if best is None or sse < best[0]:
                best = (sse, s)
        out.append(best[1])
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--measured", type=Path, default=ROOT.parent / "shared" / "measured" / "bmw_i3")
    ap.add_argument("--logs", type=Path, default=None, help="already imported logs (default: import into a temporary folder)")
    ap.add_argument("--vehicle", default="bmw_i3_60ah_calibrated")
    args = ap.parse_args()
    tmp = None
    logs_dir = args.logs
    if logs_dir is None:
        files = sorted(args.measured.glob("TripA*.csv.gz"))
        if not files:
            sys.exit(f"bench/log_timing.py: no TripA*.csv.gz in {args.measured}")
        tmp = tempfile.TemporaryDirectory()
        logs_dir = Path(tmp.name) / "logs"
        run("log", "import", *files, "--vehicle", "bmw_i3_60ah", "--out", logs_dir)
    from evtorque.ident.metrics import fit_pct
    from evtorque.pipeline.calibration.logs import read_measured_logs
    from evtorque.pipeline.calibration.replay import replay_log
    from evtorque.vehicle.parameters import load_vehicle_params

    shifts: list[int] = []
    for path in sorted(logs_dir.glob("*/dataset.parquet")):
        frame = pd.read_parquet(path, columns=["torque_nm", "omega_radps", "battery_power_w", "segment"])
        for _, seg in frame.groupby("segment"):
            power = seg["battery_power_w"].to_numpy(dtype=float)
            if len(seg) > 4 * WINDOW and np.isfinite(power).all():
                shifts += ramp_shifts(seg["torque_nm"].to_numpy(dtype=float), seg["omega_radps"].to_numpy(dtype=float),
                                      power)
    values, counts = np.unique(np.asarray(shifts) * 0.1, return_counts=True)
    shares = {f"{v:+.1f}": round(100.0 * float(c) / len(shifts), 2) for v, c in zip(values, counts)}
    std_s = float(np.std(np.asarray(shifts) * 0.1))
    print(f"battery power against torque x motor speed, {len(shifts)} ramps: shift std {std_s:.3f} s; "
          f"share of ramps by shift (s, %): {shares}")
    car = load_vehicle_params(args.vehicle)
    trips = {}
    for log in read_measured_logs(sorted(p.parent for p in logs_dir.glob("*/dataset.parquet")), car):
        r = replay_log(log, car)
        y, m = r["torque_nm"], r["torque_model_nm"]
        drive, regen = m > SLOPE_NM, m < -SLOPE_NM
        k_drive = float(np.sum(y[drive] * m[drive]) / np.sum(m[drive] ** 2))
        k_regen = float(np.sum(y[regen] * m[regen]) / np.sum(m[regen] ** 2))
        own = np.where(m > 0.0, k_drive * m, k_regen * m)
        trips[log.name] = {"drive_slope": round(k_drive, 4), "regen_slope": round(k_regen, 4),
                           "fit_pct": round(fit_pct(y, m), 3), "fit_own_slopes_pct": round(fit_pct(y, own), 3)}
    drive = [t["drive_slope"] for t in trips.values()]
    gain = statistics.median(t["fit_own_slopes_pct"] - t["fit_pct"] for t in trips.values())
    print(f"{args.vehicle} on {len(trips)} trips: drive slope {min(drive):.3f}-{max(drive):.3f}, regeneration slope "
          f"{min(t['regen_slope'] for t in trips.values()):.3f}-{max(t['regen_slope'] for t in trips.values()):.3f}; "
          f"each trip's own slopes would lift its fit by {gain:.2f} points (median)")
    results = ROOT / "bench" / "results"
    results.mkdir(exist_ok=True)
    (results / "log_timing.json").write_text(json.dumps(
        {"ramps": len(shifts), "shift_std_s": std_s, "shift_share_pct": shares, "vehicle": args.vehicle,
         "trips": trips, "median_fit_gain_own_slopes": gain}, indent=2) + "\n")
    if tmp:
        tmp.cleanup()


if __name__ == "__main__":
    main()
