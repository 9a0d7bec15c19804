"""Ground-station codec of the phasebal wire protocol (protocol/phasebal.xml).

Frames are MAVLink v1, one per radio packet, built and parsed with the message
classes that mavgen generated into :mod:`phasebal.protocol.generated.phasebal`.
The field rules below mirror ``protocol/c/pb_wire.c`` one for one, with the
same reason codes; ``protocol/vectors/`` holds both sides to the same answers.

Units on the wire: m, rad, rad/s, s, Hz as float32; the safety limits as
integers in mm, ms and mV (see protocol/README.md).
"""

from __future__ import annotations

import enum
import math
import struct
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from .generated import phasebal as gen

if TYPE_CHECKING:  # a configuration carries the core's law record; the codec only reads it
    from phasebal.core import LawConfig

PROTOCOL_VERSION: int = gen.PB_PROTOCOL_VERSION
STX = gen.PROTOCOL_MARKER_V1
HEADER_LEN = gen.HEADER_LEN_V1
OVERHEAD = HEADER_LEN + 2
APPCHANNEL_MTU = 30
P2P_MTU = 57
GROUND_SYSTEM_ID = 255
COMPONENT_ID = 1
MAX_AGENTS = 64
MAX_HARMONICS = MAX_AGENTS // 2
HARMONICS_SPLAY = -1


def _f32(x: float) -> float:
    return struct.unpack("<f", struct.pack("<f", x))[0]


#: 2 pi rounded up to float32: the largest curve phase a sender may report (rad).
TWO_PI_F32: float = _f32(2 * math.pi)
def _cfg_range(name: str, unit: str, scale: float) -> tuple[float, float]:
    """The float32 bounds of phasebal.xml's PB_CFG_RANGE_<name>_MIN/MAX_<unit>, in SI units."""
    lo, hi = (getattr(gen, f"PB_CFG_RANGE_{name}_{end}_{unit}") for end in ("MIN", "MAX"))
    return _f32(lo / scale), _f32(hi / scale)


#: PB_CFG_TIMING ranges as float32, as pb_wire.h takes them from PB_CFG_RANGE: take-off and
#: landing durations (s), go-to-start speed (m/s), longest time in RUN (s).
HL_DURATION_RANGE_S: tuple[float, float] = _cfg_range("HL_DURATION", "MS", 1000.0)
GOTO_SPEED_RANGE: tuple[float, float] = _cfg_range("GOTO_SPEED", "MM_S", 1000.0)
RUN_LIMIT_RANGE_S: tuple[float, float] = _cfg_range("RUN_LIMIT", "S", 1.0)
#: PB_CFG_POSITIONING ranges, from PB_CFG_POSITIONING_RANGE as pb_wire.h takes them: std. dev.
#: bound (mm), health timeout (ms), base stations a mission may require.
POSITION_STD_MAX_MM: int = gen.PB_CFG_POSITIONING_RANGE_STD_MAX_MM
HEALTH_TIMEOUT_MAX_MS: int = gen.PB_CFG_POSITIONING_RANGE_HEALTH_TIMEOUT_MAX_MS
MAX_BASE_STATIONS: int = gen.PB_CFG_POSITIONING_RANGE_BASE_STATIONS_MAX
#: PB_STATUS position byte: verdict in bits 0-1 (at most 2), why bits from bit 2.
POSITION_VERDICT_MASK = 0x03
POSITION_VERDICT_MAX = 2
POSITION_WHY_SHIFT = 2


def _entries(enum_name: str, prefix: str) -> dict[str, int]:
    """The definition's entries of ``enum_name``, named without ``prefix``."""
    return {
        e.name[len(prefix) :]: value
        for value, e in gen.enums[enum_name].items()
        if not e.name.endswith("_ENUM_END")
    }


# The enums are built from the generated definition at import, so a type checker sees them
# as values: annotations say int (every member is one).
def _int_enum(name: str, enum_name: str, prefix: str) -> Any:
    return enum.IntEnum(name, _entries(enum_name, prefix))


