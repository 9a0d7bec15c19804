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

#: crazyflie-firmware's compiler flags for the Crazyflie 2.x (CRAZYFLIE.md), plus -Wextra.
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
            nm = subprocess.run(
                ["arm-none-eabi-nm", "-u", str(obj)], capture_output=True, text=True, check=True
            )
            for line in nm.stdout.split("\n"):
                symbol = line.split()[-1] if line.split() else ""
                if FORBIDDEN.match(symbol):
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
