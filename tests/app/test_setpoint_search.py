"""A search for a setpoint or high-level call that must never leave the app (app in the loop).

Hypothesis flies the circle mission (three drones, both heading modes) in the host swarm
simulation, the ground commanding take-off, go-to-start, start and land as its state
allows, and at random moments feeds the drones what a broken world sends: external poses
with NaN, infinite or huge values and jumps, garbage quaternions, MoCap stopping and
resuming, forged or corrupted beacons (another mission, an index that does not match the
sender, a NaN or out-of-range phase, a broken checksum), broken battery readings, writes
of phasebal.velLag / phasebal.yawLag (valid and not), and mission commands at odd times.

After each example: the host's judge (host/src/host_judge.c, test instrumentation that
knows the mission, not the app's own check) counted no setpoint with a non-finite field or
outside the mission's speed, yaw-rate and arena envelope, and no take-off, land or go-to
with a non-finite or out-of-arena target or a bad duration; every drone is in a state the
protocol names, and one that left the mission (ABORT) has a failsafe code the protocol
names.
"""

from __future__ import annotations

import math
import struct

from app_flights import make_world
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from phasebal import protocol
from phasebal.protocol import Command, State
from phasebal.protocol.codes import error_code, is_failsafe
from phasebal.protocol.generated import phasebal as gen
from phasebal.swarm import Setpoint

BEACON_PORT = 5
MISSION_ID = 1  # AppSettings' default mission id
# A brisk flight (go-to at 1 m/s): RUN at about 6 s, LANDING at 9.5 s, IDLE by 12 s.
FLIGHT = dict(takeoff_s=1.5, goto_speed=1.0, land_s=2.0)
TIMELINE_MS = 12_500
LAND_AT_MS = 9_500
N = 3

# Values a broken sensor, link or typo produces: NaN, infinities, float32 extremes, zero.
WILD = st.sampled_from([math.nan, math.inf, -math.inf, 3.0e38, -3.0e38, 1.0e9, 0.0])
NUMBER = st.one_of(WILD, st.floats(-50.0, 50.0, allow_nan=False))
DRONE = st.integers(0, N - 1)


# External poses: the true position moved by an offset (a jump, or garbage), the true yaw's
# quaternion or garbage in its place.
OFFSET = st.one_of(st.tuples(NUMBER, NUMBER, NUMBER),
                   st.tuples(*[st.floats(-3.0, 3.0, allow_nan=False)] * 3))
QUATERNION = st.one_of(st.none(), st.tuples(NUMBER, NUMBER, NUMBER, NUMBER),
                       st.tuples(st.just(0.0), st.just(0.0), WILD, st.just(1.0)))
poses = st.one_of(
    st.tuples(st.just("pose"), DRONE, OFFSET, st.none()),
    st.tuples(st.just("pose"), DRONE, st.just((0.0, 0.0, 0.0)), QUATERNION),
    st.tuples(st.just("pose"), DRONE, OFFSET, QUATERNION),
)
mocap_gaps = st.tuples(st.just("mocap_gap"), DRONE, st.integers(20, 1500))
beacons = st.tuples(
    st.just("beacon"),
    DRONE,
    st.one_of(DRONE, st.integers(0, 255)),  # the sender field
    st.one_of(st.none(), st.integers(0, 255)),  # the header's system id (None: sender + 1)
    st.sampled_from([MISSION_ID, MISSION_ID + 1, 0, 0xFFFF]),
    st.one_of(WILD, st.floats(-10.0, 10.0, allow_nan=False)),
    st.integers(0, 255),
    st.one_of(st.none(), st.integers(0, 40)),  # a byte flipped (the checksum breaks)
)
batteries = st.tuples(st.just("battery"), DRONE,
                      st.one_of(WILD, st.sampled_from([-1.0, 3.0, 3.25, 4.2])))
# A typo (2.0 for 0.2), a unit slip (ms for s) or garbage; in range: any value in [0, 1] s.
LAG_VALUE = st.one_of(st.sampled_from([math.nan, math.inf, -math.inf, 3.0e38, -1.0, 1.01, 2.0, 5.0,
                                       50.0, 200.0, 1.0e4]), st.floats(0.0, 1.0))
