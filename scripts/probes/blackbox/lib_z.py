"""Helpers for black-box review Z (realistic variants of real dev plans); see cases_z.py for the record.

Everything here is the reviewer's own numpy code; the library is used only through its public surface
(open_dataset, with_scene, create_monitor, the schema models and model_copy).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from cotmon.data import open_dataset, with_scene
from cotmon.schema import Actor, Lane, MapData, Pair, Trajectory

REPO = Path(__file__).resolve().parents[3]
DEV = (REPO / ".." / "shared" / "drivealignbench" / "dev").resolve()


# ------------------------------------------------------------------------------------------- loading
def load_dev() -> dict[str, Pair]:
    """Dev pairs with their scene inline, keyed by the first 8 hex digits of the clip uuid."""
    ds = open_dataset(str(DEV))
    out = {}
    for p in ds.pairs:
        key = p.pair_id.split("-")[1][:8]
        out[key] = with_scene(p)
    return out


# ------------------------------------------------------------------------------------------- geometry
def arclen(xy: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])


def end_heading(xy: np.ndarray) -> float:
    s = arclen(xy)
    j = int(np.searchsorted(s, s[-1] - 3.0))
    j = min(max(j, 0), len(xy) - 2)
    d = xy[-1] - xy[j]
    return math.atan2(d[1], d[0])


def sample_path(xy: np.ndarray, s_new: np.ndarray) -> np.ndarray:
    """Points at arc lengths s_new along the path, extended straight along its end heading."""
    s = arclen(xy)
    keep = np.concatenate([[True], np.diff(s) > 1e-6])
    s_k, xy_k = s[keep], xy[keep]
    out = np.column_stack([np.interp(s_new, s_k, xy_k[:, 0]), np.interp(s_new, s_k, xy_k[:, 1])])
    over = s_new > s_k[-1]
    if over.any():
        h = end_heading(xy)
        e = s_new[over] - s_k[-1]
        out[over] = xy_k[-1] + np.column_stack([e * math.cos(h), e * math.sin(h)])
    return out


def speed_of(xy: np.ndarray, t: np.ndarray) -> np.ndarray:
    return np.gradient(arclen(xy), t)


def retime(xy: np.ndarray, t: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Keep the path, impose the speed profile v(t) (trapezoid integration)."""
    s_new = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    return sample_path(xy, s_new)


def time_scale(xy: np.ndarray, t: np.ndarray, k: float) -> np.ndarray:
    """Play the plan k times faster: s'(t) = s(k t) (path extended straight past its end)."""
    s = arclen(xy)
    tt = k * t
    s_new = np.interp(tt, t, s)
    over = tt > t[-1]
    if over.any():
        v_end = (s[-1] - s[-6]) / (t[-1] - t[-6])
        s_new[over] = s[-1] + v_end * (tt[over] - t[-1])
    return sample_path(xy, s_new)


def speed_scale(xy: np.ndarray, t: np.ndarray, k: float) -> np.ndarray:
    """Same path and timing shape, every speed times k: s'(t) = k s(t)."""
    return sample_path(xy, k * arclen(xy))


def profile(kind: str, v0: float, t: np.ndarray) -> np.ndarray:
    """Speed profiles: stop (brake to a standstill), slow (to half speed), hold, accel (+1.5 m/s2 up to +5)."""
    if kind == "hold":
        return np.full_like(t, v0)
    if kind == "accel":
        return v0 + np.minimum(1.5 * np.maximum(t - 0.5, 0.0), 5.0)
    if kind == "slow":
        return np.maximum(v0 - 2.0 * np.maximum(t - 0.5, 0.0), 0.5 * v0)
    if kind == "stop":
        a = min(max(v0 / 4.5, 2.0), 3.5)  # stopped by about t = 5 s
        return np.maximum(v0 - a * np.maximum(t - 0.5, 0.0), 0.0)
    raise ValueError(kind)


