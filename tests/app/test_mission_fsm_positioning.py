"""The state machine with Lighthouse/Loco positioning and an optional ground link (ctypes).

The position verdict is position_source.c's (tests/app/test_position_source.py);
here it is an input, and the machine's use of it and of the ground-link policy
is checked, a search over input sequences included.
"""

from __future__ import annotations

import ctypes

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_mission_fsm import (
    ABORT,
    CMD_TAKEOFF,
    CONFIGURED,
    HOLD,
    RUN,
    STREAM_HOVER,
    STREAM_LAW,
    Machine,
    fsm_library,
    limits,
)

OK, HOLD_V, LOST = 0, 1, 2


@pytest.fixture(scope="module")
def lib():
    return fsm_library()
ERR_HEARTBEAT, ERR_RUN_TIME, ERR_POSITION, ERR_ALONE, NOTE_GROUND_LOST = 81, 91, 94, 95, 96
OPTIONAL = 1
ONBOARD = dict(positionError=ERR_POSITION)


def test_that_take_off_needs_the_position_ready(lib):
    m = Machine(lib)
    assert m.configure(limits(**ONBOARD)) == 0
    assert m.command(CMD_TAKEOFF, z=0.0, flying=False, positionReady=False) == (8, ERR_POSITION)
    assert m.fsm.state == CONFIGURED


def test_that_a_doubtful_position_holds_and_a_lost_one_lands_with_its_own_code(lib):
    m = Machine(lib)
    m.to_run(limits(**ONBOARD))
    assert m.step(position=OK).stream == STREAM_LAW
    assert m.step(position=HOLD_V).stream == STREAM_HOVER and m.fsm.state == RUN
    assert m.step(position=OK).stream == STREAM_LAW  # the position came back: the law again
    m.step(position=LOST)
    assert (m.fsm.state, m.fsm.lastError) == (ABORT, ERR_POSITION)


def test_that_a_value_that_is_not_a_verdict_lands(lib):
    m = Machine(lib)
    m.to_run(limits(**ONBOARD))
    m.step(position=7)
    assert (m.fsm.state, m.fsm.lastError) == (ABORT, ERR_POSITION)


def test_that_the_limits_name_a_known_policy_and_position_code(lib):
    assert lib.pbFsmCheckLimits(ctypes.byref(limits(groundLink=2))) == 71
    assert lib.pbFsmCheckLimits(ctypes.byref(limits(positionError=81))) == 71
    assert lib.pbFsmCheckLimits(ctypes.byref(limits(groundLink=OPTIONAL, **ONBOARD))) == 0


def test_that_a_required_ground_link_lands_in_run(lib):
    m = Machine(lib)
    m.to_run(limits(**ONBOARD))
    m.step(heartbeatAgeS=1.5)
    assert (m.fsm.state, m.fsm.lastError) == (ABORT, ERR_HEARTBEAT)


def test_that_an_optional_link_flies_run_on_notes_it_and_lands_at_the_run_limit(lib):
    m = Machine(lib)
    m.to_run(limits(groundLink=OPTIONAL, runLimitS=5.0, **ONBOARD))
    assert m.step(heartbeatAgeS=1.5).stream == STREAM_LAW
    assert (m.fsm.state, m.fsm.lastError) == (RUN, NOTE_GROUND_LOST)
    m.step(4.0, heartbeatAgeS=5.5)
    assert m.fsm.state == RUN
    m.step(1.1, heartbeatAgeS=6.6)  # more than 5 s in RUN
    assert (m.fsm.state, m.fsm.lastError) == (ABORT, ERR_RUN_TIME)


def test_that_an_optional_link_lands_alone_when_a_peer_is_silent_too(lib):
    m = Machine(lib)
    m.to_run(limits(groundLink=OPTIONAL, **ONBOARD))
    m.step(peerSilent=True)  # with the ground: a note the app keeps, no landing here
    assert m.fsm.state == RUN
    m.step(heartbeatAgeS=1.5, peerSilent=True)
    assert (m.fsm.state, m.fsm.lastError) == (ABORT, ERR_ALONE)


def test_that_an_optional_link_still_needs_the_ground_outside_run(lib):
    m = Machine(lib)
    assert m.configure(limits(groundLink=OPTIONAL, **ONBOARD)) == 0
    m.command(CMD_TAKEOFF, z=0.0, flying=False)
    m.step()
    m.step(0.2)
    m.command(2)  # go to start
    m.step()
    m.step(0.2)
    assert m.fsm.state == HOLD
    m.step(heartbeatAgeS=1.5)
    assert (m.fsm.state, m.fsm.lastError) == (ABORT, ERR_HEARTBEAT)


_steps = st.lists(st.tuples(st.integers(1, 800), st.sampled_from([OK, OK, OK, HOLD_V, LOST]),
                            st.booleans(), st.booleans()), min_size=1, max_size=40)


@settings(max_examples=200, deadline=None)
@given(steps=_steps, run_limit_s=st.floats(1.0, 20.0), optional=st.booleans())
def test_that_no_input_sequence_keeps_a_drone_in_run_against_the_rules(
        lib, steps, run_limit_s, optional):
    """From RUN, each step's failsafe is the first rule that applies, in the machine's order."""
    m = Machine(lib)
    m.to_run(limits(groundLink=OPTIONAL if optional else 0, runLimitS=run_limit_s, **ONBOARD))
    in_run_ms = 0
    for dt_ms, position, silent, ground_lost in steps:
        in_run_ms += dt_ms
        m.step(dt_ms / 1000.0, position=position, peerSilent=silent,
               heartbeatAgeS=1.5 if ground_lost else 0.1)
        expect = None
        if ground_lost and not optional:
            expect = ERR_HEARTBEAT
        elif ground_lost and silent:
            expect = ERR_ALONE
        elif position == LOST:
            expect = ERR_POSITION
        elif abs(in_run_ms / 1000.0 - run_limit_s) < 0.002:
            return  # float32 rounding decides a step this close to the limit
        elif in_run_ms / 1000.0 > run_limit_s:
            expect = ERR_RUN_TIME
        if expect is not None:
            assert (m.fsm.state, m.fsm.lastError) == (ABORT, expect)
            return
        assert m.fsm.state == RUN
        if ground_lost:
            assert m.fsm.lastError == NOTE_GROUND_LOST
