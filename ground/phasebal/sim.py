"""Swarm simulation of unicycles under the C law (the bare law, no app).

The loop runs in C (``pbSimRun``); this module sets it up, adds optional
pose noise, and returns the record as arrays. Rates, noise and duration are
explicit arguments: nothing here has a default that a mission does not state.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from .core import SIM_FIELDS, Law, LawConfig, UnicycleSwarm

#: Steps simulated per call into C between progress reports.
_CHUNK = 500
#: Telemetry is recorded at least this often, whatever the control rate (rows/s).
MIN_RECORD_RATE_HZ = 20.0


@dataclass(frozen=True)
class AgentStart:
    """An agent's initial state: name, position (m), heading (rad)."""

    name: str
    x: float
    y: float
    theta: float


@dataclass
class SwarmSeries:
    """A swarm's run as (samples, N) arrays on one time grid ``t`` (samples,), in s.

    The :data:`~phasebal.core.SIM_FIELDS`: ``x``, ``y`` (m), ``theta`` (rad),
    ``psi`` (curve phase, rad, [0, 2 pi)), ``u`` (turn rate, rad/s), ``e``
    (|e_k|, m); columns in the order of ``names``. ``resampled`` is True when
    the agents' samples were not simultaneous and were interpolated (a flight).
    """

    names: list[str]
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    psi: np.ndarray
    u: np.ndarray
    e: np.ndarray
    resampled: bool


@dataclass
class SimResult(SwarmSeries):
    """Record of a simulation and the law that flew it: one row per control
    sample (or several per sample when the control rate is below
    :data:`MIN_RECORD_RATE_HZ`); never resampled.
    """

    law: Law


def simulate(
    config: LawConfig,
    agents: Sequence[AgentStart],
    duration_s: float,
    pose_noise: tuple[float, float] = (0.0, 0.0),
    seed: int = 0,
    progress: Callable[[int, int], None] | None = None,
    latency_s: float = 0.0,
    substeps: int | None = None,
) -> SimResult:
    """Fly ``agents`` under the law for ``duration_s`` at ``config.rate_hz``.

    ``pose_noise`` is the standard deviation of the measurement error of
    position (m, per axis) and heading (rad), white and Gaussian;
    ``latency_s`` is the age of every measured pose (s; the agents start at
    rest, so before the start the pose is the start pose); ``substeps``
    records each control period that many times (default: enough for
    :data:`MIN_RECORD_RATE_HZ`);
    ``progress(done, total)`` is called between chunks of steps.
    """
    if len(agents) != config.n_agents:
        raise ValueError(
            f"{len(agents)} agents given but the law is configured for {config.n_agents}"
        )
    law = Law(config)
    n = len(agents)
    steps = int(round(duration_s * config.rate_hz)) + 1
    state = np.array([[a.x, a.y, a.theta] for a in agents], dtype=float)
    swarm = UnicycleSwarm(law, state)
    rng = np.random.default_rng(seed)
    scale = np.array([pose_noise[0], pose_noise[0], pose_noise[1]], dtype=float)
    noisy = bool(np.any(scale > 0))
    if substeps is None:
        substeps = max(1, math.ceil(MIN_RECORD_RATE_HZ / config.rate_hz - 1e-9))
    records = []
    done = 0
    while done < steps:
        chunk = min(_CHUNK, steps - done)
        noise = rng.standard_normal((chunk, n, 3)) * scale if noisy else None
        rec = swarm.run(chunk, noise, substeps, latency_s)
        records.append(rec)
        done += chunk
        if progress is not None:
            progress(done, steps)
    record = np.concatenate(records, axis=0).astype(float)
    t = np.arange(steps * substeps) / (config.rate_hz * substeps)
    keep = t <= duration_s + 1e-9
    t, record = t[keep], record[keep]
    fields = {name: record[:, :, i] for i, name in enumerate(SIM_FIELDS)}
    return SimResult(law=law, names=[a.name for a in agents], t=t, resampled=False, **fields)
