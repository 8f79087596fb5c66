"""Scenario folders: load and check `scenario.toml`, build the network, stitch the ego's lap.

A scenario folder holds plain-XML network sources (or a prebuilt `.net.xml`), vehicle types, and
`scenario.toml`. `build_scenario` runs netconvert, stitches the closed ego route on the finished
network (netconvert may split edges at ramps), validates it (route closed, every edge reachable,
elevation present) and writes `build/` with a `build.json` that records the hashes of the
sources, so an unchanged scenario is not rebuilt, and ``<name>.sumocfg`` with ``<name>.rou.xml``
(the ego on its lap) that sumo, sumo-gui and netedit open (`pipeline.sumo.replay`).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import math
import os
import re
import shutil
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

from evtorque.ident.files import make_temp_dir
from evtorque.pipeline.errors import InputError, check_input_file
from evtorque.pipeline.scenario.surface import DRY_PLAN, SurfacePlan
from evtorque.vehicle.tomlfile import read_toml
from evtorque.pipeline.sumo.env import sumo_version
from evtorque.pipeline.sumo.netconvert import DRY_NET_STEM, NETCONVERT_OPTIONS, build_net, patch_friction
from evtorque.pipeline.sumo.replay import write_scenario_files

_log = logging.getLogger(__name__)

# the built-in scenarios: package data (sumo_scenarios/ of a source tree, evtorque/sumo_scenarios/
# of an installed wheel)
SCENARIO_ROOT = Path(str(resources.files("evtorque.sumo_scenarios")))
DEFAULT_SCENARIO = "rwd_loop"
# 3: grades checked against the road-class limits, vehicle types checked; 4: <name>.sumocfg and <name>.rou.xml;
# 5: the road surface ([surface]): lane friction in net.net.xml, its profile in route.json; 6: road classes
# and posted speeds checked (pipeline.limits.POSTED_SPEED_KMH); 7: net.netccfg beside net.net.xml (relative
# paths, `netconvert -c` rebuilds it), lane friction by netconvert's edge patch (pipeline.sumo.netconvert)
BUILD_FORMAT = 7
# upper bounds of the [traffic] fields, by unit: 200 vehicles per km and lane is a standing queue
# (5 m a car), 100 km windows and trips are longer than any lap we run; the lengths are > 0 (a trip
# of 0 m, a window of 0 m are no traffic but a typo), the densities >= 0 (0: no traffic there)
TRAFFIC_MAX = {"lane": 200.0, "m": 100_000.0}
NAME_MAX = 100  # a scenario's name: the datasets' source, the SUMO files' stem


@dataclass(frozen=True)
class TrafficParams:
    """Background traffic kept around the ego (see scenario.toml [traffic])."""

    density_urban_veh_per_km_lane: float = 14.0
    density_suburban_veh_per_km_lane: float = 5.0
    density_highway_veh_per_km_lane: float = 10.0
    window_ahead_m: float = 1500.0
    window_behind_m: float = 300.0
    insert_min_ahead_m: float = 250.0
    trip_length_m: float = 2500.0

    def density(self, road_class: str) -> float:
        return getattr(self, f"density_{road_class}_veh_per_km_lane")


@dataclass(frozen=True)
class EgoStyle:
    """How the ego drives (scenario.toml [ego]); the SUMO worker's `_HumanEgo` applies it.

    Defaults calibrated on rwd_loop (seeds 0-3) to the EU RDE dynamics windows (Reg. (EU)
    2017/1151 Annex IIIA App. 7a as amended by (EU) 2018/1832), whose v·a_pos[95] and RPA limits
    bound the 95 % of real-world driving (they were set from the JRC's real-world data):
    - desired speed: a driver's factor on the limit, mean 1.0 with 4 % spread between drivers and
      3 % between roads (about ±2 km/h at 50 km/h, ±5 km/h at 130 km/h, narrower than SUMO's
      default speedDev 0.1 for passenger cars; capped at 12 % over);
    - acceleration episodes: an ordinary start asks for 1.4-2.4 m/s² (typical launches of
      passenger cars lie at 1.5-2.5 m/s²), capped by a specific power of 8-16 m²/s³, a brisk
      tenth 16-26 m²/s³ (the motorway RDE limit of v·a_pos[95] is about 28 m²/s³);
    - kick-downs: 12 % of starts and higher limits, and every on-ramp merge, ask for 5 m/s², more
      than a compact BEV gives at low speed, so the pedal reaches 100 % there;
    - driving error (`driving_error_factor`): the ego vType's EIDM driving error (sigmaerror, an
      acceleration noise) times this factor (1: the vType's own); a driver file's [ego] table
      may set it, as any of these fields (`vehicle/drivers/`, `ego_style_with`).
    """

    sporty_share: float = 0.12
    accel_sporty_mps2: float = 5.0
    accel_calm_mps2: tuple[float, float] = (1.4, 2.4)
    power_calm_m2ps3: tuple[float, float] = (8.0, 16.0)
    power_brisk_share: float = 0.1
    power_brisk_m2ps3: tuple[float, float] = (16.0, 26.0)
    speed_factor_mean: float = 1.0
    speed_factor_driver_sd: float = 0.04
    speed_factor_road_sd: float = 0.03
    speed_factor_max: float = 1.12
    driving_error_factor: float = 1.0
    # the specific power of the calm and brisk episodes times this factor at motorway speeds
    # (`pipeline.sumo.worker.ego_power_m2ps3`: from 1 at 90 km/h, where the RDE motorway bin
    # starts, to the factor from 100 km/h); 1: the same power at every speed
    power_motorway_factor: float = 1.0


@dataclass(frozen=True)
class Scenario:
    name: str
    directory: Path
    config: dict
    traffic: TrafficParams
    step_length_s: float = 0.1
    max_duration_s: float = 9000.0
    ego_vtype: str = "ego"
    ego_style: EgoStyle = EgoStyle()
    depart_pos_m: float = 20.0
    sources: dict[str, Path] = field(default_factory=dict)
    surface: SurfacePlan = DRY_PLAN

    @property
    def build_dir(self) -> Path:
        return self.directory / "build"


# --------------------------------------------------------------------------------------------
def list_scenarios() -> list[str]:
    """Names of the built-in scenarios (folders of sumo_scenarios/ with a scenario.toml)."""
    if not SCENARIO_ROOT.is_dir():
        return []
    return sorted(p.name for p in SCENARIO_ROOT.iterdir() if (p / "scenario.toml").is_file())


def cache_root() -> Path:
    """Where evtorque keeps what it makes for itself: ``EVTORQUE_CACHE_DIR``, else
    ``$XDG_CACHE_HOME/evtorque``, else ``~/.cache/evtorque``."""
    if os.environ.get("EVTORQUE_CACHE_DIR"):
        return Path(os.environ["EVTORQUE_CACHE_DIR"]).expanduser()
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache").expanduser() / "evtorque"


def installed_package() -> bool:
    """Whether the built-in scenarios are an installed package's data (a wheel in site-packages),
    not the sumo_scenarios/ folder of a source tree (which keeps each build beside its scenario)."""
    return not (SCENARIO_ROOT.parent / "pyproject.toml").is_file()


def builtin_scenario_folder(name: str) -> Path:
    """The folder a built-in scenario is loaded from (and built in).

    A source tree's own folder; for an installed package its working copy in the cache,
    ``<cache>/scenarios/<name>/`` (:func:`cache_root`): its sources copied from the package
    data wherever they differ, its build/ beside them, so nothing is ever written into the
    installed package.
    """
    source = SCENARIO_ROOT / name
    if not installed_package():
        return source
    copy = cache_root() / "scenarios" / name
    wanted = {p.relative_to(source) for p in source.rglob("*") if p.is_file()
              and not any(part == "build" or part.startswith((".", "__")) for part in p.relative_to(source).parts)}
    try:
        for rel in sorted(wanted):
            target = copy / rel
            data = (source / rel).read_bytes()
            if not target.is_file() or target.read_bytes() != data:
                target.parent.mkdir(parents=True, exist_ok=True)
                tmp = target.with_name(f".{target.name}.tmp-{os.getpid()}")
                tmp.write_bytes(data)
                os.replace(tmp, target)
        for old in [p for p in copy.rglob("*") if p.is_file() and "build" not in p.relative_to(copy).parts]:
            if old.relative_to(copy) not in wanted:
                old.unlink()
    except OSError as exc:
        raise InputError(f"{copy}: cannot hold the working copy of the built-in scenario {name} ({exc}); expected "
                         "a writable cache folder (set EVTORQUE_CACHE_DIR)") from None
    return copy


def resolve_scenario(name_or_dir: str | os.PathLike) -> Scenario:
    """A built-in scenario by name, or a scenario folder by path (an empty one is refused: it
    would be the current folder)."""
    if isinstance(name_or_dir, str) and not name_or_dir.strip():
        raise InputError(f"scenario {name_or_dir!r}: empty; expected a scenario folder or one of: "
                         f"{', '.join(list_scenarios()) or 'none'}")
    path = Path(name_or_dir)
    if path.is_dir():
        return load_scenario(path)
    if (SCENARIO_ROOT / str(name_or_dir)).is_dir() and "/" not in str(name_or_dir):
        return load_scenario(builtin_scenario_folder(str(name_or_dir)))
    names = ", ".join(list_scenarios()) or "none"
    raise InputError(f"{name_or_dir}: no such scenario folder or built-in scenario; "
                     f"expected a folder with scenario.toml or one of: {names}")


def _number(table: dict, key: str, default: float, where: str, lo: float = 0.0,
            strictly: bool = False, hi: float = math.inf) -> float:
    value = table.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or value < lo or (strictly and value == lo) or value > hi:
        bound = f" and <= {hi:g}" if math.isfinite(hi) else ""
        raise InputError(f"{where}: field {key} = {value!r}; expected a number "
                         f"{'>' if strictly else '>='} {lo:g}{bound}")
    return float(value)


# the tables of scenario.toml and what each holds; any other top-level key is refused
_TABLES = ("network", "route", "traffic", "ego", "run", "signals", "surface", "gap_filling", "generator", "import")
_TOP_STRINGS = ("name", "description")
STEP_LENGTH_MAX_S = 1.0  # SUMO's car following is calibrated at 0.1-1 s steps; at 7 s the ego collides
MAX_DURATION_MAX_S = 86_400.0  # a day (pipeline.limits.DURATION_MAX_S)
CYCLE_TIME_RANGE_S = (10.0, 600.0)  # a signal cycle: 10 s to 10 min (most run 60-120 s)


def _table(config: dict, key: str, where: str) -> dict:
    value = config.get(key, {})
    if not isinstance(value, dict):
        raise InputError(f"{where}: {key} = {value!r}; expected a table [{key}]")
    return value


def _file_name(table: dict, key: str, where: str) -> str:
    value = table[key]
    if not isinstance(value, str) or not value.strip():
        raise InputError(f"{where}: field {key} = {value!r}; expected a file name (a string)")
    return value


def _strings(table: dict, key: str, where: str, *, min_len: int = 0) -> list[str] | None:
    value = table.get(key)
    if value is None:
        return None
    if not isinstance(value, list) or len(value) < min_len or not all(isinstance(v, str) and v for v in value):
        raise InputError(f"{where}: field {key} = {value!r}; expected a list of at least {max(min_len, 1)} "
                         "names (strings)")
    return value


def load_scenario(directory: Path) -> Scenario:
    """Read and check `scenario.toml` of a scenario folder (files must exist)."""
    from evtorque.pipeline.scenario.grades import check_override

    directory = Path(directory).resolve()
    toml_path = directory / "scenario.toml"
    check_input_file(toml_path, "a scenario folder with scenario.toml")
    config = read_toml(toml_path, "a scenario.toml", InputError)
    where = str(toml_path)
    unknown = sorted(set(config) - set(_TABLES) - set(_TOP_STRINGS))
    if unknown:
        raise InputError(f"{where}: unknown key {unknown[0]!r}; expected {', '.join(_TOP_STRINGS)} and the tables "
                         f"{', '.join(_TABLES)}")
    for key in _TOP_STRINGS:
        if key in config and not isinstance(config[key], str):
            raise InputError(f"{where}: {key} = {config[key]!r}; expected a string")
    name = config.get("name", directory.name)
    if not name.strip() or len(name) > NAME_MAX or any(ord(c) < 32 for c in name):
        raise InputError(f"{where}: name = {name!r}; expected the scenario's name (1 to {NAME_MAX} characters, "
                         "no control characters: datasets are named after it)")
    tables = {key: _table(config, key, where) for key in _TABLES}
    if "network" not in config:
        raise InputError(f"{where}: table [network] missing; expected nodes/edges files or net")
    net_cfg = tables["network"]
    sources: dict[str, Path] = {}
    if "net" in net_cfg:
        keys = ["net"]
    else:
        keys = ["nodes", "edges"]
    for key in keys + [k for k in ("connections", "tllogics", "vtypes") if k in net_cfg]:
        if key not in net_cfg:
            raise InputError(f"{where}: field network.{key} missing; expected a file name")
        path = directory / _file_name(net_cfg, key, f"{where} [network]")
        check_input_file(path, f"the {key} file (network.{key} in {where})")
        sources[key] = path
    if "vtypes" not in sources:
        raise InputError(f"{where}: field network.vtypes missing; expected the vehicle types file (the ego's "
                         "type and a vTypeDistribution background)")
    for key in ("flat",):
        if key in net_cfg and not isinstance(net_cfg[key], bool):
            raise InputError(f"{where} [network]: field {key} = {net_cfg[key]!r}; expected true or false")
    check_override(net_cfg.get("max_grade_pct"), f"{where} [network]")
    route_cfg = tables["route"]
    if "file" in route_cfg:
        path = directory / _file_name(route_cfg, "file", f"{where} [route]")
        check_input_file(path, f"the route file (route.file in {where})")
        sources["route"] = path
    elif _strings(route_cfg, "via", f"{where} [route]", min_len=2) is None:
        raise InputError(f"{where}: field route.via missing or shorter than 2; expected the ego's "
                         "edges in driving order (or route.file)")
    signals = tables["signals"]
    for key in ("half_offset", "quarter_offset"):
        _strings(signals, key, f"{where} [signals]")
    if "cycle_time_s" in signals:
        _number(signals, "cycle_time_s", 90.0, f"{where} [signals]", lo=CYCLE_TIME_RANGE_S[0],
                hi=CYCLE_TIME_RANGE_S[1])
    traffic_cfg = tables["traffic"]
    defaults = TrafficParams()
    unknown = set(traffic_cfg) - set(TrafficParams.__dataclass_fields__)
    if unknown:
        raise InputError(f"{where} [traffic]: unknown field {sorted(unknown)[0]}; expected one of "
                         f"{', '.join(TrafficParams.__dataclass_fields__)}")
    traffic = TrafficParams(**{
        key: _number(traffic_cfg, key, getattr(defaults, key), f"{where} [traffic]",
                     strictly=key.endswith("_m"), hi=TRAFFIC_MAX[key.rsplit("_", 1)[-1]])
        for key in TrafficParams.__dataclass_fields__})
    if not traffic.insert_min_ahead_m < traffic.window_ahead_m:
        raise InputError(f"{where} [traffic]: field insert_min_ahead_m = {traffic.insert_min_ahead_m:g}; expected "
                         f"less than window_ahead_m = {traffic.window_ahead_m:g} (cars are inserted between them)")
    run_cfg = tables["run"]
    unknown = sorted(set(run_cfg) - {"step_length_s", "max_duration_s"})
    if unknown:
        raise InputError(f"{where} [run]: unknown field {unknown[0]}; expected step_length_s, max_duration_s")
    ego_cfg = tables["ego"]
    style = _ego_style(ego_cfg, f"{where} [ego]")
    vtype = ego_cfg.get("vtype", "ego")
    if not isinstance(vtype, str) or not vtype:
        raise InputError(f"{where} [ego]: field vtype = {vtype!r}; expected the id of a vType (a string)")
    from evtorque.pipeline.scenario.surface import plan_from_table

    surface = DRY_PLAN
    if "surface" in config:
        surface = plan_from_table(tables["surface"], where, directory, source="scenario")
        if "file" in tables["surface"]:
            sources["surface"] = directory / tables["surface"]["file"]
    return Scenario(
        name=name,
        directory=directory,
        config=config,
        traffic=traffic,
        step_length_s=_number(run_cfg, "step_length_s", 0.1, f"{where} [run]", strictly=True,
                              hi=STEP_LENGTH_MAX_S),
        max_duration_s=_number(run_cfg, "max_duration_s", 9000.0, f"{where} [run]", strictly=True,
                               hi=MAX_DURATION_MAX_S),
        ego_vtype=vtype,
        ego_style=style,
        depart_pos_m=_number(route_cfg, "depart_pos_m", 20.0, f"{where} [route]"),
        sources=sources,
        surface=surface,
    )


def ego_style_with(style: EgoStyle, cfg: dict, where: str) -> EgoStyle:
    """`style` with the fields a driver file's [ego] table sets (`vehicle.driver.load_driver_ego`),
    checked as a scenario's [ego] is (InputError naming `where` and the field)."""
    if "vtype" in cfg:
        raise InputError(f"{where}: field vtype: a driver sets how the ego drives, not its vType; expected one of "
                         f"{', '.join(EgoStyle.__dataclass_fields__)}")
    return _ego_style(cfg, where, base=style)


def _ego_style(cfg: dict, where: str, base: EgoStyle = EgoStyle()) -> EgoStyle:
    """[ego]: numbers, [low, high] ranges for the tuple fields; shares in 0..1 (fields not given keep
    `base`'s)."""
    if not isinstance(cfg, dict):
        raise InputError(f"{where}: expected a table")
    fields = EgoStyle.__dataclass_fields__
    unknown = sorted(set(cfg) - set(fields) - {"vtype"})
    if unknown:
        raise InputError(f"{where}: unknown field {unknown[0]}; expected one of vtype, {', '.join(fields)}")
    values = {}
    for name, fld in fields.items():
        default = getattr(base, name)
        if isinstance(fld.default, tuple):
            rng = cfg.get(name, list(default))
            if (not isinstance(rng, list) or len(rng) != 2
                    or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in rng)
                    or not 0 < rng[0] <= rng[1]):
                raise InputError(f"{where}: field {name} = {rng!r}; expected [low, high] with 0 < low <= high")
            values[name] = (float(rng[0]), float(rng[1]))
        else:
            values[name] = _number(cfg, name, default, where, strictly=name.endswith(("_mps2", "_max")),
                                   hi=_EGO_MAX.get(name.rsplit("_", 1)[-1], math.inf))
            if name.endswith("_share") and values[name] > 1.0:
                raise InputError(f"{where}: field {name} = {values[name]}; expected 0..1")
    return EgoStyle(**values)


