"""Batch files: a TOML list of jobs, expanded into named jobs and ordered as a dependency graph.

A batch file has an optional ``[batch]`` table and one ``[[job]]`` table per entry::

    [batch]
    out = "runs/laps"            # output folder, relative to this file (default: <stem>_out)
    vehicle = "leaf_2011"        # default vehicle of every job (default: leaf_2011)

    [[job]]
    kind = "generate"            # scenarios x seeds x vehicles -> one job each
    name = "lap"                 # jobs lap/<scenario>/seed=<n> (+ /<vehicle> if several)
    scenarios = ["rwd_loop"]     # built-in names or folders relative to this file
    seeds = [0, 1]               # an integer, a list, or {first = 0, count = 8}
    vehicles = ["leaf_2011"]     # optional: names or .toml files
    duration_s = 600             # optional: stop the lap early
    regen = false                # optional: regenerative braking
    plots = false                # optional: the dataset figures
    fill_gaps = "cov"            # optional: a coverage job (or a coverage.json file)
    rounds = 3                   # optional, with fill_gaps: gap filling in rounds; the job's
                                 # dataset is then every round's manoeuvre stretches
    target_pct = 90              # optional, with rounds: stop at this drivable-bin coverage
    surface = "snow"             # optional: the whole lap's road surface (dry, wet, snow, ice, a peak
                                 # friction or a surface file relative to this file), as --surface

    [[job]]
    kind = "cycle"               # cycles x seeds x vehicles (seeds, vehicles, regen, plots)
    name = "artemis"
    cycles = ["artemis-motorway130", "measured.csv"]
    csv = {speed_column = "v"}   # optional, for .csv cycles: options of load_cycle_csv

    [[job]]
    kind = "coverage"
    name = "cov"
    data = ["lap", "artemis/*"]          # job names, entry names, globs or .parquet files
    vehicle = "leaf_2011"                # optional: whose reachable region
    options = {pedal_bin_pct = 5.0}      # optional: keywords of pipeline.coverage.analysis.coverage

    [[job]]
    kind = "train"
    name = "model"
    data = ["lap"]                       # the training datasets
    val = ["artemis"]                    # optional: validation (choose among restarts, stop early)
    test = ["artemis-motorway150"]       # optional: held out, only reported
    options = {units = 10}               # optional: keywords of pipeline.jobs.identify.train
                                         # (inputs = [..., "road_friction"]: a model of slippery roads)

    [[job]]
    kind = "evaluate"
    name = "eval"
    model = "model"              # a train job (or a model folder)
    data = ["artemis"]
    figures = true               # optional

Keys are spelled as the command line spells the same option, with ``_`` for ``-`` (``data``
is ``--data``, ``duration_s`` is ``--duration-s``, ``fill_gaps`` is ``--fill-gaps``); lists
that expand into several jobs are plural (``scenarios``, ``cycles``, ``seeds``, ``vehicles``).
The older ``train = [...]`` (train jobs) and ``datasets = [...]`` (coverage, evaluate) are
read as ``data`` with a deprecation note (`Batch.notes`).

A reference matches a job by its full name, by the name of the entry that made it, or as a
glob (``fnmatch``) over full names; a glob takes only the jobs of the kinds that fit (datasets:
generate and cycle jobs). Every error is an :class:`InputError` whose one line names the batch
file, the job and the field.
"""

from __future__ import annotations

import dataclasses
import fnmatch
import hashlib
import inspect
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.limits import BATCH_JOBS_MAX, SEED_MAX, check_duration
from evtorque.pipeline.outputs import slug
from evtorque.vehicle.parameters import DEFAULT_VEHICLE

