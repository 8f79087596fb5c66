"""`evtorque batch`, `realism`, `report` and `run`: sizes in batch files are bounded (a hundred
million seeds was killed by the kernel at 23 GB), files that are not what they should be are one
line, and output folders follow the same rule as everywhere."""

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
    cli.refused(r"no stage outputs \(lap/, cycles/, coverage/, model/\)", "report", tmp_path, watch=[tmp_path])
    cli.refused(r"not a folder; expected a run folder", "report", tmp_path / "none", watch=[tmp_path])


def test_run_into_a_folder_of_other_files(cli, tmp_path):
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "data.csv").write_text("mine")
    cli.refused(r"holds other files \(first: data\.csv\); expected a new or empty folder or an earlier run output",
                "run", "--out", tmp_path / "run", watch=[tmp_path])


@pytest.mark.parametrize("rounds", ["-1", "11"])
def test_run_with_fill_rounds_out_of_range(cli, tmp_path, rounds):
    cli.refused(rf"fill_rounds: got {rounds}; expected a whole number of rounds, 0\.\.10", "run", "--out",
                tmp_path / "run", "--fill-rounds", rounds, watch=[tmp_path])
