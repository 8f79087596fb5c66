"""Estimators: linear ARX and NARX (offset + linear + sigmoid network).

Both follow the scikit-learn contract: the constructor stores keyword-only hyperparameters,
``fit`` validates, sets the learned attributes (names ending in ``_``) and returns ``self``;
``simulate`` and ``predict`` before ``fit`` raise :class:`~ident.errors.NotFittedError`.
Inference is plain numpy; torch is imported only by ``NarxModel.fit``.
"""

from __future__ import annotations

import dataclasses
import time
from typing import Sequence

import numpy as np

from evtorque.ident import network
from evtorque.ident.data import IdentData, as_dataset_list
from evtorque.ident.derived import FRICTION, OMEGA, SOURCES, SPEED, derived_spec, limit_spec
from evtorque.ident.errors import IdentError, NotFittedError
from evtorque.ident.network import NetParams
from evtorque.ident.regressors import (
    Orders,
    Scaler,
    check_length,
    initial_history,
    input_regressors,
    output_regressors,
)


# Training rows (samples with a complete regressor window, over all training datasets) needed per
# fitted parameter. Fewer make a fit that reproduces its data and nothing else (10 rows for 287
# parameters fitted "100 %"). Ten per parameter is the classic rule of thumb for networks (Baum &
# Haussler 1989, "What size net gives valid generalization?", Neural Computation 1(1): about W/eps
# examples for W weights and error rate eps; eps = 0.1 gives 10 W); the default model of the paper's inputs (287
# parameters) has 59,000 rows on the default lap, about 200 per parameter.
MIN_ROWS_PER_PARAM = 10


