"""Trajectory memory, start_trajectory (poly4d, compressed) and spiral through the host planner.

Packets go to the CRTP services exactly as cflib sends them (memory writes of
24 bytes, the high-level commands' packed structs); the setpoint the host
planner produces (``ctrltarget.*``, what the firmware logs under that name)
is compared with an independent evaluation of the same trajectory here.
"""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from phasebal.sitl.app_backend import AppBackend
from phasebal.sitl.crtp import CrtpPacket, Port
from phasebal.sitl.crtp_services import CrtpServices
from phasebal.swarm import AppInstance

CLIENT = ("127.0.0.1", 40001)
TRAJ_MEM = 1  # memory id of the trajectory memory on a bare Crazyflie 2.1


@pytest.fixture(scope="module")
def drone():
    cf = AppInstance(radio_id=7)
    cf.place(0.5, -0.5, 0.0, 0.0)
    cf.start()
    backend = AppBackend(cf, "cf7")
    yield backend, CrtpServices(backend, "cf7")
    cf.close()


def send(services, port, channel, data):
    return [d for d, _ in services.handle_datagram(CrtpPacket(port, channel, data).to_datagram(),
                                                   CLIENT, 0.0)]


def upload(services, data: bytes, offset: int = 0) -> None:
    for at in range(0, len(data), 24):  # cflib's _WriteRequest chunks
        chunk = data[at:at + 24]
        reply = send(services, Port.MEM, 2, struct.pack("<BI", TRAJ_MEM, offset + at) + chunk)
        assert reply and reply[0][-1] == 0, "write refused"


def hl(services, fmt: str, *fields) -> int:
    reply = send(services, Port.SETPOINT_HL, 0, struct.pack(fmt, *fields))
    return reply[0][-1]


def target(backend) -> tuple[np.ndarray, np.ndarray, float]:
    d = backend.drone
    pos = np.array([d.log_get(f"ctrltarget.{a}") for a in "xyz"])
    vel = np.array([d.log_get(f"ctrltarget.v{a}") for a in "xyz"])
    return pos, vel, math.radians(d.log_get("ctrltarget.yaw"))


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


# --- an independent evaluation (pptraj.c's semantics, in numpy) ----------------------------
def eval_pieces(pieces, t, timescale=1.0, reversed_=False, shift=(0, 0, 0), shift_yaw=0.0):
    """pieces: list of (coeffs[4][8], duration); returns pos, vel, yaw at t since start."""
    order = list(reversed(pieces)) if reversed_ else list(pieces)
    found = None
    for piece_coeffs, piece_duration in order:
        if t <= piece_duration * timescale:
            found = piece_coeffs, piece_duration
            break
        t -= piece_duration * timescale
    if found is not None:
        coeffs, duration = found
        u = duration - t / timescale if reversed_ else t / timescale
        dil = (-1.0 if reversed_ else 1.0) / timescale
    else:  # past the end: the last point, at rest
        coeffs, duration = pieces[0] if reversed_ else pieces[-1]
        u, dil = (0.0 if reversed_ else duration), 0.0
    pos = np.array([np.polyval(coeffs[i][::-1], u) for i in range(3)])
    vel = np.array([np.polyval(np.polyder(coeffs[i][::-1]), u) * dil for i in range(3)])
    yaw = np.polyval(coeffs[3][::-1], u)
    if not reversed_:
        c, s = math.cos(wrap(shift_yaw)), math.sin(wrap(shift_yaw))
        rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        pos, vel, yaw = rot @ pos, rot @ vel, yaw + wrap(shift_yaw)
    return pos + np.array(shift), vel, yaw


def pack_poly4d(coeffs, duration) -> bytes:
    return b"".join(struct.pack("<8f", *coeffs[i]) for i in range(4)) + struct.pack("<f", duration)


def as_float32(values):
    return [float(np.float32(v)) for v in values]


pieces_strategy = st.lists(
    st.tuples(
        st.lists(st.lists(st.floats(-0.5, 0.5), min_size=8, max_size=8), min_size=4, max_size=4),
        st.floats(0.3, 1.5)),
    min_size=1, max_size=3)


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(pieces=pieces_strategy, timescale=st.floats(0.5, 2.0), reversed_=st.booleans(),
       relative=st.booleans(), relative_yaw=st.booleans(), sample=st.floats(0.0, 1.2))
