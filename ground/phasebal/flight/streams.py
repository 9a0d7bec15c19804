"""The two background streams of a flight: MoCap poses up to the drones, heartbeats.

:class:`PoseStream` is one thread: it reads the MoCap source (the source's
own thread, if any, hands frames over by queue), records every frame, and
sends each drone the pose of its body at ``rate_hz`` (cflib
``send_extpose``). A body not tracked in a frame gets no packet (the drone's
MoCap timeout notices the silence; streaming.py explains why).
:class:`Heartbeat` is one thread sending PB_CMD_HEARTBEAT to every drone.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Sequence

from ..mocap import MocapError, MocapRecorder, MocapSource, MocapTimeoutError
from ..mocap.frame import Frame
from .link import DroneLink


class PoseStream(threading.Thread):
    """MoCap -> ``send_extpose`` for every link, at most ``rate_hz`` per drone."""

    def __init__(self, mocap: MocapSource, links: Sequence[DroneLink], rate_hz: float,
                 recorder: MocapRecorder | None = None):
        super().__init__(name="phasebal-poses", daemon=True)
        self.mocap = mocap
        self.links = list(links)
        self.period = 1.0 / rate_hz
        self.recorder = recorder
        self.error: MocapError | None = None
        self.latest: Frame | None = None
        self.last_seen: dict[str, float] = {}
        self.frames = 0
        self.sent = 0
        self._stop_event = threading.Event()
        self._lock = threading.Lock()

    def stop(self) -> None:
        """Stop after the current frame and wait for the thread."""
        self._stop_event.set()
        if self.is_alive():
            self.join(2.0)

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

    def run(self) -> None:
        """Read frames, record them, send the poses (until :meth:`stop`)."""
        next_send = 0.0
        while not self._stop_event.is_set():
            try:
                frame = self.mocap.next_frame(timeout=0.5)
            except MocapTimeoutError as err:
                self.error = err  # the flight decides; keep trying
                continue
            except MocapError as err:
                self.error = err
                return
            self.error = None
            now = time.monotonic()
            with self._lock:
                self.latest = frame
            self.frames += 1
            if self.recorder is not None:
                self.recorder.record(frame)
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
                    pass


class Heartbeat(threading.Thread):
    """PB_CMD_HEARTBEAT to every link every ``period_s`` while running."""

    def __init__(self, links: Sequence[DroneLink], mission_id: int, period_s: float):
        super().__init__(name="phasebal-heartbeat", daemon=True)
        self.links = list(links)
        self.mission_id = mission_id
        self.period_s = period_s
        self._stop_event = threading.Event()

    def stop(self) -> None:
        """Stop sending and wait for the thread."""
        self._stop_event.set()
        if self.is_alive():
            self.join(2.0)

    def run(self) -> None:
        """Send heartbeats until :meth:`stop`."""
        while not self._stop_event.wait(self.period_s):
            for link in self.links:
                try:
                    link.heartbeat(self.mission_id)
                except Exception:  # noqa: BLE001 - a closed link: the flight notices the silence
                    pass
