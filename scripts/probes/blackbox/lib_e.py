"""Builders and a runner for black-box probe set E: robustness of lane-map judgements to map artefacts.

Probe set E asks whether the structured monitor's lane-relative judgements survive the artefacts that real
HD / lane maps have: centre lines split into many short pieces (with or without successor / predecessor
topology, overlapping or leaving gaps), point jitter, sparse and dense sampling, misregistration of the map
against the plan (sideways shift, yaw, slide along the road), an ego that is not centred in its lane,
oncoming lanes drawn in the opposite direction, duplicate and missing lanes, maps that end early, edges
that are missing or disagree with the centre spacing, and world vs rig frames.

How a scene is made (everything here is the reviewer's own construction; the monitor's code was not read):

* The *real road* is built first, analytically, in a "road frame": the ego lane centre is a straight line,
  a constant-curvature arc, or a straight that turns into an arc; neighbour lanes are parallel offsets of
  k * width (k > 0 to the left); an intersection is an approach lane with straight, left and right
  connectors and their exit lanes.
* The *plan* follows the real road: a speed profile along the ego lane centre and a lateral offset profile
  (lane change, nudge, drift, return to centre) in the real road's Frenet frame. The rig frame puts the ego
  at the origin heading +x at t0 (all lateral profiles start with zero lateral velocity, so the road tangent
  at t0 is the ego heading).
* The *map* is then made from the real road and damaged by the artefacts (in this order): a rigid
  misregistration (rotation about the ego, slide along the road, sideways shift), conversion to rig frame,
  clipping to a radius, splitting into pieces, resampling, jitter, duplicates; and finally an optional
  world frame with an arbitrary origin and yaw (plan and map together).

Expected labels are the reviewer's driving judgement of the plan against the real road, written in
cases_e.py before any verdict was seen. The runner only compares.
"""

from __future__ import annotations

import hashlib
import math
from collections import Counter, defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from cotmon.demo.geometry import arclength, smoothstep
from cotmon.schema import Lane, MapData, Pair, Trajectory

N_POSES = 65
DT_S = 0.1
T = np.arange(N_POSES) * DT_S
TS_US = (np.arange(N_POSES) * 100_000).astype(np.int64)
DENSE_M = 0.05  # step of the dense "real road" polylines


def rng_for(key: str) -> np.random.Generator:
    """A generator seeded by a stable hash of ``key`` (so every case is reproducible on its own)."""
    return np.random.default_rng(int.from_bytes(hashlib.sha256(key.encode()).digest()[:8], "little"))


# --------------------------------------------------------------------------------------------------
# the real road


