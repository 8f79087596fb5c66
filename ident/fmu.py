"""Export of a fitted model as an FMI 2.0 co-simulation FMU (Functional Mock-up Unit).

The FMU is a zip archive: ``modelDescription.xml`` (the inputs and the output with their units,
the sample time as the communication step, a GUID from the model's content, the provenance in
the description), ``sources/`` (the model's C export of :mod:`ident.export`, the FMI 2.0
interface ``evtorque_fmu.c`` and a self-written ``fmi2_api.h``; any C99 compiler builds them),
``binaries/<platform>/`` (compiled here with the machine's C compiler unless ``source_only``)
and ``documentation/provenance.json``.

Timing: the model is a sampled system. ``fmi2DoStep(t, h)`` with ``h = k * sample_time_s``
runs ``k`` samples with the inputs set before the call held; the output after the step is the
model output of the last of them (the moment to apply over the next interval).

Warm start: ``fmi2ExitInitializationMode`` starts the model from the inputs it has been given, as
the C export's warm function starts it from measured samples: the model is held at those inputs
until its output settles (:func:`settled_output`), and its history is filled with the inputs and
that output. An FMU started mid-drive starts in the drive's state; one started with the car at
rest starts at rest.

Variables carry their units (``UnitDefinitions``) and ranges: the car's envelope where the model
knows the car (the pedal's 0-100 %, the motor's top speed, the peak moment) joined with the range
of the training data. Inputs start at 0, a road friction at 1.0 (a dry road), so a friction input
left unconnected does not cap the moment.

The same model gives the same bytes: the GUID comes from the model's content hash, there is no
generationDateAndTime unless one is given, the zip members are sorted with fixed times, and the
binaries are compiled from relative paths.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import platform
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import uuid
import zipfile
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np

from evtorque.ident.data import IdentData
from evtorque.ident.derived import FRICTION, FULL_PEDAL, derived_spec
from evtorque.ident.errors import ExportError, IdentError
from evtorque.ident.export import _check_model, c_sources, model_document
from evtorque.ident.files import replacing_file

_log = logging.getLogger(__name__)

FMI_VERSION = "2.0"
# Bumped when the FMU's interface (variables, value references, timing) changes: it enters the GUID.
# 2: units and ranges on every variable, a friction input starting at 1.0, the warm start.
FMU_LAYOUT_VERSION = 2
_C_DIR = Path(__file__).with_name("fmi2")
_INTERFACE_FILES = ("fmi2_api.h", "evtorque_fmu.c")
CONFIG_HEADER = "evtorque_fmu_config.h"
# The GUID namespace of evtorque FMUs (uuid5 of the content hash within it).
_GUID_NAMESPACE = uuid.uuid5(uuid.NAMESPACE_URL, "https://evtorque/fmu")
# Unit of a variable from the suffix of its name (the house's SI suffixes), with the exponents
# of the SI base units for modelDescription.xml.
UNITS = {
    "pct": ("%", {"factor": "0.01"}),
    "radps": ("rad/s", {"rad": "1", "s": "-1"}),
    "mps": ("m/s", {"m": "1", "s": "-1"}),
    "mps2": ("m/s2", {"m": "1", "s": "-2"}),
    "nm": ("N.m", {"kg": "1", "m": "2", "s": "-2"}),
    "w": ("W", {"kg": "1", "m": "2", "s": "-3"}),
    "m": ("m", {"m": "1"}),
    "s": ("s", {"s": "1"}),
}
# Dimensionless channels named without a suffix: unit "1" (no base-unit exponents).
DIMENSIONLESS = {FRICTION: ("1", {})}
# Physical ranges of channels whatever the car: the pedals' travel, the peak friction of the
# surfaces evtorque drives (dry 1.0; a surface option takes up to 1.5).
PHYSICAL_RANGES = {"pedal_pct": (0.0, 100.0), "brake_pct": (0.0, 100.0), FRICTION: (0.0, 1.5)}
# Start values of inputs that are not 0: the friction of a dry road.
INPUT_STARTS = {FRICTION: 1.0}
# The warm start's settling (evtorque_fmu.c's SETTLE_SAMPLES and SETTLE_TOLERANCE).
SETTLE_SAMPLES = 20000
SETTLE_TOLERANCE = 1e-12
_ZIP_TIME = (1980, 1, 1, 0, 0, 0)  # fixed member times: the same contents give the same members
_COMPILERS = ("cc", "gcc", "clang")


def unit_of(name: str) -> tuple[str, dict] | None:
    """(unit name, base-unit exponents) of a variable named with an SI suffix or a dimensionless
    one (``road_friction``: "1"), else None."""
    if name in DIMENSIONLESS:
        return DIMENSIONLESS[name]
    return UNITS.get(name.rsplit("_", 1)[-1].lower()) if "_" in name else None


def variable_ranges(model) -> dict[str, tuple[float, float]]:
    """{variable: (min, max)} of the FMU's inputs and output, physical units: the car's envelope
    where the model knows it (pedal 0-100 %, friction 0-1.5, motor speed 0 to the motor's top
    speed, vehicle speed 0 to the limiter's, moment within +-the peak moment) joined with the
    training data's range (``data_ranges_``); a variable with neither has no entry."""
    _check_model(model)
    envelope = dict(PHYSICAL_RANGES)
    full = derived_spec(model.derived).get(FULL_PEDAL)
    if full is not None:
        envelope["omega_radps"] = (0.0, full.omega_max_radps)
        envelope["vx_mps"] = (0.0, full.limiter_speed_mps)
    if model.envelope_ is not None:
        envelope[model.output_name_] = (-model.envelope_.torque_peak_nm, model.envelope_.torque_peak_nm)
    data = model.data_ranges_ or {}
    ranges = {}
    for name in (*model.input_names_, model.output_name_):
        known = [r for r in (envelope.get(name), data.get(name)) if r is not None]
        if known:
            ranges[name] = (min(r[0] for r in known), max(r[1] for r in known))
    return ranges


def input_starts(model) -> list[float]:
    """Start values of the FMU's inputs, in their order: 0, a friction 1.0 (a dry road)."""
    return [INPUT_STARTS.get(name, 0.0) for name in model.input_names_]


def settled_output(model, inputs) -> float:
    """The output the FMU's warm start settles at (evtorque_fmu.c's ``start_from_inputs``): the
    free run with `inputs` held from rest until the output changes by at most
    ``SETTLE_TOLERANCE * (1 + |y|)`` from one sample to the next, at most ``SETTLE_SAMPLES``.

    Parameters
    ----------
    model : fitted ArxModel or NarxModel
    inputs : array of shape (n_inputs,)
        The measured inputs, physical units, in the model's order.

    Returns
    -------
    float, the output in physical units (the last finite one if the free run diverges)
    """
    _check_model(model)
    row = np.asarray(inputs, dtype=np.float64).reshape(1, -1)
    w = model.window_
    n = w + SETTLE_SAMPLES
    data = IdentData(np.repeat(row, n, axis=0), np.zeros(n), "settle", input_names=model.input_names_,
                     output_name=model.output_name_, sample_time_s=model.sample_time_s_)
    with np.errstate(all="ignore"):
        y = model.simulate(data)[w:]
    bad = np.flatnonzero(~np.isfinite(y))
    end = bad[0] if bad.size else y.size
    if end == 0:
        return 0.0
    if end < y.size:
        return float(y[end - 1])
    done = np.flatnonzero(np.abs(np.diff(y)) <= SETTLE_TOLERANCE * (1.0 + np.abs(y[1:])))
    return float(y[done[0] + 1] if done.size else y[-1])


def platform_folder() -> tuple[str, str]:
    """(binaries folder, shared-library suffix) of this machine, as FMI 2.0 names them."""
    bits = "64" if sys.maxsize > 2**32 else "32"
    machine = platform.machine().lower()
    if sys.platform.startswith("linux") and machine in ("x86_64", "amd64", "i386", "i686"):
        return f"linux{bits}", ".so"
    if sys.platform == "darwin":
        return f"darwin{bits}", ".dylib"
    if sys.platform == "win32":
        return f"win{bits}", ".dll"
    raise ExportError(f"platform {sys.platform}/{machine}: FMI 2.0 names no binaries folder for it; "
                      "expected linux, darwin or win32 on x86 (or a source-only FMU: --source-only)")


def content_sha256(model) -> str:
    """SHA-256 of what the model computes (structure, normalisation, weights, channels, sample
    time) and of the FMU layout version: the same model gives the same hash, bit for bit."""
    _check_model(model)
    doc = {
        "model": model_document(model),
        "inputs": list(model.input_names_),
        "output": model.output_name_,
        "sample_time_s": model.sample_time_s_,
        "fmu_layout_version": FMU_LAYOUT_VERSION,
    }
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


def fmu_guid(model) -> str:
    """The FMU's GUID, ``{...}``: a name-based UUID of :func:`content_sha256`."""
    return "{" + str(uuid.uuid5(_GUID_NAMESPACE, content_sha256(model))) + "}"


def model_identifier(out_path) -> str:
    """The modelIdentifier (and shared-library name) from the file name: ``narx.fmu`` -> ``narx``."""
    stem = re.sub(r"[^A-Za-z0-9_]", "_", Path(out_path).stem)
    return stem if stem and not stem[0].isdigit() else f"_{stem}"


def describe_model(model, metrics: dict | None = None) -> str:
    """One paragraph for modelDescription.xml: what the model is, its data and its figures.

    Parameters
    ----------
    model : fitted ArxModel or NarxModel (``provenance_`` of a loaded model is used if there)
    metrics : dict, optional
        Per dataset name the metrics block of ``metrics.json`` (``fit_sim_pct``,
        ``max_abs_err_nm``, ...).
    """
    s = model.structure()
    text = (f"{s['kind'].upper()} model of {model.output_name_} from "
            f"{', '.join(model.input_names_)} (evtorque)"
            + (f", computing {', '.join(s['derived_inputs'])} from them" if s.get("derived_inputs") else "")
            + (f", reading omega_radps as vx_mps x {s['omega_from_speed_radps_per_mps']:g} rad/m (a rolling wheel; "
               "the omega_radps input is not used)" if s.get("omega_from_speed_radps_per_mps") else "")
            + f": orders na={s['na']}, nb={s['nb']}, "
            f"nk={s['nk']}, " + (f"{s['units']} sigmoid units, " if s["units"] else "")
            + f"{s['n_params']} parameters; sample time "
            f"{model.sample_time_s_:g} s, the communication step a multiple of it; starts warm "
            "from the inputs given at initialization (held until its output settles).")
    datasets = (getattr(model, "provenance_", None) or {}).get("datasets") or []
    by_role: dict[str, list[str]] = {}
    for d in datasets:
        if isinstance(d, dict):
            tag = f"{d.get('name')} (content hash {str(d.get('content_hash'))[:12]}, {d.get('samples')} samples)"
            by_role.setdefault(str(d.get("role", "data")), []).append(tag)
    for role, tags in by_role.items():
        text += f" {'Trained' if role == 'train' else role.capitalize()} on: {'; '.join(tags)}."
    if metrics:
        figures = []
        for name, m in metrics.items():
            if isinstance(m, dict) and m.get("fit_sim_pct") is not None:
                err = m.get("max_abs_err_nm")
                figures.append(f"{name} {m['fit_sim_pct']:.2f} %"
                               + (f" (max |error| {err:.2f} Nm)" if err is not None else ""))
        if figures:
            text += f" Free-run fit: {'; '.join(figures)}."
    return text


def model_description_xml(model, *, identifier: str, guid: str, description: str,
                          generation_tool: str, generation_date: str | None = None,
                          variable_descriptions: dict | None = None) -> str:
    """The ``modelDescription.xml`` text (FMI 2.0, co-simulation); no generationDateAndTime
    unless `generation_date` is given."""
    names = [*model.input_names_, model.output_name_]
    notes = variable_descriptions or {}
    ranges = variable_ranges(model)
    starts = dict(zip(model.input_names_, input_starts(model)))
    data = model.data_ranges_ or {}
    head = {
        "fmiVersion": FMI_VERSION,
        "modelName": identifier,
        "guid": guid,
        "description": description,
        "generationTool": generation_tool,
        "generationDateAndTime": generation_date,
        "variableNamingConvention": "flat",
        "numberOfEventIndicators": "0",
    }
    if generation_date is None:
        del head["generationDateAndTime"]
    root = ET.Element("fmiModelDescription", head)
    cs = ET.SubElement(root, "CoSimulation", {
        "modelIdentifier": identifier,
        "needsExecutionTool": "false",
        "canHandleVariableCommunicationStepSize": "false",
        "canInterpolateInputs": "false",
        "maxOutputDerivativeOrder": "0",
        "canRunAsynchronuously": "false",
        "canBeInstantiatedOnlyOncePerProcess": "false",
        "canNotUseMemoryManagementFunctions": "false",
        "canGetAndSetFMUstate": "false",
        "canSerializeFMUstate": "false",
        "providesDirectionalDerivative": "false",
    })
    files = ET.SubElement(cs, "SourceFiles")
    for name in ("evtorque_fmu.c", f"{identifier}_model.c"):
        ET.SubElement(files, "File", {"name": name})
    units = {}
    for name in names:
        if (found := unit_of(name)) is not None:
            units[found[0]] = found[1]
    if units:
        defs = ET.SubElement(root, "UnitDefinitions")
        for unit, base in units.items():
            ET.SubElement(ET.SubElement(defs, "Unit", {"name": unit}), "BaseUnit", base)
    cats = ET.SubElement(root, "LogCategories")
    ET.SubElement(cats, "Category", {"name": "logStatusError",
                                     "description": "refused calls and steps (always logged)"})
    ET.SubElement(cats, "Category", {"name": "logAll", "description": "instantiation, reset"})
    ET.SubElement(root, "DefaultExperiment", {"startTime": "0",
                                              "stepSize": repr(float(model.sample_time_s_))})
    variables = ET.SubElement(root, "ModelVariables")
    for vr, name in enumerate(names):
        is_input = vr < len(model.input_names_)
        attrs = {"name": name, "valueReference": str(vr),
                 "causality": "input" if is_input else "output",
                 "variability": "continuous" if is_input else "discrete"}
        if not is_input:
            attrs["initial"] = "calculated"
        text = notes.get(name) or ""
        if name in data:
            text += (" " if text else "") + f"training data {data[name][0]:.6g} to {data[name][1]:.6g}"
        if text:
            attrs["description"] = text
        real = {}
        if (found := unit_of(name)) is not None:
            real["unit"] = found[0]
        if name in ranges:
            real["min"], real["max"] = (repr(float(v)) for v in ranges[name])
        if is_input:
            real["start"] = repr(float(starts[name]))
        ET.SubElement(ET.SubElement(variables, "ScalarVariable", attrs), "Real", real)
    structure = ET.SubElement(root, "ModelStructure")
    out_index = str(len(names))  # 1-based index of the output among ModelVariables
    # the output changes only in fmi2DoStep: no direct dependency on the inputs; after the
    # initialization it is the warm start's output at the inputs given
    ET.SubElement(ET.SubElement(structure, "Outputs"), "Unknown",
                  {"index": out_index, "dependencies": ""})
    ET.SubElement(ET.SubElement(structure, "InitialUnknowns"), "Unknown",
                  {"index": out_index, "dependencies": " ".join(str(i + 1) for i in range(len(names) - 1))})
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _config_header(model, identifier: str, guid: str) -> str:
    prefix = f"{identifier}_model"
    up = prefix.upper()
    names = ", ".join(json.dumps(n) for n in (*model.input_names_, model.output_name_))
    starts = ", ".join(f"{v!r}" for v in input_starts(model))
    return f"""/* {CONFIG_HEADER}: generated by evtorque; binds evtorque_fmu.c to the model export. */
#ifndef EVTORQUE_FMU_CONFIG_H
#define EVTORQUE_FMU_CONFIG_H
#include "{prefix}.h"
#define EVT_FMU_GUID "{guid}"
#define EVT_FMU_N_INPUTS {up}_N_INPUTS
#define EVT_FMU_WINDOW {up}_WINDOW
#define EVT_FMU_SAMPLE_TIME_S {up}_SAMPLE_TIME_S
#define EVT_FMU_STATE {prefix}_state
#define EVT_FMU_INIT {prefix}_init
#define EVT_FMU_WARM {prefix}_warm
#define EVT_FMU_STEP {prefix}_step
#define EVT_FMU_VARIABLE_NAMES {{{names}}}
#define EVT_FMU_INPUT_STARTS {{{starts}}}
#endif
"""


def find_compiler(compiler=None) -> list[str] | None:
    """The C compiler command: ``compiler`` (a command line), else ``$CC``, else the first of
    cc, gcc, clang on PATH; None if there is none.

    Raises
    ------
    ExportError
        ``compiler`` or ``$CC`` names a program that is not there.
    """
    given, origin = (compiler, "compiler") if compiler else (os.environ.get("CC"), "CC")
    if given:
        argv = shlex.split(str(given))
        if not argv or shutil.which(argv[0]) is None:
            raise ExportError(f"{origin}: {given!r} is not a program on PATH; expected a C compiler")
        return argv
    for name in _COMPILERS:
        if (path := shutil.which(name)) is not None:
            return [path]
    return None


def _compile(argv: list[str], sources: Path, library: Path) -> None:
    # relative paths, run in the sources folder: no temporary folder's name in the binary
    cmd = [*argv, "-std=c99", "-O2", "-fPIC", "-shared", "-fvisibility=hidden", "-I", ".",
           "-o", str(library.resolve()), *(f for f in sorted(os.listdir(sources)) if f.endswith(".c")), "-lm"]
    _log.debug("compiling the FMU's binary in %s: %s", sources, shlex.join(cmd))
    try:
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=sources)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise ExportError(f"C compiler {shlex.join(argv)}: could not run ({exc}); expected a "
                          "working C99 compiler") from None
    if run.returncode != 0 or not library.is_file():
        lines = [ln.strip() for ln in (run.stderr + run.stdout).splitlines() if ln.strip()]
        first = next((ln for ln in lines if "error" in ln.lower()), lines[0] if lines else "no message")
        raise ExportError(f"C compiler {shlex.join(argv)}: exit status {run.returncode} building "
                          f"{library.name}: {first}")


