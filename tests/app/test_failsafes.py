"""Every onboard failsafe fires and the drone lands (app in the swarm simulation)."""

from __future__ import annotations

import pytest
from app_flights import fly_to_run, make_sim
from phasebal.protocol import Command

ERR_MOCAP, ERR_HEARTBEAT, ERR_TUBE, ERR_ARENA, ERR_BATTERY, ERR_ABORT, ERR_PEER_SILENT = (
    80,
    81,
    82,
    83,
    84,
    85,
    86,
)


@pytest.fixture
def flying():
    sim = make_sim("circle", "yaw")
    fly_to_run(sim)
    sim.advance(3000)
    yield sim
    sim.close()


def assert_landed(sim, k: int, error: int) -> None:
    assert sim.wait_for(lambda s: s[k] == "IDLE", 10.0), sim.states()
    truth = sim.drones[k].truth()
    assert truth["z"] < 0.05 and not truth["crashed"] and not truth["locked"]
    assert sim.last_error(k) == error
    assert any(r["agent"] == sim.names[k] and r["state"] == "ABORT" for r in sim.rows)


def test_that_stale_mocap_first_holds_then_lands(flying):
    flying.mocap_enabled[0] = False
    flying.advance(450)  # beyond the 0.3 s MoCap timeout: hover hold, still RUN
    assert flying.states()[0] == "RUN"
    assert abs(flying.drones[0].truth()["vx"]) < 0.6 and abs(flying.drones[0].truth()["vy"]) < 0.6
    assert_landed(flying, 0, ERR_MOCAP)
    assert flying.states()[1:] == ["RUN", "RUN"]


def test_that_a_lost_ground_heartbeat_lands_every_drone(flying):
    flying.heartbeat_enabled = False
    for k in range(flying.n):
        assert_landed(flying, k, ERR_HEARTBEAT)


def test_that_leaving_the_tube_lands(flying):
    tr = flying.drones[1].truth()
    flying.drones[1].place(tr["x"] * 2.3, tr["y"] * 2.3, tr["z"], tr["yaw"])  # 1.3 m out
    assert_landed(flying, 1, ERR_TUBE)


def test_that_leaving_the_arena_lands():
    # The box ends inside the tube (x 1.6 < radius 1 + delta 1), and the drone is moved out
    # where the curve heads +y at (1, 0): every estimate between the old and the new position
    # keeps |e| <= 0.7 m, below the tube limit, so the arena is the failsafe that fires
    # whatever the phase of the control step against the move.
    sim = make_sim("circle", "yaw", arena_min=(-2.2, -2.5, -0.5), arena_max=(1.6, 2.2, 2.0))
    try:
        fly_to_run(sim)

        def at_curve_east(states):
            tr = sim.drones[2].truth()
            return states[2] != "RUN" or (tr["x"] > 0.9 and abs(tr["y"]) < 0.1)

        assert sim.wait_for(at_curve_east, 30.0) and sim.states()[2] == "RUN"
        tr = sim.drones[2].truth()
        sim.drones[2].place(1.7, tr["y"], tr["z"], tr["yaw"])  # out of the box
        assert_landed(sim, 2, ERR_ARENA)
    finally:
        sim.close()


def test_that_a_low_battery_lands(flying):
    flying.drones[0].set_battery(3.1)
    assert_landed(flying, 0, ERR_BATTERY)


def test_that_abort_always_lands_from_run_and_from_the_abort_param(flying):
    flying.command(Command.ABORT, 0)
    assert_landed(flying, 0, ERR_ABORT)
    flying.drones[1].param_set("phasebal.abort", 1)
    assert_landed(flying, 1, ERR_ABORT)


def test_that_abort_during_takeoff_lands():
    sim = make_sim("circle", "virtual")
    try:
        sim.advance(100)
        sim.upload()
        sim.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0)
        sim.command(Command.TAKEOFF)
        sim.advance(800)
        assert sim.states()[0] == "TAKEOFF"
        sim.command(Command.ABORT, 0)
        assert_landed(sim, 0, ERR_ABORT)
    finally:
        sim.close()


def test_that_a_silent_peer_degrades_the_coupling_without_landing(flying):
    flying.beacons_enabled[2] = False
    flying.advance(3000)
    assert flying.states() == ["RUN", "RUN", "RUN"]
    assert [int(d.log_get("phasebal.npeers")) for d in flying.drones[:2]] == [1, 1]
    assert flying.last_error(0) == ERR_PEER_SILENT
    recent = [r for r in flying.rows if r["t"] > flying.t_ms / 1000.0 - 2.0]
    assert max(r["e"] for r in recent) < 1.0


def test_that_the_commander_watchdog_never_fires_while_streaming():
    sim = make_sim("ellipse", "yaw")
    try:
        fly_to_run(sim)
        inactivity = sim.drones[0]._lib.commanderGetInactivityTime
        worst = 0
        for _ in range(5000):
            sim.advance(1)
            worst = max(worst, int(inactivity()))
        assert worst <= 20, f"setpoints {worst} ms apart"
        sim.command(Command.LAND)
        assert sim.wait_for(lambda s: all(x == "IDLE" for x in s), 8.0)
        assert not any(d.truth()["locked"] or d.truth()["crashed"] for d in sim.drones)
    finally:
        sim.close()
