"""Gap filling: coverage gaps -> ego manoeuvres -> a dataset that covers more."""

import json
import tomllib

import pytest

from pipeline.cli import main
from pipeline.coverage.analysis import coverage
from pipeline.errors import InputError
from pipeline.coverage.gapfill import load_gaps, plan_manoeuvres
from pipeline.scenario.manoeuvres import ManoeuvrePlan, place_events
from pipeline.jobs.generate import generate
from pipeline.scenario.model import build_scenario, load_scenario


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    from pipeline.scenario.procedural import SMALL_LOOP, LoopParams, write_loop_scenario

    root = tmp_path_factory.mktemp("gap")
    sc = write_loop_scenario(root / "small", LoopParams(seed=8, **SMALL_LOOP))
    generate(sc, 1, root / "lap")
    cov = coverage([root / "lap" / "dataset.parquet"], root / "cov", figures=False)
    return root, sc, cov


def test_one_round_of_gap_filling_raises_coverage(base):
    root, sc, cov0 = base
    summary = generate(sc, 1, root / "filled", fill_gaps=root / "cov" / "coverage.json")
    assert summary["gap_filling"]["events_done"] >= 3
    assert summary["tracking_rmse_mps"] < 1.0
    # the filled lap visits bins the lap did not: together they cover clearly more
    both = coverage([root / "lap" / "dataset.parquet", root / "filled" / "dataset.parquet"], root / "cov1",
                    figures=False)
    assert both["coverage_pct"] > cov0["coverage_pct"] + 2.0


def test_plan_is_deterministic_and_events_sit_where_the_limit_allows(base):
    root, sc, _ = base
    gaps = load_gaps(root / "cov" / "coverage.json")
    plan = plan_manoeuvres(gaps, seed=3)
    assert plan == plan_manoeuvres(gaps, seed=3)
    assert ManoeuvrePlan.from_dict(plan.as_dict()) == plan  # the form scenario.toml stores
    info = build_scenario(load_scenario(sc)).route_info()
    events = place_events(plan, info, seed=3)
    assert events and [e["at_m"] for e in events] == sorted(e["at_m"] for e in events)
    starts, pos = {}, 0.0
    for e in info["edges"]:
        starts[e["id"]] = (pos, pos + e["length_m"], e["speed_mps"])
        pos += e["length_m"]
    for ev in events:
        limit = next(v for a, b, v in starts.values() if a <= ev["at_m"] < b)
        assert ev["min_limit_mps"] - 0.1 <= limit <= ev["max_limit_mps"]
        assert ev["from_mps"] < limit


def test_scenario_new_bakes_the_plan_into_the_scenario(base, tmp_path):
    root, _, _ = base
    from pipeline.scenario.procedural import SMALL_LOOP

    options = [f"--{k.replace('_', '-')}={v}" for k, v in SMALL_LOOP.items()]
    assert main(["scenario", "new", str(tmp_path / "f"), "--seed", "8", *options,
                 "--fill-gaps", str(root / "cov" / "coverage.json")]) == 0
    config = tomllib.loads((tmp_path / "f" / "scenario.toml").read_text())
    assert config["gap_filling"]["events"]
    summary = generate(tmp_path / "f", 1, tmp_path / "lap")
    assert summary["gap_filling"]["from"] == "scenario [gap_filling]"
    assert summary["gap_filling"]["events_done"] >= 1


def test_bad_coverage_file(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_gaps(tmp_path / "none.json")
    (tmp_path / "x.json").write_text("{")
    with pytest.raises(InputError, match="not valid JSON"):
        load_gaps(tmp_path / "x.json")
    (tmp_path / "y.json").write_text(json.dumps({"gaps": [{"size_bins": 3}]}))
    with pytest.raises(InputError, match=r"gaps\[0\]\.speed_kmh missing"):
        load_gaps(tmp_path / "y.json")
