"""`report.html` of a run folder: one self-contained page (figures embedded, no network).

Reads what the stages wrote (lap/, cycles/, coverage/, model/) and never recomputes them, so
`evtorque report RUN_DIR` rebuilds the page from any run folder; a stage that is missing is
said so on the page.
"""

from __future__ import annotations

import base64
import html
import json
import os
from pathlib import Path

import numpy as np

from evtorque.ident.errors import IdentError
from evtorque.ident.fmu import read_fmu_info
from evtorque.ident.metrics import beyond_text
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.identify import FMU_FILE
from evtorque.pipeline.outputs import check_not_builtin
from evtorque.pipeline.report.interactive import route_divs, timeseries_div
from evtorque.pipeline.report.page import STYLE, anchor_of, file_link, page_html, section, write_page
from evtorque.pipeline.report.reading import load_json, reading

__all__ = ["STYLE", "build_report"]

# The paper's figures (Alhanouti & Gauterin 2024, WEVJ 15(3) 103): sections 3-4.
PAPER = {
    "linear_fit_pct": 57.0,
    "narx_train_fit_pct": 98.25,
    "narx_val_fit_pct": 98.03,
    "max_abs_err_nm": 10.0,
    "pearson_r": 0.994,
    "route_duration_s": 5600.0,
    "artemis_pedal_max_pct": 77.0,
    "artemis_torque_max_nm": 109.55,
}


