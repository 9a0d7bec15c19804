"""State is per flight: after any failsafe, an abort or a normal landing, the same drones fly a
second mission normally (app in the lock-step swarm simulation), and the app never made a
call the firmware's high-level planner refuses.

The failsafes are enumerated from protocol/phasebal.xml (PB_FAILSAFE): a code defined there
needs a case here (or a reason in CANNOT_PROVOKE), or the test that checks it fails. Each
case provokes its failsafe on the first mission the way a flight lab meets it, undoes the
cause on the ground (a fresh battery, the drone put upright, the positioning back) and then
flies a second mission on the same drones, the same positioning system, the same way.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import pytest
from app_flights import make_world
from phasebal.protocol import Command
from phasebal.protocol.codes import ERROR_CODES, ErrorKind

PRIORITY_HIGHLEVEL = 1  # commander.h: the HL planner's priority (and LOWEST)
RUN_S = 4.5  # seconds of RUN in each flight: long enough for every failsafe to have fired
#: Seconds on the ground between the flights: the supervisor re-arms, and a drone that the
#: first flight left with the commander would fly again by itself.
SETTLE_S = 4.0

#: Every landing failsafe the protocol defines, by name (PB_FAILSAFE without its prefix).
FAILSAFES = {c.name: c.code for c in ERROR_CODES.values() if c.kind is ErrorKind.FAILSAFE}

#: A fault: a generator that breaks something, yields the failsafe code it expects on some
#: drone (0: none, a normal landing), then, resumed once everyone is down, undoes the cause.
Fault = Callable[..., Iterator[int]]


@dataclass(frozen=True)
class Case:
    name: str  # the PB_FAILSAFE name it provokes, or "normal"
    fault: Fault
    settings: dict = field(default_factory=dict)  # AppSettings fields for both missions
    #: When the fault starts: "run" 0.5 s into RUN; "configured" before take-off; "takeoff",
    #: "goto" 0.3 s into those; "hold" just before START; "landing" during a commanded landing.
    at: str = "run"
    hl_refusals: int = 0  # refused high-level calls the fault itself provokes (by design)

    @property
    def id(self) -> str:
        system = self.settings.get("positioning")
        name = f"{self.name}-{system}" if system else self.name
        return name if self.at == "run" else f"{name}-in-{self.at}"


# ---- the faults ----------------------------------------------------------------------------


def mocap(world):
    world.mocap_enabled[0] = False
    yield FAILSAFES["MOCAP"]
    world.mocap_enabled[0] = True


def heartbeat(world):
    world.heartbeat_enabled = False
    yield FAILSAFES["HEARTBEAT"]
    world.heartbeat_enabled = True


def tube(world):
    tr = world.drones[1].truth()
    world.drones[1].place(tr["x"] * 2.3, tr["y"] * 2.3, tr["z"], tr["yaw"])
    yield FAILSAFES["TUBE"]


def arena(world):
    tr = world.drones[2].truth()
    # Far enough out that MoCap poses still in flight (10 ms latency) keep the estimate out.
    world.drones[2].place(world.arena_max[0] + 3.0, tr["y"], tr["z"], tr["yaw"])
    yield FAILSAFES["ARENA_EXIT"]
    tr = world.drones[2].truth()
    world.drones[2].place(0.0, -2.0, tr["z"], tr["yaw"])  # carried back into the arena


def battery(world):
    world.drones[0].set_battery(3.1)
    yield FAILSAFES["BATTERY"]
    world.drones[0].set_battery(4.0)  # a fresh battery


def abort(world):
    world.command(Command.ABORT, 1)
    yield FAILSAFES["ABORT"]


def tumbled(world):
    # The accelerometer reads the drone upside down: the supervisor stops the motors (a
    # crash) and the app must not ask to land. Put upright, the crash is recovered (CRTP).
    world.drones[0].set_upside_down(True)
    yield FAILSAFES["TUMBLED"]
    world.drones[0].set_upside_down(False)
    world.advance(500)
    assert world.drones[0].crash_recovery(), world.drones[0].supervisor_state


def law_step(world):
    tr = world.drones[0].truth()
    world.drones[0].place(2e4, tr["y"], tr["z"], tr["yaw"])
    yield FAILSAFES["LAW_STEP"]
    world.drones[0].place(0.5, -2.0, 0.0, tr["yaw"])


def hl_refused(world):
    # A client (cfclient, a script) left the drone's high-level planner flying: a go-to where
    # the drone stands. The planner takes off only from idle, so the app's take-off is refused;
    # the drone stays on the ground. The client then stops its planner.
    tr = world.drones[1].truth()
    assert world.drones[1].hl_go_to(tr["x"], tr["y"], tr["z"], tr["yaw"], 1.0) == 0
    yield FAILSAFES["HL"]
    assert world.drones[1].hl_stop() == 0


def run_limit(world):
    yield FAILSAFES["RUN_TIME"]  # the first mission's run limit is RUN_S - 1 s


def setpoint(world, reset_estimator: bool = True):
    # Virtual heading holds the yaw it had when RUN started: a NaN yaw estimate then (a NaN
    # quaternion from MoCap) would become the yaw setpoint. It is not sent; the drone lands.
    world.mocap_enabled[2] = False
    tr = world.drones[2].truth()
    world.drones[2].send_extpose(tr["x"], tr["y"], tr["z"], 0.0, 0.0, float("nan"), 1.0)
    world.advance(20)
    world.mocap_enabled[2] = True
    yield FAILSAFES["SETPOINT"]
    # The NaN stays in the estimate (as in the firmware's Kalman filter) until the estimator
    # is reset, as the ground's preflight does before every flight; the host model's own
    # heading took the NaN too (its yaw controller acts on the estimate): set it down anew.
    tr = world.drones[2].truth()
    world.drones[2].place(tr["x"], tr["y"], 0.0, 0.0)
    world.advance(100)  # its yaw rate too (motors off), before the estimator starts again
    if reset_estimator:
        world.drones[2].param_set("kalman.resetEstimation", 1)


def cannot_fly(world):
    # Disarmed in flight (a client's arming request): the supervisor stops the motors, and
    # with auto-arming lets the drone fly again a few updates later. An emergency stop locks
    # until reboot instead, so it allows no second flight on the same boot.
    assert world.drones[0].arming_request(False)
    yield FAILSAFES["CANNOT_FLY"]


def position_lost(world):
    world.positioning_models[0].block_all()  # every base station / anchor out of sight
    yield FAILSAFES["POSITION"]
    world.positioning_models[0].block_all(False)


def alone(world):
    # Optional ground link: the ground goes away, then a peer falls silent to the others.
    world.heartbeat_enabled = False
    world.advance(1500)
    world.beacons_enabled[2] = False
    yield FAILSAFES["ALONE"]
    world.heartbeat_enabled = True
    world.beacons_enabled[2] = True


def normal(world):
    world.command(Command.LAND)
    yield 0


CASES = [
    Case("MOCAP", mocap),
    Case("HEARTBEAT", heartbeat),
    Case("TUBE", tube),
    Case("ARENA_EXIT", arena),
    Case("BATTERY", battery),
    Case("ABORT", abort),
    Case("TUMBLED", tumbled),
    Case("LAW_STEP", law_step),
    Case("HL", hl_refused, at="configured", hl_refusals=1),
    Case("RUN_TIME", run_limit, {"run_limit_s": RUN_S - 1.0}),
    Case("SETPOINT", setpoint, {"heading_mode": "virtual"}, at="hold"),
    Case("CANNOT_FLY", cannot_fly),
    Case("POSITION", position_lost, {"positioning": "lighthouse"}),
    Case("POSITION", position_lost, {"positioning": "loco"}),
    Case("ALONE", alone, {"positioning": "lighthouse", "ground_link": "optional"}),
    Case("normal", normal),
    # The same failsafes met in the other phases of a flight (the ground link, MoCap).
    Case("ABORT", abort, at="configured"),  # on the ground: the mission is dropped
    Case("ABORT", abort, at="takeoff"),
    Case("MOCAP", mocap, at="goto"),
    Case("HEARTBEAT", heartbeat, at="landing"),
    Case("MOCAP", mocap, at="landing"),
    Case("POSITION", position_lost, {"positioning": "lighthouse"}, at="goto"),
]

#: Failsafes the host simulation cannot provoke, each with the reason. Empty: every one can.
CANNOT_PROVOKE: dict[str, str] = {}


def test_that_every_failsafe_of_the_protocol_has_a_second_flight_case():
    covered = {c.name for c in CASES} - {"normal"}
    unknown = (covered | set(CANNOT_PROVOKE)) - set(FAILSAFES)
    assert not unknown, f"cases for codes protocol/phasebal.xml does not define: {sorted(unknown)}"
    both = covered & set(CANNOT_PROVOKE)
    assert not both, f"failsafes with a case and a reason not to have one: {sorted(both)}"
    missing = sorted(set(FAILSAFES) - covered - set(CANNOT_PROVOKE), key=FAILSAFES.get)
    assert not missing, (
        "PB_FAILSAFE codes without a second-flight case (add one to CASES, or say in "
        "CANNOT_PROVOKE why the host simulation cannot provoke it): "
        + ", ".join(f"{name} ({FAILSAFES[name]})" for name in missing)
    )


# ---- the flights ---------------------------------------------------------------------------


def configure(world) -> None:
    """Upload and wait for the positioning, as the ground's preflight does."""
    world.advance(100)
    world.upload()
    assert world.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0), world.states()
    assert world.wait_positioning(5.0), world.positions()


