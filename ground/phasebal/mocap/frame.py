"""What a MoCap source delivers: one Frame per capture instant, one BodyPose per tracked body.

Units and frames, for every source: position in metres in the MoCap world frame
(z up, as QTM, Vicon and Crazyswarm2 set it up for Crazyflies); orientation as a
unit quaternion (qx, qy, qz, qw) rotating body-frame vectors into the world frame,
normalised and with qw >= 0. This is the order cflib's ``send_extpose`` takes.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field


@dataclass(frozen=True)
class BodyPose:
    """Pose of one rigid body: position (m, world frame), quaternion (qx, qy, qz, qw)."""

    x: float
    y: float
    z: float
    qx: float = 0.0
    qy: float = 0.0
    qz: float = 0.0
    qw: float = 1.0

    @property
    def position(self) -> tuple[float, float, float]:
        """Position (m, world frame)."""
        return (self.x, self.y, self.z)

    @property
    def orientation(self) -> tuple[float, float, float, float]:
        """Orientation quaternion (qx, qy, qz, qw), body to world."""
        return (self.qx, self.qy, self.qz, self.qw)

    def is_finite(self) -> bool:
        """True when all seven numbers are finite (QTM marks lost bodies with NaN)."""
        return all(math.isfinite(v) for v in (*self.position, *self.orientation))


@dataclass(frozen=True)
class Frame:
    """One capture instant.

    ``timestamp`` is in seconds on the *source's* clock (QTM: time since the
    capture started; libmotioncapture: the ground station's monotonic clock at
    receipt, since its Python binding exposes none). ``received`` is
    ``time.monotonic()`` on the ground station when the frame arrived.
    ``poses`` maps every body the source knows of to its pose, or to ``None``
    when the body is defined but not tracked in this frame.
    """

    timestamp: float
    poses: Mapping[str, BodyPose | None]
    received: float = math.nan
    frame_number: int | None = None
    source: str = ""
    extra: Mapping[str, float] = field(default_factory=dict)

    @property
    def tracked(self) -> dict[str, BodyPose]:
        """The bodies with a pose in this frame."""
        return {name: pose for name, pose in self.poses.items() if pose is not None}

    def missing(self, required: Iterable[str] | None = None) -> list[str]:
        """Names among ``required`` (default: all known bodies) without a pose here."""
        names = self.poses.keys() if required is None else required
        return [name for name in names if self.poses.get(name) is None]

    def pose(self, name: str) -> BodyPose | None:
        """Pose of ``name``, or None when it is unknown or not tracked."""
        return self.poses.get(name)
