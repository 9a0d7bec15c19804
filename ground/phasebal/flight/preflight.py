"""Everything checked before a single motor spins; each refusal names its cause and fix.

- the swarm: the mission's ``[[agents]]`` (``uri``, ``body``) or a Crazyswarm2
  ``crazyflies.yaml`` matched to the agents by name;
- the MoCap source (``--mocap`` or the mission's ``[mocap]``);
- geometry: the curve with its tube (delta) and every start inside the arena
  box, the flight height inside its z range, every agent's initial |e| < delta;
- per drone, once connected: battery above ``battery_min_v``, its MoCap body
  tracked, the estimate converged to the MoCap pose, standing inside the arena.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..mission import Mission
from ..swarmfile import SwarmFileError, check_uri, load_swarm_file
from .config import FlightPlan


class PreflightError(RuntimeError):
    """The flight is refused before take-off; the message names the cause and the fix."""


@dataclass(frozen=True)
class DroneSpec:
    """One drone of the flight: agent name, cflib URI, MoCap body, battery warning (V)."""

    name: str
    uri: str
    body: str
    voltage_warning: float | None = None

    @property
    def radio(self) -> str:
        """The radio the drone shares (``radio://0``), or its own URI for other links."""
        if self.uri.startswith("radio://"):
            return "radio://" + self.uri[len("radio://"):].split("/", 1)[0]
        return self.uri


def resolve_drones(mission: Mission, swarm_file: Path | None = None) -> list[DroneSpec]:
    """The drones in swarm (agent) order, from the mission or from ``swarm_file``."""
    rows = mission.values["agents"]
    if swarm_file is None:
        missing = [f"agents[{i}] ({r['name']})" for i, r in enumerate(rows) if not r["uri"]]
        if missing:
            raise PreflightError(
                f"{', '.join(missing)} {'has' if len(missing) == 1 else 'have'} no uri: give "
                "each [[agents]] table uri = \"radio://0/80/2M/E7E7E7E701\" (and body = its "
                "MoCap rigid body, default the agent name), or pass --swarm crazyflies.yaml")
        drones = []
        for i, r in enumerate(rows):
            problem = check_uri(r["uri"])
            if problem:
                raise PreflightError(f"agents[{i}].uri {r['uri']!r} is malformed: {problem}")
            drones.append(DroneSpec(r["name"], r["uri"], r["body"] or r["name"]))
        return drones
    try:
        members = load_swarm_file(swarm_file)
    except SwarmFileError as err:
        raise PreflightError(f"bad swarm file: {err}") from None
    by_name = {m.name: m for m in members}
    agents = [r["name"] for r in rows]
    absent = [a for a in agents if a not in by_name]
    extra = [m.name for m in members if m.name not in agents]
    if absent or extra:
        parts = []
        if absent:
            parts.append(f"the mission's agents {', '.join(absent)} are not enabled robots there")
        if extra:
            parts.append(f"its enabled robots {', '.join(extra)} are not agents of the mission")
        raise PreflightError(
            f"swarm file {swarm_file} does not match the mission: {'; '.join(parts)}. Robots "
            "and agents are matched by name: rename the agents (or robots), or set "
            "'enabled: false' on the robots that stay on the ground")
    drones = []
    for r in rows:
        m = by_name[r["name"]]
        drones.append(DroneSpec(m.name, m.uri, r["body"] or m.body_name, m.voltage_warning))
    return drones


def resolve_mocap(mission: Mission, cli_spec: str | None) -> str:
    """The MoCap ``KIND:ADDRESS``: ``--mocap`` if given, else the mission's [mocap]."""
    if cli_spec:
        return cli_spec
    m = mission.values["mocap"]
    if m["kind"] is None:
        raise PreflightError(
            "no MoCap source: pass --mocap KIND:ADDRESS (e.g. --mocap qtm:192.168.1.10) or add "
            "[mocap] kind = \"qtm\" and address = \"192.168.1.10\" to the mission")
    return f"{m['kind']}:{m['address']}"


def curve_points(mission: Mission, n: int = 720) -> np.ndarray:
    """Points (n, 2) of the mission's curve, world frame (m)."""
    c = mission.curve
    t = np.linspace(0.0, 2 * math.pi, n, endpoint=False)
    px, py = c.a * np.cos(t), c.b * np.sin(t)
    cr, sr = math.cos(c.rotation), math.sin(c.rotation)
    return np.column_stack([c.center[0] + cr * px - sr * py, c.center[1] + sr * px + cr * py])


def check_geometry(mission: Mission, plan: FlightPlan) -> None:
    """Curve + tube, starts and height inside the arena; initial |e| < delta."""
    if plan.limits.arena_min is None or plan.limits.arena_max is None:
        raise PreflightError(
            "the mission has no arena box: add [safety] arena_min = [x, y, z] and arena_max = "
            "[x, y, z] (m, world frame) around the space the drones may use")
    lo, hi = plan.limits.arena_min, plan.limits.arena_max
    delta = mission.law.delta
    pts = curve_points(mission)
    box_lo = pts.min(axis=0) - delta
    box_hi = pts.max(axis=0) + delta
    for k, axis in enumerate("xy"):
        if box_lo[k] < lo[k] or box_hi[k] > hi[k]:
            raise PreflightError(
                f"the curve with its tube (delta = {delta:g} m) spans {axis} = "
                f"{box_lo[k]:.2f}..{box_hi[k]:.2f} m, outside the arena's {lo[k]:g}..{hi[k]:g} "
                f"m: enlarge safety.arena_min/arena_max, or move or shrink the curve")
    for agent in mission.agents:
        if not (lo[0] <= agent.x <= hi[0] and lo[1] <= agent.y <= hi[1]):
            raise PreflightError(f'agent "{agent.name}" starts at ({agent.x:g}, {agent.y:g}) m, '
                                 "outside the arena box: move it or enlarge the arena")
    if not lo[2] < plan.limits.height < hi[2]:
        raise PreflightError(f"flight.height_m = {plan.limits.height:g} m is outside the arena's z "
                             f"range {lo[2]:g}..{hi[2]:g} m")
    for agent, e in zip(mission.agents, mission.initial_e, strict=True):
        if not e < delta:
            raise PreflightError(f'agent "{agent.name}" starts |e| = {e:.3f} m from its contact '
                                 f"point, not less than law.delta = {delta:g} m")


def check_battery(voltages: Mapping[str, float], plan: FlightPlan,
                  warnings: Mapping[str, float | None] | None = None) -> list[str]:
    """Refuse a drone below ``battery_min_v``; returns notes for those below their warning."""
    low = {n: v for n, v in voltages.items() if not v >= plan.limits.battery_min_v}
    if low:
        detail = ", ".join(f"{n} {v:.2f} V" for n, v in low.items())
        raise PreflightError(f"battery too low to take off: {detail} (safety.battery_min_v = "
                             f"{plan.limits.battery_min_v:g} V): charge or swap the batteries")
    notes = []
    for name, v in voltages.items():
        warn = (warnings or {}).get(name)
        if warn is not None and v < warn:
            notes.append(f"{name}: battery {v:.2f} V is below its warning level {warn:g} V")
    return notes


def check_standing(positions: Mapping[str, tuple[float, float, float]], plan: FlightPlan) -> None:
    """Refuse a drone that stands outside the arena box (m)."""
    lo, hi = plan.limits.arena_min, plan.limits.arena_max
    assert lo is not None and hi is not None
    out = [f"{n} at ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f}) m" for n, p in positions.items()
           if not all(lo[k] <= p[k] <= hi[k] for k in range(3))]
    if out:
        raise PreflightError(f"outside the arena box: {', '.join(out)}: place the drones inside "
                             "it (or check the MoCap frame and the arena corners)")


def check_converged(estimates: Mapping[str, tuple[float, float, float]],
                    mocap: Mapping[str, tuple[float, float, float]],
                    tolerance_m: float = 0.1) -> list[str]:
    """Names whose estimate is farther than ``tolerance_m`` from their MoCap position."""
    bad = []
    for name, est in estimates.items():
        ref = mocap.get(name)
        if ref is None or math.dist(est, ref) > tolerance_m:
            bad.append(name)
    return bad


def describe_far(names: Iterable[str], estimates, mocap) -> str:
    """Message part listing estimate vs MoCap of the drones that did not converge."""
    parts = []
    for n in names:
        e, m = estimates.get(n), mocap.get(n)
        parts.append(f"{n} estimate {tuple(round(v, 2) for v in e) if e else None} vs MoCap "
                     f"{tuple(round(v, 2) for v in m) if m else None}")
    return "; ".join(parts)
