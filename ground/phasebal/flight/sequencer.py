"""The flight: connect, check, configure, and fly the paper's sequence; land on any failure.

Sequence (the app's state machine, firmware/app_phasebal/README.md):

    connect all (parallel)  ->  app present, PB_HELLO version  ->  Kalman + PID
    -> telemetry logs  ->  MoCap bodies tracked, poses streaming  ->  reset
    estimators, estimate == MoCap  ->  preflight (battery, arena, |e| < delta)
    -> upload + verify (CRC-32, CONFIGURED)  ->  heartbeats
    -> TAKEOFF (wait HOVER) -> GO_TO_START (wait HOLD) -> START (RUN)
    -> maneuver for maneuver_s, or until balanced for balanced_hold_s
    -> LAND (wait IDLE)

Everything before TAKEOFF is refused as a :class:`PreflightError` (nothing
flies). From TAKEOFF on, the whole flight sits in ``try/finally``: Ctrl-C,
an exception, a drone's failsafe, a silent link, lost MoCap or a failed
ground thread (pose streaming, MoCap recording, heartbeats, telemetry, the
run-directory writer) lands every drone that can still hear us (LAND, else
ABORT, else the param ``phasebal.abort``), with poses and heartbeats
streaming until they are all down.

A drone the ground cannot hear (nothing received for :data:`LINK_TIMEOUT_S`)
is never abandoned: its heartbeats stop at once (so its own heartbeat
failsafe lands it even if it still hears us), and it gets PB_CMD_LAND every
:data:`LOST_LAND_PERIOD_S` for as long as the process lives; if its landing
is not confirmed (link back and on the ground) within its heartbeat timeout
plus the longest its landing can last (``FlightLimits.landing_bound_s``), it also gets the
supervisor's emergency stop, every second. Its MoCap body tells when it came
down; when its link returns, the drone tells which failsafe it took. The
metadata records each of these with the time it was measured.

The run directory is written as the flight goes (:mod:`.run_writer`):
telemetry, MoCap and status flushed at least once a second, metadata.json at
every phase, so a killed ground process leaves a record ``phasebal report``
reads.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import platform
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from rich.console import Console

from ..analysis import gap_error, gaps_ahead
from ..drone_config import (
    goto_timeout_s,
    landing_timeout_s,
    mission_configs,
    mission_id_for,
    takeoff_timeout_s,
)
from ..mission import Mission
from ..mocap import MissingBodyError, MocapError, MocapSource, MocapTimeoutError
from ..mocap.streaming import airtime_budget
from ..protocol import PROTOCOL_VERSION, Command, Result, State, state_name
from ..protocol.generated import phasebal as _gen
from .config import FlightPlan, flight_plan
from .link import (
    CONTROLLER_PID,
    ESTIMATOR_KALMAN,
    FAILSAFE_ERRORS,
    DroneLink,
    LinkError,
    SwarmLinks,
    check_app,
    connect_swarm,
    error_text,
)
from .live import DroneRow, LiveView, render
from .positioning import PositioningLog, check_positioning, describe_reading
from .positioning import describe as describe_positioning
from .positioning_report import POSITIONING_FILE
from .preflight import (
    DroneSpec,
    PreflightError,
    check_battery,
    check_converged,
    check_geometry,
    check_standing,
    describe_far,
)
from .run_writer import STATUS_COLUMNS, STATUS_FIELDS, RunWriter, csv_lines, write_text_atomically
from .streams import Heartbeat, MocapWriter, PoseStream, Supervised
from .telemetry_log import COLUMNS as TELEMETRY_COLUMNS
from .telemetry_log import TelemetryLog, start_logging

AIRBORNE = {State.TAKEOFF, State.HOVER, State.GOTO_START, State.HOLD, State.RUN,
            State.LANDING, State.ABORT}
#: States in which a LAND command is accepted.
LANDABLE = {State.TAKEOFF, State.HOVER, State.GOTO_START, State.HOLD, State.RUN}
#: A link with nothing received for this long (s) counts as lost.
LINK_TIMEOUT_S = 1.0
#: A lost drone gets PB_CMD_LAND this often (s).
LOST_LAND_PERIOD_S = 0.5
#: MoCap height (m) below which a drone counts as on the ground.
LANDED_Z_M = 0.05
#: How long a take-off refused for "cannot fly" is retried (s): the supervisor's re-arm.
REARM_WAIT_S = 2.0
#: PB_FAILSAFE_CANNOT_FLY: the supervisor does not let the drone fly.
FAILSAFE_CANNOT_FLY = _gen.PB_FAILSAFE_CANNOT_FLY
#: Estimate within this distance (m) of the MoCap pose counts as converged.
CONVERGED_M = 0.1


def _capture_cflib_log(path: Path) -> logging.Handler:
    """Send cflib's log (warnings with embedded tracebacks) to the run's cflib.log, not the user."""
    handler = logging.FileHandler(path, encoding="utf-8")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
    logger = logging.getLogger("cflib")
    logger.addHandler(handler)
    logger.propagate = False
    return handler


def _release_cflib_log(handler: logging.Handler) -> None:
    logger = logging.getLogger("cflib")
    logger.removeHandler(handler)
    logger.propagate = True
    handler.close()


class FlightInterrupted(Exception):
    """The flight stopped early (Ctrl-C or a failure) and the drones were landed."""


@dataclass
class FlightResult:
    """How the flight ended: ``outcome`` completed | aborted | interrupted, and why."""

    outcome: str
    reason: str
    run_dir: Path
    metadata: dict[str, Any] = field(default_factory=dict)


class LostKeeper(Supervised):
    """Keeps commanding the drones the ground lost (see the module docstring), until stopped."""

    def __init__(self, flight: Flight):
        super().__init__("phasebal-lost-drones")
        self.flight = flight

    def work(self) -> None:
        """Every 0.1 s: the flight's :meth:`Flight.command_lost`."""
        while not self.stopping.wait(0.1):
            self.flight.command_lost()


