"""Road surfaces: peak friction by name, where a lap has which, how its drivers adapt, what the
car's tyres give on it (SUMO's side of it: `pipeline.sumo.surface`).

A scenario says its surface in ``[surface]`` of ``scenario.toml`` (or in a file that it names,
``[surface] file = "surface.toml"``; `generate --surface` overrides it for one lap)::

    [surface]
    lap = "dry"                    # the whole lap: dry, wet, snow, ice or a peak friction
    stretches = [                  # parts of the lap; a later stretch lies over an earlier one
        {edges = ["rural3", "rural4"], surface = "snow"},
        {from_km = 20.0, to_km = 24.5, surface = 0.45},
    ]
    [surface.peak_friction]        # the names' values (defaults below)
    wet = 0.7

Friction is the road's peak tyre-road friction coefficient relative to dry asphalt: the car's
tyre reaches ``tyre_friction_coef x friction`` (the Leaf's eco tyre: 1.0 on dry asphalt). Peak
values of the names, for passenger-car tyres on asphalt (the spread of the sources is wide; each
figure lies inside it):

- dry 1.0: Wong, *Theory of Ground Vehicles* (3rd ed., 2001), Table 1.1: dry asphalt and
  concrete 0.8-0.9; Bosch *Automotive Handbook*: 0.85 (new tyre) to 1.0 (worn tyre) at 50 km/h;
  Burckhardt's tyre-road model (1993) for dry asphalt peaks at 1.17.
- wet 0.7: Wong Table 1.1: wet asphalt 0.5-0.7; Bosch: 0.65 (new tyre, 0.2 mm of water);
  Burckhardt, wet asphalt: 0.80.
- snow 0.25: Wong Table 1.1: hard-packed snow 0.2; Noon, *Engineering Analysis of Vehicular
  Accidents* (1994): snow 0.20-0.25; Burckhardt, snow: 0.19.
- ice 0.1: Wong Table 1.1: ice 0.1; Bosch: black ice 0.1 and less; Noon: 0.10-0.15; Burckhardt,
  ice: 0.05.

How drivers adapt, by peak friction (piecewise linear between the names, `ADAPTATION`): the
desired speed is the posted limit times a factor, at most a cap (SUMO's lane speeds of the lap's
slippery stretches, for the ego and the background traffic alike); accelerations and decelerations
are scaled (the ego's episodes and its comfortable deceleration; the background's vehicle types).

- speed: FHWA Road Weather Management Program, "How Do Weather Events Impact Roads?": on
  signalised arterials speeds fall 10-25 % on wet pavement and 30-40 % on snowy or slushy
  pavement; on freeways light rain or snow take 3-13 % off the average speed, heavy snow 5-40 %.
  Factors 0.9 (wet), 0.7 (snow), 0.6 (ice: at least the upper end of snow's range). Caps:
  Finland's winter speed limits (about October to March: motorways 100 km/h, main roads 80 km/h)
  for snow (100 km/h) and ice (80 km/h); none on wet roads (the 150 km/h limiter of the car).
- acceleration: the same FHWA page gives start-up delays 5-50 % longer and saturation flows
  2-21 % lower (gentler starts); no source we know gives a factor, so it is chosen such that an
  ordinary start of the ego (1.4-2.4 m/s², `EgoStyle`) lies around what the tyres give on the
  flat (mu g times the driven axle's share, with the load transfer: the Leaf about 1.2 m/s² on
  snow, 0.44 m/s² on ice): 0.9 (wet), 0.6 (snow: 0.84-1.44 m/s²), 0.4 (ice: 0.56-0.96 m/s²).
  About half the starts, the kick-downs, the merges and the climbs ask for more than the grip,
  and the traction control acts there, as it does for drivers on snow. The factor scales the
  episode's acceleration (what bounds a start), not its specific power v·a (what bounds an
  acceleration at speed, `EgoStyle`): at speed the grip cap below is the bound.
- deceleration: chosen so that the ego's comfortable deceleration (3.5 m/s², its vType) stays
  at about 80 % of mu g: 0.9 (wet), 0.55 (snow: 1.9 of 2.45 m/s²), 0.22 (ice: 0.77 of 0.98 m/s²).
- grip: on any lap with a surface the ego never asks for more than `GRIP_OVER` (1.6) times the
  acceleration its tyres give on the road it is on (friction and grade, `traction_accel_mps2`): a
  driver presses until the wheels spin and then eases off, the traction control trims the excess.
  1.6 lets a kick-down on snow or an acceleration up a climb go beyond the grip (SUMO's EIDM
  realises about three quarters of its cap once the speed nears the desired one) while the BEV
  falls at most about 4 m/s behind its target for a few seconds (the physics check allows 30 s
  at more than 2 m/s). On a dry road the cap is 7 m/s², beyond every episode.
"""

