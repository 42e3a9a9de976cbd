"""Helpers for review K (black-box robustness of the structured monitor to trajectory artefacts).

Geometry only: speed profiles, lateral-offset profiles, road curvature profiles, plans sampled at any set
of times, lane maps in the rig frame, world-frame twins, and the perturbations (noise, wobble, stationary
jitter, resampling, offsets). Nothing here reads cotmon internals; pairs are built from cotmon.schema.
"""

from __future__ import annotations

import math
import zlib

import numpy as np

from cotmon.schema import Lane, MapData, Pair, Trajectory

LANE_W = 3.5


# ----------------------------------------------------------------------------------------- profiles


def smooth5(u):
    """Quintic min-jerk step 0 -> 1 on u in [0, 1]."""
    u = np.clip(u, 0.0, 1.0)
    return u**3 * (10 - 15 * u + 6 * u**2)


def v_const(v):
    return lambda t: np.full_like(np.asarray(t, float), float(v))


def v_ramp(v0, v1, t0, t1):
    """Smooth speed change v0 -> v1 between t0 and t1."""
    return lambda t: v0 + (v1 - v0) * smooth5((np.asarray(t, float) - t0) / (t1 - t0))


def v_stop(v0, a, tb):
    """Constant deceleration a from tb until standstill, then stand."""
    return lambda t: np.maximum(0.0, v0 - a * np.clip(np.asarray(t, float) - tb, 0.0, None))


def v_go(t_rest, a, vmax):
    """Stand until t_rest, then accelerate at a up to vmax."""
    return lambda t: np.clip(a * (np.asarray(t, float) - t_rest), 0.0, vmax)


def v_zero():
    return lambda t: np.zeros_like(np.asarray(t, float))


def stop_time(v0, a, tb):
    return tb + v0 / a


def d_zero():
    return lambda t: np.zeros_like(np.asarray(t, float))


def d_lc(side, width, t0, dur):
    """Lane change: min-jerk lateral move of `width` to `side` (+1 left, -1 right)."""
    return lambda t: side * width * smooth5((np.asarray(t, float) - t0) / dur)


def d_nudge(side, amp, t0, rise, hold=None, fall=None):
    """Nudge: rise to `amp` over `rise` s from t0; held to the horizon if hold is None, else back over `fall`."""

    def f(t):
        t = np.asarray(t, float)
        up = smooth5((t - t0) / rise)
        if hold is None:
            return side * amp * up
        t_back = t0 + rise + hold
        down = smooth5((t - t_back) / fall)
        return side * amp * (up - down)

    return f


def d_wobble(amp, period, ramp_s=1.0):
    """Low-frequency weave +-amp with the given period, faded in over ramp_s (so it starts along rig x)."""
    return lambda t: amp * np.sin(2 * np.pi * np.asarray(t, float) / period) * smooth5(
        np.asarray(t, float) / ramp_s
    )


def d_sum(*fs):
    return lambda t: sum(f(t) for f in fs)


def k_straight():
    return lambda s: np.zeros_like(np.asarray(s, float))


def k_curve(radius, side):
    return lambda s: np.full_like(np.asarray(s, float), side / radius)


def k_turn(side, radius, approach):
    """Straight approach, 90 deg arc of `radius` to `side`, straight exit."""
    arc = math.pi / 2 * radius

    def f(s):
        s = np.asarray(s, float)
        return np.where((s >= approach) & (s < approach + arc), side / radius, 0.0)

    return f


# ------------------------------------------------------------------------------------ reference curve


def _cumtrapz(y, x):
    out = np.zeros_like(y)
    out[1:] = np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(x))
    return out


def centerline(kfun, s_min, s_max, ds=0.05):
    """Arc-length parameterised curve with curvature kfun(s), pose (0, 0, 0) at s = 0."""
    back = -np.arange(ds, -s_min + ds, ds)[::-1] if s_min < 0 else np.zeros(0)
    S = np.concatenate([back, np.arange(0.0, s_max + ds, ds)])
    i0 = len(back)
    th = _cumtrapz(kfun(S), S)
    th -= th[i0]
    X = _cumtrapz(np.cos(th), S)
    Y = _cumtrapz(np.sin(th), S)
    X -= X[i0]
    Y -= Y[i0]
    return S, X, Y, th


# -------------------------------------------------------------------------------------------- times


def times_s(rate=10.0, n=None, horizon=6.4):
    """Nominal sample times from 0: n poses at 1/rate (default: horizon * rate poses, 64 at 10 Hz)."""
    if n is None:
        n = int(round(horizon * rate))
    return np.arange(n) / rate


