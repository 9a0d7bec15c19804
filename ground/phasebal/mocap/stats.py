"""Per-body tracking statistics of a MoCap stream: rate, dropouts, longest gap, latency."""

from __future__ import annotations

import math
import threading
from collections.abc import Iterable
from dataclasses import dataclass

from .frame import Frame


@dataclass(frozen=True)
class BodyStats:
    """Tracking record of one body over the frames a source has delivered.

    ``rate_hz`` counts tracked frames per second of source time (between the
    body's first and last tracked frame). ``longest_gap_s`` is the longest
    source-time interval between consecutive poses (one frame period for a
    clean stream), counting the one still running and, for a body never
    tracked, the whole stream. Latencies are receive time
    minus frame timestamp with the clock offset removed by taking the smallest
    difference seen as zero: they measure delay *above the best frame*
    (network queueing, a busy MoCap PC), not absolute latency, and are None
    when the source stamps frames on arrival.
    """

    name: str
    frames_seen: int
    frames_missing: int
    rate_hz: float
    longest_gap_s: float
    latency_mean_s: float | None
    latency_max_s: float | None

    @property
    def dropout_fraction(self) -> float:
        """Fraction of frames in which the body had no pose."""
        total = self.frames_seen + self.frames_missing
        return self.frames_missing / total if total else 0.0


class _BodyRecord:
    __slots__ = ("seen", "missing", "first_t", "last_t", "longest_gap", "delay_sum", "delay_max")

    def __init__(self) -> None:
        self.seen = 0
        self.missing = 0
        self.first_t = math.nan
        self.last_t = math.nan
        self.longest_gap = 0.0
        self.delay_sum = 0.0
        self.delay_max = -math.inf


class MocapStats:
    """Accumulates :class:`BodyStats` frame by frame; thread-safe.

    ``expected`` bodies (e.g. those of the swarm file) are counted missing in
    every frame that lacks them, even if the source never reported them.
    ``source_clock`` says whether frame timestamps come from the MoCap system
    (so latency can be measured) or were stamped on arrival.
    """

    def __init__(self, expected: Iterable[str] = (), source_clock: bool = True) -> None:
        self._lock = threading.Lock()
        self._expected = tuple(expected)
        self._source_clock = source_clock
        self._bodies: dict[str, _BodyRecord] = {name: _BodyRecord() for name in self._expected}
        self.frames = 0
        self.queue_overflows = 0
        self._first_frame_t = math.nan
        self._last_frame_t = math.nan
        self._delay_min = math.inf

    def expect(self, names: Iterable[str]) -> None:
        """Add bodies that must be in every frame."""
        with self._lock:
            for name in names:
                self._bodies.setdefault(name, _BodyRecord())

    def count_overflow(self) -> None:
        """Record a frame dropped because the consumer fell behind."""
        with self._lock:
            self.queue_overflows += 1

    def update(self, frame: Frame) -> None:
        """Account for one frame."""
        t = frame.timestamp
        delay = frame.received - t if self._source_clock else math.nan
        with self._lock:
            if self.frames == 0:
                self._first_frame_t = t
            self.frames += 1
            self._last_frame_t = t
            if math.isfinite(delay):
                self._delay_min = min(self._delay_min, delay)
            for name in frame.poses:
                self._bodies.setdefault(name, _BodyRecord())
            for name, rec in self._bodies.items():
                if frame.poses.get(name) is None:
                    rec.missing += 1
                    continue
                since = rec.last_t if rec.seen else self._first_frame_t
                rec.longest_gap = max(rec.longest_gap, t - since)
                if not rec.seen:
                    rec.first_t = t
                rec.seen += 1
                rec.last_t = t
                if math.isfinite(delay):
                    rec.delay_sum += delay
                    rec.delay_max = max(rec.delay_max, delay)

    def body(self, name: str) -> BodyStats:
        """Statistics of one body (all zero for a body never heard of)."""
        with self._lock:
            return self._snapshot(name, self._bodies.get(name, _BodyRecord()))

    def bodies(self) -> dict[str, BodyStats]:
        """Statistics of every body seen or expected, by name."""
        with self._lock:
            return {name: self._snapshot(name, rec) for name, rec in self._bodies.items()}

    def frame_rate_hz(self) -> float:
        """Frames per second of source time over the whole stream."""
        with self._lock:
            span = self._last_frame_t - self._first_frame_t
            return (self.frames - 1) / span if self.frames > 1 and span > 0 else 0.0

    def summary(self) -> str:
        """Multi-line status dump: one line per body."""
        lines = [f"{self.frames} frames, {self.frame_rate_hz():.1f} Hz, "
                 f"{self.queue_overflows} dropped by a slow consumer"]
        for s in self.bodies().values():
            lat = ("" if s.latency_max_s is None or s.latency_mean_s is None
                   else f", delay above best {1e3 * s.latency_mean_s:.1f} ms mean "
                        f"{1e3 * s.latency_max_s:.1f} ms max")
            lines.append(f"  {s.name}: {s.frames_seen} tracked, {s.frames_missing} missing "
                         f"({100 * s.dropout_fraction:.1f} %), {s.rate_hz:.1f} Hz, "
                         f"longest gap {1e3 * s.longest_gap_s:.0f} ms{lat}")
        return "\n".join(lines)

    def _snapshot(self, name: str, rec: _BodyRecord) -> BodyStats:
        if rec.seen:
            running_gap = self._last_frame_t - rec.last_t
        elif self.frames:
            running_gap = self._last_frame_t - self._first_frame_t
        else:
            running_gap = 0.0
        span = rec.last_t - rec.first_t
        rate = (rec.seen - 1) / span if rec.seen > 1 and span > 0 else 0.0
        has_delay = rec.seen and math.isfinite(self._delay_min) and rec.delay_max > -math.inf
        return BodyStats(
            name=name,
            frames_seen=rec.seen,
            frames_missing=rec.missing,
            rate_hz=rate,
            longest_gap_s=max(rec.longest_gap, running_gap),
            latency_mean_s=(rec.delay_sum / rec.seen - self._delay_min) if has_delay else None,
            latency_max_s=(rec.delay_max - self._delay_min) if has_delay else None,
        )
