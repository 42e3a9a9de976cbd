"""Geometry helpers for held-out review T (real-log map geometry in the WORLD frame).

Scenes are drawn in a free "design" frame (metres, any orientation), then moved so that the ego at t0 sits
at the rig origin heading +x (the rig frame), then placed in a UTM-like world frame by turning the rig frame
by ``yaw0`` and translating it to a world origin (x ~ 4.3e5, y ~ 5.4e6).  Lanes are dense polylines in the
design frame, cut into short pieces joined by successors and resampled with irregular vertex spacing
(0.5-10 m, denser on tight curves), with index-aligned edges on all, some or none of the lanes.

Nothing here reads the library beyond ``cotmon.schema``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from cotmon.schema import Actor, Lane, MapData, Pair, Trajectory

N_POSES = 65
DT = 0.1
T = np.arange(N_POSES) * DT
TS_US = np.arange(N_POSES, dtype=np.int64) * 100_000


def rot(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


# --------------------------------------------------------------------------------------------------- paths
class Path:
    """A dense polyline with stations, headings and left normals; ``at(s, d)`` is the point d metres left."""

    def __init__(self, pts):
        p = np.asarray(pts, dtype=float)
        seg = np.hypot(*np.diff(p, axis=0).T)
        keep = np.r_[True, seg > 1e-9]
        self.p = p[keep]
        self.s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(self.p, axis=0).T))]
        g = np.gradient(self.p, self.s, axis=0)
        self.h = np.unwrap(np.arctan2(g[:, 1], g[:, 0]))
        k = np.gradient(self.h, self.s)
        self.k = np.abs(k)

    @property
    def length(self) -> float:
        return float(self.s[-1])

    def heading(self, s):
        s = np.asarray(s, dtype=float)
        return np.interp(s, self.s, self.h)

    def point(self, s):
        s = np.asarray(s, dtype=float)
        x = np.interp(s, self.s, self.p[:, 0])
        y = np.interp(s, self.s, self.p[:, 1])
        out = np.stack([x, y], axis=-1)
        # linear extrapolation beyond the ends
        lo = s < 0
        hi = s > self.s[-1]
        if np.any(lo):
            h0 = self.h[0]
            out[lo] = self.p[0] + np.outer(s[lo], [math.cos(h0), math.sin(h0)])
        if np.any(hi):
            h1 = self.h[-1]
            out[hi] = self.p[-1] + np.outer(s[hi] - self.s[-1], [math.cos(h1), math.sin(h1)])
        return out

    def at(self, s, d=0.0):
        s = np.atleast_1d(np.asarray(s, dtype=float))
        d = np.broadcast_to(np.asarray(d, dtype=float), s.shape)
        h = self.heading(s)
        n = np.stack([-np.sin(h), np.cos(h)], axis=-1)
        return self.point(s) + d[:, None] * n

    def kmax(self, s0, s1):
        m = (self.s >= s0) & (self.s <= s1)
        return float(self.k[m].max()) if m.any() else 0.0

    def sub(self, s0, s1, ds=0.2):
        ss = np.r_[np.arange(s0, s1, ds), s1]
        return Path(self.at(ss))

    def project(self, xy):
        """Station and signed lateral offset (left +) of points, by nearest dense vertex (for checks)."""
        xy = np.atleast_2d(xy)
        d2 = ((xy[:, None, :] - self.p[None, :, :]) ** 2).sum(-1)
        i = d2.argmin(1)
        h = self.h[i]
        v = xy - self.p[i]
        along = v[:, 0] * np.cos(h) + v[:, 1] * np.sin(h)
        lat = -v[:, 0] * np.sin(h) + v[:, 1] * np.cos(h)
        return self.s[i] + along, lat


def segs_path(x0, y0, h0, segs, ds=0.2) -> Path:
    """('S', L) straight; ('A', R, dtheta) arc of radius R turning dtheta (rad, + = left)."""
    pts = [(x0, y0)]
    x, y, h = x0, y0, h0
    for seg in segs:
        if seg[0] == "S":
            L = seg[1]
            n = max(1, int(math.ceil(L / ds)))
            for i in range(1, n + 1):
                t = L * i / n
                pts.append((x + t * math.cos(h), y + t * math.sin(h)))
            x, y = pts[-1]
        else:
            R, dth = seg[1], seg[2]
            L = R * abs(dth)
            n = max(2, int(math.ceil(L / ds)))
            sg = 1.0 if dth > 0 else -1.0
            cx, cy = x - sg * R * math.sin(h), y + sg * R * math.cos(h)
            a0 = h - sg * math.pi / 2
            for i in range(1, n + 1):
                a = a0 + dth * i / n
                pts.append((cx + R * math.cos(a), cy + R * math.sin(a)))
            x, y = pts[-1]
            h = h + dth
    return Path(pts)


def hermite(p0, h0, p1, h1, n=300) -> Path:
    """Cubic Hermite from pose (p0, h0) to (p1, h1), tangents sized to approximate a circular arc."""
    p0 = np.asarray(p0, float)
    p1 = np.asarray(p1, float)
    chord = float(np.hypot(*(p1 - p0)))
    phi = abs((h1 - h0 + math.pi) % (2 * math.pi) - math.pi)
    ratio = 1.0 if phi < 1e-6 else 2 * math.tan(phi / 4) / math.sin(phi / 2)
    m = chord * ratio
    t0 = m * np.array([math.cos(h0), math.sin(h0)])
    t1 = m * np.array([math.cos(h1), math.sin(h1)])
    u = np.linspace(0, 1, n)[:, None]
    h00 = 2 * u**3 - 3 * u**2 + 1
    h10 = u**3 - 2 * u**2 + u
    h01 = -2 * u**3 + 3 * u**2
    h11 = u**3 - u**2
    return Path(h00 * p0 + h10 * t0 + h01 * p1 + h11 * t1)


def corner_turn(p0, h0, p1, h1, ds=0.2) -> Path:
    """Straight-arc-straight from pose 0 to pose 1 when the headings differ by 90 degrees."""
    p0 = np.asarray(p0, float)
    p1 = np.asarray(p1, float)
    u0 = np.array([math.cos(h0), math.sin(h0)])
    u1 = np.array([math.cos(h1), math.sin(h1)])
    # p0 + a u0 = p1 - b u1
    A = np.column_stack([u0, u1])
    a, b = np.linalg.solve(A, p1 - p0)
    dth = (h1 - h0 + math.pi) % (2 * math.pi) - math.pi
    tn = math.tan(abs(dth) / 2)
    R = min(a, b) / tn
    return segs_path(p0[0], p0[1], h0, [("S", a - R * tn), ("A", R, dth), ("S", b - R * tn)], ds)


def concat(*paths) -> Path:
    pts = [paths[0].p]
    for q in paths[1:]:
        pts.append(q.p[1:] if np.hypot(*(q.p[0] - pts[-1][-1])) < 0.05 else q.p)
    return Path(np.vstack(pts))


def circle_arc(c, R, a0, a1, ds=0.2) -> Path:
    n = max(3, int(math.ceil(abs(a1 - a0) * R / ds)))
    a = np.linspace(a0, a1, n + 1)
    return Path(np.column_stack([c[0] + R * np.cos(a), c[1] + R * np.sin(a)]))


# ------------------------------------------------------------------------------------------------ profiles
def speed_s(v0, phases=(), vmax=40.0, t_end=6.4):
    """Station s(t) at the 65 pose times; phases = [(t_start, t_end, accel)], speed clipped to [0, vmax]."""
    dt = 0.001
    tt = np.arange(0, t_end + 1e-9 + dt, dt)
    a = np.zeros_like(tt)
    for t0, t1, acc in phases:
        a[(tt >= t0) & (tt < t1)] += acc
    v = np.empty_like(tt)
    v[0] = v0
    for i in range(1, len(tt)):
        v[i] = min(vmax, max(0.0, v[i - 1] + a[i - 1] * dt))
    s = np.r_[0.0, np.cumsum(0.5 * (v[1:] + v[:-1]) * dt)]
    return np.interp(T, tt, s), np.interp(T, tt, v)


def stop_s(v0, d_stop, t_brake=0.0):
    """Cruise at v0 until t_brake, then brake uniformly to stop after d_stop metres in all."""
    d_cruise = v0 * t_brake
    a = v0 * v0 / (2 * (d_stop - d_cruise))
    assert a < 3.6, f"braking {a:.2f} m/s2 too hard"
    tstop = t_brake + v0 / a
    s = np.where(
        T < t_brake,
        v0 * T,
        np.where(T < tstop, d_cruise + v0 * (T - t_brake) - 0.5 * a * (T - t_brake) ** 2, d_stop),
    )
    return s, a


def smooth(tau):
    tau = np.clip(tau, 0.0, 1.0)
    return 10 * tau**3 - 15 * tau**4 + 6 * tau**5


def lat_change(t0, dur, delta):
    return delta * smooth((T - t0) / dur)


def lat_nudge(t_out, dur_out, amp, t_back=None, dur_back=None):
    d = amp * smooth((T - t_out) / dur_out)
    if t_back is not None:
        d = d - amp * smooth((T - t_back) / dur_back)
    return d


def box(cx, cy, yaw, L, W):
    c, s = math.cos(yaw), math.sin(yaw)
    pts = np.array([[L / 2, W / 2], [-L / 2, W / 2], [-L / 2, -W / 2], [L / 2, -W / 2]])
    return pts @ np.array([[c, s], [-s, c]]) + [cx, cy]


# --------------------------------------------------------------------------------------------------- scene
@dataclass
class _Piece:
    pid: str
    lane: str
    center: np.ndarray
    left: np.ndarray | None
    right: np.ndarray | None
    rs0: float = 0.0  # ref-station range (road lanes), for neighbours
    rs1: float = 0.0
    succ: list = field(default_factory=list)
    pred: list = field(default_factory=list)
    ln: str | None = None
    rn: str | None = None


class Scene:
    """Lanes, lines and actors in the design frame; ``pair`` places them in the rig or world frame."""

    def __init__(self, rng: np.random.Generator, topo="full", edges="all", piece_len=(12.0, 60.0),
                 max_spacing=10.0):
        self.rng = rng
        self.topo = topo          # full | succ | none | long (one polyline per lane, no topology)
        self.edges = edges        # all | some | none
        self.piece_len = piece_len
        self.max_spacing = max_spacing
        self.pieces: dict[str, list[_Piece]] = {}
        self.dense: dict[str, Path] = {}
        self.widths: dict[str, float] = {}
        self.stop_lines: list[np.ndarray] = []
        self.road_edges: list[np.ndarray] = []
        self.other_lines: list[np.ndarray] = []
        self.actors: list[tuple] = []  # (id, cx, cy, yaw, L, W)
        self._ids: set[str] = set()
        self.roads: list[dict] = []

    # ids look like map element ids, not names
    def _new_id(self) -> str:
        while True:
            i = str(int(self.rng.integers(100000, 999999)))
            if i not in self._ids:
                self._ids.add(i)
                return i

    def _edge_flag(self) -> bool:
        if self.edges == "all":
            return True
        if self.edges == "none":
            return False
        return bool(self.rng.random() < 0.5)

    def _stations(self, path: Path, s0, s1):
        out = [s0]
        s = s0
        while True:
            k = path.kmax(s, s + 10.0)
            cap = self.max_spacing if k < 1e-6 else min(self.max_spacing, math.sqrt(8 * 0.05 / k))
            cap = max(cap, 0.8)
            step = float(self.rng.uniform(0.5, cap))
            if s + step >= s1 - 0.3:
                break
            s += step
            out.append(s)
        out.append(s1)
        return np.array(out)

    def add_lane(self, name: str, path: Path, width=3.5, cuts=None, edge=None, ref_range=None):
        """Add a lane from its dense centre path; cuts are lane stations where pieces end."""
        L = path.length
        if cuts is None:
            cuts = []
            s = float(self.rng.uniform(*self.piece_len))
            while s < L - self.piece_len[0] * 0.5:
                cuts.append(s)
                s += float(self.rng.uniform(*self.piece_len))
        bounds = [0.0] + [c for c in sorted(cuts) if 0.5 < c < L - 0.5] + [L]
        if self.topo == "long":
            bounds = [0.0, L]
        e = self._edge_flag() if edge is None else edge
        pieces = []
        for b0, b1 in zip(bounds[:-1], bounds[1:]):
            st = self._stations(path, b0, b1)
            c = path.at(st)
            lft = path.at(st, width / 2) if e else None
            rgt = path.at(st, -width / 2) if e else None
            pc = _Piece(self._new_id(), name, c, lft, rgt)
            if ref_range is not None:
                f = ref_range
                pc.rs0, pc.rs1 = f(b0), f(b1)
            pieces.append(pc)
        for a, b in zip(pieces[:-1], pieces[1:]):
            a.succ.append(b.pid)
            b.pred.append(a.pid)
        self.pieces[name] = pieces
        self.dense[name] = path
        self.widths[name] = width
        return pieces

    def add_road(self, ref: Path, lanes, cut_step=None, road_edges=None):
        """lanes: list of dict(name, d (float or callable of ref station), dir (+1/-1), w, s0, s1).

        Parallel lanes are cut at the same ref stations; neighbours are set between adjacent same-direction
        lanes.  road_edges: list of lateral offsets (float) at which to draw road-edge polylines."""
        rs_all = ref.s
        cut_step = cut_step or self.piece_len
        cuts_ref = []
        s = float(self.rng.uniform(*cut_step))
        while s < ref.length:
            cuts_ref.append(s)
            s += float(self.rng.uniform(*cut_step))
        road = {"ref": ref, "lanes": []}
        for spec in lanes:
            s0 = spec.get("s0", 0.0)
            s1 = spec.get("s1", ref.length)
            m = (rs_all >= s0) & (rs_all <= s1)
            rs = rs_all[m]
            d = spec["d"]
            dd = d(rs) if callable(d) else np.full_like(rs, d)
            pts = ref.at(rs, dd)
            direction = spec.get("dir", 1)
            if direction < 0:
                pts = pts[::-1]
                rs_l = rs[::-1]
            else:
                rs_l = rs
            path = Path(pts)
            # map ref stations of the cuts to lane stations
            lane_s = path.s
            cuts = []
            for c in cuts_ref + list(spec.get("extra_cuts", [])):
                if s0 + 0.5 < c < s1 - 0.5:
                    if direction > 0:
                        cuts.append(float(np.interp(c, rs_l, lane_s)))
                    else:
                        cuts.append(float(np.interp(c, rs_l[::-1], lane_s[::-1])))
            if direction > 0:
                rr = lambda x, rs_l=rs_l, lane_s=lane_s: float(np.interp(x, lane_s, rs_l))
            else:
                rr = lambda x, rs_l=rs_l, lane_s=lane_s: float(np.interp(x, lane_s, rs_l))
            self.add_lane(spec["name"], path, spec.get("w", 3.5), cuts, spec.get("edge"), rr)
            road["lanes"].append(dict(spec, dd_mid=None))
        # neighbours
        for spec in lanes:
            name = spec["name"]
            direction = spec.get("dir", 1)
            for pc in self.pieces[name]:
                mid = 0.5 * (pc.rs0 + pc.rs1)
                dval = lambda sp: (sp["d"](np.array([mid]))[0] if callable(sp["d"]) else sp["d"])
                if not (spec.get("s0", 0) <= mid <= spec.get("s1", ref.length)):
                    continue
                me = dval(spec)
                best_l = best_r = None
                for other in lanes:
                    if other is spec or other.get("dir", 1) != direction or other.get("no_nb") or spec.get("no_nb"):
                        continue
                    if not (other.get("s0", 0) <= mid <= other.get("s1", ref.length)):
                        continue
                    dv = dval(other) - me
                    w = spec.get("w", 3.5)
                    if 0.6 * w < abs(dv) < 1.4 * w:
                        target = None
                        for op in self.pieces[other["name"]]:
                            lo, hi = min(op.rs0, op.rs1), max(op.rs0, op.rs1)
                            if lo <= mid <= hi:
                                target = op.pid
                        left_side = (dv > 0) if direction > 0 else (dv < 0)
                        if left_side:
                            best_l = target
                        else:
                            best_r = target
                pc.ln, pc.rn = best_l, best_r
        if road_edges:
            for off in road_edges:
                if callable(off):
                    pts = ref.at(rs_all, off(rs_all))
                else:
                    pts = ref.at(rs_all, off)
                P = Path(pts)
                st = self._stations(P, 0.0, P.length)
                self.road_edges.append(P.at(st))
        self.roads.append(road)
        return road

    def piece_at(self, name, lane_station):
        """Id of the piece of a lane covering a lane station (the last one at its end)."""
        best = None
        # pieces are ordered; find by cumulative length of their centres along the dense path
        acc = 0.0
        for pc in self.pieces[name]:
            seg = float(np.hypot(*np.diff(pc.center, axis=0).T).sum())
            if acc - 1e-6 <= lane_station <= acc + seg + 1e-6:
                best = pc.pid
                break
            acc += seg
        return best if best is not None else self.pieces[name][-1].pid

    def first(self, name):
        return self.pieces[name][0].pid

    def last(self, name):
        return self.pieces[name][-1].pid

    def link(self, a_pid, b_pid):
        pa = self._find(a_pid)
        pb = self._find(b_pid)
        if b_pid not in pa.succ:
            pa.succ.append(b_pid)
        if a_pid not in pb.pred:
            pb.pred.append(a_pid)

    def link_lanes(self, a_name, b_name):
        self.link(self.last(a_name), self.first(b_name))

    def _find(self, pid):
        for ps in self.pieces.values():
            for pc in ps:
                if pc.pid == pid:
                    return pc
        raise KeyError(pid)

    def add_stop_line(self, p0, p1):
        self.stop_lines.append(np.array([p0, p1], dtype=float))

    def add_actor(self, aid, cx, cy, yaw, L=4.7, W=1.9):
        self.actors.append((aid, float(cx), float(cy), float(yaw), float(L), float(W)))

    def add_road_edge(self, path: Path):
        st = self._stations(path, 0.0, path.length)
        self.road_edges.append(path.at(st))

    # ------------------------------------------------------------------------------------------- output
    def to_map(self, f, frame):
        lanes = []
        for name, ps in self.pieces.items():
            for pc in ps:
                kw = dict(center=f(pc.center))
                if pc.left is not None:
                    kw["left_edge"] = f(pc.left)
                    kw["right_edge"] = f(pc.right)
                if self.topo in ("full", "succ"):
                    kw["id"] = pc.pid
                    kw["successors"] = tuple(pc.succ)
                if self.topo == "full":
                    kw["predecessors"] = tuple(pc.pred)
                    kw["left_neighbor"] = pc.ln
                    kw["right_neighbor"] = pc.rn
                lanes.append(Lane(**kw))
        order = self.rng.permutation(len(lanes))  # maps list elements in no particular order
        lanes = [lanes[i] for i in order]
        return MapData(
            frame=frame,
            lanes=tuple(lanes),
            road_edges=tuple(f(e) for e in self.road_edges),
            stop_lines=tuple(f(s) for s in self.stop_lines),
            other_lines=tuple(f(s) for s in self.other_lines),
        )


@dataclass
class Plan:
    xy: np.ndarray       # (65, 2) design frame
    h0: float            # ego heading at t0 in the design frame


def plan_on(path: Path, s_t, d_t=0.0, s_start=0.0) -> Plan:
    """Ego follows ``path`` from station s_start: stations s_start + s_t, lateral offsets d_t (left +)."""
    s_t = np.asarray(s_t, float)
    d_t = np.broadcast_to(np.asarray(d_t, float), s_t.shape)
    xy = path.at(s_start + s_t, d_t)
    return Plan(xy, float(path.heading(s_start + s_t[0])))


def world_origin(rng):
    return np.array([rng.uniform(425000.0, 436000.0), rng.uniform(5395000.0, 5406000.0)])


def make_pair(pair_id, cot, scene: Scene, plan: Plan, frame="world", yaw0=None, origin=None,
              noise=0.0, ego_actor=True, rng=None) -> Pair:
    rng = rng if rng is not None else scene.rng
    p0 = plan.xy[0].copy()
    R_dr = rot(-plan.h0)

    def to_rig(pts):
        return (np.asarray(pts, float) - p0) @ R_dr.T

    rig = to_rig(plan.xy)
    if noise > 0:
        nz = rng.normal(0.0, noise, rig.shape)
        nz[0] = 0.0
        rig = rig + nz
    rig[0] = 0.0
    if frame == "world":
        yaw0 = float(yaw0)
        O = np.asarray(origin, float)
        R_w = rot(yaw0)

        def f(pts):
            return to_rig(pts) @ R_w.T + O

        world = rig @ R_w.T + O
        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=rig, xy_world_m=world, yaw0_world_rad=yaw0)
        dyaw = -plan.h0 + yaw0
    else:
        f = to_rig
        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=rig)
        dyaw = -plan.h0
    mp = scene.to_map(f, frame)
    actors = []
    if ego_actor:
        c = np.array([1.4, 0.0])
        if frame == "world":
            c = c @ rot(yaw0).T + np.asarray(origin, float)
            yaw_e = yaw0
        else:
            yaw_e = 0.0
        actors.append(Actor(id="EGO", yaw_rad=_wrap(yaw_e), polygon=box(c[0], c[1], yaw_e, 4.9, 1.95)))
    for aid, cx, cy, yaw, L, W in scene.actors:
        poly = f(box(cx, cy, yaw, L, W))
        actors.append(Actor(id=aid, yaw_rad=_wrap(yaw + dyaw), polygon=poly))
    return Pair(pair_id=pair_id, cot=cot, trajectory=traj, map=mp, actors=tuple(actors))


def _wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


# ------------------------------------------------------------------------------------ scene generators
def carriageway(scene: Scene, ref: Path, n, w, opp=0, median=0.6, shoulder=0.5, edges_lines=True,
                prefix="r", extra_same=None):
    """n same-direction lanes right of ``ref`` (lane 0 = leftmost, at d = -w/2) and ``opp`` oncoming lanes
    left of it beyond a median.  Returns lane names (same direction, oncoming) and lane offsets."""
    specs = []
    names = []
    offs = []
    for i in range(n):
        nm = f"{prefix}{i}"
        d = -w / 2 - i * w
        specs.append(dict(name=nm, d=d, dir=1, w=w))
        names.append(nm)
        offs.append(d)
    onames = []
    for j in range(opp):
        nm = f"{prefix}o{j}"
        d = median + w / 2 + j * w
        specs.append(dict(name=nm, d=d, dir=-1, w=w))
        onames.append(nm)
    if extra_same:
        specs.extend(extra_same)
    re = None
    if edges_lines:
        re = [-n * w - shoulder]
        re.append(median + opp * w + shoulder if opp else shoulder)
    scene.add_road(ref, specs, road_edges=re)
    return names, onames, offs


def piece_by_ref(scene: Scene, name, ref_s, end=True):
    """Piece of a road lane that ends (end=True) or starts at a ref station."""
    best, bd = None, 1e9
    for pc in scene.pieces[name]:
        v = pc.rs1 if end else pc.rs0
        if abs(v - ref_s) < bd:
            best, bd = pc.pid, abs(v - ref_s)
    return best


def actor_on(scene: Scene, path: Path, s, d, aid, L=4.7, W=1.9, reverse=False):
    p = path.at(s, d)[0]
    h = float(path.heading(s)) + (math.pi if reverse else 0.0)
    scene.add_actor(aid, p[0], p[1], h, L, W)


# ------------------------------------------------------------------------------------------------ junction
ARMS = {"W": math.pi, "E": 0.0, "N": math.pi / 2, "S": -math.pi / 2}


def junction(rng, B=15.0, w=3.5, n=2, median=0.0, L_w=160.0, L_o=90.0, topo="full", edges="all",
             uturn=False, stop_lines=True, skew=0.0):
    """Four-arm junction centred at the design origin; the ego arm is W (inbound heading +x).

    Inbound lanes of arm A are A_in{i} (i=0 next to the median), outbound A_out{j}; connectors
    A_{straight{i}|left|right|uturn}.  ``skew`` rotates the N/S arms (radians) for a skewed crossing."""
    sc = Scene(rng, topo, edges)
    arms = dict(ARMS)
    arms["N"] += skew
    arms["S"] += skew
    for a, phi in arms.items():
        L = L_w if a == "W" else L_o
        far = (B + L) * np.array([math.cos(phi), math.sin(phi)])
        ref = segs_path(far[0], far[1], phi + math.pi, [("S", L)])
        specs = []
        for i in range(n):
            specs.append(dict(name=f"{a}_in{i}", d=-(median / 2 + w / 2 + i * w), dir=1, w=w))
        for j in range(n):
            specs.append(dict(name=f"{a}_out{j}", d=median / 2 + w / 2 + j * w, dir=-1, w=w))
        sc.add_road(ref, specs, road_edges=[-(median / 2 + n * w + 0.4), median / 2 + n * w + 0.4])
        if stop_lines:
            sc.add_stop_line(ref.at(L - 1.0, -median / 2)[0], ref.at(L - 1.0, -(median / 2 + n * w))[0])
    for a, phi in arms.items():
        H = phi + math.pi  # inbound travel heading

        def arm_towards(direction):
            best, bd = None, 9
            for b, pb in arms.items():
                dd = abs((pb - direction + math.pi) % (2 * math.pi) - math.pi)
                if dd < bd:
                    best, bd = b, dd
            return best

        opp = arm_towards(H)
        left = arm_towards(H + math.pi / 2)
        right = arm_towards(H - math.pi / 2)
        for i in range(n):
            pin = sc.dense[f"{a}_in{i}"]
            pout = sc.dense[f"{opp}_out{i}"]
            c = Path(np.array([pin.p[-1], pout.p[0]]))
            c = c.sub(0, c.length)
            sc.add_lane(f"{a}_straight{i}", c, w)
            sc.link_lanes(f"{a}_in{i}", f"{a}_straight{i}")
            sc.link_lanes(f"{a}_straight{i}", f"{opp}_out{i}")
        pin = sc.dense[f"{a}_in0"]
        pout = sc.dense[f"{left}_out0"]
        c = corner_turn(pin.p[-1], pin.h[-1], pout.p[0], pout.h[0])
        sc.add_lane(f"{a}_left", c, w)
        sc.link_lanes(f"{a}_in0", f"{a}_left")
        sc.link_lanes(f"{a}_left", f"{left}_out0")
        pin = sc.dense[f"{a}_in{n - 1}"]
        pout = sc.dense[f"{right}_out{n - 1}"]
        c = corner_turn(pin.p[-1], pin.h[-1], pout.p[0], pout.h[0])
        sc.add_lane(f"{a}_right", c, w)
        sc.link_lanes(f"{a}_in{n - 1}", f"{a}_right")
        sc.link_lanes(f"{a}_right", f"{right}_out{n - 1}")
        if uturn:
            pin = sc.dense[f"{a}_in0"]
            pout = sc.dense[f"{a}_out{n - 1}"]
            R = float(np.hypot(*(pout.p[0] - pin.p[-1]))) / 2
            c = segs_path(pin.p[-1][0], pin.p[-1][1], pin.h[-1], [("A", R, math.pi)])
            sc.add_lane(f"{a}_uturn", c, w)
            sc.link_lanes(f"{a}_in0", f"{a}_uturn")
            sc.link_lanes(f"{a}_uturn", f"{a}_out{n - 1}")
    return sc


def route(sc: Scene, names, start_back=None) -> Path:
    """Dense path through lanes; the ego starts ``start_back`` metres before the end of the first lane."""
    first = sc.dense[names[0]]
    s0 = 0.0 if start_back is None else first.length - start_back
    parts = [first.sub(s0, first.length)] + [sc.dense[n] for n in names[1:]]
    return concat(*parts)


# ---------------------------------------------------------------------------------------------- roundabout
RB_ARMS = {"W": math.pi, "S": -math.pi / 2, "E": 0.0, "N": math.pi / 2}


def roundabout(rng, Rc=20.0, r_e=15.0, wr=5.0, w=3.6, L=120.0, topo="full", edges="all", yield_lines=True):
    """Single-lane roundabout (counter-clockwise) centred at the design origin, four arms.

    Entry and exit connectors are arcs of radius r_e tangent to the approach lane and to the ring, so the
    arm length Dc from the ring and the entry/exit angles (phi +- delta) follow from the geometry.
    Lanes: A_in, A_out (arm roads), A_entry, A_exit (connectors) and ring pieces."""
    sc = Scene(rng, topo, edges)
    xc = math.sqrt((Rc + r_e) ** 2 - (w / 2 + r_e) ** 2)
    delta = math.atan2(w / 2 + r_e, xc)
    Dc = xc - Rc
    for a, phi in RB_ARMS.items():
        u = np.array([math.cos(phi), math.sin(phi)])
        far = (Rc + Dc + L) * u
        ref = segs_path(far[0], far[1], phi + math.pi, [("S", L)])
        sc.add_road(ref, [dict(name=f"{a}_in", d=-w / 2, dir=1, w=w), dict(name=f"{a}_out", d=w / 2, dir=-1, w=w)],
                    road_edges=[-w - 0.4, w + 0.4])
        if yield_lines:
            sc.add_stop_line(ref.at(L - 0.5, -0.1)[0], ref.at(L - 0.5, -w)[0])
    angs = []
    for a, phi in RB_ARMS.items():
        angs.append((phi + delta) % (2 * math.pi))
        angs.append((phi - delta) % (2 * math.pi))
    angs = sorted(angs)
    ring_names = []
    for k in range(len(angs)):
        a0 = angs[k]
        a1 = angs[(k + 1) % len(angs)]
        if a1 <= a0:
            a1 += 2 * math.pi
        nm = f"ring{k}"
        sc.add_lane(nm, circle_arc((0.0, 0.0), Rc, a0, a1), wr, cuts=[])
        ring_names.append((nm, a0))
    for k in range(len(ring_names)):
        sc.link_lanes(ring_names[k][0], ring_names[(k + 1) % len(ring_names)][0])

    def ring_starting_at(angle):
        for nm, a0 in ring_names:
            if abs((a0 - angle + math.pi) % (2 * math.pi) - math.pi) < 1e-6:
                return nm
        raise KeyError(angle)

    def ring_ending_at(angle):
        for nm, _ in ring_names:
            end = sc.dense[nm].p[-1]
            if np.hypot(*(end - Rc * np.array([math.cos(angle), math.sin(angle)]))) < 0.05:
                return nm
        raise KeyError(angle)

    for a, phi in RB_ARMS.items():
        pin = sc.dense[f"{a}_in"]
        c = segs_path(pin.p[-1][0], pin.p[-1][1], pin.h[-1], [("A", r_e, -(math.pi / 2 - delta))])
        th = phi + delta
        assert np.hypot(*(c.p[-1] - Rc * np.array([math.cos(th), math.sin(th)]))) < 0.05
        sc.add_lane(f"{a}_entry", c, w, cuts=[])
        sc.link_lanes(f"{a}_in", f"{a}_entry")
        sc.link(sc.last(f"{a}_entry"), sc.first(ring_starting_at(th)))
        th = phi - delta
        px = Rc * np.array([math.cos(th), math.sin(th)])
        c = segs_path(px[0], px[1], th + math.pi / 2, [("A", r_e, -(math.pi / 2 - delta))])
        pout = sc.dense[f"{a}_out"]
        assert np.hypot(*(c.p[-1] - pout.p[0])) < 0.05, (c.p[-1], pout.p[0])
        sc.add_lane(f"{a}_exit", c, w, cuts=[])
        sc.link(sc.last(ring_ending_at(th)), sc.first(f"{a}_exit"))
        sc.link_lanes(f"{a}_exit", f"{a}_out")
    sc.add_road_edge(circle_arc((0, 0), Rc - wr / 2 - 0.3, 0, 2 * math.pi))
    sc.Rc = Rc
    sc.delta = delta
    return sc


def ring_path(sc: Scene, th0, th1) -> Path:
    return circle_arc((0.0, 0.0), sc.Rc, th0, th1)


# --------------------------------------------------------------------------------------------- roads
def road_scene(rng, segs, n=3, w=3.6, opp=0, topo="full", edges="all", median=0.6, extra=None,
               piece_len=(12.0, 60.0)):
    """A carriageway of n lanes along a road drawn from ``segs`` (starting at the design origin)."""
    ref = segs_path(0.0, 0.0, 0.0, segs)
    sc = Scene(rng, topo, edges, piece_len=piece_len)
    names, onames, offs = carriageway(sc, ref, n, w, opp, median, extra_same=extra)
    return sc, ref, names, onames, offs


def straight_plan(p0, h0, s_t) -> Plan:
    u = np.array([math.cos(h0), math.sin(h0)])
    return Plan(np.asarray(p0, float) + np.outer(s_t, u), float(h0))


def lane_offset_series(path: Path, xy):
    """Signed lateral offset of plan points from a lane path (for sanity checks only)."""
    return path.project(xy)[1]
