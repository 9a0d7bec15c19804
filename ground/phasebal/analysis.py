"""Analysis of a run (simulated or flown): its headline metrics.

One analysis for every run: its input is a :class:`~phasebal.telemetry.Telemetry`
table, whether it came from the simulator (``phasebal sim``) or from a
flight log (``phasebal report``). The phase and gap arithmetic here is plain
numpy over the recorded curve phases; the law itself is not recomputed.
:mod:`phasebal.plots` draws these metrics and :mod:`phasebal.run_report`
writes them (summary.json and the figures) into a run directory.

Metrics (rad, m, s):

- order parameter ``|p| = |mean_k e^{i psi_k}|``: 0 when balanced, 1 when synchronized;
- sorted phase gaps: the N gaps between neighbours in phase order (sum 2 pi);
  gap error ``max |gap - 2 pi / N|``: 0 in the splay state (equal spacing);
- ``t_balanced_s`` ("balanced from"): the start of the first window of
  :data:`BALANCED_WINDOW_S` over which the gap error (its centred running
  median over :data:`BALANCED_MEDIAN_S`) stays below
  :data:`BALANCED_THRESHOLD_RAD` (``None`` if no such window fits in the run).
  A window, not "below to the end": one noisy sample late in a flight must not
  move the figure by tens of seconds, and a figure must not depend on how long
  the run went on;
- times are on the run's clock (``clock``: ``sim``, s since the simulation
  started; ``flight``, s since ``phasebal fly`` began the flight, before
  take-off); ``t_start_s`` is the first analysed sample (the start of the
  maneuver for the app stack and flights), and ``*_after_start_s`` repeat the
  times counted from it;
- ``max_e_over_delta``: the largest |e_k| / delta over the run; below 1 means the
  tube guarantee held.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .core import SIM_FIELDS
from .sim import SwarmSeries
from .telemetry import Telemetry, rows_per_second

#: rad: a run counts as balanced while the largest gap error is below this.
BALANCED_THRESHOLD_RAD = 1e-2
#: s: "balanced from" is the start of the first window this long with the gap error below
#: the threshold throughout.
BALANCED_WINDOW_S = 5.0
#: s: the gap error is judged as its centred running median over this span: a flight's
#: per-sample gap error carries noise from comparing phases logged a few ms apart, and
#: single samples above the threshold must not decide the figure. A running median leaves
#: a monotone signal (a simulation's decay) unchanged.
BALANCED_MEDIAN_S = 1.0
#: What ``t`` counts, by the run's clock (see the module docstring).
CLOCKS = {
    "sim": "s since the simulation started (sim --stack app: before take-off)",
    "flight": "s since phasebal fly began the flight (ground clock, before take-off; "
              "metadata.json's timings_s use it too)",
}
#: |p| below which the order parameter counts as settled (docs/FORMULAS.md's reference table).
ORDER_SETTLED = 1e-2
#: m: max |e| below which the agents count as on the curve (docs/FORMULAS.md's reference table).
TUBE_SETTLED_M = 1e-2
#: s: turn-rate statistics are over this final window of the run.
U_WINDOW_S = 10.0

TWO_PI = 2.0 * math.pi


_SERIES = SIM_FIELDS
_ANGLES = ("theta", "psi")


def swarm_series(telemetry: Telemetry) -> SwarmSeries:
    """Pivot a telemetry table to one time grid.

    If every agent has the same sample times (the simulator), they are used
    as they are. Otherwise (a flight: each drone logs on its own clock tick)
    the series are interpolated linearly onto a grid over the span all agents
    cover, at the median sample interval; angles are unwrapped first.
    """
    names = telemetry.names
    if not names:
        raise ValueError("telemetry has no rows")
    per_agent = []
    for name in names:
        rows = telemetry["agent"] == name
        order = np.argsort(telemetry["t"][rows], kind="stable")
        per_agent.append({c: telemetry[c][rows][order] for c in ("t", *_SERIES)})
    t0 = per_agent[0]["t"]
    same = all(a["t"].shape == t0.shape and np.array_equal(a["t"], t0) for a in per_agent)
    if same:
        t = t0
        cols = {c: np.column_stack([a[c] for a in per_agent]) for c in _SERIES}
    else:
        start = max(a["t"][0] for a in per_agent)
        end = min(a["t"][-1] for a in per_agent)
        if not end > start:
            raise ValueError("the agents' telemetry spans do not overlap in time")
        step = float(np.median(np.concatenate([np.diff(a["t"]) for a in per_agent])))
        t = start + step * np.arange(int(math.floor((end - start) / step + 1e-9)) + 1)
        cols = {}
        for c in _SERIES:
            series = []
            for a in per_agent:
                values = np.unwrap(a[c]) if c in _ANGLES else a[c]
                series.append(np.interp(t, a["t"], values))
            cols[c] = np.column_stack(series)
        cols["psi"] = np.mod(cols["psi"], TWO_PI)
    return SwarmSeries(names=names, t=t, resampled=not same, **cols)


def order_parameter(psi: ArrayLike) -> np.ndarray:
    """|p| = |mean_k e^{i psi_k}| per sample, for phases ``psi`` (samples, N) in rad."""
    return np.abs(np.mean(np.exp(1j * np.asarray(psi)), axis=-1))


def sorted_gaps(psi: ArrayLike) -> np.ndarray:
    """Gaps (rad) between phase-sorted neighbours, (samples, N); each row sums to 2 pi.

    Gap j runs from the j-th smallest phase to the next one; the last gap
    wraps from the largest phase round to the smallest.
    """
    s = np.sort(np.mod(np.atleast_2d(psi), TWO_PI), axis=-1)
    wrap = s[:, :1] + TWO_PI - s[:, -1:]
    return np.concatenate([np.diff(s, axis=-1), wrap], axis=-1)


def gaps_ahead(psi: ArrayLike) -> np.ndarray:
    """Gap (rad) from each agent to the next agent ahead in phase, (samples, N).

    The same N gaps as :func:`sorted_gaps`, but column k belongs to agent k,
    so a gap's curve is continuous across the 2 pi wrap (it changes owner
    only when one agent overtakes another). With one agent the gap is 2 pi.
    """
    psi = np.atleast_2d(psi)
    n = psi.shape[-1]
    if n == 1:
        return np.full(psi.shape, TWO_PI)
    ahead = np.mod(psi[:, None, :] - psi[:, :, None], TWO_PI)  # [s, k, j] = psi_j - psi_k
    idx = np.arange(n)
    ahead[:, idx, idx] = np.inf
    return np.min(ahead, axis=-1)


def gap_error(psi: ArrayLike) -> np.ndarray:
    """max_j |gap_j - 2 pi / N| per sample (rad): 0 in the splay state."""
    gaps = sorted_gaps(psi)
    return np.max(np.abs(gaps - TWO_PI / gaps.shape[-1]), axis=-1)


def settle_time(t: np.ndarray, signal: np.ndarray, threshold: float) -> float | None:
    """First time (s) after which ``signal`` stays below ``threshold`` to the end, or None."""
    above = np.flatnonzero(~(np.asarray(signal) < threshold))
    if above.size == 0:
        return float(t[0])
    if above[-1] == len(t) - 1:
        return None
    return float(t[above[-1] + 1])


def balanced_from(t: np.ndarray, signal: np.ndarray, threshold: float,
                  window_s: float = BALANCED_WINDOW_S) -> float | None:
    """Start (s) of the first window of ``window_s`` over which ``signal`` < ``threshold``.

    Every sample with ``t0 <= t <= t0 + window_s`` must be below (NaN is not);
    the window must end inside the run. None if no such window exists.
    """
    t = np.asarray(t, dtype=float)
    below = np.asarray(signal) < threshold
    n = t.size
    if n == 0:
        return None
    # next_bad[i]: the first index >= i whose sample is not below the threshold (n: none).
    bad = np.flatnonzero(~below)
    pos = np.searchsorted(bad, np.arange(n))
    next_bad = np.where(pos < bad.size, bad[np.minimum(pos, max(bad.size - 1, 0))]
                        if bad.size else n, n)
    end = np.searchsorted(t, t + window_s * (1 + 1e-12), side="right")  # first index after
    fits = t + window_s <= t[-1] + 1e-9 * max(1.0, abs(t[-1]))
    ok = below & fits & (next_bad >= end)
    return float(t[np.argmax(ok)]) if ok.any() else None


def running_median(t: np.ndarray, signal: np.ndarray, span_s: float) -> np.ndarray:
    """Centred running median of ``signal`` over ``span_s`` (s) of samples ``t``."""
    from scipy.ndimage import median_filter

    t = np.asarray(t, dtype=float)
    if t.size < 3 or span_s <= 0:
        return np.asarray(signal, dtype=float)
    step = float(np.median(np.diff(t)))
    size = max(1, int(round(span_s / step))) | 1  # odd, so that it is centred
    return median_filter(np.asarray(signal, dtype=float), size=size, mode="nearest")


def _after(t_event: float | None, t_start: float) -> float | None:
    return None if t_event is None else float(t_event - t_start)


def _stats(values: np.ndarray) -> dict[str, float]:
    return {
        "mean": float(np.mean(values)),
        "min": float(np.min(values)),
        "max": float(np.max(values)),
        "std": float(np.std(values)),
    }


def summarize(
    telemetry: Telemetry,
    *,
    delta: float,
    u_max: float | None = None,
    parameters: Mapping[str, Any] | None = None,
    clock: str | None = None,
) -> dict[str, Any]:
    """Headline metrics of a run (JSON-ready dict).

    ``delta`` (m) is the tube half-width, ``u_max`` (rad/s) the turn-rate
    limit in effect (for the saturation fraction; None to skip it),
    ``parameters`` what produced the run (copied under ``"parameters"``),
    ``clock`` a key of :data:`CLOCKS` (None: ``flight`` if the telemetry has
    the flight's ``t_recv`` column, else ``sim``).
    """
    if clock is None:
        clock = "flight" if "t_recv" in telemetry.columns else "sim"
    if clock not in CLOCKS:
        raise ValueError(f"clock must be one of {sorted(CLOCKS)}, not {clock!r}")
    series = swarm_series(telemetry)
    t, psi, e, u = series.t, series.psi, series.e, series.u
    n = len(series.names)
    p = order_parameter(psi)
    err = gap_error(psi)
    final_gaps = sorted_gaps(psi[-1:])[0]
    window = t >= t[-1] - U_WINDOW_S
    rates = rows_per_second(telemetry)

    agents = {}
    for k, name in enumerate(series.names):
        agents[name] = {
            "initial_e": float(e[0, k]),
            "final_e": float(e[-1, k]),
            "max_e": float(np.max(e[:, k])),
            "final_psi": float(psi[-1, k]),
            "u_last_window": _stats(u[window, k]),
            "rows_per_s": float(rates[name]),
        }
    t_balanced = balanced_from(t, running_median(t, err, BALANCED_MEDIAN_S),
                               BALANCED_THRESHOLD_RAD, BALANCED_WINDOW_S)
    t_order = settle_time(t, p, ORDER_SETTLED)
    t_tube = settle_time(t, np.max(e, axis=1), TUBE_SETTLED_M)
    t0 = float(t[0])
    saturated = None
    if u_max is not None:
        saturated = float(np.mean(np.abs(u) >= u_max * (1.0 - 1e-6)))
    return {
        "n_agents": n,
        "names": series.names,
        "clock": clock,
        "clock_note": CLOCKS[clock],
        "t_start_s": t0,
        "t_end_s": float(t[-1]),
        "samples": int(t.size),
        "resampled": series.resampled,
        "rows_per_s_per_agent_min": float(min(rates.values())),
        "order_parameter_final": float(p[-1]),
        "max_gap_error_final": float(err[-1]),
        "gap_target_rad": TWO_PI / n,
        "final_gaps_rad": [float(g) for g in final_gaps],
        "balanced_threshold_rad": BALANCED_THRESHOLD_RAD,
        "balanced_window_s": BALANCED_WINDOW_S,
        "balanced_median_s": BALANCED_MEDIAN_S,
        "t_balanced_s": t_balanced,
        "t_balanced_after_start_s": _after(t_balanced, t0),
        "order_settled_threshold": ORDER_SETTLED,
        "t_order_settled_s": t_order,
        "t_order_settled_after_start_s": _after(t_order, t0),
        "tube_settled_threshold_m": TUBE_SETTLED_M,
        "t_tube_settled_s": t_tube,
        "t_tube_settled_after_start_s": _after(t_tube, t0),
        "delta_m": float(delta),
        "max_e_m": float(np.max(e)),
        "max_e_over_delta": float(np.max(e) / delta),
        "max_e_final_m": float(np.max(e[-1])),
        "u_window_s": U_WINDOW_S,
        "u_last_window": _stats(u[window]),
        "u_max_effective": u_max,
        "u_saturated_fraction": saturated,
        "agents": agents,
        "parameters": dict(parameters or {}),
    }