lags = st.one_of(*(st.tuples(st.just("lag"), DRONE, st.just(name), LAG_VALUE)
                   for name in ("phasebal.velLag", "phasebal.yawLag")))
commands = st.tuples(
    st.just("command"),
    st.one_of(st.none(), DRONE),
    st.sampled_from([Command.TAKEOFF, Command.GO_TO_START, Command.START, Command.LAND,
                     Command.ABORT]),
)
INJECTION = st.one_of(poses, mocap_gaps, beacons, batteries, lags, commands)
# When: so many ms after the first drone entered a state (every phase gets odd moments).
PHASES = ("CONFIGURED", "TAKEOFF", "HOVER", "GOTO_START", "HOLD", "RUN", "LANDING", "ABORT")
MOMENT = st.tuples(st.sampled_from(PHASES), st.integers(0, 1500))
SCENARIO = st.tuples(
    st.sampled_from(["yaw", "virtual"]),
    st.lists(st.tuples(MOMENT, INJECTION), min_size=1, max_size=8),
)


def forged_beacon(sender: int, system_id: int, mission_id: int, phase: float, state: int,
                  corrupt: int | None) -> bytes:
    """A PB_BEACON framed as it would cross the air, whatever its fields say."""
    cls = protocol.MESSAGES["PB_BEACON"]
    msg = cls(curve_phase=phase, mission_id=mission_id, sender=sender, state=state, flags=0)
    frame = bytearray(msg.pack(gen.MAVLink(None, srcSystem=system_id, srcComponent=1)))
    if corrupt is not None:
        frame[corrupt % len(frame)] ^= 0x5A
    return bytes(frame)


