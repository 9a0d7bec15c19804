"""Virtual Crazyflies that unmodified cflib connects to: CRTP over UDP (SITL).

Layers, from the wire in:

- :mod:`.crtp` - framing, ports, TOC codes (the firmware's numbers);
- :mod:`.server` - one asyncio loop, one UDP socket per drone, the clock;
- :mod:`.virtual_crazyflie` - the firmware's CRTP services for one drone;
- :mod:`.log_blocks` - the log-block table (``log.c``);
- :mod:`.backend` - the interface to the drone behind the link;
- :mod:`.kinematic` - a point-mass test backend (not the app).

See docs/SITL.md for what a virtual drone answers and how it differs from a
real Crazyflie.
"""

from .backend import (
    BadValueError,
    DroneBackend,
    LogSpec,
    ParamSpec,
    ReadOnlyParamError,
    SitlError,
    UnknownVariableError,
    VarType,
)
from .server import (
    DEFAULT_BASE_PORT,
    PortInUseError,
    ServerNotRunningError,
    SitlServer,
    serve,
    serve_forever,
)
from .virtual_crazyflie import VirtualCrazyflie

__all__ = [
    "DEFAULT_BASE_PORT",
    "BadValueError",
    "DroneBackend",
    "LogSpec",
    "ParamSpec",
    "PortInUseError",
    "ReadOnlyParamError",
    "ServerNotRunningError",
    "SitlError",
    "SitlServer",
    "UnknownVariableError",
    "VarType",
    "VirtualCrazyflie",
    "serve",
    "serve_forever",
]
