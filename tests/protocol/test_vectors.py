"""Shared byte-exact vectors (protocol/vectors/vectors.json) on both codecs."""

from __future__ import annotations

import ctypes
import json
import zlib
from pathlib import Path

import c_wire
import pytest
from phasebal import protocol
from phasebal.core import _LawConfig
from phasebal.protocol import wire
from phasebal.protocol.generated import phasebal as gen

VECTORS = Path(__file__).resolve().parents[2] / "protocol" / "vectors" / "vectors.json"


class MissionConfig(ctypes.Structure):
    """Mirror of pbMissionConfig_t."""

    _fields_ = [
        ("missionId", ctypes.c_uint16),
        ("configCrc", ctypes.c_uint32),
        ("law", _LawConfig),
        ("height", ctypes.c_float),
        ("agentIndex", ctypes.c_int32),
        ("headingMode", ctypes.c_int32),
        ("arenaMin", ctypes.c_float * 3),
        ("arenaMax", ctypes.c_float * 3),
        ("mocapTimeoutMs", ctypes.c_uint32),
        ("heartbeatTimeoutMs", ctypes.c_uint32),
        ("tubeMargin", ctypes.c_float),
        ("batteryMinV", ctypes.c_float),
        ("startX", ctypes.c_float),
        ("startY", ctypes.c_float),
        ("startHeading", ctypes.c_float),
        ("takeoffDurationS", ctypes.c_float),
        ("landDurationS", ctypes.c_float),
        ("gotoSpeed", ctypes.c_float),
        ("runLimitS", ctypes.c_float),
        ("positioningSystem", ctypes.c_int32),
        ("groundLink", ctypes.c_int32),
        ("positionStdMaxM", ctypes.c_float),
        ("healthTimeoutMs", ctypes.c_uint32),
        ("minBaseStations", ctypes.c_int32),
    ]


def _ids(items):
    return [v["name"] for v in items]


def pytest_generate_tests(metafunc):
    doc = json.loads(VECTORS.read_text())
    for key in ("valid", "invalid", "config_sequences"):
        if key in metafunc.fixturenames:
            metafunc.parametrize(key, doc[key], ids=_ids(doc[key]))


def test_that_the_vectors_are_for_this_protocol_version():
    assert json.loads(VECTORS.read_text())["protocol_version"] == protocol.PROTOCOL_VERSION


def test_that_python_decodes_every_valid_vector_and_reencodes_it_byte_exact(valid):
    frame = bytes.fromhex(valid["hex"])
    packet = protocol.decode(frame)
    assert packet.name == valid["message"]
    assert (packet.seq, packet.system_id, packet.component_id) == (
        valid["seq"],
        valid["system_id"],
        valid["component_id"],
    )
    assert packet.fields == valid["fields"]
    again = protocol.encode(
        valid["message"],
        valid["fields"],
        seq=valid["seq"],
        system_id=valid["system_id"],
        component_id=valid["component_id"],
    )
    assert again == frame


def test_that_pymavlink_itself_agrees_with_every_valid_vector(valid):
    frame = bytes.fromhex(valid["hex"])
    mav = gen.MAVLink(None, srcSystem=valid["system_id"], srcComponent=valid["component_id"])
    msg = protocol.MESSAGES[valid["message"]](**valid["fields"])
    mav.seq = valid["seq"]
    assert msg.pack(mav) == frame


def test_that_c_decodes_every_valid_vector_and_reencodes_it_byte_exact(valid):
    frame = bytes.fromhex(valid["hex"])
    reason, msg = c_wire.decode(frame)
    assert c_wire.LIB.pbWireReasonName(reason).decode() == "OK"
    assert protocol.wire._BY_ID[msg.msgId].msgname == valid["message"]
    assert (msg.seq, msg.sysId, msg.compId) == (
        valid["seq"],
        valid["system_id"],
        valid["component_id"],
    )
    assert c_wire.fields_of(msg) == valid["fields"]
    reason, again = c_wire.encode(msg)
    assert reason == 0 and again == frame
    reason, _ = c_wire.encode(msg, cap=len(frame) - 1)
    assert reason == protocol.Reason.BUFFER