class RegressorModel:
    """What ARX and NARX share: orders, normalisation, regressors and numpy inference.

    ``envelope_`` (a `ident.derived.TorqueEnvelope` or None) is the torque envelope of the car the
    model is of: not learned from the data but set by whoever knows the car (`evtorque train`, from
    the datasets' vehicle) and saved with the model; `ident.metrics.evaluate_model` checks the free
    run against it. ``data_ranges_`` ({channel: (min, max)} of the measured inputs and the output
    over the training data, physical units; None for a model saved before it was recorded) says
    where the model has seen data (the FMU's variable ranges, `ident.fmu`).
    """

    kind = "base"
    envelope_ = None
    data_ranges_ = None
    omega_from_speed_radps_per_mps = None  # see ArxModel

    def as_modelled(self, data: IdentData) -> IdentData:
        """The data as the model reads them: with ``omega_from_speed_radps_per_mps`` the motor
        speed is the vehicle speed times that reduction (a rolling wheel), whatever the data's
        motor-speed channel holds; else the data themselves. Every entry point (fit, simulate,
        predict, the exported C and FMU) reads its inputs so."""
        k = self.omega_from_speed_radps_per_mps
        if k is None:
            return data
        names = _speed_channels(data, "the motor speed taken from the vehicle speed needs")
        u = data.u.copy()
        u[:, names.index(OMEGA)] = u[:, names.index(SPEED)] * float(k)
        return dataclasses.replace(data, u=u)

    def _planned_params(self, orders: Orders) -> int:
        """Parameters a fit with these orders will have (offset + linear part)."""
        return 1 + orders.n_regressors

    def size_for(self, n_inputs: int) -> tuple[Orders, int]:
        """The orders and the number of fitted parameters of a fit on data of `n_inputs` channels
        (measured and derived), before any data are read: a fit needs every experiment longer
        than ``orders.window`` and `MIN_ROWS_PER_PARAM` rows per parameter after the windows.

        Raises
        ------
        IdentError
            Bad orders or hyperparameters.
        """
        self._check_hyperparameters()
        orders = Orders.from_spec(self.na, self.nb, self.nk, n_inputs)
        return orders, self._planned_params(orders)

    def check_params(self, n_inputs: int) -> "RegressorModel":
        """Check the hyperparameters and the orders for `n_inputs` input channels as `fit` will,
        before there is data; returns self.

        Raises
        ------
        IdentError
            The first hyperparameter that is not what `fit` takes.
        """
        self._check_hyperparameters()
        Orders.from_spec(self.na, self.nb, self.nk, n_inputs)
        return self

    def _check_hyperparameters(self) -> None:
        """Hyperparameters beside the orders (the motor speed's source here)."""
        k = self.omega_from_speed_radps_per_mps
        if k is not None and (isinstance(k, bool) or not isinstance(k, (int, float, np.floating))
                              or not (np.isfinite(k) and k > 0)):
            raise IdentError(f"omega_from_speed_radps_per_mps: got {k!r}; expected None or a reduction > 0, "
                             "rad/s per m/s")

    def _check_fitted(self, action: str) -> None:
        if not hasattr(self, "params_"):
            raise NotFittedError(
                f"{type(self).__name__} is not fitted; call fit(datasets) (or load_model) before "
                f"{action}"
            )

    def _check_data(self, data: IdentData, argname: str = "data") -> IdentData:
        if not isinstance(data, IdentData):
            raise IdentError(f"{argname}: got {type(data).__name__}; expected an IdentData")
        if data.input_names != self.input_names_ or data.output_name != self.output_name_:
            raise IdentError(
                f"{argname} '{data.name}': channels {list(data.input_names)} -> "
                f"{data.output_name}; expected {list(self.input_names_)} -> {self.output_name_} "
                "as in the training data"
            )
        if not np.isclose(data.sample_time_s, self.sample_time_s_, rtol=1e-9, atol=0.0):
            raise IdentError(
                f"{argname} '{data.name}': sample_time_s={data.sample_time_s:g}; expected "
                f"{self.sample_time_s_:g} as in the training data"
            )
        check_length(data, self.orders_)
        return self.as_modelled(data)

    @property
    def feature_names_(self) -> tuple[str, ...]:
        """The model's input channels: the measured ones, then the derived ones (`ident.derived`)."""
        return tuple(self.input_names_) + tuple(derived_spec(self.derived))

    def _features(self, data: IdentData) -> IdentData:
        """The data with the derived inputs appended as channels (the data itself without any)."""
        spec = derived_spec(self.derived)
        if not spec:
            return data
        names = _speed_channels(data, f"the derived inputs {sorted(spec)} need")
        omega, vx = (data.u[:, names.index(c)] for c in SOURCES)
        extra = [d.values(omega, vx)[:, None] for d in spec.values()]
        return dataclasses.replace(data, u=np.concatenate([data.u, *extra], axis=1), input_names=names + tuple(spec))

    @property
    def held_envelope_(self):
        """The torque envelope the output is held within: ``envelope_`` where the model holds its
        output (``hold_envelope``, a NARX's hyperparameter), else None."""
        return self.envelope_ if getattr(self, "hold_envelope", False) else None

    def _bounds(self, data: IdentData, envelope: bool = False):
        """The normalised output limits (lo, hi) over the simulated samples, or None: the output
        limit (the tyres'), and with `envelope` the car's torque envelope where the model holds its
        output within it (``hold_envelope``)."""
        spec = limit_spec(getattr(self, "output_limit", None))
        env = self.held_envelope_ if envelope else None
        if spec is None and env is None:
            return None
        names = tuple(data.input_names)
        rows = data.u[self.orders_.window - 1:]  # the sample before the first simulated one: its acceleration
        lo, hi = np.full(len(rows) - 1, -np.inf), np.full(len(rows) - 1, np.inf)
        if spec is not None:
            if FRICTION not in names or SPEED not in names:
                raise IdentError(f"dataset '{data.name}': the output limit needs the channels {FRICTION} and {SPEED}; "
                                 f"got {list(names)}")
            lo, hi = spec.bounds_of(rows[:, names.index(FRICTION)], rows[:, names.index(SPEED)], self.sample_time_s_)
        if env is not None:
            if OMEGA not in names:
                raise IdentError(f"dataset '{data.name}': holding the output within the torque envelope needs the "
                                 f"channel {OMEGA}; got {list(names)}")
            limit = env.limit_nm(rows[1:, names.index(OMEGA)])
            lo, hi = np.maximum(lo, -limit), np.minimum(hi, limit)
        s = self.scaler_
        return (lo - s.y_mean) / s.y_std, (hi - s.y_mean) / s.y_std

    def _derived_params(self) -> dict | None:
        spec = derived_spec(self.derived)
        return {k: v.as_dict() for k, v in spec.items()} or None

    def _normalised(self, data: IdentData):
        """(input regressors, normalised output) of one checked dataset."""
        u_n = self.scaler_.u(self._features(data).u)
        y_n = self.scaler_.y(data.y)
        return input_regressors(u_n, self.orders_), y_n

    def _setup(self, datasets, argname: str) -> list[IdentData]:
        items = [self.as_modelled(d) for d in as_dataset_list(datasets, argname)]
        features = [self._features(d) for d in items]
        self.orders_ = Orders.from_spec(self.na, self.nb, self.nk, features[0].n_inputs)
        for d in items:
            check_length(d, self.orders_)
        rows = sum(d.n_samples - self.orders_.window for d in items)
        params = self._planned_params(self.orders_)
        if rows < MIN_ROWS_PER_PARAM * params:
            raise IdentError(
                f"{argname}: {rows} training rows for {params} parameters ({self.kind}, "
                f"{self.orders_.describe()}); expected at least {MIN_ROWS_PER_PARAM} per parameter "
                f"({MIN_ROWS_PER_PARAM * params} rows: longer or more datasets, or a smaller model)"
            )
        self.input_names_ = items[0].input_names
        self.output_name_ = items[0].output_name
        self.sample_time_s_ = items[0].sample_time_s
        self.scaler_ = Scaler.from_datasets(features)
        self.data_ranges_ = _data_ranges(items)
        return items

    @property
    def window_(self) -> int:
        """Leading samples of every dataset that serve as initial conditions."""
        self._check_fitted("window_")
        return self.orders_.window

    @property
    def n_params_(self) -> int:
        self._check_fitted("n_params_")
        return self.params_.n_params

    def simulate(self, data: IdentData, envelope: bool = True) -> np.ndarray:
        """Free-run simulation: the model's own past outputs are fed back.

        Parameters
        ----------
        data : IdentData
            Inputs to simulate with; its first ``window_`` measured outputs are the initial
            conditions.
        envelope : bool, optional
            Hold the output within the car's torque envelope where the model does
            (``hold_envelope``; the network's own output is fed back either way); False: the
            network's own output (what `ident.metrics.envelope_figures` checks).

        Returns
        -------
        array of shape (n_samples,)
            Simulated output in physical units; the first ``window_`` samples are the
            measured initial conditions.
        """
        self._check_fitted("simulate")
        data = self._check_data(data)
        xu, y_n = self._normalised(data)
        w = self.orders_.window
        out = np.empty(data.n_samples)
        out[:w] = data.y[:w]
        sim = network.free_run(self.params_, xu, initial_history(y_n, self.orders_), self._bounds(data, envelope))
        out[w:] = self.scaler_.y_inverse(sim)
        return out

    def predict(self, data: IdentData, k: int = 1) -> np.ndarray:
        """k-step-ahead prediction from measured outputs up to t-k (k=1: one-step).

        Parameters
        ----------
        data : IdentData
        k : int, optional
            Prediction horizon in samples, >= 1.

        Returns
        -------
        array of shape (n_samples,)
            Predicted output in physical units (held as by `simulate`); the first ``window_``
            samples are the measured initial conditions.
        """
        self._check_fitted("predict")
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 1:
            raise IdentError(f"k: got {k!r}; expected an integer >= 1")
        data = self._check_data(data)
        xu, y_n = self._normalised(data)
        w = self.orders_.window
        out = np.empty(data.n_samples)
        out[:w] = data.y[:w]
        out[w:] = self.scaler_.y_inverse(network.k_step(self.params_, xu, y_n, int(k), self._bounds(data, True)))
        return out

    def structure(self) -> dict:
        """Model structure for metrics.json and the model file."""
        self._check_fitted("structure")
        return {
            "kind": self.kind,
            "inputs": list(self.input_names_),
            "derived_inputs": self._derived_params(),
            "omega_from_speed_radps_per_mps": self.omega_from_speed_radps_per_mps,
            "output_limit": _limit_params(getattr(self, "output_limit", None)),
            "held_within_envelope": None if self.held_envelope_ is None else self.held_envelope_.as_dict(),
            "output": self.output_name_,
            "sample_time_s": self.sample_time_s_,
            **self.orders_.as_dict(),
            "window": self.orders_.window,
            "units": self.params_.units,
            "n_params": self.n_params_,
        }


