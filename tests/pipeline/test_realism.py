"""Realism figures: EU RDE trip and dynamics (Reg. (EU) 2017/1151 Annex IIIA, App. 7a, as
amended by (EU) 2018/1832), human-likeness figures, the file job and the SAFD histogram."""

from __future__ import annotations

import json

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.realism import realism_figures
from evtorque.pipeline.realism.files import realism_job, realism_of_file
from evtorque.pipeline.realism.human import count_stops
from evtorque.pipeline.realism.plots import safd_histogram
from evtorque.pipeline.realism.rde import bin_dynamics, rpa_min_mps2, va_pos95_max_m2ps3


def _leaves(tree, prefix=""):
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield from _leaves(v, f"{prefix}/{k}")
    else:
        yield prefix, tree


def _blocks(speed_mps_and_seconds):
    """1 Hz trace of constant-speed blocks [(speed_mps, seconds), ...]."""
    v = np.concatenate([np.full(n, s, dtype=float) for s, n in speed_mps_and_seconds])
    return np.arange(v.size, dtype=float), v


# ---- limits ---------------------------------------------------------------------------------
@pytest.mark.parametrize("vbar_kmh, rpa_min, va_max", [
    (31.0, 0.126, 18.7), (72.4, 0.060, 24.3), (120.6, 0.025, 27.9)])
def test_limit_formulas_match_the_lap_table(vbar_kmh, rpa_min, va_max):
    """App. 7a limits against figures measured on a lap (urban, rural, motorway)."""
    assert round(rpa_min_mps2(vbar_kmh), 3) == rpa_min
    assert round(va_pos95_max_m2ps3(vbar_kmh), 1) == va_max


# ---- known traces ---------------------------------------------------------------------------
def test_constant_speed_is_steady_without_positive_acceleration():
    t = np.arange(0.0, 600.0)
    r = realism_figures(t, np.full(t.size, 15.0))
    assert r["human"]["steady_share_pct"] == 100.0
    assert r["human"]["stops_per_km"] == 0.0
    assert r["human"]["idle_share_pct"] == 0.0
    assert r["human"]["above_limit_share_pct"] is None
    urban = r["dynamics"]["urban"]
    assert urban["rpa_mps2"] == 0.0 and urban["n_pos"] == 0 and urban["va_pos95_m2ps3"] is None
    assert urban["valid"] is False
    for k in ("rural", "motorway"):  # empty bins
        assert r["dynamics"][k]["vbar_kmh"] is None and r["dynamics"][k]["valid"] is False
    assert r["trip"]["urban_distance_share_pct"]["value"] == 100.0
    assert r["trip"]["elevation_gain_m_per_100km"]["value"] is None


def test_constant_acceleration_ramp_hand_calculated():
    """v = 0.4 m/s² * t, t = 0..100 s: every second has a = 0.4, so RPA = 0.4 in each bin;
    v*a = 0.16 t; urban t = 0..41, rural 42..62, motorway 63..100."""
    t = np.arange(101.0)
    r = realism_figures(t, 0.4 * t)
    d = r["dynamics"]
    assert [d[k]["n_pos"] for k in ("urban", "rural", "motorway")] == [42, 21, 38]
    for k in ("urban", "rural", "motorway"):
        assert d[k]["rpa_mps2"] == pytest.approx(0.4)
    # 95th percentile, rank 0.95 * M between the ranks around it (1-based, P_j = j / M)
    assert d["urban"]["va_pos95_m2ps3"] == pytest.approx(0.16 * 38 + 0.9 * 0.16)      # 6.224
    assert d["rural"]["va_pos95_m2ps3"] == pytest.approx(0.16 * 60 + 0.95 * 0.16)     # 9.752
    assert d["motorway"]["va_pos95_m2ps3"] == pytest.approx(0.16 * 98 + 0.1 * 0.16)   # 15.696
    # distances 0.4 * sum(t): total 2020 m, urban 344.4, rural 436.8, motorway 1238.8
    trip = r["trip"]
    assert trip["urban_distance_share_pct"]["value"] == pytest.approx(100 * 344.4 / 2020, abs=0.01)
    assert trip["rural_distance_share_pct"]["value"] == pytest.approx(100 * 436.8 / 2020, abs=0.01)
    assert trip["motorway_distance_share_pct"]["value"] == pytest.approx(100 * 1238.8 / 2020,
                                                                        abs=0.01)
    assert trip["speed_max_kmh"]["value"] == pytest.approx(144.0)


