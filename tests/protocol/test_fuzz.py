"""Fuzzing of the C decoders: in-process, and under ASan + UBSan in a subprocess."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import wire_fuzz

REPO = Path(__file__).resolve().parents[2]
SANITIZED_INPUTS = 100_000
SOURCES = [REPO / "protocol" / "c" / "pb_wire.c", REPO / "protocol" / "c" / "pb_wire_host_abi.c"]
INCLUDES = [
    REPO / "protocol" / "c",
    REPO / "protocol" / "generated" / "c",
    REPO / "firmware" / "app_phasebal" / "src",
]


def _sanitizer_runtime() -> str | None:
    """Path of gcc's libasan.so, or None if gcc or the runtime is missing."""
    if shutil.which("gcc") is None:
        return None
    path = subprocess.run(
        ["gcc", "-print-file-name=libasan.so"], capture_output=True, text=True
    ).stdout.strip()
    return path if os.path.isabs(path) and os.path.exists(path) else None


ASAN = _sanitizer_runtime()


def test_that_the_c_decoders_agree_with_python_on_fuzzed_frames():
    # The full count runs under the sanitizers; without them it runs here.
    n = 10_000 if ASAN else SANITIZED_INPUTS
    assert wire_fuzz.run(n) >= n


@pytest.mark.skipif(ASAN is None, reason="gcc with libasan is needed for the sanitizer build")
def test_that_fuzzed_frames_cause_no_sanitizer_report(tmp_path):
    lib = tmp_path / "libphasebal_protocol_asan.so"
    cmd = [
        "gcc",
        "-std=c11",
        "-shared",
        "-fPIC",
        "-O1",
        "-g",
        "-fno-omit-frame-pointer",
        "-fsanitize=address,undefined",
        "-fno-sanitize-recover=all",
        "-Wall",
        "-Wextra",
        "-Wdouble-promotion",
        "-Werror",
        *[f"-I{p}" for p in INCLUDES],
        *map(str, SOURCES),
        "-o",
        str(lib),
    ]
    subprocess.run(cmd, check=True)
    env = dict(os.environ)
    env.update(
        PB_WIRE_LIB=str(lib),
        LD_PRELOAD=ASAN,
        ASAN_OPTIONS="detect_leaks=0:abort_on_error=1",  # the interpreter itself is not leak-clean
        UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1",
        PYTHONPATH=os.pathsep.join(
            [str(Path(__file__).parent), str(REPO / "ground"), env.get("PYTHONPATH", "")]
        ),
    )
    # Import the installed package when there is one (CI), the tree otherwise.
    import phasebal

    env["PYTHONPATH"] = os.pathsep.join(
        [str(Path(phasebal.__file__).parents[1]), env["PYTHONPATH"]]
    )
    done = subprocess.run(
        [sys.executable, str(Path(wire_fuzz.__file__)), str(SANITIZED_INPUTS)],
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    report = done.stdout + done.stderr
    assert done.returncode == 0, report[-4000:]
    assert "AddressSanitizer" not in report and "runtime error" not in report, report[-4000:]
    count = int(done.stdout.split("fuzzed ")[1].split()[0])
    assert count >= SANITIZED_INPUTS
