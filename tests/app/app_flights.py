"""Shared missions and flights for the app-in-the-loop tests (the paper's two missions)."""

from __future__ import annotations

import dataclasses

from phasebal.drone_config import flight_limits
from phasebal.mission import parse_mission
from phasebal.missions import paper_mission
from phasebal.protocol import FlightLimits
from phasebal.swarm import AppSettings, P2PSettings, SimulatedWorld


def _paper(name: str) -> dict:
    """The law and the starts (x m, y m, heading rad) of a packaged paper mission."""
    mission = paper_mission(name)
    return dict(law=mission.law, starts=[(a.x, a.y, a.theta) for a in mission.agents])


CIRCLE = _paper("circle")
ELLIPSE = _paper("ellipse")
MISSIONS = {"circle": CIRCLE, "ellipse": ELLIPSE}


def limits(mission: str = "circle", positioning: str = "mocap", **overrides) -> FlightLimits:
    """A paper mission's flight limits (the schema's defaults) flying with ``positioning``.

    ``overrides`` replace fields of the record, e.g. ``heading_mode="virtual"``.
    """
    text = paper_mission(mission).text
    if positioning != "mocap":
        text += f'\n[positioning]\nsystem = "{positioning}"\n'
    return dataclasses.replace(flight_limits(parse_mission(text)), **overrides)


def make_world(
    mission: str = "circle", heading_mode: str = "yaw", loss: float = 0.0, seed: int = 1,
    pads=None, positioning: str = "mocap", **overrides
) -> SimulatedWorld:
    """A paper mission's world; ``overrides`` replace fields of its :class:`FlightLimits`."""
    m = MISSIONS[mission]
    return SimulatedWorld(
        m["law"],
        m["starts"],
        settings=AppSettings(limits(mission, positioning, heading_mode=heading_mode,
                                    **overrides), pads=pads),
        p2p=P2PSettings(loss=loss),
        seed=seed,
    )


def fly_to_run(world: SimulatedWorld) -> None:
    """Hello, upload, takeoff, go to start, start: returns with every drone in RUN."""
    from phasebal.protocol import Command

    world.advance(100)
    world.upload()
    assert world.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0), world.states()
    world.command(Command.TAKEOFF)
    assert world.wait_for(lambda s: all(x == "HOVER" for x in s), 8.0), world.states()
    world.command(Command.GO_TO_START)
    assert world.wait_for(lambda s: all(x == "HOLD" for x in s), 20.0), world.states()
    world.command(Command.START)
    world.advance(100)
    assert world.states() == ["RUN"] * world.n
