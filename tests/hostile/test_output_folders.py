"""The one output-folder rule every command follows (`pipeline.outputs`): replaced as a whole,
refused without overwrite, put back on failure, nothing left over."""

import json

import pytest

from pipeline.errors import InputError
from pipeline.outputs import replacing_output, staged_output
from tests.hostile.conftest import snapshot


def _earlier_coverage(folder):
    folder.mkdir(parents=True)
    (folder / "coverage.json").write_text(json.dumps({"reachable_bins": 1}))
    (folder / "old_figure.png").write_bytes(b"old")
    return folder


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_earlier_output_replaced_as_a_whole(tmp_path, context):
    out = _earlier_coverage(tmp_path / "cov")
    with context(out, "coverage") as target:
        (target / "coverage.json").write_text(json.dumps({"reachable_bins": 2}))
    assert sorted(p.name for p in out.iterdir()) == ["coverage.json"]
    assert json.loads((out / "coverage.json").read_text()) == {"reachable_bins": 2}


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_failure_puts_the_earlier_output_back(tmp_path, context):
    out = _earlier_coverage(tmp_path / "cov")
    before = snapshot(tmp_path)
    with pytest.raises(RuntimeError):
        with context(out, "coverage") as target:
            (target / "coverage.json").write_text("half")
            (target / "new.png").write_bytes(b"half")
            raise RuntimeError("the job failed")
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_failure_in_a_new_deep_path_removes_the_folders_it_made(tmp_path, context):
    with pytest.raises(RuntimeError):
        with context(tmp_path / "a" / "b" / "c", "coverage") as target:
            (target / "coverage.json").write_text("half")
            raise RuntimeError("the job failed")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("context", [staged_output, replacing_output])
def test_other_files_refused_unless_overwrite(tmp_path, context):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "thesis.tex").write_text("mine")
    with pytest.raises(InputError, match=r"holds other files \(first: thesis\.tex\)"):
        with context(out, "coverage"):
            pass
    assert (out / "thesis.tex").read_text() == "mine"
    with context(out, "coverage", overwrite=True) as target:
        (target / "coverage.json").write_text("{}")
    assert sorted(p.name for p in out.iterdir()) == ["coverage.json"]


def test_an_earlier_output_of_another_command_is_not_ours(tmp_path):
    out = tmp_path / "lap"
    out.mkdir()
    (out / "summary.json").write_text(json.dumps({"samples": 10}))
    with pytest.raises(InputError, match=r"expected a new or empty folder or an earlier coverage output"):
        with staged_output(out, "coverage"):
            pass
    with staged_output(out, "dataset") as stage:  # the same kind: replaced
        (stage / "summary.json").write_text(json.dumps({"samples": 20}))
    assert json.loads((out / "summary.json").read_text()) == {"samples": 20}
