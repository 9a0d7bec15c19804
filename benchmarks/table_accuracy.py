"""Accuracy of the ellipse phase table against the exact arc length.

Two measurements:

- ``c_table_error``: the C core's real table (float, PB_PHASE_TABLE_INTERVALS
  intervals), queried through ``phasebal.core.Curve.at`` and compared with
  psi = 2 pi b E(t | 1 - a^2/b^2) / perimeter from scipy.special.ellipeinc,
  evaluated in float64 at the very (float32) heading the C code received.
- ``model_table_error``: a float64 numpy **model** of the same construction
  (quarter turn of the eccentric angle t, nodes uniform in the diamond angle
  d = sin t / (sin t + cos t), values P(t(d_i)) and exact slopes dP/dd, cubic
  Hermite in d) for other table sizes, which the compiled core
  cannot be asked for. It isolates the interpolation error; the C table adds
  float rounding (~1e-6 rad) on top, which the first measurement shows.
"""

from __future__ import annotations

import numpy as np
from phasebal import core
from scipy.special import ellipe, ellipeinc

#: b / a with a = 1 m: the checked range 0.2..5 and the limits the core admits (0.1, 10).
RATIOS = (0.1, 0.2, 0.3, 0.5, 0.8, 1.25, 2.0, 3.0, 5.0, 10.0)
SIZES = (8, 16, 32, 64, 128)
TWO_PI = 2.0 * np.pi


def _perimeter(a: float, b: float) -> float:
    big, small = max(a, b), min(a, b)
    return 4.0 * big * float(ellipe(1.0 - (small / big) ** 2))


def exact_phase_of_eccentric(a: float, b: float, t: np.ndarray) -> np.ndarray:
    """psi(t) in [0, 2 pi) for eccentric angles t in [0, 2 pi)."""
    sigma = b * ellipeinc(t, 1.0 - (a / b) ** 2)
    return np.mod(TWO_PI * sigma / _perimeter(a, b), TWO_PI)


def exact_phase_of_heading(a: float, b: float, theta: np.ndarray) -> np.ndarray:
    """psi at local CCW headings theta (docs/FORMULAS.md: t = atan2(-b cos, a sin))."""
    t = np.mod(np.arctan2(-b * np.cos(theta), a * np.sin(theta)), TWO_PI)
    return exact_phase_of_eccentric(a, b, t)


def _wrap(x: np.ndarray) -> np.ndarray:
    return (x + np.pi) % TWO_PI - np.pi


def c_table_error(ratio: float, samples: int = 20000) -> float:
    """Max |phase error| (rad) of the C core's table for b/a = ratio, over one turn."""
    a, b = 1.0, ratio
    curve = core.Curve(core.CurveSpec("ellipse", a, b))
    # Headings of uniformly spaced eccentric angles: dense where the phase moves fast.
    t = np.linspace(0.0, TWO_PI, samples, endpoint=False) + 0.5 * TWO_PI / samples
    theta = np.arctan2(b * np.cos(t), -a * np.sin(t)).astype(np.float32).astype(float)
    c_phase = curve.evaluate(theta)["phase"]
    return float(np.abs(_wrap(c_phase - exact_phase_of_heading(a, b, theta))).max())


def model_table_error(ratio: float, intervals: int, samples_per_interval: int = 64) -> float:
    """Max |phase error| (rad) of the float64 model table with ``intervals`` over a quarter turn."""
    a, b = 1.0, ratio
    gamma = _perimeter(a, b)
    step = 1.0 / intervals
    nodes = np.arange(intervals + 1) * step
    angle = np.arctan2(nodes, 1.0 - nodes)
    p = exact_phase_of_eccentric(a, b, angle)
    p[-1] = 0.5 * np.pi
    arc_speed = np.sqrt(a * a * np.sin(angle) ** 2 + b * b * np.cos(angle) ** 2)
    slope = TWO_PI / gamma * arc_speed / ((1.0 - nodes) ** 2 + nodes**2)
    s = (np.arange(samples_per_interval) + 0.5) / samples_per_interval
    i = np.repeat(np.arange(intervals), samples_per_interval)
    s = np.tile(s, intervals)
    s2, s3 = s * s, s * s * s
    interp = (
        (2 * s3 - 3 * s2 + 1) * p[i]
        + (s3 - 2 * s2 + s) * step * slope[i]
        + (-2 * s3 + 3 * s2) * p[i + 1]
        + (s3 - s2) * step * slope[i + 1]
    )
    d = (i + s) * step
    exact = exact_phase_of_eccentric(a, b, np.arctan2(d, 1.0 - d))
    return float(np.abs(interp - exact).max())


def measure() -> dict:
    """Both error tables, keyed by b/a (and table size)."""
    return {
        "c_table_intervals": core.PHASE_TABLE_INTERVALS,
        "c_table_bytes": core.Curve(core.CurveSpec("ellipse", 1.0, 0.5)).table_bytes,
        "c_table_max_error_rad": {f"{r:g}": c_table_error(r) for r in RATIOS},
        "model_max_error_rad": {
            str(n): {f"{r:g}": model_table_error(r, n) for r in RATIOS} for n in SIZES
        },
    }


if __name__ == "__main__":
    import json

    print(json.dumps(measure(), indent=2))
