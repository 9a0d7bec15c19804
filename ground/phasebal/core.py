"""ctypes binding of the C control core (firmware/app_phasebal/src).

Typed wrappers over the one implementation of the law; C status codes become
:class:`ConfigError` / :class:`StepError` naming the field. Units: m, rad,
rad/s, s, world frame, headings counter-clockwise from the world x axis.
"""

from __future__ import annotations

import ctypes
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Literal

import numpy as np

MAX_AGENTS = 64
MAX_HARMONICS = MAX_AGENTS // 2
HARMONICS_SPLAY = -1
PHASE_TABLE_INTERVALS = 64
KERNEL_INTERVALS = 256
BARRIER_FLOOR = 1e-3
LAW_HISTORY = 32

#: Documented limits of a configuration (phase_law.h; the C core refuses values beyond them).
KC_MAX_PER_DELTA = 4.0  # Kc <= 4 delta
K_MAX = 4.0
SPEED_MAX = 3.0  # m/s
DELTA_MAX = 10.0  # m
RATE_MIN_HZ = 1.0
RATE_MAX_HZ = 1000.0
#: s, largest measurement latency the tube guard covers (PB_LATENCY_MAX_S).
LATENCY_MAX_S = 0.025
#: |e| / delta up to which the tube guard lets the law move |e| freely (PB_GUARD_LEVEL).
GUARD_LEVEL = 0.9
#: Statuses of the tube guard's two ellipse assumptions (pb_status.h).
STATUS_RATE_LOW = 17
STATUS_SPEED_LATENCY = 18

_CURVE_KIND = {"circle": 0, "ellipse": 1}
_DIRECTION = {"ccw": 1, "cw": -1}
#: The curve kinds and travel directions the C core knows (pbCurveKind_t, pbDirection_t).
CURVE_KINDS = tuple(_CURVE_KIND)
DIRECTIONS = tuple(_DIRECTION)


class CoreError(Exception):
    """A status the C core returned, with the field it names."""

    def __init__(self, code: int, field: str, message: str):
        super().__init__(f"{field}: {message}" if field else message)
        self.code = code
        self.field = field
        self.reason = message


class ConfigError(CoreError):
    """A configuration the C core refused."""


class StepError(CoreError):
    """A control-step input the C core refused."""


class _CurveParams(ctypes.Structure):
    _fields_ = [
        ("kind", ctypes.c_int32),
        ("direction", ctypes.c_int32),
        ("a", ctypes.c_float),
        ("b", ctypes.c_float),
        ("centerX", ctypes.c_float),
        ("centerY", ctypes.c_float),
        ("rotation", ctypes.c_float),
    ]


class _Curve(ctypes.Structure):
    _fields_ = [
        ("params", _CurveParams),
        ("cosRot", ctypes.c_float),
        ("sinRot", ctypes.c_float),
        ("perimeter", ctypes.c_float),
        ("kappaMax", ctypes.c_float),
        ("kappaMin", ctypes.c_float),
        ("phase", ctypes.c_float * (PHASE_TABLE_INTERVALS + 1)),
        ("phaseSlope", ctypes.c_float * (PHASE_TABLE_INTERVALS + 1)),
    ]


class _LawConfig(ctypes.Structure):
    _fields_ = [
        ("curve", _CurveParams),
        ("kc", ctypes.c_float),
        ("k", ctypes.c_float),
        ("delta", ctypes.c_float),
        ("speed", ctypes.c_float),
        ("uMax", ctypes.c_float),
        ("rateHz", ctypes.c_float),
        ("nAgents", ctypes.c_int32),
        ("harmonics", ctypes.c_int32),
        ("peerTimeoutS", ctypes.c_float),
        ("sampledCorrection", ctypes.c_int32),
    ]


