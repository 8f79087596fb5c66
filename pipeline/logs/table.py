"""Logger exports read as they are: compressed or not, any usual text encoding and CSV dialect.

:func:`read_log_table` takes what data loggers and CAN tools write: gzip, bzip2 or xz compressed
or plain; UTF-8 (with or without a byte-order mark), UTF-16 with a mark, or Latin-1/cp1252 (the
degree sign of German exports); ``;``, ``,``, tab or ``|`` separators; decimal commas; a trailing
separator on some or all lines; CR-LF line ends; comment lines (``#``, ``//``) and blank lines
(anywhere); a row of units under the header. The file itself is only read, never
changed. Values stay as read (numbers where the column is numeric); choosing and converting the
columns is :mod:`pipeline.logs.signals`'s part.
"""

from __future__ import annotations

import bz2
import gzip
import io
import lzma
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from evtorque.pipeline.errors import InputError, check_input_file

SEPARATORS = (";", ",", "\t", "|")
_NUMBER = re.compile(r"^[+-]?(\d+([.,]\d*)?|[.,]\d+)([eE][+-]?\d+)?$")
_COMMA_DECIMAL = re.compile(r"^[+-]?\d*,\d+$")
_DOT_DECIMAL = re.compile(r"^[+-]?\d*\.\d+([eE][+-]?\d+)?$")
_EXPECTED = "expected a logger export (CSV text, optionally gzip/bzip2/xz compressed)"


@dataclass(frozen=True)
class LogTable:
    """A logger export as read.

    Attributes
    ----------
    path : Path
    header : list of str
        Column names as in the file (a repeated name as ``name#2``; an empty one as
        ``<column N>``); a unit row, if any, is in `units`.
    units : list of str or None
        The unit row under the header, where the file has one.
    frame : DataFrame
        One column per header name, rows in file order; numeric columns as float64.
    line_numbers : ndarray of shape (n_rows,), int
        The file's 1-based line number of each data row.
    dialect : dict
        ``compression``, ``encoding``, ``separator``, ``decimal``, ``trailing_separator``.
    """

    path: Path
    header: list[str]
    units: list[str] | None
    frame: pd.DataFrame
    line_numbers: np.ndarray
    dialect: dict

    def line(self, row: int) -> int:
        """The file's line number of data row `row` (0-based)."""
        return int(self.line_numbers[row])


def _decompress(path: Path, raw: bytes) -> tuple[bytes, str | None]:
    kinds = ((b"\x1f\x8b", "gzip", gzip.decompress), (b"BZh", "bzip2", bz2.decompress),
             (b"\xfd7zXZ\x00", "xz", lzma.decompress))
    for magic, name, decompress in kinds:
        if raw.startswith(magic):
            try:
                return decompress(raw), name
            except (OSError, EOFError, ValueError, lzma.LZMAError) as exc:
                raise InputError(f"{path}: a damaged {name} file ({type(exc).__name__}); {_EXPECTED}") from None
    if raw.startswith(b"PK\x03\x04"):
        raise InputError(f"{path}: a zip archive; {_EXPECTED} (unpack it first)")
    return raw, None


def _decode(path: Path, raw: bytes) -> tuple[str, str]:
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return raw.decode("utf-16"), "utf-16"
        except UnicodeDecodeError:
            raise InputError(f"{path}: UTF-16 byte-order mark but not UTF-16 text; {_EXPECTED}") from None
    if b"\x00" in raw[:65536]:
        raise InputError(f"{path}: binary data (NUL bytes), not text; {_EXPECTED}")
    try:
        return raw.decode("utf-8-sig"), "utf-8"
    except UnicodeDecodeError:
        pass
    try:
        return raw.decode("cp1252"), "cp1252"
    except UnicodeDecodeError:
        return raw.decode("latin-1"), "latin-1"


def _is_comment(line: str) -> bool:
    text = line.strip()
    return not text or text.startswith(("#", "//"))


def _separator(path: Path, header: str, sample: list[str]) -> str:
    """The candidate that splits the header into the most fields and the data lines alike."""
    best, best_n = None, 0
    for sep in SEPARATORS:
        n = header.count(sep)
        if n == 0:
            continue
        same = sum(abs(line.count(sep) - n) <= 1 for line in sample)
        if same >= 0.9 * len(sample) and n > best_n:
            best, best_n = sep, n
    if best is None:
        raise InputError(f"{path}: header {header.strip()[:60]!r} is not split by ';', ',', tab or '|' into "
                         f"the same columns as the rows below it; {_EXPECTED}")
    return best


