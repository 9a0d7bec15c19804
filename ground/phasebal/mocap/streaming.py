"""From MoCap frames to external-pose packets for the drones, and the radio airtime they cost.

A drone's pose goes up as CRTP port 6 (localization), channel 1 (generic),
type byte 8 (EXT_POSE) then seven little-endian float32 ``x, y, z, qx, qy,
qz, qw`` (m, world frame; quaternion body to world): 29 of the 30 payload
bytes. This is byte for byte what cflib 0.1.34's
``Localization.send_extpose`` builds, which ``cf.extpos.send_extpose(x, y, z,
qx, qy, qz, qw)`` calls. cflib cannot broadcast, so every drone costs one
radio packet per MoCap frame.

A body not tracked in a frame produces no packet: the estimator then runs on
the IMU alone and the drone's own ext-pose timeout notices the silence,
whereas resending the last pose would tell it that it is not moving.
"""

from __future__ import annotations

import struct
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from .frame import BodyPose, Frame

CRTP_PORT_LOCALIZATION = 6
LOCALIZATION_CHANNEL_GENERIC = 1
LOCALIZATION_TYPE_EXT_POSE = 8
EXT_POSE = struct.Struct("<Bfffffff")  # type, x, y, z, qx, qy, qz, qw
CRTP_MAX_PAYLOAD = 30

# Radio capacity in packets/s for the whole radio (all drones on it); docs/FIRMWARE_FACTS.md.
# The Crazyradio PA manages ~300-400/s over legacy USB: budget with the low end.
RADIO_CAPACITY_PPS = {
    "crazyradio-pa": 300.0,
    "crazyradio-2": 1000.0,  # inline mode, "> 1000/s"
}
NEAR_LIMIT_FRACTION = 0.8


@dataclass(frozen=True)
class ExtPoseSend:
    """One ``send_extpose`` call: the pose of ``body`` for ``drone`` (m; qx, qy, qz, qw)."""

    drone: str
    body: str
    pose: BodyPose

    def args(self) -> tuple[float, float, float, float, float, float, float]:
        """The arguments of ``cf.extpos.send_extpose(x, y, z, qx, qy, qz, qw)``."""
        p = self.pose
        return (p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw)


def extpose_sends(frame: Frame, body_to_drone: Mapping[str, str]) -> list[ExtPoseSend]:
    """The pose sends of one frame: one per drone whose body is tracked, in map order."""
    sends = []
    for body, drone in body_to_drone.items():
        pose = frame.poses.get(body)
        if pose is not None:
            sends.append(ExtPoseSend(drone, body, pose))
    return sends


def send_extposes(sends: list[ExtPoseSend], crazyflies: Mapping[str, Any]) -> None:
    """Send each pose through cflib: ``crazyflies[drone].extpos.send_extpose(...)``.

    ``crazyflies`` maps a drone name to its cflib ``Crazyflie`` (cflib has no type hints).
    """
    for send in sends:
        crazyflies[send.drone].extpos.send_extpose(*send.args())


def extpose_payload(pose: BodyPose) -> bytes:
    """The 29-byte CRTP payload of an EXT_POSE (type 8) packet."""
    return EXT_POSE.pack(LOCALIZATION_TYPE_EXT_POSE, pose.x, pose.y, pose.z,
                         pose.qx, pose.qy, pose.qz, pose.qw)


def extpose_packet(pose: BodyPose):
    """A cflib ``CRTPPacket`` for the pose, built as cflib's ``send_extpose`` builds it."""
    from cflib.crtp.crtpstack import CRTPPacket  # cflib is needed only to fly

    pk = CRTPPacket()
    pk.port = CRTP_PORT_LOCALIZATION
    pk.channel = LOCALIZATION_CHANNEL_GENERIC
    pk.data = extpose_payload(pose)
    return pk


def frame_packets(frame: Frame, body_to_drone: Mapping[str, str]) -> dict[str, object]:
    """The CRTP packet for each drone whose body is tracked in ``frame``."""
    return {send.drone: extpose_packet(send.pose) for send in extpose_sends(frame, body_to_drone)}


