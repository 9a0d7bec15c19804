"""The simulated world of the app in the loop: N app instances in lock-step.

Each drone is a :class:`~phasebal.swarm.app_instance.AppInstance` (its own
copy of the app and host platform, its own response model).
:class:`SimulatedWorld` is everything around them, advanced 1 ms at a time:

- MoCap: poses at ``MocapSettings.rate_hz`` with Gaussian noise, a fixed
  latency and random dropouts, injected as external poses.
- P2P medium: every broadcast reaches every other drone after a latency plus
  jitter, unless lost (independent per receiver, ``beacon_loss``) or collided
  (two senders in the same millisecond: both lost for everyone).
- Ground station: uploads the configuration over the app channel with the
  wire protocol (:mod:`phasebal.protocol`), sends the commands (takeoff,
  go to start, start, land) when every drone is ready, and a heartbeat.

For the virtual Crazyflies of the SITL (:mod:`phasebal.sitl.virtual_swarm`)
the real ground station does the ground side over cflib, so it can be
switched off (``ground_station=False``), and the MoCap can be published
instead of injected (``mocap_mode="external"``): the estimator then gets only
the poses that arrive over CRTP, and the noisy, late, gappy MoCap frames go
to :attr:`SimulatedWorld.mocap_listeners`.

Deterministic under ``seed``: one random generator, lock-step time, exactly
one thread running at a time.
"""

from __future__ import annotations

import csv
import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import analysis
from ..core import Law, LawConfig, with_effective_u_max
from ..drone_config import flight_limits, goto_timeout_s, landing_timeout_s, takeoff_timeout_s
from ..protocol import (
    Command,
    FlightLimits,
    MissionConfig,
    Sender,
    State,
    config_packets,
    decode,
    state_name,
)
from ..protocol.wire import WireError
from .app_instance import AppInstance, ResponseModel
from .positioning import DronePositioning, PositioningSettings, default_room

#: P2P port of the phase beacons (app_phasebal.c BEACON_P2P_PORT).
BEACON_PORT = 5
#: How the simulated MoCap reaches the estimators: injected by the simulation,
#: or only published (the ground station streams it over CRTP).
MOCAP_INTERNAL, MOCAP_EXTERNAL = "internal", "external"
#: A published MoCap pose: (x, y, z m, qx, qy, qz, qw), or None (not tracked).
MocapPose = tuple[float, float, float, float, float, float, float] | None
#: Telemetry columns of :class:`AppResult`.
COLUMNS = ("t", "agent", "x", "y", "z", "theta", "psi", "u", "e", "state")
#: The drone's 32-bit millisecond tick wraps here.
TICK_WRAP = 1 << 32


@dataclass(frozen=True)
class AppSettings:
    """What the simulated world adds to the law: the mission's limits, the pads, the id.

    ``limits`` are the mission's flight and safety limits, as every drone gets
    them (:func:`phasebal.drone_config.flight_limits`, the schema's defaults
    included); with no arena box the world takes the curve's box grown by
    delta + 1 m, including the pads. ``pads``: takeoff positions (m); ``None``
    puts them on a row 1 m below the arena's curve box. ``mission_id``: the id
    the simulated ground station uploads.
    """

    limits: FlightLimits
    pads: Sequence[tuple[float, float]] | None = None
    mission_id: int = 1


@dataclass(frozen=True)
class MocapSettings:
    """Simulated motion capture: rate (Hz), noise (m, rad), latency (ms), dropout probability."""

    rate_hz: float = 100.0
    position_noise_m: float = 0.001
    yaw_noise_rad: float = 0.003
    latency_ms: int = 10
    dropout: float = 0.0


@dataclass(frozen=True)
class P2PSettings:
    """Simulated P2P medium: loss probability per receiver, latency and jitter (ms)."""

    loss: float = 0.0
    latency_ms: int = 1
    jitter_ms: int = 1
    collisions: bool = True


