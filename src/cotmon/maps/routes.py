"""Route candidates from the ego pose through the lane graph, and selection of the best one.

The search is the artifact's (artifact-facts §2b): up to 3 start lanes near the first pose and oriented
with the ego, a short backward extension, a depth-first enumeration of successor chains until the
merged reference covers the plan (or hits a lane cap / dead end), then the route with the smallest
cost. ``RouteConfig`` holds every constant; the default preset adds terms to the cost (see
``cotmon.evidence.lane``) but reuses this search.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cotmon.maps.graph import LaneGraph
from cotmon.maps.projection import Projection, Reference, project_monotone, project_point

__all__ = ["Route", "RouteConfig", "RouteSearch", "find_routes", "merge_polylines"]


@dataclass(frozen=True)
class RouteConfig:
    orient_min_len_m: float = 0.5  # last - first shorter than this: use the first step that moves
    orient_min_step_m: float = 0.05
    use_yaw_for_orientation: bool = False  # default preset: the rig yaw at t0, valid when stationary
    min_start_tangent_dot: float = 0.0  # cos of the largest start-lane vs ego heading angle
    max_start_lanes: int = 3
    start_radius_m: float = 3.0
    start_slack_m: float = 1.0
    max_backward_lanes: int = 3
    backward_if_within_m: float = 2.0
    coverage_margin_m: float = 5.0
    max_lanes: int = 12
    max_routes: int = 64
    window_back_m: float = 1.0
    window_ahead_m: float = 15.0
    min_segment_m: float = 1e-6
    use_forks: bool = False  # default preset: follow lanes that branch off mid-lane (turn pockets)
    max_forks: int = 1  # per route; a pocket needs one, more only permutes overlapping fragments
    # cost = Σ e² + heading_weight_m2 · Σ Δψ² + shortfall_weight_m · (uncovered progress, m)
    heading_weight_m2: float = 0.0
    shortfall_weight_m: float = 0.0
    max_start_distance_m: float = math.inf  # farther than this: no lane reference
    signed_distance: bool = False  # offsets as ± distance (robust at kinks) instead of the cross term
    score_crop_m: float = math.inf  # score candidates on [s_start - crop, s_start + need + crop] only


@dataclass(frozen=True)
class Route:
    nodes: tuple[int, ...]
    lanes: tuple[int, ...]
    reference: Reference
    projection: Projection
    cost: float
    sq_offset_m2: float
    ended: str  # "covered", "max_lanes" or "dead_end"


@dataclass(frozen=True)
class RouteSearch:
    routes: tuple[Route, ...]  # complete candidates in completion order
    best: int | None
    start_nodes: tuple[int, ...]
    start_distance_m: float | None
    reason: str | None = None  # why there is no route
    competitive: int = 0  # routes whose cost is within the ambiguity ratio of the best
    extra: dict = field(default_factory=dict)

    @property
    def route(self) -> Route | None:
        return None if self.best is None else self.routes[self.best]


def merge_polylines(parts: list[np.ndarray], coincide_m: float = 1e-6) -> np.ndarray:
    """Concatenate lane polylines; each next lane loses leading points not ahead of the current end."""
    out = [parts[0]]
    end = parts[0][-1]
    prev = parts[0][-2] if len(parts[0]) >= 2 else parts[0][-1]
    for p in parts[1:]:
        d = end - prev
        ahead = (p - end) @ d > 0
        k = int(np.argmax(ahead)) if ahead.any() else len(p) - 1
        k = min(k, len(p) - 1)
        q = p[k:]
        if math.hypot(q[0, 0] - end[0], q[0, 1] - end[1]) < coincide_m:
            q = q[1:]
        if len(q) == 0:
            continue
        out.append(q)
        prev = q[-2] if len(q) >= 2 else end
        end = q[-1]
    return np.concatenate(out) if len(out) > 1 else np.asarray(parts[0])


def ego_direction(xy_m: np.ndarray, cfg: RouteConfig, yaw_rad: float | None) -> np.ndarray | None:
    """Unit-free direction used to orient start lanes; None when the plan never moves."""
    if cfg.use_yaw_for_orientation and yaw_rad is not None:
        return np.array([math.cos(yaw_rad), math.sin(yaw_rad)])
    v = xy_m[-1] - xy_m[0]
    if math.hypot(v[0], v[1]) >= cfg.orient_min_len_m:
        return v / math.hypot(v[0], v[1])
    steps = np.diff(xy_m, axis=0)
    n = np.hypot(steps[:, 0], steps[:, 1])
    moving = np.flatnonzero(n > cfg.orient_min_step_m)
    if len(moving):
        return steps[moving[0]] / n[moving[0]]
    return None


def start_candidates(
    graph: LaneGraph, p0: np.ndarray, direction: np.ndarray | None, cfg: RouteConfig
) -> tuple[list[int], float | None]:
    """Nearest oriented nodes: at most ``max_start_lanes``, within max(radius, nearest + slack).

    Exact distances are computed only for nodes whose bounding box is close enough to matter.
    """
    lower = graph.bbox_distance_m(p0)
    order = np.argsort(lower, kind="stable")
    radius = cfg.start_radius_m
    done = 0
    found: list[tuple[float, int]] = []
    while done < len(order):
        upto = int(np.searchsorted(lower[order], radius, side="right"))
        for node in order[done:upto].tolist():
            ref = graph.reference(node)
            if ref.n_segments == 0:
                continue
            pr = project_point(ref, p0)
            if direction is not None:
                tan = ref.seg_unit[pr.segment]
                if tan @ direction <= cfg.min_start_tangent_dot:
                    continue
            found.append((pr.dist_m, node))
        done = upto
        if found:
            nearest = min(d for d, _ in found)
            need = max(cfg.start_radius_m, nearest + cfg.start_slack_m)
            if need <= radius:
                break
            radius = need
        else:
            radius *= 2.0
    if not found:
        return [], None
    found.sort(key=lambda dn: (dn[0], dn[1]))
    nearest = found[0][0]
    limit = max(cfg.start_radius_m, nearest + cfg.start_slack_m)
    return [n for d, n in found[: cfg.max_start_lanes] if d <= limit], nearest


def _extend_backward(graph: LaneGraph, node: int, p0: np.ndarray, cfg: RouteConfig) -> list[int]:
    path = [node]
    for _ in range(cfg.max_backward_lanes):
        first = path[0]
        if project_point(graph.reference(first), p0).s_m > cfg.backward_if_within_m:
            break
        used = {int(graph.lane_of[n]) for n in path}
        preds = [p for p in graph.predecessors(first) if int(graph.lane_of[p]) not in used]
        if not preds:
            break
        st = graph.start_m[first]
        gaps = [math.hypot(*(graph.end_m[p] - st)) for p in preds]
        path.insert(0, preds[int(np.argmin(gaps))])
    return path


Cut = tuple[int, np.ndarray] | None  # (kept segment, foot point): the lane ends there, a fork leaves


def _cut_xy(graph: LaneGraph, node: int, cut: Cut) -> np.ndarray:
    xy = graph.xy(node)
    if cut is None:
        return xy
    # end at the vertex before the fork's foot: the branch's first point then lies strictly ahead (the
    # foot itself would put it exactly abreast, and the merge's "ahead" test would flip on rounding)
    ref = graph.reference(node)
    return xy[: max(2, int(ref.seg_index[cut[0]]) + 1)]


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + np.pi) % (2 * np.pi) - np.pi


def find_routes(
    graph: LaneGraph,
    xy_m: np.ndarray,
    cfg: RouteConfig,
    *,
    yaw0_rad: float | None = None,
    traj_heading_rad: np.ndarray | None = None,
    ambiguity_ratio: float = 1.5,
) -> RouteSearch:
    """Enumerate complete routes for the plan ``xy_m`` (map frame) and pick the cheapest.

    ``traj_heading_rad`` (T,) absolute map-frame heading per point, needed only when the cost has a
    heading term.
    """
    xy_m = np.asarray(xy_m, dtype=np.float64)
    p0 = xy_m[0]
    direction = ego_direction(xy_m, cfg, yaw0_rad)
    starts, nearest = start_candidates(graph, p0, direction, cfg)
    if not starts:
        return RouteSearch((), None, (), None, reason="no lane centre oriented with the ego in the map")
    if nearest is not None and nearest > cfg.max_start_distance_m:
        return RouteSearch(
            (),
            None,
            tuple(starts),
            nearest,
            reason=f"nearest lane centre is {nearest:.1f} m from the ego (limit {cfg.max_start_distance_m:g} m)",
        )
    steps = np.diff(xy_m, axis=0)
    need_m = float(np.hypot(steps[:, 0], steps[:, 1]).sum()) + cfg.coverage_margin_m
    stack: list[list[tuple[int, Cut]]] = [[(n, None) for n in _extend_backward(graph, n0, p0, cfg)] for n0 in starts]
    complete: list[tuple[list[tuple[int, Cut]], Reference, str, float]] = []
    while stack and len(complete) < cfg.max_routes:
        path = stack.pop()
        merged = merge_polylines([_cut_xy(graph, n, cut) for n, cut in path])
        ref = Reference.from_xy(merged, cfg.min_segment_m)
        if ref.n_segments == 0:
            continue
        s_start = project_point(ref, p0).s_m
        beyond = ref.length_m - s_start
        last = path[-1][0]
        used = {int(graph.lane_of[n]) for n, _ in path}
        nxt: list[list[tuple[int, Cut]]] = [
            [*path, (s, None)] for s in graph.successors(last) if int(graph.lane_of[s]) not in used
        ]
        forks: list[list[tuple[int, Cut]]] = []
        if cfg.use_forks and sum(cut is not None for _, cut in path) < cfg.max_forks:
            last_ref = graph.reference(last)
            s_last0 = ref.length_m - last_ref.length_m  # where the last lane begins (approximately)
            for b, seg, foot in graph.forks(last):
                if int(graph.lane_of[b]) in used:
                    continue
                s_fork = s_last0 + float(last_ref.seg_s0_m[seg])
                # a fork behind the ego, or beyond where the plan ends, cannot be the way it goes
                if s_start - cfg.window_back_m <= s_fork <= s_start + need_m:
                    forks.append([*path[:-1], (last, (seg, foot)), (b, None)])
        if beyond >= need_m:
            complete.append((path, ref, "covered", s_start))
            stack.extend(forks)  # a covering lane may still hide the branch the plan takes
        elif len(path) >= cfg.max_lanes:
            complete.append((path, ref, "max_lanes", s_start))
        elif not nxt and not forks:
            complete.append((path, ref, "dead_end", s_start))
        else:
            stack.extend(nxt + forks)
    routes: list[Route] = []
    for path, full, ended, s_start in complete:  # each reference has segments (checked when it was built)
        ref = full
        if math.isfinite(cfg.score_crop_m):
            ref = full.crop(s_start - cfg.score_crop_m, s_start + need_m + cfg.score_crop_m)
        pr = project_monotone(ref, xy_m, cfg.window_back_m, cfg.window_ahead_m, cfg.signed_distance)
        sq = float(np.sum(pr.offset_m**2))
        cost = sq
        if cfg.heading_weight_m2 and traj_heading_rad is not None:
            dpsi = _wrap(traj_heading_rad - ref.seg_heading_rad[pr.segment])
            cost += cfg.heading_weight_m2 * float(np.sum(dpsi**2))
        if cfg.shortfall_weight_m:
            covered = float(pr.s_m[-1] - pr.s_m[0])
            cost += cfg.shortfall_weight_m * max(0.0, need_m - cfg.coverage_margin_m - covered)
        nodes = tuple(n for n, _ in path)
        routes.append(Route(nodes, tuple(int(graph.lane_of[n]) for n in nodes), full, pr, cost, sq, ended))
    if not routes:
        return RouteSearch((), None, tuple(starts), nearest, reason="no connected lane path")
    costs = [r.cost for r in routes]
    best = int(np.argmin(costs))  # strictly smallest wins, ties → earlier in completion order
    if routes[best].reference is not None and math.isfinite(cfg.score_crop_m):
        b = routes[best]  # re-project the winner on its whole reference
        pr = project_monotone(b.reference, xy_m, cfg.window_back_m, cfg.window_ahead_m, cfg.signed_distance)
        routes[best] = Route(b.nodes, b.lanes, b.reference, pr, b.cost, b.sq_offset_m2, b.ended)
    floor = max(costs[best], 1e-9)
    competitive = sum(1 for c in costs if c <= ambiguity_ratio * floor)
    return RouteSearch(tuple(routes), best, tuple(starts), nearest, competitive=competitive)
