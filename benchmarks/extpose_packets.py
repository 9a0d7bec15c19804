"""MoCap frame -> CRTP external-pose packets, as the benchmark prices it.

Stand-in until the ground station has its own packetizer: when it exists,
benchmarks/host_bench.py should time that function instead of this one.
The packet is what cflib 0.1.34's ``Localization.send_extpose`` builds:
port 6 (localization), channel 1 (generic), payload
``struct.pack('<Bfffffff', 8, x, y, z, qx, qy, qz, qw)`` (type 8 EXT_POSE).
"""

from __future__ import annotations

import struct

import numpy as np
from cflib.crtp.crtpstack import CRTPPacket, CRTPPort

EXT_POSE = 8
GENERIC_CHANNEL = 1
_LAYOUT = struct.Struct("<Bfffffff")


def rotations_to_quaternions(rot: np.ndarray) -> np.ndarray:
    """(n, 3, 3) rotation matrices -> (n, 4) unit quaternions (qx, qy, qz, qw), qw >= 0.

    Shepperd's method, vectorised: each row uses the largest of
    (trace, R00, R11, R22) as its pivot, so no division by a small number.
    """
    r = np.asarray(rot, dtype=float)
    n = r.shape[0]
    d0, d1, d2 = r[:, 0, 0], r[:, 1, 1], r[:, 2, 2]
    pivot = np.argmax(np.stack([d0 + d1 + d2, d0, d1, d2], axis=1), axis=1)
    # Sums and differences of the off-diagonal pairs.
    s01, s02, s12 = r[:, 0, 1] + r[:, 1, 0], r[:, 0, 2] + r[:, 2, 0], r[:, 1, 2] + r[:, 2, 1]
    a21, a02, a10 = r[:, 2, 1] - r[:, 1, 2], r[:, 0, 2] - r[:, 2, 0], r[:, 1, 0] - r[:, 0, 1]
    q = np.empty((n, 4))
    for which, (big, signs) in enumerate(
        [(3, (1, 1, 1)), (0, (1, -1, -1)), (1, (-1, 1, -1)), (2, (-1, -1, 1))]
    ):
        k = pivot == which
        s = 2.0 * np.sqrt(1.0 + signs[0] * d0[k] + signs[1] * d1[k] + signs[2] * d2[k])
        rows = {
            3: (a21[k] / s, a02[k] / s, a10[k] / s, 0.25 * s),
            0: (0.25 * s, s01[k] / s, s02[k] / s, a21[k] / s),
            1: (s01[k] / s, 0.25 * s, s12[k] / s, a02[k] / s),
            2: (s02[k] / s, s12[k] / s, 0.25 * s, a10[k] / s),
        }[big]
        q[k] = np.stack(rows, axis=1)
    q *= np.where(q[:, 3:4] < 0.0, -1.0, 1.0)
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def frame_to_extpose_packets(positions_m: np.ndarray, rotations: np.ndarray) -> list[CRTPPacket]:
    """One EXT_POSE CRTPPacket per body: positions (n, 3) in m, world rotations (n, 3, 3)."""
    quats = rotations_to_quaternions(rotations)
    packets = []
    for (x, y, z), (qx, qy, qz, qw) in zip(positions_m.tolist(), quats.tolist(), strict=True):
        pk = CRTPPacket()
        pk.port = CRTPPort.LOCALIZATION
        pk.channel = GENERIC_CHANNEL
        pk.data = _LAYOUT.pack(EXT_POSE, x, y, z, qx, qy, qz, qw)
        packets.append(pk)
    return packets