def _int_flag(name: str, enum_name: str, prefix: str) -> Any:
    return enum.IntFlag(name, _entries(enum_name, prefix))


Reason = _int_enum("Reason", "PB_WIRE_REASON", "PB_WIRE_REASON_")
Result = _int_enum("Result", "PB_RESULT", "PB_RESULT_")
State = _int_enum("State", "PB_STATE", "PB_STATE_")
Command = _int_enum("Command", "PB_CMD", "PB_CMD_")
Role = _int_enum("Role", "PB_ROLE", "PB_ROLE_")
CurveKind = _int_enum("CurveKind", "PB_CURVE_KIND", "PB_CURVE_KIND_")
HeadingMode = _int_enum("HeadingMode", "PB_HEADING_MODE", "PB_HEADING_MODE_")
AgentFlag = _int_flag("AgentFlag", "PB_AGENT_FLAG", "PB_AGENT_FLAG_")
Positioning = _int_enum("Positioning", "PB_POSITIONING", "PB_POSITIONING_")
GroundLink = _int_enum("GroundLink", "PB_GROUND_LINK", "PB_GROUND_LINK_")
AGENT_FLAG_MASK = int(sum(AgentFlag))


def state_name(code: int) -> str:
    """The PB_STATE name of ``code`` (IDLE, RUN, ...): the app's own names, wherever shown.

    ``UNKNOWN(code)`` for a value the definition does not hold.
    """
    try:
        return str(State(int(code)).name)
    except ValueError:
        return f"UNKNOWN({code})"


#: Message classes by message name, e.g. ``MESSAGES["PB_BEACON"]``.
MESSAGES: dict[str, type[gen.MAVLink_message]] = {
    cls.msgname: cls for cls in gen.mavlink_map.values()}
_BY_ID: dict[int, type[gen.MAVLink_message]] = dict(gen.mavlink_map)

#: Configuration parts in the order their payloads enter the configuration CRC.
CONFIG_PARTS = (
    "PB_CFG_CURVE",
    "PB_CFG_LAW",
    "PB_CFG_FLIGHT",
    "PB_CFG_SAFETY",
    "PB_CFG_START",
    "PB_CFG_TIMING",
    "PB_CFG_POSITIONING",
)


class WireError(ValueError):
    """A packet (or a message about to be sent) that the protocol refuses."""

    def __init__(self, reason: int, field_name: str = "", detail: str = ""):
        self.reason = Reason(reason)
        self.field = field_name
        where = f" in field {field_name!r}" if field_name else ""
        super().__init__(f"{self.reason.name}{where}" + (f": {detail}" if detail else ""))


class VersionMismatchError(WireError):
    """Drone and ground station speak different protocol versions.

    ``packet`` is the refused frame, decoded (its fields are still valid: a
    PB_HELLO of any version parses), or ``None`` when the check was on a
    packet already decoded or on a message about to be sent.
    """

    def __init__(
        self,
        ours: int,
        theirs: int,
        field_name: str = "protocol_version",
        packet: Packet | None = None,
    ):
        self.ours = ours
        self.theirs = theirs
        self.packet = packet
        super().__init__(
            Reason.VERSION,
            field_name,
            f"this ground station speaks protocol version {ours}, the peer speaks {theirs}; "
            "flash the firmware and install the ground station from the same release",
        )


@dataclass(frozen=True)
class Packet:
    """One decoded frame: header fields and the message's fields (wire units)."""

    name: str
    msg_id: int
    seq: int
    system_id: int
    component_id: int
    fields: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, key: str) -> Any:
        return self.fields[key]


def frame_size(name: str) -> int:
    """Bytes of a framed message (payload + 8)."""
    cls = MESSAGES[name]
    return struct.calcsize(cls.native_format.decode()) + OVERHEAD


def _crc16(frame: bytes, crc_extra: int) -> int:
    crc = gen.x25crc(frame[1:])
    crc.accumulate(bytes([crc_extra]))
    return crc.crc


