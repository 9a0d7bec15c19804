"""UDP transport for virtual Crazyflies: one asyncio loop, one socket per drone.

Drone ``i`` listens on ``host:(base_port + i)``, the address cflib's UDP
driver reaches as ``udp://host:port`` (one CRTP packet per datagram). cflib's
scan probes only 19850..19859, so drones must sit there to be found by
``cflib.crtp.scan_interfaces()``; direct URIs work on any port.

One thread runs the event loop. It receives datagrams, answers them through
each drone's :class:`~phasebal.sitl.crtp_services.CrtpServices`, and
every ``step_s`` advances every backend by ``step_s`` of simulated time and
sends the streams that came due (log data, console, app channel). With a
``clock`` (a swarm in lock-step: drones, P2P medium and MoCap together, see
:class:`~phasebal.sitl.virtual_swarm.VirtualSwarm`) the server calls
``clock(step_s)`` once per step instead of each backend's ``advance``. Simulated
time runs at wall-clock rate; if the loop falls more than ``max_lag_s``
behind, the missed steps are dropped (counted in ``late_steps``) rather than
replayed in a burst. Backends are only ever touched from the loop thread;
use :meth:`SitlServer.call` to inspect them from another thread.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import logging
import signal
import socket
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any, TypeVar, cast

from .backend import DroneBackend, SitlError
from .crtp_services import CrtpServices

logger = logging.getLogger(__name__)

#: First port cflib's UDP scan probes.
DEFAULT_BASE_PORT = 19850
DEFAULT_HOST = "127.0.0.1"
#: Socket receive buffer asked for (bytes): room for bursts (cflib never resends over UDP).
_RECEIVE_BUFFER = 1 << 20

T = TypeVar("T")


class PortInUseError(SitlError):
    """A drone's UDP port could not be bound."""


class ServerNotRunningError(SitlError):
    """The server was asked to do something while stopped."""


class _DroneProtocol(asyncio.DatagramProtocol):
    """Datagram callbacks of one drone's socket."""

    def __init__(self, drone: CrtpServices):
        self.drone = drone
        self.transport: asyncio.DatagramTransport | None = None
        self.send_errors = 0

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        self.transport = cast(asyncio.DatagramTransport, transport)  # a datagram endpoint's

    def datagram_received(self, data: bytes, addr: tuple[str, int]) -> None:
        self.send(self.drone.handle_datagram(data, addr, time.monotonic()))

    def error_received(self, exc: Exception) -> None:
        # ICMP "port unreachable" from a client that went away: not our problem.
        self.send_errors += 1

    def send(self, datagrams: list[tuple[bytes, tuple[str, int]]]) -> None:
        """Send reply datagrams, if the socket is still open."""
        if self.transport is None or self.transport.is_closing():
            return
        for data, addr in datagrams:
            self.transport.sendto(data, addr)


def _handing_over(protocol: _DroneProtocol) -> Callable[[], _DroneProtocol]:
    """An asyncio protocol factory that hands over ``protocol`` (one per drone socket)."""
    return lambda: protocol


