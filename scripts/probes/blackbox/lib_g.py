"""Black-box probe set G: helpers that build lane-map scenes and plans in the rig frame.

Probe set G covers ordinary driving (keep lane, keep distance, lane change left/right, nudge left/right on
straight roads and curves of radius 300-2000 m either way, 2-4 lanes, some opposite-direction lanes) and
merges/exits (lane drop tapering into a neighbour on either side, on-ramp acceleration-lane merges, exit
branches splitting off the ego lane, lane additions on either side, and through lanes that a ramp or taper
merges INTO while the ego stays put).

Every lane is described by a lateral offset function d(s) from a reference path (straight or a circular arc
through the origin heading +x; +d = left), a station range, a width and a direction. Lanes are cut into
pieces of 5-60 m at lane-specific stations and sampled every 0.5-3 m. Topology (successors/predecessors) is
given for some scenes and None for the others; index-aligned left/right edges for some.

The monitor is treated as a black box: this file was written without reading the monitor's source, tests or
other probes, and every expected label in cases_g.py was written before any verdict was seen.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

N_POSES = 65
DT_S = 0.1
T = np.arange(N_POSES) * DT_S


# ---------------------------------------------------------------- reference path
@dataclass(frozen=True)
class Ref:
    """Reference path through (0,0) heading +x; curvature k (1/m, + = left), 0 for straight."""

    k: float = 0.0

    def heading(self, s: np.ndarray) -> np.ndarray:
        return self.k * np.asarray(s, dtype=float)

    def point(self, s, d) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        d = np.broadcast_to(np.asarray(d, dtype=float), s.shape)
        if abs(self.k) < 1e-12:
            x, y = s, np.zeros_like(s)
        else:
            x = np.sin(self.k * s) / self.k
            y = (1.0 - np.cos(self.k * s)) / self.k
        h = self.heading(s)
        return np.column_stack([x - d * np.sin(h), y + d * np.cos(h)])


def smooth01(s, a: float, b: float) -> np.ndarray:
    x = np.clip((np.asarray(s, dtype=float) - a) / (b - a), 0.0, 1.0)
    return x * x * (3 - 2 * x)


def const(v: float) -> Callable[[np.ndarray], np.ndarray]:
    return lambda s: np.full(np.shape(s), float(v))


# ---------------------------------------------------------------- lanes
@dataclass
class LaneSpec:
    name: str
    d: Callable[[np.ndarray], np.ndarray]
    s0: float
    s1: float
    width: float
    opposite: bool = False
    branch_from: str | None = None   # lane this one splits off at s0 (its piece ending at s0 gets us as successor)
    end_into: str | None = None      # lane this one merges into at s1
    cuts: list[float] = field(default_factory=list)  # forced cut stations


def _random_cuts(rng: np.random.Generator, a: float, b: float) -> list[float]:
    L = b - a
    if L <= 60.0:
        return []
    nmin = math.ceil(L / 60.0)
    nmax = max(nmin, min(int(L // 5), math.ceil(L / 12.0)))
    for _ in range(300):
        n = int(rng.integers(nmin, nmax + 1))
        pts = np.sort(rng.uniform(a, b, n - 1))
        edges = np.concatenate([[a], pts, [b]])
        lens = np.diff(edges)
        if lens.min() >= 5.0 and lens.max() <= 60.0:
            return list(pts)
    return list(np.linspace(a, b, nmin + 1)[1:-1])


def build_map(ref: Ref, specs: list[LaneSpec], rng: np.random.Generator, topology: bool, edges: bool,
              road_edges: bool = False, prefix: str = "") -> MapData:
    # forced cuts: merge stations in the target, split stations in the source
    by = {sp.name: sp for sp in specs}
    for sp in specs:
        if sp.end_into:
            by[sp.end_into].cuts.append(sp.s1)
        if sp.branch_from:
            by[sp.branch_from].cuts.append(sp.s0)
    pieces: dict[str, list[tuple[str, float, float]]] = {}
    for sp in specs:
        forced = sorted({c for c in sp.cuts if sp.s0 + 1e-6 < c < sp.s1 - 1e-6})
        stations = [sp.s0]
        for a, b in zip([sp.s0, *forced], [*forced, sp.s1]):
            stations += _random_cuts(rng, a, b) + [b]
        ps = []
        for j, (a, b) in enumerate(zip(stations[:-1], stations[1:])):
            ps.append((f"{prefix}{sp.name}_{j}", a, b))
        pieces[sp.name] = ps

    def piece_at(name: str, s: float, starting: bool) -> str:
        for pid, a, b in pieces[name]:
            if starting and abs(a - s) < 1e-6:
                return pid
            if not starting and abs(b - s) < 1e-6:
                return pid
        for pid, a, b in pieces[name]:
            if a <= s <= b:
                return pid
        return pieces[name][-1][0]

    succ: dict[str, list[str]] = {}
    pred: dict[str, list[str]] = {}
    for sp in specs:
        ps = [p[0] for p in pieces[sp.name]]
        if sp.opposite:
            ps = ps[::-1]
        for u, v in zip(ps[:-1], ps[1:]):
            succ.setdefault(u, []).append(v)
            pred.setdefault(v, []).append(u)
        if sp.end_into:
            u, v = pieces[sp.name][-1][0], piece_at(sp.end_into, sp.s1, starting=True)
            succ.setdefault(u, []).append(v)
            pred.setdefault(v, []).append(u)
        if sp.branch_from:
            u, v = piece_at(sp.branch_from, sp.s0, starting=False), pieces[sp.name][0][0]
            succ.setdefault(u, []).append(v)
            pred.setdefault(v, []).append(u)

    lanes = []
    for sp in specs:
        for pid, a, b in pieces[sp.name]:
            step = float(rng.uniform(0.5, 2.5))
            n = max(2, int(round((b - a) / step)) + 1)
            s = np.linspace(a, b, n)
            d = sp.d(s)
            c = ref.point(s, d)
            hw = sp.width / 2
            le = ref.point(s, d + (-hw if sp.opposite else hw))
            re = ref.point(s, d + (hw if sp.opposite else -hw))
            if sp.opposite:
                c, le, re = c[::-1], le[::-1], re[::-1]
            kw = {}
            if edges:
                kw = {"left_edge": le, "right_edge": re}
            if topology:
                kw["successors"] = tuple(succ.get(pid, ()))
                kw["predecessors"] = tuple(pred.get(pid, ()))
            lanes.append(Lane(id=pid, center=c, **kw))
    # shuffle lane order so that nothing depends on it
    order = rng.permutation(len(lanes))
    lanes = [lanes[i] for i in order]
    rel = []
    if road_edges:
        lo = min(specs, key=lambda sp: float(sp.d(np.array([0.0]))[0]))
        hi = max(specs, key=lambda sp: float(sp.d(np.array([0.0]))[0]))
        a = max(lo.s0, hi.s0)
        b = min(lo.s1, hi.s1)
        s = np.linspace(a, b, int((b - a) / 2) + 2)
        rel.append(ref.point(s, lo.d(s) - lo.width / 2))
        rel.append(ref.point(s, hi.d(s) + hi.width / 2))
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=tuple(rel))


# ---------------------------------------------------------------- plans
def stations(v0: float, v1: float, t0: float = 0.0, t1: float = 6.4) -> np.ndarray:
    v = v0 + (v1 - v0) * np.clip((T - t0) / (t1 - t0), 0.0, 1.0)
    return np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT_S)])


def plan_xy(ref: Ref, s: np.ndarray, lat: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    jitter = float(rng.uniform(0.0, 0.04)) * (1 - np.cos(2 * np.pi * T / float(rng.uniform(3.0, 6.0))))
    xy = ref.point(s, lat + jitter)
    return xy - xy[0]


def trajectory(xy: np.ndarray) -> Trajectory:
    ts = (np.arange(N_POSES) * 100_000).astype(np.int64)
    return Trajectory(timestamps_us=ts, xy_rig_m=xy)


# ---------------------------------------------------------------- cases
@dataclass
class Case:
    id: str
    family: str       # "ordinary" | "merge_exit"
    maneuver: str     # what the plan does
    role: str         # "match" | "mirror" | "different" | ...
    cot: str
    expected: str     # "consistent" | "inconsistent" | "either"
    geometry: str
    pair: Pair
    note: str = ""


def passes(expected: str, got: str) -> bool:
    if expected == "either":
        return got in ("consistent", "inconsistent")
    return expected == got
