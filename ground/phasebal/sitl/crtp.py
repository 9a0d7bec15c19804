"""CRTP wire facts used by the virtual Crazyflie: ports, channels, TOC codes, framing.

Numbers are the firmware's (crazyflie-firmware ``crtp.h``, ``param.h``,
``log.h``, the service sources) as cflib 0.1.34 expects them. Over UDP one
datagram carries one CRTP packet: byte 0 is the header
``(port << 4) | link_bits | channel`` (cflib sets the two link bits, 0x0C; the
firmware ignores them, and so do we), then 0..30 payload bytes.
"""

from __future__ import annotations

import math
import struct
import zlib
from collections.abc import Sequence
from dataclasses import dataclass

from .backend import LogSpec, ParamSpec, VarType

#: Largest CRTP payload (``CRTP_MAX_DATA_SIZE``), bytes.
MAX_PAYLOAD = 30

#: CRTP protocol version the firmware reports (``CRTP_PROTOCOL_VERSION``, crtp.h).
#: cflib 0.1.34 uses TOC v2 from 4, the supervisor port from 12, ``*_2`` HL
#: packets from 8, and status-byte param misc replies from 11.
PROTOCOL_VERSION = 12


class Port:
    """CRTP port numbers."""

    CONSOLE = 0x0
    PARAM = 0x2
    COMMANDER = 0x3
    MEM = 0x4
    LOG = 0x5
    LOCALIZATION = 0x6
    COMMANDER_GENERIC = 0x7
    SETPOINT_HL = 0x8
    SUPERVISOR = 0x9
    PLATFORM = 0xD
    LINK = 0xF


#: Header byte of a null packet (port 15, channel 3, link bits set): cflib's
#: UDP scan probe.
NULL_HEADER = 0xFF

#: Mask of the header's link bits (bits 2-3), which carry no meaning here.
LINK_BITS = 0x0C


@dataclass(frozen=True)
class CrtpPacket:
    """One CRTP packet: port (0..15), channel (0..3), payload (<= 30 bytes)."""

    port: int
    channel: int
    data: bytes

    def to_datagram(self) -> bytes:
        """Frame as cflib's UDP driver does: header byte with link bits, then payload."""
        return bytes([((self.port & 0x0F) << 4) | LINK_BITS | (self.channel & 0x03)]) + self.data


class MalformedDatagram(ValueError):
    """A datagram that is not one CRTP packet (empty, or payload over 30 bytes)."""


def parse_datagram(datagram: bytes) -> CrtpPacket:
    """Split a UDP datagram into a :class:`CrtpPacket`; raises :class:`MalformedDatagram`."""
    if not datagram:
        raise MalformedDatagram("empty datagram")
    if len(datagram) > 1 + MAX_PAYLOAD:
        raise MalformedDatagram("payload over 30 bytes")
    header = datagram[0]
    return CrtpPacket(port=header >> 4, channel=header & 0x03, data=bytes(datagram[1:]))


# --- TOC type codes ----------------------------------------------------------

#: Param TOC type byte per type (param.h: size bits, float bit, unsigned bit).
PARAM_TYPE_CODE = {
    VarType.INT8: 0x00, VarType.INT16: 0x01, VarType.INT32: 0x02,
    VarType.FLOAT: 0x06,
    VarType.UINT8: 0x08, VarType.UINT16: 0x09, VarType.UINT32: 0x0A,
}
PARAM_EXTENDED = 0x10
PARAM_CORE = 0x20
PARAM_RONLY = 0x40
#: ``extended_type`` of a persistent param (``PARAM_PERSISTENT >> 8``).
PARAM_EXTENDED_PERSISTENT = 1

