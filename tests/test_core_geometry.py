"""The C curve geometry and phase tables against exact mathematics."""

import math

import exact_geometry as exact
import numpy as np
import pytest
from phasebal.core import Curve, CurveSpec

ASPECTS = [0.2, 0.35, 0.5, 0.8, 1.0, 1.25, 2.0, 3.0, 5.0]
HEADINGS = np.linspace(-math.pi, math.pi, 4001)


def specs():
    for aspect in ASPECTS:
        for rotation in (0.0, 0.7, -2.1):
            for direction in ("ccw", "cw"):
                yield CurveSpec("ellipse", 1.2, 1.2 * aspect, (0.4, -0.3), rotation, direction)


def phase_error(a, b):
    return np.abs((a - b + math.pi) % (2 * math.pi) - math.pi)


@pytest.mark.parametrize("spec", list(specs()), ids=str)
def test_that_the_phase_table_matches_the_exact_arc_length(spec):
    curve = Curve(spec)
    got = curve.evaluate(HEADINGS)["phase"]
    assert np.max(phase_error(got, exact.phase(spec, HEADINGS))) < 1e-4


@pytest.mark.parametrize("aspect", ASPECTS)
def test_that_the_perimeter_is_exact_and_the_table_is_small(aspect):
    spec = CurveSpec("ellipse", 0.9, 0.9 * aspect)
    curve = Curve(spec)
    assert curve.perimeter == pytest.approx(exact.perimeter(spec), rel=2e-6)
    assert curve.table_bytes <= 2048


@pytest.mark.parametrize("spec", list(specs())[::5], ids=str)
def test_that_contact_point_and_curvature_are_exact(spec):
    got = Curve(spec).evaluate(HEADINGS)
    want = exact.contact_point(spec, HEADINGS)
    # Float resolution of coordinates of the curve's size.
    tol = 1e-6 * (max(spec.a, spec.b) + 1.0)
    assert np.max(np.abs(got["contact_x"] - want[:, 0])) < tol
    assert np.max(np.abs(got["contact_y"] - want[:, 1])) < tol
    kappa = exact.curvature(spec, HEADINGS)
    assert np.max(np.abs(got["kappa"] / kappa - 1)) < 2e-6


@pytest.mark.parametrize("spec", list(specs())[::3], ids=str)
def test_that_the_contact_point_moves_along_its_heading(spec):
    # dc/dtheta = dir e^{i theta} / kappa, by central differences on the C geometry.
    curve = Curve(spec)
    sign = 1.0 if spec.direction == "ccw" else -1.0
    step = 1e-3
    for theta in np.linspace(-3.0, 3.0, 37):
        ahead, behind, here = curve.at(theta + step), curve.at(theta - step), curve.at(theta)
        derivative = (np.subtract(ahead.contact, behind.contact)) / (2 * step)
        want = sign * np.array([math.cos(theta), math.sin(theta)]) / here.kappa
        assert np.allclose(derivative, want, atol=3e-3 * np.linalg.norm(want))


def test_that_the_circle_phase_is_the_heading_less_a_quarter_turn():
    curve = Curve(CurveSpec("circle", 1.5, 1.5, (1.0, 2.0)))
    for theta in np.linspace(-3.0, 3.0, 13):
        point = curve.at(theta)
        assert phase_error(point.phase, theta - math.pi / 2) < 1e-6
        assert np.allclose(
            point.contact, (1.0 + 1.5 * math.sin(theta), 2.0 - 1.5 * math.cos(theta)), atol=1e-5
        )
        assert point.kappa == pytest.approx(1 / 1.5)


def test_that_the_phase_increases_along_travel_for_both_directions():
    for direction, sign in (("ccw", 1.0), ("cw", -1.0)):
        curve = Curve(CurveSpec("ellipse", 2.0, 0.5, direction=direction))
        phases = curve.evaluate(sign * np.linspace(0, 2 * math.pi, 2001))["phase"]
        steps = np.diff(np.unwrap(phases))
        assert np.all(steps > 0)
        assert np.unwrap(phases)[-1] - phases[0] == pytest.approx(2 * math.pi, abs=1e-5)
