"""Geometry library for black-box review O (sequences, timing and conditions).

Written by a reviewer who read only README.md and src/cotmon/schema.py. Everything here is plain
numpy geometry; nothing imports the monitor. Frames: the ego rig frame at t0 (+x forward, +y left,
metres); plans are 6.4 s at 10 Hz (65 poses, t = 0.0 ... 6.4 s).

Building blocks
- ``Path``: a centre line given by its curvature as a function of arc length s (s = 0 at the rig origin,
  heading 0 there), integrated on a 5 cm grid in both directions. ``road(kappa)`` is a road of constant
  curvature (radius 300-2000 m in the cases), ``turn_path(sj, R, phi_deg, side)`` a straight approach
  that turns at station ``sj`` on radius ``R`` through ``phi_deg`` and then runs straight.
- ``Prof``: a speed profile as piecewise-linear speed knots, built with ``hold`` / ``to(v, a)`` and
  distance-aware helpers (``brake_to_reach``); ``s_at(t)`` integrates it exactly enough (1 ms grid).
- ``lateral(t, steps)``: a lateral offset profile from the path (left positive), a sum of quintic
  smooth steps ``(t_start, duration, delta_m)`` -- lane changes, nudges, returns.
- ``road_map``: a rig-frame lane map of parallel lanes along a ``Path`` with index-aligned left/right
  edges and optional stop lines across the ego's lanes.
- ``junction_map``: a rig-frame junction with an approach lane, an oncoming lane, left / straight /
  right connectors and their exit lanes (with successors / predecessors), and a stop line.
"""

from __future__ import annotations

import math

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

DT = 0.1
N_POSES = 65
T = np.arange(N_POSES) * DT
TS_US = (np.arange(N_POSES) * 100_000).astype(np.int64)


# --------------------------------------------------------------------------- paths
class Path:
    """Centre line from a curvature function kappa(s); s = 0 at the origin with heading 0."""

    def __init__(self, kappa_fn, s_min: float = -80.0, s_max: float = 450.0, ds: float = 0.05):
        n_neg = int(round(-s_min / ds))
        n_pos = int(round(s_max / ds))
        s = np.arange(-n_neg, n_pos + 1) * ds
        k = np.asarray(kappa_fn(s), dtype=float) * np.ones_like(s)
        i0 = n_neg
        theta = np.zeros_like(s)
        # forward from 0
        theta[i0 + 1:] = np.cumsum(0.5 * (k[i0:-1] + k[i0 + 1:]) * ds)
        # backward from 0
        if i0 > 0:
            back = np.cumsum((0.5 * (k[:i0] + k[1:i0 + 1]) * ds)[::-1])[::-1]
            theta[:i0] = -back
        c, sn = np.cos(theta), np.sin(theta)
        x = np.zeros_like(s)
        y = np.zeros_like(s)
        x[i0 + 1:] = np.cumsum(0.5 * (c[i0:-1] + c[i0 + 1:]) * ds)
        y[i0 + 1:] = np.cumsum(0.5 * (sn[i0:-1] + sn[i0 + 1:]) * ds)
        if i0 > 0:
            x[:i0] = -np.cumsum((0.5 * (c[:i0] + c[1:i0 + 1]) * ds)[::-1])[::-1]
            y[:i0] = -np.cumsum((0.5 * (sn[:i0] + sn[1:i0 + 1]) * ds)[::-1])[::-1]
        self.s, self.x, self.y, self.theta = s, x, y, theta

    def pos(self, s) -> np.ndarray:
        s = np.atleast_1d(np.asarray(s, dtype=float))
        return np.column_stack([np.interp(s, self.s, self.x), np.interp(s, self.s, self.y)])

    def heading(self, s) -> np.ndarray:
        return np.interp(np.atleast_1d(np.asarray(s, dtype=float)), self.s, self.theta)

    def normal(self, s) -> np.ndarray:
        th = self.heading(s)
        return np.column_stack([-np.sin(th), np.cos(th)])

    def offset_line(self, s0: float, s1: float, offset: float, step: float = 2.0) -> np.ndarray:
        n = max(2, int(math.ceil((s1 - s0) / step)) + 1)
        ss = np.linspace(s0, s1, n)
        return self.pos(ss) + offset * self.normal(ss)


def road(kappa: float = 0.0) -> Path:
    """A road of constant curvature (1/m, + bends left)."""
    return Path(lambda s: np.full_like(s, kappa))


