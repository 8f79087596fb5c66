"""Figures without pyplot: each with its own Agg canvas, so no global backend is set or read.

A library that calls ``matplotlib.use`` or keeps pyplot's figures changes the backend of the
program that imports it (a notebook's inline backend, a GUI's). ``agg_figure`` gives a figure that
renders PNGs through its own canvas and is freed with its last reference.
"""

from __future__ import annotations

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure


def agg_figure(**kwargs) -> Figure:
    """A `matplotlib.figure.Figure` (keyword arguments as its constructor's) on an Agg canvas."""
    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig
