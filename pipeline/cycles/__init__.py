"""Drive cycles: built-in Artemis-style cycles and the import of measured cycles from CSV.

`base` holds the cycle record, `artemis` the generator, `csv_file` the CSV import; this module
resolves a command-line argument to a cycle.
"""

from __future__ import annotations

from pathlib import Path

from evtorque.pipeline.cycles.artemis import artemis_cycle
from evtorque.pipeline.cycles.base import CYCLE_NAMES, CycleTrace
from evtorque.pipeline.cycles.csv_file import load_cycle_csv
from evtorque.pipeline.errors import InputError

__all__ = ["CYCLE_NAMES", "CycleTrace", "artemis_cycle", "load_cycle_csv", "resolve_cycle"]



def resolve_cycle(name_or_path, *, seed: int | None = None, sample_time_s: float = 0.1,
                  **csv_options) -> CycleTrace:
    """A built-in cycle by name, or a CSV file by path.

    Parameters
    ----------
    name_or_path : str or Path
        One of :data:`CYCLE_NAMES`, or the path of a CSV file.
    seed : int, optional
        Seed of a built-in cycle (default 0); refused with a CSV file, which does not use it.
    sample_time_s : float
        Grid step in s.
    **csv_options
        ``time_column``, ``speed_column``, ``unit``, ``grade_column`` of :func:`load_cycle_csv`;
        only for CSV files.
    """
    text = str(name_or_path)
    if text in CYCLE_NAMES:
        if csv_options:
            raise InputError(f"cycle {text!r}: {', '.join(sorted(csv_options))} apply only to CSV "
                             "files; expected no CSV options with a built-in cycle")
        return artemis_cycle(text, seed=0 if seed is None else seed, sample_time_s=sample_time_s)
    if not Path(text).exists():
        raise InputError(f"cycle {text!r}: not a built-in cycle and no such file; expected one of "
                         f"{', '.join(CYCLE_NAMES)} or the path of a CSV file")
    if seed is not None:  # it would be ignored: the same cycle under another seed's name
        raise InputError(f"cycle {text!r}: seed {seed!r} applies only to the built-in cycles (the Artemis-style "
                         "generator); expected no seed with a CSV file")
    return load_cycle_csv(text, sample_time_s=sample_time_s, **csv_options)
