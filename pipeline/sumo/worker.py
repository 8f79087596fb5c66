"""The SUMO worker process: one lap in libsumo, the ego's trace sent back in chunks.

`python -m pipeline.sumo.worker` is started by `pipeline.sumo.run.run_trace` for every run
(libsumo runs one simulation per process and is not thread-safe; a SUMO crash then cannot take
the caller down). It reads a pickled `RunRequest` on stdin and writes length-prefixed pickled
messages on the file descriptor named by EVTORQUE_WORKER_FD: ("rows", chunk) every
`chunk_every_s` of simulated time, ("progress", (t_s, distance_m)), then ("done", (chunk,
stats)) or ("error", (class name, message)). A chunk holds the trace columns of the steps since
the last one as `array.array` (plain bytes, no numpy here).

The worker stays lean so that a lap costs little more than SUMO itself: it imports the standard
library and libsumo's compiled module only (no numpy, no pyarrow; libsumo's package
`__init__` would pull in traci, sumolib and numpy, 0.2 s of a 3-4 s lap).

Background traffic is kept around the ego (a "traffic bubble"): every 2 s, vehicles are inserted
on the ego's route between `insert_min_ahead_m` and `window_ahead_m` ahead of it (or on side
roads that feed into it) until the window holds the scenario's density in vehicles per km and
lane for its road class; each one drives a trip of about `trip_length_m` along the route and
leaves by a side road, and those more than `window_behind_m` behind the ego are removed. SUMO's
cost grows with the vehicles it moves, so traffic far from the ego would be pure cost. With
`record_replay` the worker also records what plain SUMO needs to replay the lap (`_ReplayLog`;
`pipeline.sumo.replay` writes the files).

On a lap with a road surface (`RunRequest.surface`, `pipeline.scenario.surface`) the worker also
reads the ego's lane position every step (the friction at its place along the route, trace column
``road_friction``), adapts the ego's acceleration cap and comfortable deceleration to the road it
is on, and inserts background vehicles of the types adapted to the surface where they enter; the
lane speeds of the slippery stretches come with the additional file SUMO loads. A dry lap does
none of it (the same run as before surfaces existed).
"""

from __future__ import annotations

import array
import bisect
import contextlib
import importlib.util
import io
import itertools
import math
import os
import pickle
import random
import struct
import sys
import time
import traceback
import types
from dataclasses import dataclass

from evtorque.pipeline.errors import InputError, SimulationError

RED_STATES = set("rRyYu")
KICK_DOWN_LIMIT_MAX_MPS = 100.0 / 3.6 + 0.5  # limits up to 100 km/h: roads where people kick down
# gap-filling manoeuvres (pipeline.scenario.manoeuvres): the acceleration cap while one runs (its
# own rates decide), and when one counts as failed: the ego further than BLOCKED_MPS below the
# commanded speed for BLOCKED_S; one not fired within TRIGGER_WINDOW_M of its point is skipped
MANOEUVRE_ACCEL_MPS2 = 6.0
# SUMO's EIDM updates its estimation and driving errors and its reaction only above 3 m/s
# (EST_REAC_THRESHOLD in MSCFModel_EIDM.cpp): an ego that drops below it with an error state that
# holds its acceleration at zero creeps on at that speed for minutes (measured on rde_loop with
# 1.25-1.5 times the ego's sigmaerror: 1.89 m/s on a free urban road for 250 s, 1,263 s in another
# stretch, the lap 33 % longer). The run takes such an ego past the threshold as a driver would
# (`_Crawl`): moving below it, free (no leader within CRAWL_FREE_GAP_M, no red or yellow signal
# within that distance), its acceleration within CRAWL_ACCEL_MPS2 of zero for CRAWL_S; let go
# CRAWL_RELEASE_S after it is past the threshold.
EIDM_ESTIMATE_MIN_MPS = 3.0
CRAWL_MIN_MPS = 0.3
CRAWL_ACCEL_MPS2 = 0.02
CRAWL_S = 5.0
CRAWL_FREE_GAP_M = 30.0
CRAWL_RELEASE_S = 2.0
CRAWL_ASK_OVER_MPS = 0.2  # the speed asked for: just over the threshold
BLOCKED_MPS = 2.0
BLOCKED_S = 4.0
TRIGGER_WINDOW_M = 1500.0


@dataclass(frozen=True)
class RunRequest:
    """Everything the worker needs (plain data, picklable)."""

    net_path: str
    vtypes_path: str
    route_info: dict
    traffic: dict
    seed: int
    step_length_s: float = 0.1
    max_duration_s: float = 9000.0
    duration_s: float | None = None  # stop early (short runs); None: drive the whole lap
    depart_pos_m: float = 20.0
    ego_vtype: str = "ego"
    ego_max_speed_mps: float | None = None
    ego_accel_mps2: float | None = None  # fixed maximum acceleration (overrides ego_style)
    ego_style: dict | None = None  # the fields of pipeline.scenario.model.EgoStyle
    events: tuple = ()  # gap-filling manoeuvres (pipeline.coverage.gapfill.place_events), by at_m
    record_replay: bool = False  # what plain SUMO needs to replay the lap (stats["replay"])
    surface: dict | None = None  # the lap's road surface (pipeline.scenario.surface.worker_surface); None: dry
    additional_paths: tuple = ()  # more SUMO additional files (the surface's vehicle types and lane speeds)
    progress_every_s: float = 50.0
    chunk_every_s: float = 30.0  # trace rows are sent this often (simulated time)


