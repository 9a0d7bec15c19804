"""The phasebal command: simulate the paper's missions, the demo, and user errors."""

from __future__ import annotations

import csv
import json
import math
import os
import signal
import subprocess
import sys
import time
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
#: docs/FORMULAS.md's reference (continuous time): |p| stays < 0.01 after, max |e| < 0.01 m after.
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
    for name in ("trajectories.png", "turn_rates.png", "phase_gaps.png", "report.png"):
        data = (out / name).read_bytes()
        assert data.startswith(PNG_MAGIC) and len(data) > 10_000, name
    assert "order parameter |p|" in (out / "figures.md").read_text()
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


# `phasebal demo` runs as the README shows it in tests/test_docs_commands.py, which checks
# its report and that it writes into a fresh temporary folder only.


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


# --- the command line itself ----------------------------------------------------------------


def test_that_version_names_the_package_the_protocol_and_the_firmware_tag():
    from phasebal import FIRMWARE_TAG
    from phasebal.protocol import PROTOCOL_VERSION

    result = run("--version")
    assert result.exit_code == 0
    assert result.output.strip() == (f"phasebal {phasebal.__version__} (wire protocol "
                                     f"v{PROTOCOL_VERSION}, checked against crazyflie-firmware "
                                     f"{FIRMWARE_TAG})")
    pyproject = (ROOT / "pyproject.toml").read_text()
    assert f'version = "{phasebal.__version__}"' in pyproject
    assert f"tag {FIRMWARE_TAG}" in (ROOT / "firmware" / "app_phasebal" / "README.md").read_text()


@pytest.mark.parametrize("command, literal", [
    (["fly"], "[[agents]]"), (["fly"], "[mocap]"), (["sim"], "--out DIR"), (["demo"], "--out"),
    (["sitl", "serve"], "--write-swarm"),
])
def test_that_help_shows_literal_brackets_and_every_option(command, literal):
    result = run(*command, "--help")
    assert result.exit_code == 0
    assert literal in " ".join(result.output.split()), result.output


def test_that_sim_help_marks_out_as_required_and_sim_without_it_exits_2():
    help_text = " ".join(run("sim", "--help").output.split())
    assert "--out DIR" in help_text and "[required]" in help_text
    result = run("sim", "--paper", "circle")
    assert result.exit_code == 2 and "--out" in result.output


def test_that_flash_without_a_target_names_its_options_only(tmp_path, monkeypatch):
    monkeypatch.setattr("phasebal.flight.cli.check_binary", lambda binary: None)  # a good image
    result = run("flash", str(tmp_path / "cf2.bin"))
    assert result.exit_code == 2
    assert "--uri" in result.output and "--swarm" in result.output
    assert "MISSION" not in result.output


def test_that_stop_that_cannot_open_a_drone_exits_2():
    result = run("stop", "--uri", "radio://0/80/2M/E7E7E7E7E7")
    assert result.exit_code == 2, result.output
    assert result.output.count("error: ") == 1


# --- a run directory belongs to one run ------------------------------------------------------


def _short_mission(tmp_path: Path, agents_from: str = "circle_paper") -> Path:
    text = (EXAMPLES / f"{agents_from}.toml").read_text().replace("duration_s = 60",
                                                                  "duration_s = 4")
    path = tmp_path / f"{agents_from}_short.toml"
    path.write_text(text)
    return path


def _error_lines(output: str) -> list[str]:
    return [line for line in output.splitlines() if line.startswith("error: ")]


def test_that_a_second_run_into_the_same_directory_is_refused_in_one_line(tmp_path):
    mission, out = _short_mission(tmp_path), tmp_path / "run"
    assert run("sim", str(mission), "--out", str(out)).exit_code == 0
    first = {p.name: p.read_bytes() for p in out.iterdir()}
    assert "run.json" in first
    result = run("sim", str(mission), "--out", str(out))
    assert result.exit_code == 2
    (line,) = _error_lines(result.output)
    assert "already holds a sim of circle_paper_short.toml" in line and "--force" in line
    assert {p.name: p.read_bytes() for p in out.iterdir()} == first  # untouched


