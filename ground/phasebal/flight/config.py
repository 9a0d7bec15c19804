"""One mapping from a mission's [flight], [safety] and [law] keys to what the drones get.

``phasebal fly`` sends :func:`mission_configs` over the app channel;
``phasebal sim --stack app`` builds its :class:`~phasebal.swarm.AppSettings`
with :func:`app_settings` from the same keys, so a simulated and a flown run
of one mission file configure the app identically (the arena aside: the
simulation derives one when the mission gives none, a flight refuses).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..core import with_effective_u_max
from ..mission import MissionError
from ..protocol import MissionConfig
from ..protocol.wire import RUN_LIMIT_RANGE_S

#: The drone's own limit on the time in RUN is the maneuver plus this margin
#: (s), or plus a tenth of the maneuver if that is longer: the ground ends the
#: maneuver and lands well before it, so only a ground that stopped commanding
#: (heartbeats off, or the process dead) reaches it.
RUN_LIMIT_MARGIN_S = 5.0

if TYPE_CHECKING:
    from ..mission import Mission
    from ..swarm import AppSettings


class FlightConfigError(ValueError):
    """The mission lacks something a flight needs; the message names the key and the fix."""


@dataclass(frozen=True)
class FlightPlan:
    """The [flight] and [safety] values of a mission, in SI units (m, s, Hz, V, rad)."""

    height: float
    takeoff_s: float
    goto_speed: float
    land_s: float
    maneuver_s: float
    balanced_hold_s: float | None
    balanced_gap_rad: float
    pose_rate_hz: float
    telemetry_hz: float
    radio: str
    heading_mode: str
    arena_min: tuple[float, float, float] | None
    arena_max: tuple[float, float, float] | None
    mocap_timeout_s: float
    heartbeat_timeout_s: float
    tube_margin: float
    battery_min_v: float
    positioning: str = "mocap"
    ground_link: str = "required"
    std_max_m: float = 0.1
    health_timeout_s: float = 0.5
    min_base_stations: int = 2

    @property
    def onboard_positioning(self) -> bool:
        """True for Lighthouse and Loco: the drones position themselves, no poses stream."""
        return self.positioning != "mocap"

    @property
    def run_limit_s(self) -> float:
        """The drone's onboard limit on the time in RUN (s): maneuver plus a margin."""
        return self.maneuver_s + max(RUN_LIMIT_MARGIN_S, 0.1 * self.maneuver_s)

    @property
    def heartbeat_period_s(self) -> float:
        """Ground heartbeat period (s): four per heartbeat timeout, at most 0.2 s apart."""
        return min(0.2, self.heartbeat_timeout_s / 4.0)


#: The Crazyflie app's control period is a whole number of 1 ms ticks in this range
#: (app_phasebal.c CONTROL_PERIOD_MIN_MS / _MAX_MS / _TOLERANCE_MS): law.rate_hz = 1000 / k.
APP_PERIOD_MS = (2, 20)
APP_PERIOD_TOLERANCE_MS = 0.0001


def app_period_ms(rate_hz: float) -> int | None:
    """The app's control period (whole ms ticks) for ``rate_hz``, None if it cannot run it."""
    if not (isinstance(rate_hz, (int, float)) and 0.0 < rate_hz < 1.0e6):
        return None
    exact = 1000.0 / rate_hz
    whole = round(exact)
    lo, hi = APP_PERIOD_MS
    if lo <= whole <= hi and abs(exact - whole) <= APP_PERIOD_TOLERANCE_MS:
        return whole
    return None


def check_app_rate(mission: Mission) -> None:
    """Refuse a mission whose law.rate_hz the Crazyflie app does not run (fly, sim --stack app).

    The bare law (``sim --stack law``) runs any rate the core accepts; the app
    steps the law on whole FreeRTOS ticks, so it runs 1000 / k Hz for whole k.
    """
    rate = mission.law.rate_hz
    if app_period_ms(rate) is not None:
        return
    lo, hi = APP_PERIOD_MS
    k = min(max(round(1000.0 / rate), lo), hi) if rate > 0 else hi
    near = sorted({1000.0 / min(max(j, lo), hi) for j in (k - 1, k, k + 1)})
    near_text = " or ".join(f"{r:.6g}" for r in near if abs(r - rate) > 1e-9)
    raise MissionError(
        "law.rate_hz",
        f"{rate:g} Hz is not a rate the Crazyflie app runs: it steps the law every whole "
        f"number of 1 ms ticks, {lo} to {hi}, so law.rate_hz must be 1000/k for a whole k "
        f"from {lo} to {hi} ({1000 / hi:g} to {1000 / lo:g} Hz, e.g. 50, 100, 125, 200, 250, "
        f"500); the nearest are {near_text} (sim --stack law runs any rate up to 1000 Hz)",
        source=str(mission.path) if mission.path else None,
    )


