"""One app-in-the-loop instance: a private copy of the app + host platform library.

The app keeps firmware-style static state, so every drone loads its own copy
of ``libphasebal_app.so`` (copied to a temporary file before ``ctypes.CDLL``;
the dynamic loader would otherwise hand back the same instance). The copy
runs the app's own sources unchanged: ``appMain`` in a thread that the host
layer's ``vTaskDelayUntil`` / ``vTaskDelay`` / ``appchannelReceiveDataPacket``
block until :meth:`AppInstance.advance` moves simulated time to their
wake-up, with a strict hand-over so that exactly one thread runs at a time.

:class:`AppInstance` offers what a virtual Crazyflie's CRTP services need
(:class:`phasebal.sitl.app_backend.AppBackend` adapts it to them):
param and log registries (enumerate, read and write as bytes), external pose,
generic and hover setpoints, high-level commander, supervisor arming and
emergency stop, app-channel packets both ways, console text. Units: m, rad
(yaw of the HL commander), deg/s (hover yaw rate), world frame.
"""

from __future__ import annotations

import ctypes
import os
import shutil
import struct
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, fields
from pathlib import Path

#: Param type bits (crazyflie-firmware param.h).
PARAM_RONLY = 1 << 6
PARAM_CORE = 1 << 5
PARAM_PERSISTENT = 1 << 8
_PARAM_FORMATS = {0x08: "B", 0x00: "b", 0x09: "H", 0x01: "h", 0x0A: "I", 0x02: "i", 0x06: "f"}
_LOG_FORMATS = {1: "B", 2: "H", 3: "I", 4: "b", 5: "h", 6: "i", 7: "f"}
#: Commander priorities (commander.h).
PRIORITY_CRTP = 2
PRIORITY_EXTRX = 3
#: Truth fields returned by :meth:`AppInstance.truth`.
TRUTH_FIELDS = (
    "x",
    "y",
    "z",
    "vx",
    "vy",
    "vz",
    "yaw",
    "yaw_rate",
    "motors_on",
    "crashed",
    "locked",
    "priority",
)


#: Supervisor states in the firmware's order (supervisor_state_machine.c).
SUPERVISOR_STATES = (
    "Not initialized",
    "Pre-flight checks not passed",
    "Pre-flight checks passed",
    "Arming",
    "Ready to fly",
    "Flying",
    "Landed",
    "Reset",
    "Warning, level out",
    "Exception, free fall",
    "Locked",
    "Crashed",
)


class AppInstanceError(RuntimeError):
    """The host platform refused a call (the message says which and why)."""


@dataclass(frozen=True)
class ResponseModel:
    """Quadrotor response model of the host platform (Crazyflie 2.x, PID controller).

    Velocity and yaw-rate tracking with first-order lags and limits; position
    loops for the high-level commander; estimator correction gain per pose.
    """

    tau_xy_s: float = 0.20
    tau_z_s: float = 0.25
    tau_yaw_s: float = 0.10
    acc_max_m_s2: float = 3.5
    vxy_max_m_s: float = 2.0
    vz_max_m_s: float = 1.0
    yaw_rate_max_rad_s: float = 6.98
    kp_xy: float = 2.0
    kp_z: float = 2.0
    kp_yaw: float = 6.0
    estimator_gain: float = 0.5

    def as_array(self) -> list[float]:
        """Values in the order of host_exports.h's PB_MODEL_* fields."""
        return [float(getattr(self, f.name)) for f in fields(self)]


