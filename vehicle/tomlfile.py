"""TOML files evtorque writes: tomli-w writes the values, comment lines go where people read them.

The one TOML writer of the project: vehicle files (`vehicle.parameters.vehicle_params_toml`) and
the scenario.toml of ``scenario new`` and ``scenario import`` (pipeline/, which may import from
vehicle/, not the other way). A hand-made writer before it wrote invalid TOML for characters
outside the Basic Multilingual Plane (JSON's surrogate-pair escapes): ``scenario new
"emoji_😀loop"`` could not read its own file back.
"""

from __future__ import annotations

import re
from typing import Mapping, Sequence

import tomli_w

_HEADER = re.compile(r"\[\[?([A-Za-z0-9_.-]+)\]\]?")
_KEY = re.compile(r"([A-Za-z0-9_-]+) = ")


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
    for line in tomli_w.dumps(doc).splitlines():
        header = _HEADER.fullmatch(line)
        key = _KEY.match(line)
        if key and (table, key.group(1)) in notes:
            line += "  " + _comment(notes[table, key.group(1)])
        lines.append(line)
        if header:  # array elements and continuation lines are indented; a header starts the line
            table = header.group(1)
            lines += [_comment(c) for c in comments.get(table, ())]
    return "\n".join(lines) + "\n"


def _comment(text: str) -> str:
    return ("# " + " ".join(str(text).splitlines())).rstrip()  # one line: a line break would end the comment
