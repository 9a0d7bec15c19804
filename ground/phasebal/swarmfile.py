"""The swarm, read from a Crazyswarm2 ``crazyflies.yaml`` (fileversion 3).

Crazyswarm2 users already describe their drones there::

    fileversion: 3
    robots:
      cf5:
        enabled: true
        uri: radio://0/80/2M/E7E7E7E705
        initial_position: [0.0, 0.0, 0.0]   # m, world frame
        type: cf21
    robot_types:
      cf21:
        battery: {voltage_warning: 3.8, voltage_critical: 3.7}   # V
    all: {firmware_params: {...}}
    arena: {min: [-3.0, -3.0, -0.5], max: [3.0, 3.0, 2.0]}   # m, world frame (phasebal's)

Each enabled robot becomes a :class:`SwarmMember`. Its MoCap rigid body has
the robot's name, as Crazyswarm2's motion_capture_tracking expects, unless
the caller maps names otherwise. Every problem is a :class:`SwarmFileError`
naming the file, the robot or key, and the fix.

``arena`` is phasebal's own key (Crazyswarm2 ignores it): the box the
drones of this swarm may use, for a mission that gives no ``[safety]``
arena (:func:`load_swarm_arena`). ``phasebal sitl serve --write-swarm``
writes it for its virtual room.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import yaml

SUPPORTED_FILEVERSION = 3

# radio://<dongle>/<channel 0-125>/<250K|1M|2M>[/<address, 10 hex digits>][?options]
_RADIO_URI = re.compile(
    r"radio://(?P<dongle>\d+|\*)/(?P<channel>\d+)/(?P<rate>250K|1M|2M)"
    r"(?:/(?P<address>[0-9A-Fa-f]{10}))?(?:\?.*)?")
_UDP_URI = re.compile(r"udp://[^\s:/]+:\d{1,5}")
_OTHER_URI = re.compile(r"(usb|tcp|prrt|serial)://\S+")


class SwarmFileError(ValueError):
    """The swarm file cannot be used; the message names the robot or key and the fix."""


@dataclass(frozen=True)
class SwarmMember:
    """One enabled drone of the swarm file.

    ``initial_position`` is in m (world frame) or None when the file has
    none; battery thresholds are in V, from the robot's type, or None.
    """

    name: str
    uri: str
    body_name: str
    initial_position: tuple[float, float, float] | None
    robot_type: str | None = None
    voltage_warning: float | None = None
    voltage_critical: float | None = None

    @property
    def radio(self) -> str:
        """The radio link this drone uses: ``radio://0`` for radio URIs, else the URI itself."""
        m = _RADIO_URI.fullmatch(self.uri)
        return f"radio://{m['dongle']}" if m else self.uri


def check_uri(uri: object) -> str | None:
    """Why ``uri`` is not a Crazyflie link URI cflib can open, or None when it is."""
    if not isinstance(uri, str) or not uri.strip():
        return "it is not a text URI"
    uri = uri.strip()
    m = _RADIO_URI.fullmatch(uri)
    if m:
        if int(m["channel"]) > 125:
            return f"radio channel {m['channel']} is above 125"
        return None
    if uri.startswith("radio://"):
        return ("a radio URI reads radio://<dongle>/<channel 0-125>/<250K|1M|2M>/<10 hex digit"
                " address>, e.g. radio://0/80/2M/E7E7E7E705")
    if _UDP_URI.fullmatch(uri) or _OTHER_URI.fullmatch(uri):
        return None
    return "cflib opens radio://, udp://host:port, usb://, tcp:// and prrt:// URIs"


def _line_of(node: yaml.Node | None) -> str:
    return f" (line {node.start_mark.line + 1})" if node is not None else ""


