"""Flight telemetry: the app's log group and the state estimate, logged by cflib, into a run.

Two log blocks per drone, both at ``telemetry_hz`` (10 ms resolution):

- ``pb_law``: ``phasebal.{psi,u,e,theta}`` (float), ``phasebal.lawTick`` (uint32,
  the drone tick of the law step those four belong to), ``phasebal.{state,
  npeers,lastErr,loss}`` (uint8): 24 of 26 bytes;
- ``pb_pose``: ``stateEstimate.{x,y,z,yaw}`` and ``pm.vbat`` (float): 20 bytes.

Every sample is kept raw (drone timestamp, ground receive time). The run's
telemetry table is written as the flight goes (:meth:`TelemetryLog.new_rows`:
each law sample once the drone's pose samples cover its instant) and once
more, whole and in time order, at the end (:meth:`TelemetryLog.table`).
Time alignment: each drone logs on its own clock. Its offset to the ground
clock is the smallest (receive time - drone timestamp) seen, i.e. the packet
that was least delayed; a law sample's time is then its ``lawTick`` on that
clock, so the phases of different drones are compared at the instants the law
computed them. Rows written during the flight use the offset known then
(it only ever shrinks by the delay of a less delayed packet, a few ms).

A failure inside a log callback (on cflib's thread) is kept as
:attr:`TelemetryLog.failure` for the flight to report and land on.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..protocol import state_name
from ..telemetry import BASE_COLUMNS, Telemetry, write_telemetry_csv

LAW_VARS = (
    ("phasebal.psi", "float"),
    ("phasebal.u", "float"),
    ("phasebal.e", "float"),
    ("phasebal.theta", "float"),
    ("phasebal.lawTick", "uint32_t"),
    ("phasebal.state", "uint8_t"),
    ("phasebal.npeers", "uint8_t"),
    ("phasebal.lastErr", "uint8_t"),
    ("phasebal.loss", "uint8_t"),
)
POSE_VARS = (
    ("stateEstimate.x", "float"),
    ("stateEstimate.y", "float"),
    ("stateEstimate.z", "float"),
    ("stateEstimate.yaw", "float"),
    ("pm.vbat", "float"),
)
#: Extra columns of a flight's telemetry.csv, after the base ones.
FLIGHT_COLUMNS = ("z", "yaw", "vbat", "state", "npeers", "last_err", "loss", "t_recv")
#: Every column of a flight's telemetry.csv, in file order.
COLUMNS = (*BASE_COLUMNS, *FLIGHT_COLUMNS)
_TICK_WRAP = 1 << 24  # log timestamps are 24-bit ms


@dataclass
class DroneRecord:
    """Raw samples of one drone: lists of (drone ms, ground s, values)."""

    name: str
    law: list[tuple[int, float, dict]] = field(default_factory=list)
    pose: list[tuple[int, float, dict]] = field(default_factory=list)
    offset_s: float = math.inf  # ground time - drone time, least-delayed packet

    def latest_law(self) -> tuple[float, dict] | None:
        """Ground time of the latest law step and its values, or None."""
        if not self.law or not math.isfinite(self.offset_s):
            return None
        ts, _, values = self.law[-1]
        return self.law_time(ts, values), values

    def law_time(self, ts: int, values: dict) -> float:
        """Ground time (s, monotonic) of the law step behind a law sample."""
        age = ((ts - int(values["phasebal.lawTick"])) % _TICK_WRAP) / 1000.0
        if age > 1.0:  # no law step recently (not in RUN): the sample's own time
            age = 0.0
        return ts / 1000.0 + self.offset_s - age

    def latest_pose(self) -> dict | None:
        """Latest estimate and battery values, or None."""
        return self.pose[-1][2] if self.pose else None


class TelemetryLog:
    """Collects the log blocks of every drone (callbacks arrive on cflib's threads)."""

    def __init__(self, names: Sequence[str]):
        self.records = {name: DroneRecord(name) for name in names}
        self._lock = threading.Lock()
        self._unwrap: dict[tuple[str, str], tuple[int, int]] = {}
        self._written: dict[str, int] = {}  # law samples already returned by new_rows
        #: The first exception raised while taking a sample in (None while healthy).
        self.failure: BaseException | None = None
        self.failure_text = ""

    def fail(self, err: BaseException) -> None:
        """Keep the first failure of a log callback (the flight reports it and lands)."""
        with self._lock:
            if self.failure is None:
                self.failure = err
                self.failure_text = f"{type(err).__name__}: {err}"

    def _ts(self, name: str, block: str, ts: int) -> int:
        last, base = self._unwrap.get((name, block), (ts, 0))
        if ts + base < last - _TICK_WRAP // 2:
            base += _TICK_WRAP
        value = ts + base
        self._unwrap[(name, block)] = (value, base)
        return value

    def add(self, name: str, block: str, timestamp: int, values: dict, received: float) -> None:
        """One log packet of drone ``name`` (block "law" or "pose")."""
        with self._lock:
            rec = self.records[name]
            ts = self._ts(name, block, int(timestamp))
            rec.offset_s = min(rec.offset_s, received - ts / 1000.0)
            (rec.law if block == "law" else rec.pose).append((ts, received, dict(values)))

    def snapshot(self, name: str) -> tuple[tuple[float, dict] | None, dict | None]:
        """(latest law step time and values, latest pose values) of one drone."""
        with self._lock:
            rec = self.records[name]
            return rec.latest_law(), rec.latest_pose()

    def rates(self) -> dict[str, float]:
        """Law samples per second received, per drone, over its logged span."""
        out = {}
        with self._lock:
            for name, rec in self.records.items():
                if len(rec.law) > 1:
                    span = rec.law[-1][1] - rec.law[0][1]
                    out[name] = (len(rec.law) - 1) / span if span > 0 else 0.0
                else:
                    out[name] = 0.0
        return out

    @staticmethod
    def _pose_arrays(rec: DroneRecord) -> tuple[np.ndarray, dict[str, np.ndarray], np.ndarray]:
        pose_t = np.array([ts / 1000.0 for ts, _, _ in rec.pose])
        pose = {k: np.array([v[k] for _, _, v in rec.pose]) for k, _ in POSE_VARS}
        yaw = np.unwrap(np.radians(pose["stateEstimate.yaw"]))
        return pose_t, pose, yaw

    @staticmethod
    def _row(rec: DroneRecord, ts: int, received: float, v: dict, t0: float, pose_t: np.ndarray,
             pose: dict[str, np.ndarray], yaw: np.ndarray) -> tuple:
        """One telemetry row (in :data:`COLUMNS` order) of one law sample."""
        t_law = rec.law_time(ts, v)
        t_drone = t_law - rec.offset_s
        state = state_name(v["phasebal.state"])

        def at(k: str) -> float:
            return float(np.interp(t_drone, pose_t, pose[k]))
        in_run = state == "RUN"
        heading = float(np.interp(t_drone, pose_t, yaw))
        return (
            t_law - t0, rec.name, at("stateEstimate.x"), at("stateEstimate.y"),
            float(v["phasebal.theta"]) if in_run else heading,
            float(v["phasebal.psi"]) % (2 * math.pi),
            float(v["phasebal.u"]) if in_run else 0.0,
            float(v["phasebal.e"]) if in_run else math.nan,
            at("stateEstimate.z"), heading, at("pm.vbat"), state, int(v["phasebal.npeers"]),
            int(v["phasebal.lastErr"]), int(v["phasebal.loss"]), received - t0,
        )

    def table(self, t0: float) -> Telemetry | None:
        """The run's telemetry table (times in s since ``t0``, ground monotonic), or None."""
        rows = []
        with self._lock:
            for rec in self.records.values():
                if not rec.law or not rec.pose:
                    continue
                arrays = self._pose_arrays(rec)
                rows += [self._row(rec, ts, received, v, t0, *arrays)
                         for ts, received, v in rec.law]
        if not rows:
            return None
        order = np.argsort(np.array([r[0] for r in rows]), kind="stable")
        columns = list(zip(*rows, strict=True))
        return Telemetry({name: np.asarray(columns[i])[order] for i, name in enumerate(COLUMNS)})

    def new_rows(self, t0: float) -> list[tuple]:
        """Rows (in :data:`COLUMNS` order) of the law samples not returned before.

        A sample is returned once the drone's pose samples reach its instant (its
        estimate is interpolated, never extrapolated); each sample exactly once.
        """
        rows = []
        with self._lock:
            for name, rec in self.records.items():
                if not rec.law or not rec.pose or not math.isfinite(rec.offset_s):
                    continue
                arrays = self._pose_arrays(rec)
                last_pose = arrays[0][-1]
                i = self._written.get(name, 0)
                while i < len(rec.law):
                    ts, received, v = rec.law[i]
                    # (1 us: the offset added and taken away again is not exact in float)
                    if rec.law_time(ts, v) - rec.offset_s > last_pose + 1e-6:
                        break
                    rows.append(self._row(rec, ts, received, v, t0, *arrays))
                    i += 1
                self._written[name] = i
        rows.sort(key=lambda r: r[0])
        return rows

    def write(self, path: Path, t0: float) -> Path | None:
        """Write telemetry.csv (None if nothing was logged)."""
        table = self.table(t0)
        if table is None:
            return None
        return write_telemetry_csv(table, path)


def start_logging(link, log: TelemetryLog, period_ms: int) -> list:
    """Create and start both log blocks on ``link``; returns the cflib LogConfigs."""
    import time

    from cflib.crazyflie.log import LogConfig

    configs = []
    for block, variables in (("law", LAW_VARS), ("pose", POSE_VARS)):
        conf = LogConfig(name=f"pb_{block}", period_in_ms=period_ms)
        for var, fetch in variables:
            conf.add_variable(var, fetch)

        def on_data(timestamp, data, _conf, block=block):
            try:
                link.note_rx()
                log.add(link.name, block, timestamp, data, time.monotonic())
            except Exception as err:  # noqa: BLE001 - on cflib's thread: kept, reported, landed
                log.fail(err)

        conf.data_received_cb.add_callback(on_data)
        link.cf.log.add_config(conf)
        conf.start()
        configs.append(conf)
    return configs
