"""What a virtual Crazyflie needs from the drone behind it: the backend interface.

The CRTP server (:mod:`phasebal.sitl.crtp_services`) speaks the radio
protocol; a *backend* is the drone itself. Two backends exist:

- :class:`phasebal.sitl.kinematic.KinematicCrazyflie`, a pure-Python point
  mass for tests and development (not the app);
- :class:`phasebal.sitl.app_backend.AppBackend`, the Crazyflie app (C)
  running in the host swarm simulation, adapted by a thin shim.

The interface is deliberately close to the firmware's own seams, so the shim
is thin: the param and log registries are tables of :class:`ParamSpec` /
:class:`LogSpec` read and written as little-endian bytes by registry index
(the index *is* the CRTP TOC id), and every CRTP command that reaches the
drone maps to one typed method. All calls come from one thread (the server's
event loop); a backend needs no locking of its own.

Frames and units, as in the firmware: world frame x/y/z in m (z up), yaw in
deg for setpoints and logs, rad for the high-level commander; velocities in
m/s; yaw rate in deg/s, positive = CCW. Simulated time is in ms.
"""

from __future__ import annotations

import enum
import struct
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable


class SitlError(Exception):
    """Base class of every error raised by the virtual-Crazyflie code."""


class UnknownVariableError(SitlError, KeyError):
    """A param or log index (TOC id) that is not in the backend's registry."""


class ReadOnlyParamError(SitlError):
    """A write to a param declared read-only (``PARAM_RONLY`` in the firmware)."""


class BadValueError(SitlError, ValueError):
    """A value of the wrong size for its type, or not finite where it must be."""


class VarType(enum.Enum):
    """Scalar types of params and logs, with their struct code and size (bytes)."""

    UINT8 = ("B", 1)
    INT8 = ("b", 1)
    UINT16 = ("H", 2)
    INT16 = ("h", 2)
    UINT32 = ("I", 4)
    INT32 = ("i", 4)
    FLOAT = ("f", 4)

    @property
    def code(self) -> str:
        """Little-endian struct format of one value, e.g. ``'<f'``."""
        return "<" + self.value[0]

    @property
    def size(self) -> int:
        """Size of one value in bytes."""
        return self.value[1]

    def pack(self, value: float) -> bytes:
        """Encode ``value`` (int for integer types) as little-endian bytes."""
        if self is VarType.FLOAT:
            return struct.pack(self.code, float(value))
        return struct.pack(self.code, int(value))

    def unpack(self, raw: bytes) -> float | int:
        """Decode little-endian ``raw`` (exactly :attr:`size` bytes)."""
        if len(raw) != self.size:
            raise BadValueError(f"{self.name} needs {self.size} bytes, got {len(raw)}")
        return struct.unpack(self.code, raw)[0]


@dataclass(frozen=True)
class ParamSpec:
    """One entry of the param registry (one ``PARAM_ADD`` in the firmware).

    ``group`` + ``name`` must be at most 24 characters, as on the drone.
    ``persistent`` params answer cflib's persistent-storage requests.
    ``core`` is the firmware's ``PARAM_CORE`` flag (part of the TOC type byte
    and so of the TOC CRC). ``block`` numbers the ``PARAM_GROUP_START`` ..
    ``STOP`` table an entry comes from: a group can be opened by several
    tables (the firmware's ``deck`` group is), and the TOC CRC is chained over
    each table's start and stop markers.
    """

    group: str
    name: str
    type: VarType
    readonly: bool = False
    persistent: bool = False
    core: bool = False
    block: int = 0


@dataclass(frozen=True)
class LogSpec:
    """One entry of the log registry (one ``LOG_ADD`` in the firmware).

    ``core`` and ``by_function`` are the firmware's ``LOG_CORE`` and
    ``LOG_BY_FUNCTION`` flags; ``block`` as for :class:`ParamSpec`.
    """

    group: str
    name: str
    type: VarType
    core: bool = False
    by_function: bool = False
    block: int = 0


