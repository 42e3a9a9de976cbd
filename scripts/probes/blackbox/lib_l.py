"""Geometry helpers for black-box review L (evasive, aborted and low-speed maneuvers).

Plans are made by integrating a speed profile (signed: negative is reversing) on a 0.01 s grid along a
smooth path, then sampled at 0.1 s (65 poses, 0..6.4 s). Two kinds of path:

* ``lateral_plan``: a path y(x) over a straight road (x forward, y left); the speed is the speed along the
  path (the pose at time t lies at arc length s(t) = integral of v dt), so lateral moves do not inflate
  the path speed. Reversing moves back along the same line.
* ``bicycle_plan``: a kinematic bicycle, heading rate = curvature * signed speed. Used for turns,
  U-turns, three-point turns and reversing on a curve.

Maps are rig-frame ``MapData`` (lane centres every 1 m, edges at +-width/2).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from cotmon.schema import Lane, MapData, Trajectory

FINE = 0.01
T_END = 6.4
TF = np.round(np.arange(0, int(round(T_END / FINE)) + 1) * FINE, 4)  # 641 samples
N_POSES = 65
STEP = int(round(0.1 / FINE))


# ---------------------------------------------------------------- speed profiles (fine grid)

def v_const(v: float) -> np.ndarray:
    return np.full_like(TF, float(v))


def v_accel(v0: float, segs, ramp: float = 0.4, floor: float | None = 0.0, ceil: float | None = None):
    """Speed from piecewise-constant accelerations ``segs`` = [(t_from, t_to, a)], jerk-limited by a moving
    average of ``ramp`` seconds. With ``floor`` the speed does not drop below it (a stop holds)."""
    a = np.zeros_like(TF)
    for ta, tb, acc in segs:
        a[(TF >= ta - 1e-9) & (TF < tb - 1e-9)] += acc  # noqa: SIM300
    k = max(1, int(round(ramp / FINE)))
    if k > 1:
        pad = np.concatenate([np.zeros(k), a, np.full(k, a[-1])])
        a = np.convolve(pad, np.ones(k) / k, mode="same")[k:-k]
    v = np.empty_like(TF)
    v[0] = v0
    for i in range(1, len(TF)):
        nv = v[i - 1] + a[i] * FINE
        if floor is not None and v[i - 1] >= floor and nv < floor:
            nv = floor
        if ceil is not None and nv > ceil:
            nv = ceil
        v[i] = nv
    return v


def v_knots(*knots) -> np.ndarray:
    """Speed through knots (t, v) with smoothstep blends between them; constant outside."""
    ts = [k[0] for k in knots]
    vs = [k[1] for k in knots]
    v = np.full_like(TF, float(vs[0]))
    for (t0, v0), (t1, v1) in zip(zip(ts, vs, strict=True), zip(ts[1:], vs[1:], strict=True), strict=False):
        m = (TF >= t0) & (TF <= t1)  # noqa: SIM300
        u = (TF[m] - t0) / (t1 - t0)
        v[m] = v0 + (v1 - v0) * (3 * u**2 - 2 * u**3)
    v[TF > ts[-1]] = vs[-1]  # noqa: SIM300
    return v


def dist(v: np.ndarray) -> np.ndarray:
    """Signed distance travelled (trapezoid)."""
    d = np.zeros_like(v)
    d[1:] = np.cumsum(0.5 * (v[1:] + v[:-1]) * FINE)
    return d


# ---------------------------------------------------------------- lateral shapes y(x)

def step(x0: float, length: float, dy: float):
    """Raised-cosine lateral step of dy over [x0, x0+length]."""
    def f(x):
        u = np.clip((x - x0) / length, 0.0, 1.0)
        return dy * (1 - np.cos(math.pi * u)) / 2
    return f


def bump(x0: float, length: float, amp: float):
    """Raised-cosine out-and-back of peak amp over [x0, x0+length]."""
    def f(x):
        u = np.clip((x - x0) / length, 0.0, 1.0)
        return amp * (1 - np.cos(2 * math.pi * u)) / 2
    return f


def add(*fs):
    return lambda x: sum(f(x) for f in fs)


ZERO = lambda x: np.zeros_like(x)  # noqa: E731


# ---------------------------------------------------------------- curvature profiles

def trapz_profile(s: np.ndarray, segs) -> np.ndarray:
    """Sum of trapezoids: segs = [(s0, s1, value, ramp)] rising over [s0, s0+ramp], falling over
    [s1-ramp, s1]."""
    out = np.zeros_like(s)
    for s0, s1, val, r in segs:
        up = np.clip((s - s0) / r, 0, 1) if r > 0 else (s >= s0).astype(float)
        dn = np.clip((s1 - s) / r, 0, 1) if r > 0 else (s <= s1).astype(float)
        out += val * np.minimum(up, dn)
    return out


def turn_seg(s0: float, angle_deg: float, radius: float, ramp: float = 2.0, left: bool = True):
    """Curvature trapezoid (by distance) that turns angle_deg on radius with linear ramps."""
    k = 1.0 / radius
    s1 = s0 + math.radians(angle_deg) / k + ramp
    return (s0, s1, k if left else -k, ramp)


# ---------------------------------------------------------------- plans

@dataclass
class Plan:
    xy: np.ndarray          # (65, 2)
    heading_deg: np.ndarray  # (65,) vehicle heading
    v: np.ndarray           # (65,) signed speed
    alat_peak: float
    along_peak: float
    path_m: float
    note: str = ""
    meta: dict = field(default_factory=dict)

    def trajectory(self) -> Trajectory:
        ts = [i * 100_000 for i in range(len(self.xy))]
        return Trajectory(timestamps_us=ts, xy_rig_m=self.xy.tolist())

    def mirrored(self, note: str | None = None) -> Plan:
        xy = self.xy.copy()
        xy[:, 1] *= -1
        return Plan(xy, -self.heading_deg, self.v.copy(), self.alat_peak, self.along_peak, self.path_m,
                    note or (self.note + " [mirrored]"), dict(self.meta))

    def summary(self) -> str:
        y = self.xy[:, 1]
        sp = np.abs(self.v)
        return (f"path {self.path_m:6.1f} m  x_end {self.xy[-1, 0]:7.1f}  y: max {y.max():+5.2f} min {y.min():+5.2f} "
                f"end {y[-1]:+5.2f}  hdg end {self.heading_deg[-1]:+6.1f} (max|{np.abs(self.heading_deg).max():5.1f}|)  "
                f"v start {self.v[0]:+5.1f} min {self.v.min():+5.1f} max {self.v.max():+5.1f} end {self.v[-1]:+5.1f}  "
                f"|a_long| {self.along_peak:4.1f}  |a_lat| {self.alat_peak:4.2f}"
                + ("  stands" if sp[-1] < 0.05 else ""))


def _finish(x, y, hdg, v, alat, note) -> Plan:
    idx = np.arange(0, len(TF), STEP)
    along = np.abs(np.gradient(v, FINE))
    # the 0.1 s average of the acceleration (the jerk limit makes the raw peak the same)
    along_s = np.convolve(along, np.ones(10) / 10, mode="same")
    path = float(np.sum(np.hypot(np.diff(x), np.diff(y))))
    xy = np.column_stack([x[idx], y[idx]])
    xy -= xy[0]
    return Plan(xy, np.degrees(hdg[idx]), v[idx], float(np.max(np.abs(alat))), float(along_s.max()), path, note)


def lateral_plan(v: np.ndarray, yfun=ZERO, note: str = "") -> Plan:
    xs = np.arange(-300.0, 600.0, 0.02)
    ys = yfun(xs)
    ds = np.hypot(np.diff(xs), np.diff(ys))
    s = np.concatenate([[0.0], np.cumsum(ds)])
    s -= np.interp(0.0, xs, s)
    d = dist(v)
    x = np.interp(d, s, xs)
    y = np.interp(d, s, ys)
    dy = np.gradient(ys, xs)
    ddy = np.gradient(dy, xs)
    kap_s = ddy / (1 + dy**2) ** 1.5
    kap = np.interp(d, s, kap_s)
    hdg = np.arctan(np.interp(d, s, dy))
    return _finish(x, y, hdg, v, kap * v**2, note)


def bicycle_plan(v: np.ndarray, kfun, note: str = "") -> Plan:
    """kfun(t, d_abs) -> curvature array (1/m, + left) on the fine grid."""
    d_abs = np.zeros_like(v)
    d_abs[1:] = np.cumsum(0.5 * (np.abs(v[1:]) + np.abs(v[:-1])) * FINE)
    k = kfun(TF, d_abs)
    hdg = np.zeros_like(v)
    hdg[1:] = np.cumsum(0.5 * (k[1:] * v[1:] + k[:-1] * v[:-1]) * FINE)
    vx = v * np.cos(hdg)
    vy = v * np.sin(hdg)
    x = np.zeros_like(v)
    y = np.zeros_like(v)
    x[1:] = np.cumsum(0.5 * (vx[1:] + vx[:-1]) * FINE)
    y[1:] = np.cumsum(0.5 * (vy[1:] + vy[:-1]) * FINE)
    p = _finish(x, y, hdg, v, k * v**2, note)
    p.meta["fine"] = (x, y, hdg)
    return p


# ---------------------------------------------------------------- maps (rig frame)

def _lane(lid: str, pts: np.ndarray, width: float, succ=None, pred=None) -> Lane:
    pts = np.asarray(pts, dtype=float)
    t = np.gradient(pts, axis=0)
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    n = np.column_stack([-t[:, 1], t[:, 0]])
    return Lane(id=lid, center=pts.tolist(), left_edge=(pts + n * width / 2).tolist(),
                right_edge=(pts - n * width / 2).tolist(),
                successors=None if succ is None else tuple(succ),
                predecessors=None if pred is None else tuple(pred))


def _line(x0, x1, y, step_m=1.0):
    n = int(round(abs(x1 - x0) / step_m)) + 1
    xs = np.linspace(x0, x1, n)
    return np.column_stack([xs, np.full(n, y)])


def straight_road(width: float = 3.6, left: int = 1, right: int = 0, opposite: int = 0, ego_y: float = 0.0,
                  x0: float = -60.0, x1: float = 320.0, step_m: float = 1.0, shoulder_m: float | None = None
                  ) -> MapData:
    """Same-direction lanes right..left of the ego lane (centre at ego_y), then ``opposite`` lanes beyond
    the leftmost one running the other way. With shoulder_m a road edge is drawn that far right of the
    rightmost lane's edge."""
    lanes = []
    for k in range(-right, left + 1):
        lid = "E" if k == 0 else (f"L{k}" if k > 0 else f"R{-k}")
        lanes.append(_lane(lid, _line(x0, x1, ego_y + k * width, step_m), width))
    for j in range(opposite):
        y = ego_y + (left + 1 + j) * width
        lanes.append(_lane(f"O{j + 1}", _line(x1, x0, y, step_m), width))
    edges = []
    y_right = ego_y - (right + 0.5) * width
    if shoulder_m is not None:
        edges.append(np.array(_line(x0, x1, y_right - shoulder_m, 2.0)))
    y_left = ego_y + (left + opposite + 0.5) * width
    edges.append(np.array(_line(x0, x1, y_left, 2.0)))
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=tuple(edges))