# upper bounds of [ego] numbers by unit: 1.1 g (what tyres give), a factor of 2 on the limit
# and a driver's error at most 5 times the vType's
_EGO_MAX = {"mps2": 10.8, "m2ps3": 200.0, "mean": 2.0, "sd": 1.0, "max": 2.0, "factor": 5.0}
# vType attributes SUMO reads as numbers (the ones our files and users set); a value that is not
# one makes SUMO stop at start with "Process Error"
_VTYPE_NUMBERS = ("accel", "decel", "emergencyDecel", "apparentDecel", "sigma", "tau", "length", "minGap",
                  "maxSpeed", "desiredMaxSpeed", "speedDev", "width", "height", "probability",
                  "actionStepLength", "sigmaerror", "sigmagap", "sigmaleader", "tPersDrive", "tPersEstimate",
                  "treaction", "minGapLat", "maxSpeedLat", "lcAssertive", "lcSpeedGain", "lcKeepRight",
                  "lcStrategic", "lcCooperative", "lcPushy", "lcSublane", "delta", "stepping")
_VTYPE_POSITIVE = ("accel", "decel", "length", "maxSpeed")


def _check_vtypes(path: Path, ego_vtype: str) -> None:
    """The vehicle types file: the ego's vType and a vTypeDistribution "background" are there, and
    the numeric attributes are numbers (positive where SUMO needs it)."""
    root = _check_xml(path)
    types = {t.get("id"): t for t in root.iter("vType")}
    for t in root.iter("vType"):
        for key in _VTYPE_NUMBERS:
            value = t.get(key)
            if value is None:
                continue
            try:
                number = float(value)
            except ValueError:
                number = math.nan
            if not math.isfinite(number) or (key in _VTYPE_POSITIVE and number <= 0) or number < 0 and key != "apparentDecel":
                raise InputError(f"{path}: vType {t.get('id')!r} {key}={value!r}; expected a "
                                 f"{'positive ' if key in _VTYPE_POSITIVE else ''}number")
    if ego_vtype not in types:
        raise InputError(f"{path}: no vType {ego_vtype!r} (the [ego] vtype); expected one of "
                         f"{', '.join(sorted(k for k in types if k)) or 'none'}")
    if not any(d.get("id") == "background" for d in root.iter("vTypeDistribution")):
        raise InputError(f"{path}: no vTypeDistribution 'background'; expected the background traffic's types")