# ---- just inside / just outside -------------------------------------------------------------
def test_va_pos95_limit_just_inside_and_outside():
    """200 urban seconds at 10 m/s (36 km/h) all with v*a = limit -/+ 0.01 m²/s³."""
    va_max = va_pos95_max_m2ps3(36.0)
    v = np.full(200, 10.0)
    inside = bin_dynamics(v, np.full(200, (va_max - 0.01) / 10.0))
    outside = bin_dynamics(v, np.full(200, (va_max + 0.01) / 10.0))
    assert inside["va_pos95_max_m2ps3"] == pytest.approx(19.336)
    assert inside["valid"] is True and outside["valid"] is False
    assert outside["va_pos95_m2ps3"] > outside["va_pos95_max_m2ps3"]


def test_rpa_limit_just_inside_and_outside():
    """200 seconds at a = 0.5 m/s² plus K seconds at a = 0 (all 10 m/s): RPA = 100 / (200 + K);
    the minimum at 36 km/h is 0.1179 m/s² (K = 640 -> 0.1190, K = 660 -> 0.1163)."""
    def rpa_case(k):
        return bin_dynamics(np.full(200 + k, 10.0), np.r_[np.full(200, 0.5), np.zeros(k)])
    inside, outside = rpa_case(640), rpa_case(660)
    assert inside["rpa_min_mps2"] == pytest.approx(0.1179)
    assert inside["rpa_mps2"] == pytest.approx(100 / 840, abs=1e-4)
    assert inside["valid"] is True
    assert outside["rpa_mps2"] == pytest.approx(100 / 860, abs=1e-4)
    assert outside["valid"] is False


def test_n_pos_needs_150_samples():
    v = np.full(300, 10.0)
    assert bin_dynamics(v, np.r_[np.full(150, 0.5), np.zeros(150)])["valid"] is True
    assert bin_dynamics(v, np.r_[np.full(149, 0.5), np.zeros(151)])["valid"] is False


def test_urban_distance_share_window_28_vs_30_pct():
    """Urban 14 of 50 km (28 %) is outside the 29-44 % window, 15 of 50 km (30 %) inside."""
    _, v28 = _blocks([(10.0, 1400), (20.0, 900), (30.0, 600)])
    _, v30 = _blocks([(10.0, 1500), (20.0, 875), (35.0, 500)])
    s28 = realism_figures(np.arange(v28.size, dtype=float), v28)["trip"]
    s30 = realism_figures(np.arange(v30.size, dtype=float), v30)["trip"]
    assert s28["urban_distance_share_pct"]["value"] == pytest.approx(28.0, abs=0.05)
    assert s28["urban_distance_share_pct"]["valid"] is False
    assert s30["urban_distance_share_pct"]["value"] == pytest.approx(30.0, abs=0.05)
    assert s30["urban_distance_share_pct"]["valid"] is True
    assert s28["time_above_100kmh_s"]["valid"] is True           # 600 s at 108 km/h
    assert s30["rural_distance_share_pct"]["value"] == pytest.approx(35.0, abs=0.05)


def test_motorway_speed_windows():
    """3 % of motorway time above 145 km/h is allowed, 4 % is not; 161 km/h never is."""
    ok = realism_figures(*_blocks([(35.0, 970), (41.0, 30)]))["trip"]
    bad = realism_figures(*_blocks([(35.0, 960), (41.0, 40)]))["trip"]
    fast = realism_figures(*_blocks([(35.0, 990), (161 / 3.6 + 0.01, 10)]))["trip"]
    assert ok["motorway_above_145kmh_share_pct"]["valid"] is True
    assert bad["motorway_above_145kmh_share_pct"]["valid"] is False
    assert fast["speed_max_kmh"]["valid"] is False and ok["speed_max_kmh"]["valid"] is True


