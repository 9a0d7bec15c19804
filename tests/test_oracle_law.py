"""The C law (core.Law.step) agrees with the numpy oracle (tests/oracle_law.py).

Random poses in and beyond the tube, random peer tables with stale, unheard
and invalid entries, circle and ellipses of several aspect ratios, both
travel directions, with and without the sampled-data correction. The C law
is float with a phase table; the oracle is float64 with the exact arc
length, so agreement is to float / table accuracy (a few 1e-6 rad).

The oracle twins the law, not the C core's tube guard: it is compared with
the law's own turn rate (``u_law``), and the guarded turn rate is checked
against it only where the guard did not act. The guard is checked by the
property it keeps (tests/test_sampled_tube.py).
"""

from __future__ import annotations

import math
import zlib

import numpy as np
import pytest
from oracle_law import OracleLaw, propagate, simulate
from phasebal import core

#: m, float rounding allowed in e (float coordinates of a few m, rotated, predicted).
E_TOLERANCE = 1e-5

CURVES = [
    core.CurveSpec("circle", 1.2, 1.2, center=(0.4, -0.3), rotation=0.0),
    core.CurveSpec("ellipse", 1.25, 1.0, center=(0.0, 0.0), rotation=0.0),
    core.CurveSpec("ellipse", 1.0, 0.4, center=(-0.5, 0.2), rotation=0.7),
    core.CurveSpec("ellipse", 0.8, 2.0, center=(1.0, 1.5), rotation=-2.1),
]


def _config(spec, direction, sampled, n_agents=7, harmonics="splay"):
    spec = core.CurveSpec(spec.kind, spec.a, spec.b, spec.center, spec.rotation, direction)
    return core.LawConfig(
        curve=spec,
        kc=0.8,
        k=0.6,
        delta=0.5,
        speed=0.7,
        rate_hz=50.0,
        n_agents=n_agents,
        harmonics=harmonics,
        peer_timeout_s=0.5,
        sampled_correction=sampled,
    )


def _random_inputs(law, rng, n_poses, reach=1.3):
    """Poses scattered up to ``reach`` delta from the contact point, headings anywhere."""
    theta = rng.uniform(-math.pi, math.pi, n_poses)
    poses = []
    for th in theta:
        contact = law.curve.at(float(th)).contact
        r = reach * law.config.delta * math.sqrt(rng.uniform())
        ang = rng.uniform(-math.pi, math.pi)
        poses.append((contact[0] + r * math.cos(ang), contact[1] + r * math.sin(ang), float(th)))
    u_applied = rng.uniform(-law.u_max, law.u_max, n_poses)
    return poses, u_applied


def _random_peers(rng, n):
    phase = rng.uniform(0.0, 2.0 * math.pi, n)
    age = rng.uniform(-0.1, 0.7, n)  # some never heard (< 0), some timed out (> 0.5)
    if n >= 4:
        phase[0] = math.nan
        age[1] = math.inf
        phase[2] = 2e3  # not a phase: left out
        age[3] = 0.0
    return phase, age