@dataclass
class AppResult:
    """Telemetry of an app-in-the-loop flight, one row per agent per 20 ms.

    ``rows`` has :data:`COLUMNS`: t (s), agent (name), x, y, z (m, truth),
    theta (rad, the heading the law uses), psi (rad, onboard curve phase),
    u (rad/s), e (m, |e| of the true position at the onboard heading; NaN
    outside RUN), state (onboard state name). In RUN, theta and psi are the
    onboard values of the last law step carried to the row's instant along
    the turn rate u being applied. ``events`` lists ground-station
    events (acks, refusals) as (t, agent, text).
    """

    names: list[str]
    rows: list[dict[str, Any]]
    events: list[tuple[float, str, str]] = field(default_factory=list)
    run_window: tuple[float, float] = (math.nan, math.nan)
    console: dict[str, str] = field(default_factory=dict)

    def column(self, name: str, agent: str | None = None, state: str | None = None) -> np.ndarray:
        """One column as an array, optionally for one agent and one state."""
        return np.array(
            [
                r[name]
                for r in self.rows
                if (agent is None or r["agent"] == agent) and (state is None or r["state"] == state)
            ]
        )

    def write_csv(self, path: Path) -> None:
        """Write the rows as CSV with :data:`COLUMNS`."""
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            w.writerows(self.rows)


def gap_error(phases: Sequence[float]) -> float:
    """Largest deviation (rad) of the sorted phase gaps from 2 pi / N (one sample of analysis's)."""
    return float(analysis.gap_error(np.asarray(phases, dtype=float))[0])


def _default_arena(law: LawConfig, pads, starts, height) -> tuple[tuple, tuple]:
    c = law.curve
    r = max(c.a, c.b) + law.delta + 1.0
    xs = [c.center[0] - r, c.center[0] + r] + [p[0] for p in pads] + [s[0] for s in starts]
    ys = [c.center[1] - r, c.center[1] + r] + [p[1] for p in pads] + [s[1] for s in starts]
    return ((min(xs) - 0.5, min(ys) - 0.5, -0.5), (max(xs) + 0.5, max(ys) + 0.5, height + 1.5))


def _default_pads(law: LawConfig, n: int) -> list[tuple[float, float]]:
    c = law.curve
    y = c.center[1] - max(c.a, c.b) - 1.0
    return [(c.center[0] + 0.6 * (k - (n - 1) / 2), y) for k in range(n)]


