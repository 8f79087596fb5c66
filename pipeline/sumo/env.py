"""Where SUMO lives: SUMO_HOME, PROJ_DATA and the binaries from the PyPI `eclipse-sumo` package."""

from __future__ import annotations

import os
import subprocess
from functools import lru_cache
from pathlib import Path


@lru_cache(maxsize=1)
def sumo_home() -> Path:
    """SUMO_HOME of the installed `eclipse-sumo` package (also exported to the environment)."""
    import sumo  # the eclipse-sumo package

    home = Path(sumo.SUMO_HOME)
    os.environ.setdefault("SUMO_HOME", str(home))
    os.environ.setdefault("PROJ_DATA", str(home / "data" / "proj"))
    os.environ.setdefault("PROJ_LIB", str(home / "data" / "proj"))  # older PROJ reads only this
    return home


def sumo_binary(name: str) -> Path:
    """Path of a SUMO command-line tool (`netconvert`, `sumo`, `duarouter`)."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise FileNotFoundError(f"{path}: SUMO tool {name!r} not found in the eclipse-sumo package")
    return path


def sumo_env() -> dict[str, str]:
    """Environment for SUMO subprocesses."""
    home = sumo_home()
    env = dict(os.environ)
    env["SUMO_HOME"] = str(home)
    env.setdefault("PROJ_DATA", str(home / "data" / "proj"))
    env.setdefault("PROJ_LIB", str(home / "data" / "proj"))
    return env


@lru_cache(maxsize=1)
def sumo_version() -> str:
    out = subprocess.run([str(sumo_binary("sumo")), "--version"], capture_output=True, text=True,
                         env=sumo_env(), check=False).stdout
    first = out.splitlines()[0] if out else "unknown"
    return first.replace("Eclipse SUMO sumo ", "").strip()
