"""Recording MoCap frames to CSV and replaying them as a MoCap source.

The file is one row per body per frame, columns ``t, body, x, y, z, qx, qy,
qz, qw``: t in s on the source's clock, position in m (world frame),
quaternion body-to-world. A body defined but not tracked in a frame is a row
of ``nan``. Numbers are written with Python's shortest round-trip ``repr``
so a replay reproduces the recorded floats exactly. A run directory holds the
file as ``mocap.csv``.
"""

from __future__ import annotations

import csv
import math
import time
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import TextIO

from .frame import BodyPose, Frame
from .source import MocapConnectError, MocapEndedError, MocapError, MocapSource

COLUMNS = ("t", "body", "x", "y", "z", "qx", "qy", "qz", "qw")
RUN_FILE_NAME = "mocap.csv"


def mocap_file(path: str | Path) -> Path:
    """The CSV file of a run: ``path`` itself, or ``path/mocap.csv`` for a run directory."""
    path = Path(path)
    if path.is_dir() or path.suffix == "":
        return path / RUN_FILE_NAME
    return path


def frame_rows(frame: Frame) -> list[tuple[str, ...]]:
    """The CSV rows of one frame, one per body (an untracked body: a row of ``nan``)."""
    t = repr(float(frame.timestamp))
    rows = []
    for name, pose in frame.poses.items():
        values = (pose.x, pose.y, pose.z, pose.qx, pose.qy, pose.qz, pose.qw) \
            if pose is not None else (math.nan,) * 7
        rows.append((t, name, *(repr(float(v)) for v in values)))
    return rows


class MocapRecorder:
    """Appends frames to a MoCap CSV; use as a context manager or call :meth:`close`."""

    def __init__(self, path: str | Path) -> None:
        self.path = mocap_file(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file: TextIO | None = self.path.open("w", newline="", encoding="utf-8")
        self._writer = csv.writer(self._file, lineterminator="\n")
        self._writer.writerow(COLUMNS)
        self.frames_written = 0

    def record(self, frame: Frame) -> None:
        """Write every body of ``frame`` (untracked ones as nan rows)."""
        if self._file is None:
            raise MocapError(f"the recorder for {self.path} is closed")
        self._writer.writerows(frame_rows(frame))
        self.frames_written += 1

    def flush(self) -> None:
        """Push buffered rows to the file."""
        if self._file is not None:
            self._file.flush()

    def close(self) -> None:
        """Flush and close the file."""
        if self._file is not None:
            self._file.close()
            self._file = None

    def __enter__(self) -> MocapRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class ReplayMocap(MocapSource):
    """Frames of a recorded run, in order; ends with :class:`MocapEndedError`.

    With ``realtime`` the frames come at their recorded pace (scaled by
    ``speed``); without, as fast as they are read.
    """

    kind = "replay"

    def __init__(self, path: str | Path, realtime: bool = True, *, speed: float = 1.0,
                 expected: Iterable[str] = ()) -> None:
        self.path = mocap_file(path)
        super().__init__(f"replay:{self.path}", source_clock=False, expected=expected)
        if not speed > 0:
            raise ValueError(f"speed must be positive, got {speed}")
        self.realtime = realtime
        self.speed = speed
        self._file: TextIO | None = None
        self._rows: Iterator[list[str]] | None = None
        self._pending: list[str] | None = None
        self._line = 1
        self._clock_origin: tuple[float, float] | None = None

    def _open(self) -> None:
        try:
            self._file = self.path.open(newline="", encoding="utf-8")
        except OSError as exc:
            raise MocapConnectError(str(self.path), exc.strerror or str(exc),
                                    "Give a run directory holding mocap.csv or the CSV file"
                                    " itself") from None
        rows = csv.reader(self._file)
        self._rows = rows
        header = next(rows, None)
        if header is None or tuple(h.strip() for h in header) != COLUMNS:
            self._file.close()
            raise MocapConnectError(str(self.path), f"the header is {header}, not"
                                    f" {','.join(COLUMNS)}", "Is this a MoCap recording?")
        self._pending = None
        self._line = 1
        self._clock_origin = None

    def _close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None

    def _next_row(self) -> list[str] | None:
        if self._pending is not None:
            row, self._pending = self._pending, None
            return row
        assert self._rows is not None
        for row in self._rows:
            self._line += 1
            if row:
                if len(row) != len(COLUMNS):
                    raise MocapError(f"{self.path}:{self._line}: {len(row)} columns, expected"
                                     f" {len(COLUMNS)}")
                return row
        return None

    def _read(self, timeout: float) -> Frame:
        first = self._next_row()
        if first is None:
            raise MocapEndedError(f"end of the recording {self.path}")
        rows = [first]
        while (row := self._next_row()) is not None:
            if row[0] != first[0]:
                self._pending = row
                break
            rows.append(row)
        try:
            t = float(first[0])
            poses: dict[str, BodyPose | None] = {}
            for row in rows:
                pose = BodyPose(*(float(v) for v in row[2:]))
                poses[row[1]] = pose if pose.is_finite() else None
        except ValueError as exc:
            raise MocapError(f"{self.path} near line {self._line}: {exc}") from None
        if self.realtime:
            now = time.monotonic()
            if self._clock_origin is None:
                self._clock_origin = (now, t)
            wall0, t0 = self._clock_origin
            wait = wall0 + (t - t0) / self.speed - now
            if wait > 0:
                time.sleep(wait)
        frame = Frame(timestamp=t, poses=poses, received=time.monotonic(), source=self.name)
        self.stats.update(frame)
        return frame