def _check_fields(name: str, f: Mapping[str, Any], system_id: int) -> tuple[int, str]:
    """The field rules of ``protocol/c/pb_wire.c`` (first offending field wins).

    ``system_id`` is the frame header's: a beacon's sender must be it minus 1.
    """
    states = State._value2member_map_  # PB_STATE has a gap (8): a range is not enough

    def finite(*names: str) -> str | None:
        for n in names:
            if not math.isfinite(f[n]):
                return n
        return None

    def first(*rules: tuple[bool, str]) -> tuple[int, str]:
        for ok, n in rules:
            if not ok:
                return Reason.RANGE, n
        return Reason.OK, ""

    def phase_ok(x: float) -> bool:
        return 0.0 <= x <= TWO_PI_F32

    if name == "PB_HELLO":
        if f["protocol_version"] != PROTOCOL_VERSION:
            return Reason.VERSION, "protocol_version"
        return first(
            (f["role"] in (Role.GROUND, Role.DRONE), "role"), (f["result"] < len(Result), "result")
        )
    if name == "PB_BEACON":
        if (bad := finite("curve_phase")) is not None:
            return Reason.NOT_FINITE, bad
        return first(
            (phase_ok(f["curve_phase"]), "curve_phase"),
            (f["mission_id"] != 0, "mission_id"),
            (f["sender"] < MAX_AGENTS and f["sender"] + 1 == system_id, "sender"),
            (f["state"] in states, "state"),
            (f["flags"] & ~AGENT_FLAG_MASK == 0, "flags"),
        )
    if name == "PB_COMMAND":
        if f["protocol_version"] != PROTOCOL_VERSION:
            return Reason.VERSION, "protocol_version"
        return first((f["command"] in Command.__members__.values(), "command"))
    if name == "PB_COMMAND_ACK":
        return first(
            (f["command"] in Command.__members__.values(), "command"),
            (f["result"] < len(Result), "result"),
            (f["state"] in states, "state"),
        )
    if name == "PB_STATUS":
        if (bad := finite("curve_phase", "u", "e_norm")) is not None:
            return Reason.NOT_FINITE, bad
        return first(
            (phase_ok(f["curve_phase"]), "curve_phase"),
            (f["e_norm"] >= 0.0, "e_norm"),
            (f["state"] in states, "state"),
            (f["fresh_peers"] <= MAX_AGENTS, "fresh_peers"),
            (f["beacon_loss"] <= 100, "beacon_loss"),
            (f["flags"] & ~AGENT_FLAG_MASK == 0, "flags"),
            (f["position"] & POSITION_VERDICT_MASK <= POSITION_VERDICT_MAX, "position"),
        )
    if name == "PB_CFG_POSITIONING":
        return first(
            (f["std_max_mm"] <= POSITION_STD_MAX_MM, "std_max_mm"),
            (1 <= f["health_timeout_ms"] <= HEALTH_TIMEOUT_MAX_MS, "health_timeout_ms"),
            (f["mission_id"] != 0, "mission_id"),
            (f["system"] < len(Positioning), "system"),
            (f["ground_link"] < len(GroundLink), "ground_link"),
            (f["min_base_stations"] <= MAX_BASE_STATIONS, "min_base_stations"),
        )
    floats = {
        "PB_CFG_CURVE": ("a", "b", "center_x", "center_y", "rotation"),
        "PB_CFG_LAW": ("kc", "k", "delta", "speed", "u_max"),
        "PB_CFG_FLIGHT": ("height", "rate_hz", "peer_timeout_s"),
        "PB_CFG_START": ("start_x", "start_y", "start_heading"),
        "PB_CFG_TIMING": ("takeoff_s", "land_s", "goto_speed", "run_limit_s"),
    }
    if name in floats:
        if (bad := finite(*floats[name])) is not None:
            return Reason.NOT_FINITE, bad
        if name == "PB_CFG_TIMING":
            (dlo, dhi), (vlo, vhi) = HL_DURATION_RANGE_S, GOTO_SPEED_RANGE
            rlo, rhi = RUN_LIMIT_RANGE_S
            return first(
                (dlo <= f["takeoff_s"] <= dhi, "takeoff_s"),
                (dlo <= f["land_s"] <= dhi, "land_s"),
                (vlo <= f["goto_speed"] <= vhi, "goto_speed"),
                (rlo <= f["run_limit_s"] <= rhi, "run_limit_s"),
                (f["mission_id"] != 0, "mission_id"),
            )
        if name != "PB_CFG_FLIGHT":
            return first((f["mission_id"] != 0, "mission_id"))
        return first(
            (f["mission_id"] != 0, "mission_id"),
            (f["curve_kind"] < len(CurveKind), "curve_kind"),
            (f["direction"] in (1, -1), "direction"),
            (1 <= f["n_agents"] <= MAX_AGENTS, "n_agents"),
            (f["agent_index"] < f["n_agents"], "agent_index"),
            (HARMONICS_SPLAY <= f["harmonics"] <= MAX_HARMONICS, "harmonics"),
            (f["heading_mode"] < len(HeadingMode), "heading_mode"),
            (f["sampled_correction"] <= 1, "sampled_correction"),
        )
    if name == "PB_CFG_SAFETY":
        return first(
            (f["arena_min_x"] < f["arena_max_x"], "arena_max_x"),
            (f["arena_min_y"] < f["arena_max_y"], "arena_max_y"),
            (f["arena_min_z"] < f["arena_max_z"], "arena_max_z"),
            (f["mission_id"] != 0, "mission_id"),
            (f["mocap_timeout_ms"] > 0, "mocap_timeout_ms"),
            (f["heartbeat_timeout_ms"] > 0, "heartbeat_timeout_ms"),
        )
    if name == "PB_CFG_COMMIT":
        return first((f["mission_id"] != 0, "mission_id"))
    if name == "PB_CONFIG_ACK":
        return first((f["result"] < len(Result), "result"))
    return Reason.UNKNOWN_MESSAGE, ""


