"""Identification jobs on dataset files: train, evaluate, export (what the CLI calls).

The numerics are in :mod:`ident`; this module reads the Parquet datasets, writes model
directories, ``metrics.json`` and figures, and turns bad input into one-line
:class:`~pipeline.errors.InputError` messages that name the file and the field. Outputs are
written under a temporary name and renamed, so nothing half-written is left behind.
"""

from __future__ import annotations

import dataclasses
import inspect
import os
import json
import re
import time
from pathlib import Path
from typing import Sequence

import numpy as np

import evtorque.ident.plots as plots
from evtorque.ident.data import DEFAULT_INPUTS, DEFAULT_OUTPUT, IdentData
from evtorque.ident.derived import (FRICTION, FULL_PEDAL, OMEGA, SOURCES, SPEED, TYRE_LIMIT, FullPedalMoment,
                                    TorqueEnvelope, TyreLimit)
from evtorque.ident.errors import IdentError
from evtorque.ident.export import export_c, export_json
from evtorque.ident.fmu import export_fmu
from evtorque.ident.metrics import evaluate_model
from evtorque.ident.models import MIN_ROWS_PER_PARAM, ArxModel, NarxModel
from evtorque.ident.persist import MODEL_FILE, load_model, save_model
from evtorque.ident.threads import blas_threads
from evtorque.pipeline.dataset.io import SEGMENT_COLUMN, dataset_paths, distinct_names, read_dataset
from evtorque.pipeline.dataset.schema import DATASET_COLUMNS, MOMENT_COLUMNS
from evtorque.pipeline.errors import InputError, read_json_file
from evtorque.pipeline.logs.importer import import_info
from evtorque.pipeline.outputs import check_output_dir, relative_path, slug, staged_output, write_json

MODEL_KEYS = {"arx": "linear", "narx": "narx"}
FORMATS = ("c", "json", "fmu")
# The FMU of the NARX that `evtorque run` writes into the training output (model/narx.fmu);
# train() replaces its output folder as a whole, so an earlier one never sits beside another model.
FMU_FILE = "narx.fmu"
METRICS_CSV = "metrics.csv"  # beside metrics.json: one row per model and dataset
# Defaults of the torque model, chosen on a 5,000 s synthetic lap (city, rural, highway to top
# speed, hills) and the Artemis-style cycles made with vehicle.simulate_drive (bench/train.py):
# - orders: the pedal map acts through gradient limits, two anti-jerk lags and the motor lag
#   (about 0.15 s in all), so three pedal samples, the current motor speed and two speed
#   samples; two past outputs;
# - 15 sigmoid units instead of the paper's 10: with 10 the validation free-run fit stayed at
#   97.8-98.4 %, with 15 it reaches 98.9-99.4 % (what remains is at low speed, where creep
#   torque and the gear-lash rate limit sit in a narrow band of motor speed);
# - restarts of the one-step stage (3 then; 5 now, see below): single starts ended between 98.3 and 99.2 % on the
#   validation cycle depending on the seed, the best of three in 98.9-99.4 % (seeds 0-3);
# - 2 interleaved batches in the one-step stage halve its time at the same loss.
# On the real SUMO lap (rwd_loop, seed 0; validation artemis-motorway130 and -urban) three pedal
# samples were too short a memory: the VCU's tip-in/tip-out gradient limits stretch a pedal step
# over up to ~0.8 s, and the free-run fit stayed at 98.1 % (train) / 96.6 % (motorway). Eight
# pedal samples and three of each speed reach 99.4 % / 98.8 % with max |error| 2.1 Nm
# (nb=(8,3,3)); 30 units with the short memory reached 99.7 / 98.9 % but trained in 230 s.
# With the human ego (issue 13) the lap holds fewer full-pedal launches, and 3 restarts with
# seed 0 all ended at 97.3-97.4 % selection fit: the chosen one oscillated in the free run of
# one kick-down launch (lap 97.5 %, 66 Nm maximum error; seeds 1 and 2 reached 99.4 %). Five
# restarts (the first three are the same draws) reach lap 99.43 %, urban / rural / motorway130
# 99.51 / 99.36 / 99.22 %, at most 2.1 Nm, for about 40 s more.
# Two torch threads (the machine's two cores; same results) keep training near 2-3 minutes.
# Every key can be overridden through train(**options).
# The default inputs of train: the paper's three measured ones and the derived full-pedal moment
# (ident.derived: min(envelope(omega), limiter cap(v)) from the car's data sheet), which the model
# computes itself. Measured on rwd_loop seed 0, lap + 3 filled rounds (bench/run.py), the same
# options otherwise: without it lap 98.94 %, stretches 98.81 % / 15.7 Nm, motorway150 97.72 % /
# 6.1 Nm, the filled lap of seed 1 98.93 % / 10.1 Nm (the largest errors at the limiter's cut and
# the corner of peak moment and power); with it 99.55 %, 99.16 % / 13.8 Nm, 98.53 % / 4.2 Nm,
# 99.61 % / 3.4 Nm, validation cycles 99.4-99.6 % (<= 1.6 Nm) against 98.7-99.0 % (<= 3.7 Nm).
DEFAULT_TRAIN_INPUTS = (*DEFAULT_INPUTS, FULL_PEDAL)
DEFAULT_OPTIONS = {
    "na": 2,
    "nb": (8, 3, 3, 3),  # for the default inputs; see _default_nb for others
    "nk": 0,
    "units": 15,
    "seed": 0,
    "restarts": 5,
    "screen_iters": 25,  # every start gets 25 one-step iterations, the best one all 200
    "one_step_iters": 200,
    "batches": 2,
    "horizons": (20, 100),
    "free_run_iters": (60, 120),
    "n_threads": 2,
    # cost caps for larger data (a lap and its gap-filled stretches, several laps): the one-step
    # iterations use batches of at most 20,000 rows and the free-run stages windows of at most
    # 40,000 samples (half where the free run is worst at the last check, half evenly spread over
    # the rest; ident.training._pick_windows), so the training costs less than one lap's did.
    # Measured on the main job's data (lap + 3 filled rounds, 113k rows), screening 25 instead
    # of 50 and these caps instead of 30,000 / 60,000 rows: 58 % of the Jacobian rows, the same
    # start chosen, the same selection fit (99.47 %); training 99.34 % (11.2 Nm) instead of
    # 99.26 % (13.8 Nm), validation 99.40-99.58 % (1.9 Nm) instead of 99.41-99.63 % (1.6 Nm),
    # motorway150 98.68 % / 3.2 Nm instead of 98.53 % / 4.2 Nm, the filled lap of seed 1
    # 99.59 % / 3.2 Nm instead of 99.61 % / 3.4 Nm. The windows where the model is worst (issue
    # 18) then took the training to 99.62 % (2.3 Nm; the limiter run of 11.2 Nm had been left
    # out of the even spread), validation 99.31-99.59 % (1.6 Nm), motorway150 99.31 % / 1.1 Nm.
    "batch_rows": 20_000,
    "window_samples": 40_000,
    # the output held within the car's torque envelope where the data's car is known
    # (NarxModel.hold_envelope; the envelope figures still report where the network leaves it)
    "hold_envelope": True,
}
# the keyword options of NarxModel, read from its signature (one list, not retyped here); the
# derived inputs and the output limit come from the inputs and the data's car, not from options
# (and the reduction that turns the speed into the motor speed comes from the car, by omega_from_speed)
_NARX_OPTIONS = frozenset(inspect.signature(NarxModel).parameters) - {"derived", "output_limit",
                                                                      "omega_from_speed_radps_per_mps"}
