"""Configurations of another protocol version, or invalid ones, are refused readably."""

from __future__ import annotations

import dataclasses

from app_flights import make_world
from phasebal.protocol import PROTOCOL_VERSION, Command, Sender, config_packets
from phasebal.protocol.wire import MESSAGES, _crc16

RESULT_VERSION_MISMATCH, RESULT_CONFIG_INCOMPLETE, RESULT_CONFIG_INVALID = 1, 3, 5
ERR_U_MAX, ERR_START_TUBE, ERR_VERSION = 11, 70, 88


def acks(world, k, name):
    return [p for p in world.received[k] if p.name == name]


def status(world, k):
    word = world.drones[k].param_get("phasebal.status")
    return {"state": word & 0xFF, "last_error": (word >> 8) & 0xFF}


def test_that_a_command_of_another_protocol_version_is_refused():
    world = make_world()
    try:
        frame = Sender().encode(
            "PB_HELLO", protocol_version=PROTOCOL_VERSION, peer_version=0, role=1, result=0
        )
        world.send(0, frame)
        raw = bytearray(Sender().command(1, Command.TAKEOFF))
        raw[6 + 3] = PROTOCOL_VERSION + 1  # protocol_version field of PB_COMMAND
        crc = _crc16(bytes(raw[:-2]), MESSAGES["PB_COMMAND"].crc_extra)
        raw[-2:] = crc.to_bytes(2, "little")
        world.send(0, bytes(raw))
        world.advance(400)
        ack = [a for a in acks(world, 0, "PB_COMMAND_ACK") if a["command"] == int(Command.TAKEOFF)][
            -1
        ]
        assert ack["result"] == RESULT_VERSION_MISMATCH
        assert status(world, 0) == {"state": 0, "last_error": ERR_VERSION}
    finally:
        world.close()


def test_that_a_configuration_of_another_layout_is_refused():
    world = make_world()
    try:
        for frame in config_packets(world.mission_config(0), world.ground[0])[:-1]:
            bad = bytearray(frame)
            bad[-1] ^= 0x5A  # another CRC_EXTRA: another protocol definition
            world.send(0, bytes(bad))
            world.advance(2)
        world.send(0, config_packets(world.mission_config(0), Sender())[-1])
        world.advance(400)
        ack = acks(world, 0, "PB_CONFIG_ACK")[-1]
        assert ack["result"] == RESULT_CONFIG_INCOMPLETE and ack["detail"] == 0
        assert status(world, 0) == {"state": 0, "last_error": ERR_VERSION}
        assert world.drones[0].log_get("phasebal.lastErr") == ERR_VERSION
    finally:
        world.close()


def test_that_an_invalid_law_is_refused_naming_the_field():
    world = make_world()
    try:
        world.law = dataclasses.replace(world.law, u_max=0.5)  # below v kappa_max = 1
        world.upload(0)
        world.advance(400)
        ack = acks(world, 0, "PB_CONFIG_ACK")[-1]
        assert (ack["result"], ack["detail"]) == (RESULT_CONFIG_INVALID, ERR_U_MAX)
        assert status(world, 0) == {"state": 0, "last_error": ERR_U_MAX}
        world.command(Command.TAKEOFF, 0)
        world.advance(300)
        takeoff = [
            a for a in acks(world, 0, "PB_COMMAND_ACK") if a["command"] == int(Command.TAKEOFF)
        ]
        assert takeoff[-1]["result"] != 0
        assert world.drones[0].truth()["z"] == 0.0
    finally:
        world.close()


def test_that_a_start_outside_the_tube_is_refused():
    world = make_world()
    try:
        world.starts[1] = (0.0, 2.5, 0.0)
        world.upload(1)
        world.advance(400)
        ack = acks(world, 1, "PB_CONFIG_ACK")[-1]
        assert (ack["result"], ack["detail"]) == (RESULT_CONFIG_INVALID, ERR_START_TUBE)
        assert world.states()[1] == "IDLE"
    finally:
        world.close()
