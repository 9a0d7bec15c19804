"""Test oracle: the turn-rate law of phase_law.c written again in numpy.

A slow, straightforward twin of the C core, vectorised over agents, in
float64 with the exact arc length (scipy.special.ellipeinc) instead of the
phase table. It exists only to check the C law (tests/test_oracle_law.py)
and as the numpy side of the host benchmark (benchmarks/host_bench.py); the
ground station never uses it (docs/ARCHITECTURE.md: the law exists once, in C).

Semantics copied from phase_law.c / curve.c, rule by rule:

- local frame: centre removed, rotated by -rotation, mirrored about the
  curve's x axis for clockwise travel (y and heading change sign);
- contact point, curvature and phase at the local heading (docs/FORMULAS.md), the
  phase being 2 pi sigma(t) / perimeter at the eccentric angle t = atan2;
- the law is evaluated at the measured pose, or, with the sampled
  correction, at the pose reached after half a period along the arc flown
  with the applied turn rate (whose sign flips in the mirrored frame);
  the reported phase, |e| and contact point are those of the measured pose;
- barrier g = <e, e^{i theta}> / max(delta^2 - |e|^2, 1e-3 delta^2);
- coupling (K/N) sum_j sum_{m<=M} sin(m (psi_j + omega (age_j + lead) - psi)) / m
  over the peers whose phase and age are finite, 0 <= age <= timeout and
  |phase| <= 1e3; N is the configured swarm size; omega = 2 pi v / perimeter;
- u = dir v kappa (1 + zeta), zeta = Kc g - coupling, clipped to +-u_max.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import ellipe, ellipeinc

BARRIER_FLOOR = 1e-3
PEER_PHASE_LIMIT = 1e3
TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class OracleCurve:
    """Curve constants: kind, semi-axes (m), centre (m), rotation (rad), direction (+1/-1)."""

    kind: str
    a: float
    b: float
    center: tuple[float, float]
    rotation: float
    direction: int

    @classmethod
    def from_spec(cls, spec) -> OracleCurve:
        """From a ``phasebal.core.CurveSpec`` (or anything with the same fields)."""
        return cls(
            spec.kind,
            float(spec.a),
            float(spec.b),
            (float(spec.center[0]), float(spec.center[1])),
            float(spec.rotation),
            1 if spec.direction == "ccw" else -1,
        )

    @property
    def perimeter(self) -> float:
        """Exact perimeter, m: 4 A E(1 - B^2/A^2)."""
        if self.kind == "circle":
            return TWO_PI * self.a
        big, small = max(self.a, self.b), min(self.a, self.b)
        return 4.0 * big * float(ellipe(1.0 - (small / big) ** 2))

    @property
    def kappa_max(self) -> float:
        """Largest curvature, 1/m."""
        big, small = max(self.a, self.b), min(self.a, self.b)
        return big / small**2

    def to_local(self, x, y, theta):
        """World pose to the curve's (mirrored) local frame."""
        dx, dy = x - self.center[0], y - self.center[1]
        c, s = np.cos(self.rotation), np.sin(self.rotation)
        return (
            c * dx + s * dy,
            self.direction * (-s * dx + c * dy),
            self.direction * (theta - self.rotation),
        )

    def from_local(self, xl, yl):
        """Local point back to the world frame."""
        c, s = np.cos(self.rotation), np.sin(self.rotation)
        yb = self.direction * yl
        return self.center[0] + c * xl - s * yb, self.center[1] + s * xl + c * yb

    def eval_local(self, thetal):
        """Contact point, curvature and phase at local headings (arrays)."""
        s, c = np.sin(thetal), np.cos(thetal)
        a, b = self.a, self.b
        if self.kind == "circle":
            phase = np.mod(thetal - np.pi / 2, TWO_PI)
            return a * s, -a * c, np.full_like(s, 1.0 / a), phase
        h = np.sqrt(a * a * s * s + b * b * c * c)
        cx, cy = a * a * s / h, -b * b * c / h
        kappa = h**3 / (a * a * b * b)
        t = np.mod(np.arctan2(-b * c, a * s), TWO_PI)
        return cx, cy, kappa, self.phase_of_eccentric(t)

    def phase_of_eccentric(self, t):
        """Curve phase (rad, [0, 2 pi)) at eccentric angles t in [0, 2 pi)."""
        sigma = self.b * ellipeinc(t, 1.0 - (self.a / self.b) ** 2)
        return np.mod(TWO_PI * sigma / self.perimeter, TWO_PI)

    def phase(self, theta):
        """Curve phase of world headings (rad)."""
        _, _, thetal = self.to_local(0.0, 0.0, np.asarray(theta, dtype=float))
        return self.eval_local(thetal)[3]


