"""Benchmark: the exported FMU's step through FMPy against the raw C step (issue 17).

Model: ``--model DIR`` (a training output or a model directory), else a NARX of the default
structure (pipeline.jobs.identify.DEFAULT_OPTIONS: orders and 15 units) fitted briefly to the
artemis-urban cycle: the step cost depends on the structure, not on how well it is trained.

Measures and prints, per sample (best of 3 rounds):
- FMPy: ``setReal`` + ``doStep`` + ``getReal`` (what a Python test bench does each sample), and
  ``doStep`` alone;
- ``fmi2DoStep`` of the same library called through ctypes without FMPy's wrapper;
- the raw C step of the model export (``evt_narx_step``) called through ctypes;
- the C step in a C loop (bench/train.py's timer: no foreign-function call at all), and the
  FMU's own loop: one ``fmi2DoStep`` of k sample times runs k model steps inside the library;
and the largest difference between FMPy's simulation of the FMU and the Python free run over the
whole cycle (from rest). Writes bench/results/export.json. Usage::

    .venv/bin/python bench/export.py [--model DIR] [--steps N]
"""

from __future__ import annotations

import argparse
import ctypes
import importlib.util
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# bench/ holds scripts named like the packages (vehicle.py, coverage.py): keep it off the path
BENCH = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != BENCH]
_spec = importlib.util.spec_from_file_location("bench_train", BENCH / "train.py")
_train_bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_train_bench)
c_latency = _train_bench.c_latency  # the C step timed in a C loop

import numpy as np  # noqa: E402

RESULTS = BENCH / "results" / "export.json"
ROUNDS = 3


def timing_model(root: Path) -> tuple[Path, Path]:
    """(model directory, dataset) of a briefly fitted NARX with the default structure."""
    from evtorque.pipeline.jobs.generate import cycle
    from evtorque.pipeline.jobs.identify import DEFAULT_OPTIONS, train

    cycle("artemis-urban", root / "cycle")
    data = root / "cycle" / "dataset.parquet"
    opts = {k: DEFAULT_OPTIONS[k] for k in ("na", "nb", "nk", "units", "n_threads")}
    train([data], [], root / "model", figures=False, restarts=1, one_step_iters=30, horizons=(20,),
          free_run_iters=2, **opts)
    return root / "model", data


def best_ns(fn, n: int) -> float:
    """Best of ROUNDS of fn(n), in ns per call."""
    times = []
    for _ in range(ROUNDS):
        t0 = time.perf_counter()
        fn(n)
        times.append(time.perf_counter() - t0)
    return min(times) / n * 1e9


