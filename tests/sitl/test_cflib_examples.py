"""cflib 0.1.34's own example scripts and system tests, unmodified, against virtual drones.

The scripts come from cflib's source package, which pip downloads
(``pip download --no-binary :all: --no-deps cflib==0.1.34``) into a cache
directory outside the repository (``$PHASEBAL_CACHE``, default
``~/.cache/phasebal``). Each runs in its own process, as a user runs it, with
``CFLIB_URI`` naming its virtual drone; the few that name radio or USB URIs
in their code run under ``cflib_uri_wrapper.py``, which sends those links to
the virtual drones and changes nothing else. The drones run the app in the
lock-step swarm simulation with the simulated MoCap fed to their estimators
(``mocap="internal"``: what a positioning deck gives a real one), so cflib's
``reset_estimator`` settles.

What cannot pass on a virtual drone, and why (docs/SITL.md keeps the list):

- ``step-by-step/sbs_motion_commander.py``: waits for a Flow deck
  (``deck.bcFlow2``); a virtual drone has no deck, and the script says "No
  flow deck detected!" and exits 1, as on a bare Crazyflie 2.1 (checked);
- ``lighthouse/upload_geos.py``, ``lighthouse/multi_bs_geometry_estimation.py``:
  need a Lighthouse deck (its memory) and, for the second, a person at the
  keyboard;
- ``sys_test/single_cf_grounded/test_bootloader.py``,
  ``test_power_switch.py``: the bootloader and the nRF's power switch;
- ``sys_test/swarm_test_rig``: every test first power-cycles the drones
  (cflib's ``PowerSwitch``, through the nRF): under the wrapper it does
  nothing, so ``test_that_all_devices_are_restarted*`` test nothing and are
  not run; the connection-time scaling tests are not run for their length
  (about 45 connections of 10 drones), nor ``test_response_time``, which
  asserts wall-clock echo times (10 ms) that depend on the machine's load
  (it passes on an idle machine).
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import sys
import tarfile
import threading
import time
import warnings
from pathlib import Path

import pytest
from phasebal.mission import load_mission
from phasebal.sitl import VirtualSwarm
from phasebal.sitl.server import free_base_port

ROOT = Path(__file__).resolve().parents[2]
WRAPPER = Path(__file__).with_name("cflib_uri_wrapper.py")
CFLIB_VERSION = "0.1.34"
#: Drones: one per flying example (each starts fresh), four for sbs_swarm.
N_DRONES = 12


def cache_dir() -> Path:
    base = os.environ.get("PHASEBAL_CACHE") or Path(
        os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "phasebal"
    return Path(base)


def cflib_source() -> Path:
    """cflib's source package, downloaded once with pip and unpacked (examples/, sys_test/)."""
    root = cache_dir() / f"cflib-sdist-{CFLIB_VERSION}"
    tree = root / f"cflib-{CFLIB_VERSION}"
    if (tree / "examples").is_dir() and (tree / "sys_test").is_dir():
        return tree
    root.mkdir(parents=True, exist_ok=True)
    done = subprocess.run([sys.executable, "-m", "pip", "download", "--no-binary", ":all:",
                           "--no-deps", f"cflib=={CFLIB_VERSION}", "-d", str(root)],
                          capture_output=True, text=True, timeout=600)
    archives = sorted(root.glob(f"cflib-{CFLIB_VERSION}.tar.gz"))
    if done.returncode != 0 or not archives:
        message = (f"cflib {CFLIB_VERSION}'s source package could not be downloaded with pip: "
                   "its examples and system tests are NOT run\n" + done.stderr[-500:])
        warnings.warn(message, stacklevel=1)
        pytest.skip(message)
    with tarfile.open(archives[0]) as archive:
        archive.extractall(root, filter="data")
    return tree


@pytest.fixture(scope="module")
def cflib_tree() -> Path:
    return cflib_source()


@pytest.fixture(scope="module")
def swarm():
    mission = load_mission(ROOT / "examples/circle_paper.toml")
    with VirtualSwarm(mission, count=N_DRONES, mocap="internal") as vs:
        vs.serve(base_port=free_base_port(N_DRONES, range(24000, 30000, 50)), step_s=0.01)
        yield vs


def truth(vs, i):
    return vs.server.call(lambda: vs.world.drones[i].truth())


