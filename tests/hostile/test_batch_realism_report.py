"""`evtorque batch`, `realism`, `report` and `run`: sizes in batch files are bounded (a hundred
million seeds was killed by the kernel at 23 GB), files that are not what they should be are one
line, and output folders follow the same rule as everywhere."""

import json

import pytest


def _batch(tmp_path, body: str):
    path = tmp_path / "batch.toml"
    path.write_text(body)
    return path


@pytest.mark.parametrize("job, pattern", [
    ('seeds = {first = 0, count = 100000000}', r"seeds = .*; expected \{first = N, count = M\} with 1 <= M <= 10000"),
    ('seeds = {first = 2147483647, count = 2}', r"seeds up to 2147483647"),
    ("seeds = [2147483648]", r"seeds = \[2147483648\]; expected an integer in 0\.\.2147483647"),
    ("seeds = -1", r"seeds = -1; expected an integer in 0\.\.2147483647"),
    ("seeds = 0\nduration_s = nan", r"duration_s: nan; expected simulated seconds in 1\.\.86400"),
    ("seeds = 0\nduration_s = 0", r"duration_s: 0; expected simulated seconds"),
])
def test_batch_sizes(cli, tmp_path, job, pattern):
    path = _batch(tmp_path, f'[[job]]\nkind = "generate"\nname = "lap"\nscenarios = ["rwd_loop"]\n{job}\n')
    cli.refused(pattern, "batch", path, "--out", tmp_path / "out", watch=[tmp_path])


def test_batch_with_too_many_jobs_in_all(cli, tmp_path):
    jobs = "".join(f'[[job]]\nkind = "cycle"\nname = "c{k}"\ncycles = ["artemis-urban"]\n'
                   f"seeds = {{first = 0, count = 5000}}\n" for k in range(3))
    cli.refused(r"more than 10000 jobs in the batch", "batch", _batch(tmp_path, jobs), "--out", tmp_path / "out",
                watch=[tmp_path])


def test_batch_file_that_is_not_a_batch(cli, tmp_path, fifo):
    (tmp_path / "bin.toml").write_bytes(b"\x00\xff\xfe")
    code, _, err = cli("batch", tmp_path / "bin.toml")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "bin.toml" in err


def test_realism_bad_files_and_out(cli, urban_dataset, tmp_path, fifo):
    cli.refused(r"pipe\.parquet: is a FIFO \(named pipe\); expected a dataset\.parquet, a trace\.parquet or a "
                r"drive-cycle CSV", "realism", fifo, watch=[tmp_path])
    cli.refused(r"is a directory; expected a dataset\.parquet", "realism", tmp_path, watch=[tmp_path])
    (tmp_path / "plain").write_text("mine")
    cli.refused(r"plain: exists and is not a folder", "realism", urban_dataset, "--out", tmp_path / "plain",
                watch=[tmp_path])
    cli.refused(r"holds the input", "realism", urban_dataset, "--out", urban_dataset.parent, "--overwrite",
                watch=[urban_dataset.parent])


def test_report_of_a_folder_without_stages(cli, tmp_path):
    cli.refused(r"not an evtorque output folder \(none of run\.json, manifest\.json, .*; no lap/, cycles/", "report", tmp_path, watch=[tmp_path])
    cli.refused(r"not a folder; expected an output folder of evtorque", "report", tmp_path / "none", watch=[tmp_path])


def test_run_into_a_folder_of_other_files(cli, tmp_path):
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "data.csv").write_text("mine")
    cli.refused(r"holds other files \(first: data\.csv\); expected a new or empty folder or an earlier run output",
                "run", "--out", tmp_path / "run", watch=[tmp_path])


@pytest.mark.parametrize("rounds", ["-1", "11"])
def test_run_with_fill_rounds_out_of_range(cli, tmp_path, rounds):
    cli.refused(rf"fill_rounds: got {rounds}; expected a whole number of rounds, 0\.\.10", "run", "--out",
                tmp_path / "run", "--fill-rounds", rounds, watch=[tmp_path])


# ---- the batch folder follows the output-folder rule ---------------------------------------
_CYCLE_JOB = '[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["artemis-urban"]\n'


