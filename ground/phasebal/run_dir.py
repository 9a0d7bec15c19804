"""A run directory belongs to one run.

Every command that starts a run (``phasebal sim``, ``fly``, ``demo``)
claims its directory first with :func:`claim`: a directory that already
holds a run (any of :data:`RUN_FILES`) is refused, or with ``force``
cleared first, so files of two runs never mix. The claim writes
:data:`RUN_FILE` (``run.json``): the run's id, kind, start time and
mission (path, SHA-256 and text).

``phasebal report`` calls :func:`check_together` before it combines the
files: run.json, metadata.json (a flight), telemetry.csv, mocap.csv and
status.csv must describe the same run (same mission, same agents, the
files its kind writes). Directories written before run.json existed are
checked by their contents alone.
"""

from __future__ import annotations

import csv
import datetime as _dt
import json
import uuid
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .mission import Mission

RUN_FILE = "run.json"
RUN_FORMAT = "phasebal-run-dir/1"
#: Every run's telemetry table and summary (the figures are named in phasebal.plots).
TELEMETRY_FILE = "telemetry.csv"
SUMMARY_FILE = "summary.json"
#: What a run directory can hold; any one of them means the directory holds a run.
RUN_FILES = (RUN_FILE, "metadata.json", TELEMETRY_FILE, SUMMARY_FILE, "mocap.csv",
             "status.csv", "cflib.log")
#: Kinds of run: a simulation writes telemetry.csv and the report; a flight also
#: metadata.json, mocap.csv, status.csv and cflib.log.
KINDS = ("sim", "flight")
#: Files only a flight writes.
FLIGHT_ONLY = ("metadata.json", "mocap.csv", "status.csv", "cflib.log")


class RunDirError(Exception):
    """The directory cannot hold this run, or its files are not of one run (one line)."""


def read_run_file(run_dir: Path) -> dict[str, Any] | None:
    """The run.json of ``run_dir``, or None if there is none; raises on a corrupt one."""
    path = Path(run_dir) / RUN_FILE
    if not path.exists():
        return None
    try:
        run = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise RunDirError(f"{path} is unreadable ({err}): this is not a directory phasebal "
                          "wrote as a whole; re-run into a new --out directory") from None
    if not isinstance(run, dict) or run.get("format") != RUN_FORMAT:
        raise RunDirError(f"{path} is not a phasebal run file (format {RUN_FORMAT}): re-run "
                          "into a new --out directory")
    return run


def describe(run_dir: Path) -> str:
    """A few words on the run ``run_dir`` holds, for messages."""
    run_dir = Path(run_dir)
    held = [name for name in RUN_FILES if (run_dir / name).exists()]
    what = "a run"
    try:
        run = read_run_file(run_dir)
    except RunDirError:
        run = None
    if run is not None:
        mission = Path(run.get("mission_path") or "a mission").name
        what = f"a {run.get('kind', 'run')} of {mission} started {run.get('created', '?')}"
    elif "metadata.json" in held:
        what = "a flight"
    return f"{what} ({', '.join(held)})"


def holds_run(run_dir: Path) -> bool:
    """True if ``run_dir`` holds any file a run writes."""
    run_dir = Path(run_dir)
    return run_dir.is_dir() and any((run_dir / name).exists() for name in RUN_FILES)


def _clear(run_dir: Path) -> None:
    """Remove every file of ``run_dir``; refuses a directory holding folders (not a run's)."""
    entries = list(run_dir.iterdir())
    folders = [e.name for e in entries if e.is_dir() and not e.is_symlink()]
    if folders:
        raise RunDirError(
            f"--force clears only a run directory, and {run_dir} also holds the folder "
            f"{folders[0]}/: choose another --out directory or empty it yourself")
    for entry in entries:
        entry.unlink()


