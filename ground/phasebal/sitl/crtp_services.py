"""The CRTP services of one virtual Crazyflie, as the firmware answers them.

:class:`CrtpServices` turns datagrams from cflib into calls on a
:class:`~phasebal.sitl.backend.DroneBackend` and into reply datagrams; it owns
no socket and no clock, so it is tested without either. The transport
(:mod:`phasebal.sitl.server`) calls :meth:`CrtpServices.handle_datagram`
for each datagram and :meth:`CrtpServices.poll` after each simulation
step, and sends what they return.

Replies go to the address that asked. Streams (log data to the client that
created the block; console text and app-channel packets to every live
client) go to clients heard from within ``client_timeout_s``; when a client
falls silent its log blocks are deleted, as the firmware resets logging
when the link is lost. cflib pings (link echo) every 0.1 s once connected,
so a connected cflib never times out.

Every packet that is not answered as the firmware would is counted in
:attr:`CrtpServices.bad_packets` under a fixed reason string and
otherwise ignored; nothing a datagram contains can raise out of here.
"""

from __future__ import annotations

import errno
import logging
import math
import struct
from collections import Counter
from collections.abc import Callable

from .backend import (
    BadValueError,
    DroneBackend,
    ReadOnlyParamError,
    SitlError,
    UnknownVariableError,
)
from .crtp import (
    LOG_TYPE_CODE,
    MAX_PAYLOAD,
    NULL_HEADER,
    PARAM_EXTENDED_PERSISTENT,
    PARAM_TYPE_CODE,
    PROTOCOL_VERSION,
    CrtpPacket,
    MalformedDatagram,
    Port,
    log_type_byte,
    param_type_byte,
    parse_datagram,
    toc_crc,
    toc_item_name,
)
from .log_blocks import MAX_BLOCKS, MAX_OPS, LogBlockTable
from .memory import SERIAL_LENGTH

logger = logging.getLogger(__name__)

#: Console bytes kept while no client is connected (the firmware's TX queue holds
#: a few packets of boot text in the same way); older text is dropped.
CONSOLE_BACKLOG = 1024

#: Silence (s) after a zero RPYT setpoint that makes it cflib's close_link one (cflib
#: pings a live link every 0.1 s).
CLOSE_SETPOINT_SILENCE_S = 0.3

#: A UDP peer, (host, port).
Address = tuple[str, int]

# TOC commands (v2 only: the v1 commands are gone from the firmware).
_TOC_GET_ITEM_V2 = 2
_TOC_GET_INFO_V2 = 3
# Param channels and misc commands (param_logic.c).
_PARAM_TOC, _PARAM_READ, _PARAM_WRITE, _PARAM_MISC = 0, 1, 2, 3
_MISC_SET_BY_NAME = 0
_MISC_VALUE_UPDATED = 1
_MISC_GET_EXTENDED_TYPE = 2
_MISC_PERSISTENT_STORE = 3
_MISC_PERSISTENT_GET_STATE = 4
_MISC_PERSISTENT_CLEAR = 5
_MISC_GET_DEFAULT_VALUE = 6
_MISC_GET_EXTENDED_TYPE_V2 = 7
_MISC_GET_DEFAULT_VALUE_V2 = 8
_PARAM_NOT_FOUND = 2
_PERSISTENT_NOT_STORED, _PERSISTENT_STORED = 0, 1
# Log control commands (log.c).
_LOG_TOC, _LOG_CONTROL, _LOG_DATA = 0, 1, 2
_LOG_DELETE, _LOG_START, _LOG_STOP, _LOG_RESET = 2, 3, 4, 5
_LOG_CREATE_V2, _LOG_APPEND_V2, _LOG_START_V2 = 6, 7, 8
# Localization (crtp_localization_service.c).
_LOC_POSITION, _LOC_GENERIC, _LOC_POSITION_PACKED = 0, 1, 2
_LOC_EMERGENCY_STOP, _LOC_EMERGENCY_STOP_WATCHDOG = 3, 4
_LOC_LPS_SHORT_LPP, _LOC_EXT_POSE, _LOC_EXT_POSE_PACKED, _LOC_LH_PERSIST_DATA = 2, 8, 9, 11
# Generic commander (crtp_commander_generic.c, crtp_commander.c).
_SETPOINT_CH, _META_CH = 0, 1
_SP_STOP, _SP_VELOCITY_WORLD_LEGACY, _SP_ZDISTANCE_LEGACY, _SP_CPPM_EMU = 0, 1, 2, 3
_SP_ALTHOLD, _SP_HOVER_LEGACY, _SP_FULL_STATE, _SP_POSITION = 4, 5, 6, 7
_SP_VELOCITY_WORLD, _SP_ZDISTANCE, _SP_HOVER, _SP_MANUAL = 8, 9, 10, 11
_META_NOTIFY_SETPOINT_STOP = 0
# High-level commander (crtp_commander_high_level.c).
_HL_SET_GROUP_MASK, _HL_TAKEOFF, _HL_LAND, _HL_STOP, _HL_GO_TO = 0, 1, 2, 3, 4
_HL_START_TRAJECTORY, _HL_DEFINE_TRAJECTORY = 5, 6
_HL_TAKEOFF_2, _HL_LAND_2 = 7, 8
_HL_TAKEOFF_WITH_VELOCITY, _HL_LAND_WITH_VELOCITY, _HL_SPIRAL = 9, 10, 11
_HL_GO_TO_2, _HL_START_TRAJECTORY_2 = 12, 13
#: Body layout of each high-level command (crtp_commander_high_level.c's packed structs).
_HL_FORMATS = {
    _HL_SET_GROUP_MASK: "<B", _HL_TAKEOFF: "<Bff", _HL_LAND: "<Bff", _HL_STOP: "<B",
    _HL_GO_TO: "<BBfffff", _HL_START_TRAJECTORY: "<BBBBf", _HL_DEFINE_TRAJECTORY: "<BBBIB",
    _HL_TAKEOFF_2: "<Bff?f", _HL_LAND_2: "<Bff?f", _HL_TAKEOFF_WITH_VELOCITY: "<Bf?f?f",
    _HL_LAND_WITH_VELOCITY: "<Bf?f?f", _HL_SPIRAL: "<BBBfffff", _HL_GO_TO_2: "<BBBfffff",
    _HL_START_TRAJECTORY_2: "<BBBBBf",
}
# Supervisor (crtp_supervisor.h).
_SUP_INFO, _SUP_COMMAND = 0, 1
_SUP_ARM, _SUP_RECOVER, _SUP_EMERGENCY_STOP, _SUP_EMERGENCY_STOP_WATCHDOG = 1, 2, 3, 4
_SUP_GET_STATE_BITFIELD = 0x0C
_SUP_RESPONSE = 0x80
# Platform (platformservice.c).
_PLATFORM_COMMAND, _PLATFORM_VERSION, _PLATFORM_APP_CHANNEL = 0, 1, 2
_PLAT_CONT_WAVE, _PLAT_ARM, _PLAT_RECOVER, _PLAT_USER_NOTIFICATION = 0, 1, 2, 3
_VERSION_PROTOCOL, _VERSION_FIRMWARE, _VERSION_DEVICE_TYPE = 0, 1, 2
# Link service (crtpservice.c).
_LINK_ECHO, _LINK_SOURCE, _LINK_SINK, _LINK_NULL = 0, 1, 2, 3
_LINK_SOURCE_TEXT = b"Bitcraze Crazyflie"
# Memory (crtp_mem.c).
_MEM_SETTINGS, _MEM_READ, _MEM_WRITE = 0, 1, 2
_MEM_GET_NBR, _MEM_GET_INFO = 1, 2


