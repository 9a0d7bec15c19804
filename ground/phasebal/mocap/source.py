"""The one interface every MoCap source implements, and the errors a user can act on."""

from __future__ import annotations

import queue
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Iterable, Iterator

from .frame import Frame
from .stats import MocapStats


class MocapError(Exception):
    """Base of every MoCap failure; the message says what to check."""


class MocapSpecError(MocapError, ValueError):
    """A ``KIND:ADDRESS`` MoCap string that cannot be parsed."""


class MocapUnavailableError(MocapError):
    """The Python package a MoCap kind needs is not installed (or has no wheel here)."""


class MocapConnectError(MocapError):
    """The MoCap host cannot be reached, refuses us, or sends no frames."""

    def __init__(self, host: str, detail: str, hint: str) -> None:
        self.host = host
        self.detail = detail
        self.hint = hint
        super().__init__(f"cannot stream MoCap from {host}: {detail}. {hint}")


class MocapTimeoutError(MocapError):
    """No frame arrived within the timeout while streaming."""


class MocapEndedError(MocapError):
    """The source has no more frames (a replay reached the end of its file)."""


class MissingBodyError(MocapError):
    """Bodies the flight needs are not tracked when it starts.

    ``missing`` are the required names without a pose; of these, ``unknown``
    are not even defined in the MoCap system. ``seen`` are the names tracked.
    """

    def __init__(self, source: str, missing: Iterable[str], seen: Iterable[str],
                 unknown: Iterable[str] = ()) -> None:
        self.source = source
        self.missing = tuple(missing)
        self.seen = tuple(seen)
        self.unknown = tuple(unknown)
        parts = [f"MoCap {source} does not track {', '.join(self.missing)}"]
        parts.append(f"(tracked: {', '.join(self.seen) if self.seen else 'none'})")
        msg = " ".join(parts) + "."
        if self.unknown:
            msg += (f" Not defined in the MoCap system at all: {', '.join(self.unknown)} -"
                    " name the rigid bodies exactly as the drones in the swarm file.")
        msg += (" Check that each drone is inside the capture volume with its markers"
                " visible, and that its rigid body is enabled.")
        super().__init__(msg)


class MocapSource(ABC):
    """A stream of :class:`Frame` s from one MoCap system.

    Use as a context manager (``with open_mocap(spec) as mocap:``) or call
    :meth:`open` / :meth:`close`. :meth:`next_frame` blocks for the next
    frame; iterating yields frames until the source ends. Every frame passes
    through :attr:`stats`. All methods are called from one (the caller's)
    thread; sources that need their own thread hand frames over through a
    queue internally.
    """

    kind: str = "abstract"

    def __init__(self, name: str, *, source_clock: bool, expected: Iterable[str] = ()) -> None:
        self.name = name
        self.stats = MocapStats(expected, source_clock=source_clock)
        self._is_open = False
        self._latest: Frame | None = None

    @property
    def body_names(self) -> tuple[str, ...]:
        """Bodies the source knows of (those defined in the MoCap system, once known)."""
        latest = self._latest
        return tuple(latest.poses) if latest is not None else ()

    @property
    def is_open(self) -> bool:
        """True between a successful :meth:`open` and :meth:`close`."""
        return self._is_open

    def open(self) -> MocapSource:
        """Connect and start streaming; raises :class:`MocapConnectError` when it cannot."""
        if not self._is_open:
            self._open()
            self._is_open = True
        return self

    def close(self) -> None:
        """Stop streaming and release the connection; safe to call twice."""
        if self._is_open:
            self._is_open = False
            self._close()

    def next_frame(self, timeout: float = 1.0) -> Frame:
        """Next frame in order; raises :class:`MocapTimeoutError` after ``timeout`` s."""
        if not self._is_open:
            self.open()
        frame = self._read(timeout)
        self._latest = frame
        return frame

    def latest_frame(self) -> Frame | None:
        """The last frame :meth:`next_frame` returned, or None."""
        return self._latest

    def frames(self, timeout: float = 1.0) -> Iterator[Frame]:
        """Yield frames until the source ends (a live source never ends)."""
        while True:
            try:
                yield self.next_frame(timeout)
            except MocapEndedError:
                return

    def __iter__(self) -> Iterator[Frame]:
        return self.frames()

    def preflight(self, required: Iterable[str], timeout: float = 2.0) -> Frame:
        """Wait until one frame tracks every ``required`` body; return that frame.

        Raises :class:`MissingBodyError` naming the bodies still missing in the
        last frame when ``timeout`` s pass without such a frame.
        """
        required = tuple(required)
        self.stats.expect(required)
        deadline = time.monotonic() + timeout
        frame: Frame | None = None
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0 and frame is not None:
                break
            try:
                frame = self.next_frame(max(remaining, 0.01))
            except MocapTimeoutError:
                if frame is None:
                    raise MocapTimeoutError(
                        f"no MoCap frame at all from {self.name} within {timeout:.1f} s:"
                        " start the capture (QTM: a measurement or RT from file) and check"
                        " that it streams rigid bodies (6DOF)") from None
                break
            if not frame.missing(required):
                return frame
        missing = frame.missing(required)
        if missing:
            raise MissingBodyError(self.name, missing, sorted(frame.tracked),
                                   unknown=[n for n in missing if n not in frame.poses])
        return frame

    def __enter__(self) -> MocapSource:
        return self.open()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.name}>"

    @abstractmethod
    def _open(self) -> None:
        """Connect; raise MocapConnectError / MocapUnavailableError."""

    @abstractmethod
    def _close(self) -> None:
        """Disconnect."""

    @abstractmethod
    def _read(self, timeout: float) -> Frame:
        """Block for the next frame; it must already be accounted in stats."""


class ThreadedMocapSource(MocapSource):
    """A source whose frames are produced on its own thread and handed over by a queue.

    The producer calls :meth:`_publish`; when the consumer falls behind, the
    oldest frame is dropped (a pose is worth sending only while it is fresh)
    and counted in ``stats.queue_overflows``. A producer failure is passed on
    with :meth:`_fail` and raised by the consumer's next read.
    """

    def __init__(self, name: str, *, source_clock: bool, expected: Iterable[str] = (),
                 queue_size: int = 64) -> None:
        super().__init__(name, source_clock=source_clock, expected=expected)
        self._frames: queue.Queue[Frame] = queue.Queue(maxsize=queue_size)
        self._failure: MocapError | None = None
        self._handover_lock = threading.Lock()

    def _publish(self, frame: Frame) -> None:
        self.stats.update(frame)
        with self._handover_lock:
            if self._frames.full():
                try:
                    self._frames.get_nowait()
                    self.stats.count_overflow()
                except queue.Empty:
                    pass
            self._frames.put_nowait(frame)

    def _fail(self, error: MocapError) -> None:
        self._failure = error

    def _read(self, timeout: float) -> Frame:
        deadline = time.monotonic() + timeout
        while True:
            try:
                return self._frames.get(timeout=min(0.05, max(deadline - time.monotonic(), 0)))
            except queue.Empty:
                if self._failure is not None:
                    raise self._failure from None
                if time.monotonic() >= deadline:
                    raise MocapTimeoutError(
                        f"no MoCap frame from {self.name} for {timeout:.1f} s: is the MoCap"
                        " system still capturing?") from None
