"""The app built inside a real crazyflie-firmware tree, as firmware/app_phasebal/README.md says.

The tree is $CRAZYFLIE_BASE when set, else the one ../shared/tools/crazyflie-firmware.sh
(next to the repository) unpacks; without either the module is skipped, saying so.
The build runs once per session (about a minute on two cores for a first build).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
APP = ROOT / "firmware" / "app_phasebal"
TOOLS_SCRIPT = ROOT.parent / "shared" / "tools" / "crazyflie-firmware.sh"
sys.path.insert(0, str(ROOT / "tools"))
import arm_check  # noqa: E402


def _firmware_tree() -> Path | None:
    if os.environ.get("CRAZYFLIE_BASE"):
        return Path(os.environ["CRAZYFLIE_BASE"])
    if TOOLS_SCRIPT.is_file():
        out = subprocess.run(["bash", str(TOOLS_SCRIPT)], capture_output=True, text=True,
                             stdin=subprocess.DEVNULL, timeout=1800)
        if out.returncode == 0 and out.stdout.strip():
            return Path(out.stdout.strip().splitlines()[-1])
        pytest.fail(f"{TOOLS_SCRIPT} failed: {out.stderr[-2000:]}")
    return None


def _git_status() -> str | None:
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        return None
    return subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=ROOT,
                          capture_output=True, text=True, check=True).stdout


def _app_sources() -> list[str]:
    return subprocess.run(["make", "-s", "-C", str(APP), "sources"], capture_output=True,
                          text=True, check=True).stdout.split()


@pytest.fixture(scope="module")
def build():
    """Build from the repository root with `make -C`, the app's files recompiled."""
    if shutil.which("arm-none-eabi-gcc") is None:
        pytest.skip("arm-none-eabi-gcc not installed: the real firmware build was NOT checked")
    base = _firmware_tree()
    if base is None:
        reason = ("no crazyflie-firmware tree (set CRAZYFLIE_BASE, or provide "
                  f"{TOOLS_SCRIPT}): the app was NOT built inside the real firmware")
        warnings.warn(reason, stacklevel=1)
        pytest.skip(reason)
    before = _git_status()
    # Build products only (ignored): removing them makes this build compile every app file.
    for pattern in ("src/*.o", "src/.*.cmd", "src/*.su", "src/.*.d", "*.o", ".*.cmd"):
        for product in APP.glob(pattern):
            product.unlink()
    env = {k: v for k, v in os.environ.items() if k != "MAKEFLAGS"}
    env["PWD"] = str(ROOT)
    proc = subprocess.run(["make", "-C", "firmware/app_phasebal", f"CRAZYFLIE_BASE={base}",
                           "-j2"], cwd=ROOT, env=env, capture_output=True, text=True,
                          stdin=subprocess.DEVNULL, timeout=3600)
    return {"base": base, "proc": proc, "log": proc.stdout + proc.stderr, "before": before,
            "env": env}


def test_that_make_from_the_repository_root_builds_cf2_bin_without_asking(build):
    assert build["proc"].returncode == 0, build["log"][-6000:]
    assert (APP / "build" / "cf2.bin").stat().st_size > 100_000
    assert "(NEW)" not in build["log"], "a Kconfig question went unanswered in app-config"
    assert "Error in reading" not in build["log"]
    from phasebal.flight.flash import check_binary

    check_binary(APP / "build" / "cf2.bin")  # what `phasebal flash` takes


def test_that_every_app_file_compiled_warning_free(build):
    log = build["log"]
    for source in _app_sources():
        obj = APP / "src" / source.replace(".c", ".o")
        assert f"CC      {obj}" in log, f"{source} was not compiled by this build"
    app_lines = [ln for ln in log.splitlines() if str(APP) in ln and "warning" in ln.lower()]
    assert app_lines == []


def test_that_the_build_leaves_git_status_clean(build):
    if build["before"] is None:
        pytest.skip("not a git checkout: git status cannot be compared")
    assert _git_status() == build["before"]


def test_that_the_image_holds_appmain_and_the_documented_params_and_logs(build):
    elf = arm_check.Elf32(APP / "build" / "cf2.elf")
    assert elf.symbols["appMain"][2] == "T"
    readme = (APP / "README.md").read_text()
    rows = re.findall(r"^\| (log|param) \| `(\w+)` \| ([\w ,-]+?) \|", readme, re.M)
    doc_logs = {name: kind for what, name, kind in rows if what == "log"}
    doc_params = {}
    for what, name, kind in rows:
        if what == "param":
            base, *flags = [s.strip() for s in kind.split(",")]
            doc_params[name] = (base, {f.replace("read-only", "ronly") for f in flags})
    assert len(doc_logs) >= 10 and len(doc_params) >= 5
    assert arm_check.elf_logs(elf, "phasebal") == doc_logs
    assert arm_check.elf_params(elf, "phasebal") == doc_params
    for name in [*doc_logs, *doc_params]:  # the firmware asserts at boot past 24 characters
        assert len("phasebal" + name) <= 24, name


def test_that_no_app_object_references_a_double_precision_helper(build):
    assert build["proc"].returncode == 0
    found = {s: arm_check.forbidden_references(APP / "src" / s.replace(".c", ".o"))
             for s in _app_sources()}
    assert {s: refs for s, refs in found.items() if refs} == {}


def test_that_make_inside_the_app_folder_builds_the_same_image(build):
    assert build["proc"].returncode == 0
    env = dict(build["env"], PWD=str(APP))
    proc = subprocess.run(["make", f"CRAZYFLIE_BASE={build['base']}", "-j2"], cwd=APP, env=env,
                          capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=3600)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-4000:]
    assert "Build for the cf2 platform" in proc.stdout
    assert "arm-check" not in proc.stdout and "file(s) clean" not in proc.stdout
