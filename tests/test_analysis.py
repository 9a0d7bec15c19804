"""Run analysis on synthetic telemetry with known answers, and the telemetry file format."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from phasebal.analysis import (
    BALANCED_THRESHOLD_RAD,
    BALANCED_WINDOW_S,
    balanced_from,
    gap_error,
    gaps_ahead,
    order_parameter,
    settle_time,
    sorted_gaps,
    summarize,
    swarm_series,
)
from phasebal.core import Curve, CurveSpec
from phasebal.plots import tube_boundary
from phasebal.telemetry import (
    BASE_COLUMNS,
    Telemetry,
    TelemetryError,
    read_telemetry_csv,
    write_telemetry_csv,
)

TWO_PI = 2 * math.pi


def synthetic(psi: np.ndarray, t: np.ndarray, e: np.ndarray | None = None,
              u: np.ndarray | None = None, names: list[str] | None = None) -> Telemetry:
    """Long telemetry from (samples, N) phases; agents on a unit circle, psi = theta - pi/2."""
    steps, n = psi.shape
    names = names or [f"cf{k + 1}" for k in range(n)]
    e = np.zeros_like(psi) if e is None else e
    u = np.ones_like(psi) if u is None else u
    theta = psi + math.pi / 2
    return Telemetry({
        "t": np.repeat(t, n),
        "agent": np.tile(np.array(names), steps),
        "x": np.sin(theta).ravel(),
        "y": -np.cos(theta).ravel(),
        "theta": theta.ravel(),
        "psi": np.mod(psi, TWO_PI).ravel(),
        "u": u.ravel(),
        "e": e.ravel(),
    })


def splay(t: np.ndarray, n: int, omega: float = 1.0) -> np.ndarray:
    return omega * t[:, None] + TWO_PI * np.arange(n)[None, :] / n


T = np.arange(0, 30.0001, 0.02)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 10])
def test_that_equally_spaced_phases_have_zero_gap_error(n):
    summary = summarize(synthetic(splay(T, n), T), delta=1.0)
    assert summary["max_gap_error_final"] == pytest.approx(0.0, abs=1e-9)
    assert summary["final_gaps_rad"] == pytest.approx([TWO_PI / n] * n, abs=1e-9)
    assert summary["t_balanced_s"] == 0.0
    if n > 1:
        assert summary["order_parameter_final"] == pytest.approx(0.0, abs=1e-9)


def test_that_synchronized_phases_have_order_one_and_never_balance():
    psi = np.tile(0.3 * T[:, None], (1, 3))
    summary = summarize(synthetic(psi, T), delta=1.0)
    assert summary["order_parameter_final"] == pytest.approx(1.0)
    assert summary["max_gap_error_final"] == pytest.approx(TWO_PI - TWO_PI / 3)
    assert summary["t_balanced_s"] is None


def test_that_balanced_is_not_equally_spaced_for_four_agents():
    # (0, pi, a, a + pi): |p| = 0 but the gaps are a and pi - a (docs/FORMULAS.md).
    a = 0.3
    psi = np.array([[0.0, math.pi, a, a + math.pi]])
    assert order_parameter(psi)[0] == pytest.approx(0.0, abs=1e-12)
    assert gap_error(psi)[0] == pytest.approx(math.pi / 2 - a)


def test_that_gaps_are_found_across_the_wrap():
    psi = np.array([[TWO_PI - 0.1, 0.1, math.pi]])
    assert sorted(sorted_gaps(psi)[0]) == pytest.approx(sorted([0.2, math.pi - 0.1,
                                                                 math.pi - 0.1]))
    assert sorted_gaps(psi).sum() == pytest.approx(TWO_PI)
    # gaps_ahead: the same gaps, owned by the agent behind each one.
    assert gaps_ahead(psi)[0] == pytest.approx([0.2, math.pi - 0.1, math.pi - 0.1])


def test_that_settle_time_is_the_last_crossing():
    t = np.arange(10.0)
    signal = np.array([5, 4, 0.1, 3, 0.5, 0.2, 0.1, 0.05, 0.01, 0.0])
    assert settle_time(t, signal, 1.0) == 4.0
    assert settle_time(t, signal, 10.0) == 0.0
    assert settle_time(t, np.r_[signal[:-1], 2.0], 1.0) is None


def test_that_convergence_time_is_when_the_gap_error_stays_below_the_threshold():
    # One agent's phase offset decays as 0.5 exp(-t/2): error < 1e-2 from t = 2 ln 50.
    psi = splay(T, 3)
    psi[:, 1] += 0.5 * np.exp(-T / 2)
    summary = summarize(synthetic(psi, T), delta=1.0)
    expected = 2 * math.log(0.5 / BALANCED_THRESHOLD_RAD)
    assert summary["t_balanced_s"] == pytest.approx(expected, abs=0.03)
    assert summary["balanced_threshold_rad"] == BALANCED_THRESHOLD_RAD


def test_that_balanced_from_is_the_start_of_the_first_window_below_the_threshold():
    t = np.arange(10.0)
    signal = np.array([5, 4, 0.1, 0.1, 0.1, 0.1, 3, 0.05, 0.01, 0.0])
    assert balanced_from(t, signal, 1.0, 3.0) == 2.0  # [2, 5] is below; the spike at 6 is later
    assert balanced_from(t, signal, 1.0, 4.0) is None  # spike at 6; [7, 11] ends late
    assert balanced_from(t, np.zeros(10), 1.0, 9.0) == 0.0  # the whole run is one window
    assert balanced_from(t, np.zeros(10), 1.0, 9.5) is None  # a window must fit in the run
    assert balanced_from(t, np.r_[np.zeros(2), np.nan, np.zeros(7)], 1.0, 3.0) == 3.0  # NaN


DT = 0.05
T_LONG = np.arange(0.0, 60.0 + DT / 2, DT)


def _noisy_decay(seed: int, spikes: int, noise: float) -> tuple[np.ndarray, float]:
    """A gap error decaying as 0.5 exp(-t/1.5) plus noise (up to ``noise`` x the threshold)
    and ``spikes`` single samples just above the threshold after the decay; returns it and
    the noise-free crossing time."""
    rng = np.random.default_rng(seed)
    clean = 0.5 * np.exp(-T_LONG / 1.5)
    signal = clean + noise * BALANCED_THRESHOLD_RAD * rng.random(T_LONG.size)
    crossing = 1.5 * math.log(0.5 / BALANCED_THRESHOLD_RAD)
    late = np.flatnonzero(T_LONG > crossing + BALANCED_WINDOW_S + 2 * 1.5)
    signal[rng.choice(late, size=spikes, replace=False)] = 1.05 * BALANCED_THRESHOLD_RAD
    return signal, crossing


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), spikes=st.integers(0, 5),
       noise=st.floats(0.0, 0.5))
def test_that_single_noisy_samples_after_balance_do_not_move_balanced_from(seed, spikes, noise):
    """What made three identical demos report 19.4, 18.9 and 42.3 s: the old "below to the
    end" time jumps to the last spike; the window's start stays at the crossing."""
    signal, crossing = _noisy_decay(seed, spikes, noise)
    found = balanced_from(T_LONG, signal, BALANCED_THRESHOLD_RAD)
    # Noise up to half the threshold delays the crossing by at most 1.5 ln 2 s (decay 1.5 s).
    assert crossing - DT <= found <= crossing + 1.5 * math.log(2) + DT
    if spikes:
        old = settle_time(T_LONG, signal, BALANCED_THRESHOLD_RAD)  # None: a spike at the end
        assert old is None or old > crossing + BALANCED_WINDOW_S


