"""Plots of a run, drawn off-screen (matplotlib Agg, no pyplot state).

- ``trajectories.png``: the paths in the world frame inside the tube: the
  curve with arrows in the travel direction, the tube's edge (|e| = delta),
  each agent's start (o) and end (an arrowhead along its final heading);
- ``turn_rates.png``: the turn rates u_k over time with the +-u_max limit;
- ``phase_gaps.png``: above, each agent's phase gap to the next agent ahead
  with the equal spacing 2 pi / N; below (log scale), the order parameter
  |p| and the gap error, the balance threshold and the window that decided
  "balanced from";
- ``report.png``: the paper's three kinds (trajectories in the tube, turn
  rates, phase gaps) side by side;
- ``figures.md``: the caption of each figure, defining every plotted quantity.

Up to :data:`LEGEND_MAX_AGENTS` agents get a legend, outside the axes; more
get colours from a colour map in swarm order and a colour bar, so a 64-agent
figure stays readable. Inputs are a :class:`~phasebal.analysis.SwarmSeries`,
the configured C curve and the run's summary.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from scipy.spatial import cKDTree

from .analysis import SwarmSeries, gap_error, gaps_ahead, order_parameter
from .core import Curve

#: Headings sampled to draw the curve and the tube boundary.
_CURVE_SAMPLES = 1440
#: Points per line at most (long runs are decimated for drawing only).
_MAX_POINTS = 6000
#: Up to this many agents the figures carry a legend; above it, a colour bar.
LEGEND_MAX_AGENTS = 10
#: Arrows drawn along the curve to show the travel direction.
_DIRECTION_ARROWS = 8
#: File names of the figures and of their captions.
FIGURE_FILES = ("trajectories.png", "turn_rates.png", "phase_gaps.png", "report.png")
CAPTIONS_FILE = "figures.md"

_TWO_PI = "2\u03c0"
#: "Balanced from" marks: a grey no agent colour uses (tab10's grey is its 8th colour, so
#: a darker one).
_BALANCED_COLOUR = "0.3"


def _every(n: int) -> int:
    return max(1, int(math.ceil(n / _MAX_POINTS)))


def _save(fig: Figure, path: Path) -> Path:
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=120)
    return path


@dataclass(frozen=True)
class AgentColours:
    """One colour per agent, in swarm order, and how the figure names them."""

    names: list[str]
    colours: list[tuple[float, float, float, float]]
    colour_bar: bool

    @property
    def width(self) -> float:
        """Line width: thinner when many lines share the axes."""
        return 1.2 if not self.colour_bar else 0.7

    def mappable(self) -> ScalarMappable:
        """The colour bar's scale: agent index 1..N in swarm order."""
        n = len(self.names)
        return ScalarMappable(norm=Normalize(1, max(n, 2)), cmap=colormaps["viridis"])


def agent_colours(names: Sequence[str]) -> AgentColours:
    """Distinct colours up to :data:`LEGEND_MAX_AGENTS` agents, a colour map above."""
    names = list(names)
    n = len(names)
    if n <= LEGEND_MAX_AGENTS:
        tab = colormaps["tab10"]
        return AgentColours(names, [tab(k) for k in range(n)], colour_bar=False)
    cmap, norm = colormaps["viridis"], Normalize(1, n)
    return AgentColours(names, [cmap(norm(k + 1)) for k in range(n)], colour_bar=True)


