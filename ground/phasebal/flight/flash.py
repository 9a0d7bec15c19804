"""Flashing and stopping: cflib's bootloader, and an emergency stop without a full connect.

``phasebal flash [BINARY]`` writes ``cf2.bin`` (the STM32 firmware with
app_phasebal; by default the one the firmware build wrote) or a release
``.zip`` to each drone, after checking that it is a Crazyflie 2.x image, through
``cflib.bootloader.Bootloader`` (warm boot: the drone is reset into its
bootloader over the radio). ``phasebal stop`` opens each URI with the bare
link driver (no TOC download, so it takes milliseconds) and sends the
supervisor's emergency stop (CRTP protocol >= 12) and the legacy
localization one, three times each.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

#: CRTP supervisor port / command channel / emergency-stop command (cflib supervisor.py).
SUPERVISOR_PORT, SUPERVISOR_CH_COMMAND, CMD_EMERGENCY_STOP = 9, 1, 0x03
#: Legacy: localization port, generic channel, EMERGENCY_STOP type.
LOCALIZATION_PORT, LOCALIZATION_CH_GENERIC, LOC_EMERGENCY_STOP = 6, 1, 3


class FlashError(RuntimeError):
    """Flashing or stopping failed; the message names the drone and what to do."""


#: Where the firmware build writes its image, relative to the repository root.
BUILT_BINARY = Path("firmware/app_phasebal/build/cf2.bin")
#: The command that builds it (firmware/app_phasebal/README.md).
BUILD_COMMAND = ("make -C firmware/app_phasebal CRAZYFLIE_BASE=/path/to/crazyflie-firmware -j2 "
                 "(from the repository root)")

#: A Crazyflie 2.x image for the radio bootloader (STM32F405, crazyflie-firmware's
#: FLASH_CLOAD.ld): linked at 0x08004000, after the 16 KB bootloader, at most 1008 KB.
CLOAD_FLASH_START, CLOAD_FLASH_END = 0x0800_4000, 0x0810_0000
IMAGE_MIN_BYTES, IMAGE_MAX_BYTES = 16 * 1024, CLOAD_FLASH_END - CLOAD_FLASH_START
#: Where the initial stack pointer of the vector table may point: SRAM (128 KB) or CCM (64 KB).
STACK_REGIONS = ((0x2000_0000, 0x2002_0000), (0x1000_0000, 0x1001_0000))


def find_binary(start: Path | None = None) -> Path:
    """The cf2.bin the firmware build produced, or :class:`FlashError` naming the build command.

    Looks in the current folder's repository layout (``firmware/app_phasebal/build``),
    in ``build/`` when run inside the app folder, and next to this package's
    source checkout.
    """
    here = Path.cwd() if start is None else start
    candidates = [here / BUILT_BINARY]
    if (here / "Kbuild").is_file() and (here / "app-config").is_file():
        candidates.append(here / "build" / "cf2.bin")
    checkout = Path(__file__).resolve().parents[3]
    if (checkout / "firmware" / "app_phasebal" / "Makefile").is_file():
        candidates.append(checkout / BUILT_BINARY)
    for candidate in dict.fromkeys(candidates):
        if candidate.is_file():
            return candidate
    looked = ", ".join(str(c) for c in dict.fromkeys(candidates))
    raise FlashError(f"no built firmware found (looked for {looked}): build it with "
                     f"{BUILD_COMMAND}, or give the file: phasebal flash PATH/cf2.bin")


def _describe_non_image(head: bytes) -> str | None:
    """What a file that is not a raw firmware image is, from its first bytes."""
    if head.startswith(b"\x7fELF"):
        return ("an ELF file (the linker's output, with debug information): flash the raw "
                "image cf2.bin that the build writes beside cf2.elf")
    if head[:1] == b":" and all(32 <= c < 127 or c in (10, 13) for c in head[:64]):
        return "an Intel hex file: flash the raw image cf2.bin that the build writes beside it"
    if head.startswith(b"PK\x03\x04"):
        return "a zip archive: name it .zip if it is a Crazyflie release"
    if head[:64].isascii() and head[:64].strip() and all(
            32 <= c < 127 or c in (9, 10, 13) for c in head[:64]):
        return "a text file"
    return None


def check_image(data: bytes, name: str = "image") -> None:
    """Refuse bytes that are not a Crazyflie 2.x firmware image for the radio bootloader."""
    what = _describe_non_image(data[:64])
    if what is not None:
        raise FlashError(f"{name} is {what}, not a Crazyflie 2.x firmware image")
    if not IMAGE_MIN_BYTES <= len(data) <= IMAGE_MAX_BYTES:
        raise FlashError(f"{name} is {len(data):,} B: a Crazyflie 2.x firmware image is "
                         f"{IMAGE_MIN_BYTES:,} to {IMAGE_MAX_BYTES:,} B (rebuild it)")
    import struct

    sp, reset, nmi, hard_fault = struct.unpack_from("<4I", data)
    if not any(lo < sp <= hi for lo, hi in STACK_REGIONS):
        raise FlashError(f"{name} does not start with an STM32 vector table (initial stack "
                         f"pointer 0x{sp:08x} is not in RAM): not a Crazyflie 2.x firmware image")
    for vector, value in (("reset", reset), ("NMI", nmi), ("hard-fault", hard_fault)):
        if not (value & 1 and CLOAD_FLASH_START <= value - 1 < CLOAD_FLASH_START + len(data)):
            if value & 1 and 0x0800_0000 <= value < CLOAD_FLASH_START:
                raise FlashError(f"{name} is linked at 0x08000000, over the bootloader: build "
                                 "it for the radio bootloader (CLOAD=1, the default)")
            raise FlashError(f"{name}: its {vector} vector 0x{value:08x} is not a Thumb address "
                             f"inside the image at 0x{CLOAD_FLASH_START:08x}: not a Crazyflie "
                             "2.x firmware image")


def check_release(binary: Path) -> None:
    """Refuse a .zip that is not a Crazyflie release (manifest.json with a cf2 stm32 image)."""
    import json
    import zipfile

    try:
        with zipfile.ZipFile(binary) as archive:
            manifest = json.loads(archive.read("manifest.json"))
            files = manifest.get("files", {})
            stm32 = [f for f, v in files.items()
                     if isinstance(v, dict) and v.get("platform") == "cf2"
                     and v.get("target") == "stm32" and v.get("type") == "fw"]
            if not stm32:
                raise FlashError(f"{binary} is a zip without a Crazyflie 2.x (cf2) STM32 "
                                 "firmware in its manifest.json")
            check_image(archive.read(stm32[0]), f"{binary}:{stm32[0]}")
    except (zipfile.BadZipFile, KeyError, ValueError, AttributeError) as err:
        raise FlashError(f"{binary} is not a Crazyflie release zip ({err})") from None


def check_binary(binary: Path) -> None:
    """Refuse a file that cannot be what cflib's bootloader flashes to a Crazyflie 2.x."""
    if not binary.is_file():
        raise FlashError(f"firmware file {binary} does not exist: build it with "
                         f"{BUILD_COMMAND} (it writes {BUILT_BINARY})")
    if binary.suffix == ".zip":
        check_release(binary)
        return
    data = binary.read_bytes()
    if binary.suffix != ".bin":
        what = _describe_non_image(data[:64])
        kind = f"is {what}" if what else "is neither a .bin image (cf2.bin) nor a release .zip"
        raise FlashError(f"{binary} {kind}")
    check_image(data, str(binary))