from __future__ import annotations

import bisect
import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from evtorque.pipeline.errors import InputError, check_input_file

PEAK_FRICTION = {"dry": 1.0, "wet": 0.7, "snow": 0.25, "ice": 0.1}  # sources in the module docstring
SURFACE_NAMES = tuple(PEAK_FRICTION)
FRICTION_MAX = 1.5  # above every road surface (racing slicks on dry asphalt reach 1.5-1.8)
DRY = 1.0
# peak friction -> (speed factor, speed cap km/h, acceleration factor, deceleration factor); see above
ADAPTATION = {1.0: (1.0, 250.0, 1.0, 1.0), 0.7: (0.9, 250.0, 0.9, 0.9),
              0.25: (0.7, 100.0, 0.6, 0.55), 0.1: (0.6, 80.0, 0.4, 0.22)}
GRIP_OVER = 1.6
STRETCH_KEYS = ("edges", "from_km", "to_km", "surface")
_EXPECTED_SURFACE = f"one of {', '.join(SURFACE_NAMES)} or a peak friction in (0, {FRICTION_MAX:g}]"


@dataclass(frozen=True)
class Stretch:
    """A part of the lap with its own surface: route edges, or km along the lap."""

    surface: str  # the name it was given ("snow") or the number as text ("0.45")
    friction: float
    edges: tuple[str, ...] | None = None
    from_km: float | None = None
    to_km: float | None = None

    def as_dict(self) -> dict:
        where = {"edges": list(self.edges)} if self.edges is not None else {"from_km": self.from_km,
                                                                            "to_km": self.to_km}
        return {**where, "surface": self.surface, "friction": self.friction}


@dataclass(frozen=True)
class SurfacePlan:
    """What a scenario (or `--surface`) says of the road's surface."""

    lap: str
    lap_friction: float
    stretches: tuple[Stretch, ...] = ()
    peak_friction: tuple[tuple[str, float], ...] = tuple(PEAK_FRICTION.items())
    source: str = "default"  # where it came from (messages, summaries)

    @property
    def is_dry(self) -> bool:
        return self.lap_friction == DRY and all(s.friction == DRY for s in self.stretches)

    def as_dict(self) -> dict:
        return {"lap": self.lap, "lap_friction": self.lap_friction,
                "stretches": [s.as_dict() for s in self.stretches],
                "peak_friction": dict(self.peak_friction), "source": self.source}


DRY_PLAN = SurfacePlan("dry", DRY)


# ---- reading ---------------------------------------------------------------------------------
def _friction_value(value, peaks: dict, where: str, field: str) -> tuple[str, float]:
    """(label, friction) of a surface name or a number; InputError naming the field otherwise."""
    if isinstance(value, str):
        key = value.strip().lower()
        if key in peaks:
            return key, float(peaks[key])
        try:
            number = float(key)
        except ValueError:
            raise InputError(f"{where}: {field} = {value!r} is not a known surface; expected "
                             f"{_EXPECTED_SURFACE}") from None
        value = number
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or not 0.0 < value <= FRICTION_MAX:
        raise InputError(f"{where}: {field} = {value!r}; expected {_EXPECTED_SURFACE}")
    return f"{float(value):g}", float(value)