def _speed_channels(data: IdentData, what: str) -> tuple[str, ...]:
    """The data's channel names, checked to hold both speeds (`ident.derived.SOURCES`); `what`
    says who needs them in the IdentError."""
    names = tuple(data.input_names)
    if not set(SOURCES) <= set(names):
        raise IdentError(f"dataset '{data.name}': {what} the channels {list(SOURCES)}; got {list(names)}")
    return names


def _solve_arx_least_squares(x: np.ndarray, target: np.ndarray) -> tuple[float, np.ndarray]:
    """Least-squares offset and linear coefficients of ``target ~ offset + x @ linear``.

    Regressors are z-scores, so a relative singular-value cut-off is meaningful: directions
    below it (e.g. motor speed and vehicle speed, proportional up to tyre slip) get the
    minimum-norm solution instead of huge cancelling coefficients.
    """
    design = np.concatenate([np.ones((x.shape[0], 1)), x], axis=1)
    coef = np.linalg.lstsq(design, target, rcond=1e-10)[0]
    return float(coef[0]), coef[1:]


def _stacked_rows(model: RegressorModel, datasets: Sequence[IdentData]):
    """Full regressor rows and targets of every dataset, rows stacked (never the samples)."""
    xs, ts = [], []
    for d in datasets:
        xu, y_n = model._normalised(d)
        xs.append(np.concatenate([output_regressors(y_n, model.orders_), xu], axis=1))
        ts.append(y_n[model.orders_.window :])
    return np.concatenate(xs, axis=0), np.concatenate(ts)


