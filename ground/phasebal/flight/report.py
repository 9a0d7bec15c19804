"""``phasebal report RUN_DIR``: the summary and plots of a run, plus link and MoCap statistics.

The report is :func:`phasebal.run_report.write_report`, the one ``phasebal sim``
uses, over the telemetry rows in RUN (where the law flies). A flight's run
directory holds:

- ``metadata.json``: format ``phasebal-run/1``; outcome and reason; the
  mission text, path and hash; mission id; versions (phasebal, cflib,
  protocol, python, per-drone firmware); drones (name, uri, body); MoCap
  source; the flight plan; timings (s since start, per phase); events;
  failsafes; per-link counters; airtime budget;
- ``telemetry.csv``: ``t,agent,x,y,theta,psi,u,e`` then
  ``z,yaw,vbat,state,npeers,last_err,loss,t_recv``, one row per drone per
  law-block sample;
- ``mocap.csv``: every MoCap frame read (``t,body,x,y,z,qx,qy,qz,qw``);
- ``status.csv``: every PB_STATUS frame; ``cflib.log``: cflib's own log;
- ``positioning.csv``: the positioning system's health and the estimator's
  position std. dev. per drone (:mod:`phasebal.flight.positioning_report`
  sums it up and plots it beside |e| in ``uncertainty.png``);
- ``summary.json`` and the plots: written by this report.

A ``phasebal sim`` run directory (no metadata.json) is re-analysed with the
mission its run.json recorded (or, written before run.json, its summary's
mission path). The files must be of one run (:func:`phasebal.run_dir.check_together`).
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from ..mission import Mission, MissionError, load_mission, parse_mission
from ..mocap import MocapError, ReplayMocap
from ..run_dir import SUMMARY_FILE, TELEMETRY_FILE, RunDirError, check_together, read_run_file
from ..run_report import write_report, write_summary
from ..telemetry import Telemetry, TelemetryError, read_telemetry_csv
from .link import error_text

METADATA_FILE = "metadata.json"


class ReportError(RuntimeError):
    """The run directory cannot be reported on; the message says what is missing."""


def _mission(run_dir: Path, meta: dict[str, Any] | None) -> Mission:
    try:
        if meta is not None:
            path = meta.get("mission_path")
            return parse_mission(meta["mission_text"], path=Path(path) if path else None)
        run = read_run_file(run_dir)
        if run is not None and run.get("mission_text"):
            path = run.get("mission_path")
            return parse_mission(run["mission_text"], path=Path(path) if path else None)
        summary = json.loads((run_dir / SUMMARY_FILE).read_text(encoding="utf-8"))
        path = summary["parameters"]["mission"]
    except RunDirError as err:
        raise ReportError(str(err)) from None
    except (OSError, KeyError, ValueError) as err:
        raise ReportError(
            f"{run_dir} is not a phasebal run directory: it has no {METADATA_FILE} (a flight) "
            f"and no readable {SUMMARY_FILE} naming its mission (a simulation): {err}"
        ) from None
    except MissionError as err:
        raise ReportError(f"the mission recorded in {run_dir} no longer loads: {err}") from None
    try:
        return load_mission(path)
    except MissionError as err:
        raise ReportError(f"the mission of this simulated run does not load: {err}") from None


def mocap_statistics(run_dir: Path) -> dict[str, Any] | None:
    """Per-body rate, dropouts and longest gap of the recorded MoCap, or None."""
    path = run_dir / "mocap.csv"
    if not path.exists():
        return None
    try:
        with ReplayMocap(path, realtime=False) as replay:
            for _ in replay.frames(timeout=0.1):
                pass
            stats = replay.stats
    except MocapError as err:
        return {"error": str(err)}
    bodies = {}
    for name, s in stats.bodies().items():
        bodies[name] = {"frames_tracked": s.frames_seen, "frames_missing": s.frames_missing,
                        "dropout_fraction": s.dropout_fraction, "rate_hz": s.rate_hz,
                        "longest_gap_s": s.longest_gap_s}
    return {"frames": stats.frames, "frame_rate_hz": stats.frame_rate_hz(), "bodies": bodies}


def _read_whole_lines(path: Path, read: Any) -> Any:
    """``read(path)``, without a last line cut short (a process killed mid-write)."""
    data = path.read_bytes()
    if not data or data.endswith(b"\n"):
        return read(path)
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        whole = Path(tmp) / path.name
        whole.write_bytes(data[: data.rfind(b"\n") + 1])
        return read(whole)


def status_statistics(run_dir: Path) -> dict[str, Any]:
    """Beacon loss and peers heard in RUN, per drone, from status.csv."""
    path = run_dir / "status.csv"
    out: dict[str, Any] = {}
    if not path.exists():
        return out

    def rows_in_run(p: Path) -> list[dict[str, str]]:
        with p.open(encoding="utf-8", newline="") as f:
            return [r for r in csv.DictReader(f) if r["state"] == "6"]

    rows = _read_whole_lines(path, rows_in_run)
    for name in sorted({r["agent"] for r in rows}):
        mine = [r for r in rows if r["agent"] == name]
        loss = np.array([float(r["beacon_loss"]) for r in mine])
        peers = np.array([float(r["fresh_peers"]) for r in mine])
        out[name] = {"beacon_loss_pct_mean": float(loss.mean()),
                     "beacon_loss_pct_max": float(loss.max()),
                     "fresh_peers_min": int(peers.min())}
    return out


def make_report(run_dir: str | Path) -> dict[str, Any]:
    """Analyse ``run_dir`` and write summary.json and the plots there; returns the summary."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise ReportError(f"run directory {run_dir} does not exist")
    meta_path = run_dir / METADATA_FILE
    meta = None
    if meta_path.exists():
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
        except ValueError as err:
            raise ReportError(f"{meta_path} is not valid JSON: {err}") from None
    mission = _mission(run_dir, meta)
    try:
        telemetry = _read_whole_lines(run_dir / TELEMETRY_FILE, read_telemetry_csv)
    except FileNotFoundError:
        telemetry = None
    except TelemetryError as err:
        raise ReportError(str(err)) from None
    try:
        check_together(run_dir, mission, meta,
                       None if telemetry is None else list(telemetry.columns),
                       None if telemetry is None else set(telemetry["agent"].tolist()))
    except RunDirError as err:
        raise ReportError(str(err)) from None

    summary: dict[str, Any]
    run_rows = None
    if telemetry is not None and len(telemetry):
        if "state" in telemetry.columns:
            mask = telemetry["state"] == "RUN"
            run_rows = Telemetry({k: v[mask] for k, v in telemetry.columns.items()}) \
                if np.any(mask) else None
        else:
            run_rows = telemetry
    if run_rows is not None and len(run_rows.names) == len(mission.agents):
        summary = write_report(run_rows, mission, run_dir)
    else:
        summary = {"analysis": None, "files": [],
                   "note": "the swarm never flew the law (no telemetry rows in RUN)"}
    if meta is not None:
        summary["stack"] = "flight"
        summary["flight"] = {
            "outcome": meta.get("outcome"), "reason": meta.get("reason"),
            "mission_id": meta.get("mission_id"), "timings_s": meta.get("timings_s"),
            "failsafes": meta.get("failsafes", []), "mocap_source": meta.get("mocap"),
            "heading_mode": meta.get("plan", {}).get("heading_mode"),
            "lost_drones": meta.get("lost_drones", {}),
            "ground_failures": meta.get("ground_failures", []),
        }
        if meta.get("outcome") == "in_progress":
            summary["flight"]["note"] = (
                f"the ground process ended during phase {meta.get('phase')!r} without finishing "
                f"the record (it was killed or crashed): the record ends at "
                f"{meta.get('updated_s')} s")
        summary["links"] = {"counters": meta.get("links", {}),
                            "in_run": status_statistics(run_dir)}
        summary["mocap"] = mocap_statistics(run_dir)
    from .positioning_report import positioning_section

    positioning, files = positioning_section(run_dir, mission, telemetry)
    if positioning is not None:
        summary["positioning"] = positioning
        summary["files"] = [*summary.get("files", []), *files]
    write_summary(summary, run_dir, default=_json)
    return summary


def _json(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return str(value)


def failsafe_lines(summary: dict[str, Any]) -> list[str]:
    """One line per failsafe recorded in a flight summary (and per ground failure)."""
    lines = []
    flight = summary.get("flight") or {}
    for f in flight.get("failsafes", []):
        code = f.get("code")
        what = f.get("failsafe") or (error_text(code) if code is not None else "unknown")
        when = f"at {f['t']:.1f} s" if f.get("t") is not None else "time unknown"
        error = f" (error {code})" if code is not None else ""
        lines.append(f"{f['drone']}: {what}{error} {when}, {f['how']}")
    for g in flight.get("ground_failures", []):
        lines.append(f"ground: {g['problem']} at {g['t']:.1f} s")
    return lines