# --------------------------------------------------------------------------------------------
def _check_xml(path: Path) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as exc:
        line, col = exc.position
        raise InputError(f"{path}: malformed XML at line {line}, column {col}; expected "
                         "well-formed SUMO XML") from None


def sources_hash(scenario: Scenario) -> str:
    digest = hashlib.sha256()
    digest.update(f"build{BUILD_FORMAT}:{NETCONVERT_OPTIONS}:{sumo_version()}".encode())
    digest.update(json.dumps(scenario.config, sort_keys=True, default=str).encode())
    for key in sorted(scenario.sources):
        digest.update(key.encode())
        digest.update(scenario.sources[key].read_bytes())
    return digest.hexdigest()


@dataclass(frozen=True)
class BuiltScenario:
    scenario: Scenario
    net_path: Path
    route_info_path: Path
    sources_hash: str

    def route_info(self) -> dict:
        return json.loads(self.route_info_path.read_text())


def build_scenario(scenario: Scenario, *, force: bool = False) -> BuiltScenario:
    """Build the network and the ego route of `scenario` into `scenario.build_dir`.

    Reuses an existing build whose recorded source hash matches. Raises InputError on bad
    sources (malformed XML, netconvert errors, a route that does not close, unreachable edges,
    no elevation).
    """
    for key, path in scenario.sources.items():
        if path.suffix == ".xml" or path.name.endswith(".xml"):
            _check_xml(path)
    _check_vtypes(scenario.sources["vtypes"], scenario.ego_vtype)
    digest = sources_hash(scenario)
    build_dir = scenario.build_dir
    if not force and _built(build_dir, digest):
        _log.debug("scenario %s: build %s up to date (sources %s)", scenario.name, build_dir, digest[:12])
        if _build_leftovers(scenario.directory):
            with _building(scenario.directory, wait=False) as alone:
                if alone:
                    _remove_build_leftovers(scenario.directory)
        return BuiltScenario(scenario, build_dir / "net.net.xml", build_dir / "route.json", digest)
    with _building(scenario.directory):
        if not force and _built(build_dir, digest):  # another process built it meanwhile
            return BuiltScenario(scenario, build_dir / "net.net.xml", build_dir / "route.json", digest)
        _remove_build_leftovers(scenario.directory)
        _check_build_dir(build_dir)
        _log.debug("scenario %s: building the network (netconvert) into %s", scenario.name, build_dir)
        return _build(scenario, digest)


