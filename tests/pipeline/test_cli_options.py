"""The command line's manners: a version, help on every option, one spelling per option (the
batch file's keys with "-" for "_"), older spellings read with a note, progress bars that end
at what was asked for."""

import argparse
import logging
import re

import pytest

from evtorque.pipeline.cli import DEPRECATED_OPTIONS, build_parser, main


def _subparsers(parser: argparse.ArgumentParser, path=()):
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, child in action.choices.items():
                yield from _subparsers(child, path + (name,))


def test_version_and_help_on_every_option(capsys):
    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code == 0 and re.fullmatch(r"evtorque \d+\.\d+\.\d+\S*\n", capsys.readouterr().out)
    missing = [f"{' '.join(path) or 'evtorque'} {action.option_strings or action.dest}"
               for path, parser in _subparsers(build_parser()) for action in parser._actions
               if not isinstance(action, argparse._SubParsersAction)
               and action.help in (None, "", argparse.SUPPRESS)]
    assert missing == []


def test_one_spelling_per_option_as_the_batch_file_and_the_library_spell_it():
    parser = build_parser()
    commands = dict(_subparsers(parser))
    generate, coverage = commands[("generate",)], commands[("coverage",)]
    assert generate.parse_args(["--scenario", "x", "--seed", "1", "--out", "o", "--duration-s", "60"]).duration_s == 60
    args = coverage.parse_args(["d.parquet", "--out", "o", "--pedal-bin-pct", "2.5", "--min-dwell-samples", "4"])
    assert (args.pedal_bin_pct, args.min_dwell_samples) == (2.5, 4)
    from evtorque.pipeline.coverage.analysis import coverage as coverage_fn
    import inspect

    keywords = set(inspect.signature(coverage_fn).parameters)
    flags = {a.dest for a in coverage._actions if a.option_strings and a.dest not in ("help", "out")}
    assert flags <= keywords  # the CLI names are the library's (and the batch options')


def test_older_spellings_work_with_a_note(tmp_path, capsys, small_scenario):
    assert set(DEPRECATED_OPTIONS) == {"--duration", "--pedal-bin", "--omega-bin", "--torque-bin", "--min-dwell"}
    assert main(["generate", "--scenario", str(small_scenario), "--seed", "0", "--out", str(tmp_path / "g"),
                 "--duration", "20"]) == 0
    captured = capsys.readouterr()
    assert "note: option --duration is deprecated; write --duration-s" in captured.err
    assert "samples: 200" in captured.out


def test_the_progress_of_a_short_run_ends_at_its_duration(caplog):
    """A lap's progress records (the bar on a terminal, the lines on a pipe): simulated seconds of a
    run cut short, metres of the route for a whole lap."""
    from types import SimpleNamespace

    from evtorque.pipeline.sumo.run import _progress_logger

    caplog.set_level(logging.INFO, logger="evtorque.pipeline.sumo.run")
    short = _progress_logger(SimpleNamespace(route_info={"length_m": 12_000.0}, seed=3, duration_s=600.0))
    short(300.0, 4000.0)
    short(600.0, 8000.0)
    lap = _progress_logger(SimpleNamespace(route_info={"length_m": 12_000.0}, seed=3, duration_s=None))
    lap(300.0, 4000.0)
    got = [(r.progress["done"], r.progress["total"], r.progress["unit"]) for r in caplog.records]
    assert got == [(300.0, 600.0, "s"), (600.0, 600.0, "s"), (4000.0, 12_000.0, "m")]
    assert caplog.records[0].getMessage() == "SUMO lap, seed 3: 4.0 km, t = 300 s"


def test_the_main_job_takes_the_trainings_options_and_checks_them_first(tmp_path, capsys):
    """`evtorque run` takes train's hyperparameters (a car's simulation-only recipe, say), spelt as
    train spells them, and refuses a bad one before any lap is driven."""
    from evtorque.pipeline.cli import _given_hyperparameters

    run = dict(_subparsers(build_parser()))[("run",)]
    args = run.parse_args(["--omega-from-speed", "--nb", "12", "1", "1", "1", "--units", "20"])
    assert _given_hyperparameters(args) == {"omega_from_speed": True, "nb": [12, 1, 1, 1], "units": 20}
    assert _given_hyperparameters(run.parse_args([])) == {}
    assert main(["run", "--out", str(tmp_path / "r"), "--nb", "0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nb" in err[0] and "expected" in err[0]
    assert not (tmp_path / "r").exists()
