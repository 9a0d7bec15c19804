"""The host model of Lighthouse and Loco positioning (host/src/host_positioning.c).

Each figure docs/POSITIONING.md states for the virtual drones is measured here
on one drone standing still (a placed drone's estimator has converged).
"""

from __future__ import annotations

import math
import os
import re
from pathlib import Path

import numpy as np
import pytest
from phasebal.swarm.app_instance import AppInstance
from phasebal.swarm.positioning import (
    Anchor,
    BaseStation,
    DronePositioning,
    PositioningError,
    PositioningSettings,
    default_room,
)

ARENA = ((-3.0, -3.0, -0.5), (3.0, 3.0, 2.0))


def drone(settings: PositioningSettings, seed: int = 1, at=(0.5, 0.2, 0.0)):
    d = AppInstance(1, boot_tick=5000)
    pos = DronePositioning(d, settings, seed=seed)
    d.place(*at, 0.0)
    d.start()
    return d, pos


def std(d) -> float:
    return math.sqrt(max(d.log_get(f"kalman.var{a}") for a in "XYZ"))


def test_that_lighthouse_settles_at_millimetres_and_feeds_50_samples_a_second():
    d, pos = drone(default_room("lighthouse", *ARENA))
    try:
        d.advance(2000)
        before = pos.stats()
        d.advance(10000)
        after = pos.stats()
        # Two base stations turn at ~50 Hz each; lighthouse.lh2maxRate thins them to 50/s,
        # each a fix of three axes.
        fixes = (after["measurements"] - before["measurements"]) / 3 / 10.0
        assert 45 <= fixes <= 55
        assert 40 <= (after["throttled"] - before["throttled"]) / 10.0 <= 60
        assert std(d) < 0.004
        assert d.log_get("lighthouse.bsActive") == 0b11
        assert d.log_get("lighthouse.bsReceive") == 0b11
        assert d.log_get("lighthouse.status") == 2
        assert d.log_get("lighthouse.bsGeoVal") == d.log_get("lighthouse.bsCalVal") == 0b11
        assert d.param_get("deck.bcLighthouse4") == 1 and d.param_get("deck.bcLoco") == 0
        d.param_set("lighthouse.lh2maxRate", 20)
        before = pos.stats()
        d.advance(5000)
        fixes = (pos.stats()["measurements"] - before["measurements"]) / 3 / 5.0
        assert 16 <= fixes <= 24
    finally:
        d.close()


def test_that_an_occluded_base_station_leaves_bsactive_within_a_status_window():
    d, pos = drone(default_room("lighthouse", *ARENA))
    try:
        d.advance(1000)
        pos.block(1)
        d.advance(420)  # at most two 200 ms status windows
        assert d.log_get("lighthouse.bsActive") == 0b01
        assert d.log_get("lighthouse.status") == 2
        assert std(d) < 0.005  # one base station still positions
        pos.block(0)
        d.advance(420)
        assert d.log_get("lighthouse.bsActive") == 0
        assert d.log_get("lighthouse.status") == 0
        d.advance(3000)
        grown = std(d)
        assert grown > 0.03  # dead reckoning: the variance grows
        pos.block_all(False)
        d.advance(500)
        assert std(d) < 0.005 < grown
        assert d.log_get("lighthouse.bsActive") == 0b11
    finally:
        d.close()


def test_that_geometry_and_calibration_gate_the_base_stations_as_in_the_firmware():
    room = PositioningSettings("lighthouse", base_stations=(
        BaseStation(-3.5, -3.5, 2.5, geometry=False),
        BaseStation(3.5, 3.5, 2.5, calibration=False)))
    d, pos = drone(room)
    try:
        d.advance(1000)
        assert d.log_get("lighthouse.bsReceive") == 0b11
        assert d.log_get("lighthouse.bsGeoVal") == 0b10
        assert d.log_get("lighthouse.bsCalVal") == 0b01
        assert d.log_get("lighthouse.bsActive") == 0
        assert d.log_get("lighthouse.status") == 1  # received, data missing
        assert std(d) > 0.004
        d.advance(6000)  # the second one's calibration is decoded from the light
        assert d.log_get("lighthouse.bsCalVal") == 0b11
        assert d.log_get("lighthouse.bsCalCon") == 0b10
        assert d.log_get("lighthouse.bsActive") == 0b10
        assert d.log_get("lighthouse.status") == 2
    finally:
        d.close()


