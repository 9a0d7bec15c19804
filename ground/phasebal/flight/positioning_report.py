"""The positioning part of a flight's report: health over the flight, uncertainty beside |e|.

A flight records ``positioning.csv`` (:class:`~phasebal.flight.positioning.PositioningLog`):
per drone and sample, the system, the estimator's position std. dev.
(``std_m``, from ``kalman.varX/Y/Z``) and the system's health values
(Lighthouse ``lighthouse.bsActive`` / ``status``, Loco ``loco.mode`` /
``ranging.state`` / ``tdoaEngine.stEst``). :func:`positioning_section` sums it
up per drone (over the whole flight and over RUN) and draws
``uncertainty.png``: |e| (m) against time above, the std. dev. against time
below, on one time axis, with the tube's delta and the mission's hold and land
bounds (``positioning.std_max_m`` and twice it).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..plots import agent_colours

POSITIONING_FILE = "positioning.csv"
UNCERTAINTY_PLOT = "uncertainty.png"


def read_positioning(path: Path) -> dict[str, dict[str, np.ndarray]]:
    """Columns of positioning.csv per agent (numbers; empty cells NaN)."""
    out: dict[str, dict[str, list[float]]] = {}
    with path.open(encoding="utf-8", newline="") as f:
        for row in csv.DictReader(f):
            cols = out.setdefault(row["agent"], {})
            for key, value in row.items():
                if key in ("agent", "system"):
                    continue
                try:
                    cols.setdefault(key, []).append(float(value))
                except (TypeError, ValueError):
                    cols.setdefault(key, []).append(math.nan)
    return {a: {k: np.asarray(v, dtype=float) for k, v in cols.items()} for a, cols in out.items()}


def _bits(values: np.ndarray) -> np.ndarray:
    return np.array([bin(int(v)).count("1") if math.isfinite(v) else 0 for v in values])


def _stats(cols: Mapping[str, np.ndarray], mask: np.ndarray, system: str) -> dict[str, Any]:
    std = cols["std_m"][mask]
    std = std[np.isfinite(std)]
    out: dict[str, Any] = {"samples": int(mask.sum())}
    if std.size:
        out.update(std_median_m=float(np.median(std)), std_max_m=float(std.max()))
    if system == "lighthouse" and "lighthouse.bsActive" in cols:
        active = _bits(cols["lighthouse.bsActive"][mask])
        status = cols["lighthouse.status"][mask]
        if active.size:
            out.update(base_stations_active_min=int(active.min()),
                       status_to_estimator_fraction=float(np.mean(status == 2)))
    if system == "loco" and "tdoaEngine.stEst" in cols:
        rate = cols["tdoaEngine.stEst"][mask]
        if rate.size:
            out.update(tdoa_rate_min=float(np.nanmin(rate)),
                       tdoa_rate_median=float(np.nanmedian(rate)))
        anchors = _bits(cols["ranging.state"][mask])
        if anchors.size and anchors.max() > 0:
            out.update(twr_anchors_min=int(anchors.min()))
    return out


def _run_mask(t: np.ndarray, windows: list[tuple[float, float]]) -> np.ndarray:
    mask = np.zeros(t.shape, dtype=bool)
    for lo, hi in windows:
        mask |= (t >= lo) & (t <= hi)
    return mask


def _run_windows(telemetry: Any, agent: str) -> list[tuple[float, float]]:
    """Spans of RUN rows of one agent in the telemetry (s)."""
    if telemetry is None or "state" not in telemetry.columns:
        return []
    mine = telemetry["agent"] == agent
    t = telemetry["t"][mine].astype(float)
    run = telemetry["state"][mine] == "RUN"
    if not np.any(run):
        return []
    return [(float(t[run].min()), float(t[run].max()))]


def positioning_section(run_dir: Path, mission: Any, telemetry: Any = None
                        ) -> tuple[dict[str, Any] | None, list[str]]:
    """The summary's ``positioning`` entry and the files written (none without the CSV)."""
    path = run_dir / POSITIONING_FILE
    if not path.exists():
        return None, []
    p = mission.values["positioning"]
    system = p["system"]
    data = read_positioning(path)
    drones = {}
    for agent, cols in data.items():
        t = cols["t"]
        windows = _run_windows(telemetry, agent)
        drones[agent] = {"flight": _stats(cols, np.ones(t.shape, dtype=bool), system),
                         "run": _stats(cols, _run_mask(t, windows), system) if windows else None}
    section = {"system": system, "std_max_m": p.get("std_max_m"), "drones": drones}
    files = []
    if data:
        plot_uncertainty(data, telemetry, mission, run_dir / UNCERTAINTY_PLOT)
        files.append(UNCERTAINTY_PLOT)
    return section, files


def plot_uncertainty(data: Mapping[str, Mapping[str, np.ndarray]], telemetry: Any, mission: Any,
                     path: Path) -> Path:
    """|e| (m) above, the estimator's position std. dev. (m, log) below, against time (s)."""
    names = [a.name for a in mission.agents if a.name in data] or sorted(data)
    style = agent_colours(names)
    fig = Figure(figsize=(9.0, 6.0), layout="constrained")
    ax_e, ax_s = fig.subplots(2, 1, sharex=True)
    delta = mission.law.delta
    for name, colour in zip(style.names, style.colours, strict=True):
        if telemetry is not None and "e" in telemetry.columns:
            mine = telemetry["agent"] == name
            t = telemetry["t"][mine].astype(float)
            e = telemetry["e"][mine].astype(float)
            ax_e.plot(t, e, color=colour, lw=style.width, label=name)
        cols = data[name]
        std = np.where(cols["std_m"] > 0, cols["std_m"], np.nan)
        ax_s.plot(cols["t"], std, color=colour, lw=style.width, label=name)
    ax_e.axhline(delta, color="0.3", ls="--", lw=1.0, label="delta (tube edge)")
    ax_e.set_ylabel("|e| (m)")
    ax_e.set_title("Tube error |e| (RUN) and the estimator's position uncertainty")
    p = mission.values["positioning"]
    if p.get("std_max_m"):
        ax_s.axhline(p["std_max_m"], color="tab:orange", ls="--", lw=1.0,
                     label="hover hold (std_max_m)")
        ax_s.axhline(2 * p["std_max_m"], color="tab:red", ls="--", lw=1.0,
                     label="landing (2 std_max_m)")
    ax_s.set_yscale("log")
    ax_s.set_ylabel(f"position std. dev. (m), {p['system']}")
    ax_s.set_xlabel("time since the flight started (s)")
    ax_e.legend(loc="upper right", fontsize="small", frameon=False)
    ax_s.legend(loc="upper right", fontsize="small", frameon=False)
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=110)
    return path
