"""Refusals before take-off: exit 2, one message naming the cause, no traceback, nothing flies."""

from __future__ import annotations

import socket

import pytest
from conftest import mission_text, swarm_yaml, write_mission
from phasebal.cli import app
from typer.testing import CliRunner

URIS = [f"udp://127.0.0.1:{p}" for p in (29990, 29991, 29992)]
NAMES = ["cf1", "cf2", "cf3"]


def fly(*args: str):
    result = CliRunner().invoke(app, ["fly", *args, "--no-live"], catch_exceptions=False)
    assert "Traceback" not in result.output
    return result


@pytest.fixture
def setup(tmp_path):
    mission = write_mission(tmp_path, mission_text("circle_paper"))
    yaml = tmp_path / "crazyflies.yaml"
    yaml.write_text(swarm_yaml(URIS, NAMES))
    return tmp_path, mission, yaml


def test_that_a_missing_mocap_body_is_refused_naming_it(setup):
    tmp_path, mission, yaml = setup
    mock = "mock:cf1(-0.6,-2,0,1,0,0,0);cf3(0.6,-2,0,1,0,0,0)"
    result = fly(str(mission), "--swarm", str(yaml), "--mocap", mock,
                 "--out", str(tmp_path / "run"))
    assert result.exit_code == 2, result.output
    assert "does not track cf2" in result.output and "refused before take-off" in result.output


def test_that_a_bad_swarm_file_is_refused_naming_the_robot(setup):
    tmp_path, mission, _ = setup
    bad = tmp_path / "bad.yaml"
    bad.write_text("fileversion: 3\nrobots:\n  cf2:\n    enabled: true\n")
    result = fly(str(mission), "--swarm", str(bad), "--mocap", "qtm:127.0.0.1")
    assert result.exit_code == 2, result.output
    assert "swarm file" in result.output and "cf2" in result.output and "uri" in result.output


def test_that_a_swarm_file_that_does_not_match_the_agents_is_refused(setup):
    tmp_path, mission, _ = setup
    other = tmp_path / "other.yaml"
    other.write_text(swarm_yaml(URIS[:2], ["cf1", "cf9"]))
    result = fly(str(mission), "--swarm", str(other), "--mocap", "qtm:127.0.0.1")
    assert result.exit_code == 2
    assert "cf9" in result.output and "cf2" in result.output


def test_that_an_unreachable_qtm_host_is_refused(setup):
    tmp_path, mission, yaml = setup
    with socket.socket() as s:  # a port with nobody listening
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    result = fly(str(mission), "--swarm", str(yaml), "--mocap", f"qtm:127.0.0.1:{port}",
                 "--out", str(tmp_path / "run"))
    assert result.exit_code == 2, result.output
    assert "127.0.0.1" in result.output and "nothing took off" in result.output


def test_that_a_start_outside_the_tube_is_refused_naming_the_agent(tmp_path):
    text = mission_text("circle_paper").replace("x = 1.5", "x = 3.2")
    result = fly(str(write_mission(tmp_path, text)), "--mocap", "qtm:127.0.0.1")
    assert result.exit_code == 2
    assert "agents[0]" in result.output and "cf1" in result.output and "delta" in result.output


def test_that_a_mission_without_an_arena_is_refused(tmp_path):
    text = (mission_text("circle_paper").split("[safety]")[0])
    path = write_mission(tmp_path, text)
    yaml = tmp_path / "c.yaml"
    yaml.write_text(swarm_yaml(URIS, NAMES))
    result = fly(str(path), "--swarm", str(yaml), "--mocap", "qtm:127.0.0.1")
    assert result.exit_code == 2
    assert "arena" in result.output and "[safety]" in result.output


def test_that_agents_without_uri_and_no_swarm_file_are_refused(setup):
    _, mission, _ = setup
    result = fly(str(mission), "--mocap", "qtm:127.0.0.1")
    assert result.exit_code == 2
    assert "no uri" in result.output and "--swarm" in result.output


def test_that_the_curve_must_fit_the_arena(tmp_path):
    text = mission_text("circle_paper", safety="").replace(
        "arena_max = [3.5, 3.5, 2.0]", "arena_max = [1.5, 3.5, 2.0]").replace(
        "x = 1.5", "x = 1.2")
    yaml = tmp_path / "c.yaml"
    yaml.write_text(swarm_yaml(URIS, NAMES))
    result = fly(str(write_mission(tmp_path, text)), "--swarm", str(yaml), "--mocap",
                 "qtm:127.0.0.1")
    assert result.exit_code == 2
    assert "outside the arena" in result.output and "x =" in result.output


def test_that_unreachable_drones_are_refused_naming_them(setup):
    tmp_path, mission, yaml = setup
    mock = "mock:cf1(-0.6,-2,0,1,0,0,0);cf2(0,-2,0,1,0,0,0);cf3(0.6,-2,0,1,0,0,0)"
    result = fly(str(mission), "--swarm", str(yaml), "--mocap", mock,
                 "--out", str(tmp_path / "run"))
    assert result.exit_code == 2, result.output
    assert "cannot connect" in result.output and "cf1" in result.output