def sumo_command_args(req: RunRequest) -> list[str]:
    """SUMO options of a run (shared by libsumo and the bare `sumo` benchmark floor)."""
    return [
        "-n", req.net_path, "-a", ",".join([req.vtypes_path, *req.additional_paths]),
        "--step-length", repr(req.step_length_s),
        "--seed", str(int(req.seed)),
        "--time-to-teleport", "-1",
        "--collision.action", "warn",
        "--collision.check-junctions", "true",
        "--no-step-log", "true",
        "--no-warnings", "true",
        "--duration-log.disable", "true",
        "--begin", "0",
    ]


def load_libsumo():
    """libsumo's API module without running libsumo's package `__init__`.

    The `__init__` sets SUMO_HOME (the caller's environment has it), checks the pyarrow version,
    imports traci (which imports sumolib and numpy) and adds Python helpers to the domains; the
    SWIG module `libsumo.libsumo` needs none of that but the getLeader flag set below. Only for
    the worker process (it puts a bare `libsumo` package into sys.modules). Falls back to a plain
    import if the package is laid out otherwise.
    """
    try:
        spec = importlib.util.find_spec("libsumo")
        locations = list(spec.submodule_search_locations or [])
        if "SUMO_HOME" not in os.environ or not locations:
            raise ImportError("plain import")
        package = types.ModuleType("libsumo")
        package.__path__, package.__spec__ = locations, spec
        sys.modules["libsumo"] = package
        from libsumo import libsumo as sim

        sim.vehicle._legacyGetLeader = True  # as the package sets it: getLeader gives None for no leader
        return sim
    except (ImportError, AttributeError, OSError, TypeError):
        sys.modules.pop("libsumo", None)
        with contextlib.redirect_stdout(io.StringIO()):  # libsumo's arrow-version notice
            import libsumo as sim
        return sim


class _Channel:
    def __init__(self, fd: int):
        self.out = os.fdopen(fd, "wb")

    def put(self, message) -> None:
        data = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
        self.out.write(struct.pack("<Q", len(data)) + data)
        self.out.flush()


class _StartError(Exception):
    """SUMO refused to start: the network or vehicle types it was given are bad (input)."""


def main() -> None:
    channel = _Channel(int(os.environ["EVTORQUE_WORKER_FD"]))
    try:
        req = pickle.loads(sys.stdin.buffer.read())
        channel.put(("done", _simulate(load_libsumo(), req, channel)))
    except _StartError as exc:
        channel.put(("error", ("StartError", str(exc))))
    except (InputError, SimulationError) as exc:
        channel.put(("error", (type(exc).__name__, str(exc))))
    except Exception as exc:  # report, never hang the parent
        last = traceback.format_exc().strip().splitlines()[-1]
        channel.put(("error", ("SimulationError", f"SUMO worker failed: {last or exc}")))
    finally:
        channel.out.close()
    os._exit(0)  # libsumo is closed and everything sent: skip the interpreter's teardown