class _Law(ctypes.Structure):
    _fields_ = [
        ("config", _LawConfig),
        ("curve", _Curve),
        ("harmonics", ctypes.c_int32),
        ("omegaNominal", ctypes.c_float),
        ("period", ctypes.c_float),
        ("rhoMin", ctypes.c_float),
        ("rhoMax", ctypes.c_float),
        ("rhoSlopeMax", ctypes.c_float),
        ("logRhoSlopeMax", ctypes.c_float),
        ("samplingMargin", ctypes.c_float),
        ("guardLevel", ctypes.c_float),
        ("windowPeriods", ctypes.c_int32),
        ("windowTail", ctypes.c_float),
        ("configured", ctypes.c_int32),
        ("kernel", ctypes.c_float * (KERNEL_INTERVALS + 1)),
        ("kernelSlope", ctypes.c_float * (KERNEL_INTERVALS + 1)),
    ]


class _Pose(ctypes.Structure):
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float), ("theta", ctypes.c_float)]


class _Peer(ctypes.Structure):
    _fields_ = [("phase", ctypes.c_float), ("ageS", ctypes.c_float)]


class _LawOutput(ctypes.Structure):
    _fields_ = [
        ("u", ctypes.c_float),
        ("phase", ctypes.c_float),
        ("eNorm", ctypes.c_float),
        ("barrier", ctypes.c_float),
        ("zeta", ctypes.c_float),
        ("kappa", ctypes.c_float),
        ("contactX", ctypes.c_float),
        ("contactY", ctypes.c_float),
        ("peersUsed", ctypes.c_int32),
        ("saturated", ctypes.c_int32),
        ("uLaw", ctypes.c_float),
        ("guarded", ctypes.c_int32),
    ]


class _LawMemory(ctypes.Structure):
    _fields_ = [
        ("u", ctypes.c_float * LAW_HISTORY),
        ("count", ctypes.c_int32),
        ("newest", ctypes.c_int32),
    ]


class _LawLimits(ctypes.Structure):
    _fields_ = [
        ("rateMinHz", ctypes.c_float),
        ("speedMax", ctypes.c_float),
        ("margin", ctypes.c_float),
        ("latencyDrift", ctypes.c_float),
        ("rhoSlope", ctypes.c_float),
        ("logRhoSlope", ctypes.c_float),
    ]


class _CurvePoint(ctypes.Structure):
    _fields_ = [
        ("contactX", ctypes.c_float),
        ("contactY", ctypes.c_float),
        ("kappa", ctypes.c_float),
        ("phase", ctypes.c_float),
    ]


class _SimAgent(ctypes.Structure):
    _fields_ = [
        ("x", ctypes.c_double),
        ("y", ctypes.c_double),
        ("theta", ctypes.c_double),
        ("u", ctypes.c_float),
        ("memory", _LawMemory),
    ]


_MIRRORS = [
    _CurveParams,
    _Curve,
    _LawConfig,
    _Law,
    _Pose,
    _Peer,
    _LawOutput,
    _CurvePoint,
    _SimAgent,
    _LawMemory,
    _LawLimits,
]


def library_path() -> Path:
    """Path of the shared library built by ``pip install``."""
    return Path(__file__).with_name("libphasebal_core.so")


