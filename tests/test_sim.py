"""The host simulator's recording and noise handling."""

import math

import numpy as np
import pytest
from phasebal.core import CurveSpec, LawConfig
from phasebal.sim import AgentStart, simulate

CIRCLE = CurveSpec("circle", 1.0, 1.0)


def law(rate_hz, n=1):
    return LawConfig(CIRCLE, kc=1.0, k=0.5, delta=1.0, speed=1.0, rate_hz=rate_hz, n_agents=n)


@pytest.mark.parametrize("rate_hz", [5, 10, 15, 50])
def test_that_a_slow_loop_is_still_recorded_at_20_rows_per_second(rate_hz):
    result = simulate(law(rate_hz), [AgentStart("a", 0.0, -1.3, 0.0)], 4.0)
    assert result.t[-1] == pytest.approx(4.0, abs=1e-9)
    assert (result.t.size - 1) / 4.0 >= 20
    # The held turn rate changes only at control samples.
    changes = np.nonzero(np.diff(result.u[:, 0]))[0] + 1
    assert np.allclose(np.mod(result.t[changes] * rate_hz + 1e-6, 1.0), 0.0, atol=1e-5)


def test_that_positions_follow_exact_arcs_between_samples():
    result = simulate(law(10), [AgentStart("a", 0.0, -1.3, 0.0)], 3.0)
    step = np.hypot(np.diff(result.x[:, 0]), np.diff(result.y[:, 0]))
    dt = np.diff(result.t)
    u = result.u[:-1, 0]
    # Chord of an arc of length v dt turned at u: 2 v/u sin(u dt / 2).
    chord = 2.0 / u * np.sin(u * dt / 2)
    assert np.allclose(step, chord, atol=1e-5)


def test_that_pose_noise_is_seeded_and_bounded_in_effect():
    agents = [AgentStart(f"a{i}", 0.0, -1.0 - 0.1 * i, 0.2 * i) for i in range(3)]
    one = simulate(law(50, 3), agents, 30.0, pose_noise=(0.01, math.radians(1)), seed=7)
    two = simulate(law(50, 3), agents, 30.0, pose_noise=(0.01, math.radians(1)), seed=7)
    clean = simulate(law(50, 3), agents, 30.0)
    assert np.array_equal(one.x, two.x)
    assert not np.array_equal(one.x, clean.x)
    assert one.e.max() < 1.0
    assert one.e[-1].max() < 0.05
