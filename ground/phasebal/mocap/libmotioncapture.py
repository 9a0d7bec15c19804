"""Vicon, OptiTrack, Qualisys, VRPN and a mock through libmotioncapture (``motioncapture``).

This is the library Crazyswarm2 uses. Its Python binding blocks in
``waitForNextFrame()`` and, for some backends, in ``connect()`` itself (an
unreachable OptiTrack host never returns), so both run on one reader thread
and the caller waits with a timeout. The binding exposes no frame timestamp:
frames are stamped with the ground station's monotonic clock on arrival, and
latency is not measured. Occluded bodies are simply absent from
``rigidBodies``; once a body has been seen, a frame without it reports it as
not tracked (None).
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Iterable

from .frame import BodyPose, Frame
from .source import MocapConnectError, MocapUnavailableError, ThreadedMocapSource

BACKENDS = ("vicon", "optitrack", "qualisys", "vrpn", "mock")

_HINTS = {
    "vicon": "Check that Vicon Tracker/Nexus runs there with the DataStream SDK server enabled",
    "optitrack": "Check that Motive runs there with NatNet streaming on (multicast or unicast"
                 " to this computer)",
    "qualisys": "Check that QTM runs there with its real-time server on",
    "vrpn": "Check that a VRPN server runs there (port 3883) and exports the trackers",
    "mock": "Mock bodies look like cf1(x,y,z,qw,qx,qy,qz);cf2(...)",
}


def _import_motioncapture():
    try:
        import motioncapture
    except ImportError as exc:
        raise MocapUnavailableError(
            "this MoCap kind needs libmotioncapture's Python package: pip install motioncapture"
            " (binary wheels exist for Linux x86-64 and Windows; elsewhere pip builds it from"
            " source, which needs a C++ toolchain and CMake; for Qualisys the qtm: kind needs"
            " no compiled package)") from exc
    return motioncapture


class LibMotionCaptureMocap(ThreadedMocapSource):
    """A libmotioncapture backend: ``backend`` in :data:`BACKENDS`.

    ``address`` is the MoCap host (for ``mock``: the rigid-body list
    ``name(x,y,z,qw,qx,qy,qz);...`` in m, scalar-first quaternion as the
    mock expects). ``options`` are passed to ``motioncapture.connect`` as
    strings (e.g. ``{"port": "801"}``).
    """

    kind = "motioncapture"

    def __init__(self, backend: str, address: str, *, connect_timeout: float = 5.0,
                 options: dict[str, str] | None = None, expected: Iterable[str] = (),
                 queue_size: int = 64) -> None:
        if backend not in BACKENDS:
            raise ValueError(f"unknown libmotioncapture backend {backend!r}; one of {BACKENDS}")
        label = "mock" if backend == "mock" else f"{backend}:{address}"
        super().__init__(label, source_clock=False, expected=expected, queue_size=queue_size)
        self.backend = backend
        self.address = address
        self.connect_timeout = connect_timeout
        self.options = dict(options or {})
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._known: dict[str, None] = {}  # insertion-ordered set of body names seen

    def _config(self) -> dict[str, str]:
        cfg = {"rigid_bodies": self.address} if self.backend == "mock" else \
            {"hostname": self.address}
        cfg.update({k: str(v) for k, v in self.options.items()})
        return cfg

    def _where(self) -> str:
        return f"{self.backend} at {self.address}" if self.backend != "mock" else "the mock"

    def _open(self) -> None:
        motioncapture = _import_motioncapture()
        connected = threading.Event()
        result: dict[str, object] = {}
        self._stop.clear()

        def reader() -> None:
            try:
                mc = motioncapture.connect(self.backend, self._config())
            except Exception as exc:  # noqa: BLE001 - the binding raises RuntimeError or worse
                result["error"] = exc
                connected.set()
                return
            result["mc"] = mc
            connected.set()
            self._read_loop(mc)

        self._thread = threading.Thread(target=reader, name=f"mocap-{self.name}", daemon=True)
        self._thread.start()
        if not connected.wait(self.connect_timeout):
            self._stop.set()  # the thread is stuck in connect(); it is a daemon and dies with us
            raise MocapConnectError(self._where(), f"no answer within {self.connect_timeout:.1f} s",
                                    _HINTS[self.backend])
        if "error" in result:
            raise MocapConnectError(self._where(), str(result["error"]), _HINTS[self.backend])

    def _read_loop(self, mc) -> None:
        while not self._stop.is_set():
            try:
                mc.waitForNextFrame()
                received = time.monotonic()
                bodies = mc.rigidBodies
            except Exception as exc:  # noqa: BLE001
                self._fail(MocapConnectError(self._where(), f"stream failed ({exc})",
                                             _HINTS[self.backend]))
                return
            poses: dict[str, BodyPose | None] = {name: None for name in self._known}
            for name, body in bodies.items():
                self._known.setdefault(name, None)
                p, q = body.position, body.rotation
                pose = BodyPose(float(p[0]), float(p[1]), float(p[2]),
                                float(q.x), float(q.y), float(q.z), float(q.w))
                poses[name] = pose if pose.is_finite() else None
            poses = _canonical(poses)
            self._publish(Frame(timestamp=received, poses=poses, received=received,
                                source=self.name))

    def _close(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=1.0)
            self._thread = None


def _canonical(poses: dict[str, BodyPose | None]) -> dict[str, BodyPose | None]:
    """Normalise quaternions to unit length with qw >= 0 (libraries differ on both)."""
    out: dict[str, BodyPose | None] = {}
    for name, pose in poses.items():
        if pose is None:
            out[name] = None
            continue
        n = math.sqrt(pose.qx ** 2 + pose.qy ** 2 + pose.qz ** 2 + pose.qw ** 2)
        if not n > 0:
            out[name] = None
            continue
        s = (1.0 if pose.qw >= 0 else -1.0) / n
        out[name] = BodyPose(pose.x, pose.y, pose.z,
                             pose.qx * s, pose.qy * s, pose.qz * s, pose.qw * s)
    return out
