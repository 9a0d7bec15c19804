"""A mission's swarm as virtual Crazyflies: the app in lock-step, cflib on the links.

:class:`VirtualSwarm` builds the :class:`~phasebal.swarm.SimulatedWorld` of a
mission (one app instance per agent, on the simulation's scattered take-off
pads, booted at different ticks) with the simulated ground station **off**:
whoever connects over cflib configures the app over the app channel,
commands it and sends the heartbeat, as on hardware. It exposes

- :attr:`VirtualSwarm.backends`, one :class:`~phasebal.sitl.app_backend.AppBackend`
  per agent, for :class:`~phasebal.sitl.server.SitlServer`;
- :meth:`VirtualSwarm.clock`, the server's clock: it advances every drone,
  the P2P medium and the MoCap together (P2P between the drones goes through
  the simulation's medium, never through the UDP links);
- the MoCap the simulation sees, after :class:`~phasebal.swarm.MocapSettings`
  noise, latency and dropouts, published as frames with the agents' names as
  body names: :meth:`VirtualSwarm.latest_frame` / :meth:`VirtualSwarm.mocap_source`
  (a :class:`~phasebal.mocap.SimulatedMocap`, in-process) and
  :meth:`VirtualSwarm.add_frame_listener` (e.g. a
  :class:`~phasebal.sitl.qtm_rt_server.QtmRtServer` for another process).

``mocap="external"`` (the default here) leaves the estimators to the poses
that arrive over CRTP (``send_extpose``), as on hardware; ``"internal"`` lets
the simulation inject them as well (no ground-station MoCap needed).

Usage::

    with VirtualSwarm(load_mission("examples/circle_paper.toml")) as swarm:
        server = swarm.serve(base_port=19850)      # udp://127.0.0.1:19850 + i
        mocap = swarm.mocap_source()               # frames named cf1, cf2, cf3
"""

from __future__ import annotations

import dataclasses
import threading
import time
from collections.abc import Callable
from typing import Any

from ..core import MAX_AGENTS
from ..drone_config import flight_limits
from ..mocap import BodyPose, Frame, SimulatedMocap
from ..swarm import (
    MOCAP_EXTERNAL,
    MOCAP_INTERNAL,
    AppSettings,
    MocapSettings,
    P2PSettings,
    ResponseModel,
    SimulatedWorld,
)
from ..swarm.positioning import PositioningSettings
from ..swarm.world import MocapPose
from .app_backend import AppBackend
from .backend import SitlError
from .server import DEFAULT_BASE_PORT, DEFAULT_HOST, SitlServer

#: Most virtual drones in one swarm (the law's agent limit).
MAX_DRONES = MAX_AGENTS
MOCAP_MODES = (MOCAP_EXTERNAL, MOCAP_INTERNAL)


class SwarmSizeError(SitlError, ValueError):
    """A drone count outside 1..MAX_DRONES."""


def swarm_layout(mission: Any, count: int | None = None
                 ) -> tuple[Any, list[tuple[float, float, float]], list[str]]:
    """(law, starts, names) for ``count`` drones of ``mission`` (None: one per agent).

    Extra drones beyond the mission's agents repeat its start poses (the
    ground station uploads the real ones) and get free ``cfK`` names.
    """
    agents = list(mission.agents)
    n = len(agents) if count is None else int(count)
    if not 1 <= n <= MAX_DRONES:
        raise SwarmSizeError(f"the drone count must be 1..{MAX_DRONES}, not {n}")
    names = [a.name for a in agents[:n]]
    k = 1
    while len(names) < n:
        if f"cf{k}" not in names:
            names.append(f"cf{k}")
        k += 1
    starts = [(a.x, a.y, a.theta) for a in agents]
    starts = [starts[i % len(starts)] for i in range(n)]
    law = mission.law if n == mission.law.n_agents else dataclasses.replace(mission.law,
                                                                             n_agents=n)
    return law, starts, names