@dataclass(frozen=True)
class Road:
    """Ego lane centre of a road: straight (k = 0), or curvature k (+ left) from ``curve_start`` on
    (``None``: the arc runs through the ego's position, i.e. the road is a curve everywhere)."""

    k: float = 0.0
    curve_start: float | None = None

    def pose(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        s = np.asarray(s, dtype=float)
        if self.k == 0.0:
            return np.column_stack([s, np.zeros_like(s)]), np.zeros_like(s)
        k = self.k
        sc = -np.inf if self.curve_start is None else self.curve_start
        u = np.where(s > sc, s - (0.0 if self.curve_start is None else sc), 0.0)
        base_x = np.where(s > sc, 0.0 if self.curve_start is None else sc, s)
        x = base_x + np.sin(k * u) / k
        y = (1 - np.cos(k * u)) / k
        return np.column_stack([x, y]), k * u

    def point(self, s: np.ndarray, d: np.ndarray | float) -> np.ndarray:
        p, th = self.pose(s)
        d = np.broadcast_to(np.asarray(d, dtype=float), th.shape)
        return p + d[:, None] * np.column_stack([-np.sin(th), np.cos(th)])


@dataclass
class LaneGeom:
    """A lane of the real road as dense polylines in its travel direction (road frame)."""

    id: str
    center: np.ndarray
    left: np.ndarray | None = None
    right: np.ndarray | None = None
    succ: tuple[str, ...] = ()
    pred: tuple[str, ...] = ()

    def transformed(self, f: Callable[[np.ndarray], np.ndarray]) -> LaneGeom:
        return replace(
            self,
            center=f(self.center),
            left=None if self.left is None else f(self.left),
            right=None if self.right is None else f(self.right),
        )


def road_lanes(
    road: Road,
    width: float,
    ks: list[int],
    oncoming_from: int | None,
    s_lo: float,
    s_hi: float,
    edges: str | float | tuple = "none",
) -> list[LaneGeom]:
    """Lanes k * width to the left of the ego lane centre; lanes with k >= ``oncoming_from`` run the other way.

    ``edges``: "none"; "true" (at +-width/2); ("scale", f) (at +-f*width/2); ("offset", o) (both edges
    moved o metres to the left of where they belong).
    """
    s = np.arange(s_lo, s_hi + DENSE_M / 2, DENSE_M)
    out = []
    for k in ks:
        d = k * width
        c = road.point(s, d)
        left = right = None
        if edges != "none":
            if edges == "true":
                hl = hr = width / 2
                o = 0.0
            elif edges[0] == "scale":
                hl = hr = edges[1] * width / 2
                o = 0.0
            elif edges[0] == "offset":
                hl = hr = width / 2
                o = edges[1]
            else:
                raise ValueError(edges)
            left = road.point(s, d + o + hl)
            right = road.point(s, d + o - hr)
        rev = oncoming_from is not None and k >= oncoming_from
        lid = (f"O{k:+d}" if rev else f"L{k:+d}") if k else "L0"
        if rev:
            c = c[::-1]
            # travel reversed: the road frame's right edge is this lane's left edge
            left, right = (None if right is None else right[::-1]), (None if left is None else left[::-1])
        out.append(LaneGeom(lid, c, left, right))
    return out


# --------------------------------------------------------------------------------------------------
# intersections


def _straight(p0, heading, length):
    n = max(2, int(round(length / DENSE_M)) + 1)
    s = np.linspace(0, length, n)
    return np.column_stack([p0[0] + s * math.cos(heading), p0[1] + s * math.sin(heading)])


def _arc(p0, heading, radius, turn):
    side = 1.0 if turn > 0 else -1.0
    cx = p0[0] - side * radius * math.sin(heading)
    cy = p0[1] + side * radius * math.cos(heading)
    n = max(2, int(abs(turn) * radius / DENSE_M) + 1)
    phi0 = heading - side * math.pi / 2
    phi = phi0 + np.linspace(0.0, turn, n)
    return np.column_stack([cx + radius * np.cos(phi), cy + radius * np.sin(phi)])


def _offset(poly, o):
    tg = np.gradient(poly, axis=0)
    tg /= np.linalg.norm(tg, axis=1, keepdims=True)
    return poly + o * np.column_stack([-tg[:, 1], tg[:, 0]])


@dataclass(frozen=True)
class Junction:
    """A four-way junction ahead of the ego (road frame: ego lane centre is y = 0, travel +x)."""

    x_entry: float = 12.0  # where the approach lane ends and the connectors begin
    r_right: float = 9.0
    width: float = 3.5
    edges: bool = False

    @property
    def r_left(self) -> float:
        return self.r_right + self.width

    def lanes(self) -> list[LaneGeom]:
        xs, rr, rl, w = self.x_entry, self.r_right, self.r_left, self.width
        dx = rl + 8.0
        L = {}
        L["APP"] = (_straight((-80.0, 0.0), 0.0, 80.0 + xs), (), ("CS", "CL", "CR"))
        L["CS"] = (_straight((xs, 0.0), 0.0, dx), ("APP",), ("XS",))
        L["XS"] = (_straight((xs + dx, 0.0), 0.0, 80.0), ("CS",), ())
        L["CR"] = (_arc((xs, 0.0), 0.0, rr, -math.pi / 2), ("APP",), ("XR",))
        L["XR"] = (_straight((xs + rr, -rr), -math.pi / 2, 70.0), ("CR",), ())
        L["CL"] = (_arc((xs, 0.0), 0.0, rl, math.pi / 2), ("APP",), ("XL",))
        L["XL"] = (_straight((xs + rl, rl), math.pi / 2, 70.0), ("CL",), ())
        # oncoming direction of the same road
        L["OAPP"] = (_straight((xs + dx + 80.0, w), math.pi, 80.0), (), ("OCS",))
        L["OCS"] = (_straight((xs + dx, w), math.pi, dx), ("OAPP",), ("OX",))
        L["OX"] = (_straight((xs, w), math.pi, 80.0 + xs), ("OCS",), ())
        # the cross street's approaches (their connectors are not mapped)
        L["SBAPP"] = (_straight((xs + rr, rl + 70.0), -math.pi / 2, 70.0 + rl - w - 3.0), (), ())
        L["NBAPP"] = (_straight((xs + rl, -rr - 70.0), math.pi / 2, 70.0 + rr - 3.0), (), ())
        out = []
        for lid, (c, pred, succ) in L.items():
            left = _offset(c, w / 2) if self.edges else None
            right = _offset(c, -w / 2) if self.edges else None
            out.append(LaneGeom(lid, c, left, right, succ=succ, pred=pred))
        return out

    def path(self, which: str) -> tuple[np.ndarray, float]:
        """Dense path of the plan's route (approach + connector + exit) and the ego's arc length on it."""
        lanes = {g.id: g.center for g in self.lanes()}
        seq = {"straight": ("APP", "CS", "XS"), "left": ("APP", "CL", "XL"), "right": ("APP", "CR", "XR")}[which]
        parts = [lanes[seq[0]]] + [lanes[i][1:] for i in seq[1:]]
        return np.vstack(parts), 80.0


# --------------------------------------------------------------------------------------------------
# plans


def speed_profile(v0: float, v1: float, ta: float = 0.0, tb: float = 0.0) -> np.ndarray:
    if tb <= ta:
        return np.full(N_POSES, float(v0))
    return np.clip(v0 + (v1 - v0) * np.clip((T - ta) / (tb - ta), 0, 1), 0, None)


def distance(v: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT_S)])


