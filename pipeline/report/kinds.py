"""The report of an output folder of any evtorque command, not only of `evtorque run`.

A folder is known by the JSON summary its command writes and a key only that one has
(`pipeline.outputs.OUTPUT_MARKERS`); `folder_kinds` finds them, `kind_page` writes the page of
one: the summary's headline figures, the sections of the run report that apply (realism, physics,
surface, coverage, identification, calibration), interactive time series and route where the
folder has a dataset or a trace, and links to every file.
"""

from __future__ import annotations

import html
from pathlib import Path

from evtorque.pipeline.errors import read_json_object
from evtorque.pipeline.outputs import OUTPUT_MARKERS, earlier_output
from evtorque.pipeline.report.page import Section, anchor_of, file_link, href, page_html, section
from evtorque.pipeline.report.reading import load_json, reading

# the order a folder's kind is looked for in: a run before the stages it holds, rounds before datasets
KINDS = ("run", "batch", "calibrate", "replay", "train", "evaluate", "rounds", "dataset", "coverage", "realism",
         "logs", "dyno", "import", "new")
TITLES = {"run": "run", "batch": "batch", "calibrate": "calibration", "replay": "replay", "train": "training",
          "evaluate": "evaluation", "rounds": "gap-filling rounds", "dataset": "dataset", "coverage": "coverage",
          "realism": "realism", "logs": "log import", "dyno": "dynamometer runs", "import": "OSM scenario import",
          "new": "procedural scenario"}
LOGS_PLOTTED_MAX = 4  # time series of the first logs of a log import; the others are linked


def folder_kinds(folder: Path) -> list[str]:
    """The kinds of output `folder` is (most specific first); [] if none. A summary file that is
    there but cannot be read is an InputError naming it."""
    found = [k for k in KINDS if earlier_output(folder, k)]
    if not found:
        for name in summary_files():
            if name.endswith(".json") and (folder / name).exists():
                load_json(folder / name)  # not JSON, nested too deeply, ...: one line naming it
    return found


def summary_files() -> list[str]:
    """The names of the summaries an output folder is known by (run.json, summary.json, ...)."""
    return list(dict.fromkeys(OUTPUT_MARKERS[k][0] for k in KINDS))


def kind_page(folder: Path, kind: str) -> str:
    """The page of `folder`, an output of `kind` (one of KINDS but run)."""
    if kind == "calibrate":
        from evtorque.pipeline.report.calibration import calibration_page

        return calibration_page(folder)
    sections = _SECTIONS[kind](folder)
    return page_html(f"evtorque {TITLES[kind]} report", f"{html.escape(str(folder.resolve()))} — the output of "
                     f"evtorque {_COMMAND[kind]}", sections, folder)


_COMMAND = {"batch": "batch", "replay": "replay", "train": "train", "evaluate": "evaluate",
            "rounds": "generate --rounds", "dataset": "generate or cycle", "coverage": "coverage",
            "realism": "realism", "logs": "log import", "dyno": "dyno", "import": "scenario import",
            "new": "scenario new"}


def _kpis(pairs) -> str:
    return "<div class='kpis'>" + "".join(f"<div class='kpi'>{html.escape(k)}<b>{html.escape(v)}</b></div>"
                                          for k, v in pairs) + "</div>"


def _summary_table(doc: dict, *, open_: bool = False) -> str:
    """The summary's plain figures (numbers, text, true/false) as a table of key and value, folded
    away unless `open_`."""
    rows = "".join(f"<tr><td>{html.escape(str(k))}</td><td>{html.escape(_plain(v))}</td></tr>"
                   for k, v in doc.items() if isinstance(v, (int, float, str, bool)) or v is None)
    if not rows:
        return ""
    return (f"<details{' open' if open_ else ''}><summary>Every figure of the summary</summary><table><tr><th>key"
            f"</th><th>value</th></tr>{rows}</table></details>")


def _plain(value) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    return "–" if value is None else str(value)


