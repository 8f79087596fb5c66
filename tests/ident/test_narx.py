"""NARX: reproduces a known NARX system in free run; seeded training is deterministic."""

import numpy as np
import pytest

from evtorque.ident.errors import IdentError, NotFittedError
from evtorque.ident.metrics import evaluate_model, fit_pct
from evtorque.ident.models import ArxModel, NarxModel


@pytest.mark.parametrize("feedback", [False, True])
def test_narx_reproduces_known_system_in_free_run(narx_data, feedback):
    """Both one-step variants (feedback-free start, classic series-parallel) then free run."""
    train, val = narx_data
    model = NarxModel(na=2, nb=2, nk=1, units=4, one_step_iters=100, horizons=(20, 50),
                      free_run_iters=(20, 20), one_step_feedback=feedback).fit(train, val)
    w = model.window_
    assert fit_pct(val.y[w:], model.simulate(val)[w:]) >= 99.9
    assert fit_pct(train.y[w:], model.simulate(train)[w:]) >= 99.9
    # the paper's finding on this system too: the linear model alone is far worse in free run
    arx = ArxModel(na=2, nb=2, nk=1).fit(train)
    assert fit_pct(val.y[w:], arx.simulate(val)[w:]) < 90.0


def test_same_seed_same_weights_other_seed_other_weights(narx_data):
    train, val = narx_data
    kw = dict(na=2, nb=2, nk=1, units=3, one_step_iters=30, horizons=(20,), free_run_iters=10,
              restarts=2, batches=2)
    a = NarxModel(seed=7, **kw).fit(train, val)
    b = NarxModel(seed=7, **kw).fit(train, val)
    c = NarxModel(seed=8, **kw).fit(train, val)
    for name, x in a.params_.arrays().items():
        np.testing.assert_array_equal(x, b.params_.arrays()[name])
    assert not np.array_equal(a.params_.hidden_weight, c.params_.hidden_weight)
    # the free-run stage went on from the restart with the best validation fit
    fits = [r["val_fit_pct"] for r in a.history_["restarts"]]
    assert len(fits) == 2 and a.history_["checks"][0]["val_fit_pct"] == max(fits)


def test_weights_are_chosen_on_the_free_run_of_validation_and_training_data(narx_data):
    """select_with_train (default): the chosen weights are the best mean free-run fit over the
    validation and the training experiments; without it, over the validation ones alone."""
    train, val = narx_data
    kw = dict(na=2, nb=2, nk=1, units=3, one_step_iters=30, horizons=(20,), free_run_iters=10,
              restarts=2)
    both = NarxModel(**kw).fit(train, val)
    w = both.window_
    fits = [fit_pct(d.y[w:], both.simulate(d)[w:]) for d in (val, train)]
    assert both.history_["best"]["val_fit_pct"] == pytest.approx(np.mean(fits), abs=1e-6)
    only = NarxModel(select_with_train=False, **kw).fit(train, val)
    assert only.history_["best"]["val_fit_pct"] == pytest.approx(
        fit_pct(val.y[w:], only.simulate(val)[w:]), abs=1e-6)
    assert only.get_params()["select_with_train"] is False


def test_untrained_narx_starts_as_the_arx_model(narx_data):
    """init_draws=0 with feedback: the issue's literal initialisation (ARX + zero output layer)."""
    train, _ = narx_data
    model = NarxModel(na=2, nb=2, nk=1, units=3, one_step_iters=0, horizons=(), init_draws=0,
                      one_step_feedback=True).fit(train)
    arx = ArxModel(na=2, nb=2, nk=1).fit(train)
    np.testing.assert_allclose(model.simulate(train), arx.simulate(train), atol=1e-9)


def test_k_step_prediction_between_one_step_and_free_run(small_narx, narx_data):
    _, val = narx_data
    model = small_narx
    n = val.n_samples
    np.testing.assert_allclose(model.predict(val, k=n), model.simulate(val), atol=1e-9)
    one = model.predict(val, k=1)
    # one-step by hand: the map on measured regressors
    from evtorque.ident.regressors import input_regressors, output_regressors
    from evtorque.ident.network import one_step

    u_n, y_n = model.scaler_.u(val.u), model.scaler_.y(val.y)
    x = np.concatenate([output_regressors(y_n, model.orders_),
                        input_regressors(u_n, model.orders_)], axis=1)
    by_hand = model.scaler_.y_inverse(one_step(model.params_, x))
    np.testing.assert_allclose(one[model.window_:], by_hand, atol=1e-12)


