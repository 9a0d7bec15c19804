"""Mission files: load, validate and explain a mission TOML (docs/MISSION.md).

A mission fixes the curve, the law, the simulation settings and the agents'
initial states. The schema is a table (:data:`SCHEMA`): each section lists
its keys with their kind, unit, default and meaning, and the loader, the
error messages and the key reference in docs/MISSION.md all come from that
one table. Adding a section (``[flight]``, ``[safety]``, ...) means adding a
:class:`Section` to :data:`SCHEMA`; its checked values are then in
:attr:`Mission.values` under the section's name.

Rules: unknown keys, missing keys and wrong types are errors; only the keys
that have a documented default may be left out, and the defaults used are
recorded in :attr:`Mission.defaults_applied`. The C core checks the values
(:class:`~phasebal.core.ConfigError`); its field names are mapped back to the
mission's keys. Every error is a :class:`MissionError` naming the key.

Units in the file: m, m/s, rad/s, Hz, s, and degrees for angles (keys ending
in ``_deg``); the loaded objects are in radians.
"""

from __future__ import annotations

import difflib
import hashlib
import math
import re
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .core import (
    CURVE_KINDS,
    DIRECTIONS,
    LATENCY_MAX_S,
    MAX_HARMONICS,
    STATUS_RATE_LOW,
    STATUS_SPEED_LATENCY,
    ConfigError,
    Curve,
    CurveSpec,
    Law,
    LawConfig,
    law_limits,
    tube_allowance,
)
from .mocap import KINDS as MOCAP_KINDS
from .mocap.streaming import RADIO_CAPACITY_PPS
from .protocol import HeadingMode, wire
from .sim import AgentStart

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib


class MissionError(Exception):
    """A mission file the loader refused.

    ``key`` is the offending mission key (``law.delta``,
    ``agents[2].heading_deg``), or ``None`` for a file-level problem; the
    message says what is wrong and what would fix it. A mission with several
    problems raises one error holding them all in ``problems`` (one-problem
    errors, in the order the loader checks them): ``key`` and ``reason`` are
    the first one's, and the message has one line per problem.
    """

    def __init__(self, key: str | None, message: str, source: str | None = None,
                 problems: tuple[MissionError, ...] = ()):
        self.key = key
        self.reason = message
        self.source = source
        self.problems: tuple[MissionError, ...] = tuple(problems) or (self,)
        super().__init__("\n".join(p.line(source) for p in self.problems))

    def line(self, source: str | None = None) -> str:
        """This problem as one line: ``source: key: reason``."""
        where = f"{source}: " if source else ""
        return f"{where}{self.key}: {self.reason}" if self.key else f"{where}{self.reason}"

    def at(self, source: str) -> MissionError:
        """The same problems, reported in the file ``source``."""
        first = self.problems[0]
        return MissionError(first.key, first.reason, source, tuple(
            MissionError(p.key, p.reason, source) for p in self.problems))


class _Problems:
    """Collects a mission's problems so the loader reports all of them at once.

    ``add(key, message)`` records one; a second problem for a key already
    reported is dropped (the first is the cause, later checks of the same key
    would only repeat it). ``refused(key)`` tells a later check that its input
    was refused, so it skips instead of reporting a consequence.
    """

    def __init__(self) -> None:
        self.errors: list[MissionError] = []

    def add(self, key: str | None, message: str) -> None:
        if key is not None and self.refused(key):
            return
        self.errors.append(MissionError(key, message))

    def refused(self, key: str) -> bool:
        return key in self.refused_keys()

    def refused_keys(self) -> set[str | None]:
        return {e.key for e in self.errors}

    def __bool__(self) -> bool:
        return bool(self.errors)

    def raise_if_any(self) -> None:
        if self.errors:
            raise self.combine(self.errors)

    @staticmethod
    def combine(errors: list[MissionError]) -> MissionError:
        first = errors[0]
        return MissionError(first.key, first.reason, None, tuple(errors))


# --- value kinds ------------------------------------------------------------------------------


class _WrongValue(Exception):
    """Raised by a value kind's parser; the loader adds the key."""


@dataclass(frozen=True)
class ValueKind:
    """What a key accepts: a description for messages and docs, and a parser."""

    describe: str
    example: str
    parse: Callable[[Any], Any]


def _toml_repr(value: Any) -> str:
    if isinstance(value, str):
        return f'the string "{value}"'
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    return f"{type(value).__name__} {value!r}"


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _WrongValue(f"got {_toml_repr(value)}")
    if not math.isfinite(value):
        raise _WrongValue(f"got {value!r}; it must be finite")
    return float(value)


