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
from app_flights import make_sim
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


def mocap(sim):
    sim.mocap_enabled[0] = False
    yield FAILSAFES["MOCAP"]
    sim.mocap_enabled[0] = True


def heartbeat(sim):
    sim.heartbeat_enabled = False
    yield FAILSAFES["HEARTBEAT"]
    sim.heartbeat_enabled = True


def tube(sim):
    tr = sim.drones[1].truth()
    sim.drones[1].place(tr["x"] * 2.3, tr["y"] * 2.3, tr["z"], tr["yaw"])
    yield FAILSAFES["TUBE"]


def arena(sim):
    tr = sim.drones[2].truth()
    # Far enough out that MoCap poses still in flight (10 ms latency) keep the estimate out.
    sim.drones[2].place(sim.arena_max[0] + 3.0, tr["y"], tr["z"], tr["yaw"])
    yield FAILSAFES["ARENA_EXIT"]
    tr = sim.drones[2].truth()
    sim.drones[2].place(0.0, -2.0, tr["z"], tr["yaw"])  # carried back into the arena


def battery(sim):
    sim.drones[0].set_battery(3.1)
    yield FAILSAFES["BATTERY"]
    sim.drones[0].set_battery(4.0)  # a fresh battery


def abort(sim):
    sim.command(Command.ABORT, 1)
    yield FAILSAFES["ABORT"]


def tumbled(sim):
    # The accelerometer reads the drone upside down: the supervisor stops the motors (a
    # crash) and the app must not ask to land. Put upright, the crash is recovered (CRTP).
    sim.drones[0].set_upside_down(True)
    yield FAILSAFES["TUMBLED"]
    sim.drones[0].set_upside_down(False)
    sim.advance(500)
    assert sim.drones[0].crash_recovery(), sim.drones[0].supervisor_state


def law_step(sim):
    tr = sim.drones[0].truth()
    sim.drones[0].place(2e4, tr["y"], tr["z"], tr["yaw"])
    yield FAILSAFES["LAW_STEP"]
    sim.drones[0].place(0.5, -2.0, 0.0, tr["yaw"])


def hl_refused(sim):
    # A client (cfclient, a script) left the drone's high-level planner flying: a go-to where
    # the drone stands. The planner takes off only from idle, so the app's take-off is refused;
    # the drone stays on the ground. The client then stops its planner.
    tr = sim.drones[1].truth()
    assert sim.drones[1].hl_go_to(tr["x"], tr["y"], tr["z"], tr["yaw"], 1.0) == 0
    yield FAILSAFES["HL"]
    assert sim.drones[1].hl_stop() == 0


def run_limit(sim):
    yield FAILSAFES["RUN_TIME"]  # the first mission's run limit is RUN_S - 1 s


def setpoint(sim, reset_estimator: bool = True):
    # Virtual heading holds the yaw it had when RUN started: a NaN yaw estimate then (a NaN
    # quaternion from MoCap) would become the yaw setpoint. It is not sent; the drone lands.
    sim.mocap_enabled[2] = False
    tr = sim.drones[2].truth()
    sim.drones[2].send_extpose(tr["x"], tr["y"], tr["z"], 0.0, 0.0, float("nan"), 1.0)
    sim.advance(20)
    sim.mocap_enabled[2] = True
    yield FAILSAFES["SETPOINT"]
    # The NaN stays in the estimate (as in the firmware's Kalman filter) until the estimator
    # is reset, as the ground's preflight does before every flight; the host model's own
    # heading took the NaN too (its yaw controller acts on the estimate): set it down anew.
    tr = sim.drones[2].truth()
    sim.drones[2].place(tr["x"], tr["y"], 0.0, 0.0)
    sim.advance(100)  # its yaw rate too (motors off), before the estimator starts again
    if reset_estimator:
        sim.drones[2].param_set("kalman.resetEstimation", 1)


