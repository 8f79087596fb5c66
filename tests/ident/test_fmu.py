"""The FMI 2.0 co-simulation FMU: FMPy accepts and runs it, and it computes the Python free run.

The recorded data are a segment of a real lap (the small procedural loop through SUMO, the
driver and the BEV). The FMU starts warm from the inputs it is given at initialization, held
until its output settles, so its reference is the Python free run started the same way:
``simulate`` on the segment behind ``window_`` samples of the first inputs with the settled
output (`ident.fmu.settled_output`).
"""

import hashlib

import json
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Error
from fmpy.simulation import instantiate_fmu
from fmpy.validation import validate_fmu

from evtorque.ident.data import IdentData
from evtorque.ident.fmu import find_compiler, fmu_guid, read_fmu_info, settled_output
from evtorque.ident.persist import load_model
from evtorque.pipeline.cli import main
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.identify import export, read_ident_dataset, train

# the default inputs: pedal, motor speed, vehicle speed and the derived full-pedal moment (computed
# inside the FMU from the two speeds)
SMALL = dict(na=2, nb=(3, 2, 2, 2), nk=0, units=4, one_step_iters=40, horizons=(20,), free_run_iters=5,
             restarts=1, figures=False)


def _need_compiler():
    if find_compiler() is None:
        pytest.skip("no C compiler (CC, cc, gcc or clang): the FMU's binaries cannot be built here")


@pytest.fixture(scope="module")
def lap(small_scenario, tmp_path_factory):
    """400 s of a recorded lap: dataset.parquet and its identification data."""
    from evtorque.pipeline.jobs.generate import generate

    out = tmp_path_factory.mktemp("lap") / "lap"
    generate(small_scenario, 0, out, duration_s=400.0)
    path = out / "dataset.parquet"
    return path, read_ident_dataset(path).data


@pytest.fixture(scope="module")
def trained(lap, tmp_path_factory):
    out = tmp_path_factory.mktemp("model") / "model"
    train([lap[0]], [], out, **SMALL)
    return out, load_model(out / "narx")


@pytest.fixture(scope="module")
def fmu(trained, tmp_path_factory):
    _need_compiler()
    path = tmp_path_factory.mktemp("fmu") / "narx.fmu"
    return export(trained[0], "fmu", path), path


def python_warm(model, u, y0=None):
    """The Python free run over inputs u of shape (n_samples, n_inputs) started warm: behind
    ``window_`` samples of the first inputs with the output y0 (default: the output the FMU's warm
    start settles at)."""
    w = model.window_
    y0 = settled_output(model, u[0]) if y0 is None else y0
    data = IdentData(np.vstack([np.repeat(u[:1], w, axis=0), u]), np.full(w + u.shape[0], y0), "warm",
                     input_names=model.input_names_, output_name=model.output_name_,
                     sample_time_s=model.sample_time_s_)
    return model.simulate(data)[w:]


def _signals(u, ts, names):
    return np.array([(i * ts, *row) for i, row in enumerate(u)],
                    dtype=[("time", np.float64)] + [(n, np.float64) for n in names])


@pytest.fixture(scope="module")
def unzipped(fmu):
    """(folder of the extracted FMU, its model description) for instances made in the tests."""
    path = str(fmu[1])
    folder = extract(path)
    yield folder, read_model_description(path)
    shutil.rmtree(folder, ignore_errors=True)


class _Slave:
    """One FMPy instance with a logger that keeps the FMU's messages."""

    def __init__(self, unzipped):
        self.messages = []
        self.fmu = instantiate_fmu(*unzipped, "CoSimulation", logger=self._log)

    def _log(self, component, instance, status, category, message):
        self.messages.append((status, message.decode()))

    def start(self, row=None):
        """Initialize, with the inputs `row` set in initialization mode (else at their start values)."""
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        if row is not None:
            self.fmu.setReal(list(range(len(row))), list(row))
        self.fmu.exitInitializationMode()

    def step(self, row, t, h) -> float:
        """Set the inputs, step from t by h, return the output."""
        self.fmu.setReal([0, 1, 2], list(row))
        self.fmu.doStep(t, h)
        return self.fmu.getReal([3])[0]

    def run(self, u, ts, k=1) -> np.ndarray:
        """From initialization at u[0] over the rows of u, one communication step of k samples each."""
        self.start(u[0])
        return np.array([self.step(row, i * k * ts, k * ts) for i, row in enumerate(u)])