def _decimal(cells: list[str], sep: str) -> str:
    if sep == ",":
        return "."
    comma = sum(bool(_COMMA_DECIMAL.match(c)) for c in cells)
    dot = sum(bool(_DOT_DECIMAL.match(c)) for c in cells)
    return "," if comma > 0 and dot == 0 else "."


def read_log_table(path) -> LogTable:
    """Read a logger export (see the module docstring for what is understood).

    Raises
    ------
    InputError
        One line naming the file (and the line where one is at fault): not a regular file, a
        damaged archive, binary data, no header, no separator, rows with more fields than the
        header, no data rows.
    """
    path = check_input_file(path, "a logger export (CSV text, optionally compressed)")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror}); {_EXPECTED}") from None
    raw, compression = _decompress(path, raw)
    text, encoding = _decode(path, raw)
    lines = text.splitlines()
    header_no = next((i for i, line in enumerate(lines) if not _is_comment(line)), None)
    if header_no is None:
        raise InputError(f"{path}: no header line (the file is empty or only comments); {_EXPECTED}")
    sample = [line for line in lines[header_no + 1:header_no + 200] if not _is_comment(line)]
    if not sample:
        raise InputError(f"{path}: a header and no data rows; {_EXPECTED} with at least two rows")
    sep = _separator(path, lines[header_no], sample)
    numbered = [(i + 1, line) for i, line in enumerate(lines[header_no + 1:], start=header_no + 1)
                if not _is_comment(line)]
    line_numbers = np.array([n for n, _ in numbered], dtype=np.int64)
    body = [lines[header_no]] + [line for _, line in numbered]
    header = [c.strip().strip('"').strip() for c in body[0].split(sep)]
    first = body[1].split(sep)
    units = None
    skip = 1
    if not any(_NUMBER.match(c.strip().strip('"')) for c in first) and any(c.strip() for c in first):
        units = [c.strip().strip('"').strip() for c in first]
        skip = 2
        line_numbers = line_numbers[1:]
    if len(body) <= skip:
        raise InputError(f"{path}: a header and no data rows; {_EXPECTED} with at least two rows")
    n_fields = max(line.count(sep) for line in body[skip:]) + 1
    header += [""] * (n_fields - len(header))  # rows longer than the header: a trailing separator
    if units is not None:
        units += [""] * (len(header) - len(units))
    data_cells = [c.strip().strip('"') for line in body[skip:skip + 200] for c in line.split(sep)]
    decimal = _decimal(data_cells, sep)
    names = _unique(header)
    try:
        frame = pd.read_csv(io.StringIO("\n".join(body[skip:])), sep=sep, decimal=decimal, header=None,
                            names=names, index_col=False, skip_blank_lines=False, skipinitialspace=True,
                            low_memory=False, quotechar='"', engine="c")
    except (pd.errors.ParserError, ValueError, MemoryError) as exc:
        raise InputError(f"{path}: cannot be parsed ({str(exc).splitlines()[0][:80]}); {_EXPECTED}") from None
    if len(frame) == 0:
        raise InputError(f"{path}: a header and no data rows; {_EXPECTED} with at least two rows")
    # columns without a name and without a value (a trailing separator) are dropped; a nameless
    # column with values stays (as "<column N>") for the user to see, and is used by no signal
    empty = [n for n, h in zip(names, header) if h == "" and frame[n].isna().all()]
    frame = frame.drop(columns=empty)
    trailing = bool(empty) or any(line.endswith(sep) for line in body[skip:skip + 200])
    if units is not None:
        units = [u for n, u in zip(names, units) if n not in empty]
    dialect = {"compression": compression, "encoding": encoding, "separator": sep, "decimal": decimal,
               "trailing_separator": bool(trailing), "unit_row": units is not None}
    return LogTable(path, list(frame.columns), units, frame, line_numbers, dialect)


def _unique(header: list[str]) -> list[str]:
    """Column keys for the frame: the header names, a repeated one as ``name#2`` (never merged)."""
    seen: dict[str, int] = {}
    out = []
    for i, name in enumerate(header):
        key = name or f"<column {i + 1}>"
        seen[key] = seen.get(key, 0) + 1
        out.append(key if seen[key] == 1 else f"{key}#{seen[key]}")
    return out
