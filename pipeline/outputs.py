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
import re
import shutil
import tempfile
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from ident.persist import replace_dir
from pipeline.errors import InputError


def evtorque_version() -> str:
    try:
        return version("evtorque")
    except PackageNotFoundError:
        return "0+unknown"


@contextlib.contextmanager
def staged_output(out_dir: str | os.PathLike, owned: tuple[str, ...] = ()):
    """A staging folder inside `out_dir` whose files are renamed into `out_dir` on success.

    `owned`: names this kind of output writes; those an earlier run left that this run did not
    make (figures of a run with figures on) are removed, so `out_dir` never mixes two runs.
    """
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"{out_dir}: exists and is not a directory; expected an output directory")
    existed = out_dir.exists()
    out_dir.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=".staging-", dir=out_dir))
    try:
        yield stage
        made = set()
        for child in sorted(stage.iterdir()):
            made.add(child.name)
            target = out_dir / child.name
            if target.is_dir() and not target.is_symlink():
                replace_dir(child, target)
            else:
                os.replace(child, target)
        for name in owned:
            stale = out_dir / name
            if name not in made and stale.is_dir() and not stale.is_symlink():
                shutil.rmtree(stale)
            elif name not in made and stale.exists():
                stale.unlink()
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        if not existed:
            shutil.rmtree(out_dir, ignore_errors=True)
        raise
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)


def relative_path(path: str | os.PathLike, root: str | os.PathLike) -> str:
    """`path` as an output of the folder `root` records it: relative to `root` (``/`` separators),
    so the folder can move (with what it points to) and still say where its inputs are."""
    return Path(os.path.relpath(Path(path).resolve(), Path(root).resolve())).as_posix()


def slug(name: str, empty: str = "data") -> str:
    """A name as one file or folder name: ``lap/rwd_loop/seed=0`` -> ``lap_rwd_loop_seed_0``."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_") or empty


def toml_value(value) -> str:
    """A TOML literal of a bool, number, string, list or flat table (the scenario writers' one)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"no TOML literal for {type(value).__name__}")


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


def write_table(df: pd.DataFrame, path: Path, metadata: dict[str, object], *, dictionary=()) -> str:
    """Write `df` to Parquet with key-value metadata; returns the content hash.

    Values of `metadata` that are not strings are stored as JSON. `dictionary`: more columns
    (besides the categories) whose pages are dictionary-encoded.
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
    categories = [f.name for f in table.schema if pa.types.is_dictionary(f.type) or f.name in dictionary]
    pq.write_table(table, path, compression="snappy", write_statistics=True, use_dictionary=categories)
    return digest


def decode_metadata(raw: dict[bytes, bytes] | None) -> dict[str, str]:
    """Parquet key-value metadata as text (the one place it is decoded)."""
    return {k.decode("utf-8", "replace"): v.decode("utf-8", "replace") for k, v in (raw or {}).items()}


def read_metadata(path: Path) -> dict[str, str]:
    return decode_metadata(pq.read_schema(path).metadata)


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