def test_several_datasets_are_not_joined(narx_data):
    """Two halves of a record fitted as two datasets give the ARX of the whole record minus the
    regressor rows that would straddle the cut (checked against stacked least squares)."""
    train, _ = narx_data
    from evtorque.ident.data import IdentData

    half = train.n_samples // 2
    parts = [IdentData(train.u[s], train.y[s], f"p{i}", input_names=train.input_names,
                       output_name=train.output_name)
             for i, s in enumerate([slice(0, half), slice(half, None)])]
    m = ArxModel(na=1, nb=1, nk=1).fit(parts)
    # stacked least squares in physical units, built by hand per part
    rows, tgt = [], []
    for p in parts:
        rows.append(np.column_stack([p.y[:-1], p.u[:-1, 0], p.u[:-1, 1], np.ones(p.n_samples - 1)]))
        tgt.append(p.y[1:])
    coef = np.linalg.lstsq(np.concatenate(rows), np.concatenate(tgt), rcond=None)[0]
    np.testing.assert_allclose([-m.a_[1], m.b_[0][0], m.b_[1][0], m.offset_], coef, rtol=1e-7,
                               atol=1e-9)


def test_unfitted_and_bad_hyperparameters(narx_data):
    train, val = narx_data
    with pytest.raises(NotFittedError, match=r"NarxModel is not fitted"):
        NarxModel().simulate(val)
    with pytest.raises(IdentError, match=r"units: got 0; expected an integer >= 1"):
        NarxModel(units=0).fit(train)
    with pytest.raises(IdentError, match=r"horizons: got \(0,\); expected a sequence"):
        NarxModel(horizons=(0,)).fit(train)
    with pytest.raises(IdentError, match=r"free_run_iters: got \[5\]; expected one integer >= 0 "
                                         r"or one per horizon \(2\)"):
        NarxModel(horizons=(10, 20), free_run_iters=[5]).fit(train)
    with pytest.raises(IdentError, match=r"batches: got 0; expected an integer >= 1"):
        NarxModel(batches=0).fit(train)
    with pytest.raises(IdentError, match=r"one_step_feedback: got 'yes'; expected a bool"):
        NarxModel(one_step_feedback="yes").fit(train)
    with pytest.raises(IdentError, match=r"select_with_train: got 1; expected a bool"):
        NarxModel(select_with_train=1).fit(train)
    with pytest.raises(IdentError, match=r"screen_iters: got -1; expected an integer >= 0"):
        NarxModel(screen_iters=-1).fit(train)
    with pytest.raises(IdentError, match=r"batch_rows: got 0; expected None or an integer >= 1"):
        NarxModel(batch_rows=0).fit(train)
    with pytest.raises(IdentError, match=r"window_samples: got 2.5; expected None or an integer >= 1"):
        NarxModel(window_samples=2.5).fit(train)
    short = type(val)(val.u[:2], val.y[:2], "tiny", input_names=val.input_names,
                      output_name=val.output_name)
    with pytest.raises(IdentError, match=r"dataset 'tiny': 2 samples"):
        NarxModel(na=2, nb=2, nk=1, units=2, one_step_iters=1, horizons=()).fit(train, short)


def test_metrics_block_keys(small_narx, narx_data):
    _, val = narx_data
    block, sims = evaluate_model(small_narx, [val])
    assert block["samples"] == val.n_samples - small_narx.window_
    assert block["fit_sim_pct"] <= 100 and block["pearson_r"] <= 1
    np.testing.assert_array_equal(sims[0], small_narx.simulate(val))


