"""The signals of a logger export, found by name and unit and converted to SI.

Each *role* (time, vehicle speed, accelerator pedal, motor torque, ...) has names it goes by in
logger exports (English and German, with or without underscores) and the units it may come in.
A column is taken for a role when its name (without the unit) is one of the role's names; where
several columns could be the role, the one whose name comes first in the role's list wins, and
two equally good ones are refused by name. Every choice can be overridden (``--column
ROLE=NAME``; ``--unit ROLE=UNIT`` for a column whose header has no unit). A known unit is
converted, an unknown one is refused by name; a column that looks like a speed, a time or a grade
but is used by no role is named in the notes, so a user sees what was left out.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.logs.table import LogTable
from evtorque.pipeline.timegrid import TIME_UNITS_S, seconds_from_cells
from evtorque.vehicle.constants import GRAVITY_MPS2, MPS_PER_KMH, MPS_PER_MPH, RADPS_PER_RPM


@dataclass(frozen=True)
class Role:
    """What a signal is: its dataset name, the names and units it goes by, and its SI unit."""

    key: str
    column: str  # the dataset column it becomes (SI unit in the name)
    names: tuple[str, ...]  # exact base names in order of preference
    units: dict[str, float]  # unit (lower case) -> factor to the SI unit; "" = no unit given
    required: bool = False
    words: tuple[str, ...] = ()  # a base name holding one of these is a looser match (ties refused)
    convert: str | None = None  # a non-linear conversion ("grade", "temperature")


_PCT = {"%": 1.0, "pct": 1.0, "percent": 1.0, "": 1.0}
_DIMLESS = {"": 1.0, "-": 1.0, "1": 1.0}
ROLES: dict[str, Role] = {r.key: r for r in (
    Role("time", "t_s", ("time", "t", "zeit", "timestamp", "time stamp", "elapsed time", "time s"),
         {**TIME_UNITS_S, "": 1.0}, required=True),
    Role("speed", "vx_mps", ("velocity", "vehicle speed", "speed", "v", "vx", "v x", "geschwindigkeit",
                             "fahrzeuggeschwindigkeit", "vehicle velocity", "ground speed"),
         {"km/h": MPS_PER_KMH, "kmh": MPS_PER_KMH, "kph": MPS_PER_KMH, "km/hr": MPS_PER_KMH,
          "m/s": 1.0, "mps": 1.0, "mph": MPS_PER_MPH, "mi/h": MPS_PER_MPH}, required=True,
         words=("velocity", "vehicle speed")),
    Role("pedal", "pedal_pct", ("throttle", "accelerator pedal", "accelerator", "accelerator pedal position",
                                "pedal", "accel pedal", "gas pedal", "app", "fahrpedal", "gaspedal",
                                "pedal position", "throttle position"),
         _PCT, required=True, words=("throttle", "accelerator")),
    Role("torque", "torque_nm", ("motor torque", "torque", "drehmoment", "motormoment", "e motor torque",
                                 "motor moment", "em torque", "actual torque"),
         {"nm": 1.0, "n m": 1.0, "n*m": 1.0, "n.m": 1.0, "knm": 1000.0, "lbft": 1.3558179,
          "lb ft": 1.3558179, "lb-ft": 1.3558179, "ft lb": 1.3558179, "": 1.0}, required=True,
         words=("motor torque",)),
    Role("brake", "brake_pct", ("brake pedal", "brake", "brake pedal position", "bremspedal"), _PCT),
    Role("motor_speed", "omega_radps", ("motor speed", "motor rpm", "e motor speed", "motordrehzahl",
                                        "drehzahl", "rotor speed", "em speed"),
         {"rpm": RADPS_PER_RPM, "1/min": RADPS_PER_RPM, "u/min": RADPS_PER_RPM, "min-1": RADPS_PER_RPM,
          "rad/s": 1.0}),
    Role("elevation", "elevation_m", ("elevation", "altitude", "height", "alt", "hoehe", "höhe",
                                      "gps altitude", "gps elevation"),
         {"m": 1.0, "ft": 0.3048, "": 1.0}),
    Role("grade", "grade_pct", ("grade", "slope", "gradient", "road grade", "steigung", "road slope"),
         {"%": 1.0, "pct": 1.0, "deg": math.nan, "°": math.nan, "rad": math.nan, "": 1.0}, convert="grade"),
    Role("accel", "accel_mps2", ("longitudinal acceleration", "acceleration", "ax", "a x", "accel",
                                 "long acceleration", "längsbeschleunigung", "laengsbeschleunigung"),
         {"m/s^2": 1.0, "m/s2": 1.0, "m/s²": 1.0, "m/s/s": 1.0, "g": GRAVITY_MPS2}),
    Role("voltage", "battery_voltage_v", ("battery voltage", "hv battery voltage", "pack voltage",
                                          "hv voltage", "batteriespannung"),
         {"v": 1.0, "mv": 1e-3, "kv": 1e3}),
    Role("current", "battery_current_a", ("battery current", "hv battery current", "pack current",
                                          "hv current", "batteriestrom"),
         {"a": 1.0, "ma": 1e-3, "ka": 1e3}),
    Role("soc", "soc_pct", ("soc", "state of charge", "battery soc", "ladezustand"), _PCT),
    Role("battery_power", "battery_power_w", ("battery power", "hv power", "pack power"),
         {"w": 1.0, "kw": 1e3}),
    Role("heating_power", "heating_power_w", ("heating power can", "heating power", "heater power"),
         {"w": 1.0, "kw": 1e3}),
    Role("aircon_power", "aircon_power_w", ("aircon power", "air conditioning power", "ac power",
                                            "a/c power", "compressor power"),
         {"w": 1.0, "kw": 1e3}),
    Role("distance", "log_distance_m", ("distance", "odometer", "odo", "trip distance", "strecke"),
         {"m": 1.0, "km": 1000.0, "mi": 1609.344}),
)}
# a column named like these but used by no role is worth a note (it may be the one meant)
_NOTABLE = {"speed": "a speed", "velocity": "a speed", "time": "a time", "grade": "a grade",
            "slope": "a grade", "pedal": "a pedal", "torque": "a torque"}


def split_name(header: str) -> tuple[str, str | None]:
    """'Velocity [km/h]' -> ('velocity', 'km/h'); 'speed_kmh' -> ('speed', 'kmh');
    'max. SoC [%)' -> ('max soc', '%'); 'Time' -> ('time', None)."""
    text = header.strip()
    match = re.fullmatch(r"(.*?)\s*[\[\(\{]\s*([^\]\)\}]*?)\s*[\]\)\}]\s*(#\d+)?", text)
    unit = None
    if match:
        text, unit = match.group(1), match.group(2).strip().lower()
    else:
        tail = re.fullmatch(r"(.+?)[_\s]+([A-Za-z/%°^0-9²]+)", text)
        known = {u for role in ROLES.values() for u in role.units if u}
        if tail and tail.group(2).lower() in known and tail.group(2).lower() not in ("v", "t", "a", "g"):
            text, unit = tail.group(1), tail.group(2).lower()
    base = re.sub(r"[^0-9a-zäöüß/ ]+", " ", text.lower().replace("_", " ").replace("-", " "))
    return " ".join(base.split()), unit


@dataclass(frozen=True)
class Signal:
    """One converted signal: values in the role's SI unit and where they came from."""

    role: str
    column: str  # the log's column
    unit: str | None  # as given (header or --unit)
    values: np.ndarray  # float64, NaN where a cell was empty or not a number
    bad_cells: int  # cells that were not numbers (now NaN)
    first_bad_row: int | None


