"""One batch job, as a worker process runs it: call the library function, then publish.

`run_job(task)` runs in a worker (a local pool process or a Dask worker): it writes the job's
outputs into a private staging folder under the run's ``.tmp/<run>/`` folder, then renames them
into place (``datasets/source=<name>/seed=<n>/<job>.parquet``, ``jobs/<job>/``). It never raises
for a failing job: it returns the error (one line) in its result, and its staging folder is
removed either way. Outputs are published only while the run's folder exists, so a job that is
still running on a cluster after its batch was interrupted leaves nothing behind.

The hash helpers here are shared with the parent (`pipeline.batch.run`): datasets are identified by
their content hash (Parquet metadata), models by their weights, JSON results by their content
without wall times and paths.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import resource
import shutil
import signal
import socket
import tempfile
import threading
import time
import traceback
import urllib.parse
from pathlib import Path

from pipeline.errors import InputError, SimulationError
from ident.persist import replace_dir
from pipeline.outputs import file_sha256

_LOCAL_QUEUE = None  # set in local pool workers: (kind, job, ...) messages to the parent
# keys whose values differ between identical runs (timings) or between output folders (paths)
_VOLATILE_KEYS = frozenset({"wall_s", "train_wall_s", "fit_wall_s", "sumo_wall_s", "path", "file",
                            "model_dir", "figures"})


# ---- hashes (parent and workers) -----------------------------------------------------------
def dataset_file_hash(path: str | Path) -> str:
    """The content hash an evtorque Parquet file records, else the file's SHA-256."""
    from pipeline.outputs import read_metadata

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
def init_local_worker(queue) -> None:
    """Initializer of the local pool's processes: a progress queue; Ctrl-C only inside jobs.

    Messages: ("started", job, pid) and ("running", job, pid, sim_time_s, distance_m,
    route_length_m) from a generate job's lap.
    """
    global _LOCAL_QUEUE
    _LOCAL_QUEUE = queue
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # an idle worker ignores Ctrl-C; the parent ends it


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
    result = {"error": None, "traceback": None, "outputs": {}, "summary": {}}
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
    return result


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
    return {"host": socket.gethostname(), "pid": os.getpid(), "peak_rss_mb": round(own / 1024, 1),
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
    from pipeline.jobs.generate import generate
    from pipeline.scenario.model import build_scenario, resolve_scenario

    a, name = task["args"], task["name"]
    # jobs of one scenario build it once, one after the other (the build folder is shared)
    lock = Path(task["run_dir"]).parent / "locks" / hashlib.sha256(a["scenario"].encode()).hexdigest()[:16]
    with _file_lock(lock):
        built = build_scenario(resolve_scenario(a["scenario"]))
    length_m = float(built.route_info()["length_m"])
    fill = task["inputs"].get("fill_gaps", [None])[0]
    # overlap=False: one core a job, the pool's other workers have the other cores
    return generate(a["scenario"], a["seed"], dest, vehicle=a["vehicle"], duration_s=a["duration_s"],
                    regen=a["regen"], plots=a["plots"], fill_gaps=fill, overlap=False,
                    progress=lambda sim_time_s, distance_m: _tell("running", name, sim_time_s, distance_m,
                                                                  length_m))


def _cycle(task: dict, dest: Path) -> dict:
    from pipeline.jobs.generate import cycle

    a = task["args"]
    return cycle(a["cycle"], dest, vehicle=a["vehicle"], seed=a["seed"], regen=a["regen"], plots=a["plots"],
                 **a["csv"])


def _coverage(task: dict, dest: Path) -> dict:
    from pipeline.coverage.analysis import coverage

    a = task["args"]
    return coverage(task["inputs"]["datasets"], dest, vehicle=a["vehicle"], **a["options"])


def _train(task: dict, dest: Path) -> dict:
    from pipeline.jobs.identify import train

    inputs = task["inputs"]
    return train(inputs["train"], inputs.get("val", []), dest, **task["args"]["options"])


def _evaluate(task: dict, dest: Path) -> dict:
    from pipeline.jobs.identify import evaluate

    inputs = task["inputs"]
    return evaluate(inputs["model"][0], inputs["datasets"], dest, figures=task["args"]["figures"])


_RUNNERS = {"generate": _generate, "cycle": _cycle, "coverage": _coverage, "train": _train,
            "evaluate": _evaluate}


# ---- publishing ----------------------------------------------------------------------------
def dataset_relpath(source: str, seed: int, job_slug: str) -> str:
    """Where a dataset goes in the batch folder: hive partitions ``source=<name>/seed=<n>``."""
    return f"datasets/source={urllib.parse.quote(str(source), safe='')}/seed={int(seed)}/{job_slug}.parquet"


def _publish(task: dict, src: Path, doc: dict) -> dict:
    """Rename the staged outputs into the batch folder; returns role -> {path, hash}."""
    out, kind, job_slug = Path(task["out"]), task["kind"], task["slug"]
    if not (Path(task["run_dir"]) / "active").is_file():
        raise RuntimeError("the batch run that started this job has ended; outputs discarded")
    outputs: dict[str, dict] = {}
    dir_rel = f"jobs/{job_slug}"
    if kind in ("generate", "cycle"):
        source = doc["scenario"] if kind == "generate" else doc["cycle"]
        ds_rel = dataset_relpath(source, doc["seed"], job_slug)
        target = out / ds_rel
        target.parent.mkdir(parents=True, exist_ok=True)
        os.replace(src / "dataset.parquet", target)
        outputs["dataset"] = {"path": ds_rel, "hash": doc["dataset_hash"]}
        if kind == "generate":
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
    if kind in ("generate", "cycle"):
        keys = ("samples", "duration_s", "distance_m", "pedal_max_pct", "torque_max_nm", "lap_completed")
        return {k: doc[k] for k in keys if k in doc}
    if kind == "coverage":
        return {k: doc.get(k) for k in ("coverage_pct", "visited_bins", "reachable_bins", "gaps_total")}
    return {"fit_sim_pct": {model: {name: block.get("fit_sim_pct") for name, block in doc.get(model, {}).items()
                                    if isinstance(block, dict)}
                            for model in ("linear", "narx") if isinstance(doc.get(model), dict)}}
