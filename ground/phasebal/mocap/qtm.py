"""Qualisys QTM through its real-time protocol, with the ``qtm-rt`` package.

qtm-rt is asyncio-only; the ground station is synchronous. This source runs
one event loop on one dedicated thread: the loop connects, reads the 6DOF
settings (body names), streams the 6D component, converts each packet to a
:class:`Frame` and hands it to the caller's thread through the source's queue.

Wire facts this relies on (qtm-rt 3.x, RT protocol 1.25, little-endian port
22223): a 6D body is x, y, z float32 in **mm** then a 3x3 rotation matrix as
9 float32 sent **column by column**; an untracked body has NaN position and
rotation; the packet timestamp is in **microseconds** since capture start.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import math
import threading
import time
import xml.etree.ElementTree as ElementTree
from collections.abc import Iterable, Sequence

from .frame import BodyPose, Frame
from .rotation import matrix_from_column_major, quaternion_from_matrix
from .source import MocapConnectError, MocapUnavailableError, ThreadedMocapSource

QTM_PORT = 22223  # QTM's little-endian RT port, the one qtm-rt speaks
MM_PER_M = 1000.0


def _connect_hint(port: int) -> str:
    return (f"Check that QTM is running on that computer with its real-time server on TCP"
            f" port {port}, that this computer reaches it (same network, firewall open),"
            f" and the address in the MoCap string")


def parse_6d_body_names(xml_text: str | bytes) -> tuple[list[str], list[str]]:
    """Body names from QTM's ``GetParameters 6D`` XML: (all bodies, enabled bodies), in order.

    Bodies are streamed in the order of the settings; the ``<Enabled>`` element
    exists from RT protocol 1.21 on, and a body without it counts as enabled.
    """
    root = ElementTree.fromstring(xml_text)
    six_d = root.find("The_6D")
    if six_d is None:
        six_d = root
    all_names: list[str] = []
    enabled: list[str] = []
    for body in six_d.findall("Body"):
        name = (body.findtext("Name") or "").strip()
        all_names.append(name)
        if (body.findtext("Enabled") or "true").strip().lower() != "false":
            enabled.append(name)
    return all_names, enabled


def pose_from_qtm(position_mm: Sequence[float], rotation_column_major: Sequence[float]
                  ) -> BodyPose | None:
    """A QTM 6D body (mm, column-major rotation matrix) as a BodyPose in m; None if untracked."""
    if not all(math.isfinite(v) for v in (*position_mm, *rotation_column_major)):
        return None
    q = quaternion_from_matrix(matrix_from_column_major(rotation_column_major))
    if not all(math.isfinite(v) for v in q):
        return None
    x, y, z = (float(v) / MM_PER_M for v in position_mm)
    return BodyPose(x, y, z, *q)


class QtmMocap(ThreadedMocapSource):
    """Rigid bodies (6DOF) streamed from Qualisys QTM; body names from its 6D settings."""

    kind = "qtm"

    def __init__(self, host: str, port: int = QTM_PORT, *, connect_timeout: float = 3.0,
                 first_frame_timeout: float = 3.0, protocol_version: str | None = None,
                 expected: Iterable[str] = (), queue_size: int = 64) -> None:
        super().__init__(f"qtm:{host}:{port}" if port != QTM_PORT else f"qtm:{host}",
                         source_clock=True, expected=expected, queue_size=queue_size)
        self.host = host
        self.port = port
        self.connect_timeout = connect_timeout
        self.first_frame_timeout = first_frame_timeout
        self.protocol_version = protocol_version
        self._names_all: list[str] = []
        self._names_enabled: list[str] = []
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._conn = None
        self._closing = False

    @property
    def body_names(self) -> tuple[str, ...]:
        """Enabled bodies in QTM's 6D settings, in stream order."""
        return tuple(self._names_enabled)

    def _open(self) -> None:
        try:
            import qtm_rt
        except ImportError as exc:
            raise MocapUnavailableError(
                "the qtm kind needs the 'qtm-rt' package: pip install 'qtm-rt>=3'") from exc
        self._closing = False
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._run_loop, name=f"mocap-{self.name}",
                                        daemon=True)
        self._thread.start()
        future = asyncio.run_coroutine_threadsafe(self._start(qtm_rt), self._loop)
        budget = self.connect_timeout + 2 * self.first_frame_timeout + 1.0
        try:
            future.result(timeout=budget)
        except concurrent.futures.TimeoutError:
            future.cancel()
            self._stop_loop()
            raise MocapConnectError(self._where(), f"no answer within {budget:.0f} s",
                                    _connect_hint(self.port)) from None
        except BaseException:
            self._stop_loop()
            raise

    def _where(self) -> str:
        return f"QTM at {self.host}:{self.port}"

    def _run_loop(self) -> None:
        assert self._loop is not None
        asyncio.set_event_loop(self._loop)
        self._loop.run_forever()

    async def _start(self, qtm_rt) -> None:
        where = self._where()
        kwargs = {"port": self.port, "timeout": self.first_frame_timeout,
                  "on_disconnect": self._on_disconnect}
        if self.protocol_version is not None:
            kwargs["version"] = self.protocol_version
        try:
            conn = await asyncio.wait_for(qtm_rt.connect(self.host, **kwargs),
                                          self.connect_timeout)
        except (asyncio.TimeoutError, OSError) as exc:
            raise MocapConnectError(where, f"no answer within {self.connect_timeout:.1f} s"
                                    if isinstance(exc, asyncio.TimeoutError) else str(exc),
                                    _connect_hint(self.port)) from None
        if conn is None:  # qtm-rt logs the cause and returns None: refused, or version rejected
            raise MocapConnectError(where, "the connection was refused or QTM rejected the"
                                    " RT protocol version", _connect_hint(self.port))
        self._conn = conn
        try:
            xml_text = await conn.get_parameters(["6d"])
            self._names_all, self._names_enabled = parse_6d_body_names(xml_text)
        except (asyncio.TimeoutError, qtm_rt.QRTCommandException, ElementTree.ParseError) as exc:
            conn.disconnect()
            raise MocapConnectError(where, f"QTM did not send its 6DOF settings ({exc!r})",
                                    "Check that the QTM project defines rigid bodies"
                                    " (Project Options > 6DOF tracking)") from None
        self.stats.expect(self._names_enabled)
        try:
            await conn.stream_frames(components=["6d"], on_packet=self._on_packet)
        except (asyncio.TimeoutError, qtm_rt.QRTCommandException) as exc:
            conn.disconnect()
            detail = (f"no frame within {self.first_frame_timeout:.1f} s"
                      if isinstance(exc, asyncio.TimeoutError) else f"QTM refused: {exc}")
            raise MocapConnectError(where, detail,
                                    "Start a measurement (or RT from file) in QTM and check"
                                    " that 6DOF tracking is on") from None

    def _names_for(self, body_count: int) -> list[str]:
        if body_count == len(self._names_enabled):
            return self._names_enabled
        if body_count == len(self._names_all):
            return self._names_all
        raise MocapConnectError(
            self._where(), f"a 6D packet has {body_count} bodies but the 6D settings list"
            f" {len(self._names_all)} ({len(self._names_enabled)} enabled)",
            "The QTM project changed while streaming; reconnect")

    def _on_packet(self, packet) -> None:
        received = time.monotonic()
        try:
            result = packet.get_6d()
            if result is None:
                return
            info, bodies = result
            names = self._names_for(len(bodies))
            poses = {name: pose_from_qtm(position, rotation.matrix)
                     for name, (position, rotation) in zip(names, bodies, strict=True)}
            self._publish(Frame(
                timestamp=packet.timestamp * 1e-6,
                poses=poses,
                received=received,
                frame_number=packet.framenumber,
                source=self.name,
                extra={"drop_rate_2d": float(info.drop_rate),
                       "out_of_sync_rate": float(info.out_of_sync_rate)},
            ))
        except MocapConnectError as exc:
            self._fail(exc)
        except Exception as exc:  # noqa: BLE001 - a bad packet must not kill the loop silently
            self._fail(MocapConnectError(self._where(), f"unreadable 6D packet ({exc!r})",
                                         "Check the QTM version and RT protocol settings"))

    def _on_disconnect(self, exc: object) -> None:
        if not self._closing:
            self._fail(MocapConnectError(self._where(), "the connection was lost",
                                         _connect_hint(self.port)))

    def _close(self) -> None:
        self._closing = True
        if self._loop is not None and self._conn is not None:
            future = asyncio.run_coroutine_threadsafe(self._stop_streaming(), self._loop)
            try:
                future.result(timeout=1.0)
            except (concurrent.futures.TimeoutError, Exception):  # noqa: BLE001 - best effort
                pass
        self._stop_loop()

    async def _stop_streaming(self) -> None:
        conn, self._conn = self._conn, None
        if conn is not None and conn.has_transport():
            await conn.stream_frames_stop()
            conn.disconnect()

    def _stop_loop(self) -> None:
        loop, thread = self._loop, self._thread
        self._loop = self._thread = None
        if loop is None:
            return
        loop.call_soon_threadsafe(loop.stop)
        if thread is not None:
            thread.join(timeout=2.0)
        if not loop.is_running():
            loop.close()
