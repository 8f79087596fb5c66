"""Exports: the compiled C code and the JSON weights compute what the Python model computes."""

import json
import shutil
import subprocess

import numpy as np
import pytest

from evtorque.ident.errors import NotFittedError
from evtorque.ident.export import export_c, export_json
from evtorque.ident.models import ArxModel, NarxModel
from evtorque.ident.network import sigmoid

HARNESS = r"""
#include <stdio.h>
#include "model.h"
/* stdin: one sample per line, inputs then the measured output; stdout: the modelled output */
int main(void)
{
    PFX_state s;
    double u[PFX_UP_N_INPUTS], y;
    long t = 0;
    int j;
    PFX_init(&s);
    for (;;) {
        for (j = 0; j < PFX_UP_N_INPUTS; ++j)
            if (scanf("%lf", &u[j]) != 1) return 0;
        if (scanf("%lf", &y) != 1) return 0;
        if (t < PFX_UP_WINDOW) {
            PFX_warm(&s, u, y);
            printf("%.17g\n", y);
        } else {
            printf("%.17g\n", PFX_step(&s, u));
        }
        ++t;
    }
}
"""


def _run_c(model, data, tmp_path, prefix):
    cc = shutil.which("cc")
    if cc is None:  # the issue requires the system compiler; fail loudly rather than skip
        pytest.fail("no C compiler 'cc' on PATH")
    src, hdr = export_c(model, tmp_path / "model.c", prefix=prefix)
    assert hdr.name == "model.h"
    (tmp_path / "main.c").write_text(
        HARNESS.replace("PFX_UP", prefix.upper()).replace("PFX", prefix))
    exe = tmp_path / "sim"
    subprocess.run([cc, "-std=c99", "-O2", "-Wall", "-Wextra", "-pedantic", "-Werror",
                    "-o", str(exe), str(tmp_path / "main.c"), str(src), "-lm"], check=True,
                   capture_output=True, text=True)
    lines = "\n".join(" ".join(f"{v:.17g}" for v in (*data.u[i], data.y[i]))
                      for i in range(data.n_samples))
    out = subprocess.run([str(exe)], input=lines, capture_output=True, text=True, check=True)
    return np.array(out.stdout.split(), dtype=np.float64)


@pytest.fixture(scope="module")
def three_input_narx(torque_like_data):
    train, val = torque_like_data
    model = NarxModel(na=2, nb=(2, 1, 3), nk=(0, 1, 2), units=4, one_step_iters=40,
                      horizons=(20,), free_run_iters=5).fit(train, val)
    return model, val


def test_c_export_matches_python_narx(three_input_narx, tmp_path):
    model, val = three_input_narx
    c_out = _run_c(model, val, tmp_path, "evt_narx")
    assert c_out.shape == (val.n_samples,)
    assert np.max(np.abs(c_out - model.simulate(val))) < 1e-3  # the bound, Nm
    assert np.max(np.abs(c_out - model.simulate(val))) < 1e-9  # in fact: the same arithmetic


def test_c_export_of_linear_model(torque_like_data, tmp_path):
    train, val = torque_like_data
    model = ArxModel(na=1, nb=2, nk=0).fit(train)
    c_out = _run_c(model, val, tmp_path, "torque_arx")
    assert np.max(np.abs(c_out - model.simulate(val))) < 1e-9


def test_json_export_evaluates_to_the_model(three_input_narx, tmp_path):
    model, val = three_input_narx
    path = export_json(model, tmp_path / "w.json")
    doc = json.loads(path.read_text())
    w, s = doc["weights"], doc["normalisation"]
    assert doc["regressors"][:3] == ["torque_nm(t-1)", "torque_nm(t-2)", "pedal_pct(t)"]
    # one-step prediction of one sample from the JSON alone, by the documented equation
    t = 50
    o = model.orders_
    x = [(val.y[t - i] - s["y_mean"]) / s["y_std"] for i in range(1, o.na + 1)]
    for j in range(o.n_inputs):
        x += [(val.u[t - o.nk[j] - i, j] - s["u_mean"][j]) / s["u_std"][j] for i in range(o.nb[j])]
    x = np.array(x)
    y_n = (w["offset"] + x @ np.array(w["linear"])
           + sigmoid(x @ np.array(w["hidden_weight"]) + np.array(w["hidden_bias"]))
           @ np.array(w["output_weight"]))
    assert y_n * s["y_std"] + s["y_mean"] == pytest.approx(model.predict(val)[t], abs=1e-9)


def test_export_errors(three_input_narx, tmp_path):
    model, _ = three_input_narx
    with pytest.raises(NotFittedError):
        export_c(NarxModel(), tmp_path / "x.c")
    with pytest.raises(ValueError, match=r"prefix: got '1abc'; expected a C identifier"):
        export_c(model, tmp_path / "x.c", prefix="1abc")
    src, hdr = export_c(model, tmp_path / "plain")
    assert (src.name, hdr.name) == ("plain.c", "plain.h")


def test_a_model_that_reads_the_motor_speed_off_the_speed_does_so_in_c(torque_like_data, tmp_path):
    """omega_from_speed_radps_per_mps: the model reads omega as vx x the reduction in fit, simulate
    and its C export alike (the derived full-pedal moment and the envelope's hold at that omega),
    whatever the omega channel holds: a lap with slip and the same lap rolling give the same free
    run, in Python and in C; without it the slip is another input."""
    import dataclasses

    from evtorque.ident.derived import FullPedalMoment, TorqueEnvelope

    train, val = torque_like_data
    k = 9.665 / 0.339  # the i3's gear over its wheel, rad/s per m/s
    vx = np.abs(train.u[:, 2]) + 1.0
    rolling = dataclasses.replace(train, u=np.column_stack([train.u[:, 0], vx * k, vx]))
    slipping = dataclasses.replace(rolling, u=rolling.u * [1.0, 1.0, 1.0] + np.outer(1e-3 * train.y, [0, 1, 0]))
    derived = {"full_pedal_nm": FullPedalMoment(280.0, 80_000.0, 1100.0, 40.0, 120.0)}
    model = NarxModel(na=2, nb=2, nk=0, units=3, one_step_iters=30, horizons=(20,), free_run_iters=5,
                      derived=derived, hold_envelope=True, omega_from_speed_radps_per_mps=k)
    model.envelope_ = TorqueEnvelope(60.0, 80_000.0)  # tight: the hold acts on this data
    model.fit(slipping)
    sim = model.simulate(slipping)
    np.testing.assert_array_equal(sim, model.simulate(rolling))  # the channel's slip is not read
    assert np.max(sim[model.window_:]) <= 60.0 + 1e-9 and np.max(model.simulate(slipping, envelope=False)) > 60.0
    c_out = _run_c(model, slipping, tmp_path, "evt_narx")
    assert np.max(np.abs(c_out - sim)) < 1e-9
    assert model.get_params()["omega_from_speed_radps_per_mps"] == k
    assert export_json(model, tmp_path / "w.json") and "omega_radps := vx_mps * " in json.loads(
        (tmp_path / "w.json").read_text())["equation"]
    plain = NarxModel(na=2, nb=2, nk=0, units=3, one_step_iters=30, horizons=(20,), free_run_iters=5,
                      derived=derived).fit(slipping)
    assert not np.array_equal(plain.simulate(slipping), plain.simulate(rolling))
    with pytest.raises(Exception, match=r"omega_from_speed_radps_per_mps: got -1.0; expected None or a reduction"):
        NarxModel(omega_from_speed_radps_per_mps=-1.0).fit(slipping)
