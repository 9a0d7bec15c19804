"""The position-source failsafe of each system in the host swarm simulation, and the optional
ground link: a source that degrades slowly, one that drops out, one that comes back.

Three drones fly the paper circle with the app in the loop; the virtual drones
carry the mission's deck (phasebal.swarm.positioning) and the onboard rule is
position_source.c's (docs/POSITIONING.md): hover hold when the position is
doubtful, a landing with failsafe POSITION (94) when it is lost, the law again
when it comes back. Timings are checked against the documented bounds.
"""

from __future__ import annotations

import pytest
from app_flights import make_world
from phasebal.protocol import Command

ERR_MOCAP, ERR_RUN_TIME, ERR_POSITION, ERR_ALONE, NOTE_GROUND_LOST = 80, 91, 94, 95, 96
OK, HOLD, LOST = 0, 1, 2
#: positioning.health_timeout_s and std_max_m defaults (s, m); Lighthouse status window (s):
#: lighthouse.bsActive/status are recomputed every 200 ms from the results of the window
#: before, so a loss shows within two windows.
HEALTH_S, STD_MAX, LH_WINDOW_S = 0.5, 0.1, 0.2
#: One control period (50 Hz) of slack on every timing.
STEP_S = 0.02


def fly_to_run(world) -> None:
    """Upload, wait for the positioning (as the ground's preflight), take off, start."""
    world.advance(100)
    world.upload()
    assert world.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0), world.states()
    assert world.wait_positioning(5.0), world.positions()
    world.command(Command.TAKEOFF)
    assert world.wait_for(lambda s: all(x == "HOVER" for x in s), 8.0), \
        (world.states(), world.events)
    world.command(Command.GO_TO_START)
    assert world.wait_for(lambda s: all(x == "HOLD" for x in s), 20.0), world.states()
    world.command(Command.START)
    world.advance(2000)
    assert world.states() == ["RUN"] * world.n
    assert all(v == OK for v, _, _ in world.positions())


class Watch:
    """Drone k's state and position verdict every 20 ms while the world advances."""

    def __init__(self, world, k: int = 0):
        self.world, self.k, self.samples = world, k, []

    def run(self, seconds: float, until_idle: bool = True) -> None:
        for _ in range(int(round(seconds / STEP_S))):
            self.world.advance(int(STEP_S * 1000))
            verdict, why, std = self.world.positions()[self.k]
            state = self.world.states()[self.k]
            self.samples.append((self.world.t_ms / 1000.0, state, verdict, std))
            if until_idle and state == "IDLE":
                return

    def first(self, predicate) -> float | None:
        return next((t for t, s, v, sd in self.samples if predicate(s, v, sd)), None)


def abort_time(w: Watch) -> float | None:
    return w.first(lambda s, v, sd: s == "ABORT")


def hover_time(w: Watch) -> float | None:
    return w.first(lambda s, v, sd: s == "RUN" and v == HOLD)


def assert_landed_safely(world, k: int, error: int, drop_m: float = 0.05) -> None:
    """Drone k landed with ``error``, the others fly on.

    The landing is flown on the estimate: a drone whose position was lost
    touches down where its estimate says the floor is, up to ``drop_m`` above it
    (the motors stop there), then rests on the floor.
    """
    assert world.wait_for(lambda s: s[k] == "IDLE", 10.0), world.states()
    assert world.drones[k].truth()["z"] < drop_m
    world.advance(1000)
    truth = world.drones[k].truth()
    assert truth["z"] < 0.01 and not truth["locked"]
    assert world.last_error(k) == error
    others = [s for j, s in enumerate(world.states()) if j != k]
    assert others == ["RUN"] * (world.n - 1)  # the swarm flies on without it


@pytest.fixture(params=["lighthouse", "loco"])
def system(request):
    return request.param


def flying(system: str, **settings):
    world = make_world("circle", "yaw", positioning=system, **settings)
    fly_to_run(world)
    return world


