"""Realism of a driving trace: EU RDE trip and dynamics figures, and human-likeness figures.

The RDE figures follow Regulation (EU) 2017/1151, Annex IIIA (real driving emissions) with its
Appendix 7a (verification of trip dynamics), as amended by Regulation (EU) 2018/1832: 1 Hz
data, central-difference acceleration, speed bins urban <= 60 < rural <= 90 < motorway km/h.

Modules: ``grid`` (1 Hz grid, acceleration, bins), ``rde`` (trip and dynamics figures),
``human`` (human-likeness figures), ``files`` (reading files, the ``realism`` job),
``plots`` (speed-acceleration frequency distribution).
"""

from __future__ import annotations

import numpy as np

from pipeline.realism.grid import (
    acceleration_mps2,
    check_trace,
    resample_1hz,
    speed_bin_masks,
)
from pipeline.realism.human import human_figures
from pipeline.realism.rde import dynamics_figures, trip_figures

__all__ = ["realism_figures"]


def realism_figures(t_s, speed_mps, *, elevation_m=None, speed_limit_mps=None) -> dict:
    """RDE trip and dynamics figures and human-likeness figures of a speed trace.

    The trace is first resampled to 1 Hz (linear interpolation onto t0, t0 + 1 s, ...), then
    the acceleration is the central difference ``a_i = (v_{i+1} - v_{i-1}) / 2 s`` per
    Regulation (EU) 2017/1151, Annex IIIA, Appendix 7a, as amended by (EU) 2018/1832.

    Parameters
    ----------
    t_s : array of shape (n_samples,), s
        Strictly increasing time, any (even uneven) step.
    speed_mps : array of shape (n_samples,), m/s
        Finite vehicle speed.
    elevation_m : array of shape (n_samples,), m, optional
        Elevation; without it (or with NaN in it) the elevation figures are None.
    speed_limit_mps : array of shape (n_samples,), m/s, optional
        Posted limit, NaN where none (drive cycles); for ``above_limit_share_pct``.

    Returns
    -------
    dict
        ``{"trip": ..., "dynamics": {"urban", "rural", "motorway"}, "human": ...}``, JSON-ready:
        floats rounded, None where undefined, never NaN. See
        :func:`pipeline.realism.rde.trip_figures`, :func:`pipeline.realism.rde.bin_dynamics`
        and :func:`pipeline.realism.human.human_figures`.

    Raises
    ------
    ValueError
        Shapes that do not match, NaN speeds, time not strictly increasing.
    """
    t_s, speed_mps = check_trace(t_s, speed_mps)
    _, v = resample_1hz(t_s, speed_mps)
    z = _optional_1hz(t_s, elevation_m, "elevation_m")
    limit = _optional_1hz(t_s, speed_limit_mps, "speed_limit_mps")
    a = acceleration_mps2(v)
    masks = speed_bin_masks(v)
    return {"trip": trip_figures(v, masks, z),
            "dynamics": dynamics_figures(v, a, masks),
            "human": human_figures(v, a, limit)}


def _optional_1hz(t_s, values, name):
    if values is None:
        return None
    values = np.asarray(values, dtype=float)
    if values.shape != t_s.shape:
        raise ValueError(f"{name}: shape {values.shape}; expected {t_s.shape} like t_s")
    return resample_1hz(t_s, values)[1]
