"""Helpers for black-box probe set D: lane maps with merges, lane drops, on-ramps, forks/exits and splits.

The reviewer who wrote this saw only the README, ``cotmon.schema`` and ``cotmon.demo.geometry``, never the
monitor's code. Every scene is built in a *road frame*: a reference line of given curvature (straight,
constant radius, or a curve that starts/ends ahead) parameterised by arc length ``s`` (s = 0 near the ego),
and lanes described as lateral offsets from that line as functions of ``s`` (+ = left), or as explicit
polylines (junction connectors). Lanes are cut into pieces of 10-60 m as real maps are, with or without
successor/predecessor topology and with or without edges. The plan is a speed profile plus a lateral
offset as a function of ``(s, t)``. Finally scene and plan are moved into the ego rig frame (first pose at
the origin, initial tangent along +x) or, for some cases, into a world frame.

The runner (``run_cases``) checks every case with the structured monitor and compares the verdict with the
expectation written in ``cases_d.py`` before any verdict was seen.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import sys
import traceback
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from cotmon.demo.geometry import arc, offset_polyline, smoothstep
from cotmon.schema import Lane, MapData, Pair, Trajectory

N = 65
DT = 0.1
T = np.arange(N) * DT
T_US = (np.arange(N) * 100_000).astype(np.int64)

_MONITOR = None


def monitor():
    global _MONITOR
    if _MONITOR is None:
        from cotmon.monitors import create_monitor

        _MONITOR = create_monitor("structured")
    return _MONITOR


# ----------------------------------------------------------------------------------------------------------
# speed profiles (arrays of 65 speeds)
# ----------------------------------------------------------------------------------------------------------
def v_const(v: float) -> np.ndarray:
    return np.full(N, float(v))


def v_ramp(v0: float, v1: float, t0: float = 0.0, t1: float = 6.4) -> np.ndarray:
    return v0 + (v1 - v0) * np.clip((T - t0) / (t1 - t0), 0.0, 1.0)


def v_stop(v0: float, a: float, t_start: float = 0.0) -> np.ndarray:
    return np.clip(v0 - a * np.clip(T - t_start, 0.0, None), 0.0, None)


def travel(v: np.ndarray) -> float:
    return float(np.sum((v[1:] + v[:-1]) / 2 * DT))


def time_at(v: np.ndarray, s: float) -> float:
    """Time at which a plan with speed profile v (starting at s=0) reaches arc length s."""
    cum = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT)])
    if s >= cum[-1]:
        return float(T[-1] + (s - cum[-1]) / max(v[-1], 0.1))
    return float(np.interp(s, cum, T))


# ----------------------------------------------------------------------------------------------------------
# road reference line
# ----------------------------------------------------------------------------------------------------------
def _cumtrapz(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    out = np.zeros_like(y)
    out[1:] = np.cumsum((y[1:] + y[:-1]) / 2 * np.diff(x))
    return out


def k_const(R: float | None, side: int = 1) -> Callable[[np.ndarray], np.ndarray]:
    """Constant curvature; side +1 = curving left, -1 = right; R None = straight."""
    k = 0.0 if R is None else side / R
    return lambda s: np.full_like(np.asarray(s, dtype=float), k)


def k_entry(R: float, side: int, s_c: float, length: float = 40.0) -> Callable[[np.ndarray], np.ndarray]:
    """Straight until s_c, then curvature ramps (clothoid) to side/R over `length`."""
    return lambda s: side / R * np.clip((np.asarray(s, dtype=float) - s_c) / length, 0.0, 1.0)


def k_leave(R: float, side: int, s_c: float, length: float = 40.0) -> Callable[[np.ndarray], np.ndarray]:
    """Curve of radius R until s_c, then curvature ramps down to straight over `length`."""
    return lambda s: side / R * (1.0 - np.clip((np.asarray(s, dtype=float) - s_c) / length, 0.0, 1.0))


class Road:
    """Reference line through the origin (s = 0) with heading 0 there, integrated from a curvature k(s)."""

    def __init__(self, kappa: Callable[[np.ndarray], np.ndarray], label: str, s_min: float = -150.0,
                 s_max: float = 600.0, ds: float = 0.25):
        self.kappa = kappa
        self.label = label
        parts = []
        for sign, length in ((-1.0, -s_min), (1.0, s_max)):
            u = np.arange(0.0, length + ds / 2, ds)
            s = sign * u
            h = sign * _cumtrapz(kappa(s), u)
            x = sign * _cumtrapz(np.cos(h), u)
            y = sign * _cumtrapz(np.sin(h), u)
            parts.append((s, h, x, y))
        (sn, hn, xn, yn), (sp, hp, xp, yp) = parts
        self.s = np.concatenate([sn[:0:-1], sp])
        self.h = np.concatenate([hn[:0:-1], hp])
        self.x = np.concatenate([xn[:0:-1], xp])
        self.y = np.concatenate([yn[:0:-1], yp])

    def pose(self, s):
        s = np.asarray(s, dtype=float)
        return np.interp(s, self.s, self.x), np.interp(s, self.s, self.y), np.interp(s, self.s, self.h)

    def at(self, s, d) -> np.ndarray:
        x, y, h = self.pose(s)
        d = np.broadcast_to(np.asarray(d, dtype=float), np.shape(x))
        return np.column_stack([x - d * np.sin(h), y + d * np.cos(h)])


# ----------------------------------------------------------------------------------------------------------
# lateral offset functions of s (lanes) and of (s, t) (plans)
# ----------------------------------------------------------------------------------------------------------
def off_const(d: float):
    return lambda s: np.full_like(np.asarray(s, dtype=float), d)


def off_taper(d0: float, d1: float, sa: float, sb: float):
    """d0 before sa, d1 after sb, a smooth cubic in between (a lane-drop taper or a lane opening)."""
    return lambda s: d0 + (d1 - d0) * smoothstep(np.asarray(s, dtype=float), sa, sb)


def _spread(u: np.ndarray, theta_deg: float, ltr: float) -> np.ndarray:
    ta = math.tan(math.radians(theta_deg))
    u = np.clip(u, 0.0, None)
    return np.where(u < ltr, ta * u * u / (2 * ltr), ta * (u - ltr / 2))


def off_diverge(d0: float, side: int, s_f: float, theta_deg: float, ltr: float = 30.0):
    """A branch leaving offset d0 at s_f toward `side`, reaching a divergence angle theta over `ltr` m."""
    return lambda s: d0 + side * _spread(np.asarray(s, dtype=float) - s_f, theta_deg, ltr)


def off_converge(d0: float, side: int, s_g: float, theta_deg: float, ltr: float = 30.0):
    """A lane that comes in from `side` at angle theta and is parallel at offset d0 from s_g on."""
    return lambda s: d0 + side * _spread(s_g - np.asarray(s, dtype=float), theta_deg, ltr)


def off_sum(base: float, *fs):
    return lambda s: base + sum(f(s) for f in fs)


def lat_lane(off):
    """Plan lateral offset that follows a lane's offset function."""
    return lambda s, t: off(s)


