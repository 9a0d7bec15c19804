"""The paper's two missions flown end to end by the app in the swarm simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from app_flights import make_world
from phasebal.swarm import gap_error

RUN_S = 40.0
#: Final gap error bound (rad), every mission and heading mode. (In yaw mode
#: on the ellipse, the yaw-rate lag of the response model (0.1 s) against a
#: turn rate that varies along the curve left 0.05 rad until the app's
#: yaw-rate lead, phasebal.yawLag; now all end below 0.004 rad.)
GAP_BOUND = {
    ("circle", "yaw"): 0.02,
    ("circle", "virtual"): 0.02,
    ("ellipse", "yaw"): 0.02,
    ("ellipse", "virtual"): 0.02,
}


def fly(mission: str, mode: str, loss: float, seed: int = 1):
    world = make_world(mission, mode, loss, seed=seed)
    try:
        result = world.fly(RUN_S)
    finally:
        world.close()
    run = [r for r in result.rows if r["state"] == "RUN"]
    last_t = max(r["t"] for r in run)
    final = {r["agent"]: r["psi"] for r in run if r["t"] == last_t}
    max_e = max(r["e"] for r in run)
    return result, gap_error(list(final.values())), max_e


@pytest.mark.parametrize("mission", ["circle", "ellipse"])
@pytest.mark.parametrize("mode", ["yaw", "virtual"])
def test_that_the_paper_mission_ends_equally_spaced_and_bounded(mission, mode):
    result, gap, max_e = fly(mission, mode, 0.0)
    assert gap < GAP_BOUND[mission, mode], f"final gap error {gap:.4f} rad"
    assert max_e < 0.6, f"max |e| {max_e:.3f} m (delta 1 m)"
    states = [r["state"] for r in result.rows]
    for s in ("TAKEOFF", "GOTO_START", "HOLD", "RUN", "LANDING"):
        assert s in states
    assert states[-1] == "IDLE"
    final_z = [r["z"] for r in result.rows[-3:]]
    assert max(final_z) < 0.05, "every drone landed"


@pytest.mark.parametrize("mission", ["circle", "ellipse"])
@pytest.mark.parametrize("mode", ["yaw", "virtual"])
def test_that_the_swarm_still_balances_with_30_percent_beacon_loss(mission, mode):
    _, gap, max_e = fly(mission, mode, 0.3, seed=2)
    assert gap < GAP_BOUND[mission, mode], f"final gap error {gap:.4f} rad"
    assert max_e < 0.6


def test_that_a_flight_is_deterministic_under_its_seed():
    a, gap_a, _ = fly("circle", "yaw", 0.1, seed=5)
    b, gap_b, _ = fly("circle", "yaw", 0.1, seed=5)
    assert gap_a == gap_b
    xa = np.array([r["x"] for r in a.rows])
    xb = np.array([r["x"] for r in b.rows])
    assert np.array_equal(xa, xb)


def test_that_steady_turn_rate_on_the_circle_is_v_over_r():
    result, _, _ = fly("circle", "virtual", 0.0)
    run = [r for r in result.rows if r["state"] == "RUN" and r["t"] > result.run_window[1] - 5.0]
    u = np.array([r["u"] for r in run])
    assert abs(float(np.mean(u)) - 1.0) < 0.05
    assert math.isfinite(float(np.max(np.abs(u))))
