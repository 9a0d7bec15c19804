"""One drone over cflib: connect, version check, params, configuration upload, commands.

A :class:`DroneLink` wraps an open cflib ``SyncCrazyflie``. Everything the
app says on the app channel (CRTP port 13, channel 2) arrives on cflib's
incoming thread; the callback only decodes the frame and files it (latest
PB_STATUS, acks by command sequence number, hello and config replies) under
one lock, and the flight thread waits on a condition. The link's sender
(sequence numbers) is shared by the flight thread and the heartbeat thread,
so frames are encoded and sent under a lock too.

:func:`connect_swarm` opens every link in parallel through cflib's
``Swarm`` (its factory is the injected hardware boundary: tests pass the
real cflib pointed at virtual Crazyflies, or a wrapper that breaks a link).
"""

from __future__ import annotations

import functools
import math
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from ..protocol import (
    PROTOCOL_VERSION,
    Command,
    MissionConfig,
    Result,
    Role,
    Sender,
    State,
    VersionMismatchError,
    WireError,
    check_hello_reply,
    config_crc,
    config_packets,
    config_parts,
    decode,
)
from ..protocol.codes import FAILSAFE_CODES, error_text
from ..protocol.wire import Packet

#: stabilizer.estimator value of the Kalman filter, stabilizer.controller value of PID.
ESTIMATOR_KALMAN = 2
CONTROLLER_PID = 1
#: The app's error codes come from protocol/phasebal.xml (phasebal.protocol.codes):
#: FAILSAFE_ERRORS are the failsafes (the drone landed by itself).
FAILSAFE_ERRORS = FAILSAFE_CODES


class LinkError(RuntimeError):
    """A drone cannot be reached or does not behave as app_phasebal; the message says why."""

    def __init__(self, name: str, message: str):
        self.drone = name
        super().__init__(f"{name}: {message}")


@dataclass
class LinkCounters:
    """What came over one link: frames by kind, bad frames, log packets (for link quality)."""

    status: int = 0
    acks: int = 0
    bad_frames: int = 0
    log_packets: int = 0
    last_rx: float = field(default_factory=time.monotonic)
    last_log: float = math.nan
    longest_log_gap_s: float = 0.0
    extposes: int = 0


