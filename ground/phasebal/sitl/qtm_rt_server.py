"""A QTM real-time server on loopback: the SITL's MoCap output, and the tests' stand-in.

It speaks the QTM RT protocol as qtm-rt 3.x does on QTM's little-endian port
(22223), so the ground station's ``qtm:HOST`` MoCap source (qtm-rt) reads it
exactly as it reads Qualisys QTM. Every packet is ``<II`` (total size
including this 8-byte header, packet type) then the body. Types: 0 Error,
1 Command, 2 XML, 3 Data, 4 NoMoreData, 5 C3DFile, 6 Event, 7 Discover,
8 QTMFile. Command/Error/XML bodies are NUL-terminated text. The server
greets with "QTM RT Interface connected", answers ``version``, ``byteorder``,
``qtmversion``, ``getparameters 6d`` (XML with the body names) and
``streamframes <frames> 6d`` / ``streamframes stop``.

A Data packet is ``<qII`` (timestamp in microseconds, frame number,
component count) and per component ``<II`` (component size including this
header, type; 6D is type 5), then for 6D ``<ihh`` (body count, 2D drop rate,
out-of-sync rate) and per body ``<3f`` x, y, z in mm and ``<9f`` the rotation
matrix column by column. An untracked body is all NaN, as QTM sends it.

Two ways to feed it:

- ``rate_hz`` set: it streams :attr:`QtmRtServer.bodies` at that rate on its
  own clock (tests change them with :meth:`QtmRtServer.set_body`);
- ``rate_hz=None``: it streams only what :meth:`QtmRtServer.publish` hands it,
  one Data packet per :class:`~phasebal.mocap.Frame`, timestamped with the
  frame's own (simulated) time: the swarm simulation's MoCap frames.

Every frame goes to every client that asked for a stream, whatever frame
rate it asked for (``allframes``, ``frequency:n``: all frames).
"""

from __future__ import annotations

import asyncio
import math
import struct
import threading
from collections.abc import Sequence
from dataclasses import dataclass

from ..mocap.frame import Frame
from ..mocap.qtm import QTM_PORT
from ..mocap.rotation import matrix_from_quaternion
from .backend import SitlError

HEADER = struct.Struct("<II")
DATA_HEADER = struct.Struct("<qII")
COMPONENT_HEADER = struct.Struct("<II")
SIX_D_HEADER = struct.Struct("<ihh")
SIX_D_BODY = struct.Struct("<3f9f")

PACKET_ERROR, PACKET_COMMAND, PACKET_XML, PACKET_DATA, PACKET_NO_MORE_DATA = 0, 1, 2, 3, 4
COMPONENT_6D = 5
WELCOME = "QTM RT Interface connected"
DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = QTM_PORT
MM_PER_M = 1000.0
#: Bytes queued to a client that reads too slowly before frames to it are dropped.
_MAX_BACKLOG = 1 << 20

IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


class MocapPortInUseError(SitlError):
    """The QTM RT server's TCP port could not be bound."""


@dataclass
class ServedBody:
    """One rigid body as the server streams it: position in mm, rotation matrix by rows."""

    name: str
    position_mm: tuple[float, float, float] | None  # None: untracked (NaN on the wire)
    rotation_rows: tuple = IDENTITY
    enabled: bool = True


def packet(packet_type: int, body: bytes) -> bytes:
    """One RT packet: size (header included) and type, little-endian, then the body."""
    return HEADER.pack(HEADER.size + len(body), packet_type) + body


def text_packet(packet_type: int, text: str) -> bytes:
    """A Command, Error or XML packet: NUL-terminated text."""
    return packet(packet_type, text.encode() + b"\0")


def six_d_xml(bodies: Sequence[ServedBody], version: str = "1.25") -> str:
    """The ``GetParameters 6D`` answer, shaped like QTM's (1.21+ has <Enabled>)."""
    items = "".join(
        f"<Body><Name>{b.name}</Name><Enabled>{'true' if b.enabled else 'false'}</Enabled>"
        f'<Color R="255" G="0" B="0"/><MaximumResidual>10.0</MaximumResidual>'
        f"<Points><Point X=\"0\" Y=\"0\" Z=\"10\" Virtual=\"0\" PhysicalId=\"0\" Name=\"m1\"/>"
        f"</Points></Body>" for b in bodies)
    tag = f"QTM_Parameters_Ver_{version}"
    return f"<{tag}><The_6D><Bodies>{len(bodies)}</Bodies>{items}</The_6D></{tag}>"


