"""The supervisor of a virtual drone follows the firmware's rules (supervisor.c), packet by packet.

Crash = a tumble while flying, not a hard touchdown; recovery once upright;
locks from an emergency stop, its watchdog, ``stabilizer.stop`` and a stale
setpoint in flight; auto-arming after a landing.
"""

from __future__ import annotations

import math
import struct

import pytest
from phasebal.sitl import firmware_toc
from phasebal.sitl.app_backend import AppBackend
from phasebal.sitl.crtp import CrtpPacket, Port
from phasebal.sitl.crtp_services import CrtpServices
from phasebal.swarm import AppInstance

CLIENT = ("127.0.0.1", 40002)


@pytest.fixture
def drone():
    cf = AppInstance(radio_id=9)
    cf.start()
    backend = AppBackend(cf, "cf9")
    yield backend, CrtpServices(backend, "cf9")
    cf.close()


def send(services, port, channel, data):
    return [d for d, _ in services.handle_datagram(CrtpPacket(port, channel, data).to_datagram(),
                                                   CLIENT, 0.0)]


def takeoff(services, height=1.0, duration=1.0) -> int:
    return send(services, Port.SETPOINT_HL, 0, struct.pack("<BBff?f", 7, 0, height, 0.0, True,
                                                          duration))[0][-1]


def state(backend) -> str:
    return backend.drone.supervisor_state


def test_that_motors_cut_in_the_air_make_a_fall_not_a_crash_and_the_drone_flies_again(drone):
    backend, services = drone
    assert takeoff(services) == 0
    backend.drone.advance(3000)
    assert state(backend) == "Flying"
    send(services, Port.COMMANDER_GENERIC, 0, bytes([0]))  # stop setpoint: motors off at 1 m
    send(services, Port.COMMANDER_GENERIC, 1, struct.pack("<BI", 0, 0))  # notify-stop
    backend.drone.advance(1000)
    truth = backend.drone.truth()
    assert truth["z"] == 0.0 and not truth["motors_on"] and not truth["crashed"]
    backend.drone.advance(6000)  # 2 s to call it landed, 3 s landing timeout, re-arming
    assert state(backend) == "Ready to fly"
    assert not backend.supervisor_bitfield() & 0x00A0  # neither tumbled nor crashed
    assert takeoff(services, 0.5) == 0
    backend.drone.advance(2500)
    assert backend.drone.truth()["z"] == pytest.approx(0.5, abs=0.12)


def test_that_a_tumble_in_flight_is_a_crash_recovered_only_once_upright(drone):
    backend, services = drone
    assert takeoff(services) == 0
    backend.drone.advance(2000)
    backend.drone.set_upside_down(True)
    backend.drone.advance(300)  # upside down for more than 0.1 s
    assert state(backend) == "Crashed" and backend.drone.truth()["crashed"]
    assert not backend.drone.truth()["motors_on"]
    bits = backend.supervisor_bitfield()
    assert bits & 0x0020 and bits & 0x0080  # tumbled, crashed
    assert takeoff(services) == 16  # EBUSY: the supervisor does not let it fly
    reply = send(services, Port.SUPERVISOR, 1, bytes([2]))  # crash recovery
    assert reply[0][1:] == bytes([0x82, 0, 0])  # refused: still tumbled, still crashed
    backend.drone.set_upside_down(False)
    backend.drone.advance(1000)
    reply = send(services, Port.SUPERVISOR, 1, bytes([2]))
    assert reply[0][1:] == bytes([0x82, 1, 1])  # recovered
    backend.drone.advance(500)
    # Ready to fly again (the supervisor calls it flying for 2 s after the motors last ran).
    assert state(backend) in ("Ready to fly", "Flying") and takeoff(services, 0.5) == 0
    backend.drone.advance(2500)
    assert backend.drone.truth()["z"] == pytest.approx(0.5, abs=0.12)


def test_that_a_tumble_on_the_ground_blocks_arming_but_is_no_crash(drone):
    backend, services = drone
    backend.drone.set_upside_down(True)
    backend.drone.advance(300)
    assert state(backend) == "Pre-flight checks not passed"
    assert not backend.drone.truth()["crashed"] and takeoff(services) == 16
    reply = send(services, Port.SUPERVISOR, 1, bytes([1, 1]))  # arming request
    assert reply[0][1:] == bytes([0x81, 0, 0])  # refused, not armed
    backend.drone.set_upside_down(False)
    backend.drone.advance(300)
    assert state(backend) == "Ready to fly"


