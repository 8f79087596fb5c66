"""The 1 Hz grid, central-difference acceleration and speed bins of the EU RDE rules.

Regulation (EU) 2017/1151, Annex IIIA, Appendix 7a (as amended by Regulation (EU) 2018/1832),
calculation of the trip indicators: the trip is evaluated on 1 Hz data; the acceleration of each second is the central
difference ``a_i = (v_{i+1} - v_{i-1}) / (2 * 3.6)`` with v in km/h, which is
``(v_{i+1} - v_{i-1}) / 2 s`` with v in m/s. Each second belongs to
urban driving at v <= 60 km/h, rural at 60 < v <= 90 km/h, motorway at v > 90 km/h
(Annex IIIA point 6, trip requirements).
"""

from __future__ import annotations

import numpy as np

KMH_PER_MPS = 3.6
URBAN_MAX_KMH = 60.0
RURAL_MAX_KMH = 90.0
BINS = ("urban", "rural", "motorway")


def check_trace(t_s, speed_mps) -> tuple[np.ndarray, np.ndarray]:
    """Check a speed trace for meaning; returns both as float arrays.

    Raises
    ------
    ValueError
        The message starts with the argument's name: shape, NaN values, time not increasing.
    """
    t_s = np.asarray(t_s, dtype=float)
    speed_mps = np.asarray(speed_mps, dtype=float)
    if t_s.ndim != 1 or t_s.size < 2:
        raise ValueError(f"t_s: shape {t_s.shape}; expected (n_samples,) with n_samples >= 2")
    if speed_mps.shape != t_s.shape:
        raise ValueError(f"speed_mps: shape {speed_mps.shape}; expected {t_s.shape} like t_s")
    if not np.all(np.isfinite(t_s)):
        raise ValueError(f"t_s: {int(np.sum(~np.isfinite(t_s)))} values are NaN or infinite; "
                         "expected finite times")
    step = np.diff(t_s)
    if np.any(step <= 0):
        i = int(np.argmax(step <= 0))
        raise ValueError(f"t_s: not increasing at t_s={t_s[i + 1]:g} (after {t_s[i]:g}); "
                         "expected strictly increasing times")
    bad = ~np.isfinite(speed_mps)
    if bad.any():
        raise ValueError(f"speed_mps: {int(bad.sum())} values are NaN (first at "
                         f"t_s={t_s[np.argmax(bad)]:g}); expected finite speeds")
    return t_s, speed_mps


def resample_1hz(t_s: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Linear interpolation onto ``t0, t0 + 1 s, ...`` (the last partial second is dropped).

    Parameters
    ----------
    t_s : ndarray of shape (n_samples,), s
        Strictly increasing times.
    values : ndarray of shape (n_samples,)
        Any signal; NaN samples are left out of the interpolation, and a 1 Hz point whose
        neighbours are mostly NaN is NaN (so a limit that is NaN stays NaN).

    Returns
    -------
    t_1hz : ndarray of shape (m,), s
    values_1hz : ndarray of shape (m,)
    """
    t_1hz = t_s[0] + np.arange(int(np.floor(t_s[-1] - t_s[0] + 1e-9)) + 1, dtype=float)
    values = np.asarray(values, dtype=float)
    finite = np.isfinite(values)
    if finite.all():
        return t_1hz, np.interp(t_1hz, t_s, values)
    if not finite.any():
        return t_1hz, np.full(t_1hz.shape, np.nan)
    out = np.interp(t_1hz, t_s[finite], values[finite])
    out[np.interp(t_1hz, t_s, finite.astype(float)) < 0.5] = np.nan
    return t_1hz, out


def acceleration_mps2(speed_1hz_mps: np.ndarray) -> np.ndarray:
    """Central-difference acceleration of a 1 Hz speed trace, m/s².

    ``a_i = (v_{i+1} - v_{i-1}) / 2 s`` (Regulation (EU) 2017/1151, Annex IIIA, Appendix 7a,
    as amended by (EU) 2018/1832); the first and last second, where the regulation
    gives no formula, take the one-sided difference.

    Parameters
    ----------
    speed_1hz_mps : ndarray of shape (m,), m/s, m >= 2
    """
    return np.gradient(np.asarray(speed_1hz_mps, dtype=float), 1.0)


def speed_bin_masks(speed_1hz_mps: np.ndarray) -> dict[str, np.ndarray]:
    """Boolean masks of the urban (<= 60 km/h), rural (60-90] and motorway (> 90 km/h) seconds."""
    v_kmh = np.asarray(speed_1hz_mps) * KMH_PER_MPS
    return {"urban": v_kmh <= URBAN_MAX_KMH,
            "rural": (v_kmh > URBAN_MAX_KMH) & (v_kmh <= RURAL_MAX_KMH),
            "motorway": v_kmh > RURAL_MAX_KMH}


def stretches(segment, n_samples: int, *, min_samples: int = 1) -> list[slice]:
    """The stretches of a trace between its cuts (the ``segment`` column of a measured log), as
    slices; without a segment the whole trace. Stretches shorter than `min_samples` are left out.

    Raises
    ------
    ValueError
        A segment whose shape is not (n_samples,).
    """
    if segment is None:
        return [slice(0, n_samples)] if n_samples >= min_samples else []
    seg = np.asarray(segment)
    if seg.shape != (n_samples,):
        raise ValueError(f"segment: shape {seg.shape}; expected {(n_samples,)} like t_s")
    cuts = np.flatnonzero(np.diff(seg) != 0) + 1
    return [slice(int(a), int(b)) for a, b in zip(np.r_[0, cuts], np.r_[cuts, n_samples]) if b - a >= min_samples]


def json_number(value, ndigits: int):
    """A finite float rounded to ``ndigits``, or None (never NaN or inf in JSON)."""
    if value is None:
        return None
    value = float(value)
    return round(value, ndigits) if np.isfinite(value) else None
