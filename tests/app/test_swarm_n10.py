"""An N = 10 swarm balances (splay harmonics) with the app in the loop."""

from __future__ import annotations

import math

import numpy as np
from app_flights import limits
from phasebal.core import CurveSpec, LawConfig
from phasebal.swarm import AppSettings, P2PSettings, SimulatedWorld, gap_error


def test_that_ten_drones_end_equally_spaced():
    n = 10
    law = LawConfig(
        CurveSpec("circle", 2.0, 2.0),
        kc=2.0,
        k=2.0,
        delta=1.0,
        speed=1.0,
        rate_hz=50,
        n_agents=n,
        harmonics="splay",
    )
    rng = np.random.default_rng(3)
    angles = np.sort(rng.uniform(0, 2 * math.pi, n))
    starts = [(2.2 * math.cos(a), 2.2 * math.sin(a), a + math.pi / 2) for a in angles]
    world = SimulatedWorld(
        law, starts, settings=AppSettings(limits(heading_mode="virtual")),
        p2p=P2PSettings(loss=0.1), seed=3
    )
    try:
        result = world.fly(60.0)
    finally:
        world.close()
    run = [r for r in result.rows if r["state"] == "RUN"]
    last = max(r["t"] for r in run)
    final = [r["psi"] for r in run if r["t"] == last]
    assert len(final) == n
    assert gap_error(final) < 0.1
    assert max(r["e"] for r in run) < 1.0
    assert not [e for e in result.events if "collision" in e[2] and e[0] > result.run_window[0]]