def _built(build_dir: Path, digest: str) -> bool:
    """Whether `build_dir` holds a build of the sources with this hash."""
    try:
        return json.loads((build_dir / "build.json").read_text()).get("sources_hash") == digest
    except (OSError, ValueError, AttributeError, RecursionError):  # a damaged stamp: build again
        return False


def _check_build_dir(build_dir: Path) -> None:
    """build/ may be replaced: missing, empty or an earlier build (its build.json); anything else is
    the user's and stays (InputError)."""
    if not os.path.lexists(build_dir):
        return
    if build_dir.is_symlink() or not build_dir.is_dir():
        raise InputError(f"{build_dir}: exists and is not a folder; expected the scenario's build folder, which "
                         "evtorque scenario build writes (move it away)")
    others = sorted(p.name for p in build_dir.iterdir())
    if others and not (build_dir / "build.json").is_file():
        raise InputError(f"{build_dir}: holds other files than a build (first: {others[0]}); expected the "
                         "scenario's build folder, which evtorque scenario build writes (move it away)")


# the working folders of a build: its new build/ and the one it replaces (from make_temp_dir / _build)
_BUILD_WORK = re.compile(r"\.build-[a-z0-9_]{8}|\.old-build-\d+")


def _build_leftovers(directory: Path) -> list[Path]:
    try:
        return [p for p in directory.iterdir() if _BUILD_WORK.fullmatch(p.name)]
    except OSError:
        return []