class ArxModel(RegressorModel):
    """Linear ARX model ``A(q) y(t) = B(q) u(t - nk) + offset``, least squares.

    Parameters
    ----------
    na : int
        Number of past outputs, >= 1.
    nb : int or sequence of int
        Lagged samples per input (one value for all inputs or one per input), >= 1.
    nk : int or sequence of int
        Input delay in samples per input, >= 0.
    derived : dict or None
        Derived inputs the model computes from its measured ones (`ident.derived`):
        ``{"full_pedal_nm": constants}``; they follow the measured inputs in ``nb`` and ``nk``.
    omega_from_speed_radps_per_mps : float or None
        Read the motor-speed input as the vehicle speed times this reduction (gear ratio over
        the wheel's rolling radius), whatever the data's motor-speed channel holds
        (`as_modelled`): a model for a car whose logs have no motor-speed channel, or trained on
        simulation whose motor speed carries the tyres' slip (and with it the moment). None: the
        channel as it is.

    Attributes
    ----------
    a_ : array of shape (na + 1,)
        A polynomial ``[1, a_1, ..., a_na]`` in physical units.
    b_ : list of arrays of shape (nb_j,)
        B polynomial of every input: coefficients of ``u_j(t-nk_j), u_j(t-nk_j-1), ...``.
    offset_ : float
        Constant term in output units.
    params_, scaler_, orders_ : the normalised map, normalisation and orders.
    """

    kind = "arx"

    def __init__(self, *, na=2, nb=2, nk=0, derived=None, omega_from_speed_radps_per_mps=None):
        self.na = na
        self.nb = nb
        self.nk = nk
        self.derived = derived
        self.omega_from_speed_radps_per_mps = omega_from_speed_radps_per_mps

    def get_params(self) -> dict:
        """Hyperparameters as given to the constructor (derived inputs as plain dicts)."""
        return {"na": self.na, "nb": self.nb, "nk": self.nk, "derived": self._derived_params(),
                "omega_from_speed_radps_per_mps": self.omega_from_speed_radps_per_mps}

    def fit(self, datasets: IdentData | Sequence[IdentData]) -> "ArxModel":
        """Least-squares fit of the one-step prediction error on all training datasets.

        Raises
        ------
        IdentError
            Bad orders, data shorter than the regressor window or constant channels.
        """
        self._check_hyperparameters()
        items = self._setup(datasets, "datasets")
        t0 = time.perf_counter()
        x, target = _stacked_rows(self, items)
        offset, linear = _solve_arx_least_squares(x, target)
        d = self.orders_.n_regressors
        self.params_ = NetParams(offset, linear, np.zeros((d, 0)), np.zeros(0), np.zeros(0))
        self._set_polynomials()
        self.fit_wall_s_ = time.perf_counter() - t0
        return self

    def _set_polynomials(self) -> None:
        """Physical-unit polynomials from the normalised map."""
        s, na = self.scaler_, self.orders_.na
        alpha = self.params_.linear[:na]
        beta = self.params_.linear[na:]
        self.a_ = np.concatenate([[1.0], -alpha])
        self.b_ = []
        offset = s.y_mean * (1.0 - alpha.sum()) + s.y_std * self.params_.offset
        pos = 0
        for j, nb in enumerate(self.orders_.nb):
            gain = beta[pos : pos + nb] * s.y_std / s.u_std[j]
            self.b_.append(gain)
            offset -= gain.sum() * s.u_mean[j]
            pos += nb
        self.offset_ = float(offset)


