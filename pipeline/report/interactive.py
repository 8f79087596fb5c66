"""Interactive figures of the report (plotly): time series, route map and elevation profile that zoom
and pan in the page, offline.

plotly.js comes with the plotly package (`plotly.offline.get_plotlyjs`) and goes into the page's
head once (`PLOTLY_SCRIPT`); each figure is a div and a call of `Plotly.newPlot` with its data as
base64 typed arrays. A lap of 5,896 s at 10 Hz has 59,000 rows per channel: each curve is cut to
the minimum and the maximum of every one of `BUCKETS` time buckets (`minmax_indices`), so every
peak a screen can show is kept (a zoom shows the buckets' extremes, not every sample) and the page
stays small.
"""

from __future__ import annotations

import functools
import html

import numpy as np
import pandas as pd

from evtorque.vehicle.constants import KMH_PER_MPS

BUCKETS = 4000  # per curve: a wide screen's pixels, twice over (min and max of each)
ROUTE_STEP_M = 20.0  # the route map's points: one every 20 m of road (a map 30 km wide: 30 m a pixel on a wide screen)
CLASS_COLOURS = {"urban": "#d62728", "suburban": "#2ca02c", "highway": "#1f77b4", "cycle": "#7f7f7f"}
CONFIG = {"responsive": True, "displaylogo": False, "scrollZoom": False,
          "modeBarButtonsToRemove": ["select2d", "lasso2d"]}
_LAYOUT = dict(template="none", font=dict(family="system-ui, sans-serif", size=12), hovermode="x unified",
               margin=dict(l=60, r=16, t=30, b=44), paper_bgcolor="white", plot_bgcolor="white",
               legend=dict(orientation="h", yanchor="bottom", y=1.0, x=0))
_AXIS = dict(showgrid=True, gridcolor="#e6e9ee", zeroline=False, linecolor="#999", showline=True, ticks="outside")
# the time-series panels: (axis title, [(column, label, scale, colour)])
PANELS = (
    ("speed (km/h)", [("v_target_mps", "target", KMH_PER_MPS, "#999999"), ("vx_mps", "V_x", KMH_PER_MPS, "#1f77b4")]),
    ("pedal (%)", [("pedal_pct", "accelerator S_D", 1.0, "#ff7f0e"), ("brake_pct", "brake (negative)", -1.0, "#d62728")]),
    ("ω (rad/s)", [("omega_radps", "motor speed ω", 1.0, "#2ca02c")]),
    ("M_e (Nm)", [("torque_nm", "motor moment M_e", 1.0, "#9467bd")]),
    ("elevation (m)", [("elevation_m", "elevation", 1.0, "#8c564b")]),
)


@functools.cache
def plotly_script() -> str:
    """plotly.js as one inline script for the page's head."""
    from plotly.offline import get_plotlyjs

    return f"<script>{get_plotlyjs()}</script>"


def minmax_indices(x: np.ndarray, y: np.ndarray, buckets: int = BUCKETS) -> np.ndarray:
    """Indices of the samples to draw: in each of `buckets` equal spans of `x` (increasing), the
    sample of the smallest and of the largest finite `y`, and the first and last; all finite
    samples when there are no more than two per bucket.

    Parameters
    ----------
    x : array of shape (n_samples,), increasing (time or distance)
    y : array of shape (n_samples,)
    """
    finite = np.flatnonzero(np.isfinite(y) & np.isfinite(x))
    if finite.size <= 2 * buckets:
        return finite
    xs, ys = x[finite], y[finite]
    span = float(xs[-1] - xs[0]) or 1.0
    ids = np.minimum(((xs - xs[0]) / span * buckets).astype(np.int64), buckets - 1)
    order = np.lexsort((ys, ids))  # by bucket, then by value
    first = np.flatnonzero(np.diff(ids[order], prepend=-1))  # each bucket's smallest
    last = np.append(first[1:] - 1, order.size - 1)  # and largest
    keep = np.unique(np.concatenate([order[first], order[last], [0, finite.size - 1]]))
    return finite[keep]


def _curve(x: np.ndarray, y: np.ndarray, buckets: int = BUCKETS) -> tuple[np.ndarray, np.ndarray]:
    """The decimated curve as float32, with a gap (NaN) where the data have one (a log's cut
    stretch): a step of more than three buckets and five samples."""
    idx = minmax_indices(x, y, buckets)
    xs, ys = x[idx].astype(np.float64), y[idx].astype(np.float64)
    if xs.size > 2:
        sample = float(np.median(np.diff(x[np.isfinite(x)]))) if x.size > 1 else 0.0
        bucket = float(xs[-1] - xs[0]) / buckets
        jumps = np.flatnonzero(np.diff(xs) > max(3 * bucket, 5 * sample))
        if jumps.size:
            xs = np.insert(xs, jumps + 1, np.nan)
            ys = np.insert(ys, jumps + 1, np.nan)
    return xs.astype(np.float32), ys.astype(np.float32)


