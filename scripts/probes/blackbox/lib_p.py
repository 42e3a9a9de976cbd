"""lib_p: independent scene/plan geometry for black-box review P of cotmon.

Written from the public schema only (cotmon.schema). Nothing here imports monitor code.

Conventions: rig frame at t0, +x forward, +y left, metres; 65 poses at 10 Hz (0 .. 6.4 s).

* ``Path``: a planar reference curve with piecewise-linear curvature knots [(s, kappa)] (kappa > 0 turns
  left), integrated from s = 0 at the origin with heading 0; also defined for negative s (behind the ego).
* speed profiles: piecewise-linear speed knots [(t, v)], held after the last knot, integrated to s(t).
* lateral profiles: sums of minimum-jerk steps (t_start, duration, delta_m) of offset from the path.
* maps: rig-frame lanes built as offset curves of the reference path, with index-aligned left/right edges,
  optional oncoming lanes, stop lines, junction connector lanes with successors, U-turn targets, on-ramps.
"""

from __future__ import annotations

import math
import re

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

DT = 0.1
N = 65
T = np.arange(N) * DT
TS_US = (np.arange(N) * 100_000).astype(np.int64)


# ----------------------------------------------------------------------------------------------- paths
class Path:
    """Curve from curvature knots [(s, kappa)] (linear between knots, constant outside)."""

    def __init__(self, knots=((0.0, 0.0),), s_min=-60.0, s_max=600.0, ds=0.05, y0=0.0):
        kn = sorted(knots)
        self.ks = np.array([k[0] for k in kn], float)
        self.kk = np.array([k[1] for k in kn], float)
        n = int(round((s_max - s_min) / ds)) + 1
        s = s_min + np.arange(n) * ds
        k = np.interp(s, self.ks, self.kk)
        h = np.concatenate([[0.0], np.cumsum(0.5 * (k[1:] + k[:-1]) * ds)])
        i0 = int(np.argmin(np.abs(s)))
        h -= h[i0]
        ch, sh = np.cos(h), np.sin(h)
        x = np.concatenate([[0.0], np.cumsum(0.5 * (ch[1:] + ch[:-1]) * ds)])
        y = np.concatenate([[0.0], np.cumsum(0.5 * (sh[1:] + sh[:-1]) * ds)])
        x -= x[i0]
        y -= y[i0]
        self.s, self.x, self.y, self.h = s, x, y + y0, h

    def pose(self, s):
        s = np.asarray(s, float)
        return (np.interp(s, self.s, self.x), np.interp(s, self.s, self.y), np.interp(s, self.s, self.h))

    def offset(self, s, d):
        x, y, h = self.pose(s)
        d = np.broadcast_to(np.asarray(d, float), np.shape(x))
        return np.column_stack([x - d * np.sin(h), y + d * np.cos(h)])


def road_knots(road):
    """'S' straight; ('CL'|'CR', R) curve from the start; ('CL'|'CR', R, s0) curve that begins at s0
    (30 m clothoid ramp from s0)."""
    if road == "S" or road is None:
        return [(0.0, 0.0)]
    side, R = road[0], float(road[1])
    k = (1.0 if side == "CL" else -1.0) / R
    if len(road) == 2:
        return [(0.0, k)]
    s0 = float(road[2])
    return [(s0, 0.0), (s0 + 30.0, k)]


def turn_knots(D, R, theta_deg, side, Lt=None):
    """Straight for D m, then a turn of theta (deg) at radius R with clothoid ramps Lt, then straight."""
    th = math.radians(theta_deg)
    k = (1.0 if side == "L" else -1.0) / R
    if Lt is None:
        Lt = min(0.25 * th * R, 5.0)
    Lc = th * R - Lt
    assert Lc >= 0, (R, theta_deg, Lt)
    return [(D, 0.0), (D + Lt, k), (D + Lt + Lc, k), (D + 2 * Lt + Lc, 0.0)], D + 2 * Lt + Lc