def flight_plan(mission: Mission) -> FlightPlan:
    """The flight values of ``mission`` (maneuver_s defaults to sim.duration_s).

    Raises :class:`~phasebal.mission.MissionError` when the app cannot run
    the mission's law.rate_hz (:func:`check_app_rate`).
    """
    check_app_rate(mission)
    f, s = mission.values["flight"], mission.values["safety"]
    p = mission.values["positioning"]
    maneuver = f["maneuver_s"] if f["maneuver_s"] is not None else mission.sim.duration_s
    return FlightPlan(
        height=f["height_m"],
        takeoff_s=f["takeoff_s"],
        goto_speed=f["goto_speed"],
        land_s=f["land_s"],
        maneuver_s=float(maneuver),
        balanced_hold_s=f["balanced_hold_s"],
        balanced_gap_rad=f["balanced_gap_rad"],
        pose_rate_hz=f["pose_rate_hz"],
        telemetry_hz=f["telemetry_hz"],
        radio=f["radio"],
        heading_mode=mission.values["law"]["heading_mode"],
        arena_min=s["arena_min"],
        arena_max=s["arena_max"],
        mocap_timeout_s=s["mocap_timeout_s"],
        heartbeat_timeout_s=s["heartbeat_timeout_s"],
        tube_margin=s["tube_margin_m"],
        battery_min_v=s["battery_min_v"],
        positioning=p["system"],
        ground_link=s["ground_link"],
        # Keys of the onboard systems only (absent with MoCap): their defaults then.
        std_max_m=p.get("std_max_m", 0.1),
        health_timeout_s=p.get("health_timeout_s", 0.5),
        min_base_stations=p.get("min_base_stations", 2),
    )


def mission_id_for(mission: Mission, salt: str = "") -> int:
    """A nonzero 16-bit mission id from the mission text (and ``salt``, e.g. the run start)."""
    digest = hashlib.sha256((mission.sha256 + salt).encode()).digest()
    return int.from_bytes(digest[:2], "little") or 1


def mission_configs(mission: Mission, mission_id: int) -> list[MissionConfig]:
    """The wire configuration of every agent, in swarm order.

    Raises :class:`FlightConfigError` when the mission has no arena box.
    """
    plan = flight_plan(mission)
    check_run_limit(plan)
    if plan.arena_min is None or plan.arena_max is None:
        raise FlightConfigError(
            "safety.arena_min / safety.arena_max: a flight needs the arena box the drones must "
            "stay in (every drone lands by itself if it leaves it). Add to the mission e.g.\n"
            "  [safety]\n  arena_min = [-3.0, -3.0, -0.5]\n  arena_max = [3.0, 3.0, 2.0]"
        )
    law = with_effective_u_max(mission.law)
    return [
        MissionConfig(
            mission_id=mission_id,
            law=law,
            agent_index=k,
            height=plan.height,
            start=(agent.x, agent.y, agent.theta),
            arena_min=plan.arena_min,
            arena_max=plan.arena_max,
            heading_mode=plan.heading_mode,
            mocap_timeout_s=plan.mocap_timeout_s,
            heartbeat_timeout_s=plan.heartbeat_timeout_s,
            tube_margin=plan.tube_margin,
            battery_min_v=plan.battery_min_v,
            takeoff_s=plan.takeoff_s,
            land_s=plan.land_s,
            goto_speed=plan.goto_speed,
            run_limit_s=plan.run_limit_s,
            positioning=plan.positioning,
            ground_link=plan.ground_link,
            std_max_m=plan.std_max_m,
            health_timeout_s=plan.health_timeout_s,
            min_base_stations=plan.min_base_stations,
        )
        for k, agent in enumerate(mission.agents)
    ]


def check_run_limit(plan: FlightPlan) -> None:
    """Refuse a maneuver longer than the drone's largest run limit (FlightConfigError)."""
    longest = RUN_LIMIT_RANGE_S[1]
    if not plan.run_limit_s <= longest:
        most = longest / 1.1
        raise FlightConfigError(
            f"flight.maneuver_s = {plan.maneuver_s:g} s: the drone's run limit (maneuver plus "
            f"10 %) would exceed {longest:g} s; fly at most {most:.0f} s per mission")


def app_settings(mission: Mission, mission_id: int = 1, **overrides: Any) -> AppSettings:
    """The swarm simulation's :class:`~phasebal.swarm.AppSettings` from the same keys.

    ``overrides`` replace fields (e.g. ``pads=``), for tests.
    """
    from ..swarm import AppSettings

    plan = flight_plan(mission)
    check_run_limit(plan)
    values: dict[str, Any] = dict(
        height=plan.height,
        heading_mode=plan.heading_mode,
        arena_min=plan.arena_min,
        arena_max=plan.arena_max,
        mocap_timeout_s=plan.mocap_timeout_s,
        heartbeat_timeout_s=plan.heartbeat_timeout_s,
        tube_margin=plan.tube_margin,
        battery_min_v=plan.battery_min_v,
        takeoff_s=plan.takeoff_s,
        land_s=plan.land_s,
        goto_speed=plan.goto_speed,
        run_limit_s=plan.run_limit_s,
        positioning=plan.positioning,
        ground_link=plan.ground_link,
        std_max_m=plan.std_max_m,
        health_timeout_s=plan.health_timeout_s,
        min_base_stations=plan.min_base_stations,
        mission_id=mission_id,
    )
    values.update(overrides)
    return AppSettings(**values)