def decode_extpose_payload(payload: bytes) -> BodyPose:
    """Inverse of :func:`extpose_payload`; raises ValueError for another packet type."""
    if len(payload) != EXT_POSE.size or payload[0] != LOCALIZATION_TYPE_EXT_POSE:
        raise ValueError(f"not an EXT_POSE payload: {bytes(payload[:1]).hex()} ({len(payload)} B)")
    _, *values = EXT_POSE.unpack(payload)
    return BodyPose(*values)


@dataclass(frozen=True)
class Budget:
    """Packets per second one radio must carry, against what it can.

    ``other_pps`` holds the whole radio's rate of each extra stream.
    ``warning`` is None when the load is comfortably below capacity.
    """

    radio: str
    capacity_pps: float
    n_drones: int
    pose_rate_hz: float
    pose_pps: float
    other_pps: dict[str, float] = field(default_factory=dict)
    per_drone_pps: float = 0.0

    @property
    def total_pps(self) -> float:
        """All packets per second on this radio."""
        return self.pose_pps + sum(self.other_pps.values())

    @property
    def utilisation(self) -> float:
        """Load as a fraction of capacity (1.0 = full)."""
        return self.total_pps / self.capacity_pps

    @property
    def over(self) -> bool:
        """True when the radio cannot carry the load."""
        return self.total_pps > self.capacity_pps

    @property
    def max_drones(self) -> int:
        """How many drones with the same per-drone rates this radio can carry."""
        if self.per_drone_pps <= 0:
            return 0
        return int(self.capacity_pps // self.per_drone_pps)

    @property
    def warning(self) -> str | None:
        """What to do when the load is over, or near, the radio's capacity."""
        load = (f"{self.n_drones} drones x {self.pose_rate_hz:g} Hz poses"
                + "".join(f" + {name} {pps:g}/s" for name, pps in self.other_pps.items())
                + f" = {self.total_pps:g} packets/s on one {self.radio}"
                f" (capacity ~{self.capacity_pps:g}/s, {100 * self.utilisation:.0f} %)")
        fix = (f"put at most {self.max_drones} drones on this radio, lower the pose rate,"
               " or use a Crazyradio 2.0 in inline mode")
        if self.over:
            return f"over the radio budget: {load}; poses will be late or lost: {fix}"
        if self.utilisation > NEAR_LIMIT_FRACTION:
            return f"near the radio budget: {load}; little room for P2P and retries: {fix}"
        return None


def airtime_budget(n_drones_per_radio: int, pose_rate_hz: float,
                   other_rates: Mapping[str, float] | None = None, *,
                   radio: str = "crazyradio-pa", capacity_pps: float | None = None) -> Budget:
    """Radio load of streaming poses to ``n_drones_per_radio`` drones at ``pose_rate_hz``.

    ``other_rates`` are further *per-drone* packet rates (packets/s) sharing
    the radio, e.g. ``{"setpoints": 10, "log polls": 10}``. Downlink log data
    rides in the acknowledgements of uplink packets, so with poses streaming
    it needs no extra packets of its own. ``radio`` picks the capacity from
    :data:`RADIO_CAPACITY_PPS` unless ``capacity_pps`` is given.
    """
    if n_drones_per_radio < 0 or pose_rate_hz < 0:
        raise ValueError("the drone count and the pose rate cannot be negative")
    if capacity_pps is None:
        if radio not in RADIO_CAPACITY_PPS:
            raise ValueError(f"unknown radio {radio!r}; one of {sorted(RADIO_CAPACITY_PPS)}"
                             " or give capacity_pps")
        capacity_pps = RADIO_CAPACITY_PPS[radio]
    others = {name: n_drones_per_radio * float(rate)
              for name, rate in (other_rates or {}).items()}
    return Budget(radio=radio, capacity_pps=float(capacity_pps), n_drones=n_drones_per_radio,
                  pose_rate_hz=float(pose_rate_hz),
                  pose_pps=n_drones_per_radio * float(pose_rate_hz), other_pps=others,
                  per_drone_pps=float(pose_rate_hz) + sum(float(r) for r in
                                                          (other_rates or {}).values()))
