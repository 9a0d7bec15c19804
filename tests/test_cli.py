"""The phasebal command: simulate the paper's missions, the demo, and user errors."""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import phasebal
import pytest
from phasebal.cli import app
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
HEADER = "t,agent,x,y,theta,psi,u,e"
SUMMARY_KEYS = {
    "order_parameter_final",
    "max_gap_error_final",
    "max_e_over_delta",
    "t_balanced_s",
    "agents",
    "final_gaps_rad",
    "max_e_final_m",
    "u_last_window",
    "u_max_effective",
    "parameters",
}
#: MATH.md reference (continuous time): |p| stays < 0.01 after, max |e| stays < 0.01 m after.
REFERENCE_SETTLE_S = {"circle_paper": (8.9, 9.8), "ellipse_paper": (11.0, 12.2)}

runner = CliRunner()


def run(*args: str):
    return runner.invoke(app, list(args), catch_exceptions=False)


@pytest.fixture(scope="module", params=["circle_paper", "ellipse_paper"])
def paper_run(request, tmp_path_factory):
    out = tmp_path_factory.mktemp(request.param) / "run"
    result = run("sim", str(EXAMPLES / f"{request.param}.toml"), "--out", str(out))
    return request.param, out, result


def test_that_sim_succeeds_and_writes_the_run_files(paper_run):
    _, out, result = paper_run
    assert result.exit_code == 0, result.output
    for name in ("telemetry.csv", "summary.json"):
        assert (out / name).stat().st_size > 0
    for name in ("trajectories.png", "turn_rates.png", "phase_gaps.png"):
        data = (out / name).read_bytes()
        assert data.startswith(PNG_MAGIC) and len(data) > 10_000, name
    assert str(out) in result.output and "max gap error at end" in result.output


def test_that_the_telemetry_has_the_header_and_at_least_20_rows_per_second_per_agent(paper_run):
    _, out, _ = paper_run
    with (out / "telemetry.csv").open() as f:
        assert f.readline().rstrip("\n") == HEADER
        f.seek(0)
        times = defaultdict(list)
        for row in csv.DictReader(f):
            times[row["agent"]].append(float(row["t"]))
    assert sorted(times) == ["cf1", "cf2", "cf3"]
    for t in times.values():
        assert (len(t) - 1) / (t[-1] - t[0]) >= 20
        assert t[-1] == pytest.approx(60.0)


def test_that_the_paper_results_hold(paper_run):
    name, out, _ = paper_run
    summary = json.loads((out / "summary.json").read_text())
    assert SUMMARY_KEYS <= set(summary)
    assert summary["final_gaps_rad"] == pytest.approx([2 * math.pi / 3] * 3, abs=1e-3)
    assert summary["max_gap_error_final"] < 1e-3
    assert summary["order_parameter_final"] < 1e-3
    assert summary["max_e_over_delta"] < 1
    assert summary["max_e_over_delta"] == pytest.approx(0.5, abs=0.011)  # never above 0.51
    assert summary["t_balanced_s"] is not None and summary["t_balanced_s"] < 30
    order_s, tube_s = REFERENCE_SETTLE_S[name]
    assert summary["t_order_settled_s"] == pytest.approx(order_s, abs=0.5)
    assert summary["t_tube_settled_s"] == pytest.approx(tube_s, abs=0.5)
    assert {n: round(a["initial_e"], 2) for n, a in summary["agents"].items()} == (
        {"cf1": 0.5, "cf2": 0.2, "cf3": 0.41} if name == "circle_paper"
        else {"cf1": 0.2, "cf2": 0.5, "cf3": 0.5}
    )
    params = summary["parameters"]
    assert params["harmonics_effective"] == 1
    assert params["u_max_effective"] == pytest.approx(1.5 * params["kappa_max"])
    assert "law.u_max" in params["defaults_applied"]


def test_that_sim_paper_circle_is_the_bare_law_demo(tmp_path):
    out = tmp_path / "run"
    result = run("sim", "--paper", "circle", "--out", str(out))
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["parameters"]["curve"]["kind"] == "circle"
    assert summary["max_gap_error_final"] < 1e-3
    assert (out / "trajectories.png").read_bytes().startswith(PNG_MAGIC)