class SimulatedWorld:
    """N app instances flying one mission; see the module docstring.

    ``law`` and ``starts`` ((x, y, heading rad) per agent) define the mission.
    ``hooks`` are ``(t_s, callable(world))`` run once when time passes t_s
    (failsafe tests: stop MoCap, silence a peer, drain a battery, ...).

    ``mocap_mode``: :data:`MOCAP_INTERNAL` injects the simulated MoCap into
    the estimators; :data:`MOCAP_EXTERNAL` does not (poses come over CRTP).
    Either way every MoCap frame, as released after its latency, goes to each
    of :attr:`mocap_listeners` as ``listener(t_capture_s, poses)`` with one
    :data:`MocapPose` per agent (None: dropped out or MoCap stopped).
    ``ground_station=False`` switches the ground side off (no heartbeat, no
    reading of the drones' app-channel replies; :meth:`fly` refuses), for a
    real ground station on the app channel. ``record=False`` keeps no
    telemetry rows (a server running for hours). ``boot_ticks`` sets each
    drone's tick at the start (ms, any 32-bit value: a test of the tick's wrap);
    by default they are random, 1 to 60 s after boot.

    ``positioning`` (:class:`~phasebal.swarm.positioning.PositioningSettings`)
    gives every drone a Lighthouse or Loco deck in that room (none given: the
    :func:`~phasebal.swarm.positioning.default_room` of the arena): the drones
    then position themselves (no MoCap poses, none published) and
    :attr:`positioning_models` holds each drone's model, to degrade it.
    """

    def __init__(
        self,
        law: LawConfig,
        starts: Sequence[tuple[float, float, float]],
        settings: AppSettings,
        names: Sequence[str] | None = None,
        mocap: MocapSettings | None = None,
        p2p: P2PSettings | None = None,
        model: ResponseModel | None = None,
        seed: int = 0,
        mocap_mode: str = MOCAP_INTERNAL,
        ground_station: bool = True,
        record: bool = True,
        positioning: PositioningSettings | None = None,
        boot_ticks: Sequence[int] | None = None,
    ):
        if mocap_mode not in (MOCAP_INTERNAL, MOCAP_EXTERNAL):
            raise ValueError(
                f"mocap_mode must be {MOCAP_INTERNAL!r} or {MOCAP_EXTERNAL!r}, not {mocap_mode!r}"
            )
        self.mocap_mode = mocap_mode
        self.ground_station = ground_station
        self.record = record
        #: Called with (t_capture_s, [MocapPose per agent]) for each released MoCap frame.
        self.mocap_listeners: list[Callable[[float, list[MocapPose]], None]] = []
        self.law = law
        self.n = len(starts)
        if self.n != law.n_agents:
            raise ValueError(f"{self.n} starts given but the law is configured for {law.n_agents}")
        self.starts = [(float(x), float(y), float(heading)) for x, y, heading in starts]
        self.names = list(names) if names else [f"cf{k + 1}" for k in range(self.n)]
        self.settings = settings
        self.mocap = mocap or MocapSettings()
        self.p2p = p2p or P2PSettings()
        self.model = model or ResponseModel()
        self.rng = np.random.default_rng(seed)
        self._law = Law(law)
        s = self.settings
        self.pads = list(s.pads) if s.pads else _default_pads(law, self.n)
        amin, amax = _default_arena(law, self.pads, self.starts, s.limits.height)
        self.arena_min = s.limits.arena_min or amin
        self.arena_max = s.limits.arena_max or amax
        self.t_ms = 0
        self.drones: list[AppInstance] = []
        if boot_ticks is not None and len(boot_ticks) != self.n:
            raise ValueError(f"{len(boot_ticks)} boot ticks given for {self.n} drones")
        for k in range(self.n):
            boot = int(self.rng.integers(1000, 60000))
            if boot_ticks is not None:
                boot = int(boot_ticks[k]) % TICK_WRAP
            d = AppInstance(radio_id=k + 1, boot_tick=boot, model=self.model)
            px, py = self.pads[k]
            d.place(px, py, 0.0, float(self.rng.uniform(-math.pi, math.pi)))
            self.drones.append(d)
        self.boot = [d.tick for d in self.drones]
        if positioning is None:
            positioning = PositioningSettings(self.settings.limits.positioning)
        elif positioning.system != self.settings.limits.positioning:
            raise ValueError(f"the room is {positioning.system!r} but the drones are configured "
                             f"for {self.settings.limits.positioning!r} (FlightLimits.positioning)")
        self.positioning = positioning
        if self.positioning.onboard and not (self.positioning.base_stations
                                             or self.positioning.anchors):
            # A system without a room: base stations / anchors around the arena.
            self.positioning = default_room(self.positioning.system, self.arena_min,
                                            self.arena_max, self.positioning.loco_mode)
        #: Each drone's positioning model (empty with MoCap).
        self.positioning_models: list[DronePositioning] = []
        if self.positioning.onboard:
            for d in self.drones:
                seed = int(self.rng.integers(0, 2**31))
                self.positioning_models.append(DronePositioning(d, self.positioning, seed))
        self.ground = [Sender() for _ in range(self.n)]
        self.mocap_enabled = [True] * self.n
        self.beacons_enabled = [True] * self.n
        self.heartbeat_enabled = True
        self.hooks: list[tuple[float, Callable[[SimulatedWorld], None]]] = []
        self.events: list[tuple[float, str, str]] = []
        self.received: list[list[Any]] = [[] for _ in range(self.n)]
        self.rows: list[dict[str, Any]] = []
        self._pose_queue: list[list[tuple[int, int, MocapPose]]] = [[] for _ in range(self.n)]
        self._released: list[MocapPose] = [None] * self.n
        self._released_at: int | None = None
        self._p2p_queue: list[tuple[int, int, int, bytes]] = []
        self._ids = {
            "psi": "phasebal.psi",
            "u": "phasebal.u",
            "theta": "phasebal.theta",
            "state": "phasebal.state",
        }
        for d in self.drones:
            d.start()

    # ---- ground station -------------------------------------------------------------------
    def mission_config(self, k: int) -> MissionConfig:
        """The wire configuration of agent k."""
        s = self.settings
        # The world's arena: the mission's, or the one derived around curve and pads.
        limits = dataclasses.replace(s.limits, arena_min=tuple(self.arena_min),
                                     arena_max=tuple(self.arena_max))
        return MissionConfig(mission_id=s.mission_id, law=with_effective_u_max(self.law),
                             agent_index=k, start=self.starts[k], limits=limits)

    def send(self, k: int, frame: bytes) -> None:
        """Ground -> drone k, one app-channel frame."""
        self.drones[k].appchannel_send(frame)

    def upload(self, k: int | None = None) -> None:
        """Upload the configuration (six parts and the commit) to one drone or all."""
        for j in range(self.n) if k is None else [k]:
            config = self.mission_config(j)
            u_max, lo, hi = config.law.u_max, config.limits.arena_min, config.limits.arena_max
            # mission_config sends the effective u_max and the world's arena
            assert u_max is not None and lo is not None and hi is not None
            # Test instrumentation: the drone's judge of setpoints and HL calls gets the mission.
            self.drones[j].judge_mission(config.law.speed, u_max, lo, hi)
            for frame in config_packets(config, self.ground[j]):
                self.send(j, frame)
                self.advance(2)

    def command(self, command: Command, k: int | None = None) -> None:
        """Send a command to one drone or all."""
        for j in range(self.n) if k is None else [k]:
            self.send(j, self.ground[j].command(self.settings.mission_id, command))

    # ---- the world -------------------------------------------------------------------------
    def _mocap(self, k: int, now: int) -> None:
        if self.positioning.onboard:
            return  # the drones position themselves: no MoCap in the room
        m = self.mocap
        period = max(1, int(round(1000.0 / m.rate_hz)))
        if now % period == 0:
            pose: MocapPose = None
            if self.mocap_enabled[k] and self.rng.random() >= m.dropout:
                tr = self.drones[k].truth()
                nx, ny, nz = self.rng.normal(0.0, m.position_noise_m, 3)
                yaw = tr["yaw"] + self.rng.normal(0.0, m.yaw_noise_rad)
                pose = (
                    tr["x"] + nx,
                    tr["y"] + ny,
                    tr["z"] + nz,
                    0.0,
                    0.0,
                    math.sin(yaw / 2),
                    math.cos(yaw / 2),
                )
            # A frame without this body is queued too: the published frame marks it untracked.
            self._pose_queue[k].append((now + m.latency_ms, now, pose))
        q = self._pose_queue[k]
        while q and q[0][0] <= now:
            _, captured, pose = q.pop(0)
            if pose is not None and self.mocap_mode == MOCAP_INTERNAL:
                self.drones[k].send_extpose(*pose)
            self._released[k] = pose
            self._released_at = captured

    def _medium(self, sent: list[tuple[int, int, int, bytes]]) -> None:
        """sent: (simulated ms, sender, port, data) of this millisecond."""
        p = self.p2p
        collided = p.collisions and len({s for _, s, _, _ in sent}) > 1
        if collided:
            self.events.append((self.t_ms / 1000.0, self.names[sent[0][1]], "P2P collision"))
            return
        for t, sender, port, data in sent:
            if not self.beacons_enabled[sender]:
                continue
            for k in range(self.n):
                if k == sender or self.rng.random() < p.loss:
                    continue
                delay = p.latency_ms + (
                    int(self.rng.integers(0, p.jitter_ms + 1)) if p.jitter_ms else 0
                )
                self._p2p_queue.append((t + max(1, delay), k, port, data))

    def advance(self, ms: int) -> None:
        """Advance the world by ``ms`` milliseconds."""
        for _ in range(ms):
            self.t_ms += 1
            now = self.t_ms
            while self.hooks and self.hooks[0][0] * 1000.0 <= now:
                self.hooks.pop(0)[1](self)
            if self._p2p_queue:
                due = [q for q in self._p2p_queue if q[0] <= now + 1]
                if due:
                    self._p2p_queue = [q for q in self._p2p_queue if q[0] > now + 1]
                    for at, k, port, data in due:
                        self.drones[k].p2p_deliver(port, data, (self.boot[k] + at) % TICK_WRAP)
            sent = []
            for k, d in enumerate(self.drones):
                self._mocap(k, now)
                if d.advance(1):
                    for tick, port, data in d.p2p_pop():
                        sent.append(((tick - self.boot[k]) % TICK_WRAP, k, port, data))
            if sent:
                self._medium(sent)
            if self._released_at is not None:
                self._publish_mocap()
            if self.record and now % 20 == 0:
                self._record(now)
            if self.ground_station and now % 200 == 0:
                self._ground_tick()

    def _publish_mocap(self) -> None:
        captured, self._released_at = self._released_at, None
        if self.mocap_listeners and captured is not None:
            poses = list(self._released)
            for listener in self.mocap_listeners:
                listener(captured / 1000.0, poses)

    def _ground_tick(self) -> None:
        if self.heartbeat_enabled:
            self.command(Command.HEARTBEAT)
        for k, d in enumerate(self.drones):
            for frame in d.appchannel_receive():
                try:
                    pkt = decode(frame)
                except WireError as err:
                    self.events.append((self.t_ms / 1000.0, self.names[k], f"bad frame: {err}"))
                    continue
                self.received[k].append(pkt)
                if pkt.name in ("PB_COMMAND_ACK", "PB_CONFIG_ACK", "PB_HELLO") and not (
                    pkt.name == "PB_COMMAND_ACK" and pkt["command"] == int(Command.HEARTBEAT)
                ):
                    self.events.append(
                        (self.t_ms / 1000.0, self.names[k], f"{pkt.name} {pkt.fields}")
                    )

    def _record(self, now: int) -> None:
        t = now / 1000.0
        for k, d in enumerate(self.drones):
            tr = d.truth()
            name = state_name(int(d.log_get("phasebal.state")))
            u = d.log_get("phasebal.u")
            psi = d.log_get("phasebal.psi")
            if name == "RUN":
                # The onboard values belong to the last law step: carry heading and
                # phase to this instant along the turn being applied.
                lag = ((d.tick - int(d.log_get("phasebal.lawTick"))) & 0xFFFFFFFF) / 1000.0
                theta = d.log_get("phasebal.theta") + u * lag
                kappa = self._law.curve.at(theta).kappa
                psi = (psi + 2 * math.pi / (self._law.curve.perimeter * kappa) * u * lag) % (
                    2 * math.pi
                )
                e = self._law.tube_error((tr["x"], tr["y"], theta))
            else:
                theta, e = tr["yaw"], math.nan
            self.rows.append(
                {
                    "t": t,
                    "agent": self.names[k],
                    "x": tr["x"],
                    "y": tr["y"],
                    "z": tr["z"],
                    "theta": theta,
                    "psi": psi,
                    "u": u,
                    "e": e,
                    "state": name,
                }
            )

    # ---- queries ------------------------------------------------------------------------------
    def states(self) -> list[str]:
        """Onboard state names now."""
        return [state_name(int(d.log_get("phasebal.state"))) for d in self.drones]

    def wait_for(self, predicate: Callable[[list[str]], bool], timeout_s: float) -> bool:
        """Advance until ``predicate(states)`` holds (checked every 20 ms) or the timeout."""
        end = self.t_ms + int(timeout_s * 1000)
        while self.t_ms < end:
            if predicate(self.states()):
                return True
            self.advance(20)
        return predicate(self.states())

    def positions(self) -> list[tuple[int, int, float]]:
        """Each drone's position source now: (verdict 0 OK / 1 HOLD / 2 LOST, why bits, std m).

        From the app's logs ``phasebal.pos`` (verdict | why << 2) and
        ``phasebal.posStd`` (NaN with MoCap); position_source.h names the bits.
        """
        out = []
        for d in self.drones:
            pos = int(d.log_get("phasebal.pos"))
            out.append((pos & 0x03, pos >> 2, float(d.log_get("phasebal.posStd"))))
        return out

    def wait_positioning(self, timeout_s: float) -> bool:
        """Advance until every configured drone's position is OK and healthy (the ground's
        preflight waits the same way); True at once with MoCap (its poses come later)."""
        if not self.positioning.onboard:
            return True
        return self.wait_for(lambda _: all(v == 0 and why == 0 for v, why, _s in self.positions()),
                             timeout_s)

    def last_error(self, k: int) -> int:
        """Onboard last error code of agent k (log phasebal.lastErr)."""
        return int(self.drones[k].log_get("phasebal.lastErr"))

    def close(self) -> None:
        """Stop every app task."""
        for d in self.drones:
            d.close()

    # ---- the mission ----------------------------------------------------------------------------
    def fly(self, run_s: float, progress: Callable[[int, int], None] | None = None) -> AppResult:
        """Upload, take off, go to start, run ``run_s`` seconds, land; return the telemetry."""
        if not self.ground_station:
            raise RuntimeError("fly() needs the simulated ground station (ground_station=True)")
        self.advance(100)
        for k in range(self.n):
            self.send(k, self.ground[k].hello())
        self.advance(50)
        self.upload()
        if not self.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0):
            raise RuntimeError(
                f"configuration not accepted: states {self.states()}, "
                f"events {self.events[-self.n :]}"
            )
        s = self.settings
        if not self.wait_positioning(5.0):
            raise RuntimeError(f"the drones' positioning is not ready: {self.positions()}")
        self.command(Command.TAKEOFF)
        self.wait_for(lambda st: all(x == "HOVER" for x in st), takeoff_timeout_s(s.limits))
        self.command(Command.GO_TO_START)
        farthest = max(math.dist(self.pads[k], self.starts[k][:2]) for k in range(self.n))
        self.wait_for(lambda st: all(x == "HOLD" for x in st), goto_timeout_s(s.limits, farthest))
        self.command(Command.START)
        t0 = self.t_ms / 1000.0
        total = int(run_s * 1000)
        chunk = 1000
        done = 0
        while done < total:
            step = min(chunk, total - done)
            self.advance(step)
            done += step
            if progress:
                progress(done, total)
        t1 = self.t_ms / 1000.0
        self.command(Command.LAND)
        self.wait_for(lambda st: all(x == "IDLE" for x in st), landing_timeout_s(s.limits))
        self.advance(200)
        return AppResult(
            self.names,
            self.rows,
            self.events,
            (t0, t1),
            {n: d.console() for n, d in zip(self.names, self.drones, strict=True)},
        )


