"""The background threads of a flight, each supervised: MoCap poses up to the drones,
heartbeats, and the MoCap recording.

Every thread is a :class:`Supervised`: whatever ends it other than
:meth:`Supervised.stop` (an exception, a bug) is kept as its
:attr:`~Supervised.failure` with the time it happened, and the flight lands
everyone when it sees a failed or dead thread (the sequencer's
``check_failures``).

:class:`PoseStream` reads the MoCap source (the source's own thread, if any,
hands frames over by queue) and sends each drone the pose of its body at
``rate_hz`` (cflib ``send_extpose``). A body not tracked in a frame gets no
packet (the drone's MoCap timeout notices the silence; streaming.py explains
why). Frames go to the recorder by a bounded queue: recording never blocks or
kills streaming, and a recorder that falls behind drops (and counts) frames.
:class:`MocapWriter` is that recorder: its own thread, appending mocap.csv in
whole lines at least once a second. :class:`Heartbeat` sends
PB_CMD_HEARTBEAT to every drone it has not been told to :meth:`~Heartbeat.drop`.
"""

from __future__ import annotations

import csv
import io
import os
import queue
import threading
import time
import traceback
from collections.abc import Sequence
from pathlib import Path

from ..mocap import MocapError, MocapSource, MocapTimeoutError
from ..mocap.frame import Frame
from ..mocap.replay import COLUMNS as MOCAP_COLUMNS
from ..mocap.replay import frame_rows
from .link import DroneLink

#: How often the file writers push what they hold to disk (s): at least once a second.
FLUSH_PERIOD_S = 0.5


class Supervised(threading.Thread):
    """A daemon thread whose unexpected end is recorded, not lost.

    Subclasses implement :meth:`work` (return when :attr:`stopping` is set).
    :attr:`failure` is the exception that ended it (None while healthy or after a
    clean stop), :attr:`failed_at` the ``time.monotonic()`` it happened.
    """

    def __init__(self, name: str):
        super().__init__(name=name, daemon=True)
        self.stopping = threading.Event()
        self.failure: BaseException | None = None
        self.failure_text = ""
        self.failed_at: float | None = None

    def work(self) -> None:  # pragma: no cover - abstract
        """The thread's job; return when :attr:`stopping` is set."""
        raise NotImplementedError

    def run(self) -> None:
        """Run :meth:`work`, keeping whatever ends it unexpectedly."""
        try:
            self.work()
        except BaseException as err:  # noqa: BLE001 - kept for the flight to report
            self.failure = err
            self.failure_text = "".join(traceback.format_exception_only(type(err), err)).strip()
            self.failed_at = time.monotonic()

    def problem(self) -> str | None:
        """Why this thread is not doing its job, or None (stopped on purpose counts as fine)."""
        if self.failure is not None:
            return f"{self.name} failed: {self.failure_text}"
        if self.ident is not None and not self.is_alive() and not self.stopping.is_set():
            return f"{self.name} ended unexpectedly"
        return None

    def stop(self, timeout: float = 2.0) -> None:
        """Ask the thread to end and wait for it."""
        self.stopping.set()
        if self.is_alive() and threading.current_thread() is not self:
            self.join(timeout)


def _append(fd: int, text: str) -> None:
    """Append ``text`` with as few writes as the OS allows (whole lines per call)."""
    data = text.encode("utf-8")
    while data:
        written = os.write(fd, data)
        data = data[written:]


class MocapWriter(Supervised):
    """mocap.csv (``t, body, x, y, z, qx, qy, qz, qw``, see :mod:`phasebal.mocap.replay`),
    written by its own thread from a bounded queue of frames.

    :meth:`put` never blocks: with the queue full the frame is dropped and
    counted in :attr:`dropped`. Rows are appended in whole lines at least every
    :data:`FLUSH_PERIOD_S`, so a killed process leaves every frame written up to
    its last flush and no partial line.
    """

    def __init__(self, path: Path, capacity: int = 2000):
        super().__init__("phasebal-mocap-recorder")
        self.path = Path(path)
        self.frames: queue.Queue[Frame] = queue.Queue(maxsize=capacity)
        self.dropped = 0
        self.frames_written = 0
        self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_APPEND, 0o644)
        _append(self._fd, ",".join(MOCAP_COLUMNS) + "\n")

    def put(self, frame: Frame) -> None:
        """Queue one frame for the file (never blocks; drops and counts when full)."""
        try:
            self.frames.put_nowait(frame)
        except queue.Full:
            self.dropped += 1

    def _rows(self, frame: Frame) -> str:
        text = io.StringIO()
        csv.writer(text, lineterminator="\n").writerows(frame_rows(frame))
        return text.getvalue()

    def _drain(self) -> None:
        batch = []
        while True:
            try:
                batch.append(self._rows(self.frames.get_nowait()))
            except queue.Empty:
                break
        if batch:
            _append(self._fd, "".join(batch))
            self.frames_written += len(batch)

    def work(self) -> None:
        """Append what the queue holds every FLUSH_PERIOD_S; close the file at the end."""
        try:
            while not self.stopping.wait(FLUSH_PERIOD_S):
                self._drain()
            self._drain()
        finally:
            os.close(self._fd)


