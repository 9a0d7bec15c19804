"""Unmodified cflib 0.1.34 against virtual Crazyflies running the APP in the swarm simulation."""

from __future__ import annotations

import contextlib
import itertools
import math
import random
import threading
import time
from pathlib import Path

import pytest
from cflib.crazyflie.log import LogConfig
from cflib.crazyflie.swarm import CachedCfFactory, Swarm
from cflib.crazyflie.syncLogger import SyncLogger
from phasebal.mission import load_mission
from phasebal.protocol import Command, Sender, config_packets, decode
from phasebal.sitl import DEFAULT_BASE_PORT, PortInUseError
from phasebal.sitl.virtual_swarm import VirtualSwarm
from sitl_helpers import (
    CONNECT_TIMEOUT_S,
    STORM_SIZE,
    connected,
    datagrams_counted,
    free_base_port,
    random_storm,
    send_storm,
    wait_until,
)

MISSION = Path(__file__).resolve().parents[2] / "examples" / "circle_paper.toml"
IDLE, CONFIGURED, HOVER, HOLD, RUN = 0, 1, 3, 5, 6


@pytest.fixture(scope="module")
def mission():
    return load_mission(MISSION)


@pytest.fixture(scope="module")
def swarm10(mission):
    """Ten app drones (external MoCap) on free ports; each test below uses its own drones."""
    with VirtualSwarm(mission, count=10) as swarm:
        swarm.serve(base_port=free_base_port(10))
        yield swarm


def truth(swarm: VirtualSwarm, i: int) -> dict[str, float]:
    """True state of drone ``i`` (response model), read in the server's thread."""
    return swarm.server.call(lambda: swarm.world.drones[i].truth())


def log_value(swarm: VirtualSwarm, i: int, name: str) -> float:
    """Log variable of drone ``i`` read in the server's thread."""
    return swarm.server.call(lambda: swarm.world.drones[i].log_get(name))


def test_that_cflib_scan_finds_the_app_drones_on_the_scan_ports(mission):
    with VirtualSwarm(mission) as swarm:
        try:
            swarm.serve(base_port=DEFAULT_BASE_PORT)
        except PortInUseError as error:
            pytest.skip(f"scan ports busy: {error}")
        import cflib.crtp

        found = [uri for uri, _ in cflib.crtp.scan_interfaces()]
        assert swarm.uris == [f"udp://127.0.0.1:{19850 + i}" for i in range(3)]
        assert set(swarm.uris) <= set(found)


def test_that_sync_crazyflie_connects_to_three_app_drones_at_once(swarm10):
    with contextlib.ExitStack() as stack:
        links = [stack.enter_context(connected(uri)) for uri in swarm10.uris[:3]]
        assert [scf.cf.platform.get_protocol_version() for scf in links] == [12, 12, 12]
        for scf in links:
            assert scf.cf.param.get_value("phasebal.abort") == "0"
            assert scf.cf.log.toc.get_element_by_complete_name("phasebal.psi") is not None


def test_that_a_swarm_of_ten_app_drones_sets_parameters_in_parallel(swarm10, tmp_path):
    swarm = Swarm(swarm10.uris, factory=CachedCfFactory(rw_cache=str(tmp_path)))
    opener = threading.Thread(target=swarm.open_links, daemon=True)
    opener.start()
    opener.join(CONNECT_TIMEOUT_S * 2)
    assert not opener.is_alive(), "cflib Swarm did not connect in time"
    try:
        def configure(scf, std_dev):
            scf.cf.param.set_value("stabilizer.estimator", 2)
            scf.cf.param.set_value("locSrv.extPosStdDev", std_dev)
            assert wait_until(lambda: scf.cf.param.get_value("stabilizer.estimator") == "2")
            assert wait_until(lambda: abs(float(scf.cf.param.get_value("locSrv.extPosStdDev"))
                                          - std_dev) < 1e-6)

        swarm.parallel_safe(configure, args_dict={uri: [0.001 * (i + 1)]
                                                  for i, uri in enumerate(swarm10.uris)})
        values = swarm10.server.call(lambda: [
            (d.param_get("stabilizer.estimator"), d.param_get("locSrv.extPosStdDev"))
            for d in swarm10.world.drones])
        for i, (estimator, std_dev) in enumerate(values):
            assert estimator == 2
            assert std_dev == pytest.approx(0.001 * (i + 1))
    finally:
        swarm.close_links()
    assert swarm10.server.bad_packets() == [{}] * 10