class _Bubble:
    """Background traffic kept around the ego along its route."""

    def __init__(self, sim, route_info: dict, traffic: dict, rng: random.Random):
        self.sim = sim
        self.rng = rng
        self.t = traffic
        self.edges = route_info["edges"]
        lengths = [float(e["length_m"]) for e in self.edges]
        # vehicles the route should hold from its start to each edge boundary (for windows)
        want = [length / 1000.0 * e["lanes"] * traffic[f"density_{e['road_class']}_veh_per_km_lane"]
                for length, e in zip(lengths, self.edges)]
        self.start_list = list(itertools.accumulate(lengths, initial=0.0))
        self.cum_target = list(itertools.accumulate(want, initial=0.0))
        self.edge_ids = [e["id"] for e in self.edges]
        self.last = len(self.edges) - 1
        self.active: dict[str, int] = {}  # vehicle id -> ego-route index of its first route edge
        self.pending: dict[str, float] = {}  # id -> time added, until SUMO has inserted it
        self.routes: set[str] = set()
        self.route_edges: dict[str, str] = {}
        self.serial = 0
        self.inserted = 0
        self.removed_behind = 0
        self.log: _ReplayLog | None = None
        self.surface: _Surface | None = None

    def index_at(self, pos_m: float) -> int:
        return min(max(bisect.bisect_right(self.start_list, pos_m) - 1, 0), self.last)

    def _cum_at(self, x: float) -> float:
        """np.interp(x, start_m, cum_target) on Python floats (the same operations, the same bits)."""
        xp, fp = self.start_list, self.cum_target
        if x <= xp[0]:
            return fp[0]
        if x >= xp[-1]:
            return fp[-1]
        j = bisect.bisect_right(xp, x) - 1
        if x == xp[j]:
            return fp[j]
        return (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]) * (x - xp[j]) + fp[j]

    def target_count(self, a_m: float, b_m: float) -> float:
        """Vehicles the window [a, b] along the route should hold."""
        return self._cum_at(b_m) - self._cum_at(a_m)

    def _route_for(self, k0: int, entry: str | None) -> str:
        trip = self.t["trip_length_m"] * self.rng.uniform(0.5, 1.5)
        k1 = max(self.index_at(self.start_list[k0] + trip), k0)
        exits = self.edges[k1]["exits"]
        exit_edge = self.rng.choice(exits) if exits and k1 < self.last else None
        rid = f"bg_{entry or ''}_{k0}_{k1}_{exit_edge or ''}"
        if rid not in self.routes:
            edges = ([entry] if entry else []) + self.edge_ids[k0:k1 + 1]
            if exit_edge:
                edges.append(exit_edge)
            self.sim.route.add(rid, edges)
            self.routes.add(rid)
            self.route_edges[rid] = " ".join(edges)
        return rid

    def insert(self, now_s: float, pos_m: float, use_entry: bool) -> None:
        k = self.index_at(pos_m)
        entries = self.edges[k]["entries"]
        vid = f"bg{self.serial}"
        self.serial += 1
        if use_entry and entries and k > 0:
            entry = self.rng.choice(entries)
            rid = self._route_for(k, entry)
            depart_pos = "random"
        else:
            entry = None
            rid = self._route_for(k, None)
            lane_pos = pos_m - self.start_list[k]
            depart_pos = f"{min(max(lane_pos, 1.0), self.edges[k]['length_m'] - 1.0):.1f}"
        vtype = "background" if self.surface is None else self.surface.background_type(
            self.start_list[k] if entry else pos_m)
        self.sim.vehicle.add(vid, rid, typeID=vtype, depart="now", departLane="random",
                             departPos=depart_pos, departSpeed="max")
        self.active[vid] = k - 1 if entry else k  # ego-route index of the vehicle's route index 0
        self.pending[vid] = now_s
        self.inserted += 1
        if self.log is not None:
            self.log.added(vid, rid, self.route_edges[rid])

    def update(self, now_s: float, ego_pos_m: float) -> int:
        """Drop vehicles far behind, top up the window ahead; returns the vehicles it keeps."""
        sim, vehicle = self.sim, self.sim.vehicle
        present = set(vehicle.getIDList())
        waiting = set(sim.simulation.getPendingVehicles()) if self.pending else ()
        ahead = 0.0
        behind, ahead_m = self.t["window_behind_m"], self.t["window_ahead_m"]
        for vid in list(self.active):
            if vid in self.pending:
                if vid in waiting:  # not inserted yet
                    if now_s - self.pending[vid] > 10.0:  # could not be inserted: give up
                        vehicle.remove(vid)
                        del self.active[vid], self.pending[vid]
                        if self.log is not None:
                            self.log.awaiting.pop(vid, None)
                    else:
                        ahead += 1.0
                    continue
                del self.pending[vid]  # departed since the last update
            if vid not in present:  # arrived (left by its exit)
                del self.active[vid]
                continue
            k = self.active[vid] + vehicle.getRouteIndex(vid)
            road = vehicle.getRoadID(vid)
            if k > self.last or (road != self.edge_ids[k] and road[:1] != ":"):
                continue  # on its entry or exit edge, not on the ego's route
            pos = self.start_list[k] + vehicle.getLanePosition(vid)
            if pos < ego_pos_m - behind:
                if self.log is not None:
                    self.log.removed(vid, now_s)
                vehicle.remove(vid)
                del self.active[vid]
                self.removed_behind += 1
            elif ego_pos_m <= pos <= ego_pos_m + ahead_m:
                ahead += 1.0
        want = self.target_count(ego_pos_m, ego_pos_m + ahead_m)
        deficit = int(round(want - ahead))
        for _ in range(min(max(deficit, 0), 4)):
            pos = ego_pos_m + self.rng.uniform(self.t["insert_min_ahead_m"], ahead_m)
            self.insert(now_s, pos, use_entry=self.rng.random() < 0.3)
        return len(self.active)


