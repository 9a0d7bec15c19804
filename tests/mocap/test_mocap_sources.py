"""libmotioncapture's mock, the simulated source, replay, statistics and the MoCap strings."""

import math
import sys
import time

import pytest
from phasebal.mocap import (
    BodyPose,
    Frame,
    MocapConnectError,
    MocapRecorder,
    MocapSpecError,
    MocapStats,
    MocapTimeoutError,
    MocapUnavailableError,
    ReplayMocap,
    SimulatedMocap,
    matrix_from_quaternion,
    open_mocap,
    parse_mocap_spec,
    quaternion_from_matrix,
)


def frame(t, **poses):
    return Frame(timestamp=t, poses=poses, received=t)


# ---- libmotioncapture mock ---------------------------------------------------------------


def test_that_the_motioncapture_mock_streams_poses_in_our_quaternion_order():
    pytest.importorskip("motioncapture")
    spec = "mock:cf1(1,2,0.5,1,0,0,0);cf2(0,0,1,0.7071068,0,0,0.7071068)"
    with open_mocap(spec) as mocap:
        first = mocap.next_frame(timeout=2.0)
        mocap.preflight(["cf1", "cf2"], timeout=1.0)
    assert first.poses["cf1"] == BodyPose(1.0, 2.0, 0.5, 0.0, 0.0, 0.0, 1.0)
    cf2 = first.poses["cf2"]
    assert cf2.position == pytest.approx((0.0, 0.0, 1.0))
    assert cf2.orientation == pytest.approx((0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)),
                                            abs=1e-6)
    assert mocap.stats.body("cf1").frames_seen >= 2
    assert mocap.stats.body("cf1").latency_max_s is None  # the binding has no timestamps


def test_that_a_refused_motioncapture_host_is_a_clear_error():
    pytest.importorskip("motioncapture")
    with pytest.raises(MocapConnectError) as err:
        open_mocap("motioncapture-qualisys:127.0.0.1", connect_timeout=2.0)
    assert "qualisys at 127.0.0.1" in str(err.value)


# ---- MoCap strings -----------------------------------------------------------------------


@pytest.mark.parametrize("spec, kind, address, backend, port", [
    ("qtm:192.168.1.10", "qtm", "192.168.1.10", None, 22223),
    ("qtm:localhost:4000", "qtm", "localhost", None, 4000),
    ("vicon:10.0.0.2", "vicon", "10.0.0.2", "vicon", None),
    ("optitrack:mocap-pc", "optitrack", "mocap-pc", "optitrack", None),
    ("vrpn:host", "vrpn", "host", "vrpn", None),
    ("motioncapture-qualisys:host", "motioncapture-qualisys", "host", "qualisys", None),
    ("mock:cf1(1,2,0.5,1,0,0,0);cf2(0,0,0,1,0,0,0)", "mock",
     "cf1(1,2,0.5,1,0,0,0);cf2(0,0,0,1,0,0,0)", "mock", None),
    ("replay:runs/one", "replay", "runs/one", None, None),
])
def test_that_mocap_strings_parse(spec, kind, address, backend, port):
    parsed = parse_mocap_spec(spec)
    assert (parsed.kind, parsed.address, parsed.backend, parsed.port) == \
        (kind, address, backend, port)


@pytest.mark.parametrize("spec, words", [
    ("qualisys", "unknown kind"),
    ("optitrak:host", "unknown kind"),
    ("qtm:", "empty"),
    ("mock:cf1(1,2,3)", "7 numbers"),
])
def test_that_bad_mocap_strings_say_what_is_accepted(spec, words):
    with pytest.raises(MocapSpecError, match=words):
        parse_mocap_spec(spec)


# ---- rotation ----------------------------------------------------------------------------


@pytest.mark.parametrize("q", [
    (0.0, 0.0, 0.0, 1.0), (1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0),
    (0.5, 0.5, 0.5, 0.5), (0.1, -0.7, 0.2, 0.05), (-0.3, 0.1, 0.9, -0.2),
])
def test_that_shepperd_recovers_the_quaternion_of_any_rotation(q):
    n = math.sqrt(sum(v * v for v in q))
    q = tuple(v / n for v in q)
    expected = q if q[3] >= 0 else tuple(-v for v in q)
    assert quaternion_from_matrix(matrix_from_quaternion(*q)) == pytest.approx(expected,
                                                                                abs=1e-12)


# ---- simulated source --------------------------------------------------------------------


def test_that_the_simulated_source_passes_on_what_the_simulation_polls():
    t = [0.0]

    def poll():
        t[0] += 0.01
        return frame(t[0], cf1=BodyPose(t[0], 0.0, 0.5))

    with SimulatedMocap(poll) as mocap:
        frames = [mocap.next_frame() for _ in range(3)]
    assert [f.poses["cf1"].x for f in frames] == pytest.approx([0.01, 0.02, 0.03])
    assert frames[0].source == "sim"


