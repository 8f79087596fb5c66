"""netconvert, driven by configuration files beside the networks it makes.

`build_net(scenario, folder)` writes ``folder/net.netccfg`` (every input named by a path
relative to `folder`, the options of `NETCONVERT_OPTIONS` and the scenario's signal offsets) and
runs ``netconvert -c net.netccfg`` inside `folder`, so ``net.net.xml`` names no absolute path
(its header is the configuration as netconvert read it) and a SUMO user rebuilds the very
network with ``netconvert -c build/net.netccfg``.

A road surface's lane friction is netconvert's own edge patch, applied to the built network:
`patch_friction(base, folder, ...)` writes ``friction.edg.xml`` (``<edge id=".." friction=".."/>``
by the built network's edge ids) and ``net.netccfg`` that reads `base` (the dry network, built as
``dry.net.xml`` by ``dry.netccfg``) with the patch. The patch goes onto the built network, not
into the first netconvert run with the sources: netconvert's ramp guessing splits edges after it
read them and the parts it makes lose the patched friction. netconvert rounds the re-read
internal lanes' shapes to its 0.01 m output precision (a junction's shape moves by up to 1 cm),
gives a junction's internal lanes the mean friction of the lanes they join and writes friction
with two decimals (SUMO's lane friction is informational for our runs: the dataset's
``road_friction`` comes from the scenario's surface profile, at full precision).
"""

from __future__ import annotations

import os
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.sumo.env import sumo_binary, sumo_env

FRICTION_FILE = "friction.edg.xml"
DRY_NET_STEM = "dry"  # a build with a road surface: dry.netccfg -> dry.net.xml, then net.netccfg patches it
NETCONVERT_OPTIONS = (
    "--offset.disable-normalization", "true",
    "--no-turnarounds", "true",
    "--ramps.guess", "true",
    "--tls.default-type", "static",
    "--junctions.corner-detail", "5",
    "--geometry.remove", "false",
)
DRY = 1.0


def build_net(scenario, folder: Path, stem: str = "net") -> Path:
    """Write ``<stem>.netccfg`` in `folder` for the scenario's plain-XML sources (nodes, edges,
    connections, traffic lights, read where they are) and run it: ``folder/<stem>.net.xml``,
    returned. Raises InputError with netconvert's first error."""
    folder = Path(folder)
    src = scenario.sources
    rel = {key: _relative(path, folder) for key, path in src.items()}
    args = ["-n", rel["nodes"], "-e", rel["edges"]]
    if "connections" in src:
        args += ["-x", rel["connections"]]
    if "tllogics" in src:
        args += ["-i", rel["tllogics"]]
    args += list(NETCONVERT_OPTIONS)
    offsets = scenario.config.get("signals", {})
    for key, option in (("half_offset", "--tls.half-offset"), ("quarter_offset", "--tls.quarter-offset")):
        if offsets.get(key):
            args += [option, ",".join(offsets[key])]
    if "cycle_time_s" in offsets:
        args += ["--tls.cycle.time", str(int(offsets["cycle_time_s"]))]
    return _configure_and_run(args, folder, stem, scenario.directory / "scenario.toml")


def patch_friction(base: Path, folder: Path, friction: dict[str, float], default: float, where) -> Path:
    """``folder/net.net.xml``: the network `base` with the lanes' friction (`friction`: the lowest
    on each edge, `pipeline.scenario.surface.edge_friction`; every other normal edge `default`),
    made by ``folder/net.netccfg`` from `base` and ``folder/friction.edg.xml``; returned."""
    folder = Path(folder)
    wet = {eid: friction.get(eid, default) for eid in _normal_edge_ids(base)}
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- the road surface's lane friction, applied by netconvert to the built network "
             "(pipeline.scenario.surface); written by evtorque -->", "<edges>"]
    lines += [f'    <edge id="{_xml_attr(eid)}" friction="{mu:.6g}"/>' for eid, mu in wet.items() if mu != DRY]
    (folder / FRICTION_FILE).write_text("\n".join(lines + ["</edges>"]) + "\n")
    args = ["--sumo-net-file", _relative(base, folder), "-e", FRICTION_FILE]
    return _configure_and_run(args, folder, "net", where)


def _configure_and_run(args: list[str], folder: Path, stem: str, where) -> Path:
    """Save the configuration (`args`, output ``<stem>.net.xml``) as ``<stem>.netccfg``, run it."""
    config, net = f"{stem}.netccfg", folder / f"{stem}.net.xml"
    tool = str(sumo_binary("netconvert"))
    _run([tool, *args, "-o", net.name, "--no-warnings", "true", "--save-configuration", config], folder, where)
    net.unlink(missing_ok=True)
    _run([tool, "-c", config], folder, where)
    if not net.is_file():
        raise InputError(f"{where}: netconvert wrote no network from {folder / config}")
    return net


def _relative(path, folder: Path) -> str:
    return os.path.relpath(Path(path).resolve(), Path(folder).resolve())


def _normal_edge_ids(net_path: Path) -> list[str]:
    """The ids of a built network's normal edges (not junction-internal), in file order."""
    out = []
    for _, elem in ET.iterparse(net_path):
        if elem.tag == "edge":
            if elem.get("function", "normal") == "normal":
                out.append(elem.get("id"))
            elem.clear()
    return out


def _xml_attr(text: str) -> str:
    return text.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")


def _run(cmd: list[str], cwd: Path, where) -> None:
    proc = subprocess.run(cmd, capture_output=True, text=True, env=sumo_env(), cwd=cwd)
    if proc.returncode != 0:
        errors = [line for line in proc.stderr.splitlines() if line.startswith("Error")]
        first = errors[0] if errors else (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise InputError(f"{where}: netconvert failed on the network sources: {first}")
