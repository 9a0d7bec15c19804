"""The flight commands: ``phasebal fly``, ``report``, ``stop`` and ``flash``.

Registered on the main ``phasebal`` app by :func:`register`. Exit codes: 0
done; 1 a failure during the run (the flight was aborted in the air, every
drone landed, the report says why); 2 refused input (a user error or a
refusal before take-off, including a ``stop`` or ``flash`` that cannot reach
a drone: one line naming the cause, nothing flew); 130 interrupted (Ctrl-C
or SIGTERM, every drone landed).
"""

from __future__ import annotations

import signal
import time
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.text import Text

from ..drone_config import FlightConfigError
from ..mission import Mission, MissionError, load_mission
from ..mocap import MocapError, MocapSource, open_mocap
from ..run_summary import print_run_summary
from ..user_errors import claim_run_dir, fail
from .flash import FlashError, check_binary, emergency_stop, find_binary, flash, stale_sources
from .preflight import DroneSpec, PreflightError, check_geometry, resolve_drones, resolve_mocap
from .report import ReportError, failsafe_lines, make_report

EXIT_ABORTED = 1
EXIT_INTERRUPTED = 130

_out = Console(highlight=False)
_err = Console(stderr=True, highlight=False)


def _run_dir(out: Path | None, prefix: str, mission: Mission, force: bool = False) -> Path:
    """Claim ``out`` (default runs/PREFIX-YYYYmmdd-HHMMSS) for a flight of ``mission``."""
    path = out or Path.cwd() / "runs" / time.strftime(f"{prefix}-%Y%m%d-%H%M%S")
    return claim_run_dir(path, "flight", mission, force)


def print_report(summary: dict[str, Any], run_dir: Path) -> None:
    """The summary table (as ``phasebal sim``), the flight's outcome and failsafes."""
    if summary.get("analysis", True) is not None and "max_gap_error_final" in summary:
        print_run_summary(summary, run_dir)
    else:
        _out.print(Text(f"No analysis: {summary.get('note')}. Report written to {run_dir}/"))
    flight = summary.get("flight")
    if flight:
        _out.print(Text(f"Flight {flight['outcome']}: {flight['reason']}"), soft_wrap=True)
        for line in failsafe_lines(summary):
            _out.print(Text(f"failsafe - {line}"), soft_wrap=True)
        mocap = summary.get("mocap") or {}
        if "frame_rate_hz" in mocap:
            worst = max((b["longest_gap_s"] for b in mocap["bodies"].values()), default=0.0)
            _out.print(Text(f"MoCap: {mocap['frame_rate_hz']:.0f} Hz, longest body gap "
                            f"{1000 * worst:.0f} ms"))
        counters = summary.get("links", {}).get("counters", {})
        if counters:
            _out.print(Text("Links: " + ", ".join(
                f"{n} {c['law_samples_per_s']:.1f} samples/s, longest gap "
                f"{1000 * c['longest_log_gap_s']:.0f} ms" for n, c in counters.items())),
                soft_wrap=True)


def fly_mission(mission: Mission, drones: list[DroneSpec], mocap: MocapSource | None,
                mocap_spec: str | None,
                run_dir: Path, factory: Any = None, live: bool = True,
                on_phase: Any = None) -> int:
    """Fly, write the report, print it; returns the exit code (raises PreflightError)."""
    from .link import default_factory
    from .sequencer import Flight

    flight = Flight(mission, drones, mocap, mocap_spec, factory or default_factory(), run_dir,
                    console=_err, live=live, on_phase=on_phase)
    result = flight.run()
    try:
        summary = make_report(run_dir)
    except ReportError as err:
        _err.print(Text(f"warning: no report: {err}"))
        summary = {}
    print_report(summary, run_dir)
    if result.outcome == "completed":
        return 0
    return EXIT_INTERRUPTED if result.outcome == "interrupted" else EXIT_ABORTED


