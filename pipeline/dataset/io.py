"""The one reader and writer of dataset files (Parquet, the spec's column contract).

Every consumer (coverage, identification, realism, batch) reads through `read_dataset`, so a path
that is not a file, a file that is not Parquet, a missing column, an empty table, rows that do
not match the file's content hashes (`pipeline.integrity`) or a time grid that is not evenly
spaced gives the same one-line :class:`~pipeline.errors.InputError` everywhere.
"""

from __future__ import annotations

import glob
import json
import os
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from evtorque.pipeline.dataset.schema import DATASET_COLUMNS, PROVENANCE_COLUMNS, field_metadata
from evtorque.pipeline.errors import InputError, check_input_file
from evtorque.pipeline.integrity import COLUMN_HASHES_KEY, check_table
from evtorque.pipeline.outputs import decode_metadata, write_table


@dataclass(frozen=True)
class DatasetFile:
    """A dataset read from disk: its table, its key-value metadata and where it came from."""

    path: Path
    frame: pd.DataFrame
    meta: dict[str, str]

    @property
    def name(self) -> str:
        """``<source>/seed=<n>`` from the metadata (else the folder's name, else the file stem)."""
        return dataset_name(self.path, self.meta)

    @property
    def content_hash(self) -> str | None:
        return self.meta.get("content_hash")

    def sample_time_s(self) -> float:
        """The step of ``t_s`` (checked to be even), else the ``sample_time_s`` metadata, else 0.1 s."""
        try:
            sample_time_s = float(self.meta.get("sample_time_s", 0.1))
        except ValueError:
            raise InputError(f"{self.path}: metadata sample_time_s is {self.meta['sample_time_s']!r}; "
                             "expected a number of seconds") from None
        if "t_s" in self.frame and not _is_number_column(self.frame["t_s"]):
            raise InputError(f"{self.path}: t_s has dtype {self.frame['t_s'].dtype}; expected seconds from the run's "
                             "start (numbers, not timestamps: convert them to seconds first)")
        if "t_s" in self.frame and len(self.frame) >= 2:
            steps = np.diff(self.frame["t_s"].to_numpy(dtype=np.float64))
            if SEGMENT_COLUMN in self.frame:  # the grid is even inside each segment
                steps = steps[np.diff(self.frame[SEGMENT_COLUMN].to_numpy()) == 0]
            dt = float(np.median(steps))
            even = np.isclose(steps, dt, rtol=1e-6, atol=1e-9)
            if not (np.isfinite(steps).all() and dt > 0 and even.all()):
                bad = int(np.flatnonzero(~even)[0]) if not even.all() else 0
                raise InputError(f"{self.path}: t_s is not evenly spaced (step {steps[bad]!r} s at row "
                                 f"{bad + 1}, median {dt:g} s); expected a uniform time grid")
            sample_time_s = dt
        return sample_time_s


# A dataset may hold several experiments (stretches cut from laps): rows with one value of this
# column are one experiment on an even time grid; identification never joins two.
SEGMENT_COLUMN = "segment"


def _not_parquet(path: Path, exc: Exception) -> InputError:
    return InputError(f"{path}: not a readable Parquet file ({type(exc).__name__}); expected a "
                      "dataset written by evtorque generate or cycle")


def dataset_schema(path: str | Path) -> pa.Schema:
    """The Parquet schema of a dataset file (InputError naming it if it is not a readable
    Parquet file)."""
    path = check_input_file(path, "a dataset.parquet file")
    try:
        return pq.read_schema(path)
    except Exception as exc:  # pyarrow raises several types for a file that is not Parquet
        raise _not_parquet(path, exc) from None