class NarxModel(RegressorModel):
    """NARX model: offset + linear function + single-hidden-layer sigmoid network in parallel.

    The structure of MATLAB's ``idnlarx`` with ``idSigmoidNetwork``. Training (torch, CPU,
    Levenberg-Marquardt; see :mod:`ident.training` for why each step is as it is):

    1. initial weights: the best of ``init_draws`` random hidden layers, with offset, linear part
       and output weights solved by least squares (``init_draws=0``: the ARX fit and zero output
       weights, so the untrained NARX is the ARX model);
    2. one-step (series-parallel) stage, ``one_step_iters`` iterations; with
       ``one_step_feedback=False`` the weights on the past outputs stay at zero here, so the
       one-step model is also a stable free-run model; with ``restarts > 1`` steps 1-2 run from
       several seeds and the best on the validation data goes on;
    3. free-run stages: the simulation error over windows of ``horizons[k]`` samples that start
       from measured outputs, ``free_run_iters[k]`` iterations each.

    Every ``check_every`` free-run iterations the free-run fit on the validation datasets (the
    training datasets if none are given) is computed; the best weights are kept and training
    stops after ``patience`` checks without improvement. The same data and ``seed`` give the same
    weights, bit for bit.

    Parameters
    ----------
    na, nb, nk : orders, as for :class:`ArxModel`.
    units : int
        Hidden sigmoid units, >= 1 (the paper: 10).
    seed : int
        Seed of the hidden-layer initialisation, >= 0.
    one_step_iters : int
        Iterations of the one-step stage, >= 0.
    horizons : sequence of int
        Window lengths of the free-run stages in samples, each >= 1; empty: no free-run stage.
    free_run_iters : int or sequence of int
        Iterations per free-run stage (one value for all or one per horizon), >= 0.
    check_every : int
        Iterations between two checks of the validation free-run fit, >= 1.
    patience : int
        Checks without improvement after which training stops, >= 1.
    weight_decay : float
        L2 penalty on the hidden and output weights (normalised units), >= 0.
    init_draws : int
        Random hidden layers tried for the initial weights, >= 0.
    one_step_feedback : bool
        Train the one-step stage with the past outputs as regressors (classic series-parallel).
    batches : int
        Interleaved subsets of the rows that the one-step iterations use in turn, >= 1 (a step
        is accepted only if the loss over all rows falls).
    restarts : int
        Initialisations (seeds drawn from ``seed``) that each get the one-step stage; the
        free-run stages continue from the one with the best selection free-run fit (see select_with_train), >= 1.
    n_threads : int
        Torch intra-op threads during fit (1 or 2 on these machines); restored afterwards.
    batch_rows : int or None
        Most rows in one batch of the one-step stage: larger data get more ``batches`` (None: no
        limit). Each iteration then costs the same however much data there is.
    screen_iters : int
        With ``restarts > 1``: one-step iterations every start gets; only the best start (by the
        selection fit) goes on to ``one_step_iters`` (0: every start gets them all).
    window_samples : int or None
        Most samples the windows of one free-run stage hold: on larger data half of them are
        the windows where the model's free run is worst, the other half evenly spaced over the
        rest, chosen anew at every check (None: every window).
    derived, omega_from_speed_radps_per_mps
        As for :class:`ArxModel`.
    output_limit : dict or None
        ``{"tyre_limit_nm": {constants of the car}}``: the output is held at the tyres' limit
        at the ``road_friction`` and ``vx_mps`` inputs and the acceleration (the backward
        difference of vx) inside the recursion, in training and simulation alike, the uncut
        output fed back (`ident.derived.TyreLimit`); None: no limit.
    hold_envelope : bool
        Hold the simulated and predicted output within the car's torque envelope,
        +-min(T_peak, P_max / |omega|) at the ``omega_radps`` input (``envelope_``, set by whoever
        knows the car, as `evtorque train` does; nothing without it), the network's own output fed
        back. The motor gives no more, and a projection onto an interval that holds the true
        moment never moves an output away from it. Training, the choice among restarts and
        checkpoints and the envelope figures of `ident.metrics` see the network's own output, so
        a model that leaves the envelope is still chosen against and still reported.
    select_with_train : bool
        Choose among restarts and checkpoints by the mean free-run fit over the validation
        *and* the training experiments (each counts once; the stretches cut from one dataset,
        IdentData ``group``, count once together), not the validation ones alone.
        Validation cycles rarely reach every regime of a training lap (full-pedal launches at
        the motor's maximum moment, say); a weight set whose free run oscillates there must
        not win on validation data that never go there. Measured on rwd_loop seed 0 with the
        Artemis-style validation cycles and 3 restarts: validation-only selection picked
        weights whose lap free run oscillated in one kick-down launch (lap 97.5 %, 66 Nm
        maximum error; validation 98.7-98.9 %); with the lap counted, lap 98.3 %, 6.3 Nm
        (validation 98.0-98.4 %). With 5 restarts both chose the same weights.

    Attributes
    ----------
    params_, scaler_, orders_ : the normalised map, normalisation and orders.
    arx_params_ : NetParams
        The ARX least-squares map of the same orders.
    history_ : dict
        Training log: losses per iteration, validation fits per check, the best check, wall
        times.
    """

    kind = "narx"

    def __init__(
        self,
        *,
        na=2,
        nb=2,
        nk=0,
        units=10,
        seed=0,
        one_step_iters=300,
        horizons=(20, 100),
        free_run_iters=150,
        check_every=20,
        patience=5,
        weight_decay=0.0,
        init_draws=30,
        one_step_feedback=False,
        batches=1,
        restarts=1,
        n_threads=1,
        select_with_train=True,
        batch_rows=None,
        screen_iters=0,
        window_samples=None,
        derived=None,
        output_limit=None,
        hold_envelope=False,
        omega_from_speed_radps_per_mps=None,
    ):
        self.na = na
        self.nb = nb
        self.nk = nk
        self.units = units
        self.seed = seed
        self.one_step_iters = one_step_iters
        self.horizons = horizons
        self.free_run_iters = free_run_iters
        self.check_every = check_every
        self.patience = patience
        self.weight_decay = weight_decay
        self.init_draws = init_draws
        self.one_step_feedback = one_step_feedback
        self.batches = batches
        self.restarts = restarts
        self.n_threads = n_threads
        self.select_with_train = select_with_train
        self.batch_rows = batch_rows
        self.screen_iters = screen_iters
        self.window_samples = window_samples
        self.derived = derived
        self.output_limit = output_limit
        self.hold_envelope = hold_envelope
        self.omega_from_speed_radps_per_mps = omega_from_speed_radps_per_mps

    def size_for(self, n_inputs: int) -> tuple[Orders, int]:
        self._check_hyperparameters()
        return super().size_for(n_inputs)

    def _planned_params(self, orders: Orders) -> int:
        """Offset + linear part + hidden layer (weights and biases) + output weights."""
        d = orders.n_regressors
        return 1 + d + int(self.units) * (d + 2)

    def get_params(self) -> dict:
        """Hyperparameters as given to the constructor (sequences as lists)."""
        iters = self.free_run_iters
        return {
            "na": self.na,
            "nb": self.nb if np.ndim(self.nb) == 0 else list(self.nb),
            "nk": self.nk if np.ndim(self.nk) == 0 else list(self.nk),
            "units": self.units,
            "seed": self.seed,
            "one_step_iters": self.one_step_iters,
            "horizons": list(self.horizons),
            "free_run_iters": iters if np.ndim(iters) == 0 else list(iters),
            "check_every": self.check_every,
            "patience": self.patience,
            "weight_decay": self.weight_decay,
            "init_draws": self.init_draws,
            "one_step_feedback": self.one_step_feedback,
            "batches": self.batches,
            "restarts": self.restarts,
            "n_threads": self.n_threads,
            "select_with_train": self.select_with_train,
            "batch_rows": self.batch_rows,
            "screen_iters": self.screen_iters,
            "window_samples": self.window_samples,
            "derived": self._derived_params(),
            "output_limit": _limit_params(self.output_limit),
            "hold_envelope": self.hold_envelope,
            "omega_from_speed_radps_per_mps": self.omega_from_speed_radps_per_mps,
        }

    def _check_hyperparameters(self) -> None:
        def is_count(v, low):
            return not isinstance(v, bool) and isinstance(v, (int, np.integer)) and v >= low

        for name, low in (("units", 1), ("seed", 0), ("one_step_iters", 0), ("check_every", 1),
                          ("patience", 1), ("init_draws", 0), ("batches", 1), ("restarts", 1),
                          ("n_threads", 1)):
            v = getattr(self, name)
            if not is_count(v, low):
                raise IdentError(f"{name}: got {v!r}; expected an integer >= {low}")
        try:
            hs = list(self.horizons)
        except TypeError:
            hs = None
        if hs is None or not all(is_count(h, 1) for h in hs):
            raise IdentError(f"horizons: got {self.horizons!r}; expected a sequence of integers "
                             ">= 1")
        iters = self.free_run_iters
        if np.ndim(iters) == 0:
            if not is_count(iters, 0):
                raise IdentError(f"free_run_iters: got {iters!r}; expected an integer >= 0")
        elif len(list(iters)) != len(hs) or not all(is_count(i, 0) for i in iters):
            raise IdentError(
                f"free_run_iters: got {list(iters)!r}; expected one integer >= 0 or one per "
                f"horizon ({len(hs)})"
            )
        if not is_count(self.screen_iters, 0):
            raise IdentError(f"screen_iters: got {self.screen_iters!r}; expected an integer >= 0")
        for name in ("batch_rows", "window_samples"):
            v = getattr(self, name)
            if v is not None and not is_count(v, 1):
                raise IdentError(f"{name}: got {v!r}; expected None or an integer >= 1")
        super()._check_hyperparameters()
        for name in ("one_step_feedback", "select_with_train", "hold_envelope"):
            if not isinstance(getattr(self, name), (bool, np.bool_)):
                raise IdentError(f"{name}: got {getattr(self, name)!r}; expected a bool")
        wd = self.weight_decay
        if isinstance(wd, bool) or not isinstance(wd, (int, float)) or not (
                np.isfinite(wd) and wd >= 0):
            raise IdentError(f"weight_decay: got {wd!r}; expected a number >= 0")

    def fit(
        self,
        datasets: IdentData | Sequence[IdentData],
        validation: IdentData | Sequence[IdentData] | None = None,
    ) -> "NarxModel":
        """Train on one or several datasets; early stopping on the free-run fit (see select_with_train).

        Parameters
        ----------
        datasets : IdentData or sequence of IdentData
            Training experiments (never joined into one sequence).
        validation : IdentData or sequence of IdentData, optional
            Experiments whose free-run fit selects the weights; default: the training ones.

        Every validation check (one-step restarts, free-run windows) is logged (INFO, the logger
        of `ident.training`), every iteration as progress.

        Raises
        ------
        IdentError
            Bad hyperparameters or data (see :class:`ArxModel`); validation data with other
            channels or shorter than the regressor window.
        """
        self._check_hyperparameters()
        items = self._setup(datasets, "datasets")
        val_items = items if validation is None else as_dataset_list(validation, "validation")
        val_items = [self._check_data(d, "validation") for d in val_items]

        from evtorque.ident import training  # torch is needed for training only

        t0 = time.perf_counter()
        x, target = _stacked_rows(self, items)
        offset, linear = _solve_arx_least_squares(x, target)
        d = self.orders_.n_regressors
        self.arx_params_ = NetParams(offset, linear, np.zeros((d, 0)), np.zeros(0), np.zeros(0))
        train_seqs = [(*self._normalised(it), self._bounds(it)) for it in items]
        val_seqs = [(*self._normalised(it), self._bounds(it)) for it in val_items]
        val_groups = _groups(val_items)
        if self.select_with_train and validation is not None:
            val_seqs = val_seqs + train_seqs
            val_groups = _groups(val_items + items)
        rows = (x, target, None)
        if train_seqs[0][2] is not None:  # the output limits of the stacked rows
            bounds = tuple(np.concatenate([sq[2][k] for sq in train_seqs]) for k in (0, 1))
            # the one-step stage leaves out the rows whose past outputs were held at the limit:
            # the model feeds back its uncut output, which the data do not have there
            keep = ~np.concatenate([_after_held(sq[1], sq[2], self.orders_) for sq in train_seqs])
            rows = (x[keep], target[keep], tuple(b[keep] for b in bounds))
        self.params_, self.history_ = training.train_narx(
            self.arx_params_,
            rows=rows,
            train_seqs=train_seqs,
            val_seqs=val_seqs,
            val_groups=val_groups,
            orders=self.orders_,
            config=self.get_params(),
        )
        self.fit_wall_s_ = time.perf_counter() - t0
        return self


