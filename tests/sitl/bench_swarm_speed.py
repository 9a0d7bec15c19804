"""Benchmark (not a test): how fast the lock-step swarm simulation runs.

    PYTHONPATH=ground:tests python3 tests/sitl/bench_swarm_speed.py [--seconds 20] [--repeat 3]

Flies the paper circle mission (3 app drones) to RUN, then times
``SimulatedWorld.advance`` over ``--seconds`` of simulated time and prints the
simulated seconds per wall-clock second (best of ``--repeat`` runs, so that
load from other processes shows as little as possible). A timing, not a test:
it is only compared before and after a change, on the same machine.
"""

from __future__ import annotations

import argparse
import time

from app.app_flights import fly_to_run, make_world


def main() -> None:
    """Print the best simulated-s per wall-s over the repeats."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    rates = []
    for _ in range(args.repeat):
        world = make_world("circle")
        try:
            fly_to_run(world)
            start = time.perf_counter()
            world.advance(int(args.seconds * 1000))
            rates.append(args.seconds / (time.perf_counter() - start))
        finally:
            world.close()
    print(f"swarm simulation, circle N=3 in RUN: best {max(rates):.1f} simulated s per wall s "
          f"(runs: {', '.join(f'{r:.1f}' for r in rates)})")


if __name__ == "__main__":
    main()