@pytest.mark.parametrize("sampled", [True, False], ids=["sampled", "plain"])
@pytest.mark.parametrize("direction", ["ccw", "cw"])
@pytest.mark.parametrize("spec", CURVES, ids=lambda s: f"{s.kind}-{s.a}x{s.b}")
def test_that_the_c_law_matches_the_numpy_oracle(spec, direction, sampled):
    # fixture
    rng = np.random.default_rng(zlib.crc32(repr((spec, direction, sampled)).encode()))
    config = _config(spec, direction, sampled)
    law = core.Law(config)
    oracle = OracleLaw.from_config(config)
    assert oracle.u_max == pytest.approx(law.u_max, rel=1e-6)
    assert oracle.omega_nominal == pytest.approx(law.omega_nominal, rel=1e-6)
    poses, u_applied = _random_inputs(law, rng, 60)
    for pose, ua in zip(poses, u_applied, strict=True):
        phase, age = _random_peers(rng, int(rng.integers(0, 12)))
        # act
        c = law.step(pose, float(ua), list(zip(phase.tolist(), age.tolist(), strict=True)))
        o = {k: v[0] for k, v in oracle.step([pose], [ua], phase, age).items()}
        # assert
        assert c.peers_used == o["peers_used"]
        assert abs(core.wrap_pi(c.phase - o["phase"])) < 1e-5
        assert c.e_norm == pytest.approx(o["e_norm"], abs=5e-6)
        assert c.contact == pytest.approx((o["contact_x"], o["contact_y"]), abs=5e-6)
        assert c.kappa == pytest.approx(o["kappa"], rel=5e-6)
        # The barrier divides by a denominator as small as 1e-3 delta^2, so
        # float rounding of e (numerator) and of |e|^2 (denominator, times
        # the barrier itself) is amplified by 1/room: the tolerance follows.
        e_bound = o["e_norm"] + config.speed / config.rate_hz
        tol_barrier = E_TOLERANCE * (1.0 + 2.0 * e_bound * abs(o["barrier"])) / o[
            "room"
        ] + 1e-5 * abs(o["barrier"])
        assert abs(c.barrier - o["barrier"]) < tol_barrier
        tol_zeta = config.kc * tol_barrier + 2e-5
        assert abs(c.zeta - o["zeta"]) < tol_zeta
        tol_u = config.speed * o["kappa"] * tol_zeta + 1e-5 * (1.0 + abs(o["u"]))
        if c.saturated != bool(o["saturated"]):
            assert abs(abs(o["u"]) - law.u_max) < tol_u  # on the limit itself
        else:
            assert abs(c.u_law - o["u"]) < tol_u
        if not c.guarded:
            assert c.u == c.u_law


@pytest.mark.parametrize("harmonics", [1, 3, 32])
def test_that_every_harmonic_count_matches(harmonics):
    # fixture
    rng = np.random.default_rng(harmonics)
    config = _config(CURVES[1], "ccw", True, n_agents=64, harmonics=harmonics)
    law = core.Law(config)
    oracle = OracleLaw.from_config(config)
    phase = rng.uniform(0.0, 2.0 * math.pi, 64)
    age = rng.uniform(0.0, 0.4, 64)
    poses, u_applied = _random_inputs(law, rng, 20, reach=0.8)
    for pose, ua in zip(poses, u_applied, strict=True):
        # act
        c = law.step(pose, float(ua), list(zip(phase.tolist(), age.tolist(), strict=True)))
        o = oracle.step([pose], [ua], phase, age)
        # assert: the coupling term, 64 peers x up to 32 harmonics in float
        assert c.peers_used == 64
        c_coupling = config.kc * c.barrier - c.zeta
        o_coupling = config.kc * o["barrier"][0] - o["zeta"][0]
        assert c_coupling == pytest.approx(o_coupling, abs=2e-5)


def test_that_the_oracle_simulation_tracks_the_c_simulation():
    # fixture: the paper's ellipse experiment, N = 3
    config = core.LawConfig(
        curve=core.CurveSpec("ellipse", 1.25, 1.0),
        kc=1.0, k=0.5, delta=1.0, speed=1.0, rate_hz=50.0, n_agents=3,
    )  # fmt: skip
    law = core.Law(config)
    oracle = OracleLaw.from_config(config)
    state = np.array([[0.0, 1.2, math.pi], [0.0, -1.5, 0.0], [1.75, 0.0, math.pi / 2]])
    # act: 2 s
    c_state, c_u, _ = core.sim_run(law, state, np.zeros(3), 100)
    o_state, o_u = simulate(oracle, state, np.zeros(3), 100)
    # assert: same trajectory to float accuracy of the controller
    assert np.abs(c_state[:, :2] - o_state[:, :2]).max() < 1e-3
    assert np.abs(core.wrap_pi(c_state[:, 2] - o_state[:, 2])).max() < 1e-3


def test_that_oracle_propagation_is_an_exact_arc():
    state = np.array([[0.0, -1.0, 0.0]])
    new = propagate(state, np.array([1.0]), 1.0, math.pi)  # half a unit circle
    assert new[0, :2] == pytest.approx([0.0, 1.0], abs=1e-12)
