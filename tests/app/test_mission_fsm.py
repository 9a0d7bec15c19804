"""Unit tests of the pure state machine (src/mission_fsm.c) through ctypes."""

from __future__ import annotations

import ctypes
import math

import pytest
from app_flights import limits as mission_limits
from hypothesis import given, settings
from hypothesis import strategies as st
from phasebal.protocol.wire import GOTO_MIN_DURATION_S, LANDING_GRACE_S
from phasebal.swarm.app_instance import library_path

F = ctypes.c_float


class Limits(ctypes.Structure):
    _fields_ = (
        [(n, F) for n in ("height", "startX", "startY", "startHeading", "delta", "tubeMargin")]
        + [("arenaMin", F * 3), ("arenaMax", F * 3)]
        + [
            (n, F)
            for n in (
                "mocapTimeoutS",
                "heartbeatTimeoutS",
                "batteryMinV",
                "takeoffDurationS",
                "gotoSpeed",
                "landDurationS",
                "runLimitS",
            )
        ]
        + [("groundLink", ctypes.c_int32), ("positionError", ctypes.c_int32)]
    )


class Input(ctypes.Structure):
    _fields_ = (
        [("nowMs", ctypes.c_uint32)]
        + [(n, F) for n in ("x", "y", "z")]
        + [("position", ctypes.c_int32), ("positionReady", ctypes.c_bool),
           ("peerSilent", ctypes.c_bool)]
        + [(n, F) for n in ("heartbeatAgeS", "eNorm", "vbat")]
        + [
            (n, ctypes.c_bool)
            for n in ("batteryLow", "trajectoryFinished", "flying", "tumbled", "canFly")
        ]
    )


class Output(ctypes.Structure):
    _fields_ = [("action", ctypes.c_int), ("stream", ctypes.c_int), ("gotoDurationS", F)]


class Fsm(ctypes.Structure):
    _fields_ = [
        ("state", ctypes.c_int),
        ("limits", Limits),
        ("configured", ctypes.c_bool),
        ("pendingAction", ctypes.c_bool),
        ("action", ctypes.c_int),
        ("enteredMs", ctypes.c_uint32),
        ("lastNowMs", ctypes.c_uint32),
        ("lastError", ctypes.c_int32),
        ("vbatSeen", ctypes.c_bool),
        ("vbatFiltered", F),
        ("vbatLowTiming", ctypes.c_bool),
        ("vbatLowSinceMs", ctypes.c_uint32),
        ("vbatLastMs", ctypes.c_uint32),
    ]


IDLE, CONFIGURED, TAKEOFF, HOVER, GOTO_START, HOLD, RUN, LANDING, ABORT = 0, 1, 2, 3, 4, 5, 6, 7, 9
CMD_TAKEOFF, CMD_GO_TO_START, CMD_START, CMD_LAND, CMD_ABORT = 1, 2, 3, 4, 5
ACT_NONE, ACT_TAKEOFF, ACT_GOTO, ACT_LAND = 0, 1, 2, 3
STREAM_NONE, STREAM_LAW, STREAM_HOVER = 0, 1, 2


def fsm_library():
    """The app library with the state machine's and the position rule's types declared."""
    lib = ctypes.CDLL(str(library_path()))
    lib.pbFsmCommand.restype = ctypes.c_int32
    lib.pbFsmConfigure.argtypes = [ctypes.POINTER(Fsm), ctypes.POINTER(Limits), ctypes.c_uint32]
    lib.pbFsmCheckLimits.restype = ctypes.c_int32
    lib.pbPosStep.restype = ctypes.c_int32
    lib.pbPosConfigure.restype = ctypes.c_int32
    lib.pbPosTakeoffOk.restype = ctypes.c_bool
    return lib


@pytest.fixture(scope="module")
def lib():
    return fsm_library()


