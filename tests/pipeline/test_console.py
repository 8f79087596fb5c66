"""The command line's console: results on stdout, messages and progress on stderr, --quiet and
--verbose, progress lines on a pipe at most 10 s apart, and a library that leaves matplotlib's
backend alone."""

import io
import json
import logging
import subprocess
import sys
from pathlib import Path

import pytest

from evtorque.pipeline.cli import main
from evtorque.pipeline.console import PIPE_HEARTBEAT_S, PIPE_PROGRESS_INTERVAL_S, ConsoleHandler, ProgressThrottle, console

REPO = Path(__file__).resolve().parents[2]


class FakeClock:
    def __init__(self):
        self.now_s = 0.0

    def __call__(self) -> float:
        return self.now_s


def _progress(log, done, total=100.0):
    log.info("lap %.0f m", done, extra={"progress": {"task": "lap", "done": done, "total": total, "unit": "m"}})


def test_on_a_pipe_progress_lines_come_at_least_every_10_s_and_not_in_a_flood():
    """A fake clock: progress every 0.2 s for 60 s, then 40 s of silence (a long write, say), then
    messages. The heartbeat ticks every second as the console's thread does."""
    clock = FakeClock()
    stream = io.StringIO()
    handler = ConsoleHandler(stream, terminal=False, throttle=ProgressThrottle(clock=clock))
    log = logging.getLogger("evtorque.pipeline.test_console_pipe")
    log.addHandler(handler)
    log.setLevel(logging.INFO)
    log.propagate = False
    written = []  # (time, line)

    def take():
        for line in stream.getvalue().splitlines()[len(written):]:
            written.append((clock.now_s, line))

    try:
        log.info("stage one")
        take()
        for k in range(1, 1001):  # a record every 0.2 s, the heartbeat every second
            clock.now_s = 0.2 * k
            if clock.now_s <= 60.0:
                _progress(log, clock.now_s)
            if k % 5 == 0:
                handler.heartbeat()
            take()
        log.info("stage two")  # a message goes out at once, however soon after a line
        take()
    finally:
        log.removeHandler(handler)
    times = [t for t, _ in written]
    gaps = [b - a for a, b in zip(times, times[1:])]
    assert max(gaps) <= 10.0
    progress = [t for t, line in written if line.startswith("[pipeline.test_console_pipe] lap")]
    assert all(b - a >= PIPE_PROGRESS_INTERVAL_S - 1e-9 for a, b in zip(progress, progress[1:]))
    assert 10 <= len(progress) <= 60.0 / PIPE_PROGRESS_INTERVAL_S + 1  # 300 records, a dozen lines
    beats = [(t, line) for t, line in written if line.startswith("still working")]
    assert beats and all(t > 60.0 for t, _ in beats)  # only in the silence, repeating the last line
    assert beats[0][1] == f"still working: [pipeline.test_console_pipe] lap 60 m ({beats[0][0] - 60.0:.0f} s ago)"
    assert beats[0][0] - 60.0 <= PIPE_HEARTBEAT_S + 1.0
    assert written[0][1] == "[pipeline.test_console_pipe] stage one" and written[-1][1].endswith("stage two")


def test_the_throttle_lets_messages_through_and_holds_early_progress():
    clock = FakeClock()
    throttle = ProgressThrottle(interval_s=5.0, heartbeat_s=9.0, clock=clock)
    assert throttle.tick() is None  # nothing written yet: nothing to repeat
    assert throttle.offer("p0", True) == "p0"
    clock.now_s = 1.0
    assert throttle.offer("p1", True) is None and throttle.offer("m", False) == "m"
    clock.now_s = 5.5
    assert throttle.offer("p2", True) is None  # 4.5 s after the message
    clock.now_s = 6.0
    assert throttle.offer("p3", True) == "p3"
    clock.now_s = 14.9
    assert throttle.tick() is None
    clock.now_s = 15.0
    assert throttle.tick() == "still working: p3 (9 s ago)"