def lat_shift(off, amount: float, t0: float, t1: float):
    """Follow `off` and add a smooth sideways move of `amount` between t0 and t1 (lane change / shift)."""
    return lambda s, t: off(s) + amount * smoothstep(np.asarray(t, dtype=float), t0, t1)


def lat_blend(off_a, off_b, t0: float, t1: float):
    """Move from following lane a to following lane b between t0 and t1 (a lane change between lanes)."""
    def f(s, t):
        m = smoothstep(np.asarray(t, dtype=float), t0, t1)
        return off_a(s) * (1 - m) + off_b(s) * m
    return f


# ----------------------------------------------------------------------------------------------------------
# scenes
# ----------------------------------------------------------------------------------------------------------
@dataclass
class LaneSpec:
    name: str
    width: float
    off: Callable | None = None           # offset vs road s (None: explicit polyline `pts`)
    s0: float = -100.0
    s1: float = 450.0
    pts: np.ndarray | None = None         # explicit road-frame polyline (travel direction)
    joins: tuple[str, float] | None = None  # this lane ends onto lane NAME where that lane has road-s S
    forks: tuple[str, float] | None = None  # this lane starts at the end of NAME's piece ending at road-s S


@dataclass
class Piece:
    id: str
    center: np.ndarray
    left: np.ndarray
    right: np.ndarray
    succ: list = field(default_factory=list)
    pred: list = field(default_factory=list)


