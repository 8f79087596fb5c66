"""pipeline.jobs.identify: train / evaluate / export on Parquet files (what the CLI calls).

It lives here beside the ident tests because it exercises the identification end to end.
"""

import json

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.identify import evaluate, export, train

QUICK = dict(na=1, nb=1, nk=0, units=3, one_step_iters=30, horizons=(20,), free_run_iters=5)
KEYS = {"fit_sim_pct", "fit_1step_pct", "rmse_nm", "max_abs_err_nm", "pearson_r", "samples",
        "envelope_exceeded", "envelope_excess_max_nm", "samples_outside_envelope", "samples_beyond_training",
        "beyond_training"}


def write_dataset(path, data, source, content_hash="h-" + "0" * 8, metadata=None, **overrides):
    frame = pd.DataFrame({
        "t_s": data.t_s,
        "pedal_pct": data.u[:, 0],
        "omega_radps": data.u[:, 1],
        "vx_mps": data.u[:, 2],
        "torque_nm": data.y,
        "road_class": "cycle",
    })
    for k, v in overrides.items():
        frame[k] = v
    table = pa.Table.from_pandas(frame, preserve_index=False)
    meta = {b"source": source.encode(), b"content_hash": content_hash.encode(),
            b"sample_time_s": b"0.1", **{k.encode(): v.encode() for k, v in (metadata or {}).items()}}
    pq.write_table(table.replace_schema_metadata({**(table.schema.metadata or {}), **meta}), path)
    return path


@pytest.fixture(scope="module")
def files(torque_like_data, tmp_path_factory):
    d = tmp_path_factory.mktemp("data")
    train_data, val_data = torque_like_data
    return (write_dataset(d / "lap.parquet", train_data, "rwd_loop", "abc123"),
            write_dataset(d / "motorway.parquet", val_data, "artemis-motorway130", "def456"))


