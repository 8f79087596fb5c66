"""Fit metrics (the spec's definitions) and the metrics.json block of a model.

All functions take the measured ``y`` and the model's ``y_hat``, arrays of shape (n_samples,)
in the same unit.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from evtorque.ident.data import IdentData
from evtorque.ident.derived import OMEGA
from evtorque.ident.errors import IdentError


def _pair(y, y_hat) -> tuple[np.ndarray, np.ndarray]:
    y = np.asarray(y, dtype=np.float64).reshape(-1)
    y_hat = np.asarray(y_hat, dtype=np.float64).reshape(-1)
    if y.shape != y_hat.shape:
        raise IdentError(
            f"y_hat: got {y_hat.shape[0]} samples; expected {y.shape[0]} as in y"
        )
    if y.size < 2:
        raise IdentError(f"y: got {y.size} samples; expected at least 2")
    return y, y_hat


def fit_pct(y, y_hat) -> float:
    """MATLAB's NRMSE fit: ``100 * (1 - ||y - y_hat|| / ||y - mean(y)||)``, %.

    100 is a perfect fit; 0 is no better than the mean; it is negative for worse models.
    Returns NaN if the simulation diverged (non-finite values).
    """
    y, y_hat = _pair(y, y_hat)
    spread = np.linalg.norm(y - y.mean())
    if spread == 0:
        raise IdentError("y: constant; expected a varying signal (the fit is undefined)")
    if not np.isfinite(y_hat).all():
        return float("nan")
    return float(100.0 * (1.0 - np.linalg.norm(y - y_hat) / spread))


def rmse(y, y_hat) -> float:
    """Root-mean-square error, unit of y."""
    y, y_hat = _pair(y, y_hat)
    return float(np.sqrt(np.mean((y - y_hat) ** 2)))


def max_abs_err(y, y_hat) -> float:
    """Largest absolute error, unit of y."""
    y, y_hat = _pair(y, y_hat)
    return float(np.max(np.abs(y - y_hat)))


def pearson_r(y, y_hat) -> float:
    """Pearson correlation coefficient of measured and modelled output, dimensionless."""
    y, y_hat = _pair(y, y_hat)
    if not np.isfinite(y_hat).all():
        return float("nan")
    dy, dh = y - y.mean(), y_hat - y_hat.mean()
    denom = np.sqrt(np.dot(dy, dy) * np.dot(dh, dh))
    if denom == 0:
        return float("nan")
    return float(np.dot(dy, dh) / denom)


def _finite_or_none(v: float):
    return float(v) if np.isfinite(v) else None


def metrics_from_outputs(y, y_sim, y_1step) -> dict:
    """The spec's metrics block from measured, simulated and one-step-predicted outputs.

    Returns
    -------
    dict with ``fit_sim_pct``, ``fit_1step_pct``, ``rmse_nm``, ``max_abs_err_nm``,
    ``pearson_r`` (error and correlation figures of the free-run simulation), ``samples``
    (`evaluate_model` adds the torque envelope's figures, `envelope_figures`, and where the inputs
    leave the training data's range, `training_range_figures`).
    Non-finite values (a diverged simulation) are None, so the JSON stays valid.
    """
    y, y_sim = _pair(y, y_sim)
    _, y_1step = _pair(y, y_1step)
    finite = np.isfinite(y_sim).all()
    return {
        "fit_sim_pct": _finite_or_none(fit_pct(y, y_sim)),
        "fit_1step_pct": _finite_or_none(fit_pct(y, y_1step)),
        "rmse_nm": _finite_or_none(rmse(y, y_sim)) if finite else None,
        "max_abs_err_nm": _finite_or_none(max_abs_err(y, y_sim)) if finite else None,
        "pearson_r": _finite_or_none(pearson_r(y, y_sim)),
        "samples": int(y.size),
    }


def evaluate_model(model, datasets: Sequence[IdentData]) -> tuple[dict, list[np.ndarray]]:
    """Metrics of a fitted model over one or several datasets taken together.

    Each dataset is simulated on its own (from its own measured initial conditions); the
    samples after the initial conditions of all datasets are then pooled for the metrics.

    Returns
    -------
    metrics : dict
        See :func:`metrics_from_outputs`, and the torque envelope's figures (`envelope_figures`).
    simulations : list of arrays of shape (n_samples,)
        The free-run output of every dataset (initial conditions included).
    """
    w = model.window_
    ys, sims, ones = [], [], []
    for d in datasets:
        sim = model.simulate(d)
        one = model.predict(d, k=1)
        ys.append(d.y[w:])
        sims.append(sim)
        ones.append(one[w:])
    block = metrics_from_outputs(
        np.concatenate(ys), np.concatenate([s[w:] for s in sims]), np.concatenate(ones)
    )
    # the envelope's figures are of the network's own output: a model that holds its output
    # within the envelope (hold_envelope) is still reported where the network leaves it
    own = sims if model.held_envelope_ is None else [model.simulate(d, envelope=False) for d in datasets]
    block.update(envelope_figures(model, datasets, own))
    block.update(training_range_figures(model, datasets))
    return block, sims


# An input this far beyond the training data's range (a share of the range's span) counts as
# beyond it: a logger's rounding at the range's ends is not an extrapolation
BEYOND_TRAINING_SHARE = 0.005


def training_range_figures(model, datasets: Sequence[IdentData]) -> dict:
    """Where the datasets' measured inputs leave the training data's range (``data_ranges_``):
    ``samples_beyond_training`` (samples after the initial conditions with an input beyond its
    range by more than BEYOND_TRAINING_SHARE of its span) and ``beyond_training`` ({channel:
    {"data": [lowest, highest] of the datasets' values, "trained": the training data's}} of each
    channel that leaves it); None for both where
    the model holds no ranges. A free run there is an extrapolation, whatever its fit says (a NARX
    trained on the i3's odd trips, up to 40 m/s, ran away on an even trip's stretch at 41.9 m/s)."""
    ranges, w = model.data_ranges_, model.window_
    if not ranges or not datasets:
        return {"samples_beyond_training": None, "beyond_training": None}
    datasets = [model.as_modelled(d) for d in datasets]  # as the ranges were recorded
    names = datasets[0].input_names
    beyond = np.zeros(sum(max(d.n_samples - w, 0) for d in datasets), dtype=bool)
    channels = {}
    for j, name in enumerate(names):
        if name not in ranges:
            continue
        lo, hi = ranges[name]
        tol = BEYOND_TRAINING_SHARE * (hi - lo)
        u = np.concatenate([d.u[w:, j] for d in datasets])
        out = (u < lo - tol) | (u > hi + tol)
        if out.any():
            beyond |= out
            channels[name] = {"data": [float(u.min()), float(u.max())], "trained": [float(lo), float(hi)]}
    return {"samples_beyond_training": int(beyond.sum()), "beyond_training": channels}


def envelope_figures(model, datasets: Sequence[IdentData], sims: Sequence[np.ndarray]) -> dict:
    """`ident.derived.TorqueEnvelope.check` of the free runs (after the initial conditions; the
    network's own, before any hold within the envelope) at the datasets' motor speeds; None for
    each figure where the model knows no car (``envelope_``) or has no motor-speed input."""
    env, w = model.envelope_, model.window_
    names = datasets[0].input_names if datasets else ()
    if env is None or OMEGA not in names:
        return {"envelope_exceeded": None, "envelope_excess_max_nm": None, "samples_outside_envelope": None}
    j = names.index(OMEGA)
    datasets = [model.as_modelled(d) for d in datasets]  # the motor speed the model reads
    return env.check(np.concatenate([s[w:] for s in sims]), np.concatenate([d.u[w:, j] for d in datasets]))


def beyond_text(name: str, channel: dict) -> str:
    """One channel of ``beyond_training`` in words: the side(s) where the data leave the range."""
    (lo, hi), (t_lo, t_hi) = channel["data"], channel["trained"]
    tol = BEYOND_TRAINING_SHARE * (t_hi - t_lo)
    parts = ([f"down to {lo:.4g}"] if lo < t_lo - tol else []) + ([f"up to {hi:.4g}"] if hi > t_hi + tol else [])
    return f"{name} {' and '.join(parts)} (trained {t_lo:.4g} to {t_hi:.4g})"
