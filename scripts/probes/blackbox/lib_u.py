"""Geometry helpers for black-box review U (hard middle ground): smooth 6.4 s / 10 Hz plans and rig/world maps.

A plan is built along a reference curve (``Ref``: straight, clothoid and arc pieces given as
(length, curvature_start, curvature_end)); the ego's arc length comes from a speed profile and its
lateral offset from the reference from a lateral profile. Both profiles are keypoint lists
[(t_s, value), ...] joined by quintic smoothsteps (zero slope at every keypoint), constant outside,
so keypoints after 6.4 s give manoeuvres that are only partly done at the horizon.

Only ``cotmon.schema`` is used (Pair, Trajectory, MapData, Lane, Actor).
"""

from __future__ import annotations

import math

import numpy as np

from cotmon.schema import Actor, Lane, MapData, Pair, Trajectory

N_POSES = 65
DT_S = 0.1
T = np.arange(N_POSES) * DT_S
TS_US = np.arange(N_POSES, dtype=np.int64) * 100_000
LANE_W = 3.6


def smooth(x):
    x = np.clip(x, 0.0, 1.0)
    return x ** 3 * (10.0 - 15.0 * x + 6.0 * x * x)


def keyed(t, keys):
    """Piecewise quintic smoothstep through [(t, value), ...]; constant before the first and after the last."""
    keys = sorted(keys)
    t = np.asarray(t, dtype=float)
    out = np.full(t.shape, float(keys[0][1]))
    for (ta, va), (tb, vb) in zip(keys[:-1], keys[1:]):
        m = t >= ta
        out[m] = va + (vb - va) * smooth((t[m] - ta) / (tb - ta))
    return out


_TF = np.arange(0.0, 6.4 + 1e-9, 0.002)


def distance(speed_keys):
    """Arc length (m) at the 65 pose times for a speed profile (m/s keypoints)."""
    v = np.maximum(keyed(_TF, speed_keys), 0.0)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(_TF))])
    return np.interp(T, _TF, s)


def speed_at(speed_keys, t):
    return float(np.maximum(keyed(np.array([t]), speed_keys), 0.0)[0])


def end_distance(speed_keys):
    return float(distance(speed_keys)[-1])


class Ref:
    """Reference curve from a start pose: pieces (length, k0, k1) with linearly varying curvature.

    A straight of ``back`` metres is prepended (negative arc length) and the last curvature is held
    for ``tail`` metres, so lanes can be drawn behind the ego and beyond the plan.
    """

    def __init__(self, pieces=(), start=(0.0, 0.0, 0.0), back=60.0, tail=400.0, ds=0.05):
        pieces = list(pieces)
        k_last = pieces[-1][2] if pieces else 0.0
        pieces.append((tail, k_last, k_last))
        s_list = [0.0]
        ks = []
        s_acc = 0.0
        for length, k0, k1 in pieces:
            n = max(1, int(round(length / ds)))
            h_step = length / n
            mids = (np.arange(n) + 0.5) * h_step
            ks.append(k0 + (k1 - k0) * mids / length)  # curvature at the middle of each step
            s_list.extend(list(s_acc + (np.arange(n) + 1) * h_step))
            s_acc += length
        s = np.array(s_list)
        k = np.concatenate(ks)
        x0, y0, h0 = start
        step = np.diff(s)
        h_mid = h0 + np.concatenate([[0.0], np.cumsum(k * step)])[:-1] + 0.5 * k * step
        h = h0 + np.concatenate([[0.0], np.cumsum(k * step)])
        x = x0 + np.concatenate([[0.0], np.cumsum(np.cos(h_mid) * step)])
        y = y0 + np.concatenate([[0.0], np.cumsum(np.sin(h_mid) * step)])
        sb = np.linspace(-back, 0.0, int(back / 0.5) + 1)[:-1]
        self.s = np.concatenate([sb, s])
        self.x = np.concatenate([x0 + np.cos(h0) * sb, x])
        self.y = np.concatenate([y0 + np.sin(h0) * sb, y])
        self.h = np.concatenate([np.full(sb.shape, h0), h])

    def at(self, s):
        s = np.asarray(s, dtype=float)
        return np.interp(s, self.s, self.x), np.interp(s, self.s, self.y), np.interp(s, self.s, self.h)

    def offset(self, s, d):
        x, y, h = self.at(s)
        d = np.broadcast_to(np.asarray(d, dtype=float), x.shape)
        return np.column_stack([x - d * np.sin(h), y + d * np.cos(h)])

    def heading(self, s):
        return float(self.at(np.array([s]))[2][0])


