"""Shared missions and flights for the app-in-the-loop tests (the paper's two missions)."""

from __future__ import annotations

from phasebal.missions import paper_mission
from phasebal.swarm import AppSettings, P2PSettings, SwarmSim


def _paper(name: str) -> dict:
    """The law and the starts (x m, y m, heading rad) of a packaged paper mission."""
    mission = paper_mission(name)
    return dict(law=mission.law, starts=[(a.x, a.y, a.theta) for a in mission.agents])


CIRCLE = _paper("circle")
ELLIPSE = _paper("ellipse")
MISSIONS = {"circle": CIRCLE, "ellipse": ELLIPSE}


def make_sim(
    mission: str = "circle", heading_mode: str = "yaw", loss: float = 0.0, seed: int = 1, **settings
) -> SwarmSim:
    m = MISSIONS[mission]
    return SwarmSim(
        m["law"],
        m["starts"],
        settings=AppSettings(heading_mode=heading_mode, **settings),
        p2p=P2PSettings(loss=loss),
        seed=seed,
    )


def fly_to_run(sim: SwarmSim) -> None:
    """Hello, upload, takeoff, go to start, start: returns with every drone in RUN."""
    from phasebal.protocol import Command

    sim.advance(100)
    sim.upload()
    assert sim.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0), sim.states()
    sim.command(Command.TAKEOFF)
    assert sim.wait_for(lambda s: all(x == "HOVER" for x in s), 8.0), sim.states()
    sim.command(Command.GO_TO_START)
    assert sim.wait_for(lambda s: all(x == "HOLD" for x in s), 20.0), sim.states()
    sim.command(Command.START)
    sim.advance(100)
    assert sim.states() == ["RUN"] * sim.n
