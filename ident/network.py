"""The model map and its inference in numpy and a small compiled loop (no torch needed).

In normalised units, with regressors ``x = [y_past (na), u_past (sum nb)]``, the one-step map is
(the structure of MATLAB's ``idnlarx`` with an ``idSigmoidNetwork``: offset, linear function and
a single-hidden-layer sigmoid network in parallel)::

    y(t) = offset + x . linear + sum_j output_weight_j * sigmoid(x . hidden_weight[:, j]
                                                                 + hidden_bias_j)

with ``sigmoid(z) = 1 / (1 + exp(-z))``, evaluated as ``0.5 + 0.5 tanh(z / 2)`` which cannot
overflow. A linear ARX model is the same map with zero hidden units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from evtorque.vehicle.numba_cache import cache_enabled

_CACHE = cache_enabled(__file__)  # before numba reads its environment (vehicle.numba_cache)

from numba import njit  # noqa: E402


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


def free_run(p: NetParams, xu: np.ndarray, y_init: np.ndarray, bounds=None) -> np.ndarray:
    """Simulate with the model's own past outputs fed back.

    Parameters
    ----------
    xu : array of shape (n_steps, sum(nb))
        Input regressors of the simulated samples (measured, they are exogenous).
    y_init : array of shape (na,)
        Outputs before the first simulated sample, most recent first.
    bounds : (lo, hi) arrays of shape (n_steps,), optional
        Each output is held within them (an output limit of the model, such as the tyres'
        limit; normalised units). The network's own uncut output is what it feeds back: the
        cut acts after the network as traction control acts after the VCU, whose state (the
        driver's pedal through its filters) the cut does not change.

    Returns
    -------
    array of shape (n_steps,)
        A diverging model gives inf or NaN from where it diverged.
    """
    na = len(y_init)
    xu = np.asarray(xu, dtype=np.float64)
    # everything that depends on the inputs only is computed for all samples at once; the loop
    # (compiled) carries only the output feedback
    ext = p.offset + xu @ p.linear[na:]
    if p.units:
        half_pre = 0.5 * (xu @ p.hidden_weight[na:] + p.hidden_bias)
        half_a = 0.5 * p.output_weight
        ext = ext + float(half_a.sum())
        half_w = 0.5 * p.hidden_weight[:na]
    else:
        half_pre, half_a, half_w = np.zeros((len(ext), 0)), np.zeros(0), np.zeros((na, 0))
    out = np.empty(len(ext))
    if bounds is None:
        lo, hi = np.full(len(ext), -np.inf), np.full(len(ext), np.inf)
    else:
        lo, hi = (np.ascontiguousarray(b, dtype=np.float64) for b in bounds)
    _feedback_loop(np.ascontiguousarray(ext), np.ascontiguousarray(half_pre), np.array(y_init, dtype=np.float64),
                   np.ascontiguousarray(p.linear[:na]), np.ascontiguousarray(half_w), half_a, lo, hi, out)
    return out


@njit(cache=_CACHE, fastmath=False)
def _feedback_loop(ext, half_pre, hist, lin_y, half_w, half_a, lo, hi, out):
    """y(t) = ext(t) + hist . lin_y + tanh(half_pre(t) + hist . half_w) . half_a; hist shifts in
    y, out(t) is y held within [lo(t), hi(t)]."""
    na, units = hist.shape[0], half_a.shape[0]
    for t in range(ext.shape[0]):
        y = ext[t]
        for i in range(na):
            y += hist[i] * lin_y[i]
        for j in range(units):
            z = half_pre[t, j]
            for i in range(na):
                z += hist[i] * half_w[i, j]
            y += math.tanh(z) * half_a[j]
        for i in range(na - 1, 0, -1):
            hist[i] = hist[i - 1]
        if na:
            hist[0] = y
        out[t] = min(max(y, lo[t]), hi[t])


def free_run_many(p: NetParams, xus, y_inits, bounds=None) -> list[np.ndarray]:
    """`free_run` of several sequences (stretches cut from laps, validation cycles)."""
    bounds = [None] * len(xus) if bounds is None else bounds
    return [free_run(p, xu, y0, b) for xu, y0, b in zip(xus, y_inits, bounds)]


def k_step(p: NetParams, xu: np.ndarray, y_n: np.ndarray, k: int, bounds=None) -> np.ndarray:
    """k-step-ahead prediction: y(t) from measured outputs up to t-k and inputs up to t.

    Parameters
    ----------
    xu : array of shape (n_samples - window, sum(nb))
        Input regressors of the predicted samples ``window .. n_samples-1``.
    y_n : array of shape (n_samples,)
        The whole measured (normalised) output.
    k : int
        Prediction horizon, >= 1 (1: one-step prediction).
    bounds : (lo, hi) arrays of shape (n_samples - window,), optional
        Output limits, as for `free_run` (the predictions fed to the next step are uncut).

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
    return seq[k][w:] if bounds is None else np.clip(seq[k][w:], bounds[0], bounds[1])
