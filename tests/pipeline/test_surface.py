"""Road surfaces: [surface] of a scenario, its profile along the route, the network's lane friction,
the drivers' adaptation in SUMO, the BEV on it, coverage per surface, a model with friction as an
input; same inputs and seed, same bytes."""

import json
from pathlib import Path
import re
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.generate import generate
from evtorque.pipeline.scenario.model import build_scenario, load_scenario
from evtorque.pipeline.scenario.surface import (PEAK_FRICTION, adaptation, grip_coefficients, max_climb_grade_pct,
                                       plan_from_table, surface_option, surface_profile, traction_accel_mps2)
from evtorque.pipeline.sumo.env import sumo_env
from tests.vehicle.vehicle_hand_calc import launch_accel_limit_mps2
from evtorque.vehicle import load_vehicle_params

SHORT_S = 300.0


@pytest.fixture(scope="module")
def leaf():
    return load_vehicle_params("leaf_2011")


@pytest.fixture(scope="module")
def small(tmp_path_factory, small_scenario):
    """The small loop, built (its route is the reference of the stretch tests)."""
    copy = tmp_path_factory.mktemp("surface") / "small"
    shutil.copytree(small_scenario, copy, ignore=shutil.ignore_patterns("build", ".*"))
    return build_scenario(load_scenario(copy))


def _with_surface(small, tmp_path, table: str):
    copy = tmp_path / "mixed"
    shutil.copytree(small.scenario.directory, copy, ignore=shutil.ignore_patterns("build", ".*"))
    text = (copy / "scenario.toml").read_text()
    start = text.index("\n[surface]\n") + 1
    end = text.index("\n[run]\n") + 1
    (copy / "scenario.toml").write_text(text[:start] + textwrap.dedent(table).strip() + "\n\n" + text[end:])
    return copy


def test_names_numbers_and_stretches_make_a_step_profile(small):
    info = small.route_info()
    edges = info["edges"]
    plan = plan_from_table({"lap": "wet", "stretches": [{"edges": [edges[1]["id"]], "surface": "ice"},
                                                        {"from_km": 1.0, "to_km": 1.5, "surface": 0.45},
                                                        {"from_km": 1.2, "to_km": 1.3, "surface": "snow"}],
                            "peak_friction": {"wet": 0.6}}, "test")
    assert plan.lap_friction == 0.6 and not plan.is_dry
    prof = surface_profile(plan, info, "test")
    start1 = edges[0]["length_m"]
    expect = [(0.0, 0.6), (start1, 0.1), (start1 + edges[1]["length_m"], 0.6), (1000.0, 0.45), (1200.0, 0.25),
              (1300.0, 0.45), (1500.0, 0.6)]
    assert len(prof["distance_m"]) == len(expect)
    for (d, mu), d_got, mu_got in zip(expect, prof["distance_m"], prof["friction"]):
        assert d_got == pytest.approx(d, abs=1e-3) and mu_got == mu
    assert prof["surface"][:2] == ["wet", "ice"] and prof["surface"][4] == "snow" and prof["surface"][3] == "0.45"
    assert surface_option("snow").lap_friction == PEAK_FRICTION["snow"] == 0.25
    assert surface_option("0.42").lap_friction == 0.42 and surface_option("dry").is_dry


def test_drivers_adapt_between_the_named_surfaces():
    assert adaptation(1.0) == (1.0, 250.0, 1.0, 1.0) and adaptation(1.3) == adaptation(1.0)
    speed, cap, accel, decel = adaptation(0.25)
    assert (speed, cap) == (0.7, 100.0) and accel < 1.0 and decel < accel
    mid = adaptation(0.475)  # half way between wet and snow
    assert mid[0] == pytest.approx(0.8) and mid[1] == pytest.approx(175.0)
    assert adaptation(0.05) == adaptation(0.1)


def test_grip_formula_is_the_hand_calculation(leaf):
    grip = grip_coefficients(leaf)
    for mu, grade in ((0.1, 0.0), (0.25, 0.0), (0.25, 5.0), (0.7, -3.0)):
        assert traction_accel_mps2(grip, mu, grade) == pytest.approx(launch_accel_limit_mps2(leaf, mu, grade),
                                                                     rel=1e-9)
    # a steady climb needs no acceleration: the steepest grade with zero traction acceleration
    for mu in (0.1, 0.25):
        steepest = max_climb_grade_pct(grip, mu)
        assert traction_accel_mps2(grip, mu, steepest) == pytest.approx(0.0, abs=1e-9)
    assert max_climb_grade_pct(grip, 0.1) == pytest.approx(4.56, abs=0.01)  # ice: rwd_loop's 7.7 % is too much
    assert max_climb_grade_pct(grip, 0.25) > 12.0