def _parse(data: bytes) -> tuple[int, str, Packet | None]:
    """(reason, field, packet); the packet is present for VERSION, RANGE, NOT_FINITE and OK."""
    data = bytes(data)
    if len(data) < OVERHEAD:
        return Reason.LENGTH, "", None
    if data[0] != STX:
        return Reason.FRAMING, "", None
    if data[1] + OVERHEAD != len(data):
        return Reason.LENGTH, "", None
    cls = _BY_ID.get(data[5])
    if cls is None:
        return Reason.UNKNOWN_MESSAGE, "", None
    if data[1] != cls.unpacker.size:
        return Reason.LENGTH, "", None
    if _crc16(data[:-2], cls.crc_extra) != int.from_bytes(data[-2:], "little"):
        return Reason.CRC, "", None
    values = cls.unpacker.unpack(data[HEADER_LEN:-2])
    fields = dict(zip(cls.ordered_fieldnames, values, strict=True))
    packet = Packet(cls.msgname, cls.id, data[2], data[3], data[4], fields)
    reason, bad = _check_fields(cls.msgname, fields, data[3])
    return reason, bad, packet


def check(data: bytes) -> tuple[int, str]:
    """:data:`Reason` code (and offending field) a decoder gives ``data``; never raises."""
    reason, bad, _ = _parse(data)
    return Reason(reason), bad


def decode(data: bytes) -> Packet:
    """Decode one frame; raises :class:`WireError` (or :class:`VersionMismatchError`)."""
    reason, bad, packet = _parse(data)
    if reason == Reason.VERSION and packet is not None:
        raise VersionMismatchError(PROTOCOL_VERSION, packet[bad], bad, packet)
    if reason != Reason.OK:
        raise WireError(reason, bad)
    assert packet is not None
    return packet