def test_that_force_clears_the_other_run_first(tmp_path):
    mission, out = _short_mission(tmp_path), tmp_path / "run"
    out.mkdir()
    for name in ("metadata.json", "mocap.csv", "status.csv", "telemetry.csv"):
        (out / name).write_text("left by a flight\n")
    result = run("sim", str(mission), "--out", str(out), "--force")
    assert result.exit_code == 0, result.output
    names = {p.name for p in out.iterdir()}
    assert not names & {"metadata.json", "mocap.csv", "status.csv"}
    assert json.loads((out / "run.json").read_text())["kind"] == "sim"
    assert run("report", str(out)).exit_code == 0


def test_that_force_refuses_to_clear_a_directory_holding_folders(tmp_path):
    out = tmp_path / "run"
    (out / "precious").mkdir(parents=True)
    (out / "telemetry.csv").write_text("x\n")
    result = run("sim", str(_short_mission(tmp_path)), "--out", str(out), "--force")
    assert result.exit_code == 2 and "precious/" in result.output
    assert (out / "precious").is_dir() and (out / "telemetry.csv").exists()


def test_that_a_directory_with_other_files_but_no_run_is_used_and_its_files_kept(tmp_path):
    out = tmp_path / "notes"
    out.mkdir()
    (out / "README.txt").write_text("my notes\n")
    assert run("sim", str(_short_mission(tmp_path)), "--out", str(out)).exit_code == 0
    assert (out / "README.txt").read_text() == "my notes\n"


def test_that_report_refuses_a_flight_directory_holding_a_simulations_telemetry(tmp_path):
    """The mix one got before runs claimed their directory: sim into a former flight's."""
    from phasebal.mission import load_mission

    sim_dir, flight_dir = tmp_path / "sim", tmp_path / "flight"
    assert run("sim", str(_short_mission(tmp_path)), "--out", str(sim_dir)).exit_code == 0
    flown = load_mission(EXAMPLES / "circle_paper.toml")
    flight_dir.mkdir()
    (flight_dir / "metadata.json").write_text(json.dumps({
        "format": "phasebal-run/1", "kind": "flight", "outcome": "completed", "reason": "",
        "mission_text": flown.text, "mission_sha256": flown.sha256,
        "drones": [{"name": n, "uri": f"udp://127.0.0.1:{19850 + i}", "body": n}
                   for i, n in enumerate(flown.names)]}))
    (flight_dir / "telemetry.csv").write_bytes((sim_dir / "telemetry.csv").read_bytes())
    result = run("report", str(flight_dir))
    assert result.exit_code == 2
    (line,) = _error_lines(result.output)
    assert "mixes files of different runs" in line and "no state column" in line
    assert "Flight completed" not in result.output


def test_that_report_refuses_a_simulation_directory_holding_a_flights_files(tmp_path):
    out = tmp_path / "run"
    assert run("sim", str(_short_mission(tmp_path)), "--out", str(out)).exit_code == 0
    (out / "mocap.csv").write_text("t,body,x,y,z,qx,qy,qz,qw\n")
    result = run("report", str(out))
    assert result.exit_code == 2 and "mocap.csv is a flight's" in result.output


def test_that_report_refuses_telemetry_of_another_mission(tmp_path):
    out, other = tmp_path / "run", tmp_path / "other"
    assert run("sim", str(_short_mission(tmp_path)), "--out", str(out)).exit_code == 0
    text = _short_mission(tmp_path).read_text().replace('"cf3"', '"cf9"')
    (tmp_path / "other.toml").write_text(text)
    assert run("sim", str(tmp_path / "other.toml"), "--out", str(other)).exit_code == 0
    (out / "telemetry.csv").write_bytes((other / "telemetry.csv").read_bytes())
    result = run("report", str(out))
    assert result.exit_code == 2 and "cf9" in result.output


