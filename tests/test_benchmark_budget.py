"""On-target budget of the control step, counted under QEMU (docs/BENCHMARKS.md).

Builds the C core for the Cortex-M4F with the firmware's flags, runs it on
QEMU's netduinoplus2 (STM32F405) with -icount shift=0 and counts executed
instructions with TIM2 (benchmarks/m4bench.py). Instruction counts under
icount are exact, so the budget is asserted, not just reported.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

import m4bench  # noqa: E402

MISSING = m4bench.missing_tools()
pytestmark = pytest.mark.skipif(
    bool(MISSING),
    reason=f"on-target benchmark needs {', '.join(MISSING)} "
    "(apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm)",
)


@pytest.fixture(scope="module")
def runs():
    """Two independent build-and-run passes."""
    return m4bench.measure(), m4bench.measure()


def test_that_timer2_counts_one_tick_per_instruction(runs):
    counts = runs[0].counts
    assert counts["calib/int_loop_1000"] == 2000
    assert counts["calib/int_loop_100000"] == 200000
    assert counts["calib/div_loop_1000"] == 3000  # instructions, not VDIV's 14 cycles


def test_that_instruction_counts_are_deterministic(runs):
    first, second = runs
    assert first.counts == second.counts
    assert first.steps() == second.steps()
    # and within one run: the same case measured twice
    c = first.counts
    assert c["circle/N=10/M=5/repeat/step:max"] == c["circle/N=10/M=5/step:max"]


def test_that_every_case_was_measured(runs):
    steps = runs[0].steps()
    for curve in ("circle", "ellipse"):
        for n in (3, 10, 50):
            assert f"{curve}/N={n}/M={n // 2}" in steps
            assert f"{curve}/N={n}/M=1" in steps


def test_that_the_phase_table_matches_the_elliptic_integral_baseline(runs):
    floats = runs[0].floats
    assert floats["ellipse/N=10/M=5/baseline_max_abs_dphase"] < 1e-5
    assert floats["ellipse/N=10/M=5/baseline_max_abs_du"] < 1e-4


def test_that_the_ellipse_step_for_ten_agents_fits_the_budget(runs):
    steps = runs[0].steps()
    count = steps[m4bench.BUDGET_KEY]
    assert count <= m4bench.BUDGET_INSTRUCTIONS, (
        f"{m4bench.BUDGET_KEY}: {count} instructions per step, budget "
        f"{m4bench.BUDGET_INSTRUCTIONS}; breakdown in docs/BENCHMARKS.md"
    )


def test_that_the_common_case_leaves_the_tube_guard_idle(runs):
    c = runs[0].counts
    assert c[f"{m4bench.BUDGET_KEY}/guarded"] == 0


def test_that_the_worst_case_step_fits_its_budget(runs):
    worst = runs[0].worst_steps()
    count = worst[m4bench.BUDGET_KEY]
    assert count <= m4bench.BUDGET_WORST_INSTRUCTIONS, (
        f"{m4bench.BUDGET_KEY}: {count} instructions per step with the tube guard bisecting, "
        f"budget {m4bench.BUDGET_WORST_INSTRUCTIONS}; breakdown in docs/BENCHMARKS.md"
    )


def test_that_the_worst_case_exercises_the_guard_on_every_pose(runs):
    # The figure is only a worst case if the guard refused the law's rate and bisected.
    c = runs[0].counts
    assert c[f"{m4bench.BUDGET_KEY}/worst/guarded"] == 16
    assert c[f"{m4bench.BUDGET_KEY}/worst/step:min"] > runs[0].steps()[m4bench.BUDGET_KEY]
