"""NARX training in torch (CPU, float64): Levenberg-Marquardt on the one-step error, then on the
free-run simulation error over windows of growing length.

Only :meth:`ident.models.NarxModel.fit` imports this module; inference needs no torch.

Choices, each measured on the project's BEV lap (50,000 samples) against the alternatives:

- Levenberg-Marquardt (also MATLAB's ``nlarx`` search method) instead of L-BFGS or Adam: the
  model has a few hundred parameters and tens of thousands of residuals, and LM reached in 100
  iterations a one-step loss that L-BFGS needed 1,500 for.
- Initial hidden layer: the best of ``init_draws`` random layers (units centred on training
  regressors) with the offset, linear part and output weights solved by least squares; the
  one-step loss starts 4x and ends (after 100 LM iterations) 16x lower than from the ARX fit with
  zero output weights.
- One-step stage without output feedback (``one_step_feedback=False``): the weights on the past
  outputs are held at zero, so the one-step model is a stable NFIR model whose one-step error
  *is* its free-run error. The classic series-parallel fit from the ARX initial guess leans on
  y(t-1), fits one step well and then diverges in free run (83-88 % fit on the lap); the free-run
  stages then add the feedback gradually and stably.
- Free-run Jacobian by forward sensitivities through the output feedback, batched over windows
  that start from measured outputs (multiple shooting); the windows grow stage by stage.
- ``batches``: every LM iteration of the one-step stage builds its step from one of that many
  interleaved subsets of the rows, in turn, and accepts it only if the loss over all rows falls;
  with 2 the stage runs twice as fast to the same loss. (The free-run stages always use all
  windows: there, steps built on half of the windows stalled on the other half.)
"""

from __future__ import annotations

import logging
import math
import time

import numpy as np
import torch

from evtorque.ident import network
from evtorque.ident.network import NetParams
from evtorque.ident.regressors import Orders, initial_history

_log = logging.getLogger(__name__)

_DTYPE = torch.float64


class _Layout:
    """Where each weight lives in the flat parameter vector theta."""

    def __init__(self, d: int, units: int):
        self.d, self.units = d, units
        self.sizes = [1, d, d * units, units, units]  # offset, linear, W, b, a
        self.stops = np.cumsum(self.sizes).tolist()
        self.n = self.stops[-1]

    def pack(self, p: NetParams) -> torch.Tensor:
        parts = [np.array([p.offset]), p.linear, p.hidden_weight.reshape(-1), p.hidden_bias,
                 p.output_weight]
        return torch.tensor(np.concatenate(parts), dtype=_DTYPE)

    def unpack(self, theta: torch.Tensor):
        c, l, w, b, a = torch.split(theta, self.sizes)
        return c[0], l, w.reshape(self.d, self.units), b, a

    def params(self, theta: torch.Tensor) -> NetParams:
        c, l, w, b, a = (t.detach().numpy().copy() for t in self.unpack(theta))
        return NetParams(float(c), l, w, b, a)

    def regularised(self) -> torch.Tensor:
        """Mask of the weights the L2 penalty acts on (hidden and output weights)."""
        m = torch.zeros(self.n, dtype=_DTYPE)
        m[self.stops[1] : self.stops[2]] = 1.0
        m[self.stops[3] : self.stops[4]] = 1.0
        return m

    def feedback_free(self, na: int) -> torch.Tensor:
        """Mask (1 = trainable) that freezes every weight acting on the past outputs."""
        m = torch.ones(self.n, dtype=_DTYPE)
        m[1 : 1 + na] = 0.0
        w = m[self.stops[1] : self.stops[2]].view(self.d, self.units)
        w[:na] = 0.0
        return m


# ------------------------------------------------------------------ one-step (series-parallel)
def _fill_direct(out: torch.Tensor, lay: _Layout, x: torch.Tensor, s: torch.Tensor,
                 g: torch.Tensor) -> None:
    """Write d y / d theta at fixed regressors x into ``out`` (rows, P), without temporaries."""
    st = lay.stops
    out[:, 0] = 1.0
    out[:, st[0] : st[1]] = x
    torch.mul(x[:, :, None], g[:, None, :], out=out[:, st[1] : st[2]].view(-1, lay.d, lay.units))
    out[:, st[2] : st[3]] = g
    out[:, st[3] : st[4]] = s


