"""``phasebal demo``: the whole system, no hardware.

Three virtual Crazyflies running the app (:mod:`phasebal.sitl`) are flown by
the ground station (:mod:`phasebal.flight`) through cflib, with simulated
MoCap (or, with ``--positioning lighthouse`` / ``loco``, each carrying that
deck and positioning itself: nothing streams poses), around the paper's
circle; the report goes where ``phasebal fly`` would write it.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import typer
from rich.console import Console
from rich.text import Text

from .flight.cli import EXIT_INTERRUPTED, fly_mission
from .flight.preflight import DroneSpec, PreflightError
from .mission import Mission, parse_mission
from .missions import paper_mission
from .run_dir import SUMMARY_FILE
from .user_errors import claim_run_dir, fail

#: Demo: maneuver (s), arena (m) and the prefix of its default run directory (in the
#: system's temporary directory, so that running the demo leaves nothing where it ran).
DEMO_MANEUVER_S = 35.0
DEMO_ARENA = ([-3.5, -3.5, -0.5], [3.5, 3.5, 2.0])
DEMO_DIR = "phasebal-demo"
#: The virtual Crazyflies' UDP ports are searched from here (cflib scans 19850 up).
DEMO_BASE_PORT = 19850
#: ``phasebal demo --positioning``: the systems the virtual drones may carry.
DEMO_POSITIONING = ("mocap", "lighthouse", "loco")

_out = Console(highlight=False)
_err = Console(stderr=True, highlight=False)


def _free_base_port(count: int, start: int = DEMO_BASE_PORT) -> int:
    from .sitl.server import PortInUseError, free_base_port

    try:
        return free_base_port(count, range(start, start + 2000, 10))
    except PortInUseError:
        raise PreflightError(
            f"no free UDP ports for the virtual Crazyflies near {start}") from None


def demo_mission(maneuver_s: float = DEMO_MANEUVER_S, positioning: str = "mocap") -> Mission:
    """The packaged paper circle with an arena, a demo-length maneuver and its positioning."""
    base = paper_mission("circle")
    text = base.text + (
        "\n# Added by phasebal demo: a flight needs an arena, and the demo is short.\n"
        f"[flight]\nmaneuver_s = {maneuver_s:g}\n\n"
        f"[safety]\narena_min = {DEMO_ARENA[0]}\narena_max = {DEMO_ARENA[1]}\n")
    if positioning != "mocap":
        text += f'\n[positioning]\nsystem = "{positioning}"\n'
    return parse_mission(text, path=base.path)


def run_demo(out_dir: Path, maneuver_s: float = DEMO_MANEUVER_S, live: bool = True,
             positioning: str = "mocap") -> int:
    """Start 3 virtual Crazyflies, fly the circle through cflib, report; returns the exit code.

    ``positioning``: "mocap" streams the simulation's MoCap; "lighthouse" and
    "loco" give each virtual drone that deck in a room around the arena and
    stream nothing.
    """
    from .sitl.virtual_swarm import VirtualSwarm

    mission = demo_mission(maneuver_s, positioning)
    with VirtualSwarm(mission) as swarm:
        base = _free_base_port(len(mission.agents))
        swarm.serve(base_port=base)
        what = "simulated MoCap" if positioning == "mocap" else (
            f"each with a {positioning} deck, no MoCap")
        _err.print(Text(f"3 virtual Crazyflies running the app on {', '.join(swarm.uris)}; "
                        f"{what}"))
        drones = [DroneSpec(n, u, n) for n, u in zip(swarm.names, swarm.uris, strict=True)]
        if positioning == "mocap":
            code = fly_mission(mission, drones, swarm.mocap_source(), "sitl (simulated MoCap)",
                               out_dir, live=live)
        else:
            code = fly_mission(mission, drones, None, None, out_dir, live=live)
        late = swarm.server.late_steps if swarm.server is not None else 0
        if late:
            # Dropped steps mean late poses and beacons: the flight differs from an idle
            # machine's, so its figures (time to balance first) differ between runs too.
            _err.print(Text(f"warning: the virtual drones fell behind wall-clock time ({late} "
                            "simulation steps dropped: the machine was busy); this run's "
                            "figures differ from an idle machine's"), soft_wrap=True)
        return code


def demo_command(maneuver_s: float = DEMO_MANEUVER_S, out: Path | None = None,
                 force: bool = False, positioning: str = "mocap") -> None:
    """Body of ``phasebal demo`` (see the main CLI): report into ``out`` or a fresh folder."""
    if positioning not in DEMO_POSITIONING:
        fail(f"--positioning {positioning}: use one of {', '.join(DEMO_POSITIONING)}")
    if out is None:
        out = Path(tempfile.mkdtemp(prefix=time.strftime(f"{DEMO_DIR}-%Y%m%d-%H%M%S-")))
    out_dir = claim_run_dir(out, "flight", demo_mission(maneuver_s, positioning), force)
    _err.print(Text(f"phasebal demo: the report goes to {out_dir}/"), soft_wrap=True)
    try:
        code = run_demo(out_dir, maneuver_s, positioning=positioning)
    except PreflightError as err:
        fail(f"the demo could not start: {err}")
    except KeyboardInterrupt:
        fail("interrupted before take-off", EXIT_INTERRUPTED)
    _out.print(Text(f"Demo report: {out_dir}/{SUMMARY_FILE} (plots next to it; "
                    f"phasebal report {out_dir} rebuilds it)"), soft_wrap=True)
    raise typer.Exit(code)
