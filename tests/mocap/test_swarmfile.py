"""Reading Crazyswarm2's crazyflies.yaml, and every error a user can make in it."""

import pytest
from phasebal.swarmfile import (
    SwarmFileError,
    SwarmMember,
    check_uri,
    load_swarm_file,
    parse_swarm_yaml,
    radio_groups,
)

GOOD = """\
fileversion: 3
robots:
  cf5:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E705
    initial_position: [0.0, 0.5, 0.0]
    type: cf21
  cf6:
    enabled: false
    uri: radio://0/80/2M/E7E7E7E706
    initial_position: [1.0, 0.0, 0.0]
    type: cf21
  cf7: {enabled: true, uri: radio://1/90/2M/E7E7E7E707, initial_position: [2, 0, 0],
        type: cf21_mocap_deck}
  sim1: {enabled: true, uri: "udp://127.0.0.1:19850"}
robot_types:
  cf21:
    motion_capture: {tracking: vendor, marker: default_single_marker, dynamics: default}
    big_quad: false
    battery: {voltage_warning: 3.8, voltage_critical: 3.7}
  cf21_mocap_deck:
    motion_capture: {tracking: vendor}
all:
  firmware_params:
    stabilizer: {estimator: 2, controller: 2}
"""


def robots(text):
    return "fileversion: 3\nrobots:\n" + text


def test_that_enabled_robots_become_members_in_file_order(tmp_path):
    path = tmp_path / "crazyflies.yaml"
    path.write_text(GOOD)
    members = load_swarm_file(path)
    assert [m.name for m in members] == ["cf5", "cf7", "sim1"]
    assert members[0] == SwarmMember(
        name="cf5", uri="radio://0/80/2M/E7E7E7E705", body_name="cf5",
        initial_position=(0.0, 0.5, 0.0), robot_type="cf21",
        voltage_warning=3.8, voltage_critical=3.7)
    assert members[1].voltage_warning is None and members[1].initial_position == (2.0, 0.0, 0.0)
    assert members[2].initial_position is None
    assert {k: [m.name for m in v] for k, v in radio_groups(members).items()} == {
        "radio://0": ["cf5"], "radio://1": ["cf7"], "udp://127.0.0.1:19850": ["sim1"]}


def test_that_body_names_can_be_mapped():
    members = parse_swarm_yaml(GOOD, body_names={"cf5": "drone_five"})
    assert members[0].body_name == "drone_five" and members[1].body_name == "cf7"


def test_that_a_missing_file_is_named(tmp_path):
    with pytest.raises(SwarmFileError, match="nope.yaml does not exist"):
        load_swarm_file(tmp_path / "nope.yaml")


def test_that_a_yaml_syntax_error_gives_its_line():
    text = "robots:\n  cf5:\n    enabled: true\n    uri: [radio://0/80/2M/E7E7E7E705\n"
    with pytest.raises(SwarmFileError, match=r"YAML syntax error at line \d+"):
        parse_swarm_yaml(text)