def _img(data: bytes, caption: str, *, wide: bool = False) -> str:
    b64 = base64.b64encode(data).decode()
    kind = " class='wide'" if wide else ""
    return (f'<figure{kind}><img alt="{html.escape(caption)}" src="data:image/png;base64,{b64}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def _img_file(path: Path, caption: str, *, wide: bool = False) -> str:
    return _img(path.read_bytes(), caption, wide=wide) if path.is_file() else ""


def _fmt(value, digits=2, unit="") -> str:
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "–"
    return f"{value:.{digits}f}{unit}"


def _check(ok: bool | None) -> str:
    if ok is None:
        return ""
    return '<span class="ok">✓</span>' if ok else '<span class="bad">✗</span>'


def _realism_section(runs: list[tuple]) -> str:
    """RDE dynamics per speed bin and human-likeness of the lap and the cycles (their summaries:
    `runs` of (name, summary, path))."""
    rows = []
    for name, summary, path in runs:
        block = (summary or {}).get("realism")
        if not block:
            continue
        with reading(path):
            dyn, hum = block["dynamics"], block["human"]
            cells = "".join(
                f"<td>{_fmt(dyn[b]['va_pos95_m2ps3'], 1)} / {_fmt(dyn[b]['va_pos95_max_m2ps3'], 1)}<br>"
                f"{_fmt(dyn[b]['rpa_mps2'], 3)} / {_fmt(dyn[b]['rpa_min_mps2'], 3)} {_check(dyn[b]['valid'])}</td>"
                for b in ("urban", "rural", "motorway"))
            rows.append(f"<tr><td>{html.escape(name)}</td>{cells}<td>{_fmt(hum['steady_share_pct'], 1, ' %')}</td>"
                        f"<td>{_fmt(hum['accel_std_mps2'], 2)}</td><td>{_fmt(hum['stops_per_km'], 2)}</td>"
                        f"<td>{_check(block['trip']['valid'])}</td></tr>")
    if not rows:
        return "<p class='note'>No realism figures in this run.</p>"
    head = ("<tr><th>data</th><th>urban: v·a_pos[95] / max (m²/s³), RPA / min (m/s²)</th><th>rural</th>"
            "<th>motorway</th><th>steady share</th><th>accel std (m/s²)</th><th>stops per km</th>"
            "<th>valid RDE trip</th></tr>")
    return ("<p>EU RDE dynamics (Reg. (EU) 2017/1151 Annex IIIA, App. 7a as amended "
            "by (EU) 2018/1832) of the BEV's speed at 1 Hz, and how steady it is (share of the moving time "
            "with |a| &lt; 0.05 m/s²; real-world cycles: 4-16 %).</p><table>" + head + "".join(rows)
            + "</table>")


def _physics_section(runs: list[tuple]) -> str:
    """The physics check of the lap and the cycles (`pipeline.dataset.checks`): figures and limits."""
    rows, limits = [], None
    for name, summary, path in runs:
        ph = (summary or {}).get("physics")
        if not ph:
            continue
        with reading(path):
            rows.append(_physics_row(name, ph))
            limits = (ph["limits"], path)
    if not rows:
        return "<p class='note'>No physics checks in this run.</p>"
    head = ("<tr><th>data</th><th>tracking RMSE (m/s)</th><th>longest behind (s)</th><th>stall (s)</th>"
            "<th>distance / target</th><th>BEV accel min / max (m/s²)</th><th>target accel min / max (m/s²)</th>"
            "<th>max |grade| by class (%)</th><th>passed</th></tr>")
    limits, path = limits
    with reading(path):
        note = (f"Limits: tracking RMSE ≤ {limits['tracking_rmse_max_mps']:g} m/s; at most {limits['behind_max_s']:g} "
                f"s more than {limits['behind_speed_mps']:g} m/s behind; a stall (below {limits['stall_speed_mps']:g} "
                f"m/s with the target above {limits['stall_target_mps']:g} m/s) of at most {limits['stall_max_s']:g} s; "
                f"distance within {100 * limits['distance_tolerance']:g} % of the target's; accelerations within "
                f"{limits['accel_max_mps2']:.1f} m/s² (1.1 g); grades within the class limits of "
                "pipeline.scenario.grades.")
    return ("<p>Did the BEV follow its target, and is the result physical "
            f"(pipeline.dataset.checks)? {html.escape(note)}</p><table>" + head + "".join(rows) + "</table>")


def _physics_row(name: str, ph: dict) -> str:
    grades = ", ".join(f"{c} {g:.1f}" for c, g in ph["max_abs_grade_pct_by_class"].items())
    verdict = _check(ph["ok"]) + (" <span class='bad'>accepted infeasible</span>" if ph.get("accepted_infeasible")
                                  else "")
    ratio = ph.get("distance_ratio")
    return (f"<tr><td>{html.escape(name)}</td><td>{_fmt(ph['tracking_rmse_mps'], 2)}</td>"
            f"<td>{_fmt(ph['behind_longest_s'], 1)}</td><td>{_fmt(ph['stall_longest_s'], 1)}</td>"
            f"<td>{_fmt(None if ratio is None else 100 * ratio, 2, ' %')}</td>"
            f"<td>{_fmt(ph['accel_min_mps2'], 1)} / {_fmt(ph['accel_max_mps2'], 1)}</td>"
            f"<td>{_fmt(ph['target_accel_min_mps2'], 1)} / {_fmt(ph['target_accel_max_mps2'], 1)}</td>"
            f"<td>{html.escape(grades)}</td><td>{verdict}</td></tr>"
            + "".join(f"<tr><td></td><td colspan='8' class='bad'>{html.escape(f)}</td></tr>" for f in ph["failures"]))


def _surface_section(runs: list[tuple]) -> str:
    """Road surface of the lap and the cycles (their summaries' ``surface``): wheel slip and the
    time traction control limited the moment."""
    rows = []
    for name, summary, path in runs:
        road = (summary or {}).get("surface")
        if not road:
            continue
        with reading(path):
            share = ", ".join(f"{mu} {100 * v:.0f} %" for mu, v in road["friction_time_share"].items())
            rows.append(f"<tr><td>{html.escape(name)}</td><td>{html.escape(str(road['lap']))}"
                        f"{' + ' + str(road['stretches']) + ' stretches' if road.get('stretches') else ''}</td>"
                        f"<td>{html.escape(share)}</td><td>{_fmt(road['tcs_active_s'], 1, ' s')} "
                        f"({_fmt(road['tcs_active_share_pct'], 2, ' %')})</td><td>{road['tcs_episodes']} "
                        f"({road.get('tcs_episodes_launch', '–')} / {road.get('tcs_episodes_climb', '–')})</td>"
                        f"<td>{_fmt(road['wheel_slip_abs_p95_pct'], 2, ' %')} / "
                        f"{_fmt(road['wheel_slip_abs_max_pct'], 2, ' %')}</td></tr>")
    if not rows:
        return "<p class='note'>No surface figures in this run.</p>"
    head = ("<tr><th>data</th><th>surface</th><th>time on each peak friction</th><th>traction control active</th>"
            "<th>episodes (launches / climbs)</th><th>driven-axle slip |p95| / |max|</th></tr>")
    return ("<p>The road's peak friction under the driven axle (1 = dry asphalt), "
            "the driven tyres' slip and the time traction control held the moment at the tyres' share of mu Fz "
            "(pipeline.scenario.surface; an episode begins below 5 m/s at a launch, on 3 % or more on a climb)."
            "</p><table>" + head + "".join(rows) + "</table>")


def _results_table(metrics: dict | None, lap: dict | None, cycles: dict) -> str:
    if not metrics:
        return "<p class='note'>No identification in this run.</p>"
    lin, narx = metrics.get("linear", {}), metrics.get("narx", {})
    val_name = next((n for n in narx if "motorway130" in n), None)
    rows = []

    def row(label, ours, paper, ok, digits=2, unit=" %"):
        rows.append(f"<tr><td>{label}</td><td>{_fmt(ours, digits, unit)}</td>"
                    f"<td>{_fmt(paper, digits, unit) if isinstance(paper, float) else paper}</td><td>{_check(ok)}</td></tr>")

    lt = lin.get("train", {}).get("fit_sim_pct")
    nt = narx.get("train", {})
    nv = narx.get(val_name, {}) if val_name else {}
    row("linear ARX, free-run fit, training (far below NARX?)", lt, PAPER["linear_fit_pct"],
        None if lt is None or nt.get("fit_sim_pct") is None else lt < nt["fit_sim_pct"] - 5)
    row("NARX free-run fit, training (lap)", nt.get("fit_sim_pct"), PAPER["narx_train_fit_pct"],
        None if nt.get("fit_sim_pct") is None else nt["fit_sim_pct"] >= PAPER["narx_train_fit_pct"])
    row(f"NARX free-run fit, validation ({val_name or 'motorway130'})", nv.get("fit_sim_pct"),
        PAPER["narx_val_fit_pct"], None if nv.get("fit_sim_pct") is None else nv["fit_sim_pct"] >= PAPER["narx_val_fit_pct"])
    row("NARX max |error|, training", nt.get("max_abs_err_nm"), "< 10 Nm",
        None if nt.get("max_abs_err_nm") is None else nt["max_abs_err_nm"] < PAPER["max_abs_err_nm"], unit=" Nm")
    row("NARX Pearson r, training", nt.get("pearson_r"), PAPER["pearson_r"],
        None if nt.get("pearson_r") is None else nt["pearson_r"] >= PAPER["pearson_r"], digits=4, unit="")
    if lap:
        row("lap duration", lap.get("duration_s"), "5600 s", None, digits=0, unit=" s")
    mw = cycles.get("artemis-motorway130")
    if mw:
        row("Artemis motorway: max pedal", mw.get("pedal_max_pct"), "77 %", None, digits=1)
        row("Artemis motorway: max moment", mw.get("torque_max_nm"), "109.55 Nm", None, digits=1, unit=" Nm")
    head = "<tr><th>figure</th><th>this run</th><th>paper</th><th>beats / meets</th></tr>"
    table = "<table>" + head + "".join(rows) + "</table>"
    blocks = []
    roles = {d.get("name"): d.get("role") for d in metrics.get("datasets", []) if isinstance(d, dict)}
    role_note = {"validation": " (validation)", "test": " (held out: reported, not used to choose weights)"}
    for model, block in (("linear", lin), ("narx", narx)):
        lines = "".join(
            f"<tr><td>{html.escape(name + role_note.get(roles.get(name), ''))}</td><td>{_fmt(m.get('fit_sim_pct'))}</td><td>{_fmt(m.get('fit_1step_pct'))}</td>"
            f"<td>{_fmt(m.get('rmse_nm'))}</td><td>{_fmt(m.get('max_abs_err_nm'))}</td><td>{_fmt(m.get('pearson_r'), 4)}</td>"
            f"<td>{_envelope_cell(m)}</td><td>{_beyond_cell(m)}</td></tr>"
            for name, m in block.items() if isinstance(m, dict) and "fit_sim_pct" in m)
        blocks.append(f"<h3>{'linear ARX' if model == 'linear' else 'NARX'}</h3><table><tr><th>dataset</th>"
                      "<th>fit free run (%)</th><th>fit 1-step (%)</th><th>RMSE (Nm)</th><th>max |err| (Nm)</th>"
                      f"<th>Pearson r</th><th>torque envelope</th><th>inputs against the training data</th></tr>"
                      f"{lines}</table>")
    wall = metrics.get("train_wall_s")
    return table + "".join(blocks) + (f"<p class='note'>training wall time {wall:.1f} s</p>" if wall else "")


def _envelope_cell(block: dict) -> str:
    """The free run against the car's torque envelope: within, outside (marked), or unknown."""
    if block.get("envelope_exceeded") is None:
        return "n/a"
    if not block["envelope_exceeded"]:
        return "within"
    excess = block.get("envelope_excess_max_nm")
    by = "diverged" if excess is None else f"+{excess:.1f} Nm"
    return f"<b>OUTSIDE</b> ({by}, {block.get('samples_outside_envelope')} samples)"


def _beyond_cell(block: dict) -> str:
    """Whether the inputs stay within the training data's range: within, beyond (marked, the
    channels and their values), or unknown."""
    if block.get("samples_beyond_training") is None:
        return "n/a"
    channels = block.get("beyond_training") or {}
    if not channels:
        return "within"
    what = ", ".join(html.escape(beyond_text(name, c)) for name, c in channels.items())
    return f"<b>BEYOND</b> ({what}; {block.get('samples_beyond_training')} samples)"


def _gap_filling_section(run: Path) -> str:
    """Gap filling in rounds: coverage by round, the gap maps before (the lap) and after (lap +
    filled laps), what needs another road; empty when the run had none."""
    paths = (run / "gapfill" / "summary.json", run / "coverage_lap" / "coverage.json",
             run / "coverage_train" / "coverage.json")
    fill, before, after = (load_json(p) for p in paths)
    if not (fill and before and after):
        return ""
    with reading(*paths):
        return _gap_filling_text(run, fill, after)


def _gap_filling_text(run: Path, fill: dict, after: dict) -> str:
    rows = "".join(
        f"<tr><td>{e['round']}</td><td>{e['coverage_drivable_pct']:.1f} %</td><td>{e['coverage_pct']:.1f} %</td>"
        f"<td>{e['coverage_2d_pct']:.1f} %</td><td>{e.get('events_done', '–')}</td><td>{e.get('events_failed', '–')}</td>"
        f"<td>{_fmt(e.get('added_lap_time_s'), 0, ' s')}</td></tr>" for e in fill["rounds"])
    needs = "".join(f"<li>{html.escape(n['suggestion'])}</li>" for n in after.get("needs_another_road", [])[:6])
    figs = _img_file(run / "gapfill" / "coverage_rounds.png", "Coverage by gap-filling round")
    for name, cap in (("gapmap_pedal_pct-omega_radps.png", "S_D–ω"), ("gapmap_omega_radps-torque_nm.png", "ω–M_e")):
        figs += _img_file(run / "coverage_lap" / name, f"Gap map {cap}, before: the lap")
        figs += _img_file(run / "coverage_train" / name, f"Gap map {cap}, after: the lap and its gap-filled laps")
    dr = after["driver_reach"]
    return (f"<p>{fill['rounds_done']} rounds of manoeuvres planned on the lap's roads "
            f"(the training data: the lap plus the filled laps' manoeuvre stretches). Of the "
            f"{dr['drivable_bins']} bins a driver can hold on these roads, {dr['coverage_drivable_pct']:.1f} % are "
            f"visited; {dr['needs_road_bins']} reachable bins need another road.</p>"
            "<table><tr><th>round</th><th>drivable bins</th><th>reachable 3-D bins</th><th>(S_D, ω) cells</th>"
            f"<th>manoeuvres done</th><th>failed</th><th>added lap time</th></tr>{rows}</table>"
            + (f"<p>Needs another road:</p><ul>{needs}</ul>" if needs else "")
            + f"<div class='figs'>{figs}</div>")


def _fmu_paragraph(run: Path, path: Path) -> str:
    """Where the test-bench FMU is and what it says of itself (its modelDescription.xml)."""
    rel = html.escape(str(path.relative_to(run)))
    if not path.exists():
        return f"<p class='note' id='fmu'>No FMU ({rel}) in this run.</p>"
    try:
        info = read_fmu_info(path)
    except IdentError as exc:
        return f"<p class='bad' id='fmu'>FMU {rel}: {html.escape(str(exc))}</p>"
    built = (f"binaries for {', '.join(info['platforms'])}" if info["platforms"]
             else "sources only, no binaries (build sources/ with a C99 compiler to run it)")
    return (f"<p id='fmu'>Test-bench FMU (FMI {html.escape(str(info['fmi_version']))} co-simulation): "
            f"<code>{rel}</code> ({html.escape(str(path.resolve()))}), GUID <code>{html.escape(str(info['guid']))}"
            f"</code>, communication step {_fmt(info['step_size_s'], 3, ' s')} (or a multiple), {built}; "
            f"made by {html.escape(str(info['generation_tool']))}"
            + (f" at {html.escape(str(info['generation_date']))}" if info["generation_date"] else "") + ". "
            f"{_variables(info, 'input')} in, {_variables(info, 'output')} out.</p>")


def _variables(info: dict, causality: str) -> str:
    return ", ".join(html.escape(f"{v['name']} ({v['unit']})" if v["unit"] else str(v["name"]))
                     for v in info["variables"] if v["causality"] == causality)


def build_report(folder: str | Path) -> Path:
    """Write folder/report.html from the outputs in `folder` (any evtorque output folder: run,
    generate, cycle, coverage, train, evaluate, batch, calibrate, ...); returns its path.

    Raises InputError (one line naming the file) for a path that is not a folder or not an output
    of evtorque, a stage output that is not what evtorque wrote, or a report.html that is not a file.
    """
    from evtorque.pipeline.report.kinds import folder_kinds, kind_page, summary_files

    run = Path(folder)
    if not run.is_dir():
        raise InputError(f"{run}: not a folder; expected an output folder of evtorque (run, generate, cycle, "
                         "coverage, train, batch, calibrate, ...)")
    check_not_builtin(run)
    out = run / "report.html"
    if os.path.lexists(out) and (out.is_symlink() or not out.is_file()):
        raise InputError(f"{out}: exists and is not a file; expected the report.html evtorque report replaces "
                         "(move it away)")
    kinds = folder_kinds(run)
    if kinds and kinds[0] != "run":
        return write_page(run, kind_page(run, kinds[0]))
    lap_dir, cov_dir, model_dir = run / "lap", run / "coverage", run / "model"
    paths = {"lap": lap_dir / "summary.json", "coverage": cov_dir / "coverage.json",
             "metrics": model_dir / "metrics.json"}
    lap, cov, metrics = (load_json(paths[k]) for k in ("lap", "coverage", "metrics"))
    cycle_paths = sorted((run / "cycles").glob("*/summary.json"))
    cycles = {p.parent.name: load_json(p) for p in cycle_paths}
    if not any((lap, cycles, cov, metrics)):
        raise InputError(f"{run}: not an evtorque output folder (none of {', '.join(summary_files())}; no "
                         "lap/, cycles/, coverage/ or model/ of a run); expected a folder evtorque run, generate, "
                         "cycle, coverage, train, evaluate, realism, log import, calibrate, replay or batch wrote")
    runs = [("lap", lap, paths["lap"])] + [(p.parent.name, cycles[p.parent.name], p) for p in cycle_paths]
    sections = [section("Headline", _headline(lap, cov, metrics, paths))]
    with reading(paths["metrics"]):
        sections.append(section("Results against the paper", _results_table(metrics, lap, cycles)))
    sections.append(section("Route", _route_section(lap_dir, lap, paths["lap"])))
    sections.append(section("Dataset", dataset_body(run, lap_dir, "the lap")))
    sections += [section("Realism", _realism_section(runs)), section("Physics checks", _physics_section(runs)),
                 section("Road surface", _surface_section(runs))]
    with reading(paths["coverage"]):
        sections.append(section("Coverage", _coverage_section(cov_dir, cov)))
    sections.append(section("Gap filling", _gap_filling_section(run)))
    with reading(paths["metrics"]):
        sections.append(section("Identification", _identification_section(run, model_dir, metrics)))
    page = page_html("evtorque run report", f"{html.escape(str(run.resolve()))} — SUMO lap → driver + BEV → coverage → "
                     "ARX / NARX torque model (after Alhanouti &amp; Gauterin 2024)", sections, run)
    return write_page(run, page)


def dataset_body(root: Path, folder: Path, what: str) -> str:
    """The interactive time series of `folder`/dataset.parquet (Figure 5) and its V_x-ω figure
    (Figure 6, PNG), with links to the static figures; `what` names the data on the page."""
    path = folder / "dataset.parquet"
    parts = []
    if os.path.lexists(path):
        from evtorque.pipeline.dataset.io import read_dataset
        from evtorque.pipeline.report.interactive import PANELS

        wanted = [c for _, curves in PANELS for c, *_ in curves]  # those the data have (a log: some)
        frame = read_dataset(path, ["t_s"], optional=wanted, numeric=["t_s"]).frame
        with reading(path):
            parts.append(timeseries_div(frame, f"ts-{anchor_of(str(folder.relative_to(root)) or 'data')}",
                                        title=f"Figure 5: {what} — speed, pedals, motor speed and moment (drag to "
                                              "zoom, double-click to reset)"))
    figs = _img_file(folder / "vx_omega.png", "Figure 6: V_x against ω")
    statics = [file_link(root, (folder / n).relative_to(root).as_posix(), n) for n in ("timeseries.png", "vx_omega.png")
               if (folder / n).is_file()]
    if statics:
        parts.append(f"<p class='note'>Static figures: {', '.join(statics)}.</p>")
    if figs:
        parts.append(f"<div class='figs'>{figs}</div>")
    return "".join(parts) or "<p class='note'>No dataset in this folder.</p>"


def _headline(lap: dict | None, cov: dict | None, metrics: dict | None, paths: dict) -> str:
    kpis = []
    if lap:
        with reading(paths["lap"]):
            kpis += [("lap", f"{lap['distance_m'] / 1000:.1f} km / {lap['duration_s']:.0f} s"),
                     ("samples", f"{lap['samples']:,}"),
                     ("elevation", f"{lap['elevation_min_m']:.0f}–{lap['elevation_max_m']:.0f} m"),
                     ("red-light stops", str(lap.get("traffic_light_stops", "–"))),
                     ("tracking RMSE", f"{lap['tracking_rmse_mps']:.2f} m/s")]
    if cov:
        with reading(paths["coverage"]):
            kpis.append(("3-D coverage", f"{cov['coverage_pct']:.1f} %"))
    if metrics:
        with reading(paths["metrics"]):
            if "train" in metrics.get("narx", {}):
                kpis.append(("NARX fit (train)", f"{metrics['narx']['train']['fit_sim_pct']:.2f} %"))
    return ("<div class='kpis'>" + "".join(
        f"<div class='kpi'>{html.escape(k)}<b>{html.escape(v)}</b></div>" for k, v in kpis) + "</div>")


def _route_section(lap_dir: Path, lap: dict | None, lap_path: Path) -> str:
    trace_path = lap_dir / "trace.parquet"
    if not os.path.lexists(trace_path):
        return "<p class='note'>No lap trace in this run.</p>"
    from evtorque.pipeline.dataset.io import read_dataset

    columns = ["x_m", "y_m", "z_m", "distance_m"]
    trace = read_dataset(trace_path, [*columns, "road_class"], numeric=columns).frame
    with reading(trace_path):
        figures = route_divs(trace, f"route-{anchor_of(lap_dir.name)}")
    with reading(lap_path):
        share = lap.get("road_class_share", {}) if lap else {}
        text = ", ".join(f"{k} {100 * v:.0f} %" for k, v in share.items())
        return (f"<p>{html.escape(str(lap.get('scenario', '') if lap else ''))}: time share "
                f"{text}; max grade {(lap or {}).get('max_abs_grade_pct', 0):.1f} %. Drag to zoom, "
                "double-click to reset.</p>" + figures)


def _coverage_section(cov_dir: Path, cov: dict | None) -> str:
    if not cov:
        return "<p class='note'>No coverage analysis in this run.</p>"
    gaps = "".join(f"<tr><td>{g['rank']}</td><td>{g['size_bins']}</td><td>{html.escape(g['suggestion'])}</td></tr>"
                   for g in cov.get("gaps", [])[:6])
    comp_txt = "".join(
        f"<p>{html.escape(c['a'])} vs {html.escape(c['b'])}: {c['only_a_bins']} bins only in the "
        f"first, {c['only_b_bins']} only in the second, {c['both_bins']} in both.</p>"
        for c in cov.get("comparison") or [])
    figs = "".join(_img_file(cov_dir / name, cap) for name, cap in (
        ("fig4b_surface.png", "Figure 4b: pedal–speed–moment operating points and gaps"),
        ("fig7ac_histograms.png", "Figure 7a/c: histograms of S_D and M_e"),
        ("fig7bd_pedal_torque.png", "Figure 7b/d: S_D against M_e"),
        ("gapmap_pedal_pct-omega_radps.png", "Gap map S_D–ω"),
        ("gapmap_omega_radps-torque_nm.png", "Gap map ω–M_e with the envelope")))
    return (f"<p>{cov['coverage_pct']:.1f} % of {cov['reachable_bins']} reachable "
            f"bins visited; {cov.get('gaps_total', 0)} gaps.</p>{comp_txt}<table><tr><th>gap</th><th>bins</th>"
            f"<th>what would reach it</th></tr>{gaps}</table><div class='figs'>{figs}</div>")


def _identification_section(run: Path, model_dir: Path, metrics: dict | None) -> str:
    fmu = _fmu_paragraph(run, model_dir / FMU_FILE)
    if metrics:
        fits, others = model_figures(model_dir, [f for f in metrics.get("figures", [])
                                                 if isinstance(f, str) and ("narx" in f or "train_linear" in f)])
        rolling = metrics.get("omega_from_speed")
        rolling = (f"<p>The models read the motor speed as the vehicle speed x {rolling['radps_per_mps']:.4g} rad/m "
                   f"(a rolling wheel): {html.escape(str(rolling.get('why', '')))}.</p>"
                   if isinstance(rolling, dict) and "radps_per_mps" in rolling else "")
        return (f"<p>NARX structure: "
                f"{html.escape(json.dumps(metrics.get('structure', {}).get('narx', {})))}</p>{rolling}"
                f"{fmu}<div class='figs'>{fits}{others}</div>")
    if (model_dir / FMU_FILE).exists():
        return fmu
    return ""


def model_figures(model_dir: Path, figures: list[str]) -> tuple[str, str]:
    """A training's figures as embedded images: the fit plots over time (each the page's width),
    then the scatter plots and error maps (side by side)."""
    def caption(rel: str) -> str:  # figures/fit_lap_seed_0_narx.png -> fit lap seed 0 narx
        return Path(rel).stem.replace("_", " ")

    fits = [f for f in figures if Path(f).name.startswith("fit_")]
    return ("".join(_img_file(model_dir / f, caption(f), wide=True) for f in fits),
            "".join(_img_file(model_dir / f, caption(f)) for f in figures if f not in fits))