def _f32(x: float) -> float:
    """x as a float32 crosses ctypes (huge values become infinite, as on the drone)."""
    try:
        return struct.unpack("<f", struct.pack("<f", x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


def inject(world, what: tuple) -> None:
    kind = what[0]
    if kind == "pose":
        _, k, (dx, dy, dz), quat = what
        tr = world.drones[k].truth()
        half = tr["yaw"] / 2
        q = quat if quat is not None else (0.0, 0.0, math.sin(half), math.cos(half))
        world.drones[k].send_extpose(*(_f32(v) for v in (tr["x"] + dx, tr["y"] + dy, tr["z"] + dz)),
                                     *(_f32(v) for v in q))
    elif kind == "mocap_gap":
        _, k, ms = what
        world.mocap_enabled[k] = False
        world.advance(ms)
        world.mocap_enabled[k] = True
    elif kind == "beacon":
        _, k, sender, system, mission, phase, state, corrupt = what
        system = (sender + 1) & 0xFF if system is None else system
        frame = forged_beacon(sender, system, mission, _f32(phase), state, corrupt)
        world.drones[k].p2p_deliver(BEACON_PORT, frame, world.drones[k].tick + 1)
    elif kind == "battery":
        world.drones[what[1]].set_battery(_f32(what[2]))
    elif kind == "lag":
        _, k, name, value = what
        world.drones[k].param_set(name, _f32(value))
    elif kind == "command":
        world.command(what[2], what[1])


def ground_step(world, t_ms: int) -> None:
    """The ground's own mission script: each command once every drone is ready for it."""
    states = world.states()
    if t_ms >= LAND_AT_MS:
        if any(s not in ("IDLE", "CONFIGURED", "LANDING", "ABORT") for s in states):
            world.command(Command.LAND)
    elif all(s == "CONFIGURED" for s in states):
        world.command(Command.TAKEOFF)
    elif all(s == "HOVER" for s in states):
        world.command(Command.GO_TO_START)
    elif all(s == "HOLD" for s in states):
        world.command(Command.START)


def fly(heading_mode: str, injections: list[tuple[tuple[str, int], tuple]]):
    """The timeline: upload, the ground's script every 200 ms, each injection at its moment."""
    world = make_world("circle", heading_mode, **FLIGHT)
    world.advance(100)
    world.upload()
    entered: dict[str, int] = {}
    pending = list(injections)
    next_ground = world.t_ms
    while world.t_ms < TIMELINE_MS:
        for state in world.states():
            entered.setdefault(state, world.t_ms)
        due = [item for item in pending if item[0][0] in entered
               and entered[item[0][0]] + item[0][1] <= world.t_ms]
        for item in due:
            pending.remove(item)
            inject(world, item[1])
        if world.t_ms >= next_ground:
            ground_step(world, world.t_ms)
            next_ground += 200
        world.advance(20)
    return world


STATE_CODES = {int(s) for s in State}


def assert_every_drone_safe(world) -> None:
    assert [d.bad_setpoints() for d in world.drones] == [0] * N, \
        "bad setpoints reached the commander"
    assert [d.bad_hl_calls() for d in world.drones] == [0] * N, "bad high-level calls were made"
    for k, d in enumerate(world.drones):
        state, err = int(d.log_get("phasebal.state")), world.last_error(k)
        assert state in STATE_CODES, (k, state)
        assert err == 0 or error_code(err) is not None, (k, err)
        if State(state).name == "ABORT":
            assert is_failsafe(err), (k, err)


# No shrinking: an example is a 12.5 s flight (about 0.6 s here), and shrinking one takes
# minutes; the failing example is printed as found.
@settings(max_examples=80, deadline=None, derandomize=True, database=None,
          phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(SCENARIO)
def test_that_no_bad_setpoint_or_high_level_call_is_ever_sent(scenario):
    heading_mode, injections = scenario
    world = fly(heading_mode, injections)
    try:
        assert_every_drone_safe(world)
    finally:
        world.close()


# ---- the judge itself can fail --------------------------------------------------------


def test_that_the_judge_counts_what_breaks_the_mission_envelope():
    world = make_world("circle", "yaw")
    try:
        world.advance(100)
        world.upload()
        d, cfg = world.drones[0], world.mission_config(0)
        v_max = cfg.law.speed * math.sqrt(1.0 + cfg.law.u_max**2)
        z_ok = cfg.limits.height

        def hover(vx=0.0, yaw_rate=0.0, z=z_ok):
            d.send_hover_setpoint(vx, 0.0, yaw_rate, z)

        hover(vx=0.99 * v_max, yaw_rate=math.degrees(1.99 * cfg.law.u_max))
        assert d.bad_setpoints() == 0
        too_fast_turn = math.degrees(2.01 * cfg.law.u_max)
        for bad in (dict(vx=math.nan), dict(vx=1.01 * v_max), dict(z=cfg.limits.arena_max[2] + 0.1),
                    dict(z=cfg.limits.arena_min[2] - 0.1), dict(yaw_rate=too_fast_turn),
                    dict(yaw_rate=math.inf)):
            before = d.bad_setpoints()
            hover(**bad)
            assert d.bad_setpoints() == before + 1, bad
        sp = Setpoint()  # an absolute yaw the controller reads: NaN is judged
        sp.mode.x = sp.mode.y = sp.mode.z = sp.mode.yaw = 1  # modeAbs
        sp.position.x, sp.position.y, sp.position.z = 0.0, 0.0, z_ok
        sp.attitude.yaw = math.nan
        before = d.bad_setpoints()
        d.send_setpoint(sp)
        assert d.bad_setpoints() == before + 1

        assert d.bad_hl_calls() == 0
        calls = [lambda: d.hl_takeoff(z_ok, 2.0), lambda: d.hl_go_to(0.0, 0.0, z_ok, 0.0, 2.0),
                 lambda: d.hl_land(0.0, 2.0)]
        for call in calls:
            call()
        assert d.bad_hl_calls() == 0
        bad_calls = [lambda: d.hl_takeoff(math.nan, 2.0), lambda: d.hl_takeoff(z_ok, 0.0),
                     lambda: d.hl_takeoff(cfg.limits.arena_max[2] + 1.0, 2.0),
                     lambda: d.hl_go_to(cfg.limits.arena_max[0] + 1.0, 0.0, z_ok, 0.0, 2.0),
                     lambda: d.hl_go_to(0.0, 0.0, z_ok, math.nan, 2.0),
                     lambda: d.hl_go_to(0.0, 0.0, z_ok, 0.0, -1.0),
                     lambda: d.hl_land(0.0, math.inf)]
        for n, call in enumerate(bad_calls, start=1):
            call()
            assert d.bad_hl_calls() == n
    finally:
        world.close()