def test_that_python_rejects_every_invalid_vector_with_its_reason(invalid):
    frame = bytes.fromhex(invalid["hex"])
    reason, field = protocol.check(frame)
    assert (reason.name, field) == (invalid["reason"], invalid["field"])
    with pytest.raises(protocol.WireError) as err:
        protocol.decode(frame)
    assert err.value.reason == reason


def test_that_c_rejects_every_invalid_vector_with_its_reason(invalid):
    frame = bytes.fromhex(invalid["hex"])
    reason, msg = c_wire.decode(frame)
    assert c_wire.LIB.pbWireReasonName(reason).decode() == invalid["reason"]
    assert c_wire.field_name(msg) == invalid["field"]


def test_that_both_codecs_compute_the_same_config_crc(config_sequences):
    for hexframe in config_sequences["frames"]:
        payload = bytes.fromhex(hexframe)[6:-2]
        assert c_wire.LIB.pbWireCrc32(payload, len(payload), 0) == zlib.crc32(payload)


def test_that_the_drone_assembles_only_a_complete_unmixed_config(config_sequences):
    assembly = c_wire.Assembly()
    c_wire.LIB.pbWireConfigReset(ctypes.byref(assembly))
    *parts, commit_hex = config_sequences["frames"]
    for hexframe in parts:
        reason, msg = c_wire.decode(bytes.fromhex(hexframe))
        assert reason == 0
        assert c_wire.LIB.pbWireConfigAddPart(ctypes.byref(assembly), ctypes.byref(msg)) == 0
    reason, commit = c_wire.decode(bytes.fromhex(commit_hex))
    assert reason == 0
    out = MissionConfig()
    crc_held = ctypes.c_uint32(123)
    result = c_wire.LIB.pbWireConfigCommit(
        ctypes.byref(assembly),
        ctypes.addressof(commit.body),
        ctypes.byref(out),
        ctypes.byref(crc_held),
    )
    assert protocol.Result(result).name == config_sequences["result"]
    assert crc_held.value == config_sequences["crc_held"]
    if result != protocol.Result.OK:
        assert out.missionId == 0  # untouched
        return
    want = config_sequences["config"]
    law, curve = out.law, out.law.curve
    got = dict(
        missionId=out.missionId,
        configCrc=out.configCrc,
        kind=curve.kind,
        direction=curve.direction,
        a=curve.a,
        b=curve.b,
        centerX=curve.centerX,
        centerY=curve.centerY,
        rotation=curve.rotation,
        kc=law.kc,
        k=law.k,
        delta=law.delta,
        speed=law.speed,
        uMax=law.uMax,
        rateHz=law.rateHz,
        nAgents=law.nAgents,
        harmonics=law.harmonics,
        peerTimeoutS=law.peerTimeoutS,
        sampledCorrection=law.sampledCorrection,
        height=out.height,
        agentIndex=out.agentIndex,
        headingMode=out.headingMode,
        arenaMin=list(out.arenaMin),
        arenaMax=list(out.arenaMax),
        mocapTimeoutMs=out.mocapTimeoutMs,
        heartbeatTimeoutMs=out.heartbeatTimeoutMs,
        tubeMargin=out.tubeMargin,
        batteryMinV=out.batteryMinV,
        startX=out.startX,
        startY=out.startY,
        startHeading=out.startHeading,
        takeoffDurationS=out.takeoffDurationS,
        landDurationS=out.landDurationS,
        gotoSpeed=out.gotoSpeed,
        runLimitS=out.runLimitS,
        positioningSystem=out.positioningSystem,
        groundLink=out.groundLink,
        positionStdMaxM=out.positionStdMaxM,
        healthTimeoutMs=out.healthTimeoutMs,
        minBaseStations=out.minBaseStations,
    )
    assert got == want


