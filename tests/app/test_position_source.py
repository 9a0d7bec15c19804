"""The position-source verdict (src/position_source.c) through ctypes, against an oracle.

The oracle below is the rule as docs/POSITIONING.md states it, written again in
Python; hypothesis searches sequences of firmware log values for a step where
the C verdict differs from it.
"""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from phasebal.swarm.app_instance import library_path

F = ctypes.c_float
MOCAP, LIGHTHOUSE, LOCO = 0, 1, 2
OK, HOLD, LOST = 0, 1, 2
TWR, TDOA2, TDOA3 = 1, 2, 3
WHY_NEVER, WHY_AGE, WHY_STD, WHY_HEALTH, WHY_NOT_FINITE, WHY_UNHEALTHY = 1, 2, 4, 8, 16, 32


class Limits(ctypes.Structure):
    _fields_ = [("system", ctypes.c_int32), ("timeoutMs", ctypes.c_uint32), ("stdMaxM", F),
                ("minBaseStations", ctypes.c_uint8)]


class Input(ctypes.Structure):
    _fields_ = [("nowMs", ctypes.c_uint32), ("mocapAgeS", F), ("varX", F), ("varY", F),
                ("varZ", F), ("bsActive", ctypes.c_uint16), ("lhStatus", ctypes.c_uint8),
                ("rangingState", ctypes.c_uint16), ("locoMode", ctypes.c_uint8)]


class Pos(ctypes.Structure):
    _fields_ = [("limits", Limits), ("configured", ctypes.c_bool), ("unhealthy", ctypes.c_bool),
                ("unhealthySinceMs", ctypes.c_uint32), ("verdict", ctypes.c_uint8),
                ("why", ctypes.c_uint8), ("sources", ctypes.c_uint8), ("stdM", F)]


@pytest.fixture(scope="module")
def lib():
    lib = ctypes.CDLL(str(library_path()))
    for name in ("pbPosCheckLimits", "pbPosConfigure", "pbPosStep"):
        getattr(lib, name).restype = ctypes.c_int32
    lib.pbPosTakeoffOk.restype = ctypes.c_bool
    lib.pbPosBitCount.restype = ctypes.c_uint8
    return lib


def configured(lib, system=LIGHTHOUSE, timeout_ms=500, std_max=0.1, min_bs=2) -> Pos:
    pos = Pos()
    lim = Limits(system, timeout_ms, std_max, min_bs)
    assert lib.pbPosConfigure(ctypes.byref(pos), ctypes.byref(lim)) == 0
    return pos


def step(lib, pos: Pos, now_ms: int, var=1e-6, bs=0b11, status=2, ranging=0, mode=0,
         mocap_age=-1.0) -> int:
    vx, vy, vz = var if isinstance(var, tuple) else (var, var, var)
    inp = Input(now_ms & 0xFFFFFFFF, mocap_age, vx, vy, vz, bs, status, ranging, mode)
    verdict = lib.pbPosStep(ctypes.byref(pos), ctypes.byref(inp))
    assert verdict == pos.verdict
    return verdict


def test_that_limits_are_checked_field_by_field(lib):
    def check(*args):
        return lib.pbPosCheckLimits(ctypes.byref(Limits(*args)))

    assert check(LIGHTHOUSE, 500, 0.1, 2) == 0
    assert check(MOCAP, 300, 0.0, 0) == 0  # std and base stations unused with MoCap
    assert check(3, 500, 0.1, 2) == 1
    assert check(LOCO, 0, 0.1, 0) == 2
    assert check(LOCO, 60001, 0.1, 0) == 2
    for bad in (0.0, -0.1, math.nan, math.inf, 10.5):
        assert check(LOCO, 500, bad, 0) == 3, bad
    assert check(LIGHTHOUSE, 500, 0.1, 0) == 4
    assert check(LIGHTHOUSE, 500, 0.1, 17) == 4
    assert check(LOCO, 500, 0.1, 0) == 0  # base stations are Lighthouse's only
    pos = Pos()
    assert lib.pbPosConfigure(ctypes.byref(pos), ctypes.byref(Limits(LOCO, 0, 0.1, 0))) == 2
    assert not pos.configured


