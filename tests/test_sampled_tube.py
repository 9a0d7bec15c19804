"""The tube holds in the sampled loop that flies: a search for counterexamples.

docs/FORMULAS.md ("The sampled loop near the boundary") claims: for every
configuration the C core accepts and every start it accepts, with the law
sampled at its rate, held between samples, saturated at u_max and given
poses up to 25 ms old, |e| stays at most max(|e(0)|, 0.9 delta) over the
whole run (between samples too) on a circle, and at most 0.2 % of delta more
on an ellipse. Hypothesis draws curves (circles, ellipses b/a 0.3..3, either
direction), tube widths, gains up to their limits, speeds and rates over the
supported range, latencies 0..25 ms, swarms of 1 to 50 and starts at 0.9 to
0.995 delta on both sides of the curve with any heading, and checks the
claim on a record of 200 rows per second; three-agent swarms must still
balance. Explicit cases are the ones that broke the law before the guard.

Runs deterministically (derandomize, fixed example counts): about a minute.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from phasebal import core
from phasebal.core import Curve, CurveSpec, LawConfig, law_limits, tube_allowance
from phasebal.sim import AgentStart, simulate

#: m per m of coordinate: float rounding of |e| in the C core (positions of a few m).
FLOAT_TOLERANCE = 3e-6
#: Rows recorded per second of flight, whatever the control rate (at most 100 per period).
RECORD_RATE_HZ = 200.0
MAX_SUBSTEPS = 100

PROPERTY = settings(
    max_examples=300,
    derandomize=True,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)


def gap_error(psi):
    s = np.sort(np.mod(psi, 2 * math.pi))
    gaps = np.diff(np.r_[s, s[0] + 2 * math.pi])
    return float(np.max(np.abs(gaps - 2 * math.pi / len(psi))))


def _log_uniform(lo: float, hi: float) -> st.SearchStrategy[float]:
    return st.floats(math.log(lo), math.log(hi)).map(math.exp)


@st.composite
def curves(draw) -> CurveSpec:
    """Circles and ellipses b/a 0.3..3 of 0.5..4 m, anywhere, either way round."""
    a = draw(_log_uniform(0.5, 4.0))
    kind = draw(st.sampled_from(["circle", "ellipse"]))
    b = a if kind == "circle" else a * draw(_log_uniform(0.3, 3.0))
    return CurveSpec(
        kind,
        a,
        b,
        center=(draw(st.floats(-2.0, 2.0)), draw(st.floats(-2.0, 2.0))),
        rotation=draw(st.floats(-math.pi, math.pi)),
        direction=draw(st.sampled_from(["ccw", "cw"])),
    )


@st.composite
def laws(draw, n_agents: int, rate_max: float = core.RATE_MAX_HZ) -> LawConfig:
    """A configuration the C core accepts: gains up to their limits, any supported rate."""
    spec = draw(curves())
    delta = draw(st.floats(0.2, 1.2)) * min(spec.a, spec.b)
    probe = LawConfig(spec, kc=delta, k=0.0, delta=delta, speed=1.0, rate_hz=50.0,
                      n_agents=n_agents)
    speed_max = law_limits(probe).speed_max
    speed = draw(st.floats(0.05, 0.999)) * speed_max  # the limit itself may round past
    rate_min = law_limits(LawConfig(spec, kc=delta, k=0.0, delta=delta, speed=speed,
                                    rate_hz=50.0, n_agents=n_agents)).rate_min_hz
    rate_lo = max(core.RATE_MIN_HZ, 1.001 * rate_min)
    if rate_lo >= rate_max:
        rate_lo = 0.5 * rate_max
    rate = draw(_log_uniform(rate_lo, rate_max))
    return LawConfig(
        spec,
        kc=delta * draw(_log_uniform(0.05, core.KC_MAX_PER_DELTA)),
        k=draw(st.floats(-core.K_MAX, core.K_MAX)),
        delta=delta,
        speed=speed,
        rate_hz=rate,
        n_agents=n_agents,
        harmonics=draw(st.sampled_from(["splay", 1])),
    )


@st.composite
def near_edge_starts(draw, config: LawConfig) -> list[AgentStart]:
    """Every agent at 0.9..0.995 delta from the contact point of any heading, in any direction.

    Headings at least 0.2 rad apart: agents with the same heading and offset
    are one agent (their coupling is zero, and stays zero).
    """
    curve = Curve(config.curve)
    out = []
    theta = draw(st.floats(-math.pi, math.pi))
    for i in range(config.n_agents):
        theta += draw(st.floats(0.2, 1.5)) if i else 0.0
        c = curve.at(theta).contact
        r = draw(st.floats(0.9, 0.995)) * config.delta
        side = draw(st.floats(-math.pi, math.pi))
        out.append(AgentStart(f"a{i}", c[0] + r * math.cos(side), c[1] + r * math.sin(side), theta))
    return out


def fly(config: LawConfig, agents, duration_s: float, latency_s: float):
    """Simulate, recorded densely; returns (result, initial |e| per agent)."""
    law = core.Law(config)
    e0 = np.array([law.tube_error((a.x, a.y, a.theta)) for a in agents])
    substeps = min(MAX_SUBSTEPS, max(1, math.ceil(RECORD_RATE_HZ / config.rate_hz)))
    return simulate(config, agents, duration_s, latency_s=latency_s, substeps=substeps), e0


def assert_tube_held(config: LawConfig, result, e0) -> None:
    """The claim: |e| <= max(|e(0)|, 0.9 delta) + the ellipse's allowance, and < delta."""
    scale = 1.0 + max(abs(config.curve.center[0]), abs(config.curve.center[1])) + max(
        config.curve.a, config.curve.b
    )
    bound = (
        np.maximum(e0, core.GUARD_LEVEL * config.delta)
        + tube_allowance(config)
        + FLOAT_TOLERANCE * scale
    )
    worst = result.e.max(axis=0)
    over = worst - bound
    k = int(np.argmax(over))
    assert over[k] <= 0.0, (
        f"agent {k}: max |e| {worst[k]:.6g} m > bound {bound[k]:.6g} m "
        f"(start {e0[k]:.6g} m, delta {config.delta:.6g} m)"
    )
    assert worst.max() < config.delta


