"""The definition itself: channel budgets, the frozen hello, generated code up to date."""

from __future__ import annotations

import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest
from phasebal import protocol
from phasebal.protocol.generated import phasebal as gen

REPO = Path(__file__).resolve().parents[2]
P2P_MESSAGES = {"PB_BEACON"}
INCLUDES = [
    REPO / "protocol" / "c",
    REPO / "protocol" / "generated" / "c",
    REPO / "firmware" / "app_phasebal" / "src",
]


@pytest.mark.parametrize("name", sorted(protocol.MESSAGES))
def test_that_every_message_fits_its_channel(name):
    limit = protocol.P2P_MTU if name in P2P_MESSAGES else protocol.APPCHANNEL_MTU
    assert protocol.frame_size(name) <= limit
    assert protocol.frame_size(name) <= protocol.APPCHANNEL_MTU  # any message may use either link


def test_that_the_beacon_is_small_enough_for_twenty_hertz_from_every_drone():
    # 17 bytes at 20 Hz is 340 B/s per drone: well within one P2P slot per 50 ms.
    assert protocol.frame_size("PB_BEACON") <= 20


def test_that_the_hello_message_is_frozen():
    # A drone and a ground station of any two versions must parse each other's
    # PB_HELLO, so its id, layout and CRC_EXTRA never change.
    hello = protocol.MESSAGES["PB_HELLO"]
    assert hello.id == 0
    assert hello.ordered_fieldnames == ["protocol_version", "peer_version", "role", "result"]
    assert hello.crc_extra == 14


def test_that_a_mismatched_drone_is_refused_with_both_versions_named():
    theirs = protocol.PROTOCOL_VERSION + 1
    fields = dict(
        protocol_version=theirs,
        peer_version=protocol.PROTOCOL_VERSION,
        role=2,
        result=protocol.Result.VERSION_MISMATCH,
    )
    cls = protocol.MESSAGES["PB_HELLO"]
    frame = cls(**fields).pack(gen.MAVLink(None, srcSystem=3, srcComponent=1))
    with pytest.raises(protocol.VersionMismatchError) as err:
        protocol.decode(frame)
    assert (err.value.ours, err.value.theirs) == (protocol.PROTOCOL_VERSION, theirs)
    assert f"version {protocol.PROTOCOL_VERSION}" in str(err.value) and str(theirs) in str(
        err.value
    )


def test_that_the_drone_hello_reply_is_accepted():
    reply = protocol.encode(
        "PB_HELLO",
        dict(
            protocol_version=protocol.PROTOCOL_VERSION,
            peer_version=protocol.PROTOCOL_VERSION,
            role=2,
            result=0,
        ),
        system_id=3,
    )
    protocol.check_hello_reply(protocol.decode(reply))


def test_that_the_sender_numbers_its_frames_and_wraps():
    sender = protocol.Sender(system_id=255)
    sender.seq = 255
    first = protocol.decode(sender.command(7, protocol.Command.HEARTBEAT))
    second = protocol.decode(sender.hello())
    assert (first.seq, second.seq) == (255, 0)


def test_that_out_of_range_fields_are_not_sent():
    with pytest.raises(protocol.WireError) as err:
        protocol.encode(
            "PB_BEACON", dict(curve_phase=float("nan"), mission_id=1, sender=0, state=0, flags=0)
        )
    assert err.value.reason == protocol.Reason.NOT_FINITE and err.value.field == "curve_phase"
    with pytest.raises(protocol.WireError):
        protocol.encode(
            "PB_BEACON", dict(curve_phase=1.0, mission_id=70000, sender=0, state=0, flags=0)
        )


def test_that_a_mission_config_becomes_six_parts_and_a_checked_commit():
    from phasebal.core import CurveSpec, LawConfig, default_u_max, with_effective_u_max

    law = LawConfig(
        CurveSpec("ellipse", 1.5, 1.0),
        kc=0.5,
        k=0.3,
        delta=0.4,
        speed=0.5,
        rate_hz=50.0,
        n_agents=4,
    )
    limits = protocol.FlightLimits(
        height=1.0, heading_mode="virtual", arena_min=(-2.0, -2.0, 0.0),
        arena_max=(2.0, 2.0, 2.0), mocap_timeout_s=0.3, heartbeat_timeout_s=1.0,
        tube_margin_m=0.1, battery_min_v=3.3, takeoff_s=3.0, land_s=4.0, goto_speed=0.25,
        run_limit_s=600.0, positioning="mocap", ground_link="required", std_max_m=None,
        health_timeout_s=None, min_base_stations=None)
    cfg = protocol.MissionConfig(mission_id=9, law=with_effective_u_max(law), agent_index=1,
                                 start=(1.5, 0.0, 1.5707964), limits=limits)
    frames = protocol.config_packets(cfg, protocol.Sender())
    names = [protocol.decode(f).name for f in frames]
    assert names == [*protocol.CONFIG_PARTS, "PB_CFG_COMMIT"]
    assert all(len(f) <= protocol.APPCHANNEL_MTU for f in frames)
    sent = protocol.decode(frames[1])["u_max"]
    assert sent == pytest.approx(default_u_max(law), rel=1e-7)  # the default, resolved before
    with pytest.raises(protocol.WireError, match="u_max"):  # the codec does not guess it
        protocol.config_parts(replace(cfg, law=law))
    for system, missing in (("lighthouse", "std_max_m"), ("loco", "health_timeout_s")):
        given = dict(std_max_m=0.1, health_timeout_s=0.5, min_base_stations=2)
        onboard = replace(limits, positioning=system, **{**given, missing: None})
        with pytest.raises(protocol.WireError, match=missing):  # no value made up for it
            protocol.config_parts(replace(cfg, limits=onboard))
    # MoCap has no health timeout of its own: the pose-age timeout goes in its place.
    positioning = dict(protocol.config_parts(cfg))["PB_CFG_POSITIONING"]
    assert (positioning["health_timeout_ms"], positioning["std_max_mm"],
            positioning["min_base_stations"]) == (300, 0, 0)
    timing = protocol.decode(frames[5])
    assert (timing["takeoff_s"], timing["land_s"], timing["goto_speed"]) == (3.0, 4.0, 0.25)
    assert protocol.decode(frames[-1])["config_crc"] == protocol.config_crc(
        protocol.config_parts(cfg)
    )


