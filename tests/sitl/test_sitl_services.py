"""The CRTP services of one virtual Crazyflie, byte for byte, without sockets."""

from __future__ import annotations

import errno
import itertools
import math
import struct

import pytest
from cflib.utils.encoding import compress_quaternion
from phasebal.sitl.backend import VarType
from phasebal.sitl.crtp import LOG_FP16, PROTOCOL_VERSION, CrtpPacket, Port, convert_log_value
from phasebal.sitl.crtp_services import CrtpServices, decompress_quaternion
from phasebal.sitl.kinematic import KinematicCrazyflie

CLIENT = ("127.0.0.1", 40000)


def ask(vcf: CrtpServices, port: int, channel: int, data: bytes, now: float = 0.0):
    """Payloads of the replies to one packet, as (port, channel, payload)."""
    replies = vcf.handle_datagram(CrtpPacket(port, channel, data).to_datagram(), CLIENT, now)
    assert all(addr == CLIENT for _, addr in replies)
    return [(d[0] >> 4, d[0] & 3, d[1:]) for d, _ in replies]


@pytest.fixture
def vcf():
    return CrtpServices(KinematicCrazyflie(radio_id=7), "cf7")


def param_index(vcf: CrtpServices, name: str) -> int:
    group, var = name.split(".")
    specs = vcf.backend.param_toc()
    return next(i for i, s in enumerate(specs) if (s.group, s.name) == (group, var))


def test_that_the_scan_probe_is_answered_with_a_null_packet(vcf):
    assert vcf.handle_datagram(b"\xff", CLIENT, 0.0) == [(b"\xff", CLIENT)]
    assert vcf.clients == []  # a probe opens no link


def test_that_the_link_source_carries_the_magic_string_and_echo_echoes(vcf):
    [(port, ch, data)] = ask(vcf, Port.LINK, 1, b"\0")
    assert (port, ch) == (Port.LINK, 1) and data.startswith(b"Bitcraze Crazyflie")
    assert len(data) == 30
    assert ask(vcf, Port.LINK, 0, b"ping") == [(Port.LINK, 0, b"ping")]


def test_that_the_protocol_version_is_the_firmwares(vcf):
    [(_, _, data)] = ask(vcf, Port.PLATFORM, 1, b"\0")
    assert data == struct.pack("<Bi", 0, PROTOCOL_VERSION) and data[1] == 12


def test_that_toc_info_and_items_follow_toc_v2(vcf):
    [(_, _, info)] = ask(vcf, Port.PARAM, 0, b"\x03")
    count, crc = struct.unpack("<HI", info[1:7])
    assert count == len(vcf.backend.param_toc()) and crc == vcf.param_crc
    [(_, _, item)] = ask(vcf, Port.PARAM, 0, b"\x02\x00\x00")
    assert item[:4] == b"\x02\x00\x00\x08" and item[4:] == b"stabilizer\0estimator\0"
    [(_, _, beyond)] = ask(vcf, Port.PARAM, 0, struct.pack("<BH", 2, count))
    assert beyond == b"\x02"
    [(_, _, log_info)] = ask(vcf, Port.LOG, 0, b"\x03")
    assert struct.unpack("<HIBB", log_info[1:]) == (len(vcf.backend.log_toc()), vcf.log_crc,
                                                    16, 128)
    assert vcf.param_crc != vcf.log_crc


def test_that_param_read_write_replies_match_the_firmware(vcf):
    index = param_index(vcf, "locSrv.extPosStdDev")
    [(_, ch, data)] = ask(vcf, Port.PARAM, 1, struct.pack("<H", index))
    assert ch == 1 and data[2] == 0 and struct.unpack("<f", data[3:])[0] == pytest.approx(0.01)
    write = struct.pack("<Hf", index, 0.05)
    assert ask(vcf, Port.PARAM, 2, write) == [(Port.PARAM, 2, write)]
    assert vcf.backend.param("locSrv.extPosStdDev") == pytest.approx(0.05)
    [(_, _, missing)] = ask(vcf, Port.PARAM, 1, struct.pack("<H", 999))
    assert missing[2] == errno.ENOENT


def test_that_a_read_only_param_is_not_written_and_not_answered(vcf):
    index = param_index(vcf, "firmware.revision0")
    assert ask(vcf, Port.PARAM, 2, struct.pack("<HI", index, 5)) == []
    assert vcf.bad_packets["param: write to a read-only param"] == 1
    assert vcf.backend.param("firmware.revision0") == 0


def test_that_the_persistent_param_reports_its_extended_type(vcf):
    index = param_index(vcf, "cppm.angRoll")
    [(_, _, data)] = ask(vcf, Port.PARAM, 3, struct.pack("<BH", 7, index))
    assert data == struct.pack("<BHBB", 7, index, 0, 1)


def test_that_a_log_block_streams_with_the_3_byte_timestamp(vcf):
    backend = vcf.backend
    x_index = [s.name for s in backend.log_toc()].index("x")
    backend.inject_position(1.5, 0.0, 0.0)
    settings = struct.pack("<BH", 7 | (7 << 4), x_index)
    assert ask(vcf, Port.LOG, 1, bytes([6, 3]) + settings) == [(Port.LOG, 1, bytes([6, 3, 0]))]
    assert ask(vcf, Port.LOG, 1, bytes([8, 3]) + struct.pack("<H", 20)) == [
        (Port.LOG, 1, bytes([8, 3, 0]))]
    stamps = []
    for _ in range(100):
        backend.advance(0.01)
        for datagram, addr in vcf.poll(0.0):
            if datagram[0] >> 4 == Port.CONSOLE:
                continue  # the boot line
            assert addr == CLIENT and datagram[0] >> 4 == Port.LOG and datagram[0] & 3 == 2
            assert datagram[1] == 3
            stamps.append(int.from_bytes(datagram[2:5], "little"))
            assert struct.unpack("<f", datagram[5:9])[0] == pytest.approx(1.5)
    assert len(stamps) == 50 and set(b - a for a, b in itertools.pairwise(stamps)) == {20}
    assert ask(vcf, Port.LOG, 1, bytes([4, 3])) == [(Port.LOG, 1, bytes([4, 3, 0]))]
    assert ask(vcf, Port.LOG, 1, bytes([2, 3])) == [(Port.LOG, 1, bytes([2, 3, 0]))]
    assert ask(vcf, Port.LOG, 1, bytes([2, 3])) == [(Port.LOG, 1, bytes([2, 3, errno.ENOENT]))]


