"""Helpers for black-box review V (long CoTs): plan geometry, rig/world maps, mirroring, pair building.

Written without reading the library beyond ``cotmon.schema``; see cases_v.py for the reading rules.
All geometry is in the ego rig frame at t0 (+x forward, +y left), metres, 65 poses at 10 Hz.
"""

from __future__ import annotations

import math

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

N = 65
DT = 0.1
T = np.arange(N) * DT
TS_US = (np.arange(N) * 100_000).astype(np.int64)


def smooth(u):
    """Quintic smoothstep 0→1 (zero velocity and acceleration at both ends)."""
    u = np.clip(u, 0.0, 1.0)
    return u * u * u * (10 - 15 * u + 6 * u * u)


# ----------------------------------------------------------------------------------------- speed profiles
def speed(v0: float, segs=()):
    """v(t) = v0 + Σ dv·smooth((t-t0)/(t1-t0)); returns (v, s) sampled on T (s by trapezoid)."""
    v = np.full(N, float(v0))
    for t0, t1, dv in segs:
        v = v + dv * smooth((T - t0) / (t1 - t0))
    v = np.maximum(v, 0.0)
    s = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) * 0.5 * DT)])
    return v, s


# ----------------------------------------------------------------------------------------- reference paths
class Path:
    """A planar curve built from pieces (length, kappa_start, kappa_end) with linear curvature in each.

    Starts at ``start`` with heading ``h0``; beyond its end it continues straight. ``at(s)`` gives x, y, heading.
    """

    def __init__(self, pieces, start=(0.0, 0.0), h0=0.0, ds=0.05, tail=200.0):
        ks = []
        for length, k0, k1 in pieces:
            n = max(int(round(length / ds)), 1)
            ks.append(np.linspace(k0, k1, n, endpoint=False))
        ks.append(np.zeros(int(tail / ds)))
        k = np.concatenate(ks)
        h = h0 + np.concatenate([[0.0], np.cumsum(k[:-1] * ds)])
        x = start[0] + np.concatenate([[0.0], np.cumsum(np.cos(h[:-1]) * ds)])
        y = start[1] + np.concatenate([[0.0], np.cumsum(np.sin(h[:-1]) * ds)])
        self.s = np.arange(len(k)) * ds
        self.x, self.y, self.h = x, y, h
        self.length_pieces = sum(p[0] for p in pieces)

    def at(self, s):
        s = np.asarray(s, dtype=float)
        x = np.interp(s, self.s, self.x)
        y = np.interp(s, self.s, self.y)
        h = np.interp(s, self.s, self.h)
        return x, y, h

    def poly(self, s0, s1, step=1.0, offset=0.0):
        ss = np.arange(s0, s1 + 1e-9, step)
        x, y, h = self.at(ss)
        return np.column_stack([x - offset * np.sin(h), y + offset * np.cos(h)])


def turn_pieces(radius: float, sign: int, ramp: float = 3.0, angle: float = math.pi / 2):
    """Pieces of a turn of ``angle`` (sign +1 left, -1 right) with curvature ramps of ``ramp`` m."""
    k = sign / radius
    const = angle * radius - ramp  # two half-ramps together turn as much as one full-curvature ramp length
    return [(ramp, 0.0, k), (max(const, 0.5), k, k), (ramp, k, 0.0)]


def bend_pieces(radius: float, sign: int, start: float = 10.0, ramp: float = 25.0, length: float = 300.0):
    k = sign / radius
    return [(start, 0.0, 0.0), (ramp, 0.0, k), (length, k, k)]


def plan_on(path: Path, s, d=None):
    """Plan poses at arc length s(t) along ``path`` with lateral offset d(t) (left positive)."""
    x, y, h = path.at(s)
    if d is None:
        d = np.zeros_like(x)
    return np.column_stack([x - d * np.sin(h), y + d * np.cos(h)])


def lateral(segs=()):
    """d(t) = Σ amp·smooth((t-t0)/(t1-t0))."""
    d = np.zeros(N)
    for t0, t1, amp in segs:
        d = d + amp * smooth((T - t0) / (t1 - t0))
    return d


def check_realism(xy: np.ndarray, tag: str = "", a_max: float = 3.5, lat_max: float = 4.2):
    """Raise if the plan accelerates harder than |a_long| ≤ a_max or |a_lat| ≤ lat_max."""
    vel = np.gradient(xy, DT, axis=0)
    acc = np.gradient(vel, DT, axis=0)
    sp = np.hypot(*vel.T)
    moving = sp > 0.5
    tang = np.zeros(N)
    lat = np.zeros(N)
    tang[moving] = (vel[moving] * acc[moving]).sum(1) / sp[moving]
    lat[moving] = (vel[moving, 0] * acc[moving, 1] - vel[moving, 1] * acc[moving, 0]) / sp[moving]
    # ignore the first/last sample (one-sided differences)
    tl, ll = np.abs(tang[1:-1]).max(), np.abs(lat[1:-1]).max()
    if tl > a_max + 0.05 or ll > lat_max:
        raise ValueError(f"{tag}: unrealistic plan |a_long| {tl:.2f} |a_lat| {ll:.2f}")
    return tl, ll


