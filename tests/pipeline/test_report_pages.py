"""`evtorque report DIR` for every kind of evtorque output folder (issue 28, item 6): each page has a
table of contents whose anchors exist, links every file of its folder (relative links to files
that exist), loads nothing from the network, embeds plotly.js once, and carries the data of its
interactive figures: the decimated curves keep every extreme of the data and span all of it. A
folder that is no output of evtorque is one line and exit 2."""

from __future__ import annotations

import html as html_lib
import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from evtorque.pipeline.cli import main
from evtorque.pipeline.report.html import build_report
from evtorque.pipeline.report.interactive import BUCKETS, minmax_indices
from evtorque.pipeline.report.kinds import folder_kinds
from tests.pipeline.report_checks import check_page, plot_ids, plot_traces
from evtorque.vehicle.constants import KMH_PER_MPS

QUICK = dict(na=1, nb=1, nk=0, units=2, one_step_iters=20, horizons=(20,), free_run_iters=3, restarts=1)


@pytest.fixture(scope="module")
def outputs(tmp_path_factory, small_scenario):
    """Small real outputs of generate, cycle, coverage, train, evaluate, realism, log import,
    replay and batch, each in a folder of its own."""
    from evtorque.pipeline.coverage.analysis import coverage
    from evtorque.pipeline.jobs.generate import cycle, generate
    from evtorque.pipeline.jobs.identify import evaluate, train
    from evtorque.pipeline.logs.importer import import_logs
    from evtorque.pipeline.realism.files import realism_job
    from tests.pipeline.measured_logs import drive_log, synthetic_car, write_tum

    root = tmp_path_factory.mktemp("kinds")
    cycle("artemis-urban", root / "cycle", plots=True)
    urban = root / "cycle" / "dataset.parquet"
    generate(small_scenario, 0, root / "generate", duration_s=300.0, plots=True)
    coverage([urban], root / "coverage")
    train([urban], [], root / "train", **QUICK)
    evaluate(root / "train", [urban], root / "evaluate")
    car = synthetic_car()
    logs = [write_tum(root / f"Trip{k}.csv.gz", drive_log(car, seed=k, duration_s=300.0)) for k in (1, 2)]
    import_logs(logs, car, root / "logs")
    realism_job([urban], root / "realism", against=[root / "logs"])
    from evtorque.pipeline.calibration.replay import replay

    replay(car, [root / "logs"], root / "replay")
    (root / "batch.toml").write_text('[[job]]\nkind = "cycle"\nname = "c"\ncycles = ["artemis-urban"]\n')
    assert main(["batch", str(root / "batch.toml"), "--out", str(root / "batch")]) == 0
    return root


@pytest.mark.parametrize("kind, folder", [
    ("dataset", "cycle"), ("dataset", "generate"), ("coverage", "coverage"), ("train", "train"),
    ("evaluate", "evaluate"), ("realism", "realism"), ("logs", "logs"), ("replay", "replay"), ("batch", "batch"),
])
def test_every_kind_of_output_folder_gets_a_page(outputs, kind, folder):
    out = outputs / folder
    assert folder_kinds(out)[0] == kind
    assert main(["report", str(out)]) == 0
    page = check_page(out)
    assert "<h2>Files</h2>" in page and "<h2>Contents</h2>" in page
    before = page
    assert build_report(out).read_text(encoding="utf-8") == before  # the same folder, the same page


def test_a_cycle_page_has_its_time_series_with_every_extreme(outputs):
    out = outputs / "cycle"
    page = check_page(out) if (out / "report.html").exists() else check_page(build_report(out).parent)
    df = pd.read_parquet(out / "dataset.parquet")
    (ts,) = [i for i in plot_ids(page) if i.startswith("ts-")]
    traces = {t["name"]: t for t in plot_traces(page, ts)}
    assert {"V_x", "target", "accelerator S_D", "motor speed ω", "motor moment M_e"} <= set(traces)
    for name, column, scale in (("V_x", "vx_mps", KMH_PER_MPS), ("motor moment M_e", "torque_nm", 1.0),
                                ("motor speed ω", "omega_radps", 1.0)):
        x, y = traces[name]["x"], traces[name]["y"]
        assert x.dtype == np.float32 and y.size <= 2 * BUCKETS + 2
        assert np.nanmax(y) == pytest.approx(df[column].max() * scale, rel=1e-5)
        assert np.nanmin(y) == pytest.approx(df[column].min() * scale, rel=1e-5, abs=1e-4)
        assert np.nanmin(x) == pytest.approx(df["t_s"].iloc[0]) and np.nanmax(x) == pytest.approx(df["t_s"].iloc[-1])
    assert "timeseries.png" in page and "Figure 6: V_x against ω" in page  # the PNGs: linked, Figure 6 shown