@pytest.fixture(scope="module")
def trained(files, tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "model"
    return out, train([files[0]], [files[1]], out, **QUICK)


def test_train_writes_models_metrics_and_figures(trained):
    out, doc = trained
    on_disk = json.loads((out / "metrics.json").read_text())
    assert on_disk == doc
    for model in ("linear", "narx"):
        assert set(doc[model]) == {"train", "artemis-motorway130"}
        for block in doc[model].values():
            assert set(block) == KEYS
        assert (out / model / "model.json").is_file()
    assert doc["narx"]["train"]["fit_sim_pct"] > doc["linear"]["train"]["fit_sim_pct"]
    assert doc["train_wall_s"] > 0
    assert doc["structure"]["narx"]["units"] == 3 and doc["structure"]["linear"]["units"] == 0
    names = {p.name for p in (out / "figures").iterdir()}
    assert {"fit_train_narx.png", "fit_artemis-motorway130_narx.png", "fit_train_linear.png",
            "error_map_train_narx.png", "scatter_train_narx.png"} <= names
    prov = json.loads((out / "narx" / "model.json").read_text())["provenance"]
    assert [(d["name"], d["content_hash"], d["role"]) for d in prov["datasets"]] == [
        ("rwd_loop", "abc123", "train"), ("artemis-motorway130", "def456", "validation")]
    assert not [p for p in out.parent.iterdir() if p.name.startswith(".")]  # no temporaries


def test_evaluate_reproduces_training_metrics(trained, files, tmp_path):
    out, doc = trained
    ev = evaluate(out, [files[1]], tmp_path / "eval")
    assert ev["narx"]["artemis-motorway130"] == doc["narx"]["artemis-motorway130"]
    assert ev["linear"]["artemis-motorway130"] == doc["linear"]["artemis-motorway130"]
    assert (tmp_path / "eval" / "metrics.json").is_file()
    single = evaluate(out / "narx", [files[0]], tmp_path / "eval2", figures=False)
    assert set(single) >= {"narx", "structure"} and "linear" not in single
    assert single["narx"]["rwd_loop"]["fit_sim_pct"] == doc["narx"]["train"]["fit_sim_pct"]


def test_export_c_and_json(trained, tmp_path):
    out, _ = trained
    res = export(out, "c", tmp_path / "x" / "torque.c")
    assert [p.rsplit("/", 1)[1] for p in res["files"]] == ["torque.c", "torque.h"]
    res = export(out, "json", tmp_path / "w.json", model="linear")
    assert json.loads((tmp_path / "w.json").read_text())["structure"]["kind"] == "arx"
    with pytest.raises(InputError, match=r"format: got 'onnx'; expected one of 'c', 'json', 'fmu'"):
        export(out, "onnx", tmp_path / "w.onnx")


def test_bad_files_name_file_and_field(files, torque_like_data, tmp_path):
    train_data, _ = torque_like_data
    with pytest.raises(InputError, match=r"nope.parquet: no such file"):
        train([tmp_path / "nope.parquet"], [], tmp_path / "o", **QUICK)
    bad = pd.read_parquet(files[0]).drop(columns=["omega_radps"])
    bad.to_parquet(tmp_path / "noomega.parquet")
    with pytest.raises(InputError, match=r"noomega.parquet: no column 'omega_radps'"):
        train([tmp_path / "noomega.parquet"], [], tmp_path / "o", **QUICK)
    pedal = train_data.u[:, 0].copy()
    pedal[123] = np.nan
    write_dataset(tmp_path / "nan.parquet", train_data, "nan", pedal_pct=pedal)
    with pytest.raises(InputError, match=r"nan.parquet: pedal_pct of dataset 'nan': 1 values are "
                                         r"NaN .*first at sample 123, t_s=12.3"):
        train([tmp_path / "nan.parquet"], [], tmp_path / "o", **QUICK)
    (tmp_path / "text.parquet").write_text("not parquet")
    with pytest.raises(InputError, match=r"text.parquet: not a readable Parquet file"):
        train([tmp_path / "text.parquet"], [], tmp_path / "o", **QUICK)
    t_s = train_data.t_s.copy()
    t_s[10:] += 0.05
    write_dataset(tmp_path / "gap.parquet", train_data, "gap", t_s=t_s)
    with pytest.raises(InputError, match=r"gap.parquet: t_s is not evenly spaced"):
        train([tmp_path / "gap.parquet"], [], tmp_path / "o", **QUICK)
    assert not (tmp_path / "o").exists()


def test_bad_options_and_nothing_half_written(files, tmp_path):
    with pytest.raises(InputError, match=r"na: got 0; expected an integer >= 1"):
        train([files[0]], [], tmp_path / "o", **{**QUICK, "na": 0})
    with pytest.raises(InputError, match=r"option 'unit': unknown"):
        train([files[0]], [], tmp_path / "o", unit=3)
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_rerun_into_the_same_directory_leaves_one_run(files, tmp_path):
    out = tmp_path / "m"
    train([files[0]], [], out, **QUICK)
    assert (out / "figures").is_dir()
    doc = train([files[0]], [], out, figures=False, **{**QUICK, "units": 2})
    assert sorted(p.name for p in out.iterdir()) == ["linear", "metrics.csv", "metrics.json", "narx"]
    assert json.loads((out / "narx" / "model.json").read_text())["structure"]["units"] == 2
    assert doc["figures"] == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m"]
    with pytest.raises(InputError, match=r"is the model directory"):
        evaluate(out, [files[0]], out)


def test_bad_model_dirs(trained, files, tmp_path):
    out, _ = trained
    with pytest.raises(InputError, match=r"missing: no such directory"):
        evaluate(tmp_path / "missing", [files[1]], tmp_path / "e")
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError, match=r"empty: no model.json"):
        export(tmp_path / "empty", "c", tmp_path / "x.c")
    import shutil

    shutil.copytree(out / "narx", tmp_path / "old")
    doc = json.loads((tmp_path / "old" / "model.json").read_text())
    doc["format_version"] = 0
    (tmp_path / "old" / "model.json").write_text(json.dumps(doc))
    with pytest.raises(InputError, match=r"format_version 0; expected 2"):
        evaluate(tmp_path / "old", [files[1]], tmp_path / "e")
    assert not (tmp_path / "e").exists()