def cannot_fly(sim):
    # Disarmed in flight (a client's arming request): the supervisor stops the motors, and
    # with auto-arming lets the drone fly again a few updates later. An emergency stop locks
    # until reboot instead, so it allows no second flight on the same boot.
    assert sim.drones[0].arming_request(False)
    yield FAILSAFES["CANNOT_FLY"]


def position_lost(sim):
    sim.positioning_models[0].block_all()  # every base station / anchor out of sight
    yield FAILSAFES["POSITION"]
    sim.positioning_models[0].block_all(False)


def alone(sim):
    # Optional ground link: the ground goes away, then a peer falls silent to the others.
    sim.heartbeat_enabled = False
    sim.advance(1500)
    sim.beacons_enabled[2] = False
    yield FAILSAFES["ALONE"]
    sim.heartbeat_enabled = True
    sim.beacons_enabled[2] = True


def normal(sim):
    sim.command(Command.LAND)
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


def configure(sim) -> None:
    """Upload and wait for the positioning, as the ground's preflight does."""
    sim.advance(100)
    sim.upload()
    assert sim.wait_for(lambda s: all(x == "CONFIGURED" for x in s), 2.0), sim.states()
    assert sim.wait_positioning(5.0), sim.positions()


def take_off_to_hold(sim, goto: bool = True) -> None:
    sim.command(Command.TAKEOFF)
    # As the ground does: a take-off refused because the supervisor does not let the drone
    # fly is retried for 2 s (it disarms and re-arms a drone 5 s after each landing).
    for _ in range(10):
        sim.advance(200)
        again = [k for k, s in enumerate(sim.states())
                 if s == "CONFIGURED" and sim.last_error(k) == FAILSAFES["CANNOT_FLY"]]
        for k in again:
            sim.command(Command.TAKEOFF, k)
    assert sim.wait_for(lambda s: all(x == "HOVER" for x in s), 8.0), (sim.states(), sim.events)
    if not goto:
        return
    sim.command(Command.GO_TO_START)
    assert sim.wait_for(lambda s: all(x == "HOLD" for x in s), 20.0), sim.states()


def start(sim) -> None:
    sim.command(Command.START)
    sim.advance(100)


def errors(sim) -> list[int]:
    return [sim.last_error(k) for k in range(sim.n)]


def land_everyone(sim) -> None:
    """LAND to whoever still flies; wait until every drone is IDLE."""
    sim.command(Command.LAND)
    assert sim.wait_for(lambda s: all(x == "IDLE" for x in s), 10.0), sim.states()


def assert_on_the_ground(sim, seconds: float) -> None:
    """Every drone down, and still down ``seconds`` later: nothing of the flight flies on.

    A drone that lost its position touches down on its estimate of the floor; it rests on
    the floor within a second (test_positioning_failsafes.py checks the drop)."""
    sim.advance(1000)
    for _ in range(int(seconds / 0.1)):
        sim.advance(100)
        for k, d in enumerate(sim.drones):
            tr = d.truth()
            assert tr["z"] < 0.05, (sim.names[k], tr, d.supervisor_state)
    for d in sim.drones:
        tr = d.truth()
        assert not tr["crashed"] and not tr["locked"], (tr, d.supervisor_state)
        # The commander is handed back: a streamed setpoint left in it would fly again.
        assert tr["priority"] <= PRIORITY_HIGHLEVEL, tr


