"""The identification data container and its checks.

One :class:`IdentData` holds one experiment (one drive, one lap, one cycle). Several experiments
are passed as a sequence and are never joined into one fake sequence: regressors are built per
experiment, so no sample ever sees the end of another run in its past.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from evtorque.ident.errors import IdentError

DEFAULT_INPUTS = ("pedal_pct", "omega_radps", "vx_mps")
DEFAULT_OUTPUT = "torque_nm"
DEFAULT_SAMPLE_TIME_S = 0.1


def _first_bad(values: np.ndarray) -> int:
    return int(np.flatnonzero(~np.isfinite(values))[0])


@dataclass(frozen=True)
class IdentData:
    """One experiment: inputs and measured output on a uniform time grid.

    Parameters
    ----------
    u : array of shape (n_samples, n_inputs)
        Input channels in physical units (by default S_D in %, ω in rad/s, V_x in m/s).
    y : array of shape (n_samples,)
        Measured output in physical units (by default the motor moment M_e in Nm).
    name : str
        Dataset name used in metrics and error messages (e.g. the scenario or cycle name).
    input_names : tuple of str, optional
        One name per input column, default ``("pedal_pct", "omega_radps", "vx_mps")``.
    output_name : str, optional
        Name of the output, default ``"torque_nm"``.
    sample_time_s : float, optional
        Sample time in s, default 0.1.
    group : str, optional
        The dataset this experiment was cut from (stretches of one lap): experiments of one group
        count once, together, where training weighs datasets against each other (default: none,
        the experiment is its own).

    Raises
    ------
    IdentError
        Wrong shapes, different lengths, an input named twice or named as the output, non-finite
        values or a non-positive sample time.
    """

    u: np.ndarray
    y: np.ndarray
    name: str = "data"
    input_names: tuple[str, ...] = DEFAULT_INPUTS
    output_name: str = DEFAULT_OUTPUT
    sample_time_s: float = DEFAULT_SAMPLE_TIME_S
    group: str | None = None

    def __post_init__(self) -> None:
        # private read-only copies: the caller's arrays stay as they were
        u = np.array(self.u, dtype=np.float64)
        y = np.array(self.y, dtype=np.float64)
        name = str(self.name)
        if u.ndim != 2:
            raise IdentError(
                f"u of dataset '{name}': got an array of shape {u.shape}; expected shape "
                "(n_samples, n_inputs)"
            )
        if y.ndim != 1:
            raise IdentError(
                f"y of dataset '{name}': got an array of shape {y.shape}; expected shape "
                "(n_samples,)"
            )
        if u.shape[0] != y.shape[0]:
            raise IdentError(
                f"dataset '{name}': u has {u.shape[0]} samples but y has {y.shape[0]}; expected "
                "inputs and output of the same length"
            )
        names = tuple(str(n) for n in self.input_names)
        if len(names) != u.shape[1]:
            raise IdentError(
                f"input_names of dataset '{name}': got {len(names)} names {list(names)} for "
                f"{u.shape[1]} input columns; expected one name per column"
            )
        twice = next((n for n in names if names.count(n) > 1), None)
        if twice is not None or str(self.output_name) in names:
            what = f"{twice!r} twice" if twice is not None else f"the output {str(self.output_name)!r}"
            raise IdentError(
                f"input_names of dataset '{name}': {list(names)} hold {what}; expected each input "
                "once and the output apart from them"
            )
        if not (np.isfinite(self.sample_time_s) and self.sample_time_s > 0):
            raise IdentError(
                f"sample_time_s of dataset '{name}': got {self.sample_time_s!r}; expected a "
                "positive number of seconds"
            )
        dt = float(self.sample_time_s)
        for j, col in enumerate(names):
            bad = ~np.isfinite(u[:, j])
            if bad.any():
                i = _first_bad(u[:, j])
                raise IdentError(
                    f"{col} of dataset '{name}': {int(bad.sum())} values are NaN or infinite "
                    f"(first at sample {i}, t_s={i * dt:.6g}); expected finite values"
                )
        if not np.isfinite(y).all():
            i = _first_bad(y)
            raise IdentError(
                f"{self.output_name} of dataset '{name}': {int((~np.isfinite(y)).sum())} values "
                f"are NaN or infinite (first at sample {i}, t_s={i * dt:.6g}); expected finite "
                "values"
            )
        u = np.ascontiguousarray(u)
        y = np.ascontiguousarray(y)
        u.setflags(write=False)
        y.setflags(write=False)
        object.__setattr__(self, "u", u)
        object.__setattr__(self, "y", y)
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "input_names", names)
        object.__setattr__(self, "output_name", str(self.output_name))
        object.__setattr__(self, "sample_time_s", dt)

    @property
    def n_samples(self) -> int:
        """Number of samples."""
        return int(self.y.shape[0])

    @property
    def n_inputs(self) -> int:
        """Number of input channels."""
        return int(self.u.shape[1])

    @property
    def t_s(self) -> np.ndarray:
        """Time from the first sample, array of shape (n_samples,), s."""
        return np.arange(self.n_samples) * self.sample_time_s


def as_dataset_list(datasets: IdentData | Sequence[IdentData], argname: str) -> list[IdentData]:
    """Accept one dataset or a sequence of them; check they share channels and sample time.

    Raises
    ------
    IdentError
        Empty sequence, an element that is not an :class:`IdentData`, or datasets whose input
        names, output name or sample time differ.
    """
    if isinstance(datasets, IdentData):
        items = [datasets]
    else:
        try:
            items = list(datasets)
        except TypeError:
            raise IdentError(
                f"{argname}: got {type(datasets).__name__}; expected an IdentData or a sequence "
                "of them"
            ) from None
    if not items:
        raise IdentError(f"{argname}: got no datasets; expected at least one IdentData")
    for k, d in enumerate(items):
        if not isinstance(d, IdentData):
            raise IdentError(
                f"{argname}[{k}]: got {type(d).__name__}; expected an IdentData"
            )
    ref = items[0]
    for d in items[1:]:
        if d.input_names != ref.input_names or d.output_name != ref.output_name:
            raise IdentError(
                f"{argname}: dataset '{d.name}' has channels {list(d.input_names)} -> "
                f"{d.output_name}; expected {list(ref.input_names)} -> {ref.output_name} as in "
                f"'{ref.name}'"
            )
        if not np.isclose(d.sample_time_s, ref.sample_time_s, rtol=1e-9, atol=0.0):
            raise IdentError(
                f"{argname}: dataset '{d.name}' has sample_time_s={d.sample_time_s:g}; expected "
                f"{ref.sample_time_s:g} as in '{ref.name}'"
            )
    return items
