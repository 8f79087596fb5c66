"""The main job on a short configuration and the report it writes."""

import json
import logging
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from evtorque.ident.fmu import read_fmu_info
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.main import run_main_job
from evtorque.pipeline.report.html import build_report
from tests.pipeline.report_checks import check_page, plot_ids, plot_traces


class _Records(logging.Handler):
    """The messages of one logger (progress records left out)."""

    def __init__(self):
        super().__init__(logging.INFO)
        self.records = []

    def emit(self, record):
        if getattr(record, "progress", None) is None:
            self.records.append(record)


@pytest.fixture(scope="module")
def short_run(tmp_path_factory, small_scenario):
    out = tmp_path_factory.mktemp("run") / "run"
    stages, checks = _Records(), _Records()
    loggers = [(logging.getLogger("evtorque.pipeline.jobs.main"), stages), (logging.getLogger("evtorque.ident.training"), checks)]
    for logger, handler in loggers:
        logger.addHandler(handler)
        logger.setLevel(logging.INFO)
    try:
        summary = run_main_job(out, scenario=small_scenario, cycles=("artemis-urban", "artemis-motorway130"),
                               train_options={"units": 3, "one_step_iters": 40, "horizons": (20, 100),
                                              "free_run_iters": 6, "check_every": 3, "patience": 1},
                               fill_rounds=3)
    finally:
        for logger, handler in loggers:
            logger.removeHandler(handler)
            logger.setLevel(logging.NOTSET)
    # the stages as the main job logs them; the training's checks (stage, validation fit)
    summary["_stages"] = [r.getMessage() for r in stages.records]
    summary["_checks"] = [(r.args[0], r.args[1]) for r in checks.records]
    return out, summary


def test_every_stage_wrote_its_outputs(short_run):
    out, summary = short_run
    assert summary["_stages"][0].startswith("SUMO lap") and summary["_stages"][-1] == "report"
    assert summary["_checks"] and all(isinstance(fit, float) for _, fit in summary["_checks"])
    assert any(stage.startswith("free run") for stage, _ in summary["_checks"])
    for rel in ("lap/dataset.parquet", "lap/trace.parquet", "lap/timeseries.png",
                "cycles/artemis-urban/dataset.parquet", "cycles/artemis-motorway130/dataset.parquet",
                "coverage/coverage.json", "model/metrics.json", "model/narx", "model/narx.fmu", "report.html",
                "run.json"):
        assert (out / rel).exists(), rel
    on_disk = json.loads((out / "run.json").read_text())
    assert on_disk["lap"]["samples"] == summary["lap"]["samples"] > 1000
    assert set(on_disk["metrics"]) == {"linear", "narx"}
    assert "artemis-motorway130/seed=0" in on_disk["metrics"]["narx"]  # <source>/seed=<n>


def test_the_main_job_fills_the_gaps_and_trains_on_the_manoeuvre_stretches(short_run):
    out, summary = short_run
    tc = summary["training_coverage"]
    assert len(tc["rounds"]) == 3 and all(r["events_done"] >= 1 for r in tc["rounds"])
    assert tc["coverage_drivable_pct"] > tc["lap_only"]["coverage_drivable_pct"] + 5.0
    assert tc["coverage_2d_pct"] > tc["lap_only"]["coverage_2d_pct"]
    train_cov = json.loads((out / "coverage_train" / "coverage.json").read_text())
    assert len(train_cov["datasets"]) == 4 and train_cov["coverage_pct"] == tc["coverage_pct"]
    model = json.loads((out / "model" / "narx" / "model.json").read_text())
    trained = [d for d in model["provenance"]["datasets"] if d["role"] == "train"]
    # the lap and one file of every round's stretches (segments numbered on from round to round)
    assert len(trained) == 2 and trained[1]["path"].endswith("gapfill/manoeuvres.parquet")
    per_round = []
    for r in (1, 2, 3):
        lap = json.loads((out / "gapfill" / f"round_{r}" / "summary.json").read_text())
        assert 0 < lap["gap_filling"]["segments_samples"] < lap["samples"]  # a fraction of the filled lap
        per_round.append(pd.read_parquet(out / "gapfill" / f"round_{r}" / "manoeuvres.parquet"))
    assert trained[1]["segments"] == sum(df["segment"].nunique() for df in per_round)
    assert trained[1]["samples"] == sum(len(df) for df in per_round)
    # the metrics tell the lap and its stretches apart by what they are, not by a number
    parts = [k for k in json.loads((out / "model" / "metrics.json").read_text())["narx"] if k.startswith("train:")]
    assert len(parts) == 2 and parts[1] == parts[0] + "/manoeuvres" and "#" not in "".join(parts)
    page = (out / "report.html").read_text()
    section = page.split("<h2>Gap filling</h2>", 1)[1].split("</section>", 1)[0]
    assert section.count("<tr>") == 5 and "before: the lap" in section and "after: the lap and its" in section
    assert any("error_map_train_narx" in f for f in json.loads((out / "model" / "metrics.json").read_text())["figures"])


