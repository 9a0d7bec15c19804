"""The app as the drone behind a virtual Crazyflie link: a thin DroneBackend shim.

:class:`AppBackend` adapts one :class:`phasebal.swarm.VirtualCrazyflie` (a
private copy of ``libphasebal_app.so``: app_phasebal plus the host platform)
to :class:`~phasebal.sitl.backend.DroneBackend`. The registries are the
app's own (``PARAM_ADD`` / ``LOG_ADD`` of the app and the host platform, in
registry order, so the TOC id is the host registry index); every CRTP
command becomes the firmware call the CRTP service would make:

- streamed setpoints -> ``commanderSetSetpoint`` with the ``setpoint_t`` the
  firmware's decoder builds (``crtp_commander_generic.c``), at priority CRTP;
  notify-setpoint-stop -> ``commanderRelaxPriority``;
- high-level commands -> ``crtpCommanderHighLevel*`` (group mask checked
  here, as ``crtp_commander_high_level.c`` does);
- supervisor -> ``supervisorRequestArming`` / emergency stop;
- app channel -> the app's ``appchannelReceiveDataPacket`` queue and back.

Time: standalone, :meth:`AppBackend.advance` moves this one drone (its P2P
broadcasts go nowhere). In a swarm the server's clock advances the whole
:class:`~phasebal.swarm.SwarmSim` instead (see
:class:`phasebal.sitl.virtual_swarm.VirtualSwarm`); ``advance`` is not
called. Every call comes from the server's loop thread.
"""

from __future__ import annotations

import errno
import math

from ..swarm.backend import (
    MODE_ABS,
    MODE_VELOCITY,
    PRIORITY_CRTP,
    BackendError,
    RegistryEntry,
    Setpoint,
    VirtualCrazyflie,
)
from .backend import (
    BadValueError,
    LogSpec,
    ParamSpec,
    ReadOnlyParamError,
    UnknownVariableError,
    VarType,
)

#: Struct code of a host registry entry -> the SITL's type.
_VAR_TYPES = {t.value[0]: t for t in VarType}
#: supervisor.info bit of a crashed drone (supervisor.c).
_BIT_CRASHED = 7
#: High-level "all groups" mask.
_ALL_GROUPS = 0


def _var_type(entry: RegistryEntry) -> VarType:
    return _VAR_TYPES[entry.fmt]


def _hl_status(rc: int) -> int:
    # The host returns -1 where the firmware's planner refuses; CRTP carries an errno byte.
    return 0 if rc == 0 else errno.EINVAL


