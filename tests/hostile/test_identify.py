"""`evtorque train`, `evaluate` and `export`: too few rows for the parameters, model files edited
by hand, and output paths that are folders, files of someone else or nowhere."""

import json
import shutil

import pandas as pd
import pytest

from evtorque.ident.persist import MODEL_HASH_KEY, _doc_sha256


@pytest.mark.parametrize("rows, pattern", [
    # issue 27: a 2-row dataset said "y: got 1 samples"; the file and what training needs instead
    (2, r"short\.parquet: 2 rows; expected at least 2,877 rows to train this model \(10 rows per fitted parameter "
        r"\(287 in the NARX, na=2, nb=\[8, 3, 3\].*\) after the regressor window of 7 samples"),
    (10, r"short\.parquet: 10 rows; expected at least 2,877 rows to train this model"),
    (1000, r"short\.parquet: 1000 rows; expected at least 2,877 rows to train this model \(10 rows per fitted "
           r"parameter \(287 in the NARX"),
])
def test_train_on_too_few_rows_for_the_parameters(cli, urban_dataset, tmp_path, rows, pattern):
    """Issue 15: 10 rows fitted 287 parameters and reported 100 %."""
    short = tmp_path / "short.parquet"
    pd.read_parquet(urban_dataset).head(rows).to_parquet(short)
    cli.refused(pattern, "train", "--data", short, "--out", tmp_path / "model", watch=[tmp_path])


def test_train_bad_paths(cli, urban_dataset, tmp_path, fifo):
    (tmp_path / "plain").write_text("mine")
    cli.refused(r"plain: exists and is not a folder", "train", "--data", urban_dataset, "--out",
                tmp_path / "plain", watch=[tmp_path])
    cli.refused(r"pipe\.parquet: is a FIFO", "train", "--data", fifo, "--out", tmp_path / "m", watch=[tmp_path])
    cli.refused(r"holds the input", "train", "--data", urban_dataset, "--out", urban_dataset.parent,
                "--overwrite", watch=[urban_dataset.parent])
    cli.refused(r"cannot write in /proc", "train", "--data", urban_dataset, "--out", "/proc/evtorque-model")


@pytest.fixture
def model_copy(tiny_model, tmp_path):
    dst = tmp_path / "model"
    shutil.copytree(tiny_model, dst)
    return dst


def _edit_model_json(model_dir, change, rehash: bool):
    path = model_dir / "narx" / "model.json"
    doc = json.loads(path.read_text())
    change(doc)
    if rehash:  # someone who knows the format and recomputes the hash
        doc[MODEL_HASH_KEY] = _doc_sha256(doc)
    path.write_text(json.dumps(doc, indent=2))


@pytest.mark.parametrize("rehash, pattern", [
    (False, r"narx/model\.json: model_sha256 does not match the file's content"),
    # four input channels: pedal, motor speed, vehicle speed and the derived full-pedal moment
    (True, r"narx/model\.json: normalisation\.u_std = \[0\.0, 0\.0, 0\.0, 0\.0\]; expected 4 numbers > 0"),
])
def test_model_json_edited_by_hand(cli, model_copy, urban_dataset, tmp_path, rehash, pattern):
    _edit_model_json(model_copy, lambda d: d["normalisation"].update(u_std=[0, 0, 0, 0]), rehash)
    cli.refused(pattern, "evaluate", "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "eval",
                watch=[tmp_path])
    cli.refused(pattern, "export", "--model", model_copy, "--format", "json", "--out", tmp_path / "w.json",
                watch=[tmp_path])


