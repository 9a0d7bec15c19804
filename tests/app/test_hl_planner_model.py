"""The host model of the high-level planner refuses what crazyflie-firmware 2026.08 refuses.

crtp_commander_high_level.c: every take-off, land and go-to returns EBUSY while the
stabilizer blocks the commander (the supervisor does not let the drone fly); stop never
fails. planner.c: plan_takeoff returns 1 unless the planner is idle (TRAJECTORY_STATE_IDLE),
plan_land returns 1 while it lands; plan_go_to never fails. A setpoint streamed above the
high-level priority stops the planner (commanderSetSetpoint), a finished landing makes it
idle again.
"""

from __future__ import annotations

import errno

from phasebal.swarm import AppInstance

REFUSED = 1  # planner.c's refusal


def test_that_take_off_is_refused_unless_the_planner_is_idle():
    with AppInstance(11) as cf:
        cf.start()
        assert cf.hl_takeoff(0.5, 1.0) == 0
        cf.advance(200)
        assert cf.hl_takeoff(0.5, 1.0) == REFUSED  # flying a take-off
        cf.advance(1500)
        assert cf.hl_takeoff(0.8, 1.0) == REFUSED  # hovering at its end: still FLYING
        assert cf.hl_go_to(0.3, 0.0, 0.5, 0.0, 1.0) == 0  # a go-to always goes
        cf.advance(1500)
        assert cf.hl_land(0.0, 1.0) == 0
        cf.advance(200)
        assert cf.hl_takeoff(0.5, 1.0) == REFUSED  # landing
        cf.advance(1500)  # the landing finished: the planner is idle again
        assert cf.hl_takeoff(0.5, 1.0) == 0
        assert cf.hl_refusals() == 3


def test_that_a_second_land_is_refused_while_landing_but_not_after_streaming():
    with AppInstance(12) as cf:
        cf.start()
        cf.hl_takeoff(0.6, 1.0)
        cf.advance(1500)
        assert cf.hl_land(0.0, 2.0) == 0
        cf.advance(100)
        assert cf.hl_land(0.0, 2.0) == REFUSED  # the app's old double land
        assert cf.hl_go_to(0.0, 0.0, 0.6, 0.0, 1.0) == 0  # a go-to replaces the landing
        cf.advance(1200)
        cf.send_hover_setpoint(0.0, 0.0, 0.0, 0.6)  # streaming stops the planner (idle)
        cf.advance(10)
        assert cf.hl_land(0.0, 2.0) == 0
        cf.relax_priority()
        cf.advance(2500)
        assert cf.truth()["z"] < 0.02 and not cf.truth()["crashed"]
        assert cf.hl_refusals() == 1


def test_that_every_call_but_stop_is_busy_while_the_supervisor_blocks_flight():
    with AppInstance(13) as cf:
        cf.start()
        cf.hl_takeoff(0.5, 1.0)
        cf.advance(1500)
        cf.emergency_stop()  # the supervisor locks at its next update (25 Hz): crtpCommanderBlock
        cf.advance(100)
        assert cf.hl_takeoff(0.5, 1.0) == errno.EBUSY
        assert cf.hl_land(0.0, 1.0) == errno.EBUSY
        assert cf.hl_go_to(0.0, 0.0, 0.5, 0.0, 1.0) == errno.EBUSY
        assert cf.hl_stop() == 0
        assert cf.hl_refusals() == 3


def test_that_durations_are_not_checked_as_in_the_firmware():
    with AppInstance(14) as cf:
        cf.start()
        assert cf.hl_takeoff(0.5, 0.0) == 0
        cf.advance(500)
        assert cf.hl_go_to(0.0, 0.0, 0.5, 0.0, -1.0) == 0
        assert cf.hl_refusals() == 0
