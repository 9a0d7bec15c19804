"""One list of the app's sources (src/Kbuild) for every build: Kbuild, arm-check, host CMake;
the host platform's files are each built and named in the README."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
APP = ROOT / "firmware" / "app_phasebal"
LINE = re.compile(r"^obj-y\s*\+=\s*(\w+)\.o\s*$")

sys.path.insert(0, str(ROOT / "tools"))
import arm_check  # noqa: E402


def kbuild_sources() -> list[str]:
    lines = [ln for ln in (APP / "src/Kbuild").read_text().splitlines() if ln.startswith("obj-")]
    for ln in lines:
        assert LINE.match(ln), f"src/Kbuild: {ln!r} is not one `obj-y += NAME.o`"
    return [LINE.match(ln).group(1) + ".c" for ln in lines]


def test_that_kbuild_lists_every_c_file_of_src_once():
    listed = kbuild_sources()
    assert len(listed) == len(set(listed)), listed
    assert sorted(listed) == sorted(p.name for p in (APP / "src").glob("*.c"))


def test_that_arm_check_takes_the_kbuild_list():
    out = subprocess.run(["make", "-s", "-C", str(APP), "sources"], capture_output=True,
                         text=True, check=True).stdout
    assert out.split() == kbuild_sources()


def test_that_the_host_build_takes_the_kbuild_list_and_the_core_is_part_of_it():
    cmake = (APP / "host/CMakeLists.txt").read_text()
    assert "file(STRINGS ${APP_SRC}/Kbuild" in cmake
    # No hand-written second list of app sources next to it.
    assert not re.search(r"\$\{APP_SRC\}/\w+\.c", cmake)
    core = [p.name for p in arm_check.core_sources()]
    assert core and set(core) <= set(kbuild_sources())


def test_that_every_host_platform_file_is_built_and_in_the_readme_table():
    on_disk = sorted(p.name for p in (APP / "host/src").glob("*.c"))
    built = re.findall(r"/src/(host_\w+\.c)", (APP / "host/CMakeLists.txt").read_text())
    table = re.findall(r"^\| (host_\w+\.c) \|", (APP / "README.md").read_text(), re.MULTILINE)
    assert sorted(built) == on_disk, "host/CMakeLists.txt's HOST_SOURCES"
    assert sorted(table) == on_disk, "README.md's table of host/src files"
