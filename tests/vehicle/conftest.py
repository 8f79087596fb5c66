"""Fixtures of the vehicle tests: the two shipped cars."""

import pytest

from evtorque import vehicle



@pytest.fixture(scope="session")
def leaf():
    return vehicle.load_vehicle_params("leaf_2011")


@pytest.fixture(scope="session")
def compact():
    return vehicle.load_vehicle_params("compact_150kw")
