"""The positioning preflight against virtual drones: each failing drone named, with reason and fix.

The readings are the virtual drones' own params and logs (the firmware's names),
read here without a radio; test_fly_positioning.py reads them over cflib.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from phasebal.flight.positioning import (
    DECK_PARAMS,
    LOG_VARIABLES,
    PositioningReading,
    check_positioning,
    describe,
)
from phasebal.mission import parse_mission
from phasebal.swarm.app_instance import AppInstance
from phasebal.swarm.positioning import (
    BaseStation,
    DronePositioning,
    PositioningSettings,
    default_room,
)

ROOT = Path(__file__).resolve().parents[2]
CIRCLE = (ROOT / "examples" / "circle_paper.toml").read_text()
ARENA = ((-3.0, -3.0, -0.5), (3.0, 3.0, 2.0))


def mission(system: str, extra: str = ""):
    return parse_mission(CIRCLE + f'\n[positioning]\nsystem = "{system}"\n{extra}\n'
                         f"[safety]\narena_min = {list(ARENA[0])}\narena_max = {list(ARENA[1])}\n")


class Room:
    """Three virtual drones with a deck, standing on pads."""

    def __init__(self, settings: PositioningSettings | None, n: int = 3, settle_ms: int = 1500):
        self.drones, self.models = [], []
        for k in range(n):
            d = AppInstance(k + 1, boot_tick=3000 + 17 * k)
            self.models.append(DronePositioning(d, settings, seed=k) if settings else None)
            d.place(-1.0 + k, -2.0, 0.0, 0.0)
            d.start()
            self.drones.append(d)
        self.advance(settle_ms)

    def advance(self, ms: int) -> None:
        for d in self.drones:
            d.advance(ms)

    def readings(self, system: str) -> list[PositioningReading]:
        out = []
        for k, d in enumerate(self.drones):
            values = {n: d.param_get(n) for n in DECK_PARAMS[system]}
            values.update({n: d.log_get(n) for n in LOG_VARIABLES[system]})
            out.append(PositioningReading(f"cf{k + 1}", values))
        return out

    def estimates(self) -> dict[str, tuple[float, float, float]]:
        return {f"cf{k + 1}": tuple(d.log_get(f"stateEstimate.{a}") for a in "xyz")
                for k, d in enumerate(self.drones)}

    def close(self) -> None:
        for d in self.drones:
            d.close()


@pytest.fixture
def lighthouse():
    room = Room(default_room("lighthouse", *ARENA))
    yield room
    room.close()


def test_that_a_lighthouse_swarm_in_view_of_two_base_stations_passes(lighthouse):
    m = mission("lighthouse")
    assert check_positioning(m, lighthouse.readings("lighthouse"), lighthouse.estimates()) == []


def test_that_an_occluded_base_station_names_the_drone_and_the_channel(lighthouse):
    lighthouse.models[1].block(1)
    lighthouse.advance(500)
    problems = check_positioning(mission("lighthouse"), lighthouse.readings("lighthouse"))
    assert [p.drone for p in problems] == ["cf2"]
    assert "1 base station(s) active" in problems[0].reason
    assert "needs 2" in problems[0].reason
    assert "channel(s) 2" in problems[0].fix
    # With one base station allowed, the same room flies.
    m = mission("lighthouse", "min_base_stations = 1")
    assert check_positioning(m, lighthouse.readings("lighthouse")) == []


def test_that_missing_geometry_and_calibration_are_named_with_their_fix():
    room = Room(PositioningSettings("lighthouse", base_stations=(
        BaseStation(-3.5, -3.5, 2.5), BaseStation(3.5, 3.5, 2.5, geometry=False,
                                                  calibration=False))), n=1)
    try:
        problems = check_positioning(mission("lighthouse"), room.readings("lighthouse"))
        text = describe(problems)
        assert "cf1: base station geometry missing" in text
        assert "cfclient's Lighthouse tab" in text and "LighthouseConfigWriter" in text
        assert "calibration missing for channel(s) 2" in text
        assert len(problems) == 2  # no third line repeating the consequence
    finally:
        room.close()


def test_that_a_drone_without_the_deck_is_refused_by_name():
    room = Room(None, n=2)  # MoCap drones: no deck fitted
    try:
        problems = check_positioning(mission("lighthouse"), room.readings("lighthouse"))
        assert [p.drone for p in problems] == ["cf1", "cf2"]
        assert "no Lighthouse deck found (deck.bcLighthouse4 = 0)" in problems[0].reason
        assert "fit the Lighthouse deck" in problems[0].fix
        problems = check_positioning(mission("loco"), room.readings("loco"))
        assert "no Loco deck found (deck.bcLoco = 0)" in problems[0].reason
    finally:
        room.close()


def test_that_a_firmware_without_the_deck_params_is_refused():
    reading = PositioningReading("cf1", {"kalman.varX": 1e-6})
    (problem,) = check_positioning(mission("loco"), [reading])
    assert "reports no Loco deck (deck.bcLoco is not a parameter)" in problem.reason


def test_that_an_unconverged_estimator_and_an_estimate_outside_the_arena_are_refused(lighthouse):
    lighthouse.drones[0].param_set("kalman.resetEstimation", 1)
    lighthouse.advance(1)
    estimates = lighthouse.estimates()
    estimates["cf3"] = (0.0, 3.4, 0.0)
    problems = check_positioning(mission("lighthouse"), lighthouse.readings("lighthouse"),
                                 estimates)
    assert [p.drone for p in problems] == ["cf1", "cf3"]
    assert "has not converged" in problems[0].reason
    assert "half of positioning.std_max_m = 0.1 m" in problems[0].reason
    assert "outside the arena box" in problems[1].reason
    lighthouse.advance(1000)  # the estimator converges again
    assert check_positioning(mission("lighthouse"), lighthouse.readings("lighthouse")) == []


def test_that_loco_tdoa_passes_and_fails_on_its_measurement_rate():
    room = Room(default_room("loco", *ARENA))
    try:
        assert check_positioning(mission("loco"), room.readings("loco"), room.estimates()) == []
        room.models[2].block_all()
        room.advance(1000)
        problems = check_positioning(mission("loco"), room.readings("loco"))
        assert problems[0].drone == "cf3"
        assert "receives 0 TDoA measurements/s (tdoaEngine.stEst, TDoA 2)" in problems[0].reason
    finally:
        room.close()


def test_that_twr_is_refused_for_a_swarm_and_counts_anchors_for_one_drone():
    room = Room(default_room("loco", *ARENA, loco_mode="twr"), n=2)
    try:
        problems = check_positioning(mission("loco"), room.readings("loco"))
        assert [p.drone for p in problems] == ["cf1", "cf2"]
        assert "positions one Crazyflie only" in problems[0].reason
        assert "TDoA 2 or TDoA 3" in problems[0].fix
        single = room.readings("loco")[:1]
        assert check_positioning(mission("loco"), single) == []
        for i in range(5):
            room.models[0].block(i)
        room.advance(500)
        (problem,) = check_positioning(mission("loco"), room.readings("loco")[:1])
        assert "only 3 anchor(s) ranging" in problem.reason
    finally:
        room.close()


def test_that_mocap_missions_have_no_positioning_preflight(lighthouse):
    m = parse_mission(CIRCLE)
    assert check_positioning(m, lighthouse.readings("lighthouse")) == []


def test_that_the_live_view_shows_each_drones_own_positioning(lighthouse):
    import math

    from phasebal.flight.live import DroneRow, render
    from phasebal.flight.positioning import describe_reading
    from rich.console import Console

    lighthouse.models[0].block(1)
    lighthouse.advance(500)
    text = [describe_reading(r) for r in lighthouse.readings("lighthouse")]
    assert text[0].endswith(" mm, 1 BS") and text[1].endswith(" mm, 2 BS")
    rows = [DroneRow(n, "RUN", 4.0, 0.1, 2.1, 100.0, math.nan, "none", position=t)
            for n, t in zip(("cf1", "cf2", "cf3"), text, strict=True)]
    console = Console(width=140, record=True)
    console.print(render("run", 12.0, rows))
    out = console.export_text()
    assert "position" in out and "pose age" not in out and "1 BS" in out