# the motor-speed input as the vehicle speed through the car's reduction: true, false, or None (the
# default: true where a training dataset's motor speed is itself derived from its speed, a log
# without a motor-speed channel, so that every dataset is read as that log was measured)
OMEGA_FROM_SPEED = "omega_from_speed"
TRAIN_OPTIONS = _NARX_OPTIONS | {"inputs", "output", "figures", "tyre_limit", OMEGA_FROM_SPEED}  # train's keywords (batch files too)


# ----------------------------------------------------------------------------- datasets
class _Dataset:
    """One dataset file: its identification data (one experiment, or one per segment: stretches
    cut from laps) and its provenance.

    ``label`` is the name it is reported under (``<source>/seed=<n>``, told apart from the other
    datasets of the job: `pipeline.dataset.io.distinct_names`).
    """

    def __init__(self, parts: list[IdentData], path: Path, content_hash, meta: dict, name: str,
                 segments: list | None = None):
        self.parts = parts
        self.segments = segments  # the segment column's value of each part (None: one experiment)
        self.path = path
        self.content_hash = content_hash
        self.meta = meta
        self.name = name
        self.label = name

    @property
    def data(self) -> IdentData:
        """The experiment of a file that holds one (figures are drawn of those only)."""
        return self.parts[0]

    def provenance(self, role: str, root: Path) -> dict:
        """What the outputs record of it; the path relative to the output folder `root`."""
        out = {
            "name": self.label,
            "role": role,
            "source": self.meta.get("source"),
            "seed": _int_or_none(self.meta.get("seed")),
            "path": relative_path(self.path, root),
            "content_hash": self.content_hash,
            "samples": sum(p.n_samples for p in self.parts),
        }
        if len(self.parts) > 1:
            out["segments"] = len(self.parts)
        return out


def _int_or_none(text):
    try:
        return int(text)
    except (TypeError, ValueError):
        return None


def read_ident_dataset(path, inputs: Sequence[str] = DEFAULT_INPUTS,
                       output: str = DEFAULT_OUTPUT) -> _Dataset:
    """Read one dataset file (`pipeline.dataset.io.read_dataset`) into :class:`ident.IdentData`.

    The name is the file's ``source`` metadata (else the name of its folder, else the file
    stem), the sample time comes from ``t_s`` (else the ``sample_time_s`` metadata, else 0.1 s).
    A file with a ``segment`` column holds one experiment per segment (stretches cut from laps);
    they are never joined.

    Raises
    ------
    InputError
        Missing or unreadable file, missing column, NaN values or an uneven time grid.
    """
    columns = list(dict.fromkeys([*inputs, output]))
    probe = read_dataset(path, columns, optional=["t_s", SEGMENT_COLUMN], numeric=columns)
    frame = probe.frame
    sample_time_s = probe.sample_time_s()
    if SEGMENT_COLUMN in frame:
        seg = frame[SEGMENT_COLUMN].to_numpy()
        cuts = np.flatnonzero(np.diff(seg) != 0) + 1
        pieces = [(f"{probe.name}[{seg[a]}]", a, b) for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(seg)])]
        segments = [seg[a].item() for _, a, _ in pieces]
    else:
        pieces, segments = [(probe.name, 0, len(frame))], None
    u_all = frame[list(inputs)].to_numpy(dtype=np.float64)
    y_all = frame[output].to_numpy(dtype=np.float64)
    parts = []
    for name, a, b in pieces:
        try:
            parts.append(IdentData(u_all[a:b], y_all[a:b], name, input_names=tuple(inputs), output_name=output,
                                   sample_time_s=round(sample_time_s, 9),
                                   group=str(probe.path) if len(pieces) > 1 else None))
        except IdentError as exc:
            raise InputError(f"{probe.path}: {exc}") from None
    return _Dataset(parts, probe.path, probe.content_hash, probe.meta, probe.name, segments)


def _check_lengths(sets: list[_Dataset], window: int, output: str) -> None:
    """Every experiment of `sets` holds the model's regressor window and two samples more (a fit
    and the metrics compare at least two), else InputError naming the file (and segment)."""
    least = window + 2
    for d in sets:
        for k, part in enumerate(d.parts):
            if part.n_samples < least:
                where = f" (segment {d.segments[k]})" if d.segments is not None else ""
                raise InputError(f"{d.path}{where}: {part.n_samples} rows; expected at least {least} (the model's "
                                 f"regressor window of {_samples(window)}, and 2 to compare its output with the "
                                 f"measured {output})")