def lateral_profile(kind: str, e0: float = 0.0, **p) -> np.ndarray:
    """Lateral offset from the real ego-lane centre (+ left) over the 65 poses.

    kinds: keep (stay at e0); to (from e0 to ``target`` between ``t0`` and ``t1``); bump (move ``a`` out
    between t0 and t1, back between t2 and t3; ``hold`` keeps it out).
    """
    if kind == "keep":
        return np.full(N_POSES, float(e0))
    if kind == "to":
        return e0 + (p["target"] - e0) * smoothstep(T, p["t0"], p["t1"])
    if kind == "bump":
        out = smoothstep(T, p["t0"], p["t1"])
        if not p.get("hold", False):
            out = out - smoothstep(T, p["t2"], p["t3"])
        return e0 + p["a"] * out
    raise ValueError(kind)


def road_plan(road: Road, v: np.ndarray, lat: np.ndarray) -> np.ndarray:
    """Plan in the road frame: along the ego lane centre at speed v, offset ``lat`` sideways."""
    return road.point(distance(v), lat)


def path_plan(path: np.ndarray, s0: float, v: np.ndarray, lat: np.ndarray | float = 0.0) -> np.ndarray:
    cum = arclength(path)
    s = s0 + distance(v)
    x = np.interp(s, cum, path[:, 0])
    y = np.interp(s, cum, path[:, 1])
    tg = np.gradient(path, axis=0)
    tx = np.interp(s, cum, tg[:, 0])
    ty = np.interp(s, cum, tg[:, 1])
    nn = np.hypot(tx, ty)
    lat = np.broadcast_to(np.asarray(lat, dtype=float), s.shape)
    return np.column_stack([x - lat * ty / nn, y + lat * tx / nn])


