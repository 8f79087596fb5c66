"""Procedural closed-loop scenarios: a city grid, suburbs, rural hills and a motorway.

`write_loop_scenario(directory, params)` writes the plain-XML sources (nodes with z, edges with
z on every shape point, speed limits, signal nodes), the vehicle types and a `scenario.toml`
that records the parameters that made them. `sumo_scenarios/rwd_loop` is this generator's output
for one fixed seed and paper-like parameters (Alhanouti & Gauterin 2024: a lap that starts in a
city, goes through suburbs, takes the motorway to the car's top speed and comes back; 5600 s;
elevations from about 115 m to more than 400 m a.s.l.).

Plan view: the city grid sits at the south of a large ring; the ego snakes through the grid
(row by row, signals at the crossings), leaves at its north-east corner, drives the ring
counter-clockwise (suburban road, rural hills with a village, motorway with interchanges,
suburban road back) and re-enters the grid at its south-west corner, where it started.
"""

from __future__ import annotations

import dataclasses
import math
import random
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from evtorque.pipeline.errors import InputError
from evtorque.vehicle.constants import MPS_PER_KMH
from evtorque.pipeline.scenario.manoeuvres import ManoeuvrePlan
from evtorque.pipeline.scenario.model import EgoStyle
from evtorque.pipeline.scenario.surface import DRY_PLAN, SurfacePlan, surface_table
from evtorque.vehicle.tomlfile import toml_document


@dataclass(frozen=True)
class LoopParams:
    """Parameters of a procedurally generated closed loop (lengths in km/m, speeds in km/h)."""

    seed: int = 0
    lap_length_km: float = 104.0
    urban_share: float = 0.13  # of the lap length, the ego's path through the city grid
    highway_share: float = 0.45  # of the lap length, motorway between entry and exit ramps
    signals: int = 30  # signalised intersections on the ego's path through the city
    block_m: float = 250.0
    zone30_share: float = 0.25  # share of the city rows posted at 30 km/h
    elevation_start_m: float = 115.0
    elevation_max_m: float = 430.0
    max_grade_pct: float = 8.0  # design grade of the steepest climb
    highway_max_grade_pct: float = 4.0
    unrestricted_km: float = 12.0
    interchange_spacing_km: float = 7.0
    density_urban_veh_per_km_lane: float = 14.0
    density_suburban_veh_per_km_lane: float = 5.0
    density_highway_veh_per_km_lane: float = 10.0
    # posted limits of the rural stretches, one drawn per stretch (repeat a value to weight it)
    rural_limits_kmh: tuple[int, ...] = (100, 100, 80, 70)

    def __post_init__(self):
        object.__setattr__(self, "rural_limits_kmh", tuple(self.rural_limits_kmh))

    def validate(self, source: str = "generator parameters") -> None:
        checks = [
            ("lap_length_km", 10.0 <= self.lap_length_km <= 400.0, "10..400"),
            ("urban_share", 0.02 <= self.urban_share <= 0.6, "0.02..0.6"),
            ("highway_share", 0.05 <= self.highway_share <= 0.8, "0.05..0.8"),
            ("urban_share + highway_share", self.urban_share + self.highway_share <= 0.9,
             "at most 0.9 (room for suburban roads)"),
            ("signals", 1 <= self.signals <= 400, "1..400"),
            ("block_m", 80.0 <= self.block_m <= 600.0, "80..600"),
            ("zone30_share", 0.0 <= self.zone30_share <= 1.0, "0..1"),
            ("elevation_start_m", -500.0 <= self.elevation_start_m <= 9000.0, "-500..9000 (m a.s.l.)"),
            ("elevation_max_m", self.elevation_start_m <= self.elevation_max_m <= 9000.0,
             "elevation_start_m..9000 (Everest: 8,849 m)"),
            ("max_grade_pct", 0.5 <= self.max_grade_pct <= 15.0, "0.5..15"),
            ("highway_max_grade_pct", 0.2 <= self.highway_max_grade_pct <= 7.0, "0.2..7"),
            ("unrestricted_km", 0.0 <= self.unrestricted_km <= self.lap_length_km, "0..lap_length_km"),
            ("interchange_spacing_km", 2.0 <= self.interchange_spacing_km <= self.lap_length_km,
             "2..lap_length_km"),
        ]
        from evtorque.pipeline.limits import check_seed

        check_seed(self.seed, f"{source}: seed")
        checks.append(("rural_limits_kmh", len(self.rural_limits_kmh) > 0 and all(
            isinstance(v, int) and 30 <= v <= 130 for v in self.rural_limits_kmh),
            "a list of whole km/h in 30..130"))
        for key in ("urban", "suburban", "highway"):
            value = getattr(self, f"density_{key}_veh_per_km_lane")
            checks.append((f"density_{key}_veh_per_km_lane", 0.0 <= value <= 80.0, "0..80"))
        derived = {"urban_share + highway_share": f"{self.urban_share:g} + {self.highway_share:g} = "
                                                  f"{self.urban_share + self.highway_share:g}"}
        for name, ok, expected in checks:
            if not ok:
                value = derived[name] if name in derived else getattr(self, name)
                raise InputError(f"{source}: {name} = {value!s}; expected {expected}")


