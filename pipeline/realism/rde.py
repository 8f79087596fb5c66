"""Trip composition and trip dynamics after the EU RDE rules, on 1 Hz arrays.

Sources, all Regulation (EU) 2017/1151, Annex IIIA, as amended by Regulation (EU) 2018/1832:

- point 6 (trip requirements): distance shares urban 29-44 %, rural 23-43 %, motorway 23-43 %
  (of the trip distance, bins by instantaneous speed); at least 16 km in each bin; urban
  average speed 15-40 km/h including stops; stops (v < 1 km/h) 6-30 % of urban time; at least
  5 min above 100 km/h; motorway speed above 145 km/h for at most 3 % of motorway time, never
  above 160 km/h; trip duration 90-120 min; start and end elevation at most 100 m apart;
  cumulative positive elevation gain below 1200 m/100 km for the trip and its urban part;
- Appendix 7a (verification of trip dynamics): 95th percentile of ``v * a_pos`` and relative
  positive acceleration (RPA) per bin with their limits, a_pos = a > 0.1 m/s²;
- Appendix 7b (cumulative positive elevation gain): simplified here, see
  :func:`elevation_gain_m`.

All functions take the 1 Hz arrays of :mod:`pipeline.realism.grid`; each figure is a dict with
``value``, its window ``min`` / ``max`` (None where open) and ``valid``.
"""

from __future__ import annotations

import numpy as np

from evtorque.pipeline.realism.grid import BINS, KMH_PER_MPS, json_number

A_POS_MIN_MPS2 = 0.1            # App. 7a symbols: a_pos is an acceleration > 0.1 m/s²
N_POS_MIN = 150                 # App. 7a: samples with a_pos (M_k) needed per bin
STOP_MAX_KMH = 1.0              # Annex IIIA point 6: a stop is v < 1 km/h
ELEVATION_SMOOTH_M = 200.0      # moving-average window of the simplified App. 7b gain, m
_SHARE_WINDOWS_PCT = {"urban": (29.0, 44.0), "rural": (23.0, 43.0), "motorway": (23.0, 43.0)}


# ---- limits (App. 7a, verification of trip validity) ----------------------------------------------------------
def va_pos95_max_m2ps3(vbar_kmh: float) -> float:
    """Upper limit of the 95th percentile of v * a_pos, m²/s³, for a bin's mean speed in km/h.

    ``0.136 * vbar + 14.44`` for vbar <= 74.6 km/h, else ``0.0742 * vbar + 18.966``.
    """
    return 0.136 * vbar_kmh + 14.44 if vbar_kmh <= 74.6 else 0.0742 * vbar_kmh + 18.966


def rpa_min_mps2(vbar_kmh: float) -> float:
    """Lower limit of the relative positive acceleration, m/s², for a mean speed in km/h.

    ``-0.0016 * vbar + 0.1755`` for vbar <= 94.05 km/h, else 0.025.
    """
    return -0.0016 * vbar_kmh + 0.1755 if vbar_kmh <= 94.05 else 0.025


def percentile_95(values: np.ndarray) -> float:
    """95th percentile as App. 7a ranks it.

    Values sorted ascending, rank j = 1..M has the share P_j = j / M; the percentile is the value
    at P = 95 %, linearly interpolated between the two ranks around it (Hyndman-Fan type 4).
    """
    return float(np.percentile(values, 95.0, method="interpolated_inverted_cdf"))


