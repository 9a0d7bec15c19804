"""App-in-the-loop swarm simulation: app_phasebal's own sources on the host.

:mod:`.app_instance` is one drone: a private copy of the app and the host
platform with a response model (:class:`AppInstance`); :mod:`.world` is the
world around N of them, stepped in lock-step with simulated MoCap, P2P medium
and ground station (:class:`SimulatedWorld`), and :func:`run_app_mission` is
``phasebal sim --stack app``. The virtual Crazyflies of :mod:`phasebal.sitl`
put the same world behind CRTP links.
"""

from .app_instance import AppInstance, AppInstanceError, ResponseModel, Setpoint
from .positioning import (
    Anchor,
    BaseStation,
    DronePositioning,
    PositioningError,
    PositioningSettings,
    default_room,
)
from .world import (
    COLUMNS,
    MOCAP_EXTERNAL,
    MOCAP_INTERNAL,
    AppResult,
    AppSettings,
    MocapSettings,
    P2PSettings,
    SimulatedWorld,
    gap_error,
    run_app_mission,
)

__all__ = [
    "Anchor",
    "AppResult",
    "AppSettings",
    "AppInstanceError",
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
    "SimulatedWorld",
    "AppInstance",
    "default_room",
    "gap_error",
    "run_app_mission",
]
