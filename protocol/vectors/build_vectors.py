#!/usr/bin/env python3
"""Rebuild protocol/vectors/vectors.json (run after changing protocol/phasebal.xml).

    PYTHONPATH=ground python protocol/vectors/build_vectors.py

Valid frames are built with the Python codec and cross-checked against
pymavlink's own MAVLink v1 parser; invalid frames are mutations of valid ones
with the reason both decoders must give. Float fields are float32 values, so
the decoded fields compare exactly. Review the diff: these bytes are the
contract between the drone and the ground station.
"""

from __future__ import annotations

import json
import math
import struct
from pathlib import Path

from phasebal.protocol import wire
from phasebal.protocol.generated import phasebal as gen

OUT = Path(__file__).with_name("vectors.json")
V = wire.PROTOCOL_VERSION


def f32(x: float) -> float:
    """x rounded to float32."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def f32_below(x: float) -> float:
    """The largest float32 below the positive float32 x."""
    (bits,) = struct.unpack("<I", struct.pack("<f", x))
    return struct.unpack("<f", struct.pack("<I", bits - 1))[0]


def recrc(frame: bytes) -> bytes:
    """Frame with its CRC recomputed (to build frames whose only fault is a field)."""
    cls = gen.mavlink_map[frame[5]]
    body = frame[:-2]
    return body + wire._crc16(body, cls.crc_extra).to_bytes(2, "little")


def raw(name: str, fields: dict, seq: int = 0, sysid: int = 255) -> bytes:
    """Frame without the field checks (for out-of-range vectors)."""
    cls = wire.MESSAGES[name]
    payload = cls.unpacker.pack(*(fields[n] for n in cls.ordered_fieldnames))
    return recrc(bytes([0xFE, len(payload), seq, sysid, 1, cls.id]) + payload + b"\0\0")


MISSION = 7
CURVE = dict(a=1.5, b=1.0, center_x=0.25, center_y=-0.5, rotation=f32(0.3), mission_id=MISSION)
LAW = dict(kc=0.5, k=0.25, delta=0.375, speed=0.5, u_max=1.125, mission_id=MISSION)
FLIGHT = dict(
    height=1.0,
    rate_hz=50.0,
    peer_timeout_s=0.5,
    mission_id=MISSION,
    curve_kind=1,
    direction=-1,
    n_agents=6,
    agent_index=2,
    harmonics=-1,
    heading_mode=1,
    sampled_correction=1,
)
SAFETY = dict(
    arena_min_x=-2500,
    arena_min_y=-2000,
    arena_min_z=0,
    arena_max_x=2500,
    arena_max_y=2000,
    arena_max_z=2000,
    mission_id=MISSION,
    mocap_timeout_ms=300,
    heartbeat_timeout_ms=1000,
    tube_margin_mm=100,
    battery_min_mv=3500,
)
START = dict(start_x=1.75, start_y=0.5, start_heading=f32(math.pi / 2), mission_id=MISSION)
TIMING = dict(takeoff_s=3.0, land_s=2.25, goto_speed=0.75, run_limit_s=45.5, mission_id=MISSION)
POSITIONING = dict(std_max_mm=80, health_timeout_ms=750, mission_id=MISSION, system=1,
                   ground_link=1, min_base_stations=3)
PARTS = [
    ("PB_CFG_CURVE", CURVE),
    ("PB_CFG_LAW", LAW),
    ("PB_CFG_FLIGHT", FLIGHT),
    ("PB_CFG_SAFETY", SAFETY),
    ("PB_CFG_START", START),
    ("PB_CFG_TIMING", TIMING),
    ("PB_CFG_POSITIONING", POSITIONING),
]
CRC = wire.config_crc(PARTS)

VALID = [
    (
        "hello_ground",
        "PB_HELLO",
        dict(protocol_version=V, peer_version=0, role=1, result=0),
        0,
        255,
    ),
    (
        "hello_drone_reply",
        "PB_HELLO",
        dict(protocol_version=V, peer_version=V, role=2, result=0),
        0,
        3,
    ),
    (
        "beacon",
        "PB_BEACON",
        dict(curve_phase=f32(2.0), mission_id=MISSION, sender=2, state=6, flags=1 | 4),
        41,
        3,
    ),
    (
        "beacon_phase_two_pi",
        "PB_BEACON",
        dict(curve_phase=wire.TWO_PI_F32, mission_id=65535, sender=63, state=9, flags=15),
        255,
        64,
    ),
    (
        "command_takeoff",
        "PB_COMMAND",
        dict(mission_id=MISSION, command=1, protocol_version=V),
        5,
        255,
    ),
    (
        "command_heartbeat",
        "PB_COMMAND",
        dict(mission_id=MISSION, command=6, protocol_version=V),
        6,
        255,
    ),
    (
        "command_ack",
        "PB_COMMAND_ACK",
        dict(mission_id=MISSION, command=3, result=7, detail=0, state=1, command_seq=5),
        9,
        3,
    ),
    (
        "status",
        "PB_STATUS",
        dict(
            curve_phase=f32(4.0),
            u=f32(-0.75),
            e_norm=f32(0.0625),
            mission_id=MISSION,
            battery_mv=3987,
            state=6,
            fresh_peers=5,
            beacon_loss=12,
            last_error=0,
            flags=3 | 16,
            position=2 | (8 << 2),
        ),
        200,
        3,
    ),
    *[(f"config_{n[7:].lower()}", n, f, i, 255) for i, (n, f) in enumerate(PARTS)],
    (
        "config_timing_limits",
        "PB_CFG_TIMING",
        dict(
            takeoff_s=0.5,
            land_s=10.0,
            goto_speed=wire.GOTO_SPEED_RANGE[0],
            run_limit_s=1.0,
            mission_id=MISSION,
        ),
        9,
        255,
    ),
    (
        "config_timing_fast_goto",
        "PB_CFG_TIMING",
        dict(takeoff_s=10.0, land_s=0.5, goto_speed=2.0, run_limit_s=3600.0, mission_id=MISSION),
        10,
        255,
    ),
    (
        "config_positioning_mocap",
        "PB_CFG_POSITIONING",
        dict(std_max_mm=0, health_timeout_ms=60000, mission_id=MISSION, system=0, ground_link=0,
             min_base_stations=0),
        11,
        255,
    ),
    ("config_commit", "PB_CFG_COMMIT", dict(config_crc=CRC, mission_id=MISSION), 6, 255),
    (
        "config_ack",
        "PB_CONFIG_ACK",
        dict(config_crc=CRC, mission_id=MISSION, result=0, detail=0),
        1,
        3,
    ),
]


def main() -> None:
    """Write vectors.json."""
    mav = gen.MAVLink(None)
    valid, frames = [], {}
    for label, name, fields, seq, sysid in VALID:
        frame = wire.encode(name, fields, seq=seq, system_id=sysid)
        ref = mav.decode(bytearray(frame))  # pymavlink's own parser agrees
        assert ref.get_type() == name and ref.get_seq() == seq
        frames[label] = frame
        valid.append(
            dict(
                name=label,
                hex=frame.hex(),
                message=name,
                seq=seq,
                system_id=sysid,
                component_id=1,
                fields=fields,
            )
        )

    beacon = frames["beacon"]
    status = frames["status"]
    flight = frames["config_flight"]
    bad = []

    def add(label: str, frame: bytes, reason: str, field: str = "") -> None:
        bad.append(dict(name=label, hex=frame.hex(), reason=reason, field=field))

    add("empty", b"", "LENGTH")
    add("short_header", beacon[:7], "LENGTH")
    add("truncated", beacon[:-1], "LENGTH")
    add("trailing_byte", beacon + b"\0", "LENGTH")
    add("mavlink_v2_start_byte", b"\xfd" + beacon[1:], "FRAMING")
    add("garbage", bytes(range(17)), "FRAMING")
    add("bad_crc", beacon[:-1] + bytes([beacon[-1] ^ 0x01]), "CRC")
    add("payload_bit_flip", beacon[:8] + bytes([beacon[8] ^ 0x10]) + beacon[9:], "CRC")
    add("unknown_message", beacon[:5] + b"\x63" + beacon[6:], "UNKNOWN_MESSAGE")
    add("length_byte_lies", recrc(beacon[:1] + b"\x08" + beacon[2:-3] + beacon[-2:]), "LENGTH")
    hello = frames["hello_ground"]
    add("crc_extra_of_other_message", hello[:5] + b"\x02" + hello[6:], "CRC")
    add(
        "hello_other_version",
        raw("PB_HELLO", dict(protocol_version=V + 1, peer_version=0, role=1, result=0)),
        "VERSION",
        "protocol_version",
    )
    add(
        "command_other_version",
        raw("PB_COMMAND", dict(mission_id=MISSION, command=1, protocol_version=V + 1)),
        "VERSION",
        "protocol_version",
    )
    add(
        "command_unknown",
        raw("PB_COMMAND", dict(mission_id=MISSION, command=0, protocol_version=V)),
        "RANGE",
        "command",
    )
    add(
        "command_unknown_7",
        raw("PB_COMMAND", dict(mission_id=MISSION, command=7, protocol_version=V)),
        "RANGE",
        "command",
    )
    bdict = dict(VALID[2][2])

    def beacon_raw(change: dict, sysid: int = bdict["sender"] + 1) -> bytes:
        """A beacon from the system id its sender index implies, unless told otherwise."""
        return raw("PB_BEACON", {**bdict, **change}, sysid=sysid)

    add(
        "beacon_nan_phase",
        beacon_raw({"curve_phase": math.nan}),
        "NOT_FINITE",
        "curve_phase",
    )
    add(
        "beacon_inf_phase",
        beacon_raw({"curve_phase": math.inf}),
        "NOT_FINITE",
        "curve_phase",
    )
    add(
        "beacon_negative_phase",
        beacon_raw({"curve_phase": -0.25}),
        "RANGE",
        "curve_phase",
    )
    add(
        "beacon_phase_above_two_pi",
        beacon_raw({"curve_phase": 6.5}),
        "RANGE",
        "curve_phase",
    )
    add("beacon_mission_zero", beacon_raw({"mission_id": 0}), "RANGE", "mission_id")
    add("beacon_sender_64", beacon_raw({"sender": 64}, sysid=65), "RANGE", "sender")
    # The index in the beacon must be its sender's (system id - 1): a beacon that
    # claims another drone's index, or comes from the ground's id, is refused.
    add("beacon_sender_not_its_system_id", beacon_raw({}, sysid=5), "RANGE", "sender")
    add("beacon_from_the_ground_id", beacon_raw({}, sysid=255), "RANGE", "sender")
    add("beacon_state_10", beacon_raw({"state": 10}), "RANGE", "state")
    add("beacon_state_8_is_no_state", beacon_raw({"state": 8}), "RANGE", "state")
    add("beacon_unknown_flag", beacon_raw({"flags": 32}), "RANGE", "flags")
    sdict = dict(VALID[7][2])
    add("status_nan_u", raw("PB_STATUS", {**sdict, "u": math.nan}), "NOT_FINITE", "u")
    add("status_negative_e", raw("PB_STATUS", {**sdict, "e_norm": -1.0}), "RANGE", "e_norm")
    add("status_loss_101", raw("PB_STATUS", {**sdict, "beacon_loss": 101}), "RANGE", "beacon_loss")
    add("status_state_8", raw("PB_STATUS", {**sdict, "state": 8}), "RANGE", "state")
    add("status_position_verdict_3", raw("PB_STATUS", {**sdict, "position": 3}), "RANGE",
        "position")
    add("status_flag_32", raw("PB_STATUS", {**sdict, "flags": 32}), "RANGE", "flags")
    add("curve_inf_a", raw("PB_CFG_CURVE", {**CURVE, "a": math.inf}), "NOT_FINITE", "a")
    add("law_nan_u_max", raw("PB_CFG_LAW", {**LAW, "u_max": math.nan}), "NOT_FINITE", "u_max")
    add("flight_n_agents_0", raw("PB_CFG_FLIGHT", {**FLIGHT, "n_agents": 0}), "RANGE", "n_agents")
    add("flight_n_agents_65", raw("PB_CFG_FLIGHT", {**FLIGHT, "n_agents": 65}), "RANGE", "n_agents")
    add(
        "flight_index_not_below_n",
        raw("PB_CFG_FLIGHT", {**FLIGHT, "agent_index": 6}),
        "RANGE",
        "agent_index",
    )
    add(
        "flight_direction_0", raw("PB_CFG_FLIGHT", {**FLIGHT, "direction": 0}), "RANGE", "direction"
    )
    add(
        "flight_harmonics_33",
        raw("PB_CFG_FLIGHT", {**FLIGHT, "harmonics": 33}),
        "RANGE",
        "harmonics",
    )
    add(
        "flight_harmonics_minus_2",
        raw("PB_CFG_FLIGHT", {**FLIGHT, "harmonics": -2}),
        "RANGE",
        "harmonics",
    )
    add(
        "flight_curve_kind_2",
        raw("PB_CFG_FLIGHT", {**FLIGHT, "curve_kind": 2}),
        "RANGE",
        "curve_kind",
    )
    add(
        "flight_heading_mode_2",
        raw("PB_CFG_FLIGHT", {**FLIGHT, "heading_mode": 2}),
        "RANGE",
        "heading_mode",
    )
    add(
        "flight_sampled_2",
        raw("PB_CFG_FLIGHT", {**FLIGHT, "sampled_correction": 2}),
        "RANGE",
        "sampled_correction",
    )
    add(
        "safety_empty_arena_z",
        raw("PB_CFG_SAFETY", {**SAFETY, "arena_max_z": 0}),
        "RANGE",
        "arena_max_z",
    )
    add(
        "safety_mocap_timeout_0",
        raw("PB_CFG_SAFETY", {**SAFETY, "mocap_timeout_ms": 0}),
        "RANGE",
        "mocap_timeout_ms",
    )
    add(
        "start_nan_heading",
        raw("PB_CFG_START", {**START, "start_heading": math.nan}),
        "NOT_FINITE",
        "start_heading",
    )
    below_speed = f32_below(wire.GOTO_SPEED_RANGE[0])  # the float32 just below 0.1 m/s
    for label, change, reason, field in (
        ("timing_nan_takeoff", {"takeoff_s": math.nan}, "NOT_FINITE", "takeoff_s"),
        ("timing_inf_land", {"land_s": -math.inf}, "NOT_FINITE", "land_s"),
        ("timing_inf_goto_speed", {"goto_speed": math.inf}, "NOT_FINITE", "goto_speed"),
        ("timing_nan_land_before_bad_takeoff", {"takeoff_s": 0.0, "land_s": math.nan},
         "NOT_FINITE", "land_s"),
        ("timing_takeoff_0_4", {"takeoff_s": 0.4}, "RANGE", "takeoff_s"),
        ("timing_takeoff_10_5", {"takeoff_s": 10.5}, "RANGE", "takeoff_s"),
        ("timing_takeoff_negative", {"takeoff_s": -2.0}, "RANGE", "takeoff_s"),
        ("timing_land_0", {"land_s": 0.0}, "RANGE", "land_s"),
        ("timing_land_11", {"land_s": 11.0}, "RANGE", "land_s"),
        ("timing_goto_speed_below_0_1", {"goto_speed": below_speed}, "RANGE", "goto_speed"),
        ("timing_goto_speed_2_5", {"goto_speed": 2.5}, "RANGE", "goto_speed"),
        ("timing_nan_run_limit", {"run_limit_s": math.nan}, "NOT_FINITE", "run_limit_s"),
        ("timing_run_limit_0_5", {"run_limit_s": 0.5}, "RANGE", "run_limit_s"),
        ("timing_run_limit_3601", {"run_limit_s": 3601.0}, "RANGE", "run_limit_s"),
        ("timing_mission_zero", {"mission_id": 0}, "RANGE", "mission_id"),
    ):
        add(label, raw("PB_CFG_TIMING", {**TIMING, **change}), reason, field)
    for label, change, field in (
        ("positioning_std_10001", {"std_max_mm": 10001}, "std_max_mm"),
        ("positioning_timeout_0", {"health_timeout_ms": 0}, "health_timeout_ms"),
        ("positioning_timeout_60001", {"health_timeout_ms": 60001}, "health_timeout_ms"),
        ("positioning_mission_zero", {"mission_id": 0}, "mission_id"),
        ("positioning_system_3", {"system": 3}, "system"),
        ("positioning_ground_link_2", {"ground_link": 2}, "ground_link"),
        ("positioning_base_stations_17", {"min_base_stations": 17}, "min_base_stations"),
        ("positioning_timeout_before_system", {"health_timeout_ms": 0, "system": 9},
         "health_timeout_ms"),
    ):
        add(label, raw("PB_CFG_POSITIONING", {**POSITIONING, **change}), "RANGE", field)
    add(
        "commit_mission_zero",
        raw("PB_CFG_COMMIT", dict(config_crc=CRC, mission_id=0)),
        "RANGE",
        "mission_id",
    )
    del status, flight

    part_hex = [frames[f"config_{n[7:].lower()}"].hex() for n, _ in PARTS]
    other = raw("PB_CFG_LAW", {**LAW, "mission_id": MISSION + 1}).hex()
    edited = raw("PB_CFG_LAW", {**LAW, "k": 0.5}).hex()
    commit = frames["config_commit"].hex()
    expected = dict(
        missionId=MISSION,
        configCrc=CRC,
        kind=1,
        direction=-1,
        a=1.5,
        b=1.0,
        centerX=0.25,
        centerY=-0.5,
        rotation=CURVE["rotation"],
        kc=0.5,
        k=0.25,
        delta=0.375,
        speed=0.5,
        uMax=1.125,
        rateHz=50.0,
        nAgents=6,
        harmonics=-1,
        peerTimeoutS=0.5,
        sampledCorrection=1,
        height=1.0,
        agentIndex=2,
        headingMode=1,
        arenaMin=[f32(-2.5), f32(-2.0), 0.0],
        arenaMax=[f32(2.5), f32(2.0), f32(2.0)],
        mocapTimeoutMs=300,
        heartbeatTimeoutMs=1000,
        tubeMargin=f32(100 * f32(0.001)),
        batteryMinV=f32(3500 * f32(0.001)),
        startX=1.75,
        startY=0.5,
        startHeading=START["start_heading"],
        takeoffDurationS=3.0,
        landDurationS=2.25,
        gotoSpeed=0.75,
        runLimitS=45.5,
        positioningSystem=1,
        groundLink=1,
        positionStdMaxM=f32(80 * f32(0.001)),
        healthTimeoutMs=750,
        minBaseStations=3,
    )
    sequences = [
        dict(
            name="complete", frames=part_hex + [commit], result="OK", crc_held=CRC, config=expected
        ),
        dict(
            name="any_order",
            frames=part_hex[::-1] + [commit],
            result="OK",
            crc_held=CRC,
            config=expected,
        ),
        dict(
            name="missing_start",
            frames=part_hex[:4] + part_hex[5:] + [commit],
            result="CONFIG_INCOMPLETE",
            crc_held=0,
        ),
        dict(
            # A protocol v1 upload: the five v1 parts and a commit, no PB_CFG_TIMING.
            name="missing_timing",
            frames=part_hex[:5] + [commit],
            result="CONFIG_INCOMPLETE",
            crc_held=0,
        ),
        dict(
            # A protocol v3 upload: six parts and a commit, no PB_CFG_POSITIONING.
            name="missing_positioning",
            frames=part_hex[:6] + [commit],
            result="CONFIG_INCOMPLETE",
            crc_held=0,
        ),
        dict(
            name="other_mission_part_restarts",
            frames=part_hex[:1] + [other] + part_hex[2:] + [commit],
            result="CONFIG_INCOMPLETE",
            crc_held=0,
        ),
        dict(
            name="commit_for_replaced_mission",
            frames=part_hex + [other, commit],
            result="WRONG_MISSION",
            crc_held=0,
        ),
        dict(
            name="mixed_upload_same_mission",
            frames=part_hex[:1] + [edited] + part_hex[2:] + [commit],
            result="CONFIG_CHECKSUM",
            crc_held=wire.config_crc([PARTS[0], ("PB_CFG_LAW", {**LAW, "k": 0.5}), *PARTS[2:]]),
        ),
    ]
    doc = dict(
        comment="Generated by protocol/vectors/build_vectors.py; checked by tests/protocol on the "
        "C codec (ctypes) and the Python codec. Floats are float32 values.",
        protocol_version=V,
        valid=valid,
        invalid=bad,
        config_sequences=sequences,
    )
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {OUT}: {len(valid)} valid, {len(bad)} invalid, {len(sequences)} sequences")


if __name__ == "__main__":
    main()
