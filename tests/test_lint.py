"""Cheap gates in the test run: ruff over the Python sources (config in pyproject.toml)."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.skipif(shutil.which("ruff") is None and sys.modules.get("ruff") is None,
                    reason="ruff is in the test extras")
def test_that_ruff_finds_nothing():
    ruff = shutil.which("ruff") or "ruff"
    result = subprocess.run([ruff, "check", "ground", "tests", "tools"], cwd=ROOT,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