def read_dataset(path: str | Path, columns: Sequence[str] | None = None, *, optional: Sequence[str] = (),
                 numeric: Sequence[str] = ()) -> DatasetFile:
    """Read a dataset file (all contract columns, or only `columns`, which must all be there).

    `optional`: columns read too where the file has them; `numeric`: columns that must hold
    numbers. Raises InputError with one line naming the file.
    """
    path = Path(path)
    schema = dataset_schema(path)
    wanted = list(dict.fromkeys(columns or DATASET_COLUMNS))
    missing = [c for c in wanted if c not in schema.names]
    if missing:
        raise InputError(f"{path}: no column {missing[0]!r}; expected the dataset columns {', '.join(wanted)}")
    wanted += [c for c in optional if c in schema.names and c not in wanted]
    meta = decode_metadata(schema.metadata)
    try:
        table = pq.read_table(path, columns=wanted)
        check_table(path, table, meta, schema.names)  # its content hashes (pipeline.integrity)
        frame = table.to_pandas()
    except InputError:
        raise
    except Exception as exc:  # a damaged file whose footer is still readable
        raise _not_parquet(path, exc) from None
    if frame.empty:
        raise InputError(f"{path}: dataset is empty; expected at least one row")
    for col in numeric:
        if not _is_number_column(frame[col]):
            raise InputError(f"{path}: column {col!r} has dtype {frame[col].dtype}; expected numbers")
        values = frame[col].to_numpy(dtype=np.float64)
        infinite = np.isinf(values)
        if infinite.any():
            raise InputError(f"{path}: column {col!r}: {int(infinite.sum())} values are infinite (first at row "
                             f"{int(np.argmax(infinite))}); expected finite numbers")
    return DatasetFile(path, frame, meta)


def _is_number_column(series: pd.Series) -> bool:
    """Numbers: not booleans (a true/false column is no pedal or speed), not timestamps."""
    return (pd.api.types.is_numeric_dtype(series) and not pd.api.types.is_bool_dtype(series))


def write_dataset(df: pd.DataFrame, path: Path, metadata: dict[str, object], vehicle) -> str:
    """Write a dataset table with its provenance; returns the content hash.

    road_class is a plain string column (`pipeline.dataset.drive.drive_to_frame`) with
    dictionary-encoded pages: a Parquet dictionary type would read back as a categorical whose
    categories dask.dataframe cannot know before it reads every file, so its lazy frames would
    disagree with their results.
    """
    return write_table(df, path, {**metadata, "kind": "dataset", "vehicle": vehicle_metadata(vehicle),
                                  "columns": DATASET_COLUMNS}, dictionary=("road_class",),
                       fields=field_metadata(df.columns))


def write_with_provenance(src: Path, dest: Path, values: dict[str, object]) -> str:
    """Write the dataset file `src` again as `dest` with what made it as constant columns
    (`values`: every key of `PROVENANCE_COLUMNS`, in its order, appended after the rows' own
    columns); returns the new content hash. Its key-value metadata stays, with the new hashes
    and the new columns in ``columns``.
    """
    if list(values) != list(PROVENANCE_COLUMNS):
        raise ValueError(f"values: keys {list(values)}; expected {list(PROVENANCE_COLUMNS)}")
    table = pq.read_table(src)
    meta = decode_metadata(table.schema.metadata)
    for key in ("evtorque_version", "content_hash", COLUMN_HASHES_KEY):  # write_table makes them anew
        meta.pop(key, None)
    frame = table.to_pandas()
    clash = [name for name in values if name in frame.columns]
    if clash:
        raise ValueError(f"{src}: already has a column {clash[0]!r}")
    n_rows = len(frame)
    for name, value in values.items():
        kind = PROVENANCE_COLUMNS[name][0]
        frame[name] = (np.full(n_rows, int(value), dtype=np.int64) if kind == "int64" else
                       np.full(n_rows, bool(value), dtype=np.bool_) if kind == "bool" else
                       pd.Series([str(value)] * n_rows, dtype=frame["road_class"].dtype
                                 if "road_class" in frame else None))
    try:
        columns = json.loads(meta.get("columns", "{}"))
    except (ValueError, RecursionError):
        columns = {}
    meta["columns"] = {**(columns if isinstance(columns, dict) else {}),
                       **{name: f"{kind}, {meaning}" for name, (kind, meaning) in PROVENANCE_COLUMNS.items()}}
    strings = [name for name, (kind, _) in PROVENANCE_COLUMNS.items() if kind == "string"]
    return write_table(frame, dest, meta, dictionary=("road_class", *strings), fields=field_metadata(frame.columns))


def dataset_name(path: Path, meta: dict) -> str:
    """``<source>/seed=<n>`` (the seed where the metadata has one), else the folder's name, else the stem."""
    base = meta.get("source") or Path(path).parent.name or Path(path).stem
    return f"{base}/seed={meta['seed']}" if meta.get("seed") not in (None, "") else base