# ---- generate / cycle ---------------------------------------------------------------------------
def _dataset_sections(folder: Path) -> list[Section]:
    from evtorque.pipeline.report.html import (_physics_section, _realism_section, _route_section, _surface_section,
                                      dataset_body)

    path = folder / "summary.json"
    doc = load_json(path)
    with reading(path):
        name = str(doc.get("scenario") or doc.get("cycle") or doc.get("source") or folder.name)
        kpis = [("data", name), ("duration", f"{doc['duration_s']:.0f} s"), ("samples", f"{doc['samples']:,}"),
                ("distance", f"{doc['distance_m'] / 1000:.2f} km"),
                ("top speed", f"{doc['vx_max_mps'] * 3.6:.0f} km/h"),
                ("max moment", f"{doc['torque_max_nm']:.1f} Nm"), ("max pedal", f"{doc['pedal_max_pct']:.0f} %"),
                ("tracking RMSE", f"{doc['tracking_rmse_mps']:.2f} m/s")]
    runs = [(name, doc, path)]
    out = [section("Headline", _kpis(kpis) + _summary_table(doc))]
    if (folder / "trace.parquet").exists():
        out.append(section("Route", _route_section(folder, doc, path)))
    out += [section("Dataset", dataset_body(folder, folder, name)), section("Realism", _realism_section(runs)),
            section("Physics checks", _physics_section(runs)), section("Road surface", _surface_section(runs))]
    return out


def _rounds_sections(folder: Path) -> list[Section]:
    from evtorque.pipeline.report.html import _fmt, _img_file, dataset_body

    path = folder / "summary.json"
    doc = load_json(path)
    with reading(path):
        rows = "".join(
            f"<tr><td>{e['round']}</td><td>{_fmt(e.get('coverage_drivable_pct'), 1, ' %')}</td>"
            f"<td>{_fmt(e.get('coverage_pct'), 1, ' %')}</td><td>{_fmt(e.get('coverage_2d_pct'), 1, ' %')}</td>"
            f"<td>{e.get('events_done', '–')}</td><td>{e.get('events_failed', '–')}</td>"
            f"<td>{_fmt(e.get('added_lap_time_s'), 0, ' s')}</td></tr>" for e in doc["rounds"])
        figs = "".join(_img_file(folder / f, "Coverage by gap-filling round") for f in doc.get("figures") or [])
        kpis = [("rounds", str(doc["rounds_done"])), ("scenario", str(doc.get("scenario", "–"))),
                ("target reached", {True: "yes", False: "no", None: "no target"}[doc.get("target_reached")])]
    table = ("<table><tr><th>round</th><th>drivable bins</th><th>reachable 3-D bins</th><th>(S_D, ω) cells</th>"
             f"<th>manoeuvres done</th><th>failed</th><th>added lap time</th></tr>{rows}</table>")
    out = [section("Headline", _kpis(kpis) + _summary_table(doc)),
           section("Coverage by round", table + f"<div class='figs'>{figs}</div>")]
    last = max((p for p in folder.glob("round_*") if (p / "dataset.parquet").exists()),
               key=lambda p: int(p.name.split("_")[-1]) if p.name.split("_")[-1].isdigit() else -1, default=None)
    if last is not None:
        out.append(section(f"Dataset of {last.name}", dataset_body(folder, last, f"the lap of {last.name}")))
    return out


# ---- coverage, realism ------------------------------------------------------------------------
def _coverage_sections(folder: Path) -> list[Section]:
    from evtorque.pipeline.report.html import _coverage_section

    path = folder / "coverage.json"
    cov = load_json(path)
    with reading(path):
        body = _coverage_section(folder, cov)
        kpis = [("3-D coverage", f"{cov['coverage_pct']:.1f} %"), ("reachable bins", str(cov["reachable_bins"])),
                ("visited bins", str(cov.get("visited_bins", "–")))]
    md = file_link(folder, "coverage.md", "coverage.md")
    return [section("Headline", _kpis(kpis)), section("Coverage", body + f"<p class='note'>In words: {md}.</p>")]