class VirtualSwarm:
    """The app-in-the-loop swarm of a mission behind virtual Crazyflies (see the module doc).

    ``mission`` needs ``law`` and ``agents`` (a :class:`~phasebal.mission.Mission`);
    ``count`` overrides the number of drones. ``mocap`` is ``"external"`` or
    ``"internal"``; ``mocap_settings``, ``p2p``, ``model`` and ``settings``
    go to the :class:`~phasebal.swarm.SimulatedWorld`; ``seed`` defaults to the
    mission's ``sim.seed``. ``positioning`` defaults to the mission's
    ``positioning.system`` in the arena's default room: with Lighthouse or
    Loco the drones carry the deck and position themselves (no MoCap frames).
    """

    def __init__(self, mission: Any, count: int | None = None, *,
                 mocap: str = MOCAP_EXTERNAL, mocap_settings: MocapSettings | None = None,
                 p2p: P2PSettings | None = None, model: ResponseModel | None = None,
                 settings: AppSettings | None = None, seed: int | None = None,
                 positioning: PositioningSettings | None = None):
        if mocap not in MOCAP_MODES:
            raise ValueError(f"mocap must be one of {MOCAP_MODES}, not {mocap!r}")
        law, starts, names = swarm_layout(mission, count)
        if seed is None:
            seed = int(getattr(getattr(mission, "sim", None), "seed", 0) or 0)
        if settings is None:
            # The mission's limits; the room is the world's own, around the curve and the
            # pads (the ground station uploads the mission's arena to the drones).
            settings = AppSettings(dataclasses.replace(flight_limits(mission), arena_min=None,
                                                       arena_max=None))
        if positioning is None:
            positioning = PositioningSettings(settings.limits.positioning)
        self.mocap_mode = mocap
        self.world = SimulatedWorld(law, starts, names=names, settings=settings,
                                    mocap=mocap_settings, p2p=p2p, model=model, seed=seed,
                                    mocap_mode=mocap, ground_station=False, record=False,
                                    positioning=positioning)
        self.names = list(self.world.names)
        self.backends = [AppBackend(d, name) for d, name in zip(self.world.drones, self.names,
                                                                strict=True)]
        #: The server started by :meth:`serve`, if any.
        self.server: SitlServer | None = None
        self._lock = threading.Lock()
        self._frame: Frame | None = None
        self._frame_count = 0
        self._listeners: list[Callable[[Frame], None]] = []
        self._closed = False
        self.world.mocap_listeners.append(self._on_mocap)

    # --- time ---------------------------------------------------------------------------
    def clock(self, dt_s: float) -> None:
        """Advance drones, P2P medium and MoCap by ``dt_s`` (s, whole ms) in lock-step.

        The :class:`SitlServer` clock: call it only from the server's loop thread.
        """
        self.world.advance(max(1, int(round(dt_s * 1000.0))))

    @property
    def time_s(self) -> float:
        """Simulated time since the swarm was built (s)."""
        return self.world.t_ms / 1000.0

    # --- MoCap output ---------------------------------------------------------------------
    def _on_mocap(self, t_s: float, poses: list[MocapPose]) -> None:
        self._frame_count += 1
        frame = Frame(
            timestamp=t_s,
            poses={name: (None if p is None else BodyPose(*map(float, p)))
                   for name, p in zip(self.names, poses, strict=True)},
            received=time.monotonic(),
            frame_number=self._frame_count,
            source="sitl",
        )
        with self._lock:
            self._frame = frame
            listeners = list(self._listeners)
        for listener in listeners:
            listener(frame)

    def latest_frame(self) -> Frame | None:
        """The last MoCap frame published (any thread), or None before the first."""
        with self._lock:
            return self._frame

    def add_frame_listener(self, listener: Callable[[Frame], None]) -> None:
        """Call ``listener(frame)`` with each MoCap frame, in the server's loop thread."""
        with self._lock:
            self._listeners.append(listener)

    def mocap_source(self, rate_hz: float | None = None) -> SimulatedMocap:
        """An in-process MoCap source of the published frames, paced at ``rate_hz``.

        ``rate_hz`` defaults to the simulated MoCap rate. Open it (``with``) to read.
        """
        return SimulatedMocap(self.latest_frame, rate_hz=rate_hz or self.world.mocap.rate_hz,
                              name="sitl", expected=self.names)

    # --- serving ----------------------------------------------------------------------------
    def serve(self, base_port: int = DEFAULT_BASE_PORT, host: str = DEFAULT_HOST,
              **options: Any) -> SitlServer:
        """Start the virtual Crazyflies on ``host:(base_port + i)`` with this swarm's clock.

        ``options`` go to :class:`SitlServer` (``step_s``, ``client_timeout_s``).
        Raises :class:`~phasebal.sitl.server.PortInUseError`.
        """
        if self.server is not None and self.server.running:
            raise SitlError("this virtual swarm is already being served")
        self.server = SitlServer(self.backends, base_port, host, clock=self.clock,
                                 **options).start()
        return self.server

    @property
    def uris(self) -> list[str]:
        """cflib URIs of the drones (once served)."""
        if self.server is None:
            raise SitlError("the virtual swarm is not served yet: call serve()")
        return self.server.uris

    def close(self) -> None:
        """Stop the server (if :meth:`serve` started one) and every app task (idempotent)."""
        if self.server is not None:
            self.server.stop()
        if not self._closed:
            self.world.close()
        self._closed = True

    def __enter__(self) -> VirtualSwarm:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

