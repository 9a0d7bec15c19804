"""Flashing and stopping: cflib's bootloader, and an emergency stop without a full connect.

``phasebal flash BINARY`` writes ``cf2.bin`` (the STM32 firmware with
app_phasebal) or a release ``.zip`` to each drone through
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


def check_binary(binary: Path) -> None:
    """Refuse a firmware file that cannot be what cflib's bootloader flashes."""
    if not binary.is_file():
        raise FlashError(f"firmware file {binary} does not exist: build it with "
                         "make -C firmware/app_phasebal (it writes build/cf2.bin)")
    if binary.suffix not in (".bin", ".zip"):
        raise FlashError(f"{binary} is neither a .bin (cf2.bin) nor a release .zip")
    if binary.stat().st_size == 0:
        raise FlashError(f"{binary} is empty")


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