# ----------------------------------------------------------------------------------------- maps (plain dicts)
def lane_dict(lid, center, width, succ=None, pred=None, left=None, right=None):
    c = np.asarray(center, float)
    d = np.gradient(c, axis=0)
    n = np.column_stack([-d[:, 1], d[:, 0]]) / np.hypot(d[:, 0], d[:, 1])[:, None]
    return {
        "id": lid, "center": c, "left_edge": c + n * width / 2, "right_edge": c - n * width / 2,
        "successors": succ, "predecessors": pred, "left_neighbor": left, "right_neighbor": right,
    }


def road_map(width: float, n_same: int, ego_idx: int, bend=None, oncoming: bool = False, stop_x=None,
             back: float = 30.0, ahead: float = 160.0, split: float = 60.0):
    """Straight (or bending) road; same-direction lanes indexed 0 = rightmost; ego lane centre through (0,0).

    ``bend`` = (radius, sign) curves the road; ``oncoming`` adds one opposite-direction lane left of lane n-1.
    Lanes come in two segments (split at arc length ``split``) linked by successors/predecessors.
    Returns (map dict, ego reference Path).
    """
    pieces = bend_pieces(bend[0], bend[1]) if bend else []
    ref = Path([(back, 0.0, 0.0)] + pieces, start=(-back, 0.0))
    lanes = []
    for i in range(n_same):
        off = (i - ego_idx) * width
        for seg, (a, b) in enumerate(((0.0, back + split), (back + split, back + ahead))):
            lid = f"L{i}{'ab'[seg]}"
            lanes.append(lane_dict(
                lid, ref.poly(a, b, 1.0, off), width,
                succ=(f"L{i}b",) if seg == 0 else (), pred=(f"L{i}a",) if seg == 1 else (),
                left=f"L{i + 1}{'ab'[seg]}" if i + 1 < n_same else None,
                right=f"L{i - 1}{'ab'[seg]}" if i > 0 else None,
            ))
    edges_off = [(-ego_idx - 0.5) * width, (n_same - ego_idx - 0.5) * width]
    if oncoming:
        off = (n_same - ego_idx) * width
        for seg, (a, b) in enumerate(((back + split, back + ahead), (0.0, back + split))):
            pl = ref.poly(a, b, 1.0, off)[::-1]
            lid = f"O{'ab'[seg]}"
            lanes.append(lane_dict(lid, pl, width, succ=("Ob",) if seg == 0 else (),
                                   pred=("Oa",) if seg == 1 else ()))
        edges_off[1] += width
    m = {"lanes": lanes, "road_edges": [ref.poly(0, back + ahead, 1.0, o) for o in edges_off],
         "stop_lines": [], "other_lines": []}
    if stop_x is not None:
        x, y, h = ref.at(back + stop_x)
        a, b = edges_off
        m["stop_lines"].append(np.array([[x - a * math.sin(h), y + a * math.cos(h)],
                                         [x - b * math.sin(h), y + b * math.cos(h)]]))
    return m, Path(pieces)