class SitlServer:
    """Virtual Crazyflies over UDP, one per backend, on ``host:(base_port + i)``.

    Use as a context manager (``with SitlServer(backends) as server:``) or
    call :meth:`start` / :meth:`stop`. ``step_s`` is the simulation step (s);
    ``client_timeout_s`` the silence (s) after which a client's link is lost.
    ``clock(dt_s)``, if given, advances the whole simulation by ``dt_s`` (s)
    each step, in the loop thread, and replaces the backends' ``advance``.
    """

    def __init__(self, backends: Sequence[DroneBackend], base_port: int = DEFAULT_BASE_PORT,
                 host: str = DEFAULT_HOST, *, step_s: float = 0.01,
                 client_timeout_s: float = 2.0, max_lag_s: float = 0.1,
                 clock: Callable[[float], None] | None = None):
        if not backends:
            raise ValueError("a SITL server needs at least one backend")
        if step_s <= 0.0:
            raise ValueError("step_s must be positive")
        self.host = host
        self.base_port = base_port
        self.step_s = step_s
        self.max_lag_s = max_lag_s
        self.drones = [CrtpServices(backend, f"cf{i}", client_timeout_s=client_timeout_s)
                       for i, backend in enumerate(backends)]
        self.clock = clock
        #: Simulation steps dropped because the loop fell behind.
        self.late_steps = 0
        #: Steps whose ``clock`` call raised (logged once).
        self.clock_errors = 0
        self._protocols: list[_DroneProtocol] = []
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._stopping: asyncio.Event | None = None
        self._started = threading.Event()
        self._failure: BaseException | None = None

    @property
    def uris(self) -> list[str]:
        """cflib URIs of the drones, in backend order."""
        return [f"udp://{self.host}:{self.base_port + i}" for i in range(len(self.drones))]

    @property
    def backends(self) -> list[DroneBackend]:
        """The backends, in drone order."""
        return [drone.backend for drone in self.drones]

    @property
    def running(self) -> bool:
        """True between :meth:`start` and :meth:`stop`."""
        return self._thread is not None and self._thread.is_alive()

    def start(self) -> SitlServer:
        """Bind every port and start the loop thread; raises :class:`PortInUseError`."""
        if self.running:
            return self
        sockets = []
        try:
            for i in range(len(self.drones)):
                sockets.append(self._bind(self.base_port + i))
        except PortInUseError:
            for sock in sockets:
                sock.close()
            raise
        self._started.clear()
        self._thread = threading.Thread(target=self._run, args=(sockets,),
                                        name=f"sitl-udp-{self.base_port}", daemon=True)
        self._thread.start()
        self._started.wait(timeout=10.0)
        if self._failure is not None:
            raise SitlError(f"SITL server failed to start: {self._failure}") from self._failure
        logger.info("SITL: %d virtual Crazyflies on %s", len(self.drones), ", ".join(self.uris))
        return self

    def stop(self, timeout: float = 5.0) -> None:
        """Stop the loop and close every socket (idempotent)."""
        loop, thread = self._loop, self._thread
        if loop is not None and thread is not None and thread.is_alive():
            loop.call_soon_threadsafe(self._request_stop)
            thread.join(timeout)
        self._thread = None

    def __enter__(self) -> SitlServer:
        return self.start()

    def __exit__(self, *exc_info: object) -> None:
        self.stop()

    def call(self, fn: Callable[..., T], *args: Any, timeout: float = 5.0) -> T:
        """Run ``fn(*args)`` in the loop thread (between packets and steps); return its result."""
        if not self.running or self._loop is None:
            raise ServerNotRunningError("the SITL server is not running")
        future: concurrent.futures.Future[T] = concurrent.futures.Future()

        def run() -> None:
            try:
                future.set_result(fn(*args))
            except BaseException as error:  # noqa: BLE001 - handed to the caller, who re-raises it
                future.set_exception(error)

        self._loop.call_soon_threadsafe(run)
        return future.result(timeout)

    def bad_packets(self) -> list[dict[str, int]]:
        """Per drone, counts of datagrams not answered as the firmware would, by reason."""
        return self.call(lambda: [dict(drone.bad_packets) for drone in self.drones])

    # --- loop thread -----------------------------------------------------------
    def _bind(self, port: int) -> socket.socket:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, _RECEIVE_BUFFER)
            sock.bind((self.host, port))
        except OSError as error:
            sock.close()
            raise PortInUseError(
                f"cannot bind UDP {self.host}:{port} for a virtual Crazyflie ({error}); "
                "is another SITL server or CrazySim running? Choose another base port."
            ) from error
        sock.setblocking(False)
        return sock

    def _request_stop(self) -> None:
        if self._stopping is not None:
            self._stopping.set()

    def _run(self, sockets: list[socket.socket]) -> None:
        try:
            asyncio.run(self._main(sockets))
        except BaseException as error:  # reported to start(), or logged after it
            self._failure = error
            logger.exception("SITL server loop ended with an error")
        finally:
            for sock in sockets:
                sock.close()
            self._started.set()

    async def _main(self, sockets: list[socket.socket]) -> None:
        loop = asyncio.get_running_loop()
        self._loop = loop
        self._stopping = asyncio.Event()
        self._protocols = []
        for drone, sock in zip(self.drones, sockets, strict=True):
            protocol = _DroneProtocol(drone)
            await loop.create_datagram_endpoint(_handing_over(protocol), sock=sock)
            self._protocols.append(protocol)
        clock = asyncio.create_task(self._clock())
        self._started.set()
        try:
            await self._stopping.wait()
        finally:
            clock.cancel()
            for protocol in self._protocols:
                if protocol.transport is not None:
                    protocol.transport.close()

    async def _clock(self) -> None:
        loop = asyncio.get_running_loop()
        next_step = loop.time()
        while True:
            next_step += self.step_s
            delay = next_step - loop.time()
            if delay > 0.0:
                await asyncio.sleep(delay)
            elif -delay > self.max_lag_s:
                dropped = int(-delay / self.step_s)
                self.late_steps += dropped
                next_step += dropped * self.step_s
            self._step()

    def _step(self) -> None:
        now = time.monotonic()
        if self.clock is not None:
            try:
                self.clock(self.step_s)
            except Exception:
                if not self.clock_errors:
                    logger.exception("SITL: simulation clock step failed")
                self.clock_errors += 1
        for protocol in self._protocols:
            drone = protocol.drone
            if self.clock is None:
                try:
                    drone.backend.advance(self.step_s)
                except Exception:
                    if not drone.bad_packets["internal error in backend step"]:
                        logger.exception("%s: backend step failed", drone.name)
                    drone.bad_packets["internal error in backend step"] += 1
            protocol.send(drone.poll(now))


