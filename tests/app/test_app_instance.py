"""One app instance (what a virtual Crazyflie's CRTP services drive) and the host registries."""

from __future__ import annotations

import struct

from phasebal.swarm import AppInstance
from phasebal.swarm.app_instance import MODE_ABS, MODE_VELOCITY, Setpoint

REQUIRED_PARAMS = [
    "stabilizer.estimator",
    "stabilizer.controller",
    "kalman.resetEstimation",
    "locSrv.extPosStdDev",
    "locSrv.extQuatStdDev",
    "phasebal.status",
    "phasebal.abort",
]
REQUIRED_LOGS = [
    "stateEstimate.x",
    "stateEstimate.y",
    "stateEstimate.z",
    "stateEstimate.vx",
    "stateEstimate.vy",
    "stateEstimate.vz",
    "stateEstimate.yaw",
    "pm.vbat",
    "supervisor.info",
    "locSrvZ.tick",
    "phasebal.psi",
    "phasebal.u",
    "phasebal.e",
    "phasebal.state",
    "phasebal.npeers",
]


def test_that_the_registries_hold_what_a_mission_uses_within_24_characters():
    with AppInstance(7) as cf:
        params = [e.full_name for e in cf.params]
        logs = [e.full_name for e in cf.logs]
        assert set(REQUIRED_PARAMS) <= set(params)
        assert set(REQUIRED_LOGS) <= set(logs)
        for e in cf.params + cf.logs:
            assert len(e.group) + len(e.name) <= 24, e.full_name
        status = next(e for e in cf.params if e.full_name == "phasebal.status")
        assert status.read_only and status.size == 4


def test_that_params_and_logs_read_and_write_as_bytes():
    with AppInstance(3) as cf:
        cf.param_write("locSrv.extQuatStdDev", struct.pack("<f", 8e-3))
        assert abs(struct.unpack("<f", cf.param_read("locSrv.extQuatStdDev"))[0] - 8e-3) < 1e-9
        cf.param_set("stabilizer.controller", 1)
        assert cf.param_get("stabilizer.controller") == 1
        assert len(cf.log_read("stateEstimate.x")) == 4 and len(cf.log_read("supervisor.info")) == 2


def test_that_an_external_pose_reaches_the_estimator_and_the_pose_tick():
    with AppInstance(4, boot_tick=5000) as cf:
        cf.start()
        cf.advance(10)
        cf.send_extpose(0.5, -0.25, 0.0, 0.0, 0.0, 0.0, 1.0)
        cf.advance(1)
        assert abs(cf.log_get("stateEstimate.x") - 0.5) < 1e-6
        assert cf.log_get("locSrvZ.tick") == (cf.tick - 1) & 0xFFFF


def test_that_hl_takeoff_hover_setpoints_and_landing_fly_the_model():
    with AppInstance(5) as cf:
        cf.start()
        assert cf.hl_takeoff(0.5, 2.0) == 0
        cf.advance(3000)
        assert abs(cf.truth()["z"] - 0.5) < 0.02
        for _ in range(100):
            cf.send_hover_setpoint(0.5, 0.0, 0.0, 0.5)
            cf.advance(10)
        assert abs(cf.truth()["vx"] - 0.5) < 0.05
        sp = Setpoint()
        sp.mode.x = sp.mode.y = MODE_VELOCITY
        sp.mode.z = MODE_ABS
        sp.position.z = 0.5
        cf.send_setpoint(sp)
        assert cf.hl_land(0.0, 2.0) == 0
        cf._lib.commanderRelaxPriority()  # the safe order: land first, relax last
        cf.advance(3000)
        t = cf.truth()
        assert t["z"] < 0.02 and not t["motors_on"] and not t["crashed"]


def test_that_relaxing_priority_before_landing_drops_the_drone():
    with AppInstance(6) as cf:
        cf.start()
        cf.hl_takeoff(1.0, 2.0)
        cf.advance(3000)
        cf.send_hover_setpoint(0.0, 0.0, 0.0, 1.0)
        cf.advance(5)
        # The hand-over trap (docs/FIRMWARE_FACTS.md): the planner stopped, motors off.
        cf._lib.commanderRelaxPriority()
        cf.advance(1000)
        t = cf.truth()
        # It fell: the motors are off and it is on the floor. The firmware calls a crash
        # only from a tumble, and a drone falling flat lands upright: not crashed.
        assert t["z"] == 0.0 and not t["motors_on"] and not t["crashed"]


def test_that_the_watchdog_locks_the_motors_after_2_s_without_setpoints():
    with AppInstance(8) as cf:
        cf.start()
        cf.hl_takeoff(0.5, 1.0)
        cf.advance(1500)
        cf.send_hover_setpoint(0.0, 0.0, 0.0, 0.5)
        cf.advance(2100)
        assert cf.truth()["locked"]


def test_that_app_channel_packets_flow_both_ways_and_the_console_speaks():
    from phasebal.protocol import Sender, decode

    with AppInstance(9) as cf:
        cf.start()
        cf.advance(10)
        assert "PHASEBAL" in cf.console()
        assert cf.appchannel_send(Sender().hello())
        cf.advance(50)
        reply = decode(cf.appchannel_receive()[0])
        assert reply.name == "PB_HELLO" and reply["role"] == 2


def test_that_emergency_stop_and_arming_reach_the_supervisor():
    with AppInstance(10) as cf:
        cf.start()
        assert cf.arming_request(True)
        cf.hl_takeoff(0.5, 1.0)
        cf.advance(1500)
        cf.emergency_stop()
        cf.advance(500)
        t = cf.truth()
        assert t["locked"] and not t["motors_on"]
        assert cf.log_get("supervisor.info") & 0x0040
        assert not cf.arming_request(True)
