#!/usr/bin/env python3
"""Time to balance against swarm size on a circle, with the physical estimate beside it.

    PYTHONPATH=ground python3 benchmarks/swarm_balance.py     # about a minute

The start: N agents on a circle of radius 4 m (delta 1 m, 1 m/s, 50 Hz,
splay harmonics), on the curve and tangential (e = 0), at phases spread
evenly over 0.6 of the circle. Balanced from: the time after which the gap
error stays below 0.01 rad to the end of a run of up to 900 s
(phasebal.analysis, as in summary.json).

The estimate: an agent can only gain phase by flying a circle offset from
the curve, and the offset is at most delta, so its phase rate differs from
v / R by at most about v delta / R^2. The agent that has furthest to go must
move (1 - 0.6) pi (N - 1) / N rad relative to the swarm, so balancing takes
at least that divided by v delta / R^2.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if (ROOT / "ground" / "phasebal" / "libphasebal_core.so").exists():
    sys.path.insert(0, str(ROOT / "ground"))

import numpy as np  # noqa: E402
from phasebal import core  # noqa: E402
from phasebal.analysis import BALANCED_THRESHOLD_RAD, gap_error, settle_time  # noqa: E402
from phasebal.sim import AgentStart, simulate  # noqa: E402

RADIUS = 4.0
DELTA = 1.0
SPEED = 1.0
RATE_HZ = 50.0
CLUMP = 0.6
DURATION_S = 900.0
SIZES = (3, 10, 30, 50)
GAINS = {
    "default (Kc = 1 m, K = 0.5)": (1.0, 0.5),
    f"K at its maximum ({core.K_MAX:g})": (1.0, core.K_MAX),
    "softer barrier (Kc = 0.25 m, K = 0.5)": (0.25, 0.5),
}


def estimate_s(n: int) -> float:
    """Lower bound on the time to balance, s (see the module docstring)."""
    shift = (1.0 - CLUMP) * math.pi * (n - 1) / n
    return shift / (SPEED * DELTA / RADIUS**2)


def run(n: int, kc: float, k: float) -> dict:
    """One run from the stated start: balanced-from time (s), final gap error, max |e| / delta."""
    config = core.LawConfig(core.CurveSpec("circle", RADIUS, RADIUS), kc=kc, k=k, delta=DELTA,
                            speed=SPEED, rate_hz=RATE_HZ, n_agents=n)
    agents = []
    for i in range(n):
        psi = CLUMP * 2 * math.pi * i / n
        agents.append(AgentStart(f"a{i}", RADIUS * math.cos(psi), RADIUS * math.sin(psi),
                                 psi + math.pi / 2))
    result = simulate(config, agents, DURATION_S)
    errors = gap_error(result.psi)
    return {
        "balanced_s": settle_time(result.t, errors, BALANCED_THRESHOLD_RAD),
        "final_gap_error": float(errors[-1]),
        "max_e_over_delta": float(result.e.max() / DELTA),
    }


def table() -> str:
    """The rows of docs/BENCHMARKS.md's large-swarm table (header there)."""
    lines = []
    for n in SIZES:
        cells = []
        for kc, k in GAINS.values():
            r = run(n, kc, k)
            t = r["balanced_s"]
            when = (f"{t:.1f} s" if t is not None
                    else f"not by {DURATION_S:.0f} s ({r['final_gap_error']:.2g} rad)")
            cells.append(f"{when} / {r['max_e_over_delta']:.3f}")
        lines.append(f"| {n} | {estimate_s(n):.1f} s | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    np.seterr(all="ignore")
    print(table(), end="")