KINDS = ("generate", "cycle", "coverage", "train", "evaluate")
DATASET_KINDS = ("generate", "cycle")
_ENTRY_NAME = re.compile(r"^[A-Za-z0-9_.-]+$")
_COMMON = {"kind", "name"}
_KEYS = {
    "generate": _COMMON | {"scenarios", "seeds", "vehicles", "duration_s", "regen", "plots", "fill_gaps", "rounds",
                           "target_pct", "surface"},
    "cycle": _COMMON | {"cycles", "seeds", "vehicles", "regen", "plots", "csv"},
    "coverage": _COMMON | {"data", "vehicle", "options"},
    "train": _COMMON | {"data", "val", "test", "options"},
    "evaluate": _COMMON | {"model", "data", "figures"},
}
_REQUIRED = {"generate": ("scenarios",), "cycle": ("cycles",), "coverage": ("data",),
             "train": ("data",), "evaluate": ("model", "data")}
# older spellings: kind -> {old key: key}; read with a deprecation note
_DEPRECATED = {"coverage": {"datasets": "data"}, "train": {"train": "data"}, "evaluate": {"datasets": "data"}}


@dataclass(frozen=True)
class Ref:
    """One input of a job: another job's output (``job``) or a file or folder (``path``)."""

    role: str  # datasets, train, val, model, fill_gaps
    job: str | None = None
    path: str | None = None


@dataclass(frozen=True)
class Job:
    """One job of a batch, after expansion: its parameters and its inputs."""

    name: str
    kind: str
    entry: str  # the [[job]] entry's name
    index: int  # position of the entry in the file (0-based), for messages
    params: dict  # parameters as written (they enter the job key); JSON values
    args: dict = field(default_factory=dict)  # the same, resolved for the call (absolute paths)
    refs: tuple[Ref, ...] = ()

    @property
    def deps(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys(r.job for r in self.refs if r.job is not None))

    @property
    def slug(self) -> str:
        return slug(self.name, empty="job")


@dataclass(frozen=True)
class Batch:
    """A loaded batch file: jobs in file order and in dependency order."""

    path: Path
    out_dir: Path
    jobs: dict[str, Job]
    order: tuple[str, ...]
    sha256: str
    vehicle: str | None = None
    notes: tuple[str, ...] = ()  # deprecation notes: old spellings the file used
    inputs: tuple[str, ...] = ()  # the files and folders the jobs read (the batch file first)
    out_given: str | None = None  # [batch] out as written


