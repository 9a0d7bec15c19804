"""phasebal.velLag / yawLag over unmodified cflib: a bad write never sticks, and the param
channel keeps answering (a NaN write used to leave cflib's param lock held for good)."""

from __future__ import annotations

import math
import threading
from pathlib import Path

import pytest
from phasebal.mission import load_mission
from phasebal.sitl.virtual_swarm import VirtualSwarm
from sitl_helpers import connected, free_base_port, wait_until

MISSION = Path(__file__).resolve().parents[2] / "examples" / "circle_paper.toml"


@pytest.fixture(scope="module")
def one_drone():
    with VirtualSwarm(load_mission(MISSION), count=1) as swarm:
        swarm.serve(base_port=free_base_port(1))
        yield swarm


def onboard(swarm, name: str) -> float:
    return swarm.server.call(lambda: swarm.world.drones[0].param_get(name))


def write_and_wait(scf, name: str, value: float, expect: float) -> None:
    """Write over cflib; the write must be answered and cflib's value must end at ``expect``."""
    seen: list[str] = []
    done = threading.Event()
    group, short = name.split(".")

    def updated(_name: str, text: str) -> None:
        seen.append(text)
        if math.isclose(float(text), expect, rel_tol=1e-6):
            done.set()

    scf.cf.param.add_update_callback(group=group, name=short, cb=updated)
    try:
        scf.cf.param.set_value(name, value)
        assert done.wait(3.0), f"{name} = {value}: cflib saw {seen}, expected it to end at {expect}"
    finally:
        scf.cf.param.remove_update_callback(group=group, name=short, cb=updated)


@pytest.mark.parametrize("name", ["phasebal.velLag", "phasebal.yawLag"])
def test_that_a_bad_lag_write_is_refused_answered_and_the_channel_keeps_working(one_drone, name):
    console: list[str] = []
    with connected(one_drone.uris[0]) as scf:
        scf.cf.console.receivedChar.add_callback(console.append)
        write_and_wait(scf, name, 0.3, 0.3)
        assert onboard(one_drone, name) == pytest.approx(0.3)
        for bad in (-1.0, 5.0, 1.0001, math.nan, math.inf, -math.inf):
            write_and_wait(scf, name, bad, 0.3)  # cflib ends at the value the drone kept
            assert onboard(one_drone, name) == pytest.approx(0.3), bad
        # Every write was answered: a good one still goes through on the same connection.
        write_and_wait(scf, name, 0.0, 0.0)
        write_and_wait(scf, name, 1.0, 1.0)
        assert onboard(one_drone, name) == 1.0
        assert wait_until(lambda: "refused" in "".join(console), 2.0)
    text = "".join(console)
    assert f"{name}: refused" in text and "[0, 1] s" in text and "keeping 300 ms" in text
