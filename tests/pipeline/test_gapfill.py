"""Gap filling: unvisited drivable bins -> ego manoeuvres -> laps that cover more, in rounds."""

import json
import tomllib

import numpy as np
import pytest

from evtorque.pipeline.cli import main
from evtorque.pipeline.coverage.analysis import coverage
from evtorque.pipeline.coverage.gapfill import load_coverage_doc, plan_manoeuvres
from evtorque.pipeline.errors import InputError
from evtorque.pipeline.jobs.generate import generate
from evtorque.pipeline.scenario.manoeuvres import ManoeuvrePlan, place_events
from evtorque.pipeline.scenario.model import build_scenario, load_scenario
from evtorque.vehicle import load_vehicle_params
from tests.stderr import error_lines


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    from evtorque.pipeline.scenario.procedural import SMALL_LOOP, LoopParams, write_loop_scenario

    root = tmp_path_factory.mktemp("gap")
    sc = write_loop_scenario(root / "small", LoopParams(seed=8, **SMALL_LOOP))
    generate(sc, 1, root / "lap")
    cov = coverage([root / "lap" / "dataset.parquet"], root / "cov", figures=False)
    return root, sc, cov


@pytest.fixture(scope="module")
def rounds(base):
    root, sc, _ = base
    return generate(sc, 1, root / "rounds", fill_gaps=root / "cov" / "coverage.json", rounds=2)


def test_rounds_raise_coverage_and_report_every_round(base, rounds):
    root, _, cov0 = base
    hist = rounds["rounds"]
    assert [e["round"] for e in hist] == [0, 1, 2] and rounds["rounds_done"] == 2
    assert hist[0]["coverage_drivable_pct"] == cov0["driver_reach"]["coverage_drivable_pct"]
    # each round visits bins the data before it did not
    assert hist[1]["coverage_drivable_pct"] > hist[0]["coverage_drivable_pct"] + 5.0
    assert hist[2]["coverage_drivable_pct"] > hist[1]["coverage_drivable_pct"]
    assert hist[2]["coverage_2d_pct"] > hist[0]["coverage_2d_pct"]
    for e in hist[1:]:
        assert e["events_done"] >= 3
        assert e["events_done"] + e["events_failed"] + e["events_skipped"] == e["events_placed"] <= e["events_planned"]
        assert sum(k["done"] for k in e["by_kind"].values()) == e["events_done"]
        assert e["tracking_rmse_mps"] < 1.0
        assert e["added_lap_time_s"] is not None
        assert 0.0 < sum(k["lap_time_share_pct"] for k in e["by_kind"].values()) < 60.0
    out = root / "rounds"
    assert json.loads((out / "summary.json").read_text())["rounds"] == json.loads(json.dumps(hist))
    assert (out / "coverage_rounds.png").read_bytes()[:4] == b"\x89PNG"
    # the round's coverage is of the given data and every round so far
    c2 = json.loads((out / "round_2" / "coverage" / "coverage.json").read_text())
    assert len(c2["datasets"]) == 3 and c2["coverage_pct"] == hist[2]["coverage_pct"]
    lap2 = json.loads((out / "round_2" / "summary.json").read_text())
    assert lap2["gap_filling"]["from"] == "round 1"


def test_target_stops_the_rounds(base, tmp_path, rounds):
    root, sc, _ = base
    target = rounds["rounds"][1]["coverage_drivable_pct"] - 0.5  # reached after round 1
    s = generate(sc, 1, tmp_path / "t", fill_gaps=root / "cov" / "coverage.json", rounds=3, target_pct=target)
    assert s["rounds_done"] == 1 and s["target_reached"] is True
    assert not (tmp_path / "t" / "round_2").exists()


def test_plan_covers_every_kind_and_events_sit_where_limit_and_grade_allow(base):
    root, sc, _ = base
    doc = load_coverage_doc(root / "cov" / "coverage.json")
    car = load_vehicle_params("leaf_2011")
    plan = plan_manoeuvres(doc, car, seed=3)
    assert plan == plan_manoeuvres(doc, car, seed=3)
    assert ManoeuvrePlan.from_dict(plan.as_dict()) == plan  # the form scenario.toml stores
    kinds = {e.kind for e in plan.events}
    assert {"accelerate", "crawl"} <= kinds
    assert sum(e.target_bins for e in plan.events if e.kind == "accelerate") > 0
    for e in plan.events:
        if e.kind == "crawl":  # stop-and-go below 15 km/h
            assert max(p[0] for p in e.phases) < 15 / 3.6
        if e.kind == "accelerate":
            assert e.phases[-1][0] <= e.min_limit_mps  # never above the posted limit
    info = build_scenario(load_scenario(sc)).route_info()
    events = place_events(plan, info, seed=3)
    assert events and [e["at_m"] for e in events] == sorted(e["at_m"] for e in events)
    assert all(b["at_m"] - a["at_m"] > 700.0 for a, b in zip(events, events[1:]))
    starts, pos = [], 0.0
    for e in info["edges"]:
        starts.append((pos, pos + e["length_m"], e["speed_mps"]))
        pos += e["length_m"]
    d = np.asarray(info["profile_distance_m"])
    grade = 100.0 * np.diff(info["profile_elevation_m"]) / np.maximum(np.diff(d), 1e-6)
    for ev in events:
        limit = next(v for a, b, v in starts if a <= ev["at_m"] < b)
        assert ev["min_limit_mps"] - 0.1 <= limit <= ev["max_limit_mps"]
        g = float(np.interp(ev["at_m"], d[:-1], grade))
        assert ev["grade_min_pct"] - 0.5 <= g <= ev["grade_max_pct"] + 0.5


