"""Unmodified cflib 0.1.34 against virtual Crazyflies over UDP."""

from __future__ import annotations

import contextlib
import itertools
import math
import os
import signal
import subprocess
import sys
import threading
import time

import cflib.crtp
import pytest
from cflib.crazyflie.log import LogConfig
from cflib.crazyflie.swarm import CachedCfFactory, Swarm
from cflib.crazyflie.syncLogger import SyncLogger
from phasebal.sitl import DEFAULT_BASE_PORT, PortInUseError, serve
from phasebal.sitl.kinematic import KinematicCrazyflie
from sitl_helpers import CONNECT_TIMEOUT_S, backend_state, connected, free_base_port, wait_until


def test_that_cflib_scan_finds_the_drones_on_the_scan_ports():
    try:
        server = serve([KinematicCrazyflie(i) for i in range(3)], base_port=DEFAULT_BASE_PORT)
    except PortInUseError as error:
        pytest.skip(f"scan ports busy: {error}")
    with server:
        found = [uri for uri, _ in cflib.crtp.scan_interfaces()]
        assert set(server.uris) <= set(found)
        assert server.uris == [f"udp://127.0.0.1:{19850 + i}" for i in range(3)]


@pytest.mark.parametrize("drones", [3], indirect=True)
def test_that_sync_crazyflie_connects_to_three_drones_at_once(drones):
    with contextlib.ExitStack() as stack:
        links = [stack.enter_context(connected(uri)) for uri in drones.uris]
        assert [scf.cf.platform.get_protocol_version() for scf in links] == [12, 12, 12]
        assert all(scf.cf.param.get_value("locSrv.extPosStdDev").startswith("0.0099")
                   for scf in links)


def _open_swarm(swarm: Swarm) -> None:
    opener = threading.Thread(target=swarm.open_links, daemon=True)
    opener.start()
    opener.join(CONNECT_TIMEOUT_S * 2)
    assert not opener.is_alive(), "cflib Swarm did not connect in time"


@pytest.mark.parametrize("drones", [10], indirect=True)
def test_that_a_swarm_of_ten_sets_parameters_in_parallel_and_reads_them_back(drones, tmp_path):
    swarm = Swarm(drones.uris, factory=CachedCfFactory(rw_cache=str(tmp_path)))
    _open_swarm(swarm)
    try:
        def configure(scf, estimator, std_dev):
            scf.cf.param.set_value("stabilizer.estimator", estimator)
            scf.cf.param.set_value("locSrv.extPosStdDev", std_dev)
            assert wait_until(lambda: scf.cf.param.get_value("stabilizer.estimator")
                              == str(estimator))
            assert wait_until(lambda: abs(float(scf.cf.param.get_value("locSrv.extPosStdDev"))
                                          - std_dev) < 1e-6)

        args = {uri: [2, 0.001 * (i + 1)] for i, uri in enumerate(drones.uris)}
        swarm.parallel_safe(configure, args_dict=args)
        for i, backend in enumerate(drones.backends):
            assert backend.param("stabilizer.estimator") == 2
            assert backend.param("locSrv.extPosStdDev") == pytest.approx(0.001 * (i + 1))
    finally:
        swarm.close_links()
    assert drones.bad_packets() == [{}] * 10


def test_that_a_sync_logger_streams_at_the_requested_period(drones):
    period_ms, samples = 20, 40
    with connected(drones.uris[0]) as scf:
        config = LogConfig(name="state", period_in_ms=period_ms)
        config.add_variable("stateEstimate.x", "float")
        config.add_variable("pm.vbat", "FP16")
        stamps = []
        start = time.monotonic()
        with SyncLogger(scf, config) as logger:
            for timestamp, data, _ in logger:
                stamps.append(timestamp)
                assert data["stateEstimate.x"] == pytest.approx(0.0)
                assert 3.0 < data["pm.vbat"] < 4.2
                if len(stamps) == samples:
                    break
        wall = time.monotonic() - start
        # Timestamps are simulated ms: the period is exact; wall time tracks it loosely.
        assert {b - a for a, b in itertools.pairwise(stamps)} == {period_ms}
        assert 0.5 * samples * period_ms / 1000 < wall < 3.0 * samples * period_ms / 1000 + 1.0
        # Leaving the SyncLogger deletes the block on the drone.
        assert wait_until(lambda: drones.call(lambda: not drones.drones[0].log_blocks.blocks))


def test_that_external_poses_reach_the_estimator(drones):
    with connected(drones.uris[0]) as scf:
        half = math.radians(30.0) / 2
        for _ in range(5):
            scf.cf.extpos.send_extpose(1.25, -0.5, 0.0, 0.0, 0.0, math.sin(half), math.cos(half))
            time.sleep(0.02)
        backend = drones.backends[0]
        assert wait_until(lambda: drones.call(lambda: backend.pose_count) >= 5)
        position, yaw, _ = backend_state(drones)
        assert position == pytest.approx([1.25, -0.5, 0.0], abs=1e-6)
        assert yaw == pytest.approx(30.0, abs=1e-3)
        config = LogConfig(name="pose", period_in_ms=10)
        config.add_variable("stateEstimate.x", "float")
        config.add_variable("locSrvZ.tick", "uint16_t")
        with SyncLogger(scf, config) as logger:
            _, data, _ = next(iter(logger))
        assert data["stateEstimate.x"] == pytest.approx(1.25)
        assert data["locSrvZ.tick"] > 0