def test_elevation_gain_of_a_steady_climb():
    """20 m up over 10 km at 10 m/s: 200 m/100 km, start-end difference 20 m."""
    t, v = _blocks([(10.0, 1001)])
    r = realism_figures(t, v, elevation_m=0.002 * 10.0 * t)["trip"]
    assert r["elevation_gain_m_per_100km"]["value"] == pytest.approx(200.0, rel=0.01)
    assert r["urban_elevation_gain_m_per_100km"]["value"] == pytest.approx(200.0, rel=0.01)
    assert r["elevation_start_end_diff_m"]["value"] == pytest.approx(20.0)
    assert r["elevation_gain_m_per_100km"]["valid"] is True


# ---- human figures --------------------------------------------------------------------------
def test_stop_counting():
    """Standing at the start is no stop; stops of 5 s and 1 s and the final stand are three."""
    _, v = _blocks([(0.0, 10), (10.0, 50), (0.0, 5), (10.0, 50), (0.0, 1), (10.0, 50),
                    (0.0, 10)])
    assert count_stops(v) == 3
    r = realism_figures(np.arange(v.size, dtype=float), v)["human"]
    assert r["stops_per_km"] == pytest.approx(3 / 1.5, abs=0.01)   # 150 s at 10 m/s
    # crawling below 2 m/s between two standstills does not make a second stop
    assert count_stops(np.r_[np.full(5, 10.0), np.zeros(3), np.full(3, 1.0), np.zeros(3)]) == 1


def test_above_limit_share():
    """15 m/s under a 13 m/s limit is > 10 % above it, under 14 m/s it is not: 50 %."""
    t = np.arange(200.0)
    v = np.full(200, 15.0)
    limit = np.r_[np.full(100, 13.0), np.full(100, 14.0)]
    r = realism_figures(t, v, speed_limit_mps=limit)["human"]
    assert r["above_limit_share_pct"] == pytest.approx(50.0, abs=1.0)  # one blended second
    cycle = realism_figures(t, v, speed_limit_mps=np.full(200, np.nan))["human"]
    assert cycle["above_limit_share_pct"] is None


def test_10hz_input_gives_the_1hz_figures():
    t1 = np.arange(0.0, 400.0)
    v1 = np.clip(np.r_[0.5 * t1[:60], np.full(200, 30.0), 30.0 - 0.8 * np.arange(140)], 0, None)
    z1, lim1 = 5 * np.sin(t1 / 40.0), np.where(t1 < 200, 25.0, 33.0)
    t10 = np.round(np.arange(0, 3991) * 0.1, 6)
    at10 = [np.interp(t10, t1, x) for x in (v1, z1)]
    lim10 = np.where(t10 < 200, 25.0, 33.0)
    one = realism_figures(t1, v1, elevation_m=z1, speed_limit_mps=lim1)
    ten = realism_figures(t10, at10[0], elevation_m=at10[1], speed_limit_mps=lim10)
    assert dict(_leaves(ten)).keys() == dict(_leaves(one)).keys()
    for key, value in _leaves(one):
        other = dict(_leaves(ten))[key]
        assert other == (pytest.approx(value, abs=1e-6) if isinstance(value, float) else value), key


# ---- files ----------------------------------------------------------------------------------
def _write_dataset(path, t, v, *, source="demo_lap", extra=None):
    cols = {"t_s": t, "vx_mps": v, "elevation_m": 100 + 0.01 * np.asarray(t),
            "speed_limit_mps": np.full(len(t), 14.0)}
    cols.update(extra or {})
    table = pa.table(cols).replace_schema_metadata({b"source": source.encode()})
    pq.write_table(table, path)
    return path


def test_realism_job_writes_json_and_safd(tmp_path):
    t = np.arange(0.0, 300.0, 0.1)
    v = 12.0 + 3.0 * np.sin(t / 20.0)
    p = _write_dataset(tmp_path / "dataset.parquet", t, v)
    out = tmp_path / "out"
    result = realism_job([p], out)
    data = json.loads((out / "realism.json").read_text(),
                      parse_constant=lambda c: pytest.fail(f"{c} in JSON"))
    assert data == json.loads(json.dumps(result))
    assert set(data) == {"files", "realism", "figures"}
    assert data["files"] == [{"name": "demo_lap", "path": "../dataset.parquet"}]  # relative to out
    assert set(data["realism"]["demo_lap"]) == {"trip", "dynamics", "human", "pedal"}
    assert data["realism"]["demo_lap"]["pedal"] is None  # no pedal column
    assert set(data["realism"]["demo_lap"]["dynamics"]) == {"urban", "rural", "motorway"}
    assert (out / "safd.png").stat().st_size > 0 and data["figures"] == ["safd.png"]
    assert not list(out.glob(".staging-*"))
    assert data["realism"]["demo_lap"]["trip"]["elevation_start_end_diff_m"]["value"] \
        == pytest.approx(3.0, abs=0.01)


