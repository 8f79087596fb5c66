"""Model directories: ``model.json`` (structure, orders, normalisation, provenance) and
``weights.safetensors`` (float64 weights). Written to a temporary directory and renamed, so a
reader never sees half a model.

The model is validated as a whole when it is read: ``weights_sha256`` covers the weights and
``model_sha256`` the JSON itself (every key but that one, canonical form), so a hand-edited
normalisation (``u_std = [0, 0, 0]``) is refused instead of giving NaN metrics; the numbers
that are read are checked too (finite, positive spreads, lengths that match the inputs).
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import shutil
import tempfile
from importlib import metadata
from pathlib import Path

import numpy as np
from safetensors.numpy import load_file, save_file

from evtorque.ident.derived import FULL_PEDAL, TorqueEnvelope, derived_spec
from evtorque.ident.errors import IdentError, ModelFormatError, NotFittedError
from evtorque.ident.files import make_temp_dir, ordinary_mode
from evtorque.ident.models import ArxModel, NarxModel, RegressorModel
from evtorque.ident.network import NetParams
from evtorque.ident.regressors import Orders, Scaler

FORMAT_NAME = "evtorque-ident-model"
FORMAT_VERSION = 2  # 2: model_sha256 over model.json
MODEL_HASH_KEY = "model_sha256"
MODEL_FILE = "model.json"
WEIGHTS_FILE = "weights.safetensors"
_KINDS = {"arx": ArxModel, "narx": NarxModel}


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def software_versions() -> dict:
    """Versions of the software that made a model (no import of torch needed)."""
    return {
        "evtorque": _version("evtorque"),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "torch": _version("torch"),
        "safetensors": _version("safetensors"),
    }


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _jsonable(obj):
    """History and provenance values as plain JSON (numpy scalars, tuples, inf)."""
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    return obj


def _doc_sha256(doc: dict) -> str:
    """SHA-256 of a model document without its own hash key (sorted keys, no whitespace)."""
    body = {k: v for k, v in doc.items() if k != MODEL_HASH_KEY}
    return hashlib.sha256(json.dumps(body, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def replace_dir(tmp: Path, target: Path) -> None:
    """Move the finished directory ``tmp`` to ``target``, replacing an older one."""
    if target.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
        os.replace(target, old / target.name)
        os.replace(tmp, target)
        shutil.rmtree(old)
    else:
        os.replace(tmp, target)


def save_model(model: RegressorModel, directory, provenance: dict | None = None) -> Path:
    """Write a fitted model to ``directory`` (created or replaced).

    Parameters
    ----------
    model : ArxModel or NarxModel
        A fitted model.
    directory : path-like
        The model directory.
    provenance : dict, optional
        Training provenance (datasets with names and content hashes, options); the seed and
        software versions are added.

    Returns
    -------
    Path of the model directory.
    """
    if not isinstance(model, RegressorModel):
        raise NotFittedError(
            f"model: got {type(model).__name__}; expected an ArxModel or NarxModel"
        )
    model._check_fitted("save_model")
    directory = Path(directory)
    directory.parent.mkdir(parents=True, exist_ok=True)
    tmp = make_temp_dir(f".{directory.name}.tmp-", directory.parent)
    try:
        tensors = model.params_.arrays()
        if isinstance(model, NarxModel):
            tensors.update({f"arx.{k}": v for k, v in model.arx_params_.arrays().items()})
        save_file(tensors, str(tmp / WEIGHTS_FILE), metadata={"format": FORMAT_NAME})
        ordinary_mode(tmp / WEIGHTS_FILE)  # safetensors writes 0600
        prov = dict(provenance or {})
        if isinstance(model, NarxModel):
            prov.setdefault("seed", model.seed)
        prov.setdefault("software", software_versions())
        doc = {
            "format": FORMAT_NAME,
            "format_version": FORMAT_VERSION,
            "kind": model.kind,
            "hyperparameters": _jsonable(model.get_params()),
            "structure": model.structure(),
            "orders": model.orders_.as_dict(),
            "inputs": list(model.input_names_),
            "output": model.output_name_,
            "sample_time_s": model.sample_time_s_,
            "normalisation": model.scaler_.as_dict(),
            "weights_file": WEIGHTS_FILE,
            "weights_sha256": _sha256(tmp / WEIGHTS_FILE),
            "provenance": _jsonable(prov),
            "training": _jsonable(getattr(model, "history_", {})),
            "fit_wall_s": float(getattr(model, "fit_wall_s_", float("nan"))),
            "torque_envelope": None if model.envelope_ is None else model.envelope_.as_dict(),
            "data_ranges": None if model.data_ranges_ is None else
            {k: list(v) for k, v in model.data_ranges_.items()},
        }
        doc = json.loads(json.dumps(_jsonable(doc)))  # the values exactly as a reader sees them
        doc[MODEL_HASH_KEY] = _doc_sha256(doc)
        (tmp / MODEL_FILE).write_text(json.dumps(doc, indent=2) + "\n")
        replace_dir(tmp, directory)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return directory


def load_model(directory) -> ArxModel | NarxModel:
    """Read a model directory written by :func:`save_model`.

    Raises
    ------
    ModelFormatError
        Missing directory or files, another format or format version, or weights that do not
        match their checksum or the structure.
    """
    directory = Path(directory)
    path = directory / MODEL_FILE
    if not directory.is_dir():
        try:
            os.stat(directory)
            what = "is not a directory"
        except OSError as exc:  # a symlink loop, a dangling link, no such directory
            what = "does not exist" if isinstance(exc, FileNotFoundError) else f"cannot be read ({exc.strerror})"
        raise ModelFormatError(
            f"model directory {directory}: {what}; expected a directory with {MODEL_FILE}"
        )
    if not path.is_file():
        raise ModelFormatError(
            f"model directory {directory}: no {MODEL_FILE}; expected a model saved by save_model"
        )
    try:
        doc = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ModelFormatError(
            f"{path}: not readable JSON ({exc}); expected a model file"
        ) from None
    except RecursionError:  # the decoder's nesting limit (a file of 200,000 nested lists)
        raise ModelFormatError(
            f"{path}: not readable JSON (nested too deeply); expected a model file"
        ) from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT_NAME:
        got = doc.get("format") if isinstance(doc, dict) else type(doc).__name__
        raise ModelFormatError(f"{path}: format {got!r}; expected {FORMAT_NAME!r}")
    if doc.get("format_version") != FORMAT_VERSION:
        raise ModelFormatError(
            f"{path}: format_version {doc.get('format_version')!r}; expected {FORMAT_VERSION} "
            "(retrain or use the evtorque version that wrote it)"
        )
    if doc.get(MODEL_HASH_KEY) != _doc_sha256(doc):
        raise ModelFormatError(
            f"{path}: {MODEL_HASH_KEY} does not match the file's content (edited after it was saved?); "
            "expected model.json as save_model wrote it (retrain, or restore the file)"
        )
    kind = doc.get("kind")
    if kind not in _KINDS:
        raise ModelFormatError(f"{path}: kind {kind!r}; expected one of {sorted(_KINDS)}")
    weights = directory / doc.get("weights_file", WEIGHTS_FILE)
    if not weights.is_file():
        raise ModelFormatError(
            f"model directory {directory}: no {weights.name}; expected the weights file"
        )
    if _sha256(weights) != doc.get("weights_sha256"):
        raise ModelFormatError(
            f"{weights}: sha256 differs from weights_sha256 in {MODEL_FILE}; expected the "
            "weights saved with it"
        )
    try:
        tensors = load_file(str(weights))
    except Exception as exc:  # the Rust extension raises its own SafetensorError (a header of 2^62 bytes)
        raise ModelFormatError(
            f"{weights}: not a readable safetensors file ({_first_line(exc)}); expected the weights "
            f"saved with {MODEL_FILE}"
        ) from None
    try:
        model = _KINDS[kind](**doc["hyperparameters"])
        o = doc["orders"]
        model.orders_ = Orders.from_spec(o["na"], o["nb"], o["nk"],
                                         len(doc["inputs"]) + len(derived_spec(model.derived)))
        model.scaler_ = Scaler.from_dict(doc["normalisation"])
        model.input_names_ = tuple(doc["inputs"])
        model.output_name_ = doc["output"]
        model.sample_time_s_ = float(doc["sample_time_s"])
        model.params_ = NetParams.from_arrays(tensors)
        if kind == "narx":
            model.arx_params_ = NetParams.from_arrays(
                {k[4:]: v for k, v in tensors.items() if k.startswith("arx.")}
            )
            model.history_ = doc.get("training", {})
        else:
            model._set_polynomials()
        model.provenance_ = doc.get("provenance", {})
        model.fit_wall_s_ = doc.get("fit_wall_s")
        model.envelope_ = _envelope(doc, model)
    except (KeyError, TypeError, ValueError) as exc:  # IdentError is a ValueError
        raise ModelFormatError(
            f"{path}: incomplete or inconsistent model ({exc!r}); expected a model saved by "
            "save_model"
        ) from None
    _check_numbers(path, model)
    if model.params_.linear.shape[0] != model.orders_.n_regressors:
        raise ModelFormatError(
            f"{weights}: linear has {model.params_.linear.shape[0]} weights; expected "
            f"{model.orders_.n_regressors} for {model.orders_.describe()}"
        )
    _check_consistent(path, weights, doc, model)
    try:
        model.data_ranges_ = _data_ranges(doc, model)
    except (TypeError, ValueError) as exc:
        raise ModelFormatError(f"{path}: {exc}; expected model.json as save_model wrote it") from None
    return model


def _envelope(doc: dict, model) -> TorqueEnvelope | None:
    """The car's torque envelope of model.json, else (a model saved before it was stored) the peak
    moment and power of its derived full-pedal moment, else None."""
    if doc.get("torque_envelope") is not None:
        return TorqueEnvelope.from_dict(doc["torque_envelope"])
    full = derived_spec(model.derived).get(FULL_PEDAL)
    return None if full is None else TorqueEnvelope(full.torque_peak_nm, full.power_max_w)


def _data_ranges(doc: dict, model) -> dict | None:
    """The training data's ranges of model.json ({channel: (min, max)}), None where a model saved
    before they were recorded has none."""
    ranges = doc.get("data_ranges")
    if ranges is None:
        return None
    names = [*model.input_names_, model.output_name_]
    if not isinstance(ranges, dict) or set(ranges) != set(names):
        raise ValueError(f"data_ranges: got {ranges!r}; expected (min, max) of each of {names}")
    out = {}
    for name in names:
        lo, hi = (float(v) for v in ranges[name])
        if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
            raise ValueError(f"data_ranges: {name} {ranges[name]!r}; expected finite min <= max")
        out[name] = (lo, hi)
    return out


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def _check_consistent(path: Path, weights: Path, doc: dict, model) -> None:
    """What model.json says of the model agrees with itself and with the weights: each channel
    once, the hyperparameters valid and of the orders and units the weights have, the recorded
    structure the model's own (a hand-edited ``units = 1e9`` is refused, not carried along)."""
    names = [*model.feature_names_, model.output_name_]
    twice = next((n for n in names if names.count(n) > 1), None)
    if twice is not None:
        raise ModelFormatError(f"{path}: channel {twice!r} appears twice among the inputs "
                               f"{list(model.feature_names_)} and the output {model.output_name_!r}; "
                               "expected each channel once")
    try:
        if isinstance(model, NarxModel):
            model._check_hyperparameters()
        given = Orders.from_spec(model.na, model.nb, model.nk, len(model.feature_names_))
    except IdentError as exc:
        raise ModelFormatError(f"{path}: hyperparameters: {exc}") from None
    if given != model.orders_:
        raise ModelFormatError(f"{path}: hyperparameters give the orders {given.describe()}; expected those of "
                               f"orders, {model.orders_.describe()}")
    d = model.orders_.n_regressors
    parts = [("", model.params_)] + ([("arx.", model.arx_params_)] if isinstance(model, NarxModel) else [])
    for prefix, params in parts:
        n = 0 if prefix or not isinstance(model, NarxModel) else params.units
        for name, shape in (("hidden_weight", (d, n)), ("hidden_bias", (n,)), ("output_weight", (n,))):
            got = getattr(params, name).shape
            if got != shape:
                raise ModelFormatError(f"{weights}: {prefix}{name} has the shape {list(got)}; expected {list(shape)} "
                                       f"({n} hidden units, {model.orders_.describe()})")
    if isinstance(model, NarxModel) and model.units != model.params_.units:
        raise ModelFormatError(f"{path}: hyperparameters.units = {model.units!r}; expected "
                               f"{model.params_.units}, the hidden units of the weights")
    recorded = doc.get("structure")
    if isinstance(recorded, dict):  # the keys it has (a later version may record more)
        own = json.loads(json.dumps(_jsonable(model.structure())))
        key = next((k for k in sorted(recorded) if own.get(k) != recorded.get(k)), None)
        if key is not None:
            raise ModelFormatError(f"{path}: structure.{key} = {recorded.get(key)!r}; expected {own.get(key)!r}, "
                                   "what the hyperparameters and the weights give")


