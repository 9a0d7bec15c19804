"""The run directory, written as the flight goes.

:class:`RunWriter` is a supervised thread that, every
:data:`~phasebal.flight.streams.FLUSH_PERIOD_S` (at least once a second),
appends the new rows of ``telemetry.csv`` (law samples whose pose samples
have arrived) and ``status.csv`` (every PB_STATUS frame), and rewrites
``metadata.json`` when it changed (the sequencer also asks for it at every
phase). Rows are appended in whole lines, and metadata.json is replaced
atomically, so a ground process killed at any instant leaves a run directory
that ``phasebal report`` reads: everything up to the last flush, no partial
line, a metadata.json naming the phase it was in.

At the end of a flight :meth:`RunWriter.finish` drains once more and the
sequencer rewrites telemetry.csv whole, in time order and with the final
clock alignment (:meth:`~phasebal.flight.telemetry_log.TelemetryLog.table`).
"""

from __future__ import annotations

import json
import math
import os
import threading
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from .link import DroneLink
from .streams import FLUSH_PERIOD_S, Supervised, _append
from .telemetry_log import COLUMNS as TELEMETRY_COLUMNS
from .telemetry_log import TelemetryLog

#: Columns of status.csv after ``t`` and ``agent`` (PB_STATUS fields).
STATUS_FIELDS = ("state", "curve_phase", "u", "e_norm", "battery_mv", "fresh_peers",
                 "beacon_loss", "last_error", "flags", "position")
STATUS_COLUMNS = ("t", "agent", *STATUS_FIELDS)


def _cell(value: Any) -> str:
    if isinstance(value, bool):
        return str(int(value))
    if isinstance(value, float):
        return f"{value:.9g}" if math.isfinite(value) else ("nan" if math.isnan(value)
                                                            else repr(value))
    return str(value)


def csv_lines(rows: Sequence[Sequence[Any]]) -> str:
    """Rows as CSV text (no quoting needed: names and numbers only), one line each."""
    return "".join(",".join(_cell(v) for v in row) + "\n" for row in rows)


def write_json_atomically(path: Path, data: dict[str, Any]) -> None:
    """Replace ``path`` by ``data`` as JSON so that a reader never sees half a file."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, default=str) + "\n", encoding="utf-8")
    os.replace(tmp, path)


def write_text_atomically(path: Path, text: str) -> None:
    """Replace ``path`` by ``text`` (a rename: the old content stays until the new is whole)."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


class RunWriter(Supervised):
    """telemetry.csv, status.csv and metadata.json of one flight, written as it goes.

    ``links()`` gives the open links (none before connecting), ``metadata()``
    the current metadata dict, ``t0`` the run's ``time.monotonic()`` origin.
    """

    def __init__(self, run_dir: Path, telemetry: TelemetryLog,
                 links: Callable[[], Sequence[DroneLink]],
                 metadata: Callable[[], dict[str, Any]], t0: float):
        super().__init__("phasebal-run-writer")
        self.run_dir = Path(run_dir)
        self.telemetry = telemetry
        self.links = links
        self.metadata = metadata
        self.t0 = t0
        self.rows_written = 0
        self.status_written = 0
        self._status_cursor: dict[str, int] = {}
        self._last_meta = ""
        self._wake = threading.Event()
        self._write_lock = threading.Lock()
        flags = os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_APPEND
        self._telemetry_fd = os.open(self.run_dir / "telemetry.csv", flags, 0o644)
        self._status_fd = os.open(self.run_dir / "status.csv", flags, 0o644)
        _append(self._telemetry_fd, ",".join(TELEMETRY_COLUMNS) + "\n")
        _append(self._status_fd, ",".join(STATUS_COLUMNS) + "\n")

    def request_metadata(self) -> None:
        """Write metadata.json now (a phase changed); returns at once."""
        self._wake.set()

    def flush(self) -> None:
        """Append what is new and rewrite metadata.json if it changed (any thread)."""
        with self._write_lock:
            if self._telemetry_fd < 0:
                return
            rows = self.telemetry.new_rows(self.t0)
            if rows:
                _append(self._telemetry_fd, csv_lines(rows))
                self.rows_written += len(rows)
            status = []
            for link in self.links():
                start = self._status_cursor.get(link.name, 0)
                history = list(link.history[start:])
                self._status_cursor[link.name] = start + len(history)
                status += [(round(t - self.t0, 4), link.name, *(pkt[k] for k in STATUS_FIELDS))
                           for t, pkt in history]
            if status:
                status.sort(key=lambda r: r[0])
                _append(self._status_fd, csv_lines(status))
                self.status_written += len(status)
            meta = self.metadata()
            text = json.dumps(meta, sort_keys=True, default=str)
            if text != self._last_meta:
                write_json_atomically(self.run_dir / "metadata.json", meta)
                self._last_meta = text

    def work(self) -> None:
        """Flush every FLUSH_PERIOD_S, or at once when asked (a phase changed)."""
        while not self.stopping.is_set():
            self._wake.wait(FLUSH_PERIOD_S)
            self._wake.clear()
            self.flush()

    def finish(self) -> None:
        """Stop the thread, flush the rest and close the files (safe to call twice)."""
        self.stop()
        try:
            self.flush()
        finally:
            with self._write_lock:
                for fd in (self._telemetry_fd, self._status_fd):
                    if fd >= 0:
                        os.close(fd)
                self._telemetry_fd = self._status_fd = -1