def distinct_names(files: Sequence[DatasetFile], reserved: Sequence[str] = ()) -> list[str]:
    """Names that tell `files` apart: `DatasetFile.name`, then for files that share one
    ``/manoeuvres`` for a file of manoeuvre stretches (a lap's gap filling, ``segments`` in its
    metadata), the lap's road surface (``/surface=snow``; none for a dry lap), their vehicle
    (``/vehicle=<name>``) and regen (``/regen=true``), then ``#2``, ``#3``; a name in `reserved`
    counts as taken."""
    names = [f.name for f in files]
    for extra in (_segments_part, _surface_part, _vehicle_part, _regen_part):
        counts = Counter(list(names) + list(reserved))
        names = [n + extra(f) if counts[n] > 1 else n for n, f in zip(names, files)]
    taken, out = set(reserved), []
    for name in names:
        unique, k = name, 2
        while unique in taken:
            unique, k = f"{name}#{k}", k + 1
        taken.add(unique)
        out.append(unique)
    return out


def _segments_part(f: DatasetFile) -> str:
    return "/manoeuvres" if f.meta.get("segments") else ""


def _surface_part(f: DatasetFile) -> str:
    try:
        plan = json.loads(f.meta["surface"])["plan"]
    except (KeyError, TypeError, ValueError, RecursionError):
        return ""  # a dry lap (null), a cycle, a file of another tool
    return f"/surface={plan.get('lap')}" + ("+stretches" if plan.get("stretches") else "")


def _vehicle_part(f: DatasetFile) -> str:
    try:
        return f"/vehicle={json.loads(f.meta['vehicle'])['name']}"
    except (KeyError, TypeError, ValueError, RecursionError):
        return ""


def _regen_part(f: DatasetFile) -> str:
    return f"/regen={f.meta['regen'].lower()}" if f.meta.get("regen") else ""


def dataset_paths(items, *, what: str = "datasets") -> list[Path]:
    """The dataset files that command-line style arguments name, in order, each once.

    Each item is a dataset file, a folder or a glob (``*``, ``?``, ``[``; ``**`` spans folders).
    A folder with a ``dataset.parquet`` (a generate or cycle output) gives that file; any other
    folder gives every evtorque dataset below it (a batch folder, its ``datasets/``, one folder
    of it such as ``source-rwd_loop/seed-2``, a folder of files), in natural order (seed-2 before
    seed-10);
    trace files and other Parquet files there are left out. Raises InputError for an item that
    matches nothing or is empty (it would be the current folder: say ``.`` for that).
    """
    items = [items] if isinstance(items, (str, os.PathLike)) else list(items or [])
    found: list[Path] = []
    for item in items:
        text = os.fspath(item)
        if not text.strip():  # Path('') is the current folder: every dataset below it (68 s of reading)
            raise InputError(f"{text!r}: an empty dataset argument; expected {what} (a dataset.parquet, a folder "
                             "of datasets or a glob; '.' for the current folder)")
        path = Path(text)
        if path.exists():
            found += _expand(path)
        elif any(c in text for c in "*?["):
            matches = sorted(glob.glob(text, recursive=True), key=_natural)
            if not matches:
                raise InputError(f"{text}: the pattern matches no file or folder; expected {what} "
                                 "(dataset.parquet files, their folders or globs over them)")
            for match in matches:
                found += _expand(Path(match))
        else:
            raise InputError(f"{text}: no such file or folder; expected {what} (a dataset.parquet, "
                             "a folder of datasets such as a batch's datasets/, or a glob)")
    return list(dict.fromkeys(found))


def _expand(path: Path) -> list[Path]:
    if not path.is_dir():
        return [path]
    if (path / "dataset.parquet").is_file():
        return [path / "dataset.parquet"]
    files = [p for p in sorted(path.rglob("*.parquet"), key=_natural) if _is_dataset(p)]
    if not files:
        raise InputError(f"{path}: no evtorque dataset in this folder or below it; expected a dataset.parquet, "
                         "a generate or cycle output folder or a batch's datasets/ folder")
    return files


def _is_dataset(path: Path) -> bool:
    """An evtorque dataset (metadata kind), or a Parquet file without that key that is not a trace.
    Only regular files are opened (a FIFO in a folder would block the read)."""
    if not path.is_file():
        return False
    try:
        meta = decode_metadata(pq.read_schema(path).metadata)
    except Exception:  # not Parquet: read_dataset names it when asked for it directly
        return False
    return meta.get("kind", "dataset") == "dataset"


def _natural(text) -> list:
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", os.fspath(text))]


def vehicle_metadata(vehicle) -> str:
    from evtorque.vehicle import vehicle_params_dict

    return json.dumps(vehicle_params_dict(vehicle), sort_keys=True)