@pytest.mark.parametrize("change, pattern", [
    (lambda d: d.update(sample_time_s=-0.1), r"sample_time_s = -0\.1; expected a number > 0"),
    (lambda d: d["normalisation"].update(y_std=float("nan")), r"normalisation\.y_std = nan; expected a number > 0"),
    (lambda d: d["normalisation"].update(u_mean=[1.0]), r"normalisation\.u_mean = \[1\.0\]; expected 4 finite"),
    (lambda d: d["hyperparameters"]["derived"]["full_pedal_nm"].update(power_max_w=-1),
     r"incomplete or inconsistent model .*full_pedal_nm: power_max_w=-1; expected a number > 0"),
    (lambda d: d.pop("orders"), r"incomplete or inconsistent model \(KeyError\('orders'\)\)"),
])
def test_model_json_rehashed_but_inconsistent(cli, model_copy, urban_dataset, tmp_path, change, pattern):
    _edit_model_json(model_copy, change, rehash=True)
    cli.refused(pattern, "evaluate", "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "eval",
                watch=[tmp_path])


def test_model_json_not_json(cli, model_copy, urban_dataset, tmp_path):
    (model_copy / "narx" / "model.json").write_bytes(b"\x00\x01binary")
    cli.refused(r"model\.json: not readable JSON", "evaluate", "--model", model_copy, "--data", urban_dataset,
                "--out", tmp_path / "eval", watch=[tmp_path])


def test_evaluate_into_the_model_folder(cli, tiny_model, urban_dataset):
    cli.refused(r"is the model directory", "evaluate", "--model", tiny_model, "--data", urban_dataset,
                "--out", tiny_model, watch=[tiny_model])


@pytest.mark.parametrize("fmt, out, pattern", [
    ("c", "{tmp}", r"is a folder; expected a file name for the c export"),
    ("json", "{tmp}", r"is a folder; expected a file name for the json export"),
    ("fmu", "{tmp}", r"is a folder; expected a file name for the fmu export"),
    ("c", "", r"out: '' is empty"),
    ("c", "/proc/evtorque.c", r"cannot write in /proc"),
    ("json", "{tmp}/notes.json", r"notes\.json: exists and was not written by evtorque export"),
    ("c", "{tmp}/main.c", r"main\.c: exists and was not written by evtorque export"),
    ("c", "{tmp}/lib.c", r"lib\.h: exists and was not written by evtorque export"),
])
def test_export_out(cli, tiny_model, tmp_path, fmt, out, pattern):
    (tmp_path / "notes.json").write_text('{"mine": true}')
    (tmp_path / "main.c").write_text("int main(void) { return 0; }\n")
    (tmp_path / "lib.h").write_text("/* my header */\n")
    cli.refused(pattern, "export", "--model", tiny_model, "--format", fmt, "--out", out.format(tmp=tmp_path),
                watch=[tmp_path])


def test_export_replaces_its_own_file_and_others_only_with_overwrite(cli, tiny_model, tmp_path):
    out = tmp_path / "narx.c"
    assert cli("export", "--model", tiny_model, "--format", "c", "--out", out)[0] == 0
    assert cli("export", "--model", tiny_model, "--format", "c", "--out", out)[0] == 0  # its own: replaced
    out.write_text("int mine;\n")
    cli.refused(r"narx\.c: exists and was not written", "export", "--model", tiny_model, "--format", "c",
                "--out", out, watch=[tmp_path])
    assert cli("export", "--model", tiny_model, "--format", "c", "--out", out, "--overwrite")[0] == 0
    assert "generated by evtorque" in out.read_text().splitlines()[0]


# ---- issue 27, item 9: the output (or the moment in another form) as an input, an input twice
@pytest.mark.parametrize("inputs, pattern", [
    ("pedal_pct omega_radps vx_mps torque_nm", r"option inputs: torque_nm is the model's output; expected the "
                                                r"columns it is predicted from"),
    # the VCU's request: the motor follows it within 0.03 s, so it is the answer a sample early
    ("pedal_pct omega_radps vx_mps torque_demand_nm", r"option inputs: torque_demand_nm is the VCU's request.*hands "
                                                       r"the model its output torque_nm"),
    ("pedal_pct omega_radps vx_mps battery_power_w", r"battery_power_w is the battery's power"),
    ("pedal_pct pedal_pct omega_radps vx_mps", r"option inputs: \['pedal_pct', 'pedal_pct', .*\] names pedal_pct "
                                               r"twice; expected each column once"),
])
def test_train_inputs_that_hold_the_answer_or_repeat(cli, urban_dataset, tmp_path, inputs, pattern):
    """Issue 27: torque_nm as an input fitted 100 % (0.00 Nm) and its FMU named two variables torque_nm."""
    cli.refused(pattern, "train", "--data", urban_dataset, "--out", tmp_path / "m", "--inputs", *inputs.split(),
                watch=[tmp_path])


