"""Refusals before take-off: exit 2, one message naming the cause, no traceback, nothing flies."""

from __future__ import annotations

import json
import socket

import pytest
from conftest import (
    free_base_port,
    landed,
    mission_text,
    swarm_yaml,
    truth,
    virtual_swarm,
    write_mission,
)
from phasebal.cli import app
from phasebal.protocol import wire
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


def _one_paragraph(output: str) -> None:
    assert "Traceback" not in output
    assert output.strip().count("\n\n") == 0, output


def test_that_a_drone_of_another_protocol_version_is_refused_naming_both(tmp_path, monkeypatch):
    # The real app (protocol v2 C) behind virtual Crazyflies; this ground station is patched to
    # speak the next version, as a newer release would.
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    theirs = wire.PROTOCOL_VERSION
    ours = theirs + 1
    monkeypatch.setattr(wire, "PROTOCOL_VERSION", ours)
    text = mission_text("circle_paper")
    mission = write_mission(tmp_path, text)
    out = tmp_path / "run"
    with virtual_swarm(text, qtm=True) as (swarm, qtm):
        yaml = tmp_path / "crazyflies.yaml"
        yaml.write_text(swarm_yaml(swarm.uris, swarm.names))
        result = fly(str(mission), "--swarm", str(yaml), "--mocap", f"qtm:{qtm.address}",
                     "--out", str(out))
        states = swarm.server.call(
            lambda: [int(d.log_get("phasebal.state")) for d in swarm.world.drones])
        assert landed(swarm) and max(t["z"] for t in truth(swarm)) < 0.05
        assert states == [0, 0, 0]  # IDLE: no configuration was accepted, nothing took off
    assert result.exit_code == 2, result.output
    text_out = " ".join(result.output.split())
    assert "refused before take-off" in text_out and "cf1" in text_out
    assert f"protocol version {theirs}" in text_out and f"protocol version {ours}" in text_out
    assert "flash" in text_out
    _one_paragraph(result.output)
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["outcome"] == "refused" and f"version {theirs}" in meta["reason"]
    assert "takeoff" not in meta["timings_s"]


def test_that_a_drone_without_app_phasebal_is_refused_naming_it_and_the_fix(tmp_path,
                                                                              monkeypatch):
    # Kinematic test drones: stock-firmware params and logs, no phasebal group, and an
    # app channel that only echoes.
    from phasebal.sitl import serve
    from phasebal.sitl.kinematic import KinematicCrazyflie

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    mission = write_mission(tmp_path, mission_text("circle_paper"))
    pads = [(-0.6, -2.0), (0.0, -2.0), (0.6, -2.0)]
    backends = [KinematicCrazyflie(radio_id=i + 1, position=(x, y, 0.0))
                for i, (x, y) in enumerate(pads)]
    mock = "mock:" + ";".join(f"{n}({x},{y},0,1,0,0,0)" for n, (x, y) in zip(NAMES, pads,
                                                                           strict=True))
    with serve(backends, base_port=free_base_port(len(backends))) as server:
        yaml = tmp_path / "crazyflies.yaml"
        yaml.write_text(swarm_yaml(server.uris, NAMES))
        result = fly(str(mission), "--swarm", str(yaml), "--mocap", mock,
                     "--out", str(tmp_path / "run"))
        flown = server.call(lambda: [(b.flying, b.pos[2], list(b.app_inbox))
                                     for b in server.backends])
    assert result.exit_code == 2, result.output
    text_out = " ".join(result.output.split())
    assert "refused before take-off" in text_out
    assert f"cf1: the firmware at {server.uris[0]}" in text_out
    assert "does not run app_phasebal" in text_out and "phasebal.status" in text_out
    assert f"phasebal flash cf2.bin --uri {server.uris[0]}" in text_out
    _one_paragraph(result.output)
    for flying, z, inbox in flown:
        assert not flying and z == 0.0
        assert inbox == []  # not even a hello or a configuration part was sent


def test_that_an_app_channel_echo_is_no_hello_answer(tmp_path):
    # Firmware whose app channel echoes (the kinematic drone) must not pass the version
    # check with our own PB_HELLO: it is refused as not running app_phasebal.
    from phasebal.flight.link import LinkError, connect_swarm, default_factory
    from phasebal.sitl import serve
    from phasebal.sitl.kinematic import KinematicCrazyflie

    with serve([KinematicCrazyflie(radio_id=1)], base_port=free_base_port(1)) as server:
        uri = server.uris[0]
        links = connect_swarm([("cf1", uri, "cf1")], default_factory(str(tmp_path / "toc")))
        try:
            with pytest.raises(LinkError) as err:
                links.links[0].hello(timeout=0.3, tries=2)
        finally:
            links.close()
    assert str(err.value).startswith("cf1: no answer to PB_HELLO")
    assert f"phasebal flash cf2.bin --uri {uri}" in str(err.value)