@dataclass(frozen=True)
class OracleLaw:
    """The configured law (mirror of ``pbLaw_t``)."""

    curve: OracleCurve
    kc: float
    k: float
    delta: float
    speed: float
    u_max: float
    rate_hz: float
    n_agents: int
    harmonics: int
    peer_timeout_s: float
    sampled_correction: bool

    @classmethod
    def from_config(cls, config) -> OracleLaw:
        """From a ``phasebal.core.LawConfig``; u_max None means 1.5 v kappa_max."""
        curve = OracleCurve.from_spec(config.curve)
        harmonics = config.n_agents // 2 if config.harmonics == "splay" else int(config.harmonics)
        u_max = 1.5 * config.speed * curve.kappa_max if config.u_max is None else config.u_max
        return cls(
            curve,
            float(config.kc),
            float(config.k),
            float(config.delta),
            float(config.speed),
            float(u_max),
            float(config.rate_hz),
            int(config.n_agents),
            harmonics,
            float(config.peer_timeout_s),
            bool(config.sampled_correction),
        )

    @property
    def omega_nominal(self) -> float:
        """Nominal phase rate 2 pi v / perimeter, rad/s."""
        return TWO_PI * self.speed / self.curve.perimeter

    def coupling(self, own_phase, lead, peer_phase, peer_age):
        """(K/N) sum_j sum_m sin(m d_j) / m per agent, peers (P,) or (n, P): (value, used)."""
        own = np.asarray(own_phase, dtype=float)[..., None]
        phase = np.broadcast_to(
            np.asarray(peer_phase, dtype=float), own.shape[:-1] + (np.shape(peer_phase)[-1],)
        )
        age = np.broadcast_to(np.asarray(peer_age, dtype=float), phase.shape)
        with np.errstate(invalid="ignore"):
            valid = (
                np.isfinite(phase)
                & np.isfinite(age)
                & (age >= 0.0)
                & (age <= self.peer_timeout_s)
                & (np.abs(phase) <= PEER_PHASE_LIMIT)
            )
        safe_phase = np.where(valid, phase, 0.0)
        safe_age = np.where(valid, age, 0.0)
        lead = np.asarray(lead, dtype=float)[..., None]
        d = safe_phase + self.omega_nominal * (safe_age + lead) - own
        m = np.arange(1, self.harmonics + 1, dtype=float)
        terms = (np.sin(d[..., None] * m) / m).sum(axis=-1)
        total = np.where(valid, terms, 0.0).sum(axis=-1)
        return self.k * total / self.n_agents, valid.sum(axis=-1)

    def step(self, poses, u_applied, peer_phase, peer_age):
        """The control step for n agents: poses (n, 3), u_applied (n,), peers (P,) or (n, P).

        Returns a dict of (n,) arrays with the fields of ``pbLawOutput_t``:
        u, phase, e_norm, barrier, zeta, kappa, contact_x, contact_y,
        peers_used, saturated; and room, the floored barrier denominator (m^2).
        """
        poses = np.atleast_2d(np.asarray(poses, dtype=float))
        u_applied = np.broadcast_to(np.asarray(u_applied, dtype=float), poses.shape[:1])
        cv = self.curve
        xl, yl, thetal = cv.to_local(poses[:, 0], poses[:, 1], poses[:, 2])
        cx, cy, kappa, phase = cv.eval_local(thetal)
        ex, ey = xl - cx, yl - cy
        out = {"phase": phase, "e_norm": np.hypot(ex, ey)}
        out["contact_x"], out["contact_y"] = cv.from_local(cx, cy)
        lead = np.zeros_like(xl)
        if self.sampled_correction:
            lead = np.full_like(xl, 0.5 / self.rate_hz)
            turn = cv.direction * u_applied * lead
            half = 0.5 * turn
            sinc = np.sinc(half / np.pi)
            chord = self.speed * lead * sinc
            xl = xl + chord * np.cos(thetal + half)
            yl = yl + chord * np.sin(thetal + half)
            thetal = thetal + turn
            cx, cy, kappa, phase = cv.eval_local(thetal)
            ex, ey = xl - cx, yl - cy
        room = np.maximum(self.delta**2 - (ex * ex + ey * ey), BARRIER_FLOOR * self.delta**2)
        barrier = (ex * np.cos(thetal) + ey * np.sin(thetal)) / room
        coupling, used = self.coupling(phase, lead, peer_phase, peer_age)
        zeta = self.kc * barrier - coupling
        u_raw = cv.direction * self.speed * kappa * (1.0 + zeta)
        out.update(
            room=room,
            barrier=barrier,
            zeta=zeta,
            kappa=kappa,
            u=np.clip(u_raw, -self.u_max, self.u_max),
            saturated=np.abs(u_raw) > self.u_max,
            peers_used=used,
        )
        return out


def propagate(state: np.ndarray, u: np.ndarray, speed: float, dt: float) -> np.ndarray:
    """Exact circular arcs of unicycles holding turn rate u for dt (as unicycle_swarm.c)."""
    x, y, theta = state[:, 0], state[:, 1], state[:, 2]
    theta1 = theta + u * dt
    turning = np.abs(u * dt) > 1e-9
    safe_u = np.where(turning, u, 1.0)
    x_arc = x + speed / safe_u * (np.sin(theta1) - np.sin(theta))
    y_arc = y - speed / safe_u * (np.cos(theta1) - np.cos(theta))
    mid = theta + 0.5 * u * dt
    x_line = x + speed * dt * np.cos(mid)
    y_line = y + speed * dt * np.sin(mid)
    new = np.empty_like(state)
    new[:, 0] = np.where(turning, x_arc, x_line)
    new[:, 1] = np.where(turning, y_arc, y_line)
    new[:, 2] = np.mod(theta1 + np.pi, TWO_PI) - np.pi
    return new


def simulate(law: OracleLaw, state: np.ndarray, u_held: np.ndarray, n_steps: int):
    """pbSimRun in numpy: ideal peers (age 0, phase of the measured heading), zero-order hold.

    Returns the final state (N, 3) and held turn rates (N,).
    """
    state = np.array(state, dtype=float)
    u = np.array(u_held, dtype=float)
    dt = 1.0 / law.rate_hz
    zeros = np.zeros(state.shape[0])
    for _ in range(n_steps):
        peer_phase = law.curve.phase(state[:, 2])
        u = law.step(state, u, peer_phase, zeros)["u"]
        state = propagate(state, u, law.speed, dt)
    return state, u