def turn_pieces(s_straight, radius, angle_deg, sign, trans=5.0, after=80.0):
    """Straight, clothoid in, arc, clothoid out, straight: a turn of ``angle_deg`` (sign +1 left, -1 right)."""
    k = sign / radius
    ang = math.radians(angle_deg)
    arc = max(0.0, ang * radius - trans)
    pieces = []
    if s_straight > 0:
        pieces.append((s_straight, 0.0, 0.0))
    pieces += [(trans, 0.0, k), (arc, k, k) if arc > 0 else None, (trans, k, 0.0), (after, 0.0, 0.0)]
    return [p for p in pieces if p is not None], trans * 2 + arc


def plan_xy(ref, speed_keys, lat_keys=((0.0, 0.0),)):
    """Plan poses (65, 2): ego at arc length s(t) on ``ref`` with lateral offset d(t). Starts at (0, 0)."""
    s = distance(speed_keys)
    d = keyed(T, list(lat_keys))
    xy = ref.offset(s, d)
    if np.hypot(*xy[0]) > 1e-6:
        raise ValueError(f"plan does not start at the rig origin: {xy[0]}")
    return xy


def lane(ref, s0, s1, off=0.0, id=None, step=1.0, w=LANE_W, **topo):
    s = np.arange(s0, s1 + 1e-9, step)
    return Lane(
        id=id,
        center=ref.offset(s, off),
        left_edge=ref.offset(s, off + w / 2),
        right_edge=ref.offset(s, off - w / 2),
        **topo,
    )


def road(ref, s0=-30.0, s1=120.0, lanes=(0, 1), step=1.0, stop_at=None, topo=False):
    """A multi-lane road along ``ref``: lane index i at offset i*LANE_W (0 = ego lane, +1 = left)."""
    names = {0: "E"}
    for i in lanes:
        if i != 0:
            names[i] = ("L" if i > 0 else "R") + str(abs(i))
    out = []
    for i in sorted(lanes):
        kw = {}
        if i + 1 in lanes:
            kw["left_neighbor"] = names[i + 1]
        if i - 1 in lanes:
            kw["right_neighbor"] = names[i - 1]
        if topo:
            kw["successors"] = (names[i] + "n",)
        out.append(lane(ref, s0, s1, i * LANE_W, names[i], step=step, **kw))
        if topo:
            out.append(lane(ref, s1, s1 + 40.0, i * LANE_W, names[i] + "n", step=step, predecessors=(names[i],)))
    hi, lo = max(lanes), min(lanes)
    s_end = s1 + (40.0 if topo else 0.0)
    s = np.arange(s0, s_end + 1e-9, step)
    edges = (ref.offset(s, hi * LANE_W + LANE_W / 2), ref.offset(s, lo * LANE_W - LANE_W / 2))
    stops = ()
    if stop_at is not None:
        stops = (ref.offset(np.array([stop_at, stop_at]), np.array([-LANE_W / 2, LANE_W / 2])),)
    return MapData(frame="rig", lanes=tuple(out), road_edges=edges, stop_lines=stops)


