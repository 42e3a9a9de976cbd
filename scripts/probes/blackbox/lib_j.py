"""Geometry helpers for black-box review J (cases_j.py): ego plans and rig-frame lane maps.

Everything is in the ego rig frame at t0: +x forward, +y left, metres. A plan is 64 poses at 0.1 s
(timestamps 0 .. 6.3 s in microseconds), first pose at (0, 0) heading +x.

A plan is built from a speed profile v(t) (m/s, one value per pose) and a lateral offset d(s) as a
function of distance travelled s along a reference road (straight or a constant-curvature arc), so a
plan that stands still never slides sideways. Lanes are built on the same reference road with an offset
d_lane(s), so "the lane shifts 3.5 m left over 50 m" and "the plan follows it" use the same function.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from cotmon.schema import Lane, MapData, Trajectory

N = 64
DT = 0.1
T = np.arange(N) * DT

MPH = 0.44704
KMH = 1 / 3.6


# ----------------------------------------------------------------------------------------------- speeds

def knots(*pts: tuple[float, float]) -> np.ndarray:
    """Piecewise-linear speed through (t, v) knots, held flat outside them."""
    ts, vs = zip(*pts, strict=True)
    return np.interp(T, ts, vs)


def const(v: float) -> np.ndarray:
    return np.full(N, float(v))


def stop_in(v0: float, dist: float, t_start: float = 0.0) -> np.ndarray:
    """Hold v0 until t_start, then brake at a constant rate to stand still `dist` metres later."""
    a = v0 * v0 / (2 * dist)
    t_stop = t_start + v0 / a
    return knots((0.0, v0), (t_start, v0), (t_stop, 0.0), (max(t_stop, 6.3) + 1, 0.0))


def brake(v0: float, a: float, t_start: float = 0.0) -> np.ndarray:
    """Hold v0 until t_start, then brake at `a` m/s^2 (to a standstill if the horizon allows)."""
    return np.maximum(np.where(t_start > T, v0, v0 - a * (T - t_start)), 0.0)


def distance(v: np.ndarray) -> np.ndarray:
    """Distance travelled at each pose (trapezoid integration)."""
    return np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 * DT)])


# ------------------------------------------------------------------------------------- lateral profiles

Lat = Callable[[np.ndarray], np.ndarray]


def smooth(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u * u * u * (10 - 15 * u + 6 * u * u)


def zero(s: np.ndarray) -> np.ndarray:
    return np.zeros_like(np.asarray(s, dtype=float))


def step(d: float, s0: float, s1: float) -> Lat:
    """Move sideways by d (+ left) between distances s0 and s1 (quintic blend)."""
    return lambda s: d * smooth((np.asarray(s, dtype=float) - s0) / (s1 - s0))


def bump(d: float, s0: float, s1: float, s2: float, s3: float) -> Lat:
    """Out by d over s0..s1, hold, back to 0 over s2..s3."""
    up, down = step(d, s0, s1), step(-d, s2, s3)
    return lambda s: up(s) + down(s)


def add(*fs: Lat) -> Lat:
    return lambda s: sum(f(s) for f in fs)


# ---------------------------------------------------------------------------------------- reference road

@dataclass(frozen=True)
class Road:
    """A reference line through (0, 0) heading +x: straight (k = 0) or an arc of curvature k (+ left)."""

    k: float = 0.0

    def pos(self, s: np.ndarray) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        if abs(self.k) < 1e-12:
            return np.column_stack([s, np.zeros_like(s)])
        k = self.k
        return np.column_stack([np.sin(k * s) / k, (1 - np.cos(k * s)) / k])

    def normal(self, s: np.ndarray) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        th = self.k * s
        return np.column_stack([-np.sin(th), np.cos(th)])

    def at(self, s: np.ndarray, d: np.ndarray) -> np.ndarray:
        return self.pos(s) + np.asarray(d, dtype=float)[:, None] * self.normal(s)


STRAIGHT = Road(0.0)


@dataclass(frozen=True)
class Plan:
    v: np.ndarray
    s: np.ndarray
    d: np.ndarray
    xy: np.ndarray

    def trajectory(self) -> Trajectory:
        ts = (np.arange(N) * 100_000).astype(np.int64)
        return Trajectory(timestamps_us=ts, xy_rig_m=self.xy)


def plan(v: np.ndarray, lat: Lat = zero, road: Road = STRAIGHT) -> Plan:
    v = np.asarray(v, dtype=float)
    assert v.shape == (N,)
    s = distance(v)
    d = np.asarray(lat(s), dtype=float)
    d = d - d[0]  # the plan starts at (0, 0)
    xy = road.at(s, d)
    return Plan(v=v, s=s, d=d, xy=xy)


# ------------------------------------------------------------------------------------------------ lanes

def _edges(center: np.ndarray, w: float) -> tuple[np.ndarray, np.ndarray]:
    tang = np.gradient(center, axis=0)
    tang = tang / np.linalg.norm(tang, axis=1)[:, None]
    nrm = np.column_stack([-tang[:, 1], tang[:, 0]])  # the lane's own left
    return center + nrm * (w / 2), center - nrm * (w / 2)


@dataclass(frozen=True)
class LaneSpec:
    """A lane on the reference road: id, offset d(s) of its centre (+ left), travel direction (+1 / -1)."""

    id: str
    offset: Callable[[np.ndarray], np.ndarray] | float
    direction: int = 1
    width: float = 3.5


def _offset(spec: LaneSpec, s: np.ndarray) -> np.ndarray:
    if callable(spec.offset):
        return np.asarray(spec.offset(s), dtype=float)
    return np.full_like(s, float(spec.offset))


def lane_map(
    specs: Sequence[LaneSpec],
    road: Road = STRAIGHT,
    s0: float = -40.0,
    s1: float = 220.0,
    step_m: float = 1.0,
    edges: bool = True,
    cuts: Sequence[float] = (),
    neighbours: bool = False,
    stop_lines: Sequence[np.ndarray] = (),
) -> MapData:
    """Lanes along the road from s0 to s1 (centres every step_m).

    `cuts` splits every lane into pieces at those distances, with successor/predecessor ids in each lane's
    travel direction (topology). `neighbours` fills left/right neighbour ids between same-direction lanes of
    the same piece (by offset at the piece's start).
    """
    s = np.arange(s0, s1 + 1e-9, step_m)
    bounds = [s0, *sorted(c for c in cuts if s0 < c < s1), s1]
    lanes: list[Lane] = []
    pieces_by_lane: dict[str, list[dict]] = {}
    for spec in specs:
        plist = []
        for i in range(len(bounds) - 1):
            lo, hi = bounds[i], bounds[i + 1]
            ss = s[(s >= lo - 1e-9) & (s <= hi + 1e-9)]
            if ss[-1] < hi - 1e-9:
                ss = np.append(ss, hi)
            if ss[0] > lo + 1e-9:
                ss = np.insert(ss, 0, lo)
            c = road.at(ss, _offset(spec, ss))
            if spec.direction < 0:
                c = c[::-1]
            plist.append({"idx": i, "center": c, "s_lo": lo})
        if spec.direction < 0:
            plist = plist[::-1]
        for j, p in enumerate(plist):
            p["id"] = spec.id if len(plist) == 1 else f"{spec.id}.{j}"
        pieces_by_lane[spec.id] = plist

    topo = len(bounds) > 2
    for spec in specs:
        plist = pieces_by_lane[spec.id]
        for j, p in enumerate(plist):
            le, re = _edges(p["center"], spec.width)
            succ = (plist[j + 1]["id"],) if j + 1 < len(plist) else ()
            pred = (plist[j - 1]["id"],) if j > 0 else ()
            ln = rn = None
            if neighbours:
                # same-direction lanes of the same road piece, nearest on each side
                mine = _offset(spec, np.array([p["s_lo"] + 1.0]))[0] * spec.direction
                best_l = best_r = None
                for other in specs:
                    if other.id == spec.id or other.direction != spec.direction:
                        continue
                    theirs = _offset(other, np.array([p["s_lo"] + 1.0]))[0] * spec.direction
                    q = next(q for q in pieces_by_lane[other.id] if q["idx"] == p["idx"])
                    if theirs > mine and (best_l is None or theirs < best_l[0]):
                        best_l = (theirs, q["id"])
                    if theirs < mine and (best_r is None or theirs > best_r[0]):
                        best_r = (theirs, q["id"])
                ln = best_l[1] if best_l else None
                rn = best_r[1] if best_r else None
            lanes.append(
                Lane(
                    id=p["id"],
                    center=p["center"],
                    left_edge=le if edges else None,
                    right_edge=re if edges else None,
                    successors=succ if topo else None,
                    predecessors=pred if topo else None,
                    left_neighbor=ln,
                    right_neighbor=rn,
                )
            )
    return MapData(frame="rig", lanes=tuple(lanes), stop_lines=tuple(stop_lines))


def stop_line(s: float, d_lo: float, d_hi: float, road: Road = STRAIGHT) -> np.ndarray:
    """A stop line across the road at distance s, from offset d_lo to d_hi."""
    ss = np.array([s, s])
    return road.at(ss, np.array([d_lo, d_hi]))


def shift(d: float, s0: float, length: float, base: float = 0.0) -> Callable[[np.ndarray], np.ndarray]:
    """Offset function of a lane that sits at `base` and shifts by d over [s0, s0 + length]."""
    return lambda s: base + d * smooth((np.asarray(s, dtype=float) - s0) / length)


# -------------------------------------------------------------------------------------------- summaries

def _nearest_lane(m: MapData, p: np.ndarray, heading: np.ndarray | None):
    best = None
    for lane in m.lanes:
        c = lane.center
        seg = np.diff(c, axis=0)
        L2 = np.maximum((seg**2).sum(1), 1e-12)
        u = np.clip(((p - c[:-1]) * seg).sum(1) / L2, 0, 1)
        proj = c[:-1] + seg * u[:, None]
        dist = np.hypot(*(p - proj).T)
        i = int(np.argmin(dist))
        t = seg[i] / math.sqrt(L2[i])
        if heading is not None and float(t @ heading) < 0.5:
            continue
        signed = float(t[0] * (p[1] - proj[i][1]) - t[1] * (p[0] - proj[i][0]))
        if best is None or dist[i] < best[1]:
            best = (lane.id, float(dist[i]), signed)
    return best


def summary(p: Plan, m: MapData | None) -> str:
    xy = p.xy
    sp = np.hypot(*np.diff(xy, axis=0).T) / DT
    hd = np.degrees(np.arctan2(np.diff(xy[:, 1]), np.diff(xy[:, 0])))
    moving = sp > 0.05
    head_end = float(hd[moving][-1]) if moving.any() else 0.0
    rest0 = 0.0
    for v in sp:
        if v < 0.2:
            rest0 += DT
        else:
            break
    out = (
        f"len={p.s[-1]:6.1f}m v0={p.v[0]:5.2f} vend={p.v[-1]:5.2f} vmin={p.v.min():5.2f} vmax={p.v.max():5.2f} "
        f"rest0={rest0:3.1f}s end=({xy[-1, 0]:6.1f},{xy[-1, 1]:5.2f}) y[{xy[:, 1].min():5.2f},{xy[:, 1].max():5.2f}] "
        f"d_end={p.d[-1]:5.2f} hd_end={head_end:6.1f}"
    )
    if m is not None:
        start = _nearest_lane(m, xy[0], np.array([1.0, 0.0]))
        if len(xy) > 1 and moving.any():
            j = int(np.nonzero(moving)[0][-1])
            h = xy[j + 1] - xy[j]
            h = h / np.linalg.norm(h)
        else:
            h = np.array([1.0, 0.0])
        end = _nearest_lane(m, xy[-1], h)
        out += f" | start {start[0]} off={start[2]:+.2f} end {end[0] if end else '-'} off={end[2] if end else 0:+.2f}"
        if m.stop_lines:
            xs = [float(np.mean(sl[:, 0])) for sl in m.stop_lines]
            out += f" stopline_x={xs}"
    return out