def test_that_a_log_block_over_26_bytes_is_refused_with_e2big(vcf):
    settings = struct.pack("<BH", 7, 0) * 7  # 28 bytes of floats
    [(_, _, reply)] = ask(vcf, Port.LOG, 1, bytes([6, 1]) + settings)
    assert reply == bytes([6, 1, errno.E2BIG])


def test_that_log_values_convert_to_the_fetch_type_as_in_log_run_block():
    raw = struct.pack("<f", -2.75)
    assert convert_log_value(raw, VarType.FLOAT, 6) == struct.pack("<i", -2)
    assert convert_log_value(raw, VarType.FLOAT, LOG_FP16) == struct.pack("<e", -2.75)
    assert convert_log_value(struct.pack("<H", 300), VarType.UINT16, 1) == bytes([300 & 0xFF])
    assert convert_log_value(struct.pack("<H", 300), VarType.UINT16, 7) == struct.pack("<f", 300)


def test_that_high_level_commands_are_answered_with_a_status(vcf):
    takeoff = struct.pack("<BBff?f", 7, 0, 0.5, 0.0, True, 1.0)
    [(port, _, reply)] = ask(vcf, Port.SETPOINT_HL, 0, takeoff)
    assert port == Port.SETPOINT_HL and reply == takeoff[:3] + b"\0"
    assert vcf.backend.segment is not None
    [(_, _, short)] = ask(vcf, Port.SETPOINT_HL, 0, takeoff[:-1])
    assert short[3] == errno.EINVAL


def test_that_packed_poses_split_between_own_id_and_peers(vcf):
    quat = compress_quaternion([0.0, 0.0, math.sin(0.25), math.cos(0.25)])
    own = struct.pack("<BhhhI", 7, 1000, -500, 250, quat)
    peer = struct.pack("<BhhhI", 3, 2000, 0, 1000, quat)
    ask(vcf, Port.LOCALIZATION, 1, bytes([9]) + own + peer)
    assert vcf.backend.pos == pytest.approx([1.0, -0.5, 0.25])
    assert vcf.backend.yaw == pytest.approx(math.degrees(0.5), abs=0.5)
    assert vcf.backend.peer_table[3] == pytest.approx((2.0, 0.0, 1.0))


def test_that_the_quaternion_decompression_inverts_cflibs_compression():
    q = [0.1, -0.3, 0.2, 0.9]
    norm = math.sqrt(sum(v * v for v in q))
    q = [v / norm for v in q]
    assert decompress_quaternion(compress_quaternion(q)) == pytest.approx(q, abs=3e-3)


def test_that_the_supervisor_answers_arming_and_locks_on_emergency_stop(vcf):
    [(_, ch, reply)] = ask(vcf, Port.SUPERVISOR, 1, bytes([1, 1]))
    assert ch == 1 and reply == bytes([0x81, 1, 1])
    assert ask(vcf, Port.SUPERVISOR, 1, bytes([3])) == []
    [(_, _, bits)] = ask(vcf, Port.SUPERVISOR, 0, bytes([0x0C]))
    assert bits[0] == 0x8C and struct.unpack("<H", bits[1:])[0] & (1 << 6)


def test_that_malformed_packets_are_counted_by_reason_and_ignored(vcf):
    for datagram in (b"", bytes(40), bytes([0x7C, 10, 1, 2]), bytes([0x1C, 1]),
                     bytes([0x6D, 8, 1, 2, 3])):
        assert vcf.handle_datagram(datagram, CLIENT, 0.0) == []
    assert vcf.bad_packets == {
        "empty datagram": 1, "payload over 30 bytes": 1,
        "commander: setpoint of the wrong size": 1, "unsupported port": 1,
        "localization: external pose of the wrong size": 1}


def test_that_a_silent_client_loses_its_log_blocks(vcf):
    ask(vcf, Port.LOG, 1, bytes([6, 1]) + struct.pack("<BH", 7, 0), now=0.0)
    assert vcf.log_blocks.blocks
    vcf.poll(now=vcf.client_timeout_s + 1.0)
    assert not vcf.log_blocks.blocks and vcf.clients == []


def test_that_console_text_is_sent_in_lines_of_at_most_30_bytes(vcf):
    ask(vcf, Port.LINK, 1, b"\0")  # become a client
    vcf.backend.console_take_text()
    vcf.backend.print("a" * 40 + "\nok\n")
    chunks = [d[1:] for d, _ in vcf.poll(0.0) if d[0] >> 4 == Port.CONSOLE]
    assert chunks == [b"a" * 30, b"a" * 10 + b"\n", b"ok\n"]


def test_that_console_text_printed_before_the_link_opens_is_delivered(vcf):
    assert vcf.poll(0.0) == []  # the boot line waits for a client
    ask(vcf, Port.LINK, 1, b"\0")
    text = b"".join(d[1:] for d, _ in vcf.poll(0.0) if d[0] >> 4 == Port.CONSOLE)
    assert text == b"SYS: phasebal kinematic test drone, radio id 7\n"