def test_that_the_generated_code_is_up_to_date():
    stamp = (REPO / "protocol" / "generated" / "c" / "STAMP").read_text()
    import hashlib

    xml_hash = hashlib.sha256((REPO / "protocol" / "phasebal.xml").read_bytes()).hexdigest()
    assert f"xml_sha256 {xml_hash}" in stamp, (
        "phasebal.xml changed: run python protocol/generate.py"
    )
    from importlib import metadata

    if f"pymavlink {metadata.version('pymavlink')}\n" not in stamp:
        pytest.skip("another pymavlink version generated the tree; the XML hash matched")
    done = subprocess.run(
        [sys.executable, str(REPO / "protocol" / "generate.py"), "--check"],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stdout + done.stderr


def test_that_the_definition_validates_against_the_mavlink_schema():
    pytest.importorskip("lxml")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "pymavlink.tools.mavgen",
            "--lang",
            "Python3",
            "--wire-protocol",
            "1.0",
            "-o",
            "/dev/null",
            str(REPO / "protocol" / "phasebal.xml"),
        ],
        capture_output=True,
        text=True,
    )
    assert "ERROR" not in done.stdout + done.stderr


@pytest.mark.skipif(shutil.which("arm-none-eabi-gcc") is None, reason="arm-none-eabi-gcc missing")
def test_that_the_codec_builds_for_the_crazyflie_without_double_math(tmp_path):
    # The firmware's flags and the forbidden symbols live once, in tools/arm_check.py.
    sys.path.insert(0, str(REPO / "tools"))
    import arm_check

    source = REPO / "protocol" / "c" / "pb_wire.c"
    assert arm_check.check([source], INCLUDES) == []
    obj = tmp_path / "pb_wire.o"
    subprocess.run(
        ["arm-none-eabi-gcc", *arm_check.FIRMWARE_FLAGS, *[f"-I{p}" for p in INCLUDES],
         "-c", str(source), "-o", str(obj)],
        check=True,
    )
    undefined = subprocess.run(
        ["arm-none-eabi-nm", "-u", str(obj)], capture_output=True, text=True, check=True
    ).stdout.split()
    # No static state and no library beyond the two the app links anyway.
    assert set(undefined) - {"U"} <= {"memcpy", "memset"}


def test_that_the_timing_part_fits_an_app_channel_frame():
    assert protocol.frame_size("PB_CFG_TIMING") == 26  # v3 added run_limit_s (float)
    assert protocol.CONFIG_PARTS[-2] == "PB_CFG_TIMING" and len(protocol.CONFIG_PARTS) == 7


def test_that_the_positioning_part_fits_and_is_the_last_part():
    assert protocol.frame_size("PB_CFG_POSITIONING") == 17  # v4: 9-byte payload
    assert protocol.CONFIG_PARTS[-1] == "PB_CFG_POSITIONING"
    assert protocol.frame_size("PB_STATUS") == 30  # v4 added the position byte: a full packet


@pytest.mark.parametrize(
    "field,value,reason",
    [
        ("takeoff_s", 0.49, "RANGE"),
        ("takeoff_s", 10.01, "RANGE"),
        ("land_s", 0.0, "RANGE"),
        ("goto_speed", 0.09, "RANGE"),
        ("goto_speed", 2.01, "RANGE"),
        ("land_s", float("nan"), "NOT_FINITE"),
        ("goto_speed", float("inf"), "NOT_FINITE"),
        ("run_limit_s", 0.99, "RANGE"),
        ("run_limit_s", 3600.5, "RANGE"),
        ("run_limit_s", float("nan"), "NOT_FINITE"),
    ],
)
def test_that_timing_outside_its_range_is_not_sent(field, value, reason):
    fields = dict(takeoff_s=2.0, land_s=2.5, goto_speed=0.5, run_limit_s=30.0, mission_id=1)
    fields[field] = value
    with pytest.raises(protocol.WireError) as err:
        protocol.encode("PB_CFG_TIMING", fields)
    assert (err.value.reason.name, err.value.field) == (reason, field)