def _check_training_rows(train_sets: list[_Dataset], orders, n_params: int, output: str) -> None:
    """The training data hold `MIN_ROWS_PER_PARAM` rows per fitted parameter after the regressor
    windows (ident.models); else InputError naming the file(s) and the rows training needs."""
    window = orders.window
    rows = sum(p.n_samples - window for d in train_sets for p in d.parts)
    need = MIN_ROWS_PER_PARAM * n_params
    if rows >= need:
        return
    why = (f"{MIN_ROWS_PER_PARAM} rows per fitted parameter ({n_params} in the NARX, {orders.describe()}) after "
           f"the regressor window of {_samples(window)} of each experiment; longer or more datasets, or a "
           "smaller model")
    if len(train_sets) == 1 and len(train_sets[0].parts) == 1:
        d = train_sets[0]
        raise InputError(f"{d.path}: {d.parts[0].n_samples} rows; expected at least {need + window:,} rows to "
                         f"train this model ({why})")
    names = ", ".join(str(d.path) for d in train_sets[:3]) + (f" and {len(train_sets) - 3} more"
                                                             if len(train_sets) > 3 else "")
    raise InputError(f"{names}: {rows} training rows in all; expected at least {need:,} ({why})")


def _samples(n: int) -> str:
    return f"{n} sample" + ("" if n == 1 else "s")


def _label(datasets: list[_Dataset], reserved=()) -> None:
    """Give every dataset the name it is reported under (distinct among them, none in `reserved`)."""
    for d, name in zip(datasets, distinct_names(datasets, reserved)):
        d.label = name


def _paths(paths, what: str) -> list[Path]:
    """Files, folders and globs (`pipeline.dataset.io.dataset_paths`); none is an empty list."""
    return dataset_paths(paths, what=what) if paths else []


# ----------------------------------------------------------------------------- outputs
def _figures(model_key: str, model, name: str, ds: _Dataset, sim: np.ndarray,
             fig_dir: Path) -> list[str]:
    """Figures 9/10 (fit), 11 (error over operating points), 12 (scatter) of one dataset."""
    if not np.all(np.isfinite(sim)):  # a diverged free run: its metrics say so, no figure
        return []
    d, w, stem = ds.data, model.window_, slug(name)
    label = f"{model_key.upper() if model_key == 'narx' else 'linear ARX'}, {name}:"
    made = [plots.plot_fit(d.t_s, d.y, sim, fig_dir / f"fit_{stem}_{model_key}.png",
                           title=label)]
    if model_key == "narx":
        made.append(plots.plot_scatter(d.y[w:], sim[w:],
                                       fig_dir / f"scatter_{stem}_{model_key}.png", title=label))
        cols = d.input_names
        if "pedal_pct" in cols and "omega_radps" in cols:
            made.append(plots.plot_error_map(
                d.u[w:, cols.index("pedal_pct")], d.u[w:, cols.index("omega_radps")],
                sim[w:] - d.y[w:], fig_dir / f"error_map_{stem}_{model_key}.png", title=label))
    return [str(Path("figures") / p.name) for p in made]


def _error_map_of_parts(model, name: str, parts: list[IdentData], sims: list[np.ndarray], fig_dir: Path) -> list[str]:
    """Figure 11 (error over S_D and ω) of a group with segmented data: all parts pooled."""
    cols = parts[0].input_names
    if "pedal_pct" not in cols or "omega_radps" not in cols or not all(np.isfinite(s).all() for s in sims):
        return []
    w = model.window_
    pedal = np.concatenate([p.u[w:, cols.index("pedal_pct")] for p in parts])
    omega = np.concatenate([p.u[w:, cols.index("omega_radps")] for p in parts])
    err = np.concatenate([s[w:] - p.y[w:] for p, s in zip(parts, sims)])
    path = plots.plot_error_map(pedal, omega, err, fig_dir / f"error_map_{slug(name)}_narx.png",
                                title=f"NARX, {name}:")
    return [str(Path("figures") / path.name)]


def _metrics_for(models: dict, sets: dict[str, list[_Dataset]], fig_dir: Path | None):
    """Per model key, per dataset key: the metrics block; figures if fig_dir is given."""
    out, figures = {}, []
    for key, model in models.items():
        out[key] = {}
        for name, group in sets.items():
            block, sims = evaluate_model(model, [p for g in group for p in g.parts])
            out[key][name] = block
            if fig_dir is not None and key == "narx" and any(len(g.parts) > 1 for g in group) \
                    and not name.startswith("train:"):
                figures += _error_map_of_parts(model, name, [p for g in group for p in g.parts], sims, fig_dir)
            if fig_dir is not None and not name.startswith("train:"):  # "train" has them
                whole = [(g, sim) for g, sim in zip(group, sims) if len(g.parts) == 1] \
                    if all(len(g.parts) == 1 for g in group) else []
                for i, (g, sim) in enumerate(whole):
                    fig_name = name if len(group) == 1 else f"{name}_{i + 1}_{g.name}"
                    figures += _figures(key, model, fig_name, g, sim, fig_dir)
    return out, figures


# ----------------------------------------------------------------------------- jobs
@dataclasses.dataclass(frozen=True)
class TrainOptions:
    """train's options, checked (`check_train_options`)."""

    inputs: tuple  # the model's inputs, a derived one last
    measured: tuple  # the inputs read from the datasets
    output: str
    figures: bool
    tyre_limit: bool
    omega_from_speed: bool | None  # the motor-speed input as the vehicle speed through the reduction (None: auto)
    narx_given: dict  # the NarxModel keywords given
    narx: dict  # the NarxModel keywords: the defaults and the given ones


