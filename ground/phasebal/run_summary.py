"""The run summary as the commands print it (``sim``, ``fly``, ``report``, ``demo``).

A table of the headline metrics of summary.json, whether the tube guarantee
held and the run was balanced, and where the report is.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table
from rich.text import Text

from .run_dir import TELEMETRY_FILE

_out = Console(highlight=False)


def _fmt(value: float | None, unit: str = "", digits: int = 3) -> str:
    if value is None:
        return "never"
    return f"{value:.{digits}g}{(' ' + unit) if unit else ''}"


def _when(summary: dict[str, Any], key: str) -> str:
    """A time of the summary on the run's clock, and counted from the first analysed sample."""
    at = summary[f"{key}_s"]
    if at is None or summary["t_start_s"] == 0.0:
        return _fmt(at, "s")
    return f"{_fmt(at, 's')} (maneuver +{_fmt(summary[f'{key}_after_start_s'], 's')})"


def print_run_summary(summary: dict[str, Any], out_dir: Path) -> None:
    """Print the summary table of a run whose report is in ``out_dir``."""
    table = Table(title="phasebal run", show_header=True, title_justify="left",
                  caption=f"times on the {summary['clock']} clock: {summary['clock_note']}",
                  caption_justify="left")
    table.add_column("result")
    table.add_column("value", justify="right")
    rows = [
        ("order parameter |p| at end", _fmt(summary["order_parameter_final"])),
        ("max gap error at end", _fmt(summary["max_gap_error_final"], "rad")),
        (f"balanced from (gap error < {summary['balanced_threshold_rad']:g} rad, "
         f"{summary['balanced_window_s']:g} s)", _when(summary, "t_balanced")),
        ("max |e| / delta over the run", _fmt(summary["max_e_over_delta"])),
        ("max |e| at end", _fmt(summary["max_e_final_m"], "m")),
        (f"mean u, last {summary['u_window_s']:g} s", _fmt(summary["u_last_window"]["mean"],
                                                            "rad/s")),
        ("u_max in effect", _fmt(summary["u_max_effective"], "rad/s")),
    ]
    for name, agent in summary["agents"].items():
        rows.append((f"{name}: initial |e|", _fmt(agent["initial_e"], "m")))
    for label, value in rows:
        table.add_row(Text(label), Text(value))
    _out.print(table)
    held = summary["max_e_over_delta"] < 1.0
    _out.print(Text(
        f"Tube guarantee {'held' if held else 'VIOLATED'}; "
        + ("balanced." if summary["t_balanced_s"] is not None else "not balanced by the end."),
    ))
    files = ", ".join([TELEMETRY_FILE, *summary["files"]])
    _out.print(Text(f"Report written to {out_dir}/ ({files})"), soft_wrap=True)