def _km(value, where: str, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
        raise InputError(f"{where}: {field} = {value!r}; expected a distance along the lap in km >= 0")
    return float(value)


def plan_from_table(table, where: str, base_dir: Path | None = None, *, source: str | None = None) -> SurfacePlan:
    """A [surface] table (dict) as a SurfacePlan; `file = "..."` reads the table from that file
    (relative to `base_dir`). Raises InputError with one line naming the file and the field."""
    if not isinstance(table, dict):
        raise InputError(f"{where}: surface = {table!r}; expected a table [surface]")
    if "file" in table:
        if set(table) != {"file"}:
            other = sorted(set(table) - {"file"})[0]
            raise InputError(f"{where} [surface]: file and {other} together; expected the surface in the file or "
                             "in the table, not both")
        name = table["file"]
        if not isinstance(name, str) or not name.strip():
            raise InputError(f"{where} [surface]: field file = {name!r}; expected a file name (a string)")
        return read_surface_file((base_dir or Path(".")) / name)
    allowed = {"lap", "stretches", "peak_friction"}
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise InputError(f"{where} [surface]: unknown field {unknown[0]!r}; expected lap, stretches, peak_friction "
                         "(or file)")
    peaks = dict(PEAK_FRICTION)
    given = table.get("peak_friction", {})
    if not isinstance(given, dict):
        raise InputError(f"{where} [surface]: peak_friction = {given!r}; expected a table of surface = value")
    for name, value in given.items():
        if name not in PEAK_FRICTION:
            raise InputError(f"{where} [surface.peak_friction]: unknown surface {name!r}; expected "
                             f"{', '.join(SURFACE_NAMES)}")
        peaks[name] = _friction_value(value, {}, f"{where} [surface.peak_friction]", name)[1]
    lap, lap_mu = _friction_value(table.get("lap", "dry"), peaks, f"{where} [surface]", "lap")
    raw = table.get("stretches", [])
    if not isinstance(raw, list):
        raise InputError(f"{where} [surface]: stretches = {raw!r}; expected a list of tables")
    stretches = []
    for i, item in enumerate(raw):
        field = f"stretches[{i}]"
        if not isinstance(item, dict):
            raise InputError(f"{where} [surface]: {field} = {item!r}; expected a table with edges or from_km/to_km "
                             "and surface")
        unknown = sorted(set(item) - set(STRETCH_KEYS))
        if unknown:
            raise InputError(f"{where} [surface]: {field}.{unknown[0]} is unknown; expected {', '.join(STRETCH_KEYS)}")
        if "surface" not in item:
            raise InputError(f"{where} [surface]: {field}.surface missing; expected {_EXPECTED_SURFACE}")
        label, mu = _friction_value(item["surface"], peaks, f"{where} [surface]", f"{field}.surface")
        if "edges" in item:
            if "from_km" in item or "to_km" in item:
                raise InputError(f"{where} [surface]: {field} has edges and from_km/to_km; expected one of them")
            edges = item["edges"]
            if isinstance(edges, str):
                edges = [edges]
            if not isinstance(edges, list) or not edges or not all(isinstance(e, str) and e for e in edges):
                raise InputError(f"{where} [surface]: {field}.edges = {item['edges']!r}; expected a list of route "
                                 "edge ids")
            stretches.append(Stretch(label, mu, edges=tuple(edges)))
        elif "from_km" in item and "to_km" in item:
            a = _km(item["from_km"], f"{where} [surface]", f"{field}.from_km")
            b = _km(item["to_km"], f"{where} [surface]", f"{field}.to_km")
            if b <= a:
                raise InputError(f"{where} [surface]: {field}: to_km = {b:g} is not beyond from_km = {a:g}; expected "
                                 "from_km < to_km")
            stretches.append(Stretch(label, mu, from_km=a, to_km=b))
        else:
            raise InputError(f"{where} [surface]: {field} names no place; expected edges = [...] or from_km and "
                             "to_km")
    return SurfacePlan(lap, lap_mu, tuple(stretches), tuple(peaks.items()), source or where)


def read_surface_file(path) -> SurfacePlan:
    """A surface file: the keys of [surface] at its top (or a [surface] table)."""
    path = check_input_file(path, "a surface file (TOML: lap, stretches, peak_friction)")
    try:
        doc = tomllib.loads(path.read_text())
    except UnicodeDecodeError:
        raise InputError(f"{path}: not UTF-8 text; expected a surface file (TOML: lap, stretches, "
                         "peak_friction)") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: not valid TOML ({exc}); expected a surface file (lap, stretches, "
                         "peak_friction)") from None
    except RecursionError:  # tomllib's parser recurses into nested arrays and tables
        raise InputError(f"{path}: not readable TOML (nested too deeply); expected a surface file (lap, "
                         "stretches, peak_friction)") from None
    table = doc["surface"] if set(doc) == {"surface"} else doc
    if isinstance(table, dict) and "file" in table:
        raise InputError(f"{path}: field file in a surface file; expected lap, stretches, peak_friction")
    return plan_from_table(table, str(path), path.parent, source=str(path))


def surface_option(text) -> SurfacePlan:
    """`--surface`: a name, a peak friction, or a surface file (.toml)."""
    if isinstance(text, SurfacePlan):
        return text
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        label, mu = _friction_value(text, PEAK_FRICTION, "--surface", "surface")
        return SurfacePlan(label, mu, source="--surface")
    if not isinstance(text, (str, Path)) or not str(text).strip():
        raise InputError(f"--surface: {text!r}; expected {_EXPECTED_SURFACE}, or a surface file (.toml)")
    text = str(text)
    if text.endswith(".toml") or "/" in text or Path(text).is_file():
        return read_surface_file(text)
    label, mu = _friction_value(text, PEAK_FRICTION, "--surface", "surface")
    return SurfacePlan(label, mu, source="--surface")


# ---- writing (scenario new, scenario import) ----------------------------------------------------
def surface_table(plan: SurfacePlan) -> tuple[dict, dict[str, list[str]], dict[tuple[str, str], str]]:
    """The [surface] table of a written scenario.toml, its comment lines by table name and the
    source of every peak value (`vehicle.tomlfile.toml_document`'s doc, comments and notes)."""
    peaks = dict(plan.peak_friction)
    lap = plan.lap if plan.lap in peaks else plan.lap_friction
    notes = {"dry": "Wong 2001 Table 1.1: 0.8-0.9; Bosch Automotive Handbook: 0.85-1.0",
             "wet": "Wong: wet asphalt 0.5-0.7; Bosch: 0.65 (new tyre, 0.2 mm water)",
             "snow": "Wong: hard-packed snow 0.2; Noon 1994: 0.20-0.25",
             "ice": "Wong: ice 0.1; Bosch: black ice 0.1 and less; Noon: 0.10-0.15"}
    stretches = [{k: v for k, v in s.as_dict().items() if k != "friction"} for s in plan.stretches]
    for s, orig in zip(stretches, plan.stretches):
        if orig.surface not in peaks:
            s["surface"] = orig.friction
    table = {"lap": lap, "stretches": stretches,
             "peak_friction": {name: float(peaks[name]) for name in SURFACE_NAMES}}
    comments = {
        "surface": [
            "the road's peak tyre-road friction (1 = dry asphalt): `lap` for the whole lap (dry, wet, snow,",
            "ice or a number), `stretches` for parts of it, a later one over an earlier one:",
            '  {edges = ["rural3"], surface = "snow"} or {from_km = 20.0, to_km = 24.5, surface = 0.45};',
            "`generate --surface` overrides it for one lap; drivers adapt (pipeline.scenario.surface)"],
        "surface.peak_friction": ["peak friction of each name, for passenger-car tyres on asphalt (sources beside them)"],
    }
    return table, comments, {("surface.peak_friction", name): notes[name] for name in SURFACE_NAMES}


# ---- the surface along a route ----------------------------------------------------------------
def surface_profile(plan: SurfacePlan, route_info: dict, where: str) -> dict:
    """The plan as a step profile over the distance along the route (from the start of its first
    edge): {"distance_m": [...], "friction": [...], "surface": [...]}, each value holding from its
    point to the next. InputError if a stretch is not on the route."""
    edges = route_info["edges"]
    starts, at = [], 0.0
    for e in edges:
        starts.append(at)
        at += float(e["length_m"])
    total = at
    lap_m = float(route_info["length_m"])
    cuts = [(0.0, total, plan.lap_friction, plan.lap)]  # (from m, to m, friction, label), later over earlier
    ids = [e["id"] for e in edges]
    for i, s in enumerate(plan.stretches):
        field = f"stretches[{i}]"
        if s.edges is not None:
            for eid in s.edges:
                spans = [(starts[k], starts[k] + float(edges[k]["length_m"])) for k, e in enumerate(ids) if e == eid]
                if not spans:
                    near = ", ".join(ids[:4])
                    raise InputError(f"{where} [surface]: {field}.edges: edge {eid!r} is not on the lap's route; "
                                     f"expected edges of the route ({near}, ...; see build/route.json)")
                cuts += [(a, b, s.friction, s.surface) for a, b in spans]
        else:
            a, b = 1000.0 * s.from_km, 1000.0 * s.to_km
            if a >= lap_m:
                raise InputError(f"{where} [surface]: {field}: from_km = {s.from_km:g} is not on the lap (0 to "
                                 f"{lap_m / 1000:.3f} km); expected a stretch of the lap")
            cuts.append((a, min(b, total), s.friction, s.surface))
    points = sorted({c[0] for c in cuts} | {c[1] for c in cuts} | {0.0})
    distance, friction, names = [], [], []
    for x in points:
        if x >= total:
            continue
        mu, label = plan.lap_friction, plan.lap
        for a, b, m, lab in cuts:  # the last stretch covering x wins
            if a <= x < b:
                mu, label = m, lab
        if friction and friction[-1] == mu and names[-1] == label:
            continue
        distance.append(round(x, 3))
        friction.append(mu)
        names.append(label)
    return {"distance_m": distance, "friction": friction, "surface": names}


def friction_at(profile: dict, distance_m: float) -> float:
    k = max(bisect.bisect_right(profile["distance_m"], distance_m) - 1, 0)
    return profile["friction"][k]


def profile_is_dry(profile: dict | None) -> bool:
    return profile is None or all(m == DRY for m in profile["friction"])


def edge_friction(profile: dict, route_info: dict) -> dict[str, float]:
    """Per route edge the lowest friction on it (SUMO's lane friction is one value per lane)."""
    out: dict[str, float] = {}
    at = 0.0
    d, mu = profile["distance_m"], profile["friction"]
    for e in route_info["edges"]:
        a, b = at, at + float(e["length_m"])
        k0 = max(bisect.bisect_right(d, a) - 1, 0)
        k1 = max(bisect.bisect_left(d, b) - 1, k0)
        low = min(mu[k0:k1 + 1])
        out[e["id"]] = min(out.get(e["id"], low), low)
        at = b
    return out


def adaptation(mu: float) -> tuple[float, float, float, float]:
    """(speed factor, speed cap km/h, acceleration factor, deceleration factor) at a peak friction."""
    points = sorted(ADAPTATION)
    if mu <= points[0]:
        return ADAPTATION[points[0]]
    if mu >= points[-1]:
        return ADAPTATION[points[-1]]
    j = bisect.bisect_right(points, mu)
    lo, hi = points[j - 1], points[j]
    f = (mu - lo) / (hi - lo)
    return tuple(a + f * (b - a) for a, b in zip(ADAPTATION[lo], ADAPTATION[hi]))


def surface_key(mu: float, profile: dict) -> str:
    """The label of a friction value in the profile (its name, else the number): type suffixes."""
    for m, name in zip(profile["friction"], profile["surface"]):
        if m == mu:
            return re.sub(r"[^A-Za-z0-9_.-]", "_", str(name))
    return f"{mu:g}"


# ---- the car on it ------------------------------------------------------------------------------
def grip_coefficients(vehicle) -> dict:
    """What `traction_accel_mps2` needs of a car (plain numbers: the SUMO worker uses them)."""
    front = vehicle.driven_axle == "front"
    share = vehicle.front_axle_share if front else 1.0 - vehicle.front_axle_share
    h_over_l = vehicle.cg_height_m / vehicle.wheelbase_m
    non_driven = 2.0 * vehicle.wheel_inertia_kg_m2 / (vehicle.mass_kg * vehicle.wheel_radius_m ** 2)
    return {"share": share, "transfer": -h_over_l if front else h_over_l, "use": vehicle.vcu_tcs_friction_use,
            "crr": vehicle.rolling_resist_coef, "inertia": 1.0 + non_driven, "tyre": vehicle.tyre_friction_coef,
            "over": GRIP_OVER}


def traction_accel_mps2(grip: dict, friction: float, grade_pct: float) -> float:
    """Highest acceleration the driven axle's tyres give (the traction control's share of mu Fz,
    Fz with the load transfer) on a road of this friction and grade, at low speed, m/s².

    From m' a = u mu Fz - m g (sin + C_rr cos) with Fz = m g (s cos + t sin) - t m a ... (t: +-h/L)."""
    g = 9.80665
    theta = math.atan(grade_pct / 100.0)
    sin_t, cos_t = math.sin(theta), math.cos(theta)
    mu = grip["tyre"] * friction
    u, t = grip["use"], grip["transfer"]
    num = u * mu * (grip["share"] * cos_t + t * sin_t) - sin_t - grip["crr"] * cos_t
    return g * num / (grip["inertia"] - u * mu * t)


def max_climb_grade_pct(grip: dict, friction: float) -> float:
    """Steepest grade the car climbs at a steady speed on this friction (traction_accel = 0), %."""
    mu = grip["tyre"] * friction
    u, t, s, c = grip["use"], grip["transfer"], grip["share"], grip["crr"]
    # u mu (s cos + t sin) = sin + c cos  ->  tan = (u mu s - c) / (1 - u mu t)
    return 100.0 * (u * mu * s - c) / (1.0 - u * mu * t)


CLIMB_WINDOW_M = 100.0  # a climb shorter than this is taken with momentum


def check_climbs(profile: dict, route_info: dict, vehicle, where: str) -> None:
    """InputError if the car cannot climb a stretch of the lap on its surface (friction too low for
    the grade over at least CLIMB_WINDOW_M), naming the edge, the km, the grade and what it needs."""
    d = route_info["profile_distance_m"]
    z = route_info["profile_elevation_m"]
    grip = grip_coefficients(vehicle)
    edges = route_info["edges"]
    starts, at = [], 0.0
    for e in edges:
        starts.append(at)
        at += float(e["length_m"])
    j = 0
    for i in range(len(d)):
        while j < len(d) - 1 and d[j] - d[i] < CLIMB_WINDOW_M:
            j += 1
        if d[j] - d[i] < CLIMB_WINDOW_M:
            break
        grade = 100.0 * (z[j] - z[i]) / (d[j] - d[i])
        if grade <= 0.0:
            continue
        mu = min(friction_at(profile, x) for x in (d[i], d[j]))
        limit = max_climb_grade_pct(grip, mu)
        if grade > limit:
            k = max(bisect.bisect_right(starts, d[i]) - 1, 0)
            name = next((s for m, s in zip(profile["friction"], profile["surface"]) if m == mu), f"{mu:g}")
            need = _friction_for_grade(grip, grade)
            raise InputError(
                f"{where}: the lap climbs {grade:.1f} % at {d[i] / 1000:.2f} km (edge {edges[k]['id']!r}) on {name} "
                f"(peak friction {mu:g}); {vehicle.name} ({vehicle.driven_axle}-wheel drive) climbs at most "
                f"{limit:.1f} % there; expected a surface with friction >= {need:.2f} there or a flatter route")


def _friction_for_grade(grip: dict, grade_pct: float) -> float:
    lo, hi = 0.0, FRICTION_MAX
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if max_climb_grade_pct(grip, mid) >= grade_pct:
            hi = mid
        else:
            lo = mid
    return hi
