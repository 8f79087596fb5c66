"""Identification of the motor torque demand: regressors, linear ARX, NARX, metrics, export.

Pure numerics on arrays (no file formats of the pipeline, nothing from ``pipeline/``); torch is
imported only when a NARX model is trained.
"""

from evtorque.ident.data import DEFAULT_INPUTS, DEFAULT_OUTPUT, DEFAULT_SAMPLE_TIME_S, IdentData
from evtorque.ident.errors import IdentError, ModelFormatError, NotFittedError
from evtorque.ident.export import export_c, export_json
from evtorque.ident.fmu import export_fmu
from evtorque.ident.metrics import (
    evaluate_model,
    fit_pct,
    max_abs_err,
    metrics_from_outputs,
    pearson_r,
    rmse,
)
from evtorque.ident.models import ArxModel, NarxModel
from evtorque.ident.persist import FORMAT_VERSION, load_model, save_model
from evtorque.ident.regressors import Orders, Scaler

__all__ = [
    "DEFAULT_INPUTS",
    "DEFAULT_OUTPUT",
    "DEFAULT_SAMPLE_TIME_S",
    "FORMAT_VERSION",
    "ArxModel",
    "IdentData",
    "IdentError",
    "ModelFormatError",
    "NarxModel",
    "NotFittedError",
    "Orders",
    "Scaler",
    "evaluate_model",
    "export_c",
    "export_fmu",
    "export_json",
    "fit_pct",
    "load_model",
    "max_abs_err",
    "metrics_from_outputs",
    "pearson_r",
    "rmse",
    "save_model",
]
