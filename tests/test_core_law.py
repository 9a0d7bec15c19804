"""The C law in closed loop: the paper's experiments, splay states, synchrony, saturation."""

import math

import numpy as np
import pytest
from phasebal.core import Curve, CurveSpec, Law, LawConfig, LawMemory, StepError
from phasebal.sim import AgentStart, simulate

CIRCLE = CurveSpec("circle", 1.0, 1.0)
ELLIPSE = CurveSpec("ellipse", 1.25, 1.0)
PAPER_CIRCLE = [(1.5, 0.0, 90.0), (0.0, 1.2, 180.0), (-1.0, -1.0, -45.0)]
PAPER_ELLIPSE = [(0.0, 1.2, 180.0), (0.0, -1.5, 0.0), (1.75, 0.0, 90.0)]


def starts(table):
    return [AgentStart(f"cf{i + 1}", x, y, math.radians(h)) for i, (x, y, h) in enumerate(table)]


def config(curve, n, **kw):
    args = dict(kc=1.0, k=0.5, delta=1.0, speed=1.0, rate_hz=50, n_agents=n)
    args.update(kw)
    return LawConfig(curve, **args)


def gap_error(psi):
    s = np.sort(np.mod(psi, 2 * math.pi))
    gaps = np.diff(np.r_[s, s[0] + 2 * math.pi])
    return float(np.max(np.abs(gaps - 2 * math.pi / len(psi))))


def order_parameter(psi):
    return float(abs(np.mean(np.exp(1j * np.asarray(psi)))))


def random_starts(curve, n, rng, fraction=0.6):
    geometry = Curve(curve)
    out = []
    for k in range(n):
        theta = rng.uniform(-math.pi, math.pi)
        c = geometry.at(theta).contact
        r, phi = fraction * math.sqrt(rng.uniform()), rng.uniform(0, 2 * math.pi)
        out.append(AgentStart(f"a{k}", c[0] + r * math.cos(phi), c[1] + r * math.sin(phi), theta))
    return out


@pytest.mark.parametrize(
    "curve,table", [(CIRCLE, PAPER_CIRCLE), (ELLIPSE, PAPER_ELLIPSE)], ids=["circle", "ellipse"]
)
def test_that_the_paper_missions_end_equally_spaced_inside_the_tube(curve, table):
    result = simulate(config(curve, 3), starts(table), 60.0)
    assert gap_error(result.psi[-1]) < 1e-3
    assert result.e.max() < 1.0
    # The paper's stated initial errors (docs/FORMULAS.md).
    want = (0.50, 0.20, 0.41) if curve is CIRCLE else (0.2, 0.5, 0.5)
    assert np.allclose(result.e[0], want, atol=6e-3)


def test_that_the_circle_turns_at_v_over_r_in_steady_state():
    result = simulate(config(CIRCLE, 3), starts(PAPER_CIRCLE), 60.0)
    last = result.u[result.t > 50.0]
    assert np.all(np.abs(last - 1.0) < 0.01)


def test_that_the_ellipse_turn_rate_stays_between_its_curvature_bounds():
    result = simulate(config(ELLIPSE, 3), starts(PAPER_ELLIPSE), 60.0)
    last = result.u[result.t > 50.0]
    a, b = ELLIPSE.a, ELLIPSE.b
    assert last.min() >= b / a**2 - 1e-3
    assert last.max() <= a / b**2 + 1e-3
    # Mean turn rate on the curve is the nominal phase rate 2 pi v / perimeter.
    assert last.mean() == pytest.approx(2 * math.pi / Curve(ELLIPSE).perimeter, rel=0.02)


def test_that_the_sampled_correction_cuts_the_ellipse_residual():
    plain = simulate(config(ELLIPSE, 3, sampled_correction=False), starts(PAPER_ELLIPSE), 60.0)
    fixed = simulate(config(ELLIPSE, 3), starts(PAPER_ELLIPSE), 60.0)
    # docs/FORMULAS.md: 3.1e-3 rad / 3.3e-3 m plain, 6e-5 rad / 7e-5 m corrected.
    assert 2e-3 < gap_error(plain.psi[-1]) < 5e-3
    assert 2e-3 < plain.e[-1].max() < 5e-3
    assert gap_error(fixed.psi[-1]) < 2e-4
    assert fixed.e[-1].max() < 2e-4


@pytest.mark.parametrize("n", [5, 10])
@pytest.mark.parametrize(
    "curve",
    [CIRCLE, CurveSpec("ellipse", 2.0, 1.0, (0.5, 0.2), 0.3, "cw")],
    ids=["circle", "ellipse-cw"],
)
def test_that_splay_harmonics_space_any_swarm_equally(n, curve):
    agents = random_starts(curve, n, np.random.default_rng(n))
    result = simulate(config(curve, n), agents, 90.0)
    assert gap_error(result.psi[-1]) < 1e-3
    assert result.e.max() < 1.0


@pytest.mark.parametrize("n", [5, 10])
def test_that_one_harmonic_balances_without_equal_spacing(n):
    agents = random_starts(CIRCLE, n, np.random.default_rng(n))
    result = simulate(config(CIRCLE, n, harmonics=1), agents, 90.0)
    assert order_parameter(result.psi[-1]) < 1e-3
    assert gap_error(result.psi[-1]) > 0.3  # balanced, and yet far from equal spacing
    assert result.law.harmonics == 1


def test_that_negative_coupling_synchronizes():
    result = simulate(config(CIRCLE, 3, k=-0.5), starts(PAPER_CIRCLE), 60.0)
    assert order_parameter(result.psi[-1]) > 1 - 1e-4
    assert result.e.max() < 1.0


