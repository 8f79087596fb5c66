"""Exports of a fitted model: dependency-free C99 source and header, and JSON weights.

The C code computes exactly what :meth:`simulate` computes (double precision, the same
regressor order and normalisation): feed it one input sample per step and it returns the
modelled output of that sample, feeding its own outputs back.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

from evtorque.ident.derived import C_FUNCTION, FRICTION, OMEGA, SOURCES, SPEED, derived_spec, limit_spec
from evtorque.ident.errors import IdentError, NotFittedError
from evtorque.ident.files import replacing_file
from evtorque.ident.models import RegressorModel

JSON_FORMAT_NAME = "evtorque-ident-weights"
JSON_FORMAT_VERSION = 1


def _check_model(model) -> None:
    if not isinstance(model, RegressorModel):
        raise NotFittedError(
            f"model: got {type(model).__name__}; expected an ArxModel or NarxModel"
        )
    model._check_fitted("export")


def _atomic_write(path: Path, text: str) -> None:
    with replacing_file(path) as f:
        f.write(text)


def regressor_names(model) -> list[str]:
    """Human-readable names of the regressors in model order, e.g. ``y(t-1)``."""
    o = model.orders_
    names = [f"{model.output_name_}(t-{i})" for i in range(1, o.na + 1)]
    for name, nb, nk in zip(model.feature_names_, o.nb, o.nk):
        names += [f"{name}(t-{nk + i})" if nk + i else f"{name}(t)" for i in range(nb)]
    return names


def model_document(model) -> dict:
    """Everything needed to evaluate the model elsewhere, as plain JSON values."""
    _check_model(model)
    p = model.params_
    k = model.omega_from_speed_radps_per_mps
    rolling = "" if k is None else f"{OMEGA} := {SPEED} * {float(k)!r} (the channel's value is not used); "
    return {
        "format": JSON_FORMAT_NAME,
        "format_version": JSON_FORMAT_VERSION,
        "structure": model.structure(),
        "regressors": regressor_names(model),
        "equation": (
            rolling + "x = [(y(t-i) - y_mean) / y_std for i in 1..na] + [(u_j(t-nk_j-i) - u_mean_j) / "
            "u_std_j for j, i in 0..nb_j-1]; y_n = offset + linear . x + output_weight . "
            "sigmoid(x @ hidden_weight + hidden_bias); y = y_n * y_std + y_mean; "
            "sigmoid(z) = 1 / (1 + exp(-z))"
        ),
        "normalisation": {"inputs": list(model.feature_names_), **model.scaler_.as_dict()},
        "weights": {
            "offset": float(p.offset),
            "linear": p.linear.tolist(),
            "hidden_weight": p.hidden_weight.tolist(),
            "hidden_bias": p.hidden_bias.tolist(),
            "output_weight": p.output_weight.tolist(),
        },
    }


def export_json(model, out_path) -> Path:
    """Write the weights and normalisation as JSON (see :func:`model_document`)."""
    doc = model_document(model)
    out_path = Path(out_path)
    _atomic_write(out_path, json.dumps(doc, indent=2) + "\n")
    return out_path


def _c_array(values) -> str:
    values = np.asarray(values, dtype=np.float64).reshape(-1)
    if values.size == 0:
        return "{0.0}"  # C99 has no empty arrays; the loops never read this element
    return "{" + ", ".join(f"{v:.17g}" for v in values) + "}"


def export_c(model, out_path, prefix: str = "evt_narx") -> tuple[Path, Path]:
    """Write C99 source and header with an init, a warm and a step function.

    Parameters
    ----------
    model : ArxModel or NarxModel
        A fitted model.
    out_path : path-like
        The ``.c`` file; the header is written beside it with the suffix ``.h``.
    prefix : str
        C identifier prefix of the functions and types.

    Returns
    -------
    (source path, header path)
    """
    out_path = Path(out_path)
    if out_path.suffix != ".c":
        out_path = out_path.with_name(out_path.name + ".c")
    header = out_path.with_suffix(".h")
    h, c = c_sources(model, prefix, out_path.name)
    _atomic_write(header, h)
    _atomic_write(out_path, c)
    return out_path, header


def c_sources(model, prefix: str, source_name: str) -> tuple[str, str]:
    """Text of the C99 header and source of :func:`export_c` (the header is named like
    ``source_name`` with the suffix ``.h``); the state lives in a caller-owned struct, so any
    number of models run side by side.

    Returns
    -------
    (header text, source text)
    """
    _check_model(model)
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", prefix):
        raise IdentError(f"prefix: got {prefix!r}; expected a C identifier")
    out_path = Path(source_name)
    header = out_path.with_suffix(".h")
    o, s, p = model.orders_, model.scaler_, model.params_
    n_feat, na, units, d = o.n_inputs, o.na, p.units, o.n_regressors
    n_in = len(model.input_names_)  # measured inputs (the API); derived ones follow them (ident.derived)
    derived = derived_spec(model.derived)
    limit = limit_spec(getattr(model, "output_limit", None))
    limit_state = limit_init = limit_push = limit_c = limit_note = ""
    if limit is not None:  # the tyres' limit at the friction, speed and acceleration (ident.derived.TyreLimit)
        i_mu, i_v = (model.input_names_.index(c) for c in (FRICTION, SPEED))
        code = limit.c_code(f"u[{i_mu}]", f"u[{i_v}]", f"(u[{i_v}] - s->vx_prev) / {model.sample_time_s_!r}")
        body = "".join(f"        {line}\n" for line in code.splitlines())
        limit_c = ("    {  /* the tyres' limit, N.m; the uncut y_n is fed back */\n" + body
                   + "        lo = (lo - y_mean) / y_std;\n        hi = (hi - y_mean) / y_std;\n"
                   "        y_out = y_n < lo ? lo : (y_n > hi ? hi : y_n);\n    }\n")
        limit_state = "    double vx_prev;                          /* the last sample's vx (the tyres' limit reads the acceleration) */\n"
        limit_init = "    s->vx_prev = 0.0;\n"
        limit_push = f"    s->vx_prev = u[{i_v}];\n"
        limit_note = (f"\n * Output held at the tyres' limit at {FRICTION}, {SPEED} and the acceleration (backward difference"
                      "\n * of vx); the uncut output is fed back.")
    rolling = model.omega_from_speed_radps_per_mps
    # the motor speed as the model reads it (RegressorModel.as_modelled): the channel, or the speed times the reduction
    omega_c = (f"u[{model.input_names_.index(OMEGA)}]" if rolling is None
               else f"({float(rolling)!r} * u[{model.input_names_.index(SPEED)}])")
    env = model.held_envelope_
    if env is not None:  # held within the car's torque envelope at the motor speed (NarxModel.hold_envelope)
        limit_c += ("    {  /* held within the car's torque envelope, N.m; the uncut y_n is fed back */\n"
                    f"        double w_ = fabs({omega_c});\n"
                    f"        double e_ = (w_ * {env.torque_peak_nm!r} <= {env.power_max_w!r}) ? {env.torque_peak_nm!r} : "
                    f"{env.power_max_w!r} / w_;\n"
                    "        double lo_ = (-e_ - y_mean) / y_std, hi_ = (e_ - y_mean) / y_std;\n"
                    "        if (y_out < lo_) y_out = lo_;\n        if (y_out > hi_) y_out = hi_;\n    }\n")
        limit_note += (f"\n * Output held within the car's torque envelope +-min({env.torque_peak_nm:g} N.m, "
                       f"{env.power_max_w:g} W / |{OMEGA}|); the uncut output is fed back.")
    hist = max(k + b for k, b in zip(o.nk, o.nb))
    up = prefix.upper()
    guard = re.sub(r"[^A-Z0-9]", "_", header.name.upper())
    channels = ", ".join(f"[{j}] {n}" for j, n in enumerate(model.input_names_))
    derived_note = ("\n * Derived inputs, computed from them inside: " + ", ".join(derived)) if derived else ""
    if rolling is not None:
        derived_note = (f"\n * {OMEGA} is read as {SPEED} x {float(rolling):g} rad/m (the wheel rolling: the channel's value is "
                        "not used)" + derived_note)
    h = f"""/* {header.name}: {model.kind.upper()} model of {model.output_name_} (evtorque export).
 * Inputs u[{n_in}]: {channels}; sample time {model.sample_time_s_:g} s.{derived_note}{limit_note}
 * Orders {o.describe()}; {units} sigmoid units; {p.n_params} parameters.
 * Usage: {prefix}_init(&s); optionally {prefix}_warm(&s, u, y) for the first
 * {up}_WINDOW samples with measured outputs (the initial conditions); then
 * y = {prefix}_step(&s, u) once per sample. C99, no dependencies besides <math.h>.
 */
