"""The RDE-shaped built-in lap (rde_loop, seed 0) end to end: a valid EU RDE trip, driven as people do."""

import pytest

from evtorque.pipeline.jobs.generate import generate
from evtorque.vehicle.constants import KMH_PER_MPS


@pytest.fixture(scope="module")
def summary(tmp_path_factory):
    return generate("rde_loop", 0, tmp_path_factory.mktemp("rde") / "lap")


def test_rde_loop_is_a_valid_rde_trip(summary):
    """Every trip figure of Regulation (EU) 2017/1151 Annex IIIA (as amended by 2018/1832) in
    its window: distance shares, urban mean speed and stops, > 100 km/h for 5 min, <= 145 km/h,
    90-120 min, elevation."""
    trip = summary["realism"]["trip"]
    failed = {k: v for k, v in trip.items() if isinstance(v, dict) and "valid" in v and not v["valid"]}
    assert not failed
    assert trip["valid"]
    for name in ("urban", "rural", "motorway"):
        # not just inside the windows: the shares sit in them with a margin for other seeds
        share = trip[f"{name}_distance_share_pct"]["value"]
        assert 25.0 <= share <= 40.0, (name, share)
    assert trip["speed_max_kmh"]["value"] <= 145.0


def test_rde_loop_dynamics_are_valid_in_every_bin(summary):
    realism = summary["realism"]
    for name in ("urban", "rural", "motorway"):
        assert realism["dynamics"][name]["valid"], (name, realism["dynamics"][name])
    assert realism["human"]["steady_share_pct"] < 25.0
    assert summary["teleports"] == 0 and summary["collisions"] == 0
    assert summary["tracking_rmse_mps"] < 0.5
    assert summary["vx_max_mps"] * KMH_PER_MPS <= 145.0
    from tests.pipeline.test_default_lap import _passes_with_margin

    _passes_with_margin(summary["physics"])
