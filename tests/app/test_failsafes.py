"""Every onboard failsafe fires and the drone lands (app in the swarm simulation)."""

from __future__ import annotations

import math

import pytest
from app_flights import fly_to_run, make_world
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
    world = make_world("circle", "yaw")
    fly_to_run(world)
    world.advance(3000)
    yield world
    world.close()


def assert_landed(world, k: int, error: int) -> None:
    assert world.wait_for(lambda s: s[k] == "IDLE", 10.0), world.states()
    truth = world.drones[k].truth()
    assert truth["z"] < 0.05 and not truth["crashed"] and not truth["locked"]
    assert world.last_error(k) == error
    assert any(r["agent"] == world.names[k] and r["state"] == "ABORT" for r in world.rows)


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
    world = make_world("circle", "yaw", arena_min=(-2.2, -2.5, -0.5), arena_max=(1.6, 2.2, 2.0))
    try:
        fly_to_run(world)

        def at_curve_east(states):
            tr = world.drones[2].truth()
            return states[2] != "RUN" or (tr["x"] > 0.9 and abs(tr["y"]) < 0.1)

        assert world.wait_for(at_curve_east, 30.0) and world.states()[2] == "RUN"
        tr = world.drones[2].truth()
        world.drones[2].place(1.7, tr["y"], tr["z"], tr["yaw"])  # out of the box
        assert_landed(world, 2, ERR_ARENA)
    finally:
        world.close()


def test_that_a_low_battery_lands(flying):
    flying.drones[0].set_battery(3.1)
    assert_landed(flying, 0, ERR_BATTERY)


def test_that_abort_always_lands_from_run_and_from_the_abort_param(flying):
    flying.command(Command.ABORT, 0)
    assert_landed(flying, 0, ERR_ABORT)
    flying.drones[1].param_set("phasebal.abort", 1)
    assert_landed(flying, 1, ERR_ABORT)


def test_that_abort_during_takeoff_lands():
    world = make_world("circle", "virtual")
    try:
        world.advance(100)
        world.upload()
        world.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0)
        world.command(Command.TAKEOFF)
        world.advance(800)
        assert world.states()[0] == "TAKEOFF"
        world.command(Command.ABORT, 0)
        assert_landed(world, 0, ERR_ABORT)
    finally:
        world.close()


def test_that_a_silent_peer_degrades_the_coupling_without_landing(flying):
    flying.beacons_enabled[2] = False
    flying.advance(3000)
    assert flying.states() == ["RUN", "RUN", "RUN"]
    assert [int(d.log_get("phasebal.npeers")) for d in flying.drones[:2]] == [1, 1]
    assert flying.last_error(0) == ERR_PEER_SILENT
    recent = [r for r in flying.rows if r["t"] > flying.t_ms / 1000.0 - 2.0]
    assert max(r["e"] for r in recent) < 1.0


def test_that_the_commander_watchdog_never_fires_while_streaming():
    world = make_world("ellipse", "yaw")
    try:
        fly_to_run(world)
        inactivity = world.drones[0]._lib.commanderGetInactivityTime
        worst = 0
        for _ in range(5000):
            world.advance(1)
            worst = max(worst, int(inactivity()))
        assert worst <= 20, f"setpoints {worst} ms apart"
        world.command(Command.LAND)
        assert world.wait_for(lambda s: all(x == "IDLE" for x in s), 8.0)
        assert not any(d.truth()["locked"] or d.truth()["crashed"] for d in world.drones)
    finally:
        world.close()


# ---- every failsafe right: battery, run limit, the law's refusal, landing -----------------
ERR_LAW_STEP, ERR_HL, ERR_RUN_TIME, ERR_SETPOINT = 89, 90, 91, 92


def no_refusals(world) -> None:
    """The app never made a call the firmware refuses, nor sent a setpoint or high-level call
    outside the mission's envelope (the host's judge)."""
    assert [d.hl_refusals() for d in world.drones] == [0] * world.n
    assert [d.bad_setpoints() for d in world.drones] == [0] * world.n
    assert [d.bad_hl_calls() for d in world.drones] == [0] * world.n


def test_that_a_battery_sag_under_thrust_does_not_land(flying):
    flying.drones[0].set_battery(3.0)  # below battery_min_v 3.3 V and the firmware's 3.2 V
    flying.advance(1500)
    flying.drones[0].set_battery(4.0)
    flying.advance(3000)
    assert flying.states() == ["RUN"] * 3 and flying.last_error(0) == 0


