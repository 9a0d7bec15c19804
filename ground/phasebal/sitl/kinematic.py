"""A point-mass Crazyflie for tests and development: NOT the app, NOT the firmware.

:class:`KinematicCrazyflie` is a :class:`~phasebal.sitl.backend.DroneBackend`
good enough to exercise the CRTP server with cflib: it takes off, lands,
goes to points, follows hover and velocity setpoints, and reports its state
in the firmware's log names. It has no attitude, no motors, no noise and no
phase-balancing law; the app backend (the C app in the host swarm
simulation) replaces it for anything about flight quality.

Model (world frame, z up, m, s): the state *is* the estimate. Each step the
velocity is the setpoint's feed-forward velocity plus a pull of
``1/TRACKING_TAU_S`` towards its position, capped at ``MAX_SPEED``; motors
off means falling at 1 g to the floor (z = 0). External poses overwrite the
position (and yaw, from the quaternion): an ideal estimator with ideal
motion capture.

Firmware behaviour it copies, because missions depend on it:
- streaming a setpoint (CRTP priority) stops the high-level planner; after
  ``notify_setpoint_stop`` a stopped planner means motors off;
- a streamed setpoint older than 500 ms levels out (x/y velocity 0, z held),
  older than 2000 ms stops the motors and locks the supervisor;
- emergency stop locks the supervisor until reboot (a new backend);
- a land whose target height is <= 0.1 m stops the motors once finished
  (on a real drone the motors idle until a stop; missions send one anyway);
- ``kalman.resetEstimation`` is cleared by the drone after the reset.
The app-channel "app" echoes every packet back; the console prints a boot
line and supervisor events.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from .backend import (
    BadValueError,
    LogSpec,
    ParamSpec,
    ReadOnlyParamError,
    UnknownVariableError,
    VarType,
)

#: Time constant of the pull towards a position setpoint (s).
TRACKING_TAU_S = 0.1
#: Speed cap (m/s).
MAX_SPEED = 3.0
#: Gravity (m/s^2), for falling with motors off.
GRAVITY = 9.81
#: Setpoint age (ms) after which the drone levels out / stops and locks.
SETPOINT_LEVEL_OUT_MS = 500
SETPOINT_STOP_MS = 2000
#: Kalman position variance reported (m^2), constant: the estimate is ideal.
POSITION_VARIANCE = 1e-4
#: Land target height (m) at or below which the motors stop when landed.
LANDED_HEIGHT = 0.1

# supervisor.info bits (supervisor.c).
BIT_CAN_BE_ARMED, BIT_IS_ARMED, BIT_AUTO_ARMED, BIT_CAN_FLY = 0, 1, 2, 3
BIT_IS_FLYING, BIT_IS_LOCKED, BIT_HL_ACTIVE, BIT_HL_FINISHED, BIT_HL_DISABLED = 4, 6, 8, 9, 10

_PARAMS = (
    # (spec, default)
    (ParamSpec("stabilizer", "estimator", VarType.UINT8), 1),
    (ParamSpec("stabilizer", "controller", VarType.UINT8), 1),
    (ParamSpec("stabilizer", "stop", VarType.UINT8), 0),
    (ParamSpec("kalman", "resetEstimation", VarType.UINT8), 0),
    (ParamSpec("locSrv", "extPosStdDev", VarType.FLOAT), 0.01),
    (ParamSpec("locSrv", "extQuatStdDev", VarType.FLOAT), 4.5e-3),
    (ParamSpec("hlCommander", "groupmask", VarType.UINT8), 0),
    (ParamSpec("cppm", "angRoll", VarType.FLOAT, persistent=True), 50.0),
    (ParamSpec("firmware", "revision0", VarType.UINT32, readonly=True), 0),
    (ParamSpec("firmware", "modified", VarType.UINT8, readonly=True), 0),
)


@dataclass
class _Segment:
    """A high-level trajectory piece from ``start`` to ``end`` (m, deg) over ``duration`` s."""

    start: tuple[float, float, float, float]
    end: tuple[float, float, float, float]
    t0: float
    duration: float
    linear: bool
    lands: bool

    def sample(self, t: float) -> tuple[list[float], list[float]]:
        """Position+yaw (m, deg) and their rates (m/s, deg/s) at time ``t`` (s)."""
        if self.duration <= 0.0:
            return list(self.end), [0.0] * 4
        tau = min(max((t - self.t0) / self.duration, 0.0), 1.0)
        if self.linear:
            s, ds = tau, (1.0 if tau < 1.0 else 0.0) / self.duration
        else:  # the quintic with zero velocity and acceleration at both ends
            s = tau**3 * (10 - 15 * tau + 6 * tau**2)
            ds = 30 * tau**2 * (1 - tau) ** 2 / self.duration
        pos = [a + (b - a) * s for a, b in zip(self.start, self.end, strict=True)]
        rate = [(b - a) * ds for a, b in zip(self.start, self.end, strict=True)]
        return pos, rate

    def finished(self, t: float) -> bool:
        """True once the segment's duration has elapsed at time ``t`` (s)."""
        return t >= self.t0 + self.duration