def load_batch(batch_toml: str | Path) -> Batch:
    """Read, expand and check a batch file.

    Returns
    -------
    Batch
        Jobs keyed by full name in file order, and ``order``: every job after the jobs it
        depends on.

    Raises
    ------
    InputError
        The file is missing or not TOML, a key is unknown or has the wrong type, two jobs share
        a name, a reference matches no job (or a job of the wrong kind), the dependencies form a
        cycle, or an input a job reads is not what it takes (a scenario, cycle, vehicle, surface,
        dataset, model or coverage file, the options of a coverage or train job): every job's
        inputs are checked here, before any job runs. The message names the batch file and the job.
    """
    path = Path(batch_toml).resolve()
    if not path.is_file():
        raise InputError(f"{batch_toml}: no such batch file; expected a TOML file with [[job]] tables")
    raw = path.read_bytes()
    try:
        doc = tomllib.loads(raw.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: not valid TOML ({exc}); expected a batch file with [[job]] tables") from None
    except RecursionError:  # tomllib's parser recurses into nested arrays and tables
        raise InputError(f"{path}: not readable TOML (nested too deeply); expected a batch file with [[job]] "
                         "tables") from None
    unknown = sorted(set(doc) - {"batch", "job"})
    if unknown:
        raise InputError(f"{path}: top-level key {unknown[0]!r} unknown; expected [batch] and [[job]] tables")
    head = doc.get("batch", {})
    if not isinstance(head, dict):
        raise InputError(f"{path}: batch must be a table; expected [batch] with out, vehicle")
    bad = sorted(set(head) - {"out", "vehicle"})
    if bad:
        raise InputError(f"{path}: [batch] key {bad[0]!r} unknown; expected out, vehicle")
    where = _Where(path)
    vehicle = _opt_str(head, "vehicle", f"{path}: [batch]")
    out = _opt_str(head, "out", f"{path}: [batch]")
    out_dir = (path.parent / out) if out else path.parent / f"{path.stem}_out"
    entries = doc.get("job", [])
    if not isinstance(entries, list) or not entries or not all(isinstance(e, dict) for e in entries):
        raise InputError(f"{path}: no [[job]] tables; expected at least one job")

    jobs: dict[str, Job] = {}
    pending_refs: list[tuple[Job, dict]] = []
    entry_names: dict[str, int] = {}
    notes: list[str] = []
    for index, entry in enumerate(entries):
        ctx = where.entry(index, entry)
        kind = entry.get("kind")
        if kind not in KINDS:
            raise InputError(f"{ctx}: kind = {kind!r}; expected one of {', '.join(KINDS)}")
        entry = _respell(entry, kind, ctx, notes)
        name = entry.get("name")
        if not isinstance(name, str) or not _ENTRY_NAME.match(name):
            raise InputError(f"{ctx}: name = {name!r}; expected letters, digits, '_', '-' or '.'")
        if name in entry_names:
            raise InputError(f"{ctx}: name {name!r} already used by job[{entry_names[name]}]; "
                             "expected unique names")
        entry_names[name] = index
        extra = sorted(set(entry) - _KEYS[kind])
        if extra:
            raise InputError(f"{ctx}: key {extra[0]!r} unknown for kind {kind!r}; expected one of "
                             f"{', '.join(sorted(_KEYS[kind]))}")
        for key in _REQUIRED[kind]:
            if key not in entry:
                raise InputError(f"{ctx}: key {key!r} missing; expected it for kind {kind!r}")
        for job, refs in _expand(kind, name, index, entry, ctx, path.parent, vehicle):
            if len(jobs) >= BATCH_JOBS_MAX:
                raise InputError(f"{ctx}: more than {BATCH_JOBS_MAX} jobs in the batch; expected at most "
                                 f"{BATCH_JOBS_MAX} (pipeline.limits; split it into several batches)")
            if job.name in jobs:
                raise InputError(f"{ctx}: job name {job.name!r} made twice; expected unique "
                                 "scenarios, cycles, seeds and vehicles")
            jobs[job.name] = job
            pending_refs.append((job, refs))

    slugs: dict[str, str] = {}
    for name in jobs:
        other = slugs.setdefault(slug(name, empty="job"), name)
        if other != name:
            raise InputError(f"{path}: jobs {other!r} and {name!r} map to the same folder name "
                             f"{slug(name, empty='job')!r}; expected names that differ in letters or digits")
    for job, refs in pending_refs:
        jobs[job.name] = dataclasses.replace(job, refs=_resolve_refs(job, refs, jobs, where, path.parent))
    order = _topological(jobs, where)
    return Batch(path=path, out_dir=out_dir.resolve(), jobs=jobs, order=order,
                 sha256=hashlib.sha256(raw).hexdigest(), vehicle=vehicle, notes=tuple(notes),
                 inputs=(str(path), *_input_files(jobs)), out_given=out)


def _input_files(jobs: dict[str, Job]) -> list[str]:
    """The files and folders the jobs read (scenario folders, cycle CSVs, vehicle and surface files,
    datasets, models and coverage files named by path): a batch folder may not hold them."""
    found: dict[str, None] = {}
    for job in jobs.values():
        for key in ("scenario", "cycle", "vehicle", "surface"):
            value = job.args.get(key)
            if isinstance(value, str) and Path(value).is_absolute():
                found[value] = None
        found.update((r.path, None) for r in job.refs if r.path is not None)
    return list(found)


def _respell(entry: dict, kind: str, ctx: str, notes: list[str]) -> dict:
    """The entry with older key spellings read as today's (a note for each)."""
    entry = dict(entry)
    for old, new in _DEPRECATED.get(kind, {}).items():
        if old in entry:
            if new in entry:
                raise InputError(f"{ctx}: both {old!r} and {new!r}; expected {new!r} only ({old!r} is its "
                                 "older spelling)")
            entry[new] = entry.pop(old)
            notes.append(f"{ctx}: key {old!r} is deprecated; write {new!r}")
    return entry


class _Where:
    """Message prefixes: ``<file>: job[3] 'lap'``."""

    def __init__(self, path: Path):
        self.path = path

    def entry(self, index: int, entry: dict) -> str:
        name = entry.get("name")
        return f"{self.path}: job[{index}]" + (f" {name!r}" if isinstance(name, str) else "")

    def job(self, job: Job) -> str:
        return f"{self.path}: job[{job.index}] {job.name!r}"


def _opt_str(table: dict, key: str, ctx: str) -> str | None:
    value = table.get(key)
    if value is not None and (not isinstance(value, str) or not value):
        raise InputError(f"{ctx}: {key} = {value!r}; expected a non-empty string")
    return value


def _str_list(entry: dict, key: str, ctx: str, default=None) -> list[str]:
    value = entry.get(key, default)
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list) or not items or not all(isinstance(v, str) and v for v in items):
        raise InputError(f"{ctx}: {key} = {value!r}; expected a string or a non-empty list of strings")
    if len(set(items)) != len(items):
        raise InputError(f"{ctx}: {key} = {value!r} lists a value twice; expected distinct values")
    return items