def take_off_to_hold(world, goto: bool = True) -> None:
    world.command(Command.TAKEOFF)
    # As the ground does: a take-off refused because the supervisor does not let the drone
    # fly is retried for 2 s (it disarms and re-arms a drone 5 s after each landing).
    for _ in range(10):
        world.advance(200)
        again = [k for k, s in enumerate(world.states())
                 if s == "CONFIGURED" and world.last_error(k) == FAILSAFES["CANNOT_FLY"]]
        for k in again:
            world.command(Command.TAKEOFF, k)
    assert world.wait_for(lambda s: all(x == "HOVER" for x in s), 8.0), \
        (world.states(), world.events)
    if not goto:
        return
    world.command(Command.GO_TO_START)
    assert world.wait_for(lambda s: all(x == "HOLD" for x in s), 20.0), world.states()


def start(world) -> None:
    world.command(Command.START)
    world.advance(100)


def errors(world) -> list[int]:
    return [world.last_error(k) for k in range(world.n)]


def land_everyone(world) -> None:
    """LAND to whoever still flies; wait until every drone is IDLE."""
    world.command(Command.LAND)
    assert world.wait_for(lambda s: all(x == "IDLE" for x in s), 10.0), world.states()


def assert_on_the_ground(world, seconds: float) -> None:
    """Every drone down, and still down ``seconds`` later: nothing of the flight flies on.

    A drone that lost its position touches down on its estimate of the floor; it rests on
    the floor within a second (test_positioning_failsafes.py checks the drop)."""
    world.advance(1000)
    for _ in range(int(seconds / 0.1)):
        world.advance(100)
        for k, d in enumerate(world.drones):
            tr = d.truth()
            assert tr["z"] < 0.05, (world.names[k], tr, d.supervisor_state)
    for d in world.drones:
        tr = d.truth()
        assert not tr["crashed"] and not tr["locked"], (tr, d.supervisor_state)
        # The commander is handed back: a streamed setpoint left in it would fly again.
        assert tr["priority"] <= PRIORITY_HIGHLEVEL, tr