def check_train_options(options: dict) -> TrainOptions:
    """train's keyword options (those of a batch file's train job too) checked before there is
    data: names, types and ranges, the model's hyperparameters and orders for its inputs.

    Raises
    ------
    InputError
        One line naming the first option that is not what train takes.
    """
    opts = dict(options)
    inputs, output = check_channels(opts.pop("inputs", DEFAULT_TRAIN_INPUTS), opts.pop("output", DEFAULT_OUTPUT))
    measured = tuple(n for n in inputs if n != FULL_PEDAL)
    make_figures = opts.pop("figures", True)
    tyre_limit = opts.pop("tyre_limit", True)
    omega_from_speed = opts.pop(OMEGA_FROM_SPEED, None)
    for name, value in (("figures", make_figures), ("tyre_limit", tyre_limit), (OMEGA_FROM_SPEED, omega_from_speed)):
        if not isinstance(value, bool) and not (name == OMEGA_FROM_SPEED and value is None):
            raise InputError(f"option {name}: got {value!r}; expected true or false")
    if omega_from_speed and not set(SOURCES) <= set(measured):
        raise InputError(f"option {OMEGA_FROM_SPEED}: inputs {list(inputs)}; expected {' and '.join(SOURCES)} among "
                         "them (the motor speed is taken as the vehicle speed through the car's reduction)")
    unknown = sorted(set(opts) - _NARX_OPTIONS)
    if unknown:
        raise InputError(f"option {unknown[0]!r}: unknown; expected one of {sorted(TRAIN_OPTIONS)}")
    defaults = dict(DEFAULT_OPTIONS, nb=_default_nb(inputs))
    if "horizons" in opts and "free_run_iters" not in opts:
        del defaults["free_run_iters"]  # one per default horizon: the class default instead
    narx_opts = {**defaults, **opts}
    try:
        NarxModel(**narx_opts).check_params(len(inputs))
    except IdentError as exc:
        raise InputError(f"option {exc}") from None
    return TrainOptions(inputs, measured, output, make_figures, tyre_limit, omega_from_speed, opts, narx_opts)


def train(train_paths, val_paths, out_dir, *, test_paths=(), overwrite: bool = False, **options) -> dict:
    """Train the linear ARX and the NARX model on dataset files; write models and metrics.

    Parameters
    ----------
    train_paths : path or sequence of paths
        Training datasets (Parquet files, folders of them such as a batch's ``datasets/``, or
        globs: `pipeline.dataset.io.dataset_paths`); several are used together, never joined.
    val_paths : path or sequence of paths
        Validation datasets: the choice among restarts, early stopping and validation metrics
        (may be empty).
    out_dir : path
        Output directory: ``linear/`` and ``narx/`` model directories, ``metrics.json``,
        ``metrics.csv``, ``figures/``. Dataset paths in them are relative to it. New, empty or an
        earlier training output (replaced as a whole); any other folder only with `overwrite`.
    test_paths : path or sequence of paths
        Held-out datasets: reported like the validation ones, never used to choose weights
        (a case outside the training data's coverage belongs here, not among the validation
        sets: choosing weights by how they extrapolate picks the wrong ones).
    **options
        ``inputs`` (column names, default pedal_pct, omega_radps, vx_mps; columns after these,
        such as road_friction, get one lag each by default), ``output``
        (default torque_nm), ``figures`` (bool, default True), and the
        :class:`ident.NarxModel` hyperparameters (defaults in ``DEFAULT_OPTIONS``, else the
        class defaults); the linear model uses the same orders. The training logs its
        validation checks (`ident.training`).

    Returns
    -------
    dict
        The content of ``metrics.json``.

    Raises
    ------
    InputError
        Missing/bad dataset files or columns, NaN values, bad options.
    """
    opts = dict(options)
    inputs_given = "inputs" in opts
    o = check_train_options(opts)
    inputs, measured, output, make_figures, tyre_limit = o.inputs, o.measured, o.output, o.figures, o.tyre_limit
    opts, narx_opts = o.narx_given, o.narx
    train_paths = _paths(train_paths, "training datasets")
    val_paths, test_paths = _paths(val_paths, "validation datasets"), _paths(test_paths, "test datasets")
    if not train_paths:
        raise InputError("train_paths: no dataset given; expected at least one Parquet file")
    out_dir = Path(out_dir)
    all_paths = train_paths + val_paths + test_paths
    check_output_dir(out_dir, "train", overwrite=overwrite, inputs=all_paths)
    train_sets = [read_ident_dataset(p, measured, output) for p in train_paths]
    val_sets = [read_ident_dataset(p, measured, output) for p in val_paths]
    test_sets = [read_ident_dataset(p, measured, output) for p in test_paths]
    rolling = _omega_from_speed(o, train_sets)
    derived, inputs_note = None, None
    if FULL_PEDAL in inputs:
        try:
            derived = {FULL_PEDAL: _full_pedal_moment(train_sets, measured).as_dict()}
        except InputError as exc:
            if inputs_given:
                raise
            # the default inputs on data of no known car (logger files): the paper's three, said so
            inputs, inputs_note = tuple(DEFAULT_INPUTS), f"{FULL_PEDAL} left out: {exc}"
            if "nb" not in opts:
                narx_opts["nb"] = _default_nb(inputs)
    output_limit = None
    if tyre_limit and FRICTION in measured and SPEED not in measured:
        inputs_note = "; ".join(n for n in (inputs_note, f"{TYRE_LIMIT} left out: it needs the input {SPEED}") if n)
    elif tyre_limit and FRICTION in measured:
        # a model of slippery roads: its output held at the tyres' limit (ident.derived.TyreLimit)
        try:
            output_limit = {TYRE_LIMIT: _tyre_limit(train_sets).as_dict()}
            if "nb" not in opts:  # the friction feeds the limit, not the network (see _default_nb)
                narx_opts["nb"] = tuple(0 if n == FRICTION else b for n, b in zip(inputs, narx_opts["nb"]))
        except InputError as exc:
            inputs_note = "; ".join(n for n in (inputs_note, f"{TYRE_LIMIT} left out: {exc}") if n)
    _label(train_sets, reserved=("train",))  # reported as train:<label>
    _label(val_sets + test_sets, reserved=("train",))
    k_roll = None if rolling is None else rolling["radps_per_mps"]
    arx = ArxModel(na=narx_opts["na"], nb=narx_opts["nb"], nk=narx_opts["nk"], derived=derived,
                   omega_from_speed_radps_per_mps=k_roll)
    narx = NarxModel(**narx_opts, derived=derived, output_limit=output_limit, omega_from_speed_radps_per_mps=k_roll)
    envelope, envelope_note = _torque_envelope(train_sets)
    arx.envelope_ = narx.envelope_ = envelope  # the free runs are checked against it (metrics)
    try:
        orders, n_params = narx.size_for(len(inputs))
    except IdentError as exc:
        raise InputError(str(exc)) from None
    _check_training_rows(train_sets, orders, n_params, output)  # the NARX needs more than the ARX
    _check_lengths(train_sets + val_sets + test_sets, orders.window, output)

    # numpy's BLAS on the training's threads: the same bits on every machine and executor
    with blas_threads(int(narx_opts["n_threads"])):
        t0 = time.perf_counter()
        try:
            arx.fit([p for d in train_sets for p in d.parts])
            narx.fit([p for d in train_sets for p in d.parts], [p for d in val_sets for p in d.parts] or None)
        except IdentError as exc:
            raise InputError(str(exc)) from None
        train_wall_s = time.perf_counter() - t0

        groups: dict[str, list[_Dataset]] = {"train": train_sets}
        roles = {"train": "train"}
        if len(train_sets) > 1:
            for d in train_sets:
                groups[f"train:{d.label}"], roles[f"train:{d.label}"] = [d], "train"
        for role, sets in (("validation", val_sets), ("test", test_sets)):
            for d in sets:
                groups[d.label], roles[d.label] = [d], role

        provenance = {
            "datasets": [d.provenance("train", out_dir) for d in train_sets]
            + [d.provenance("validation", out_dir) for d in val_sets]
            + [d.provenance("test", out_dir) for d in test_sets],
            "options": {"inputs": list(inputs), "output": output, **narx_opts, "derived": derived,
                        "output_limit": output_limit, OMEGA_FROM_SPEED: rolling},
        }
        with staged_output(out_dir, "train", overwrite=overwrite, inputs=all_paths) as tmp:
            fig_dir = tmp / "figures" if make_figures else None
            models = {"linear": arx, "narx": narx}
            metrics, figures = _metrics_for(models, groups, fig_dir)
            for key, model in models.items():
                save_model(model, tmp / key, provenance)
            doc = {
                **metrics,
                "train_wall_s": train_wall_s,
                "structure": {key: m.structure() for key, m in models.items()},
                "datasets": provenance["datasets"],
                "best_check": narx.history_.get("best"),
                "inputs_note": inputs_note,
                "torque_envelope": None if envelope is None else envelope.as_dict(),
                "torque_envelope_note": envelope_note,
                OMEGA_FROM_SPEED: rolling,
                "figures": figures,
            }
            write_json(tmp / "metrics.json", _clean(doc))
            (tmp / METRICS_CSV).write_text(metrics_table(metrics, groups, roles, out_dir))
    return _clean(doc)