def export_fmu(model, out_path, *, source_only: bool = False, compiler=None,
               metrics: dict | None = None, variable_descriptions: dict | None = None,
               generation_tool: str | None = None, generation_date: str | None = None) -> dict:
    """Write an FMI 2.0 co-simulation FMU of a fitted model.

    Parameters
    ----------
    model : ArxModel or NarxModel
        A fitted model (its inputs and output become the FMU's variables).
    out_path : path-like
        The ``.fmu`` file (the suffix is added if missing); its folder must exist. Written under
        a temporary name in that folder and renamed: nothing half-written is left.
    source_only : bool
        No binaries, only ``sources/`` (no compiler needed).
    compiler : str, optional
        C compiler command line (default ``$CC``, else cc, gcc or clang on PATH).
    metrics : dict, optional
        Per dataset the metrics block of ``metrics.json``, for the description.
    variable_descriptions : dict, optional
        Description per variable name.
    generation_tool, generation_date : str, optional
        Defaults: ``evtorque <version>`` and none (no generationDateAndTime: the same model
        gives the same bytes).

    Returns
    -------
    dict with ``path``, ``guid``, ``content_sha256``, ``fmi_version``, ``model_identifier``,
    ``platforms`` (binaries folders; empty if source-only), ``source_only``, ``compiler``,
    ``sample_time_s``.

    Raises
    ------
    NotFittedError
        The model is not fitted.
    ExportError
        The folder of ``out_path`` is missing, no C compiler (and not ``source_only``), or the
        compiler failed.
    """
    _check_model(model)
    out = Path(out_path)
    if out.is_dir():
        raise ExportError(f"out: {out} is a folder; expected a .fmu file name")
    if out.suffix != ".fmu":
        out = out.with_name(out.name + ".fmu")
    if not out.parent.is_dir():
        raise ExportError(f"out: folder {out.parent} does not exist; expected an existing folder "
                          f"for {out.name}")
    argv = None
    folder = suffix = None
    if not source_only:
        folder, suffix = platform_folder()
        argv = find_compiler(compiler)
        if argv is None:
            raise ExportError(f"C compiler: none found (CC unset, none of {', '.join(_COMPILERS)} on "
                              f"PATH); expected one to build binaries/{folder} (or a source-only "
                              "FMU: --source-only)")
    identifier = model_identifier(out)
    guid, sha = fmu_guid(model), content_sha256(model)
    if generation_tool is None:
        from evtorque.ident.persist import software_versions

        generation_tool = f"evtorque {software_versions()['evtorque'] or 'unknown'}"
    date = generation_date
    description = describe_model(model, metrics)
    xml = model_description_xml(model, identifier=identifier, guid=guid, description=description,
                                generation_tool=generation_tool, generation_date=date,
                                variable_descriptions=variable_descriptions)
    prefix = f"{identifier}_model"
    header, source = c_sources(model, prefix, f"{prefix}.c")
    members = {"modelDescription.xml": xml.encode(),
               f"sources/{prefix}.h": header.encode(), f"sources/{prefix}.c": source.encode(),
               f"sources/{CONFIG_HEADER}": _config_header(model, identifier, guid).encode()}
    for name in _INTERFACE_FILES:
        members[f"sources/{name}"] = (_C_DIR / name).read_bytes()
    members["documentation/provenance.json"] = (json.dumps({
        "guid": guid, "content_sha256": sha, "description": description,
        "structure": model.structure(), "provenance": getattr(model, "provenance_", None) or {},
        "metrics": metrics or {}, "generation_tool": generation_tool,
        "generation_date": date}, indent=2, default=str) + "\n").encode()
    with tempfile.TemporaryDirectory(prefix="evtorque-fmu-") as build:
        if argv is not None:
            src = Path(build) / "sources"
            src.mkdir()
            for name, data in members.items():
                if name.startswith("sources/"):
                    (src / name.split("/", 1)[1]).write_bytes(data)
            library = Path(build) / f"{identifier}{suffix}"
            _compile(argv, src, library)
            members[f"binaries/{folder}/{identifier}{suffix}"] = library.read_bytes()
        _write_zip(out, members)
    return {"path": str(out), "guid": guid, "content_sha256": sha, "fmi_version": FMI_VERSION,
            "model_identifier": identifier, "platforms": [folder] if argv is not None else [],
            "source_only": argv is None, "compiler": shlex.join(argv) if argv else None,
            "sample_time_s": model.sample_time_s_}