def test_that_the_mission_config_struct_mirror_matches_c():
    assert ctypes.sizeof(MissionConfig) == c_wire.LIB.pbWireHostSizeof(4)


def _doc():
    return json.loads(VECTORS.read_text())


def test_that_the_timing_part_has_valid_and_invalid_vectors():
    doc = _doc()
    timing = [v for v in doc["valid"] if v["message"] == "PB_CFG_TIMING"]
    assert len(timing) >= 2
    refused = {(v["reason"], v["field"]) for v in doc["invalid"] if v["name"].startswith("timing_")}
    for field in ("takeoff_s", "land_s", "goto_speed", "run_limit_s"):
        assert ("RANGE", field) in refused and ("NOT_FINITE", field) in refused


@pytest.mark.parametrize("field, bounds", [
    ("takeoff_s", wire.HL_DURATION_RANGE_S), ("land_s", wire.HL_DURATION_RANGE_S),
    ("goto_speed", wire.GOTO_SPEED_RANGE), ("run_limit_s", wire.RUN_LIMIT_RANGE_S)])
def test_that_c_and_python_take_the_timing_ranges_from_the_one_definition(field, bounds):
    """phasebal.xml's PB_CFG_RANGE: the C decoder accepts both bounds Python accepts, and
    refuses the float32 just outside each, as Python does."""
    import numpy as np

    good = dict(takeoff_s=2.0, land_s=2.5, goto_speed=0.5, run_limit_s=60.0, mission_id=1)
    lo, hi = bounds
    outside = (float(np.nextafter(np.float32(lo), np.float32(-np.inf))),
               float(np.nextafter(np.float32(hi), np.float32(np.inf))))
    for value, accepted in ((lo, True), (hi, True), (outside[0], False), (outside[1], False)):
        # Built without the sender's checks (as protocol/vectors/build_vectors.py does).
        cls = wire.MESSAGES["PB_CFG_TIMING"]
        fields = {**good, field: value}
        payload = cls.unpacker.pack(*(fields[n] for n in cls.ordered_fieldnames))
        body = bytes([0xFE, len(payload), 0, 255, 1, cls.id]) + payload
        frame = body + wire._crc16(body, cls.crc_extra).to_bytes(2, "little")
        reason, msg = c_wire.decode(frame)
        assert (reason == 0) is accepted, (field, value, reason)
        if not accepted:
            assert c_wire.field_name(msg) == field
            with pytest.raises(protocol.WireError, match=field):
                protocol.decode(frame)
        else:
            assert protocol.decode(frame)[field] == value


def test_that_a_version_one_upload_without_the_timing_part_is_incomplete():
    seq = {s["name"]: s for s in _doc()["config_sequences"]}["missing_timing"]
    names = [protocol.decode(bytes.fromhex(f)).name for f in seq["frames"]]
    assert "PB_CFG_TIMING" not in names and names[-1] == "PB_CFG_COMMIT"
    assert seq["result"] == "CONFIG_INCOMPLETE"


def test_that_the_drone_reports_which_parts_it_held_when_incomplete():
    # PB_CONFIG_ACK's detail for CONFIG_INCOMPLETE is the parts-held mask; timing is bit 5.
    seq = {s["name"]: s for s in _doc()["config_sequences"]}["missing_timing"]
    assembly = c_wire.Assembly()
    c_wire.LIB.pbWireConfigReset(ctypes.byref(assembly))
    for hexframe in seq["frames"][:-1]:
        _, msg = c_wire.decode(bytes.fromhex(hexframe))
        c_wire.LIB.pbWireConfigAddPart(ctypes.byref(assembly), ctypes.byref(msg))
    assert bytes(assembly.raw)[2] == 0b011111  # missionId (2 bytes), then partsHeld
