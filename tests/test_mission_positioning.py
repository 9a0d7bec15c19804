"""Mission keys of positioning without MoCap: [positioning] and safety.ground_link."""

from __future__ import annotations

from pathlib import Path

import pytest
from phasebal.mission import MissionError, parse_mission

ROOT = Path(__file__).resolve().parents[1]
CIRCLE = (ROOT / "examples" / "circle_paper.toml").read_text()


def with_tables(extra: str) -> str:
    return CIRCLE + "\n" + extra + "\n"


def problems(text: str) -> dict[str, str]:
    with pytest.raises(MissionError) as info:
        parse_mission(text)
    return {p.key: p.reason for p in info.value.problems}


def test_that_a_mission_without_the_section_flies_with_mocap_and_says_so():
    m = parse_mission(CIRCLE)
    assert m.values["positioning"] == {"system": "mocap"}
    assert m.values["safety"]["ground_link"] == "required"
    assert "positioning.system" in m.defaults_applied
    assert "safety.ground_link" in m.defaults_applied
    # The thresholds of the onboard systems do not belong to a MoCap mission.
    assert "positioning.std_max_m" not in m.defaults_applied
    assert m.parameters()["positioning"] == {"system": "mocap"}


def test_that_lighthouse_takes_its_defaults_and_the_keys_given():
    m = parse_mission(with_tables('[positioning]\nsystem = "lighthouse"\n'))
    assert m.values["positioning"] == {"system": "lighthouse", "std_max_m": 0.1,
                                       "health_timeout_s": 0.5, "min_base_stations": 2}
    m = parse_mission(with_tables('[positioning]\nsystem = "lighthouse"\nstd_max_m = 0.05\n'
                                  "health_timeout_s = 1\nmin_base_stations = 1\n"
                                  '[safety]\nground_link = "optional"\n'))
    assert m.values["positioning"]["std_max_m"] == 0.05
    assert m.values["positioning"]["min_base_stations"] == 1
    assert m.values["safety"]["ground_link"] == "optional"
    assert "positioning.std_max_m" not in m.defaults_applied


def test_that_loco_has_no_base_stations_and_mocap_has_no_thresholds():
    found = problems(with_tables('[positioning]\nsystem = "loco"\nmin_base_stations = 2\n'))
    assert 'only applies with system = "lighthouse"' in found["positioning.min_base_stations"]
    assert "std_max_m, health_timeout_s" in found["positioning.min_base_stations"]
    found = problems(with_tables("[positioning]\nstd_max_m = 0.1\n"))
    assert ('only applies with system = "lighthouse" or "loco"'
            in found["positioning.std_max_m"])


def test_that_every_bad_value_is_named_with_its_fix_at_once():
    found = problems(with_tables('[positioning]\nsystem = "gps"\n[safety]\nground_link = "no"\n'))
    assert set(found) == {"positioning.system", "safety.ground_link"}
    assert '"mocap" or "lighthouse" or "loco"' in found["positioning.system"]
    assert '"required" or "optional"' in found["safety.ground_link"]
    found = problems(with_tables('[positioning]\nsystem = "lighthouse"\nmin_base_stations = 0\n'
                                 "std_max_m = -1\nhealth_timeout_s = true\n"))
    assert set(found) == {"positioning.min_base_stations", "positioning.std_max_m",
                          "positioning.health_timeout_s"}
    assert "an integer 1..16" in found["positioning.min_base_stations"]


def test_that_a_mocap_source_is_refused_for_a_system_that_streams_no_poses():
    found = problems(with_tables('[positioning]\nsystem = "loco"\n'
                                 '[mocap]\nkind = "qtm"\naddress = "10.0.0.1"\n'))
    assert list(found) == ["mocap.kind"]
    assert '"loco"' in found["mocap.kind"] and "remove the [mocap] section" in found["mocap.kind"]