# ---------------------------------------------------------------------------------------------- speeds
def s_of_t(vknots):
    kn = sorted(vknots)
    tk = np.array([k[0] for k in kn], float)
    vk = np.array([k[1] for k in kn], float)
    tf = np.arange(0, 6.4 + 1e-9, 0.005)
    v = np.interp(tf, tk, vk)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * 0.005)])
    return np.interp(T, tf, s), np.interp(T, tf, v)


def const(v):
    return [(0.0, v)]


def ramp(v0, v1, a, t0=0.0):
    """From v0 (held until t0) to v1 at |a| m/s^2, then held."""
    return [(0.0, v0), (t0, v0), (t0 + abs(v1 - v0) / a, v1)]


def stop_at(v0, dist, t0=0.0):
    """Constant speed until t0, then constant deceleration to a standstill after ``dist`` m in total."""
    brake = dist - v0 * t0
    assert brake > 0
    a = v0 * v0 / (2 * brake)
    return [(0.0, v0), (t0, v0), (t0 + v0 / a, 0.0)]


def wait_go(t_go, v1, a, v0=0.0):
    return [(0.0, v0), (t_go, v0), (t_go + abs(v1 - v0) / a, v1)]


# -------------------------------------------------------------------------------------------- lateral
def _mj(tau):
    tau = np.clip(tau, 0.0, 1.0)
    return 10 * tau**3 - 15 * tau**4 + 6 * tau**5


def lat_of_t(events):
    d = np.zeros(N)
    for t0, dur, delta in events:
        d += delta * _mj((T - t0) / dur)
    return d


def lc(side, t0=0.5, dur=4.5, w=3.6):
    return [(t0, dur, w if side == "L" else -w)]


def nudge(side, amp=0.6, t0=0.5, dur=2.0, hold=None, back=None):
    """Shift amp m to one side; if hold is given, return after hold s over ``back`` s."""
    a = amp if side == "L" else -amp
    ev = [(t0, dur, a)]
    if hold is not None:
        ev.append((t0 + dur + hold, back or dur, -a))
    return ev


# ------------------------------------------------------------------------------------------------ maps
def _lane_from(path, s_lo, s_hi, off, w, lid, reverse=False, ds=1.0, **topo):
    s = np.arange(s_lo, s_hi + 1e-9, ds)
    c = path.offset(s, off)
    le = path.offset(s, off + w / 2)
    re_ = path.offset(s, off - w / 2)
    if reverse:  # travels the other way: its left edge is the ego's-right side one
        c, le, re_ = c[::-1], re_[::-1], le[::-1]
    return Lane(id=lid, center=np.round(c, 3), left_edge=np.round(le, 3), right_edge=np.round(re_, 3), **topo)


def road_map(path, s_hi, w=3.6, n_left=1, n_right=1, oncoming=0, stop=None, s_lo=-30.0, ego_off=0.0):
    """Same-direction lanes at offsets k*w (k = -n_right..n_left, 0 the ego lane), then ``oncoming``
    opposite-direction lanes further left. ``stop``: arc length of a stop line across the same-direction lanes."""
    lanes = []
    ks = list(range(-n_right, n_left + 1))
    for k in ks:
        nb = {}
        if k + 1 in ks:
            nb["left_neighbor"] = f"lane{k + 1}"
        if k - 1 in ks:
            nb["right_neighbor"] = f"lane{k - 1}"
        lanes.append(_lane_from(path, s_lo, s_hi, k * w + ego_off, w, f"lane{k}", **nb))
    for j in range(oncoming):
        k = n_left + 1 + j
        lanes.append(_lane_from(path, s_lo, s_hi, k * w + ego_off, w, f"onc{j}", reverse=True))
    s = np.arange(s_lo, s_hi + 1e-9, 1.0)
    lo = (-n_right - 0.5) * w + ego_off
    hi = (n_left + oncoming + 0.5) * w + ego_off
    edges = (np.round(path.offset(s, lo), 3), np.round(path.offset(s, hi), 3))
    stops = ()
    if stop is not None:
        p = np.vstack([path.offset([stop], lo), path.offset([stop], (n_left + 0.5) * w + ego_off)])
        stops = (np.round(p, 3),)
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=edges, stop_lines=stops)


