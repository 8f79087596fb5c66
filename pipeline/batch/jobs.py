"""One batch job, as a worker process runs it: call the library function, then publish.

`run_job(task)` runs in a worker (a local pool process or a Dask worker): it writes the job's
outputs into a private staging folder under the run's ``.tmp/<run>/`` folder, then renames them
into place (``datasets/source-<name>/seed-<n>/vehicle-<name>/regen-<bool>/job-<entry>/<job>.parquet``,
``jobs/<job>/``). It never raises
for a failing job: it returns the error (one line) in its result, and its staging folder is
removed either way. Outputs are published only while the run's folder exists, so a job that is
still running on a cluster after its batch was interrupted leaves nothing behind.

Every start of a job is written to the run's ledger (``.tmp/<run>/ledger/<job>/start-<n>.json``:
host, process, Dask worker address) and its result beside it once it is published: a job whose
result is in the ledger is never run again (a Dask scheduler recomputes a task whose result was on
a worker it lost), and a job is started at most twice (`MAX_STARTS`: lost with its worker once,
it runs again; lost twice, it fails). The parent reads the ledger for the manifest's
``attempts`` and ``workers``, and on Dask for which jobs run where.

The hash helpers here are shared with the parent (`pipeline.batch.run`): datasets are identified by
their content hash (Parquet metadata), models by their weights, JSON results by their content
without wall times and paths.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import resource
import shutil
import signal
import socket
import sys
import tempfile
import threading
import time
import traceback
import urllib.parse
from pathlib import Path

from evtorque.pipeline.errors import InputError, SimulationError
from evtorque.ident.persist import replace_dir
from evtorque.pipeline.outputs import file_sha256

_LOCAL_QUEUE = None  # set in local pool workers: (kind, job, ...) messages to the parent
_CURRENT_JOB = ""  # the job a local pool worker runs (its log records name it)
MAX_STARTS = 2  # a job lost with its worker runs once more, not a third time
LEDGER = "ledger"
# keys whose values differ between identical runs (timings) or between output folders (paths)
_VOLATILE_KEYS = frozenset({"wall_s", "train_wall_s", "fit_wall_s", "sumo_wall_s", "path", "file",
                            "model_dir", "figures"})


# ---- hashes (parent and workers) -----------------------------------------------------------
def dataset_file_hash(path: str | Path) -> str:
    """The content hash an evtorque Parquet file records, else the file's SHA-256."""
    from evtorque.pipeline.outputs import read_metadata

    try:
        recorded = read_metadata(Path(path)).get("content_hash")
    except Exception:  # not Parquet: the file's bytes identify it
        recorded = None
    return recorded or file_sha256(path)


