"""Shared missions and flights for the app-in-the-loop tests (the paper's two missions)."""

from __future__ import annotations

import math

from phasebal.core import CurveSpec, LawConfig
from phasebal.swarm import AppSettings, P2PSettings, SwarmSim

CIRCLE = dict(
    law=LawConfig(
        CurveSpec("circle", 1.0, 1.0),
        kc=1.0,
        k=0.5,
        delta=1.0,
        speed=1.0,
        rate_hz=50,
        n_agents=3,
        harmonics=1,
    ),
    starts=[
        (1.5, 0.0, math.radians(90)),
        (0.0, 1.2, math.radians(180)),
        (-1.0, -1.0, math.radians(-45)),
    ],
)
ELLIPSE = dict(
    law=LawConfig(
        CurveSpec("ellipse", 1.25, 1.0),
        kc=1.0,
        k=0.5,
        delta=1.0,
        speed=1.0,
        rate_hz=50,
        n_agents=3,
        harmonics=1,
    ),
    starts=[
        (0.0, 1.2, math.radians(180)),
        (0.0, -1.5, math.radians(0)),
        (1.75, 0.0, math.radians(90)),
    ],
)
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
