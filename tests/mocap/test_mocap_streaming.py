"""Ext-pose packets as cflib builds them, and the radio airtime budget."""

import struct

import pytest
from phasebal.mocap import BodyPose, Frame
from phasebal.mocap.streaming import (
    EXT_POSE,
    airtime_budget,
    decode_extpose_payload,
    extpose_payload,
    extpose_sends,
    frame_packets,
    send_extposes,
)

FRAME = Frame(timestamp=1.0, poses={
    "cf1": BodyPose(1.0, 2.0, 0.5, 0.0, 0.0, 0.38268343, 0.92387953),
    "cf2": None,
    "cf3": BodyPose(-1.25, 0.0, 1.0),
})
BODY_TO_DRONE = {"cf1": "radio://0/80/2M/E7E7E7E701", "cf2": "radio://0/80/2M/E7E7E7E702",
                 "cf3": "radio://0/80/2M/E7E7E7E703"}


class RecordingLink:
    """Stands in for a Crazyflie: records what cflib's services send."""

    def __init__(self):
        self.packets = []
        self.calls = []
        self.extpos = self

    def send_packet(self, pk):
        self.packets.append(pk)

    def add_port_callback(self, port, cb):
        pass

    def send_extpose(self, *args):
        self.calls.append(args)


def test_that_untracked_bodies_get_no_send():
    sends = extpose_sends(FRAME, BODY_TO_DRONE)
    assert [s.drone for s in sends] == [BODY_TO_DRONE["cf1"], BODY_TO_DRONE["cf3"]]
    links = {d: RecordingLink() for d in BODY_TO_DRONE.values()}
    send_extposes(sends, links)
    assert links[BODY_TO_DRONE["cf1"]].calls == [(1.0, 2.0, 0.5, 0.0, 0.0, 0.38268343,
                                                  0.92387953)]
    assert links[BODY_TO_DRONE["cf2"]].calls == []


def test_that_our_packets_are_byte_for_byte_what_cflib_sends():
    pytest.importorskip("cflib")
    from cflib.crazyflie.localization import Localization

    packets = frame_packets(FRAME, BODY_TO_DRONE)
    assert set(packets) == {BODY_TO_DRONE["cf1"], BODY_TO_DRONE["cf3"]}
    for body in ("cf1", "cf3"):
        pose = FRAME.poses[body]
        link = RecordingLink()
        Localization(link).send_extpose(list(pose.position), list(pose.orientation))
        theirs, ours = link.packets[0], packets[BODY_TO_DRONE[body]]
        assert (ours.port, ours.channel, ours.get_header()) == \
            (theirs.port, theirs.channel, theirs.get_header()) == (6, 1, 0x6D)
        assert bytes(ours.data) == bytes(theirs.data)
        assert ours.is_data_size_valid() and len(ours.data) == 29
        # decode with cflib's own numbers: type EXT_POSE then seven float32
        kind, *values = struct.unpack("<Bfffffff", bytes(ours.data))
        assert kind == Localization.EXT_POSE
        assert values == pytest.approx([*pose.position, *pose.orientation], abs=1e-7)
        assert decode_extpose_payload(bytes(ours.data)).position == \
            pytest.approx(pose.position)


def test_that_a_wrong_payload_is_not_decoded_as_a_pose():
    with pytest.raises(ValueError):
        decode_extpose_payload(b"\x09" + bytes(28))
    assert len(extpose_payload(BodyPose(0, 0, 0))) == EXT_POSE.size == 29


def test_that_fifty_bodies_make_fifty_packets():
    pytest.importorskip("cflib")
    frame = Frame(0.0, {f"cf{i}": BodyPose(i * 0.1, 0, 1) for i in range(50)})
    packets = frame_packets(frame, {f"cf{i}": f"d{i}" for i in range(50)})
    assert len(packets) == 50


def test_that_eight_drones_at_100_hz_overload_a_crazyradio_pa():
    budget = airtime_budget(8, 100.0)
    assert budget.total_pps == 800.0
    assert budget.capacity_pps == 300.0
    assert budget.over and budget.max_drones == 3
    assert "over the radio budget" in budget.warning and "at most 3 drones" in budget.warning


def test_that_a_crazyradio_2_carries_eight_drones_but_warns_near_the_limit():
    budget = airtime_budget(8, 100.0, {"setpoints": 10.0}, radio="crazyradio-2")
    assert budget.other_pps == {"setpoints": 80.0}
    assert budget.total_pps == 880.0 and not budget.over
    assert budget.utilisation == pytest.approx(0.88)
    assert budget.warning.startswith("near the radio budget")
    assert budget.max_drones == 9


def test_that_a_light_load_has_no_warning():
    budget = airtime_budget(2, 50.0)
    assert budget.total_pps == 100.0 and budget.warning is None
    assert airtime_budget(4, 100.0, capacity_pps=400.0).utilisation == 1.0
    with pytest.raises(ValueError, match="unknown radio"):
        airtime_budget(1, 1.0, radio="crazyradio-9")