# Named parameter sets of `scenario new --profile`; options given beside a profile override it.
# "paper": LoopParams' defaults, the lap of Alhanouti & Gauterin (2024) (sumo_scenarios/rwd_loop):
#   motorway to the car's top speed through an unrestricted section.
# "rde": a lap that is a valid trip of the EU Real Driving Emissions test (Regulation (EU)
#   2017/1151, Annex IIIA points 6.3-6.9, as amended by (EU) 2018/1832): distance shares urban
#   29-44 / rural 23-43 / motorway 23-43 % by instantaneous speed, 90-120 min, no speed above
#   145 km/h (so no unrestricted section), positive elevation gain < 1,200 m / 100 km. Rural
#   stretches mostly 70-80 km/h (the rural bin is 60-90 km/h; a 100 km/h road is driven in the
#   motorway bin); a longer city share than the paper's lap. Calibrated with generator seed 11
#   (sumo_scenarios/rde_loop): lap seeds 0-3 give shares 34-36 / 29-33 / 33-35 %, 96-98 min.
PROFILES: dict[str, dict] = {
    "paper": {},
    "rde": dict(lap_length_km=88.0, urban_share=0.24, highway_share=0.28, signals=40,
                unrestricted_km=0.0, elevation_max_m=380.0, rural_limits_kmh=(100, 80, 80, 70)),
}
PROFILE_DESCRIPTIONS = {
    "paper": "procedural closed loop, seed {seed}: city grid, suburbs, rural hills, motorway",
    "rde": ("procedural closed loop shaped as an EU RDE trip, seed {seed}: city grid with "
            "signals, rural hills at 70-100 km/h, motorway at 120/130 km/h, about 95 min"),
}


def profile_params(profile: str, **overrides) -> LoopParams:
    """LoopParams of a named profile (see PROFILES), with some fields overridden."""
    if profile not in PROFILES:
        raise InputError(f"--profile {profile}: unknown profile; expected one of {', '.join(PROFILES)}")
    return LoopParams(**{**PROFILES[profile], **overrides})


# A quick 20 km loop with every ingredient (tests, demos): a whole lap takes about a second.
SMALL_LOOP = dict(lap_length_km=20.0, urban_share=0.2, highway_share=0.25, signals=8,
                  unrestricted_km=2.0, elevation_max_m=200.0, interchange_spacing_km=3.0)