def six_d_data(bodies: Sequence[ServedBody], timestamp_us: int, frame_number: int,
               drop_rate: int = 0, out_of_sync_rate: int = 0) -> bytes:
    """A Data packet carrying one 6D component with the enabled bodies."""
    streamed = [b for b in bodies if b.enabled]
    payload = SIX_D_HEADER.pack(len(streamed), drop_rate, out_of_sync_rate)
    for b in streamed:
        if b.position_mm is None:
            payload += SIX_D_BODY.pack(*([math.nan] * 12))
        else:
            r = b.rotation_rows
            column_major = [r[row][col] for col in range(3) for row in range(3)]
            payload += SIX_D_BODY.pack(*b.position_mm, *column_major)
    component = COMPONENT_HEADER.pack(COMPONENT_HEADER.size + len(payload), COMPONENT_6D)
    return packet(PACKET_DATA, DATA_HEADER.pack(timestamp_us, frame_number, 1)
                  + component + payload)


def served_bodies(frame: Frame, names: Sequence[str]) -> list[ServedBody]:
    """The bodies ``names`` of a MoCap frame (m, quaternion) as QTM serves them (mm, matrix)."""
    out = []
    for name in names:
        pose = frame.poses.get(name)
        if pose is None or not pose.is_finite():
            out.append(ServedBody(name, None))
        else:
            x, y, z = pose.position
            out.append(ServedBody(name, (x * MM_PER_M, y * MM_PER_M, z * MM_PER_M),
                                  matrix_from_quaternion(*pose.orientation)))
    return out


