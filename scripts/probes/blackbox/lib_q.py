"""Geometry library of black-box review Q (independent of cotmon internals; only cotmon.schema is used).

Everything is in the ego rig frame at t0: +x forward, +y left, metres. A plan has 65 poses at 10 Hz
(0.0 .. 6.4 s). A road is a reference line (the ego lane centre) defined by a curvature profile
kappa(s) (piecewise linear in arc length, + = turning left), integrated from the ego position (s = 0,
heading 0). The ego moves along it with a longitudinal profile s(t) and a lateral offset d(t) measured
along the left normal of the reference line; lanes of a map are parallel offsets of it.
"""

from __future__ import annotations

import math
import re

import numpy as np

from cotmon.schema import Actor, Lane, MapData, Pair, Trajectory

DT = 0.1
N = 65
T = np.arange(N) * DT
TS_US = (np.arange(N) * 100_000).astype(np.int64)


# ----------------------------------------------------------------------------------------- roads
class Road:
    """Reference line from curvature knots [(s, kappa), ...] (linear between knots, constant outside)."""

    def __init__(self, knots=((0.0, 0.0),), s_min=-60.0, s_max=420.0, ds=0.25):
        ks = np.array([k[0] for k in knots], dtype=float)
        kv = np.array([k[1] for k in knots], dtype=float)
        self.s = np.arange(s_min, s_max + ds / 2, ds)
        kappa = np.interp(self.s, ks, kv)
        i0 = int(np.argmin(np.abs(self.s)))
        self.s = self.s - self.s[i0]
        theta = np.zeros_like(self.s)
        # trapezoid integration forward and backward from s = 0
        inc = 0.5 * (kappa[1:] + kappa[:-1]) * ds
        theta[i0 + 1:] = np.cumsum(inc[i0:])
        theta[:i0] = -np.cumsum(inc[:i0][::-1])[::-1]
        x = np.zeros_like(self.s)
        y = np.zeros_like(self.s)
        cx = 0.5 * (np.cos(theta[1:]) + np.cos(theta[:-1])) * ds
        cy = 0.5 * (np.sin(theta[1:]) + np.sin(theta[:-1])) * ds
        x[i0 + 1:] = np.cumsum(cx[i0:])
        y[i0 + 1:] = np.cumsum(cy[i0:])
        x[:i0] = -np.cumsum(cx[:i0][::-1])[::-1]
        y[:i0] = -np.cumsum(cy[:i0][::-1])[::-1]
        self.theta, self.x, self.y, self.kappa = theta, x, y, kappa

    def pose(self, s):
        s = np.asarray(s, dtype=float)
        th = np.interp(s, self.s, self.theta)
        return np.interp(s, self.s, self.x), np.interp(s, self.s, self.y), th

    def offset(self, s, d):
        x, y, th = self.pose(s)
        return np.column_stack([x - np.asarray(d) * np.sin(th), y + np.asarray(d) * np.cos(th)])


def straight():
    return Road(((0.0, 0.0),))


def arc(radius, side="left"):
    """Constant curve from the ego position on (radius in m; side the curve bends to)."""
    k = (1.0 if side == "left" else -1.0) / radius
    return Road(((0.0, k),))


def curve_begins(s_start, radius, side="left", transition=40.0):
    k = (1.0 if side == "left" else -1.0) / radius
    return Road(((0.0, 0.0), (s_start, 0.0), (s_start + transition, k)))


def curve_ends(s_end, radius, side="left", transition=40.0):
    k = (1.0 if side == "left" else -1.0) / radius
    return Road(((0.0, k), (s_end, k), (s_end + transition, 0.0)))


def turn_road(s_junction, radius, side="left", transition=3.0):
    """Straight approach, a 90-degree turn starting at s_junction, straight exit."""
    k = (1.0 if side == "left" else -1.0) / radius
    l_arc = radius * math.pi / 2 - transition
    return Road(((0.0, 0.0), (s_junction, 0.0), (s_junction + transition, k),
                 (s_junction + transition + l_arc, k), (s_junction + 2 * transition + l_arc, 0.0)))


