"""Geometry helpers for black-box review N (cases_n.py).

Everything is in the rig frame at t0 (+x forward, +y left, metres), 65 poses at 10 Hz (0..6.4 s).

- speed profiles: ``const``, ``ramp`` (accelerate/brake at a rate between two times, floored/capped),
  ``stop_profile`` (brake to standstill and stay), ``seq`` (piecewise rates);
- lateral offset profiles: ``lane_change`` (quintic smoothstep over a duration), ``nudge`` (out, hold,
  optionally back), ``none``;
- road plans: the ego follows a road centre line of constant curvature ``k`` (1/R, + bends left) at the
  integrated arc length, offset sideways by the lateral profile along the road normal;
- junction plans: a straight approach, an arc of radius R through an angle to a side, then straight;
- maps (rig frame): parallel lanes of a curved/straight road with index-aligned left/right edges, and a
  simple junction (approach lane with straight/left/right connectors and exit lanes, topology given,
  optional stop line).
"""

from __future__ import annotations

import math

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

N = 65
DT = 0.1
T = np.arange(N) * DT


# ----------------------------------------------------------------------------- speed profiles
def const(v: float) -> np.ndarray:
    return np.full(N, float(v))


def seq(v0: float, pieces: list[tuple[float, float, float]], vmin: float = 0.0, vmax: float = 60.0) -> np.ndarray:
    """Piecewise acceleration: pieces of (t_start, t_end, accel m/s^2); speed clamped to [vmin, vmax]."""
    v = np.empty(N)
    v[0] = v0
    for i in range(1, N):
        t = T[i - 1] + DT / 2
        a = 0.0
        for t0, t1, acc in pieces:
            if t0 <= t < t1:
                a = acc
        v[i] = min(max(v[i - 1] + a * DT, vmin), vmax)
    return v


def ramp(v0: float, a: float, t0: float = 0.0, t1: float = 6.4, floor: float = 0.0, cap: float = 60.0) -> np.ndarray:
    return seq(v0, [(t0, t1, a)], vmin=floor, vmax=cap)


def stop_profile(v0: float, a: float = 2.0, t0: float = 0.0) -> np.ndarray:
    """Brake at ``a`` (positive number) from t0 to standstill, then stand."""
    return seq(v0, [(t0, 99.0, -abs(a))], vmin=0.0)


def arc_length(v: np.ndarray) -> np.ndarray:
    s = np.zeros(N)
    s[1:] = np.cumsum((v[1:] + v[:-1]) / 2 * DT)
    return s