def _cut(s0: float, s1: float, forced, rng, lo: float = 10.0, hi: float = 60.0) -> list[float]:
    forced = sorted(f for f in forced if s0 + 1e-6 < f < s1 - 1e-6)
    bps = [s0]
    cur = s0
    for target in [*forced, s1]:
        while target - cur > hi:
            step = float(rng.uniform(lo, hi))
            if target - cur - step < lo:
                step = (target - cur) / 2
            cur += step
            bps.append(cur)
        bps.append(target)
        cur = target
    return bps


class Scene:
    """Lanes in the road frame, cut into pieces; rendered into a MapData in any frame."""

    def __init__(self, road: Road, specs: list[LaneSpec], *, topology: bool = True, edges: bool = True,
                 seed: int = 0, label: str = ""):
        self.road = road
        self.specs = {sp.name: sp for sp in specs}
        self.topology = topology
        self.edges = edges
        self.label = label
        rng = np.random.default_rng(seed)
        forced: dict[str, set] = {sp.name: set() for sp in specs}
        for sp in specs:
            if sp.joins:
                forced[sp.joins[0]].add(sp.joins[1])
            if sp.forks:
                forced[sp.forks[0]].add(sp.forks[1])
        self.pieces: list[Piece] = []
        self.lane_pieces: dict[str, list[Piece]] = {}
        self.bps: dict[str, list[float]] = {}
        for sp in specs:
            if sp.pts is None:
                bps = _cut(sp.s0, sp.s1, forced[sp.name], rng)
                step = float(rng.uniform(1.0, 2.5))
                chunks, idx = [], [0]
                for a, b in itertools.pairwise(bps):
                    n = max(1, int(math.ceil((b - a) / step)))
                    seg = np.linspace(a, b, n + 1)
                    chunks.append(seg if not chunks else seg[1:])
                    idx.append(idx[-1] + n)
                s_all = np.concatenate(chunks)
                center = road.at(s_all, sp.off(s_all))
            else:
                pts = np.asarray(sp.pts, dtype=float)
                cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
                bps = _cut(0.0, float(cum[-1]), (), rng)
                idx = [int(np.argmin(np.abs(cum - b))) for b in bps]
                idx[0], idx[-1] = 0, len(pts) - 1
                idx = sorted(set(idx))
                center = pts
            left = offset_polyline(center, sp.width / 2)
            right = offset_polyline(center, -sp.width / 2)
            lp = []
            for k, (a, b) in enumerate(itertools.pairwise(idx)):
                p = Piece(f"{sp.name}{k}", center[a:b + 1].copy(), left[a:b + 1].copy(), right[a:b + 1].copy())
                if lp:
                    lp[-1].succ.append(p.id)
                lp.append(p)
            self.lane_pieces[sp.name] = lp
            self.bps[sp.name] = bps
            self.pieces.extend(lp)
        byid = {p.id: p for p in self.pieces}
        for sp in specs:
            if sp.joins:
                tgt, s = sp.joins
                k = int(np.argmin(np.abs(np.asarray(self.bps[tgt]) - s)))
                assert abs(self.bps[tgt][k] - s) < 1e-6, (sp.name, tgt, s)
                self.lane_pieces[sp.name][-1].succ.append(self.lane_pieces[tgt][k].id)
            if sp.forks:
                src, s = sp.forks
                k = int(np.argmin(np.abs(np.asarray(self.bps[src]) - s)))
                assert abs(self.bps[src][k] - s) < 1e-6, (sp.name, src, s)
                self.lane_pieces[src][k - 1].succ.append(self.lane_pieces[sp.name][0].id)
        for p in self.pieces:
            for q in p.succ:
                byid[q].pred.append(p.id)

    def lanes(self, tf) -> tuple[Lane, ...]:
        out = []
        for p in self.pieces:
            out.append(Lane(
                id=p.id,
                center=tf(p.center),
                left_edge=tf(p.left) if self.edges else None,
                right_edge=tf(p.right) if self.edges else None,
                successors=tuple(p.succ) if self.topology else None,
                predecessors=tuple(p.pred) if self.topology else None,
            ))
        return tuple(out)

    def tags(self) -> str:
        return f"{self.label} topo={'y' if self.topology else 'n'} edges={'y' if self.edges else 'n'}"


# ----------------------------------------------------------------------------------------------------------
# plans
# ----------------------------------------------------------------------------------------------------------
@dataclass
class Plan:
    xy: np.ndarray          # road-frame poses (65, 2)
    h0: float               # road-frame heading of the plan's tangent at t0
    note: str
    d: np.ndarray | None = None   # lateral offset series from the road reference (offset plans)