# --------------------------------------------------------------------------------------------
# small geometry helpers
def _smooth_step(x: np.ndarray) -> np.ndarray:
    """Cosine blend 0 -> 1 on x in [0, 1]; peak slope pi/2."""
    x = np.clip(x, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(math.pi * x)


def _profile(u: np.ndarray, knots_u: list[float], knots_z: list[float]) -> np.ndarray:
    """Elevation over distance: cosine blends between (u, z) knots (u increasing)."""
    z = np.full_like(u, knots_z[0], dtype=float)
    for (u0, z0), (u1, z1) in zip(zip(knots_u, knots_z), zip(knots_u[1:], knots_z[1:])):
        inside = (u >= u0) & (u <= u1)
        z[inside] = z0 + (z1 - z0) * _smooth_step((u[inside] - u0) / max(u1 - u0, 1e-9))
    z[u > knots_u[-1]] = knots_z[-1]
    return z


def _max_blend_grade(du_m: float, dz_m: float) -> float:
    return abs(dz_m) * math.pi / (2.0 * du_m) * 100.0


@dataclass
class _Net:
    nodes: dict[str, tuple[float, float, float, str]] = field(default_factory=dict)
    edges: list[dict] = field(default_factory=list)
    ego_path: list[str] = field(default_factory=list)  # source edge ids the ego drives, in order
    signal_offsets: dict[str, list[str]] = field(default_factory=dict)

    def node(self, nid: str, x: float, y: float, z: float, kind: str = "priority") -> str:
        self.nodes[nid] = (x, y, z, kind)
        return nid

    def edge(self, eid, a, b, *, speed_kmh, lanes, road_class, shape=None, priority=None):
        self.edges.append(dict(id=eid, a=a, b=b, speed=speed_kmh * MPS_PER_KMH, lanes=lanes,
                               road_class=road_class, shape=shape, priority=priority))
        return eid

    def two_way(self, eid, a, b, **kw):
        shape = kw.pop("shape", None)
        self.edge(eid, a, b, shape=shape, **kw)
        self.edge(f"{eid}_r", b, a, shape=None if shape is None else shape[::-1], **kw)
        return eid


class _Ring:
    """The big ring: a smooth closed curve around the centre, parameterised by arc length."""

    def __init__(self, centre, radius_m, rng: random.Random, phi0, phi1):
        terms = [(k, rng.uniform(0.02, 0.07), rng.uniform(0, 2 * math.pi)) for k in (2, 3, 5)]
        phi = np.linspace(phi0, phi1, 20000)
        r = radius_m * (1.0 + sum(a * np.sin(k * phi + p) * np.sin(phi - phi0) ** 2
                                  * np.sin(phi1 - phi) ** 2 for k, a, p in terms))
        self.x = centre[0] + r * np.cos(phi)
        self.y = centre[1] + r * np.sin(phi)
        seg = np.hypot(np.diff(self.x), np.diff(self.y))
        self.u = np.concatenate([[0.0], np.cumsum(seg)])
        self.length_m = float(self.u[-1])

    def point(self, u, offset_m=0.0):
        """(x, y) at arc length u, shifted to the right of the travel direction by offset_m."""
        u = np.asarray(u, dtype=float)
        x = np.interp(u, self.u, self.x)
        y = np.interp(u, self.u, self.y)
        dx = np.interp(u + 1.0, self.u, self.x) - np.interp(u - 1.0, self.u, self.x)
        dy = np.interp(u + 1.0, self.u, self.y) - np.interp(u - 1.0, self.u, self.y)
        norm = np.hypot(dx, dy)
        return x + offset_m * dy / norm, y - offset_m * dx / norm


def _loop(net: _Net, tag: str, base: str, p1, p2, z: float, speed_kmh: float, road_class: str):
    """A one-way triangle base -> p1 -> p2 -> base: a side road that vehicles can leave again."""
    net.node(f"{tag}_1", float(p1[0]), float(p1[1]), z)
    net.node(f"{tag}_2", float(p2[0]), float(p2[1]), z)
    for eid, a, c in ((f"{tag}_out", base, f"{tag}_1"), (f"{tag}_far", f"{tag}_1", f"{tag}_2"),
                      (f"{tag}_back", f"{tag}_2", base)):
        net.edge(eid, a, c, speed_kmh=speed_kmh, lanes=1, road_class=road_class, priority=2)


# --------------------------------------------------------------------------------------------
def generate_loop(params: LoopParams) -> _Net:
    """Lay out the network sources in memory (no files)."""
    params.validate()
    rng = random.Random(params.seed)
    net = _Net()
    lap_m = params.lap_length_km * 1000.0
    b = params.block_m

    # ---- city grid: ny rows (odd, so the snake leaves at the north-east corner) ------------
    urban_m = params.urban_share * lap_m
    ny = 3 if urban_m < 12 * b else 5 if urban_m < 40 * b else 7
    nx = max(3, int(round((urban_m - (ny - 1) * b) / (ny * b))) + 1)
    grid_grade_x, grid_grade_y = rng.uniform(0.002, 0.006), rng.uniform(0.004, 0.01)

    def city_z(x, y):
        return params.elevation_start_m + grid_grade_x * x + grid_grade_y * y

    crossings = [(i, j) for j in range(ny) for i in range(nx) if 0 < i < nx - 1 or 0 < j < ny - 1]
    n_signals = min(params.signals, len(crossings))
    signalised = set(rng.sample(crossings, n_signals))
    for j in range(ny):
        for i in range(nx):
            x, y = i * b, j * b
            kind = "traffic_light" if (i, j) in signalised else "priority"
            net.node(f"g{i}_{j}", x, y, city_z(x, y), kind)
    zone30_rows = set(rng.sample(range(ny), int(round(params.zone30_share * ny))))
    for j in range(ny):  # rows: the ego's streets, 2 lanes at 50, 1 lane in 30 zones
        slow = j in zone30_rows
        for i in range(nx - 1):
            net.two_way(f"row{j}_{i}", f"g{i}_{j}", f"g{i + 1}_{j}", speed_kmh=30 if slow else 50,
                        lanes=1 if slow else 2, road_class="urban", priority=3)
    for i in range(nx):  # columns: side streets, 1 lane
        for j in range(ny - 1):
            net.two_way(f"col{i}_{j}", f"g{i}_{j}", f"g{i}_{j + 1}", speed_kmh=50 if i in (0, nx - 1)
                        else 30 if rng.random() < 0.4 else 50, lanes=1, road_class="urban",
                        priority=3 if i in (0, nx - 1) else 2)
    for j in range(ny):
        cols = range(nx - 1) if j % 2 == 0 else range(nx - 2, -1, -1)
        for i in cols:
            net.ego_path.append(f"row{j}_{i}" if j % 2 == 0 else f"row{j}_{i}_r")
        if j < ny - 1:
            net.ego_path.append(f"col{nx - 1 if j % 2 == 0 else 0}_{j}")
    urban_path_m = (ny * (nx - 1) + (ny - 1)) * b

    # ---- the ring ---------------------------------------------------------------------------
    ring_m = max(lap_m - urban_path_m - 4000.0, 8000.0)
    centre = ((nx - 1) * b / 2.0, (ny - 1) * b / 2.0)
    delta = 0.12
    radius = ring_m / (2 * math.pi - 2 * delta)
    ring_centre = (centre[0], centre[1] + (ny - 1) * b / 2.0 + 1500.0 + radius)
    ring = _Ring(ring_centre, radius, rng, -math.pi / 2 + delta, 1.5 * math.pi - delta)
    total_u = ring.length_m
    hw_len = params.highway_share * lap_m
    sub_in_len = min(6000.0, 0.25 * (total_u - hw_len))
    sub_out_len = min(3500.0, 0.15 * (total_u - hw_len))
    u_rural0 = sub_out_len
    u_hw0 = total_u - sub_in_len - hw_len
    u_hw1 = total_u - sub_in_len
    if u_hw0 - u_rural0 < 4000.0:
        raise InputError(f"generator parameters: highway_share = {params.highway_share:g} leaves "
                         f"{max(u_hw0 - u_rural0, 0.0) / 1000:.1f} km of rural road on a {params.lap_length_km:g} km lap; "
                         "expected at least 4 km (a smaller highway_share or a longer lap_length_km)")

    # ---- elevation over ring arc length ----------------------------------------------------
    gmax = params.max_grade_pct / 100.0
    ghw = params.highway_max_grade_pct / 100.0
    z_exit = city_z((nx - 1) * b, (ny - 1) * b)
    z_entry = city_z(0.0, 0.0)
    rural_len = u_hw0 - u_rural0
    z_top = params.elevation_max_m
    z_hw = params.elevation_start_m + 0.5 * (z_top - params.elevation_start_m) * rng.uniform(0.6, 1.0)
    z_sub = z_exit + min(40.0, 0.02 * sub_out_len)
    # rural: climb, dip, summit, descent to the motorway level; each transition as steep as a
    # drawn share of the design grade, spread over the section with gentler stretches between
    targets = [z_sub + 0.55 * (z_top - z_sub), z_sub + 0.45 * (z_top - z_sub), z_top + 5.0, z_hw]
    shares = [rng.uniform(0.7, 0.9), rng.uniform(0.5, 0.8), rng.uniform(0.93, 1.0), rng.uniform(0.9, 1.0)]
    z_prev, lengths = z_sub, []
    for z_t, share in zip(targets, shares):
        lengths.append(math.pi * abs(z_t - z_prev) / (2.0 * share * gmax) * 1.02)
        z_prev = z_t
    stretch = max(1.0, sum(lengths) / (0.8 * rural_len))
    lengths = [length * stretch for length in lengths]
    gaps = np.array([rng.uniform(0.5, 1.5) for _ in range(len(lengths) + 1)])
    gaps *= (rural_len - sum(lengths)) / gaps.sum()
    knots_u, knots_z = [0.0, sub_out_len], [z_exit, z_sub]
    u_cursor, z_prev = u_rural0, z_sub
    for gap, length, z_t in zip(gaps, lengths, targets):
        u_cursor += gap
        knots_u += [u_cursor, u_cursor + length]
        knots_z += [z_prev, z_t]
        u_cursor += length
        z_prev = z_t
    knots_u.append(u_hw0)
    knots_z.append(z_hw)
    # motorway: gentle undulation; suburban return: descent to the city entry
    n_hw = max(2, int(hw_len // 6000.0))
    for k in range(1, n_hw):
        knots_u.append(u_hw0 + k * hw_len / n_hw)
        knots_z.append(z_hw + rng.uniform(-1, 1) * min(40.0, 0.5 * ghw * hw_len / n_hw / math.pi))
    knots_u += [u_hw1, total_u]
    knots_z += [z_hw, z_entry]
    for (u0, z0), (u1, z1) in zip(zip(knots_u, knots_z), zip(knots_u[1:], knots_z[1:])):
        limit = ghw if u_hw0 <= u0 < u_hw1 else gmax
        if _max_blend_grade(u1 - u0, z1 - z0) > limit * 100.0 + 1e-9:
            raise InputError(
                f"generator parameters: a climb of {z1 - z0:.0f} m over {u1 - u0:.0f} m needs "
                f"{_max_blend_grade(u1 - u0, z1 - z0):.1f} % grade; expected max_grade_pct / "
                f"highway_max_grade_pct, a longer lap or a smaller elevation range")

    def ring_z(u):
        return _profile(np.atleast_1d(np.asarray(u, dtype=float)), knots_u, knots_z)

    def shape_along(u0, u1, offset=0.0, meander=0.0, wavelength=2500.0):
        n = max(2, int(abs(u1 - u0) // 50.0) + 1)
        uu = np.linspace(u0, u1, n)
        lateral = offset + meander * np.sin(2 * math.pi * (uu - u0) / wavelength) * np.sin(
            math.pi * (uu - u0) / (u1 - u0)) if meander else np.full_like(uu, offset)
        x, y = ring.point(uu, lateral)
        return list(zip(x, y, ring_z(uu)))

    def ramp_along(u0, u1, lat0, lat1):
        """A ramp's shape: lateral offset blended smoothly from lat0 to lat1 over u0..u1."""
        n = max(3, int(abs(u1 - u0) // 25.0) + 1)
        uu = np.linspace(u0, u1, n)
        lat = lat0 + (lat1 - lat0) * _smooth_step(np.linspace(0.0, 1.0, n))
        pts = [ring.point(u, la) for u, la in zip(uu, lat)]
        return [(float(x), float(y), float(z)) for (x, y), z in zip(pts, ring_z(uu))]

    def ring_node(nid, u, offset=0.0, kind="priority"):
        x, y = ring.point(u, offset)
        return net.node(nid, float(x), float(y), float(ring_z(u)[0]), kind)

    # connectors from the grid to the ring ends
    ex, ey = (nx - 1) * b, (ny - 1) * b
    net.node("city_exit", ex + 200.0, ey + 200.0, city_z(ex, ey) + 1.0)
    net.two_way("exit_link", f"g{nx - 1}_{ny - 1}", "city_exit", speed_kmh=50, lanes=1,
                road_class="urban", priority=3)
    net.ego_path.append("exit_link")
    ring_node("r0", 0.0)
    net.two_way("exit_road", "city_exit", "r0", speed_kmh=50, lanes=1, road_class="suburban",
                priority=4)
    net.ego_path.append("exit_road")

    # ---- suburban out + rural road (two-way, 1 lane each way) with a village ---------------
    segs = [(0.0, sub_out_len * 0.5, 50, "suburban"), (sub_out_len * 0.5, sub_out_len, 70, "suburban")]
    village_u = u_rural0 + rng.uniform(0.45, 0.55) * rural_len
    cuts = np.linspace(u_rural0, u_hw0 - 900.0, max(4, int(rural_len // 1800.0)) + 1)
    cuts = sorted([c for c in cuts if abs(c - village_u) > 900.0]
                  + [village_u - 700.0, village_u, village_u + 700.0])
    for u0, u1 in zip(cuts, cuts[1:]):
        if village_u - 701.0 < 0.5 * (u0 + u1) < village_u + 701.0:
            segs.append((u0, u1, 50, "urban"))
        elif abs(u1 - (village_u - 700.0)) < 1.0 or abs(u0 - (village_u + 700.0)) < 1.0:
            segs.append((u0, u1, 80, "suburban"))
        else:
            segs.append((u0, u1, rng.choice(params.rural_limits_kmh), "suburban"))
    segs.sort()
    segs = [s for s in segs if s[1] - s[0] > 50.0]
    prev = "r0"
    for k, (u0, u1, speed, cls) in enumerate(segs):
        kind = "traffic_light" if cls == "urban" and abs(u0 - village_u) < 1.0 else "priority"
        nid = ring_node(f"r{k + 1}", u1, kind=kind)
        net.two_way(f"rural{k}", prev, nid, speed_kmh=speed, lanes=1, road_class=cls, priority=4,
                    shape=shape_along(u0, u1, meander=0.0 if cls == "urban" else 60.0))
        net.ego_path.append(f"rural{k}")
        prev = nid
    # village side streets: one-way loops (no dead ends, where netconvert would drop U-turns)
    vnode = next(f"r{k + 1}" for k, s in enumerate(segs) if abs(s[1] - village_u) < 1.0)
    for side, tag in ((-1, "n"), (1, "s")):
        p1 = ring.point(village_u - 150.0, side * 450.0)
        p2 = ring.point(village_u + 150.0, side * 450.0)
        _loop(net, f"village_{tag}", vnode, p1, p2, float(ring_z(village_u)[0]), 50, "urban")
    rural_end = prev

    # ---- motorway ---------------------------------------------------------------------------
    off = 16.0  # carriageway offset from the ring centreline, m
    # interchange positions: entry (the ego's on-ramp), intermediate ones, exit (off-ramp)
    n_ic = max(0, int(hw_len // (params.interchange_spacing_km * 1000.0)) - 1)
    ic_u = [u_hw0 + (k + 1) * hw_len / (n_ic + 1) for k in range(n_ic)]
    # speed plan: 120 -> 130 -> unrestricted -> 130 -> 120
    unres = min(params.unrestricted_km * 1000.0, 0.6 * hw_len)
    u_un0 = u_hw0 + 0.5 * (hw_len - unres) + rng.uniform(-0.1, 0.1) * (hw_len - unres)
    u_un1 = u_un0 + unres

    def hw_speed(u):
        if u_un0 <= u < u_un1 - 1.0:
            return 200  # unrestricted section: no posted limit; 200 km/h caps nobody we model
        if u < u_hw0 + 0.15 * hw_len or u >= u_hw1 - 0.15 * hw_len:
            return 120
        return 130

    # ego carriageway A (right of travel), opposite carriageway B (left), nodes at breakpoints
    breaks = {u_hw0 - 500.0, u_hw0, u_hw1, u_hw1 + 500.0, u_un0, u_un1,
              u_hw0 + 0.15 * hw_len, u_hw1 - 0.15 * hw_len}
    for u in ic_u:
        breaks |= {u - 350.0, u + 350.0}
    breaks = sorted(breaks)
    # fill long stretches with intermediate nodes (shorter edges, more natural insertion points)
    fine = []
    for u0, u1 in zip(breaks, breaks[1:]):
        n = max(1, int((u1 - u0) // 2500.0))
        fine += list(np.linspace(u0, u1, n + 1)[:-1])
    breaks = fine + [breaks[-1]]
    a_nodes = [ring_node(f"a{k}", u, off) for k, u in enumerate(breaks)]
    b_nodes = [ring_node(f"b{k}", u, -off) for k, u in enumerate(breaks)]
    merge_u = {u_hw0: "entry"} | {u + 350.0: f"ic{k}" for k, u in enumerate(ic_u)}
    diverge_u = {u_hw1: "exit"} | {u - 350.0: f"ic{k}" for k, u in enumerate(ic_u)}
    on_path = False
    for k, (u0, u1) in enumerate(zip(breaks, breaks[1:])):
        speed = hw_speed(0.5 * (u0 + u1))
        net.edge(f"hwA{k}", a_nodes[k], a_nodes[k + 1], speed_kmh=speed, lanes=3 if speed == 200 else 2,
                 road_class="highway", priority=10, shape=shape_along(u0, u1, off))
        net.edge(f"hwB{k}", b_nodes[k + 1], b_nodes[k], speed_kmh=speed, lanes=2, road_class="highway",
                 priority=10, shape=shape_along(u1, u0, -off))
        if any(abs(u0 - m) < 1.0 for m in merge_u if merge_u[m] == "entry"):
            on_path = True
        if on_path:
            net.ego_path.append(f"hwA{k}")
        if any(abs(u1 - d) < 1.0 for d in diverge_u if diverge_u[d] == "exit"):
            on_path = False
    # motorway ends: towns that take B's end and feed A's start (and the reverse at the far end)
    for tag, u, a_end, b_end in (("start", u_hw0 - 500.0, a_nodes[0], b_nodes[0]),
                                 ("end", u_hw1 + 500.0, a_nodes[-1], b_nodes[-1])):
        sign = -1.0 if tag == "start" else 1.0
        z = float(ring_z(u)[0])
        p_b, p_a = ring.point(u + sign * 900.0, -500.0), ring.point(u + sign * 900.0, 500.0)
        net.node(f"town_{tag}_b", float(p_b[0]), float(p_b[1]), z)
        net.node(f"town_{tag}_a", float(p_a[0]), float(p_a[1]), z)
        b_town, a_town = f"town_{tag}_b", f"town_{tag}_a"
        chain = ([("out", b_end, b_town), ("loop", b_town, a_town), ("in", a_town, a_end)] if tag == "start"
                 else [("in", a_end, a_town), ("loop", a_town, b_town), ("out", b_town, b_end)])
        for role, a, c in chain:
            net.edge(f"town_{tag}_{role}", a, c, speed_kmh=50 if role == "loop" else 80, lanes=1,
                     road_class="urban" if role == "loop" else "suburban", priority=5)
    # entry: rural road -> local junction -> on-ramp -> merge at u_hw0
    node_at = {round(u, 3): n for u, n in zip(breaks, a_nodes)}
    node_b_at = {round(u, 3): n for u, n in zip(breaks, b_nodes)}
    lx, ly = ring.point(u_hw0 - 600.0, 0.0)
    # the rural road ends 900 m before u_hw0; a short link to the local junction
    net.node("ic_entry", float(lx), float(ly), float(ring_z(u_hw0 - 600.0)[0]))
    net.edge("to_entry", rural_end, "ic_entry", speed_kmh=70, lanes=1, road_class="suburban",
             priority=4, shape=shape_along(u_hw0 - 900.0, u_hw0 - 600.0, 0.0))
    net.edge("from_entry", "ic_entry", rural_end, speed_kmh=70, lanes=1, road_class="suburban",
             priority=4, shape=shape_along(u_hw0 - 600.0, u_hw0 - 900.0, 0.0))
    net.edge("ramp_on_entry", "ic_entry", node_at[round(u_hw0, 3)], speed_kmh=80, lanes=1,
             road_class="highway", priority=6, shape=ramp_along(u_hw0 - 600.0, u_hw0, 0.0, off))
    net.edge("ramp_off_b_entry", node_b_at[round(u_hw0, 3)], "ic_entry", speed_kmh=80, lanes=1,
             road_class="highway", priority=6, shape=ramp_along(u_hw0, u_hw0 - 600.0, -off, 0.0))
    hw_start = net.ego_path.index(next(e for e in net.ego_path if e.startswith("hwA")))
    net.ego_path[hw_start:hw_start] = ["to_entry", "ramp_on_entry"]
    # intermediate interchanges: off-ramp to a local junction, on-ramp back, stub to a village
    for k, u in enumerate(ic_u):
        lx, ly = ring.point(u, 320.0)
        z = float(ring_z(u)[0])
        net.node(f"ic{k}", float(lx), float(ly), z)
        net.edge(f"ramp_off{k}", node_at[round(u - 350.0, 3)], f"ic{k}", speed_kmh=80, lanes=1,
                 road_class="highway", priority=6, shape=ramp_along(u - 350.0, u, off, 320.0))
        net.edge(f"ramp_on{k}", f"ic{k}", node_at[round(u + 350.0, 3)], speed_kmh=80, lanes=1,
                 road_class="highway", priority=6, shape=ramp_along(u, u + 350.0, 320.0, off))
        _loop(net, f"icroad{k}", f"ic{k}", ring.point(u - 400.0, 1800.0), ring.point(u + 400.0, 1800.0),
              z + rng.uniform(-20.0, 20.0), 70, "suburban")
    # exit: off-ramp at u_hw1 to the suburban road home
    lx, ly = ring.point(u_hw1 + 600.0, 0.0)
    net.node("ic_exit", float(lx), float(ly), float(ring_z(u_hw1 + 600.0)[0]))
    net.edge("ramp_off_exit", node_at[round(u_hw1, 3)], "ic_exit", speed_kmh=80, lanes=1,
             road_class="highway", priority=6, shape=ramp_along(u_hw1, u_hw1 + 600.0, off, 0.0))
    net.ego_path.append("ramp_off_exit")
    net.edge("ramp_on_b_exit", "ic_exit", node_b_at[round(u_hw1, 3)], speed_kmh=80, lanes=1,
             road_class="highway", priority=6, shape=ramp_along(u_hw1 + 600.0, u_hw1, 0.0, -off))

    # ---- suburban road home: 70 then 50 km/h into the grid's south-west corner --------------
    u_home0 = u_hw1 + 600.0
    cuts = np.linspace(u_home0, total_u, max(3, int((total_u - u_home0) // 1500.0)) + 1)
    prev = "ic_exit"
    for k, (u0, u1) in enumerate(zip(cuts, cuts[1:])):
        speed = 70 if k < len(cuts) - 2 else 50
        nid = ring_node(f"h{k + 1}", u1) if k < len(cuts) - 2 else ring_node("ring_end", u1)
        net.two_way(f"home{k}", prev, nid, speed_kmh=speed, lanes=1, road_class="suburban",
                    priority=4, shape=shape_along(u0, u1, meander=40.0 if speed == 70 else 0.0))
        net.ego_path.append(f"home{k}")
        prev = nid
    net.node("city_entry", -200.0, -200.0, city_z(0.0, 0.0) - 1.0)
    net.two_way("entry_road", "ring_end", "city_entry", speed_kmh=50, lanes=1,
                road_class="suburban", priority=4)
    net.two_way("entry_link", "city_entry", "g0_0", speed_kmh=50, lanes=1, road_class="urban",
                priority=3)
    net.ego_path += ["entry_road", "entry_link", net.ego_path[0]]
    # signal offsets: netconvert gives every program offset 0; shift a seeded share by a quarter
    # or half cycle so the ego meets neither a perfect green wave nor a perfect red one
    signals = sorted(n for n, v in net.nodes.items() if v[3] == "traffic_light")
    shifts = [rng.choice(("none", "quarter", "half")) for _ in signals]
    net.signal_offsets = {"quarter_offset": [n for n, s in zip(signals, shifts) if s == "quarter"],
                          "half_offset": [n for n, s in zip(signals, shifts) if s == "half"]}
    return net


# --------------------------------------------------------------------------------------------
def _fmt_shape(shape) -> str:
    return " ".join(f"{x:.2f},{y:.2f},{z:.2f}" for x, y, z in shape)


def write_sources(net: _Net, directory: Path) -> None:
    """Write nodes.nod.xml and edges.edg.xml (plain XML, z on nodes and every shape point)."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<nodes>"]
    for nid, (x, y, z, kind) in net.nodes.items():
        lines.append(f'    <node id="{nid}" x="{x:.2f}" y="{y:.2f}" z="{z:.2f}" type="{kind}"/>')
    lines.append("</nodes>")
    (directory / "nodes.nod.xml").write_text("\n".join(lines) + "\n")
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<edges>"]
    for e in net.edges:
        x0, y0, z0, _ = net.nodes[e["a"]]
        x1, y1, z1, _ = net.nodes[e["b"]]
        shape = e["shape"] or [(x0, y0, z0), (x1, y1, z1)]
        attrs = (f'id="{e["id"]}" from="{e["a"]}" to="{e["b"]}" numLanes="{e["lanes"]}" '
                 f'speed="{e["speed"]:.3f}" priority="{e["priority"] or 1}" shape="{_fmt_shape(shape)}"')
        lines.append(f"    <edge {attrs}>")
        lines.append(f'        <param key="road_class" value="{e["road_class"]}"/>')
        lines.append("    </edge>")
    lines.append("</edges>")
    (directory / "edges.edg.xml").write_text("\n".join(lines) + "\n")


def ego_table(style: EgoStyle, vtype: str = "ego") -> dict:
    """The [ego] table (every field, so a scenario says how its ego drives)."""
    return {"vtype": vtype, **{k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(style).items()}}


def scenario_toml_text(name: str, description: str, params: LoopParams, net: _Net,
                       gap_plan: ManoeuvrePlan | None = None, surface: SurfacePlan = DRY_PLAN) -> str:
    """The scenario.toml of a generated loop: what made it, traffic, ego and run settings."""
    surface_doc, surface_comments, surface_notes = surface_table(surface)
    doc = {
        "name": name,
        "description": description,
        "generator": dataclasses.asdict(params),
        "network": {"nodes": "nodes.nod.xml", "edges": "edges.edg.xml", "vtypes": "vtypes.add.xml"},
        "route": {"via": list(net.ego_path), "depart_pos_m": 20.0},
        "signals": {"cycle_time_s": 80, "quarter_offset": list(net.signal_offsets.get("quarter_offset", [])),
                    "half_offset": list(net.signal_offsets.get("half_offset", []))},
        "traffic": {"density_urban_veh_per_km_lane": params.density_urban_veh_per_km_lane,
                    "density_suburban_veh_per_km_lane": params.density_suburban_veh_per_km_lane,
                    "density_highway_veh_per_km_lane": params.density_highway_veh_per_km_lane,
                    "window_ahead_m": 1500.0, "window_behind_m": 300.0, "insert_min_ahead_m": 250.0,
                    "trip_length_m": 2500.0},
        "ego": ego_table(EgoStyle()),
        "surface": surface_doc,
        "run": {"step_length_s": 0.1, "max_duration_s": 9000.0},
    }
    comments = {
        "": ["Written by `evtorque scenario new`: the XML sources beside it were generated from",
             "[generator] (the same values make them again). Edit [traffic], [ego] and [run] freely."],
        "route": ["the ego's source edges in driving order; the closed route is stitched from shortest",
                  "paths between them on the built network (ramps may be split by netconvert)"],
        "signals": ["static programs (netconvert's defaults) on an 80 s cycle; these signals are shifted"],
        "traffic": ["background traffic is kept around the ego: vehicles per km and lane by road class,",
                    "inserted ahead of the ego within window_ahead_m and left to drive on (or removed once",
                    "they are more than window_behind_m behind it)"],
        "ego": ["how the ego drives: desired speed around the limit (per driver and per road),",
                "acceleration episodes capped by a specific power v*a, rare kick-downs (and every",
                "on-ramp merge) at full pedal; see pipeline.scenario.model.EgoStyle for the sources"],
        **surface_comments,
    }
    if gap_plan:
        doc["gap_filling"] = {**({"sporty_share": gap_plan.sporty_share} if gap_plan.sporty_share is not None else {}),
                              "gaps_used": gap_plan.gaps_used, "events": [e.as_dict() for e in gap_plan.events]}
        comments["gap_filling"] = ["manoeuvres that close coverage gaps (from `scenario new --fill-gaps coverage.json`)"]
    return toml_document(doc, comments=comments, notes=surface_notes)


VTYPES_XML = """<?xml version="1.0" encoding="UTF-8"?>
<!-- Vehicle types. The ego: EIDM (the SUMO maintainers' recommendation for realistic
     acceleration profiles; Salles et al. 2020, "Extending the Intelligent Driver Model in SUMO")
     with a human's imperfection: estimation errors of the own speed (sigmaerror), the gap
     (sigmagap) and the leader's speed (sigmaleader) as Wiener processes that persist 3 s
     (driving, tPersDrive) and 10 s (estimation, tPersEstimate), reaction time 0.5 s (treaction;
     EIDM models it inside the model, so the action step stays the simulation step). Calibrated
     on rwd_loop to the RDE dynamics windows: with these errors and the [ego] defaults the
     steady share (|a| < 0.05 m/s2 at 1 Hz) is 18-23 % on seeds 0-3, from 76 % without errors.
     Its desired speed and acceleration are set by the run from [ego] of scenario.toml. Background: Krauss family with driver imperfection;
     KraussPS trucks and buses feel the slope (accel 1.2, sigma 0.2 so they do not crawl on 8 %
     climbs). -->
<additional>
    <vType id="ego" vClass="passenger" carFollowModel="EIDM" length="4.45" width="1.77"
           accel="2.0" decel="3.5" emergencyDecel="9.0" maxSpeed="41.7" speedFactor="1.0"
           speedDev="0" tau="1.1" minGap="2.0" sigma="0" sigmaerror="0.2" sigmagap="0.1"
           sigmaleader="0.02" tPersDrive="3" tPersEstimate="10" treaction="0.5"
           lcAssertive="1.3" lcSpeedGain="2.0"
           lcKeepRight="0.5" color="1,0,0"/>
    <vTypeDistribution id="background">
        <vType id="car" vClass="passenger" carFollowModel="Krauss" accel="2.6" decel="4.5"
               sigma="0.5" tau="1.0" length="4.5" maxSpeed="50" speedFactor="normc(1.0,0.1,0.7,1.3)"
               probability="0.55"/>
        <vType id="car_brisk" vClass="passenger" carFollowModel="Krauss" accel="3.2" decel="5.0"
               sigma="0.3" tau="0.8" length="4.3" maxSpeed="58" speedFactor="normc(1.1,0.08,0.9,1.3)"
               lcSpeedGain="2.0" probability="0.15"/>
        <vType id="car_calm" vClass="passenger" carFollowModel="Krauss" accel="1.8" decel="4.0"
               sigma="0.6" tau="1.4" length="4.7" maxSpeed="45" speedFactor="normc(0.92,0.06,0.75,1.1)"
               probability="0.12"/>
        <vType id="van" vClass="delivery" carFollowModel="Krauss" accel="2.0" decel="4.0" sigma="0.5"
               tau="1.2" length="6.0" maxSpeed="44" speedFactor="normc(0.95,0.07,0.8,1.1)"
               probability="0.08"/>
        <vType id="truck" vClass="truck" carFollowModel="KraussPS" accel="1.2" decel="3.5" sigma="0.2"
               tau="1.5" length="16.5" maxSpeed="25" speedFactor="normc(1.0,0.03,0.9,1.05)"
               probability="0.07"/>
        <vType id="bus" vClass="bus" carFollowModel="KraussPS" accel="1.2" decel="3.5" sigma="0.2"
               tau="1.5" length="12.0" maxSpeed="27" speedFactor="normc(0.95,0.03,0.85,1.0)"
               probability="0.03"/>
    </vTypeDistribution>
</additional>
"""


def write_loop_scenario(directory: Path, params: LoopParams, *, name: str | None = None,
                        description: str | None = None, overwrite: bool = False,
                        gap_plan: ManoeuvrePlan | None = None, inputs=(), surface: SurfacePlan = DRY_PLAN) -> Path:
    """Write a complete scenario folder (sources, vehicle types, scenario.toml) for `params`.

    surface: its [surface] (`pipeline.scenario.surface.surface_option` of `--surface`); the
    stretches of a surface file are checked against the route when the scenario is built.

    The folder is new, empty or an earlier `scenario new` output (replaced as a whole); any other
    folder only with `overwrite` (`pipeline.outputs.check_output_dir`); `inputs`: files it was made
    from (a coverage.json), which it may not hold.
    """
    from evtorque.pipeline.outputs import check_output_dir, staged_output

    directory = Path(directory)
    check_output_dir(directory, "new", overwrite=overwrite, inputs=inputs)
    net = generate_loop(params)
    name = name or directory.resolve().name
    description = description or PROFILE_DESCRIPTIONS["paper"].format(seed=params.seed)
    with staged_output(directory, "new", overwrite=overwrite, inputs=inputs) as tmp:
        write_sources(net, tmp)
        (tmp / "vtypes.add.xml").write_text(VTYPES_XML)
        (tmp / "scenario.toml").write_text(scenario_toml_text(name, description, params, net, gap_plan, surface))
        from evtorque.pipeline.scenario.model import build_scenario, load_scenario

        try:
            scenario = load_scenario(tmp)  # it reads back before it is the user's (nothing is left if not)
            if surface.stretches:  # they name route edges and km of the lap: checked on the built lap first
                build_scenario(scenario)
        except InputError as exc:  # name the folder the user asked for, not the staging folder
            raise InputError(str(exc).replace(str(Path(tmp).resolve()), str(directory))
                             .replace(str(tmp), str(directory))) from None
    return directory
