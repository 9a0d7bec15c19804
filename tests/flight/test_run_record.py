"""The flight's record and its own threads: written as it goes, complete when the ground is
killed, and a failing ground thread lands everyone without ever stalling the pose stream."""

from __future__ import annotations

import csv
import json
import signal
import threading
import time
from pathlib import Path

import pytest
from conftest import fly_process, landed, mission_text, virtual_swarm, write_mission
from phasebal.cli import app
from phasebal.flight.link import default_factory
from phasebal.flight.preflight import DroneSpec
from phasebal.flight.sequencer import Flight
from phasebal.flight.streams import FLUSH_PERIOD_S, Heartbeat, MocapWriter, PoseStream
from phasebal.mission import parse_mission
from phasebal.mocap import MocapSource
from phasebal.mocap.frame import BodyPose, Frame
from typer.testing import CliRunner

QUICK = "takeoff_s = 1.0\ngoto_speed = 1.0\nland_s = 1.5\n"


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f))


def test_that_a_killed_ground_leaves_a_record_that_report_reads(tmp_path):
    with virtual_swarm(mission_text("circle_paper"), qtm=True) as (swarm, qtm):
        text = mission_text("circle_paper", maneuver_s=60, uris=swarm.uris, flight=QUICK,
                            safety="heartbeat_timeout_s = 1.0\n")
        mission = write_mission(tmp_path, text)
        out = tmp_path / "run"
        with fly_process(mission, qtm.address, out, tmp_path) as (proc, lines):
            time.sleep(3.0)
            proc.send_signal(signal.SIGKILL)  # no finally, no shutdown: what is on disk stays
            killed_at = time.monotonic()
            proc.wait(10)
        # Nobody lands them: each drone's heartbeat failsafe does (1 s, then 1.5 s down).
        deadline = killed_at + 7.0
        while not landed(swarm) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert landed(swarm), "".join(lines)

    meta = json.loads((out / "metadata.json").read_text())
    assert meta["outcome"] == "in_progress" and meta["phase"] == "run"
    run_at = meta["timings_s"]["run"]
    # Everything was flushed at most a second before the kill, 3 s into the run.
    assert meta["updated_s"] >= run_at + 2.0
    telemetry = _rows(out / "telemetry.csv")
    in_run = [float(r["t"]) for r in telemetry if r["state"] == "RUN"]
    assert in_run and max(in_run) >= run_at + 1.8, (run_at, max(in_run, default=None))
    assert {r["agent"] for r in telemetry} == {"cf1", "cf2", "cf3"}
    status = _rows(out / "status.csv")
    assert max(float(r["t"]) for r in status) >= run_at + 1.8
    mocap = _rows(out / "mocap.csv")
    assert len({r["t"] for r in mocap}) > 100 and {r["body"] for r in mocap} == {"cf1", "cf2",
                                                                                   "cf3"}
    for name in ("telemetry.csv", "status.csv", "mocap.csv"):
        assert (out / name).read_bytes().endswith(b"\n"), name  # whole lines only
    result = CliRunner().invoke(app, ["report", str(out)], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())
    assert "max_gap_error_final" in summary  # the analysis ran over the RUN rows
    assert "killed or crashed" in summary["flight"]["note"]


def test_that_a_failed_mocap_recording_lands_everyone_and_never_stalls_the_poses(tmp_path):
    text = mission_text("circle_paper", maneuver_s=30, flight=QUICK)
    mission = parse_mission(text, write_mission(tmp_path, text))
    with virtual_swarm(text) as (swarm, _):
        drones = [DroneSpec(n, u, n) for n, u in zip(swarm.names, swarm.uris, strict=True)]
        sent_at_failure: list[int] = []
        flight: Flight

        def disk_full() -> None:
            sent_at_failure.append(flight.poses.sent)

            def no_space() -> None:
                raise OSError(28, "No space left on device")
            flight.recorder._drain = no_space

        def on_phase(name: str) -> None:
            if name == "run":
                threading.Timer(1.5, disk_full).start()

        flight = Flight(mission, drones, swarm.mocap_source(), "sitl", default_factory(
            str(tmp_path / "cache")), tmp_path / "run", live=False, on_phase=on_phase)
        result = flight.run()
        assert landed(swarm)
    assert result.outcome == "aborted"
    assert "phasebal-mocap-recorder failed: OSError" in result.reason
    meta = json.loads((tmp_path / "run" / "metadata.json").read_text())
    assert meta["ground_failures"] and "No space left" in meta["ground_failures"][0]["problem"]
    assert meta["ground_threads"]["phasebal-mocap-recorder"] != "ok"
    # The poses went on to every drone through the failure and the landing.
    assert meta["pose_stream"]["sent"] > sent_at_failure[0] + 3 * 100


class _Source(MocapSource):
    """A MoCap source making frames at 200 Hz for three bodies (no hardware, no thread)."""

    kind = "test"

    def __init__(self) -> None:
        super().__init__("test", source_clock=False, expected=["a", "b", "c"])
        self._next = time.monotonic()

    def _open(self) -> None:
        pass

    def _close(self) -> None:
        pass

    def _read(self, timeout: float) -> Frame:
        self._next += 0.005
        time.sleep(max(0.0, self._next - time.monotonic()))
        t = time.monotonic()
        return Frame(t, {n: BodyPose(1.0, 2.0, 0.5) for n in ("a", "b", "c")}, received=t)