# ---- dynamics -------------------------------------------------------------------------------
def bin_dynamics(speed_mps: np.ndarray, accel_mps2: np.ndarray) -> dict:
    """Dynamics figures of one speed bin's 1 Hz points.

    Parameters
    ----------
    speed_mps : ndarray of shape (n_points,), m/s
    accel_mps2 : ndarray of shape (n_points,), m/s², central difference over the whole trip

    Returns
    -------
    dict
        ``vbar_kmh``; ``va_pos95_m2ps3`` (95th percentile of v * a over points with
        a > 0.1 m/s²) and ``va_pos95_max_m2ps3``; ``rpa_mps2`` = sum(v * a_pos * 1 s) /
        sum(v * 1 s) over the bin (the denominator is the bin's whole distance) and
        ``rpa_min_mps2``; ``n_pos``; ``valid`` (va_pos95 <= max, rpa >= min, n_pos >= 150).
        With no points every figure is None (``n_pos`` 0) and ``valid`` False.
    """
    v = np.asarray(speed_mps, dtype=float)
    a = np.asarray(accel_mps2, dtype=float)
    pos = a > A_POS_MIN_MPS2
    n_pos = int(pos.sum())
    if v.size == 0:
        return {"vbar_kmh": None, "va_pos95_m2ps3": None, "va_pos95_max_m2ps3": None,
                "rpa_mps2": None, "rpa_min_mps2": None, "n_pos": 0, "valid": False}
    vbar_kmh = float(np.mean(v)) * KMH_PER_MPS
    va95 = percentile_95(v[pos] * a[pos]) if n_pos else None
    distance_m = float(np.sum(v))  # 1 s per point
    rpa = float(np.sum(v[pos] * a[pos])) / distance_m if distance_m > 0 else None
    va_max, rpa_min = va_pos95_max_m2ps3(vbar_kmh), rpa_min_mps2(vbar_kmh)
    valid = (va95 is not None and va95 <= va_max and rpa is not None and rpa >= rpa_min
             and n_pos >= N_POS_MIN)
    return {"vbar_kmh": json_number(vbar_kmh, 2), "va_pos95_m2ps3": json_number(va95, 3),
            "va_pos95_max_m2ps3": json_number(va_max, 3), "rpa_mps2": json_number(rpa, 4),
            "rpa_min_mps2": json_number(rpa_min, 4), "n_pos": n_pos, "valid": bool(valid)}


def dynamics_figures(speed_mps: np.ndarray, accel_mps2: np.ndarray,
                     masks: dict[str, np.ndarray]) -> dict:
    """:func:`bin_dynamics` for each bin in ``masks`` (urban, rural, motorway)."""
    return {k: bin_dynamics(speed_mps[masks[k]], accel_mps2[masks[k]]) for k in BINS}


# ---- trip -----------------------------------------------------------------------------------
def figure(value, *, lo=None, hi=None, ndigits=2, strict_hi=False, given=True) -> dict:
    """One trip figure: value rounded, its window and whether it lies inside.

    ``given=False`` (an input such as elevation was not supplied): value and valid are None.
    A value that cannot be computed (an empty bin) is None and not valid.
    """
    if not given:
        return {"value": None, "min": lo, "max": hi, "valid": None}
    ok = value is not None and np.isfinite(value)
    if ok and lo is not None:
        ok = value >= lo
    if ok and hi is not None:
        ok = value < hi if strict_hi else value <= hi
    return {"value": json_number(value, ndigits), "min": lo, "max": hi, "valid": bool(ok)}


