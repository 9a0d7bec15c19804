"""What a mission configures on each drone: the one mapping from mission keys to the drones.

A mission's [flight], [safety], [positioning] and [law] keys become one
:class:`~phasebal.protocol.FlightLimits` record (:func:`flight_limits`) and,
per agent, the wire's :class:`~phasebal.protocol.MissionConfig`
(:func:`mission_configs`). ``phasebal fly`` uploads those configurations;
``phasebal sim --stack app`` and the virtual Crazyflies give the same record
to their simulated world, so a simulated and a flown run of one mission file
configure the app identically (the arena aside: the simulation derives one
when the mission gives none, a flight refuses). The defaults are the mission
schema's (:mod:`phasebal.mission`); nothing here has one of its own.
"""

from __future__ import annotations

import hashlib
from typing import TYPE_CHECKING

from .core import with_effective_u_max
from .mission import MissionError
from .protocol import FlightLimits, MissionConfig
from .protocol.wire import RUN_LIMIT_RANGE_S

if TYPE_CHECKING:
    from .mission import Mission

#: The drone's own limit on the time in RUN is the maneuver plus this margin
#: (s), or plus a tenth of the maneuver if that is longer: the ground ends the
#: maneuver and lands well before it, so only a ground that stopped commanding
#: (heartbeats off, or the process dead) reaches it.
RUN_LIMIT_MARGIN_S = 5.0

#: The Crazyflie app's control period is a whole number of 1 ms ticks in this range
#: (app_phasebal.c CONTROL_PERIOD_MIN_MS / _MAX_MS / _TOLERANCE_MS): law.rate_hz = 1000 / k.
APP_PERIOD_MS = (2, 20)
APP_PERIOD_TOLERANCE_MS = 0.0001


#: How long a ground station, real or simulated, waits beyond the app's own duration
#: of a phase before it calls the phase failed (s): take-off, go-to-start, landing.
TAKEOFF_SLACK_S = 6.0
GOTO_SLACK_S = 8.0
LANDING_SLACK_S = 5.0


class FlightConfigError(ValueError):
    """The mission lacks something a flight needs; the message names the key and the fix."""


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


def maneuver_s(mission: Mission) -> float:
    """How long the law runs (s): flight.maneuver_s, or sim.duration_s when it is not given."""
    given = mission.values["flight"]["maneuver_s"]
    return float(given if given is not None else mission.sim.duration_s)


def run_limit_s(maneuver: float) -> float:
    """The drone's onboard limit on the time in RUN (s) for a maneuver of ``maneuver`` s."""
    return maneuver + max(RUN_LIMIT_MARGIN_S, 0.1 * maneuver)


def flight_limits(mission: Mission) -> FlightLimits:
    """The flight and safety limits of ``mission``, as every drone gets them.

    Raises :class:`FlightConfigError` when the maneuver is longer than a drone's
    run limit can be (:func:`check_run_limit`).
    """
    f, s = mission.values["flight"], mission.values["safety"]
    p = mission.values["positioning"]
    maneuver = maneuver_s(mission)
    check_run_limit(maneuver)
    return FlightLimits(
        height=f["height_m"],
        heading_mode=mission.values["law"]["heading_mode"],
        arena_min=s["arena_min"],
        arena_max=s["arena_max"],
        mocap_timeout_s=s["mocap_timeout_s"],
        heartbeat_timeout_s=s["heartbeat_timeout_s"],
        tube_margin_m=s["tube_margin_m"],
        battery_min_v=s["battery_min_v"],
        takeoff_s=f["takeoff_s"],
        land_s=f["land_s"],
        goto_speed=f["goto_speed"],
        run_limit_s=run_limit_s(maneuver),
        positioning=p["system"],
        ground_link=s["ground_link"],
        # Keys of the onboard systems only: absent (None) for a system that has no use for them.
        std_max_m=p.get("std_max_m"),
        health_timeout_s=p.get("health_timeout_s"),
        min_base_stations=p.get("min_base_stations"),
    )


def check_run_limit(maneuver: float) -> None:
    """Refuse a maneuver longer than the drone's largest run limit (FlightConfigError)."""
    longest = RUN_LIMIT_RANGE_S[1]
    if not run_limit_s(maneuver) <= longest:
        most = longest / 1.1
        raise FlightConfigError(
            f"flight.maneuver_s = {maneuver:g} s: the drone's run limit (maneuver plus "
            f"10 %) would exceed {longest:g} s; fly at most {most:.0f} s per mission")


def mission_id_for(mission: Mission, salt: str = "") -> int:
    """A nonzero 16-bit mission id from the mission text (and ``salt``, e.g. the run start)."""
    digest = hashlib.sha256((mission.sha256 + salt).encode()).digest()
    return int.from_bytes(digest[:2], "little") or 1


def mission_configs(mission: Mission, mission_id: int) -> list[MissionConfig]:
    """The wire configuration of every agent, in swarm order.

    Raises :class:`~phasebal.mission.MissionError` when the app cannot run the
    mission's law.rate_hz, :class:`FlightConfigError` when the mission has no
    arena box.
    """
    check_app_rate(mission)
    limits = flight_limits(mission)
    if limits.arena_min is None or limits.arena_max is None:
        raise FlightConfigError(
            "safety.arena_min / safety.arena_max: a flight needs the arena box the drones must "
            "stay in (every drone lands by itself if it leaves it). Add to the mission e.g.\n"
            "  [safety]\n  arena_min = [-3.0, -3.0, -0.5]\n  arena_max = [3.0, 3.0, 2.0]"
        )
    law = with_effective_u_max(mission.law)
    return [
        MissionConfig(mission_id=mission_id, law=law, agent_index=k,
                      start=(agent.x, agent.y, agent.theta), limits=limits)
        for k, agent in enumerate(mission.agents)
    ]


def takeoff_timeout_s(limits: FlightLimits) -> float:
    """How long the ground waits for every drone to hover after TAKEOFF (s)."""
    return limits.takeoff_s + TAKEOFF_SLACK_S


def goto_timeout_s(limits: FlightLimits, farthest_m: float) -> float:
    """How long the ground waits for every drone to hold at its start (s), the farthest
    ``farthest_m`` (m) away."""
    return limits.goto_duration_s(farthest_m) + GOTO_SLACK_S


def landing_timeout_s(limits: FlightLimits) -> float:
    """How long the ground waits for every drone to be IDLE after LAND (s)."""
    return limits.landing_bound_s + LANDING_SLACK_S