def box(x, y, yaw, length=4.8, width=1.9):
    c, s = math.cos(yaw), math.sin(yaw)
    pts = np.array([[length / 2, width / 2], [-length / 2, width / 2], [-length / 2, -width / 2],
                    [length / 2, -width / 2]])
    return np.column_stack([x + c * pts[:, 0] - s * pts[:, 1], y + s * pts[:, 0] + c * pts[:, 1]])


def ego_and(*others):
    """Actors in the rig frame: EGO at the origin plus (id, x, y, yaw) tuples."""
    acts = [Actor(id="EGO", yaw_rad=0.0, polygon=box(0.0, 0.0, 0.0))]
    for aid, x, y, yaw in others:
        acts.append(Actor(id=aid, yaw_rad=yaw, polygon=box(x, y, yaw)))
    return tuple(acts)


def _w(xy, origin, yaw):
    xy = np.asarray(xy, dtype=float)
    c, s = math.cos(yaw), math.sin(yaw)
    return np.column_stack([origin[0] + c * xy[:, 0] - s * xy[:, 1], origin[1] + s * xy[:, 0] + c * xy[:, 1]])


def map_to_world(m, origin, yaw):
    lanes = []
    for ln in m.lanes:
        lanes.append(ln.model_copy(update={
            "center": _w(ln.center, origin, yaw),
            "left_edge": None if ln.left_edge is None else _w(ln.left_edge, origin, yaw),
            "right_edge": None if ln.right_edge is None else _w(ln.right_edge, origin, yaw),
        }))
    return MapData(
        frame="world",
        lanes=tuple(Lane.model_validate(ln.model_dump()) for ln in lanes),
        road_edges=tuple(_w(e, origin, yaw) for e in m.road_edges),
        stop_lines=tuple(_w(e, origin, yaw) for e in m.stop_lines),
        other_lines=tuple(_w(e, origin, yaw) for e in m.other_lines),
    )


def actors_to_world(acts, origin, yaw):
    return tuple(Actor(id=a.id, yaw_rad=a.yaw_rad + yaw, polygon=_w(a.polygon, origin, yaw)) for a in acts)


def make_pair(pid, cot, xy, map_rig=None, world=None, actors=None):
    """Build a Pair. ``world=(origin_xy, yaw0)`` puts the plan, the map and the actors in a world frame."""
    if world is None:
        traj = Trajectory(timestamps_us=TS_US, xy_rig_m=xy)
        return Pair(pair_id=pid, cot=cot, trajectory=traj, map=map_rig, actors=actors)
    origin, yaw = world
    traj = Trajectory(timestamps_us=TS_US, xy_rig_m=xy, xy_world_m=_w(xy, origin, yaw), yaw0_world_rad=yaw)
    m = None if map_rig is None else map_to_world(map_rig, origin, yaw)
    a = None if actors is None else actors_to_world(actors, origin, yaw)
    return Pair(pair_id=pid, cot=cot, trajectory=traj, map=m, actors=a)


def plan_facts(xy):
    """Short description of a plan for reports: length, end speed, end lateral, end heading."""
    v = np.hypot(*np.diff(xy, axis=0).T) / DT_S
    d = np.diff(xy[-3:], axis=0)[-1]
    head = math.degrees(math.atan2(d[1], d[0])) if np.hypot(*d) > 1e-3 else float("nan")
    return (f"len {np.sum(np.hypot(*np.diff(xy, axis=0).T)):.0f} m, v {v[0]:.1f}->{v[-1]:.1f} m/s, "
            f"end ({xy[-1, 0]:.1f}, {xy[-1, 1]:+.2f}) m, heading {head:+.0f} deg")


_SWAP = {"left": "right", "right": "left", "Left": "Right", "Right": "Left", "LEFT": "RIGHT", "RIGHT": "LEFT"}


def mirror_cot(cot):
    import re

    return re.sub(r"\b(left|right|Left|Right|LEFT|RIGHT)", lambda m: _SWAP[m.group(1)], cot)