def test_that_a_poly4d_trajectory_is_flown_as_the_firmware_evaluates_it(
        drone, pieces, timescale, reversed_, relative, relative_yaw, sample):
    backend, services = drone
    pieces = [([as_float32(axis) for axis in coeffs], float(np.float32(d)))
              for coeffs, d in pieces]
    upload(services, b"".join(pack_poly4d(c, d) for c, d in pieces), offset=132)
    assert hl(services, "<BBBBIB", 6, 3, 1, 0, 132, len(pieces)) == 0  # define id 3 at 132
    start_pos, _, start_yaw = target(backend)
    if not backend.drone.truth()["motors_on"]:  # a stopped planner: from the estimate
        start_pos = np.array([backend.drone.log_get(f"stateEstimate.{a}") for a in "xyz"])
        start_yaw = math.radians(backend.drone.log_get("stateEstimate.yaw"))
    assert hl(services, "<BBBBBBf", 13, 0, relative, relative_yaw, reversed_, 3, timescale) == 0
    total = sum(d for _, d in pieces) * timescale
    ms = max(1, int(sample * total * 1000))  # the setpoint of the next tick is logged
    backend.drone.advance(ms)
    shift, shift_yaw = np.zeros(3), 0.0
    if relative:
        init_pos, _, init_yaw = eval_pieces(pieces, 0.0, timescale, reversed_)
        shift = start_pos - init_pos
        if relative_yaw:
            shift_yaw = wrap(wrap(start_yaw) - wrap(init_yaw))
    pos, vel, yaw = eval_pieces(pieces, ms / 1000.0, timescale, reversed_, shift, shift_yaw)
    got_pos, got_vel, got_yaw = target(backend)
    scale = 1.0 + np.abs(pos).max()
    assert got_pos == pytest.approx(pos, abs=2e-4 * scale)
    assert got_vel == pytest.approx(vel, abs=2e-3 * (1.0 + np.abs(vel).max()))
    assert wrap(got_yaw - yaw) == pytest.approx(0.0, abs=2e-3)
    if ms > 2 * 40:  # the supervisor's 25 Hz update has seen it
        assert backend.drone.log_get("supervisor.info") & 0x0100  # high-level control active


def bezier(points, s):
    n = len(points) - 1
    return sum(math.comb(n, i) * (1 - s) ** (n - i) * s ** i * p for i, p in enumerate(points))


