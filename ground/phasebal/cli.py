"""The ``phasebal`` command: simulate a mission and report on it.

``phasebal sim MISSION.toml --out DIR`` flies the mission's agents in the
simulator and writes DIR/telemetry.csv, DIR/summary.json and the plots:
``--stack law`` (the default) runs the bare C law on unicycles, ``--stack
app`` the whole Crazyflie app in the host swarm simulation (take-off from
scattered pads, go-to-start, maneuver, landing; telemetry gains a ``state``
column and the analysis covers the RUN state); ``phasebal sim --paper
circle`` runs a packaged paper mission. ``phasebal fly``, ``report``,
``stop`` and ``flash`` are the ground station (:mod:`phasebal.flight`);
``phasebal demo`` is the whole system: 3 virtual Crazyflies running the app,
flown through cflib with simulated MoCap, and the report.
Exit codes, the same for every command: 0 done; 1 a failure during a run
(a flight aborted in the air, every drone landed); 2 refused input (a bad
mission, option or file, an unwritable or foreign run directory, a check
before take-off: one ``error:`` line per problem naming the cause and the
fix, nothing flew); 130 interrupted (Ctrl-C or SIGTERM, every drone landed).
"""

from __future__ import annotations

import enum
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn
from rich.text import Text
from typer.core import TyperGroup

from .core import CoreError
from .mission import Mission, MissionError, load_mission
from .missions import paper_mission
from .run_dir import TELEMETRY_FILE
from .run_report import write_report, write_summary
from .run_summary import print_run_summary
from .sim import simulate
from .sitl.cli import sitl_app
from .telemetry import (
    BASE_COLUMNS,
    Telemetry,
    TelemetryError,
    telemetry_from_sim,
    write_telemetry_csv,
)
from .user_errors import EXIT_INTERRUPTED, EXIT_RUN_FAILED, claim_run_dir, fail


class Stack(str, enum.Enum):
    """What ``phasebal sim`` puts in the loop."""

    law = "law"
    app = "app"

#: Runs of more agent-steps than this show a progress bar (smaller ones finish in well under 1 s).
PROGRESS_MIN_AGENT_STEPS = 300_000

class _Commands(TyperGroup):
    """The command group: Ctrl-C or SIGTERM during any command is exit code 130.

    Click would print "Aborted!" and exit 1; ``fly`` lands everyone before it
    gets here, and ``sitl serve`` handles both signals itself (it exits 0).
    """

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            fail("interrupted", EXIT_INTERRUPTED)


app = typer.Typer(
    cls=_Commands,
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_show_locals=False,
    # Plain help: rich markup would eat the literal brackets of [[agents]] and [mocap].
    rich_markup_mode=None,
    help="Phase-balanced Crazyflie formations on closed curves: simulate, fly and report. "
    "Exit codes: 0 done, 1 failure during a run, 2 refused input, 130 interrupted.",
)
app.add_typer(sitl_app, name="sitl")
_out = Console(highlight=False)
_err = Console(stderr=True, highlight=False)


def version_text() -> str:
    """What ``phasebal --version`` prints: package, protocol and firmware versions."""
    from . import FIRMWARE_TAG, __version__
    from .protocol import PROTOCOL_VERSION

    return (f"phasebal {__version__} (wire protocol v{PROTOCOL_VERSION}, "
            f"checked against crazyflie-firmware {FIRMWARE_TAG})")


def _show_version(value: bool) -> None:
    if value:
        _out.print(Text(version_text()))
        raise typer.Exit(0)


@app.callback()
def main(
    version: Annotated[bool, typer.Option(
        "--version", callback=_show_version, is_eager=True,
        help="Print the package version, the wire protocol version and the firmware tag "
        "it was checked against, and exit.")] = False,
) -> None:
    """Phase-balanced Crazyflie formations on closed curves: simulate, fly and report."""
    _sigterm_interrupts()


def _sigterm_interrupts() -> None:
    """SIGTERM stops a command as Ctrl-C does (exit 130, drones landed by ``fly``)."""
    import signal

    def interrupt(signum, frame):
        raise KeyboardInterrupt

    try:
        signal.signal(signal.SIGTERM, interrupt)
    except ValueError:  # not the main thread (tests invoking the app in a thread)
        pass


