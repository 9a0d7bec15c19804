"""Mission files: the examples load, and every rejection names the key to fix."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from phasebal import core
from phasebal.drone_config import mission_configs
from phasebal.mission import (
    SCHEMA,
    MissionError,
    _curve_key,
    load_mission,
    parse_mission,
    reference_markdown,
)
from phasebal.protocol import wire
from phasebal.protocol.wire import config_packets

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
PACKAGED = ROOT / "ground" / "phasebal" / "missions"
CIRCLE = (EXAMPLES / "circle_paper.toml").read_text()
ELLIPSE = (EXAMPLES / "ellipse_paper.toml").read_text()


def edit(text: str, old: str, new: str) -> str:
    assert old in text, f"fixture text {old!r} not in the example"
    return text.replace(old, new, 1)


def rejection(text: str) -> MissionError:
    with pytest.raises(MissionError) as info:
        parse_mission(text)
    return info.value


# --- the examples --------------------------------------------------------------------------------


def test_that_the_paper_circle_loads_with_the_paper_initial_errors():
    mission = load_mission(EXAMPLES / "circle_paper.toml")
    assert mission.names == ["cf1", "cf2", "cf3"]
    assert mission.curve.kind == "circle" and mission.curve.a == mission.curve.b == 1.0
    assert [round(e, 2) for e in mission.initial_e] == [0.50, 0.20, 0.41]
    assert mission.agents[2].theta == pytest.approx(math.radians(-45))
    assert mission.law.n_agents == 3 and mission.law.harmonics == 1
    assert mission.sim.duration_s == 60 and mission.sim.pose_noise == (0.0, 0.0)
    assert mission.path == EXAMPLES / "circle_paper.toml"
    assert mission.text == CIRCLE and len(mission.sha256) == 64


def test_that_the_paper_ellipse_loads_with_the_paper_initial_errors():
    mission = load_mission(EXAMPLES / "ellipse_paper.toml")
    assert (mission.curve.a, mission.curve.b) == (1.25, 1.0)
    assert [round(e, 2) for e in mission.initial_e] == [0.2, 0.5, 0.5]


def test_that_the_packaged_missions_are_identical_to_the_examples():
    shipped = sorted(p.name for p in PACKAGED.glob("*.toml"))
    assert shipped == ["circle_paper.toml", "ellipse_paper.toml"]
    for name in shipped:
        assert (PACKAGED / name).read_bytes() == (EXAMPLES / name).read_bytes(), name


def test_that_omitted_optional_keys_are_recorded_with_their_effective_values():
    mission = parse_mission(ELLIPSE)
    assert "law.u_max" in mission.defaults_applied
    assert "sim.seed" in mission.defaults_applied
    assert not any(k.endswith(".uri") for k in mission.defaults_applied)  # labels only
    params = mission.parameters()
    assert params["u_max_effective"] == pytest.approx(1.5 * 1.0 * 1.25)
    assert params["harmonics_effective"] == 1


def test_that_optional_keys_are_taken_when_given():
    text = edit(ELLIPSE, "rate_hz = 50", "rate_hz = 100\nu_max = 2.0\npeer_timeout_s = 0.25\n"
                "sampled_correction = false")
    text = edit(text, "duration_s = 60", "duration_s = 5\npose_noise_m = 0.01\n"
                "heading_noise_deg = 2\nseed = 7")
    text = edit(text, 'name = "cf1"', 'name = "cf1"\nuri = "radio://0/80/2M/E7E7E7E701"\n'
                'body = "cf1"')
    mission = parse_mission(text)
    assert mission.law.u_max == 2.0 and mission.law.peer_timeout_s == 0.25
    assert mission.law.sampled_correction is False and mission.law.rate_hz == 100
    assert mission.sim.pose_noise == pytest.approx((0.01, math.radians(2)))
    assert mission.sim.seed == 7
    assert mission.values["agents"][0]["uri"] == "radio://0/80/2M/E7E7E7E701"
    assert mission.values["agents"][1]["uri"] is None
    assert "law.u_max" not in mission.defaults_applied


def test_that_a_rotated_clockwise_splay_mission_loads():
    text = edit(ELLIPSE, 'direction = "ccw"', 'direction = "cw"')
    text = edit(text, "harmonics = 1 ", 'harmonics = "splay" ')
    text = edit(text, "heading_deg = 180", "heading_deg = 0")  # cw: the top runs towards +x
    text = edit(text, "heading_deg = 0\n\n[[agents]]\nname = \"cf3\"", "heading_deg = 180\n\n"
                "[[agents]]\nname = \"cf3\"")
    text = edit(text, "heading_deg = 90", "heading_deg = -90")
    mission = parse_mission(text)
    assert mission.curve.direction == "cw" and mission.law.harmonics == "splay"
    assert max(mission.initial_e) < 1.0


# --- rejections: (edit, key named, words of the fix) ------------------------------------------

REJECTIONS = {
    "unknown key": (ELLIPSE, "K = 0.5", "K = 0.5\ngain = 2", "law.gain", "Known keys"),
    "unknown key with a near miss": (ELLIPSE, "Kc = 1.0", "kc = 1.0", "law.kc",
                                     'Did you mean "Kc"'),
    "unknown section": (ELLIPSE, "[sim]", "[simulation]\nx = 1\n[sim]", "simulation", "sim"),
    "unknown agent key": (ELLIPSE, "heading_deg = 90", "heading_deg = 90\nz = 1",
                          "agents[2].z", "Known keys"),
    "missing law key": (ELLIPSE, "delta = 1.0             # m\n", "", "law.delta", "add delta ="),
    "missing curve key": (ELLIPSE, 'direction = "ccw"\n', "", "curve.direction", "add direction"),
    "missing ellipse axis": (ELLIPSE, "b = 1.0                 # m\n", "", "curve.b", "add b ="),
    "missing circle radius": (CIRCLE, "radius = 1.0            # m\n", "", "curve.radius",
                              "add radius ="),
    "missing sim section": (ELLIPSE, "[sim]\nduration_s = 60         # s\n", "", "sim",
                            "add a [sim] table"),
    "missing agent key": (ELLIPSE, "x = 1.75\n", "", "agents[2].x", "add x ="),
    "wrong type string for number": (ELLIPSE, "delta = 1.0", 'delta = "1.0"', "law.delta",
                                     "must be a number"),
    "wrong type heading": (ELLIPSE, "heading_deg = 90", 'heading_deg = "north"',
                           "agents[2].heading_deg", "must be a number in deg"),
    "wrong type bool for number": (ELLIPSE, "speed = 1.0", "speed = true", "law.speed",
                                   "must be a number"),
    "not finite": (ELLIPSE, "speed = 1.0", "speed = nan", "law.speed", "finite"),
    "wrong type harmonics": (ELLIPSE, "harmonics = 1 ", 'harmonics = "auto" ', "law.harmonics",
                             '"splay" or an integer'),
    "wrong type float harmonics": (ELLIPSE, "harmonics = 1 ", "harmonics = 1.0 ", "law.harmonics",
                                   '"splay" or an integer'),
    "wrong type correction": (ELLIPSE, "rate_hz = 50", "rate_hz = 50\nsampled_correction = 1",
                              "law.sampled_correction", "true or false"),
    "wrong kind": (ELLIPSE, 'kind = "ellipse"', 'kind = "square"', "curve.kind", '"circle"'),
    "wrong direction": (ELLIPSE, '"ccw"', '"clockwise"', "curve.direction", '"cw"'),
    "short centre": (ELLIPSE, "center = [0.0, 0.0]", "center = [0.0]", "curve.center",
                     "two numbers"),
    "axis on a circle": (CIRCLE, "radius = 1.0", "radius = 1.0\na = 2.0", "curve.a",
                         'give radius'),
    "radius on an ellipse": (ELLIPSE, "a = 1.25", "radius = 1.25", "curve.radius",
                             "give a, b"),
    "negative radius": (CIRCLE, "radius = 1.0", "radius = -1.0", "curve.radius", "> 0"),
    "zero duration": (ELLIPSE, "duration_s = 60", "duration_s = 0", "sim.duration_s", "> 0"),
    "negative noise": (ELLIPSE, "duration_s = 60", "duration_s = 60\npose_noise_m = -0.1",
                       "sim.pose_noise_m", ">= 0"),
    "float seed": (ELLIPSE, "duration_s = 60", "duration_s = 60\nseed = 1.5", "sim.seed",
                   "integer"),
    "duplicate name": (ELLIPSE, 'name = "cf3"', 'name = "cf1"', "agents[2].name",
                       "its own name"),
    "bad name": (ELLIPSE, 'name = "cf3"', 'name = "cf 3"', "agents[2].name", "letters"),
    "agents as one table": (ELLIPSE.split("[[agents]]")[0] + '[[agents]]\nname = "cf1"\nx = 0\n'
                            "y = 1.2\nheading_deg = 180\n", "[[agents]]", "[agents]", "agents",
                            "[[agents]]"),
    "start outside the tube": (ELLIPSE, "x = 1.75", "x = 3.75", "agents[2]",
                               "move the agent"),
    "start facing the wrong way": (ELLIPSE, "heading_deg = 90", "heading_deg = 270",
                                   "agents[2]", "heading_deg = 90 gives"),
    # Values the C core refuses, reported under the mission key.
    "C: huge radius": (CIRCLE, "radius = 1.0", "radius = 1e39", "curve.radius", "finite"),
    "C: flat ellipse": (ELLIPSE, "b = 1.0 ", "b = 20.0 ", "curve.b", "b/a within 0.1..10"),
    "C: far centre": (ELLIPSE, "center = [0.0, 0.0]", "center = [5000.0, 0.0]", "curve.center",
                      "1000 m"),
    "C: negative Kc": (ELLIPSE, "Kc = 1.0", "Kc = -1.0", "law.Kc", "> 0"),
    "C: zero delta": (ELLIPSE, "delta = 1.0", "delta = 0.0", "law.delta", "0.001..10 m"),
    "C: zero speed": (ELLIPSE, "speed = 1.0", "speed = 0.0", "law.speed", "> 0"),
    "C: fast loop": (ELLIPSE, "rate_hz = 50", "rate_hz = 5000", "law.rate_hz", "1000 Hz"),
    "C: too many harmonics": (ELLIPSE, "harmonics = 1 ", "harmonics = 40 ", "law.harmonics",
                              "0 to 32"),
    "C: u_max too low": (ELLIPSE, "rate_hz = 50", "rate_hz = 50\nu_max = 1.0", "law.u_max",
                         "speed * kappa_max = 1.25 rad/s"),
    "C: zero peer timeout": (ELLIPSE, "rate_hz = 50", "rate_hz = 50\npeer_timeout_s = 0",
                             "law.peer_timeout_s", "> 0"),
}


@pytest.mark.parametrize("case", list(REJECTIONS), ids=list(REJECTIONS))
def test_that_a_bad_mission_is_rejected_naming_the_key(case):
    text, old, new, key, fix = REJECTIONS[case]
    error = rejection(edit(text, old, new))
    assert error.key == key
    assert str(error).startswith(f"{key}: ")
    assert fix in str(error)


def test_that_no_agents_is_rejected():
    error = rejection(ELLIPSE.split("[[agents]]")[0])
    assert error.key == "agents" and "[[agents]]" in str(error)


def test_that_too_many_agents_are_rejected_naming_agents():
    agents = "".join(
        f'[[agents]]\nname = "cf{i}"\nx = {1.25 * math.cos(t):.6f}\ny = {math.sin(t):.6f}\n'
        f"heading_deg = {math.degrees(t) + 90:.6f}\n"
        for i, t in enumerate(2 * math.pi * k / 65 for k in range(65))
    )
    error = rejection(ELLIPSE.split("[[agents]]")[0] + agents)
    assert error.key == "agents" and "between 1 and 64" in str(error) and "65" in str(error)


def test_that_invalid_toml_is_a_mission_error_naming_the_file(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text(ELLIPSE + "\n[[[\n")
    with pytest.raises(MissionError) as info:
        load_mission(path)
    assert info.value.key is None
    assert str(path) in str(info.value) and "not valid TOML" in str(info.value)


def test_that_a_missing_file_is_a_mission_error(tmp_path):
    with pytest.raises(MissionError) as info:
        load_mission(tmp_path / "nothere.toml")
    assert "does not exist" in str(info.value)


def test_that_errors_from_a_file_name_the_file_and_the_key(tmp_path):
    path = tmp_path / "m.toml"
    path.write_text(edit(ELLIPSE, "delta = 1.0", 'delta = "wide"'))
    with pytest.raises(MissionError) as info:
        load_mission(path)
    assert info.value.key == "law.delta" and str(info.value).startswith(f"{path}: law.delta")


# --- the schema stays in step with the C core and the docs -----------------------------------


def _schema_keys() -> set[str]:
    return {f"{s.name}.{k.name}" for s in SCHEMA for k in s.keys} | {s.name for s in SCHEMA}


@pytest.mark.parametrize("code", range(1, 19))
def test_that_every_c_config_field_maps_to_a_mission_key(code):
    c_field = core.status_field(code)
    for kind in ("circle", "ellipse"):
        key = _curve_key(c_field, kind)
        section, _, name = key.partition(".")
        schema_key = f"{section}.{name}" if name else section
        assert schema_key in _schema_keys(), (code, c_field, kind)


def test_that_circle_semi_axes_map_to_the_radius():
    assert _curve_key("curve.a", "circle") == "curve.radius"
    assert _curve_key("curve.b", "circle") == "curve.radius"
    assert _curve_key("curve.a", "ellipse") == "curve.a"


def test_that_docs_mission_md_holds_the_generated_key_reference():
    doc = (ROOT / "docs" / "MISSION.md").read_text()
    begin, end = "<!-- BEGIN GENERATED KEY REFERENCE -->\n", "<!-- END GENERATED KEY REFERENCE -->"
    assert doc[doc.index(begin) + len(begin): doc.index(end)] == reference_markdown()


def test_that_docs_list_every_optional_key_with_its_default():
    doc = (ROOT / "docs" / "MISSION.md").read_text()
    optional = [f"{s.name}.{k.name}" for s in SCHEMA if not s.array for k in s.keys
                if not k.required]
    for key in optional:
        assert f"`{key}`" in doc, key


# --- every problem at once ------------------------------------------------------------------


def test_that_three_bad_headings_are_reported_at_once_each_with_its_fix():
    text = edit(CIRCLE, "heading_deg = 90", "heading_deg = 270")
    text = edit(text, "heading_deg = 180", "heading_deg = 0")
    text = edit(text, "heading_deg = -45", "heading_deg = 135")
    error = rejection(text)
    assert [p.key for p in error.problems] == ["agents[0]", "agents[1]", "agents[2]"]
    lines = str(error).splitlines()
    assert len(lines) == 3
    for line, key in zip(lines, ("agents[0]", "agents[1]", "agents[2]"), strict=True):
        assert line.startswith(f"{key}: ") and "gives |e|" in line and "heading_deg =" in line


def test_that_schema_problems_in_every_section_are_reported_at_once():
    # One independent mistake per section, taken from the single-problem table above.
    cases = ["unknown key", "missing curve key", "zero duration", "wrong type heading",
             "bad name"]
    text = ELLIPSE
    for case in cases:
        _, old, new, _, _ = REJECTIONS[case]
        text = edit(text, old, new)
    error = rejection(text)
    reported = {p.key: str(p) for p in error.problems}
    for case in cases:
        _, _, _, key, fix = REJECTIONS[case]
        assert key in reported and fix in reported[key], (case, reported)
    assert len(str(error).splitlines()) == len(error.problems) == len(cases)


def test_that_a_refused_value_and_an_independent_start_problem_are_both_reported():
    text = edit(ELLIPSE, "duration_s = 60", "duration_s = 60\nseed = 1.5")
    text = edit(text, "heading_deg = 90", "heading_deg = 270")
    error = rejection(text)
    assert [p.key for p in error.problems] == ["sim.seed", "agents[2]"]


def test_that_a_misspelled_required_key_is_reported_once_not_also_as_missing():
    error = rejection(edit(ELLIPSE, "Kc = 1.0", "kc = 1.0"))
    assert [p.key for p in error.problems] == ["law.kc"]
    error = rejection(edit(ELLIPSE, "[sim]", "[simm]"))
    assert [p.key for p in error.problems] == ["simm"]


def test_that_a_value_refused_by_the_schema_does_not_also_fail_the_rules_that_use_it():
    # delta refused: the start check (which needs it) is skipped, not reported as a consequence.
    error = rejection(edit(ELLIPSE, "delta = 1.0", 'delta = "wide"'))
    assert [p.key for p in error.problems] == ["law.delta"]


def test_that_every_problem_of_a_file_names_the_file(tmp_path):
    path = tmp_path / "m.toml"
    text = edit(CIRCLE, "heading_deg = 90", "heading_deg = 270")
    path.write_text(edit(text, "delta = 1.0", "delta = 1.0\nbogus = 1"))
    with pytest.raises(MissionError) as info:
        load_mission(path)
    lines = str(info.value).splitlines()
    assert len(lines) == 2 and all(line.startswith(f"{path}: ") for line in lines)
    assert info.value.key == "law.bogus"


@pytest.mark.parametrize(("key", "bound"), [
    ("std_max_m", wire.POSITION_STD_MAX_MM / 1000.0),
    ("health_timeout_s", wire.HEALTH_TIMEOUT_MAX_MS / 1000.0),
    ("min_base_stations", wire.MAX_BASE_STATIONS),
])
def test_that_the_positioning_bounds_are_the_wires(key, bound):
    # The loader's upper bound is PB_CFG_POSITIONING_RANGE's: a mission at it is sent (the
    # codec's own check passes); just past it is refused by the loader naming the key, not
    # by the codec later.
    def text(value) -> str:
        return (CIRCLE + "\n[safety]\narena_min = [-3.0, -3.0, 0.0]\narena_max = [3.0, 3.0, 2.0]\n"
                f'\n[positioning]\nsystem = "lighthouse"\n{key} = {value}\n')

    mission = parse_mission(text(bound))
    for cfg in mission_configs(mission, 7):
        assert config_packets(cfg, wire.Sender())
    past = bound + 1 if key == "min_base_stations" else bound * 1.001
    assert f"positioning.{key}" in str(rejection(text(past)))