def test_trace_parquet_and_cycle_csv_are_read(tmp_path):
    t = np.arange(0.0, 120.0)
    trace = tmp_path / "trace.parquet"
    pq.write_table(pa.table({"t_s": t, "speed_mps": np.full(120, 10.0), "z_m": np.zeros(120),
                             "speed_limit_mps": np.full(120, 8.0)}), trace)
    r = realism_of_file(trace)
    assert r["human"]["above_limit_share_pct"] == 100.0
    assert r["trip"]["elevation_start_end_diff_m"]["value"] == 0.0
    csv = tmp_path / "cycle.csv"
    csv.write_text("t [s],v [km/h]\n" + "".join(f"{i},36\n" for i in range(121)))
    c = realism_of_file(csv)
    assert c["dynamics"]["urban"]["vbar_kmh"] == pytest.approx(36.0)
    assert c["human"]["above_limit_share_pct"] is None


@pytest.mark.parametrize("case, fault", [
    ("no_speed", "no speed column"), ("no_time", "no time column"),
    ("nan_speed", "3 values are NaN (first at t_s=12"), ("short", "expected at least 60 s"),
    ("not_increasing", "not increasing"), ("text", "not a Parquet or CSV file"),
    ("fake_parquet", "not a Parquet file")])
def test_bad_input_names_file_and_writes_nothing(tmp_path, case, fault):
    t = np.arange(0.0, 100.0)
    v = np.full(100, 10.0)
    good = _write_dataset(tmp_path / "good.parquet", t, v)
    path = tmp_path / "in.parquet"
    if case == "no_speed":
        pq.write_table(pa.table({"t_s": t, "pedal_pct": v}), path)
    elif case == "no_time":
        pq.write_table(pa.table({"time": t, "vx_mps": v}), path)
    elif case == "nan_speed":
        v[[12, 40, 41]] = np.nan
        _write_dataset(path, t, v)
    elif case == "short":
        _write_dataset(path, t[:50], v[:50])
    elif case == "not_increasing":
        t[30] = t[29]
        _write_dataset(path, t, v)
    elif case == "text":
        path = tmp_path / "in.txt"
        path.write_text("t,v\n0,1\n")
    elif case == "fake_parquet":
        path.write_text("this is not parquet")
    out = tmp_path / "out"
    with pytest.raises(InputError) as info:
        realism_job([good, path], out)
    message = str(info.value)
    assert "\n" not in message and str(path) in message and fault in message
    assert not out.exists()


def test_bad_input_leaves_existing_out_dir_untouched(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("x")
    bad = tmp_path / "x.parquet"
    pq.write_table(pa.table({"t_s": np.arange(10.0), "vx_mps": np.ones(10)}), bad)
    with pytest.raises(InputError):
        realism_job([bad], out)
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]


# ---- SAFD -----------------------------------------------------------------------------------
def test_safd_histogram_sums_to_100_pct_with_5kmh_and_quarter_ms2_bins():
    t = np.arange(0.0, 500.0, 0.1)
    v = np.clip(20.0 + 8.0 * np.sin(t / 15.0), 0, None)
    share, v_edges, a_edges = safd_histogram(t, v)
    assert share.sum() == pytest.approx(100.0)
    assert np.allclose(np.diff(v_edges), 5.0) and np.allclose(np.diff(a_edges), 0.25)
    assert share.shape == (v_edges.size - 1, a_edges.size - 1)
    # constant 36 km/h: all the time in the 35-40 km/h bin at a = 0
    share_c, v_c, a_c = safd_histogram(np.arange(100.0), np.full(100, 10.0))
    i, j = np.unravel_index(np.argmax(share_c), share_c.shape)
    assert share_c[i, j] == pytest.approx(100.0)
    assert v_c[i] <= 36.0 < v_c[i + 1] and a_c[j] <= 0.0 <= a_c[j + 1]