def fmpy_figures(fmu_path: Path, model, u: np.ndarray, steps: int) -> dict:
    from fmpy import extract, read_model_description
    from fmpy.simulation import instantiate_fmu

    md = read_model_description(str(fmu_path))
    unzipdir = extract(str(fmu_path))
    ts = model.sample_time_s_
    n_in = u.shape[1]
    vr_in, vr_out = list(range(n_in)), [n_in]
    try:
        fmu = instantiate_fmu(unzipdir, md, "CoSimulation")
        state = {"t": 0.0}

        def start():
            fmu.reset()
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            state["t"] = 0.0

        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        rows = [list(r) for r in u]

        def set_do_get(n):
            start()
            for k in range(n):
                fmu.setReal(vr_in, rows[k % len(rows)])
                fmu.doStep(k * ts, ts)
                fmu.getReal(vr_out)

        def do_step(n):
            start()
            for k in range(n):
                fmu.doStep(k * ts, ts)

        do_step_c = fmu.dll.fmi2DoStep
        do_step_c.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        do_step_c.restype = ctypes.c_int

        def raw_do_step(n):
            start()
            for k in range(n):
                do_step_c(fmu.component, k * ts, ts, 1)

        def one_long_step(n):
            start()
            fmu.setReal(vr_in, rows[len(rows) // 2])
            fmu.doStep(0.0, n * ts)

        out = {
            "fmpy_set_do_get_ns": best_ns(set_do_get, steps),
            "fmpy_do_step_ns": best_ns(do_step, steps),
            "ctypes_fmi2DoStep_ns": best_ns(raw_do_step, steps),
            "fmu_internal_step_ns": best_ns(one_long_step, 100 * steps),
        }
        fmu.terminate()
        fmu.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    return out


def ctypes_c_step_ns(model, u: np.ndarray, steps: int, work: Path) -> float:
    """The export's step function called through ctypes, per call."""
    from evtorque.ident.export import export_c

    cc = shutil.which("cc")
    src, _ = export_c(model, work / "model.c")
    lib = work / "model.so"
    subprocess.run([cc, "-std=c99", "-O2", "-fPIC", "-shared", "-o", str(lib), str(src), "-lm"], check=True,
                   capture_output=True)
    dll = ctypes.CDLL(str(lib))
    o = model.orders_
    hist = max(k + b for k, b in zip(o.nk, o.nb))
    state = (ctypes.c_double * (o.na + o.n_inputs * hist))()  # the layout of evt_narx_state
    dll.evt_narx_init(state)
    step = dll.evt_narx_step
    step.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
    step.restype = ctypes.c_double
    rows = [(ctypes.c_double * u.shape[1])(*r) for r in u]

    def run(n):
        for k in range(n):
            step(state, rows[k % len(rows)])

    return best_ns(run, steps)


def fmpy_vs_python(fmu_path: Path, model, data) -> float:
    """Largest |FMPy simulation - Python free run from rest| over the whole dataset, Nm."""
    from fmpy import simulate_fmu

    from evtorque.ident.data import IdentData

    ts, w = model.sample_time_s_, model.window_
    signals = np.array([(k * ts, *row) for k, row in enumerate(data.u)],
                       dtype=[("time", np.float64)] + [(n, np.float64) for n in model.input_names_])
    res = simulate_fmu(str(fmu_path), input=signals, stop_time=data.n_samples * ts, output_interval=ts)
    rest = IdentData(np.vstack([np.zeros((w, data.n_inputs)), data.u]), np.zeros(w + data.n_samples), "rest",
                     input_names=model.input_names_, output_name=model.output_name_, sample_time_s=ts)
    return float(np.max(np.abs(res[model.output_name_][1:] - model.simulate(rest)[w:])))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", help="training output or model directory (default: a timing model)")
    parser.add_argument("--data", help="dataset for the FMPy-Python comparison (default: artemis-urban)")
    parser.add_argument("--steps", type=int, default=20000, help="calls per timing round")
    args = parser.parse_args(argv)

    from evtorque.ident.fmu import find_compiler
    from evtorque.pipeline.jobs.identify import _load_models, export, read_ident_dataset

    if find_compiler() is None:
        print("no C compiler: nothing to time", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory(prefix="evtorque-bench-export-") as tmp:
        work = Path(tmp)
        if args.model:
            model_dir, data_path = Path(args.model), Path(args.data) if args.data else None
        else:
            model_dir, data_path = timing_model(work)
        if data_path is None:
            from evtorque.pipeline.jobs.generate import cycle

            cycle("artemis-urban", work / "cycle")
            data_path = work / "cycle" / "dataset.parquet"
        models = _load_models(model_dir)
        model = models.get("narx") or next(iter(models.values()))
        data = read_ident_dataset(data_path, model.input_names_, model.output_name_).data
        t0 = time.perf_counter()
        fmu = export(model_dir, "fmu", work / "narx.fmu")
        export_s = time.perf_counter() - t0
        u = data.u[: min(4096, data.n_samples)]
        figures = {
            "model": model.structure(),
            "export_fmu_s": export_s,
            "guid": fmu["guid"],
            "compiler": fmu["compiler"],
            "steps_per_round": args.steps,
            **fmpy_figures(work / "narx.fmu", model, u, args.steps),
            "ctypes_c_step_ns": ctypes_c_step_ns(model, u, args.steps, work),
            "c_loop_step_ns": c_latency(model_dir).get("ns_per_step"),
            "fmpy_vs_python_max_abs_nm": fmpy_vs_python(work / "narx.fmu", model, data),
            "comparison_samples": data.n_samples,
            "python": sys.version.split()[0],
        }
    print(f"model: {figures['model']['kind']} {figures['model']['n_params']} parameters; FMU exported and "
          f"compiled in {export_s:.2f} s ({figures['compiler']})")
    for key, label in (("fmpy_set_do_get_ns", "FMPy setReal + doStep + getReal"),
                       ("fmpy_do_step_ns", "FMPy doStep"),
                       ("ctypes_fmi2DoStep_ns", "fmi2DoStep through ctypes"),
                       ("ctypes_c_step_ns", "raw C step through ctypes"),
                       ("c_loop_step_ns", "raw C step in a C loop"),
                       ("fmu_internal_step_ns", "FMU step inside one long fmi2DoStep")):
        print(f"  {label:40s} {figures[key]:10.1f} ns per sample")
    print(f"FMPy vs Python free run: max |difference| {figures['fmpy_vs_python_max_abs_nm']:.3g} Nm over "
          f"{figures['comparison_samples']} samples")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(figures, indent=2) + "\n")
    print(f"wrote {RESULTS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