def test_build_puts_the_friction_on_the_lanes_and_the_profile_in_route_json(small, tmp_path):
    edge = small.route_info()["edges"][1]["id"]
    folder = _with_surface(small, tmp_path, f"""
        [surface]
        lap = "dry"
        stretches = [{{edges = ["{edge}"], surface = "snow"}}, {{from_km = 2.0, to_km = 2.5, surface = "ice"}}]
    """)
    built = build_scenario(load_scenario(folder))
    profile = built.route_info()["surface"]["profile"]
    assert sorted(set(profile["friction"])) == [0.1, 0.25, 1.0]
    net = built.net_path.read_text()
    marked = {k: float(v) for k, v in re.findall(r'<lane id="([^"]+)"[^>]*?friction="([^"]+)"', net)}
    assert marked[f"{edge}_0"] == 0.25 and all(not k.startswith(f"{edge}_0_") for k in marked)
    # netconvert's edge patch: the rest of the network is dry (no attribute), a junction's
    # internal lanes get the mean of the lanes they join
    assert {v for k, v in marked.items() if not k.startswith(":")} == {0.25, 0.1}
    assert all(0.1 <= v < 1.0 for v in marked.values())
    assert (built.net_path.parent / "friction.edg.xml").is_file()
    assert 'friction.edg.xml' in (built.net_path.parent / "net.netccfg").read_text()
    # SUMO reads it: lane.getFriction in a libsumo process of its own
    code = textwrap.dedent(f"""
        from evtorque.pipeline.sumo.worker import load_libsumo
        sim = load_libsumo()
        sim.simulation.start(["sumo", "-n", {str(built.net_path)!r}, "--no-step-log", "true"])
        print(sim.lane.getFriction("{edge}_0"), sim.lane.getFriction("{small.route_info()['edges'][0]['id']}_0"))
        sim.simulation.close()
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=sumo_env(), check=True)
    assert out.stdout.split()[-2:] == ["0.25", "1.0"]


@pytest.fixture(scope="module")
def snow_runs(small, tmp_path_factory):
    root = tmp_path_factory.mktemp("snow")
    runs = {}
    for tag, surface in (("dry", None), ("snow", "snow"), ("snow_again", "snow")):
        summary = generate(small.scenario.directory, 1, root / tag, duration_s=SHORT_S, surface=surface)
        runs[tag] = (root / tag, summary, pd.read_parquet(root / tag / "dataset.parquet"),
                     pd.read_parquet(root / tag / "trace.parquet"))
    return runs


def test_a_snow_lap_is_slower_gentler_and_feels_the_road(snow_runs):
    _, dry, ddf, dtr = snow_runs["dry"]
    out, snow, sdf, strace = snow_runs["snow"]
    assert snow["surface"]["lap"] == "snow" and snow["surface"]["source"] == "--surface"
    assert (sdf["road_friction"] == 0.25).all() and (ddf["road_friction"] == 1.0).all()
    assert (strace["road_friction"] == 0.25).all()
    assert snow["physics"]["ok"] and snow["teleports"] == 0 and snow["collisions"] == 0
    # slower: the lane speeds are the limits x 0.7; the ego stays near them
    moving = strace["speed_mps"] > 1.0
    assert (strace["speed_mps"] / strace["speed_limit_mps"])[moving].quantile(0.95) < 0.85
    assert snow["distance_m"] < 0.9 * dry["distance_m"]
    # gentler, and never beyond what the tyres give (traction control, anti-lock brakes)
    a = np.diff(sdf["vx_mps"].to_numpy()) / 0.1
    assert a.max() < 1.1 * 0.25 * 9.81 and a.min() > -1.1 * 0.25 * 9.81 - 0.5
    assert snow["physics"]["tyre_use_max"] < 1.1
    assert dry["surface"]["tcs_active_s"] == 0.0 and sdf["tcs_active"].any()
    assert sdf.loc[sdf["tcs_active"], "wheel_slip_pct"].max() > 1.0
    # the moment of a snow lap stays far below the motor's peak: the tyres bound it
    assert sdf["torque_nm"].max() < 110.0 < ddf["torque_nm"].max()
    # SUMO's files of the lap: the network with friction, the adapted types, the lane speeds
    config = (out / "sumo" / "lap.sumocfg").read_text()
    assert "vtypes.add.xml,surface.add.xml" in config
    extra = (out / "sumo" / "surface.add.xml").read_text()
    assert 'vTypeDistribution id="background@snow"' in extra and "variableSpeedSign" in extra
    # the ego's type: EIDM's driving error scaled like the starts (0.6), its own dry deceleration
    # (the run sets 3.5 x 0.55 m/s² for each snowy road)
    assert re.search(r'<vType id="ego@snow"[^>]* decel="3\.5"[^>]* sigmaerror="0\.12"', extra)
    # ... and SUMO's ego had it once scaled on the snow (3.5 x 0.55 = 1.925 m/s², not x 0.55²)
    assert snow["surface"]["ego_decel_mps2"] == {"0.25": pytest.approx(3.5 * 0.55, abs=1e-3)}
    assert "ego_decel_mps2" not in dry["surface"]
    types = set(re.findall(r'type="([^"]+)"', (out / "sumo" / "background.rou.xml").read_text()))
    assert types and all(t.endswith("@snow") for t in types)
    meta = json.loads(pq.read_schema(out / "dataset.parquet").metadata[b"surface"])
    assert meta["plan"]["lap"] == "snow" and meta["profile"]["friction"] == [0.25]


def test_same_surface_and_seed_same_bytes(snow_runs):
    a, b = snow_runs["snow"][0], snow_runs["snow_again"][0]
    for name in ("dataset.parquet", "trace.parquet"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name


def test_stretches_put_the_surface_where_they_say(small, tmp_path):
    edges = small.route_info()["edges"]
    folder = _with_surface(small, tmp_path, f"""
        [surface]
        lap = "dry"
        stretches = [{{edges = ["{edges[2]['id']}"], surface = "snow"}}, {{from_km = 1.6, to_km = 1.9, surface = 0.5}}]
    """)
    summary = generate(folder, 0, tmp_path / "out", duration_s=SHORT_S)
    df = pd.read_parquet(tmp_path / "out" / "dataset.parquet")
    trace = pd.read_parquet(tmp_path / "out" / "trace.parquet")
    assert summary["surface"]["stretches"] == 2 and summary["physics"]["ok"]
    # SUMO's ego: snow on the named edge (its junction lanes after it belong to the next edge's road)
    on_edge = trace["edge"].astype(str) == edges[2]["id"]
    assert (trace.loc[on_edge, "road_friction"] == 0.25).mean() > 0.9
    assert set(trace.loc[trace["road_friction"] == 0.25, "edge"].astype(str)) <= {edges[1]["id"], edges[2]["id"]}
    # the km stretch is 300 m long along the route (the ego's odometer adds the junctions' lanes)
    half = trace.loc[trace["road_friction"] == 0.5, "distance_m"]
    assert 295.0 < half.max() - half.min() < 345.0
    assert set(np.unique(df["road_friction"])) == {0.25, 0.5, 1.0}
    # the BEV meets each surface where the ego met it, with its front (driven) axle 1.1 m ahead
    front = 2.70 * (1.0 - 0.58)
    k = np.searchsorted(trace["distance_m"].to_numpy(), df["distance_m"].to_numpy() + front, side="right") - 1
    same = trace["road_friction"].to_numpy()[np.clip(k, 0, len(trace) - 1)] == df["road_friction"].to_numpy()
    assert same.mean() > 0.995


def test_coverage_per_surface_and_a_model_with_friction_as_input(snow_runs, tmp_path):
    from evtorque.pipeline.coverage.analysis import coverage
    from evtorque.pipeline.jobs.identify import train

    dry, snow = snow_runs["dry"][0] / "dataset.parquet", snow_runs["snow"][0] / "dataset.parquet"
    doc = coverage([dry, snow], tmp_path / "cov", figures=False)
    by = {s["surface"]: s for s in doc["by_surface"]}
    assert set(by) == {"dry", "snow"} and by["snow"]["road_friction"] == 0.25
    assert by["snow"]["torque_max_nm"] < by["dry"]["torque_max_nm"]
    assert by["snow"]["tcs_active_share_pct"] > 0.0 == by["dry"]["tcs_active_share_pct"]
    assert "## By road surface" in (tmp_path / "cov" / "coverage.md").read_text()
    tiny = dict(figures=False, na=1, nk=0, units=3, one_step_iters=20, horizons=(20,), free_run_iters=5,
                restarts=1, init_draws=2, n_threads=1)
    metrics = train([dry, snow], [], tmp_path / "model", inputs=["pedal_pct", "omega_radps", "vx_mps", "road_friction"],
                    **tiny)
    assert metrics["structure"]["narx"]["inputs"][-1] == "road_friction"
    # the friction feeds the tyres' limit only, no regressor of the network
    assert metrics["structure"]["narx"]["nb"][-1] == 0 and np.isfinite(metrics["narx"]["train"]["fit_sim_pct"])
    # with the road's friction the model holds its output at the tyres' limit (the car of the data)
    from evtorque.ident.derived import TyreLimit

    tyres = TyreLimit(**metrics["structure"]["narx"]["output_limit"]["tyre_limit_nm"])
    assert tyres.transfer_ratio == pytest.approx(0.55 / 2.70) and tyres.friction_use == 0.95  # the front-driven Leaf
    assert tyres.bounds([0.25], [0.0], [1.2])[1][0] == pytest.approx(81.0, abs=0.5)  # a launch on snow
    assert metrics["structure"]["linear"]["output_limit"] is None
    # the two laps of one scenario and seed are told apart by their surface
    assert {k for k in metrics["narx"] if k.startswith("train:")} == {"train:small_loop/seed=1",
                                                                      "train:small_loop/seed=1/surface=snow"}
    # friction alone of a dry lap does not vary: one line, not a model
    with pytest.raises(InputError, match=r"road_friction: constant \(1\) over the training data"):
        train([dry], [], tmp_path / "model_dry", inputs=["pedal_pct", "omega_radps", "vx_mps", "road_friction"],
              **tiny)


EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "batch_surfaces.toml"
TINY_OPTIONS = "units = 3, na = 1, nb = 1, nk = 0, one_step_iters = 20, horizons = [20], free_run_iters = [5], " \
               "restarts = 1, init_draws = 2, n_threads = 1, figures = false"


def test_the_surfaces_batch_example_is_valid():
    from evtorque.pipeline.batch.spec import load_batch

    batch = load_batch(EXAMPLE)
    jobs = batch.jobs
    assert {j.params.get("surface") for j in jobs.values() if j.kind == "generate"} == {None, "wet", "snow", "ice"}
    friction = jobs["friction_model"]
    assert friction.params["options"]["inputs"][-1] == "road_friction"
    assert {r.job for r in friction.refs if r.role == "train"} == {"dry/rwd_loop/seed=0", "snow/rwd_loop/seed=0"}
    assert {r.job for r in jobs["dry_model"].refs if r.role == "test"} == {
        "wet/rwd_loop/seed=1", "snow/rwd_loop/seed=0", "ice/winter_loop/seed=0"}


def test_a_small_form_of_the_surfaces_batch_runs(tmp_path):
    """The example with 90 s laps and tiny models: every job runs, the models are told apart."""
    from evtorque.pipeline.batch.run import run_batch

    text = EXAMPLE.read_text()
    text = re.sub(r"^(seeds = \d+)", r"\1\nduration_s = 90", text, flags=re.M)
    text = text.replace('name = "dry_model"', f'name = "dry_model"\noptions = {{{TINY_OPTIONS}}}')
    text = text.replace('options = {inputs = ["pedal_pct", "omega_radps", "vx_mps", "road_friction"]}',
                        f'options = {{inputs = ["pedal_pct", "omega_radps", "vx_mps", "road_friction"], {TINY_OPTIONS}}}')
    path = tmp_path / "surfaces.toml"
    path.write_text(text)
    manifest = run_batch(path, workers=2, out_dir=tmp_path / "out")
    assert manifest["status"] == "done", manifest.get("failed_jobs")
    ev = json.loads((tmp_path / "out" / "jobs" / "friction_model_on_surfaces" / "metrics.json").read_text())
    assert set(ev["narx"]) == {"rwd_loop/seed=1", "winter_loop/seed=0"}
    assert ev["structure"]["narx"]["inputs"][-1] == "road_friction"
    ice = pd.read_parquet(next((tmp_path / "out" / "datasets" / "source-winter_loop").rglob("*.parquet")))
    assert (ice["road_friction"] == 0.1).all() and ice["torque_nm"].max() < 40.0