@dataclass
class SignalSet:
    """The signals chosen from one log, with the notes on what was left out."""

    signals: dict[str, Signal]
    notes: list[str] = field(default_factory=list)
    time_how: str = "s"

    def __getitem__(self, role: str) -> np.ndarray:
        return self.signals[role].values

    def __contains__(self, role: str) -> bool:
        return role in self.signals

    def mapping(self) -> dict[str, dict]:
        """role -> {column, unit, dataset column} (JSON-ready)."""
        return {k: {"column": s.column, "unit": s.unit, "dataset_column": ROLES[k].column,
                    "bad_cells": s.bad_cells} for k, s in self.signals.items()}


def parse_assignments(items, what: str) -> dict[str, str]:
    """``["pedal=Throttle [%]", ...]`` -> ``{"pedal": "Throttle [%]"}``; InputError for a bad item."""
    out: dict[str, str] = {}
    for item in items or []:
        key, sep, value = str(item).partition("=")
        key = key.strip()
        if not sep or not key or not value.strip():
            raise InputError(f"{what} {item!r}: expected ROLE=VALUE, e.g. pedal=\"Throttle [%]\"")
        if key not in ROLES:
            raise InputError(f"{what} {item!r}: unknown role {key!r}; expected one of {', '.join(ROLES)}")
        if key in out:
            raise InputError(f"{what} {item!r}: role {key!r} given twice; expected each role once")
        out[key] = value.strip()
    return out


