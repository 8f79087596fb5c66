"""Import of measured drive cycles from CSV (see :func:`load_cycle_csv`)."""

from __future__ import annotations

import csv
import math
import re
from pathlib import Path

import numpy as np

from evtorque.pipeline.cycles.base import GRADE_MAX_PCT, SPEED_MAX_KMH, CycleTrace, check_sample_time
from evtorque.pipeline.errors import InputError, check_input_file
from evtorque.pipeline.limits import DURATION_MAX_S
from evtorque.vehicle.constants import MPS_PER_KMH, MPS_PER_MPH

# --------------------------------------------------------------------------------------------
# CSV import
# --------------------------------------------------------------------------------------------

_SPEED_UNITS = {
    "km/h": "km/h", "kmh": "km/h", "kph": "km/h", "kmph": "km/h", "km/hr": "km/h",
    "m/s": "m/s", "mps": "m/s", "m/sec": "m/s", "ms": "m/s",
    "mph": "mph", "mi/h": "mph",
}
_TO_MPS = {"km/h": MPS_PER_KMH, "m/s": 1.0, "mph": MPS_PER_MPH}
_TIME_UNITS = {"s": 1.0, "sec": 1.0, "secs": 1.0, "seconds": 1.0, "ms": 1e-3, "min": 60.0}
_GRADE_UNITS = {"%", "pct", "percent"}
_GRADE_ANGLE_UNITS = {"deg": "deg", "°": "deg", "degree": "deg", "degrees": "deg", "rad": "rad"}
_ALL_UNITS = set(_SPEED_UNITS) | set(_TIME_UNITS) | _GRADE_UNITS | set(_GRADE_ANGLE_UNITS)
_TIME_NAMES = {"t", "time", "zeit", "timestamp", "sec", "seconds"}
_SPEED_NAMES = {"v", "vx", "v_x", "speed", "velocity", "geschwindigkeit", "vehicle_speed"}
_GRADE_NAMES = ("grade", "slope", "gradient", "steigung")


def _split_header(header: str) -> tuple[str, str | None]:
    """'v [km/h]' -> ('v', 'km/h'); 'speed_kmh' -> ('speed', 'kmh'); 'time' -> ('time', None)."""
    text = header.strip()
    match = re.fullmatch(r"(.*?)\s*[\[\(\{]\s*([^\]\)\}]*?)\s*[\]\)\}]", text)
    if match:
        return match.group(1).strip().lower(), match.group(2).strip().lower()
    match = re.fullmatch(r"(.+?)[_\s]+([^_\s]+)", text)
    if match and match.group(2).lower() in _ALL_UNITS:
        return match.group(1).strip().lower(), match.group(2).lower()
    return text.lower(), None


def _role(header: str) -> str | None:
    base, unit = _split_header(header)
    # a speed or grade name counts unless its unit says otherwise ('engine speed [rpm]')
    if base in _TIME_NAMES:
        return "time"
    if (base in _SPEED_NAMES or "speed" in base or "velocity" in base) and (
            unit is None or unit in _SPEED_UNITS):
        return "speed"
    if any(word in base for word in _GRADE_NAMES):  # its unit is checked when it is used
        return "grade"
    if unit in _SPEED_UNITS and unit != "ms":
        return "speed"
    if unit in _TIME_UNITS and unit not in ("ms", "min"):
        return "time"
    return None


def _read_rows(path: Path) -> tuple[list[str], list[tuple[int, list[str]]], str]:
    """Header cells, data rows with their 1-based line numbers, and the separator."""
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror}); expected a CSV file") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = raw.decode("latin-1")  # spreadsheets often export cp1252/latin-1
    lines = text.splitlines()
    header_no = next((i for i, line in enumerate(lines)
                      if line.strip() and not line.lstrip().startswith("#")), None)
    if header_no is None:
        raise InputError(f"{path}: file is empty; expected a header line and at least two rows")
    header_line = lines[header_no]
    n_semi, n_comma = header_line.count(";"), header_line.count(",")
    if n_semi == 0 and n_comma == 0:
        raise InputError(f"{path}: line {header_no + 1}: header {header_line.strip()!r} has one "
                         "column; expected a time and a speed column separated by ',' or ';'")
    sep = ";" if n_semi >= n_comma else ","
    rows = []
    reader = csv.reader(lines[header_no:], delimiter=sep)
    for cells in reader:
        line_no = header_no + reader.line_num  # of the record's last line
        cells = [cell.strip() for cell in cells]
        if rows and (not any(cells) or cells[0].startswith("#")):
            continue
        rows.append((line_no, cells))
    header = [cell.strip().strip('"').strip() for cell in rows[0][1]]
    return header, rows[1:], sep