def test_a_generate_page_has_the_route_map_and_the_elevation(outputs):
    out = outputs / "generate"
    page = check_page(build_report(out).parent)
    ids = plot_ids(page)
    assert any(i.endswith("-map") for i in ids) and any(i.endswith("-elevation") for i in ids)
    trace = pd.read_parquet(out / "trace.parquet")
    (elevation,) = plot_traces(page, next(i for i in ids if i.endswith("-elevation")))
    assert np.nanmax(elevation["y"]) == pytest.approx(trace["z_m"].max(), rel=1e-5)
    assert np.nanmax(elevation["x"]) == pytest.approx(trace["distance_m"].iloc[-1] / 1000, rel=1e-5)
    classes = {t["name"] for t in plot_traces(page, next(i for i in ids if i.endswith("-map")))}
    assert set(trace["road_class"].astype(str)) <= classes


def test_a_training_page_shows_the_fit_plots_wide(outputs):
    out = outputs / "train"
    page = check_page(build_report(out).parent)
    metrics = json.loads((out / "metrics.json").read_text())
    fits = [f for f in metrics["figures"] if f.split("/")[-1].startswith("fit_")]
    assert fits and page.count("<figure class='wide'>") >= len(fits)
    assert f"{metrics['narx']['train']['fit_sim_pct']:.2f}" in page
    assert "Plotly.newPlot(" not in page and "plotly.js v" not in page  # no interactive figure, no script


def test_a_realism_page_sets_the_data_beside_the_logs(outputs):
    out = outputs / "realism"
    page = check_page(build_report(out).parent)
    section = page.split("<h2>Against the logs</h2>", 1)[1].split("</section>", 1)[0]
    doc = json.loads((out / "realism.json").read_text())
    assert "2 measured logs" in section and "steady share (%)" in section and "against.png" in page
    (name,) = doc["against"]["judged"]
    assert f"SAFD distance to the pooled logs: {doc['against']['safd_distance'][name]['all']:.6g}." in section