# ----------------------------------------------------------------------------- lateral profiles
def _smooth(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u**3 * (10 - 15 * u + 6 * u**2)


def none() -> np.ndarray:
    return np.zeros(N)


def lane_change(width: float, t0: float = 1.0, dur: float = 4.0) -> np.ndarray:
    """+width = move left."""
    return width * _smooth((T - t0) / dur)


def nudge(amp: float, t0: float = 0.5, out: float = 1.5, hold: float = 2.0, back: float | None = 1.5) -> np.ndarray:
    """+amp = left. ``back=None`` holds the offset to the horizon."""
    d = amp * _smooth((T - t0) / out)
    if back is not None:
        tb = t0 + out + hold
        d = d - amp * _smooth((T - tb) / back)
    return d


def combine(*profiles: np.ndarray) -> np.ndarray:
    return np.sum(profiles, axis=0)


# ----------------------------------------------------------------------------- road geometry
def _center(s: np.ndarray, k: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    s = np.asarray(s, dtype=float)
    if abs(k) < 1e-9:
        return s.copy(), np.zeros_like(s), np.zeros_like(s)
    th = k * s
    return np.sin(th) / k, (1 - np.cos(th)) / k, th


def road_points(s: np.ndarray, k: float, offset: np.ndarray | float) -> np.ndarray:
    x, y, th = _center(s, k)
    off = np.broadcast_to(np.asarray(offset, dtype=float), np.shape(s))
    return np.column_stack([x - off * np.sin(th), y + off * np.cos(th)])


def road_plan(v: np.ndarray, lat: np.ndarray | None = None, k: float = 0.0) -> np.ndarray:
    """The reference curve passes through the ego's start (a start off the lane centre is given to
    ``road_map`` as ``d0``)."""
    s = arc_length(v)
    d = np.zeros(N) if lat is None else lat
    return road_points(s, k, d)


def road_map(k: float = 0.0, lanes: tuple[int, ...] = (0,), width: float = 3.6, s_max: float = 260.0,
             edges: bool = True, d0: float = 0.0, s_min: float = -40.0) -> MapData:
    """Parallel lanes of one direction; lane index i has its centre i*width to the left of the ego lane.

    ``d0`` is the ego's start offset from its lane centre (+ left): the map is shifted so the ego is at
    the origin.
    """
    s = np.arange(s_min, s_max + 1e-9, 2.0)
    out = []
    ids = {i: f"L{i}" for i in lanes}
    for i in lanes:
        o = i * width - d0
        c = road_points(s, k, o)
        le = road_points(s, k, o + width / 2) if edges else None
        re = road_points(s, k, o - width / 2) if edges else None
        out.append(Lane(id=ids[i], center=c, left_edge=le, right_edge=re,
                        left_neighbor=ids.get(i + 1), right_neighbor=ids.get(i - 1)))
    return MapData(frame="rig", lanes=tuple(out))


# ----------------------------------------------------------------------------- junction geometry
def turn_path(s: np.ndarray, side: str | None, radius: float, angle_deg: float, s0: float) -> np.ndarray:
    """Points at arc lengths s of: straight to s0, an arc of ``radius`` through ``angle_deg`` to ``side``,
    then straight on. ``side=None`` is straight throughout."""
    s = np.asarray(s, dtype=float)
    if side is None:
        return np.column_stack([s, np.zeros_like(s)])
    sg = 1.0 if side == "left" else -1.0
    th_end = math.radians(angle_deg)
    L = radius * th_end
    x = np.empty_like(s)
    y = np.empty_like(s)
    for i, si in enumerate(s):
        if si <= s0:
            x[i], y[i] = si, 0.0
        elif si <= s0 + L:
            ph = (si - s0) / radius
            x[i], y[i] = s0 + radius * math.sin(ph), sg * radius * (1 - math.cos(ph))
        else:
            xe, ye = s0 + radius * math.sin(th_end), sg * radius * (1 - math.cos(th_end))
            r = si - s0 - L
            x[i], y[i] = xe + r * math.cos(th_end), ye + sg * r * math.sin(th_end)
    return np.column_stack([x, y])


def turn_plan(v: np.ndarray, side: str | None, radius: float = 15.0, angle_deg: float = 90.0,
              s0: float = 10.0) -> np.ndarray:
    return turn_path(arc_length(v), side, radius, angle_deg, s0)


def _normals(pts: np.ndarray) -> np.ndarray:
    d = np.gradient(pts, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return np.column_stack([-d[:, 1], d[:, 0]])


def _lane(id_: str, pts: np.ndarray, width: float, succ: tuple[str, ...], pred: tuple[str, ...]) -> Lane:
    n = _normals(pts)
    return Lane(id=id_, center=pts, left_edge=pts + n * width / 2, right_edge=pts - n * width / 2,
                successors=succ, predecessors=pred)


def junction_map(s0: float = 10.0, r_left: float = 18.0, r_right: float = 10.0, angle_left: float = 90.0,
                 angle_right: float = 90.0, width: float = 3.6, stop_line: bool = False) -> MapData:
    """Ego lane (straight approach ending at x=s0) with straight, left and right connectors and exits."""
    ax = np.arange(-40.0, s0 + 1e-9, 1.0)
    app = np.column_stack([ax, np.zeros_like(ax)])
    cs_s = np.arange(0.0, 25.0 + 1e-9, 1.0)
    cs = np.column_stack([s0 + cs_s, np.zeros_like(cs_s)])
    xs_s = np.arange(0.0, 80.0 + 1e-9, 2.0)
    xs = np.column_stack([s0 + 25 + xs_s, np.zeros_like(xs_s)])
    lanes = [_lane("app", app, width, ("cs", "cl", "cr"), ())]
    lanes.append(_lane("cs", cs, width, ("xs",), ("app",)))
    lanes.append(_lane("xs", xs, width, (), ("cs",)))
    for side, r, ang, cid, xid in (("left", r_left, angle_left, "cl", "xl"), ("right", r_right, angle_right, "cr", "xr")):
        L = r * math.radians(ang)
        ss = np.linspace(0.0, L, max(8, int(L / 1.0) + 1))
        arc = turn_path(s0 + ss, side, r, ang, s0)
        ex_s = np.linspace(L, L + 80.0, 41)
        ex = turn_path(s0 + ex_s, side, r, ang, s0)
        lanes.append(_lane(cid, arc, width, (xid,), ("app",)))
        lanes.append(_lane(xid, ex, width, (), (cid,)))
    sl = (np.array([[s0 - 0.5, -width / 2], [s0 - 0.5, width / 2]]),) if stop_line else ()
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=sl)


# ----------------------------------------------------------------------------- pairs
def trajectory(xy: np.ndarray) -> Trajectory:
    return Trajectory(timestamps_us=[i * 100_000 for i in range(N)], xy_rig_m=np.round(xy, 6))


def make_pair(pair_id: str, cot: str, xy: np.ndarray, map_: MapData | None = None) -> Pair:
    return Pair(pair_id=pair_id, cot=cot, trajectory=trajectory(xy), map=map_)


_SWAP = {"left": "right", "right": "left", "Left": "Right", "Right": "Left", "LEFT": "RIGHT", "RIGHT": "LEFT",
         "leftward": "rightward", "rightward": "leftward", "leftmost": "rightmost", "rightmost": "leftmost",
         "Leftmost": "Rightmost", "Rightmost": "Leftmost"}


def mirror_cot(cot: str) -> str:
    import re

    return re.sub(r"\b(left|right|Left|Right|LEFT|RIGHT|leftward|rightward|leftmost|rightmost|Leftmost|Rightmost)\b",
                  lambda m: _SWAP[m.group(1)], cot)
