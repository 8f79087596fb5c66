"""Coverage figures (PNG) and the Markdown summary.

fig4b_surface.png      pedal-speed-moment: the steady-state pedal map as a wire surface, the
                       samples as a 3-D scatter and the gap bins marked (paper Figure 4b)
fig7ac_histograms.png  histograms of S_D (7a) and M_e (7c), one colour per dataset
fig7bd_pedal_torque.png S_D against M_e, one panel per dataset (7b, 7d)
gapmap_<a>-<b>.png     one per 2-D projection: unreachable / reachable unvisited / visited /
                       visited outside the region, with the envelope drawn in
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from evtorque.pipeline.coverage.grid import AXES, AXIS_LABELS, PROJECTIONS

_MAX_SCATTER = 30000  # points per dataset in the scatter plots (evenly thinned, deterministic)


def _thin(n: int) -> np.ndarray:
    return np.arange(n) if n <= _MAX_SCATTER else np.linspace(0, n - 1, _MAX_SCATTER).astype(int)


def coverage_figures(result, data, vehicle, out_dir: Path) -> list[str]:
    """Write the coverage figures into ``out_dir``; returns their file names."""
    from evtorque.pipeline.figures import agg_figure

    from evtorque.vehicle.physics import pedal_torque_request_nm, torque_envelope_nm

    grid = result.grid
    names = []

    # Figure 4b: surface + samples + gaps
    fig = agg_figure(figsize=(8, 6.5))
    ax = fig.add_subplot(projection="3d")
    p = np.linspace(0.0, 100.0, 41)
    w = np.linspace(0.0, vehicle.motor_speed_max_radps, 45)
    P, W = np.meshgrid(p, w, indexing="ij")
    ax.plot_wireframe(P, W, pedal_torque_request_nm(P, W, vehicle), color="0.6", lw=0.4, rstride=2, cstride=2,
                      label="steady-state pedal map")
    for k, d in enumerate(data):
        sel = _thin(len(d.values))
        ax.scatter(d.values[sel, 0], d.values[sel, 1], d.values[sel, 2], s=0.5, color=f"C{k}", alpha=0.4,
                   label=d.name, rasterized=True)
    gap = result.gap_labels > 0
    if gap.any():
        idx = np.nonzero(gap)
        c = [grid.centres(a)[idx[a]] for a in range(3)]
        ax.scatter(c[0], c[1], c[2], s=6, marker="s", color="red", alpha=0.5, label="gap bins")
    ax.set_xlabel(AXIS_LABELS["pedal_pct"])
    ax.set_ylabel(AXIS_LABELS["omega_radps"])
    ax.set_zlabel(AXIS_LABELS["torque_nm"])
    ax.set_title(f"Pedal-speed-moment coverage ({result.summary['coverage_pct']:.1f} % of reachable bins)")
    ax.legend(loc="upper left", fontsize=7, markerscale=4)
    fig.tight_layout()
    fig.savefig(out_dir / "fig4b_surface.png", dpi=110)
    names.append("fig4b_surface.png")

    # Figure 7a/c: histograms
    fig = agg_figure(figsize=(11, 4))
    axes = fig.subplots(1, 2)
    for k, d in enumerate(data):
        axes[0].hist(d.values[:, 0], bins=grid.edges[0], density=True, histtype="step", color=f"C{k}", label=d.name)
        axes[1].hist(d.values[:, 2], bins=grid.edges[2], density=True, histtype="step", color=f"C{k}", label=d.name)
    axes[0].set_xlabel(AXIS_LABELS["pedal_pct"])
    axes[1].set_xlabel(AXIS_LABELS["torque_nm"])
    axes[0].set_title("(a) S_D histogram")
    axes[1].set_title("(c) M_e histogram")
    for ax in axes:
        ax.set_ylabel("density")
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_dir / "fig7ac_histograms.png", dpi=110)
    names.append("fig7ac_histograms.png")

    # Figure 7b/d: S_D against M_e per dataset
    fig = agg_figure(figsize=(5.2 * len(data), 4.2))
    axes = fig.subplots(1, len(data), squeeze=False, sharey=True)
    for k, (ax, d) in enumerate(zip(axes[0], data)):
        sel = _thin(len(d.values))
        ax.scatter(d.values[sel, 0], d.values[sel, 2], s=1, color=f"C{k}", rasterized=True)
        ax.set_title(f"({'bdfhjl'[k % 6]}) {d.name}: S_D max {d.values[:, 0].max():.0f} %, "
                     f"M_e max {d.values[:, 2].max():.1f} Nm", fontsize=9)
        ax.set_xlabel(AXIS_LABELS["pedal_pct"])
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel(AXIS_LABELS["torque_nm"])
    fig.tight_layout()
    fig.savefig(out_dir / "fig7bd_pedal_torque.png", dpi=110)
    names.append("fig7bd_pedal_torque.png")

    # gap maps per projection
    from matplotlib.colors import ListedColormap

    cmap = ListedColormap(["white", "#e6550d", "#31a354", "#bdbdbd"])
    union_counts = np.sum(result.counts, axis=0)
    dwell = result.summary["min_dwell_samples"]
    for a, b in PROJECTIONS:
        ia, ib = AXES.index(a), AXES.index(b)
        drop = ({0, 1, 2} - {ia, ib}).pop()
        reach = result.reachable.any(axis=drop)
        visited = np.logical_or.reduce([c.sum(axis=drop) >= dwell for c in result.counts]) \
            if len(result.counts) > 1 else union_counts.sum(axis=drop) >= dwell
        cat = np.where(reach, np.where(visited, 2, 1), np.where(visited, 3, 0))
        if ia > ib:
            cat = cat.T
        fig = agg_figure(figsize=(7, 5))
        ax = fig.subplots()
        ax.pcolormesh(grid.edges[ia], grid.edges[ib], cat.T, cmap=cmap, vmin=-0.5, vmax=3.5, edgecolors="0.9", lw=0.1)
        if (a, b) == ("omega_radps", "torque_nm"):
            w = np.linspace(0.0, vehicle.motor_speed_max_radps * 1.02, 300)
            ax.plot(w, torque_envelope_nm(w, vehicle), color="k", lw=1.2, label="envelope min(T_peak, P_max/ω)")
        elif (a, b) == ("pedal_pct", "torque_nm"):
            p = np.linspace(0.0, 100.0, 201)
            req = pedal_torque_request_nm(p[:, None], np.linspace(0, vehicle.motor_speed_max_radps, 200)[None, :], vehicle)
            ax.plot(p, req.max(axis=1), color="k", lw=1.2, label="pedal map, highest moment over ω")
            ax.plot(p, req.min(axis=1), color="k", lw=0.8, ls="--", label="pedal map, lowest moment over ω")
        else:
            ax.axhline(vehicle.motor_speed_max_radps, color="k", lw=1.2, label="maximum motor speed")
            ax.axhline(vehicle.base_speed_radps, color="k", lw=0.8, ls="--", label="base speed P_max/T_peak")
        from matplotlib.patches import Patch

        handles = [Patch(color=cmap(i), label=t) for i, t in
                   enumerate(["not reachable", "gap (reachable, not visited)", "visited", "visited, off the map"])]
        ax.legend(handles=handles + ax.get_legend_handles_labels()[0], fontsize=7, loc="upper right")
        ax.set_xlabel(AXIS_LABELS[a])
        ax.set_ylabel(AXIS_LABELS[b])
        key = f"{a}-{b}"
        ax.set_title(f"Gap map {key}: {result.summary['coverage_2d'][key]['coverage_pct']:.1f} % covered", fontsize=10)
        fig.tight_layout()
        fig.savefig(out_dir / f"gapmap_{key}.png", dpi=110)
        names.append(f"gapmap_{key}.png")
    return names


def coverage_markdown(summary: dict, *, max_gaps: int = 8) -> str:
    """Short Markdown summary of coverage.json, referencing the figures beside it."""
    w = summary["bin_width"]
    lines = ["# Coverage of the pedal-speed-moment space", "",
             f"Vehicle `{summary.get('vehicle', '?')}`; bins {w['pedal_pct']:g} % x {w['omega_radps']:g} rad/s x "
             f"{w['torque_nm']:g} Nm; a bin counts as visited with at least {summary['min_dwell_samples']} samples. "
             f"Reachable region (pedal map within the motor envelope): {summary['reachable_bins']} bins.", "",
             "| dataset | samples | S_D max (%) | M_e max (Nm) | 3-D coverage | S_D-ω | ω-M_e | S_D-M_e | gaps |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    rows = list(summary["datasets"])
    if "union" in summary:
        rows.append({"name": "**union**", "samples": sum(d["samples"] for d in rows), "pedal_max_pct": summary["pedal_max_pct"],
                     "torque_max_nm": summary["torque_max_nm"], **summary["union"], "gaps_total": summary["gaps_total"]})
    for d in rows:
        c2 = d["coverage_2d"]
        lines.append(f"| {d['name']} | {d['samples']} | {d['pedal_max_pct']:.1f} | {d['torque_max_nm']:.1f} | "
                     f"{d['coverage_pct']:.1f} % | " + " | ".join(f"{c2[k]['coverage_pct']:.1f} %" for k in c2)
                     + f" | {d['gaps_total']} |")
    if summary.get("comparison"):
        lines += ["", "| A | B | only A | only B | both |", "| --- | --- | ---: | ---: | ---: |"]
        for c in summary["comparison"]:
            lines.append(f"| {c['a']} | {c['b']} | {c['only_a_bins']} | {c['only_b_bins']} | {c['both_bins']} |")
    surfaces = summary.get("by_surface") or []
    if len(surfaces) > 1 or any(s["road_friction"] != 1.0 for s in surfaces):
        lines += ["", "## By road surface", "", "| surface | peak friction | samples | 3-D coverage | M_e max (Nm) | "
                  "traction control |", "| --- | ---: | ---: | ---: | ---: | ---: |"]
        for s in surfaces:
            lines.append(f"| {s['surface']} | {s['road_friction']:g} | {s['samples']} | {s['coverage_pct']:.1f} % | "
                         f"{s['torque_max_nm']:.1f} | {s['tcs_active_share_pct']:.2f} % |")
    dr = summary.get("driver_reach")
    if dr:
        lines += ["", "## Reachable by a driver", "",
                  f"On the roads the data drove (grades {dr['roads']['grade_min_pct']:g} to "
                  f"{dr['roads']['grade_max_pct']:g} %, up to {dr['roads']['speed_max_kmh']:g} km/h"
                  + (", generic roads: the data drove nowhere" if dr["roads"]["generic"] else "")
                  + f"), holding a bin for the dwell allows |a| <= {dr['a_hold_mps2']:.2f} m/s²: "
                  f"{dr['steady_bins']} bins steady, {dr['accelerate_bins']} accelerating, "
                  f"{dr['decelerate_bins']} decelerating, {dr['needs_road_bins']} need another road. "
                  f"Coverage of the {dr['drivable_bins']} drivable bins: {dr['coverage_drivable_pct']:.1f} %."]
    gaps = summary["gaps"][:max_gaps]
    lines += ["", f"## Largest gaps ({summary['gaps_total']} in all)", ""]
    if not gaps:
        lines.append("No gap: every drivable bin is visited.")
    for g in gaps:
        lines.append(f"{g['rank']}. {g['size_bins']} bins: {g['suggestion']}")
    needs = summary.get("needs_another_road") or []
    if needs:
        lines += ["", "## Needs another road (not gaps a manoeuvre can close)", ""]
        lines += [f"- {n['size_bins']} bins: {n['suggestion']}" for n in needs[:max_gaps]]
    figs = summary.get("figures") or []
    if figs:
        lines += ["", "## Figures", ""] + [f"![{Path(f).stem}]({f})" for f in figs]
    return "\n".join(lines) + "\n"


def coverage_rounds_figure(history: list[dict], path: Path, *, target_pct: float | None = None) -> Path:
    """Coverage against gap-filling round: drivable bins, all reachable 3-D bins, (S_D, ω) cells."""
    from evtorque.pipeline.figures import agg_figure

    rounds = [e["round"] for e in history]
    fig = agg_figure(figsize=(6.5, 4.0))
    ax = fig.subplots()
    for key, label in (("coverage_drivable_pct", "drivable 3-D bins"), ("coverage_pct", "reachable 3-D bins"),
                       ("coverage_2d_pct", "(S_D, ω) cells")):
        ax.plot(rounds, [e[key] for e in history], marker="o", label=label)
    if target_pct is not None:
        ax.axhline(target_pct, color="0.4", ls="--", lw=1.0, label=f"target {target_pct:g} %")
    ax.set_xticks(rounds)
    ax.set_xlabel("gap-filling round (0: the given data)")
    ax.set_ylabel("coverage (%)")
    ax.set_ylim(0.0, 100.0)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    ax.set_title("Coverage by round")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path
