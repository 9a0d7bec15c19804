"""Motion capture: every MoCap system behind one interface, :class:`MocapSource`.

A source yields :class:`Frame` s: a timestamp (s, source clock) and, per body
name, a :class:`BodyPose` (position in m, world frame; quaternion qx, qy, qz,
qw body to world) or None when the body is not tracked. Pick a source with a
``KIND:ADDRESS`` string::

    qtm:192.168.1.10            Qualisys QTM via qtm-rt (port 22223; qtm:host:port)
    vicon:host                  libmotioncapture backends (package motioncapture)
    optitrack:host
    vrpn:host
    motioncapture-qualisys:host QTM through libmotioncapture instead of qtm-rt
    mock:cf1(1,2,0.5,1,0,0,0);cf2(0,1,0.5,1,0,0,0)
                                libmotioncapture's mock: name(x,y,z,qw,qx,qy,qz)
    replay:runs/2026-05-01      a recorded run (its mocap.csv, or a CSV file)

The simulation's MoCap is :class:`SimulatedMocap` (built in code from a callable).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from .frame import BodyPose, Frame
from .libmotioncapture import BACKENDS as MOTIONCAPTURE_BACKENDS
from .libmotioncapture import LibMotionCaptureMocap
from .qtm import QTM_PORT, QtmMocap, parse_6d_body_names, pose_from_qtm
from .replay import MocapRecorder, ReplayMocap, mocap_file
from .rotation import matrix_from_column_major, matrix_from_quaternion, quaternion_from_matrix
from .simulated import SimulatedMocap
from .source import (
    MissingBodyError,
    MocapConnectError,
    MocapEndedError,
    MocapError,
    MocapSource,
    MocapSpecError,
    MocapTimeoutError,
    MocapUnavailableError,
    ThreadedMocapSource,
)
from .stats import BodyStats, MocapStats

__all__ = [
    "BodyPose", "BodyStats", "Frame", "LibMotionCaptureMocap", "MissingBodyError",
    "MocapConnectError", "MocapEndedError", "MocapError", "MocapRecorder", "MocapSource",
    "MocapSpec", "MocapSpecError", "MocapStats", "MocapTimeoutError", "MocapUnavailableError",
    "MOTIONCAPTURE_BACKENDS", "QTM_PORT", "QtmMocap", "ReplayMocap", "SimulatedMocap",
    "ThreadedMocapSource", "matrix_from_column_major", "matrix_from_quaternion", "mocap_file",
    "open_mocap", "parse_6d_body_names", "parse_mocap_spec", "pose_from_qtm",
    "quaternion_from_matrix",
]

KINDS = ("qtm", "vicon", "optitrack", "vrpn", "mock", "replay",
         *(f"motioncapture-{b}" for b in MOTIONCAPTURE_BACKENDS if b != "mock"))

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_MOCK_BODY = re.compile(rf"\s*([A-Za-z0-9_\-]+)\(\s*{_NUMBER}(?:\s*,\s*{_NUMBER}){{6}}\s*\)\s*")


@dataclass(frozen=True)
class MocapSpec:
    """A parsed ``KIND:ADDRESS`` string: ``backend`` is the libmotioncapture name, if any."""

    kind: str
    address: str
    backend: str | None = None
    port: int | None = None


def parse_mocap_spec(spec: str) -> MocapSpec:
    """Parse ``KIND:ADDRESS``; raises :class:`MocapSpecError` saying what is accepted."""
    kind, sep, address = spec.strip().partition(":")
    kind = kind.strip().lower()
    address = address.strip()
    usage = (f"write KIND:ADDRESS with KIND one of {', '.join(KINDS)}"
             " (e.g. qtm:192.168.1.10, mock:cf1(0,0,0.5,1,0,0,0))")
    if not sep or kind not in KINDS:
        raise MocapSpecError(f"MoCap {spec!r}: unknown kind {kind!r}; {usage}")
    if not address:
        raise MocapSpecError(f"MoCap {spec!r}: the address after '{kind}:' is empty; {usage}")
    if kind == "qtm":
        host, _, port = address.rpartition(":")
        if host and port.isdigit() and ":" not in host:
            return MocapSpec("qtm", host, port=int(port))
        return MocapSpec("qtm", address, port=QTM_PORT)
    if kind == "replay":
        return MocapSpec("replay", address)
    if kind == "mock":
        for item in filter(None, (part.strip() for part in address.split(";"))):
            if not _MOCK_BODY.fullmatch(item):
                raise MocapSpecError(f"MoCap mock body {item!r}: write name(x,y,z,qw,qx,qy,qz)"
                                     " with 7 numbers, bodies separated by ';'")
        return MocapSpec("mock", address, backend="mock")
    backend = kind.removeprefix("motioncapture-")
    return MocapSpec(kind, address, backend=backend)


def open_mocap(spec: str, *, expected: Iterable[str] = (), **options) -> MocapSource:
    """Build the source a ``KIND:ADDRESS`` string names and connect it.

    ``expected`` bodies are counted missing in the statistics whenever absent.
    ``options`` go to the source's constructor (``connect_timeout=``,
    ``realtime=`` for a replay, ``options=`` for libmotioncapture, ...).
    Raises :class:`MocapSpecError`, :class:`MocapUnavailableError` or
    :class:`MocapConnectError`, all with a message meant for the user.
    """
    parsed = parse_mocap_spec(spec)
    source: MocapSource
    if parsed.kind == "qtm":
        source = QtmMocap(parsed.address, parsed.port or QTM_PORT, expected=expected, **options)
    elif parsed.kind == "replay":
        source = ReplayMocap(parsed.address, expected=expected, **options)
    else:
        assert parsed.backend is not None
        source = LibMotionCaptureMocap(parsed.backend, parsed.address, expected=expected,
                                       **options)
    return source.open()