def test_that_a_low_battery_lands_after_the_documented_hold(flying):
    before = flying.drones[0].log_get("pm.vbat")
    t_drop = flying.t_ms
    flying.drones[0].set_battery(3.1)
    assert flying.wait_for(lambda s: s[0] != "RUN", 8.0)
    held = (flying.t_ms - t_drop) / 1000.0
    # The filtered voltage (tau 1 s) falls from `before` to 3.1 V and crosses the 3.3 V
    # limit after tau ln((before - 3.1) / (3.3 - 3.1)); then it must stay below for 2 s.
    expected = 1.0 * math.log((before - 3.1) / (3.3 - 3.1)) + 2.0
    assert abs(held - expected) < 0.1, (held, expected)
    assert_landed(flying, 0, ERR_BATTERY)
    no_refusals(flying)


def test_that_the_run_limit_lands_a_swarm_whose_ground_stopped_commanding():
    # The simulated ground keeps its heartbeats going (a ground that hangs after START with
    # its heartbeat thread alive): only the drones' own limit on the time in RUN lands them.
    world = make_world("circle", "yaw", run_limit_s=4.0)
    try:
        fly_to_run(world)
        t_run = world.t_ms
        assert world.wait_for(lambda s: "RUN" not in s, 6.0)
        assert 3.9 <= (world.t_ms - t_run) / 1000.0 <= 4.2
        for k in range(world.n):
            assert_landed(world, k, ERR_RUN_TIME)
        no_refusals(world)
    finally:
        world.close()


def test_that_a_refused_law_step_lands_once_with_its_own_code(flying):
    # 20 km away: the law refuses the pose (|x| >= 1e4), before any other check of that step.
    tr = flying.drones[1].truth()
    flying.drones[1].place(2e4, tr["y"], tr["z"], tr["yaw"])
    assert_landed(flying, 1, ERR_LAW_STEP)
    assert "law step refused: pose" in flying.drones[1].console()
    no_refusals(flying)  # one land call: the planner refuses a second one while landing


def test_that_a_non_finite_setpoint_is_never_sent_and_lands():
    # Virtual heading mode holds the yaw it had when RUN started: a NaN yaw estimate then
    # (a NaN quaternion from MoCap) would be streamed as the yaw setpoint. It must not be.
    world = make_world("circle", "virtual")
    try:
        world.advance(100)
        world.upload()
        assert world.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0)
        world.command(Command.TAKEOFF)
        assert world.wait_for(lambda s: all(x == "HOVER" for x in s), 8.0)
        world.command(Command.GO_TO_START)
        assert world.wait_for(lambda s: all(x == "HOLD" for x in s), 20.0)
        world.mocap_enabled[2] = False
        tr = world.drones[2].truth()
        world.drones[2].send_extpose(tr["x"], tr["y"], tr["z"], 0.0, 0.0, float("nan"), 1.0)
        world.advance(20)
        world.mocap_enabled[2] = True
        world.command(Command.START)
        assert world.wait_for(lambda s: s[2] == "IDLE", 8.0), world.states()
        assert world.last_error(2) == ERR_SETPOINT
        assert "setpoint not finite or out of range" in world.drones[2].console()
        assert world.drones[2].bad_setpoints() == 0
        assert world.drones[2].truth()["z"] < 0.05 and world.states()[:2] == ["RUN", "RUN"]
    finally:
        world.close()


@pytest.mark.parametrize("loss", ["mocap", "heartbeat"])
def test_that_failsafes_stay_armed_during_a_commanded_landing(flying, loss):
    flying.command(Command.LAND)
    flying.advance(400)
    assert flying.states() == ["LANDING"] * 3
    if loss == "mocap":
        flying.mocap_enabled[0] = False
        code = ERR_MOCAP
    else:
        flying.heartbeat_enabled = False
        code = ERR_HEARTBEAT
    # The landing goes on (a second land would be refused); the drone reports why it became
    # a failsafe landing, and is down within the landing's own time bound.
    assert flying.wait_for(lambda s: s[0] == "ABORT", 2.0), flying.states()
    assert flying.last_error(0) == code
    assert_landed(flying, 0, code)
    assert flying.wait_for(lambda s: all(x == "IDLE" for x in s), 5.0)
    no_refusals(flying)


def test_that_an_abort_during_a_landing_keeps_landing_and_says_so(flying):
    flying.command(Command.LAND, 0)
    flying.advance(300)
    flying.command(Command.ABORT, 0)
    flying.advance(100)
    assert flying.states()[0] == "ABORT" and flying.last_error(0) == ERR_ABORT
    assert_landed(flying, 0, ERR_ABORT)
    no_refusals(flying)