def _cli(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_results_on_stdout_messages_on_stderr_quiet_and_verbose(tmp_path, capsys):
    code, out, err = _cli(capsys, "cycle", "artemis-urban", "--out", tmp_path / "a")
    assert code == 0 and "samples: 9931" in out and f"wrote {tmp_path / 'a' / 'summary.json'}" in out
    assert "[jobs.generate] cycle artemis-urban: 9931 samples" in err and "[jobs.generate]" not in out
    assert "debug" not in err
    code, out_q, err_q = _cli(capsys, "--quiet", "cycle", "artemis-urban", "--out", tmp_path / "a")
    assert code == 0 and err_q == ""
    assert [line for line in out_q.splitlines() if "wall_s" not in line] == \
        [line for line in out.splitlines() if "wall_s" not in line]  # the same results
    code, out_v, err_v = _cli(capsys, "--verbose", "cycle", "artemis-urban", "--out", tmp_path / "a")
    assert code == 0 and "evtorque: debug: pipeline.jobs.generate: cycle artemis-urban: driven in" in err_v
    assert "debug" not in out_v
    # a deprecation note is a message: on stderr, left out with --quiet
    code, _, err = _cli(capsys, "coverage", tmp_path / "a", "--out", tmp_path / "c", "--pedal-bin", "5")
    assert code == 0 and "evtorque: note: option --pedal-bin is deprecated" in err
    code, _, err = _cli(capsys, "--quiet", "coverage", tmp_path / "a", "--out", tmp_path / "c", "--pedal-bin", "5")
    assert code == 0 and err == ""
    # bad input: still its one line with --quiet
    code, out, err = _cli(capsys, "--quiet", "cycle", "artemis-nowhere", "--out", tmp_path / "b")
    assert code == 2 and out == "" and len(err.splitlines()) == 1 and err.startswith("evtorque: error: ")
    with pytest.raises(SystemExit):
        main(["--quiet", "--verbose", "cycle", "artemis-urban", "--out", str(tmp_path / "b")])
    assert "not allowed with argument" in capsys.readouterr().err


def test_the_console_leaves_the_loggers_as_it_found_them():
    names = ("evtorque",)  # the one library logger: evtorque.pipeline, evtorque.vehicle, evtorque.ident below it
    before = [(logging.getLogger(n).level, logging.getLogger(n).propagate, list(logging.getLogger(n).handlers))
              for n in names]
    with console(logging.DEBUG, io.StringIO()) as handler:
        assert all(handler in logging.getLogger(n).handlers for n in names)
        assert logging.getLogger("evtorque.ident.training").getEffectiveLevel() == logging.DEBUG
    assert before == [(logging.getLogger(n).level, logging.getLogger(n).propagate, list(logging.getLogger(n).handlers))
                      for n in names]


def test_the_library_never_sets_matplotlib_s_backend(tmp_path):
    """Another program's backend (here 'svg', as a notebook's or a GUI's would be) survives
    importing every module that draws, and drawing each kind of figure; pyplot is never loaded."""
    probe = f"""
import json, sys
import numpy as np
import matplotlib
before = matplotlib.get_backend()
import evtorque.pipeline.cli, evtorque.pipeline.coverage.plots, evtorque.pipeline.realism.plots
import evtorque.pipeline.report.figures, evtorque.pipeline.report.html, evtorque.pipeline.calibration.figures
import evtorque.ident.plots
after_import = matplotlib.get_backend()
from pathlib import Path
out = Path({str(tmp_path)!r})
from evtorque.pipeline.coverage.plots import coverage_rounds_figure
from evtorque.pipeline.realism.plots import safd_figure
from evtorque.ident.plots import plot_fit
coverage_rounds_figure([{{"round": 0, "coverage_drivable_pct": 40.0, "coverage_pct": 30.0, "coverage_2d_pct": 50.0}},
                        {{"round": 1, "coverage_drivable_pct": 60.0, "coverage_pct": 45.0, "coverage_2d_pct": 70.0}}],
                       out / "rounds.png")
t = np.arange(0.0, 600.0, 0.1)
safd_figure([("a", t, 10 + 5 * np.sin(t / 30))], out)
plot_fit(t, np.sin(t), np.sin(t) + 0.01, out / "fit.png", title="fit")
print(json.dumps([before, after_import, matplotlib.get_backend(), "matplotlib.pyplot" in sys.modules]))
"""
    env = {"PATH": "/usr/bin:/bin", "MPLBACKEND": "svg", "HOME": str(tmp_path)}
    proc = subprocess.run([sys.executable, "-c", probe], cwd=REPO, env=env, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    before, after_import, after_plots, pyplot = json.loads(proc.stdout.strip().splitlines()[-1])
    assert before == after_import == after_plots == "svg" and pyplot is False
    assert all((tmp_path / name).stat().st_size > 1000 for name in ("rounds.png", "safd.png", "fit.png"))


def test_on_a_terminal_progress_is_a_bar_and_messages_print_above_it():
    stream = io.StringIO()
    handler = ConsoleHandler(stream, terminal=True)
    log = logging.getLogger("evtorque.pipeline.test_console_tty")
    log.addHandler(handler)
    log.setLevel(logging.INFO)
    log.propagate = False
    try:
        for done in (0.0, 50.0):
            _progress(log, done)
        assert list(handler.bars) == ["lap"]
        log.info("a message")
        _progress(log, 100.0)  # the task done: its bar closes
        assert handler.bars == {}
    finally:
        log.removeHandler(handler)
        handler.close()
    text = stream.getvalue()
    assert "lap:  50%|" in text and "50/100" in text and "[pipeline.test_console_tty] a message\n" in text
    assert "[pipeline.test_console_tty] lap" not in text  # progress only in the bar


def test_the_sumo_worker_s_own_messages_are_debug_lines_and_kept_for_an_error(caplog):
    """SUMO writes its warnings to the worker's stderr: each line a debug record of the parent
    (shown with --verbose), the last 20 kept for the message of a worker that dies."""
    import collections

    from evtorque.pipeline.sumo.run import _drain_stderr

    tail = collections.deque(maxlen=20)
    caplog.set_level(logging.DEBUG, logger="evtorque.pipeline.sumo.run")
    lines = b"".join(b"Warning: Teleporting vehicle 'bg%d'\n" % k for k in range(25)) + b"\n"
    _drain_stderr(io.BytesIO(lines), tail)
    got = [(r.levelno, r.getMessage()) for r in caplog.records]
    assert got == [(logging.DEBUG, f"SUMO worker: Warning: Teleporting vehicle 'bg{k}'") for k in range(25)]
    assert len(tail) == 20 and tail[-1] == b"\n" and tail[0] == b"Warning: Teleporting vehicle 'bg6'\n"