def _one_step(theta, lay: _Layout, x: torch.Tensor, jac: bool, buffer: torch.Tensor | None = None,
              bounds=None):
    """Outputs at fixed regressors x and optionally the Jacobian (rows, P), written into
    ``buffer`` if given (the same one every iteration: a fresh array of 10^7 values each time
    costs its page faults again, about as much as filling it). ``bounds`` (lo, hi): the output
    limits of the rows; where an output is held at one its Jacobian row is zero."""
    c, l, w, b, a = lay.unpack(theta)
    s = torch.sigmoid(x @ w + b)
    y = c + x @ l + s @ a
    held = None
    if bounds is not None:
        held = (y < bounds[0]) | (y > bounds[1])
        y = torch.minimum(torch.maximum(y, bounds[0]), bounds[1])
    if not jac:
        return y, None
    j = buffer if buffer is not None else torch.empty(x.shape[0], lay.n, dtype=_DTYPE)
    _fill_direct(j, lay, x, s, a * s * (1.0 - s))
    if held is not None:
        j[held] = 0.0
    return y, j


# ------------------------------------------------------------------ free run over windows
def _free_run(theta, lay: _Layout, na: int, xu: torch.Tensor, y0: torch.Tensor, jac: bool,
              buffer: torch.Tensor | None = None, bounds=None):
    """Simulate windows xu (B, H, sum nb) from y0 (B, na): outputs (H, B) and optionally the
    Jacobian (H, B, P), time-major (the layout the recursion fills; LM needs rows, not an order).

    The Jacobian is the forward sensitivity S(t) = d y(t) / d theta, propagated through the
    feedback: S(t) = (d f / d theta)(t) + sum_i (d f / d y(t-i)) S(t-i), with S = 0 before the
    window (the initial conditions are measured). ``buffer``: where to write it, as for `_one_step`.
    ``bounds`` (lo, hi), each (H, B): the output limits; an output held at one has a zero
    Jacobian row (it no longer depends on the weights), while the uncut output and its
    sensitivity go on through the feedback (`ident.network.free_run`).
    """
    c, l, w, b, a = lay.unpack(theta)
    l_y, l_u, w_y, w_u = l[:na], l[na:], w[:na], w[na:]
    ext = c + xu @ l_u
    pre = xu @ w_u + b
    bsz, horizon = xu.shape[0], xu.shape[1]
    x = torch.empty(bsz, lay.d, dtype=_DTYPE)  # regressors of the current step
    x[:, :na] = y0
    ys = torch.empty(horizon, bsz, dtype=_DTYPE)
    jac_out = (buffer if buffer is not None else torch.empty(horizon, bsz, lay.n, dtype=_DTYPE)) if jac else None
    for t in range(horizon):
        hist = x[:, :na]
        s = torch.sigmoid(pre[:, t] + hist @ w_y)
        y = ext[:, t] + hist @ l_y + s @ a
        ys[t] = y
        if jac:
            g = a * s * (1.0 - s)
            x[:, na:] = xu[:, t]
            sens = jac_out[t]
            _fill_direct(sens, lay, x, s, g)
            gain = l_y + g @ w_y.T  # d y(t) / d y(t-i), (B, na)
            for i in range(1, min(na, t) + 1):
                sens.addcmul_(gain[:, i - 1 : i], jac_out[t - i])
        if na > 1:
            x[:, 1:na] = x[:, : na - 1].clone()
        x[:, 0] = y
    if bounds is not None:  # the cut outputs, after the recursion has used the uncut ones
        held = (ys < bounds[0]) | (ys > bounds[1])
        ys = torch.minimum(torch.maximum(ys, bounds[0]), bounds[1])
        if jac:
            jac_out[held] = 0.0
    return ys, jac_out


def _windows(seqs, orders: Orders, horizon: int):
    """Cut every training sequence into windows of ``horizon`` samples (the last one padded).

    Returns xu (B, H, sum nb), y0 (B, na), target (B, H), mask (B, H) tensors and the output
    limits (lo, hi), each (B, H), or None.
    """
    w, na = orders.window, orders.na
    xs, inits, targets, masks, los, his = [], [], [], [], [], []
    limited = any(sq[2] is not None for sq in seqs)
    for xu, y_n, bounds in seqs:
        m = xu.shape[0]
        for start in range(0, m, horizon):
            stop = min(start + horizon, m)
            k = stop - start
            x = np.zeros((horizon, xu.shape[1]))
            x[:k] = xu[start:stop]
            tgt = np.zeros(horizon)
            tgt[:k] = y_n[w + start : w + stop]
            mask = np.zeros(horizon)
            mask[:k] = 1.0
            s = w + start
            inits.append([y_n[s - i] for i in range(1, na + 1)])
            xs.append(x)
            targets.append(tgt)
            masks.append(mask)
            if limited:  # padded samples unbounded (their residuals are masked anyway)
                lo, hi = np.full(horizon, -np.inf), np.full(horizon, np.inf)
                if bounds is not None:
                    lo[:k], hi[:k] = bounds[0][start:stop], bounds[1][start:stop]
                los.append(lo)
                his.append(hi)
    t = lambda a: torch.tensor(np.asarray(a), dtype=_DTYPE)  # noqa: E731
    return t(xs), t(inits), t(targets), t(masks), ((t(los), t(his)) if limited else None)


