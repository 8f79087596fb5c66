"""`evtorque train` takes a batch file's train keys as options (with units in the help), and
`evtorque export --format c --prefix NAME` names every exported C symbol NAME_*, so two models
compile and link into one program."""

import inspect
import json
import re
import shutil
import subprocess

import pytest

from evtorque.ident.models import NarxModel
from evtorque.pipeline.cli import TRAIN_HYPERPARAMETERS, build_parser, main
from evtorque.pipeline.jobs.identify import DEFAULT_OPTIONS, TRAIN_OPTIONS
from tests.ident.test_identify_files import files  # noqa: F401  (the fixture: a lap and a validation file)

TINY = ["--units", "2", "--restarts", "1", "--one-step-iters", "15", "--horizons", "20", "--free-run-iters", "3",
        "--check-every", "3", "--init-draws", "2", "--no-figures"]


@pytest.fixture(scope="module")
def two_models(files, tmp_path_factory):
    """Two trained models of different sizes, trained through the command line."""
    out = tmp_path_factory.mktemp("models")
    for name, units in (("small", "2"), ("large", "3")):
        args = ["train", "--data", str(files[0]), "--val", str(files[1]), "--out", str(out / name),
                "--inputs", "pedal_pct", "omega_radps", "vx_mps", *TINY]
        args[args.index("--units") + 1] = units
        assert main(args) == 0
    return out


def test_every_train_key_is_an_option_with_its_unit_and_default():
    # the batch file's train keys: train's keywords, but --inputs and --seed, which were options already
    assert set(TRAIN_HYPERPARAMETERS) == set(TRAIN_OPTIONS) - {"inputs", "seed"}
    defaults = {**{k: v.default for k, v in inspect.signature(NarxModel).parameters.items()}, **DEFAULT_OPTIONS}
    train = next(a for a in build_parser()._subparsers._group_actions[0].choices["train"]._actions
                 if a.dest == "units")
    assert train.option_strings == ["--units"]
    for name, (kind, text) in TRAIN_HYPERPARAMETERS.items():
        if kind in ("int", "int+", "int?", "float"):  # a number says what it counts or measures
            assert re.search(r", (samples|iterations|count|rows|checks|threads|1)\b", text), name
        if name in defaults and name != "nb":  # the help's default is the one train uses
            value = defaults[name]
            shown = ("on" if value else "off") if isinstance(value, bool) else (
                " ".join(map(str, value)) if isinstance(value, (tuple, list)) else f"{value:g}")
            assert f"default {shown}" in text, (name, text)


def test_train_options_reach_the_model(two_models):
    for name, units in (("small", 2), ("large", 3)):
        hyper = json.loads((two_models / name / "narx" / "model.json").read_text())["hyperparameters"]
        assert {k: hyper[k] for k in ("units", "restarts", "one_step_iters", "horizons", "free_run_iters",
                                      "check_every", "init_draws")} == {
            "units": units, "restarts": 1, "one_step_iters": 15, "horizons": [20], "free_run_iters": 3,
            "check_every": 3, "init_draws": 2}
        assert not (two_models / name / "figures").exists()


@pytest.mark.parametrize("extra, message", [
    (["--units", "0"], "units"),
    (["--horizons", "0"], "horizons"),
    (["--nb", "2", "2"], "nb"),  # two orders for three inputs
])
def test_bad_hyperparameter_is_one_line_exit_2_and_nothing_written(files, tmp_path, capsys, extra, message):
    out = tmp_path / "m"
    code = main(["train", "--data", str(files[0]), "--out", str(out), "--inputs", "pedal_pct", "omega_radps",
                 "vx_mps", *TINY, *extra])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and message in err[0] and err[0].startswith("evtorque: error: option")
    assert not out.exists()


def test_bad_option_value_is_refused_by_the_parser(files, tmp_path, capsys):
    with pytest.raises(SystemExit) as done:
        main(["train", "--data", str(files[0]), "--out", str(tmp_path / "m"), "--batch-rows", "many"])
    assert done.value.code == 2 and "expected an integer or none" in capsys.readouterr().err
    assert not (tmp_path / "m").exists()


def test_two_prefixed_exports_link_into_one_program(two_models, tmp_path):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.fail("no C compiler (cc, gcc) on PATH")
    for name in ("small", "large"):
        assert main(["export", "--model", str(two_models / name), "--format", "c", "--out",
                     str(tmp_path / f"{name}.c"), "--prefix", f"torque_{name}"]) == 0
    assert main(["export", "--model", str(two_models / "small"), "--format", "c", "--out",
                 str(tmp_path / "plain.c")]) == 0
    assert "evt_narx_step" in (tmp_path / "plain.h").read_text()  # the default prefix stays
    (tmp_path / "main.c").write_text(r"""
#include <stdio.h>
#include "small.h"
#include "large.h"
int main(void)
{
    torque_small_state a;
    torque_large_state b;
    double u[TORQUE_SMALL_N_INPUTS] = {40.0, 300.0, 10.0};
    double ya = 0.0, yb = 0.0;
    int t;
    torque_small_init(&a);
    torque_large_init(&b);
    for (t = 0; t < 50; ++t) { ya = torque_small_step(&a, u); yb = torque_large_step(&b, u); }
    printf("%.6f %.6f\n", ya, yb);
    return 0;
}
""")
    objects = []
    for name in ("small", "large", "main"):
        obj = tmp_path / f"{name}.o"
        subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-c", "-o", str(obj),
                        str(tmp_path / f"{name}.c")], check=True, capture_output=True, text=True)
        objects.append(str(obj))
    exe = tmp_path / "both"
    subprocess.run([cc, "-o", str(exe), *objects, "-lm"], check=True, capture_output=True, text=True)
    ya, yb = map(float, subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.split())
    assert ya != yb  # two models, each with its own weights
    if shutil.which("nm"):
        symbols = {name: set(re.findall(r" T (\w+)", subprocess.run(["nm", str(tmp_path / f"{name}.o")],
                                                                  capture_output=True, text=True).stdout))
                   for name in ("small", "large")}
        assert symbols["small"] == {"torque_small_init", "torque_small_warm", "torque_small_step"}
        assert symbols["large"] == {"torque_large_init", "torque_large_warm", "torque_large_step"}


@pytest.mark.parametrize("fmt, prefix, message", [
    ("c", "2fast", "prefix: got '2fast'; expected a C identifier"),
    ("json", "x", "prefix: applies to format 'c' only"),
])
def test_bad_prefix_is_one_line_exit_2_and_nothing_written(two_models, tmp_path, capsys, fmt, prefix, message):
    assert main(["export", "--model", str(two_models / "small"), "--format", fmt, "--out", str(tmp_path / f"m.{fmt}"),
                 "--prefix", prefix]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]
    assert list(tmp_path.iterdir()) == []
