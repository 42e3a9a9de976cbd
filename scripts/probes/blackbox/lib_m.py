"""Geometry helpers for the black-box review ``cases_m.py`` (reviewer M).

Everything is in the ego rig frame at t0: +x forward, +y left, metres, 64 poses at 0.1 s.

A plan is built as ``path(s(t)) + d(t) * normal(s(t))``: a smooth reference path given by its curvature
as a function of arc length (straight roads, arcs, clothoid-entered 90-degree turns), a longitudinal speed
profile integrated to arc length, and a lateral offset profile (lane changes, nudges, drifts) in the
path's frame.  Lane maps are offsets of the same reference path, so the ego starts on its lane centre.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

N_POSES = 64
DT = 0.1
T = np.arange(N_POSES) * DT
TS_US = (np.arange(N_POSES) * 100_000).astype(np.int64)

# ----------------------------------------------------------------------------------------------- paths


class Path:
    """A planar path from a curvature function kappa(s), s in [s_min, s_max], through (0,0) heading +x at s=0."""

    def __init__(self, kappa: Callable[[np.ndarray], np.ndarray], s_min: float = -40.0, s_max: float = 320.0,
                 ds: float = 0.05):
        self.ds = ds
        s_pos = np.arange(0.0, s_max + ds, ds)
        s_neg = np.arange(0.0, s_min - ds, -ds)
        self.s = np.concatenate([s_neg[::-1], s_pos[1:]])
        k = np.asarray(kappa(self.s), dtype=float) * np.ones_like(self.s)
        self.k = k
        i0 = len(s_neg) - 1  # index of s = 0
        # integrate heading and position with the trapezoid rule, forward and backward from s = 0
        psi = np.zeros_like(self.s)
        dpsi = 0.5 * (k[1:] + k[:-1]) * np.diff(self.s)
        psi[i0 + 1:] = np.cumsum(dpsi[i0:])
        psi[:i0] = -np.cumsum(dpsi[:i0][::-1])[::-1]
        x = np.zeros_like(self.s)
        y = np.zeros_like(self.s)
        cx = 0.5 * (np.cos(psi[1:]) + np.cos(psi[:-1])) * np.diff(self.s)
        cy = 0.5 * (np.sin(psi[1:]) + np.sin(psi[:-1])) * np.diff(self.s)
        x[i0 + 1:] = np.cumsum(cx[i0:])
        y[i0 + 1:] = np.cumsum(cy[i0:])
        x[:i0] = -np.cumsum(cx[:i0][::-1])[::-1]
        y[:i0] = -np.cumsum(cy[:i0][::-1])[::-1]
        self.psi, self.x, self.y = psi, x, y

    def pose(self, s: np.ndarray | float, d: np.ndarray | float = 0.0) -> np.ndarray:
        s = np.atleast_1d(np.asarray(s, dtype=float))
        d = np.broadcast_to(np.asarray(d, dtype=float), s.shape)
        x = np.interp(s, self.s, self.x)
        y = np.interp(s, self.s, self.y)
        psi = np.interp(s, self.s, self.psi)
        return np.column_stack([x - d * np.sin(psi), y + d * np.cos(psi)])

    def heading(self, s: np.ndarray | float) -> np.ndarray:
        return np.interp(np.atleast_1d(s), self.s, self.psi)


def straight() -> Path:
    return Path(lambda s: np.zeros_like(s))


def arc(radius: float, side: str) -> Path:
    """Constant-curvature road; side 'left' curves left (+y)."""
    k = (1.0 if side == "left" else -1.0) / radius
    return Path(lambda s: np.full_like(s, k))


def curve_from(s_start: float, radius: float, side: str, ramp: float = 20.0) -> Path:
    """Straight, then a clothoid ramp into a constant-radius curve from s_start on."""
    k = (1.0 if side == "left" else -1.0) / radius
    return Path(lambda s: k * np.clip((s - s_start) / ramp, 0.0, 1.0))


def turn(s_entry: float, radius: float, side: str, angle_deg: float = 90.0, ramp: float = 4.0) -> Path:
    """Straight approach, clothoid-in / arc / clothoid-out turn of angle_deg starting at s_entry."""
    k = (1.0 if side == "left" else -1.0) / radius
    theta = math.radians(angle_deg)
    hold = theta * radius - ramp
    assert hold > 0, "turn too tight for the ramp"
    s1, s2, s3, s4 = s_entry, s_entry + ramp, s_entry + ramp + hold, s_entry + 2 * ramp + hold

    def kappa(s):
        out = np.zeros_like(s)
        up = (s >= s1) & (s < s2)
        out[up] = (s[up] - s1) / ramp
        out[(s >= s2) & (s < s3)] = 1.0
        dn = (s >= s3) & (s < s4)
        out[dn] = 1.0 - (s[dn] - s3) / ramp
        return out * k

    p = Path(kappa)
    p.turn_span = (s1, s4)
    return p


def turn_length(radius: float, angle_deg: float = 90.0, ramp: float = 4.0) -> float:
    return math.radians(angle_deg) * radius + ramp


# ----------------------------------------------------------------------------------------------- speed


def speed_profile(v0: float, phases: Sequence[tuple[float, float, float]], smooth_s: float = 0.5,
                  fine_dt: float = 0.01) -> tuple[np.ndarray, np.ndarray]:
    """Speed and arc length at the 64 pose times.

    ``phases`` are (t_start, target_speed, |accel|): from t_start on, move the speed toward target at that
    rate.  The commanded speed is smoothed with a centred moving average (finite jerk), then integrated.
    """
    tf = np.arange(0.0, (N_POSES - 1) * DT + 1.0, fine_dt)
    v = np.empty_like(tf)
    cur = v0
    ph = sorted(phases)
    for i, t in enumerate(tf):
        act = None
        for p in ph:
            if p[0] <= t + 1e-9:
                act = p
        if act is not None:
            _, target, a = act
            cur = cur + float(np.clip(target - cur, -a * fine_dt, a * fine_dt))
        v[i] = max(cur, 0.0)
    w = max(1, int(round(smooth_s / fine_dt)))
    if w > 1:
        pad = np.concatenate([np.full(w, v[0]), v, np.full(w, v[-1])])
        ker = np.ones(w) / w
        v = np.convolve(pad, ker, mode="same")[w:-w]
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * fine_dt)])
    return np.interp(T, tf, v), np.interp(T, tf, s)


def const(v: float):
    return speed_profile(v, [])


def change_speed(v0: float, v1: float, a: float, t_start: float = 0.0):
    return speed_profile(v0, [(t_start, v1, a)])


def stop_at(v0: float, dist: float, t_start: float = 0.3):
    """Brake from v0 so as to stop at ``dist`` metres (found by bisection on the deceleration)."""
    lo, hi = 0.05, 9.0
    for _ in range(60):
        a = 0.5 * (lo + hi)
        _, s = speed_profile(v0, [(t_start, 0.0, a)])
        # s at the horizon end; the stop must fall inside the horizon for this to be the stopping point
        if s[-1] > dist:
            lo = a
        else:
            hi = a
    return speed_profile(v0, [(t_start, 0.0, hi)])


def stop_wait_go(v0: float, dist: float, t_go: float, v_go: float, a_go: float):
    """Stop at ``dist`` then pull away at t_go."""
    lo, hi = 0.05, 9.0
    for _ in range(60):
        a = 0.5 * (lo + hi)
        _, s = speed_profile(v0, [(0.2, 0.0, a)])
        if s[-1] > dist:
            lo = a
        else:
            hi = a
    return speed_profile(v0, [(0.2, 0.0, hi), (t_go, v_go, a_go)])


def stationary():
    return np.zeros(N_POSES), np.zeros(N_POSES)


# ----------------------------------------------------------------------------------------------- lateral


def smoothstep5(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u ** 2)


def lat_zero(t: np.ndarray = T) -> np.ndarray:
    return np.zeros_like(t)


def lat_lc(amp: float, t0: float, dur: float, t: np.ndarray = T) -> np.ndarray:
    """Lane change (quintic) of ``amp`` metres (left +), starting t0, lasting dur."""
    return amp * smoothstep5((t - t0) / dur)


def lat_nudge(amp: float, t0: float, rise: float, hold: float | None, fall: float | None = None,
              t: np.ndarray = T) -> np.ndarray:
    """Rise to ``amp`` over ``rise`` s from t0, hold for ``hold`` s, return over ``fall`` s (None: no return)."""
    up = amp * smoothstep5((t - t0) / rise)
    if hold is None:
        return up
    t_back = t0 + rise + hold
    fall = fall if fall is not None else rise
    return up - amp * smoothstep5((t - t_back) / fall)


def lat_weave(amp: float, period: float, t: np.ndarray = T) -> np.ndarray:
    return amp * np.sin(2 * math.pi * t / period) * smoothstep5(t / 1.0)


# ----------------------------------------------------------------------------------------------- plans


@dataclass
class Plan:
    xy: np.ndarray
    map: MapData | None
    desc: str
    d: np.ndarray  # lateral offset in the generating path's frame (start-lane centre)
    v_cmd: np.ndarray
    evasive: bool = False
    extra: dict = field(default_factory=dict)


def make_plan(path: Path, speed: tuple[np.ndarray, np.ndarray], d: np.ndarray | None = None,
              mp: MapData | None = None, desc: str = "", evasive: bool = False) -> Plan:
    v, s = speed
    d = lat_zero() if d is None else d
    xy = path.pose(s, d)
    xy = xy - xy[0]
    return Plan(xy=xy, map=mp, desc=desc, d=d, v_cmd=v, evasive=evasive)


def to_pair(pair_id: str, cot: str, plan: Plan) -> Pair:
    return Pair(pair_id=pair_id, cot=cot, trajectory=Trajectory(timestamps_us=TS_US, xy_rig_m=plan.xy),
                map=plan.map)


# ----------------------------------------------------------------------------------------------- maps


def _lane(path: Path, lid: str, off: float, w: float, s0: float, s1: float, step: float = 1.0,
          succ: tuple[str, ...] = (), pred: tuple[str, ...] = (), left: str | None = None,
          right: str | None = None) -> Lane:
    s = np.arange(s0, s1 + 1e-9, step)
    return Lane(id=lid, center=path.pose(s, off), left_edge=path.pose(s, off + w / 2),
                right_edge=path.pose(s, off - w / 2), successors=succ, predecessors=pred,
                left_neighbor=left, right_neighbor=right)


def road_map(path: Path, w: float = 3.5, n_left: int = 1, n_right: int = 1, s0: float = -30.0,
             s1: float = 220.0, split: float = 70.0, step: float = 1.0,
             stop_at_s: float | None = None) -> MapData:
    """Same-direction multi-lane road along ``path``; lane k (k>0 left of ego) is offset k*w.

    Each lane is split in two segments at ``split`` with successor / predecessor links.
    """
    lanes = []
    ks = list(range(-n_right, n_left + 1))

    def name(k, seg):
        return f"{'E' if k == 0 else ('L' if k > 0 else 'R')}{abs(k) if k else ''}-{seg}"

    for k in ks:
        for seg, (a, b) in enumerate([(s0, split), (split, s1)]):
            left = name(k + 1, seg) if k + 1 in ks else None
            right = name(k - 1, seg) if k - 1 in ks else None
            succ = (name(k, 1),) if seg == 0 else ()
            pred = (name(k, 0),) if seg == 1 else ()
            lanes.append(_lane(path, name(k, seg), k * w, w, a, b, step, succ, pred, left, right))
    edges = (path.pose(np.arange(s0, s1, 2.0), (n_left + 0.5) * w),
             path.pose(np.arange(s0, s1, 2.0), -(n_right + 0.5) * w))
    stops = ()
    if stop_at_s is not None:
        stops = (path.pose(np.array([stop_at_s, stop_at_s]), np.array([-w / 2, w / 2])),)
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=edges, stop_lines=stops)


def intersection_map(s_entry: float, w: float = 3.5, r_left: float = 15.0, r_right: float = 10.0,
                     stop_line: bool = True, step: float = 1.0) -> MapData:
    """Single approach lane ending at s_entry with left / straight / right connectors and exits."""
    ps = straight()
    pl = turn(s_entry, r_left, "left")
    pr = turn(s_entry, r_right, "right")
    conn_len_l = turn_length(r_left)
    conn_len_r = turn_length(r_right)
    conn_len_s = 22.0
    lanes = [
        _lane(ps, "A", 0.0, w, -30.0, s_entry, step, succ=("CL", "CS", "CR")),
        _lane(pl, "CL", 0.0, w, s_entry, s_entry + conn_len_l, step, succ=("XL",), pred=("A",)),
        _lane(ps, "CS", 0.0, w, s_entry, s_entry + conn_len_s, step, succ=("XS",), pred=("A",)),
        _lane(pr, "CR", 0.0, w, s_entry, s_entry + conn_len_r, step, succ=("XR",), pred=("A",)),
        _lane(pl, "XL", 0.0, w, s_entry + conn_len_l, s_entry + conn_len_l + 60, step, pred=("CL",)),
        _lane(ps, "XS", 0.0, w, s_entry + conn_len_s, s_entry + conn_len_s + 120, step, pred=("CS",)),
        _lane(pr, "XR", 0.0, w, s_entry + conn_len_r, s_entry + conn_len_r + 60, step, pred=("CR",)),
        # left neighbour on the approach, straight only
        _lane(ps, "A2", w, w, -30.0, s_entry, step, succ=("CS2",), right=None),
        _lane(ps, "CS2", w, w, s_entry, s_entry + conn_len_s, step, succ=("XS2",), pred=("A2",)),
        _lane(ps, "XS2", w, w, s_entry + conn_len_s, s_entry + conn_len_s + 120, step, pred=("CS2",)),
    ]
    lanes[0] = lanes[0].model_copy(update={"left_neighbor": "A2"})
    lanes[7] = lanes[7].model_copy(update={"right_neighbor": "A"})
    stops = (np.array([[s_entry, -w / 2], [s_entry, 1.5 * w]]),) if stop_line else ()
    edges = (ps.pose(np.arange(-30.0, s_entry, 2.0), 1.5 * w + 0.5 * w),
             ps.pose(np.arange(-30.0, s_entry, 2.0), -w / 2))
    return MapData(frame="rig", lanes=tuple(lanes), road_edges=edges, stop_lines=stops)


# ----------------------------------------------------------------------------------------------- summary


def summarise(plan: Plan) -> dict:
    xy = plan.xy
    vel = np.gradient(xy, DT, axis=0)
    acc = np.gradient(vel, DT, axis=0)
    sp = np.hypot(vel[:, 0], vel[:, 1])
    safe = np.where(sp > 0.3, sp, np.inf)
    a_lat = (vel[:, 0] * acc[:, 1] - vel[:, 1] * acc[:, 0]) / safe
    a_lon = (vel[:, 0] * acc[:, 0] + vel[:, 1] * acc[:, 1]) / np.where(sp > 0.3, sp, 1.0)
    a_lon = np.where(sp > 0.3, a_lon, np.gradient(sp, DT))
    seg = np.diff(xy, axis=0)
    moving = np.hypot(seg[:, 0], seg[:, 1]) > 0.02
    if moving.any():
        hd = np.unwrap(np.arctan2(seg[moving, 1], seg[moving, 0]))
        dh = math.degrees(hd[-1] - hd[0])
    else:
        dh = 0.0
    i = int(np.argmax(np.abs(plan.d)))
    return {
        "d_peak": float(plan.d[i]), "d_final": float(plan.d[-1]), "y_final": float(xy[-1, 1]),
        "x_final": float(xy[-1, 0]), "dheading_deg": dh,
        "v0": float(plan.v_cmd[0]), "v_end": float(plan.v_cmd[-1]), "v_min": float(plan.v_cmd.min()),
        "v_max": float(plan.v_cmd.max()),
        "alat_peak": float(np.max(np.abs(a_lat[2:-2]))) if len(a_lat) > 4 else 0.0,
        "alon_min": float(a_lon[2:-2].min()), "alon_max": float(a_lon[2:-2].max()),
    }