def test_fmu_passes_fmpy_validation_and_describes_the_model(fmu, trained, lap):
    result, path = fmu
    _, model = trained
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    inputs = [(v.name, v.unit, v.valueReference) for v in md.modelVariables if v.causality == "input"]
    outputs = [(v.name, v.unit, v.valueReference) for v in md.modelVariables if v.causality == "output"]
    assert inputs == [("pedal_pct", "%", 0), ("omega_radps", "rad/s", 1), ("vx_mps", "m/s", 2)]
    assert outputs == [("torque_nm", "N.m", 3)]
    assert {u.name for u in md.unitDefinitions} == {"%", "rad/s", "m/s", "N.m"}
    assert md.defaultExperiment.stepSize == str(model.sample_time_s_) == "0.1"
    assert md.coSimulation.canHandleVariableCommunicationStepSize is False
    assert md.guid == result["guid"] == fmu_guid(model)
    assert md.generationTool.startswith("evtorque ") and md.generationDateAndTime is None  # same bytes
    # provenance: the training dataset by name and content hash, and its free-run fit
    train_set = model.provenance_["datasets"][0]
    metrics = json.loads((trained[0] / "metrics.json").read_text())["narx"]["train"]
    assert f"Trained on: {train_set['name']} (content hash {train_set['content_hash'][:12]}" in md.description
    assert f"Free-run fit: train {metrics['fit_sim_pct']:.2f} %" in md.description
    # three inputs on the interface; the derived one is computed inside, and the description says so
    assert [v.name for v in md.modelVariables if v.causality == "input"] == ["pedal_pct", "omega_radps", "vx_mps"]
    assert "from pedal_pct, omega_radps, vx_mps (evtorque), computing full_pedal_nm from them" in md.description
    info = read_fmu_info(path)
    assert info["platforms"] == ["linux64"] and result["platforms"] == ["linux64"]
    assert {"narx_model.c", "narx_model.h", "evtorque_fmu.c", "fmi2_api.h"} <= set(info["sources"])
    with zipfile.ZipFile(path) as zf:
        doc = json.loads(zf.read("documentation/provenance.json"))
    assert doc["guid"] == md.guid and doc["metrics"]["train"] == metrics


def test_guid_follows_the_model_content(fmu, trained, tmp_path):
    result, _ = fmu
    again = export(trained[0], "fmu", tmp_path / "again.fmu")
    linear = export(trained[0], "fmu", tmp_path / "linear.fmu", model="linear")
    single = export(trained[0] / "narx", "fmu", tmp_path / "single.fmu")  # the model directory alone
    assert again["guid"] == result["guid"] == single["guid"]  # same weights, same GUID
    assert linear["guid"] != result["guid"]
    # the training's metrics are found beside a single model directory too
    assert read_fmu_info(tmp_path / "single.fmu")["description"] == read_fmu_info(fmu[1])["description"]


def test_fmpy_over_a_recorded_lap_segment_gives_the_python_free_run(fmu, trained, lap):
    _, path = fmu
    _, model = trained
    data = lap[1]
    u = data.u[:1500]  # from the start of the lap: the car at rest
    ts = model.sample_time_s_
    res = simulate_fmu(str(path), input=_signals(u, ts, data.input_names), stop_time=len(u) * ts,
                       output_interval=ts)
    ref = python_warm(model, u)
    assert res["time"][1] == pytest.approx(ts) and len(res) == len(u) + 1
    # before the first step: the warm start's output at the first inputs (the car at rest)
    assert res["torque_nm"][0] == pytest.approx(settled_output(model, u[0]), abs=1e-9)
    assert np.ptp(ref) > 50.0  # a real drive: the moment moves by tens of Nm
    # after the step from t_k: the output of sample k (inputs at t_k)
    assert np.max(np.abs(res["torque_nm"][1:] - ref)) < 1e-9