def test_the_fmu_beside_the_model_is_in_run_json_and_the_report(short_run):
    out, summary = short_run
    info = read_fmu_info(out / "model" / "narx.fmu")
    assert summary["fmu"]["path"] == str(out / "model" / "narx.fmu")
    assert summary["fmu"]["guid"] == info["guid"] and info["fmi_version"] == "2.0"
    assert summary["fmu"]["platforms"] == info["platforms"]
    assert summary["_stages"][-2].startswith("FMU")
    assert f"GUID <code>{info['guid']}</code>" in (out / "report.html").read_text()


def test_report_has_every_section_and_no_external_resource(short_run):
    out, _ = short_run
    page = (out / "report.html").read_text()
    for heading in ("Headline", "Results against the paper", "Route", "Dataset", "Realism", "Coverage",
                    "Gap filling", "Identification"):
        assert f"<h2>{heading}</h2>" in page
    assert "No lap trace" not in page and "No coverage analysis" not in page
    assert len(re.findall(r'src="data:image/png;base64,', page)) >= 8
    outside_scripts = re.sub(r"<script>.*?</script>", "", page, flags=re.S)  # plotly.js holds URLs it never loads
    assert not re.search(r'(src|href)="(https?:)?//', outside_scripts), "the page must open without network"
    check_page(out)  # contents, a link to every file of the run, plotly.js once


def test_report_has_the_laps_interactive_time_series_and_route(short_run):
    out, _ = short_run
    page = (out / "report.html").read_text()
    lap = json.loads((out / "lap" / "summary.json").read_text())
    ids = plot_ids(page)
    assert {"ts-lap", "route-lap-map", "route-lap-elevation"} <= set(ids)
    speed = next(t for t in plot_traces(page, "ts-lap") if t["name"] == "V_x")
    assert float(np.nanmax(speed["y"])) == pytest.approx(lap["vx_max_mps"] * 3.6, rel=1e-5)



def test_results_table_shows_this_runs_metrics_beside_the_papers(short_run):
    out, _ = short_run
    page = (out / "report.html").read_text()
    metrics = json.loads((out / "model" / "metrics.json").read_text())
    table = page.split("<h2>Results against the paper</h2>", 1)[1].split("</table>", 1)[0]
    narx_train = metrics["narx"]["train"]["fit_sim_pct"]
    row = re.search(r"<tr><td>NARX free-run fit, training \(lap\)</td><td>([^<]*)</td><td>([^<]*)</td>"
                    r"<td>(.*?)</td></tr>", table)
    assert row, "the NARX training row is missing"
    assert row.group(1) == f"{narx_train:.2f} %" and row.group(2) == "98.25 %"
    # the verdict follows the numbers: a tick exactly when this run meets the paper
    assert ("ok" in row.group(3)) == (narx_train >= 98.25)
    linear = re.search(r"<tr><td>linear ARX[^<]*</td><td>([^<]*)</td>", table)
    assert linear.group(1) == f"{metrics['linear']['train']['fit_sim_pct']:.2f} %"


def test_report_rebuilds_from_the_folder(short_run):
    out, _ = short_run
    (out / "report.html").unlink()
    assert build_report(out) == out / "report.html"
    assert (out / "report.html").stat().st_size > 100_000


def test_report_of_a_folder_without_stages(tmp_path):
    with pytest.raises(InputError, match="not an evtorque output folder"):
        build_report(tmp_path)


