"""Fixtures for the SITL tests: cflib drivers and a server of kinematic drones."""

from __future__ import annotations

import cflib.crtp
import pytest
from phasebal.sitl import serve
from phasebal.sitl.kinematic import KinematicCrazyflie
from sitl_helpers import free_base_port


@pytest.fixture(scope="session", autouse=True)
def cflib_drivers():
    cflib.crtp.init_drivers()


@pytest.fixture
def drones(request):
    """A running server of N kinematic drones (N from ``@pytest.mark.parametrize`` or 1)."""
    count = getattr(request, "param", 1)
    backends = [KinematicCrazyflie(radio_id=i, position=(float(i), 0.0, 0.0))
                for i in range(count)]
    with serve(backends, base_port=free_base_port(count)) as server:
        yield server
