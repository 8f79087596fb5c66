"""The package layout (the rest of the metadata is in pyproject.toml).

The repository keeps the spec's folders pipeline/, vehicle/ and ident/ (and the built-in
scenarios in sumo_scenarios/) at its top; installed, they are the subpackages evtorque.pipeline,
evtorque.vehicle, evtorque.ident and the package data evtorque.sumo_scenarios: one top-level
name, ``evtorque``.
"""

from setuptools import find_packages, setup

SUBPACKAGES = ("pipeline", "vehicle", "ident")
packages = ["evtorque", "evtorque.sumo_scenarios"]
package_dir = {"evtorque": "evtorque", "evtorque.sumo_scenarios": "sumo_scenarios"}
for folder in SUBPACKAGES:
    package_dir[f"evtorque.{folder}"] = folder
    packages += [f"evtorque.{folder}"] + [f"evtorque.{folder}.{sub}" for sub in find_packages(folder)]

setup(packages=packages, package_dir=package_dir)