def test_the_main_job_with_a_car_and_its_logs(tmp_path, small_scenario):
    """`evtorque run --vehicle --logs --driver`: the car's laps (by the drivers asked for), every
    fourth log held out, the gaps of the others filled by manoeuvres on the car's lap, the models
    trained on the logs plus those stretches and the held-out log reported, never trained on."""
    from tests.pipeline.measured_logs import drive_log, synthetic_car, write_tum

    car = synthetic_car()
    (tmp_path / "logs").mkdir()
    logs = [write_tum(tmp_path / "logs" / f"Trip{k}.csv.gz", drive_log(car, seed=k, duration_s=300.0))
            for k in range(4)]
    out = tmp_path / "run"
    summary = run_main_job(out, scenario=small_scenario, cycles=("artemis-urban",), vehicle="bmw_i3_60ah",
                           regen=True, logs=logs, fill_rounds=1, driver="i3_drivers",
                           train_options={"units": 3, "one_step_iters": 20, "horizons": (20,),
                                          "free_run_iters": 4, "check_every": 2, "patience": 1, "restarts": 1})
    block = summary["logs"]
    assert [Path(p).parent.name for p in block["trained_on"]] == ["Trip0", "Trip1", "Trip2"]
    assert [Path(p).parent.name for p in block["held_out"]] == ["Trip3"]
    assert list(block["held_out_narx"]) == ["measured/Trip3"]
    assert block["held_out_median_fit_pct"] == block["held_out_narx"]["measured/Trip3"]["fit_sim_pct"]
    assert json.loads((out / "run.json").read_text())["logs"] == json.loads(json.dumps(block))
    # the logs have no motor-speed channel: the filled stretches' motor speed is read as theirs is
    assert block["omega_from_speed"]["why"].startswith("3 of 4 training datasets derive their motor speed")
    assert "The models read the motor speed as the vehicle speed x 28.51 rad/m (a rolling wheel): 3 of 4" in (
        out / "report.html").read_text()
    cov_logs = json.loads((out / "coverage_logs" / "coverage.json").read_text())
    assert [d["name"] for d in cov_logs["datasets"]] == ["measured/Trip0", "measured/Trip1", "measured/Trip2"]
    assert cov_logs["vehicle"] == "bmw_i3_60ah"
    model = json.loads((out / "model" / "narx" / "model.json").read_text())
    roles = {d["name"]: d["role"] for d in model["provenance"]["datasets"]}
    assert [roles[f"measured/Trip{k}"] for k in range(4)] == ["train", "train", "train", "test"]
    trained_paths = [d["path"] for d in model["provenance"]["datasets"] if d["role"] == "train"]
    assert any(p.endswith("gapfill/manoeuvres.parquet") for p in trained_paths)
    assert not any(p.endswith("lap/dataset.parquet") for p in trained_paths)  # the logs stand in for the lap
    assert json.loads((out / "lap" / "summary.json").read_text())["vehicle"] == "bmw_i3_60ah"
    # the driver asked for drives the lap, the cycles and the rounds
    for part in ("lap", "cycles/artemis-urban", "gapfill/round_1"):
        assert json.loads((out / part / "summary.json").read_text())["driver"] == "i3_drivers", part


def test_the_main_job_refuses_held_out_logs_that_are_not_logs(tmp_path, small_scenario):
    with pytest.raises(InputError, match="holdout_logs: given without logs"):
        run_main_job(tmp_path / "run", scenario=small_scenario, holdout_logs=[tmp_path])
    assert not (tmp_path / "run").exists()


def test_the_main_job_with_dynamometer_runs(tmp_path, small_scenario):
    """`evtorque run --dyno`: the lap's dynamometer run (its pedal, its speed shifted in time, the
    car's torque for them) joins the training data and run.json counts it."""
    out = tmp_path / "run"
    summary = run_main_job(out, scenario=small_scenario, cycles=("artemis-urban",), fill_rounds=0, dyno=True,
                           train_options={"units": 3, "one_step_iters": 20, "horizons": (20,),
                                          "free_run_iters": 4, "check_every": 2, "patience": 1, "restarts": 1})
    lap_rows = summary["lap"]["samples"]
    assert summary["dyno"] == {"runs": 1, "rows": lap_rows}
    made = json.loads((out / "dyno" / "dyno.json").read_text())
    assert made["runs"][0]["from"].endswith("lap/dataset.parquet")
    model = json.loads((out / "model" / "narx" / "model.json").read_text())
    trained = [d["path"] for d in model["provenance"]["datasets"] if d["role"] == "train"]
    assert any(p.endswith("lap/dataset.parquet") for p in trained)
    assert any("/dyno/" in p for p in trained)
