"""Realism against measured logs: the pedal figures by hand, the SAFD distance, the logs' spread
and noise floor, and ``evtorque realism FILE --against LOGS`` on real files."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.cli import main
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.realism.against import (
    MovingSeconds,
    hellinger,
    judge,
    log_spread,
    noise_floor,
    safd_distance,
    summarise_judgement,
)
from evtorque.pipeline.realism.files import realism_job
from evtorque.pipeline.realism.pedal import count_reversals, pedal_figures, pedal_rates


# ---- pedal figures ----------------------------------------------------------------------------
@pytest.mark.parametrize("pedal, reversals", [
    ([0, 10, 0], 1), ([0, 10, 9.8, 10, 0], 1), ([0, 10, 9, 10], 2), ([5, 5.4, 5.0, 5.3], 0),
    ([0, 0.4, 0.8, 0.2, 1.0], 2), ([], 0), ([3.0], 0)])
def test_reversals_count_turning_points_beyond_the_hysteresis(pedal, reversals):
    assert count_reversals(np.asarray(pedal, dtype=float)) == reversals


def _sine_drive(f_hz=0.1, seconds=600.0, amplitude_pct=10.0):
    t = np.round(np.arange(0.0, seconds, 0.1), 6)
    return t, np.full(t.size, 10.0), 20.0 + amplitude_pct * np.sin(2 * np.pi * f_hz * t)


def test_sine_pedal_by_hand():
    """20 + 10 sin(2 pi 0.1 t) for 600 s at 10 m/s: 2 reversals a period (every peak and trough
    of the 60 periods, the first rise only sets the direction), and the 0.5 s rate's median is the derivative's amplitude
    2 pi 0.1 10 %/s times cos(pi/4) (the median of |cos| of a uniform phase) times the window's
    sinc, sin(pi 0.1 0.5) / (pi 0.1 0.5)."""
    t, v, p = _sine_drive()
    fig = pedal_figures(t, v, p)
    moving_min = (t[-1] - t[0]) / 60.0
    assert fig["reversals_per_min"] == pytest.approx(120 / moving_min, abs=0.01)
    x = math.pi * 0.1 * 0.5
    expected_median = 2 * math.pi * 0.1 * 10.0 * math.cos(math.pi / 4) * math.sin(x) / x
    assert fig["rate_median_pct_per_s"] == pytest.approx(expected_median, rel=0.01)
    assert fig["zero_pedal_share_pct"] == 0.0 and fig["liftoffs_per_km"] == 0.0
    assert fig["held_share_pct"] == 0.0
    assert "torque_rate_p95_nm_per_s" not in fig  # no torque given


def test_lift_offs_zero_pedal_holds_and_torque_by_hand():
    """Five 100 s blocks at 10 m/s (5 km): pedal 30 % held 90 s, then 10 s at zero pedal; a
    logger's single repeated samples in a ramp are no hold; the torque's 1st percentile."""
    t = np.round(np.arange(0.0, 500.0, 0.1), 6)
    v = np.full(t.size, 10.0)
    phase = t % 100.0
    p = np.where(phase < 90.0, 30.0, 0.0)
    torque = np.where(phase < 90.0, 50.0, -80.0)
    fig = pedal_figures(t, v, p, torque_nm=torque)
    assert fig["liftoffs_per_km"] == pytest.approx(5 / ((t[-1] - t[0]) * 10.0 / 1000.0), rel=1e-3)
    assert fig["zero_pedal_share_pct"] == pytest.approx(10.0, abs=0.05)
    assert fig["held_share_pct"] == pytest.approx(100.0 * (1 - 9 * 0.1 / (t[-1] - t[0])), abs=0.01)  # 9 steps move
    assert fig["torque_p01_nm"] == -80.0 and fig["torque_p99_nm"] == 50.0
    # the torque jumps by 130 Nm in 10 of the 4,999 steps (0.2 %): its 95th percentile rate is 0,
    # the same below 60 km/h (all of it) and at a held pedal (the jumps come with the pedal's)
    assert fig["torque_rate_p95_nm_per_s"] == 0.0 and fig["torque_rate_urban_p95_nm_per_s"] == 0.0
    assert fig["torque_rate_held_p95_nm_per_s"] == 0.0 and fig["slow_share_pct"] == 0.0
    ramp = np.round(np.arange(0.0, 100.0, 0.1), 6)
    pr = 0.2 * ramp * 10.0 % 60.0
    pr[5::10] = pr[4::10]  # one repeated sample a second
    assert pedal_figures(ramp, np.full(ramp.size, 10.0), pr)["held_share_pct"] == 0.0


def test_torque_rate_at_a_held_pedal_and_below_15_kmh_by_hand():
    """A held pedal at 20 % while the torque ramps 2 Nm a step (20 Nm/s) for the first half and
    the pedal ramps 1 % a step with the torque 10 Nm a step (100 Nm/s) for the second: the held
    steps' rate is 20 Nm/s; the first half at 3 m/s (10.8 km/h: slow), the second at 25 m/s (90
    km/h: not urban), so the urban rate is 20 Nm/s and the slow share 50 %."""
    t = np.round(np.arange(0.0, 200.0, 0.1), 6)
    first = t < 100.0
    v = np.where(first, 3.0, 25.0)
    p = np.where(first, 20.0, 20.0 + (np.arange(t.size) - 1000) % 50)
    torque = np.where(first, (2.0 * np.arange(t.size)) % 100.0, (10.0 * np.arange(t.size)) % 500.0)
    fig = pedal_figures(t, v, p, torque_nm=torque)
    assert fig["torque_rate_held_p95_nm_per_s"] == pytest.approx(20.0)
    assert fig["torque_rate_urban_p95_nm_per_s"] == pytest.approx(20.0)
    assert fig["slow_share_pct"] == pytest.approx(50.0, abs=0.1)
    assert fig["torque_rate_p95_nm_per_s"] == pytest.approx(100.0)


def test_nothing_counts_across_a_cut_or_at_standstill():
    """Two stretches whose pedals differ by 40 %: the jump at the cut is no step, no reversal, no
    rate; standstill seconds are not moving time."""
    t = np.round(np.arange(0.0, 200.0, 0.1), 6)
    seg = (t >= 100.0).astype(int)
    p = np.where(seg == 0, 10.0, 50.0)
    v = np.full(t.size, 10.0)
    fig = pedal_figures(t, v, p, segment=seg)
    assert fig["reversals_per_min"] == 0.0 and fig["rate_median_pct_per_s"] == 0.0
    assert pedal_rates(t, v, p, seg).max() == 0.0
    assert pedal_rates(t, v, p).max() == pytest.approx(40.0 / 0.5)  # without the cut it is a jump
    standing = pedal_figures(t, np.zeros(t.size), p)
    assert standing["reversals_per_min"] is None and standing["zero_pedal_share_pct"] is None


# ---- SAFD distance, spread, noise floor --------------------------------------------------------
def test_hellinger_by_hand():
    assert hellinger(np.array([3.0, 0.0]), np.array([6.0, 0.0])) == 0.0
    assert hellinger(np.array([1.0, 0.0]), np.array([0.0, 1.0])) == pytest.approx(1.0)
    assert hellinger(np.array([1.0, 0.0]), np.array([1.0, 1.0])) == pytest.approx(math.sqrt(1 - math.sqrt(0.5)))
    assert hellinger(np.zeros(2), np.ones(2)) is None


def _moving(speed_kmh, accel):
    return MovingSeconds(np.asarray(speed_kmh, float), np.asarray(accel, float))


def test_safd_distance_per_bin_and_beyond_the_cells():
    """Urban seconds alike, motorway seconds in different acceleration cells; an acceleration
    beyond the outer cell counts in it (not lost)."""
    p = _moving([30, 30, 120, 120], [0.1, 0.1, 0.1, 0.1])
    q = _moving([30, 30, 120, 120], [0.1, 0.1, 1.1, 1.1])
    d = safd_distance(p, q)
    assert d["urban"] == 0.0 and d["motorway"] == pytest.approx(1.0) and d["rural"] is None
    assert d["all"] == pytest.approx(math.sqrt(0.5), abs=1e-4)  # half the mass disjoint
    assert _moving([30], [9.0]).histogram().sum() == 1 and _moving([300], [-9.0]).histogram().sum() == 1


def test_spread_judgement_and_noise_floor():
    logs = {f"log{i}": {"pedal": {"reversals_per_min": float(v)}, "human": {"steady_share_pct": 10.0 + i}}
            for i, v in enumerate([20, 24, 28, 32, 36])}
    spread = log_spread(logs)
    s = spread["pedal.reversals_per_min"]
    assert (s["min"], s["q25"], s["median"], s["q75"], s["max"], s["n"]) == (20, 24, 28, 32, 36, 5)
    assert spread["dynamics.urban.rpa_mps2"]["n"] == 0  # no log has the bin
    lap = {"pedal": {"reversals_per_min": 33.0}, "human": {"steady_share_pct": 20.0}}
    j = judge(lap, spread)
    assert j["pedal.reversals_per_min"] == {"value": 33.0, "within_range": True, "within_iqr": False}
    assert j["human.steady_share_pct"]["within_range"] is False
    assert j["dynamics.urban.rpa_mps2"]["within_range"] is None
    summary = summarise_judgement(j)
    assert summary["outside_range"] == ["human.steady_share_pct"]
    assert summary["outside_iqr"] == ["human.steady_share_pct", "pedal.reversals_per_min"]
    rng = np.random.default_rng(0)
    seconds = {f"log{i}": _moving(rng.uniform(5, 50, 2000), rng.normal(0, 0.5, 2000)) for i in range(4)}
    floor = noise_floor(seconds)
    assert floor["halves"]["logs"] == [["log0", "log2"], ["log1", "log3"]]
    assert 0.0 < floor["halves"]["all"] < 0.15  # same distribution: sampling noise only
    assert floor["log_to_rest"]["all"]["max"] >= floor["log_to_rest"]["all"]["median"] > 0.0


def test_a_short_dynamics_bin_does_not_set_the_spread():
    """A log's bin with fewer than the 150 points of a > 0.1 m/s² the RDE rules ask is left out."""
    logs = {"a": {"dynamics": {"motorway": {"rpa_mps2": 0.1, "n_pos": 149}}},
            "b": {"dynamics": {"motorway": {"rpa_mps2": 0.2, "n_pos": 150}}}}
    s = log_spread(logs)["dynamics.motorway.rpa_mps2"]
    assert s["n"] == 1 and s["median"] == 0.2