def choose_signals(table: LogTable, *, columns: dict[str, str] | None = None,
                   units: dict[str, str] | None = None) -> SignalSet:
    """Find every role's column in `table` (or take it from `columns`) and convert it.

    Raises
    ------
    InputError
        A required role (time, speed, pedal, torque) not found, a role two columns fit equally,
        an override naming no column, a unit that is not the role's, a column with no numbers.
    """
    columns, units = dict(columns or {}), dict(units or {})
    path = table.path
    parsed = {h: split_name(h) for h in table.header}
    chosen: dict[str, str] = {}
    for key, name in columns.items():
        matches = [h for h in table.header if h == name] or [h for h in table.header
                                                             if parsed[h][0] == split_name(name)[0]]
        if len(matches) != 1:
            problem = "no such column" if not matches else f"matches {len(matches)} columns"
            raise InputError(f"{path}: --column {key}={name!r}: {problem}; expected one of "
                             f"{', '.join(repr(h) for h in table.header)}")
        chosen[key] = matches[0]
    taken = set(chosen.values())
    for key, role in ROLES.items():
        if key in chosen:
            continue
        found = _find(path, table.header, parsed, role, taken)
        if found is not None:
            chosen[key] = found
            taken.add(found)
    missing = [k for k, r in ROLES.items() if r.required and k not in chosen]
    if missing:
        role = ROLES[missing[0]]
        named = [h for h in table.header if parsed[h][0] in role.names and h not in taken]
        if named:
            unit = parsed[named[0]][1]
            raise InputError(f"{path}: column {named[0]!r} is named like the {missing[0]} but its unit {unit!r} is not "
                             f"a {missing[0]}'s; expected one of {', '.join(repr(u) for u in role.units if u)} "
                             f"(or --column {missing[0]}=NAME for another column)")
        raise InputError(f"{path}: no {missing[0]} column among {', '.join(repr(h) for h in table.header)}; "
                         f"expected one named like {', '.join(repr(n) for n in role.names[:3])}, or "
                         f"--column {missing[0]}=NAME")
    signals: dict[str, Signal] = {}
    notes: list[str] = []
    time_how = "s"
    row_units = dict(zip(table.header, table.units)) if table.units else {}
    for key, header in chosen.items():
        unit = units.get(key) or parsed[header][1] or (row_units.get(header) or None)
        if key == "time":
            seconds, time_how = seconds_from_cells(table.frame[header], unit, f"{path}: column {header!r}")
            signals[key] = Signal(key, header, unit, seconds, 0, None)
            continue
        signals[key] = _convert(table, header, ROLES[key], unit)
    for key in units:
        if key not in chosen:
            raise InputError(f"{path}: --unit {key}={units[key]!r}: no {key} column in the file; expected a "
                             "unit for a column that is there")
    for header in table.header:
        base = parsed[header][0]
        if header in taken:
            continue
        hit = next((what for word, what in _NOTABLE.items() if word in base.split()), None)
        if hit:
            notes.append(f"column {header!r} looks like {hit} but is not used (see --column)")
    return SignalSet(signals, notes, time_how)


def _find(path, header, parsed, role: Role, taken) -> str | None:
    for name in role.names:
        exact = [h for h in header if h not in taken and parsed[h][0] == name and _unit_fits(role, parsed[h][1])]
        if len(exact) == 1:
            return exact[0]
        if len(exact) > 1:
            raise InputError(f"{path}: columns {', '.join(repr(h) for h in exact)} could each be the "
                             f"{role.key}; expected --column {role.key}=NAME to choose one")
    loose = [h for h in header if h not in taken and any(w in parsed[h][0] for w in role.words)
             and parsed[h][1] is not None and parsed[h][1] in role.units and parsed[h][1] != ""]
    if len(loose) == 1:
        return loose[0]
    if len(loose) > 1:
        raise InputError(f"{path}: columns {', '.join(repr(h) for h in loose)} could each be the "
                         f"{role.key}; expected --column {role.key}=NAME to choose one")
    return None


def _unit_fits(role: Role, unit: str | None) -> bool:
    """A name match counts unless its unit belongs to another kind ('motor speed [rpm]' is no speed)."""
    return unit is None or unit in role.units or not any(unit in r.units for r in ROLES.values() if r is not role)


def _convert(table: LogTable, header: str, role: Role, unit: str | None) -> Signal:
    path = table.path
    key = (unit or "").lower()
    if key not in role.units:
        given = "no unit" if not key else f"unit {unit!r}"
        raise InputError(f"{path}: column {header!r} ({role.key}): {given}; expected one of "
                         f"{', '.join(repr(u) for u in role.units if u) or 'none'} "
                         f"(--unit {role.key}=UNIT names it)")
    raw = table.frame[header]
    if pd.api.types.is_bool_dtype(raw.dtype) or _booleans(raw):
        raise InputError(f"{path}: column {header!r} ({role.key}) holds true/false values; expected numbers "
                         f"in {unit or 'the role unit'}")
    values = pd.to_numeric(raw, errors="coerce").to_numpy(dtype=float, copy=True)
    text_cells = raw.notna().to_numpy() & np.isnan(values)
    infinite = np.isinf(values)
    values[infinite] = np.nan
    bad = text_cells | infinite
    if np.isnan(values).all():
        raise InputError(f"{path}: column {header!r} ({role.key}) has no numbers; expected numbers in "
                         f"{unit or 'the role unit'}")
    if role.convert == "grade":
        values = _grade_pct(values, key)
    else:
        values = values * role.units[key]
    first_bad = int(np.argmax(bad)) if bad.any() else None
    return Signal(role.key, header, unit, values, int(bad.sum()), first_bad)


def _booleans(raw: pd.Series) -> bool:
    if raw.dtype != object:
        return False
    sample = raw.dropna().astype(str).str.strip().str.lower().head(1000)
    return len(sample) > 0 and sample.isin(["true", "false", "yes", "no", "on", "off"]).all()


def _grade_pct(values: np.ndarray, unit: str) -> np.ndarray:
    if unit in ("deg", "°"):
        return 100.0 * np.tan(np.radians(values))
    if unit == "rad":
        return 100.0 * np.tan(values)
    return values
