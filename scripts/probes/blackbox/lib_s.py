"""Geometry helpers for black-box review S (CoT register of the real benchmark).

Builds 65-pose 10 Hz plans (0 .. 6.4 s) in the rig frame at t0 (+x forward, +y left) from a reference
path, a longitudinal speed profile and a lateral offset profile, plus simple lane maps (straight / curved
multi-lane roads, four-way intersections with stop lines, ending lanes) in the rig frame or turned into a
world frame.  Uses only the public wire types of ``cotmon.schema``.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from cotmon.schema import Actor, Lane, MapData, Pair, Trajectory

N_POSES = 65
DT = 0.1
T = np.arange(N_POSES) * DT
TS_US = np.arange(N_POSES, dtype=np.int64) * 100_000
_FINE = 0.001
_TF = np.arange(6401) * _FINE  # 0 .. 6.4 s on a 1 ms grid
EGO_FRONT_M = 3.9  # rig origin (rear axle) to front bumper
ORIGINS = [(431207.5, 5401133.2), (-2211.4, 7420.9), (589310.25, 4137702.8), (12.0, -48.5)]


# ----------------------------------------------------------------------------------------------- speed
def vchange(ts: float, dur: float, dv: float, ramp: float | None = None) -> np.ndarray:
    """Velocity increment on the fine grid: a change of ``dv`` between ts and ts+dur whose acceleration is
    a trapezoid with cosine ramps (jerk-limited).  Peak |a| = |dv| / (dur - ramp)."""
    if ramp is None:
        ramp = min(1.0, dur / 3.0)
    u = _TF - ts
    a = np.zeros_like(u)
    inside = (u >= 0) & (u <= dur)
    a[inside] = 1.0
    up = inside & (u < ramp)
    a[up] = 0.5 * (1 - np.cos(math.pi * u[up] / ramp))
    dn = inside & (u > dur - ramp)
    a[dn] = 0.5 * (1 - np.cos(math.pi * (dur - u[dn]) / ramp))
    inc = np.cumsum(a) * _FINE
    return dv * inc / (dur - ramp)


@dataclass
class Speed:
    s: np.ndarray  # (65,) arc length travelled
    v: np.ndarray  # (65,) speed
    v_fine: np.ndarray
    s_fine: np.ndarray

    @property
    def a_peak(self) -> float:
        return float(np.max(np.abs(np.diff(self.v_fine))) / _FINE)

    def time_at(self, s_target: float) -> float:
        """First time the plan reaches arc length s_target (inf if never)."""
        idx = np.nonzero(self.s_fine >= s_target)[0]
        return float(_TF[idx[0]]) if len(idx) else math.inf


def profile(v0: float, *changes: tuple) -> Speed:
    v = np.full_like(_TF, float(v0))
    for ch in changes:
        v = v + vchange(*ch)
    v = np.maximum(v, 0.0)
    s = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * _FINE)])
    return Speed(s=s[::100].copy(), v=v[::100].copy(), v_fine=v, s_fine=s)


def stop_profile(v0: float, ts: float, dur: float) -> Speed:
    """Cruise at v0 until ts, then brake smoothly to a standstill over dur."""
    return profile(v0, (ts, dur, -v0))


# ----------------------------------------------------------------------------------------------- lateral
def smoothstep(u):
    u = np.clip(u, 0.0, 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u * u)


def lat_zero() -> np.ndarray:
    return np.zeros(N_POSES)


def lat_lc(width: float, t0: float, dur: float) -> np.ndarray:
    """Lateral offset of a lane change of ``width`` (+ left) starting at t0 lasting dur."""
    return width * smoothstep((T - t0) / dur)


def lat_nudge(amp: float, t0: float, up: float, hold: float | None, down: float = 1.8) -> np.ndarray:
    """Offset out by amp (+ left) over ``up`` s, hold, then back over ``down`` s (hold None: stay out)."""
    out = amp * smoothstep((T - t0) / up)
    if hold is not None:
        out = out - amp * smoothstep((T - t0 - up - hold) / down)
    return out


# ----------------------------------------------------------------------------------------------- path
class Ref:
    """Reference path from the rig origin, heading +x at s=0; curvature piecewise linear in s.

    ``segs`` is a list of (length, k_start, k_end); after the last segment the last curvature holds up to
    ``length``.  For s < 0 the path is the straight line y = 0 behind the rig.
    """

    def __init__(self, segs=(), length: float = 420.0, ds: float = 0.05):
        s = np.arange(0.0, length + ds, ds)
        k = np.zeros_like(s)
        pos = 0.0
        last = 0.0
        for seg_len, k0, k1 in segs:
            m = (s >= pos) & (s <= pos + seg_len)
            k[m] = k0 + (k1 - k0) * (s[m] - pos) / seg_len
            pos += seg_len
            last = k1
        k[s > pos] = last
        h = np.concatenate([[0.0], np.cumsum((k[1:] + k[:-1]) / 2 * ds)])
        x = np.concatenate([[0.0], np.cumsum((np.cos(h[1:]) + np.cos(h[:-1])) / 2 * ds)])
        y = np.concatenate([[0.0], np.cumsum((np.sin(h[1:]) + np.sin(h[:-1])) / 2 * ds)])
        back = np.arange(-80.0, 0.0, 1.0)
        self.s = np.concatenate([back, s])
        self.x = np.concatenate([back, x])
        self.y = np.concatenate([np.zeros_like(back), y])
        self.h = np.concatenate([np.zeros_like(back), h])

    def pose(self, s):
        s = np.asarray(s, dtype=float)
        return np.interp(s, self.s, self.x), np.interp(s, self.s, self.y), np.interp(s, self.s, self.h)

    def offset(self, s, lat) -> np.ndarray:
        x, y, h = self.pose(s)
        lat = np.broadcast_to(np.asarray(lat, dtype=float), np.shape(x))
        return np.column_stack([x - lat * np.sin(h), y + lat * np.cos(h)])

    def polyline(self, s0: float, s1: float, lat: float, step: float = 2.0) -> np.ndarray:
        n = max(2, int(round((s1 - s0) / step)) + 1)
        return self.offset(np.linspace(s0, s1, n), lat)


def plan_xy(ref: Ref, sp: Speed, lat: np.ndarray) -> np.ndarray:
    xy = ref.offset(sp.s, lat)
    return xy - xy[0]


def turn_ref(xs: float, radius: float, side: str, after: float = 300.0) -> Ref:
    k = (1.0 if side == "L" else -1.0) / radius
    return Ref([(xs, 0.0, 0.0), (radius * math.pi / 2, k, k), (after, 0.0, 0.0)], length=xs + radius * 2 + after)


def noise(rng: np.random.Generator, amp: float = 0.03, white: float = 0.008) -> np.ndarray:
    """Smooth low-frequency wobble of about ``amp`` metres plus a little white noise; zero at t0."""
    out = np.zeros((N_POSES, 2))
    for ax in range(2):
        for _ in range(3):
            f = rng.uniform(0.05, 0.35)
            ph = rng.uniform(0, 2 * math.pi)
            out[:, ax] += amp * rng.uniform(0.3, 1.0) / 2 * np.sin(2 * math.pi * f * T + ph)
    out += rng.normal(0.0, white, (N_POSES, 2))
    return out - out[0]


# ----------------------------------------------------------------------------------------------- maps
def box(cx: float, cy: float, yaw: float, length: float = 4.6, width: float = 1.9) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    pts = np.array([[length / 2, width / 2], [-length / 2, width / 2], [-length / 2, -width / 2], [length / 2, -width / 2]])
    return np.column_stack([cx + c * pts[:, 0] - s * pts[:, 1], cy + s * pts[:, 0] + c * pts[:, 1]])


@dataclass
class Scene:
    lanes: list = field(default_factory=list)  # list of dicts of Lane kwargs (rig frame)
    stop_lines: list = field(default_factory=list)
    road_edges: list = field(default_factory=list)
    other_lines: list = field(default_factory=list)
    actors: list = field(default_factory=list)  # (id, yaw, polygon)

    def add_actor(self, aid: str, ref: Ref | None, s: float, lat: float, length: float = 4.6, width: float = 1.9):
        if ref is None:
            x, y, h = s, lat, 0.0
        else:
            (x, y), h = ref.offset(np.array([s]), np.array([lat]))[0], float(ref.pose(s)[2])
        self.actors.append((aid, h, box(x, y, h, length, width)))


def ego_actor(scene: Scene) -> None:
    scene.actors.append(("EGO", 0.0, box(1.45, 0.0, 0.0, 4.9, 1.95)))


def _lane(ref: Ref, s0: float, s1: float, lat: float, width: float, lid: str, reverse: bool = False, **topo) -> dict:
    c = ref.polyline(s0, s1, lat)
    le = ref.polyline(s0, s1, lat + width / 2)
    re_ = ref.polyline(s0, s1, lat - width / 2)
    if reverse:
        c, le, re_ = c[::-1], re_[::-1], le[::-1]
    return dict(id=lid, center=c, left_edge=le, right_edge=re_, **topo)


def road(ref: Ref, width: float, n_left: int = 0, n_right: int = 0, oncoming: int = 0, s0: float = -40.0,
         s1: float = 260.0, split: float = 90.0, ends: dict | None = None, shoulder: float = 0.4,
         left_shoulder: float = 0.3, scene: Scene | None = None) -> Scene:
    """Same-direction lanes j = -n_right .. n_left (ego lane j = 0, offset j*width) in two segments each,
    plus ``oncoming`` opposite-direction lanes to the left.  ``ends`` maps j -> arc length where lane j ends."""
    sc = scene or Scene()
    ends = ends or {}
    js = list(range(-n_right, n_left + 1))

    def lid(j, seg):
        return f"lane{j:+d}{seg}"

    for j in js:
        end = ends.get(j, s1)
        if end <= split:
            segs = [("a", s0, end, ())]
        else:
            segs = [("a", s0, split, (lid(j, "b"),)), ("b", split, end, ())]
        for name, a, b, succ in segs:
            def nb(jj, name=name, a=a):
                if jj not in js:
                    return None
                e = ends.get(jj, s1)
                if name == "b" and e <= split:
                    return None
                return lid(jj, name)

            sc.lanes.append(_lane(ref, a, b, j * width, width, lid(j, name), successors=succ,
                                  predecessors=((lid(j, "a"),) if name == "b" else ()),
                                  left_neighbor=nb(j + 1), right_neighbor=nb(j - 1)))
    for i in range(oncoming):
        lat = (n_left + 1 + i) * width
        sc.lanes.append(_lane(ref, s0, s1, lat, width, f"onc{i}", reverse=True, successors=(), predecessors=()))
    right = -(n_right + 0.5) * width - shoulder
    left = (n_left + oncoming + 0.5) * width + left_shoulder
    ss = np.linspace(s0, s1, int((s1 - s0) / 2) + 1)
    lat_r = np.full_like(ss, right)
    lat_l = np.full_like(ss, left)
    if -n_right in ends and n_right > 0:  # rightmost lane ends: the edge tapers in over 20 m
        e = ends[-n_right]
        lat_r = right + width * np.clip((ss - (e - 20.0)) / 20.0, 0, 1)
    if n_left in ends and n_left > 0 and oncoming == 0:
        e = ends[n_left]
        lat_l = left - width * np.clip((ss - (e - 20.0)) / 20.0, 0, 1)
    sc.road_edges.append(ref.offset(ss, lat_r))
    sc.road_edges.append(ref.offset(ss, lat_l))
    return sc


def intersection(xs: float, width: float, r_right: float, oncoming: bool = True, crosswalk: bool = False,
                 straight: bool = True, scene: Scene | None = None) -> tuple[Scene, float]:
    """Four-way (or T, straight=False) junction: ego approach lane along +x (y = 0) ending at the stop line
    x = xs; connectors straight / left (radius r_right + 2 W into the inner northbound lane) / right
    (radius r_right into the outer southbound lane).  Returns (scene, left-turn radius)."""
    sc = scene or Scene()
    w = width
    r_left = r_right + 2 * w
    xc = xs + r_right + 1.5 * w  # cross-street centre line
    x_far = xc + 2 * w + 1.0
    st = Ref(length=600)
    succ = tuple(x for x in (("J_L", "J_S", "J_R") if straight else ("J_L", "J_R")))
    sc.lanes.append(_lane(st, -40.0, xs, 0.0, w, "A0", successors=succ, predecessors=()))
    if straight:
        sc.lanes.append(_lane(st, xs, x_far, 0.0, w, "J_S", successors=("E_S",), predecessors=("A0",)))
        sc.lanes.append(_lane(st, x_far, x_far + 150, 0.0, w, "E_S", successors=(), predecessors=("J_S",)))
    for side, r in (("L", r_left), ("R", r_right)):
        tr = turn_ref(xs, r, side, after=160.0)
        arc_end = xs + r * math.pi / 2
        sc.lanes.append(_lane(tr, xs, arc_end, 0.0, w, f"J_{side}", successors=(f"E_{side}",), predecessors=("A0",)))
        sc.lanes.append(_lane(tr, arc_end, arc_end + 150, 0.0, w, f"E_{side}", successors=(), predecessors=(f"J_{side}",)))
    if oncoming:
        sc.lanes.append(_lane(st, -40.0, xs, w, w, "O_in", reverse=True, successors=(), predecessors=()))
        if straight:
            sc.lanes.append(_lane(st, x_far, x_far + 150, w, w, "O_far", reverse=True, successors=(), predecessors=()))
    # cross-street approach lanes (stop short of the box)
    north = Ref(length=400)  # used via explicit polylines below
    del north
    ys = np.linspace(-150, -(2 * w + 1.0), 60)
    for lid_, x in (("CN0", xs + r_left), ("CN1", xc + 1.5 * w)):
        c = np.column_stack([np.full_like(ys, x), ys])
        sc.lanes.append(dict(id=lid_, center=c, left_edge=c - [w / 2, 0], right_edge=c + [w / 2, 0], successors=(), predecessors=()))
    ys2 = np.linspace(150, 2 * w + 1.0, 60)
    for lid_, x in (("CS0", xc - 0.5 * w), ("CS1", xc - 1.5 * w)):
        c = np.column_stack([np.full_like(ys2, x), ys2])
        sc.lanes.append(dict(id=lid_, center=c, left_edge=c + [w / 2, 0], right_edge=c - [w / 2, 0], successors=(), predecessors=()))
    sc.stop_lines.append(np.array([[xs, -w / 2], [xs, w / 2]]))
    if crosswalk:
        for dx in (1.0, 4.0):
            sc.other_lines.append(np.array([[xs + dx, -w / 2 - 2.0], [xs + dx, (1.5 if oncoming else 0.5) * w + 2.0]]))
    sc.road_edges.append(np.array([[-40.0, -w / 2 - 0.4], [xs - 2.0, -w / 2 - 0.4]]))
    return sc, r_left


def stop_line_on(sc: Scene, ref: Ref, s: float, half: float, crosswalk: bool = False) -> None:
    sc.stop_lines.append(ref.offset(np.array([s, s]), np.array([-half, half])))
    if crosswalk:
        for ds in (1.5, 5.0):
            sc.other_lines.append(ref.offset(np.array([s + ds, s + ds]), np.array([-half - 2.0, half + 2.0])))


# ----------------------------------------------------------------------------------------------- pairs
def _rot(xy: np.ndarray, yaw: float, origin) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    xy = np.asarray(xy, dtype=float)
    return np.column_stack([origin[0] + c * xy[:, 0] - s * xy[:, 1], origin[1] + s * xy[:, 0] + c * xy[:, 1]])


def make_pair(pid: str, cot: str, xy: np.ndarray, scene: Scene | None = None, frame: str = "rig",
              yaw0: float = 0.0, origin=(431207.5, 5401133.2), with_actors: bool = True) -> Pair:
    xy = np.asarray(xy, dtype=float)
    if scene is None:
        return Pair(pair_id=pid, cot=cot, trajectory=Trajectory(timestamps_us=TS_US, xy_rig_m=xy))
    if frame == "world":
        tf = lambda a: _rot(a, yaw0, origin)  # noqa: E731
        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=xy, xy_world_m=tf(xy), yaw0_world_rad=yaw0)
        dyaw = yaw0
    else:
        tf = lambda a: np.asarray(a, dtype=float)  # noqa: E731
        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=xy)
        dyaw = 0.0
    lanes = []
    for d in scene.lanes:
        d = dict(d)
        for key in ("center", "left_edge", "right_edge"):
            d[key] = tf(d[key])
        lanes.append(Lane(**d))
    mp = MapData(frame=frame, lanes=tuple(lanes), road_edges=tuple(tf(a) for a in scene.road_edges),
                 stop_lines=tuple(tf(a) for a in scene.stop_lines), other_lines=tuple(tf(a) for a in scene.other_lines))
    actors = None
    if with_actors and scene.actors:
        actors = tuple(Actor(id=a, yaw_rad=float(math.remainder(y + dyaw, 2 * math.pi)), polygon=tf(p))
                       for a, y, p in scene.actors)
    return Pair(pair_id=pid, cot=cot, trajectory=traj, map=mp, actors=actors)


_SWAP = {"left": "right", "right": "left", "Left": "Right", "Right": "Left", "leftward": "rightward",
         "rightward": "leftward", "LEFT": "RIGHT", "RIGHT": "LEFT"}


def mirror(cot: str) -> str:
    """Swap left and right in a CoT."""
    return re.sub(r"\b(leftward|rightward|left|right|Left|Right|LEFT|RIGHT)\b", lambda m: _SWAP[m.group(1)], cot)


# ----------------------------------------------------------------------------------------------- sanity
def plan_stats(xy: np.ndarray) -> dict:
    """Own kinematic check of a plan (no monitor involved)."""
    v = np.diff(xy, axis=0) / DT
    sp = np.hypot(v[:, 0], v[:, 1])
    acc = np.diff(sp) / DT
    return dict(v0=float(sp[0]), v_end=float(sp[-1]), v_max=float(sp.max()), a_max=float(acc.max(initial=0)),
                a_min=float(acc.min(initial=0)), y_end=float(xy[-1, 1]), x_end=float(xy[-1, 0]),
                dist=float(np.sum(sp) * DT))
