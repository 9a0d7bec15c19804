"""Exact curve geometry in numpy/scipy: the oracle the C tables are checked against.

Not a second control law: only contact points, curvature and the arc-length
phase from the complete and incomplete elliptic integrals (docs/FORMULAS.md).
"""

from __future__ import annotations

import numpy as np
from phasebal.core import CurveSpec
from scipy.special import ellipe, ellipeinc


def _local_heading(spec: CurveSpec, theta: np.ndarray) -> np.ndarray:
    mirror = 1.0 if spec.direction == "ccw" else -1.0
    return mirror * (np.asarray(theta, dtype=float) - spec.rotation)


def perimeter(spec: CurveSpec) -> float:
    """Exact perimeter 4 A E(1 - B^2/A^2), m."""
    big, small = max(spec.a, spec.b), min(spec.a, spec.b)
    return 4.0 * big * ellipe(1.0 - (small / big) ** 2)


def phase(spec: CurveSpec, theta: np.ndarray) -> np.ndarray:
    """Curve phase 2 pi sigma(theta) / perimeter, rad in [0, 2 pi)."""
    th = _local_heading(spec, theta)
    a, b = spec.a, spec.b
    t = np.mod(np.arctan2(-b * np.cos(th), a * np.sin(th)), 2 * np.pi)
    sigma = b * ellipeinc(t, 1.0 - (a / b) ** 2)
    return np.mod(2 * np.pi * sigma / perimeter(spec), 2 * np.pi)


def contact_point(spec: CurveSpec, theta: np.ndarray) -> np.ndarray:
    """Contact point c(theta) in the world frame, m; shape (len(theta), 2)."""
    th = _local_heading(spec, theta)
    a, b = spec.a, spec.b
    h = np.sqrt(a**2 * np.sin(th) ** 2 + b**2 * np.cos(th) ** 2)
    xl = a**2 * np.sin(th) / h
    yl = -(b**2) * np.cos(th) / h
    if spec.direction == "cw":
        yl = -yl
    c, s = np.cos(spec.rotation), np.sin(spec.rotation)
    return np.stack([spec.center[0] + c * xl - s * yl, spec.center[1] + s * xl + c * yl], axis=-1)


def curvature(spec: CurveSpec, theta: np.ndarray) -> np.ndarray:
    """Curvature h^3 / (a^2 b^2), 1/m."""
    th = _local_heading(spec, theta)
    a, b = spec.a, spec.b
    h = np.sqrt(a**2 * np.sin(th) ** 2 + b**2 * np.cos(th) ** 2)
    return h**3 / (a**2 * b**2)
