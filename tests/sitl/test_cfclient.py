"""cfclient 2026.8.1's own window against a virtual drone (headless: Qt's offscreen platform).

``cfclient_probe.py`` runs cfclient's MainUI, with every tab, in a process of
its own; this test serves one virtual drone running the app and reads the
probe's report: every parameter in the Parameters tab's tree got its value, a
Set made with the tab's value field and button reached the drone and reads
back, and the log blocks the Flight tab and the window start on connect
(motors, thrust, can-fly, supervisor; battery) were accepted and stream.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from phasebal.mission import load_mission
from phasebal.sitl import VirtualSwarm
from phasebal.sitl.server import free_base_port

pytest.importorskip("cfclient", reason="cfclient is a test extra (pip install '.[test]')")
pytest.importorskip("PyQt6.QtWidgets", reason="PyQt6 needs the Qt system libraries")

ROOT = Path(__file__).resolve().parents[2]
PROBE = Path(__file__).with_name("cfclient_probe.py")


def test_that_cfclients_parameter_tree_gets_every_value_a_set_sticks_and_flight_logs_run(
        tmp_path):
    mission = load_mission(ROOT / "examples/circle_paper.toml")
    with VirtualSwarm(mission, count=1, mocap="internal") as swarm:
        swarm.serve(base_port=free_base_port(1, range(30100, 31000, 10)), step_s=0.01)
        env = dict(os.environ, QT_QPA_PLATFORM="offscreen", XDG_CONFIG_HOME=str(tmp_path),
                   HOME=str(tmp_path), PYTHONUNBUFFERED="1")
        done = subprocess.run([sys.executable, str(PROBE), swarm.server.uris[0],
                               "pid_attitude.pitch_kd", "0.4321"],
                              capture_output=True, text=True, timeout=240, env=env)
        lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
        assert done.returncode == 0 and lines, done.stdout[-2000:] + done.stderr[-2000:]
        report = json.loads(lines[-1])
        backend = swarm.backends[0]
        on_drone = swarm.server.call(lambda: backend.param_value("pid_attitude.pitch_kd"))
    # Every parameter of the drone's TOC is in the tree, each with its value.
    assert report["param_count"] == report["toc_count"] == len(backend.param_toc())
    assert report["empty"] == []
    # The tab showed the firmware's value, the Set reached the drone and reads back.
    assert float(report["shown_before"]) == 0.0
    assert float(report["value_after_set"]) == pytest.approx(0.4321)
    assert float(report["cflib_value"]) == pytest.approx(0.4321)
    assert on_drone == pytest.approx(0.4321)
    # The log blocks cfclient starts on connect were accepted and run, without an error.
    blocks = {b["name"]: b for b in report["log_blocks"]}
    assert {"Motors", "Battery"} <= set(blocks), blocks
    for name in ("Motors", "Battery"):  # the others are the Log Blocks tab's, started on demand
        assert blocks[name]["added"] and blocks[name]["started"], blocks[name]
    assert {"motor.m1", "stabilizer.thrust", "sys.canfly", "supervisor.info"} <= set(
        blocks["Motors"]["variables"])
    assert report["errors"] == []
    assert 4000 <= report["battery_mv"] <= 4200 and report["volts_text"].startswith("4.")
    assert report["supervisor_bitfield"] & 0x0008  # can fly: the Arm / take-off controls