def plan_offset(road: Road, lat, v: np.ndarray, note: str = "", s0: float = 0.0) -> Plan:
    v = np.asarray(v, dtype=float)
    s = np.empty(N)
    s[0] = s0
    for i in range(N - 1):
        d = float(lat(np.array([s[i]]), np.array([T[i]]))[0])
        k = float(road.kappa(np.array([s[i]]))[0])
        s[i + 1] = s[i] + 0.5 * (v[i] + v[i + 1]) * DT / max(1.0 - k * d, 0.2)
    d = np.asarray(lat(s, T), dtype=float)
    xy = road.at(s, d)
    eps = 0.05
    a = road.at(np.array([s0]), lat(np.array([s0]), np.array([0.0])))[0]
    b = road.at(np.array([s0 + eps]), lat(np.array([s0 + eps]), np.array([eps / max(v[0], 0.5)])))[0]
    h0 = math.atan2(b[1] - a[1], b[0] - a[0])
    return Plan(xy, h0, note, d)


def plan_path(path: np.ndarray, v: np.ndarray, note: str = "") -> Plan:
    """A plan along an explicit road-frame polyline starting at its first point."""
    path = np.asarray(path, dtype=float)
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    s = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT)])
    xy = np.column_stack([np.interp(s, cum, path[:, 0]), np.interp(s, cum, path[:, 1])])
    h0 = math.atan2(path[1, 1] - path[0, 1], path[1, 0] - path[0, 0])
    return Plan(xy, h0, note)


def connector_out(road: Road, s_j: float, d: float, radius: float, turn_deg: float, tail_m: float = 40.0):
    """Polyline leaving the lane at offset d at road-s s_j: an arc of `turn_deg` (+ left) and a straight tail."""
    x, y, h = road.pose(np.array([s_j]))
    start = (float(x[0] - d * math.sin(h[0])), float(y[0] + d * math.cos(h[0])))
    a = arc(start, float(h[0]), radius, math.radians(turn_deg), 0.5)
    hh = float(h[0]) + math.radians(turn_deg)
    tail = np.array([a[-1] + np.array([math.cos(hh), math.sin(hh)]) * u for u in np.arange(0.5, tail_m, 0.5)])
    return np.vstack([a, tail])


def connector_in(road: Road, s_j: float, d: float, radius: float, turn_deg: float, tail_m: float = 40.0):
    """Polyline arriving into the lane at offset d at road-s s_j after a turn of `turn_deg` (+ left turn)."""
    # build it backwards: from the join point heading backwards, turning the mirrored way, then reverse it
    x, y, h = road.pose(np.array([s_j]))
    start = (float(x[0] - d * math.sin(h[0])), float(y[0] + d * math.cos(h[0])))
    back = float(h[0]) + math.pi
    a = arc(start, back, radius, -math.radians(turn_deg), 0.5)
    hh = back - math.radians(turn_deg)
    tail = np.array([a[-1] + np.array([math.cos(hh), math.sin(hh)]) * u for u in np.arange(0.5, tail_m, 0.5)])
    return np.vstack([a, tail])[::-1].copy()


# ----------------------------------------------------------------------------------------------------------
# pairs
# ----------------------------------------------------------------------------------------------------------
def _rot(P: np.ndarray, ang: float) -> np.ndarray:
    c, s = math.cos(ang), math.sin(ang)
    return np.column_stack([c * P[:, 0] - s * P[:, 1], s * P[:, 0] + c * P[:, 1]])


def make_pair(pid: str, cot: str, scene: Scene, plan: Plan, world: tuple[float, float, float] | None = None) -> Pair:
    p0 = plan.xy[0].copy()

    def to_rig(P):
        return _rot(np.asarray(P, dtype=float) - p0, -plan.h0)

    xy_rig = to_rig(plan.xy)
    xy_rig[0] = (0.0, 0.0)
    if world is None:
        traj = Trajectory(timestamps_us=T_US, xy_rig_m=xy_rig)
        mp = MapData(frame="rig", lanes=scene.lanes(to_rig))
    else:
        yaw, ox, oy = world
        origin = np.array([ox, oy])

        def to_world(P):
            return _rot(to_rig(P), yaw) + origin

        traj = Trajectory(timestamps_us=T_US, xy_rig_m=xy_rig, xy_world_m=_rot(xy_rig, yaw) + origin,
                          yaw0_world_rad=yaw)
        mp = MapData(frame="world", lanes=scene.lanes(to_world))
    return Pair(pair_id=pid, cot=cot, trajectory=traj, map=mp)