class Setpoint(ctypes.Structure):
    """Mirror of the firmware's ``setpoint_t`` (stabilizer_types.h)."""

    class _Att(ctypes.Structure):
        _fields_ = [
            ("timestamp", ctypes.c_uint32),
            ("roll", ctypes.c_float),
            ("pitch", ctypes.c_float),
            ("yaw", ctypes.c_float),
        ]

    class _Vec(ctypes.Structure):
        _fields_ = [
            ("timestamp", ctypes.c_uint32),
            ("x", ctypes.c_float),
            ("y", ctypes.c_float),
            ("z", ctypes.c_float),
        ]

    class _Mode(ctypes.Structure):
        _fields_ = [(n, ctypes.c_int) for n in ("x", "y", "z", "roll", "pitch", "yaw", "quat")]

    _fields_ = [
        ("timestamp", ctypes.c_uint32),
        ("attitude", _Att),
        ("attitudeRate", _Att),
        ("attitudeQuaternion", ctypes.c_float * 4),
        ("thrust", ctypes.c_float),
        ("position", _Vec),
        ("velocity", _Vec),
        ("acceleration", _Vec),
        ("jerk", _Vec),
        ("velocity_body", ctypes.c_bool),
        ("mode", _Mode),
    ]


#: stab_mode_t values.
MODE_DISABLE, MODE_ABS, MODE_VELOCITY = 0, 1, 2


@dataclass(frozen=True)
class RegistryEntry:
    """One param or log variable: index, group, name, type code and flags."""

    index: int
    group: str
    name: str
    type: int
    size: int
    fmt: str
    read_only: bool = False
    persistent: bool = False

    @property
    def full_name(self) -> str:
        """``group.name``."""
        return f"{self.group}.{self.name}"


def library_path() -> Path:
    """The host app library built by ``pip install`` / tools/dev_build.sh."""
    return Path(__file__).resolve().parent.parent / "libphasebal_app.so"


def _bind(lib: ctypes.CDLL) -> None:
    c = ctypes
    sig = {
        "pbHostInit": (c.c_int32, [c.c_uint32, c.c_uint8]),
        "pbHostSetModel": (c.c_int32, [c.POINTER(c.c_double), c.c_int32]),
        "pbHostPlace": (None, [c.c_double] * 4),
        "pbHostStart": (c.c_int32, []),
        "pbHostAdvance": (c.c_int32, [c.c_uint32]),
        "pbHostShutdown": (None, []),
        "pbHostTick": (c.c_uint32, []),
        "pbHostGetTruth": (None, [c.POINTER(c.c_double)]),
        "pbHostExtPose": (None, [c.c_float] * 7),
        "pbHostSetBattery": (None, [c.c_float]),
        "pbHostP2PPop": (c.c_int32, [c.c_char_p, c.POINTER(c.c_uint32)]),
        "pbHostP2PDeliver": (c.c_int32, [c.c_char_p, c.c_int32, c.c_uint8, c.c_uint32]),
        "pbHostP2POutCount": (c.c_int32, []),
        "pbHostAppPush": (c.c_int32, [c.c_char_p, c.c_int32]),
        "pbHostAppPop": (c.c_int32, [c.c_char_p]),
        "pbHostConsoleRead": (c.c_int32, [c.c_char_p, c.c_int32]),
        "pbHostSetpoint": (c.c_int32, [c.POINTER(Setpoint), c.c_int32]),
        "pbHostHover": (c.c_int32, [c.c_float] * 4),
        "pbHostHlTakeoff": (c.c_int32, [c.c_float, c.c_float]),
        "pbHostHlLand": (c.c_int32, [c.c_float, c.c_float]),
        "pbHostHlGoTo": (c.c_int32, [c.c_float] * 5 + [c.c_int32]),
        "pbHostHlStop": (c.c_int32, []),
        "pbHostArm": (c.c_int32, [c.c_int32]),
        "pbHostEmergencyStop": (None, []),
        "pbHostEmergencyStopWatchdog": (None, []),
        "pbHostCrashRecovery": (c.c_int32, []),
        "pbHostSupervisorState": (c.c_int32, []),
        "supervisorIsArmed": (c.c_bool, []),
        "supervisorIsCrashed": (c.c_bool, []),
        "supervisorCanFly": (c.c_bool, []),
        "pbHostSetUpsideDown": (None, [c.c_int32]),
        "pbHostHlSpiral": (c.c_int, [c.c_int32, c.c_int32] + [c.c_float] * 5),
        "pbHostHlTakeoffWithVelocity": (c.c_int, [c.c_float, c.c_int32, c.c_float, c.c_int32,
                                                  c.c_float]),
        "pbHostHlLandWithVelocity": (c.c_int, [c.c_float, c.c_int32, c.c_float, c.c_int32,
                                               c.c_float]),
        "pbHostTrajMemWrite": (c.c_int32, [c.c_uint32, c.c_char_p, c.c_uint32]),
        "pbHostTrajMemRead": (c.c_int32, [c.c_uint32, c.c_char_p, c.c_uint32]),
        "crtpCommanderHighLevelDefineTrajectory": (c.c_int, [c.c_uint8, c.c_uint8, c.c_uint32,
                                                             c.c_uint8]),
        "crtpCommanderHighLevelStartTrajectory": (c.c_int, [c.c_uint8, c.c_float, c.c_bool,
                                                            c.c_bool, c.c_bool]),
        "pbHostParamCount": (c.c_int32, []),
        "pbHostParamInfo": (
            c.c_int32,
            [c.c_int32, c.POINTER(c.c_char_p), c.POINTER(c.c_char_p), c.POINTER(c.c_int32)],
        ),
        "pbHostParamRead": (c.c_int32, [c.c_int32, c.c_char_p]),
        "pbHostParamWrite": (c.c_int32, [c.c_int32, c.c_char_p, c.c_int32]),
        "pbHostLogCount": (c.c_int32, []),
        "pbHostLogInfo": (
            c.c_int32,
            [c.c_int32, c.POINTER(c.c_char_p), c.POINTER(c.c_char_p), c.POINTER(c.c_int32)],
        ),
        "pbHostLogRead": (c.c_int32, [c.c_int32, c.c_char_p]),
        "pbHostSizeofSetpoint": (c.c_int32, []),
        "pbHostParamUpdatedPop": (c.c_int32, []),
        "pbHostBadSetpoints": (c.c_uint32, []),
        "pbHostBadHlCalls": (c.c_uint32, []),
        "pbHostJudgeMission": (c.c_int32, [c.c_float, c.c_float, c.POINTER(c.c_float),
                                           c.POINTER(c.c_float)]),
        "pbHostHlRefusals": (c.c_uint32, []),
        # Firmware API the host platform implements for the app, used by the CRTP services.
        "commanderRelaxPriority": (None, []),
        "commanderGetInactivityTime": (c.c_uint32, []),
        "crtpCommanderHighLevelTakeoffYaw": (c.c_int, [c.c_float] * 3),
        "crtpCommanderHighLevelLandYaw": (c.c_int, [c.c_float] * 3),
    }
    for name, (res, args) in sig.items():
        fn = getattr(lib, name)
        fn.restype = res
        fn.argtypes = args


