"""The ground station's plan of a flight: the drones' limits plus what only the ground does.

The limits every drone gets are one :class:`~phasebal.protocol.FlightLimits`
record, mapped from the mission by :mod:`phasebal.drone_config` (the same
record the app-in-the-loop simulation flies); :class:`FlightPlan` adds the
ground's own [flight] values: how long the law runs, when to land early, the
pose and telemetry rates and the radio.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..drone_config import check_app_rate, flight_limits, maneuver_s
from ..protocol import FlightLimits

if TYPE_CHECKING:
    from ..mission import Mission


@dataclass(frozen=True)
class FlightPlan:
    """A mission's flight as the ground station runs it, in SI units (m, s, Hz, rad).

    ``limits`` are what every drone enforces onboard; ``maneuver_s`` how long the
    law runs (s), ``balanced_hold_s`` / ``balanced_gap_rad`` the early landing once
    balanced, ``pose_rate_hz`` and ``telemetry_hz`` the streams, ``radio`` the
    airtime budget's radio.
    """

    limits: FlightLimits
    maneuver_s: float
    balanced_hold_s: float | None
    balanced_gap_rad: float
    pose_rate_hz: float
    telemetry_hz: float
    radio: str

    @property
    def heartbeat_period_s(self) -> float:
        """Ground heartbeat period (s): four per heartbeat timeout, at most 0.2 s apart."""
        return min(0.2, self.limits.heartbeat_timeout_s / 4.0)


def flight_plan(mission: Mission) -> FlightPlan:
    """The flight of ``mission`` (maneuver_s defaults to sim.duration_s).

    Raises :class:`~phasebal.mission.MissionError` when the app cannot run the
    mission's law.rate_hz (:func:`~phasebal.drone_config.check_app_rate`) and
    :class:`~phasebal.drone_config.FlightConfigError` for a maneuver longer than
    a drone's run limit can be.
    """
    check_app_rate(mission)
    f = mission.values["flight"]
    return FlightPlan(
        limits=flight_limits(mission),
        maneuver_s=maneuver_s(mission),
        balanced_hold_s=f["balanced_hold_s"],
        balanced_gap_rad=f["balanced_gap_rad"],
        pose_rate_hz=f["pose_rate_hz"],
        telemetry_hz=f["telemetry_hz"],
        radio=f["radio"],
    )