@settings(max_examples=30, deadline=None)
@given(seeds=st.lists(st.integers(0, 2**32 - 1), min_size=3, max_size=3, unique=True),
       noise=st.floats(0.0, 0.5))
def test_that_three_runs_differing_only_by_noise_agree_within_one_second(seeds, noise):
    found = [balanced_from(T_LONG, _noisy_decay(s, 3, noise)[0], BALANCED_THRESHOLD_RAD)
             for s in seeds]
    assert max(found) - min(found) <= 1.0


def test_that_the_summary_names_its_clock_and_counts_times_from_the_start_too():
    psi = splay(T, 3)
    psi[:, 1] += 0.5 * np.exp(-T / 2)
    tel = synthetic(psi, T + 9.0)  # as a flight: the maneuver starts 9 s into the run
    summary = summarize(tel, delta=1.0)
    assert summary["clock"] == "sim" and "simulation" in summary["clock_note"]
    assert summary["t_start_s"] == pytest.approx(9.0)
    assert summary["t_balanced_after_start_s"] == pytest.approx(
        summary["t_balanced_s"] - 9.0)
    assert summary["balanced_window_s"] == BALANCED_WINDOW_S
    tel.columns["t_recv"] = tel["t"] + 0.01
    flight = summarize(tel, delta=1.0)
    assert flight["clock"] == "flight" and "phasebal fly" in flight["clock_note"]
    with pytest.raises(ValueError, match="clock"):
        summarize(tel, delta=1.0, clock="wall")


def test_that_tube_metrics_and_initial_errors_are_reported_per_agent():
    psi = splay(T, 3)
    e = np.column_stack([0.5 * np.exp(-T), 0.2 * np.exp(-T), 0.41 + 0.1 * np.sin(T)])
    summary = summarize(synthetic(psi, T, e=e), delta=2.0)
    assert summary["max_e_over_delta"] == pytest.approx(0.51 / 2.0, rel=1e-3)
    assert summary["agents"]["cf1"]["initial_e"] == pytest.approx(0.5)
    assert summary["agents"]["cf2"]["initial_e"] == pytest.approx(0.2)
    assert summary["agents"]["cf3"]["initial_e"] == pytest.approx(0.41)
    assert summary["max_e_final_m"] == pytest.approx(e[-1].max())
    assert summary["delta_m"] == 2.0