@pytest.mark.parametrize("curve,rate", [(CIRCLE, 10), (ELLIPSE, 20)], ids=["circle", "ellipse"])
@pytest.mark.parametrize("correction", [True, False])
def test_that_a_slow_loop_started_heading_outward_stays_in_the_tube(curve, rate, correction):
    geometry = Curve(curve)
    for theta in np.linspace(-math.pi, math.pi, 12, endpoint=False):
        c = geometry.at(theta).contact
        # |e| = 0.95 delta with the velocity along e: the barrier's worst case.
        agent = AgentStart("a", c[0] + 0.95 * math.cos(theta), c[1] + 0.95 * math.sin(theta), theta)
        result = simulate(
            config(curve, 1, rate_hz=rate, sampled_correction=correction), [agent], 20.0,
            substeps=20,
        )
        assert result.e.max() <= 0.95 + 1e-5


def test_that_the_tube_guard_holds_even_when_saturation_is_far_away():
    # Without the guard this loop left the tube (|e| = 2.4 delta): the barrier's
    # gain near the edge is too high for 10 Hz, whatever u_max allows.
    c = Curve(CIRCLE).at(0.0).contact
    agent = AgentStart("a", c[0] + 0.99, c[1], 0.0)
    result = simulate(
        config(CIRCLE, 1, rate_hz=10, u_max=100.0, sampled_correction=False), [agent], 20.0,
        substeps=20,
    )
    assert result.e.max() <= 0.99 + 1e-5
    assert result.e[-1, 0] < 0.01


def test_that_a_stale_peer_is_predicted_forward_and_a_timed_out_peer_is_dropped():
    law = Law(config(CIRCLE, 2, harmonics=1, sampled_correction=False, peer_timeout_s=0.5))
    pose = (0.0, -1.0, 0.0)  # on the circle, phase 0, heading +x
    omega = law.omega_nominal
    fresh = law.step(pose, peers=[(1.0, 0.0)])
    # A report of phase 1 - omega*0.3 aged 0.3 s is the same peer, predicted forward.
    aged = law.step(pose, peers=[(1.0 - omega * 0.3, 0.3)])
    assert aged.u == pytest.approx(fresh.u, abs=1e-5)
    assert aged.peers_used == 1
    dropped = law.step(pose, peers=[(1.0, 0.6)])
    never = law.step(pose, peers=[(1.0, -1.0)])
    alone = law.step(pose)
    assert dropped.peers_used == never.peers_used == 0
    assert dropped.u == pytest.approx(alone.u) == pytest.approx(never.u)
    assert fresh.u != pytest.approx(alone.u)


def test_that_bad_step_inputs_are_refused_with_the_input_named():
    law = Law(config(CIRCLE, 3))
    with pytest.raises(StepError, match="pose"):
        law.step((math.nan, 0.0, 0.0))
    with pytest.raises(StepError, match="pose"):
        law.step((0.0, math.inf, 0.0))
    with pytest.raises(StepError, match="memory"):
        law.step((0.0, 0.0, 0.0), u_applied=math.nan)
    with pytest.raises(StepError, match="memory"):
        law.step((0.0, 0.0, 0.0), memory=LawMemory([1.0, math.inf]))
    with pytest.raises(StepError, match="peers"):
        law.step((0.0, 0.0, 0.0), peers=[(0.0, 0.0)] * 65)
    # A peer with a non-finite phase is left out, not propagated.
    out = law.step((0.0, -1.0, 0.0), peers=[(math.nan, 0.0), (1.0, 0.0)])
    assert out.peers_used == 1 and math.isfinite(out.u)


def test_that_a_pose_past_the_boundary_still_steers_back():
    law = Law(config(CIRCLE, 1))
    # Outside the tube, heading further out (e along the heading): turn hard towards the curve.
    c = Curve(CIRCLE).at(0.0).contact
    out = law.step((c[0] + 1.2, c[1], 0.0))
    assert out.e_norm > 1.0
    assert out.u == pytest.approx(law.u_max)
    assert out.saturated


def settling_time(t, x, threshold):
    """Time after which x stays below threshold."""
    above = np.nonzero(x >= threshold)[0]
    return 0.0 if above.size == 0 else float(t[min(above[-1] + 1, t.size - 1)])


@pytest.mark.parametrize(
    "curve,table,gains,want",
    [
        (CIRCLE, PAPER_CIRCLE, (1.0, 0.5), (8.9, 9.8)),
        (ELLIPSE, PAPER_ELLIPSE, (1.0, 0.5), (11.0, 12.2)),
        (CIRCLE, PAPER_CIRCLE, (0.5, 0.5), (9.2, 15.1)),
        (ELLIPSE, PAPER_ELLIPSE, (0.1, 0.1), (68.1, 87.7)),
    ],
    ids=["circle-1-0.5", "ellipse-1-0.5", "circle-0.5-0.5", "ellipse-0.1-0.1"],
)
def test_that_settling_times_match_the_continuous_time_reference(curve, table, gains, want):
    # docs/FORMULAS.md's reference (continuous time): |p| < 0.01 and max|e| < 0.01 for good.
    # 1 kHz sampling is continuous time to the resolution of that table.
    kc, k = gains
    result = simulate(config(curve, 3, kc=kc, k=k, rate_hz=1000), starts(table), want[1] + 10)
    p = np.abs(np.mean(np.exp(1j * result.psi), axis=1))
    assert settling_time(result.t, p, 0.01) == pytest.approx(want[0], abs=0.25)
    assert settling_time(result.t, result.e.max(axis=1), 0.01) == pytest.approx(want[1], abs=0.25)
    assert result.e.max() <= 0.51