class _ReplayLog:
    """What plain SUMO needs to replay the lap (`RunRequest.record_replay`).

    Background vehicles as SUMO inserted them: depart time, lane, position and speed, the type
    drawn from the distribution and the vehicle's speed factor, so a replay draws none of them;
    where the bubble removed the vehicles it dropped behind the ego (index in the vehicle's
    route and lane position: a replay ends their trips there); the ego's lane at every step (as
    changes: row, lane id), which with the trace's x, y and speed is its trajectory. Reading
    them changes nothing in the run: the trace is the same with and without the log.
    """

    def __init__(self, sim):
        self.vehicle, self.simulation = sim.vehicle, sim.simulation
        self.awaiting: dict[str, str] = {}  # added, not yet inserted: id -> route id
        self.routes: dict[str, str] = {}  # route id -> edges
        self.vehicles: list[tuple] = []  # (id, route id, depart s, type, lane, pos m, speed m/s, factor)
        self.removals: dict[str, tuple] = {}  # id -> (time s, route index, lane position m)
        self.ego_lanes: list[tuple[int, str]] = []  # (row, lane id) where the ego's lane changes
        self.ego_rows = 0
        self.ego_depart_pos_m = math.nan

    def added(self, vid: str, rid: str, edges: str) -> None:
        self.awaiting[vid] = rid
        self.routes.setdefault(rid, edges)

    def after_step(self) -> None:
        if not self.awaiting:
            return
        veh = self.vehicle
        for vid in self.simulation.getDepartedIDList():
            rid = self.awaiting.pop(vid, None)
            if rid is not None:  # read right after insertion: still at its depart position
                self.vehicles.append((vid, rid, veh.getDeparture(vid), veh.getTypeID(vid), veh.getLaneIndex(vid),
                                      veh.getLanePosition(vid), veh.getSpeed(vid), veh.getSpeedFactor(vid)))

    def removed(self, vid: str, now_s: float) -> None:
        """Where a replay ends the trip of a vehicle the bubble removes now: its route edge and lane
        position, on a junction the start of the next edge (ended before the junction, it would
        not slow down for it)."""
        veh = self.vehicle
        k, pos = veh.getRouteIndex(vid), veh.getLanePosition(vid)
        if veh.getRoadID(vid).startswith(":"):
            k, pos = k + 1, 0.0
        self.removals[vid] = (now_s, k, pos)

    def ego_step(self) -> None:
        lane = self.vehicle.getLaneID("ego")
        if not self.ego_lanes:
            self.ego_depart_pos_m = self.vehicle.getLanePosition("ego")
        if not self.ego_lanes or self.ego_lanes[-1][1] != lane:
            self.ego_lanes.append((self.ego_rows, lane))
        self.ego_rows += 1

    def as_dict(self) -> dict:
        return {"routes": self.routes, "vehicles": self.vehicles, "removals": self.removals,
                "ego_lanes": self.ego_lanes, "ego_depart_pos_m": self.ego_depart_pos_m}


# an ego row: what `ego_reader` reads after each step, in this order
R_SPEED, R_ACCEL, R_XYZ, R_DISTANCE, R_SLOPE, R_ROUTE_INDEX, R_LANE_INDEX, R_LEADER = range(8)
LEADER_RANGE_M = 250.0  # the leader is looked for this far ahead (trace column leader_gap_m)


class _Surface:
    """The lap's road surface as the worker uses it (`RunRequest.surface`): the friction along the
    route (a step profile), the drivers' adaptation at each friction, the car's grip."""

    def __init__(self, spec: dict):
        self.distance_m, self.friction = spec["distance_m"], spec["friction"]
        self.adapt = {float(k): tuple(v) for k, v in spec["adapt"].items()}
        self.types = {float(k): v for k, v in spec["distributions"].items()}
        self.grip = spec["grip"]

    def at(self, pos_m: float) -> float:
        return self.friction[max(bisect.bisect_right(self.distance_m, pos_m) - 1, 0)]

    def background_type(self, pos_m: float) -> str:
        return self.types.get(self.at(pos_m), "background")

    def traction_accel_mps2(self, friction: float, slope_deg: float) -> float:
        """What the driven tyres give on this road (`pipeline.scenario.surface.traction_accel_mps2`)."""
        g, grip = 9.80665, self.grip
        sin_t, cos_t = math.sin(math.radians(slope_deg)), math.cos(math.radians(slope_deg))
        mu, u, t = grip["tyre"] * friction, grip["use"], grip["transfer"]
        num = u * mu * (grip["share"] * cos_t + t * sin_t) - sin_t - grip["crr"] * cos_t
        return g * num / (grip["inertia"] - u * mu * t)


# where EgoStyle.power_motorway_factor acts: from 90 km/h, where the RDE motorway bin starts (so the
# rural bin keeps the power of every speed), in full from 100 km/h
MOTORWAY_POWER_FROM_MPS = 90.0 / 3.6
MOTORWAY_POWER_FULL_MPS = 100.0 / 3.6


def ego_power_m2ps3(power_m2ps3: float, speed_mps: float, motorway_factor: float, top_m2ps3: float) -> float:
    """An episode's specific power at this speed (`EgoStyle.power_motorway_factor`), raised no
    higher than `top_m2ps3` (the brisk episodes' highest: no episode asks for more than a brisk
    one could; the RDE motorway window bounds the tail of v·a)."""
    share = min(max((speed_mps - MOTORWAY_POWER_FROM_MPS) / (MOTORWAY_POWER_FULL_MPS - MOTORWAY_POWER_FROM_MPS),
                    0.0), 1.0)
    return min(power_m2ps3 * (1.0 + (motorway_factor - 1.0) * share), max(power_m2ps3, top_m2ps3))


