"""`phasebal sim --stack app`: the whole app in the loop, same outputs plus a state column."""

import csv
import json
from pathlib import Path

from phasebal.cli import app
from typer.testing import CliRunner

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_that_the_app_stack_flies_the_paper_circle_from_takeoff_to_landing(tmp_path):
    out = tmp_path / "run"
    result = CliRunner().invoke(
        app, ["sim", str(EXAMPLES / "circle_paper.toml"), "--out", str(out), "--stack", "app"]
    )
    assert result.exit_code == 0, result.output
    with open(out / "telemetry.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0])[:8] == ["t", "agent", "x", "y", "theta", "psi", "u", "e"]
    assert "state" in rows[0]
    states = [r["state"] for r in rows]
    for state in ("TAKEOFF", "GOTO_START", "HOLD", "RUN", "LANDING"):
        assert state in states, state
    summary = json.loads((out / "summary.json").read_text())
    assert summary["stack"] == "app"
    assert summary["max_e_over_delta"] < 1.0
    assert summary["max_gap_error_final"] < 0.02
    for name in ("trajectories.png", "turn_rates.png", "phase_gaps.png"):
        assert (out / name).stat().st_size > 1000