def junction_paths(D, left=(15.0, 90.0), right=(10.0, 90.0), y0=0.0):
    out = {"S": (Path([(0.0, 0.0)], y0=y0), D + 20.0)}
    kl, el = turn_knots(D, left[0], left[1], "L")
    kr, er = turn_knots(D, right[0], right[1], "R")
    out["L"] = (Path(kl, y0=y0), el)
    out["R"] = (Path(kr, y0=y0), er)
    return out


def junction_map(D, left=(15.0, 90.0), right=(10.0, 90.0), w=3.6, stop=False, y0=0.0):
    """One approach lane (the ego's) ending at s = D, three connectors (left, straight, right) and their exits."""
    paths = junction_paths(D, left, right, y0)
    app = Path([(0.0, 0.0)], y0=y0)
    lanes = [_lane_from(app, -30.0, D, 0.0, w, "approach", successors=("conn_L", "conn_S", "conn_R"))]
    for tag, (p, end) in paths.items():
        lanes.append(_lane_from(p, D, end, 0.0, w, f"conn_{tag}", successors=(f"exit_{tag}",),
                                predecessors=("approach",)))
        lanes.append(_lane_from(p, end, end + 50.0, 0.0, w, f"exit_{tag}", successors=(),
                                predecessors=(f"conn_{tag}",)))
    # oncoming lane beside the approach (to the left)
    lanes.append(_lane_from(app, -30.0, D, w, w, "approach_onc", reverse=True, successors=()))
    stops = ()
    if stop:
        stops = (np.round(app.offset([D - 1.0, D - 1.0], [-w / 2, w / 2]), 3),)
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=stops)


def uturn_path(D, R, side="L"):
    kn, end = turn_knots(D, R, 180.0, side, Lt=min(3.0, R))
    return Path(kn), end


def uturn_map(path, D, end, w=3.6):
    x_end, y_end, _ = path.pose(end)
    app = Path([(0.0, 0.0)])
    lanes = [
        _lane_from(app, -30.0, D, 0.0, w, "ego", successors=("ego_next", "uturn")),
        _lane_from(app, D, D + 80.0, 0.0, w, "ego_next", successors=(), predecessors=("ego",)),
        _lane_from(path, D, end, 0.0, w, "uturn", successors=("return",), predecessors=("ego",)),
    ]
    back = Path([(0.0, 0.0)], y0=float(y_end))  # straight line at the U-turn's final offset, driven backwards
    lanes.append(_lane_from(back, -30.0, float(x_end), 0.0, w, "return", reverse=True, successors=(),
                            predecessors=("uturn",)))
    lanes.append(_lane_from(back, float(x_end), D + 80.0, 0.0, w, "return_up", reverse=True,
                            successors=("return",)))
    return MapData(frame="rig", lanes=tuple(lanes))


def ramp_map(path, s_hi, w=3.6, ramp_end=160.0, n_hw=2):
    """Ego on an acceleration lane (offset 0) ending at ``ramp_end``; highway lanes at +w, +2w, ..."""
    lanes = [_lane_from(path, -30.0, ramp_end, 0.0, w, "ramp", left_neighbor="hw0")]
    for j in range(n_hw):
        nb = {"right_neighbor": "ramp" if j == 0 else f"hw{j - 1}"}
        if j + 1 < n_hw:
            nb["left_neighbor"] = f"hw{j + 1}"
        lanes.append(_lane_from(path, -30.0, s_hi, (j + 1) * w, w, f"hw{j}", **nb))
    s = np.arange(-30.0, s_hi + 1e-9, 1.0)
    edges = (np.round(path.offset(s, (n_hw + 0.5) * w), 3),
             np.round(path.offset(np.arange(-30.0, ramp_end + 1e-9, 1.0), -0.5 * w), 3),
             np.round(path.offset(np.arange(ramp_end, s_hi + 1e-9, 1.0), 0.5 * w), 3))
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=edges)


