"""evtorque: traffic-realistic battery-electric driving data from SUMO, and a NARX model of the
motor torque demand learnt from them (or from a real car's logs).

The subpackages are the stages' owners: :mod:`evtorque.pipeline` (scenarios, SUMO, datasets,
coverage, realism, logs, calibration, batches, the command line), :mod:`evtorque.vehicle` (the BEV
and its driver) and :mod:`evtorque.ident` (the ARX / NARX models, FMU and C export).

The functions here are the command line's stages for scripts: each takes what its command takes
(paths, names, options with units), writes the same outputs, and returns the summary that the
command writes as JSON. Bad input raises :class:`InputError` (one line naming the file, the field
and what was expected), as the command exits with status 2. ::

    import evtorque

    lap = evtorque.generate("rwd_loop", 0, "out/lap", duration_s=600)
    cov = evtorque.coverage(["out/lap"], "out/coverage")
    metrics = evtorque.train(["out/lap"], [], "out/model")
    print(lap["distance_m"], cov["coverage_pct"], metrics["narx"])

Importing ``evtorque`` is cheap: a function's stage (and SUMO, torch, numba) load on first use.
"""

from __future__ import annotations

from importlib import import_module
from pathlib import Path

# In a source tree (a checkout, an editable install, a git worktree) the subpackages are the
# repository's folders beside this one (pipeline/, vehicle/, ident/, sumo_scenarios/): the tree
# that holds this file is the one that runs. An installed wheel holds them inside this package.
_TREE = Path(__file__).resolve().parent.parent
if (_TREE / "pyproject.toml").is_file() and (_TREE / "pipeline" / "__init__.py").is_file():
    __path__.append(str(_TREE))  # noqa: F821 (a package's __path__)

# name -> (module, attribute): the API, loaded on first use
_API = {
    "generate": ("evtorque.pipeline.jobs.generate", "generate"),
    "cycle": ("evtorque.pipeline.jobs.generate", "cycle"),
    "import_logs": ("evtorque.pipeline.logs.importer", "import_logs"),
    "calibrate": ("evtorque.pipeline.calibration.calibrate", "calibrate"),
    "replay": ("evtorque.pipeline.calibration.replay", "replay"),
    "dyno": ("evtorque.pipeline.jobs.dyno", "dyno"),
    "coverage": ("evtorque.pipeline.coverage.analysis", "coverage"),
    "train": ("evtorque.pipeline.jobs.identify", "train"),
    "evaluate": ("evtorque.pipeline.jobs.identify", "evaluate"),
    "export": ("evtorque.pipeline.jobs.identify", "export"),
    "realism": ("evtorque.pipeline.realism.files", "realism_job"),
    "run": ("evtorque.pipeline.jobs.main", "run_main_job"),
    "read_dataset": ("evtorque.pipeline.dataset.io", "read_dataset"),
    "load_model": ("evtorque.ident.persist", "load_model"),
    "load_vehicle_params": ("evtorque.vehicle.parameters", "load_vehicle_params"),
    "InputError": ("evtorque.pipeline.errors", "InputError"),
}
__all__ = sorted(_API) + ["__version__"]


def __getattr__(name: str):
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version

        try:
            return version("evtorque")
        except PackageNotFoundError:  # a source tree that was never installed
            return "0+unknown"
    if name in _API:
        module, attribute = _API[name]
        value = getattr(import_module(module), attribute)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'evtorque' has no attribute {name!r}")


def __dir__():
    return __all__
