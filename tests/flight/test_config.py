"""[flight], [safety], [mocap]: one mapping to the wire configuration and to the app simulation."""

from __future__ import annotations

import pytest
from conftest import mission_text
from phasebal.drone_config import FlightConfigError, flight_limits, mission_configs
from phasebal.flight.config import flight_plan
from phasebal.mission import MissionError, parse_mission
from phasebal.protocol import config_parts
from phasebal.swarm import AppSettings


def _mission(**kw):
    return parse_mission(mission_text("circle_paper", **kw))


def test_that_flight_and_safety_keys_reach_the_wire_configuration():
    m = _mission(flight="height_m = 0.8\npose_rate_hz = 50",
                 safety="heartbeat_timeout_s = 0.5\ntube_margin_m = 0.2\nbattery_min_v = 3.4\n"
                        "mocap_timeout_s = 0.25")
    cfgs = mission_configs(m, 77)
    assert [c.agent_index for c in cfgs] == [0, 1, 2]
    parts = dict(config_parts(cfgs[1]))
    assert parts["PB_CFG_FLIGHT"]["height"] == 0.8
    assert parts["PB_CFG_SAFETY"]["heartbeat_timeout_ms"] == 500
    assert parts["PB_CFG_SAFETY"]["mocap_timeout_ms"] == 250
    assert parts["PB_CFG_SAFETY"]["tube_margin_mm"] == 200
    assert parts["PB_CFG_SAFETY"]["battery_min_mv"] == 3400
    assert parts["PB_CFG_SAFETY"]["arena_min_x"] == -3500
    assert parts["PB_CFG_START"]["start_x"] == pytest.approx(0.0)  # cf2 starts at (0, 1.2)
    s = flight_limits(m)
    assert (s.height, s.heartbeat_timeout_s, s.tube_margin_m, s.battery_min_v,
            s.mocap_timeout_s) == (0.8, 0.5, 0.2, 3.4, 0.25)
    assert s.arena_min == (-3.5, -3.5, -0.5)
    assert all(c.limits == s for c in cfgs) and flight_plan(m).limits == s
    assert flight_plan(m).heartbeat_period_s == pytest.approx(0.125)


def test_that_the_maneuver_defaults_to_the_simulated_duration():
    m = parse_mission(mission_text("circle_paper").replace("maneuver_s = 25\n", ""))
    assert flight_plan(m).maneuver_s == 60.0
    assert "flight.maneuver_s" in m.defaults_applied


def test_that_a_flight_needs_an_arena_but_the_simulation_derives_one():
    m = parse_mission(mission_text("circle_paper").split("[safety]")[0])
    with pytest.raises(FlightConfigError, match="arena"):
        mission_configs(m, 1)
    assert flight_limits(m).arena_min is None  # SimulatedWorld derives its arena


def test_that_the_flight_timing_reaches_the_wire_and_the_simulation():
    m = _mission(flight="takeoff_s = 3.0\nland_s = 4.5\ngoto_speed = 1.25")
    timing = dict(config_parts(mission_configs(m, 5)[2]))["PB_CFG_TIMING"]
    # The run limit: the 25 s maneuver plus the 5 s margin (a tenth of 25 s is less).
    assert timing == dict(takeoff_s=3.0, land_s=4.5, goto_speed=1.25, run_limit_s=30.0,
                          mission_id=5)
    s = flight_limits(m)
    assert (s.takeoff_s, s.land_s, s.goto_speed, s.run_limit_s) == (3.0, 4.5, 1.25, 30.0)


def test_that_the_run_limit_grows_with_long_maneuvers_and_is_bounded():
    assert flight_limits(_mission(maneuver_s=200)).run_limit_s == pytest.approx(220.0)
    long = _mission(maneuver_s=3400)
    for build in (lambda: mission_configs(long, 1), lambda: flight_limits(long)):
        with pytest.raises(FlightConfigError, match="flight.maneuver_s"):
            build()


def test_that_the_flight_timing_defaults_to_the_documented_values():
    m = _mission()
    timing = dict(config_parts(mission_configs(m, 5)[0]))["PB_CFG_TIMING"]
    assert (timing["takeoff_s"], timing["land_s"], timing["goto_speed"]) == (2.0, 2.5, 0.5)
    for key in ("takeoff_s", "land_s", "goto_speed"):
        assert f"flight.{key}" in m.defaults_applied