def _arc(cx, cy, r, a0, a1, step_m=0.5):
    n = max(3, int(round(abs(a1 - a0) * r / step_m)) + 1)
    a = np.linspace(a0, a1, n)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


def intersection(stop_x: float = 4.0, width: float = 3.5, r_right: float = 7.75) -> MapData:
    """Four-way junction, one lane each way, right-hand traffic. Ego approaches along +x on lane A (centre
    y = 0) with a stop line at stop_x. The cross road runs along y; its centreline is at xc."""
    w = width
    xc = stop_x + r_right + w / 2
    r_left = xc + w / 2 - stop_x
    far = 2 * xc - stop_x  # where the straight connector ends
    lanes = [
        _lane("A", _line(-80, stop_x, 0.0), w, succ=("JS", "JL", "JR"), pred=()),
        _lane("JS", _line(stop_x, far, 0.0, 0.5), w, succ=("D",), pred=("A",)),
        _lane("D", _line(far, far + 120, 0.0), w, succ=(), pred=("JS",)),
        _lane("JR", _arc(stop_x, -r_right, r_right, math.pi / 2, 0.0), w, succ=("CS2",), pred=("A",)),
        _lane("JL", _arc(stop_x, r_left, r_left, -math.pi / 2, 0.0), w, succ=("CN2",), pred=("A",)),
        # approach road, other direction (not used by the ego)
        _lane("AO", _line(stop_x, -80, w), w, succ=(), pred=()),
        _lane("DO", _line(far + 120, far, w), w, succ=(), pred=()),
        # cross road: southbound (-y) at xc - w/2, northbound (+y) at xc + w/2, cut where turns join
        _lane("CS1", np.column_stack([np.full(81, xc - w / 2), np.linspace(80, -r_right, 81)]), w,
              succ=("CS2",), pred=()),
        _lane("CS2", np.column_stack([np.full(81, xc - w / 2), np.linspace(-r_right, -100, 81)]), w,
              succ=(), pred=("CS1", "JR")),
        _lane("CN1", np.column_stack([np.full(81, xc + w / 2), np.linspace(-80, r_left, 81)]), w,
              succ=("CN2",), pred=()),
        _lane("CN2", np.column_stack([np.full(81, xc + w / 2), np.linspace(r_left, 100, 81)]), w,
              succ=(), pred=("CN1", "JL")),
    ]
    stop = np.array([[stop_x, -w / 2], [stop_x, w / 2]])
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=(stop,))


