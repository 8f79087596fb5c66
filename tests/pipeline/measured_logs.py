"""Logger exports of a known car for the log-import and calibration tests.

`synthetic_car` is the i3 file with a known one-pedal map, pedal delay and slow path;
`drive_log` drives it over an Artemis-style cycle on a rolling road with evtorque's own driver
and writes what a data logger would: the TUM export's layout (semicolons, Latin-1 with the degree
sign, units in brackets, gzip) or other dialects, with faults put in on purpose. What the car
really is, is known, so the import's cuts and the calibration's values can be checked.
"""

from __future__ import annotations

import dataclasses
import gzip
from pathlib import Path

import numpy as np

from evtorque.pipeline.cycles import artemis_cycle
from evtorque.vehicle import RouteProfile, battery_state, load_vehicle_params, simulate_drive

PEDAL_KNOTS = (0.0, 10.0, 25.0, 35.0, 50.0, 70.0, 100.0)
SPEED_KNOTS_MPS = (0.0, 5.0, 15.0, 30.0, 42.0)


def synthetic_car(**changes):
    """The i3 file with a known measured map (torque rising with the pedal, falling with speed;
    -80 Nm lift-off regeneration at speed), a 0.1 s pedal delay, a 25 % slow path and a charge
    ceiling of 4.1 V a cell (at 90 % SOC it holds regeneration to about 9 kW)."""
    base = load_vehicle_params("bmw_i3_60ah")
    rows = []
    for p in PEDAL_KNOTS:
        row = []
        for v in SPEED_KNOTS_MPS:
            regen = -80.0 * min(v / 5.0, 1.0) * max(0.0, 1.0 - p / 25.0)
            drive = 250.0 * max(0.0, (p - 25.0) / 75.0) ** 1.3 * (1.0 / (1.0 + v / 25.0))
            row.append(round(regen + drive, 3))
        rows.append(tuple(row))
    kw = dict(vcu_map_pedal_pct=PEDAL_KNOTS, vcu_map_speed_mps=SPEED_KNOTS_MPS, vcu_map_torque_nm=tuple(rows),
              vcu_delay_s=0.1, vcu_slow_share=0.25, vcu_slow_time_constant_s=0.7, vcu_antijerk_time_constant_s=0.05,
              vcu_tip_in_rate_nm_per_s=20000.0, vcu_tip_out_rate_nm_per_s=20000.0, vcu_lash_torque_nm=0.0,
              mass_kg=1400.0, rolling_resist_coef=0.012, drag_coef=0.25, battery_cell_voltage_max_v=4.1)
    kw.update(changes)
    return dataclasses.replace(base, name="synthetic_i3", **kw)


def drive_log(car, *, cycle: str = "artemis-urban", seed: int = 0, duration_s: float | None = None,
              grade_amplitude_pct: float = 3.0) -> dict[str, np.ndarray]:
    """Drive `car` over a cycle on a road with a sine grade; the channels a logger records."""
    tr = artemis_cycle(cycle, seed=seed)
    t, v = tr.t_s, tr.speed_mps
    if duration_s is not None:
        keep = t <= duration_s
        t, v = t[keep], v[keep]
    length = float(np.sum(v) * 0.1) + 2000.0
    s = np.arange(0.0, length, 10.0)
    grade = grade_amplitude_pct * np.sin(2 * np.pi * s / 1500.0)
    elev = 500.0 + np.concatenate([[0.0], np.cumsum(grade[:-1] / 100.0 * 10.0)])
    out = simulate_drive(t, v, RouteProfile(s, grade, elev), vehicle=car)
    rng = np.random.default_rng(seed)
    accel = np.gradient(out["vx_mps"], 0.1) + 9.81 * np.sin(np.arctan(out["grade_pct"] / 100.0))
    voltage = battery_state(out["soc_pct"], out["omega_radps"], out["battery_power_w"], car)["terminal_voltage_v"]
    return {"t": out["t_s"], "v_kmh": np.round(out["vx_mps"] * 3.6, 2), "pedal": np.round(out["pedal_pct"], 2),
            "torque": np.round(out["torque_nm"] + rng.normal(0.0, 0.3, t.size), 2),
            "elevation": np.round(out["elevation_m"], 2), "accel": np.round(accel, 2),
            "voltage": np.round(voltage, 2), "current": np.round(-out["battery_power_w"] / voltage, 2),
            "soc": np.round(out["soc_pct"], 1), "grade_true": out["grade_pct"]}


TUM_HEADER = ["Time [s]", "Velocity [km/h]", "Elevation [m]", "Throttle [%]", "Motor Torque [Nm]",
              "Longitudinal Acceleration [m/s^2]", "Regenerative Braking Signal ", "Battery Voltage [V]",
              "Battery Current [A]", "Battery Temperature [°C]", "SoC [%]"]


def write_tum(path: Path, log: dict[str, np.ndarray], *, trailing: bool = False, compress: bool = True) -> Path:
    """The TUM export's layout: ';', Latin-1, units in brackets, CR-LF, gzip."""
    cols = [log["t"], log["v_kmh"], log["elevation"], log["pedal"], log["torque"], log["accel"],
            np.zeros(len(log["t"])), log["voltage"], log["current"], np.full(len(log["t"]), 21.0), log["soc"]]
    lines = [";".join(TUM_HEADER)]
    for row in zip(*cols):
        lines.append(";".join(f"{x:.10g}" for x in row) + (";" if trailing else ""))
    data = ("\r\n".join(lines) + "\r\n").encode("latin-1")
    path.write_bytes(gzip.compress(data, mtime=0) if compress else data)
    return path


def write_other(path: Path, log: dict[str, np.ndarray]) -> Path:
    """Another logger: commas, a UTF-8 byte-order mark, other names, time in ms, speed in m/s."""
    lines = ["# exported by SomeLogger 2.1", "timestamp_ms,vehicle_speed [m/s],accelerator_pedal [%],"
             "motor_torque [Nm],altitude [m]"]
    for t, v, p, tq, z in zip(log["t"], log["v_kmh"], log["pedal"], log["torque"], log["elevation"]):
        lines.append(f"{t * 1000:.0f},{v / 3.6:.4f},{p:.2f},{tq:.2f},{z:.2f}")
    path.write_bytes(b"\xef\xbb\xbf" + "\n".join(lines).encode("utf-8"))
    return path


def write_german(path: Path, log: dict[str, np.ndarray]) -> Path:
    """A German export: tab-separated, decimal commas, a unit row under the header, cp1252."""
    lines = ["Zeit\tGeschwindigkeit\tFahrpedal\tDrehmoment\tHöhe", "s\tkm/h\t%\tNm\tm"]
    for t, v, p, tq, z in zip(log["t"], log["v_kmh"], log["pedal"], log["torque"], log["elevation"]):
        lines.append("\t".join(f"{x:.2f}".replace(".", ",") for x in (t, v, p, tq, z)))
    path.write_bytes("\n".join(lines).encode("cp1252"))
    return path