def test_that_a_sync_logger_streams_the_phase_and_the_estimate_at_the_period(swarm10):
    period_ms, samples = 20, 30
    with connected(swarm10.uris[3]) as scf:
        config = LogConfig(name="phase", period_in_ms=period_ms)
        config.add_variable("phasebal.psi", "float")
        config.add_variable("stateEstimate.x", "float")
        stamps = []
        start = time.monotonic()
        with SyncLogger(scf, config) as logger:
            for timestamp, data, _ in logger:
                stamps.append(timestamp)
                assert data["phasebal.psi"] == 0.0  # IDLE: no law running
                assert data["stateEstimate.x"] == pytest.approx(truth(swarm10, 3)["x"], abs=1e-3)
                if len(stamps) == samples:
                    break
        wall = time.monotonic() - start
    assert {b - a for a, b in itertools.pairwise(stamps)} == {period_ms}
    assert 0.5 * samples * period_ms / 1000 < wall < 3.0 * samples * period_ms / 1000 + 1.0


def test_that_external_poses_reach_the_app_estimator(swarm10):
    with connected(swarm10.uris[4]) as scf:
        half = math.radians(30.0) / 2
        for _ in range(10):
            scf.cf.extpos.send_extpose(1.25, -0.5, 0.0, 0.0, 0.0, math.sin(half), math.cos(half))
            time.sleep(0.02)
        assert wait_until(lambda: swarm10.server.call(lambda: swarm10.backends[4].pose_count)
                          >= 10)
        config = LogConfig(name="pose", period_in_ms=10)
        config.add_variable("stateEstimate.x", "float")
        config.add_variable("stateEstimate.y", "float")
        config.add_variable("stateEstimate.yaw", "float")
        config.add_variable("locSrvZ.tick", "uint16_t")
        with SyncLogger(scf, config) as logger:
            timestamp, data, _ = next(iter(logger))
    assert data["stateEstimate.x"] == pytest.approx(1.25, abs=1e-3)
    assert data["stateEstimate.y"] == pytest.approx(-0.5, abs=1e-3)
    assert data["stateEstimate.yaw"] == pytest.approx(30.0, abs=0.1)
    assert 0 < (timestamp - data["locSrvZ.tick"]) & 0xFFFF < 500  # a pose in the last 0.5 s


def test_that_take_off_and_landing_move_the_simulated_app_drone(swarm10):
    pad = truth(swarm10, 5)
    with connected(swarm10.uris[5]) as scf:
        # An earlier test's close_link left a thrust-0 setpoint at CRTP priority: as on
        # a real 2026.08 drone, the high-level commander drives only after notify-stop.
        scf.cf.commander.send_notify_setpoint_stop()
        hl = scf.cf.high_level_commander
        hl.takeoff(0.5, 1.0, yaw=None)
        assert wait_until(lambda: abs(truth(swarm10, 5)["z"] - 0.5) < 0.03, timeout=4.0)
        state = truth(swarm10, 5)
        assert state["motors_on"] and state["yaw"] == pytest.approx(pad["yaw"], abs=0.01)
        assert (state["x"], state["y"]) == pytest.approx((pad["x"], pad["y"]), abs=0.01)
        hl.go_to(0.3, 0.0, 0.0, 0.0, 1.0, relative=True)
        assert wait_until(lambda: abs(truth(swarm10, 5)["x"] - pad["x"] - 0.3) < 0.02,
                          timeout=4.0)
        hl.land(0.0, 1.0)
        assert wait_until(lambda: not truth(swarm10, 5)["motors_on"], timeout=4.0)
        landed = truth(swarm10, 5)
        assert landed["z"] < 0.05 and not landed["crashed"] and not landed["locked"]