# --- a source that drops out -------------------------------------------------------------------


def test_that_a_lighthouse_dropout_holds_within_the_health_timeout_then_lands():
    world = flying("lighthouse")
    try:
        t0 = world.t_ms / 1000.0
        world.positioning_models[0].block_all()
        w = Watch(world)
        w.run(3.0)
        # bsActive and status are recomputed every 200 ms: the health is seen bad within
        # one window, the hover after the timeout, the landing after twice it.
        hover, abort = hover_time(w), abort_time(w)
        assert hover is not None and abort is not None
        assert HEALTH_S <= hover - t0 <= HEALTH_S + 2 * LH_WINDOW_S + 2 * STEP_S
        assert 2 * HEALTH_S <= abort - t0 <= 2 * HEALTH_S + 2 * LH_WINDOW_S + 2 * STEP_S
        assert_landed_safely(world, 0, ERR_POSITION)
    finally:
        world.close()


def test_that_a_loco_dropout_holds_and_lands_on_the_growing_variance():
    world = flying("loco")
    try:
        world.positioning_models[0].block_all()
        w = Watch(world)
        w.run(12.0)
        # TDoA gives the app no health signal: the estimator's std. dev. decides.
        hover, abort = hover_time(w), abort_time(w)
        assert hover is not None and abort is not None and hover < abort
        in_run = [sd for t, s, v, sd in w.samples if s == "RUN"]
        assert max(in_run) <= 2 * STD_MAX + 0.01  # never flew the law on a lost position
        held = [sd for t, s, v, sd in w.samples if s == "RUN" and v == HOLD]
        assert min(held) > STD_MAX
        # Lost at twice std_max: the touchdown is within three of those std. dev.
        assert_landed_safely(world, 0, ERR_POSITION, drop_m=3 * 2 * STD_MAX)
    finally:
        world.close()


# --- a source that comes back --------------------------------------------------------------


def test_that_a_position_that_comes_back_resumes_the_law_without_landing(system):
    world = flying(system)
    try:
        world.positioning_models[1].block_all()
        w = Watch(world, 1)
        for _ in range(500):  # until the outage holds a hover (10 s at most)
            w.run(STEP_S)
            if hover_time(w) is not None:
                break
        assert hover_time(w) is not None, "the outage should have held a hover"
        world.positioning_models[1].block_all(False)
        w.run(3.0)
        back = [(s, v) for t, s, v, sd in w.samples[-50:]]
        assert all(s == "RUN" for s, _ in back) and back[-1][1] == OK
        assert world.states() == ["RUN"] * 3
        assert world.last_error(1) != ERR_POSITION
        recent = [r["e"] for r in world.rows
                  if r["agent"] == "cf2" and r["t"] > world.t_ms / 1e3 - 1]
        assert max(recent) < 1.0  # back inside the tube
    finally:
        world.close()


def test_that_mocap_that_comes_back_resumes_the_law_without_landing():
    world = make_world("circle", "yaw")
    try:
        fly_to_run(world)
        world.mocap_enabled[0] = False
        w = Watch(world)
        w.run(0.45)
        assert hover_time(w) is not None
        world.mocap_enabled[0] = True
        w.run(2.0)
        assert world.states() == ["RUN"] * 3 and world.positions()[0][0] == OK
    finally:
        world.close()


# --- a source that degrades slowly -----------------------------------------------------------


def ramp_reception(world, k: int, start_s: float, over_s: float) -> None:
    """Drone k's reception falls linearly from 1 to 0 over ``over_s`` seconds."""
    model = world.positioning_models[k]
    for i in range(41):
        p = 1.0 - i / 40
        world.hooks.append((start_s + over_s * i / 40, lambda _s, p=p: model.set_reception(p)))
    world.hooks.sort(key=lambda h: h[0])


