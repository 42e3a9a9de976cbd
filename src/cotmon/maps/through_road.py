"""The road a route leaves or joins: the lane that runs straight on where the route's lane branches.

Offsets from the routed lane hide a move the lane makes itself. Following a lane that ends in a taper,
an on-ramp's acceleration lane or an exit branch, the ego stays centred in its lane while it crosses the
road by a lane width or more. Which of two lanes at a branch is the road's own is a matter of geometry:
the through lane carries on the direction and curvature of the lane it continues (or that continues it),
the branch bends away from that course. On a curve both turn, so the test compares each lane with the
other's extrapolated arc rather than with a straight line.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import pairwise
from typing import TypeVar

import numpy as np

from cotmon.maps.graph import LaneGraph
from cotmon.maps.projection import Reference, project
from cotmon.maps.routes import merge_polylines

_Angle = TypeVar("_Angle", float, np.ndarray)

__all__ = ["ThroughRoad", "ThroughRoadConfig", "continuation_gap_m", "through_road"]


@dataclass(frozen=True)
class ThroughRoadConfig:
    fit_m: float = 30.0  # the course of a lane at a branch is read from this much of it next to the branch
    span_m: float = 50.0  # how far past the branch the candidate lanes are compared with that course
    through_max_m: float = 0.5  # a lane this close to the course runs straight on (map noise, lane jitter)
    nearer_by_m: float = 0.2  # ... and nearer to it than the branch by this much
    closer_by_m: float = 0.5  # ... or, where a curve starts or ends at the branch, this much closer than the branch
    branch_min_m: float = 1.0  # a lane that gets at least this far from the through lane is a taper or a branch
    branch_span_m: float = 120.0  # ... within this distance of the branch point
    lookahead_m: float = 100.0  # a taper still under way at the horizon ends within about this
    reach_m: float = 350.0  # the road is followed this far before and after the branch (it must span the plan)
    # a branch of the road leaves or joins it at a shallow angle (tapers, ramps, exits diverge by a few
    # degrees, and by under 30° within 50 m); a junction connector turns across it
    branch_max_turn_deg: float = 30.0
    left_behind_m: float = 5.0  # a branch this far from the plan's end (a lane and a half) was passed, not yet to take


DEFAULT = ThroughRoadConfig()


def _wrap_rad(a: _Angle) -> _Angle:
    """An angle (rad, or an array of them) wrapped into [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def _thin(xy: np.ndarray, step_m: float = 0.1) -> np.ndarray:
    """The polyline without its micro-steps: one point per ``step_m`` of path (lane pieces meet with
    millimetre overlaps and sideways steps, whose headings mean nothing); the ends are always kept."""
    xy = np.asarray(xy, dtype=np.float64)
    if len(xy) < 3:
        return xy
    d = np.hypot(*np.diff(xy, axis=0).T)
    bins = np.floor(np.concatenate([[0.0], np.cumsum(d)]) / step_m)
    keep = np.concatenate([[True], bins[1:] != bins[:-1]])
    keep[-1] = True
    return xy[keep]


def _course(xy: np.ndarray, at_end: bool, fit_m: float) -> tuple[np.ndarray, float, float] | None:
    """(point, heading, curvature) of a polyline at its end, from a least-squares line through the headings
    of its last ``fit_m``; at its start, of the polyline walked backwards (so that the arc ahead of it runs
    back before the start)."""
    pts = _thin(xy if at_end else xy[::-1])
    seg = np.diff(pts, axis=0)
    ln = np.hypot(seg[:, 0], seg[:, 1])
    keep = ln > 1e-6
    seg, ln = seg[keep], ln[keep]
    if len(ln) < 2:
        return None
    back = np.cumsum(ln[::-1])[::-1]  # path metres from each segment's start to the end
    use = back <= fit_m + ln
    seg, ln = seg[use], ln[use]
    if len(ln) < 2 or ln.sum() < 0.3 * fit_m:
        return None
    h = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
    mid = np.cumsum(ln) - ln / 2
    dm = mid - mid.mean()
    var = float(dm @ dm)
    curvature = float(dm @ (h - h.mean())) / var if var > 0 else 0.0  # least-squares slope of heading
    heading = float(h.mean()) + curvature * (float(ln.sum()) - float(mid.mean()))  # the fit, at the end
    return pts[-1], heading, curvature


def continuation_gap_m(
    course_xy: np.ndarray, course_at_end: bool, other_xy: np.ndarray, cfg: ThroughRoadConfig = DEFAULT
) -> float:
    """Largest sideways gap between ``other_xy`` and the arc that extrapolates ``course_xy`` past its end
    (``course_at_end``) or before its start, over ``span_m``; inf when either is too short to tell, or when
    ``other_xy`` turns off that arc by more than ``branch_max_turn_deg`` (a junction connector, not a
    branch of the road)."""
    c = _course(course_xy, course_at_end, cfg.fit_m)
    if c is None:
        return math.inf
    origin, heading, k = c
    other = _thin(other_xy)
    if not course_at_end:  # the course runs backwards from the lane's start: walk the other lane backwards too
        other = other[::-1]
    d = other - origin
    ch, sh = math.cos(heading), math.sin(heading)
    u = d[:, 0] * ch + d[:, 1] * sh
    v = -d[:, 0] * sh + d[:, 1] * ch
    near = (u > 1.0) & (u <= cfg.span_m)
    if near.sum() < 2 or float(u[near].max()) < 0.5 * cfg.span_m:
        return math.inf
    # its heading along the stretch, against the arc's own heading there
    du, dv = np.diff(u), np.diff(v)
    seg = near[1:] & near[:-1] & (np.hypot(du, dv) > 1e-6)
    if seg.any():
        um = (u[1:] + u[:-1])[seg] / 2
        off = np.arctan2(dv[seg], du[seg]) - k * um
        if float(np.degrees(np.abs(_wrap_rad(off))).max()) > cfg.branch_max_turn_deg:
            return math.inf
    return float(np.abs(v[near] - k * u[near] ** 2 / 2).max())


def _same_lane_next(graph: LaneGraph, node: int, forward: bool, joint_m: float = 0.05) -> int | None:
    """The piece that continues ``node`` as the same lane (``forward``) or that it continues: the only one,
    or, without topology (where lanes that come close at a merge also connect), the one of several that
    meets it end to start, within ``joint_m``, where the others do not."""
    nxt = graph.successors(node) if forward else graph.predecessors(node)
    if len(nxt) <= 1:
        return nxt[0] if nxt else None
    here = graph.end_m[node] if forward else graph.start_m[node]
    there = graph.start_m[list(nxt)] if forward else graph.end_m[list(nxt)]
    gap = np.hypot(*(there - here).T)
    close = np.flatnonzero(gap <= joint_m)
    return int(nxt[int(close[0])]) if len(close) == 1 else None


def _ahead_xy(
    graph: LaneGraph, node: int, forward: bool, cfg: ThroughRoadConfig, span_m: float | None = None
) -> np.ndarray:
    """The centre line of ``node`` and, while it is shorter than ``span_m`` (default the config's), of the one
    lane that continues it (``forward``) or that it continues: short pieces carry on into the lane they
    belong to."""
    key = ("through_road.ahead_xy", node, forward, cfg.span_m if span_m is None else span_m)
    hit = graph.memo.get(key)
    if hit is not None:
        return hit  # type: ignore[return-value]
    parts, length, n = [graph.xy(node)], graph.reference(node).length_m, node
    seen = {node}
    while length < (cfg.span_m if span_m is None else span_m):
        nxt = _same_lane_next(graph, n, forward)
        if nxt is None or nxt in seen:  # a lane graph may loop
            break
        n = nxt
        seen.add(n)
        parts.insert(len(parts) if forward else 0, graph.xy(n))
        length += graph.reference(n).length_m
    out = _thin(merge_polylines(parts))
    graph.memo[key] = out
    return out


def _next_on_road(graph: LaneGraph, node: int, forward: bool, chain: list[int], cfg: ThroughRoadConfig) -> int | None:
    """The lane that carries the road on from ``node`` (``forward``) or into it: its only successor
    (predecessor), or the one of several that runs straight on; None where none or several do."""
    nxt = [n for n in (graph.successors(node) if forward else graph.predecessors(node)) if n not in chain]
    if len(nxt) <= 1:
        return nxt[0] if nxt else None
    course = _ahead_xy(graph, node, not forward, cfg)
    straight = [
        n
        for n in nxt
        if continuation_gap_m(course, forward, _ahead_xy(graph, n, forward, cfg), cfg) <= cfg.through_max_m
    ]
    return straight[0] if len(straight) == 1 else None


def _extend(graph: LaneGraph, chain: list[int], cfg: ThroughRoadConfig) -> tuple[int, ...]:
    """The chain carried on along the road by ``reach_m`` before its first lane and after its last (a plan
    covers up to about 210 m in 6.4 s, and may start that far before the branch or end that far past it)."""
    chain = list(chain)
    for forward in (False, True):
        length = 0.0
        while length < cfg.reach_m:
            end = chain[-1] if forward else chain[0]
            n = _next_on_road(graph, end, forward, chain, cfg)
            if n is None:
                break
            chain.insert(len(chain) if forward else 0, n)
            length += graph.reference(n).length_m
    return tuple(chain)


def _separation_m(branch_xy: np.ndarray, from_end: bool, road_xy: np.ndarray, span_m: float) -> float:
    """How far ``branch_xy`` gets from ``road_xy`` within ``span_m`` of the branch point (its end when
    ``from_end``, else its start): the largest offset of its points whose foot falls inside the road."""
    pts = branch_xy[::-1] if from_end else branch_xy
    along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    pts = pts[along <= span_m]
    ref = Reference.from_xy(road_xy)
    if len(pts) < 2 or not ref.n_segments:
        return 0.0
    pr = project(ref, pts)
    inside = (pr.s_m > 0.0) & (pr.s_m < ref.length_m)
    return float(np.abs(pr.offset_m[inside]).max()) if inside.any() else 0.0


def _runs_straight(
    graph: LaneGraph, shared: tuple[int, bool], taken: tuple[int, bool], others: Sequence[int], cfg: ThroughRoadConfig
) -> int | None:
    """The one of ``others`` that runs straight on from the ``shared`` lane where ``taken`` bends away (each
    a node and whether it is walked forward from the branch); None unless the taken lane clearly leaves it.
    The taken lane is measured first: at a junction its connector turns, and nothing else is needed. How
    far it gets from the lane that runs on is read over ``branch_span_m``: a long taper closes the last
    50 m by under a metre."""
    course_xy = _ahead_xy(graph, shared[0], shared[1], cfg)
    at_end = not shared[1]  # a lane walked back from the branch meets it at its end
    taken_xy = _ahead_xy(graph, taken[0], taken[1], cfg, cfg.branch_span_m)
    mine = continuation_gap_m(course_xy, at_end, taken_xy, cfg)
    if mine == math.inf or mine < min(cfg.nearer_by_m, cfg.closer_by_m):
        return None  # a junction connector, or the taken lane runs on itself: no lane can be nearer
    for o in others:
        theirs = continuation_gap_m(course_xy, at_end, _ahead_xy(graph, o, taken[1], cfg), cfg)
        # the lane that runs on keeps closer to the course than the one that bends away: within
        # through_max_m and nearer than the taken lane, or, where the road starts or ends a curve at the
        # branch and the course misses both, nearer by closer_by_m. Without the first condition's "nearer",
        # a gentle exit would be taken for the road when the route is the through lane
        straight = theirs <= cfg.through_max_m and theirs + cfg.nearer_by_m <= mine
        if not (straight or theirs + cfg.closer_by_m <= mine):
            continue
        road_xy = _ahead_xy(graph, o, taken[1], cfg, cfg.branch_span_m + cfg.span_m)
        if _separation_m(taken_xy, not taken[1], road_xy, cfg.branch_span_m) >= cfg.branch_min_m:
            return o
    return None


def _ahead_steps(graph: LaneGraph, nodes: list[int], cfg: ThroughRoadConfig) -> list[tuple[int, int]]:
    """The steps the route's lane takes past the plan's end, while it is the only way on, up to
    ``lookahead_m``: a plan part-way along a taper is judged against the road the taper joins."""
    steps, n, length = [], nodes[-1], 0.0
    seen = set(nodes)
    while length < cfg.lookahead_m:
        nxt = [x for x in graph.successors(n) if x not in seen]
        steps += [(n, x) for x in nxt]
        if len(nxt) != 1:
            break
        n = nxt[0]
        seen.add(n)
        length += graph.reference(n).length_m
    return steps


@dataclass(frozen=True)
class ThroughRoad:
    nodes: tuple[int, ...]  # the lanes that run straight on, in order along the road
    leaves: bool = False  # the route leaves the road by a branch (an exit, a fork), rather than joining it


def through_road(graph: LaneGraph, route_nodes: Sequence[int], cfg: ThroughRoadConfig = DEFAULT) -> ThroughRoad | None:
    """The road the route leaves or joins, where it does; None where the route is the through way.

    A merge: the route arrives at a lane by one predecessor while another runs straight into it (the route
    came by the taper or the acceleration lane). A fork: the route leaves a lane by a successor that bends
    away while another runs straight on (the route took the exit). A lane that ends inside another (a taper
    drawn without a lane starting at the merge point) joins that lane. The route's lane is followed past the
    plan's end (``_ahead_steps``), so a plan still in a lane that is about to end is read against the road
    it joins.
    """
    key = ("through_road", tuple(int(n) for n in route_nodes), cfg)
    if key not in graph.memo:
        graph.memo[key] = _through_road(graph, list(route_nodes), cfg)
    return graph.memo[key]  # type: ignore[return-value]


def _through_road(graph: LaneGraph, nodes: list[int], cfg: ThroughRoadConfig) -> ThroughRoad | None:
    if not nodes:
        return None
    taken = list(pairwise(nodes))
    ahead = _ahead_steps(graph, nodes, cfg)
    for a, b in taken + ahead:  # a merge into b: the route arrives by a, another lane runs straight in
        others = [p for p in graph.predecessors(b) if p != a and p not in nodes]
        if others and (p := _runs_straight(graph, (b, True), (a, False), others, cfg)) is not None:
            return ThroughRoad(_extend(graph, [p, b], cfg))
    for a, b in taken:  # a fork off a: the route takes b, another lane runs straight on
        others = [o for o in graph.successors(a) if o != b and o not in nodes]
        if others and (o := _runs_straight(graph, (a, False), (b, True), others, cfg)) is not None:
            upto = nodes[: nodes.index(a) + 1]
            return ThroughRoad(_extend(graph, [*upto, o], cfg), leaves=True)
    for n in nodes:
        joined = graph.joins(n)
        # a lane that really ends there: one that runs on into a successor only passes close to the other
        # (a ramp tapering into it from beside comes within the join distance of it near the merge point)
        if joined and not [s for s in graph.successors(n) if s not in joined]:
            return ThroughRoad(_extend(graph, [joined[0]], cfg))
    return None


def passed_branches(
    graph: LaneGraph, route_nodes: Sequence[int], end_xy: np.ndarray, cfg: ThroughRoadConfig = DEFAULT
) -> tuple[tuple[int, str], ...]:
    """The branches (exits, forks) the route has passed without taking them, each with its side of the
    road ("left"/"right"): where the route leaves a lane by the successor that runs straight on while
    another bends away (the mirror of a fork in ``through_road``), and that branch is at least
    ``left_behind_m`` from the plan's end point ``end_xy`` (map frame). A branch still running alongside
    (a deceleration lane before its ramp, a lane added at the fork) can still be taken."""
    key = ("passed_branches", tuple(int(n) for n in route_nodes), cfg)
    if key not in graph.memo:
        nodes = list(route_nodes)
        graph.memo[key] = tuple(
            (o, _side_of(graph, o, b, cfg))
            for a, b in pairwise(nodes)
            for o in graph.successors(a)
            if o != b and o not in nodes and _runs_straight(graph, (a, False), (o, True), [b], cfg) == b
        )
    found: tuple[tuple[int, str], ...] = graph.memo[key]  # type: ignore[assignment]
    out = []
    for o, side in found:
        ref = Reference.from_xy(_ahead_xy(graph, o, True, cfg, cfg.reach_m))
        if ref.n_segments and float(project(ref, end_xy[None, :]).dist_m[0]) >= cfg.left_behind_m:
            out.append((o, side))
    return tuple(out)


def _side_of(graph: LaneGraph, branch: int, through: int, cfg: ThroughRoadConfig) -> str:
    """The side of the lane that runs on (``through``, from the branch point) that ``branch`` bends away to."""
    branch_xy = _ahead_xy(graph, branch, True, cfg, cfg.branch_span_m)
    ref = Reference.from_xy(_ahead_xy(graph, through, True, cfg, cfg.branch_span_m + cfg.span_m))
    pr = project(ref, branch_xy)
    inside = (pr.s_m > 0.0) & (pr.s_m < ref.length_m)
    off = pr.offset_m[inside] if inside.any() else pr.offset_m
    return "left" if float(off[np.argmax(np.abs(off))]) > 0 else "right"


def fork_ways_taken(
    graph: LaneGraph, route_nodes: Sequence[int], cfg: ThroughRoadConfig = DEFAULT
) -> tuple[tuple[int, str], ...]:
    """At each fork the route takes (a lane with another successor that runs on beside the one taken and
    parts from it by ``branch_min_m`` within ``branch_span_m``, not a junction connector turning off), the
    lane taken and which way it is ("left" where the other branch parts to its right)."""
    nodes = list(route_nodes)
    out = []
    for a, b in pairwise(nodes):
        others = [o for o in graph.successors(a) if o != b and o not in nodes]
        if not others:
            continue  # no other way at this step: nothing to measure
        b_xy = _ahead_xy(graph, b, True, cfg, cfg.branch_span_m + cfg.span_m)
        approach = _end_heading(graph.xy(a), cfg.fit_m)
        for o in others:
            o_xy = _ahead_xy(graph, o, True, cfg, cfg.branch_span_m)
            # the ways are compared with each other (which holds on a curve), or each with the road that comes
            # to the fork: a Y-fork whose branches both bend away by 20° parts by 40°, yet neither turns off
            # the road as a junction connector does
            ahead = [_heading_at(xy, cfg.span_m) for xy in (o_xy, b_xy)]
            turn = min(
                abs(math.degrees(_wrap_rad(ahead[0] - ahead[1]))),
                max(abs(math.degrees(_wrap_rad(h - approach))) for h in ahead),
            )
            if turn > cfg.branch_max_turn_deg or _separation_m(o_xy, False, b_xy, cfg.branch_span_m) < cfg.branch_min_m:
                continue
            out.append((b, "left" if _side_of(graph, o, b, cfg) == "right" else "right"))
    return tuple(out)


def _end_heading(xy: np.ndarray, back_m: float) -> float:
    """The heading (rad) of polyline ``xy`` over its last ``back_m`` (all of it, if shorter)."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    i = int(np.searchsorted(s, s[-1] - back_m))
    d = xy[-1] - xy[max(min(i, len(xy) - 1) - 1, 0)]  # the vertex before, so a duplicated end point is no chord
    return math.atan2(float(d[1]), float(d[0]))


def _heading_at(xy: np.ndarray, along_m: float) -> float:
    """The heading (rad) of polyline ``xy`` about ``along_m`` from its start (its end, if shorter)."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    i = int(min(np.searchsorted(s, along_m), len(xy) - 1))
    d = xy[max(i, 1)] - xy[max(i, 1) - 1]
    return math.atan2(float(d[1]), float(d[0]))
