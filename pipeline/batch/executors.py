"""Where batch jobs run: a local process pool, or an existing Dask distributed cluster.

Both executors take the same task dicts, run `pipeline.batch.jobs.run_job` and hand back
futures that `pipeline.batch.run` polls with ``done()`` and `release`s once it has recorded
their result. The local pool uses spawned processes (a fresh interpreter per worker: no
inherited libsumo or torch state); each generate job starts its own SUMO process from there. A
worker that dies (killed, out of memory) breaks a `ProcessPoolExecutor`; `restart()` starts a
new pool, and the caller decides what to rerun.

On Dask the scheduler reruns a task whose worker it lost (the run's ledger,
`pipeline.batch.jobs`, lets a job start at most twice and never reruns one that finished), and
a released future is forgotten by the scheduler, so a finished job is not recomputed when a
worker that held its result dies. `events()` reports jobs as they start (read from the ledger,
with the worker's address and pid) and the workers the scheduler lost.
"""

from __future__ import annotations

import contextlib
import json
import logging
import multiprocessing
import os
import queue as queue_module
import re
import signal
import socket
import time
import uuid
from concurrent.futures import CancelledError, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from evtorque.pipeline.batch.jobs import LEDGER, init_local_worker, run_job
from evtorque.pipeline.errors import InputError


def default_workers() -> int:
    """Cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def outcome(future):
    """(result, exception) of a finished future, local or Dask; never raises."""
    try:
        exc = future.exception()
    except CancelledError as cancelled:
        return None, cancelled
    except Exception as other:  # Dask raises some errors from exception() itself
        return None, other
    if exc is not None:
        return None, exc
    return future.result(), None


class LocalExecutor:
    """A `ProcessPoolExecutor` of `workers` spawned processes, at most `workers` jobs at once."""

    def __init__(self, workers: int):
        self.workers = int(workers)
        self.capacity = self.workers
        self.description = f"local process pool, {self.workers} worker{'s' if self.workers != 1 else ''}"
        self._ctx = multiprocessing.get_context("spawn")
        self._start()

    def _start(self) -> None:
        self._queue = self._ctx.Queue()
        # the workers log at this process's level (their records come back through the queue)
        level = logging.getLogger(__name__).getEffectiveLevel()
        self._pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=self._ctx,
                                         initializer=init_local_worker, initargs=(self._queue, level))

    reruns_lost_jobs = False  # a dead worker breaks the pool: the caller finds the job that killed it

    def submit(self, task: dict):
        return self._pool.submit(run_job, task)

    def watch(self, run_dir: Path) -> None:
        """The run's folder (the local pool reports through its queue instead)."""

    @staticmethod
    def release(future) -> None:
        """Nothing to free: a local future holds its result itself."""

    @staticmethod
    def is_worker_death(exc: BaseException) -> bool:
        return isinstance(exc, BrokenProcessPool)

    def restart(self) -> None:
        """A fresh pool after a worker died (the broken one cannot take jobs any more)."""
        self._pool.shutdown(wait=True, cancel_futures=True)
        self._close_queue()
        self._start()

    def events(self) -> list[tuple]:
        """Messages the workers sent (see `pipeline.batch.jobs.init_local_worker`)."""
        got = []
        while True:
            try:
                got.append(self._queue.get_nowait())
            except (queue_module.Empty, OSError, ValueError, EOFError):
                return got

    def abort(self, grace_s: float = 5.0) -> None:
        """Stop now: cancel queued jobs, interrupt running ones, end workers that do not stop."""
        processes = list((getattr(self._pool, "_processes", None) or {}).values())
        self._pool.shutdown(wait=False, cancel_futures=True)
        for proc in processes:  # a running job unwinds (staged outputs removed) on SIGINT
            if proc.is_alive():
                with contextlib.suppress(ProcessLookupError):
                    os.kill(proc.pid, signal.SIGINT)
        deadline = time.monotonic() + grace_s
        for proc in processes:
            proc.join(max(0.0, deadline - time.monotonic()))
        for proc in processes:
            if proc.is_alive():
                proc.terminate()
                proc.join(2.0)
            if proc.is_alive():
                proc.kill()
        self._close_queue()

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)
        self._close_queue()

    def _close_queue(self) -> None:
        self._queue.close()
        self._queue.cancel_join_thread()


_SCHEDULER = re.compile(r"(?:(?:tcp|tls)://)?(\[[0-9A-Fa-f:.]+\]|[^\s:/\[\]@]+):(\d{1,5})")


