"""Cheap gates in the test run: ruff and mypy over the Python sources (config in pyproject.toml),
one test-name style, docs that stand on their own."""

import importlib.util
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


@pytest.mark.skipif(importlib.util.find_spec("mypy") is None, reason="mypy is in the test extras")
def test_that_mypy_finds_nothing_in_the_ground_package():
    """The configuration ([tool.mypy]) names the files; untyped libraries are listed there."""
    result = subprocess.run([sys.executable, "-m", "mypy"], cwd=ROOT, capture_output=True,
                            text=True)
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


#: Text no tracked file may hold: the docs stand on their own (the design notes outside the
#: repository are no user's to read) and speak to users, not to the project's own planning.
OUTSIDE_REFERENCES = {
    r"\.\./shared": "a path outside the repository",
    r"\b(?:MATH|CRAZYFLIE|STYLE)\.md\b": "a design note outside the repository "
                                          "(docs/FORMULAS.md, docs/FIRMWARE_FACTS.md, "
                                          "docs/ARCHITECTURE.md say it in the repository)",
    r"\bissues?\s+#?\d+": "an issue number",
    r"\blater\s+issues?\b": "the project's planning",
    r"\bformer\s+bare-law\b": "the project's history",
}


def tracked_text_files() -> list[Path]:
    try:
        names = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                               check=True).stdout.decode().split("\0")
        files = [ROOT / n for n in names if n]
    except (OSError, subprocess.CalledProcessError):  # not a git checkout (an sdist)
        files = [p for p in ROOT.rglob("*") if p.is_file() and ".git" not in p.parts]
    return [p for p in files if p.is_file() and b"\0" not in p.read_bytes()[:4096]]


def test_that_nothing_sends_the_reader_outside_the_repository():
    """Tests and CI may call the machine's firmware tools script; nothing else looks outside."""
    import re

    found = []
    for path in tracked_text_files():
        rel = path.relative_to(ROOT).as_posix()
        text = path.read_text(encoding="utf-8", errors="replace")
        for pattern, what in OUTSIDE_REFERENCES.items():
            for m in re.finditer(pattern, text, re.IGNORECASE):
                uses_tools = text.startswith("/tools/", m.end()) and rel.startswith(
                    ("tests/", ".ci/"))
                if not uses_tools:
                    line = text.count("\n", 0, m.start()) + 1
                    found.append(f"{rel}:{line}: {m.group(0)!r} ({what})")
    assert not found, "\n".join(found)
