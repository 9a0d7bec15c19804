"""ctypes binding of the C wire codec (protocol/c/pb_wire.c) for the tests.

The library is libphasebal_protocol.so beside the Python package (dev_build /
pip install), or the one named by PB_WIRE_LIB (the sanitizer build).
"""

from __future__ import annotations

import ctypes
import os
from pathlib import Path

from phasebal.protocol import wire

REPO = Path(__file__).resolve().parents[2]


def library_path() -> Path:
    if os.environ.get("PB_WIRE_LIB"):
        return Path(os.environ["PB_WIRE_LIB"])
    import phasebal

    return Path(phasebal.__file__).with_name("libphasebal_protocol.so")


def _load(path: Path) -> ctypes.CDLL:
    lib = ctypes.CDLL(str(path))
    lib.pbWireHostSizeof.argtypes = [ctypes.c_int32]
    lib.pbWireHostSizeof.restype = ctypes.c_int32
    return lib


LIB = _load(library_path())
BODY_SIZE = LIB.pbWireHostSizeof(1)


class WireMessage(ctypes.Structure):
    """Mirror of pbWireMessage_t (the body union as its raw bytes)."""

    _fields_ = [
        ("field", ctypes.c_char_p),
        ("msgId", ctypes.c_uint8),
        ("seq", ctypes.c_uint8),
        ("sysId", ctypes.c_uint8),
        ("compId", ctypes.c_uint8),
        ("body", ctypes.c_uint8 * BODY_SIZE),
    ]


class Assembly(ctypes.Structure):
    """Opaque pbWireConfigAssembly_t (the tests only pass it back)."""

    _fields_ = [("raw", ctypes.c_uint8 * LIB.pbWireHostSizeof(3))]


assert ctypes.sizeof(WireMessage) == LIB.pbWireHostSizeof(0), "pbWireMessage_t mirror"
assert WireMessage.body.offset == LIB.pbWireHostSizeof(2), "pbWireMessage_t body offset"

_P = ctypes.POINTER
LIB.pbWireDecode.argtypes = [ctypes.c_void_p, ctypes.c_size_t, _P(WireMessage)]
LIB.pbWireDecode.restype = ctypes.c_int32
LIB.pbWireEncode.argtypes = [_P(WireMessage), ctypes.c_void_p, ctypes.c_size_t, _P(ctypes.c_size_t)]
LIB.pbWireEncode.restype = ctypes.c_int32
LIB.pbWireConfigReset.argtypes = [_P(Assembly)]
LIB.pbWireConfigReset.restype = None
LIB.pbWireConfigAddPart.argtypes = [_P(Assembly), _P(WireMessage)]
LIB.pbWireConfigAddPart.restype = ctypes.c_int32
LIB.pbWireConfigCommit.argtypes = [
    _P(Assembly),
    ctypes.c_void_p,
    ctypes.c_void_p,
    _P(ctypes.c_uint32),
]
LIB.pbWireConfigCommit.restype = ctypes.c_int32
LIB.pbWireCrc32.argtypes = [ctypes.c_char_p, ctypes.c_size_t, ctypes.c_uint32]
LIB.pbWireCrc32.restype = ctypes.c_uint32
LIB.pbWireReasonName.argtypes = [ctypes.c_int32]
LIB.pbWireReasonName.restype = ctypes.c_char_p

_libc = ctypes.CDLL(None)
_libc.malloc.argtypes = [ctypes.c_size_t]
_libc.malloc.restype = ctypes.c_void_p
_libc.free.argtypes = [ctypes.c_void_p]
_libc.free.restype = None


def decode(data: bytes) -> tuple[int, WireMessage]:
    """C decode of ``data`` from a malloc'd buffer of exactly len(data) bytes.

    An exact heap buffer is what lets AddressSanitizer see a read one byte
    past the packet (ctypes keeps small buffers inline in the Python object).
    """
    out = WireMessage()
    buf = _libc.malloc(max(len(data), 1))
    try:
        ctypes.memmove(buf, data, len(data))
        reason = LIB.pbWireDecode(buf, len(data), ctypes.byref(out))
    finally:
        _libc.free(buf)
    return reason, out


def encode(msg: WireMessage, cap: int = 64) -> tuple[int, bytes]:
    """C encode of a decoded message into a buffer of ``cap`` bytes."""
    buf = (ctypes.c_uint8 * cap)()
    n = ctypes.c_size_t(0)
    reason = LIB.pbWireEncode(ctypes.byref(msg), buf, cap, ctypes.byref(n))
    return reason, bytes(buf[: n.value])


def fields_of(msg: WireMessage) -> dict:
    """The C-decoded body read back with the generated layout (struct = payload bytes)."""
    cls = wire._BY_ID[msg.msgId]
    values = cls.unpacker.unpack(bytes(msg.body[: cls.unpacker.size]))
    return dict(zip(cls.ordered_fieldnames, values, strict=True))


def field_name(msg: WireMessage) -> str:
    return (msg.field or b"").decode()