@runtime_checkable
class DroneBackend(Protocol):
    """The drone behind one virtual Crazyflie link.

    Registries are fixed for the life of the backend (the TOC CRC is computed
    once from them). Methods returning ``int`` return an errno-style status,
    0 on success, as the firmware's CRTP handlers do.
    """

    #: Radio id of the drone (``configblockGetRadioAddress() & 0xFF``): packed
    #: pose items with this id are the drone's own, others are peers'.
    radio_id: int

    # --- registries ---------------------------------------------------------
    def param_toc(self) -> Sequence[ParamSpec]:
        """The param registry; the position of an entry is its TOC id."""
        ...

    def read_param(self, index: int) -> bytes:
        """Current value of param ``index`` as little-endian bytes.

        Raises :class:`UnknownVariableError`.
        """
        ...

    def write_param(self, index: int, value: bytes) -> None:
        """Set param ``index`` from little-endian bytes; runs its callback if any.

        Raises :class:`UnknownVariableError`, :class:`ReadOnlyParamError`,
        :class:`BadValueError`.
        """
        ...

    def log_toc(self) -> Sequence[LogSpec]:
        """The log registry; the position of an entry is its TOC id."""
        ...

    def read_log(self, index: int) -> bytes:
        """Current value of log variable ``index`` as little-endian bytes."""
        ...

    # --- localization (CRTP port 6) -----------------------------------------
    def inject_pose(self, x: float, y: float, z: float,
                    qx: float, qy: float, qz: float, qw: float) -> None:
        """External pose measurement (m, world frame; unit quaternion) for the estimator."""
        ...

    def inject_position(self, x: float, y: float, z: float) -> None:
        """External position measurement (m, world frame) for the estimator."""
        ...

    def tell_peer_position(self, peer_id: int, x: float, y: float, z: float) -> None:
        """Position (m, world frame) of another drone, for the peer-localization table."""
        ...

    # --- streamed setpoints at CRTP priority (ports 3 and 7) ----------------
    def set_hover_setpoint(self, vx: float, vy: float, yawrate: float, z: float) -> None:
        """Body-frame velocity (m/s), yaw rate (deg/s, + = CCW) at absolute height z (m)."""
        ...

    def set_velocity_world_setpoint(self, vx: float, vy: float, vz: float,
                                    yawrate: float) -> None:
        """World-frame velocity (m/s) and yaw rate (deg/s, + = CCW)."""
        ...

    def set_position_setpoint(self, x: float, y: float, z: float, yaw: float) -> None:
        """Absolute position (m, world frame) and yaw (deg)."""
        ...

    def set_attitude_setpoint(self, roll: float, pitch: float, yawrate: float,
                              thrust: int) -> None:
        """Legacy RPYT setpoint: roll/pitch (deg), yaw rate (deg/s), thrust 0..65535."""
        ...

    def set_stop_setpoint(self) -> None:
        """Stop setpoint: motors off."""
        ...

    def notify_setpoint_stop(self, remain_valid_ms: int) -> None:
        """Relax the setpoint priority so the high-level commander may take over."""
        ...

    # --- high-level commander (port 8) --------------------------------------
    def hl_set_group_mask(self, group_mask: int) -> int:
        """Set the groups this drone belongs to (deprecated command, still answered)."""
        ...

    def hl_takeoff(self, height: float, duration: float, yaw: float | None,
                   group_mask: int) -> int:
        """Take off to absolute ``height`` (m) in ``duration`` (s); yaw (rad), None = keep."""
        ...

    def hl_land(self, height: float, duration: float, yaw: float | None,
                group_mask: int) -> int:
        """Land to absolute ``height`` (m) in ``duration`` (s); yaw (rad), None = keep."""
        ...

    def hl_go_to(self, x: float, y: float, z: float, yaw: float, duration: float,
                 relative: bool, linear: bool, group_mask: int) -> int:
        """Go to (x, y, z) (m) and yaw (rad) in ``duration`` (s), optionally relative."""
        ...

    def hl_stop(self, group_mask: int) -> int:
        """Stop the high-level planner (motors off)."""
        ...

    # --- supervisor (port 9, and legacy platform / localization commands) ---
    def request_arming(self, do_arm: bool) -> bool:
        """Arm or disarm; returns True if the request was accepted."""
        ...

    def request_crash_recovery(self) -> bool:
        """Recover from a crash; returns True if accepted."""
        ...

    def emergency_stop(self) -> None:
        """Emergency stop: motors off, supervisor locked."""
        ...

    def supervisor_bitfield(self) -> int:
        """Supervisor state bits (as log ``supervisor.info``; bit 1 = armed, 4 = flying)."""
        ...

    # --- app channel and console --------------------------------------------
    def app_channel_receive(self, data: bytes) -> None:
        """One app-channel packet from the PC (at most 30 bytes)."""
        ...

    def app_channel_take_outgoing(self) -> list[bytes]:
        """App-channel packets the drone sent since the last call (each <= 30 bytes)."""
        ...

    def console_take_text(self) -> str:
        """Console text (``DEBUG_PRINT``) printed since the last call."""
        ...

    # --- simulated time ----------------------------------------------------
    def advance(self, dt: float) -> None:
        """Advance simulated time by ``dt`` (s) (not called when the server has a ``clock``)."""
        ...

    def time_ms(self) -> int:
        """Simulated time since boot (ms): the tick used for log timestamps."""
        ...
