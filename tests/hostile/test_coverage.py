"""`evtorque coverage`: sizes a user types are bounded, outlier rows are refused instead of
stretching the grid to them (the hang of issue 15), and a file that is not a dataset says why."""

import pandas as pd
import pytest


def _variant(urban_dataset, tmp_path, name, change):
    df = pd.read_parquet(urban_dataset)
    df = change(df)
    path = tmp_path / name
    df.to_parquet(path)
    return path


@pytest.mark.parametrize("option, value, pattern", [
    ("--torque-bin-nm", "1e-6", r"a grid of 20 x 44 x 280000000 = 2\.46e\+11 bins; expected at most 2,000,000"),
    ("--omega-bin-radps", "1e-9", r"bins; expected at most 2,000,000"),
    ("--pedal-bin-pct", "0", r"pedal_bin_pct: got 0\.0; expected a bin width > 0"),
    ("--pedal-bin-pct", "nan", r"pedal_bin_pct: got nan; expected a bin width > 0"),
    ("--torque-bin-nm", "-10", r"torque_bin_nm: got -10\.0; expected a bin width > 0"),
    ("--min-dwell-samples", "0", r"min_dwell_samples: got 0; expected an integer >= 1"),
])
def test_bin_sizes(cli, urban_dataset, tmp_path, option, value, pattern):
    cli.refused(pattern, "coverage", urban_dataset, "--out", tmp_path / "cov", option, value, watch=[tmp_path])


@pytest.mark.parametrize("column, value, pattern", [
    ("omega_radps", 1e6, r"column omega_radps, sample 500 = 1e\+06 rad/s; expected -1632\.\d+\.\.1632\.\d+ rad/s"),
    ("pedal_pct", 1000.0 * 55.0, r"column pedal_pct, sample 500 = 55000 %; expected -0\.5\.\.100\.5 %"),
    ("torque_nm", -1e5, r"column torque_nm, sample 500 = -100000 Nm; expected -420\.\.420 Nm"),
])
def test_one_outlier_row_is_refused_not_a_hang(cli, urban_dataset, tmp_path, column, value, pattern):
    def change(df):
        df.loc[500, column] = value
        return df
    path = _variant(urban_dataset, tmp_path, "outlier.parquet", change)
    cli.refused(pattern, "coverage", path, "--out", tmp_path / "cov", watch=[tmp_path])


def test_parquet_without_a_column(cli, urban_dataset, tmp_path):
    path = _variant(urban_dataset, tmp_path, "few.parquet", lambda df: df.drop(columns=["torque_nm"]))
    cli.refused(r"few\.parquet: no column 'torque_nm'; expected the dataset columns", "coverage", path,
                "--out", tmp_path / "cov", watch=[tmp_path])


def test_column_of_text(cli, urban_dataset, tmp_path):
    path = _variant(urban_dataset, tmp_path, "text.parquet", lambda df: df.assign(pedal_pct="full"))
    cli.refused(r"text\.parquet: column 'pedal_pct' has dtype (object|str); expected numbers", "coverage", path,
                "--out", tmp_path / "cov", watch=[tmp_path])


def test_not_parquet_folder_fifo_missing(cli, tmp_path, fifo):
    (tmp_path / "notes.parquet").write_text("these are notes")
    cli.refused(r"notes\.parquet: not a readable Parquet file", "coverage", tmp_path / "notes.parquet",
                "--out", tmp_path / "cov", watch=[tmp_path])
    # a folder is read as a folder of datasets (a batch's, a lap's): here none, and the FIFO in it
    # is not opened (it would block)
    cli.refused(r"no evtorque dataset in this folder", "coverage", tmp_path, "--out", tmp_path / "cov",
                watch=[tmp_path])
    cli.refused(r"pipe\.parquet: is a FIFO \(named pipe\); expected a dataset\.parquet file", "coverage", fifo,
                "--out", tmp_path / "cov", watch=[tmp_path])
    cli.refused(r"gone\.parquet: no such file", "coverage", tmp_path / "gone.parquet", "--out", tmp_path / "cov",
                watch=[tmp_path])


def test_out_holding_the_dataset_is_refused(cli, urban_dataset, tmp_path):
    """coverage runs/A/dataset.parquet --out runs/A would replace the dataset it reads."""
    cli.refused(r"holds the input", "coverage", urban_dataset, "--out", urban_dataset.parent, "--overwrite",
                watch=[urban_dataset.parent])


