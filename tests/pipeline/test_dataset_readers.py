"""A batch's datasets/ read by pandas, pyarrow (with and without hive partitioning), polars,
DuckDB and dask: what made each row (source, seed, vehicle, regen, job) are columns inside the
files, so every reader gets the same types and the same rows for the same filter, and the units
are in the Arrow schema. evtorque's own readers take the new folders and those of key format 2
(hive partitions only in the folder names) alike.

The batch: a 120 s CSV cycle with and without regen (seed 0), the built-in artemis-urban with seed 1.
The reader lines below are the README's ("Reading a batch's datasets").
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.batch.run import run_batch
from evtorque.pipeline.outputs import read_metadata


def _csv_cycle(path: Path) -> Path:
    t_s = np.arange(0, 121)
    speed_kmh = 60.0 * np.sin(np.pi * t_s / 120.0)
    path.write_text("t_s,speed_kmh\n" + "\n".join(f"{t},{v:.3f}" for t, v in zip(t_s, speed_kmh)) + "\n")
    return path


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("readers")
    _csv_cycle(tmp / "hill.csv")
    (tmp / "b.toml").write_text('[[job]]\nkind = "cycle"\nname = "cyc"\ncycles = ["hill.csv"]\n\n'
                                '[[job]]\nkind = "cycle"\nname = "regen"\ncycles = ["hill.csv"]\nregen = true\n\n'
                                '[[job]]\nkind = "cycle"\nname = "art"\ncycles = ["artemis-urban"]\nseeds = [1]\n')
    manifest = run_batch(tmp / "b.toml", workers=1, out_dir=tmp / "out")
    assert manifest["status"] == "done", manifest.get("failed_jobs")
    rows = {name: rec["summary"]["samples"] for name, rec in manifest["jobs"].items()}
    return tmp / "out", rows


def test_every_reader_reads_the_provenance_columns_with_one_type(batch):
    out, rows = batch
    regen_rows = rows["regen/hill/seed=0"]
    total = sum(rows.values())
    datasets = out / "datasets"

    import pandas as pd
    df = pd.read_parquet(datasets)
    assert len(df) == total
    assert len(df[df.regen == 1]) == len(df[df.regen]) == regen_rows  # a bool column: 1 and True alike
    assert int(df.regen.astype(bool).sum()) == regen_rows
    assert len(pd.read_parquet(datasets, filters=[("regen", "==", True)])) == regen_rows
    assert df.dtypes["seed"] == np.int64 and df.dtypes["regen"] == np.bool_
    assert pd.api.types.is_string_dtype(df.dtypes["source"]) and set(df.source) == {"hill", "artemis-urban"}
    assert df.groupby("seed").size().to_dict() == {0: rows["cyc/hill/seed=0"] + regen_rows,
                                                   1: rows["art/artemis-urban/seed=1"]}
    assert set(df.job) == {"cyc", "regen", "art"} and set(df.vehicle) == {"leaf_2011"}

    import pyarrow.dataset as ds
    for table in (ds.dataset(datasets, format="parquet").to_table(),
                  ds.dataset(datasets, format="parquet", partitioning="hive").to_table()):
        assert table.num_rows == total
        assert [table.schema.field(c).type for c in ("source", "seed", "regen")] in (
            [pa.large_string(), pa.int64(), pa.bool_()], [pa.string(), pa.int64(), pa.bool_()])
    regen = ds.dataset(datasets, format="parquet").to_table(filter=ds.field("regen") == True)  # noqa: E712
    assert regen.num_rows == regen_rows
    schema = ds.dataset(datasets, format="parquet").schema
    assert schema.field("vx_mps").metadata[b"unit"] == b"m/s"
    assert schema.field("torque_nm").metadata[b"unit"] == b"Nm"
    assert b"unit" not in schema.field("regen").metadata  # a flag: a description, no unit

    import polars as pl
    lazy = pl.scan_parquet(datasets)
    assert lazy.filter(pl.col("regen")).collect().height == regen_rows
    assert lazy.filter(pl.col("regen") == 1).collect().height == regen_rows
    got = lazy.select("source", "seed", "regen").collect_schema()
    assert dict(got) == {"source": pl.String, "seed": pl.Int64, "regen": pl.Boolean}

    import duckdb
    rel = duckdb.sql(f"SELECT source, seed, regen FROM '{datasets}/**/*.parquet'")
    assert [str(t) for t in rel.types] == ["VARCHAR", "BIGINT", "BOOLEAN"]
    assert duckdb.sql(f"SELECT count(*) FROM '{datasets}/**/*.parquet' WHERE regen").fetchall()[0][0] == regen_rows
    assert duckdb.sql(f"SELECT count(*) FROM '{datasets}/**/*.parquet' WHERE regen = 1").fetchall()[0][0] == regen_rows

    import dask.dataframe as dd
    lazy = dd.read_parquet(datasets)
    assert lazy.dtypes["seed"] == np.int64 and lazy.dtypes["regen"] == np.bool_
    assert int(lazy[lazy.regen].shape[0].compute()) == regen_rows
    assert int((lazy.regen == 1).sum().compute()) == regen_rows


def test_a_file_says_what_its_columns_are(batch):
    out, _ = batch
    path = next((out / "datasets").rglob("*.parquet"))
    meta = read_metadata(path)
    columns = json.loads(meta["columns"])  # the JSON of before stays, with the new columns
    assert columns["vx_mps"].startswith("m/s") and columns["regen"].startswith("bool")
    schema = pq.read_schema(path)
    assert schema.field("t_s").metadata == {b"unit": b"s", b"description": b"time from run start"}
    assert schema.field("road_friction").metadata[b"unit"] == b"1"
    assert schema.field("seed").type == pa.int64()


def test_evtorque_reads_new_and_key_format_2_folders(batch, tmp_path):
    from evtorque.pipeline.coverage.analysis import coverage
    from evtorque.pipeline.dataset.io import dataset_paths, read_dataset
    from evtorque.pipeline.jobs.generate import cycle

    out, rows = batch
    # a key-format-2 folder: the dataset as a job wrote it, under hive folder names
    single = cycle(str(out.parent / "hill.csv"), tmp_path / "single")
    old = tmp_path / "old" / "datasets" / "source=hill" / "seed=0" / "vehicle=leaf_2011" / "regen=false" / "job=cyc"
    old.mkdir(parents=True)
    shutil.copy(tmp_path / "single" / "dataset.parquet", old / "cyc_hill_seed_0.parquet")
    (old_file,) = dataset_paths([tmp_path / "old" / "datasets"])
    assert read_dataset(old_file).content_hash == single["dataset_hash"]
    new_files = dataset_paths([out / "datasets"])
    assert len(new_files) == 3
    assert {read_dataset(p).name for p in new_files} == {"hill/seed=0", "artemis-urban/seed=1"}
    both = coverage([tmp_path / "old", out / "datasets"], tmp_path / "cov", figures=False)
    assert [d["samples"] for d in both["datasets"]] == [single["samples"], *(rows[k] for k in (
        "art/artemis-urban/seed=1", "cyc/hill/seed=0", "regen/hill/seed=0"))]
