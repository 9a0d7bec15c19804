"""A MoCap source fed by a callable: how the swarm simulation's MoCap plugs in."""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Iterable

from .frame import Frame
from .source import MocapSource, MocapTimeoutError


class SimulatedMocap(MocapSource):
    """Frames from ``poll()``, called on the caller's thread at each :meth:`next_frame`.

    ``poll`` returns the current :class:`Frame` (timestamp on the simulation
    clock, s) or None when it has none yet. With ``rate_hz`` the source paces
    itself to that frame rate on the wall clock, as a real MoCap would;
    without it, it returns as fast as ``poll`` does (for tests and
    faster-than-real-time runs).
    """

    kind = "sim"

    def __init__(self, poll: Callable[[], Frame | None], *, rate_hz: float | None = None,
                 name: str = "sim", expected: Iterable[str] = ()) -> None:
        super().__init__(name, source_clock=False, expected=expected)
        if rate_hz is not None and not rate_hz > 0:
            raise ValueError(f"rate_hz must be positive, got {rate_hz}")
        self._poll = poll
        self._period = 1.0 / rate_hz if rate_hz else 0.0
        self._next_due = math.nan

    def _open(self) -> None:
        self._next_due = time.monotonic()

    def _close(self) -> None:
        pass

    def _read(self, timeout: float) -> Frame:
        deadline = time.monotonic() + timeout
        if self._period:
            wait = self._next_due - time.monotonic()
            if wait > 0:
                time.sleep(wait)
            self._next_due = max(self._next_due + self._period, time.monotonic() - self._period)
        while True:
            frame = self._poll()
            if frame is not None:
                break
            if time.monotonic() >= deadline:
                raise MocapTimeoutError(f"the simulated MoCap {self.name} gave no frame"
                                        f" for {timeout:.1f} s")
            time.sleep(0.001)
        if not math.isfinite(frame.received) or not frame.source:
            frame = dataclasses.replace(
                frame,
                received=frame.received if math.isfinite(frame.received) else time.monotonic(),
                source=frame.source or self.name)
        self.stats.update(frame)
        return frame