# ------------------------------------------------------------------------------------------- the plan
def build(pid, cot, v, road="S", lat=(), d0=0.0, w=3.6, lanes=(1, 1), oncoming=0, stop=None, use_map=True,
          junction=None, take=None, uturn=None, ramp=None):
    """Build a Pair. ``v``: speed knots. ``lat``: lateral events. ``d0``: ego's offset from its lane centre.
    junction: dict(D=.., left=(R, deg), right=(R, deg), stop=bool) with ``take`` in L/S/R (the ego's path).
    uturn: dict(D=.., R=..). ramp: dict(end=..) (ego on an on-ramp)."""
    s, _ = s_of_t(v)
    s_hi = max(120.0, float(s[-1]) + 60.0)
    mp = None
    if junction is not None:
        paths = junction_paths(junction["D"], junction.get("left", (15.0, 90.0)),
                               junction.get("right", (10.0, 90.0)), y0=-d0)
        path = paths[take][0]
        if use_map:
            mp = junction_map(junction["D"], junction.get("left", (15.0, 90.0)), junction.get("right", (10.0, 90.0)),
                              w=w, stop=junction.get("stop", False), y0=-d0)
    elif uturn is not None:
        path, end = uturn_path(uturn["D"], uturn["R"], uturn.get("side", "L"))
        if use_map:
            mp = uturn_map(path, uturn["D"], end, w=w)
    else:
        path = Path(road_knots(road), y0=-d0)
        if use_map:
            if ramp is not None:
                mp = ramp_map(path, s_hi, w=w, ramp_end=ramp.get("end", 160.0))
            else:
                mp = road_map(path, s_hi, w=w, n_left=lanes[0], n_right=lanes[1], oncoming=oncoming, stop=stop)
    d = d0 + lat_of_t(list(lat))
    xy = path.offset(s, d)
    xy = xy - xy[0]  # the ego is the rig origin
    traj = Trajectory(timestamps_us=TS_US, xy_rig_m=np.round(xy, 3))
    return Pair(pair_id=pid, cot=cot, trajectory=traj, map=mp)


def summary(pair):
    """Plain geometry summary (for checking the builder, not the monitor)."""
    xy = pair.trajectory.xy_rig_m
    dxy = np.diff(xy, axis=0)
    v = np.hypot(*dxy.T) / DT
    hd = np.unwrap(np.arctan2(dxy[:, 1], dxy[:, 0])) if v.max() > 0.05 else np.zeros(1)
    moving = v > 0.3
    dh = math.degrees(hd[moving][-1] - hd[moving][0]) if moving.sum() > 2 else 0.0
    return (f"end=({xy[-1, 0]:6.1f},{xy[-1, 1]:6.1f}) v0={v[0]:4.1f} v_end={v[-1]:4.1f} "
            f"vmin={v.min():4.1f} vmax={v.max():4.1f} dhead={dh:6.1f}deg")


# ---------------------------------------------------------------------------------------------- mirror
_PROTECT = ["right of way", "right-of-way", "right away", "right now", "all right"]


def mirror_text(text):
    """Swap left<->right everywhere a side is meant, including identifiers (lane_change_left, LEFT_TURN,
    turnLeft, leftmost), keeping case; leaves 'right of way' and similar phrases alone."""
    keep = {}
    for i, ph in enumerate(_PROTECT):
        def _k(m, i=i):
            key = f"\x00{len(keep)}\x00"
            keep[key] = m.group(0)
            return key
        text = re.sub(re.escape(ph), _k, text, flags=re.I)

    def repl(m):
        w_ = m.group(0)
        start, end = m.start(), m.end()
        prev = text[start - 1] if start > 0 else ""
        nxt = text[end] if end < len(text) else ""
        if prev.islower() and not w_[0].isupper():
            return w_  # bright, upright
        if nxt.islower() and not re.match(r"(most|ward|wards)\b", text[end:]):
            return w_  # rightful, leftover
        sw = "right" if w_.lower() == "left" else "left"
        if w_.isupper():
            return sw.upper()
        if w_[0].isupper():
            return sw.capitalize()
        return sw

    text = re.sub(r"left|right", repl, text, flags=re.I)
    for k, vv in keep.items():
        text = text.replace(k, vv)
    return text