def test_that_an_unconfigured_source_is_lost(lib):
    pos = Pos()
    lib.pbPosInit(ctypes.byref(pos))
    assert step(lib, pos, 10, mocap_age=0.01) == LOST and pos.why == WHY_NEVER
    assert not lib.pbPosTakeoffOk(ctypes.byref(pos))


def test_that_mocap_follows_the_pose_age_exactly(lib):
    pos = configured(lib, MOCAP, timeout_ms=300)
    assert step(lib, pos, 0, mocap_age=-1.0) == LOST and pos.why == WHY_NEVER
    assert step(lib, pos, 1, mocap_age=0.0) == OK and lib.pbPosTakeoffOk(ctypes.byref(pos))
    assert step(lib, pos, 2, mocap_age=0.3) == OK
    assert step(lib, pos, 3, mocap_age=0.31) == HOLD and pos.why == WHY_AGE
    assert not lib.pbPosTakeoffOk(ctypes.byref(pos))
    assert step(lib, pos, 4, mocap_age=0.6) == HOLD
    assert step(lib, pos, 5, mocap_age=0.61) == LOST
    assert step(lib, pos, 6, mocap_age=math.nan) == LOST
    # The variance plays no part with MoCap.
    assert step(lib, pos, 7, mocap_age=0.01, var=50.0) == OK


def test_that_the_estimator_std_holds_then_lands(lib):
    pos = configured(lib, LIGHTHOUSE, std_max=0.1)
    assert step(lib, pos, 0, var=0.05 ** 2) == OK and lib.pbPosTakeoffOk(ctypes.byref(pos))
    assert pos.stdM == pytest.approx(0.05)
    assert step(lib, pos, 1, var=0.051 ** 2) == OK
    assert not lib.pbPosTakeoffOk(ctypes.byref(pos))  # take-off needs half the hold bound
    assert step(lib, pos, 2, var=(1e-6, 0.11 ** 2, 1e-6)) == HOLD and pos.why == WHY_STD
    assert step(lib, pos, 3, var=(1e-6, 1e-6, 0.21 ** 2)) == LOST  # z counts too
    for bad in (math.nan, math.inf, -1e-3):
        assert step(lib, pos, 4, var=(1e-6, bad, 1e-6)) == LOST
        assert pos.why & WHY_NOT_FINITE and math.isnan(pos.stdM)


def test_that_lighthouse_health_needs_status_2_and_enough_active_base_stations(lib):
    pos = configured(lib, LIGHTHOUSE, timeout_ms=500, min_bs=2)
    assert step(lib, pos, 1000, bs=0b1001) == OK and pos.sources == 2
    assert step(lib, pos, 1001, bs=0b1000) == OK and pos.why == WHY_UNHEALTHY
    assert not lib.pbPosTakeoffOk(ctypes.byref(pos))  # bad health now: no take-off
    assert step(lib, pos, 1501, bs=0b1000) == OK  # 500 ms bad: not more than the timeout
    assert step(lib, pos, 1502, bs=0b1000) == HOLD and pos.why & WHY_HEALTH
    assert step(lib, pos, 1800, bs=0b1111, status=1) == HOLD  # status 1: data missing
    assert step(lib, pos, 2002, bs=0b1111, status=1) == LOST
    assert step(lib, pos, 2003, bs=0b1111) == OK and pos.sources == 4  # healthy again