def first_mission(world, case: Case) -> None:
    """Fly the first mission up to the case's moment, break it, land whoever still flies."""
    configure(world)
    fault = case.fault(world)
    if case.at == "configured":
        code = next(fault)
        world.command(Command.TAKEOFF)
        world.advance(3000)
    elif case.at == "takeoff":
        world.command(Command.TAKEOFF)
        world.advance(300)
        assert world.states() == ["TAKEOFF"] * world.n
        code = next(fault)
    elif case.at == "goto":
        take_off_to_hold(world, goto=False)
        world.command(Command.GO_TO_START)
        world.advance(300)
        assert world.states() == ["GOTO_START"] * world.n
        code = next(fault)
    else:
        take_off_to_hold(world)
        if case.at == "hold":
            code = next(fault)
            start(world)
        else:
            start(world)
            assert world.states() == ["RUN"] * world.n
            world.advance(500)
            if case.at == "landing":  # failsafes stay armed while landing
                world.command(Command.LAND)
                world.advance(400)
                assert world.states() == ["LANDING"] * world.n
            code = next(fault)
    if code:
        assert world.wait_for(lambda _s: code in errors(world), RUN_S + 8.0), \
            (case.id, errors(world))
    world.advance(int(RUN_S * 1000))
    land_everyone(world)
    if code:
        assert code in errors(world), (case.id, errors(world))
    for _ in fault:  # undo the cause (a new battery, the drone carried back, ...)
        pass


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_that_a_second_mission_flies_normally_after(case):
    first = dict(case.settings)
    world = make_world("circle", first.pop("heading_mode", "yaw"), **first)
    try:
        first_mission(world, case)
        assert_on_the_ground(world, SETTLE_S)
        refused = [d.hl_refusals() for d in world.drones]
        assert sum(refused) == case.hl_refusals, (case.id, refused)

        # Mission 2, a new mission id, on the same drones: every state of the first is gone.
        world.settings = dataclasses.replace(
            world.settings, mission_id=2,
            limits=dataclasses.replace(world.settings.limits, run_limit_s=600.0))
        configure(world)
        take_off_to_hold(world)
        start(world)
        assert world.states() == ["RUN"] * world.n
        assert errors(world) == [0] * world.n
        e = [world.drones[k].log_get("phasebal.e") for k in range(world.n)]
        world.advance(int(RUN_S * 1000))
        assert world.states() == ["RUN"] * world.n, (world.states(), e)
        assert errors(world) == [0] * world.n
        assert max(world.drones[k].log_get("phasebal.e") for k in range(world.n)) < 1.0
        land_everyone(world)
        assert_on_the_ground(world, 1.0)
        assert errors(world) == [0] * world.n
        assert [d.hl_refusals() for d in world.drones] == refused  # none in the second flight
        assert [d.bad_setpoints() for d in world.drones] == [0] * world.n
        assert [d.bad_hl_calls() for d in world.drones] == [0] * world.n
    finally:
        world.close()


