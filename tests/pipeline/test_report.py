"""report.html says where the run's test-bench FMU is and which one it is (its GUID)."""

import re
import shutil

import pytest

from evtorque.ident.fmu import find_compiler, read_fmu_info
from evtorque.pipeline.jobs.generate import cycle
from evtorque.pipeline.jobs.identify import FMU_FILE, export, train
from evtorque.pipeline.report.html import build_report

QUICK = dict(na=1, nb=1, nk=0, units=2, one_step_iters=20, horizons=(20,), free_run_iters=3, restarts=1,
             figures=False)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    """A run folder with one cycle and a model trained on it (no lap, no coverage)."""
    run = tmp_path_factory.mktemp("run") / "run"
    cycle("artemis-urban", run / "cycles" / "artemis-urban")
    train([run / "cycles" / "artemis-urban" / "dataset.parquet"], [], run / "model", **QUICK)
    return run


def _fmu_paragraph(page: str) -> str:
    found = re.search(r"<p[^>]*id='fmu'>(.*?)</p>", page)
    assert found, "no FMU paragraph"
    return found.group(1)


def test_report_names_the_fmu_path_and_guid(run_dir):
    if find_compiler() is None:
        pytest.skip("no C compiler (CC, cc, gcc or clang): the FMU's binaries cannot be built here")
    export(run_dir / "model", "fmu", run_dir / "model" / FMU_FILE)
    info = read_fmu_info(run_dir / "model" / FMU_FILE)
    text = _fmu_paragraph(build_report(run_dir).read_text())
    assert "<code>model/narx.fmu</code>" in text and str((run_dir / "model" / FMU_FILE).resolve()) in text
    assert f"GUID <code>{info['guid']}</code>" in text
    assert "binaries for linux64" in text and "communication step 0.100 s" in text
    assert "pedal_pct (%), omega_radps (rad/s), vx_mps (m/s) in, torque_nm (N.m) out" in text


def test_report_of_a_source_only_a_missing_and_a_broken_fmu(run_dir, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(run_dir, run)
    fmu = run / "model" / FMU_FILE
    fmu.unlink(missing_ok=True)
    assert "No FMU (model/narx.fmu) in this run." in _fmu_paragraph(build_report(run).read_text())
    export(run / "model", "fmu", fmu, source_only=True)
    assert "sources only" in _fmu_paragraph(build_report(run).read_text())
    fmu.write_text("not a zip")
    assert "not a readable FMU" in _fmu_paragraph(build_report(run).read_text())


def test_report_carries_the_physics_check_and_marks_an_accepted_infeasible_run(run_dir, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(run_dir, run)
    page = build_report(run).read_text()
    section = re.search(r"<h2>Physics checks</h2>(.*?)</section>", page).group(1)
    row = re.search(r"<tr><td>artemis-urban</td><td>(\d+\.\d\d)</td>", section)
    assert row and float(row.group(1)) < 0.5 and "tracking RMSE ≤ 1 m/s" in section
    assert "accepted infeasible" not in section
    csv = tmp_path / "fast.csv"
    csv.write_text("t,v [km/h]\n0,0\n20,290\n300,290\n320,0\n")
    cycle(csv, run / "cycles" / "fast", accept_infeasible=True)
    section = re.search(r"<h2>Physics checks</h2>(.*?)</section>", build_report(run).read_text()).group(1)
    assert "accepted infeasible" in section and "behind the target" in section


def test_report_shows_slip_and_traction_control_time(run_dir, tmp_path):
    """The Road surface section: each run's surface, its traction-control time and episodes, its slip."""
    import json

    run = tmp_path / "run"
    shutil.copytree(run_dir, run)
    section = re.search(r"<h2>Road surface</h2>(.*?)</section>", build_report(run).read_text()).group(1)
    assert re.search(r"<tr><td>artemis-urban</td><td>dry</td><td>1 100 %</td><td>0\.0 s \(0\.00 %\)</td>", section)
    # a lap on snow (its summary's surface block, as generate writes it)
    (run / "lap").mkdir()
    lap = {"distance_m": 1000.0, "duration_s": 100.0, "samples": 1000, "elevation_min_m": 0.0,
           "elevation_max_m": 1.0, "tracking_rmse_mps": 0.1,
           "surface": {"lap": "snow", "stretches": 0, "friction_time_share": {"0.25": 1.0},
                       "tcs_active_s": 23.0, "tcs_active_share_pct": 0.3, "tcs_episodes": 13, "tcs_episodes_launch": 9,
                       "tcs_episodes_climb": 1, "wheel_slip_abs_p95_pct": 0.95, "wheel_slip_abs_max_pct": 1.96}}
    (run / "lap" / "summary.json").write_text(json.dumps(lap))
    section = re.search(r"<h2>Road surface</h2>(.*?)</section>", build_report(run).read_text()).group(1)
    assert "<tr><td>lap</td><td>snow</td><td>0.25 100 %</td><td>23.0 s (0.30 %)</td><td>13 (9 / 1)</td>" \
           "<td>0.95 % / 1.96 %</td></tr>" in section


def test_report_marks_a_free_run_outside_the_torque_envelope(run_dir, tmp_path):
    """Issue 27: a model outside the car's envelope gets its fit as usual, marked in the report."""
    import json

    run = tmp_path / "run"
    shutil.copytree(run_dir, run)
    page = build_report(run).read_text()
    assert "<th>torque envelope</th>" in page and "<td>within</td>" in page and "OUTSIDE" not in page
    metrics = json.loads((run / "model" / "metrics.json").read_text())
    metrics["narx"]["train"].update(envelope_exceeded=True, envelope_excess_max_nm=955.0, samples_outside_envelope=42)
    (run / "model" / "metrics.json").write_text(json.dumps(metrics))
    assert "<b>OUTSIDE</b> (+955.0 Nm, 42 samples)" in build_report(run).read_text()


def test_report_marks_inputs_beyond_the_training_data(run_dir, tmp_path):
    """A dataset whose speeds leave the training data's range: its row says so, with the channel."""
    import json

    run = tmp_path / "run"
    shutil.copytree(run_dir, run)
    page = build_report(run).read_text()
    assert "<th>inputs against the training data</th>" in page and "BEYOND" not in page
    metrics = json.loads((run / "model" / "metrics.json").read_text())
    metrics["narx"]["train"].update(samples_beyond_training=447, beyond_training={
        "vx_mps": {"data": [0.0, 41.72], "trained": [0.0, 39.95]}})
    (run / "model" / "metrics.json").write_text(json.dumps(metrics))
    assert "<b>BEYOND</b> (vx_mps up to 41.72 (trained 0 to 39.95); 447 samples)" in build_report(run).read_text()
