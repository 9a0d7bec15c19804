"""Telemetry tables: one row per agent per control sample, as simulated or flown.

The same table is written by ``phasebal sim`` and (later) by the flight
code, and read by :mod:`phasebal.analysis`, so simulated and flown runs are
analysed by the same code. On disk it is ``telemetry.csv`` with the header
:data:`BASE_COLUMNS` (``t,agent,x,y,theta,psi,u,e``) followed by any extra
columns (e.g. the app's ``state``), rows in time order.

Columns and units: ``t`` s since the start of the run; ``agent`` name;
``x``, ``y`` m, world frame; ``theta`` heading, rad; ``psi`` curve phase,
rad in [0, 2 pi); ``u`` commanded turn rate, rad/s (+ = CCW); ``e`` = |e_k|,
the distance (m) from the contact point of the agent's heading.
"""

from __future__ import annotations

import csv
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .core import SIM_FIELDS
from .sim import SimResult

#: The columns every telemetry table has, in file order.
BASE_COLUMNS = ("t", "agent", *SIM_FIELDS)

#: Unit of each base column.
COLUMN_UNITS = {
    "t": "s",
    "agent": "name",
    "x": "m",
    "y": "m",
    "theta": "rad",
    "psi": "rad",
    "u": "rad/s",
    "e": "m",
}

_NUMERIC = tuple(c for c in BASE_COLUMNS if c != "agent")


class TelemetryError(ValueError):
    """A telemetry table or file that is not in the documented format."""


@dataclass
class Telemetry:
    """A long telemetry table: equal-length 1-D arrays by column name.

    Holds the :data:`BASE_COLUMNS` first, then extra columns in the order
    they were added (numeric columns as float arrays, others as str arrays).
    """

    columns: dict[str, np.ndarray]

    def __post_init__(self) -> None:
        missing = [c for c in BASE_COLUMNS if c not in self.columns]
        if missing:
            raise TelemetryError(f"telemetry lacks the columns {', '.join(missing)}")
        lengths = {name: len(col) for name, col in self.columns.items()}
        if len(set(lengths.values())) > 1:
            raise TelemetryError(f"telemetry columns differ in length: {lengths}")
        ordered = {c: np.asarray(self.columns[c]) for c in BASE_COLUMNS}
        for name, col in self.columns.items():
            if name not in ordered:
                ordered[name] = np.asarray(col)
        for c in _NUMERIC:
            ordered[c] = ordered[c].astype(float)
        ordered["agent"] = ordered["agent"].astype(str)
        self.columns = ordered

    def __len__(self) -> int:
        return len(self.columns["t"])

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    @property
    def names(self) -> list[str]:
        """Agent names in order of first appearance."""
        _, first = np.unique(self.columns["agent"], return_index=True)
        return [str(self.columns["agent"][i]) for i in sorted(first)]

    @property
    def extra_columns(self) -> list[str]:
        """Columns after the base ones (e.g. ``state``)."""
        return [c for c in self.columns if c not in BASE_COLUMNS]

    def with_column(self, name: str, values: Sequence | np.ndarray) -> Telemetry:
        """A copy with the extra column ``name`` appended (one value per row)."""
        if name in self.columns:
            raise TelemetryError(f"telemetry already has a column {name!r}")
        return Telemetry({**self.columns, name: np.asarray(values)})


def telemetry_from_sim(result: SimResult) -> Telemetry:
    """The long table of a :class:`~phasebal.sim.SimResult`: every sample of every agent."""
    steps, n = result.x.shape
    columns: dict[str, np.ndarray] = {
        "t": np.repeat(result.t, n),
        "agent": np.tile(np.array(result.names, dtype=str), steps),
    }
    for c in ("x", "y", "theta", "psi", "u", "e"):
        columns[c] = getattr(result, c).reshape(-1)
    return Telemetry(columns)


def _format(col: np.ndarray) -> list[str]:
    if col.dtype.kind in "fiu":
        return [f"{v:.9g}" for v in col.tolist()]
    return [str(v) for v in col.tolist()]


def write_telemetry_csv(telemetry: Telemetry, path: str | Path) -> Path:
    """Write ``telemetry`` as CSV (header: base columns, then extras); returns the path."""
    path = Path(path)
    header = list(telemetry.columns)
    formatted = [_format(telemetry.columns[c]) for c in header]
    with path.open("w", encoding="utf-8", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(header)
        writer.writerows(zip(*formatted, strict=True))
    return path


def _column(values: list[str]) -> np.ndarray:
    try:
        return np.array(values, dtype=float)
    except ValueError:
        return np.array(values, dtype=str)


def read_telemetry_csv(path: str | Path) -> Telemetry:
    """Read a telemetry CSV written by :func:`write_telemetry_csv` (or by the flight code)."""
    path = Path(path)
    with path.open(encoding="utf-8", newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise TelemetryError(f"{path} is empty: expected the header "
                                 f"{','.join(BASE_COLUMNS)}") from None
        if tuple(header[: len(BASE_COLUMNS)]) != BASE_COLUMNS:
            raise TelemetryError(
                f"{path}: header starts {','.join(header[:len(BASE_COLUMNS)])}, expected "
                f"{','.join(BASE_COLUMNS)} (extra columns may follow)"
            )
        rows = list(reader)
    for line, row in enumerate(rows, start=2):
        if len(row) != len(header):
            raise TelemetryError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
    cols = list(zip(*rows, strict=True)) if rows else [()] * len(header)
    columns: dict[str, np.ndarray] = {}
    for name, values in zip(header, cols, strict=True):
        if name == "agent":
            columns[name] = np.array(values, dtype=str)
        elif name in _NUMERIC:
            try:
                columns[name] = np.array(values, dtype=float)
            except ValueError as exc:
                raise TelemetryError(f"{path}: column {name} must be numeric: {exc}") from None
        else:
            columns[name] = _column(list(values))
    return Telemetry(columns)


def rows_per_second(telemetry: Telemetry) -> Mapping[str, float]:
    """Telemetry rate per agent, rows/s (rows over the agent's time span)."""
    out = {}
    for name in telemetry.names:
        t = telemetry["t"][telemetry["agent"] == name]
        span = float(t.max() - t.min()) if t.size > 1 else 0.0
        out[name] = (t.size - 1) / span if span > 0 else 0.0
    return out