def test_scenario_new_bakes_the_plan_into_the_scenario(base, tmp_path):
    root, _, _ = base
    from evtorque.pipeline.scenario.procedural import SMALL_LOOP

    options = [f"--{k.replace('_', '-')}={v}" for k, v in SMALL_LOOP.items()]
    assert main(["scenario", "new", str(tmp_path / "f"), "--seed", "8", *options,
                 "--fill-gaps", str(root / "cov" / "coverage.json")]) == 0
    config = tomllib.loads((tmp_path / "f" / "scenario.toml").read_text())
    assert config["gap_filling"]["events"]
    summary = generate(tmp_path / "f", 1, tmp_path / "lap")
    assert summary["gap_filling"]["from"] == "scenario [gap_filling]"
    assert summary["gap_filling"]["events_done"] >= 1


def test_bad_coverage_file_and_round_options(base, tmp_path, capsys):
    root, sc, _ = base
    with pytest.raises(InputError, match="not found"):
        load_coverage_doc(tmp_path / "none.json")
    (tmp_path / "x.json").write_text("{")
    with pytest.raises(InputError, match="not valid JSON"):
        load_coverage_doc(tmp_path / "x.json")
    (tmp_path / "y.json").write_text(json.dumps({"gaps": []}))
    with pytest.raises(InputError, match="field 'bin_width' missing"):
        load_coverage_doc(tmp_path / "y.json")
    cov = root / "cov" / "coverage.json"
    with pytest.raises(InputError, match="coverage of vehicle 'leaf_2011'; expected one of 'compact_150kw'"):
        load_coverage_doc(cov, vehicle_name="compact_150kw")
    for argv, words in ((["--rounds", "0"], "rounds: got 0"), (["--rounds", "-2"], "rounds: got -2"),
                        (["--rounds", "2", "--target-pct", "0"], "target_pct: got 0.0"),
                        (["--rounds", "2", "--target-pct", "101"], "target_pct: got 101.0"),
                        (["--fill-gaps", str(cov), "--rounds", "1", "--vehicle", "compact_150kw"], "vehicle 'leaf_2011'")):
        out = tmp_path / f"o{len(words)}"
        fill = [] if "--fill-gaps" in argv else ["--fill-gaps", str(cov)]
        assert main(["generate", "--scenario", str(sc), "--seed", "1", "--out", str(out), *fill, *argv]) == 2
        err = error_lines(capsys.readouterr().err)
        assert len(err) == 1 and words in err[0], err
        assert not out.exists()
    assert main(["generate", "--scenario", str(sc), "--seed", "1", "--out", str(tmp_path / "n"),
                 "--rounds", "2"]) == 2
    assert "without fill_gaps" in capsys.readouterr().err


def test_a_rounds_folder_and_a_scenario_folder_get_their_reports(base, rounds, tmp_path):
    """`evtorque report` of a generate --rounds output: the coverage of every round, the last
    round's lap as an interactive time series; of a procedural scenario: its files."""
    import shutil

    from evtorque.pipeline.report.html import build_report
    from evtorque.pipeline.report.kinds import folder_kinds
    from tests.pipeline.report_checks import check_page, plot_ids

    root, sc, _ = base
    out = root / "rounds"
    assert folder_kinds(out)[0] == "rounds"
    page = check_page(build_report(out).parent)
    table = page.split("<h2>Coverage by round</h2>", 1)[1].split("</table>", 1)[0]
    assert table.count("<tr>") == 1 + len(rounds["rounds"]) and "Coverage by gap-filling round" in page
    assert "ts-round-2" in plot_ids(page)
    scenario = tmp_path / "scenario"
    shutil.copytree(sc, scenario, ignore=shutil.ignore_patterns("build", ".*"))
    assert folder_kinds(scenario) == ["new"]
    page = check_page(build_report(scenario).parent)
    assert "href='scenario.toml'" in page
