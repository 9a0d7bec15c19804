"""`phasebal flash`: finds the built cf2.bin, and flashes only a Crazyflie 2.x image."""

from __future__ import annotations

import json
import struct
import zipfile
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from phasebal.cli import app
from phasebal.flight import flash as flash_module
from phasebal.flight.flash import (
    CLOAD_FLASH_START,
    FlashError,
    check_binary,
    check_image,
    find_binary,
    flash,
)
from typer.testing import CliRunner

URI = "radio://0/80/2M/E7E7E7E701"


def image(size: int = 64 * 1024, sp: int = 0x2001FFFF, reset: int = CLOAD_FLASH_START + 0x101
          ) -> bytes:
    """A synthetic image with the vector table the firmware's FLASH_CLOAD.ld gives."""
    head = struct.pack("<4I", sp, reset, CLOAD_FLASH_START + 0x201, CLOAD_FLASH_START + 0x203)
    return head + bytes(size - len(head))


class Loader:
    calls: list[str] = []

    def __init__(self, uri):
        self.uri = uri

    def flash_full(self, **kwargs):
        Loader.calls.append(kwargs["filename"])


def refusal(tmp_path: Path, name: str, data: bytes) -> str:
    path = tmp_path / name
    path.write_bytes(data)
    Loader.calls = []
    with pytest.raises(FlashError) as err:
        flash(path, [URI], bootloader_factory=Loader)
    assert Loader.calls == [], "nothing reaches the bootloader"
    message = str(err.value)
    assert "\n" not in message
    result = CliRunner().invoke(app, ["flash", str(path), "--uri", URI])
    assert result.exit_code == 2 and "Traceback" not in result.output
    assert len([ln for ln in result.output.splitlines() if ln.strip()]) <= 2  # one line, wrapped
    return message


def test_that_an_elf_a_hex_file_and_text_are_refused_naming_what_they_are(tmp_path):
    elf = b"\x7fELF\x01\x01\x01" + bytes(70000)
    assert "ELF" in refusal(tmp_path, "cf2.bin", elf)
    assert "ELF" in refusal(tmp_path, "cf2.elf", elf)
    assert "hex" in refusal(tmp_path, "cf2.bin", b":020000040800F2\n" * 5000)
    assert "text" in refusal(tmp_path, "cf2.bin", b"# not firmware\n" * 5000)


def test_that_a_truncated_foreign_or_misplaced_image_is_refused(tmp_path):
    assert "B:" in refusal(tmp_path, "cf2.bin", image(4096))
    assert "vector table" in refusal(tmp_path, "cf2.bin", image(sp=0x08000000))
    assert "over the bootloader" in refusal(tmp_path, "cf2.bin", image(reset=0x08000101))
    assert "Thumb" in refusal(tmp_path, "cf2.bin", image(reset=CLOAD_FLASH_START + 0x100))
    assert "release zip" in refusal(tmp_path, "fw.zip", b"PK\x03\x04 not really")


@settings(max_examples=200, deadline=None)
@given(st.binary(min_size=0, max_size=4096))
def test_that_random_bytes_are_never_taken_for_an_image(data):
    with pytest.raises(FlashError):
        check_image(data.ljust(20000, b"\0"))


def test_that_a_release_zip_needs_a_cf2_stm32_image(tmp_path):
    good = tmp_path / "release.zip"
    with zipfile.ZipFile(good, "w") as z:
        z.writestr("manifest.json", json.dumps({"files": {"cf2-2026.08.bin": {
            "platform": "cf2", "target": "stm32", "type": "fw"}}}))
        z.writestr("cf2-2026.08.bin", image())
    check_binary(good)
    bad = tmp_path / "other.zip"
    with zipfile.ZipFile(bad, "w") as z:
        z.writestr("manifest.json", json.dumps({"files": {"tag.bin": {
            "platform": "tag", "target": "stm32", "type": "fw"}}}))
    with pytest.raises(FlashError, match="cf2"):
        check_binary(bad)


def test_that_a_good_image_reaches_the_bootloader(tmp_path):
    path = tmp_path / "cf2.bin"
    path.write_bytes(image())
    Loader.calls = []
    flash(path, [URI], bootloader_factory=Loader)
    assert Loader.calls == [str(path)]


def test_that_flash_without_a_file_finds_the_build_output_or_names_the_build_command(
        tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    # No checkout next to the package either: only the folders below count.
    monkeypatch.setattr(flash_module, "__file__", str(tmp_path / "a/b/c/flash.py"))
    with pytest.raises(FlashError) as err:
        find_binary()
    assert "make -C firmware/app_phasebal CRAZYFLIE_BASE=" in str(err.value)
    result = CliRunner().invoke(app, ["flash", "--uri", URI])
    assert result.exit_code == 2 and "make -C firmware/app_phasebal" in result.output
    built = tmp_path / "firmware/app_phasebal/build/cf2.bin"
    built.parent.mkdir(parents=True)
    built.write_bytes(image())
    assert find_binary() == built
    app_dir = built.parent.parent
    for name in ("Kbuild", "app-config"):
        (app_dir / name).write_text("")
    assert find_binary(app_dir) == built
