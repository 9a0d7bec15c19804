"""Differential fuzz of the C decoders (through ctypes) against the Python codec.

Hypothesis builds batches of frames: well-framed frames of every message with
arbitrary payload bytes and a correct CRC (so the field rules are reached),
valid frames with one mutation (bit flip, truncation, extension, byte
overwrite), and raw bytes. For each frame: the C decoder must return the same
reason and field as the Python codec; a frame C accepts must re-encode byte
for byte; accepted configuration parts go through the C reassembly.

Run by tests/protocol/test_fuzz.py in-process and, under AddressSanitizer
and UndefinedBehaviorSanitizer, as ``python wire_fuzz.py N`` with
PB_WIRE_LIB naming the sanitized library and LD_PRELOAD its libasan.
"""

from __future__ import annotations

import ctypes
import sys

import c_wire
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from phasebal.protocol import wire

BATCH = 25
_IDS = sorted(wire._BY_ID)
_CFG_IDS = {wire.MESSAGES[n].id for n in wire.CONFIG_PARTS}
_COMMIT_ID = wire.MESSAGES["PB_CFG_COMMIT"].id


def _frame(msg_id: int, payload: bytes, header: bytes) -> bytes:
    cls = wire._BY_ID[msg_id]
    body = bytes([wire.STX, len(payload)]) + header + bytes([msg_id]) + payload
    return body + wire._crc16(body, cls.crc_extra).to_bytes(2, "little")


@st.composite
def well_framed(draw) -> bytes:
    msg_id = draw(st.sampled_from(_IDS))
    size = wire._BY_ID[msg_id].unpacker.size
    payload = draw(st.binary(min_size=size, max_size=size))
    return _frame(msg_id, payload, draw(st.binary(min_size=3, max_size=3)))


@st.composite
def mutated(draw) -> bytes:
    frame = bytearray(draw(well_framed()))
    kind = draw(st.integers(0, 3))
    if kind == 0:
        i = draw(st.integers(0, len(frame) - 1))
        frame[i] ^= 1 << draw(st.integers(0, 7))
    elif kind == 1:
        frame = frame[: draw(st.integers(0, len(frame) - 1))]
    elif kind == 2:
        frame += draw(st.binary(min_size=1, max_size=8))
    else:
        frame[draw(st.integers(0, len(frame) - 1))] = draw(st.integers(0, 255))
    return bytes(frame)


frames = st.one_of(well_framed(), mutated(), st.binary(max_size=40))

inputs_seen = 0
accepted = 0
_assembly = c_wire.Assembly()


def check_one(data: bytes) -> None:
    global inputs_seen, accepted
    inputs_seen += 1
    reason, msg = c_wire.decode(data)
    py_reason, py_field = wire.check(data)
    assert (reason, c_wire.field_name(msg)) == (int(py_reason), py_field), data.hex()
    if reason != 0:
        return
    accepted += 1
    assert c_wire.fields_of(msg) == wire.decode(data).fields
    again_reason, again = c_wire.encode(msg)
    assert again_reason == 0 and again == data, data.hex()
    if msg.msgId in _CFG_IDS:
        assert c_wire.LIB.pbWireConfigAddPart(ctypes.byref(_assembly), ctypes.byref(msg)) == 0
    elif msg.msgId == _COMMIT_ID:
        out = (ctypes.c_uint8 * 256)()
        crc = ctypes.c_uint32()
        c_wire.LIB.pbWireConfigCommit(
            ctypes.byref(_assembly), ctypes.addressof(msg.body), out, ctypes.byref(crc)
        )


def run(n_inputs: int) -> int:
    """Fuzz at least ``n_inputs`` frames; returns how many were checked."""
    c_wire.LIB.pbWireConfigReset(ctypes.byref(_assembly))

    @settings(
        max_examples=-(-n_inputs // BATCH),
        deadline=None,
        database=None,
        derandomize=True,
        suppress_health_check=list(HealthCheck),
    )
    @given(st.lists(frames, min_size=BATCH, max_size=BATCH))
    def batch(datas: list[bytes]) -> None:
        for data in datas:
            check_one(data)

    start = inputs_seen
    batch()
    # Null pointers are refused, not dereferenced.
    out = c_wire.WireMessage()
    assert c_wire.LIB.pbWireDecode(None, 8, ctypes.byref(out)) == wire.Reason.NULL
    assert c_wire.LIB.pbWireDecode(b"\xfe", 1, None) == wire.Reason.NULL
    return inputs_seen - start


if __name__ == "__main__":
    n = run(int(sys.argv[1]))
    print(f"fuzzed {n} inputs, {accepted} accepted")