class AppBackend:
    """One app instance behind a virtual Crazyflie (implements ``DroneBackend``).

    ``drone`` must be started (``VirtualCrazyflie.start``); the backend does
    not own it (close it, or the :class:`~phasebal.swarm.SwarmSim` holding it).
    """

    def __init__(self, drone: VirtualCrazyflie, name: str = ""):
        self.drone = drone
        self.name = name or f"cf{drone.radio_id}"
        self.radio_id = drone.radio_id
        self._params = [ParamSpec(e.group, e.name, _var_type(e), readonly=e.read_only,
                                  persistent=e.persistent) for e in drone.params]
        self._logs = [LogSpec(e.group, e.name, _var_type(e)) for e in drone.logs]
        self._group_mask = 0
        #: External poses / positions received over CRTP.
        self.pose_count = 0
        #: Peer positions from packed localization packets: radio id -> (x, y, z) m.
        #: The app does not use the firmware's peer-localization table; kept for inspection.
        self.peer_table: dict[int, tuple[float, float, float]] = {}
        #: App-channel packets dropped because the app's receive queue was full.
        self.app_rx_dropped = 0

    # --- registries ----------------------------------------------------------
    def param_toc(self) -> list[ParamSpec]:
        """The app's param registry, in host registry order."""
        return list(self._params)

    def _param_index(self, index: int) -> ParamSpec:
        if not 0 <= index < len(self._params):
            raise UnknownVariableError(index)
        return self._params[index]

    def read_param(self, index: int) -> bytes:
        """Param ``index`` as little-endian bytes."""
        self._param_index(index)
        return self.drone.param_read(index)

    def write_param(self, index: int, value: bytes) -> None:
        """Set param ``index`` (its callback runs, as in the firmware's param task)."""
        spec = self._param_index(index)
        if spec.readonly:
            raise ReadOnlyParamError(f"{spec.group}.{spec.name} is read-only")
        decoded = spec.type.unpack(bytes(value))
        if isinstance(decoded, float) and not math.isfinite(decoded):
            raise BadValueError(f"{spec.group}.{spec.name} must be finite")
        try:
            self.drone.param_write(index, bytes(value))
        except BackendError as error:
            raise BadValueError(str(error)) from None

    def log_toc(self) -> list[LogSpec]:
        """The app's log registry, in host registry order."""
        return list(self._logs)

    def read_log(self, index: int) -> bytes:
        """Log variable ``index`` as little-endian bytes."""
        if not 0 <= index < len(self._logs):
            raise UnknownVariableError(index)
        return self.drone.log_read(index)

    # --- localization ----------------------------------------------------------
    def inject_pose(self, x: float, y: float, z: float,
                    qx: float, qy: float, qz: float, qw: float) -> None:
        """External pose (m, unit quaternion) into the estimator (``estimatorEnqueuePose``)."""
        self.drone.send_extpose(x, y, z, qx, qy, qz, qw)
        self.pose_count += 1

    def inject_position(self, x: float, y: float, z: float) -> None:
        """External position (m) into the estimator; yaw stays as estimated.

        The host estimator takes full poses only, so the position goes in with
        the current yaw estimate as its orientation (no yaw correction).
        """
        half = math.radians(float(self.drone.log_get("stateEstimate.yaw"))) / 2.0
        self.drone.send_extpose(x, y, z, 0.0, 0.0, math.sin(half), math.cos(half))
        self.pose_count += 1

    def tell_peer_position(self, peer_id: int, x: float, y: float, z: float) -> None:
        """Record a peer's position (m) from a packed localization packet."""
        self.peer_table[peer_id] = (x, y, z)

    # --- streamed setpoints (priority CRTP) ------------------------------------
    def _stream(self, sp: Setpoint) -> None:
        self.drone.send_setpoint(sp, PRIORITY_CRTP)

    def set_hover_setpoint(self, vx: float, vy: float, yawrate: float, z: float) -> None:
        """Body-frame vx, vy (m/s), yaw rate (deg/s, + = CCW), absolute height z (m)."""
        self.drone.send_hover_setpoint(vx, vy, yawrate, z)

    def set_velocity_world_setpoint(self, vx: float, vy: float, vz: float,
                                    yawrate: float) -> None:
        """World-frame velocity (m/s) and yaw rate (deg/s, + = CCW)."""
        sp = Setpoint()
        sp.mode.x = sp.mode.y = sp.mode.z = MODE_VELOCITY
        sp.velocity.x, sp.velocity.y, sp.velocity.z = vx, vy, vz
        sp.mode.yaw = MODE_VELOCITY
        sp.attitudeRate.yaw = yawrate
        sp.velocity_body = False
        self._stream(sp)

    def set_position_setpoint(self, x: float, y: float, z: float, yaw: float) -> None:
        """Absolute position (m, world frame) and yaw (deg)."""
        sp = Setpoint()
        sp.mode.x = sp.mode.y = sp.mode.z = MODE_ABS
        sp.position.x, sp.position.y, sp.position.z = x, y, z
        sp.mode.yaw = MODE_ABS
        sp.attitude.yaw = yaw
        self._stream(sp)

    def set_attitude_setpoint(self, roll: float, pitch: float, yawrate: float,
                              thrust: int) -> None:
        """Legacy RPYT (``crtp_commander_rpyt.c``): thrust 0 = motors off.

        The host response model has no attitude loop: roll and pitch are
        ignored, and a non-zero thrust holds the drone where it is.
        """
        sp = Setpoint()
        sp.mode.roll = sp.mode.pitch = MODE_ABS
        sp.attitude.roll, sp.attitude.pitch = roll, pitch
        sp.mode.yaw = MODE_VELOCITY
        sp.attitudeRate.yaw = -yawrate  # RPYT carries the legacy CW-positive yaw rate
        sp.thrust = float(min(max(thrust, 0), 0xFFFF))
        self._stream(sp)

    def set_stop_setpoint(self) -> None:
        """Stop setpoint (all modes disabled, thrust 0): motors off."""
        self._stream(Setpoint())

    def notify_setpoint_stop(self, remain_valid_ms: int) -> None:
        """Relax the priority (``commanderRelaxPriority``) so the HL commander takes over."""
        self.drone.relax_priority()

    # --- high-level commander ----------------------------------------------------
    def _in_group(self, group_mask: int) -> bool:
        return group_mask == _ALL_GROUPS or bool(group_mask & self._group_mask)

    def hl_set_group_mask(self, group_mask: int) -> int:
        """Set the groups this drone belongs to."""
        self._group_mask = group_mask & 0xFF
        return 0

    def hl_takeoff(self, height: float, duration: float, yaw: float | None,
                   group_mask: int) -> int:
        """Take off to absolute ``height`` (m) in ``duration`` (s); yaw (rad), None = keep."""
        if not self._in_group(group_mask):
            return 0
        return _hl_status(self.drone.hl_takeoff(height, duration, yaw))

    def hl_land(self, height: float, duration: float, yaw: float | None,
                group_mask: int) -> int:
        """Land to absolute ``height`` (m) in ``duration`` (s); yaw (rad), None = keep."""
        if not self._in_group(group_mask):
            return 0
        return _hl_status(self.drone.hl_land(height, duration, yaw))

    def hl_go_to(self, x: float, y: float, z: float, yaw: float, duration: float,
                 relative: bool, linear: bool, group_mask: int) -> int:
        """Go to (x, y, z) m, yaw (rad) in ``duration`` s (always minimum-jerk: no ``linear``)."""
        if not self._in_group(group_mask):
            return 0
        return _hl_status(self.drone.hl_go_to(x, y, z, yaw, duration, relative))

    def hl_stop(self, group_mask: int) -> int:
        """Stop the planner (a stopped planner in control means motors off)."""
        if not self._in_group(group_mask):
            return 0
        return _hl_status(self.drone.hl_stop())

    # --- supervisor ------------------------------------------------------------------
    def request_arming(self, do_arm: bool) -> bool:
        """``supervisorRequestArming``; refused while locked."""
        return self.drone.arming_request(do_arm)

    def request_crash_recovery(self) -> bool:
        """The host model's crash is a tumble, which cannot be recovered: True if not crashed."""
        return not self.supervisor_bitfield() & (1 << _BIT_CRASHED)

    def emergency_stop(self) -> None:
        """Motors off; the supervisor locks until reboot."""
        self.drone.emergency_stop()

    def supervisor_bitfield(self) -> int:
        """``supervisor.info`` as the host platform computes it each tick."""
        return int(self.drone.log_get("supervisor.info"))

    # --- app channel and console ---------------------------------------------------
    def app_channel_receive(self, data: bytes) -> None:
        """One packet into the app's receive queue; dropped (counted) when the queue is full."""
        if not data:
            raise BadValueError("empty app-channel packet")
        if not self.drone.appchannel_send(bytes(data)):
            self.app_rx_dropped += 1

    def app_channel_take_outgoing(self) -> list[bytes]:
        """Packets the app sent with ``appchannelSendDataPacket`` since the last call."""
        return self.drone.appchannel_receive()

    def console_take_text(self) -> str:
        """``DEBUG_PRINT`` text since the last call."""
        return self.drone.console()

    # --- time --------------------------------------------------------------------------
    def advance(self, dt: float) -> None:
        """Standalone only: advance this drone by ``dt`` (s); its P2P broadcasts are dropped."""
        if self.drone.advance(max(1, int(round(dt * 1000.0)))):
            self.drone.p2p_pop()

    def time_ms(self) -> int:
        """The drone's tick (ms since its boot): log timestamps."""
        return self.drone.tick
