"""`phasebal fly` against virtual Crazyflies running the app, through unmodified cflib.

SITL time runs at wall-clock rate, so each flight is take-off (2 s), go-to-start
(~6 s), a 25 s maneuver and landing (2.5 s): about 40 s of wall time.
"""

from __future__ import annotations

import json
import signal
import time

from conftest import (
    GAP_TOLERANCE,
    fly_process,
    free_base_port,
    landed,
    mission_text,
    swarm_yaml,
    virtual_swarm,
    write_mission,
)
from phasebal.cli import app
from phasebal.flight.cli import fly_mission
from phasebal.flight.preflight import DroneSpec
from phasebal.mission import parse_mission
from phasebal.protocol import PROTOCOL_VERSION
from typer.testing import CliRunner


def _check_balanced_and_bounded(summary: dict) -> None:
    assert summary["max_e_over_delta"] < 1.0, summary["max_e_over_delta"]
    assert summary["max_gap_error_final"] < GAP_TOLERANCE, summary["max_gap_error_final"]
    assert summary["order_parameter_final"] < GAP_TOLERANCE


def test_that_fly_flies_the_paper_circle_through_cflib_to_landing(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    text = mission_text("circle_paper")
    mission = write_mission(tmp_path, text)
    out = tmp_path / "run"
    with virtual_swarm(text, qtm=True) as (swarm, qtm):
        yaml = tmp_path / "crazyflies.yaml"
        yaml.write_text(swarm_yaml(swarm.uris, swarm.names))
        result = CliRunner().invoke(app, [
            "fly", str(mission), "--swarm", str(yaml), "--mocap", f"qtm:{qtm.address}",
            "--out", str(out), "--no-live"], catch_exceptions=False)
        assert result.exit_code == 0, result.output
        assert landed(swarm)
    summary = json.loads((out / "summary.json").read_text())
    _check_balanced_and_bounded(summary)
    assert summary["flight"]["outcome"] == "completed"
    assert summary["flight"]["failsafes"] == []
    assert summary["rows_per_s_per_agent_min"] >= 10
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["versions"]["protocol"] == PROTOCOL_VERSION and meta["mocap"].startswith("qtm:")
    assert [d["uri"] for d in meta["drones"]] == swarm.uris
    for phase in ("connect", "upload", "takeoff", "goto_start", "run", "land", "landed"):
        assert phase in meta["timings_s"], phase
    assert set(summary["mocap"]["bodies"]) == {"cf1", "cf2", "cf3"}
    assert all(b["rate_hz"] > 50 for b in summary["mocap"]["bodies"].values())
    for name in ("telemetry.csv", "mocap.csv", "status.csv", "trajectories.png",
                 "phase_gaps.png", "turn_rates.png"):
        assert (out / name).stat().st_size > 0, name
    assert "airtime" in result.output and "Flight completed" in result.output

    # `phasebal report` makes the same summary from the run directory alone.
    (out / "summary.json").unlink()
    again = CliRunner().invoke(app, ["report", str(out)], catch_exceptions=False)
    assert again.exit_code == 0, again.output
    redone = json.loads((out / "summary.json").read_text())
    assert redone["max_gap_error_final"] == summary["max_gap_error_final"]
    assert "max gap error at end" in again.output


def test_that_fly_flies_the_paper_ellipse_in_virtual_heading_mode_until_balanced(
        tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    text = mission_text("ellipse_paper", heading_mode="virtual", maneuver_s=40,
                        flight="balanced_hold_s = 3\nbalanced_gap_rad = 0.02")
    mission = parse_mission(text, write_mission(tmp_path, text))
    with virtual_swarm(text) as (swarm, _):
        drones = [DroneSpec(n, u, n) for n, u in zip(swarm.names, swarm.uris, strict=True)]
        code = fly_mission(mission, drones, swarm.mocap_source(), "sitl", tmp_path / "run",
                           live=False)
        assert code == 0
        assert landed(swarm)
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    _check_balanced_and_bounded(summary)
    assert summary["flight"]["heading_mode"] == "virtual"
    assert summary["flight"]["reason"].startswith("balanced")
    timings = summary["flight"]["timings_s"]
    assert timings["run_end"] - timings["run"] < 39


def test_that_ctrl_c_mid_maneuver_lands_every_drone(tmp_path):
    with virtual_swarm(mission_text("circle_paper"), qtm=True) as (swarm, qtm):
        text = mission_text("circle_paper", maneuver_s=60, uris=swarm.uris)
        mission = write_mission(tmp_path, text)
        with fly_process(mission, qtm.address, tmp_path / "run", tmp_path) as (proc, lines):
            time.sleep(3.0)
            airborne = [t["z"] for t in swarm.server.call(
                lambda: [d.truth() for d in swarm.world.drones])]
            assert min(airborne) > 0.4, airborne
            proc.send_signal(signal.SIGINT)
            assert proc.wait(40) == 130, "".join(lines)
        assert landed(swarm), "".join(lines)
    output = "".join(lines)
    assert "Ctrl-C: landing everyone" in output and "Traceback" not in output
    meta = json.loads((tmp_path / "run" / "metadata.json").read_text())
    assert meta["outcome"] == "interrupted"
    assert "emergency_land" in meta["timings_s"]


_ = free_base_port
