"""Virtual Crazyflies that unmodified cflib connects to: CRTP over UDP (SITL).

Layers, from the wire in:

- :mod:`.crtp` - framing, ports, TOC codes (the firmware's numbers);
- :mod:`.server` - one asyncio loop, one UDP socket per drone, the clock;
- :mod:`.crtp_services` - the firmware's CRTP services for one drone;
- :mod:`.log_blocks` - the log-block table (``log.c``);
- :mod:`.backend` - the interface to the drone behind the link;
- :mod:`.kinematic` - a point-mass test backend (not the app);
- :mod:`.app_backend` - the app (one :class:`phasebal.swarm.AppInstance`) as a backend;
- :mod:`.virtual_swarm` - a mission's swarm simulation behind the links, in lock-step;
- :mod:`.qtm_rt_server` - the simulation's MoCap as a QTM real-time stream;
- :mod:`.cli` - ``phasebal sitl serve``.

``AppBackend``, ``VirtualSwarm`` and ``QtmRtServer`` are importable from here
too; they load on first use (they need the app library and numpy).
See docs/SITL.md for what a virtual drone answers and how it differs from a
real Crazyflie.
"""

from typing import Any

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
from .crtp_services import CrtpServices
from .server import (
    DEFAULT_BASE_PORT,
    PortInUseError,
    ServerNotRunningError,
    SitlServer,
    serve,
    serve_forever,
)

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
    "CrtpServices",
    "serve",
    "serve_forever",
]

_LAZY = {
    "AppBackend": "app_backend",
    "VirtualSwarm": "virtual_swarm",
    "QtmRtServer": "qtm_rt_server",
}


def __getattr__(name: str) -> Any:
    """Load the app-backed parts on first use (``from phasebal.sitl import VirtualSwarm``)."""
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
