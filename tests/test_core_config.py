"""Every configuration the C core refuses, with the field it names."""

import dataclasses
import math

import pytest
from phasebal.core import ConfigError, CurveSpec, Law, LawConfig, default_u_max

GOOD = LawConfig(CurveSpec("ellipse", 1.25, 1.0), kc=1.0, k=0.5, delta=1.0, speed=1.0,
                 rate_hz=50, n_agents=3)


def law_with(**changes):
    curve_changes = {k[6:]: changes.pop(k) for k in list(changes) if k.startswith("curve_")}
    curve = dataclasses.replace(GOOD.curve, **curve_changes)
    return Law(dataclasses.replace(GOOD, curve=curve, **changes))


REJECTED = [
    ({"curve_kind": "spiral"}, "curve.kind"),
    ({"curve_direction": "up"}, "curve.direction"),
    ({"curve_a": 0.0}, "curve.a"),
    ({"curve_a": -1.0}, "curve.a"),
    ({"curve_a": math.nan}, "curve.a"),
    ({"curve_b": 0.0}, "curve.b"),
    ({"curve_b": math.inf}, "curve.b"),
    ({"curve_b": 0.05}, "curve.b"),
    ({"curve_kind": "circle"}, "curve.b"),
    ({"curve_center": (math.nan, 0.0)}, "curve.center"),
    ({"curve_center": (0.0, 5000.0)}, "curve.center"),
    ({"curve_rotation": math.inf}, "curve.rotation_deg"),
    ({"kc": 0.0}, "law.Kc"),
    ({"kc": math.nan}, "law.Kc"),
    ({"k": math.inf}, "law.K"),
    ({"delta": 0.0}, "law.delta"),
    ({"delta": -0.5}, "law.delta"),
    ({"speed": 0.0}, "law.speed"),
    ({"u_max": 1.24}, "law.u_max"),
    ({"u_max": math.nan}, "law.u_max"),
    ({"rate_hz": 0.0}, "law.rate_hz"),
    ({"rate_hz": -50.0}, "law.rate_hz"),
    ({"rate_hz": math.inf}, "law.rate_hz"),
    ({"n_agents": 0}, "agents"),
    ({"n_agents": 65}, "agents"),
    ({"harmonics": 33}, "law.harmonics"),
    ({"harmonics": -2}, "law.harmonics"),
    ({"harmonics": "many"}, "law.harmonics"),
    ({"peer_timeout_s": 0.0}, "law.peer_timeout_s"),
]


@pytest.mark.parametrize("changes,field", REJECTED, ids=[f for _, f in REJECTED])
def test_that_a_bad_configuration_is_refused_naming_its_field(changes, field):
    with pytest.raises(ConfigError) as raised:
        law_with(**dict(changes))
    assert raised.value.field == field
    assert str(raised.value).startswith(field)


def test_that_u_max_below_v_kappa_max_is_refused_and_the_default_is_above_it():
    kappa_max = 1.25 / 1.0**2
    assert default_u_max(GOOD) == pytest.approx(1.5 * kappa_max)
    assert law_with(u_max=kappa_max).u_max == pytest.approx(kappa_max)
    with pytest.raises(ConfigError, match="law.u_max"):
        law_with(u_max=0.999 * kappa_max)


def test_that_the_largest_swarm_and_harmonics_are_accepted():
    law = law_with(n_agents=64)
    assert law.harmonics == 32
    assert law_with(n_agents=64, harmonics=0).harmonics == 0
    assert law_with(n_agents=1).harmonics == 0