def test_that_turn_rate_statistics_cover_the_last_ten_seconds():
    psi = splay(T, 2)
    u = np.column_stack([T, np.full_like(T, 1.5)])
    summary = summarize(synthetic(psi, T, u=u), delta=1.0, u_max=1.5)
    assert summary["agents"]["cf1"]["u_last_window"]["mean"] == pytest.approx(25.0)
    assert summary["agents"]["cf1"]["u_last_window"]["min"] == pytest.approx(20.0)
    assert summary["agents"]["cf2"]["u_last_window"]["max"] == pytest.approx(1.5)
    # cf2 always at the limit, cf1 above it from t = 1.5 s.
    expected = (np.mean(np.abs(T) >= 1.5) + 1.0) / 2
    assert summary["u_saturated_fraction"] == pytest.approx(expected, abs=1e-3)


def test_that_unsynchronised_agent_clocks_are_resampled_to_one_grid():
    # Two agents logged on interleaved clocks, in splay: still balanced.
    t_a = np.arange(0.0, 10.0, 0.02)
    t_b = t_a + 0.007
    rows = []
    for name, t, offset in (("a", t_a, 0.0), ("b", t_b, math.pi)):
        psi = np.mod(t + offset, TWO_PI)
        rows.append({"t": t, "agent": np.full(t.size, name), "x": np.cos(psi), "y": np.sin(psi),
                     "theta": psi + math.pi / 2, "psi": psi, "u": np.ones_like(t),
                     "e": np.zeros_like(t)})
    table = Telemetry({c: np.concatenate([r[c] for r in rows]) for c in BASE_COLUMNS})
    series = swarm_series(table)
    assert series.resampled and series.names == ["a", "b"]
    assert series.t[0] >= 0.007 and series.t[-1] <= t_a[-1]
    summary = summarize(table, delta=1.0)
    assert summary["max_gap_error_final"] == pytest.approx(0.0, abs=1e-9)


def test_that_telemetry_round_trips_through_csv_with_an_extra_column(tmp_path):
    table = synthetic(splay(T[:50], 3), T[:50])
    table = table.with_column("state", np.where(np.arange(len(table)) < 60, "takeoff", "flying"))
    path = write_telemetry_csv(table, tmp_path / "telemetry.csv")
    assert path.read_text().splitlines()[0] == ",".join(BASE_COLUMNS) + ",state"
    back = read_telemetry_csv(path)
    assert list(back.columns) == [*BASE_COLUMNS, "state"]
    assert back.names == ["cf1", "cf2", "cf3"]
    for c in ("t", "x", "y", "theta", "psi", "u", "e"):
        np.testing.assert_allclose(back[c], table[c], rtol=1e-8, atol=1e-12)
    assert list(back["state"]) == list(table["state"])


def test_that_a_csv_with_the_wrong_header_is_refused(tmp_path):
    path = tmp_path / "telemetry.csv"
    path.write_text("time,agent,x,y,theta,psi,u,e\n0,cf1,0,0,0,0,0,0\n")
    with pytest.raises(TelemetryError, match="expected t,agent,x,y,theta,psi,u,e"):
        read_telemetry_csv(path)


def test_that_the_tube_boundary_of_a_circle_is_two_circles():
    curve = Curve(CurveSpec("circle", 2.0, 2.0, center=(1.0, -1.0)))
    outer, inner = tube_boundary(curve, 0.5)
    radius = lambda p: np.hypot(p[:, 0] - 1.0, p[:, 1] + 1.0)  # noqa: E731
    np.testing.assert_allclose(radius(outer), 2.5, atol=1e-5)
    np.testing.assert_allclose(radius(inner), 1.5, atol=1e-5)


def test_that_the_folded_part_of_the_inner_ellipse_offset_is_left_out():
    # delta = 1.8 exceeds the smallest radius of curvature b^2/a = 1.6 of a 2.5 x 2 ellipse.
    curve = Curve(CurveSpec("ellipse", 2.5, 2.0))
    theta = np.linspace(0, TWO_PI, 4000, endpoint=False)
    geo = curve.evaluate(theta)
    dense = np.column_stack([geo["contact_x"], geo["contact_y"]])
    _, inner = tube_boundary(curve, 1.8)
    kept = inner[~np.isnan(inner[:, 0])]
    assert 0 < len(kept) < len(inner)
    dist = np.min(np.linalg.norm(kept[:, None, :] - dense[None, :, :], axis=-1), axis=1)
    assert dist.min() > 1.8 - 0.02