def claim(run_dir: Path, kind: str, mission: Mission, force: bool = False) -> dict[str, Any]:
    """Make ``run_dir`` the directory of a new run of ``mission``; returns the run record.

    Creates the directory if needed. A directory holding another run raises
    :class:`RunDirError`, unless ``force``: then its files are removed
    first. Other files (not a run's) are left alone. OSError if it cannot be
    created or written.
    """
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, not {kind!r}")
    run_dir = Path(run_dir)
    if run_dir.exists() and not run_dir.is_dir():
        raise RunDirError(f"{run_dir} is a file, not a directory: choose another --out directory")
    if holds_run(run_dir):
        if not force:
            raise RunDirError(
                f"{run_dir} already holds {describe(run_dir)}: a run directory belongs to one "
                "run, so choose a new --out directory, or add --force to clear it first")
        _clear(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    run = {
        "format": RUN_FORMAT,
        "run_id": uuid.uuid4().hex,
        "kind": kind,
        "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "phasebal": _version(),
        "mission_path": str(mission.path) if mission.path else None,
        "mission_sha256": mission.sha256,
        "agents": mission.names,
        "mission_text": mission.text,
    }
    (run_dir / RUN_FILE).write_text(json.dumps(run, indent=2) + "\n", encoding="utf-8")
    return run


def _version() -> str:
    from . import __version__

    return __version__


def _csv_column(path: Path, column: str) -> set[str]:
    """The distinct values of one column of a CSV file (empty if the column is absent)."""
    with path.open(encoding="utf-8", newline="") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames is None or column not in reader.fieldnames:
            return set()
        return {row[column] for row in reader if row.get(column)}


def _names(values: Iterable[str]) -> str:
    return ", ".join(sorted(values))


def check_together(run_dir: Path, mission: Mission, metadata: dict[str, Any] | None,
                   telemetry_columns: Iterable[str] | None,
                   telemetry_agents: Iterable[str] | None) -> None:
    """Raise :class:`RunDirError` unless the files of ``run_dir`` are of one run.

    ``mission`` is the run's mission (from metadata.json for a flight),
    ``metadata`` the parsed metadata.json (None for a simulation), and the
    telemetry's column names and agent names (None without telemetry.csv).
    """
    run_dir = Path(run_dir)
    fix = "re-run into a new --out directory (or with --force)"
    mixed = f"{run_dir} mixes files of different runs"
    run = read_run_file(run_dir)
    is_flight = metadata is not None
    if run is not None:
        if (run.get("kind") == "flight") != is_flight:
            held = "metadata.json (a flight's)" if is_flight else "no metadata.json"
            raise RunDirError(f"{mixed}: run.json says a {run.get('kind')}, but the directory "
                              f"holds {held}; {fix}")
        if run.get("mission_sha256") != mission.sha256:
            raise RunDirError(f"{mixed}: run.json names another mission than "
                              f"{'metadata.json' if is_flight else 'the report uses'}; {fix}")
    agents = set(mission.names)
    if metadata is not None:  # a flight
        drones = metadata.get("drones") or []
        names = {d.get("name") for d in drones} or agents
        bodies = {d.get("body") for d in drones}
        if metadata.get("mission_sha256") not in (None, mission.sha256):
            raise RunDirError(f"{mixed}: metadata.json's mission text does not match its hash; "
                              f"{fix}")
        if telemetry_columns is not None and "state" not in set(telemetry_columns):
            raise RunDirError(f"{mixed}: metadata.json is a flight's, but telemetry.csv has no "
                              f"state column (a bare-law simulation wrote it); {fix}")
        mocap = run_dir / "mocap.csv"
        if mocap.exists() and bodies:
            extra = _csv_column(mocap, "body") - bodies
            if extra:
                raise RunDirError(f"{mixed}: mocap.csv has bodies {_names(extra)} that are not "
                                  f"this flight's drones' ({_names(bodies)}); {fix}")
        status = run_dir / "status.csv"
        if status.exists():
            extra = _csv_column(status, "agent") - names
            if extra:
                raise RunDirError(f"{mixed}: status.csv has drones {_names(extra)} that did not "
                                  f"fly in this flight ({_names(names)}); {fix}")
    else:
        left = [name for name in FLIGHT_ONLY if (run_dir / name).exists()]
        if left:
            raise RunDirError(f"{mixed}: {', '.join(left)} {'is' if len(left) == 1 else 'are'} "
                              f"a flight's, but this run is a simulation; {fix}")
        names = agents
    if telemetry_agents is not None:
        seen = set(telemetry_agents)
        if seen - names:
            raise RunDirError(f"{mixed}: telemetry.csv has agents {_names(seen - names)} that "
                              f"are not in the run's mission ({_names(names)}); {fix}")