def test_batch_train_options_follow_the_same_rules(cli, urban_dataset, tmp_path):
    batch = tmp_path / "batch.toml"
    batch.write_text(f'[[job]]\nkind = "train"\nname = "m"\ndata = ["{urban_dataset}"]\n'
                     '[job.options]\ninputs = ["pedal_pct", "omega_radps", "vx_mps", "torque_demand_nm"]\n')
    cli.refused(r"batch\.toml.*option inputs: torque_demand_nm is the VCU's request", "batch", batch,
                "--out", tmp_path / "out", watch=[tmp_path])
    batch.write_text(batch.read_text().replace('"torque_demand_nm"', '"vx_mps"'))
    cli.refused(r"names vx_mps twice", "batch", batch, "--out", tmp_path / "out", watch=[tmp_path])


def test_model_json_whose_inputs_hold_its_output(cli, model_copy, urban_dataset, tmp_path):
    """An older model (or an edited one) whose inputs name its output: its FMU would hold two variables
    torque_nm, which FMPy refuses."""
    _edit_model_json(model_copy, lambda d: d.update(inputs=["pedal_pct", "torque_nm", "vx_mps"]), rehash=True)
    cli.refused(r"narx/model\.json: channel 'torque_nm' appears twice among the inputs", "export", "--model",
                model_copy, "--format", "fmu", "--source-only", "--out", tmp_path / "n.fmu", watch=[tmp_path])


# ---- issue 27, items 13 and 14: model files that disagree with their weights, or that no reader survives
def test_model_json_of_nested_lists_is_one_line(cli, model_copy, urban_dataset, tmp_path):
    """200,000 nested lists: json's decoder gave up with a RecursionError traceback."""
    (model_copy / "narx" / "model.json").write_text("[" * 200_000 + "]" * 200_000)
    cli.refused(r"narx/model\.json: not readable JSON \(nested too deeply\)", "evaluate", "--model", model_copy,
                "--data", urban_dataset, "--out", tmp_path / "eval", watch=[tmp_path])


def _rehash_weights(model_dir):
    from evtorque.ident.persist import _sha256

    _edit_model_json(model_dir, lambda d: d.update(weights_sha256=_sha256(model_dir / "narx" / "weights.safetensors")),
                     rehash=True)


