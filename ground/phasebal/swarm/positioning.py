"""The virtual drones' own positioning: Lighthouse and Loco rooms and their degradation.

Each :class:`~phasebal.swarm.app_instance.AppInstance` carries the host
model of host/src/host_positioning.c (rates and noise of crazyflie-firmware
2026.08 and the LPS node firmware, docs/POSITIONING.md): a deck, the base
stations or anchors it sees, the measurements they feed its estimator, and the
estimator's position covariance, logged under the firmware's names
(``kalman.varX``, ``lighthouse.bsActive``, ``ranging.state``, ...).
:class:`DronePositioning` sets one drone's room up and degrades it (occlude a
base station, lose anchors, thin the measurements); :func:`default_room`
places base stations and anchors around an arena as a lab would.

Units: m, world frame; probabilities 0..1.
"""

from __future__ import annotations

import ctypes
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .app_instance import AppInstance

#: host_positioning.h PB_HOST_POS_* and the model's capacity (Kconfig defaults).
DECKS = {"mocap": 0, "lighthouse": 1, "loco": 2}
MAX_BASE_STATIONS = 4
MAX_ANCHORS = 8
#: loco.mode values (locodeck.h lpsMode_t) by name.
LOCO_MODES = {"twr": 1, "tdoa2": 2, "tdoa3": 3}
#: pbHostPosStats fields, in order.
STAT_FIELDS = ("measurements", "throttled", "err_x", "err_y", "err_z")


class PositioningError(ValueError):
    """A room the model cannot hold (too many base stations, a bad mode); the message says why."""


@dataclass(frozen=True)
class BaseStation:
    """A Lighthouse V2 base station (m); what the drone has stored about it."""

    x: float
    y: float
    z: float
    geometry: bool = True     #: its pose is in the drone's Lighthouse memory
    calibration: bool = True  #: its calibration too (else decoded from the light in ~6 s)


@dataclass(frozen=True)
class Anchor:
    """A Loco Positioning anchor (m); ``present`` = powered and part of the system."""

    x: float
    y: float
    z: float
    present: bool = True


@dataclass(frozen=True)
class PositioningSettings:
    """The room of a simulated flight: which system, and its base stations or anchors.

    ``system`` is the mission's ``positioning.system``. For "mocap" nothing
    else matters (the drones get external poses). ``loco_mode`` is what the
    anchors run ("twr" positions one drone only; "tdoa2", "tdoa3").
    """

    system: str = "mocap"
    base_stations: tuple[BaseStation, ...] = ()
    anchors: tuple[Anchor, ...] = ()
    loco_mode: str = "tdoa2"

    def __post_init__(self) -> None:
        if self.system not in DECKS:
            raise PositioningError(f"positioning system {self.system!r}: use one of "
                                   f"{', '.join(DECKS)}")
        if len(self.base_stations) > MAX_BASE_STATIONS:
            raise PositioningError(f"{len(self.base_stations)} base stations: a Lighthouse deck "
                                   f"tracks at most {MAX_BASE_STATIONS} (Kconfig default)")
        if len(self.anchors) > MAX_ANCHORS:
            raise PositioningError(f"{len(self.anchors)} anchors: the Loco deck takes at most "
                                   f"{MAX_ANCHORS}")
        if self.loco_mode not in LOCO_MODES:
            raise PositioningError(f"loco mode {self.loco_mode!r}: use one of "
                                   f"{', '.join(LOCO_MODES)}")

    @property
    def onboard(self) -> bool:
        """True when the drones position themselves (no MoCap poses)."""
        return self.system != "mocap"