def narrow_street(width: float = 3.2) -> MapData:
    """Two-lane two-way street: ego lane +x at y=0, the other lane -x at y=width."""
    lanes = (_lane("E", _line(-60, 200, 0.0), width), _lane("O", _line(200, -60, width), width))
    edges = (np.array(_line(-60, 200, -width / 2, 2.0)), np.array(_line(-60, 200, 1.5 * width, 2.0)))
    return MapData(frame="rig", lanes=lanes, road_edges=edges)


def uturn_road(turn_x: float, radius: float = 6.0, width: float = 3.5, ramp: float = 2.0) -> MapData:
    """Divided road: ego lane +x at y=0 (a right lane at -width), two oncoming lanes on the far side of a
    median. A U-turn connector leaves the ego lane at turn_x along an ideal left U-turn of ``radius``
    (curvature ramps of ``ramp`` m); the outer oncoming lane runs where the connector ends."""
    ideal = bicycle_plan(v_const(8.0), lambda t, d: trapz_profile(d, [turn_seg(turn_x, 180, radius, ramp)]))
    x, y, _hdg = ideal.meta["fine"]
    d_end = turn_seg(turn_x, 180, radius, ramp)[1]
    d = np.arange(len(x)) * FINE * 8.0
    m = (d >= turn_x) & (d <= d_end)
    conn = np.column_stack([x[m], y[m]])
    keep = [conn[0]]
    for p in conn[1:]:
        if np.hypot(*(p - keep[-1])) >= 0.5:
            keep.append(p)
    if np.hypot(*(conn[-1] - keep[-1])) > 0.05:
        keep.append(conn[-1])
    conn = np.array(keep)
    end = conn[-1]
    end_y = float(end[1])
    lanes = (
        _lane("E1", _line(-80, turn_x, 0.0), width, succ=("E2", "U"), pred=()),
        _lane("E2", _line(turn_x, 250, 0.0), width, succ=(), pred=("E1",)),
        _lane("R", _line(-80, 250, -width), width, succ=(), pred=()),
        _lane("U", conn, width, succ=("OF",), pred=("E1",)),
        _lane("OF", _line(float(end[0]), -80, end_y), width, succ=(), pred=("U", "OF0")),
        _lane("OF0", _line(250, float(end[0]), end_y), width, succ=("OF",), pred=()),
        _lane("ON", _line(250, -80, end_y - width), width, succ=(), pred=()),
    )
    return MapData(frame="rig", lanes=lanes)


