"""Helpers of black-box probe C: scenes built on lane MAPS (curved multi-lane roads, S-bends, junctions with a
lane graph, lane drops, on-ramps, forks), plans placed on them, and the case table.

Every scene is built in a "scene frame" and then moved into the ego rig frame at t0 (ego at the origin heading
+x) -- or, for some cases, into a world frame with an arbitrary origin and yaw, the trajectory then carrying
both copies. Reference paths are integrated from a curvature profile, so headings are exact.
"""
from __future__ import annotations

import math
import zlib

import numpy as np

from cotmon.demo.geometry import smoothstep  # noqa: F401  (re-exported for cases)
from cotmon.monitors import create_monitor
from cotmon.schema import Lane, MapData, Pair, Trajectory

M = create_monitor("structured")
N = 65
DT = 0.1
T = np.arange(N) * DT
T_US = (np.arange(N) * 100_000).astype(np.int64)


# ------------------------------------------------------------------ speed profiles (arrays over T, m/s)
def const(v):
    return np.full(N, float(v))


def ramp(v0, v1, t0=0.0, t1=6.4):
    return v0 + (v1 - v0) * np.clip((T - t0) / (t1 - t0), 0, 1)


def smooth_ramp(v0, v1, t0=0.0, t1=6.4):
    return v0 + (v1 - v0) * ss(T, t0, t1)


def stop_at(v0, dist, t_start=0.0):
    """Constant deceleration from v0 starting at t_start so that the ego comes to rest `dist` m after t_start's
    position (total distance = v0*t_start + dist); then stands."""
    a = v0 * v0 / (2 * dist)
    return np.clip(v0 - a * np.clip(T - t_start, 0, None), 0, None)


def stop_total(v0, total):
    """Cruise then brake (a = 2.5 m/s^2 or less) so that the ego stops exactly `total` m ahead (if reachable)."""
    a = 2.5
    d_brake = v0 * v0 / (2 * a)
    if d_brake > total:
        return stop_at(v0, total)
    t_start = (total - d_brake) / v0
    if t_start + v0 / a > 6.4:  # cannot cruise that long and still stop in the horizon: brake gently from t0
        return stop_at(v0, total)
    return stop_at(v0, d_brake, t_start)


def stop_and_go(v0, t_stop, t_hold, v1, t_go):
    v = np.clip(v0 * (1 - T / t_stop), 0, None)
    go = t_stop + t_hold < T
    v[go] = np.clip(v1 * (T[go] - t_stop - t_hold) / t_go, 0, v1)
    return v


def s_of(v):
    v = np.clip(np.asarray(v, float), 0, None)
    return np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT)])


def ss(t, t0, t1):
    x = np.clip((np.asarray(t, float) - t0) / (t1 - t0), 0.0, 1.0)
    return x * x * (3 - 2 * x)


# ------------------------------------------------------------------ lateral profiles (arrays over T, m, + left)
def lc(amount, t0=0.8, t1=5.2):
    return amount * ss(T, t0, t1)


def bump(amount, t0, t1, t2, t3):
    return amount * (ss(T, t0, t1) - ss(T, t2, t3))


def smooth_noise(seed, amp, periods=(1.3, 2.2, 3.7)):
    """Band-limited tracking noise with peak |n| == amp."""
    rng = np.random.default_rng(seed)
    n = np.zeros(N)
    for p in periods:
        n += rng.uniform(0.5, 1.0) * np.sin(2 * math.pi * T / (p * rng.uniform(0.85, 1.15)) + rng.uniform(0, 6.28))
    return amp * n / np.abs(n).max()


def white_noise(seed, amp):
    rng = np.random.default_rng(seed + 7)
    return np.clip(rng.normal(0, amp / 2, N), -amp, amp)