# ----------------------------------------------------------------------------------------- motion
def s_profile(v0, segments=(), v_max=40.0):
    """Arc length s(t) at the 65 pose times. segments: [(t_from, t_to, accel m/s^2)], speed clipped to [0, v_max]."""
    fine = 0.005
    tt = np.arange(0.0, 6.4 + fine / 2, fine)
    a = np.zeros_like(tt)
    for t_from, t_to, acc in segments:
        a[(tt >= t_from) & (tt < t_to)] += acc
    v = np.empty_like(tt)
    v[0] = v0
    for i in range(1, len(tt)):
        v[i] = min(max(v[i - 1] + a[i - 1] * fine, 0.0), v_max)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * fine)])
    return np.interp(T, tt, s)


def s_stop_at(v0, s_stop, t_brake=0.0):
    """Cruise at v0 until t_brake, then constant deceleration to rest exactly at s_stop, then stay."""
    s_cruise = v0 * t_brake
    dist = s_stop - s_cruise
    if dist <= 0:
        raise ValueError("stop point before braking starts")
    dec = v0 * v0 / (2 * dist)
    t_stop = t_brake + v0 / dec
    s = np.where(T <= t_brake, v0 * T, 0.0)
    tb = np.clip(T - t_brake, 0.0, t_stop - t_brake)
    s = np.where(T > t_brake, s_cruise + v0 * tb - 0.5 * dec * tb * tb, s)
    return s, dec, t_stop


def smooth(t, t0, dur):
    u = np.clip((np.asarray(t) - t0) / dur, 0.0, 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u * u)


def lane_change(offset, t0, dur):
    return offset * smooth(T, t0, dur)


def nudge_hold(amp, t0, dur_in):
    return amp * smooth(T, t0, dur_in)


def nudge_out_back(amp, t0, dur_in, t1, dur_out):
    return amp * smooth(T, t0, dur_in) - amp * smooth(T, t1, dur_out)


def zero():
    return np.zeros(N)


def plan(road, s_t, d_t=None):
    d_t = zero() if d_t is None else np.asarray(d_t, dtype=float)
    xy = road.offset(s_t, d_t)
    xy = xy - xy[0] if abs(d_t[0]) < 1e-9 else xy  # ego starts at the origin
    return Trajectory(timestamps_us=TS_US, xy_rig_m=np.round(xy, 4))


# ----------------------------------------------------------------------------------------- maps
def _lane_poly(road, s_from, s_to, offset, width, step=2.0):
    ss = np.arange(s_from, s_to + step / 2, step)
    c = road.offset(ss, np.full_like(ss, offset))
    le = road.offset(ss, np.full_like(ss, offset + width / 2))
    re_ = road.offset(ss, np.full_like(ss, offset - width / 2))
    return np.round(c, 3), np.round(le, 3), np.round(re_, 3)


def road_map(road, lanes=(-1, 0, 1), width=3.6, s_from=-30.0, s_to=280.0, stop_s=None, edges=True):
    """Parallel lanes at offsets k*width (k = 0 is the ego lane, + = left), ids L<k>, with neighbours."""
    lanes = sorted(lanes)
    out = []
    for k in lanes:
        c, le, re_ = _lane_poly(road, s_from, s_to, k * width, width)
        out.append(Lane(id=f"L{k}", center=c, left_edge=le, right_edge=re_,
                        left_neighbor=f"L{k + 1}" if (k + 1) in lanes else None,
                        right_neighbor=f"L{k - 1}" if (k - 1) in lanes else None))
    road_edges = ()
    if edges:
        ss = np.arange(s_from, s_to + 1.0, 2.0)
        road_edges = (np.round(road.offset(ss, np.full_like(ss, (lanes[-1] + 0.5) * width + 0.5)), 3),
                      np.round(road.offset(ss, np.full_like(ss, (lanes[0] - 0.5) * width - 0.5)), 3))
    stops = ()
    if stop_s is not None:
        stops = (stop_line(road, stop_s, lanes[0] * width - width / 2, lanes[-1] * width + width / 2),)
    return MapData(frame="rig", lanes=tuple(out), road_edges=road_edges, stop_lines=stops)