#: Log TOC type codes (log.h); FP16 is a fetch type only.
LOG_TYPE_CODE = {
    VarType.UINT8: 1, VarType.UINT16: 2, VarType.UINT32: 3,
    VarType.INT8: 4, VarType.INT16: 5, VarType.INT32: 6, VarType.FLOAT: 7,
}
LOG_FP16 = 8
LOG_CORE = 0x20
LOG_BY_FUNCTION = 0x40
#: Bytes per log fetch type code.
LOG_TYPE_SIZE = {1: 1, 2: 2, 3: 4, 4: 1, 5: 2, 6: 4, 7: 4, 8: 2}
#: Type bytes of a table's group markers (PARAM_GROUP | PARAM_START, .. | PARAM_STOP;
#: the log markers have the same values).
GROUP_START, GROUP_STOP = 0x81, 0x80


def param_type_byte(spec: ParamSpec) -> int:
    """TOC type byte of a param: type code, read-only, extended and core flags."""
    code = PARAM_TYPE_CODE[spec.type]
    if spec.readonly:
        code |= PARAM_RONLY
    if spec.persistent:
        code |= PARAM_EXTENDED
    if spec.core:
        code |= PARAM_CORE
    return code


def log_type_byte(spec: LogSpec) -> int:
    """Type byte of a log table entry (the TOC item carries only its low 4 bits)."""
    return (LOG_TYPE_CODE[spec.type] | (LOG_CORE if spec.core else 0)
            | (LOG_BY_FUNCTION if spec.by_function else 0))


def toc_crc(type_bytes: Sequence[int], specs: Sequence[ParamSpec | LogSpec]) -> int:
    """TOC CRC the firmware's way (``paramLogicInit``, ``logInit``).

    crc32 chained over ``(crc, type byte, name)`` of every table entry in
    order, the group markers included: a table opens with a start marker
    named after its group and closes with a stop marker ``stop_<group>``.
    A new table begins where the group or the ``block`` changes. Any change
    of names, types or order changes the CRC (and cflib's TOC cache file).
    """
    crc = 0

    def chain(type_byte: int, name: str) -> None:
        nonlocal crc
        crc = zlib.crc32(struct.pack("<IB", crc, type_byte) + name.encode("ascii"))

    table = None
    for type_byte, spec in zip(type_bytes, specs, strict=True):
        if (spec.group, spec.block) != table:
            if table is not None:
                chain(GROUP_STOP, "stop_" + table[0])
            table = (spec.group, spec.block)
            chain(GROUP_START, spec.group)
        chain(type_byte, spec.name)
    if table is not None:
        chain(GROUP_STOP, "stop_" + table[0])
    return crc


def toc_item_name(spec: ParamSpec | LogSpec) -> bytes:
    """``group\\0name\\0`` as a TOC item carries it; checks the firmware's 24-char limit."""
    if len(spec.group) + len(spec.name) > 24:
        raise ValueError(f"'{spec.group}.{spec.name}' is longer than 24 characters "
                         "(the firmware asserts at boot)")
    return spec.group.encode("ascii") + b"\0" + spec.name.encode("ascii") + b"\0"


# --- log value conversion ----------------------------------------------------

def _float_to_half(value: float) -> bytes:
    try:
        return struct.pack("<e", value)
    except OverflowError:
        return struct.pack("<e", math.copysign(math.inf, value))


def _c_int(value: float) -> int:
    """C float-to-int conversion (truncation), saturated where C is undefined."""
    if math.isnan(value):
        return 0
    if math.isinf(value):
        return 2**31 - 1 if value > 0 else -(2**31)
    return max(-(2**31), min(2**31 - 1, int(value)))


def convert_log_value(raw: bytes, storage: VarType, fetch_code: int) -> bytes:
    """Re-encode a stored log value as the fetch type cflib asked for (``logRunBlock``).

    Floats go through C truncation to integers, integers widen to float; an
    integer fetch type keeps the low bytes, as ``memcpy`` of an int does.
    """
    value = storage.unpack(raw)
    if fetch_code == LOG_TYPE_CODE[VarType.FLOAT]:
        return struct.pack("<f", float(value))
    if fetch_code == LOG_FP16:
        return _float_to_half(float(value))
    size = LOG_TYPE_SIZE[fetch_code]
    valuei = _c_int(value) if storage is VarType.FLOAT else int(value)
    return (valuei & ((1 << (8 * size)) - 1)).to_bytes(size, "little")