def encode(
    name: str,
    fields: Mapping[str, Any],
    *,
    seq: int = 0,
    system_id: int = GROUND_SYSTEM_ID,
    component_id: int = COMPONENT_ID,
) -> bytes:
    """Frame message ``name`` after the same field checks as the decoder."""
    cls = MESSAGES.get(name)
    if cls is None:
        raise WireError(Reason.UNKNOWN_MESSAGE, "", name)
    missing = set(cls.ordered_fieldnames) - set(fields)
    extra = set(fields) - set(cls.ordered_fieldnames)
    if missing or extra:
        raise WireError(
            Reason.RANGE, ", ".join(sorted(missing | extra)), "missing or unknown fields"
        )
    try:
        payload = cls.unpacker.pack(*(fields[n] for n in cls.ordered_fieldnames))
    except (struct.error, OverflowError) as err:
        raise WireError(Reason.RANGE, "", str(err)) from err
    # Check what will cross the air (floats rounded to float32), as the drone will.
    sent = dict(zip(cls.ordered_fieldnames, cls.unpacker.unpack(payload), strict=True))
    reason, bad = _check_fields(name, sent, system_id)
    if reason == Reason.VERSION:
        raise VersionMismatchError(PROTOCOL_VERSION, sent[bad], bad)
    if reason != Reason.OK:
        raise WireError(reason, bad)
    header = bytes([STX, len(payload), seq & 0xFF, system_id, component_id, cls.id])
    frame = header + payload
    return frame + _crc16(frame, cls.crc_extra).to_bytes(2, "little")


class Sender:
    """One outgoing stream: stamps system id, component id and a wrapping sequence number."""

    def __init__(self, system_id: int = GROUND_SYSTEM_ID, component_id: int = COMPONENT_ID):
        self.system_id = system_id
        self.component_id = component_id
        self.seq = 0

    def encode(self, name: str, **fields: Any) -> bytes:
        """Frame one message; the sequence number advances only on success."""
        frame = encode(
            name, fields, seq=self.seq, system_id=self.system_id, component_id=self.component_id
        )
        self.seq = (self.seq + 1) & 0xFF
        return frame

    def hello(self) -> bytes:
        """The ground's PB_HELLO."""
        return self.encode(
            "PB_HELLO",
            protocol_version=PROTOCOL_VERSION,
            peer_version=0,
            role=Role.GROUND,
            result=Result.OK,
        )

    def command(self, mission_id: int, command: int) -> bytes:
        """A PB_COMMAND (a :data:`Command`) for ``mission_id``."""
        return self.encode(
            "PB_COMMAND",
            mission_id=mission_id,
            command=int(command),
            protocol_version=PROTOCOL_VERSION,
        )


def check_hello_reply(packet: Packet) -> None:
    """Raise :class:`VersionMismatchError` naming both versions unless the drone agreed."""
    if packet.name != "PB_HELLO":
        raise WireError(Reason.UNKNOWN_MESSAGE, "", f"expected PB_HELLO, got {packet.name}")
    if packet["protocol_version"] != PROTOCOL_VERSION or packet["result"] != Result.OK:
        raise VersionMismatchError(PROTOCOL_VERSION, packet["protocol_version"])


# ---- mission configuration -------------------------------------------------


#: The app's go-to-start lasts distance / goto_speed, and at least this long (s)
#: (mission_fsm.c GOTO_MIN_DURATION_S).
GOTO_MIN_DURATION_S = 1.0
#: A landing not finished this long after land_s is declared complete: the app is
#: IDLE by then at the latest (s) (mission_fsm.c LANDING_GRACE_S).
LANDING_GRACE_S = 3.0