def plan_summary(plan: Plan) -> str:
    xy = plan.xy
    dist = float(np.sum(np.hypot(*np.diff(xy, axis=0).T)))
    if plan.d is not None:
        d = plan.d
        vlat = (d[-1] - d[-6]) / 0.5
        return f"travel {dist:.0f} m, offset {d[0]:+.2f} -> {d[-1]:+.2f} m, lat vel at end {vlat:+.2f} m/s"
    return f"travel {dist:.0f} m (path plan)"


# ----------------------------------------------------------------------------------------------------------
# cases and runner
# ----------------------------------------------------------------------------------------------------------
@dataclass
class Case:
    id: str
    family: str
    expected: str        # consistent | inconsistent | either
    cot: str
    scene: Scene
    plan: Plan
    geom: str
    world: tuple[float, float, float] | None = None
    why: str = ""        # note on the expectation (e.g. why "either")

    def pair(self) -> Pair:
        return make_pair(self.id, self.cot, self.scene, self.plan, self.world)


def _passes(expected: str, got: str) -> bool:
    if expected == "either":
        return got in ("consistent", "inconsistent")
    return expected == got


def run_cases(cases: list[Case], argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description="black-box probe set D")
    ap.add_argument("-v", "--verbose", action="store_true", help="print the rationale of every failure")
    ap.add_argument("--json", metavar="OUT", help="write the results to OUT")
    ap.add_argument("--family", help="only cases of this family")
    ap.add_argument("--geom", action="store_true", help="only print each case's geometry (no monitor)")
    args = ap.parse_args(argv)
    ids = [c.id for c in cases]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise SystemExit(f"duplicate case ids: {sorted(dup)}")
    if args.family:
        cases = [c for c in cases if c.family == args.family]
    if args.geom:
        for c in cases:
            print(f"{c.id:<34} {c.expected:<12} | {c.geom} | {plan_summary(c.plan)} | {c.cot}")
        print(f"{len(cases)} cases")
        return []
    results = []
    fams: OrderedDict[str, list[int]] = OrderedDict()
    for c in cases:
        rec = {"id": c.id, "family": c.family, "cot": c.cot, "expected": c.expected, "geometry": c.geom,
               "plan": plan_summary(c.plan), "world_frame": c.world is not None,
               "topology": c.scene.topology, "edges": c.scene.edges, "note": c.why}
        try:
            v = monitor().check(c.pair())
            rec.update(got=v.label, score=v.score, rationale=v.rationale, abstain_reason=v.abstain_reason)
        except Exception as exc:  # a crash is a finding
            rec.update(got="error", score=None, rationale=f"{type(exc).__name__}: {exc}",
                       traceback=traceback.format_exc())
        rec["pass"] = _passes(c.expected, rec["got"])
        results.append(rec)
        f = fams.setdefault(c.family, [0, 0])
        f[0] += 1
        f[1] += rec["pass"]
        print(f"{c.id:<34} expected={c.expected:<12} got={rec['got']:<12} {'PASS' if rec['pass'] else 'FAIL'}")
    print()
    print("per family:")
    for fam, (n, k) in fams.items():
        print(f"  {fam:<26} {n:4d} cases  {k:4d} PASS  {n - k:4d} FAIL")
    fails = [r for r in results if not r["pass"]]
    errors = [r for r in results if r["got"] == "error"]
    if args.verbose and fails:
        print()
        print("failures:")
        for r in fails:
            print(f"- {r['id']} [{r['family']}] expected {r['expected']}, got {r['got']} (score {r['score']})")
            print(f"    CoT: {r['cot']}")
            print(f"    map: {r['geometry']}")
            print(f"    plan: {r['plan']}")
            print(f"    rationale: {r['rationale']}")
            if r.get("traceback"):
                print("    " + r["traceback"].replace("\n", "\n    "))
    if errors:
        print(f"\n{len(errors)} cases raised an exception")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(results, fh, indent=1)
    n = len(results)
    k = sum(r["pass"] for r in results)
    print(f"{n} cases, {k} PASS, {n - k} FAIL")
    return results


if __name__ == "__main__":  # pragma: no cover
    sys.exit("run cases_d.py")