# ---- the job and the command line ------------------------------------------------------------------
def _dataset(path, seed, *, pedal_noise=1.0, source=None, segment=False):
    """A drive of sines with a pedal that follows the acceleration, and a torque."""
    rng = np.random.default_rng(seed)
    t = np.round(np.arange(0.0, 900.0, 0.1), 6)
    v = np.clip(12.0 + 6.0 * np.sin(t / (25.0 + seed)) + 2.0 * np.sin(t / 7.0), 0.0, None)
    a = np.gradient(v, 0.1)
    p = np.clip(25.0 + 20.0 * a + pedal_noise * rng.standard_normal(t.size), 0.0, 100.0)
    cols = {"t_s": t, "vx_mps": v, "pedal_pct": p, "torque_nm": 4.0 * (p - 25.0),
            "elevation_m": np.full(t.size, 500.0)}
    if segment:
        cols["segment"] = (t >= 450.0).astype(np.int32)
    path.parent.mkdir(parents=True, exist_ok=True)
    meta = {b"source": (source or path.parent.name).encode()}
    pq.write_table(pa.table(cols).replace_schema_metadata(meta), path)
    return path


def test_realism_against_logs_writes_the_comparison(tmp_path, capsys):
    logs = [_dataset(tmp_path / "logs" / f"Trip{i}" / "dataset.parquet", i, pedal_noise=0.3, segment=True)
            for i in range(4)]
    calm = _dataset(tmp_path / "calm" / "dataset.parquet", 9, pedal_noise=0.0)
    jittery = _dataset(tmp_path / "jittery" / "dataset.parquet", 9, pedal_noise=5.0)
    out = tmp_path / "out"
    assert main(["realism", str(calm), str(jittery), "--against", str(tmp_path / "logs"), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "against 4 logs" in printed and "SAFD distance" in printed
    data = json.loads((out / "realism.json").read_text())
    against = data["against"]
    assert [lg["name"] for lg in against["logs"]] == ["Trip0", "Trip1", "Trip2", "Trip3"]
    assert against["logs"][0]["path"] == "../logs/Trip0/dataset.parquet"
    assert data["figures"] == ["safd.png", "against.png"] and (out / "against.png").stat().st_size > 10_000
    rev = {name: against["judged"][name]["pedal.reversals_per_min"] for name in ("calm", "jittery")}
    spread = against["spread"]["pedal.reversals_per_min"]
    assert rev["calm"]["value"] < spread["min"] <= spread["max"] < rev["jittery"]["value"]
    assert "pedal.reversals_per_min" in against["summary"]["jittery"]["outside_range"]
    # the same speed as the logs' own shape: the distance to them is of the order of their noise floor
    assert against["safd_distance"]["calm"]["all"] < 3 * against["noise_floor"]["log_to_rest"]["all"]["max"]
    assert against["log_figures"]["Trip0"]["pedal"]["reversals_per_min"] is not None


def test_a_log_that_is_also_a_file_is_refused_and_nothing_is_written(tmp_path):
    log = _dataset(tmp_path / "logs" / "Trip0" / "dataset.parquet", 0)
    with pytest.raises(InputError, match="both as a FILE and as a log of --against"):
        realism_job([log], tmp_path / "out", against=[tmp_path / "logs"])
    assert not (tmp_path / "out").exists()
    bad = tmp_path / "bad" / "dataset.parquet"
    bad.parent.mkdir()
    t = np.arange(0.0, 100.0, 0.1)
    p = np.full(t.size, 10.0)
    p[5] = np.nan
    pq.write_table(pa.table({"t_s": t, "vx_mps": np.full(t.size, 5.0), "pedal_pct": p}), bad)
    assert main(["realism", str(log), "--against", str(bad), "--out", str(tmp_path / "out2")]) == 2
    assert not (tmp_path / "out2").exists()


MEASURED = Path(__file__).resolve().parents[3] / "shared" / "measured" / "bmw_i3"


@pytest.mark.skipif(not MEASURED.is_dir(), reason="the measured logs of ../shared are not here")
def test_a_lap_of_the_calibrated_i3_drives_within_the_i3_drivers_spread(tmp_path, small_scenario):
    """Seed 0 of the short test loop with the calibrated i3 (regeneration on) and the i3's drivers
    (vehicle/drivers/i3_drivers.toml) against the 32 summer trips: the pedal's, the torque's and the
    speed's figures lie within the trips' range, the torque rate too (the default driver's is a
    third of the trips'). This short urban loop has its one-pedal drivers lift off 3.5 times a
    km: their time at zero pedal and in holds stays within a quarter above the trips' highest
    (8.0 % and 10.4 % against 7.6 and 10.7 %; on rwd_loop and rde_loop within, see the README)."""
    from evtorque.pipeline.jobs.generate import generate
    from evtorque.pipeline.logs.importer import import_logs

    import_logs(sorted(MEASURED.glob("TripA*.csv.gz")), "bmw_i3_60ah", tmp_path / "logs")
    generate(small_scenario, 0, tmp_path / "lap", vehicle="bmw_i3_60ah_calibrated", regen=True, driver="i3_drivers")
    result = realism_job([tmp_path / "lap" / "dataset.parquet"], against=[tmp_path / "logs"])
    judged = result["against"]["judged"]["small_loop/seed=0"]
    spread = result["against"]["spread"]
    for name in ("pedal.reversals_per_min", "pedal.rate_median_pct_per_s", "pedal.rate_p90_pct_per_s",
                 "pedal.liftoffs_per_km", "pedal.torque_p01_nm", "pedal.torque_rate_p95_nm_per_s",
                 "pedal.torque_rate_held_p95_nm_per_s", "dynamics.urban.rpa_mps2", "dynamics.urban.va_pos95_m2ps3",
                 "human.steady_share_pct", "human.accel_std_mps2"):
        assert judged[name]["within_range"], (name, judged[name], spread[name])
    for name in ("pedal.zero_pedal_share_pct", "pedal.held_share_pct"):
        assert spread[name]["min"] <= judged[name]["value"] <= 1.25 * spread[name]["max"], (name, judged[name])