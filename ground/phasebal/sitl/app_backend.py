"""The app as the drone behind a virtual Crazyflie link: a thin DroneBackend shim.

:class:`AppBackend` adapts one :class:`phasebal.swarm.AppInstance` (a
private copy of ``libphasebal_app.so``: app_phasebal plus the host platform)
to :class:`~phasebal.sitl.backend.DroneBackend`. The param and log TOCs are
a real Crazyflie 2.1's with the app (:mod:`phasebal.sitl.firmware_toc`, in
the firmware's order, with its CRCs): an entry the host registry also has
(the app's own, and what the host platform models: estimate, attitude,
thrust, motors, battery, supervisor, ...) is read and written there, by
name; every other param is stored here (a write sticks and reads back, the
default is the firmware's) and every other log variable is a constant, its
value at boot or a documented one (:data:`DOCUMENTED_PARAMS`,
:data:`DOCUMENTED_LOGS`). Every CRTP command becomes the firmware call the
CRTP service would make:

- streamed setpoints -> ``commanderSetSetpoint`` with the ``setpoint_t`` the
  firmware's decoder builds (``crtp_commander_generic.c``), at priority CRTP;
  notify-setpoint-stop -> ``commanderRelaxPriority``;
- high-level commands -> ``crtpCommanderHighLevel*`` (group mask checked
  here, as ``crtp_commander_high_level.c`` does);
- supervisor -> ``supervisorRequestArming`` / emergency stop;
- app channel -> the app's ``appchannelReceiveDataPacket`` queue and back.

Time: standalone, :meth:`AppBackend.advance` moves this one drone (its P2P
broadcasts go nowhere). In a swarm the server's clock advances the whole
:class:`~phasebal.swarm.SimulatedWorld` instead (see
:class:`phasebal.sitl.virtual_swarm.VirtualSwarm`); ``advance`` is not
called. Every call comes from the server's loop thread.
"""

from __future__ import annotations

import errno
import logging
import math
import struct
from collections.abc import Callable

from ..swarm.app_instance import (
    MODE_ABS,
    MODE_VELOCITY,
    PRIORITY_CRTP,
    AppInstance,
    AppInstanceError,
    RegistryEntry,
    Setpoint,
)
from . import firmware_toc, memory
from .backend import (
    BadValueError,
    LogSpec,
    ParamSpec,
    ReadOnlyParamError,
    UnknownVariableError,
    VarType,
)

logger = logging.getLogger(__name__)

#: Params whose value the firmware sets at run time (not in its image), with
#: the value a Crazyflie 2.1 reports. ``cpu.id0`` is the radio id (set per drone).
DOCUMENTED_PARAMS = {
    "cpu.flash": 1024,               # kB of flash of the STM32F405
    "cpu.id1": 0x5449_4953,          # "SITL": the virtual drone's MCU id words
    "cpu.id2": 0x4C41_4250,          # "PBAL"
    "firmware.revision0": 0x2A18FC29,  # the 2026.08 release commit (2a18fc29)
    "firmware.revision1": 0,
    "firmware.modified": 1,          # not a stock build: the app, and the host platform
    "system.selftestPassed": 1,
    "imu_sensors.BMP3XX": 1,         # the Crazyflie 2.1's barometer (BMP388) is found
}
#: Log variables the host does not model, held at a documented value.
DOCUMENTED_LOGS = {
    "radio.isConnected": 1,          # read only over a link, which is then up
    "radio.rssi": 40,                # dBm below 0: a good link
    "sensfusion6.isInit": 1,
    "sensfusion6.isCalibrated": 1,
    "stabilizer.rtStab": 1000.0,     # Hz, the stabilizer loop rate
}

#: Struct code of a host registry entry -> the SITL's type.
_VAR_TYPES = {t.value[0]: t for t in VarType}
#: High-level "all groups" mask.
_ALL_GROUPS = 0
#: COMMANDER_PRIORITY_HIGHLEVEL (commander.h).
_PRIORITY_HIGHLEVEL = 1
#: RPYT thrust limits (crtp_commander_rpyt.c): below the minimum, motors off.
_RPYT_MIN_THRUST, _RPYT_MAX_THRUST = 1000, 60000
#: TRAJECTORY_LOCATION_MEM (crtp_commander_high_level.c).
_TRAJECTORY_LOCATION_MEM = 1


def _var_type(entry: RegistryEntry) -> VarType:
    return _VAR_TYPES[entry.fmt]


