"""``phasebal sitl serve MISSION.toml``: virtual Crazyflies running the app, for cflib.

One virtual Crazyflie per agent of the mission (or ``--count N``), drone i
on ``udp://HOST:(BASE_PORT + i)``, each running the app in the lock-step
swarm simulation; the drones' MoCap is streamed as a QTM RT server on
``HOST:MOCAP_PORT`` (read it with ``--mocap qtm:HOST:MOCAP_PORT``). It runs
until SIGINT or SIGTERM and exits 0. Bad input (a missing or invalid
mission, a port in use, a count out of range) prints one ``error:`` line and
exits 2.
"""

from __future__ import annotations

import enum
from pathlib import Path
from typing import Annotated

import typer

from ..user_errors import fail

DEFAULT_MOCAP_PORT = 22223

sitl_app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="Virtual Crazyflies running the app (SITL) that cflib and cfclient connect to.",
)


class MocapMode(str, enum.Enum):
    """Who feeds the virtual drones' estimators with MoCap poses."""

    external = "external"
    internal = "internal"


@sitl_app.command("serve")
def serve_command(
    mission: Annotated[Path, typer.Argument(help="Mission TOML file (docs/MISSION.md).")],
    count: Annotated[
        int | None, typer.Option("--count", help="Number of drones (default: one per agent).")
    ] = None,
    base_port: Annotated[
        int, typer.Option("--base-port", help="UDP port of drone 0; drone i is on base + i.")
    ] = 19850,
    host: Annotated[
        str, typer.Option("--host", help="Address to listen on (loopback by default).")
    ] = "127.0.0.1",
    mocap_port: Annotated[
        int, typer.Option("--mocap-port", help="TCP port of the QTM RT MoCap stream (0: any).")
    ] = DEFAULT_MOCAP_PORT,
    step_ms: Annotated[
        int, typer.Option("--step-ms", help="Simulation step (ms, 1..100) at wall-clock rate.")
    ] = 10,
    mocap: Annotated[
        MocapMode,
        typer.Option(
            "--mocap",
            help="external: estimators get only the poses sent over CRTP (send_extpose), as on "
            "hardware; internal: the simulation also injects its MoCap itself.",
        ),
    ] = MocapMode.external,
) -> None:
    """Serve one virtual Crazyflie per agent of MISSION until SIGINT/SIGTERM."""
    from ..mission import MissionError, load_mission
    from .backend import SitlError
    from .qtm_rt_server import QtmRtServer, ServedBody
    from .server import serve_forever
    from .virtual_swarm import MAX_DRONES, VirtualSwarm

    try:
        loaded = load_mission(mission)
    except MissionError as exc:
        fail(str(exc))
    n = len(loaded.agents) if count is None else count
    if not 1 <= n <= MAX_DRONES:
        fail(f"--count must be 1..{MAX_DRONES}, not {n}")
    if not 1 <= base_port <= 65535 - n + 1:
        fail(f"--base-port {base_port} leaves no room for {n} drones (ports 1..65535)")
    if not 0 <= mocap_port <= 65535:
        fail(f"--mocap-port must be 0..65535, not {mocap_port}")
    if not 1 <= step_ms <= 100:
        fail(f"--step-ms must be 1..100, not {step_ms}")

    try:
        swarm = VirtualSwarm(loaded, n, mocap=mocap.value)
    except (ImportError, SitlError, ValueError) as exc:
        fail(f"cannot start the swarm simulation: {exc}")
    try:
        qtm = QtmRtServer([ServedBody(name, None) for name in swarm.names], rate_hz=None,
                          host=host, port=mocap_port)
        qtm.start()
    except SitlError as exc:
        swarm.close()
        fail(str(exc))
    swarm.add_frame_listener(qtm.publish)

    def ready(server) -> None:
        for name, uri in zip(swarm.names, server.uris, strict=True):
            print(f"{name} {uri}")
        print(f"mocap qtm:{qtm.address} (QTM RT, bodies {' '.join(swarm.names)}; "
              f"estimators fed {mocap.value}ly)")
        print("serving; stop with Ctrl-C (SIGINT) or SIGTERM", flush=True)

    try:
        serve_forever(swarm.backends, base_port, host, clock=swarm.clock,
                      step_s=step_ms / 1000.0, on_ready=ready)
    except SitlError as exc:
        fail(str(exc))
    finally:
        qtm.stop()
        swarm.close()
    print("stopped", flush=True)