class PoseStream(Supervised):
    """MoCap -> ``send_extpose`` for every link, at most ``rate_hz`` per drone.

    ``recorder`` gets every frame read (its :meth:`MocapWriter.put` never blocks).
    :attr:`error` is the MoCap source's last error (a timeout is kept and
    retried; any other MoCap error ends the stream and is its :attr:`failure`).
    """

    def __init__(self, mocap: MocapSource, links: Sequence[DroneLink], rate_hz: float,
                 recorder: MocapWriter | None = None):
        super().__init__("phasebal-poses")
        self.mocap = mocap
        self.links = list(links)
        self.period = 1.0 / rate_hz
        self.recorder = recorder
        self.error: MocapError | None = None
        self.latest: Frame | None = None
        self.last_seen: dict[str, float] = {}
        self.frames = 0
        self.sent = 0
        self.send_errors = 0
        self._lock = threading.Lock()

    def positions(self) -> dict[str, tuple[float, float, float]]:
        """Latest tracked MoCap position (m) of each drone, by drone name."""
        with self._lock:
            frame = self.latest
        out = {}
        if frame is not None:
            for link in self.links:
                pose = frame.poses.get(link.body)
                if pose is not None:
                    out[link.name] = pose.position
        return out

    def work(self) -> None:
        """Read frames, hand them to the recorder, send the poses (until :meth:`stop`)."""
        next_send = 0.0
        while not self.stopping.is_set():
            try:
                frame = self.mocap.next_frame(timeout=0.5)
            except MocapTimeoutError as err:
                self.error = err  # the flight decides; keep trying
                continue
            except MocapError as err:
                self.error = err
                raise
            self.error = None
            now = time.monotonic()
            with self._lock:
                self.latest = frame
            self.frames += 1
            if self.recorder is not None:
                self.recorder.put(frame)
            if now < next_send:
                continue
            next_send = max(next_send + self.period, now - self.period)
            for link in self.links:
                pose = frame.poses.get(link.body)
                if pose is None:
                    continue
                self.last_seen[link.name] = now
                try:
                    link.send_pose(pose.x, pose.y, pose.z, pose.qx, pose.qy, pose.qz, pose.qw)
                    self.sent += 1
                except Exception:  # noqa: BLE001 - a closed link: the flight notices the silence
                    self.send_errors += 1


class Heartbeat(Supervised):
    """PB_CMD_HEARTBEAT to every link every ``period_s``, except those :meth:`drop` ped.

    A drone the ground has lost gets no more heartbeats, so that its own
    heartbeat failsafe fires even if it still hears the ground.
    """

    def __init__(self, links: Sequence[DroneLink], mission_id: int, period_s: float):
        super().__init__("phasebal-heartbeat")
        self.links = list(links)
        self.mission_id = mission_id
        self.period_s = period_s
        self.sent = 0
        self.send_errors = 0
        self.dropped: dict[str, float] = {}  # drone name -> time.monotonic() of the drop
        self._lock = threading.Lock()

    def drop(self, name: str) -> None:
        """Stop heartbeats to drone ``name`` (for good)."""
        with self._lock:
            self.dropped.setdefault(name, time.monotonic())

    def work(self) -> None:
        """Send heartbeats until :meth:`stop`."""
        while not self.stopping.wait(self.period_s):
            with self._lock:
                targets = [link for link in self.links if link.name not in self.dropped]
            for link in targets:
                try:
                    link.heartbeat(self.mission_id)
                    self.sent += 1
                except Exception:  # noqa: BLE001 - a closed link: the flight notices the silence
                    self.send_errors += 1