def _load() -> ctypes.CDLL:
    path = library_path()
    if not path.exists():
        raise ImportError(
            f"{path} is missing: the C core is built by 'pip install .' from the repository root"
        )
    lib = ctypes.CDLL(str(path))
    lib.pbHostSizeof.argtypes = [ctypes.c_int32]
    lib.pbHostSizeof.restype = ctypes.c_int32
    for which, mirror in enumerate(_MIRRORS):
        if lib.pbHostSizeof(which) != ctypes.sizeof(mirror):
            raise ImportError(
                f"{path} was built from other headers ({mirror.__name__[1:]} is "
                f"{lib.pbHostSizeof(which)} bytes in C, {ctypes.sizeof(mirror)} here): "
                "reinstall with 'pip install .'"
            )
    lib.pbStatusField.argtypes = [ctypes.c_int32]
    lib.pbStatusField.restype = ctypes.c_char_p
    lib.pbStatusMessage.argtypes = [ctypes.c_int32]
    lib.pbStatusMessage.restype = ctypes.c_char_p
    lib.pbCurveInit.argtypes = [ctypes.POINTER(_Curve), ctypes.POINTER(_CurveParams)]
    lib.pbCurveInit.restype = ctypes.c_int32
    lib.pbCurveEval.argtypes = [ctypes.POINTER(_Curve), ctypes.c_float, ctypes.POINTER(_CurvePoint)]
    lib.pbCurveEval.restype = None
    lib.pbLawInit.argtypes = [ctypes.POINTER(_Law), ctypes.POINTER(_LawConfig)]
    lib.pbLawInit.restype = ctypes.c_int32
    lib.pbLawLimits.argtypes = [ctypes.POINTER(_LawConfig), ctypes.POINTER(_LawLimits)]
    lib.pbLawLimits.restype = ctypes.c_int32
    lib.pbLawDefaultUMax.argtypes = [ctypes.POINTER(_LawConfig)]
    lib.pbLawDefaultUMax.restype = ctypes.c_float
    lib.pbLawStep.argtypes = [
        ctypes.POINTER(_Law),
        ctypes.POINTER(_LawMemory),
        ctypes.POINTER(_Pose),
        ctypes.POINTER(_Peer),
        ctypes.c_int32,
        ctypes.POINTER(_LawOutput),
    ]
    lib.pbLawStep.restype = ctypes.c_int32
    lib.pbLawTubeError.argtypes = [ctypes.POINTER(_Law), ctypes.POINTER(_Pose)]
    lib.pbLawTubeError.restype = ctypes.c_float
    lib.pbSimRun.argtypes = [
        ctypes.POINTER(_Law),
        ctypes.POINTER(_SimAgent),
        ctypes.c_int32,
        ctypes.c_int32,
        ctypes.c_int32,
        ctypes.c_void_p,
        ctypes.c_float,
        ctypes.c_void_p,
    ]
    lib.pbSimRun.restype = ctypes.c_int32
    return lib


_lib = _load()


def status_field(code: int) -> str:
    """Mission-file key (or input name) that a C status refers to."""
    return _lib.pbStatusField(code).decode()


def status_message(code: int) -> str:
    """The C core's explanation of a status."""
    return _lib.pbStatusMessage(code).decode()


def _raise(kind: type[CoreError], code: int) -> None:
    if code != 0:
        raise kind(code, status_field(code), status_message(code))


@dataclass(frozen=True)
class CurveSpec:
    """A closed curve: kind, semi-axes (m), centre (m), rotation (rad), travel direction."""

    kind: Literal["circle", "ellipse"]
    a: float
    b: float
    center: tuple[float, float] = (0.0, 0.0)
    rotation: float = 0.0
    direction: Literal["ccw", "cw"] = "ccw"

    def _c(self) -> _CurveParams:
        if self.kind not in _CURVE_KIND:
            raise ConfigError(1, "curve.kind", status_message(1))
        if self.direction not in _DIRECTION:
            raise ConfigError(2, "curve.direction", status_message(2))
        return _CurveParams(
            _CURVE_KIND[self.kind],
            _DIRECTION[self.direction],
            self.a,
            self.b,
            self.center[0],
            self.center[1],
            self.rotation,
        )


@dataclass(frozen=True)
class CurvePoint:
    """Geometry at one heading: contact point (m), curvature (1/m), curve phase (rad)."""

    contact: tuple[float, float]
    kappa: float
    phase: float


