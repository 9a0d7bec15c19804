"""Host timings: simulation throughput and the ground station's per-frame cost.

- Agent-steps per second of the C law + C plant through ctypes
  (``phasebal.core.sim_run``, what ``phasebal.sim.simulate`` calls), against
  the numpy oracle of the same law and plant (tests/oracle_law.py),
  vectorised over agents, measured in the same process.
- Turning a MoCap frame of 50 bodies (positions + rotation matrices) into
  50 EXT_POSE CRTP packets (the ground station's phasebal.mocap path).

Timings are reported, never asserted: they depend on the machine.
"""

from __future__ import annotations

import math
import sys
import time
from functools import partial
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from oracle_law import OracleLaw  # noqa: E402
from oracle_law import simulate as oracle_simulate  # noqa: E402
from phasebal import core  # noqa: E402
from phasebal.mocap.frame import Frame  # noqa: E402
from phasebal.mocap.qtm import pose_from_qtm  # noqa: E402
from phasebal.mocap.rotation import matrix_from_quaternion  # noqa: E402
from phasebal.mocap.streaming import frame_packets  # noqa: E402

SWARM_SIZES = (3, 10, 50)


def _config(n: int) -> core.LawConfig:
    # A 3 m x 2 m ellipse at 0.5 m/s and 50 Hz, default harmonics M = floor(N/2).
    return core.LawConfig(
        curve=core.CurveSpec("ellipse", 3.0, 2.0),
        kc=1.0, k=0.5, delta=0.5, speed=0.5, rate_hz=50.0, n_agents=n,
    )  # fmt: skip


def _start(law: core.Law, n: int) -> np.ndarray:
    theta = np.linspace(-math.pi, math.pi, n, endpoint=False) + 0.1
    state = np.empty((n, 3))
    for k, th in enumerate(theta):
        cx, cy = law.curve.at(float(th)).contact
        state[k] = (cx + 0.1, cy - 0.05, th)
    return state


def _best_rate(fn, agent_steps: int, repeats: int = 3) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return agent_steps / best


def sim_throughput(c_steps: int = 2000, numpy_steps: int = 100) -> dict:
    """Agent-steps per second, C (ctypes) and numpy oracle, per swarm size."""
    rows = {}
    for n in SWARM_SIZES:
        config = _config(n)
        law = core.Law(config)
        oracle = OracleLaw.from_config(config)
        state = _start(law, n)
        u0 = np.zeros(n)
        c_rate = _best_rate(partial(core.sim_run, law, state, u0, c_steps), n * c_steps)
        np_rate = _best_rate(
            partial(oracle_simulate, oracle, state, u0, numpy_steps), n * numpy_steps
        )
        rows[f"N={n}"] = {
            "c_agent_steps_per_s": c_rate,
            "numpy_agent_steps_per_s": np_rate,
            "ratio": c_rate / np_rate,
        }
    return rows


def extpose_frame_cost(bodies: int = 50, frames: int = 400) -> dict:
    """Microseconds for the ground station to turn one QTM 6D frame into EXT_POSE packets.

    Times the ground station's own path: ``pose_from_qtm`` (mm and a
    column-major rotation matrix to m and a quaternion) for every body, then
    ``frame_packets`` (one cflib CRTP packet per drone).
    """
    rng = np.random.default_rng(0)
    positions_mm = rng.uniform(-2000.0, 2000.0, (frames, bodies, 3))
    q = rng.standard_normal((frames, bodies, 4))
    q /= np.linalg.norm(q, axis=2, keepdims=True)
    raw = []
    for f in range(frames):
        row = []
        for b in range(bodies):
            m = matrix_from_quaternion(*q[f, b])
            column_major = [m[r][c] for c in range(3) for r in range(3)]
            row.append((positions_mm[f, b].tolist(), column_major))
        raw.append(row)
    names = [f"cf{b + 1}" for b in range(bodies)]
    body_to_drone = {name: name for name in names}
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        for f in range(frames):
            poses = {name: pose_from_qtm(*raw[f][b]) for b, name in enumerate(names)}
            frame_packets(Frame(timestamp=f / 100.0, poses=poses), body_to_drone)
        best = min(best, time.perf_counter() - t0)
    per_frame = best / frames
    return {
        "bodies": bodies,
        "us_per_frame": per_frame * 1e6,
        "us_per_body": per_frame * 1e6 / bodies,
        "packetizer": "phasebal.mocap: qtm.pose_from_qtm + streaming.frame_packets",
    }


if __name__ == "__main__":
    import json

    print(json.dumps({"sim": sim_throughput(), "extpose": extpose_frame_cost()}, indent=2))
