"""On-target cost of the C control core: Cortex-M4F build, run under QEMU.

Builds firmware/app_phasebal/src/*.c (in place, never copied) with the
firmware's compiler flags together with the bare-metal harness in
benchmarks/m4/, runs it on QEMU's netduinoplus2 (STM32F405) with
``-icount shift=0`` and parses the semihosted report. Under icount the
virtual clock advances 1 ns per instruction and QEMU's STM32 timers are
clocked at 1 GHz, so TIM2 (prescaler 0) counts executed instructions; the
harness checks this against known-length loops (``calib/*``).

Instructions are not cycles: VDIV/VSQRT take 14 cycles on a Cortex-M4F,
loads 2, taken branches 2-4, flash wait states more. Counts are exact and
deterministic, so they can be asserted; cycle estimates cannot.
"""

from __future__ import annotations

import os
import shutil
import struct
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import arm_check  # noqa: E402  (the one list of firmware flags and drone-code checks)

FIRMWARE_FLAGS = arm_check.FIRMWARE_FLAGS
CORE_SRC = ROOT / "firmware" / "app_phasebal" / "src"
HARNESS = ROOT / "benchmarks" / "m4"

CC = "arm-none-eabi-gcc"
SIZE = "arm-none-eabi-size"
QEMU = "qemu-system-arm"

LINK_FLAGS = ["-nostartfiles", "-Wl,--gc-sections", "--specs=nano.specs", "--specs=nosys.specs"]
QEMU_ARGS = [
    "-M", "netduinoplus2",
    "-nographic", "-monitor", "none", "-serial", "none",
    "-icount", "shift=0",
    "-semihosting-config", "enable=on,target=native",
]  # fmt: skip


BUDGET_KEY = "ellipse/N=10/M=5"
#: Common case: |e| well inside the tube (below 0.8 delta), where the tube guard has nothing to do.
BUDGET_INSTRUCTIONS = 1500
#: Worst case: the tube guard refuses the law's turn rate and bisects (|e| = 0.97 delta).
BUDGET_WORST_INSTRUCTIONS = 3000


class BenchmarkError(RuntimeError):
    """The build or the QEMU run failed; the message carries the tool output."""


def missing_tools() -> list[str]:
    """Names of the cross tools that are not on PATH."""
    return [t for t in (CC, SIZE, QEMU) if shutil.which(t) is None]


@dataclass
class M4Result:
    """Parsed report of one QEMU run."""

    counts: dict[str, int] = field(default_factory=dict)
    floats: dict[str, float] = field(default_factory=dict)
    sizes: dict[str, dict[str, int]] = field(default_factory=dict)
    raw: str = ""

    def steps(self) -> dict[str, int]:
        """Common-case instructions per control step (max over the poses), "<curve>/N=<n>/M=<m>"."""
        return {
            k[: -len("/step:max")]: v
            for k, v in self.counts.items()
            if k.endswith("/step:max") and k.count("/") == 3
        }

    def worst_steps(self) -> dict[str, int]:
        """Worst-case instructions per control step (the guard bisecting), same keys."""
        return {
            k[: -len("/worst/step:max")]: v
            for k, v in self.counts.items()
            if k.endswith("/worst/step:max")
        }


def _run(cmd: list[str], timeout: float) -> str:
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        raise BenchmarkError(
            f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stdout}{proc.stderr}"
        )
    return proc.stdout


def build(workdir: Path, src_dir: Path = CORE_SRC) -> tuple[Path, dict[str, dict[str, int]]]:
    """Compile core + harness, link the ELF; return it and the core objects' sizes (bytes)."""
    include = [f"-I{src_dir}", f"-I{HARNESS}"]
    objects = []
    core_objects = []
    core = [src_dir / p.name for p in arm_check.core_sources()]
    problems = arm_check.check(core, [src_dir])
    if problems:
        raise BenchmarkError("the core is not clean for Cortex-M4F: " + "; ".join(problems))
    for src in core + sorted(HARNESS.glob("*.c")):
        obj = workdir / f"{src.parent.name}_{src.stem}.o"
        _run([CC, *FIRMWARE_FLAGS, *include, "-c", str(src), "-o", str(obj)], 60)
        objects.append(obj)
        if src.parent == src_dir:
            core_objects.append(obj)
    elf = workdir / "phasebal_m4_bench.elf"
    _run(
        [CC, *FIRMWARE_FLAGS, *LINK_FLAGS, f"-T{HARNESS / 'link.ld'}", *map(str, objects),
         "-lm", "-o", str(elf)],
        60,
    )  # fmt: skip
    sizes = {}
    for line in _run([SIZE, *map(str, core_objects)], 30).splitlines()[1:]:
        text, data, bss, _dec, _hex, name = line.split()
        sizes[Path(name).stem.split("_", 1)[1] + ".c"] = {
            "text": int(text), "data": int(data), "bss": int(bss)
        }  # fmt: skip
    return elf, sizes


def run_qemu(elf: Path, timeout: float = 60.0) -> str:
    """Run the benchmark ELF under QEMU; return its semihosted output."""
    cmd = [QEMU, *QEMU_ARGS, "-kernel", str(elf)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    # QEMU writes the semihosting console to stderr.
    out = proc.stdout + proc.stderr
    if proc.returncode != 0 or "END" not in out.splitlines():
        raise BenchmarkError(f"benchmark exited {proc.returncode} before END:\n{out}")
    return out


def parse(text: str) -> M4Result:
    """Turn "COUNT key n" / "FLOAT key bits" lines into a result."""
    result = M4Result(raw=text)
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0] == "COUNT":
            result.counts[parts[1]] = int(parts[2])
        elif len(parts) == 3 and parts[0] == "FLOAT":
            result.floats[parts[1]] = struct.unpack("<f", struct.pack("<I", int(parts[2], 16)))[0]
        elif parts and parts[0] in ("ERROR", "FAULT"):
            raise BenchmarkError(f"benchmark reported: {line}\n{text}")
    return result


def measure(src_dir: Path = CORE_SRC, keep: Path | None = None) -> M4Result:
    """Build and run once; ``keep`` keeps the build products in that folder."""
    if keep is not None:
        keep.mkdir(parents=True, exist_ok=True)
        elf, sizes = build(keep, src_dir)
        result = parse(run_qemu(elf))
    else:
        with tempfile.TemporaryDirectory(prefix="phasebal-m4-") as tmp:
            elf, sizes = build(Path(tmp), src_dir)
            result = parse(run_qemu(elf))
    result.sizes = sizes
    return result


def calibration(result: M4Result) -> dict[str, float]:
    """What the calibration loops say about the counters (1.0 = one tick per instruction)."""
    c = result.counts
    return {
        "tim2_ticks_per_instruction_int_loop": c["calib/int_loop_100000"] / 200000,
        "tim2_ticks_per_instruction_vdiv_loop": c["calib/div_loop_1000"] / 3000,
        "systick_ticks_per_instruction": c["calib/systick_int_loop_100000"] / 200000,
        "dwt_cyccnt_delta_over_200000_instructions": c["calib/dwt_int_loop_100000"],
        "tim2_back_to_back_read_ticks": c["calib/c_read_overhead"],
    }


if __name__ == "__main__":
    res = measure(keep=Path(os.environ["KEEP"]) if "KEEP" in os.environ else None)
    for key, value in sorted(res.steps().items()):
        print(f"{key:24s} {value:7d}")
    print(calibration(res))
    print(res.sizes)