def _find_column(path: Path, header: list[str], wanted: str, what: str) -> int:
    key = wanted.strip().lower()
    exact = [i for i, h in enumerate(header) if h == wanted]
    loose = [i for i, h in enumerate(header) if key in (h.lower(), _split_header(h)[0])]
    found = exact or loose
    if len(found) != 1:
        problem = "no such column" if not found else "matches several columns"
        raise InputError(f"{path}: {what} {wanted!r}: {problem}; expected one of the columns "
                         f"{', '.join(repr(h) for h in header)}")
    return found[0]


def _auto_column(path: Path, header: list[str], role: str, taken: set[int], option: str):
    found = [i for i, h in enumerate(header) if i not in taken and _role(h) == role]
    if len(found) > 1:
        names = ", ".join(repr(header[i]) for i in found)
        raise InputError(f"{path}: several {role} columns ({names}); "
                         f"expected {option}= one of them")
    return found[0] if found else None


def _parse_number(path: Path, line_no: int, column: str, cell: str, sep: str) -> float:
    if cell == "":
        raise InputError(f"{_at(path, line_no, column)} empty cell; expected a number")
    try:
        value = float(cell)
    except ValueError:
        value = None
        if sep == ";" and cell.count(",") == 1 and "." not in cell:
            try:  # decimal comma, usual with ';' separated files
                value = float(cell.replace(",", "."))
            except ValueError:
                pass
        if value is None:
            raise InputError(f"{_at(path, line_no, column)} {cell[:40]!r} is not a number; "
                             "expected a number") from None
    if not math.isfinite(value):
        raise InputError(f"{_at(path, line_no, column)} {cell[:40]!r} is NaN or infinite; "
                         "expected a finite number")
    return value


