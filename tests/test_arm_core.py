"""The control core builds for the Crazyflie's Cortex-M4F, warning-free and float-only."""

import importlib.util
import shutil
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("arm_check", ROOT / "tools/arm_check.py")
arm_check = importlib.util.module_from_spec(spec)
spec.loader.exec_module(arm_check)

pytestmark = pytest.mark.skipif(shutil.which("arm-none-eabi-gcc") is None,
                                reason="arm-none-eabi-gcc missing (tests/run installs it)")
SRC = ROOT / "firmware/app_phasebal/src"


def test_that_the_core_compiles_for_m4f_without_double_precision():
    core = arm_check.core_sources()
    assert {p.name for p in core} >= {"pb_math.c", "pb_status.c", "curve.c", "phase_law.c"}
    assert arm_check.check(core, [SRC]) == []


def test_that_the_check_catches_a_double_promotion_and_a_double_call(tmp_path):
    # The check itself must be able to fail.
    bad = tmp_path / "bad.c"
    bad.write_text(textwrap.dedent("""
        #include <math.h>
        float f(float x) { return (float)sin(x); }
    """))
    problems = arm_check.check([bad], [])
    assert any("sin" in p for p in problems)
    promoted = tmp_path / "promoted.c"
    promoted.write_text("float g(float x) { return x * 2.0; }\n")
    assert any("does not compile" in p for p in arm_check.check([promoted], []))


def test_that_the_check_catches_a_large_or_dynamic_stack_frame(tmp_path):
    big = tmp_path / "big.c"
    big.write_text("void fill(float* out);\nvoid f(void) { float t[200]; fill(t); }\n")
    assert any("bytes of stack" in p for p in arm_check.check([big], []))
    dynamic = tmp_path / "dynamic.c"
    dynamic.write_text("void fill(float* out);\nvoid g(int n) { float t[n]; fill(t); }\n")
    assert any("dynamic" in p for p in arm_check.check([dynamic], []))