class DroneLink:
    """The ground's side of one drone running app_phasebal (see the module docstring).

    ``scf`` is an open cflib ``SyncCrazyflie``; ``name`` is the agent name.
    All timeouts are in s.
    """

    def __init__(self, name: str, uri: str, scf: Any, body: str | None = None):
        self.name = name
        self.uri = uri
        self.body = body or name
        self.scf = scf
        self.cf = scf.cf
        self.sender = Sender()
        self.counters = LinkCounters()
        self.status: Packet | None = None
        self.status_time = 0.0
        self.history: list[tuple[float, Packet]] = []
        self._acks: dict[int, Packet] = {}
        self._hello: Packet | None = None
        self._config_ack: Packet | None = None
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        self._tx_lock = threading.Lock()
        self.cf.appchannel.packet_received.add_callback(self._on_app_packet)

    # ---- incoming (cflib's thread) -----------------------------------------------------
    def _on_app_packet(self, data: bytes) -> None:
        now = time.monotonic()
        try:
            pkt = decode(bytes(data))
        except VersionMismatchError as err:
            # A drone of another protocol version answers PB_HELLO (frozen, so it
            # parses) with its own version: file it, hello() names both versions.
            if err.packet is None or err.packet.name != "PB_HELLO":
                with self._lock:
                    self.counters.bad_frames += 1
                return
            pkt = err.packet
        except WireError:
            with self._lock:
                self.counters.bad_frames += 1
            return
        with self._changed:
            self.counters.last_rx = now
            if pkt.name == "PB_STATUS":
                self.status = pkt
                self.status_time = now
                self.counters.status += 1
                self.history.append((now, pkt))
            elif pkt.name == "PB_COMMAND_ACK":
                self._acks[pkt["command_seq"]] = pkt
                self.counters.acks += 1
            elif pkt.name == "PB_HELLO" and pkt["role"] == Role.DRONE:
                # A hello with role GROUND is our own echoed back (firmware without
                # the app): it is no answer.
                self._hello = pkt
            elif pkt.name == "PB_CONFIG_ACK":
                self._config_ack = pkt
            self._changed.notify_all()

    def note_rx(self) -> None:
        """Count one log packet (called from the telemetry callbacks)."""
        now = time.monotonic()
        with self._lock:
            c = self.counters
            c.log_packets += 1
            c.last_rx = now
            if math.isfinite(c.last_log):
                c.longest_log_gap_s = max(c.longest_log_gap_s, now - c.last_log)
            c.last_log = now

    def silent_for(self) -> float:
        """Seconds since anything arrived from this drone."""
        with self._lock:
            return time.monotonic() - self.counters.last_rx

    def _wait(self, get: Callable[[], Any], timeout: float) -> Any:
        deadline = time.monotonic() + timeout
        with self._changed:
            while True:
                value = get()
                remaining = deadline - time.monotonic()
                if value is not None or remaining <= 0:
                    return value
                self._changed.wait(min(remaining, 0.05))

    # ---- outgoing ---------------------------------------------------------------------------
    def _send(self, build: Callable[[], bytes | list[bytes]]) -> int:
        """Encode and send under the tx lock; returns the sequence number of the first frame."""
        with self._tx_lock:
            seq = self.sender.seq
            frames = build()
            for frame in frames if isinstance(frames, list) else [frames]:
                self.cf.appchannel.send_packet(frame)
            return seq

    def hello(self, timeout: float = 2.0, tries: int = 3) -> None:
        """Check the protocol version with PB_HELLO; raises :class:`LinkError` naming both."""
        for _ in range(tries):
            with self._lock:
                self._hello = None
            self._send(self.sender.hello)
            reply = self._wait(lambda: self._hello, timeout)
            if reply is not None:
                try:
                    check_hello_reply(reply)
                except VersionMismatchError as err:
                    raise LinkError(
                        self.name,
                        f"the app at {self.uri} speaks protocol version {err.theirs}, this ground "
                        f"station speaks protocol version {err.ours}: flash the firmware and "
                        "install the ground station from the same release (phasebal flash "
                        f"cf2.bin --uri {self.uri})",
                    ) from None
                return
        raise LinkError(
            self.name,
            f"no answer to PB_HELLO on the app channel within {tries} x {timeout:g} s: the drone "
            f"at {self.uri} does not run app_phasebal (flash it: phasebal flash cf2.bin --uri "
            f"{self.uri})",
        )

    def upload(self, cfg: MissionConfig, timeout: float = 2.0, tries: int = 3) -> int:
        """Upload ``cfg`` and check the drone's ack and CRC-32; returns the CRC."""
        crc = config_crc(config_parts(cfg))
        last: Packet | None = None
        for _ in range(tries):
            with self._lock:
                self._config_ack = None
            self._send(lambda: config_packets(cfg, self.sender))
            ack = self._wait(
                lambda: self._config_ack
                if self._config_ack is not None and self._config_ack["mission_id"] == cfg.mission_id
                else None,
                timeout,
            )
            if ack is None:
                continue
            last = ack
            if ack["result"] == Result.OK and ack["config_crc"] == crc:
                return crc
            if ack["result"] == Result.CONFIG_INVALID:
                raise LinkError(
                    self.name,
                    f"the app refused the configuration: {error_text(ack['detail'])} "
                    f"(detail {ack['detail']}); check the mission's [flight]/[safety] keys",
                )
        if last is None:
            raise LinkError(self.name, f"no PB_CONFIG_ACK within {tries} x {timeout:g} s")
        raise LinkError(
            self.name,
            f"configuration not accepted: {Result(last['result']).name}, drone CRC "
            f"{last['config_crc']:#010x}, ours {crc:#010x}",
        )

    def command(self, mission_id: int, command: Command, timeout: float = 1.0,
                tries: int = 3) -> Packet:
        """Send ``command`` and wait for its ack (resent on silence); returns the ack."""
        for _ in range(tries):
            seq = self._send(lambda: self.sender.command(mission_id, command))
            ack = self._wait(functools.partial(self._acks.pop, seq, None), timeout)
            if ack is not None:
                return ack
        raise LinkError(self.name, f"no ack to {command.name} within {tries} x {timeout:g} s")

    def send_command(self, mission_id: int, command: Command) -> int:
        """Send ``command`` without waiting for its ack (to a drone we cannot hear); its seq."""
        return self._send(lambda: self.sender.command(mission_id, command))

    def emergency_stop(self) -> None:
        """The supervisor's emergency stop (motors off, locked until reboot), fire-and-forget."""
        self.cf.supervisor.send_emergency_stop()

    def heartbeat(self, mission_id: int) -> None:
        """Fire-and-forget PB_CMD_HEARTBEAT (its ack is ignored)."""
        self._send(lambda: self.sender.command(mission_id, Command.HEARTBEAT))
        with self._lock:
            if len(self._acks) > 64:  # heartbeat acks nobody waits for
                self._acks.clear()

    def send_pose(self, x: float, y: float, z: float, qx: float, qy: float, qz: float,
                  qw: float) -> None:
        """One external pose (m, quaternion body to world) through cflib's extpos."""
        self.cf.extpos.send_extpose(x, y, z, qx, qy, qz, qw)
        self.counters.extposes += 1

    # ---- params -------------------------------------------------------------------------------
    def has_param(self, name: str) -> bool:
        """True if the drone's param TOC holds ``group.name``."""
        group, _, short = name.partition(".")
        return short in self.cf.param.toc.toc.get(group, {})

    def has_log(self, name: str) -> bool:
        """True if the drone's log TOC holds ``group.name``."""
        group, _, short = name.partition(".")
        return short in self.cf.log.toc.toc.get(group, {})

    def set_param(self, name: str, value: float, timeout: float = 2.0) -> None:
        """Set a param and wait until the drone confirms the value (raises LinkError)."""
        group, short = name.split(".")
        done = threading.Event()
        seen: list[str] = []

        def updated(_name: str, text: str) -> None:
            seen.append(text)
            done.set()

        self.cf.param.add_update_callback(group=group, name=short, cb=updated)
        try:
            self.cf.param.set_value(name, value)
            if not done.wait(timeout):
                raise LinkError(self.name, f"the drone did not confirm {name} = {value}")
        except KeyError:
            raise LinkError(self.name, f"the drone has no parameter {name}") from None
        finally:
            self.cf.param.remove_update_callback(group=group, name=short, cb=updated)
        if float(seen[-1]) != float(value):
            raise LinkError(self.name, f"{name} reads {seen[-1]} after writing {value}")

    def get_param(self, name: str) -> str:
        """The param value cflib holds (a string)."""
        return self.cf.param.get_value(name)

    def state(self) -> State | None:
        """The state in the latest PB_STATUS, if any."""
        with self._lock:
            return None if self.status is None else State(self.status["state"])