def _seeds(entry: dict, ctx: str) -> list[int]:
    value = entry.get("seeds", 0)
    if isinstance(value, dict):
        first, count = value.get("first", 0), value.get("count")
        if set(value) - {"first", "count"} or not (_is_int(first) and 0 <= first <= SEED_MAX) \
                or not (_is_int(count) and 1 <= count <= BATCH_JOBS_MAX and first + count - 1 <= SEED_MAX):
            raise InputError(f"{ctx}: seeds = {value!r}; expected {{first = N, count = M}} with 1 <= M <= "
                             f"{BATCH_JOBS_MAX} (pipeline.limits) and seeds up to {SEED_MAX}")
        return list(range(first, first + count))
    items = [value] if _is_int(value) else value
    if not isinstance(items, list) or not items or len(items) > BATCH_JOBS_MAX \
            or not all(_is_int(v) and 0 <= v <= SEED_MAX for v in items):
        raise InputError(f"{ctx}: seeds = {value!r}; expected an integer in 0..{SEED_MAX}, a list of at most "
                         f"{BATCH_JOBS_MAX} of them or {{first = N, count = M}}")
    if len(set(items)) != len(items):
        raise InputError(f"{ctx}: seeds = {value!r} lists a seed twice; expected distinct seeds")
    return [int(v) for v in items]


def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _rounds(entry: dict, ctx: str) -> dict:
    """A generate entry's ``rounds`` and ``target_pct`` (gap filling in rounds), checked."""
    from evtorque.pipeline.jobs.generate import MAX_ROUNDS

    if "rounds" not in entry and "target_pct" not in entry:
        return {}
    if "fill_gaps" not in entry:
        key = "rounds" if "rounds" in entry else "target_pct"
        raise InputError(f"{ctx}: {key} without fill_gaps; expected fill_gaps = a coverage job or coverage.json")
    rounds = entry.get("rounds", 1)
    if not _is_int(rounds) or not 1 <= rounds <= MAX_ROUNDS:
        raise InputError(f"{ctx}: rounds = {rounds!r}; expected a whole number of rounds, 1..{MAX_ROUNDS}")
    target = entry.get("target_pct")
    if target is not None and (isinstance(target, bool) or not isinstance(target, (int, float))
                               or not 0.0 < target <= 100.0):
        raise InputError(f"{ctx}: target_pct = {target!r}; expected a coverage in (0, 100] %")
    return {"rounds": rounds, "target_pct": None if target is None else float(target)}


def _flag(entry: dict, key: str, ctx: str, default: bool) -> bool:
    value = entry.get(key, default)
    if not isinstance(value, bool):
        raise InputError(f"{ctx}: {key} = {value!r}; expected true or false")
    return value


def _table(entry: dict, key: str, ctx: str, allowed: set[str]) -> dict:
    value = entry.get(key, {})
    if not isinstance(value, dict):
        raise InputError(f"{ctx}: {key} = {value!r}; expected a table")
    extra = sorted(set(value) - allowed)
    if extra:
        raise InputError(f"{ctx}: {key}.{extra[0]} unknown; expected one of {', '.join(sorted(allowed))}")
    return dict(value)