@st.composite
def flights(draw, n_min: int, n_max: int, rate_max: float = core.RATE_MAX_HZ):
    n = draw(st.integers(n_min, n_max))
    config = draw(laws(n, rate_max))
    agents = draw(near_edge_starts(config))
    latency = draw(st.floats(0.0, core.LATENCY_MAX_S))
    return config, agents, latency


@PROPERTY
@given(flights(1, 7))
def test_that_no_accepted_start_near_the_edge_leaves_the_tube(flight):
    config, agents, latency = flight
    event(f"{config.curve.kind}, {'fast' if config.rate_hz >= 50 else 'slow'} loop, "
          f"{'late' if latency > 0.01 else 'prompt'} pose")
    result, e0 = fly(config, agents, 8.0, latency)
    assert_tube_held(config, result, e0)


@settings(PROPERTY, max_examples=30)
@given(flights(8, 50, rate_max=200.0))
def test_that_large_swarms_near_the_edge_hold_the_tube(flight):
    config, agents, latency = flight
    result, e0 = fly(config, agents, 6.0, latency)
    assert_tube_held(config, result, e0)


@st.composite
def paper_trios(draw):
    """Three agents near the edge of the paper's circle or ellipse, gains in the balancing range."""
    spec = draw(st.sampled_from([CurveSpec("circle", 1.0, 1.0), CurveSpec("ellipse", 1.25, 1.0)]))
    config = LawConfig(
        spec,
        kc=draw(_log_uniform(0.3, core.KC_MAX_PER_DELTA)),
        k=draw(st.floats(0.5, core.K_MAX)),
        delta=1.0,
        speed=1.0,
        rate_hz=draw(st.sampled_from([15.0, 20.0, 50.0, 100.0, 200.0])),
        n_agents=3,
    )
    return config, draw(near_edge_starts(config)), draw(st.floats(0.0, core.LATENCY_MAX_S))


@settings(PROPERTY, max_examples=16)
@given(paper_trios())
def test_that_three_agents_started_near_the_edge_still_balance(trio):
    config, agents, latency = trio
    result, e0 = fly(config, agents, 200.0, latency)
    assert_tube_held(config, result, e0)
    # Slower than from the paper's starts (about 10 s): an agent at the edge
    # must first turn until the barrier can bring it in.
    assert gap_error(result.psi[-1]) < 0.02


# --- the cases that broke the law before the guard --------------------------------------------

CIRCLE = CurveSpec("circle", 1.0, 1.0)
PAPER_OTHERS = [AgentStart("cf2", 0.0, 1.2, math.pi), AgentStart("cf3", -1.0, -1.0, -math.pi / 4)]


@pytest.mark.parametrize(
    "x1,rate,latency",
    [(1.95, 10, 0.0), (1.99, 20, 0.0), (1.99, 50, 0.0), (1.99, 50, 0.025), (1.995, 10, 0.025)],
)
def test_that_the_paper_circle_with_cf1_at_the_edge_holds_the_tube_and_balances(x1, rate, latency):
    # cf1 tangential (heading 90 deg) at |e| = x1 - 1. Before the guard:
    # 10 Hz from 0.95 -> 6.1 delta, 20 Hz from 0.99 -> 3.7, 50 Hz -> 2.0, never balanced.
    config = LawConfig(CIRCLE, kc=1.0, k=0.5, delta=1.0, speed=1.0, rate_hz=rate, n_agents=3,
                       harmonics=1)
    agents = [AgentStart("cf1", x1, 0.0, math.pi / 2), *PAPER_OTHERS]
    result, e0 = fly(config, agents, 60.0, latency)
    assert e0[0] == pytest.approx(x1 - 1.0, abs=1e-6)
    assert_tube_held(config, result, e0)
    assert gap_error(result.psi[-1]) < 0.01


def fifty_on_r4(k: float, rate: float = 50.0) -> tuple[LawConfig, list[AgentStart]]:
    """50 agents on a circle of radius 4 m (delta 1 m), on the curve, clumped in 0.6 of it."""
    config = LawConfig(CurveSpec("circle", 4.0, 4.0), kc=1.0, k=k, delta=1.0, speed=1.0,
                       rate_hz=rate, n_agents=50)
    agents = []
    for i in range(50):
        psi = 0.6 * 2 * math.pi * i / 50
        agents.append(AgentStart(f"a{i}", 4 * math.cos(psi), 4 * math.sin(psi), psi + math.pi / 2))
    return config, agents


@pytest.mark.parametrize("k", [0.5, 2.0, core.K_MAX], ids=["default", "K=2", "K=max"])
def test_that_fifty_agents_on_a_4m_circle_hold_the_tube(k):
    # Before the guard: K = 2 drifted out to 1.58 delta, K = 8 to 1.76 delta.
    config, agents = fifty_on_r4(k)
    result, e0 = fly(config, agents, 150.0, 0.0)
    assert_tube_held(config, result, e0)
    assert result.e.max() <= core.GUARD_LEVEL * config.delta + 1e-5


def test_that_fifty_agents_with_latency_and_the_largest_gain_hold_the_tube():
    config, agents = fifty_on_r4(core.K_MAX, rate=100.0)
    result, e0 = fly(config, agents, 60.0, core.LATENCY_MAX_S)
    assert_tube_held(config, result, e0)
