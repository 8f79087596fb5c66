"""A scenario's build as SUMO users take it: net.net.xml names no absolute path, net.netccfg
beside it rebuilds the very network with `netconvert -c`, a road surface's lane friction is
netconvert's own edge patch, and the README's SUMO lines name tools that are where it says."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from evtorque.pipeline.scenario.model import build_scenario, load_scenario
from evtorque.pipeline.sumo.env import sumo_binary, sumo_env

README = Path(__file__).resolve().parents[2] / "README.md"


def _body(net_text: str) -> str:
    """The network without netconvert's header comment (its date and configuration)."""
    return net_text.split("-->", 1)[1]


@pytest.fixture(params=["dry", "wet"])
def built_copy(request, small_scenario, tmp_path):
    folder = tmp_path / "small_loop"
    shutil.copytree(small_scenario, folder, ignore=shutil.ignore_patterns("build", ".*"))
    if request.param != "dry":
        toml = folder / "scenario.toml"
        text = toml.read_text()
        assert text.count('lap = "dry"') == 1
        toml.write_text(text.replace('lap = "dry"', f'lap = "{request.param}"'))
    return request.param, build_scenario(load_scenario(folder))


def test_net_names_no_absolute_path_and_netccfg_rebuilds_it(built_copy, tmp_path):
    surface, built = built_copy
    build = built.net_path.parent
    text = built.net_path.read_text()
    header = text.split("-->", 1)[0]
    values = re.findall(r'value="([^"]*)"', header)
    files = [v for v in values if v.endswith(".xml")]
    assert files and all(not Path(v).is_absolute() and ".build-" not in v for v in files), files
    assert str(tmp_path) not in text
    configs = ["net.netccfg"] if surface == "dry" else ["dry.netccfg", "net.netccfg"]
    assert sorted(p.name for p in build.glob("*.netccfg")) == sorted(configs)
    for name in configs:
        assert str(tmp_path) not in (build / name).read_text()
    assert "../edges.edg.xml" in (build / configs[0]).read_text()  # the sources, where they are
    if surface == "dry":
        assert "friction" not in text and not (build / "friction.edg.xml").exists()
    else:  # every normal lane on a wet road: netconvert's edge patch over the dry network
        config = (build / "net.netccfg").read_text()
        assert '"dry.net.xml"' in config and '"friction.edg.xml"' in config
        lanes = dict(re.findall(r'<lane id="([^"]+)"([^>]*)>', text))
        normal = {lane: attrs for lane, attrs in lanes.items() if not lane.startswith(":")}
        assert all('friction="0.70"' in attrs for attrs in normal.values()), [
            lane for lane, attrs in normal.items() if 'friction="0.70"' not in attrs]
    # a SUMO user rebuilds it from anywhere, as the README says: netconvert -c build/net.netccfg
    for name in configs:
        subprocess.run([str(sumo_binary("netconvert")), "-c", str(build / name)], cwd=tmp_path,
                       env=sumo_env(), check=True, capture_output=True)
    assert _body(built.net_path.read_text()) == _body(text)


def test_readme_sumo_lines_name_tools_that_are_there():
    lines = [line for line in README.read_text().splitlines() if re.match(r"[\w./-]*(sumo-gui|sumo|netconvert) -c ", line)]
    assert lines, "README has no sumo -c line"
    bin_dir = Path(sys.prefix) / "bin"
    for line in lines:
        tool = line.split()[0]
        assert tool.startswith(".venv/bin/"), line  # the tools are in the venv, not on PATH
        path = bin_dir / Path(tool).name
        assert path.is_file(), line
        out = subprocess.run([str(path), "--version"], capture_output=True, text=True, timeout=60, env=sumo_env())
        assert out.returncode == 0 and "Eclipse SUMO" in out.stdout, line
