"""Absurd and non-finite numbers never reach a turn rate; the tube guard's assumptions are checked.

The C core refuses configurations beyond the documented limits (phase_law.h,
docs/FORMULAS.md "Limits"), never returns success with a non-finite turn
rate, phase or zeta, and refuses an ellipse mission whose rate is too low or
whose speed is too high for the tube claim; the mission loader says so in
one line naming the key and the limit.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from phasebal import core
from phasebal.core import ConfigError, CurveSpec, Law, LawConfig, LawMemory, StepError, law_limits
from phasebal.mission import MissionError, parse_mission

ELLIPSE = CurveSpec("ellipse", 1.25, 1.0)
GOOD = LawConfig(ELLIPSE, kc=1.0, k=0.5, delta=1.0, speed=1.0, rate_hz=50, n_agents=3)


def test_that_huge_gains_are_refused_instead_of_giving_a_nan_turn_rate():
    # Kc = K = 3e38 once returned PB_OK with u = NaN.
    with pytest.raises(ConfigError, match="law.Kc"):
        Law(dataclasses.replace(GOOD, kc=3e38, k=3e38))
    with pytest.raises(ConfigError, match="law.K"):
        Law(dataclasses.replace(GOOD, k=3e38))


@pytest.mark.parametrize(
    "changes,field,limit",
    [
        ({"kc": 4.01}, "law.Kc", "4 * delta"),
        ({"k": 4.01}, "law.K", "-4..4"),
        ({"k": -4.01}, "law.K", "-4..4"),
        ({"speed": 3.01}, "law.speed", "3 m/s"),
        ({"delta": 10.5, "kc": 1.0}, "law.delta", "0.001..10 m"),
        ({"delta": 1e-4}, "law.delta", "0.001..10 m"),
        ({"rate_hz": 0.5}, "law.rate_hz", "1..1000 Hz"),
        ({"rate_hz": 1001.0}, "law.rate_hz", "1..1000 Hz"),
        ({"u_max": 101.0}, "law.u_max", "100 rad/s"),
        ({"peer_timeout_s": 11.0}, "law.peer_timeout_s", "10 s"),
    ],
)
def test_that_values_beyond_the_documented_limits_are_refused_naming_the_limit(
    changes, field, limit
):
    with pytest.raises(ConfigError) as raised:
        Law(dataclasses.replace(GOOD, **changes))
    assert raised.value.field == field
    assert limit in raised.value.reason


def test_that_the_limits_themselves_are_accepted():
    Law(dataclasses.replace(GOOD, kc=4.0, k=core.K_MAX))
    Law(dataclasses.replace(GOOD, k=-core.K_MAX, rate_hz=1000.0))
    Law(LawConfig(CurveSpec("circle", 2.0, 2.0), kc=1.0, k=0.5, delta=1.0,
                  speed=core.SPEED_MAX, rate_hz=core.RATE_MIN_HZ, n_agents=1))


@pytest.mark.parametrize("axis", [5e-3, 2e3])
def test_that_semi_axes_outside_a_centimetre_to_a_kilometre_are_refused(axis):
    with pytest.raises(ConfigError, match="curve.a"):
        Law(dataclasses.replace(GOOD, curve=CurveSpec("ellipse", axis, axis)))


FLOATS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=32),
    st.sampled_from([0.0, -0.0, 1e-38, -1e-38, 3e38, -3e38, 1e30, math.nan, math.inf]),
)


@settings(max_examples=300, derandomize=True, deadline=None)
@given(kc=FLOATS, k=FLOATS, delta=FLOATS, speed=FLOATS, rate=FLOATS, u_max=FLOATS)
def test_that_no_configuration_gives_a_non_finite_turn_rate(kc, k, delta, speed, rate, u_max):
    config = LawConfig(ELLIPSE, kc=kc, k=k, delta=delta, speed=speed, rate_hz=rate,
                       n_agents=3, u_max=u_max)
    try:
        law = Law(config)
    except ConfigError:
        return
    for pose in [(0.0, -1.0, 0.0), (1.3, 0.2, 2.0), (-0.1, 0.95, -3.0)]:
        out = law.step(pose, u_applied=1.0, peers=[(0.5, 0.0), (2.0, 0.1)])
        assert math.isfinite(out.u) and abs(out.u) <= law.u_max
        assert math.isfinite(out.phase) and math.isfinite(out.zeta)


@settings(max_examples=300, derandomize=True, deadline=None)
@given(x=FLOATS, y=FLOATS, theta=FLOATS, u=FLOATS, phase=FLOATS, age=FLOATS)
def test_that_no_step_input_gives_a_non_finite_turn_rate(x, y, theta, u, phase, age):
    law = Law(GOOD)
    try:
        out = law.step((x, y, theta), memory=LawMemory([u, 1.0]), peers=[(phase, age)])
    except StepError as exc:
        assert exc.field in ("pose", "memory")
        return
    assert math.isfinite(out.u) and abs(out.u) <= law.u_max
    assert math.isfinite(out.phase) and 0.0 <= out.phase <= 2 * math.pi
    assert math.isfinite(out.zeta)


def test_that_a_non_finite_turn_rate_in_memory_is_refused_naming_the_memory():
    law = Law(GOOD)
    with pytest.raises(StepError, match="memory"):
        law.step((0.0, -1.0, 0.0), memory=LawMemory([math.nan]))
    # A refused step leaves the memory as it was.
    memory = LawMemory([0.5])
    law.step((0.0, -1.0, 0.0), memory=memory)
    assert memory.newest != 0.5
    before = memory.newest
    with pytest.raises(StepError, match="pose"):
        law.step((math.nan, 0.0, 0.0), memory=memory)
    assert memory.newest == before


def test_that_the_circle_has_no_rate_or_latency_assumption():
    circle = LawConfig(CurveSpec("circle", 1.0, 1.0), kc=1.0, k=0.5, delta=1.0, speed=3.0,
                       rate_hz=1.0, n_agents=3)
    limits = law_limits(circle)
    assert limits.rate_min_hz == 0.0 and limits.margin == 0.0 and limits.latency_drift == 0.0
    assert limits.speed_max == core.SPEED_MAX
    Law(circle)


def test_that_the_ellipse_limits_follow_their_formulas():
    # rate_min = v sqrt(C / (0.001 delta)), C = (kappa_max - kappa_min) / 6 + max|kappa'| / 8;
    # latency drift = v 25 ms ln(kappa_max / kappa_min) <= 0.1 delta.
    a, b = 1.25, 1.0
    kmax, kmin = a / b**2, b / a**2
    theta = np.linspace(0.0, math.pi / 2, 20001)
    s, c = np.sin(theta), np.cos(theta)
    h = np.sqrt(a * a * s * s + b * b * c * c)
    kappa_slope = np.max(3 * h * (a * a - b * b) * s * c / (a * a * b * b))
    sampling = (kmax - kmin) / 6 + kappa_slope / 8
    limits = law_limits(GOOD)
    # The core samples max|kappa'| on 256 headings and adds 5 %.
    assert limits.rate_min_hz == pytest.approx(math.sqrt(sampling / 1e-3), rel=0.03)
    assert limits.rate_min_hz > math.sqrt(sampling / 1e-3)
    assert limits.latency_drift == pytest.approx(0.025 * math.log(kmax / kmin), rel=1e-5)
    assert limits.margin == pytest.approx((1 / 50) ** 2 * sampling, rel=0.03)


def test_that_an_ellipse_below_its_minimum_rate_is_refused():
    rate_min = law_limits(GOOD).rate_min_hz  # 13.5 Hz
    with pytest.raises(ConfigError, match="law.rate_hz") as raised:
        Law(dataclasses.replace(GOOD, rate_hz=0.95 * rate_min))
    assert raised.value.code == core.STATUS_RATE_LOW
    Law(dataclasses.replace(GOOD, rate_hz=1.01 * rate_min))


def test_that_an_ellipse_above_its_latency_speed_is_refused():
    flat = dataclasses.replace(GOOD, curve=CurveSpec("ellipse", 1.0, 0.5), delta=0.2, kc=0.2,
                               speed=0.5, rate_hz=1000)
    speed_max = law_limits(flat).speed_max
    assert speed_max < 0.5
    with pytest.raises(ConfigError, match="law.speed") as raised:
        Law(flat)
    assert raised.value.code == core.STATUS_SPEED_LATENCY
    Law(dataclasses.replace(flat, speed=0.99 * speed_max))


# --- the mission loader ------------------------------------------------------------------------

MISSION = """
[curve]
kind = "ellipse"
a = 1.25
b = 1.0
center = [0.0, 0.0]
rotation_deg = 0.0
direction = "ccw"