def limits(**kw) -> Limits:
    lim = Limits(
        height=0.6,
        startX=1.0,
        startY=0.0,
        startHeading=1.57,
        delta=1.0,
        tubeMargin=0.1,
        arenaMin=(F * 3)(-3, -3, -0.5),
        arenaMax=(F * 3)(3, 3, 2),
        mocapTimeoutS=0.3,
        heartbeatTimeoutS=1.0,
        batteryMinV=3.3,
        takeoffDurationS=2.0,
        gotoSpeed=0.5,
        landDurationS=2.5,
        runLimitS=60.0,
        groundLink=0,
        positionError=80,
    )
    for k, v in kw.items():
        setattr(lim, k, v)
    return lim


class _PosLimits(ctypes.Structure):
    _fields_ = [("system", ctypes.c_int32), ("timeoutMs", ctypes.c_uint32), ("stdMaxM", F),
                ("minBaseStations", ctypes.c_uint8)]


class _PosInput(ctypes.Structure):
    _fields_ = [("nowMs", ctypes.c_uint32), ("mocapAgeS", F), ("varX", F), ("varY", F),
                ("varZ", F), ("bsActive", ctypes.c_uint16), ("lhStatus", ctypes.c_uint8),
                ("rangingState", ctypes.c_uint16), ("locoMode", ctypes.c_uint8)]


class _Pos(ctypes.Structure):
    _fields_ = [("limits", _PosLimits), ("configured", ctypes.c_bool),
                ("unhealthy", ctypes.c_bool), ("unhealthySinceMs", ctypes.c_uint32),
                ("verdict", ctypes.c_uint8), ("why", ctypes.c_uint8), ("sources", ctypes.c_uint8),
                ("stdM", F)]


def mocap_verdict(lib, t_ms: int, age_s: float, timeout_s: float = 0.3) -> tuple[int, bool]:
    """(verdict, ready) of a MoCap pose age, as the app gets them from position_source.c."""
    pos = _Pos()
    lim = _PosLimits(0, int(round(timeout_s * 1000)), 0.0, 0)
    assert lib.pbPosConfigure(ctypes.byref(pos), ctypes.byref(lim)) == 0
    verdict = lib.pbPosStep(ctypes.byref(pos), ctypes.byref(_PosInput(t_ms % (1 << 32), age_s)))
    return verdict, bool(lib.pbPosTakeoffOk(ctypes.byref(pos)))


def inputs(t_ms: int, lib=None, **kw) -> Input:
    """One step's input; ``mocapAgeS`` becomes the position verdict the app would feed."""
    age = kw.pop("mocapAgeS", 0.01)
    position, ready = mocap_verdict(lib, t_ms, age) if lib is not None else (0, True)
    i = Input(
        nowMs=t_ms % (1 << 32),
        x=1.0,
        y=0.0,
        z=0.6,
        position=position,
        positionReady=ready,
        peerSilent=False,
        heartbeatAgeS=0.1,
        eNorm=0.1,
        vbat=4.0,
        batteryLow=False,
        trajectoryFinished=True,
        flying=True,
        tumbled=False,
        canFly=True,
    )
    for k, v in kw.items():
        setattr(i, k, v)
    return i


class Machine:
    """One state machine on a millisecond tick that starts at ``t0_ms`` (any 32-bit value)."""

    def __init__(self, lib, t0_ms: int = 0):
        self.lib, self.fsm, self.t = lib, Fsm(), t0_ms
        lib.pbFsmInit(ctypes.byref(self.fsm))

    def configure(self, lim=None) -> int:
        return self.lib.pbFsmConfigure(
            ctypes.byref(self.fsm), ctypes.byref(lim or limits()), self.t % (1 << 32)
        )

    def command(self, cmd: int, **kw) -> tuple[int, int]:
        detail = ctypes.c_int32()
        r = self.lib.pbFsmCommand(
            ctypes.byref(self.fsm), cmd, ctypes.byref(inputs(self.t, self.lib, **kw)),
            ctypes.byref(detail)
        )
        return r, detail.value

    def step(self, dt: float = 0.02, **kw) -> Output:
        self.t += int(round(dt * 1000))
        out = Output()
        self.lib.pbFsmStep(
            ctypes.byref(self.fsm), ctypes.byref(inputs(self.t, self.lib, **kw)), ctypes.byref(out)
        )
        return out

    def to_run(self, lim=None) -> None:
        assert self.configure(lim) == 0
        assert self.command(CMD_TAKEOFF, z=0.0, flying=False) == (0, 0)
        assert self.step().action == ACT_TAKEOFF
        self.step(0.2)
        assert self.fsm.state == HOVER
        self.command(CMD_GO_TO_START)
        assert self.step().action == ACT_GOTO
        self.step(0.2)
        assert self.fsm.state == HOLD
        self.command(CMD_START)
        assert self.fsm.state == RUN


