"""The mission's take-off, go-to-start and landing timing reaches the app (PB_CFG_TIMING, v2).

Lock-step SimulatedWorld (the C app on the host), so simulated seconds cost milliseconds.
"""

from __future__ import annotations

import math

import pytest
from app_flights import make_world
from phasebal.protocol import Command, config_packets
from phasebal.protocol.wire import MESSAGES, _crc16

RESULT_CONFIG_INCOMPLETE = 3
ALL_V1_PARTS = 0b011111  # curve, law, flight, safety, start; timing (bit 5) missing


def _configured(world) -> None:
    world.advance(100)
    world.upload()
    assert world.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0), world.states()


def _seconds_until(world, state: str, timeout_s: float) -> float:
    t0 = world.t_ms
    assert world.wait_for(lambda s: all(x == state for x in s), timeout_s), world.states()
    return (world.t_ms - t0) / 1000.0


@pytest.mark.parametrize("takeoff_s", [2.0, 3.0])
def test_that_the_configured_takeoff_duration_is_flown(takeoff_s):
    world = make_world(takeoff_s=takeoff_s)
    try:
        _configured(world)
        t0 = world.t_ms / 1000.0
        world.command(Command.TAKEOFF)
        took = _seconds_until(world, "HOVER", takeoff_s + 4.0)
        assert took == pytest.approx(takeoff_s, abs=0.1)
        # The climb itself, not only the state change, takes the configured time.
        rows = [r for r in world.rows if r["agent"] == "cf1" and r["t"] >= t0]
        half = next(r["t"] for r in rows if r["z"] >= 0.5 * world.settings.limits.height) - t0
        assert half == pytest.approx(takeoff_s / 2.0, abs=0.25)
    finally:
        world.close()


def test_that_the_configured_goto_speed_and_landing_duration_are_flown():
    durations = {}
    for goto_speed, land_s in ((0.5, 2.5), (1.0, 4.0)):
        world = make_world(goto_speed=goto_speed, land_s=land_s)
        try:
            _configured(world)
            world.command(Command.TAKEOFF)
            _seconds_until(world, "HOVER", 8.0)
            here = world.drones[0].truth()
            start = world.starts[0]
            world.command(Command.GO_TO_START)
            goto = _seconds_until(world, "HOLD", 20.0)
            world.command(Command.LAND)
            land = _seconds_until(world, "IDLE", land_s + 4.0)
            durations[goto_speed] = goto
            assert land == pytest.approx(land_s, abs=0.1)
            farthest = max(
                math.dist(p, s[:2]) for p, s in zip(world.pads, world.starts, strict=True)
            )
            assert goto == pytest.approx(max(1.0, farthest / goto_speed), rel=0.15)
            assert math.dist((here["x"], here["y"]), start[:2]) > 0.5
        finally:
            world.close()
    assert durations[1.0] < 0.6 * durations[0.5]


def test_that_an_upload_without_the_timing_part_is_incomplete():
    # What a protocol v1 ground station would send: five parts and a commit.
    world = make_world()
    try:
        world.advance(100)
        frames = config_packets(world.mission_config(0), world.ground[0])
        for frame in frames[:5] + frames[-1:]:
            world.send(0, frame)
            world.advance(2)
        world.advance(400)
        ack = [p for p in world.received[0] if p.name == "PB_CONFIG_ACK"][-1]
        assert (ack["result"], ack["detail"]) == (RESULT_CONFIG_INCOMPLETE, ALL_V1_PARTS)
        assert world.states()[0] == "IDLE"
    finally:
        world.close()


def test_that_a_timing_part_out_of_range_is_not_held():
    # A frame the ground's encoder refuses to build (take-off 12 s), forged with a good CRC.
    world = make_world()
    try:
        world.advance(100)
        frames = config_packets(world.mission_config(0), world.ground[0])
        timing = bytearray(frames[5])
        assert timing[5] == MESSAGES["PB_CFG_TIMING"].id
        timing[6:10] = bytes.fromhex("00004041")  # takeoff_s = 12.0 (float32 LE)
        timing[-2:] = _crc16(bytes(timing[:-2]), MESSAGES["PB_CFG_TIMING"].crc_extra).to_bytes(
            2, "little"
        )
        for frame in [*frames[:5], bytes(timing), frames[-1]]:
            world.send(0, frame)
            world.advance(2)
        world.advance(400)
        ack = [p for p in world.received[0] if p.name == "PB_CONFIG_ACK"][-1]
        assert (ack["result"], ack["detail"]) == (RESULT_CONFIG_INCOMPLETE, ALL_V1_PARTS)
    finally:
        world.close()
