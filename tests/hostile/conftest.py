"""Helpers of the hostile-input suite: run the CLI in-process, check the one-line refusal, check
that nothing was written or left over.

Every case runs `pipeline.cli.main([...])` in this process (fast: no interpreter start, no
import of torch or SUMO per case) and checks the exit status, that stderr ends with exactly one
line naming what was wrong (before it only the progress and messages of the work done, see
`tests.stderr`), and that the folders involved hold the same files as before (no output,
no staging folder, no probe). `tests/hostile/test_cli.py` runs a handful through a real
subprocess for argparse's own messages.
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import pytest

from evtorque.pipeline.cli import main
from tests.stderr import error_lines


def snapshot(*roots: Path) -> dict[str, bytes | None]:
    """Every file and folder under the roots (hidden ones too) with the bytes of the files."""
    out: dict[str, bytes | None] = {}
    for root in roots:
        root = Path(root)
        if not root.exists():
            continue
        for path in [root, *sorted(root.rglob("*"))]:
            if path.is_fifo():
                out[str(path)] = b"<fifo>"
            elif path.is_file():
                out[str(path)] = path.read_bytes()
            else:
                out[str(path)] = None
    return out


class Cli:
    """`cli(*argv)` -> (exit status, stdout, stderr), run in-process."""

    def __init__(self, capsys):
        self.capsys = capsys

    def __call__(self, *argv) -> tuple[int, str, str]:
        self.capsys.readouterr()
        try:
            code = main([str(a) for a in argv])
        except SystemExit as exc:  # argparse
            code = exc.code
        out, err = self.capsys.readouterr()
        return code, out, err

    def refused(self, pattern: str, *argv, watch=(), code: int = 2) -> str:
        """Run argv, expect exit `code` with one stderr line matching `pattern` (the last line: the
        progress and messages of the work done before it may precede it), and the folders in
        `watch` unchanged. Returns the line."""
        before = snapshot(*watch)
        status, _, err = self(*argv)
        lines = error_lines(err)
        assert status == code, f"exit {status}, expected {code}: {err}"
        assert len(lines) == 1, f"expected one line on stderr besides progress, got {len(lines)}: {err}"
        assert err.strip().splitlines()[-1] == lines[0], f"expected the error as the last line: {err}"
        prefix = "evtorque: error: " if code == 2 else "evtorque: simulation failed: "
        assert lines[0].startswith(prefix), lines[0]
        assert re.search(pattern, lines[0]), f"{pattern!r} not in {lines[0]!r}"
        assert snapshot(*watch) == before, "something was written or left over"
        return lines[0]


@pytest.fixture
def cli(capsys) -> Cli:
    return Cli(capsys)


@pytest.fixture
def fifo(tmp_path) -> Path:
    path = tmp_path / "pipe.parquet"
    os.mkfifo(path)
    return path


@pytest.fixture(scope="session")
def urban_dataset(tmp_path_factory) -> Path:
    """artemis-urban through the driver + BEV (a real dataset.parquet, about a second)."""
    from evtorque.pipeline.jobs.generate import cycle

    out = tmp_path_factory.mktemp("hostile-urban") / "urban"
    cycle("artemis-urban", out)
    return out / "dataset.parquet"


@pytest.fixture(scope="session")
def tiny_model(urban_dataset, tmp_path_factory) -> Path:
    """A small ARX + NARX trained on the urban cycle (a few seconds)."""
    from evtorque.pipeline.jobs.identify import train

    out = tmp_path_factory.mktemp("hostile-model") / "model"
    train([urban_dataset], [], out, figures=False, na=1, nb=1, nk=0, units=3, one_step_iters=20,
          horizons=(20,), free_run_iters=5, restarts=1, init_draws=2, n_threads=1)
    return out


@pytest.fixture
def scenario_copy(small_scenario, tmp_path) -> Path:
    """A private copy of the small loop's sources (edited by the scenario cases)."""
    dst = tmp_path / "scenario"
    shutil.copytree(small_scenario, dst, ignore=shutil.ignore_patterns("build", ".*"))
    return dst


# vehicle files beyond physics (issue 27, item 7): a line of leaf_2011.toml, its replacement, the
# field the refusal names and a piece of what it expects
BAD_VEHICLES = [
    ("battery_cell_capacity_ah = 33.1", "battery_cell_capacity_ah = 0.001", "battery_cell_capacity_ah",
     r"in \[1, 500\] \(from an 18650 cell"),
    ("battery_cell_resistance_ohm = 0.002", "battery_cell_resistance_ohm = 100.0", "battery_cell_resistance_ohm",
     r"in \[5e-05, 0\.2\]"),
    ("motor_power_max_w = 80000.0", "motor_power_max_w = 1e12", "motor_power_max_w", r"in \[1000, 2000000\]"),
    ("motor_torque_peak_nm = 280.0", "motor_torque_peak_nm = 1e7", "motor_torque_peak_nm", r"in \[10, 10000\]"),
    ("tyre_friction_coef = 1.0", "tyre_friction_coef = 50.0", "tyre_friction_coef", r"peak friction on dry asphalt"),
    ("cg_height_m = 0.55", "cg_height_m = 2.69", "cg_height_m", r"in \[0\.2, 2\.5\]"),
    ('name = "leaf_2011"', 'name = ""', "name", r"a non-empty name"),
    ('name = "leaf_2011"', 'name = "leaf\\n2011"', "name", r"without control characters \(found U\+000A\)"),
    ("battery_cells_series = 96", "battery_cells_series = 400", "battery_cells_series", r"at most 1500 V"),
]


def bad_vehicle(folder: Path, old: str, new: str) -> Path:
    """leaf_2011.toml with one line changed, as folder/bad.toml."""
    from evtorque.vehicle.parameters import _params_dir

    text = (_params_dir() / "leaf_2011.toml").read_text()
    assert old in text, old
    path = folder / "bad.toml"
    path.write_text(text.replace(old, new, 1))
    return path


def edit_toml(folder: Path, old: str, new: str) -> Path:
    path = folder / "scenario.toml"
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))
    return folder