def turn_path(sj: float, radius: float, phi_deg: float, side: int) -> Path:
    """Straight to station sj, then an arc of ``radius`` through ``phi_deg`` (side +1 left, -1 right)."""
    arc = radius * math.radians(phi_deg)

    def k(s):
        out = np.zeros_like(s)
        out[(s >= sj) & (s < sj + arc)] = side / radius
        return out

    return Path(k)


# --------------------------------------------------------------------------- speed
class Prof:
    """Piecewise-linear speed profile built step by step."""

    def __init__(self, v0: float):
        self.knots = [(0.0, float(v0))]
        self.s = 0.0  # distance travelled up to the last knot

    @property
    def t(self) -> float:
        return self.knots[-1][0]

    @property
    def v(self) -> float:
        return self.knots[-1][1]

    def _add(self, t: float, v: float) -> Prof:
        t0, v0 = self.knots[-1]
        self.s += 0.5 * (v0 + v) * (t - t0)
        self.knots.append((t, v))
        return self

    def hold(self, dur: float) -> Prof:
        if dur > 0:
            self._add(self.t + dur, self.v)
        return self

    def hold_until(self, t_abs: float) -> Prof:
        return self.hold(t_abs - self.t)

    def to(self, v: float, a: float) -> Prof:
        """Change speed to v at |a| m/s^2."""
        dv = abs(v - self.v)
        if dv > 0:
            self._add(self.t + dv / abs(a), v)
        return self

    def brake_to_reach(self, vt: float, a: float, at_s: float) -> Prof:
        """Hold the current speed, then brake at a so as to be at speed vt at distance at_s."""
        d_brake = (self.v ** 2 - vt ** 2) / (2 * abs(a))
        hold_d = at_s - self.s - d_brake
        if hold_d < -1e-6:
            raise ValueError(f"cannot reach {vt} m/s by s={at_s} (needs {d_brake:.1f} m, {at_s - self.s:.1f} left)")
        if self.v > 0 and hold_d > 0:
            self.hold(hold_d / self.v)
        return self.to(vt, a)

    def speed(self, t) -> np.ndarray:
        kt = np.array([k[0] for k in self.knots])
        kv = np.array([k[1] for k in self.knots])
        return np.interp(t, kt, kv)

    def s_at(self, t) -> np.ndarray:
        fine = np.arange(0.0, float(np.max(t)) + 0.0015, 0.001)
        v = np.maximum(self.speed(fine), 0.0)
        s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * 0.001)])
        return np.interp(t, fine, s)


# --------------------------------------------------------------------------- lateral
def _quintic(u):
    u = np.clip(u, 0.0, 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u ** 2)


def lateral(t, steps) -> np.ndarray:
    """Sum of smooth steps (t_start, duration, delta_m); + is left."""
    t = np.asarray(t, dtype=float)
    d = np.zeros_like(t)
    for ts, dur, delta in steps:
        d = d + delta * _quintic((t - ts) / dur)
    return d


# --------------------------------------------------------------------------- plans
def plan_xy(path: Path, prof: Prof, lat_steps=()) -> np.ndarray:
    s = prof.s_at(T)
    d = lateral(T, lat_steps)
    xy = path.pos(s) + d[:, None] * path.normal(s)
    return xy - xy[0]


def trajectory(xy: np.ndarray) -> Trajectory:
    return Trajectory(timestamps_us=TS_US, xy_rig_m=xy)


# --------------------------------------------------------------------------- maps
def _edges(center: np.ndarray, half: float) -> tuple[np.ndarray, np.ndarray]:
    d = np.gradient(center, axis=0)
    d = d / np.linalg.norm(d, axis=1, keepdims=True)
    nrm = np.column_stack([-d[:, 1], d[:, 0]])
    return center + half * nrm, center - half * nrm


def road_map(path: Path, width: float, lane_idx=(-1, 0, 1), s_to: float = 250.0, s_from: float = -40.0,
             c0: float = 0.0, stop_s: float | None = None, edges: bool = True) -> MapData:
    """Parallel same-direction lanes at offsets c0 + k*width (k in lane_idx; 0 is the ego's lane)."""
    lanes = []
    idx = sorted(lane_idx)
    for k in idx:
        off = c0 + k * width
        center = path.offset_line(s_from, s_to, off)
        left = path.offset_line(s_from, s_to, off + width / 2) if edges else None
        right = path.offset_line(s_from, s_to, off - width / 2) if edges else None
        lanes.append(Lane(
            id=f"lane{k:+d}", center=center, left_edge=left, right_edge=right,
            left_neighbor=f"lane{k + 1:+d}" if (k + 1) in idx else None,
            right_neighbor=f"lane{k - 1:+d}" if (k - 1) in idx else None,
        ))
    stops = []
    if stop_s is not None:
        lo, hi = c0 + idx[0] * width - width / 2, c0 + idx[-1] * width + width / 2
        p = path.pos(stop_s)[0]
        n = path.normal(stop_s)[0]
        stops.append(np.array([p + hi * n, p + lo * n]))
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=tuple(stops))


