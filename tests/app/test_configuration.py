"""Configurations of another protocol version, or invalid ones, are refused readably."""

from __future__ import annotations

import dataclasses

from app_flights import make_sim
from phasebal.protocol import PROTOCOL_VERSION, Command, Sender, config_packets
from phasebal.protocol.wire import MESSAGES, _crc16

RESULT_VERSION_MISMATCH, RESULT_CONFIG_INCOMPLETE, RESULT_CONFIG_INVALID = 1, 3, 5
ERR_U_MAX, ERR_START_TUBE, ERR_VERSION = 11, 70, 88


def acks(sim, k, name):
    return [p for p in sim.received[k] if p.name == name]


def status(sim, k):
    word = sim.drones[k].param_get("phasebal.status")
    return {"state": word & 0xFF, "last_error": (word >> 8) & 0xFF}


def test_that_a_command_of_another_protocol_version_is_refused():
    sim = make_sim()
    try:
        frame = Sender().encode(
            "PB_HELLO", protocol_version=PROTOCOL_VERSION, peer_version=0, role=1, result=0
        )
        sim.send(0, frame)
        raw = bytearray(Sender().command(1, Command.TAKEOFF))
        raw[6 + 3] = PROTOCOL_VERSION + 1  # protocol_version field of PB_COMMAND
        crc = _crc16(bytes(raw[:-2]), MESSAGES["PB_COMMAND"].crc_extra)
        raw[-2:] = crc.to_bytes(2, "little")
        sim.send(0, bytes(raw))
        sim.advance(400)
        ack = [a for a in acks(sim, 0, "PB_COMMAND_ACK") if a["command"] == int(Command.TAKEOFF)][
            -1
        ]
        assert ack["result"] == RESULT_VERSION_MISMATCH
        assert status(sim, 0) == {"state": 0, "last_error": ERR_VERSION}
    finally:
        sim.close()


def test_that_a_configuration_of_another_layout_is_refused():
    sim = make_sim()
    try:
        for frame in config_packets(sim.mission_config(0), sim.ground[0])[:-1]:
            bad = bytearray(frame)
            bad[-1] ^= 0x5A  # another CRC_EXTRA: another protocol definition
            sim.send(0, bytes(bad))
            sim.advance(2)
        sim.send(0, config_packets(sim.mission_config(0), Sender())[-1])
        sim.advance(400)
        ack = acks(sim, 0, "PB_CONFIG_ACK")[-1]
        assert ack["result"] == RESULT_CONFIG_INCOMPLETE and ack["detail"] == 0
        assert status(sim, 0) == {"state": 0, "last_error": ERR_VERSION}
        assert sim.drones[0].log_get("phasebal.lastErr") == ERR_VERSION
    finally:
        sim.close()


def test_that_an_invalid_law_is_refused_naming_the_field():
    sim = make_sim()
    try:
        sim.law = dataclasses.replace(sim.law, u_max=0.5)  # below v kappa_max = 1
        sim.upload(0)
        sim.advance(400)
        ack = acks(sim, 0, "PB_CONFIG_ACK")[-1]
        assert (ack["result"], ack["detail"]) == (RESULT_CONFIG_INVALID, ERR_U_MAX)
        assert status(sim, 0) == {"state": 0, "last_error": ERR_U_MAX}
        sim.command(Command.TAKEOFF, 0)
        sim.advance(300)
        takeoff = [
            a for a in acks(sim, 0, "PB_COMMAND_ACK") if a["command"] == int(Command.TAKEOFF)
        ]
        assert takeoff[-1]["result"] != 0
        assert sim.drones[0].truth()["z"] == 0.0
    finally:
        sim.close()


def test_that_a_start_outside_the_tube_is_refused():
    sim = make_sim()
    try:
        sim.starts[1] = (0.0, 2.5, 0.0)
        sim.upload(1)
        sim.advance(400)
        ack = acks(sim, 1, "PB_CONFIG_ACK")[-1]
        assert (ack["result"], ack["detail"]) == (RESULT_CONFIG_INVALID, ERR_START_TUBE)
        assert sim.states()[1] == "IDLE"
    finally:
        sim.close()
