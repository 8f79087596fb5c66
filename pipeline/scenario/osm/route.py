"""The ego's lap on an imported network: snap waypoints to roads, stitch the closed route.

The lap has to lie in one strongly connected part of the network (every road of it reachable
from every other), and so does the background traffic: `plan_lap` finds these parts, snaps each
waypoint to the nearest passenger lane of the part that holds all of them, and joins shortest or
fastest paths (sumolib's Dijkstra) from waypoint to waypoint and back to the first. The other
parts are cut away by the caller. Where a waypoint lies about as near to both directions of a
road, the direction that makes the shorter lap is taken.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from evtorque.pipeline.errors import InputError

PASSENGER = "passenger"
SNAP_TIE_M = 12.0  # lanes this much farther than the nearest still compete (the other direction)
MAX_CANDIDATES = 3


@dataclass(frozen=True)
class Snap:
    """A waypoint snapped to a lane: edge id, position along the edge (m), distance to it (m)."""

    edge: str
    pos_m: float
    distance_m: float


@dataclass
class LapPlan:
    edges: list[str]  # closed: edges[0] == edges[-1]
    snaps: list[Snap]
    keep_edges: set[str]  # the strongly connected part the lap lies in
    cost: float  # m (shortest) or s (fastest)
    length_m: float
    components: int = 0
    dropped_edges: list[str] = field(default_factory=list)


def waypoint_label(k: int, lat: float, lon: float) -> str:
    return f"waypoint {k + 1} ({lat:.6f}, {lon:.6f})"


def strongly_connected(net) -> dict[str, int]:
    """Component index of every passenger edge (Tarjan's algorithm, iterative)."""
    edges = [e for e in net.getEdges() if e.allows(PASSENGER)]
    succ = {e.getID(): [o.getID() for o in e.getAllowedOutgoing(PASSENGER) if o.allows(PASSENGER)]
            for e in edges}
    index, low, comp = {}, {}, {}
    stack, on_stack = [], set()
    counter = 0
    n_comp = 0
    for root in sorted(succ):
        if root in index:
            continue
        work = [(root, 0)]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            v, i = work[-1]
            if i < len(succ[v]):
                work[-1] = (v, i + 1)
                w = succ[v][i]
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, 0))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp[w] = n_comp
                    if w == v:
                        break
                n_comp += 1
    return comp


class _LaneIndex:
    """All passenger lane segments of a network, for nearest-lane queries."""

    def __init__(self, net):
        a, b, owner, start, lanes = [], [], [], [], []
        for edge in net.getEdges():
            if not edge.allows(PASSENGER):
                continue
            for lane in edge.getLanes():
                if not lane.allows(PASSENGER):
                    continue
                shape = np.asarray(lane.getShape(), dtype=float)[:, :2]
                seg = np.hypot(*np.diff(shape, axis=0).T)
                cum = np.concatenate([[0.0], np.cumsum(seg)])
                scale = lane.getLength() / cum[-1] if cum[-1] > 0 else 1.0
                a.append(shape[:-1])
                b.append(shape[1:])
                owner.append(np.full(len(seg), len(lanes)))
                start.append(cum[:-1] * scale)
                lanes.append((edge.getID(), scale))
        self.a = np.concatenate(a)
        self.d = np.concatenate(b) - self.a
        self.owner = np.concatenate(owner)
        self.start = np.concatenate(start)
        self.lanes = lanes

    def near(self, x: float, y: float, radius_m: float) -> list[Snap]:
        """The nearest point of every edge with a lane within radius_m, nearest first."""
        p = np.array([x, y])
        len2 = np.maximum((self.d ** 2).sum(axis=1), 1e-12)
        t = np.clip(((p - self.a) * self.d).sum(axis=1) / len2, 0.0, 1.0)
        dist = np.hypot(*(self.a + t[:, None] * self.d - p).T)
        best: dict[str, Snap] = {}
        for k in np.flatnonzero(dist <= radius_m):
            edge, scale = self.lanes[self.owner[k]]
            pos = self.start[k] + t[k] * np.sqrt(len2[k]) * scale
            if edge not in best or dist[k] < best[edge].distance_m:
                best[edge] = Snap(edge, float(pos), float(dist[k]))
        return sorted(best.values(), key=lambda s: (s.distance_m, s.edge))