def test_a_run_folder_page_links_its_stages(outputs, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(outputs / "cycle", run / "cycles" / "artemis-urban")
    shutil.copytree(outputs / "train", run / "model")
    page = check_page(build_report(run).parent)
    assert "<h2>Identification</h2>" in page and "cycles/artemis-urban/dataset.parquet" in page


def test_a_batch_page_links_each_jobs_outputs(outputs):
    out = outputs / "batch"
    page = check_page(build_report(out).parent)
    manifest = json.loads((out / "manifest.json").read_text())
    for job in manifest["jobs"].values():
        for item in job["outputs"].values():
            if (out / item["path"]).is_file():
                assert f"href='{item['path']}'" in page


def test_a_folder_that_is_no_output_is_one_line(tmp_path, capsys):
    (tmp_path / "notes.txt").write_text("mine")
    assert main(["report", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not an evtorque output folder" in err[0] and "summary.json" in err[0]
    assert not (tmp_path / "report.html").exists()


def test_every_kind_of_output_has_a_page():
    from evtorque.pipeline.outputs import OUTPUT_MARKERS
    from evtorque.pipeline.report.kinds import _SECTIONS, KINDS

    assert set(KINDS) == set(OUTPUT_MARKERS) == set(_SECTIONS) | {"run", "calibrate"}


def test_a_damaged_summary_is_one_line_naming_it(outputs, tmp_path, capsys):
    out = tmp_path / "cycle"
    shutil.copytree(outputs / "cycle", out)
    (out / "summary.json").write_text('{"samples": 3}')
    assert main(["report", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "summary.json: key 'duration_s' missing" in err[0]
    (out / "summary.json").write_text("{not json")
    assert main(["report", str(out)]) == 2
    assert "summary.json: not valid JSON" in capsys.readouterr().err


def test_minmax_decimation_keeps_each_buckets_extremes():
    """A spike of one sample in 600,000 survives; the curve stays within two points a bucket."""
    t = np.arange(600_000) * 0.1
    y = np.sin(t / 7.0)
    y[123_457] = 9.0
    y[400_001] = -4.0
    y[5] = np.nan
    idx = minmax_indices(t, y, 1000)
    assert idx.size <= 2 * 1000 + 2 and 123_457 in idx and 400_001 in idx and 5 not in idx
    assert idx[0] == 0 and idx[-1] == t.size - 1 and np.all(np.diff(idx) > 0)
    short = np.arange(50.0)
    assert np.array_equal(minmax_indices(short, short, 1000), np.arange(50))


# ---- in a real browser: headless Chromium (Debian's `chromium`; skipped where it is not installed) ----
def _browser() -> str | None:
    return next((shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome") if shutil.which(n)), None)


_MEASURE = """<!DOCTYPE html><html><body style="margin:0"><iframe id="f" src="{src}" width="{width}" height="900"
style="border:0"></iframe><script>
const f = document.getElementById('f');
f.addEventListener('load', () => {{
  let tries = 0;
  const look = () => {{
    const d = f.contentDocument, plots = d.querySelectorAll('.js-plotly-plot');
    const drawn = [...plots].filter(p => p.querySelector('.scatterlayer .trace')).length;
    if (drawn < {plots} && tries++ < 100) {{ setTimeout(look, 100); return; }}
    const res = d.defaultView.performance.getEntriesByType('resource').map(e => e.name);
    const out = document.createElement('pre');
    out.id = 'measured';
    out.textContent = JSON.stringify({{scroll_width: d.documentElement.scrollWidth, width: d.defaultView.innerWidth,
                                       plots: plots.length, drawn: drawn, resources: res}});
    document.body.appendChild(out);
  }};
  look();
}});
</script></body></html>"""


def _measure(page: Path, width: int, plots: int, tmp_path: Path) -> dict:
    """The page in an iframe `width` px wide (a phone's viewport: headless windows are at least
    500 px wide), once its plots are drawn: its scroll width, its plots and what it loaded."""
    wrapper = tmp_path / f"measure_{width}.html"
    wrapper.write_text(_MEASURE.format(src=page.resolve().as_uri(), width=width, plots=plots))
    proc = subprocess.run([_browser(), "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
                           f"--user-data-dir={tmp_path / 'profile'}", "--window-size=1280,1000",
                           "--host-resolver-rules=MAP * ~NOTFOUND",  # no network, should the page ask for it
                           "--virtual-time-budget=30000", "--dump-dom", wrapper.as_uri()],
                          capture_output=True, text=True, timeout=300)
    found = re.search(r'<pre id="measured">(.*?)</pre>', proc.stdout)
    assert found, f"no measurement from {_browser()} (exit {proc.returncode}): {proc.stderr[-800:]}"
    return json.loads(html_lib.unescape(found.group(1)))


@pytest.mark.skipif(_browser() is None, reason="no headless browser: Debian's chromium is not installed "
                    "(apt-get install chromium); the page's layout and plots are not checked in a browser here")
@pytest.mark.parametrize("width", [375, 1200])
def test_the_page_draws_its_plots_offline_and_fits_the_screen_in_chromium(outputs, tmp_path, width):
    out = outputs / "generate"
    page = build_report(out)
    expected = len(plot_ids(page.read_text(encoding="utf-8")))
    got = _measure(page, width, expected, tmp_path)
    assert got["width"] == width
    assert got["scroll_width"] <= width, f"the page is {got['scroll_width']} px wide on a {width} px screen"
    assert got["plots"] == got["drawn"] == expected >= 3  # time series, route map, elevation
    assert all(r.startswith(("data:", "file:", "blob:")) for r in got["resources"]), got["resources"]