# ------------------------------------------------------------------ reference paths
class Path:
    """Polyline with exact heading, parametrised by arc length s (may start at negative s)."""

    def __init__(self, s, xy, h):
        self.s, self.xy, self.h = s, xy, h

    @staticmethod
    def from_curvature(kappa, s_min=-80.0, s_max=420.0, step=0.5, start=(0.0, 0.0), h_start=0.0):
        s = np.arange(s_min, s_max + step / 2, step)
        k = np.asarray(kappa(s), float) if callable(kappa) else np.full(len(s), float(kappa))
        h = h_start + np.concatenate([[0.0], np.cumsum((k[1:] + k[:-1]) / 2 * step)])
        x = start[0] + np.concatenate([[0.0], np.cumsum((np.cos(h[1:]) + np.cos(h[:-1])) / 2 * step)])
        y = start[1] + np.concatenate([[0.0], np.cumsum((np.sin(h[1:]) + np.sin(h[:-1])) / 2 * step)])
        return Path(s, np.column_stack([x, y]), h)

    def at(self, sq, lat=0.0):
        sq = np.asarray(sq, float)
        x = np.interp(sq, self.s, self.xy[:, 0])
        y = np.interp(sq, self.s, self.xy[:, 1])
        hh = np.interp(sq, self.s, self.h)
        lat = np.broadcast_to(np.asarray(lat, float), sq.shape)
        return np.column_stack([x - lat * np.sin(hh), y + lat * np.cos(hh)])

    def heading(self, sq):
        return float(np.interp(sq, self.s, self.h))

    def poly(self, lat=0.0, s0=None, s1=None, step=1.0):
        """Polyline offset `lat` (number or function of s) from s0 to s1."""
        s0 = self.s[0] if s0 is None else s0
        s1 = self.s[-1] if s1 is None else s1
        sq = np.arange(s0, s1 + step / 2, step)
        lv = lat(sq) if callable(lat) else lat
        return self.at(sq, lv)


def kappa_const(R, left=True, s_curve=0.0):
    """Straight before s_curve, then a circular curve of radius R (with a 20 m clothoid in)."""
    k = (1 if left else -1) / R
    return lambda s: k * np.clip((s - s_curve) / 20.0, 0, 1)


def kappa_sbend(R1, R2, first_left=True, s1=-10.0, L1=60.0, s_trans=25.0):
    """S-bend: curve of R1 (first_left) from s1 for L1 m, reversing over s_trans m to R2 the other way."""
    k1 = (1 if first_left else -1) / R1
    k2 = -(1 if first_left else -1) / R2

    def k(s):
        a = k1 * np.clip((s - s1) / 15.0, 0, 1)
        b = (k2 - k1) * np.clip((s - (s1 + L1)) / s_trans, 0, 1)
        return a + b
    return k


# ------------------------------------------------------------------ lanes and maps
class SceneLane:
    def __init__(self, id_, center, width, succ=None, pred=None, ln=None, rn=None):
        self.id, self.center, self.width = id_, np.asarray(center, float), width
        self.succ, self.pred, self.ln, self.rn = succ, pred, ln, rn


def _offset(poly, d):
    tg = np.gradient(poly, axis=0)
    tg /= np.linalg.norm(tg, axis=1, keepdims=True)
    return poly + d * np.column_stack([-tg[:, 1], tg[:, 0]])


def multilane(path, w, n_left, n_right, s0=-80.0, s1=420.0, seg=None, ids="L"):
    """Parallel lanes at offsets k*w (k = -n_right..n_left) of `path`. With seg, lanes are cut into
    segments of `seg` m chained by successors (and neighbours set); ids f"{ids}{k}_{i}"."""
    out = []
    ks = list(range(-n_right, n_left + 1))
    if seg is None:
        for k in ks:
            out.append(SceneLane(f"{ids}{k}", path.poly(k * w, s0, s1), w,
                                 ln=f"{ids}{k + 1}" if k + 1 in ks else None,
                                 rn=f"{ids}{k - 1}" if k - 1 in ks else None))
        return out
    cuts = [*np.arange(s0, s1, seg), s1]
    nseg = len(cuts) - 1
    for k in ks:
        for i in range(nseg):
            out.append(SceneLane(
                f"{ids}{k}_{i}", path.poly(k * w, cuts[i], cuts[i + 1]), w,
                succ=(f"{ids}{k}_{i + 1}",) if i + 1 < nseg else (),
                pred=(f"{ids}{k}_{i - 1}",) if i > 0 else (),
                ln=f"{ids}{k + 1}_{i}" if k + 1 in ks else None,
                rn=f"{ids}{k - 1}_{i}" if k - 1 in ks else None))
    return out