class _HumanEgo:
    """How a person drives the ego (the fields of `EgoStyle`, drawn from the worker's seeded rng).

    - Desired speed: SUMO's speed factor, a driver's own factor (drawn once a lap) plus a road's
      (drawn at every change of the posted limit), capped at `speed_factor_max`.
    - Acceleration: drawn per episode (a start, a higher limit, the end of a manoeuvre) as a
      maximum acceleration and a specific power v·a (m²/s³): the cap `min(a, P / v)` is set
      each second, so accelerations get gentler with speed as people's do (the RDE limits on
      v·a_pos[95] come from that fact). A kick-down episode (`sporty_share` of starts and higher
      limits, every on-ramp merge) asks for `accel_sporty_mps2` without a power cap: full pedal.
    The fluctuation around the desired speed is EIDM's own (estimation and driving errors of the
    vType, with their persistence times; a driver file may scale the driving error,
    `EgoStyle.driving_error_factor`).
    """

    def __init__(self, *, veh, style: dict, rng: random.Random, max_speed_mps: float | None,
                 surface: _Surface | None = None):
        self.veh, self.style, self.rng = veh, style, rng
        self.max_speed_mps = max_speed_mps or 1e9
        self.surface, self.friction = surface, None
        self.decel_mps2 = veh.getDecel("ego") if surface is not None else None
        self.decel_by_friction: dict[float, float] = {}  # what SUMO's ego was given, read back
        self.driver_factor = rng.gauss(style["speed_factor_mean"], style["speed_factor_driver_sd"])
        self.accel_mps2, self.power_m2ps3, self.cap = 0.0, math.inf, -1.0
        self.episode(kick_down=False)

    def draw_accel(self) -> float:
        return self.rng.uniform(*self.style["accel_calm_mps2"])

    def episode(self, *, kick_down: bool, may_kick_down: bool = True) -> None:
        st, rng = self.style, self.rng
        if kick_down or (rng.random() < st["sporty_share"] and may_kick_down):
            self.accel_mps2, self.power_m2ps3 = st["accel_sporty_mps2"], math.inf
        else:
            self.accel_mps2 = self.draw_accel()
            brisk = rng.random() < st["power_brisk_share"]
            self.power_m2ps3 = rng.uniform(*(st["power_brisk_m2ps3"] if brisk else st["power_calm_m2ps3"]))
        self.cap = -1.0  # set anew at the next keep_accel

    def new_road(self, limit_mps: float, previous_limit_mps: float, *, merging: bool = False) -> None:
        if abs(limit_mps - previous_limit_mps) < 0.5:
            return
        st = self.style
        factor = self.driver_factor + self.rng.gauss(0.0, st["speed_factor_road_sd"])
        factor = min(max(factor, 2.0 - st["speed_factor_max"]), st["speed_factor_max"],
                     self.max_speed_mps / max(limit_mps, 1.0))
        self.veh.setSpeedFactor("ego", factor)
        if limit_mps > previous_limit_mps + 0.5:  # a higher limit: a new acceleration
            # kick-downs leaving a town or overtaking on a rural road; on a motorway only the
            # merge itself (at 30+ m/s a kick-down's v·a would break the RDE motorway window)
            rural = limit_mps <= KICK_DOWN_LIMIT_MAX_MPS
            self.episode(kick_down=merging, may_kick_down=rural)

    def keep_accel(self, speed_mps: float, friction: float = 1.0, slope_deg: float = 0.0) -> None:
        power = ego_power_m2ps3(self.power_m2ps3, speed_mps, self.style["power_motorway_factor"],
                                self.style["power_brisk_m2ps3"][1])
        cap = min(self.accel_mps2, power / max(speed_mps, 4.0))
        if self.surface is not None:  # a slippery road: gentler starts, never far beyond the grip
            _, _, accel_factor, decel_factor = self.surface.adapt[friction]
            grip = self.surface.grip["over"] * self.surface.traction_accel_mps2(friction, slope_deg)
            cap = max(min(self.accel_mps2 * accel_factor, power / max(speed_mps, 4.0), grip), 0.1)
            if friction != self.friction:
                self.veh.setDecel("ego", self.decel_mps2 * decel_factor)
                self.decel_by_friction.setdefault(friction, self.veh.getDecel("ego"))
                self.friction = friction
        if abs(cap - self.cap) > 0.02:
            self.veh.setAccel("ego", cap)
            self.cap = cap


class _Crawl:
    """An EIDM ego creeping below `EIDM_ESTIMATE_MIN_MPS` on a free road (see there) is asked for
    just over that speed (`setSpeed`, SUMO's safety checks on: its acceleration cap and the
    junctions still hold) and let go once it has been past it for `CRAWL_RELEASE_S` (time for
    EIDM's errors to move on; let go at once it fell back into the creep, measured on a filled lap
    of rwd_loop); `nudges` counts them."""

    def __init__(self, veh, dt_s: float):
        self.veh, self.dt, self.free_s, self.active, self.nudges = veh, dt_s, 0.0, False, 0
        self.past_s = 0.0  # time past the threshold while asked for it

    def step(self, speed_mps: float, accel_mps2: float, leader, next_tls) -> None:
        """One simulation step; `leader` is the ego's (id, gap) or None, `next_tls` SUMO's getNextTLS."""
        if self.active:
            self.past_s = self.past_s + self.dt if speed_mps >= EIDM_ESTIMATE_MIN_MPS else 0.0
            if self.past_s >= CRAWL_RELEASE_S - 1e-9 or speed_mps < CRAWL_MIN_MPS:
                self.veh.setSpeed("ego", -1.0)
                self.active, self.past_s = False, 0.0
            return
        creeping = CRAWL_MIN_MPS < speed_mps < EIDM_ESTIMATE_MIN_MPS and abs(accel_mps2) < CRAWL_ACCEL_MPS2 \
            and not (leader and leader[1] < CRAWL_FREE_GAP_M)
        if creeping and self.free_s + self.dt >= CRAWL_S:  # a signal ahead that says stop is no crawl
            creeping = not any(d < CRAWL_FREE_GAP_M and state in RED_STATES for _, _, d, state in next_tls("ego"))
        self.free_s = self.free_s + self.dt if creeping else 0.0
        if self.free_s >= CRAWL_S:
            self.veh.setSpeed("ego", EIDM_ESTIMATE_MIN_MPS + CRAWL_ASK_OVER_MPS)
            self.active, self.free_s = True, 0.0
            self.nudges += 1