def test_that_a_new_machine_is_idle_and_refuses_takeoff(lib):
    m = Machine(lib)
    assert m.fsm.state == IDLE
    assert m.command(CMD_TAKEOFF)[0] == 6  # NOT_CONFIGURED


def test_that_the_mission_runs_through_every_state_in_order(lib):
    m = Machine(lib)
    m.to_run()
    assert m.step().stream == STREAM_LAW
    assert m.command(CMD_LAND) == (0, 0)
    out = m.step()
    assert (m.fsm.state, out.action, out.stream) == (LANDING, ACT_LAND, STREAM_NONE)
    m.step(0.5, z=0.0, flying=False)
    assert m.fsm.state == IDLE and m.fsm.lastError == 0


def test_that_takeoff_is_refused_on_a_low_battery(lib):
    m = Machine(lib)
    m.configure()
    assert m.command(CMD_TAKEOFF, vbat=3.2, z=0.0) == (8, 84)
    assert m.fsm.state == CONFIGURED


def test_that_start_is_refused_before_the_start_pose_is_reached(lib):
    m = Machine(lib)
    m.configure()
    m.command(CMD_TAKEOFF, z=0.0)
    assert m.command(CMD_START)[0] == 7  # WRONG_STATE


def test_that_stale_mocap_holds_before_it_lands(lib):
    m = Machine(lib)
    m.to_run()
    assert m.step(mocapAgeS=0.4).stream == STREAM_HOVER
    assert m.fsm.state == RUN
    out = m.step(mocapAgeS=0.7)
    assert (m.fsm.state, out.action, m.fsm.lastError) == (ABORT, ACT_LAND, 80)


@pytest.mark.parametrize(
    "condition, error",
    [
        (dict(heartbeatAgeS=1.5), 81),
        (dict(eNorm=1.1), 82),
        (dict(x=3.5), 83),
        (dict(batteryLow=True), 84),
        (dict(tumbled=True), 87),
    ],
)
def test_that_each_failsafe_lands_with_its_reason(lib, condition, error):
    m = Machine(lib)
    m.to_run()
    out = m.step(**condition)
    assert (m.fsm.state, out.action, m.fsm.lastError) == (ABORT, ACT_LAND, error)


def test_that_abort_lands_from_any_airborne_state(lib):
    for steps in range(4):
        m = Machine(lib)
        m.configure()
        m.command(CMD_TAKEOFF, z=0.0)
        for _ in range(steps):
            m.step(0.2)
        m.command(CMD_ABORT)
        assert m.step().action == ACT_LAND
        assert m.fsm.state == ABORT and m.fsm.lastError == 85


def test_that_abort_on_the_ground_drops_the_mission(lib):
    m = Machine(lib)
    m.configure()
    m.command(CMD_ABORT)
    assert m.fsm.state == IDLE and not m.fsm.configured


def test_that_configuration_is_refused_in_flight(lib):
    m = Machine(lib)
    m.to_run()
    assert m.configure() == 7


def test_that_limits_outside_the_arena_are_refused(lib):
    assert lib.pbFsmCheckLimits(ctypes.byref(limits(startX=5.0))) == 69
    assert lib.pbFsmCheckLimits(ctypes.byref(limits(height=3.0))) == 66
    assert lib.pbFsmCheckLimits(ctypes.byref(limits(mocapTimeoutS=0.0))) == 71
    assert lib.pbFsmCheckLimits(ctypes.byref(limits())) == 0