def test_safetensors_header_of_two_to_the_62_bytes(cli, model_copy, urban_dataset, tmp_path):
    import struct

    weights = model_copy / "narx" / "weights.safetensors"
    weights.write_bytes(struct.pack("<Q", 2**62) + weights.read_bytes()[8:])
    _rehash_weights(model_copy)  # someone who knows the format: the checksums agree
    cli.refused(r"narx/weights\.safetensors: not a readable safetensors file \(.*header too large\)", "evaluate",
                "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "eval", watch=[tmp_path])


@pytest.mark.parametrize("units, pattern", [
    (10**9, r"narx/model\.json: hyperparameters\.units = 1000000000; expected 3, the hidden units of the weights"),
    (1e9, r"narx/model\.json: hyperparameters: units: got 1000000000\.0; expected an integer >= 1"),
])
def test_model_json_units_that_the_weights_do_not_have(cli, model_copy, urban_dataset, tmp_path, units, pattern):
    _edit_model_json(model_copy, lambda d: d["hyperparameters"].update(units=units), rehash=True)
    cli.refused(pattern, "evaluate", "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "eval",
                watch=[tmp_path])


def test_model_json_structure_edited(cli, model_copy, urban_dataset, tmp_path):
    _edit_model_json(model_copy, lambda d: d["structure"].update(n_params=1), rehash=True)
    cli.refused(r"narx/model\.json: structure\.n_params = 1; expected \d+, what the hyperparameters and the weights "
                r"give", "evaluate", "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "eval",
                watch=[tmp_path])


@pytest.mark.parametrize("damage, pattern", [
    ("loop", r"model directory .*/narx: cannot be read \(Too many levels of symbolic links\)"),
    ("no model.json", r"model directory .*/narx: no model\.json"),
])
def test_a_damaged_narx_is_refused_not_skipped(cli, model_copy, urban_dataset, tmp_path, damage, pattern):
    """A narx/ that was a symlink loop was skipped: the linear model alone was evaluated, exit 0."""
    if damage == "loop":
        shutil.rmtree(model_copy / "narx")
        (model_copy / "narx").symlink_to("narx")
    else:
        (model_copy / "narx" / "model.json").unlink()
    cli.refused(pattern, "evaluate", "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "eval",
                watch=[tmp_path])


def test_too_short_validation_and_evaluation_data_name_the_file(cli, tiny_model, urban_dataset, tmp_path):
    """Issue 27: a 2-row dataset gave "y: got 1 samples" (evaluate), or named no file (validation)."""
    two = tmp_path / "two.parquet"
    pd.read_parquet(urban_dataset).head(2).to_parquet(two)
    cli.refused(r"two\.parquet: 2 rows; expected at least 3 \(the model's regressor window of 1 sample, and 2 to "
                r"compare its output with the measured torque_nm\)", "evaluate", "--model", tiny_model, "--data", two,
                "--out", tmp_path / "eval", watch=[tmp_path])
    cli.refused(r"two\.parquet: 2 rows; expected at least 9 \(the model's regressor window of 7 samples",
                "train", "--data", urban_dataset, "--val", two, "--out", tmp_path / "m", watch=[tmp_path])


def test_several_training_datasets_too_short_together(cli, urban_dataset, tmp_path):
    parts = []
    for k in range(2):
        parts.append(tmp_path / f"part{k}.parquet")
        pd.read_parquet(urban_dataset).iloc[k * 500:(k + 1) * 500].to_parquet(parts[-1])
    cli.refused(r"part0\.parquet, .*part1\.parquet: 986 training rows in all; expected at least 2,870 \(10 rows per "
                r"fitted parameter", "train", "--data", *parts, "--out", tmp_path / "m", watch=[tmp_path])


# ---- issue 27, item 13: a free run outside the car's torque envelope is flagged, not averaged away
def test_a_free_run_outside_the_torque_envelope_is_marked(cli, model_copy, urban_dataset, tmp_path):
    """A NARX's free run reached 1,235 Nm on a 250 Nm motor and was reported as a fit like any other."""
    import csv

    code, printed, _ = cli("evaluate", "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "ok")
    block = json.loads((tmp_path / "ok" / "metrics.json").read_text())["narx"]["artemis-urban/seed=0"]
    assert code == 0 and block["envelope_exceeded"] is False and block["samples_outside_envelope"] == 0
    assert "OUTSIDE" not in printed
    # the same model, its output ten times larger (a hand-edited normalisation, rehashed)
    _edit_model_json(model_copy, lambda d: d["normalisation"].update(y_std=10 * d["normalisation"]["y_std"]), True)
    code, printed, err = cli("evaluate", "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "big")
    doc = json.loads((tmp_path / "big" / "metrics.json").read_text())
    block = doc["narx"]["artemis-urban/seed=0"]
    assert code == 0 and err == ""
    assert block["envelope_exceeded"] is True and block["envelope_excess_max_nm"] > 280.0
    assert block["samples_outside_envelope"] > 100 and block["fit_sim_pct"] is not None  # the fit as usual
    assert doc["torque_envelope"]["narx"] == {"torque_peak_nm": 280.0, "power_max_w": 80000.0,
                                              "tolerance_nm": pytest.approx(6.6)}
    narx_line = next(line for line in printed.splitlines() if line.strip().startswith("narx"))
    assert "OUTSIDE the car's torque envelope (up to" in narx_line
    rows = {r["model"]: r for r in csv.DictReader((tmp_path / "big" / "metrics.csv").open())}
    assert rows["narx"]["envelope_exceeded"] == "true" and rows["linear"]["envelope_exceeded"] == "false"
    assert int(rows["narx"]["samples_outside_envelope"]) == block["samples_outside_envelope"]


def test_inputs_beyond_the_training_data_are_marked(cli, model_copy, urban_dataset, tmp_path):
    """A held-out trip faster than every fitted one (41.9 m/s against 40) ran a NARX away, reported
    as a fit like any other: the stretch beyond the training data's range is now counted and named."""
    import csv

    code, printed, _ = cli("evaluate", "--model", model_copy, "--data", urban_dataset, "--out", tmp_path / "ok")
    block = json.loads((tmp_path / "ok" / "metrics.json").read_text())["narx"]["artemis-urban/seed=0"]
    assert code == 0 and block["samples_beyond_training"] == 0 and block["beyond_training"] == {}
    assert "BEYOND" not in printed
    fast = pd.read_parquet(urban_dataset)
    doc = json.loads((model_copy / "narx" / "model.json").read_text())
    trained, window = doc["data_ranges"]["vx_mps"], doc["structure"]["window"]
    fast["vx_mps"] *= 1.5
    fast["omega_radps"] *= 1.5
    fast.to_parquet(tmp_path / "fast.parquet")
    code, printed, err = cli("evaluate", "--model", model_copy, "--data", tmp_path / "fast.parquet",
                             "--out", tmp_path / "fast")
    (block,) = json.loads((tmp_path / "fast" / "metrics.json").read_text())["narx"].values()
    over = int((fast["vx_mps"].to_numpy()[window:] > trained[1] + 0.005 * (trained[1] - trained[0])).sum())
    assert code == 0 and set(block["beyond_training"]) == {"omega_radps", "vx_mps"}
    assert block["beyond_training"]["vx_mps"]["trained"] == trained
    assert block["samples_beyond_training"] >= over > 100
    narx_line = next(line for line in printed.splitlines() if line.strip().startswith("narx"))
    assert "BEYOND the training data (omega_radps up to" in narx_line and "vx_mps up to" in narx_line
    rows = {r["model"]: r for r in csv.DictReader((tmp_path / "fast" / "metrics.csv").open())}
    assert rows["narx"]["beyond_training_channels"] == "omega_radps;vx_mps"
    assert int(rows["narx"]["samples_beyond_training"]) == block["samples_beyond_training"]


def test_a_model_saved_before_the_envelope_takes_it_from_its_derived_input(model_copy):
    """Older model.json files have no torque_envelope; the full-pedal moment's constants are the car's."""
    from evtorque.ident.persist import load_model

    _edit_model_json(model_copy, lambda d: d.pop("torque_envelope"), rehash=True)
    env = load_model(model_copy / "narx").envelope_
    assert (env.torque_peak_nm, env.power_max_w) == (280.0, 80000.0)


def test_export_removes_what_a_killed_export_left_and_not_a_live_ones(cli, tiny_model, tmp_path):
    """An export killed outright leaves its temporary file (.narx.json.tmp-*); the next export to the
    same file removes it, not the (locked) one of an export still writing."""
    import fcntl

    stale = tmp_path / ".narx.json.tmp-k1ll3d00"
    stale.write_text('{"half')
    live = tmp_path / ".narx.json.tmp-l1v3l1v3"
    live.write_text('{"writing')
    with open(live) as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        status, _, err = cli("export", "--model", tiny_model, "--format", "json", "--out", tmp_path / "narx.json")
    assert status == 0, err
    assert sorted(p.name for p in tmp_path.iterdir()) == [".narx.json.tmp-l1v3l1v3", "narx.json"]
