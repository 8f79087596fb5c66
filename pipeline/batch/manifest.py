"""The batch folder's bookkeeping: manifest.json, the sweep of stale outputs, the folder lock.

manifest.json is rewritten (temporary name, then rename) after every job, so it is never
half-written and a run killed outright still leaves the records of the jobs it finished.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import hashlib
import json
import os
import shutil
from collections import Counter
from pathlib import Path

from evtorque.pipeline.batch.jobs import PARTITIONS
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.outputs import evtorque_version, write_json

MANIFEST_FILE = "manifest.json"
MANIFEST_FORMAT = "evtorque-batch-manifest"
DONE, UP_TO_DATE, FAILED, SKIPPED, CANCELLED = "done", "skipped-up-to-date", "failed", "skipped", "cancelled"
OK = (DONE, UP_TO_DATE)  # the job's outputs are in the folder
BAD = (FAILED, SKIPPED, CANCELLED)  # no outputs: jobs that need them are skipped


def manifest_doc(status: str, jobs: dict, **run) -> dict:
    """The manifest: run facts (batch file and hash, executor, times), counts, jobs; paths in it
    are relative to the batch folder (where manifest.json is)."""
    counts = Counter(r["status"] for r in jobs.values())
    return {
        "format": MANIFEST_FORMAT, "format_version": 1, "status": status,
        "batch_file": run["batch_file"], "batch_sha256": run["batch_sha256"],
        "datasets_dir": "datasets", "partitioning": list(PARTITIONS),
        "executor": run["executor"], "run": run["run"], "evtorque_version": evtorque_version(),
        "started": run["started"], "finished": run["finished"], "wall_s": run["wall_s"],
        "counts": dict(sorted(counts.items())),
        "failed_jobs": [n for n, r in jobs.items() if r["status"] == FAILED],
        "skipped_jobs": [n for n, r in jobs.items() if r["status"] == SKIPPED],
        "jobs": jobs,
    }


def write_manifest(out: Path, doc: dict) -> None:
    tmp = out / f".{MANIFEST_FILE}.tmp-{os.getpid()}"
    write_json(tmp, doc)
    os.replace(tmp, out / MANIFEST_FILE)


def previous_records(out: Path) -> dict:
    """Job records of the folder's last manifest ({} if none or unreadable)."""
    try:
        doc = json.loads((out / MANIFEST_FILE).read_text())
    except (OSError, ValueError, RecursionError):  # not text, not JSON, nested too deeply: no records
        return {}
    jobs = doc.get("jobs") if isinstance(doc, dict) and doc.get("format") == MANIFEST_FORMAT else None
    return {n: r for n, r in jobs.items() if isinstance(r, dict)} if isinstance(jobs, dict) else {}


def sweep(out: Path, jobs: dict) -> None:
    """Remove dataset files and job folders that no done or up-to-date record names."""
    keep = {os.path.normpath(item["path"]) for r in jobs.values() if r.get("status") in OK
            for item in (r.get("outputs") or {}).values()}
    datasets = out / "datasets"
    if datasets.is_dir():
        for path in sorted(datasets.rglob("*"), reverse=True):  # files before their folders
            rel = os.path.normpath(path.relative_to(out))
            if path.is_file() and rel not in keep:
                path.unlink()
            elif path.is_dir() and not any(path.iterdir()):
                path.rmdir()
    jobs_dir = out / "jobs"
    if jobs_dir.is_dir():
        for path in jobs_dir.iterdir():
            if os.path.normpath(path.relative_to(out)) not in keep:
                shutil.rmtree(path) if path.is_dir() else path.unlink()


@contextlib.contextmanager
def exclusive(out: Path):
    """One batch run per output folder at a time: a lock on the folder itself, so no lock file
    is left behind (and none can go stale: the lock ends with the process)."""
    import fcntl

    fd = os.open(out, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InputError(f"{out}: another evtorque batch is running in this folder; expected one "
                             "batch run per output folder at a time") from None
        try:
            yield
        finally:
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)
    (out / ".batch.lock").unlink(missing_ok=True)  # the lock file of earlier versions


def sha256_text(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