def stable_hash(doc) -> str:
    """SHA-256 of a JSON document without its wall times and paths (same inputs, same hash)."""
    def strip(obj):
        if isinstance(obj, dict):
            return {k: strip(v) for k, v in obj.items() if k not in _VOLATILE_KEYS}
        if isinstance(obj, (list, tuple)):
            return [strip(v) for v in obj]
        return obj

    text = json.dumps(strip(doc), sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def model_hash(model_dir: str | Path) -> str:
    """SHA-256 over the weights of every model in a training output (or one model folder)."""
    model_dir = Path(model_dir)
    files = sorted(model_dir.glob("*/weights.safetensors")) or sorted(model_dir.glob("weights.safetensors"))
    if not files:
        raise InputError(f"{model_dir}: no weights.safetensors (nor linear/ or narx/ with one); "
                         "expected a model folder written by evtorque train")
    digest = hashlib.sha256()
    for path in files:
        digest.update(f"{path.relative_to(model_dir)}:{file_sha256(path)}".encode())
    return digest.hexdigest()


# ---- the worker entry point ----------------------------------------------------------------
def init_local_worker(queue, log_level: int = logging.WARNING) -> None:
    """Initializer of the local pool's processes: a progress queue; Ctrl-C only inside jobs.

    Messages: ("started", job, pid), ("running", job, pid, sim_time_s, distance_m,
    route_length_m) from a generate job's lap, and ("log", job, pid, level, logger name, text):
    the library's log records of `log_level` and up (the parent's level), progress records left
    out (the laps report through "running"), for the parent to log again.
    """
    global _LOCAL_QUEUE
    _LOCAL_QUEUE = queue
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # an idle worker ignores Ctrl-C; the parent ends it
    from evtorque.pipeline.console import LIBRARY_LOGGERS

    handler = _QueueLogHandler()
    for name in LIBRARY_LOGGERS:
        logger = logging.getLogger(name)
        logger.setLevel(log_level)
        logger.addHandler(handler)
        logger.propagate = False


class _QueueLogHandler(logging.Handler):
    """A worker's log records to the parent, through the progress queue."""

    def emit(self, record: logging.LogRecord) -> None:
        if getattr(record, "progress", None) is None:
            _tell("log", _CURRENT_JOB, record.levelno, record.name, record.getMessage())


def run_job(task: dict) -> dict:
    """Run one job (a plain dict made by `pipeline.batch.run`); returns outputs or the error.

    Returns
    -------
    dict
        ``error`` (None or one line), ``traceback`` (our frames, for unexpected errors),
        ``outputs`` (role -> {path relative to the batch folder, hash}), ``summary`` (a few
        headline figures), ``wall_s``, ``worker`` (host, pid, peak resident memory in MB of the
        worker and of its child processes, e.g. SUMO).
    """
    t0 = time.perf_counter()
    run_dir = Path(task["run_dir"])
    ledger = run_dir / LEDGER / task["slug"]
    recorded = _recorded_result(ledger)
    if recorded is not None:  # it finished before (its result was lost with a worker): not again
        return recorded
    starts = _record_start(ledger, task["name"])
    if len(starts) > MAX_STARTS:
        where = ", ".join(worker_label(s) for s in starts[:-1])
        return {"error": f"WorkerDied: the job's worker died {len(starts) - 1} times ({where}); not run again",
                "traceback": None, "outputs": {}, "summary": {}, "wall_s": 0.0, "worker": _worker_info()}
    result = {"error": None, "traceback": None, "outputs": {}, "summary": {}}
    global _CURRENT_JOB
    _CURRENT_JOB = task["name"]
    _tell("started", task["name"])
    stage = None
    try:
        with _interruptible():
            stage = Path(tempfile.mkdtemp(prefix=f"{task['slug']}-", dir=run_dir))
            doc = _RUNNERS[task["kind"]](task, stage / "job")
            result["outputs"] = _publish(task, stage / "job", doc)
            result["summary"] = _headline(task["kind"], doc)
    except Exception as exc:  # the job failed: report it, the batch runs on
        result["error"] = f"{type(exc).__name__}: {' '.join(str(exc).split())}"
        if not isinstance(exc, (InputError, SimulationError)):
            result["traceback"] = _where(exc)
    finally:
        if stage is not None:
            shutil.rmtree(stage, ignore_errors=True)
    result["wall_s"] = round(time.perf_counter() - t0, 3)
    result["worker"] = _worker_info()
    if not result["error"]:
        _write_atomic(ledger / "result.json", json.dumps(result))
    return result


# ---- the ledger of starts and results ------------------------------------------------------
def ledger_starts(run_dir: str | Path, job_slug: str) -> list[dict]:
    """Every start of a job in this run, in order ({job, host, pid, address, n})."""
    folder = Path(run_dir) / LEDGER / job_slug
    docs = []
    for path in folder.glob("start-*.json"):
        with contextlib.suppress(OSError, ValueError, RecursionError):
            docs.append(json.loads(path.read_text()))
    return sorted(docs, key=lambda d: d["n"])


def _recorded_result(ledger: Path) -> dict | None:
    try:
        return json.loads((ledger / "result.json").read_text())
    except (OSError, ValueError, RecursionError):
        return None


def _record_start(ledger: Path, name: str) -> list[dict]:
    """Write this start (the next free number) and return every start so far."""
    ledger.mkdir(parents=True, exist_ok=True)
    n = len(list(ledger.glob("start-*.json"))) + 1
    while True:
        try:
            fd = os.open(ledger / f"start-{n}.json", os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
            break
        except FileExistsError:
            n += 1
    with os.fdopen(fd, "w") as handle:
        handle.write(json.dumps({"job": name, "n": n, **_worker_identity()}))
    return ledger_starts(ledger.parent.parent, ledger.name)


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)


def _worker_identity() -> dict:
    """This process: host, pid and, inside a Dask worker, its address."""
    info = {"host": socket.gethostname(), "pid": os.getpid(), "address": None}
    if "distributed" in sys.modules:  # only a Dask worker has imported it
        with contextlib.suppress(ImportError, ValueError):
            from distributed import get_worker

            info["address"] = get_worker().address
    return info


def worker_label(start: dict) -> str:
    return start.get("address") or f"{start.get('host')} pid {start.get('pid')}"


def _where(exc: BaseException) -> list[str]:
    """The last frames of our own code and the frame that raised, one line each."""
    frames = traceback.extract_tb(exc.__traceback__)
    ours = [f for f in frames if "site-packages" not in f.filename and "/lib/python" not in f.filename]
    keep = ours[-4:] + [f for f in frames[-1:] if f not in ours[-4:]]
    return [f"{f.filename}:{f.lineno} in {f.name}: {(f.line or '').strip()}" for f in keep]


def _tell(kind: str, job: str, *payload) -> None:
    if _LOCAL_QUEUE is not None:
        with contextlib.suppress(Exception):  # progress is best effort
            _LOCAL_QUEUE.put_nowait((kind, job, os.getpid(), *payload))


@contextlib.contextmanager
def _interruptible():
    """In a local pool worker, Ctrl-C interrupts the job (its outputs unwind), not the worker."""
    if _LOCAL_QUEUE is None or threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def _worker_info() -> dict:
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # kB on Linux
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return {**_worker_identity(), "peak_rss_mb": round(own / 1024, 1),
            "children_peak_rss_mb": round(children / 1024, 1)}


@contextlib.contextmanager
def _file_lock(path: Path):
    import fcntl

    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a+") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


# ---- one function per kind: run into `dest`, return the library's summary -------------------
def _generate(task: dict, dest: Path) -> dict:
    from evtorque.pipeline.jobs.generate import generate
    from evtorque.pipeline.scenario.model import build_scenario, resolve_scenario

    a, name = task["args"], task["name"]
    # jobs of one scenario build it once, one after the other (the build folder is shared)
    lock = Path(task["run_dir"]).parent / "locks" / hashlib.sha256(a["scenario"].encode()).hexdigest()[:16]
    with _file_lock(lock):
        built = build_scenario(resolve_scenario(a["scenario"]))
    length_m = float(built.route_info()["length_m"])
    fill = task["inputs"].get("fill_gaps", [None])[0]
    # overlap=False: one core a job, the pool's other workers have the other cores
    if a.get("rounds"):  # gap filling in rounds: the job's dataset is every round's manoeuvre stretches
        doc = generate(a["scenario"], a["seed"], dest, vehicle=a["vehicle"], duration_s=a["duration_s"],
                       regen=a["regen"], plots=a["plots"], fill_gaps=fill, rounds=a["rounds"],
                       target_pct=a.get("target_pct"), overlap=False, surface=a.get("surface"))
        if doc["segments"] is None:
            raise SimulationError(f"{name}: no manoeuvre of {doc['rounds_done']} rounds was carried out, so there "
                                  "are no manoeuvre stretches to publish as the job's dataset")
        return doc
    return generate(a["scenario"], a["seed"], dest, vehicle=a["vehicle"], duration_s=a["duration_s"],
                    regen=a["regen"], plots=a["plots"], fill_gaps=fill, overlap=False, surface=a.get("surface"),
                    progress=lambda sim_time_s, distance_m: _tell("running", name, sim_time_s, distance_m,
                                                                  length_m))


def _cycle(task: dict, dest: Path) -> dict:
    from evtorque.pipeline.jobs.generate import cycle

    a = task["args"]
    return cycle(a["cycle"], dest, vehicle=a["vehicle"], seed=a["seed"], regen=a["regen"], plots=a["plots"],
                 **a["csv"])


def _coverage(task: dict, dest: Path) -> dict:
    from evtorque.pipeline.coverage.analysis import coverage

    from evtorque.pipeline.outputs import relative_path, write_json

    a = task["args"]
    doc = coverage(task["inputs"]["datasets"], dest, vehicle=a["vehicle"], **a["options"])
    # its dataset paths as seen from the folder it is published to (a gap-filling job reads them)
    final = Path(task["out"]) / "jobs" / task["slug"]
    for d in doc["datasets"]:
        d["path"] = relative_path((dest / d["path"]).resolve(), final)
    write_json(dest / "coverage.json", doc)
    return doc


def _train(task: dict, dest: Path) -> dict:
    from evtorque.pipeline.jobs.identify import train

    inputs = task["inputs"]
    return train(inputs["train"], inputs.get("val", []), dest, test_paths=inputs.get("test", []),
                 **task["args"]["options"])


def _evaluate(task: dict, dest: Path) -> dict:
    from evtorque.pipeline.jobs.identify import evaluate

    inputs = task["inputs"]
    return evaluate(inputs["model"][0], inputs["datasets"], dest, figures=task["args"]["figures"])


_RUNNERS = {"generate": _generate, "cycle": _cycle, "coverage": _coverage, "train": _train,
            "evaluate": _evaluate}


# ---- publishing ----------------------------------------------------------------------------
# The folder levels of datasets/, in order: what made the dataset, as ``<name>-<value>``. Each is a
# column inside every file too (pipeline.dataset.schema.PROVENANCE_COLUMNS), and the folders are
# not hive partitions (``name=value``) on purpose: every reader infers a hive partition's type
# its own way (pandas and dask a category of the strings 'false' / 'true', pyarrow a string or
# int32, DuckDB BIGINT, polars Boolean), pyarrow without partitioning="hive" drops them, and
# with hive partitions beside real columns of the same names pandas, pyarrow and dask refuse to
# read the folder. Real columns read as the file's types everywhere, with their descriptions.
PARTITIONS = ("source", "seed", "vehicle", "regen", "job")


def dataset_relpath(source: str, seed: int, vehicle: str, regen: bool, entry: str, job_slug: str) -> str:
    """Where a dataset goes in the batch folder: a folder level per `PARTITIONS` entry; values
    percent-quoted, so a name with ``=`` or ``/`` neither nests nor reads as a hive partition."""
    values = (source, int(seed), vehicle, "true" if regen else "false", entry)
    levels = "/".join(f"{k}-{urllib.parse.quote(str(v), safe='')}" for k, v in zip(PARTITIONS, values))
    return f"datasets/{levels}/{job_slug}.parquet"


def _publish(task: dict, src: Path, doc: dict) -> dict:
    """Rename the staged outputs into the batch folder; returns role -> {path, hash}."""
    from evtorque.pipeline.dataset.io import write_with_provenance
    from evtorque.pipeline.outputs import write_json

    out, kind, job_slug = Path(task["out"]), task["kind"], task["slug"]
    if not (Path(task["run_dir"]) / "active").is_file():
        raise RuntimeError("the batch run that started this job has ended; outputs discarded")
    outputs: dict[str, dict] = {}
    dir_rel = f"jobs/{job_slug}"
    if kind in ("generate", "cycle"):
        source = doc["scenario"] if kind == "generate" else doc["cycle"]
        ds_rel = dataset_relpath(source, doc["seed"], doc["vehicle"], doc["regen"], task["entry"], job_slug)
        target = out / ds_rel
        target.parent.mkdir(parents=True, exist_ok=True)
        rounds = "rounds" in doc  # gap filling in rounds: the manoeuvre stretches of every round
        staged = src / (doc["segments"] if rounds else "dataset.parquet")
        hash_key = "segments_hash" if rounds else "dataset_hash"
        # what made it, as columns of its own (PARTITIONS); the summary records the published file
        values = {"source": source, "seed": doc["seed"], "vehicle": doc["vehicle"], "regen": doc["regen"],
                  "job": task["entry"]}
        doc[hash_key] = write_with_provenance(staged, src / ".published.parquet", values)
        staged.unlink()
        write_json(src / "summary.json", doc)
        os.replace(src / ".published.parquet", target)
        outputs["dataset"] = {"path": ds_rel, "hash": doc[hash_key]}
        if kind == "generate" and not rounds:
            outputs["trace"] = {"path": f"{dir_rel}/trace.parquet", "hash": doc["trace_hash"]}
        outputs["summary"] = {"path": f"{dir_rel}/summary.json", "hash": stable_hash(doc)}
    elif kind == "coverage":
        outputs["coverage"] = {"path": f"{dir_rel}/coverage.json", "hash": stable_hash(doc)}
    elif kind == "train":
        outputs["model"] = {"path": dir_rel, "hash": model_hash(src)}
        outputs["metrics"] = {"path": f"{dir_rel}/metrics.json", "hash": stable_hash(doc)}
    else:
        outputs["metrics"] = {"path": f"{dir_rel}/metrics.json", "hash": stable_hash(doc)}
    (out / dir_rel).parent.mkdir(parents=True, exist_ok=True)
    replace_dir(src, out / dir_rel)
    outputs["dir"] = {"path": dir_rel}
    return outputs


def _headline(kind: str, doc: dict) -> dict:
    """A few figures of the job's summary for the manifest."""
    if kind == "generate" and "rounds" in doc:
        return {k: doc["rounds"][-1][k] for k in ("round", "coverage_drivable_pct", "coverage_2d_pct", "coverage_pct")}
    if kind in ("generate", "cycle"):
        keys = ("samples", "duration_s", "distance_m", "pedal_max_pct", "torque_max_nm", "lap_completed")
        return {k: doc[k] for k in keys if k in doc}
    if kind == "coverage":
        return {k: doc.get(k) for k in ("coverage_pct", "visited_bins", "reachable_bins", "gaps_total")}
    return {"fit_sim_pct": {model: {name: block.get("fit_sim_pct") for name, block in doc.get(model, {}).items()
                                    if isinstance(block, dict)}
                            for model in ("linear", "narx") if isinstance(doc.get(model), dict)}}
