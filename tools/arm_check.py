#!/usr/bin/env python3
"""Compile drone C sources for the Crazyflie's Cortex-M4F and check their objects.

Usage: python tools/arm_check.py [-I DIR ...] [FILE.c ...]
With no files, checks the control core (firmware/app_phasebal/src core modules).

Each file is compiled with the firmware's own flags plus -Wextra, warnings as
errors; the undefined symbols of every object are then searched for
double-precision helpers (__aeabi_d*, __aeabi_f2d, ...) and double math
functions (sin, sqrt, ...): the M4F has a single-precision FPU only, so each
of those is a slow software call and a mistake in drone code. Finally every
function's stack frame (gcc -fstack-usage) must be static and at most
STACK_FRAME_LIMIT bytes: the app task has 600 words of stack (app-config), and
a law with its tables (2.7 KB) on it would overflow silently on the drone.
Exit status 0 when clean, 1 with the offending file and symbol otherwise.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "firmware/app_phasebal/src"

#: crazyflie-firmware's compiler flags for the Crazyflie 2.x (docs/FIRMWARE_FACTS.md), plus -Wextra.
FIRMWARE_FLAGS = [
    "-mcpu=cortex-m4",
    "-mthumb",
    "-mfloat-abi=hard",
    "-mfpu=fpv4-sp-d16",
    "-fno-math-errno",
    "-Os",
    "-Werror",
    "-Wall",
    "-Wextra",
    "-Wdouble-promotion",
    "-std=gnu11",
    "-ffunction-sections",
    "-fdata-sections",
]

_DOUBLE_MATH = (
    "sin cos tan asin acos atan atan2 sqrt exp log log10 pow floor ceil "
    "fabs fmod round trunc hypot sinh cosh tanh fmin fmax"
).split()
#: Largest stack frame (bytes) one drone function may have (the app task has 2,400 B).
STACK_FRAME_LIMIT = 512

FORBIDDEN = re.compile(
    r"^(__aeabi_d\w*|__aeabi_[fil]2d|__aeabi_ul2d|" + "|".join(_DOUBLE_MATH) + r")$"
)


def core_sources() -> list[Path]:
    """The control core's C files: the PHASEBAL_CORE_SOURCES list of CMakeLists.txt.

    The app's other files in src/ (RTOS glue, radio) need the firmware's
    headers; `make -C firmware/app_phasebal arm-check` checks them with those.
    """
    cmake = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"set\(PHASEBAL_CORE_SOURCES(.*?)\)", cmake, re.S)
    if not match:
        raise RuntimeError("CMakeLists.txt has no set(PHASEBAL_CORE_SOURCES ...) list")
    return [SRC / name for name in re.findall(r"/src/(\w+\.c)", match.group(1))]


def check(files: list[Path], includes: list[Path], gcc: str = "arm-none-eabi-gcc") -> list[str]:
    """Compile each file and return the problems found (empty when clean)."""
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        for source in files:
            obj = Path(tmp) / (source.stem + ".o")
            cmd = [
                gcc,
                *FIRMWARE_FLAGS,
                "-fstack-usage",
                *[f"-I{d}" for d in includes],
                "-c",
                str(source),
                "-o",
                str(obj),
            ]
            build = subprocess.run(cmd, capture_output=True, text=True)
            if build.returncode != 0:
                problems.append(f"{source}: does not compile for Cortex-M4F:\n{build.stderr}")
                continue
            for symbol in forbidden_references(obj):
                problems.append(
                    f"{source}: references {symbol} (double precision on a float-only FPU)"
                )
            problems.extend(_stack_problems(source, obj.with_suffix(".su")))
    return problems


def _stack_problems(source: Path, usage: Path) -> list[str]:
    """Functions of ``source`` whose frame is dynamic or above STACK_FRAME_LIMIT bytes."""
    problems = []
    for line in usage.read_text().splitlines():
        # "file.c:12:6:function\t<bytes>\t<static|dynamic|dynamic,bounded>"
        where, size, kind = line.rsplit("\t", 2)
        function = where.rsplit(":", 1)[-1]
        if kind != "static":
            problems.append(f"{source}: {function} has a {kind} stack frame (no VLAs or alloca)")
        elif int(size) > STACK_FRAME_LIMIT:
            problems.append(f"{source}: {function} needs {size} bytes of stack "
                            f"(limit {STACK_FRAME_LIMIT}): make the large object static")
    return problems


# ---- the real firmware image (cf2.elf of `make -C firmware/app_phasebal`) -------------------

#: crazyflie-firmware's param.h / log.h type codes, by the names the README uses.
PARAM_TYPES = {0x08: "uint8", 0x00: "int8", 0x09: "uint16", 0x01: "int16", 0x0A: "uint32",
               0x02: "int32", 0x06: "float"}
LOG_TYPES = {1: "uint8", 2: "uint16", 3: "uint32", 4: "int8", 5: "int16", 6: "int32",
             7: "float", 8: "fp16"}
PARAM_GROUP, PARAM_RONLY, PARAM_EXTENDED, PARAM_PERSISTENT_EXT = 0x80, 0x40, 0x10, 0x01


class Elf32:
    """Just enough of a little-endian ELF32 file: memory by address, symbols by name (nm)."""

    def __init__(self, path: Path, nm: str = "arm-none-eabi-nm"):
        import struct

        self.path = path
        self.data = path.read_bytes()
        if self.data[:4] != b"\x7fELF" or self.data[4] != 1 or self.data[5] != 1:
            raise ValueError(f"{path} is not a little-endian ELF32 file")
        shoff, = struct.unpack_from("<I", self.data, 0x20)
        shentsize, shnum = struct.unpack_from("<HH", self.data, 0x2E)
        self.sections = []
        for i in range(shnum):
            _, kind, _, addr, offset, size = struct.unpack_from("<6I", self.data,
                                                                 shoff + i * shentsize)
            if addr and kind != 8:  # SHT_NOBITS (.bss) has no bytes in the file
                self.sections.append((addr, offset, size))
        out = subprocess.run([nm, "-S", str(path)], capture_output=True, text=True,
                             check=True).stdout
        self.symbols: dict[str, tuple[int, int, str]] = {}
        for line in out.splitlines():
            parts = line.split()
            if len(parts) == 4:
                self.symbols[parts[3]] = (int(parts[0], 16), int(parts[1], 16), parts[2])

    def read(self, addr: int, size: int) -> bytes:
        """``size`` bytes of the image at ``addr``."""
        for start, offset, length in self.sections:
            if start <= addr and addr + size <= start + length:
                return self.data[offset + addr - start: offset + addr - start + size]
        raise ValueError(f"0x{addr:08x} is in no loaded section of {self.path}")

    def string(self, addr: int) -> str:
        """The NUL-terminated string at ``addr``."""
        for start, offset, length in self.sections:
            if start <= addr < start + length:
                raw = self.data[offset + addr - start: offset + length]
                return raw[: raw.index(b"\0")].decode("ascii")
        raise ValueError(f"0x{addr:08x} is in no loaded section of {self.path}")


def elf_params(elf: Elf32, group: str) -> dict[str, tuple[str, set[str]]]:
    """The param group's entries in the image: name -> (type, flags {"ronly", "persistent"})."""
    import struct

    addr, size, _ = elf.symbols[f"__params_{group}"]
    entries = {}
    for i in range(size // 20):  # struct param_s: type, extended_type, name, address, cb, getter
        kind, ext, name_ptr = struct.unpack_from("<BBxxI", elf.read(addr + 20 * i, 20))
        name = elf.string(name_ptr)
        if kind & PARAM_GROUP:
            continue
        flags = ({"ronly"} if kind & PARAM_RONLY else set()) | (
            {"persistent"} if kind & PARAM_EXTENDED and ext & PARAM_PERSISTENT_EXT else set())
        entries[name] = (PARAM_TYPES.get(kind & 0x0F, f"type 0x{kind:02x}"), flags)
    return entries


def elf_logs(elf: Elf32, group: str) -> dict[str, str]:
    """The log group's entries in the image: name -> type."""
    import struct

    addr, size, _ = elf.symbols[f"__logs_{group}"]
    entries = {}
    for i in range(size // 12):  # struct log_s: type, name, address
        kind, name_ptr = struct.unpack_from("<BxxxI", elf.read(addr + 12 * i, 12))
        if kind & PARAM_GROUP:  # LOG_GROUP is 0x80 too
            continue
        entries[elf.string(name_ptr)] = LOG_TYPES.get(kind & 0x0F, f"type {kind}")
    return entries


def forbidden_references(obj: Path) -> list[str]:
    """Double-precision helpers and double math functions that ``obj`` references."""
    nm = subprocess.run(["arm-none-eabi-nm", "-u", str(obj)], capture_output=True, text=True,
                        check=True)
    return [ln.split()[-1] for ln in nm.stdout.splitlines()
            if ln.split() and FORBIDDEN.match(ln.split()[-1])]


def main() -> int:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("-I", dest="includes", action="append", default=[], type=Path)
    parser.add_argument("files", nargs="*", type=Path)
    args = parser.parse_args()
    if shutil.which("arm-none-eabi-gcc") is None:
        print(
            "arm-none-eabi-gcc not found: install Debian's gcc-arm-none-eabi and "
            "libnewlib-arm-none-eabi",
            file=sys.stderr,
        )
        return 2
    files = args.files or core_sources()
    problems = check(files, [SRC, *args.includes])
    for problem in problems:
        print(problem, file=sys.stderr)
    if not problems:
        print(f"{len(files)} file(s) clean for Cortex-M4F: no warnings, no double precision, "
              f"stack frames <= {STACK_FRAME_LIMIT} B")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