def _sigterm_as_interrupt() -> Any:
    """Make SIGTERM land the swarm like Ctrl-C; returns the previous handler (or None)."""

    def handler(signum, frame):
        raise KeyboardInterrupt

    try:
        return signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread: Ctrl-C handling is enough
        return None


def _with_swarm_arena(mission: Mission, swarm: Path | None) -> Mission:
    """The mission, with the swarm file's arena if it gives one and the mission none."""
    if swarm is None:
        return mission
    from ..mission import with_arena
    from ..swarmfile import SwarmFileError, load_swarm_arena

    try:
        arena = load_swarm_arena(swarm)
    except SwarmFileError as err:
        raise PreflightError(f"bad swarm file: {err}") from None
    if arena is None:
        return mission
    safety = mission.values["safety"]
    if safety["arena_min"] is not None:
        if (tuple(safety["arena_min"]), tuple(safety["arena_max"])) != arena:
            raise PreflightError(
                f"the mission's [safety] arena and the arena of the swarm file {swarm} differ: "
                "remove one of them (the mission's is used for real rooms, the swarm file's "
                "is written by phasebal sitl serve --write-swarm)")
        return mission
    _err.print(Text(f"arena from the swarm file {swarm}: {list(arena[0])} .. "
                    f"{list(arena[1])} m"), soft_wrap=True)
    return with_arena(mission, arena[0], arena[1], f"arena from the swarm file {swarm} "
                      "(added by phasebal fly)")


def fly(
    mission: Annotated[Path, typer.Argument(metavar="MISSION",
                                            help="Mission TOML (docs/MISSION.md).")],
    swarm: Annotated[Path | None, typer.Option(
        "--swarm", metavar="FILE", help="Crazyswarm2 crazyflies.yaml: enabled robots matched "
        "to the agents by name (default: uri and body of each [[agents]] table); its arena, "
        "if any, is used when the mission's [safety] has none.")] = None,
    mocap: Annotated[str | None, typer.Option(
        "--mocap", help="MoCap KIND:ADDRESS, e.g. qtm:192.168.1.10, vicon:HOST, "
        "mock:cf1(0,0,0,1,0,0,0) (default: the mission's [mocap]); not with "
        "positioning.system lighthouse or loco, which stream no poses.")] = None,
    out: Annotated[Path | None, typer.Option(
        "--out", metavar="DIR", help="Run directory (default runs/fly-YYYYmmdd-HHMMSS; "
        "refused if it holds another run).")] = None,
    live: Annotated[bool, typer.Option(
        "--live/--no-live", help="Live terminal view (only on a terminal).")] = True,
    force: Annotated[bool, typer.Option(
        "--force", help="If --out holds another run, clear it first.")] = False,
) -> None:
    """Fly MISSION with real (or virtual) Crazyflies: check, take off, maneuver, land, report."""
    try:
        m = _with_swarm_arena(load_mission(mission), swarm)
        system = m.values["positioning"]["system"]
        if system != "mocap" and mocap:
            raise PreflightError(
                f'--mocap {mocap}: the mission positions with "{system}" (positioning.system), '
                "which streams no poses: leave --mocap out, or fly the mission with "
                'positioning.system = "mocap"')
        drones = resolve_drones(m, swarm)
        spec = resolve_mocap(m, mocap) if system == "mocap" else None
        from .config import flight_plan

        check_geometry(m, flight_plan(m))
    except (MissionError, PreflightError, FlightConfigError) as err:
        fail(str(err))
    for note in m.notes:  # the same notes as sim's: what the mission's geometry means in flight
        _err.print(Text(f"note: {note}"), soft_wrap=True)
    run_dir = _run_dir(out, "fly", m, force)
    previous = _sigterm_as_interrupt()
    try:
        source = None
        try:
            if spec is not None:
                source = open_mocap(spec, expected=[d.body for d in drones])
        except MocapError as err:
            fail(f"{err} (nothing took off)")
        try:
            code = fly_mission(m, drones, source, spec, run_dir, live=live)
        except PreflightError as err:
            fail(f"refused before take-off: {err}")
        except KeyboardInterrupt:
            fail("interrupted before take-off; nothing flew", EXIT_INTERRUPTED)
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
    raise typer.Exit(code)