def _after_held(y_n, bounds, orders) -> np.ndarray:
    """The rows (samples window..) whose past outputs include a measured one held at the output
    limit (within 0.1 % of the limits' span: on a dry road 0.7 Nm, on ice 0.06 Nm; the laps'
    traction control stays within 0.03 Nm of the tyres' limit on ice, 0.11 Nm on snow).

    Measured on rwd_loop dry + snow, tested on a wet and an icy lap, seeds 0-4: the largest error
    on the wet lap 2.9-5.8 Nm instead of 2.9-13.2 Nm (at a launch's exit from the limit), the
    icy lap's fit 98.5-99.1 % as before (issue 18)."""
    w, na = orders.window, orders.na
    lo, hi = bounds
    y = y_n[w:]
    tol = 1e-3 * (hi - lo)
    held = np.zeros(len(y_n), dtype=bool)
    held[w:] = (y >= hi - tol) | (y <= lo + tol)
    out = np.zeros(len(y), dtype=bool)
    for i in range(1, na + 1):
        out |= held[w - i:len(y_n) - i]
    return out


def _data_ranges(items: Sequence[IdentData]) -> dict[str, tuple[float, float]]:
    """{channel: (min, max)} of the measured inputs and the output over the datasets."""
    u = np.concatenate([d.u for d in items], axis=0)
    y = np.concatenate([d.y for d in items])
    names = [*items[0].input_names, items[0].output_name]
    cols = [u[:, j] for j in range(u.shape[1])] + [y]
    return {n: (float(np.min(c)), float(np.max(c))) for n, c in zip(names, cols)}


def _limit_params(limit) -> dict | None:
    spec = limit_spec(limit)
    return None if spec is None else {next(iter(limit)): spec.as_dict()}


def _groups(items) -> list[int]:
    """Per experiment, the index of its group: experiments cut from one dataset (``group``) share
    one; every other experiment is its own."""
    index: dict = {}
    return [index.setdefault(("group", it.group) if it.group is not None else ("own", k), len(index))
            for k, it in enumerate(items)]