def test_that_take_off_go_to_and_landing_move_the_drone(drones):
    with connected(drones.uris[0]) as scf:
        hl = scf.cf.high_level_commander
        hl.takeoff(0.5, 0.5, yaw=None)
        assert wait_until(lambda: abs(backend_state(drones)[0][2] - 0.5) < 0.02, timeout=3.0)
        assert backend_state(drones)[2]
        hl.go_to(0.4, 0.3, 0.6, math.radians(90.0), 0.5)
        assert wait_until(lambda: backend_state(drones)[0] == pytest.approx([0.4, 0.3, 0.6],
                                                                            abs=0.01)
                          and abs(backend_state(drones)[1] - 90.0) < 1.0)
        hl.land(0.0, 0.5)
        assert wait_until(lambda: not backend_state(drones)[2], timeout=3.0)
        assert backend_state(drones)[0][2] == pytest.approx(0.0, abs=0.01)


def test_that_hover_setpoints_fly_and_notify_stop_hands_over(drones):
    with connected(drones.uris[0]) as scf:
        commander = scf.cf.commander
        for _ in range(25):  # 0.5 s at 50 Hz, body vx 0.4 m/s at yaw 0
            commander.send_hover_setpoint(0.4, 0.0, 0.0, 0.4)
            time.sleep(0.02)
        position, _, flying = backend_state(drones)
        assert flying and position[2] == pytest.approx(0.4, abs=0.05)
        assert 0.1 < position[0] < 0.35
        commander.send_notify_setpoint_stop()
        # No high-level command follows, so the stopped planner means motors off.
        assert wait_until(lambda: not backend_state(drones)[2])


def test_that_arming_and_emergency_stop_reach_the_supervisor(drones):
    with connected(drones.uris[0]) as scf:
        scf.cf.supervisor.send_arming_request(True)
        assert scf.cf.supervisor.is_armed
        scf.cf.high_level_commander.takeoff(0.3, 0.3)
        assert wait_until(lambda: backend_state(drones)[2])
        scf.cf.supervisor.send_emergency_stop()
        assert wait_until(lambda: drones.call(lambda: drones.backends[0].locked))
        assert wait_until(lambda: scf.cf.supervisor.is_locked)
        assert not backend_state(drones)[2]


def test_that_app_channel_and_console_carry_data_both_ways(drones):
    with connected(drones.uris[0]) as scf:
        received, text = [], []
        scf.cf.appchannel.packet_received.add_callback(received.append)
        scf.cf.console.receivedChar.add_callback(text.append)
        scf.cf.appchannel.send_packet(b"phase 0.25")
        assert wait_until(lambda: received == [b"phase 0.25"])
        assert drones.backends[0].app_inbox == [b"phase 0.25"]
        drones.call(drones.backends[0].print, "PB: hello from the drone\n")
        assert wait_until(lambda: "".join(text).endswith("PB: hello from the drone\n")), text


def test_that_a_reconnect_uses_the_warm_toc_cache(drones, tmp_path):
    cache = str(tmp_path / "toc")
    services = drones.drones[0]
    with connected(drones.uris[0], rw_cache=cache) as scf:
        scf.cf.param.set_value("stabilizer.controller", 2)
    cold_items = dict(services.handled)
    assert cold_items["param TOC item"] == len(drones.backends[0].param_toc())
    assert len(list(tmp_path.joinpath("toc").glob("*.json"))) == 2
    with connected(drones.uris[0], rw_cache=cache) as scf:
        assert scf.cf.param.get_value("stabilizer.controller") == "2"
        assert scf.cf.log.toc.get_element_by_complete_name("stateEstimate.z") is not None
    assert services.handled["param TOC item"] == cold_items["param TOC item"]
    assert services.handled["log TOC item"] == cold_items["log TOC item"]


def test_that_a_port_in_use_is_a_typed_error():
    base = free_base_port(1)
    with serve([KinematicCrazyflie()], base_port=base):
        with pytest.raises(PortInUseError, match="base port"):
            serve([KinematicCrazyflie()], base_port=base)


def test_that_serve_forever_shuts_down_cleanly_on_sigint(tmp_path):
    base = free_base_port(2)
    script = (
        "import sys\n"
        "from phasebal.sitl import serve_forever\n"
        "from phasebal.sitl.kinematic import KinematicCrazyflie\n"
        f"serve_forever([KinematicCrazyflie(0), KinematicCrazyflie(1)], base_port={base},\n"
        "              on_ready=lambda s: print(' '.join(s.uris), flush=True))\n"
        "print('stopped', flush=True)\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                            env=env)
    try:
        ready = proc.stdout.readline()
        assert ready.split() == [f"udp://127.0.0.1:{base}", f"udp://127.0.0.1:{base + 1}"]
        with connected(ready.split()[1]) as scf:
            assert scf.cf.platform.get_protocol_version() == 12
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=10) == 0
        assert proc.stdout.read().strip() == "stopped"
    finally:
        proc.kill()
    with serve([KinematicCrazyflie()], base_port=base):  # the ports are free again
        pass
