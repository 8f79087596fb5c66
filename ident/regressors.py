"""Model orders, normalisation and the regressor matrices of an (N)ARX model.

Regressors at sample t (column order used everywhere, also in the exports)::

    y(t-1), ..., y(t-na),
    u_1(t-nk_1), ..., u_1(t-nk_1-nb_1+1),
    u_2(t-nk_2), ..., ...

all in normalised units (z-scores with the training data's statistics). The first ``window``
samples of every dataset have an incomplete past; they are the initial conditions.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from evtorque.ident.data import IdentData
from evtorque.ident.errors import IdentError


def _per_input(value, n_inputs: int, argname: str) -> tuple[int, ...]:
    if np.ndim(value) == 0:
        values = [value] * n_inputs
    else:
        values = list(value)
        if len(values) != n_inputs:
            raise IdentError(
                f"{argname}: got {len(values)} orders {values}; expected one integer or one per "
                f"input ({n_inputs})"
            )
    out = []
    for v in values:
        try:
            ok = not isinstance(v, (bool, str)) and float(v).is_integer()
        except (TypeError, ValueError):
            ok = False
        if not ok:
            raise IdentError(f"{argname}: got {value!r}; expected integers")
        out.append(int(v))
    return tuple(out)


@dataclass(frozen=True)
class Orders:
    """Lag structure of an (N)ARX model.

    Parameters
    ----------
    na : int
        Number of past outputs, >= 1.
    nb : tuple of int
        Number of lagged samples per input, each >= 0 (0: the channel is no regressor; an output
        limit may read it), at least one >= 1.
    nk : tuple of int
        Input delay per input in samples, each >= 0 (0: u(t) acts on y(t)).
    """

    na: int
    nb: tuple[int, ...]
    nk: tuple[int, ...]

    @classmethod
    def from_spec(cls, na, nb, nk, n_inputs: int) -> "Orders":
        """Build and check orders; ``nb`` and ``nk`` may be one integer for all inputs.

        Raises
        ------
        IdentError
            An order below 1 (delays below 0), a non-integer, or the wrong number of values.
        """
        if np.ndim(na) != 0:
            raise IdentError(f"na: got {na!r}; expected one integer >= 1")
        (na_,) = _per_input(na, 1, "na")
        if na_ < 1:
            raise IdentError(f"na: got {na_}; expected an integer >= 1")
        nb_ = _per_input(nb, n_inputs, "nb")
        nk_ = _per_input(nk, n_inputs, "nk")
        if min(nb_) < 0 or max(nb_) < 1:
            raise IdentError(f"nb: got {list(nb_)}; expected integers >= 1 (0 for a channel no regressor "
                             "reads, such as the road friction an output limit alone uses)")
        if min(nk_) < 0:
            raise IdentError(f"nk: got {list(nk_)}; expected integers >= 0")
        return cls(na_, nb_, nk_)

    @property
    def n_inputs(self) -> int:
        return len(self.nb)

    @property
    def window(self) -> int:
        """Number of leading samples without a complete past (the initial conditions)."""
        return max(self.na, max(k + b - 1 for k, b in zip(self.nk, self.nb)))

    @property
    def n_regressors(self) -> int:
        return self.na + sum(self.nb)

    def as_dict(self) -> dict:
        return {"na": self.na, "nb": list(self.nb), "nk": list(self.nk)}

    def describe(self) -> str:
        return f"na={self.na}, nb={list(self.nb)}, nk={list(self.nk)}"


@dataclass(frozen=True)
class Scaler:
    """Affine normalisation to z-scores with the training data's statistics.

    Parameters
    ----------
    u_mean, u_std : arrays of shape (n_inputs,)
        Mean and standard deviation of every input, physical units.
    y_mean, y_std : float
        Mean and standard deviation of the output, physical units.
    """

    u_mean: np.ndarray
    u_std: np.ndarray
    y_mean: float
    y_std: float

    @classmethod
    def from_datasets(cls, datasets: Sequence[IdentData]) -> "Scaler":
        """Statistics over all samples of all training datasets.

        Raises
        ------
        IdentError
            A channel that is constant over the training data (it carries no information and
            cannot be normalised).
        """
        u = np.concatenate([d.u for d in datasets], axis=0)
        y = np.concatenate([d.y for d in datasets])
        u_mean, u_std = u.mean(axis=0), u.std(axis=0)
        y_mean, y_std = float(y.mean()), float(y.std())
        names = list(datasets[0].input_names) + [datasets[0].output_name]
        for name, s, m in zip(names, list(u_std) + [y_std], list(u_mean) + [y_mean]):
            if not s > 1e-12 * max(1.0, abs(m)):
                raise IdentError(
                    f"{name}: constant ({m:g}) over the training data; expected a channel that "
                    "varies"
                )
        return cls(u_mean, u_std, y_mean, y_std)

    def as_dict(self) -> dict:
        return {
            "u_mean": [float(v) for v in self.u_mean],
            "u_std": [float(v) for v in self.u_std],
            "y_mean": float(self.y_mean),
            "y_std": float(self.y_std),
        }

    @classmethod
    def from_dict(cls, d: dict) -> "Scaler":
        return cls(
            np.asarray(d["u_mean"], dtype=np.float64),
            np.asarray(d["u_std"], dtype=np.float64),
            float(d["y_mean"]),
            float(d["y_std"]),
        )

    def u(self, u: np.ndarray) -> np.ndarray:
        return (u - self.u_mean) / self.u_std

    def y(self, y: np.ndarray) -> np.ndarray:
        return (y - self.y_mean) / self.y_std

    def y_inverse(self, y_n: np.ndarray) -> np.ndarray:
        return y_n * self.y_std + self.y_mean


def check_length(data: IdentData, orders: Orders) -> None:
    """Raise if a dataset has no sample with a complete regressor window."""
    if data.n_samples <= orders.window:
        raise IdentError(
            f"dataset '{data.name}': {data.n_samples} samples; expected more than the regressor "
            f"window of {orders.window} samples ({orders.describe()})"
        )


def input_regressors(u_n: np.ndarray, orders: Orders) -> np.ndarray:
    """Lagged inputs for samples ``window .. n-1``.

    Parameters
    ----------
    u_n : array of shape (n_samples, n_inputs)
        Normalised inputs.

    Returns
    -------
    array of shape (n_samples - window, sum(nb))
    """
    n, w = u_n.shape[0], orders.window
    cols = []
    for j, (nb, nk) in enumerate(zip(orders.nb, orders.nk)):
        for i in range(nb):
            lag = nk + i
            cols.append(u_n[w - lag : n - lag, j])
    return np.stack(cols, axis=1)


def output_regressors(y_n: np.ndarray, orders: Orders) -> np.ndarray:
    """Lagged outputs y(t-1..t-na) for samples ``window .. n-1``.

    Returns
    -------
    array of shape (n_samples - window, na)
    """
    n, w = y_n.shape[0], orders.window
    return np.stack([y_n[w - i : n - i] for i in range(1, orders.na + 1)], axis=1)


def initial_history(y_n: np.ndarray, orders: Orders) -> np.ndarray:
    """The measured past y(w-1), ..., y(w-na) that starts a free run at sample ``window``.

    Returns
    -------
    array of shape (na,), most recent first
    """
    w = orders.window
    return np.array([y_n[w - i] for i in range(1, orders.na + 1)])