def check_channels(inputs, output, where: str = "option") -> tuple[tuple[str, ...], str]:
    """The model's input columns and output column, checked: names, each input once, the output
    and the columns that carry the moment in another form (`pipeline.dataset.schema.MOMENT_COLUMNS`)
    not among the inputs, the derived input last and with its sources. `where` starts the message
    (train's options, a batch file's entry). Returns (inputs, output)."""
    if not isinstance(output, str) or not output.strip():
        raise InputError(f"{where} output: got {output!r}; expected a column name")
    if isinstance(inputs, str) or not isinstance(inputs, (list, tuple)) or not inputs \
            or not all(isinstance(n, str) and n.strip() for n in inputs):
        raise InputError(f"{where} inputs: got {inputs!r}; expected a list of column names")
    inputs = tuple(inputs)
    twice = next((n for n in inputs if inputs.count(n) > 1), None)
    if twice is not None:
        raise InputError(f"{where} inputs: {list(inputs)} names {twice} twice; expected each column once")
    if output in inputs:
        raise InputError(f"{where} inputs: {output} is the model's output; expected the columns it is "
                         f"predicted from (default {' '.join(DEFAULT_TRAIN_INPUTS)})")
    if output in MOMENT_COLUMNS:
        leak = next((n for n in inputs if n in MOMENT_COLUMNS), None)
        if leak is not None:
            raise InputError(f"{where} inputs: {leak} is {MOMENT_COLUMNS[leak]}: it hands the model its output "
                             f"{output}; expected columns it is predicted from (default "
                             f"{' '.join(DEFAULT_TRAIN_INPUTS)})")
    if FULL_PEDAL in inputs:
        if inputs.index(FULL_PEDAL) != len(inputs) - 1:
            raise InputError(f"{where} inputs: {list(inputs)}; expected the derived input {FULL_PEDAL} "
                             "after the measured columns")
        if not set(SOURCES) <= set(inputs):
            raise InputError(f"{where} inputs: {list(inputs)}; the derived input {FULL_PEDAL} is computed "
                             f"from {' and '.join(SOURCES)}: expected them among the inputs")
    return inputs, output


def _default_nb(inputs: tuple) -> tuple | int:
    """Input orders for these inputs: (8, 3, 3) for pedal, motor speed and vehicle speed (the
    VCU's gradient limits stretch a pedal step over up to 0.8 s), 3 for the derived full-pedal
    moment (it moves with the speeds), 1 for other columns after them (road_friction: a step
    signal, its present value; 0 when the tyres' limit reads it: measured on rwd_loop dry + snow,
    tested on a wet and an icy lap, the network given the friction as well used it as a switch
    between the two laps' regimes, 85.6 / 82.5 % against 95.8 / 97.5 % without); 2 for every
    input of other input lists."""
    if inputs[:len(DEFAULT_INPUTS)] != tuple(DEFAULT_INPUTS):
        return 2
    return (8, 3, 3) + tuple(3 if n == FULL_PEDAL else 1 for n in inputs[len(DEFAULT_INPUTS):])