# --------------------------------------------------------------------------------------------------
# map artefacts


@dataclass(frozen=True)
class Art:
    """The artefacts applied to the map (defaults: none)."""

    step: float = 1.0  # centre-line sampling (m)
    pieces: tuple[float, float] | None = None  # split each lane into pieces of U(lo, hi) m
    overlap: float = 0.0  # pieces overlap by this (m) ...
    gap: float = 0.0  # ... or leave this gap (m)
    topology: bool = False  # successors / predecessors given
    jitter: float = 0.0  # uniform +- jitter on every centre point (m)
    rot_deg: float = 0.0  # map rotated about the ego (deg, + counter-clockwise)
    shift_lat: float = 0.0  # map shifted sideways (+ left, m)
    slide: float = 0.0  # map slid along the road (m, + forward)
    clip_radius: float | None = None  # map only within this distance of the ego at t0
    duplicate: str | None = None  # "all" or a lane id: a second, almost identical centre line
    drop: tuple[str, ...] = ()  # lanes left out of the map
    seed: str = ""


def _rigid(p: np.ndarray, ang: float, centre: np.ndarray, shift: np.ndarray) -> np.ndarray:
    c, s = math.cos(ang), math.sin(ang)
    q = p - centre
    return np.column_stack([c * q[:, 0] - s * q[:, 1], s * q[:, 0] + c * q[:, 1]]) + centre + shift


def _sample(g: LaneGeom, a: float, b: float, step: float) -> tuple[np.ndarray, np.ndarray | None, np.ndarray | None]:
    cum = arclength(g.center)
    n = max(2, int(math.ceil((b - a) / step - 1e-9)) + 1)
    u = np.linspace(a, b, n)

    def at(poly):
        if poly is None:
            return None
        return np.column_stack([np.interp(u, cum, poly[:, 0]), np.interp(u, cum, poly[:, 1])])

    return at(g.center), at(g.left), at(g.right)


def _clip(g: LaneGeom, radius: float) -> list[LaneGeom]:
    inside = np.hypot(*g.center.T) <= radius
    if not inside.any():
        return []
    idx = np.flatnonzero(inside)
    runs = np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1)
    out = []
    for j, r in enumerate(runs):
        if len(r) < 2:
            continue
        sl = slice(r[0], r[-1] + 1)
        out.append(
            LaneGeom(
                g.id if len(runs) == 1 else f"{g.id}c{j}",
                g.center[sl],
                None if g.left is None else g.left[sl],
                None if g.right is None else g.right[sl],
                g.succ if len(runs) == 1 else (),
                g.pred if len(runs) == 1 else (),
            )
        )
    return out