def default_room(system: str, arena_min: Sequence[float], arena_max: Sequence[float],
                 loco_mode: str = "tdoa2") -> PositioningSettings:
    """Base stations or anchors around the arena box, as a lab sets them up.

    Lighthouse: two base stations 0.5 m outside two opposite top corners, at
    2.5 m or the arena's top (whichever is higher), all geometry and
    calibration stored. Loco: eight anchors at the corners of the box, on the
    floor (z = 0.1 m) and at the top (2 m or the arena's top), ids alternating
    floor and top around the room.
    """
    lo, hi = list(map(float, arena_min)), list(map(float, arena_max))
    if system == "lighthouse":
        top = max(2.5, hi[2])
        return PositioningSettings("lighthouse", base_stations=(
            BaseStation(lo[0] - 0.5, lo[1] - 0.5, top), BaseStation(hi[0] + 0.5, hi[1] + 0.5, top)))
    if system == "loco":
        floor, top = max(lo[2], 0.1), max(hi[2], 2.0)
        # Ids alternate floor and ceiling around the room, so that each TDoA 2 pair
        # (consecutive ids) also measures height.
        corners = tuple(Anchor(x, y, floor if k % 2 == 0 else top) for k, (x, y) in enumerate((
            (lo[0], lo[1]), (lo[0], lo[1]), (hi[0], lo[1]), (hi[0], lo[1]),
            (hi[0], hi[1]), (hi[0], hi[1]), (lo[0], hi[1]), (lo[0], hi[1]))))
        return PositioningSettings("loco", anchors=corners, loco_mode=loco_mode)
    return PositioningSettings(system)


def _bind(lib: ctypes.CDLL) -> None:
    c = ctypes
    sig = {
        "pbHostPosSetSystem": (c.c_int32, [c.c_int32, c.c_uint32]),
        "pbHostPosSetBaseStation": (c.c_int32, [c.c_int32, c.c_double, c.c_double, c.c_double,
                                                c.c_int32, c.c_int32]),
        "pbHostPosSetAnchor": (c.c_int32, [c.c_int32, c.c_double, c.c_double, c.c_double,
                                           c.c_int32]),
        "pbHostPosSetLocoMode": (c.c_int32, [c.c_int32]),
        "pbHostPosBlock": (c.c_int32, [c.c_int32, c.c_int32]),
        "pbHostPosSetReception": (c.c_int32, [c.c_double]),
        "pbHostPosStats": (None, [c.POINTER(c.c_double)]),
    }
    for name, (res, args) in sig.items():
        fn = getattr(lib, name)
        fn.restype = res
        fn.argtypes = args


@dataclass
class DronePositioning:
    """One virtual drone's positioning model (host_positioning.c), set up from ``settings``.

    ``drone`` is a :class:`~phasebal.swarm.app_instance.AppInstance` (its
    private library copy holds the model); ``seed`` makes its noise
    reproducible. Call before the drone starts flying.
    """

    drone: AppInstance
    settings: PositioningSettings
    seed: int = 0
    blocked: set[int] = field(default_factory=set)

    def __post_init__(self) -> None:
        lib = self.drone._lib
        _bind(lib)
        self._lib = lib
        s = self.settings
        if lib.pbHostPosSetSystem(DECKS[s.system], self.seed & 0xFFFFFFFF) != 0:
            raise PositioningError(f"the host model refused system {s.system!r}")
        for i, b in enumerate(s.base_stations):
            if lib.pbHostPosSetBaseStation(i, b.x, b.y, b.z, int(b.geometry),
                                           int(b.calibration)) != 0:
                raise PositioningError(f"base station {i} refused: {b}")
        for i, a in enumerate(s.anchors):
            if lib.pbHostPosSetAnchor(i, a.x, a.y, a.z, int(a.present)) != 0:
                raise PositioningError(f"anchor {i} refused: {a}")
        lib.pbHostPosSetLocoMode(LOCO_MODES[s.loco_mode])

    def block(self, index: int, blocked: bool = True) -> None:
        """Occlude base station / anchor ``index`` (or show it again)."""
        if self._lib.pbHostPosBlock(index, int(blocked)) != 0:
            raise PositioningError(f"no base station or anchor {index} to block "
                                   f"(system {self.settings.system})")
        (self.blocked.add if blocked else self.blocked.discard)(index)

    def block_all(self, blocked: bool = True) -> None:
        """Occlude every base station or anchor (a total dropout), or show them all again."""
        n = len(self.settings.base_stations or self.settings.anchors)
        for i in range(n):
            self.block(i, blocked)

    def set_reception(self, probability: float) -> None:
        """Probability (0..1) that each measurement due is received (a slow degradation)."""
        if self._lib.pbHostPosSetReception(float(probability)) != 0:
            raise PositioningError(f"reception {probability!r} is not a probability 0..1")

    def stats(self) -> dict[str, float]:
        """Measurements used, Lighthouse samples throttled, estimate error (m)."""
        out = (ctypes.c_double * len(STAT_FIELDS))()
        self._lib.pbHostPosStats(out)
        return dict(zip(STAT_FIELDS, list(out), strict=True))