def _check_type(full_name: str, entry: RegistryEntry, firmware_type: VarType) -> None:
    if _var_type(entry) is not firmware_type:
        raise ImportError(f"the host platform's {full_name} is {_var_type(entry).name}, the "
                          f"firmware's is {firmware_type.name}: make "
                          "firmware/app_phasebal/host/src agree")


_stale_warned: set[str] = set()


def _warn_stale(full_name: str) -> None:
    if full_name not in _stale_warned:
        _stale_warned.add(full_name)
        logger.warning("%s is not in %s: appended to the TOC; regenerate the file with "
                       "tools/firmware_toc.py", full_name, firmware_toc.DATA_FILE.name)


def _hl_status(rc: int) -> int:
    # The host returns what crtp_commander_high_level.c answers (EBUSY while blocked, the
    # planner's 1 otherwise; CRTP carries it as one status byte), or -1 for what the model
    # does not fly (a linear go-to): that is answered EINVAL.
    return rc if 0 <= rc < 256 else errno.EINVAL


class AppBackend:
    """One app instance behind a virtual Crazyflie (implements ``DroneBackend``).

    ``drone`` must be started (``AppInstance.start``); the backend does
    not own it (close it, or the :class:`~phasebal.swarm.SimulatedWorld` holding it).
    """

    def __init__(self, drone: AppInstance, name: str = "",
                 toc: firmware_toc.FirmwareToc | None = None):
        self.drone = drone
        self.name = name or f"cf{drone.radio_id}"
        self.radio_id = drone.radio_id
        toc = toc or firmware_toc.load()
        self._bind_params(toc)
        self._bind_logs(toc)
        self._memories = self._bare_crazyflie_21_memories(toc)
        self._priority_before_rpyt: int | None = None
        #: External poses / positions received over CRTP.
        self.pose_count = 0
        #: Peer positions from packed localization packets: radio id -> (x, y, z) m.
        #: The app does not use the firmware's peer-localization table; kept for inspection.
        self.peer_table: dict[int, tuple[float, float, float]] = {}
        #: App-channel packets dropped because the app's receive queue was full.
        self.app_rx_dropped = 0

    # --- registries ----------------------------------------------------------
    def _bind_params(self, toc: firmware_toc.FirmwareToc) -> None:
        host = {e.full_name: e for e in self.drone.params}
        documented = dict(DOCUMENTED_PARAMS, **{"cpu.id0": self.radio_id})
        self._params: list[ParamSpec] = list(toc.params)
        #: TOC id -> host registry index, for the params the host platform has.
        self._param_host: dict[int, int] = {}
        #: TOC id -> value (bytes) of every other param.
        self._param_store: dict[int, bytes] = {}
        self._param_defaults: list[bytes] = []
        for index, spec in enumerate(toc.params):
            full = f"{spec.group}.{spec.name}"
            default = toc.param_defaults[index] or bytes(spec.type.size)
            entry = host.pop(full, None)
            if entry is not None:
                _check_type(full, entry, spec.type)
                self._param_host[index] = entry.index
            else:
                self._param_store[index] = (spec.type.pack(documented[full]) if full in documented
                                            else default)
            self._param_defaults.append(default)
        for entry in host.values():  # an app param newer than the data file
            _warn_stale(entry.full_name)
            self._param_host[len(self._params)] = entry.index
            self._params.append(ParamSpec(entry.group, entry.name, _var_type(entry),
                                          readonly=entry.read_only, persistent=entry.persistent,
                                          block=-1))
            self._param_defaults.append(self.drone.param_read(entry.index))

    def _bind_logs(self, toc: firmware_toc.FirmwareToc) -> None:
        host = {e.full_name: e for e in self.drone.logs}
        self._logs: list[LogSpec] = list(toc.logs)
        self._log_host: dict[int, int] = {}
        self._log_const: dict[int, bytes] = {}
        #: TOC id -> function giving the value, for what the shim itself models.
        self._log_fn: dict[int, Callable[[], bytes]] = {}
        for index, spec in enumerate(toc.logs):
            full = f"{spec.group}.{spec.name}"
            entry = host.pop(full, None)
            if entry is not None:
                _check_type(full, entry, spec.type)
                self._log_host[index] = entry.index
            elif full in DOCUMENTED_LOGS:
                self._log_const[index] = spec.type.pack(DOCUMENTED_LOGS[full])
            else:
                self._log_const[index] = toc.log_boot_values[index] or bytes(spec.type.size)
        for entry in host.values():
            _warn_stale(entry.full_name)
            self._log_host[len(self._logs)] = entry.index
            self._logs.append(LogSpec(entry.group, entry.name, _var_type(entry), block=-1))

    def _bare_crazyflie_21_memories(self, toc: firmware_toc.FirmwareToc) -> list:
        reset_w = toc.param_index("memTst.resetW")

        def take_reset_flag() -> bool:
            if self._param_store[reset_w] != b"\0":
                self._param_store[reset_w] = b"\0"
                return True
            return False

        tester = memory.MemoryTester(take_reset_flag)
        self._log_fn[toc.log_index("memTst.errCntW")] = lambda: struct.pack(
            "<I", tester.write_errors & 0xFFFFFFFF)
        return [
            memory.EepromMemory(0xE7E7E7E700 | self.radio_id),
            memory.TrajectoryMemory(self.drone.trajectory_memory_read,
                                    self.drone.trajectory_memory_write),
            tester,
            memory.DeckMemory(),
            memory.DeckCtrlDfuMemory(),
        ]

    def memories(self) -> list:
        """The memories a bare Crazyflie 2.1 registers, in the firmware's order."""
        return list(self._memories)

    def param_toc(self) -> list[ParamSpec]:
        """The param TOC: the firmware's, in its order."""
        return list(self._params)

    def param_default(self, index: int) -> bytes:
        """The default cflib reads back for param ``index`` (the firmware's)."""
        self._param_index(index)
        return self._param_defaults[index]

    def _param_index(self, index: int) -> ParamSpec:
        if not 0 <= index < len(self._params):
            raise UnknownVariableError(index)
        return self._params[index]

    def read_param(self, index: int) -> bytes:
        """Param ``index`` as little-endian bytes."""
        self._param_index(index)
        host = self._param_host.get(index)
        return self.drone.param_read(host) if host is not None else self._param_store[index]

    def write_param(self, index: int, value: bytes) -> None:
        """Set param ``index``: the host's (its callback runs, as in the param task) or stored.

        As param_logic.c, any value of the right size is taken (NaN included) and
        the write is answered: refusing a value is the param's callback's job (the
        app's put the previous value back, and the client is told: see
        :meth:`take_param_updates`).
        """
        spec = self._param_index(index)
        if spec.readonly:
            raise ReadOnlyParamError(f"{spec.group}.{spec.name} is read-only")
        spec.type.unpack(bytes(value))  # size check
        host = self._param_host.get(index)
        if host is None:
            self._param_store[index] = bytes(value)
            return
        try:
            self.drone.param_write(host, bytes(value))
        except AppInstanceError as error:
            raise BadValueError(str(error)) from None

    def param_source(self, index: int) -> str:
        """Where param ``index`` lives: "host" (modelled) or "stored"."""
        self._param_index(index)
        return "host" if index in self._param_host else "stored"

    def param_value(self, full_name: str) -> float | int:
        """Current value of ``group.name`` as a number (tests, inspection)."""
        for index, spec in enumerate(self._params):
            if f"{spec.group}.{spec.name}" == full_name:
                return spec.type.unpack(self.read_param(index))
        raise KeyError(full_name)

    def take_param_updates(self) -> list[int]:
        """Params (TOC indices) the drone set itself since the last call: paramSetInt/Float
        send them to the client as value-updated (param_logic.c)."""
        toc = {host: index for index, host in self._param_host.items()}
        return [toc[host] for host in self.drone.param_updates() if host in toc]

    def log_toc(self) -> list[LogSpec]:
        """The log TOC: the firmware's, in its order."""
        return list(self._logs)

    def read_log(self, index: int) -> bytes:
        """Log variable ``index`` as little-endian bytes."""
        host = self._log_host.get(index)
        if host is not None:
            return self.drone.log_read(host)
        fn = self._log_fn.get(index)
        if fn is not None:
            return fn()
        try:
            return self._log_const[index]
        except KeyError:
            raise UnknownVariableError(index) from None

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
        """Legacy RPYT (``crtp_commander_rpyt.c``, angle mode): thrust under 1000 = motors off.

        Roll and pitch (deg) tilt the response model, giving it the horizontal
        force of that tilt; the thrust (hover at ``posCtlPid.thrustBase``, at
        most 60000) its vertical force.
        """
        sp = Setpoint()
        sp.mode.roll = sp.mode.pitch = MODE_ABS
        sp.attitude.roll, sp.attitude.pitch = roll, pitch
        sp.mode.yaw = MODE_VELOCITY
        sp.attitudeRate.yaw = -yawrate  # RPYT carries the legacy CW-positive yaw rate
        sp.thrust = 0.0 if thrust < _RPYT_MIN_THRUST else float(min(thrust, _RPYT_MAX_THRUST))
        self._priority_before_rpyt = int(self.drone.truth()["priority"])
        self._stream(sp)

    def retract_close_setpoint(self) -> None:
        """The zero RPYT setpoint was cflib's close_link one, which the radio never delivers.

        Over the radio cflib's close_link loses it with the link's queue, so a
        real drone keeps the commander it had (typically the high-level one
        after a landing); a virtual drone hands back to it likewise, if nothing
        newer took the commander since.
        """
        before = self._priority_before_rpyt
        if before is not None and before <= _PRIORITY_HIGHLEVEL and int(
                self.drone.truth()["priority"]) == PRIORITY_CRTP:
            self.drone.relax_priority()
        self._priority_before_rpyt = None

    def set_zdistance_setpoint(self, roll: float, pitch: float, yawrate: float,
                               z: float) -> None:
        """Roll and pitch (deg, legacy pitch sign), yaw rate (deg/s, + = CCW) at height z (m)."""
        sp = Setpoint()
        sp.mode.z = MODE_ABS
        sp.position.z = z
        sp.mode.yaw = MODE_VELOCITY
        sp.attitudeRate.yaw = yawrate
        sp.mode.roll = sp.mode.pitch = MODE_ABS
        sp.attitude.roll, sp.attitude.pitch = roll, pitch
        self._stream(sp)

    def set_althold_setpoint(self, roll: float, pitch: float, yawrate: float,
                             vz: float) -> None:
        """Roll and pitch (deg), yaw rate (deg/s) at vertical velocity vz (m/s)."""
        sp = Setpoint()
        sp.mode.z = MODE_VELOCITY
        sp.velocity.z = vz
        sp.mode.yaw = MODE_VELOCITY
        sp.attitudeRate.yaw = yawrate
        sp.mode.roll = sp.mode.pitch = MODE_ABS
        sp.attitude.roll, sp.attitude.pitch = roll, pitch
        self._stream(sp)

    def set_manual_setpoint(self, roll: float, pitch: float, yawrate: float, thrust: int,
                            rate: bool) -> None:
        """Manual control: roll/pitch angles (deg) or, with ``rate``, rates; thrust 0..65535.

        The response model has no rate loop: in rate mode it holds level.
        """
        sp = Setpoint()
        if rate:
            sp.mode.roll = sp.mode.pitch = MODE_VELOCITY
            sp.attitudeRate.roll, sp.attitudeRate.pitch = roll, pitch
        else:
            sp.mode.roll = sp.mode.pitch = MODE_ABS
            sp.attitude.roll, sp.attitude.pitch = roll, pitch
        sp.mode.yaw = MODE_VELOCITY
        sp.attitudeRate.yaw = yawrate
        sp.thrust = float(thrust)
        self._stream(sp)

    def set_full_state_setpoint(self, pos: tuple, vel: tuple, acc: tuple,
                                quat: tuple, rates_deg: tuple) -> None:
        """Full state (``fullStateDecoder``): position (m), velocity (m/s), acceleration
        (m/s^2, not used by the response model), attitude quaternion (its yaw is
        followed), body rates (deg/s)."""
        sp = Setpoint()
        sp.mode.x = sp.mode.y = sp.mode.z = MODE_ABS
        sp.position.x, sp.position.y, sp.position.z = pos
        sp.velocity.x, sp.velocity.y, sp.velocity.z = vel
        sp.acceleration.x, sp.acceleration.y, sp.acceleration.z = acc
        sp.attitudeRate.roll, sp.attitudeRate.pitch, sp.attitudeRate.yaw = rates_deg
        sp.attitudeQuaternion[:] = list(quat)
        sp.mode.quat = MODE_ABS
        self._stream(sp)

    def set_stop_setpoint(self) -> None:
        """Stop setpoint (all modes disabled, thrust 0): motors off."""
        self._stream(Setpoint())

    def notify_setpoint_stop(self, remain_valid_ms: int) -> None:
        """Relax the priority (``commanderRelaxPriority``) so the HL commander takes over."""
        self.drone.relax_priority()

    # --- high-level commander ----------------------------------------------------
    def _in_group(self, group_mask: int) -> bool:
        own = int(self.drone.param_get("hlCommander.groupmask"))
        return group_mask == _ALL_GROUPS or bool(group_mask & own)

    def hl_set_group_mask(self, group_mask: int) -> int:
        """Set the groups this drone belongs to (the ``hlCommander.groupmask`` param)."""
        self.drone.param_set("hlCommander.groupmask", group_mask & 0xFF)
        return 0

    def hl_takeoff(self, height: float, duration: float, yaw: float | None,
                   group_mask: int) -> int:
        """Take off to absolute ``height`` (m) in ``duration`` (s); yaw (rad), None = keep."""
        if not self._in_group(group_mask):
            return 0
        if self._blocked():
            return errno.EBUSY
        return _hl_status(self.drone.hl_takeoff(height, duration, yaw))

    def hl_land(self, height: float, duration: float, yaw: float | None,
                group_mask: int) -> int:
        """Land to absolute ``height`` (m) in ``duration`` (s); yaw (rad), None = keep."""
        if not self._in_group(group_mask):
            return 0
        if self._blocked():
            return errno.EBUSY
        return _hl_status(self.drone.hl_land(height, duration, yaw))

    def hl_go_to(self, x: float, y: float, z: float, yaw: float, duration: float,
                 relative: bool, linear: bool, group_mask: int) -> int:
        """Go to (x, y, z) m, yaw (rad) in ``duration`` s (always minimum-jerk: no ``linear``)."""
        if not self._in_group(group_mask):
            return 0
        if self._blocked():
            return errno.EBUSY
        return _hl_status(self.drone.hl_go_to(x, y, z, yaw, duration, relative))

    def hl_takeoff_with_velocity(self, height: float, relative: bool, yaw: float | None,
                                 velocity: float, group_mask: int) -> int:
        """Take off to ``height`` (m, absolute or relative) at ``velocity`` (m/s; 0: vtoff)."""
        if not self._in_group(group_mask):
            return 0
        if self._blocked():
            return errno.EBUSY
        return _hl_status(self.drone.hl_takeoff_with_velocity(height, relative, yaw, velocity))

    def hl_land_with_velocity(self, height: float, relative: bool, yaw: float | None,
                              velocity: float, group_mask: int) -> int:
        """Land to ``height`` (m, absolute or below now) at ``velocity`` (m/s; 0: vland)."""
        if not self._in_group(group_mask):
            return 0
        if self._blocked():
            return errno.EBUSY
        return _hl_status(self.drone.hl_land_with_velocity(height, relative, yaw, velocity))

    def hl_define_trajectory(self, trajectory_id: int, location: int, kind: int, offset: int,
                             n_pieces: int) -> int:
        """Define a trajectory in the trajectory memory; ENOEXEC for an id out of range."""
        if location != _TRAJECTORY_LOCATION_MEM:
            # Only memory trajectories exist; the firmware stores the description anyway.
            return self.drone.hl_define_trajectory(trajectory_id, 0xFF, offset, n_pieces)
        return self.drone.hl_define_trajectory(trajectory_id, kind, offset, n_pieces)

    def hl_start_trajectory(self, trajectory_id: int, timescale: float, relative: bool,
                            relative_yaw: bool, reversed_: bool, group_mask: int) -> int:
        """Start a defined trajectory (errno as the firmware: ENOEXEC, EBUSY, ...)."""
        if not self._in_group(group_mask):
            return 0
        if self._blocked():
            return errno.EBUSY
        return self.drone.hl_start_trajectory(trajectory_id, timescale, relative, relative_yaw,
                                              reversed_)

    def hl_spiral(self, sideways: bool, clockwise: bool, angle: float, r0: float, r_f: float,
                  ascent: float, duration: float, group_mask: int) -> int:
        """Spiral from the current setpoint (rad, m, m, m, s)."""
        if not self._in_group(group_mask):
            return 0
        if self._blocked():
            return errno.EBUSY
        return self.drone.hl_spiral(sideways, clockwise, angle, r0, r_f, ascent, duration)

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
        """``supervisorRequestCrashRecovery(true)``: refused while the drone is still tumbled."""
        return self.drone.crash_recovery()

    def emergency_stop(self) -> None:
        """Motors off; the supervisor locks until reboot."""
        self.drone.emergency_stop()

    def emergency_stop_watchdog(self) -> None:
        """Emergency-stop watchdog: from the first notification, one is needed every second."""
        self.drone.emergency_stop_watchdog()

    def supervisor_flags(self) -> tuple[bool, bool, bool]:
        """(armed, crashed, can fly) now: what the firmware's CRTP answers read."""
        return self.drone.supervisor_flags()

    def _blocked(self) -> bool:
        # crtpCommanderBlock: while the supervisor does not let it fly, the high-level
        # commander refuses with EBUSY.
        return not self.drone.supervisor_flags()[2]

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