class _Programme:
    """A manoeuvre's speed programme (`pipeline.scenario.manoeuvres`), one command a step.

    Phases (to_mps, rate_mps2, hold_s) from the ego's speed at the trigger: the commanded speed
    ramps to each target at its rate and is held there; ``step`` says "done" after the last hold,
    "failed" when the ego stayed `BLOCKED_MPS` below the command for `BLOCKED_S` (a leader, a
    red light: SUMO's safety checks stay on), else None.
    """

    def __init__(self, event: dict, v0_mps: float, t0_s: float, dt_s: float):
        self.event, self.phases, self.i = event, event["phases"], 0
        self.v_cmd, self.v_sent, self.hold_left = float(v0_mps), -1.0, None
        self.t0, self.dt, self.blocked_s = t0_s, dt_s, 0.0

    def step(self, speed_mps: float) -> str | None:
        to, rate, hold = self.phases[self.i]
        if self.hold_left is None:
            dv = rate * self.dt
            if abs(to - self.v_cmd) <= dv:
                self.v_cmd, self.hold_left = to, hold
            else:
                self.v_cmd += dv if to > self.v_cmd else -dv
        else:
            self.hold_left -= self.dt
            if self.hold_left <= 1e-9:
                self.i, self.hold_left = self.i + 1, None
                if self.i == len(self.phases):
                    return "done"
        self.blocked_s = self.blocked_s + self.dt if speed_mps < self.v_cmd - BLOCKED_MPS else 0.0
        return "failed" if self.blocked_s > BLOCKED_S else None


def ego_reader(vehicle):
    """read() -> the ego's row (R_* order) with plain getters (libsumo raises once it has left).

    In libsumo eight getters cost less than one subscription, which goes through TraCI's
    generic storage (measured on the default lap: 3.64 s against 3.87 s).
    """
    speed, accel, xyz, distance = vehicle.getSpeed, vehicle.getAcceleration, vehicle.getPosition3D, vehicle.getDistance
    slope, route_index, lane_index, leader = vehicle.getSlope, vehicle.getRouteIndex, vehicle.getLaneIndex, vehicle.getLeader

    def read() -> tuple:
        return (speed("ego"), accel("ego"), xyz("ego"), distance("ego"), slope("ego"), route_index("ego"),
                lane_index("ego"), leader("ego", LEADER_RANGE_M))

    return read


def _simulate(sim, req: RunRequest, channel) -> tuple[dict, dict]:
    wall0 = time.perf_counter()
    try:
        sim.simulation.start(["sumo"] + sumo_command_args(req))
    except sim.TraCIException as exc:  # SUMO printed why on stderr (the parent reads it)
        raise _StartError(str(exc)) from None
    try:
        return _drive(sim, req, channel, wall0)
    finally:
        sim.simulation.close()


def _chunk(rows: list[tuple], leader_speed: list[float], red: list[bool],
           speed_by_index: list[float], friction: list[float]) -> dict[str, array.array]:
    """Trace columns from the ego's rows (the typecodes become the numpy dtypes)."""
    tan, radians, nan = math.tan, math.radians, math.nan
    xyz = [r[R_XYZ] for r in rows]
    route_index = array.array("i", [r[R_ROUTE_INDEX] for r in rows])
    return {
        "speed_mps": array.array("d", [r[R_SPEED] for r in rows]),
        "accel_mps2": array.array("d", [r[R_ACCEL] for r in rows]),
        "x_m": array.array("d", [p[0] for p in xyz]),
        "y_m": array.array("d", [p[1] for p in xyz]),
        "z_m": array.array("d", [p[2] for p in xyz]),
        "distance_m": array.array("d", [r[R_DISTANCE] for r in rows]),
        "grade_pct": array.array("d", [100.0 * tan(radians(r[R_SLOPE])) for r in rows]),
        "speed_limit_mps": array.array("d", [speed_by_index[k] for k in route_index]),
        "leader_gap_m": array.array("d", [r[R_LEADER][1] if r[R_LEADER] else nan for r in rows]),
        "leader_speed_mps": array.array("d", leader_speed),
        "route_index": route_index,
        "lane_index": array.array("b", [r[R_LANE_INDEX] for r in rows]),
        "red_light_stop": array.array("b", red),
        "road_friction": array.array("d", friction),
    }