def _realism_sections(folder: Path) -> list[Section]:
    from evtorque.pipeline.report.html import _img_file, _realism_section

    path = folder / "realism.json"
    doc = load_json(path)
    with reading(path):
        runs = [(name, {"realism": block}, path) for name, block in doc["realism"].items()]
        trip_rows = []
        for name, block in doc["realism"].items():
            for key, fig in block["trip"].items():
                if isinstance(fig, dict) and "value" in fig:
                    window = f"{_plain(fig.get('min'))} … {_plain(fig.get('max'))}"
                    trip_rows.append(f"<tr><td>{html.escape(name)}</td><td>{html.escape(key)}</td>"
                                     f"<td>{html.escape(_plain(fig['value']))}</td><td>{html.escape(window)}</td>"
                                     f"<td>{_ok(fig.get('valid'))}</td></tr>")
    trip = ("<table><tr><th>data</th><th>figure</th><th>value</th><th>RDE window</th><th>in it</th></tr>"
            + "".join(trip_rows) + "</table>")
    with reading(path):
        against = _against_body(doc["against"]) if doc.get("against") else ""
    safd = _img_file(folder / "safd.png", "Speed-acceleration frequency distribution (SAFD)", wide=True)
    judged = _img_file(folder / "against.png", "The data's figures against the measured logs' spread", wide=True)
    return [section("Realism", _realism_section(runs)), section("RDE trip", trip),
            section("Against the logs", against + (f"<div class='figs'>{judged}</div>" if judged else "")),
            section("SAFD", f"<div class='figs'>{safd}</div>" if safd else "")]


def _against_body(against: dict) -> str:
    """realism --against: each file's figures beside the logs' range, IQR and median, and the SAFD
    distance to the pooled logs beside the logs' own (their halves)."""
    spread, floor = against["spread"], (against.get("noise_floor") or {}).get("halves") or {}
    parts = [f"<p>{len(against['logs'])} measured logs. SAFD distance (Hellinger) between two halves of the logs: "
             f"{html.escape(_plain(floor.get('all')))} (the noise floor).</p>"]
    for name, figures in against["judged"].items():
        rows = []
        for key, fig in figures.items():
            s = spread.get(key, {})
            rows.append(f"<tr><td>{html.escape(str(s.get('label', key)))} ({html.escape(str(s.get('unit', '')))})</td>"
                        f"<td>{html.escape(_plain(fig.get('value')))}</td><td>{html.escape(_plain(s.get('min')))} … "
                        f"{html.escape(_plain(s.get('max')))}</td><td>{html.escape(_plain(s.get('q25')))} … "
                        f"{html.escape(_plain(s.get('q75')))}</td><td>{html.escape(_plain(s.get('median')))}</td>"
                        f"<td>{_ok(fig.get('within_range'))}</td><td>{_ok(fig.get('within_iqr'))}</td></tr>")
        distance = (against.get("safd_distance") or {}).get(name) or {}
        parts.append(f"<h3>{html.escape(name)}</h3><p>SAFD distance to the pooled logs: "
                     f"{html.escape(_plain(distance.get('all')))}.</p><table><tr><th>figure</th><th>value</th>"
                     "<th>logs' range</th><th>logs' IQR</th><th>logs' median</th><th>in the range</th><th>in the IQR</th>"
                     "</tr>" + "".join(rows) + "</table>")
    return "".join(parts)


def _ok(valid) -> str:
    from evtorque.pipeline.report.html import _check

    return _check(valid)


# ---- train, evaluate, replay ------------------------------------------------------------------
def _model_sections(folder: Path) -> list[Section]:
    import json

    from evtorque.pipeline.report.html import _results_table, model_figures

    path = folder / "metrics.json"
    metrics = load_json(path)
    with reading(path):
        tables = _results_table(metrics, None, {})
        figures = [f for f in metrics.get("figures", []) if isinstance(f, str)]
        structure = json.dumps(metrics.get("structure", {}).get("narx", {}))
    fits, others = model_figures(folder, figures)
    models = " ".join(file_link(folder, f"{m}/model.json", f"{m}/model.json") for m in ("linear", "narx")
                      if (folder / m / "model.json").is_file())
    return [section("Results", tables + (f"<p>NARX structure: {html.escape(structure)}. Models: {models}.</p>"
                                         if models else "")),
            section("Fit over time", f"<div class='figs'>{fits}</div>" if fits else ""),
            section("Errors and correlation", f"<div class='figs'>{others}</div>" if others else "")]


