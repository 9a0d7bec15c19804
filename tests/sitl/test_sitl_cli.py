"""``phasebal sitl serve``: a process cflib and the QTM MoCap source connect to."""

from __future__ import annotations

import importlib.util
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from phasebal.cli import app
from phasebal.swarmfile import load_swarm_file
from sitl_helpers import connected, free_base_port
from typer.testing import CliRunner

MISSION = Path(__file__).resolve().parents[2] / "examples" / "circle_paper.toml"


def free_tcp_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _read_until_serving(proc) -> list[str]:
    lines = []
    while not lines or not lines[-1].startswith("serving"):
        line = proc.stdout.readline()
        assert line, f"server ended early: {lines} {proc.stderr.read()}"
        lines.append(line.rstrip("\n"))
    return lines


def test_that_sitl_serve_serves_the_mission_to_cflib_and_stops_cleanly_on_sigterm(tmp_path):
    base, mocap_port = free_base_port(3), free_tcp_port()
    swarm_file = tmp_path / "sitl.yaml"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    proc = subprocess.Popen(
        [sys.executable, "-m", "phasebal", "sitl", "serve", str(MISSION), "--base-port",
         str(base), "--mocap-port", str(mocap_port), "--write-swarm", str(swarm_file)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        lines = _read_until_serving(proc)
        assert lines[:3] == [f"cf{i + 1} udp://127.0.0.1:{base + i}" for i in range(3)], lines
        assert lines[3].startswith(f"mocap qtm:127.0.0.1:{mocap_port} ")
        assert lines[4].startswith("arena [") and lines[5] == f"swarm file written to {swarm_file}"
        assert lines[6] == (f"fly: phasebal fly {MISSION} --swarm {swarm_file} "
                            f"--mocap qtm:127.0.0.1:{mocap_port}")
        members = load_swarm_file(swarm_file)
        assert [(m.name, m.uri) for m in members] == [
            (f"cf{i + 1}", f"udp://127.0.0.1:{base + i}") for i in range(3)]
        with connected(f"udp://127.0.0.1:{base + 1}") as scf:
            assert scf.cf.platform.get_protocol_version() == 12
            assert scf.cf.param.get_value("phasebal.missionId") == "0"  # not pre-configured
        if importlib.util.find_spec("qtm_rt") is not None:
            from phasebal.mocap import open_mocap

            with open_mocap(f"qtm:127.0.0.1:{mocap_port}") as mocap:
                frame = mocap.next_frame(timeout=3.0)
            assert sorted(frame.tracked) == ["cf1", "cf2", "cf3"]
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=10) == 0
        assert proc.stdout.read().strip() == "stopped"
        assert "Traceback" not in proc.stderr.read()
    finally:
        proc.kill()
        proc.wait()


def test_that_the_printed_swarm_file_and_arena_pass_the_flight_checks_of_the_mission(tmp_path):
    """What `phasebal fly MISSION --swarm FILE` checks before it connects, on serve's output."""
    from phasebal.flight.cli import _with_swarm_arena
    from phasebal.flight.config import flight_plan
    from phasebal.flight.preflight import check_geometry, resolve_drones
    from phasebal.mission import load_mission
    from phasebal.sitl.cli import virtual_arena
    from phasebal.sitl.virtual_swarm import VirtualSwarm
    from phasebal.swarmfile import parse_swarm_arena, swarm_yaml

    for example in ("circle_paper.toml", "ellipse_paper.toml"):
        mission = load_mission(MISSION.parent / example)
        with VirtualSwarm(mission) as swarm:
            arena = virtual_arena(swarm, mission)
            text = swarm_yaml([(n, f"udp://127.0.0.1:{20000 + i}", (*pad, 0.0)) for i, (n, pad)
                               in enumerate(zip(swarm.names, swarm.world.pads, strict=True))],
                              arena)
            pads = swarm.world.pads
        assert parse_swarm_arena(text) == arena
        lo, hi = arena
        for px, py in pads:  # the drones stand inside the arena they are given
            assert lo[0] < px < hi[0] and lo[1] < py < hi[1]
        path = tmp_path / f"{example}.yaml"
        path.write_text(text)
        flown = _with_swarm_arena(mission, path)
        assert flown.values["safety"]["arena_min"] == lo
        assert "arena from the swarm file" in flown.text
        assert [d.uri for d in resolve_drones(flown, path)] == [
            f"udp://127.0.0.1:{20000 + i}" for i in range(3)]
        check_geometry(flown, flight_plan(flown))  # raises PreflightError on a refusal


@pytest.mark.parametrize("args, message", [
    (["missing.toml"], "does not exist"),
    ([str(MISSION), "--count", "0"], "--count must be 1..64"),
    ([str(MISSION), "--count", "65"], "--count must be 1..64"),
    ([str(MISSION), "--step-ms", "0"], "--step-ms must be 1..100"),
])
def test_that_bad_input_is_one_error_line_and_exit_code_2(args, message):
    result = CliRunner().invoke(app, ["sitl", "serve", *args])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], lines


@pytest.mark.parametrize("which", ["udp", "mocap"])
def test_that_a_port_in_use_is_one_error_line_and_exit_code_2(which):
    base, mocap_port = free_base_port(3), free_tcp_port()
    kind = socket.SOCK_DGRAM if which == "udp" else socket.SOCK_STREAM
    with socket.socket(socket.AF_INET, kind) as taken:
        taken.bind(("127.0.0.1", base + 2 if which == "udp" else mocap_port))
        if which == "mocap":
            taken.listen()
        result = CliRunner().invoke(app, ["sitl", "serve", str(MISSION), "--base-port",
                                          str(base), "--mocap-port", str(mocap_port)])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: cannot "), lines
    assert ("base port" if which == "udp" else "MoCap port") in lines[0]
    assert ("--base-port" if which == "udp" else "--mocap-port") in lines[0]
