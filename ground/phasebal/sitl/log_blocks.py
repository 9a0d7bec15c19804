"""The log-block table of one virtual Crazyflie (firmware ``log.c``, CRTP port 5 ch 1-2).

A log block is a list of TOC variables, each fetched as a type of the
client's choice, sent every ``period_ms`` of simulated time as one data
packet ``[block_id, timestamp (3 bytes, ms, little-endian), values...]``.
Limits are the firmware's: 16 blocks, 128 variables in all, 26 bytes of
values per block. Return values are errno codes, as the drone answers them.
"""

from __future__ import annotations

import errno
import struct
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from .backend import LogSpec
from .crtp import LOG_TYPE_SIZE, convert_log_value

MAX_BLOCKS = 16
MAX_OPS = 128
#: Bytes of values in one block (30 minus id and 3-byte timestamp).
MAX_BLOCK_LEN = 26
#: TOC id that announces a raw memory address instead of a TOC variable.
_MEMORY_VARIABLE = 0xFFFF


@dataclass
class LogOp:
    """One variable of a block: TOC index and the type code it is fetched as."""

    index: int
    fetch_code: int


@dataclass
class LogBlock:
    """One log block; ``period_ms`` is None while stopped."""

    block_id: int
    owner: object
    ops: list[LogOp] = field(default_factory=list)
    period_ms: int | None = None
    next_due_ms: int = 0

    def length(self) -> int:
        """Bytes of values in one data packet."""
        return sum(LOG_TYPE_SIZE[op.fetch_code] for op in self.ops)


class LogBlockTable:
    """Blocks created by the client(s) of one drone, and when each is due."""

    def __init__(self, log_toc: Sequence[LogSpec]):
        self._toc = list(log_toc)
        self.blocks: dict[int, LogBlock] = {}
        #: Data packets that came due while the block was more than one period behind.
        self.skipped_periods = 0

    def _ops_in_use(self) -> int:
        return sum(len(b.ops) for b in self.blocks.values())

    def create(self, block_id: int, settings: bytes, owner: object) -> int:
        """CONTROL_CREATE_BLOCK_V2: new block ``block_id`` with ``settings``; errno."""
        if block_id in self.blocks:
            return errno.EEXIST
        if len(self.blocks) >= MAX_BLOCKS:
            return errno.ENOMEM
        self.blocks[block_id] = LogBlock(block_id=block_id, owner=owner)
        return self.append(block_id, settings)

    def append(self, block_id: int, settings: bytes) -> int:
        """CONTROL_APPEND_BLOCK_V2: add ``(fetch|storage<<4, id u16)`` triples; errno.

        As on the drone, variables before a failing one stay appended, and a
        trailing partial triple is ignored.
        """
        block = self.blocks.get(block_id)
        if block is None:
            return errno.ENOENT
        for offset in range(0, len(settings) - len(settings) % 3, 3):
            type_byte, index = struct.unpack_from("<BH", settings, offset)
            fetch_code = type_byte & 0x0F
            if fetch_code not in LOG_TYPE_SIZE:
                return errno.EINVAL
            if block.length() + LOG_TYPE_SIZE[fetch_code] > MAX_BLOCK_LEN:
                return errno.E2BIG
            if self._ops_in_use() >= MAX_OPS:
                return errno.ENOMEM
            if index == _MEMORY_VARIABLE or index >= len(self._toc):
                return errno.ENOENT
            block.ops.append(LogOp(index=index, fetch_code=fetch_code))
        return 0

    def delete(self, block_id: int) -> int:
        """CONTROL_DELETE_BLOCK; errno."""
        if self.blocks.pop(block_id, None) is None:
            return errno.ENOENT
        return 0

    def start(self, block_id: int, period_ms: int, now_ms: int) -> int:
        """CONTROL_START_BLOCK(_V2): send every ``period_ms`` (0 = once, now); errno."""
        block = self.blocks.get(block_id)
        if block is None:
            return errno.ENOENT
        block.period_ms = period_ms
        block.next_due_ms = now_ms + period_ms
        return 0

    def stop(self, block_id: int) -> int:
        """CONTROL_STOP_BLOCK; errno."""
        block = self.blocks.get(block_id)
        if block is None:
            return errno.ENOENT
        block.period_ms = None
        return 0

    def reset(self) -> None:
        """CONTROL_RESET, or link lost: delete every block."""
        self.blocks.clear()

    def drop_owner(self, owner: object) -> None:
        """Delete the blocks of a client whose link was lost (the firmware's logReset)."""
        for block_id in [b.block_id for b in self.blocks.values() if b.owner == owner]:
            del self.blocks[block_id]

    def take_due(self, now_ms: int) -> list[LogBlock]:
        """Blocks whose data packet is due at ``now_ms`` (simulated ms); reschedules them.

        A one-shot block (period 0) is due once and then stops. A block more
        than one period behind sends one packet and skips the rest rather
        than bursting.
        """
        due = []
        for block in self.blocks.values():
            if block.period_ms is None or block.next_due_ms > now_ms:
                continue
            due.append(block)
            if block.period_ms == 0:
                block.period_ms = None
                continue
            block.next_due_ms += block.period_ms
            if block.next_due_ms <= now_ms:
                behind = (now_ms - block.next_due_ms) // block.period_ms + 1
                self.skipped_periods += behind
                block.next_due_ms += behind * block.period_ms
        return due

    def data_payload(self, block: LogBlock, read_log: Callable[[int], bytes],
                     now_ms: int) -> bytes:
        """``[id, timestamp u24 (ms), values...]`` of ``block`` at ``now_ms``."""
        timestamp = now_ms & 0xFFFFFF
        payload = bytearray([block.block_id & 0xFF, timestamp & 0xFF, (timestamp >> 8) & 0xFF,
                             (timestamp >> 16) & 0xFF])
        for op in block.ops:
            payload += convert_log_value(read_log(op.index), self._toc[op.index].type,
                                         op.fetch_code)
        return bytes(payload)
