"""The app's sources compile for the Cortex-M4F with the firmware's flags (one command)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

APP = Path(__file__).resolve().parents[2] / "firmware" / "app_phasebal"


@pytest.mark.skipif(
    shutil.which("arm-none-eabi-gcc") is None, reason="arm-none-eabi-gcc not installed"
)
def test_that_arm_check_passes_without_double_precision_helpers():
    proc = subprocess.run(["make", "-C", str(APP), "arm-check"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    sources = subprocess.run(["make", "-s", "-C", str(APP), "sources"], capture_output=True,
                             text=True, check=True).stdout.split()
    assert len(sources) >= 9
    assert f"{len(sources)} file(s) clean for Cortex-M4F" in proc.stdout