#ifndef {guard}
#define {guard}

#define {up}_N_INPUTS {n_in}
#define {up}_N_FEATURES {n_feat}
#define {up}_NA {na}
#define {up}_HIST {hist}
#define {up}_WINDOW {o.window}
#define {up}_SAMPLE_TIME_S {model.sample_time_s_!r}

typedef struct {{
    double y_hist[{up}_NA];                  /* normalised past outputs, most recent first */
    double u_hist[{up}_N_FEATURES][{up}_HIST]; /* normalised inputs, then derived ones; u_hist[j][0] = u_j(t) */
{limit_state}}} {prefix}_state;

/* Zero history: outputs and inputs 0 in physical units (vehicle at rest). */
void {prefix}_init({prefix}_state *s);
/* Push one measured sample (inputs u and output y) without computing anything. */
void {prefix}_warm({prefix}_state *s, const double u[{up}_N_INPUTS], double y_measured);
/* Push the inputs of the current sample and return the modelled output (free run). */
double {prefix}_step({prefix}_state *s, const double u[{up}_N_INPUTS]);

#endif
"""
    nb_list = ", ".join(str(b) for b in o.nb)
    derived_c = C_FUNCTION if derived else ""
    src = {name: f"f[{model.input_names_.index(name)}]" for name in SOURCES} if derived else {}
    rolling_line = ("" if rolling is None else
                    f"    f[{model.input_names_.index(OMEGA)}] = {omega_c};  /* the motor speed of a rolling wheel */\n")
    derived_lines = "".join(f"    f[{n_in + k}] = {spec.c_expression(src[SOURCES[0]], src[SOURCES[1]])};  /* {name} */\n"
                            for k, (name, spec) in enumerate(derived.items()))
    nk_list = ", ".join(str(k) for k in o.nk)
    c = f"""/* {out_path.name}: generated by evtorque from a fitted {model.kind.upper()} model. */