class Curve:
    """A configured curve (C ``pbCurve_t``), phase table included."""

    def __init__(self, spec: CurveSpec):
        self.spec = spec
        self._c = _Curve()
        _raise(ConfigError, _lib.pbCurveInit(ctypes.byref(self._c), ctypes.byref(spec._c())))

    @classmethod
    def _wrap(cls, spec: CurveSpec, c_curve: _Curve) -> Curve:
        curve = cls.__new__(cls)
        curve.spec = spec
        curve._c = c_curve
        return curve

    @property
    def perimeter(self) -> float:
        """Perimeter (m), exact to float precision."""
        return float(self._c.perimeter)

    @property
    def kappa_max(self) -> float:
        """Largest curvature (1/m)."""
        return float(self._c.kappaMax)

    @property
    def table_bytes(self) -> int:
        """Bytes of phase table held per curve."""
        return ctypes.sizeof(self._c.phase) + ctypes.sizeof(self._c.phaseSlope)

    def at(self, theta: float) -> CurvePoint:
        """Contact point, curvature and phase for world heading ``theta`` (rad)."""
        p = _CurvePoint()
        _lib.pbCurveEval(ctypes.byref(self._c), theta, ctypes.byref(p))
        return CurvePoint((float(p.contactX), float(p.contactY)), float(p.kappa), float(p.phase))

    def evaluate(self, theta: Sequence[float] | np.ndarray) -> dict[str, np.ndarray]:
        """Vectorised :meth:`at`: arrays ``contact_x``, ``contact_y``, ``kappa``, ``phase``."""
        theta = np.asarray(theta, dtype=float).ravel()
        out = {k: np.empty(theta.size) for k in ("contact_x", "contact_y", "kappa", "phase")}
        p = _CurvePoint()
        for i, th in enumerate(theta):
            _lib.pbCurveEval(ctypes.byref(self._c), float(th), ctypes.byref(p))
            out["contact_x"][i] = p.contactX
            out["contact_y"][i] = p.contactY
            out["kappa"][i] = p.kappa
            out["phase"][i] = p.phase
        return out


@dataclass(frozen=True)
class LawConfig:
    """Everything a mission fixes about the law (C ``pbLawConfig_t``).

    ``harmonics`` is M, or ``"splay"`` for floor(N/2). ``u_max`` (rad/s) of
    ``None`` takes :func:`default_u_max`.
    """

    curve: CurveSpec
    kc: float
    k: float
    delta: float
    speed: float
    rate_hz: float
    n_agents: int
    harmonics: int | Literal["splay"] = "splay"
    u_max: float | None = None
    peer_timeout_s: float = 0.5
    sampled_correction: bool = True

    def _c(self) -> _LawConfig:
        if self.harmonics == "splay":
            harmonics = HARMONICS_SPLAY
        elif isinstance(self.harmonics, int) and not isinstance(self.harmonics, bool):
            harmonics = self.harmonics
        else:
            raise ConfigError(14, "law.harmonics", status_message(14))
        cfg = _LawConfig(
            self.curve._c(),
            self.kc,
            self.k,
            self.delta,
            self.speed,
            0.0,
            self.rate_hz,
            int(self.n_agents),
            harmonics,
            self.peer_timeout_s,
            1 if self.sampled_correction else 0,
        )
        cfg.uMax = _lib.pbLawDefaultUMax(ctypes.byref(cfg)) if self.u_max is None else self.u_max
        return cfg


def default_u_max(config: LawConfig) -> float:
    """Default turn-rate limit, rad/s: 1.5 v kappa_max."""
    return float(_lib.pbLawDefaultUMax(ctypes.byref(config._c())))


def with_effective_u_max(config: LawConfig) -> LawConfig:
    """``config`` with ``u_max`` set to the limit the law flies (its own, else the default).

    What a drone is sent: the wire carries a number, and the default is the C core's.
    """
    if config.u_max is not None:
        return config
    return replace(config, u_max=default_u_max(config))


@dataclass(frozen=True)
class LawLimits:
    """What the tube guard's assumptions require of a configuration (``pbLawLimits``).

    ``rate_min_hz`` (Hz) and ``speed_max`` (m/s) are the limits of ``law.rate_hz``
    and ``law.speed`` for this curve and delta (0 and 3 m/s on a circle);
    ``margin`` (m) is the ellipse's allowance above max(|e(0)|, 0.9 delta) the
    tube claim makes at the configured rate (0 on a circle).
    """

    rate_min_hz: float
    speed_max: float
    margin: float
    latency_drift: float


