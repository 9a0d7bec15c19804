"""The report of a run, written into its run directory: summary.json, the figures, captions.

The same report for every run (``phasebal sim``, ``sim --stack app``,
``fly``, ``demo``, ``report``): :mod:`phasebal.analysis` computes the
metrics, :mod:`phasebal.plots` draws them, this module writes both.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .analysis import BALANCED_THRESHOLD_RAD, summarize, swarm_series
from .run_dir import SUMMARY_FILE

if TYPE_CHECKING:
    from .mission import Mission
    from .telemetry import Telemetry


def run_title(mission: Mission, n_agents: int) -> str:
    """A one-line title of the run for figures: mission, N, curve, gains."""
    c, law = mission.values["curve"], mission.values["law"]
    shape = (f"circle r = {c['radius']:g} m" if c["kind"] == "circle"
             else f"ellipse a = {c['a']:g} m, b = {c['b']:g} m")
    name = mission.path.name if mission.path else "mission"
    return (f"{name}: {n_agents} agents, {shape}, {c['direction']}, v = {law['speed']:g} m/s, "
            f"Kc = {law['Kc']:g} m, K = {law['K']:g}, \u03b4 = {law['delta']:g} m, "
            f"{law['rate_hz']:g} Hz")


def write_summary(summary: dict[str, Any], out_dir: str | Path, **json_options: Any) -> None:
    """Write ``summary`` as the run directory's summary.json."""
    text = json.dumps(summary, indent=2, **json_options) + "\n"
    (Path(out_dir) / SUMMARY_FILE).write_text(text, encoding="utf-8")


def write_report(telemetry: Telemetry, mission: Mission, out_dir: str | Path) -> dict[str, Any]:
    """Summarize a run of ``mission``, write summary.json, the figures and their captions.

    Returns the summary (with ``"files"``: the names written, telemetry.csv
    excluded). ``out_dir`` must exist.
    """
    from . import plots  # matplotlib is imported only when figures are drawn
    from .core import Law

    out_dir = Path(out_dir)
    law = Law(mission.law)
    summary = summarize(
        telemetry,
        delta=mission.law.delta,
        u_max=law.u_max,
        parameters=mission.parameters(),
    )
    series = swarm_series(telemetry)
    title = run_title(mission, len(series.names))
    delta = mission.law.delta
    trajectories, turn_rates, phase_gaps, report = (out_dir / n for n in plots.FIGURE_FILES)
    plots.plot_trajectories(series, law.curve, delta, trajectories)
    plots.plot_turn_rates(series, law.u_max, turn_rates, summary)
    plots.plot_phase_gaps(series, BALANCED_THRESHOLD_RAD, phase_gaps, summary)
    plots.plot_report(series, law.curve, delta, law.u_max, summary, report, title)
    (out_dir / plots.CAPTIONS_FILE).write_text(plots.captions_markdown(summary, title),
                                               encoding="utf-8")
    summary["files"] = [SUMMARY_FILE, *plots.FIGURE_FILES, plots.CAPTIONS_FILE]
    write_summary(summary, out_dir)
    return summary