class Track:
    """Samples drone ``i``'s true state every 50 ms while a script runs."""

    def __init__(self, vs, i):
        self.vs, self.i, self.samples = vs, i, []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        while not self._stop.is_set():
            self.samples.append(truth(self.vs, self.i))
            time.sleep(0.05)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()

    def max(self, key):
        return max(s[key] for s in self.samples)

    def span(self, key):
        return max(s[key] for s in self.samples) - min(s[key] for s in self.samples)


def start(script: Path, cwd: Path, uri: str | None = None, uri_map=None, args=(), env=None):
    environment = dict(os.environ, PYTHONUNBUFFERED="1", **(env or {}))
    if uri:
        environment["CFLIB_URI"] = uri
    command = [sys.executable]
    if uri_map is not None:
        environment["PHASEBAL_URI_MAP"] = json.dumps(uri_map)
        command.append(str(WRAPPER))
    cwd.mkdir(parents=True, exist_ok=True)
    return subprocess.Popen(command + [str(script), *args], cwd=cwd, env=environment,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def finish(process, timeout: float) -> tuple[int, str]:
    try:
        out, _ = process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        process.kill()
        out, _ = process.communicate()
        return -9, out
    return process.returncode, out


#: (script, drone, timeout s, text its output must contain)
FLYING = {
    "autonomy/autonomous_sequence.py": (0, 150, "Setting position (0.0, 0.0, 0.0, 0)"),
    "autonomy/autonomous_sequence_high_level.py": (1, 120, "The sequence is"),
    "autonomy/motion_commander_demo.py": (2, 120, "Doing other work"),
}
GROUNDED = {
    "logging/basiclog.py": (3, 90, "[Stabilizer]: stateEstimate.x:"),
    "logging/basiclog_sync.py": (4, 90, "'stabilizer.roll':"),
    "parameters/basicparam.py": (5, 120, "Read back: pid_attitude.pitch_kd=0.1234"),
    "parameters/persistent_params.py": (6, 120, "Cleared ring.effect!"),
    "parameters/persistent_params_from_file.py": (7, 90, ""),
    "step-by-step/sbs_connect_log_param.py": (7, 90,
                                              "parameter stabilizer.estimator set at number: 2"),
}


def test_that_cflibs_examples_run_unmodified_against_virtual_drones(cflib_tree, swarm, tmp_path):
    examples = cflib_tree / "examples"
    uris = swarm.server.uris
    swarm_map = {f"radio://0/20/2M/E7E7E7E70{k + 1}": uris[8 + k] for k in range(4)}
    runs = {}
    # The flying ones and the swarm first (they take longest), then the rest alongside.
    for name, (drone, timeout, _) in FLYING.items():
        runs[name] = (start(examples / name, tmp_path / Path(name).stem, uris[drone]), timeout)
    runs["step-by-step/sbs_swarm.py"] = (start(examples / "step-by-step/sbs_swarm.py",
                                               tmp_path / "sbs_swarm", uri_map=swarm_map), 150)
    tracks = {name: Track(swarm, FLYING[name][0]).__enter__() for name in FLYING}
    swarm_track = [Track(swarm, 8 + k).__enter__() for k in range(4)]
    results = {}
    try:
        for name, (drone, timeout, _) in GROUNDED.items():  # one at a time: they share drones
            results[name] = finish(start(examples / name, tmp_path / Path(name).stem,
                                         uris[drone]), timeout)
        no_flow = finish(start(examples / "step-by-step/sbs_motion_commander.py",
                               tmp_path / "sbs_mc", uris[3]), 60)
        for name, (process, timeout) in runs.items():
            results[name] = finish(process, timeout)
    finally:
        for t in list(tracks.values()) + swarm_track:
            t.__exit__()
    failures = [f"{name}: exit {rc}\n{out[-1500:]}" for name, (rc, out) in results.items()
                if rc != 0]
    assert not failures, "\n\n".join(failures)
    for name, (_, _, expected) in {**FLYING, **GROUNDED}.items():
        assert expected in results[name][1], f"{name}:\n{results[name][1][-1500:]}"
    # A bare Crazyflie has no Flow deck: the script says so and gives up, as on hardware.
    assert no_flow[0] == 1 and "No flow deck detected!" in no_flow[1], no_flow[1][-800:]
    # They flew what they say, and every landing left the drone ready to fly again.
    seq = tracks["autonomy/autonomous_sequence.py"]
    assert seq.max("z") == pytest.approx(1.2, abs=0.1) and seq.span("x") > 0.9
    fig8 = tracks["autonomy/autonomous_sequence_high_level.py"]
    # (the host response model overshoots a 2 s take-off to 1 m by about 0.1 m)
    assert fig8.max("z") == pytest.approx(1.0, abs=0.15) and fig8.span("x") > 1.5
    mc = tracks["autonomy/motion_commander_demo.py"]  # body frame: the pad's yaw is random
    assert mc.max("z") > 0.4 and math.hypot(mc.span("x"), mc.span("y")) > 0.5
    assert all(t.max("z") > 0.9 for t in swarm_track)
    ready = ("Landed", "Ready to fly", "Pre-flight checks passed", "Arming", "Reset",
             "Pre-flight checks not passed")
    for i in (0, 1, 2, 8, 9, 10, 11):
        state = truth(swarm, i)
        assert state["z"] < 0.05 and not state["crashed"] and not state["locked"], (i, state)
        # "Flying" lasts 2 s after the motors stop (the supervisor's hysteresis), then lands.
        deadline = time.monotonic() + 5.0
        while (swarm.server.call(lambda d=swarm.world.drones[i]: d.supervisor_state) not in ready
               and time.monotonic() < deadline):
            time.sleep(0.1)
        assert swarm.server.call(lambda d=swarm.world.drones[i]: d.supervisor_state) in ready, i
    # After the MotionCommander landing (motors cut near the floor) the drone takes off again
    # (with the high-level commander after notify-setpoint-stop: the script's close_link left
    # a thrust-0 setpoint at CRTP priority, as on a real 2026.08 drone).
    backend = swarm.backends[2]
    swarm.server.call(lambda: backend.notify_setpoint_stop(0))
    assert swarm.server.call(lambda: backend.hl_takeoff(0.5, 1.0, None, 0)) == 0
    deadline = time.monotonic() + 4.0
    while truth(swarm, 2)["z"] < 0.4 and time.monotonic() < deadline:
        time.sleep(0.05)
    assert truth(swarm, 2)["z"] > 0.4
    swarm.server.call(lambda: backend.hl_land(0.0, 1.0, None, 0))
    # basicparam's write stuck; persistent_params stored and cleared ring.effect.
    assert swarm.server.call(lambda: swarm.backends[5].param_value(
        "pid_attitude.pitch_kd")) == pytest.approx(0.1234)
    assert "Persisted ring.effect!" in results["parameters/persistent_params.py"][1]


RIG_TESTS = [
    "sys_test.swarm_test_rig.test_logging",
    "sys_test.swarm_test_rig.test_memory_map.TestMemoryMapping.test_memory_mapping_with_one_cf",
    "sys_test.swarm_test_rig.test_memory_map.TestMemoryMapping.test_memory_mapping_with_all_cfs",
    "sys_test.swarm_test_rig.test_connection.TestConnection."
    "test_that_the_same_cf_object_can_be_connected_multiple_times",
]


def test_that_cflibs_system_tests_pass_against_virtual_drones(cflib_tree, swarm, tmp_path):
    """cflib's swarm test rig (10 drones) and the link tests of its grounded single drone."""
    work = tmp_path / "systest"
    shutil.copytree(cflib_tree / "sys_test", work / "sys_test")
    uris = swarm.server.uris
    rig = {f"radio://0/42/2M/E7E7E742{k + 1:02X}": uris[k] for k in range(10)}
    env = dict(os.environ, PYTHONUNBUFFERED="1", PHASEBAL_URI_MAP=json.dumps(rig),
               PHASEBAL_POWER_SWITCH="none")
    done = subprocess.run([sys.executable, str(WRAPPER), "-m", "unittest", "-v", *RIG_TESTS],
                          cwd=work, env=env, capture_output=True, text=True, timeout=600)
    report = done.stdout + done.stderr
    assert done.returncode == 0 and re.search(r"\nOK\s*$", report), report[-3000:]
    assert "Ran 5 tests" in report, report[-500:]  # 2 logging, 2 memory maps, 1 connection
    # The grounded single drone's link tests, over the UDP link in place of USB.
    grounded = work / "sys_test/single_cf_grounded"
    env = dict(os.environ, PYTHONUNBUFFERED="1", CFLIB_URI=uris[3],
               PHASEBAL_URI_MAP=json.dumps({"usb://0": uris[3]}))
    done = subprocess.run([sys.executable, str(WRAPPER), "-m", "unittest", "-v", "test_link"],
                          cwd=grounded, env=env, capture_output=True, text=True, timeout=300)
    report = done.stdout + done.stderr
    assert done.returncode == 0 and "Ran 4 tests" in report, report[-3000:]