[law]
Kc = 1.0
K = 0.5
delta = 1.0
speed = 1.0
harmonics = 1
rate_hz = 50

[sim]
duration_s = 10

[[agents]]
name = "cf1"
x = 0.0
y = 1.2
heading_deg = 180
"""


def _refusal(old: str, new: str) -> MissionError:
    assert old in MISSION
    with pytest.raises(MissionError) as raised:
        parse_mission(MISSION.replace(old, new))
    return raised.value


def test_that_the_loader_names_the_minimum_rate_of_an_ellipse():
    exc = _refusal("rate_hz = 50", "rate_hz = 10")
    assert exc.key == "law.rate_hz"
    assert "at least 13.5 Hz" in str(exc)
    assert "\n" not in str(exc)


def test_that_the_loader_names_the_latency_speed_of_an_ellipse():
    mission = MISSION.replace("b = 1.0", "b = 0.5").replace("delta = 1.0", "delta = 0.2")
    mission = mission.replace("Kc = 1.0", "Kc = 0.2").replace("rate_hz = 50", "rate_hz = 500")
    mission = mission.replace("x = 0.0\ny = 1.2", "x = 0.0\ny = 0.6")
    with pytest.raises(MissionError) as raised:
        parse_mission(mission)
    speed_max = law_limits(LawConfig(CurveSpec("ellipse", 1.25, 0.5), kc=0.2, k=0.5, delta=0.2,
                                     speed=1.0, rate_hz=500, n_agents=1)).speed_max
    assert raised.value.key == "law.speed"
    assert f"must be at most {speed_max:.3g} m/s" in str(raised.value)
    assert "\n" not in str(raised.value)
    parse_mission(mission.replace("speed = 1.0", f"speed = {0.99 * speed_max}"))


@pytest.mark.parametrize(
    "old,new,key,limit",
    [
        ("Kc = 1.0", "Kc = 3e38", "law.Kc", "4 * delta"),
        ("K = 0.5", "K = 3e38", "law.K", "-4..4"),
        ("speed = 1.0", "speed = 5.0", "law.speed", "3 m/s"),
        ("delta = 1.0", "delta = 20.0", "law.delta", "10 m"),
        ("duration_s = 10", "duration_s = 10\nlatency_s = 0.03", "sim.latency_s", "0.025"),
    ],
)
def test_that_the_loader_refuses_absurd_values_in_one_line_naming_key_and_limit(
    old, new, key, limit
):
    exc = _refusal(old, new)
    assert exc.key == key
    assert limit in str(exc)
    assert "\n" not in str(exc)


def test_that_an_ellipse_start_must_leave_the_claim_its_allowance():
    # |e| = 0.999 delta: below delta, but the ellipse's claim allows 0.2 % above the start.
    mission = MISSION.replace("x = 0.0\ny = 1.2\nheading_deg = 180",
                              "x = 0.0\ny = 1.999\nheading_deg = 180")
    with pytest.raises(MissionError) as raised:
        parse_mission(mission)
    assert raised.value.key == "agents[0]"
    assert "0.998" in str(raised.value)
    ok = MISSION.replace("x = 0.0\ny = 1.2\nheading_deg = 180",
                         "x = 0.0\ny = 1.99\nheading_deg = 180")
    assert parse_mission(ok).initial_e[0] == pytest.approx(0.99, abs=1e-5)


def test_that_a_circle_start_just_inside_delta_is_accepted():
    circle = MISSION.replace('kind = "ellipse"\na = 1.25\nb = 1.0', 'kind = "circle"\nradius = 1.0')
    mission = circle.replace("x = 0.0\ny = 1.2\nheading_deg = 180",
                             "x = 0.0\ny = 1.999\nheading_deg = 180")
    assert parse_mission(mission).initial_e[0] == pytest.approx(0.999, abs=1e-5)


def test_that_a_tube_wider_than_the_tightest_bend_is_accepted_with_a_note():
    # The paper's ellipse: delta = 1 m, smallest radius of curvature b^2/a = 0.8 m.
    notes = parse_mission(MISSION).notes
    assert len(notes) == 1 and notes[0].startswith("law.delta")
    assert "0.8 m" in notes[0] and "still holds" in notes[0]
    narrow = parse_mission(MISSION.replace("delta = 1.0", "delta = 0.7").replace(
        "y = 1.2", "y = 1.1"))
    assert narrow.notes == ()


def test_that_the_sim_latency_reaches_the_simulation():
    mission = parse_mission(MISSION.replace("duration_s = 10", "duration_s = 10\nlatency_s = 0.02"))
    assert mission.sim.latency_s == 0.02
    assert parse_mission(MISSION).sim.latency_s == 0.0
