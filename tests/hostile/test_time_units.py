"""One rule for time, units and columns (issue 27, items 5, 6, 8): a hole is never interpolated,
timestamps are converted or refused by name, known units convert and unknown ones are refused,
what cannot be a pedal or a speed is refused and what is left out is said."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.dataset.io import read_dataset


def _write(path, text):
    path.write_text(text)
    return path


def _cycle_rows(t, v):
    return "".join(f"{a:g},{b:g}\n" for a, b in zip(t, v))


def test_a_sampled_cycle_with_a_hole_is_refused(cli, tmp_path):
    """1 Hz rows with a 4,880 s hole: once 81 minutes of invented cruise, now refused."""
    t = np.r_[np.arange(0, 300), np.arange(5180, 5480)]
    v = np.r_[np.linspace(0, 50, 300), np.linspace(50, 0, 300)]
    path = _write(tmp_path / "hole.csv", "t,v [km/h]\n" + _cycle_rows(t, v))
    cli.refused(r"hole\.csv: column 't': at row 301 \(t = 5180 s\) a 4881 s hole", "cycle", path, "--out",
                tmp_path / "out", watch=[tmp_path])


def test_a_breakpoint_table_keeps_its_long_holds(tmp_path):
    from evtorque.pipeline.cycles import load_cycle_csv

    trace = load_cycle_csv(_write(tmp_path / "bp.csv", "t,v [km/h]\n0,0\n20,50\n300,50\n320,0\n"))
    assert trace.metadata["time_kind"] == "breakpoints" and trace.speed_mps[1000] == pytest.approx(50 / 3.6)


def test_timestamps_in_a_cycle_are_converted(tmp_path):
    from evtorque.pipeline.cycles import load_cycle_csv

    rows = "".join(f"2019-06-25 13:21:{s:02d},{v}\n" for s, v in zip(range(0, 30), range(0, 60, 2)))
    trace = load_cycle_csv(_write(tmp_path / "ts.csv", "time,v [km/h]\n" + rows))
    assert trace.duration_s == pytest.approx(29.0) and trace.metadata["time_timestamps"]
    assert trace.speed_mps[100] == pytest.approx(20 / 3.6)


def test_realism_refuses_a_jump_in_time(cli, tmp_path, urban_dataset):
    df = pd.read_parquet(urban_dataset)
    df.loc[df.index[5000]:, "t_s"] += 1000.0
    path = tmp_path / "jump.parquet"
    df.to_parquet(path)
    cli.refused(r"jump\.parquet: t_s: at row 5001 \(t = 1500 s\) a 1000\.1 s hole", "realism", path,
                watch=[tmp_path])


def test_timestamps_as_t_s_are_refused_by_name(cli, tmp_path, urban_dataset):
    df = pd.read_parquet(urban_dataset)
    df["t_s"] = pd.Timestamp("2020-01-01") + pd.to_timedelta(df["t_s"], unit="s")
    path = tmp_path / "dates.parquet"
    df.to_parquet(path)
    cli.refused(r"dates\.parquet: column 't_s' has type timestamp", "realism", path, watch=[tmp_path])
    with pytest.raises(Exception, match=r"t_s has dtype datetime64.*expected seconds"):
        read_dataset(path, ["t_s", "pedal_pct"]).sample_time_s()


def test_a_grade_in_degrees_is_converted_and_an_unknown_unit_refused(cli, tmp_path):
    from evtorque.pipeline.cycles import load_cycle_csv

    t = np.arange(0, 60)
    rows = "".join(f"{a},{20 + a % 5},{2.0}\n" for a in t)
    trace = load_cycle_csv(_write(tmp_path / "deg.csv", "t,v [km/h],grade [deg]\n" + rows))
    assert trace.grade_pct[0] == pytest.approx(100 * np.tan(np.radians(2.0)))  # 3.49 %, not flat
    cli.refused(r"bad\.csv: column 'grade \[furlong\]': unit 'furlong'; expected a grade in % or an angle",
                "cycle", _write(tmp_path / "bad.csv", "t,v [km/h],grade [furlong]\n" + rows), "--out",
                tmp_path / "out", watch=[tmp_path])


def test_a_look_alike_column_left_unused_is_named(cli, tmp_path):
    t = np.arange(0, 120)
    rows = "".join(f"{a},{20 + a % 5},1.0,0.5\n" for a in t)
    path = _write(tmp_path / "two.csv", "t,v [km/h],grade [%],slope [deg]\n" + rows)
    code, _, err = cli("cycle", path, "--grade-column", "grade [%]", "--out", tmp_path / "out")
    assert code == 0 and "note: column 'slope [deg]' looks like a grade but is not used" in err


def _dataset_with(urban_dataset, tmp_path, name, column, values):
    """The dataset with one column replaced, written as another tool would (no evtorque metadata,
    so no content hash to check: the column's own fault is what is refused)."""
    table = pq.read_table(urban_dataset)
    i = table.schema.get_field_index(column)
    table = table.set_column(i, column, pa.array(values)).replace_schema_metadata(None)
    path = tmp_path / name
    pq.write_table(table, path)
    return path


def test_a_boolean_pedal_and_an_infinite_speed_are_refused(cli, tmp_path, urban_dataset):
    n = pq.read_metadata(urban_dataset).num_rows
    boolean = _dataset_with(urban_dataset, tmp_path, "bool.parquet", "pedal_pct", np.arange(n) % 2 == 0)
    cli.refused(r"bool\.parquet: column 'pedal_pct' has dtype bool; expected numbers", "coverage", boolean,
                "--out", tmp_path / "cov", watch=[tmp_path])
    vx = pq.read_table(urban_dataset, columns=["vx_mps"]).column(0).to_numpy().copy()
    vx[100] = np.inf
    inf = _dataset_with(urban_dataset, tmp_path, "inf.parquet", "vx_mps", vx)
    cli.refused(r"inf\.parquet: column 'vx_mps': 1 values are infinite \(first at row 100\)", "coverage", inf,
                "--out", tmp_path / "cov", watch=[tmp_path])


def test_rows_coverage_leaves_out_are_said(cli, tmp_path, urban_dataset):
    torque = pq.read_table(urban_dataset, columns=["torque_nm"]).column(0).to_numpy().copy()
    torque[[10, 11, 500]] = np.nan
    path = _dataset_with(urban_dataset, tmp_path, "nan.parquet", "torque_nm", torque)
    code, _, err = cli("coverage", path, "--out", tmp_path / "cov")
    assert code == 0 and "3 rows with a NaN pedal_pct, omega_radps or torque_nm left out (first: row 10)" in err
    doc = json.loads((tmp_path / "cov" / "coverage.json").read_text())
    assert doc["datasets"][0]["samples_dropped"] == 3