def test_batch_out_of_the_file_is_never_above_the_current_folder_nor_a_folder_of_others(cli, tmp_path, monkeypatch):
    """`[batch] out = "/"` wrote datasets/, jobs/ and manifest.json into /: the root is above every
    current folder, as ../.. is above this one (a folder of the test's own: a batch that ignored the
    rule would write there, not into /)."""
    from evtorque.pipeline.errors import InputError
    from evtorque.pipeline.outputs import check_output_dir

    with pytest.raises(InputError, match=r"^/: is the current folder, the home folder or one above them"):
        check_output_dir("/", "batch")
    deep = tmp_path / "a" / "b"
    deep.mkdir(parents=True)
    monkeypatch.chdir(deep)
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "notes.txt").write_text("mine")
    cli.refused(r"batch\.toml: \[batch\] out = '\.\./\.\.': .*: is the current folder, the home folder or one above "
                r"them", "batch", _batch(deep, f'[batch]\nout = "../.."\n{_CYCLE_JOB}'), watch=[tmp_path])
    cli.refused(r"batch\.toml: \[batch\] out = '\.\./\.\./other': .*: holds other files \(first: notes\.txt\); "
                r"expected a new or empty folder or an earlier batch output$", "batch",
                _batch(deep, f'[batch]\nout = "../../other"\n{_CYCLE_JOB}'), watch=[tmp_path])


def test_batch_out_holding_a_strangers_files_the_batch_file_or_the_current_folder(cli, tmp_path, monkeypatch):
    (tmp_path / "thesis").mkdir()
    (tmp_path / "thesis" / "thesis.tex").write_text("mine")
    path = _batch(tmp_path, _CYCLE_JOB)
    cli.refused(r"thesis: holds other files \(first: thesis\.tex\); expected a new or empty folder or an earlier "
                r"batch output$", "batch", path, "--out", tmp_path / "thesis", watch=[tmp_path])
    cli.refused(r"holds the input .*batch\.toml", "batch", path, "--out", tmp_path, watch=[tmp_path])
    monkeypatch.chdir(tmp_path / "thesis")
    cli.refused(r"\.: is the current folder", "batch", path, "--out", ".", watch=[tmp_path])


def test_a_batch_workspace_is_known_by_its_manifest(tmp_path):
    """A batch resumes into its own folder (tests/pipeline/test_batch.py runs it), one whose first
    job never finished included: the manifest is written before anything else."""
    from evtorque.pipeline.errors import InputError
    from evtorque.pipeline.outputs import check_output_dir

    out = tmp_path / "out"
    out.mkdir()
    (out / ".tmp").mkdir()
    (out / "manifest.json").write_text(json.dumps({"format": "evtorque-batch-manifest", "batch_sha256": "0"}))
    assert check_output_dir(out, "batch") == out
    (out / "manifest.json").write_text(json.dumps({"format": "something else"}))
    with pytest.raises(InputError, match="holds other files"):
        check_output_dir(out, "batch")