class QtmRtServer:
    """QTM RT server in its own thread; ``with QtmRtServer(bodies) as srv:`` (see module doc).

    ``host``/``port`` is where it listens (port 0: any free port, see
    :attr:`port`). ``silent`` accepts connections and never answers (a hung
    host). ``frames_to_send`` ends the self-clocked stream after that many
    frames (None: forever). Raises :class:`MocapPortInUseError` on start if
    the port is taken.
    """

    def __init__(self, bodies: Sequence[ServedBody], rate_hz: float | None = 200.0, *,
                 host: str = DEFAULT_HOST, port: int = 0, silent: bool = False,
                 frames_to_send: int | None = None) -> None:
        self.bodies = list(bodies)
        self.rate_hz = rate_hz
        self.host = host
        self.silent = silent
        self.frames_to_send = frames_to_send
        #: Commands received, in order (for tests).
        self.commands: list[str] = []
        #: Frames handed to :meth:`publish`, and Data packets dropped for slow clients.
        self.published = 0
        self.dropped = 0
        self.port = port
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._loop.run_forever, daemon=True,
                                        name=f"qtm-rt-{port}")
        self._server: asyncio.base_events.Server | None = None
        self._streams: set[asyncio.StreamWriter] = set()
        self._lock = threading.Lock()

    @property
    def address(self) -> str:
        """``host:port`` to give the ground station as ``qtm:host:port``."""
        return f"{self.host}:{self.port}"

    def start(self) -> QtmRtServer:
        """Bind and start serving; raises :class:`MocapPortInUseError`."""
        self._thread.start()
        try:
            asyncio.run_coroutine_threadsafe(self._start(), self._loop).result(timeout=5)
        except OSError as error:
            self._shutdown_loop()
            raise MocapPortInUseError(
                f"cannot listen on TCP {self.host}:{self.port} for the QTM RT MoCap stream "
                f"({error.strerror or error}); is QTM or another SITL running? "
                "Choose another MoCap port."
            ) from None
        return self

    def stop(self) -> None:
        """Close every connection and the listening socket (idempotent)."""
        if not self._thread.is_alive():
            return
        asyncio.run_coroutine_threadsafe(self._stop(), self._loop).result(timeout=5)
        self._shutdown_loop()

    def _shutdown_loop(self) -> None:
        self._loop.call_soon_threadsafe(self._loop.stop)
        self._thread.join(timeout=5)
        self._loop.close()

    def __enter__(self) -> QtmRtServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def set_body(self, name: str, position_mm: tuple[float, float, float] | None,
                 rotation_rows: tuple = IDENTITY) -> None:
        """Change what the next self-clocked frames carry for ``name`` (None: untracked)."""
        with self._lock:
            for b in self.bodies:
                if b.name == name:
                    b.position_mm, b.rotation_rows = position_mm, rotation_rows

    def publish(self, frame: Frame) -> None:
        """Stream one MoCap frame (any thread): its bodies by this server's body names.

        The Data packet carries ``frame.timestamp`` (s) in microseconds and
        ``frame.frame_number`` (or a running count).
        """
        with self._lock:
            self.published += 1
            number = frame.frame_number if frame.frame_number is not None else self.published
            bodies = served_bodies(frame, [b.name for b in self.bodies if b.enabled])
        data = six_d_data(bodies, int(round(frame.timestamp * 1e6)), number)
        if not self._loop.is_closed():
            try:
                self._loop.call_soon_threadsafe(self._broadcast, data)
            except RuntimeError:  # the loop closed in between: the server is stopping
                pass

    # --- loop thread ------------------------------------------------------------------
    def _broadcast(self, data: bytes) -> None:
        for writer in list(self._streams):
            if writer.is_closing():
                self._streams.discard(writer)
            elif writer.transport.get_write_buffer_size() > _MAX_BACKLOG:
                self.dropped += 1
            else:
                writer.write(data)

    async def _start(self) -> None:
        self._server = await asyncio.start_server(self._serve, self.host, self.port)
        self.port = self._server.sockets[0].getsockname()[1]

    async def _stop(self) -> None:
        if self._server is not None:
            self._server.close()
        for task in [t for t in asyncio.all_tasks() if t is not asyncio.current_task()]:
            task.cancel()

    async def _serve(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        streaming: asyncio.Task | None = None
        try:
            if self.silent:
                await reader.read()
                return
            writer.write(text_packet(PACKET_COMMAND, WELCOME))
            while True:
                size, packet_type = HEADER.unpack(await reader.readexactly(HEADER.size))
                if size < HEADER.size:
                    writer.write(text_packet(PACKET_ERROR, "Bad packet size"))
                    return
                body = await reader.readexactly(size - HEADER.size)
                if packet_type != PACKET_COMMAND:
                    writer.write(text_packet(PACKET_ERROR, "Command packet expected"))
                    continue
                command = body.rstrip(b"\0").decode(errors="replace")
                self.commands.append(command)
                words = command.lower().split()
                if words[:1] == ["version"] and len(words) == 2:
                    writer.write(text_packet(PACKET_COMMAND, f"Version set to {words[1]}"))
                elif words == ["byteorder"]:
                    writer.write(text_packet(PACKET_COMMAND, "Byte order is little endian"))
                elif words == ["qtmversion"]:
                    writer.write(text_packet(PACKET_COMMAND, "QTM Version is 2024.2 (phasebal)"))
                elif words == ["getparameters", "6d"]:
                    with self._lock:
                        writer.write(text_packet(PACKET_XML, six_d_xml(self.bodies)))
                elif words == ["streamframes", "stop"]:
                    self._streams.discard(writer)
                    if streaming is not None:
                        streaming.cancel()
                        streaming = None
                elif words[:1] == ["streamframes"] and words[2:] == ["6d"]:
                    if self.rate_hz is None:
                        self._streams.add(writer)
                    elif streaming is None:
                        streaming = asyncio.create_task(self._stream(writer))
                else:
                    writer.write(text_packet(PACKET_ERROR, f"Parse error: {command}"))
                await writer.drain()
        except (asyncio.IncompleteReadError, ConnectionError, asyncio.CancelledError):
            pass
        finally:
            self._streams.discard(writer)
            if streaming is not None:
                streaming.cancel()
            writer.close()

    async def _stream(self, writer: asyncio.StreamWriter) -> None:
        assert self.rate_hz is not None
        period = 1.0 / self.rate_hz
        frame = 0
        while self.frames_to_send is None or frame < self.frames_to_send:
            with self._lock:
                data = six_d_data(self.bodies, timestamp_us=round(frame * period * 1e6),
                                  frame_number=frame + 1)
            writer.write(data)
            await writer.drain()
            frame += 1
            await asyncio.sleep(period)
        writer.write(packet(PACKET_NO_MORE_DATA, b""))