def test_that_a_slowly_degrading_source_flies_then_holds_then_lands(system):
    world = flying(system)
    try:
        t0 = world.t_ms / 1000.0
        ramp_reception(world, 0, t0, 20.0)
        w = Watch(world)
        w.run(24.0)
        # Half the measurements are plenty for either system: no hover, no landing.
        early = [(s, v) for t, s, v, sd in w.samples if t < t0 + 10.0]
        assert all(s == "RUN" and v == OK for s, v in early), early[-5:]
        hover, abort = hover_time(w), abort_time(w)
        assert hover is not None and abort is not None and t0 + 10.0 < hover < abort
        assert abort < t0 + 20.0 + 2 * HEALTH_S + 4 * STD_MAX / 0.05 + 1.0
        assert_landed_safely(world, 0, ERR_POSITION, drop_m=3 * 2 * STD_MAX)
    finally:
        world.close()


def test_that_mocap_with_growing_gaps_holds_then_lands():
    world = make_world("circle", "yaw")
    try:
        fly_to_run(world)
        t = world.t_ms / 1000.0
        for gap in (0.1, 0.2, 0.4, 0.5, 0.8):  # s; mocap_timeout_s = 0.3
            world.hooks.append((t, lambda s: s.mocap_enabled.__setitem__(0, False)))
            world.hooks.append((t + gap, lambda s: s.mocap_enabled.__setitem__(0, True)))
            t += gap + 1.0
        w = Watch(world)
        w.run(t - world.t_ms / 1000.0 + 1.0)
        hover, abort = hover_time(w), abort_time(w)
        assert hover is not None and abort is not None and hover < abort
        assert all(s == "RUN" for t, s, v, sd in w.samples if t <= hover)
        assert_landed_safely(world, 0, ERR_MOCAP)
    finally:
        world.close()


# --- the swarm on its own: safety.ground_link = "optional" -------------------------------------


def test_that_without_the_ground_an_optional_link_swarm_flies_to_its_run_limit_and_lands(system):
    world = flying(system, ground_link="optional", run_limit_s=8.0)
    try:
        world.heartbeat_enabled = False
        world.advance(3000)
        assert world.states() == ["RUN"] * 3
        assert [world.last_error(k) for k in range(3)] == [NOTE_GROUND_LOST] * 3
        assert world.wait_for(lambda s: all(x == "IDLE" for x in s), 12.0), world.states()
        for k in range(3):
            assert world.last_error(k) == ERR_RUN_TIME
            assert not world.drones[k].truth()["crashed"]
        for name in world.names:
            ran = [r["t"] for r in world.rows if r["state"] == "RUN" and r["agent"] == name]
            assert 8.0 - 0.05 <= max(ran) - min(ran) <= 8.0 + 0.05
    finally:
        world.close()


def test_that_without_the_ground_a_silent_peer_lands_the_swarm_alone():
    world = flying("lighthouse", ground_link="optional", run_limit_s=60.0)
    try:
        world.heartbeat_enabled = False
        world.advance(1500)
        assert world.states() == ["RUN"] * 3
        world.beacons_enabled[2] = False  # cf3 falls silent to its peers
        assert world.wait_for(lambda s: all(x == "IDLE" for x in s), 15.0), world.states()
        assert [world.last_error(k) for k in range(3)] == [ERR_ALONE] * 3
    finally:
        world.close()


def test_that_with_the_ground_back_an_optional_link_swarm_is_commanded_again():
    world = flying("loco", ground_link="optional", run_limit_s=60.0)
    try:
        world.heartbeat_enabled = False
        world.advance(2500)
        assert world.states() == ["RUN"] * 3
        world.heartbeat_enabled = True  # the ground returns
        world.advance(500)
        world.command(Command.LAND)
        assert world.wait_for(lambda s: all(x == "IDLE" for x in s), 10.0), world.states()
        assert [world.last_error(k) for k in range(3)] == [NOTE_GROUND_LOST] * 3
    finally:
        world.close()
