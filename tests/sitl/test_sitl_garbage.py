"""A storm of random datagrams leaves a virtual Crazyflie answering, advancing and flying."""

from __future__ import annotations

import math
import random
import socket
import time

from sitl_helpers import backend_state, connected, wait_until

STORM_SIZE = 10_000


def stops_a_real_crazyflie(datagram: bytes) -> bool:
    """Well-formed-looking commands that would stop the motors of a real Crazyflie too.

    The storm redraws these: an emergency stop is an emergency stop, garbage
    or not. Everything else stays in, including setpoints and high-level
    commands with random values.
    """
    if len(datagram) < 2:
        return False
    port, channel, first = datagram[0] >> 4, datagram[0] & 3, datagram[1]
    return (port == 3  # RPYT: thrust 0 stops the motors
            or (port == 7 and (channel == 1 or first == 0))  # notify-stop, stop setpoint
            or (port == 8 and first in (3, 8))  # high-level stop, land
            or (port == 9 and channel == 1)  # emergency stop, disarm
            or (port == 6 and channel == 1 and first in (3, 4))  # legacy emergency stop
            or (port == 13 and channel == 0 and first == 1)  # legacy disarm
            or (port == 2 and channel in (2, 3)))  # param writes (stabilizer.stop)


def random_storm(rng: random.Random, count: int, keep_flying: bool) -> list[bytes]:
    storm = []
    while len(storm) < count:
        datagram = rng.randbytes(rng.randrange(0, 41))
        if keep_flying and stops_a_real_crazyflie(datagram):
            continue
        storm.append(datagram)
    return storm


def send_storm(port: int, storm: list[bytes]) -> None:
    sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        for i, datagram in enumerate(storm):
            sender.sendto(datagram, ("127.0.0.1", port))
            if i % 100 == 99:
                time.sleep(0.002)  # stay inside the socket buffers: count what arrives
    finally:
        sender.close()


def test_that_ten_thousand_random_datagrams_leave_the_drone_in_flight(drones):
    vcf, backend = drones.drones[0], drones.backends[0]
    port = drones.base_port
    with connected(drones.uris[0]) as scf:
        scf.cf.high_level_commander.takeoff(0.5, 0.3, yaw=None)
        assert wait_until(lambda: abs(backend_state(drones)[0][2] - 0.5) < 0.02)
        t_before = drones.call(backend.time_ms)

        send_storm(port, random_storm(random.Random(2024), STORM_SIZE, keep_flying=True))

        assert wait_until(lambda: drones.call(
            lambda: sum(vcf.bad_packets.values()) + sum(vcf.handled.values())) >= STORM_SIZE * 0.9)
        position, _, flying = backend_state(drones)
        assert flying and not backend.locked
        assert all(math.isfinite(v) for v in position) and position[2] > 0.0
        # Still answering cflib on the same link, and time still advancing.
        scf.cf.param.set_value("locSrv.extQuatStdDev", 0.008)
        assert wait_until(lambda: abs(float(scf.cf.param.get_value("locSrv.extQuatStdDev"))
                                      - 0.008) < 1e-6)
        assert drones.call(backend.time_ms) > t_before
    counts = drones.bad_packets()[0]
    assert counts["empty datagram"] > 0 and counts["payload over 30 bytes"] > 0
    assert counts.get("internal error", 0) == 0, counts


def test_that_fully_random_datagrams_never_stop_the_server(drones):
    vcf, backend = drones.drones[0], drones.backends[0]
    send_storm(drones.base_port, random_storm(random.Random(7), STORM_SIZE, keep_flying=False))
    t_mid = drones.call(backend.time_ms)
    with connected(drones.uris[0]) as scf:  # still answers a full cflib connect
        assert scf.cf.platform.get_protocol_version() == 12
    assert drones.running and drones.call(backend.time_ms) > t_mid
    assert all(math.isfinite(v) for v in backend_state(drones)[0])
    assert drones.call(lambda: vcf.bad_packets.get("internal error", 0)) == 0