def _local_path(base: Path, text: str) -> str:
    """A path relative to the batch file, made absolute (names are left alone by the caller)."""
    return str((base / text).resolve())


def _vehicle_arg(base: Path, text: str) -> str:
    return _local_path(base, text) if text.endswith(".toml") or "/" in text else text


def _label(text: str) -> str:
    """The part of a job name that a scenario, cycle or vehicle gives: its name, file stem or folder."""
    if text.endswith((".csv", ".toml")):
        return Path(text).stem
    return Path(text).name if "/" in text else text


def _keywords(func, drop=()) -> set[str]:
    return {n for n, p in inspect.signature(func).parameters.items()
            if p.kind is inspect.Parameter.KEYWORD_ONLY and n not in drop}


# --------------------------------------------------------------------------------------------
def _expand(kind, name, index, entry, ctx, base: Path, default_vehicle):
    """Jobs of one entry, each with its raw references {role: [pattern, ...]}."""
    if kind in DATASET_KINDS:
        vehicles = _str_list(entry, "vehicles", ctx, default=default_vehicle or DEFAULT_VEHICLE)
        for vehicle in vehicles:
            _check_vehicle(base, vehicle, f"{ctx}: vehicles")
        seeds = _seeds(entry, ctx)
        common = {"regen": _flag(entry, "regen", ctx, False), "plots": _flag(entry, "plots", ctx, False)}
        refs = {}
        if kind == "generate":
            items = _str_list(entry, "scenarios", ctx)
            common["duration_s"] = check_duration(entry.get("duration_s"), f"{ctx}: duration_s")
            surface_arg = None
            if "surface" in entry:
                common["surface"], surface_arg = _surface(entry["surface"], ctx, base)
            if "fill_gaps" in entry:
                refs["fill_gaps"] = _str_list(entry, "fill_gaps", ctx)
                if len(refs["fill_gaps"]) != 1:
                    raise InputError(f"{ctx}: fill_gaps = {entry['fill_gaps']!r}; expected one coverage "
                                     "job or one coverage.json")
            common.update(_rounds(entry, ctx))
        else:
            items = _str_list(entry, "cycles", ctx)
            from evtorque.pipeline.cycles.csv_file import load_cycle_csv

            common["csv"] = _table(entry, "csv", ctx, _keywords(load_cycle_csv))
            builtin = [c for c in items if not c.endswith(".csv")]
            if common["csv"] and builtin:
                raise InputError(f"{ctx}: csv options with the built-in cycle {builtin[0]!r}; expected csv "
                                 "options only for .csv cycles (put built-in cycles in another job)")
            files = [c for c in items if c.endswith(".csv")]
            if "seeds" in entry and files:  # a seed changes only the Artemis-style generator
                raise InputError(f"{ctx}: seeds with the cycle file {files[0]!r}; expected seeds only for the "
                                 "built-in cycles (put the CSV files in another job)")
        for item in items:
            is_path = kind == "cycle" and item.endswith(".csv") or kind == "generate" and (base / item).is_dir()
            source = _local_path(base, item) if is_path else item
            _check_source(kind, source, common.get("csv"), ctx)
            for seed in seeds:
                for vehicle in vehicles:
                    job_name = f"{name}/{_label(item)}/seed={seed}"
                    if len(vehicles) > 1:
                        job_name += f"/{_label(vehicle)}"
                    key = "cycle" if kind == "cycle" else "scenario"
                    params = {key: item, "seed": seed, "vehicle": vehicle, **common}
                    args = {**params, key: source, "vehicle": _vehicle_arg(base, vehicle)}
                    if kind == "cycle" and is_path:
                        args["seed"] = None  # a CSV cycle takes no seed (its job and dataset say seed 0)
                    if "surface" in params:
                        args["surface"] = surface_arg
                    yield Job(job_name, kind, name, index, params, args), refs
        return
    if kind == "coverage":
        from evtorque.pipeline.coverage.analysis import coverage

        from evtorque.pipeline.coverage.analysis import check_coverage_options

        options = _table(entry, "options", ctx, _keywords(coverage, drop={"vehicle", "overwrite"}))
        vehicle = entry.get("vehicle", default_vehicle or DEFAULT_VEHICLE)
        if not isinstance(vehicle, str) or not vehicle:
            raise InputError(f"{ctx}: vehicle = {vehicle!r}; expected a vehicle name or .toml file")
        _check_vehicle(base, vehicle, f"{ctx}: vehicle")
        try:
            check_coverage_options(**options, vehicle=_vehicle_arg(base, vehicle))
        except InputError as exc:
            raise InputError(f"{ctx}: options: {exc}") from None
        params = {"vehicle": vehicle, "options": options}
        args = {**params, "vehicle": _vehicle_arg(base, vehicle)}
        yield Job(name, kind, name, index, params, args), {"datasets": _str_list(entry, "data", ctx)}
    elif kind == "train":
        from evtorque.pipeline.jobs.identify import TRAIN_OPTIONS as allowed
        from evtorque.pipeline.jobs.identify import check_train_options

        params = {"options": _table(entry, "options", ctx, allowed)}
        try:
            check_train_options(params["options"])
        except InputError as exc:
            raise InputError(f"{ctx}: options: {exc}") from None
        refs = {"train": _str_list(entry, "data", ctx)}
        for key in ("val", "test"):
            if key in entry:
                refs[key] = _str_list(entry, key, ctx)
        yield Job(name, kind, name, index, params, dict(params)), refs
    else:  # evaluate
        model = _str_list(entry, "model", ctx)
        if len(model) != 1:
            raise InputError(f"{ctx}: model = {entry['model']!r}; expected one train job or model folder")
        params = {"figures": _flag(entry, "figures", ctx, True)}
        refs = {"model": model, "datasets": _str_list(entry, "data", ctx)}
        yield Job(name, kind, name, index, params, dict(params)), refs