def test_two_instances_in_one_process_are_independent(unzipped, trained, lap):
    _, model = trained
    ts = model.sample_time_s_
    a, b = _Slave(unzipped), _Slave(unzipped)  # one shared library, two instances
    ua, ub = lap[1].u[:600], lap[1].u[2000:2600]
    a.start(ua[0])
    b.start(ub[0])
    # interleaved: any state shared between instances would mix the two runs
    ya = np.empty(len(ua))
    yb = np.empty(len(ub))
    for k in range(len(ua)):
        ya[k] = a.step(ua[k], k * ts, ts)
        yb[k] = b.step(ub[k], k * ts, ts)
    assert np.max(np.abs(ya - python_warm(model, ua))) < 1e-9
    assert np.max(np.abs(yb - python_warm(model, ub))) < 1e-9
    for s in (a, b):
        s.fmu.terminate()
        s.fmu.freeInstance()


def test_reset_gives_the_same_run_again(unzipped, trained, lap):
    _, model = trained
    s = _Slave(unzipped)
    u = lap[1].u[100:400]
    first = s.run(u, model.sample_time_s_)
    s.fmu.reset()
    s.start()
    # back at the start values: the warm start at inputs 0 (the car at rest)
    assert s.fmu.getReal([3])[0] == pytest.approx(settled_output(model, np.zeros(3)), abs=1e-9)
    s.fmu.reset()
    again = s.run(u, model.sample_time_s_)
    assert np.array_equal(first, again)
    assert np.max(np.abs(first - python_warm(model, u))) < 1e-9
    s.fmu.freeInstance()


def test_step_of_k_samples_holds_the_inputs_and_other_steps_are_refused(unzipped, trained, lap):
    _, model = trained
    ts = model.sample_time_s_
    s = _Slave(unzipped)
    u = lap[1].u[:200]
    out = s.run(u, ts, k=3)  # three samples per communication step
    held = python_warm(model, np.repeat(u, 3, axis=0))[2::3]
    assert np.max(np.abs(out - held)) < 1e-9
    with pytest.raises(FMICallException) as refused:
        s.fmu.doStep(3 * len(u) * ts, 1.5 * ts)
    assert refused.value.status == fmi2Error
    assert [(status, m) for status, m in s.messages if "not a multiple" in m] == [(
        fmi2Error, "fmi2DoStep: communicationStepSize 0.15000000000000002 s is not a multiple of the "
        "sample time; expected k * 0.10000000000000001 s with an integer k >= 1")]
    s.fmu.freeInstance()


def test_source_only_needs_no_compiler_and_its_sources_build_the_fmu(trained, lap, tmp_path, monkeypatch):
    _, model = trained
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))  # no cc, gcc or clang
    with pytest.raises(InputError, match=r"C compiler: none found .*--source-only"):
        export(trained[0], "fmu", tmp_path / "narx.fmu")
    assert sorted(p.name for p in tmp_path.iterdir()) == []
    result = export(trained[0], "fmu", tmp_path / "narx.fmu", source_only=True)
    assert result["source_only"] is True and result["platforms"] == []
    monkeypatch.undo()
    path = tmp_path / "narx.fmu"
    assert validate_fmu(str(path)) == []
    with zipfile.ZipFile(path) as zf:
        assert not [n for n in zf.namelist() if n.startswith("binaries/")]
    # the sources are all another platform needs: build them as a user would, then run
    _need_compiler()
    unzipdir = extract(str(path))
    try:
        src, lib = Path(unzipdir) / "sources", Path(unzipdir) / "binaries" / "linux64" / "narx.so"
        lib.parent.mkdir(parents=True)
        subprocess.run([*find_compiler(), "-std=c99", "-O2", "-fPIC", "-shared", "-o", str(lib),
                        str(src / "evtorque_fmu.c"), str(src / "narx_model.c"), "-lm"], check=True,
                       capture_output=True)
        u = lap[1].u[:300]
        ts = model.sample_time_s_
        res = simulate_fmu(unzipdir, input=_signals(u, ts, model.input_names_), stop_time=len(u) * ts,
                           output_interval=ts)
        assert np.max(np.abs(res["torque_nm"][1:] - python_warm(model, u))) < 1e-9
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


