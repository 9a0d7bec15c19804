"""Helpers for the SITL tests: free UDP port ranges, bounded cflib connects, datagram storms."""

from __future__ import annotations

import contextlib
import random
import socket
import threading
import time

import pytest
from cflib.crazyflie import Crazyflie
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie
from phasebal.sitl import server

#: How long a cflib connect may take before the test fails (s).
CONNECT_TIMEOUT_S = 15.0


def free_base_port(count: int) -> int:
    """A base port with ``count`` free UDP ports after it, away from the scan range."""
    rng = random.Random()
    return server.free_base_port(count, (rng.randrange(20000, 60000 - count) for _ in range(200)))


@contextlib.contextmanager
def connected(uri: str, rw_cache: str | None = None, timeout: float = CONNECT_TIMEOUT_S):
    """A ``SyncCrazyflie`` with params fetched, or a test failure after ``timeout`` s.

    cflib's own ``open_link`` waits forever for a drone that never answers.
    """
    scf = SyncCrazyflie(uri, cf=Crazyflie(rw_cache=rw_cache))
    outcome: list[BaseException | None] = []

    def open_link():
        try:
            scf.open_link()
            scf.wait_for_params()
            outcome.append(None)
        except BaseException as error:  # noqa: BLE001 - re-raised in the caller's thread below
            outcome.append(error)

    opener = threading.Thread(target=open_link, daemon=True)
    opener.start()
    opener.join(timeout)
    if not outcome:
        scf.close_link()
        pytest.fail(f"cflib did not connect to {uri} within {timeout} s")
    if outcome[0] is not None:
        raise outcome[0]
    try:
        yield scf
    finally:
        scf.close_link()


def wait_until(predicate, timeout: float = 3.0, interval: float = 0.02) -> bool:
    """Poll ``predicate`` until true or ``timeout`` s."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(interval)
    return predicate()


def backend_state(server, i: int = 0):
    """(position, yaw, flying) of drone ``i``, read in the server's thread."""
    return server.call(lambda b=server.backends[i]: (list(b.pos), b.yaw, b.flying))


#: Datagrams in one storm.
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
            # notify-stop, stop setpoint, manual (a thrust), and unknown types, which the
            # firmware's decoder turns into a null setpoint
            or (port == 7 and (channel == 1 or first == 0 or first >= 11))
            or (port == 8 and first in (3, 8))  # high-level stop, land
            or (port == 9 and channel == 1)  # emergency stop, disarm
            or (port == 6 and channel == 1 and first in (3, 4))  # legacy emergency stop
            or (port == 13 and channel == 0 and first == 1)  # legacy disarm
            or (port == 2 and channel in (2, 3)))  # param writes (stabilizer.stop)


def random_storm(rng: random.Random, count: int, keep_flying: bool) -> list[bytes]:
    """``count`` random datagrams of 0..40 bytes; ``keep_flying`` redraws motor stoppers."""
    storm = []
    while len(storm) < count:
        datagram = rng.randbytes(rng.randrange(0, 41))
        if keep_flying and stops_a_real_crazyflie(datagram):
            continue
        storm.append(datagram)
    return storm


#: Datagrams a storm may have in flight before it waits for the drone to count them: far inside
#: a UDP socket buffer, so none is dropped for a slow (loaded) server.
STORM_WINDOW = 200


def datagrams_counted(server, services):
    """``received()`` for :func:`send_storm`: the datagrams drone ``services`` has counted so
    far (bad and handled), read in the server's thread."""
    return lambda: server.call(
        lambda: sum(services.bad_packets.values()) + sum(services.handled.values()))


def send_storm(port: int, storm: list[bytes], received=None) -> None:
    """Send ``storm`` to 127.0.0.1:``port`` at the pace the drone takes it.

    ``received()`` is how many datagrams the drone has counted so far (bad and handled):
    sending waits for it to come within ``STORM_WINDOW`` of what was sent, so the storm is
    as fast as the server and no datagram is lost to a full socket buffer on a busy machine.
    Without it, a fixed pause per hundred.
    """
    sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    start = received() if received is not None else 0
    try:
        for i, datagram in enumerate(storm):
            sender.sendto(datagram, ("127.0.0.1", port))
            if i % 100 == 99:
                if received is None:
                    time.sleep(0.002)
                else:
                    wait_until(lambda n=i + 1: received() - start >= n - STORM_WINDOW, 10.0,
                               0.001)
    finally:
        sender.close()