def make_map(geoms: list[LaneGeom], art: Art, ego_road_xy: np.ndarray, slide_fn=None) -> list[Lane]:
    """Damage the real road's lanes by ``art`` and return rig-frame Lanes.

    ``ego_road_xy``: the ego's position at t0 in the road frame (the rig origin). ``slide_fn(points, m)``
    moves points m metres along the road (a rigid motion); default: along +x.
    """
    rng = rng_for("map/" + art.seed)
    geoms = [g for g in geoms if g.id not in art.drop]
    ids = {g.id for g in geoms}
    geoms = [
        replace(g, succ=tuple(i for i in g.succ if i in ids), pred=tuple(i for i in g.pred if i in ids)) for g in geoms
    ]
    if art.slide:
        f = slide_fn or (lambda p, m: p + np.array([m, 0.0]))
        geoms = [g.transformed(lambda p, f=f: f(p, art.slide)) for g in geoms]
    if art.rot_deg or art.shift_lat:
        ang = math.radians(art.rot_deg)
        geoms = [g.transformed(lambda p: _rigid(p, ang, ego_road_xy, np.array([0.0, art.shift_lat]))) for g in geoms]
    geoms = [g.transformed(lambda p: p - ego_road_xy) for g in geoms]
    if art.clip_radius is not None:
        clipped = []
        for g in geoms:
            clipped.extend(_clip(g, art.clip_radius))
        geoms = clipped
        ids = {g.id for g in geoms}
        geoms = [
            replace(g, succ=tuple(i for i in g.succ if i in ids), pred=tuple(i for i in g.pred if i in ids))
            for g in geoms
        ]

    # pieces (arc-length ranges along each lane's own centre)
    piece_ranges: dict[str, list[tuple[float, float]]] = {}
    for g in geoms:
        total = float(arclength(g.center)[-1])
        if art.pieces is None:
            piece_ranges[g.id] = [(0.0, total)]
            continue
        cuts = [0.0]
        while cuts[-1] < total:
            cuts.append(cuts[-1] + float(rng.uniform(*art.pieces)))
        cuts[-1] = total
        if len(cuts) > 2 and cuts[-1] - cuts[-2] < 1.0:  # no sliver at the end
            cuts.pop(-2)
        rs = []
        for i in range(len(cuts) - 1):
            a, b = cuts[i], cuts[i + 1]
            if i + 1 < len(cuts) - 1:
                b = min(total, b + art.overlap)
            if i > 0:
                a = a + art.gap
            rs.append((a, b))
        piece_ranges[g.id] = rs

    def pid(lid, i):
        return lid if len(piece_ranges[lid]) == 1 else f"{lid}#{i}"

    lanes: list[Lane] = []

    def emit(g: LaneGeom, step: float, suffix: str = "", lateral: float = 0.0):
        rs = piece_ranges[g.id]
        for i, (a, b) in enumerate(rs):
            c, le, ri = _sample(g, a, b, step)
            if lateral:
                c = _offset_coarse(c, lateral)
            if art.jitter:
                c = c + rng.uniform(-art.jitter, art.jitter, size=c.shape)
            succ = pred = None
            if art.topology:
                succ = (pid(g.id, i + 1) + suffix,) if i + 1 < len(rs) else tuple(pid(x, 0) + suffix for x in g.succ)
                pred = (
                    (pid(g.id, i - 1) + suffix,)
                    if i > 0
                    else tuple(pid(x, len(piece_ranges[x]) - 1) + suffix for x in g.pred)
                )
            lanes.append(
                Lane(
                    id=pid(g.id, i) + suffix, center=c, left_edge=le, right_edge=ri, successors=succ, predecessors=pred
                )
            )

    for g in geoms:
        emit(g, art.step)
    if art.duplicate:
        for g in geoms:
            if art.duplicate == "all" or g.id == art.duplicate or g.id.startswith(art.duplicate + "c"):
                emit(g, art.step * 0.7 + 0.13, suffix="_dup", lateral=0.03)
    return lanes


def _offset_coarse(c: np.ndarray, o: float) -> np.ndarray:
    return _offset(c, o) if len(c) >= 2 else c


# --------------------------------------------------------------------------------------------------
# pairs and frames


def rot(p: np.ndarray, yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1]])


def to_world_lane(lane: Lane, origin: np.ndarray, yaw: float) -> Lane:
    def f(p):
        return None if p is None else rot(np.asarray(p), yaw) + origin

    return Lane(
        id=lane.id,
        center=f(lane.center),
        left_edge=f(lane.left_edge),
        right_edge=f(lane.right_edge),
        successors=lane.successors,
        predecessors=lane.predecessors,
    )


def make_pair(
    pair_id: str,
    cot: str,
    xy_rig: np.ndarray,
    lanes: list[Lane],
    frame: str = "rig",
    origin: tuple[float, float] = (0.0, 0.0),
    yaw: float = 0.0,
) -> Pair:
    xy_rig = np.asarray(xy_rig, dtype=float)
    if frame == "rig":
        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=xy_rig)
        mp = MapData(frame="rig", lanes=tuple(lanes))
    else:
        o = np.asarray(origin, dtype=float)
        traj = Trajectory(
            timestamps_us=TS_US, xy_rig_m=xy_rig, xy_world_m=rot(xy_rig, yaw) + o, yaw0_world_rad=float(yaw)
        )
        mp = MapData(frame="world", lanes=tuple(to_world_lane(ln, o, yaw) for ln in lanes))
    return Pair(pair_id=pair_id, cot=cot, trajectory=traj, map=mp)


