"""Fixtures of the ground-station tests: flight missions and virtual Crazyflies running the app."""

from __future__ import annotations

import contextlib
import itertools
import os
import subprocess
import sys
import threading
from pathlib import Path

import phasebal
import pytest
from phasebal.mission import parse_mission
from phasebal.sitl import server

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
ARENA = "[safety]\narena_min = [-3.5, -3.5, -0.5]\narena_max = [3.5, 3.5, 2.0]\n"
#: Maneuver length of the flight tests (s): SITL runs at wall-clock rate.
MANEUVER_S = 25
#: rad: gap error and order parameter after the maneuver of a flight of virtual drones (the bare
#: law reaches 1e-3 by 20 s; a flight adds pose noise, the velocity loop and the time alignment
#: of four-rate telemetry).
GAP_TOLERANCE = 0.03
_ports = itertools.count(21000 + 40 * (os.getpid() % 200), 10)


def mission_text(name: str = "circle_paper", *, maneuver_s: float = MANEUVER_S,
                 heading_mode: str | None = None, flight: str = "", safety: str = "",
                 uris: list[str] | None = None) -> str:
    """A paper mission made flyable: arena, a short maneuver, optional overrides."""
    text = (EXAMPLES / f"{name}.toml").read_text()
    if heading_mode:
        text = text.replace("rate_hz = 50", f'rate_hz = 50\nheading_mode = "{heading_mode}"', 1)
    if uris:
        parts = text.split("[[agents]]")
        text = parts[0] + "".join(
            f"[[agents]]\nuri = \"{uri}\"{part}" for uri, part in zip(uris, parts[1:], strict=True))
    text += f"\n[flight]\nmaneuver_s = {maneuver_s}\n{flight}\n{ARENA}{safety}"
    return text


def write_mission(tmp_path: Path, text: str, name: str = "mission.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def free_base_port(count: int = 3) -> int:
    return server.free_base_port(count, _ports)


@contextlib.contextmanager
def virtual_swarm(text: str, *, qtm: bool = False):
    """VirtualSwarm of the mission, served on free ports; with ``qtm`` also a QTM RT stream."""
    from phasebal.sitl.qtm_rt_server import QtmRtServer, ServedBody
    from phasebal.sitl.virtual_swarm import VirtualSwarm

    mission = parse_mission(text)
    with VirtualSwarm(mission) as swarm:
        swarm.serve(base_port=free_base_port(len(mission.agents)))
        server = None
        if qtm:
            server = QtmRtServer([ServedBody(n, None) for n in swarm.names], rate_hz=None).start()
            swarm.add_frame_listener(server.publish)
        try:
            yield swarm, server
        finally:
            if server is not None:
                server.stop()


def swarm_yaml(uris: list[str], names: list[str]) -> str:
    robots = "".join(f"  {n}:\n    enabled: true\n    uri: {u}\n    type: cf21\n"
                     for n, u in zip(names, uris, strict=True))
    return ("fileversion: 3\nrobots:\n" + robots + "robot_types:\n  cf21:\n"
            "    battery: {voltage_warning: 3.8, voltage_critical: 3.7}\n")


def truth(swarm) -> list[dict]:
    """True state of every virtual drone (read in the server's loop thread)."""
    return swarm.server.call(lambda: [d.truth() for d in swarm.world.drones])


def landed(swarm) -> bool:
    return all(t["z"] < 0.05 for t in truth(swarm))


@pytest.fixture
def cache_dir(tmp_path_factory):
    return str(tmp_path_factory.getbasetemp() / "cflib-toc")


class CuttableFactory:
    """cflib's CachedCfFactory, with one drone's link cut on demand, either way or both.

    ``up`` cut: the drone hears nothing from the ground (cflib's sends are
    dropped); ``down`` cut: the ground hears nothing from the drone (cflib's
    receives are dropped). Each is a ``threading.Event``: set to cut, clear to
    restore.
    """

    def __init__(self, uri: str, cache: str):
        import cflib.crtp
        from cflib.crazyflie.swarm import CachedCfFactory

        cflib.crtp.init_drivers()
        self.uri = uri
        self.up = threading.Event()
        self.down = threading.Event()
        self.inner = CachedCfFactory(rw_cache=cache)

    def cut(self, up: bool = True, down: bool = True) -> None:
        if up:
            self.up.set()
        if down:
            self.down.set()

    def restore(self) -> None:
        self.up.clear()
        self.down.clear()

    def construct(self, uri: str):
        scf = self.inner.construct(uri)
        if uri != self.uri:
            return scf
        cf = scf.cf
        send = cf.send_packet

        def cut_send(pk, *args, **kwargs):
            if not self.up.is_set():
                send(pk, *args, **kwargs)

        def patch_receive(_uri):
            receive = cf.link.receive_packet

            def cut_receive(wait=0):
                pk = receive(wait)
                return None if self.down.is_set() else pk

            cf.link.receive_packet = cut_receive

        cf.send_packet = cut_send
        cf.link_established.add_callback(patch_receive)
        return scf


@contextlib.contextmanager
def fly_process(mission: Path, qtm_address: str, out: Path, tmp_path: Path):
    """``phasebal fly MISSION --mocap qtm:ADDRESS`` as a user runs it, in its own process.

    Yields ``(proc, lines)`` once the flight is in its run phase (``lines`` keeps growing with
    the output); a process still running at the end is killed.
    """
    src = str(Path(phasebal.__file__).resolve().parents[1])
    env = dict(os.environ, PYTHONUNBUFFERED="1", XDG_CACHE_HOME=str(tmp_path / "cache"))
    env["PYTHONPATH"] = os.pathsep.join([src, env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    proc = subprocess.Popen(
        [sys.executable, "-m", "phasebal", "fly", str(mission), "--mocap", f"qtm:{qtm_address}",
         "--out", str(out), "--no-live"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    lines: list[str] = []
    running = threading.Event()

    def read() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append(line)
            if "phase run" in line:
                running.set()

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        assert running.wait(60), "".join(lines)
        yield proc, lines
    finally:
        if proc.poll() is None:
            proc.kill()
        reader.join(5)