def _remove_build_leftovers(directory: Path) -> None:
    """What a build killed outright left (only while this process holds the scenario's build lock)."""
    for path in _build_leftovers(directory):
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)


@contextlib.contextmanager
def _building(directory: Path, *, wait: bool = True):
    """The scenario's build lock (flock on its folder): one build of a scenario at a time across
    processes, and leftovers of a killed build are known from a live build's folders. Yields
    whether the lock is held (always, with `wait`)."""
    import fcntl

    fd = os.open(directory, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except BlockingIOError:
            yield False
            return
        yield True
    finally:
        os.close(fd)


def _build(scenario: Scenario, digest: str) -> BuiltScenario:
    """netconvert, stitch, check and write build/ (through a temporary folder, renamed into place)."""
    build_dir = scenario.build_dir
    try:
        tmp = make_temp_dir(".build-", scenario.directory)
    except OSError as exc:
        raise InputError(f"{scenario.directory}: cannot write build/ ({exc.strerror}); expected a writable "
                         "scenario folder (or copy it somewhere writable and build there)") from None
    try:
        # with a road surface the network is built dry (dry.net.xml) and patched with its friction
        stem = "net" if scenario.surface.is_dry else DRY_NET_STEM
        net_path = tmp / f"{stem}.net.xml"
        if "net" in scenario.sources:  # an import's network, as the import wrote it
            shutil.copyfile(scenario.sources["net"], net_path)
        else:
            build_net(scenario, tmp, stem)
        from evtorque.pipeline.sumo.net import read_net, route_info_from_net, stitch_route  # sumolib: build only

        net = read_net(net_path)
        edges = stitch_route(scenario, net)
        info = route_info_from_net(scenario, net, edges)
        info["surface"] = _build_surface(scenario, info, net_path)
        (tmp / "route.json").write_text(json.dumps(info))
        sumo_files = write_scenario_files(tmp, scenario, info)
        (tmp / "build.json").write_text(json.dumps({
            "format": BUILD_FORMAT, "sources_hash": digest, "sumo_version": sumo_version(),
            "netconvert_options": list(NETCONVERT_OPTIONS), "route_edges": len(edges),
            "route_length_m": info["length_m"], "sumo_files": sumo_files}, indent=2))
        old = None
        if os.path.lexists(build_dir):
            old = build_dir.with_name(f".old-build-{os.getpid()}")
            build_dir.replace(old)
        tmp.replace(build_dir)
        if old is not None:  # a folder (_check_build_dir); what stays is removed by the next build
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return BuiltScenario(scenario, build_dir / "net.net.xml", build_dir / "route.json", digest)


def _build_surface(scenario: Scenario, info: dict, net_path: Path) -> dict:
    """The scenario's surface along its route (stretches checked against the route), and the lanes'
    friction in the built network: netconvert's edge patch over the dry network `net_path`
    (`pipeline.sumo.netconvert.patch_friction`: build/net.net.xml); a dry lap leaves the network
    as netconvert wrote it."""
    from evtorque.pipeline.scenario.surface import edge_friction, surface_profile

    where = str(scenario.directory / "scenario.toml")
    if scenario.sources.get("surface"):
        where = str(scenario.sources["surface"])
    profile = surface_profile(scenario.surface, info, where)
    if not scenario.surface.is_dry:
        patch_friction(net_path, net_path.parent, edge_friction(profile, info), scenario.surface.lap_friction,
                       where)
    return {"plan": scenario.surface.as_dict(), "profile": profile}
