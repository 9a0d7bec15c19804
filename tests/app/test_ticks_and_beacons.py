"""The app across the 32-bit tick wrap, and beacons it must not believe (lock-step simulation)."""

from __future__ import annotations

import pytest
from app_flights import MISSIONS, fly_to_run, limits
from phasebal import protocol
from phasebal.analysis import gap_error
from phasebal.protocol import Command
from phasebal.protocol.generated import phasebal as gen
from phasebal.swarm import AppSettings, SimulatedWorld

WRAP = 1 << 32
BEACON_PORT = 5


def world_with_boot_ticks(boot_ticks, seed=1):
    m = MISSIONS["circle"]
    return SimulatedWorld(m["law"], m["starts"], settings=AppSettings(limits(heading_mode="yaw")),
                          seed=seed, boot_ticks=boot_ticks)


def phases(world) -> list[float]:
    return [float(d.log_get("phasebal.psi")) for d in world.drones]


def test_that_a_mission_flies_through_the_tick_wrap_as_it_does_without_it():
    # Each drone's tick wraps 40 s, 41.5 s and 43 s into the simulation: in RUN.
    wrapping = world_with_boot_ticks([WRAP - 40_000, WRAP - 41_500, WRAP - 43_000])
    plain = world_with_boot_ticks([20_000, 31_000, 42_000])
    try:
        for world in (wrapping, plain):
            fly_to_run(world)
            assert world.t_ms < 38_000
            while world.t_ms < 50_000:
                world.advance(100)
                assert world.states() == ["RUN"] * 3, (world.t_ms, world.states())
                assert [world.last_error(k) for k in range(3)] == [0, 0, 0]
                assert [int(d.log_get("phasebal.npeers")) for d in world.drones] == [2, 2, 2]
        assert all(d.tick < 20_000 for d in wrapping.drones)  # every tick did wrap
        err_wrap, err_plain = gap_error(phases(wrapping)), gap_error(phases(plain))
        assert err_wrap < 0.02 and err_plain < 0.02, (err_wrap, err_plain)
        for world in (wrapping, plain):
            world.command(Command.LAND)
            assert world.wait_for(lambda s: s == ["IDLE"] * 3, 8.0)
            assert [d.hl_refusals() for d in world.drones] == [0, 0, 0]
    finally:
        wrapping.close()
        plain.close()


def beacon(sender: int, system_id: int, mission_id: int, phase: float = 1.0) -> bytes:
    """A PB_BEACON framed as it would cross the air, without the sender's own checks."""
    cls = protocol.MESSAGES["PB_BEACON"]
    msg = cls(curve_phase=phase, mission_id=mission_id, sender=sender, state=6, flags=0)
    return bytes(msg.pack(gen.MAVLink(None, srcSystem=system_id, srcComponent=1)))


@pytest.fixture
def drone1_silent():
    m = MISSIONS["circle"]
    world = SimulatedWorld(m["law"], m["starts"], settings=AppSettings(limits(heading_mode="yaw")),
                           seed=1)
    fly_to_run(world)
    world.beacons_enabled[1] = False
    world.advance(int(1000 * (m["law"].peer_timeout_s + 0.5)))
    assert int(world.drones[0].log_get("phasebal.npeers")) == 1
    yield world
    world.close()


def feed(world, frame: bytes, seconds: float = 1.0) -> list[int]:
    """Deliver ``frame`` to drone 0 every 40 ms; its npeers after each."""
    seen = []
    for _ in range(int(seconds / 0.04)):
        world.drones[0].p2p_deliver(BEACON_PORT, frame, world.drones[0].tick + 1)
        world.advance(40)
        seen.append(int(world.drones[0].log_get("phasebal.npeers")))
    return seen


@pytest.mark.parametrize("sender, system_id, mission_id", [
    (1, 3, 1),    # drone 2's id claims index 1
    (1, 255, 1),  # the ground's id claims index 1
    (1, 2, 999),  # index 1 from drone 1's id, but another mission
])
def test_that_a_drone_ignores_beacons_it_must_not_believe(drone1_silent, sender, system_id,
                                                           mission_id):
    assert set(feed(drone1_silent, beacon(sender, system_id, mission_id))) == {1}
    assert drone1_silent.states() == ["RUN"] * 3


def test_that_a_true_beacon_of_the_silent_peer_is_heard_again(drone1_silent):
    assert feed(drone1_silent, beacon(1, 2, 1))[-1] == 2
