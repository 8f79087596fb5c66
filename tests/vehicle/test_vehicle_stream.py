"""DriveStream: a trace driven piece by piece gives the very bits of one call on the whole trace."""

import numpy as np
import pytest

from evtorque.vehicle import DriveStream, RouteProfile, TraceError, simulate_drive


def _lap(n: int = 4000, seed: int = 1):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.1
    v = np.clip(18.0 + 12.0 * np.sin(t / 40.0 + seed) + np.cumsum(rng.normal(0.0, 0.05, n)), 0.0, 38.0)
    v[:40] = 0.0
    v[2000:2150] = 0.0  # a stop in the middle: hold, then a launch
    dist = 20.0 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * 0.1)])
    keep = np.concatenate([[True], np.diff(dist) > 1e-6])
    grade = 6.0 * np.sin(dist / 400.0)
    elev = 115.0 + np.cumsum(np.concatenate([[0.0], np.diff(dist)]) * grade / 100.0)
    return np.round(np.arange(n) * 0.1, 6), v, dist, keep, grade, elev


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_pieces_of_any_size_give_the_one_shot_bits(leaf, seed):
    t, v, dist, keep, grade, elev = _lap(seed=seed)
    whole = simulate_drive(t, v, RouteProfile(dist[keep], grade[keep], elev[keep]), vehicle=leaf)
    rng = np.random.default_rng(100 + seed)
    stream = DriveStream(0.1, vehicle=leaf)
    i, done = 0, []
    while i < t.size:
        piece = slice(i, min(i + int(rng.integers(1, 600)), t.size))
        k = keep[piece]
        done.append(stream.extend(v[piece], dist[piece][k], grade[piece][k], elev[piece][k]))
        i = piece.stop
    # it drove while the pieces came (not all at the end), never past what it was given
    assert 0 < done[len(done) // 2] < t.size and all(a <= b for a, b in zip(done, done[1:]))
    parts = stream.finish(t)
    for name, column in whole.items():
        assert np.array_equal(column, parts[name], equal_nan=True), name


def test_route_points_may_lag_the_target_samples(leaf):
    """The BEV waits at the end of the profile it has, then drives on when more arrives."""
    t, v, dist, keep, grade, elev = _lap(2500)
    whole = simulate_drive(t, v, RouteProfile(dist[keep], grade[keep], elev[keep]), vehicle=leaf)
    stream = DriveStream(0.1, vehicle=leaf)
    stream.extend(v, dist[keep][:50], grade[keep][:50], elev[keep][:50])
    stuck = stream.samples_done
    assert stuck < t.size - 100  # held back by the profile, not by the samples
    stream.extend([], dist[keep][50:], grade[keep][50:], elev[keep][50:])
    parts = stream.finish(t)
    assert np.array_equal(whole["torque_nm"], parts["torque_nm"])


def test_bad_pieces_name_what_is_wrong(leaf):
    stream = DriveStream(0.1, vehicle=leaf)
    stream.extend(np.zeros(20), [0.0, 1.0], [0.0, 0.0], [0.0, 0.0])
    with pytest.raises(TraceError, match=r"route.distance_m: not increasing at index 2"):
        stream.extend(np.zeros(5), [0.5], [0.0], [0.0])
    with pytest.raises(TraceError, match=r"v_target_mps: 1 values are NaN \(first at index 0, t_s=2\)"):
        stream.extend([np.nan])
    with pytest.raises(TraceError, match=r"v_target_mps: 1 values out of range"):
        stream.extend([-1.0])
    stream.finish()
    with pytest.raises(TraceError, match="finished"):
        stream.extend([1.0])
    with pytest.raises(TraceError, match="sample_time_s"):
        DriveStream(0.0, vehicle=leaf)
    with pytest.raises(TraceError, match="at least 2"):
        DriveStream(0.1, vehicle=leaf).finish()