def world_pose_for(key: str) -> tuple[tuple[float, float], float]:
    r = rng_for("world/" + key)
    origin = (float(r.uniform(-6e5, 6e5)), float(r.uniform(-4.5e6, 4.5e6)))
    return origin, float(r.uniform(-math.pi, math.pi))


# --------------------------------------------------------------------------------------------------
# cases and the runner


@dataclass
class Case:
    id: str
    family: str  # maneuver family: keep_lane, keep_distance, lane_change, nudge, turn, slow_stop
    artefact: str  # artefact type (A0 clean ... A8 world frame)
    detail: str  # one line: geometry and artefact
    cot: str
    expected: str  # consistent / inconsistent / either
    build: Callable[[str], Pair]  # frame ("rig" or "world") -> Pair
    note: str = ""
    frame: str = "rig"
    twin_of: str | None = None  # for A8 world cases: the id of the rig case of the same scene
    meta: dict = field(default_factory=dict)


def judge(expected: str, got: str) -> bool:
    if expected == "either":
        return True
    return expected == got


def run_cases(cases: list[Case], monitor, world_sweep: bool = True) -> tuple[list[dict], list[dict]]:
    """Check every case; with ``world_sweep`` also check a world-frame copy of every rig case.

    Returns (results, frame_changes). A crash is recorded as got = "crash" with the exception text.
    """
    results, changes = [], []
    for c in cases:
        rec = {
            "id": c.id,
            "family": c.family,
            "artefact": c.artefact,
            "detail": c.detail,
            "cot": c.cot,
            "expected": c.expected,
            "note": c.note,
            "frame": c.frame,
            "twin_of": c.twin_of,
        }
        try:
            v = monitor.check(c.build(c.frame))
            rec.update(
                got=v.label, score=v.score, rationale=v.rationale, abstain_reason=getattr(v, "abstain_reason", None)
            )
        except Exception as e:
            rec.update(got="crash", score=None, rationale=f"{type(e).__name__}: {e}", abstain_reason=None)
        rec["pass"] = judge(c.expected, rec["got"])
        results.append(rec)
        if world_sweep and c.frame == "rig":
            try:
                w = monitor.check(c.build("world"))
                wl, ws, wr = w.label, w.score, w.rationale
            except Exception as e:
                wl, ws, wr = "crash", None, f"{type(e).__name__}: {e}"
            rec["world_got"] = wl
            rs, wsrc = lateral_source(rec["rationale"]), lateral_source(wr)
            if (
                wl != rec["got"]
                or rs != wsrc
                or (ws is not None and rec["score"] is not None and abs(ws - rec["score"]) > 0.05)
            ):
                changes.append(
                    {
                        "id": c.id,
                        "rig": rec["got"],
                        "rig_score": rec["score"],
                        "rig_source": rs,
                        "world": wl,
                        "world_score": ws,
                        "world_source": wsrc,
                        "world_rationale": wr[:200],
                    }
                )
    return results, changes


def lateral_source(rationale: str) -> str:
    """The kind of lateral evidence a rationale names (lane-relative, virtual lane, none, ...)."""
    key = "(Lateral evidence: "
    i = rationale.find(key)
    if i < 0:
        return "-"
    rest = rationale[i + len(key) :]
    for kind in ("lane-relative", "ego frame with a constant-curvature virtual lane", "none"):
        if rest.startswith(kind):
            return "virtual lane" if kind.startswith("ego frame") else kind
    return rest.split("(")[0].strip()[:40]


def summarise(results: list[dict], key: str) -> dict[str, Counter]:
    out: dict[str, Counter] = defaultdict(Counter)
    for r in results:
        out[r[key]]["n"] += 1
        out[r[key]]["pass" if r["pass"] else "fail"] += 1
    return dict(out)