def load_cycle_csv(path, *, time_column: str | None = None, speed_column: str | None = None,
                   unit: str | None = None, grade_column: str | None = None,
                   sample_time_s: float = 0.1) -> CycleTrace:
    """Import a measured drive cycle from a CSV file and resample it to an even grid.

    Lines that are blank or start with ``#`` are skipped; the first other line is the header.
    The separator (``,`` or ``;``) is read from the header; with ``;`` a decimal comma is
    accepted. Units come from the header (``v [km/h]``, ``speed (mph)``, ``speed_kmh``,
    ``t [s]``, ``time_ms``) or from ``unit``; time without a unit is in s.

    Parameters
    ----------
    path : str or Path
        The CSV file.
    time_column, speed_column : str, optional
        Column names (the full header or the name without its unit). By default the only
        column that looks like time (``t``, ``time``, ``... [s]``), or like speed (``v``,
        ``speed``, a speed unit), or the only remaining column.
    unit : {'km/h', 'm/s', 'mph'}, optional
        Unit of the speed column; required when the header gives none, must agree with it.
    grade_column : str, optional
        Road grade column in %. By default the only column named like grade or slope, if any;
        otherwise the road is flat (``grade_pct`` None).
    sample_time_s : float
        Step of the output grid in s, in (0, 1].

    Returns
    -------
    CycleTrace
        Time shifted to start at 0; speed resampled with shape-preserving piecewise cubic
        Hermite interpolation (PCHIP), hence no overshoot and no negative speed.

    Raises
    ------
    InputError
        One line naming the file, the line or column, and what was expected.
    """
    path = Path(path)
    check_sample_time(sample_time_s)
    if unit is not None and unit not in _TO_MPS:
        raise InputError(f"unit: {unit!r}; expected one of 'km/h', 'm/s', 'mph'")
    check_input_file(path, "a CSV file with a time and a speed column")
    header, rows, sep = _read_rows(path)

    i_time, i_speed, i_grade = _choose_columns(path, header, time_column, speed_column,
                                               grade_column)
    time_scale = _time_scale(path, header[i_time])
    speed_unit = _speed_unit(path, header[i_speed], unit)
    grade_unit = None
    if i_grade is not None:
        grade_unit = _split_header(header[i_grade])[1]
        if grade_unit is not None and grade_unit not in _GRADE_UNITS and grade_unit not in _GRADE_ANGLE_UNITS:
            raise InputError(f"{path}: column {header[i_grade]!r}: unit {grade_unit!r}; "
                             "expected a grade in % or an angle in deg or rad")

    if len(rows) < 2:
        raise InputError(f"{path}: {len(rows)} data row(s) after the header; "
                         "expected at least two")
    columns = [i for i in (i_time, i_speed, i_grade) if i is not None]
    values = np.empty((len(rows), len(columns)))
    for r, (line_no, cells) in enumerate(rows):
        if len(cells) <= max(columns):
            raise InputError(f"{path}: line {line_no}: {len(cells)} field(s); expected "
                             f"{len(header)} like the header (separator {sep!r})")
    stamps = _timestamps(path, header[i_time], [cells[i_time] for _, cells in rows])
    for r, (line_no, cells) in enumerate(rows):
        for c, i in enumerate(columns):
            if c == 0 and stamps is not None:
                values[r, 0] = stamps[r]
                continue
            values[r, c] = _parse_number(path, line_no, header[i], cells[i], sep)
    if stamps is not None:
        time_scale = 1.0
    line_nos = [line_no for line_no, _ in rows]
    t_s = values[:, 0] * time_scale
    speed = values[:, 1] * _TO_MPS[speed_unit]
    grade = values[:, 2] if i_grade is not None else None
    if grade is not None and grade_unit in _GRADE_ANGLE_UNITS:  # an angle: its tangent is the grade
        angle = np.radians(grade) if _GRADE_ANGLE_UNITS[grade_unit] == "deg" else grade
        values[:, 2] = grade = 100.0 * np.tan(np.clip(angle, -1.5, 1.5))

    _check_values(path, [header[i] for i in columns], line_nos, values, t_s, speed, speed_unit)
    from evtorque.pipeline.timegrid import check_cycle_time

    time_kind = check_cycle_time(t_s, f"{path}: column {header[i_time]!r}")

    span_s = t_s[-1] - t_s[0]
    if span_s > DURATION_MAX_S:
        r = _first(t_s - t_s[0] > DURATION_MAX_S)
        raise InputError(f"{_at(path, line_nos[r], header[i_time])} time {values[r, 0]:g} makes the cycle span "
                         f"{span_s:g} s; expected at most {DURATION_MAX_S:g} s (a day of driving; check the "
                         "time unit)")
    n = int(math.floor(span_s / sample_time_s + 1e-9)) + 1
    if n < 2:
        raise InputError(f"{path}: column {header[i_time]!r} spans {span_s:g} s; expected at "
                         f"least one sample_time_s ({sample_time_s:g} s)")
    grid = np.arange(n) * sample_time_s
    speed_grid = np.maximum(_pchip(t_s - t_s[0], speed, grid), 0.0)
    grade_grid = None if grade is None else _pchip(t_s - t_s[0], grade, grid)

    several = sum(_role(h) == "speed" for h in header) > 1
    name = f"{path.stem}:{header[i_speed]}" if several else path.stem
    steps = np.diff(t_s)
    metadata = {
        "kind": "csv",
        "official": None,  # unknown: whatever the file holds
        "file": str(path),
        "time_column": header[i_time],
        "speed_column": header[i_speed],
        "speed_unit": speed_unit,
        "grade_column": None if i_grade is None else header[i_grade],
        "separator": sep,
        "source_rows": len(rows),
        "source_sample_time_s": float(np.median(steps)),
        "source_evenly_spaced": bool(np.ptp(steps) <= 1e-6 * np.median(steps)),
        "source_time_offset_s": float(t_s[0]),
        "sample_time_s": float(sample_time_s),
        "resampling": "pchip",
        "time_kind": time_kind,
        "time_timestamps": stamps is not None,
        "notes": _unused_notes(header, {i_time, i_speed, i_grade}),
    }
    return CycleTrace(name, grid, speed_grid, grade_grid, metadata)