def test_that_a_take_off_on_a_non_finite_estimate_is_refused_until_the_estimator_is_reset():
    # The first flight ends by SETPOINT (a NaN quaternion); nobody resets the estimator.
    case = Case("SETPOINT", lambda world: setpoint(world, reset_estimator=False),
                {"heading_mode": "virtual"}, at="hold")
    world = make_world("circle", "virtual")
    try:
        first_mission(world, case)
        assert world.drones[2].log_get("stateEstimate.yaw") != world.drones[2].log_get(
            "stateEstimate.yaw")  # NaN: the Kalman filter keeps it
        world.settings = dataclasses.replace(
            world.settings, mission_id=2,
            limits=dataclasses.replace(world.settings.limits, run_limit_s=600.0))
        configure(world)
        world.drones[2].console()
        world.command(Command.TAKEOFF, 2)
        world.advance(1000)
        # Refused on the ground, as a position not ready (MoCap), with the cause on the console:
        # the take-off would keep the NaN yaw.
        assert world.states()[2] == "CONFIGURED" and world.last_error(2) == FAILSAFES["MOCAP"]
        assert "state estimate not finite" in world.drones[2].console()
        assert world.drones[2].truth()["z"] < 0.05 and world.drones[2].hl_refusals() == 0
        world.drones[2].param_set("kalman.resetEstimation", 1)
        world.advance(200)
        take_off_to_hold(world)
        start(world)
        world.advance(2000)
        assert world.states() == ["RUN"] * world.n and errors(world) == [0] * world.n
        land_everyone(world)
        assert [d.bad_setpoints() for d in world.drones] == [0] * world.n
        assert [d.bad_hl_calls() for d in world.drones] == [0] * world.n
    finally:
        world.close()
