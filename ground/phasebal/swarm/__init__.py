"""App-in-the-loop swarm simulation: app_phasebal's own sources on the host.

:mod:`.backend` is one virtual Crazyflie (the backend of the virtual CRTP
server); :mod:`.driver` flies N of them with simulated MoCap, P2P medium and
ground station, and :func:`run_app_mission` is ``phasebal sim --stack app``.
"""

from .backend import BackendError, ResponseModel, Setpoint, VirtualCrazyflie
from .driver import (
    COLUMNS,
    MOCAP_EXTERNAL,
    MOCAP_INTERNAL,
    AppResult,
    AppSettings,
    MocapSettings,
    P2PSettings,
    SwarmSim,
    gap_error,
    run_app_mission,
)
from .positioning import (
    Anchor,
    BaseStation,
    DronePositioning,
    PositioningError,
    PositioningSettings,
    default_room,
)

__all__ = [
    "Anchor",
    "AppResult",
    "AppSettings",
    "BackendError",
    "BaseStation",
    "DronePositioning",
    "COLUMNS",
    "MOCAP_EXTERNAL",
    "MOCAP_INTERNAL",
    "MocapSettings",
    "P2PSettings",
    "PositioningError",
    "PositioningSettings",
    "ResponseModel",
    "Setpoint",
    "SwarmSim",
    "VirtualCrazyflie",
    "default_room",
    "gap_error",
    "run_app_mission",
]
