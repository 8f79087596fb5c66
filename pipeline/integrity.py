"""The content hashes of the Parquet tables evtorque writes, and their check when one is read.

Every table `pipeline.outputs.write_table` writes carries in its key-value metadata
``content_hash`` (SHA-256 over the column names, dtypes and values of the whole table, what a
batch's manifest and the models' provenance record) and ``column_hashes`` (one SHA-256 per column,
over its Arrow type, nulls and values: a reader of some columns checks those without reading the
others, and the figure does not depend on the pandas version that reads it).

The check, `check_table`, on every table a reader takes (`pipeline.dataset.io.read_dataset`, the
realism reader): a file whose metadata says ``kind = dataset`` must carry a content hash; a file
of another evtorque kind (a trace) is checked where it has column hashes; a file without ``kind``
(written by another tool) is read as it is. A file with ``column_hashes`` is checked column by
column (the columns read, and that it holds the columns they list); an older file with only
``content_hash`` is read whole and checked against it. A mismatch, or a dataset without a hash,
is one line naming the file and how to skip the check: the environment variable
``EVTORQUE_SKIP_HASH_CHECK`` holds the files (separated by ``os.pathsep``) that are read without
it, or ``1`` for every file (a file edited on purpose, a logger's file relabelled by hand).

Three flipped bits in a torque page (46.5 -> 2.9 Nm) passed coverage and evaluate before it
(issue 27). The cost: `bench/integrity.py`.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Sequence

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from evtorque.pipeline.errors import InputError

SKIP_HASH_ENV = "EVTORQUE_SKIP_HASH_CHECK"
COLUMN_HASHES_KEY = "column_hashes"


def content_hash(df: pd.DataFrame) -> str:
    """SHA-256 over column names, dtypes and values (in order)."""
    digest = hashlib.sha256()
    for name in df.columns:
        col = df[name]
        digest.update(f"{name}:{col.dtype}".encode())
        if isinstance(col.dtype, pd.CategoricalDtype):  # the categories, then each row's code
            digest.update("\x1f".join(map(str, col.cat.categories)).encode())
            digest.update(np.ascontiguousarray(col.cat.codes.to_numpy(), dtype=np.int32).tobytes())
        elif col.dtype == object or pd.api.types.is_string_dtype(col.dtype):
            digest.update("\x1f".join(map(str, col.tolist())).encode())
        else:
            digest.update(np.ascontiguousarray(col.to_numpy()).tobytes())
    return digest.hexdigest()


def column_hashes(table: pa.Table) -> dict[str, str]:
    """SHA-256 of every column of an Arrow table (see `_column_digest`), by name."""
    return {name: _column_digest(table.column(name)) for name in table.column_names}


def _column_digest(column: pa.ChunkedArray) -> str:
    """SHA-256 over a column's logical content: its type (text for every string and dictionary
    type), which rows are null and the values; the same however the column is chunked or encoded."""
    arr = column.combine_chunks() if isinstance(column, pa.ChunkedArray) else column
    if pa.types.is_dictionary(arr.type):
        arr = arr.dictionary_decode()
    text = pa.types.is_string(arr.type) or pa.types.is_large_string(arr.type)
    digest = hashlib.sha256(b"text" if text else str(arr.type).encode())
    digest.update(len(arr).to_bytes(8, "little"))
    if arr.null_count:
        digest.update(np.packbits(arr.is_null().to_numpy(zero_copy_only=False)).tobytes())
    if text:
        arr = arr.cast(pa.large_string())
        _, offsets, data = arr.buffers()
        cuts = np.frombuffer(offsets, dtype=np.int64)[arr.offset:arr.offset + len(arr) + 1]
        digest.update((cuts - cuts[0]).tobytes())
        if data is not None:
            digest.update(memoryview(data)[int(cuts[0]):int(cuts[-1])])
    else:
        if arr.null_count:  # the nulls are hashed above; a fixed value keeps the buffer deterministic
            arr = pc.fill_null(arr, pa.scalar(False if pa.types.is_boolean(arr.type) else 0).cast(arr.type))
        digest.update(np.ascontiguousarray(arr.to_numpy(zero_copy_only=False)).tobytes())
    return digest.hexdigest()


def skipped(path: Path) -> bool:
    """Whether `SKIP_HASH_ENV` lets `path` be read without the check."""
    value = os.environ.get(SKIP_HASH_ENV, "").strip()
    if not value:
        return False
    if value == "1":
        return True
    wanted = Path(path).resolve()
    return any(item and Path(item).resolve() == wanted for item in value.split(os.pathsep))


def check_table(path: Path, table: pa.Table, meta: dict[str, str], file_columns: Sequence[str]) -> None:
    """Check the columns of `table`, read from the Parquet file `path` (key-value metadata `meta`,
    columns `file_columns`), against the file's hashes; InputError with one line otherwise (see
    the module's text for which files are checked and how)."""
    kind = meta.get("kind")
    if kind is None or skipped(path):
        return
    skip = f"set {SKIP_HASH_ENV}={path} to read it as it is"
    changed = "the file was changed after evtorque wrote it"
    recorded = meta.get(COLUMN_HASHES_KEY)
    if recorded is not None:
        try:
            hashes = json.loads(recorded)
        except (ValueError, RecursionError):
            hashes = None
        if not isinstance(hashes, dict) or not all(isinstance(v, str) for v in hashes.values()):
            raise InputError(f"{path}: metadata {COLUMN_HASHES_KEY} is not a table of hashes; expected the one "
                             f"evtorque writes ({skip})")
        added = [c for c in file_columns if c not in hashes]
        gone = [c for c in hashes if c not in file_columns]
        if added or gone:
            what = (f"column {added[0]!r} is in the file but not in its metadata's {COLUMN_HASHES_KEY}" if added
                    else f"column {gone[0]!r} of its metadata's {COLUMN_HASHES_KEY} is not in the file")
            raise InputError(f"{path}: {what} ({changed}); expected the columns it was written with ({skip})")
        for name in table.column_names:
            if _column_digest(table.column(name)) != hashes[name]:
                raise InputError(f"{path}: column {name!r} does not match its hash in the file's metadata ({changed}); "
                                 f"expected the values it was written with (make it again, or {skip})")
        return
    if "content_hash" not in meta:
        if kind == "dataset":
            raise InputError(f"{path}: metadata kind=dataset but no content_hash; expected the hash evtorque writes "
                             f"with every dataset ({skip})")
        return
    if kind != "dataset":  # an older trace: read by pandas, its dtypes (categories) are not what they were
        return
    whole = table if list(table.column_names) == list(file_columns) else pq.read_table(path)
    if not _whole_matches(whole.to_pandas(), meta["content_hash"]):
        raise InputError(f"{path}: its rows do not match the content_hash in its metadata ({changed}); expected "
                         f"the values it was written with (make it again, or {skip})")


def _whole_matches(frame: pd.DataFrame, expected: str) -> bool:
    """`content_hash` of an older file's whole table; string columns are tried under both dtype
    names pandas gave them (object before pandas 3, str since), as the hash includes the name."""
    if content_hash(frame) == expected:
        return True
    text = [c for c in frame.columns if pd.api.types.is_string_dtype(frame[c].dtype) and frame[c].dtype != object]
    return bool(text) and content_hash(frame.astype({c: object for c in text})) == expected