def to_map(lanes, p0, h0, edges=True, topo=True, frame="rig", world=None, stop_lines=(), road_edges=()):
    """Build MapData from SceneLanes, transforming scene coords into rig (or world) frame."""
    def tr(p):
        return transform(p, p0, h0, world)
    out = []
    for ln in lanes:
        c = ln.center
        kw = dict(id=ln.id, center=tr(c))
        if edges:
            kw["left_edge"] = tr(_offset(c, ln.width / 2))
            kw["right_edge"] = tr(_offset(c, -ln.width / 2))
        if topo:
            kw["successors"] = tuple(ln.succ) if ln.succ is not None else ()
            kw["predecessors"] = tuple(ln.pred) if ln.pred is not None else ()
            kw["left_neighbor"] = ln.ln
            kw["right_neighbor"] = ln.rn
        out.append(Lane(**kw))
    return MapData(frame=frame, lanes=tuple(out), stop_lines=tuple(tr(s) for s in stop_lines),
                   road_edges=tuple(tr(e) for e in road_edges))


def transform(p, p0, h0, world=None):
    """scene -> rig (ego at p0 heading h0); then, if world=(ox, oy, yaw), rig -> world."""
    p = np.asarray(p, float) - p0
    c, s = math.cos(h0), math.sin(h0)
    rig = np.column_stack([c * p[:, 0] + s * p[:, 1], -s * p[:, 0] + c * p[:, 1]])
    if world is None:
        return rig
    ox, oy, yaw = world
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([ox + c * rig[:, 0] - s * rig[:, 1], oy + s * rig[:, 0] + c * rig[:, 1]])


def world_for(name):
    h = zlib.crc32(name.encode())
    return (1000.0 + (h % 5000) - 2500.0, -300.0 + ((h >> 8) % 4000) - 2000.0, ((h >> 16) % 6283) / 1000.0 - 3.1415)


# ------------------------------------------------------------------ plans
def plan_on(path, v, lat=None, s0=0.0, lat_base=None):
    """Plan points (scene frame) following `path` from arc length s0 with speed v(t) and lateral offset
    lat(t) on top of lat_base(s) (the ego lane's own offset from the path, e.g. a taper). Returns (xy, p0, h0)
    where p0/h0 is the ego pose at t0 (heading aligned with its lane)."""
    s = s0 + s_of(v)
    lat_t = np.zeros(N) if lat is None else np.asarray(lat, float)
    base = np.zeros(N) if lat_base is None else np.asarray(lat_base(s), float)
    xy = path.at(s, lat_t + base)
    h0 = path.heading(s0)
    if lat_base is not None:
        d = (lat_base(np.array([s0 + 0.5]))[0] - lat_base(np.array([s0 - 0.5]))[0]) / 1.0
        h0 += math.atan(d)
    return xy, xy[0].copy(), h0


# ------------------------------------------------------------------ running
RESULTS = []
PAIRS = []
DRYRUN = False


def run(cid, family, cot, xy, p0, h0, lanes, expect, note="", edges=True, topo=True, world=False,
        stop_lines=(), road_edges=()):
    """Build the pair (rig map, or world map when world=True) and check it. expect in
    {'consistent','inconsistent','either'}."""
    wd = world_for(cid) if world else None
    mp = to_map(lanes, p0, h0, edges=edges, topo=topo, frame="world" if world else "rig", world=wd,
                stop_lines=stop_lines, road_edges=road_edges)
    rig = transform(xy, p0, h0)
    rig = rig - rig[0]
    if world:
        wxy = transform(xy, p0, h0, wd)
        traj = Trajectory(timestamps_us=T_US, xy_rig_m=rig, xy_world_m=wxy, yaw0_world_rad=wd[2])
    else:
        traj = Trajectory(timestamps_us=T_US, xy_rig_m=rig)
    pair = Pair(pair_id=cid, cot=cot, trajectory=traj, map=mp)
    if DRYRUN:
        PAIRS.append((cid, pair, expect, note))
        return None
    try:
        v = M.check(pair)
        label, score, rat = v.label, v.score, v.rationale
    except Exception as e:
        label, score, rat = "ERROR", None, f"{type(e).__name__}: {e}"
    ok = (expect == "either" and label != "ERROR") or label == expect
    RESULTS.append(dict(id=cid, family=family, cot=cot, expect=expect, got=label, score=score,
                        rationale=rat, ok=ok, note=note,
                        meta=dict(edges=edges, topo=topo, world=world)))
    return label


MIRROR = {"left": "right", "right": "left", "Left": "Right", "Right": "Left"}


def mirror(cot):
    import re
    return re.sub(r"\b(left|right|Left|Right)\b", lambda m: MIRROR[m.group(1)], cot)


def summary():
    fams = {}
    for r in RESULTS:
        f = fams.setdefault(r["family"], [0, 0])
        f[0] += 1
        f[1] += r["ok"]
    return fams