def _one_car(train_sets: list[_Dataset], build, needs: str, describe):
    """``build(vehicle parameters)`` of the training datasets' car (the dataset metadata's
    ``vehicle``), one car for all of them; ``needs`` says what for, ``describe`` shows a value."""
    found: dict = {}
    for d in train_sets:
        try:
            found.setdefault(build(json.loads(d.meta["vehicle"])), []).append(d.path)
        except (KeyError, TypeError, ValueError, RecursionError) as exc:
            detail = "missing" if isinstance(exc, KeyError) else (
                "nested too deeply" if isinstance(exc, RecursionError) else f"unusable ({exc})")
            raise InputError(f"{d.path}: metadata vehicle: {detail}; expected the vehicle parameters evtorque "
                             f"writes {needs}") from None
    if len(found) > 1:
        (a, pa), (b, pb) = list(found.items())[:2]
        raise InputError(f"{pb[0]}: its car's {describe(b)} differs from {pa[0]}'s {describe(a)}; expected one "
                         "car in the training data")
    return next(iter(found))


def _reduction_radps_per_mps(vehicle: dict) -> float:
    """Motor speed per vehicle speed of a rolling wheel, rad/s per m/s (gear ratio over the wheel's
    rolling radius) of a dataset's car (the metadata's dict of its fields)."""
    from evtorque.vehicle import vehicle_params_from_dict

    p = vehicle_params_from_dict(dict(vehicle), "dataset metadata vehicle")
    return p.gear_ratio / p.wheel_radius_m


def _omega_from_speed(o: TrainOptions, train_sets: list[_Dataset]) -> dict | None:
    """The models' reduction for reading the motor speed as the vehicle speed (``radps_per_mps``,
    with ``why``), or None.

    A simulated car's motor speed carries its tyres' slip, and the slip carries the moment: a
    network given motor and vehicle speed reads the torque off their ratio (fitted to the i3's
    simulated laps, 29.8 % on its measured trips, whose motor speed the import derives from the
    speed). A log without a motor-speed channel has none (`pipeline.logs.importer`); so by
    default (``omega_from_speed`` None) a training that has such a log reads every dataset so."""
    # a log without a motor-speed channel: its import derived the motor speed from the speed
    logs = [d.name for d in train_sets if OMEGA in (import_info(d.meta).get("derived") or {})]
    if o.omega_from_speed is False or (o.omega_from_speed is None and not (logs and set(SOURCES) <= set(o.measured))):
        return None
    if o.omega_from_speed:
        why = f"{OMEGA_FROM_SPEED} given"
    else:
        why = (f"{len(logs)} of {len(train_sets)} training datasets derive their motor speed from their speed "
               f"(a log without a motor-speed channel: {logs[0]}{', ...' if len(logs) > 1 else ''}); every dataset "
               f"is read so ({OMEGA_FROM_SPEED} false: as they are)")
    k = _one_car(train_sets, _reduction_radps_per_mps,
                 f"({OMEGA_FROM_SPEED} takes the motor speed as the vehicle speed through the car's gear and wheel"
                 + ("" if o.omega_from_speed else f"; {why}") + ")", lambda k: f"reduction {k:g} rad/m")
    return {"radps_per_mps": k, "why": why}


def _full_pedal_moment(train_sets: list[_Dataset], inputs: tuple) -> FullPedalMoment:
    """The constants of the derived full-pedal moment from the training datasets' car; refused if
    it never varies over the training data (a short slow lap: it could not be identified, only
    extrapolated)."""
    spec = _one_car(train_sets, FullPedalMoment.from_vehicle,
                    f"(the derived input {FULL_PEDAL} needs the motor's peak moment and power and the top-speed "
                    f"limiter), or inputs without it: {' '.join(DEFAULT_INPUTS)}",
                    lambda m: f"full-pedal moment {m.as_dict()}")
    i_w, i_v = (inputs.index(c) for c in SOURCES)
    values = np.concatenate([spec.values(p.u[:, i_w], p.u[:, i_v]) for d in train_sets for p in d.parts])
    if np.ptp(values) <= 1e-9 * max(1.0, abs(values[0])):
        raise InputError(f"{FULL_PEDAL}: constant ({values[0]:g} Nm) over the training data (they never reach "
                         "the motor's power limit or the top-speed limiter); expected a channel that varies")
    return spec


def _torque_envelope(train_sets: list[_Dataset]) -> tuple[TorqueEnvelope | None, str | None]:
    """The training datasets' car's torque envelope, or None and why (data of no known car, or of
    several)."""
    try:
        return _one_car(train_sets, TorqueEnvelope.from_vehicle, "(the torque envelope the free runs are checked "
                        "against needs the motor's peak moment and power)", lambda e: f"envelope {e.as_dict()}"), None
    except InputError as exc:
        return None, f"no torque envelope to check the free runs against: {exc}"


def _tyre_limit(train_sets: list[_Dataset]) -> TyreLimit:
    """The constants of the tyres' limit from the training datasets' car."""
    return _one_car(train_sets, TyreLimit.from_vehicle,
                    f"(the output limit {TYRE_LIMIT} needs the car's mass, axle loads, wheel and gear)",
                    lambda t: f"tyre limit {t.as_dict()}")


_CSV_METRICS = ("fit_sim_pct", "fit_1step_pct", "rmse_nm", "max_abs_err_nm", "pearson_r", "samples")
# after content_hash and path (the columns before them stay where they were)
_CSV_ENVELOPE = ("envelope_exceeded", "envelope_excess_max_nm", "samples_outside_envelope")
# after them: where the inputs leave the training data's range (`ident.metrics.training_range_figures`;
# the channels that do, separated by ';')
_CSV_BEYOND = ("samples_beyond_training", "beyond_training_channels")


