"""The SITL's MoCap: internal/external injection, published frames, the QTM RT stream."""

from __future__ import annotations

import statistics
from pathlib import Path

import pytest
from phasebal.mission import load_mission
from phasebal.sitl.qtm_rt_server import QtmRtServer, ServedBody
from phasebal.sitl.virtual_swarm import SwarmSizeError, VirtualSwarm, swarm_layout
from phasebal.swarm import MocapSettings
from sitl_helpers import free_base_port

MISSION = Path(__file__).resolve().parents[2] / "examples" / "circle_paper.toml"
EXACT = MocapSettings(position_noise_m=0.0, yaw_noise_rad=0.0, latency_ms=30)


@pytest.fixture(scope="module")
def mission():
    return load_mission(MISSION)


def test_that_published_frames_carry_the_agents_true_poses_after_the_latency(mission):
    with VirtualSwarm(mission, mocap_settings=EXACT) as swarm:
        assert swarm.latest_frame() is None
        swarm.clock(0.1)  # no server: this thread is the loop thread
        frame = swarm.latest_frame()
        assert frame.timestamp == pytest.approx(0.07)  # captured at 70 ms, released at 100 ms
        assert list(frame.poses) == ["cf1", "cf2", "cf3"] == swarm.names
        for name, drone in zip(swarm.names, swarm.world.drones, strict=True):
            truth = drone.truth()
            pose = frame.poses[name]
            assert pose.position == pytest.approx((truth["x"], truth["y"], truth["z"]))
            assert pose.qz**2 + pose.qw**2 == pytest.approx(1.0)
        with swarm.mocap_source() as source:  # in-process, as the ground station reads it
            assert source.next_frame(timeout=1.0) is frame


def test_that_external_mocap_leaves_the_estimator_to_crtp_and_internal_feeds_it(mission):
    ticks = {}
    for mode in ("external", "internal"):
        with VirtualSwarm(mission, mocap=mode, mocap_settings=EXACT) as swarm:
            swarm.clock(0.5)
            ticks[mode] = [d.log_get("locSrvZ.tick") for d in swarm.world.drones]
            assert swarm.latest_frame() is not None  # published either way
    assert ticks["external"] == [0, 0, 0]
    assert all(t != 0 for t in ticks["internal"])


def test_that_noise_and_dropouts_of_the_mocap_settings_apply_to_what_is_published(mission):
    noisy = MocapSettings(position_noise_m=0.01, latency_ms=0, dropout=0.3)
    with VirtualSwarm(mission, mocap_settings=noisy, seed=5) as swarm:
        frames = []
        swarm.add_frame_listener(frames.append)
        pad_x = swarm.world.drones[0].truth()["x"]
        swarm.clock(2.0)
    assert len(frames) == 200  # 100 Hz
    xs = [f.poses["cf1"].x for f in frames if f.poses["cf1"] is not None]
    assert 0.6 * len(frames) < len(xs) < 0.8 * len(frames)
    assert statistics.fmean(xs) == pytest.approx(pad_x, abs=0.003)
    assert statistics.stdev(xs) == pytest.approx(0.01, rel=0.25)
    assert any(f.missing() for f in frames)


def test_that_the_drone_count_can_differ_from_the_missions_agents(mission):
    law, starts, names = swarm_layout(mission, 5)
    assert law.n_agents == 5 and len(starts) == 5
    assert names == ["cf1", "cf2", "cf3", "cf4", "cf5"]
    with pytest.raises(SwarmSizeError):
        swarm_layout(mission, 0)


def test_that_the_qtm_rt_stream_is_read_by_the_qtm_mocap_source(mission):
    pytest.importorskip("qtm_rt")
    from phasebal.mocap import open_mocap

    with VirtualSwarm(mission) as swarm:
        qtm = QtmRtServer([ServedBody(n, None) for n in swarm.names], rate_hz=None).start()
        try:
            swarm.add_frame_listener(qtm.publish)
            swarm.serve(base_port=free_base_port(3))
            truths = swarm.server.call(lambda: [d.truth() for d in swarm.world.drones])
            with open_mocap(f"qtm:{qtm.address}") as mocap:
                first = mocap.next_frame(timeout=3.0)
                second = mocap.next_frame(timeout=3.0)
            assert mocap.body_names == tuple(swarm.names)
        finally:
            qtm.stop()
    assert second.timestamp - first.timestamp == pytest.approx(0.01, abs=1e-6)  # sim clock
    for name, truth in zip(swarm.names, truths, strict=True):
        pose = first.poses[name]
        assert pose.position == pytest.approx((truth["x"], truth["y"], truth["z"]), abs=0.01)
    assert "streamframes stop" in qtm.commands