def _timestamps(path: Path, header: str, cells: list[str]):
    """Seconds from the first row if the time column holds timestamps (ISO 8601), else None."""
    if not cells or not any(c and not _is_number(c) for c in cells[:5]):
        return None
    from evtorque.pipeline.timegrid import seconds_from_cells

    unit = _split_header(header)[1]
    if unit is not None and unit in _TIME_UNITS:
        return None  # numbers in a unit: bad cells are named by the number parser
    seconds, how = seconds_from_cells(cells, None, f"{path}: column {header!r}")
    return seconds if how == "timestamps" else None


def _is_number(cell: str) -> bool:
    try:
        float(cell.replace(",", "."))
        return True
    except ValueError:
        return False


def _unused_notes(header: list[str], used: set) -> list[str]:
    """Columns that look like a time, a speed or a grade but are not used: said, not silently left out."""
    notes = []
    for i, h in enumerate(header):
        if i in used or not h:
            continue
        role = _role(h)
        if role is not None:
            notes.append(f"column {h!r} looks like a {role} but is not used (see --{role}-column)")
    return notes


def _choose_columns(path: Path, header: list[str], time_column, speed_column, grade_column):
    """Indices of the time, speed and grade (or None) columns, given by name or detected."""
    if time_column is not None:
        i_time = _find_column(path, header, time_column, "time_column")
    else:
        i_time = _auto_column(path, header, "time", set(), "time_column")
        if i_time is None:
            raise InputError(f"{path}: no time column among {', '.join(map(repr, header))}; "
                             "expected a column named like 't', 'time' or 't [s]', "
                             "or time_column=")
    if speed_column is not None:
        i_speed = _find_column(path, header, speed_column, "speed_column")
    else:
        i_speed = _auto_column(path, header, "speed", {i_time}, "speed_column")
        if i_speed is None:
            others = [i for i in range(len(header)) if i != i_time and _role(header[i]) is None
                      and header[i]]
            if len(others) != 1:
                raise InputError(f"{path}: no speed column among {', '.join(map(repr, header))}; "
                                 "expected a column named like 'v', 'speed' or 'v [km/h]', "
                                 "or speed_column=")
            i_speed = others[0]
    if grade_column is not None:
        i_grade = _find_column(path, header, grade_column, "grade_column")
    else:
        i_grade = _auto_column(path, header, "grade", {i_time, i_speed}, "grade_column")
    if i_speed == i_time or (i_grade is not None and i_grade in (i_time, i_speed)):
        raise InputError(f"{path}: column {header[i_speed if i_speed == i_time else i_grade]!r} "
                         "chosen for two roles; expected distinct time, speed and grade columns")
    return i_time, i_speed, i_grade


def _time_scale(path: Path, header: str) -> float:
    unit = _split_header(header)[1]
    if unit is None:
        return 1.0
    if unit not in _TIME_UNITS:
        raise InputError(f"{path}: column {header!r}: unit {unit!r}; "
                         "expected time in s, ms or min")
    return _TIME_UNITS[unit]


def _speed_unit(path: Path, header: str, unit: str | None) -> str:
    found = _split_header(header)[1]
    if found is not None and found not in _SPEED_UNITS:
        raise InputError(f"{path}: column {header!r}: unit {found!r}; expected km/h, m/s or mph")
    found = None if found is None else _SPEED_UNITS[found]
    if found is not None and unit is not None and found != unit:
        raise InputError(f"{path}: column {header!r} is in {found} but unit={unit!r}; "
                         "expected them to agree")
    if found is None and unit is None:
        raise InputError(f"{path}: column {header!r} gives no speed unit; expected one in the "
                         "header (e.g. 'v [km/h]') or unit='km/h', 'm/s' or 'mph'")
    return found or unit