def test_cost_caps_on_larger_data(narx_data):
    """batch_rows splits the one-step rows into more batches, window_samples a budget of
    free-run windows (chosen anew at every check), screen_iters gives the starts a short stage and the best one the
    rest: the same weights for the same seed, and the history says what ran."""
    train, val = narx_data
    kw = dict(na=2, nb=2, nk=1, units=3, one_step_iters=30, horizons=(20, 50), free_run_iters=4,
              restarts=3, check_every=2, patience=10)
    capped = NarxModel(batch_rows=500, window_samples=1000, screen_iters=8, **kw).fit(train, val)
    starts = capped.history_["restarts"]
    assert [r["iters"] for r in starts] == [8, 8, 8]
    # the best start went on towards the full stage (LM may stop earlier once converged)
    assert 8 < len(capped.history_["one_step_loss"]) <= 30
    assert [st["windows"] for st in capped.history_["stages"]] == [1000 // 20, 1000 // 50]
    # the one-step loss of the full rows after each iteration never rises (steps on one of
    # ceil(2998 / 500) = 6 batches are accepted only if the loss over all rows falls)
    losses = capped.history_["one_step_loss"]
    assert all(b <= a for a, b in zip(losses, losses[1:]))
    again = NarxModel(batch_rows=500, window_samples=1000, screen_iters=8, **kw).fit(train, val)
    np.testing.assert_array_equal(capped.params_.hidden_weight, again.params_.hidden_weight)
    w = capped.window_
    assert fit_pct(val.y[w:], capped.simulate(val)[w:]) > 95.0


def test_the_free_run_stage_trains_where_the_model_is_worst():
    """With a budget of windows, half are those where the free run is worst at the current
    weights, the other half evenly spread over the rest; a window it diverges in is left out."""
    import torch

    from evtorque.ident.training import _Layout, _pick_windows

    n_win, horizon, na = 40, 10, 1
    lay = _Layout(na + 1, 0)
    theta = torch.tensor([0.0, 0.5, 1.0], dtype=torch.float64)  # y(t) = 0.5 y(t-1) + u(t)
    gen = torch.Generator().manual_seed(0)
    xu = torch.randn(n_win, horizon, 1, generator=gen, dtype=torch.float64)
    y0 = torch.zeros(n_win, na, dtype=torch.float64)
    target = torch.zeros(n_win, horizon, dtype=torch.float64)
    target[7] += 30.0
    target[23] -= 20.0
    xu[31, 4, 0] = float("nan")  # the free run of window 31 is not finite
    wins = (xu, y0, target, torch.ones(n_win, horizon, dtype=torch.float64), None)
    picked = _pick_windows(theta, lay, na, wins, 100)  # 10 windows
    chosen = [int(torch.nonzero((xu[:, :, 0] == row[:, 0]).all(dim=1))[0]) for row in picked[0]]
    assert len(chosen) == 10 and len(set(chosen)) == 10 and chosen == sorted(chosen)
    assert {7, 23} <= set(chosen) and 31 not in chosen
    torch.testing.assert_close(picked[2][chosen.index(7)], target[7])
    assert _pick_windows(theta, lay, na, wins, None) is wins  # no budget: every window
    assert _pick_windows(theta, lay, na, wins, 400) is wins
    again = _pick_windows(theta, lay, na, wins, 100)
    assert all(torch.equal(a, b) for a, b in zip(picked[:4], again[:4]))


def test_stretches_of_one_dataset_count_once_in_the_selection_fit(narx_data):
    """Experiments of one group (stretches cut from one lap) are one experiment of the selection
    fit: the fit over all of them together, beside each validation experiment."""
    from evtorque.ident.data import IdentData

    train, val = narx_data
    cuts = [(0, 700), (700, 1900), (1900, 3000)]
    parts = [IdentData(train.u[a:b], train.y[a:b], f"lap[{k}]", input_names=train.input_names,
                       output_name=train.output_name, group="lap") for k, (a, b) in enumerate(cuts)]
    model = NarxModel(na=2, nb=2, nk=1, units=3, one_step_iters=30, horizons=(20,), free_run_iters=6,
                      check_every=3).fit(parts, val)
    w = model.window_
    ys = np.concatenate([p.y[w:] for p in parts])
    sims = np.concatenate([model.simulate(p)[w:] for p in parts])
    expected = np.mean([fit_pct(val.y[w:], model.simulate(val)[w:]), fit_pct(ys, sims)])
    assert model.history_["best"]["val_fit_pct"] == pytest.approx(expected, abs=1e-6)


def test_the_compiled_free_run_is_the_recursion_of_the_map():
    """network.free_run (a compiled loop over the feedback) against the map's definition,
    y(t) = c + x(t) . l + sigmoid(x(t) W + b) . a with x(t) = [y(t-1) .. y(t-na), u(t)], one
    sample at a time: NARX and ARX (no units), one to three past outputs, several sequences."""
    from evtorque.ident import network
    from evtorque.ident.network import NetParams

    rng = np.random.default_rng(3)
    for na, units in ((2, 5), (1, 3), (3, 0)):
        nu = 4
        p = NetParams(0.1, rng.normal(0, 0.3, na + nu), rng.normal(0, 0.5, (na + nu, units)),
                      rng.normal(0, 1, units), rng.normal(0, 0.5, units))
        xus = [rng.normal(size=(n, nu)) for n in (5, 300, 40)]
        inits = [rng.normal(size=na) for _ in xus]
        for xu, y0, sim in zip(xus, inits, network.free_run_many(p, xus, inits)):
            hist, ref = list(y0), []
            for u in xu:
                x = np.concatenate([hist, u])
                s = 1.0 / (1.0 + np.exp(-(x @ p.hidden_weight + p.hidden_bias)))
                y = p.offset + x @ p.linear + s @ p.output_weight
                ref.append(y)
                hist = [y] + hist[:-1]
            np.testing.assert_allclose(sim, ref, rtol=0, atol=1e-12)
    # a diverging model gives inf/NaN from where it diverges, no exception
    p = NetParams(0.0, np.array([3.0, 0.0, 0.0, 0.0, 1.0]), np.zeros((5, 0)), np.zeros(0), np.zeros(0))
    sim = network.free_run(p, np.ones((2000, 2)), np.array([1.0, 0.0, 0.0]))
    assert np.isfinite(sim[:10]).all() and not np.isfinite(sim[-1])