def test_that_loco_twr_counts_anchors_and_tdoa_has_only_the_variance(lib):
    pos = configured(lib, LOCO, timeout_ms=500)
    assert step(lib, pos, 0, mode=TWR, ranging=0b1111) == OK and pos.sources == 4
    assert step(lib, pos, 10, mode=TWR, ranging=0b0111) == OK
    assert step(lib, pos, 511, mode=TWR, ranging=0b0111) == HOLD
    assert step(lib, pos, 1011, mode=TWR, ranging=0b0111) == LOST
    for mode in (TDOA2, TDOA3):
        pos = configured(lib, LOCO, timeout_ms=500)
        assert step(lib, pos, 0, mode=mode, ranging=0) == OK
        assert step(lib, pos, 5000, mode=mode, ranging=0, var=0.15 ** 2) == HOLD
        assert pos.why == WHY_STD
    pos = configured(lib, LOCO, timeout_ms=500)
    assert step(lib, pos, 0, mode=0) == OK and pos.why == WHY_UNHEALTHY  # not ranging yet
    assert step(lib, pos, 1001, mode=0) == LOST


def test_that_health_timing_survives_the_tick_wrap(lib):
    pos = configured(lib, LIGHTHOUSE, timeout_ms=500)
    start = 2 ** 32 - 200
    assert step(lib, pos, start, bs=0) == OK
    assert step(lib, pos, start + 500, bs=0) == OK
    assert step(lib, pos, start + 501, bs=0) == HOLD
    assert step(lib, pos, start + 1001, bs=0) == LOST


def test_that_the_bit_count_counts_every_set_bit(lib):
    for m in (0, 1, 0b1011, 0xFFFF, 0x8001):
        assert lib.pbPosBitCount(m) == bin(m).count("1")


# --- the oracle -------------------------------------------------------------------------------


def oracle(system, timeout_ms, std_max, min_bs, inputs):
    """Verdicts of a sequence of (dt_ms, var, bs, status, ranging, mode) steps (onboard systems)."""
    out, bad_since = [], None
    now = 0
    for dt, var, bs, status, ranging, mode in inputs:
        now += dt
        if system == LIGHTHOUSE:
            healthy = status == 2 and bin(bs).count("1") >= min_bs
        elif mode == TWR:
            healthy = bin(ranging).count("1") >= 4
        else:
            healthy = mode in (TDOA2, TDOA3)
        if healthy:
            bad_since = None
        elif bad_since is None:
            bad_since = now
        verdict = OK
        if bad_since is not None and now - bad_since > timeout_ms:
            verdict = LOST if now - bad_since > 2 * timeout_ms else HOLD
        # In float32, as the drone computes it.
        std = np.sqrt(max(np.float32(v) for v in var))
        limit = np.float32(std_max)
        if std > limit:
            verdict = max(verdict, LOST if std > np.float32(2) * limit else HOLD)
        out.append(verdict)
    return out


_var = st.floats(0.0, 0.2, allow_nan=False)
_steps = st.lists(
    st.tuples(st.integers(1, 400), st.tuples(_var, _var, _var), st.integers(0, 0xFFFF),
              st.sampled_from([0, 1, 2]), st.integers(0, 0xFF), st.sampled_from([0, 1, 2, 3])),
    min_size=1, max_size=40)


@settings(max_examples=300, deadline=None)
@given(system=st.sampled_from([LIGHTHOUSE, LOCO]), timeout_ms=st.integers(1, 2000),
       std_max=st.floats(0.01, 0.4), min_bs=st.integers(1, 16), inputs=_steps)
def test_that_no_sequence_of_readings_makes_the_c_verdict_differ_from_the_rule(
        lib, system, timeout_ms, std_max, min_bs, inputs):
    pos = configured(lib, system, timeout_ms, std_max, min_bs)
    got, now = [], 0
    for dt, var, bs, status, ranging, mode in inputs:
        now += dt
        got.append(step(lib, pos, now, var=var, bs=bs, status=status, ranging=ranging, mode=mode))
    assert got == oracle(system, timeout_ms, std_max, min_bs, inputs)
