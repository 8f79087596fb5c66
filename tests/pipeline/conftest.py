import shutil
from pathlib import Path

import pytest

from evtorque.pipeline.scenario.model import SCENARIO_ROOT


@pytest.fixture
def rwd_copy(tmp_path) -> Path:
    """A private copy of the default scenario's sources (builds do not touch the repo)."""
    dst = tmp_path / "rwd_loop"
    shutil.copytree(SCENARIO_ROOT / "rwd_loop", dst, ignore=shutil.ignore_patterns("build", ".*"))
    return dst