def stop_line(road, s, d_right, d_left):
    return np.round(road.offset(np.array([s, s]), np.array([d_right, d_left])), 3)


def junction_map(s_junction, width=3.5, r_left=16.0, r_right=10.0, stop_s=None, exit_len=40.0,
                 s_from=-30.0, approach_lanes=(0,)):
    """Single-approach junction: approach lane L0 ends at s_junction; connectors (topology) to straight,
    left and right exits. Stop line at stop_s (default 1 m before the junction)."""
    st = straight()
    stop_s = s_junction - 1.0 if stop_s is None else stop_s
    lanes = []
    c, le, re_ = _lane_poly(st, s_from, s_junction, 0.0, width, step=1.0)
    lanes.append(Lane(id="A0", center=c, left_edge=le, right_edge=re_,
                      successors=("C_L", "C_S", "C_R"), predecessors=()))
    for cid, xid, road, length in (
        ("C_L", "X_L", turn_road(s_junction, r_left, "left"), r_left * math.pi / 2),
        ("C_S", "X_S", st, 2 * r_left),
        ("C_R", "X_R", turn_road(s_junction, r_right, "right"), r_right * math.pi / 2),
    ):
        c, le, re_ = _lane_poly(road, s_junction, s_junction + length, 0.0, width, step=1.0)
        lanes.append(Lane(id=cid, center=c, left_edge=le, right_edge=re_, successors=(xid,), predecessors=("A0",)))
        c, le, re_ = _lane_poly(road, s_junction + length, s_junction + length + exit_len, 0.0, width, step=2.0)
        lanes.append(Lane(id=xid, center=c, left_edge=le, right_edge=re_, successors=(), predecessors=(cid,)))
    stops = (stop_line(st, stop_s, -width / 2, width / 2),)
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=stops)


def box(cx, cy, yaw=0.0, length=4.6, width=1.9):
    c, s = math.cos(yaw), math.sin(yaw)
    pts = []
    for dx, dy in ((length / 2, width / 2), (-length / 2, width / 2), (-length / 2, -width / 2), (length / 2, -width / 2)):
        pts.append([cx + c * dx - s * dy, cy + s * dx + c * dy])
    return np.round(np.array(pts), 3)


def actor(aid, cx, cy, yaw=0.0, length=4.6, width=1.9):
    return Actor(id=aid, yaw_rad=yaw, polygon=box(cx, cy, yaw, length, width))


def ego_actor():
    return actor("EGO", 0.0, 0.0)


# ----------------------------------------------------------------------------------------- CoT text
_SWAP = re.compile(r"\b(left|right|Left|Right|LEFT|RIGHT)(?=\b|-)")


def mirror_text(cot: str) -> str:
    m = {"left": "right", "right": "left", "Left": "Right", "Right": "Left", "LEFT": "RIGHT", "RIGHT": "LEFT"}
    return _SWAP.sub(lambda g: m[g.group(1)], cot)


def make_pair(pid, cot, traj, map_=None, actors=None):
    return Pair(pair_id=pid, cot=cot, trajectory=traj, map=map_, actors=actors)


def describe(traj) -> str:
    xy = np.asarray(traj.xy_rig_m)
    seg = np.hypot(*np.diff(xy, axis=0).T)
    v = seg / DT
    return (f"len {seg.sum():.0f} m, v {v[0]:.1f}->{v[-1]:.1f} m/s, end ({xy[-1, 0]:.1f}, {xy[-1, 1]:.2f})")