def test_held_out_datasets_are_reported_but_never_choose_the_weights(trained, files, tmp_path):
    """test_paths: metrics like a validation set, the same weights as a training without it."""
    _, doc = trained
    held = train([files[0]], [files[1]], tmp_path / "o", test_paths=[files[0]], figures=False,
                 restarts=2, **QUICK)
    again = train([files[0]], [files[1]], tmp_path / "p", figures=False, restarts=2, **QUICK)
    assert "rwd_loop" in held["narx"] and "rwd_loop" not in again["narx"]  # the test set, by its name
    assert held["narx"]["artemis-motorway130"] == again["narx"]["artemis-motorway130"]
    assert held["best_check"] == again["best_check"]
    roles = [d["role"] for d in held["datasets"]]
    assert roles == ["train", "validation", "test"]


def test_a_segmented_dataset_is_one_experiment_per_segment(torque_like_data, tmp_path):
    """Stretches cut from laps (a `segment` column): never joined, each its own experiment; the
    time grid only has to be even inside a segment."""
    from evtorque.pipeline.jobs.identify import read_ident_dataset

    data, val = torque_like_data
    n = len(data.y)
    seg = np.repeat([0, 1, 2], [n // 3, n // 3, n - 2 * (n // 3)])
    t = data.t_s + 100.0 * seg  # jumps between the segments
    path = write_dataset(tmp_path / "stretches.parquet", data, "rwd_loop", segment=seg, t_s=t)
    ds = read_ident_dataset(path)
    assert [p.n_samples for p in ds.parts] == [n // 3, n // 3, n - 2 * (n // 3)]
    np.testing.assert_array_equal(np.concatenate([p.y for p in ds.parts]), data.y)
    assert ds.provenance("train", tmp_path)["segments"] == 3 and ds.provenance("train", tmp_path)["samples"] == n
    # the jumps would make one experiment's free run wrong: a model of the parts fits as well as
    # one of the whole file, and the metrics pool the parts
    doc = train([path], [write_dataset(tmp_path / "val.parquet", val, "artemis-urban")], tmp_path / "m", **QUICK)
    assert doc["narx"]["train"]["samples"] == n - 3 * 1  # the window of each part is its initial condition
    uneven = write_dataset(tmp_path / "uneven.parquet", data, "rwd_loop", t_s=t)
    with pytest.raises(InputError, match="not evenly spaced"):
        read_ident_dataset(uneven)


def test_outputs_have_the_umask_mode_not_tempfile_privacy(files, tmp_path):
    """Model, evaluation and export outputs are written under temporary names (0700 folders, 0600
    files from tempfile) and renamed: renamed into place they carry the umask's mode."""
    import os
    import stat

    old = os.umask(0o027)
    try:
        train([files[0]], [files[1]], tmp_path / "m", **QUICK)
        evaluate(tmp_path / "m", [files[1]], tmp_path / "e")
        export(tmp_path / "m", "c", tmp_path / "x" / "torque.c")
    finally:
        os.umask(old)
    modes = {str(p.relative_to(tmp_path)): stat.S_IMODE(p.stat().st_mode) for p in tmp_path.rglob("*")
             if p.parent != tmp_path or p.name in ("m", "e", "x")}
    assert modes and {p: m for p, m in modes.items() if m != (0o750 if (tmp_path / p).is_dir() else 0o640)} == {}
    assert {"m/narx", "m/narx/model.json", "e/figures", "x/torque.c"} <= set(modes)


def test_omega_from_speed_trains_and_evaluates_on_the_rolling_motor_speed(torque_like_data, tmp_path):
    """A simulated car's motor speed carries its tyres' slip, and the slip the moment: with
    omega_from_speed every dataset's motor speed is its vehicle speed through the car's gear and
    wheel (the hand ratio), in training and in evaluate, so a model so trained answers a lap with
    slip exactly as the same lap without; the ratio is in metrics.json and the model's provenance.
    Data of no known car or inputs without both speeds are refused with one line."""
    from evtorque.vehicle import load_vehicle_params, vehicle_params_dict

    car = load_vehicle_params("leaf_2011")
    k = car.gear_ratio / car.wheel_radius_m  # rad/s of the motor per m/s of a rolling wheel
    meta = {"vehicle": json.dumps(vehicle_params_dict(car))}
    train_data, val_data = torque_like_data
    vx = np.abs(train_data.u[:, 2]) + 1.0
    slip = 1e-4 * train_data.y  # what a tyre model gives: slip in proportion to the moment
    rolling = write_dataset(tmp_path / "rolling.parquet", train_data, "lap", metadata=meta,
                            vx_mps=vx, omega_radps=vx * k)
    slipping = write_dataset(tmp_path / "slipping.parquet", train_data, "lap_slip", metadata=meta,
                             vx_mps=vx, omega_radps=vx * k * (1.0 + slip))
    val = write_dataset(tmp_path / "val.parquet", val_data, "artemis-motorway130", metadata=meta)
    quick = dict(QUICK, restarts=1, figures=False)
    doc = train([slipping], [val], tmp_path / "m", omega_from_speed=True, **quick)
    assert doc["omega_from_speed"] == {"radps_per_mps": pytest.approx(k, rel=1e-12), "why": "omega_from_speed given"}
    assert json.loads((tmp_path / "m" / "narx" / "model.json").read_text())["provenance"]["options"][
        "omega_from_speed"] == doc["omega_from_speed"]
    ev = evaluate(tmp_path / "m", [slipping, rolling], tmp_path / "ev")
    assert ev["omega_from_speed"] == doc["omega_from_speed"]
    for key in ("fit_sim_pct", "rmse_nm", "pearson_r"):
        assert ev["narx"]["lap_slip"][key] == ev["narx"]["lap"][key]  # the slip is not seen
        assert ev["narx"]["lap_slip"][key] == pytest.approx(doc["narx"]["train"][key], rel=1e-9)
    # the model reads the data so itself: its export too (tests/ident/test_export.py)
    model = json.loads((tmp_path / "m" / "narx" / "model.json").read_text())
    assert model["hyperparameters"]["omega_from_speed_radps_per_mps"] == pytest.approx(k, rel=1e-12)
    # without the option the same lap with slip is another input to the model
    plain = train([slipping], [val], tmp_path / "p", **quick)
    assert plain["omega_from_speed"] is None
    ev_plain = evaluate(tmp_path / "p", [slipping, rolling], tmp_path / "evp")
    assert ev_plain["narx"]["lap_slip"]["rmse_nm"] != ev_plain["narx"]["lap"]["rmse_nm"]
    # by default a training with a log whose motor speed the import derived from its speed reads
    # every dataset so (the laps' slip would be an input the log never has); false: as they are
    log_meta = {**meta, "log": json.dumps({"derived": {"omega_radps": "vx_mps x gear_ratio / wheel_radius_m"}})}
    log = write_dataset(tmp_path / "log.parquet", train_data, "measured/TripX", metadata=log_meta,
                        vx_mps=vx, omega_radps=vx * k)
    auto = train([log, slipping], [val], tmp_path / "a", **quick)
    assert auto["omega_from_speed"]["radps_per_mps"] == pytest.approx(k, rel=1e-12)
    assert auto["omega_from_speed"]["why"].startswith("1 of 2 training datasets derive their motor speed")
    assert train([log, slipping], [val], tmp_path / "n", omega_from_speed=False, **quick)["omega_from_speed"] is None
    # refused: data of no known car, inputs without the motor speed, a value that is no bool
    logger = write_dataset(tmp_path / "logger.parquet", train_data, "logger")
    with pytest.raises(InputError, match=r"logger.parquet: metadata vehicle: missing; .*omega_from_speed"):
        train([logger], [], tmp_path / "x", omega_from_speed=True, **quick)
    with pytest.raises(InputError, match=r"option omega_from_speed: inputs \['pedal_pct', 'vx_mps'\]; expected "
                                         r"omega_radps and vx_mps among them"):
        train([rolling], [], tmp_path / "x", omega_from_speed=True, inputs=["pedal_pct", "vx_mps"], **quick)
    with pytest.raises(InputError, match="option omega_from_speed: got 'yes'; expected true or false"):
        train([rolling], [], tmp_path / "x", omega_from_speed="yes", **quick)
    assert not (tmp_path / "x").exists()