def test_out_of_another_command_needs_overwrite(cli, urban_dataset, tmp_path):
    import shutil

    other = tmp_path / "lap"
    shutil.copytree(urban_dataset.parent, other)
    cli.refused(r"holds other files \(first: dataset\.parquet\); expected a new or empty folder or an earlier "
                r"coverage output", "coverage", urban_dataset, "--out", other, watch=[tmp_path])


def test_earlier_coverage_is_replaced_as_a_whole(cli, urban_dataset, tmp_path):
    out = tmp_path / "cov"
    assert cli("coverage", urban_dataset, "--out", out)[0] == 0
    (out / "stale.png").write_bytes(b"from before")  # a figure an older version wrote
    code, printed, _ = cli("coverage", urban_dataset, "--out", out, "--pedal-bin-pct", "10")
    assert code == 0 and not (out / "stale.png").exists()
    assert "coverage.json" in printed


# ---- issue 27, items 12 and 14: a coverage.json edited by hand is checked whole when gap filling reads it
@pytest.fixture(scope="module")
def coverage_doc(urban_dataset, tmp_path_factory):
    import json

    from evtorque.pipeline.coverage.analysis import coverage

    out = tmp_path_factory.mktemp("hostile-cov") / "cov"
    coverage([urban_dataset], out, figures=False)
    return json.loads((out / "coverage.json").read_text())


def _set(doc, path, value):
    import copy

    doc = copy.deepcopy(doc)
    *head, last = path
    target = doc
    for key in head:
        target = target[key]
    target[last] = value
    return doc


@pytest.mark.parametrize("path, value, pattern", [
    (("bin_width", "torque_nm"), 0.0, r"bin_width\.torque_nm = 0\.0; expected a bin width > 0"),
    (("bin_width", "pedal_pct"), -5.0, r"bin_width\.pedal_pct = -5\.0; expected a bin width > 0"),
    (("gaps",), "none", r"gaps = 'none'; expected a list of gaps"),
    (("unvisited_drivable", "rows", 0), [float("nan"), 100.0, 10.0, "steady", 0.0, 0.0],
     r"unvisited_drivable\.rows\[0\] = \[nan, .*; expected \[pedal_pct 0\.\.100, omega_radps, torque_nm, kind"),
    (("unvisited_drivable", "rows", 1), ["full", "fast", "a lot", "steady", 0.0, 0.0],  # a traceback before
     r"unvisited_drivable\.rows\[1\] = \['full', 'fast'"),
    (("unvisited_drivable", "rows", 2), [50.0, 100.0, 10.0, "teleport", 0.0, 0.0],
     r"unvisited_drivable\.rows\[2\] = .*'teleport'"),
    (("driver_reach", "a_hold_mps2"), -1.0, r"driver_reach\.a_hold_mps2 = -1\.0; expected an acceleration"),
    (("needs_another_road",), [{"size_bins": "many"}], r"needs_another_road = .*; expected a list of regions"),
])
def test_coverage_json_edited_by_hand_is_refused_by_gap_filling(cli, coverage_doc, tmp_path, path, value, pattern):
    import json

    bad = tmp_path / "coverage.json"
    bad.write_text(json.dumps(_set(coverage_doc, path, value)))  # NaN is written as JSON's NaN
    cli.refused(rf"coverage\.json: {pattern}", "scenario", "new", tmp_path / "loop", "--seed", "1", "--fill-gaps",
                bad, watch=[tmp_path])


def test_coverage_json_for_rounds_and_nested_too_deeply(cli, small_scenario, coverage_doc, tmp_path):
    import json

    bad = tmp_path / "coverage.json"
    bad.write_text(json.dumps(_set(coverage_doc, ("min_dwell_samples",), 0)))
    cli.refused(r"coverage\.json: min_dwell_samples = 0; expected an integer >= 1", "generate", "--scenario",
                small_scenario, "--seed", "0", "--out", tmp_path / "out", "--fill-gaps", bad, "--rounds", "1",
                watch=[tmp_path])
    bad.write_text("[" * 200_000 + "]" * 200_000)
    cli.refused(r"coverage\.json: not readable JSON \(nested too deeply\)", "scenario", "new", tmp_path / "loop",
                "--seed", "1", "--fill-gaps", bad, watch=[tmp_path])