def test_that_loco_tdoa2_gives_500_tdoa_a_second_and_no_ranging_state():
    d, pos = drone(default_room("loco", *ARENA))
    try:
        d.advance(3000)
        assert d.log_get("loco.mode") == 2
        assert 490 <= d.log_get("tdoaEngine.stEst") <= 510
        assert d.log_get("ranging.state") == 0  # as 2026.08 in TDoA 2
        assert std(d) < 0.05  # z is the worst axis
        horizontal = math.sqrt(max(d.log_get("kalman.varX"), d.log_get("kalman.varY")))
        assert horizontal < 0.02
        for i in range(4):
            pos.block(i)
        d.advance(1000)
        # Half the anchors: a packet only counts after its predecessor's (consecutive ids).
        assert d.log_get("tdoaEngine.stEst") < 200
        pos.block_all()
        d.advance(1000)
        assert d.log_get("tdoaEngine.stEst") == 0
        assert d.param_get("deck.bcLoco") == d.param_get("deck.bcDWM1000") == 1
    finally:
        d.close()


def test_that_loco_tdoa3_and_twr_run_at_their_rates():
    d, _ = drone(default_room("loco", *ARENA, loco_mode="tdoa3"))
    try:
        d.advance(3000)
        assert d.log_get("loco.mode") == 3
        # Eight anchors, each every 17..22 ms.
        assert 330 <= d.log_get("tdoaEngine.stEst") <= 480
        assert std(d) < 0.06
    finally:
        d.close()
    d, pos = drone(default_room("loco", *ARENA, loco_mode="twr"))
    try:
        d.advance(2000)
        assert d.log_get("loco.mode") == 1
        assert d.log_get("ranging.state") == 0xFF
        pos.block(3)
        # rangingFailedThreshold = 6 failures, one turn of 8 anchors every 24 ms.
        d.advance(6 * 24 + 30)
        assert d.log_get("ranging.state") == 0xFF & ~(1 << 3)
        assert std(d) < 0.05
    finally:
        d.close()


def test_that_the_estimate_error_is_consistent_with_the_logged_variance():
    """The model's error is drawn from the process its covariance describes (NEES ~ 1)."""
    for room in (default_room("lighthouse", *ARENA), default_room("loco", *ARENA)):
        ratios = []
        for seed in range(4):
            d, pos = drone(room, seed=seed)
            try:
                d.advance(1000)
                for k in range(300):
                    d.advance(50)
                    if k == 100:
                        pos.block_all()  # a dropout: the variance and the error grow together
                    if k == 160:
                        pos.block_all(False)
                    st = pos.stats()
                    for a, axis in zip("XYZ", ("err_x", "err_y", "err_z"), strict=True):
                        ratios.append(st[axis] ** 2 / d.log_get(f"kalman.var{a}"))
            finally:
                d.close()
        nees = float(np.mean(ratios))
        assert 0.6 < nees < 1.6, (room.system, nees)


def test_that_a_reset_starts_from_the_firmware_initial_covariance_and_reconverges():
    d, _ = drone(default_room("lighthouse", *ARENA), at=(1.0, -1.0, 0.0))
    try:
        d.advance(1000)
        d.param_set("kalman.resetEstimation", 1)
        d.advance(1)
        assert d.log_get("kalman.varX") == pytest.approx(100.0)  # MAX_COVARIANCE
        assert d.log_get("kalman.varZ") == pytest.approx(1.0, rel=0.01)
        d.advance(1000)
        assert std(d) < 0.005
        assert abs(d.log_get("stateEstimate.x") - 1.0) < 0.02
    finally:
        d.close()