@dataclass
class SwarmLinks:
    """Open links of the whole swarm, in swarm order, and the cflib ``Swarm`` holding them."""

    links: list[DroneLink]
    swarm: Any

    def by_name(self) -> dict[str, DroneLink]:
        """Links by agent name."""
        return {link.name: link for link in self.links}

    def close(self) -> None:
        """Close every link (safe to call twice)."""
        for link in self.links:
            close_link(link.scf)


def close_link(scf: Any) -> None:
    """Close one cflib link, stopping its latency pings first.

    cflib 0.1.34's ping thread (link statistics) races a closing socket: its
    send fails, the link-error callback then joins the ping thread from
    itself, and the resulting traceback lands on the user's terminal.
    Stopping the statistics first, from this thread, ends the pings cleanly.
    """
    try:
        scf.cf.link_statistics.stop()
    except Exception:  # noqa: BLE001 - a link that never opened has nothing to stop
        pass
    try:
        scf.close_link()
    except Exception:  # noqa: BLE001 - closing a dead link is not an error worth raising
        pass


def default_cache_dir() -> str:
    """Where cflib's TOC cache lives (``~/.cache/phasebal/cflib-toc``), created if missing."""
    import os
    from pathlib import Path

    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    path = base / "phasebal" / "cflib-toc"
    path.mkdir(parents=True, exist_ok=True)
    return str(path)


