"""The qtm-rt backend against a loopback QTM RT server speaking the real protocol."""

import math
import socket
import time

import pytest

pytest.importorskip("qtm_rt")

from phasebal.mocap import (
    MissingBodyError,
    MocapConnectError,
    QtmMocap,
    matrix_from_quaternion,
    open_mocap,
    parse_6d_body_names,
)
from phasebal.sitl.qtm_rt_server import IDENTITY, QtmRtServer, ServedBody

RZ90 = ((0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0))  # +90 deg about z
RX180 = ((1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0))
S = math.sqrt(0.5)


def closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def assert_quat(actual, expected, tol=1e-6):
    # q and -q are the same rotation; the source returns qw >= 0
    sign = 1.0 if sum(a * e for a, e in zip(actual, expected, strict=True)) >= 0 else -1.0
    for a, e in zip(actual, expected, strict=True):
        assert a == pytest.approx(sign * e, abs=tol)


def test_that_qtm_poses_arrive_in_metres_with_the_right_quaternions():
    # fixture: three bodies, known rotations, one general
    general_q = (0.1, -0.3, 0.5, 0.8)
    n = math.sqrt(sum(v * v for v in general_q))
    general_q = tuple(v / n for v in general_q)
    bodies = [ServedBody("cf1", (1000.0, 2000.0, 500.0), RZ90),
              ServedBody("cf2", (-250.0, 0.0, 1250.0), RX180),
              ServedBody("cf3", (1.5, -2.5, 3.5), matrix_from_quaternion(*general_q))]
    with QtmRtServer(bodies) as server:
        # act
        with open_mocap(f"qtm:127.0.0.1:{server.port}") as mocap:
            frame = mocap.next_frame(timeout=2.0)
            second = mocap.next_frame(timeout=2.0)
        # assert
        assert mocap.body_names == ("cf1", "cf2", "cf3")
        cf1, cf2, cf3 = (frame.poses[n] for n in ("cf1", "cf2", "cf3"))
        assert cf1.position == pytest.approx((1.0, 2.0, 0.5))
        assert_quat(cf1.orientation, (0.0, 0.0, S, S))
        assert cf2.position == pytest.approx((-0.25, 0.0, 1.25))
        assert_quat(cf2.orientation, (1.0, 0.0, 0.0, 0.0))
        assert cf3.position == pytest.approx((0.0015, -0.0025, 0.0035))
        assert_quat(cf3.orientation, general_q, tol=1e-6)
        assert second.timestamp > frame.timestamp >= 0.0
        assert second.frame_number == frame.frame_number + 1
        # The client's stop reaches the server asynchronously after close().
        deadline = time.monotonic() + 2.0
        while "streamframes stop" not in server.commands and time.monotonic() < deadline:
            time.sleep(0.01)
        assert "streamframes stop" in server.commands


def test_that_a_body_qtm_does_not_track_is_reported_missing():
    bodies = [ServedBody("cf1", (0.0, 0.0, 0.0)), ServedBody("cf2", None)]
    with QtmRtServer(bodies) as server, QtmMocap("127.0.0.1", server.port) as mocap:
        frame = mocap.next_frame(timeout=2.0)
        assert frame.poses["cf2"] is None
        assert frame.missing() == ["cf2"]
        with pytest.raises(MissingBodyError) as err:
            mocap.preflight(["cf1", "cf2", "cf7"], timeout=0.2)
        assert err.value.missing == ("cf2", "cf7")
        assert err.value.seen == ("cf1",)
        assert err.value.unknown == ("cf7",)
        assert "cf2" in str(err.value) and "cf7" in str(err.value)
        # the body comes back: preflight passes
        server.set_body("cf2", (10.0, 20.0, 30.0), IDENTITY)
        ok = mocap.preflight(["cf1", "cf2"], timeout=2.0)
        assert ok.poses["cf2"].position == pytest.approx((0.01, 0.02, 0.03))
        stats = mocap.stats.body("cf2")
        assert stats.frames_missing >= 1 and stats.frames_seen >= 1


def test_that_disabled_qtm_bodies_are_not_streamed_and_names_stay_aligned():
    bodies = [ServedBody("cf1", (1000.0, 0.0, 0.0)), ServedBody("spare", (0.0, 0.0, 0.0),
                                                                 enabled=False),
              ServedBody("cf2", (2000.0, 0.0, 0.0))]
    with QtmRtServer(bodies) as server, QtmMocap("127.0.0.1", server.port) as mocap:
        frame = mocap.next_frame(timeout=2.0)
    assert set(frame.poses) == {"cf1", "cf2"}
    assert frame.poses["cf2"].x == pytest.approx(2.0)


def test_that_an_unreachable_qtm_host_is_a_clear_error_within_seconds():
    port = closed_port()
    start = time.monotonic()
    with pytest.raises(MocapConnectError) as err:
        open_mocap(f"qtm:127.0.0.1:{port}")
    assert time.monotonic() - start < 3.0
    assert f"127.0.0.1:{port}" in str(err.value)
    assert "real-time server" in str(err.value)


def test_that_a_silent_qtm_host_times_out_with_a_clear_error():
    with QtmRtServer([ServedBody("cf1", (0, 0, 0))], silent=True) as server:
        start = time.monotonic()
        with pytest.raises(MocapConnectError) as err:
            QtmMocap("127.0.0.1", server.port, connect_timeout=0.5).open()
        assert time.monotonic() - start < 3.0
    assert "no answer" in str(err.value)


def test_that_qtm_stream_statistics_see_the_rate():
    with QtmRtServer([ServedBody("cf1", (0, 0, 0))], rate_hz=200) as server, \
            QtmMocap("127.0.0.1", server.port) as mocap:
        for _ in range(10):
            mocap.next_frame(timeout=2.0)
        stats = mocap.stats.body("cf1")
    assert stats.frames_seen >= 10
    assert stats.rate_hz == pytest.approx(200.0, rel=1e-3)  # from QTM's own timestamps
    assert stats.latency_max_s is not None and stats.latency_max_s >= 0.0


def test_that_6d_settings_xml_gives_names_in_order():
    xml = ("<QTM_Parameters_Ver_1.25><The_6D><Bodies>2</Bodies>"
           "<Body><Name> cf1 </Name><Enabled>true</Enabled></Body>"
           "<Body><Name>cf2</Name><Enabled>false</Enabled></Body>"
           "<Body><Name>old</Name></Body></The_6D></QTM_Parameters_Ver_1.25>")
    assert parse_6d_body_names(xml) == (["cf1", "cf2", "old"], ["cf1", "old"])