def test_that_a_reconnect_to_an_app_drone_uses_the_warm_toc_cache(swarm10, tmp_path):
    cache = str(tmp_path / "toc")
    services = swarm10.server.drones[6]
    before = swarm10.server.call(lambda: dict(services.handled))  # the swarm test connected too
    with connected(swarm10.uris[6], rw_cache=cache) as scf:
        scf.cf.param.set_value("locSrv.extQuatStdDev", 0.008)
    cold = swarm10.server.call(lambda: dict(services.handled))
    assert cold["param TOC item"] - before["param TOC item"] == len(
        swarm10.backends[6].param_toc())
    assert cold["log TOC item"] - before["log TOC item"] == len(swarm10.backends[6].log_toc())
    assert len(list(tmp_path.joinpath("toc").glob("*.json"))) == 2
    with connected(swarm10.uris[6], rw_cache=cache) as scf:
        assert float(scf.cf.param.get_value("locSrv.extQuatStdDev")) == pytest.approx(0.008)
        assert scf.cf.log.toc.get_element_by_complete_name("phasebal.state") is not None
    warm = swarm10.server.call(lambda: dict(services.handled))
    assert warm["param TOC item"] == cold["param TOC item"]
    assert warm["log TOC item"] == cold["log TOC item"]


def test_that_ten_thousand_random_datagrams_leave_an_app_drone_in_flight(swarm10):
    k = 7
    services = swarm10.server.drones[k]
    with connected(swarm10.uris[k]) as scf:
        scf.cf.commander.send_notify_setpoint_stop()  # an earlier close_link's CRTP priority
        scf.cf.high_level_commander.takeoff(0.5, 0.5, yaw=None)
        assert wait_until(lambda: abs(truth(swarm10, k)["z"] - 0.5) < 0.03, timeout=4.0)
        t_before = swarm10.server.call(swarm10.backends[k].time_ms)

        received = datagrams_counted(swarm10.server, services)
        before = received()
        send_storm(swarm10.server.base_port + k,
                   random_storm(random.Random(2024), STORM_SIZE, keep_flying=True), received)
        assert wait_until(lambda: received() - before >= STORM_SIZE * 0.9, 10.0)
        state = truth(swarm10, k)
        assert state["motors_on"] and not state["locked"] and not state["crashed"]
        assert all(math.isfinite(state[a]) for a in ("x", "y", "z")) and state["z"] > 0.1
        scf.cf.param.set_value("locSrv.extQuatStdDev", 0.008)
        assert wait_until(lambda: abs(float(scf.cf.param.get_value("locSrv.extQuatStdDev"))
                                      - 0.008) < 1e-6)
        assert swarm10.server.call(swarm10.backends[k].time_ms) > t_before
        scf.cf.high_level_commander.land(0.0, 0.5)
        assert wait_until(lambda: not truth(swarm10, k)["motors_on"], timeout=3.0)
    counts = swarm10.server.bad_packets()[k]
    assert counts["empty datagram"] > 0 and counts["payload over 30 bytes"] > 0
    assert counts.get("internal error", 0) == 0, counts
    assert swarm10.server.clock_errors == 0


class GroundLoop:
    """What the ground station does over cflib: MoCap to every drone, heartbeats, replies."""

    def __init__(self, swarm: VirtualSwarm, links):
        self.swarm = swarm
        self.links = links
        self.senders = [Sender() for _ in links]
        self.replies: list[list] = [[] for _ in links]
        self.heartbeat = False
        self.stop = threading.Event()
        for k, scf in enumerate(links):
            scf.cf.appchannel.packet_received.add_callback(
                lambda data, k=k: self.replies[k].append(decode(bytes(data))))
        self.thread = threading.Thread(target=self._run, daemon=True)

    def send(self, k: int, frame: bytes) -> None:
        self.links[k].cf.appchannel.send_packet(frame)

    def _run(self) -> None:
        last_beat = 0.0
        with self.swarm.mocap_source() as mocap:  # paced at the simulated MoCap rate
            while not self.stop.is_set():
                frame = mocap.next_frame(timeout=2.0)
                for name, scf in zip(self.swarm.names, self.links, strict=True):
                    pose = frame.pose(name)
                    if pose is not None:
                        scf.cf.extpos.send_extpose(*pose.position, *pose.orientation)
                if self.heartbeat and time.monotonic() - last_beat > 0.2:
                    last_beat = time.monotonic()
                    for k in range(len(self.links)):
                        self.send(k, self.senders[k].command(1, Command.HEARTBEAT))

    def __enter__(self) -> GroundLoop:
        self.thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop.set()
        self.thread.join(timeout=3.0)


