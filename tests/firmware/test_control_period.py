"""The app's control period: whole 1 ms ticks, 2 to 20 (law.rate_hz = 1000/k Hz, 50 to 500 Hz).

A truncated period (1000 / rate_hz cut to whole ms) ran 400 Hz at 500 Hz and
600 Hz at 1 kHz while the virtual heading integrated with the law's period:
the drones ended 0.2-0.4 m off the curve. Here: the ground and the app agree on
which rates the app runs, every supported rate flies like the bare law, and a
mission at another rate is refused at load with one line.
"""

from __future__ import annotations

import dataclasses
import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "app"))
from app_flights import ELLIPSE, limits, make_world
from phasebal.cli import app
from phasebal.drone_config import APP_PERIOD_MS, APP_PERIOD_TOLERANCE_MS, app_period_ms
from phasebal.sim import AgentStart, simulate
from phasebal.swarm import AppSettings, P2PSettings, SimulatedWorld, gap_error
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[2]
APP_C = ROOT / "firmware/app_phasebal/src/app_phasebal.c"
EXAMPLES = ROOT / "examples"
RESULT_CONFIG_INVALID, ERR_RATE = 5, 64
#: Tolerances of the app-stack tests (tests/app/test_paper_missions.py): final gap
#: error (rad), and the tube error at the end against the bare law's (m).
GAP_BOUND, END_E_BOUND_M = 0.02, 0.05
RUN_S = 20.0

#: Rates on both sides of every edge of the rule, float-rounding cases included.
RATES = [7.0, 1000 / 20.4, 49.99, 50.0, 1000 / 19.5, 1000 / 19, 62.5, 66.6667, 100.0, 333.3,
         333.333, 1000 / 3, 400.0, 500.0, 500.5, 600.0, 1000.0]


def _define(name: str) -> float:
    match = re.search(rf"#define {name} ([0-9.]+)u?f?\b", APP_C.read_text())
    assert match, f"{name} not in {APP_C}"
    return float(match.group(1))


def test_that_the_ground_and_the_app_source_define_the_same_period_range():
    assert APP_PERIOD_MS == (_define("CONTROL_PERIOD_MIN_MS"), _define("CONTROL_PERIOD_MAX_MS"))
    assert APP_PERIOD_TOLERANCE_MS == pytest.approx(_define("CONTROL_PERIOD_TOLERANCE_MS"))


def test_that_the_app_accepts_exactly_the_rates_the_ground_accepts():
    accepted = {r for r in RATES if app_period_ms(r) is not None}
    assert {50.0, 62.5, 100.0, 333.333, 1000 / 3, 500.0} <= accepted
    assert not accepted & {7.0, 49.99, 333.3, 400.0, 500.5, 600.0, 1000.0}
    world = make_world("ellipse")
    try:
        world.advance(100)
        for rate in RATES:
            world.law = dataclasses.replace(ELLIPSE["law"], rate_hz=rate)
            world.upload(0)
            world.advance(300)
            ack = [p for p in world.received[0] if p.name == "PB_CONFIG_ACK"][-1]
            if rate in accepted:
                assert ack["result"] == 0, (rate, ack)
            else:
                assert (ack["result"], ack["detail"]) == (RESULT_CONFIG_INVALID, ERR_RATE), rate
    finally:
        world.close()


def _bare(law):
    starts = [AgentStart(f"a{i}", *s) for i, s in enumerate(ELLIPSE["starts"])]
    result = simulate(law, starts, RUN_S)
    end_e = float(np.max(result.e[result.t > result.t[-1] - 5.0]))
    return end_e, gap_error(list(result.psi[-1]))


def _app(law, mode):
    world = SimulatedWorld(law, ELLIPSE["starts"], settings=AppSettings(limits(heading_mode=mode)),
                           p2p=P2PSettings(loss=0.0), seed=1)
    try:
        result = world.fly(RUN_S)
    finally:
        world.close()
    run = [r for r in result.rows if r["state"] == "RUN"]
    last = max(r["t"] for r in run)
    end_e = max(r["e"] for r in run if r["t"] > last - 5.0)
    # The last telemetry instant that every agent has a row for (their rows interleave).
    n = len(ELLIPSE["starts"])
    by_t: dict[float, dict[str, float]] = {}
    for r in run:
        by_t.setdefault(r["t"], {})[r["agent"]] = r["psi"]
    final = by_t[max(t for t, rows in by_t.items() if len(rows) == n)]
    return end_e, gap_error(list(final.values())), max(r["e"] for r in run)


@pytest.mark.parametrize("k", [2, 3, 7, 13, 15, 17, 20])
def test_that_every_supported_rate_flies_the_virtual_heading_like_the_bare_law(k):
    # 1000/3 and 1000/7 Hz are not whole in Hz or in float: the period must still be k ticks.
    law = dataclasses.replace(ELLIPSE["law"], rate_hz=1000.0 / k)
    bare_e, bare_gap = _bare(law)
    end_e, gap, max_e = _app(law, "virtual")
    assert gap < GAP_BOUND and bare_gap < GAP_BOUND, (gap, bare_gap)
    assert abs(end_e - bare_e) < END_E_BOUND_M, f"{1000 / k:g} Hz: |e| {end_e:.3f} m at the end"
    assert max_e < 0.6 and math.isfinite(max_e)


def _mission(tmp_path: Path, rate: str) -> Path:
    text = (EXAMPLES / "circle_paper.toml").read_text()
    assert "rate_hz = 50" in text
    parts = text.replace("rate_hz = 50", f"rate_hz = {rate}", 1).split("[[agents]]")
    text = parts[0] + "".join(f'[[agents]]\nuri = "radio://0/80/2M/E7E7E7E70{i}"{part}'
                              for i, part in enumerate(parts[1:], start=1))
    text += "\n[safety]\narena_min = [-3.5, -3.5, -0.5]\narena_max = [3.5, 3.5, 2.0]\n"
    path = tmp_path / "mission.toml"
    path.write_text(text)
    return path


def _one_line_refusal(result, rate: str) -> None:
    assert result.exit_code == 2, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    lines = [ln for ln in result.output.splitlines() if ln.strip()]
    assert len(lines) == 1 and "Traceback" not in result.output, result.output
    assert "law.rate_hz" in lines[0] and f"{rate} Hz" in lines[0]
    assert "50 to 500 Hz" in lines[0]


@pytest.mark.parametrize("rate", ["7", "400", "600"])
def test_that_sim_app_stack_and_fly_refuse_a_rate_the_app_does_not_run(tmp_path, rate):
    mission = _mission(tmp_path, rate)
    runner = CliRunner()
    out = tmp_path / "run"
    sim = runner.invoke(app, ["sim", str(mission), "--stack", "app", "--out", str(out)])
    _one_line_refusal(sim, rate)
    assert not out.exists(), "nothing is written for a refused mission"
    fly = runner.invoke(app, ["fly", str(mission), "--mocap", "mock:cf1(0,0,0,1,0,0,0)",
                              "--out", str(tmp_path / "fly")])
    _one_line_refusal(fly, rate)


def test_that_the_bare_law_still_runs_a_rate_the_app_does_not(tmp_path):
    result = CliRunner().invoke(app, ["sim", str(_mission(tmp_path, "7")), "--stack", "law",
                                      "--out", str(tmp_path / "run")])
    assert result.exit_code == 0, result.output
