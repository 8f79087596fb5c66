"""The report's sections on a calibration: the road-load fit, the pedal map against the logs, the
torque replay of every log (held-out ones first), read from a calibrate output folder."""

from __future__ import annotations

import html
import json
from pathlib import Path

from evtorque.pipeline.errors import InputError


def _num(value, digits: int = 2) -> str:
    return "–" if value is None else f"{value:.{digits}f}"


def calibration_sections(folder: Path) -> list:
    """The sections (`pipeline.report.page.Section`) of the calibration in `folder`: its summary,
    the replay of every log, the figures (its calibration.json and PNGs)."""
    from evtorque.pipeline.report.html import _img_file

    try:
        doc = json.loads((folder / "calibration.json").read_text())
    except (OSError, ValueError) as exc:
        raise InputError(f"{folder / 'calibration.json'}: cannot be read ({type(exc).__name__}); expected the "
                         "summary of evtorque calibrate") from None
    rl = doc["road_load"]
    f = doc["vcu"]["filters"]
    part = doc["vcu"].get("slow_part")
    if part:  # the map's slow part (a table) instead of the slow shares
        cv = part.get("cv_rms_nm") or {}
        chosen = cv.get(f"{part['smoothing']:g}")
        taus = f.get("slow_parts_s") or [f["slow_s"]]
        what = ("the map's slow part (a table on its knots" if len(taus) == 1 else
                f"the map's {len(taus)} slow parts (a table on its knots for each of the slow paths of "
                + ", ".join(f"{t:g}" for t in taus) + " s")
        slow_path = (f"{what}, smoothing {part['smoothing']:g}"
                     + (f", cross-validated rms {chosen:.2f} Nm" if chosen is not None else "") + ")")
    else:
        slow_path = f"slow share {f['slow_share']:g} (regenerating {f.get('slow_share_regen', f['slow_share']):g})"
    held = doc["replay"]["pooled"].get("held-out")
    fitted = doc["replay"]["pooled"].get("fitted")
    targets = doc.get("targets", {})
    kpis = [("fitted logs", str(len(doc["logs_fitted"]))), ("held-out logs", str(len(doc["logs_held_out"])))]
    if held:
        kpis += [("held-out torque fit (median)", f"{held['median_fit_pct']:.2f} %"),
                 ("held-out r (median)", f"{held['median_pearson_r']:.4f}")]
    rows = []
    for name, m in sorted(doc["replay"]["logs"].items(), key=lambda kv: (kv[1]["role"] != "held-out", kv[0])):
        p = m.get("battery_power") or {}
        rows.append(f"<tr><td>{html.escape(name)}</td><td>{m['role']}</td><td>{_num(m['fit_pct'])} %</td>"
                    f"<td>{_num(m['pearson_r'], 4)}</td><td>{_num(m['max_abs_err_nm'], 1)} Nm</td>"
                    f"<td>{_num(p.get('fit_pct'), 1)} %</td><td>{_num(p.get('pearson_r'), 3)}</td></tr>")
    pooled = "".join(f"<p>{role}: {m['logs']} logs, median fit {_num(m['median_fit_pct'])} % (min "
                     f"{_num(m['min_fit_pct'])}), median r {_num(m['median_pearson_r'], 4)} (min "
                     f"{_num(m['min_pearson_r'], 4)})</p>" for role, m in (("held-out", held), ("fitted", fitted)) if m)
    target = ""
    if targets.get("met") is not None:
        target = (f"<p>Targets on the held-out logs (fit ≥ {targets['fit_pct']:g} %, r ≥ {targets['pearson_r']:g}): "
                  f"<span class='{'ok' if targets['met'] else 'bad'}'>{'met' if targets['met'] else 'not met'}</span>"
                  "</p>")
    figs = "".join(_img_file(folder / name, caption, wide=name == "replay_worst.png") for name, caption in (
        ("pedal_map.png", "The calibrated pedal map against the fitted logs' steady rows"),
        ("replay_worst.png", "Torque replay of the worst held-out log (the log's pedal and speed fed to the model)"),
        ("road_load.png", "Road-load fit: the drive force from the measured torque against the model")))
    from evtorque.pipeline.report.page import file_link, section

    summary = ("<div class='kpis'>" + "".join(f"<div class='kpi'>{html.escape(k)}<b>{html.escape(v)}</b></div>"
                                              for k, v in kpis) + "</div>"
               f"<p>Road load: mass {rl['mass_kg']:.0f} ± {rl['mass_se_kg']:.0f} kg, C_rr "
               f"{rl['rolling_resist_coef']:.4f} ± {rl['rolling_resist_se']:.4f}, C_d A {rl['cda_m2']:.3f} ± "
               f"{rl['cda_se_m2']:.3f} m² (jackknife over the fitted logs). VCU: pedal delay {f['delay_s']:g} s, "
               f"anti-jerk {f['antijerk_s']:g} s, {slow_path} over {f['slow_s']:g} s, "
               f"speed signal lag {f.get('speed_s', 0.0):g} s. Vehicle file: "
               f"{file_link(folder, str(doc['vehicle_file']))}.</p>")
    replay = (f"{target}{pooled}<table><tr><th>log</th><th>role</th><th>torque fit</th><th>r</th><th>max |err|</th>"
              f"<th>battery power fit</th><th>r</th></tr>{''.join(rows)}</table>")
    return [section(f"Calibration: {doc['vehicle']} from {doc['base_vehicle']}", summary, anchor="calibration"),
            section("Replay of every log", replay), section("Figures", f"<div class='figs'>{figs}</div>" if figs else "")]


def calibration_page(folder: Path, shown: Path | None = None) -> str:
    """The whole page of a calibration (`shown`: the folder's name on the page, if not `folder`)."""
    from evtorque.pipeline.report.page import page_html

    return page_html("evtorque calibration report", f"{html.escape(str((shown or folder).resolve()))} — measured logs "
                     "→ road load, losses, pedal map → replay", calibration_sections(folder), folder)