def udp_range_is_free(base: int, count: int, host: str = DEFAULT_HOST) -> bool:
    """True if UDP ports ``base .. base + count - 1`` on ``host`` can all be bound now."""
    sockets = []
    try:
        for port in range(base, base + count):
            sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            sockets.append(sock)
            sock.bind((host, port))
        return True
    except OSError:
        return False
    finally:
        for sock in sockets:
            sock.close()


def free_base_port(count: int, candidates: Iterable[int], host: str = DEFAULT_HOST) -> int:
    """The first of ``candidates`` with ``count`` free UDP ports from it on ``host``.

    Raises :class:`PortInUseError` when none is free.
    """
    for base in candidates:
        if udp_range_is_free(base, count, host):
            return base
    raise PortInUseError(f"no {count} free UDP ports on {host} among the candidate base ports")


def serve(backends: Sequence[DroneBackend], base_port: int = DEFAULT_BASE_PORT,
          host: str = DEFAULT_HOST, **options: Any) -> SitlServer:
    """Start virtual Crazyflies for ``backends``; use the result as a context manager.

    ``options`` go to :class:`SitlServer` (``step_s``, ``client_timeout_s``, ``clock``).
    """
    return SitlServer(backends, base_port, host, **options).start()


def serve_forever(backends: Sequence[DroneBackend], base_port: int = DEFAULT_BASE_PORT,
                  host: str = DEFAULT_HOST, *, on_ready: Callable[[SitlServer], None] | None = None,
                  **options: Any) -> None:
    """Serve until SIGINT or SIGTERM, then shut down cleanly.

    ``on_ready(server)`` is called once the ports are bound (e.g. to print
    the URIs). Signal handlers are installed only when called from the main
    thread, and the previous handlers are restored on return.
    """
    stop = threading.Event()
    previous: dict[signal.Signals, Any] = {}
    if threading.current_thread() is threading.main_thread():
        for signum in (signal.SIGINT, signal.SIGTERM):
            previous[signum] = signal.signal(signum, lambda *_: stop.set())
    try:
        with SitlServer(backends, base_port, host, **options) as server:
            if on_ready is not None:
                on_ready(server)
            while not stop.wait(0.2):
                if not server.running:
                    raise SitlError("the SITL server loop stopped unexpectedly")
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