def _drive(sim, req: RunRequest, channel, wall0: float) -> tuple[dict, dict]:
    # the ego's rows become columns chunk by chunk; the loop does only what must happen a step
    info = req.route_info
    edges = info["edges"]
    route_ids = [e["id"] for e in edges]
    speed_by_index = [e["speed_mps"] for e in edges]
    rng = random.Random(req.seed)
    sim.route.add("ego_route", route_ids)
    last_len = edges[-1]["length_m"]
    arrival = min(req.depart_pos_m, max(last_len - 0.5, 0.1))
    sim.vehicle.add("ego", "ego_route", typeID=req.ego_vtype, depart="0", departLane="best",
                    departPos=f"{req.depart_pos_m:.2f}", departSpeed="0", arrivalPos=f"{arrival:.2f}")
    if req.ego_max_speed_mps:
        sim.vehicle.setMaxSpeed("ego", req.ego_max_speed_mps)
    if req.ego_accel_mps2:
        sim.vehicle.setAccel("ego", req.ego_accel_mps2)
    style_rng = random.Random(req.seed * 7919 + 1)
    style = req.ego_style if req.ego_accel_mps2 is None else None
    ramps = [bool(e.get("on_ramp", "ramp_on" in e["id"])) for e in edges]
    surface = _Surface(req.surface) if req.surface else None
    human = _HumanEgo(veh=sim.vehicle, style=style, rng=style_rng, max_speed_mps=req.ego_max_speed_mps,
                      surface=surface) if style else None
    crawl = _Crawl(sim.vehicle, req.step_length_s)

    stopped_steps = 0
    last_ramp = False
    last_k = -1
    human_every = max(1, int(round(1.0 / req.step_length_s)))  # the acceleration cap follows the speed each second
    events = list(req.events)
    programme = None
    events_done = events_skipped = events_failed = 0
    manoeuvre_log: list[tuple] = []
    bubble = _Bubble(sim, info, req.traffic, rng)
    bubble.surface = surface
    log = bubble.log = _ReplayLog(sim) if req.record_replay else None
    # initial fill: the window ahead of the ego's start, as dense as the road class says
    n0 = int(round(bubble.target_count(req.depart_pos_m + 30.0, req.depart_pos_m + req.traffic["window_ahead_m"])))
    for _ in range(n0):
        bubble.insert(0.0, req.depart_pos_m + rng.uniform(30.0, req.traffic["window_ahead_m"]), False)

    dt = req.step_length_s
    limit_s = req.max_duration_s if req.duration_s is None else min(req.duration_s, req.max_duration_s)
    n_max = int(round(limit_s / dt))
    rows: list[tuple] = []
    leader_speed: list[float] = []
    red: list[bool] = []
    friction: list[float] = []
    mu = 1.0
    veh, simulation = sim.vehicle, sim.simulation
    road_id, lane_pos = veh.getRoadID, veh.getLanePosition
    teleports = collisions = red_events = 0
    last_red_tls, last_red_line_m = None, 0.0
    stop_tls = None  # (signal, link index, stop line along the route) of the current stop
    max_vehicles = 0
    every = max(1, int(round(2.0 / dt)))  # bubble and manoeuvre checks every 2 s
    report_every = max(1, int(round(req.progress_every_s / dt)))
    chunk_rows = max(1, int(round(req.chunk_every_s / dt)))
    n = 0
    arrived = False
    step_fn, get_speed, next_tls, read_ego = simulation.step, veh.getSpeed, veh.getNextTLS, ego_reader(veh)
    gone = sim.TraCIException
    tls_state = sim.trafficlight.getRedYellowGreenState
    teleport_count, collision_count = simulation.getStartingTeleportNumber, simulation.getCollidingVehiclesNumber
    nan = math.nan
    add_row, add_leader_speed, add_red, add_friction = rows.append, leader_speed.append, red.append, friction.append
    departed = False
    ego_depart_s = None
    for step in range(n_max * 4):
        step_fn()
        if log is not None:
            log.after_step()
        if not departed:  # the ego departs at t = 0 unless its lane is blocked
            departed = "ego" in simulation.getDepartedIDList()
            if not departed and simulation.getTime() > 60.0:
                raise SimulationError("ego could not be inserted at its departure position within 60 s")
        if departed:
            try:
                ev = read_ego()
            except gone:
                if "ego" not in simulation.getArrivedIDList():
                    raise
                arrived = True
                break
        if teleport_count():
            ids = simulation.getStartingTeleportIDList()
            teleports += len(ids)
            if "ego" in ids:
                raise SimulationError(f"ego teleported at t={simulation.getTime():.1f} s on edge {veh.getRoadID('ego')!r}")
        if collision_count():
            for c in simulation.getCollisions():
                collisions += 1
                if "ego" in (c.collider, c.victim):
                    raise SimulationError(f"ego collision with {c.victim if c.collider == 'ego' else c.collider!r}"
                                          f" at t={simulation.getTime():.1f} s on lane {c.lane!r}")
        if not departed:
            continue
        if ego_depart_s is None:
            ego_depart_s = simulation.getTime()
        if log is not None:
            log.ego_step()
        add_row(ev)
        speed = ev[R_SPEED]
        k = ev[R_ROUTE_INDEX]
        leader = ev[R_LEADER]
        add_leader_speed(get_speed(leader[0]) if leader else nan)
        if surface is not None:  # the road under the ego, at its place along the route
            at_m = bubble.start_list[min(k + 1, len(edges) - 1)] if road_id("ego").startswith(":") \
                else bubble.start_list[k] + lane_pos("ego")
            mu = surface.at(at_m)
        add_friction(mu)
        if human is not None:
            stopped_steps = stopped_steps + 1 if speed < 0.1 else 0
            on_ramp = ramps[k]
            if stopped_steps == 10:
                human.episode(kick_down=False)
            elif on_ramp and not last_ramp:
                human.episode(kick_down=True)  # merging: full pedal
            if k != last_k:
                # the motorway after an on-ramp goes on with the merge's kick-down
                human.new_road(speed_by_index[k], speed_by_index[last_k] if last_k >= 0 else 0.0,
                               merging=on_ramp or last_ramp)
                last_k = k
            last_ramp = on_ramp
            if programme is None:
                crawl.step(speed, ev[R_ACCEL], leader, next_tls)
                if step % human_every == 0:
                    human.keep_accel(speed, mu, ev[R_SLOPE])
        at_red = False
        if speed < 0.1:
            if stop_tls is None:  # a stop begins: which signal is ahead (one route walk a stop)
                tls = next_tls("ego")
                stop_tls = (tls[0][0], tls[0][1], ev[R_DISTANCE] + tls[0][2]) if tls else ()
            if stop_tls and stop_tls[2] - ev[R_DISTANCE] < 60.0 and tls_state(stop_tls[0])[stop_tls[1]] in RED_STATES:
                at_red = True
                if last_red_tls != stop_tls[0]:
                    red_events += 1
                    last_red_tls, last_red_line_m = stop_tls[0], stop_tls[2]
        else:
            stop_tls = None
            if last_red_tls is not None and ev[R_DISTANCE] > last_red_line_m:  # past its stop line
                last_red_tls = None
        add_red(at_red)
        n += 1
        if step % every == 0:
            now = simulation.getTime()
            ego_pos = bubble.start_list[k] + veh.getLanePosition("ego") if not veh.getRoadID("ego").startswith(":") \
                else bubble.start_list[min(k + 1, len(edges) - 1)]
            max_vehicles = max(max_vehicles, bubble.update(now, ego_pos) + 1)
            if programme is None and events and ego_pos >= events[0]["at_m"]:
                e0 = events[0]
                if ego_pos > e0["at_m"] + TRIGGER_WINDOW_M:
                    events.pop(0)
                    events_skipped += 1
                    manoeuvre_log.append((e0["kind"], e0["at_m"], now, now, "skipped"))
                elif e0["min_limit_mps"] - 0.1 <= speed_by_index[k] <= e0.get("max_limit_mps", 1e9):
                    programme = _Programme(events.pop(0), speed, now, dt)
                    veh.setAccel("ego", MANOEUVRE_ACCEL_MPS2)
        if programme is not None:
            status = programme.step(speed)
            if status is None:
                if programme.v_cmd != programme.v_sent:
                    veh.setSpeed("ego", programme.v_cmd)
                    programme.v_sent = programme.v_cmd
            else:
                veh.setSpeed("ego", -1.0)
                if human is not None:
                    human.episode(kick_down=False)
                else:
                    veh.setAccel("ego", req.ego_accel_mps2 or 2.6)
                e = programme.event
                manoeuvre_log.append((e["kind"], e["at_m"], programme.t0, simulation.getTime(), status))
                events_done += status == "done"
                events_failed += status == "failed"
                programme = None
        if step % report_every == 0:
            channel.put(("progress", (simulation.getTime(), ev[R_DISTANCE])))
        if len(rows) >= chunk_rows:
            channel.put(("rows", _chunk(rows, leader_speed, red, speed_by_index, friction)))
            rows.clear()
            leader_speed.clear()
            red.clear()
            friction.clear()
        if n >= n_max:
            break
    if req.duration_s is None and not arrived:
        raise SimulationError(f"ego did not finish the lap within max_duration_s={req.max_duration_s:.0f} s "
                              f"(at {ev[R_DISTANCE]:.0f} m of {info['length_m']:.0f} m)")
    if programme is not None:  # still running when the lap (or --duration) ended: not done
        e = programme.event
        manoeuvre_log.append((e["kind"], e["at_m"], programme.t0, programme.t0, "unfinished"))
        events_skipped += 1
    stats = {
        "arrived": arrived,
        "teleports": teleports,
        "collisions": collisions,
        "traffic_light_stops": red_events,
        "gap_events_done": events_done,
        "gap_events_failed": events_failed,
        "gap_events_skipped": events_skipped + len(events),
        "manoeuvre_log": manoeuvre_log + [(e["kind"], e["at_m"], None, None, "not reached") for e in events],
        "background_inserted": bubble.inserted,
        "background_removed_behind": bubble.removed_behind,
        "max_vehicles": max_vehicles,
        "sumo_wall_s": time.perf_counter() - wall0,
        "first_row_time_s": ego_depart_s,  # simulation time of the trace's first row
        "replay": log.as_dict() if log is not None else None,
        # the ego's comfortable deceleration on each friction it met (m/s², SUMO's own value)
        "ego_decel_mps2": {f"{k:g}": v for k, v in sorted(human.decel_by_friction.items())} if human else {},
        "ego_crawl_nudges": crawl.nudges,  # EIDM's creep below its error threshold, ended (_Crawl)
        # the worker stays lean: none of these may be loaded (tests check it)
        "worker_heavy_modules": sorted({"numpy", "pandas", "pyarrow", "traci", "sumolib"} & set(sys.modules)),
    }
    return _chunk(rows, leader_speed, red, speed_by_index, friction), stats


if __name__ == "__main__":
    main()
