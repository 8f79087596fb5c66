"""TOML files evtorque writes: tomli-w writes the values, comment lines go where people read them.

The one TOML writer of the project: vehicle files (`vehicle.parameters.vehicle_params_toml`) and
the scenario.toml of ``scenario new`` and ``scenario import`` (pipeline/, which may import from
vehicle/, not the other way). A hand-made writer before it wrote invalid TOML for characters
outside the Basic Multilingual Plane (JSON's surrogate-pair escapes): ``scenario new
"emoji_😀loop"`` could not read its own file back. `read_toml` is the one reader: vehicle,
driver and scenario files, each unreadable one refused in one line naming it.
"""

from __future__ import annotations

import re
from typing import Mapping, Sequence

import tomli_w

_HEADER = re.compile(r"\[\[?([A-Za-z0-9_.-]+)\]\]?")
_KEY = re.compile(r"([A-Za-z0-9_-]+) = ")
LINE_MAX = 100  # the longest line an array is joined into (tomli-w's own limit for inline tables)


def toml_document(doc: Mapping, *, comments: Mapping[str, Sequence[str]] | None = None,
                  notes: Mapping[tuple[str, str], str] | None = None) -> str:
    """`doc` (nested tables as dicts) as TOML text written by tomli-w, with comments.

    Parameters
    ----------
    doc : mapping
        The document; keys in the order they are written (tomli-w writes a table's plain keys
        before its sub-tables).
    comments : mapping of table name to lines, optional
        Comment lines (without ``#``) put under the table's header line; ``""`` for the lines at
        the top of the file, ``"surface.peak_friction"`` for a sub-table.
    notes : mapping of (table name, key) to text, optional
        A comment at the end of the key's first line (``""``: a top-level key), e.g. where the
        value comes from.
    """
    comments, notes = comments or {}, notes or {}
    lines = [_comment(c) for c in comments.get("", ())]
    table = ""
    for line in _compact_arrays(tomli_w.dumps(doc).splitlines()):
        header = _HEADER.fullmatch(line)
        key = _KEY.match(line)
        if key and (table, key.group(1)) in notes:
            line += "  " + _comment(notes[table, key.group(1)])
        lines.append(line)
        if header:  # array elements and continuation lines are indented; a header starts the line
            table = header.group(1)
            lines += [_comment(c) for c in comments.get(table, ())]
    return "\n".join(lines) + "\n"


def _compact_arrays(lines: list[str]) -> list[str]:
    """tomli-w's arrays of plain values (numbers, strings, booleans: one per line) on one line where
    it is at most `LINE_MAX` long (``lanes = [1, 2]``), else on filled lines of at most
    `LINE_MAX` (a pedal map's row over a few lines, not one number per line). Each element
    line is a whole literal and a comma (tomli-w escapes line breaks in strings), so joining them
    changes no value."""
    out: list[str] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.endswith("["):
            indent = len(line) - len(line.lstrip())
            j, items = i + 1, []
            while j < len(lines) and lines[j].startswith(" " * (indent + 1)) and lines[j].strip()[:1] not in "[{]":
                items.append(lines[j].strip().removesuffix(","))
                j += 1
            close = lines[j] if j < len(lines) else ""
            if items and close.strip() in ("]", "],") and len(close) - len(close.lstrip()) == indent:
                joined = f"{line}{', '.join(items)}{close.strip()}"
                if len(joined) <= LINE_MAX:
                    out.append(joined)
                else:  # filled lines of elements, not one element per line
                    pad = lines[i + 1][:len(lines[i + 1]) - len(lines[i + 1].lstrip())]
                    out += [line, *_filled(items, pad), close]
                i = j + 1
                continue
        out.append(line)
        i += 1
    return out


def _filled(items: list[str], pad: str) -> list[str]:
    """Array elements on lines of at most `LINE_MAX` (each line ends with a comma, as TOML allows)."""
    rows: list[str] = []
    row = pad
    for item in items:
        if row != pad and len(row) + len(item) + 1 > LINE_MAX:
            rows.append(row.rstrip())
            row = pad
        row += f"{item}, "
    return [*rows, row.rstrip()]


def _comment(text: str) -> str:
    return ("# " + " ".join(str(text).splitlines())).rstrip()  # one line: a line break would end the comment


def read_toml(path: Path, what: str, error: type[Exception]) -> dict:
    """The TOML document at `path`; a file that is missing or unreadable raises `error` with one
    line naming the file and what was expected (`what`, e.g. "a vehicle parameter file")."""
    import tomllib

    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise error(f"{path}: file not found; expected {what}") from None
    except IsADirectoryError:
        raise error(f"{path}: is a directory; expected {what}") from None
    except OSError as exc:
        raise error(f"{path}: cannot be read ({exc.strerror}); expected {what}") from None
    except UnicodeDecodeError:
        raise error(f"{path}: not UTF-8 text; expected {what}") from None
    except tomllib.TOMLDecodeError as exc:
        raise error(f"{path}: not valid TOML ({exc}); expected {what}") from None
    except RecursionError:  # tomllib's parser recurses into nested arrays and tables
        raise error(f"{path}: not readable TOML (nested too deeply); expected {what}") from None

