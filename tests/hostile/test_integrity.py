"""Datasets whose rows changed after evtorque wrote them: every reader checks the content hashes
(`pipeline.integrity`), refuses a mismatch with one line that names the file and says how to skip
the check, and reads files of other tools (no evtorque metadata) as they are (issue 27, item 10)."""

import struct

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.dataset.io import read_dataset
from evtorque.pipeline.integrity import COLUMN_HASHES_KEY, SKIP_HASH_ENV

MISMATCH = r"column 'torque_nm' does not match its hash in the file's metadata \(the file was changed after " \
           r"evtorque wrote it\); expected the values it was written with \(make it again, or set " \
           r"EVTORQUE_SKIP_HASH_CHECK=.*flipped\.parquet to read it as it is\)"


def _flip_bits(source, target):
    """Three flipped bits in one torque value of the file's bytes (a value stored once: the page
    is snappy-compressed, its literals are the values' bytes); returns (row, before, after)."""
    raw = source.read_bytes()
    torque = pq.read_table(source, columns=["torque_nm"]).column("torque_nm").to_numpy()
    row = next(k for k, v in enumerate(torque) if abs(v) > 40 and raw.count(struct.pack("<d", v)) == 1)
    at = raw.index(struct.pack("<d", torque[row]))
    damaged = bytearray(raw)
    damaged[at + 6] ^= 0b111
    target.write_bytes(bytes(damaged))
    return row, torque[row], pq.read_table(target, columns=["torque_nm"]).column("torque_nm")[row].as_py()


@pytest.fixture
def flipped(urban_dataset, tmp_path):
    path = tmp_path / "flipped.parquet"
    row, before, after = _flip_bits(urban_dataset, path)
    assert after != before and np.isfinite(after)  # a plausible moment, not a damaged page
    return path


def test_flipped_bits_are_refused_by_every_reader(cli, flipped, tiny_model, tmp_path):
    """Three flipped bits in a torque page (46.5 -> 2.9 Nm) passed coverage and evaluate."""
    cli.refused(MISMATCH, "coverage", flipped, "--out", tmp_path / "cov", watch=[tmp_path])
    cli.refused(MISMATCH, "evaluate", "--model", tiny_model, "--data", flipped, "--out", tmp_path / "eval",
                watch=[tmp_path])
    cli.refused(MISMATCH, "train", "--data", flipped, "--out", tmp_path / "m", watch=[tmp_path])


def test_a_reader_of_other_columns_and_the_skip_switch(flipped, monkeypatch):
    read_dataset(flipped, ["pedal_pct", "vx_mps"])  # the columns it reads are as written
    monkeypatch.setenv(SKIP_HASH_ENV, str(flipped))  # a file edited on purpose
    assert len(read_dataset(flipped).frame) > 0
    monkeypatch.setenv(SKIP_HASH_ENV, "1")  # every file
    read_dataset(flipped)
    monkeypatch.setenv(SKIP_HASH_ENV, str(flipped.with_name("other.parquet")))
    with pytest.raises(Exception, match=MISMATCH):
        read_dataset(flipped)


def _rewrite(source, target, change_meta=lambda m: m, change_frame=lambda df: df):
    """The file's table written again with its (changed) evtorque metadata, as an editor keeping
    the metadata would."""
    table = pq.read_table(source)
    meta = change_meta({k.decode(): v.decode() for k, v in table.schema.metadata.items()})
    out = pa.Table.from_pandas(change_frame(table.to_pandas()), preserve_index=False)
    pq.write_table(out.replace_schema_metadata({k.encode(): v.encode() for k, v in meta.items()}), target)
    return target


def _without(*keys):
    return lambda meta: {k: v for k, v in meta.items() if k not in keys}


def _edit_torque(df):
    df.loc[100, "torque_nm"] += 1.0
    return df


@pytest.mark.parametrize("name, change_meta, change_frame, pattern", [
    ("nohash.parquet", _without("content_hash", COLUMN_HASHES_KEY), lambda df: df,
     r"nohash\.parquet: metadata kind=dataset but no content_hash; expected the hash evtorque writes with every "
     r"dataset \(set EVTORQUE_SKIP_HASH_CHECK=.*nohash\.parquet to read it"),
    # a file of before the column hashes: checked against the whole table's content_hash
    ("older.parquet", _without(COLUMN_HASHES_KEY), _edit_torque,
     r"older\.parquet: its rows do not match the content_hash in its metadata"),
    ("added.parquet", lambda m: m, lambda df: df.assign(note=1.0),
     r"added\.parquet: column 'note' is in the file but not in its metadata's column_hashes"),
])
def test_edited_files_that_keep_the_metadata(cli, urban_dataset, tmp_path, name, change_meta, change_frame, pattern):
    path = _rewrite(urban_dataset, tmp_path / name, change_meta, change_frame)
    cli.refused(pattern, "coverage", path, "--out", tmp_path / "cov", watch=[tmp_path])


def test_files_that_are_as_written_are_read(urban_dataset, tmp_path):
    older = _rewrite(urban_dataset, tmp_path / "older.parquet", _without(COLUMN_HASHES_KEY))
    assert read_dataset(older, ["torque_nm"]).frame["torque_nm"].equals(read_dataset(urban_dataset).frame["torque_nm"])
    other = tmp_path / "other.parquet"  # another tool's file: no evtorque metadata, read as it is
    pd.read_parquet(urban_dataset).pipe(_edit_torque).to_parquet(other)
    read_dataset(other)


def test_realism_checks_too(cli, urban_dataset, tmp_path):
    def faster(df):
        df.loc[200, "vx_mps"] *= 1.5
        return df
    path = _rewrite(urban_dataset, tmp_path / "edited.parquet", change_frame=faster)
    cli.refused(r"edited\.parquet: column 'vx_mps' does not match its hash", "realism", path, watch=[tmp_path])
