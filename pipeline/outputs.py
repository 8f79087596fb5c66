"""Output folders and Parquet tables that are never left half-written.

`staged_output(out_dir)` yields a hidden staging folder beside the outputs; on success every file
in it is renamed into `out_dir` (rename is atomic on one file system), on any exception the
staging folder is removed and, if `out_dir` did not exist before, `out_dir` too.
`write_table` writes a Parquet file whose key-value metadata records what made it, including a
content hash over the column data, so the same inputs give the same bytes.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import tempfile
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq


def evtorque_version() -> str:
    try:
        return version("evtorque")
    except PackageNotFoundError:
        return "0+unknown"


@contextlib.contextmanager
def staged_output(out_dir: str | os.PathLike):
    out_dir = Path(out_dir)
    existed = out_dir.exists()
    out_dir.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=".staging-", dir=out_dir))
    try:
        yield stage
        for child in sorted(stage.iterdir()):
            target = out_dir / child.name
            if target.is_dir() and not target.is_symlink():
                shutil.rmtree(target)
            os.replace(child, target)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        if not existed:
            shutil.rmtree(out_dir, ignore_errors=True)
        raise
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)


def file_sha256(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes (read in 1 MiB blocks)."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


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


def write_table(df: pd.DataFrame, path: Path, metadata: dict[str, object]) -> str:
    """Write `df` to Parquet with key-value metadata; returns the content hash.

    Values of `metadata` that are not strings are stored as JSON.
    """
    digest = content_hash(df)
    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = {k: v if isinstance(v, str) else json.dumps(v, sort_keys=True, default=_json_default)
            for k, v in metadata.items()}
    meta["evtorque_version"] = evtorque_version()
    meta["content_hash"] = digest
    kv = {k.encode(): v.encode() for k, v in sorted(meta.items())}
    table = table.replace_schema_metadata(kv)  # drop pandas' own metadata: same bytes every time
    # snappy: fastest to write, read everywhere; dictionary encoding where the column is a
    # category (trying it on float columns only costs time: their values hardly repeat)
    categories = [f.name for f in table.schema if pa.types.is_dictionary(f.type)]
    pq.write_table(table, path, compression="snappy", write_statistics=True, use_dictionary=categories)
    return digest


def read_metadata(path: Path) -> dict[str, str]:
    meta = pq.read_schema(path).metadata or {}
    return {k.decode(): v.decode() for k, v in meta.items()}


def write_json(path: Path, data: dict) -> None:
    path.write_text(json.dumps(data, indent=2, sort_keys=False, default=_json_default) + "\n")


def _json_default(value):
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.floating,)):
        return float(value)
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")
