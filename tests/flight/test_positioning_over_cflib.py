"""The positioning preflight over cflib: virtual Lighthouse and Loco drones, read as real ones.

The ground's log block (PositioningLog) reads the firmware's names from the
virtual drones through cflib's log TOC; a base station occluded in the room
is seen by the preflight as the drone and channel it concerns.
"""

from __future__ import annotations

import time

import pytest
from conftest import mission_text, virtual_swarm
from phasebal.flight.link import connect_swarm, default_factory
from phasebal.flight.positioning import PositioningLog, check_positioning
from phasebal.mission import parse_mission


def positioning_mission(system: str) -> str:
    return mission_text() + f'\n[positioning]\nsystem = "{system}"\n'


def wait_until(predicate, timeout_s: float = 5.0) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.1)
    return predicate()


@pytest.mark.parametrize("system", ["lighthouse", "loco"])
def test_that_the_preflight_reads_each_virtual_drone_over_cflib(system, cache_dir):
    text = positioning_mission(system)
    mission = parse_mission(text)
    with virtual_swarm(text) as (swarm, _):
        links = connect_swarm([(n, u, n) for n, u in zip(swarm.names, swarm.uris, strict=True)],
                              default_factory(cache_dir))
        log = PositioningLog(links.links, system, period_ms=100)
        try:
            assert log.missing() == {n: [] for n in swarm.names}
            log.start()
            assert wait_until(lambda: check_positioning(mission, log.readings()) == [])
            values = log.readings()[0].values
            deck = "deck.bcLighthouse4" if system == "lighthouse" else "deck.bcLoco"
            assert values[deck] == 1
            if system == "lighthouse":
                assert values["lighthouse.bsActive"] == 0b11
                swarm.server.call(lambda: swarm.world.positioning_models[2].block(0))
            else:
                assert 450 <= values["tdoaEngine.stEst"] <= 550
                swarm.server.call(lambda: swarm.world.positioning_models[2].block_all())
            # cf3 is refused for the cause: the lost base station or anchors. Its estimator's
            # growing variance may be named beside it (a true second problem, often seen first,
            # since the measurement rate is judged over a window); no other drone is refused for
            # a positioning system it still has (a loaded machine may delay their estimates).
            def cf3_problems():
                return [p for p in check_positioning(mission, log.readings()) if p.drone == "cf3"]

            def names_the_cause(problems):
                if system == "lighthouse":
                    return any("channel(s) 1" in q.fix for q in problems)
                return any("TDoA measurements/s" in q.reason for q in problems)

            assert wait_until(lambda: names_the_cause(cf3_problems()), 10.0)
            problems = check_positioning(mission, log.readings())
            others = [p for p in problems if p.drone != "cf3"]
            if system == "lighthouse":
                assert not any("base station" in p.reason for p in others), problems
            else:
                assert not any("TDoA" in p.reason for p in others), problems
        finally:
            log.stop()
            links.close()
