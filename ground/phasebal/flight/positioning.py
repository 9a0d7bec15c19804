"""Positioning from what each drone reports: the preflight, and its record in flight.

With ``positioning.system = "lighthouse"`` or ``"loco"`` the drones position
themselves; before take-off the ground reads, from each drone, the values the
firmware reports (crazyflie-firmware 2026.08 names; docs/POSITIONING.md):

=================  ==========================================================
deck               ``deck.bcLighthouse4`` / ``deck.bcLoco`` (``deck.bcDWM1000``, its old name)
Lighthouse         ``lighthouse.bsGeoVal`` (geometry stored), ``lighthouse.bsCalVal``
                   (calibration), ``lighthouse.bsReceive``, ``lighthouse.bsActive``
                   (calibration + geometry + sweeps), ``lighthouse.status`` (2 = to estimator)
Loco               ``loco.mode`` (1 TWR, 2 TDoA 2, 3 TDoA 3), ``ranging.state`` (TWR anchors),
                   ``tdoaEngine.stEst`` (TDoA measurements to the estimator, 1/s)
estimator          ``kalman.varX/varY/varZ`` (position variance, m^2), ``stateEstimate.x/y/z``
=================  ==========================================================

:func:`check_positioning` turns one reading per drone into the list of
problems, each naming the drone, the reason and the fix; the flight refuses to
take off while any remains (:func:`describe`). :class:`PositioningLog` is the
log block that reads those values over cflib, before the flight and during it
(``positioning.csv`` in the run directory).

The same block is recorded with MoCap (the estimator's variance only), so
every report can plot the estimator's uncertainty.
"""

from __future__ import annotations

import csv
import math
import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

#: Log variables of the positioning block, per system (each block <= 26 bytes).
VARIANCES = ("kalman.varX", "kalman.varY", "kalman.varZ")
LOG_VARIABLES = {
    "mocap": VARIANCES,
    "lighthouse": ("lighthouse.bsActive", "lighthouse.bsReceive", "lighthouse.bsGeoVal",
                   "lighthouse.bsCalVal", "lighthouse.status", *VARIANCES),
    "loco": ("loco.mode", "ranging.state", "tdoaEngine.stEst", *VARIANCES),
}
#: cflib log types of those variables (the firmware's).
LOG_TYPES = {"lighthouse.bsActive": "uint16_t", "lighthouse.bsReceive": "uint16_t",
             "lighthouse.bsGeoVal": "uint16_t", "lighthouse.bsCalVal": "uint16_t",
             "lighthouse.status": "uint8_t", "loco.mode": "uint8_t", "ranging.state": "uint16_t",
             "tdoaEngine.stEst": "float", "kalman.varX": "float", "kalman.varY": "float",
             "kalman.varZ": "float"}
#: Params read once per drone.
DECK_PARAMS = {"lighthouse": ("deck.bcLighthouse4",), "loco": ("deck.bcLoco", "deck.bcDWM1000")}
#: lighthouse.status value "data sent to the estimator"; loco.mode values.
LH_STATUS_TO_ESTIMATOR = 2
LOCO_TWR, LOCO_TDOA2, LOCO_TDOA3 = 1, 2, 3
LOCO_MODE_NAMES = {0: "auto (no anchors found yet)", 1: "TWR", 2: "TDoA 2", 3: "TDoA 3"}
#: Anchors a TWR position needs; TDoA measurements per second the preflight asks for
#: (a fifth of the 500/s that eight TDoA 2 anchors give).
TWR_MIN_ANCHORS = 4
TDOA_MIN_RATE = 100.0
#: Take-off needs the estimator's std. dev. at most this fraction of positioning.std_max_m.
TAKEOFF_STD_FRACTION = 0.5

FIX_GEOMETRY = ("upload it with cfclient's Lighthouse tab (estimate geometry) or cflib's "
                "LighthouseConfigWriter")
FIX_CALIBRATION = ("it is read from the light within seconds of seeing the base station; or "
                   "upload it with cfclient's Lighthouse tab or cflib's LighthouseConfigWriter")