def test_that_whoever_connects_configures_the_app_and_p2p_goes_through_the_medium(mission):
    with VirtualSwarm(mission) as swarm:
        swarm.serve(base_port=free_base_port(3))
        n = len(swarm.names)
        assert [log_value(swarm, k, "phasebal.state") for k in range(n)] == [IDLE] * n
        with contextlib.ExitStack() as stack:
            links = [stack.enter_context(connected(uri)) for uri in swarm.uris]
            with GroundLoop(swarm, links) as ground:
                for k in range(n):
                    ground.send(k, ground.senders[k].hello())
                    for frame in config_packets(swarm.world.mission_config(k), ground.senders[k]):
                        ground.send(k, frame)
                        time.sleep(0.005)
                assert wait_until(lambda: [log_value(swarm, k, "phasebal.state")
                                           for k in range(n)] == [CONFIGURED] * n, timeout=3.0)
                assert all(any(p.name == "PB_HELLO" for p in r) for r in ground.replies)
                assert all(any(p.name == "PB_CONFIG_ACK" and p["result"] == 0 for p in r)
                           for r in ground.replies)
                ground.heartbeat = True

                def command_all(command: Command, state: int, timeout: float) -> None:
                    for k in range(n):
                        ground.send(k, ground.senders[k].command(1, command))
                    assert wait_until(lambda: [log_value(swarm, k, "phasebal.state")
                                               for k in range(n)] == [state] * n, timeout=timeout)

                command_all(Command.TAKEOFF, HOVER, 8.0)
                command_all(Command.GO_TO_START, HOLD, 15.0)
                command_all(Command.START, RUN, 3.0)
                # Beacons flow only in the simulated medium (no UDP port carries P2P);
                # peers count as fresh once they beacon from RUN.
                assert wait_until(lambda: [log_value(swarm, k, "phasebal.npeers")
                                           for k in range(n)] == [n - 1] * n, timeout=3.0)
                psi = [log_value(swarm, k, "phasebal.psi") for k in range(n)]
                time.sleep(0.3)
                assert all(log_value(swarm, k, "phasebal.psi") != psi[k] for k in range(n))
                for k in range(n):
                    ground.send(k, ground.senders[k].command(1, Command.LAND))
                assert wait_until(lambda: not any(truth(swarm, k)["motors_on"]
                                                  for k in range(n)), timeout=8.0)
        assert swarm.server.bad_packets() == [{}] * n
        assert swarm.server.clock_errors == 0


def test_that_cflib_reset_estimator_settles_only_while_poses_arrive(swarm10):
    from cflib.utils.reset_estimator import reset_estimator

    with connected(swarm10.uris[7]) as scf:
        streaming = threading.Event()
        stop = threading.Event()

        def stream_poses():
            while not stop.is_set():
                if streaming.is_set():
                    scf.cf.extpos.send_extpose(0.5, -2.0, 0.0, 0.0, 0.0, 0.0, 1.0)
                time.sleep(0.05)

        sender = threading.Thread(target=stream_poses, daemon=True)
        sender.start()
        try:
            # Without MoCap the position variance keeps growing: the estimator is not ready.
            before = log_value(swarm10, 7, "kalman.varPX")
            time.sleep(1.0)
            assert log_value(swarm10, 7, "kalman.varPX") - before > 0.005
            streaming.set()
            done = threading.Event()
            waiter = threading.Thread(target=lambda: (reset_estimator(scf), done.set()),
                                      daemon=True)
            waiter.start()
            assert done.wait(15.0), "reset_estimator did not settle with poses at 20 Hz"
            assert log_value(swarm10, 7, "kalman.varPX") < 1e-3
            assert abs(log_value(swarm10, 7, "stateEstimate.x") - 0.5) < 0.05
        finally:
            stop.set()
            sender.join(1.0)