@settings(max_examples=20, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(start=st.tuples(*[st.integers(-2000, 2000)] * 3, st.integers(-1800, 1800)),
       segments=st.lists(st.tuples(st.integers(300, 1500), st.sampled_from([0, 1, 3, 7]),
                                   st.integers(-800, 800)), min_size=1, max_size=3),
       sample=st.floats(0.0, 1.2))
def test_that_a_compressed_trajectory_is_flown_as_the_firmware_evaluates_it(
        drone, start, segments, sample):
    backend, services = drone
    data = struct.pack("<hhhh", *start)
    # Each segment: the same storage type on every axis, control points stepping by `step`.
    plan = []
    for duration_ms, kind, step in segments:
        types = kind_code = {0: 0, 1: 1, 3: 2, 7: 3}[kind]
        header = kind_code | (types << 2) | (types << 4) | (types << 6)
        data += struct.pack("<BH", header, duration_ms)
        data += b"".join(struct.pack("<h", step * (k + 1)) for _ in range(4) for k in range(kind))
        plan.append((duration_ms / 1000.0, kind, step))
    data += bytes(3)  # a zero-duration piece ends it
    upload(services, data, offset=2048)
    assert hl(services, "<BBBBIB", 6, 4, 1, 1, 2048, 0) == 0  # define id 4, compressed
    assert hl(services, "<BBBBBBf", 13, 0, 0, 0, 0, 4, 1.0) == 0
    total = sum(d for d, _, _ in plan)
    ms = max(1, int(sample * total * 1000))
    backend.drone.advance(ms)
    t = ms / 1000.0
    prev = [start[0] / 1000, start[1] / 1000, start[2] / 1000, math.radians(start[3] / 10)]
    scales = [1000.0, 1000.0, 1000.0, 1800.0 / math.pi]
    for duration, kind, step in plan:
        ends = [[prev[a]] + [step * (k + 1) / scales[a] for k in range(kind)] for a in range(4)]
        if t < duration:
            expect = [bezier(points, t / duration) for points in ends]
            break
        t -= duration
        prev = [points[-1] for points in ends]
    else:
        expect = prev
    got_pos, _, got_yaw = target(backend)
    assert got_pos == pytest.approx(expect[:3], abs=2e-4)
    assert wrap(got_yaw - expect[3]) == pytest.approx(0.0, abs=2e-3)


def test_that_a_compressed_trajectory_refuses_a_time_scale_and_reversal_as_the_firmware(drone):
    backend, services = drone
    upload(services, struct.pack("<hhhhBH", 0, 0, 500, 0, 0, 0), offset=1024)
    assert hl(services, "<BBBBIB", 6, 5, 1, 1, 1024, 0) == 0
    assert hl(services, "<BBBBBBf", 13, 0, 0, 0, 0, 5, 2.0) == 8  # ENOEXEC
    assert hl(services, "<BBBBBBf", 13, 0, 0, 0, 1, 5, 1.0) == 8
    assert hl(services, "<BBBBIB", 6, 31, 1, 0, 0, 1) == 8  # id out of range: ENOEXEC


def test_that_memory_out_of_range_and_undefined_trajectories_are_answered_as_the_firmware(drone):
    backend, services = drone
    reply = send(services, Port.MEM, 2, struct.pack("<BI", TRAJ_MEM, 4090) + bytes(8))
    assert reply[0][-1] == 5  # EIO: past the 4 KB
    reply = send(services, Port.MEM, 1, struct.pack("<BIB", TRAJ_MEM, 132, 8))
    assert reply[0][6] == 0 and len(reply[0]) == 1 + 6 + 8  # [id, addr, status, data]
    # An undefined id: the firmware does nothing and answers 0.
    assert hl(services, "<BBBBBBf", 13, 0, 0, 0, 0, 30, 1.0) == 0
    # Pieces past the end of the memory: refused here (the firmware would read past it).
    assert hl(services, "<BBBBIB", 6, 6, 1, 0, 4000, 5) == 0
    assert hl(services, "<BBBBBBf", 13, 0, 0, 0, 0, 6, 1.0) == 22  # EINVAL


@settings(max_examples=15, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(angle=st.floats(-2 * math.pi, 2 * math.pi), r0=st.floats(0.0, 1.0),
       r_f=st.floats(0.0, 1.0), ascent=st.floats(-0.3, 0.3), duration=st.floats(1.0, 4.0),
       sideways=st.booleans(), clockwise=st.booleans())
def test_that_a_spiral_starts_where_the_drone_is_and_ends_on_its_circle(
        drone, angle, r0, r_f, ascent, duration, sideways, clockwise):
    backend, services = drone
    # Take off to 1 m; on the next examples the drone is flying already and plan_takeoff
    # refuses (1), as the firmware's: the spiral then starts from where the last one ended.
    assert hl(services, "<BBff?f", 7, 0, 1.0, 0.0, True, 0.5) in (0, 1)
    backend.drone.advance(2000)
    p0, _, yaw0 = target(backend)
    assert hl(services, "<BBBBfffff", 11, 0, sideways, clockwise, angle, r0, r_f, ascent,
              duration) == 0
    backend.drone.advance(1)
    start, _, _ = target(backend)
    speed = (r0 * abs(angle) + abs(r_f - r0) + abs(ascent)) / duration
    assert start == pytest.approx(p0, abs=2e-3 * speed + 1e-4)  # continuous: one tick of travel
    backend.drone.advance(int(duration * 1000) + 10)
    end, vel, yaw = target(backend)
    sense = 1.0 if clockwise else -1.0
    # planner.c: the centre lies r0 from the start, across the heading (sideways: along it).
    c0, s0 = math.cos(yaw0), math.sin(yaw0)
    phi_f = wrap(yaw0) - sense * angle
    if sideways:
        centre = (p0[0] + sense * r0 * c0, p0[1] + sense * r0 * s0)
        expect = (centre[0] - sense * r_f * math.cos(phi_f),
                  centre[1] - sense * r_f * math.sin(phi_f))
    else:
        centre = (p0[0] + sense * r0 * s0, p0[1] - sense * r0 * c0)
        expect = (centre[0] - sense * r_f * math.sin(phi_f),
                  centre[1] + sense * r_f * math.cos(phi_f))
    assert end[:2] == pytest.approx(expect, abs=2e-3)
    assert end[2] == pytest.approx(p0[2] + ascent, abs=2e-3)
    assert wrap(yaw - phi_f) == pytest.approx(0.0, abs=2e-3)
