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

import numpy as np

from cotmon.maps.graph import LaneGraph

__all__ = ["ThroughRoadConfig", "continuation_gap_m", "through_road"]


@dataclass(frozen=True)
class ThroughRoadConfig:
    fit_m: float = 30.0  # the course of a lane at a branch is read from this much of it next to the branch
    span_m: float = 50.0  # how far past the branch the candidate lanes are compared with that course
    through_max_m: float = 0.5  # a lane this close to the course runs straight on (map noise, lane jitter)
    branch_min_m: float = 1.0  # a lane at least this far off it bends away: a taper or a branch
    back_m: float = 150.0  # the road must reach this far behind the branch (it must hold the plan's start)
    # a branch of the road leaves or joins it at a shallow angle (tapers, ramps, exits diverge by a few
    # degrees, and by under 30° within 50 m); a junction connector turns across it
    branch_max_turn_deg: float = 30.0


DEFAULT = ThroughRoadConfig()


def _course(xy: np.ndarray, at_end: bool, fit_m: float) -> tuple[np.ndarray, float, float] | None:
    """(point, heading, curvature) of a polyline at its end, from its last ``fit_m``; at its start, of the
    polyline walked backwards (so that the arc ahead of it runs back before the start)."""
    pts = xy if at_end else xy[::-1]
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
    curvature = float(np.polyfit(mid, h, 1)[0]) if len(h) >= 2 and np.ptp(mid) > 0 else 0.0
    heading = float(h[-1]) + curvature * ln[-1] / 2
    return pts[-1], heading, curvature


def continuation_gap_m(course_xy: np.ndarray, course_at_end: bool, other_xy: np.ndarray,
                       cfg: ThroughRoadConfig = DEFAULT) -> float:
    """Largest sideways gap between ``other_xy`` and the arc that extrapolates ``course_xy`` past its end
    (``course_at_end``) or before its start, over ``span_m``; inf when either is too short to tell, or when
    ``other_xy`` turns off that arc by more than ``branch_max_turn_deg`` (a junction connector, not a
    branch of the road)."""
    c = _course(course_xy, course_at_end, cfg.fit_m)
    if c is None:
        return math.inf
    origin, heading, k = c
    other = np.asarray(other_xy, dtype=np.float64)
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
        if float(np.degrees(np.abs((off + math.pi) % (2 * math.pi) - math.pi)).max()) > cfg.branch_max_turn_deg:
            return math.inf
    return float(np.abs(v[near] - k * u[near] ** 2 / 2).max())


def _ahead_xy(graph: LaneGraph, node: int, forward: bool, cfg: ThroughRoadConfig) -> np.ndarray:
    """The centre line of ``node`` and, while it is shorter than ``span_m``, of the one lane that continues it
    (``forward``) or that it continues: short junction pieces carry on into the lane they belong to."""
    parts, length, n = [graph.xy(node)], graph.reference(node).length_m, node
    while length < cfg.span_m:
        nxt = graph.successors(n) if forward else graph.predecessors(n)
        if len(nxt) != 1:
            break
        n = nxt[0]
        parts.insert(len(parts) if forward else 0, graph.xy(n))
        length += graph.reference(n).length_m
    return np.concatenate(parts)


def _extend_back(graph: LaneGraph, chain: list[int], cfg: ThroughRoadConfig) -> list[int]:
    """Prepend the lane that runs straight into the chain's first lane until it reaches ``back_m``."""
    length = sum(graph.reference(n).length_m for n in chain)
    while length < cfg.back_m:
        first = chain[0]
        preds = [p for p in graph.predecessors(first) if p not in chain]
        gaps = {p: continuation_gap_m(graph.xy(first), False, graph.xy(p), cfg) for p in preds}
        straight = [p for p, g in gaps.items() if g <= cfg.through_max_m]
        if len(straight) != 1:
            break
        chain.insert(0, straight[0])
        length += graph.reference(straight[0]).length_m
    return chain


def _extend_ahead(graph: LaneGraph, chain: list[int], cfg: ThroughRoadConfig) -> list[int]:
    length = sum(graph.reference(n).length_m for n in chain)
    while length < 2 * cfg.back_m:
        last = chain[-1]
        nxt = [s for s in graph.successors(last) if s not in chain]
        gaps = {s: continuation_gap_m(graph.xy(last), True, graph.xy(s), cfg) for s in nxt}
        straight = [s for s, g in gaps.items() if g <= cfg.through_max_m]
        if len(straight) != 1:
            break
        chain.append(straight[0])
        length += graph.reference(straight[0]).length_m
    return chain


def _runs_straight(graph: LaneGraph, shared: tuple[int, bool], taken: tuple[int, bool], others: Sequence[int],
                   cfg: ThroughRoadConfig) -> int | None:
    """The one of ``others`` that runs straight on from the ``shared`` lane where ``taken`` bends away (each
    a node and whether it is walked forward from the branch); None unless the taken lane clearly bends.
    The taken lane is measured first: at a junction its connector turns, and nothing else is needed."""
    course_xy = _ahead_xy(graph, shared[0], shared[1], cfg)
    at_end = not shared[1]  # a lane walked back from the branch meets it at its end
    mine = continuation_gap_m(course_xy, at_end, _ahead_xy(graph, taken[0], taken[1], cfg), cfg)
    if not cfg.branch_min_m <= mine < math.inf:
        return None
    for o in others:
        if continuation_gap_m(course_xy, at_end, _ahead_xy(graph, o, taken[1], cfg), cfg) <= cfg.through_max_m:
            return o
    return None


def through_road(graph: LaneGraph, route_nodes: Sequence[int],
                 cfg: ThroughRoadConfig = DEFAULT) -> tuple[int, ...] | None:
    """Nodes of the road the route leaves or joins, where it does; None where the route is the through way.

    A merge: the route arrives at a lane by one predecessor while another runs straight into it (the route
    came by the taper or the acceleration lane). A fork: the route leaves a lane by a successor that bends
    away while another runs straight on (the route took the exit). A lane that ends inside another (a taper
    drawn without a lane starting at the merge point) joins that lane. The route's last lane is followed
    one lane further, so a plan still in the lane that is about to end is read against the road it joins.
    """
    nodes = list(route_nodes)
    if not nodes:
        return None
    taken = list(pairwise(nodes))
    ahead = [(nodes[-1], s) for s in graph.successors(nodes[-1]) if s not in nodes]
    for a, b in taken + ahead:  # a merge into b: the route arrives by a, another lane runs straight in
        others = [p for p in graph.predecessors(b) if p != a and p not in nodes]
        if others and (p := _runs_straight(graph, (b, True), (a, False), others, cfg)) is not None:
            return tuple(_extend_ahead(graph, _extend_back(graph, [p, b], cfg), cfg))
    for a, b in taken:  # a fork off a: the route takes b, another lane runs straight on
        others = [o for o in graph.successors(a) if o != b and o not in nodes]
        if others and (o := _runs_straight(graph, (a, False), (b, True), others, cfg)) is not None:
            upto = nodes[: nodes.index(a) + 1]
            return tuple(_extend_ahead(graph, _extend_back(graph, [*upto, o], cfg), cfg))
    for n in nodes:
        joined = graph.joins(n)
        if joined:
            return tuple(_extend_ahead(graph, _extend_back(graph, [joined[0]], cfg), cfg))
    return None