def _check_vehicle(base: Path, vehicle: str, ctx: str) -> None:
    """A job's vehicle loads (a name in vehicle/params or a TOML file relative to the batch file)."""
    from evtorque.vehicle.parameters import load_vehicle_params

    try:
        load_vehicle_params(_vehicle_arg(base, vehicle))
    except ValueError as exc:  # InputError, VehicleParamsError
        raise InputError(f"{ctx}: {' '.join(str(exc).split())}") from None


def _check_source(kind: str, source: str, csv: dict | None, ctx: str) -> None:
    """A generate job's scenario (a built-in name or a scenario folder, its scenario.toml read and
    checked) or a cycle job's cycle (a built-in name, or a CSV file read with its csv options)."""
    from evtorque.pipeline.cycles import CYCLE_NAMES, load_cycle_csv
    from evtorque.pipeline.scenario.model import resolve_scenario

    try:
        if kind == "generate":
            resolve_scenario(source)
        elif source.endswith(".csv"):
            load_cycle_csv(source, **(csv or {}))
        elif source not in CYCLE_NAMES:
            raise InputError(f"{source!r} is not a built-in cycle; expected one of {', '.join(CYCLE_NAMES)} "
                             "or a .csv file")
    except InputError as exc:
        key = "scenarios" if kind == "generate" else "cycles"
        raise InputError(f"{ctx}: {key}: {exc}") from None


def _surface(value, ctx: str, base: Path):
    """A generate job's surface: (as written, the argument of generate): a name or a number, or a
    surface file relative to the batch file (read and checked here)."""
    from evtorque.pipeline.scenario.surface import surface_option

    if isinstance(value, str) and (value.endswith(".toml") or "/" in value):
        path = _local_path(base, value)
        try:
            surface_option(path)
        except InputError as exc:
            raise InputError(f"{ctx}: surface: {exc}") from None
        return value, path
    try:
        surface_option(value)
    except InputError as exc:
        raise InputError(f"{ctx}: {str(exc).replace('--surface: ', '')}") from None
    return value, value