#: Fraction of delta the tube claim allows above max(|e(0)|, 0.9 delta) on an ellipse.
ELLIPSE_ALLOWANCE = 0.002


def law_limits(config: LawConfig) -> LawLimits:
    """The tube guard's limits for ``config`` (its curve, delta and speed must be valid)."""
    out = _LawLimits()
    _raise(ConfigError, _lib.pbLawLimits(ctypes.byref(config._c()), ctypes.byref(out)))
    return LawLimits(
        float(out.rateMinHz), float(out.speedMax), float(out.margin), float(out.latencyDrift)
    )


def tube_allowance(config: LawConfig) -> float:
    """m: how far above max(|e(0)|, 0.9 delta) the tube claim lets |e| go (0 on a circle)."""
    return 0.0 if config.curve.kind == "circle" else ELLIPSE_ALLOWANCE * config.delta


@dataclass(frozen=True)
class LawOutput:
    """One control step's result (see ``pbLawOutput_t``)."""

    u: float
    phase: float
    e_norm: float
    barrier: float
    zeta: float
    kappa: float
    contact: tuple[float, float]
    peers_used: int
    saturated: bool
    u_law: float = 0.0
    guarded: bool = False


class LawMemory:
    """One agent's memory of the turn rates its law commanded (C ``pbLawMemory_t``).

    Empty, it describes an agent at rest (hovering at its start pose); each
    :meth:`Law.step` given it adds the turn rate it returns.
    """

    def __init__(self, history: Sequence[float] = ()):
        """A memory holding ``history`` (rad/s, oldest first; at most the last 32 are kept)."""
        self._c = _LawMemory()
        kept = [float(u) for u in list(history)[-LAW_HISTORY:]]
        for i, u in enumerate(kept):
            self._c.u[i] = u
        self._c.count = len(kept)
        self._c.newest = max(len(kept) - 1, 0)

    @classmethod
    def flying(cls, u: float) -> LawMemory:
        """The memory of an agent that has been turning at ``u`` (rad/s) for a while."""
        return cls([u] * LAW_HISTORY)

    @property
    def newest(self) -> float:
        """The last commanded turn rate, rad/s (0 when empty)."""
        return float(self._c.u[self._c.newest]) if self._c.count else 0.0


class Law:
    """A configured law (C ``pbLaw_t``)."""

    def __init__(self, config: LawConfig):
        self.config = config
        self._c = _Law()
        _raise(ConfigError, _lib.pbLawInit(ctypes.byref(self._c), ctypes.byref(config._c())))
        self.curve = Curve._wrap(config.curve, self._c.curve)

    @property
    def harmonics(self) -> int:
        """M in effect."""
        return int(self._c.harmonics)

    @property
    def u_max(self) -> float:
        """Turn-rate limit in effect, rad/s."""
        return float(self._c.config.uMax)

    @property
    def omega_nominal(self) -> float:
        """Nominal phase rate 2 pi v / perimeter, rad/s."""
        return float(self._c.omegaNominal)

    def step(
        self,
        pose: tuple[float, float, float],
        u_applied: float = 0.0,
        peers: Sequence[tuple[float, float]] = (),
        memory: LawMemory | None = None,
    ) -> LawOutput:
        """One control step from ``pose`` (m, m, rad) and peers ``(phase rad, age s)``.

        ``memory`` is the agent's :class:`LawMemory` (updated on success); without one,
        the agent is taken to have been turning at ``u_applied`` (rad/s) for a while.
        """
        if memory is None:
            memory = LawMemory.flying(u_applied)
        c_pose = _Pose(*pose)
        n = len(peers)
        table = (_Peer * max(n, 1))(*[_Peer(p, a) for p, a in peers])
        out = _LawOutput()
        status = _lib.pbLawStep(
            ctypes.byref(self._c), ctypes.byref(memory._c), ctypes.byref(c_pose), table, n,
            ctypes.byref(out),
        )
        _raise(StepError, status)
        return LawOutput(
            float(out.u),
            float(out.phase),
            float(out.eNorm),
            float(out.barrier),
            float(out.zeta),
            float(out.kappa),
            (float(out.contactX), float(out.contactY)),
            int(out.peersUsed),
            bool(out.saturated),
            float(out.uLaw),
            bool(out.guarded),
        )

    def tube_error(self, pose: tuple[float, float, float]) -> float:
        """|e| (m) of a pose: its distance from the contact point of its heading."""
        return float(_lib.pbLawTubeError(ctypes.byref(self._c), ctypes.byref(_Pose(*pose))))


