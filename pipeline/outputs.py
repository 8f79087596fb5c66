"""Output folders and Parquet tables that are never left half-written.

`check_output_dir` is the one rule for every command's output folder (new, empty or an earlier
output of the same command, which is replaced as a whole; anything else only with overwrite).
`staged_output(out_dir, kind)` yields a hidden staging folder inside the output folder; on success
its files replace the folder's content (rename is atomic on one file system), on any exception
the staging folder is removed and the earlier content stays; `replacing_output` does the same for
a job that writes its folder stage by stage.
`write_table` writes a Parquet file whose key-value metadata records what made it, including a
content hash over the column data and one per column (`pipeline.integrity`, which readers check),
so the same inputs give the same bytes.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import json
import os
import re
import shutil
import signal
import tempfile
import threading
import time
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.integrity import COLUMN_HASHES_KEY, column_hashes, content_hash


def evtorque_version() -> str:
    try:
        return version("evtorque")
    except PackageNotFoundError:
        return "0+unknown"


# ---- output folders -------------------------------------------------------------------------
# The one rule for every command's --out: a folder that is new, empty, or an earlier output of the
# same kind of command is written, and an earlier output is replaced as a whole (nothing of it
# stays beside the new files); a folder that holds anything else is refused unless `overwrite`
# (--overwrite), which replaces it as a whole too. An earlier output is recognised by the JSON
# summary that command writes and one key only it has. A batch folder is a workspace the batch
# resumes into (never replaced as a whole): known by its manifest, and no --overwrite.
OUTPUT_MARKERS: dict[str, tuple[str, str]] = {
    "dataset": ("summary.json", "samples"),  # generate and cycle
    "rounds": ("summary.json", "rounds_done"),  # generate --rounds
    "coverage": ("coverage.json", "reachable_bins"),
    "train": ("metrics.json", "best_check"),
    "evaluate": ("metrics.json", "model_dir"),
    "realism": ("realism.json", "realism"),
    "import": ("import.json", "osm_sha256"),
    "new": ("scenario.toml", "generator"),  # a procedural scenario folder ([generator] table)
    "run": ("run.json", "report"),
    "logs": ("logs.json", "logs_imported"),
    "calibrate": ("calibration.json", "calibration"),
    "replay": ("metrics.json", "replay"),
    "dyno": ("dyno.json", "dyno_runs"),
    "batch": ("manifest.json", "batch_sha256"),
}
_NO_OVERWRITE = {"batch"}  # kinds whose command has no --overwrite
# Hidden working folders of a run inside its output folder. A run killed outright (SIGKILL, a
# power cut) leaves them; the next run that checks the folder repairs it (`_repair`):
_STAGING = ".staging-"  # the new files, before they are moved into place: removed
_ASIDE = ".aside-"  # the earlier output, being set aside: its files are put back beside the rest
_PREVIOUS = ".previous-"  # the whole earlier output, set aside: the visible files are the new run's
# (half-written): they are removed and the earlier output is put back
_DISCARD = ".discard-"  # an earlier output the new one has replaced, or a failed run's files: removed
_PROBE = ".evtorque-probe-"  # check_writable's probe folder: removed (empty)
# their names: a prefix and tempfile's eight random letters, digits or underscores
_WORK = re.compile("(" + "|".join(re.escape(p) for p in (_STAGING, _ASIDE, _PREVIOUS, _DISCARD, _PROBE))
                   + r")[a-z0-9_]{8}")
_LOCK_WAIT_S = 10.0  # how long a run waits for another one's repair of the folder to end


def earlier_output(out_dir: Path, kind: str) -> bool:
    """Whether `out_dir` holds an earlier output of `kind` (its summary file with its key)."""
    name, key = OUTPUT_MARKERS[kind]
    path = Path(out_dir) / name
    if not path.is_file():
        return False
    try:
        text = path.read_text()
        if name.endswith(".toml"):
            import tomllib

            doc = tomllib.loads(text)
        else:
            doc = json.loads(text)
    except (OSError, UnicodeDecodeError, ValueError, RecursionError):  # not a summary of ours
        return False
    return isinstance(doc, dict) and key in doc


def _visible(out_dir: Path) -> list[Path]:
    return sorted(p for p in out_dir.iterdir() if not _is_work(p))


def _is_work(path: Path, *prefixes: str) -> bool:
    """Whether `path` is a run's working folder (of one of `prefixes`, default any)."""
    found = _WORK.fullmatch(path.name)
    return bool(found) and (not prefixes or found.group(1) in prefixes)