class KinematicCrazyflie:
    """Point-mass test drone implementing :class:`~phasebal.sitl.backend.DroneBackend`.

    ``position`` is the start (m, world frame), ``yaw`` the start heading
    (deg). ``auto_arm`` mimics a Crazyflie that needs no arming request.
    """

    def __init__(self, radio_id: int = 0, position: tuple[float, float, float] = (0.0, 0.0, 0.0),
                 yaw: float = 0.0, auto_arm: bool = True):
        self.radio_id = radio_id
        self.auto_arm = auto_arm
        self.pos = list(position)
        self.vel = [0.0, 0.0, 0.0]
        self.yaw = yaw
        self.t = 0.0
        self.armed = auto_arm
        self.locked = False
        self.motors_on = False
        self.segment: _Segment | None = None
        self.planner_stopped = False
        self.streaming: tuple[str, tuple[float, ...]] | None = None
        self.setpoint_time = 0.0
        #: External poses/positions received, and the last one (x, y, z, yaw deg or None).
        self.pose_count = 0
        self.last_pose: tuple[float, float, float, float | None] | None = None
        self.pose_tick_ms = 0
        #: Peer positions told through packed localization packets: id -> (x, y, z).
        self.peer_table: dict[int, tuple[float, float, float]] = {}
        self.app_inbox: list[bytes] = []
        self._app_outbox: list[bytes] = []
        self._console = f"SYS: phasebal kinematic test drone, radio id {radio_id}\n"
        self._param_specs = [spec for spec, _ in _PARAMS]
        self._param_values: list[float] = [default for _, default in _PARAMS]
        self._param_index = {f"{s.group}.{s.name}": i for i, s in enumerate(self._param_specs)}
        self._logs: list[tuple[LogSpec, Callable[[], float]]] = [
            (LogSpec("stateEstimate", "x", VarType.FLOAT), lambda: self.pos[0]),
            (LogSpec("stateEstimate", "y", VarType.FLOAT), lambda: self.pos[1]),
            (LogSpec("stateEstimate", "z", VarType.FLOAT), lambda: self.pos[2]),
            (LogSpec("stateEstimate", "vx", VarType.FLOAT), lambda: self.vel[0]),
            (LogSpec("stateEstimate", "vy", VarType.FLOAT), lambda: self.vel[1]),
            (LogSpec("stateEstimate", "vz", VarType.FLOAT), lambda: self.vel[2]),
            (LogSpec("stateEstimate", "yaw", VarType.FLOAT), lambda: self.yaw),
            (LogSpec("pm", "vbat", VarType.FLOAT), self._battery_voltage),
            (LogSpec("supervisor", "info", VarType.UINT16), self.supervisor_bitfield),
            (LogSpec("locSrvZ", "tick", VarType.UINT16), lambda: self.pose_tick_ms & 0xFFFF),
            # Constant, converged position variances (m^2): what cflib's
            # Swarm.reset_estimators() waits on.
            (LogSpec("kalman", "varPX", VarType.FLOAT), lambda: POSITION_VARIANCE),
            (LogSpec("kalman", "varPY", VarType.FLOAT), lambda: POSITION_VARIANCE),
            (LogSpec("kalman", "varPZ", VarType.FLOAT), lambda: POSITION_VARIANCE),
        ]

    # --- convenience for tests ---------------------------------------------
    def param(self, complete_name: str) -> float:
        """Value of param ``group.name`` (for tests)."""
        return self._param_values[self._param_index[complete_name]]

    @property
    def flying(self) -> bool:
        """True while the motors run."""
        return self.motors_on

    # --- registries --------------------------------------------------------
    def param_toc(self) -> list[ParamSpec]:
        """The param registry (see module docstring for the names)."""
        return list(self._param_specs)

    def read_param(self, index: int) -> bytes:
        """Param ``index`` as little-endian bytes."""
        if not 0 <= index < len(self._param_specs):
            raise UnknownVariableError(index)
        return self._param_specs[index].type.pack(self._param_values[index])

    def write_param(self, index: int, value: bytes) -> None:
        """Set param ``index``; ``stabilizer.stop`` != 0 stops the motors."""
        if not 0 <= index < len(self._param_specs):
            raise UnknownVariableError(index)
        spec = self._param_specs[index]
        if spec.readonly:
            raise ReadOnlyParamError(f"{spec.group}.{spec.name} is read-only")
        decoded = spec.type.unpack(value)
        if isinstance(decoded, float) and not math.isfinite(decoded):
            raise BadValueError(f"{spec.group}.{spec.name} must be finite")
        self._param_values[index] = decoded
        if spec.name == "stop" and decoded:
            self._motors_off()

    def log_toc(self) -> list[LogSpec]:
        """The log registry: stateEstimate, pm, supervisor, locSrvZ and kalman variables."""
        return [spec for spec, _ in self._logs]

    def read_log(self, index: int) -> bytes:
        """Log variable ``index`` as little-endian bytes."""
        if not 0 <= index < len(self._logs):
            raise UnknownVariableError(index)
        spec, getter = self._logs[index]
        return spec.type.pack(getter())

    # --- localization --------------------------------------------------------
    def inject_pose(self, x: float, y: float, z: float,
                    qx: float, qy: float, qz: float, qw: float) -> None:
        """Overwrite position (m) and yaw (from the quaternion) with the measurement."""
        yaw = math.degrees(math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)))
        self.pos = [x, y, z]
        self.yaw = yaw
        self._note_pose(x, y, z, yaw)

    def inject_position(self, x: float, y: float, z: float) -> None:
        """Overwrite position (m) with the measurement."""
        self.pos = [x, y, z]
        self._note_pose(x, y, z, None)

    def _note_pose(self, x: float, y: float, z: float, yaw: float | None) -> None:
        self.pose_count += 1
        self.last_pose = (x, y, z, yaw)
        self.pose_tick_ms = self.time_ms()

    def tell_peer_position(self, peer_id: int, x: float, y: float, z: float) -> None:
        """Record a peer's position (m) in the peer table."""
        self.peer_table[peer_id] = (x, y, z)

    # --- streamed setpoints -------------------------------------------------
    def _stream(self, kind: str, values: tuple[float, ...]) -> None:
        if self.locked:
            return
        self.streaming = (kind, values)
        self.setpoint_time = self.t
        self.segment = None
        self.planner_stopped = True
        if kind != "stop" and self.armed:
            self.motors_on = True

    def set_hover_setpoint(self, vx: float, vy: float, yawrate: float, z: float) -> None:
        """Body-frame vx, vy (m/s), yaw rate (deg/s, CCW +), height z (m)."""
        self._stream("hover", (vx, vy, yawrate, z))

    def set_velocity_world_setpoint(self, vx: float, vy: float, vz: float,
                                    yawrate: float) -> None:
        """World-frame velocity (m/s) and yaw rate (deg/s, CCW +)."""
        self._stream("velocity", (vx, vy, vz, yawrate))

    def set_position_setpoint(self, x: float, y: float, z: float, yaw: float) -> None:
        """Absolute position (m) and yaw (deg)."""
        self._stream("position", (x, y, z, yaw))

    def set_attitude_setpoint(self, roll: float, pitch: float, yawrate: float,
                              thrust: int) -> None:
        """RPYT: thrust 0 stops the motors (cflib sends it on close); else holds position."""
        if thrust == 0:
            self._stream("stop", ())
            return
        self._stream("position", (*self.pos, self.yaw))

    def set_stop_setpoint(self) -> None:
        """Motors off."""
        self._stream("stop", ())

    def notify_setpoint_stop(self, remain_valid_ms: int) -> None:
        """Hand back to the high-level commander (a stopped planner: motors off)."""
        self.streaming = None
        if self.segment is None and self.planner_stopped:
            self._motors_off()

    # --- high-level commander -------------------------------------------------
    def _in_group(self, group_mask: int) -> bool:
        return group_mask == 0 or bool(group_mask & int(self.param("hlCommander.groupmask")))

    def hl_set_group_mask(self, group_mask: int) -> int:
        """Set ``hlCommander.groupmask``."""
        self._param_values[self._param_index["hlCommander.groupmask"]] = group_mask
        return 0

    def _plan(self, end: tuple[float, float, float, float], duration: float,
              linear: bool = False, lands: bool = False) -> None:
        if self.locked or not self.armed:
            return
        x, y, z = self.pos
        self.segment = _Segment(start=(x, y, z, self.yaw), end=end, t0=self.t,
                                duration=max(duration, 0.0), linear=linear, lands=lands)
        self.planner_stopped = False
        self.motors_on = True

    def hl_takeoff(self, height: float, duration: float, yaw: float | None,
                   group_mask: int) -> int:
        """Vertical take-off to ``height`` (m) in ``duration`` (s); yaw rad or None."""
        if self._in_group(group_mask):
            target_yaw = self.yaw if yaw is None else math.degrees(yaw)
            self._plan((self.pos[0], self.pos[1], height, target_yaw), duration)
        return 0

    def hl_land(self, height: float, duration: float, yaw: float | None,
                group_mask: int) -> int:
        """Vertical landing to ``height`` (m) in ``duration`` (s)."""
        if self._in_group(group_mask):
            target_yaw = self.yaw if yaw is None else math.degrees(yaw)
            self._plan((self.pos[0], self.pos[1], height, target_yaw), duration,
                       lands=height <= LANDED_HEIGHT)
        return 0

    def hl_go_to(self, x: float, y: float, z: float, yaw: float, duration: float,
                 relative: bool, linear: bool, group_mask: int) -> int:
        """Go to (x, y, z) m, yaw rad, in ``duration`` s; relative to the current pose."""
        if self._in_group(group_mask):
            end = (x, y, z, math.degrees(yaw))
            if relative:
                end = (self.pos[0] + x, self.pos[1] + y, self.pos[2] + z, self.yaw + end[3])
            self._plan(end, duration, linear=linear)
        return 0

    def hl_stop(self, group_mask: int) -> int:
        """Stop the planner: motors off."""
        if self._in_group(group_mask):
            self.segment = None
            self.planner_stopped = True
            self._motors_off()
        return 0

    # --- supervisor -----------------------------------------------------------
    def request_arming(self, do_arm: bool) -> bool:
        """Arm or disarm; refused while locked."""
        if self.locked:
            return False
        self.armed = do_arm
        if not do_arm:
            self._motors_off()
        return True

    def request_crash_recovery(self) -> bool:
        """Nothing to recover from: a point mass does not tumble."""
        return not self.locked

    def emergency_stop(self) -> None:
        """Motors off and supervisor locked until a new backend (reboot)."""
        if not self.locked:
            self._console += "SUP: emergency stop, locked\n"
        self.locked = True
        self.streaming = None
        self.segment = None
        self._motors_off()

    def supervisor_bitfield(self) -> int:
        """``supervisor.info`` bits: armed, auto-armed, can fly, flying, locked, HL state."""
        bits = 0
        if not self.locked:
            bits |= 1 << BIT_CAN_BE_ARMED
        if self.armed and not self.locked:
            bits |= (1 << BIT_IS_ARMED) | (1 << BIT_CAN_FLY)
        if self.auto_arm:
            bits |= 1 << BIT_AUTO_ARMED
        if self.motors_on:
            bits |= 1 << BIT_IS_FLYING
        if self.locked:
            bits |= 1 << BIT_IS_LOCKED
        if self.segment is not None and self.streaming is None:
            bits |= 1 << BIT_HL_ACTIVE
            if self.segment.finished(self.t):
                bits |= 1 << BIT_HL_FINISHED
        elif self.planner_stopped:
            bits |= 1 << BIT_HL_DISABLED
        return bits

    def _motors_off(self) -> None:
        self.motors_on = False

    # --- app channel and console ----------------------------------------------
    def app_channel_receive(self, data: bytes) -> None:
        """Keep the packet and echo it back (the test app is an echo)."""
        self.app_inbox.append(bytes(data))
        self._app_outbox.append(bytes(data))

    def app_channel_take_outgoing(self) -> list[bytes]:
        """App-channel packets to send."""
        out, self._app_outbox = self._app_outbox, []
        return out

    def console_take_text(self) -> str:
        """Console text to send."""
        out, self._console = self._console, ""
        return out

    def print(self, text: str) -> None:
        """Print to the console (as ``DEBUG_PRINT``)."""
        self._console += text

    # --- time -----------------------------------------------------------------
    def time_ms(self) -> int:
        """Simulated ms since boot."""
        return int(round(self.t * 1000.0))

    def _battery_voltage(self) -> float:
        return max(3.0, 4.1 - 0.1 * self.t / 60.0)

    def advance(self, dt: float) -> None:
        """Advance the point mass by ``dt`` (s)."""
        self.t += dt
        reset_index = self._param_index["kalman.resetEstimation"]
        if self._param_values[reset_index]:
            self.vel = [0.0, 0.0, 0.0]
            self._param_values[reset_index] = 0
        if self.streaming is not None:
            self._watchdog()
        if not self.motors_on:
            self._fall(dt)
            return
        target, feed_forward, yaw_rate = self._setpoint()
        velocity = list(feed_forward)
        for axis, goal in enumerate(target):
            if goal is not None:
                velocity[axis] += (goal - self.pos[axis]) / TRACKING_TAU_S
        speed = math.sqrt(sum(v * v for v in velocity))
        if speed > MAX_SPEED:
            velocity = [v * MAX_SPEED / speed for v in velocity]
        self.vel = velocity
        self.pos = [p + v * dt for p, v in zip(self.pos, velocity, strict=True)]
        if self.pos[2] < 0.0:
            self.pos[2] = 0.0
            self.vel[2] = 0.0
        self.yaw = _wrap_deg(self.yaw + yaw_rate * dt)
        if self.segment is not None and self.segment.lands and self.segment.finished(self.t):
            self.segment = None
            self.planner_stopped = True
            self._motors_off()

    def _watchdog(self) -> None:
        age_ms = (self.t - self.setpoint_time) * 1000.0
        if age_ms > SETPOINT_STOP_MS and self.motors_on:
            self._console += "SUP: setpoint timeout, locked\n"
            self.locked = True
            self.streaming = None
            self._motors_off()

    def _setpoint(self) -> tuple[Sequence[float | None], Sequence[float], float]:
        """Position target (None = free axis), feed-forward velocity, yaw rate (deg/s)."""
        if self.streaming is None:
            if self.segment is None:
                return [*self.pos], [0.0, 0.0, 0.0], 0.0
            pos, rate = self.segment.sample(self.t)
            yaw_error = _wrap_deg(pos[3] - self.yaw)
            return pos[:3], rate[:3], rate[3] + yaw_error / TRACKING_TAU_S
        kind, values = self.streaming
        stale = (self.t - self.setpoint_time) * 1000.0 > SETPOINT_LEVEL_OUT_MS
        if kind == "hover":
            vx, vy, yaw_rate, z = values
            if stale:
                return [None, None, z], [0.0, 0.0, 0.0], 0.0
            c, s = math.cos(math.radians(self.yaw)), math.sin(math.radians(self.yaw))
            return [None, None, z], [c * vx - s * vy, s * vx + c * vy, 0.0], yaw_rate
        if kind == "velocity":
            vx, vy, vz, yaw_rate = values
            if stale:
                return [None, None, self.pos[2]], [0.0, 0.0, 0.0], 0.0
            return [None, None, None], [vx, vy, vz], yaw_rate
        if kind == "position":
            x, y, z, yaw = values
            return [x, y, z], [0.0, 0.0, 0.0], _wrap_deg(yaw - self.yaw) / TRACKING_TAU_S
        # stop setpoint: motors stay off (set when it arrived)
        self._motors_off()
        return [*self.pos], [0.0, 0.0, 0.0], 0.0

    def _fall(self, dt: float) -> None:
        if self.pos[2] > 0.0:
            self.vel = [0.0, 0.0, self.vel[2] - GRAVITY * dt]
            self.pos[2] = max(0.0, self.pos[2] + self.vel[2] * dt)
        if self.pos[2] <= 0.0:
            self.vel = [0.0, 0.0, 0.0]


def _wrap_deg(angle: float) -> float:
    return (angle + 180.0) % 360.0 - 180.0