def parse_swarm_yaml(text: str, source: str = "<swarm file>",
                     body_names: Mapping[str, str] | None = None) -> list[SwarmMember]:
    """The enabled drones described by crazyflies.yaml ``text``, in file order.

    ``body_names`` maps robot names to MoCap body names where they differ.
    """
    try:
        data = yaml.safe_load(text)
        root_node = yaml.compose(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise SwarmFileError(f"{source}: YAML syntax error{where}: {problem}."
                             " Fix the indentation or quoting there") from None
    lines, duplicates = _robot_lines(root_node)
    if duplicates:
        raise SwarmFileError(f"{source}: robot '{duplicates[0]}' is listed twice under"
                             " 'robots'; robot names must be unique")

    def fail(message: str) -> SwarmFileError:
        return SwarmFileError(f"{source}: {message}")

    if not isinstance(data, dict):
        raise fail("the file is not a YAML mapping; a Crazyswarm2 crazyflies.yaml starts with"
                   " 'fileversion: 3' and 'robots:'")
    version = data.get("fileversion")
    if version is not None and version != SUPPORTED_FILEVERSION:
        raise fail(f"fileversion is {version!r}; this reader understands fileversion"
                   f" {SUPPORTED_FILEVERSION} (Crazyswarm2's current format)")
    robots = data.get("robots")
    if robots is None:
        raise fail("no 'robots' key; list the drones under 'robots:' as"
                   " 'cf5: {enabled: true, uri: radio://0/80/2M/E7E7E7E705, ...}'")
    if not isinstance(robots, dict):
        raise fail("'robots' must map robot names to their settings")
    robot_types = data.get("robot_types") or {}
    if not isinstance(robot_types, dict):
        raise fail("'robot_types' must map type names to their settings")

    members: list[SwarmMember] = []
    uris: dict[str, str] = {}
    for name, robot in robots.items():
        name = str(name)
        where = f"robot '{name}'{lines.get(name, '')}"
        if not isinstance(robot, dict):
            raise fail(f"{where} must be a mapping with at least 'enabled' and 'uri'")
        if "enabled" not in robot:
            raise fail(f"{where} has no 'enabled'; add 'enabled: true' (or false to leave it"
                       " on the ground)")
        if not isinstance(robot["enabled"], bool):
            raise fail(f"{where}: 'enabled' is {robot['enabled']!r}; write true or false")
        if "uri" not in robot:
            raise fail(f"{where} has no 'uri'; add e.g. 'uri: radio://0/80/2M/E7E7E7E705'")
        uri = robot["uri"]
        problem = check_uri(uri)
        if problem:
            raise fail(f"{where}: uri {uri!r} is malformed: {problem}")
        uri = uri.strip()
        if not robot["enabled"]:
            continue
        key = uri.split("?", 1)[0].upper()
        if key in uris:
            raise fail(f"{where} has the same uri {uri} as robot '{uris[key]}'; give every"
                       " drone its own address (cfclient: Connect > Configure 2.x)")
        uris[key] = name
        position = robot.get("initial_position")
        if position is not None:
            if (not isinstance(position, list) or len(position) != 3
                    or not all(isinstance(v, int | float) and not isinstance(v, bool)
                               for v in position)):
                raise fail(f"{where}: initial_position {position!r} must be [x, y, z] in m")
            position = tuple(float(v) for v in position)
        rtype = robot.get("type")
        warning = critical = None
        if rtype is not None:
            if rtype not in robot_types:
                known = ", ".join(map(str, robot_types)) or "none"
                raise fail(f"{where} has type '{rtype}', which robot_types does not define"
                           f" (defined: {known}); add it or fix the type")
            battery = (robot_types[rtype] or {}).get("battery") or {}
            try:
                warning = _volts(battery.get("voltage_warning"))
                critical = _volts(battery.get("voltage_critical"))
            except (TypeError, ValueError):
                raise fail(f"robot_types '{rtype}': battery voltages must be numbers in V,"
                           f" got {battery!r}") from None
        members.append(SwarmMember(
            name=name, uri=uri, body_name=(body_names or {}).get(name, name),
            initial_position=position, robot_type=None if rtype is None else str(rtype),
            voltage_warning=warning, voltage_critical=critical))
    if not members:
        raise fail("no robot is enabled; set 'enabled: true' on the drones that fly")
    return members


def load_swarm_file(path: str | Path,
                    body_names: Mapping[str, str] | None = None) -> list[SwarmMember]:
    """The enabled drones of a Crazyswarm2 ``crazyflies.yaml`` at ``path``."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SwarmFileError(f"swarm file {path} does not exist; give the path of your"
                             " Crazyswarm2 crazyflies.yaml") from None
    except OSError as exc:
        raise SwarmFileError(f"cannot read swarm file {path}: {exc.strerror or exc}") from None
    return parse_swarm_yaml(text, source=str(path), body_names=body_names)


#: An arena box: (lower corner, upper corner), each [x, y, z] in m, world frame.
Arena = tuple[tuple[float, float, float], tuple[float, float, float]]


def parse_swarm_arena(text: str, source: str = "<swarm file>") -> Arena | None:
    """The ``arena: {min: [x, y, z], max: [x, y, z]}`` of a swarm file, or None without one."""
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError:
        parse_swarm_yaml(text, source)  # raises the syntax error with its line
        raise
    if not isinstance(data, dict) or data.get("arena") is None:
        return None
    arena = data["arena"]
    usage = "write it as 'arena: {min: [x, y, z], max: [x, y, z]}' (m, world frame)"
    if not isinstance(arena, dict) or set(arena) != {"min", "max"}:
        raise SwarmFileError(f"{source}: 'arena' must have exactly 'min' and 'max'; {usage}")
    corners: list[tuple[float, float, float]] = []
    for key in ("min", "max"):
        value = arena[key]
        if (not isinstance(value, list) or len(value) != 3
                or not all(isinstance(v, int | float) and not isinstance(v, bool)
                           and math.isfinite(v) for v in value)):
            raise SwarmFileError(f"{source}: arena {key} {value!r} must be three finite numbers;"
                                 f" {usage}")
        x, y, z = (float(v) for v in value)
        corners.append((x, y, z))
    lo, hi = corners
    for axis, a, b in zip("xyz", lo, hi, strict=True):
        if not a < b:
            raise SwarmFileError(f"{source}: the arena's {axis} range is empty (min {a:g} m is "
                                 f"not below max {b:g} m)")
    return lo, hi


def load_swarm_arena(path: str | Path) -> Arena | None:
    """The arena of the swarm file at ``path`` (None if it gives none); SwarmFileError."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise SwarmFileError(f"cannot read swarm file {path}: {exc.strerror or exc}") from None
    return parse_swarm_arena(text, source=str(path))


def swarm_yaml(robots: list[tuple[str, str, tuple[float, float, float] | None]],
               arena: Arena | None = None, comment: str = "") -> str:
    """A crazyflies.yaml (fileversion 3) for ``(name, uri, initial_position)`` robots."""
    data: dict = {"fileversion": SUPPORTED_FILEVERSION, "robots": {}}
    for name, uri, position in robots:
        robot: dict = {"enabled": True, "uri": uri}
        if position is not None:
            robot["initial_position"] = [round(float(v), 3) for v in position]
        data["robots"][name] = robot
    if arena is not None:
        data["arena"] = {"min": [round(float(v), 3) for v in arena[0]],
                         "max": [round(float(v), 3) for v in arena[1]]}
    head = "".join(f"# {line}\n" for line in comment.splitlines())
    return head + yaml.safe_dump(data, sort_keys=False, default_flow_style=None)


def radio_groups(members: list[SwarmMember]) -> dict[str, list[SwarmMember]]:
    """Drones by the radio they share (``radio://0``, ...): the unit of the airtime budget."""
    groups: dict[str, list[SwarmMember]] = {}
    for member in members:
        groups.setdefault(member.radio, []).append(member)
    return groups


def _volts(value: object) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise TypeError(f"{value!r} is not a voltage")
    return float(value)


def _robot_lines(root: yaml.Node | None) -> tuple[dict[str, str], list[str]]:
    """' (line N)' of each robot's key, for messages, and the robot names listed twice."""
    out: dict[str, str] = {}
    duplicates: list[str] = []
    if not isinstance(root, yaml.MappingNode):
        return out, duplicates
    for key, value in root.value:
        if getattr(key, "value", None) == "robots" and isinstance(value, yaml.MappingNode):
            for robot_key, _ in value.value:
                name = str(robot_key.value)
                if name in out:
                    duplicates.append(name)
                out[name] = _line_of(robot_key)
    return out, duplicates