def metrics_table(metrics: dict, groups: dict[str, list[_Dataset]], roles: dict[str, str], root: Path) -> str:
    """``metrics.csv``: one row per model and dataset key of metrics.json, with the dataset's role,
    source, seed, content hash and path relative to `root` (empty for the pooled ``train`` row of
    several datasets), then the torque envelope's figures (`ident.metrics.envelope_figures`) and
    where the inputs leave the training data's range (`ident.metrics.training_range_figures`)."""
    import csv
    import io

    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(["model", "dataset", "role", "source", "seed", *_CSV_METRICS, "content_hash", "path",
                     *_CSV_ENVELOPE, *_CSV_BEYOND])
    for model, blocks in metrics.items():
        for key, block in blocks.items():
            group = groups[key]
            one = group[0] if len(group) == 1 else None
            info = one.provenance(roles[key], root) if one else {}
            values = [_csv_value(block.get(m)) for m in _CSV_METRICS]
            writer.writerow([model, key, roles[key], info.get("source") or "", _csv_value(info.get("seed")),
                             *values, info.get("content_hash") or "", info.get("path") or "",
                             *(_csv_value(block.get(m)) for m in _CSV_ENVELOPE),
                             _csv_value(block.get("samples_beyond_training")),
                             ";".join(block.get("beyond_training") or {})])
    return text.getvalue()


def _csv_value(value) -> str:
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return ""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    return repr(float(value)) if isinstance(value, (float, np.floating)) else str(value)


def _clean(obj):
    """JSON-safe copy: numpy scalars to Python, non-finite floats to None."""
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    return obj


def _load_models(model_dir) -> dict:
    """{'linear': ..., 'narx': ...} from a training output or a single model directory.

    Every ``linear/`` and ``narx/`` entry there is read, whatever it is: one that is not a model
    (a symlink loop, a folder without model.json) is refused, not skipped (evaluate would report the
    other model alone)."""
    if isinstance(model_dir, str) and not model_dir.strip():
        raise InputError(f"model: {model_dir!r} is empty; expected a model directory written by evtorque train "
                         "(an empty path would be the current folder)")
    model_dir = Path(model_dir)
    if not model_dir.is_dir():
        raise InputError(f"{model_dir}: no such directory; expected a model directory written "
                         "by evtorque train")
    if (model_dir / MODEL_FILE).is_file():
        dirs = [model_dir]
    else:
        dirs = [model_dir / k for k in ("linear", "narx") if os.path.lexists(model_dir / k)]
    if not dirs:
        raise InputError(f"{model_dir}: no {MODEL_FILE} (nor linear/ or narx/ with one); expected "
                         "a model directory written by evtorque train")
    models = {}
    for d in dirs:
        try:
            model = load_model(d)
        except IdentError as exc:
            raise InputError(str(exc)) from None
        rolling = (model.provenance_.get("options") or {}).get(OMEGA_FROM_SPEED)
        if rolling and model.omega_from_speed_radps_per_mps is None:
            # trained before the models read the motor speed so themselves (train rewrote the data then)
            model.omega_from_speed_radps_per_mps = float(rolling["radps_per_mps"])
        models[MODEL_KEYS[model.kind]] = model
    return models


def evaluate(model_dir, data_paths, out_dir, *, figures: bool = True, overwrite: bool = False) -> dict:
    """Run saved models on dataset files; write ``metrics.json`` and figures to ``out_dir``.

    Parameters
    ----------
    model_dir : path
        A training output directory (with ``linear/`` and ``narx/``) or one model directory.
    data_paths : path or sequence of paths
        Datasets to evaluate on, each reported under its name.
    out_dir : path
        Output directory.

    Returns
    -------
    dict
        The content of ``metrics.json``: per model (``linear``, ``narx``) and dataset name the
        spec's metrics, the structure, the datasets (paths relative to `out_dir`) and the
        evaluation's wall time; ``metrics.csv`` beside it has one row per model and dataset.
    """
    models = _load_models(model_dir)
    if Path(out_dir).resolve() == Path(model_dir).resolve():
        raise InputError(f"{out_dir}: is the model directory; expected another output directory "
                         "(evaluate would replace the training metrics.json)")
    ref = next(iter(models.values()))
    paths = _paths(data_paths, "datasets to evaluate on")
    if not paths:
        raise InputError("data_paths: no dataset given; expected at least one Parquet file")
    check_output_dir(out_dir, "evaluate", overwrite=overwrite, inputs=[*paths, model_dir])
    sets = [read_ident_dataset(p, ref.input_names_, ref.output_name_) for p in paths]
    rolling = ref.provenance_.get("options", {}).get(OMEGA_FROM_SPEED)  # the models read the data so themselves
    _check_lengths(sets, max(m.window_ for m in models.values()), ref.output_name_)
    _label(sets)
    with blas_threads(int(getattr(models.get("narx", ref), "n_threads", 1) or 1)):  # as the training had it
        t0 = time.perf_counter()
        groups = {d.label: [d] for d in sets}
        with staged_output(out_dir, "evaluate", overwrite=overwrite, inputs=[*paths, model_dir]) as tmp:
            try:
                metrics, figs = _metrics_for(models, groups, tmp / "figures" if figures else None)
            except IdentError as exc:
                raise InputError(str(exc)) from None
            doc = {
                **metrics,
                "structure": {k: m.structure() for k, m in models.items()},
                "model_dir": relative_path(model_dir, out_dir),
                "torque_envelope": {k: None if m.envelope_ is None else m.envelope_.as_dict()
                                    for k, m in models.items()},
                "datasets": [d.provenance("evaluation", out_dir) for d in sets],
                OMEGA_FROM_SPEED: rolling or None,
                "figures": figs,
            }
            doc["wall_s"] = time.perf_counter() - t0
            write_json(tmp / "metrics.json", _clean(doc))
            (tmp / METRICS_CSV).write_text(metrics_table(metrics, groups, {k: "evaluation" for k in groups}, out_dir))
    return _clean(doc)


