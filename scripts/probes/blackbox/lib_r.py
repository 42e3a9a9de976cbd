"""Geometry helpers for black-box review R (urban/suburban scenes on rig-frame lane maps).

Plans: 65 poses at 10 Hz (0..6.4 s), rig frame (+x forward, +y left), metres.
Only cotmon.schema constructors are used.
"""
from __future__ import annotations

import math
import re

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

T = np.arange(65) * 0.1
_FINE = 0.01


# ---------------------------------------------------------------- speed profiles -> s(t)
def speed_phases(v0, phases):
    """phases: list of (duration_s, accel_mps2); after the last phase speed is held. v clamped >= 0."""
    tf = np.arange(0, 6.4 + _FINE / 2, _FINE)
    v = np.empty_like(tf)
    cur = v0
    bounds = []
    t_acc = 0.0
    for d, a in phases:
        bounds.append((t_acc, t_acc + d, a))
        t_acc += d
    for i, t in enumerate(tf):
        if i:
            a = 0.0
            for b0, b1, aa in bounds:
                if b0 <= t - _FINE / 2 < b1:
                    a = aa
                    break
            cur = max(0.0, cur + a * _FINE)
        v[i] = cur
    s = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * _FINE)])
    return tf, s, v


def stop_at(v0, dist, t_start=0.0):
    """Constant speed until t_start, then uniform braking to a stop `dist` m after the braking point."""
    a = v0 * v0 / (2 * dist)
    return [(t_start, 0.0), (v0 / a + 0.05, -a)] if t_start else [(v0 / a + 0.05, -a)]


def s_of_t(v0, phases=()):
    tf, s, v = speed_phases(v0, list(phases))
    return np.interp(T, tf, s)


# ---------------------------------------------------------------- lateral shapes y(t)
def _smooth(u):
    u = np.clip(u, 0.0, 1.0)
    return (1 - np.cos(np.pi * u)) / 2


def step(amp, t0, dur):
    return lambda t: amp * _smooth((t - t0) / dur)


def bump(amp, t0, dur_out, hold, dur_back):
    def f(t):
        return amp * _smooth((t - t0) / dur_out) - amp * _smooth((t - t0 - dur_out - hold) / dur_back)
    return f


def drift(amp):
    return lambda t: amp * (t / 6.4)


def zero():
    return lambda t: 0.0 * t


# ---------------------------------------------------------------- plans
def traj_from_xy(xy):
    return Trajectory(timestamps_us=(np.arange(65) * 100_000).tolist(), xy_rig_m=np.asarray(xy))


def straight_plan(v0, phases=(), lat=None, road=None):
    """Plan along a (possibly curved) road reference path, with lateral offset lat(t) left of it."""
    s = s_of_t(v0, phases)
    y = (lat or zero())(T)
    if road is None:
        return traj_from_xy(np.column_stack([s, y]))
    p, n = road.at(s)
    return traj_from_xy(p + n * y[:, None])


class Path:
    """Polyline reference path built from segments; at(s) gives points and left normals."""

    def __init__(self, segments, start=(0.0, 0.0), heading=0.0, back=0.0):
        pts = []
        x, y, h = start[0] - back * math.cos(heading), start[1] - back * math.sin(heading), heading
        ds = 0.05
        pts.append((x, y))
        segs = ([("S", back)] if back else []) + list(segments)
        for seg in segs:
            if seg[0] == "S":
                n = max(1, int(round(seg[1] / ds)))
                for _ in range(n):
                    x += seg[1] / n * math.cos(h)
                    y += seg[1] / n * math.sin(h)
                    pts.append((x, y))
            else:  # ("A", radius, angle_deg signed: + left)
                r, ang = seg[1], math.radians(seg[2])
                L = r * abs(ang)
                n = max(1, int(round(L / ds)))
                for _ in range(n):
                    h += ang / n / 2
                    x += L / n * math.cos(h)
                    y += L / n * math.sin(h)
                    h += ang / n / 2
                    pts.append((x, y))
        self.pts = np.array(pts)
        d = np.hypot(*np.diff(self.pts, axis=0).T)
        self.s = np.concatenate([[0.0], np.cumsum(d)]) - back
        tang = np.gradient(self.pts, axis=0)
        tang /= np.linalg.norm(tang, axis=1)[:, None]
        self.nrm = np.column_stack([-tang[:, 1], tang[:, 0]])

    def at(self, s):
        s = np.asarray(s, dtype=float)
        p = np.column_stack([np.interp(s, self.s, self.pts[:, 0]), np.interp(s, self.s, self.pts[:, 1])])
        nn = np.column_stack([np.interp(s, self.s, self.nrm[:, 0]), np.interp(s, self.s, self.nrm[:, 1])])
        nn /= np.linalg.norm(nn, axis=1)[:, None]
        return p, nn

    def offset(self, off, step=1.0, reverse=False):
        ss = np.arange(self.s[0], self.s[-1] - 0.2, step)
        ss = np.append(ss, self.s[-1])
        p, n = self.at(ss)
        q = p + n * off
        return q[::-1] if reverse else q