class AppInstance:
    """One simulated Crazyflie running app_phasebal (see the module docstring).

    ``radio_id`` is the low byte of the radio address; ``boot_tick`` the
    drone's tick counter at simulation time 0 (drones boot at different times).
    """

    def __init__(
        self,
        radio_id: int,
        boot_tick: int = 0,
        model: ResponseModel | None = None,
        library: Path | None = None,
    ):
        src = Path(library) if library else library_path()
        if not src.exists():
            raise ImportError(
                f"{src} is missing: build it with tools/dev_build.sh or 'pip install .'"
            )
        fd, tmp = tempfile.mkstemp(prefix=f"phasebal_cf{radio_id}_", suffix=".so")
        os.close(fd)
        shutil.copyfile(src, tmp)
        try:
            self._lib = ctypes.CDLL(tmp, mode=os.RTLD_LOCAL)
        finally:
            os.unlink(tmp)  # the mapping stays valid
        _bind(self._lib)
        if self._lib.pbHostSizeofSetpoint() != ctypes.sizeof(Setpoint):
            raise ImportError(f"{src}: setpoint_t layout differs from the Python mirror")
        self.radio_id = radio_id
        self._boot_tick = boot_tick
        self._closed = False
        self._buf = ctypes.create_string_buffer(128)
        self._truth = (ctypes.c_double * len(TRUTH_FIELDS))()
        if self._lib.pbHostInit(boot_tick & 0xFFFFFFFF, radio_id & 0xFF) != 0:
            raise AppInstanceError("pbHostInit refused (already started)")
        m = (model or ResponseModel()).as_array()
        if self._lib.pbHostSetModel((ctypes.c_double * len(m))(*m), len(m)) != 0:
            raise AppInstanceError(f"response model refused: {model}")
        self.params = self._registry(self._lib.pbHostParamCount, self._lib.pbHostParamInfo, True)
        self.logs = self._registry(self._lib.pbHostLogCount, self._lib.pbHostLogInfo, False)
        self._params_by_name = {e.full_name: e for e in self.params}
        self._logs_by_name = {e.full_name: e for e in self.logs}
        self._started = False

    # ---- registries ----------------------------------------------------------------
    def _registry(self, count, info, is_param: bool) -> list[RegistryEntry]:
        out = []
        for i in range(count()):
            g, n, t = ctypes.c_char_p(), ctypes.c_char_p(), ctypes.c_int32()
            info(i, ctypes.byref(g), ctypes.byref(n), ctypes.byref(t))
            code = t.value
            group, name = (g.value or b"").decode(), (n.value or b"").decode()
            if is_param:
                fmt = _PARAM_FORMATS[code & 0x0F]
                entry = RegistryEntry(
                    i,
                    group,
                    name,
                    code,
                    struct.calcsize(fmt),
                    fmt,
                    bool(code & PARAM_RONLY),
                    bool(code & PARAM_PERSISTENT),
                )
            else:
                fmt = _LOG_FORMATS[code & 0x0F]
                entry = RegistryEntry(i, group, name, code, struct.calcsize(fmt), fmt)
            out.append(entry)
        return out

    def _param(self, name: str) -> RegistryEntry:
        try:
            return self._params_by_name[name]
        except KeyError:
            raise KeyError(f"no parameter {name!r} on this drone") from None

    def _log(self, name: str) -> RegistryEntry:
        try:
            return self._logs_by_name[name]
        except KeyError:
            raise KeyError(f"no log variable {name!r} on this drone") from None

    def param_read(self, name_or_index: str | int) -> bytes:
        """Raw little-endian bytes of a parameter."""
        e = (
            self.params[name_or_index]
            if isinstance(name_or_index, int)
            else self._param(name_or_index)
        )
        n = self._lib.pbHostParamRead(e.index, self._buf)
        return self._buf.raw[:n]

    def param_write(self, name_or_index: str | int, data: bytes) -> None:
        """Write raw bytes to a parameter (its callback runs, as in the param task)."""
        e = (
            self.params[name_or_index]
            if isinstance(name_or_index, int)
            else self._param(name_or_index)
        )
        rc = self._lib.pbHostParamWrite(e.index, bytes(data), len(data))
        if rc == -2:
            raise AppInstanceError(f"{e.full_name} is read-only")
        if rc < 0:
            raise AppInstanceError(
                f"{e.full_name}: write of {len(data)} bytes refused ({e.size} expected)"
            )

    def judge_mission(self, speed: float, u_max: float, arena_min: Sequence[float],
                      arena_max: Sequence[float]) -> None:
        """Tell the test instrumentation the mission this drone was given (law speed m/s,
        effective u_max rad/s, arena box m): :meth:`bad_setpoints` and :meth:`bad_hl_calls`
        judge against it, independently of the app's own checks."""
        lo = (ctypes.c_float * 3)(*arena_min)
        hi = (ctypes.c_float * 3)(*arena_max)
        if self._lib.pbHostJudgeMission(speed, u_max, lo, hi) != 0:
            raise AppInstanceError(f"judge: mission envelope not finite or empty "
                               f"(speed {speed}, u_max {u_max}, arena {arena_min}..{arena_max})")

    def bad_setpoints(self) -> int:
        """Setpoints handed to the commander so far with a non-finite field the controller reads
        for their modes, or outside the mission's speed, yaw-rate or arena envelope (see
        :meth:`judge_mission`; finiteness only before it). Test instrumentation: must stay 0."""
        return int(self._lib.pbHostBadSetpoints())

    def bad_hl_calls(self) -> int:
        """High-level take-off, land and go-to calls so far with a non-finite or out-of-arena
        target or a duration not finite or not positive (must stay 0)."""
        return int(self._lib.pbHostBadHlCalls())

    def hl_refusals(self) -> int:
        """High-level commander calls refused so far (the app must cause none)."""
        return int(self._lib.pbHostHlRefusals())

    def param_updates(self) -> list[int]:
        """Indices of params the drone set itself since the last call (paramSetInt/Float).

        The firmware tells a connected client each such value (MISC_VALUE_UPDATED).
        """
        out = []
        while (index := int(self._lib.pbHostParamUpdatedPop())) >= 0:
            out.append(index)
        return out

    def param_get(self, name: str) -> float | int:
        """Value of a parameter as a Python number."""
        e = self._param(name)
        return struct.unpack("<" + e.fmt, self.param_read(name))[0]

    def param_set(self, name: str, value: float | int) -> None:
        """Set a parameter from a Python number."""
        e = self._param(name)
        self.param_write(name, struct.pack("<" + e.fmt, value))

    def log_read(self, name_or_index: str | int) -> bytes:
        """Raw little-endian bytes of a log variable."""
        e = self.logs[name_or_index] if isinstance(name_or_index, int) else self._log(name_or_index)
        n = self._lib.pbHostLogRead(e.index, self._buf)
        return self._buf.raw[:n]

    def log_get(self, name: str) -> float | int:
        """Value of a log variable as a Python number."""
        e = self._log(name)
        return struct.unpack("<" + e.fmt, self.log_read(name))[0]

    # ---- time -------------------------------------------------------------------------
    def place(self, x: float, y: float, z: float = 0.0, yaw: float = 0.0) -> None:
        """Put the drone at a pose (m, rad) before it starts; the estimate starts there."""
        self._lib.pbHostPlace(x, y, z, yaw)

    def start(self) -> None:
        """Start the app task (appMain runs at the first :meth:`advance`)."""
        if self._lib.pbHostStart() != 0:
            raise AppInstanceError("the app task could not be started")
        self._started = True

    def advance(self, ms: int = 1) -> int:
        """Advance simulated time by ``ms`` ticks; returns the number of outgoing P2P packets."""
        if self._lib.pbHostAdvance(ms) != 0:
            raise AppInstanceError("the app task is not running (appMain returned or not started)")
        return self._lib.pbHostP2POutCount()

    @property
    def tick(self) -> int:
        """The drone's own tick counter (ms)."""
        return int(self._lib.pbHostTick())

    def truth(self) -> dict[str, float]:
        """True state of the response model (m, m/s, rad, flags)."""
        self._lib.pbHostGetTruth(self._truth)
        return dict(zip(TRUTH_FIELDS, list(self._truth), strict=True))

    # ---- inputs ---------------------------------------------------------------------------
    def send_extpose(
        self, x: float, y: float, z: float, qx: float, qy: float, qz: float, qw: float
    ) -> None:
        """External pose (MoCap) into the estimator (m, unit quaternion)."""
        self._lib.pbHostExtPose(x, y, z, qx, qy, qz, qw)

    def set_battery(self, volts: float) -> None:
        """Force the battery voltage (V); a value <= 0 returns to the discharge model, NaN
        stands for a broken reading (pm.vbat reads NaN)."""
        self._lib.pbHostSetBattery(volts)

    def send_setpoint(self, setpoint: Setpoint, priority: int = PRIORITY_CRTP) -> None:
        """Generic commander setpoint (as CRTP port 7 would deliver it, priority CRTP)."""
        if self._lib.pbHostSetpoint(ctypes.byref(setpoint), priority) != 0:
            raise AppInstanceError(f"setpoint priority {priority} out of range")

    def send_hover_setpoint(self, vx: float, vy: float, yawrate_deg_s: float, z: float) -> None:
        """cflib's hover setpoint: body-frame velocity (m/s), yaw rate (deg/s), height (m)."""
        self._lib.pbHostHover(vx, vy, yawrate_deg_s, z)

    def hl_takeoff(self, height: float, duration_s: float, yaw_rad: float | None = None) -> int:
        """High-level takeoff to absolute ``height`` (m); yaw (rad), None keeps it; 0 on success."""
        if yaw_rad is None:
            return int(self._lib.pbHostHlTakeoff(height, duration_s))
        return int(self._lib.crtpCommanderHighLevelTakeoffYaw(height, duration_s, yaw_rad))

    def hl_land(self, height: float, duration_s: float, yaw_rad: float | None = None) -> int:
        """High-level land to absolute ``height`` (m); yaw (rad), None keeps it; 0 on success."""
        if yaw_rad is None:
            return int(self._lib.pbHostHlLand(height, duration_s))
        return int(self._lib.crtpCommanderHighLevelLandYaw(height, duration_s, yaw_rad))

    def relax_priority(self) -> None:
        """``commanderRelaxPriority``: what CRTP notify-setpoint-stop does (HL may take over)."""
        self._lib.commanderRelaxPriority()

    def hl_go_to(
        self,
        x: float,
        y: float,
        z: float,
        yaw_rad: float,
        duration_s: float,
        relative: bool = False,
    ) -> int:
        """High-level go-to; 0 on success."""
        return int(self._lib.pbHostHlGoTo(x, y, z, yaw_rad, duration_s, 1 if relative else 0))

    def hl_takeoff_with_velocity(self, height: float, relative: bool, yaw_rad: float | None,
                                 velocity: float) -> int:
        """Take off to ``height`` (m, absolute or relative) at ``velocity`` (m/s; <= 0: vtoff)."""
        return int(self._lib.pbHostHlTakeoffWithVelocity(height, 1 if relative else 0,
                                                         yaw_rad or 0.0, yaw_rad is None, velocity))

    def hl_land_with_velocity(self, height: float, relative: bool, yaw_rad: float | None,
                              velocity: float) -> int:
        """Land to ``height`` (m, absolute, or relative: below now) at ``velocity`` (m/s)."""
        return int(self._lib.pbHostHlLandWithVelocity(height, 1 if relative else 0,
                                                      yaw_rad or 0.0, yaw_rad is None, velocity))

    def hl_spiral(self, sideways: bool, clockwise: bool, angle: float, r0: float, r_f: float,
                  ascent: float, duration: float) -> int:
        """High-level spiral (rad, m, m, m, s) from the current setpoint; errno, 0 on success."""
        return int(self._lib.pbHostHlSpiral(int(sideways), int(clockwise), angle, r0, r_f, ascent,
                                            duration))

    def hl_define_trajectory(self, trajectory_id: int, kind: int, offset: int,
                             n_pieces: int) -> int:
        """Define a trajectory in the trajectory memory (kind 0 poly4d, 1 compressed)."""
        return int(self._lib.crtpCommanderHighLevelDefineTrajectory(trajectory_id, kind, offset,
                                                                    n_pieces))

    def hl_start_trajectory(self, trajectory_id: int, timescale: float, relative_position: bool,
                            relative_yaw: bool, reversed_: bool) -> int:
        """Start a defined trajectory; errno as the firmware answers, 0 on success."""
        return int(self._lib.crtpCommanderHighLevelStartTrajectory(
            trajectory_id, timescale, relative_position, relative_yaw, reversed_))

    def trajectory_memory_write(self, offset: int, data: bytes) -> bool:
        """Write the 4 KB trajectory memory; False when out of range."""
        return self._lib.pbHostTrajMemWrite(offset, bytes(data), len(data)) == 0

    def trajectory_memory_read(self, offset: int, length: int) -> bytes | None:
        """Read the trajectory memory; None when out of range."""
        buf = ctypes.create_string_buffer(max(length, 1))
        if self._lib.pbHostTrajMemRead(offset, buf, length) != 0:
            return None
        return buf.raw[:length]

    def hl_stop(self) -> int:
        """Stop the high-level planner (motors off if it is in control)."""
        return int(self._lib.pbHostHlStop())

    def arming_request(self, arm: bool) -> bool:
        """Supervisor arming request; True if accepted."""
        return self._lib.pbHostArm(1 if arm else 0) == 0

    def emergency_stop(self) -> None:
        """Emergency stop: the supervisor stops the motors and locks within 40 ms."""
        self._lib.pbHostEmergencyStop()

    def emergency_stop_watchdog(self) -> None:
        """Emergency-stop watchdog notification: from the first, one is needed every second."""
        self._lib.pbHostEmergencyStopWatchdog()

    def crash_recovery(self) -> bool:
        """Supervisor crash recovery; True if accepted (refused while still tumbled)."""
        return self._lib.pbHostCrashRecovery() == 0

    def supervisor_flags(self) -> tuple[bool, bool, bool]:
        """(armed, crashed, can fly) as the supervisor holds them now."""
        lib = self._lib
        return bool(lib.supervisorIsArmed()), bool(lib.supervisorIsCrashed()), bool(
            lib.supervisorCanFly())

    @property
    def supervisor_state(self) -> str:
        """The supervisor's state, as the firmware names it (e.g. "Ready to fly")."""
        return SUPERVISOR_STATES[int(self._lib.pbHostSupervisorState())]

    def set_upside_down(self, flipped: bool) -> None:
        """Test hook: the accelerometer reads the drone upside down (a tumble) or not."""
        self._lib.pbHostSetUpsideDown(1 if flipped else 0)

    # ---- packets -----------------------------------------------------------------------------
    def appchannel_send(self, data: bytes) -> bool:
        """Ground -> drone app-channel packet (<= 30 bytes); False if the rx queue is full."""
        if not 0 < len(data) <= 30:
            raise ValueError(f"app-channel packets are 1..30 bytes, not {len(data)}")
        return self._lib.pbHostAppPush(bytes(data), len(data)) == 0

    def appchannel_receive(self) -> list[bytes]:
        """Drone -> ground app-channel packets sent since the last call."""
        out: list[bytes] = []
        while True:
            n = self._lib.pbHostAppPop(self._buf)
            if n < 0:
                return out
            out.append(self._buf.raw[:n])

    def p2p_pop(self) -> list[tuple[int, int, bytes]]:
        """P2P broadcasts sent since the last call: (drone tick, port, data)."""
        out: list[tuple[int, int, bytes]] = []
        tick = ctypes.c_uint32()
        while True:
            n = self._lib.pbHostP2PPop(self._buf, ctypes.byref(tick))
            if n < 0:
                return out
            raw = self._buf.raw[: n + 1]
            out.append((int(tick.value), raw[0] & 0x0F, raw[1:]))

    def p2p_deliver(self, port: int, data: bytes, at_tick: int, rssi: int = 40) -> None:
        """Queue a P2P packet for the callback at the drone's tick ``at_tick``."""
        raw = bytes([port & 0x0F]) + bytes(data)
        if self._lib.pbHostP2PDeliver(raw, len(data), rssi, at_tick & 0xFFFFFFFF) != 0:
            raise AppInstanceError("P2P receive queue full or packet too long")

    def console(self) -> str:
        """Console text (DEBUG_PRINT) since the last call."""
        buf = ctypes.create_string_buffer(8192)
        n = self._lib.pbHostConsoleRead(buf, len(buf))
        return buf.raw[:n].decode(errors="replace")

    def close(self) -> None:
        """Stop the app task (the library copy stays mapped until exit)."""
        if not self._closed and self._started:
            self._lib.pbHostShutdown()
        self._closed = True

    def __enter__(self) -> AppInstance:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:  # pragma: no cover - best effort
        try:
            self.close()
        except Exception:  # noqa: BLE001 - a finalizer must not raise
            pass


def registry_names(entries: Sequence[RegistryEntry]) -> list[str]:
    """``group.name`` of every entry."""
    return [e.full_name for e in entries]
