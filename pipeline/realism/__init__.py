"""Realism of a driving trace: EU RDE trip and dynamics figures, and human-likeness figures.

The RDE figures follow Regulation (EU) 2017/1151, Annex IIIA (real driving emissions) with its
Appendix 7a (verification of trip dynamics), as amended by Regulation (EU) 2018/1832: 1 Hz
data, central-difference acceleration, speed bins urban <= 60 < rural <= 90 < motorway km/h.

Modules: ``grid`` (1 Hz grid, acceleration, bins), ``rde`` (trip and dynamics figures),
``human`` (human-likeness figures), ``files`` (reading files, the ``realism`` job),
``pedal`` (how the foot moves: pedal and torque figures on the data's own step), ``against``
(figures beside measured logs' spread, SAFD distances and the logs' noise floor), ``plots``
(speed-acceleration frequency distribution and the comparison with logs).
"""

from __future__ import annotations

import numpy as np

from evtorque.pipeline.realism.grid import (
    acceleration_mps2,
    check_trace,
    resample_1hz,
    speed_bin_masks,
    stretches,
)
from evtorque.pipeline.realism.human import human_figures
from evtorque.pipeline.realism.pedal import pedal_figures
from evtorque.pipeline.realism.rde import dynamics_figures, trip_figures

__all__ = ["realism_figures"]


def realism_figures(t_s, speed_mps, *, elevation_m=None, speed_limit_mps=None, segment=None,
                    pedal_pct=None, torque_nm=None) -> dict:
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
    segment : array of shape (n_samples,), optional
        Stretches of a log with cuts between them (``segment`` column): each is resampled and
        differentiated on its own, then the seconds of all are taken together; nothing is
        interpolated across a cut.
    pedal_pct, torque_nm : arrays of shape (n_samples,), % and Nm, optional
        Accelerator pedal and motor torque: the ``pedal`` block, on the trace's own time step
        (:func:`pipeline.realism.pedal.pedal_figures`); without a pedal it is None.

    Returns
    -------
    dict
        ``{"trip": ..., "dynamics": {"urban", "rural", "motorway"}, "human": ..., "pedal": ...}``,
        JSON-ready:
        floats rounded, None where undefined, never NaN. See
        :func:`pipeline.realism.rde.trip_figures`, :func:`pipeline.realism.rde.bin_dynamics`
        and :func:`pipeline.realism.human.human_figures`.

    Raises
    ------
    ValueError
        Shapes that do not match, NaN speeds, time not strictly increasing.
    """
    t_s, speed_mps = check_trace(t_s, speed_mps)
    pieces = stretches(segment, t_s.size, min_samples=2)
    v = np.concatenate([resample_1hz(t_s[p], speed_mps[p])[1] for p in pieces])
    z = _joined(t_s, elevation_m, "elevation_m", pieces)
    limit = _joined(t_s, speed_limit_mps, "speed_limit_mps", pieces)
    a = np.concatenate([acceleration_mps2(resample_1hz(t_s[p], speed_mps[p])[1]) for p in pieces])
    masks = speed_bin_masks(v)
    pedal = None
    if pedal_pct is not None:
        pedal = pedal_figures(t_s, speed_mps, pedal_pct, torque_nm=torque_nm, segment=segment)
    return {"trip": trip_figures(v, masks, z),
            "dynamics": dynamics_figures(v, a, masks),
            "human": human_figures(v, a, limit),
            "pedal": pedal}


def _joined(t_s, values, name, pieces):
    if values is None:
        return None
    return np.concatenate([_optional_1hz(t_s[p], np.asarray(values, dtype=float)[p], name) for p in pieces])


def _optional_1hz(t_s, values, name):
    if values is None:
        return None
    values = np.asarray(values, dtype=float)
    if values.shape != t_s.shape:
        raise ValueError(f"{name}: shape {values.shape}; expected {t_s.shape} like t_s")
    return resample_1hz(t_s, values)[1]
