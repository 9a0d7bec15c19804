"""The virtual drone's TOCs are a real Crazyflie 2.1's: the generated data file and its use."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
from phasebal.sitl import firmware_toc
from phasebal.sitl.app_backend import DOCUMENTED_PARAMS, AppBackend
from phasebal.swarm import AppInstance

ROOT = Path(__file__).resolve().parents[2]


def firmware_tree() -> Path | None:
    """CRAZYFLIE_BASE, else the tree the shared tools script prints, else None."""
    if os.environ.get("CRAZYFLIE_BASE"):
        return Path(os.environ["CRAZYFLIE_BASE"])
    # shared/ lies beside the repository (CI, the main checkout) or beside its worktrees.
    scripts = [top / "shared/tools/crazyflie-firmware.sh" for top in ROOT.parents[:2]]
    script = next((s for s in scripts if s.is_file()), None)
    if script is None:
        return None
    out = subprocess.run(["bash", str(script)], capture_output=True, text=True)
    return Path(out.stdout.strip()) if out.returncode == 0 and out.stdout.strip() else None


@pytest.fixture(scope="module")
def app():
    drone = AppInstance(radio_id=3)
    drone.start()
    yield AppBackend(drone, "cf3")
    drone.close()


def test_that_the_data_file_is_what_the_firmware_tree_builds():
    """Staleness: rebuild the tables from a crazyflie-firmware tree and compare."""
    base = firmware_tree()
    if base is None or not (base / "tools/make/oot.mk").is_file():
        message = ("no crazyflie-firmware tree (set CRAZYFLIE_BASE): the staleness of "
                   "ground/phasebal/sitl/firmware_toc.json is NOT checked")
        warnings.warn(message, stacklevel=1)
        pytest.skip(message)
    done = subprocess.run([sys.executable, str(ROOT / "tools/firmware_toc.py"), "--base",
                           str(base), "--check"], capture_output=True, text=True, timeout=1800)
    assert done.returncode == 0, done.stderr + done.stdout


def test_that_the_tables_are_a_crazyflie_21s_with_the_app_kalman_and_pid():
    toc = firmware_toc.load()
    header = json.loads(firmware_toc.DATA_FILE.read_text())
    assert (len(toc.params), len(toc.logs)) == (header["param_count"], header["log_count"])
    assert len(toc.params) > 300 and len(toc.logs) > 500  # several hundred, as a real one
    names = {f"{p.group}.{p.name}" for p in toc.params}
    logs = {f"{s.group}.{s.name}" for s in toc.logs}
    # What cfclient and cflib's examples and system tests ask for.
    assert {"deck.bcZRanger", "deck.bcLighthouse4", "pid_attitude.pitch_kd", "kalman.initialX",
            "led.bitmask", "system.taskDump", "memTst.resetW", "hlCommander.groupmask",
            "stabilizer.estimator", "phasebal.missionId"} <= names
    assert {"stabilizer.roll", "stabilizer.thrust", "motor.m1", "motor.m4", "pm.state",
            "pm.vbat", "sys.canfly", "supervisor.info", "kalman.stateX", "kalman.varPZ",
            "memTst.errCntW", "phasebal.psi"} <= logs
    # The configured estimator and controller are compiled in: their groups are there.
    assert any(p.group == "kalman" for p in toc.params)
    assert any(p.group == "pid_rate" for p in toc.params)
    assert all(len(p.group) + len(p.name) <= 24 for p in toc.params + toc.logs)


def test_that_a_changed_table_changes_the_crc(tmp_path):
    data = json.loads(firmware_toc.DATA_FILE.read_text())
    first = next(i for i, row in enumerate(data["params"]) if not row[0] & 0x80)
    data["params"][first][2] += "X"
    changed = tmp_path / "toc.json"
    changed.write_text(json.dumps(data))
    with pytest.raises(firmware_toc.FirmwareTocError, match="CRCs"):
        firmware_toc.load(changed)


def test_that_every_param_boots_at_the_firmware_default_unless_documented(app):
    toc = firmware_toc.load()
    stored = [i for i, spec in enumerate(toc.params)  # those the host platform does not model
              if app.param_source(i) == "stored"]
    assert len(stored) > 250
    for index in stored:
        spec = toc.params[index]
        full = f"{spec.group}.{spec.name}"
        if full in DOCUMENTED_PARAMS or full == "cpu.id0":
            continue
        assert app.read_param(index) == toc.param_defaults[index], full
    for index in range(len(toc.params)):  # cflib's default request: the firmware's, always
        assert app.param_default(index) == (toc.param_defaults[index]
                                            or bytes(toc.params[index].type.size))
    assert app.param_value("cpu.flash") == 1024 and app.param_value("cpu.id0") == 3
    assert app.param_value("deck.bcZRanger") == 0  # decks: all absent


def test_that_a_write_to_a_param_the_model_does_not_use_is_stored_and_read_back(app):
    toc = firmware_toc.load()
    index = toc.param_index("pid_attitude.pitch_kd")
    app.write_param(index, toc.params[index].type.pack(0.1234))
    assert app.param_value("pid_attitude.pitch_kd") == pytest.approx(0.1234)
    assert app.param_default(index) == toc.param_defaults[index]  # the default stays


def test_that_the_host_values_are_what_the_firmware_names_them(app):
    toc = firmware_toc.load()
    app.drone.advance(100)

    def log(name):
        spec = toc.logs[toc.log_index(name)]
        return spec.type.unpack(app.read_log(toc.log_index(name)))

    assert log("sys.canfly") == 1 and log("supervisor.info") & 0x0008  # ready to fly
    assert log("pm.vbat") == pytest.approx(4.1, abs=0.01) and log("pm.state") == 0
    assert log("pm.batteryLevel") == 90  # the firmware's table tops out at 90 %
    assert log("motor.m1") == 0 and log("stabilizer.thrust") == 0.0
    assert log("acc.z") == pytest.approx(1.0, abs=1e-6)  # 1 g up, at rest
    assert 0.0 < abs(log("stabilizer.roll")) < 0.05  # level, with the estimator's noise
    assert app.hl_takeoff(1.0, 2.0, None, 0) == 0
    app.drone.advance(3000)
    assert log("kalman.stateZ") == pytest.approx(1.0, abs=0.02)
    assert log("stateEstimate.z") == log("kalman.stateZ")
    assert log("sys.isFlying") == 1 and log("supervisor.info") & 0x0010
    assert 30000 < log("motor.m2") < 42000  # hover thrust about posCtlPid.thrustBase
    assert log("stabilizer.thrust") == pytest.approx(log("motor.m3"), abs=1.0)