class _Rejected(Exception):
    """A packet the drone does not answer; ``reason`` is its counter key."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


def _need(pk: CrtpPacket, size: int, reason: str) -> None:
    if len(pk.data) < size:
        raise _Rejected(reason)


def _finite(*values: float) -> None:
    if not all(math.isfinite(v) for v in values):
        raise _Rejected("non-finite value in a command")


def decompress_quaternion(comp: int) -> tuple[float, float, float, float]:
    """Unit quaternion (qx, qy, qz, qw) from the firmware's 32-bit "smallest three" form."""
    mask = (1 << 9) - 1
    largest = comp >> 30
    q = [0.0, 0.0, 0.0, 0.0]
    sum_squares = 0.0
    for i in range(3, -1, -1):
        if i != largest:
            mag = comp & mask
            negative = (comp >> 9) & 1
            comp >>= 10
            q[i] = math.sqrt(0.5) * mag / mask * (-1.0 if negative else 1.0)
            sum_squares += q[i] * q[i]
    q[largest] = math.sqrt(max(0.0, 1.0 - sum_squares))
    return q[0], q[1], q[2], q[3]


class CrtpServices:
    """The CRTP side of one virtual drone: firmware services over a backend.

    ``name`` labels logs and counters (e.g. ``"cf3"``). ``client_timeout_s``
    is the wall-clock silence (s) after which a client's link counts as lost.
    """

    def __init__(self, backend: DroneBackend, name: str = "cf", *,
                 client_timeout_s: float = 2.0, firmware_version: str = "phasebal-sitl"):
        self.backend = backend
        self.name = name
        self.client_timeout_s = client_timeout_s
        self.firmware_version = firmware_version
        #: Datagrams not answered as the firmware would, by reason.
        self.bad_packets: Counter[str] = Counter()
        #: Datagrams handled, by service.
        self.handled: Counter[str] = Counter()
        self._params = list(backend.param_toc())
        self._logs = list(backend.log_toc())
        self._param_names = [toc_item_name(p) for p in self._params]
        self._log_names = [toc_item_name(s) for s in self._logs]
        self._param_type_bytes = [param_type_byte(p) for p in self._params]
        # A log TOC item carries the type code only; the CRC chains the full type byte.
        self._log_type_bytes = [LOG_TYPE_CODE[s.type] for s in self._logs]
        self.param_crc = toc_crc(self._param_type_bytes, self._params)
        self.log_crc = toc_crc([log_type_byte(s) for s in self._logs], self._logs)
        # The defaults cflib can ask for: the backend's own (the firmware's
        # paramGetDefault), else the values at boot.
        defaults = getattr(backend, "param_default", None)
        self._defaults = [(defaults(i) if defaults else None) or backend.read_param(i)
                          for i in range(len(self._params))]
        self._eeprom: dict[int, bytes] = {}
        self.log_blocks = LogBlockTable(self._logs)
        self._clients: dict[Address, float] = {}
        #: Clients whose last packet was a zero RPYT setpoint, and when (see poll).
        self._close_setpoint: dict[Address, float] = {}
        self._last_now = 0.0
        self._console_backlog = b""
        self._handlers: dict[int, Callable[[CrtpPacket, Address], list[CrtpPacket]]] = {
            Port.CONSOLE: self._console,
            Port.PARAM: self._param,
            Port.COMMANDER: self._commander_rpyt,
            Port.MEM: self._mem,
            Port.LOG: self._log,
            Port.LOCALIZATION: self._localization,
            Port.COMMANDER_GENERIC: self._commander_generic,
            Port.SETPOINT_HL: self._high_level,
            Port.SUPERVISOR: self._supervisor,
            Port.PLATFORM: self._platform,
            Port.LINK: self._link,
        }

    # --- transport-facing API ------------------------------------------------
    @property
    def clients(self) -> list[Address]:
        """Addresses of the live clients."""
        return list(self._clients)

    def handle_datagram(self, datagram: bytes, source: Address,
                        now: float) -> list[tuple[bytes, Address]]:
        """Answer one datagram from ``source`` at wall time ``now`` (s, monotonic).

        Returns the reply datagrams with their destinations. Never raises.
        """
        try:
            pk = parse_datagram(datagram)
        except MalformedDatagram as error:
            self.bad_packets[str(error)] += 1
            return []
        self._last_now = now
        if datagram[0] == NULL_HEADER and len(datagram) == 1:
            # cflib's scan probe: answer, but a probe does not open a link.
            self.handled["scan probe"] += 1
            return [(bytes([NULL_HEADER]), source)]
        self._clients[source] = now
        sent = self._close_setpoint.get(source)
        if sent is not None and now - sent > CLOSE_SETPOINT_SILENCE_S / 2:
            # Still talking after a ping period (not just a ping already in flight): no close.
            del self._close_setpoint[source]
        handler = self._handlers.get(pk.port)
        if handler is None:
            self.bad_packets["unsupported port"] += 1
            return []
        try:
            replies = handler(pk, source)
        except _Rejected as rejected:
            self.bad_packets[rejected.reason] += 1
            return []
        except SitlError as error:
            self.bad_packets[f"backend refused: {type(error).__name__}"] += 1
            return []
        except Exception:  # a bug here must not take the drone down
            if not self.bad_packets["internal error"]:
                logger.exception("%s: internal error on packet %r", self.name, datagram)
            self.bad_packets["internal error"] += 1
            return []
        self.handled[_PORT_NAMES.get(pk.port, str(pk.port))] += 1
        return [(reply.to_datagram(), source) for reply in replies]

    def poll(self, now: float) -> list[tuple[bytes, Address]]:
        """Streams due after a simulation step, at wall time ``now`` (s): log data, text.

        Also drops clients silent for ``client_timeout_s`` and their log blocks.
        """
        for address, sent in list(self._close_setpoint.items()):
            if now - sent > CLOSE_SETPOINT_SILENCE_S:
                del self._close_setpoint[address]
                retract = getattr(self.backend, "retract_close_setpoint", None)
                if retract is not None:
                    retract()
        for address, last_heard in list(self._clients.items()):
            if now - last_heard > self.client_timeout_s:
                del self._clients[address]
                self.log_blocks.drop_owner(address)
        out: list[tuple[bytes, Address]] = []
        try:
            now_ms = self.backend.time_ms()
            for block in self.log_blocks.take_due(now_ms):
                if block.owner in self._clients:
                    payload = self.log_blocks.data_payload(block, self.backend.read_log, now_ms)
                    out.append((CrtpPacket(Port.LOG, _LOG_DATA, payload).to_datagram(),
                                block.owner))
            streams = [CrtpPacket(Port.PLATFORM, _PLATFORM_APP_CHANNEL, data[:MAX_PAYLOAD])
                       for data in self.backend.app_channel_take_outgoing()]
            # Params the drone set itself (paramSetInt/Float, e.g. a callback
            # that put back a refused value): param_logic.c tells the client.
            take_updates = getattr(self.backend, "take_param_updates", None)
            for index in take_updates() if take_updates else []:
                value = self.backend.read_param(index)
                streams.append(self._misc(bytes([_MISC_VALUE_UPDATED])
                                          + struct.pack("<H", index) + value))
            self._console_backlog += self.backend.console_take_text().encode("utf-8", "replace")
            if self._clients:
                streams += [CrtpPacket(Port.CONSOLE, 0, chunk)
                            for chunk in _console_chunks(self._console_backlog)]
                self._console_backlog = b""
            elif len(self._console_backlog) > CONSOLE_BACKLOG:
                self._console_backlog = self._console_backlog[-CONSOLE_BACKLOG:]
        except Exception:
            if not self.bad_packets["internal error in poll"]:
                logger.exception("%s: internal error while polling", self.name)
            self.bad_packets["internal error in poll"] += 1
            return out
        for pk in streams:
            out += [(pk.to_datagram(), address) for address in self._clients]
        return out

    # --- link service, port 15 --------------------------------------------
    def _link(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        if pk.channel == _LINK_ECHO:
            return [pk]
        if pk.channel == _LINK_SOURCE:
            text = _LINK_SOURCE_TEXT.ljust(MAX_PAYLOAD, b"\0")
            return [CrtpPacket(Port.LINK, _LINK_SOURCE, text)]
        if pk.channel == _LINK_SINK:
            return []
        if pk.data[:1] == b"\xfe":
            # An nRF command (power switch, bootloader: cflib's PowerSwitch) that the
            # radio chip of a real drone carries out; a virtual drone has none.
            raise _Rejected("link: nRF power or bootloader command (no nRF on a virtual drone)")
        # Null packet (keepalive): answer with a null packet, as the radio acks.
        return [CrtpPacket(Port.LINK, _LINK_NULL, b"")]

    # --- console, port 0 -----------------------------------------------------
    def _console(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        raise _Rejected("console: the console is drone-to-PC only")

    # --- parameters, port 2 --------------------------------------------------
    def _param(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        if pk.channel == _PARAM_TOC:
            return [self._toc_reply(pk, "param", self._param_type_bytes, self._param_names,
                                    struct.pack("<HI", len(self._params), self.param_crc))]
        if pk.channel == _PARAM_READ:
            _need(pk, 2, "param: short read request")
            (index,) = struct.unpack_from("<H", pk.data)
            if index >= len(self._params):
                return [CrtpPacket(Port.PARAM, _PARAM_READ, pk.data[:2] + bytes([errno.ENOENT]))]
            value = self.backend.read_param(index)
            return [CrtpPacket(Port.PARAM, _PARAM_READ, pk.data[:2] + b"\0" + value)]
        if pk.channel == _PARAM_WRITE:
            _need(pk, 2, "param: short write request")
            (index,) = struct.unpack_from("<H", pk.data)
            if index >= len(self._params):
                return [CrtpPacket(Port.PARAM, _PARAM_WRITE,
                                   pk.data[:2] + bytes([_PARAM_NOT_FOUND]))]
            spec = self._params[index]
            if spec.readonly:
                # paramWriteProcess returns without an answer (cflib never sends one).
                raise _Rejected("param: write to a read-only param")
            # The firmware copies the type's size from the packet buffer whatever
            # the packet's length, and echoes the packet: answered, always.
            self._write_param(index, pk.data[2:2 + spec.type.size].ljust(spec.type.size, b"\0"))
            return [CrtpPacket(Port.PARAM, _PARAM_WRITE, pk.data)]
        return self._param_misc(pk)

    def _write_param(self, index: int, value: bytes) -> None:
        # A write is always answered (cflib waits for the answer before its next
        # param request); a backend that keeps its previous value says so itself.
        try:
            self.backend.write_param(index, value)
        except (UnknownVariableError, ReadOnlyParamError, BadValueError) as error:
            self.bad_packets[f"param: backend kept its value ({type(error).__name__})"] += 1

    def _param_misc(self, pk: CrtpPacket) -> list[CrtpPacket]:
        _need(pk, 1, "param: empty misc command")
        command = pk.data[0]
        if command == _MISC_SET_BY_NAME:
            return [self._param_set_by_name(pk)]
        _need(pk, 3, "param: short misc command")
        (index,) = struct.unpack_from("<H", pk.data, 1)
        head = pk.data[:3]
        known = index < len(self._params)
        persistent = known and self._params[index].persistent
        # Only persistent params are extended (PARAM_EXTENDED); read-only ones have no default.
        has_default = known and not self._params[index].readonly
        if command == _MISC_GET_EXTENDED_TYPE:
            return [self._misc(head + bytes([PARAM_EXTENDED_PERSISTENT if persistent
                                             else _PARAM_NOT_FOUND]))]
        if command == _MISC_GET_EXTENDED_TYPE_V2:
            if not persistent:
                return [self._misc(head + bytes([errno.ENOENT]))]
            return [self._misc(head + bytes([0, PARAM_EXTENDED_PERSISTENT]))]
        if command == _MISC_GET_DEFAULT_VALUE:
            return [self._misc(head + (self._defaults[index] if has_default
                                       else bytes([_PARAM_NOT_FOUND])))]
        if command == _MISC_GET_DEFAULT_VALUE_V2:
            if not has_default:
                return [self._misc(head + bytes([errno.ENOENT]))]
            return [self._misc(head + b"\0" + self._defaults[index])]
        if command == _MISC_PERSISTENT_STORE:
            if persistent:
                self._eeprom[index] = self.backend.read_param(index)
            return [self._misc(head + bytes([0 if persistent else errno.ENOENT]))]
        if command == _MISC_PERSISTENT_CLEAR:
            removed = self._eeprom.pop(index, None) is not None
            return [self._misc(head + bytes([0 if removed else errno.ENOENT]))]
        if command == _MISC_PERSISTENT_GET_STATE:
            if not known:
                return [self._misc(head + bytes([_PARAM_NOT_FOUND]))]
            if index in self._eeprom:
                return [self._misc(head + bytes([_PERSISTENT_STORED]) + self._defaults[index]
                                   + self._eeprom[index])]
            return [self._misc(head + bytes([_PERSISTENT_NOT_STORED]) + self._defaults[index])]
        raise _Rejected("param: unsupported misc command")

    @staticmethod
    def _misc(data: bytes) -> CrtpPacket:
        return CrtpPacket(Port.PARAM, _PARAM_MISC, data)

    def _param_set_by_name(self, pk: CrtpPacket) -> CrtpPacket:
        parts = pk.data[1:].split(b"\0", 2)
        if len(parts) < 3 or len(parts[2]) < 1:
            raise _Rejected("param: malformed set-by-name")
        group, name, rest = parts
        type_code, value = rest[0], rest[1:]
        status = errno.ENOENT
        for index, spec in enumerate(self._params):
            if spec.group.encode() == group and spec.name.encode() == name:
                if type_code != PARAM_TYPE_CODE[spec.type]:
                    status = errno.EINVAL
                elif spec.readonly:
                    status = errno.EACCES
                else:
                    self._write_param(index, value[:spec.type.size].ljust(spec.type.size, b"\0"))
                    status = 0
                break
        return self._misc(bytes([_MISC_SET_BY_NAME]) + group + b"\0" + name + b"\0"
                          + bytes([status]))

    def _toc_reply(self, pk: CrtpPacket, service: str, type_bytes: list[int],
                   names: list[bytes], info: bytes) -> CrtpPacket:
        _need(pk, 1, f"{service}: empty TOC command")
        command = pk.data[0]
        if command == _TOC_GET_INFO_V2:
            return CrtpPacket(pk.port, 0, bytes([_TOC_GET_INFO_V2]) + info)
        if command == _TOC_GET_ITEM_V2:
            _need(pk, 3, f"{service}: short TOC item request")
            (index,) = struct.unpack_from("<H", pk.data, 1)
            self.handled[f"{service} TOC item"] += 1
            if index >= len(names):
                return CrtpPacket(pk.port, 0, bytes([_TOC_GET_ITEM_V2]))
            return CrtpPacket(pk.port, 0, bytes([_TOC_GET_ITEM_V2]) + pk.data[1:3]
                              + bytes([type_bytes[index]]) + names[index])
        raise _Rejected(f"{service}: unsupported TOC command (v1 TOC is gone from the firmware)")

    # --- logging, port 5 -----------------------------------------------------
    def _log(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        if pk.channel == _LOG_TOC:
            info = struct.pack("<HIBB", len(self._logs), self.log_crc, MAX_BLOCKS, MAX_OPS)
            return [self._toc_reply(pk, "log", self._log_type_bytes, self._log_names, info)]
        if pk.channel != _LOG_CONTROL:
            raise _Rejected("log: packet on the data channel")
        _need(pk, 1, "log: empty control command")
        command = pk.data[0]
        if command == _LOG_RESET:
            self.log_blocks.reset()
            status = 0
        else:
            _need(pk, 2, "log: control command without a block id")
            block_id = pk.data[1]
            now_ms = self.backend.time_ms()
            if command == _LOG_CREATE_V2:
                status = self.log_blocks.create(block_id, pk.data[2:], owner=source)
            elif command == _LOG_APPEND_V2:
                status = self.log_blocks.append(block_id, pk.data[2:])
            elif command == _LOG_DELETE:
                status = self.log_blocks.delete(block_id)
            elif command == _LOG_START:
                _need(pk, 3, "log: start without a period")
                status = self.log_blocks.start(block_id, pk.data[2] * 10, now_ms)
            elif command == _LOG_START_V2:
                _need(pk, 4, "log: start without a period")
                (period_ms,) = struct.unpack_from("<H", pk.data, 2)
                status = self.log_blocks.start(block_id, period_ms, now_ms)
            elif command == _LOG_STOP:
                status = self.log_blocks.stop(block_id)
            else:
                self.bad_packets["log: unsupported control command"] += 1
                status = errno.ENOEXEC
        block_byte = pk.data[1] if len(pk.data) > 1 else 0
        return [CrtpPacket(Port.LOG, _LOG_CONTROL, bytes([command, block_byte, status]))]

    # --- memory, port 4 ------------------------------------------------------
    def _mem(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        memories = self._memories()
        if pk.channel == _MEM_SETTINGS:
            _need(pk, 1, "mem: empty settings command")
            if pk.data[0] == _MEM_GET_NBR:
                return [CrtpPacket(Port.MEM, _MEM_SETTINGS, bytes([_MEM_GET_NBR, len(memories)]))]
            if pk.data[0] == _MEM_GET_INFO:
                _need(pk, 2, "mem: info request without an id")
                mem_id = pk.data[1]
                if mem_id >= len(memories):  # the firmware ASSERTs (reboots) here
                    raise _Rejected("mem: info request for a memory that does not exist")
                mem = memories[mem_id]
                return [CrtpPacket(Port.MEM, _MEM_SETTINGS, bytes([_MEM_GET_INFO, mem_id, mem.type])
                               + struct.pack("<I", mem.size & 0xFFFFFFFF)
                               + bytes(SERIAL_LENGTH))]
            raise _Rejected("mem: unsupported settings command")
        if pk.channel == _MEM_READ:
            _need(pk, 6, "mem: short read request")
            mem_id, address, length = struct.unpack_from("<BIB", pk.data)
            if mem_id >= len(memories):
                raise _Rejected("mem: read of a memory that does not exist")
            if length > MAX_PAYLOAD - 6:
                raise _Rejected("mem: read longer than a packet")
            data = memories[mem_id].read(address, length)
            head = pk.data[:5]
            if data is None:
                return [CrtpPacket(Port.MEM, _MEM_READ, head + bytes([errno.EIO]))]
            return [CrtpPacket(Port.MEM, _MEM_READ, head + b"\0" + data)]
        if pk.channel == _MEM_WRITE:
            _need(pk, 5, "mem: short write request")
            mem_id, address = struct.unpack_from("<BI", pk.data)
            if mem_id >= len(memories):
                raise _Rejected("mem: write to a memory that does not exist")
            ok = memories[mem_id].write(address, bytes(pk.data[5:]))
            return [CrtpPacket(Port.MEM, _MEM_WRITE, pk.data[:5] + bytes([0 if ok else errno.EIO]))]
        raise _Rejected("mem: unsupported channel")

    def _memories(self) -> list:
        memories = getattr(self.backend, "memories", None)
        return memories() if memories else []

    # --- localization, port 6 ------------------------------------------------
    def _localization(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        if pk.channel == _LOC_POSITION:
            if len(pk.data) != 12:
                raise _Rejected("localization: external position of the wrong size")
            x, y, z = struct.unpack("<fff", pk.data)
            _finite(x, y, z)
            self.backend.inject_position(x, y, z)
            return []
        if pk.channel == _LOC_POSITION_PACKED:
            items = [pk.data[i:i + 7] for i in range(0, len(pk.data) - 6, 7)]
            if not items:
                raise _Rejected("localization: empty packed positions")
            for item in items:
                peer_id, xmm, ymm, zmm = struct.unpack("<Bhhh", item)
                self._packed_position(peer_id, xmm, ymm, zmm, None)
            return []
        if pk.channel != _LOC_GENERIC:
            raise _Rejected("localization: unsupported channel")
        _need(pk, 1, "localization: empty generic packet")
        kind = pk.data[0]
        if kind == _LOC_EXT_POSE:
            if len(pk.data) != 29:
                raise _Rejected("localization: external pose of the wrong size")
            values = struct.unpack("<7f", pk.data[1:])
            _finite(*values)
            self.backend.inject_pose(*values)
            return []
        if kind == _LOC_EXT_POSE_PACKED:
            items = [pk.data[i:i + 11] for i in range(1, len(pk.data) - 10, 11)]
            if not items:
                raise _Rejected("localization: empty packed poses")
            for item in items:
                peer_id, xmm, ymm, zmm, quat = struct.unpack("<BhhhI", item)
                self._packed_position(peer_id, xmm, ymm, zmm, quat)
            return []
        if kind == _LOC_EMERGENCY_STOP:
            self.backend.emergency_stop()
            return []
        if kind == _LOC_EMERGENCY_STOP_WATCHDOG:
            self._optional_call("emergency_stop_watchdog")
            return []
        if kind == _LOC_LPS_SHORT_LPP:
            _need(pk, 2, "localization: LPP packet without a destination")
            # Relayed by a Loco deck only: with none, the firmware answers "not sent".
            return [CrtpPacket(Port.LOCALIZATION, _LOC_GENERIC,
                               bytes([_LOC_LPS_SHORT_LPP, pk.data[1], 0]))]
        if kind == _LOC_LH_PERSIST_DATA:
            _need(pk, 5, "localization: short Lighthouse persist request")
            # The firmware stores the (empty) Lighthouse geometry and calibration: success.
            return [CrtpPacket(Port.LOCALIZATION, _LOC_GENERIC, bytes([_LOC_LH_PERSIST_DATA, 1]))]
        raise _Rejected("localization: unsupported generic type")

    def _packed_position(self, peer_id: int, xmm: int, ymm: int, zmm: int,
                         quat: int | None) -> None:
        x, y, z = xmm / 1000.0, ymm / 1000.0, zmm / 1000.0
        if peer_id != self.backend.radio_id:
            self.backend.tell_peer_position(peer_id, x, y, z)
        elif quat is None:
            self.backend.inject_position(x, y, z)
        else:
            self.backend.inject_pose(x, y, z, *decompress_quaternion(quat))

    # --- commanders, ports 3 and 7 -------------------------------------------
    def _commander_rpyt(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        self._close_setpoint.clear()  # any newer setpoint: the commander is someone's again
        if pk.channel != 0 or len(pk.data) != 14:
            raise _Rejected("commander: malformed RPYT setpoint")
        roll, pitch, yawrate, thrust = struct.unpack("<fffH", pk.data)
        _finite(roll, pitch, yawrate)
        self.backend.set_attitude_setpoint(roll, pitch, yawrate, thrust)
        if (roll, pitch, yawrate, thrust) == (0.0, 0.0, 0.0, 0):
            # Maybe cflib's close_link, which sends this and closes the link at once:
            # its radio driver drops it unsent with its queue, its UDP driver delivers it.
            self._close_setpoint[source] = self._last_now
        return []

    def _commander_generic(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        self._close_setpoint.clear()
        _need(pk, 1, "commander: empty generic packet")
        if pk.channel == _META_CH:
            if pk.data[0] != _META_NOTIFY_SETPOINT_STOP or len(pk.data) != 5:
                raise _Rejected("commander: unsupported meta command")
            self.backend.notify_setpoint_stop(struct.unpack_from("<I", pk.data, 1)[0])
            return []
        if pk.channel != _SETPOINT_CH:
            raise _Rejected("commander: unsupported channel")
        kind = pk.data[0]
        if kind == _SP_STOP:
            self.backend.set_stop_setpoint()
            return []
        if kind == _SP_FULL_STATE:
            return self._full_state(pk)
        if kind == _SP_MANUAL:
            if len(pk.data) != 16:
                raise _Rejected("commander: setpoint of the wrong size")
            roll, pitch, yawrate, thrust, rate = struct.unpack_from("<fffHB", pk.data, 1)
            _finite(roll, pitch, yawrate)
            self._optional("set_manual_setpoint")(roll, pitch, yawrate, thrust, bool(rate))
            return []
        if kind == _SP_CPPM_EMU:
            raise _Rejected("commander: CPPM emulation is not modelled")
        if kind > _SP_MANUAL:
            # The firmware's decoder leaves an unknown type's setpoint zeroed: motors off.
            self.backend.set_stop_setpoint()
            return []
        if len(pk.data) != 17:
            raise _Rejected("commander: setpoint of the wrong size")
        a, b, c, d = struct.unpack_from("<ffff", pk.data, 1)
        _finite(a, b, c, d)
        # The legacy types carry yaw rate with the old (CW-positive) sign.
        if kind == _SP_HOVER:
            self.backend.set_hover_setpoint(a, b, c, d)
        elif kind == _SP_HOVER_LEGACY:
            self.backend.set_hover_setpoint(a, b, -c, d)
        elif kind == _SP_VELOCITY_WORLD:
            self.backend.set_velocity_world_setpoint(a, b, c, d)
        elif kind == _SP_VELOCITY_WORLD_LEGACY:
            self.backend.set_velocity_world_setpoint(a, b, c, -d)
        elif kind == _SP_ZDISTANCE:
            self._optional("set_zdistance_setpoint")(a, b, c, d)
        elif kind == _SP_ZDISTANCE_LEGACY:
            self._optional("set_zdistance_setpoint")(a, b, -c, d)
        elif kind == _SP_ALTHOLD:
            self._optional("set_althold_setpoint")(a, b, c, d)
        else:
            self.backend.set_position_setpoint(a, b, c, d)
        return []

    def _full_state(self, pk: CrtpPacket) -> list[CrtpPacket]:
        if len(pk.data) != 29:
            raise _Rejected("commander: setpoint of the wrong size")
        values = struct.unpack_from("<hhhhhhhhhIhhh", pk.data, 1)
        pos = tuple(v / 1000.0 for v in values[0:3])        # mm
        vel = tuple(v / 1000.0 for v in values[3:6])        # mm/s
        acc = tuple(v / 1000.0 for v in values[6:9])        # mm/s^2
        rates = tuple(math.degrees(v / 1000.0) for v in values[10:13])  # mrad/s -> deg/s
        self._optional("set_full_state_setpoint")(pos, vel, acc,
                                                  decompress_quaternion(values[9]), rates)
        return []

    def _optional_call(self, name: str) -> None:
        act = getattr(self.backend, name, None)
        if act is None:
            raise _Rejected(f"{name} not modelled by this backend")
        act()

    def _optional(self, name: str) -> Callable[..., None]:
        act = getattr(self.backend, name, None)
        if act is None:
            raise _Rejected(f"commander: {name} not modelled by this backend")
        return act

    # --- high-level commander, port 8 ----------------------------------------
    def _high_level(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        _need(pk, 1, "high-level: empty packet")
        command, body = pk.data[0], pk.data[1:]
        status = self._high_level_status(command, body)
        # The firmware answers every command: first three bytes back, then the status.
        return [CrtpPacket(Port.SETPOINT_HL, pk.channel, pk.data[:3].ljust(3, b"\0")
                       + bytes([status & 0xFF]))]

    def _high_level_status(self, command: int, body: bytes) -> int:
        if command not in _HL_FORMATS:
            self.bad_packets["high-level: unsupported command"] += 1
            return errno.ENOEXEC
        if len(body) != struct.calcsize(_HL_FORMATS[command]):
            self.bad_packets["high-level: command of the wrong size"] += 1
            return errno.EINVAL
        fields = struct.unpack(_HL_FORMATS[command], body)
        if not all(math.isfinite(v) for v in fields if isinstance(v, float)):
            self.bad_packets["non-finite value in a command"] += 1
            return errno.EINVAL
        backend = self.backend
        if command == _HL_SET_GROUP_MASK:
            return backend.hl_set_group_mask(fields[0])
        if command == _HL_STOP:
            return backend.hl_stop(fields[0])
        if command in (_HL_TAKEOFF, _HL_LAND):  # the deprecated forms turn to yaw 0
            group_mask, height, duration = fields
            act = backend.hl_takeoff if command == _HL_TAKEOFF else backend.hl_land
            return act(height, duration, 0.0, group_mask)
        if command in (_HL_TAKEOFF_2, _HL_LAND_2):
            group_mask, height, yaw, use_current_yaw, duration = fields
            act = backend.hl_takeoff if command == _HL_TAKEOFF_2 else backend.hl_land
            return act(height, duration, None if use_current_yaw else yaw, group_mask)
        if command == _HL_GO_TO:
            group_mask, relative, x, y, z, yaw, duration = fields
            return backend.hl_go_to(x, y, z, yaw, duration, bool(relative), False, group_mask)
        if command == _HL_GO_TO_2:
            group_mask, relative, linear, x, y, z, yaw, duration = fields
            return backend.hl_go_to(x, y, z, yaw, duration, bool(relative), bool(linear),
                                    group_mask)
        return self._high_level_extended(command, fields)

    def _high_level_extended(self, command: int, fields: tuple) -> int:
        """Trajectories, spiral, take-off / landing at a velocity: backends may lack them."""
        name = {_HL_DEFINE_TRAJECTORY: "hl_define_trajectory",
                _HL_START_TRAJECTORY: "hl_start_trajectory",
                _HL_START_TRAJECTORY_2: "hl_start_trajectory",
                _HL_SPIRAL: "hl_spiral",
                _HL_TAKEOFF_WITH_VELOCITY: "hl_takeoff_with_velocity",
                _HL_LAND_WITH_VELOCITY: "hl_land_with_velocity"}[command]
        act = getattr(self.backend, name, None)
        if act is None:
            self.bad_packets[f"high-level: {name} not modelled by this backend"] += 1
            return errno.ENOEXEC
        if command == _HL_DEFINE_TRAJECTORY:
            trajectory_id, location, kind, offset, n_pieces = fields
            return act(trajectory_id, location, kind, offset, n_pieces)
        if command == _HL_START_TRAJECTORY:
            group_mask, relative, reversed_, trajectory_id, timescale = fields
            return act(trajectory_id, timescale, bool(relative), False, bool(reversed_),
                       group_mask)
        if command == _HL_START_TRAJECTORY_2:
            group_mask, relative, relative_yaw, reversed_, trajectory_id, timescale = fields
            return act(trajectory_id, timescale, bool(relative), bool(relative_yaw),
                       bool(reversed_), group_mask)
        if command == _HL_SPIRAL:
            group_mask, sideways, clockwise, angle, r0, r_f, ascent, duration = fields
            return act(bool(sideways), bool(clockwise), angle, r0, r_f, ascent, duration,
                       group_mask)
        group_mask, height, relative, yaw, use_current_yaw, velocity = fields
        return act(height, relative, None if use_current_yaw else yaw, velocity, group_mask)

    # --- supervisor, port 9 --------------------------------------------------
    def _supervisor(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        _need(pk, 1, "supervisor: empty packet")
        command = pk.data[0]
        if pk.channel == _SUP_INFO:
            bits = self.backend.supervisor_bitfield()
            if command == _SUP_GET_STATE_BITFIELD:
                value = struct.pack("<H", bits & 0xFFFF)
            elif 1 <= command <= 0x0B:
                value = bytes([(bits >> (command - 1)) & 1])
            else:
                raise _Rejected("supervisor: unsupported info request")
            reply = bytes([_SUP_RESPONSE | command]) + value
            return [CrtpPacket(Port.SUPERVISOR, _SUP_INFO, reply)]
        if pk.channel != _SUP_COMMAND:
            raise _Rejected("supervisor: unsupported channel")
        if command == _SUP_EMERGENCY_STOP:
            self.backend.emergency_stop()
            return []
        if command == _SUP_ARM:
            _need(pk, 2, "supervisor: arming request without a value")
            success = self.backend.request_arming(bool(pk.data[1]))
            return [self._supervisor_reply(command, success, self._is_armed())]
        if command == _SUP_RECOVER:
            success = self.backend.request_crash_recovery()
            return [self._supervisor_reply(command, success, not self._is_crashed())]
        if command == _SUP_EMERGENCY_STOP_WATCHDOG:
            self._optional_call("emergency_stop_watchdog")
            return []
        raise _Rejected("supervisor: unsupported command")

    def _is_armed(self) -> bool:
        flags = getattr(self.backend, "supervisor_flags", None)  # now, not at the last update
        return flags()[0] if flags else bool(self.backend.supervisor_bitfield() & (1 << 1))

    def _is_crashed(self) -> bool:
        flags = getattr(self.backend, "supervisor_flags", None)
        return flags()[1] if flags else bool(self.backend.supervisor_bitfield() & (1 << 7))

    @staticmethod
    def _supervisor_reply(command: int, success: bool, state: bool) -> CrtpPacket:
        return CrtpPacket(Port.SUPERVISOR, _SUP_COMMAND,
                      bytes([_SUP_RESPONSE | command, int(success), int(state)]))

    # --- platform, port 13 ---------------------------------------------------
    def _platform(self, pk: CrtpPacket, source: Address) -> list[CrtpPacket]:
        if pk.channel == _PLATFORM_APP_CHANNEL:
            self.backend.app_channel_receive(pk.data)
            return []
        _need(pk, 1, "platform: empty packet")
        command = pk.data[0]
        if pk.channel == _PLATFORM_VERSION:
            if command == _VERSION_PROTOCOL:
                return [CrtpPacket(Port.PLATFORM, _PLATFORM_VERSION,
                               struct.pack("<Bi", command, PROTOCOL_VERSION))]
            if command in (_VERSION_FIRMWARE, _VERSION_DEVICE_TYPE):
                text = self.firmware_version if command == _VERSION_FIRMWARE else "SITL"
                return [CrtpPacket(Port.PLATFORM, _PLATFORM_VERSION,
                               bytes([command]) + text.encode()[:MAX_PAYLOAD - 1])]
            raise _Rejected("platform: unsupported version request")
        if pk.channel != _PLATFORM_COMMAND:
            raise _Rejected("platform: unsupported channel")
        # Deprecated arming/recovery (cflib uses the supervisor port from protocol 12).
        if command == _PLAT_ARM:
            success = len(pk.data) >= 2 and self.backend.request_arming(bool(pk.data[1]))
            reply = bytes([command, int(success), int(self._is_armed())])
            return [CrtpPacket(Port.PLATFORM, 0, reply)]
        if command == _PLAT_RECOVER:
            success = self.backend.request_crash_recovery()
            return [CrtpPacket(Port.PLATFORM, 0, bytes([command, int(success),
                                                    int(not self._is_crashed())]))]
        if command == _PLAT_CONT_WAVE:
            return [pk]  # answered, but a virtual radio has no carrier to emit
        if command == _PLAT_USER_NOTIFICATION:
            return [CrtpPacket(Port.PLATFORM, 0, b"")]
        raise _Rejected("platform: unsupported command")


def _console_chunks(text: bytes) -> list[bytes]:
    """Split console text as the firmware sends it: at each newline or 30 bytes."""
    chunks = []
    current = bytearray()
    for byte in text:
        current.append(byte)
        if byte == 0x0A or len(current) >= MAX_PAYLOAD:
            chunks.append(bytes(current))
            current.clear()
    if current:
        chunks.append(bytes(current))
    return chunks


_PORT_NAMES = {
    Port.CONSOLE: "console", Port.PARAM: "param", Port.COMMANDER: "commander",
    Port.MEM: "mem", Port.LOG: "log", Port.LOCALIZATION: "localization",
    Port.COMMANDER_GENERIC: "commander generic", Port.SETPOINT_HL: "high-level",
    Port.SUPERVISOR: "supervisor", Port.PLATFORM: "platform", Port.LINK: "link",
}
