"""The one reader and writer of dataset files (Parquet, the spec's column contract).

Every consumer (coverage, identification, realism, batch) reads through `read_dataset`, so a path
that is not a file, a file that is not Parquet, a missing column, an empty table or a time grid
that is not evenly spaced gives the same one-line :class:`~pipeline.errors.InputError` everywhere.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
import pandas as pd
import pyarrow.parquet as pq

from pipeline.dataset.schema import DATASET_COLUMNS
from pipeline.errors import InputError, check_input_file
from pipeline.outputs import decode_metadata, write_table


@dataclass(frozen=True)
class DatasetFile:
    """A dataset read from disk: its table, its key-value metadata and where it came from."""

    path: Path
    frame: pd.DataFrame
    meta: dict[str, str]

    @property
    def name(self) -> str:
        """The ``source`` metadata, else the folder's name, else the file stem."""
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


def read_dataset(path: str | Path, columns: Sequence[str] | None = None, *, optional: Sequence[str] = (),
                 numeric: Sequence[str] = ()) -> DatasetFile:
    """Read a dataset file (all contract columns, or only `columns`, which must all be there).

    `optional`: columns read too where the file has them; `numeric`: columns that must hold
    numbers. Raises InputError with one line naming the file.
    """
    path = check_input_file(path, "a dataset.parquet file")
    try:
        schema = pq.read_schema(path)
    except Exception as exc:  # pyarrow raises several types for a file that is not Parquet
        raise _not_parquet(path, exc) from None
    wanted = list(dict.fromkeys(columns or DATASET_COLUMNS))
    missing = [c for c in wanted if c not in schema.names]
    if missing:
        raise InputError(f"{path}: no column {missing[0]!r}; expected the dataset columns {', '.join(wanted)}")
    wanted += [c for c in optional if c in schema.names and c not in wanted]
    try:
        frame = pq.read_table(path, columns=wanted).to_pandas()
    except Exception as exc:  # a damaged file whose footer is still readable
        raise _not_parquet(path, exc) from None
    if frame.empty:
        raise InputError(f"{path}: dataset is empty; expected at least one row")
    for col in numeric:
        if not pd.api.types.is_numeric_dtype(frame[col]):
            raise InputError(f"{path}: column {col!r} has dtype {frame[col].dtype}; expected numbers")
    return DatasetFile(path, frame, decode_metadata(schema.metadata))


def write_dataset(df: pd.DataFrame, path: Path, metadata: dict[str, object], vehicle) -> str:
    """Write a dataset table with its provenance; returns the content hash."""
    return write_table(df, path, {**metadata, "kind": "dataset", "vehicle": vehicle_metadata(vehicle),
                                  "columns": DATASET_COLUMNS})


def dataset_name(path: Path, meta: dict) -> str:
    return meta.get("source") or Path(path).parent.name or Path(path).stem


def vehicle_metadata(vehicle) -> str:
    from vehicle import vehicle_params_dict

    return json.dumps(vehicle_params_dict(vehicle), sort_keys=True)