def jitter_times(t, jit_s, seed):
    rng = np.random.default_rng(seed)
    out = t + rng.uniform(-jit_s, jit_s, size=len(t))
    out[0] = t[0]
    return out


def to_us(t, t0_us=0):
    return np.round(np.asarray(t) * 1e6).astype(np.int64) + np.int64(t0_us)


# --------------------------------------------------------------------------------------------- plans


def plan_xy(v, k=None, d=None, t=None):
    """Plan positions at times t: progress from speed v(t), along the road curve k(s), offset d(t) (+ left)."""
    t = np.asarray(t, float)
    k = k or k_straight()
    tf = np.arange(0.0, t.max() + 0.002, 0.001)
    sf = _cumtrapz(v(tf), tf)
    s = np.interp(t, tf, sf)
    S, X, Y, TH = centerline(k, -1.0, float(s.max()) + 2.0)
    x, y, th = np.interp(s, S, X), np.interp(s, S, Y), np.interp(s, S, TH)
    dd = d(t) if d is not None else np.zeros_like(t)
    return np.column_stack([x - dd * np.sin(th), y + dd * np.cos(th)])


def rotate(xy, deg):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    xy = np.asarray(xy, float)
    return np.column_stack([c * xy[:, 0] - s * xy[:, 1], s * xy[:, 0] + c * xy[:, 1]])


def seed_of(text):
    return zlib.crc32(text.encode())


def add_white(xy, sigma, seed, mask=None, keep_first=True):
    rng = np.random.default_rng(seed)
    noise = rng.normal(0.0, sigma, size=xy.shape)
    if mask is not None:
        noise[~mask] = 0.0
    if keep_first:
        noise[0] = 0.0
    return xy + noise


def add_uniform(xy, amp, seed, mask=None, keep_first=True):
    rng = np.random.default_rng(seed)
    noise = rng.uniform(-amp, amp, size=xy.shape)
    if mask is not None:
        noise[~mask] = 0.0
    if keep_first:
        noise[0] = 0.0
    return xy + noise


def wander(t, amp, seed, periods=(3.1, 4.7, 6.3)):
    """Slow 2-D wander, zero at t = 0, max |component| = amp, peak speed of order 2*pi*amp/3 s."""
    rng = np.random.default_rng(seed)
    t = np.asarray(t, float)
    out = np.zeros((len(t), 2))
    for axis in range(2):
        w = np.zeros_like(t)
        for p in periods:
            ph = rng.uniform(0, 2 * np.pi)
            w += np.sin(2 * np.pi * t / p + ph) - np.sin(ph)
        m = np.abs(w).max()
        out[:, axis] = amp * w / m if m > 0 else 0.0
    return out


def insert_pose(t, xy, i, dt_s, dxy=(0.0, 0.0)):
    """Insert a copy of pose i (moved by dxy) at t[i] + dt_s."""
    t2 = np.insert(t, i + 1, t[i] + dt_s)
    xy2 = np.insert(xy, i + 1, xy[i] + np.asarray(dxy), axis=0)
    return t2, xy2


# ---------------------------------------------------------------------------------------------- maps


def _offset_poly(kfun, offset, s_min, s_max, ds=1.0):
    S, X, Y, TH = centerline(kfun, s_min, s_max, ds=0.05)
    Sg = np.arange(s_min, s_max + 1e-9, ds)
    x, y, th = np.interp(Sg, S, X), np.interp(Sg, S, Y), np.interp(Sg, S, TH)
    return np.column_stack([x - offset * np.sin(th), y + offset * np.cos(th)])


def _lane(lid, kfun, off, s0, s1, width=LANE_W, **topo):
    return Lane(
        id=lid,
        center=_offset_poly(kfun, off, s0, s1),
        left_edge=_offset_poly(kfun, off + width / 2, s0, s1),
        right_edge=_offset_poly(kfun, off - width / 2, s0, s1),
        **topo,
    )


def road_lanes(kfun, s_max, width=LANE_W, s_min=-60.0):
    """Three parallel lanes (ego, left, right) along the road curve kfun, ego lane centred on y = 0."""
    return (
        _lane("ego", kfun, 0.0, s_min, s_max, width, left_neighbor="left", right_neighbor="right"),
        _lane("left", kfun, width, s_min, s_max, width, right_neighbor="ego"),
        _lane("right", kfun, -width, s_min, s_max, width, left_neighbor="ego"),
    )


