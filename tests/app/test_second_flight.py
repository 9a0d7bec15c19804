"""State is per flight: after any failsafe, an abort or a normal landing, the same drones fly a
second mission normally (app in the lock-step swarm simulation), and the app never made a
call the firmware's high-level planner refuses."""

from __future__ import annotations

import dataclasses

import pytest
from app_flights import fly_to_run, make_sim
from phasebal.protocol import Command

RUN_S = 4.5  # seconds of RUN in each flight: long enough for every failsafe to have fired


def land_everyone(sim) -> None:
    """LAND to whoever still flies; wait until every drone is on the ground and IDLE."""
    sim.command(Command.LAND)
    assert sim.wait_for(lambda s: all(x == "IDLE" for x in s), 10.0), sim.states()
    for d in sim.drones:
        tr = d.truth()
        assert tr["z"] < 0.05 and not tr["crashed"] and not tr["locked"]


def mocap(sim):
    sim.mocap_enabled[0] = False
    yield 80
    sim.mocap_enabled[0] = True


def heartbeat(sim):
    sim.heartbeat_enabled = False
    yield 81
    sim.heartbeat_enabled = True


def tube(sim):
    tr = sim.drones[1].truth()
    sim.drones[1].place(tr["x"] * 2.3, tr["y"] * 2.3, tr["z"], tr["yaw"])
    yield 82


def arena(sim):
    tr = sim.drones[2].truth()
    # Far enough out that MoCap poses still in flight (10 ms latency) keep the estimate out.
    sim.drones[2].place(sim.arena_max[0] + 3.0, tr["y"], tr["z"], tr["yaw"])
    yield 83
    tr = sim.drones[2].truth()
    sim.drones[2].place(0.0, -2.0, tr["z"], tr["yaw"])  # carried back into the arena


def battery(sim):
    sim.drones[0].set_battery(3.1)
    yield 84
    sim.drones[0].set_battery(4.0)  # a fresh battery


def abort(sim):
    sim.command(Command.ABORT, 1)
    yield 85


def law_step(sim):
    tr = sim.drones[0].truth()
    sim.drones[0].place(2e4, tr["y"], tr["z"], tr["yaw"])
    yield 89
    sim.drones[0].place(0.5, -2.0, 0.0, tr["yaw"])


def run_limit(sim):
    yield 91  # the first mission's run limit is RUN_S - 1 s


def normal(sim):
    sim.command(Command.LAND)
    yield 0


CASES = [mocap, heartbeat, tube, arena, battery, abort, law_step, run_limit, normal]


@pytest.mark.parametrize("first_ends_by", CASES, ids=[c.__name__ for c in CASES])
def test_that_a_second_mission_flies_normally_after(first_ends_by):
    first_limit = RUN_S - 1.0 if first_ends_by is run_limit else 600.0
    sim = make_sim("circle", "yaw", run_limit_s=first_limit)
    try:
        fly_to_run(sim)
        sim.advance(500)
        fault = first_ends_by(sim)
        code = next(fault)
        sim.advance(int(RUN_S * 1000))
        if code:
            hit = [k for k in range(sim.n) if sim.last_error(k) == code]
            assert hit, (first_ends_by.__name__, [sim.last_error(k) for k in range(sim.n)])
        land_everyone(sim)
        for _ in fault:  # undo the fault (a new battery, the drone carried back, ...)
            pass

        # Mission 2, a new mission id, on the same drones: every state of the first is gone.
        sim.settings = dataclasses.replace(sim.settings, mission_id=2, run_limit_s=600.0)
        fly_to_run(sim)
        assert [sim.last_error(k) for k in range(sim.n)] == [0] * sim.n
        e = [sim.drones[k].log_get("phasebal.e") for k in range(sim.n)]
        sim.advance(int(RUN_S * 1000))
        assert sim.states() == ["RUN"] * sim.n, (sim.states(), e)
        assert [sim.last_error(k) for k in range(sim.n)] == [0] * sim.n
        assert max(sim.drones[k].log_get("phasebal.e") for k in range(sim.n)) < 1.0
        land_everyone(sim)
        assert [sim.last_error(k) for k in range(sim.n)] == [0] * sim.n
        assert [d.hl_refusals() for d in sim.drones] == [0] * sim.n
        assert [d.bad_setpoints() for d in sim.drones] == [0] * sim.n
    finally:
        sim.close()