def default_factory(cache_dir: str | None = None) -> Any:
    """cflib's ``CachedCfFactory`` (TOC cache in ``cache_dir``), after ``init_drivers``."""
    import cflib.crtp
    from cflib.crazyflie.swarm import CachedCfFactory

    cflib.crtp.init_drivers()
    return CachedCfFactory(rw_cache=cache_dir or default_cache_dir())


def connect_swarm(drones: Sequence[tuple[str, str, str]], factory: Any,
                  timeout_s: float = 20.0) -> SwarmLinks:
    """Open ``(name, uri, body)`` links in parallel; raises :class:`LinkError` naming each failure.

    A link that does not finish connecting (TOC download) within ``timeout_s``
    counts as unreachable.
    """
    from cflib.crazyflie.swarm import Swarm

    uris = [uri for _, uri, _ in drones]
    swarm = Swarm(uris, factory=factory)
    scfs = swarm._cfs  # uri -> SyncCrazyflie; cflib's Swarm exposes no accessor
    errors: dict[str, str] = {}

    def open_one(scf: Any) -> None:
        try:
            scf.open_link()
        except Exception as err:  # noqa: BLE001 - cflib raises bare Exception
            errors[scf._link_uri] = _first_lines(str(err)) or type(err).__name__

    threads = [threading.Thread(target=open_one, args=(scfs[u],), daemon=True) for u in uris]
    for t in threads:
        t.start()
    deadline = time.monotonic() + timeout_s
    for uri, t in zip(uris, threads, strict=True):
        t.join(max(0.0, deadline - time.monotonic()))
        if t.is_alive():
            errors.setdefault(uri, f"no connection within {timeout_s:g} s")
    if errors:
        for uri in uris:
            close_link(scfs[uri])
        names = {uri: name for name, uri, _ in drones}
        detail = "; ".join(f"{names[u]} at {u}: {e}" for u, e in errors.items())
        raise LinkError(
            ", ".join(names[u] for u in errors),
            f"cannot connect ({detail}). Check that the drone is on, the radio (or the "
            "virtual Crazyflies) is there and the URI is right",
        )
    links = [DroneLink(name, uri, scfs[uri], body) for name, uri, body in drones]
    return SwarmLinks(links, swarm)


def _first_lines(text: str) -> str:
    """cflib's error text up to the traceback it embeds, on one line."""
    kept = []
    for line in text.splitlines():
        if line.startswith("Traceback"):
            break
        if line.strip():
            kept.append(line.strip())
    return " ".join(kept)


def check_app(link: DroneLink) -> None:
    """Refuse a drone whose firmware has no app_phasebal (its params/logs are missing)."""
    needed = ("phasebal.status", "phasebal.abort", "stabilizer.estimator",
              "stabilizer.controller", "kalman.resetEstimation")
    missing = [n for n in needed if not link.has_param(n)]
    logs = ("phasebal.psi", "phasebal.state", "stateEstimate.x", "pm.vbat")
    missing += [n for n in logs if not link.has_log(n)]
    if missing:
        raise LinkError(
            link.name,
            f"the firmware at {link.uri} lacks {', '.join(missing)}: it does not run "
            f"app_phasebal (protocol version {PROTOCOL_VERSION}). Flash the app: phasebal flash "
            f"cf2.bin --uri {link.uri}",
        )
