"""Where batch jobs run: a local process pool, or an existing Dask distributed cluster.

Both executors take the same task dicts, run `pipeline.batch.jobs.run_job` and hand back
futures that `pipeline.batch.run` polls with ``done()``. The local pool uses spawned processes (a
fresh interpreter per worker: no inherited libsumo or torch state); each generate job starts
its own SUMO process from there. A worker that dies (killed, out of memory) breaks a
`ProcessPoolExecutor`; `restart()` starts a new pool, and the caller decides what to rerun.
On Dask a dead worker's task is retried by the scheduler on another worker and fails with
`KilledWorker` when all those die too.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import queue as queue_module
import signal
import time
import uuid
from concurrent.futures import CancelledError, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from pipeline.batch.jobs import init_local_worker, run_job
from pipeline.errors import InputError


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
        self._pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=self._ctx,
                                         initializer=init_local_worker, initargs=(self._queue,))

    def submit(self, task: dict):
        return self._pool.submit(run_job, task)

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


class DaskExecutor:
    """Jobs as tasks on an existing dask.distributed scheduler (all ready jobs are submitted)."""

    def __init__(self, address: str, workers: int | None = None, timeout_s: float = 10.0):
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
        self._futures = []

    def submit(self, task: dict):
        key = f"evtorque-batch-{task['slug']}-{uuid.uuid4().hex[:8]}"
        future = self._client.submit(run_job, task, key=key, pure=False)
        self._futures.append(future)
        return future

    @staticmethod
    def is_worker_death(exc: BaseException) -> bool:
        return False  # the scheduler already retried on other workers (KilledWorker: a failure)

    def restart(self) -> None:  # pragma: no cover - never asked for (is_worker_death is False)
        pass

    @staticmethod
    def events() -> list[tuple]:
        return []

    def abort(self, grace_s: float = 5.0) -> None:
        pending = [f for f in self._futures if not f.done()]
        if pending:
            self._client.cancel(pending)
        self.close()

    def close(self) -> None:
        self._futures = []
        self._client.close()

