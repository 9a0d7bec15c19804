"""Link-level behaviour against virtual Crazyflies: MoCap poses in, emergency stop, flashing."""

from __future__ import annotations

import math
import struct
import time

import pytest
from conftest import mission_text, truth, virtual_swarm
from phasebal.cli import app
from phasebal.flight.flash import FlashError, flash
from phasebal.flight.link import connect_swarm, default_factory
from phasebal.flight.streams import PoseStream
from phasebal.flight.telemetry_log import TelemetryLog, start_logging
from phasebal.mocap import open_mocap
from typer.testing import CliRunner

#: Where the mock MoCap puts the drones (m): over a metre from their take-off pads.
MOCK = {"cf1": (0.5, 0.5, 0.0), "cf2": (-0.4, 1.0, 0.0), "cf3": (1.2, -0.3, 0.0)}


def test_that_the_mock_mocap_backend_streams_poses_the_estimates_follow(tmp_path):
    spec = "mock:" + ";".join(f"{n}({x},{y},{z},1,0,0,0)" for n, (x, y, z) in MOCK.items())
    with virtual_swarm(mission_text("circle_paper")) as (swarm, _), \
            open_mocap(spec, expected=list(MOCK)) as mocap:
        pads = {n: (t["x"], t["y"]) for n, t in zip(swarm.names, truth(swarm), strict=True)}
        links = connect_swarm([(n, u, n) for n, u in zip(swarm.names, swarm.uris, strict=True)],
                              default_factory(str(tmp_path / "cache")))
        log = TelemetryLog(swarm.names)
        for link in links.links:
            start_logging(link, log, 20)
        stream = PoseStream(mocap, links.links, 100.0)
        stream.start()
        try:
            time.sleep(1.5)
            for name, (x, y, z) in MOCK.items():
                _, pose = log.snapshot(name)
                est = (pose["stateEstimate.x"], pose["stateEstimate.y"], pose["stateEstimate.z"])
                assert math.dist(est, (x, y, z)) < 0.02, (name, est)
                assert math.dist(pads[name], (x, y)) > 1.0  # not what the simulation has
        finally:
            stream.stop()
            links.close()
    assert stream.sent > 3 * 100


def test_that_stop_sends_the_emergency_stop_to_every_drone():
    with virtual_swarm(mission_text("circle_paper")) as (swarm, _):
        args = ["stop"] + [a for u in swarm.uris for a in ("--uri", u)]
        result = CliRunner().invoke(app, args, catch_exceptions=False)
        assert result.exit_code == 0, result.output
        time.sleep(0.3)
        assert all(t["locked"] for t in truth(swarm))


class FakeBootloader:
    calls: list = []

    def __init__(self, uri):
        self.uri = uri

    def flash_full(self, **kwargs):
        FakeBootloader.calls.append((self.uri, kwargs))

    def close(self):
        pass


def test_that_flash_hands_the_binary_to_cflibs_bootloader(tmp_path):
    binary = tmp_path / "cf2.bin"
    # A minimal Crazyflie 2.x image: vector table (stack in RAM, Thumb handlers after 0x08004000).
    binary.write_bytes(struct.pack("<4I", 0x2001FFFF, 0x08004101, 0x08004201, 0x08004201)
                       + bytes(32 * 1024))
    uris = ["radio://0/80/2M/E7E7E7E701", "radio://0/80/2M/E7E7E7E702"]
    FakeBootloader.calls = []
    flash(binary, uris, bootloader_factory=FakeBootloader)
    assert [u for u, _ in FakeBootloader.calls] == uris
    kwargs = FakeBootloader.calls[0][1]
    assert kwargs["filename"] == str(binary) and kwargs["warm"] is True
    assert [(t.platform, t.target, t.type) for t in kwargs["targets"]] == [("cf2", "stm32", "fw")]


def test_that_flash_refuses_a_missing_binary_and_virtual_links(tmp_path):
    result = CliRunner().invoke(app, ["flash", str(tmp_path / "nope.bin"), "--uri",
                                      "radio://0/80/2M/E7E7E7E701"], catch_exceptions=False)
    assert result.exit_code == 2 and "does not exist" in result.output
    binary = tmp_path / "cf2.bin"
    binary.write_bytes(struct.pack("<4I", 0x2001FFFF, 0x08004101, 0x08004201, 0x08004201)
                       + bytes(32 * 1024))
    with pytest.raises(FlashError, match="only radio links"):
        flash(binary, ["udp://127.0.0.1:19850"], bootloader_factory=FakeBootloader)
