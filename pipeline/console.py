"""The command line's console: the library's log records on stderr, progress bars or lines.

Used by `pipeline.cli` alone (the library only logs; this is where a program decides what the log
looks like). Results stay on stdout (the CLI prints them); everything here goes to stderr:

- messages (INFO and up; DEBUG with ``--verbose``, WARNING and up with ``--quiet``);
- progress: records that carry ``extra={"progress": {"task": ..., "done": ..., "total": ...,
  "unit": ...}}`` (a SUMO lap, a batch, a training stage). On a terminal they move a tqdm bar per
  task; on a pipe or a file they are lines, at most one every `PIPE_PROGRESS_INTERVAL_S`, and a
  line comes at least every `PIPE_HEARTBEAT_S` + 1 s while the command runs (the last one again,
  saying it is still working), so a log read through a pipe never goes quiet for more than 10 s.
"""

from __future__ import annotations

import contextlib
import logging
import math
import sys
import threading
import time

# The loggers of the library's packages (a module's logger is logging.getLogger(__name__)); "evtorque"
# is the package name they install under.
LIBRARY_LOGGERS = ("evtorque",)
PROGRESS = "progress"  # the LogRecord attribute of a progress record
PIPE_PROGRESS_INTERVAL_S = 5.0
PIPE_HEARTBEAT_S = 9.0
_TICK_S = 1.0  # how often the heartbeat looks at the clock


class ProgressThrottle:
    """Which lines a pipe gets: every message; a progress line if `interval_s` have passed since
    the last line; and from `tick` the last line again once `heartbeat_s` have passed without one.

    `clock` is a function returning seconds (time.monotonic; a test gives a fake one).
    """

    def __init__(self, interval_s: float = PIPE_PROGRESS_INTERVAL_S, heartbeat_s: float = PIPE_HEARTBEAT_S,
                 clock=time.monotonic):
        self.interval_s, self.heartbeat_s, self.clock = float(interval_s), float(heartbeat_s), clock
        self._last_emit_s = -math.inf
        self._latest: str | None = None
        self._latest_s = 0.0
        self._lock = threading.Lock()

    def offer(self, text: str, progress: bool) -> str | None:
        """The line to write for a record now, or None (a progress line too soon after the last)."""
        with self._lock:
            now = self.clock()
            self._latest, self._latest_s = text, now
            if progress and now - self._last_emit_s < self.interval_s:
                return None
            self._last_emit_s = now
            return text

    def tick(self) -> str | None:
        """A heartbeat line if none was written for `heartbeat_s` (and there was one at all)."""
        with self._lock:
            now = self.clock()
            if self._last_emit_s == -math.inf or now - self._last_emit_s < self.heartbeat_s:
                return None
            self._last_emit_s = now
            return f"still working: {self._latest} ({now - self._latest_s:.0f} s ago)"


class _Formatter(logging.Formatter):
    """`evtorque: warning: ...` for warnings and up, `[package.module] ...` for messages, the
    command line's own as `evtorque: ...`, debug lines with the logger's full name."""

    def format(self, record: logging.LogRecord) -> str:
        text = record.getMessage()
        if record.exc_info and record.levelno >= logging.WARNING:
            text += " (" + (str(record.exc_info[1]) or type(record.exc_info[1]).__name__) + ")"
        if record.levelno >= logging.WARNING:
            return f"evtorque: {record.levelname.lower()}: {text}"
        if record.levelno < logging.INFO:
            return f"evtorque: debug: {record.name.removeprefix('evtorque.')}: {text}"
        if record.name.endswith("cli"):
            return f"evtorque: {text}"
        return f"[{'.'.join(record.name.split('.')[-2:])}] {text}"


class ConsoleHandler(logging.Handler):
    """Writes records to `stream` (stderr): bars on a terminal, throttled lines on a pipe."""

    def __init__(self, stream, *, terminal: bool | None = None, throttle: ProgressThrottle | None = None):
        super().__init__()
        self.stream = stream
        self.terminal = _is_terminal(stream) if terminal is None else terminal
        self.throttle = throttle or ProgressThrottle()
        self.bars: dict[str, object] = {}
        self.setFormatter(_Formatter())

    def emit(self, record: logging.LogRecord) -> None:
        try:
            progress = getattr(record, PROGRESS, None)
            text = self.format(record)
            if self.terminal:
                if progress is not None:
                    self._bar(progress, record.getMessage())
                else:
                    self._write(text)
                return
            line = self.throttle.offer(text, progress is not None)
            if line is not None:
                self._write(line)
        except Exception:  # a log line must not end the command
            self.handleError(record)

    def heartbeat(self) -> None:
        line = self.throttle.tick()
        if line is not None:
            self.acquire()
            try:
                self._write(line)
            finally:
                self.release()

    def _write(self, line: str) -> None:
        if self.bars:
            from tqdm import tqdm

            tqdm.write(line, file=self.stream)
        else:
            self.stream.write(line + "\n")
            self.stream.flush()

    def _bar(self, progress: dict, text: str) -> None:
        from tqdm import tqdm

        task = str(progress.get("task", "progress"))
        total, done = float(progress.get("total") or 0.0), float(progress.get("done") or 0.0)
        bar = self.bars.get(task)
        if bar is None:
            bar = self.bars[task] = tqdm(total=round(total) or None, unit=str(progress.get("unit", "")), desc=task,
                                         leave=False, file=self.stream, dynamic_ncols=True)
        if total and round(total) != bar.total:
            bar.total = round(total)
        bar.n = min(round(done), bar.total) if bar.total else round(done)
        bar.set_postfix_str(text[:60], refresh=False)
        bar.refresh()
        if total and done >= total:
            bar.close()
            del self.bars[task]

    def close(self) -> None:
        for bar in self.bars.values():
            bar.close()
        self.bars.clear()
        super().close()


def _is_terminal(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):
        return False


def level_of(quiet: bool, verbose: bool) -> int:
    """The library's log level: --quiet warnings and errors, --verbose debug, else messages."""
    return logging.WARNING if quiet else logging.DEBUG if verbose else logging.INFO


@contextlib.contextmanager
def console(level: int, stream=None):
    """The library's loggers at `level` write to `stream` (default sys.stderr) for the block; then
    everything is as before (the handler removed, the levels back, the heartbeat stopped)."""
    handler = ConsoleHandler(sys.stderr if stream is None else stream)
    handler.setLevel(level)
    loggers = [logging.getLogger(name) for name in LIBRARY_LOGGERS]
    saved = [(lg, lg.level, lg.propagate) for lg in loggers]
    for lg in loggers:
        lg.addHandler(handler)
        lg.setLevel(level)
        lg.propagate = False  # one line per record, whatever the root logger has
    stop = threading.Event()
    beat = None
    if not handler.terminal:
        def run() -> None:
            while not stop.wait(_TICK_S):
                handler.heartbeat()

        beat = threading.Thread(target=run, name="evtorque-heartbeat", daemon=True)
        beat.start()
    try:
        yield handler
    finally:
        stop.set()
        if beat is not None:
            beat.join(timeout=2 * _TICK_S)
        for lg, lvl, prop in saved:
            lg.removeHandler(handler)
            lg.setLevel(lvl)
            lg.propagate = prop
        handler.close()
