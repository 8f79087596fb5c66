"""The package layout (the rest of the metadata is in pyproject.toml).

The repository keeps the spec's folders pipeline/, vehicle/ and ident/ (and the built-in
scenarios in sumo_scenarios/) at its top; installed, they are the subpackages evtorque.pipeline,
evtorque.vehicle, evtorque.ident and the package data evtorque.sumo_scenarios: one top-level
name, ``evtorque``. Folders of data only (ident/fmi2, each scenario) are listed as packages of
their own, so that setuptools ships them on purpose; a scenario's build/ never ships.
"""

from pathlib import Path

from setuptools import find_namespace_packages, setup

SUBPACKAGES = ("pipeline", "vehicle", "ident")
SCENARIO_FILES = ["*.xml", "*.toml", "*.md"]  # a scenario's sources, not its build
packages = ["evtorque", "evtorque.sumo_scenarios"]
package_dir = {"evtorque": "evtorque", "evtorque.sumo_scenarios": "sumo_scenarios"}
package_data = {"evtorque.vehicle.params": ["*.toml", "*.md"], "evtorque.vehicle.drivers": ["*.toml"],
                "evtorque.ident.fmi2": ["*.c", "*.h"]}
for folder in SUBPACKAGES:
    package_dir[f"evtorque.{folder}"] = folder
    packages += [f"evtorque.{folder}"] + [f"evtorque.{folder}.{sub}" for sub in
                                          find_namespace_packages(folder, exclude=["*__pycache__*"])]
for scenario in sorted(p.parent.name for p in Path("sumo_scenarios").glob("*/scenario.toml")):
    packages.append(f"evtorque.sumo_scenarios.{scenario}")
    package_data[f"evtorque.sumo_scenarios.{scenario}"] = SCENARIO_FILES

setup(packages=packages, package_dir=package_dir, package_data=package_data)
