"""A loopback stand-in for QTM's real-time server, enough for the real qtm-rt client.

It speaks the QTM RT protocol as qtm-rt 3.x does on QTM's little-endian port:
every packet is ``<II`` (total size including this 8-byte header, packet type)
then the body. Types: 0 Error, 1 Command, 2 XML, 3 Data, 4 NoMoreData,
5 C3DFile, 6 Event, 7 Discover, 8 QTMFile. Command/Error/XML bodies are
NUL-terminated text. The server greets with "QTM RT Interface connected",
answers ``version``, ``byteorder``, ``qtmversion``, ``getparameters 6d`` (XML
with the body names) and ``streamframes <frames> 6d`` / ``streamframes stop``.

A Data packet is ``<qII`` (timestamp in microseconds, frame number,
component count) and per component ``<II`` (component size including this
header, type; 6D is type 5), then for 6D ``<ihh`` (body count, 2D drop rate,
out-of-sync rate) and per body ``<3f`` x, y, z in mm and ``<9f`` the rotation
matrix column by column. An untracked body is all NaN, as QTM sends it.
"""

from __future__ import annotations

import asyncio
import math
import struct
import threading
from dataclasses import dataclass

HEADER = struct.Struct("<II")
DATA_HEADER = struct.Struct("<qII")
COMPONENT_HEADER = struct.Struct("<II")
SIX_D_HEADER = struct.Struct("<ihh")
SIX_D_BODY = struct.Struct("<3f9f")

PACKET_ERROR, PACKET_COMMAND, PACKET_XML, PACKET_DATA, PACKET_NO_MORE_DATA = 0, 1, 2, 3, 4
COMPONENT_6D = 5
WELCOME = "QTM RT Interface connected"

IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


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


def six_d_xml(bodies: list[ServedBody], version: str = "1.25") -> str:
    """The ``GetParameters 6D`` answer, shaped like QTM's (1.21+ has <Enabled>)."""
    items = "".join(
        f"<Body><Name>{b.name}</Name><Enabled>{'true' if b.enabled else 'false'}</Enabled>"
        f'<Color R="255" G="0" B="0"/><MaximumResidual>10.0</MaximumResidual>'
        f"<Points><Point X=\"0\" Y=\"0\" Z=\"10\" Virtual=\"0\" PhysicalId=\"0\" Name=\"m1\"/>"
        f"</Points></Body>" for b in bodies)
    tag = f"QTM_Parameters_Ver_{version}"
    return f"<{tag}><The_6D><Bodies>{len(bodies)}</Bodies>{items}</The_6D></{tag}>"


def six_d_data(bodies: list[ServedBody], timestamp_us: int, frame_number: int,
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


class QtmTestServer:
    """QTM RT server on 127.0.0.1 in its own thread; ``with QtmTestServer(bodies) as srv:``.

    ``silent`` accepts connections and never answers (a hung host).
    ``frames_to_send`` stops the stream after that many frames (None: forever).
    """

    def __init__(self, bodies: list[ServedBody], rate_hz: float = 200.0, *,
                 silent: bool = False, frames_to_send: int | None = None) -> None:
        self.bodies = bodies
        self.rate_hz = rate_hz
        self.silent = silent
        self.frames_to_send = frames_to_send
        self.commands: list[str] = []
        self.port = 0
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._loop.run_forever, daemon=True)
        self._server: asyncio.base_events.Server | None = None
        self._lock = threading.Lock()

    def __enter__(self) -> QtmTestServer:
        self._thread.start()
        asyncio.run_coroutine_threadsafe(self._start(), self._loop).result(timeout=5)
        return self

    def __exit__(self, *exc: object) -> None:
        asyncio.run_coroutine_threadsafe(self._stop(), self._loop).result(timeout=5)
        self._loop.call_soon_threadsafe(self._loop.stop)
        self._thread.join(timeout=5)
        self._loop.close()

    def set_body(self, name: str, position_mm: tuple[float, float, float] | None,
                 rotation_rows: tuple = IDENTITY) -> None:
        """Change what the next frames carry for ``name`` (None: untracked)."""
        with self._lock:
            for b in self.bodies:
                if b.name == name:
                    b.position_mm, b.rotation_rows = position_mm, rotation_rows

    async def _start(self) -> None:
        self._server = await asyncio.start_server(self._serve, "127.0.0.1", 0)
        self.port = self._server.sockets[0].getsockname()[1]

    async def _stop(self) -> None:
        assert self._server is not None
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
                body = await reader.readexactly(size - HEADER.size)
                if packet_type != PACKET_COMMAND:
                    writer.write(text_packet(PACKET_ERROR, "Command packet expected"))
                    continue
                command = body.rstrip(b"\0").decode()
                self.commands.append(command)
                words = command.lower().split()
                if words[:1] == ["version"] and len(words) == 2:
                    writer.write(text_packet(PACKET_COMMAND, f"Version set to {words[1]}"))
                elif words == ["byteorder"]:
                    writer.write(text_packet(PACKET_COMMAND, "Byte order is little endian"))
                elif words == ["qtmversion"]:
                    writer.write(text_packet(PACKET_COMMAND, "QTM Version is 2024.2 (test)"))
                elif words == ["getparameters", "6d"]:
                    with self._lock:
                        writer.write(text_packet(PACKET_XML, six_d_xml(self.bodies)))
                elif words == ["streamframes", "stop"]:
                    if streaming is not None:
                        streaming.cancel()
                        streaming = None
                elif words[:1] == ["streamframes"] and words[2:] == ["6d"]:
                    if streaming is None:
                        streaming = asyncio.create_task(self._stream(writer))
                else:
                    writer.write(text_packet(PACKET_ERROR, f"Parse error: {command}"))
                await writer.drain()
        except (asyncio.IncompleteReadError, ConnectionError, asyncio.CancelledError):
            pass
        finally:
            if streaming is not None:
                streaming.cancel()
            writer.close()

    async def _stream(self, writer: asyncio.StreamWriter) -> None:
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
