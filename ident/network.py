"""The model map and its plain-numpy inference (no torch needed).

In normalised units, with regressors ``x = [y_past (na), u_past (sum nb)]``, the one-step map is
(the structure of MATLAB's ``idnlarx`` with an ``idSigmoidNetwork``: offset, linear function and
a single-hidden-layer sigmoid network in parallel)::

    y(t) = offset + x . linear + sum_j output_weight_j * sigmoid(x . hidden_weight[:, j]
                                                                 + hidden_bias_j)

with ``sigmoid(z) = 1 / (1 + exp(-z))``, evaluated as ``0.5 + 0.5 tanh(z / 2)`` which cannot
overflow. A linear ARX model is the same map with zero hidden units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class NetParams:
    """Weights of the map, normalised units.

    Attributes
    ----------
    offset : float
    linear : array of shape (n_regressors,)
    hidden_weight : array of shape (n_regressors, units)
    hidden_bias : array of shape (units,)
    output_weight : array of shape (units,)
    """

    offset: float
    linear: np.ndarray
    hidden_weight: np.ndarray
    hidden_bias: np.ndarray
    output_weight: np.ndarray

    @property
    def units(self) -> int:
        return int(self.hidden_bias.shape[0])

    @property
    def n_params(self) -> int:
        return 1 + self.linear.size + self.hidden_weight.size + 2 * self.units

    def arrays(self) -> dict[str, np.ndarray]:
        """The weights as named float64 arrays (the tensor-file layout)."""
        return {
            "offset": np.array([self.offset], dtype=np.float64),
            "linear": np.ascontiguousarray(self.linear, dtype=np.float64),
            "hidden_weight": np.ascontiguousarray(self.hidden_weight, dtype=np.float64),
            "hidden_bias": np.ascontiguousarray(self.hidden_bias, dtype=np.float64),
            "output_weight": np.ascontiguousarray(self.output_weight, dtype=np.float64),
        }

    @classmethod
    def from_arrays(cls, a: dict[str, np.ndarray]) -> "NetParams":
        return cls(
            float(a["offset"].reshape(-1)[0]),
            np.asarray(a["linear"], dtype=np.float64),
            np.asarray(a["hidden_weight"], dtype=np.float64).reshape(a["linear"].shape[0], -1),
            np.asarray(a["hidden_bias"], dtype=np.float64).reshape(-1),
            np.asarray(a["output_weight"], dtype=np.float64).reshape(-1),
        )


def sigmoid(z: np.ndarray) -> np.ndarray:
    """Logistic function 1 / (1 + exp(-z)) without overflow."""
    return 0.5 + 0.5 * np.tanh(0.5 * z)


def one_step(p: NetParams, x: np.ndarray) -> np.ndarray:
    """Evaluate the map on full regressor rows.

    Parameters
    ----------
    x : array of shape (n_rows, n_regressors)

    Returns
    -------
    array of shape (n_rows,)
    """
    y = p.offset + x @ p.linear
    if p.units:
        y = y + sigmoid(x @ p.hidden_weight + p.hidden_bias) @ p.output_weight
    return y


def free_run(p: NetParams, xu: np.ndarray, y_init: np.ndarray) -> np.ndarray:
    """Simulate with the model's own past outputs fed back.

    Parameters
    ----------
    xu : array of shape (n_steps, sum(nb))
        Input regressors of the simulated samples (measured, they are exogenous).
    y_init : array of shape (na,)
        Outputs before the first simulated sample, most recent first.

    Returns
    -------
    array of shape (n_steps,)
    """
    with np.errstate(over="ignore", invalid="ignore"):  # a diverging model gives inf/NaN
        return _free_run(p, xu, y_init)


def _free_run(p: NetParams, xu: np.ndarray, y_init: np.ndarray) -> np.ndarray:
    na = y_init.shape[0]
    lin_y, lin_u = p.linear[:na], p.linear[na:]
    # Everything that depends on the inputs only is computed for all samples at once; the loop
    # carries only the output feedback.
    ext = (p.offset + xu @ lin_u).tolist()
    out = np.empty(len(ext))
    hist = np.array(y_init, dtype=np.float64)
    if p.units:
        half_w = 0.5 * p.hidden_weight[:na]
        half_pre = 0.5 * (xu @ p.hidden_weight[na:] + p.hidden_bias)
        half_a = 0.5 * p.output_weight
        const = float(half_a.sum())
        ext = [e + const for e in ext]
        tanh, dot = np.tanh, np.dot
        for t, e in enumerate(ext):
            s = tanh(half_pre[t] + dot(hist, half_w))
            y = e + float(dot(hist, lin_y)) + float(dot(s, half_a))
            hist[1:] = hist[:-1]
            hist[0] = y
            out[t] = y
    else:
        coef = lin_y.tolist()
        h = hist.tolist()
        for t, e in enumerate(ext):
            y = e + sum(c * v for c, v in zip(coef, h))
            h = [y] + h[:-1]
            out[t] = y
    return out


# sequences up to this long are simulated side by side (one numpy step for all of them)
LOCKSTEP_MAX_SAMPLES = 2_000


def free_run_many(p: NetParams, xus, y_inits) -> list[np.ndarray]:
    """`free_run` of several sequences: the same outputs, faster for many short ones.

    Without output feedback (weights on the past outputs all zero) every sequence is one
    vectorised evaluation. Otherwise the sequences of at most ``LOCKSTEP_MAX_SAMPLES`` samples
    run side by side, one numpy step for all of them (many stretches cut from laps cost as much
    as the longest), and longer ones one by one.
    """
    na = len(y_inits[0]) if len(y_inits) else 0
    if not (np.any(p.linear[:na]) or (p.units and np.any(p.hidden_weight[:na]))):
        x0 = np.zeros(na)
        return [one_step(p, np.concatenate([np.broadcast_to(x0, (xu.shape[0], na)), xu], axis=1))
                for xu in xus]
    out: list = [None] * len(xus)
    short = [i for i, xu in enumerate(xus) if xu.shape[0] <= LOCKSTEP_MAX_SAMPLES]
    for i in set(range(len(xus))) - set(short):
        out[i] = free_run(p, xus[i], y_inits[i])
    if short:
        with np.errstate(over="ignore", invalid="ignore"):
            for i, sim in zip(short, _lockstep(p, [xus[i] for i in short], [y_inits[i] for i in short])):
                out[i] = sim
    return out


def _lockstep(p: NetParams, xus, y_inits) -> list[np.ndarray]:
    na = len(y_inits[0])
    lens = [xu.shape[0] for xu in xus]
    n_steps, n_seq = max(lens), len(xus)
    ext = np.zeros((n_steps, n_seq))
    half_pre = np.zeros((n_steps, n_seq, p.units))
    for b, xu in enumerate(xus):  # past a sequence's end: zeros, simulated and dropped
        ext[: lens[b], b] = p.offset + xu @ p.linear[na:]
        if p.units:
            half_pre[: lens[b], b] = 0.5 * (xu @ p.hidden_weight[na:] + p.hidden_bias)
    lin_y, half_w, half_a = p.linear[:na], 0.5 * p.hidden_weight[:na], 0.5 * p.output_weight
    ext += float(half_a.sum())
    hist = np.array(y_inits, dtype=np.float64)  # (n_seq, na), most recent first
    out = np.empty((n_steps, n_seq))
    for t in range(n_steps):
        y = ext[t] + hist @ lin_y
        if p.units:
            y += np.tanh(half_pre[t] + hist @ half_w) @ half_a
        hist[:, 1:] = hist[:, :-1]
        hist[:, 0] = y
        out[t] = y
    return [out[: lens[b], b].copy() for b in range(n_seq)]


def k_step(p: NetParams, xu: np.ndarray, y_n: np.ndarray, k: int) -> np.ndarray:
    """k-step-ahead prediction: y(t) from measured outputs up to t-k and inputs up to t.

    Parameters
    ----------
    xu : array of shape (n_samples - window, sum(nb))
        Input regressors of the predicted samples ``window .. n_samples-1``.
    y_n : array of shape (n_samples,)
        The whole measured (normalised) output.
    k : int
        Prediction horizon, >= 1 (1: one-step prediction).

    Returns
    -------
    array of shape (n_samples - window,)
        Where the horizon reaches back before sample ``window``, the measured initial
        conditions take the place of the missing predictions.
    """
    n_total = y_n.shape[0]
    w = n_total - xu.shape[0]
    na = p.linear.shape[0] - xu.shape[1]
    # seq[j][t]: j-step prediction of y(t); it uses the (j-i)-step predictions of y(t-i), and
    # the measurements where j-i <= 0.
    seq = [y_n]
    for j in range(1, k + 1):
        cols = [seq[max(j - i, 0)][w - i : n_total - i] for i in range(1, na + 1)]
        pred = y_n.copy()
        pred[w:] = one_step(p, np.concatenate([np.stack(cols, axis=1), xu], axis=1))
        seq.append(pred)
    return seq[k][w:]
