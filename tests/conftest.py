import os
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")


@pytest.fixture(scope="session")
def small_scenario(tmp_path_factory) -> Path:
    """A small procedural loop (20 km) that runs a whole lap in about a second (used by the
    pipeline tests and, for a recorded lap segment, by the FMU tests)."""
    from evtorque.pipeline.scenario.procedural import SMALL_LOOP, LoopParams, write_loop_scenario

    path = tmp_path_factory.mktemp("small") / "small_loop"
    write_loop_scenario(path, LoopParams(seed=3, **SMALL_LOOP))
    return path
