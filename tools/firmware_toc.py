#!/usr/bin/env python3
"""Take the param and log tables of a real Crazyflie 2.1 build with the app as data.

Usage:
    python3 tools/firmware_toc.py [--base CRAZYFLIE_BASE] [--elf cf2.elf] [--check]

Builds the firmware for the Crazyflie 2.1 (``cf2``) with app_phasebal, its
``app-config`` (Kalman estimator, PID controller) and the project's own
Makefile, exactly as a user does (``make CRAZYFLIE_BASE=... all``), in a copy
of ``firmware/`` and ``protocol/`` under a cache directory outside the
repository, then reads the built ELF's tables: the linker gathers every
compiled ``PARAM_GROUP_START``/``PARAM_ADD*`` and ``LOG_GROUP_START``/
``LOG_ADD*`` into the arrays between ``_param_start``/``_param_stop`` and
``_log_start``/``_log_stop``, in link order, and that order *is* the TOC
order a drone reports. Taking the tables from the build rather than grepping
the sources gives exactly what the build compiles (Kconfig, ``#ifdef``,
``LOG_ADD_DEBUG``), with the group markers the TOC CRC is chained over.

For each param it also records the value the firmware reports as its default
(``paramGetDefault``: the initial value in ``.data``, the constant in flash,
zero in ``.bss``); for each log variable its value at boot in the same way.

Writes ``ground/phasebal/sitl/firmware_toc.json`` (one table row per line).
``--check`` compares instead and exits 1 when the committed file is stale.
``--elf`` reads an ELF already built (no build). The firmware tree comes from
``--base`` or the environment variable ``CRAZYFLIE_BASE``; the build cache
from ``PHASEBAL_FIRMWARE_CACHE`` (default ``$XDG_CACHE_HOME/phasebal/firmware-toc``).
Exit status 2 with one line on a usage error (no firmware tree, build failure).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "ground/phasebal/sitl/firmware_toc.json"
APP_DIR = ROOT / "firmware/app_phasebal"

#: sizeof(struct param_s) and sizeof(struct log_s) on the Cortex-M4 (param.h, log.h).
PARAM_ENTRY = 20
LOG_ENTRY = 12
PARAM_GROUP = 0x80
LOG_GROUP = 0x80
LOG_BY_FUNCTION = 0x40
#: Bytes of a param value by the low two type bits (param_logic.c).
_PARAM_BYTES = {0: 1, 1: 2, 2: 4, 3: 8}
#: Params whose value the build stamps from the firmware tree's git state
#: (version.c): they differ from checkout to checkout, so they are not recorded.
VERSION_STAMPED = {"firmware.revision0", "firmware.revision1", "firmware.modified"}
#: Bytes of a log value by type code (log.h).
_LOG_BYTES = {1: 1, 2: 2, 3: 4, 4: 1, 5: 2, 6: 4, 7: 4, 8: 2}


class ToolError(Exception):
    """A user-facing failure: one line, exit status 2."""


# --- ELF ------------------------------------------------------------------------
class Elf32:
    """The few parts of a little-endian ELF32 image this tool needs."""

    def __init__(self, path: Path):
        self.raw = path.read_bytes()
        if self.raw[:4] != b"\x7fELF" or self.raw[4] != 1 or self.raw[5] != 1:
            raise ToolError(f"{path}: not a little-endian 32-bit ELF file")
        shoff, = struct.unpack_from("<I", self.raw, 0x20)
        shentsize, shnum, shstrndx = struct.unpack_from("<HHH", self.raw, 0x2E)
        self.sections = []
        for i in range(shnum):
            fields = struct.unpack_from("<IIIIIIIIII", self.raw, shoff + i * shentsize)
            self.sections.append(fields)
        strtab = self.sections[shstrndx]
        self.names = [self._cstr(strtab[4] + s[0]) for s in self.sections]
        self.symbols = self._symbols()

    def _cstr(self, offset: int) -> str:
        end = self.raw.index(b"\0", offset)
        return self.raw[offset:end].decode("ascii")

    def _symbols(self) -> dict[str, int]:
        out = {}
        for s in self.sections:
            if s[1] != 2:  # SHT_SYMTAB
                continue
            strtab = self.sections[s[6]]
            for off in range(s[4], s[4] + s[5], 16):
                name_off, value = struct.unpack_from("<II", self.raw, off)
                if name_off:
                    out[self._cstr(strtab[4] + name_off)] = value
        return out

    def read(self, address: int, size: int) -> bytes:
        """Bytes at ``address`` as the image holds them (initial values for RAM)."""
        for s in self.sections:
            sh_type, flags, addr, offset, sec_size = s[1], s[2], s[3], s[4], s[5]
            if flags & 2 and addr <= address and address + size <= addr + sec_size:
                if sh_type == 8:
                    return bytes(size)
                return self.raw[offset + address - addr:offset + address - addr + size]
        return bytes(size)

    def cstring(self, address: int) -> str:
        """NUL-terminated ASCII string at ``address``."""
        out = bytearray()
        while True:
            byte = self.read(address + len(out), 1)[0]
            if byte == 0:
                return out.decode("ascii")
            out.append(byte)


def read_tables(elf: Elf32) -> tuple[list[list], list[list]]:
    """The param and log tables of ``elf``, group markers included, in TOC order."""
    try:
        p0, p1 = elf.symbols["_param_start"], elf.symbols["_param_stop"]
        l0, l1 = elf.symbols["_log_start"], elf.symbols["_log_stop"]
    except KeyError as missing:
        raise ToolError(f"the ELF has no {missing} symbol: not a crazyflie-firmware "
                        "build") from None
    params = []
    group = ""
    for at in range(p0, p1, PARAM_ENTRY):
        ptype, ext, name, address, _callback, getter = struct.unpack(
            "<BBxxIIII", elf.read(at, PARAM_ENTRY))
        name_s = elf.cstring(name)
        if ptype & PARAM_GROUP:
            group = name_s
            params.append([ptype, ext, name_s, ""])
            continue
        size = _PARAM_BYTES[ptype & 0x03]
        # The default cflib reads back: a getter's value cannot be known
        # without running it ("getter"), else what paramGetDefault finds.
        if f"{group}.{name_s}" in VERSION_STAMPED:
            default = "stamp"
        else:
            default = "getter" if getter else elf.read(address, size).hex()
        params.append([ptype, ext, name_s, default])
    logs = []
    for at in range(l0, l1, LOG_ENTRY):
        ltype, name, address = struct.unpack("<BxxxII", elf.read(at, LOG_ENTRY))
        name_s = elf.cstring(name)
        if ltype & LOG_GROUP:
            logs.append([ltype, name_s, ""])
            continue
        size = _LOG_BYTES[ltype & 0x0F]
        # A by-function variable's address is a function: no value in the image.
        boot = "function" if ltype & LOG_BY_FUNCTION else elf.read(address, size).hex()
        logs.append([ltype, name_s, boot])
    return params, logs


def table_crc(rows: list[list], type_index: int, name_index: int) -> int:
    """The TOC CRC as paramLogicInit / logInit chain it over every table entry."""
    crc = 0
    for row in rows:
        crc = zlib.crc32(struct.pack("<IB", crc, row[type_index]) + row[name_index].encode())
    return crc


# --- build ----------------------------------------------------------------------
#: What the firmware build of the app reads (the cache key and the copied tree):
#: the app's Makefile, Kbuild, app-config and sources, and the protocol's C codec.
BUILD_INPUTS = ("firmware/app_phasebal/Makefile", "firmware/app_phasebal/Kbuild",
                "firmware/app_phasebal/app-config", "firmware/app_phasebal/src",
                "protocol/c", "protocol/generated/c")


def _source_files() -> list[Path]:
    files = []
    for name in BUILD_INPUTS:
        top = ROOT / name
        candidates = [top] if top.is_file() else sorted(top.rglob("*"))
        files += [path for path in candidates if path.is_file()]
    return files


def _firmware_id(base: Path) -> str:
    try:
        out = subprocess.run(["git", "-C", str(base), "describe", "--tags", "--always",
                              "--dirty"], capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def build_elf(base: Path, cache: Path) -> Path:
    """Build cf2.elf with the app in a cached copy of the sources; return its path."""
    if not (base / "tools/make/oot.mk").is_file():
        raise ToolError(f"{base} is not a crazyflie-firmware tree (no tools/make/oot.mk)")
    key = hashlib.sha256(_firmware_id(base).encode() + str(base.resolve()).encode())
    for path in _source_files():
        key.update(str(path.relative_to(ROOT)).encode() + b"\0" + path.read_bytes())
    work = cache / key.hexdigest()[:16]
    elf = work / "firmware/app_phasebal/build/cf2.elf"
    if elf.is_file():
        return elf
    shutil.rmtree(work, ignore_errors=True)
    for path in _source_files():
        dest = work / path.relative_to(ROOT)
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(path, dest)
    log = work / "build.log"
    print(f"building cf2 with the app in {work} (a few minutes; log: {log})", file=sys.stderr)
    app = work / "firmware/app_phasebal"
    # oot.mk takes the app directory from $(PWD), which a child process inherits.
    env = dict(os.environ, PWD=str(app))
    with log.open("w") as out:
        rc = subprocess.run(["make", f"CRAZYFLIE_BASE={base.resolve()}", "-j2", "all"],
                            cwd=app, env=env, stdout=out, stderr=subprocess.STDOUT).returncode
    if rc != 0 or not elf.is_file():
        tail = log.read_text(errors="replace").strip().splitlines()[-1:] or ["(no output)"]
        raise ToolError(f"the firmware build failed (exit {rc}): {tail[0]} (see {log})")
    return elf


# --- output ---------------------------------------------------------------------
def render(params: list[list], logs: list[list], firmware: str) -> str:
    """The data file's text: a header, then one table row per line (readable diffs)."""
    header = {
        "generator": "tools/firmware_toc.py (do not edit: regenerate)",
        "firmware": f"crazyflie-firmware {firmware}",
        "platform": "cf2 (Crazyflie 2.1), defconfig + firmware/app_phasebal/app-config",
        "param_count": sum(1 for r in params if not r[0] & PARAM_GROUP),
        "log_count": sum(1 for r in logs if not r[0] & LOG_GROUP),
        "param_crc": table_crc(params, 0, 2),
        "log_crc": table_crc(logs, 0, 1),
        "param_columns": ["type", "extended_type", "name", "default (hex, little-endian; "
                          "getter: computed; stamp: from the build's git state)"],
        "log_columns": ["type", "name", "value at boot (hex, little-endian)"],
    }
    lines = ["{"]
    for key, value in header.items():
        lines.append(f"  {json.dumps(key)}: {json.dumps(value)},")
    for key, rows in (("params", params), ("logs", logs)):
        lines.append(f"  {json.dumps(key)}: [")
        lines += [f"    {json.dumps(row)}," for row in rows[:-1]] + [f"    {json.dumps(rows[-1])}"]
        lines.append("  ]," if key == "params" else "  ]")
    lines.append("}")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Command line entry point (see the module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--base", type=Path, default=None,
                        help="crazyflie-firmware tree (default: $CRAZYFLIE_BASE)")
    parser.add_argument("--elf", type=Path, default=None, help="read this ELF, do not build")
    parser.add_argument("--out", type=Path, default=OUT)
    parser.add_argument("--check", action="store_true", help="fail if --out is stale")
    args = parser.parse_args(argv)
    try:
        base = args.base or (Path(os.environ["CRAZYFLIE_BASE"])
                             if os.environ.get("CRAZYFLIE_BASE") else None)
        if args.elf is not None:
            elf_path = args.elf
            firmware = _firmware_id(base) if base else "unknown"
        elif base is None:
            raise ToolError("no firmware tree: pass --base DIR or set CRAZYFLIE_BASE "
                            "to a crazyflie-firmware checkout")
        else:
            cache = Path(os.environ.get("PHASEBAL_FIRMWARE_CACHE") or
                         Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
                         / "phasebal/firmware-toc")
            elf_path = build_elf(base, cache)
            firmware = _firmware_id(base)
        if not elf_path.is_file():
            raise ToolError(f"{elf_path}: no such file")
        params, logs = read_tables(Elf32(elf_path))
    except ToolError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    text = render(params, logs, firmware)
    if args.check:
        if not args.out.is_file() or args.out.read_text() != text:
            print(f"{args.out.relative_to(ROOT) if args.out.is_relative_to(ROOT) else args.out}"
                  " is stale: run python3 tools/firmware_toc.py", file=sys.stderr)
            return 1
        print(f"{args.out.name} is up to date ({firmware})")
        return 0
    args.out.write_text(text)
    print(f"wrote {args.out} ({len(params)} param rows, {len(logs)} log rows, {firmware})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