@pytest.mark.parametrize("text, words", [
    ("fileversion: 3\nall: {}\n", "no 'robots' key"),
    ("- a\n- b\n", "not a YAML mapping"),
    ("fileversion: 2\nrobots: {}\n", "fileversion is 2"),
    (robots("  cf5: {enabled: true}\n"), "robot 'cf5' \\(line 3\\) has no 'uri'"),
    (robots("  cf5: {uri: radio://0/80/2M/E7E7E7E705}\n"), "robot 'cf5'.*has no 'enabled'"),
    (robots("  cf5: {enabled: maybe, uri: radio://0/80/2M/E7E7E7E705}\n"), "write true or false"),
    (robots("  cf5: {enabled: true, uri: radio://0/80/3M/E7E7E7E705}\n"),
     "robot 'cf5'.*malformed.*radio://<dongle>"),
    (robots("  cf5: {enabled: true, uri: radio://0/200/2M/E7E7E7E705}\n"), "above 125"),
    (robots("  cf5: {enabled: true, uri: http://x}\n"), "robot 'cf5'.*malformed"),
    (robots("  cf5: {enabled: true, uri: radio://0/80/2M/E7E7E7E705}\n"
            "  cf6: {enabled: true, uri: radio://0/80/2M/e7e7e7e705}\n"),
     "robot 'cf6'.*same uri.*as robot 'cf5'"),
    (robots("  cf5: {enabled: false, uri: radio://0/80/2M/E7E7E7E705}\n"), "no robot is enabled"),
    (robots("  cf5: {enabled: true, uri: radio://0/80/2M/E7E7E7E705, type: cf99}\n"),
     "type 'cf99', which robot_types does not define"),
    (robots("  cf5: {enabled: true, uri: radio://0/80/2M/E7E7E7E705,"
            " initial_position: [0, 0]}\n"), "initial_position .* must be \\[x, y, z\\]"),
    (robots("  cf5: {enabled: true, uri: radio://0/80/2M/E7E7E7E705}\n"
            "  cf5: {enabled: true, uri: radio://0/80/2M/E7E7E7E706}\n"), "listed twice"),
])
def test_that_each_mistake_names_the_robot_or_key(text, words):
    with pytest.raises(SwarmFileError, match=words):
        parse_swarm_yaml(text)


@pytest.mark.parametrize("uri, ok", [
    ("radio://0/80/2M/E7E7E7E705", True), ("radio://0/80/2M", True),
    ("radio://0/80/2M/E7E7E7E705?rate_limit=100", True), ("radio://*/80/2M/E7E7E7E705", True),
    ("usb://0", True), ("udp://127.0.0.1:19850", True),
    ("radio://0/80/2M/E7E7E7E7", False), ("radio://0/80", False), ("", False), (42, False),
])
def test_that_uris_are_checked_like_cflib_reads_them(uri, ok):
    assert (check_uri(uri) is None) == ok


def test_that_the_arena_key_is_read_and_written_back():
    from phasebal.swarmfile import parse_swarm_arena, swarm_yaml

    assert parse_swarm_arena(GOOD) is None
    text = GOOD + "arena: {min: [-3, -3.5, -0.5], max: [3, 3.5, 2]}\n"
    assert parse_swarm_arena(text) == ((-3.0, -3.5, -0.5), (3.0, 3.5, 2.0))
    assert [m.name for m in parse_swarm_yaml(text)] == ["cf5", "cf7", "sim1"]
    written = swarm_yaml([("cf1", "udp://127.0.0.1:19850", (0.0, -2.0, 0.0))],
                         ((-1.0, -2.5, -0.5), (1.0, 1.0, 2.0)), comment="two\nlines")
    assert written.startswith("# two\n# lines\n")
    assert parse_swarm_arena(written) == ((-1.0, -2.5, -0.5), (1.0, 1.0, 2.0))
    (member,) = parse_swarm_yaml(written)
    assert member.uri == "udp://127.0.0.1:19850" and member.initial_position == (0.0, -2.0, 0.0)


@pytest.mark.parametrize("arena, words", [
    ("[1, 2, 3]", "exactly 'min' and 'max'"),
    ("{min: [0, 0, 0]}", "exactly 'min' and 'max'"),
    ("{min: [0, 0], max: [1, 1, 1]}", "three finite numbers"),
    ("{min: [0, 0, .nan], max: [1, 1, 1]}", "three finite numbers"),
    ("{min: [0, 2, 0], max: [1, 1, 1]}", "y range is empty"),
])
def test_that_a_bad_arena_names_the_key_and_the_fix(arena, words):
    from phasebal.swarmfile import parse_swarm_arena

    with pytest.raises(SwarmFileError, match="arena") as err:
        parse_swarm_arena(GOOD + f"arena: {arena}\n", source="crazyflies.yaml")
    assert words in str(err.value) and str(err.value).startswith("crazyflies.yaml: ")