def test_that_with_mocap_the_variance_follows_the_external_poses():
    d = AppInstance(1, boot_tick=5000)
    try:
        d.place(0.0, 0.0, 0.0, 0.0)
        d.start()
        for _ in range(100):
            d.send_extpose(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
            d.advance(10)
        steady = std(d)
        assert steady < 0.01  # locSrv.extPosStdDev = 0.01 m at 100 Hz
        d.advance(5000)
        assert std(d) > 2 * steady
        assert d.param_get("deck.bcLighthouse4") == 0 and d.log_get("lighthouse.status") == 0
    finally:
        d.close()


def test_that_rooms_the_model_cannot_hold_are_refused():
    with pytest.raises(PositioningError, match="at most 4"):
        PositioningSettings("lighthouse", base_stations=(BaseStation(0, 0, 2),) * 5)
    with pytest.raises(PositioningError, match="use one of"):
        PositioningSettings("gps")
    with pytest.raises(PositioningError, match="loco mode"):
        PositioningSettings("loco", anchors=(Anchor(0, 0, 0),), loco_mode="uwb")
    d, pos = drone(default_room("lighthouse", *ARENA))
    try:
        with pytest.raises(PositioningError):
            pos.block(4)
        with pytest.raises(PositioningError):
            pos.set_reception(1.5)
    finally:
        d.close()


# --- names as the firmware's ---------------------------------------------------------------------

_TYPES = {"UINT8": "B", "UINT16": "H", "UINT32": "I", "INT8": "b", "INT16": "h", "INT32": "i",
          "FLOAT": "f"}
_MODELLED = {"deck", "lighthouse", "loco", "tdoa2", "tdoa3", "ranging", "tdoaEngine"}


def _firmware_tree() -> Path | None:
    base = os.environ.get("CRAZYFLIE_BASE") or str(
        Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
        / "phasebal" / "crazyflie-firmware-2026.08")
    path = Path(base)
    return path if (path / "src" / "deck" / "drivers" / "src" / "lighthouse.c").exists() else None


def _firmware_names(tree: Path) -> dict[str, tuple[str, str]]:
    """(kind, type letter) of every group.name the firmware's sources add."""
    names: dict[str, tuple[str, str]] = {}
    add = re.compile(r"(PARAM|LOG)_ADD\w*\(\s*(?:PARAM|LOG)_(\w+?)(?:\s*\|[^,]*)?,\s*([\w-]+)")
    rate = re.compile(r"STATS_CNT_RATE_LOG_ADD\w*\(\s*(\w+)")  # a float log-by-function
    group = re.compile(r"(PARAM|LOG)_GROUP_START\((\w+)\)")
    for source in (tree / "src").rglob("*.c"):
        current: dict[str, str] = {}
        for line in source.read_text(errors="replace").splitlines():
            if m := group.search(line):
                current[m.group(1)] = m.group(2)
            elif (m := rate.search(line)) and "LOG" in current:
                names[f"LOG:{current['LOG']}.{m.group(1)}"] = ("LOG", "f")
            elif m := add.search(line):
                kind, typ, name = m.groups()
                if kind in current:
                    names[f"{kind}:{current[kind]}.{name}"] = (kind, _TYPES.get(typ, "?"))
    return names


def test_that_every_modelled_name_is_the_firmwares_with_its_type():
    tree = _firmware_tree()
    if tree is None:
        pytest.skip("no crazyflie-firmware 2026.08 tree (set CRAZYFLIE_BASE)")
    firmware = _firmware_names(tree)
    d = AppInstance(1)
    try:
        ours = [("PARAM", e) for e in d.params] + [("LOG", e) for e in d.logs]
        checked = 0
        for kind, entry in ours:
            if entry.group not in _MODELLED and entry.full_name not in (
                    "kalman.varX", "kalman.varY", "kalman.varZ"):
                continue
            key = f"{kind}:{entry.full_name}"
            assert key in firmware, f"{key} is not in crazyflie-firmware 2026.08"
            assert firmware[key][1] == entry.fmt, (key, firmware[key], entry.fmt)
            checked += 1
        assert checked >= 25
    finally:
        d.close()
