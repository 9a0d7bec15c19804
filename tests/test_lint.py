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


def test_that_every_test_is_named_as_a_sentence_in_one_style():
    """``test_that_<what holds>`` in snake case (ruff's N802 checks the case)."""
    import ast

    odd = []
    for path in sorted((ROOT / "tests").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) \
                    and node.name.startswith("test") and not node.name.startswith("test_that_"):
                odd.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}")
    assert not odd, "name tests test_that_...:\n" + "\n".join(odd)
