"""Plots of a run, drawn off-screen (matplotlib Agg, no pyplot state).

``trajectories.png``: paths, the curve and the tube boundary; ``turn_rates.png``:
u_k over time; ``phase_gaps.png``: sorted phase gaps with the 2 pi / N
reference, |p| and the gap error. Inputs are a
:class:`~phasebal.analysis.SwarmSeries` and the configured C curve.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from scipy.spatial import cKDTree

from .analysis import SwarmSeries, gap_error, gaps_ahead, order_parameter
from .core import Curve

#: Headings sampled to draw the curve and the tube boundary.
_CURVE_SAMPLES = 1440
#: Points per line at most (long runs are decimated for drawing only).
_MAX_POINTS = 6000


def _every(n: int) -> int:
    return max(1, int(math.ceil(n / _MAX_POINTS)))


def _save(fig: Figure, path: Path) -> Path:
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=120)
    return path


def tube_boundary(curve: Curve, delta: float) -> tuple[np.ndarray, np.ndarray]:
    """The tube boundary as ``(outer, inner)`` (K, 2) point arrays (m), NaN between pieces.

    The boundary is drawn from c(theta) +- delta n(theta) over all headings
    (n the unit normal), evaluated by the C curve. Where delta exceeds the
    radius of curvature the inner offset folds back over itself; the points
    of the fold lie closer than delta to the curve, inside the tube, and are
    left out (NaN), so what is drawn is the edge of the set of positions
    within delta of the curve.
    """
    theta = np.linspace(0.0, 2 * math.pi, _CURVE_SAMPLES, endpoint=False)
    geo = curve.evaluate(theta)
    c = np.column_stack([geo["contact_x"], geo["contact_y"]])
    normal = np.column_stack([-np.sin(theta), np.cos(theta)])
    tree = cKDTree(c)
    spacing = float(np.max(np.linalg.norm(np.diff(c, axis=0, append=c[:1]), axis=1)))
    # The left normal points inwards for CCW travel and outwards for CW.
    outward = 1.0 if np.mean(np.sum((c - c.mean(axis=0)) * normal, axis=1)) > 0 else -1.0
    pieces = []
    for sign in (outward, -outward):
        pts = c + sign * delta * normal
        dist, _ = tree.query(pts)
        pts[dist < delta - spacing - 1e-9 * delta] = np.nan
        pieces.append(np.vstack([pts, pts[:1]]))
    return pieces[0], pieces[1]


def plot_trajectories(series: SwarmSeries, curve: Curve, delta: float, path: Path) -> Path:
    """Paths of the agents with start (o) and end (s) marks, the curve and the tube edge."""
    fig = Figure(figsize=(7, 7))
    ax = fig.add_subplot()
    theta = np.linspace(0.0, 2 * math.pi, _CURVE_SAMPLES + 1)
    geo = curve.evaluate(theta)
    outer, inner = tube_boundary(curve, delta)
    ax.plot(outer[:, 0], outer[:, 1], color="grey", ls="--", lw=1, label=f"tube |e| = {delta:g} m")
    ax.plot(inner[:, 0], inner[:, 1], color="grey", ls="--", lw=1)
    step = _every(series.t.size)
    for k, name in enumerate(series.names):
        (line,) = ax.plot(series.x[::step, k], series.y[::step, k], lw=1, label=name)
        ax.plot(series.x[0, k], series.y[0, k], "o", color=line.get_color(), ms=7)
        ax.plot(series.x[-1, k], series.y[-1, k], "s", color=line.get_color(), ms=7)
    ax.plot(geo["contact_x"], geo["contact_y"], color="black", lw=1, ls="-.", label="curve",
            zorder=3)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Trajectories (o start, \u25a0 end)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize="small")
    return _save(fig, path)


def plot_turn_rates(series: SwarmSeries, u_max: float | None, path: Path) -> Path:
    """Turn rates u_k (rad/s) over time, with the +-u_max limit if given."""
    fig = Figure(figsize=(9, 4.5))
    ax = fig.add_subplot()
    step = _every(series.t.size)
    for k, name in enumerate(series.names):
        ax.plot(series.t[::step], series.u[::step, k], lw=1, label=name)
    if u_max is not None:
        for sign in (1, -1):
            ax.axhline(sign * u_max, color="red", ls=":", lw=1)
        ax.text(series.t[0], u_max, f" u_max = {u_max:.3g} rad/s", color="red", va="bottom")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("u (rad/s)")
    ax.set_title("Turn rates")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    fig.tight_layout()
    return _save(fig, path)


def plot_phase_gaps(series: SwarmSeries, threshold: float, path: Path) -> Path:
    """Phase gaps (rad) with 2 pi / N; below, |p| and the gap error (log scale).

    Each agent's line is its gap to the next agent ahead in phase (the sorted
    gaps, each owned by the agent behind it).
    """
    fig = Figure(figsize=(9, 7))
    top, bottom = fig.subplots(2, 1, sharex=True)
    step = _every(series.t.size)
    t = series.t[::step]
    psi = series.psi[::step]
    n = len(series.names)
    gaps = gaps_ahead(psi)
    for k, name in enumerate(series.names):
        top.plot(t, gaps[:, k], lw=1, label=f"{name} to next")
    top.axhline(2 * math.pi / n, color="black", ls="--", lw=1, label="2\u03c0/N")
    top.set_ylabel("phase gap to next agent (rad)")
    top.set_title("Phase gaps")
    top.grid(alpha=0.3)
    top.legend(loc="upper right", fontsize="small", ncol=min(n + 1, 6))
    floor = 1e-12
    bottom.semilogy(t, np.maximum(order_parameter(psi), floor), lw=1, label="|p|")
    bottom.semilogy(t, np.maximum(gap_error(psi), floor), lw=1, label="max |gap - 2\u03c0/N| (rad)")
    bottom.axhline(threshold, color="grey", ls=":", lw=1, label=f"{threshold:g} rad")
    bottom.set_xlabel("t (s)")
    bottom.grid(alpha=0.3, which="both")
    bottom.legend(loc="upper right", fontsize="small")
    fig.tight_layout()
    return _save(fig, path)
