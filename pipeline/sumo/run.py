"""Run a scenario's lap in libsumo and record what the ego experienced (the ego trace).

libsumo runs one simulation per process and is not thread-safe, so `run_trace` starts a fresh
worker process (`pipeline.sumo.worker`) for every run; a SUMO crash then cannot take the
caller down. The worker streams the trace back in chunks while SUMO runs, so the caller can work
on the first part of the lap (drive the BEV) while SUMO drives the rest; the caller writes files.
"""

from __future__ import annotations

import collections
import logging
import os
import pickle
import struct
import subprocess
import sys
import threading
import time
from dataclasses import asdict

import numpy as np

from evtorque.pipeline.errors import InputError, SimulationError
from evtorque.pipeline.sumo.env import sumo_env
from evtorque.pipeline.sumo.worker import RunRequest, sumo_command_args

_log = logging.getLogger(__name__)

__all__ = ["RunRequest", "request_dict", "run_trace", "sumo_command_args"]


def _chunk_arrays(chunk: dict) -> dict[str, np.ndarray]:
    """A worker chunk (array.array columns) as numpy arrays of the same typecodes (copies)."""
    arrays = {name: np.frombuffer(column, dtype=column.typecode).copy() for name, column in chunk.items()}
    arrays["red_light_stop"] = arrays["red_light_stop"].astype(bool)
    return arrays


def run_trace(req: RunRequest, progress=None, *, on_rows=None, timeout_s: float | None = None) -> dict:
    """Run the lap in a fresh worker process; returns {"columns": {...}, "stats": {...}}.

    The worker is `python -m pipeline.sumo.worker`, fed the pickled request on stdin; it sends
    length-prefixed pickled messages back on a pipe of its own (SUMO writes to stdout itself).
    progress(sim_time_s, ego_distance_m) is called in the caller's process as the worker reports,
    and each report is logged as progress (INFO; the worker's and SUMO's own messages at DEBUG);
    on_rows(columns) with each new chunk of trace rows (numpy arrays, in order) as it arrives,
    the last one before this returns.
    Raises SimulationError (ego teleport/collision, worker crash) or InputError.
    """
    read_fd, write_fd = os.pipe()
    env = sumo_env()
    env["EVTORQUE_WORKER_FD"] = str(write_fd)
    proc = subprocess.Popen([sys.executable, "-m", "evtorque.pipeline.sumo.worker"], stdin=subprocess.PIPE,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, pass_fds=(write_fd,),
                            env=env)
    os.close(write_fd)
    stderr_tail: collections.deque[bytes] = collections.deque(maxlen=20)
    drain = threading.Thread(target=_drain_stderr, args=(proc.stderr, stderr_tail), daemon=True)
    drain.start()
    report = _progress_logger(req)
    parts: list[dict[str, np.ndarray]] = []
    stats = None
    start = time.monotonic()

    def take(chunk: dict) -> None:
        arrays = _chunk_arrays(chunk)
        parts.append(arrays)
        if on_rows is not None and len(arrays["speed_mps"]):
            on_rows(arrays)

    try:
        proc.stdin.write(pickle.dumps(req))
        proc.stdin.close()
        with os.fdopen(read_fd, "rb") as pipe:
            while True:
                if timeout_s is not None and time.monotonic() - start > timeout_s:
                    raise SimulationError(f"SUMO run exceeded {timeout_s:.0f} s wall time")
                header = pipe.read(8)
                if len(header) < 8:
                    proc.wait()
                    drain.join(timeout=5)
                    tail = b"".join(list(stderr_tail)).decode(errors="replace").strip().splitlines()
                    raise SimulationError(f"SUMO worker process died (exit code {proc.returncode})"
                                          f"{': ' + tail[-1] if tail else ''}")
                kind, payload = pickle.loads(pipe.read(struct.unpack("<Q", header)[0]))
                if kind == "rows":
                    take(payload)
                elif kind == "progress":
                    report(*payload)
                    if progress is not None:
                        progress(*payload)
                elif kind == "done":
                    last, stats = payload
                    take(last)
                    break
                elif kind == "error":
                    cls, message = payload
                    if cls == "StartError":
                        raise InputError(_start_error(req, proc, drain, stderr_tail, message))
                    raise (InputError if cls == "InputError" else SimulationError)(message)
    except KeyboardInterrupt:  # Ctrl-C or SIGTERM (pipeline.errors.Terminated): SUMO stops now
        proc.kill()
        raise
    finally:
        if proc.poll() is None:
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
    columns = {name: np.concatenate([p[name] for p in parts]) for name in parts[0]}
    return {"columns": columns, "stats": stats}


def _drain_stderr(stream, tail: collections.deque) -> None:
    """The worker's stderr (SUMO's warnings, a traceback): each line at DEBUG, the last ones kept
    for an error message."""
    for line in stream:
        tail.append(line)
        text = line.decode(errors="replace").rstrip()
        if text:
            _log.debug("SUMO worker: %s", text)


def _progress_logger(req: RunRequest):
    """report(sim_time_s, distance_m): a progress record of the lap, against its length (or the
    requested duration of a run cut short)."""
    length_m = float(req.route_info.get("length_m") or 0.0)
    task = f"SUMO lap, seed {req.seed}"

    def report(sim_time_s: float, distance_m: float) -> None:
        if req.duration_s is not None:
            done, total, unit = sim_time_s, float(req.duration_s), "s"
        else:
            done, total, unit = distance_m, length_m, "m"
        _log.info("%s: %.1f km, t = %.0f s", task, distance_m / 1000.0, sim_time_s,
                  extra={"progress": {"task": task, "done": done, "total": total, "unit": unit}})

    return report


def _start_error(req: RunRequest, proc, drain, stderr_tail: collections.deque, message: str) -> str:
    """One line for a SUMO that would not start on the scenario's files: SUMO's own first error."""
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
    drain.join(timeout=5)
    lines = b"".join(list(stderr_tail)).decode(errors="replace").splitlines()
    errors = [line.strip() for line in lines if line.strip().startswith("Error")]
    why = errors[0] if errors else message
    return (f"{req.vtypes_path} / {req.net_path}: SUMO refused to load them ({why}); expected a network and "
            "vehicle types SUMO reads")


def request_dict(req: RunRequest) -> dict:
    d = asdict(req)
    d.pop("route_info")
    return d
