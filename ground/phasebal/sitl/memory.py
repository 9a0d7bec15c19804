"""The memory subsystem of a virtual Crazyflie 2.1 (firmware ``mem.c``, ``crtp_mem.c``).

A bare Crazyflie 2.1 (no deck) registers, in this order, the memories cflib
lists with ``cf.mem.get_mems``:

====  =====  ==========================  ==========================================
 id   type   what                        here
====  =====  ==========================  ==========================================
 0    0x00   EEPROM (8191 B, I2C)        the config block (radio channel, speed,
                                         address) then erased bytes; writes stick
 1    0x12   trajectory memory (4 KB)    the host's high-level planner reads it
 2    0x15   memory tester (4 KB)        reads give ``addr & 0xff``; writes are
                                         checked, mismatches counted in
                                         ``memTst.errCntW`` (reset by
                                         ``memTst.resetW``)
 3    0x19   deck memory                 version 3, no deck
 4    0x20   deck-controller DFU         version 1, no deck controller
====  =====  ==========================  ==========================================

(The EEPROM registers during system init and the trajectory memory during
the commander's, before ``memInit`` registers the tester and the deck core
its two.) No one-wire memory: a bare drone has no deck, so cflib's list of
one-wire memories is empty. A read or write a memory refuses is answered
with ``EIO``, as the firmware does.
"""

from __future__ import annotations

import struct
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

MEM_TYPE_EEPROM = 0x00
MEM_TYPE_TRAJ = 0x12
MEM_TYPE_TESTER = 0x15
MEM_TYPE_DECK_MEM = 0x19
MEM_TYPE_DECKCTRL_DFU = 0x20
#: Bytes of serial number in a memory info answer (the firmware pads to 8).
SERIAL_LENGTH = 8


class Memory(Protocol):
    """One registered memory: ``read`` / ``write`` return None / False when refused."""

    type: int
    size: int

    def read(self, address: int, length: int) -> bytes | None:
        """``length`` bytes at ``address``, or None (answered with EIO)."""
        ...

    def write(self, address: int, data: bytes) -> bool:
        """Write ``data`` at ``address``; False is answered with EIO."""
        ...


@dataclass
class EepromMemory:
    """The 8 KB I2C EEPROM, holding the config block (``configblockeeprom.c``, version 1)."""

    radio_address: int
    radio_channel: int = 80
    radio_speed: int = 2  # 2 Mbit/s
    type: int = MEM_TYPE_EEPROM
    size: int = 0x1FFF
    contents: bytearray = field(default_factory=bytearray)

    def __post_init__(self) -> None:
        block = struct.pack("<IBBBffBI", 0x43427830, 1, self.radio_channel, self.radio_speed,
                            0.0, 0.0, (self.radio_address >> 32) & 0xFF,
                            self.radio_address & 0xFFFFFFFF)
        block += bytes([sum(block) & 0xFF])
        self.contents = bytearray(block + b"\xff" * (self.size - len(block)))

    def read(self, address: int, length: int) -> bytes | None:
        """Bytes of the EEPROM; None past its end."""
        if address + length > self.size:
            return None
        return bytes(self.contents[address:address + length])

    def write(self, address: int, data: bytes) -> bool:
        """Store ``data`` (the radio settings of a virtual drone do not change with it)."""
        if address + len(data) > self.size:
            return False
        self.contents[address:address + len(data)] = data
        return True


@dataclass
class TrajectoryMemory:
    """The high-level commander's trajectory memory, held by the host platform."""

    read_fn: Callable[[int, int], bytes | None]
    write_fn: Callable[[int, bytes], bool]
    type: int = MEM_TYPE_TRAJ
    size: int = 4096

    def read(self, address: int, length: int) -> bytes | None:
        """Bytes of the trajectory memory; None out of range."""
        return self.read_fn(address, length)

    def write(self, address: int, data: bytes) -> bool:
        """Write trajectory data; False out of range."""
        return self.write_fn(address, data)


@dataclass
class MemoryTester:
    """The firmware's memory tester (``mem.c``): known data out, checked data in."""

    take_reset_flag: Callable[[], bool]
    type: int = MEM_TYPE_TESTER
    size: int = 0x1000
    #: Writes whose data did not match (``memTst.errCntW``).
    write_errors: int = 0

    def read(self, address: int, length: int) -> bytes | None:
        """Byte at each address: its low 8 bits."""
        return bytes((address + i) & 0xFF for i in range(length))

    def write(self, address: int, data: bytes) -> bool:
        """Check each byte is ``addr & 0xff``; count the first mismatch of a write."""
        if self.take_reset_flag():
            self.write_errors = 0
        if any(byte != (address + i) & 0xFF for i, byte in enumerate(data)):
            self.write_errors += 1
        return True


@dataclass
class DeckMemory:
    """The deck memory (``deck_memory.c``) of a drone with no deck: the info section only."""

    type: int = MEM_TYPE_DECK_MEM
    size: int = 0x10000000 * 5  # DECK_MEM_MAX_SIZE * (DECK_MAX_COUNT + 1)

    def read(self, address: int, length: int) -> bytes | None:
        """Version 3 at address 0, zeros for the rest of the info section; no deck sections."""
        if address >= 0x10000000:
            return None
        return bytes([3 if address + i == 0 else 0 for i in range(length)])

    def write(self, address: int, data: bytes) -> bool:
        """Commands to no deck are accepted and do nothing; deck sections refuse."""
        return address < 0x10000000


@dataclass
class DeckCtrlDfuMemory:
    """The deck-controller firmware-update memory (``deckctrl_dfu_memory.c``), no controller."""

    type: int = MEM_TYPE_DECKCTRL_DFU
    size: int = 0x10000 + 0x8000

    def read(self, address: int, length: int) -> bytes | None:
        """Version 1, no deck controller, DFU possible (status 2); no device to read beyond."""
        if address >= 0x10000:
            return None
        info = {0: 1, 1: 0, 2: 0x02}
        return bytes(info.get(address + i, 0) for i in range(length))

    def write(self, address: int, data: bytes) -> bool:
        """Mode commands are taken (no device acts on them); both modes at once are refused."""
        if address >= 0x10000:
            return False
        command_at = 3 - address
        if 0 <= command_at < len(data) and data[command_at] & 0x03 == 0x03:
            return False
        return True