@pytest.mark.parametrize("how", ["supervisor", "watchdog", "param", "stale setpoint"])
def test_that_each_emergency_locks_the_drone_until_reboot(drone, how):
    backend, services = drone
    assert takeoff(services) == 0
    backend.drone.advance(2000)
    if how == "supervisor":
        send(services, Port.SUPERVISOR, 1, bytes([3]))
        backend.drone.advance(100)
    elif how == "watchdog":
        send(services, Port.SUPERVISOR, 1, bytes([4]))  # arms the watchdog
        backend.drone.advance(900)
        assert state(backend) == "Flying"
        backend.drone.advance(300)  # no notification for over 1 s
    elif how == "param":
        index = firmware_toc.load().param_index("stabilizer.stop")
        send(services, Port.PARAM, 2, struct.pack("<HB", index, 1))
        backend.drone.advance(100)
    else:  # a hover stream that stops: level out at 0.5 s, lock at 2 s
        send(services, Port.COMMANDER_GENERIC, 0, struct.pack("<Bffff", 10, 0, 0, 0, 1.0))
        backend.drone.advance(700)
        assert state(backend) == "Warning, level out"
        backend.drone.advance(1500)
    assert state(backend) == "Locked" and backend.supervisor_bitfield() & 0x0040
    backend.drone.advance(5000)
    assert state(backend) == "Locked" and takeoff(services) == 16
    reply = send(services, Port.SUPERVISOR, 1, bytes([1, 1]))
    assert reply[0][1:3] == bytes([0x81, 0])  # arming refused while locked


def test_that_a_disarmed_drone_rearms_itself_as_the_firmware_does(drone):
    backend, services = drone
    reply = send(services, Port.SUPERVISOR, 1, bytes([1, 0]))  # disarm
    assert reply[0][1:] == bytes([0x81, 1, 0])
    backend.drone.advance(200)
    # Auto-arming (CONFIG_MOTORS_REQUIRE_ARMING unset on a Crazyflie 2.1): armed again.
    assert state(backend) == "Ready to fly" and backend.supervisor_bitfield() & 0x0006 == 0x0006


def test_that_every_setpoint_cflib_sends_is_carried_out(drone):
    """Full state, z-distance, manual and RPYT setpoints move the model as their fields say."""
    from cflib.utils.encoding import compress_quaternion

    backend, services = drone
    d = backend.drone
    full = struct.pack("<BhhhhhhhhhIhhh", 6, 300, -200, 800, 0, 0, 0, 0, 0, 0,
                       compress_quaternion([0.0, 0.0, 0.3826834, 0.9238795]), 0, 0, 0)
    for _ in range(300):  # cflib's send_full_state_setpoint, streamed at 100 Hz
        send(services, Port.COMMANDER_GENERIC, 0, full)
        d.advance(10)
    t = d.truth()
    assert (t["x"], t["y"], t["z"]) == pytest.approx((0.3, -0.2, 0.8), abs=0.03)
    assert t["yaw"] == pytest.approx(0.785, abs=0.03)  # the quaternion's 45 deg yaw
    for _ in range(100):  # z-distance with 5 deg of nose-down pitch (legacy sign: -5)
        send(services, Port.COMMANDER_GENERIC, 0, struct.pack("<Bffff", 9, 0.0, -5.0, 0.0, 1.2))
        d.advance(10)
    t2 = d.truth()
    assert t2["z"] == pytest.approx(1.2, abs=0.05)
    heading = (math.cos(t["yaw"]), math.sin(t["yaw"]))
    moved = (t2["x"] - t["x"]) * heading[0] + (t2["y"] - t["y"]) * heading[1]
    assert moved > 0.3  # forward, along the 45 deg heading
    for _ in range(50):  # manual control with thrust below hover: it sinks
        send(services, Port.COMMANDER_GENERIC, 0, struct.pack("<BfffHB", 11, 0, 0, 0, 30000, 0))
        d.advance(10)
    assert d.truth()["vz"] < -0.1 and d.truth()["motors_on"]
    send(services, Port.COMMANDER_GENERIC, 0, bytes([42]))  # an unknown type: null setpoint
    d.advance(20)
    assert not d.truth()["motors_on"]


def test_that_localization_requests_without_a_deck_are_answered_as_the_firmware(drone):
    _, services = drone
    lpp = send(services, Port.LOCALIZATION, 1, bytes([2, 5, 1, 2, 3]))
    assert lpp[0][1:] == bytes([2, 5, 0])  # no Loco deck: not sent
    persist = send(services, Port.LOCALIZATION, 1, bytes([11]) + struct.pack("<HH", 3, 3))
    assert persist[0][1:] == bytes([11, 1])