def intersection_map(width: float, stop_x: float, r_left: float, r_right: float, n_app: int = 1,
                     ego_idx: int = 0, back: float = 30.0, exit_len: float = 50.0):
    """Approach lanes (0 = rightmost) ending at a stop line at x = stop_x, a straight connector for each,
    a right-turn connector (radius r_right) from lane 0 and a left-turn connector (r_left) from lane n_app-1.
    Returns (map dict, {name: Path starting at the ego position (0, 0) or the lane's own start}).
    """
    lanes, paths = [], {}
    ys = [(i - ego_idx) * width for i in range(n_app)]
    for i, y in enumerate(ys):
        app = np.column_stack([np.arange(-back, stop_x + 1e-9, 1.0), np.full(len(np.arange(-back, stop_x + 1e-9, 1.0)), y)])
        succ = [f"S{i}"]
        if i == 0:
            succ.append("TR")
        if i == n_app - 1:
            succ.append("TL")
        lanes.append(lane_dict(f"A{i}", app, width, succ=tuple(succ), pred=(),
                               left=f"A{i + 1}" if i + 1 < n_app else None, right=f"A{i - 1}" if i > 0 else None))
        sp = Path([(stop_x + 40.0, 0.0, 0.0)], start=(0.0, y))
        lanes.append(lane_dict(f"S{i}", sp.poly(stop_x, stop_x + 40.0), width, succ=(f"X{i}",), pred=(f"A{i}",)))
        lanes.append(lane_dict(f"X{i}", sp.poly(stop_x + 40.0, stop_x + 40.0 + exit_len), width, succ=(),
                               pred=(f"S{i}",)))
        paths[f"S{i}"] = sp
    for name, lane_i, r, sign in (("TR", 0, r_right, -1), ("TL", n_app - 1, r_left, +1)):
        y = ys[lane_i]
        pcs = turn_pieces(r, sign)
        p = Path([(stop_x, 0.0, 0.0)] + pcs, start=(0.0, y))
        arc_end = stop_x + sum(q[0] for q in pcs)
        lanes.append(lane_dict(name, p.poly(stop_x, arc_end, 0.5), width, succ=(f"{name}X",), pred=(f"A{lane_i}",)))
        lanes.append(lane_dict(f"{name}X", p.poly(arc_end, arc_end + exit_len), width, succ=(),
                               pred=(name,)))
        paths[name] = p
    lo, hi = ys[0] - width / 2, ys[-1] + width / 2
    m = {"lanes": lanes,
         "road_edges": [np.array([[-back, lo], [stop_x, lo]]), np.array([[-back, hi], [stop_x, hi]])],
         "stop_lines": [np.array([[stop_x, lo], [stop_x, hi]])], "other_lines": []}
    return m, paths


def mirror_xy(a):
    a = np.array(a, float, copy=True)
    a[:, 1] *= -1
    return a


def mirror_map(m):
    out = {"lanes": [], "road_edges": [mirror_xy(e) for e in m["road_edges"]],
           "stop_lines": [mirror_xy(e) for e in m["stop_lines"]], "other_lines": [mirror_xy(e) for e in m["other_lines"]]}
    for ln in m["lanes"]:
        q = dict(ln)
        q["center"] = mirror_xy(ln["center"])
        q["left_edge"], q["right_edge"] = mirror_xy(ln["right_edge"]), mirror_xy(ln["left_edge"])
        q["left_neighbor"], q["right_neighbor"] = ln["right_neighbor"], ln["left_neighbor"]
        out["lanes"].append(q)
    return out


def _world(a, origin, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    a = np.asarray(a, float)
    return np.column_stack([origin[0] + c * a[:, 0] - s * a[:, 1], origin[1] + s * a[:, 0] + c * a[:, 1]])


def to_map_data(m, frame="rig", origin=(0.0, 0.0), yaw=0.0) -> MapData:
    f = (lambda a: _world(a, origin, yaw)) if frame == "world" else (lambda a: np.asarray(a, float))
    lanes = []
    for ln in m["lanes"]:
        lanes.append(Lane(
            id=ln["id"], center=f(ln["center"]), left_edge=f(ln["left_edge"]), right_edge=f(ln["right_edge"]),
            successors=tuple(ln["successors"]) if ln["successors"] is not None else None,
            predecessors=tuple(ln["predecessors"]) if ln["predecessors"] is not None else None,
            left_neighbor=ln["left_neighbor"], right_neighbor=ln["right_neighbor"],
        ))
    return MapData(frame=frame, lanes=tuple(lanes), road_edges=tuple(f(e) for e in m["road_edges"]),
                   stop_lines=tuple(f(e) for e in m["stop_lines"]), other_lines=tuple(f(e) for e in m["other_lines"]))


def make_pair(pair_id: str, cot: str, xy: np.ndarray, m=None, frame="rig", rng=None) -> Pair:
    xy = np.asarray(xy, float)
    xy = xy - xy[0]
    if m is None:
        return Pair(pair_id=pair_id, cot=cot, trajectory=Trajectory(timestamps_us=TS_US, xy_rig_m=xy))
    if frame == "world":
        origin = (float(rng.uniform(-5000, 5000)), float(rng.uniform(-5000, 5000)))
        yaw = float(rng.uniform(-math.pi, math.pi))
        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=xy, xy_world_m=_world(xy, origin, yaw), yaw0_world_rad=yaw)
        return Pair(pair_id=pair_id, cot=cot, trajectory=traj, map=to_map_data(m, "world", origin, yaw))
    return Pair(pair_id=pair_id, cot=cot, trajectory=Trajectory(timestamps_us=TS_US, xy_rig_m=xy),
                map=to_map_data(m, "rig"))


def heading_change(xy: np.ndarray) -> float:
    d = np.diff(xy, axis=0)
    keep = np.hypot(*d.T) > 1e-3
    d = d[keep]
    return math.degrees(math.atan2(d[-1, 1], d[-1, 0]) - math.atan2(d[0, 1], d[0, 0])) if len(d) > 1 else 0.0
