"""``phasebal sitl serve MISSION.toml``: virtual Crazyflies running the app, for cflib.

One virtual Crazyflie per agent of the mission (or ``--count N``), drone i
on ``udp://HOST:(BASE_PORT + i)``, each running the app in the lock-step
swarm simulation; the drones' MoCap is streamed as a QTM RT server on
``HOST:MOCAP_PORT`` (read it with ``--mocap qtm:HOST:MOCAP_PORT``). It
prints the drones, the MoCap address, the arena of the virtual room, the
swarm file (``crazyflies.yaml`` with the drones' URIs and that arena) that
``phasebal fly MISSION --swarm FILE`` needs (``--write-swarm FILE`` writes
it) and the ``phasebal fly`` command line. It runs until SIGINT or SIGTERM
and exits 0. Bad input (a missing or invalid mission, a port in use, a count
out of range, an unwritable swarm file) prints one ``error:`` line and exits 2.
"""

from __future__ import annotations

import enum
import math
import shlex
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from ..user_errors import fail

if TYPE_CHECKING:
    from ..swarmfile import Arena

DEFAULT_MOCAP_PORT = 22223

sitl_app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    help="Virtual Crazyflies running the app (SITL) that cflib and cfclient connect to.",
)


class MocapMode(str, enum.Enum):
    """Who feeds the virtual drones' estimators with MoCap poses."""

    external = "external"
    internal = "internal"


@sitl_app.command("serve")
def serve_command(
    mission: Annotated[Path, typer.Argument(metavar="MISSION",
                                            help="Mission TOML file (docs/MISSION.md).")],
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
    write_swarm: Annotated[
        Path | None,
        typer.Option(
            "--write-swarm", metavar="FILE",
            help="Also write the swarm file (crazyflies.yaml: the drones' udp:// URIs, pads and "
            "the virtual room's arena) to FILE, for phasebal fly MISSION --swarm FILE.",
        ),
    ] = None,
) -> None:
    """Serve one virtual Crazyflie per agent of MISSION until SIGINT/SIGTERM."""
    from ..mission import MissionError, load_mission
    from ..swarmfile import swarm_yaml
    from .backend import SitlError
    from .qtm_rt_server import QtmRtServer, ServedBody
    from .server import PortInUseError, serve_forever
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
        fail(f"{exc} (--mocap-port {mocap_port}: pass --mocap-port PORT, or 0 for any free "
             "port)")
    swarm.add_frame_listener(qtm.publish)

    arena = virtual_arena(swarm, loaded)
    uris = [f"udp://{host}:{base_port + i}" for i in range(n)]
    text = swarm_yaml(
        [(name, uri, (px, py, 0.0)) for name, uri, (px, py) in
         zip(swarm.names, uris, swarm.world.pads, strict=True)],
        arena,
        comment=f"Virtual Crazyflies of: phasebal sitl serve {mission}\n"
        "arena: the virtual room (m, world frame), used by phasebal fly when the mission "
        "has none")
    if write_swarm is not None:
        try:
            write_swarm.write_text(text, encoding="utf-8")
        except OSError as exc:
            qtm.stop()
            swarm.close()
            fail(f"cannot write the swarm file {write_swarm}: {exc.strerror or exc}. "
                 "Choose another --write-swarm FILE")
    swarm_arg = str(write_swarm) if write_swarm is not None else "crazyflies.yaml"
    mocap_arg = (f"qtm:{qtm.host}" if qtm.port == DEFAULT_MOCAP_PORT else f"qtm:{qtm.address}")

    def ready(server) -> None:
        for name, uri in zip(swarm.names, server.uris, strict=True):
            print(f"{name} {uri}")
        print(f"mocap qtm:{qtm.address} (QTM RT, bodies {' '.join(swarm.names)}; "
              f"estimators fed {mocap.value}ly)")
        print(f"arena {list(arena[0])} .. {list(arena[1])} m (the virtual room)")
        if write_swarm is not None:
            print(f"swarm file written to {write_swarm}")
        else:
            print("swarm file (save it as crazyflies.yaml, or pass --write-swarm FILE):")
            print("\n".join(f"  {line}" for line in text.splitlines()))
        print(f"fly: phasebal fly {shlex.quote(str(mission))} --swarm {shlex.quote(swarm_arg)} "
              f"--mocap {mocap_arg}")
        print("serving; stop with Ctrl-C (SIGINT) or SIGTERM", flush=True)

    try:
        serve_forever(swarm.backends, base_port, host, clock=swarm.clock,
                      step_s=step_ms / 1000.0, on_ready=ready)
    except PortInUseError as exc:
        fail(f"{exc} (--base-port {base_port}: pass --base-port PORT; drone i uses PORT + i)")
    except SitlError as exc:
        fail(str(exc))
    finally:
        qtm.stop()
        swarm.close()
    print("stopped", flush=True)


def virtual_arena(swarm, mission) -> Arena:
    """The virtual room: the swarm simulation's arena (curve, tube, starts and pads, with
    margins), high enough for the mission's flight height, rounded out to 0.1 m."""
    lo, hi = swarm.world.arena_min, swarm.world.arena_max
    height = mission.values["flight"]["height_m"]
    top = max(hi[2], height + 1.0)

    def down(v: float) -> float:
        return math.floor(10 * v) / 10

    def up(v: float) -> float:
        return math.ceil(10 * v) / 10

    return ((down(lo[0]), down(lo[1]), down(lo[2])), (up(hi[0]), up(hi[1]), up(top)))