def first_mission(sim, case: Case) -> None:
    """Fly the first mission up to the case's moment, break it, land whoever still flies."""
    configure(sim)
    fault = case.fault(sim)
    if case.at == "configured":
        code = next(fault)
        sim.command(Command.TAKEOFF)
        sim.advance(3000)
    elif case.at == "takeoff":
        sim.command(Command.TAKEOFF)
        sim.advance(300)
        assert sim.states() == ["TAKEOFF"] * sim.n
        code = next(fault)
    elif case.at == "goto":
        take_off_to_hold(sim, goto=False)
        sim.command(Command.GO_TO_START)
        sim.advance(300)
        assert sim.states() == ["GOTO_START"] * sim.n
        code = next(fault)
    else:
        take_off_to_hold(sim)
        if case.at == "hold":
            code = next(fault)
            start(sim)
        else:
            start(sim)
            assert sim.states() == ["RUN"] * sim.n
            sim.advance(500)
            if case.at == "landing":  # failsafes stay armed while landing
                sim.command(Command.LAND)
                sim.advance(400)
                assert sim.states() == ["LANDING"] * sim.n
            code = next(fault)
    if code:
        assert sim.wait_for(lambda _s: code in errors(sim), RUN_S + 8.0), (case.id, errors(sim))
    sim.advance(int(RUN_S * 1000))
    land_everyone(sim)
    if code:
        assert code in errors(sim), (case.id, errors(sim))
    for _ in fault:  # undo the cause (a new battery, the drone carried back, ...)
        pass


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_that_a_second_mission_flies_normally_after(case):
    first = dict(case.settings)
    sim = make_sim("circle", first.pop("heading_mode", "yaw"), **first)
    try:
        first_mission(sim, case)
        assert_on_the_ground(sim, SETTLE_S)
        refused = [d.hl_refusals() for d in sim.drones]
        assert sum(refused) == case.hl_refusals, (case.id, refused)

        # Mission 2, a new mission id, on the same drones: every state of the first is gone.
        sim.settings = dataclasses.replace(sim.settings, mission_id=2, run_limit_s=600.0)
        configure(sim)
        take_off_to_hold(sim)
        start(sim)
        assert sim.states() == ["RUN"] * sim.n
        assert errors(sim) == [0] * sim.n
        e = [sim.drones[k].log_get("phasebal.e") for k in range(sim.n)]
        sim.advance(int(RUN_S * 1000))
        assert sim.states() == ["RUN"] * sim.n, (sim.states(), e)
        assert errors(sim) == [0] * sim.n
        assert max(sim.drones[k].log_get("phasebal.e") for k in range(sim.n)) < 1.0
        land_everyone(sim)
        assert_on_the_ground(sim, 1.0)
        assert errors(sim) == [0] * sim.n
        assert [d.hl_refusals() for d in sim.drones] == refused  # none in the second flight
        assert [d.bad_setpoints() for d in sim.drones] == [0] * sim.n
        assert [d.bad_hl_calls() for d in sim.drones] == [0] * sim.n
    finally:
        sim.close()


def test_that_a_take_off_on_a_non_finite_estimate_is_refused_until_the_estimator_is_reset():
    # The first flight ends by SETPOINT (a NaN quaternion); nobody resets the estimator.
    case = Case("SETPOINT", lambda sim: setpoint(sim, reset_estimator=False),
                {"heading_mode": "virtual"}, at="hold")
    sim = make_sim("circle", "virtual")
    try:
        first_mission(sim, case)
        assert sim.drones[2].log_get("stateEstimate.yaw") != sim.drones[2].log_get(
            "stateEstimate.yaw")  # NaN: the Kalman filter keeps it
        sim.settings = dataclasses.replace(sim.settings, mission_id=2, run_limit_s=600.0)
        configure(sim)
        sim.drones[2].console()
        sim.command(Command.TAKEOFF, 2)
        sim.advance(1000)
        # Refused on the ground, as a position not ready (MoCap), with the cause on the console:
        # the take-off would keep the NaN yaw.
        assert sim.states()[2] == "CONFIGURED" and sim.last_error(2) == FAILSAFES["MOCAP"]
        assert "state estimate not finite" in sim.drones[2].console()
        assert sim.drones[2].truth()["z"] < 0.05 and sim.drones[2].hl_refusals() == 0
        sim.drones[2].param_set("kalman.resetEstimation", 1)
        sim.advance(200)
        take_off_to_hold(sim)
        start(sim)
        sim.advance(2000)
        assert sim.states() == ["RUN"] * sim.n and errors(sim) == [0] * sim.n
        land_everyone(sim)
        assert [d.bad_setpoints() for d in sim.drones] == [0] * sim.n
        assert [d.bad_hl_calls() for d in sim.drones] == [0] * sim.n
    finally:
        sim.close()
