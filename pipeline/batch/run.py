"""`evtorque batch`: the jobs of a batch file on a local process pool or a Dask cluster.

`run_batch(batch_toml)` loads the batch (`pipeline.batch.spec`), then runs every job after the
jobs it depends on, as many at once as there are workers (`pipeline.batch.executors`), each in a
worker process (`pipeline.batch.jobs`). The output folder holds

- ``datasets/source-<name>/seed-<n>/vehicle-<name>/regen-<true|false>/job-<entry>/<job>.parquet``:
  every generate and cycle dataset, one Parquet dataset (pandas, pyarrow.dataset, DuckDB,
  polars, dask.dataframe) whose columns ``source``, ``seed``, ``vehicle``, ``regen`` and
  ``job`` say what made each row: the scenario or cycle, the seed, the vehicle, regenerative
  braking, and the batch file's [[job]] entry (its other options: duration, gap filling, CSV
  options). They are columns inside every file (string, int64, bool), which every reader reads
  with the same types; the folders mirror them for people and globs but are no hive partitions
  (`pipeline.batch.jobs.PARTITIONS` says why). Folders of key format 2 (``source=<name>/...``,
  partitions only in the folder names) are still read by every evtorque command; a batch
  resumed in one runs its dataset jobs again into the new layout;
- ``jobs/<job>/``: the rest of each job's outputs (summary.json, trace.parquet, coverage.json,
  models, metrics.json, figures);
- ``manifest.json``: every job with its status, parameters, inputs and their hashes, outputs
  and their hashes, wall time, worker and error message.

Resuming: a job's key is the SHA-256 of its kind, parameters, its inputs' content hashes and the
evtorque version. A job whose previous record is done with the same key and whose outputs are
in place (datasets with the recorded content hash) is not run again (``skipped-up-to-date``);
a changed input changes the key of that job and, when its outputs change, of every job after
it. After a run, ``datasets/`` and ``jobs/`` hold exactly the outputs of the jobs the manifest
lists as done or up to date: outputs of failed jobs, of jobs removed from the batch file and of
interrupted jobs are removed.

Faults: a job that raises is ``failed`` with its error; jobs that need its outputs are
``skipped`` with the reason; the others run on. A local worker that dies (killed, out of
memory, a crash of the interpreter) breaks the pool: if the job was alone in the pool it is
failed, else the jobs that were running are rerun one at a time, so the one that kills its
worker is found and failed and the others finish. Ctrl-C stops the workers, removes what the
running jobs had staged, writes the manifest (status ``interrupted``) and raises
KeyboardInterrupt; every file is written under a temporary name and renamed, so nothing
half-written is left.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import shutil
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

from evtorque.pipeline.batch.executors import DaskExecutor, LocalExecutor, default_workers, outcome
from evtorque.pipeline.batch.jobs import MAX_STARTS, dataset_file_hash, ledger_starts, model_hash, worker_label
from evtorque.pipeline.batch.manifest import (BAD, CANCELLED, DONE, FAILED, MANIFEST_FILE, OK, SKIPPED, UP_TO_DATE,
                                     exclusive, manifest_doc, now, previous_records, sha256_text, sweep,
                                     write_manifest)
from evtorque.pipeline.batch.spec import Batch, Job, load_batch
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.outputs import check_output_dir, evtorque_version, file_sha256, relative_path

KEY_FORMAT = 3  # 2: hive partitions source, seed, vehicle, regen, job; 3: those as columns in the files
_ROLE_OUTPUT = {"datasets": "dataset", "train": "dataset", "val": "dataset", "test": "dataset", "model": "model",
                "fill_gaps": "coverage"}

__all__ = ["run_batch", "load_batch", "JobEvent", "MANIFEST_FILE"]


@dataclass(frozen=True)
class JobEvent:
    """What `progress` receives: a job changed state (or reported progress while running).

    status is ``submitted``, ``running`` (the job started in process ``worker_pid``, on Dask on
    the worker at address ``worker``, its ``attempt``-th start; on the local pool a generate
    job's lap also reports ``sim_time_s`` s of simulated time and ``distance_m`` m of the ego's
    ``route_length_m`` m route), ``worker-lost`` (the Dask scheduler lost the worker at
    ``worker``; ``job`` is a job that was running there, or empty: the scheduler reruns it) or a
    final status (``done``, ``skipped-up-to-date``, ``failed``, ``skipped``, ``cancelled``, with
    ``error`` for the last three); ``done`` counts the jobs in a final status out of ``total``.
    """

    done: int
    total: int
    job: str
    status: str
    sim_time_s: float | None = None
    distance_m: float | None = None
    route_length_m: float | None = None
    worker_pid: int | None = None
    error: str | None = None
    worker: str | None = None
    attempt: int | None = None


def run_batch(batch_toml: str | Path, *, workers: int | None = None, scheduler: str | None = None,
              out_dir: str | Path | None = None, progress=None) -> dict:
    """Run (or resume) the jobs of a batch file; returns the manifest (also manifest.json).

    Parameters
    ----------
    batch_toml : path
        The batch file (see `pipeline.batch.spec`).
    workers : int >= 1, optional
        Local: processes in the pool (default: the cores this process may use). With
        `scheduler`: at most this many jobs on the cluster at once (default: no limit).
    scheduler : str, optional
        Address of a running dask.distributed scheduler (``tcp://HOST:PORT``). Its workers must
        run the same evtorque environment and see the output folder at the same path.
    out_dir : path, optional
        Output folder (default: the batch file's ``[batch] out``, else ``<stem>_out`` beside
        the batch file).
    progress : callable, optional
        ``progress(JobEvent)`` on every change of a job's state.

    Returns
    -------
    dict
        The manifest: ``status`` is ``done`` when every job is done or up to date, ``failed``
        when a job failed or was skipped (the CLI exits non-zero); ``jobs`` maps each job name
        to its record.

    Raises
    ------
    InputError
        A bad batch file (see `load_batch`), bad `workers`, a scheduler that cannot be reached,
        or an output folder another batch is running in.
    KeyboardInterrupt
        After Ctrl-C, once the manifest (status ``interrupted``) is written.
    """
    batch = load_batch(batch_toml)
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise InputError(f"workers: got {workers!r}; expected an integer >= 1")
    if scheduler is not None and (not isinstance(scheduler, str) or not scheduler.strip()):
        raise InputError(f"scheduler: got {scheduler!r}; expected an address such as tcp://HOST:8786")
    out = _batch_folder(batch, out_dir)
    executor = DaskExecutor(scheduler, workers) if scheduler else LocalExecutor(workers or default_workers())
    with contextlib.ExitStack() as stack:
        stack.callback(executor.close)
        out.mkdir(parents=True, exist_ok=True)
        stack.enter_context(exclusive(out))
        run = _Run(batch, out, previous_records(out), progress, executor.description)
        executor.watch(run.run_dir)
        status = "error"
        try:
            run.loop(executor)
            status = "done"
        except KeyboardInterrupt:
            status = "interrupted"
            run.interrupt(executor)
            raise
        except BaseException:
            executor.abort()
            raise
        finally:
            run.finish(status)
    return run.manifest


def _batch_folder(batch: Batch, out_dir) -> Path:
    """The batch folder, under the rule of every output folder (`pipeline.outputs.check_output_dir`):
    new, empty or a batch workspace (its manifest.json; resumed, never replaced), not the current
    or home folder or one above them, nor a folder holding the batch file or a job's input."""
    try:
        out = check_output_dir(batch.out_dir if out_dir is None else out_dir, "batch", inputs=batch.inputs)
    except InputError as exc:
        if out_dir is None:  # the batch file's [batch] out (or its default beside the file)
            where = f"[batch] out = {batch.out_given!r}" if batch.out_given else "the default batch folder"
            raise InputError(f"{batch.path}: {where}: {exc}") from None
        raise
    return out.resolve()


# --------------------------------------------------------------------------------------------
@dataclass
class _Prepared:
    key: str
    inputs: list
    task: dict


class _Run:
    """The state of one run: records of finished jobs, and the loop that starts the others."""

    def __init__(self, batch: Batch, out: Path, previous: dict, progress, executor: str):
        self.batch, self.out, self.previous, self.progress = batch, out, previous, progress
        self.executor = executor
        self.records: dict[str, dict] = {}
        self.prepared: dict[str, _Prepared] = {}
        self.inflight: dict[str, object] = {}
        self.solo: set[str] = set()  # jobs rerun alone after a worker died
        self.started = now()
        self.t0 = time.perf_counter()
        self.run_id = f"{time.strftime('%Y%m%dT%H%M%S')}-{os.getpid()}-{uuid.uuid4().hex[:6]}"
        self._hashes: dict[tuple, tuple] = {}
        self.manifest: dict = {}
        self._write_manifest("running")  # the folder is known as a batch workspace from the start
        shutil.rmtree(out / ".tmp", ignore_errors=True)  # staging left by a run that was killed
        for leftover in out.glob(f".{MANIFEST_FILE}.tmp-*"):
            leftover.unlink(missing_ok=True)
        self.run_dir = out / ".tmp" / self.run_id
        self.run_dir.mkdir(parents=True)
        (self.run_dir / "active").touch()  # workers publish only while this file exists

    # ---- the loop ------------------------------------------------------------------------
    def loop(self, ex) -> None:
        pending = list(self.batch.order)
        suspects: list[str] = []  # rerun one at a time after a worker died among several
        while pending or self.inflight or suspects:
            self._launch(pending, suspects, ex)
            for message in ex.events():
                self._worker_message(message)
            finished = [n for n, f in self.inflight.items() if f.done()]
            if not finished:
                if not self.inflight and not suspects and pending:
                    raise RuntimeError(f"batch scheduler stalled with {pending[0]!r} waiting")  # a bug
                time.sleep(0.05)
                continue
            broken = []
            for name in finished:
                future = self.inflight.pop(name)
                result, exc = outcome(future)
                ex.release(future)  # recorded below: a scheduler must not recompute it
                if exc is not None and ex.is_worker_death(exc):
                    if ex.reruns_lost_jobs:
                        self._lost(name, ex)
                    else:
                        broken.append(name)
                else:
                    self._finished(name, result, exc)
            if broken:
                self._worker_died(broken, suspects, ex)

    def _launch(self, pending: list[str], suspects: list[str], ex) -> None:
        if suspects or self.solo & set(self.inflight):
            if suspects and not self.inflight:
                name = suspects.pop(0)
                self.solo.add(name)
                self._submit(name, ex)
            return
        for name in list(pending):
            job = self.batch.jobs[name]
            states = [self.records.get(d, {}).get("status") for d in job.deps]
            bad = next((d for d, s in zip(job.deps, states) if s in BAD), None)
            if bad is not None:
                pending.remove(name)
                what = "failed" if states[job.deps.index(bad)] == FAILED else "did not run"
                self._record(name, SKIPPED, error=f"not run: needs the outputs of {bad!r}, which {what}")
                continue
            if any(s not in OK for s in states):
                continue
            if name not in self.prepared:  # its inputs are known now: key, then up to date or not
                try:
                    prep = self.prepared[name] = self._prepare(job)
                except (ValueError, OSError) as exc:  # InputError, VehicleParamsError, missing files
                    pending.remove(name)
                    self._record(name, FAILED, error=f"{type(exc).__name__}: {' '.join(str(exc).split())}")
                    continue
                prev = self.previous.get(name)
                if self._up_to_date(prev, prep):
                    pending.remove(name)
                    self._record(name, UP_TO_DATE, prep=prep, result=prev)
                    continue
            if len(self.inflight) < ex.capacity:
                pending.remove(name)
                self._submit(name, ex)

    def _submit(self, name: str, ex) -> None:
        self.inflight[name] = ex.submit(self.prepared[name].task)
        self._emit(name, "submitted")

    def _worker_message(self, message: tuple) -> None:
        kind, name, pid, *rest = message
        if kind == "running" and name in self.inflight:
            self._emit(name, "running", sim_time_s=float(rest[0]), distance_m=float(rest[1]),
                       route_length_m=float(rest[2]), worker_pid=pid)
        elif kind == "started" and name in self.inflight:
            starts = ledger_starts(self.run_dir, self.batch.jobs[name].slug)
            self._emit(name, "running", worker_pid=pid, worker=rest[0] if rest else None, attempt=len(starts) or None)
        elif kind == "log":  # a worker's log record, again in this process
            level, logger, text = rest
            logging.getLogger(logger).log(level, "%s: %s", name or f"worker {pid}", text)
        elif kind == "worker-lost":
            address = name
            running = [job for job in self.inflight  # started there (and maybe already again elsewhere)
                       if any(s.get("address") == address
                              for s in ledger_starts(self.run_dir, self.batch.jobs[job].slug))]
            for job in running or [""]:
                self._emit(job, "worker-lost", worker=f"{address} ({pid})" if pid and pid != address else address)

    def _lost(self, name: str, ex) -> None:
        """The Dask scheduler gave up on a job whose workers died: once more, unless it ran twice."""
        starts = ledger_starts(self.run_dir, self.batch.jobs[name].slug)
        if len(starts) < MAX_STARTS:
            self._submit(name, ex)
        else:
            where = ", ".join(worker_label(s) for s in starts)
            self._record(name, FAILED, prep=self.prepared[name],
                         error=f"WorkerDied: the job's worker died on each of its {len(starts)} starts ({where})")

    def _finished(self, name: str, result: dict | None, exc: BaseException | None) -> None:
        prep = self.prepared[name]
        if exc is not None:
            error = f"{type(exc).__name__}: {' '.join(str(exc).split()) or 'no message'}"
            self._record(name, FAILED, prep=prep, error=error)
        elif result.get("error"):
            self._record(name, FAILED, prep=prep, result=result, error=result["error"])
        else:
            self._record(name, DONE, prep=prep, result=result)

    def _worker_died(self, broken: list[str], suspects: list[str], ex) -> None:
        """The local pool broke: every job in it ended; find the one that killed its worker."""
        deadline = time.monotonic() + 30.0
        while self.inflight and time.monotonic() < deadline:
            for name in [n for n, f in self.inflight.items() if f.done()]:
                result, exc = outcome(self.inflight.pop(name))
                if exc is not None and ex.is_worker_death(exc):
                    broken.append(name)
                else:
                    self._finished(name, result, exc)
            time.sleep(0.05)
        broken.extend(self.inflight)
        self.inflight.clear()
        ex.restart()
        for name in broken:  # what the dead workers had staged
            for stage in self.run_dir.glob(f"{self.batch.jobs[name].slug}-*"):
                shutil.rmtree(stage, ignore_errors=True)
        if len(broken) == 1:  # alone in the pool: this job's worker died
            self._record(broken[0], FAILED, prep=self.prepared[broken[0]],
                         error="WorkerDied: the worker process died while running this job (killed, "
                               "out of memory or crashed)")
        else:
            suspects.extend(broken)

    # ---- inputs and keys -----------------------------------------------------------------
    def _prepare(self, job: Job) -> _Prepared:
        """The job's inputs with their hashes, its key, and the task a worker runs."""
        a, inputs, paths = job.args, [], {}
        if job.kind == "generate":
            digest, directory, name = self._scenario(a["scenario"])
            inputs.append({"role": "scenario", "name": name, "path": relative_path(directory, self.out),
                           "hash": digest})
        elif job.kind == "cycle":
            csv = a["cycle"].endswith(".csv")
            digest = file_sha256(a["cycle"]) if csv else sha256_text(f"built-in cycle {a['cycle']}")
            inputs.append({"role": "cycle", "name": job.params["cycle"],
                           "path": relative_path(a["cycle"], self.out) if csv else None, "hash": digest})
        if "vehicle" in a:
            inputs.append({"role": "vehicle", "name": job.params["vehicle"], "hash": self._vehicle(a["vehicle"])})
        key_inputs = [[i["role"], i["hash"]] for i in inputs]
        for ref in job.refs:
            if ref.job is not None:
                output = self.records[ref.job]["outputs"][_ROLE_OUTPUT[ref.role]]
                path, rel, digest = self.out / output["path"], output["path"], output["hash"]
                # with its place in the batch folder: the partition names the dataset's source
                key_inputs.append([ref.role, digest, rel])
            else:
                path, rel = ref.path, relative_path(ref.path, self.out)
                digest = (model_hash(path) if ref.role == "model" else
                          dataset_file_hash(path) if path.endswith(".parquet") else file_sha256(path))
                key_inputs.append([ref.role, digest])
            inputs.append({"role": ref.role, "name": ref.job or ref.path, "path": str(rel), "hash": digest})
            paths.setdefault(ref.role, []).append(str(path))
        key_doc = {"format": KEY_FORMAT, "kind": job.kind, "params": job.params, "evtorque": evtorque_version(),
                   "inputs": key_inputs}
        task = {"name": job.name, "kind": job.kind, "slug": job.slug, "entry": job.entry, "out": str(self.out),
                "run_dir": str(self.run_dir), "args": job.args, "inputs": paths}
        return _Prepared(sha256_text(json.dumps(key_doc, sort_keys=True)), inputs, task)

    def _scenario(self, scenario: str) -> tuple:
        if ("scenario", scenario) not in self._hashes:
            from evtorque.pipeline.scenario.model import sources_hash, resolve_scenario  # the build's own identity

            sc = resolve_scenario(scenario)
            self._hashes[("scenario", scenario)] = (sources_hash(sc), str(sc.directory), sc.name)
        return self._hashes[("scenario", scenario)]

    def _vehicle(self, vehicle: str) -> str:
        if ("vehicle", vehicle) not in self._hashes:
            from evtorque.pipeline.dataset.io import vehicle_metadata
            from evtorque.vehicle import load_vehicle_params

            self._hashes[("vehicle", vehicle)] = (sha256_text(vehicle_metadata(load_vehicle_params(vehicle))),)
        return self._hashes[("vehicle", vehicle)][0]

    def _up_to_date(self, prev: dict | None, prep: _Prepared) -> bool:
        if not prev or prev.get("status") not in OK or prev.get("key") != prep.key:
            return False
        for item in (prev.get("outputs") or {}).values():
            path = self.out / item["path"]
            if not path.exists():
                return False
            if path.suffix == ".parquet" and item.get("hash") and dataset_file_hash(path) != item["hash"]:
                return False
        return True

    # ---- records, events, manifest -------------------------------------------------------
    def _record(self, name: str, status: str, *, prep: _Prepared | None = None, result: dict | None = None,
                error: str | None = None) -> None:
        job, result = self.batch.jobs[name], result or {}
        ok = status in OK
        starts = ledger_starts(self.run_dir, job.slug)
        if status == UP_TO_DATE:  # as it was recorded when it ran
            attempts, workers = result.get("attempts", 1), result.get("workers", [])
        else:
            attempts, workers = len(starts), [{k: s.get(k) for k in ("host", "pid", "address")} for s in starts]
        self.records[name] = {
            "kind": job.kind, "status": status, "key": prep.key if prep else None, "params": job.params,
            "depends_on": list(job.deps), "inputs": prep.inputs if prep else [],
            "outputs": result.get("outputs", {}) if ok else {}, "summary": result.get("summary", {}) if ok else {},
            "wall_s": result.get("wall_s"), "run": result.get("run", self.run_id) if ok else self.run_id,
            "attempts": attempts, "workers": workers, "worker": result.get("worker"), "error": error,
            "traceback": result.get("traceback") if status == FAILED else None,
        }
        self._emit(name, status, error=error)
        self._write_manifest("running")

    def _emit(self, name: str, status: str, **extra) -> None:
        if self.progress is not None:
            self.progress(JobEvent(done=len(self.records), total=len(self.batch.jobs), job=name, status=status,
                                   **extra))

    def interrupt(self, ex) -> None:
        """Ctrl-C: stop the workers; keep what finished, the running jobs are cancelled."""
        ex.abort()
        for name, future in list(self.inflight.items()):
            result, exc = outcome(future) if future.done() else (None, None)
            if result is not None and not result.get("error"):
                self._record(name, DONE, prep=self.prepared[name], result=result)
            else:
                self._record(name, CANCELLED, prep=self.prepared[name], error="interrupted (Ctrl-C)")
        self.inflight.clear()

    def finish(self, status: str) -> None:
        (self.run_dir / "active").unlink(missing_ok=True)  # late workers publish nothing now
        jobs = self._job_records(status)
        sweep(self.out, jobs)
        shutil.rmtree(self.out / ".tmp", ignore_errors=True)
        if status == "done" and any(r["status"] not in OK for r in jobs.values()):
            status = FAILED
        self._write_manifest(status, jobs, finished=True)

    def _job_records(self, status: str) -> dict:
        jobs = {}
        for name, job in self.batch.jobs.items():
            if name in self.records:
                jobs[name] = self.records[name]
            elif name in self.previous:
                jobs[name] = self.previous[name]  # not (yet) reached in this run: as it was
            else:
                jobs[name] = {"kind": job.kind, "status": CANCELLED if status == "interrupted" else "pending",
                              "params": job.params, "depends_on": list(job.deps), "outputs": {},
                              "error": "interrupted (Ctrl-C)" if status == "interrupted" else None}
        return jobs

    def _write_manifest(self, status: str, jobs: dict | None = None, *, finished: bool = False) -> None:
        jobs = jobs if jobs is not None else self._job_records("running")
        self.manifest = manifest_doc(
            status, jobs, batch_file=relative_path(self.batch.path, self.out), batch_sha256=self.batch.sha256,
            executor=self.executor, run=self.run_id, started=self.started, finished=now() if finished else None,
            wall_s=round(time.perf_counter() - self.t0, 3))
        write_manifest(self.out, self.manifest)