def test_that_the_simulated_source_paces_itself_and_times_out():
    with SimulatedMocap(lambda: frame(0.0, cf1=BodyPose(0, 0, 0)), rate_hz=100) as mocap:
        start = time.monotonic()
        for _ in range(6):
            mocap.next_frame()
        assert time.monotonic() - start >= 0.045
    with SimulatedMocap(lambda: None) as silent, pytest.raises(MocapTimeoutError):
        silent.next_frame(timeout=0.05)


# ---- record and replay -------------------------------------------------------------------


def test_that_a_replay_round_trips_a_recording_exactly(tmp_path):
    frames = [
        frame(0.1, cf1=BodyPose(0.1, 0.2, 0.3, 0.0, 0.0, 0.1, 0.99498743710662),
              cf2=None),
        frame(0.11, cf1=BodyPose(1 / 3, -2 / 7, 0.5), cf2=BodyPose(1e-9, 2.0, 3.0)),
        frame(0.12, cf1=None, cf2=BodyPose(1.0, 2.0, 3.0, 0.5, 0.5, 0.5, 0.5)),
    ]
    with MocapRecorder(tmp_path / "run1") as recorder:
        for f in frames:
            recorder.record(f)
    assert (tmp_path / "run1" / "mocap.csv").read_text().splitlines()[0] == \
        "t,body,x,y,z,qx,qy,qz,qw"
    with open_mocap(f"replay:{tmp_path / 'run1'}", realtime=False) as replay:
        replayed = list(replay)
    assert [f.timestamp for f in replayed] == [0.1, 0.11, 0.12]
    assert [dict(f.poses) for f in replayed] == [dict(f.poses) for f in frames]
    assert replay.stats.body("cf1").frames_missing == 1


def test_that_a_realtime_replay_keeps_the_recorded_pace(tmp_path):
    path = tmp_path / "pace.csv"
    with MocapRecorder(path) as recorder:
        for i in range(5):
            recorder.record(frame(10.0 + 0.02 * i, cf1=BodyPose(0, 0, 0)))
    start = time.monotonic()
    with ReplayMocap(path, realtime=True) as replay:
        assert len(list(replay)) == 5
    assert time.monotonic() - start >= 0.075


def test_that_replaying_a_missing_file_is_a_clear_error(tmp_path):
    with pytest.raises(MocapConnectError, match="mocap.csv"):
        open_mocap(f"replay:{tmp_path / 'nothing'}")


# ---- statistics --------------------------------------------------------------------------


def test_that_stats_count_dropouts_and_the_longest_gap():
    stats = MocapStats(expected=["cf1", "cf2", "cf3"])
    pose = BodyPose(0, 0, 0)
    # cf1 tracked every 10 ms except 30-60 ms; cf2 always; cf3 never
    for i in range(11):
        t = 0.01 * i
        stats.update(Frame(timestamp=t, poses={"cf1": None if 3 <= i <= 5 else pose,
                                               "cf2": pose},
                           received=100.0 + t + (0.004 if i == 7 else 0.0)))
    cf1, cf2, cf3 = stats.body("cf1"), stats.body("cf2"), stats.body("cf3")
    assert (cf1.frames_seen, cf1.frames_missing) == (8, 3)
    assert cf1.longest_gap_s == pytest.approx(0.04)  # from 20 ms to 60 ms
    assert cf1.rate_hz == pytest.approx(7 / 0.1)
    assert (cf2.frames_seen, cf2.frames_missing) == (11, 0)
    assert cf2.rate_hz == pytest.approx(100.0)
    assert cf2.longest_gap_s == pytest.approx(0.01)
    assert cf2.latency_max_s == pytest.approx(0.004)
    assert cf2.latency_mean_s == pytest.approx(0.004 / 11)
    assert (cf3.frames_seen, cf3.frames_missing) == (0, 11)
    assert cf3.longest_gap_s == pytest.approx(0.1)
    assert cf3.dropout_fraction == 1.0
    assert stats.frame_rate_hz() == pytest.approx(100.0)
    assert "cf3: 0 tracked, 11 missing" in stats.summary()


def test_that_a_gap_still_running_counts_as_the_longest():
    stats = MocapStats()
    stats.update(frame(0.0, cf1=BodyPose(0, 0, 0)))
    for t in (0.1, 0.2, 0.5):
        stats.update(frame(t, cf1=None))
    assert stats.body("cf1").longest_gap_s == pytest.approx(0.5)


@pytest.mark.parametrize("module, spec", [("motioncapture", "vicon:10.0.0.2"),
                                          ("qtm_rt", "qtm:10.0.0.2")])
def test_that_a_missing_package_is_a_clear_error(monkeypatch, module, spec):
    monkeypatch.setitem(sys.modules, module, None)  # makes `import module` fail
    with pytest.raises(MocapUnavailableError, match="pip install"):
        open_mocap(spec)