@dataclass(frozen=True)
class PositioningReading:
    """What one drone reported: params and logs by full name (missing: not in its firmware)."""

    drone: str
    values: Mapping[str, float]

    def get(self, name: str) -> float | None:
        """The value of ``group.name``, or None if the drone did not report it."""
        v = self.values.get(name)
        return None if v is None else float(v)

    @property
    def std_m(self) -> float:
        """The estimator's position std. dev. (m): sqrt of the largest of kalman.varX/Y/Z."""
        values = [self.get(n) for n in VARIANCES]
        known = [v for v in values if v is not None and math.isfinite(v) and v >= 0]
        if len(known) < len(values):
            return math.nan
        return math.sqrt(max(known))


@dataclass(frozen=True)
class PositioningProblem:
    """One reason a drone may not take off, and what fixes it."""

    drone: str
    reason: str
    fix: str

    def line(self) -> str:
        """``drone: reason: fix``."""
        return f"{self.drone}: {self.reason}: {self.fix}"


def _bits(value: float | None) -> list[int]:
    """Base station channels (1-based) / anchor ids (0-based) set in a bitmap, 0-based."""
    v = int(value or 0)
    return [i for i in range(16) if v >> i & 1]


def _channels(bits: Sequence[int]) -> str:
    return ", ".join(str(b + 1) for b in bits) or "none"


def _lighthouse(r: PositioningReading, minimum: int) -> list[PositioningProblem]:
    out: list[PositioningProblem] = []
    geometry = _bits(r.get("lighthouse.bsGeoVal"))
    calibration = _bits(r.get("lighthouse.bsCalVal"))
    received = _bits(r.get("lighthouse.bsReceive"))
    active = _bits(r.get("lighthouse.bsActive"))
    status = int(r.get("lighthouse.status") or 0)
    if len(geometry) < minimum:
        out.append(PositioningProblem(
            r.drone, f"base station geometry missing: the drone holds the geometry of "
                     f"{len(geometry)} base station(s) (channels {_channels(geometry)}), the "
                     f"mission needs {minimum} (positioning.min_base_stations)", FIX_GEOMETRY))
    uncalibrated = [b for b in received if b not in calibration]
    if uncalibrated:
        out.append(PositioningProblem(
            r.drone, f"base station calibration missing for channel(s) "
                     f"{_channels(uncalibrated)}", FIX_CALIBRATION))
    if (len(active) < minimum or status != LH_STATUS_TO_ESTIMATOR) and not out:
        # Geometry and calibration are there: the base stations are not seen.
        unseen = [b for b in geometry if b not in received]
        if not received:
            fix = ("the deck receives no base station: check that they are on, in view of the "
                   "deck, and that lighthouse.systemType matches them (2 for V2)")
        else:
            fix = (f"the deck receives nothing from channel(s) {_channels(unseen)}: check that "
                   "those base stations are on and nothing stands between them and the deck")
        out.append(PositioningProblem(
            r.drone, f"{len(active)} base station(s) active (lighthouse.bsActive: channels "
                     f"{_channels(active)}; lighthouse.status = {status}), the mission needs "
                     f"{minimum}", fix))
    return out