def elevation_gain_m(distance_m: np.ndarray, elevation_m: np.ndarray,
                     in_part: np.ndarray | None = None) -> float:
    """Cumulative positive elevation gain, m (simplified Appendix 7b).

    Appendix 7b resamples the elevation onto the distance travelled, smooths it and sums the
    positive increments. Here: the 1 Hz elevation is interpolated onto a 1 m grid of the
    cumulative distance, smoothed by a centred moving average over 200 m (shorter at both
    ends, where the window stays centred and so a steady slope keeps its gain), and the
    positive increments are summed; with ``in_part`` (a 1 Hz mask) only the
    increments of metres driven in that part count. App. 7b's own two-stage filter and its
    treatment of missing or implausible GNSS heights are not reproduced.

    Parameters
    ----------
    distance_m : ndarray of shape (m,), m, cumulative distance at each 1 Hz point
    elevation_m : ndarray of shape (m,), m
    in_part : ndarray of bool, shape (m,), optional
    """
    moving = np.concatenate([[True], np.diff(distance_m) > 0])
    s, z = distance_m[moving], elevation_m[moving]
    if s[-1] - s[0] < 1.0:
        return 0.0
    grid = np.arange(s[0], s[-1], 1.0)
    z_grid = np.interp(grid, s, z)
    z_smooth = _centred_mean(z_grid, int(ELEVATION_SMOOTH_M // 2))
    rise = np.clip(np.diff(z_smooth), 0.0, None)
    if in_part is not None:
        # the metre ending at distance g was driven in the second i with
        # distance_m[i] < g <= distance_m[i + 1]
        owner = np.searchsorted(distance_m, grid[1:], side="left") - 1
        owner = np.clip(owner, 0, len(in_part) - 1)
        rise = rise[in_part[owner]]
    return float(np.sum(rise))


def _centred_mean(z: np.ndarray, half: int) -> np.ndarray:
    """Moving mean over 2 * half + 1 samples, the window shrunk symmetrically at both ends."""
    j = np.arange(z.size)
    h = np.minimum(half, np.minimum(j, z.size - 1 - j))
    c = np.concatenate([[0.0], np.cumsum(z)])
    return (c[j + h + 1] - c[j - h]) / (2 * h + 1)


def trip_figures(speed_mps: np.ndarray, masks: dict[str, np.ndarray],
                 elevation_m: np.ndarray | None = None) -> dict:
    """Trip composition figures (Annex IIIA point 6) of a 1 Hz speed trace.

    Parameters
    ----------
    speed_mps : ndarray of shape (m,), m/s, 1 Hz
    masks : dict of bool arrays of shape (m,), from ``speed_bin_masks``
    elevation_m : ndarray of shape (m,), m, optional; elevation figures None without it

    Returns
    -------
    dict
        Figures ``urban/rural/motorway_distance_share_pct``, ``urban/rural/motorway_distance_km``,
        ``urban_mean_speed_kmh``, ``urban_stop_share_pct``, ``time_above_100kmh_s``,
        ``motorway_above_145kmh_share_pct``, ``speed_max_kmh``, ``duration_min``,
        ``elevation_start_end_diff_m``, ``elevation_gain_m_per_100km``,
        ``urban_elevation_gain_m_per_100km``, and ``valid`` (every figure that could be judged
        is valid; figures of an input not given, valid None, are left out).
    """
    v_kmh = speed_mps * KMH_PER_MPS
    d_m = speed_mps * 1.0  # distance of each 1 Hz second
    total_m = float(np.sum(d_m))
    out = {}
    for k in ("urban", "rural", "motorway"):
        share = 100.0 * float(np.sum(d_m[masks[k]])) / total_m if total_m > 0 else None
        lo, hi = _SHARE_WINDOWS_PCT[k]
        out[f"{k}_distance_share_pct"] = figure(share, lo=lo, hi=hi)
    for k in ("urban", "rural", "motorway"):
        out[f"{k}_distance_km"] = figure(float(np.sum(d_m[masks[k]])) / 1000.0, lo=16.0, ndigits=3)
    urban = masks["urban"]
    n_urban = int(urban.sum())
    out["urban_mean_speed_kmh"] = figure(float(np.mean(v_kmh[urban])) if n_urban else None,
                                         lo=15.0, hi=40.0)
    stops = 100.0 * float(np.sum(v_kmh[urban] < STOP_MAX_KMH)) / n_urban if n_urban else None
    out["urban_stop_share_pct"] = figure(stops, lo=6.0, hi=30.0)
    out["time_above_100kmh_s"] = figure(float(np.sum(v_kmh > 100.0)), lo=300.0, ndigits=0)
    motorway = masks["motorway"]
    n_mw = int(motorway.sum())
    above = 100.0 * float(np.sum(v_kmh[motorway] > 145.0)) / n_mw if n_mw else None
    out["motorway_above_145kmh_share_pct"] = figure(above, hi=3.0)
    out["speed_max_kmh"] = figure(float(np.max(v_kmh)), hi=160.0)
    out["duration_min"] = figure((len(speed_mps) - 1) / 60.0, lo=90.0, hi=120.0)
    out.update(_elevation_figures(d_m, urban, elevation_m))
    out["valid"] = all(f["valid"] for f in out.values() if f["valid"] is not None)
    return out


def _elevation_figures(d_m, urban, elevation_m) -> dict:
    given = elevation_m is not None and bool(np.all(np.isfinite(elevation_m)))
    if not given:
        return {"elevation_start_end_diff_m": figure(None, hi=100.0, given=False),
                "elevation_gain_m_per_100km": figure(None, hi=1200.0, given=False),
                "urban_elevation_gain_m_per_100km": figure(None, hi=1200.0, given=False)}
    # the first second starts at distance 0; point i has covered the seconds before it
    distance_m = np.concatenate([[0.0], np.cumsum(d_m[:-1])])
    total_km = float(distance_m[-1]) / 1000.0
    urban_km = float(np.sum(d_m[urban])) / 1000.0
    gain = elevation_gain_m(distance_m, elevation_m)
    gain_urban = elevation_gain_m(distance_m, elevation_m, in_part=urban)
    return {
        "elevation_start_end_diff_m": figure(abs(float(elevation_m[-1] - elevation_m[0])),
                                             hi=100.0),
        "elevation_gain_m_per_100km": figure(100.0 * gain / total_km if total_km > 0 else None,
                                             hi=1200.0, strict_hi=True, ndigits=1),
        "urban_elevation_gain_m_per_100km": figure(
            100.0 * gain_urban / urban_km if urban_km > 0 else None, hi=1200.0,
            strict_hi=True, ndigits=1),
    }
