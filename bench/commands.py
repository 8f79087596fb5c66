"""The evtorque command of the running environment, for the bench scripts that time whole commands."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

EVTORQUE = Path(sys.executable).parent / "evtorque"


def evtorque(*args) -> float:
    """Run ``evtorque ARGS...``; its wall time, s. A failing command stops the bench with its output."""
    started = time.perf_counter()
    done = subprocess.run([str(EVTORQUE), *map(str, args)], capture_output=True, text=True)
    if done.returncode:
        sys.exit(f"bench/{Path(sys.argv[0]).name}: evtorque {' '.join(map(str, args))} failed:\n"
                 f"{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return time.perf_counter() - started