#include <math.h>
#include "{header.name}"

#define D {d}
#define UNITS {units}

static const double u_mean[{up}_N_FEATURES] = {_c_array(s.u_mean)};
static const double u_std[{up}_N_FEATURES] = {_c_array(s.u_std)};
static const double y_mean = {s.y_mean:.17g};
static const double y_std = {s.y_std:.17g};
static const int nb[{up}_N_FEATURES] = {{{nb_list}}};
static const int nk[{up}_N_FEATURES] = {{{nk_list}}};
static const double offset = {p.offset:.17g};
static const double linear[D] = {_c_array(p.linear)};
/* hidden_weight[i * UNITS + j]: regressor i, unit j */
static const double hidden_weight[D * UNITS > 0 ? D * UNITS : 1] = {_c_array(p.hidden_weight)};
static const double hidden_bias[UNITS > 0 ? UNITS : 1] = {_c_array(p.hidden_bias)};
static const double output_weight[UNITS > 0 ? UNITS : 1] = {_c_array(p.output_weight)};

{derived_c}
/* The model's input channels: the measured inputs, then the derived ones. */
static void features(const double u[{up}_N_INPUTS], double f[{up}_N_FEATURES])
{{
    int j;
    for (j = 0; j < {up}_N_INPUTS; ++j) f[j] = u[j];
{rolling_line}{derived_lines}}}

void {prefix}_init({prefix}_state *s)
{{
    int i, j;
    double zero[{up}_N_INPUTS > 0 ? {up}_N_INPUTS : 1] = {{0.0}}, f[{up}_N_FEATURES];
    features(zero, f);
    for (i = 0; i < {up}_NA; ++i) s->y_hist[i] = (0.0 - y_mean) / y_std;
    for (j = 0; j < {up}_N_FEATURES; ++j)
        for (i = 0; i < {up}_HIST; ++i) s->u_hist[j][i] = (f[j] - u_mean[j]) / u_std[j];
{limit_init}}}

static void push_inputs({prefix}_state *s, const double u[{up}_N_INPUTS])
{{
    int i, j;
    double f[{up}_N_FEATURES];
    features(u, f);
    for (j = 0; j < {up}_N_FEATURES; ++j) {{
        for (i = {up}_HIST - 1; i > 0; --i) s->u_hist[j][i] = s->u_hist[j][i - 1];
        s->u_hist[j][0] = (f[j] - u_mean[j]) / u_std[j];
    }}
}}

static void push_output({prefix}_state *s, double y_n)
{{
    int i;
    for (i = {up}_NA - 1; i > 0; --i) s->y_hist[i] = s->y_hist[i - 1];
    s->y_hist[0] = y_n;
}}

void {prefix}_warm({prefix}_state *s, const double u[{up}_N_INPUTS], double y_measured)
{{
    push_inputs(s, u);
    push_output(s, (y_measured - y_mean) / y_std);
{limit_push}}}

double {prefix}_step({prefix}_state *s, const double u[{up}_N_INPUTS])
{{
    double x[D];
    double y_n = offset, y_out;
    int i, j, k, pos = 0;
    push_inputs(s, u);
    for (i = 0; i < {up}_NA; ++i) x[pos++] = s->y_hist[i];
    for (j = 0; j < {up}_N_FEATURES; ++j)
        for (i = 0; i < nb[j]; ++i) x[pos++] = s->u_hist[j][nk[j] + i];
    for (i = 0; i < D; ++i) y_n += linear[i] * x[i];
    for (k = 0; k < UNITS; ++k) {{
        double z = hidden_bias[k];
        for (i = 0; i < D; ++i) z += hidden_weight[i * UNITS + k] * x[i];
        y_n += output_weight[k] * (0.5 + 0.5 * tanh(0.5 * z));
    }}
    y_out = y_n;
{limit_c}    push_output(s, y_n);
{limit_push}    return y_out * y_std + y_mean;
}}
"""
    return h, c
