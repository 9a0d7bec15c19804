"""Figures a researcher can put in a paper: keys that scale, nothing drawn over, every
plotted quantity defined, the travel direction shown, the paper's three kinds together."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.legend import Legend
from phasebal.analysis import BALANCED_THRESHOLD_RAD, summarize, swarm_series
from phasebal.core import Curve, CurveSpec
from phasebal.plots import (
    LEGEND_MAX_AGENTS,
    agent_colours,
    captions_markdown,
    phase_gaps_figure,
    report_figure,
    trajectories_figure,
    turn_rates_figure,
)
from phasebal.telemetry import Telemetry

TWO_PI = 2 * math.pi
T = np.arange(0.0, 20.0001, 0.05)


def circle_run(n: int, direction: str = "ccw", radius: float = 2.0):
    """Agents on a circle at 1 m/s, phases converging to equal spacing; (series, curve, summary)."""
    sign = 1.0 if direction == "ccw" else -1.0
    offsets = TWO_PI * np.arange(n) / n + 0.4 * np.sin(np.arange(n)) * np.exp(-T[:, None] / 3)
    angle = sign * T[:, None] / radius + offsets  # position angle on the circle
    r = radius + 0.3 * np.exp(-T[:, None]) * np.cos(np.arange(n))
    x, y = r * np.cos(angle), r * np.sin(angle)
    theta = angle + sign * math.pi / 2
    tel = Telemetry({
        "t": np.repeat(T, n), "agent": np.tile(np.array([f"cf{k + 1}" for k in range(n)]),
                                               T.size),
        "x": x.ravel(), "y": y.ravel(), "theta": theta.ravel(),
        "psi": np.mod(sign * angle, TWO_PI).ravel(),
        "u": (sign / radius + 0.1 * np.exp(-T[:, None]) * np.ones(n)).ravel(),
        "e": np.abs(r - radius).ravel(),
    })
    curve = Curve(CurveSpec("circle", radius, radius, direction=direction))
    summary = summarize(tel, delta=1.0, u_max=1.5 / radius)
    return swarm_series(tel), curve, summary


def figures(n: int, direction: str = "ccw"):
    series, curve, summary = circle_run(n, direction)
    return {
        "trajectories": trajectories_figure(series, curve, 1.0),
        "turn_rates": turn_rates_figure(series, summary["u_max_effective"], summary),
        "phase_gaps": phase_gaps_figure(series, BALANCED_THRESHOLD_RAD, summary),
        "report": report_figure(series, curve, 1.0, summary["u_max_effective"], summary,
                                "title"),
    }


def drawn(fig):
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return canvas.get_renderer()


def _overlap(a, b) -> bool:
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


@pytest.mark.parametrize("n", [1, LEGEND_MAX_AGENTS, 64])
def test_that_figures_draw_without_warnings_and_keys_never_cover_the_axes(n):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # matplotlib's "legend too large", layout warnings
        for name, fig in figures(n).items():
            renderer = drawn(fig)
            legends = [a for a in fig.legends] + [ax.get_legend() for ax in fig.axes
                                                   if ax.get_legend() is not None]
            agent_axes = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
            for legend in fig.legends:  # the agents' key sits outside every plot
                box = legend.get_window_extent(renderer)
                for ax in agent_axes:
                    assert not _overlap(box, ax.get_window_extent(renderer)), (n, name)
                labels = [t.get_text() for t in legend.get_texts()]
                if n > LEGEND_MAX_AGENTS:
                    assert not any(label.startswith("cf") for label in labels), (n, name)
            colour_bars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
            assert len(colour_bars) == (1 if n > LEGEND_MAX_AGENTS else 0), (n, name)
            assert all(isinstance(legend, Legend) for legend in legends)


def test_that_few_agents_are_named_in_the_legend_and_many_get_a_colour_bar():
    assert not agent_colours([f"cf{k}" for k in range(LEGEND_MAX_AGENTS)]).colour_bar
    many = agent_colours([f"cf{k}" for k in range(64)])
    assert many.colour_bar and len(set(map(tuple, many.colours))) == 64
    fig = figures(3)["turn_rates"]
    drawn(fig)
    (legend,) = fig.legends
    assert [t.get_text() for t in legend.get_texts()][-3:] == ["cf1", "cf2", "cf3"]


def test_that_the_u_max_limit_is_labelled_in_the_key_not_on_its_line():
    fig = figures(3)["turn_rates"]
    drawn(fig)
    (ax,) = fig.axes
    assert len(ax.texts) == 0  # no label drawn across the plot
    (legend,) = fig.legends
    assert any("u_max" in t.get_text() and "rad/s" in t.get_text() for t in legend.get_texts())
    low, high = ax.get_ylim()
    assert low < -0.75 < 0.75 < high  # both limits inside the axes (u_max = 0.75 rad/s)


@pytest.mark.parametrize("direction", ["ccw", "cw"])
def test_that_the_curve_arrows_point_the_way_the_swarm_travels(direction):
    fig = figures(3, direction)["trajectories"]
    drawn(fig)
    (ax,) = [a for a in fig.axes if a.get_label() != "<colorbar>"]
    black = [a for a in ax.texts if a.arrow_patch is not None
             and a.arrow_patch.get_edgecolor()[:3] == (0.0, 0.0, 0.0)]
    assert len(black) >= 6
    for arrow in black:
        (hx, hy), (tx, ty) = arrow.xy, arrow.xyann
        turn = tx * (hy - ty) - ty * (hx - tx)  # (tail x step) about the centre
        assert (turn > 0) == (direction == "ccw"), (arrow.xy, arrow.xyann)


def test_that_every_plotted_quantity_is_defined_in_the_captions():
    _, _, summary = circle_run(3)
    text = captions_markdown(summary, "a run")
    for figure in ("trajectories.png", "turn_rates.png", "phase_gaps.png", "report.png"):
        assert f"## {figure}" in text
    for definition in ("|p| = |(1/N) sum_k exp(i psi_k)|", "max_j |gap_j - 2 pi / N|",
                       "2 pi / N", "u_max = +-0.75 rad/s", "delta = 1 m", "travel direction",
                       f"{summary['balanced_window_s']:g} s window", "psi_k", "e_k"):
        assert definition in text, definition
    assert summary["clock_note"] in text


def test_that_the_figures_label_what_they_plot():
    figs = figures(3)
    drawn(figs["phase_gaps"])
    top, bottom = [a for a in figs["phase_gaps"].axes if a.get_label() != "<colorbar>"]
    labels = [t.get_text() for t in bottom.get_legend().get_texts()]
    assert any(label.startswith("order parameter |p| = ") for label in labels)
    assert any(label.startswith("gap error max") for label in labels)
    assert any(label.startswith("balanced from") for label in labels)
    report = [a for a in figs["report"].axes if a.get_label() != "<colorbar>"]
    assert [a.get_title().split(" (")[0] for a in report] == [
        "Trajectories in the tube", "Turn rates u_k", "Phase gaps"]