def stale_sources(binary: Path) -> list[Path]:
    """App sources newer than ``binary`` when it is the app's own build output (else [])."""
    build = binary.resolve().parent
    app = build.parent
    if build.name != "build" or not (app / "src" / "Kbuild").is_file():
        return []
    built = binary.stat().st_mtime
    sources = [*app.glob("src/*.[ch]"), app / "app-config", *app.glob("../../protocol/c/*.[ch]")]
    return sorted(p for p in sources if p.is_file() and p.stat().st_mtime > built)


def flash(binary: Path, uris: Sequence[str],
          bootloader_factory: Callable[[str], Any] | None = None,
          progress: Callable[[str, str, int], None] | None = None) -> None:
    """Flash ``binary`` to every radio URI in turn; raises :class:`FlashError`."""
    check_binary(binary)
    not_radio = [u for u in uris if not u.startswith("radio://")]
    if not_radio:
        raise FlashError(f"only radio links reach a bootloader: {', '.join(not_radio)} "
                         "(virtual Crazyflies cannot be flashed; rebuild the library instead)")
    if bootloader_factory is None:
        import cflib.crtp
        from cflib.bootloader import Bootloader

        cflib.crtp.init_drivers()
        bootloader_factory = Bootloader
    targets = None
    if binary.suffix == ".bin":
        from cflib.bootloader import Target

        targets = [Target("cf2", "stm32", "fw", [], [])]
    for uri in uris:
        loader = bootloader_factory(uri)
        try:
            loader.flash_full(
                cf=None, filename=str(binary), warm=True, targets=targets,
                progress_cb=(lambda msg, pct, uri=uri: progress(uri, msg, pct))
                if progress else None)
        except Exception as err:  # noqa: BLE001 - cflib raises bare Exception
            raise FlashError(f"{uri}: flashing failed: {err}. Check that the drone is on and "
                             "in range, or start it in bootloader mode (hold the power "
                             "button) and retry") from None
        finally:
            close = getattr(loader, "close", None)
            if close is not None:
                close()


def emergency_stop(uris: Sequence[str],
                   driver_factory: Callable[[str], Any] | None = None) -> list[str]:
    """Send the emergency stop to every URI; returns the URIs that could not be opened."""
    import time

    from cflib.crtp.crtpstack import CRTPPacket

    if driver_factory is None:
        import cflib.crtp

        cflib.crtp.init_drivers()
        driver_factory = cflib.crtp.get_link_driver
    failed = []
    drivers = []
    for uri in uris:
        try:
            driver = driver_factory(uri)
        except Exception:  # noqa: BLE001
            driver = None
        if driver is None:
            failed.append(uri)
        else:
            drivers.append(driver)
    for _ in range(3):
        for driver in drivers:
            for port, channel, data in ((SUPERVISOR_PORT, SUPERVISOR_CH_COMMAND,
                                         bytes([CMD_EMERGENCY_STOP])),
                                        (LOCALIZATION_PORT, LOCALIZATION_CH_GENERIC,
                                         bytes([LOC_EMERGENCY_STOP]))):
                pk = CRTPPacket()
                pk.set_header(port, channel)
                pk.data = data
                driver.send_packet(pk)
        time.sleep(0.05)
    for driver in drivers:
        driver.close()
    return failed