class Flight:
    """One flight of ``mission`` with ``drones`` (see the module docstring).

    Hardware boundaries are arguments: ``factory`` is a cflib ``Swarm``
    factory (``construct(uri) -> SyncCrazyflie``), ``mocap`` an open-able
    :class:`~phasebal.mocap.MocapSource`. ``on_phase(name)`` is called at
    every phase change (tests use it to inject faults).
    """

    def __init__(self, mission: Mission, drones: Sequence[DroneSpec], mocap: MocapSource | None,
                 mocap_spec: str | None, factory: Any, run_dir: Path,
                 console: Console | None = None,
                 live: bool = True, on_phase: Callable[[str], None] | None = None,
                 connect_timeout_s: float = 20.0):
        self.mission = mission
        self.plan: FlightPlan = flight_plan(mission)
        self.drones = list(drones)
        self.mocap = mocap
        self.mocap_spec = mocap_spec
        self.factory = factory
        self.run_dir = Path(run_dir)
        self.console = console or Console(stderr=True, highlight=False)
        self.live = LiveView(self.console, enabled=live)
        self.on_phase = on_phase
        self.connect_timeout_s = connect_timeout_s
        self.t0 = time.monotonic()
        self.started_wall = time.time()
        self.mission_id = mission_id_for(mission, salt=repr(self.started_wall))
        self.phase = "init"
        self.timings: dict[str, float] = {}
        self.events: list[dict[str, Any]] = []
        self.failsafes: list[dict[str, Any]] = []
        self.lost: dict[str, float] = {}
        #: What the ground did and saw about each lost drone (s on the run's clock).
        self.lost_info: dict[str, dict[str, Any]] = {}
        self.links: SwarmLinks | None = None
        self.telemetry = TelemetryLog([d.name for d in self.drones])
        self.poses: PoseStream | None = None
        self.heartbeat: Heartbeat | None = None
        self.recorder: MocapWriter | None = None
        self.writer: RunWriter | None = None
        self.keeper: LostKeeper | None = None
        self.outcome = "in_progress"
        #: Failures of the ground's own threads (what and when), as they were found.
        self.ground_failures: list[dict[str, Any]] = []
        self.reason = ""
        self.airborne = False
        self._lost_lock = threading.Lock()
        self.crcs: dict[str, int] = {}
        self.budget: dict[str, Any] = {}
        self.firmware: dict[str, dict[str, str]] = {}
        #: Lighthouse / Loco: the drones position themselves, no MoCap, no poses streamed.
        self.onboard = self.plan.limits.onboard_positioning
        self.positioning: PositioningLog | None = None
        #: Drones lost in RUN with safety.ground_link = "optional": they fly on by themselves.
        self.flying_on: set[str] = set()
        self._last_draw = 0.0
        self._note = ""

    # ---- bookkeeping --------------------------------------------------------------------------
    def now(self) -> float:
        """Seconds since the flight object was made (the run's clock)."""
        return time.monotonic() - self.t0

    def event(self, text: str, drone: str = "") -> None:
        """Record (and print) one event."""
        self.events.append({"t": round(self.now(), 3), "drone": drone, "text": text})
        if not self.live.enabled:
            self.console.print(f"[{self.now():6.1f} s] {drone + ': ' if drone else ''}{text}",
                               highlight=False, markup=False)

    def _phase(self, name: str) -> None:
        if name != "run" and self.flying_on:
            self.stop_flying_on()
        self.phase = name
        self.timings[name] = round(self.now(), 3)
        self.event(f"phase {name}")
        if self.writer is not None:
            self.writer.request_metadata()
        if self.on_phase is not None:
            self.on_phase(name)

    @property
    def link_list(self) -> list[DroneLink]:
        """Open links in swarm order (empty before connecting)."""
        return self.links.links if self.links else []

    # ---- state ----------------------------------------------------------------------------------
    def latest_report(self, link: DroneLink) -> tuple[float, State, int] | None:
        """(ground time, state, last error) of the newest of the 20 Hz log block and the
        4 Hz PB_STATUS (a drone whose log blocks stopped still sends its status)."""
        law, _ = self.telemetry.snapshot(link.name)
        candidates = []
        if law is not None:
            candidates.append((law[0], State(int(law[1]["phasebal.state"])),
                               int(law[1]["phasebal.lastErr"])))
        if link.status is not None:
            candidates.append((link.status_time, State(link.status["state"]),
                               int(link.status["last_error"])))
        return max(candidates, key=lambda c: c[0]) if candidates else None

    def drone_state(self, link: DroneLink) -> State | None:
        """Latest state (log block or status, whichever is newer)."""
        report = self.latest_report(link)
        return None if report is None else report[1]

    def last_error(self, link: DroneLink) -> int:
        """Latest onboard last error (log block or status, whichever is newer)."""
        report = self.latest_report(link)
        return 0 if report is None else report[2]

    def live_phases(self) -> dict[str, float]:
        """Each drone's curve phase carried to now at the nominal rate (rad), RUN drones only."""
        from ..core import Law

        omega = getattr(self, "_omega", None)
        if omega is None:
            omega = self._omega = Law(self.mission.law).omega_nominal
        now = time.monotonic()
        out = {}
        for link in self.link_list:
            law, _ = self.telemetry.snapshot(link.name)
            if law is None or int(law[1]["phasebal.state"]) != State.RUN:
                continue
            t, values = law
            out[link.name] = (values["phasebal.psi"] + omega * (now - t)) % (2 * math.pi)
        return out

    def gap_error(self) -> float:
        """Current largest phase-gap error (rad), NaN unless every drone is in RUN."""
        phases = self.live_phases()
        if len(phases) != len(self.drones) or not phases:
            return math.nan
        return float(gap_error(list(phases.values()))[0])

    def draw(self, force: bool = False) -> None:
        """Redraw the live view (at most 5 Hz)."""
        now = time.monotonic()
        if not self.live.enabled or (not force and now - self._last_draw < 0.2):
            return
        self._last_draw = now
        phases = self.live_phases()
        gaps = {}
        if len(phases) > 1:
            names = list(phases)
            for name, g in zip(names, gaps_ahead([list(phases.values())])[0], strict=True):
                gaps[name] = float(g)
        rates = self.telemetry.rates()
        expected = self.plan.telemetry_hz
        positions = ({r.drone: describe_reading(r) for r in self.positioning.readings()}
                     if self.onboard and self.positioning is not None else {})
        rows = []
        for link in self.link_list:
            law, pose = self.telemetry.snapshot(link.name)
            state = self.drone_state(link)
            in_run = law is not None and state == State.RUN
            e = law[1]["phasebal.e"] / self.mission.law.delta if in_run and law else math.nan
            seen = self.poses.last_seen.get(link.name) if self.poses else None
            rows.append(DroneRow(
                name=link.name,
                state="LOST" if link.name in self.lost
                else (state_name(state) if state is not None else "?"),
                battery_v=pose["pm.vbat"] if pose else math.nan,
                e_over_delta=e,
                gap_rad=gaps.get(link.name, math.nan),
                link_pct=min(100.0, 100.0 * rates.get(link.name, 0.0) / expected),
                pose_age_s=(now - seen) if seen else math.nan,
                last_error=error_text(self.last_error(link)),
                position=positions.get(link.name, ""),
            ))
        self.live.update(render(self.phase, self.now(), rows, self._note))

    # ---- failure detection --------------------------------------------------------------------
    def _note_failsafe(self, link: DroneLink, code: int, confirmed: bool, how: str) -> None:
        if any(f["drone"] == link.name and f["code"] == code for f in self.failsafes):
            return
        self.failsafes.append({
            "drone": link.name, "code": code, "failsafe": error_text(code),
            "t": round(self.now(), 3), "confirmed": confirmed, "how": how,
        })
        self.event(f"failsafe: {error_text(code)} (error {code}), {how}", link.name)

    def mark_lost(self, link: DroneLink, silent: float) -> None:
        """The ground cannot hear ``link``'s drone: stop its heartbeats, start commanding it.

        With ``safety.ground_link = "optional"`` a drone lost in RUN flies on by
        itself (docs/POSITIONING.md): it keeps its heartbeats and gets no LAND
        while the maneuver lasts (:attr:`flying_on`); :meth:`stop_flying_on`
        hands it to the lost-drone treatment when the maneuver ends.
        """
        now = self.now()
        alone = self.flies_on_alone(link)
        with self._lost_lock:
            if link.name in self.lost:
                return
            self.lost[link.name] = now
            seen = self.poses.positions().get(link.name) if self.poses else None
            self.lost_info[link.name] = {
                "lost_at_s": round(now, 3), "silent_for_s": round(silent, 3),
                "heartbeats_stopped_at_s": None, "land_commands": 0, "first_land_at_s": None,
                "stop_commands": 0, "first_stop_at_s": None, "mocap_z_at_loss_m": (
                    round(seen[2], 3) if seen else None),
                "mocap_descent_at_s": None, "mocap_landed_at_s": None, "back_at_s": None,
                "state_read_back": None, "last_error_read_back": None, "send_errors": 0,
                # (the keeper's own bookkeeping: never written; present from the start so
                # that the dict never changes size while the run writer copies it)
                "_last_land_s": None, "_last_stop_s": None,
            }
            if alone:
                self.flying_on.add(link.name)
                self.lost_info[link.name]["flew_on_alone"] = True
        if alone:
            self.event(f"link lost: nothing received for {silent:.1f} s; the drone flies on by "
                       "itself (safety.ground_link = optional) until its run limit, the others "
                       "with it; heartbeats go on", link.name)
            return
        if self.heartbeat is not None:
            self.heartbeat.drop(link.name)
            self.lost_info[link.name]["heartbeats_stopped_at_s"] = round(self.now(), 3)
        self.event(f"link lost: nothing received for {silent:.1f} s; heartbeats to it stopped "
                   f"(its heartbeat failsafe fires after "
                   f"{self.plan.limits.heartbeat_timeout_s:g} s), "
                   f"LAND sent every {LOST_LAND_PERIOD_S:g} s until it is confirmed down",
                   link.name)

    def command_lost(self) -> None:
        """LAND (and, once overdue, the emergency stop) to every unconfirmed lost drone."""
        limits = self.plan.limits
        stop_after = limits.heartbeat_timeout_s + limits.landing_bound_s
        by_name = self.links.by_name() if self.links else {}
        with self._lost_lock:
            lost = [(name, info) for name, info in self.lost_info.items()
                    if info["back_at_s"] is None and name not in self.flying_on]
        for name, info in lost:
            link = by_name.get(name)
            if link is None:
                continue
            now = self.now()
            last = info["_last_land_s"]
            if last is None or now - last >= LOST_LAND_PERIOD_S:
                info["_last_land_s"] = now
                try:
                    link.send_command(self.mission_id, Command.LAND)
                    info["land_commands"] += 1
                    if info["first_land_at_s"] is None:
                        info["first_land_at_s"] = round(now, 3)
                except Exception:  # noqa: BLE001 - a dead link: keep trying while we live
                    info["send_errors"] += 1
            if now - info["lost_at_s"] >= info.get("stop_after_s", stop_after):
                last_stop = info["_last_stop_s"]
                if last_stop is None or now - last_stop >= 1.0:
                    info["_last_stop_s"] = now
                    try:
                        link.emergency_stop()
                        info["stop_commands"] += 1
                        if info["first_stop_at_s"] is None:
                            info["first_stop_at_s"] = round(now, 3)
                            waited = info.get("stop_after_s", stop_after)
                            self.event(f"landing still unconfirmed after {waited:g} s: "
                                       "emergency stop sent", name)
                    except Exception:  # noqa: BLE001 - a dead link: keep trying while we live
                        info["send_errors"] += 1

    def watch_lost(self) -> None:
        """Measure what a lost drone does: its MoCap descent and touchdown, its link's return."""
        positions = self.poses.positions() if self.poses else {}
        by_name = self.links.by_name() if self.links else {}
        for name, info in list(self.lost_info.items()):
            pos = positions.get(name)
            if pos is not None:
                z0 = info["mocap_z_at_loss_m"]
                if info["mocap_descent_at_s"] is None and z0 is not None and pos[2] < z0 - 0.1:
                    info["mocap_descent_at_s"] = round(self.now(), 3)
                if info["mocap_landed_at_s"] is None and pos[2] < LANDED_Z_M:
                    info["mocap_landed_at_s"] = round(self.now(), 3)
                    self.event(f"MoCap: on the ground (z {pos[2]:.2f} m)", name)
            link = by_name.get(name)
            if link is None or info["back_at_s"] is not None:
                continue
            report = self.latest_report(link)
            if link.silent_for() < 0.5 and report is not None \
                    and report[0] > self.t0 + info["lost_at_s"]:
                _, state, code = report
                if name in self.flying_on and state == State.RUN:
                    self.rejoined(link, info, code)
                    continue
                if state in AIRBORNE:
                    continue  # heard again, still coming down: wait for the ground
                info["back_at_s"] = round(self.now(), 3)
                info["state_read_back"] = state.name
                info["last_error_read_back"] = code
                if code in FAILSAFE_ERRORS:
                    self._note_failsafe(link, code, True, "read back when the link returned")
                else:
                    self.event(f"link back: {state.name}, last error {error_text(code)} (it "
                               "landed on the LAND commands it heard)", name)

    def thread_problems(self) -> list[str]:
        """What is wrong with the ground's own threads and telemetry (empty when healthy)."""
        out = []
        for thread in (self.poses, self.recorder, self.heartbeat, self.writer, self.keeper):
            problem = thread.problem() if thread is not None else None
            if problem:
                out.append(problem)
        if self.telemetry.failure is not None:
            out.append(f"telemetry failed: {self.telemetry.failure_text}")
        return out

    def check_failures(self) -> str | None:
        """Why the flight must land now, or None. Records failsafes and lost links."""
        reasons = []
        for link in self.link_list:
            if link.name in self.lost:
                continue
            silent = link.silent_for()
            if silent > LINK_TIMEOUT_S:
                self.mark_lost(link, silent)
                if link.name in self.flying_on:
                    continue  # optional ground link: it flies on by itself, not a reason
                reasons.append(f"{link.name}: link lost")
                continue
            code = self.last_error(link)
            if code in FAILSAFE_ERRORS:
                self._note_failsafe(link, code, True, "reported by the drone")
                reasons.append(f"{link.name}: failsafe {error_text(code)}")
        self.watch_lost()
        if self.poses is not None and isinstance(self.poses.error, MocapTimeoutError):
            reasons.append(f"MoCap: {self.poses.error}")
        for problem in self.thread_problems():
            if not any(problem == f.get("problem") for f in self.ground_failures):
                self.ground_failures.append({"t": round(self.now(), 3), "problem": problem})
                self.event(f"ground failure: {problem}")
            reasons.append(problem)
        return "; ".join(reasons) if reasons else None

    def flies_on_alone(self, link: DroneLink) -> bool:
        """True if this drone flies on without the ground: optional link, in RUN's phase."""
        return (self.plan.limits.ground_link == "optional" and self.phase == "run"
                and self.drone_state(link) == State.RUN)

    def rejoined(self, link: DroneLink, info: dict[str, Any], code: int) -> None:
        """A drone that flew on alone speaks again in RUN: it is part of the flight again."""
        with self._lost_lock:
            self.flying_on.discard(link.name)
            self.lost.pop(link.name, None)
            info["back_at_s"] = round(self.now(), 3)
            info["state_read_back"] = State.RUN.name
            info["last_error_read_back"] = int(code)
        self.event(f"link back after {info['back_at_s'] - info['lost_at_s']:.1f} s: the drone "
                   f"flew on alone and is in RUN (last error "
                   f"{error_text(info['last_error_read_back'])})", link.name)

    def stop_flying_on(self) -> None:
        """The maneuver is over: drones still lost get the lost-drone treatment.

        Each may still be in RUN until its own run limit, so its emergency stop
        waits for that limit, its landing and the usual grace.
        """
        run_start = self.timings.get("run", self.now())
        with self._lost_lock:
            names, self.flying_on = set(self.flying_on), set()
            for name in names:
                info = self.lost_info[name]
                info["stop_after_s"] = round(max(0.0, run_start + self.plan.limits.run_limit_s
                                                 - info["lost_at_s"])
                                             + self.plan.limits.landing_bound_s, 3)
        for name in names:
            if self.heartbeat is not None:
                self.heartbeat.drop(name)
                self.lost_info[name]["heartbeats_stopped_at_s"] = round(self.now(), 3)
            self.event("still lost at the end of the maneuver: LAND sent every "
                       f"{LOST_LAND_PERIOD_S:g} s; it lands by itself at its run limit "
                       f"({self.plan.limits.run_limit_s:g} s in RUN) if it cannot hear us", name)

    def wait_states(self, targets: set[State], timeout_s: float, what: str) -> None:
        """Wait until every live drone is in ``targets``; raise FlightInterrupted on failure."""
        deadline = time.monotonic() + timeout_s
        while True:
            reason = self.check_failures()
            if reason:
                raise FlightInterrupted(reason)
            states = {link.name: self.drone_state(link) for link in self.link_list
                      if link.name not in self.lost}
            if all(s in targets for s in states.values()):
                return
            if time.monotonic() > deadline:
                behind = ", ".join(f"{n} in {s.name if s else '?'}" for n, s in states.items()
                                   if s not in targets)
                raise FlightInterrupted(f"{what} did not finish within {timeout_s:.0f} s "
                                        f"({behind})")
            self.draw()
            time.sleep(0.05)

    def command_all(self, command: Command, ok_states: set[State]) -> None:
        """Send ``command`` to every drone; a refusal (unless already done) interrupts.

        A take-off refused because the supervisor does not let the drone fly
        yet is retried for :data:`REARM_WAIT_S`: the firmware disarms and
        re-arms a drone a few seconds after each landing (for about 0.2 s it
        cannot fly), which a second mission right after the first can meet.
        """
        deadline = time.monotonic() + REARM_WAIT_S
        pending = []
        for link in self.link_list:
            if link.name in self.lost:
                self.event(f"{command.name} not sent: the link is lost (the drone lands by "
                           "itself at its run limit)", link.name)
            else:
                pending.append(link)
        while pending:
            again = []
            for link in pending:
                ack = link.command(self.mission_id, command)
                if ack["result"] == Result.OK or State(ack["state"]) in ok_states:
                    continue
                detail = ack["detail"]
                if (command == Command.TAKEOFF and ack["result"] == Result.UNSAFE
                        and detail == FAILSAFE_CANNOT_FLY and time.monotonic() < deadline):
                    again.append(link)
                    continue
                raise FlightInterrupted(
                    f"{link.name} refused {command.name}: {Result(ack['result']).name}"
                    + (f" ({error_text(detail)})" if detail else "")
                    + f", state {State(ack['state']).name}")
            if again:
                self.event(f"{command.name}: {', '.join(link.name for link in again)} not "
                           "allowed to fly yet (the supervisor re-arming): retrying")
                time.sleep(0.1)
            pending = again
        self.event(f"{command.name} acknowledged by all")

    # ---- the flight ---------------------------------------------------------------------------
    def run(self) -> FlightResult:
        """Fly; returns the result (PreflightError and KeyboardInterrupt before take-off raise)."""
        self.run_dir.mkdir(parents=True, exist_ok=True)
        log_handler = _capture_cflib_log(self.run_dir / "cflib.log")
        self.outcome, self.reason = "in_progress", ""
        self.writer = RunWriter(self.run_dir, self.telemetry, lambda: self.link_list,
                                self.metadata_record, self.t0)
        self.writer.start()
        self.keeper = LostKeeper(self)
        self.keeper.start()
        outcome, reason = "refused", ""
        try:
            with self.live:
                self.prepare()
                self.airborne = True
                try:
                    outcome, reason = self.fly()
                except KeyboardInterrupt:
                    outcome, reason = "interrupted", "Ctrl-C"
                    self.event("Ctrl-C: landing everyone")
                except FlightInterrupted as err:
                    outcome, reason = "aborted", str(err)
                    self.event(f"landing everyone: {err}")
                except Exception as err:  # noqa: BLE001 - any failure in the air lands everyone
                    outcome, reason = "aborted", f"{type(err).__name__}: {err}"
                    self.event(f"landing everyone after an error: {reason}")
                finally:
                    self.outcome, self.reason = outcome, reason
                    try:
                        self.land_all()
                    except KeyboardInterrupt:
                        self.event("second Ctrl-C: ABORT to every drone (each lands itself)")
                        self.abort_all()
        except PreflightError as err:
            reason = str(err)
            raise
        except KeyboardInterrupt:
            outcome, reason = "interrupted", "Ctrl-C before take-off"
            raise
        finally:
            self.outcome, self.reason = outcome, reason
            self.shutdown()
            self.metadata = self.write_metadata(outcome, reason, self.airborne)
            _release_cflib_log(log_handler)
        return FlightResult(outcome, reason, self.run_dir, self.metadata)

    def prepare(self) -> None:
        """Everything before take-off; raises :class:`PreflightError`."""
        plan = self.plan
        check_geometry(self.mission, plan)
        configs = mission_configs(self.mission, self.mission_id)
        if self.onboard:
            self._phase("positioning")
            self.event(f"positioning {plan.limits.positioning}: each drone estimates its own "
                       "position, no MoCap, no poses streamed")
        else:
            self.open_mocap()
        self._phase("connect")
        try:
            self.links = connect_swarm([(d.name, d.uri, d.body) for d in self.drones],
                                       self.factory, self.connect_timeout_s)
        except LinkError as err:
            raise PreflightError(str(err)) from None
        self.timings["connected"] = round(self.now(), 3)
        try:
            for link in self.link_list:
                check_app(link)
                link.hello()
                self.firmware[link.name] = {"uri": link.uri,
                                            "protocol_version": str(PROTOCOL_VERSION)}
                for name in ("firmware.revision0", "firmware.modified"):
                    if link.has_param(name):
                        self.firmware[link.name][name] = link.get_param(name)
            self.event(f"all drones run app_phasebal, protocol version {PROTOCOL_VERSION}")
            for link in self.link_list:
                link.set_param("stabilizer.estimator", ESTIMATOR_KALMAN)
                link.set_param("stabilizer.controller", CONTROLLER_PID)
            self.event("Kalman estimator and PID controller set and read back")
            period_ms = max(10, int(round(1000.0 / plan.telemetry_hz / 10.0)) * 10)
            for link in self.link_list:
                start_logging(link, self.telemetry, period_ms)
            self.start_positioning_log()
        except LinkError as err:
            raise PreflightError(str(err)) from None

        self.print_budget()
        if not self.onboard:
            assert self.mocap is not None
            self.recorder = MocapWriter(self.run_dir / "mocap.csv")
            self.recorder.start()
            self.poses = PoseStream(self.mocap, self.link_list, plan.pose_rate_hz, self.recorder)
            self.poses.start()

        self._phase("reset_estimators")
        try:
            for link in self.link_list:
                link.set_param("kalman.resetEstimation", 1)
            time.sleep(0.1)
            for link in self.link_list:
                link.set_param("kalman.resetEstimation", 0)
        except LinkError as err:
            raise PreflightError(str(err)) from None
        if self.onboard:
            self.wait_positioning(timeout_s=10.0)
        else:
            self.wait_converged(timeout_s=10.0)

        self._phase("preflight")
        volts = {}
        for link in self.link_list:
            _, pose = self.telemetry.snapshot(link.name)
            assert pose is not None
            volts[link.name] = float(pose["pm.vbat"])
        for note in check_battery(volts, plan, {d.name: d.voltage_warning for d in self.drones}):
            self.event(f"warning: {note}")
        check_standing(self.poses.positions() if self.poses else self.estimates(), plan)
        self.event("preflight passed: battery " + ", ".join(f"{n} {v:.2f} V"
                                                             for n, v in volts.items()))

        self._phase("upload")
        try:
            for link, cfg in zip(self.link_list, configs, strict=True):
                self.crcs[link.name] = link.upload(cfg)
        except LinkError as err:
            raise PreflightError(str(err)) from None
        self.wait_configured()
        self.event(f"mission {self.mission_id} configured on every drone (CRC-32 verified)")
        self.heartbeat = Heartbeat(self.link_list, self.mission_id, plan.heartbeat_period_s)
        self.heartbeat.start()

    def open_mocap(self) -> None:
        """Open the MoCap source and check every body is tracked; raises PreflightError."""
        assert self.mocap is not None
        self._phase("mocap")
        try:
            self.mocap.open()
            self.mocap.preflight([d.body for d in self.drones], timeout=3.0)
        except MissingBodyError as err:
            raise PreflightError(
                f"{err} (bodies of this flight: "
                + ", ".join(f"{d.name} -> {d.body}" for d in self.drones) + ")") from None
        except MocapError as err:
            raise PreflightError(f"MoCap {self.mocap_spec}: {err}") from None

    def start_positioning_log(self) -> None:
        """The positioning log block of every drone (health and the estimator's uncertainty)."""
        log = PositioningLog(self.link_list, self.plan.limits.positioning, period_ms=100)
        missing = {n: v for n, v in log.missing().items() if v}
        if missing and self.onboard:
            raise PreflightError(
                "positioning: " + "; ".join(f"{n}: the firmware has no log {', '.join(v)}"
                                            for n, v in missing.items())
                + " (flash the standard crazyflie-firmware build with app_phasebal)")
        log.start()
        self.positioning = log

    def estimates(self) -> dict[str, tuple[float, float, float]]:
        """Each drone's latest stateEstimate.x/y/z (m), from the telemetry."""
        out = {}
        for link in self.link_list:
            _, pose = self.telemetry.snapshot(link.name)
            if pose is not None:
                out[link.name] = (pose["stateEstimate.x"], pose["stateEstimate.y"],
                                  pose["stateEstimate.z"])
        return out

    def wait_positioning(self, timeout_s: float) -> None:
        """Wait until every drone's positioning passes the preflight; raises PreflightError."""
        assert self.positioning is not None
        deadline = time.monotonic() + timeout_s
        time.sleep(0.5)  # past the reset: the estimator's covariance starts large
        while True:
            problems = check_positioning(self.mission, self.positioning.readings(),
                                         self.estimates())
            if not problems:
                stds = ", ".join(f"{r.drone} {1000 * r.std_m:.0f} mm"
                                 for r in self.positioning.readings())
                self.event(f"positioning ready ({self.plan.limits.positioning}): std. dev. {stds}")
                return
            if time.monotonic() > deadline:
                raise PreflightError(f"positioning not ready after {timeout_s:g} s:\n"
                                     + describe_positioning(problems))
            time.sleep(0.2)

    def wait_converged(self, timeout_s: float) -> None:
        """Wait until every estimate sits on its MoCap pose; raises PreflightError."""
        deadline = time.monotonic() + timeout_s
        time.sleep(0.3)
        while True:
            est = {}
            for link in self.link_list:
                _, pose = self.telemetry.snapshot(link.name)
                if pose is not None:
                    est[link.name] = (pose["stateEstimate.x"], pose["stateEstimate.y"],
                                      pose["stateEstimate.z"])
            assert self.poses is not None
            ref = self.poses.positions()
            far = check_converged(est, ref, CONVERGED_M)
            missing = [link.name for link in self.link_list if link.name not in est]
            if not far and not missing:
                self.event("estimators reset and converged to the MoCap poses")
                return
            if time.monotonic() > deadline:
                if missing:
                    raise PreflightError(f"no telemetry from {', '.join(missing)} within "
                                         f"{timeout_s:g} s: the link is too weak or the drone "
                                         "is busy")
                raise PreflightError(
                    f"the estimate does not converge to the MoCap pose: "
                    f"{describe_far(far, est, ref)}. Check that each MoCap body is the "
                    "drone's own (agent body names), that the MoCap frame is z-up in m, and "
                    "that the drone receives the poses")
            time.sleep(0.1)

    def wait_configured(self, timeout_s: float = 3.0) -> None:
        """Every drone reports CONFIGURED; raises PreflightError."""
        deadline = time.monotonic() + timeout_s
        while True:
            states = {link.name: self.drone_state(link) for link in self.link_list}
            if all(s == State.CONFIGURED for s in states.values()):
                return
            if time.monotonic() > deadline:
                raise PreflightError(
                    "the configuration was acknowledged but not every drone is CONFIGURED: "
                    + ", ".join(f"{n} {s.name if s else '?'}" for n, s in states.items()))
            time.sleep(0.05)

    def print_budget(self) -> None:
        """Print the radio airtime budget of the pose stream (and warn when over it)."""
        groups: dict[str, list[str]] = {}
        for d in self.drones:
            groups.setdefault(d.radio, []).append(d.name)
        other = {"heartbeats": 1.0 / self.plan.heartbeat_period_s}
        pose_rate = 0.0 if self.onboard else self.plan.pose_rate_hz  # no poses: onboard
        for radio, names in groups.items():
            b = airtime_budget(len(names), pose_rate, other, radio=self.plan.radio)
            self.budget[radio] = {
                "drones": names, "pose_rate_hz": b.pose_rate_hz, "total_pps": b.total_pps,
                "capacity_pps": b.capacity_pps, "utilisation": b.utilisation,
                "warning": b.warning,
            }
            self.console.print(
                f"airtime {radio}: {len(names)} drone(s) x {b.pose_rate_hz:g} Hz poses + "
                f"heartbeats = {b.total_pps:.0f} packets/s of ~{b.capacity_pps:.0f} "
                f"({100 * b.utilisation:.0f} %, {self.plan.radio})", highlight=False,
                markup=False)
            if b.warning:
                self.console.print(f"warning: {b.warning}", style="yellow", highlight=False,
                                   markup=False)

    def fly(self) -> tuple[str, str]:
        """TAKEOFF .. LAND; returns (outcome, reason). Failures raise FlightInterrupted."""
        plan = self.plan
        self._phase("takeoff")
        self.command_all(Command.TAKEOFF, {State.TAKEOFF, State.HOVER})
        self.wait_states({State.HOVER}, takeoff_timeout_s(plan.limits), "take-off")
        self._phase("goto_start")
        self.command_all(Command.GO_TO_START, {State.GOTO_START, State.HOLD})
        farthest = 0.0
        for link, agent in zip(self.link_list, self.mission.agents, strict=True):
            _, pose = self.telemetry.snapshot(link.name)
            if pose:
                farthest = max(farthest, math.dist((pose["stateEstimate.x"],
                                                     pose["stateEstimate.y"]),
                                                    (agent.x, agent.y)))
        self.wait_states({State.HOLD}, goto_timeout_s(plan.limits, farthest), "go-to-start")
        self._phase("run")
        self.command_all(Command.START, {State.RUN})
        start = time.monotonic()
        balanced_since: float | None = None
        ended = f"maneuver of {plan.maneuver_s:g} s done"
        while True:
            reason = self.check_failures()
            if reason:
                raise FlightInterrupted(reason)
            # A drone whose link is lost flies on alone (optional ground link): not judged here.
            states = [self.drone_state(link) for link in self.link_list
                      if link.name not in self.lost]
            if any(s != State.RUN for s in states) and time.monotonic() - start > 1.0:
                raise FlightInterrupted("a drone left RUN: " + ", ".join(
                    f"{link.name} {s.name if s else '?'}"
                    for link, s in zip(self.link_list, states, strict=True)))
            elapsed = time.monotonic() - start
            err = self.gap_error()
            self._note = f"gap error {err:.3f} rad" if math.isfinite(err) else ""
            if plan.balanced_hold_s is not None:
                if math.isfinite(err) and err < plan.balanced_gap_rad:
                    balanced_since = balanced_since or time.monotonic()
                    if time.monotonic() - balanced_since >= plan.balanced_hold_s:
                        ended = (f"balanced (gap error < {plan.balanced_gap_rad:g} rad) for "
                                 f"{plan.balanced_hold_s:g} s")
                        break
                else:
                    balanced_since = None
            if elapsed >= plan.maneuver_s:
                break
            self.draw()
            time.sleep(0.05)
        self.timings["run_end"] = round(self.now(), 3)
        self.event(ended)
        self._phase("land")
        self.command_all(Command.LAND, {State.LANDING, State.IDLE})
        self.wait_states({State.IDLE}, landing_timeout_s(plan.limits), "landing")
        self._phase("landed")
        self.await_lost()  # a drone that flew on alone: what it did, once its link is back
        return "completed", ended

    def land_all(self) -> None:
        """Land every drone still flying (LAND, else ABORT, else phasebal.abort) and wait."""
        pending = []
        for link in self.link_list:
            if link.name in self.lost:
                continue
            state = self.drone_state(link)
            if state in LANDABLE:
                pending.append(link)
        if pending:
            self._phase("emergency_land")
        for link in pending:
            try:
                ack = link.command(self.mission_id, Command.LAND, timeout=0.5, tries=2)
                if ack["result"] == Result.OK or State(ack["state"]) in (State.LANDING,
                                                                          State.ABORT,
                                                                          State.IDLE):
                    continue
                link.command(self.mission_id, Command.ABORT, timeout=0.5, tries=2)
            except LinkError:
                try:
                    link.set_param("phasebal.abort", 1, timeout=1.0)
                except LinkError as err:
                    self.event(f"could not command a landing: {err}", link.name)
        deadline = time.monotonic() + landing_timeout_s(self.plan.limits)
        while time.monotonic() < deadline:
            self.check_failures()
            flying = [link for link in self.link_list if link.name not in self.lost
                      and self.drone_state(link) in AIRBORNE]
            if not flying:
                break
            self.draw()
            time.sleep(0.05)
        else:
            self.event("not every drone reported landing in time: "
                       + ", ".join(link.name for link in self.link_list
                                   if self.drone_state(link) in AIRBORNE))
        self.await_lost()
        for link in self.link_list:
            code = self.last_error(link)
            if code in FAILSAFE_ERRORS and link.name not in self.lost:
                self._note_failsafe(link, code, True, "reported by the drone")
        self.draw(force=True)

    def abort_all(self) -> None:
        """PB_CMD_ABORT to every drone without waiting (each lands by itself)."""
        for link in self.link_list:
            try:
                link.command(self.mission_id, Command.ABORT, timeout=0.2, tries=1)
            except LinkError:
                pass

    def await_lost(self) -> None:
        """Wait for lost links to come back and read which failsafe landed each drone.

        Meanwhile the keeper goes on sending LAND (and, once overdue, the
        emergency stop). A drone whose link never returns is recorded with what
        was measured: when it was lost, what was sent to it and when its MoCap
        body came down; no failsafe is assumed for it.
        """
        if not self.lost:
            return
        limits = self.plan.limits
        stop_after = limits.heartbeat_timeout_s + limits.landing_bound_s
        grace = stop_after + 3.0  # the emergency stop goes out before we give up waiting
        for info in self.lost_info.values():
            if info.get("stop_after_s") is not None:  # flew on alone: its run limit first
                grace = max(grace, info["stop_after_s"] + 3.0
                            - (self.now() - info["lost_at_s"]))
        deadline = time.monotonic() + grace
        while time.monotonic() < deadline:
            self.check_failures()
            if all(info["back_at_s"] is not None for info in self.lost_info.values()):
                break
            self.draw()
            time.sleep(0.1)
        for name, info in self.lost_info.items():
            if info["back_at_s"] is not None:
                continue
            landed = info["mocap_landed_at_s"]
            self.failsafes.append({
                "drone": name, "code": None,
                "failsafe": "unknown: the link did not return",
                "t": landed, "confirmed": False,
                "how": (f"link lost at {info['lost_at_s']:.1f} s; heartbeats stopped, "
                        f"{info['land_commands']} LAND commands and {info['stop_commands']} "
                        "emergency stops sent; "
                        + (f"MoCap saw it on the ground at {landed:.1f} s" if landed is not None
                           else "MoCap did not see it come down")),
            })
            self.event("link still lost: "
                       + ("on the ground by MoCap" if landed is not None
                          else "NOT seen on the ground by MoCap: check the drone"), name)

    def shutdown(self) -> None:
        """Stop the streams, finish the run directory, close MoCap and links."""
        for thread in (self.heartbeat, self.poses, self.keeper):
            if thread is not None:
                thread.stop()
        if self.recorder is not None:
            self.recorder.stop()
        try:
            if self.mocap is not None:
                self.mocap.close()
        except Exception:  # noqa: BLE001 - closing must not hide the flight's own outcome
            pass
        if self.positioning is not None:
            self.positioning.stop()
            try:
                self.positioning.write(self.run_dir / POSITIONING_FILE, self.t0)
            except OSError as err:
                self.event(f"could not write {POSITIONING_FILE}: {err}")
        if self.writer is not None:
            try:
                self.writer.finish()
            except OSError as err:
                self.event(f"could not finish the run directory: {err}")
        try:
            self.write_final_tables()
        except OSError as err:
            self.event(f"could not rewrite telemetry.csv and status.csv: {err}")
        if self.links is not None:
            self.links.close()

    def write_final_tables(self) -> None:
        """telemetry.csv and status.csv once more, whole and in time order.

        The telemetry gets the final clock alignment; each file is replaced only
        once the new one is complete (the incremental file stays until then).
        """
        table = self.telemetry.table(self.t0)
        if table is not None:
            columns = [table[c] for c in TELEMETRY_COLUMNS]
            rows = list(zip(*(c.tolist() for c in columns), strict=True))
            write_text_atomically(self.run_dir / "telemetry.csv",
                                  ",".join(TELEMETRY_COLUMNS) + "\n" + csv_lines(rows))
        status = []
        for link in self.link_list:
            status += [(round(t - self.t0, 4), link.name, *(pkt[k] for k in STATUS_FIELDS))
                       for t, pkt in list(link.history)]
        status.sort(key=lambda r: r[0])
        write_text_atomically(self.run_dir / "status.csv",
                              ",".join(STATUS_COLUMNS) + "\n" + csv_lines(status))

    def metadata_record(self) -> dict[str, Any]:
        """metadata.json as of now: mission, versions, drones, timings, events, failsafes, links.

        Written at every phase and every flush while flying (outcome
        ``in_progress`` and the current ``phase``), and once more at the end.
        """
        import cflib

        from .. import __version__ as phasebal_version

        links = {}
        rates = self.telemetry.rates()
        for link in self.link_list:
            c = link.counters
            links[link.name] = {
                "uri": link.uri, "log_packets": c.log_packets, "status_frames": c.status,
                "acks": c.acks, "bad_frames": c.bad_frames, "extposes_sent": c.extposes,
                "law_samples_per_s": round(rates.get(link.name, 0.0), 3),
                "longest_log_gap_s": round(c.longest_log_gap_s, 3),
                "lost_at_s": self.lost.get(link.name),
            }
        lost = {name: {k: v for k, v in info.items() if not k.startswith("_")}
                for name, info in list(self.lost_info.items())}
        threads = {}
        for thread in (self.poses, self.recorder, self.heartbeat, self.writer, self.keeper):
            if thread is not None:
                threads[thread.name] = thread.problem() or "ok"
        meta = {
            "format": "phasebal-run/1",
            "kind": "flight",
            "outcome": self.outcome,
            "reason": self.reason,
            "phase": self.phase,
            "updated_s": round(self.now(), 3),
            "airborne": self.airborne,
            "started_unix": self.started_wall,
            "mission_id": self.mission_id,
            "mission_path": str(self.mission.path) if self.mission.path else None,
            "mission_sha256": self.mission.sha256,
            "mission_text": self.mission.text,
            "versions": {
                "phasebal": phasebal_version, "cflib": getattr(cflib, "__version__", "0.1.34"),
                "protocol": PROTOCOL_VERSION, "python": platform.python_version(),
                "firmware": self.firmware,
            },
            "drones": [{"name": d.name, "uri": d.uri, "body": d.body} for d in self.drones],
            "mocap": self.mocap_spec,
            "positioning": {"system": self.plan.limits.positioning,
                            "ground_link": self.plan.limits.ground_link,
                            "std_max_m": self.plan.limits.std_max_m if self.onboard else None},
            # One flat table: the drones' limits, then the ground's own values.
            "plan": {**dataclasses.asdict(self.plan.limits),
                     **{k: getattr(self.plan, k) for k in self.plan.__dataclass_fields__
                        if k != "limits"}},
            "config_crc": self.crcs,
            "timings_s": dict(self.timings),
            "events": list(self.events),
            "failsafes": list(self.failsafes),
            "lost_drones": lost,
            "ground_failures": list(self.ground_failures),
            "ground_threads": threads,
            "links": links,
            "airtime": self.budget,
            "pose_stream": {"frames": self.poses.frames, "sent": self.poses.sent,
                            "send_errors": self.poses.send_errors} if self.poses else None,
            "mocap_recording": {"frames_written": self.recorder.frames_written,
                                "frames_dropped": self.recorder.dropped}
            if self.recorder else None,
            "heartbeats": {"sent": self.heartbeat.sent, "send_errors": self.heartbeat.send_errors,
                           "stopped_for": {n: round(t - self.t0, 3)
                                           for n, t in self.heartbeat.dropped.items()}}
            if self.heartbeat else None,
        }
        return meta

    def write_metadata(self, outcome: str, reason: str, airborne: bool) -> dict[str, Any]:
        """The final metadata.json (replaced atomically); returns it."""
        from .run_writer import write_json_atomically

        self.outcome, self.reason, self.airborne = outcome, reason, airborne
        meta = self.metadata_record()
        write_json_atomically(self.run_dir / "metadata.json", meta)
        return meta