def _integer(value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise _WrongValue(f"got {_toml_repr(value)}")
    return int(value)


def _boolean(value: Any) -> bool:
    if not isinstance(value, bool):
        raise _WrongValue(f"got {_toml_repr(value)}")
    return value


def _point(value: Any) -> tuple[float, float]:
    if not isinstance(value, list) or len(value) != 2:
        raise _WrongValue(f"got {_toml_repr(value)}")
    return (_number(value[0]), _number(value[1]))


def _point3(value: Any) -> tuple[float, float, float]:
    if not isinstance(value, list) or len(value) != 3:
        raise _WrongValue(f"got {_toml_repr(value)}")
    return (_number(value[0]), _number(value[1]), _number(value[2]))


def _harmonics(value: Any) -> int | str:
    if value == "splay":
        return "splay"
    if isinstance(value, int) and not isinstance(value, bool):
        return int(value)
    raise _WrongValue(f"got {_toml_repr(value)}")


def _choice(*choices: str) -> ValueKind:
    def parse(value: Any) -> str:
        if value not in choices:
            raise _WrongValue(f"got {_toml_repr(value)}")
        return value

    return ValueKind(" or ".join(f'"{c}"' for c in choices), f'"{choices[0]}"', parse)


_NAME_RE = re.compile(r"[A-Za-z0-9_.-]{1,32}")


def _name(value: Any) -> str:
    if not isinstance(value, str) or not _NAME_RE.fullmatch(value):
        raise _WrongValue(f"got {_toml_repr(value)}")
    return value


def _text(value: Any) -> str:
    if not isinstance(value, str) or not value:
        raise _WrongValue(f"got {_toml_repr(value)}")
    return value


def _non_negative(parse: Callable[[Any], Any]) -> Callable[[Any], Any]:
    def checked(value: Any) -> Any:
        out = parse(value)
        if out < 0:
            raise _WrongValue(f"got {value!r}")
        return out

    return checked


def _positive(parse: Callable[[Any], Any]) -> Callable[[Any], Any]:
    def checked(value: Any) -> Any:
        out = parse(value)
        if out <= 0:
            raise _WrongValue(f"got {value!r}")
        return out

    return checked


def _decimals(bounds: tuple[float, float]) -> tuple[float, float]:
    """Float32 bounds as the decimals they round from (0.1 for 0.10000000149)."""
    return (float(f"{bounds[0]:.7g}"), float(f"{bounds[1]:.7g}"))


def _within(parse: Callable[[Any], Any], lo: float, hi: float) -> Callable[[Any], Any]:
    def checked(value: Any) -> Any:
        out = parse(value)
        if not lo <= out <= hi:
            raise _WrongValue(f"got {value!r}")
        return out

    return checked


def _between(lo: float, hi: float) -> ValueKind:
    return ValueKind(f"a number {lo}..{hi}", f"{lo}", _within(_number, lo, hi))


def _integer_between(lo: int, hi: int) -> ValueKind:
    return ValueKind(f"an integer {lo}..{hi}", f"{lo}", _within(_integer, lo, hi))


NUMBER = ValueKind("a number", "1.0", _number)
POSITIVE = ValueKind("a number > 0", "60", _positive(_number))
NON_NEGATIVE = ValueKind("a number >= 0", "0.0", _non_negative(_number))
SEED = ValueKind("an integer >= 0", "0", _non_negative(_integer))
BOOLEAN = ValueKind("true or false", "true", _boolean)
POINT = ValueKind("a list of two numbers [x, y]", "[0.0, 0.0]", _point)
POINT3 = ValueKind("a list of three numbers [x, y, z]", "[-2.0, -2.0, 0.0]", _point3)
HARMONICS = ValueKind(f'"splay" or an integer 0..{MAX_HARMONICS}', '"splay"', _harmonics)
NAME = ValueKind(
    "a name of 1 to 32 letters, digits, '_', '.' or '-'", '"cf1"', _name
)
TEXT = ValueKind("a non-empty string", '"radio://0/80/2M/E7E7E7E701"', _text)


# --- the schema -------------------------------------------------------------------------------

#: Marks a key that has no default: the mission must give it.
REQUIRED = object()


@dataclass(frozen=True)
class Key:
    """One mission key: name, kind, unit, meaning, default (or :data:`REQUIRED`).

    ``labels_only`` marks a key that names things without changing behaviour
    (a radio URI): its default is not listed in ``Mission.defaults_applied``.
    ``only_when = (sibling, value)`` makes the key belong to the section only
    when the sibling key (read before it) has that value (or one of them, for a
    tuple of values): required then if it has no default, and an error otherwise.
    """

    name: str
    kind: ValueKind
    unit: str
    doc: str
    default: Any = REQUIRED
    only_when: tuple[str, Any] | None = None
    example: str | None = None
    labels_only: bool = False

    @property
    def required(self) -> bool:
        """True if the mission must give this key."""
        return self.default is REQUIRED


@dataclass(frozen=True)
class Section:
    """A mission table (``[name]``), or an array of tables (``[[name]]``) if ``array``."""

    name: str
    doc: str
    keys: tuple[Key, ...]
    array: bool = False
    optional: bool = False


CURVE = Section(
    "curve",
    "The closed curve the swarm flies, in the world frame.",
    (
        Key("kind", _choice(*CURVE_KINDS), "", "curve shape"),
        Key("radius", POSITIVE, "m", "circle radius", only_when=("kind", "circle"), example="1.0"),
        Key("a", POSITIVE, "m", "semi-axis along the curve's own x axis",
            only_when=("kind", "ellipse"), example="1.25"),
        Key("b", POSITIVE, "m", "semi-axis along the curve's own y axis",
            only_when=("kind", "ellipse"), example="1.0"),
        Key("center", POINT, "m", "centre [x, y] in the world frame"),
        Key("rotation_deg", NUMBER, "deg", "the curve's x axis from the world x axis, CCW",
            example="0.0"),
        Key("direction", _choice(*DIRECTIONS), "", "travel direction (seen from above)"),
    ),
)

LAW = Section(
    "law",
    "The turn-rate law (docs/FORMULAS.md) and its control loop.",
    (
        Key("Kc", NUMBER, "m", "barrier gain (a length: scale it with the curve)"),
        Key("K", NUMBER, "", "phase coupling gain (> 0 balances, < 0 synchronizes)",
            example="0.5"),
        Key("delta", NUMBER, "m",
            "tube half-width: each agent must start closer than delta to its contact point"),
        Key("speed", NUMBER, "m/s", "constant forward speed v"),
        Key("harmonics", HARMONICS, "",
            'coupling harmonics M: "splay" = floor(N/2) (equal spacing for any N), 1 = the paper'),
        Key("rate_hz", NUMBER, "Hz", "control rate (50 Hz or more: docs/FORMULAS.md, sampled "
            "data); the Crazyflie app (sim --stack app, fly) runs 1000/k Hz for whole k from 2 "
            "to 20",
            example="50"),
        Key("u_max", NUMBER, "rad/s", "turn-rate limit; must be >= speed * kappa_max",
            default=None, example="2.0"),
        Key("peer_timeout_s", NUMBER, "s", "peers older than this leave the coupling sum",
            default=0.5, example="0.5"),
        Key("sampled_correction", BOOLEAN, "",
            "evaluate the law half a control period ahead (cuts the ellipse residual)",
            default=True),
        Key("heading_mode", _choice(*(m.lower() for m in HeadingMode.__members__)), "",
            "how a Crazyflie realises the heading (app stack and flight): \"yaw\" = body-frame "
            "speed and yaw rate u (the paper's), \"virtual\" = heading integrated onboard, "
            "world-frame velocity, yaw held", default="yaw"),
    ),
)

SIM = Section(
    "sim",
    "Settings of `phasebal sim` (the simulated run).",
    (
        Key("duration_s", POSITIVE, "s", "simulated time", example="60"),
        Key("pose_noise_m", NON_NEGATIVE, "m",
            "std. dev. of the position measurement error, per axis", default=0.0),
        Key("heading_noise_deg", NON_NEGATIVE, "deg",
            "std. dev. of the heading measurement error", default=0.0),
        Key("seed", SEED, "", "random seed of the measurement noise", default=0),
        Key("latency_s", _between(0.0, LATENCY_MAX_S), "s",
            "age of every measured pose (MoCap plus estimator); the law's tube guard covers "
            f"up to {LATENCY_MAX_S:g} s", default=0.0, example="0.02"),
    ),
)

AGENTS = Section(
    "agents",
    "One `[[agents]]` table per agent, in swarm order; `agents[0]` is the first.",
    (
        Key("name", NAME, "", "unique agent name (telemetry, logs)"),
        Key("x", NUMBER, "m", "initial position, world frame", example="0.0"),
        Key("y", NUMBER, "m", "initial position, world frame", example="1.2"),
        Key("heading_deg", NUMBER, "deg", "initial heading, CCW from the world x axis",
            example="180"),
        Key("uri", TEXT, "", "Crazyflie radio URI (flight only)", default=None,
            labels_only=True),
        Key("body", TEXT, "", "motion-capture rigid-body name (flight only; none = the agent name)",
            default=None, labels_only=True),
    ),
    array=True,
)

#: Ranges of the high-level commander timing keys: the wire's PB_CFG_TIMING ranges (float32
#: there), as the decimals they round from: take-off and landing durations (s), go-to speed (m/s).
HL_DURATION_RANGE_S = _decimals(wire.HL_DURATION_RANGE_S)
GOTO_SPEED_RANGE = _decimals(wire.GOTO_SPEED_RANGE)
#: PB_CFG_POSITIONING's ranges in the mission's units: whole mm and ms on the wire, at least 1.
POSITION_STD_RANGE_M = (0.001, wire.POSITION_STD_MAX_MM / 1000.0)
HEALTH_TIMEOUT_RANGE_S = (0.001, wire.HEALTH_TIMEOUT_MAX_MS / 1000.0)

FLIGHT = Section(
    "flight",
    "How `phasebal fly` (and `phasebal sim --stack app`) flies the mission: heights, "
    "durations, pose and telemetry rates. Optional: a missing section takes every default.",
    (
        Key("height_m", POSITIVE, "m", "flight height: take-off, go-to-start and the maneuver",
            default=0.6, example="0.6"),
        Key("takeoff_s", _between(*HL_DURATION_RANGE_S), "s",
            "take-off duration of the high-level commander (sent in PB_CFG_TIMING)",
            default=2.0, example="2.0"),
        Key("goto_speed", _between(*GOTO_SPEED_RANGE), "m/s",
            "go-to-start speed, duration = distance / speed, at least 1 s (PB_CFG_TIMING)",
            default=0.5, example="0.5"),
        Key("land_s", _between(*HL_DURATION_RANGE_S), "s",
            "landing duration of the high-level commander (PB_CFG_TIMING); a landing overdue "
            "by 3 s is declared complete", default=2.5, example="2.5"),
        Key("maneuver_s", POSITIVE, "s",
            "how long the law runs (RUN state) before the swarm lands; the upper limit when "
            "balanced_hold_s is given", default=None, example="40"),
        Key("balanced_hold_s", POSITIVE, "s",
            "land early once the phase-gap error has stayed below balanced_gap_rad this long",
            default=None, example="5"),
        Key("balanced_gap_rad", POSITIVE, "rad",
            "gap error that counts as balanced for balanced_hold_s (from the live phases)",
            default=0.05, example="0.05"),
        Key("pose_rate_hz", POSITIVE, "Hz",
            "MoCap poses sent to each drone per second (cflib send_extpose)", default=100.0,
            example="100"),
        Key("telemetry_hz", POSITIVE, "Hz",
            "rate of the logged telemetry (the app's log group and the estimate), 10..100",
            default=20.0, example="20"),
        Key("radio", _choice(*RADIO_CAPACITY_PPS), "",
            "radio the airtime budget is computed for", default="crazyradio-pa"),
    ),
    optional=True,
)

SAFETY = Section(
    "safety",
    "Limits every drone enforces onboard (app failsafes) and the ground checks before take-off. "
    "Optional: a missing section takes every default, but `phasebal fly` requires the arena.",
    (
        Key("arena_min", POINT3, "m",
            "lower corner [x, y, z] of the arena box, world frame (required to fly; the "
            "simulation takes the curve's box grown by delta + 1 m)", default=None,
            example="[-3.0, -3.0, -0.5]"),
        Key("arena_max", POINT3, "m", "upper corner [x, y, z] of the arena box, world frame",
            default=None, example="[3.0, 3.0, 2.0]"),
        Key("mocap_timeout_s", POSITIVE, "s",
            "pose age at which a drone holds its hover (RUN); at twice this it lands",
            default=0.3, example="0.3"),
        Key("heartbeat_timeout_s", POSITIVE, "s",
            "ground heartbeat age at which a drone lands by itself", default=1.0,
            example="1.0"),
        Key("tube_margin_m", NON_NEGATIVE, "m",
            "a drone lands when its tube error reaches delta + this in RUN", default=0.1,
            example="0.1"),
        Key("battery_min_v", NON_NEGATIVE, "V",
            "battery voltage below which a drone refuses take-off or lands", default=3.3,
            example="3.3"),
        Key("ground_link", _choice("required", "optional"), "",
            '"required": a drone lands when the ground heartbeat is older than '
            'heartbeat_timeout_s; "optional": in RUN a drone that loses the ground keeps flying '
            "while its positioning, its peers and its RUN time limit allow, then lands by itself "
            "(docs/POSITIONING.md)", default="required"),
    ),
    optional=True,
)

#: Positioning systems a mission may fly with (docs/POSITIONING.md).
POSITIONING_SYSTEMS = ("mocap", "lighthouse", "loco")
#: Systems whose position the drone estimates itself (no poses over the radio).
ONBOARD_SYSTEMS = ("lighthouse", "loco")

POSITIONING = Section(
    "positioning",
    "How the drones know where they are (docs/POSITIONING.md). Optional: a missing section "
    "flies with motion capture.",
    (
        Key("system", _choice(*POSITIONING_SYSTEMS), "",
            '"mocap": poses streamed by the ground from a motion-capture system; "lighthouse": '
            "Lighthouse deck and base stations; \"loco\": Loco deck and UWB anchors (TDoA for a "
            "swarm). With lighthouse or loco nothing streams poses: `phasebal fly` needs no "
            "--mocap", default="mocap"),
        Key("std_max_m", _between(*POSITION_STD_RANGE_M), "m",
            "estimator position std. dev. (the largest of kalman.varX/Y/Z, square-rooted) at "
            "which a drone in RUN holds its hover; at twice it lands; take-off and the preflight "
            "need at most half of it", default=0.1, only_when=("system", ONBOARD_SYSTEMS),
            example="0.1"),
        Key("health_timeout_s", _between(*HEALTH_TIMEOUT_RANGE_S), "s",
            "how long the system's own health (Lighthouse: status and active base stations; "
            "Loco TWR: anchors ranging) may stay bad before a drone in RUN holds its hover; at "
            "twice it lands", default=0.5, only_when=("system", ONBOARD_SYSTEMS),
            example="0.5"),
        Key("min_base_stations", _integer_between(1, wire.MAX_BASE_STATIONS), "",
            "base stations that must be active (lighthouse.bsActive) for take-off and in flight",
            default=2, only_when=("system", "lighthouse"), example="2"),
    ),
    optional=True,
)

MOCAP = Section(
    "mocap",
    "The motion-capture system `phasebal fly` streams poses from (`--mocap KIND:ADDRESS` "
    "overrides it). Optional.",
    (
        Key("kind", _choice(*MOCAP_KINDS), "",
            "MoCap system (docs/GROUND.md)", default=None, labels_only=True),
        Key("address", TEXT, "", "its address: host, host:port, mock bodies or a run directory",
            default=None, example='"192.168.1.10"', labels_only=True),
    ),
    optional=True,
)

#: Every section a mission may hold, in file order.
SCHEMA: tuple[Section, ...] = (CURVE, LAW, SIM, FLIGHT, SAFETY, POSITIONING, MOCAP, AGENTS)


def _default_text(key: Key) -> str:
    if key.required:
        return "required"
    if key.name == "u_max" and key.default is None:
        return "1.5 * speed * kappa_max"
    if key.name == "maneuver_s" and key.default is None:
        return "sim.duration_s"
    if key.name == "balanced_hold_s" and key.default is None:
        return "none (fly maneuver_s)"
    if key.name in ("arena_min", "arena_max") and key.default is None:
        return "none (required to fly)"
    if key.default is None:
        return "none"
    if isinstance(key.default, bool):
        return str(key.default).lower()
    return repr(key.default)


def reference_markdown() -> str:
    """The key reference of docs/MISSION.md, generated from :data:`SCHEMA`."""
    lines = []
    for section in SCHEMA:
        header = f"[[{section.name}]]" if section.array else f"[{section.name}]"
        lines += [f"### `{header}`", "", section.doc, ""]
        lines += ["| key | value | unit | default | meaning |", "|---|---|---|---|---|"]
        for key in section.keys:
            meaning = key.doc
            if key.only_when:
                meaning += f" (only with {_when_text(key.only_when)})"
            lines.append(
                f"| `{key.name}` | {key.kind.describe} | {key.unit or '-'} "
                f"| {_default_text(key)} | {meaning} |"
            )
        lines.append("")
    return "\n".join(lines)


# --- the mission --------------------------------------------------------------------------------


@dataclass(frozen=True)
class SimSettings:
    """Settings of a simulated run: duration (s), measurement noise (m, rad), seed, latency (s)."""

    duration_s: float
    pose_noise_m: float
    heading_noise_rad: float
    seed: int
    latency_s: float = 0.0

    @property
    def pose_noise(self) -> tuple[float, float]:
        """``(position m, heading rad)`` standard deviations, as :func:`sim.simulate` takes."""
        return (self.pose_noise_m, self.heading_noise_rad)


@dataclass(frozen=True)
class Mission:
    """A checked mission.

    ``curve`` and ``law`` are what the C core takes; ``agents`` are the
    initial states (rad) in swarm order, ``initial_e`` their |e| (m) from the
    contact point of their heading; ``values`` holds every section's checked
    values as written in the file (degrees, defaults filled in), by section
    name (``values["agents"]`` is a list); ``defaults_applied`` lists the keys
    that took their default. ``text``, ``path`` and ``sha256`` are the source,
    for provenance. ``notes`` are warnings about a mission that is accepted
    (one line each, naming the key).
    """

    curve: CurveSpec
    law: LawConfig
    agents: tuple[AgentStart, ...]
    initial_e: tuple[float, ...]
    sim: SimSettings
    values: Mapping[str, Any]
    defaults_applied: tuple[str, ...]
    text: str
    path: Path | None
    sha256: str = field(default="")
    notes: tuple[str, ...] = ()

    @property
    def names(self) -> list[str]:
        """Agent names in swarm order."""
        return [a.name for a in self.agents]

    def parameters(self) -> dict[str, Any]:
        """Parameters in effect, for summaries: file values plus effective u_max, M, geometry."""
        law = Law(self.law)
        return {
            "mission": str(self.path) if self.path else None,
            "mission_sha256": self.sha256,
            "curve": dict(self.values["curve"]),
            "law": dict(self.values["law"]),
            "sim": dict(self.values["sim"]),
            "flight": dict(self.values["flight"]),
            "safety": dict(self.values["safety"]),
            "positioning": dict(self.values["positioning"]),
            "mocap": dict(self.values["mocap"]),
            "defaults_applied": list(self.defaults_applied),
            "n_agents": len(self.agents),
            "u_max_effective": law.u_max,
            "harmonics_effective": law.harmonics,
            "perimeter_m": law.curve.perimeter,
            "kappa_max": law.curve.kappa_max,
            "omega_nominal": law.omega_nominal,
        }


def load_mission(path: str | Path) -> Mission:
    """Read and check the mission file at ``path``; raises :class:`MissionError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MissionError(None, f"mission file {path} does not exist: check the path") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MissionError(None, f"cannot read mission file {path}: {exc}") from None
    return parse_mission(text, path=path)


def parse_mission(text: str, path: Path | None = None) -> Mission:
    """Check mission TOML ``text`` (``path`` is recorded for provenance and messages).

    Every problem is reported at once (:attr:`MissionError.problems`): the
    schema check reads every key, then each rule that combines keys runs on
    what the schema accepted.
    """
    source = str(path) if path else None
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise MissionError(None, f"not valid TOML: {exc}", source) from None
    problems = _Problems()
    try:
        values, defaults = _check_schema(raw, problems)
        return _build(values, defaults, text, path, problems)
    except MissionError as exc:
        if source and exc.source is None:
            raise exc.at(source) from None
        raise


# --- checking -----------------------------------------------------------------------------------


def _suggest(name: str, known: list[str], what: str = "keys") -> str:
    return f"{_hint(name, known)}Known {what} here: {', '.join(known)}"


def _near_miss(name: str, known: list[str]) -> str | None:
    lowered = {k.lower(): k for k in known}
    close = difflib.get_close_matches(name.lower(), list(lowered), n=1, cutoff=0.6)
    return lowered[close[0]] if close else None


def _hint(name: str, known: list[str]) -> str:
    close = _near_miss(name, known)
    return f'Did you mean "{close}" (names are case-sensitive)? ' if close else ""


def _applies(only_when: tuple[str, Any], value: Any) -> bool:
    """True if a key with ``only_when`` belongs to its section when its sibling is ``value``."""
    wanted = only_when[1]
    return value in wanted if isinstance(wanted, tuple) else value == wanted


def _when_text(only_when: tuple[str, Any]) -> str:
    """``kind = "circle"``, or ``system = "lighthouse" or "loco"`` for several values."""
    sibling, wanted = only_when
    values = wanted if isinstance(wanted, tuple) else (wanted,)
    return f"{sibling} = " + " or ".join(f'"{v}"' for v in values)


def _check_table(section: Section, table: Any, where: str,
                 problems: _Problems) -> tuple[dict[str, Any], list[str]]:
    """The keys of one table that the schema accepts; each refused key is a problem."""
    values: dict[str, Any] = {}
    defaults: list[str] = []
    if not isinstance(table, dict):
        shape = f"[[{section.name}]]" if section.array else f"[{section.name}]"
        problems.add(where, f"must be a {shape} table, got {_toml_repr(table)}")
        return values, defaults
    known = [k.name for k in section.keys]
    misspelled: set[str] = set()
    for name in table:
        if name not in known:
            # Listed before the missing keys: an unknown key is often a misspelled required
            # one, and then the missing key is not reported again.
            problems.add(f"{where}.{name}", f"unknown key. {_suggest(name, known)}")
            close = _near_miss(name, known)
            if close is not None and close not in table:
                misspelled.add(close)
    for key in section.keys:
        full = f"{where}.{key.name}"
        if key.only_when:
            sibling, wanted = key.only_when
            if f"{where}.{sibling}" in problems.refused_keys():
                continue
            if not _applies(key.only_when, values.get(sibling)):
                if key.name in table:
                    others = [k.name for k in section.keys if k.only_when
                              and k.only_when[0] == sibling
                              and _applies(k.only_when, values.get(sibling))]
                    fix = (
                        f'; with {sibling} = "{values.get(sibling)}" give {", ".join(others)}'
                        if others else ""
                    )
                    problems.add(full, f"only applies with {_when_text(key.only_when)}: "
                                       f"remove it{fix}")
                continue
        if key.name not in table:
            if key.required:
                if key.name not in misspelled:
                    problems.add(
                        full,
                        f"missing: add {key.name} = {key.example or key.kind.example}"
                        + (f"  ({key.unit}, {key.doc})" if key.unit else f"  ({key.doc})"),
                    )
                continue
            values[key.name] = key.default
            if not key.labels_only:
                defaults.append(full)
            continue
        try:
            values[key.name] = key.kind.parse(table[key.name])
        except _WrongValue as exc:
            unit = f" in {key.unit}" if key.unit else ""
            problems.add(
                full,
                f"must be {key.kind.describe}{unit}, {exc}; "
                f"e.g. {key.name} = {key.example or key.kind.example}",
            )
    return values, defaults


def _check_schema(raw: dict[str, Any], problems: _Problems) -> tuple[dict[str, Any], list[str]]:
    """Every section's accepted values (a refused key is absent) and the defaults taken."""
    known = [s.name for s in SCHEMA]
    misspelled: set[str] = set()
    for name in raw:
        if name not in known:
            problems.add(
                name, f"unknown section. {_suggest(name, known, 'sections')} (docs/MISSION.md)"
            )
            close = _near_miss(name, known)
            if close is not None and close not in raw:
                misspelled.add(close)
    values: dict[str, Any] = {}
    defaults: list[str] = []
    for section in SCHEMA:
        if section.name not in raw and not section.optional:
            shape = f"[[{section.name}]]" if section.array else f"[{section.name}]"
            if section.name not in misspelled:
                problems.add(section.name, f"missing: add a {shape} table (docs/MISSION.md)")
            values[section.name] = [] if section.array else {}
            continue
        table = raw.get(section.name, {})
        if section.array:
            rows = []
            if not isinstance(table, list) or not all(isinstance(t, dict) for t in table):
                problems.add(
                    section.name,
                    f"must be an array of tables: write each one as [[{section.name}]]",
                )
            else:
                for i, entry in enumerate(table):
                    row, row_defaults = _check_table(section, entry, f"{section.name}[{i}]",
                                                     problems)
                    rows.append(row)
                    defaults += row_defaults
            values[section.name] = rows
        else:
            values[section.name], section_defaults = _check_table(
                section, table, section.name, problems)
            defaults += section_defaults
    return values, defaults


def _curve_key(c_field: str, kind: str) -> str:
    """Mission key of a C field name (C calls a circle's radius ``curve.a``)."""
    if kind == "circle" and c_field in ("curve.a", "curve.b"):
        return "curve.radius"
    return c_field


def _config_error(exc: ConfigError, values: dict[str, Any], extra: str = "") -> MissionError:
    key = _curve_key(exc.field, values["curve"]["kind"])
    if key == "agents":
        return MissionError(key, f"{exc.reason} (the mission has {len(values['agents'])})")
    section, _, name = key.partition(".")
    given = values.get(section, {}).get(name) if name else None
    shown = f" (given: {given!r})" if given is not None else ""
    return MissionError(key, f"{exc.reason}{shown}{extra}")


def _has(values: dict[str, Any], *keys: str) -> bool:
    """True if the schema accepted every one of ``keys`` (``section.name``)."""
    for key in keys:
        section, _, name = key.partition(".")
        if name not in values.get(section, {}):
            return False
    return True


#: Rules that combine keys of one mission, run in order on what the schema accepted. Each is
#: ``rule(values, problems)`` and reports with ``problems.add(key, message)``; it runs only if
#: the schema accepted every key it names in :func:`_rule` (a refused key is already reported).
RULES: list[Callable[[dict[str, Any], _Problems], None]] = []


def _rule(*needs: str) -> Callable[[Callable[[dict[str, Any], _Problems], None]],
                                   Callable[[dict[str, Any], _Problems], None]]:
    """Register a rule that needs the mission keys ``needs`` (``section.name``)."""

    def register(check: Callable[[dict[str, Any], _Problems], None]):
        def guarded(values: dict[str, Any], problems: _Problems) -> None:
            if _has(values, *needs):
                check(values, problems)

        guarded.__name__ = guarded.__qualname__ = check.__name__
        guarded.__doc__ = check.__doc__
        RULES.append(guarded)
        return check

    return register


_CURVE_KEYS = ("curve.kind", "curve.center", "curve.rotation_deg", "curve.direction")
_LAW_KEYS = tuple(f"law.{k.name}" for k in LAW.keys)


def _curve_spec(values: dict[str, Any], problems: _Problems) -> tuple[CurveSpec, Curve] | None:
    """The curve, or None if the schema or the C core refused it (reported)."""
    if not _has(values, *_CURVE_KEYS):
        return None
    c = values["curve"]
    axes = ("radius",) if c["kind"] == "circle" else ("a", "b")
    if not _has(values, *(f"curve.{a}" for a in axes)):
        return None
    radius = c.get("radius")
    spec = CurveSpec(
        kind=c["kind"],
        a=radius if c["kind"] == "circle" else c["a"],
        b=radius if c["kind"] == "circle" else c["b"],
        center=c["center"],
        rotation=math.radians(c["rotation_deg"]),
        direction=c["direction"],
    )
    try:
        return spec, Curve(spec)
    except ConfigError as exc:
        error = _config_error(exc, values)
        problems.add(error.key, error.reason)
        return None


def _check_names(values: dict[str, Any], problems: _Problems) -> None:
    rows = values["agents"]
    if not rows and not problems.refused("agents"):
        problems.add("agents", "the mission has no agents: add an [[agents]] table per agent")
    seen: dict[str, int] = {}
    for i, row in enumerate(rows):
        if "name" not in row:
            continue
        if row["name"] in seen:
            problems.add(
                f"agents[{i}].name",
                f'"{row["name"]}" is already the name of agents[{seen[row["name"]]}]: '
                "give every agent its own name",
            )
        else:
            seen[row["name"]] = i


def _law(values: dict[str, Any], curve: tuple[CurveSpec, Curve] | None,
         problems: _Problems) -> tuple[LawConfig, Law] | None:
    """The law the C core accepts, or None if it or its inputs were refused (reported)."""
    rows = values["agents"]
    if curve is None or not rows or not _has(values, *_LAW_KEYS):
        return None
    if any(problems.refused(k) for k in _LAW_KEYS):
        return None  # a rule refused a law value: the C core would only repeat it
    spec, shape = curve
    law_values = values["law"]
    config = LawConfig(
        curve=spec,
        kc=law_values["Kc"],
        k=law_values["K"],
        delta=law_values["delta"],
        speed=law_values["speed"],
        rate_hz=law_values["rate_hz"],
        n_agents=len(rows),
        harmonics=law_values["harmonics"],
        u_max=law_values["u_max"],
        peer_timeout_s=law_values["peer_timeout_s"],
        sampled_correction=law_values["sampled_correction"],
    )
    try:
        return config, Law(config)
    except ConfigError as exc:
        error = _config_error(exc, values, _law_limit_text(exc, config, shape))
        problems.add(error.key, error.reason)
        return None


def _law_limit_text(exc: ConfigError, config: LawConfig, shape: Curve) -> str:
    """The limit a refused law key has for this mission, as a clause to append."""
    if exc.field == "law.u_max":
        floor = config.speed * shape.kappa_max
        return (
            f"; here speed * kappa_max = {floor:.4g} rad/s: raise law.u_max to at least "
            f"that (about 1.5x is recommended) or remove it to take the default"
        )
    if exc.code == STATUS_RATE_LOW:
        return f"; here law.rate_hz must be at least {law_limits(config).rate_min_hz:.3g} Hz"
    if exc.code == STATUS_SPEED_LATENCY:
        return f"; here law.speed must be at most {law_limits(config).speed_max:.3g} m/s"
    return ""


def _check_starts(values: dict[str, Any], curve: tuple[CurveSpec, Curve] | None,
                  law: tuple[LawConfig, Law] | None, problems: _Problems) -> list[float]:
    """Each agent's initial |e| (m); a start outside the tube is a problem."""
    if curve is None or law is None:
        return []
    delta = values["law"]["delta"]
    # On an ellipse the tube claim allows a sliver above the start (docs/FORMULAS.md).
    allowance = tube_allowance(law[0])
    limit = delta - allowance
    limit_text = (
        f"law.delta = {delta:g} m" if allowance == 0.0
        else f"law.delta - {allowance:.2g} m = {limit:.4g} m (on an ellipse the tube claim "
             f"allows |e| up to {allowance:.2g} m above the start)"
    )
    initial_e = []
    for i, row in enumerate(values["agents"]):
        if not all(k in row for k in ("name", "x", "y", "heading_deg")):
            continue
        agent = AgentStart(row["name"], row["x"], row["y"], math.radians(row["heading_deg"]))
        e = law[1].tube_error((agent.x, agent.y, agent.theta))
        if not e < limit:
            problems.add(
                f"agents[{i}]",
                f'agent "{agent.name}" starts |e| = {e:.3f} m from the contact point of its '
                f"heading, which is not less than {limit_text}, so the tube "
                f"guarantee does not hold. {_start_fix(curve[1], agent, limit)}",
            )
        initial_e.append(e)
    return initial_e


def _tube_notes(law: LawConfig, shape: Curve) -> tuple[str, ...]:
    """Warnings about an accepted law: a tube wider than the curve's tightest bend."""
    rho_min = 1.0 / shape.kappa_max
    if law.delta < rho_min:
        return ()
    return (
        f"law.delta = {law.delta:g} m is not below the curve's smallest radius of curvature "
        f"{rho_min:.3g} m: the tube's inner edge folds over itself at the tightest bend "
        "(an agent there can be past the centre of curvature). The tube guarantee is about "
        "|e| and still holds: each agent stays within delta of its contact point.",
    )


def _build(values: dict[str, Any], defaults: list[str], text: str, path: Path | None,
           problems: _Problems) -> Mission:
    for rule in RULES:
        rule(values, problems)
    curve = _curve_spec(values, problems)
    _check_names(values, problems)
    law = _law(values, curve, problems)
    initial_e = _check_starts(values, curve, law, problems)
    problems.raise_if_any()
    assert curve is not None and law is not None  # every refusal above is a problem

    s = values["sim"]
    sim = SimSettings(
        duration_s=s["duration_s"],
        pose_noise_m=s["pose_noise_m"],
        heading_noise_rad=math.radians(s["heading_noise_deg"]),
        seed=s["seed"],
        latency_s=s["latency_s"],
    )
    return Mission(
        curve=curve[0],
        law=law[0],
        agents=tuple(
            AgentStart(row["name"], row["x"], row["y"], math.radians(row["heading_deg"]))
            for row in values["agents"]
        ),
        initial_e=tuple(initial_e),
        sim=sim,
        values=values,
        defaults_applied=tuple(defaults),
        text=text,
        path=path,
        sha256=hashlib.sha256(text.encode("utf-8")).hexdigest(),
        notes=_tube_notes(law[0], curve[1]),
    )


def with_arena(mission: Mission, arena_min: tuple[float, float, float],
               arena_max: tuple[float, float, float], note: str) -> Mission:
    """``mission`` with the arena box added to its ``[safety]`` table (it must have none).

    The text gains the two keys (after a ``# note`` comment), so the flown
    mission's text and hash, recorded with the run, say where the arena came
    from. Raises :class:`MissionError` if the mission already has an arena.
    """
    if mission.values["safety"]["arena_min"] is not None:
        raise MissionError("safety.arena_min", "the mission already has an arena box")
    keys = (f"# {note}\n"
            f"arena_min = [{', '.join(f'{v:g}' for v in arena_min)}]\n"
            f"arena_max = [{', '.join(f'{v:g}' for v in arena_max)}]\n")
    header = re.search(r"(?m)^\[safety\][ \t]*(#.*)?\n", mission.text)
    if header:
        text = mission.text[:header.end()] + keys + mission.text[header.end():]
    else:
        text = mission.text.rstrip("\n") + "\n\n[safety]\n" + keys
    return parse_mission(text, path=mission.path)


def _start_fix(curve: Curve, agent: AgentStart, delta: float) -> str:
    """A concrete fix for a start outside the tube: the heading that minimises |e| there."""
    headings = np.linspace(0.0, 2 * math.pi, 720, endpoint=False)
    geo = curve.evaluate(headings)
    dist = np.hypot(agent.x - geo["contact_x"], agent.y - geo["contact_y"])
    best = int(np.argmin(dist))
    if dist[best] < delta:
        return (
            f"At this position heading_deg = {math.degrees(headings[best]):.0f} gives "
            f"|e| = {dist[best]:.2f} m; or move the agent closer to the curve, or raise law.delta."
        )
    return (
        f"No heading works here (nearest |e| = {dist[best]:.2f} m): move the agent to within "
        f"law.delta of the curve, or raise law.delta."
    )


# --- rules of [flight], [safety] and [mocap] (keys of one section or more) --------------------


@_rule("flight.telemetry_hz")
def _check_telemetry_rate(values: dict[str, Any], problems: _Problems) -> None:
    rate = values["flight"]["telemetry_hz"]
    if not 10.0 <= rate <= 100.0:
        problems.add("flight.telemetry_hz",
                     f"must be between 10 and 100 Hz (log blocks run in 10 ms steps), "
                     f"got {rate:g}")


@_rule("flight.pose_rate_hz")
def _check_pose_rate(values: dict[str, Any], problems: _Problems) -> None:
    rate = values["flight"]["pose_rate_hz"]
    if rate > 500.0:
        problems.add("flight.pose_rate_hz",
                     f"{rate:g} Hz per drone is more than a radio carries: use at most "
                     "500 (100 is usual)")


@_rule("safety.arena_min", "safety.arena_max")
def _check_arena(values: dict[str, Any], problems: _Problems) -> None:
    lo, hi = values["safety"]["arena_min"], values["safety"]["arena_max"]
    if (lo is None) != (hi is None):
        given, other = ("arena_min", "arena_max") if lo is not None else ("arena_max", "arena_min")
        problems.add(f"safety.{other}", f"missing: safety.{given} is given, so give both "
                                        "corners of the arena box")
    if lo is not None and hi is not None:
        for axis, a, b in zip("xyz", lo, hi, strict=True):
            if not a < b:
                problems.add(
                    "safety.arena_max",
                    f"the arena's {axis} range is empty: arena_min {axis} = {a:g} m is not below "
                    f"arena_max {axis} = {b:g} m",
                )


@_rule("safety.arena_min", "safety.arena_max", "flight.height_m")
def _check_height_in_arena(values: dict[str, Any], problems: _Problems) -> None:
    lo, hi = values["safety"]["arena_min"], values["safety"]["arena_max"]
    height = values["flight"]["height_m"]
    if lo is not None and hi is not None and lo[2] < hi[2] and not lo[2] < height < hi[2]:
        problems.add("flight.height_m",
                     f"{height:g} m is outside the arena's z range {lo[2]:g}..{hi[2]:g} m")


@_rule("mocap.kind", "mocap.address")
def _check_mocap(values: dict[str, Any], problems: _Problems) -> None:
    mocap = values["mocap"]
    if (mocap["kind"] is None) != (mocap["address"] is None):
        missing = "address" if mocap["address"] is None else "kind"
        problems.add(f"mocap.{missing}", "missing: give both mocap.kind and mocap.address "
                                         '(e.g. kind = "qtm", address = "192.168.1.10")')


@_rule("positioning.system", "mocap.kind")
def _check_mocap_needs_mocap(values: dict[str, Any], problems: _Problems) -> None:
    system = values["positioning"]["system"]
    if system != "mocap" and values["mocap"]["kind"] is not None:
        problems.add("mocap.kind", f'only applies with positioning.system = "mocap" (this '
                                   f'mission flies with "{system}", which streams no poses): '
                                   "remove the [mocap] section")
