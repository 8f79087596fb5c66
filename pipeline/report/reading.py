"""Reading a run folder's stage outputs for the report: a file that is not what evtorque wrote (not
JSON, a key missing, a figure that is not a number) is bad input naming the file, not a traceback.

`load_json` reads a summary and checks every figure whose key carries a unit (``distance_m``,
``wall_s``, ``torque_max_nm``: the house spelling) is a number, a list or table of them, or
null; `reading(path)` turns what is still wrong when the report uses the file (a key missing, a
table where a number should be) into one InputError naming it.
"""

from __future__ import annotations

import contextlib
import json
import re
from pathlib import Path

from evtorque.pipeline.errors import InputError, read_json_object

# unit suffixes of the keys evtorque writes (m, s, %, Nm, m/s, m/s², rad/s, km/h, m²/s³, W, ...)
_UNIT_KEY = re.compile(r"_(m|s|pct|nm|mps|mps2|radps|kmh|m2ps3|w|kw|kwh|j|kg|mb|rpm|hz)$")
_EXPECTED = "expected the file as evtorque wrote it (run that stage again)"


def load_json(path: Path) -> dict | None:
    """A stage's JSON output (None if the stage did not run), its unit-carrying figures checked."""
    if not path.exists() and not path.is_symlink():
        return None
    doc = read_json_object(path, _EXPECTED[len("expected "):])
    _check_figures(doc, path, "")
    return doc


def _check_figures(value, path: Path, where: str) -> None:
    if isinstance(value, dict):
        for key, item in value.items():
            name = f"{where}.{key}" if where else str(key)
            if isinstance(key, str) and _UNIT_KEY.search(key) and isinstance(item, (str, bool)):
                raise InputError(f"{path}: {name} = {json.dumps(item)}; expected a number "
                                 f"({key.rsplit('_', 1)[1]}); {_EXPECTED}")
            _check_figures(item, path, name)
    elif isinstance(value, list):
        for item in value:
            _check_figures(item, path, where)


@contextlib.contextmanager
def reading(*paths: Path):
    """What goes wrong while the report uses these files (a key missing, a value of another type)
    is an InputError naming them."""
    try:
        yield
    except InputError:
        raise
    except (KeyError, IndexError, TypeError, ValueError, AttributeError) as exc:
        what = (f"key {exc.args[0]!r} missing" if isinstance(exc, KeyError) and exc.args
                else f"{type(exc).__name__}: {' '.join(str(exc).split())}")
        raise InputError(f"{' / '.join(map(str, paths))}: {what}; {_EXPECTED}") from None