def _replay_sections(folder: Path) -> list[Section]:
    from evtorque.pipeline.report.html import _fmt, _img_file

    path = folder / "metrics.json"
    doc = load_json(path)
    with reading(path):
        rows = []
        for name, m in doc["logs"].items():
            p = m.get("battery_power") or {}
            rows.append(f"<tr><td>{html.escape(name)}</td><td>{html.escape(str(m.get('role', '')))}</td>"
                        f"<td>{_fmt(m['fit_pct'], 2, ' %')}</td><td>{_fmt(m['pearson_r'], 4)}</td>"
                        f"<td>{_fmt(m['max_abs_err_nm'], 1, ' Nm')}</td><td>{_fmt(p.get('fit_pct'), 1, ' %')}</td>"
                        f"<td>{_fmt(p.get('pearson_r'), 3)}</td></tr>")
        pooled = "".join(f"<p>pooled {html.escape(role)}: {m['logs']} logs, median fit {_fmt(m['median_fit_pct'])} % "
                         f"(min {_fmt(m['min_fit_pct'])}), median r {_fmt(m['median_pearson_r'], 4)}</p>"
                         for role, m in doc.get("pooled", {}).items())
    table = ("<table><tr><th>log</th><th>role</th><th>torque fit</th><th>r</th><th>max |err|</th>"
             f"<th>battery power fit</th><th>r</th></tr>{''.join(rows)}</table>")
    fig = _img_file(folder / "replay_worst.png", "Torque replay of the worst log", wide=True)
    return [section("Replay", pooled + table), section("Worst log", f"<div class='figs'>{fig}</div>" if fig else "")]


# ---- log import, batch, scenarios -------------------------------------------------------------
def _logs_sections(folder: Path) -> list[Section]:
    from evtorque.pipeline.report.html import _fmt, dataset_body

    path = folder / "logs.json"
    # not load_json: its "derived" table maps column names (distance_m) to how they were made
    doc = read_json_object(path, "the file as evtorque wrote it (run that stage again)")
    with reading(path):
        logs = doc["logs"]
        rows = "".join(
            f"<tr><td>{file_link(folder, lg['name'] + '/dataset.parquet', lg['name'])}</td><td>{lg.get('rows', '–')}</td>"
            f"<td>{_fmt(lg.get('duration_s'), 0, ' s')}</td><td>{_fmt(lg.get('kept_share_pct'), 1, ' %')}</td>"
            f"<td>{lg.get('segments', '–')}</td></tr>" for lg in logs)
        names = [str(lg["name"]) for lg in logs]
    out = [section("Logs", _kpis([("logs imported", str(doc.get("logs_imported", len(logs)))),
                                  ("vehicle", str(doc.get("vehicle", "–")))])
                   + "<table><tr><th>log</th><th>rows</th><th>duration</th><th>rows kept</th><th>segments</th></tr>"
                   + rows + "</table>")]
    for name in names[:LOGS_PLOTTED_MAX]:
        if (folder / name / "dataset.parquet").exists():
            out.append(section(f"Log {name}", dataset_body(folder, folder / name, f"log {name}"),
                               anchor=f"log-{anchor_of(name)}"))
    if len(names) > LOGS_PLOTTED_MAX:
        out.append(section("More logs", f"<p class='note'>{len(names) - LOGS_PLOTTED_MAX} more logs: their datasets "
                                        "are linked in the table above.</p>"))
    return out


