import shutil
from pathlib import Path

import pytest

from pipeline.scenario.model import SCENARIO_ROOT
from pipeline.scenario.procedural import SMALL_LOOP, LoopParams, write_loop_scenario


@pytest.fixture
def rwd_copy(tmp_path) -> Path:
    """A private copy of the default scenario's sources (builds do not touch the repo)."""
    dst = tmp_path / "rwd_loop"
    shutil.copytree(SCENARIO_ROOT / "rwd_loop", dst, ignore=shutil.ignore_patterns("build", ".*"))
    return dst


@pytest.fixture(scope="session")
def small_scenario(tmp_path_factory) -> Path:
    """A small procedural loop (20 km) that runs a whole lap in about a second."""
    path = tmp_path_factory.mktemp("small") / "small_loop"
    write_loop_scenario(path, LoopParams(seed=3, **SMALL_LOOP))
    return path