# ---- layout, ticks, supervisor, landing, battery, run limit -------------------------------
WRAP = 1 << 32


def test_that_the_struct_mirrors_match_the_c_layout(lib):
    for which, mirror in enumerate((Fsm, Limits, Input, Output)):
        assert lib.pbFsmSizeof(which) == ctypes.sizeof(mirror), mirror.__name__


@pytest.mark.parametrize("run_before_wrap_ms", [1, 300, 900])
def test_that_every_timer_is_right_across_the_tick_wrap(lib, run_before_wrap_ms):
    m = Machine(lib, t0_ms=WRAP - run_before_wrap_ms - 480)  # to_run takes 0.48 s
    m.to_run(limits(runLimitS=1.0))
    t_run = m.t
    assert t_run < WRAP < t_run + 990  # the wrap falls inside the run
    while m.t - t_run < 990:  # just under the 1 s run limit, across the wrap
        assert m.step(0.01).stream == STREAM_LAW and m.fsm.state == RUN, m.t - t_run
    m.step(0.02)
    assert (m.fsm.state, m.fsm.lastError) == (ABORT, 91)
    m.step(0.5, z=0.0, flying=False)
    assert m.fsm.state == IDLE


def test_that_a_landing_that_never_reports_down_ends_after_its_bound_across_the_wrap(lib):
    m = Machine(lib, t0_ms=WRAP - 2000)
    m.to_run()
    m.command(CMD_LAND)
    m.step()
    t = m.t
    while m.fsm.state == LANDING:
        m.step(0.1, trajectoryFinished=False)
        assert m.t - t < 6000
    # land_s 2.5 s + the 3 s grace, whatever the tick did meanwhile: the bound the ground
    # stations wait on (FlightLimits.landing_bound_s) is the app's
    bound_ms = 1000 * (2.5 + LANDING_GRACE_S)
    assert bound_ms - 100 <= m.t - t <= bound_ms + 200 and m.fsm.state == IDLE


@pytest.mark.parametrize("start_x, speed", [(1.05, 0.5), (1.0 + 1e-4, 2.0), (2.5, 0.5),
                                            (-2.0, 1.25)])
def test_that_the_go_to_duration_is_the_one_the_ground_waits_on(lib, start_x, speed):
    """The app's go-to lasts FlightLimits.goto_duration_s: distance / speed, at least 1 s."""
    m = Machine(lib)
    assert m.configure(limits(startX=start_x, gotoSpeed=speed)) == 0
    assert m.command(CMD_TAKEOFF, z=0.0, flying=False) == (0, 0)
    m.step()
    m.step(0.2)
    m.command(CMD_GO_TO_START)
    out = m.step()  # the drone hovers at x = 1.0, y = 0.0
    assert out.action == ACT_GOTO
    expected = mission_limits(goto_speed=speed).goto_duration_s(abs(start_x - 1.0))
    assert out.gotoDurationS == pytest.approx(expected, rel=1e-5)
    assert expected >= GOTO_MIN_DURATION_S


def test_that_no_landing_is_asked_of_a_drone_the_supervisor_stopped(lib):
    m = Machine(lib)
    m.to_run()
    out = m.step(canFly=False, tumbled=True)
    assert (m.fsm.state, out.action, m.fsm.lastError) == (ABORT, ACT_NONE, 87)
    m.step(0.2, canFly=False, flying=False)
    assert m.fsm.state == IDLE
    m = Machine(lib)
    m.to_run()
    out = m.step(canFly=False)
    assert (m.fsm.state, out.action, m.fsm.lastError) == (ABORT, ACT_NONE, 93)


def test_that_takeoff_is_refused_while_the_supervisor_blocks_flight(lib):
    m = Machine(lib)
    m.configure()
    assert m.command(CMD_TAKEOFF, z=0.0, canFly=False) == (8, 93)