SIM_FIELDS = ("x", "y", "theta", "psi", "u", "e")


class UnicycleSwarm:
    """Unicycles under the C law (``pbSimRun``), with each agent's law memory kept between runs.

    ``state`` is (N, 3) true x, y, theta (m, m, rad); ``u_held`` (N,) the
    turn rates held at the start (rad/s; 0: the agents start at rest).
    """

    def __init__(self, law: Law, state: np.ndarray, u_held: np.ndarray | None = None):
        self.law = law
        n = state.shape[0]
        held = np.zeros(n) if u_held is None else np.asarray(u_held, dtype=float)
        self._agents = (_SimAgent * n)()
        for a, s, u in zip(self._agents, state, held, strict=True):
            a.x, a.y, a.theta, a.u = float(s[0]), float(s[1]), float(s[2]), float(u)
            if u != 0.0:
                a.memory = LawMemory.flying(float(u))._c

    @property
    def state(self) -> np.ndarray:
        """(N, 3) true x, y, theta now."""
        return np.array([[a.x, a.y, a.theta] for a in self._agents])

    @property
    def u(self) -> np.ndarray:
        """(N,) turn rates held now, rad/s."""
        return np.array([a.u for a in self._agents], dtype=float)

    def run(
        self,
        n_steps: int,
        noise: np.ndarray | None = None,
        substeps: int = 1,
        latency_s: float = 0.0,
    ) -> np.ndarray:
        """Advance ``n_steps`` control periods; returns the record (n_steps * substeps, N, fields).

        ``noise`` (n_steps, N, 3) is added to the measured poses; the law is
        given each pose ``latency_s`` (s) after it was true.
        """
        n = len(self._agents)
        record = np.zeros((n_steps * substeps, n, len(SIM_FIELDS)), dtype=np.float32)
        noise_ptr = None
        if noise is not None:
            noise = np.ascontiguousarray(noise, dtype=np.float32)
            if noise.shape != (n_steps, n, 3):
                raise ValueError(f"noise must have shape {(n_steps, n, 3)}, not {noise.shape}")
            noise_ptr = noise.ctypes.data
        status = _lib.pbSimRun(
            ctypes.byref(self.law._c), self._agents, n, n_steps, substeps, noise_ptr,
            float(latency_s), record.ctypes.data,
        )
        _raise(StepError, status)
        return record


def sim_run(
    law: Law,
    state: np.ndarray,
    u_held: np.ndarray,
    n_steps: int,
    noise: np.ndarray | None = None,
    substeps: int = 1,
    latency_s: float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One :class:`UnicycleSwarm` run from ``state`` holding ``u_held``.

    Returns (new state, new u, record).
    """
    swarm = UnicycleSwarm(law, state, u_held)
    record = swarm.run(n_steps, noise, substeps, latency_s)
    return swarm.state, swarm.u, record


def wrap_pi(x: np.ndarray | float) -> np.ndarray | float:
    """Angles wrapped into [-pi, pi)."""
    return (np.asarray(x) + math.pi) % (2 * math.pi) - math.pi
