"""The live terminal view of a flight (rich): one row per drone, refreshed by the flight thread."""

from __future__ import annotations

import math
from dataclasses import dataclass

from rich.console import Console
from rich.live import Live
from rich.table import Table
from rich.text import Text


@dataclass(frozen=True)
class DroneRow:
    """What the view shows of one drone.

    ``battery_v`` V, ``e_over_delta`` |e| / delta (RUN), ``gap_rad`` gap to the
    next drone ahead in phase, ``link_pct`` log packets received / expected,
    ``pose_age_s`` age of its last MoCap pose sent, ``position`` the drone's
    own positioning (Lighthouse / Loco: the estimator's std. dev. and the
    system's health, e.g. ``3 mm, 2 BS``; empty with MoCap).
    """

    name: str
    state: str
    battery_v: float
    e_over_delta: float
    gap_rad: float
    link_pct: float
    pose_age_s: float
    last_error: str
    position: str = ""


def _num(value: float, fmt: str) -> str:
    return format(value, fmt) if math.isfinite(value) else "-"


def render(phase: str, elapsed_s: float, rows: list[DroneRow], note: str = "") -> Table:
    """The table for one refresh."""
    title = f"phasebal fly - {phase} - {elapsed_s:5.1f} s" + (f" - {note}" if note else "")
    table = Table(title=title, title_justify="left")
    onboard = any(r.position for r in rows)
    columns = ["drone", "state", "battery V", "|e|/delta", "gap rad", "link %",
               "position" if onboard else "pose age s", "last error"]
    for col in columns:
        table.add_column(col, justify="right" if col not in ("drone", "state", "last error")
                         else "left")
    for r in rows:
        style = "red" if r.state in ("ABORT", "LOST") else ""
        table.add_row(
            Text(r.name), Text(r.state, style=style), _num(r.battery_v, ".2f"),
            _num(r.e_over_delta, ".2f"), _num(r.gap_rad, ".3f"), _num(r.link_pct, ".0f"),
            Text(r.position) if onboard else _num(r.pose_age_s, ".2f"), Text(r.last_error),
        )
    return table


class LiveView:
    """A rich ``Live`` display; :meth:`update` redraws it (no thread of its own)."""

    def __init__(self, console: Console, enabled: bool = True):
        self.console = console
        self.enabled = enabled and console.is_terminal
        self._live: Live | None = None

    def __enter__(self) -> LiveView:
        if self.enabled:
            self._live = Live(console=self.console, auto_refresh=False, transient=False)
            self._live.__enter__()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._live is not None:
            self._live.__exit__(None, None, None)
            self._live = None

    def update(self, table: Table) -> None:
        """Show ``table`` now."""
        if self._live is not None:
            self._live.update(table, refresh=True)