def test_that_sim_needs_exactly_one_of_a_mission_and_paper(tmp_path):
    result = run("sim", "--out", str(tmp_path / "run"))
    assert result.exit_code == 2 and "--paper" in result.output


def test_that_demo_flies_three_virtual_crazyflies_through_cflib_and_reports(tmp_path,
                                                                           monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    # The demo's default maneuver is 35 s (wall-clock SITL); a shorter one tests the same path.
    result = run("demo", "--maneuver-s", "15")
    assert result.exit_code == 0, result.output
    out = tmp_path / "phasebal-demo"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["parameters"]["curve"]["kind"] == "circle"
    assert summary["stack"] == "flight" and summary["flight"]["outcome"] == "completed"
    assert summary["max_e_over_delta"] < 1.0
    assert summary["max_gap_error_final"] < 0.1
    assert (out / "trajectories.png").read_bytes().startswith(PNG_MAGIC)
    assert (out / "metadata.json").exists() and (out / "mocap.csv").exists()
    assert "phasebal-demo" in result.output and "virtual Crazyflies" in result.output


def _bad_mission(tmp_path: Path) -> Path:
    text = (EXAMPLES / "ellipse_paper.toml").read_text().replace("delta = 1.0", 'delta = "1"')
    path = tmp_path / "bad.toml"
    path.write_text(text)
    return path


def test_that_a_bad_mission_exits_2_naming_the_key(tmp_path):
    result = run("sim", str(_bad_mission(tmp_path)), "--out", str(tmp_path / "run"))
    assert result.exit_code == 2
    assert "law.delta" in result.output and "must be a number" in result.output
    assert "Traceback" not in result.output
    assert not (tmp_path / "run").exists()


def test_that_a_start_outside_the_tube_exits_2_naming_the_agent(tmp_path):
    text = (EXAMPLES / "circle_paper.toml").read_text().replace("x = 1.5", "x = 3.5")
    path = tmp_path / "outside.toml"
    path.write_text(text)
    result = run("sim", str(path), "--out", str(tmp_path / "run"))
    assert result.exit_code == 2
    assert "agents[0]" in result.output and "cf1" in result.output


def test_that_every_problem_of_a_mission_is_one_error_line(tmp_path):
    text = (EXAMPLES / "circle_paper.toml").read_text().replace("x = 1.5", "x = 3.5")
    path = tmp_path / "two.toml"
    path.write_text(text.replace("duration_s = 60", "duration_s = -1"))
    result = run("sim", str(path), "--out", str(tmp_path / "run"))
    assert result.exit_code == 2
    lines = [line for line in result.output.splitlines() if line.startswith("error: ")]
    assert len(lines) == 2, result.output
    assert "sim.duration_s" in lines[0] and "agents[0]" in lines[1]


def test_that_a_missing_mission_file_exits_2(tmp_path):
    result = run("sim", str(tmp_path / "nothere.toml"), "--out", str(tmp_path / "run"))
    assert result.exit_code == 2
    assert "does not exist" in result.output and "Traceback" not in result.output


def test_that_an_unwritable_out_dir_exits_2(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    result = run("sim", str(EXAMPLES / "circle_paper.toml"), "--out", str(blocker / "run"))
    assert result.exit_code == 2
    assert "cannot write the run directory" in result.output and "--out" in result.output


def _env() -> dict[str, str]:
    """Environment in which a subprocess imports the same phasebal as this test."""
    src = str(Path(phasebal.__file__).resolve().parents[1])
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([src, env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return env


@pytest.mark.parametrize("module", ["phasebal", "phasebal.cli"])
def test_that_python_m_reports_a_bad_mission_without_a_traceback(tmp_path, module):
    proc = subprocess.run(
        [sys.executable, "-m", module, "sim", str(_bad_mission(tmp_path)), "--out",
         str(tmp_path / "run")],
        capture_output=True, text=True, env=_env(), timeout=120,
    )
    assert proc.returncode == 2
    assert "law.delta" in proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout
