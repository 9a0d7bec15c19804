"""`phasebal fly` and `phasebal demo` without MoCap: virtual Lighthouse / Loco drones over cflib.

SITL time runs at wall-clock rate: each flight is take-off, go-to-start, a
short maneuver and landing, about 30 s of wall time.
"""

from __future__ import annotations

import json
import threading

from conftest import (
    GAP_TOLERANCE,
    CuttableFactory,
    landed,
    mission_text,
    swarm_yaml,
    virtual_swarm,
    write_mission,
)
from phasebal.cli import app
from phasebal.demo import run_demo
from phasebal.flight.cli import fly_mission
from phasebal.flight.preflight import DroneSpec
from phasebal.mission import parse_mission
from phasebal.swarm import BaseStation, PositioningSettings
from typer.testing import CliRunner


def positioning_text(system: str, maneuver_s: float = 22, safety: str = "") -> str:
    return (mission_text("circle_paper", maneuver_s=maneuver_s, safety=safety)
            + f'\n[positioning]\nsystem = "{system}"\n')


def test_that_fly_needs_no_mocap_with_lighthouse_and_records_the_uncertainty(tmp_path):
    text = positioning_text("lighthouse")
    mission = write_mission(tmp_path, text)
    out = tmp_path / "run"
    with virtual_swarm(text) as (swarm, _):
        yaml = tmp_path / "crazyflies.yaml"
        yaml.write_text(swarm_yaml(swarm.uris, swarm.names))
        result = CliRunner().invoke(app, ["fly", str(mission), "--swarm", str(yaml), "--out",
                                          str(out), "--no-live"], catch_exceptions=False)
        assert result.exit_code == 0, result.output
        assert landed(swarm)
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["mocap"] is None and meta["pose_stream"] is None
    assert meta["positioning"]["system"] == "lighthouse"
    assert all(link["extposes_sent"] == 0 for link in meta["links"].values())
    assert not (out / "mocap.csv").exists()
    assert any("positioning ready (lighthouse)" in e["text"] for e in meta["events"])
    summary = json.loads((out / "summary.json").read_text())
    assert summary["max_e_over_delta"] < 1.0
    assert summary["max_gap_error_final"] < GAP_TOLERANCE
    assert "uncertainty.png" in summary["files"] and (out / "uncertainty.png").exists()
    for drone in summary["positioning"]["drones"].values():
        assert drone["run"]["std_max_m"] < 0.05  # half of std_max_m: never near a hold
        assert drone["run"]["base_stations_active_min"] == 2


def test_that_fly_refuses_a_mocap_source_for_a_system_that_streams_no_poses(tmp_path):
    mission = write_mission(tmp_path, positioning_text("loco"))
    result = CliRunner().invoke(app, ["fly", str(mission), "--mocap", "mock:cf1(0,0,0,1,0,0,0)",
                                      "--out", str(tmp_path / "run")], catch_exceptions=False)
    assert result.exit_code == 2
    assert 'positions with "loco"' in result.output and "leave --mocap out" in result.output


def test_that_missing_base_station_geometry_is_refused_before_take_off(tmp_path):
    from phasebal.sitl.virtual_swarm import VirtualSwarm

    text = positioning_text("lighthouse")
    mission = parse_mission(text, write_mission(tmp_path, text))
    room = PositioningSettings("lighthouse", base_stations=(
        BaseStation(-4.0, -4.0, 2.5), BaseStation(4.0, 4.0, 2.5, geometry=False)))
    with VirtualSwarm(mission, positioning=room) as swarm:
        from conftest import free_base_port

        swarm.serve(base_port=free_base_port(3))
        drones = [DroneSpec(n, u, n) for n, u in zip(swarm.names, swarm.uris, strict=True)]
        try:
            fly_mission(mission, drones, None, None, tmp_path / "run", live=False)
        except Exception as err:  # noqa: BLE001 - the refusal is what is tested
            text = str(err)
        else:
            raise AssertionError("the flight was not refused")
        assert landed(swarm)
    assert "positioning not ready" in text
    for name in ("cf1", "cf2", "cf3"):
        assert f"{name}: base station geometry missing" in text
    assert "LighthouseConfigWriter" in text


def test_that_an_optional_ground_link_flies_on_through_a_link_cut_and_shows_the_drone_again(
        tmp_path):
    text = positioning_text("loco", maneuver_s=20, safety='ground_link = "optional"\n'
                            "heartbeat_timeout_s = 0.4\n")
    mission = parse_mission(text, write_mission(tmp_path, text))
    with virtual_swarm(text) as (swarm, _):
        factory = CuttableFactory(swarm.uris[1], str(tmp_path / "cache"))

        def on_phase(name: str) -> None:
            if name == "run":
                threading.Timer(3.0, factory.cut).start()
                threading.Timer(7.0, factory.restore).start()

        drones = [DroneSpec(n, u, n) for n, u in zip(swarm.names, swarm.uris, strict=True)]
        code = fly_mission(mission, drones, None, None, tmp_path / "run", factory=factory,
                           live=False, on_phase=on_phase)
        assert code == 0
        assert landed(swarm)
        # It flew without the ground (the note), and landed on the ground's command.
        assert int(swarm.backends[1].drone.log_get("phasebal.lastErr")) == 96
    meta = json.loads((tmp_path / "run" / "metadata.json").read_text())
    assert meta["outcome"] == "completed", meta["reason"]
    texts = [e["text"] for e in meta["events"] if e["drone"] == "cf2"]
    assert any("flies on by itself (safety.ground_link = optional)" in t for t in texts)
    assert any(t.startswith("link back after") and "RUN" in t for t in texts)
    assert not meta["failsafes"]
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["max_e_over_delta"] < 1.0


def test_that_the_lighthouse_demo_flies_balanced_and_bounded_without_mocap(tmp_path):
    out = tmp_path / "demo"
    out.mkdir()
    assert run_demo(out, maneuver_s=25.0, live=False, positioning="lighthouse") == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["flight"]["outcome"] == "completed"
    assert summary["max_e_over_delta"] < 1.0
    assert summary["max_gap_error_final"] < GAP_TOLERANCE
    assert summary["positioning"]["system"] == "lighthouse"
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["mocap"] is None and not (out / "mocap.csv").exists()
