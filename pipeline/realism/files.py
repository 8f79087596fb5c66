"""Realism of files: dataset.parquet, trace.parquet or a cycle CSV, and the ``realism`` job.

:func:`realism_job` is the one function ``evtorque realism FILE... [--out DIR]`` calls: it reads
and checks every file first, so bad input raises :class:`~pipeline.errors.InputError` (one
line naming the file and the fault) before anything is written; outputs go through
:func:`pipeline.outputs.staged_output`, so a failure leaves nothing half-written.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from evtorque.pipeline.errors import InputError, check_input_file
from evtorque.pipeline.realism import realism_figures

MIN_DURATION_S = 60.0
# speed, elevation and limit columns of the two Parquet kinds (time is t_s in both)
_PARQUET_KINDS = {
    "dataset": {"speed": "vx_mps", "elevation": "elevation_m", "limit": "speed_limit_mps",
                "pedal": "pedal_pct", "torque": "torque_nm"},
    "trace": {"speed": "speed_mps", "elevation": "z_m", "limit": "speed_limit_mps"},
}
_EXPECTED = "expected a dataset.parquet, a trace.parquet or a drive-cycle CSV"


@dataclasses.dataclass(frozen=True)
class SpeedTrace:
    """What the realism figures need from a file.

    Attributes
    ----------
    name : str
        ``<source>/seed=<n>`` from the Parquet metadata (as coverage and train name datasets),
        else the file stem (the CSV cycle's name).
    path : Path
    t_s : ndarray of shape (n_samples,), s, strictly increasing
    speed_mps : ndarray of shape (n_samples,), m/s, finite
    elevation_m, speed_limit_mps : ndarray of shape (n_samples,) or None, m and m/s
    segment : ndarray of shape (n_samples,) or None
        The stretches of a measured log (time holes between them are never interpolated).
    pedal_pct, torque_nm : ndarray of shape (n_samples,) or None, % and Nm
        Accelerator pedal and motor torque of a dataset (None for traces and cycles).
    """

    name: str
    path: Path
    t_s: np.ndarray
    speed_mps: np.ndarray
    elevation_m: np.ndarray | None = None
    speed_limit_mps: np.ndarray | None = None
    segment: np.ndarray | None = None
    pedal_pct: np.ndarray | None = None
    torque_nm: np.ndarray | None = None

    def figures(self) -> dict:
        """Its realism figures (:func:`pipeline.realism.realism_figures`)."""
        return realism_figures(self.t_s, self.speed_mps, elevation_m=self.elevation_m,
                               speed_limit_mps=self.speed_limit_mps, segment=self.segment,
                               pedal_pct=self.pedal_pct, torque_nm=self.torque_nm)


def read_speed_trace(path) -> SpeedTrace:
    """Read and check one file.

    Raises
    ------
    InputError
        One line naming the file: not a Parquet or CSV file, no time or speed column, NaN
        speeds (how many, first time), time not strictly increasing, less than 60 s of data.
    """
    path = check_input_file(path, _EXPECTED.removeprefix("expected "))
    suffix = path.suffix.lower()
    if suffix == ".parquet":
        trace = _read_parquet(path)
    elif suffix == ".csv":
        trace = _read_csv(path)
    else:
        raise InputError(f"{path}: not a Parquet or CSV file (suffix {path.suffix or 'none'!r}); "
                         f"{_EXPECTED}")
    _check(trace)
    return trace


def realism_of_file(path) -> dict:
    """The ``realism`` block (trip, dynamics, human) of one file; see :func:`realism_figures`."""
    return read_speed_trace(path).figures()


def realism_job(paths, out_dir=None, *, against=None, overwrite: bool = False) -> dict:
    """Realism figures of every file; with ``out_dir``, write realism.json and the figures.

    Parameters
    ----------
    paths : sequence of str or Path
        dataset.parquet, trace.parquet or cycle CSV files.
    out_dir : str or Path, optional
        Output folder; created if needed, written through a staging folder. New, empty or an
        earlier realism output (replaced as a whole); any other folder only with `overwrite`.
    against : sequence of str or Path, optional
        Measured logs (datasets of ``evtorque log import``: files, folders or globs) to judge
        the files against (:mod:`pipeline.realism.against`): the ``against`` block, and
        against.png with `out_dir`.

    Returns
    -------
    dict
        ``files`` (list of ``{"name", "path"}``; with `out_dir` the paths are relative to it),
        ``realism`` (name -> trip / dynamics / human / pedal), ``figures`` (file names written,
        empty without ``out_dir``); with `against` also ``against``: ``logs`` (names and paths),
        ``log_figures`` (each log's realism), ``spread`` (each judged figure over the logs),
        ``judged`` (file -> figure -> value, within_range, within_iqr), ``summary`` (file ->
        counts and the figures outside), ``safd_distance`` (file -> Hellinger distances to the
        pooled logs) and ``noise_floor`` (the logs' distances among themselves). Names are
        unique (a repeated name gets ``-2``, ``-3``, ...). The same dict is realism.json.

    Raises
    ------
    InputError
        No files, or a bad file (see :func:`read_speed_trace`), a log that is also a file;
        nothing is written.
    """
    paths = [Path(p) for p in paths]
    if not paths:
        raise InputError("paths: no files given; " + _EXPECTED)
    log_paths = []
    if against is not None:
        from evtorque.pipeline.dataset.io import dataset_paths

        log_paths = dataset_paths(against, what="logs of --against (datasets of evtorque log import)")
        both = sorted({p.resolve() for p in paths} & {p.resolve() for p in log_paths})
        if both:
            raise InputError(f"{both[0]}: given both as a FILE and as a log of --against; expected the logs "
                             "apart from the files they judge")
    if out_dir is not None:
        from evtorque.pipeline.outputs import check_output_dir

        check_output_dir(out_dir, "realism", overwrite=overwrite, inputs=paths + log_paths)
    traces = _unique_names([read_speed_trace(p) for p in paths])
    logs = _unique_names([read_speed_trace(p) for p in log_paths])
    result = {
        "files": [{"name": tr.name, "path": str(tr.path)} for tr in traces],
        "realism": {tr.name: tr.figures() for tr in traces},
        "figures": [],
    }
    if logs:
        result["against"] = _against(traces, logs, result["realism"])
    if out_dir is not None:
        from evtorque.pipeline.outputs import relative_path, staged_output, write_json
        from evtorque.pipeline.realism.plots import against_figure, safd_figure

        for item in result["files"] + result.get("against", {}).get("logs", []):
            item["path"] = relative_path(item["path"], out_dir)  # where the files are, relative to realism.json
        with staged_output(out_dir, "realism", overwrite=overwrite, inputs=paths + log_paths) as stage:
            figures = [safd_figure([(tr.name, tr.t_s, tr.speed_mps) for tr in traces], stage)]
            if logs:
                figures.append(against_figure(traces, logs, result["against"], stage))
            result["figures"] = [f.name for f in figures]
            write_json(stage / "realism.json", result)
    return result


def _against(traces, logs, realism) -> dict:
    from evtorque.pipeline.realism.against import MovingSeconds, judge, log_spread, noise_floor, safd_distance, summarise_judgement

    log_figures = {log.name: log.figures() for log in logs}
    spread = log_spread(log_figures)
    log_seconds = {log.name: MovingSeconds.of_trace(log.t_s, log.speed_mps, log.segment) for log in logs}
    pooled = MovingSeconds.pooled(log_seconds.values())
    judged = {tr.name: judge(realism[tr.name], spread) for tr in traces}
    return {
        "logs": [{"name": log.name, "path": str(log.path)} for log in logs],
        "log_figures": log_figures,
        "spread": spread,
        "judged": judged,
        "summary": {name: summarise_judgement(j) for name, j in judged.items()},
        "safd_distance": {tr.name: safd_distance(MovingSeconds.of_trace(tr.t_s, tr.speed_mps, tr.segment), pooled)
                          for tr in traces},
        "noise_floor": noise_floor(log_seconds),
    }


# ---- readers --------------------------------------------------------------------------------
def _load_cycle_csv(path: Path):
    # the one place that names the CSV reader's module (moving to the package pipeline.cycles)
    from evtorque.pipeline.cycles import load_cycle_csv

    return load_cycle_csv(path)


def _read_csv(path: Path) -> SpeedTrace:
    cycle = _load_cycle_csv(path)  # raises InputError naming the file for bad rows
    elevation = None
    if cycle.grade_pct is not None:  # elevation from the grade along the distance driven
        g = np.asarray(cycle.grade_pct, dtype=float) / 100.0
        ds = np.concatenate([[0.0], 0.5 * (cycle.speed_mps[1:] + cycle.speed_mps[:-1])
                             * np.diff(cycle.t_s)])
        elevation = np.cumsum(ds * g / np.sqrt(1.0 + g * g))
    return SpeedTrace(name=cycle.name or path.stem, path=path, t_s=np.asarray(cycle.t_s, float),
                      speed_mps=np.asarray(cycle.speed_mps, float), elevation_m=elevation)


def _read_parquet(path: Path) -> SpeedTrace:
    import pyarrow as pa
    import pyarrow.parquet as pq

    from evtorque.pipeline.integrity import check_table
    from evtorque.pipeline.outputs import decode_metadata

    try:
        schema = pq.read_schema(path)
    except (pa.ArrowInvalid, OSError) as exc:
        raise InputError(f"{path}: not a Parquet file ({str(exc).splitlines()[0]}); "
                         f"{_EXPECTED}") from None
    names = set(schema.names)
    if "t_s" not in names:
        raise InputError(f"{path}: no time column 't_s'; expected t_s in s beside the speed")
    kind = next((k for k, cols in _PARQUET_KINDS.items() if cols["speed"] in names), None)
    if kind is None:
        raise InputError(f"{path}: no speed column ('vx_mps' of a dataset or 'speed_mps' of a "
                         "trace); expected one of them in m/s")
    cols = _PARQUET_KINDS[kind]
    wanted = ["t_s"] + [c for c in cols.values() if c in names] + (["segment"] if "segment" in names else [])
    table = pq.read_table(path, columns=wanted)
    meta = decode_metadata(schema.metadata)
    check_table(path, table, meta, schema.names)  # its content hashes (pipeline.integrity)

    def column(name):
        if name is None or name not in names:
            return None
        field = table.schema.field(name)
        if not (pa.types.is_integer(field.type) or pa.types.is_floating(field.type)):
            raise InputError(f"{path}: column {name!r} has type {field.type}; expected numbers (seconds, m/s, m), not "
                             "timestamps or booleans")
        return table.column(name).to_numpy(zero_copy_only=False).astype(float)

    from evtorque.pipeline.dataset.io import dataset_name

    return SpeedTrace(name=dataset_name(path, meta) if meta.get("source") else path.stem, path=path, t_s=column("t_s"),
                      speed_mps=column(cols["speed"]), elevation_m=column(cols["elevation"]),
                      speed_limit_mps=column(cols["limit"]), segment=column("segment"),
                      pedal_pct=column(cols.get("pedal")), torque_nm=column(cols.get("torque")))


def _check(trace: SpeedTrace) -> None:
    path, t, v = trace.path, trace.t_s, trace.speed_mps
    if t.size < 2:
        raise InputError(f"{path}: {t.size} row(s); expected at least {MIN_DURATION_S:g} s of data")
    if not np.all(np.isfinite(t)):
        n_bad = int(np.sum(~np.isfinite(t)))
        raise InputError(f"{path}: t_s: {n_bad} times are NaN (first at row "
                         f"{int(np.argmax(~np.isfinite(t)))}); expected finite times in s")
    step = np.diff(t)
    if np.any(step <= 0):
        i = int(np.argmax(step <= 0))
        raise InputError(f"{path}: t_s not increasing at row {i + 1} (t_s={t[i + 1]:g} after "
                         f"{t[i]:g}); expected strictly increasing time")
    from evtorque.pipeline.timegrid import check_time_line

    if trace.segment is None:  # the one rule for time: a hole is refused, never interpolated
        check_time_line(t, f"{path}: t_s")
    else:
        from evtorque.pipeline.realism.grid import stretches

        for piece in stretches(trace.segment, len(t)):
            check_time_line(t[piece], f"{path}: t_s (segment {int(trace.segment[piece.start])})")
    bad = ~np.isfinite(v)
    if bad.any():
        raise InputError(f"{path}: speed: {int(bad.sum())} values are NaN (first at "
                         f"t_s={t[np.argmax(bad)]:g}); expected finite speeds in m/s")
    for name, values in (("pedal_pct", trace.pedal_pct), ("torque_nm", trace.torque_nm)):
        bad = None if values is None else ~np.isfinite(values)
        if bad is not None and bad.any():
            raise InputError(f"{path}: {name}: {int(bad.sum())} values are NaN (first at t_s={t[np.argmax(bad)]:g}); "
                             "expected finite values (a log's bad stretches are cut by evtorque log import)")
    if t[-1] - t[0] < MIN_DURATION_S:
        raise InputError(f"{path}: {t[-1] - t[0]:g} s of data; expected at least "
                         f"{MIN_DURATION_S:g} s")


def _unique_names(traces: list[SpeedTrace]) -> list[SpeedTrace]:
    seen: dict[str, int] = {}
    out = []
    for tr in traces:
        n = seen.get(tr.name, 0) + 1
        seen[tr.name] = n
        out.append(tr if n == 1 else dataclasses.replace(tr, name=f"{tr.name}-{n}"))
    return out
