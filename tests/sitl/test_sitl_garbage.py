"""A storm of random datagrams leaves a virtual Crazyflie answering, advancing and flying."""

from __future__ import annotations

import math
import random

from sitl_helpers import (
    STORM_SIZE,
    backend_state,
    connected,
    datagrams_counted,
    random_storm,
    send_storm,
    wait_until,
)


def test_that_ten_thousand_random_datagrams_leave_the_drone_in_flight(drones):
    services, backend = drones.drones[0], drones.backends[0]
    port = drones.base_port
    with connected(drones.uris[0]) as scf:
        scf.cf.high_level_commander.takeoff(0.5, 0.3, yaw=None)
        assert wait_until(lambda: abs(backend_state(drones)[0][2] - 0.5) < 0.02)
        t_before = drones.call(backend.time_ms)

        received = datagrams_counted(drones, services)
        before = received()
        send_storm(port, random_storm(random.Random(2024), STORM_SIZE, keep_flying=True),
                   received)
        assert wait_until(lambda: received() - before >= STORM_SIZE * 0.9, 10.0)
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
    services, backend = drones.drones[0], drones.backends[0]
    received = datagrams_counted(drones, services)
    send_storm(drones.base_port, random_storm(random.Random(7), STORM_SIZE, keep_flying=False),
               received)
    t_mid = drones.call(backend.time_ms)
    with connected(drones.uris[0]) as scf:  # still answers a full cflib connect
        assert scf.cf.platform.get_protocol_version() == 12
    assert drones.running and drones.call(backend.time_ms) > t_mid
    assert all(math.isfinite(v) for v in backend_state(drones)[0])
    assert drones.call(lambda: services.bad_packets.get("internal error", 0)) == 0