def test_that_a_failsafe_during_a_commanded_landing_lands_once_and_names_itself(lib):
    m = Machine(lib)
    m.to_run()
    m.command(CMD_LAND)
    assert m.step().action == ACT_LAND
    out = m.step(heartbeatAgeS=5.0)
    assert (m.fsm.state, out.action, m.fsm.lastError) == (ABORT, ACT_NONE, 81)
    out = m.step(mocapAgeS=5.0)  # a second failsafe keeps the first reason, no new action
    assert (out.action, m.fsm.lastError) == (ACT_NONE, 81)
    m.step(0.5, z=0.0, flying=False)
    assert m.fsm.state == IDLE


@pytest.mark.parametrize("action, state, error", [
    (ACT_TAKEOFF, IDLE, 90), (ACT_GOTO, ABORT, 90), (ACT_LAND, ABORT, 82)])
def test_that_a_refused_firmware_call_has_a_defined_outcome(lib, action, state, error):
    m = Machine(lib)
    m.configure()
    m.command(CMD_TAKEOFF, z=0.0)
    if action != ACT_TAKEOFF:
        m.step()
        m.step(0.2)
        m.command(CMD_GO_TO_START)
    if action == ACT_LAND:
        m.step()
        m.step(0.2)
        m.command(CMD_START)
        m.step(eNorm=1.5)  # tube failsafe: asks for the landing that is then refused
    lib.pbFsmActionRefused(ctypes.byref(m.fsm), action, ctypes.byref(inputs(m.t)))
    assert (m.fsm.state, m.fsm.lastError) == (state, error)
    assert lib.pbFsmTakeAction(ctypes.byref(m.fsm)) in (ACT_NONE, ACT_LAND)


def test_that_the_tube_failsafe_needs_a_finite_norm_of_this_step(lib):
    m = Machine(lib)
    m.to_run()
    out = m.step(eNorm=float("nan"))
    assert (m.fsm.state, out.action, m.fsm.lastError) == (ABORT, ACT_LAND, 82)


@settings(max_examples=150, deadline=None)
@given(delta=st.floats(0.05, 2.0), margin_m=st.floats(0.0, 0.5), below=st.floats(1e-3, 0.05),
       beyond=st.floats(0.0, 0.5))
def test_that_the_tube_margin_is_metres_beyond_delta(lib, delta, margin_m, below, beyond):
    """The wire's tube_margin_mm is a length: RUN lands at |e| = delta + margin, whatever delta.

    Read as a fraction of delta (delta * (1 + margin)), a tube of delta != 1 m would
    land early (delta < 1) or late (delta > 1).
    """
    f32 = lambda x: ctypes.c_float(x).value  # noqa: E731
    lim = limits(delta=delta, tubeMargin=margin_m)
    bound = f32(f32(delta) + f32(margin_m))
    inside = Machine(lib)
    inside.to_run(lim)
    inside.step(eNorm=bound - below)
    assert inside.fsm.state == RUN
    outside = Machine(lib)
    outside.to_run(lim)
    outside.step(eNorm=bound + beyond)
    assert (outside.fsm.state, outside.fsm.lastError) == (ABORT, 82)


def test_that_the_battery_failsafe_filters_and_holds(lib):
    m = Machine(lib)
    m.to_run()
    for _ in range(75):  # a 1.5 s sag to 2.5 V: the filter dips below 3.3 V, not for 2 s
        assert m.step(vbat=2.5).action == ACT_NONE and m.fsm.state == RUN
    for _ in range(100):
        m.step(vbat=4.0)
    assert m.fsm.state == RUN
    v0 = m.fsm.vbatFiltered
    steps = 0
    while m.fsm.state == RUN:
        m.step(vbat=3.2)
        steps += 1
    # v0 -> 3.2 V crosses 3.3 V after tau ln((v0 - 3.2) / 0.1) (tau 1 s), then 2 s held
    expected = math.log((v0 - 3.2) / 0.1) + 2.0
    assert m.fsm.lastError == 84 and abs(steps * 0.02 - expected) < 0.05, (steps, expected)
    for bad in (float("nan"), float("inf")):  # never a pass for a non-finite sample
        m = Machine(lib)
        m.configure()
        assert m.command(CMD_TAKEOFF, z=0.0, vbat=bad) == (8, 84)