def figure_div(fig, div_id: str, height_px: int, title: str) -> str:
    """One figure as a div and its newPlot call (no script of its own: `plotly_script` once per page),
    under its title (in the page, where it wraps on a narrow screen, not over the legend)."""
    fig.update_layout(height=height_px)
    return (f"<div class='plot'><p class='plot-title'>{html.escape(title)}</p>" + fig.to_html(full_html=False, include_plotlyjs=False, div_id=div_id,
                                               config=CONFIG, default_width="100%", default_height=f"{height_px}px")
            + "</div>")


def timeseries_div(df: pd.DataFrame, div_id: str, *, title: str) -> str:
    """Speed, pedals, motor speed, moment (and elevation) over time, one panel each, one shared
    time axis that zooms all panels together; empty if the data have none of these columns."""
    from plotly.subplots import make_subplots
    import plotly.graph_objects as go

    panels = [(name, [c for c in curves if c[0] in df.columns]) for name, curves in PANELS]
    panels = [(name, curves) for name, curves in panels if curves]
    if "t_s" not in df.columns or not panels:
        return ""
    t = df["t_s"].to_numpy(dtype=np.float64)
    fig = make_subplots(rows=len(panels), cols=1, shared_xaxes=True, vertical_spacing=0.025)
    for row, (name, curves) in enumerate(panels, start=1):
        for column, label, scale, colour in curves:
            x, y = _curve(t, df[column].to_numpy(dtype=np.float64) * scale)
            fig.add_trace(go.Scatter(x=x, y=y, name=label, mode="lines", line=dict(width=1, color=colour),
                                     hovertemplate="%{y:.1f}"), row=row, col=1)
        fig.update_yaxes(title_text=name, row=row, col=1, **_AXIS)
    fig.update_xaxes(**_AXIS)
    fig.update_xaxes(title_text="time (s)", row=len(panels), col=1)
    fig.update_layout(**_LAYOUT)
    return figure_div(fig, div_id, 170 * len(panels) + 90, title)


def route_divs(trace: pd.DataFrame, div_id: str) -> str:
    """The route map (x, y in km, coloured by road class, equal scales) and the elevation profile
    over distance, from a lap's trace.parquet (columns x_m, y_m, z_m, distance_m, road_class)."""
    import plotly.graph_objects as go

    d = trace["distance_m"].to_numpy(dtype=np.float64)
    step = np.flatnonzero(np.diff(np.floor(d / ROUTE_STEP_M), prepend=-1) > 0)  # first sample of every 20 m
    keep = np.unique(np.concatenate([step, [len(d) - 1]]))
    x, y = trace["x_m"].to_numpy()[keep] / 1000, trace["y_m"].to_numpy()[keep] / 1000
    cls = trace["road_class"].astype(str).to_numpy()[keep]
    fig = go.Figure()
    for name, colour in CLASS_COLOURS.items():
        on = cls == name
        if not on.any():
            continue
        # the class's stretches, each joined to the point after it (the next class starts there),
        # apart from each other by a gap
        idx = np.flatnonzero(on | np.roll(on, 1) & (np.arange(on.size) > 0))
        cuts = np.flatnonzero(np.diff(idx) > 1) + 1
        xs, ys, ds = (np.insert(a[idx], cuts, np.nan).astype(np.float32) for a in (x, y, d[keep] / 1000))
        fig.add_trace(go.Scatter(x=xs, y=ys, customdata=ds, name=name, mode="lines", line=dict(width=2, color=colour),
                                 hovertemplate="%{customdata:.2f} km along the lap<extra>" + name + "</extra>"))
    fig.add_trace(go.Scatter(x=[x[0]], y=[y[0]], name="start / finish", mode="markers",
                             marker=dict(symbol="star", size=13, color="black"), hoverinfo="name"))
    fig.update_xaxes(title_text="x (km)", **_AXIS)
    fig.update_yaxes(title_text="y (km)", scaleanchor="x", scaleratio=1, **_AXIS)
    fig.update_layout(**{**_LAYOUT, "hovermode": "closest"})
    route = figure_div(fig, f"{div_id}-map", 560, "Route by road class (x, y in km, equal scales)")

    dk, z = _curve(d / 1000, trace["z_m"].to_numpy(dtype=np.float64))
    fig = go.Figure(go.Scatter(x=dk, y=z, mode="lines", name="elevation", fill="tozeroy", fillcolor="rgba(199,178,153,.6)",
                               line=dict(width=1, color="#5b4636"), hovertemplate="%{y:.0f} m at %{x:.2f} km"))
    finite = z[np.isfinite(z)]
    lo = float(finite.min()) if finite.size else 0.0
    hi = float(finite.max()) if finite.size else 1.0
    fig.update_xaxes(title_text="distance (km)", **_AXIS)
    fig.update_yaxes(title_text="elevation (m a.s.l.)", range=[lo - 0.05 * (hi - lo) - 5, hi + 0.05 * (hi - lo) + 5],
                     **_AXIS)
    fig.update_layout(**_LAYOUT, showlegend=False)
    return route + figure_div(fig, f"{div_id}-elevation", 300, "Elevation over distance along the lap")