def _pick_windows(theta, lay: "_Layout", na: int, wins, max_samples: int | None):
    """The windows a free-run stage trains on while the model is at ``theta``: all of them, or
    at most ``max_samples // horizon``: half of them those where its free run is worst now, the
    other half evenly spaced over the rest (the same every time for the same theta).

    Evenly spaced alone, a 40,000-sample budget over two laps (135,000 samples) left a full-pedal
    kick-down at 130 km/h out, where the free run of one start oscillated: dry lap 97.6 %, 22 Nm
    (rwd_loop dry + snow, seed 2; with every window 99.3 %, 3.2 Nm; issue 18)."""
    n, horizon = wins[0].shape[0], wins[0].shape[1]
    max_windows = max(1, int(max_samples) // horizon) if max_samples else n
    if n <= max_windows:
        return wins
    bounds = None if wins[4] is None else tuple(b.T.contiguous() for b in wins[4])
    y, _ = _free_run(theta, lay, na, wins[0], wins[1], False, None, bounds)
    err = (((y.T - wins[2]) * wins[3]) ** 2).sum(dim=1).numpy()
    finite = np.flatnonzero(np.isfinite(err))  # a window the model diverges in gives LM no step
    worst = finite[np.argsort(-err[finite], kind="stable")[: max_windows // 2]]
    rest = np.setdiff1d(finite, worst)
    if len(rest):
        rest = rest[np.unique(np.linspace(0, len(rest) - 1, max_windows - len(worst)).round().astype(int))]
    keep = torch.from_numpy(np.sort(np.concatenate([worst, rest])))
    limits = None if wins[4] is None else tuple(b[keep].contiguous() for b in wins[4])
    return (*(a[keep].contiguous() for a in wins[:4]), limits)


# ------------------------------------------------------------------ Levenberg-Marquardt
class _LM:
    """Levenberg-Marquardt with Marquardt's diagonal scaling and an adaptive damping.

    The residuals come in batches: an iteration builds the Gauss-Newton system from one batch,
    but a step is accepted only if it lowers the loss over all batches (a forward pass, cheap
    next to the Jacobian), so a step that suits one batch cannot wreck another.
    """

    def __init__(self, residuals, counts, decay: float, reg_mask: torch.Tensor,
                 free: torch.Tensor | None = None):
        self.residuals = residuals  # (theta, batch, jac) -> (r (N_k,), J (N_k, P) or None)
        self.counts = [float(c) for c in counts]  # valid residuals per batch
        self.decay = decay
        self.reg = reg_mask
        self.free = free  # 1 for the weights that may change, 0 for frozen ones
        self.mu = 1e-3
        self.current = None  # full loss at the last accepted theta

    def penalty(self, theta) -> float:
        return self.decay * float(((theta * self.reg) ** 2).sum())

    def full_loss(self, theta) -> float:
        sse = sum(float(r @ r) for r in (self.residuals(theta, k, False)[0]
                                         for k in range(len(self.counts))))
        return sse / sum(self.counts) + self.penalty(theta)

    def step(self, theta, batch: int):
        """One iteration on ``batch``; returns (theta, full loss, accepted)."""
        if self.current is None:
            self.current = self.full_loss(theta)
        base = self.current
        if not math.isfinite(base):
            return theta, base, False
        r, j = self.residuals(theta, batch, True)
        n = self.counts[batch]
        a = (j.T @ j) / n + self.decay * torch.diag(self.reg)
        g = (j.T @ r) / n + self.decay * self.reg * theta
        if self.free is not None:  # frozen weights: their rows and columns become identity
            keep = self.free[:, None] * self.free[None, :]
            a = a * keep + torch.diag(1.0 - self.free)
            g = g * self.free
        diag = torch.diagonal(a).clamp_min(1e-12)
        for _ in range(12):
            try:
                delta = torch.linalg.solve(a + self.mu * torch.diag(diag), -g)
            except RuntimeError:  # singular even with damping: damp more
                self.mu *= 10.0
                continue
            cand = theta + delta
            new = self.full_loss(cand)
            if math.isfinite(new) and new < base:
                self.mu = max(self.mu / 3.0, 1e-9)
                self.current = new
                return cand, new, True
            self.mu *= 10.0
            if self.mu > 1e10:
                break
        return theta, base, False


def _val_fit(p: NetParams, val_seqs, orders: Orders, groups=None) -> float:
    """Mean free-run fit (%) over the validation groups; -inf if a sequence diverges.

    ``groups``: the group index of every sequence (default: each its own). A group's fit is over
    all of its sequences together (stretches cut from one lap count once, as the lap would).
    """
    w = orders.window
    sims = network.free_run_many(p, [sq[0] for sq in val_seqs], [initial_history(sq[1], orders) for sq in val_seqs],
                                 [sq[2] for sq in val_seqs])
    groups = list(range(len(val_seqs))) if groups is None else list(groups)
    ys, errs = {}, {}
    for (_, y_n, _), sim, g in zip(val_seqs, sims, groups):
        if not np.isfinite(sim).all():
            return -math.inf
        ys.setdefault(g, []).append(y_n[w:])
        errs.setdefault(g, []).append(y_n[w:] - sim)
    fits = []
    for g in ys:
        y, err = np.concatenate(ys[g]), np.concatenate(errs[g])
        fits.append(100.0 * (1.0 - np.linalg.norm(err) / np.linalg.norm(y - y.mean())))
    return float(np.mean(fits))


def _initial_params(arx: NetParams, x: np.ndarray, target: np.ndarray, na: int, units: int,
                    seed: int, draws: int, feedback: bool) -> NetParams:
    """The starting weights of the one-step stage.

    ``draws == 0``: the ARX offset and linear part, random hidden units centred on training
    regressors and zero output weights (the untrained NARX is the ARX model). Otherwise the
    best of ``draws`` such random hidden layers, with offset, linear part and output weights
    solved by least squares for each (without the past outputs if not ``feedback``).
    """
    rng = np.random.default_rng(seed)
    n, d = x.shape

    def hidden(scale):
        w = rng.normal(0.0, scale / math.sqrt(d), size=(d, units))
        if not feedback:
            w[:na] = 0.0
        centres = x[rng.integers(0, n, size=units)]
        return w, -np.einsum("ud,du->u", centres, w)

    if draws == 0:
        w, b = hidden(2.0)
        lin = arx.linear.copy()
        if not feedback:
            lin[:na] = 0.0
        return NetParams(arx.offset, lin, w, b, np.zeros(units))
    lin_x = x if feedback else x[:, na:]
    best, best_sse = None, np.inf
    for k in range(draws):
        w, b = hidden((1.0, 2.0, 4.0)[k % 3])  # sharper and smoother units in turn
        design = np.concatenate([np.ones((n, 1)), lin_x, network.sigmoid(x @ w + b)], axis=1)
        coef = _least_squares(design, target)
        sse = float(np.sum((design @ coef - target) ** 2))
        if sse < best_sse:
            lin = coef[1 : 1 + lin_x.shape[1]]
            if not feedback:
                lin = np.concatenate([np.zeros(na), lin])
            best = NetParams(float(coef[0]), lin, w, b, coef[1 + lin_x.shape[1] :])
            best_sse = sse
    return best


def _least_squares(design: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Least-squares coefficients by the normal equations with a tiny ridge (1e-10 of the mean
    diagonal): the 30 draws of a start on 113k rows took 52 s with the SVD-based ``lstsq`` and
    take 4.5 s so (measured on the shared cores), and initial weights need no more accuracy."""
    gram = design.T @ design
    ridge = 1e-10 * float(np.mean(np.diag(gram))) + 1e-300
    return np.linalg.solve(gram + ridge * np.eye(gram.shape[0]), design.T @ target)


def train_narx(arx: NetParams, rows, train_seqs, val_seqs, orders: Orders, config: dict, val_groups=None):
    """Train the NARX map.

    Parameters
    ----------
    arx : NetParams
        ARX least-squares map (no hidden units); the initial linear part if ``init_draws`` is 0.
    rows : (array of shape (n_rows, n_regressors), array of shape (n_rows,), bounds)
        One-step regressor rows and targets of all training datasets (normalised), and their
        output limits (lo, hi) or None.
    train_seqs, val_seqs : list of (input regressors, normalised output, bounds)
        Per-dataset sequences for the free-run stages and the validation checks, with their
        output limits (lo, hi) over the simulated samples, or None.
    val_groups : list of int, optional
        The group of every validation sequence (`_val_fit`); default: each its own.
    orders : Orders
    config : dict
        The NarxModel hyperparameters.

    Returns
    -------
    params : NetParams
        The weights with the best validation free-run fit.
    history : dict
        Training log.
    """
    threads_before = torch.get_num_threads()
    torch.set_num_threads(int(config["n_threads"]))
    try:
        return _train(arx, rows, train_seqs, val_seqs, orders, config, val_groups)
    finally:
        torch.set_num_threads(threads_before)


def _check_logged(stage: str, fit: float) -> None:
    _log.info("NARX %s: selection free-run fit %.2f %%", stage, fit)


def _iteration_logged(stage: str, done: int, total: int, loss: float) -> None:
    """One LM iteration as a progress record (a bar on a terminal, a throttled line on a pipe)."""
    _log.info("NARX %s: iteration %d/%d, loss %.4g", stage, done, total, loss,
              extra={"progress": {"task": f"NARX {stage}", "done": done, "total": total, "unit": "it"}})


def _train(arx, rows, train_seqs, val_seqs, orders, config, val_groups=None):
    say = _check_logged
    units, na = int(config["units"]), orders.na
    lay = _Layout(orders.n_regressors, units)
    decay = float(config["weight_decay"])
    reg = lay.regularised()
    feedback = bool(config["one_step_feedback"])
    n_batches = int(config["batches"])
    history = {"one_step_loss": [], "checks": [], "stages": [], "restarts": []}
    t_start = time.perf_counter()
    x_all = torch.tensor(rows[0], dtype=_DTYPE)
    t_all = torch.tensor(rows[1], dtype=_DTYPE)
    k_rows = n_batches if x_all.shape[0] >= 2 * n_batches * lay.n else 1
    if config.get("batch_rows"):  # larger data: more batches, each no larger than batch_rows
        k_rows = max(k_rows, math.ceil(x_all.shape[0] / int(config["batch_rows"])))
    b_all = None if rows[2] is None else tuple(torch.tensor(b, dtype=_DTYPE) for b in rows[2])
    row_batches = [(x_all[k::k_rows].contiguous(), t_all[k::k_rows].contiguous(),
                    None if b_all is None else tuple(b[k::k_rows].contiguous() for b in b_all))
                   for k in range(k_rows)]
    jac_buffers = [torch.empty(b[0].shape[0], lay.n, dtype=_DTYPE) for b in row_batches]

    def one_step_residuals(th, k, jac):
        xk, tk, bk = row_batches[k]
        y, j = _one_step(th, lay, xk, jac, jac_buffers[k] if jac else None, bk)
        return y - tk, j

    free = None if feedback else lay.feedback_free(na)
    # Restarts: the one-step stage from several random initial layers; the free-run stages go
    # on from the one whose weights simulate the validation data best (single starts from a
    # poor local minimum ended up to a point of validation fit lower in the measurements).
    seeds = np.random.SeedSequence(int(config["seed"])).generate_state(int(config["restarts"]))
    n_iter = int(config["one_step_iters"])
    screen = int(config.get("screen_iters") or 0)
    screen = screen if 0 < screen < n_iter and len(seeds) > 1 else n_iter

    def one_step_stage(theta, lm, losses, iters, stage):
        for i in range(iters):
            theta, loss, ok = lm.step(theta, len(losses) % k_rows)
            losses.append(loss)
            _iteration_logged(stage, i + 1, iters, loss)
            if not ok and lm.mu > 1e9:
                break  # converged
        return theta

    best, best_fit, best_losses = None, -math.inf, []
    for r, r_seed in enumerate(seeds):
        theta = lay.pack(_initial_params(arx, rows[0], rows[1], na, units, int(r_seed),
                                         int(config["init_draws"]), feedback))
        lm = _LM(one_step_residuals, [b[1].shape[0] for b in row_batches], decay, reg, free)
        losses = []
        theta = one_step_stage(theta, lm, losses, screen, f"one-step start {r + 1}/{len(seeds)}")
        cand = lay.params(theta)
        fit = _val_fit(cand, val_seqs, orders, val_groups)
        history["restarts"].append({"restart": r, "iters": len(losses), "one_step_loss": losses[-1] if losses
                                    else None, "val_fit_pct": fit})
        say(f"one-step start {r + 1}/{len(seeds)}", fit)
        if fit > best_fit or best is None:
            best, best_fit, best_losses, best_theta, best_lm = cand, fit, losses, theta, lm
    theta = best_theta
    if screen < n_iter:  # the best screened start goes on to the full one-step stage
        theta = one_step_stage(theta, best_lm, best_losses, n_iter - len(best_losses), "one-step stage")
        best = lay.params(theta)
        best_fit = _val_fit(best, val_seqs, orders, val_groups)
        say("one-step stage", best_fit)
    history["one_step_loss"] = best_losses
    history["one_step_wall_s"] = time.perf_counter() - t_start

    history["checks"].append({"horizon": 0, "iter": 0, "val_fit_pct": best_fit})
    history["best"] = {"horizon": 0, "iter": 0, "val_fit_pct": best_fit}
    stale, stopped = 0, False
    every = int(config["check_every"])
    iters = config["free_run_iters"]
    if np.ndim(iters) == 0:
        iters = [iters] * len(config["horizons"])
    for horizon, n_iter in zip(config["horizons"], iters):
        if stopped:
            break
        n_iter = int(n_iter)
        # One batch: all windows in every iteration. With the output feedback in the model,
        # steps built on half of the windows stalled on the other half in the measurements.
        # Larger data: a budget of windows, chosen anew at every check (_pick_windows).
        all_wins = _windows(train_seqs, orders, int(horizon))
        jac_buffers = None  # the one-step stage's, freed
        window_buffer = None
        lm = _LM(None, [0.0], decay, reg)

        def use_windows(th):
            """Point the LM at the windows chosen at theta (its damping kept)."""
            nonlocal window_buffer
            wins = _pick_windows(th, lay, na, all_wins, config.get("window_samples"))
            if window_buffer is None or window_buffer.shape[1] != wins[0].shape[0]:
                window_buffer = torch.empty(int(horizon), wins[0].shape[0], lay.n, dtype=_DTYPE)
            # time-major targets and mask, as _free_run gives its outputs; the padded samples of
            # the windows at the sequences' ends (few) get zero residuals and Jacobian rows
            tgt_t, mask_t = wins[2].T.contiguous(), wins[3].T.contiguous()
            padded = torch.nonzero(mask_t.reshape(-1) == 0.0).reshape(-1)
            bounds_t = None if wins[4] is None else tuple(b.T.contiguous() for b in wins[4])
            buf = window_buffer

            def free_run_residuals(th, k, jac):
                y, j = _free_run(th, lay, na, wins[0], wins[1], jac, buf, bounds_t)
                r = ((y - tgt_t) * mask_t).reshape(-1)
                if j is not None:
                    j = j.view(-1, lay.n)
                    j[padded] = 0.0
                return r, j

            lm.residuals, lm.counts, lm.current = free_run_residuals, [float(wins[3].sum())], None
            return wins

        wins = use_windows(theta)
        stage = {"horizon": int(horizon), "windows": int(wins[0].shape[0]), "loss": [], "mu": []}
        history["stages"].append(stage)
        for it in range(1, n_iter + 1):
            theta, loss, ok = lm.step(theta, 0)
            _iteration_logged(f"free run, {int(horizon)}-sample windows", it, n_iter, loss)
            stage["loss"].append(loss)
            stage["mu"].append(lm.mu)
            converged = not ok and lm.mu > 1e9
            if it % every and it != n_iter and not converged:
                continue
            cand = lay.params(theta)
            fit = _val_fit(cand, val_seqs, orders, val_groups)
            history["checks"].append({"horizon": int(horizon), "iter": it, "val_fit_pct": fit})
            say(f"free run, {int(horizon)}-sample windows, iteration {it}/{n_iter}", fit)
            if fit > best_fit + 1e-6:
                best, best_fit, stale = cand, fit, 0
                history["best"] = {"horizon": int(horizon), "iter": it, "val_fit_pct": fit}
            else:
                stale += 1
                if stale >= int(config["patience"]):
                    stopped = True
                    break
            if converged:
                break
            if it != n_iter and wins[0].shape[0] < all_wins[0].shape[0]:
                wins = use_windows(theta)
    history["wall_s"] = time.perf_counter() - t_start
    return best, history