def _write_zip(out: Path, members: dict[str, bytes]) -> None:
    with replacing_file(out, binary=True) as f, zipfile.ZipFile(f, "w", zipfile.ZIP_DEFLATED) as zf:
        for name in sorted(members):
            info = zipfile.ZipInfo(name, date_time=_ZIP_TIME)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = (0o755 if name.startswith("binaries/") else 0o644) << 16
            zf.writestr(info, members[name])


def read_fmu_info(path) -> dict:
    """What an FMU says of itself: ``guid``, ``fmi_version``, ``model_identifier``,
    ``step_size_s``, ``generation_tool``, ``generation_date``, ``description``, ``platforms``
    (binaries folders with a file), ``sources`` (file names), ``variables`` (name, causality,
    unit).

    Raises
    ------
    IdentError
        Not a zip archive or no readable ``modelDescription.xml``.
    """
    path = Path(path)
    try:
        with zipfile.ZipFile(path) as zf:
            names = zf.namelist()
            root = ET.fromstring(zf.read("modelDescription.xml"))
    except (OSError, KeyError, zipfile.BadZipFile, ET.ParseError) as exc:
        raise IdentError(f"{path}: not a readable FMU ({exc}); expected a zip archive with "
                         "modelDescription.xml") from None
    cs = root.find("CoSimulation")
    exp = root.find("DefaultExperiment")
    step = exp.get("stepSize") if exp is not None else None
    return {
        "path": str(path),
        "guid": root.get("guid"),
        "fmi_version": root.get("fmiVersion"),
        "model_identifier": cs.get("modelIdentifier") if cs is not None else None,
        "step_size_s": float(step) if step is not None else None,
        "generation_tool": root.get("generationTool"),
        "generation_date": root.get("generationDateAndTime"),
        "description": root.get("description"),
        "platforms": sorted({n.split("/")[1] for n in names
                             if n.startswith("binaries/") and n.count("/") >= 2 and not n.endswith("/")}),
        "sources": sorted(n.split("/", 1)[1] for n in names if n.startswith("sources/") and not n.endswith("/")),
        "variables": [{"name": v.get("name"), "causality": v.get("causality"),
                       "unit": next((t.get("unit") for t in v), None)}
                      for v in root.iter("ScalarVariable")],
    }