@pytest.mark.parametrize(
    "key,value",
    [("takeoff_s", 0.4), ("takeoff_s", 10.5), ("land_s", 0.0), ("land_s", 12),
     ("goto_speed", 0.05), ("goto_speed", 2.5)],
)
def test_that_timing_outside_the_wire_range_is_refused_naming_the_key(key, value):
    with pytest.raises(MissionError, match=rf"flight\.{key}: must be a number") as err:
        _mission(flight=f"{key} = {value}")
    assert err.value.key == f"flight.{key}"


@pytest.mark.parametrize("key,value", [("takeoff_s", 0.5), ("takeoff_s", 10), ("land_s", 10.0),
                                       ("goto_speed", 0.1), ("goto_speed", 2.0)])
def test_that_timing_at_the_range_ends_is_accepted_and_sent(key, value):
    m = _mission(flight=f"{key} = {value}")
    assert dict(config_parts(mission_configs(m, 5)[0]))["PB_CFG_TIMING"][key] == value
    from phasebal.protocol import Sender, config_packets

    assert len(config_packets(mission_configs(m, 5)[0], Sender())) == 8  # 7 parts + commit


def test_that_cross_key_rules_name_the_key():
    with pytest.raises(MissionError, match="flight.height_m"):
        _mission(flight="height_m = 2.5")
    with pytest.raises(MissionError, match="flight.telemetry_hz"):
        _mission(flight="telemetry_hz = 5")
    with pytest.raises(MissionError, match="mocap.address"):
        parse_mission(mission_text("circle_paper") + '\n[mocap]\nkind = "qtm"\n')
    with pytest.raises(MissionError, match="safety.arena_max"):
        parse_mission(mission_text("circle_paper").replace("arena_max = [3.5, 3.5, 2.0]",
                                                           "arena_max = [3.5, -4.0, 2.0]"))


def test_that_sim_stack_app_takes_its_settings_from_the_same_keys(tmp_path, monkeypatch):
    import phasebal.swarm as swarm
    from phasebal import cli

    seen = {}

    def fake(mission, settings=None, run_s=None, **kw):
        seen["settings"], seen["run_s"] = settings, run_s
        raise RuntimeError("stop here")

    monkeypatch.setattr(swarm, "run_app_mission", fake)
    m = _mission(flight="height_m = 0.7", safety="heartbeat_timeout_s = 0.6")
    with pytest.raises(RuntimeError, match="stop here"):
        cli.run_app_sim(m, tmp_path, show_progress=False)
    assert seen["settings"] == AppSettings(flight_limits(m)) and seen["run_s"] == 25


def test_that_the_limits_have_no_defaults_of_their_own():
    """The mission schema holds every default: the record, the codec and the world have none."""
    import dataclasses

    from phasebal.protocol import FlightLimits, MissionConfig

    for record in (FlightLimits, MissionConfig):
        defaulted = [f.name for f in dataclasses.fields(record)
                     if f.default is not dataclasses.MISSING
                     or f.default_factory is not dataclasses.MISSING]
        assert not defaulted, f"{record.__name__} has defaults of its own: {defaulted}"
    world_settings = {f.name for f in dataclasses.fields(AppSettings)}
    assert world_settings == {"limits", "pads", "mission_id"}  # no limit outside the record


def test_that_a_mission_without_limit_keys_gets_the_schema_defaults():
    from phasebal.mission import LAW, SAFETY

    m = parse_mission(mission_text("circle_paper").split("[safety]")[0])
    s = flight_limits(m)
    defaults = {k.name: k.default for k in SAFETY.keys}
    assert (s.battery_min_v, s.tube_margin_m, s.mocap_timeout_s, s.heartbeat_timeout_s) == (
        defaults["battery_min_v"], defaults["tube_margin_m"], defaults["mocap_timeout_s"],
        defaults["heartbeat_timeout_s"])
    assert s.heading_mode == next(k.default for k in LAW.keys if k.name == "heading_mode")
    assert s.positioning == "mocap"
    assert (s.std_max_m, s.health_timeout_s, s.min_base_stations) == (None, None, None)