def _check_scheduler(address: str, timeout_s: float) -> None:
    """An address of the form tcp://HOST:PORT where something listens; InputError otherwise (before
    dask's client, which on a bad address leaves a traceback behind as it is collected)."""
    found = _SCHEDULER.fullmatch(address.strip())
    if not found or not 0 < int(found.group(2)) < 65536:
        raise InputError(f"scheduler {address!r}: not a scheduler address; expected tcp://HOST:PORT, e.g. "
                         "tcp://127.0.0.1:8786")
    host, port = found.group(1).strip("[]"), int(found.group(2))
    try:
        socket.create_connection((host, port), timeout=timeout_s).close()
    except OSError as exc:
        why = exc.strerror or type(exc).__name__
        raise InputError(f"scheduler {address!r}: cannot connect ({why}); expected the address of a running "
                         "dask scheduler, e.g. tcp://HOST:8786") from None


class DaskExecutor:
    """Jobs as tasks on an existing dask.distributed scheduler (all ready jobs are submitted)."""

    reruns_lost_jobs = True  # the scheduler reruns a task whose worker died
    poll_s = 0.5

    def __init__(self, address: str, workers: int | None = None, timeout_s: float = 10.0):
        _check_scheduler(address, timeout_s)
        try:
            from distributed import Client
        except ImportError as exc:  # pragma: no cover - distributed is a dependency
            raise InputError(f"scheduler {address!r}: dask.distributed is not installed ({exc}); "
                             "expected `pip install distributed`") from None
        try:
            self._client = Client(address, timeout=timeout_s, set_as_default=False)
        except (OSError, TimeoutError, ValueError) as exc:
            raise InputError(f"scheduler {address!r}: cannot connect ({type(exc).__name__}: "
                             f"{' '.join(str(exc).split())[:200]}); expected the address of a running "
                             "dask scheduler, e.g. tcp://HOST:8786") from None
        self.capacity = int(workers) if workers else 1 << 30
        self.description = f"dask scheduler {address}"
        self._futures: set = set()  # submitted and not yet released
        self._ledger: Path | None = None
        self._seen: set[str] = set()
        self._workers = self._worker_names()
        self._next_poll = 0.0

    def submit(self, task: dict):
        key = f"evtorque-batch-{task['slug']}-{uuid.uuid4().hex[:8]}"
        future = self._client.submit(run_job, task, key=key, pure=False)
        self._futures.add(future)
        return future

    def watch(self, run_dir: Path) -> None:
        self._ledger = Path(run_dir) / LEDGER

    def release(self, future) -> None:
        """Its result is recorded: the scheduler may forget the task (and never recompute it)."""
        self._futures.discard(future)
        future.release()

    @staticmethod
    def is_worker_death(exc: BaseException) -> bool:
        from distributed.scheduler import KilledWorker

        return isinstance(exc, KilledWorker)  # the scheduler gave up on it (its allowed failures)

    def restart(self) -> None:  # pragma: no cover - never asked for (reruns_lost_jobs)
        pass

    def events(self) -> list[tuple]:
        """("started", job, pid, worker address) from the ledger and ("worker-lost", address,
        name) for each worker that left the scheduler, at most every `poll_s`."""
        now = time.monotonic()
        if now < self._next_poll:
            return []
        self._next_poll = now + self.poll_s
        got = []
        if self._ledger is not None and self._ledger.is_dir():
            for path in sorted(self._ledger.glob("*/start-*.json")):
                if str(path) in self._seen:
                    continue
                with contextlib.suppress(OSError, ValueError, KeyError, TypeError, RecursionError):
                    doc = json.loads(path.read_text())
                    self._seen.add(str(path))
                    got.append(("started", doc["job"], doc["pid"], doc.get("address")))
        try:
            current = self._worker_names()
        except (OSError, TimeoutError):  # the scheduler is busy or gone: the futures will say
            return got
        got += [("worker-lost", address, name) for address, name in sorted(self._workers.items())
                if address not in current]
        self._workers = current
        return got

    def _worker_names(self) -> dict[str, str]:
        info = self._client.scheduler_info(n_workers=-1).get("workers", {})
        return {address: str(w.get("name", address)) for address, w in info.items()}

    def abort(self, grace_s: float = 5.0) -> None:
        pending = [f for f in self._futures if not f.done()]
        if pending:
            self._client.cancel(pending)
        self.close()

    def close(self) -> None:
        self._futures = set()
        self._client.close()