# ---- every job's inputs and options are checked when the batch is loaded ---------------------
@pytest.mark.parametrize("jobs, pattern", [
    ('[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["missing.csv"]\n',
     r"job\[0\] 'c': cycles: .*missing\.csv: no such file \(not found\); expected a CSV file"),
    ('[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["nospeed.csv"]\n', r"job\[0\] 'c': cycles: .*nospeed\.csv: "),
    ('[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["artemis-urbn"]\n',
     r"cycles: 'artemis-urbn' is not a built-in cycle; expected one of artemis-urban"),
    ('[[job]]\nkind = "generate"\nname = "g"\nscenarios = ["nosuch"]\n',
     r"job\[0\] 'g': scenarios: nosuch: no such scenario folder or built-in scenario"),
    ('[[job]]\nkind = "generate"\nname = "g"\nscenarios = ["bare"]\n', r"scenarios: .*bare/scenario\.toml: table "
     r"\[network\] missing"),
    ('[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["artemis-urban"]\nvehicles = ["no_such_car"]\n',
     r"job\[0\] 'c': vehicles: vehicle 'no_such_car'"),
    (_CYCLE_JOB + '[[job]]\nkind = "train"\nname = "t"\ndata = ["c"]\noptions = {units = -3}\n',
     r"job\[1\] 't': options: option units: got -3; expected an integer >= 1"),
    (_CYCLE_JOB + '[[job]]\nkind = "train"\nname = "t"\ndata = ["c"]\noptions = {nb = [1, 2]}\n',
     r"job\[1\] 't': options: option nb: .*expected"),
    (_CYCLE_JOB + '[[job]]\nkind = "train"\nname = "t"\ndata = ["c"]\noptions = {inputs = "pedal_pct"}\n',
     r"options: option inputs: got 'pedal_pct'; expected a list of column names"),
    (_CYCLE_JOB + '[[job]]\nkind = "coverage"\nname = "v"\ndata = ["c"]\noptions = {pedal_bin_pct = 0}\n',
     r"job\[1\] 'v': options: pedal_bin_pct: got 0; expected a bin width > 0"),
    (_CYCLE_JOB + '[[job]]\nkind = "coverage"\nname = "v"\ndata = ["c"]\noptions = {torque_bin_nm = 1e-4}\n',
     r"options: bin widths 5 %, 25 rad/s, 0\.0001 Nm: a grid of .* bins; expected at most 2,000,000"),
    ('[[job]]\nkind = "train"\nname = "t"\ndata = ["text.parquet"]\n',
     r"job\[0\] 't': data: .*text\.parquet: not a readable Parquet file"),
    ('[[job]]\nkind = "generate"\nname = "g"\nscenarios = ["rwd_loop"]\nfill_gaps = "broken.json"\n',
     r"job\[0\] 'g/rwd_loop/seed=0': fill_gaps: .*broken\.json: not valid JSON"),
    (_CYCLE_JOB + '[[job]]\nkind = "evaluate"\nname = "e"\nmodel = "empty_model"\ndata = ["c"]\n',
     r"job\[1\] 'e': model: .*empty_model: no weights\.safetensors"),
])
def test_batch_inputs_are_checked_before_any_job_runs(cli, tmp_path, jobs, pattern):
    (tmp_path / "nospeed.csv").write_text("t_s,volts\n0,1\n1,2\n")
    (tmp_path / "bare").mkdir()
    (tmp_path / "bare" / "scenario.toml").write_text('name = "bare"\n')
    (tmp_path / "text.parquet").write_text("not parquet")
    (tmp_path / "broken.json").write_text("{")
    (tmp_path / "empty_model").mkdir()
    cli.refused(pattern, "batch", _batch(tmp_path, jobs), "--out", tmp_path / "out", watch=[tmp_path])


@pytest.mark.parametrize("address, pattern", [
    ("notaurl", r"scheduler 'notaurl': not a scheduler address; expected tcp://HOST:PORT"),
    ("tcp://127.0.0.1:1", r"scheduler 'tcp://127\.0\.0\.1:1': cannot connect \(Connection refused\)"),
])
def test_batch_scheduler_that_is_not_one(cli, tmp_path, address, pattern):
    cli.refused(pattern, "batch", _batch(tmp_path, _CYCLE_JOB), "--scheduler", address, "--out", tmp_path / "out",
                watch=[tmp_path])


# ---- report of a damaged run folder: one line naming the file, nothing written -------------------
def _lap_summary(run, **changes):
    (run / "lap").mkdir(exist_ok=True)
    doc = json.loads((run / "cycles" / "artemis-urban" / "summary.json").read_text())
    (run / "lap" / "summary.json").write_text(json.dumps({**doc, **changes}))


def _truncated_trace(run):
    (run / "lap").mkdir()
    data = (run / "cycles" / "artemis-urban" / "dataset.parquet").read_bytes()
    (run / "lap" / "trace.parquet").write_bytes(data[: len(data) // 2])


@pytest.mark.parametrize("damage, pattern", [
    (lambda run: (run / "lap").mkdir() or (run / "lap" / "summary.json").write_text('{"samples": 3}'),
     r"lap/summary\.json: key 'distance_m' missing; expected the file as evtorque wrote it"),
    (lambda run: (run / "cycles" / "artemis-urban" / "summary.json").write_text("{not json"),
     r"artemis-urban/summary\.json: not valid JSON \(.* at line 1\)"),
    (_truncated_trace, r"lap/trace\.parquet: not a readable Parquet file"),
    (lambda run: _lap_summary(run, distance_m="far"), r'lap/summary\.json: distance_m = "far"; expected a number \(m\)'),
    (lambda run: _lap_summary(run, physics=[1, 2]), r"lap/summary\.json: TypeError: "),
    (lambda run: (run / "report.html").mkdir(), r"report\.html: exists and is not a file"),
])
def test_report_of_a_damaged_run_folder(cli, urban_dataset, tmp_path, damage, pattern):
    import shutil

    run = tmp_path / "run"
    shutil.copytree(urban_dataset.parent, run / "cycles" / "artemis-urban")
    damage(run)
    cli.refused(pattern, "report", run, watch=[tmp_path])  # no report.html, no .report.html.tmp