def _agents_key(fig: Figure, axes: Any, style: AgentColours,
                extra: Sequence[Line2D] = ()) -> None:
    """The legend (few agents) or the colour bar (many), outside the axes on the right."""
    handles = list(extra)
    if not style.colour_bar:
        handles += [Line2D([], [], color=c, lw=1.5, label=name)
                    for name, c in zip(style.names, style.colours, strict=True)]
    elif handles:
        handles.append(Line2D([], [], color="none", label="agents: colour bar"))
    if handles:
        fig.legend(handles=handles, loc="outside right upper", fontsize="small",
                   frameon=False)
    if style.colour_bar:
        n = len(style.names)
        ticks = sorted({1, (n + 1) // 2, n})
        bar = fig.colorbar(style.mappable(), ax=axes, location="right", shrink=0.8,
                           ticks=ticks, pad=0.02)
        bar.set_label("agent, in swarm order")
        bar.ax.set_yticklabels([f"{k}: {style.names[k - 1]}" for k in ticks])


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


def _arrow(ax: Axes, at: tuple[float, float], heading: float, length: float, colour: Any,
           width: float = 1.0, zorder: int = 4) -> None:
    tail = (at[0] - length * math.cos(heading), at[1] - length * math.sin(heading))
    ax.annotate("", xy=at, xytext=tail, zorder=zorder,
                arrowprops=dict(arrowstyle="-|>", color=colour, lw=width,
                                mutation_scale=10 + 2 * width, shrinkA=0, shrinkB=0))


def draw_trajectories(ax: Axes, series: SwarmSeries, curve: Curve, delta: float,
                      style: AgentColours) -> list[Line2D]:
    """Paths, curve with travel-direction arrows, tube edge; returns the key's extra entries."""
    theta = np.linspace(0.0, 2 * math.pi, _CURVE_SAMPLES + 1)
    geo = curve.evaluate(theta)
    outer, inner = tube_boundary(curve, delta)
    ax.plot(outer[:, 0], outer[:, 1], color="grey", ls="--", lw=1)
    ax.plot(inner[:, 0], inner[:, 1], color="grey", ls="--", lw=1)
    step = _every(series.t.size)
    size = max(np.ptp(geo["contact_x"]), np.ptp(geo["contact_y"])) + 2 * delta
    for k, colour in enumerate(style.colours):
        ax.plot(series.x[::step, k], series.y[::step, k], lw=style.width, color=colour)
        ax.plot(series.x[0, k], series.y[0, k], "o", color=colour, ms=5 if style.colour_bar
                else 7, mfc="white", mew=1.5)
        _arrow(ax, (series.x[-1, k], series.y[-1, k]), float(series.theta[-1, k]), 0.04 * size,
               colour, width=1.2, zorder=5)
    ax.plot(geo["contact_x"], geo["contact_y"], color="black", lw=1, ls="-.", zorder=3)
    # The contact point of heading theta is where the curve's tangent, in the travel
    # direction, is theta: an arrow along theta there points the way the swarm flies.
    for h in np.linspace(0.0, 2 * math.pi, _DIRECTION_ARROWS, endpoint=False) + 0.3:
        p = curve.evaluate(np.array([h]))
        _arrow(ax, (float(p["contact_x"][0]), float(p["contact_y"][0])), float(h), 0.06 * size,
               "black", width=1.4, zorder=6)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m, world frame)")
    ax.set_ylabel("y (m, world frame)")
    ax.set_title(f"Trajectories in the tube (|e| < \u03b4 = {delta:g} m)")
    ax.grid(alpha=0.3)
    return [
        Line2D([], [], color="black", lw=1, ls="-.", marker=">", ms=6,
               label="curve, \u25b6 travel direction"),
        Line2D([], [], color="grey", lw=1, ls="--", label=f"tube edge |e| = \u03b4 = {delta:g} m"),
        Line2D([], [], color="black", ls="none", marker="o", mfc="white", label="start"),
        Line2D([], [], color="black", ls="none", marker=">", label="end (final heading)"),
    ]


def draw_turn_rates(ax: Axes, series: SwarmSeries, u_max: float | None,
                    style: AgentColours, time_label: str) -> list[Line2D]:
    """Turn rates u_k (rad/s) with the +-u_max limit; returns the key's extra entries."""
    step = _every(series.t.size)
    for k, colour in enumerate(style.colours):
        ax.plot(series.t[::step], series.u[::step, k], lw=style.width, color=colour)
    extra = []
    if u_max is not None:
        for sign in (1, -1):
            ax.axhline(sign * u_max, color="red", ls=":", lw=1.2)
        low, high = ax.get_ylim()
        ax.set_ylim(min(low, -1.15 * u_max), max(high, 1.15 * u_max))
        extra.append(Line2D([], [], color="red", ls=":", lw=1.2,
                            label=f"\u00b1u_max = \u00b1{u_max:.3g} rad/s (limit)"))
    ax.set_xlabel(time_label)
    ax.set_ylabel("turn rate u (rad/s, + = counter-clockwise)")
    ax.set_title("Turn rates u_k")
    ax.grid(alpha=0.3)
    return extra


def draw_phase_gaps(ax: Axes, series: SwarmSeries, style: AgentColours,
                    time_label: str) -> list[Line2D]:
    """Each agent's gap (rad) to the next agent ahead in phase, with 2 pi / N."""
    step = _every(series.t.size)
    t = series.t[::step]
    gaps = gaps_ahead(series.psi[::step])
    # A gap changes owner when an agent overtakes another: break the line there instead of
    # drawing a vertical stroke.
    n = len(series.names)
    jumps = np.abs(np.diff(gaps, axis=0)) > math.pi / n
    gaps[1:][jumps] = np.nan
    for k, colour in enumerate(style.colours):
        ax.plot(t, gaps[:, k], lw=style.width, color=colour)
    ax.axhline(2 * math.pi / n, color="black", ls="--", lw=1)
    ax.set_xlabel(time_label)
    ax.set_ylabel("phase gap to the next agent ahead (rad)")
    ax.set_title("Phase gaps")
    ax.grid(alpha=0.3)
    return [Line2D([], [], color="black", ls="--", lw=1,
                   label=f"{_TWO_PI}/N = {2 * math.pi / n:.3g} rad (equal spacing)")]


def draw_balance(ax: Axes, series: SwarmSeries, threshold: float, t_balanced: float | None,
                 window_s: float, time_label: str) -> None:
    """|p| and the gap error (log scale), the threshold and the window of "balanced from"."""
    step = _every(series.t.size)
    t = series.t[::step]
    psi = series.psi[::step]
    floor = 1e-12
    ax.semilogy(t, np.maximum(order_parameter(psi), floor), lw=1, color="tab:blue",
                label="order parameter |p| = |(1/N) \u03a3\u2096 exp(i\u03c8\u2096)|")
    ax.semilogy(t, np.maximum(gap_error(psi), floor), lw=1, color="tab:orange",
                label=f"gap error max\u2c7c |gap\u2c7c \u2212 {_TWO_PI}/N| (rad)")
    ax.axhline(threshold, color="grey", ls=":", lw=1.2,
               label=f"balance threshold {threshold:g} rad")
    if t_balanced is not None:
        ax.axvspan(t_balanced, t_balanced + window_s, color=_BALANCED_COLOUR, alpha=0.18, lw=0,
                   label=f"balanced from {t_balanced:.1f} s: first {window_s:g} s window "
                         "below the threshold")
    ax.set_xlabel(time_label)
    ax.set_ylabel("|p| (-), gap error (rad)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper right", fontsize="small", framealpha=0.9)


def _time_label(summary: Mapping[str, Any]) -> str:
    clock = summary.get("clock", "sim")
    return "t (s since the flight began)" if clock == "flight" else "t (s since the start)"


def trajectories_figure(series: SwarmSeries, curve: Curve, delta: float) -> Figure:
    """The figure of trajectories.png."""
    style = agent_colours(series.names)
    fig = Figure(figsize=(9, 7), layout="constrained")
    ax = fig.add_subplot()
    _agents_key(fig, ax, style, draw_trajectories(ax, series, curve, delta, style))
    return fig


def turn_rates_figure(series: SwarmSeries, u_max: float | None,
                      summary: Mapping[str, Any] | None = None) -> Figure:
    """The figure of turn_rates.png."""
    style = agent_colours(series.names)
    fig = Figure(figsize=(10, 4.5), layout="constrained")
    ax = fig.add_subplot()
    extra = draw_turn_rates(ax, series, u_max, style, _time_label(summary or {}))
    _agents_key(fig, ax, style, extra)
    return fig


def phase_gaps_figure(series: SwarmSeries, threshold: float,
                      summary: Mapping[str, Any] | None = None) -> Figure:
    """The figure of phase_gaps.png."""
    summary = summary or {}
    style = agent_colours(series.names)
    fig = Figure(figsize=(10, 7.5), layout="constrained")
    top, bottom = fig.subplots(2, 1, sharex=True)
    label = _time_label(summary)
    extra = draw_phase_gaps(top, series, style, label)
    top.set_xlabel("")
    draw_balance(bottom, series, threshold, summary.get("t_balanced_s"),
                 summary.get("balanced_window_s", 0.0), label)
    _agents_key(fig, [top, bottom], style, extra)
    return fig


def report_figure(series: SwarmSeries, curve: Curve, delta: float, u_max: float | None,
                  summary: Mapping[str, Any], title: str = "") -> Figure:
    """The figure of report.png: trajectories in the tube, turn rates, phase gaps."""
    style = agent_colours(series.names)
    fig = Figure(figsize=(19, 6.2), layout="constrained")
    axes = fig.subplots(1, 3, width_ratios=[1.0, 1.15, 1.15])
    label = _time_label(summary)
    extra = draw_trajectories(axes[0], series, curve, delta, style)
    extra += draw_turn_rates(axes[1], series, u_max, style, label)
    extra += draw_phase_gaps(axes[2], series, style, label)
    t_balanced = summary.get("t_balanced_s")
    if t_balanced is not None:
        for ax in axes[1:]:
            ax.axvline(t_balanced, color=_BALANCED_COLOUR, lw=1.5, ls="-", zorder=1)
        extra.append(Line2D([], [], color=_BALANCED_COLOUR, lw=1.5,
                            label=f"balanced from {t_balanced:.1f} s"))
    _agents_key(fig, list(axes), style, extra)
    if title:
        fig.suptitle(title)
    return fig


def plot_trajectories(series: SwarmSeries, curve: Curve, delta: float, path: Path) -> Path:
    """Write trajectories.png (see the module docstring)."""
    return _save(trajectories_figure(series, curve, delta), path)


def plot_turn_rates(series: SwarmSeries, u_max: float | None, path: Path,
                    summary: Mapping[str, Any] | None = None) -> Path:
    """Write turn_rates.png (see the module docstring)."""
    return _save(turn_rates_figure(series, u_max, summary), path)


def plot_phase_gaps(series: SwarmSeries, threshold: float, path: Path,
                    summary: Mapping[str, Any] | None = None) -> Path:
    """Write phase_gaps.png (see the module docstring)."""
    return _save(phase_gaps_figure(series, threshold, summary), path)


def plot_report(series: SwarmSeries, curve: Curve, delta: float, u_max: float | None,
                summary: Mapping[str, Any], path: Path, title: str = "") -> Path:
    """Write report.png (see the module docstring)."""
    return _save(report_figure(series, curve, delta, u_max, summary, title), path)


def captions_markdown(summary: Mapping[str, Any], title: str = "") -> str:
    """figures.md: what each figure shows and the definition of every plotted quantity."""
    n = summary.get("n_agents", 0)
    delta = summary.get("delta_m")
    threshold = summary.get("balanced_threshold_rad")
    window = summary.get("balanced_window_s")
    median = summary.get("balanced_median_s", 0.0)
    u_max = summary.get("u_max_effective")
    clock = summary.get("clock_note", "s since the start of the run")
    key = ("a legend names each agent" if n <= LEGEND_MAX_AGENTS else
           "colours follow the swarm order (colour bar: agent index and name)")
    return "\n".join([
        f"# Figures{': ' + title if title else ''}",
        "",
        f"{n} agents; {key}. Time t: {clock}. Symbols: psi_k is agent k's curve phase "
        "psi = 2 pi sigma / Gamma (sigma the arc length of its contact point, Gamma the "
        "perimeter; rad in [0, 2 pi)); e_k its offset "
        "(m) from the contact point of its heading (the curve point whose tangent, in the "
        "travel direction, is the agent's heading); N the number of agents.",
        "",
        "## trajectories.png",
        "",
        f"Paths of the agents in the world frame (x, y in m). Dash-dot black: the curve, "
        f"with arrows in the travel direction. Dashed grey: the tube's edge, the positions "
        f"at |e| = delta = {delta:g} m from the curve; the law keeps every agent inside "
        "(|e| < delta). Circles: starts; arrowheads: ends, along each agent's final "
        "heading.",
        "",
        "## turn_rates.png",
        "",
        "Commanded turn rate u_k (rad/s, positive counter-clockwise) of each agent over time."
        + (f" Dotted red: the saturation limit +-u_max = +-{u_max:.3g} rad/s." if u_max
           is not None else ""),
        "",
        "## phase_gaps.png",
        "",
        "Above: the phase gap (rad) from each agent to the next agent ahead in phase, "
        "(psi_next - psi_k) mod 2 pi; the N gaps sum to 2 pi. Dashed: 2 pi / N, the gap of "
        "equal spacing (the balanced, splay state). Below, log scale: the order parameter "
        "|p| = |(1/N) sum_k exp(i psi_k)| (0 when the phases cancel, 1 when synchronised; "
        "|p| = 0 alone does not mean equal spacing for N >= 4) and the gap error "
        "max_j |gap_j - 2 pi / N| (rad; 0 exactly at equal spacing). Dotted grey: the "
        f"balance threshold {threshold:g} rad; grey band: the first {window:g} s window "
        f"over which the gap error (its centred {median:g} s running median) stays below "
        "it, whose start is \"balanced from\".",
        "",
        "## report.png",
        "",
        "The three kinds side by side, as in the paper: trajectories in the tube, turn "
        "rates and phase gaps, with \"balanced from\" marked (dark grey line).",
        "",
    ])