def normals(xy: np.ndarray) -> np.ndarray:
    d = np.gradient(xy, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    return np.column_stack([-np.sin(h), np.cos(h)])


def lateral_profile(kind: str, t: np.ndarray, amp: float, t0: float = 1.0, dur: float = 4.0) -> np.ndarray:
    """'lc': smooth step of amp over dur s; 'nudge': out-and-back of amp over dur s (cosine shapes)."""
    u = np.clip((t - t0) / dur, 0.0, 1.0)
    if kind == "lc":
        return amp * 0.5 * (1 - np.cos(math.pi * u))
    if kind == "nudge":
        return amp * 0.5 * (1 - np.cos(2 * math.pi * u))
    raise ValueError(kind)


def add_lateral(xy: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Offset each pose by d (left positive) along the plan's own normal."""
    return xy + d[:, None] * normals(xy)


def straighten(xy: np.ndarray) -> np.ndarray:
    """Same arc-length progress, along the initial heading (x axis): the plan with its lateral part removed."""
    s = arclen(xy)
    return np.column_stack([s, np.zeros_like(s)])


def mirror_xy(xy: np.ndarray) -> np.ndarray:
    return np.column_stack([xy[:, 0], -xy[:, 1]])


def pose_noise(xy: np.ndarray, sigma: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    out = xy + rng.normal(0.0, sigma, xy.shape)
    out[0] = xy[0]
    return out


def wobble(xy: np.ndarray, t: np.ndarray, amp: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    per, ph = rng.uniform(1.5, 3.0), rng.uniform(0, 2 * math.pi)
    d = amp * (np.sin(2 * math.pi * t / per + ph) - math.sin(ph))
    return add_lateral(xy, d)


def kinematics(xy: np.ndarray, t: np.ndarray) -> tuple[float, float]:
    """Max |a_long| and |a_lat| (m/s2) from the poses, with a light 3-tap smoothing."""
    k = np.array([0.25, 0.5, 0.25])
    xs = np.column_stack([np.convolve(np.pad(xy[:, i], 1, mode="edge"), k, "valid") for i in (0, 1)])
    vx, vy = np.gradient(xs[:, 0], t), np.gradient(xs[:, 1], t)
    ax, ay = np.gradient(vx, t), np.gradient(vy, t)
    sp = np.hypot(vx, vy)
    ok = sp > 0.5
    along = np.where(ok, (ax * vx + ay * vy) / np.maximum(sp, 1e-9), np.hypot(ax, ay))
    alat = np.where(ok, (vx * ay - vy * ax) / np.maximum(sp, 1e-9), 0.0)
    return float(np.abs(along[3:-3]).max()), float(np.abs(alat[3:-3]).max())


# ------------------------------------------------------------------------------------------- world/map
def rig_to_world(traj: Trajectory, xy_rig: np.ndarray) -> np.ndarray:
    w0 = traj.xy_world_m[0]
    c, s = math.cos(traj.yaw0_world_rad), math.sin(traj.yaw0_world_rad)
    return w0 + np.column_stack([c * xy_rig[:, 0] - s * xy_rig[:, 1], s * xy_rig[:, 0] + c * xy_rig[:, 1]])


def world_to_rig(traj: Trajectory, xy_w: np.ndarray) -> np.ndarray:
    d = np.asarray(xy_w) - traj.xy_world_m[0]
    c, s = math.cos(traj.yaw0_world_rad), math.sin(traj.yaw0_world_rad)
    return np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]])


def reflector(traj: Trajectory):
    """World-frame reflection across the rig's x axis at t0 (what mirroring the rig y does in the world)."""
    w0 = traj.xy_world_m[0]
    a = traj.yaw0_world_rad
    m = np.array([[math.cos(2 * a), math.sin(2 * a)], [math.sin(2 * a), -math.cos(2 * a)]])

    def f(xy):
        xy = np.asarray(xy, dtype=float)
        return w0 + (xy - w0) @ m.T

    return f, a


def mirror_map(mp: MapData | None, traj: Trajectory) -> MapData | None:
    if mp is None:
        return None
    if mp.frame == "rig":
        f = mirror_xy
    else:
        f, _ = reflector(traj)
    lanes = tuple(
        Lane(
            id=ln.id,
            center=f(ln.center),
            left_edge=None if ln.right_edge is None else f(ln.right_edge),
            right_edge=None if ln.left_edge is None else f(ln.left_edge),
            successors=ln.successors,
            predecessors=ln.predecessors,
            left_neighbor=ln.right_neighbor,
            right_neighbor=ln.left_neighbor,
        )
        for ln in mp.lanes
    )
    return MapData(
        frame=mp.frame,
        lanes=lanes,
        road_edges=tuple(f(e) for e in mp.road_edges),
        stop_lines=tuple(f(e) for e in mp.stop_lines),
        other_lines=tuple(f(e) for e in mp.other_lines),
    )


def mirror_actors(actors, traj: Trajectory):
    if actors is None:
        return None
    f, a = reflector(traj)
    return tuple(Actor(id=x.id, yaw_rad=2 * a - x.yaw_rad, polygon=f(x.polygon)) for x in actors)


def lane_at(mp: MapData | None, traj: Trajectory, p_rig: np.ndarray, heading: float, tol_m: float = 1.2) -> bool:
    """Is there an aligned lane centre within tol_m of rig point p_rig (heading within 25 deg)?"""
    if mp is None or not mp.lanes:
        return False
    for ln in mp.lanes:
        c = ln.center if mp.frame == "rig" else world_to_rig(traj, ln.center)
        if len(c) < 2:
            continue
        d = np.hypot(*(c - p_rig).T)
        i = int(np.argmin(d))
        if d[i] > 3.0:
            continue
        j0, j1 = max(i - 1, 0), min(i + 1, len(c) - 1)
        if j1 == j0:
            continue
        seg = c[j1] - c[j0]
        h = math.atan2(seg[1], seg[0])
        dh = abs((h - heading + math.pi) % (2 * math.pi) - math.pi)
        if dh > math.radians(25):
            continue
        # distance to the polyline near i
        best = d[i]
        for a, b in ((j0, i), (i, j1)):
            if a == b:
                continue
            ab = c[b] - c[a]
            u = np.clip(np.dot(p_rig - c[a], ab) / max(np.dot(ab, ab), 1e-9), 0, 1)
            best = min(best, float(np.hypot(*(c[a] + u * ab - p_rig))))
        if best <= tol_m:
            return True
    return False


# ------------------------------------------------------------------------------------------- pairs
def make_pair(base: Pair, pid: str, cot: str, xy_rig: np.ndarray, map_mode: str = "keep") -> Pair:
    """A new pair on base's clock. map_mode: keep (base map and actors), drop, mirror (map and actors mirrored)."""
    tr = base.trajectory
    xy_rig = np.asarray(xy_rig, dtype=float)
    if tr.has_world:
        traj = Trajectory(
            timestamps_us=tr.timestamps_us,
            xy_rig_m=xy_rig,
            xy_world_m=rig_to_world(tr, xy_rig),
            yaw0_world_rad=tr.yaw0_world_rad,
        )
    else:
        traj = Trajectory(timestamps_us=tr.timestamps_us, xy_rig_m=xy_rig)
    if map_mode == "keep":
        mp, actors = base.map, base.actors
    elif map_mode == "drop":
        mp, actors = None, None
    elif map_mode == "mirror":
        mp, actors = mirror_map(base.map, tr), mirror_actors(base.actors, tr)
    else:
        raise ValueError(map_mode)
    return base.model_copy(
        update={
            "pair_id": pid,
            "cot": " ".join(cot.split()),
            "trajectory": traj,
            "map": mp,
            "actors": actors,
            "scene_file": None,
            "labels": None,
            "image": None,
            "source": {},
        }
    )


_SIDE = re.compile(r"\b(left|right|Left|Right|LEFT|RIGHT)(ward|most|wards)?\b")


def swap_sides(text: str) -> str:
    def rep(m):
        w = m.group(1)
        o = {"left": "right", "right": "left"}[w.lower()]
        if w[0].isupper():
            o = o.upper() if w.isupper() else o.capitalize()
        return o + (m.group(2) or "")

    return _SIDE.sub(rep, text)