@dataclass(frozen=True)
class FlightLimits:
    """The flight and safety limits of a mission, as every drone gets them; no defaults.

    One record for the wire codec (:class:`MissionConfig`), the app-in-the-loop
    world (``swarm.AppSettings``) and the ground station (``flight.FlightPlan``):
    the mission schema holds the defaults, ``phasebal.drone_config.flight_limits``
    maps a mission to this record. Units (the wire rounds to mm, ms and mV):

    - ``height`` (m): flight height of take-off, go-to-start and the maneuver;
    - ``heading_mode``: a :data:`HeadingMode` name, any case ("yaw", "virtual");
    - ``arena_min`` / ``arena_max`` (m, world frame): the box every drone stays in;
      ``None`` when the mission gives none (a flight refuses, a simulation derives one);
    - ``mocap_timeout_s``, ``heartbeat_timeout_s`` (s);
    - ``tube_margin_m`` (m, a length, not a fraction of delta): in RUN a drone
      lands when its tube error reaches delta + tube_margin_m;
    - ``battery_min_v`` (V);
    - ``takeoff_s``, ``land_s`` (s, :data:`HL_DURATION_RANGE_S`): the high-level
      take-off and landing durations; ``goto_speed`` (m/s, :data:`GOTO_SPEED_RANGE`)
      the go-to-start speed; ``run_limit_s`` (s, :data:`RUN_LIMIT_RANGE_S`) the
      longest time in RUN, after which the drone lands by itself (PB_CFG_TIMING);
    - ``positioning`` ("mocap", "lighthouse", "loco"), ``ground_link``
      ("required", "optional"), and for the onboard systems ``std_max_m`` (m),
      ``health_timeout_s`` (s) and, for Lighthouse, ``min_base_stations``: ``None``
      where the system has no use for them (PB_CFG_POSITIONING).
    """

    height: float
    heading_mode: str
    arena_min: tuple[float, float, float] | None
    arena_max: tuple[float, float, float] | None
    mocap_timeout_s: float
    heartbeat_timeout_s: float
    tube_margin_m: float
    battery_min_v: float
    takeoff_s: float
    land_s: float
    goto_speed: float
    run_limit_s: float
    positioning: str
    ground_link: str
    std_max_m: float | None
    health_timeout_s: float | None
    min_base_stations: int | None

    @property
    def onboard_positioning(self) -> bool:
        """True for Lighthouse and Loco: the drones position themselves, no poses stream."""
        return self.positioning != "mocap"

    def goto_duration_s(self, distance_m: float) -> float:
        """How long the app's go-to-start over ``distance_m`` (m) lasts (s)."""
        return max(GOTO_MIN_DURATION_S, distance_m / self.goto_speed)

    @property
    def landing_bound_s(self) -> float:
        """The longest an app landing lasts (s): land_s plus the app's grace."""
        return self.land_s + LANDING_GRACE_S


@dataclass(frozen=True)
class MissionConfig:
    """What one drone needs for a mission: the law, its place in the swarm and the limits.

    ``law.u_max`` is the turn-rate limit in effect (rad/s), never ``None``: the
    mapping from a mission resolves the default (:func:`phasebal.core.with_effective_u_max`),
    so the codec encodes what it is given and needs no law library. ``start`` is
    x (m), y (m), heading (rad); ``limits`` must hold the arena box.
    """

    mission_id: int
    law: LawConfig
    agent_index: int
    start: tuple[float, float, float]
    limits: FlightLimits


