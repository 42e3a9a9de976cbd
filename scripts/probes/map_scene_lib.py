"""Scene-building helpers for the map probes (scene frame -> world frame, plans, pairs). The geometry
helpers of ``cotmon.demo.geometry`` are re-exported for the cases."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cotmon.demo.geometry import (  # noqa: F401 (re-exported for map_scenes)
    arc,
    arclength,
    chain,
    constant,
    end_heading,
    offset_polyline,
    ramp,
    sample_along,
    smoothstep,
    straight,
)
from cotmon.kinematics.frames import rig_from_world, world_from_rig
from cotmon.schema import Lane, MapData, Pair, Trajectory

DT = 0.1
N = 65
T = np.arange(N) * DT


def split_at(poly: np.ndarray, cuts_m: list[float]) -> list[tuple[int, int]]:
    """Index ranges [i0, i1] (inclusive, shared endpoints) splitting ``poly`` at arc lengths ``cuts_m``."""
    s = arclength(poly)
    idx = [0] + [int(np.argmin(np.abs(s - c))) for c in cuts_m] + [len(poly) - 1]
    idx = sorted(set(idx))
    return [(idx[k], idx[k + 1]) for k in range(len(idx) - 1)]


@dataclass
class SceneBuilder:
    """Lanes in a local scene frame; placed in the world by (origin, yaw)."""

    origin: tuple[float, float] = (3517.3, -1208.6)
    yaw: float = 2.31
    lanes: list[Lane] = field(default_factory=list)

    def to_world(self, xy):
        return world_from_rig(np.asarray(xy, float), np.asarray(self.origin), self.yaw)

    def add_lane(self, lane_id: str, center: np.ndarray, width: float = 3.6, left_edge="auto", right_edge="auto"):
        le = offset_polyline(center, width / 2) if isinstance(left_edge, str) else left_edge
        re = offset_polyline(center, -width / 2) if isinstance(right_edge, str) else right_edge
        self.lanes.append(Lane(id=lane_id, center=self.to_world(center),
                               left_edge=None if le is None else self.to_world(le),
                               right_edge=None if re is None else self.to_world(re)))

    def add_road(self, prefix: str, ref: np.ndarray, offsets: list[float], width: float, cuts_m: list[float] | dict,
                 reverse: bool = False):
        """Parallel lanes at ``offsets`` (m, + left) of ``ref``; each split into segments at ``cuts_m``.

        Edges come from offsetting the *reference* (so they are index-aligned with the centre)."""
        for k, off in enumerate(offsets):
            c = offset_polyline(ref, off)
            le = offset_polyline(ref, off + width / 2)
            re = offset_polyline(ref, off - width / 2)
            cuts = cuts_m[k] if isinstance(cuts_m, dict) else cuts_m
            for j, (i0, i1) in enumerate(split_at(c, cuts)):
                cc, ll, rr = c[i0:i1 + 1], le[i0:i1 + 1], re[i0:i1 + 1]
                if reverse:
                    cc, ll, rr = cc[::-1], rr[::-1], ll[::-1]
                self.lanes.append(Lane(id=f"{prefix}{k}_{j}", center=self.to_world(cc),
                                       left_edge=self.to_world(ll), right_edge=self.to_world(rr)))

    def map(self) -> MapData:
        return MapData(frame="world", lanes=tuple(self.lanes))

    def pair(self, pair_id: str, cot: str, plan_scene: np.ndarray, lanes=None) -> Pair:
        plan_scene = np.asarray(plan_scene, float)
        d = plan_scene[1] - plan_scene[0]
        h0 = math.atan2(d[1], d[0]) if np.hypot(*d) > 1e-6 else 0.0
        rig = rig_from_world(plan_scene, plan_scene[0], h0)
        world = self.to_world(plan_scene)
        ts = (1_700_000_000_000_000 + np.arange(len(plan_scene)) * 100_000).astype(np.int64)
        m = self.map() if lanes is None else MapData(frame="world", lanes=tuple(lanes))
        return Pair(pair_id=pair_id, cot=cot,
                    trajectory=Trajectory(timestamps_us=ts, xy_rig_m=rig, xy_world_m=world,
                                          yaw0_world_rad=self.yaw + h0),
                    map=m)


def plan_along(ref: np.ndarray, s0: float, speed, lateral) -> np.ndarray:
    """Plan along ``ref`` from arc length s0; ``speed(t)``, ``lateral(t)`` (m, + left of ref)."""
    v = np.clip(speed(T), 0, None)
    s = s0 + np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT)])
    return sample_along(ref, s, lateral(T))


def along_path(path: np.ndarray, s0: float, speed) -> np.ndarray:
    return plan_along(path, s0, speed, constant(0.0))


def const(x):
    return constant(x)


def shift(amount, t0, t1, base=0.0):
    return lambda t: base + amount * smoothstep(t, t0, t1)


def bump(amount, t0, t1, t2, t3, base=0.0):
    return lambda t: base + amount * (smoothstep(t, t0, t1) - smoothstep(t, t2, t3))


def lane_relative_offsets(pair: Pair, center_world: np.ndarray) -> np.ndarray:
    """Signed offsets of the plan from a given centre polyline (for sanity checks)."""
    from cotmon.maps.projection import Reference, project
    ref = Reference.from_xy(center_world)
    return project(ref, pair.trajectory.xy_world_m).offset_m