def run_app_mission(
    mission: Any,
    out_dir: Path | str | None = None,
    progress: Callable[[int, int], None] | None = None,
    beacon_loss: float = 0.0,
    settings: AppSettings | None = None,
    mocap: MocapSettings | None = None,
    model: ResponseModel | None = None,
    seed: int | None = None,
    run_s: float | None = None,
) -> AppResult:
    """Fly a mission with the app in the loop (``phasebal sim --stack app``).

    ``mission`` needs ``law`` (:class:`~phasebal.core.LawConfig`) and
    ``agents`` (name, x, y, theta rad); ``mission.sim.duration_s`` and
    ``mission.sim.seed`` are used when present (``run_s`` / ``seed`` override).
    ``run_s`` is the time the law runs (after takeoff and go-to-start).
    ``settings`` default to the mission's limits (a :class:`~phasebal.mission.Mission`).
    Writes ``telemetry.csv`` into ``out_dir`` if given.
    """
    if settings is None:
        settings = AppSettings(flight_limits(mission))
    sim_settings = getattr(mission, "sim", None)
    if run_s is None:
        run_s = float(getattr(sim_settings, "duration_s", 40.0))
    if seed is None:
        seed = int(getattr(sim_settings, "seed", 0) or 0)
    agents = list(mission.agents)
    world = SimulatedWorld(
        mission.law,
        [(a.x, a.y, a.theta) for a in agents],
        names=[a.name for a in agents],
        settings=settings,
        mocap=mocap,
        p2p=P2PSettings(loss=beacon_loss),
        model=model,
        seed=seed,
    )
    try:
        result = world.fly(run_s, progress)
    finally:
        world.close()
    if out_dir is not None:
        result.write_csv(Path(out_dir) / "telemetry.csv")
    return result


__all__ = [
    "AppResult",
    "AppSettings",
    "COLUMNS",
    "MOCAP_EXTERNAL",
    "MOCAP_INTERNAL",
    "MocapPose",
    "MocapSettings",
    "P2PSettings",
    "ResponseModel",
    "SimulatedWorld",
    "gap_error",
    "run_app_mission",
    "State",
]
