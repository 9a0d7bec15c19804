"""Rotation matrix <-> quaternion conversions for MoCap poses (quaternion order qx, qy, qz, qw)."""

from __future__ import annotations

import math
from collections.abc import Sequence

Matrix3 = tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]


def quaternion_from_matrix(r: Sequence[Sequence[float]]) -> tuple[float, float, float, float]:
    """Unit quaternion (qx, qy, qz, qw), qw >= 0, of a 3x3 rotation matrix given by rows.

    Shepperd's method: divide by the largest of the four quantities
    4qw^2, 4qx^2, 4qy^2, 4qz^2 (all computed from the diagonal), so the
    square root never sees a value near zero and rotations near 180 deg stay
    accurate. The result is normalised, which absorbs the float32 rounding in
    a matrix sent by QTM.
    """
    r00, r01, r02 = (float(v) for v in r[0])
    r10, r11, r12 = (float(v) for v in r[1])
    r20, r21, r22 = (float(v) for v in r[2])
    trace = r00 + r11 + r22
    pivot = max(trace, r00, r11, r22)
    if pivot == trace:
        s = 2.0 * math.sqrt(max(0.0, 1.0 + trace))  # s = 4 qw
        qw = 0.25 * s
        qx = (r21 - r12) / s
        qy = (r02 - r20) / s
        qz = (r10 - r01) / s
    elif pivot == r00:
        s = 2.0 * math.sqrt(max(0.0, 1.0 + r00 - r11 - r22))  # s = 4 qx
        qw = (r21 - r12) / s
        qx = 0.25 * s
        qy = (r01 + r10) / s
        qz = (r02 + r20) / s
    elif pivot == r11:
        s = 2.0 * math.sqrt(max(0.0, 1.0 + r11 - r00 - r22))  # s = 4 qy
        qw = (r02 - r20) / s
        qx = (r01 + r10) / s
        qy = 0.25 * s
        qz = (r12 + r21) / s
    else:
        s = 2.0 * math.sqrt(max(0.0, 1.0 + r22 - r00 - r11))  # s = 4 qz
        qw = (r10 - r01) / s
        qx = (r02 + r20) / s
        qy = (r12 + r21) / s
        qz = 0.25 * s
    norm = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    if not norm > 0.0:  # also catches NaN
        return (math.nan, math.nan, math.nan, math.nan)
    sign = 1.0 if qw >= 0.0 else -1.0  # q and -q are the same rotation: pick qw >= 0
    return (sign * qx / norm, sign * qy / norm, sign * qz / norm, sign * qw / norm)


def matrix_from_quaternion(qx: float, qy: float, qz: float, qw: float) -> Matrix3:
    """3x3 rotation matrix (rows) of the quaternion (qx, qy, qz, qw); normalises it first."""
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return (
        (1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
        (2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
        (2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)),
    )


def matrix_from_column_major(flat: Sequence[float]) -> Matrix3:
    """Rows of a 3x3 matrix sent column by column (QTM's 6D rotation: r11 r21 r31 r12 ...)."""
    if len(flat) != 9:
        raise ValueError(f"a 3x3 rotation matrix has 9 elements, got {len(flat)}")
    return (
        (flat[0], flat[3], flat[6]),
        (flat[1], flat[4], flat[7]),
        (flat[2], flat[5], flat[8]),
    )