def _dyno_sections(folder: Path) -> list[Section]:
    from evtorque.pipeline.report.html import dataset_body

    path = folder / "dyno.json"
    doc = load_json(path)
    with reading(path):
        runs = doc["runs"]
        rows = "".join(f"<tr><td>{file_link(folder, str(r['dataset']))}</td><td>{html.escape(str(r['from']))}</td>"
                       f"<td>{r['rows']}</td><td>{float(r['shift_s']):.0f} s</td>"
                       f"<td>{float(r.get('speed_scale', 1.0)):g}</td></tr>" for r in runs)
        first = str(runs[0]["dataset"]) if runs else None
    out = [section("Dynamometer runs", _kpis([("runs", str(doc.get("dyno_runs", len(runs)))),
                                              ("vehicle", str(doc.get("vehicle", "–")))])
                   + "<p>Each run is its source's pedal with the source's speed imposed and shifted in time: the "
                     "torque follows the pedal, not the acceleration.</p><table><tr><th>dataset</th><th>from</th>"
                     "<th>rows</th><th>speed shifted by</th><th>speed times</th></tr>" + rows + "</table>")]
    if first and (folder / first).exists():
        out.append(section("First run", dataset_body(folder, (folder / first).parent, "dynamometer run")))
    return out


def _batch_sections(folder: Path) -> list[Section]:
    path = folder / "manifest.json"
    doc = load_json(path)
    with reading(path):
        counts = ", ".join(f"{k} {v}" for k, v in (doc.get("counts") or {}).items())
        rows = []
        for name, job in doc["jobs"].items():
            links = " ".join(_output_link(folder, key, out) for key, out in (job.get("outputs") or {}).items()
                             if isinstance(out, dict) and out.get("path"))
            error = str(job.get("error") or "").splitlines()[:1]
            wall = job.get("wall_s")
            rows.append(f"<tr><td>{html.escape(name)}</td><td>{html.escape(str(job.get('kind')))}</td>"
                        f"<td class='{'ok' if job.get('status') == 'done' else 'bad'}'>{html.escape(str(job.get('status')))}"
                        f"</td><td>{'–' if wall is None else f'{wall:.1f} s'}</td><td>{links}"
                        f"{' ' + html.escape(error[0]) if error else ''}</td></tr>")
        kpis = [("status", str(doc.get("status"))), ("jobs", str(len(doc["jobs"]))), ("counts", counts or "–"),
                ("wall time", f"{doc['wall_s']:.1f} s" if isinstance(doc.get("wall_s"), (int, float)) else "–")]
    table = ("<table><tr><th>job</th><th>kind</th><th>status</th><th>wall time</th><th>outputs</th></tr>"
             + "".join(rows) + "</table>")
    reports = [p.relative_to(folder).as_posix() for p in sorted((folder / "jobs").glob("*/report.html"))]
    note = ("<p>Job reports: " + ", ".join(f"<a href='{href(r)}'>{html.escape(r)}</a>" for r in reports) + ".</p>"
            if reports else "<p class='note'>Each job folder gets a page of its own with <code>evtorque report "
                            "FOLDER/jobs/JOB</code>.</p>")
    return [section("Headline", _kpis(kpis) + f"<p>Datasets (partitioned Parquet): "
                                              f"{html.escape(str(doc.get('datasets_dir', '–')))}</p>"),
            section("Jobs", table + note)]


def _output_link(folder: Path, key: str, out: dict) -> str:
    rel = str(out["path"])
    if (folder / rel).is_file():
        return f"<a href='{href(rel)}'>{html.escape(key)}</a>"
    return f"{html.escape(key)}: {html.escape(rel)}"


def _scenario_sections(folder: Path, marker: str) -> list[Section]:
    path = folder / marker
    if marker.endswith(".json"):
        doc = load_json(path)
        body = _summary_table(doc, open_=True)
    else:
        body = f"<p>The scenario file: {file_link(folder, marker)}.</p>"
    return [section("Scenario", body)]


_SECTIONS = {
    "batch": _batch_sections, "replay": _replay_sections, "train": _model_sections, "evaluate": _model_sections,
    "rounds": _rounds_sections, "dataset": _dataset_sections, "coverage": _coverage_sections,
    "realism": _realism_sections, "logs": _logs_sections, "dyno": _dyno_sections,
    "import": lambda folder: _scenario_sections(folder, "import.json"),
    "new": lambda folder: _scenario_sections(folder, "scenario.toml"),
}