def _match(pattern: str, jobs: dict[str, Job]) -> list[str]:
    return [n for n, j in jobs.items() if n == pattern or j.entry == pattern or fnmatch.fnmatchcase(n, pattern)]


_ROLE_KINDS = {"datasets": DATASET_KINDS, "train": DATASET_KINDS, "val": DATASET_KINDS, "test": DATASET_KINDS,
               "model": ("train",), "fill_gaps": ("coverage",)}
_ROLE_KEY = {"datasets": "data", "train": "data"}  # the batch file's key of a role (messages)
_ROLE_FILES = {"datasets": ".parquet", "train": ".parquet", "val": ".parquet", "test": ".parquet",
               "fill_gaps": ".json"}


def _resolve_refs(job: Job, refs: dict, jobs: dict[str, Job], where: _Where, base: Path) -> tuple[Ref, ...]:
    out: list[Ref] = []
    for role, patterns in refs.items():
        kinds, key = _ROLE_KINDS[role], _ROLE_KEY.get(role, role)
        for pattern in patterns:
            suffix = _ROLE_FILES.get(role)
            if suffix and pattern.endswith(suffix) or role == "model" and not _match(pattern, jobs) \
                    and (base / pattern).is_dir():
                target = (base / pattern).resolve()
                if not target.exists():
                    raise InputError(f"{where.job(job)}: {key} file {pattern!r} not found (looked in "
                                     f"{target.parent}); expected an existing file")
                _check_input(role, target, f"{where.job(job)}: {key}")
                out.append(Ref(role, path=str(target)))
                continue
            names = [n for n in _match(pattern, jobs) if n != job.name]
            if any(c in pattern for c in "*?["):  # a glob takes the jobs of the kinds that fit
                names = [n for n in names if jobs[n].kind in kinds]
            if not names:
                raise InputError(f"{where.job(job)}: {key} reference {pattern!r} matches no "
                                 f"{' or '.join(kinds)} job; expected a job name, entry name or glob over "
                                 f"{', '.join(list(jobs)[:6])}" + (", ..." if len(jobs) > 6 else ""))
            wrong = [n for n in names if jobs[n].kind not in kinds]
            if wrong:
                raise InputError(f"{where.job(job)}: {key} reference {pattern!r} matches {wrong[0]!r} "
                                 f"of kind {jobs[wrong[0]].kind!r}; expected jobs of kind {' or '.join(kinds)}")
            if role in ("model", "fill_gaps") and len(names) != 1:
                raise InputError(f"{where.job(job)}: {key} reference {pattern!r} matches {len(names)} "
                                 "jobs; expected exactly one")
            out.extend(Ref(role, job=n) for n in names)
    unique = list(dict.fromkeys(out))
    return tuple(unique)


def _check_input(role: str, target: Path, ctx: str) -> None:
    """A file or folder a job reads by path is what the job takes: a dataset file, a coverage.json
    of evtorque coverage, a model folder of evtorque train."""
    from evtorque.pipeline.batch.jobs import model_hash
    from evtorque.pipeline.coverage.gapfill import load_coverage_doc
    from evtorque.pipeline.dataset.io import dataset_schema

    try:
        if role == "model":
            model_hash(target)
        elif role == "fill_gaps":
            load_coverage_doc(target)
        else:
            dataset_schema(target)
    except InputError as exc:
        raise InputError(f"{ctx}: {exc}") from None


def _topological(jobs: dict[str, Job], where: _Where) -> tuple[str, ...]:
    """Jobs after their dependencies (file order among equals); a cycle is an InputError."""
    done: dict[str, bool] = {}  # False: on the current path, True: placed
    order: list[str] = []

    def visit(name: str, path: list[str]) -> None:
        state = done.get(name)
        if state is True:
            return
        if state is False:
            loop = path[path.index(name):] + [name]
            raise InputError(f"{where.job(jobs[name])}: depends on itself through "
                             f"{' -> '.join(loop)}; expected jobs without circular dependencies")
        done[name] = False
        for dep in jobs[name].deps:
            visit(dep, path + [name])
        done[name] = True
        order.append(name)

    for name in jobs:
        visit(name, [])
    return tuple(order)
