"""Files nested deeper than their parser recurses (200,000 nested lists): one line naming the file
and exit 2, for every JSON and TOML file a command reads (issue 27, item 14); model.json and
coverage.json are in test_identify.py and test_coverage.py."""

import shutil

import pytest

from tests.hostile.conftest import edit_toml

DEEP_JSON = "[" * 200_000 + "]" * 200_000
DEEP_TOML = "a = " + "[" * 100_000 + "]" * 100_000 + "\n"


def test_scenario_and_surface_toml(cli, scenario_copy, tmp_path):
    (scenario_copy / "deep.toml").write_text(DEEP_TOML)
    cli.refused(r"deep\.toml: not readable TOML \(nested too deeply\); expected a surface file", "generate",
                "--scenario", scenario_copy, "--seed", "0", "--out", tmp_path / "out", "--duration-s", "20",
                "--surface", scenario_copy / "deep.toml", watch=[tmp_path])
    edit_toml(scenario_copy, "[route]", DEEP_TOML.replace("a = ", "deep = ") + "[route]")
    cli.refused(r"scenario\.toml: not readable TOML \(nested too deeply\)", "scenario", "build", scenario_copy,
                watch=[tmp_path])


def test_vehicle_and_batch_toml(cli, tmp_path):
    (tmp_path / "car.toml").write_text(DEEP_TOML)
    cli.refused(r"car\.toml: not readable TOML \(nested too deeply\); expected a vehicle parameter TOML file", "cycle",
                "artemis-urban", "--vehicle", tmp_path / "car.toml", "--out", tmp_path / "out", watch=[tmp_path])
    (tmp_path / "b.toml").write_text(DEEP_TOML)
    cli.refused(r"b\.toml: not readable TOML \(nested too deeply\); expected a batch file", "batch",
                tmp_path / "b.toml", "--out", tmp_path / "b", watch=[tmp_path])


def test_metrics_json_beside_the_model_and_a_run_summary(cli, tiny_model, tmp_path):
    model = tmp_path / "model"
    shutil.copytree(tiny_model, model)
    (model / "metrics.json").write_text(DEEP_JSON)
    cli.refused(r"model/metrics\.json: not readable JSON \(nested too deeply\)", "export", "--model", model,
                "--format", "fmu", "--source-only", "--out", tmp_path / "n.fmu", watch=[tmp_path])
    run = tmp_path / "run"
    (run / "lap").mkdir(parents=True)
    (run / "lap" / "summary.json").write_text(DEEP_JSON)
    cli.refused(r"lap/summary\.json: not readable JSON \(nested too deeply\)", "report", run, watch=[tmp_path])


@pytest.mark.parametrize("command, marker", [("coverage", "coverage.json"), ("cycle", "summary.json")])
def test_an_output_folder_with_a_nested_summary_is_another_tool_s(cli, urban_dataset, tmp_path, command, marker):
    """An earlier output is known by its summary: one no parser reads is not ours (refused without
    --overwrite), not a traceback."""
    out = tmp_path / "out"
    out.mkdir()
    (out / marker).write_text(DEEP_JSON)
    source = urban_dataset if command == "coverage" else "artemis-urban"
    cli.refused(r"holds other files", command, source, "--out", out, watch=[tmp_path])