def config_parts(cfg: MissionConfig) -> list[tuple[str, dict[str, Any]]]:
    """The seven configuration messages of ``cfg`` (name, fields), in part order."""
    law, curve, lim = cfg.law, cfg.law.curve, cfg.limits
    if lim.heading_mode.upper() not in HeadingMode.__members__:
        raise WireError(Reason.RANGE, "heading_mode", f"{lim.heading_mode!r} is not one of "
                        f"{', '.join(m.lower() for m in HeadingMode.__members__)}")
    if lim.arena_min is None or lim.arena_max is None:
        raise WireError(Reason.RANGE, "arena_min", "a drone's configuration needs the arena box")
    onboard = lim.onboard_positioning
    lighthouse = lim.positioning == "lighthouse"
    needed = (("std_max_m", onboard), ("health_timeout_s", onboard),
              ("min_base_stations", lighthouse))
    for name, needs in needed:
        if needs and getattr(lim, name) is None:
            raise WireError(Reason.RANGE, name, f"positioning {lim.positioning!r} needs {name}")
    if law.u_max is None:
        raise WireError(Reason.NOT_FINITE, "u_max", "the configuration must carry the turn-rate "
                        "limit in effect: resolve the default with core.with_effective_u_max")
    mm = lambda x: int(round(x * 1000.0))  # noqa: E731
    mid = cfg.mission_id
    return [
        (
            "PB_CFG_CURVE",
            dict(
                a=curve.a,
                b=curve.b,
                center_x=curve.center[0],
                center_y=curve.center[1],
                rotation=curve.rotation,
                mission_id=mid,
            ),
        ),
        (
            "PB_CFG_LAW",
            dict(kc=law.kc, k=law.k, delta=law.delta, speed=law.speed, u_max=law.u_max,
                 mission_id=mid),
        ),
        (
            "PB_CFG_FLIGHT",
            dict(
                height=lim.height,
                rate_hz=law.rate_hz,
                peer_timeout_s=law.peer_timeout_s,
                mission_id=mid,
                curve_kind=int(CurveKind[curve.kind.upper()]),
                direction=1 if curve.direction == "ccw" else -1,
                n_agents=law.n_agents,
                agent_index=cfg.agent_index,
                harmonics=HARMONICS_SPLAY if law.harmonics == "splay" else int(law.harmonics),
                heading_mode=int(HeadingMode[lim.heading_mode.upper()]),
                sampled_correction=1 if law.sampled_correction else 0,
            ),
        ),
        (
            "PB_CFG_SAFETY",
            dict(
                arena_min_x=mm(lim.arena_min[0]),
                arena_min_y=mm(lim.arena_min[1]),
                arena_min_z=mm(lim.arena_min[2]),
                arena_max_x=mm(lim.arena_max[0]),
                arena_max_y=mm(lim.arena_max[1]),
                arena_max_z=mm(lim.arena_max[2]),
                mission_id=mid,
                mocap_timeout_ms=mm(lim.mocap_timeout_s),
                heartbeat_timeout_ms=mm(lim.heartbeat_timeout_s),
                tube_margin_mm=mm(lim.tube_margin_m),
                battery_min_mv=mm(lim.battery_min_v),
            ),
        ),
        (
            "PB_CFG_START",
            dict(
                start_x=cfg.start[0],
                start_y=cfg.start[1],
                start_heading=cfg.start[2],
                mission_id=mid,
            ),
        ),
        (
            "PB_CFG_TIMING",
            dict(
                takeoff_s=lim.takeoff_s,
                land_s=lim.land_s,
                goto_speed=lim.goto_speed,
                run_limit_s=lim.run_limit_s,
                mission_id=mid,
            ),
        ),
        (
            "PB_CFG_POSITIONING",
            dict(
                # A system without a std. dev. bound or base stations is sent 0; MoCap's
                # health timeout is its pose-age timeout (the app uses that one).
                std_max_mm=mm(lim.std_max_m) if onboard and lim.std_max_m is not None else 0,
                health_timeout_ms=mm(lim.health_timeout_s if lim.health_timeout_s is not None
                                     else lim.mocap_timeout_s),
                mission_id=mid,
                system=int(Positioning[lim.positioning.upper()]),
                ground_link=int(GroundLink[lim.ground_link.upper()]),
                min_base_stations=(lim.min_base_stations or 0) if lighthouse else 0,
            ),
        ),
    ]


def config_crc(parts: Sequence[tuple[str, Mapping[str, Any]]]) -> int:
    """CRC-32 (zlib) of the part payloads in part order: what PB_CFG_COMMIT carries."""
    if [name for name, _ in parts] != list(CONFIG_PARTS):
        raise WireError(Reason.UNKNOWN_MESSAGE, "", f"parts must be {CONFIG_PARTS}")
    crc = 0
    for name, f in parts:
        cls = MESSAGES[name]
        crc = zlib.crc32(cls.unpacker.pack(*(f[n] for n in cls.ordered_fieldnames)), crc)
    return crc


def config_packets(cfg: MissionConfig, sender: Sender) -> list[bytes]:
    """The frames that upload ``cfg``: seven parts, then the commit with their CRC-32."""
    parts = config_parts(cfg)
    frames = [sender.encode(name, **f) for name, f in parts]
    frames.append(
        sender.encode("PB_CFG_COMMIT", config_crc=config_crc(parts), mission_id=cfg.mission_id)
    )
    return frames
