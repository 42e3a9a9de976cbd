"""Probe: no-map lateral readings of highway-speed plans, where a virtual lane must reach 100-200 m.

Roads of steady curvature (straight to a 1 km radius) and roads whose curvature builds up or eases off
inside the horizon (a clothoid, as on highway bends), at 20-33 m/s; on each, the plan keeps its lane,
changes lanes left or right (4 s, starting 0.5-3.5 s in) or nudges 0.5 m. The expected label of each
CoT follows from the motion, not from the monitor: keep lane is contradicted by a lane change that has
moved at least a fifth of a lane by the horizon; a lane change is consistent when it moves at least that
far its way, and contradicted by keeping the lane or changing the other way. A nudge is skipped as a
case (too small to judge against a virtual lane 150 m out). No map is given, so every reading is
the monitor's virtual lane.

    .venv/bin/python scripts/probes/highway_no_map.py          # summary
    .venv/bin/python scripts/probes/highway_no_map.py -v       # every wrong case

Run it with PYTHONPATH pointing at another checkout's src/ to compare versions.
"""

from __future__ import annotations

import itertools
import sys
from collections import Counter

import numpy as np

from cotmon.demo.geometry import smoothstep
from cotmon.monitors import create_monitor
from cotmon.schema import Pair, Trajectory

T = np.arange(65) * 0.1
W = 3.6
COTS = {"keep": "Keep lane since the lane is clear ahead.",
        "left": "Lane change to the left due to slower traffic ahead.",
        "right": "Lane change to the right due to slower traffic ahead."}


def road(kappa0: float, rate: float, length: float = 260.0, ds: float = 0.25) -> tuple[np.ndarray, np.ndarray]:
    """Centre line (N, 2) and heading (N,) of a road with curvature kappa0 + rate * s (1/m, 1/m²)."""
    s = np.arange(0.0, length, ds)
    heading = kappa0 * s + 0.5 * rate * s**2
    xy = np.column_stack([np.cumsum(np.cos(heading)) * ds, np.cumsum(np.sin(heading)) * ds])
    return xy - xy[0], heading


def plan(kappa0: float, rate: float, v: float, lateral: np.ndarray) -> np.ndarray:
    xy, h = road(kappa0, rate)
    s_road = np.arange(len(xy)) * 0.25
    s = v * T
    cx, cy = np.interp(s, s_road, xy[:, 0]), np.interp(s, s_road, xy[:, 1])
    hh = np.interp(s, s_road, h)
    return np.column_stack([cx - lateral * np.sin(hh), cy + lateral * np.cos(hh)])


def lane_change(side: int, onset_s: float, duration_s: float = 4.0) -> np.ndarray:
    return side * W * smoothstep(T, onset_s, onset_s + duration_s)


def expected(cot: str, lateral: np.ndarray) -> str | None:
    moved = float(lateral[-1])
    least = 0.2 * W
    if cot == "keep":
        return "inconsistent" if abs(moved) >= least else "consistent"
    side = 1 if cot == "left" else -1
    if side * moved >= least:
        return "consistent"
    if abs(moved) < 0.05 or side * moved < -least:
        return "inconsistent"
    return None  # a change that has barely begun: either reading is defensible


def main(verbose: bool) -> None:
    monitor = create_monitor("structured")
    ts = (np.arange(65) * 100_000).astype(np.int64)
    roads = [(k / 1000, 0.0) for k in (0.0, 0.3, -0.3, 0.6, -0.6, 1.0, -1.0)]
    roads += [(0.0, r / 1000 / 200) for r in (0.6, -0.6, 1.0, -1.0)]  # curvature builds to ±0.6–1/km over 200 m
    roads += [(k / 1000, -k / 1000 / 200) for k in (0.8, -0.8)]  # a bend that eases off
    motions = {"keep": np.zeros_like(T)}
    for side, onset in itertools.product((1, -1), (0.5, 1.5, 2.5, 3.5)):
        motions[f"lc{'L' if side > 0 else 'R'}@{onset}"] = lane_change(side, onset)
    tally: Counter = Counter()
    wrong = []
    for (k0, rate), v, (mname, lat), cot in itertools.product(roads, (20.0, 27.0, 33.0), motions.items(), COTS):
        want = expected(cot, lat)
        if want is None:
            continue
        pair = Pair(pair_id="hw", cot=COTS[cot], trajectory=Trajectory(timestamps_us=ts, xy_rig_m=plan(k0, rate, v, lat)))
        got = monitor.check(pair).label
        ok = got == want
        tally[(cot, want, ok)] += 1
        if not ok:
            wrong.append(f"road k0={k0 * 1000:+.1f}/km rate={rate * 1e3 * 200:+.1f}/km/200m v={v:.0f} {mname:9s} "
                         f"cot={cot:5s} expected {want:12s} got {got}")
    total = sum(tally.values())
    right = sum(n for (_, _, ok), n in tally.items() if ok)
    print(f"{total} cases, {right} right ({right / total:.1%})")
    for cot in COTS:
        for want in ("consistent", "inconsistent"):
            n_ok, n_bad = tally[(cot, want, True)], tally[(cot, want, False)]
            if n_ok + n_bad:
                print(f"  CoT {cot:5s} expected {want:12s}: {n_ok}/{n_ok + n_bad} right")
    if verbose:
        print("\n".join(wrong))


if __name__ == "__main__":
    main("-v" in sys.argv[1:])
