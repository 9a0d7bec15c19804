"""Every way the link can fail, and the next mission after it: `phasebal fly` against virtual
Crazyflies running the app, through unmodified cflib (real time).

Each test flies two missions on the same drones: the first loses one drone's link in one
direction or both, two seconds into the maneuver; every drone must land, and the metadata
must say what happened and when, as measured. The second is a short normal mission that must
complete without a failsafe.
"""

from __future__ import annotations

import json
import threading

import pytest
from conftest import CuttableFactory, landed, mission_text, truth, virtual_swarm, write_mission
from phasebal.flight.cli import fly_mission
from phasebal.flight.preflight import DroneSpec
from phasebal.mission import parse_mission

#: Quick missions: short take-off, go-to and landing. The heartbeat timeout is the default 1 s:
#: shorter ones fire on a loaded machine when the ground's own threads stall.
QUICK = "takeoff_s = 1.0\ngoto_speed = 1.0\nland_s = 1.5\n"
SAFETY = "heartbeat_timeout_s = 1.0\n"
CUT_AFTER_S = 2.0  # into the maneuver


def fly(swarm, tmp_path, name: str, maneuver_s: float, factory, on_phase=None):
    text = mission_text("circle_paper", maneuver_s=maneuver_s, flight=QUICK, safety=SAFETY)
    mission = parse_mission(text, write_mission(tmp_path, text, f"{name}.toml"))
    drones = [DroneSpec(n, u, n) for n, u in zip(swarm.names, swarm.uris, strict=True)]
    code = fly_mission(mission, drones, swarm.mocap_source(), "sitl", tmp_path / name,
                       factory=factory, live=False, on_phase=on_phase)
    meta = json.loads((tmp_path / name / "metadata.json").read_text())
    return code, meta


def cut_during_run(factory, up: bool, down: bool, restore_after_s: float):
    def on_phase(name: str) -> None:
        if name == "run":
            threading.Timer(CUT_AFTER_S, factory.cut, kwargs=dict(up=up, down=down)).start()
            threading.Timer(CUT_AFTER_S + restore_after_s, factory.restore).start()
    return on_phase


def second_mission_flies_normally(swarm, tmp_path, factory) -> None:
    code, meta = fly(swarm, tmp_path, "second", 3.0, factory)
    assert code == 0, meta["reason"]
    assert meta["outcome"] == "completed" and meta["failsafes"] == [], meta["failsafes"]
    assert meta["lost_drones"] == {} and meta["ground_failures"] == []
    assert landed(swarm)
    assert not any(t["locked"] or t["crashed"] for t in truth(swarm))


@pytest.mark.parametrize("direction", ["ground_cannot_hear_the_drone", "full_cut"])
def test_that_a_drone_the_ground_cannot_hear_is_landed_and_what_happened_is_measured(tmp_path,
                                                                                direction):
    with virtual_swarm(mission_text("circle_paper")) as (swarm, _):
        factory = CuttableFactory(swarm.uris[1], str(tmp_path / "cache"))
        up = direction == "full_cut"
        code, meta = fly(swarm, tmp_path, "first", 30.0, factory,
                         cut_during_run(factory, up=up, down=True, restore_after_s=3.5))
        assert code == 1 and "cf2: link lost" in meta["reason"]
        assert landed(swarm)
        run_at = meta["timings_s"]["run"]
        lost = meta["lost_drones"]["cf2"]
        # Measured: lost one link timeout (1 s) after the cut, heartbeats stopped at once.
        assert run_at + CUT_AFTER_S + 0.9 <= lost["lost_at_s"] <= run_at + CUT_AFTER_S + 1.6
        assert lost["heartbeats_stopped_at_s"] - lost["lost_at_s"] < 0.2
        assert lost["land_commands"] >= 2 and lost["first_land_at_s"] - lost["lost_at_s"] < 0.3
        assert meta["heartbeats"]["stopped_for"]["cf2"] is not None
        # MoCap saw it come down, and the link's return told how it ended.
        assert lost["mocap_landed_at_s"] is not None and lost["mocap_landed_at_s"] > run_at
        assert lost["back_at_s"] is not None and lost["state_read_back"] == "IDLE"
        assert lost["stop_commands"] == 0  # confirmed down before the emergency stop was due
        if direction == "full_cut":
            # It heard nothing, its MoCap poses included (they come over the same link): its
            # own MoCap failsafe (2 x 0.3 s) landed it before its heartbeat one (1 s) could.
            assert lost["last_error_read_back"] == 80
            fs = [f for f in meta["failsafes"] if f["drone"] == "cf2"]
            assert fs and fs[0]["code"] == 80 and fs[0]["confirmed"], meta["failsafes"]
            assert fs[0]["how"] == "read back when the link returned"
        else:
            # It still heard the ground: the LAND commands brought it down at once, and the
            # heartbeats it no longer got made it a failsafe landing (1 s into the 1.5 s
            # descent): its own failsafe fired although it heard the ground.
            assert lost["mocap_landed_at_s"] - lost["first_land_at_s"] < 1.5 + 0.6
            assert lost["last_error_read_back"] == 81
        assert all(f["code"] is not None for f in meta["failsafes"])
        second_mission_flies_normally(swarm, tmp_path, factory)


def test_that_a_drone_that_cannot_hear_the_ground_lands_by_its_failsafe_and_the_rest_follow(
        tmp_path):
    # 1.5 s of silence towards the drone: its MoCap poses come over that link too, so its
    # first failsafe is the MoCap one (hover after 0.3 s, land after 0.6 s), before its
    # heartbeat one (1 s). The drone still answers a ground it heard within 2 s, so the
    # ground hears it all along and sees the failsafe as it happens.
    with virtual_swarm(mission_text("circle_paper")) as (swarm, _):
        factory = CuttableFactory(swarm.uris[2], str(tmp_path / "cache"))
        code, meta = fly(swarm, tmp_path, "first", 30.0, factory,
                         cut_during_run(factory, up=True, down=False, restore_after_s=1.5))
        assert code == 1 and "cf3: failsafe" in meta["reason"]
        assert landed(swarm)
        assert meta["lost_drones"] == {}  # the ground heard it all along
        fs = [f for f in meta["failsafes"] if f["drone"] == "cf3"]
        assert fs and fs[0]["code"] == 80 and fs[0]["how"] == "reported by the drone", fs
        run_at = meta["timings_s"]["run"]
        # Measured when the ground saw it: 0.6 s after the cut, plus a telemetry period or two.
        assert run_at + CUT_AFTER_S + 0.5 <= fs[0]["t"] <= run_at + CUT_AFTER_S + 1.4
        assert meta["timings_s"]["emergency_land"] >= fs[0]["t"]
        assert not any(f["drone"] != "cf3" for f in meta["failsafes"])  # the rest were landed
        second_mission_flies_normally(swarm, tmp_path, factory)