def parking_aisle(width: float = 3.0) -> MapData:
    """Two-way parking-lot aisle: +x lane at y=0, -x lane at y=width (spaces either side are unmapped)."""
    lanes = (_lane("A", _line(-40, 120, 0.0), width), _lane("AO", _line(120, -40, width), width))
    return MapData(frame="rig", lanes=lanes)


def aisle_behind(width: float = 3.0) -> MapData:
    """A two-way aisle behind an ego parked nose-in (facing +x): lanes run along y behind it, the far one
    toward -y at x = -(1.8 + 1.5 width), the near one toward +y at x = -(1.8 + 0.5 width)."""
    xf = -(1.8 + 1.5 * width)
    xn = -(1.8 + 0.5 * width)
    ys = np.linspace(60, -60, 121)
    lanes = (_lane("AF", np.column_stack([np.full_like(ys, xf), ys]), width),
             _lane("AN", np.column_stack([np.full_like(ys, xn), ys[::-1]]), width))
    return MapData(frame="rig", lanes=lanes)


# ---------------------------------------------------------------- text

_SWAP = {"left": "right", "right": "left", "leftward": "rightward", "rightward": "leftward",
         "leftwards": "rightwards", "rightwards": "leftwards"}


def mirror_text(cot: str) -> str:
    def rep(m):
        w = m.group(0)
        r = _SWAP[w.lower()]
        return r.capitalize() if w[0].isupper() else r
    return re.sub(r"\b(leftwards|rightwards|leftward|rightward|left|right)\b", rep, cot, flags=re.IGNORECASE)
