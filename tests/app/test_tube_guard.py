"""The tube guard in the app stack: drones started near the edge of the tube stay inside.

The app flies the law through the Crazyflie's response model (velocity and
yaw-rate lags, compensated by the app's leads), the estimator and a MoCap
with latency, so the bare law's exact claim does not carry over as it is:
what the app stack keeps, and these tests check, is that |e| never exceeds
max(|e| when the law starts, 0.9 delta) by more than 1 % of delta
(docs/FORMULAS.md). Hypothesis draws curve, heading mode, control rate
(whole-millisecond periods), MoCap latency up to 20 ms and the start of one
drone at 0.9..0.97 delta on either side of the curve with any heading.
"""

from __future__ import annotations

import math

from app_flights import limits
from hypothesis import given, settings
from hypothesis import strategies as st
from phasebal.core import Curve, CurveSpec, LawConfig
from phasebal.swarm import AppSettings, MocapSettings, SimulatedWorld

#: What the app stack may add above max(|e| at the start of RUN, 0.9 delta), fraction of delta.
APP_MARGIN = 0.01
RUN_S = 15.0


def fly_near_edge(kind, mode, rate_hz, latency_ms, start_e, side, heading):
    """Three drones, the first one at start_e delta from its contact point; rows of RUN."""
    spec = CurveSpec("circle", 1.0, 1.0) if kind == "circle" else CurveSpec("ellipse", 1.25, 1.0)
    law = LawConfig(spec, kc=1.0, k=0.5, delta=1.0, speed=1.0, rate_hz=rate_hz, n_agents=3,
                    harmonics=1)
    curve = Curve(spec)
    starts = []
    for j in range(3):
        theta = heading + 2 * math.pi * j / 3
        c = curve.at(theta).contact
        r = start_e if j == 0 else 0.3
        starts.append((c[0] + r * math.cos(side), c[1] + r * math.sin(side), theta))
    world = SimulatedWorld(law, starts, settings=AppSettings(limits(heading_mode=mode)),
                           mocap=MocapSettings(latency_ms=latency_ms), seed=3)
    try:
        result = world.fly(RUN_S)
    finally:
        world.close()
    return [r for r in result.rows if r["state"] == "RUN"], result.rows[0]["agent"]


def assert_tube_held(rows, first_agent):
    for agent in {r["agent"] for r in rows}:
        e = [r["e"] for r in rows if r["agent"] == agent]
        bound = max(e[0], 0.9) + APP_MARGIN
        assert max(e) <= bound, f"{agent}: max |e| {max(e):.4f} m, bound {bound:.4f} m"
        assert max(e) < 1.0
    # It did start near the edge (the go-to-start leaves a few cm of error).
    assert [r["e"] for r in rows if r["agent"] == first_agent][0] > 0.85


@settings(max_examples=6, derandomize=True, deadline=None)
@given(
    kind=st.sampled_from(["circle", "ellipse"]),
    mode=st.sampled_from(["yaw", "virtual"]),
    rate_hz=st.sampled_from([50.0, 100.0, 125.0, 200.0]),
    latency_ms=st.integers(0, 20),
    start_e=st.floats(0.9, 0.97),
    side=st.floats(-math.pi, math.pi),
    heading=st.floats(-math.pi, math.pi),
)
def test_that_a_drone_started_near_the_edge_stays_in_the_tube(
    kind, mode, rate_hz, latency_ms, start_e, side, heading
):
    rows, first = fly_near_edge(kind, mode, rate_hz, latency_ms, start_e, side, heading)
    assert_tube_held(rows, first)


def test_that_the_paper_circle_with_cf1_at_the_edge_stays_in_the_tube_in_both_modes():
    # The bare law's worst case before the guard (0.95 delta, tangential), here at the
    # app's slowest rate with 20 ms of MoCap latency.
    for mode in ("yaw", "virtual"):
        rows, first = fly_near_edge("circle", mode, 50.0, 20, 0.95, -math.pi / 2 + 0.3, 0.3)
        assert_tube_held(rows, first)