def _check_values(path, names, line_nos, values, t_s, speed, speed_unit) -> None:
    """Time strictly increasing, speed in 0..300 km/h, grade within +-50 %; raw values shown."""
    raw_t, raw_v = values[:, 0], values[:, 1]
    r = _first(np.diff(t_s) <= 0.0) + 1
    if r:
        raise InputError(f"{_at(path, line_nos[r], names[0])} time {raw_t[r]:g} is not "
                         f"later than {raw_t[r - 1]:g} on line {line_nos[r - 1]}; expected "
                         "strictly increasing time")
    r = _first(speed < 0.0)
    if r >= 0:
        raise InputError(f"{_at(path, line_nos[r], names[1])} speed {raw_v[r]:g} "
                         f"{speed_unit} is negative; expected a speed >= 0")
    r = _first(speed > SPEED_MAX_KMH * MPS_PER_KMH * (1.0 + 1e-12))
    if r >= 0:
        raise InputError(f"{_at(path, line_nos[r], names[1])} speed {raw_v[r]:g} "
                         f"{speed_unit} is above {SPEED_MAX_KMH:.0f} km/h; expected a road "
                         "vehicle speed (check the unit)")
    grade = values[:, 2] if len(names) > 2 else None
    r = -1 if grade is None else _first(np.abs(grade) > GRADE_MAX_PCT)
    if r >= 0:
        raise InputError(f"{_at(path, line_nos[r], names[2])} grade {grade[r]:g} % is "
                         f"steeper than {GRADE_MAX_PCT:.0f} %; expected a road grade in %")


def _at(path: Path, line_no: int, column: str) -> str:
    return f"{path}: line {line_no}, column {column!r}:"


def _first(bad: np.ndarray) -> int:
    """Index of the first True, or -1."""
    return int(np.argmax(bad)) if np.any(bad) else -1


def _pchip(x: np.ndarray, y: np.ndarray, x_new: np.ndarray) -> np.ndarray:
    """Shape-preserving piecewise cubic Hermite interpolation.

    Slopes by the weighted harmonic mean of Fritsch & Butland (1984), zero at local extrema,
    and the shape-preserving three-point end slopes of Moler, "Numerical Computing with
    MATLAB" (2004), ch. 3. The interpolant is monotone wherever the data are, so it never
    leaves the range of neighbouring samples (no overshoot, no negative speed).

    Parameters
    ----------
    x : ndarray of shape (n,), strictly increasing
    y : ndarray of shape (n,)
    x_new : ndarray of shape (m,), within [x[0], x[-1]]

    Returns
    -------
    ndarray of shape (m,)
    """
    h = np.diff(x)
    delta = np.diff(y) / h
    d = np.zeros_like(y)
    if y.size == 2:
        d[:] = delta[0]
    else:
        w1, w2 = 2.0 * h[1:] + h[:-1], h[1:] + 2.0 * h[:-1]
        same_sign = delta[:-1] * delta[1:] > 0.0
        with np.errstate(divide="ignore", invalid="ignore"):
            harmonic = (w1 + w2) / (w1 / delta[:-1] + w2 / delta[1:])
        d[1:-1] = np.where(same_sign, harmonic, 0.0)
        d[0] = _end_slope(h[0], h[1], delta[0], delta[1])
        d[-1] = _end_slope(h[-1], h[-2], delta[-1], delta[-2])
    k = np.clip(np.searchsorted(x, x_new, side="right") - 1, 0, x.size - 2)
    s = (x_new - x[k]) / h[k]
    h00, h10 = (1.0 + 2.0 * s) * (1.0 - s) ** 2, s * (1.0 - s) ** 2
    h01, h11 = s * s * (3.0 - 2.0 * s), s * s * (s - 1.0)
    return h00 * y[k] + h10 * h[k] * d[k] + h01 * y[k + 1] + h11 * h[k] * d[k + 1]


def _end_slope(h0: float, h1: float, delta0: float, delta1: float) -> float:
    d = ((2.0 * h0 + h1) * delta0 - h0 * delta1) / (h0 + h1)
    if np.sign(d) != np.sign(delta0):
        return 0.0
    if np.sign(delta0) != np.sign(delta1) and abs(d) > abs(3.0 * delta0):
        return 3.0 * delta0
    return d