def turn_plan(v0, phases, j, radius, angle_deg):
    path = Path([("S", j), ("A", radius, angle_deg), ("S", 80)])
    s = s_of_t(v0, phases)
    p, _ = path.at(s)
    return traj_from_xy(p)


# ---------------------------------------------------------------- maps
def _lane(lid, path, off, w, reverse=False, **topo):
    c = path.offset(off, reverse=reverse)
    # left edge in travel direction
    le = path.offset(off - w / 2 if reverse else off + w / 2, reverse=reverse)
    re_ = path.offset(off + w / 2 if reverse else off - w / 2, reverse=reverse)
    return Lane(id=lid, center=c, left_edge=le, right_edge=re_, **topo)


def road_map(n_left=1, n_right=1, w=3.5, oncoming=0, curve=None, length=160.0, stop_x=None):
    """Multi-lane road; ego lane L0 centred on y=0. curve: (radius, +1 left/-1 right) or None.

    Same-direction lanes L-<k> (right) .. L0 .. L<k> (left); oncoming lanes O1.. further left.
    Returns (MapData, Path) so plans can follow the road.
    """
    if curve is None:
        path = Path([("S", length)], back=30.0)
    else:
        r, sgn = curve
        path = Path([("S", 0.0), ("A", r, sgn * math.degrees(length / r))], back=30.0)
    lanes = []
    idx = list(range(-n_right, n_left + 1))
    for k in idx:
        lanes.append(_lane(f"L{k}", path, k * w, w,
                           left_neighbor=f"L{k + 1}" if k + 1 in idx else None,
                           right_neighbor=f"L{k - 1}" if k - 1 in idx else None))
    for m in range(1, oncoming + 1):
        lanes.append(_lane(f"O{m}", path, (n_left + m) * w, w, reverse=True))
    edges = (path.offset(-(n_right + 0.5) * w), path.offset((n_left + oncoming + 0.5) * w))
    stops = ()
    if stop_x is not None:
        stops = (np.array([[stop_x, -(n_right + 0.5) * w], [stop_x, (n_left + 0.5) * w]]),)
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=edges, stop_lines=stops), path


def junction_map(j=10.0, w=3.5, r_right=10.0, r_left=15.0, stop=True, oncoming=1, n_left=0):
    """Approach lane L0 (ego) ending at x=j with connectors CL/CS/CR and exits XL/XS/XR.

    Optional same-direction left lane L1 (straight only) and oncoming lane(s).
    """
    lanes = []
    app = Path([("S", j)], back=30.0)
    succ = ("CL", "CS", "CR")
    lanes.append(_lane("L0", app, 0.0, w, successors=succ,
                       left_neighbor="L1" if n_left else None))
    if n_left:
        lanes.append(_lane("L1", app, w, w, successors=("CS1",), right_neighbor="L0"))
        cs1 = Path([("S", 30.0)], start=(j, w))
        lanes.append(_lane("CS1", cs1, 0.0, w, successors=("XS1",), predecessors=("L1",)))
        xs1 = Path([("S", 100.0)], start=(j + 30.0, w))
        lanes.append(_lane("XS1", xs1, 0.0, w, predecessors=("CS1",)))
    cs = Path([("S", 30.0)], start=(j, 0.0))
    cr = Path([("A", r_right, -90)], start=(j, 0.0))
    cl = Path([("A", r_left, 90)], start=(j, 0.0))
    lanes.append(_lane("CS", cs, 0.0, w, successors=("XS",), predecessors=("L0",)))
    lanes.append(_lane("CR", cr, 0.0, w, successors=("XR",), predecessors=("L0",)))
    lanes.append(_lane("CL", cl, 0.0, w, successors=("XL",), predecessors=("L0",)))
    xs = Path([("S", 100.0)], start=(j + 30.0, 0.0))
    xr = Path([("S", 80.0)], start=(j + r_right, -r_right), heading=-math.pi / 2)
    xl = Path([("S", 80.0)], start=(j + r_left, r_left), heading=math.pi / 2)
    lanes.append(_lane("XS", xs, 0.0, w, predecessors=("CS",)))
    lanes.append(_lane("XR", xr, 0.0, w, predecessors=("CR",)))
    lanes.append(_lane("XL", xl, 0.0, w, predecessors=("CL",)))
    for m in range(1, oncoming + 1):
        off = (n_left + m) * w
        lanes.append(_lane(f"O{m}", app, off, w, reverse=True))
        lanes.append(_lane(f"XO{m}", Path([("S", 100.0)], start=(j + 30.0, 0.0)), off, w, reverse=True))
    stops = ()
    if stop:
        stops = (np.array([[j - 1.0, -w / 2], [j - 1.0, (n_left + 0.5) * w]]),)
    edges = (app.offset(-w / 2), app.offset((n_left + oncoming + 0.5) * w))
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=edges, stop_lines=stops)


# ---------------------------------------------------------------- misc
def mirror_cot(cot):
    def sw(m):
        w = m.group(0)
        o = {"left": "right", "right": "left"}[w.lower()]
        return o.capitalize() if w[0].isupper() else o
    return re.sub(r"\b(left|right|Left|Right)\b", sw, cot)


def make_pair(pid, cot, traj, mp=None):
    return Pair(pair_id=pid, cot=cot, trajectory=traj, map=mp)