def run_sim(mission: Mission, out_dir: Path, show_progress: bool = True) -> dict[str, Any]:
    """Simulate ``mission`` and write telemetry.csv, summary.json and the plots into ``out_dir``.

    ``out_dir`` must exist and be writable. Returns the summary.
    """
    steps = int(round(mission.sim.duration_s * mission.law.rate_hz)) + 1
    sim_args: dict[str, Any] = dict(
        config=mission.law,
        agents=mission.agents,
        duration_s=mission.sim.duration_s,
        pose_noise=mission.sim.pose_noise,
        seed=mission.sim.seed,
        latency_s=mission.sim.latency_s,
    )
    if show_progress and steps * len(mission.agents) > PROGRESS_MIN_AGENT_STEPS:
        columns = (TextColumn("simulating"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"),
                   TimeRemainingColumn())
        with Progress(*columns, console=_err, transient=True) as bar:
            task = bar.add_task("sim", total=steps)
            result = simulate(**sim_args, progress=lambda done, _: bar.update(task, completed=done))
    else:
        result = simulate(**sim_args)
    telemetry = telemetry_from_sim(result)
    write_telemetry_csv(telemetry, out_dir / TELEMETRY_FILE)
    return write_report(telemetry, mission, out_dir)


def run_app_sim(mission: Mission, out_dir: Path, show_progress: bool = True) -> dict[str, Any]:
    """Fly ``mission`` with the Crazyflie app in the loop and report on its RUN state.

    telemetry.csv holds every row of the flight (take-off to landing) with the
    onboard ``state`` and the height ``z``; the summary and plots cover the
    rows in RUN, where the law flies.
    """
    import numpy as np

    from .drone_config import flight_limits, maneuver_s
    from .swarm import AppSettings, run_app_mission

    settings = AppSettings(flight_limits(mission))
    run_s = maneuver_s(mission)
    if show_progress:
        bar_columns = (TextColumn("flying"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"))
        with Progress(*bar_columns, console=_err, transient=True) as bar:
            task = bar.add_task("app", total=1)
            result = run_app_mission(
                mission,
                settings=settings,
                run_s=run_s,
                progress=lambda done, total: bar.update(task, completed=done, total=total),
            )
    else:
        result = run_app_mission(mission, settings=settings, run_s=run_s)
    names = [*BASE_COLUMNS, "z", "state"]
    columns = {name: np.array([row[name] for row in result.rows]) for name in names}
    write_telemetry_csv(Telemetry(columns), out_dir / TELEMETRY_FILE)
    in_run = columns["state"] == "RUN"
    if not np.any(in_run):
        raise TelemetryError(f"the swarm never reached RUN; ground events: {result.events[-6:]}")
    summary = write_report(Telemetry({k: v[in_run] for k, v in columns.items()}), mission, out_dir)
    summary["stack"] = "app"
    summary["heading_mode"] = settings.limits.heading_mode
    summary["ground_events"] = [list(event) for event in result.events]
    write_summary(summary, out_dir)
    return summary


def _run(mission_loader, out_dir: Path, stack: Stack = Stack.law, force: bool = False) -> None:
    from .drone_config import FlightConfigError, check_app_rate

    try:
        mission = mission_loader()
        if stack is Stack.app:
            check_app_rate(mission)
    except MissionError as exc:
        fail(f"{exc}")
    for note in mission.notes:
        _err.print(Text(f"note: {note}"), soft_wrap=True)
    claim_run_dir(out_dir, "sim", mission, force)
    try:
        summary = run_sim(mission, out_dir) if stack is Stack.law else run_app_sim(mission, out_dir)
    except CoreError as exc:
        fail(f"the C core refused the mission: {exc}")
    except FlightConfigError as exc:  # a key the app cannot fly, named
        fail(f"{exc}")
    except OSError as exc:
        fail(f"cannot write the run into {out_dir}: {exc}", EXIT_RUN_FAILED)
    except TelemetryError as exc:
        fail(f"the run did not complete: {exc}", EXIT_RUN_FAILED)
    print_run_summary(summary, out_dir)


class Paper(str, enum.Enum):
    """The paper's experiments, shipped in the package."""

    circle = "circle"
    ellipse = "ellipse"


@app.command()
def sim(
    out: Annotated[
        Path, typer.Option("--out", metavar="DIR", help="Run directory to write (created if "
                           "missing; refused if it holds another run).")
    ],
    mission: Annotated[
        Path | None, typer.Argument(metavar="[MISSION]",
                                    help="Mission TOML file (docs/MISSION.md).")
    ] = None,
    stack: Annotated[
        Stack,
        typer.Option(
            "--stack",
            help="law: the bare C law on unicycles; app: the whole Crazyflie app in the "
            "loop (take-off, go-to-start, maneuver, landing) with a state column.",
        ),
    ] = Stack.law,
    paper: Annotated[
        Paper | None,
        typer.Option("--paper", help="Simulate a packaged paper mission instead of MISSION "
                     "(the bare law only: phasebal sim --paper circle --out DIR)."),
    ] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="If --out holds another run, clear it first.")] = False,
) -> None:
    """Simulate MISSION and write telemetry.csv, summary.json and plots into --out."""
    if mission is not None and paper is None:
        path = mission
        _run(lambda: load_mission(path), out, stack, force)
    elif paper is not None and mission is None:
        name = paper.value
        _run(lambda: paper_mission(name), out, stack, force)
    else:
        fail("give either a MISSION file or --paper circle|ellipse (not both)")


@app.command()
def demo(
    out: Annotated[Path | None, typer.Option(
        "--out", metavar="DIR", help="Run directory to write (default: a fresh dated folder "
        "in the system's temporary directory, printed).")] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="If --out holds another run, clear it first.")] = False,
    maneuver_s: Annotated[float, typer.Option("--maneuver-s", hidden=True, min=1.0)] = 35.0,
    positioning: Annotated[str, typer.Option(
        "--positioning", metavar="SYSTEM", help="mocap (simulated MoCap streamed over the "
        "radio), lighthouse or loco (each virtual drone carries that deck and positions "
        "itself; nothing streams poses).")] = "mocap",
) -> None:
    """The whole system, no hardware: 3 virtual Crazyflies fly the paper's circle through cflib.

    Starts virtual Crazyflies running the app, flies them as `phasebal fly`
    would (take-off, go-to-start, a 35 s maneuver, landing) with simulated
    MoCap or, with --positioning lighthouse / loco, with the drones' own
    positioning, writes the report into --out (default: a fresh folder in the
    temporary directory) and prints where it is.
    """
    from .demo import demo_command

    demo_command(maneuver_s, out, force, positioning)


def _register_ground_station() -> None:
    from .flight.cli import register

    register(app)


_register_ground_station()


if __name__ == "__main__":
    app()