def junction_lanes(radius, approach, width=LANE_W, exit_len=80.0):
    """One approach lane ending at x = approach, three connectors (left/straight/right turn) and exits."""
    arc = math.pi / 2 * radius
    lanes = [
        _lane("app", k_straight(), 0.0, -60.0, approach, width, successors=("conL", "conS", "conR")),
    ]
    for tag, kf, clen in (
        ("L", k_turn(+1, radius, approach), arc),
        ("S", k_straight(), 2 * radius),
        ("R", k_turn(-1, radius, approach), arc),
    ):
        lanes.append(_lane("con" + tag, kf, 0.0, approach, approach + clen, width, successors=("ex" + tag,),
                           predecessors=("app",)))
        lanes.append(_lane("ex" + tag, kf, 0.0, approach + clen, approach + clen + exit_len, width,
                           successors=(), predecessors=("con" + tag,)))
    return tuple(lanes)


def transform_lanes(lanes, fn):
    out = []
    for ln in lanes:
        out.append(ln.model_copy(update={
            "center": fn(ln.center),
            "left_edge": fn(ln.left_edge) if ln.left_edge is not None else None,
            "right_edge": fn(ln.right_edge) if ln.right_edge is not None else None,
        }))
    return tuple(out)


def world_of(xy, origin, yaw_rad):
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    xy = np.asarray(xy, float)
    return np.column_stack([origin[0] + c * xy[:, 0] - s * xy[:, 1], origin[1] + s * xy[:, 0] + c * xy[:, 1]])


# --------------------------------------------------------------------------------------------- pairs


def make_pair(pid, cot, t_s=None, xy=None, lanes=None, frame="rig", world=None, t_us=None, t0_us=0):
    """A Pair. lanes: rig-frame lanes or None. world=(origin, yaw) builds the world-frame twin (plan + map)."""
    ts = to_us(t_s, t0_us) if t_us is None else np.asarray(t_us, np.int64)
    if world is not None:
        origin, yaw = world
        traj = Trajectory(timestamps_us=ts, xy_rig_m=xy, xy_world_m=world_of(xy, origin, yaw), yaw0_world_rad=yaw)
        mp = None
        if lanes is not None:
            mp = MapData(frame="world", lanes=transform_lanes(lanes, lambda p: world_of(p, origin, yaw)))
    else:
        traj = Trajectory(timestamps_us=ts, xy_rig_m=xy)
        mp = MapData(frame="rig", lanes=tuple(lanes)) if lanes is not None else None
    return Pair(pair_id=pid, cot=cot, trajectory=traj, map=mp)


# ------------------------------------------------------------------------------------------ geometry


def heading_deg_series(xy):
    d = np.diff(xy, axis=0)
    return np.degrees(np.unwrap(np.arctan2(d[:, 1], d[:, 0])))


def summarize(pair):
    """One-line plan summary (no monitor): poses, duration, path, end point, lateral range, heading, speeds."""
    tr = pair.trajectory
    t = tr.t_s
    xy = np.asarray(tr.xy_rig_m)
    seg = np.hypot(*np.diff(xy, axis=0).T)
    dt = np.diff(t)
    v = seg / dt
    # 0.5 s window average speed by displacement over the window
    w = max(1, int(round(0.5 / tr.dt_s)))
    vw = np.hypot(*(xy[w:] - xy[:-w]).T) / (t[w:] - t[:-w]) if len(xy) > w else v
    # heading of travel over the last 5 m of path (plan frame)
    cum = np.concatenate([[0], np.cumsum(seg)])
    if cum[-1] > 1.0:
        j = int(np.searchsorted(cum, cum[-1] - min(5.0, cum[-1] / 2)))
        dv = xy[-1] - xy[j]
        hd = math.degrees(math.atan2(dv[1], dv[0]))
    else:
        hd = float("nan")
    mp = "none" if pair.map is None else f"{pair.map.frame}:{len(pair.map.lanes)}"
    return (
        f"n={tr.n_poses:3d} T={t[-1]:4.2f}s path={cum[-1]:6.1f}m end=({xy[-1, 0]:7.2f},{xy[-1, 1]:6.2f}) "
        f"y[min,max]=[{xy[:, 1].min():5.2f},{xy[:, 1].max():5.2f}] hd_end={hd:6.1f}deg "
        f"v0.5s[start,end,min,max]=[{vw[0]:5.2f},{vw[-1]:5.2f},{vw.min():5.2f},{vw.max():5.2f}] "
        f"vstep_max={v.max():5.2f} map={mp}"
    )