def export(model_dir, fmt: str, out_path, *, model: str = "narx", source_only: bool = False,
           compiler=None, overwrite: bool = False, prefix: str | None = None) -> dict:
    """Export a saved model as C99 source + header (``fmt='c'``), JSON weights (``'json'``) or an
    FMI 2.0 co-simulation FMU (``'fmu'``, see :func:`ident.fmu.export_fmu`).

    Parameters
    ----------
    model_dir : path
        A training output directory or one model directory.
    fmt : {'c', 'json', 'fmu'}
    out_path : path
        The ``.c`` file (the header goes beside it), the JSON file or the ``.fmu`` file (its
        folder must exist). A file there that an earlier export wrote is replaced; any other
        only with `overwrite`.
    model : {'narx', 'linear'}
        Which model of a training output directory to export.
    source_only : bool
        fmu: sources only, no binaries (needs no C compiler).
    compiler : str, optional
        fmu: the C compiler command (default ``$CC``, else cc, gcc or clang).
    prefix : str, optional
        c: the C identifier that starts every exported name (``<prefix>_init``, ``<prefix>_step``,
        ``<prefix>_state``, ``<PREFIX>_N_INPUTS``; default ``evt_narx``), so that two models
        link into one program.

    Returns
    -------
    dict with ``format``, ``model``, ``files``; for fmu also ``guid``, ``platforms``,
    ``source_only`` and the other keys of :func:`ident.fmu.export_fmu`.

    Raises
    ------
    InputError
        Unknown format, missing, untrained or corrupted model directory, an output folder that
        does not exist, no or a failing C compiler.
    """
    if fmt not in FORMATS:
        raise InputError(f"format: got {fmt!r}; expected one of {', '.join(map(repr, FORMATS))}")
    if source_only and fmt != "fmu":
        raise InputError(f"source_only: applies to format 'fmu' only; got format {fmt!r}")
    if prefix is not None and fmt != "c":
        raise InputError(f"prefix: applies to format 'c' only; got format {fmt!r}")
    if prefix is not None and not (isinstance(prefix, str) and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", prefix)):
        raise InputError(f"prefix: got {prefix!r}; expected a C identifier (letters, digits, _; not starting "
                         "with a digit)")
    _check_export_target(out_path, fmt, overwrite)
    models = _load_models(model_dir)
    if model not in models:
        if len(models) == 1:
            model = next(iter(models))
        else:
            raise InputError(f"model: got {model!r}; expected one of {sorted(models)}")
    chosen = models[model]
    extra = {}
    try:
        if fmt == "c":
            files = [str(p) for p in export_c(chosen, out_path, **({} if prefix is None else {"prefix": prefix}))]
        elif fmt == "json":
            files = [str(export_json(chosen, out_path))]
        else:
            extra = export_fmu(chosen, out_path, source_only=source_only, compiler=compiler,
                               metrics=_saved_metrics(Path(model_dir), model, chosen),
                               variable_descriptions=_column_meanings())
            files = [extra.pop("path")]
    except IdentError as exc:
        raise InputError(str(exc)) from None
    return {"format": fmt, "model": model, "model_dir": str(model_dir), "files": files,
            "structure": chosen.structure(), **extra}


def _export_files(out_path, fmt: str) -> list[Path]:
    """The files an export to `out_path` writes (the suffix is added as export_c / export_fmu do)."""
    out = Path(out_path)
    if fmt == "c":
        source = out if out.suffix == ".c" else out.with_name(out.name + ".c")
        return [source, source.with_suffix(".h")]
    if fmt == "fmu":
        return [out if out.suffix == ".fmu" else out.with_name(out.name + ".fmu")]
    return [out]


def _written_by_export(path: Path) -> bool:
    """Whether `path` is a file an earlier evtorque export wrote (its own marks)."""
    try:
        if path.suffix == ".fmu":
            import zipfile

            with zipfile.ZipFile(path) as zf:
                text = zf.read("modelDescription.xml").decode("utf-8", "replace")
            return 'generationTool="evtorque' in text
        with open(path, encoding="utf-8") as fh:
            head = fh.read(4096)
        if path.suffix in (".c", ".h"):
            first = head.splitlines()[0] if head else ""
            return "generated by evtorque" in first or "(evtorque export)" in first
        return json.loads(Path(path).read_text()).get("format") == "evtorque-ident-weights"
    except (OSError, ValueError, KeyError, AttributeError, UnicodeDecodeError, RecursionError):
        return False
    except Exception:  # zipfile.BadZipFile and the like: not ours
        return False


def _check_export_target(out_path, fmt: str, overwrite: bool) -> None:
    """The export's files may be written: --out names a file (not a folder) in a writable folder,
    and what is there already came from an earlier export (or `overwrite`)."""
    from evtorque.pipeline.outputs import check_not_builtin, check_writable

    text = os.fspath(out_path) if isinstance(out_path, (str, os.PathLike)) else ""
    if not text.strip():
        raise InputError(f"out: {out_path!r} is empty; expected a file name for the {fmt} export")
    out = Path(text)
    if out.is_dir():
        raise InputError(f"{out}: is a folder; expected a file name for the {fmt} export (e.g. "
                         f"{out / ('narx.fmu' if fmt == 'fmu' else 'narx_torque.' + fmt)})")
    check_not_builtin(out)
    for path in _export_files(out, fmt):
        if path.exists() and (not path.is_file() or not (overwrite or _written_by_export(path))):
            raise InputError(f"{path}: exists and was not written by evtorque export; expected a new file "
                             "name or an earlier export (--overwrite replaces it)")
    check_writable(out.parent)


def _saved_metrics(model_dir: Path, model_key: str, model) -> dict | None:
    """The metrics of one model from its training's metrics.json (in the training output, or
    beside a single model directory); None if there is none or it is another training's (its
    datasets differ from the model's provenance)."""
    single = (model_dir / MODEL_FILE).is_file()
    path = (model_dir.parent if single else model_dir) / "metrics.json"
    if not path.is_file():
        return None
    doc = read_json_file(path, "the metrics written by evtorque train")
    if not isinstance(doc, dict) or doc.get("datasets") != (model.provenance_ or {}).get("datasets"):
        return None
    block = doc.get(model_key)
    return block if isinstance(block, dict) else None


def _column_meanings() -> dict[str, str]:
    """Description per dataset column (the contract's meaning without its unit)."""
    return {name: text.split(", ", 1)[-1] for name, text in DATASET_COLUMNS.items()}
