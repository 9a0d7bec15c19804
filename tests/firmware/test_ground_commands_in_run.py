"""What reaches a drone in RUN, when the app streams its setpoints at priority EXTRX (3).

firmware/app_phasebal/README.md ("Your tools during RUN"): the ground's own
setpoints (cflib hover / MotionCommander / cfclient's joystick, priority CRTP 2)
and high-level commands (land, go-to, take-off: the planner, priority 1, which
every app setpoint stops) are rejected; the emergency stop and the app's own abort
(PB_CMD_ABORT, or the param phasebal.abort) still work. Checked in the host model
of the firmware's commander (host_commander.c), with the app's own sources flying.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "app"))
from app_flights import fly_to_run, make_world
from phasebal.protocol import Command

PRIORITY_EXTRX = 3
HEIGHT_TOLERANCE_M = 0.1


def _height(world, k):
    return world.drones[k].truth()["z"]


def test_that_the_grounds_setpoints_and_high_level_commands_are_rejected_in_run():
    world = make_world("circle", "virtual")
    try:
        fly_to_run(world)
        height = world.settings.limits.height
        # cflib's send_hover_setpoint every 20 ms for 1 s, commanding a descent to 0.2 m.
        for _ in range(50):
            world.drones[0].send_hover_setpoint(0.0, 0.0, 0.0, 0.2)
            world.advance(20)
        truth = world.drones[0].truth()
        assert world.states()[0] == "RUN"
        assert truth["priority"] == PRIORITY_EXTRX
        assert abs(truth["z"] - height) < HEIGHT_TOLERANCE_M, truth["z"]
        # High-level land and go-to: the planner accepts them, the next app setpoint stops it.
        world.drones[1].hl_land(0.0, 1.0)
        world.drones[2].hl_go_to(0.0, 0.0, 0.3, 0.0, 1.0)
        world.advance(1500)
        assert world.states() == ["RUN"] * 3
        for k in (1, 2):
            assert abs(_height(world, k) - height) < HEIGHT_TOLERANCE_M, (k, _height(world, k))
            assert world.drones[k].truth()["priority"] == PRIORITY_EXTRX
    finally:
        world.close()


def test_that_the_emergency_stop_and_the_apps_abort_still_work_in_run():
    world = make_world("circle", "virtual")
    try:
        fly_to_run(world)
        world.drones[0].emergency_stop()
        world.advance(50)
        assert not world.drones[0].truth()["motors_on"] and world.drones[0].truth()["locked"]
        world.drones[1].param_set("phasebal.abort", 1)  # the param fallback
        world.command(Command.ABORT, 2)  # the app channel command
        world.advance(200)
        assert world.states()[1:] == ["ABORT", "ABORT"], world.states()
        assert world.drones[1].log_get("phasebal.lastErr") == 85  # abort
        assert world.wait_for(lambda s: s[1] == s[2] == "IDLE", 10.0), world.states()
        for k in (1, 2):
            assert _height(world, k) < 0.05, (k, _height(world, k))
        # The stopped drone stayed down although its app never stopped streaming.
        assert _height(world, 0) < 0.05 and not world.drones[0].truth()["motors_on"]
    finally:
        world.close()