def _check_numbers(path: Path, model) -> None:
    """The normalisation and sample time of a loaded model are usable numbers."""
    s = model.scaler_
    n_in = len(model.feature_names_)
    checks = (
        ("normalisation.u_mean", s.u_mean, np.isfinite(s.u_mean).all() and s.u_mean.shape == (n_in,),
         f"{n_in} finite numbers"),
        ("normalisation.u_std", s.u_std, (np.isfinite(s.u_std) & (s.u_std > 0)).all() and s.u_std.shape == (n_in,),
         f"{n_in} numbers > 0"),
        ("normalisation.y_mean", s.y_mean, np.isfinite(s.y_mean), "a finite number"),
        ("normalisation.y_std", s.y_std, np.isfinite(s.y_std) and s.y_std > 0, "a number > 0"),
        ("sample_time_s", model.sample_time_s_, np.isfinite(model.sample_time_s_) and model.sample_time_s_ > 0,
         "a number > 0"),
    )
    for name, value, ok, expected in checks:
        if not ok:
            shown = value.tolist() if isinstance(value, np.ndarray) else value
            raise ModelFormatError(f"{path}: {name} = {shown!r}; expected {expected}")
    for name, arr in model.params_.arrays().items():
        if not np.isfinite(arr).all():
            raise ModelFormatError(f"{path}: weights {name} hold non-finite values; expected finite weights")