def test_cli_writes_the_fmu_and_says_where(trained, tmp_path, capsys):
    _need_compiler()
    out = tmp_path / "bench.fmu"
    assert main(["export", "--model", str(trained[0]), "--format", "fmu", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    guid = read_fmu_info(out)["guid"]
    assert f"exported fmu -> {out}" in printed and f'guid: "{guid}"' in printed


@pytest.mark.parametrize("case", ["untrained", "corrupted", "format", "missing folder", "compiler fails"])
def test_bad_input_is_one_line_exit_2_and_leaves_nothing(case, trained, tmp_path, capsys, monkeypatch):
    model_dir, out_dir = trained[0], tmp_path / "out"
    out_dir.mkdir()
    out = out_dir / "narx.fmu"
    fmt = "fmu"
    expected = {
        "untrained": r"empty: no model.json",
        "corrupted": r"weights.safetensors: sha256 differs",
        "format": r"format: got 'onnx'; expected one of 'c', 'json', 'fmu'",
        "missing folder": r"out: folder .*nowhere does not exist",
        "compiler fails": r"C compiler false: exit status 1 building narx.so",
    }[case]
    if case == "untrained":
        model_dir = tmp_path / "empty"
        model_dir.mkdir()
    elif case == "corrupted":
        model_dir = tmp_path / "broken"
        shutil.copytree(trained[0] / "narx", model_dir)
        weights = model_dir / "weights.safetensors"
        data = bytearray(weights.read_bytes())
        data[-1] ^= 0xFF
        weights.write_bytes(bytes(data))
    elif case == "format":
        fmt = "onnx"
    elif case == "missing folder":
        out = out_dir / "nowhere" / "narx.fmu"
    else:
        _need_compiler()
        out.write_bytes(b"an earlier FMU")  # must survive the failed export untouched
        monkeypatch.setenv("CC", "false")
    before = {p.name: p.read_bytes() for p in out_dir.iterdir()}
    overwrite = ["--overwrite"] if case == "compiler fails" else []  # the earlier file is not an FMU
    assert main(["export", "--model", str(model_dir), "--format", fmt, "--out", str(out), *overwrite]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and err.startswith("evtorque: error: ")
    assert re.search(expected, err), err
    assert {p.name: p.read_bytes() for p in out_dir.iterdir()} == before  # no .fmu, no temporary


def test_every_variable_has_a_unit_and_a_range_from_the_car_and_the_data(fmu, trained):
    _, path = fmu
    _, model = trained
    md = read_model_description(str(path))
    units = {u.name for u in md.unitDefinitions}
    data = model.data_ranges_
    peak = model.envelope_.torque_peak_nm
    for v in md.modelVariables:
        assert v.unit in units, v.name
        lo, hi = float(v.min), float(v.max)
        assert lo <= data[v.name][0] and data[v.name][1] <= hi, v.name  # never narrower than the data
        if v.causality == "input":
            assert lo <= float(v.start) <= hi
    ranges = {v.name: (float(v.min), float(v.max)) for v in md.modelVariables}
    assert ranges["pedal_pct"] == (0.0, 100.0)
    full = model.derived["full_pedal_nm"]
    assert ranges["omega_radps"][1] == pytest.approx(max(full["omega_max_radps"], data["omega_radps"][1]))
    assert ranges["vx_mps"][1] == pytest.approx(max(full["limiter_speed_mps"], data["vx_mps"][1]))
    assert ranges["torque_nm"] == (-peak, peak) and peak == 280.0  # leaf_2011's peak moment


def test_started_mid_drive_the_fmu_starts_in_the_drive_s_state(unzipped, trained):
    """Steady at 60 km/h with the pedal at 30 %: the FMU initialized there starts where the Python
    model started warm starts, without the jump of a start from rest."""
    from evtorque.vehicle import load_vehicle_params, pedal_torque_request_nm

    _, model = trained
    car = load_vehicle_params("leaf_2011")
    vx = 60.0 / 3.6
    omega = vx * car.gear_ratio / car.wheel_radius_m
    u = np.tile([30.0, omega, vx], (3, 1))  # 0.3 s
    ts = model.sample_time_s_
    s = _Slave(unzipped)
    out = s.run(u, ts)
    y0 = s.fmu.getReal([3])[0]
    settled = settled_output(model, u[0])
    # the same run as the Python model's warm start with the output it settles at
    assert np.max(np.abs(out - python_warm(model, u, settled))) < 1e-9
    # and close to the Python run warm-started with the car's own moment at that pedal and speed
    car_nm = float(pedal_torque_request_nm(np.array([30.0]), np.array([omega]), car)[0])
    from_car = python_warm(model, u, car_nm)
    assert np.max(np.abs(out - from_car)) < 0.1 * car.motor_torque_peak_nm
    assert np.ptp(out) < 1.0 and abs(out[0] - y0) < 1.0  # held inputs, a held output
    s.fmu.freeInstance()
    # a start from rest (the FMU before the warm start) jumps: the same inputs after rest
    cold = _Slave(unzipped)
    cold.start()
    y_cold = np.array([cold.step(row, i * ts, ts) for i, row in enumerate(u)])
    assert np.max(np.abs(y_cold - out)) > 5 * max(np.ptp(out), 1.0)
    cold.fmu.freeInstance()


def test_two_exports_of_one_model_give_the_same_bytes(trained, tmp_path):
    _need_compiler()
    digests = []
    for run in ("a", "b"):
        (tmp_path / run).mkdir()
        path = tmp_path / run / "narx.fmu"
        export(trained[0], "fmu", path)
        digests.append(hashlib.sha256(path.read_bytes()).hexdigest())
        assert validate_fmu(str(path)) == []
    assert digests[0] == digests[1]
    src = [export(trained[0], "fmu", tmp_path / run / "src.fmu", source_only=True) for run in ("a", "b")]
    assert (tmp_path / "a" / "src.fmu").read_bytes() == (tmp_path / "b" / "src.fmu").read_bytes()
    assert src[0]["guid"] == src[1]["guid"]


def test_a_friction_input_left_unconnected_is_a_dry_road(tmp_path):
    """A model of slippery roads (the tyres' limit at the friction): its road_friction starts at
    1.0 with the unit "1", so an FMU whose friction input is not connected gives the dry road's
    moment, not one held near 0."""
    from evtorque.ident import NarxModel
    from evtorque.ident.derived import TYRE_LIMIT
    from evtorque.ident.fmu import export_fmu
    from tests.ident.test_derived import _slippery_data, _synthetic_tyres

    _need_compiler()
    limit = {TYRE_LIMIT: _synthetic_tyres().as_dict()}
    model = NarxModel(na=1, nb=[2, 2, 2, 0], nk=0, units=3, one_step_iters=30, horizons=(20,), free_run_iters=5,
                      output_limit=limit).fit(_slippery_data(0), _slippery_data(1))
    path = tmp_path / "mu.fmu"
    export_fmu(model, path)
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    mu = next(v for v in md.modelVariables if v.name == "road_friction")
    assert (mu.causality, float(mu.start), mu.unit, float(mu.min), float(mu.max)) == ("input", 1.0, "1", 0.0, 1.5)
    assert "1" in {u.name for u in md.unitDefinitions}
    test = _slippery_data(2)
    u = test.u[:400]
    ts = model.sample_time_s_
    dry = u.copy()
    dry[:, 3] = 1.0
    res = simulate_fmu(str(path), input=_signals(u[:, :3], ts, model.input_names_[:3]), stop_time=len(u) * ts,
                       output_interval=ts)  # no road_friction among the inputs: its start value
    ref = python_warm(model, dry)
    assert np.max(np.abs(res["torque_nm"][1:] - ref)) < 1e-9
    assert np.max(ref) > 50.0  # the dry road's moment, not one held near 0


def test_a_model_that_reads_the_motor_speed_off_the_speed_does_so_in_the_fmu(lap, tmp_path):
    """train --omega-from-speed: the unit reads omega_radps as vx_mps through the car's reduction,
    as train and evaluate do, so a motor speed with 5 % slip in it gives the very free run of the
    recorded one (in the FMU and in Python), and its description says so."""
    _need_compiler()
    train([lap[0]], [], tmp_path / "m", omega_from_speed=True, **SMALL)
    model = load_model(tmp_path / "m" / "narx")
    k = model.omega_from_speed_radps_per_mps
    u = lap[1].u[:600]
    i_w, i_v = (list(lap[1].input_names).index(c) for c in ("omega_radps", "vx_mps"))
    assert k == pytest.approx(np.median(u[u[:, i_v] > 5, i_w] / u[u[:, i_v] > 5, i_v]), rel=0.02)  # the car's
    slipping = u.copy()
    slipping[:, i_w] *= 1.05
    path = tmp_path / "narx.fmu"
    export(tmp_path / "m", "fmu", path)
    ts = model.sample_time_s_
    runs = [simulate_fmu(str(path), input=_signals(x, ts, lap[1].input_names), stop_time=len(x) * ts,
                         output_interval=ts)["torque_nm"][1:] for x in (u, slipping)]
    ref = python_warm(model, u)
    assert np.ptp(ref) > 20.0
    np.testing.assert_array_equal(runs[0], runs[1])  # the motor-speed input is not read
    assert np.max(np.abs(runs[1] - python_warm(model, slipping))) < 1e-9
    assert np.max(np.abs(runs[0] - ref)) < 1e-9
    assert f"reading omega_radps as vx_mps x {k:g} rad/m" in read_model_description(str(path)).description


def test_a_free_run_that_diverges_stops_the_unit_with_an_error(trained, lap, tmp_path):
    """A network whose free run runs away (here: its own output fed back with a gain of 3) is not
    handed on as a number: the hold within the envelope would show the envelope's bound, Python's
    metrics report it as left; the unit says where it diverged and refuses to go on."""
    _need_compiler()
    from evtorque.ident.fmu import export_fmu

    model = load_model(trained[0] / "narx")
    model.params_.linear[0] = 3.0  # y(t-1) in normalised units: unstable
    u = lap[1].u[:800]
    data = IdentData(u, np.zeros(len(u)), "run", input_names=model.input_names_, output_name=model.output_name_,
                     sample_time_s=model.sample_time_s_)
    with np.errstate(all="ignore"):
        own, held = model.simulate(data, envelope=False), model.simulate(data)
    # the network runs away, and for a while the held output shows the envelope's bound instead
    assert (np.isfinite(held) & ~(np.abs(own) < 1e6)).any()
    path = tmp_path / "runaway.fmu"
    export_fmu(model, path)
    s = _Slave((extract(str(path)), read_model_description(str(path))))
    with pytest.raises(FMICallException) as stopped:
        s.run(u, model.sample_time_s_)
    assert stopped.value.status == fmi2Error
    said = [m for status, m in s.messages if status == fmi2Error]
    assert len(said) == 1 and re.fullmatch(r"fmi2DoStep: the model's free run diverged at t = [0-9.e+-]+ s \(the "
                                           r"network's output is not finite\); expected a model that is stable "
                                           r"at these inputs: the unit stops here", said[0])
    with pytest.raises(FMICallException):  # and it does not go on
        s.fmu.doStep(0.0, model.sample_time_s_)
    s.fmu.freeInstance()