def check_output_dir(out_dir, kind: str, *, overwrite: bool = False, inputs=()) -> Path:
    """`out_dir` as a Path once it may be written (the rule above); InputError naming it otherwise.

    Called by every job before its long work, and again by `staged_output`. `inputs`: files
    the job reads; an output folder that holds one of them is refused (replacing it would delete
    the input). The nearest existing folder up the path must let us create a folder in it. What a
    run killed outright left in the folder is repaired first (`_repair`: an earlier output it had
    set aside is put back, its half-written files are removed).
    """
    if kind not in OUTPUT_MARKERS:
        raise ValueError(f"kind: {kind!r}; expected one of {', '.join(OUTPUT_MARKERS)}")
    text = os.fspath(out_dir) if isinstance(out_dir, (str, os.PathLike)) else None
    if not text or not text.strip():
        raise InputError(f"output folder {out_dir!r}: empty; expected the path of a folder for the outputs")
    out = Path(text)
    full = _resolve_output(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: exists and is not a folder; expected an output folder")
    cwd = Path.cwd().resolve()
    home = Path(os.path.expanduser("~")).resolve()
    protected = {cwd, *cwd.parents, home, *home.parents}
    if full in protected:
        raise InputError(f"{out}: is the current folder, the home folder or one above them; expected "
                         "a folder of its own for the outputs")
    check_not_builtin(out, full)
    for item in inputs:
        p = Path(item).resolve()
        if p == full or full in p.parents:
            raise InputError(f"{out}: holds the input {item}; expected an output folder apart from the "
                             "inputs (replacing it would delete them)")
    if out.is_dir():
        try:
            _repair(out)
            others = _visible(out)
        except OSError as exc:
            raise InputError(f"{out}: cannot be read ({exc.strerror}); expected a writable output folder") from None
        if others and not overwrite and not earlier_output(out, kind):
            hint = "" if kind in _NO_OVERWRITE else " (--overwrite replaces it as a whole)"
            raise InputError(f"{out}: holds other files (first: {others[0].name}); expected a new or "
                             f"empty folder or an earlier {kind} output{hint}")
    check_writable(out)
    return out


def _resolve_output(out: Path) -> Path:
    """`out` made absolute with its links followed; InputError for a link that leads nowhere (a
    dangling link, a loop) on the way, which no folder could be made through."""
    path = out.absolute()
    for part in [path, *path.parents]:
        if os.path.lexists(part) and not os.path.exists(part):
            if not os.path.islink(part):  # not a link: a loop further up, found below
                continue
            target = os.readlink(part)
            try:
                os.stat(part)
                why = "which does not exist"
            except OSError as exc:
                why = "which loops back on itself" if exc.errno == errno.ELOOP else "which does not exist"
            raise InputError(f"{out}: {'the path holds ' + str(part) + ', ' if part != path else ''}a symbolic "
                             f"link to {target}, {why}; expected an output folder or a new path")
    try:
        return out.resolve()
    except (OSError, RuntimeError) as exc:  # RuntimeError: a symlink loop (Python 3.11)
        raise InputError(f"{out}: cannot be resolved ({exc}); expected an output folder path without a "
                         "symbolic link loop") from None


def builtin_scenario_dirs() -> list[Path]:
    """The built-in scenario folders (sumo_scenarios/<name>/ with a scenario.toml) and, for an
    installed package, their working copies in the cache."""
    from evtorque.pipeline.scenario.model import SCENARIO_ROOT, cache_root, installed_package, list_scenarios

    folders = [(SCENARIO_ROOT / name).resolve() for name in list_scenarios()]
    if installed_package():
        folders += [(cache_root() / "scenarios" / name).resolve() for name in list_scenarios()]
    return folders


def check_not_builtin(out: Path, full: Path | None = None) -> None:
    """InputError if `out` is a built-in scenario's folder, lies inside one or holds one: no command
    writes there (their `build/`, the build cache `scenario build` keeps, is no output folder)."""
    full = full if full is not None else _resolve_output(Path(out))
    for folder in builtin_scenario_dirs():
        if full == folder or folder in full.parents or full in folder.parents:
            where = "is" if full == folder else "lies inside" if folder in full.parents else "holds"
            raise InputError(f"{out}: {where} the built-in scenario {folder.name} ({folder}); expected a "
                             "folder outside the installed scenarios (to change one, copy it elsewhere)")


def check_writable(out: Path) -> None:
    """Create and remove a probe folder in `out` or its nearest existing parent (InputError if
    that fails: a read-only folder, /proc, a path through a file)."""
    base = out.absolute()
    while not base.exists():
        base = base.parent
    if not base.is_dir():
        raise InputError(f"{out}: {base} is not a folder; expected an output folder path")
    try:
        os.rmdir(tempfile.mkdtemp(prefix=_PROBE, dir=base))
    except OSError as exc:
        raise InputError(f"{out}: cannot write in {base} ({exc.strerror or type(exc).__name__}); "
                         "expected a writable folder") from None


# ---- working in an output folder ---------------------------------------------------------------
# A run working in an output folder holds a shared lock on it (flock on the folder itself: it
# ends with the process, and no lock file is left); `_repair` runs only when it can take the lock
# exclusively, so the working folders of a run that is alive are never taken for leftovers.
@contextlib.contextmanager
def _working_in(out: Path):
    import fcntl

    fd = os.open(out, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        deadline = time.monotonic() + _LOCK_WAIT_S
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() > deadline:
                    raise InputError(f"{out}: another evtorque process holds it (a batch runs in it, or "
                                     "it is being repaired); expected a folder no other run is using") from None
                time.sleep(0.05)
        yield
    finally:
        os.close(fd)


def _repair(out: Path) -> None:
    """Undo what a run killed outright left in `out`: the earlier output it had set aside is put
    back (its half-written files removed), staging, replaced and probe folders are removed. Not
    while another run is working in the folder."""
    import fcntl

    if not any(_is_work(p) for p in out.iterdir()):
        return
    fd = os.open(out, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return  # a live run's folders
        for folder in sorted(out.iterdir()):
            if _is_work(folder, _ASIDE, _PREVIOUS):
                _put_back(out, folder)
        for folder in out.iterdir():
            if _is_work(folder):
                _remove(folder)
    finally:
        os.close(fd)


def _put_back(out: Path, folder: Path) -> None:
    """Put the earlier output set aside in `folder` back into `out`. A `.previous-` folder holds
    all of it, so what is visible in `out` is a new run's and goes first (into a `.discard-`
    folder: renames, removed after); an `.aside-` folder holds the part that was set aside
    before the rest. Each step leaves a state this function finishes when run again."""
    with _signals_held():
        if _is_work(folder, _PREVIOUS):
            new = _visible(out)
            if new:
                trash = Path(tempfile.mkdtemp(prefix=_DISCARD, dir=out))
                for child in new:
                    os.replace(child, trash / child.name)
            aside = folder.with_name(_ASIDE + folder.name[len(_PREVIOUS):])
            os.replace(folder, aside)
            folder = aside
        for child in sorted(folder.iterdir()):
            os.replace(child, out / child.name)
        folder.rmdir()
    _remove_discarded(out)


def _set_aside(out: Path) -> Path:
    """Move the visible content of `out` into a new `.previous-` folder (through an `.aside-` one,
    renamed once all of it is in); returns the folder."""
    with _signals_held():
        aside = Path(tempfile.mkdtemp(prefix=_ASIDE, dir=out))
        for child in _visible(out):
            os.replace(child, aside / child.name)
        previous = aside.with_name(_PREVIOUS + aside.name[len(_ASIDE):])
        os.replace(aside, previous)
    return previous


def _discard(out: Path, folder: Path) -> None:
    """The run succeeded: the earlier output in `folder` is no longer needed."""
    with _signals_held():
        os.replace(folder, folder.with_name(_DISCARD + folder.name[len(_PREVIOUS):]))
    _remove_discarded(out)


def _remove_discarded(out: Path) -> None:
    for folder in out.iterdir():
        if _is_work(folder, _DISCARD):
            shutil.rmtree(folder, ignore_errors=True)


@contextlib.contextmanager
def _signals_held():
    """Ctrl-C and SIGTERM wait until the block is done (renames that must not stop half-way), then
    act as they would have (the CLI's handlers raise; a default SIGTERM ends the process)."""
    if threading.current_thread() is not threading.main_thread():
        yield  # Python runs signal handlers in the main thread only
        return
    got: list[int] = []
    held = (signal.SIGINT, signal.SIGTERM)
    old = {s: signal.signal(s, lambda signum, frame: got.append(signum)) for s in held}
    try:
        yield
    finally:
        for s, handler in old.items():
            signal.signal(s, handler if handler is not None else signal.SIG_DFL)
        if got:
            handler = old[got[0]]
            if callable(handler):
                handler(got[0], None)
            elif handler in (signal.SIG_DFL, None):
                os.kill(os.getpid(), got[0])


@contextlib.contextmanager
def staged_output(out_dir: str | os.PathLike, kind: str, *, overwrite: bool = False, inputs=()):
    """A staging folder inside `out_dir` whose files replace the folder's content on success.

    `out_dir` is checked by `check_output_dir` (kind, overwrite, inputs). On success the earlier
    content (if any) is set aside, the staged files are renamed into place (rename is atomic on
    one file system) and the earlier content is removed: the folder then holds this run's files
    and nothing else. On any exception the staging folder is removed, the earlier content stays
    as it was, and a folder that did not exist before is removed too. A run killed outright
    leaves working folders that the next check of the folder repairs (`check_output_dir`).
    """
    out = check_output_dir(out_dir, kind, overwrite=overwrite, inputs=inputs)
    created = _first_missing(out)  # the folder this run creates (out or a parent), removed on failure
    with contextlib.ExitStack() as working:
        try:
            out.mkdir(parents=True, exist_ok=True)
            working.enter_context(_working_in(out))
            stage = Path(tempfile.mkdtemp(prefix=_STAGING, dir=out))
        except OSError as exc:
            raise _not_writable(out, exc, created) from None
        try:
            yield stage
            _swap_in(out, stage)
        except BaseException:
            shutil.rmtree(stage, ignore_errors=True)
            if created is not None:
                shutil.rmtree(created, ignore_errors=True)
            raise
        finally:
            if stage.exists():
                shutil.rmtree(stage, ignore_errors=True)


def _not_writable(out: Path, exc: OSError, created: Path | None) -> InputError:
    """The error for a folder that could not be made or written; what this run created is removed."""
    if created is not None:
        shutil.rmtree(created, ignore_errors=True)
    return InputError(f"{out}: cannot be written ({exc.strerror or type(exc).__name__}); expected a "
                      "writable output folder")


def _first_missing(out: Path) -> Path | None:
    """The topmost folder of `out`'s path that does not exist yet (None if `out` exists)."""
    missing = None
    path = out.absolute()
    while not path.exists():
        missing, path = path, path.parent
    return missing


def _swap_in(out: Path, stage: Path) -> None:
    """Replace the visible content of `out` by the children of `stage` (set aside, move, drop)."""
    previous = _set_aside(out)
    try:
        with _signals_held():
            for child in sorted(stage.iterdir()):
                os.replace(child, out / child.name)
    except BaseException:  # put the earlier content back as it was
        _put_back(out, previous)
        raise
    _discard(out, previous)


def _remove(path: Path) -> None:
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    else:
        path.unlink()


@contextlib.contextmanager
def replacing_output(out_dir: str | os.PathLike, kind: str, *, overwrite: bool = False, inputs=()):
    """For jobs that write into `out_dir` stage by stage (the main job): the earlier content is
    set aside in a hidden folder inside it first; on success it is removed, on failure what this
    run wrote is removed and the earlier content put back (a run killed outright: by the next
    check of the folder, `check_output_dir`)."""
    out = check_output_dir(out_dir, kind, overwrite=overwrite, inputs=inputs)
    created = _first_missing(out)
    with contextlib.ExitStack() as working:
        try:
            out.mkdir(parents=True, exist_ok=True)
            working.enter_context(_working_in(out))
            previous = _set_aside(out)
        except OSError as exc:
            for folder in out.iterdir() if out.is_dir() else ():
                if _is_work(folder, _ASIDE, _PREVIOUS):
                    _put_back(out, folder)
            raise _not_writable(out, exc, created) from None
        try:
            yield out
        except BaseException:
            if created is not None:
                shutil.rmtree(created, ignore_errors=True)
            else:
                _put_back(out, previous)
            raise
        _discard(out, previous)


def relative_path(path: str | os.PathLike, root: str | os.PathLike) -> str:
    """`path` as an output of the folder `root` records it: relative to `root` (``/`` separators),
    so the folder can move (with what it points to) and still say where its inputs are."""
    return Path(os.path.relpath(Path(path).resolve(), Path(root).resolve())).as_posix()


def slug(name: str, empty: str = "data") -> str:
    """A name as one file or folder name: ``lap/rwd_loop/seed=0`` -> ``lap_rwd_loop_seed_0``."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_") or empty


def file_sha256(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes (read in 1 MiB blocks)."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def write_table(df: pd.DataFrame, path: Path, metadata: dict[str, object], *, dictionary=(),
                fields: dict[str, dict[str, str]] | None = None) -> str:
    """Write `df` to Parquet with key-value metadata; returns the content hash.

    Values of `metadata` that are not strings are stored as JSON. `dictionary`: more columns
    (besides the categories) whose pages are dictionary-encoded. `fields`: Arrow field metadata
    by column name (``unit``, ``description``: what pyarrow, and every reader of the Arrow
    schema, shows with the column's type); it changes no hash.
    """
    digest = content_hash(df)
    table = pa.Table.from_pandas(df, preserve_index=False)
    if fields:
        table = table.cast(pa.schema([f.with_metadata(fields[f.name]) if f.name in fields else f
                                      for f in table.schema], metadata=table.schema.metadata))
    meta = {k: v if isinstance(v, str) else json.dumps(v, sort_keys=True, default=_json_default)
            for k, v in metadata.items()}
    meta["evtorque_version"] = evtorque_version()
    meta["content_hash"] = digest
    meta[COLUMN_HASHES_KEY] = json.dumps(column_hashes(table), sort_keys=True)  # readers check them (pipeline.integrity)
    kv = {k.encode(): v.encode() for k, v in sorted(meta.items())}
    table = table.replace_schema_metadata(kv)  # drop pandas' own metadata: same bytes every time
    # snappy: fastest to write, read everywhere; dictionary encoding where the column is a
    # category (trying it on float columns only costs time: their values hardly repeat)
    categories = [f.name for f in table.schema if pa.types.is_dictionary(f.type) or f.name in dictionary]
    pq.write_table(table, path, compression="snappy", write_statistics=True, use_dictionary=categories)
    return digest


def decode_metadata(raw: dict[bytes, bytes] | None) -> dict[str, str]:
    """Parquet key-value metadata as text (the one place it is decoded)."""
    return {k.decode("utf-8", "replace"): v.decode("utf-8", "replace") for k, v in (raw or {}).items()}


def read_metadata(path: Path) -> dict[str, str]:
    return decode_metadata(pq.read_schema(path).metadata)


def write_json(path: Path, data: dict) -> None:
    path.write_text(json.dumps(data, indent=2, sort_keys=False, default=_json_default) + "\n")


def _json_default(value):
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.floating,)):
        return float(value)
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")
