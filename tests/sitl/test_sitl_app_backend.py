"""The app backend behind the CRTP services, packet by packet, without sockets."""

from __future__ import annotations

import struct

import pytest
from phasebal.sitl import DroneBackend
from phasebal.sitl.app_backend import AppBackend
from phasebal.sitl.crtp import CrtpPacket, Port
from phasebal.sitl.crtp_services import CrtpServices
from phasebal.swarm import AppInstance

CLIENT = ("127.0.0.1", 40000)


@pytest.fixture
def app():
    drone = AppInstance(radio_id=4, boot_tick=7000)
    drone.place(1.0, -2.0, 0.0, 0.0)
    drone.start()
    backend = AppBackend(drone, "cf4")
    yield backend, CrtpServices(backend, "cf4")
    drone.close()


def send(services: CrtpServices, port: int, channel: int, data: bytes) -> list[bytes]:
    return [d for d, _ in services.handle_datagram(CrtpPacket(port, channel, data).to_datagram(),
                                                   CLIENT, 0.0)]


def index_of(backend: AppBackend, name: str) -> int:
    return [f"{p.group}.{p.name}" for p in backend.param_toc()].index(name)


def test_that_the_tocs_are_the_firmwares_and_hold_every_host_entry(app):
    from phasebal.sitl import firmware_toc

    backend, services = app
    assert isinstance(backend, DroneBackend)
    toc = firmware_toc.load()
    assert backend.param_toc() == list(toc.params) and backend.log_toc() == list(toc.logs)
    assert (services.param_crc, services.log_crc) == (toc.param_crc, toc.log_crc)
    names = {f"{p.group}.{p.name}": p for p in backend.param_toc()}
    for entry in backend.drone.params:  # the app's and the host platform's, same types
        assert names[entry.full_name].type.value[0] == entry.fmt, entry.full_name
    logs = {f"{s.group}.{s.name}": s for s in backend.log_toc()}
    for entry in backend.drone.logs:
        assert logs[entry.full_name].type.value[0] == entry.fmt, entry.full_name
    status = backend.param_toc()[index_of(backend, "phasebal.status")]
    assert status.readonly and status.type.size == 4
    assert backend.time_ms() == 7000


def test_that_param_writes_reach_the_app_and_read_only_ones_are_refused(app):
    backend, services = app
    index = index_of(backend, "locSrv.extQuatStdDev")
    reply = send(services, Port.PARAM, 2, struct.pack("<Hf", index, 8e-3))
    assert reply and backend.drone.param_get("locSrv.extQuatStdDev") == pytest.approx(8e-3)
    assert send(services, Port.PARAM, 2, struct.pack("<HI", index_of(backend, "phasebal.status"),
                                                     5)) == []
    assert services.bad_packets["param: write to a read-only param"] == 1


def test_that_streamed_setpoints_take_crtp_priority_and_notify_stop_relaxes_it(app):
    backend, services = app
    backend.advance(0.05)
    send(services, Port.COMMANDER_GENERIC, 0, struct.pack("<Bffff", 10, 0.2, 0.0, 0.0, 0.4))
    backend.advance(0.5)
    truth = backend.drone.truth()
    assert truth["priority"] == 2 and truth["motors_on"] and truth["vx"] > 0.1
    send(services, Port.COMMANDER_GENERIC, 1, struct.pack("<BI", 0, 0))
    assert backend.drone.truth()["priority"] == 1  # COMMANDER_PRIORITY_LOWEST


def test_that_a_stale_crtp_stream_keeps_the_commander_until_notify_setpoint_stop(app):
    backend, services = app
    # cflib's close_link: a thrust-0 RPYT setpoint, then silence. The 2026.08
    # commander keeps CRTP priority until notify-setpoint-stop; on the ground the
    # supervisor does not lock (only a flying drone's watchdog does).
    send(services, Port.COMMANDER, 0, struct.pack("<fffH", 0.0, 0.0, 0.0, 0))
    for _ in range(300):
        backend.advance(0.01)
    truth = backend.drone.truth()
    assert truth["priority"] == 2 and not truth["locked"]
    assert backend.hl_takeoff(0.4, 1.0, None, 0) == 0  # planned, but the commander is CRTP's
    for _ in range(100):
        backend.advance(0.01)
    assert backend.drone.truth()["z"] == 0.0
    send(services, Port.COMMANDER_GENERIC, 1, struct.pack("<BI", 0, 0))
    # The first take-off's plan now drives; a second is refused while the planner flies
    # (plan_takeoff returns 1 unless it is idle, as in the firmware).
    assert backend.hl_takeoff(0.4, 1.0, None, 0) == 1
    for _ in range(200):
        backend.advance(0.01)
    assert backend.drone.truth()["z"] == pytest.approx(0.4, abs=0.05)


def test_that_high_level_commands_respect_the_group_mask(app):
    backend, _ = app
    assert backend.hl_set_group_mask(0b10) == 0
    assert backend.hl_takeoff(0.5, 1.0, None, group_mask=0b01) == 0
    backend.advance(0.5)
    assert not backend.drone.truth()["motors_on"]
    assert backend.hl_takeoff(0.5, 1.0, 0.5, group_mask=0b10) == 0
    backend.advance(1.5)
    assert backend.drone.truth()["yaw"] == pytest.approx(0.5, abs=0.05)
    assert backend.hl_takeoff(0.5, 0.0, None, 0) != 0  # the planner refuses: errno byte


def test_that_app_channel_packets_reach_the_app_and_its_replies_come_back(app):
    from phasebal.protocol import Sender, decode

    backend, services = app
    send(services, Port.PLATFORM, 2, Sender().hello())
    backend.advance(0.1)
    replies = [decode(p) for p in backend.app_channel_take_outgoing()]
    assert [p.name for p in replies] == ["PB_HELLO"]
    assert "waiting for a mission" in backend.console_take_text()
    assert send(services, Port.PLATFORM, 2, b"") == []  # an empty packet is refused