def _loco(r: PositioningReading, n_drones: int) -> list[PositioningProblem]:
    mode = int(r.get("loco.mode") or 0)
    name = LOCO_MODE_NAMES.get(mode, f"mode {mode}")
    if mode == LOCO_TWR:
        if n_drones > 1:
            return [PositioningProblem(
                r.drone, f"the Loco system runs TWR (loco.mode = 1), which positions one "
                         f"Crazyflie only, and this mission flies {n_drones}",
                "switch the anchors to TDoA 2 or TDoA 3 (cfclient's LPS tab) and the deck "
                "with them (param loco.mode = 2 or 3, or 0 for auto)")]
        anchors = _bits(r.get("ranging.state"))
        if len(anchors) < TWR_MIN_ANCHORS:
            return [PositioningProblem(
                r.drone, f"only {len(anchors)} anchor(s) ranging (ranging.state: ids "
                         f"{', '.join(map(str, anchors)) or 'none'}), a TWR position needs "
                         f"{TWR_MIN_ANCHORS}",
                "check that the anchors are powered, in range and in the drone's view")]
        return []
    if mode in (LOCO_TDOA2, LOCO_TDOA3):
        rate = r.get("tdoaEngine.stEst") or 0.0
        if rate < TDOA_MIN_RATE:
            return [PositioningProblem(
                r.drone, f"the deck receives {rate:.0f} TDoA measurements/s "
                         f"(tdoaEngine.stEst, {name}), fewer than {TDOA_MIN_RATE:.0f}",
                "check that the anchors are powered, in range, in the drone's view and all "
                "in the mode the deck runs")]
        return []
    return [PositioningProblem(
        r.drone, f"the Loco deck has not found the anchors (loco.mode = {mode}, {name})",
        "power the anchors, check that they run TDoA 2 or TDoA 3 and are in range")]


def check_positioning(mission: Any, readings: Sequence[PositioningReading],
                      estimates: Mapping[str, tuple[float, float, float]] | None = None
                      ) -> list[PositioningProblem]:
    """Every problem of every drone's positioning, in swarm order (empty: ready to fly).

    ``mission`` gives ``positioning.*``, the arena and the agents; ``estimates``
    the drones' ``stateEstimate.x/y/z`` (m), checked against the arena box.
    Nothing is checked for MoCap (its preflight is the bodies' tracking).
    """
    p = mission.values["positioning"]
    system = p["system"]
    if system == "mocap":
        return []
    safety = mission.values["safety"]
    lo, hi = safety["arena_min"], safety["arena_max"]
    out: list[PositioningProblem] = []
    for r in readings:
        deck_names = DECK_PARAMS[system]
        present = [r.get(n) for n in deck_names if r.get(n) is not None]
        deck = "Lighthouse deck" if system == "lighthouse" else "Loco deck"
        if not present:
            out.append(PositioningProblem(
                r.drone, f"its firmware reports no {deck} ({deck_names[0]} is not a parameter)",
                "flash a firmware built with that deck's driver (the standard build has it)"))
            continue
        if not any(v for v in present):
            out.append(PositioningProblem(
                r.drone, f"no {deck} found ({deck_names[0]} = 0)",
                f"fit the {deck} (check that it is seated), or fly another "
                "positioning.system"))
            continue
        missing = [n for n in LOG_VARIABLES[system] if r.get(n) is None]
        if missing:
            out.append(PositioningProblem(
                r.drone, f"no reading of {', '.join(missing)}",
                "the link is too weak or the firmware lacks these logs: check the radio and "
                "flash the standard build with app_phasebal"))
            continue
        if system == "lighthouse":
            out += _lighthouse(r, int(p["min_base_stations"]))
        else:
            out += _loco(r, len(readings))
        std = r.std_m
        limit = TAKEOFF_STD_FRACTION * p["std_max_m"]
        if not std <= limit:
            out.append(PositioningProblem(
                r.drone, f"the estimator has not converged: position std. dev. "
                         f"{std:.3f} m (kalman.varX/Y/Z) is above {limit:.3f} m, half of "
                         f"positioning.std_max_m = {p['std_max_m']:g} m",
                "give the estimator a few seconds where the system covers the drone, check "
                "the coverage where it stands, or raise positioning.std_max_m"))
        est = (estimates or {}).get(r.drone)
        if est is not None and lo is not None and hi is not None and not all(
                lo[k] <= est[k] <= hi[k] for k in range(3)):
            out.append(PositioningProblem(
                r.drone, f"its estimate ({est[0]:.2f}, {est[1]:.2f}, {est[2]:.2f}) m is outside "
                         "the arena box",
                "move the drone into the arena, or check that the positioning system's frame "
                "is the arena's (base station geometry, anchor positions)"))
    return out