class _Link:
    def __init__(self, name: str):
        self.name = self.body = name
        self.poses = 0
        self.beats = 0

    def send_pose(self, *pose: float) -> None:
        self.poses += 1

    def heartbeat(self, mission_id: int) -> None:
        self.beats += 1


def test_that_a_stalled_recorder_never_blocks_the_pose_stream(tmp_path):
    links = [_Link(n) for n in ("a", "b", "c")]
    recorder = MocapWriter(tmp_path / "mocap.csv", capacity=50)
    stall = threading.Event()
    recorder._drain = lambda: stall.wait()  # a disk that hangs
    recorder.start()
    with _Source() as source:
        stream = PoseStream(source, links, rate_hz=100.0, recorder=recorder)
        stream.start()
        time.sleep(2.0)
        stream.stop()
    stall.set()
    recorder.stop()
    # 100 Hz to each drone for 2 s, whatever the recorder does; the overflow was counted.
    assert all(150 <= link.poses <= 210 for link in links), [link.poses for link in links]
    assert recorder.dropped > 200 and stream.problem() is None


def test_that_a_dropped_drone_gets_no_more_heartbeats_and_the_others_do():
    links = [_Link(n) for n in ("a", "b")]
    beat = Heartbeat(links, 7, period_s=0.02)
    beat.start()
    time.sleep(0.2)
    beat.drop("a")
    before = links[0].beats
    time.sleep(0.3)
    beat.stop()
    assert links[0].beats == before and links[1].beats > before + 10
    assert beat.problem() is None


def test_that_a_thread_that_dies_is_reported_not_lost():
    class Boom(Heartbeat):
        def work(self) -> None:
            raise RuntimeError("bug")

    beat = Boom([], 1, 0.1)
    beat.start()
    beat.join(1.0)
    assert beat.problem() == "phasebal-heartbeat failed: RuntimeError: bug"


def test_that_the_recorder_appends_whole_lines_at_least_once_a_second(tmp_path):
    recorder = MocapWriter(tmp_path / "mocap.csv")
    recorder.start()
    try:
        for k in range(50):
            recorder.put(Frame(float(k), {"a": BodyPose(0.1 * k, 0.0, 0.0), "b": None}))
        time.sleep(FLUSH_PERIOD_S + 0.3)
        rows = _rows(tmp_path / "mocap.csv")
        assert len(rows) == 100 and rows[-1]["t"] == "49.0" and rows[-1]["x"] == "nan"
    finally:
        recorder.stop()


def _law(psi: float, tick: int, state: int = 6) -> dict:
    return {"phasebal.psi": psi, "phasebal.u": 0.5, "phasebal.e": 0.1, "phasebal.theta": 1.0,
            "phasebal.lawTick": tick, "phasebal.state": state, "phasebal.npeers": 2,
            "phasebal.lastErr": 0, "phasebal.loss": 0}


def _pose(x: float) -> dict:
    return {"stateEstimate.x": x, "stateEstimate.y": 0.0, "stateEstimate.z": 0.5,
            "stateEstimate.yaw": 0.0, "pm.vbat": 4.0}


def test_that_rows_written_as_they_come_are_the_final_table_once_each():
    from phasebal.flight.telemetry_log import COLUMNS, TelemetryLog

    log = TelemetryLog(["cf1", "cf2"])
    written = []
    for k in range(200):
        ts = 1000 + 20 * k
        for name in ("cf1", "cf2"):
            log.add(name, "law", ts, _law(0.01 * k, ts), received=10.0 + ts / 1000.0)
            if k % 2 == 0:  # poses arrive at half the rate: rows wait for them
                log.add(name, "pose", ts, _pose(0.001 * k), received=10.0 + ts / 1000.0)
        if k % 37 == 0:
            written += log.new_rows(t0=10.0)
    written += log.new_rows(t0=10.0)
    table = log.table(t0=10.0)
    assert table is not None
    final = sorted(zip(*(table[c].tolist() for c in COLUMNS), strict=True))
    # every sample exactly once; the last odd one waits for a pose that never came
    assert len(written) == len(final) - 2
    expected = [row for row in final if row[0] <= max(r[0] for r in written)]
    for got, want in zip(sorted(written), expected, strict=True):
        assert got[1] == want[1] and got[11] == want[11]  # agent, state
        numbers = [i for i, v in enumerate(want) if isinstance(v, float)]
        assert [got[i] for i in numbers] == pytest.approx([want[i] for i in numbers], abs=1e-12,
                                                          nan_ok=True)


def test_that_a_telemetry_failure_is_a_reason_to_land(tmp_path):
    text = mission_text("circle_paper")
    mission = parse_mission(text, write_mission(tmp_path, text))
    drones = [DroneSpec(n, "udp://127.0.0.1:1", n) for n in mission.names]
    flight = Flight(mission, drones, _Source(), "test", None, tmp_path / "run", live=False)
    assert flight.check_failures() is None
    flight.telemetry.fail(KeyError("phasebal.psi"))
    reason = flight.check_failures()
    assert reason is not None and "telemetry failed: KeyError" in reason
    assert flight.ground_failures[0]["problem"].startswith("telemetry failed")