def _leg(net, a: Snap, b: Snap, fastest: bool):
    path, cost = net.getOptimalPath(net.getEdge(a.edge), net.getEdge(b.edge), fastest=fastest,
                                    vClass=PASSENGER, fromPos=a.pos_m, toPos=b.pos_m)
    return (None, np.inf) if path is None else ([e.getID() for e in path], float(cost))


def plan_lap(net, points_xy: list[tuple[float, float]], labels: list[str], *, fastest: bool = True,
             snap_max_m: float = 200.0) -> LapPlan:
    """Closed lap through the waypoints (network x/y in m, in order) and back to the first.

    labels name the waypoints in error messages. InputError when a waypoint has no passenger
    road within snap_max_m, or when no strongly connected part of the network holds them all.
    """
    comp = strongly_connected(net)
    index = _LaneIndex(net)
    near = []
    for (x, y), label in zip(points_xy, labels):
        snaps = index.near(x, y, snap_max_m)
        if not snaps:
            raise InputError(f"{label}: no drivable road within {snap_max_m:g} m (snap_max_m); expected a "
                             "point on or next to a road of the OSM file")
        near.append(snaps)
    sizes = np.bincount(list(comp.values()))
    covering = {c for c in {comp[s.edge] for s in near[0]}
                if all(any(comp[s.edge] == c for s in snaps) for snaps in near)}
    if not covering:
        counts = {}
        for snaps in near:
            for c in {comp[s.edge] for s in snaps}:
                counts[c] = counts.get(c, 0) + 1
        best = max(counts, key=lambda c: (counts[c], sizes[c], -c))
        inside = next(k for k, snaps in enumerate(near) if any(comp[s.edge] == best for s in snaps))
        outside = next(k for k, snaps in enumerate(near) if all(comp[s.edge] != best for s in snaps))
        raise InputError(f"{labels[outside]}: no drivable path between it and {labels[inside]} (its nearest "
                         f"road, edge {near[outside][0].edge!r}, is not connected both ways with that one); "
                         "expected waypoints on one connected road network")
    part = min(covering, key=lambda c: (sum(min(s.distance_m for s in snaps if comp[s.edge] == c)
                                              for snaps in near), -sizes[c]))
    candidates = []
    for snaps in near:
        mine = [s for s in snaps if comp[s.edge] == part]
        candidates.append([s for s in mine if s.distance_m <= mine[0].distance_m + SNAP_TIE_M][:MAX_CANDIDATES])
    edges, cost, snaps = _best_loop(net, candidates, fastest)
    if len(edges) < 2:  # every leg from a point to itself: no lap
        raise InputError(f"waypoints: all {len(labels)} lie at one place of the roads ({labels[0]}, edge "
                         f"{edges[0]!r}); expected at least two waypoints apart (the lap runs through them and back "
                         "to the first)")
    keep = {e for e, c in comp.items() if c == part}
    length = sum(net.getEdge(e).getLength() for e in edges[:-1])
    return LapPlan(edges=edges, snaps=snaps, keep_edges=keep, cost=cost, length_m=float(length),
                   components=len(sizes), dropped_edges=sorted(set(comp) - keep))


def _best_loop(net, candidates: list[list[Snap]], fastest: bool):
    """Cheapest closed lap choosing one candidate snap per waypoint (dynamic programming)."""
    legs: dict[tuple[int, int, int], tuple] = {}

    def leg(k: int, i: int, j: int):
        key = (k, i, j)
        if key not in legs:
            nxt = (k + 1) % len(candidates)
            legs[key] = _leg(net, candidates[k][i], candidates[nxt][j], fastest)
        return legs[key]

    best = (np.inf, None, None)
    n = len(candidates)
    for s in range(len(candidates[0])):
        cost = {s: (0.0, [s])}  # candidate index at waypoint k -> (cost so far, choices)
        for k in range(n - 1):
            nxt = {}
            for i, (c, choice) in cost.items():
                for j in range(len(candidates[k + 1])):
                    total = c + leg(k, i, j)[1]
                    if total < nxt.get(j, (np.inf,))[0]:
                        nxt[j] = (total, choice + [j])
            cost = nxt
        for i, (c, choice) in cost.items():
            total = c + leg(n - 1, i, s)[1]
            if total < best[0]:
                best = (total, choice, s)
    total, choice, _ = best
    edges = [candidates[0][choice[0]].edge]
    for k in range(n):
        path, _ = leg(k, choice[k], choice[(k + 1) % n])
        edges += path[1:] if path[0] == edges[-1] else path
    return edges, float(total), [candidates[k][c] for k, c in enumerate(choice)]