def test_that_report_of_a_simulation_uses_the_mission_it_ran_even_after_an_edit(tmp_path):
    mission, out = _short_mission(tmp_path), tmp_path / "run"
    assert run("sim", str(mission), "--out", str(out)).exit_code == 0
    before = json.loads((out / "summary.json").read_text())
    mission.write_text(mission.read_text().replace("K = 0.5", "K = 0.9"))
    assert run("report", str(out)).exit_code == 0
    after = json.loads((out / "summary.json").read_text())
    assert after["parameters"]["mission_sha256"] == before["parameters"]["mission_sha256"]
    # The same run re-read from telemetry.csv (written to 9 significant digits).
    assert after["max_gap_error_final"] == pytest.approx(before["max_gap_error_final"], rel=1e-6)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_that_an_interrupted_run_exits_130_in_one_line(tmp_path, signum):
    text = (EXAMPLES / "circle_paper.toml").read_text().replace("duration_s = 60",
                                                                "duration_s = 100000")
    mission, out = tmp_path / "long.toml", tmp_path / "run"
    mission.write_text(text)
    proc = subprocess.Popen([sys.executable, "-m", "phasebal", "sim", str(mission), "--out",
                             str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=_env())
    try:
        deadline = time.monotonic() + 60
        while not (out / "run.json").exists():  # the run has started: directory claimed
            assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
            time.sleep(0.05)
        time.sleep(0.5)
        proc.send_signal(signum)
        stdout, stderr = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    assert stderr.strip().splitlines()[-1] == "error: interrupted"
    assert "Traceback" not in stdout + stderr and "Aborted" not in stderr


def test_that_a_run_that_cannot_finish_exits_1(tmp_path, monkeypatch):
    def full_disk(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("phasebal.cli.run_sim", full_disk)
    result = run("sim", "--paper", "circle", "--out", str(tmp_path / "run"))
    assert result.exit_code == 1
    assert _error_lines(result.output) == [
        f"error: cannot write the run into {tmp_path / 'run'}: [Errno 28] No space left on "
        "device"]


@pytest.mark.parametrize("command", ["sim", "fly"])
def test_that_a_tube_wider_than_the_tightest_bend_is_noted_before_the_run(tmp_path, command):
    # The paper circle's delta (1 m) equals its radius: the tube's inner edge folds. Both
    # commands say so before anything runs (here the run directory then refuses: nothing flies).
    mission, out = _short_mission(tmp_path), tmp_path / "run"
    text = mission.read_text()
    arena = "[safety]\narena_min = [-4.0, -4.0, 0.0]\narena_max = [4.0, 4.0, 2.5]\n\n"
    text = text.replace("[sim]", arena + "[sim]")
    for n in (1, 2, 3):  # fly needs an arena and each drone's radio address
        uri = f"radio://0/80/2M/E7E7E7E70{n}"
        text = text.replace(f'name = "cf{n}"\n', f'name = "cf{n}"\nuri = "{uri}"\n')
    mission.write_text(text)
    source = ["--mocap", "qtm:127.0.0.1"] if command == "fly" else []
    assert run("sim", str(mission), "--out", str(out)).exit_code == 0
    result = run(command, str(mission), "--out", str(out), *source)
    assert result.exit_code == 2 and "already holds a sim" in result.output, result.output
    notes = [line for line in result.output.splitlines() if line.startswith("note: law.delta")]
    assert len(notes) == 1 and "folds over itself" in result.output
    narrow = tmp_path / "narrow.toml"
    narrow.write_text(mission.read_text().replace("delta = 1.0", "delta = 0.5"))
    assert "delta = 0.5" in narrow.read_text()
    result = run(command, str(narrow), "--out", str(out), *source)
    assert result.exit_code == 2 and "note: law.delta" not in result.output
