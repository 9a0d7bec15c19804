"""Helpers for the SITL tests: free UDP port ranges, bounded cflib connects."""

from __future__ import annotations

import contextlib
import random
import socket
import threading
import time

import pytest
from cflib.crazyflie import Crazyflie
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie

#: How long a cflib connect may take before the test fails (s).
CONNECT_TIMEOUT_S = 15.0


def _range_is_free(base: int, count: int) -> bool:
    sockets = []
    try:
        for port in range(base, base + count):
            sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            sockets.append(sock)
            sock.bind(("127.0.0.1", port))
        return True
    except OSError:
        return False
    finally:
        for sock in sockets:
            sock.close()


def free_base_port(count: int) -> int:
    """A base port with ``count`` free UDP ports after it, away from the scan range."""
    rng = random.Random()
    for _ in range(200):
        base = rng.randrange(20000, 60000 - count)
        if _range_is_free(base, count):
            return base
    raise RuntimeError("no free UDP port range on 127.0.0.1")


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
        except BaseException as error:  # reported below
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