def report(run_dir: Annotated[Path, typer.Argument(
        metavar="RUN_DIR", help="A run directory of fly, sim or demo.")]) -> None:
    """Summary, plots, link and MoCap statistics of a flown (or simulated) run."""
    try:
        summary = make_report(run_dir)
    except ReportError as err:
        fail(str(err))
    print_report(summary, run_dir)


def _uris(mission: Path | None, swarm: Path | None, uri: list[str] | None,
          takes_mission: bool = True) -> list[str]:
    if uri:
        return list(uri)
    try:
        if swarm is not None and mission is None:
            from ..swarmfile import SwarmFileError, load_swarm_file

            try:
                return [m.uri for m in load_swarm_file(swarm)]
            except SwarmFileError as err:
                raise PreflightError(f"bad swarm file: {err}") from None
        if mission is not None:
            return [d.uri for d in resolve_drones(load_mission(mission), swarm)]
    except (MissionError, PreflightError) as err:
        fail(str(err))
    fail("name the drones: --uri URI (repeatable), --swarm crazyflies.yaml"
         + (", or a MISSION" if takes_mission else ""))


def stop(
    mission: Annotated[Path | None, typer.Argument(
        metavar="[MISSION]", help="Mission whose agents to stop.")] = None,
    swarm: Annotated[Path | None, typer.Option("--swarm", help="crazyflies.yaml.")] = None,
    uri: Annotated[list[str] | None, typer.Option("--uri", help="A drone URI (repeatable).")
                   ] = None,
) -> None:
    """Emergency stop: motors off NOW on every drone (they fall). Use Ctrl-C in fly to land."""
    uris = _uris(mission, swarm, uri)
    failed = emergency_stop(uris)
    sent = [u for u in uris if u not in failed]
    if sent:
        _out.print(Text(f"emergency stop sent to {', '.join(sent)}"))
    if failed:
        fail(f"could not open {', '.join(failed)}: is the radio plugged in (and not held by a "
             "running phasebal fly: stop that with Ctrl-C, which lands)?")


def flash_command(
    binary: Annotated[Path | None, typer.Argument(
        metavar="[BINARY]",
        help="cf2.bin or a release .zip (default: firmware/app_phasebal/build/cf2.bin, "
             "built by make -C firmware/app_phasebal).")] = None,
    uri: Annotated[list[str] | None, typer.Option("--uri", help="A drone URI (repeatable).")
                   ] = None,
    swarm: Annotated[Path | None, typer.Option("--swarm", help="crazyflies.yaml.")] = None,
) -> None:
    """Flash BINARY through cflib's bootloader to --uri drones or every enabled robot of --swarm."""
    try:
        binary = find_binary() if binary is None else binary
        check_binary(binary)
    except FlashError as err:
        fail(str(err))
    stale = stale_sources(binary)
    if stale:
        _err.print(Text(f"note: {binary} is older than {stale[0]}"
                        f"{f' and {len(stale) - 1} other source(s)' if len(stale) > 1 else ''}: "
                        "rebuild it if that change should fly"))
    uris = _uris(None, swarm, uri, takes_mission=False)
    try:
        flash(binary, uris, progress=lambda u, msg, pct: _err.print(Text(f"{u}: {pct:3d}% {msg}")))
    except FlashError as err:
        fail(str(err))
    _out.print(Text(f"flashed {binary} to {', '.join(uris)}"))


def register(app: typer.Typer) -> None:
    """Add fly, report, stop and flash to the main app."""
    app.command("fly")(fly)
    app.command("report")(report)
    app.command("stop")(stop)
    app.command("flash")(flash_command)