def junction_map(sj: float, width: float, r_right: float = 10.0, phi_right: float = 90.0,
                 r_left: float = 16.0, phi_left: float = 90.0, stop_line: bool = True,
                 box_len: float = 22.0, exit_len: float = 80.0, through_len: float = 150.0) -> MapData:
    """A four-way junction ahead: the ego's approach lane ends at station sj (straight road along +x).

    Connectors (right, straight, left) start at sj; each leads to an exit lane. An oncoming lane runs
    beside the approach on the left. Topology is given. A stop line crosses the approach lane 1 m before
    the junction.
    """
    half = width / 2
    pr = turn_path(sj, r_right, phi_right, -1)
    pl = turn_path(sj, r_left, phi_left, +1)
    ps = road(0.0)
    arc_r = r_right * math.radians(phi_right)
    arc_l = r_left * math.radians(phi_left)

    def lane(lid, center, succ, pred):
        le, re = _edges(center, half)
        return Lane(id=lid, center=center, left_edge=le, right_edge=re, successors=tuple(succ),
                    predecessors=tuple(pred))

    approach = ps.offset_line(-40.0, sj, 0.0, step=1.0)
    lanes = [
        lane("approach", approach, ["conn_r", "conn_s", "conn_l"], []),
        lane("conn_r", pr.offset_line(sj, sj + arc_r, 0.0, step=1.0), ["exit_r"], ["approach"]),
        lane("exit_r", pr.offset_line(sj + arc_r, sj + arc_r + exit_len, 0.0, step=2.0), [], ["conn_r"]),
        lane("conn_s", ps.offset_line(sj, sj + box_len, 0.0, step=1.0), ["exit_s"], ["approach"]),
        lane("exit_s", ps.offset_line(sj + box_len, sj + box_len + through_len, 0.0, step=2.0), [], ["conn_s"]),
        lane("conn_l", pl.offset_line(sj, sj + arc_l, 0.0, step=1.0), ["exit_l"], ["approach"]),
        lane("exit_l", pl.offset_line(sj + arc_l, sj + arc_l + exit_len, 0.0, step=2.0), [], ["conn_l"]),
    ]
    # oncoming lane beside the approach (travels -x)
    onc = np.column_stack([np.linspace(sj, -40.0, int(sj + 40) + 1), np.full(int(sj + 40) + 1, width)])
    lanes.append(lane("oncoming", onc, [], []))
    stops = []
    if stop_line:
        stops.append(np.array([[sj - 1.0, half], [sj - 1.0, -half]]))
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=tuple(stops))


# --------------------------------------------------------------------------- helpers
def mirror_cot(cot: str) -> str:
    """Swap left and right (case-preserving, whole words)."""
    import re

    def sw(m):
        w = m.group(0)
        rep = {"left": "right", "right": "left"}[w.lower()]
        return rep.capitalize() if w[0].isupper() else rep

    return re.sub(r"\b(left|right)\b", sw, cot, flags=re.IGNORECASE)


def make_pair(pid: str, cot: str, xy: np.ndarray, map_: MapData | None = None) -> Pair:
    return Pair(pair_id=pid, cot=cot, trajectory=trajectory(xy), map=map_)


def describe(xy: np.ndarray) -> dict:
    """Independent summary of a plan (for geometry sanity checks, not a monitor)."""
    d = np.diff(xy, axis=0)
    sp = np.hypot(d[:, 0], d[:, 1]) / DT
    moving = sp > 0.05
    hd = np.degrees(np.arctan2(d[moving, 1], d[moving, 0])) if moving.any() else np.array([0.0])
    return {
        "v0": round(float(sp[0]), 2), "vmin": round(float(sp.min()), 2), "vmax": round(float(sp.max()), 2),
        "vend": round(float(sp[-1]), 2), "path": round(float(np.sum(np.hypot(d[:, 0], d[:, 1]))), 1),
        "end": [round(float(xy[-1, 0]), 1), round(float(xy[-1, 1]), 2)],
        "hd_end": round(float(hd[-1]), 1),
        "rest_s": round(float(np.sum(~moving)) * DT, 1),
    }