def describe_reading(r: PositioningReading) -> str:
    """A short view of one drone's positioning: std. dev. and health (the live view)."""
    std = r.std_m
    parts = [f"{1000 * std:.0f} mm" if math.isfinite(std) else "no estimate"]
    active = r.get("lighthouse.bsActive")
    if active is not None:
        parts.append(f"{len(_bits(active))} BS")
    rate = r.get("tdoaEngine.stEst")
    if rate is not None:
        parts.append(f"{rate:.0f} TDoA/s")
    return ", ".join(parts)


def describe(problems: Sequence[PositioningProblem]) -> str:
    """One line per problem, for the refusal."""
    return "\n".join(p.line() for p in problems)


# --- reading over cflib -----------------------------------------------------------------------


class PositioningLog:
    """One positioning log block per drone (cflib), its latest values and a CSV record.

    ``links`` are :class:`~phasebal.flight.link.DroneLink`; ``system`` the
    mission's. ``period_ms`` (10 ms steps) paces the block. Deck params are
    read once at :meth:`start`. :meth:`write` writes ``positioning.csv``:
    ``t`` (s on the run's clock), ``agent``, ``std_m`` and each variable.
    """

    def __init__(self, links: Sequence[Any], system: str, period_ms: int = 100):
        self.links = list(links)
        self.system = system
        self.period_ms = max(10, int(period_ms) // 10 * 10)
        self.variables = LOG_VARIABLES[system]
        self._lock = threading.Lock()
        self._latest: dict[str, dict[str, float]] = {link.name: {} for link in self.links}
        self._params: dict[str, dict[str, float]] = {link.name: {} for link in self.links}
        self._rows: list[tuple[float, str, dict[str, float]]] = []
        self._configs: list[Any] = []

    def missing(self) -> dict[str, list[str]]:
        """Variables each drone's log TOC lacks (empty lists: all there)."""
        return {link.name: [v for v in self.variables if not link.has_log(v)]
                for link in self.links}

    def start(self) -> None:
        """Read the deck params and start the blocks (variables a drone lacks are left out)."""
        from cflib.crazyflie.log import LogConfig

        for link in self.links:
            for name in DECK_PARAMS.get(self.system, ()):
                if link.has_param(name):
                    try:
                        self._params[link.name][name] = float(link.get_param(name))
                    except (TypeError, ValueError):
                        pass
            present = [v for v in self.variables if link.has_log(v)]
            if not present:
                continue
            config = LogConfig(name="phasebal_positioning", period_in_ms=self.period_ms)
            for v in present:
                config.add_variable(v, LOG_TYPES[v])
            config.data_received_cb.add_callback(
                lambda ts, data, conf, name=link.name: self._on_data(name, data))
            link.cf.log.add_config(config)
            config.start()
            self._configs.append(config)

    def _on_data(self, name: str, data: Mapping[str, float]) -> None:
        now = time.monotonic()
        with self._lock:
            self._latest[name] = dict(data)
            self._rows.append((now, name, dict(data)))

    def readings(self) -> list[PositioningReading]:
        """The latest values of every drone (params and logs), in swarm order."""
        with self._lock:
            return [PositioningReading(link.name, {**self._params[link.name],
                                                   **self._latest[link.name]})
                    for link in self.links]

    def stop(self) -> None:
        """Stop the blocks (a dead link is not an error here)."""
        for config in self._configs:
            try:
                config.stop()
            except Exception:  # noqa: BLE001 - closing must not hide the flight's outcome
                pass
        self._configs.clear()

    def write(self, path: Path, t0: float) -> None:
        """``positioning.csv``: t (s since ``t0``, monotonic), agent, std_m, the variables."""
        with self._lock:
            rows = list(self._rows)
        with path.open("w", newline="", encoding="utf-8") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(("t", "agent", "system", "std_m", *self.variables))
            for t, name, values in rows:
                std = PositioningReading(name, values).std_m
                w.writerow((round(t - t0, 4), name, self.system,
                            f"{std:.6g}" if math.isfinite(std) else "nan",
                            *(values.get(v, "") for v in self.variables)))
